"""The validation plan (the parts, each a drumSweep over one parameter of
the thesis' drum), the command line of bin/drumValidation, its checks and
the sweeps it runs.

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.
"""
import argparse
import os
import shlex
import subprocess

import drumSweep as ds

PLAN = {
    "rate": {"what": "h and theta against Omega", "sweep": []},
    "AR": {"what": "aspect ratio at 5 rpm", "sweep": []},
    "beta": {"what": "wall slip at 5 rpm",
             "sweep": ["--rpm", "5", "--beta", "0", "0.1", "0.5", "1"]},
    "navier": {"what": "Navier slip at 5 rpm", "sweep": ["--rpm", "5"],
               "case": ["--slip-length", "1e-3"]},
    "Ddp": {"what": "D/d_p 2500 at 5 rpm", "sweep": ["--rpm", "5"],
            "case": ["--d", "0.2e-3"]},
    # Felix, Falk & D'Ortona (2007)'s drum (doc/theory.md section 6): D 20 cm,
    # W 2 cm, glass beads of 200 um; the thesis' glass-bead rheology
    "felix": {"what": "Felix et al. 2007's drum against Omega", "sweep": [],
              "case": ["--D", "0.2", "--d", "0.2e-3"]},
    "coulomb0.2": {"what": "Coulomb wall friction mu_w 0.2 at 5 rpm",
                   "sweep": ["--rpm", "5"], "case": ["--wall-friction", "0.2"]},
    "coulomb0.4": {"what": "Coulomb wall friction mu_w 0.4 at 5 rpm",
                   "sweep": ["--rpm", "5"], "case": ["--wall-friction", "0.4"]},
}


class ValidationError(Exception):
    """Bad options of bin/drumValidation, or a sweep that refused them: the
    message names the option (and the allowed range)."""


def parser(description, root):
    """bin/drumValidation's command line; description is its help text,
    root the project directory (the defaults of --work, --doc, --plots)."""
    p = argparse.ArgumentParser(
        prog="drumValidation",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        description=description)
    p.add_argument("--only", nargs="+", choices=sorted(PLAN),
                   help="run these parts of the plan (default: all)")
    p.add_argument("--rates", type=float, nargs="+",
                   default=[0.5, 1, 2.5, 5, 7.5, 10, 15],
                   help="rotation rates of the part rate [rpm]")
    p.add_argument("--aspect-ratios", type=float, nargs="+",
                   default=[0.05, 0.1, 0.2, 0.5, 1],
                   help="aspect ratios W/D of the part AR (40 across: "
                   "3696 cells up to AR 0.2, 9240 at AR 0.5, 18480 at AR 1)")
    p.add_argument("--n-across", type=int, default=40,
                   help="cells across the diameter (default 40)")
    p.add_argument("--revolutions", type=float, default=2,
                   help="first run of each case, in revolutions (default 2)")
    p.add_argument("--window", type=float, default=1,
                   help="averaging window, the last N revolutions (default 1)")
    p.add_argument("--until-steady", type=float, default=4,
                   help="at most this many revolutions in all (default 4)")
    p.add_argument("--work", default=os.path.join(root, "build",
                                                  "validation"),
                   help="directory of the sweeps (default build/validation)")
    p.add_argument("--doc", default=os.path.join(root, "doc",
                                                 "validation.md"),
                   help="report file (default doc/validation.md)")
    p.add_argument("--plots", default=os.path.join(root, "doc",
                                                   "validation"),
                   help="directory of the plots (default doc/validation)")
    p.add_argument("--make-options", default="", metavar="OPTIONS",
                   help="further makeDrumCase options for every case, as "
                   "one string (e.g. \"--max-co 0.5 --max-delta-t 1e-3\", "
                   "the step of the rows run before 18 December 2026)")
    p.add_argument("--report-only", action="store_true",
                   help="run nothing: the report from the sweeps in --work")
    return p


def sweep_args(part, a):
    """The drumSweep arguments of a part of the plan: its rates (or AR,
    beta), the first run and --until-steady, and after -- the makeDrumCase
    options (mesh, window, the part's own, --make-options)."""
    spec = PLAN[part]
    if part == "AR":
        sweep = ["--rpm", "5", "--AR"] + [ds.fmt(v) for v in a.aspect_ratios]
    else:
        sweep = spec["sweep"] or (["--rpm"] + [ds.fmt(r) for r in a.rates])
    case = ["--n-across", str(a.n_across), "--average-window",
            ds.fmt(a.window)] + spec.get("case", []) + \
        shlex.split(a.make_options)
    return (sweep + ["--revolutions", ds.fmt(a.revolutions),
                     "--until-steady", ds.fmt(a.until_steady), "--"] + case)


def check_options(a):
    """The ranges of the parsed options a (and their order: the first run
    within --until-steady, the window within the first run); a
    ValidationError naming the option and the allowed range."""
    for v, name in ((a.revolutions, "--revolutions"),
                    (a.until_steady, "--until-steady"),
                    (a.window, "--window")):
        if not 0 < v <= 1000:
            raise ValidationError("%s %s is out of range: allowed 0 < N <= "
                                  "1000" % (name, ds.fmt(v)))
    for v in a.aspect_ratios:
        if not 0 < v <= 10:
            raise ValidationError("--aspect-ratios %s is out of range: "
                                  "allowed 0 < AR <= 10" % ds.fmt(v))
    for v in a.rates:
        if not 0 < v <= 100:
            raise ValidationError("--rates %s is out of range: allowed "
                                  "0 < rpm <= 100" % ds.fmt(v))
    if a.until_steady < a.revolutions:
        raise ValidationError("--until-steady %s is below --revolutions %s"
                              % (ds.fmt(a.until_steady),
                                 ds.fmt(a.revolutions)))
    if a.window > a.revolutions:
        raise ValidationError("--window %s is longer than the first run "
                              "(--revolutions %s)" % (ds.fmt(a.window),
                                                      ds.fmt(a.revolutions)))


def run_sweeps(a):
    """Run drumSweep over the parts of the plan (--only, or all) into
    --work/<part>; a ValidationError without the OpenFOAM environment or
    when drumSweep refuses a part's options (exit 2: nothing run)."""
    if "WM_PROJECT_DIR" not in os.environ:
        raise ValidationError("the OpenFOAM environment is not set "
                              "(. etc/bashrc), or give --report-only")
    for part in a.only or sorted(PLAN):
        cmd = ["drumSweep", os.path.join(a.work, part)] + sweep_args(part, a)
        print("drumValidation: " + " ".join(cmd), flush=True)
        if subprocess.run(cmd).returncode == 2:
            raise ValidationError(
                "drumSweep refused the options of the part %s (its message "
                "above; --make-options \"%s\"); the report is not written"
                % (part, a.make_options))
