#!/bin/bash
# bench/inclinedPlaneFrontier/run --quick (the inclined-plane tutorial at 10
# and 20 cells across the layer, time steps maxDeltaT 2e-3 s / maxCo 0.5 and
# maxCo 1 without a maxDeltaT limit, to the tutorial's end time) writes its
# table, CSV and plot, with:
#   - 4 runs, all finished, finite positive CPU times;
#   - the error falling with the resolution at each time-step setting
#     (20 cells: L2 below 1%, 10 cells: above the 20-cell error; measured
#     1.2e-2 and 2.9e-3);
#   - the Pareto front marked correctly: non-empty, no front run beaten in
#     both L2 error and CPU time by another run, every other run beaten by
#     one (recomputed here from the CSV).
. "$RGIF_TESTS/testFunctions"

runBenchQuick inclinedPlaneFrontier
requireOutputs inclinedPlaneFrontier.txt inclinedPlaneFrontier.csv inclinedPlaneFrontier.png

python3 - > check.txt <<'PY' || fail "could not read out/inclinedPlaneFrontier.csv"
import csv, math
rows = list(csv.DictReader(open("out/inclinedPlaneFrontier.csv")))
print("rows", len(rows))
print("notOk", sum(r["status"] != "ok" for r in rows))
ok = [r for r in rows if r["status"] == "ok"]
for r in ok:
    r["e"], r["t"] = float(r["L2"]), float(r["cpu"])
print("minCpu", min((r["t"] for r in ok), default="nan"))
worst = 0.0
for key in set((r["maxDeltaT"], r["maxCo"]) for r in ok):
    e = {int(r["cells"]): r["e"] for r in ok if (r["maxDeltaT"], r["maxCo"]) == key}
    if 10 in e and 20 in e:
        worst = max(worst, e[20] / e[10])
print("maxRatio20over10", worst)
print("maxL2at20", max(r["e"] for r in ok if r["cells"] == "20"))
beats = lambda o, r: o is not r and o["e"] <= r["e"] and o["t"] <= r["t"] \
    and (o["e"] < r["e"] or o["t"] < r["t"])
wrong = sum(int(r["pareto"]) != int(not any(beats(o, r) for o in ok)) for r in ok)
print("front", sum(int(r["pareto"]) for r in ok))
print("wrongFront", wrong)
PY
cat check.txt
get() { awk -v k="$1" '$1 == k { print $2 }' check.txt; }
[ "$(get rows)" = 4 ] || fail "inclinedPlaneFrontier.csv has $(get rows) runs, expected 4"
[ "$(get notOk)" = 0 ] || fail "$(get notOk) runs failed (see out/inclinedPlaneFrontier.txt)"
checkRange "smallest CPU time (s, finite, > 0)" "$(get minCpu)" 1e-3 1e4
checkRange "L2 error 20 cells / 10 cells, worst time-step setting" "$(get maxRatio20over10)" 0 0.9
checkLess "L2 error at 20 cells" "$(get maxL2at20)" 0.01
checkRange "runs on the Pareto front" "$(get front)" 1 4
[ "$(get wrongFront)" = 0 ] || fail "$(get wrongFront) runs marked wrongly on/off the Pareto front"
echo "ok: the Pareto front of the CSV is the non-dominated set"
