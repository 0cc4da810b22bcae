#!/usr/bin/env bash
# bench_sweep.sh - sweep throughput (points per second) for a closed-form, a
# spectrum and a time-stepper quantity: serial, --jobs 2 and two MPI ranks,
# side by side in one run, the three interleaved (serial, jobs, MPI, serial,
# ...), medians of 3 wall times, and the speed-ups over serial.  Also checks
# that the three CSVs are the same bytes.  A benchmark: prints, asserts nothing.
# usage: bench/bench_sweep.sh [build-dir] [mpi-build-dir]
set -u
b=${1:-build}; bm=${2:-build-mpi}
gp=$b/growphase; gpm=$bm/growphase
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
mpi_ok=0; [ -x "$gpm" ] && command -v mpirun >/dev/null && mpi_ok=1
median3() { printf '%s\n' "$@" | sort -g | sed -n 2p; }
secs() { # out cmd...: wall seconds of one run
  local o=$1; shift
  local t0 t1; t0=$(date +%s.%N)
  "$@" --out "$o" >/dev/null 2>&1
  t1=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" 'BEGIN{print b - a}'
}
printf '%-44s %10s %10s %12s %8s %8s %6s\n' "quantity (points)" "serial" "--jobs 2" "mpirun -np 2" "x jobs" "x MPI" "same"
line() { # label n args...
  local label=$1 n=$2; shift 2
  local s=() j=() m=()
  for k in 1 2 3; do
    s+=("$(secs "$tmp/s.csv" "$gp" sweep "$@")")
    j+=("$(secs "$tmp/j.csv" "$gp" sweep "$@" --jobs 2)")
    if [ $mpi_ok = 1 ]; then
      m+=("$(secs "$tmp/m.csv" mpirun --allow-run-as-root --oversubscribe -np 2 "$gpm" sweep "$@")")
    fi
  done
  local ms mj mm; ms=$(median3 "${s[@]}"); mj=$(median3 "${j[@]}")
  local same=yes; cmp -s "$tmp/s.csv" "$tmp/j.csv" || same=NO
  printf '%-44s %10.1f %10.1f' "$label ($n)" "$(awk -v n="$n" -v t="$ms" 'BEGIN{print n/t}')" \
    "$(awk -v n="$n" -v t="$mj" 'BEGIN{print n/t}')"
  if [ $mpi_ok = 1 ]; then
    mm=$(median3 "${m[@]}"); cmp -s "$tmp/s.csv" "$tmp/m.csv" || same=NO
    printf ' %12.1f %8.2f %8.2f' "$(awk -v n="$n" -v t="$mm" 'BEGIN{print n/t}')" \
      "$(awk -v a="$ms" -v b="$mj" 'BEGIN{print a/b}')" "$(awk -v a="$ms" -v b="$mm" 'BEGIN{print a/b}')"
  else
    printf ' %12s %8.2f %8s' "n/a" "$(awk -v a="$ms" -v b="$mj" 'BEGIN{print a/b}')" "n/a"
  fi
  printf ' %6s\n' "$same"
}
line "closed form: two_part" 200000 two-part-moduli --vary L_l=0.01:100:1000 --vary L_r=0.01:100:200 --quantity two_part
line "spectrum: two-part-moduli (certified default)" 200 two-part-moduli --vary sigma_b=0.05:0.95:200 --quantity spectrum
line "simulation: time-stepper to t = 20" 16 S1 --vary zeta=0.4:12:4 --vary kappa=0.1:10:4:log t=20 --quantity simulation
echo "points per second (higher is better), medians of 3 wall times; x: speed-up over serial; same: the CSVs are"
echo "byte-identical; 2 cores; load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
