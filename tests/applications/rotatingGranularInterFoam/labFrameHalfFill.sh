#!/bin/bash
# Two phases, the rotating frame against the laboratory frame: the square
# box [-0.5, 0.5]^2 (21 x 21 cells, no-slip walls) half filled with a
# viscous phase (nu = 0.1 m2/s, rho = 1470 kg/m3) under air, turning at
# 5 rpm about its centre, from rest with a horizontal surface, for 2 s:
#   drum: rotatingGranularInterFoam in the box's frame (g(t), centrifugal
#         potential, Coriolis), U_lab written;
#   lab:  the packaged interFoam on the mesh turned by solidBody
#         rotatingMotion, moving walls, fixed g.
# The same cells hold the same fluid in both: at t = 2 s the lab velocity
# of the filled cells (alpha > 0.99 in both) agrees to an rms 5% of its rms
# (measured ~1%), the phase fraction to an rms 0.02 (~0.004) and the
# pressure of the filled cells to an rms 1% (~0.1%). Both refer p to the
# axis (pRefPoint). The air's spurious currents (~1 m/s, interFoam's, in
# both frames) are not compared.
. "$RGIF_TESTS/testFunctions"
. "$RGIF_TESTS/applications/rotatingGranularInterFoam/labFrameFunctions"

cp -r "$RGIF_TESTS/applications/rotatingGranularInterFoam/rigidBox" drum
sed -i "s/^n .*/n       21;/" drum/system/blockMeshDict
foamDictionary -entry endTime -set 2 drum/system/controlDict > /dev/null
foamDictionary -entry deltaT -set 1e-3 drum/system/controlDict > /dev/null
foamDictionary -entry writeInterval -set 1 drum/system/controlDict > /dev/null
foamDictionary -entry progressInterval -set 500 drum/system/controlDict > /dev/null
foamDictionary -entry grains.nu -set 0.1 drum/constant/transportProperties > /dev/null
foamDictionary -entry rpm -set 5 drum/constant/rotatingFrameProperties > /dev/null
# two phases: MULES with the implicit predictor, as the drum cases
sed -i 's/        MULESCorr       no;.*/        MULESCorr       yes;/' drum/system/fvSolution
cat > drum/system/setFieldsDict <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object setFieldsDict; }
defaultFieldValues ( volScalarFieldValue alpha.grains 0 );
regions
(
    boxToCell { box (-1 -1 -1) (1 0 1); fieldValues ( volScalarFieldValue alpha.grains 1 ); }
);
DICT
runLogged log.blockMesh blockMesh -case drum
runLogged log.setFields setFields -case drum

cp -r drum lab
rm -f lab/constant/rotatingFrameProperties
writeLabFrameMotion lab 0.5235987755982988     # 5 rpm
sed -i 's/noSlip;/movingWallVelocity; value uniform (0 0 0);/' lab/0/U
sed -i 's/"pcorr\.\*"/"(pcorr|pcorrFinal)"/; s|^\( *pRefPoint .*\)|\1\n    correctPhi yes;|' lab/system/fvSolution
foamDictionary -entry application -set interFoam lab/system/controlDict > /dev/null

runLogged log.drum rotatingGranularInterFoam -case drum
runLogged log.lab interFoam -case lab
grep -q "^Selecting motion solver: solidBody" log.lab || fail "the lab case did not move its mesh"

python3 - <<'PY' > results.txt
import numpy as np
from foamFields import read_internal_field
rms = lambda v: np.sqrt(np.mean(v*v))
a = read_internal_field("lab/2/alpha.grains")
n = len(a)
ad = read_internal_field("drum/2/alpha.grains", n)
U = read_internal_field("lab/2/U", n)
Ud = read_internal_field("drum/2/U_lab", n)
p = read_internal_field("lab/2/p", n)
pd = read_internal_field("drum/2/p", n)
m = (a > 0.99) & (ad > 0.99)
print("nFilled", m.sum())
print("uRms", rms(U[m] - Ud[m])/rms(U[m]))
print("alphaRms", rms(a - ad))
print("pRms", rms(p[m] - pd[m])/rms(p[m]))
print("volume", abs(ad.sum() - a.sum())/a.sum())
PY
cat results.txt
val() { awk -v k="$1" '$1 == k {print $2}' results.txt; }
checkRange "filled cells compared" "$(val nFilled)" 150 441
checkLess "rms |U_lab - U_interFoam| / rms |U| (filled cells)" "$(val uRms)" 0.05
checkLess "rms |alpha_drum - alpha_lab|" "$(val alphaRms)" 0.02
checkLess "rms |p_drum - p_lab| / rms |p| (filled cells)" "$(val pRms)" 0.01
checkLess "relative difference of the filled volume" "$(val volume)" 1e-6
echo "two phases, rotating frame = laboratory frame: passed"
