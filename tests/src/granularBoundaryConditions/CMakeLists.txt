# Wall slip boundary conditions (src/granularBoundaryConditions)
rgif_test(boundaryConditions.navierSlipCouette couette.sh
    TIMEOUT 300 LABELS bc quick)
rgif_test(boundaryConditions.navierSlipBadInput badInput.sh
    TIMEOUT 120 LABELS bc quick)
rgif_test(boundaryConditions.navierSlipUnit unit.sh
    TIMEOUT 120 LABELS bc quick)
rgif_test(boundaryConditions.coulombBadInput coulombBadInput.sh
    TIMEOUT 120 LABELS bc quick)
rgif_test(boundaryConditions.coulombIncline coulombIncline.sh
    TIMEOUT 1200 LABELS bc verification)
rgif_test(boundaryConditions.coulombParallel coulombParallel.sh
    TIMEOUT 900 LABELS bc drum parallel PROCESSORS 2)
rgif_test(boundaryConditions.coulombSideWalls coulombSideWalls.sh
    TIMEOUT 900 LABELS bc verification)
