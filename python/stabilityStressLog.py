"""The solver log of a stabilityStress run (bench/stabilityStress/run): the
run watched for a hang or a collapse of its time step, its log parsed
(finished, fatal message, NaN/Inf, alpha bounds, volume drift, deltaT,
Courant number, steps, CPU time, dynamic angle) and its status.

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.
"""
import math
import os
import re
import signal
import subprocess
import time

DT_COLLAPSE = 1e-7      # s: a step below this is a time-step collapse
COLLAPSE_STEPS = 200    # steps in a row below DT_COLLAPSE that stop a run


def theta_max(case):
    """The largest dynamic angle (centre) of the history: the peak of the
    first avalanche, a sanity value that depends on the time step"""
    best = float("nan")
    path = os.path.join(case, "postProcessing", "drumObservables", "0",
                        "drumObservables.dat")
    if os.path.isfile(path):
        for line in open(path):
            if not line.startswith("#") and len(line.split()) > 1:
                t = num(line.split()[1])
                if math.isfinite(t) and not t <= best:
                    best = t
    return best


def monitor(solver, case, log, timeout):
    """Run the solver (in case, its output to log), stop it if it hangs or its step collapses; return
    (why it was stopped or None, wall seconds, exit code)."""
    t0 = time.time()
    with open(log, "w") as f:
        p = subprocess.Popen([solver], cwd=case, stdout=f,
                             stderr=subprocess.STDOUT)
    killed, pos, rest, low = None, 0, "", 0
    while True:
        try:
            rc = p.wait(timeout=2)
            break
        except subprocess.TimeoutExpired:
            pass
        with open(log) as f:
            f.seek(pos)
            chunk = f.read()
            pos = f.tell()
        lines = (rest + chunk).split("\n")
        rest = lines.pop()
        for line in lines:
            if line.startswith("deltaT = "):
                low = low + 1 if num(line.split()[2]) < DT_COLLAPSE else 0
        if low >= COLLAPSE_STEPS:
            killed = "dt-collapse"
        elif time.time() - t0 > timeout:
            killed = "timeout"
        if killed:
            p.kill()
            rc = p.wait()
            break
    return killed, time.time() - t0, rc


def num(s):
    """float(s), nan where s is not a number."""
    try:
        return float(s)
    except ValueError:
        return float("nan")


RE_PHASE = re.compile(r"^Phase-1 volume fraction = (\S+)\s+Min\(\S+\) = (\S+)"
                      r"\s+Max\(\S+\) = (\S+)")
RE_CO = re.compile(r"^Courant Number mean: \S+ max: (\S+)")
RE_EXEC = re.compile(r"^ExecutionTime = (\S+) s\s+ClockTime = (\S+) s")
RE_THETA = re.compile(r"theta centre/wall = (\S+)/(\S+) deg")
RE_NONFINITE = re.compile(r"(?<![\w./])[-+]?(nan|inf|infinity)(?![\w/])",
                          re.I)


def parse_log(log):
    """The quantities of a solver log (see the module's description) as a
    dict."""
    r = dict(finished=False, nan=False, fatal="", signal="", tReached=0.0,
             steps=0, minAlpha=float("nan"), maxAlpha=float("nan"),
             volume0=float("nan"), volume1=float("nan"),
             minDeltaT=float("nan"), maxCourant=0.0, cpu=0.0, clock=0.0,
             theta=float("nan"), thetaWall=float("nan"), nanLine="")
    fatal_lines, in_fatal = [], False
    amin, amax, dts = math.inf, -math.inf, []
    with open(log, errors="replace") as f:
        for line in f:
            s = line.rstrip("\n")
            if in_fatal:
                if s.strip().startswith("From ") or s.startswith("FOAM "):
                    in_fatal = False
                elif s.strip():
                    fatal_lines.append(s.strip())
                continue
            if "FOAM FATAL" in s and not r["fatal"]:
                in_fatal = True
                continue
            if s.startswith("Time = "):
                r["steps"] += 1
                r["tReached"] = num(s.split()[2])
            elif s.startswith("deltaT = "):
                dts.append(num(s.split()[2]))
            elif s == "End":
                r["finished"] = True
            m = RE_PHASE.match(s)
            if m:
                v, lo, hi = (num(x) for x in m.groups())
                if math.isnan(r["volume0"]):
                    r["volume0"] = v
                r["volume1"] = v
                amin, amax = min(amin, lo), max(amax, hi)
            m = RE_CO.match(s)
            if m:
                r["maxCourant"] = max(r["maxCourant"], num(m.group(1)))
            m = RE_EXEC.match(s)
            if m:
                r["cpu"], r["clock"] = num(m.group(1)), num(m.group(2))
            m = RE_THETA.search(s)
            if m:
                r["theta"], r["thetaWall"] = num(m.group(1)), num(m.group(2))
            elif "sigFpe::sigHandler" in s:     # OpenFOAM's stack trace
                r["signal"] = r["signal"] or "floating-point exception"
            elif "sigSegv::sigHandler" in s:
                r["signal"] = r["signal"] or "segmentation fault"
            # A NaN/Inf anywhere but in the observables' line (h = nan is
            # an undefined layer depth, not a fault)
            if not s.startswith("drumObservables") and RE_NONFINITE.search(s):
                if not r["nan"]:
                    r["nanLine"] = s.strip()[:160]
                r["nan"] = True
            if fatal_lines and not r["fatal"] and not in_fatal:
                r["fatal"] = " ".join(fatal_lines)
        if fatal_lines and not r["fatal"]:
            r["fatal"] = " ".join(fatal_lines)
    if amin <= amax:
        r["minAlpha"], r["maxAlpha"] = amin, amax
    finite = [d for d in dts if math.isfinite(d)]
    if finite:
        r["minDeltaT"] = min(finite)
    r["meanDeltaT"] = r["tReached"] / r["steps"] if r["steps"] else 0.0
    r["dtCollapse"] = bool(finite) and min(finite) < DT_COLLAPSE
    v0, v1 = r.pop("volume0"), r.pop("volume1")
    r["drift"] = (v1 - v0) / v0 if v0 > 0 else float("nan")
    r["alphaOvershoot"] = (max(r["maxAlpha"] - 1, -r["minAlpha"], 0.0)
                           if amin <= amax else float("nan"))
    r["cpuPerSimSecond"] = (r["cpu"] / r["tReached"] if r["tReached"] > 0
                            else float("nan"))
    return r


def classify(r, killed):
    """The status and reason of a parsed log r (with its exitCode) and why
    monitor stopped it (killed), in bench/stabilityStress/run's order."""
    rc = r["exitCode"]
    if r["fatal"]:
        return dict(status="failed-clearly", reason=r["fatal"][:240].strip())
    if killed == "dt-collapse":
        return dict(status="dt-collapse", reason="deltaT < %g s for %d steps"
                    " at t = %g s: stopped" % (DT_COLLAPSE, COLLAPSE_STEPS,
                                               r["tReached"]))
    if killed == "timeout":
        return dict(status="silent-failure", reason="hung: over the timeout"
                    " at t = %g s" % r["tReached"])
    if rc != 0:
        sig = ""
        if rc < 0:
            try:
                sig = signal.Signals(-rc).name
            except ValueError:
                sig = "signal %d" % -rc
        return dict(status="crashed", reason="exit %d %s without a FOAM"
                    " message%s" % (rc, sig, ": " + r["signal"]
                                    if r["signal"] else ""))
    if not r["finished"]:
        return dict(status="silent-failure", reason="exit 0 without End")
    if r["nan"]:
        return dict(status="silent-failure", reason="non-finite value in the"
                    " log: " + r["nanLine"])
    if r["dtCollapse"]:
        return dict(status="dt-collapse", reason="deltaT fell to %g s"
                    % r["minDeltaT"])
    return dict(status="ok", reason="")

