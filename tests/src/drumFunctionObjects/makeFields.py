#!/usr/bin/python3
"""Synthetic fields with known drum observables (tests/src/drumFunctionObjects).

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.

usage: makeFields.py CASE [--angle DEG] [--times t1,t2,...] [--rigid T]

Reads the cell centres (CASE/0/C, from postProcess -func writeCellCentres)
and writes, for every time t of --times, the drum-frame fields of a lab-frame
state that is the same at all times (the drum turned by theta = Omega t, rpm
from constant/rotatingFrameProperties, axis z through the origin):

- free surface: the lab line y = c + tan(A) x (angle A to the horizontal,
  gravity -y), alpha = clip(0.5 - eta/delta, 0, 1), eta the signed distance
  above the line (linear across the surface);
- lab velocity u_lab = a_u (h0 - d) t_down, d = -eta the depth, t_down the
  downhill unit tangent: zero crossing at depth h0 exactly;
- drum-frame U = R(-theta) u_lab - w x r (linear in x);
- I = i0 + i1 d (inertial number, linear).

--blob adds a drop of grains in the air (alpha = 1 in a disc), --bubble
an air pocket in the bed (alpha = 0 in a disc). --bump A,W raises the
surface by A exp(-(s/W)^2), s the distance along the surface from the
normal line through the axis, and the velocity follows the local depth
(its zero lies h0 below the raised surface). --u-normal and --u-axial add
constant lab-frame components along the surface normal and the axis.
At the time --rigid the drum-frame U is zero (rigid rotation with the drum).
The expected observables go to CASE/expected.json.
"""
import argparse
import json
import math
import os
import sys

import numpy as np

from foamFields import read_internal_field

HEADER = """FoamFile
{
    version     2.0;
    format      ascii;
    class       %s;
    location    "%s";
    object      %s;
}
"""


def write_field(path, cls, time, name, dims, values, boundary):
    if values.ndim == 1:
        body = "\n".join("%.17g" % v for v in values)
        kind = "scalar"
    else:
        body = "\n".join("(%.17g %.17g %.17g)" % tuple(v) for v in values)
        kind = "vector"
    with open(path, "w") as f:
        f.write(HEADER % (cls, time, name))
        f.write("dimensions      %s;\n\n" % dims)
        f.write("internalField   nonuniform List<%s>\n%d\n(\n%s\n)\n;\n\n"
                % (kind, len(values), body))
        f.write("boundaryField\n{\n%s\n}\n" % boundary)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("case")
    p.add_argument("--angle", type=float, default=25.0)
    p.add_argument("--c", type=float, default=0.005,
                   help="height of the surface line above the axis at x=0")
    p.add_argument("--delta", type=float, default=0.03,
                   help="width of the alpha ramp across the surface (m)")
    p.add_argument("--h0", type=float, default=0.02)
    p.add_argument("--au", type=float, default=10.0)
    p.add_argument("--times", default="0.3,0.6,0.9")
    p.add_argument("--rigid", type=float, default=1.2)
    p.add_argument("--rpm", type=float, default=10.0)
    p.add_argument("--blob", default=None,
                   help="x,y,r: a drop of grains (alpha = 1) of radius r "
                   "at the lab point (x, y)")
    p.add_argument("--bump", default=None,
                   help="A,W: the surface raised by A exp(-(s/W)^2) (m)")
    p.add_argument("--u-normal", type=float, default=0.0,
                   help="constant lab velocity along the surface normal")
    p.add_argument("--u-axial", type=float, default=0.0,
                   help="constant lab velocity along the axis")
    p.add_argument("--bubble", default=None,
                   help="x,y,r: an air pocket (alpha = 0) of radius r at the "
                   "lab point (x, y)")
    a = p.parse_args()

    C = read_internal_field(os.path.join(a.case, "0", "C"))
    omega = a.rpm * 2 * math.pi / 60
    b = math.tan(math.radians(a.angle))
    N = math.sqrt(1 + b * b)
    up = np.array([0.0, 1.0, 0.0])
    eh = np.array([1.0, 0.0, 0.0])
    n = (up - b * eh) / N
    t_down = -(eh + b * up) / N
    lam = a.c / N                      # distance of the surface from the axis
    wvec = np.array([0.0, 0.0, omega])

    wall_u = ("    wall { type partialSlip; valueFraction uniform 0.1; "
              "value uniform (0 0 0); }\n"
              "    endWall { type partialSlip; valueFraction uniform 0.1; "
              "value uniform (0 0 0); }\n"
              "    centrePlane { type symmetry; }")
    wall_s = ("    wall { type zeroGradient; }\n"
              "    endWall { type zeroGradient; }\n"
              "    centrePlane { type symmetry; }")

    times = [float(t) for t in a.times.split(",") if t] + [a.rigid]
    bumpA, bumpW = (float(v) for v in a.bump.split(",")) if a.bump \
        else (0.0, 1.0)
    u_surf = a.au * a.h0
    expected = {"angle": a.angle, "lambda": lam, "h0": a.h0,
                "u_mid": u_surf, "omega": omega, "bump": bumpA,
                "u_axial": a.u_axial, "times": {}}
    for t in times:
        th = omega * t
        R = np.array([[math.cos(th), -math.sin(th), 0],
                      [math.sin(th), math.cos(th), 0], [0, 0, 1.0]])
        xl = C @ R.T                           # lab positions
        # height above the (local) surface
        eta = xl @ n - lam - bumpA * np.exp(-((xl @ t_down) / bumpW)**2)
        alpha = np.clip(0.5 - eta / a.delta, 0.0, 1.0)
        if a.blob:
            bx, by, br = (float(v) for v in a.blob.split(","))
            alpha[np.hypot(xl[:, 0] - bx, xl[:, 1] - by) < br] = 1.0
        if a.bubble:
            bx, by, br = (float(v) for v in a.bubble.split(","))
            alpha[np.hypot(xl[:, 0] - bx, xl[:, 1] - by) < br] = 0.0
        depth = -eta
        if t == a.rigid:
            U = np.zeros_like(C)
            # rigid rotation: zero at the axis, the local surface lam + A
            # above it
            exp = {"theta": a.angle, "h": lam + bumpA,
                   "u_mid": omega * (lam + bumpA),
                   "u_abs": omega * (lam + bumpA), "u_axial": 0.0}
        else:
            ul = a.au * (a.h0 - depth)[:, None] * t_down[None, :] \
                + a.u_normal * n[None, :] \
                + a.u_axial * np.array([0.0, 0.0, 1.0])[None, :]
            U = ul @ R - np.cross(wvec, C)     # R^T u_lab - w x r
            exp = {"theta": a.angle, "h": a.h0, "u_mid": u_surf,
                   "u_abs": math.sqrt(u_surf**2 + a.u_normal**2
                                      + a.u_axial**2),
                   "u_axial": a.u_axial}
        I = 0.1 + 5.0 * depth
        name = "%g" % t
        d = os.path.join(a.case, name)
        os.makedirs(d, exist_ok=True)
        write_field(os.path.join(d, "alpha.grains"), "volScalarField", name,
                    "alpha.grains", "[0 0 0 0 0 0 0]", alpha, wall_s)
        write_field(os.path.join(d, "U"), "volVectorField", name, "U",
                    "[0 1 -1 0 0 0 0]", U, wall_u)
        write_field(os.path.join(d, "I"), "volScalarField", name, "I",
                    "[0 0 0 0 0 0 0]", I, wall_s)
        expected["times"][name] = exp
    with open(os.path.join(a.case, "expected.json"), "w") as f:
        json.dump(expected, f, indent=1)


if __name__ == "__main__":
    sys.exit(main())
