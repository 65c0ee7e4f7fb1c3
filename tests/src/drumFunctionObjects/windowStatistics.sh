#!/bin/bash
# Unit tests of the drum's window statistics (class windowStatistics of
# libdrumFunctionObjects): Test-windowStatistics (built by tests/Allwmake)
# checks the time-weighted mean and std, the batch-means standard error
# and the drift test on synthetic series with known answers (a constant on
# an irregular grid, a two-level series sampled unevenly, a linear trend,
# 400 AR(1) replicates with and without a trend; see the program's header).
. "$RGIF_TESTS/testFunctions"

runTestProgram log.Test-windowStatistics Test-windowStatistics
