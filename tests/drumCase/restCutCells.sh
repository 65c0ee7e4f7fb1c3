#!/bin/bash
# A drum at rest whose flat surface cuts cells (issue #13, item 2): with
# PIMPLE buoyancyPotential cutLevel the buoyancy flux takes, in every
# interface cell, the potential of the level surface that cuts that cell at
# its volume fraction (isoCutCell), and gh is referenced to their mean: a
# level surface then has one potential and the flux is a discrete gradient.
# 2D drums (40 across, makeDrumCase's exact fill, Omega = 0, 1 s) at fills
# 0.2 ... 0.8 on the O-grid and fills 0.3 and 0.7 on its polyhedral dual,
# and one 3D half drum (20 across, fill 0.3): max |U| over 1 s must stay
# below 5e-5 m/s (measured 2.8e-6 to 1.2e-5: the growth of round-off over
# 1000 steps; 1.4e4 times below the 0.71 m/s of the first version).
# Control: interFoam's face-centre potential (faceCentre) on the same
# drums must exceed 1e-2 m/s (measured 0.9-1.7 m/s). A rotating drum with
# cutLevel must warn (it made the air faster there).
#
# Limitation (loud): the grains are the Newtonian stand-in of
# quiescentStability.md (nu 1e-3 m2/s), not mu(I). With mu(I) (viscosity
# at its cap nuMax 100 m2/s in a bed at rest) the same balanced drum grows
# a mode from 5e-13 m/s at the first step to ~1 m/s within 0.1 s; so does a
# Newtonian grain of nu = 100 m2/s, with either buoyancy. It is the
# pressure-velocity coupling of a very viscous phase next to the air
# (nu dt/dx^2 ~ 600), not the buoyancy: doc/pressureReference.md.
. "$RGIF_TESTS/testFunctions"

limit=5e-5
controlMin=1e-2

# run CASE MODE MAKEDRUMCASE-OPTIONS...: prints max |U| over the run
run()
{
    local case="$1" mode="$2"
    shift 2
    runLogged "log.make.$case" makeDrumCase --rpm 0 --end-time 1 \
        --write-interval 1 "$@" "$case"
    foamDictionary -entry PIMPLE/buoyancyPotential -set "$mode" \
        "$case/system/fvSolution" > /dev/null
    foamDictionary -entry grains/transportModel -set Newtonian \
        "$case/constant/transportProperties" > /dev/null
    foamDictionary -entry grains/nu -add 1e-3 \
        "$case/constant/transportProperties" > /dev/null
    (cd "$case" && runLogged log.rotatingGranularInterFoam rotatingGranularInterFoam)
    grep -q "^End" "$case/log.rotatingGranularInterFoam" || fail "$case did not finish"
    grep -q "Buoyancy potential: $mode" "$case/log.rotatingGranularInterFoam" \
        || fail "$case: the solver did not report buoyancyPotential $mode"
    awk '!/^#/ && NF {if ($7 + 0 > m) m = $7 + 0} END {printf "%.6g", m}' \
        "$case/postProcessing/UMax/0/fieldMinMax.dat"
}

cells()
{
    python3 - "$1" <<'PY'
import sys
from foamFields import read_internal_field
a = read_internal_field(sys.argv[1] + "/0/alpha.grains")
print(int(((a > 1e-6) & (a < 1 - 1e-6)).sum()))
PY
}

check()
{
    local case="$1"
    shift
    local u n
    u=$(run "$case" cutLevel "$@")
    n=$(cells "$case")
    [ "$n" -gt 0 ] || fail "$case: no interface cell: the surface does not cut cells"
    echo "$case ($n cut cells): max |U| over 1 s = $u m/s"
    checkLess "$case max |U| (m/s)" "$u" "$limit"
}

for fill in 0.2 0.3 0.4 0.6 0.7 0.8
do
    check block$fill --2d --n-across 40 --fill "$fill"
done
for fill in 0.3 0.7
do
    check poly$fill --2d --mesh poly --n-across 40 --fill "$fill"
done
check halfDrum0.3 --n-across 20 --fill 0.3

for fill in 0.3 0.7
do
    u=$(run control$fill faceCentre --2d --n-across 40 --fill "$fill")
    echo "control (faceCentre, fill $fill): max |U| = $u m/s"
    awk -v u="$u" -v m="$controlMin" 'BEGIN { exit !(u > m) }' \
        || fail "control fill $fill: faceCentre stayed at rest ($u m/s): the check cannot tell"
done
# Outside what it is verified for, the solver says so
runLogged log.make.rotating makeDrumCase --2d --n-across 20 --rpm 5 \
    --end-time 0.005 --write-interval 0.005 rotating
foamDictionary -entry PIMPLE/buoyancyPotential -set cutLevel \
    rotating/system/fvSolution > /dev/null
(cd rotating && runLogged log.rotatingGranularInterFoam rotatingGranularInterFoam)
grep -q "cutLevel is verified for a drum at rest" rotating/log.rotatingGranularInterFoam \
    || fail "a rotating drum with cutLevel ran without the warning"
echo "ok: cutLevel in a rotating drum warns"
echo "drum at rest with cut cells: passed"
