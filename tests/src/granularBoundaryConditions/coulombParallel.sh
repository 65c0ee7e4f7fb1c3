#!/bin/bash
# coulombFriction in parallel: the drum of tests/drumCase/parallelVsSerial.sh
# (15 rpm half drum, 24 cells across, serial against metis on 2 processes,
# its checks) with Coulomb friction mu_w 0.2 < mu_s on the cylinder and the
# end wall (makeDrumCase --wall-friction 0.2: the walls slide, so their
# stress matters everywhere), and tighter bounds on the window means:
# theta_centre within 0.15 deg and u_mid_centre within 0.5 % of the serial
# run (measured 0.046 deg and 0.10 %). For scale, serially: a p_rgh
# tolerance of 1e-11 instead of 1e-10 moved theta by 0.003 deg and u_mid
# by < 1e-4 (pointwise U in the grains by 2.6 %: the stick-slip switch
# amplifies solver-level differences locally, so fields are not compared),
# and mu_w 0.21 instead of 0.2 moved them by 0.47 deg and 1.1 %. (A
# friction 5 % higher on the second processor passed parallelVsSerial's
# own checks with mu_w 0.4, whose walls mostly stick.)
export MAKE_OPTIONS="--wall-friction 0.2"
. "$RGIF_TESTS/drumCase/parallelVsSerial.sh"

checkLess "window mean theta_centre parallel - serial (deg), Coulomb walls" \
    "$(awk -v a="$th_p" -v b="$th_s" 'BEGIN { print a - b }')" 0.15
checkLess "window mean u_mid_centre parallel / serial - 1, Coulomb walls" \
    "$(awk -v a="$u_p" -v b="$u_s" 'BEGIN { print a / b - 1 }')" 0.005
