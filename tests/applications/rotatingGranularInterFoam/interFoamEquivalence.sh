#!/bin/bash
# A frame at rest (omega 0, origin at 0 so gh = g.C as interFoam's with
# hRef = 0) and no periodic patches: rotatingGranularInterFoam must give
# interFoam's results with interFoam's buoyancy discretisation
# (PIMPLE buoyancyPotential faceCentre). The packaged damBreak tutorial (laminar, 2268
# cells) run for 0.05 s by both solvers, with its surface tension
# (sigma = 0.07: OpenFOAM's interfaceProperties path) and with sigma = 0
# (the lean path: interface normal only, no curvature): alpha, p_rgh, p
# and U agree to 1e-12 of their ranges.
. "$RGIF_TESTS/testFunctions"

src="$FOAM_TUTORIALS/multiphase/interFoam/laminar/damBreak/damBreak"
[ -d "$src" ] || fail "no damBreak tutorial at $src"

cp -r "$src" base
[ -f base/0/alpha.water.orig ] && cp base/0/alpha.water.orig base/0/alpha.water
sed -i '/#sinclude/d' base/system/controlDict
foamDictionary -entry endTime -set 0.05 base/system/controlDict > /dev/null
foamDictionary -entry writeInterval -set 0.05 base/system/controlDict > /dev/null
foamDictionary -entry writePrecision -set 17 base/system/controlDict > /dev/null
cat > base/constant/rotatingFrameProperties <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object rotatingFrameProperties; }
origin (0 0 0);
axis   (0 0 1);
omega  0;
DICT
# interFoam's buoyancy discretisation (gh at the face centres; the solver's
# default takes it at the free surface, interfaceBuoyancy)
foamDictionary -entry PIMPLE/buoyancyPotential -add faceCentre base/system/fvSolution > /dev/null
runLogged log.blockMesh blockMesh -case base
runLogged log.setFields setFields -case base

for sigma in 0.07 0
do
    for solver in interFoam rotatingGranularInterFoam
    do
        dir="$solver.sigma$sigma"
        cp -r base "$dir"
        foamDictionary -entry sigma -set "$sigma" "$dir/constant/transportProperties" > /dev/null
        runLogged "log.$dir" "$solver" -case "$dir"
        [ -d "$dir/0.05" ] || fail "$solver wrote no 0.05 (sigma $sigma)"
    done
done
grep -q "Surface tension: on" log.rotatingGranularInterFoam.sigma0.07 \
    || fail "sigma 0.07 did not select the surface-tension path"
grep -q "Surface tension: sigma = 0, no curvature" log.rotatingGranularInterFoam.sigma0 \
    || fail "sigma 0 did not select the lean path"

python3 - <<'PY' > results.txt
import numpy as np
from foamFields import read_internal_field
worst = 0.0
for sigma in ["0.07", "0"]:
    for f in ["alpha.water", "p_rgh", "p", "U"]:
        a = read_internal_field(f"interFoam.sigma{sigma}/0.05/{f}")
        b = read_internal_field(f"rotatingGranularInterFoam.sigma{sigma}/0.05/{f}")
        d = np.abs(a - b).max()/max(np.abs(a).max(), 1e-300)
        print(f"# sigma {sigma} {f}: max difference / max |field| = {d:.3e}")
        worst = max(worst, d)
print("worst", worst)
PY
cat results.txt
checkLess "max relative difference to interFoam" "$(awk '$1 == "worst" {print $2}' results.txt)" 1e-12
echo "equality with interFoam for a frame at rest: passed"
