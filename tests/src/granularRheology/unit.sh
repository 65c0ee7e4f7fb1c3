#!/bin/bash
# Unit tests of libgranularRheology: Test-granularRheology (built by
# tests/Allwmake) checks the friction laws and the per-point viscosity of
# muI and muIRegularised against values computed from the equations (and
# literal values), and the field path on a small box: a linear shear
# U = (gammaDot y, 0, 0) and a set pressure p(x, y) from -8 kPa to 8.5 kPa,
# every cell and every boundary face of nuGranular, I and muI compared with
# the formula (relative tolerance 1e-9). The mesh is graded, with walls
# (bottom, top), a cyclic pair (x) and plain patches (z).
. "$RGIF_TESTS/testFunctions"

mkdir -p box/system box/constant
cat > box/system/controlDict <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }
application Test-granularRheology;
startFrom startTime; startTime 0; stopAt endTime; endTime 1; deltaT 1;
writeControl timeStep; writeInterval 1;
DICT
cat > box/system/fvSchemes <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object fvSchemes; }
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes { default none; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
DICT
cat > box/system/fvSolution <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object fvSolution; }
DICT
cat > box/system/blockMeshDict <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }
// 0.03 x 0.05 x 0.02 m, 3 x 6 x 2 cells, graded in y
convertToMeters 0.01;
vertices
(
    (0 0 0) (3 0 0) (3 5 0) (0 5 0)
    (0 0 2) (3 0 2) (3 5 2) (0 5 2)
);
blocks ( hex (0 1 2 3 4 5 6 7) (3 6 2) simpleGrading (1 3 1) );
boundary
(
    bottom { type wall; faces ((0 1 5 4)); }
    top    { type wall; faces ((3 7 6 2)); }
    left   { type cyclic; neighbourPatch right; faces ((0 4 7 3)); }
    right  { type cyclic; neighbourPatch left;  faces ((1 2 6 5)); }
    front  { type patch; faces ((0 3 2 1)); }
    back   { type patch; faces ((4 5 6 7)); }
);
DICT

runLogged log.blockMesh blockMesh -case box
runTestProgram log.Test-granularRheology Test-granularRheology -case box
echo "granularRheology unit tests: passed"
