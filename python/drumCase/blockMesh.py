"""blockMesh dictionaries of the drum: the O-grid cross-section and the
Cartesian box of the staircase drum.

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.

- block_mesh_dict(...): the text of a blockMeshDict for an O-grid drum
  cross-section (an inner block, square or with curved edges, and four
  outer blocks with arcs on the cylindrical wall; no cell touches the axis
  singularly), extruded along z (the drum axis): 2D (one cell, empty
  front and back), half width (symmetry plane z = 0, end wall z = W/2) or
  full width (end walls at z = -W/2 and W/2).
- cartesian_block_mesh_dict(...), topo_set_dict(...): the box and the
  cellSet that cut the staircase drum (makeDrumCase --mesh cartesian).
"""
import math

from .formats import exact, vertices


def o_grid_counts(n_across, inner_ratio, centre=None):
    """Cells per inner-block side (nInner) and radially (nRadial) so that
    nInner + 2 nRadial = n_across (cells across the diameter), the inner
    block taking its share (inner half-side a = inner_ratio R / sqrt 2 ...
    measured along the x axis: 2a of 2R).

    centre "faces": nInner even, a line of cell faces through the axis
    along x (the O-grid is symmetric about y = 0); "cells": nInner odd, a
    row of cells centred on y = 0, whose polyDualMesh then has its faces
    there. A half fill's flat surface y = 0 then lies on faces, where a
    drum at rest stays exactly at rest (tests/applications/rotatingGranularInterFoam/quiescentDrum).
    None: the nearest count."""
    a_over_r = inner_ratio / math.sqrt(2.0)
    x = n_across * a_over_r
    n_inner = max(2, int(round(x)))
    if centre in ("faces", "cells"):
        want_odd = centre == "cells"
        if (n_inner % 2 == 1) != want_odd:
            # the nearest count of the wanted parity
            n_inner = n_inner + 1 if x >= n_inner else max(
                3 if want_odd else 2, n_inner - 1)
    elif centre is not None:
        raise ValueError("centre must be faces, cells or None")
    n_radial = max(1, int(round((n_across - n_inner) / 2.0)))
    return n_inner, n_radial


def _z_blocks(W, layout, nz, end_wall_grading, centre_grading):
    """z range, cell count and blockMesh z grading of the drum layouts:
    2d: one cell over [0, W/2]; half: [0, W/2], graded towards the centre
    plane (first half) and the end wall (second half); full: [-W/2, W/2],
    graded towards both end walls."""
    if layout == "2d":
        return 0.0, 0.5 * W, 1, "1"
    if layout == "half":
        return 0.0, 0.5 * W, nz, "((0.5 0.5 %s) (0.5 0.5 %s))" % (
            exact(centre_grading), exact(1.0 / end_wall_grading))
    return -0.5 * W, 0.5 * W, nz, "((0.5 0.5 %s) (0.5 0.5 %s))" % (
        exact(end_wall_grading), exact(1.0 / end_wall_grading))


def block_mesh_dict(
    R, W, n_across=40, inner_ratio=0.5, inner_curvature=0.0,
    radial_grading=1.0, layout="half", nz=10, end_wall_grading=1.0,
    centre_grading=1.0, header="", split_front_back=False, centre=None
):
    """Text of a blockMeshDict.

    centre          "faces", "cells" or None: see o_grid_counts

    R               drum radius (m)
    W               drum width (m); 2D: the single cell layer is W/2 thick
    n_across        cells across the diameter (along the x axis)
    inner_ratio     radius of the inner-block corners / R (0 < . < 1)
    inner_curvature 0: straight inner edges (a square), 1: the inner edges
                    are arcs of the circle through the corners; in between
                    the arc midpoint moves linearly
    radial_grading  size of the cell at the inner block / size at the wall
    layout          "2d"   : z in [0, W/2], one cell, frontAndBack empty
                    "half" : z in [0, W/2], centrePlane (symmetry) at z = 0,
                             endWall at z = W/2
                    "full" : z in [-W/2, W/2], endWall at both ends
    nz              cells along z (3D)
    end_wall_grading size of the middle cell / size of the end-wall cell
    centre_grading  size of the middle cell / size of the centre-plane cell
                    (half layout only)
    split_front_back 2d: separate empty patches front (z = 0) and back
                    (for the polyhedral 2D mesh, re-extruded from front)
    """
    if layout not in ("2d", "half", "full"):
        raise ValueError("layout must be 2d, half or full")
    rc = inner_ratio * R                   # corner radius of the inner block
    a = rc / math.sqrt(2.0)                # its half-side
    b = a + inner_curvature * (rc - a)     # midpoint of an inner edge
    n_inner, n_radial = o_grid_counts(n_across, inner_ratio, centre)

    z0, z1, nz, zgrading = _z_blocks(W, layout, nz, end_wall_grading,
                                     centre_grading)

    angles = [225.0, 315.0, 45.0, 135.0]
    inner = [(rc * math.cos(math.radians(t)), rc * math.sin(math.radians(t)))
             for t in angles]
    outer = [(R * math.cos(math.radians(t)), R * math.sin(math.radians(t)))
             for t in angles]
    pts2 = inner + outer                    # 0-3 inner, 4-7 wall

    lines = [header] if header else []
    lines.append("// O-grid drum cross-section: R = %s m, W = %s m, layout %s"
                 % (exact(R), exact(W), layout))
    lines.append("// inner block %d x %d cells (corner radius %s R, edge "
                 "curvature %s), %d cells radially (grading %s), %d along z"
                 % (n_inner, n_inner, exact(inner_ratio),
                    exact(inner_curvature), n_radial, exact(radial_grading), nz))
    lines.append("")
    lines += vertices(pts2, (z0, z1))

    g = exact(radial_grading)   # outer blocks: local y runs from wall inwards
    lines.append("blocks")
    lines.append("(")
    lines.append("    hex (0 1 2 3 8 9 10 11) (%d %d %d) "
                 "simpleGrading (1 1 %s)" % (n_inner, n_inner, nz, zgrading))
    for (o0, o1, i1, i0) in ((4, 5, 1, 0), (5, 6, 2, 1), (6, 7, 3, 2),
                             (7, 4, 0, 3)):
        lines.append("    hex (%d %d %d %d %d %d %d %d) (%d %d %d) "
                     "simpleGrading (1 %s %s)"
                     % (o0, o1, i1, i0, o0 + 8, o1 + 8, i1 + 8, i0 + 8,
                        n_inner, n_radial, nz, g, zgrading))
    lines.append(");")
    lines.append("")

    lines.append("edges")
    lines.append("(")
    mids_wall = [(0.0, -R), (R, 0.0), (0.0, R), (-R, 0.0)]
    mids_inner = [(0.0, -b), (b, 0.0), (0.0, b), (-b, 0.0)]
    for k, z in enumerate((z0, z1)):
        off = 8 * k
        for j in range(4):
            p, q = 4 + j, 4 + (j + 1) % 4
            mx, my = mids_wall[j]
            lines.append("    arc %d %d (%s %s %s)" % (p + off, q + off,
                         exact(mx), exact(my), exact(z)))
        if inner_curvature > 0:
            for j in range(4):
                p, q = j, (j + 1) % 4
                mx, my = mids_inner[j]
                lines.append("    arc %d %d (%s %s %s)" % (p + off, q + off,
                             exact(mx), exact(my), exact(z)))
    lines.append(");")
    lines.append("")

    bottom = ["(0 3 2 1)", "(4 0 1 5)", "(5 1 2 6)", "(6 2 3 7)", "(7 3 0 4)"]
    top = ["(8 9 10 11)", "(12 13 9 8)", "(13 14 10 9)", "(14 15 11 10)",
           "(15 12 8 11)"]
    wall = ["(4 5 13 12)", "(5 6 14 13)", "(6 7 15 14)", "(7 4 12 15)"]

    def patch(name, ptype, faces, extra=""):
        out = ["    %s" % name, "    {", "        type %s;" % ptype]
        if extra:
            out.append("        %s" % extra)
        out.append("        faces")
        out.append("        (")
        out.extend("            %s" % f for f in faces)
        out.append("        );")
        out.append("    }")
        return out

    lines.append("boundary")
    lines.append("(")
    lines.extend(patch("wall", "wall", wall))
    if layout == "2d" and split_front_back:
        lines.extend(patch("front", "empty", bottom))
        lines.extend(patch("back", "empty", top))
    elif layout == "2d":
        lines.extend(patch("frontAndBack", "empty", bottom + top))
    elif layout == "half":
        lines.extend(patch("centrePlane", "symmetry", bottom))
        lines.extend(patch("endWall", "wall", top))
    else:
        lines.extend(patch("endWall", "wall", bottom + top))
    lines.append(");")
    lines.append("")
    lines.append("mergePatchPairs ();")
    lines.append("")
    return "\n".join(lines)


def cartesian_block_mesh_dict(
    R, W, n_across=40, layout="half", nz=10, end_wall_grading=1.0,
    centre_grading=1.0, header=""
):
    """Text of a blockMeshDict for the Cartesian box [-R, R]^2 x z-range
    (n_across^2 cells in the cross-section, z as block_mesh_dict), whose
    cells outside the cylinder are then removed (topoSet cylinderToCell,
    subsetMesh -patch wall): a staircase drum of rectangular cells. The box
    sides and the exposed faces form the patch wall."""
    z0, z1, nz, zgrading = _z_blocks(W, layout, nz, end_wall_grading,
                                     centre_grading)
    lines = [header] if header else []
    lines.append("// Cartesian box around the drum (R = %s m, W = %s m, layout "
                 "%s): %d x %d x %d cells;" % (exact(R), exact(W), layout,
                                                n_across, n_across, nz))
    lines.append("// topoSet + subsetMesh keep the cells whose centre lies "
                 "inside the cylinder.")
    lines.append("")
    lines += vertices(((-R, -R), (R, -R), (R, R), (-R, R)), (z0, z1))
    lines.append("blocks")
    lines.append("(")
    lines.append("    hex (0 1 2 3 4 5 6 7) (%d %d %d) simpleGrading (1 1 %s)"
                 % (n_across, n_across, nz, zgrading))
    lines.append(");")
    lines.append("")
    lines.append("edges ();")
    lines.append("")
    lines.append("boundary")
    lines.append("(")
    lines.append("    wall\n    {\n        type wall;\n        faces ((0 1 5 4) "
                 "(1 2 6 5) (2 3 7 6) (3 0 4 7));\n    }")
    if layout == "2d":
        lines.append("    frontAndBack\n    {\n        type empty;\n        "
                     "faces ((0 3 2 1) (4 5 6 7));\n    }")
    elif layout == "half":
        lines.append("    centrePlane\n    {\n        type symmetry;\n        "
                     "faces ((0 3 2 1));\n    }")
        lines.append("    endWall\n    {\n        type wall;\n        "
                     "faces ((4 5 6 7));\n    }")
    else:
        lines.append("    endWall\n    {\n        type wall;\n        "
                     "faces ((0 3 2 1) (4 5 6 7));\n    }")
    lines.append(");")
    lines.append("")
    lines.append("mergePatchPairs ();")
    lines.append("")
    return "\n".join(lines)


def topo_set_dict(R, W, header=""):
    """topoSetDict: cellSet drum = cells with centres inside the cylinder."""
    return (header + "actions\n(\n    {\n        name    drum;\n"
            "        type    cellSet;\n        action  new;\n"
            "        source  cylinderToCell;\n"
            "        p1      (0 0 %s);\n        p2      (0 0 %s);\n"
            "        radius  %s;\n    }\n);\n"
            % (exact(-W), exact(W), exact(R)))


