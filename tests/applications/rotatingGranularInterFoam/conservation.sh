#!/bin/bash
# Conservation over one revolution: a half-filled 2D O-grid drum (30 cells
# across) of mu(I) grains turning at 10 rpm from a flat surface, one full
# revolution (6 s, the grains avalanche and roll): the granular volume
# sum(alpha V) changes by less than 1e-6 of itself, and alpha stays within
# [-1e-6, 1 + 1e-6] after every time step (the last MULES line of each step
# in the log; the implicit predictor's intermediate values are not the
# solution).
. "$RGIF_TESTS/testFunctions"

runLogged log.makeDrumCase makeDrumCase --2d --n-across 30 --rpm 10 \
    --write-interval 6 --observe-interval 50 drum
grep -q "endTime *6;" drum/system/controlDict \
    || fail "the generated case does not run one revolution (6 s)"
(cd drum && rotatingGranularInterFoam > log.rotatingGranularInterFoam 2>&1) \
    || { tail -20 drum/log.rotatingGranularInterFoam; fail "the solver failed"; }
log=drum/log.rotatingGranularInterFoam
grep -q "^End" "$log" || fail "the solver did not reach the end time"

# Relative drift of the granular volume: the progress line of the last step
drift=$(grep "^Progress: t = 6 " "$log" | tail -1 | sed -n 's/.*(drift \([^)]*\)).*/\1/p')
[ -n "$drift" ] || fail "no progress line at t = 6 s in $log"
rev=$(grep "^Progress: t = 6 " "$log" | tail -1 | sed -n 's/.*(\([0-9.]*\) rev).*/\1/p')
checkRange "revolutions done" "$rev" 0.999 1.001
checkLess "relative change of the granular volume over one revolution" "$drift" 1e-6

# Bounds of alpha after each step (last 'Phase-1' line of each time step)
read -r amin amax nsteps < <(awk '
    /^Time = / { if (l != "") { split(l, f, " "); n++;
                     if (f[1] < lo) lo = f[1]; if (f[2] > hi) hi = f[2] } l = "" }
    /^Phase-1 volume fraction/ { l = $8 " " $11 }
    END { split(l, f, " "); n++; if (f[1] < lo) lo = f[1]; if (f[2] > hi) hi = f[2];
          printf "%.6g %.9g %d\n", lo, hi, n }' lo=0 hi=1 "$log")
echo "alpha over $nsteps steps: min $amin, max $amax"
checkRange "min alpha over the revolution" "$amin" -1e-6 1
checkRange "max alpha over the revolution" "$amax" 0 1.000001

# The grains did move: the run tested a flowing drum, not a rigid one
umid=$(awk '!/^#/ && NF && $1 > 3 { s += $6; n++ } END { if (n) printf "%.6g", s/n; else print 0 }' \
    drum/postProcessing/drumObservables/0/drumObservables.dat)
checkRange "mean mid-surface velocity after 3 s (m/s)" "$umid" 0.05 5
echo "conservation: passed"
