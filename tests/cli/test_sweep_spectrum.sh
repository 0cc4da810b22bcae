#!/usr/bin/env bash
# test_sweep_spectrum.sh - `growphase sweep` of the `spectrum` quantity (flagged
# GP_QUANTITY_SERIAL: the ARPACK path is not reentrant) gives the same CSV
# with --jobs 2 as with --jobs 1, every point evaluated, and S1 is stable at
# kappa tau = 10 but oscillatory-unstable at kappa tau = 0.01.
# usage: test_sweep_spectrum.sh path/to/growphase
set -u
gp=$1
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
pass=0; fail=0
ok() { if eval "$2"; then pass=$((pass+1)); else echo "FAIL $1"; fail=$((fail+1)); fi; }
args=(S1 --vary kappa=0.01:10:12:log --quantity spectrum)
"$gp" sweep "${args[@]}" --jobs 2 --out "$tmp/A.csv" 2>"$tmp/err2"
"$gp" sweep "${args[@]}" --jobs 1 --out "$tmp/B.csv" 2>"$tmp/err1"
ok "--jobs 2 and --jobs 1 give identical CSV" 'cmp -s "$tmp/A.csv" "$tmp/B.csv"'
ok "header and 12 rows" '[ "$(wc -l < "$tmp/A.csv")" -eq 13 ] && head -1 "$tmp/A.csv" | grep -q "^kappa,status,mu1_re,mu1_im,mu2_re"'
ok "every point ok" '[ "$(grep -c ",ok," "$tmp/A.csv")" -eq 12 ]'
ok "kappa = 10: stable" 'tail -1 "$tmp/A.csv" | grep -q ",true,false,1,"'
ok "kappa = 0.01: unstable and oscillatory" 'sed -n 2p "$tmp/A.csv" | grep -q ",false,true,1,"'
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
