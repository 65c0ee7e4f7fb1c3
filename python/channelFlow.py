"""Steady rectilinear mu(I) flow along a periodic incline channel, solved
on its cross-section with numpy alone: an independent reference for
rotatingGranularInterFoam's side-wall channel (tests/src/granularBoundaryConditions/
coulombSideWalls.py).

For a flow u(y, z) along the slope with no cross-flow the pressure is
hydrostatic, p = rho g cos(theta) (H - y), and the momentum balance along
the slope is the nonlinear Poisson problem

    d/dy (eta du/dy) + d/dz (eta du/dz) = -rho g sin(theta),
    eta = mu(I) p_reg / sqrt(gammaDot^2 + lambda_eta^2),
    gammaDot = |grad u|,  I = d gammaDot / sqrt(p_reg/rho_p),

with the regularised mu(I) of muIRegularised (JFP friction law). Half of
the channel: y from the base (no slip) to the free surface (no stress),
z from the side wall (Coulomb friction: no slip while the no-slip stress
eta_c u_c / (dz/2) is at most mu_w p, else the stress mu_w p against the
slip) to the centre plane (symmetry). Finite volumes on the cell centres
of a uniform ny x nz grid, face viscosities the mean of the two cells',
cell gradients central (one-sided at the boundaries); Picard iterations on
eta and the stick/slip state, each linear problem solved exactly by block
tridiagonal elimination (one block per row of cells across the width).
"""
import math

import numpy as np


class Grains:
    """The regularised mu(I) of muIRegularised, JFP friction law."""

    def __init__(self, mu_s, mu_2, I0, d, rho_p, rho, lambda_eta=1e-3,
                 lambda_p=1e-3):
        self.mu_s, self.mu_2, self.I0, self.d = mu_s, mu_2, I0, d
        self.rho_p, self.rho = rho_p, rho
        self.lambda_eta, self.lambda_p = lambda_eta, lambda_p

    def eta(self, gamma, p):
        p_reg = 0.5 * (p + np.sqrt(p**2 + self.lambda_p**2))
        I = self.d * gamma / np.sqrt(p_reg / self.rho_p)
        mu = self.mu_s + (self.mu_2 - self.mu_s) * I / (self.I0 + I)
        return mu * p_reg / np.sqrt(gamma**2 + self.lambda_eta**2)


def _block_tridiagonal(lower, diag, upper, rhs):
    """Solve the block tridiagonal system: block rows i, lower[i] couples
    row i to i-1, upper[i] to i+1 (nz x nz each), rhs (ny, nz)."""
    n = len(diag)
    c, d = [None] * n, [None] * n
    m = diag[0]
    c[0] = np.linalg.solve(m, upper[0]) if n > 1 else None
    d[0] = np.linalg.solve(m, rhs[0])
    for i in range(1, n):
        m = diag[i] - lower[i] @ c[i - 1]
        if i < n - 1:
            c[i] = np.linalg.solve(m, upper[i])
        d[i] = np.linalg.solve(m, rhs[i] - lower[i] @ d[i - 1])
    x = np.empty_like(rhs)
    x[-1] = d[-1]
    for i in range(n - 2, -1, -1):
        x[i] = d[i] - c[i] @ x[i + 1]
    return x


def solve(theta, g, H, half_width, mu_w, grains, ny, nz, tol=1e-9,
          max_iter=5000, relax=0.7):
    """The steady flow on ny x nz cells. Returns (y, z, u, info): cell
    centre coordinates (1D), u[ny, nz], and a dict with the iterations,
    the last relative change and the fraction of wall faces sliding."""
    dy, dz = H / ny, half_width / nz
    y = (np.arange(ny) + 0.5) * dy
    z = (np.arange(nz) + 0.5) * dz
    rho = grains.rho
    p = rho * g * math.cos(theta) * (H - y)[:, None] * np.ones((1, nz))
    p_wall = p[:, 0]
    source = rho * g * math.sin(theta) * dy * dz
    u = np.zeros((ny, nz))
    sliding = np.zeros(ny, dtype=bool)
    eta_prev = np.ones((ny, nz))
    change = float("inf")
    for it in range(1, max_iter + 1):
        # cell gradients, Gauss linear: (face value above - below) / size,
        # the face values the means of two cells, on the boundaries the
        # base's 0, the top's and the centre's own cell value (no stress,
        # symmetry) and the wall value (0 sticking; sliding, the value that
        # carries mu_w p through the half cell: u_c - mu_w p (dz/2)/eta_c)
        fy = np.vstack([np.zeros((1, nz)), 0.5 * (u[1:] + u[:-1]), u[-1:]])
        uy = (fy[1:] - fy[:-1]) / dy
        u_wall = np.where(sliding, u[:, 0] - np.sign(u[:, 0]) * mu_w * p_wall
                          * 0.5 * dz / eta_prev[:, 0], 0.0)
        fz = np.hstack([u_wall[:, None], 0.5 * (u[:, 1:] + u[:, :-1]),
                        u[:, -1:]])
        uz = (fz[:, 1:] - fz[:, :-1]) / dz
        eta = grains.eta(np.hypot(uy, uz), p)
        eta_prev = eta
        # face viscosities
        ey = 0.5 * (eta[1:] + eta[:-1])             # between rows
        ez = 0.5 * (eta[:, 1:] + eta[:, :-1])       # between columns
        # stick/slip of the wall faces from the current u
        tau0 = eta[:, 0] * np.abs(u[:, 0]) / (0.5 * dz)
        sliding = (tau0 > mu_w * p_wall) & (p_wall > 0)
        lower, diag, upper = [], [], []
        rhs = np.full((ny, nz), source)
        for i in range(ny):
            D = np.zeros((nz, nz))
            # across the width, within the row
            cz = ez[i] * dy / dz
            idx = np.arange(nz - 1)
            D[idx, idx] += cz
            D[idx + 1, idx + 1] += cz
            D[idx, idx + 1] -= cz
            D[idx + 1, idx] -= cz
            # the wall face
            if sliding[i]:
                rhs[i, 0] -= np.sign(u[i, 0]) * mu_w * p_wall[i] * dy
            else:
                D[0, 0] += eta[i, 0] * dy / (0.5 * dz)
            # between rows
            L = np.zeros((nz, nz))
            U = np.zeros((nz, nz))
            if i > 0:
                cy = ey[i - 1] * dz / dy
                D[np.arange(nz), np.arange(nz)] += cy
                L[np.arange(nz), np.arange(nz)] = -cy
            else:
                D[np.arange(nz), np.arange(nz)] += eta[0] * dz / (0.5 * dy)
            if i < ny - 1:
                cy = ey[i] * dz / dy
                D[np.arange(nz), np.arange(nz)] += cy
                U[np.arange(nz), np.arange(nz)] = -cy
            lower.append(L)
            diag.append(D)
            upper.append(U)
        u_new = _block_tridiagonal(lower, diag, upper, rhs)
        change = np.abs(u_new - u).max() / max(np.abs(u_new).max(), 1e-30)
        u = relax * u_new + (1 - relax) * u
        if change < tol:
            break
    return y, z, u, {"iterations": it, "change": change,
                     "sliding": float(sliding.mean())}
