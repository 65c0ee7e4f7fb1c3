#!/bin/bash
# coulombFriction at the base of the inclined plane (40 cells across the
# layer) against the exact solutions of its three regimes: sticking
# (Bagnold), rigid sliding and sliding with the shear of I(mu_w); see
# coulombIncline.py for the cases and tolerances.
. "$RGIF_TESTS/testFunctions"

python3 "$RGIF_TESTS/src/granularBoundaryConditions/coulombIncline.py" . \
    || fail "the Coulomb-friction incline differs from its exact solutions"
