#!/usr/bin/python3
"""test_arpack_complete.py - spectrum.arpack_complete: the poly ladder's ARPACK levels (pencil dimension > 512),
where no exact relation certifies the answer, against the dense pencil as the independent reference.

A shift-invert ARPACK solve finds the eigenvalues nearest its shifts, planned from a coarse solve whose window
reaches only low modes; a least-stable mode beyond that window was simply missed and the drift against the
level before, which matched found values to earlier ones, certified the rest (zeta = 3.7, kappa = 1, neumann:
the n = 51 pair, 0.0155810 +- 0.2752088i, 5th and 6th; the old code certified -4.2e-5 and -1.7e-4 there).

Reference: the dense QZ solve of the same poly pencil at a size where dense is feasible (dimension <= 1025), whose
values are all the pencil's (complete by construction), certified by its own drift against N/2.  Each case's
K values must be certified, and as a set equal the reference's K least stable: every value within 1.5 (err +
err_ref) |mu| + 1e-14 |mu| of a reference value and every reference value likewise of one of them (the members of
the clusters here are >= 4.6e-4 apart relative, the errors <= 1e-10: a missed member cannot hide behind its
neighbour).  Ranks: the sorted real parts agree within the same bound.
usage: test_arpack_complete.py path/to/growphase"""
import json
import subprocess
import sys

gp = sys.argv[1]
bad = 0

NEU37 = ["zeta=3.7", "kappa=1", "rho_bc=neumann"]
NEU36 = ["zeta=3.6", "kappa=0.5", "rho_bc=neumann"]
TWO = ["zeta=3.7", "kappa=1", "E_l=1", "E_r=1.0001", "L_l0=5", "L_r0=5"]
DENSE1 = ["--family", "poly", "--basis", "256", "--solver", "dense"]  # one part: dimension 1025 at 2N = 512
DENSE2 = ["--family", "poly", "--basis", "128", "--solver", "dense"]  # two parts: dimension 1023 at 2N = 256
CASES = [
    # (model, options under test, reference options, a solver the answer must have used)
    (NEU37, ["--family", "poly"], DENSE1, "arpack"),  # the ladder, forced to Galerkin (an exact relation exists)
    (NEU37, ["--family", "poly", "--basis", "384", "--solver", "arpack"], DENSE1, "arpack"),  # a forced pair
    (NEU37, ["--family", "poly", "--basis", "768", "--solver", "arpack"], DENSE1, "arpack"),
    (NEU36, ["--family", "poly"], DENSE1, "arpack"),
    (TWO, [], DENSE2, "arpack"),  # the default: no exact relation for two parts with the active model
]


def run(args):
    p = subprocess.run([gp, "spectrum", *args, "--json"], capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit("FAIL %s: exit %d: %s" % (args, p.returncode, p.stderr))
    return json.loads(p.stdout)


def close(a, b):
    ma, mb = abs(complex(a["re"], a["im"])), abs(complex(b["re"], b["im"]))
    bound = 1.5 * (a["err"] * ma + b["err"] * mb) + 1e-14 * max(ma, mb)
    d = min(abs(complex(a["re"] - b["re"], a["im"] - b["im"])), abs(complex(a["re"] - b["re"], a["im"] + b["im"])))
    return d <= bound, bound


refs = {}
for model, opts, ref_opts, solver in CASES:
    key = tuple(model + ref_opts)
    if key not in refs:
        refs[key] = run(list(key))
        for e in refs[key]["eigenvalues"]:
            if not e["resolved"]:
                raise SystemExit("FAIL reference %s: %r not certified" % (" ".join(key), e))
    ref = refs[key]["eigenvalues"]
    d = run(model + opts)
    ev = d["eigenvalues"]
    name = " ".join(model + opts)
    if d.get("solver") != solver:
        print("FAIL %s: solver %s, expected %s (the test would not exercise ARPACK)" % (name, d.get("solver"), solver))
        bad += 1
    for j, e in enumerate(ev):
        if not e["resolved"]:
            print("FAIL %s: rank %d %.16g%+.16gi not certified (err %s)" % (name, j + 1, e["re"], e["im"], e["err"]))
            bad += 1
            continue
        if not any(close(e, r)[0] for r in ref):
            print("FAIL %s: rank %d %.16g%+.16gi (err %.2e, certified) is none of the dense pencil's least stable"
                  % (name, j + 1, e["re"], e["im"], e["err"]))
            bad += 1
        ok, bound = close(e, ref[j])
        if abs(e["re"] - ref[j]["re"]) > bound:
            print("FAIL %s: rank %d re %.16g, dense %.16g (bound %.2e)" % (name, j + 1, e["re"], ref[j]["re"], bound))
            bad += 1
    for j, r in enumerate(ref):
        if not any(e["resolved"] and close(e, r)[0] for e in ev):
            print("FAIL %s: the dense pencil's rank %d %.16g%+.16gi is missing" % (name, j + 1, r["re"], r["im"]))
            bad += 1
    if not bad:
        print("ok %s: %d values as the dense pencil's" % (name, len(ev)))

# A solver chosen by `auto` that fails falls back: zeta 3.5, kappa 0.0566, neumann at poly N = 192, K = 64 (more
# than 64 unstable modes) took ARPACK in band form, which gave up (2 of 4 Ritz values after 501 restarts) and the
# command exited 3; the same pencil's dense QZ has every value.  Now the answer must come (exit 0), be the dense
# pencil's (the same numbers: the same solve), and if ARPACK was tried and failed, `tried` must say so.
FALL = ["zeta=3.5", "kappa=0.056585928943178064", "rho_bc=neumann", "--family", "poly", "--basis", "192",
        "--modes", "64"]
p = subprocess.run([gp, "spectrum", *FALL, "--json"], capture_output=True, text=True)
q = subprocess.run([gp, "spectrum", *FALL, "--solver", "dense", "--json"], capture_output=True, text=True)
if p.returncode != 0 or q.returncode != 0:
    print("FAIL fallback: auto exit %d (%s), dense exit %d" % (p.returncode, p.stderr.strip(), q.returncode))
    bad += 1
else:
    a, b = json.loads(p.stdout), json.loads(q.stdout)
    far = [j for j, (x, y) in enumerate(zip(a["eigenvalues"], b["eigenvalues"]))
           if abs(complex(x["re"], x["im"]) - complex(y["re"], y["im"])) > 1e-12 * abs(complex(y["re"], y["im"]))]
    said = "(arpack): failed" in a["tried"]
    if len(a["eigenvalues"]) != len(b["eigenvalues"]) or (said and (far or a["solver"] != "dense")):
        print("FAIL fallback: solver %s, %d of %d values differ from the dense solve's; tried: %s"
              % (a["solver"], len(far), len(b["eigenvalues"]), a["tried"]))
        bad += 1
    else:
        print("ok fallback: solver %s (%s)" % (a["solver"], "after ARPACK failed" if said else "ARPACK converged"))

if bad:
    raise SystemExit("%d failures" % bad)
print("all cases agree with the dense pencil")
