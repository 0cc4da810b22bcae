#!/usr/bin/python3
"""bench_fenics.py - growphase against the paper's scheme in FEniCS, side by side in one run.

Scene imposed-determinate (sigma_b = 0.5) to t = 20, issue 4 "Speed":
  1. same scheme, same dt and dx: bench/fenics_peer.py (its time loop alone)
     against the whole process `growphase simulate sigma_b=0.5 --t-end 20`
     (goal: growphase >= 50x faster);
  2. equal error in L(20) against the Chebyshev-DOP853 reference
     14.9809793554871 (tests/stepper/reference_eulerian.py): the cheapest
     growphase run (paper scheme over dt, accurate scheme over tol) whose
     error is at most FEniCS's, its time against FEniCS's loop (goal >= 500x).
     Both the whole process and the library's own run time ("seconds" of
     --json: the time loop alone, as for FEniCS) are shown.
Medians over --repeats runs; nothing is asserted (a benchmark, not a test).

With --scenes all|LIST (comma-separated scene names of data/scenes), instead,
one row per scene to --t-end (default 20), the same scheme on both sides:
`bench/fenics_peer.py --scene SCENE --every E` (its time loop, median of --fenics-repeats)
against `growphase simulate SCENE --t-end T --every E --json` (whole process and the
library's "seconds", medians of --repeats, interleaved with the FEniCS runs),
both ratios and |L_growphase - L_FEniCS| (and |L_l| for two parts), and the same
comparison in CPU time (FEniCS's loop thread against the growphase process from
wait4, and against its loop's CPU estimated as the process's less that of a
one-step run of the same command), which a loaded machine distorts less; for the
active scenes also |L| of one FEniCS run with its natural consistent-mass
density forms (--density-mass consistent; --no-natural skips it), a
different discretisation, to show how far that is from the scheme.

usage: bench_fenics.py GROWPHASE [--repeats N] [--fenics-repeats K] [--csv OUT.csv]
                       [--scenes all|LIST [--t-end T] [--every E] [--no-natural]]
  --every: the per-scene runs' output interval, the same on both sides (default 0.1, FEniCS's
  default: 200 rows to t = 20; growphase's own default is t_end/1000, 1000 rows, each with its
  stretch range and density range over the mesh, which FEniCS's rows do not compute)
  --csv: also write FEniCS's trajectory (t, L) there (imposed-determinate section only)
  (data/figures/fenics_imposed_determinate.csv is the committed one).
Needs Debian's python3-dolfin for /usr/bin/python3; without it, says so and exits 0.
"""
import argparse
import atexit
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

REF = 14.9809793554871
HERE = os.path.dirname(os.path.abspath(__file__))

ap = argparse.ArgumentParser()
ap.add_argument("growphase")
ap.add_argument("--repeats", type=int, default=11)
ap.add_argument("--fenics-repeats", type=int, default=3)
ap.add_argument("--csv", default=None)
ap.add_argument("--scenes", default=None, help="all, or a comma-separated list of scenes: the per-scene table")
ap.add_argument("--t-end", type=float, default=20.0, help="end time of the per-scene runs")
ap.add_argument("--no-natural", action="store_true", help="per-scene table: skip the consistent-mass FEniCS run")
ap.add_argument("--every", type=float, default=0.1,
                help="per-scene table: the output interval of both sides (FEniCS's default; growphase's is t_end/1000)")
a = ap.parse_args()

probe = subprocess.run(["/usr/bin/python3", "-c", "import dolfin"], capture_output=True, text=True)
if probe.returncode != 0:
    print("bench_fenics: skipped: /usr/bin/python3 cannot import dolfin (apt-get install python3-dolfin):")
    print(probe.stderr.strip().splitlines()[-1] if probe.stderr.strip() else "no output")
    sys.exit(0)


PEER = os.path.join(HERE, "fenics_peer.py")
SCRATCH = tempfile.mkdtemp(prefix="bench_fenics-")
atexit.register(shutil.rmtree, SCRATCH, True)


def fenics_once(csv, args=()):
    cmd = ["/usr/bin/python3", PEER] + list(args)
    if csv:
        cmd += ["--out", os.path.abspath(csv)]
    # in a scratch directory: dolfin writes jitfailure-* directories into the working one
    r = subprocess.run(cmd, capture_output=True, text=True, check=True, cwd=SCRATCH)
    L = float(re.search(r"^L\([^)]*\) = (\S+)", r.stdout, re.M).group(1))
    loop = float(re.search(r"time loop = (\S+) s", r.stdout).group(1))
    sps = float(re.search(r"steps/s = ([^,\s]+)", r.stdout).group(1))
    m = re.search(r"its CPU = (\S+) s", r.stdout)
    return L, loop, sps, r.stdout, float(m.group(1)) if m else float("nan")


def gp_run(cmd):
    """Run cmd: its standard output, wall time and CPU time (user + system of the process, from wait4)."""
    with tempfile.TemporaryFile() as errf:
        t0 = time.perf_counter()
        p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=errf)
        out = p.stdout.read()  # to EOF, then reap it ourselves: wait4 gives its rusage
        _, status, ru = os.wait4(p.pid, 0)
        wall = time.perf_counter() - t0
        p.returncode = os.waitstatus_to_exitcode(status)
        p.stdout.close()
        if p.returncode != 0:
            errf.seek(0)
            raise subprocess.CalledProcessError(p.returncode, cmd, out, errf.read())
    return out.decode(), wall, ru.ru_utime + ru.ru_stime


def gp_once(args, full=False):
    stdout, wall, cpu = gp_run([a.growphase, "simulate"] + args + ["--json"])
    out = json.loads(stdout)["outputs"]
    if full:
        return out, wall, cpu
    return out["L_final"], wall, out["seconds"], out.get("steps")


def gp_median(args):
    rows = [gp_once(args) for _ in range(a.repeats)]
    return rows[0][0], statistics.median(r[1] for r in rows), statistics.median(r[2] for r in rows), rows[0][3]


def scenes_table():
    if a.scenes == "all":
        names = subprocess.run(["/usr/bin/python3", PEER, "--list"], capture_output=True, text=True,
                               check=True).stdout.split()
    else:
        names = [n for n in a.scenes.split(",") if n]
    T = a.t_end
    tt = "%g" % T
    ev = "%g" % a.every
    per = max(1, a.repeats // a.fenics_repeats)
    print("per-scene: bench/fenics_peer.py --scene S --t-end %s --every %s (FEniCS time loop, median of %d) against"
          % (tt, ev, a.fenics_repeats))
    print("`%s simulate S --t-end %s --every %s --json` (whole process and library loop, medians of %d,"
          % (a.growphase, tt, ev, per * a.fenics_repeats))
    print("interleaved); same scheme on both sides: paper, dt = 1e-2 tau_min, dx <= 5e-2 ell_min; the same")
    print("output rows on both sides: one every %s (--every; FEniCS's default, growphase's is t_end/1000)\n" % ev)
    print("load average at the start: %.2f %.2f %.2f" % os.getloadavg())
    hdr = ("scene", "steps", "nodes", "FEniCS s", "gp proc s", "gp loop s", "F/proc", "F/loop", "F cpu s", "gp cpu s",
           "Fc/pc", "Fc/lc", "|dL|", "|dL_l|", "|dL| natural")
    fmt = "%-22s %6s %6s %9s %10s %10s %7s %8s %9s %9s %7s %7s %9s %9s %12s"
    print(fmt % hdr)
    t_start = time.perf_counter()
    worst = {}
    for sc in names:
        fen, walls, secs, cpus, fixed = [], [], [], [], []
        gout = None
        for _ in range(a.fenics_repeats):
            fen.append(fenics_once(None, ["--scene", sc, "--t-end", tt, "--every", ev]))
            for _ in range(per):
                o, w, c = gp_once([sc, "--t-end", tt, "--every", ev], full=True)
                gout = o
                walls.append(w)
                secs.append(o["seconds"])
                cpus.append(c)
                # the same command for one step and one output row: the process's fixed CPU cost
                fixed.append(gp_run([a.growphase, "simulate", sc, "--t-end", "1e-9", "--every", "1e-9",
                                     "--json"])[2])
        fL = fen[0][0]
        m = re.search(r"^L_l\([^)]*\) = ([^,\s]+)", fen[0][3], re.M)
        dLl = "%.2g" % abs(float(m.group(1)) - gout["L_l_final"]) if m and "L_l_final" in gout else "-"
        nodes = re.search(r"(\d+) nodes at the end", fen[0][3]).group(1)
        nat = "-"
        if not a.no_natural and "(active:" in fen[0][3]:
            nat = "%.3g" % abs(fenics_once(None, ["--scene", sc, "--t-end", tt, "--density-mass", "consistent"])[0]
                               - gout["L_final"])
        fl = statistics.median(f[1] for f in fen)
        gw, gs, gc = statistics.median(walls), statistics.median(secs), statistics.median(cpus)
        fc = statistics.median(f[4] for f in fen)
        lc = gc - statistics.median(fixed)  # the loop's CPU, estimated
        for key, r in (("F/proc", fl / gw), ("F/loop", fl / gs), ("Fc/pc", fc / gc), ("Fc/lc", fc / lc)):
            if key not in worst or r < worst[key][0]:
                worst[key] = (r, sc)
        print(fmt % (sc, gout.get("steps"), nodes, "%.4f" % fl, "%.5f" % gw, "%.5f" % gs, "%.1f" % (fl / gw),
                     "%.0f" % (fl / gs), "%.4f" % fc, "%.5f" % gc, "%.1f" % (fc / gc),
                     "%.0f" % (fc / lc),
                     "%.2g" % abs(gout["L_final"] - fL), dLl, nat), flush=True)
    print("\nF/proc = FEniCS loop / growphase whole process (wall times; goal >= 50); F/loop = FEniCS loop / growphase")
    print("library loop (wall; goal >= 100); both from the same runs, medians.  F cpu = the FEniCS loop's CPU time")
    print("(its thread's), gp cpu = the growphase process's (user + system, wait4), Fc/pc their ratio: the same")
    print("comparison less exposed to the machine's load (a short process waits for a core more than a long loop);")
    print("Fc/lc: against growphase's loop CPU, estimated as the process's CPU less that of the same command run for")
    print("one step (--t-end 1e-9 --every 1e-9: start-up, set-up, output), medians.")
    print("|dL| = |L_growphase(T) - L_FEniCS(T)|, the same discrete scheme (rounding only); |dL| natural: FEniCS")
    print("with its consistent-mass density forms (fenics_peer.py --density-mass consistent), another")
    print("discretisation of the same model (differs by O(dx^2)).  Bench wall time %.0f s." %
          (time.perf_counter() - t_start))
    for key in ("F/proc", "F/loop", "Fc/pc", "Fc/lc"):
        if key in worst:
            print("lowest %-6s %.1f (%s)" % (key, worst[key][0], worst[key][1]))
    print("load average at the end: %.2f %.2f %.2f" % os.getloadavg())


if a.scenes:
    scenes_table()
    sys.exit(0)

base = ["sigma_b=0.5", "--t-end", "20"]
# interleave: FEniCS, growphase, FEniCS, growphase, ... so that a change in
# the machine's load hits both
fen, gp_walls, gp_secs = [], [], []
gp_L = None
for k in range(a.fenics_repeats):
    fen.append(fenics_once(a.csv if k == 0 else None))
    for _ in range(max(1, a.repeats // a.fenics_repeats)):
        L, w, s, steps = gp_once(base)
        gp_L = L
        gp_walls.append(w)
        gp_secs.append(s)
fL = fen[0][0]
f_loop = statistics.median(f[1] for f in fen)
f_sps = 2000 / f_loop
print(fen[0][3].splitlines()[0])
print("\n1. same scheme (paper, Sec. S8), dt = 0.01, dx <= 0.05, imposed-determinate to t = 20")
print("   %-44s %-18s %-12s %s" % ("", "L(20)", "seconds", "steps/s"))
print("   %-44s %-18.13g %-12.4f %.0f   (time loop alone, median of %d)" % ("FEniCS (bench/fenics_peer.py)", fL, f_loop,
                                                                           f_sps, len(fen)))
gw, gs = statistics.median(gp_walls), statistics.median(gp_secs)
print("   %-44s %-18.13g %-12.4f %.0f   (whole process, median of %d)" % ("growphase simulate sigma_b=0.5 --t-end 20",
                                                                        gp_L, gw, 2000 / gw, len(gp_walls)))
print("   %-44s %-18s %-12.4f %.0f   (its time loop alone)" % ("  (library run time, --json seconds)", "", gs,
                                                               2000 / gs))
print("   |L_growphase - L_FEniCS| = %.3g (the same discrete scheme)" % abs(gp_L - fL))
print("   ratio FEniCS loop / growphase whole process = %.1fx (goal >= 50x)" % (f_loop / gw))
print("   ratio FEniCS loop / growphase time loop     = %.1fx" % (f_loop / gs))

ferr = abs(fL - REF)
print("\n2. equal error in L(20) (reference %.13g); FEniCS error %.3g" % (REF, ferr))
print("   %-52s %-11s %-12s %-12s" % ("growphase run", "error", "process s", "loop s"))
cands = [["--dt", d] for d in ("0.04", "0.02", "0.01")] + [["--scheme", "accurate", "--tol", t, "--every", "1"]
                                                           for t in ("1e-2", "1e-3", "1e-4")]
best = None
for c in cands:
    L, w, s, _ = gp_median(base + c)
    err = abs(L - REF)
    ok = err <= ferr * (1 + 1e-9)
    print("   %-52s %-11.3g %-12.4f %-12.5f %s" % (" ".join(base + c), err, w, s, "<= FEniCS's" if ok else ""))
    if ok and (best is None or w < best[1]):
        best = (c, w, s, err)
if best:
    print("   best at equal (or smaller) error: %s, error %.3g" % (" ".join(best[0]), best[3]))
    print("   ratio FEniCS loop / growphase whole process = %.0fx (goal >= 500x)" % (f_loop / best[1]))
    print("   ratio FEniCS loop / growphase time loop     = %.0fx" % (f_loop / best[2]))
