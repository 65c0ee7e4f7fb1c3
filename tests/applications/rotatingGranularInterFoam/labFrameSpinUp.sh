#!/bin/bash
# The rotating frame against the laboratory frame: a square box (2D,
# [-0.5, 0.5]^2, no-slip walls, one phase, nu = 0.01 m2/s, no gravity)
# spun up from rest about its centre, Omega(t) = 4 pi t rad/s (a table),
# solved twice:
#   drum: rotatingGranularInterFoam in the box's frame (Coriolis,
#         centrifugal and Euler forces, walls at rest), U_lab written;
#   lab:  the packaged pimpleFoam in the laboratory frame, the mesh turned
#         by solidBody rotatingMotion with the same table, moving walls.
# At t = 0.3 s (Omega = 3.8 rad/s, the fluid lagging behind the box) the
# lab velocities must agree: the rms of U_lab - U_pimpleFoam, relative to
# the rms of the velocity relative to the rigid rotation, is < 5% on a
# 21 x 21 mesh (dt 1e-3 s) and < 2% on 41 x 41 (dt 5e-4 s), and it
# decreases by more than 2x under that refinement (the two frames differ
# by discretisation error only); the relative flow turns against the
# rotation (angular momentum < 0). The pressure, the same in both frames
# (ours p = p_rgh + rho gh with the centrifugal potential), agrees to an
# rms 15% (21 x 21) and 5% (41 x 41), also converging: in 2D the Coriolis
# force is a gradient and shows only in p (a wrong sign: 780%); the
# velocity checks the Euler force (a wrong sign: 200%).
. "$RGIF_TESTS/testFunctions"
. "$RGIF_TESTS/applications/rotatingGranularInterFoam/labFrameFunctions"

table="table ((0 0) (0.5 6.283185307179586) (100 6.283185307179586))"

makeCases()
{
    local n="$1" dt="$2" drum="drum$1" lab="lab$1"
    cp -r "$RGIF_TESTS/applications/rotatingGranularInterFoam/rigidBox" "$drum"
    sed -i "s/^n .*/n       $n;/" "$drum/system/blockMeshDict"
    foamDictionary -entry endTime -set 0.3 "$drum/system/controlDict" > /dev/null
    foamDictionary -entry deltaT -set "$dt" "$drum/system/controlDict" > /dev/null
    foamDictionary -entry writeInterval -set 0.3 "$drum/system/controlDict" > /dev/null
    foamDictionary -entry progressInterval -set 100 "$drum/system/controlDict" > /dev/null
    foamDictionary -entry value -set "(0 0 0)" "$drum/constant/g" > /dev/null
    foamDictionary -entry grains.nu -set 0.01 "$drum/constant/transportProperties" > /dev/null
    cat > "$drum/constant/rotatingFrameProperties" <<DICT
FoamFile { version 2.0; format ascii; class dictionary; object rotatingFrameProperties; }
origin  (0 0 0);
axis    (0 0 1);
omega   $table;
DICT
    runLogged "log.blockMesh.$drum" blockMesh -case "$drum"

    # The same box in the laboratory frame
    cp -r "$drum" "$lab"
    rm -f "$lab"/constant/{rotatingFrameProperties,g,transportProperties} "$lab/0/alpha.grains"
    cat > "$lab/constant/transportProperties" <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object transportProperties; }
transportModel  Newtonian;
nu              0.01;
DICT
    writeLabFrameMotion "$lab" "$table"
    cat > "$lab/0/U" <<'DICT'
FoamFile { version 2.0; format ascii; class volVectorField; object U; }
dimensions      [0 1 -1 0 0 0 0];
internalField   uniform (0 0 0);
boundaryField
{
    walls           { type movingWallVelocity; value uniform (0 0 0); }
    frontAndBack    { type empty; }
}
DICT
    rm -f "$lab/0/p_rgh"
    cat > "$lab/0/p" <<'DICT'
FoamFile { version 2.0; format ascii; class volScalarField; object p; }
dimensions      [0 2 -2 0 0 0 0];
internalField   uniform 0;
boundaryField
{
    walls           { type zeroGradient; }
    frontAndBack    { type empty; }
}
DICT
    foamDictionary -entry application -set pimpleFoam "$lab/system/controlDict" > /dev/null
    sed -i 's/div(rhoPhi,U)/div(phi,U)/; s/(rho\*nuEff)/nuEff/' "$lab/system/fvSchemes"
    sed -i 's/p_rgh/p/g; s/"pcorr\.\*"/"(pcorr|pcorrFinal)"/; s|^ *pRefPoint .*|    pRefCell 0;\n    correctPhi yes;|' "$lab/system/fvSolution"
}

makeCases 21 1e-3
makeCases 41 5e-4
for n in 21 41
do
    runLogged "log.drum$n" rotatingGranularInterFoam -case "drum$n"
    runLogged "log.lab$n" pimpleFoam -case "lab$n"
    runLogged "log.C$n" postProcess -func writeCellCentres -time 0 -case "drum$n"
    grep -q "^Selecting motion solver: solidBody" "log.lab$n" \
        || fail "the lab case did not move its mesh"
done

python3 - <<'PY' > results.txt
import numpy as np
from foamFields import read_internal_field
t, a = 0.3, 4*np.pi
theta, Om = 0.5*a*t*t, a*t
R = np.array([[np.cos(theta), -np.sin(theta), 0],
              [np.sin(theta),  np.cos(theta), 0], [0, 0, 1]])
for n in (21, 41):
    C = read_internal_field(f"drum{n}/0/C")
    m = len(C)
    Ulab = read_internal_field(f"drum{n}/0.3/U_lab", m)
    Upim = read_internal_field(f"lab{n}/0.3/U", m)
    U = read_internal_field(f"drum{n}/0.3/U", m)
    rel = Upim - np.cross([0, 0, Om], C @ R.T)
    rms = lambda v: np.sqrt(np.mean(np.sum(v*v, axis=1)))
    print(f"rms{n}", rms(Ulab - Upim)/rms(rel))
    print(f"max{n}", np.abs(Ulab - Upim).max()/np.abs(rel).max())
    print(f"L{n}", np.mean(C[:, 0]*U[:, 1] - C[:, 1]*U[:, 0]))
    # The pressure is the same in both frames (p = p_rgh + rho gh holds
    # the centrifugal potential; pimpleFoam's p is kinematic): compared
    # relative to the cell on the axis
    pd = read_internal_field(f"drum{n}/0.3/p", m)/1470.0
    pl = read_internal_field(f"lab{n}/0.3/p", m)
    i0 = np.argmin(np.sum(C[:, :2]**2, axis=1))
    pd, pl = pd - pd[i0], pl - pl[i0]
    print(f"prms{n}", np.sqrt(np.mean((pd - pl)**2))/np.sqrt(np.mean(pl**2)))
PY
cat results.txt
val() { awk -v k="$1" '$1 == k {print $2}' results.txt; }
checkLess "rms |U_lab - U_pimpleFoam| / rms |U_rel|, 21 x 21" "$(val rms21)" 0.05
checkLess "rms |U_lab - U_pimpleFoam| / rms |U_rel|, 41 x 41" "$(val rms41)" 0.02
checkRange "reduction of the difference under refinement" \
    "$(awk -v a="$(val rms21)" -v b="$(val rms41)" 'BEGIN {print a/b}')" 2 1e9
checkLess "rms |p/rho - p_pimpleFoam| / rms |p_pimpleFoam|, 21 x 21" "$(val prms21)" 0.15
checkLess "rms |p/rho - p_pimpleFoam| / rms |p_pimpleFoam|, 41 x 41" "$(val prms41)" 0.05
checkRange "reduction of the pressure difference under refinement" \
    "$(awk -v a="$(val prms21)" -v b="$(val prms41)" 'BEGIN {print a/b}')" 2 1e9
checkRange "mean angular momentum of the relative flow (m2/s, < 0: lagging)" "$(val L41)" -1e9 -1e-3
echo "rotating frame = laboratory frame (spin-up): passed"
