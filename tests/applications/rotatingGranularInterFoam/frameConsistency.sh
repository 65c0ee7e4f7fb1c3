#!/bin/bash
# Frame consistency: the same half-filled quasi-2D drum (O-grid, 60 cells
# across, mu(I) grains, no-slip wall, 5 rpm, flat surface at rest in the
# drum) run
#   (a) drum:  rotatingGranularInterFoam in the drum frame (walls at rest,
#              g(t), Coriolis, centrifugal potential),
#   (b) lab:   the same solver at Omega = 0 in the laboratory frame, the
#              wall moving (rotatingWallVelocity; the solver zeroes the
#              wall's round-off flux) and the fill starting in rigid
#              rotation U = w x r.
# The drumObservables of both (lab frame) averaged over t = 2 .. 4 s (the
# rolling regime after the first avalanche, which ends at about 1.9 s) must
# agree: dynamic angle within 0.5 deg, mid-surface velocity within 3 %,
# flowing-layer depth within one cell (D/60). Measured: -0.34 deg, -1.3 %,
# -3.1 mm (axis references in both); with the drum's air reference,
# -0.31 deg, -0.5 %, -3.1 mm. Broken on purpose once: g(t) turned the wrong way stops the flow
# (u_mid 0); the Coriolis force with the wrong sign moves the angle by
# 0.91 deg (fails). The centrifugal potential with the wrong sign passes:
# at 5 rpm (Fr = 0.007) it is too weak to show here; solver.rigidRotation
# (60 rpm, the pressure of the hydrostatic-centrifugal balance) catches it.
# Later the two drift apart: run on to 6 s, the lab frame's surface
# velocity falls from 0.71 to 0.61 m/s (1 s means) while the drum frame's
# stays at 0.71 .. 0.79 m/s, the angles still agree (23.2 .. 24.3 deg);
# the cause, in the lab run that carries the bed through the mesh, is not
# identified yet (doc/knownLimits.md).
. "$RGIF_TESTS/testFunctions"

n=60
T=4
T0=2
omega=0.5235987756          # 5 rpm
# The thesis' air (1.48e-5 m2/s) in both runs: the lab run's moving wall
# drags the air under the bed, and the standard preset's viscous air
# (1e-2) makes that drag load the bed (lab u_mid 0.571 against the drum
# frame's 0.663 m/s, -14 %); the comparison is of the frames, not of the air
# Both frames at the same steps (maxDeltaT 1e-3 s binds in both): with a
# cap of 4e-3 s the lab frame's faster flow makes its Courant limit bind
# first, and the first avalanche, which is first order in the step
# (doc/pressureVelocityCoupling.md), moved theta by 1.3 deg between frames
common="--2d --n-across $n --beta 1 --max-delta-t 1e-3 --end-time $T --write-interval $T \
--observe-interval 5 --buoyancy-sngrad corrected --nu-air 1.48e-5"

runLogged log.make.drum makeDrumCase $common --rpm 5 drum
# The lab run keeps the pressure reference on the axis (referenceCell): its
# moving wall drags the air under the bed (an artefact of the lab frame, see
# above), and the air reference (pressureReference atmosphere, the drum
# run's) would carry that air's dynamic pressure into the bed: lab u_mid
# 0.636 instead of 0.671 m/s (-5 %); at half fill in the lab frame the
# surface passes through the axis, where referenceCell is exact.
# At Omega = 0 makeDrumCase writes the settings of a drum at rest
# (buoyancyPotential cutLevel, the uncorrected viscous laplacian); the lab
# run rotates its wall, so it takes the rotating drum's (the drum run's)
runLogged log.make.lab makeDrumCase $common --rpm 0 --pressure-reference referenceCell \
    --buoyancy-potential faceCentre --viscous-laplacian corrected lab
runLogged log.writeCellCentres postProcess -case lab -func writeCellCentres -time 0
runLogged log.labFrameInitialU python3 "$RGIF_TESTS/applications/rotatingGranularInterFoam/frameConsistency/labFrameInitialU.py" lab "$omega"
rm -f lab/0/C
grep -q "rotatingWallVelocity" lab/0/U || fail "lab: the wall does not move"

for c in drum lab
do
    (cd "$c" && rotatingGranularInterFoam > log.rotatingGranularInterFoam 2>&1) \
        || { tail -20 "$c/log.rotatingGranularInterFoam"; fail "$c: the solver failed"; }
    grep -q "^End" "$c/log.rotatingGranularInterFoam" || fail "$c: the solver did not finish"
done

# Window means of theta, h, u_mid at the centre (2D: centre = wall)
mean()
{
    awk -v t0="$T0" '!/^#/ && NF && $1 >= t0 { th += $2; h += $4; u += $6; n++ }
        END { if (!n) exit 1; printf "%.6g %.6g %.6g %d\n", th/n, h/n, u/n, n }' \
        "$1/postProcessing/drumObservables/0/drumObservables.dat"
}
read -r thD hD uD nD < <(mean drum) || fail "drum: no observables after t = $T0"
read -r thL hL uL nL < <(mean lab) || fail "lab: no observables after t = $T0"
echo "drum frame: theta $thD deg, h $hD m, u_mid $uD m/s ($nD samples, t = $T0 .. $T s)"
echo "lab frame:  theta $thL deg, h $hL m, u_mid $uL m/s ($nL samples)"
checkRange "drum: mean mid-surface velocity (m/s), the drum flows" "$uD" 0.1 5

dTheta=$(awk -v a="$thD" -v b="$thL" 'BEGIN { printf "%.6g", a - b }')
dU=$(awk -v a="$uD" -v b="$uL" 'BEGIN { printf "%.6g", (a - b)/b }')
dH=$(awk -v a="$hD" -v b="$hL" 'BEGIN { printf "%.6g", a - b }')
cell=$(awk -v n="$n" 'BEGIN { printf "%.6g", 0.5/n }')
checkLess "dynamic angle, drum - lab (deg)" "$dTheta" 0.5
checkLess "mid-surface velocity, (drum - lab)/lab" "$dU" 0.03
checkLess "flowing-layer depth, drum - lab (m; one cell = $cell m)" "$dH" "$cell"
echo "frame consistency: passed"
