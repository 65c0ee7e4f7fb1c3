#!/bin/bash
# The SIMPLEC coupling (PIMPLE consistent yes, the tutorial's default with 3
# correctors) on the inclined plane from rest:
#  - 80 cells across the layer: L2 error of u(y) against the loaded Bagnold
#    layer (python/bagnold.py) <= 1e-3 (measured 2.2e-4), and second order
#    from 40 cells (error ratio >= 3; measured 3.5), with 3 correctors where
#    interFoam's coupling needs 20 to 40;
#  - 40 cells: the steady profile equals interFoam's coupling with 40
#    correctors (consistent no) to 1e-5 of the surface velocity (measured
#    1e-7): SIMPLEC changes how the correctors converge, not the solution.
. "$RGIF_TESTS/testFunctions"

copyTutorial rotatingGranularInterFoam/inclinedPlane
/usr/bin/python3 - "$RGIF_PROJECT_DIR/python" case <<'PY'
import subprocess, sys
sys.path.insert(0, sys.argv[1])
import numpy as np
import bagnold
from testChecks import Checks

source = sys.argv[2]
fv = "PIMPLE/nCorrectors"
assert bagnold.foamCase.entry(source, "system/fvSolution", "PIMPLE/consistent") == "yes"

def run(name, cells, entries=()):
    bagnold.write_case(source, name, cells)
    for key, value in entries:
        subprocess.run(["foamDictionary", "-entry", key, "-set", value,
                        name + "/system/fvSolution"], check=True,
                       capture_output=True)
    latest, wall, cpu = bagnold.run_case(name)
    err = bagnold.case_error(name, latest)
    print("%s: %d cells, t = %s, CPU %.1f s, L2 %.3e" % (name, cells, latest, cpu, err["L2"]))
    return latest, err

checks = Checks()
t40, e40 = run("simplec40", 40)
t80, e80 = run("simplec80", 80)
checks.below("L2 error, 80 cells, 3 correctors", e80["L2"], 1e-3)
checks.within("L2 error ratio 40/80 cells", e40["L2"]/e80["L2"], 3.0, 5.0)

tp, ep = run("piso40", 40, [("PIMPLE/consistent", "no"), (fv, "40")])
_, u_simplec = bagnold.profile("simplec40", t40)
_, u_piso = bagnold.profile("piso40", tp)
checks.below("max |u_SIMPLEC - u_interFoam| / u_s, 40 cells",
             float(np.max(np.abs(u_simplec - u_piso)) / ep["surfaceExact"]), 1e-5)
sys.exit(checks.summary())
PY
