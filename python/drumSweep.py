"""Parameter sweeps of the rotating drum (bin/drumSweep): case names, running
the cases, collecting their drumObservables summaries into one table, power-
law fits y = c Omega^n and the log-log plots.

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.

Layout of a sweep directory:
    <sweepDir>/<name>/            one drum case per parameter set
    <sweepDir>/<name>/sweepCase   the makeDrumCase command that wrote it
    <sweepDir>/sweep.csv          one row per case: parameters, status,
                                  mean, std and number of valid samples n
                                  of theta, h, u_mid (centre, wall) over
                                  the summary's window (windowSamples)
    <sweepDir>/sweepFits.json     the fitted power laws per (AR, beta) group
    <sweepDir>/sweep.png          h(Omega) and theta(Omega), log-log, with
                                  the fits
"""
import csv
import glob
import json
import math
import os
import re
import shlex
import shutil
import subprocess
import time

import numpy as np

import drumObservables as dob
import foamCase

G = 9.81
QUANTITIES = ("theta", "h", "u_mid")
PLACES = ("centre", "wall")
OBSERVABLES = ["%s_%s" % (q, w) for q in QUANTITIES for w in PLACES]

# makeDrumCase's output (not log.makeDrumCase: the case's Allrun runs
# makeDrumCase --set-fill with runApplication, which skips an application
# whose log exists)
MAKE_LOG = "log.sweep.makeDrumCase"

# Statistics of each observable taken from the summary (steady: 1 or 0)
STATISTICS = ("mean", "std", "n", "stdErr", "drift", "driftStdErr", "steady")

# CSV columns: identification and status, requested parameters, the
# parameters the case reports (summary), window, observables, cost
COLUMNS = (["name", "status", "message", "rpm", "Omega", "Fr", "AR", "beta",
            "D", "W", "D_dp", "revolutions", "windowStart", "windowEnd",
            "windowSamples", "steady", "extensions"]
           + ["%s_%s" % (o, s) for o in OBSERVABLES
              for s in STATISTICS]
           + ["cells", "clockTime"])

# makeDrumCase options the sweep sets itself (refused after --)
OWN_OPTIONS = {
    "--rpm": "the rates are the sweep's (--rpm/--Fr of drumSweep)",
    "--omega": "the rates are the sweep's (--rpm/--Fr of drumSweep)",
    "--Fr": "the rates are the sweep's (--rpm/--Fr of drumSweep)",
    "--force": "give --force to drumSweep",
    "--no-mesh": "the sweep always lets the case's Allrun mesh",
    "--set-fill": "not a case-writing option",
    "--parallel": "give --parallel N to drumSweep",
    "--n-procs": "give --parallel N to drumSweep",
}


class InputError(Exception):
    pass


# ---------------------------------------------------------------------------
# Fits
# ---------------------------------------------------------------------------

def fit_power_law(x, y):
    """Least-squares fit of log y = log c + n log x over the points with
    finite positive x and y.  Returns dict(n, c, n_stderr, points) (n_stderr
    is None below 3 points) or None when fewer than 2 distinct x remain."""
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    m = np.isfinite(x) & np.isfinite(y) & (x > 0) & (y > 0)
    if len(np.unique(x[m])) < 2:
        return None
    lx, ly = np.log(x[m]), np.log(y[m])
    A = np.vstack([np.ones_like(lx), lx]).T
    p, *_ = np.linalg.lstsq(A, ly, rcond=None)
    k = int(m.sum())
    stderr = None       # JSON has no nan
    if k > 2:
        r = ly - A @ p
        s2 = float(r @ r) / (k - 2)
        cov = s2 * np.linalg.inv(A.T @ A)
        stderr = math.sqrt(max(cov[1, 1], 0.0))
    return {"n": float(p[1]), "c": float(math.exp(p[0])),
            "n_stderr": stderr, "points": k}


# ---------------------------------------------------------------------------
# Names and options
# ---------------------------------------------------------------------------

def fmt(v):
    """Short exact-enough text of a parameter value (case names, options)."""
    return "%.6g" % v


def case_name(kind, rate, AR=None, beta=None):
    """rpm5, Fr0.01, rpm5_AR0.1_beta0.1 (AR and beta when swept)."""
    name = "%s%s" % (kind, fmt(rate))
    if AR is not None:
        name += "_AR%s" % fmt(AR)
    if beta is not None:
        name += "_beta%s" % fmt(beta)
    return name


def check_values(option, values, ok, allowed):
    """Every value finite and ok(value), no repeats; else an InputError
    naming the option and the allowed range."""
    for v in values:
        if not (math.isfinite(v) and ok(v)):
            raise InputError("%s %s is out of range: allowed %s"
                             % (option, fmt(v), allowed))
    if len(set(values)) != len(values):
        raise InputError("%s lists a value twice: %s"
                         % (option, " ".join(fmt(v) for v in values)))


def check_passthrough(extra, sweep_AR, sweep_beta):
    """Refuse makeDrumCase options that the sweep sets itself."""
    for word in extra:
        opt = word.split("=", 1)[0]
        if not opt.startswith("-") or re.match(r"^-[0-9.]", opt):
            continue            # a value (the options check their own)
        if opt in ("-h", "--help"):
            raise InputError("'%s' after --: see makeDrumCase --help" % word)
        if opt in OWN_OPTIONS:
            raise InputError("makeDrumCase option %s after -- is refused: %s"
                             % (opt, OWN_OPTIONS[opt]))
        if sweep_AR and opt in ("--AR", "--W"):
            raise InputError("makeDrumCase option %s after -- conflicts with "
                             "drumSweep --AR" % opt)
        if sweep_beta and opt in ("--beta", "--slip-length"):
            raise InputError("makeDrumCase option %s after -- conflicts with "
                             "drumSweep --beta" % opt)


def omega_of(kind, rate, extra):
    """Omega [rad/s] of a sweep rate (rpm, or Fr with the drum diameter
    of the makeDrumCase options, default 0.5 m)."""
    if kind == "rpm":
        return rate * 2 * math.pi / 60
    D = 0.5
    for i, o in enumerate(extra[:-1]):
        if o == "--D":
            D = float(extra[i + 1])
    return math.sqrt(rate * G / (0.5 * D))


def make_command(case, kind, rate, AR, beta, extra, nprocs,
                 revolutions=None):
    cmd = ["makeDrumCase", "--no-mesh", "--force", "--%s" % kind, fmt(rate)]
    if revolutions is not None:
        period = 2 * math.pi / omega_of(kind, rate, extra)
        cmd += ["--end-time", "%.12g" % (revolutions * period)]
    if AR is not None:
        cmd += ["--AR", fmt(AR)]
    if beta is not None:
        cmd += ["--beta", fmt(beta)]
    cmd += list(extra)
    if nprocs > 1:
        cmd += ["--parallel", "--n-procs", str(nprocs)]
    return cmd + [case]


# ---------------------------------------------------------------------------
# One case: status, summary, row
# ---------------------------------------------------------------------------

def summary_path(case):
    return os.path.join(case, "postProcessing", "drumObservables", "summary")


def solver_log(case):
    for name in ("log.rotatingGranularInterFoam", "log.interFoam"):
        p = os.path.join(case, name)
        if os.path.isfile(p):
            return p
    return None


def case_status(case):
    """('ok' | 'failed' | 'missing', message) from the solver log and the
    summary of a case directory."""
    if not os.path.isdir(case):
        return "missing", "no case directory"
    log = solver_log(case)
    if log is None:
        mk = os.path.join(case, MAKE_LOG)
        if os.path.isfile(mk) and "error" in open(mk).read():
            return "failed", "makeDrumCase failed (%s)" % MAKE_LOG
        return "failed", "no solver log (log.Allrun: meshing failed?)"
    text = open(log, errors="replace").read()
    if "FOAM FATAL" in text or "sigFpe" in text or "FOAM aborting" in text:
        m = re.search(r"FOAM FATAL[^\n]*\n(?:[^\n]*\n){0,6}", text)
        first = ""
        if m:
            lines = [l.strip() for l in m.group(0).splitlines()[1:]
                     if l.strip() and not l.strip().startswith("From")
                     and not l.strip().startswith("in file")]
            first = lines[0] if lines else ""
        return "failed", ("solver aborted (%s): %s"
                          % (os.path.basename(log), first or "see log"))
    vf = re.search(r"Phase-1 volume fraction = (\S+)", text)
    if vf and not float(vf.group(1)) > 0:
        return "failed", ("the drum is empty at the start (Phase-1 volume "
                          "fraction 0 in %s: 0/alpha.grains not filled)"
                          % os.path.basename(log))
    if not re.search(r"^End\s*$", text, re.M):
        return "failed", "solver did not finish (no End in %s)" \
            % os.path.basename(log)
    if not os.path.isfile(summary_path(case)):
        return "failed", "no postProcessing/drumObservables/summary"
    return "ok", ""


def _clock_time(case):
    """The solver's clock time, summed over the runs of --until-steady
    (log.<application>.<k> are the earlier ones)."""
    log = solver_log(case)
    if log is None:
        return float("nan")
    total = 0.0
    for path in [log] + glob.glob(log + ".[0-9]*"):
        t = re.findall(r"ClockTime = (\S+) s",
                       open(path, errors="replace").read())
        if not t:
            return float("nan")
        total += float(t[-1])
    return total


def _cells(case):
    log = os.path.join(case, "log.checkMesh")
    if not os.path.isfile(log):
        return float("nan")
    m = re.search(r"^\s*cells:\s*(\d+)", open(log).read(), re.M)
    return int(m.group(1)) if m else float("nan")


def case_row(case, requested):
    """One table row: the requested parameters, overwritten by what the
    case's summary reports, the window means/stds and the status."""
    row = {c: float("nan") for c in COLUMNS}
    row.update(requested)
    row["name"] = os.path.basename(os.path.normpath(case))
    status, msg = case_status(case)
    sp = summary_path(case)
    if os.path.isfile(sp):
        try:
            s = dob.summary(os.path.dirname(sp))
        except (ValueError, OSError) as e:
            s = None
            status, msg = "failed", "summary does not parse: %s" % e
        if s is not None:
            for k in ("rpm", "Omega", "Fr", "AR", "beta", "D", "W", "D_dp",
                      "revolutions", "windowStart", "windowEnd",
                      "windowSamples", "steady"):
                if s.get(k) is not None:
                    row[k] = float(s[k])
            row["extensions"] = len(glob.glob(os.path.join(
                case, "log.sweep.extension*")))
            for o in OBSERVABLES:
                v = s.get(o) or {}
                for st in STATISTICS:
                    x = v.get(st)
                    row["%s_%s" % (o, st)] = float("nan") if x is None \
                        else float(x)
    for k in ("rpm", "Fr", "AR", "beta"):
        want = requested.get(k, float("nan"))
        if status == "ok" and math.isfinite(want) and \
                not abs(row[k] - want) <= 1e-6 * max(abs(want), 1e-12):
            status, msg = "failed", ("the summary has %s = %s, the sweep "
                                     "asked for %s" % (k, fmt(row[k]),
                                                       fmt(want)))
    if status == "ok":
        bad = [o for o in OBSERVABLES
               if not math.isfinite(row[o + "_mean"])]
        if bad:
            status, msg = "failed", "no finite mean of " + ", ".join(bad)
    row["status"] = status
    row["message"] = msg
    row["cells"] = _cells(case)
    row["clockTime"] = _clock_time(case)
    return row


def run_case(case, cmd, log=print):
    """Write the case (makeDrumCase) and run its Allrun.  Returns the
    makeDrumCase exit status (2: its options are invalid)."""
    os.makedirs(os.path.dirname(os.path.abspath(case)), exist_ok=True)
    if os.path.exists(case):
        shutil.rmtree(case)
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True)
    if r.returncode != 0:
        os.makedirs(case, exist_ok=True)
        with open(os.path.join(case, MAKE_LOG), "w") as f:
            f.write(r.stdout)
        log("  makeDrumCase failed:\n" + r.stdout.strip())
        return r.returncode
    with open(os.path.join(case, MAKE_LOG), "w") as f:
        f.write(r.stdout)
    with open(os.path.join(case, "sweepCase"), "w") as f:
        f.write(" ".join(shlex.quote(c) for c in cmd[:-1]) + "\n")
    t0 = time.time()
    with open(os.path.join(case, "log.Allrun"), "w") as f:
        subprocess.run(["./Allrun"], cwd=case, stdout=f,
                       stderr=subprocess.STDOUT,
                       env=dict(os.environ, PWD=os.path.abspath(case)))
    log("  Allrun took %.0f s" % (time.time() - t0))
    return 0


def _dict_value(path, entry):
    r = subprocess.run(["foamDictionary", "-entry", entry, "-value", path],
                       stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                       universal_newlines=True)
    return r.stdout.strip() if r.returncode == 0 else None


def extend_until_steady(case, max_revolutions, nprocs=1, log=print):
    """Run a finished case on, one revolution at a time (restarts from
    its latest time; drumObservables joins the histories), until its
    summary says the window is steady or it has run max_revolutions
    revolutions.  Each extension's output goes to
    log.sweep.extension<k>; the plots are redrawn.  Returns the number of
    extensions."""
    ctrl = os.path.join(case, "system", "controlDict")
    k = 0
    last_rev = 0.0
    while True:
        try:
            with open(summary_path(case)) as f:
                s = json.load(f)
            steady = bool(s.get("steady"))
            rev = float(s["revolutions"])
            omega = abs(float(s["Omega"]))
        except (OSError, ValueError, KeyError, TypeError):
            return k            # no summary (a failed run): nothing to do
        status, _ = case_status(case)
        if steady or status != "ok" or omega == 0 \
                or rev >= max_revolutions * (1 - 1e-6):
            if not steady and status == "ok" and omega > 0:
                log("  not steady after %.3g revolutions (the most "
                    "--until-steady allows)" % rev)
            return k
        period = 2 * math.pi / omega
        end = float(_dict_value(ctrl, "endTime"))
        new_end = min(end + period, max_revolutions * period)
        # End on a write time: drumObservables writes its final summary at
        # write (or execute) times only, and the next extension restarts
        # from the latest written time
        if _dict_value(ctrl, "writeControl") in ("adjustableRunTime",
                                                 "runTime"):
            step = float(_dict_value(ctrl, "writeInterval"))
            up = math.ceil(new_end / step - 1e-9) * step
            new_end = up if up <= max_revolutions * period * (1 + 1e-9) \
                else math.floor(new_end / step + 1e-9) * step
        if new_end <= end * (1 + 1e-9):
            log("  not steady after %.3g revolutions, and the case cannot "
                "be run on by a write interval within %.3g revolutions"
                % (rev, max_revolutions))
            return k
        foamCase.set_entry(ctrl, "endTime", "%.12g" % new_end)
        foamCase.set_entry(ctrl, "startFrom", "latestTime")
        app = _dict_value(ctrl, "application")
        k += 1
        log("  not steady after %.3g revolutions: run on to %.3g "
            "(%.4g s)" % (rev, new_end / period, new_end))
        if k > 1 and rev <= last_rev * (1 + 1e-9):
            log("  the last extension did not advance the summary (%.3g "
                "revolutions): stopped" % rev)
            return k - 1
        last_rev = rev
        applog = os.path.join(case, "log." + app)
        if os.path.exists(applog):
            os.rename(applog, applog + ".%d" % (k - 1))
        cmd = ["foamRun"] + (["-parallel", "-np", str(nprocs)]
                             if nprocs > 1 else [])
        with open(os.path.join(case, "log.sweep.extension%d" % k), "w") as f:
            subprocess.run(cmd, cwd=case, stdout=f, stderr=subprocess.STDOUT)
            subprocess.run(["plotDrumObservables", "."], cwd=case, stdout=f,
                           stderr=subprocess.STDOUT)


def recorded_command(case):
    p = os.path.join(case, "sweepCase")
    return open(p).read().strip() if os.path.isfile(p) else None


# ---------------------------------------------------------------------------
# Table
# ---------------------------------------------------------------------------

def _cell(v):
    if isinstance(v, float):
        return "nan" if not math.isfinite(v) else "%.10g" % v
    return str(v)


def write_csv(rows, path):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(COLUMNS)
        for r in rows:
            w.writerow([_cell(r.get(c, float("nan"))) for c in COLUMNS])


def read_csv(path):
    """Rows of sweep.csv as dicts (numbers as floats, text as str)."""
    rows = []
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            d = {}
            for k, v in r.items():
                if k in ("name", "status", "message"):
                    d[k] = v
                else:
                    d[k] = float(v)
            rows.append(d)
    return rows


# ---------------------------------------------------------------------------
# Fits and plots over the table
# ---------------------------------------------------------------------------

def groups(rows):
    """The ok rows grouped by (AR, beta), sorted by Omega."""
    out = {}
    for r in rows:
        if r["status"] != "ok":
            continue
        key = (round(r["AR"], 9), round(r["beta"], 9))
        out.setdefault(key, []).append(r)
    for k in out:
        out[k].sort(key=lambda r: r["Omega"])
    return dict(sorted(out.items()))


def valid_fraction(r, o):
    """Fraction of the window's samples in which observable o was found
    (the function object skips a sample whose surface or sign change it
    cannot find); 1 when the table has no counts."""
    n, total = r.get(o + "_n", float("nan")), r.get("windowSamples",
                                                    float("nan"))
    if not (math.isfinite(n) and math.isfinite(total) and total > 0):
        return 1.0
    return n / total


def fit_table(rows, min_valid=0.0):
    """Power-law fits of every observable against Omega [rad/s] per
    (AR, beta) group; a run enters the fit of an observable only when
    that observable was found in at least min_valid of its window's
    samples (the others are listed as excluded)."""
    res = []
    for (AR, beta), rs in groups(rows).items():
        x = [r["Omega"] for r in rs]
        g = {"AR": AR, "beta": beta,
             "Omega": x, "rpm": [r["rpm"] for r in rs],
             "cases": [r["name"] for r in rs], "fits": {}, "excluded": {}}
        for o in OBSERVABLES:
            use = [valid_fraction(r, o) >= min_valid for r in rs]
            g["fits"][o] = fit_power_law(
                [xi for xi, u in zip(x, use) if u],
                [r[o + "_mean"] for r, u in zip(rs, use) if u])
            g["excluded"][o] = [r["name"] for r, u in zip(rs, use) if not u]
        res.append(g)
    failed = [r["name"] for r in rows if r["status"] != "ok"]
    return {"x": "Omega [rad/s]", "law": "y = c Omega^n (least squares in "
            "log y, log Omega)", "minValid": min_valid, "groups": res,
            "notFitted": failed}


def _log_label(v, pos=None):
    """Tick label of a log axis: plain numbers, only 1, 2, 3, 5 x 10^k."""
    if not v > 0:
        return ""
    lead = v / 10 ** math.floor(math.log10(v) + 1e-9)
    return "%g" % v if round(lead, 6) in (1, 2, 3, 5) else ""


def plot(rows, fits, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib import ticker

    fig, axs = plt.subplots(1, 2, figsize=(11, 4.8))
    spec = (("h", "flowing-layer thickness h [m]"),
            ("theta", "dynamic angle theta [deg]"))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    gs = groups(rows)
    many = len(gs) > 1
    for ax, (q, label) in zip(axs, spec):
        for gi, ((AR, beta), rs) in enumerate(gs.items()):
            fg = fits["groups"][gi]["fits"]
            x = np.array([r["Omega"] for r in rs])
            for wi, (w, mk, ls) in enumerate((("centre", "o", "-"),
                                              ("wall", "s", "--"))):
                col = colours[(2 * gi + wi) % len(colours)]
                y = np.array([r["%s_%s_mean" % (q, w)] for r in rs])
                e = np.array([r["%s_%s_std" % (q, w)] for r in rs])
                lo = np.minimum(e, 0.9 * y)     # keep the bar above zero
                tag = w + ((" AR %s beta %s" % (fmt(AR), fmt(beta)))
                           if many else "")
                f = fg["%s_%s" % (q, w)]
                if f:
                    tag += ": n = %.3f" % f["n"]
                    if f["n_stderr"] is not None:
                        tag += " +- %.3f" % f["n_stderr"]
                ax.errorbar(x, y, yerr=[lo, e], fmt=mk, color=col,
                            capsize=3, label=tag)
                out = [r["name"] in fits["groups"][gi]["excluded"][
                    "%s_%s" % (q, w)] for r in rs]
                if any(out):
                    xo = x[np.array(out)]
                    yo = y[np.array(out)]
                    ax.plot(xo, yo, mk, ms=11, mfc="white", color=col,
                            label="%s: not fitted (found in < %.0f%% of "
                            "the window)" % (w, 100 * fits["minValid"]))
                    ax.plot(xo, yo, mk, color=col)
                if f:
                    xx = np.geomspace(x.min(), x.max(), 50)
                    ax.plot(xx, f["c"] * xx ** f["n"], ls, color=col, lw=1)
        ax.set_xscale("log")
        ax.set_yscale("log")
        for axis in (ax.xaxis, ax.yaxis):
            axis.set_major_formatter(ticker.FuncFormatter(_log_label))
            axis.set_minor_formatter(ticker.FuncFormatter(_log_label))
        top = ax.secondary_xaxis("top", functions=(
            lambda w: w * 30 / math.pi, lambda r: r * math.pi / 30))
        top.set_xlabel("rpm")
        top.xaxis.set_major_formatter(ticker.FuncFormatter(_log_label))
        top.xaxis.set_minor_formatter(ticker.FuncFormatter(_log_label))
        ax.set_xlabel("Omega [rad/s]")
        ax.set_ylabel(label)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8, title="fit y = c Omega^n", title_fontsize=8)
    bad = [r["name"] for r in rows if r["status"] != "ok"]
    title = ("drum sweep: %d runs (bars: std over the averaging window)"
             % len(rows))
    if bad:
        title += " (%d failed, not shown: %s)" % (len(bad), ", ".join(bad))
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def text_table(rows):
    """Markdown table of the rows (mean +- std)."""
    head = ("| case | status | rpm | Omega [rad/s] | Fr | AR | beta | "
            "h centre [mm] | h wall [mm] | theta centre [deg] | "
            "theta wall [deg] | u_mid centre [m/s] | valid centre/wall "
            "| clock [s] |")
    lines = [head, "|" + " --- |" * (head.count("|") - 1)]

    def pm(r, o, scale=1.0, f="%.2f"):
        m, s = r[o + "_mean"], r[o + "_std"]
        if not math.isfinite(m):
            return "-"
        return (f + " +- " + f) % (scale * m, scale * s)

    def valid(r):
        n = r["windowSamples"]
        if not (math.isfinite(n) and n > 0):
            return "-"
        return "%.0f%% / %.0f%%" % (100 * r["h_centre_n"] / n,
                                    100 * r["h_wall_n"] / n)

    for r in rows:
        lines.append(
            "| %s | %s | %s | %.4g | %.3g | %s | %s | %s | %s | %s | %s | %s "
            "| %s | %.0f |" % (
                r["name"], r["status"] + (" (%s)" % r["message"]
                                          if r["message"] else ""),
                fmt(r["rpm"]), r["Omega"], r["Fr"], fmt(r["AR"]),
                fmt(r["beta"]), pm(r, "h_centre", 1e3, "%.1f"),
                pm(r, "h_wall", 1e3, "%.1f"), pm(r, "theta_centre"),
                pm(r, "theta_wall"), pm(r, "u_mid_centre", 1, "%.3f"),
                valid(r), r["clockTime"]))
    return "\n".join(lines)
