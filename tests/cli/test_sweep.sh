#!/usr/bin/env bash
# test_sweep.sh - `growphase sweep`: the CSV is identical whatever --jobs; a
# sweep cut in the middle of a row (as by an interruption) and continued
# with --resume gives the same file as an uninterrupted one; SIGINT leaves
# whole rows and exit status 130; failed points are rows with status failed.
# usage: test_sweep.sh path/to/growphase
set -u
gp=$1
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
pass=0; fail=0
ok() { if eval "$2"; then pass=$((pass+1)); else echo "FAIL $1"; fail=$((fail+1)); fi; }
args=(imposed-determinate --vary sigma_b=0.1:1.3:13 --vary L0=1:1000:7:log --quantity steady)
"$gp" sweep "${args[@]}" --jobs 1 --out "$tmp/s1.csv" 2>/dev/null
"$gp" sweep "${args[@]}" --jobs 2 --out "$tmp/s2.csv" 2>/dev/null
ok "serial and --jobs 2 give identical CSV" 'cmp -s "$tmp/s1.csv" "$tmp/s2.csv"'
ok "header and 91 rows" '[ "$(wc -l < "$tmp/s1.csv")" -eq 92 ] && head -1 "$tmp/s1.csv" | grep -q "^sigma_b,L0,status,length_ratio"'
ok "points beyond the threshold are failed rows" '[ "$(grep -c ",failed," "$tmp/s1.csv")" -eq 28 ]'
# cut the file in the middle of row 40, as an interrupted run would leave it at worst
head -c "$(head -n 40 "$tmp/s1.csv" | wc -c)" "$tmp/s1.csv" > "$tmp/cut.csv"; printf '0.5,1' >> "$tmp/cut.csv"
"$gp" sweep "${args[@]}" --jobs 2 --out "$tmp/cut.csv" --resume 2>/dev/null
ok "resume after a cut row reproduces the whole sweep" 'cmp -s "$tmp/s1.csv" "$tmp/cut.csv"'
"$gp" sweep "${args[@]}" --out "$tmp/s1.csv" --resume 2>/dev/null
ok "resume of a finished sweep changes nothing" 'cmp -s "$tmp/s1.csv" "$tmp/s2.csv"'
"$gp" sweep imposed-determinate --vary L0=1:2:3 --quantity velocity --out "$tmp/other.csv" 2>/dev/null
"$gp" sweep "${args[@]}" --out "$tmp/other.csv" --resume 2>/dev/null; rc=$?
ok "resume refuses a file with another header (exit 2)" '[ $rc -eq 2 ]'
# a small Fig. 2(a): time-stepper summaries over zeta f(rho0)/E and kappa tau, serial and parallel
fig=(S1 --vary zeta=0.4:12:3 --vary kappa=0.01:100:3:log t=10 --quantity simulation)
"$gp" sweep "${fig[@]}" --out "$tmp/f1.csv" 2>/dev/null
"$gp" sweep "${fig[@]}" --jobs 2 --out "$tmp/f2.csv" 2>/dev/null
ok "time-stepper sweep: serial and --jobs 2 identical" 'cmp -s "$tmp/f1.csv" "$tmp/f2.csv" && [ "$(grep -c ",ok," "$tmp/f1.csv")" -eq 9 ]'
head -n 5 "$tmp/f1.csv" > "$tmp/f3.csv"
"$gp" sweep "${fig[@]}" --jobs 2 --out "$tmp/f3.csv" --resume 2>/dev/null
ok "time-stepper sweep resumed gives the same CSV" 'cmp -s "$tmp/f1.csv" "$tmp/f3.csv"'
# Many chunks and blocks: a closed-form sweep of 40000 points (chunks grow to thousands of points, cut
# into blocks written as one writev per chunk): --jobs 1, 2, 3 and standard output give the same bytes;
# three rows against the same points swept alone (one point, one block: none of the chunking).
many=(two-part-moduli --vary L_l=0.01:100:400 --vary L_r=0.01:100:100 --quantity two_part)
"$gp" sweep "${many[@]}" --out "$tmp/m1.csv" 2>/dev/null
"$gp" sweep "${many[@]}" --jobs 2 --out "$tmp/m2.csv" 2>/dev/null
"$gp" sweep "${many[@]}" --jobs 3 --out "$tmp/m3.csv" 2>/dev/null
"$gp" sweep "${many[@]}" --jobs 2 2>/dev/null | cat > "$tmp/m4.csv"
ok "40000 points: --jobs 1, 2, 3 and stdout give identical CSV" \
  'cmp -s "$tmp/m1.csv" "$tmp/m2.csv" && cmp -s "$tmp/m1.csv" "$tmp/m3.csv" && cmp -s "$tmp/m1.csv" "$tmp/m4.csv"'
ok "40000 points: header and 40000 rows" '[ "$(wc -l < "$tmp/m1.csv")" -eq 40001 ]'
single_ok=1
for k in 1 23457 40000; do
  row=$(sed -n "$((k + 1))p" "$tmp/m1.csv"); ll=${row%%,*}; rest=${row#*,}; lr=${rest%%,*}
  one=$("$gp" sweep two-part-moduli --vary "L_l=$ll:$ll:1" --vary "L_r=$lr:$lr:1" --quantity two_part 2>/dev/null | sed -n 2p)
  [ "$one" = "$row" ] || { single_ok=0; echo "row $k: $row"; echo "alone: $one"; }
done
ok "rows 1, 23457 and 40000 equal the points swept alone" '[ $single_ok = 1 ]'
# A file whose rows end in a hole (zeros, as a killed MPI rank writing its blocks at offsets leaves it)
# and then more rows: --resume keeps the rows before the hole and writes the rest.
{ head -n 20001 "$tmp/m1.csv"; head -c 4096 /dev/zero; sed -n 21000,21100p "$tmp/m1.csv"; } > "$tmp/hole.csv"
"$gp" sweep "${many[@]}" --jobs 2 --out "$tmp/hole.csv" --resume 2>/dev/null
ok "resume after a hole reproduces the whole sweep" 'cmp -s "$tmp/m1.csv" "$tmp/hole.csv"'
"$gp" sweep "${args[@]}" --jobs 2 --out /dev/null 2>/dev/null; rc=$?
ok "--out /dev/null (not fsync-able) exits 0" '[ $rc -eq 0 ]'
rm -f "$tmp"/m[1-4].csv "$tmp/hole.csv"
# SIGINT in the middle of a long sweep: exit 130, whole rows only.  Time-stepper points (~3 ms each,
# 100000 of them: minutes of work) so that no machine finishes before the signal; the signal is sent
# once rows have appeared (polled, up to 60 s), not after a fixed sleep.
long=(S1 --vary zeta=0.4:3:100000 t=2 --quantity simulation)
rows_of() { [ -f "$1" ] && echo $(($(wc -l < "$1") - 1)) || echo -1; }
wait_rows() { # wait_rows FILE MORE_THAN: until FILE has more rows than MORE_THAN
  for _ in $(seq 600); do [ "$(rows_of "$1")" -gt "$2" ] && return 0; sleep 0.1; done; return 1; }
"$gp" sweep "${long[@]}" --out "$tmp/big.csv" 2>/dev/null &
pid=$!; wait_rows "$tmp/big.csv" 0; kill -INT $pid; wait $pid; rc=$?
ok "SIGINT exits with 130" '[ $rc -eq 130 ]'
ok "interrupted file ends with a whole row" '[ "$(tail -c 1 "$tmp/big.csv" | od -An -c | tr -d " ")" = "\n" ]'
n=$(rows_of "$tmp/big.csv")
"$gp" sweep "${long[@]}" --out "$tmp/big.csv" --resume 2>/dev/null &
pid=$!; wait_rows "$tmp/big.csv" "$n"; kill -TERM $pid; wait $pid; rc=$?
m=$(rows_of "$tmp/big.csv")
ok "SIGTERM exits with 143 and --resume continued ($n -> $m rows)" '[ $rc -eq 143 ] && [ $m -gt $n ] && [ $m -lt 100000 ]'
ok "rows of the resumed file are in grid order with no gaps" \
  "awk -F, 'NR>1 && \$2!=\"ok\"{bad=1} NR>2 && (\$1 - p < 0.99 * 2.6 / 99999 || \$1 - p > 1.01 * 2.6 / 99999){bad=1} NR>1{p=\$1} END{exit bad}' \"$tmp/big.csv\""
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
