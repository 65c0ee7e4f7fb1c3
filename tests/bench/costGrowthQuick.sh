#!/bin/bash
# bench/costGrowth/run --quick (2D drums of 20, 30 and 40 cells across at
# 10 rpm, 0.5 s, cost over 0.2 .. 0.5 s) runs and writes costGrowth.txt,
# costGrowth.csv (3 rows) and costGrowth.png with positive costs, the cell
# counts growing with the resolution and a finite exponent in (0, 3) (a
# smoke test of the script: a timing on a shared machine is not a pass/fail
# criterion).
. "$RGIF_TESTS/testFunctions"

runBenchQuick costGrowth
requireOutputs costGrowth.txt costGrowth.csv costGrowth.png
rows=$(($(wc -l < out/costGrowth.csv) - 1))
[ "$rows" -eq 3 ] || fail "costGrowth.csv has $rows rows, expected 3"
awk -F, 'NR > 1 { if (!($5 > 0 && $6 > 0) || $2 <= prev) bad = 1; prev = $2 }
    END { exit bad }' out/costGrowth.csv \
    || fail "non-positive cost or cell counts not growing in costGrowth.csv"
p=$(sed -n 's/^exponent: CPU time per simulated second ~ cells^\([^ ]*\).*/\1/p' out/costGrowth.txt)
[ -n "$p" ] || fail "no exponent in costGrowth.txt"
checkRange "cost exponent (quick)" "$p" 0 3
