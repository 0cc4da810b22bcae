#!/usr/bin/env bash
# test_signals.sh - SIGINT/SIGTERM during `simulate` leave whole, valid output
# files (the trajectory up to the last output time) and exit 130/143 promptly.
# (`sweep` is tested in test_sweep.sh.)   usage: test_signals.sh path/to/growphase
set -u
gp=$1
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
pass=0; fail=0
ok() { if eval "$2"; then pass=$((pass+1)); else echo "FAIL $1"; fail=$((fail+1)); fi; }
for sig in INT TERM; do
  want=$([ $sig = INT ] && echo 130 || echo 143)
  "$gp" simulate sigma_b=1.5 --t-end 100000 --every 5 --out "$tmp/$sig.csv" --fields "$tmp/$sig.f.csv" >/dev/null 2>"$tmp/err" &
  pid=$!; sleep 1.5; t0=$(date +%s%N); kill -$sig $pid; wait $pid; rc=$?; t1=$(date +%s%N)
  ok "SIG$sig: exit $want (got $rc)" '[ $rc -eq $want ]'
  echo "SIG$sig: stopped $(( (t1 - t0) / 1000000 )) ms after the signal (printed, not asserted: no timing thresholds in tests)"
  ok "SIG$sig: trajectory file is whole (header, rows of 3 numbers, ends with a newline)" \
    "head -1 '$tmp/$sig.csv' | grep -q '^t,L,dLdt' && awk -F, 'NR>1 && NF!=3{bad=1} END{exit bad}' '$tmp/$sig.csv' && [ \"\$(tail -c 1 '$tmp/$sig.csv' | od -An -c | tr -d ' ')\" = '\n' ]"
  ok "SIG$sig: fields file is whole" "awk -F, 'NR>1 && NF!=6{bad=1} END{exit bad}' '$tmp/$sig.f.csv'"
  ok "SIG$sig: no temporary files left" '! ls "$tmp"/*.tmp.* >/dev/null 2>&1'
  ok "SIG$sig: says where it stopped" 'grep -q "interrupted by signal" "$tmp/err"'
done
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
