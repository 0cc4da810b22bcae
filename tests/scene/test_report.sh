#!/bin/sh
# test_report.sh - `growphase report`: the default layout fits 100 columns (one block a scene),
# and the verdicts (agreement_code in the JSON, judged in src/scene/judge.c from the answers'
# numbers and enums) are the paper's claims checked: the exact closed forms agree, S2's closed form
# misses the full model (kappa tau = 1), S3 oscillates only partly as the paper says, two-part-moduli's
# shifted fraction is not what the full model does.
# usage: test_report.sh path/to/growphase
gp=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
ok() { if eval "$2"; then echo "ok   $1"; else echo "FAIL $1"; fails=$((fails + 1)); fi; }
"$gp" report >"$tmp/blocks" 2>&1; rc=$?
ok "report exits 0 (rc=$rc)" '[ $rc -eq 0 ]'
w=$(awk '{ if (length($0) > m) m = length($0) } END { print m + 0 }' "$tmp/blocks")
ok "report fits 100 columns (widest line $w)" '[ "$w" -le 100 ]'
n=$(grep -c '^  agreement   ' "$tmp/blocks")
ok "report: one block a scene ($n)" '[ "$n" -eq 12 ]'
"$gp" report --json >"$tmp/json" 2>&1
/usr/bin/python3 - "$tmp/json" <<'PY' || fails=$((fails + 1))
import json, sys
d = {s["scene"]: s for s in json.load(open(sys.argv[1]))["scenes"]}
want = {"imposed-determinate": "yes", "imposed-threshold": "yes", "imposed-indeterminate": "yes", "S1": "yes",
        "S2": "no", "S3": "partly", "two-part-untuned-1to1": "yes", "two-part-untuned-1to2": "yes",
        "two-part-untuned-1to3": "yes", "two-part-moduli": "no", "two-part-matched": "yes", "two-part-mixed": "yes"}
bad = [(k, d[k]["agreement_code"], v) for k, v in want.items() if d[k]["agreement_code"] != v]
for k, got, v in bad:
    print("FAIL %s: agreement %s, want %s" % (k, got, v))
# S2: the full model's rate against the paper's 3, beyond the 2% tolerance (independent: 2(c - 1)E/Z = 3)
s2 = d["S2"]
if not (s2["relative_difference"] > s2["tolerance"] and abs(s2["paper_value"] - 3) < 1e-12):
    print("FAIL S2: difference %s against tolerance %s" % (s2["relative_difference"], s2["tolerance"])); bad.append(1)
if not bad:
    print("ok   report --json agreements as expected for all 12 scenes")
sys.exit(1 if bad else 0)
PY
[ $fails -eq 0 ] && echo "all passed" || echo "$fails failed"
[ $fails -eq 0 ]
