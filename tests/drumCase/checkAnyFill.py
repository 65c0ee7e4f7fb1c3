"""Checks of a rotating 2D drum at time T (tests/drumCase/anyFill.sh).

    checkAnyFill.py CASE TIME DX RHO_AIR G D

Prints, one per line, "name value":
  pNegDeep   grain cells (alpha > 0.5) more than two cells below the free
             surface (their centre farther than 2 DX from every cell centre
             with alpha < 0.5) whose p <= 0
  deepCells  how many such deep grain cells there are
  pSurfAir   mean |p| over the air cells (alpha < 0.01) next to the surface
             (within 1.5 DX of a cell with alpha > 0.5)
  pSurfAirMax  the largest |p| there
  pSurfTol   rho_air g D, the tolerance of pSurfAir
  ratio      max lab-frame air speed (alpha < 0.5) / max grain speed
  ratioFar   the same over the air farther than 3.5 DX from every grain
             cell: the air body, without the 2-3 cells next to the surface
             where the top of the grains' own velocity profile lies in the
             diffuse interface (doc/pressureReference.md)
Cell centres come from postProcess -func writeCellCentres (written first).
"""
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["RGIF_PROJECT_DIR"], "python"))
from foamFields import read_internal_field  # noqa: E402

case, time = sys.argv[1], sys.argv[2]
dx, rho_air, g, D = (float(v) for v in sys.argv[3:7])

if not os.path.exists(os.path.join(case, time, "C")):
    subprocess.run(["postProcess", "-case", case, "-func", "writeCellCentres",
                    "-time", time], check=True, capture_output=True)


def field(name, n=None):
    return read_internal_field(os.path.join(case, time, name), n)


C = field("C")[:, :2]
n = len(C)
alpha = field("alpha.grains", n)
p = field("p", n)
U = field("U_lab", n)

grains = alpha > 0.5
notGrains = ~grains


def nearest(points, targets):
    """Distance from each of points to the nearest of targets."""
    out = np.empty(len(points))
    for k in range(0, len(points), 256):
        d = points[k:k + 256, None, :] - targets[None, :, :]
        out[k:k + 256] = np.sqrt((d**2).sum(axis=2)).min(axis=1)
    return out


depth = nearest(C[grains], C[notGrains])
deep = np.where(grains)[0][depth > 2*dx]
print("pNegDeep %d" % np.count_nonzero(p[deep] <= 0))
print("deepCells %d" % len(deep))

air = alpha < 0.01
near = nearest(C[air], C[grains])
surfAir = np.where(air)[0][near < 1.5*dx]
pAbs = np.abs(p[surfAir]) if len(surfAir) else np.array([np.nan])
print("pSurfAir %.6g" % pAbs.mean())
print("pSurfAirMax %.6g" % pAbs.max())
print("pSurfTol %.6g" % (rho_air*g*D))
speed = np.linalg.norm(U, axis=1)
print("ratio %.6g" % (speed[notGrains].max()/speed[grains].max()))
far = nearest(C[notGrains], C[grains]) > 3.5*dx
print("ratioFar %.6g" % (speed[notGrains][far].max()/speed[grains].max()))
