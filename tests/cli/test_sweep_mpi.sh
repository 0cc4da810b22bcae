#!/usr/bin/env bash
# test_sweep_mpi.sh - the same sweep under `mpirun -np 2` and `-np 3` writes the same CSV
# as the serial run, byte for byte: into a file (each rank writes its own blocks at their
# offsets: GROWPHASE_SWEEP_STATS says mode=pwrite) and to standard output (rank 0 gathers:
# mode=gather), with --jobs 2, when resumed after a cut, and after SIGTERM (whole rows,
# in grid order, resumable).
# usage: test_sweep_mpi.sh path/to/growphase (built with -DGP_MPI=ON)
set -u
gp=$1
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
mpi=(mpirun --allow-run-as-root --oversubscribe -np 2)
pass=0; fail=0
ok() { if eval "$2"; then pass=$((pass+1)); else echo "FAIL $1"; fail=$((fail+1)); fi; }
args=(imposed-determinate --vary sigma_b=0.1:1.3:13 --vary L0=1:1000:7:log --quantity steady)
"$gp" sweep "${args[@]}" --out "$tmp/serial.csv" 2>/dev/null
"${mpi[@]}" "$gp" sweep "${args[@]}" --out "$tmp/mpi.csv" 2>/dev/null
ok "mpirun -np 2 gives the serial CSV" 'cmp -s "$tmp/serial.csv" "$tmp/mpi.csv"'
"${mpi[@]}" "$gp" sweep "${args[@]}" --jobs 2 --out "$tmp/mpi2.csv" 2>/dev/null
ok "mpirun -np 2 with --jobs 2 gives the serial CSV" 'cmp -s "$tmp/serial.csv" "$tmp/mpi2.csv"'
head -n 30 "$tmp/serial.csv" > "$tmp/cut.csv"; printf '0.4,3' >> "$tmp/cut.csv"
"${mpi[@]}" "$gp" sweep "${args[@]}" --out "$tmp/cut.csv" --resume 2>/dev/null
ok "mpirun resume after a cut row gives the serial CSV" 'cmp -s "$tmp/serial.csv" "$tmp/cut.csv"'
fig=(S1 --vary zeta=0.4:12:3 --vary kappa=0.01:100:3:log t=10 --quantity simulation)
"$gp" sweep "${fig[@]}" --out "$tmp/f1.csv" 2>/dev/null
"${mpi[@]}" "$gp" sweep "${fig[@]}" --out "$tmp/f2.csv" 2>/dev/null
ok "time-stepper sweep (small Fig. 2(a)): mpirun -np 2 gives the serial CSV" 'cmp -s "$tmp/f1.csv" "$tmp/f2.csv"'
# many chunks and blocks (40000 closed-form points): the ranks' blocks at their offsets, or gathered
many=(two-part-moduli --vary L_l=0.01:100:400 --vary L_r=0.01:100:100 --quantity two_part)
"$gp" sweep "${many[@]}" --out "$tmp/m.csv" 2>/dev/null
for np in 2 3; do
  GROWPHASE_SWEEP_STATS=1 mpirun --allow-run-as-root --oversubscribe -np $np "$gp" sweep "${many[@]}" \
    --out "$tmp/p$np.csv" 2>"$tmp/perr"
  ok "40000 points, -np $np into a file: the serial CSV, each rank writing its blocks" \
    'cmp -s "$tmp/m.csv" "$tmp/p$np.csv" && [ "$(grep -c "mode=pwrite" "$tmp/perr")" -eq $np ]'
  GROWPHASE_SWEEP_STATS=1 mpirun --allow-run-as-root --oversubscribe -np $np "$gp" sweep "${many[@]}" \
    2>"$tmp/gerr" | cat > "$tmp/g$np.csv"
  ok "40000 points, -np $np to stdout: the serial CSV, gathered by rank 0" \
    'cmp -s "$tmp/m.csv" "$tmp/g$np.csv" && [ "$(grep -c "mode=gather" "$tmp/gerr")" -eq $np ]'
done
"${mpi[@]}" "$gp" sweep "${many[@]}" --jobs 2 --out "$tmp/pj.csv" 2>/dev/null
ok "40000 points, -np 2 --jobs 2: the serial CSV" 'cmp -s "$tmp/m.csv" "$tmp/pj.csv"'
{ head -n 20001 "$tmp/m.csv"; head -c 4096 /dev/zero; sed -n 21000,21100p "$tmp/m.csv"; } > "$tmp/hole.csv"
"${mpi[@]}" "$gp" sweep "${many[@]}" --out "$tmp/hole.csv" --resume 2>/dev/null
ok "-np 2 resume after a hole (a killed rank's unwritten block) gives the serial CSV" 'cmp -s "$tmp/m.csv" "$tmp/hole.csv"'
# chunks at the several-rank cap (2/3 of 2^17 points, 85 points a block): each rank one range of
# blocks per chunk, the ranges' order reversed every other chunk (the first, smaller chunks dealt in rounds)
big=(two-part-moduli --vary L_l=0.01:100:500 --vary L_r=0.01:100:401 --quantity two_part)
"$gp" sweep "${big[@]}" --out "$tmp/m.csv" 2>/dev/null
for np in 2 3; do
  mpirun --allow-run-as-root --oversubscribe -np $np "$gp" sweep "${big[@]}" --out "$tmp/p$np.csv" 2>/dev/null
  ok "200500 points, -np $np into a file (ranges of blocks): the serial CSV" 'cmp -s "$tmp/m.csv" "$tmp/p$np.csv"'
done
mpirun --allow-run-as-root --oversubscribe -np 2 "$gp" sweep "${big[@]}" 2>/dev/null | cat > "$tmp/g2.csv"
ok "200500 points, -np 2 to stdout (ranges of blocks, gathered): the serial CSV" 'cmp -s "$tmp/m.csv" "$tmp/g2.csv"'
"${mpi[@]}" "$gp" sweep "${big[@]}" --jobs 2 --out "$tmp/pj.csv" 2>/dev/null
ok "200500 points, -np 2 --jobs 2 (ranges of blocks): the serial CSV" 'cmp -s "$tmp/m.csv" "$tmp/pj.csv"'
rm -f "$tmp"/[pgm]*.csv "$tmp/hole.csv"
# SIGTERM to mpirun in the middle of a long sweep (time-stepper points, minutes of work): the file holds
# whole rows in grid order with no hole, and --resume under mpirun continues it
long=(S1 --vary zeta=0.4:3:100000 t=2 --quantity simulation)
rows_of() { [ -f "$1" ] && echo $(($(wc -l < "$1") - 1)) || echo -1; }
wait_rows() { for _ in $(seq 600); do [ "$(rows_of "$1")" -gt "$2" ] && return 0; sleep 0.1; done; return 1; }
in_order() { awk -F, 'NR>1 && $2!="ok"{bad=1} NR>2 && ($1 - p < 0.99 * 2.6 / 99999 || $1 - p > 1.01 * 2.6 / 99999){bad=1}
  NR>1{p=$1} END{exit bad}' "$1" && [ "$(tr -d '\000' < "$1" | wc -c)" -eq "$(wc -c < "$1")" ] &&
  [ "$(tail -c 1 "$1" | od -An -c | tr -d " ")" = "\n" ]; }
"${mpi[@]}" "$gp" sweep "${long[@]}" --out "$tmp/big.csv" 2>/dev/null &
pid=$!; wait_rows "$tmp/big.csv" 0; kill -TERM $pid; wait $pid
n=$(rows_of "$tmp/big.csv")
ok "SIGTERM to mpirun: whole rows in grid order, no hole ($n rows)" '[ "$n" -gt 0 ] && in_order "$tmp/big.csv"'
"${mpi[@]}" "$gp" sweep "${long[@]}" --out "$tmp/big.csv" --resume 2>/dev/null &
pid=$!; wait_rows "$tmp/big.csv" "$n"; kill -TERM $pid; wait $pid
m=$(rows_of "$tmp/big.csv")
ok "--resume under mpirun continued ($n -> $m rows), in grid order" '[ "$m" -gt "$n" ] && [ "$m" -lt 100000 ] && in_order "$tmp/big.csv"'
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
