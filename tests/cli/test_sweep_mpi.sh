#!/usr/bin/env bash
# test_sweep_mpi.sh - the same sweep under `mpirun -np 2` writes the same CSV
# as the serial run, row for row (also when resumed after a cut).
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
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
