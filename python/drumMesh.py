"""Rotating-drum meshes and exact initial fill.

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.

- block_mesh_dict(...): the text of a blockMeshDict for an O-grid drum
  cross-section (an inner block, square or with curved edges, and four
  outer blocks with arcs on the cylindrical wall; no cell touches the axis
  singularly), extruded along z (the drum axis): 2D (one cell, empty
  front and back), half width (symmetry plane z = 0, end wall z = W/2) or
  full width (end walls at z = -W/2 and W/2).
- fill_fraction_field(...): the exact volume fraction of every cell below
  the flat surface y = y_fill, with y_fill chosen so that
  sum(alpha V) / sum(V) equals the requested fill (bisection). The volume
  of a polyhedron below a plane is computed exactly from its faces with the
  divergence theorem: V_below = sum_faces int_{face, y < y_f} (y - y_f) n_y dA
  (the cap y = y_f contributes nothing), each face split into triangles
  about the mean of its points as OpenFOAM does.
- drum_stl(...): the drum as an ASCII STL (solids wall, endWall,
  centrePlane; optional rectangular lifters on the wall), with
  snappy_background(...), surface_feature_extract_dict(),
  snappy_hex_mesh_dict(...), change_dictionary_dict(): the dictionaries of
  the snappyHexMesh variant (makeDrumCase --mesh snappy).
"""
import math
import re

import numpy as np


# ---------------------------------------------------------------------------
# blockMeshDict
# ---------------------------------------------------------------------------

def o_grid_counts(n_across, inner_ratio, centre=None):
    """Cells per inner-block side (nInner) and radially (nRadial) so that
    nInner + 2 nRadial = n_across (cells across the diameter), the inner
    block taking its share (inner half-side a = inner_ratio R / sqrt 2 ...
    measured along the x axis: 2a of 2R).

    centre "faces": nInner even, a line of cell faces through the axis
    along x (the O-grid is symmetric about y = 0); "cells": nInner odd, a
    row of cells centred on y = 0, whose polyDualMesh then has its faces
    there. A half fill's flat surface y = 0 then lies on faces, where a
    drum at rest stays exactly at rest (tests/solver/quiescentDrum).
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


def _fmt(x):
    return "%.12g" % x


def _z_blocks(W, layout, nz, end_wall_grading, centre_grading):
    """z range, cell count and blockMesh z grading of the drum layouts:
    2d: one cell over [0, W/2]; half: [0, W/2], graded towards the centre
    plane (first half) and the end wall (second half); full: [-W/2, W/2],
    graded towards both end walls."""
    if layout == "2d":
        return 0.0, 0.5 * W, 1, "1"
    if layout == "half":
        return 0.0, 0.5 * W, nz, "((0.5 0.5 %s) (0.5 0.5 %s))" % (
            _fmt(centre_grading), _fmt(1.0 / end_wall_grading))
    return -0.5 * W, 0.5 * W, nz, "((0.5 0.5 %s) (0.5 0.5 %s))" % (
        _fmt(end_wall_grading), _fmt(1.0 / end_wall_grading))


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
                 % (_fmt(R), _fmt(W), layout))
    lines.append("// inner block %d x %d cells (corner radius %s R, edge "
                 "curvature %s), %d cells radially (grading %s), %d along z"
                 % (n_inner, n_inner, _fmt(inner_ratio),
                    _fmt(inner_curvature), n_radial, _fmt(radial_grading), nz))
    lines.append("")
    lines.append("scale   1;")
    lines.append("")
    lines.append("vertices")
    lines.append("(")
    for z in (z0, z1):
        for i, (x, y) in enumerate(pts2):
            lines.append("    (%s %s %s)" % (_fmt(x), _fmt(y), _fmt(z)))
    lines.append(");")
    lines.append("")

    g = _fmt(radial_grading)   # outer blocks: local y runs from wall inwards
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
                         _fmt(mx), _fmt(my), _fmt(z)))
        if inner_curvature > 0:
            for j in range(4):
                p, q = j, (j + 1) % 4
                mx, my = mids_inner[j]
                lines.append("    arc %d %d (%s %s %s)" % (p + off, q + off,
                             _fmt(mx), _fmt(my), _fmt(z)))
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
                 "%s): %d x %d x %d cells;" % (_fmt(R), _fmt(W), layout,
                                                n_across, n_across, nz))
    lines.append("// topoSet + subsetMesh keep the cells whose centre lies "
                 "inside the cylinder.")
    lines.append("")
    lines.append("scale   1;")
    lines.append("")
    lines.append("vertices")
    lines.append("(")
    for z in (z0, z1):
        for (x, y) in ((-R, -R), (R, -R), (R, R), (-R, R)):
            lines.append("    (%s %s %s)" % (_fmt(x), _fmt(y), _fmt(z)))
    lines.append(");")
    lines.append("")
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
            % (_fmt(-W), _fmt(W), _fmt(R)))


# ---------------------------------------------------------------------------
# Exact volume below a plane y = yf
# ---------------------------------------------------------------------------

class FaceTriangles:
    """The faces of a mesh as triangles (face centre, p_i, p_i+1), the
    decomposition OpenFOAM uses for face areas, with the cell each triangle
    belongs to (owner +, neighbour - for the area sign)."""

    def __init__(self, points, faces, owner, neighbour):
        n_cells = int(max(owner.max(), neighbour.max() if len(neighbour) else -1)) + 1
        self.n_cells = n_cells
        a, b, c, cells, signs = [], [], [], [], []
        for fi, f in enumerate(faces):
            p = points[f]
            # triangles about the mean point, as OpenFOAM's face areas
            fc = p.mean(axis=0)
            q = np.roll(p, -1, axis=0)
            for k in range(len(f)):
                a.append(fc)
                b.append(p[k])
                c.append(q[k])
                cells.append(owner[fi])
                signs.append(1.0)
                if fi < len(neighbour):
                    a.append(fc)
                    b.append(p[k])
                    c.append(q[k])
                    cells.append(neighbour[fi])
                    signs.append(-1.0)
        self.a = np.array(a)
        self.b = np.array(b)
        self.c = np.array(c)
        self.cells = np.array(cells)
        self.signs = np.array(signs)
        # n_y dA of each triangle (outward for its cell)
        self.ny_area = 0.5 * np.cross(self.b - self.a, self.c - self.a)[:, 1] \
            * self.signs
        self.volumes = self.volume_below(np.inf)

    def volume_below(self, yf):
        """Volume of every cell below y = yf (exact for the triangulated
        faces). For yf = +inf the full cell volume (divergence theorem with
        F = (x, 0, 0) instead, to avoid inf)."""
        if not np.isfinite(yf):
            # V = sum int x n_x dA over the faces
            nx_area = 0.5 * np.cross(self.b - self.a, self.c - self.a)[:, 0] \
                * self.signs
            xm = (self.a[:, 0] + self.b[:, 0] + self.c[:, 0]) / 3.0
            return np.bincount(self.cells, xm * nx_area, self.n_cells)
        # Integral of (y - yf) over the part of each triangle with y < yf,
        # divided by the triangle area: piecewise-exact via clipping.
        ya = self.a[:, 1] - yf
        yb = self.b[:, 1] - yf
        yc = self.c[:, 1] - yf
        frac = _clipped_mean(ya, yb, yc)   # int_{y<yf}(y-yf) dA / A
        return np.bincount(self.cells, frac * self.ny_area, self.n_cells)

    def centres(self):
        """Centroid of every cell, exact for the triangulated faces
        (divergence theorem: C_i V = sum int x_i^2 / 2 n_i dA, with
        int f^2 dA = A/6 (fa^2 + fb^2 + fc^2 + fa fb + fb fc + fc fa) for a
        linear f on a triangle); OpenFOAM's cell centres for planar faces."""
        S = 0.5 * np.cross(self.b - self.a, self.c - self.a) \
            * self.signs[:, None]
        a, b, c = self.a, self.b, self.c
        f2 = (a * a + b * b + c * c + a * b + b * c + c * a) / 6.0
        out = np.empty((self.n_cells, 3))
        for i in range(3):
            out[:, i] = np.bincount(self.cells, 0.5 * S[:, i] * f2[:, i],
                                    self.n_cells)
        return out / self.volumes[:, None]

    def extent(self, direction, origin=(0.0, 0.0, 0.0)):
        """(smin, smax): the range of s = (x - origin) . direction over the
        points of every cell."""
        d = np.asarray(direction, float)
        o = np.asarray(origin, float)
        s = np.stack([(p - o) @ d for p in (self.a, self.b, self.c)], axis=1)
        smin = np.full(self.n_cells, np.inf)
        smax = np.full(self.n_cells, -np.inf)
        np.minimum.at(smin, self.cells, s.min(axis=1))
        np.maximum.at(smax, self.cells, s.max(axis=1))
        return smin, smax


def _clipped_mean(ya, yb, yc):
    """For triangles with vertex heights h = y - yf, the integral of
    min(h, 0) over the triangle divided by its area, exactly (h is linear).
    """
    h = np.stack([ya, yb, yc], axis=1)
    h.sort(axis=1)
    h0, h1, h2 = h[:, 0], h[:, 1], h[:, 2]
    out = np.zeros_like(h0)
    # all below: mean of h
    allb = h2 <= 0
    out[allb] = (h0[allb] + h1[allb] + h2[allb]) / 3.0
    # one vertex below (h0 < 0 <= h1): the sub-triangle h0 -> zero crossings
    one = (h0 < 0) & (h1 >= 0)
    if one.any():
        t1 = h0[one] / (h0[one] - h1[one])     # fraction along 0->1
        t2 = h0[one] / (h0[one] - h2[one])     # along 0->2
        # sub-triangle area ratio t1 t2, mean height h0/3
        out[one] = t1 * t2 * h0[one] / 3.0
    # two below (h1 < 0 < h2): the whole minus the part above, which is a
    # triangle at vertex 2 with integral of min(h,0) = 0 there; so
    # int min(h,0) = int h - int_{h>0} h
    two = (h1 < 0) & (h2 > 0)
    if two.any():
        s1 = h2[two] / (h2[two] - h0[two])
        s2 = h2[two] / (h2[two] - h1[two])
        whole = (h0[two] + h1[two] + h2[two]) / 3.0
        above = s1 * s2 * h2[two] / 3.0
        out[two] = whole - above
    return out


def fill_fraction_field(tri, fill, tol=1e-12):
    """(alpha, y_fill): alpha per cell, exact volume fraction below y_fill,
    with sum(alpha V) = fill sum(V)."""
    V = tri.volumes
    total = V.sum()
    ylo = min(tri.a[:, 1].min(), tri.b[:, 1].min())
    yhi = max(tri.a[:, 1].max(), tri.b[:, 1].max())
    target = fill * total
    for _ in range(200):
        ym = 0.5 * (ylo + yhi)
        vb = tri.volume_below(ym).sum()
        if vb < target:
            ylo = ym
        else:
            yhi = ym
        if yhi - ylo < tol * max(1.0, abs(ym)):
            break
    yf = 0.5 * (ylo + yhi)
    alpha = np.clip(tri.volume_below(yf) / V, 0.0, 1.0)
    return alpha, yf


def write_scalar_internal_field(path, values, template_text):
    """Replace 'internalField ...;' in template_text by a nonuniform list."""
    body = "internalField   nonuniform List<scalar>\n%d\n(\n%s\n)\n;" % (
        len(values), "\n".join("%.12g" % v for v in values))
    text, n = re.subn(r"internalField\s+[^;]*;", lambda m: body, template_text,
                      count=1)
    if n != 1:
        raise ValueError("no internalField entry in the template of %s" % path)
    with open(path, "w") as f:
        f.write(text)


# ---------------------------------------------------------------------------
# Drum as a surface (STL) for snappyHexMesh
# ---------------------------------------------------------------------------

def drum_section(R, n_lifters=0, lifter_height=0.0, lifter_width=0.0,
                 n_arc=144):
    """The drum cross-section (the region the grains and air fill) as a
    counter-clockwise polygon [(x, y), ...]: the circle of radius R (n_arc
    points on the full circle), minus n_lifters rectangular bars on the wall,
    equally spaced, the first centred at the bottom (angle -90 deg). A bar
    is lifter_width wide; its inner face is lifter_height inside the wall
    (measured on the bar's centre line); its sides are parallel to that line
    and meet the circle at half-width lifter_width/2."""
    if n_lifters == 0:
        return [(R * math.cos(2 * math.pi * k / n_arc - 0.5 * math.pi),
                 R * math.sin(2 * math.pi * k / n_arc - 0.5 * math.pi))
                for k in range(n_arc)]
    hw = 0.5 * lifter_width
    if not (0 < hw < R and 0 < lifter_height < R - hw):
        raise ValueError("lifters: need 0 < width/2 < R and "
                         "0 < height < R - width/2")
    yw = math.sqrt(R * R - hw * hw)          # side meets the wall (bar frame)
    half = math.asin(hw / R)                 # angular half-width at the wall
    pitch = 2 * math.pi / n_lifters
    if 2 * half >= 0.8 * pitch:
        raise ValueError("lifters: %d bars of width %g do not fit on the wall"
                         % (n_lifters, lifter_width))
    pts = []
    n_gap = max(2, int(math.ceil((pitch - 2 * half) / (2 * math.pi / n_arc))))
    for i in range(n_lifters):
        c = -0.5 * math.pi + i * pitch        # bar centre-line angle
        er, et = (math.cos(c), math.sin(c)), (-math.sin(c), math.cos(c))

        def bar(s, t):                        # bar frame (t along er)
            return (t * er[0] + s * et[0], t * er[1] + s * et[1])
        # counter-clockwise: the bar's trailing side, inner face, leading side
        pts.append(bar(-hw, yw))
        pts.append(bar(-hw, R - lifter_height))
        pts.append(bar(hw, R - lifter_height))
        pts.append(bar(hw, yw))
        # the wall arc to the next bar (end points excluded)
        a0, a1 = c + half, c + pitch - half
        for k in range(1, n_gap):
            a = a0 + (a1 - a0) * k / n_gap
            pts.append((R * math.cos(a), R * math.sin(a)))
    return pts


def triangulate_polygon(poly):
    """Triangles (index triples, counter-clockwise) of a simple
    counter-clockwise polygon, by ear clipping."""
    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    def inside(p, a, b, c):
        return (cross(a, b, p) >= 0 and cross(b, c, p) >= 0
                and cross(c, a, p) >= 0)

    idx = list(range(len(poly)))
    tris = []
    guard = 0
    while len(idx) > 3:
        n = len(idx)
        best = None
        for k in range(n):
            i0, i1, i2 = idx[k - 1], idx[k], idx[(k + 1) % n]
            a, b, c = poly[i0], poly[i1], poly[i2]
            if cross(a, b, c) <= 1e-14 * (1 + abs(a[0]) + abs(a[1])) ** 2:
                continue                      # reflex or degenerate corner
            if any(inside(poly[j], a, b, c) for j in idx
                   if j not in (i0, i1, i2)):
                continue
            # clip the fattest ear (better triangles than the first one)
            q = cross(a, b, c) / max(
                (b[0] - a[0]) ** 2 + (b[1] - a[1]) ** 2,
                (c[0] - b[0]) ** 2 + (c[1] - b[1]) ** 2,
                (a[0] - c[0]) ** 2 + (a[1] - c[1]) ** 2)
            if best is None or q > best[0]:
                best = (q, k)
        if best is None:
            raise ValueError("triangulate_polygon: not a simple "
                             "counter-clockwise polygon")
        k = best[1]
        tris.append((idx[k - 1], idx[k], idx[(k + 1) % len(idx)]))
        del idx[k]
        guard += 1
    tris.append(tuple(idx))
    return tris


def drum_stl(R, W, layout="half", n_lifters=0, lifter_height=0.0,
             lifter_width=0.0, n_arc=144):
    """ASCII STL text of the drum's surface, outward normals, one solid per
    patch: 'wall' (cylinder and lifters), 'endWall' (z = W/2, and z = -W/2
    for the full width), 'centrePlane' (half width: z = 0)."""
    if layout not in ("half", "full"):
        raise ValueError("drum_stl: layout half or full")
    poly = drum_section(R, n_lifters, lifter_height, lifter_width, n_arc)
    tris = triangulate_polygon(poly)
    z0, z1 = (0.0, 0.5 * W) if layout == "half" else (-0.5 * W, 0.5 * W)

    def facet(a, b, c):
        u = [b[i] - a[i] for i in range(3)]
        v = [c[i] - a[i] for i in range(3)]
        n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
             u[0] * v[1] - u[1] * v[0]]
        m = math.sqrt(sum(x * x for x in n)) or 1.0
        out = ["  facet normal %s %s %s" % tuple(_fmt(x / m) for x in n),
               "    outer loop"]
        out += ["      vertex %s %s %s" % tuple(_fmt(x) for x in p)
                for p in (a, b, c)]
        out += ["    endloop", "  endfacet"]
        return out

    def cap(z, up):
        out = []
        for (i, j, k) in tris:
            a, b, c = [(poly[m][0], poly[m][1], z) for m in (i, j, k)]
            out += facet(a, b, c) if up else facet(a, c, b)
        return out

    solids = []
    wall = []
    n = len(poly)
    for i in range(n):
        p, q = poly[i], poly[(i + 1) % n]
        a, b = (p[0], p[1], z0), (q[0], q[1], z0)
        c, d = (q[0], q[1], z1), (p[0], p[1], z1)
        # counter-clockwise boundary seen from +z: outward is to the right
        wall += facet(a, b, c) + facet(a, c, d)
    solids.append(("wall", wall))
    if layout == "half":
        solids.append(("endWall", cap(z1, True)))
        solids.append(("centrePlane", cap(z0, False)))
    else:
        solids.append(("endWall", cap(z1, True) + cap(z0, False)))
    text = []
    for name, facets in solids:
        text.append("solid %s" % name)
        text += facets
        text.append("endsolid %s" % name)
    return "\n".join(text) + "\n"


def snappy_background(R, W, n_across, layout="half", nz=4):
    """Background box of snappyHexMesh around the drum: cell size
    D/n_across across, and along z nz cells between the drum's end planes
    plus one outside each: the planes cut the cells next to them at a
    quarter of their thickness (never through a cell centre or on a face),
    so that castellation stops a quarter cell short of them and snapping
    moves the faces onto them. Returns (text of blockMeshDict, a point
    inside the drum for locationInMesh)."""
    z0, z1 = (0.0, 0.5 * W) if layout == "half" else (-0.5 * W, 0.5 * W)
    dz = (z1 - z0) / (nz + 0.5)
    za, zb = z0 - 0.75 * dz, z1 + 0.75 * dz
    dx = 2 * R / n_across
    nx = n_across + 2
    xa = -R - dx * 1.0 - 0.2371 * dx           # off-centre, not symmetric
    xb = xa + nx * dx
    inside = (0.1234 * dx, 0.3456 * dx, z0 + 0.5 * (z1 - z0) + 0.1357 * dz)
    lines = [
        "// Background box for snappyHexMesh (system/snappyHexMeshDict):",
        "// %d x %d x %d cells of %s x %s x %s m around the drum"
        % (nx, nx, nz + 2, _fmt(dx), _fmt(dx), _fmt(dz)),
        "",
        "scale   1;",
        "",
        "vertices",
        "(",
    ]
    for z in (za, zb):
        for (x, y) in ((xa, xa), (xb, xa), (xb, xb), (xa, xb)):
            lines.append("    (%s %s %s)" % (_fmt(x), _fmt(y), _fmt(z)))
    lines += [
        ");",
        "",
        "blocks",
        "(",
        "    hex (0 1 2 3 4 5 6 7) (%d %d %d) simpleGrading (1 1 1)"
        % (nx, nx, nz + 2),
        ");",
        "",
        "edges ();",
        "",
        "// The box's faces are all removed by snappyHexMesh; naming them",
        "// 'wall' (the drum wall's patch) leaves no empty extra patch",
        "boundary",
        "(",
        "    wall",
        "    {",
        "        type wall;",
        "        faces",
        "        (",
        "            (0 3 2 1)",
        "            (4 5 6 7)",
        "            (0 1 5 4)",
        "            (1 2 6 5)",
        "            (2 3 7 6)",
        "            (3 0 4 7)",
        "        );",
        "    }",
        ");",
        "",
        "mergePatchPairs ();",
        "",
    ]
    return "\n".join(lines), inside


def surface_feature_extract_dict(header=""):
    return header + """// Feature edges of the drum surface (the circles where the wall meets the
// end wall and the centre plane, the lifters' edges) for snappyHexMesh's
// explicit feature snapping: constant/triSurface/drum.eMesh

drum.stl
{
    extractionMethod    extractFromSurface;

    // edges whose faces meet at less than 150 deg are features: the wall's
    // facets meet at a few degrees, its corners at 90
    includedAngle       150;

    subsetFeatures
    {
        nonManifoldEdges    no;
        openEdges           yes;
    }

    writeObj            no;
}
"""


def snappy_hex_mesh_dict(inside, layout="half", level=0, header=""):
    """Text of snappyHexMeshDict: castellate and snap to drum.stl (no
    layers), the STL solids become the patches wall, endWall (wall) and
    centrePlane. The centre plane is meshed as a plain patch: snapping
    keeps the points of a symmetry patch in their plane, so they would not
    reach the surface; change_dictionary_dict() makes it symmetry after."""
    regions = [("wall", "wall"), ("endWall", "wall")]
    if layout == "half":
        regions.append(("centrePlane", "patch"))
    geo = "\n".join("            %s { name %s; }" % (r, r) for r, _ in regions)
    # the level refines at the cylindrical wall (and lifters) only
    ref = "\n".join(
        "                %s\n                {\n"
        "                    level       (%d %d);\n"
        "                    patchInfo   { type %s; }\n"
        "                }" % (r, level if r == "wall" else 0,
                             level if r == "wall" else 0, t)
        for r, t in regions)
    return header + """// The drum of constant/triSurface/drum.stl (written by makeDrumCase
// --mesh snappy): castellated from the background box of blockMeshDict,
// snapped onto the surface and its feature edges; no boundary layers.

castellatedMesh true;
snap            true;
addLayers       false;

geometry
{
    drum.stl
    {
        type    triSurfaceMesh;
        name    drum;
        regions         // STL solid -> patch name
        {
%(geo)s
        }
    }
}

castellatedMeshControls
{
    maxLocalCells       2000000;
    maxGlobalCells      4000000;
    minRefinementCells  0;
    maxLoadUnbalance    0.10;
    nCellsBetweenLevels 3;

    features
    (
        { file "drum.eMesh"; level %(level)d; }
    );

    refinementSurfaces
    {
        drum
        {
            level   (0 0);
            regions
            {
%(ref)s
            }
        }
    }

    resolveFeatureAngle 30;
    refinementRegions {}

    locationInMesh (%(inside)s);
    allowFreeStandingZoneFaces false;
}

snapControls
{
    nSmoothPatch    3;
    tolerance       2.0;
    nSolveIter      50;
    nRelaxIter      5;
    nFeatureSnapIter 10;
    implicitFeatureSnap false;
    explicitFeatureSnap true;
    multiRegionFeatureSnap true;
}

addLayersControls
{
    relativeSizes   true;
    layers          {}
    expansionRatio  1.0;
    finalLayerThickness 0.3;
    minThickness    0.1;
    nGrow           0;
    featureAngle    60;
    nRelaxIter      3;
    nSmoothSurfaceNormals 1;
    nSmoothNormals  3;
    nSmoothThickness 10;
    maxFaceThicknessRatio 0.5;
    maxThicknessToMedialRatio 0.3;
    minMedialAxisAngle 90;
    nBufferCellsNoExtrude 0;
    nLayerIter      50;
}

meshQualityControls
{
    maxNonOrtho         65;
    maxBoundarySkewness 20;
    maxInternalSkewness 4;
    maxConcave          80;
    minVol              1e-13;
    minTetQuality       1e-15;
    minArea             -1;
    minTwist            0.02;
    minDeterminant      0.001;
    minFaceWeight       0.05;
    minVolRatio         0.01;
    minTriangleTwist    -1;
    nSmoothScale        4;
    errorReduction      0.75;
}

mergeTolerance  1e-6;
""" % dict(geo=geo, ref=ref, level=level,
           inside=" ".join(_fmt(x) for x in inside))


def change_dictionary_dict(header=""):
    """changeDictionaryDict: centrePlane (meshed by snappyHexMesh as a
    patch) becomes the symmetry plane."""
    return header + """// After snappyHexMesh: the centre plane z = 0 is the symmetry plane
// (snapped as a plain patch: snapping would hold a symmetry patch's points
// in their castellated plane)

boundary
{
    centrePlane
    {
        type        symmetry;
        inGroups    (symmetry);
    }
}
"""
