#!/usr/bin/python3
"""bench_stepper_ab.py - two growphase binaries (A: e.g. built from a base commit, B: this tree) alternated
A, B, A, B... on the accurate scheme's slow cases, CPU seconds (user + system of the child, which a loaded
machine disturbs far less than wall time), mesh levels, velocity solves, L(T) and its estimate.
With --paper, B's paper scheme (`simulate CASE --t-end T --json`) runs in the same rounds, and its CPU seconds
and B's accurate/paper ratio are listed.  A benchmark: nothing is asserted.

usage: bench_stepper_ab.py GROWPHASE_A GROWPHASE_B [--repeats 3] [--mesh auto] [--paper]
"""
import argparse
import json
import resource
import statistics
import subprocess

CASES = [("S2", ["S2"], 20, 1e-3), ("sigma_b=3 eta=4", ["sigma_b=3", "eta=4"], 100, 1e-3)]

ap = argparse.ArgumentParser()
ap.add_argument("a")
ap.add_argument("b")
ap.add_argument("--repeats", type=int, default=3)
ap.add_argument("--mesh", default="auto")
ap.add_argument("--paper", action="store_true")
a = ap.parse_args()


def run(exe, args, T, tol):
    # getrusage: microseconds (os.times() counts clock ticks, 10 ms: the paper scheme's runs take 20-60 ms)
    t0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    acc = ["--scheme", "accurate", "--tol", str(tol), "--mesh", a.mesh] if tol else []
    r = subprocess.run([exe, "simulate"] + args + ["--t-end", str(T)] + acc + ["--json"], capture_output=True,
                       text=True, check=True)
    t1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    return json.loads(r.stdout)["outputs"], (t1.ru_utime - t0.ru_utime) + (t1.ru_stime - t0.ru_stime)


print("| case | A: levels, solves, CPU s (median) | B: levels, solves, CPU s (median) | B/A CPU | L(T) A, B | estimate A, B |"
      + (" paper (B): CPU s | B/paper CPU |" if a.paper else ""))
print("|---|---|---|---|---|---|" + ("---|---|" if a.paper else ""))
for name, args, T, tol in CASES:
    cpu = {"a": [], "b": [], "p": []}
    last = {}
    for _ in range(a.repeats):
        for k in ("a", "b", "p") if a.paper else ("a", "b"):
            o, c = run(getattr(a, "b" if k == "p" else k), args, T, None if k == "p" else tol)
            cpu[k].append(c)
            last[k] = o
    med = {k: statistics.median(v) for k, v in cpu.items() if v}
    print("| %s (t = %g) | %d, %d, %.3g | %d, %d, %.3g | %.2f | %.10f, %.10f | %.2g, %.2g |" %
          (name, T, last["a"]["mesh_levels"], last["a"]["velocity_solves"], med["a"], last["b"]["mesh_levels"],
           last["b"]["velocity_solves"], med["b"], med["b"] / med["a"], last["a"]["L_final"], last["b"]["L_final"],
           last["a"]["L_err_max"], last["b"]["L_err_max"]) + (" %.3g | %.2f |" % (med["p"], med["b"] / med["p"])
                                                                if a.paper else ""), flush=True)
