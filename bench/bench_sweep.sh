#!/usr/bin/env bash
# bench_sweep.sh - sweep throughput (points per second) for a closed-form, a
# spectrum and a time-stepper quantity: serial, --jobs 2 and two MPI ranks,
# side by side in one run (medians of 3).  A benchmark: prints, asserts nothing.
# usage: bench/bench_sweep.sh [build-dir] [mpi-build-dir]
set -u
b=${1:-build}; bm=${2:-build-mpi}
gp=$b/growphase; gpm=$bm/growphase
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
median3() { printf '%s\n' "$@" | sort -g | sed -n 2p; }
run() { # points label cmd...
  local n=$1; shift
  local ts=()
  for k in 1 2 3; do
    local t0=$(date +%s.%N)
    "$@" --out "$tmp/o.csv" >/dev/null 2>&1
    local t1=$(date +%s.%N)
    ts+=("$(awk -v a="$t0" -v b="$t1" 'BEGIN{print b - a}')")
  done
  local m; m=$(median3 "${ts[@]}")
  printf '%12.1f' "$(awk -v n="$n" -v m="$m" 'BEGIN{print n / m}')"
}
printf '%-42s %12s %12s %12s\n' "quantity (points)" "serial" "--jobs 2" "mpirun -np 2"
line() { # label n args...
  local label=$1 n=$2; shift 2
  printf '%-42s' "$label ($n)"
  run "$n" "$gp" sweep "$@"
  run "$n" "$gp" sweep "$@" --jobs 2
  if [ -x "$gpm" ] && command -v mpirun >/dev/null; then
    run "$n" mpirun --allow-run-as-root --oversubscribe -np 2 "$gpm" sweep "$@"
  else printf '%12s' "n/a"; fi
  echo
}
line "closed form: two_part" 200000 two-part-moduli --vary L_l=0.01:100:1000 --vary L_r=0.01:100:200 --quantity two_part
if "$gp" eval --list | grep -q '^spectrum '; then
  line "spectrum (ARPACK serialised)" 48 S1 --vary kappa=0.01:10:48:log --quantity spectrum
fi
line "simulation: time-stepper to t = 20" 24 S1 --vary zeta=0.4:12:6 --vary kappa=0.1:10:4:log t=20 --quantity simulation
echo "points per second (higher is better); 2 cores; the three columns were measured in this one run"
