#!/bin/bash
#------------------------------------------------------------------------------
# bin/drumSweep on a tiny 2D drum (20 cells across, 0.5 s at 5, 10, 15 rpm,
# summary window 0.02 rev):
# - the power-law fit recovers y = 2 x^0.37 exactly (1e-9), and failed runs
#   are left out of the fits, and so are observables found in fewer than
#   --min-valid of a run's window samples;
# - bad options are refused with the option's name;
# - sweep.csv parses, has one row per rate, status ok, the rates asked for
#   and finite means and stds; sweep.png is written, and sweepFits.json fits
#   exactly the runs whose observable was found in half the window;
# - a second call resumes: every case is skipped and the table is the same;
#   a call with other makeDrumCase options on the same sweep is refused;
# - --until-steady: a 15 rpm drum from rest, first run 0.5 s with a window
#   of 0.05 rev, must be run on (the window of the first avalanche is not
#   steady) until its window is steady or it has run the 0.375 revolutions
#   allowed (1.5 s, a write time): its history is continuous from 0 to its
#   last time,
#   the summary's revolutions and steady say which, and the CSV counts the
#   extensions.
#------------------------------------------------------------------------------
. "$RGIF_TESTS/testFunctions"

# Fitting function and table logic, on synthetic data
python3 - <<'PYEOF' || fail "power-law fit or table logic wrong"
import math, sys
import numpy as np
import drumSweep as ds
from testChecks import Checks

checks = Checks()
def check(name, v, e, tol):
    checks.record(abs(v - e) <= tol, name, "%s = %.12g (expected %.12g, "
                  "tolerance %.3g)" % (name, v, e, tol))

x = np.array([0.26, 0.52, 1.05, 1.57])
f = ds.fit_power_law(x, 2 * x ** 0.37)
check("fitted exponent n of y = 2 x^0.37", f["n"], 0.37, 1e-9)
check("fitted coefficient c of y = 2 x^0.37", f["c"], 2.0, 1e-9)
check("standard error of n on exact data", f["n_stderr"], 0.0, 1e-9)
f = ds.fit_power_law(x[:2], 2 * x[:2] ** 0.37)
check("fitted exponent from two points", f["n"], 0.37, 1e-9)
check("fit from one distinct rate is refused (None)",
      0 if ds.fit_power_law([1, 1], [2, 3]) is None else 1, 0, 0)
# a failed row (huge h) must not enter the fit
rows = []
for i, Om in enumerate(x):
    r = {c: float("nan") for c in ds.COLUMNS}
    r.update(name="r%d" % i, status="ok", message="", Omega=Om, AR=0.1,
             beta=0.1, rpm=Om * 30 / math.pi)
    for o in ds.OBSERVABLES:
        r[o + "_mean"] = 3 * Om ** -0.5
    rows.append(r)
rows[2]["status"] = "failed"
rows[2]["h_wall_mean"] = 1e3
t = ds.fit_table(rows)
check("exponent of h_wall with a failed run left out",
      t["groups"][0]["fits"]["h_wall"]["n"], -0.5, 1e-9)
check("points in that fit", t["groups"][0]["fits"]["h_wall"]["points"], 3, 0)
check("failed runs listed as not fitted", len(t["notFitted"]), 1, 0)
# an observable found in 1 of 10 window samples is left out of its fit
for r in rows:
    r["windowSamples"] = 10
    for o in ds.OBSERVABLES:
        r[o + "_n"] = 10
rows[1]["theta_wall_n"] = 1
rows[1]["theta_wall_mean"] = 1e3
t = ds.fit_table(rows, min_valid=0.5)
g = t["groups"][0]
check("exponent of theta_wall with a 10%-valid run left out",
      g["fits"]["theta_wall"]["n"], -0.5, 1e-9)
check("runs left out of theta_wall", len(g["excluded"]["theta_wall"]), 1, 0)
check("points in the theta_centre fit (nothing left out)",
      g["fits"]["theta_centre"]["points"], 3, 0)
sys.exit(checks.summary())
PYEOF

# Bad input: named option, exit status 2, nothing run
expectRefused()
{
    local what="$1"
    shift
    local rc=0
    drumSweep "$@" > log.refused 2>&1 || rc=$?
    [ "$rc" = 2 ] || fail "drumSweep $* was not refused (exit $rc)"
    grep -q -- "$what" log.refused \
        || fail "drumSweep $*: the message does not name $what: $(cat log.refused)"
    echo "ok: refused ($what): $(tail -n 1 log.refused)"
}
expectRefused "--rpm" bad --rpm 5 -2
expectRefused "--rpm" bad --rpm 5 5
expectRefused "--beta" bad --rpm 5 --beta 1.5
expectRefused "--Fr" bad --Fr 0
expectRefused "--parallel" bad --rpm 5 --parallel 0
expectRefused "--min-valid" bad --rpm 5 --min-valid 1.5
expectRefused "--until-steady" bad --rpm 5 --until-steady 0
expectRefused "--omega" bad --rpm 5 -- --omega 1
expectRefused "--n-across" bad --rpm 5 -- --2d --n-across 4
[ ! -d bad/rpm5 ] || fail "a refused sweep left bad/rpm5"

# The sweep
opts=(--rpm 5 10 15 -- --2d --n-across 20 --end-time 0.5
      --write-interval 0.25 --average-window 0.02)
runLogged log.drumSweep drumSweep sweep "${opts[@]}"
[ -f sweep/sweep.png ] || fail "no sweep/sweep.png"

python3 - <<'PYEOF' || fail "sweep.csv or sweepFits.json wrong"
import json, math, sys
import drumSweep as ds
from testChecks import Checks

rows = ds.read_csv("sweep/sweep.csv")
checks = Checks()
def check(name, ok, what):
    checks.record(ok, name, "%s (%s)" % (name, what))
check("rows", len(rows) == 3, "%d rows, expected 3" % len(rows))
for r, rpm in zip(rows, (5, 10, 15)):
    check("%s status" % r["name"], r["status"] == "ok",
          "%s %s" % (r["status"], r["message"]))
    check("%s rpm" % r["name"], abs(r["rpm"] - rpm) < 1e-6,
          "%.9g, expected %g" % (r["rpm"], rpm))
    vals = [r[o + s] for o in ds.OBSERVABLES for s in ("_mean", "_std")]
    check("%s finite means and stds" % r["name"],
          all(math.isfinite(v) for v in vals),
          "theta centre %.3f deg, h wall %.4f m, u_mid centre %.3f m/s"
          % (r["theta_centre_mean"], r["h_wall_mean"],
             r["u_mid_centre_mean"]))
    check("%s window samples" % r["name"], r["windowSamples"] >= 3,
          "%d >= 3" % r["windowSamples"])
# The fits use exactly the runs whose observable was found in at least
# half of the window (--min-valid default) with a positive mean; this
# start-up is too short for the values themselves to mean anything
f = json.load(open("sweep/sweepFits.json"))
g = f["groups"][0]
for o in ds.OBSERVABLES:
    use = [r for r in rows if ds.valid_fraction(r, o) >= 0.5
           and r[o + "_mean"] > 0]
    fit = g["fits"][o]
    if len(use) >= 2:
        ok = fit is not None and fit["points"] == len(use) \
            and math.isfinite(fit["n"])
        what = "%d runs usable, fit of %s points, n = %s" % (
            len(use), fit and fit["points"], fit and "%.3f" % fit["n"])
    else:
        ok = fit is None
        what = "%d runs usable, no fit expected, got %s" % (len(use), fit)
    check("fit of %s" % o, ok, what)
    check("runs left out of %s" % o,
          len(g["excluded"][o]) == sum(ds.valid_fraction(r, o) < 0.5
                                       for r in rows),
          "%s" % g["excluded"][o])
sys.exit(checks.summary())
PYEOF

# Resume: nothing re-run, same table
cp sweep/sweep.csv sweep.csv.first
runLogged log.drumSweep.resume drumSweep sweep "${opts[@]}"
n=$(grep -c "summary exists, skipped" log.drumSweep.resume || true)
[ "$n" = 3 ] || fail "the resumed sweep skipped $n of 3 cases (log.drumSweep.resume)"
echo "ok: resumed sweep skipped $n of 3 cases"
cmp -s sweep/sweep.csv sweep.csv.first \
    || fail "the resumed sweep wrote another sweep.csv"
echo "ok: the resumed sweep.csv is identical"

# The same sweep with other case options is refused
expectRefused "other options" sweep --rpm 5 10 15 -- --2d --n-across 22

# Run on until steady
runLogged log.drumSweep.steady drumSweep steady --rpm 15 --until-steady 0.375 \
    -- --2d --n-across 20 --end-time 0.5 --write-interval 0.25 \
    --average-window 0.05
grep "not steady\|run on" log.drumSweep.steady || true
python3 - <<'PYEOF' || fail "--until-steady did not run the case on as it should"
import json, sys
import numpy as np
import drumObservables as dob
import drumSweep as ds
import foamCase
from testChecks import Checks

out = dob.output_dir("steady/rpm15")
# the history's sampling: every executeInterval steps of at most maxDeltaT
# (the write times may stretch a step by a little); a lost segment of the
# run (a restart that dropped its history) leaves a far larger gap
sampling = float(foamCase.entry("steady/rpm15", "system/controlDict",
                                "maxDeltaT")) * \
    float(foamCase.entry("steady/rpm15", "system/controlDict",
                         "functions/drumObservables/executeInterval"))
s = dob.summary(out)
h = dob.history(out)
row = ds.read_csv("steady/sweep.csv")[0]
checks = Checks()
def check(name, ok, what):
    checks.record(ok, name, "%s (%s)" % (name, what))
rev = s["revolutions"]
check("first run not steady, so extended", row["extensions"] >= 1,
      "%d extensions" % row["extensions"])
check("steady, or run to the 0.375 revolutions allowed",
      s["steady"] or abs(rev - 0.375) < 0.01,
      "steady %s after %.6g revolutions" % (s["steady"], rev))
check("CSV steady and revolutions as the summary",
      row["steady"] == float(s["steady"]) and abs(row["revolutions"] - rev)
      < 1e-9, "%s %s" % (row["steady"], row["revolutions"]))
t = h["time"]
gaps = np.diff(t)
check("history continuous from the start to the last time",
      t[0] < sampling and abs(t[-1] - rev * 4) < 1e-6
      and gaps.max() < 1.5 * sampling and (gaps > 0).all(),
      "t = %.4g .. %.6g, largest gap %.3g s, sampling %.3g s"
      % (t[0], t[-1], gaps.max(), sampling))
sys.exit(checks.summary())
PYEOF

#------------------------------------------------------------------------------
