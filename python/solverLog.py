"""Read the time steps of an OpenFOAM solver log (the benchmarks' costs).

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.

A step is closed by its "ExecutionTime = <cpu> s  ClockTime = <wall> s" line
(the solver's CPU and wall seconds since start-up); its simulated time is
that of the "Time = " line before it, its deltaT that of the last
"deltaT = " line (printed just before "Time = " when the step adapts; nan
when the log has none).

With PIMPLE viscosityTolerance (viscosityPimpleControl) every step also
logs the outer loops it used ("PIMPLE: viscosity converged in N outer
loops: ...", "... not converged in N outer loops ...", "PIMPLE:
residualControl ended the step after N outer loops ..."): outer_loops().
"""
import collections
import re

Step = collections.namedtuple("Step", "time deltaT cpu clock")

_TIME = re.compile(r"^Time = (\S+)")
_DELTAT = re.compile(r"^deltaT = (\S+)")
_EXEC = re.compile(r"^ExecutionTime = (\S+) s\s+ClockTime = (\S+) s")
_LOOPS = re.compile(r"^\w+: (?:viscosity (?:not )?converged in|"
                    r"residualControl ended the step after) (\d+) outer loop")


def steps(path):
    """The log's steps, in order, as Step(time, deltaT, cpu, clock)."""
    out = []
    t, dt = float("nan"), float("nan")
    with open(path) as f:
        for line in f:
            m = _TIME.match(line)
            if m:
                t = float(m.group(1))
                continue
            m = _DELTAT.match(line)
            if m:
                dt = float(m.group(1))
                continue
            m = _EXEC.match(line)
            if m:
                out.append(Step(t, dt, float(m.group(1)), float(m.group(2))))
    return out


def outer_loops(path):
    """The outer loops of every step that logged them (viscosityTolerance),
    in order; empty without the control."""
    out = []
    with open(path) as f:
        for line in f:
            m = _LOOPS.match(line)
            if m:
                out.append(int(m.group(1)))
    return out
