#!/usr/bin/python3
"""test_neumann_err_mp.py - spectrum.neumann_err_mp: the neumann dispersion relation's error bounds are bounds, and
its contour holds the unstable roots of high n.

For points of the (zeta, kappa) plane of test_neumann_plane.c where the roots are small against kappa or against
E/eta (the band of rounding noise about a root of the double-precision dispersion function is then wide: before,
31 of 756 roots there were further from the converged Galerkin value than their `err`, by up to 220 times), the
roots of `spectrum --solver exact` are compared with the roots of the same scaled dispersion function Dh
(src/spectrum/exact.c, MODEL.md) evaluated by mpmath at 40 digits for the double inputs the program reads,
each found by mpmath's findroot from the program's value (which must move it by less than max(1e-8, 10 err)
relative, i.e. stay on that root; a nearly double root is flagged with err ~ 1e-7).  Each root's actual relative error must not exceed its `err`.  mpmath's root is exact to
~1e-35, so the check is of the bound alone; the relation itself is checked against the Galerkin pencil by
spectrum.neumann_plane.
usage: test_neumann_err_mp.py path/to/growphase"""
import json
import subprocess
import sys

import mpmath as mp

mp.mp.dps = 40
gp = sys.argv[1]


def run(*args):
    p = subprocess.run([gp, "spectrum", *args, "--json"], capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit("FAIL %s: exit %d: %s" % (args, p.returncode, p.stderr))
    return json.loads(p.stdout)


def dh_of(zeta, kappa, E=1, eta=1, gamma=1, L0=10, D=0.1, rho0=1, rho_hat=1.5, rho_s=1):
    zeta, kappa, E, L0, D = (mp.mpf(float(x)) for x in (zeta, kappa, E, L0, D))
    f = lambda r: r * (rho_hat - r) / (r * r + rho_s * rho_s)
    f0, df0 = f(mp.mpf(rho0)), mp.diff(f, mp.mpf(rho0))
    lam = E / (E - zeta * f0)
    P0, Ge, gl, Cz = E / lam ** 2, eta / lam, gamma * lam, zeta * df0

    def dh(mu):
        G = P0 + mu * Ge
        m0 = gl * mu / G
        m1, m2 = m0 * Cz, lam * rho0 * mu / (D * G)
        m3 = (lam / D) * ((mu + kappa) * lam + rho0 * mu * Cz / G)
        half, mid = (m0 - m3) / 2, (m0 + m3) / 2
        delta = mp.sqrt(half * half + m1 * m2)
        nu1, nu2 = mid + delta, mid - delta
        z1, z2 = mp.sqrt(nu1), mp.sqrt(nu2)
        A, B = -half - delta, -half + delta
        t1, t2 = mp.tanh(z1 * L0) / z1, mp.tanh(z2 * L0) / z2
        s12 = 1 / (mp.cosh(z1 * L0) * mp.cosh(z2 * L0))
        return 2 * A * B * (1 - s12) - A * A * t1 * (nu2 * t2) - B * B * (nu1 * t1) * t2

    return dh


bad = n = 0
worst = 0.0
points = [(z, k, ()) for z in ("1.1", "1.375", "1.65", "2.2", "2.475", "2.75", "3.025", "3.3") for k in ("3", "10", "30", "100")]
points += [("0.825", "0", ()), ("1.925", "0.01", ()), ("2", "0.1", ("D=1", "L0=40")), ("12", "30", ("E=3.5",)),
           ("3.6", "100", ())]
for zeta, kappa, extra in points:
    kw = dict(x.split("=") for x in extra)
    d = run("zeta=" + zeta, "kappa=" + kappa, "rho_bc=neumann", *extra, "--solver", "exact")
    dh = dh_of(zeta, kappa, **kw)
    for e in d["eigenvalues"]:
        z = mp.mpc(e["re"], e["im"])
        try:
            r = mp.findroot(dh, z, tol=mp.mpf(10) ** -70, maxsteps=80, verify=False)
        except (ValueError, ZeroDivisionError) as ex:
            print("FAIL zeta %s kappa %s %s root %s: findroot: %s" % (zeta, kappa, extra, z, ex))
            bad += 1
            continue
        if abs(r - z) > max(1e-8, 10 * e["err"]) * abs(r):
            print("FAIL zeta %s kappa %s %s root %s: findroot went to another root %s" % (zeta, kappa, extra, z, r))
            bad += 1
            continue
        act = float(abs(r - z) / abs(r))
        n += 1
        worst = max(worst, act / e["err"])
        if not act <= e["err"]:
            bad += 1
            print("FAIL zeta %s kappa %s %s root %.17g%+.3gi: actual error %.2e > err %.2e" %
                  (zeta, kappa, " ".join(extra), e["re"], e["im"], act, e["err"]))
# Completeness: the least-stable root where the unstable band lies at high n, beyond the estimates' degree
# (zeta 3.7, kappa 1: the pair 0.196 +- 0.191i at n = 75; the relation's contour held only the roots refined from
# p = 40 and the default certified a stable spectrum, -4.2e-5 first).  The default (whatever method it takes) must
# agree with the poly Galerkin family at N = 256 (checked at 512, another discretisation) on the least-stable
# value within the sum of their err, and on `stable` (the values there are members of nearly double pairs, 1e-13
# apart, so findroot from one may land on the other: no mpmath check of them).
for zeta, kappa in (("3.7", "1"), ("3.6", "1"), ("3.5", "0.3")):
    d = run("zeta=" + zeta, "kappa=" + kappa, "rho_bc=neumann")
    g = run("zeta=" + zeta, "kappa=" + kappa, "rho_bc=neumann", "--family", "poly", "--basis", "256", "--modes", "6")
    e, f = d["eigenvalues"][0], g["eigenvalues"][0]
    z, w = complex(e["re"], abs(e["im"])), complex(f["re"], abs(f["im"]))
    ok = abs(z - w) <= (e["err"] + f["err"]) * abs(w) and d["stable"] == g["stable"] and e["resolved"]
    n += 1
    bad += not ok
    print("%s zeta %s kappa %s: default (%s) %.15g%+.15gi err %.1e stable %s; poly N=256 %.15g%+.15gi err %.1e stable %s"
          % ("ok" if ok else "FAIL", zeta, kappa, d["method"], z.real, z.imag, e["err"], d["stable"], w.real, w.imag,
             f["err"], g["stable"]))
print("%s: %d roots, %d with actual error above err (largest actual/err %.3g)" % ("PASS" if bad == 0 else "FAIL", n,
                                                                                  bad, worst))
sys.exit(1 if bad else 0)
