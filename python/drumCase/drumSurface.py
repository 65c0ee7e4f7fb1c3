"""The drum as a surface: its cross-section with optional lifters and the
ASCII STL that snappyHexMesh meshes (makeDrumCase --mesh snappy).

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.

drum_stl(...): the drum as an ASCII STL (solids wall, endWall,
centrePlane; optional rectangular lifters on the wall), from the polygon of
drum_section(...) triangulated by triangulate_polygon(...).
"""
import math

from .formats import exact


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
        out = ["  facet normal %s %s %s" % tuple(exact(x / m) for x in n),
               "    outer loop"]
        out += ["      vertex %s %s %s" % tuple(exact(x) for x in p)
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


