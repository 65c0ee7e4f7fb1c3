# Granular rheology (libgranularRheology): unit tests of the models and the
# friction laws, and input validation through the stock interFoam
rgif_test(granularRheology.unit unit.sh TIMEOUT 300 LABELS rheology quick)
rgif_test(granularRheology.badInput badInput.sh TIMEOUT 600 LABELS rheology quick)
