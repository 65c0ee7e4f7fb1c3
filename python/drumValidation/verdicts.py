"""The thesis' numbers and the verdicts of the validation report: our
numbers with their standard errors, the power-law exponents against
Omega and whether a finding is reproduced.

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.
"""
import math

import drumSweep as ds

MU_S = 0.364
H_EXPONENT = 0.37          # Felix et al. 2007; the thesis
THETA_EXPONENT = 0.65      # the thesis, at high Omega


def pm(r, o, scale=1.0, digits=3):
    """Observable o of row r as "mean +- standard error" (scaled; digits
    significant), "-" without a finite mean."""
    m, e = r.get(o + "_mean"), r.get(o + "_stdErr")
    if m is None or not math.isfinite(m):
        return "-"
    err = ("%.*g" % (2, scale * e)) if e is not None and math.isfinite(e) \
        else "?"
    return "%.*g +- %s" % (digits, scale * m, err)



def fit(rows, o, rpm_min=0.0):
    """The power-law fit of observable o against Omega over the rows at
    rpm_min and above (drumSweep.fit_power_law)."""
    use = [r for r in rows if r["rpm"] >= rpm_min]
    return ds.fit_power_law([r["Omega"] for r in use],
                            [r[o + "_mean"] for r in use])


def exponent(f):
    """A fit's exponent as "n +- stdErr (k rates)"."""
    if not f:
        return "not fitted (fewer than 2 rates)"
    return "%.3f +- %s (%d rates)" % (
        f["n"], "?" if f["n_stderr"] is None else "%.3f" % f["n_stderr"],
        f["points"])


def verdict_exponent(f, goal, tol=0.05):
    """Whether a fitted exponent reproduces goal: within tol with a
    standard error within tol, or consistent, or not."""
    if not f or f["n_stderr"] is None:
        return "not decided (fewer than 3 rates)"
    d, se = abs(f["n"] - goal), f["n_stderr"]
    if d <= tol and se <= tol:
        return "reproduced (within %.2f)" % tol
    if d <= 2 * se:
        return "consistent, not resolved (standard error %.3f > %.2f)" \
            % (se, tol)
    if se > 0:
        return "not reproduced (%.1f standard errors off)" % (d / se)
    return "not reproduced (%.3f off)" % d


def ratio_verdict(ratio, se):
    """h_centre/h_wall above 1 and growing from the lowest rate to the
    highest, each beyond twice its standard error."""
    if not ratio:
        return "not run"
    above = all(v - 2 * e > 1 for v, e in zip(ratio, se))
    if len(ratio) < 2:
        return "above 1: %s; growth: one rate only" % ("yes" if above
                                                        else "no")
    d = ratio[-1] - ratio[0]
    de = math.hypot(se[-1], se[0])
    growth = ("reproduced" if d > 2 * de else
              "not resolved (%.3f +- %.3f)" % (d, de) if d > -2 * de
              else "not reproduced (falls by %.3f +- %.3f)" % (-d, de))
    resolved = sum(v - 2 * e > 1 for v, e in zip(ratio, se))
    if above:
        level = "reproduced"
    elif all(v + 2 * e > 1 for v, e in zip(ratio, se)):
        # no rate below 1 beyond its error bar: the wide bars decide
        level = "not resolved (above 1 beyond 2 standard errors at %d " \
            "of %d rates)" % (resolved, len(ratio))
    else:
        level = "not reproduced"
    return "above 1: %s; growth: %s" % (level, growth)



def differ(r1, r2, o):
    """r2 - r1 of observable o and its standard error."""
    return (r2[o + "_mean"] - r1[o + "_mean"],
            math.hypot(r1[o + "_stdErr"], r2[o + "_stdErr"]))


def trend(d, e, scale, unit, falls=False):
    """Verdict of a change d +- e that should be positive (or negative)."""
    sign = -1 if falls else 1
    text = "%+.3g +- %.2g %s" % (scale * d, scale * e, unit)
    if sign * d > 2 * e:
        return text, "reproduced"
    if sign * d < -2 * e:
        return text, "not reproduced (the opposite)"
    return text, "not resolved (within 2 standard errors)"


def same(d, e, scale, unit):
    """Verdict of a change d +- e that should be nil (within 2 standard
    errors)."""
    text = "%+.3g +- %.2g %s" % (scale * d, scale * e, unit)
    return text, ("reproduced" if abs(d) <= 2 * e else
                  "not reproduced (%.1f standard errors)" % (abs(d) / e))

