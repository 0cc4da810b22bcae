#!/usr/bin/python3
"""Independent reference for tests/stepper: the paper's own Eulerian form (Sec. S3),
mapped to s = (x + L/2)/L in [0, 1], discretised by Chebyshev collocation and
integrated with scipy's DOP853 at rtol 1e-12.  Nothing is shared with the C code:
not the material coordinate, not the mesh, not the time integrator.

  u_t|_s + u_s (v - L'(s - 1/2))/L = v
  gamma v = (1/L) d_s[(E/L) u_s + (eta/L) v_s - zeta f(rho)],  stress = sigma_b at s = 0, 1
  rho_t|_s + rho_s (v - L'(s - 1/2))/L = -rho v_s/L + kappa rho (1 - rho/rho0) + (D/L^2) rho_ss
  L' = v(1) - v(0)

Usage: reference_eulerian.py  (prints the L(t) values pasted into test_stepper.c)
"""
import numpy as np
from scipy.integrate import solve_ivp


def cheb(N):
    x = np.cos(np.pi * np.arange(N + 1) / N)
    c = np.hstack([2, np.ones(N - 1), 2]) * (-1) ** np.arange(N + 1)
    X = np.tile(x, (N + 1, 1)).T
    dX = X - X.T
    D = np.outer(c, 1 / c) / (dX + np.eye(N + 1))
    D = D - np.diag(D.sum(axis=1))
    return D, x


def run(sigma_b=None, zeta=None, E=1.0, eta=1.0, gamma=1.0, L0=10.0, kappa=1.0, D=0.1,
        rho0=1.0, rho_hat=1.5, rho_s=1.0, bc="rho0", N=48, times=(5.0, 10.0, 20.0)):
    Dz, z = cheb(N)
    s = (1 - z[::-1]) / 2  # increasing s in [0, 1]... reorder so s[0] = 0
    s = (z[::-1] + 1) / 2
    Dz = Dz[::-1, ::-1]
    Ds = 2 * Dz
    Dss = Ds @ Ds
    n = N + 1
    active = zeta is not None
    sb = 0.0 if active else sigma_b

    def f(r):
        return r * (rho_hat - r) / (r * r + rho_s * rho_s)

    def velocity(u, L, rho):
        # eta/L^2 v_ss - gamma v = -(E/L^2) u_ss + (zeta/L) f_s
        A = eta / L**2 * Dss - gamma * np.eye(n)
        b = -(E / L**2) * (Dss @ u)
        if active:
            b = b + zeta / L * (Ds @ f(rho))
        # stress rows: (E/L) u_s + (eta/L) v_s - zeta f = sb
        for i in (0, n - 1):
            A[i, :] = eta / L * Ds[i, :]
            b[i] = sb - E / L * (Ds[i, :] @ u) + (zeta * f(rho[i]) if active else 0.0)
        return np.linalg.solve(A, b)

    # neumann: rho_0 and rho_N from Ds[0] rho = Ds[N] rho = 0 given the interior values
    Bn = np.array([[Ds[0, 0], Ds[0, -1]], [Ds[-1, 0], Ds[-1, -1]]])

    def neumann_ends(rho):
        r = rho.copy()
        rhs_ = -np.array([Ds[0, 1:-1] @ r[1:-1], Ds[-1, 1:-1] @ r[1:-1]])
        r[0], r[-1] = np.linalg.solve(Bn, rhs_)
        return r

    def rhs(t, y):
        u = y[:n]
        L = y[n]
        rho = y[n + 1:] if active else None
        if active and D > 0 and bc == "neumann":
            rho = neumann_ends(rho)
        v = velocity(u, L, rho)
        Ld = v[-1] - v[0]
        adv = (v - Ld * (s - 0.5)) / L
        du = v - (Ds @ u) * adv
        out = [du, [Ld]]
        if active:
            dr = -(Ds @ rho) * adv - rho * (Ds @ v) / L + kappa * rho * (1 - rho / rho0) + D / L**2 * (Dss @ rho)
            if D > 0 and bc in ("rho0", "zero"):
                dr[0] = dr[-1] = 0.0
            elif D > 0:  # neumann: the end values are not unknowns but follow from rho_s = 0 (below)
                dr[0] = dr[-1] = 0.0
            out.append(dr)
        return np.concatenate(out)

    y0 = [np.zeros(n), [L0]]
    if active:
        r0 = np.full(n, rho0)
        if D > 0 and bc == "zero":
            raise SystemExit("rho_bc = zero has no uniform initial state compatible with collocation here")
        y0.append(r0)
    y0 = np.concatenate(y0)
    sol = solve_ivp(rhs, (0, max(times)), y0, method="DOP853", rtol=1e-12, atol=1e-13, t_eval=times)
    return sol.y[n]


if __name__ == "__main__":
    for name, kw in [("imposed-determinate", dict(sigma_b=0.5)),
                     ("imposed-indeterminate", dict(sigma_b=1.5)),
                     ("imposed-threshold", dict(sigma_b=1.0)),
                     ("S1 (zeta=2, kappa=1)", dict(zeta=2.0)),
                     ("S1, rho_bc = neumann", dict(zeta=2.0, bc="neumann")),
                     ]:
        for N in (32, 48):
            L = run(N=N, **kw)
            print(name, "N=%d" % N, " ".join("%.15g" % v for v in L))
