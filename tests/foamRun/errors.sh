#!/bin/bash
#------------------------------------------------------------------------------
# foamRun's errors: each call below must exit non-zero with a message that
# names what to do (the pattern), and must not start the solver (no
# log.rotatingGranularInterFoam, no processor directories). Then the rule
# that it does not shadow OpenFOAM's own foamRun (OpenFOAM 11+), with a
# stand-in in a fake $FOAM_APPBIN: a case with a 'solver' entry, a -solver
# option or no case goes to it with the same arguments; a case naming an
# application without a solver is run by this foamRun; a FOAM_APPBIN/foamRun
# that is this script itself is not exec'd (no loop).
#------------------------------------------------------------------------------
. "$RGIF_TESTS/testFunctions"
. "$RGIF_TESTS/foamRun/foamRunFunctions"

# expectError NAME PATTERN DIR [ARG...]: foamRun ARG... in DIR must fail
# naming PATTERN and start nothing
expectError()
{
    local name="$1" pattern="$2" dir="$3" status=0
    shift 3
    (cd "$dir" && exec timeout 60 foamRun "$@") > out.log 2>&1 || status=$?
    [ "$status" -ne 0 ] || { cat out.log; fail "$name: 'foamRun $*' succeeded"; }
    [ "$status" -ne 124 ] || fail "$name: 'foamRun $*' hung"
    grep -q -- "$pattern" out.log \
        || { cat out.log; fail "$name: the message of 'foamRun $*' does not name '$pattern'"; }
    [ ! -e "$dir/log.rotatingGranularInterFoam" ] || [ "$name" = "existing log" ] \
        || fail "$name: 'foamRun $*' started the solver"
    [ -z "$(ls -d "$dir"/processor* 2>/dev/null)" ] \
        || fail "$name: 'foamRun $*' wrote processor directories"
    echo "ok: $name: foamRun $* -> exit $status: $(grep -m1 "foamRun:" out.log | cut -c1-110)"
}

mkdir empty
smallDrum drum
runLogged log.makeDrumCase.unmeshed makeDrumCase --2d --n-across 20 --no-mesh unmeshed
runLogged log.makeDrumCase.snappy makeDrumCase --mesh snappy --no-mesh snappy
[ -d drum/constant/polyMesh ] && [ -d drum/0 ] || fail "the small drum is not meshed and filled"
[ ! -d unmeshed/constant/polyMesh ] || fail "makeDrumCase --no-mesh meshed the case"

# Not a case, no mesh, no fields
expectError "outside a case" "system/controlDict" empty
expectError "outside a case, parallel" "system/controlDict" empty -parallel -np 2
expectError "-case to nowhere" "no such directory" . -case noSuchCase
expectError "unmeshed" "blockMesh" unmeshed
expectError "unmeshed, parallel" "blockMesh" unmeshed -parallel
expectError "unmeshed snappy case" "snappyHexMesh" snappy
cp -r drum noFields
rm -rf noFields/0
expectError "no 0/, 0.orig" "0.orig" noFields
grep -q "makeDrumCase --set-fill" out.log || { cat out.log; fail "the 0.orig message does not name makeDrumCase --set-fill"; }
expectError "no 0/, 0.orig, parallel" "0.orig" noFields -parallel

# Bad -np
for np in 0 1 x -2 1.5 ""
do
    expectError "-np '$np'" "-np" drum -parallel -np "$np"
done
expectError "-np without a value" "-np" drum -parallel -np
expectError "-np 'x' without -parallel" "-np" drum -np x

# Other options, application, log, decomposeParDict
expectError "unknown option" "unknown option '-foo'" drum -foo
expectError "-noReconstruct without -parallel" "-parallel" drum -noReconstruct
cp -r drum noApp
foamDictionary -entry application -set noSuchSolverFoam noApp/system/controlDict > /dev/null
expectError "application not on PATH" "'noSuchSolverFoam'.*not found on PATH" noApp
cp -r drum noAppEntry
foamDictionary -entry application -remove noAppEntry/system/controlDict > /dev/null
expectError "no application entry" "no 'application' entry" noAppEntry
cp -r drum oldLog
echo "an earlier run" > oldLog/log.rotatingGranularInterFoam
expectError "existing log" "-overwrite" oldLog
[ "$(cat oldLog/log.rotatingGranularInterFoam)" = "an earlier run" ] \
    || fail "the refused run changed the existing log"
cp -r drum noDict
rm noDict/system/decomposeParDict
expectError "no decomposeParDict" "system/decomposeParDict" noDict -parallel -np 2

# -help
status=0
foamRun -help > help.out 2>&1 || status=$?
[ "$status" -eq 0 ] && grep -q "^Usage: foamRun" help.out && grep -q -- "-noReconstruct" help.out \
    || { cat help.out; fail "foamRun -help: exit $status, no usage"; }
echo "ok: foamRun -help prints the usage"

# No shadowing of OpenFOAM's foamRun
fakeAppbin="$PWD/fakeAppbin"
mkdir "$fakeAppbin"
cat > fakeAppbin/foamRun <<'SH'
#!/bin/sh
echo "fake OpenFOAM foamRun: $*"
exit 3
SH
chmod +x fakeAppbin/foamRun
cp -r unmeshed solverCase
foamDictionary -entry solver -add incompressibleFluid solverCase/system/controlDict > /dev/null
deferred()
{
    local name="$1" dir="$2" status=0
    shift 2
    (cd "$dir" && FOAM_APPBIN="$fakeAppbin" exec timeout 60 foamRun "$@") \
        > out.log 2>&1 || status=$?
    grep -qx "fake OpenFOAM foamRun: $*" out.log && [ "$status" -eq 3 ] \
        || { cat out.log; fail "$name: 'foamRun $*' was not passed to OpenFOAM's foamRun (exit $status)"; }
    echo "ok: $name: foamRun $* -> OpenFOAM's foamRun with the same arguments"
}
deferred "a 'solver' entry" solverCase -parallel -np 4
deferred "a -solver option" unmeshed -solver incompressibleFluid
deferred "no case" empty
deferred "-case with a 'solver' entry" . -case solverCase
status=0
(cd unmeshed && FOAM_APPBIN="$fakeAppbin" exec timeout 60 foamRun) > out.log 2>&1 || status=$?
! grep -q "fake OpenFOAM" out.log && grep -q blockMesh out.log && [ "$status" -eq 1 ] \
    || { cat out.log; fail "an application case was not run by this foamRun (exit $status)"; }
echo "ok: an application case is this foamRun's: $(head -n 1 out.log | cut -c1-80)"
ln -sf "$RGIF_PROJECT_DIR/bin/foamRun" fakeAppbin/foamRun
status=0
(cd empty && FOAM_APPBIN="$fakeAppbin" exec timeout 60 foamRun) > out.log 2>&1 || status=$?
[ "$status" -eq 1 ] && grep -q "system/controlDict" out.log \
    || { cat out.log; fail "FOAM_APPBIN/foamRun = this script: exit $status"; }
echo "ok: a FOAM_APPBIN/foamRun that is this script is not exec'd"
