#!/bin/bash
# coulombFriction input validation: a negative, missing or unreadable
# friction, both mu_w and wallFrictionAngle, and angles outside [0, 90)
# stop the solver with a FOAM FATAL IO ERROR that names the keyword, the
# field file (0/U) and the allowed range. A valid entry in the same case
# is read (control). And a solver without the fields the condition needs
# (icoFoam has no nu field) stops at its first step with an error naming
# them.
. "$RGIF_TESTS/testFunctions"
. "$RGIF_TESTS/src/granularBoundaryConditions/couetteCase"

v="value uniform (0 0 0);"

# name | bottom patch entries | keyword the message must name | the
# allowed range (or choice) it must state
mu="mu_w >= 0"
angle="0 <= wallFrictionAngle < 90"
cases=(
    "negative|type coulombFriction; mu_w -0.1; $v|mu_w|$mu"
    "missing|type coulombFriction; $v|mu_w|give exactly one"
    "word|type coulombFriction; mu_w rough; $v|mu_w|$mu"
    "twoValues|type coulombFriction; mu_w 0.3 0.4; $v|mu_w|$mu"
    "angle90|type coulombFriction; wallFrictionAngle 90; $v|wallFrictionAngle|$angle"
    "angleNegative|type coulombFriction; wallFrictionAngle -5; $v|wallFrictionAngle|$angle"
    "both|type coulombFriction; mu_w 0.3; wallFrictionAngle 17; $v|mu_w and wallFrictionAngle|give exactly one"
)

makeCouetteCase base 4 1 "type coulombFriction; wallFrictionAngle 17; $v"
runLogged base/log.blockMesh blockMesh -case base
# the control is read (endTime 0: icoFoam constructs U and stops; it has no
# nu field, which the condition needs in a time step)
foamDictionary -entry endTime -set 0 base/system/controlDict > /dev/null
runLogged base/log.icoFoam icoFoam -case base
echo "ok: control case with wallFrictionAngle 17 is read"

expectBadBottoms base "${cases[@]}"

# A solver without p and nu fields: an error at the first time step
rm -rf nofields && cp -r base nofields && rm -f nofields/log.icoFoam
foamDictionary -entry endTime -set 10 nofields/system/controlDict > /dev/null
if icoFoam -case nofields > nofields/log.icoFoam 2>&1
then
    fail "nofields: icoFoam ran without a nu field"
fi
grep -q "needs the pressure field 'p' and the kinematic viscosity field 'nu'" \
    nofields/log.icoFoam || { tail -20 nofields/log.icoFoam; fail "nofields: no message naming p and nu"; }
echo "ok: icoFoam (no nu field) stops at its first step naming p and nu"
