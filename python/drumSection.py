"""A picture of a drum section: the grains coloured by their lab-frame
speed, the free surface and the velocity vectors, on the centre plane and
the end wall of a drum case (bin/plotDrumSection, bin/plotDrumObservables).

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.

Reads, at one written time of the case (default the last):
    constant/polyMesh                 ASCII mesh (foamFields.read_poly_mesh);
                                      the cell centres are computed from it
    <time>/alpha.grains, <time>/U_lab the grains' fraction and the lab-frame
                                      velocity (rotatingGranularInterFoam
                                      writes U_lab at output times; for a
                                      frame at rest, rate 0, U is taken
                                      when U_lab is missing)
    constant/rotatingFrameProperties  origin, axis and rate (omega or rpm):
                                      the mesh is the drum frame, turned by
                                      theta(t) = Omega t into the lab frame;
                                      a rate given as a Function1 takes
                                      theta and Omega from the solver log
    constant/g                        the lab gravity (the picture's "down")

Sections: a 2D case (one cell layer) has one panel, its single layer; a 3D
case has the centre plane (z = 0: the symmetry plane of a half drum, the
middle of a full one) and the end wall (the largest z), each drawn from the
layer of cells that touches the plane (cells whose axial extent contains
it), so that block, polyhedral and snappyHexMesh meshes are all handled.

Drawn in the lab frame, looking along -axis (x right, up against gravity):
the air in light grey, the grains (alpha > 0.5) coloured by |U_lab| with
the alpha = 0.5 contour as their edge, lab-frame velocity vectors of the
grains interpolated onto a regular grid, the drum outline.
"""
import math
import os
import re

import numpy as np

import drumMesh
import foamCase
import foamFields


class SectionError(Exception):
    """A case that cannot be drawn (missing time, field or dictionary)."""


# ---------------------------------------------------------------------------
# Case data
# ---------------------------------------------------------------------------

def pick_time(case, time=None):
    """The last written time, or the written time nearest `time`."""
    times = foamCase.time_dirs(case)
    if not times:
        procs = [d for d in os.listdir(case) if d.startswith("processor")]
        hint = " (the case is decomposed: run reconstructPar)" if procs else ""
        raise SectionError("no time directory in %s%s" % (case, hint))
    if time is None:
        return times[-1]
    if str(time) in times:
        return str(time)
    return min(times, key=lambda t: abs(float(t) - float(time)))


def _rate_from_log(case, time):
    """(theta, Omega) at `time` from the solver's log: the line
    'Rotating frame: Omega = W rad/s, angle = A rad ...' after 'Time = T'."""
    logs = sorted(p for p in os.listdir(case) if p.startswith("log."))
    want = float(time)
    for name in logs:
        current = None
        found = None
        with open(os.path.join(case, name), errors="replace") as f:
            for line in f:
                if line.startswith("Time = "):
                    try:
                        current = float(line.split()[2])
                    except (IndexError, ValueError):
                        current = None
                elif line.startswith("Rotating frame: Omega") and \
                        current is not None and \
                        abs(current - want) <= 1e-9 * max(1.0, abs(want)):
                    m = re.search(r"Omega = (\S+) rad/s, angle = (\S+) rad",
                                  line)
                    if m:
                        found = (float(m.group(2)), float(m.group(1)))
        if found:
            return found
    return None


def frame(case, time):
    """The rotating frame at `time`: dict origin, axis (unit), theta [rad],
    omega [rad/s] (None if unknown), rotating (False without
    constant/rotatingFrameProperties)."""
    path = os.path.join(case, "constant", "rotatingFrameProperties")
    if not os.path.isfile(path):
        return dict(origin=np.zeros(3), axis=np.array([0.0, 0.0, 1.0]),
                    theta=0.0, omega=None, rotating=False)
    d = "constant/rotatingFrameProperties"
    try:
        origin = np.array(foamCase.vector(case, d, "origin"))
        axis = np.array(foamCase.vector(case, d, "axis"))
    except (KeyError, ValueError, OSError) as e:
        raise SectionError("cannot read origin and axis of %s: %s" % (path, e))
    if not np.linalg.norm(axis) > 0:
        raise SectionError("%s: the axis is zero" % path)
    axis = axis / np.linalg.norm(axis)
    omega = None
    for key, factor in (("omega", 1.0), ("rpm", 2 * math.pi / 60)):
        try:
            text = foamCase.entry(case, d, key)
        except KeyError:
            continue
        words = text.rstrip(";").split()
        if words and words[0] == "constant":
            words = words[1:]
        try:
            omega = float(words[-1]) * factor if len(words) == 1 else None
        except ValueError:
            omega = None
        if omega is None:
            # a Function1 (table, polynomial, ...): the solver's log
            got = _rate_from_log(case, time)
            if got is None:
                raise SectionError(
                    "%s: the rate '%s' is not a constant and no solver log "
                    "(log.*) of the case has the frame's angle at t = %s"
                    % (path, key, time))
            theta, omega = got
            return dict(origin=origin, axis=axis, theta=theta, omega=omega,
                        rotating=True)
        break
    else:
        raise SectionError("%s has neither omega nor rpm" % path)
    return dict(origin=origin, axis=axis, theta=omega * float(time),
                omega=omega, rotating=True)


def lab_gravity(case):
    """The lab gravity vector of constant/g ((0 -9.81 0) if absent)."""
    path = os.path.join(case, "constant", "g")
    if not os.path.isfile(path):
        return np.array([0.0, -9.81, 0.0])
    with open(path) as f:
        text = f.read()
    m = re.search(r"\bvalue\s+\(([^()]*)\)", text)
    if not m:
        raise SectionError("%s: no 'value (gx gy gz)' entry" % path)
    return np.array([float(x) for x in m.group(1).split()])


def section_outline(case, axis, R):
    """The drum's cross-section about the axis in the drum frame (x, y) as
    a closed polygon: drumMesh.drum_section with the lifters of
    system/drumParameters, or the circle of radius R (the mesh's) for a
    case without them or an axis other than z."""
    P = foamCase.drum_parameters(case)
    if abs(abs(axis[2]) - 1) < 1e-9 and "D" in P:
        try:
            poly = drumMesh.drum_section(
                0.5 * float(P["D"]), int(P.get("lifters", 0)),
                float(P.get("lifterHeight", 0)),
                float(P.get("lifterWidth", 0)))
            if axis[2] < 0:
                poly = [(x, -y) for x, y in poly]
            return np.array(poly)
        except ValueError:
            pass
    phi = np.linspace(0, 2 * np.pi, 145)[:-1]
    return np.stack([R * np.cos(phi), R * np.sin(phi)], axis=1)


def rotation(axis, phi):
    """Rodrigues: R(phi) about the unit vector axis."""
    a = np.asarray(axis, float)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return math.cos(phi) * np.eye(3) + math.sin(phi) * K \
        + (1 - math.cos(phi)) * np.outer(a, a)


def read_fields(case, time, n_cells, alpha_name="alpha.grains",
                u_name="U_lab"):
    """alpha (n,) and U_lab (n, 3) at `time`; a clear error when either is
    missing."""
    tdir = os.path.join(case, time)
    out = []
    for name, what in ((alpha_name, "the grains' volume fraction"),
                       (u_name, "the lab-frame velocity, written by "
                        "rotatingGranularInterFoam at output times")):
        path = os.path.join(tdir, name)
        if not os.path.isfile(path):
            have = sorted(f for f in os.listdir(tdir)
                          if os.path.isfile(os.path.join(tdir, f)))
            raise SectionError(
                "no %s (%s) in %s: fields there: %s"
                % (name, what, tdir, " ".join(have) or "none"))
        try:
            out.append(foamFields.read_internal_field(path, n_cells))
        except ValueError as e:
            raise SectionError(str(e))
    alpha, U = out
    if alpha.ndim != 1 or U.ndim != 2:
        raise SectionError("%s must be a scalar and %s a vector field"
                           % (alpha_name, u_name))
    if len(alpha) != n_cells or len(U) != n_cells:
        raise SectionError("%s: the fields have %d and %d values, the mesh "
                           "%d cells" % (tdir, len(alpha), len(U), n_cells))
    return alpha, U


# ---------------------------------------------------------------------------
# Geometry: cells, layers, wall points
# ---------------------------------------------------------------------------

class DrumMesh:
    """Cell centres and axial extents of a case's mesh, with the wall faces
    (boundary faces whose normal is normal to the axis)."""

    def __init__(self, case, origin, axis):
        mesh_dir = os.path.join(case, "constant", "polyMesh")
        if not os.path.isfile(os.path.join(mesh_dir, "faces")):
            raise SectionError("no mesh in %s" % mesh_dir)
        try:
            points, faces, owner, neighbour = foamFields.read_poly_mesh(case)
        except ValueError as e:
            raise SectionError("cannot read %s: %s" % (mesh_dir, e))
        tri = drumMesh.FaceTriangles(points, faces, owner, neighbour)
        self.n_cells = tri.n_cells
        self.centres = tri.centres()
        self.smin, self.smax = tri.extent(axis, origin)
        r = points - origin
        s = r @ axis
        self.R = float(np.max(np.linalg.norm(r - np.outer(s, axis), axis=1)))
        self.zlo, self.zhi = float(s.min()), float(s.max())
        # boundary faces: the walls (|n . axis| < 0.5: the cylinder,
        # lifters) with their centres and owners, and the planes normal to
        # the axis (|n . axis| > 0.9: end walls, symmetry plane, 2D's empty
        # patches) with their axial positions and owners
        wc, wo, ps, po = [], [], [], []
        for fi in range(len(neighbour), len(faces)):
            p = points[faces[fi]]
            pm = p.mean(axis=0)
            n = np.cross(p - pm, np.roll(p, -1, axis=0) - pm).sum(axis=0)
            nn = np.linalg.norm(n)
            if not nn > 0:
                continue
            if abs(n @ axis) < 0.5 * nn:
                wc.append(pm)
                wo.append(owner[fi])
            elif abs(n @ axis) > 0.9 * nn:
                ps.append((pm - origin) @ axis)
                po.append(owner[fi])
        self.wall_centres = np.array(wc).reshape(-1, 3)
        self.wall_owner = np.array(wo, dtype=int)
        self.plane_s = np.array(ps)
        self.plane_owner = np.array(po, dtype=int)

    def is_2d(self):
        """Whether the mesh is one cell deep in z (every cell spans it)."""
        eps = 1e-6 * max(self.zhi - self.zlo, 1e-300)
        return bool(np.all(self.smin <= self.zlo + eps)
                    and np.all(self.smax >= self.zhi - eps))

    def _boundary_layer(self, side):
        """(z, cell mask): the cells owning the boundary faces normal to the
        axis on one side (low, high) of the middle, and the faces' median
        position (a snapped mesh's end wall is not exactly flat)."""
        mid = 0.5 * (self.zlo + self.zhi)
        sel = self.plane_s > mid if side == "high" else self.plane_s < mid
        if not sel.any():
            return None, None
        mask = np.zeros(self.n_cells, bool)
        mask[self.plane_owner[sel]] = True
        return float(np.median(self.plane_s[sel])), mask

    def sections(self):
        """[(label, cell mask)]: the single layer of a 2D mesh, or the
        centre plane (z = 0: the boundary layer of a half drum's symmetry
        plane, or the cells cut by z = 0 of a full one) and the end wall
        (the cells on the boundary at the largest z)."""
        if self.is_2d():
            return [("single layer (2D)", np.ones(self.n_cells, bool))]
        width = self.zhi - self.zlo
        eps = 1e-6 * width
        out = []
        if self.zlo < -0.1 * width and self.zhi > 0.1 * width:
            centre = (self.smin <= eps) & (self.smax > eps)
            out.append(("centre plane z = 0 (middle)", centre))
        else:
            zc, centre = self._boundary_layer("low")
            if centre is None:
                raise SectionError("the mesh has no boundary normal to the "
                                   "axis at its low end (centre plane)")
            out.append(("centre plane z = %.4g m (symmetry plane)"
                        % (0.0 if abs(zc) < 1e-3 * width else zc), centre))
        zw, wall = self._boundary_layer("high")
        if wall is None:
            raise SectionError("the mesh has no boundary normal to the axis "
                               "at its high end (end wall)")
        out.append(("end wall z = %.4g m" % zw, wall))
        return out


# ---------------------------------------------------------------------------
# Plot
# ---------------------------------------------------------------------------

def _triangulation(x, y, outline):
    """Delaunay triangles of the points, without those Delaunay puts across
    concave parts of the section (lifters): centroid outside the outline
    (a matplotlib Path) or an edge longer than 4 times the median."""
    import matplotlib.tri as mtri
    tri = mtri.Triangulation(x, y)
    p = np.stack([x, y], axis=1)[tri.triangles]
    edges = np.stack([np.linalg.norm(p[:, i] - p[:, (i + 1) % 3], axis=1)
                      for i in range(3)], axis=1).max(axis=1)
    outside = ~outline.contains_points(p.mean(axis=1))
    tri.set_mask((edges > 4.0 * np.median(edges)) | outside)
    return tri


def _region_path(ax, tri, alpha):
    """The region alpha >= 0.5 as a matplotlib Path (None if empty)."""
    from matplotlib.path import Path
    cs = ax.tricontourf(tri, alpha, levels=[0.5, 2.0], colors="none")
    paths = [p for c in cs.collections for p in c.get_paths()
             if len(p.vertices)]
    for c in cs.collections:
        c.remove()
    if not paths:
        return None
    return Path.make_compound_path(*paths)


def draw(case, time=None, out=None, alpha_name="alpha.grains",
         n_arrows=22, dpi=110, verbose=True):
    """Write the section picture of `case` at `time` (default the last
    written time) to `out` (PNG). Returns a dict of what was drawn."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.tri as mtri
    from matplotlib.patches import PathPatch
    from matplotlib.path import Path

    case = os.path.abspath(case)
    t = pick_time(case, time)
    fr = frame(case, t)
    mesh = DrumMesh(case, fr["origin"], fr["axis"])
    u_name = "U_lab"
    if fr["omega"] == 0 and fr["theta"] == 0 and \
            not os.path.isfile(os.path.join(case, t, "U_lab")) and \
            os.path.isfile(os.path.join(case, t, "U")):
        u_name = "U"    # a frame at rest (omega 0): U is the lab velocity
    alpha, U = read_fields(case, t, mesh.n_cells, alpha_name, u_name)

    # lab frame: positions turned by theta, the picture's basis e1 (right),
    # e2 (up, against gravity, normal to the axis)
    a = fr["axis"]
    Rm = rotation(a, fr["theta"])
    g = lab_gravity(case)
    up = -(g - (g @ a) * a)
    if not np.linalg.norm(up) > 1e-12 * max(np.linalg.norm(g), 1e-300):
        up = np.cross(a, [1.0, 0.0, 0.0])
        if np.linalg.norm(up) < 1e-6:
            up = np.cross(a, [0.0, 1.0, 0.0])
    e2 = up / np.linalg.norm(up)
    e1 = np.cross(e2, a)

    def lab_xy(X):
        r = (X - fr["origin"]) @ Rm.T
        return r @ e1, r @ e2

    # the drum's outline in the lab frame
    # (drum-frame x, y for the z axis; any basis normal to another axis,
    # whose outline is a circle)
    poly = section_outline(case, a, mesh.R)
    ex = np.array([1.0, 0, 0]) if abs(a[0]) < 0.9 else np.array([0, 1.0, 0])
    ex = ex - (ex @ a) * a
    ex /= np.linalg.norm(ex)
    ey = np.cross(a, ex)
    ox, oy = lab_xy(fr["origin"] + np.outer(poly[:, 0], ex)
                    + np.outer(poly[:, 1], ey))
    outline = Path(np.vstack([np.stack([ox, oy], axis=1), [[ox[0], oy[0]]]]),
                   closed=True)

    speed = np.linalg.norm(U, axis=1)
    u1, u2 = U @ e1, U @ e2
    secs = mesh.sections()
    grains = alpha > 0.5
    vmax = 0.0
    for _, m in secs:
        if np.any(m & grains):
            vmax = max(vmax, float(speed[m & grains].max()))
    if not vmax > 0:
        vmax = max(float(speed.max()), 1e-12)

    n = len(secs)
    fig, axs = plt.subplots(1, n, figsize=(6.2 * n + 1.6, 6.4),
                            squeeze=False, constrained_layout=True)
    axs = axs[0]
    norm = matplotlib.colors.Normalize(0.0, vmax)
    cmap = plt.get_cmap("viridis")
    h = 2 * mesh.R / n_arrows
    info = {"time": t, "theta": fr["theta"], "omega": fr["omega"],
            "velocity": u_name,
            "vmax": vmax, "sections": []}
    mappable = None
    for ax, (label, m) in zip(axs, secs):
        cells = np.flatnonzero(m)
        # the layer's cells and its wall faces (owner values: the field
        # reaches the drum outline)
        w = np.isin(mesh.wall_owner, cells)
        X = np.vstack([mesh.centres[cells], mesh.wall_centres[w]])
        src = np.concatenate([cells, mesh.wall_owner[w]])
        x, y = lab_xy(X)
        tri = _triangulation(x, y, outline)
        al, sp = alpha[src], speed[src]
        ax.add_patch(PathPatch(outline, facecolor="none", edgecolor="k",
                               lw=1.5, zorder=4))
        ax.tricontourf(tri, al, levels=[-1e30, 1e30], colors=["0.87"],
                       zorder=1)
        mappable = ax.tripcolor(tri, sp, shading="gouraud", cmap=cmap,
                                norm=norm, zorder=2)
        region = _region_path(ax, tri, al)
        if region is None:
            mappable.remove()
            mappable = matplotlib.cm.ScalarMappable(norm=norm, cmap=cmap)
        else:
            mappable.set_clip_path(PathPatch(region, transform=ax.transData,
                                             facecolor="none"))
        if al.min() < 0.5 < al.max():
            ax.tricontour(tri, al, levels=[0.5], colors="w",
                          linewidths=2.2, zorder=3)
            ax.tricontour(tri, al, levels=[0.5], colors="k",
                          linewidths=0.9, zorder=3)
        # vectors of the grains on a regular grid
        gx = np.arange(-mesh.R + h / 2, mesh.R, h)
        GX, GY = np.meshgrid(gx, gx)
        ia = mtri.LinearTriInterpolator(tri, al)(GX, GY)
        iu = mtri.LinearTriInterpolator(tri, u1[src])(GX, GY)
        iv = mtri.LinearTriInterpolator(tri, u2[src])(GX, GY)
        keep = ~np.ma.getmaskarray(ia) & (np.ma.filled(ia, 0) > 0.5) \
            & (GX ** 2 + GY ** 2 < (mesh.R - 0.3 * h) ** 2) \
            & outline.contains_points(np.stack([GX.ravel(), GY.ravel()],
                                               axis=1)).reshape(GX.shape)
        if keep.any():
            q = ax.quiver(GX[keep], GY[keep], np.ma.filled(iu, 0)[keep],
                          np.ma.filled(iv, 0)[keep], angles="xy",
                          scale_units="xy", scale=vmax / (1.4 * h),
                          color="k", width=0.0028, zorder=5)
            ax.quiverkey(q, 0.03, 0.96, vmax / 2, "%.2g m/s" % (vmax / 2),
                         labelpos="E", coordinates="axes")
        ax.set_xlim(-1.04 * mesh.R, 1.04 * mesh.R)
        ax.set_ylim(-1.04 * mesh.R, 1.04 * mesh.R)
        ax.set_aspect("equal")
        zc = mesh.centres[cells] @ a
        ax.set_title("%s\n%d cells, centres z %.3g .. %.3g m"
                     % (label, len(cells), zc.min(), zc.max()), fontsize=10)
        ax.set_xlabel("x (lab, horizontal) [m]")
        ax.set_ylabel("y (lab, up) [m]")
        info["sections"].append({"label": label, "cells": int(len(cells)),
                                 "grain cells": int(grains[cells].sum())})
    fig.colorbar(mappable, ax=list(axs), shrink=0.85,
                 label="grains: lab-frame speed |U_lab| [m/s]")
    name = os.path.basename(case.rstrip("/"))
    if fr["omega"] is not None:
        rpm = fr["omega"] * 60 / (2 * math.pi)
        rate = "%.4g rpm" % rpm
        if u_name != "U_lab":
            rate += " (frame at rest: U_lab = U)"
        revs = " (%.3g rev)" % (fr["theta"] / (2 * math.pi))
    else:
        rate, revs = "no rotating frame", ""
    fig.suptitle("%s: t = %s s%s, %s\nlab frame: grains (%s > 0.5) "
                 "coloured by |U_lab|, air grey, free surface %s = 0.5"
                 % (name, t, revs, rate, alpha_name, alpha_name),
                 fontsize=11)
    if out is None:
        out = os.path.join(case, "drumSection.png")
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    fig.savefig(out, dpi=dpi)
    plt.close(fig)
    info["out"] = out
    if verbose:
        print("drumSection: %s (t = %s s, %s, max grain |U_lab| %.3g m/s)"
              % (out, t, ", ".join("%s: %d cells" % (s["label"], s["cells"])
                                   for s in info["sections"]), vmax))
    return info
