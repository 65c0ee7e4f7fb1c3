# Inclined plane: the mu(I) rheology and the solver's periodic body-force
# split against the exact Bagnold profile (doc/theory.md section 7)
rgif_test(inclinedPlane.bagnold bagnold.sh TIMEOUT 1500 LABELS rheology solver verification)
rgif_test(inclinedPlane.consistentCoupling consistentCoupling.sh TIMEOUT 600 LABELS rheology solver verification)
rgif_test(inclinedPlane.convergenceQuick convergenceQuick.sh TIMEOUT 900 LABELS rheology verification)
