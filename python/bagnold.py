"""Exact steady flow of a mu(I) layer down an inclined plane (doc/theory.md
section 7) and the comparison of a computed profile with it.

    p(y) = rho g cos(theta) (H - y)
    I    = I0 (tan(theta) - mu_s) / (mu_2 - tan(theta))      (uniform)
    u(y) = (2/3) (I / d) sqrt(phi g cos(theta)) (H^1.5 - (H - y)^1.5)

phi = rho_grain / rho_p. Steady flow exists only for mu_s < tan(theta) < mu_2.

A closed case (periodic, air under a slip top wall) loads the layer with
its air: the air's pressure on the surface and, to carry the air column,
an along-slope shear rho_air h_air g sin(theta) (5e-3 Pa in the tutorial).
Near the surface, where the grains' own stress vanishes, that load changes
mu = tau/p: with p referenced to the free surface (p = 0 there, the
solver's default) the unloaded profile above is off by 1.1e-3 (L2) on 40
and 80 cells alike. layer_of(case, time) gives the loaded layer, whose
profile is the quadrature of mu(I) over the depth.

Also the runs of an inclined-plane case at another resolution or time step
(write_case, run_case, case_error), shared by the tutorial's
convergenceStudy and bench/inclinedPlaneFrontier.
"""
import math
import os
import shutil
import subprocess
import time

import numpy as np

import foamCase
import solverLog
from foamFields import read_internal_field


class BagnoldLayer:
    """The uniform layer of depth H on the slope theta. Without a load on
    its surface, Bagnold's closed form above. With one (the air above the
    grains in a closed case: its pressure p_surface on the surface and the
    along-slope shear tau_surface it passes on), the stress ratio is no
    longer uniform,

        mu(z) = (tau_surface + rho (g sin(theta) - a) z)
                / (p_surface + rho g cos(theta) z),     z = H - y,

    and u(y) is the quadrature of du/dy = (I(mu)/d) sqrt(p/rho_p), with
    I(mu) = I0 (mu - mu_s)/(mu_2 - mu) (zero below mu_s). a is the layer's
    uniform acceleration along the slope (0: steady)."""

    def __init__(self, theta, g, H, mu_s, mu_2, I0, d, phi, p_surface=0.0,
                 tau_surface=0.0, rho=None, a=0.0):
        t = math.tan(theta)
        if not mu_s < t < mu_2 and a == 0.0:
            raise ValueError(
                f"no steady flow: tan(theta) = {t:.4f} outside (mu_s, mu_2) = ({mu_s}, {mu_2})")
        self.theta, self.g, self.H, self.d, self.phi = theta, g, H, d, phi
        self.mu_s, self.mu_2, self.I0 = mu_s, mu_2, I0
        self.I = I0*(t - mu_s)/(mu_2 - t)
        self.p_surface, self.tau_surface, self.rho, self.a = \
            p_surface, tau_surface, rho, a
        self._loaded = p_surface != 0.0 or tau_surface != 0.0 or a != 0.0
        if self._loaded:
            if rho is None:
                raise ValueError("a loaded layer needs the grains' rho")
            self._tabulate()

    def _tabulate(self, n=20000):
        # z = s^2 from the surface: the sqrt(p) of an unloaded surface is
        # smooth in s, and the trapezoidal rule converges at second order
        s = np.linspace(0.0, math.sqrt(self.H), n + 1)
        z = s**2
        rho, g, th = self.rho, self.g, self.theta
        p = self.p_surface + rho*g*math.cos(th)*z
        tau = self.tau_surface + rho*(g*math.sin(th) - self.a)*z
        mu = np.divide(tau, p, out=np.full_like(z, self.mu_2), where=p > 0)
        # the air's shear on a surface with p = 0 drives mu beyond mu_2,
        # where no finite I carries the stress, within microns of it (6 um
        # in the tutorial): mu capped there halfway between the layer's
        # own ratio and mu_2 (what that film adds to u is ~1e-5 m/s)
        mu_bulk = (g*math.sin(th) - self.a)/(g*math.cos(th))
        mu = np.clip(mu, self.mu_s, 0.5*(mu_bulk + self.mu_2))
        I = self.I0*(mu - self.mu_s)/(self.mu_2 - mu)
        gamma = (I/self.d)*np.sqrt(np.maximum(p, 0.0)/(rho/self.phi))
        integrand = gamma*2.0*s               # du/ds = gamma dz/ds
        u_from_surface = np.concatenate(([0.0], np.cumsum(
            0.5*(integrand[1:] + integrand[:-1])*np.diff(s))))
        # u(y) = u(H) - (u(H) - u(y)); y = H - z, u(0) = 0
        self._y = (self.H - z)[::-1]
        self._u = (u_from_surface[-1] - u_from_surface)[::-1]

    def velocity(self, y):
        y = np.clip(np.asarray(y, dtype=float), 0.0, self.H)
        if self._loaded:
            return np.interp(y, self._y, self._u)
        c = (2.0/3.0)*(self.I/self.d)*math.sqrt(self.phi*self.g*math.cos(self.theta))
        return c*(self.H**1.5 - (self.H - y)**1.5)

    def surface_velocity(self):
        return float(self.velocity(self.H))


class SidewallLayer:
    """The width-averaged flow of the layer of `layer` (depth H on the slope
    theta, no slip at its base) between two walls W apart that slide with
    the stress mu_w p (Jop, Forterre & Pouliquen 2005, J. Fluid Mech. 541,
    section 4): at the depth z below the surface

        mu(z) = tan(theta) - mu_w z / W,

    so the flow stops at h = W (tan(theta) - mu_s)/mu_w if the base lies
    deeper, and u(z) is the quadrature of du/dz = -(I(mu)/d)
    sqrt(phi g cos(theta) z) from u = 0 at min(h, H). A model of the 3D
    flow (no variation across the width), not its exact solution."""

    def __init__(self, layer, W, mu_w, n=20000):
        t = math.tan(layer.theta)
        if not layer.mu_s < t < layer.mu_2:
            raise ValueError("no steady flow: tan(theta) outside (mu_s, mu_2)")
        self.h = W*(t - layer.mu_s)/mu_w
        self.depth = min(self.h, layer.H)     # of the flow
        s = np.linspace(0.0, math.sqrt(self.depth), n + 1)
        z = s**2
        mu = t - mu_w*z/W
        I = layer.I0*(mu - layer.mu_s)/(layer.mu_2 - mu)
        gamma = (I/layer.d)*np.sqrt(layer.phi*layer.g*math.cos(layer.theta)*z)
        du = 0.5*(gamma[1:]*2*s[1:] + gamma[:-1]*2*s[:-1])*np.diff(s)
        # u(z) = int_z^depth gamma dz'
        self._z = z
        self._u = np.concatenate((np.cumsum(du[::-1])[::-1], [0.0]))

    def velocity_at_depth(self, z):
        return np.interp(np.asarray(z, dtype=float), self._z, self._u,
                         right=0.0)

    def surface_velocity(self):
        return float(self._u[0])

    def depth_at_fraction(self, fraction):
        """The depth where u falls to fraction of the surface velocity."""
        return float(np.interp(fraction*self._u[0], self._u[::-1],
                               self._z[::-1]))


def levels(layer, y, u):
    """One value per cell height: the cells along the slope that share a
    height averaged; sorted by height."""
    y, u = np.asarray(y), np.asarray(u)
    key = np.round(y/layer.H, 9)
    _, index = np.unique(key, return_inverse=True)
    count = np.bincount(index)
    return np.bincount(index, weights=y)/count, np.bincount(index, weights=u)/count


def compare(layer, y, u):
    """L2 relative error of u over the cell heights inside the layer
    (centres below H; cells at one height averaged) and the relative error of the surface velocity, the computed
    one extrapolated linearly from the two top cells of the layer."""
    y, u = levels(layer, y, u)
    inside = y < layer.H
    ue = layer.velocity(y[inside])
    l2 = math.sqrt(np.sum((u[inside] - ue)**2)/np.sum(ue**2))
    order = np.argsort(y[inside])
    ys, us = y[inside][order], u[inside][order]
    u_top = us[-1] + (us[-1] - us[-2])*(layer.H - ys[-1])/(ys[-1] - ys[-2])
    us_exact = layer.surface_velocity()
    return {
        "L2": l2,
        # the largest deviation of a cell height, relative to the surface
        # velocity (relative to the local one it is dominated by the wall)
        "max": float(np.max(np.abs(u[inside] - ue))/us_exact),
        "surface": u_top,
        "surfaceExact": us_exact,
        "surfaceError": (u_top - us_exact)/us_exact,
    }


def air_load(case, time, theta, g, H, a=0.0):
    """The air's load on the layer's surface at a written time of a closed
    inclined-plane case (periodic, a slip top wall): its pressure on the
    surface, from the air cells' p carried hydrostatically to y = H (the
    level the solver's pressure reference gives it), and the along-slope
    shear that carries the air column, rho_air h_air (g sin(theta) - a).
    Returns (p_surface, tau_surface)."""
    tp = "constant/transportProperties"
    phases = foamCase.entry(case, tp, "phases").strip("()").split()
    rho_air = foamCase.scalar(case, tp, f"{phases[1]}/rho")
    C = read_internal_field(os.path.join(case, time, "C"))
    p = read_internal_field(os.path.join(case, time, "p"), len(C))
    alpha = read_internal_field(os.path.join(case, time, f"alpha.{phases[0]}"), len(C))
    y, air = C[:, 1], alpha < 0.01
    if not air.any():
        return 0.0, 0.0
    p_surface = float(np.mean(p[air] + rho_air*g*math.cos(theta)*(y[air] - H)))
    try:
        h_air = foamCase.scalar(case, "system/caseParameters", "airFraction")*H
    except KeyError:
        # the air's share of the column (uniform layers of cells from y =
        # 0: the lowest and highest centres add up to the column's height)
        _, index = np.unique(np.round(y/H, 9), return_inverse=True)
        a_level = np.bincount(index, weights=alpha)/np.bincount(index)
        h_air = (1 - float(np.mean(a_level)))*(y.max() + y.min())
    return p_surface, rho_air*h_air*(g*math.sin(theta) - a)


def layer_of(case, time=None, a=0.0):
    """The exact layer of an inclined-plane case: slope from constant/g, H
    from system/caseParameters, rheology of the first phase from
    constant/transportProperties. With a written time, loaded by the air
    above it (air_load), with the uniform acceleration a. Returns (layer,
    phase, model)."""
    g = foamCase.vector(case, "constant/g", "value")
    magG = math.hypot(g[0], g[1])
    theta = math.atan2(g[0], -g[1])
    H = foamCase.scalar(case, "system/caseParameters", "H")
    tp = "constant/transportProperties"
    phase = foamCase.entry(case, tp, "phases").strip("()").split()[0]
    model = foamCase.entry(case, tp, f"{phase}/transportModel")
    coeffs = f"{phase}/{model}Coeffs"
    get = lambda k: foamCase.scalar(case, tp, f"{coeffs}/{k}")  # noqa: E731
    rho = foamCase.scalar(case, tp, f"{phase}/rho")
    rho_p = get("rho_p")
    load = air_load(case, time, theta, magG, H, a) if time else (0.0, 0.0)
    return BagnoldLayer(theta, magG, H, get("mu_s"), get("mu_2"), get("I0"),
                        get("d"), rho/rho_p, *load, rho=rho, a=a), phase, model


def profile(case, time):
    """Cell-centre heights y and along-slope velocities u at a time."""
    C = read_internal_field(os.path.join(case, time, "C"))
    U = read_internal_field(os.path.join(case, time, "U"), len(C))
    return C[:, 1], U[:, 0]


# ---- runs of an inclined-plane case -----------------------------------------

def write_case(source, case, n_layer, controls=(), coeffs=()):
    """Copy the inclined-plane case `source` (0.orig, constant, system; no
    mesh) to `case` with n_layer cells across the layer and the air scaled
    alike (nAir = n_layer airFraction), controlDict entries `controls` and
    coefficients of the grains' viscosity model `coeffs` set (pairs of
    name, value)."""
    shutil.rmtree(case, ignore_errors=True)
    os.makedirs(case)
    for part in ("0.orig", "constant", "system"):
        shutil.copytree(os.path.join(source, part), os.path.join(case, part))
    shutil.copytree(os.path.join(source, "0.orig"), os.path.join(case, "0"))
    shutil.rmtree(os.path.join(case, "constant", "polyMesh"), ignore_errors=True)
    frac = foamCase.scalar(case, "system/caseParameters", "airFraction")
    sets = [("system/caseParameters", "nLayer", n_layer),
            ("system/caseParameters", "nAir", max(1, round(n_layer*frac)))]
    sets += [("system/controlDict", k, v) for k, v in controls]
    if coeffs:
        tp = "constant/transportProperties"
        phase = foamCase.entry(case, tp, "phases").strip("()").split()[0]
        model = foamCase.entry(case, tp, f"{phase}/transportModel")
        sets += [(tp, f"{phase}/{model}Coeffs/{k}", v) for k, v in coeffs]
    for path, key, value in sets:
        foamCase.set_entry(os.path.join(case, path), key, value)


def run_app(case, *cmd):
    """Run an OpenFOAM application on the case, output to log.<app>."""
    log = os.path.join(case, "log." + os.path.basename(cmd[0]))
    with open(log, "w") as f:
        r = subprocess.run(list(cmd) + ["-case", case], stdout=f,
                           stderr=subprocess.STDOUT)
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed in {case} (see {log})")
    return log


def run_case(case):
    """Mesh, fill, solve and write the cell centres of the latest time.
    Returns the latest time (name), the solver's wall time (s, measured
    around it) and its CPU time (the last ExecutionTime of its log)."""
    run_app(case, "blockMesh")
    run_app(case, "setFields")
    app = foamCase.entry(case, "system/controlDict", "application")
    start = time.time()
    log = run_app(case, app)
    wall = time.time() - start
    done = solverLog.steps(log)
    cpu = done[-1].cpu if done else float("nan")
    latest = foamCase.time_dirs(case)[-1]
    run_app(case, "postProcess", "-func", "writeCellCentres", "-time", latest)
    return latest, wall, cpu


def case_error(case, time_name):
    """compare() of the case's profile at a time with its exact layer."""
    layer, _, _ = layer_of(case, time_name)
    y, u = profile(case, time_name)
    return compare(layer, y, u)
