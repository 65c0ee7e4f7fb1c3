"""Running the cases of a sweep: writing a case (makeDrumCase) and running
its Allrun, and running a finished case on until its window is steady.

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.
"""
import functools
import json
import math
import os
import shlex
import shutil
import subprocess
import time

import foamCase

from .cases import case_status, summary_path
from .names import MAKE_LOG

CONTROL_DICT = os.path.join("system", "controlDict")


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


def extend_until_steady(case, max_revolutions, nprocs=1, log=print):
    """Run a finished case on, one revolution at a time (restarts from
    its latest time; drumObservables joins the histories), until its
    summary says the window is steady or it has run max_revolutions
    revolutions.  Each extension's output goes to
    log.sweep.extension<k>; the plots are redrawn.  Returns the number of
    extensions."""
    ctrl = os.path.join(case, CONTROL_DICT)
    control = functools.partial(foamCase.entry, case, CONTROL_DICT)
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
        end = float(control("endTime"))
        new_end = min(end + period, max_revolutions * period)
        # End on a write time: drumObservables writes its final summary at
        # write (or execute) times only, and the next extension restarts
        # from the latest written time
        if control("writeControl") in ("adjustableRunTime", "runTime"):
            step = float(control("writeInterval"))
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
        app = control("application")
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

