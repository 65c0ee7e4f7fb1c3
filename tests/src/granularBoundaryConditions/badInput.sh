#!/bin/bash
# navierSlip input validation: negative, missing, unreadable or conflicting
# slip length entries stop icoFoam with a FOAM FATAL IO ERROR that names the
# keyword, the field file (0/U) and the allowed range. A valid entry in the
# same case runs (control).
. "$RGIF_TESTS/testFunctions"
. "$RGIF_TESTS/src/granularBoundaryConditions/couetteCase"

ns="value uniform (0 0 0);"

# name | bottom patch entries | keyword the message must name | the
# allowed range (or choice) it must state
sl="slipLength >= 0 or the word inf"
cases=(
    "negative|type navierSlip; slipLength -1e-3; $ns|slipLength|$sl"
    "missing|type navierSlip; $ns|slipLength|give exactly one"
    "word|type navierSlip; slipLength large; $ns|slipLength|$sl"
    "twoValues|type navierSlip; slipLength 1e-3 2e-3; $ns|slipLength|$sl"
    "negativeDiameters|type navierSlip; slipLengthInDiameters -2; d 5e-4; $ns|slipLengthInDiameters|slipLengthInDiameters >= 0 or the word inf"
    "missingD|type navierSlip; slipLengthInDiameters 2; $ns|d|d > 0"
    "zeroD|type navierSlip; slipLengthInDiameters 2; d 0; $ns|d|d > 0"
    "infD|type navierSlip; slipLengthInDiameters 2; d inf; $ns|d|d > 0"
    "both|type navierSlip; slipLength 1e-3; slipLengthInDiameters 2; d 5e-4; $ns|slipLength and slipLengthInDiameters|give exactly one"
)

makeCouetteCase base 4 1 "type navierSlip; slipLength 1e-3; $ns"
foamDictionary -entry endTime -set 10 base/system/controlDict > /dev/null
runLogged base/log.blockMesh blockMesh -case base
runLogged base/log.icoFoam icoFoam -case base
echo "ok: control case with slipLength 1e-3 runs"

expectBadBottoms base "${cases[@]}"

echo "--- message for a negative slip length:"
sed -n '/FOAM FATAL IO ERROR/,/FOAM exiting/p' negative/log.icoFoam
echo "navierSlip bad input: passed"
