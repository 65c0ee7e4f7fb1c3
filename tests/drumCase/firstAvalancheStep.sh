#!/bin/bash
# The first avalanche from rest does not depend on the step once the
# grains' viscosity converges within each step (PIMPLE viscosityTolerance,
# viscosityPimpleControl; doc/pressureVelocityCoupling.md, "Outer loops
# until the viscosity converges").
#
# The 3D half drum of the thesis (makeDrumCase defaults: 5 rpm, beta 0.1,
# half fill) on 40 cells across, from rest to 2 s, maxCo 0.5, with
# viscosityTolerance 0.001 and at most 40 outer loops, at maxDeltaT 4e-3 s
# (the default cap) and 8e-3 s (twice it): theta at the centre plane and
# at the end wall at t = 2 s (linear in the drumObservables history, every
# step) must agree within 0.5 deg, the issue's bound.
#
# Why it holds: with one outer loop the mu(I) viscosity lags a step, the
# bed's yielding (a runaway: the viscosity falls as the strain rate grows)
# advances a fixed amount per viscosity update, and theta at 2 s is first
# order in the step, about 4 deg per ms (51.1 deg at 4e-3 s, 36.3 at
# 5e-4 s, 18 December 2026). Converged within the step, the onset is that
# of the limit dt -> 0: measured 34.15 / 34.55 deg at 4e-3 s and 34.19 /
# 34.59 at 8e-3 s (centre / wall), 34.20 / 34.64 at 2e-3 s. The cap
# matters: the creeping bed before the avalanche (1.0-1.5 s) converges
# slowly (about 3 % less change per loop) and takes 20-40 loops; with at
# most 20 the pair differed by 0.49 deg, with 10 by 1.2-1.5 deg; with 40
# by 0.04 deg, well inside the bound.
#
# So that the test cannot pass without an avalanche (two runs that never
# yield agree too), theta at the centre at 2 s must also lie within 1 deg
# of 34.2, the converged onset above (the bed turns rigidly at 45 deg
# until 1.5 s; a one-loop run at 5e-4 s is at 36.3). Break test: with
# N_OUTER=1 (one outer loop, no viscosity tolerance) it fails: 51.09 deg
# at 4e-3 s and no plane fit at 8e-3 s (the surface no line at 2 s); with
# N_OUTER=10 (the cap too low) the pair is 1.18 deg apart (34.87 and
# 36.06) and it fails too.
#
# N_OUTER and VISCOSITY_TOLERANCE may be set to break-test it; 2 runs of
# about a minute each on one core.
. "$RGIF_TESTS/testFunctions"

N_OUTER=${N_OUTER:-40}
VISCOSITY_TOLERANCE=${VISCOSITY_TOLERANCE-0.001}
TOLERANCE=0.5
THETA_CONVERGED=34.2

control=()
if [ "$N_OUTER" -gt 1 ]
then
    control=(--n-outer "$N_OUTER" --viscosity-tolerance "$VISCOSITY_TOLERANCE")
fi

# theta at 2 s (centre and wall) of CASE, from its history
thetaAt2s()
{
    python3 - "$1" <<'PY'
import sys
import numpy as np
import drumObservables as dO
h = dO.history(dO.output_dir(sys.argv[1]))
print("%.4f %.4f" % tuple(np.interp(2.0, h["time"], h[k])
                          for k in ("theta_centre", "theta_wall")))
PY
}

for dt in 4e-3 8e-3
do
    runLogged "log.makeDrumCase.$dt" makeDrumCase --n-across 40 \
        --end-time 2 --write-interval 2 --observe-interval 1 \
        --max-co 0.5 --max-delta-t "$dt" "${control[@]}" "drum$dt"
    (cd "drum$dt" && runLogged log.rotatingGranularInterFoam rotatingGranularInterFoam)
    grep -q "^End" "drum$dt/log.rotatingGranularInterFoam" || fail "drum$dt did not finish"
    loops=$(grep -o 'mean [0-9.e+-]* outer loops per step over [0-9]* steps' \
        "drum$dt/log.rotatingGranularInterFoam" | tail -1 || true)
    echo "maxDeltaT $dt: ${loops:-1 outer loop per step}"
done

read -r c4 w4 <<< "$(thetaAt2s drum4e-3)"
read -r c8 w8 <<< "$(thetaAt2s drum8e-3)"
echo "theta at 2 s (centre / wall): $c4 / $w4 deg at 4e-3 s, $c8 / $w8 deg at 8e-3 s"
for v in "$c4" "$w4" "$c8" "$w8"
do
    # nan: no plane fit at 2 s (the surface is no line, the bed still at
    # its rigid-rotation angle or sliding)
    isNumber "$v" || fail "theta at 2 s is '$v': no plane fit"
done

checkLess "theta_centre(8e-3 s) - theta_centre(4e-3 s) at 2 s (deg)" \
    "$(awk -v a="$c8" -v b="$c4" 'BEGIN { print a - b }')" $TOLERANCE
checkLess "theta_wall(8e-3 s) - theta_wall(4e-3 s) at 2 s (deg)" \
    "$(awk -v a="$w8" -v b="$w4" 'BEGIN { print a - b }')" $TOLERANCE
checkRange "theta_centre at 2 s, 4e-3 s (yielded: the converged onset $THETA_CONVERGED +- 1 deg)" \
    "$c4" "$(awk -v t=$THETA_CONVERGED 'BEGIN { print t - 1 }')" \
    "$(awk -v t=$THETA_CONVERGED 'BEGIN { print t + 1 }')"
echo "firstAvalancheStep: theta at 2 s within $TOLERANCE deg between 4e-3 and 8e-3 s"
