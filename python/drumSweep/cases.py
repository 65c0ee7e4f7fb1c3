"""One case of a sweep as the sweep sees it: its summary and solver log, its
status (ok / failed / missing) and its row of the table.

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.
"""
import glob
import math
import os
import re

import drumObservables as dob

from .names import COLUMNS, MAKE_LOG, OBSERVABLES, STATISTICS, fmt


def summary_path(case):
    """The case's drumObservables summary file."""
    return os.path.join(case, "postProcessing", "drumObservables", "summary")


def solver_log(case):
    """The case's solver log (log.<application>), None without one."""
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



def recorded_command(case):
    """The makeDrumCase command recorded in the case's sweepCase, None
    without the file."""
    p = os.path.join(case, "sweepCase")
    return open(p).read().strip() if os.path.isfile(p) else None
