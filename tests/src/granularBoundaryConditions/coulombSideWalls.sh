#!/bin/bash
# A periodic incline channel with coulombFriction side walls (mu_w 0.2)
# and a rough base: the solver against an independent cross-section
# solution (python/channelFlow.py) and against the width-averaged
# side-wall friction model of Jop, Forterre & Pouliquen (2005); see
# coulombSideWalls.py for the set-up and tolerances.
. "$RGIF_TESTS/testFunctions"

python3 "$RGIF_TESTS/src/granularBoundaryConditions/coulombSideWalls.py" . \
    || fail "the side-wall channel differs from its reference"
