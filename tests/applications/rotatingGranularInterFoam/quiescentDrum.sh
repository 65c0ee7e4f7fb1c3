#!/bin/bash
# A drum at rest (Omega = 0) with mu(I) grains, on the body-fitted meshes of
# makeDrumCase (O-grid and its polyhedral dual), completely filled and
# half-filled with a flat surface (0 deg, below the angle of repose), 2D and
# 3D half drums: with PIMPLE fluxReconstruction Perot and the buoyancy flux
# without non-orthogonal correction (the generated case's settings at
# Omega = 0) it stays at rest, max |U| <= 1e-6 m/s over 1 s.
# The half fill is exact at rest only when the surface lies on cell faces:
# an even number of inner-block cells on the O-grid (40 across), an odd
# number for its dual (20 across); the test asserts that no cell is cut.
# Controls, or the check would prove nothing: OpenFOAM's standard
# reconstruction (filled O-grid; blows up from round-off within ~60 steps,
# doc/theory.md section 8) and the corrected snGrad(rho) (half-filled O-grid;
# ~0.25 m/s) must not stay at rest.
. "$RGIF_TESTS/testFunctions"

# Max |U| over the run (fieldMinMax record of the generated case), or 1e300
# when the run stopped before its end time
maxU()
{
    local case="$1" dat="$1/postProcessing/UMax/0/fieldMinMax.dat"
    [ -f "$dat" ] || { echo 1e300; return; }
    if ! grep -q "^End" "$case/log.rotatingGranularInterFoam"
    then
        echo 1e300
        return
    fi
    awk '!/^#/ && NF {if ($7 + 0 > m) m = $7 + 0} END {printf "%.6g", m}' "$dat"
}

# setEntry CASE FILE ENTRY VALUE
setEntry()
{
    foamDictionary -entry "$3" -set "$4" "$1/$2" > /dev/null 2>&1 \
    || foamDictionary -entry "$3" -add "$4" "$1/$2" > /dev/null
}

flux=Perot

# run NAME FILL(full|half) MAKEDRUMCASE-OPTIONS... : max |U| of the run
run()
{
    local case="$1" fill="$2"
    shift 2
    runLogged "log.make.$case" makeDrumCase --rpm 0 --end-time 1 "$@" "$case"
    setEntry "$case" system/fvSolution PIMPLE/fluxReconstruction "$flux"
    grep -q "fluxReconstruction *$flux;" "$case/system/fvSolution" \
        || fail "could not set fluxReconstruction $flux in $case"
    if [ "$fill" = full ]
    then
        sed -i 's/^internalField .*/internalField   uniform 1;/' "$case/0.orig/alpha.grains"
        cp "$case/0.orig/alpha.grains" "$case/0/alpha.grains"
    else
        grep -q " 0 of [0-9]* cells cut" "log.make.$case" \
            || fail "$case: the flat surface does not lie on cell faces: $(grep '^fill' "log.make.$case")"
    fi
    (cd "$case" && rotatingGranularInterFoam > log.rotatingGranularInterFoam 2>&1) || true
    maxU "$case"
}

for spec in "full block 20 --2d" "full poly 20 --2d" \
            "half block 40 --2d" "half poly 20 --2d" \
            "half block 40" "half poly 20"
do
    set -- $spec
    fill="$1" mesh="$2" n="$3"
    shift 3
    case="drum-$fill-$mesh-$n${1:+-2d}"
    u=$(run "$case" "$fill" --mesh "$mesh" --n-across "$n" "$@")
    checkLess "max |U| over 1 s at rest, $fill, $mesh, $n across${1:+, 2D} (m/s)" "$u" 1e-6
done

# Control 1: the standard reconstruction, filled O-grid, with the corrected
# snGrad(rho), whose round-off (the Gauss gradient of a uniform rho is not
# exactly zero) excites the mode; uncorrected, nothing excites it
flux=standard
u=$(run control-standard full --2d --n-across 20 --buoyancy-sngrad corrected)
flux=Perot
echo "control: standard reconstruction on the filled O-grid: max |U| = $u m/s"
awk -v u="$u" 'BEGIN { exit !(u > 1e-6) }' \
    || fail "control: the standard reconstruction stayed at rest ($u m/s): the check cannot tell"

# Control 2: the corrected snGrad(rho), half-filled O-grid
u=$(run control-corrected half --2d --n-across 40 --buoyancy-sngrad corrected)
echo "control: corrected snGrad(rho) on the half-filled O-grid: max |U| = $u m/s"
awk -v u="$u" 'BEGIN { exit !(u > 1e-6) }' \
    || fail "control: the corrected buoyancy gradient stayed at rest ($u m/s): the check cannot tell"
echo "quiescent drum: passed"
