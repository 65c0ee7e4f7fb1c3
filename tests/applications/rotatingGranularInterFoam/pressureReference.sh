#!/bin/bash
# The pressure reference is the drum's air (PIMPLE pressureReference
# atmosphere): where pRefPoint lies, on the axis inside a 0.7 fill's bed
# (the generated case), in the air, or deep in the bed, changes nothing
# beyond solver tolerance. 2D O-grid drum, 40 across, 5 rpm, fill 0.7,
# 0.02 s (20 steps) from rest: the p and U fields of the three runs must
# agree to 1e-6 of their largest values (pressure solves converged to 1e-10
# in every corrector; measured 9e-10 for p, 2e-10 for U). Over longer runs
# the tolerance-level differences grow with the bed's yielding, as any
# round-off perturbation would: 6 % of max p by 0.5 s (measured), so the
# comparison is made before that.
# Control: with pressureReference referenceCell the same moves shift p by
# the hydrostatic head between the points (several hundred Pa).
# Last, the potential reference: ghRef of a drum at rest is -g y_fill.
. "$RGIF_TESTS/testFunctions"

# The p_rgh solves to 1e-10 with relTol 0 in every corrector (PCG: the
# default GAMG to 1e-8 leaves 4e-6 between the runs): with the template's
# relTol 0.01 the non-final correctors stop at 1 % of a residual that
# depends on the solve's level, and the runs then differ by that much
runLogged log.make makeDrumCase --2d --rpm 5 --fill 0.7 --n-across 40 \
    --p-solver PCG --end-time 0.02 --write-interval 0.02 base
foamDictionary -entry solvers/p_rgh/relTol -set 0 base/system/fvSolution > /dev/null
z=$(foamDictionary -entry PIMPLE/pRefPoint -value base/system/fvSolution | tr -d '()' | awk '{ print $3 }')
[ -n "$z" ] || fail "no pRefPoint in the generated fvSolution"

# run CASE POINT [PRESSUREREFERENCE]
run()
{
    rm -rf "$1"
    cp -r base "$1"
    foamDictionary -entry PIMPLE/pRefPoint -set "$2" "$1/system/fvSolution" > /dev/null
    if [ -n "$3" ]
    then
        foamDictionary -entry PIMPLE/pressureReference -set "$3" \
            "$1/system/fvSolution" > /dev/null
    fi
    (cd "$1" && runLogged log.rotatingGranularInterFoam rotatingGranularInterFoam)
    grep -q "^End" "$1/log.rotatingGranularInterFoam" || fail "$1 did not finish"
}

# compare A B FIELD: max |A - B| / max |A| of FIELD at 0.02 s
compare()
{
    python3 - "$1/0.02/$3" "$2/0.02/$3" <<'PY'
import sys, numpy as np
from foamFields import read_internal_field as r
a, b = r(sys.argv[1]), r(sys.argv[2])
print("%.3g" % (np.abs(a - b).max()/np.abs(a).max()))
PY
}

run axis "(5e-05 5e-05 $z)"
run air "(0 0.2 $z)"
run bed "(0 -0.2 $z)"
for other in air bed
do
    for f in p U
    do
        checkLess "pRefPoint on the axis vs in the $other: $f" "$(compare axis $other $f)" 1e-6
    done
done

run controlAxis "(5e-05 5e-05 $z)" referenceCell
run controlAir "(0 0.2 $z)" referenceCell
d=$(compare controlAxis controlAir p)
echo "control: referenceCell, axis vs air: p differs by $d of its maximum"
awk -v d="$d" 'BEGIN { exit !(d > 1e-3) }' \
    || fail "control: moving the reference cell did not change p ($d): the check cannot tell"
# The potential reference (hydrostaticReference freeSurface) is the
# surface's: a drum at rest, fill 0.3, flat surface at y_fill, gh = -g y
# there; the solver's ghRef after the first step must be -g y_fill within
# a tenth of g times the cell size (the crossings interpolate alpha
# linearly across the cut cells)
runLogged log.make.rest makeDrumCase --2d --rpm 0 --fill 0.3 --n-across 40 \
    --end-time 1e-4 rest
yFill=$(sed -n 's/.*surface y_fill = \([-0-9.e]*\) m.*/\1/p' log.make.rest)
[ -n "$yFill" ] || fail "no y_fill in makeDrumCase's output"
(cd rest && runLogged log.rotatingGranularInterFoam rotatingGranularInterFoam)
ghRef=$(sed -n 's/^Free surface potential ghRef = \([-0-9.e]*\) m2.*/\1/p' rest/log.rotatingGranularInterFoam | head -1)
err=$(awk -v a="$ghRef" -v y="$yFill" 'BEGIN { printf "%.6g", a - (-9.81*y) }')
checkLess "ghRef - (-g y_fill) at rest, fill 0.3 (m2/s2; y_fill $yFill m, ghRef $ghRef)" "$err" \
    "$(awk 'BEGIN { printf "%.6g", 0.1*9.81*0.5/40 }')"

echo "pressure reference: passed"
