#!/bin/bash
# Parallel round trip: a 2D drum (20 cells across, 20 rpm, 0.3 s,
# the grains avalanching) decomposed with METIS into 2, run with mpirun -np
# 2, reconstructed: U, alpha.grains and p_rgh at the end match the serial
# run to solver tolerance. The parallel DIC/DILU preconditioners differ
# from the serial ones, so every linear solve differs within its
# tolerance; the grains' velocity follows to ~1e-6 m/s (measured 1.3e-6 of
# 0.18 m/s), the air's parasitic velocity (up to ~2 m/s at a 1470:1 density
# ratio) amplifies the differences to ~5e-4 m/s (also with p_rgh relTol 0:
# 5.8e-4), p_rgh differs by ~0.04 Pa of 1800 Pa. Then the parallel run restarts from its
# processor directories (startFrom latestTime) to 0.35 s: it starts at 0.3
# with the angle Omega 0.3, and every processor writes 0.35; reconstructPar
# gives 0.35 too.
. "$RGIF_TESTS/testFunctions"
. "$RGIF_TESTS/reliability/reliabilityFunctions"

T=0.3
makeDrum serial --rpm 20 --end-time $T --write-interval 0.1 --n-procs 2
cp -r serial parallel
grep -q "method *metis" parallel/system/decomposeParDict \
    || fail "the drum case does not decompose with metis"

runLogged log.serial rotatingGranularInterFoam -case serial
runLogged log.decomposePar decomposePar -case parallel
runLogged log.parallel mpirun -np 2 rotatingGranularInterFoam -parallel -case parallel
grep -q "^End" log.parallel || fail "the parallel run did not finish"
grep -q "^nProcs *: 2" log.parallel || fail "the run was not parallel"
runLogged log.reconstructPar reconstructPar -case parallel -latestTime
[ -d parallel/$T ] || fail "reconstructPar wrote no $T"

python3 - $T <<'PY' > results.txt
import sys
import numpy as np
from foamFields import read_internal_field as rd
T = sys.argv[1]
for name in ("U", "alpha.grains", "p_rgh"):
    a = rd("serial/%s/%s" % (T, name))
    b = rd("parallel/%s/%s" % (T, name))
    print("max_%s" % name, np.abs(a).max())
    print("diff_%s" % name, np.abs(a - b).max())
grains = rd("serial/%s/alpha.grains" % T) > 0.5
a, b = rd("serial/%s/U" % T), rd("parallel/%s/U" % T)
print("max_Ugrains", np.linalg.norm(a, axis=1)[grains].max())
print("diff_Ugrains", np.linalg.norm(a - b, axis=1)[grains].max())
PY
cat results.txt
val() { awk -v k="$1" '$1 == k {print $2}' results.txt; }
steps() { grep -c "^Time = " "$1"; }
echo "time steps: serial $(steps log.serial), parallel $(steps log.parallel)"
checkLess "max |U| parallel - serial in the grains (alpha > 0.5) at $T (m/s; max $(val max_Ugrains))" "$(val diff_Ugrains)" 1e-5
checkLess "max |U| parallel - serial, all cells, at $T (m/s; max |U| $(val max_U), in the air)" "$(val diff_U)" 3e-3
checkLess "max |alpha.grains| parallel - serial at $T" "$(val diff_alpha.grains)" 1e-5
checkLess "max |p_rgh| parallel - serial at $T (Pa; max $(val max_p_rgh))" "$(val diff_p_rgh)" 0.2

# Restart from the processor directories
T2=0.35
setEntry parallel system/controlDict endTime $T2
setEntry parallel system/controlDict writeInterval 0.05
runLogged log.parallel2 mpirun -np 2 rotatingGranularInterFoam -parallel -case parallel
grep -q "^End" log.parallel2 || fail "the parallel restart did not finish"
grep -q "Start time directory $T: complete" log.parallel2 \
    || fail "the parallel restart did not start from $T"
for p in 0 1
do
    [ -f parallel/processor$p/$T2/U ] || fail "processor$p wrote no $T2"
done
python3 - $T <<'PY' > angle.txt
import re, sys
t0 = float(sys.argv[1])
lines = [l for l in open("log.parallel2") if l.startswith("Rotating frame: Omega")]
m = re.search(r"Omega = (\S+) rad/s, angle = (\S+) rad", lines[0])
w, a = float(m.group(1)), float(m.group(2))
print(abs(a - w*t0)/(w*t0))
PY
checkLess "parallel restart: relative error of the start angle vs Omega $T" "$(cat angle.txt)" 1e-9
first=$(grep -m1 "^Time = " log.parallel2 | awk '{print $3}')
awk -v t="$first" -v a=$T -v b=$T2 'BEGIN { exit !(t > a && t < b) }' \
    || fail "the parallel restart's first step is at $first, not just after $T"
echo "ok: the parallel restart runs from $T (first step $first) to $T2"
runLogged log.reconstructPar2 reconstructPar -case parallel -latestTime
[ -f parallel/$T2/U ] || fail "reconstructPar wrote no $T2"
echo "parallel round trip: passed"
