#!/bin/bash
# Periodic body-force split: a film of one Newtonian phase (nu = 1e-3 m2/s,
# depth H = 0.01 m, 20 cells across) on a plane periodic in x (cyclic),
# no-slip floor, slip top, the slope set only through constant/g =
# 9.81 (sin 5 deg, -cos 5 deg, 0). The solver must detect the periodic
# direction (1 0 0), apply g_x as a body force and reach (t = 4 H^2/nu) the
# steady half-channel profile
#     u(y) = (g_x/nu) (H y - y^2/2)          (max 0.0427 m/s)
# within 1% of its maximum, with p = rho g cos(5 deg) (H - y) + const
# (relative 1e-9). Control: the packaged interFoam on the same case keeps
# the film at rest (max |u| < 1% of the exact maximum), the limitation the
# split removes.
. "$RGIF_TESTS/testFunctions"

cp -r "$RGIF_TESTS/applications/rotatingGranularInterFoam/periodicFilm" case
runLogged log.blockMesh blockMesh -case case
cp -r case control
runLogged log.rotatingGranularInterFoam rotatingGranularInterFoam -case case
runLogged log.writeCellCentres postProcess -func writeCellCentres -time 0 -case case
grep -q "^End" log.rotatingGranularInterFoam || fail "the solver did not finish"
grep -A1 "^Periodic body-force split" log.rotatingGranularInterFoam
grep -A1 "^Periodic body-force split" log.rotatingGranularInterFoam \
    | grep -q "(1 0 0)  (patches left right)" \
    || fail "the solver did not report the periodic direction (1 0 0)"

# The control: the packaged interFoam (laminar)
cat > control/constant/turbulenceProperties <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object turbulenceProperties; }
simulationType laminar;
DICT
foamDictionary -entry application -set interFoam control/system/controlDict > /dev/null
runLogged log.interFoam interFoam -case control

python3 - <<'PY' > results.txt
import numpy as np
from foamFields import read_internal_field
th = np.radians(5.0)
g, nu, H, rho = 9.81, 1e-3, 0.01, 1470.0
gx = g*np.sin(th)
C = read_internal_field("case/0/C")
n = len(C)
y = C[:, 1]
ua = gx/nu*(H*y - y*y/2)
U = read_internal_field("case/0.4/U", n)
p = read_internal_field("case/0.4/p", n)
print("uMaxExact", ua.max())
print("uMax", U[:, 0].max())
print("uErr", np.abs(U[:, 0] - ua).max()/ua.max())
print("vMax", np.abs(U[:, 1:]).max())
pa = rho*g*np.cos(th)*(H - y)
dp = (p - p.mean()) - (pa - pa.mean())
print("pErr", np.abs(dp).max()/pa.max())
Uc = read_internal_field("control/0.4/U", n)
print("controlUMax", np.abs(Uc).max())
print("controlRatio", np.abs(Uc[:, 0]).max()/ua.max())
PY
cat results.txt
val() { awk -v k="$1" '$1 == k {print $2}' results.txt; }
checkLess "max |u - u_exact| / max u_exact" "$(val uErr)" 0.01
checkLess "max |v|, |w| (m/s)" "$(val vMax)" 1e-9
checkLess "p vs rho g cos(theta) (H - y), relative" "$(val pErr)" 1e-9
checkLess "control (packaged interFoam): max |u| / max u_exact" "$(val controlRatio)" 0.01
echo "periodic body-force split: passed"
