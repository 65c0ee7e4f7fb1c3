#!/bin/bash
#------------------------------------------------------------------------------
# Smoke test of one tutorial, tutorials/rotatingGranularInterFoam/<case>,
# <case> from the test's name (tutorials.smoke.<case>, tests/tutorials/
# CMakeLists.txt) or the first argument. A copy is reduced to a few time
# steps (endTime = 10 deltaT of system/controlDict, which the adaptive step
# reaches in about 7 steps; one write at the end; drumObservables, when
# present, evaluated every step so that its history and plots have data)
# and runs its own Allrun. Checks:
#   - the Allrun runs the solver with foamRun (a 'foamRun' line), and
#     foamRun wrote log.<application>; with 'foamRun -parallel' also
#     log.decomposePar, log.reconstructPar and processor0;
#   - it meshes: constant/polyMesh/owner exists, log.checkMesh (if run)
#     says 'Mesh OK.';
#   - it starts and finishes: the solver log ends with 'End';
#   - the case has <directory>.foam (case.foam) for ParaView;
#   - no log holds 'FOAM FATAL' or 'FOAM aborting', no Python traceback;
#   - bounded: alpha.grains of the written end time within
#     [-1e-6, 1 + 1e-6], U finite (no nan/inf) and |U| below 100 m/s.
#   - Allclean removes the results: the time directories, the logs,
#     processor*, case.foam.
# The meshes are the tutorials' own (at most about 11000 cells): cheap
# enough for a few steps, so the cell counts are not reduced.
#------------------------------------------------------------------------------
. "$RGIF_TESTS/testFunctions"

name="${1:-${RGIF_TEST_NAME##*.}}"
[ -n "$name" ] || fail "no tutorial given (argument or RGIF_TEST_NAME=tutorials.smoke.<case>)"
copyTutorial "rotatingGranularInterFoam/$name"
cd case
[ -x Allrun ] || fail "tutorial $name has no executable Allrun"
[ -x Allclean ] || fail "tutorial $name has no executable Allclean"
foamRunLine=$(grep -m1 -E "^[[:space:]]*foamRun([[:space:]]|$)" Allrun || true)
[ -n "$foamRunLine" ] || fail "tutorial $name: its Allrun does not run the solver with foamRun"
echo "ok: $name: the Allrun runs '$(echo $foamRunLine | sed 's/ *#.*//')'"

cd system
deltaT=$(foamDictionary -entry deltaT -value controlDict)
endTime=$(awk -v d="$deltaT" 'BEGIN { printf "%.6g", 10 * d }')
foamDictionary -entry endTime -set "$endTime" controlDict > /dev/null
foamDictionary -entry writeInterval -set "$endTime" controlDict > /dev/null
foamDictionary -entry writeControl -set adjustableRunTime controlDict > /dev/null
if foamDictionary -entry functions/drumObservables controlDict > /dev/null 2>&1
then
    foamDictionary -entry functions/drumObservables/executeInterval -set 1 \
        controlDict > /dev/null
fi
application=$(foamDictionary -entry application -value controlDict)
cd ..
echo "$name: $application, endTime $endTime s (deltaT $deltaT s)"

start=$(date +%s)
./Allrun > log.Allrun 2>&1 || true
echo "$name: Allrun took $(( $(date +%s) - start )) s"

# meshed
[ -f constant/polyMesh/owner ] || fail "$name: no mesh (constant/polyMesh/owner) after Allrun"
if [ -f log.checkMesh ]
then
    grep -q "Mesh OK." log.checkMesh || fail "$name: checkMesh did not report 'Mesh OK.'"
    echo "$name: $(grep -m1 -E '^ +cells:' log.checkMesh | xargs), $(grep -m1 'non-orthogonality Max' log.checkMesh | xargs)"
fi

# no fatal errors, no Python tracebacks
bad=$(grep -l -E "FOAM FATAL|FOAM aborting|^Traceback" log.* 2>/dev/null || true)
if [ -n "$bad" ]
then
    for f in $bad
    do
        echo "---- $f ----" 1>&2
        grep -m1 -A12 -E "FOAM FATAL|FOAM aborting|^Traceback" "$f" 1>&2
    done
    fail "$name: errors in $(echo $bad)"
fi

# started and finished
log="log.$application"
[ -f "$log" ] || fail "$name: Allrun did not run the solver (no $log)"
steps=$(grep -c "^Time = " "$log" || true)
[ "$steps" -gt 0 ] || fail "$name: the solver made no time step ($log)"
tail -n 5 "$log" | grep -q "^End" || fail "$name: the solver did not finish ('End' missing in $log)"
echo "ok: $name: the solver ran $steps time steps and finished"
grep -q "^foamRun: $application: Time = " log.Allrun \
    || fail "$name: log.Allrun shows no foamRun run of $application"
case "$foamRunLine" in
*-parallel*)
    for f in log.decomposePar log.reconstructPar processor0
    do
        [ -e "$f" ] || fail "$name: foamRun -parallel left no $f"
    done
    grep -q "^nProcs *: [2-9]" "$log" || fail "$name: $log is not of a parallel run"
    echo "ok: $name: foamRun -parallel decomposed, ran on $(grep -m1 '^nProcs' "$log" | awk '{print $NF}') processes and reconstructed"
    ;;
esac
[ -f case.foam ] || fail "$name: no case.foam (for ParaView) after Allrun"
echo "ok: $name: case.foam for ParaView"

# bounded fields at the last written time
last=$(foamListTimes -latestTime 2>/dev/null | tail -n 1)
[ -n "$last" ] && [ "$last" != 0 ] && [ -f "$last/alpha.grains" ] \
    || fail "$name: no written end time with alpha.grains (latest: '$last')"
python3 - "$last" > fields.txt <<'PY' || fail "$name: could not read the fields of time $last"
import sys, re
from foamFields import read_internal_field
t = sys.argv[1]
for f in ("alpha.grains", "U"):
    if re.search(r"\b(nan|inf)\b", open("%s/%s" % (t, f)).read(), re.I):
        print("nonFinite%s 1" % f.split(".")[0])
a = read_internal_field(t + "/alpha.grains")
U = read_internal_field(t + "/U", len(a))
magU = (U ** 2).sum(axis=1) ** 0.5
print("alphaMin %.6e" % a.min())
print("alphaMax %.6e" % a.max())
print("UMax %.6e" % magU.max())
print("cells %d" % len(a))
PY
cat fields.txt
grep -q "^nonFinite" fields.txt && fail "$name: non-finite values in the fields of time $last"
get() { awk -v k="$1" '$1 == k { print $2 }' fields.txt; }
checkRange "$name alpha.grains min" "$(get alphaMin)" -1e-6 1.000001
checkRange "$name alpha.grains max" "$(get alphaMax)" -1e-6 1.000001
checkRange "$name |U| max (m/s)" "$(get UMax)" 0 100

# Allclean restores the tutorial
./Allclean > /dev/null 2>&1 || fail "$name: Allclean failed"
[ ! -d "$last" ] || fail "$name: Allclean left the time directory $last"
left=$(ls -d log.* processor* *.foam 2> /dev/null | xargs || true)
[ -z "$left" ] || fail "$name: Allclean left $left"
echo "ok: $name: Allclean removed the results"
