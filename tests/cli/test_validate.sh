#!/usr/bin/env bash
# test_validate.sh - `growphase validate` accepts trajectories from
# growphase's own two schemes (paper and accurate) for determinate,
# indeterminate and two-part scenes, and rejects a trajectory that is 1% off
# (exit 1) and a malformed file (exit 2, with the line number).
# usage: test_validate.sh path/to/growphase
set -u
gp=$1
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
pass=0; fail=0
ok() { if eval "$2"; then pass=$((pass+1)); else echo "FAIL $1"; fail=$((fail+1)); fi; }
two="E_l=1 E_r=1 eta_l=1.5 gamma_l=1.5 eta_r=1 gamma_r=1 sigma_b=2 L_l0=10 L_r0=20"
for scheme in paper accurate; do
  "$gp" simulate sigma_b=0.5 --t-end 300 --every 0.5 --scheme $scheme --out "$tmp/det.csv" >/dev/null 2>&1
  "$gp" validate imposed-determinate --trajectory "$tmp/det.csv" >"$tmp/out" 2>&1
  ok "imposed-determinate, $scheme scheme, is valid" '[ $? -eq 0 ] || grep -q "^valid" "$tmp/out"'
  "$gp" simulate sigma_b=1.5 --t-end 40 --every 0.25 --scheme $scheme --out "$tmp/ind.csv" >/dev/null 2>&1
  "$gp" validate imposed-indeterminate --trajectory "$tmp/ind.csv" >"$tmp/out" 2>&1; rc=$?
  ok "imposed-indeterminate, $scheme scheme, is valid (rc=$rc)" '[ $rc -eq 0 ]'
done
"$gp" simulate $two --t-end 20 --every 0.25 --out "$tmp/two.csv" >/dev/null 2>&1
"$gp" validate two-part-untuned-1to2 --trajectory "$tmp/two.csv" --json >"$tmp/out.json" 2>&1; rc=$?
ok "two-part-untuned-1to2, paper scheme, is valid (rc=$rc)" '[ $rc -eq 0 ]'
ok "two-part validation reports the fraction claim" 'grep -q "fraction L_l/L" "$tmp/out.json"'
awk -F, 'NR==1{print; next}{ $2 = $2 * 1.01; print }' OFS=, "$tmp/det.csv" > "$tmp/bad.csv"
"$gp" validate imposed-determinate --trajectory "$tmp/bad.csv" >"$tmp/out" 2>&1; rc=$?
ok "a trajectory 1% off is NOT valid (exit 1)" '[ $rc -eq 1 ] && grep -q FAILS "$tmp/out"'
printf 't,L\n0,10\n1,abc\n2,11\n' > "$tmp/mal.csv"
"$gp" validate imposed-determinate --trajectory "$tmp/mal.csv" >"$tmp/out" 2>"$tmp/err"; rc=$?
ok "a malformed trajectory is refused with its line number (exit 2)" '[ $rc -eq 2 ] && grep -q "mal.csv:3" "$tmp/err"'
printf 'time,length\n0,10\n' > "$tmp/hdr.csv"
"$gp" validate imposed-determinate --trajectory "$tmp/hdr.csv" >"$tmp/out" 2>"$tmp/err"; rc=$?
ok "a file without t and L columns is refused (exit 2)" '[ $rc -eq 2 ] && grep -q "columns t and L" "$tmp/err"'
# S1 to its t_end = 200: the tail is not yet linear (its fitted rate is 12% high), so the approach
# rate cannot be told (it was a failure); to t = 400 it holds
"$gp" simulate S1 --out "$tmp/s1.csv" >/dev/null 2>&1
"$gp" validate S1 --trajectory "$tmp/s1.csv" >"$tmp/out" 2>&1; rc=$?
ok "S1 to t = 200: valid so far, the approach rate cannot be told (rc=$rc)" \
  '[ $rc -eq 0 ] && grep -qE "^approach rate .* cannot tell$" "$tmp/out"'
"$gp" simulate S1 --t-end 400 --out "$tmp/s1b.csv" >/dev/null 2>&1
"$gp" validate S1 --trajectory "$tmp/s1b.csv" >"$tmp/out" 2>&1; rc=$?
ok "S1 to t = 400: the approach rate holds (rc=$rc)" '[ $rc -eq 0 ] && grep -qE "^approach rate .* holds$" "$tmp/out"'
"$gp" validate two-part-untuned-1to2 --trajectory "$tmp/det.csv" >"$tmp/out" 2>"$tmp/err"; rc=$?
ok "a two-part scene needs L_l and L_r (exit 2)" '[ $rc -eq 2 ]'
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
