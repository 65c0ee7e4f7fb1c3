#!/bin/bash
# One source for the thesis' numerics: a case from makeDrumCase --preset
# thesis carries every entry of the solver's preset dictionaries
# (presets/fvSolution.thesis, presets/controlDict.thesis) with the same
# value. The entries are listed from the preset files, down to the last
# sub-dictionary (checkPreset.py), so an entry added there that
# makeDrumCase does not carry fails here; only the case's own are skipped
# (pRefPoint on its axis, its run and output control). The preset's values
# that an option sets are read from these files (python/drumCase/presets.py):
# in a copy of the project whose preset files hold other values, the case
# carries those.
. "$RGIF_TESTS/testFunctions"

presets="$RGIF_PROJECT_DIR/applications/solvers/rotatingGranularInterFoam/presets"
runLogged makeDrum makeDrumCase --preset thesis --2d --n-across 20 --no-mesh case
runLogged checkPreset python3 "$RGIF_TESTS/drumCase/checkPreset.py" "$presets" thesis case
cat checkPreset
checked=$(awk '/entries of the thesis preset compared/ { print $1 }' checkPreset)
[ "${checked:-0}" -ge 40 ] || fail "only ${checked:-0} entries compared"
echo "thesisPreset: $checked entries of the thesis preset match"

# The files are the source: other values in a copy of them reach the case
mkdir -p copy/applications/solvers/rotatingGranularInterFoam copy/etc
cp -r "$RGIF_PROJECT_DIR/bin" "$RGIF_PROJECT_DIR/python" copy/
cp -r "$RGIF_PROJECT_DIR/etc/templates" copy/etc/
cp -r "$presets" copy/applications/solvers/rotatingGranularInterFoam/
edited=copy/applications/solvers/rotatingGranularInterFoam/presets
for kv in 'solvers/"alpha.grains.*"/nAlphaSubCycles=4' \
    'solvers/"alpha.grains.*"/nLimiterIter=5' solvers/p_rgh/relTol=0.02 \
    PIMPLE/nCorrectors=2 PIMPLE/nOuterCorrectors=7 \
    PIMPLE/residualControl/p_rgh/tolerance=1e-7 \
    PIMPLE/residualControl/U/tolerance=1e-7
do
    foamDictionary -entry "${kv%%=*}" -set "${kv#*=}" \
        "$edited/fvSolution.thesis" > /dev/null
done
for kv in maxCo=0.4 maxAlphaCo=0.4 maxDeltaT=2e-3
do
    foamDictionary -entry "${kv%%=*}" -set "${kv#*=}" \
        "$edited/controlDict.thesis" > /dev/null
done
runLogged makeDrumEdited copy/bin/makeDrumCase --preset thesis --2d \
    --n-across 20 --no-mesh edited
runLogged checkEdited python3 "$RGIF_TESTS/drumCase/checkPreset.py" \
    "$edited" thesis edited
grep -q "nAlphaSubCycles = 4" checkEdited \
    || fail "the edited preset's nAlphaSubCycles 4 did not reach the case"
echo "thesisPreset: $(tail -n 1 checkEdited) (copy with edited values)"
