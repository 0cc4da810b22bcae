#!/usr/bin/env python3
"""bench_spectrum_default.py - whole-process time of the default `growphase
spectrum` per case kind (closed form, two-part dispersion, neumann
dispersion, Galerkin escalation), for one or more builds side by side: the
runs are interleaved (case by case, build by build, R rounds) so that the
load of a shared machine falls on all alike.  Prints the median wall time
and the median CPU time (user + sys of the child, from wait4) per case and
build, with the method and largest err of the last run (and /bin/true for
the cost of any process on the machine at the time); with two or more
builds, the ratio of each build's medians to the first's ([k]/[1], wall and
CPU).  The first row is the process start-up alone (`--version`).  The load
average before and after is printed (the machine is shared).  A benchmark:
prints, asserts nothing.

usage: /usr/bin/python3 bench/bench_spectrum_default.py [-r ROUNDS] [--env K=V] GROWPHASE [GROWPHASE ...]
(`--env OPENBLAS_NUM_THREADS=1` for the single-threaded BLAS figures).
"""
import argparse
import json
import os
import statistics
import subprocess
import time

CASES = [
    ("one part, imposed (closed form)", "sigma_b=0.5"),
    ("two parts, imposed (dispersion)", "sigma_b=0.5 E_l=1 E_r=1 eta_l=1.5 gamma_l=1.5 L_l0=15 L_r0=15"),
    ("active rho0, S1 (closed form)", "zeta=2 kappa=1"),
    ("active rho0, S3 (closed form)", "zeta=2 kappa=0.1"),
    ("active neumann, S1 (dispersion)", "zeta=2 kappa=1 rho_bc=neumann"),
    ("active neumann, S3 (dispersion)", "zeta=2 kappa=0.1 rho_bc=neumann"),
    ("active two parts (galerkin)", "zeta=2 kappa=1 E_l=1 E_r=2 L_l0=5 L_r0=5"),
    ("active two parts, S3-like (galerkin)", "zeta=2 kappa=0.1 E_l=1 E_r=2 L_l0=5 L_r0=5"),
]


STARTUP = "process start-up (--version)"


def run(exe, args, env):
    t0 = time.perf_counter()
    argv = [exe, "--version"] if args is None else [exe, "spectrum"] + args.split() + ["--json"]
    p = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, env=env)
    out = p.stdout.read()
    _, status, ru = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t0
    if args is None:
        return wall, ru.ru_utime + ru.ru_stime, "", float("nan")
    d = json.loads(out) if status == 0 else {}
    errs = [e.get("err") for e in d.get("eigenvalues", []) if e.get("err") is not None]
    what = "%s %s" % (d.get("method", "fail"), ("N=%s" % d.get("N")) if d.get("method") == "galerkin" else "")
    return wall, ru.ru_utime + ru.ru_stime, what.strip(), max(errs) if errs else float("nan")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("-r", "--rounds", type=int, default=11)
    ap.add_argument("--env", action="append", default=[])
    ap.add_argument("exe", nargs="+")
    a = ap.parse_args()
    env = dict(os.environ)
    for kv in a.env:
        k, v = kv.split("=", 1)
        env[k] = v
    cases = [(STARTUP, None)] + CASES
    res = {(c, e): [] for c, _ in cases for e in a.exe}
    info = {}
    load0 = os.getloadavg()
    floor = []  # /bin/true: what any process costs on this machine now
    for _ in range(a.rounds):
        t0 = time.perf_counter()
        p = subprocess.Popen(["/bin/true"], env=env)
        _, _, ru = os.wait4(p.pid, 0)
        floor.append((time.perf_counter() - t0, ru.ru_utime + ru.ru_stime))
        for c, args in cases:
            for e in a.exe:
                w, cpu, what, err = run(e, args, env)
                res[(c, e)].append((w, cpu))
                info[(c, e)] = (what, err)
    load1 = os.getloadavg()
    print("median of %d interleaved runs; wall / CPU (user+sys) in ms%s; load average %.1f before, %.1f after "
          "(%d cores)" % (a.rounds, "; " + " ".join(a.env) if a.env else "", load0[0], load1[0], os.cpu_count()))
    head = "%-38s" % "case"
    for i, e in enumerate(a.exe):
        head += " | %-34s" % ("[%d] wall / CPU, method, err" % (i + 1))
    for i in range(1, len(a.exe)):
        head += " | [%d]/[1] wall, CPU" % (i + 1)
    print(head)
    for c, _ in cases:
        line = "%-38s" % c
        med = []
        for e in a.exe:
            w = statistics.median(x[0] for x in res[(c, e)]) * 1e3
            cpu = statistics.median(x[1] for x in res[(c, e)]) * 1e3
            med.append((w, cpu))
            what, err = info[(c, e)]
            line += (" | %6.1f / %5.1f  %-14s %.1e" % (w, cpu, what, err)) if c != STARTUP else (
                " | %6.1f / %5.1f  %-22s" % (w, cpu, ""))
        for w, cpu in med[1:]:
            line += " | %5.2f, %5.2f      " % (w / med[0][0], cpu / med[0][1])
        print(line)
    print("/bin/true (any process, same runs): %.1f / %.1f ms" %
          (statistics.median(x[0] for x in floor) * 1e3, statistics.median(x[1] for x in floor) * 1e3))
    for i, e in enumerate(a.exe):
        print("[%d] %s" % (i + 1, e))


if __name__ == "__main__":
    main()
