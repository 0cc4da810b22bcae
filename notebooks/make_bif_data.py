#!/usr/bin/python3
"""make_bif_data.py - precompute the bifurcation figures' data with the Python package (they cost more
than a notebook should spend): the branch of periodic orbits of S3's family near its Hopf point and the
stability boundary in the (c, kappa tau) plane.  Each file is the `.as_dict()` of the call (the same
object as the CLI's --json) with a member "call" giving the call that made it.

    PYTHONPATH=build/python /usr/bin/python3 notebooks/make_bif_data.py [OUTDIR [NAME.json ...]]
    # OUTDIR defaults to data/figures; with names, only those files are written, e.g.
    # ... make_bif_data.py data/figures bif_boundary.json bif_boundary_check.json

Costs on the shared 2-core machine (loaded by other jobs, load 10-24): the branch 6 min; the boundary, l1 on
the meshes growing with the mode included, 5.5 min on mesh 64 (~53 s CPU) and 1 min on 48 (31 s CPU; 2.4 min
while the other ran beside it).
"""
import json
import os
import sys
import time

import growphase as gp

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "data", "figures")
os.makedirs(OUT, exist_ok=True)

NEAR = (0.1525, 0.152, 0.1515, 0.151)


def branch():
    """the branch by natural continuation from the Hopf point (its first step, 0.15, is 2.8e-3 below
    kappa_c: from a smaller first orbit the secant-free second step collapses onto the steady state),
    and beside it orbits closer to onset, each shot on its own from the square-root law's guess"""
    d = gp.orbit(zeta=2, vary={"kappa": (0.09, 0.155, 14)}, mesh=24).as_dict()
    d["near_onset"] = [gp.orbit(zeta=2, kappa=k, start="hopf", mesh=24).as_dict() for k in NEAR]
    return d


JOBS = [
    ("bif_orbit_branch.json", "gp.orbit(zeta=2, vary={'kappa': (0.09, 0.155, 14)}, mesh=24); near onset "
     "gp.orbit(zeta=2, kappa=K, start='hopf', mesh=24) for K in %s" % (NEAR,), branch),
    ("bif_boundary.json", "gp.boundary(vary={'zeta': (1.5, 3.0, 16)}, along='kappa', mesh=64)",
     lambda: gp.boundary(vary={"zeta": (1.5, 3.0, 16)}, along="kappa", mesh=64)),
    # the same on a coarser mesh: the notebook prints the differences of kappa_c, omega and the critical mode
    # (their mesh convergence). Not of l1: both files compute it on the same meshes growing with the mode
    # (max(48, 4n + 8) and +16), whose difference is in each point's lyapunov_err.
    ("bif_boundary_check.json", "gp.boundary(vary={'zeta': (1.5, 3.0, 16)}, along='kappa', mesh=48)",
     lambda: gp.boundary(vary={"zeta": (1.5, 3.0, 16)}, along="kappa", mesh=48)),
]

for name, call, f in JOBS:
    if len(sys.argv) > 2 and name not in sys.argv[2:]:
        continue
    t0 = time.monotonic()
    d = f()
    d = d if isinstance(d, dict) else d.as_dict()
    d["call"] = call
    path = os.path.join(OUT, name)
    with open(path + ".part", "w") as fh:
        json.dump(d, fh, indent=1)
        fh.write("\n")
    os.replace(path + ".part", path)
    print("wrote %s (%s) in %.1f s" % (path, call, time.monotonic() - t0), flush=True)
