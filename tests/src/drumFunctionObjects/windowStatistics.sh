#!/bin/bash
# Unit tests of the drum's window statistics (class windowStatistics of
# libdrumFunctionObjects): Test-windowStatistics (built by tests/Allwmake)
# checks the time-weighted mean and std, the batch-means standard error
# and the drift test on synthetic series with known answers (a constant on
# an irregular grid, a two-level series sampled unevenly, a linear trend,
# 400 AR(1) replicates with and without a trend; see the program's header).
. "$RGIF_TESTS/testFunctions"

command -v Test-windowStatistics > /dev/null \
    || fail "Test-windowStatistics is not built (run tests/Allwmake)"

if Test-windowStatistics > log.Test-windowStatistics 2>&1
then
    grep -E "^(ok|FAILED)|checks passed" log.Test-windowStatistics
else
    cat log.Test-windowStatistics
    fail "Test-windowStatistics failed (log: $PWD/log.Test-windowStatistics)"
fi
grep -q "^End" log.Test-windowStatistics || fail "Test-windowStatistics did not finish"
