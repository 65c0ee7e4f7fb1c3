#!/bin/bash
# Restart: a 2D drum (20 cells across, 20 rpm, adjustable time
# step, the grains avalanching) run to T = 0.4 s in one go, and separately to
# T/2 = 0.2 s, stopped, restarted (startFrom latestTime) and run to T. The
# restarted run must take the same time steps (v1912 restores deltaT,
# deltaT0 and the time index from <T/2>/uniform/time), continue the
# rotation angle and g(t) from T/2 (the first logged angle is Omega T/2,
# not 0) and end with the same fields: U, alpha.grains and p_rgh at T agree
# to the written precision (writePrecision 10).
. "$RGIF_TESTS/testFunctions"
. "$RGIF_TESTS/reliability/reliabilityFunctions"

T=0.4
makeDrum full --rpm 20 --end-time $T --write-interval 0.1
cp -r full half

runLogged log.full rotatingGranularInterFoam -case full
setEntry half system/controlDict endTime 0.2
runLogged log.half1 rotatingGranularInterFoam -case half
setEntry half system/controlDict endTime $T
runLogged log.half2 rotatingGranularInterFoam -case half
for l in log.full log.half1 log.half2
do
    grep -q "^End" $l || fail "$l: the solver did not finish"
done
grep -q "Start time directory 0.2: complete" log.half2 \
    || fail "the restart did not start from 0.2"

python3 - "$T" <<'PY' > results.txt
import re, sys, math
import numpy as np
from foamFields import read_internal_field as rd
T = sys.argv[1]

def steps(log):
    text = open(log).read()
    return [float(t) for t in re.findall(r"^Time = (\S+)$", text, re.M)]

def frame(log):
    return [l for l in open(log).read().splitlines()
            if l.startswith("Rotating frame: Omega")]

full, h1, h2 = steps("log.full"), steps("log.half1"), steps("log.half2")
print("stepsFull", len(full))
print("stepsHalf", len(h1) + len(h2))
both = h1 + h2
n = min(len(full), len(both))
print("stepTimeDiff", max(abs(a - b) for a, b in zip(full[:n], both[:n]))
      if len(full) == len(both) else 1)

# angle and g at the restart and at the first step after it
pat = r"Omega = (\S+) rad/s, angle = (\S+) rad .*g = \((\S+) (\S+) (\S+)\)"
f2 = frame("log.half2")
m0 = re.search(pat, f2[0])
omega, a0 = float(m0.group(1)), float(m0.group(2))
print("angleStart", a0)
print("angleStartErr", abs(a0 - omega*0.2)/(omega*0.2))
fullFrame = frame("log.full")
i = len(h1)  # index of the first step after 0.2 in the full run
mf, mh = re.search(pat, fullFrame[i + 1]), re.search(pat, f2[1])
print("angleStep1Diff", abs(float(mf.group(2)) - float(mh.group(2))))
print("gStep1Diff", max(abs(float(mf.group(k)) - float(mh.group(k)))
                        for k in (3, 4, 5)))
for name in ("U", "alpha.grains", "p_rgh"):
    a = rd("full/%s/%s" % (T, name))
    b = rd("half/%s/%s" % (T, name))
    print("max_%s" % name, np.abs(a).max())
    print("diff_%s" % name, np.abs(a - b).max())
PY
cat results.txt
val() { awk -v k="$1" '$1 == k {print $2}' results.txt; }
[ "$(val stepsFull)" = "$(val stepsHalf)" ] \
    || fail "time steps: $(val stepsFull) in one run, $(val stepsHalf) with the restart"
echo "ok: both runs take $(val stepsFull) time steps"
checkLess "max difference of the step times (s)" "$(val stepTimeDiff)" 1e-12
checkLess "relative error of the restart angle vs Omega T/2" "$(val angleStartErr)" 1e-9
checkLess "angle of the first step after T/2, restart - one run (rad)" "$(val angleStep1Diff)" 1e-9
checkLess "g of the first step after T/2, restart - one run (m/s2)" "$(val gStep1Diff)" 1e-8
checkLess "max |U(T)| difference (m/s; max |U| $(val max_U))" "$(val diff_U)" 1e-6
checkLess "max |alpha.grains(T)| difference" "$(val diff_alpha.grains)" 1e-7
checkLess "max |p_rgh(T)| difference (Pa; max |p_rgh| $(val max_p_rgh))" "$(val diff_p_rgh)" 1e-3
echo "restart: passed"
