#!/bin/bash
# bench/solverCost/run --quick (2 alternating runs of 30 fixed steps per
# solver, damBreak with sigma = 0 and the mu(I) column at Omega = 0) runs
# and writes solverCost.txt, solverCost.csv (8 runs) and solverCost.png,
# with finite positive per-step times and ratios ours/interFoam in
# (0.2, 5) (a sanity range: the goals, 1.0 and 1.15, are not checked here,
# timings of a shared machine are too noisy for a pass/fail test).
. "$RGIF_TESTS/testFunctions"

runBenchQuick solverCost
requireOutputs solverCost.txt solverCost.csv solverCost.png
rows=$(($(wc -l < out/solverCost.csv) - 1))
[ "$rows" -eq 8 ] || fail "solverCost.csv has $rows runs, expected 8 (2 cases x 2 solvers x 2 runs)"
awk -F, 'NR > 1 && !($6 > 0 && $6 < 1e3) { bad = 1; print "bad per-step time: " $0 } END { exit bad }' \
    out/solverCost.csv || fail "non-finite or non-positive per-step time in solverCost.csv"
for c in damBreak column
do
    ratio=$(awk -v c="$c" '$1 == c {print $6}' out/solverCost.txt)
    [ -n "$ratio" ] || fail "no ratio for case $c in solverCost.txt"
    checkRange "median ratio ours/interFoam per step ($c, quick)" "$ratio" 0.2 5
done
