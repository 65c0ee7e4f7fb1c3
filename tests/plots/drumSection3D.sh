#!/bin/bash
#------------------------------------------------------------------------------
# drumSection.png of tiny 3D half drums (symmetry plane z = 0, end wall
# z = W/2 = 0.025 m, 12 cells across, 4 layers, 0.02 s at 5 rpm): the O-grid
# (hexahedra) and its polyhedral dual mesh. Two panels, the centre plane
# and the end wall, each drawn from the layer of cells touching its plane:
# a quarter of the O-grid's cells each (one of 4 layers); the dual mesh's
# layers at the planes are its boundary half-cells (same count in both).
# The picture must be more than a few kB, with many colours and grains and
# air in about equal shares. -time picks the nearest written time.
#------------------------------------------------------------------------------
. "$RGIF_TESTS/testFunctions"

for mesh in block poly
do
    runLogged log.makeDrumCase.$mesh makeDrumCase --mesh $mesh \
        --n-across 12 --end-time 0.02 --write-interval 0.02 $mesh
    (
        cd $mesh
        runLogged log.rotatingGranularInterFoam rotatingGranularInterFoam
        [ -f 0.02/U_lab ] || fail "the solver wrote no $mesh/0.02/U_lab"
        runLogged log.plotDrumSection plotDrumSection . -time 0.019
        cat log.plotDrumSection
        nCells=$(grep -o 'nCells: *[0-9]*' constant/polyMesh/owner \
            | grep -o '[0-9]*$')
        read -r nCentre nWall <<< "$(sed -n \
            's/.*centre plane z = 0 m (symmetry plane): \([0-9]*\) cells, end wall z = 0.025 m: \([0-9]*\) cells.*/\1 \2/p' \
            log.plotDrumSection)"
        [ -n "$nCentre" ] && [ -n "$nWall" ] \
            || fail "$mesh: no centre plane z = 0 and end wall z = 0.025 m sections"
        grep -q "(t = 0.02 s" log.plotDrumSection \
            || fail "$mesh: -time 0.019 did not pick the written time 0.02"
        echo "$mesh: $nCells cells, centre plane layer $nCentre, end wall layer $nWall"
        [ "$nCentre" = "$nWall" ] || fail "$mesh: the two layers differ"
        if [ $mesh = block ]
        then
            [ $((4 * nCentre)) = "$nCells" ] \
                || fail "block: a layer is not a quarter of the cells"
        else
            [ "$nCentre" -lt $((nCells / 3)) ] && [ "$nCentre" -gt $((nCells / 8)) ] \
                || fail "poly: the layer is not a boundary layer of cells"
        fi
        python3 "$RGIF_TESTS/plots/checkSectionImage.py" \
            postProcessing/drumObservables/plots/drumSection.png --panels 2 \
            || fail "drumSection.png of the $mesh half drum is wrong"
    )
done
