"""The validation report: the section of doc/validation.md between its
markers, with the tables of every part of the plan, the findings and
their verdicts, and the plot of h and theta against Omega.

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.
"""
import math
import os
import re

import drumSweep as ds
import foamCase

from .findings import findings
from .flow import axial_of, flow_structure
from .verdicts import (H_EXPONENT, MU_S, THETA_EXPONENT, exponent, fit, pm,
                       ratio_verdict, verdict_exponent)

BEGIN = "<!-- drumValidation begin -->"
END = "<!-- drumValidation end -->"


def rows_of(work, part):
    """The finished cases of a part: its sweep.csv, or (a sweep still
    running) the cases with a summary."""
    sweep = os.path.join(work, part)
    path = os.path.join(sweep, "sweep.csv")
    if os.path.isfile(path):
        rows = ds.read_csv(path)
    elif os.path.isdir(sweep):
        nan = float("nan")
        rows = [ds.case_row(os.path.join(sweep, d),
                            {"rpm": nan, "Fr": nan, "AR": nan, "beta": nan})
                for d in sorted(os.listdir(sweep))
                if os.path.isfile(ds.summary_path(os.path.join(sweep, d)))]
    else:
        rows = []
    return [r for r in rows if r["status"] == "ok"]


def mesh_of(work, part, r):
    """The row's mesh and time-step limits (its controlDict's), since the
    rows of one table may come from runs made under different defaults."""
    case = os.path.join(work, part, r["name"])
    rec = ds.recorded_command(case) or ""
    m = re.search(r"--n-across (\d+)", rec)
    try:
        step = ", maxCo %s, maxDeltaT %s s" % tuple(
            foamCase.entry(case, "system/controlDict", k)
            for k in ("maxCo", "maxDeltaT"))
    except KeyError:
        step = ""
    return "%s across, %d cells%s" % (m.group(1) if m else "?",
                                      int(r["cells"]), step)


def cells(work, part, r):
    """The cells of a row that every table of the report has: mesh,
    revolutions, steady, theta and h (centre / wall)."""
    return [mesh_of(work, part, r), "%.2f" % r["revolutions"],
            "yes" if r["steady"] else "no",
            "%s / %s" % (pm(r, "theta_centre"), pm(r, "theta_wall")),
            "%s / %s" % (pm(r, "h_centre", 1e3), pm(r, "h_wall", 1e3))]


def table(first, rows, row_cells, extra=()):
    """A Markdown table: the column first, those of cells(), the columns
    extra; row_cells(r) gives a row's cells."""
    columns = [first, "mesh", "revolutions", "steady",
               "theta centre / wall (deg)", "h centre / wall (mm)"] + \
        list(extra)
    return ["| " + " | ".join(columns) + " |",
            "|" + " --- |" * len(columns)] + \
        ["| " + " | ".join(row_cells(r)) + " |" for r in rows]


def rate_table(work, part, rows, u_mid=False):
    """The table of a sweep over rates (rpm first, u_mid if asked)."""
    def row_cells(r):
        out = [ds.fmt(r["rpm"])] + cells(work, part, r)
        if u_mid:
            out.append("%s / %s" % (pm(r, "u_mid_centre"),
                                    pm(r, "u_mid_wall")))
        return out
    return table("rpm", rows, row_cells, ["u_mid centre / wall (m/s)"]
                 if u_mid else [])


def plot(rows, path):
    """Draw h and theta of the rate part's rows against Omega (log-log,
    centre and wall, standard errors as bars), the fit of h_wall with
    Felix et al.'s exponent beside it and atan(mu_s)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for o, mk in (("centre", "o"), ("wall", "s")):
        x = [r["Omega"] for r in rows]
        for k, (q, scale) in enumerate((("h", 1e3), ("theta", 1.0))):
            y = [scale * r["%s_%s_mean" % (q, o)] for r in rows]
            e = [scale * (r["%s_%s_stdErr" % (q, o)]
                          if math.isfinite(r["%s_%s_stdErr" % (q, o)])
                          else 0) for r in rows]
            ax[k].errorbar(x, y, yerr=e, fmt=mk, capsize=3, label=o)
    if rows:
        f = fit(rows, "h_wall")
        if f:
            xs = sorted(r["Omega"] for r in rows)
            ax[0].plot(xs, [1e3 * f["c"] * v**f["n"] for v in xs], "-",
                       label="fit wall: Omega^%.2f" % f["n"])
            ax[0].plot(xs, [1e3 * f["c"] * xs[0]**f["n"]
                            * (v / xs[0])**H_EXPONENT for v in xs], "--",
                       label="Omega^0.37 (Felix et al. 2007)")
    ax[1].axhline(math.degrees(math.atan(MU_S)), color="grey", ls=":",
                  label="atan(mu_s)")
    for k, lab in enumerate(("h [mm]", "theta [deg]")):
        ax[k].set_xscale("log")
        ax[k].set_yscale("log")
        ax[k].set_xlabel("Omega [rad/s]")
        ax[k].set_ylabel(lab)
        ax[k].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)



def rate_section(a, rate):
    """(a, b) h and theta against Omega, and (f, g) of the 5 rpm case."""
    rate.sort(key=lambda r: r["rpm"])
    png = os.path.join(a.plots, "rate.png")
    plot(rate, png)
    out = ["### (a, b) h and theta against Omega", ""] + \
        rate_table(a.work, "rate", rate, u_mid=True)
    fw, fc = fit(rate, "h_wall"), fit(rate, "h_centre")
    ft = fit(rate, "theta_centre", 5)
    low = [r for r in rate if r["rpm"] <= 1]
    thS = math.degrees(math.atan(MU_S))
    ratio = [r["h_centre_mean"] / r["h_wall_mean"] for r in rate]
    # its standard error (independent errors of the two means)
    ratio_se = [q * math.hypot(r["h_centre_stdErr"] / r["h_centre_mean"],
                               r["h_wall_stdErr"] / r["h_wall_mean"])
                for q, r in zip(ratio, rate)]
    out += ["", "![h and theta against Omega](%s)" % os.path.relpath(
        png, os.path.dirname(a.doc)), "",
        "| finding of the thesis | ours | verdict |",
        "| --- | --- | --- |",
        "| h_wall ~ Omega^0.37 (Felix et al. 2007) | Omega^%s | %s |"
        % (exponent(fw), verdict_exponent(fw, H_EXPONENT)),
        "| h_centre > h_wall, the ratio growing with Omega | h_centre "
        "~ Omega^%s; h_centre/h_wall %s | %s |"
        % (exponent(fc), ", ".join("%.3f +- %.3f" % (v, e) for v, e
                                   in zip(ratio, ratio_se)),
           ratio_verdict(ratio, ratio_se)),
        "| theta ~ Omega^0.65 at high Omega (5 rpm and above) | "
        "Omega^%s | %s |" % (exponent(ft),
                             verdict_exponent(ft, THETA_EXPONENT, 0.1)),
        "| theta below atan(mu_s) = %.1f deg at 0.5-1 rpm | %s | %s |"
        % (thS, ", ".join("%s rpm: %s" % (ds.fmt(r["rpm"]),
                                          pm(r, "theta_centre"))
                          for r in low) or "not run",
           ("reproduced" if all(r["theta_centre_mean"] < thS
                                for r in low)
            else "not reproduced") if low else "not run"), ""]
    five = [r for r in rate if abs(r["rpm"] - 5) < 1e-9]
    if five:
        out += flow_structure(os.path.join(a.work, "rate", five[0]["name"]))
    return out


def felix_section(a):
    """Felix, Falk & D'Ortona (2007)'s drum: its table and exponent."""
    felix = rows_of(a.work, "felix")
    out = ["### Felix, Falk & D'Ortona (2007): D 0.2 m, AR 0.1, d_p 0.2 mm",
           ""]
    if not felix:
        return out + ["Not run yet (`bin/drumValidation --only felix`).", ""]
    felix.sort(key=lambda r: r["rpm"])
    fw = fit(felix, "h_wall")
    return out + rate_table(a.work, "felix", felix) + [
        "", "| published | ours | verdict |", "| --- | --- | --- |",
        "| h_wall ~ Omega^0.37 (their measurement; the thesis' "
        "glass-bead rheology here) | Omega^%s | %s |"
        % (exponent(fw), verdict_exponent(fw, H_EXPONENT)), ""]


# the parts of the plan reported one table each, with their titles
PART_TITLES = (("AR", "(c) aspect ratio"), ("beta", "(d) wall slip"),
               ("navier", "(d) Navier slip"), ("Ddp", "(e) D/d_p 2500"),
               ("coulomb0.2", "Coulomb wall friction mu_w 0.2"),
               ("coulomb0.4", "Coulomb wall friction mu_w 0.4"))


def part_section(a, part, title):
    """A part's table (with the axial surface velocity of each case) and
    its findings; the AR part without AR 0.1 borrows the rate part's 5 rpm
    case."""
    rows = rows_of(a.work, part)
    if part == "AR" and rows and not any(abs(r["AR"] - 0.1) < 1e-9
                                         for r in rows):
        # AR 0.1 at 5 rpm is the rate part's case
        base = [dict(r, part="rate") for r in
                rows_of(a.work, "rate") if abs(r["rpm"] - 5) < 1e-9]
        rows = sorted(rows + base, key=lambda r: r["AR"])
    if not rows:
        return ["### %s" % title, "", "Not run yet (`bin/drumValidation "
                "--only %s`)." % part, ""]

    def row_cells(r):
        where = r.get("part", part)     # AR 0.1: the rate part's case
        ax = r["axial"]
        return [r["name"] + ("" if where == part else " (part %s)" % where)] \
            + cells(a.work, where, r) + \
            ["%.2f / %.2f" % (1e3 * ax[0], 1e3 * ax[1]) if ax else "-"]
    for r in rows:
        r["axial"] = axial_of(os.path.join(a.work, r.get("part", part),
                                           r["name"]))
    return ["### %s" % title, ""] + table(
        "case", rows, row_cells, ["axial surface velocity, upper / lower "
                                  "half (mm/s)"]) + \
        [""] + findings(part, rows, rows_of(a.work, "rate")) + [""]


def write_section(doc, block):
    """Put block between the markers of doc (appended under a heading of its
    own where doc has none)."""
    text = open(doc).read() if os.path.isfile(doc) else ""
    if BEGIN in text and END in text:
        text = text[:text.index(BEGIN)] + block + \
            text[text.index(END) + len(END):]
    else:
        text = text.rstrip("\n") + "\n\n## The thesis' chapter 4\n\n" + \
            block + "\n"
    with open(doc, "w") as f:
        f.write(text)


def report(a):
    """Write the report of the sweeps in a.work into a.doc's section, the
    plots into a.plots."""
    os.makedirs(a.plots, exist_ok=True)
    out = [BEGIN, "",
           "Written by `bin/drumValidation` (%s; %d revolutions first, then "
           "on until the last %s is steady, at most %s; means +- standard "
           "errors of the window, batch means)." % (
               "3D half drum, the thesis' drum", a.revolutions,
               "revolution" if a.window == 1 else "%s revolutions" % a.window,
               ds.fmt(a.until_steady)), ""]
    rate = rows_of(a.work, "rate")
    if rate:
        out += rate_section(a, rate)
    out += felix_section(a)
    for part, title in PART_TITLES:
        out += part_section(a, part, title)
    out.append(END)
    write_section(a.doc, "\n".join(out))
    print("wrote %s" % a.doc)
