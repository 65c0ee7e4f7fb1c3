#!/bin/bash
#------------------------------------------------------------------------------
# drumObservables on synthetic fields with known answers (half drum O-grid,
# R = 0.1 m, W = 0.02 m, 4 cell layers, 10 rpm): a flat lab-frame surface at
# 25 deg, a lab velocity linear in depth with its zero at h0 = 0.02 m, seen
# from the drum turned by Omega t at t = 0.3, 0.6, 0.9, and a rigid rotation
# (drum-frame U = 0) at t = 1.2. Run with postProcess -func drumObservables
# over the time directories; checkObservables.py compares the history,
# profiles, z profiles and the summary with the exact values; the plotting
# script must then write its PNGs.
#------------------------------------------------------------------------------
. "$RGIF_TESTS/testFunctions"

cp -r "$RGIF_TESTS/src/drumFunctionObjects/drumCase" case
cd case
runLogged log.blockMesh blockMesh
mkdir -p 0
runLogged log.cellCentres postProcess -func writeCellCentres -time 0
python3 "$RGIF_TESTS/src/drumFunctionObjects/makeFields.py" . --angle 25
runLogged log.drumObservables postProcess -func drumObservables

python3 "$RGIF_TESTS/src/drumFunctionObjects/checkObservables.py" . \
    || fail "drumObservables output differs from the exact values"

# The local free surface and the components of the surface velocity: the
# same drum with the surface raised by a bump of 8 mm (width 40 mm) about
# the normal line, the velocity's zero 20 mm below the raised surface, and
# constant lab components 0.05 m/s along the normal and 0.03 m/s along
# the axis. h and u_mid must be those of the local surface (h measured from
# the fitted line would be off by the bump, more than 4 mm: checked as the
# local surface lying at least 2.4 mm above the line), u_mid the tangential
# component, u_abs |u| and u_axial the axial one
mkdir ../flat && mv postProcessing expected.json 0.[0-9]* 1.2 ../flat/
python3 "$RGIF_TESTS/src/drumFunctionObjects/makeFields.py" . --angle 25 \
    --bump 0.008,0.04 --u-normal 0.05 --u-axial 0.03
runLogged log.drumObservables.bump postProcess -func drumObservables
python3 "$RGIF_TESTS/src/drumFunctionObjects/checkObservables.py" . \
    || fail "drumObservables output of the raised surface differs from the exact values"
rm -rf postProcessing expected.json 0.[0-9]* 1.2
mv ../flat/* . && rmdir ../flat

# Plots of the history, surfaces and profiles (no U_lab in the synthetic
# fields: no drumSection.png, tests/plots)
runLogged log.plot python3 "$RGIF_PROJECT_DIR/bin/plotDrumObservables" . \
    -no-section
for png in history surfaces profiles
do
    [ -s "postProcessing/drumObservables/plots/$png.png" ] \
        || fail "plotDrumObservables did not write $png.png"
done
echo "ok: plots written"

# The linear fit of the linear profile at t = 0.9 returns it exactly
runLogged log.plot09 python3 "$RGIF_PROJECT_DIR/bin/plotDrumObservables" . \
    -no-section \
    -time 0.9
read uTop hLin <<< "$(python3 -c "
import json
f = json.load(open('postProcessing/drumObservables/plots/profileFits.json'))
print(f['centre']['linear']['U_top'], f['centre']['linear']['h_lin'])")"
checkLess "linear fit U_top - 0.2 m/s (t = 0.9, centre)" \
    "$(awk -v a="$uTop" 'BEGIN { print a - 0.2 }')" 1e-9
checkLess "linear fit h_lin - 0.02 m (t = 0.9, centre)" \
    "$(awk -v a="$hLin" 'BEGIN { print a - 0.02 }')" 1e-9

# postProcess -dict: the same function object from a functions dictionary
cat > system/drumDict <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object drumDict; }
functions
{
    drumFromDict
    {
        type            drumObservables;
        libs            ("libdrumFunctionObjects.so");
    }
}
DICT
runLogged log.drumDict postProcess -dict system/drumDict -time '0.3:0.6'
read rows err <<< "$(python3 -c "
import numpy as np
h = np.loadtxt('postProcessing/drumFromDict/0/drumObservables.dat', ndmin=2)
print(len(h), np.max(np.abs(h[:, 1:3] - 25)))")"
checkRange "postProcess -dict: history rows" "$rows" 2 2
checkLess "postProcess -dict: max |theta - 25 deg|" "$err" 0.1
[ -s postProcessing/drumFromDict/summary ] || fail "postProcess -dict: no summary"
