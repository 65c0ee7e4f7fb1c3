#!/bin/bash
#------------------------------------------------------------------------------
# drumObservables inside a running solver (functions of controlDict: execute
# every 2 time steps and at write times, write at write times, end() at the
# end). The solver
# is scalarTransportFoam with U = 0 and no diffusion, so its T (the alpha of
# the synthetic drum, a flat surface at 25 deg at t = 0) stays what it is in
# the drum frame, which turns at 10 rpm: in the lab frame the surface turns
# rigidly, theta(t) = 25 deg + Omega t exactly, h = the distance of the
# surface from the axis, u_mid = Omega h. History, profiles and summary must
# be written and parse; the summary window is 0.005 rev = 0.03 s. Then a
# restart must join the earlier history in its averages.
#------------------------------------------------------------------------------
. "$RGIF_TESTS/testFunctions"

cp -r "$RGIF_TESTS/src/drumFunctionObjects/drumCase" case
cd case
runLogged log.blockMesh blockMesh
mkdir -p 0
runLogged log.cellCentres postProcess -func writeCellCentres -time 0
python3 "$RGIF_TESTS/src/drumFunctionObjects/makeFields.py" . --times "" --rigid 0
sed 's/object      alpha.grains;/object      T;/' 0/alpha.grains > 0/T
grep -q "object      T;" 0/T || fail "could not write 0/T"
rm -f 0/C 0/Cx 0/Cy 0/Cz

echo "DT              0;" >> constant/transportProperties
cat > system/fvSchemes <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object fvSchemes; }
ddtSchemes      { default Euler; }
gradSchemes     { default Gauss linear; }
divSchemes      { default none; div(phi,T) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes   { default corrected; }
DICT
cat > system/fvSolution <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object fvSolution; }
solvers { T { solver PBiCGStab; preconditioner DILU; tolerance 1e-12; relTol 0; } }
SIMPLE { nNonOrthogonalCorrectors 0; }
DICT
cat > system/controlDict <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }
application     scalarTransportFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         0.1;
deltaT          0.01;
writeControl    timeStep;
writeInterval   5;
writeFormat     ascii;
writePrecision  16;
timeFormat      general;
timePrecision   6;
runTimeModifiable false;

functions
{
    drum
    {
        type            drumObservables;
        libs            ("libdrumFunctionObjects.so");
        executeControl  timeStep;
        executeInterval 2;
        writeControl    writeTime;
        alpha           T;
        averageWindow   0.005;
        writePrecision  16;
    }
}
DICT
runLogged log.scalarTransportFoam scalarTransportFoam

python3 - <<'PYEOF' || fail "history, profiles or summary wrong"
import json, math, sys
import numpy as np
import drumObservables as dob

out = dob.output_dir(".", "drum")
h = dob.history(out)
omega = 2 * math.pi * 10 / 60
exp = json.load(open("expected.json"))
lam = exp["lambda"]
bad = []
def check(name, v, e, tol):
    ok = abs(v - e) <= tol
    print("%s: %s = %.10g (expected %.10g, tolerance %.3g)"
          % ("ok" if ok else "FAILED", name, v, e, tol))
    if not ok:
        bad.append(name)
# every 2 steps, and at the write time 0.05 (timeControl executes before
# it writes)
t_exp = np.array([0.02, 0.04, 0.05, 0.06, 0.08, 0.1])
check("history rows", len(h["time"]), len(t_exp), 0)
check("history times max error", np.max(np.abs(h["time"] - t_exp)), 0,
      1e-12)
th = 25 + np.degrees(omega * h["time"])
for w in ("centre", "wall"):
    check("max |theta_%s - (25 deg + Omega t)|" % w,
          np.max(np.abs(h["theta_" + w] - th)), 0, 0.1)
    check("max |h_%s - lambda|" % w, np.max(np.abs(h["h_" + w] - lam)), 0,
          0.01 * 0.05 / 13)
    check("max |u_mid_%s - Omega lambda| / (Omega lambda)" % w,
          np.max(np.abs(h["u_mid_" + w] - omega * lam)) / (omega * lam),
          0, 1e-6)
times = dob.output_times(out)
check("profile output times", len(times), 2, 0)
p = dob.profile(out, times[-1], "centre")
check("profile rows", len(p["d"]), 200, 1)
s = dob.summary(out)
check("summary windowSamples (t = 0.08, 0.1)", s["windowSamples"], 2, 0)
check("summary windowEnd", s["windowEnd"], 0.1, 1e-12)
# two samples: each stands for half the span, the plain mean
check("summary theta_centre mean", s["theta_centre"]["mean"],
      np.mean(h["theta_centre"][-2:]), 1e-9)
check("summary theta_centre std", s["theta_centre"]["std"],
      np.std(h["theta_centre"][-2:]), 1e-9)
check("summary Omega", s["Omega"], omega, 1e-12)
check("summary beta", s["beta"], 0.1, 1e-12)
sys.exit(1 if bad else 0)
PYEOF

# Restart from t = 0.1 to 0.16 with a window of 0.01 rev (0.06 s): the
# summary must average the row t = 0.1 of the first run's history with the
# new rows 0.12, 0.14, 0.15 (write time), 0.16, weighted by time (each row
# standing for the times nearer to it than to its neighbours: 0.01, 0.02,
# 0.015, 0.01, 0.005 s)
foamDictionary -entry endTime -set 0.16 system/controlDict > /dev/null
foamDictionary -entry startFrom -set latestTime system/controlDict > /dev/null
foamDictionary -entry functions/drum/averageWindow -set 0.01 \
    system/controlDict > /dev/null
runLogged log.scalarTransportFoam.restart scalarTransportFoam
[ -f postProcessing/drum/0.1/drumObservables.dat ] \
    || fail "the restarted run wrote no postProcessing/drum/0.1/drumObservables.dat"

python3 - <<'PYEOF' || fail "summary of the restarted run wrong"
import math, sys
import numpy as np
import drumObservables as dob

out = dob.output_dir(".", "drum")
s = dob.summary(out)
t = np.array([0.1, 0.12, 0.14, 0.15, 0.16])
theta = 25 + np.degrees(2 * math.pi * 10 / 60 * t)
w = np.array([0.01, 0.02, 0.015, 0.01, 0.005])
mean = (w * theta).sum() / w.sum()
std = math.sqrt((w * (theta - mean)**2).sum() / w.sum())
bad = []
for name, v, e, tol in (
        ("windowSamples (0.1 of the first run, 0.12 .. 0.16)",
         s["windowSamples"], len(t), 0),
        ("windowStart", s["windowStart"], 0.1, 1e-9),
        ("theta_centre time-weighted mean", s["theta_centre"]["mean"], mean,
         1e-9),
        ("theta_centre time-weighted std", s["theta_centre"]["std"], std,
         1e-9)):
    ok = abs(v - e) <= tol
    print("%s: restart summary %s = %.10g (expected %.10g, tolerance %.3g)"
          % ("ok" if ok else "FAILED", name, v, e, tol))
    if not ok:
        bad.append(name)
h = dob.history(out)
ok = len(h["time"]) == 10
print("%s: joined history rows = %d (expected 10)"
      % ("ok" if ok else "FAILED", len(h["time"])))
sys.exit(1 if bad or not ok else 0)
PYEOF
