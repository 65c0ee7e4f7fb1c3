#!/usr/bin/python3
"""Check the drumObservables output of the synthetic case against the exact
observables written by makeFields.py (tests/src/drumFunctionObjects).

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.

usage: checkObservables.py CASE [NAME]    (exit 1 on any failed check)

Tolerances (the fields are linear in space near the surface, so the method
is exact up to round-off; the tolerances are the brief's):
- theta within 0.1 deg (centre, wall, every layer, every time);
- h within 1% of the smallest in-plane cell spacing of the mesh (3.8 mm:
  the radial spacing of the O-grid, (R - 0.5 R) / 13) = 3.8e-5 m;
- u_mid (tangential, down the slope), u_abs (|u|) and u_axial within 1e-6
  relative (of u_mid);
- with a bump of the surface (makeFields --bump), whose fields are not
  linear along the surface and which moves the fitted line (measured:
  theta by 0.16-0.32 deg, the line up by 4.6 of the bump's 8 mm): theta
  within 0.5 deg, h within 2 % of the cell spacing, the velocities within
  3e-3 of u_mid, the local surface (d_surface of the profiles) at least
  0.3 bump above the fitted line, its alpha 0.5, and I within 1e-3 (I
  rises by 5 per metre of depth);
- rigid rotation (drum-frame U = 0): u_lab = w x r within 1e-10 m/s at
  every profile sample; h = distance of the surface from the axis;
- surface points on the exact line within 1e-9 m; I on the profile within
  1e-9 of its linear field (more than two cells from the cylinder
  wall); alpha = 0.5 at the surface point within 1e-9;
- summary: parameters of the case, the window (0.1 rev at 10 rpm = 0.6 s:
  t = 0.6, 0.9, 1.2) and mean / std of every column equal to the
  time-weighted ones of the history rows in the window (each sample
  standing for the times nearer to it than to its neighbours; computed
  here) within 1e-9 relative; 3 samples are too few for a standard error
  (null) and a steady verdict (false).
"""
import json
import math
import os
import sys

import numpy as np

import drumObservables as dob

failures = []


def check(name, value, expected, tol):
    err = abs(value - expected)
    ok = err <= tol
    print("%s: %s = %.12g (expected %.12g, |error| %.3g, tolerance %.3g)"
          % ("ok" if ok else "FAILED", name, value, expected, err, tol))
    if not ok:
        failures.append(name)


def main():
    case = sys.argv[1]
    fo = sys.argv[2] if len(sys.argv) > 2 else "drumObservables"
    out = os.path.join(case, "postProcessing", fo)
    exp = json.load(open(os.path.join(case, "expected.json")))
    omega = exp["omega"]
    dx = (0.1 - 0.05) / 13
    bump = exp.get("bump", 0.0)
    htol = (0.02 if bump else 0.01) * dx
    utol = 3e-3 if bump else 1e-6
    thtol = 0.5 if bump else 0.1

    hist = np.loadtxt(os.path.join(out, "0", "drumObservables.dat"),
                      comments="#", ndmin=2)
    times = sorted(exp["times"], key=float)
    check("history rows", len(hist), len(times), 0)
    b = math.tan(math.radians(exp["angle"]))
    c = exp["lambda"] * math.sqrt(1 + b * b)

    for row in hist:
        tname = "%g" % row[0]
        e = exp["times"][tname]
        for j, where in ((0, "centre"), (1, "wall")):
            check("t=%s theta_%s" % (tname, where), row[1 + j], e["theta"],
                  thtol)
            check("t=%s h_%s" % (tname, where), row[3 + j], e["h"], htol)
            check("t=%s u_mid_%s" % (tname, where), row[5 + j], e["u_mid"],
                  utol * e["u_mid"])
            check("t=%s u_abs_%s" % (tname, where), row[7 + j], e["u_abs"],
                  utol * e["u_mid"])
            check("t=%s u_axial_%s" % (tname, where), row[9 + j],
                  e["u_axial"], utol * e["u_mid"])

        d = os.path.join(out, tname)
        z = np.loadtxt(os.path.join(d, "zProfile.dat"), ndmin=2)
        check("t=%s layers" % tname, len(z), 4, 0)
        check("t=%s max |theta(z) - theta|" % tname,
              np.max(np.abs(z[:, 1] - e["theta"])), 0, thtol)
        check("t=%s max |h(z) - h|" % tname, np.max(np.abs(z[:, 2] - e["h"])),
              0, htol)
        check("t=%s max |mean surface u_z - u_axial|" % tname,
              np.max(np.abs(z[:, 4] - e["u_axial"])), 0, 1e-12)

        for where in ("centre", "wall"):
            s = np.loadtxt(os.path.join(d, "surface_%s.xy" % where), ndmin=2)
            if not bump:
                res = np.max(np.abs(s[:, 1] - (c + b * s[:, 0])))
                check("t=%s %s surface points (%d) off the line"
                      % (tname, where, len(s)), res, 0, 1e-9)
            p = np.loadtxt(os.path.join(d, "profile_%s.xy" % where), ndmin=2)
            dS = dob.profile(out, tname, where)["d_surface"]
            check("t=%s %s profile alpha at the local surface d = %.6g"
                  % (tname, where, dS),
                  np.interp(dS, p[:, 0], p[:, 10]), 0.5, 1e-9)
            if bump:
                check("t=%s %s local surface above the fitted line by at "
                      "least 0.3 bump (%.3g m)" % (tname, where, bump),
                      max(0.0, 0.3 * bump + dS), 0, 0)
            else:
                check("t=%s %s local surface on the fitted line"
                      % (tname, where), dS, 0, 1e-9)
            check("t=%s %s profile first sample above the fitted line"
                  % (tname, where), max(0.0, p[0, 0]), 0, 0)
            if p.shape[1] > 11:
                # away from the cylinder wall (two cells), where the
                # zero-gradient wall values enter the least-squares gradient
                # and in the grains (alpha >= alphaBed 0.9): above, in the
                # air and the diffuse surface, I is written as nan
                inner = (np.hypot(p[:, 1], p[:, 2]) < 0.1 - 2 * 0.05 / 13) \
                    & (p[:, 10] >= 0.9)
                # I is linear in the depth below the local surface
                check("t=%s %s profile max |I - (0.1 + 5 d)| (%d samples)"
                      % (tname, where, inner.sum()),
                      np.max(np.abs(p[inner, 11]
                                    - (0.1 + 5 * (p[inner, 0] - dS)))),
                      0, 1e-3 if bump else 1e-9)
                air = p[:, 10] < 0.9
                check("t=%s %s profile: finite I where alpha < 0.9 (of %d)"
                      % (tname, where, air.sum()),
                      np.isfinite(p[air, 11]).sum() if air.any() else 1,
                      0, 0)
            if float(tname) == max(float(t) for t in times) and not bump:
                x = p[:, 1:4]
                u = p[:, 4:7]
                wxr = np.cross(np.array([0, 0, omega]), x)
                check("t=%s %s rigid rotation max |u_lab - w x r| (%d samples)"
                      % (tname, where, len(p)), np.max(np.abs(u - wxr)), 0,
                      1e-10)

        surf = np.loadtxt(os.path.join(d, "surface.xy"), ndmin=2)
        check("t=%s surface table max |u_z - u_axial|" % tname,
              np.max(np.abs(surf[:, 6] - e["u_axial"])), 0, 1e-12)

    # Summary
    summ = json.load(open(os.path.join(out, "summary")))
    check("summary D", summ["D"], 0.2, 1e-9)
    check("summary W", summ["W"], 0.02, 1e-12)
    check("summary AR", summ["AR"], 0.1, 1e-9)
    check("summary dp", summ["dp"], 0.5e-3, 1e-15)
    check("summary D_dp", summ["D_dp"], 400, 1e-6)
    check("summary Omega", summ["Omega"], omega, 1e-12)
    check("summary rpm", summ["rpm"], 10, 1e-9)
    check("summary Fr", summ["Fr"], omega**2 * 0.1 / 9.81, 1e-9)
    check("summary beta", summ["beta"], 0.1, 1e-12)
    tEnd = hist[-1, 0]
    window = (tEnd - hist[:, 0]) * omega / (2 * math.pi) <= 0.1 * (1 + 1e-9)
    check("summary windowSamples", summ["windowSamples"], int(window.sum()), 0)
    check("summary windowStart", summ["windowStart"], hist[window, 0][0],
          1e-12)
    names = ["theta_centre", "theta_wall", "h_centre", "h_wall",
             "u_mid_centre", "u_mid_wall", "u_abs_centre", "u_abs_wall",
             "u_axial_centre", "u_axial_wall"]
    tw = hist[window, 0]
    mid = 0.5 * (tw[1:] + tw[:-1])
    w = np.r_[mid, tw[-1]] - np.r_[tw[0], mid]
    for j, n in enumerate(names):
        col = hist[window, 1 + j]
        mean = (w * col).sum() / w.sum()
        std = math.sqrt((w * (col - mean)**2).sum() / w.sum())
        scale = max(abs(mean), abs(col).max(), 1e-300)
        check("summary %s time-weighted mean" % n, summ[n]["mean"], mean,
              1e-9 * scale)
        check("summary %s time-weighted std" % n, summ[n]["std"], std,
              1e-9 * scale)
        check("summary %s stdErr is null (3 samples)" % n,
              0 if summ[n]["stdErr"] is None else 1, 0, 0)
        check("summary %s not steady (3 samples)" % n,
              0 if summ[n]["steady"] is False else 1, 0, 0)
    check("summary steady is false", 0 if summ["steady"] is False else 1,
          0, 0)

    if failures:
        print("FAILED checks: %s" % ", ".join(failures))
        return 1
    print("all %s checks passed" % "drumObservables")
    return 0


if __name__ == "__main__":
    sys.exit(main())
