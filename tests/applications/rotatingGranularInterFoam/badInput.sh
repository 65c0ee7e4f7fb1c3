#!/bin/bash
# Input validation: the solver stops with FOAM FATAL IO ERROR, naming the
# keyword and the file, for bad constant/rotatingFrameProperties (no rate,
# both rates, a zero axis, no origin, no axis, a rate Function1 without an
# integral, a repeating table), a bad progressInterval (controlDict), a
# negative sigma (transportProperties), and bad PIMPLE pressureReference,
# hydrostaticReference, buoyancyPotential, buoyancyLayers, airDamping,
# consistentMaxRatio and viscosityTolerance entries (fvSolution). The good
# case runs (control).
. "$RGIF_TESTS/testFunctions"

cp -r "$RGIF_TESTS/applications/rotatingGranularInterFoam/rigidBox" good
foamDictionary -entry endTime -set 0.01 good/system/controlDict > /dev/null
runLogged log.blockMesh blockMesh -case good
runLogged log.good rotatingGranularInterFoam -case good
grep -q "^End" log.good || fail "the good case did not run"
echo "ok: the unmodified case runs"

frameFile()
{
    cat > "$1/constant/rotatingFrameProperties" <<DICT
FoamFile { version 2.0; format ascii; class dictionary; object rotatingFrameProperties; }
$2
DICT
}

# expectFatal NAME FILE-PART KEYWORD...: the run of case NAME fails with a
# FOAM FATAL IO ERROR whose message names every KEYWORD and the file
expectFatal()
{
    local name="$1" file="$2"
    shift 2
    expectFatalIOError "log.$name" "$file" "$@" -- \
        rotatingGranularInterFoam -case "$name"
    echo "ok: $name stops: $(grep -m1 -E "Missing|Both|Entry|has no" "log.$name" | sed 's/^ *//')"
}

frame=constant/rotatingFrameProperties
newCase() { rm -rf "$1"; cp -r good "$1"; rm -rf "$1"/0.0*; }

newCase noRate;      frameFile noRate "origin (0 0 0); axis (0 0 1);"
expectFatal noRate "$frame" "'omega'" "'rpm'"

newCase bothRates;   frameFile bothRates "origin (0 0 0); axis (0 0 1); omega 1; rpm 5;"
expectFatal bothRates "$frame" "'omega'" "'rpm'" "exactly one"

newCase zeroAxis;    frameFile zeroAxis "origin (0 0 0); axis (0 0 0); rpm 5;"
expectFatal zeroAxis "$frame" "'axis'" "non-zero"

newCase noOrigin;    frameFile noOrigin "axis (0 0 1); rpm 5;"
expectFatal noOrigin "$frame" "'origin'"

newCase noAxis;      frameFile noAxis "origin (0 0 0); rpm 5;"
expectFatal noAxis "$frame" "'axis'"

newCase sineRate;    frameFile sineRate "origin (0 0 0); axis (0 0 1); omega sine; omegaCoeffs { frequency 1; amplitude 1; scale 1; level 0; }"
expectFatal sineRate "$frame" "'omega'" "integral" "polynomial, table"

newCase repeatTable; frameFile repeatTable "origin (0 0 0); axis (0 0 1); omega table ((0 0) (1 1)); omegaCoeffs { omega table ((0 0) (1 1)); outOfBounds repeat; }"
expectFatal repeatTable "$frame" "'omega'" "repeat" "clamp"

newCase badProgress
foamDictionary -entry progressInterval -set 0 badProgress/system/controlDict > /dev/null
expectFatal badProgress "system/controlDict" "'progressInterval'" ">= 1"

newCase badSigma
foamDictionary -entry sigma -set -1 badSigma/constant/transportProperties > /dev/null
expectFatal badSigma "constant/transportProperties" "'sigma'" ">= 0"

# PIMPLE entries of the references and the air drag (system/fvSolution)
fvs=system/fvSolution
newCase badPressureRef
foamDictionary -entry PIMPLE/pressureReference -add axis badPressureRef/$fvs > /dev/null
expectFatal badPressureRef "$fvs" "pressureReference" "atmosphere" "referenceCell"

newCase badHydrostaticRef
foamDictionary -entry PIMPLE/hydrostaticReference -add surface badHydrostaticRef/$fvs > /dev/null
expectFatal badHydrostaticRef "$fvs" "hydrostaticReference" "freeSurface" "origin"

newCase badBuoyancy
foamDictionary -entry PIMPLE/buoyancyPotential -add cellCentre badBuoyancy/$fvs > /dev/null
expectFatal badBuoyancy "$fvs" "'buoyancyPotential'" "faceCentre" "freeSurface"

newCase badBuoyancyLayers
foamDictionary -entry PIMPLE/buoyancyLayers -add 0 badBuoyancyLayers/$fvs > /dev/null
expectFatal badBuoyancyLayers "$fvs" "'buoyancyLayers'" ">= 1"

newCase badDampingTime
foamDictionary -entry PIMPLE/airDamping -add "{ timeScale 0; }" badDampingTime/$fvs > /dev/null
expectFatal badDampingTime "$fvs" "'timeScale'" "0 < timeScale"

newCase badDampingAlpha
foamDictionary -entry PIMPLE/airDamping -add "{ timeScale 1e-3; alphaMax 0.7; }" badDampingAlpha/$fvs > /dev/null
expectFatal badDampingAlpha "$fvs" "'alphaMax'" "0 < alphaMax <= 0.5"

newCase badDampingKey
foamDictionary -entry PIMPLE/airDamping -add "{ timeScale 1e-3; tau 1; }" badDampingKey/$fvs > /dev/null
expectFatal badDampingKey "$fvs" "'tau'" "timeScale and alphaMax"

# consistent (SIMPLEC) coupling: the ratio limit
newCase badConsistentRatio
foamDictionary -entry PIMPLE/consistent -add yes badConsistentRatio/$fvs > /dev/null
foamDictionary -entry PIMPLE/consistentMaxRatio -add 0.5 badConsistentRatio/$fvs > /dev/null
expectFatal badConsistentRatio "$fvs" "'consistentMaxRatio'" ">= 1"

# the outer loops' viscosity tolerance (viscosityPimpleControl)
for tol in 0 1.5 small
do
    newCase badViscosityTolerance$tol
    foamDictionary -entry PIMPLE/viscosityTolerance -add $tol badViscosityTolerance$tol/$fvs > /dev/null
    if [ "$tol" = small ]
    then
        expectFatal badViscosityTolerance$tol "$fvs" "'viscosityTolerance'" "not a number"
    else
        expectFatal badViscosityTolerance$tol "$fvs" "'viscosityTolerance'" "0 < viscosityTolerance < 1"
    fi
done

echo "bad input: passed"
