# Reliability: bad input stops before the first time step and
# changes nothing; restarts (serial, after SIGKILL, from processor
# directories) continue the same run; an incomplete time directory is
# refused; a numerical blow-up stops with a message and writes no bad time
rgif_test(reliability.badInput badInput.sh TIMEOUT 400 LABELS reliability quick)
rgif_test(reliability.restart restart.sh TIMEOUT 180 LABELS reliability quick)
rgif_test(reliability.interrupted interrupted.sh TIMEOUT 240 LABELS reliability quick)
rgif_test(reliability.parallelRoundTrip parallelRoundTrip.sh TIMEOUT 300 LABELS reliability parallel PROCESSORS 2)
rgif_test(reliability.numericalFault numericalFault.sh TIMEOUT 180 LABELS reliability quick)
