#!/bin/bash
#------------------------------------------------------------------------------
# drumObservables: every bad entry stops with a FatalIOError that names the
# keyword (postProcess -func drumObservables must fail and say so).
#------------------------------------------------------------------------------
. "$RGIF_TESTS/testFunctions"

cp -r "$RGIF_TESTS/src/drumFunctionObjects/drumCase" case
cd case
runLogged log.blockMesh blockMesh
mkdir -p 0
cp system/drumObservables drumObservables.orig

n=0
while read -r key value
do
    [ -n "$key" ] || continue
    sed "/^$key /d" drumObservables.orig > system/drumObservables
    echo "$key $value;" >> system/drumObservables
    n=$((n + 1))
    expectFatalIOError log.bad$n 'drumObservables"' "'$key'" -- \
        postProcess -func drumObservables
    echo "ok: $key $value rejected: $(grep -m1 "'$key'" log.bad$n)"
done <<'LIST'
isoValue 1
isoValue 0
fitFraction 0
fitFraction 1.5
nSamples 5
nSamples 20.5
averageWindow 0
nBatches 3
nBatches 4.5
nBatches 1001
nLayers -1
nLayers 2.5
interpolationScheme foo
D -0.5
W 0
dp -1
beta 1.5
outlierDistance -0.01
readHistory maybe
LIST

# The good dictionary is accepted
cp drumObservables.orig system/drumObservables
runLogged log.good postProcess -func drumObservables -time 0
echo "ok: the test dictionary is accepted"
