"""Read the output of the drumObservables function object and fit the
radial velocity profiles (bin/plotDrumObservables, sweeps, tests).

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.

Layout (postProcessing/<name>/):
    <startTime>/drumObservables.dat      time histories (one per start time)
    <time>/surface.xy, surface_centre.xy, surface_wall.xy,
    <time>/profile_centre.xy, profile_wall.xy, zProfile.dat
    summary                              JSON: means, parameters
"""
import glob
import json
import os

import numpy as np

COLUMNS = ["time", "theta_centre", "theta_wall", "h_centre", "h_wall",
           "u_mid_centre", "u_mid_wall", "u_abs_centre", "u_abs_wall",
           "u_axial_centre", "u_axial_wall"]


def _is_number(name):
    try:
        float(name)
        return True
    except ValueError:
        return False


def output_dir(case, name=None):
    """postProcessing/<name> of the case; without a name the one directory
    holding a drumObservables.dat history."""
    base = os.path.join(case, "postProcessing")
    if name:
        return os.path.join(base, name)
    hits = sorted(set(os.path.dirname(os.path.dirname(p)) for p in
                      glob.glob(os.path.join(base, "*", "*",
                                             "drumObservables*.dat"))))
    if not hits:
        raise FileNotFoundError("no drumObservables output in %s" % base)
    if len(hits) > 1:
        raise ValueError("several drumObservables outputs, name one: %s"
                         % ", ".join(os.path.basename(h) for h in hits))
    return hits[0]


def history(out):
    """All history rows (every start time, later starts replace the rows
    from that time on), as a dict of numpy columns."""
    files = glob.glob(os.path.join(out, "*", "drumObservables*.dat"))
    files.sort(key=lambda p: float(os.path.basename(os.path.dirname(p))))
    rows = np.empty((0, len(COLUMNS)))
    for f in files:
        data = np.loadtxt(f, comments="#", ndmin=2)
        if data.size == 0:
            continue
        # Files of earlier versions have the first 7 columns only
        full = np.full((len(data), len(COLUMNS)), np.nan)
        n = min(data.shape[1], len(COLUMNS))
        full[:, :n] = data[:, :n]
        rows = np.vstack([rows[rows[:, 0] < full[0, 0]], full])
    return {c: rows[:, j] for j, c in enumerate(COLUMNS)}


def output_times(out, what="profile_centre.xy"):
    """Times (names) with the file `what`, sorted."""
    names = [d for d in os.listdir(out) if _is_number(d)
             and os.path.isfile(os.path.join(out, d, what))]
    return sorted(names, key=float)


def profile(out, time, where="centre"):
    """Profile along the normal line: dict of columns d, x, y, z, ux, uy,
    uz, ut, un, magU, alpha (and I), and the header values theta, h,
    u_mid."""
    path = os.path.join(out, time, "profile_%s.xy" % where)
    meta = {}
    with open(path) as f:
        lines = [next(f) for _ in range(3)]
    words = lines[1].lstrip("#").split()
    for k, v in zip(words[0::2], words[1::2]):
        meta[k] = float(v)
    names = lines[2].lstrip("#").split()
    names = ["magU" if n == "mag(u)" else n.replace("u_", "u") for n in names]
    data = np.loadtxt(path, comments="#", ndmin=2)
    cols = {n: data[:, j] for j, n in enumerate(names)}
    cols.update(meta)
    return cols


def surface(out, time, where="centre"):
    """Free-surface profile s, y (lab frame, from the axis)."""
    data = np.loadtxt(os.path.join(out, time, "surface_%s.xy" % where),
                      comments="#", ndmin=2)
    return data[:, 0], data[:, 1]


def summary(out):
    with open(os.path.join(out, "summary")) as f:
        return json.load(f)


def fit_profile(d, u, h):
    """Fits of the flowing layer 0 <= d <= h of the velocity along the
    surface (sign of the surface value taken as positive):

        thesis:  u = U_top [1 - a d^1.5]        (d = r - r_top)
        linear:  u = U_top [1 - d / h_lin]

    Returns dict(thesis=(U_top, a, rms), linear=(U_top, h_lin, rms)) or
    None when fewer than 3 samples lie in the layer."""
    d = np.asarray(d, float)
    u = np.asarray(u, float)
    if len(u) == 0 or not np.isfinite(h):
        return None
    u = u * np.sign(u[0] if u[0] != 0 else 1.0)
    m = (d >= 0) & (d <= h)
    if m.sum() < 3:
        return None
    out = {}
    A = np.vstack([np.ones(m.sum()), d[m] ** 1.5]).T
    p, *_ = np.linalg.lstsq(A, u[m], rcond=None)
    rms = np.sqrt(np.mean((A @ p - u[m]) ** 2))
    out["thesis"] = (p[0], -p[1] / p[0] if p[0] else np.nan, rms)
    A = np.vstack([np.ones(m.sum()), d[m]]).T
    q, *_ = np.linalg.lstsq(A, u[m], rcond=None)
    rms = np.sqrt(np.mean((A @ q - u[m]) ** 2))
    out["linear"] = (q[0], -q[0] / q[1] if q[1] else np.nan, rms)
    return out
