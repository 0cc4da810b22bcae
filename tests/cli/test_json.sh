#!/usr/bin/env bash
# test_json.sh - `eval --json` is one valid JSON object with quantity, inputs
# (every parameter used, defaults included) and outputs; every number reads
# back to the same double as the plain table prints; report --json parses.
# usage: test_json.sh path/to/growphase
set -eu
gp=$1
py=/usr/bin/python3
"$gp" eval velocity sigma_b=1.5 eta=2.5 gamma=0.3 x=1.1 L=7 --json >/tmp/gp_json.$$
plain=$("$gp" eval velocity sigma_b=1.5 eta=2.5 gamma=0.3 x=1.1 L=7 | awk '$1=="v"{print $2}')
$py - "$plain" /tmp/gp_json.$$ <<'PY'
import json, sys
plain, path = sys.argv[1], sys.argv[2]
d = json.load(open(path))
assert d["quantity"] == "velocity", d
for k in ("E", "eta", "gamma", "sigma_b", "x", "L"):
    assert k in d["inputs"], ("input missing", k)
assert d["inputs"]["E"] == 1 and d["inputs"]["eta"] == 2.5
assert "kappa" not in d["inputs"], "unused parameter echoed"
v = d["outputs"]["v"]
assert isinstance(v, float) and v == float(plain), (v, plain)
print("PASS eval --json: valid, inputs echoed with defaults, v round-trips (%r)" % v)
PY
"$gp" eval two_part sigma_b=2 E_l=1 E_r=1.25 eta_l=1.5 gamma_l=1.5 L_l=3 L_r=4 --json | $py -c '
import json,sys; d=json.load(sys.stdin); o=d["outputs"]
assert o["proportions_valid"] is True and o["proportion_residual"] is None and o["impedance_ratio_to_preserve"] is None
print("PASS two_part --json: booleans and nulls")'
"$gp" report --json | $py -c '
import json,sys; d=json.load(sys.stdin); assert len(d["scenes"]) >= 12; print("PASS report --json:", len(d["scenes"]), "scenes")'
rm -f /tmp/gp_json.$$
echo "3 passed, 0 failed"
