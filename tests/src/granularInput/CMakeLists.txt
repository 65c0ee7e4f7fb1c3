# The validated-entry reader (libgranularInput): every function, its good
# values and each FatalIOError path; the fatalErrorTrap scope
rgif_test(granularInput.unit unit.sh TIMEOUT 60 LABELS input quick)
