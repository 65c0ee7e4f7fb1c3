#!/bin/bash
# Unit tests of the surface-line fit of drumObservables (class lineFit of
# libdrumFunctionObjects): Test-lineFit (built by tests/Allwmake) checks the
# fit of points on a known line, the rejection of a drop above the surface
# and of air under it, a noisy line with an outlier, and the cases with no
# line (see the program's header).
. "$RGIF_TESTS/testFunctions"


runTestProgram log.Test-lineFit Test-lineFit
