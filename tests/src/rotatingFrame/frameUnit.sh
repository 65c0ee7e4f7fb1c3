#!/bin/bash
# Unit tests of librotatingFrame: Test-rotatingFrame (built by tests/Allwmake)
# checks the frame algebra against independent values (g(t) after a quarter
# and a full turn at 5 rpm exact to 1e-12, Rodrigues about (1 1 1), exact
# angles of tables and polynomials, dOmega/dt, static frames) and, on the
# rigidBox mesh (11 x 11 cells about the z axis), U_lab of U = 0 = w x r_lab
# (1e-10), the Coriolis, centrifugal (pointing away from the axis) and Euler
# forces, gh/ghf and rho grad(gh) = rho g(t) + centrifugal force.
. "$RGIF_TESTS/testFunctions"

cp -r "$RGIF_TESTS/applications/rotatingGranularInterFoam/rigidBox" case
runLogged log.blockMesh blockMesh -case case
runTestProgram log.Test-rotatingFrame Test-rotatingFrame -case case
echo "rotatingFrame unit tests: passed"
