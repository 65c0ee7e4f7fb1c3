#!/bin/bash
# Restart: the rigidBox case (60 rpm) started at t0 = 1.5 s from fields
# written there continues the rotation angle: the angle logged at the start
# is Omega t0 = 3 pi (relative 1e-12), the first step's Omega (t0 + dt), the
# revolutions in the progress line are t/T, and g(t0) is the lab gravity
# turned by -3 pi (i.e. pointing up, (0 9.81 0), 1e-12).
. "$RGIF_TESTS/testFunctions"

cp -r "$RGIF_TESTS/applications/rotatingGranularInterFoam/rigidBox" case
mv case/0 case/1.5
foamDictionary -entry startTime -set 1.5 case/system/controlDict > /dev/null
foamDictionary -entry endTime -set 1.55 case/system/controlDict > /dev/null
runLogged log.blockMesh blockMesh -case case
runLogged log.rotatingGranularInterFoam rotatingGranularInterFoam -case case
grep -q "^End" log.rotatingGranularInterFoam || fail "the solver did not finish"

python3 - <<'PY' > results.txt
import re, math
W = 2*math.pi
lines = open("log.rotatingGranularInterFoam").read().splitlines()
frame = [l for l in lines if l.startswith("Rotating frame: Omega")]
pat = r"angle = (\S+) rad \((\S+) rev\), g = \((\S+) (\S+) (\S+)\)"
m0 = re.search(pat, frame[0])
m1 = re.search(pat, frame[1])
a0, a1 = float(m0.group(1)), float(m1.group(1))
print("angle0", a0)
print("angle0Err", abs(a0 - W*1.5)/(W*1.5))
print("angle1Err", abs(a1 - W*1.505)/(W*1.505))
g0 = [float(m0.group(i)) for i in (3, 4, 5)]
print("g0Err", max(abs(g0[0]), abs(g0[1] - 9.81), abs(g0[2])))
prog = [l for l in lines if l.startswith("Progress:")][-1]
m = re.search(r"t = (\S+) \((\S+) rev\)", prog)
print("revErr", abs(float(m.group(2)) - float(m.group(1))*W/(2*math.pi)))
PY
cat results.txt
val() { awk -v k="$1" '$1 == k {print $2}' results.txt; }
checkLess "relative error of the start angle vs Omega t0 = 3 pi" "$(val angle0Err)" 1e-12
checkLess "relative error of the first step's angle vs Omega (t0 + dt)" "$(val angle1Err)" 1e-12
checkLess "|g(t0) - (0 9.81 0)| (m/s2)" "$(val g0Err)" 1e-12
checkLess "revolutions in the progress line - t/T" "$(val revErr)" 1e-5
echo "restart angle: passed"
