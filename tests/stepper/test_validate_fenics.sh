#!/usr/bin/env bash
# test_validate_fenics.sh - `growphase validate` on the FEniCS peer's output
# (issue 5): the committed trajectories of bench/fenics_peer.py, the paper's
# scheme (Sec. S8) in FEniCS 2019 (Debian's python3-dolfin), scene
# imposed-determinate.  Needs no dolfin at test time: the CSVs are committed.
#   data/figures/fenics_imposed_determinate.csv      t = 0..300 every 0.5: valid (every claim holds)
#   data/figures/fenics_imposed_determinate_t20.csv  t = 0..20 every 0.1 (the benchmark's run):
#     the trajectory claim holds (the tail claims need the approach to L*, not reached by t = 20)
# usage: test_validate_fenics.sh path/to/growphase path/to/data/figures
set -u
gp=$1
fig=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
pass=0; fail=0
ok() { if eval "$2"; then pass=$((pass+1)); else echo "FAIL $1"; fail=$((fail+1)); fi; }

"$gp" validate imposed-determinate --trajectory "$fig/fenics_imposed_determinate.csv" >"$tmp/out" 2>&1; rc=$?
cat "$tmp/out"
ok "FEniCS trajectory to t = 300 is valid for imposed-determinate (rc=$rc)" '[ $rc -eq 0 ] && grep -q "^valid" "$tmp/out"'
ok "... its trajectory, steady size and approach rate claims all hold" \
   '[ "$(grep -cE "^(trajectory L\(t\)|steady size L\*|approach rate) .* holds$" "$tmp/out")" -eq 3 ]'
"$gp" validate imposed-determinate --trajectory "$fig/fenics_imposed_determinate_t20.csv" >"$tmp/out20" 2>&1; rc=$?
cat "$tmp/out20"
ok "FEniCS trajectory to t = 20: the trajectory claim holds, the steady claims cannot be told yet (rc=$rc)" \
   '[ $rc -eq 0 ] && grep -qE "^trajectory L\(t\) .* holds$" "$tmp/out20" && grep -q "cannot tell" "$tmp/out20"'
# the same scheme: FEniCS's L(20) equals growphase's paper scheme to rounding
L20=$(awk -F, '$1 == 20 { print $2 }' "$fig/fenics_imposed_determinate_t20.csv")
G20=$("$gp" simulate sigma_b=0.5 --t-end 20 --every 20 --out - 2>/dev/null | awk -F, '$1 == 20 { print $2 }')
ok "FEniCS L(20) = $L20 equals growphase paper L(20) = $G20 to 1e-9" \
   "awk -v a=$L20 -v b=$G20 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d < 1e-9) }'"
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
