#!/bin/bash
#------------------------------------------------------------------------------
# The main job's options, checked before anything is installed, built or
# run: --help lists --quick and exits 0; an unknown option, two tutorials
# and a tutorial that does not exist fail with a message.
#------------------------------------------------------------------------------
. "$RGIF_TESTS/testFunctions"

allrun="$RGIF_PROJECT_DIR/Allrun"

"$allrun" --help > help.txt || fail "./Allrun --help failed"
grep -q -- "--quick" help.txt || fail "./Allrun --help does not list --quick"
grep -q "rotatingDrumQuick" help.txt \
    || fail "./Allrun --help does not name the quick tutorial"
"$allrun" -h | cmp -s - help.txt || fail "./Allrun -h differs from --help"
echo "ok: --help (and -h) lists --quick and rotatingDrumQuick"

expectFailure()
{
    local what="$1" pattern="$2"
    shift 2
    if "$allrun" "$@" > out.txt 2>&1
    then
        fail "./Allrun $* succeeded ($what)"
    fi
    grep -q -- "$pattern" out.txt \
        || fail "./Allrun $*: no message '$pattern': $(cat out.txt)"
    grep -q "etc/install" out.txt \
        && fail "./Allrun $* ran etc/install before refusing"
    echo "ok: $what: $(cat out.txt)"
}
expectFailure "an unknown option" "unknown option '--no-such-option'" \
    --no-such-option
expectFailure "two tutorials" "one tutorial at a time" \
    --quick rotatingGranularInterFoam/inclinedPlane
expectFailure "no such tutorial" "no tutorial 'noSolver/noCase'" \
    noSolver/noCase
