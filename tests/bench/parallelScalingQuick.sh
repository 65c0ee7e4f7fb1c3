#!/bin/bash
# bench/parallelScaling/run --quick (2D drum, 30 cells across, 20 rpm so the
# bed flows within 0.6 s; serial, metis 2 and scotch 2, window 0.3 .. 0.6 s;
# decomposePar alone for N = 2, 4, 8) writes its table, CSVs and plot, with:
#   - one row per run: serial and each decomposition method (metis
#     required; scotch when its library is built), finite positive speedups
#     (not a timing requirement: the machine is shared);
#   - the window means of the observables in parallel equal to the serial
#     ones: theta within 0.1 deg, h and u_mid (centre and wall) within 1%
#     (measured: 3e-5 deg, 2e-6; the runs differ by the solver tolerances);
#   - the decomposition: processor faces positive and growing with N, the
#     largest subdomain shrinking with N, for every method.
. "$RGIF_TESTS/testFunctions"

runBenchQuick parallelScaling
requireOutputs parallelScaling.txt parallelScaling.csv parallelScaling_decomposition.csv parallelScaling.png

python3 - > check.txt <<'PY' || fail "could not read the CSVs of out/"
import csv, math
runs = list(csv.DictReader(open("out/parallelScaling.csv")))
dec = list(csv.DictReader(open("out/parallelScaling_decomposition.csv")))
methods = sorted(set(d["method"] for d in dec))
print("methods", " ".join(methods))
print("hasMetis", int("metis" in methods))
print("rows", len(runs), "expected", 1 + len(methods))
print("serialRows", sum(r["run"] == "serial" for r in runs))
par = [r for r in runs if r["run"] != "serial"]
print("minSpeedup", min(float(r["speedup"]) for r in par))
th = max(abs(float(r[k])) for r in par for k in ("d_theta_centre", "d_theta_wall"))
rel = max(abs(float(r["rel_" + k])) for r in par
          for k in ("h_centre", "h_wall", "u_mid_centre", "u_mid_wall"))
print("maxThetaDiff", th)
print("maxRelDiff", rel)
print("uMid", min(abs(float(r["u_mid_centre"])) for r in runs))
bad = 0
for m in methods:
    dd = sorted((d for d in dec if d["method"] == m), key=lambda d: int(d["nProcs"]))
    f = [int(d["totalProcFaces"]) for d in dd]
    c = [int(d["maxCells"]) for d in dd]
    print("procFaces", m, *f, "maxCells", *c)
    if len(dd) < 3 or f[0] <= 0 or any(b <= a for a, b in zip(f, f[1:])) \
            or any(b >= a for a, b in zip(c, c[1:])):
        bad = 1
print("badDecomposition", bad)
PY
cat check.txt
get() { awk -v k="$1" -v j="${2:-2}" '$1 == k { print $j }' check.txt; }
[ "$(get hasMetis)" = 1 ] || fail "no metis decomposition in the results"
[ "$(get rows)" = "$(get rows 4)" ] || fail "parallelScaling.csv has $(get rows) runs, expected $(get rows 4)"
[ "$(get serialRows)" = 1 ] || fail "parallelScaling.csv: $(get serialRows) serial runs, expected 1"
checkRange "smallest speedup (finite, > 0)" "$(get minSpeedup)" 1e-3 100
checkRange "serial |u_mid_centre| (m/s, a flowing bed)" "$(get uMid)" 0.05 10
checkLess "max |theta parallel - serial|, window means (deg)" "$(get maxThetaDiff)" 0.1
checkLess "max relative difference of h, u_mid, window means" "$(get maxRelDiff)" 0.01
[ "$(get badDecomposition)" = 0 ] \
    || fail "processor faces not positive and growing with N (or cells per processor not shrinking)"
echo "ok: processor faces positive and growing with N for $(get methods 2) $(get methods 3)"
