#!/bin/bash
# bench/drumFrontier/run --quick (2D drums of 20 and 30 across at 10 rpm,
# 0.6 s: a reference, the thesis' settings with a short cost window and
# their 3-loop proxy, and two standard variants) runs and writes its table,
# CSV and plot. Checked from the CSV, independently of the script:
#   - 5 rows; the reference's errors are 0;
#   - every error column equals |x - x_ref| (theta) or |x - x_ref|/|x_ref|
#     recomputed from the observables columns (to 1e-9);
#   - the thesis row carries its proxy's observables, and its 50 outer
#     loops cost more than 3 times the proxy's 3 per simulated second;
#   - the pareto column is exactly the set of rows no other row beats in
#     both cost and score.
# (A smoke test of the script: timings on a shared machine decide nothing.)
. "$RGIF_TESTS/testFunctions"

runBenchQuick drumFrontier --jobs 2
requireOutputs drumFrontier.txt drumFrontier.csv drumFrontier_10rpm.png

python3 - out/drumFrontier.csv > checks.txt <<'PY'
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
obs = ["theta_centre", "theta_wall", "h_centre", "h_wall", "u_mid_centre",
       "u_mid_wall"]
print("rows", len(rows))
ref = [r for r in rows if r["variant"] == "reference"][0]
dev = 0.0
for r in rows:
    for k in obs:
        x, x0 = float(r[k]), float(ref[k])
        e = abs(x - x0) if k.startswith("theta") else abs(x - x0) / abs(x0)
        dev = max(dev, abs(e - float(r["err_" + k])))
print("errorRecomputed", dev)
print("referenceError", max(float(ref["err_" + k]) for k in obs))
th = [r for r in rows if r["variant"] == "thesis"][0]
px = [r for r in rows if r["variant"] == th["observablesFrom"]][0]
print("proxyObservables", max(abs(float(th[k]) - float(px[k])) for k in obs))
print("thesisCostRatio", float(th["cpuPerSimSecond"]) /
      float(px["cpuPerSimSecond"]))
others = [r for r in rows if r["variant"] != "reference"]
wrong = 0
for r in others:
    c, s = float(r["cpuPerSimSecond"]), float(r["score"])
    beaten = any(float(o["cpuPerSimSecond"]) <= c and float(o["score"]) <= s
                 and (float(o["cpuPerSimSecond"]) < c or float(o["score"]) < s)
                 for o in others if o is not r)
    wrong += (r["pareto"] == "True") == beaten
print("paretoWrong", wrong)
print("paretoCount", sum(r["pareto"] == "True" for r in others))
PY
cat checks.txt
val() { awk -v k="$1" '$1 == k {print $2}' checks.txt; }
checkRange "rows in drumFrontier.csv" "$(val rows)" 5 5
checkLess "reference's own error" "$(val referenceError)" 0
checkLess "errors recomputed from the observables" "$(val errorRecomputed)" 1e-9
checkLess "thesis row vs its proxy's observables" "$(val proxyObservables)" 0
checkRange "thesis (50 outer loops) / proxy (3) cost" "$(val thesisCostRatio)" 3 1e3
checkLess "rows misclassified as Pareto-optimal or not" "$(val paretoWrong)" 0
checkRange "Pareto-optimal rows" "$(val paretoCount)" 1 4
