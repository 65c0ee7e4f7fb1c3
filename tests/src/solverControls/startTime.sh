#!/bin/bash
# startTimeCheck (libsolverControls) on the rigidBox case and damaged
# copies: a complete 0 passes; a missing p_rgh or alpha.grains in the first
# directory, and in a later start directory (startFrom latestTime) a file
# of the previous write missing (phi), U cut off after its header, no
# uniform/time, or a uniform/time without deltaT, each stop naming the
# problem and the advice (restore the first directory / restart from 0.1).
. "$RGIF_TESTS/testFunctions"
. "$RGIF_TESTS/src/solverControls/solverControlsFunctions"

makeBox box

runTestProgram log.complete Test-startTimeCheck -case box

# damaged NAME EXPECTED COMMAND...: copy box to NAME, apply COMMAND there;
# the check must name every '|'-separated part of EXPECTED (none: the start
# directory must be complete)
damaged()
{
    local name="$1" expected="$2"
    shift 2
    rm -rf "$name"
    cp -r box "$name"
    (cd "$name" && eval "$*") || fail "$name: could not apply '$*'"
    if [ -n "$expected" ]
    then
        runTestProgram "log.$name" Test-startTimeCheck -case "$name" -incomplete "$expected"
    else
        runTestProgram "log.$name" Test-startTimeCheck -case "$name"
    fi
}

damaged noP_rgh "p_rgh missing|it is the first time directory" rm 0/p_rgh
damaged noAlpha "alpha.grains missing" rm 0/alpha.grains

# Later writes 0.1 and 0.2 (with phi and uniform/time), started from 0.2
writeLater()
{
    local t
    for t in 0.1 0.2
    do
        cp -r 0 $t
        cat > $t/phi <<PHI
FoamFile { version 2.0; format ascii; class surfaceScalarField; object phi; }
dimensions [0 3 -1 0 0 0 0];
internalField uniform 0;
boundaryField { walls { type calculated; value uniform 0; } frontAndBack { type empty; value nonuniform List<scalar> 0(); } }
PHI
        mkdir -p $t/uniform
        cat > $t/uniform/time <<TIME
FoamFile { version 2.0; format ascii; class dictionary; object time; }
value $t; name "$t"; index 20; deltaT 0.005; deltaT0 0.005;
TIME
    done
    foamDictionary -entry startFrom -set latestTime system/controlDict > /dev/null
}

damaged laterComplete "" writeLater
damaged laterNoPhi "phi missing|remove it or restart from 0.1" \
    "writeLater && rm 0.2/phi"
damaged laterCutU "U truncated: has no internalField or boundaryField (cut off)" \
    "writeLater && sed -i '/^dimensions/,\$d' 0.2/U"
damaged laterNoTime "uniform/time missing" "writeLater && rm 0.2/uniform/time"
damaged laterNoDeltaT "uniform/time truncated: no 'deltaT'" \
    "writeLater && sed -i 's/ deltaT 0.005;//' 0.2/uniform/time"

echo "startTimeCheck: passed"
