#!/bin/bash
# bench/stabilityStress/run --quick (2D drums, 20 cells across, 0.3 s: the
# base case at 5 rpm, 30 rpm, beta 1, and a fixed step of 0.2 s at 30 rpm)
# runs and writes stabilityStress.txt, .csv (4 rows) and .png; the three
# stable cases are "ok" with End, no NaN, alpha within [-1e-6, 1 + 1e-6],
# a volume drift below 1e-6 and positive CPU times; the fixed-step case is
# "failed-clearly" with the solver's maxCoAbort message (the guard fired
# and the script recognised it), not a crash or a silent NaN.
. "$RGIF_TESTS/testFunctions"

runBenchQuick stabilityStress --force
requireOutputs stabilityStress.txt stabilityStress.csv stabilityStress.png

# A column of a case's row, by the header's name
col()
{
    python3 - "$1" "$2" <<'PY'
import csv, sys
rows = {r["case"]: r for r in csv.DictReader(open("out/stabilityStress.csv"))}
print(rows[sys.argv[1]][sys.argv[2]] if sys.argv[1] in rows else "missing")
PY
}

rows=$(($(wc -l < out/stabilityStress.csv) - 1))
[ "$rows" -eq 4 ] || fail "stabilityStress.csv has $rows rows, expected 4"
for c in base rpm30 beta1
do
    s=$(col $c status)
    [ "$s" = ok ] || fail "case $c: status '$s', expected ok"
    [ "$(col $c finished)" = True ] || fail "case $c: not finished"
    [ "$(col $c nan)" = False ] || fail "case $c: NaN in its log"
    checkRange "$c min alpha" "$(col $c minAlpha)" -1e-6 1
    checkRange "$c max alpha" "$(col $c maxAlpha)" 0.5 1.000001
    checkLess "$c volume drift" "$(col $c drift)" 1e-6
    checkRange "$c CPU time" "$(col $c cpu)" 0.01 1e4
    checkRange "$c end time reached" "$(col $c tReached)" 0.2999 0.3001
done
s=$(col fixedDt0.2 status)
[ "$s" = failed-clearly ] \
    || fail "fixed 0.2 s step: status '$s', expected failed-clearly"
col fixedDt0.2 reason | grep -q "above maxCoAbort" \
    || fail "fixed 0.2 s step: the reason is not the maxCoAbort guard's: $(col fixedDt0.2 reason)"
grep -q "^statuses: failed-clearly 1, ok 3$" out/stabilityStress.txt \
    || fail "stabilityStress.txt: no line 'statuses: failed-clearly 1, ok 3'"
