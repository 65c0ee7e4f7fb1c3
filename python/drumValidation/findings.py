"""The thesis' findings of the parts AR, beta and Ddp of the validation
plan: our numbers and the verdicts, as rows of the report's tables.

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.
"""
import math

import drumSweep as ds

from .verdicts import differ, same, trend


def findings(part, rows, rate):
    """The thesis' findings of a part, our numbers and verdicts (rows
    sorted by the swept parameter)."""
    head = ["| finding of the thesis | ours | verdict |", "| --- | --- | --- |"]
    out = []
    if part == "AR" and len(rows) >= 2:
        rows = sorted(rows, key=lambda r: r["AR"])
        lo, hi = rows[0], rows[-1]
        hw = [r["h_wall_mean"] for r in rows]
        spread = (max(hw) - min(hw)) / (sum(hw) / len(hw))
        out.append("| h_wall depends little on AR | h_wall from %.1f to %.1f "
                   "mm over AR %s-%s (%.0f %% of the mean) | %s |"
                   % (1e3 * min(hw), 1e3 * max(hw), ds.fmt(lo["AR"]),
                      ds.fmt(hi["AR"]), 100 * spread,
                      "reproduced (within 10 %)" if spread <= 0.1 else
                      "not reproduced"))
        q = [r["h_centre_mean"] / r["h_wall_mean"] for r in (lo, hi)]
        qe = [v * math.hypot(r["h_centre_stdErr"] / r["h_centre_mean"],
                             r["h_wall_stdErr"] / r["h_wall_mean"])
              for v, r in zip(q, (lo, hi))]
        t, v = trend(q[1] - q[0], math.hypot(*qe), 1, "")
        out.append("| h_centre/h_wall grows with AR | %.3f at AR %s, %.3f at "
                   "AR %s: %s | %s |" % (q[0], ds.fmt(lo["AR"]), q[1],
                                         ds.fmt(hi["AR"]), t, v))
        wide = [r for r in rows if r["AR"] >= 0.5]
        if wide:
            dt = [r["theta_wall_mean"] - r["theta_centre_mean"] for r in wide]
            ok = all(2 <= v <= 4 for v in dt)
            out.append("| theta 2-4 deg higher at the wall than at the centre "
                       "for AR 0.5 and 1 | %s | %s |"
                       % (", ".join("AR %s: %+.2f deg" % (ds.fmt(r["AR"]), v)
                                    for r, v in zip(wide, dt)),
                          "reproduced" if ok else "not reproduced"))
        else:
            out.append("| theta 2-4 deg higher at the wall than at the centre "
                       "for AR 0.5 and 1 | AR 0.5 and 1 not run | - |")
    if part == "beta" and len(rows) >= 2:
        rows = sorted(rows, key=lambda r: r["beta"])
        lo, hi = rows[0], rows[-1]
        t, v = trend(*differ(lo, hi, "h_wall"), 1e3, "mm", falls=True)
        out.append("| h_wall falls with wall adherence | beta %s to %s: %s "
                   "| %s |" % (ds.fmt(lo["beta"]), ds.fmt(hi["beta"]), t, v))
        # the thesis' betas, 0.1 to 1: free slip (beta 0) lets the whole
        # bed slide along the cylinder, a different regime
        slipping = [r for r in rows if r["beta"] > 0]
        if len(slipping) >= 2:
            t, v = same(*differ(slipping[0], slipping[-1], "theta_centre"),
                        1, "deg")
            out.append("| theta does not change with slip (beta 0.1-1) | "
                       "theta centre, beta %s to %s: %s%s | %s |"
                       % (ds.fmt(slipping[0]["beta"]),
                          ds.fmt(slipping[-1]["beta"]), t,
                          "; free slip (beta 0): %.1f deg" % lo[
                              "theta_centre_mean"] if lo["beta"] == 0
                          else "", v))
        half = [r for r in rows if abs(r["beta"] - 0.5) < 1e-9]
        below = [r for r in rows if 0 < r["beta"] < 0.5]
        if half and below and hi["beta"] == 1:
            # saturated: the change from 0.5 to 1 is at most a fifth of
            # the change from the lower beta to 0.5
            late, late_se = differ(half[0], hi, "h_wall")
            early, _ = differ(below[0], half[0], "h_wall")
            t, _ = same(late, late_se, 1e3, "mm")
            frac = abs(late) / abs(early) if early else float("inf")
            out.append("| the slip saturates by beta 0.5 | h_wall, beta 0.5 "
                       "to 1: %s, %.0f %% of the change from beta %s to 0.5 "
                       "(%+.3g mm) | %s |"
                       % (t, 100 * frac, ds.fmt(below[0]["beta"]),
                          1e3 * early, "reproduced (at most a fifth)"
                          if frac <= 0.2 else "not reproduced"))
        if lo.get("axial") and hi.get("axial"):
            a0 = abs(lo["axial"][0]) + abs(lo["axial"][1])
            a1 = abs(hi["axial"][0]) + abs(hi["axial"][1])
            out.append("| the axial surface flow is stronger with more "
                       "adherence | upper + lower magnitude %.2f mm/s at "
                       "beta %s, %.2f at beta %s | %s |"
                       % (1e3 * a0, ds.fmt(lo["beta"]), 1e3 * a1,
                          ds.fmt(hi["beta"]), "reproduced" if a1 > a0 else
                          "not reproduced"))
    if part == "Ddp" and rows:
        ref = [r for r in rate if abs(r["rpm"] - 5) < 1e-9]
        if ref:
            for o, scale, unit in (("theta_centre", 1, "deg"),
                                   ("h_centre", 1e3, "mm"),
                                   ("h_wall", 1e3, "mm")):
                t, v = same(*differ(ref[0], rows[0], o), scale, unit)
                out.append("| D/d_p 2500 within the error bars of 1000: %s "
                           "| %s | %s |" % (o, t, v))
    return head + out if out else []

