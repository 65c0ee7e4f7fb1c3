"""Helpers shared by the benchmark scripts bench/<name>/run: failing with the
script's name, running a command into a log, setting a dictionary entry,
writing a drum case, the observables' window means, the Pareto front and
the outputs (CSV, text table, plot).

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.

Every helper that can fail takes the script's name (prog) first, so that
its message reads as the script's own ("costGrowth: ..."); the scripts bind
it once, e.g. fail = functools.partial(benchTools.fail, PROG).
"""
import csv
import datetime
import os
import platform
import re
import subprocess
import sys

import foamCase

PROJECT = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))

# the drum's observables of drumObservables' history (lab frame)
OBSERVABLES = ["theta_centre", "theta_wall", "h_centre", "h_wall",
               "u_mid_centre", "u_mid_wall"]


def fail(prog, msg):
    """Exit with "<prog>: <msg>" (status 1)."""
    sys.exit(prog + ": " + msg)


# ---------------------------------------------------------------------------
# Command line

def split_passthrough(argv):
    """(the script's own arguments, those after "--" for makeDrumCase)."""
    if "--" not in argv:
        return argv, []
    i = argv.index("--")
    return argv[:i], argv[i + 1:]


def add_dir_options(ap, name):
    """--work (build/bench/<name>) and --out (bench/<name>/results)."""
    ap.add_argument("--work", default=os.path.join(PROJECT, "build", "bench",
                                                   name))
    ap.add_argument("--out", default=os.path.join(PROJECT, "bench", name,
                                                  "results"))


def require_environment(prog):
    """Fail unless the project environment (etc/bashrc) is set."""
    if "WM_PROJECT_DIR" not in os.environ:
        fail(prog, "the project environment is not set: . etc/bashrc")


def check_window(prog, t_from, end):
    """Fail unless the averaging window 0 <= t_from < end."""
    if not (0 <= t_from < end):
        fail(prog, "--from = %g, --end-time = %g: allowed 0 <= from < "
             "end-time" % (t_from, end))


# ---------------------------------------------------------------------------
# Commands and cases

def fail_command(prog, cmd, cwd, log):
    """Fail naming the command, where it ran and its log."""
    fail(prog, "'%s' failed in %s (see %s)" % (" ".join(cmd), cwd, log))


def run_logged(prog, cmd, cwd, log, check=True):
    """Run cmd in cwd, its output (stdout and stderr) to cwd/log; fail on a
    non-zero exit if check. Returns the exit code."""
    with open(os.path.join(cwd, log), "w") as f:
        r = subprocess.run(cmd, cwd=cwd, stdout=f, stderr=subprocess.STDOUT)
    if check and r.returncode != 0:
        fail_command(prog, cmd, cwd, log)
    return r.returncode


def foam_set(prog, case, path, key, value):
    """Set the entry key of the dictionary path (relative to the case or
    absolute) with foamDictionary -set."""
    try:
        foamCase.set_entry(os.path.join(case, path), key, value)
    except RuntimeError as e:
        fail(prog, str(e))


def make_drum_case(prog, cmd):
    """Run a makeDrumCase command; its output, or fail with it. Not into
    the case's log.makeDrumCase: a case's Allrun reruns makeDrumCase
    through runApplication, which skips it when that log exists."""
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       text=True)
    if r.returncode != 0:
        fail(prog, "makeDrumCase refused %s:\n%s" % (" ".join(cmd), r.stdout))
    return r.stdout


def checkmesh_cells(case):
    """The cell count of the case's log.checkMesh, 0 without one."""
    text = open(os.path.join(case, "log.checkMesh")).read()
    m = re.search(r"^\s*cells:\s*(\d+)", text, re.M)
    return int(m.group(1)) if m else 0


# ---------------------------------------------------------------------------
# Results

def window_means(case, t_from, t_to, names=OBSERVABLES):
    """Statistics of drumObservables' history over t_from <= t <= t_to:
    "samples" (history rows in the window) and per observable its mean and
    standard deviation (<name>_std) over the finite values (h is nan where
    the layer is undefined), nan without any."""
    # imported here: the scripts' --help and argument checks need neither
    import numpy as np
    import drumObservables as dob
    hist = dob.history(dob.output_dir(case))
    sel = (hist["time"] >= t_from - 1e-9) & (hist["time"] <= t_to + 1e-9)
    out = {"samples": int(sel.sum())}
    for k in names:
        v = hist[k][sel]
        v = v[np.isfinite(v)]
        out[k] = float(v.mean()) if len(v) else float("nan")
        out[k + "_std"] = float(v.std()) if len(v) else float("nan")
    return out


def pareto_front(rows, cost, error, usable=lambda r: True):
    """The usable rows that no other usable row beats in both row[cost] and
    row[error] (at least as good in both, better in one), in row order."""
    ok = [r for r in rows if usable(r)]
    return [r for r in ok if not any(
        o is not r and o[cost] <= r[cost] and o[error] <= r[error]
        and (o[cost] < r[cost] or o[error] < r[error]) for o in ok)]


# ---------------------------------------------------------------------------
# Outputs

def stamp():
    """When and where: "<date>T<hh:mm>, <host>, <processor>"."""
    return "%s, %s, %s" % (datetime.datetime.now().isoformat(
        timespec="minutes"), platform.node(),
        platform.processor() or platform.machine())


def write_csv(path, rows, fields=None):
    """rows (dicts) to a CSV file; the columns are fields (other keys left
    out) or else the first row's keys."""
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields or list(rows[0].keys()),
                           extrasaction="ignore" if fields else "raise")
        w.writeheader()
        w.writerows(rows)


def write_report(path, lines):
    """The lines as a text file, also printed; returns the text."""
    text = "\n".join(lines) + "\n"
    with open(path, "w") as f:
        f.write(text)
    print(text, end="")
    return text


def pyplot():
    """matplotlib.pyplot without a display (the benchmarks run headless)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def save_plot(fig, ax, path, xlabel, ylabel, title, **legend):
    """Label one benchmark plot, grid both scales' ticks, add the legend
    (matplotlib legend options in legend) and write it at 110 dpi."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(**legend)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
