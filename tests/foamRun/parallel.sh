#!/bin/bash
#------------------------------------------------------------------------------
# foamRun -parallel on the small 2D drum (smallDrum; 2 METIS subdomains in
# its decomposeParDict), against decomposePar, mpirun -np 2 and
# reconstructPar by hand. Checks:
#   - foamRun -parallel -np 2 decomposed (log.decomposePar, processor0/1),
#     ran (log.rotatingGranularInterFoam ending with End) and reconstructed
#     (log.reconstructPar, 0.05/); U, p_rgh and alpha.grains at 0.05 equal
#     the run by hand to 1e-10 (relative);
#   - -np 2 with numberOfSubdomains 3 in the dict sets it to 2 and says so;
#     -noReconstruct leaves no reconstructed 0.05 (and no
#     log.reconstructPar), processor0/0.05 and processor1/0.05 equal the
#     run by hand's (same decomposition), and no processor2;
#   - a second run uses the existing decomposition (log.decomposePar
#     unchanged); after 0/alpha.grains changes it decomposes again.
#   - a hostfile system/machines (localhost slots=2) goes to mpirun with
#     -hostfile and the environment (-x PATH ...), and the run ends.
#------------------------------------------------------------------------------
. "$RGIF_TESTS/testFunctions"
. "$RGIF_TESTS/foamRun/foamRunFunctions"

smallDrum drum
[ "$(foamDictionary -entry numberOfSubdomains -value drum/system/decomposeParDict)" = 2 ] \
    || fail "the small drum's decomposeParDict does not have numberOfSubdomains 2"
for c in byHand tool noRec
do
    cp -r drum "$c"
done

# By hand
(
    cd byHand
    decomposePar > log.decomposePar 2>&1
    mpirun -np 2 rotatingGranularInterFoam -parallel > log 2>&1 < /dev/null
    reconstructPar > log.reconstructPar 2>&1
) || { tail -n 20 byHand/log*; fail "the parallel run by hand failed"; }

# foamRun -parallel -np 2
status=0
(cd tool && foamRun -parallel -np 2) > tool.out 2>&1 || status=$?
cat tool.out
[ "$status" -eq 0 ] || fail "foamRun -parallel -np 2 failed with exit status $status"
for f in log.decomposePar log.rotatingGranularInterFoam log.reconstructPar \
    processor0/constant/polyMesh/faces processor1/0.05/U
do
    [ -e "tool/$f" ] || fail "foamRun -parallel -np 2 left no tool/$f"
done
[ ! -d tool/processor2 ] || fail "foamRun -parallel -np 2 wrote processor2"
tail -n 3 tool/log.rotatingGranularInterFoam | grep -q "^End" \
    || fail "tool/log.rotatingGranularInterFoam does not end with End"
grep -q "^Exec *: rotatingGranularInterFoam -parallel" tool/log.rotatingGranularInterFoam \
    || fail "the log is not of a -parallel run"
grep -q "^nProcs *: 2" tool/log.rotatingGranularInterFoam \
    || fail "the log does not show 2 processes"
[ -d tool/0.05 ] || fail "foamRun -parallel left no reconstructed 0.05"
echo "ok: decomposed, ran on 2 processes, reconstructed 0.05"
compareFields tool byHand 0.05 1e-10

# -np 2 against numberOfSubdomains 3, -noReconstruct
foamDictionary -entry numberOfSubdomains -set 3 noRec/system/decomposeParDict > /dev/null
status=0
(cd noRec && foamRun -parallel -np 2 -noReconstruct) > noRec.out 2>&1 || status=$?
cat noRec.out
[ "$status" -eq 0 ] || fail "foamRun -parallel -np 2 -noReconstruct failed ($status)"
n=$(foamDictionary -entry numberOfSubdomains -value noRec/system/decomposeParDict)
[ "$n" = 2 ] || fail "-np 2 left numberOfSubdomains $n in the dict"
grep -q "numberOfSubdomains 3 -> 2" noRec.out || fail "foamRun did not say it set numberOfSubdomains 3 -> 2"
echo "ok: -np 2 set numberOfSubdomains 3 -> 2 and said so"
[ ! -e noRec/0.05 ] || fail "-noReconstruct: a reconstructed noRec/0.05 exists"
[ ! -e noRec/log.reconstructPar ] || fail "-noReconstruct: reconstructPar ran"
[ ! -d noRec/processor2 ] || fail "-np 2: processor2 exists"
echo "ok: -noReconstruct: no reconstructed time, no log.reconstructPar"
compareFields noRec/processor0 byHand/processor0 0.05 1e-10
compareFields noRec/processor1 byHand/processor1 0.05 1e-10

# The decomposition is reused while up to date, redone when 0/ changes
sum=$(md5sum < noRec/log.decomposePar)
(cd noRec && foamRun -parallel -overwrite -noReconstruct) > reuse.out 2>&1 \
    || { cat reuse.out; fail "the second foamRun -parallel failed"; }
grep -q "using the existing decomposition" reuse.out \
    || { cat reuse.out; fail "the second run did not use the existing decomposition"; }
[ "$(md5sum < noRec/log.decomposePar)" = "$sum" ] || fail "the second run ran decomposePar"
echo "ok: an up-to-date decomposition is reused"
touch noRec/0/alpha.grains
(cd noRec && foamRun -parallel -overwrite -noReconstruct) > stale.out 2>&1 \
    || { cat stale.out; fail "foamRun -parallel after touching 0/alpha.grains failed"; }
grep -q "decomposePar -force (processor\* older than 0/alpha.grains" stale.out \
    || { cat stale.out; fail "a changed 0/alpha.grains did not trigger decomposePar"; }
[ "$(md5sum < noRec/log.decomposePar)" != "$sum" ] || fail "log.decomposePar was not rewritten"
tail -n 3 noRec/log.rotatingGranularInterFoam | grep -q "^End" || fail "the re-decomposed run did not end"
echo "ok: processor* older than 0/alpha.grains: decomposed again ($(grep -m1 decomposePar stale.out))"

# A hostfile (as foamJob: hostfile, machines, system/hostfile, system/machines)
cp -r drum hosts
echo "localhost slots=2" > hosts/system/machines
(cd hosts && foamRun -parallel -noReconstruct) > hosts.out 2>&1 \
    || { cat hosts.out; fail "foamRun -parallel with system/machines failed"; }
grep -q "^foamRun: mpirun -np 2 -hostfile system/machines -x PATH -x LD_LIBRARY_PATH .*rotatingGranularInterFoam -parallel" hosts.out \
    || { cat hosts.out; fail "system/machines did not reach mpirun as -hostfile with the environment"; }
tail -n 3 hosts/log.rotatingGranularInterFoam | grep -q "^End" || fail "the run with system/machines did not end"
echo "ok: system/machines: $(grep -m1 '^foamRun: mpirun' hosts.out | cut -c10-100)"
