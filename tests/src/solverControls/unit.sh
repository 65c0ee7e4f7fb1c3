#!/bin/bash
# Unit tests of libsolverControls on the rigidBox mesh: faultGuard
# (maxCoAbort default and range errors, a NaN or Inf in U, p_rgh, alpha1,
# the Courant number of a uniform flux against its formula and above
# maxCoAbort), progressReport (progressInterval default and range errors,
# a line at steps 3, 6, 9 and the last of 10 with interval 3, counted here
# in the log: 4 with revolutions and 1 for a static frame), and the input
# checks (phases, partialSlip beta, consistentMaxRatio, viscosityTolerance
# and the relative change of viscosityPimpleControl).
. "$RGIF_TESTS/testFunctions"
. "$RGIF_TESTS/src/solverControls/solverControlsFunctions"

makeBox box

runTestProgram log.faultGuard Test-faultGuard -case box
runTestProgram log.progressReport Test-progressReport -case box

nRev=$(grep -c '^Progress: t = .* rev), dt = ' log.progressReport || true)
nStatic=$(grep '^Progress: t = ' log.progressReport | grep -vc ' rev)' || true)
[ "$nRev" = 4 ] || fail "$nRev progress lines with revolutions, expected 4"
[ "$nStatic" = 1 ] || fail "$nStatic progress lines of a static frame, expected 1"
grep -q '^Progress: t = 0.05 (0.1 rev), dt = 0.005, Co = 0.25, alphaCo = 0.125, V(alpha.grains) = 0.05 (drift 0)' \
    log.progressReport || fail "the last progress line is not as expected"
grep -q '^Volume of alpha.grains at the start: 0.05.* m3; progress every 10 time steps' \
    log.progressReport || fail "no start-volume line"
echo "ok: 4 progress lines with revolutions, 1 for a static frame"

# Comparing a NaN traps with FOAM_SIGFPE: the NaN beta case runs without
FOAM_SIGFPE=false runTestProgram log.inputChecks Test-inputChecks -case box

echo "solverControls unit tests: passed"
