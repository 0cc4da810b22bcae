#!/usr/bin/python3
"""test_track_located.py - a change of stability that track reports is where its eigenvalue crosses: every
crossing flagged located has |re| <= 1e-8 max(1, |mu|) (it was located to 1e-12 in the parameter), and on a
path towards c -> 1, where cosine N = 48 loses modes, count changes that are not crossings are flagged
located = false instead of being reported as losses of stability (regression: "crossings" with re = 3e-3).
The first loss of stability, at zeta = 1.8667 (n = 6), is located.
The default (exact mode systems for rho_bc = rho0) has no event that is not located.
usage: test_track_located.py path/to/growphase"""
import json
import subprocess
import sys

bad = 0
# the default (rho_bc = rho0: every mode's exact 2x2 system): every event located, none "cannot tell"
d = json.loads(subprocess.run([sys.argv[1], "track", "kappa=0.1", "zeta=2", "--vary", "zeta=0.4:3.9:8", "--json"],
                              capture_output=True, text=True, check=True).stdout)
if d["method"] != "closed_form" or not all(e["located"] for e in d["events"]):
    print("FAIL the default is not the exact mode systems or leaves events not located:", d["method"])
    bad += 1
# the cosine pencil forced (--basis 48): count changes of resolution are flagged, never claimed as crossings
dp = json.loads(subprocess.run([sys.argv[1], "track", "kappa=0.1", "zeta=2", "--vary", "zeta=0.4:3.9:8", "--basis",
                                "48", "--json"], capture_output=True, text=True, check=True).stdout)
if not any(not e["located"] and e["what"].startswith("cannot tell") for e in dp["events"]):
    print("FAIL the forced pencil flags no count change of resolution")
    bad += 1
for e in d["events"] + dp["events"]:
    mag = max(1.0, abs(complex(e["re"] or 0, e["im"] or 0)))
    if e["type"] == "crossing" and e["located"] and not abs(e["re"]) <= 1e-8 * mag:
        print("FAIL located crossing off the axis:", e)
        bad += 1
first = [e for e in d["events"] if e["type"] == "crossing" and e["located"] and "loss of stability" in e["what"]][:1]
if not first or abs(first[0]["zeta"] - 1.8666815838) > 1e-8:
    print("FAIL the first loss of stability is not at zeta = 1.8666815838:", first)
    bad += 1
print("%d failure(s) over %d events (%d not located)" % (bad, len(d["events"]),
                                                         sum(not e["located"] for e in d["events"])))
sys.exit(1 if bad else 0)
