#!/bin/bash
# Numerical faults: a 2D drum forced to blow up stops with a
# FatalError naming the reason, and no time directory holding the bad
# step (or any non-finite value) is written, with floating-point trapping
# (FOAM_SIGFPE, this environment's default) and without it
# (FOAM_SIGFPE=false). The solver's guard (faultGuard, after every
# pressure corrector) stops on
#   - a Courant number above controlDict maxCoAbort (default 100): an
#     absurd fixed time step (deltaT 10 s, adjustTimeStep no: Co ~ 7500 in
#     the first step) from the start, and after a normal start written at
#     0.05 s (stops in the first absurd step; 0.05 stays, the failing time
#     is not written);
#   - non-finite U, p_rgh or alpha (initial U of 1e160 m/s overflows): the
#     message names the field; with trapping on, the overflow raises
#     SIGFPE first and OpenFOAM's sigFpe handler stops the run (its stack
#     trace names sigFpe), also writing nothing.
# Every time step is a write time, so a missing guard would write the bad
# step.
. "$RGIF_TESTS/testFunctions"
. "$RGIF_TESTS/reliability/reliabilityFunctions"

# The thesis' air (1.48e-5 m2/s): its spurious currents give the absurd
# fixed step below a Courant number of thousands; the standard preset's
# viscous air (1e-2) keeps them small enough for that step to run through
makeDrum base --end-time 1 --nu-air 1.48e-5
setEntry base system/controlDict adjustTimeStep no
setEntry base system/controlDict writeControl timeStep
setEntry base system/controlDict writeInterval 1

# nonFinite DIR: field files of DIR's time directories with nan or inf
nonFinite()
{
    local dir="$1"
    for t in $(timeDirs "$dir")
    do
        grep -lE '(^|[ (])[-+]?(nan|inf)([ )]|$)' "$dir/$t"/* 2>/dev/null || true
    done
}

# fault NAME SIGFPE EXPECTED-TEXT LAST-TIME: run case NAME with FOAM_SIGFPE
# set to SIGFPE (empty: the environment's), expect a failure whose log
# contains EXPECTED-TEXT and LAST-TIME as the latest time directory
fault()
{
    local name="$1" sigfpe="$2" expect="$3" lastExpected="$4"
    local log="log.$name"
    if [ -n "$sigfpe" ]
    then
        FOAM_SIGFPE=$sigfpe rotatingGranularInterFoam -case "$name" > "$log" 2>&1 \
            && fail "$name: the solver did not stop"
    else
        rotatingGranularInterFoam -case "$name" > "$log" 2>&1 \
            && fail "$name: the solver did not stop"
    fi
    grep -qF -- "$expect" "$log" \
        || { tail -20 "$log"; fail "$name: the log does not say '$expect'"; }
    local last bad
    last=$(timeDirs "$name" | tail -1)
    [ "$last" = "$lastExpected" ] \
        || fail "$name: latest time directory $last, expected $lastExpected"
    bad=$(nonFinite "$name")
    [ -z "$bad" ] || fail "$name: non-finite values written: $bad"
    local what
    what=$(firstError "$log")
    [ -n "$what" ] || what=$(grep -m1 -F -- "$expect" "$log")
    echo "ok: $name (FOAM_SIGFPE=${sigfpe:-default}): stopped after $(grep -c '^Time = ' "$log") step(s), latest time $last, no non-finite field written: $what"
}

for sig in "" false
do
    name=courant${sig:+NoTrap}
    cp -r base $name
    setEntry $name system/controlDict deltaT 10
    setEntry $name system/controlDict endTime 100
    fault $name "$sig" "is above maxCoAbort 100" 0
    grep -q "Courant number .* is above maxCoAbort 100" log.$name \
        || fail "$name: the message does not give the Courant number"
    grep -q "Time 10 is not written" log.$name || fail "$name: no 'not written'"
done

# Mid-run: a normal start (adaptive steps, Co ~ 0.5) written at 0.05 s,
# then continued with the absurd fixed step: it stops at the first step
# after 0.05 (not written), 0.05 stays the latest time
name=courantMidRun
makeDrum $name --end-time 0.05 --write-interval 0.05 --nu-air 1.48e-5
runLogged log.$name.start rotatingGranularInterFoam -case $name
[ "$(timeDirs $name | tail -1)" = 0.05 ] || fail "$name: the start wrote no 0.05"
setEntry $name system/controlDict adjustTimeStep no
setEntry $name system/controlDict deltaT 10
setEntry $name system/controlDict endTime 100
if rotatingGranularInterFoam -case $name > log.$name 2>&1
then
    fail "$name: the solver did not stop"
fi
grep -q "Courant number .* is above maxCoAbort 100" log.$name \
    || { tail -20 log.$name; fail "$name: no Courant message"; }
grep -q "the last time directory is 0.05" log.$name \
    || fail "$name: the message does not name the last time directory 0.05"
last=$(timeDirs $name | tail -1)
stepT=$(grep "^Time = " log.$name | tail -1 | awk '{print $3}')
[ "$last" = 0.05 ] || fail "$name: latest time $last (expected 0.05)"
[ ! -d "$name/$stepT" ] || fail "$name: the failing step $stepT was written"
[ -z "$(nonFinite $name)" ] || fail "$name: non-finite values written"
echo "ok: $name: ran to $last (written), stopped at $stepT (not written): $(firstError log.$name)"

for sig in false ""
do
    name=overflow${sig:+NoTrap}
    cp -r base $name
    setEntry $name system/controlDict deltaT 1e-5
    setEntry $name system/controlDict endTime 1e-4
    sed -i 's/^internalField .*/internalField   uniform (1e160 0 0);/' $name/0/U
    if [ "$sig" = false ]
    then
        fault $name false "field 'U' has non-finite values" 0
    else
        fault $name "" "sigFpe" 0
    fi
done
echo "numerical fault: passed"
