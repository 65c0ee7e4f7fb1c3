"""Exact volume of the cells of a mesh below a plane y = y_fill, and the
initial fill of a drum from it.

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.

fill_fraction_field(...): the exact volume fraction of every cell below
the flat surface y = y_fill, with y_fill chosen so that
sum(alpha V) / sum(V) equals the requested fill (bisection). The volume of
a polyhedron below a plane is computed exactly from its faces with the
divergence theorem: V_below = sum_faces int_{face, y < y_f} (y - y_f) n_y dA
(the cap y = y_f contributes nothing), each face split into triangles about
the mean of its points as OpenFOAM does.
"""
import numpy as np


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


