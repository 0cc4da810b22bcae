"""cli.track_partial: `track` with rho_bc = neumann that refuses in a later grid interval (the work budget near
c -> 1) prints the path it did complete, marked as stopping early, and still exits 3.

The path zeta 3..3.9 at kappa 0.1 (8 values) completes 3 .. 3.7714285714285714 and stops on the interval to
3.9 ("cannot tell ... within the work budget").  Checked: exit status 3; the error names the last value
reached; standard output has the seven rows reached and no row of 3.9, the STOPPED EARLY line, and only
events at or before the last value reached; --json keeps its contract (exit 3, nothing on standard output).
Before this test's change the text output was empty (the path was discarded).
usage: test_track_partial.py GROWPHASE"""
import re
import subprocess
import sys

gp = sys.argv[1]
args = [gp, "track", "kappa=0.1", "zeta=2", "rho_bc=neumann", "--vary", "zeta=3:3.9:8", "--hopf", "none"]
failures = 0


def check(what, ok):
    global failures
    print(("PASS" if ok else "FAIL") + ": " + what)
    failures += not ok


t = subprocess.run(args, capture_output=True, text=True)
check("exit status 3 (cannot tell), got %d" % t.returncode, t.returncode == 3)
last = "3.7714285714285714"
check("the error names the last value reached", ("complete up to zeta = " + last) in t.stderr)
rows = [ln.split()[0] for ln in t.stdout.splitlines() if re.match(r"^[0-9.]+ ", ln)]
check("seven rows 3 .. 3.7714286, got %s" % rows, rows[:1] == ["3"] and rows[-1:] == ["3.7714286"] and len(rows) == 7)
check("the STOPPED EARLY line", ("STOPPED EARLY: the path above ends at zeta = " + last) in t.stdout)
ev = [float(m) for m in re.findall(r"^  zeta = ([0-9.e+-]+) ", t.stdout, re.M)]
check("events printed (%d), all at or before the last value reached" % len(ev),
      len(ev) > 0 and all(x <= float(last) for x in ev))
j = subprocess.run(args + ["--json"], capture_output=True, text=True)
check("--json: exit 3 and nothing on standard output", j.returncode == 3 and j.stdout == "")
print("%d failures" % failures)
sys.exit(1 if failures else 0)
