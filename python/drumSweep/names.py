"""The sweep's parameters: its constants (observables, statistics, CSV
columns), case names, the checks of its options and the makeDrumCase
command of one case.

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.
"""
import math
import re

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
    """Bad sweep input: the message names the option and the allowed
    range."""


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
    """The makeDrumCase command that writes the case of one parameter set
    (rate of kind rpm or Fr, AR and beta when swept, the options after --,
    nprocs > 1 decomposes it, revolutions sets its end time); the case
    directory last."""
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

