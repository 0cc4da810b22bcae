#!/usr/bin/python3
"""bench_stepper_mesh.py - the accurate scheme's uniform, adaptive and split meshes side by side, with the paper scheme.

For each case: `growphase simulate CASE --t-end T --json` (paper scheme), then the same with
`--scheme accurate --tol TOL --mesh uniform`, `--mesh adaptive` and `--mesh split`, alternated repeat by repeat so that the
machine's load hits all three alike; the table gives the median of the runs' own `seconds` and the error of
L(T) against a reference (the Chebyshev-DOP853 value of tests/stepper/reference_eulerian.py for S1, else a
uniform accurate run at a 10-100x tighter tolerance, whose estimate is given).  TOL is 1e-4 L0 (the issue's
setting).  A benchmark: nothing is asserted.

usage: bench_stepper_mesh.py GROWPHASE [--repeats 3] [--cases S1,S2,...]
"""
import argparse
import json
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
a = ap.parse_args()


def sim(args, T, extra):
    r = subprocess.run([a.growphase, "simulate"] + args + ["--t-end", str(T), "--json"] + extra,
                       capture_output=True, text=True, check=True)
    return json.loads(r.stdout)["outputs"]


print("| case | T | tol | paper: error, s | uniform: error (estimate), levels, nodes, s "
      "| adaptive: error (estimate), levels, nodes, s | split: error (estimate), levels, nodes, s "
      "| uniform/adaptive time | uniform/split time | split/paper time | reference |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
for name, args, T, tol, ref, src in CASES:
    if name not in a.cases.split(","):
        continue
    kinds = {"paper": [], "uniform": ["--scheme", "accurate", "--tol", str(tol), "--mesh", "uniform"],
             "adaptive": ["--scheme", "accurate", "--tol", str(tol), "--mesh", "adaptive"],
             "split": ["--scheme", "accurate", "--tol", str(tol), "--mesh", "split"]}
    sec = {k: [] for k in kinds}
    last = {}
    for _ in range(a.repeats):
        for k, extra in kinds.items():
            o = sim(args, T, extra)
            sec[k].append(o["seconds"])
            last[k] = o
    med = {k: statistics.median(v) for k, v in sec.items()}

    def acc(k):
        o = last[k]
        return "%.2g (%.2g), %d, %d, %.3g" % (abs(o["L_final"] - ref), o["L_err_max"], o["mesh_levels"],
                                             o["nodes_final"], med[k])

    print("| %s | %g | %g | %.2g, %.3g | %s | %s | %s | %.2f | %.2f | %.1f | %s |" %
          (name, T, tol, abs(last["paper"]["L_final"] - ref), med["paper"], acc("uniform"), acc("adaptive"),
           acc("split"), med["uniform"] / med["adaptive"], med["uniform"] / med["split"], med["split"] / med["paper"],
           src), flush=True)
