#!/bin/bash
#------------------------------------------------------------------------------
# The drum in parallel gives the serial result (rotatingDrumParallel's
# decomposition, reduced): one makeDrumCase half drum (thesis parameters but
# 15 rpm so that the bed flows early, 24 cells across, 1.2 s: the bed
# rises to ~54 deg at 0.7 s, then flows and relaxes; the window 1.0-1.2 s
# is past the first avalanche's peak, where small differences (the linear
# solvers' tolerances, processor-local DIC) only shift its timing)
# run serially and with decomposePar (metis, 2 subdomains), mpirun -np 2,
# reconstructPar. Compared over the summary window (the last 0.05
# revolution, 1.0-1.2 s), the histories sampled at the serial times:
#   mid-surface velocity: the summary means of u_mid_centre within 2%,
#   dynamic angle: the window means, and the median over the window of
#     |theta_centre parallel - serial| (the samples with a value; both runs
#     must have the same number without one), within 0.3 deg (measured: 1e-6 deg
#     and 5e-7 deg, u_mid 1e-7: the runs agree to the solver tolerance;
#     before drumObservables counted the crossings on processor faces, the
#     parallel angle was off by up to 2 deg);
# and the bed must really flow (|u_mid_centre| > 0.01 m/s, so that the
# velocity comparison is not 0 against 0). Prints the speedup (serial wall
# time / parallel wall time; the machine may be shared: noisy).
#------------------------------------------------------------------------------
. "$RGIF_TESTS/testFunctions"

RPM=15
NACROSS=24
ENDTIME=1.2
WINDOW=0.05

# MAKE_OPTIONS: further makeDrumCase options (the coulombFriction variant,
# tests/src/granularBoundaryConditions/coulombParallel.sh)
# The step of the measurements above (maxDeltaT 1e-3 s, maxCo 0.5): the
# window lies past the first avalanche's peak at that step; under the
# default 4e-3 s cap the avalanche comes later (its onset is first order in
# the step), the window falls into it and the Coulomb variant's
# parallel-serial difference grew from 0.05 to 0.18 deg. The default step
# in parallel is covered by reliability.parallelRoundTrip.
runLogged log.makeDrumCase makeDrumCase --rpm $RPM --n-across $NACROSS \
    --end-time $ENDTIME --write-interval $ENDTIME --average-window $WINDOW \
    --max-co 0.5 --max-delta-t 1e-3 \
    --observe-interval 2 --n-procs 2 ${MAKE_OPTIONS:-} serial
grep "mesh:" log.makeDrumCase
# Every p_rgh solve to the absolute tolerance (the template's relTol 0.01
# leaves the non-final correctors' error to the processor-local DIC
# preconditioner, and the avalanche amplifies that difference): the runs
# then differ by the solver tolerance only, which is what is tested
foamDictionary -entry solvers/p_rgh/relTol -set 0 serial/system/fvSolution > /dev/null
grep -q "relTol *0;" serial/system/fvSolution || fail "could not set p_rgh relTol 0"
cp -r serial parallel
grep -q "method *metis" parallel/system/decomposeParDict \
    || fail "system/decomposeParDict of makeDrumCase does not use metis"

start=$(date +%s.%N)
runLogged log.serial rotatingGranularInterFoam -case serial
serialWall=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')

# idle MPI processes yield the processor (the machine may be shared: busy
# polling ranks then slow each other down several times)
export OMPI_MCA_mpi_yield_when_idle=1
runLogged log.decomposePar decomposePar -case parallel
start=$(date +%s.%N)
runLogged log.parallel mpirun -np 2 rotatingGranularInterFoam -parallel -case parallel
parallelWall=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
runLogged log.reconstructPar reconstructPar -latestTime -case parallel
for c in serial parallel
do
    tail -n 5 log.$c | grep -q "^End" || fail "$c run did not finish (log.$c)"
done

python3 - > compare.txt <<'PY' || fail "could not compare the drumObservables outputs"
import numpy as np
import drumObservables as dob
res = {}
for c in ("serial", "parallel"):
    out = dob.output_dir(c)
    res[c] = (dob.summary(out), dob.history(out))
(ss, hs), (sp, hp) = res["serial"], res["parallel"]
t0, t1 = ss["windowStart"], ss["windowEnd"]
m = (hs["time"] >= t0 - 1e-9) & (hs["time"] <= t1 + 1e-9)
print("window %.6g %.6g samples %d" % (t0, t1, m.sum()))
mp = (hp["time"] >= t0 - 1e-9) & (hp["time"] <= t1 + 1e-9)
for key in ("theta_centre", "u_mid_centre"):
    print("mean_%s %.8g %.8g" % (key, ss[key]["mean"], sp[key]["mean"]))
    # samples without a value (no fitted surface, no crossing of the normal
    # line) must be the same in both runs; the others are compared, the
    # parallel history interpolated from its own valid samples
    ns, npar = (~np.isfinite(hs[key][m])).sum(), (~np.isfinite(hp[key][mp])).sum()
    print("nan_samples_%s %d %d" % (key, ns, npar))
    fp = np.isfinite(hp[key])
    fs = m & np.isfinite(hs[key])
    d = np.interp(hs["time"][fs], hp["time"][fp], hp[key][fp]) - hs[key][fs]
    print("median_abs_diff_%s %.6g" % (key, np.median(np.abs(d))))
    print("max_abs_diff_%s %.6g" % (key, np.abs(d).max()))
PY
cat compare.txt
get() { awk -v k="$1" -v j="${2:-2}" '$1 == k { print $j }' compare.txt; }
th_s=$(get mean_theta_centre 2); th_p=$(get mean_theta_centre 3)
u_s=$(get mean_u_mid_centre 2); u_p=$(get mean_u_mid_centre 3)
echo "window means: theta_centre serial $th_s deg, parallel $th_p deg; u_mid_centre serial $u_s m/s, parallel $u_p m/s"
checkRange "serial theta_centre (deg, a flowing bed)" "$th_s" 10 70
checkRange "serial |u_mid_centre| (m/s, a flowing bed)" \
    "$(awk -v u="$u_s" 'BEGIN { print (u < 0 ? -u : u) }')" 0.01 10
checkLess "window mean u_mid_centre parallel / serial - 1" \
    "$(awk -v a="$u_p" -v b="$u_s" 'BEGIN { print a / b - 1 }')" 0.02
for key in theta_centre u_mid_centre
do
    [ "$(get nan_samples_$key 2)" = "$(get nan_samples_$key 3)" ] \
        || fail "$key: samples without a value, serial $(get nan_samples_$key 2), parallel $(get nan_samples_$key 3)"
    echo "ok: $key: the same number of samples without a value ($(get nan_samples_$key 2))"
done
checkLess "window median |theta_centre parallel - serial| (deg)" \
    "$(get median_abs_diff_theta_centre)" 0.3
checkLess "window mean theta_centre parallel - serial (deg)" \
    "$(awk -v a="$th_p" -v b="$th_s" 'BEGIN { print a - b }')" 0.3
awk -v s="$serialWall" -v p="$parallelWall" 'BEGIN {
    printf "speedup: serial %.1f s / parallel (2 processes) %.1f s = %.2f (shared machine: noisy)\n", s, p, s / p }'
