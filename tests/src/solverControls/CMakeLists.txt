# libsolverControls: unit tests of the solver's start-up checks, fault
# guard, progress line, coupling limit and outer-loop control
# (Test-<class> programs, built by tests/Allwmake)
rgif_test(solverControls.unit unit.sh TIMEOUT 120 LABELS solverControls quick)
rgif_test(solverControls.startTime startTime.sh TIMEOUT 120 LABELS solverControls quick)
