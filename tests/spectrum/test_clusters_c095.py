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

from mp_active import mode_roots

mp.mp.dps = 40
NREF = 4000
gp = sys.argv[1]
bad = 0


def run(*args):
    p = subprocess.run([gp, "spectrum", *args, "--json"], capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit("FAIL %s: exit %d: %s" % (args, p.returncode, p.stderr))
    return json.loads(p.stdout)


mode_ref = mode_roots  # (roots, c): the 2x2 systems by mpmath (mp_active.py)


def rho0_reference(zeta, kappa, nref, **kw):
    # every mode n = 1..nref, both roots, least stable first
    roots, _ = mode_ref(zeta, kappa, **kw)
    out = []
    for n in range(1, nref + 1):
        out += [(v, n) for v in roots(n)]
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

# Near c -> 1 (c = 0.999 .. 0.9999975): the least stable are n ~ 14/(1 - c) (237000 at zeta 3.9999, 2.37e6 at
# 3.99999).  History: the closed form's bound was 5.1e-10 there (above tol: the values were flagged), its larger
# root came from det over the cancelling smaller one (3.7e-12 off), and at zeta 3.99999 kappa 0.1 its mode
# search gave up (bound past n = 1e7) and returned modes 1..3.  Now: every value certified (err <= 1e-10),
# each within its err of the 40-digit value of its own mode, and the K values are the K largest over all
# modes.  The reference: the largest root of the 2x2 system over continuous n, located on a geometric grid
# over 1..1e8 (one band) and refined by golden-section search, then every integer within 400 of the top; f and
# f' of the double inputs exactly (rho_hat = 1.7, rho0 = 0.9: f(rho0) = 0.3977900552486... is not a short
# binary fraction, so the double f(rho0) carries a rounding that lambda* = E/(E - s) amplifies by 1/(1 - c)).
def top_ref(roots, K):
    top = lambda n: roots(n)[0].real
    grid = [10 ** (8 * i / 2000.0) for i in range(2001)]
    vals = [top(n) for n in grid]
    b = max(range(len(grid)), key=lambda i: vals[i])
    lo, hi = grid[max(b - 1, 0)], grid[min(b + 1, len(grid) - 1)]
    g = (mp.sqrt(5) - 1) / 2
    for _ in range(80):
        m1, m2 = hi - g * (hi - lo), lo + g * (hi - lo)
        if top(m1) >= top(m2):
            hi = m2
        else:
            lo = m1
    best = int(round((lo + hi) / 2))
    out = []
    for n in range(max(1, best - 400), best + 401):
        out += [(v, n) for v in roots(n)]
    out.sort(key=lambda t: (-t[0].real, -t[0].imag))
    return out[:K], best


NEAR1 = [("3.996", "0.1", {}), ("3.99996", "0.1", {}), ("3.9999", "0.1", {}), ("3.9999", "1", {}),
         ("3.99999", "0.1", {}), ("3.99999", "1", {})]
for c in ("0.999", "0.99999"):
    for kap in ("0.1", "0.3", "1"):
        NEAR1.append(("%.17g" % (float(c) / (0.9 * 0.8 / 1.81)), kap, {"rho_hat": "1.7", "rho0": "0.9"}))
for zeta, kappa, extra in NEAR1:
    K = 4
    args = ["zeta=" + zeta, "kappa=" + kappa] + ["%s=%s" % kv for kv in extra.items()]
    d = run(*args, "--modes", str(K))
    roots, c = mode_ref(zeta, kappa, **{k: float(v) for k, v in extra.items()})
    ref, best = top_ref(roots, K)
    want = ref[0][0].real < 0  # stable (kappa 1 at rho_hat 1.7: the smaller roots then need a relative bound)
    ok = d["method"] == "closed_form" and d["stable"] is want
    bad += not ok
    print("%s %s (c = 1 - %.2g): method %s, stable %s (want closed_form, %s); the top over continuous n at %d" % (
        "PASS" if ok else "FAIL", " ".join(args), float(1 - c), d["method"], d["stable"], want, best))
    for j, e in enumerate(d["eigenvalues"]):
        mu = mp.mpc(complex(e["re"], e["im"]))
        own = min(roots(e["mode_index"]), key=lambda v: abs(v - mu))
        act = abs(mu - own) / abs(own)
        rank = abs(mu - ref[j][0]) / abs(ref[j][0])
        # the bound: within err of its own mode's value; the least stable: the j-th largest overall within 2 err
        # (sorted lists of values each moved by at most err differ rank by rank by at most that)
        ok = act <= e["err"] and rank <= 2 * e["err"] and e["resolved"] and e["err"] <= 1e-10
        bad += not ok
        print("%s   %.17g n = %d: rel. error %.1e (err %.1e, %s, %.2g of err); rank %d of the reference: %s n = %d" % (
            "PASS" if ok else "FAIL", e["re"], e["mode_index"], float(act), e["err"],
            "resolved" if e["resolved"] else "unresolved", float(act) / e["err"], j + 1,
            mp.nstr(ref[j][0].real, 17), ref[j][1]))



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
    top = top_ref(mode_ref(zeta, "0.1", L0=L0)[0], 1)[0][0]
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
