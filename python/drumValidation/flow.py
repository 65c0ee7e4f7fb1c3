"""The flow structure of one case (the report's rows (f) and (g)): the
near-wall peak of the surface velocity, the axial surface flow and the
exponential decay of the velocity in the rigidly rotating bed, from the
profiles drumObservables writes at the written times of its window.

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.
"""
import json
import math
import os

import drumSweep as ds
import foamCase


def window_times(case):
    """The written times of drumObservables' output within the case's
    averaging window (postProcessing/drumObservables/<time>/)."""
    summary = json.load(open(ds.summary_path(case)))
    base = os.path.join(case, "postProcessing", "drumObservables")
    return summary, [os.path.join(base, d) for d in foamCase.time_dirs(base)
                     if summary["windowStart"] - 1e-9 <= float(d)
                     <= summary["windowEnd"] + 1e-9]


def mean_err(values):
    """Mean and standard error (the written times as independent)."""
    n = len(values)
    if n == 0:
        return float("nan"), float("nan")
    m = sum(values) / n
    if n < 2:
        return m, float("nan")
    var = sum((v - m)**2 for v in values) / (n - 1)
    return m, math.sqrt(var / n)


def bed_decay(case, layer="centre"):
    """(g) The velocity relative to rigid rotation, |u_lab - Omega x r|,
    below the flowing layer along the normal line through the axis, fitted
    by ln|u_rel| = c - s/lambda (s the depth below the sign change of the
    tangential velocity; from there until |u_rel| has fallen to 1 % of its
    value there, and not nearer the cylinder wall than 10 % of the radius,
    where the wall slip takes over). Per written time of the window:
    lambda, the fit's R^2 and the decades it spans, and the creep left
    deeper down (the median |u_rel| beyond half the radius, over Omega R).
    Returns (lambda mean, its stdErr, R^2 mean, decades mean, times,
    creep mean)."""
    import numpy as np
    summary, dirs = window_times(case)
    omega, R = summary["Omega"], 0.5 * summary["D"]
    lam, r2, dec, floor = [], [], [], []
    for d in dirs:
        path = os.path.join(d, "profile_%s.xy" % layer)
        if not os.path.isfile(path):
            continue
        a = np.loadtxt(path, comments="#")
        depth, x, y, ux, uy, ut = a[:, 0], a[:, 1], a[:, 2], a[:, 4], \
            a[:, 5], a[:, 7]
        alpha = a[:, 10]
        # the sign change of u_t inside the grains: the flowing layer's base
        inside = np.where((alpha > 0.5) & (np.sign(ut) != np.sign(ut[alpha >
                                                                 0.5][0])))[0]
        if len(inside) == 0:
            continue
        k0 = inside[0]
        rel = np.hypot(ux + omega * y, uy - omega * x)
        sel = np.arange(len(depth)) >= k0
        sel &= np.hypot(x, y) < 0.9 * R
        sel &= (alpha > 0.99) & (rel > 0)
        if sel.sum() < 5:
            continue
        # the creep below: |u_rel| halfway between the axis and the wall
        # of the line's deep part, relative to Omega R
        deep = sel & (np.hypot(x, y) > 0.5 * R) & (depth > depth[k0])
        if deep.any():
            floor.append(float(np.median(rel[deep])) / (omega * R))
        # the decay: down to 1 % of |u_rel| at the layer's base
        below = np.where(sel & (rel < 0.01 * rel[sel][0]))[0]
        if len(below):
            sel &= np.arange(len(depth)) < below[0]
        if sel.sum() < 5:
            continue
        s_ = depth[sel] - depth[k0]
        ln = np.log(rel[sel])
        A = np.vstack([np.ones_like(s_), s_]).T
        coef, res, _, _ = np.linalg.lstsq(A, ln, rcond=None)
        fit = A @ coef
        ss = float(np.sum((ln - ln.mean())**2))
        if coef[1] >= 0 or ss == 0:
            continue
        lam.append(-1.0 / coef[1])
        r2.append(1 - float(np.sum((ln - fit)**2)) / ss)
        dec.append((ln.max() - ln.min()) / math.log(10))
    m, e = mean_err(lam)
    return m, e, mean_err(r2)[0], mean_err(dec)[0], len(lam), \
        mean_err(floor)[0]


def near_wall_peak(case):
    """(f) The layers' u_mid along the axis (zProfile.dat) and the axial
    velocity of the free surface (surface.xy: every layer's alpha = 0.5
    points, lab frame) over the written times of the window: the largest
    u_mid(z)/u_mid(centre) and its z / half width; the mean axial velocity
    of the upper and the lower half of each layer's surface points (above
    and below their median height), averaged over the layers off the
    centre plane. Returns a dict of (mean, stdErr over the times)."""
    import numpy as np
    summary, dirs = window_times(case)
    ratios, where, upper, lower = [], [], [], []
    for d in dirs:
        path = os.path.join(d, "zProfile.dat")
        if os.path.isfile(path):
            a = np.atleast_2d(np.loadtxt(path, comments="#"))
            k = int(np.argmax(a[:, 3]))
            ratios.append(float(a[k, 3] / a[0, 3]))
            where.append(float(a[k, 0] / (0.5 * summary["W"])))
        path = os.path.join(d, "surface.xy")
        if os.path.isfile(path):
            a = np.atleast_2d(np.loadtxt(path, comments="#"))
            layers = np.unique(a[:, 0])
            up, lo = [], []
            for layer in layers[1:]:          # off the centre plane
                m = a[:, 0] == layer
                y_mid = np.median(a[m, 2])
                if (m & (a[:, 2] > y_mid)).any() and \
                        (m & (a[:, 2] < y_mid)).any():
                    up.append(a[m & (a[:, 2] > y_mid), 6].mean())
                    lo.append(a[m & (a[:, 2] < y_mid), 6].mean())
            if up:
                upper.append(float(np.mean(up)))
                lower.append(float(np.mean(lo)))
    return {"times": len(ratios), "ratio": mean_err(ratios),
            "where": mean_err(where)[0], "upper": mean_err(upper),
            "lower": mean_err(lower), "surfaceTimes": len(upper)}


def axial_of(case):
    """(upper, lower) mean axial surface velocity of a case, or None."""
    try:
        f = near_wall_peak(case)
    except (OSError, KeyError, ValueError):
        return None
    return (f["upper"][0], f["lower"][0]) if f["surfaceTimes"] else None



def flow_structure(case):
    """Report rows (f) and (g) of one case (the thesis' 5 rpm drum)."""
    try:
        return flow_structure_rows(case)
    except (OSError, KeyError, ValueError) as e:
        return ["### (f, g) Flow structure at 5 rpm", "",
                "Not available: %s." % e, ""]


def flow_structure_rows(case):
    """Report rows (f) and (g) of one case; OSError, KeyError or ValueError
    where its profiles or summary are missing or do not parse."""
    out = ["### (f, g) Flow structure at 5 rpm (%s)" % os.path.basename(case),
           "", "| finding of the thesis | ours (written times of the window)"
           " | verdict |", "| --- | --- | --- |"]
    f = near_wall_peak(case)
    if f["times"]:
        (rm, re_), wz = f["ratio"], f["where"]
        peak = rm - 2 * re_ > 1 and wz > 0.5
        out.append("| a near-wall peak of the surface velocity about 5 %% "
                   "above the centre | largest u_mid(z)/u_mid(centre) %.3f "
                   "+- %.3f at z = %.2f of the half width (%d times) | %s |"
                   % (rm, re_, wz, f["times"], "reproduced" if peak else
                      "not reproduced: the surface is fastest at the centre"
                      " plane" if wz < 0.25 else "not resolved"))
    if f["surfaceTimes"]:
        (um, ue), (lm, le) = f["upper"], f["lower"]
        ok = um + 2 * ue < 0 < lm - 2 * le
        out.append("| axial surface flow: to the centre in the upper part, "
                   "to the wall in the lower part | mean axial velocity of "
                   "the surface's upper half %.2g +- %.1g m/s, lower half "
                   "%.2g +- %.1g m/s (towards the end wall > 0; the layers "
                   "off the centre plane, %d times) | %s |"
                   % (um, ue, lm, le, f["surfaceTimes"],
                      "reproduced" if ok else "not reproduced"))
    lam, lam_e, r2, dec, n, creep = bed_decay(case)
    if n:
        exp_ok = r2 >= 0.95 and dec >= 1
        dp = json.load(open(ds.summary_path(case)))["dp"]
        out.append("| the velocity decays exponentially in the rigidly "
                   "rotating bed | u_rel = u - Omega x r below the flowing layer: "
                   "decay length %.2f +- %.2f mm (%.1f d_p), R^2 %.3f of "
                   "ln(u_rel) linear in depth over %.1f decades (%d times); "
                   "deeper, a creep of %.1e Omega R | %s |"
                   % (1e3 * lam, 1e3 * lam_e, lam / dp, r2, dec, n, creep,
                      "reproduced" if exp_ok else
                      "roughly (R^2 below 0.95)" if r2 >= 0.8 else
                      "not reproduced"))
    return out + [""]

