#!/usr/bin/python3
"""scene_table.py - the two time-stepper schemes side by side on every reference scene.

For each scene: `growphase simulate SCENE --t-end T --json` (paper scheme) and the same with
`--scheme accurate --tol TOL` (error-controlled, its default integrator ark4), one after the
other, and prints a Markdown table with the paper's claim, both schemes' L(T), dL/dt(T) and seconds,
the accurate scheme's estimated error and integrator, and the forward-Euler limit of the paper
scheme (initial state; the term that sets it).  A benchmark: nothing is asserted.

usage: scene_table.py GROWPHASE [--tol 1e-4] [--scenes NAME,...]
"""
import argparse
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SCENES = os.path.join(HERE, "..", "data", "scenes")
# end times: long enough to see the outcome, short enough for the accurate scheme (S2 grows to L ~ 120)
T = {"imposed-determinate": 300, "imposed-threshold": 200, "imposed-indeterminate": 100, "S1": 200, "S2": 20,
     "S3": 40, "two-part-untuned-1to1": 20, "two-part-untuned-1to2": 20, "two-part-untuned-1to3": 20,
     "two-part-moduli": 20, "two-part-matched": 20, "two-part-mixed": 20}

ap = argparse.ArgumentParser()
ap.add_argument("growphase")
ap.add_argument("--tol", default="1e-4")
ap.add_argument("--scenes", default=",".join(T))
a = ap.parse_args()


def claim(scene):
    for line in open(os.path.join(SCENES, scene + ".ini")):
        if line.strip().startswith("paper"):
            return line.split("=", 1)[1].strip()
    return ""


def sim(scene, extra):
    r = subprocess.run([a.growphase, "simulate", scene, "--t-end", str(T[scene]), "--json"] + extra,
                       capture_output=True, text=True)
    if r.returncode != 0:
        return None, r.stderr.strip().splitlines()[-1] if r.stderr.strip() else "exit %d" % r.returncode
    return json.loads(r.stdout)["outputs"], None


def g(x):
    return "%.6g" % x if isinstance(x, (int, float)) else "-"


print("| scene | T | the paper | outcome (paper scheme) | paper: L(T) | paper: dL/dt(T) | paper: s "
      "| accurate: L(T) | est. error | accurate: dL/dt(T) | accurate: s | integrator | dt limit (by) |")
print("|" + "---|" * 13)
for sc in a.scenes.split(","):
    p, perr = sim(sc, [])
    q, qerr = sim(sc, ["--scheme", "accurate", "--tol", a.tol])
    row = [sc, str(T[sc]), claim(sc)]
    if p:
        row += [p["regime"], g(p["L_final"]), g(p["dLdt_final"]), "%.3g" % p["seconds"]]
    else:
        row += ["failed: " + perr, "", "", ""]
    if q:
        row += [g(q["L_final"]), "%.2g" % q["L_err_max"], g(q["dLdt_final"]), "%.3g" % q["seconds"], q["integrator"]]
    else:
        row += ["failed: " + qerr, "", "", "", ""]
    row += ["%.3g (%s)" % (p["dt_limit_initial"], p["dt_limit_initial_by"]) if p else ""]
    print("| " + " | ".join(row) + " |")
    sys.stdout.flush()
