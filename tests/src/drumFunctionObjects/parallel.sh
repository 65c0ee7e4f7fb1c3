#!/bin/bash
#------------------------------------------------------------------------------
# drumObservables in parallel: the synthetic case of synthetic.sh cut in two
# at x = 0 (through the surface midpoint and the normal line), run with
# mpirun -np 2 postProcess -parallel: the surface points and the samples of
# the normal line are gathered from both processors; every check of
# checkObservables.py must pass as in serial.
#------------------------------------------------------------------------------
. "$RGIF_TESTS/testFunctions"

cp -r "$RGIF_TESTS/src/drumFunctionObjects/drumCase" case
cd case
runLogged log.blockMesh blockMesh
mkdir -p 0
runLogged log.cellCentres postProcess -func writeCellCentres -time 0
python3 "$RGIF_TESTS/src/drumFunctionObjects/makeFields.py" . --angle 25
cat > system/decomposeParDict <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 2;
method          simple;
coeffs          { n (2 1 1); }
DICT
runLogged log.decomposePar decomposePar -time '0.3:'
runLogged log.drumObservables \
    mpirun -np 2 postProcess -parallel -func drumObservables

python3 "$RGIF_TESTS/src/drumFunctionObjects/checkObservables.py" . \
    || fail "parallel drumObservables output differs from the exact values"
