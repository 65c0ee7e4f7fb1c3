#!/bin/bash
#------------------------------------------------------------------------------
# etc/install's options, without installing anything: --help lists them
# (--paraview among them), an unknown option fails naming it, and
# --list-packages prints the Debian packages a run would require: paraview
# only with --paraview (or -paraview), the rest the same with or without it.
#------------------------------------------------------------------------------
. "$RGIF_TESTS/testFunctions"

install="$RGIF_PROJECT_DIR/etc/install"

"$install" --help > help.txt || fail "etc/install --help failed"
for opt in --force --paraview --list-packages --help
do
    grep -q -- "$opt" help.txt || fail "etc/install --help does not list $opt"
done
echo "ok: --help lists --force, --paraview, --list-packages, --help"

if "$install" --no-such-option > unknown.txt 2>&1
then
    fail "etc/install accepted an unknown option"
fi
grep -q "unknown option '--no-such-option'" unknown.txt \
    || fail "the unknown option's message does not name it: $(cat unknown.txt)"
echo "ok: an unknown option fails: $(cat unknown.txt)"

"$install" --list-packages > plain.txt || fail "--list-packages failed"
"$install" --paraview --list-packages > withParaview.txt \
    || fail "--paraview --list-packages failed"
"$install" -list-packages -paraview > singleDash.txt \
    || fail "-list-packages -paraview failed"
grep -qx openfoam plain.txt || fail "--list-packages does not list openfoam"
grep -qx python3-matplotlib plain.txt \
    || fail "--list-packages does not list python3-matplotlib"
if grep -qx paraview plain.txt
then
    fail "paraview is required without --paraview"
fi
grep -qx paraview withParaview.txt || fail "--paraview does not add paraview"
cmp -s withParaview.txt singleDash.txt \
    || fail "-paraview and --paraview give different package lists"
diff <(grep -vx paraview withParaview.txt) plain.txt > /dev/null \
    || fail "--paraview changes the other packages"
echo "ok: $(wc -l < plain.txt) packages; --paraview adds paraview, nothing else"
