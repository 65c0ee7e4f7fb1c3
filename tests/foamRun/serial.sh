#!/bin/bash
#------------------------------------------------------------------------------
# foamRun in serial: a small 2D drum (smallDrum) run once by foamRun and
# once by hand (rotatingGranularInterFoam > log). Checks:
#   - makeDrumCase writes an empty <case>.foam, and --set-fill . writes
#     <directory>.foam when it is missing;
#   - foamRun wrote log.rotatingGranularInterFoam, ending with End, with as
#     many time steps as the log by hand, and printed a final line with the
#     end time;
#   - U, p_rgh and alpha.grains at t = 0.05 equal the run by hand (relative
#     difference <= 1e-12; the same binary and input give identical values);
#   - a second foamRun refuses to overwrite the log (exit status 1, message
#     naming -overwrite, the log unchanged); -overwrite runs again;
#   - -case DIR from outside and arguments after -- reach the application;
#   - the exit status is the application's (an invalid application option);
#   - on a terminal (script(1)) the progress line 'foamRun: Time = ...' is
#     updated in place (carriage returns) and the log is still complete.
#------------------------------------------------------------------------------
. "$RGIF_TESTS/testFunctions"
. "$RGIF_TESTS/foamRun/foamRunFunctions"

smallDrum drum
[ -f drum/drum.foam ] || fail "makeDrumCase wrote no drum/drum.foam"
[ ! -s drum/drum.foam ] || fail "drum/drum.foam is not empty"
echo "ok: makeDrumCase wrote the empty drum/drum.foam"

cp -r drum byHand
cp -r drum tool
rm -f byHand/drum.foam tool/drum.foam
for c in byHand tool
do
    (cd "$c" && makeDrumCase --set-fill . > log.setFill 2>&1) \
        || { cat "$c/log.setFill"; fail "makeDrumCase --set-fill . failed in $c"; }
done
[ -f tool/tool.foam ] && [ ! -s tool/tool.foam ] \
    || fail "makeDrumCase --set-fill . wrote no empty tool/tool.foam"
echo "ok: makeDrumCase --set-fill . wrote the missing tool/tool.foam"

# By hand
(cd byHand && rotatingGranularInterFoam > log 2>&1) \
    || { tail -n 20 byHand/log; fail "rotatingGranularInterFoam by hand failed"; }

# foamRun
status=0
(cd tool && foamRun) > foamRun.out 2>&1 || status=$?
cat foamRun.out
[ "$status" -eq 0 ] || fail "foamRun failed with exit status $status"
log=tool/log.rotatingGranularInterFoam
[ -f "$log" ] || fail "foamRun wrote no $log"
tail -n 3 "$log" | grep -q "^End" || fail "$log does not end with End"
steps=$(grep -c "^Time = " "$log" || true)
stepsByHand=$(grep -c "^Time = " byHand/log || true)
[ "$steps" -gt 10 ] && [ "$steps" -eq "$stepsByHand" ] \
    || fail "$log has $steps time steps, the log by hand $stepsByHand"
echo "ok: $log ends with End, $steps time steps as by hand"
grep -q "^foamRun: rotatingGranularInterFoam: Time = 0.05 after $steps steps" foamRun.out \
    || fail "foamRun printed no final line 'Time = 0.05 after $steps steps'"
echo "ok: final line: $(tail -n 1 foamRun.out)"

compareFields tool byHand 0.05 1e-12

# An existing log: refused, unchanged
sum=$(md5sum < "$log")
status=0
(cd tool && foamRun) > again.out 2>&1 || status=$?
[ "$status" -ne 0 ] || { cat again.out; fail "foamRun ran again over an existing log"; }
grep -q -- "-overwrite" again.out || { cat again.out; fail "the refusal does not name -overwrite"; }
[ "$(md5sum < "$log")" = "$sum" ] || fail "the refused foamRun changed $log"
echo "ok: an existing log is refused (exit $status): $(head -n 1 again.out)"

# -case from outside, application arguments after --, -overwrite
runLogged case.out foamRun -case tool -overwrite -- -noFunctionObjects
grep -q "^Exec *: rotatingGranularInterFoam -noFunctionObjects" "$log" \
    || { head -n 20 "$log"; fail "-- -noFunctionObjects did not reach the application"; }
tail -n 3 "$log" | grep -q "^End" || fail "foamRun -case tool -overwrite: no End in $log"
echo "ok: foamRun -case tool -overwrite -- -noFunctionObjects: $(grep -m1 '^Exec' "$log" | xargs)"

# The exit status is the application's
appStatus=0
(cd byHand && rotatingGranularInterFoam -noSuchOption > log.bad 2>&1) || appStatus=$?
status=0
foamRun -case tool -overwrite -- -noSuchOption > bad.out 2>&1 || status=$?
[ "$appStatus" -ne 0 ] || fail "rotatingGranularInterFoam accepted -noSuchOption"
[ "$status" -eq "$appStatus" ] \
    || { cat bad.out; fail "foamRun exit status $status, the application's $appStatus"; }
grep -q "failed with exit status $appStatus" bad.out || { cat bad.out; fail "foamRun did not report the failure"; }
echo "ok: exit status $status = the application's ($(grep -m1 'failed' bad.out | cut -c1-80))"

# On a terminal: the progress line, and a complete log
if command -v script > /dev/null
then
    rm -rf tty
    cp -r drum tty
    status=0
    (cd tty && script -qec "foamRun" /dev/null) > tty.out 2>&1 < /dev/null || status=$?
    [ "$status" -eq 0 ] || { cat tty.out; fail "foamRun on a terminal failed ($status)"; }
    updates=$(tr '\r' '\n' < tty.out | grep -c "^foamRun: Time = .*  step [0-9]" || true)
    [ "$updates" -ge 1 ] || { cat -A tty.out | head; fail "foamRun on a terminal showed no progress line"; }
    ttySteps=$(grep -c "^Time = " tty/log.rotatingGranularInterFoam || true)
    tail -n 3 tty/log.rotatingGranularInterFoam | grep -q "^End" && [ "$ttySteps" -eq "$steps" ] \
        || fail "on a terminal the log has $ttySteps time steps (by hand $steps) or no End"
    compareFields tty byHand 0.05 1e-12
    echo "ok: on a terminal: $updates progress updates, the log complete ($ttySteps steps, End)"
else
    echo "skipped: no script(1) for the terminal check"
fi
