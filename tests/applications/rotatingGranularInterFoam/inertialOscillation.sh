#!/bin/bash
# Coriolis force: a doubly periodic 2D box (4 x 4 cells, cyclic in x and y)
# with a uniform velocity U0 = (0.1 0 0) m/s, no gravity, in a frame turning
# at omega = 1 rad/s about z. The exact solution of dU/dt = -2 w x U is the
# inertial oscillation U = U0 (cos 2 omega t, -sin 2 omega t, 0) (clockwise
# for omega > 0). Checked at t = 0.25, 0.5, 0.75, 1 s: |U - U_exact| < 1% of
# |U0| on every cell (time-step error of the explicit Coriolis term ~0.2%);
# a wrong sign or factor gives errors of order |U0|. The field stays
# uniform (1e-12 m/s).
. "$RGIF_TESTS/testFunctions"

cp -r "$RGIF_TESTS/applications/rotatingGranularInterFoam/inertialOscillation" case
runLogged log.blockMesh blockMesh -case case
runLogged log.rotatingGranularInterFoam rotatingGranularInterFoam -case case
grep -q "^End" log.rotatingGranularInterFoam || fail "the solver did not finish"

python3 - <<'PY' > results.txt
import numpy as np
from foamFields import read_internal_field
U0, w = 0.1, 1.0
err, spread = 0.0, 0.0
for d in ["0.25", "0.5", "0.75", "1"]:
    t = float(d)
    U = read_internal_field(f"case/{d}/U", 16)
    Ua = U0*np.array([np.cos(2*w*t), -np.sin(2*w*t), 0.0])
    e = np.abs(U - Ua).max()/U0
    print(f"# t = {d}: U = {U[0]}, exact {Ua}, error {e:.3e}")
    err = max(err, e)
    spread = max(spread, np.abs(U - U[0]).max())
print("err", err)
print("spread", spread)
PY
cat results.txt
val() { awk -v k="$1" '$1 == k {print $2}' results.txt; }
checkLess "max |U - U_exact|/|U0| (inertial oscillation)" "$(val err)" 0.01
checkLess "non-uniformity of U (m/s)" "$(val spread)" 1e-12
echo "inertial oscillation: passed"
