#!/usr/bin/python3
"""bench_stepper_scenes.py - the twelve reference scenes: the paper scheme and the accurate scheme at tol 1e-4 L0
(two-part scenes: L0 = 30) on uniform and ends meshes, alternated run by run, CPU seconds (user + system of the
child, medians of REPEATS), errors of L(T) against a uniform accurate run at tol/100 (S2: the uniform run at
tol 1e-4, estimate 2.6e-5, as bench_stepper_mesh.py); and the goal's measure (issue 15: within 3x of the paper
scheme's time at 10x smaller error or better): the ends mesh at tol_g = the paper scheme's error / 10 (two
significant digits, rounded down; the estimate, <= tol_g, then guarantees 10x; until 0.2.0 one digit), its error,
CPU s and ratio to the paper scheme's.  With --base BASE, a second binary's ends mesh at tol_g too, in the same
rounds (alternated with the others), its error (estimate), CPU s, ratio to the paper scheme's, and this binary's
CPU over BASE's; and BASE's ends mesh at tol (CPU s, this binary's over it).  A benchmark: nothing is asserted.

usage: bench_stepper_scenes.py GROWPHASE [REPEATS] [SCENE,SCENE,...] [--base BASE]
"""
import json, math, resource, subprocess, sys, statistics
argv = sys.argv[1:]
B = None
if "--base" in argv:
    k = argv.index("--base")
    B = argv[k + 1]
    del argv[k:k + 2]
sys.argv = [sys.argv[0]] + argv
G = sys.argv[1]
reps = int(sys.argv[2]) if len(sys.argv) > 2 else 1
SC = [("imposed-determinate", 300, 1e-3), ("imposed-threshold", 200, 1e-3), ("imposed-indeterminate", 100, 1e-3),
      ("S1", 200, 1e-3), ("S2", 20, 1e-3), ("S3", 40, 1e-3), ("two-part-untuned-1to1", 20, 3e-3),
      ("two-part-untuned-1to2", 20, 3e-3), ("two-part-untuned-1to3", 20, 3e-3), ("two-part-moduli", 20, 3e-3),
      ("two-part-matched", 20, 3e-3), ("two-part-mixed", 20, 3e-3)]
only = sys.argv[3].split(",") if len(sys.argv) > 3 else None
def sim(args, g=None):
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    r = subprocess.run([g or G, "simulate"] + args + ["--json"], capture_output=True, text=True, check=True)
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    return json.loads(r.stdout)["outputs"], r1.ru_utime - r0.ru_utime + r1.ru_stime - r0.ru_stime
print("| scene | T | tol | ref L (est) | paper: err, CPU s | uniform: err (est), CPU s | ends: err (est), nodes, CPU s | uniform/paper | ends/paper | paper err / ends err | tol_g | ends at tol_g: err (est), CPU s | /paper |"
      + (" base at tol_g: err (est), CPU s | base/paper | this/base | base ends at tol: CPU s | this/base |" if B else ""))
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|" + ("---|---|---|---|---|" if B else ""))
for name, T, tol in SC:
    if only and name not in only: continue
    base = [name, "--t-end", str(T)]
    if name == "S2":
        ref, rest = 117.51277250798213, 2.6e-5
    else:
        o, _ = sim(base + ["--scheme", "accurate", "--tol", str(tol / 100), "--mesh", "uniform"])
        ref, rest = o["L_final"], o["L_err_max"]
    o, _ = sim(base)
    ep = abs(o["L_final"] - ref) / 10
    d = 10.0**(math.floor(math.log10(ep)) - 1)
    tg = math.floor(ep / d * (1 + 1e-12)) * d
    cpu = {"p": [], "u": [], "e": [], "g": []}
    if B:
        cpu["b"], cpu["be"] = [], []
    last = {}
    gex = ["--scheme", "accurate", "--tol", "%.1e" % tg, "--mesh", "ends"]
    eex = ["--scheme", "accurate", "--tol", str(tol), "--mesh", "ends"]
    for _ in range(reps):
        for k, ex in (("p", []), ("u", ["--scheme", "accurate", "--tol", str(tol), "--mesh", "uniform"]),
                      ("e", eex), ("g", gex)) + ((("b", gex), ("be", eex)) if B else ()):
            o, c = sim(base + ex, B if k in ("b", "be") else None)
            cpu[k].append(c); last[k] = o
    m = {k: statistics.median(v) for k, v in cpu.items()}
    er = {k: abs(last[k]["L_final"] - ref) for k in last}
    if B:
        cpu_be = m.pop("be")
    print("| %s | %g | %g | %.10g (%.2g) | %.2g, %.3g | %.2g (%.2g), %.3g | %.2g (%.2g), %d, %.3g | %.2f | %.2f | %.0f | %.1e | %.2g (%.2g), %.3g | %.2f |" % (
        name, T, tol, ref, rest, er["p"], m["p"], er["u"], last["u"]["L_err_max"], m["u"], er["e"], last["e"]["L_err_max"],
        last["e"]["nodes_final"], m["e"], m["u"] / m["p"], m["e"] / m["p"], er["p"] / max(er["e"], 1e-300), tg, er["g"],
        last["g"]["L_err_max"], m["g"], m["g"] / m["p"]) + (" %.2g (%.2g), %.3g | %.2f | %.2f |" % (
        er["b"], last["b"]["L_err_max"], m["b"], m["b"] / m["p"], m["g"] / m["b"]) + " %.3g | %.2f |" % (cpu_be, m["e"] / cpu_be)
        if B else ""), flush=True)
