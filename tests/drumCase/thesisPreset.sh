#!/bin/bash
# One source for the thesis' numerics: a case from makeDrumCase --preset
# thesis carries every entry of the solver's preset dictionaries
# (presets/fvSolution.thesis: the PIMPLE controls, the alpha, p_rgh and U
# solvers; presets/controlDict.thesis: the time-step limits) with the same
# value. The keywords are listed from the preset files, so an entry added
# there that makeDrumCase does not carry fails here. Case-specific entries
# (pRefPoint, the drum's own) are skipped.
. "$RGIF_TESTS/testFunctions"

presets="$RGIF_PROJECT_DIR/applications/solvers/rotatingGranularInterFoam/presets"
runLogged makeDrum makeDrumCase --preset thesis --2d --n-across 20 --no-mesh case

value()
{
    foamDictionary -entry "$2" -value "$1" 2> /dev/null
}

# same NAME WANT GOT: numbers compare as numbers (1e-08 and 1e-8), words
# as text
same()
{
    if isNumber "$2" && isNumber "$3"
    then
        awk -v a="$2" -v b="$3" 'BEGIN { exit !(a == b) }'
    else
        [ "$2" = "$3" ]
    fi || fail "$1: preset $2, makeDrumCase $3"
    echo "ok: $1 = $3"
    checked=$((checked + 1))
}

checked=0
compare()
{
    local file="$1" case_file="$2" dict="$3" key want got
    for key in $(foamDictionary -entry "$dict" -keywords "$file")
    do
        case "$key" in
            pRefPoint|residualControl) continue ;;
        esac
        want=$(value "$file" "$dict/$key")
        got=$(value "$case_file" "$dict/$key") \
            || fail "$case_file has no $dict/$key (preset: $want)"
        same "$dict/$key" "$want" "$got"
    done
}

compare "$presets/fvSolution.thesis" case/system/fvSolution PIMPLE
for solver in alpha.grains p_rgh U
do
    compare "$presets/fvSolution.thesis" case/system/fvSolution "solvers/$solver"
done
for field in U p_rgh
do
    key=PIMPLE/residualControl/$field/tolerance
    same "$key" "$(value "$presets/fvSolution.thesis" $key)" \
        "$(value case/system/fvSolution $key)"
done
for key in maxCo maxAlphaCo maxDeltaT adjustTimeStep
do
    same "controlDict $key" "$(value "$presets/controlDict.thesis" $key)" \
        "$(value case/system/controlDict $key)"
done
[ "$checked" -ge 25 ] || fail "only $checked entries compared"
echo "thesisPreset: $checked entries of the thesis preset match"
