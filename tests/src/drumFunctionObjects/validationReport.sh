#!/bin/bash
#------------------------------------------------------------------------------
# bin/drumValidation --report-only on synthetic sweep tables (no solver):
# - rates 2.5, 5, 10, 15 rpm with h_wall = c Omega^0.37, h_centre/h_wall
#   rising 1.05 -> 1.20, theta = c Omega^0.65 and standard errors of 0.1 %:
#   the exponents are found (0.370, 0.650) and the verdicts are
#   "reproduced"; the report replaces only its own section of the document
#   (the text around it kept) and writes its plot;
# - the same with h_wall ~ Omega^0.25 and a ratio that falls: "not
#   reproduced", with the number of standard errors;
# - two rates only: "not decided".
#------------------------------------------------------------------------------
. "$RGIF_TESTS/testFunctions"

makeTable()
{
    python3 - "$@" <<'PY'
import math, os, sys
import drumSweep as ds
work, n_h, r0, r1 = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
rpms = [float(x) for x in sys.argv[5:]]
rows = []
for k, rpm in enumerate(rpms):
    om = rpm * 2 * math.pi / 60
    hw = 0.04 * om**n_h
    ratio = r0 + (r1 - r0) * k / max(len(rpms) - 1, 1)
    th = 30 * om**0.65
    r = {"name": "rpm%g" % rpm, "status": "ok", "message": "", "rpm": rpm,
         "Omega": om, "revolutions": 2, "steady": 1, "cells": 3696}
    for o, v in (("h_wall", hw), ("h_centre", ratio * hw),
                 ("theta_centre", th), ("theta_wall", th + 1),
                 ("u_mid_centre", 1.0), ("u_mid_wall", 0.8)):
        r[o + "_mean"], r[o + "_stdErr"] = v, 1e-3 * v
    rows.append(r)
os.makedirs(os.path.join(work, "rate"), exist_ok=True)
ds.write_csv(rows, os.path.join(work, "rate", "sweep.csv"))
PY
}

# reportOnTable WORK N_H R0 R1 RPM...: makeTable's table in WORK and the
# report of it into doc.md (log.WORK)
reportOnTable()
{
    makeTable "$@"
    runLogged "log.$1" drumValidation --report-only --work "$1" --doc doc.md --plots plots
}

# expectInReport PATTERN MESSAGE: doc.md has a line matching PATTERN, or
# it is shown and the test fails with MESSAGE
expectInReport()
{
    grep -q "$1" doc.md || { cat doc.md; fail "$2"; }
}

printf '# Validation\n\nkept before\n\n<!-- drumValidation begin -->\nold\n<!-- drumValidation end -->\n\nkept after\n' > doc.md

reportOnTable good 0.37 1.05 1.20 2.5 5 10 15
expectInReport "Omega^0.370 +- 0.000 (4 rates) | reproduced (within 0.05)" \
    "h_wall ~ Omega^0.37 was not found reproduced"
expectInReport "Omega^0.650 +- 0.000 (3 rates) | reproduced" \
    "theta ~ Omega^0.65 above 5 rpm was not found reproduced"
expectInReport "above 1: reproduced; growth: reproduced" \
    "the rising h_centre/h_wall was not found reproduced"
grep -q "^kept before$" doc.md && grep -q "^kept after$" doc.md && ! grep -q "^old$" doc.md \
    || { cat doc.md; fail "the report did not replace exactly its own section"; }
[ "$(grep -c "drumValidation begin" doc.md)" = 1 ] || fail "two report sections"
[ -s plots/rate.png ] || fail "no plots/rate.png"
echo "ok: exponents 0.37 and 0.65 reproduced, the section replaced, the plot written"

reportOnTable bad 0.25 1.20 1.05 2.5 5 10 15
expectInReport "Omega^0.250 +- 0.000 (4 rates) | not reproduced" \
    "h_wall ~ Omega^0.25 was not found not reproduced"
expectInReport "growth: not reproduced (falls by" \
    "the falling h_centre/h_wall was not found not reproduced"
echo "ok: exponent 0.25 and a falling ratio not reproduced"

# h_centre below h_wall beyond the error bars: not reproduced, whatever the
# growth
reportOnTable below 0.37 0.90 0.95 2.5 5 10 15
grep -q "above 1: not reproduced; growth: reproduced" doc.md \
    || { grep -F "h_centre > h_wall" doc.md; fail "h_centre/h_wall 0.90-0.95 was not found not reproduced"; }
echo "ok: h_centre/h_wall below 1 not reproduced"

reportOnTable two 0.37 1.05 1.20 5 10
expectInReport "not decided (fewer than 3 rates)" \
    "two rates were not left undecided"
echo "ok: two rates: not decided"

# (f, g) on a synthetic 5 rpm case: written times 12 .. 24 s in its window,
# below the flowing layer u_rel = 5e-3 exp(-s / 7.5 mm) (lab frame: rigid
# rotation added), a surface 4 % faster at 0.9 of the half width than at
# the centre, its upper half moving to the centre plane at 2 mm/s and its
# lower half to the end wall at 1 mm/s: the decay length is found to 1 %
# with R^2 1, the peak and the axial flow "reproduced"
python3 - flow <<'PY'
import json, math, os, sys
work = sys.argv[1]
case = os.path.join(work, "rate", "rpm5")
om, R, lam = 5 * 2 * math.pi / 60, 0.25, 7.5e-3
pp = os.path.join(case, "postProcessing", "drumObservables")
os.makedirs(pp, exist_ok=True)
json.dump({"Omega": om, "D": 2 * R, "W": 0.05, "dp": 5e-4, "windowStart": 12,
           "windowEnd": 24}, open(os.path.join(pp, "summary"), "w"))
nx, ny = math.cos(1.0), math.sin(1.0)      # the normal line's direction
for t in range(12, 25, 2):
    d = os.path.join(pp, str(t))
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "profile_centre.xy"), "w") as f:
        f.write("# synthetic\n")
        for k in range(300):
            s = -0.05 + k * 0.001           # depth along the line
            x, y = s * nx, s * ny
            rigid = (-om * y, om * x)
            base = 0.04                     # the flowing layer's base
            if s < base:                    # flowing: against the rotation
                ut = -0.5 * (base - s) / base - 1e-3
                rel = (ut * ny, -ut * nx)
                u = (rigid[0] + rel[0], rigid[1] + rel[1])
            else:
                a = 5e-3 * math.exp(-(s - base) / lam)
                u = (rigid[0] - a * ny, rigid[1] + a * nx)
                ut = 1e-3
            alpha = 1.0 if s > 0 else 0.0
            f.write("%g %g %g 0 %g %g 0 %g 0 0 %g nan\n"
                    % (s, x, y, u[0], u[1], ut, alpha))
    with open(os.path.join(d, "surface.xy"), "w") as f:
        f.write("# layer x y z u_x u_y u_z\n")
        for layer, z in ((0, 0.0015), (1, 0.0125), (2, 0.0225)):
            for k in range(20):             # a line down the slope
                x, y = -0.2 + 0.02 * k, 0.114 - 0.012 * k
                uz = 0.0 if layer == 0 else (-2e-3 if y > 0.0 else 1e-3)
                f.write("%d %g %g %g -0.5 -0.3 %g\n" % (layer, x, y, z, uz))
    with open(os.path.join(d, "zProfile.dat"), "w") as f:
        f.write("# z theta h u_mid u_z\n")
        for z, u, uz in ((0.0015, 1.0, 0.0), (0.0125, 1.01, -1e-3),
                         (0.0225, 1.04, 2e-3)):
            f.write("%g 32 0.04 %g %g\n" % (z, u, uz))
PY
reportOnTable flow 0.37 1.05 1.20 2.5 5 10 15
line=$(grep "decay length" doc.md) || { cat doc.md; fail "no (g) row"; }
echo "$line"
decay=$(echo "$line" | sed -n 's/.*decay length \([0-9.]*\) +-.*/\1/p')
checkRange "decay length of the synthetic bed (mm; 7.5 given)" "$decay" 7.425 7.575
echo "$line" | grep -q "R^2 1.000 .*| reproduced |" \
    || fail "the exponential decay was not found reproduced"
grep "near-wall peak" doc.md | grep -q "1.040 +- 0.000 at z = 0.90 .*| reproduced |" \
    || { grep "near-wall peak" doc.md; fail "the 4 % near-wall peak was not found"; }
grep "axial surface flow" doc.md | grep -q "upper half -0.002 +- 0 m/s, lower half 0.001 +- 0 m/s.*| reproduced |" \
    || { grep "axial surface flow" doc.md; fail "the axial surface flow was not found"; }
echo "ok: (f, g): the decay length, the near-wall peak and the axial flow found"

# The parts' findings on synthetic tables: beta 0, 0.1, 0.5, 1 with h_wall
# 52, 50, 45, 45 mm and theta unchanged; AR 0.05, 0.1 and 1 with h_wall 40,
# 40.5 and 41 mm
# and theta 3 deg higher at the wall at AR 1; D/d_p 2500 as the rate part's
# 5 rpm within its errors: all "reproduced"; then h_wall rising with beta:
# "not reproduced (the opposite)"
makeParts()
{
    python3 - "$@" <<'PY'
import os, sys
import drumSweep as ds
work, h1 = sys.argv[1], float(sys.argv[2])
def row(name, **kw):
    r = {"name": name, "status": "ok", "message": "", "rpm": 5.0,
         "Omega": 0.5236, "revolutions": 2, "steady": 1, "cells": 3696,
         "AR": 0.1, "beta": 0.1}
    r.update({k: v for k, v in kw.items() if not k.endswith("_")})
    for o in ("theta_centre", "theta_wall", "h_centre", "h_wall",
              "u_mid_centre", "u_mid_wall"):
        v = kw.get(o + "_", {"theta_centre": 32.0, "theta_wall": 33.0,
                             "h_centre": 0.044, "h_wall": 0.040,
                             "u_mid_centre": 0.8, "u_mid_wall": 0.6}[o])
        r[o + "_mean"], r[o + "_stdErr"] = v, 2e-3 * v
    return r
parts = {
    "beta": [row("rpm5_beta0", beta=0.0, h_wall_=0.052),
             row("rpm5_beta0.1", beta=0.1, h_wall_=0.050),
             row("rpm5_beta0.5", beta=0.5, h_wall_=0.045),
             row("rpm5_beta1", beta=1.0, h_wall_=h1)],
    "AR": [row("rpm5_AR0.05", AR=0.05, h_wall_=0.040, h_centre_=0.041),
           row("rpm5_AR0.1", AR=0.1, h_wall_=0.0405, h_centre_=0.045),
           row("rpm5_AR1", AR=1.0, h_wall_=0.041, h_centre_=0.050,
               theta_wall_=35.0)],
}
# D/d_p 2500: the rate part's 5 rpm row, theta 0.01 deg higher
five = [r for r in ds.read_csv(os.path.join(work, "rate", "sweep.csv"))
        if r["rpm"] == 5][0]
five["theta_centre_mean"] += 0.01
parts["Ddp"] = [five]
for part, rows in parts.items():
    os.makedirs(os.path.join(work, part), exist_ok=True)
    ds.write_csv(rows, os.path.join(work, part, "sweep.csv"))
PY
}
makeTable parts 0.37 1.05 1.20 2.5 5 10 15
makeParts parts 0.045
runLogged log.parts drumValidation --report-only --work parts --doc doc.md --plots plots
for finding in "h_wall falls with wall adherence" "theta does not change with slip" \
    "the slip saturates by beta 0.5" "h_wall depends little on AR" \
    "h_centre/h_wall grows with AR" "theta 2-4 deg higher at the wall" \
    "D/d_p 2500 within the error bars of 1000: theta_centre"
do
    grep -F "| $finding" doc.md | grep -q "| reproduced" \
        || { grep -F "$finding" doc.md; fail "'$finding' was not found reproduced"; }
done
makeParts parts 0.055
runLogged log.parts2 drumValidation --report-only --work parts --doc doc.md --plots plots
grep -F "| h_wall falls with wall adherence" doc.md | grep -q "not reproduced (the opposite)" \
    || { grep -F "h_wall falls" doc.md; fail "a rising h_wall was not found the opposite"; }
echo "ok: the findings of the parts AR, beta and D/d_p"

# Felix et al.'s drum: the same synthetic rates in the part felix
mkdir -p parts/felix && cp good/rate/sweep.csv parts/felix/sweep.csv
runLogged log.felix drumValidation --report-only --work parts --doc doc.md --plots plots
grep -F "| h_wall ~ Omega^0.37 (their measurement" doc.md | grep -q "Omega^0.370 +- 0.000 (4 rates) | reproduced" \
    || { grep -F "their measurement" doc.md; fail "Felix et al.'s exponent was not found reproduced"; }
echo "ok: Felix et al.'s drum reported"

# --make-options reaches every case's makeDrumCase; options it refuses stop
# the driver (exit 2) before the report is written
cp doc.md doc.before
if drumValidation --only rate --rates 5 --make-options "--max-co 0" --work refused \
       --doc doc.md --plots plots > log.refused 2>&1
then
    cat log.refused; fail "drumValidation accepted --make-options \"--max-co 0\""
fi
grep -q -- "--average-window 1 --max-co 0$" log.refused \
    || { cat log.refused; fail "the sweep command does not carry --make-options"; }
grep -q "makeDrumCase: error: --max-co = 0.0 is out of range" log.refused \
    || { cat log.refused; fail "makeDrumCase's range error on --max-co is not shown"; }
grep -q "drumValidation: error: .*--make-options \"--max-co 0\".*not written" log.refused \
    || { cat log.refused; fail "drumValidation's error does not name --make-options"; }
cmp -s doc.md doc.before || fail "the report was written after the refused options"
echo "ok: --make-options \"--max-co 0\" refused by makeDrumCase, the report untouched"
