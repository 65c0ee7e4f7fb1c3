#!/bin/bash
# Rigid rotation, one phase: a 2D box [-0.5, 0.5]^2 (11 x 11 cells, no-slip
# walls) completely filled with one phase (alpha = 1), turning at 60 rpm
# about the z axis through its centre, for 0.3 s (more than a quarter
# turn, 0.25 s). In the drum frame the co-rotating fill stays at rest while
# g(t) turns: |U| < 1e-6 m/s at every output time; the pressure follows the
# hydrostatic-centrifugal balance
#     p = rho [g(t).x + 0.5 Omega^2 (x^2 + y^2)],  p = 0 on the axis
# (pRefPoint), with g(t) the lab gravity turned by -Omega t (relative
# error 1e-9); the logged angle is Omega t (1e-12) and g(t = 0.25 s) is
# (-9.81 0 0) (1e-12); the U_lab written is w x r_lab (1e-10 m/s).
. "$RGIF_TESTS/testFunctions"

cp -r "$RGIF_TESTS/applications/rotatingGranularInterFoam/rigidBox" case
runLogged log.blockMesh blockMesh -case case
runLogged log.rotatingGranularInterFoam rotatingGranularInterFoam -case case
runLogged log.writeCellCentres postProcess -func writeCellCentres -time 0 -case case
grep -q "^End" log.rotatingGranularInterFoam || fail "the solver did not finish"

python3 - <<'PY' > results.txt
import os, re
import numpy as np
from foamFields import read_internal_field

case = "case"
W = 2*np.pi*60/60          # rad/s
rho = 1470.0
gLab = np.array([0.0, -9.81, 0.0])
C = read_internal_field(f"{case}/0/C")
n = len(C)

def gFrame(t):
    th = -W*t
    c, s = np.cos(th), np.sin(th)
    return np.array([c*gLab[0] - s*gLab[1], s*gLab[0] + c*gLab[1], 0.0])

times = sorted((d for d in os.listdir(case) if re.fullmatch(r"[0-9.e+-]+", d) and d != "0"),
               key=float)
maxU, maxP = 0.0, 0.0
for d in times:
    t = float(d)
    U = read_internal_field(f"{case}/{d}/U", n)
    p = read_internal_field(f"{case}/{d}/p", n)
    pa = rho*(C @ gFrame(t) + 0.5*W**2*(C[:, 0]**2 + C[:, 1]**2))
    maxU = max(maxU, np.abs(U).max())
    maxP = max(maxP, np.abs(p - pa).max()/np.abs(pa).max())
print("times", " ".join(times))
print("maxU", maxU)
print("maxPErr", maxP)

# U_lab at the quarter turn
d = "0.25"
t = 0.25
Ulab = read_internal_field(f"{case}/{d}/U_lab", n)
th = W*t
xLab = np.column_stack([np.cos(th)*C[:, 0] - np.sin(th)*C[:, 1],
                        np.sin(th)*C[:, 0] + np.cos(th)*C[:, 1], C[:, 2]])
expected = np.cross([0, 0, W], xLab)
print("UlabErr", np.abs(Ulab - expected).max())

# Logged angles and g(t)
angErr = 0.0
gErr = None
t = None
for line in open("log.rotatingGranularInterFoam"):
    m = re.match(r"^Time = (\S+)", line)
    if m:
        t = float(m.group(1))
    m = re.match(r"^Rotating frame: Omega = (\S+) rad/s, angle = (\S+) rad .*g = \((\S+) (\S+) (\S+)\)", line)
    if m and t is not None:
        angErr = max(angErr, abs(float(m.group(2)) - W*t)/max(W*t, 1e-300))
        if abs(t - 0.25) < 1e-9:
            g = np.array([float(m.group(i)) for i in (3, 4, 5)])
            gErr = np.abs(g - np.array([-9.81, 0, 0])).max()
print("angleErr", angErr)
print("gQuarterErr", gErr)
PY
cat results.txt
val() { awk -v k="$1" '$1 == k {print $2}' results.txt; }
grep -q "0.25" <<< "$(grep ^times results.txt)" || fail "no output at the quarter turn"
checkLess "max |U| over the output times (m/s)" "$(val maxU)" 1e-6
checkLess "max relative error of p vs the hydrostatic-centrifugal balance" "$(val maxPErr)" 1e-9
checkLess "max |U_lab - w x r_lab| at the quarter turn (m/s)" "$(val UlabErr)" 1e-10
checkLess "max relative error of the logged angle vs Omega t" "$(val angleErr)" 1e-12
checkLess "|g(0.25 s) - (-9.81 0 0)| (m/s2, from the log)" "$(val gQuarterErr)" 1e-12
echo "rigid rotation: passed"
