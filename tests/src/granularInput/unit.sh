#!/bin/bash
# Unit test of libgranularInput (Test-granularInput, see its header): every
# reader with good values (plain and dimensioned numbers, defaults, range
# ends, the word inf) and every FatalIOError path, whose message must name
# the keyword, the dictionary and the allowed range.
. "$RGIF_TESTS/testFunctions"

command -v Test-granularInput > /dev/null \
    || fail "Test-granularInput is not built (tests/Allwmake builds tests/*/Test-*)"

if Test-granularInput > log.Test-granularInput 2>&1
then
    grep -E "^(ok|FAILED)|checks passed" log.Test-granularInput
else
    grep -E "^(ok|FAILED)|checks passed" log.Test-granularInput || true
    tail -n 30 log.Test-granularInput
    fail "Test-granularInput failed (log: $PWD/log.Test-granularInput)"
fi
grep -q "^End" log.Test-granularInput || fail "Test-granularInput did not finish"
! grep -q "^FAILED" log.Test-granularInput || fail "a check failed"
# fatalErrorTrap (header-only): throwing inside, states restored, also when
# an exception leaves the scope
command -v Test-fatalErrorTrap > /dev/null \
    || fail "Test-fatalErrorTrap is not built (tests/Allwmake builds tests/*/Test-*)"
Test-fatalErrorTrap > log.Test-fatalErrorTrap 2>&1 || true
grep -E "^(ok|FAILED)|checks passed" log.Test-fatalErrorTrap || true
grep -q "^End" log.Test-fatalErrorTrap || fail "Test-fatalErrorTrap did not finish"
! grep -q "^FAILED" log.Test-fatalErrorTrap || fail "a check of Test-fatalErrorTrap failed"
echo "granularInput unit tests: passed"
