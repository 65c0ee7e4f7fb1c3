#!/bin/bash
#------------------------------------------------------------------------------
# drumObservables: the dynamic angle of a sharp flat surface (alpha going
# from 0 to 1 across 10 mm, two cells, as MULES keeps a VoF surface) at
# 25 deg and at 37.5 deg must be measured within 0.1 deg: here the crossing
# points are not exact (alpha is clipped, not linear, between some pairs of
# cell centres); the least-squares fit over the central 60% of the chord
# averages the errors. (Measured when written: 0.008 and 0.05 deg; a surface
# sharper than one cell, 4 mm, gives up to 0.7 deg.)
# Then a drop of grains in the air above the middle of the surface (radius
# 8 mm, 23 mm above it): the outlier rejection of the fit must keep the
# angle within 0.1 deg, while the fit without it (outlierDistance 1 m) must
# be off by more (so the drop does matter).
# Then an air pocket in the bed (radius 40 mm, its top 30 mm below the
# surface, inside the fitted part of the chord, as the air a moving wall
# drags under the bed): its crossings lie under the surface crossings, the
# fit leaves them out, and the angle must stay within 0.1 deg (measured
# 0.008 deg; with the crossings kept the fit is off by 18 deg).
#------------------------------------------------------------------------------
. "$RGIF_TESTS/testFunctions"

# thetaError ANGLE [makeFields options]: max |theta - ANGLE| over the
# centre, the wall, every layer and the times (also: number of rows)
thetaError()
{
    local angle="$1"
    shift
    rm -rf case
    cp -r "$RGIF_TESTS/src/drumFunctionObjects/drumCase" case
    (
        cd case
        [ -z "$OUTLIER" ] \
            || echo "outlierDistance $OUTLIER;" >> system/drumObservables
        runLogged log.blockMesh blockMesh
        mkdir -p 0
        runLogged log.cellCentres postProcess -func writeCellCentres -time 0
        python3 "$RGIF_TESTS/src/drumFunctionObjects/makeFields.py" . --angle "$angle" \
            --delta 0.01 --times 0.3,0.6 --rigid 0.9 "$@"
        runLogged log.drumObservables postProcess -func drumObservables
        python3 - "$angle" <<'PYEOF' > theta.txt
import sys
import numpy as np
h = np.loadtxt("postProcessing/drumObservables/0/drumObservables.dat",
               ndmin=2)
z = [np.loadtxt("postProcessing/drumObservables/%g/zProfile.dat" % t,
                ndmin=2)[:, 1] for t in h[:, 0]]
a = float(sys.argv[1])
err = max(np.max(np.abs(h[:, 1:3] - a)),
          max(np.max(np.abs(zz - a)) for zz in z))
print("%.6g %d" % (err, len(h)))
PYEOF
    ) || exit 1
    cat case/theta.txt
}

for angle in 25 37.5
do
    read err rows <<< "$(thetaError $angle)"
    checkRange "rows of the history ($angle deg)" "$rows" 3 3
    checkLess "max |theta - $angle deg| (centre, wall, every layer, 3 times)" \
        "$err" 0.1
done

blob="0,0.03,0.008"
read err rows <<< "$(thetaError 25 --blob $blob)"
checkLess "max |theta - 25 deg| with a drop in the air" "$err" 0.1
read err rows <<< "$(OUTLIER=1 thetaError 25 --blob $blob)"
checkRange "max |theta - 25 deg| with the drop, no outlier rejection" \
    "$err" 0.1 90

read err rows <<< "$(thetaError 25 --bubble=-0.06,-0.10,0.04)"
checkLess "max |theta - 25 deg| with an air pocket under the surface" "$err" 0.1
