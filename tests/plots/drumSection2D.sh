#!/bin/bash
#------------------------------------------------------------------------------
# drumSection.png of a tiny 2D drum (20 cells across, 0.1 s at 5 rpm):
# makeDrumCase (mesh, exact fill), the solver, plotDrumObservables. The
# picture must exist among the plots, be more than a few kB, have one panel
# and many colours (grains coloured by |U_lab|), with grains and air in
# about equal shares (half fill). Without U_lab or alpha.grains in the last
# time directory the picture must fail with a message naming the field,
# after the other plots, and leave no stale drumSection.png.
#------------------------------------------------------------------------------
. "$RGIF_TESTS/testFunctions"

runLogged log.makeDrumCase makeDrumCase --2d --n-across 20 --end-time 0.1 \
    --write-interval 0.1 case
cd case
runLogged log.rotatingGranularInterFoam rotatingGranularInterFoam
[ -f 0.1/U_lab ] || fail "the solver wrote no 0.1/U_lab"
runLogged log.plotDrumObservables plotDrumObservables
cat log.plotDrumObservables
plots=postProcessing/drumObservables/plots
grep -q "single layer (2D): 256 cells" log.plotDrumObservables \
    || fail "the picture's section is not the single layer of 256 cells"
python3 "$RGIF_TESTS/plots/checkSectionImage.py" \
    "$plots/drumSection.png" --panels 1 \
    || fail "drumSection.png of the 2D drum is wrong"

# Missing fields: a clear failure
mv 0.1/U_lab U_lab.saved
if plotDrumObservables > log.noUlab 2>&1
then
    fail "plotDrumObservables succeeded without 0.1/U_lab"
fi
cat log.noUlab
grep -q "ERROR: drumSection.png not written: no U_lab .* in .*/0.1" log.noUlab \
    || fail "the failure without U_lab does not name the field and the time"
[ -s "$plots/history.png" ] || fail "no history.png after the failed picture"
[ ! -e "$plots/drumSection.png" ] || fail "a stale drumSection.png is left"
echo "ok: without U_lab: a message naming U_lab and 0.1, no picture"
runLogged log.noSection plotDrumObservables -no-section
echo "ok: -no-section skips the picture"
mv U_lab.saved 0.1/U_lab

mv 0.1/alpha.grains alpha.saved
if plotDrumSection -out noAlpha.png > log.noAlpha 2>&1
then
    fail "plotDrumSection succeeded without 0.1/alpha.grains"
fi
cat log.noAlpha
grep -q "plotDrumSection: ERROR: no alpha.grains .* in .*/0.1" log.noAlpha \
    || fail "the failure without alpha.grains does not name the field"
[ ! -e noAlpha.png ] || fail "plotDrumSection wrote a picture without alpha"
echo "ok: without alpha.grains: a message naming alpha.grains, no picture"
