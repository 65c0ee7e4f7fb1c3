# librotatingFrame: the frame algebra and its fields on a small mesh (unit
# tests, Test-rotatingFrame)
rgif_test(solver.frameUnit frameUnit.sh TIMEOUT 120 LABELS solver quick)
