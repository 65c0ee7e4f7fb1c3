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

printf '# Validation\n\nkept before\n\n<!-- drumValidation begin -->\nold\n<!-- drumValidation end -->\n\nkept after\n' > doc.md

makeTable good 0.37 1.05 1.20 2.5 5 10 15
runLogged log.good drumValidation --report-only --work good --doc doc.md --plots plots
grep -q "Omega^0.370 +- 0.000 (4 rates) | reproduced (within 0.05)" doc.md \
    || { cat doc.md; fail "h_wall ~ Omega^0.37 was not found reproduced"; }
grep -q "Omega^0.650 +- 0.000 (3 rates) | reproduced" doc.md \
    || { cat doc.md; fail "theta ~ Omega^0.65 above 5 rpm was not found reproduced"; }
grep -q "above 1: reproduced; growth: reproduced" doc.md \
    || { cat doc.md; fail "the rising h_centre/h_wall was not found reproduced"; }
grep -q "^kept before$" doc.md && grep -q "^kept after$" doc.md && ! grep -q "^old$" doc.md \
    || { cat doc.md; fail "the report did not replace exactly its own section"; }
[ "$(grep -c "drumValidation begin" doc.md)" = 1 ] || fail "two report sections"
[ -s plots/rate.png ] || fail "no plots/rate.png"
echo "ok: exponents 0.37 and 0.65 reproduced, the section replaced, the plot written"

makeTable bad 0.25 1.20 1.05 2.5 5 10 15
runLogged log.bad drumValidation --report-only --work bad --doc doc.md --plots plots
grep -q "Omega^0.250 +- 0.000 (4 rates) | not reproduced" doc.md \
    || { cat doc.md; fail "h_wall ~ Omega^0.25 was not found not reproduced"; }
grep -q "growth: not reproduced (falls by" doc.md \
    || { cat doc.md; fail "the falling h_centre/h_wall was not found not reproduced"; }
echo "ok: exponent 0.25 and a falling ratio not reproduced"

makeTable two 0.37 1.05 1.20 5 10
runLogged log.two drumValidation --report-only --work two --doc doc.md --plots plots
grep -q "not decided (fewer than 3 rates)" doc.md \
    || { cat doc.md; fail "two rates were not left undecided"; }
echo "ok: two rates: not decided"
