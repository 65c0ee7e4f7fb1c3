#!/bin/bash
# Unit test of navierSlip (Test-navierSlip, see its header): on a skewed,
# graded 2D block whose bottom wall is tilted (normal not along an axis,
# deltaCoeffs varying along the wall), valueFraction, wall value, Navier's
# law, u.n = 0, snGrad and the matrix coefficients to 1e-12; the same after
# moving the mesh points; write/re-read, clone, mapping; the diameter form
# and slipLength inf.
. "$RGIF_TESTS/testFunctions"

mkdir -p case/system case/constant case/0
cat > case/system/blockMeshDict <<'EOB'
FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }
convertToMeters 1;
vertices
(
    (0 0 0) (1 0.3 0) (1.2 1.5 0) (0.1 1 0)
    (0 0 0.1) (1 0.3 0.1) (1.2 1.5 0.1) (0.1 1 0.1)
);
blocks ( hex (0 1 2 3 4 5 6 7) (6 5 1) simpleGrading (4 2 1) );
edges ();
boundary
(
    bottom { type wall; faces ((0 4 5 1)); }
    walls  { type wall; faces ((3 2 6 7) (0 3 7 4) (1 5 6 2)); }
    frontAndBack { type empty; faces ((0 1 2 3) (4 7 6 5)); }
);
mergePatchPairs ();
EOB
cat > case/system/controlDict <<'EOB'
FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }
libs ("libgranularBoundaryConditions.so");
application Test-navierSlip;
startFrom startTime; startTime 0; stopAt endTime; endTime 1; deltaT 1;
writeControl timeStep; writeInterval 1; writeFormat ascii; writePrecision 16;
EOB
cat > case/system/fvSchemes <<'EOB'
FoamFile { version 2.0; format ascii; class dictionary; object fvSchemes; }
ddtSchemes { default Euler; } gradSchemes { default Gauss linear; }
divSchemes { default none; } laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; } snGradSchemes { default corrected; }
EOB
cat > case/system/fvSolution <<'EOB'
FoamFile { version 2.0; format ascii; class dictionary; object fvSolution; }
EOB
cat > case/0/U <<'EOB'
FoamFile { version 2.0; format ascii; class volVectorField; object U; }
dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 0 0);
boundaryField
{
    bottom { type navierSlip; slipLength 0.1; value uniform (0 0 0); }
    walls  { type noSlip; }
    frontAndBack { type empty; }
}
EOB

runLogged log.blockMesh blockMesh -case case
runTestProgram log.Test-navierSlip Test-navierSlip -case case -slipLength 0.1
nOk=$(grep -c "^ok" log.Test-navierSlip)
[ "$nOk" -ge 40 ] || fail "only $nOk checks ran (expected >= 40)"
grep -q "^Test-navierSlip: \([0-9]*\) of \1 checks passed" log.Test-navierSlip || fail "no final verdict"
echo "navierSlip unit test: $nOk checks passed"
