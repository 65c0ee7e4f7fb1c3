# Rotating-drum case generator (bin/makeDrumCase): input validation, meshes
# and exact initial fill, the quiescent drum with the packaged interFoam, and
# the first avalanche's independence of the step with viscosityTolerance
rgif_test(drumCase.validation validation.sh TIMEOUT 120 LABELS drum quick)
rgif_test(drumCase.thesisPreset thesisPreset.sh TIMEOUT 120 LABELS drum quick)
rgif_test(drumCase.tutorialsCurrent tutorialsCurrent.sh TIMEOUT 120 LABELS drum quick tutorials)
rgif_test(drumCase.meshFill meshFill.sh TIMEOUT 300 LABELS drum quick)
rgif_test(drumCase.quiescent quiescent.sh TIMEOUT 300 LABELS drum quick)
rgif_test(drumCase.solverAtRest solverAtRest.sh TIMEOUT 300 LABELS drum quick solver)
rgif_test(drumCase.snappyMesh snappyMesh.sh TIMEOUT 300 LABELS drum quick)
rgif_test(drumCase.parallelVsSerial parallelVsSerial.sh TIMEOUT 900 LABELS drum parallel solver PROCESSORS 2)
rgif_test(drumCase.anyFill anyFill.sh TIMEOUT 1200 LABELS drum solver verification)
rgif_test(drumCase.restCutCells restCutCells.sh TIMEOUT 1200 LABELS drum solver verification)
rgif_test(drumCase.firstAvalancheStep firstAvalancheStep.sh TIMEOUT 900 LABELS drum solver verification)
