#!/usr/bin/python3
"""bench_stepper_mesh.py - the accurate scheme's uniform, adaptive and split meshes side by side, with the paper scheme.

For each case: `growphase simulate CASE --t-end T --json` (paper scheme), then the same with
`--scheme accurate --tol TOL --mesh uniform`, `--mesh adaptive`, `--mesh split` and `--mesh ends` (--meshes), alternated repeat by repeat so that the
machine's load hits all alike; the table gives the median CPU seconds (user + system) and the error of
L(T) against a reference (the Chebyshev-DOP853 value of tests/stepper/reference_eulerian.py for S1, else a
uniform accurate run at a 10-100x tighter tolerance, whose estimate is given).  TOL is 1e-4 L0 (the issue's
setting).  A benchmark: nothing is asserted.

usage: bench_stepper_mesh.py GROWPHASE [--repeats 3] [--cases S1,S2,...] [--meshes uniform,adaptive,split,ends]
"""
import argparse
import json
import resource
import statistics
import subprocess

# name, extra arguments, t_end, tol (1e-4 L0), reference L(t_end), where the reference comes from
CASES = [
    ("S1", ["S1"], 20, 1e-3, 15.0888168247836, "Chebyshev-DOP853, N = 48"),
    ("S2", ["S2"], 20, 1e-3, 117.51277250798213, "uniform, tol 1e-4 (estimate 2.6e-5)"),
    ("S3", ["S3"], 40, 1e-3, 17.66220555719593, "uniform, tol 1e-6 (estimate 6.6e-7)"),
    ("two-part-moduli", ["two-part-moduli"], 20, 3e-3, 61.36828513543109, "uniform, tol 3e-6 (estimate 8.9e-7)"),
    ("sigma_b=3 eta=4", ["sigma_b=3", "eta=4"], 100, 1e-3, 212.7108308388585, "uniform, tol 1e-5 (estimate 3.6e-6)"),
]

ap = argparse.ArgumentParser()
ap.add_argument("growphase")
ap.add_argument("--repeats", type=int, default=3)
ap.add_argument("--cases", default=",".join(c[0] for c in CASES))
ap.add_argument("--meshes", default="uniform,adaptive,split,ends")
a = ap.parse_args()
meshes = a.meshes.split(",")


def sim(args, T, extra):
    """The run's outputs and its CPU seconds (user + system of the child: a loaded machine disturbs them far less
    than wall time)."""
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    r = subprocess.run([a.growphase, "simulate"] + args + ["--t-end", str(T), "--json"] + extra,
                       capture_output=True, text=True, check=True)
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    return json.loads(r.stdout)["outputs"], (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)


print("| case | T | tol | paper: error, CPU s | " + " | ".join(
    "%s: error (estimate), levels, nodes, CPU s" % m for m in meshes) + " | " + " | ".join(
        "%s/paper CPU" % m for m in meshes) + " | reference |")
print("|---|---|---|---|" + "---|" * (2 * len(meshes)) + "---|")
for name, args, T, tol, ref, src in CASES:
    if name not in a.cases.split(","):
        continue
    kinds = {"paper": []}
    for m in meshes:
        kinds[m] = ["--scheme", "accurate", "--tol", str(tol), "--mesh", m]
    sec = {k: [] for k in kinds}
    last = {}
    for _ in range(a.repeats):
        for k, extra in kinds.items():
            o, c = sim(args, T, extra)
            sec[k].append(c)
            last[k] = o
    med = {k: statistics.median(v) for k, v in sec.items()}

    def acc(k):
        o = last[k]
        return "%.2g (%.2g), %d, %d, %.3g" % (abs(o["L_final"] - ref), o["L_err_max"], o["mesh_levels"],
                                             o["nodes_final"], med[k])

    print("| %s | %g | %g | %.2g, %.3g | %s | %s | %s |" %
          (name, T, tol, abs(last["paper"]["L_final"] - ref), med["paper"], " | ".join(acc(m) for m in meshes),
           " | ".join("%.2f" % (med[m] / med["paper"]) for m in meshes), src), flush=True)
