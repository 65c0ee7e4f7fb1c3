#!/bin/bash
# coulombFriction in parallel: the drum of tests/drumCase/parallelVsSerial.sh
# (15 rpm half drum, 24 cells across, serial against metis on 2 processes,
# the same checks and tolerances) with Coulomb friction mu_w 0.4 on the
# cylinder and the end wall (makeDrumCase --wall-friction 0.4): the
# stick-slip state of every face depends on the cells' velocities and the
# wall pressure only, so the decomposition must not change the result.
export MAKE_OPTIONS="--wall-friction 0.4"
exec bash "$RGIF_TESTS/drumCase/parallelVsSerial.sh"
