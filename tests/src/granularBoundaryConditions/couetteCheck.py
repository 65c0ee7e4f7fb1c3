"""Check a plane Couette run (see couetteCase) against the exact profile.

    couetteCheck.py CASE TIME LAMBDA

LAMBDA is the bottom wall's slip length in metres, the word inf (full slip)
or beta=B for partialSlip with valueFraction B, whose slip length is
delta (1 - B)/B with delta the wall-to-cell-centre distance. The exact
steady profile with H = 1 m, U0 = 1 m/s is u(y) = U0 (y + lambda)/(H + lambda)
(u = U0 for full slip). Prints "name value" lines:

    uWall           mean x velocity on the bottom wall faces
    delta           wall-normal distance of the first cell centre
    lambda          the slip length used for the exact solution
    wallSpread      max - min of the wall x velocity over the faces / U0
    wallExactError  |uWall - U0 lambda/(H + lambda)| / U0
    navierError     |uWall - lambda du/dy| / uWall, du/dy fitted to the
                    cell values (for full slip: |du/dy| H / U0)
    profileError    max |u - u_exact| / U0 over the cells
    valueVsAverage  |written wall value - patchAverage| / U0 (0 if no
                    value is written, as for partialSlip: then uWall is the
                    patchAverage function object's area average)
    normalVelocity  max |u_y| over cells and wall faces / U0
"""
import os
import re
import sys

import numpy as np

# The project's field reader (python/foamFields.py)
sys.path.insert(0, os.path.join(os.environ["RGIF_PROJECT_DIR"], "python"))
from foamFields import read_internal_field  # noqa: E402

H, U0 = 1.0, 1.0
_VEC = r"\(\s*([-+0-9.eE]+)\s+([-+0-9.eE]+)\s+([-+0-9.eE]+)\s*\)"


def patch_vectors(path, patch):
    """Vector values of a patch's 'value' entry in an ASCII field file."""
    with open(path) as f:
        text = f.read()
    body = text[text.index("boundaryField"):]
    m = re.search(r"\n\s*" + patch + r"\s*\n\s*\{", body)
    if not m:
        raise ValueError(f"{path}: no patch {patch}")
    block = body[m.end():body.index("}", m.end())]
    m = re.search(r"value\s+uniform\s+" + _VEC, block)
    if m:
        return np.array([[float(x) for x in m.groups()]])
    m = re.search(r"value\s+nonuniform\s+List<vector>\s*(\d+)\s*\(", block)
    if not m:
        return None
    n = int(m.group(1))
    values = np.array(re.findall(_VEC, block[m.end():]), dtype=float)
    if values.shape != (n, 3):
        raise ValueError(f"{path}: patch {patch}: read {values.shape}, expected {n}")
    return values


def patch_average(case, time, patch):
    """Area average of U on the patch written by the patchAverage function
    object (postProcess -func 'patchAverage(name=PATCH,U)')."""
    path = os.path.join(case, "postProcessing", f"patchAverage(name={patch},U)",
                        time, "surfaceFieldValue.dat")
    with open(path) as f:
        for line in f:
            if not line.startswith("#") and line.split():
                m = re.search(_VEC, line)
                if m and float(line.split()[0]) == float(time):
                    return np.array([float(x) for x in m.groups()])
    raise ValueError(f"{path}: no average at time {time}")


def main():
    case, time, lam = sys.argv[1], sys.argv[2], sys.argv[3]
    U = read_internal_field(os.path.join(case, time, "U"))
    C = read_internal_field(os.path.join(case, time, "C"))
    Uw = patch_vectors(os.path.join(case, time, "U"), "bottom")
    Uavg = patch_average(case, time, "bottom")
    if Uw is None:
        # partialSlip writes no value: use OpenFOAM's evaluated patch average
        Uw = Uavg[np.newaxis, :]
        written = False
    else:
        written = True
    Cw = patch_vectors(os.path.join(case, time, "C"), "bottom")

    y = C[:, 1]
    u = U[:, 0]
    yWall = Cw[:, 1].mean()
    delta = y.min() - yWall
    if abs(yWall) > 1e-12:
        raise ValueError(f"bottom wall not at y = 0 ({yWall})")

    if lam == "inf":
        lamValue = np.inf
    elif lam.startswith("beta="):
        beta = float(lam[5:])
        lamValue = delta*(1 - beta)/beta
    else:
        lamValue = float(lam)

    if np.isinf(lamValue):
        uExact = np.full_like(y, U0)
        uWallExact = U0
    else:
        uExact = U0*(y + lamValue)/(H + lamValue)
        uWallExact = U0*lamValue/(H + lamValue)

    uWall = Uw[:, 0].mean()
    slope = np.polyfit(y, u, 1)[0]
    if np.isinf(lamValue):
        navier = abs(slope)*H/U0
    elif lamValue == 0:
        navier = abs(uWall)/U0
    else:
        navier = abs(uWall - lamValue*slope)/abs(uWall)

    out = {
        "uWall": uWall,
        "delta": delta,
        "lambda": lamValue,
        "wallSpread": (Uw[:, 0].max() - Uw[:, 0].min())/U0,
        "wallExactError": abs(uWall - uWallExact)/U0,
        "navierError": navier,
        "profileError": np.abs(u - uExact).max()/U0,
        "valueVsAverage": (np.abs(Uw.mean(axis=0) - Uavg).max()/U0
                           if written else 0.0),
        "normalVelocity": max(np.abs(U[:, 1]).max(), np.abs(Uw[:, 1]).max())/U0,
    }
    for k, v in out.items():
        print(f"{k} {v:.10g}")


if __name__ == "__main__":
    main()
