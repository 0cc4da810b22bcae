#!/usr/bin/env bash
# test_run.sh - `growphase run` picks the least model for each question and
# says so: closed forms where exact, the spectrum for linear questions, the
# time-stepper where a closed form's assumption fails; regimes right.
# usage: test_run.sh path/to/growphase
set -eu
gp=$1
"$gp" run imposed-determinate imposed-indeterminate imposed-threshold S1 S2 two-part-untuned-1to2 two-part-mixed \
  --quick --t-end 40 --json > /tmp/gp_run.$$.a
"$gp" run S3 --t-end 200 --json > /tmp/gp_run.$$.b
"$gp" run two-part-moduli --t-end 60 --json > /tmp/gp_run.$$.c
/usr/bin/python3 -c 'import json,sys; a=json.load(open(sys.argv[1])); b=json.load(open(sys.argv[2])); a["scenes"]+=b["scenes"]+json.load(open(sys.argv[4]))["scenes"]; json.dump(a,open(sys.argv[3],"w"))' /tmp/gp_run.$$.a /tmp/gp_run.$$.b /tmp/gp_run.$$ /tmp/gp_run.$$.c
/usr/bin/python3 - /tmp/gp_run.$$ <<'PY'
import json, sys
d = {s["scene"]: {a["question"]: a for a in s["answers"]} for s in json.load(open(sys.argv[1]))["scenes"]}
passed = failed = 0
def check(cond, what):
    global passed, failed
    if cond: passed += 1
    else: failed += 1; print("FAIL", what)
a = d["imposed-determinate"]
check(a["steady_size"]["method"] == "closed form" and a["steady_size"]["value"] == 2.0, "imposed-determinate L*/L0 = 2 by closed form")
check(a["relaxation_rate"]["method"].startswith("closed form") and abs(a["relaxation_rate"]["value"] + 0.012039932084633409) < 1e-15, "relaxation rate by S3 closed form")
check(a["spectrum"]["method"].startswith("spectrum"), "spectrum question by the spectrum")
check(a["trajectory"]["method"].startswith("time-stepper"), "trajectory by the time-stepper")
a = d["imposed-indeterminate"]
check(a["growth_rate"]["method"] == "closed form" and a["growth_rate"]["value"] == 1.0, "imposed growth rate by closed form")
a = d["imposed-threshold"]
check(a["regime"]["answer"].startswith("threshold"), "threshold regime")
check(a["growth_rate"]["method"].startswith("time-stepper") and a["growth_rate"]["value"] > 0, "threshold growth by the time-stepper")
a = d["S1"]
check(a["steady_size"]["method"] == "closed form" and a["steady_size"]["value"] == 2.0, "S1 steady size by closed form")
check(a["relaxation_rate"]["method"].startswith("spectrum"), "S1 relaxation by the spectrum")
a = d["S2"]
check(a["growth_rate"]["method"].startswith("time-stepper") and a["growth_rate"]["closed_form_beside"] == 3.0, "S2 growth rate: kappa tau = 1, time-stepper with the closed form beside")
a = d["S3"]
check("oscillatory" in a["regime"]["answer"] and "unstable" in a["regime"]["answer"], "S3 regime oscillatory")
check("oscillates" in a["trajectory"]["answer"], "S3 trajectory oscillates")
a = d["two-part-untuned-1to2"]
check(a["fractions"]["method"].startswith("closed form") and abs(a["fractions"]["value"] - 0.4) < 1e-15, "fractions by closed form")
a = d["two-part-mixed"]
check(a["regime"]["answer"].startswith("mixed") and abs(a["steady_size"]["value"] - 30.3227) < 1e-3, "mixed: right part stops at 30.32 (dragged), not 45")
a = d["two-part-moduli"]
check(a["fractions"]["method"].startswith("time-stepper") and abs(a["fractions"]["closed_form_beside"] - 0.5411764705882353) < 1e-12
      and a["fractions"]["value"] < 0.5, "two-part-moduli: Delta != 0, fractions by the time-stepper with the closed form beside")
for s in d.values():
    for q in s.values():
        check(q["status"] == "ok" and q["method"] and q["seconds"] >= 0, "every answer has a method, a cost and status ok")
print("%d passed, %d failed" % (passed, failed))
sys.exit(1 if failed else 0)
PY
rc=$?
rm -f /tmp/gp_run.$$ /tmp/gp_run.$$.a /tmp/gp_run.$$.b /tmp/gp_run.$$.c
exit $rc
