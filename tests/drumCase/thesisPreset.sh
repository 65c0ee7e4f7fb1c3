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
        # numbers compare as numbers (1e-08 and 1e-8), words as text
        if isNumber "$want" && isNumber "$got"
        then
            awk -v a="$want" -v b="$got" 'BEGIN { exit !(a == b) }' \
                || fail "$dict/$key: preset $want, makeDrumCase $got"
        else
            [ "$want" = "$got" ] \
                || fail "$dict/$key: preset $want, makeDrumCase $got"
        fi
        echo "ok: $dict/$key = $got"
        checked=$((checked + 1))
    done
}

compare "$presets/fvSolution.thesis" case/system/fvSolution PIMPLE
for solver in alpha.grains p_rgh U
do
    compare "$presets/fvSolution.thesis" case/system/fvSolution "solvers/$solver"
done
for field in U p_rgh
do
    want=$(value "$presets/fvSolution.thesis" PIMPLE/residualControl/$field/tolerance)
    got=$(value case/system/fvSolution PIMPLE/residualControl/$field/tolerance)
    awk -v a="$want" -v b="$got" 'BEGIN { exit !(a == b) }' \
        || fail "residualControl/$field/tolerance: preset $want, makeDrumCase $got"
    checked=$((checked + 1))
done
for key in maxCo maxAlphaCo maxDeltaT adjustTimeStep
do
    want=$(value "$presets/controlDict.thesis" $key)
    got=$(value case/system/controlDict $key)
    [ "$want" = "$got" ] || awk -v a="$want" -v b="$got" 'BEGIN { exit !(a == b) }' \
        || fail "controlDict $key: preset $want, makeDrumCase $got"
    echo "ok: controlDict $key = $got"
    checked=$((checked + 1))
done
[ "$checked" -ge 25 ] || fail "only $checked entries compared"
echo "thesisPreset: $checked entries of the thesis preset match"
