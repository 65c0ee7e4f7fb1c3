"""The sweep's table: sweep.csv (write, read), the power-law fits y = c
Omega^n per (AR, beta) group and the Markdown table that drumSweep prints.

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.
"""
import csv
import math

import numpy as np

from .names import COLUMNS, OBSERVABLES, fmt


def fit_power_law(x, y):
    """Least-squares fit of log y = log c + n log x over the points with
    finite positive x and y.  Returns dict(n, c, n_stderr, points) (n_stderr
    is None below 3 points) or None when fewer than 2 distinct x remain."""
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    m = np.isfinite(x) & np.isfinite(y) & (x > 0) & (y > 0)
    if len(np.unique(x[m])) < 2:
        return None
    lx, ly = np.log(x[m]), np.log(y[m])
    A = np.vstack([np.ones_like(lx), lx]).T
    p, *_ = np.linalg.lstsq(A, ly, rcond=None)
    k = int(m.sum())
    stderr = None       # JSON has no nan
    if k > 2:
        r = ly - A @ p
        s2 = float(r @ r) / (k - 2)
        cov = s2 * np.linalg.inv(A.T @ A)
        stderr = math.sqrt(max(cov[1, 1], 0.0))
    return {"n": float(p[1]), "c": float(math.exp(p[0])),
            "n_stderr": stderr, "points": k}



def _cell(v):
    if isinstance(v, float):
        return "nan" if not math.isfinite(v) else "%.10g" % v
    return str(v)


def write_csv(rows, path):
    """The rows as sweep.csv at path (the columns COLUMNS, nan where a
    row has no value)."""
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(COLUMNS)
        for r in rows:
            w.writerow([_cell(r.get(c, float("nan"))) for c in COLUMNS])


def read_csv(path):
    """Rows of sweep.csv as dicts (numbers as floats, text as str)."""
    rows = []
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            d = {}
            for k, v in r.items():
                if k in ("name", "status", "message"):
                    d[k] = v
                else:
                    d[k] = float(v)
            rows.append(d)
    return rows


# ---------------------------------------------------------------------------
# Fits and plots over the table
# ---------------------------------------------------------------------------

def groups(rows):
    """The ok rows grouped by (AR, beta), sorted by Omega."""
    out = {}
    for r in rows:
        if r["status"] != "ok":
            continue
        key = (round(r["AR"], 9), round(r["beta"], 9))
        out.setdefault(key, []).append(r)
    for k in out:
        out[k].sort(key=lambda r: r["Omega"])
    return dict(sorted(out.items()))


def valid_fraction(r, o):
    """Fraction of the window's samples in which observable o was found
    (the function object skips a sample whose surface or sign change it
    cannot find); 1 when the table has no counts."""
    n, total = r.get(o + "_n", float("nan")), r.get("windowSamples",
                                                    float("nan"))
    if not (math.isfinite(n) and math.isfinite(total) and total > 0):
        return 1.0
    return n / total


def fit_table(rows, min_valid=0.0):
    """Power-law fits of every observable against Omega [rad/s] per
    (AR, beta) group; a run enters the fit of an observable only when
    that observable was found in at least min_valid of its window's
    samples (the others are listed as excluded)."""
    res = []
    for (AR, beta), rs in groups(rows).items():
        x = [r["Omega"] for r in rs]
        g = {"AR": AR, "beta": beta,
             "Omega": x, "rpm": [r["rpm"] for r in rs],
             "cases": [r["name"] for r in rs], "fits": {}, "excluded": {}}
        for o in OBSERVABLES:
            use = [valid_fraction(r, o) >= min_valid for r in rs]
            g["fits"][o] = fit_power_law(
                [xi for xi, u in zip(x, use) if u],
                [r[o + "_mean"] for r, u in zip(rs, use) if u])
            g["excluded"][o] = [r["name"] for r, u in zip(rs, use) if not u]
        res.append(g)
    failed = [r["name"] for r in rows if r["status"] != "ok"]
    return {"x": "Omega [rad/s]", "law": "y = c Omega^n (least squares in "
            "log y, log Omega)", "minValid": min_valid, "groups": res,
            "notFitted": failed}



def text_table(rows):
    """Markdown table of the rows (mean +- std)."""
    head = ("| case | status | rpm | Omega [rad/s] | Fr | AR | beta | "
            "h centre [mm] | h wall [mm] | theta centre [deg] | "
            "theta wall [deg] | u_mid centre [m/s] | valid centre/wall "
            "| clock [s] |")
    lines = [head, "|" + " --- |" * (head.count("|") - 1)]

    def pm(r, o, scale=1.0, f="%.2f"):
        m, s = r[o + "_mean"], r[o + "_std"]
        if not math.isfinite(m):
            return "-"
        return (f + " +- " + f) % (scale * m, scale * s)

    def valid(r):
        n = r["windowSamples"]
        if not (math.isfinite(n) and n > 0):
            return "-"
        return "%.0f%% / %.0f%%" % (100 * r["h_centre_n"] / n,
                                    100 * r["h_wall_n"] / n)

    for r in rows:
        lines.append(
            "| %s | %s | %s | %.4g | %.3g | %s | %s | %s | %s | %s | %s | %s "
            "| %s | %.0f |" % (
                r["name"], r["status"] + (" (%s)" % r["message"]
                                          if r["message"] else ""),
                fmt(r["rpm"]), r["Omega"], r["Fr"], fmt(r["AR"]),
                fmt(r["beta"]), pm(r, "h_centre", 1e3, "%.1f"),
                pm(r, "h_wall", 1e3, "%.1f"), pm(r, "theta_centre"),
                pm(r, "theta_wall"), pm(r, "u_mid_centre", 1, "%.3f"),
                valid(r), r["clockTime"]))
    return "\n".join(lines)
