#!/bin/bash
# makeDrumCase rejects bad input: each case below must exit non-zero, with a
# message naming the offending option, and must not write the case. An
# existing case directory is never overwritten without --force (its marker
# file must survive), and a good input then succeeds with --force. Every
# case written has an empty <case>.foam (ParaView's reader).
. "$RGIF_TESTS/testFunctions"

command -v makeDrumCase > /dev/null || fail "makeDrumCase is not on PATH"

expectError()
{
    local option="$1"
    shift
    rm -rf bad
    if makeDrumCase --no-mesh "$@" bad > out.log 2>&1
    then
        cat out.log
        fail "makeDrumCase $* succeeded; expected an error about $option"
    fi
    grep -q -- "$option" out.log || {
        cat out.log
        fail "makeDrumCase $*: the message does not name $option"
    }
    [ ! -e bad ] || fail "makeDrumCase $*: wrote the case despite the error"
    echo "ok: $* -> $(grep -m1 error out.log)"
}

expectError --W --W 0
expectError --W --W -0.05
expectError --AR --AR 0
expectError --D --D -1
expectError --fill --fill 0
expectError --fill --fill 1
expectError --fill --fill 1.2
expectError --fill --fill -0.1
expectError --beta --beta -0.01
expectError --beta --beta 1.5
expectError --slip-length --slip-length -1e-3
expectError --n-across --n-across 5
# 16 cells across the diameter cannot hold a 95% fill (air gap < 3 cells)
expectError --n-across --n-across 16 --fill 0.95
expectError --mu-2 --mu-s 0.5 --mu-2 0.4
expectError --phi --phi 1.5
# the packaged interFoam has no rotating frame
expectError --rpm --solver interFoam --rpm 5
# numerical settings (the presets and the options the benchmarks vary)
expectError --preset --preset fast
expectError --max-co --max-co 0
expectError --max-alpha-co --max-alpha-co -1
expectError --max-delta-t --max-delta-t 0
expectError --n-outer --n-outer 0
expectError --outer-tolerance --outer-tolerance 0
expectError --outer-tolerance --outer-tolerance 1
expectError --viscosity-tolerance --n-outer 10 --viscosity-tolerance 0
expectError --viscosity-tolerance --n-outer 10 --viscosity-tolerance 1
# the standard preset's single outer loop leaves nothing to end early
expectError --viscosity-tolerance --viscosity-tolerance 0.03
expectError --n-correctors --n-correctors 0
expectError --n-alpha-corr --n-alpha-corr 0
expectError --n-alpha-subcycles --n-alpha-subcycles 0
expectError --n-limiter-iter --n-limiter-iter 0
expectError --p-rel-tol --p-rel-tol 1
expectError --p-rel-tol --p-rel-tol -0.1
expectError --gamg-coarsest --p-solver GAMG --gamg-coarsest 0
expectError --gamg-smoother --p-solver PCG --gamg-smoother DIC
expectError --gamg-coarsest --p-solver PCG --gamg-coarsest 5

# The Froude number outside the rolling regime warns, but writes the case
rm -rf fast
makeDrumCase --no-mesh --rpm 30 fast > out.log 2>&1 || { cat out.log; fail "--rpm 30 failed"; }
grep -q "Fr = .*outside the rolling regime" out.log || fail "no Froude-number warning for 30 rpm"
echo "ok: --rpm 30 warns: $(grep -m1 warning out.log)"

# A step above maxCo 0.3 and a 1e-3 s cap warns above the Froude number of
# 5 rpm in the 0.5 m drum (10 rpm: the surface turns intermittent from maxCo
# 0.35 on, bench/drumFrontier), with one loop, 2 fixed loops or a viscosity
# tolerance that ends nearly every step after one loop, in any drum size
# (by Fr); not at 5 rpm, at maxCo 0.3, under the 1e-3 s cap (the thesis
# preset's), or with the viscosity converged within the step (0.01)
largeStep="viscosity is not converged is verified only up to maxCo 0.3"
for args in "--rpm 10 --max-co 0.5" "--rpm 7.5 --max-co 0.35" \
    "--rpm 10 --max-co 0.5 --n-outer 2" "--2d --rpm 10 --max-co 0.5" \
    "--rpm 10 --max-co 0.5 --n-outer 10 --viscosity-tolerance 0.02" \
    "--D 1 --Fr 0.02 --max-co 0.4"
do
    rm -rf step
    makeDrumCase --no-mesh $args step > out.log 2>&1 || { cat out.log; fail "$args failed"; }
    grep -q "$largeStep" out.log || fail "no warning for $args: $(cat out.log)"
done
for args in "--rpm 5 --max-co 0.5" "--rpm 10 --max-co 0.3" \
    "--rpm 10 --max-co 0.5 --n-outer 10 --viscosity-tolerance 0.01" \
    "--rpm 10 --max-co 0.5 --max-delta-t 1e-3" "--rpm 10 --preset thesis" \
    "--D 1 --Fr 0.005 --max-co 0.5"
do
    rm -rf step
    makeDrumCase --no-mesh $args step > out.log 2>&1 || { cat out.log; fail "$args failed"; }
    grep -q "$largeStep" out.log && fail "$args warned: $(grep warning out.log)"
done
echo "ok: a step above maxCo 0.3 with its viscosity not converged warns faster than 5 rpm"

# The step: maxCo 0.25 under a 4e-3 s cap rotating, 1e-3 s at rest, where a
# larger cap set by hand warns
maxDeltaT() { foamDictionary -entry maxDeltaT -value "$1/system/controlDict"; }
maxCo() { foamDictionary -entry maxCo -value "$1/system/controlDict"; }
rm -rf rest restLarge
makeDrumCase --no-mesh --rpm 0 rest > out.log 2>&1 || { cat out.log; fail "--rpm 0 failed"; }
checkRange "maxDeltaT at 30 rpm (s)" "$(maxDeltaT fast)" 0.004 0.004
checkRange "maxCo at 30 rpm" "$(maxCo fast)" 0.25 0.25
checkRange "maxDeltaT at rest (s)" "$(maxDeltaT rest)" 0.001 0.001
grep -q warning out.log && fail "--rpm 0 warned: $(grep warning out.log)"
makeDrumCase --no-mesh --rpm 0 --max-delta-t 4e-3 restLarge > out.log 2>&1 \
    || { cat out.log; fail "--rpm 0 --max-delta-t 4e-3 failed"; }
grep -q "max-delta-t 0.004 at rest.*verified up to 0.001" out.log \
    || fail "no warning for --max-delta-t 4e-3 at rest: $(cat out.log)"
checkRange "maxDeltaT at rest when set (s)" "$(maxDeltaT restLarge)" 0.004 0.004
echo "ok: --max-delta-t 4e-3 at rest warns: $(grep -m1 warning out.log)"

# --viscosity-tolerance writes PIMPLE viscosityTolerance; without it the
# entry is absent (pimpleControl's fixed outer loops)
rm -rf viscous
makeDrumCase --no-mesh --n-outer 10 --viscosity-tolerance 0.03 viscous > out.log 2>&1 \
    || { cat out.log; fail "--viscosity-tolerance 0.03 failed"; }
checkRange "viscosityTolerance" \
    "$(foamDictionary -entry PIMPLE/viscosityTolerance -value viscous/system/fvSolution)" 0.03 0.03
checkRange "nOuterCorrectors with viscosityTolerance" \
    "$(foamDictionary -entry PIMPLE/nOuterCorrectors -value viscous/system/fvSolution)" 10 10
if foamDictionary -entry PIMPLE/viscosityTolerance fast/system/fvSolution > /dev/null 2>&1
then
    fail "a case without --viscosity-tolerance has PIMPLE/viscosityTolerance"
fi
echo "ok: --viscosity-tolerance writes PIMPLE/viscosityTolerance, only when given"

# Never overwrite an existing case
mkdir existing
echo keep > existing/marker
if makeDrumCase --no-mesh existing > out.log 2>&1
then
    fail "makeDrumCase overwrote an existing case without --force"
fi
grep -q -- "--force" out.log || fail "the message does not mention --force"
if makeDrumCase --no-mesh --fill 2 --force existing > out.log 2>&1
then
    fail "bad input with --force succeeded"
fi
[ -f existing/marker ] || fail "an invalid call removed the existing case"
echo "ok: existing case kept (no --force; bad input with --force)"
makeDrumCase --no-mesh --force existing > out.log 2>&1 || { cat out.log; fail "--force failed"; }
[ ! -f existing/marker ] && [ -f existing/system/blockMeshDict ] || fail "--force did not rewrite the case"
echo "ok: --force rewrites the case"

# Every case written gets an empty <case>.foam for ParaView (paraFoam -touch),
# named after its directory (also when given with a trailing slash)
for c in existing fast
do
    [ -f "$c/$c.foam" ] && [ ! -s "$c/$c.foam" ] || fail "makeDrumCase wrote no empty $c/$c.foam"
done
makeDrumCase --no-mesh sub/slashed/ > out.log 2>&1 || { cat out.log; fail "makeDrumCase sub/slashed/ failed"; }
[ -f sub/slashed/slashed.foam ] || fail "makeDrumCase sub/slashed/ wrote no sub/slashed/slashed.foam"
echo "ok: makeDrumCase writes the empty <case>.foam (existing.foam, fast.foam, slashed.foam)"
