#!/usr/bin/python3
"""test_clusters_c095.py - spectrum.clusters_c095: the default `spectrum` at c = zeta f(rho0)/E >= 0.95, where the
unstable modes crowd into clusters, against independent references.

rho_bc = rho0 (zeta 3.8 = c 0.95, kappa 0; zeta 3.9 = c 0.975, kappa 0.1): the reference is the 2x2 system of
MODEL.md for every mode n = 1..NREF, for the double inputs the program reads, its eigenvalues by mpmath at 40 digits (NREF = 4000 is several times the
unstable band's reach, n ~ 14/(1 - c) = 570 at c 0.975; 12000 at c = 0.99875); the default's K least-stable values must equal the K
largest of the reference to 1e-10 relative (the default's tol), each with err >= its actual error, resolved,
and with the reference's mode index n (the members of a cluster are 1e-5 .. 1e-4 apart, far above 1e-10).

rho_bc = neumann (zeta 3.8, kappa 0): the cluster near re = 1.078 (members 1e-6 .. 2e-4 apart) and the near-double
root at 1.4613, where the exact relation cannot certify its roots: the default's ladder must certify every value
(it goes on past the dense solver's dimension 512 with ARPACK on the band form of the poly pencil), and each
value must agree with a forced poly N = 640 (another discretisation) within the sum of their err, with the
same mode index.
usage: test_clusters_c095.py path/to/growphase"""
import json
import subprocess
import sys

import mpmath as mp

mp.mp.dps = 40
NREF = 4000
gp = sys.argv[1]
bad = 0


def run(*args):
    p = subprocess.run([gp, "spectrum", *args, "--json"], capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit("FAIL %s: exit %d: %s" % (args, p.returncode, p.stderr))
    return json.loads(p.stdout)


def rho0_reference(zeta, kappa, nref, E=1, eta=1, gamma=1, L0=10, D=0.1, rho0=1, rho_hat=1.5, rho_s=1):
    # the doubles the program reads (3.8 is 3.79999999999999982...; 1 - c = 0.05 amplifies that 20x in lambda*)
    zeta, kappa, D, rho_hat = mp.mpf(float(zeta)), mp.mpf(float(kappa)), mp.mpf(D), mp.mpf(rho_hat)
    f = lambda r: r * (rho_hat - r) / (r * r + rho_s * rho_s)
    f0, df0 = f(mp.mpf(rho0)), mp.diff(f, mp.mpf(rho0))
    lam = E / (E - zeta * f0)
    out = []
    for n in range(1, nref + 1):
        k = n * mp.pi / L0
        G = gamma * lam + eta * k * k / lam
        P, Q = E * k * k / lam ** 2, zeta * df0 * k
        kD, c = kappa + D * k * k / lam ** 2, rho0 * k / lam
        a11, a12, a21, a22 = -P / G, -Q / G, -c * P / G, -c * Q / G - kD
        tr, sq = a11 + a22, mp.sqrt(mp.mpc((a11 - a22) ** 2 + 4 * a12 * a21))
        out += [((tr + sq) / 2, n), ((tr - sq) / 2, n)]
    out.sort(key=lambda t: (-t[0].real, -t[0].imag))
    return out


# zeta 3.995 (c 0.99875): the least-stable mode is n = 4740; the closed form searched n <= 4 K + 2000 before and
# returned n = 2008 (re 0.603 for 1.102) as certified
for zeta, kappa, K, nref in (("3.8", "0", 6, NREF), ("3.9", "0.1", 12, NREF), ("3.995", "0.1", 2, 12000)):
    d = run("zeta=" + zeta, "kappa=" + kappa, "--modes", str(K))
    ref = rho0_reference(zeta, kappa, nref)
    for j, e in enumerate(d["eigenvalues"]):
        mu, (want, n) = complex(e["re"], e["im"]), ref[j]
        err = abs(mp.mpc(mu) - want) / abs(want)
        ok = err <= 1e-10 and e["resolved"] and e["err"] >= err and e["mode_index"] == n
        if not ok:
            bad += 1
        print("%s zeta %s kappa %s: %s %.16g%+.16gi n = %s vs reference %s n = %d: rel. error %.1e (err %.1e)" % (
            "PASS" if ok else "FAIL", zeta, kappa, d["method"], mu.real, mu.imag, e["mode_index"],
            mp.nstr(want, 17), n, float(err), e["err"]))

# zeta 3.9999 (c 0.999975): the least stable are n ~ 237000, where the closed form's rounding bound (5e-10) is
# above tol and every basis is far too small: the default fell back on the poly ladder, whose window (n <= ~400)
# holds only stable modes, and returned re = -1.5e-15, "stable" - the unstable tissue called stable.  Now it must
# keep the closed form's values (flagged if err > tol), each within its err of the reference, and stable = false.
# The reference: the top of the 2x2 systems' largest root over n, found on a geometric grid of n and then over
# every integer within 3000 of the best.
def top_modes(zeta, kappa, K, E=1, eta=1, gamma=1, L0=10, D=0.1, rho0=1, rho_hat=1.5, rho_s=1):
    mp.mp.dps = 30
    zeta, kappa, D, rho_hat = mp.mpf(float(zeta)), mp.mpf(float(kappa)), mp.mpf(D), mp.mpf(rho_hat)
    f = lambda r: r * (rho_hat - r) / (r * r + rho_s * rho_s)
    f0, df0 = f(mp.mpf(rho0)), mp.diff(f, mp.mpf(rho0))
    lam = E / (E - zeta * f0)

    def top(n):
        k = n * mp.pi / L0
        G = gamma * lam + eta * k * k / lam
        P, Q = E * k * k / lam ** 2, zeta * df0 * k
        kD, c = kappa + D * k * k / lam ** 2, rho0 * k / lam
        a11, a12, a21, a22 = -P / G, -Q / G, -c * P / G, -c * Q / G - kD
        tr, sq = a11 + a22, mp.sqrt(mp.mpc((a11 - a22) ** 2 + 4 * a12 * a21))
        return (tr + sq) / 2
    grid = sorted({int(round(10 ** (7 * i / 4000.0))) for i in range(4001)})
    best = max(grid, key=lambda n: top(n).real)
    vals = [(top(n), n) for n in range(max(1, best - 3000), best + 3001)]
    vals.sort(key=lambda t: -t[0].real)
    mp.mp.dps = 40
    return vals[:K + 20]


d = run("zeta=3.9999", "kappa=0.1", "--modes", "4")
ref = top_modes("3.9999", "0.1", 4)
ok = d["method"] == "closed_form" and d["stable"] is False
bad += not ok
print("%s zeta 3.9999 kappa 0.1: method %s, stable %s (want closed_form, false)" % (
    "PASS" if ok else "FAIL", d["method"], d["stable"]))
for j, e in enumerate(d["eigenvalues"]):
    mu, (want, n) = complex(e["re"], e["im"]), ref[j]
    err = abs(mp.mpc(mu) - want) / abs(want)
    # members of the cluster are ~1e-11 apart, below err: the mode must be one whose value is within err of mu
    near = [m for (v, m) in ref if abs(mp.mpc(mu) - v) / abs(v) <= e["err"]]
    ok = err <= e["err"] and e["mode_index"] in near and e["resolved"] == (e["err"] <= 1e-10)
    bad += not ok
    print("%s zeta 3.9999 kappa 0.1: %.16g n = %d vs reference %s n = %d: rel. error %.1e (err %.1e, %s)" % (
        "PASS" if ok else "FAIL", mu.real, e["mode_index"], mp.nstr(want, 17), n, float(err), e["err"],
        "resolved" if e["resolved"] else "unresolved"))

# A Galerkin window that does not reach a locally unstable band: neumann (zeta 3.995) and two nearly equal parts
# (zeta 3.9999) have, in their interiors, the homogeneous rho0 tissue's modes; the reference above puts its least
# stable at n ~ 4740 (re 1.10) and n ~ 237000 (re 1.1055, computed here again for the left part: L_l0 = 5,
# E_l = 1), far beyond the poly ladder's reach N/2 <= 384.  poly N = 768 said "stable" at re = -1.9e-10 and
# the two-part pencil "stable" at re = -4.4e-15, certified.  Now: stable is not true, no value is certified
# (they are a window, not the least stable), and `tried` says why.
for args, zeta, L0 in ((("zeta=3.995", "kappa=0.1", "rho_bc=neumann", "--modes", "2"), "3.995", 10),
                       (("zeta=3.9999", "kappa=0.1", "E_l=1", "E_r=1.0001", "L_l0=5", "L_r0=5", "--modes", "2"),
                        "3.9999", 5)):
    d = run(*args)
    top = top_modes(zeta, "0.1", 1, L0=L0)[0]
    reach = (d.get("N") or 0) / 2
    ok = (top[0].real > 0 and top[1] > reach and d["stable"] is not True and
          not any(e["resolved"] for e in d["eigenvalues"]) and "locally unstable" in d["tried"])
    bad += not ok
    print("%s %s: method %s N = %s, stable %s, resolved %s; the rho0 tissue's least stable re = %s at n = %d "
          "(reach N/2 = %g)" % ("PASS" if ok else "FAIL", " ".join(args), d["method"], d.get("N"), d["stable"],
                                [e["resolved"] for e in d["eigenvalues"]], mp.nstr(top[0].real, 8), top[1], reach))

d = run("zeta=3.8", "kappa=0", "rho_bc=neumann")
unres = [e for e in d["eigenvalues"] if not e["resolved"]]
print("neumann zeta 3.8 kappa 0: %s, N = %s, %d unresolved" % (d["method"], d.get("nbasis"), len(unres)))
if unres:
    print("FAIL the default leaves %d unresolved (its ladder goes on with ARPACK on the band form past dimension 512)"
          % len(unres))
    bad += 1
# an independent discretisation: poly N = 640 (check 1280), forced, against the default's N (a power of 2 times 24)
big = run("zeta=3.8", "kappa=0", "rho_bc=neumann", "--family", "poly", "--basis", "640", "--solver", "arpack")
# one to one, by rank (both lists are the K least stable, in the same order; the near-double root's two members
# are 3e-13 apart, so nearest-value matching could pair both with one)
for e, near in zip(d["eigenvalues"], big["eigenvalues"]):
    diff = abs(complex(near["re"], near["im"]) - complex(e["re"], e["im"])) / abs(complex(near["re"], near["im"]))
    bound = (e["err"] or float("inf")) + (near["err"] or float("inf"))
    ok = diff <= bound and near["resolved"] and e["mode_index"] == near["mode_index"]
    bad += not ok
    print("%s default %.16g n = %d (err %.1e) vs poly N = 640: %.16g n = %d (err %.1e, %s): diff %.1e <= %.1e" % (
        "PASS" if ok else "FAIL", e["re"], e["mode_index"], e["err"], near["re"], near["mode_index"], near["err"],
        "resolved" if near["resolved"] else "unresolved", diff, bound))
print("%d failure(s)" % bad)
sys.exit(1 if bad else 0)
