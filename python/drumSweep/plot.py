"""The sweep's plot sweep.png: h(Omega) and theta(Omega), log-log, centre
and wall, with the fits.

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.
"""
import math

import numpy as np

from .names import fmt
from .table import groups


def _log_label(v, pos=None):
    """Tick label of a log axis: plain numbers, only 1, 2, 3, 5 x 10^k."""
    if not v > 0:
        return ""
    lead = v / 10 ** math.floor(math.log10(v) + 1e-9)
    return "%g" % v if round(lead, 6) in (1, 2, 3, 5) else ""


def plot(rows, fits, path):
    """Draw sweep.png at path: h and theta of the ok rows against Omega,
    log-log, centre and wall, with the fits of fit_table's fits."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib import ticker

    fig, axs = plt.subplots(1, 2, figsize=(11, 4.8))
    spec = (("h", "flowing-layer thickness h [m]"),
            ("theta", "dynamic angle theta [deg]"))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    gs = groups(rows)
    many = len(gs) > 1
    for ax, (q, label) in zip(axs, spec):
        for gi, ((AR, beta), rs) in enumerate(gs.items()):
            fg = fits["groups"][gi]["fits"]
            x = np.array([r["Omega"] for r in rs])
            for wi, (w, mk, ls) in enumerate((("centre", "o", "-"),
                                              ("wall", "s", "--"))):
                col = colours[(2 * gi + wi) % len(colours)]
                y = np.array([r["%s_%s_mean" % (q, w)] for r in rs])
                e = np.array([r["%s_%s_std" % (q, w)] for r in rs])
                lo = np.minimum(e, 0.9 * y)     # keep the bar above zero
                tag = w + ((" AR %s beta %s" % (fmt(AR), fmt(beta)))
                           if many else "")
                f = fg["%s_%s" % (q, w)]
                if f:
                    tag += ": n = %.3f" % f["n"]
                    if f["n_stderr"] is not None:
                        tag += " +- %.3f" % f["n_stderr"]
                ax.errorbar(x, y, yerr=[lo, e], fmt=mk, color=col,
                            capsize=3, label=tag)
                out = [r["name"] in fits["groups"][gi]["excluded"][
                    "%s_%s" % (q, w)] for r in rs]
                if any(out):
                    xo = x[np.array(out)]
                    yo = y[np.array(out)]
                    ax.plot(xo, yo, mk, ms=11, mfc="white", color=col,
                            label="%s: not fitted (found in < %.0f%% of "
                            "the window)" % (w, 100 * fits["minValid"]))
                    ax.plot(xo, yo, mk, color=col)
                if f:
                    xx = np.geomspace(x.min(), x.max(), 50)
                    ax.plot(xx, f["c"] * xx ** f["n"], ls, color=col, lw=1)
        ax.set_xscale("log")
        ax.set_yscale("log")
        for axis in (ax.xaxis, ax.yaxis):
            axis.set_major_formatter(ticker.FuncFormatter(_log_label))
            axis.set_minor_formatter(ticker.FuncFormatter(_log_label))
        top = ax.secondary_xaxis("top", functions=(
            lambda w: w * 30 / math.pi, lambda r: r * math.pi / 30))
        top.set_xlabel("rpm")
        top.xaxis.set_major_formatter(ticker.FuncFormatter(_log_label))
        top.xaxis.set_minor_formatter(ticker.FuncFormatter(_log_label))
        ax.set_xlabel("Omega [rad/s]")
        ax.set_ylabel(label)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8, title="fit y = c Omega^n", title_fontsize=8)
    bad = [r["name"] for r in rows if r["status"] != "ok"]
    title = ("drum sweep: %d runs (bars: std over the averaging window)"
             % len(rows))
    if bad:
        title += " (%d failed, not shown: %s)" % (len(bad), ", ".join(bad))
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)

