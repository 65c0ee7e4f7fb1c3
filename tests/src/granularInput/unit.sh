#!/bin/bash
# Unit test of libgranularInput (Test-granularInput, see its header): every
# reader with good values (plain and dimensioned numbers, defaults, range
# ends, the word inf) and every FatalIOError path, whose message must name
# the keyword, the dictionary and the allowed range.
. "$RGIF_TESTS/testFunctions"

runTestProgram log.Test-granularInput Test-granularInput

# fatalErrorTrap (header-only): throwing inside, states restored, also when
# an exception leaves the scope
runTestProgram log.Test-fatalErrorTrap Test-fatalErrorTrap
echo "granularInput unit tests: passed"
