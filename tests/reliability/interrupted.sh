#!/bin/bash
# Interrupted run: the solver is killed with SIGKILL while it
# runs (after at least two writes); the last complete time directory then
# restarts cleanly (startFrom latestTime: same angle, it runs on). A
# partially written time directory (simulated: a field removed, a field,
# phi or uniform/time cut off or emptied) is detected by the solver's
# start-up check and reported as
#   time directory <t> is incomplete: <field> missing/truncated; remove it
#   or restart from <previous time>
# before any time step, with nothing written; after removing it as told,
# the previous time restarts.
. "$RGIF_TESTS/testFunctions"
. "$RGIF_TESTS/reliability/reliabilityFunctions"

makeDrum case --rpm 20 --end-time 100 --write-interval 0.05

rotatingGranularInterFoam -case case > log.killed 2>&1 &
pid=$!
# wait until 0.1 is written completely (its uniform/time exists and the
# solver went on), at most 120 s
for i in $(seq 1 600)
do
    [ -f case/0.1/uniform/time ] && grep -q "^Time = 0.11" log.killed && break
    kill -0 $pid 2>/dev/null || { tail log.killed; fail "the solver stopped"; }
    sleep 0.2
done
kill -KILL $pid
wait $pid 2>/dev/null && fail "the solver was not killed" || true
last=$(timeDirs case | tail -1)
echo "ok: solver killed (SIGKILL) at $(grep '^Time = ' log.killed | tail -1); latest time directory $last"
awk -v t="$last" 'BEGIN { exit !(t >= 0.1) }' || fail "latest time $last < 0.1"

# The latest directory may be incomplete if the kill hit a write: then the
# check must say so, and the one before restarts
restartFrom="$last"
cp -r case spare          # for the simulated partial writes below
setEntry case system/controlDict endTime "$(awk -v t="$last" 'BEGIN{print t + 0.05}')"
if ! rotatingGranularInterFoam -case case > log.restart 2>&1
then
    grep -q "time directory $last is incomplete" log.restart \
        || { tail -20 log.restart; fail "the restart from $last failed"; }
    echo "ok: the kill hit a write: $(firstError log.restart)"
    restartFrom=$(timeDirs case | tail -2 | head -1)
    rm -rf "case/$last"
    runLogged log.restart rotatingGranularInterFoam -case case
fi
grep -q "Start time directory $restartFrom: complete" log.restart \
    || fail "the restart did not start from $restartFrom"
grep -q "^End" log.restart || fail "the restart did not finish"
python3 - "$restartFrom" <<'PY' > angle.txt
import re, sys
t0 = float(sys.argv[1])
lines = [l for l in open("log.restart") if l.startswith("Rotating frame: Omega")]
m = re.search(r"Omega = (\S+) rad/s, angle = (\S+) rad", lines[0])
print(abs(float(m.group(2)) - float(m.group(1))*t0)/(float(m.group(1))*t0))
PY
checkLess "restart from $restartFrom: relative error of the start angle vs Omega t" "$(cat angle.txt)" 1e-9
echo "ok: restarted from $restartFrom and ran to $(timeDirs case | tail -1)"

# Simulated partial writes in the latest complete time directory
[ "$restartFrom" = "$last" ] || rm -rf "spare/$last"
latest=$(timeDirs spare | tail -1)
previous=$(timeDirs spare | tail -2 | head -1)
n=0
partial()
{
    local name="$1" expect="$2"
    shift 2
    rm -rf "$name"
    cp -r spare "$name"
    (cd "$name/$latest" && eval "$*")
    local before
    before=$(caseSum "$name")
    if rotatingGranularInterFoam -case "$name" > "log.$name" 2>&1
    then
        fail "$name ($*): the solver started from the incomplete $latest"
    fi
    local msg
    msg=$(firstError "log.$name")
    grep -qF "time directory $latest is incomplete: $expect" <<< "$msg" \
        || { tail -20 "log.$name"; fail "$name: message '$msg' lacks '$expect'"; }
    grep -qF "remove it or restart from $previous" <<< "$msg" \
        || fail "$name: the message does not name the previous time $previous"
    ! grep -q "^Time = " "log.$name" || fail "$name: a time step was run"
    [ "$(caseSum "$name")" = "$before" ] || fail "$name: files changed"
    n=$((n + 1))
    echo "ok: $name ($*) -> $msg"
}
size() { wc -c < "$1"; }
partial fieldMissing    "U missing"                  rm U
partial fieldEmpty      "alpha.grains truncated"     ": > alpha.grains"
partial fieldCutInList  "U truncated"                'truncate -s $(( $(size U)/2 )) U'
partial fieldCutAtEnd   "p_rgh truncated"            'truncate -s $(( $(size p_rgh) - 300 )) p_rgh'
partial phiCut          "phi truncated"              'truncate -s $(( $(size phi)/3 )) phi'
partial phiEmpty        "phi truncated"              ": > phi"
partial timeMissing     "uniform/time missing"       rm uniform/time
partial timeCut         "uniform/time truncated"     "truncate -s 700 uniform/time"

# As the message says: remove it, and the previous time restarts
rm -rf "fieldCutInList/$latest"
setEntry fieldCutInList system/controlDict endTime "$latest"
runLogged log.fixed rotatingGranularInterFoam -case fieldCutInList
grep -q "Start time directory $previous: complete" log.fixed \
    || fail "after removing $latest, the run did not start from $previous"
grep -q "^End" log.fixed || fail "the run from $previous did not finish"
echo "ok: after removing $latest, the run restarts from $previous and writes $latest again"
echo "interrupted: passed ($n partial writes refused)"
