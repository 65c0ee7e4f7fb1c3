# Solver cost benchmark (bench/solverCost/run): the quick mode runs and
# writes its table, CSV and plot with finite ratios (a smoke test, not a
# timing requirement: timings on a shared machine are noise)
rgif_test(bench.solverCostQuick solverCostQuick.sh TIMEOUT 300 LABELS bench quick)

# Cost growth benchmark (bench/costGrowth/run): the quick mode runs and
# writes its table, CSV, plot and a finite exponent
rgif_test(bench.costGrowthQuick costGrowthQuick.sh TIMEOUT 300 LABELS bench quick)

# Accuracy-cost benchmark of the drum's settings (bench/drumFrontier/run):
# the quick mode runs; errors, the thesis' proxy and the Pareto front are
# checked against a recomputation from its CSV
rgif_test(bench.drumFrontierQuick drumFrontierQuick.sh TIMEOUT 300 LABELS bench quick PROCESSORS 2)

# Stability stress benchmark (bench/stabilityStress/run): the quick mode runs
# three stable cases (ok, bounded alpha, no drift) and a fixed 0.2 s step
# that must stop with the maxCoAbort guard's message (failed-clearly)
rgif_test(bench.stabilityStressQuick stabilityStressQuick.sh TIMEOUT 300 LABELS bench quick)
