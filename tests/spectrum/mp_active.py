"""mp_active.py - the rho0 tissue's 2x2 mode systems of MODEL.md by mpmath, exact for the double inputs the
program reads (each input rounded to a double first): the reference of spectrum.clusters_c095 and
spectrum.threshold_err_mp (imported from the tests' own folder)."""
import mpmath as mp


def f_df(rho0, rho_hat, rho_s):
    """f(rho0) and f'(rho0) of the regulation f(rho) = rho (rho_hat - rho)/(rho^2 + rho_s^2)."""
    r, h, rs = (mp.mpf(float(x)) for x in (rho0, rho_hat, rho_s))
    f0 = r * (h - r) / (r * r + rs * rs)
    df0 = (h * (rs * rs - r * r) - 2 * r * rs * rs) / (r * r + rs * rs) ** 2
    return f0, df0


def mode_roots(zeta, kappa, E=1, eta=1, gamma=1, L0=10, D=0.1, rho0=1, rho_hat=1.5, rho_s=1):
    """(roots, c): roots(n) gives the two eigenvalues of mode n (k = n pi/L0), the larger real part first;
    c = zeta f(rho0)/E."""
    zeta, kappa, E, eta, gamma, L0, D, r = (mp.mpf(float(x)) for x in (zeta, kappa, E, eta, gamma, L0, D, rho0))
    f0, df0 = f_df(rho0, rho_hat, rho_s)
    lam = E / (E - zeta * f0)

    def roots(n):
        k = n * mp.pi / L0
        G = gamma * lam + eta * k * k / lam
        P, Q = E * k * k / lam ** 2, zeta * df0 * k
        kD, c = kappa + D * k * k / lam ** 2, r * k / lam
        a11, a12, a21, a22 = -P / G, -Q / G, -c * P / G, -c * Q / G - kD
        tr, sq = a11 + a22, mp.sqrt(mp.mpc((a11 - a22) ** 2 + 4 * a12 * a21))
        return (tr + sq) / 2, (tr - sq) / 2

    return roots, zeta * f0 / E
