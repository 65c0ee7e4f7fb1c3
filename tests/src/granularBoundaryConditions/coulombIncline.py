"""The inclined plane with a Coulomb-friction base (coulombFriction), against
its exact solutions (tests/src/granularBoundaryConditions/coulombIncline.sh).

    coulombIncline.py WORKDIR [CASE ...]     (cases: stick slide shear)

The inclined-plane tutorial (H = 10 mm at 24 deg, tan 24 = 0.445, 40 cells
across the layer, regularised mu(I): mu_s 0.364, mu_2 0.649, I0 0.279,
d 0.5 mm, phi 0.6), its base wall a coulombFriction wall with

- stick, mu_w 0.6 > tan(theta) > mu_s: the base sticks; from rest, after
  6 s the Bagnold profile of the slope, loaded by the air (bagnold.py:
  the along-slope shear that carries the air column), L2 <= 1e-3
  (measured 7.8e-4, as the tutorial's noSlip base); the base's written
  wall velocity zero (below 1e-12 of the surface velocity; a base sticking
  only below half mu_w p let it slide at 1.5e-4 and the L2 rise to 0.14);
- slide, mu_w 0.2 < mu_s < tan(theta): the layer slides rigidly with
  a = g sin - mu_w p_base / m (column_acceleration: grains and air, the
  base pressure as p measures it) over 0.5-1 s, from the column's
  momentum over its mass, within 1e-3 relative (measured 7.6e-4); the
  shear across the layer (u - its mean, L2 relative to the mean) below
  1e-3: the stress ratio mu_w < mu_s leaves only the regularisation's
  creep;
- shear, mu_s < mu_w 0.4 < tan(theta): u(y, t) = a t + the shear of the
  loaded layer whose stress ratio is mu_w at the base (I_w = I0 (mu_w -
  mu_s)/(mu_2 - mu_w) = 0.0403 there). From rest: a over 4-6 s within 1e-3
  (measured 5.7e-4), and the profile u - its mean at 4 and 6 s against
  the exact shear less its mean within 6e-3 L2 (relative to the exact
  shear's norm; measured 5.6e-3 and 4.6e-3). The issue's 1e-3 is not
  reached: on 40 cells the profile's own discretisation error is 3.2e-3
  (maxDeltaT 2e-4: constant from 2 s on), and the Courant-limited step
  adds an error that falls as the growing velocity shrinks the step
  (doc/wallSlip.md, section 4).

- shear80: the shear case on 80 cells at maxDeltaT 1e-4 s, 1 s from
  rest: a over 0.5-1 s within 1e-3 and the shear profile at 1 s within
  1e-3 L2 (measured 9.6e-6 and 8.4e-4; 8.1e-4 at 2 s in a longer run;
  250 s CPU);
- slide20: the slide on 20 cells across the layer; its wall velocity at
  1 s within 1 % of the 40-cell one;
- restart: the slide restarted from its written 0.5 s: U at 1 s within
  1e-6 of the continuous run's.

Prints one line per check; exits 1 if any fails.
"""
import math
import os
import re
import shutil
import subprocess
import sys

import numpy as np

import bagnold
import foamCase
from foamFields import read_internal_field
from testChecks import Checks

TUTORIAL = os.path.join(os.environ["RGIF_PROJECT_DIR"], "tutorials",
                        "rotatingGranularInterFoam", "inclinedPlane")
CASES = {
    # name: mu_w, end time, (t1, t2) of the acceleration
    "stick": (0.6, 6, None),
    "slide": (0.2, 1, ("0.5", "1")),
    "shear": (0.4, 6, ("4", "6")),
    # the same on 80 cells at a step of 1e-4 s: the profile within the
    # issue's 1e-3 (the discretisation error falls with the cells, the
    # step's error with the step)
    "shear80": (0.4, 1, ("0.5", "1")),
    # the slide on 20 cells across the layer: its wall velocity at 1 s
    # must be the 40-cell one within 1 % (the slip does not depend on the
    # wall cell's size, unlike partialSlip's)
    "slide20": (0.2, 1, ("0.5", "1")),
    # the slide restarted from its written 0.5 s: U at 1 s as the
    # continuous run's, within 1e-6 of the velocity (the written precision)
    "restart": (0.2, 1, ("0.5", "1")),
}
# cells across the layer and maxDeltaT where not the tutorial's (40, 1 s)
CELLS = {"slide20": 20, "shear80": 80}
MAX_DELTA_T = {"shear80": 1e-4}
CHECKS = Checks()
check = CHECKS.below




def set_entry(case, path, key, value):
    subprocess.run(["foamDictionary", "-entry", key, "-set", value,
                    os.path.join(case, path)], check=True,
                   capture_output=True)


def layer_profile(case, time):
    """Heights and along-slope velocities of the cells inside the layer,
    one per height (the two cells along the slope averaged)."""
    layer, _, _ = bagnold.layer_of(case)
    y, u = bagnold.levels(layer, *bagnold.profile(case, time))
    inside = y < layer.H
    return layer, y[inside], u[inside]


def column_velocity(case, time):
    """Momentum over mass of the whole column (uniform cells)."""
    tp = "constant/transportProperties"
    rho1 = foamCase.scalar(case, tp, "grains/rho")
    rho2 = foamCase.scalar(case, tp, "air/rho")
    _, u = bagnold.profile(case, time)
    alpha = read_internal_field(os.path.join(case, time, "alpha.grains"),
                                len(u))
    rho = alpha * rho1 + (1 - alpha) * rho2
    return float((rho * u).sum() / rho.sum())


def column_acceleration(case, time, mu_w):
    """a = g sin(theta) - mu_w p_base / m: the column (grains and air, mass
    m per area) on a base sliding with mu_w times its pressure, p_base =
    p_surface + rho g cos(theta) H (p_surface the air's pressure on the
    layer at the level of the solver's reference: 0 with the free-surface
    reference, so the air's weight is not in p and the base does not feel
    it, 7.5e-4 of a at mu_w 0.4)."""
    layer, _, _ = bagnold.layer_of(case)
    tp = "constant/transportProperties"
    rho = foamCase.scalar(case, tp, "grains/rho")
    rho_air = foamCase.scalar(case, tp, "air/rho")
    h_air = foamCase.scalar(case, "system/caseParameters", "airFraction") \
        * layer.H
    p_surface, _ = bagnold.air_load(case, time, layer.theta, layer.g, layer.H)
    m = rho * layer.H + rho_air * h_air
    p_base = p_surface + rho * layer.g * math.cos(layer.theta) * layer.H
    return layer.g * math.sin(layer.theta) - mu_w * p_base / m


def wall_speed(case, time):
    """Largest |U| of the base wall's written values (uniform, a list, or
    a list written as N{value})."""
    v = subprocess.run(["foamDictionary", "-entry", "boundaryField/bottom/value",
                        "-value", os.path.join(case, time, "U")],
                       check=True, capture_output=True,
                       universal_newlines=True).stdout
    nums = [float(x) for x in re.findall(
        r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?", v)]
    if "List" in v:
        nums = nums[1:]         # the list's size
    u = np.array(nums).reshape(-1, 3)
    return float(np.max(np.linalg.norm(u, axis=1)))


def run(work, name):
    mu_w, end, window = CASES[name]
    case = os.path.join(work, name)
    if name == "restart":
        other = os.path.join(work, "slide")
        if not os.path.isdir(other):
            run(work, "slide")
        # the same run stopped at 0.5 s and restarted from its written time
        shutil.rmtree(case, ignore_errors=True)
        shutil.copytree(other, case)
        for t in foamCase.time_dirs(case):
            if float(t) > 0.5:
                shutil.rmtree(os.path.join(case, t))
        set_entry(case, "system/controlDict", "startFrom", "latestTime")
        app = foamCase.entry(case, "system/controlDict", "application")
        os.rename(os.path.join(case, "log." + app),
                  os.path.join(case, "log.first"))
        bagnold.run_app(case, app)
        ua = read_internal_field(os.path.join(case, "1", "U"))
        ub = read_internal_field(os.path.join(other, "1", "U"), len(ua))
        check("restart: max |U - U continuous| / max |U| at 1 s",
              np.abs(ua - ub).max() / np.abs(ub).max(), 1e-6)
        return
    controls = [("endTime", end)]
    if name in MAX_DELTA_T:
        controls.append(("maxDeltaT", MAX_DELTA_T[name]))
    bagnold.write_case(TUTORIAL, case, CELLS.get(name, 40), controls=controls)
    bc = ("{ type coulombFriction; mu_w %g; value uniform (0 0 0); }" % mu_w)
    for d in ("0", "0.orig"):
        set_entry(case, d + "/U", "boundaryField/bottom", bc)
    set_entry(case, "system/controlDict", "libs",
              '("libgranularRheology.so" "libgranularBoundaryConditions.so")')
    if name == "stick":
        latest, wall, cpu = bagnold.run_case(case)
        print("%s: mu_w %g, %s s in %.0f s CPU" % (name, mu_w, latest, cpu))
        # loaded by the air above it (bagnold.air_load)
        layer, _, _ = bagnold.layer_of(case, latest)
        r = bagnold.compare(layer, *bagnold.profile(case, latest))
        check("stick: L2 error of u against the Bagnold profile", r["L2"],
              1e-3)
        u0 = wall_speed(case, latest)
        # a sticking face's wall value is exactly zero (valueFraction 1)
        check("stick: base velocity (written wall value) / surface velocity",
              u0 / r["surfaceExact"], 1e-12)
        return
    # No relaxationFactors: v1912's fvMatrix::relax(), even with factor 1,
    # adds max - min of a wall's internal coefficients (the normal one of
    # a slip face) to the tangential diagonal, with the old velocity in the
    # source: a drag of mu deltaCoeffs towards the previous step's velocity
    # that held a sliding layer back (the slide case accelerated at 5 % of
    # a; a slip wall's layer likewise)
    subprocess.run(["foamDictionary", "-entry", "relaxationFactors",
                    "-remove", os.path.join(case, "system", "fvSolution")],
                   check=True, capture_output=True)
    set_entry(case, "system/controlDict", "writeInterval",
              "1" if end > 1 else "0.5")
    layer, _, _ = bagnold.layer_of(case)
    th, g = layer.theta, layer.g
    bagnold.run_app(case, "blockMesh")
    bagnold.run_app(case, "setFields")
    app = foamCase.entry(case, "system/controlDict", "application")
    log = bagnold.run_app(case, app)
    for t in window:
        bagnold.run_app(case, "postProcess", "-func", "writeCellCentres",
                        "-time", t)
    print("%s: mu_w %g, %s s (%s)" % (name, mu_w, end, log))

    a_exact = column_acceleration(case, window[1], mu_w)
    # the column's momentum over its mass (grains and air: the base carries
    # mu_w times their weight, as p measures it)
    for t1, t2 in [window]:
        a = (column_velocity(case, t2) - column_velocity(case, t1)) \
            / (float(t2) - float(t1))
        print("    %s: a over %s-%s s = %.6g m/s2, exact %.6g"
              % (name, t1, t2, a, a_exact))
        check("%s: acceleration over %s-%s s, relative error"
              % (name, t1, t2), a / a_exact - 1,
              1e-3)
    if name == "slide20":
        other = os.path.join(work, "slide")
        if not os.path.isdir(other):
            run(work, "slide")
        w20, w40 = wall_speed(case, "1"), wall_speed(other, "1")
        print("    wall velocity at 1 s: %.6g m/s (20 cells), %.6g (40)"
              % (w20, w40))
        check("slide: wall velocity at 1 s, 20 against 40 cells, relative",
              w20 / w40 - 1, 1e-2)
        return
    if name == "slide":
        _, _, u2 = layer_profile(case, window[1])
        check("slide: shear across the layer, L2 of (u - mean)/mean",
              math.sqrt(np.mean((u2 - u2.mean())**2)) / u2.mean(), 1e-3)
        return
    for t in (window[1:] if name == "shear80" else window):
        _, y, u = layer_profile(case, t)
        exact, _, _ = bagnold.layer_of(case, t, a_exact)
        s = exact.velocity(y)
        du = (u - u.mean()) - (s - s.mean())
        print("    shear at %s s: exact %.5g m/s (I_w = %.4g at the base), "
              "computed %.5g" % (t, s.max() - s.min(), 0.279 * (mu_w - 0.364)
                                 / (0.649 - mu_w), u.max() - u.min()))
        check("%s: L2 of the shear profile at %s s against the exact one"
              % (name, t), math.sqrt(np.sum(du**2) / np.sum((s - s.mean())**2)),
              1e-3 if name == "shear80" else 6e-3)


def main():
    work = sys.argv[1]
    for name in sys.argv[2:] or list(CASES):
        run(work, name)
    return CHECKS.summary()


if __name__ == "__main__":
    sys.exit(main())
