"""makeDrumCase --set-fill: the exact initial fill of a meshed drum case
written into 0/alpha.grains.

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.
"""
import os
import shutil

import foamCase
import foamFields

from .caseFiles import touch_foam_file
from .cellVolumes import FaceTriangles, fill_fraction_field
from .formats import fmt
from .messages import die


def read_parameters(case):
    """The entries of the case's system/drumParameters; exits with a
    message if it has none."""
    vals = foamCase.drum_parameters(case)
    if not vals:
        die("--set-fill: %s not found (not a makeDrumCase case?)"
            % os.path.join(case, "system", "drumParameters"))
    return vals


def set_fill(case, fill=None):
    """Write into the case's 0/alpha.grains (from 0.orig if missing) the
    exact volume fraction below the flat surface that holds `fill` (by
    default system/drumParameters' fill) of the meshed volume, print the
    achieved fill and return it."""
    if fill is None:
        vals = read_parameters(case)
        fill = float(vals["fill"])
    if not (0 < fill < 1):
        die("fill = %s in system/drumParameters: allowed 0 < fill < 1" % fill)
    pts, faces, own, nei = foamFields.read_poly_mesh(case)
    tri = FaceTriangles(pts, faces, own, nei)
    alpha, yf = fill_fraction_field(tri, fill)
    V = tri.volumes
    achieved = float((alpha * V).sum() / V.sum())
    path = os.path.join(case, "0", "alpha.grains")
    if not os.path.isfile(path):
        src = os.path.join(case, "0.orig", "alpha.grains")
        os.makedirs(os.path.join(case, "0"), exist_ok=True)
        shutil.copy(src, path)
    foamFields.write_scalar_internal_field(path, alpha, open(path).read())
    touch_foam_file(case)
    # the meshed (faceted) volume vs the cylinder's
    n_cut = int(((alpha > 1e-9) & (alpha < 1 - 1e-9)).sum())
    print("fill: requested %s, achieved sum(alpha V)/sum(V) = %.12f "
          "(error %.2e), surface y_fill = %.6g m, %d of %d cells cut by it, "
          "meshed volume %.8g m3" % (fmt(fill), achieved, achieved - fill,
                                     yf, n_cut, tri.n_cells, V.sum()))
    return achieved

