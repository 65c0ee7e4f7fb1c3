"""Exact steady flow of a mu(I) layer down an inclined plane (DESIGN.md
section 7) and the comparison of a computed profile with it.

    p(y) = rho g cos(theta) (H - y)
    I    = I0 (tan(theta) - mu_s) / (mu_2 - tan(theta))      (uniform)
    u(y) = (2/3) (I / d) sqrt(phi g cos(theta)) (H^1.5 - (H - y)^1.5)

phi = rho_grain / rho_p. Steady flow exists only for mu_s < tan(theta) < mu_2.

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
    def __init__(self, theta, g, H, mu_s, mu_2, I0, d, phi):
        t = math.tan(theta)
        if not mu_s < t < mu_2:
            raise ValueError(
                f"no steady flow: tan(theta) = {t:.4f} outside (mu_s, mu_2) = ({mu_s}, {mu_2})")
        self.theta, self.g, self.H, self.d, self.phi = theta, g, H, d, phi
        self.I = I0*(t - mu_s)/(mu_2 - t)

    def velocity(self, y):
        y = np.clip(np.asarray(y, dtype=float), 0.0, self.H)
        c = (2.0/3.0)*(self.I/self.d)*math.sqrt(self.phi*self.g*math.cos(self.theta))
        return c*(self.H**1.5 - (self.H - y)**1.5)

    def surface_velocity(self):
        return float(self.velocity(self.H))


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


def layer_of(case):
    """The exact layer of an inclined-plane case: slope from constant/g, H
    from system/caseParameters, rheology of the first phase from
    constant/transportProperties. Returns (layer, phase, model)."""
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
    return BagnoldLayer(theta, magG, H, get("mu_s"), get("mu_2"), get("I0"),
                        get("d"), rho/rho_p), phase, model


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
        subprocess.run(["foamDictionary", "-entry", key, "-set", str(value),
                        os.path.join(case, path)], check=True, capture_output=True)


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
    layer, _, _ = layer_of(case)
    y, u = profile(case, time_name)
    return compare(layer, y, u)
