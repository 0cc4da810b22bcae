#!/usr/bin/env bash
# bench_sweep.sh - sweep scaling for a closed-form, a spectrum and a time-stepper quantity: serial
# (--jobs 1), --jobs 2, and one and two MPI ranks (mpirun -np 1 / -np 2 --bind-to none), the four
# alternated round after round (ROUNDS, default 5), sweeps sized to several seconds of serial work so
# that start-up is a small part.  Prints per quantity: the median wall time of each, the medians of the
# per-round ratios (runs side by side), the MPI ratio net of the start-up of `mpirun -np K growphase
# sweep` of one point (median, measured alternated in the same run: mpirun, MPI_Init and MPI_Finalize,
# ~0.3-0.5 s with Open MPI 4.1, and the sweep's set-up; `--version` alone calls no MPI_Init and took
# ~0.1 s of those), and the CPU-independent figures from
# GROWPHASE_SWEEP_STATS: every thread's busy CPU time (evaluating, formatting, writing), summed per
# run, and the speed-up they allow: the serial busy time over the parallel run's critical path, the
# sum over its parallel regions of the busiest thread's CPU time, the most of any rank (what the run
# would take with a free core per thread: the serial fraction and the load imbalance at every
# region's end count, the machine's load does not).
# For the MPI runs also the medians of MPI_Init's wall time and of the loop's end to MPI_Finalize's
# (init_wall, finalize_wall of GROWPHASE_SWEEP_STATS, the most of any rank): start-up that is not mpirun's.
# Also checks that every CSV is the serial one, byte for byte.  A benchmark: prints, asserts nothing.
# The capacity lines (start and end) say what the machine gives this session: with other sessions busy
# and the kernel's autogroup scheduling, two threads get no more CPU than one, and no wall ratio can
# exceed 1 whatever the program does; then only the busy figures measure the sweep.
# Output goes to OUT_DIR (default /dev/shm, a tmpfs: the disk, shared with the other processes, is not
# measured; OUT_DIR=/tmp measures it too).
# Not under chrt -f or another real-time policy: the capacity check's busy loops would never yield.
# usage: bench/bench_sweep.sh [build-dir] [mpi-build-dir]
#        (env: ROUNDS, OUT_DIR, SIZE=small|full, ONLY=closed|spectrum|simulation)
set -u
b=${1:-build}; bm=${2:-build-mpi}
gp=$b/growphase; gpm=$bm/growphase
rounds=${ROUNDS:-5}
base=${OUT_DIR:-/dev/shm}; [ -d "$base" ] && [ -w "$base" ] || base=${TMPDIR:-/tmp}
tmp=$(mktemp -d "$base/bench_sweep.XXXXXX"); trap 'rm -rf "$tmp"' EXIT
mpi_ok=0; [ -x "$gpm" ] && command -v mpirun >/dev/null && mpi_ok=1
mpi=(mpirun --allow-run-as-root --oversubscribe --bind-to none)
median() { # (nan if any is: a binary without GROWPHASE_SWEEP_STATS has no busy times)
  printf '%s\n' "$@" | sort -g | awk '$1 == "nan" {n = 1} {a[NR] = $1}
    END {if (n) print "nan"; else if (NR % 2) print a[(NR + 1) / 2]; else print (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
# run TAG OUT cmd...: one run; appends "wall cpu busy_sum critical_path init finalize" to $tmp/TAG.t (init:
# MPI_Init's wall time, finalize: from the loop's end to MPI_Finalize's, the most of any rank; 0 without MPI)
run() {
  local tag=$1 o=$2; shift 2
  local t0 t1; t0=$(date +%s.%N)
  GROWPHASE_SWEEP_STATS=1 /usr/bin/time -f '%U %S' -o "$tmp/time" "$@" --out "$o" 2>"$tmp/err" >/dev/null
  t1=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" -v tf="$tmp/time" '
    /sweep stats:/ { for (i = 1; i <= NF; i++) {
                       if ($i ~ /^busy_cpu=/) { split(substr($i, 10), v, ","); for (k in v) s += v[k] }
                       if ($i ~ /^crit_cpu=/ && substr($i, 10) + 0 > m) m = substr($i, 10) + 0
                       if ($i ~ /^init_wall=/ && substr($i, 11) + 0 > iw) iw = substr($i, 11) + 0
                       if ($i ~ /^finalize_wall=/ && substr($i, 15) + 0 > fw) fw = substr($i, 15) + 0 } }
    END { getline l < tf; split(l, c, " "); printf "%.4f %.4f %.4f %.4f %.4f %.4f\n", b - a, c[1] + c[2], s, m, iw + 0, fw + 0 }' \
    "$tmp/err" >> "$tmp/$tag.t"
}
col() { awk -v c="$2" '{print $c}' "$tmp/$1.t"; }            # col TAG N: column N of every round
ratios() { # ratios A B CA CB: per round, A's column CA over B's column CB (CB defaults to CA)
  paste "$tmp/$1.t" "$tmp/$2.t" | awk -v c="$3" -v d="${4:-$3}" '{print ($(d + 6) > 0 ? $c / $(d + 6) : "nan")}'; }
startup() { # medians of mpirun -np 1 / -np 2 growphase sweep of one point, alternated
  local a=() c=() t0 t1 one=(sweep two-part-moduli --vary L_l=1:1:1 --vary L_r=1:1:1 --quantity two_part --out "$tmp/one.csv")
  for _ in $(seq "$rounds"); do
    t0=$(date +%s.%N); "${mpi[@]}" -np 1 "$gpm" "${one[@]}" >/dev/null 2>&1; t1=$(date +%s.%N)
    a+=("$(awk -v x="$t0" -v y="$t1" 'BEGIN{print y - x}')")
    t0=$(date +%s.%N); "${mpi[@]}" -np 2 "$gpm" "${one[@]}" >/dev/null 2>&1; t1=$(date +%s.%N)
    c+=("$(awk -v x="$t0" -v y="$t1" 'BEGIN{print y - x}')")
  done
  s1=$(median "${a[@]}"); s2=$(median "${c[@]}")
}
capacity() { # CPU seconds per second that one and two busy loops of this session get (2 s each)
  local one two
  /usr/bin/time -f '%U %S' -o "$tmp/cap" timeout 2 sh -c 'while :; do :; done'
  one=$(tail -1 "$tmp/cap" | awk '{print ($1 + $2) / 2}')
  /usr/bin/time -f '%U %S' -o "$tmp/cap" sh -c 'timeout 2 sh -c "while :; do :; done" & timeout 2 sh -c "while :; do :; done"; wait'
  two=$(tail -1 "$tmp/cap" | awk '{print ($1 + $2) / 2}')
  printf 'capacity: one busy loop gets %.2f CPU s per s, two get %.2f (wall ratios can show at most %.2fx)\n' \
    "$one" "$two" "$(awk -v a="$one" -v b="$two" 'BEGIN{print (a > 0 ? b / a : 0)}')"
}
line() { # label n args...
  local label=$1 n=$2; shift 2
  rm -f "$tmp"/{s,j,m1,m2}.t
  local same=yes
  for _ in $(seq "$rounds"); do
    run s "$tmp/s.csv" "$gp" sweep "$@"
    run j "$tmp/j.csv" "$gp" sweep "$@" --jobs 2
    cmp -s "$tmp/s.csv" "$tmp/j.csv" || same=NO; rm -f "$tmp/j.csv"
    if [ $mpi_ok = 1 ]; then
      run m1 "$tmp/m.csv" "${mpi[@]}" -np 1 "$gpm" sweep "$@"
      cmp -s "$tmp/s.csv" "$tmp/m.csv" || same=NO; rm -f "$tmp/m.csv"
      run m2 "$tmp/m.csv" "${mpi[@]}" -np 2 "$gpm" sweep "$@"
      cmp -s "$tmp/s.csv" "$tmp/m.csv" || same=NO; rm -f "$tmp/m.csv"
    fi
  done
  rm -f "$tmp/s.csv"
  local ws wj xj cs cj bs bj ij
  ws=$(median $(col s 1)); wj=$(median $(col j 1)); xj=$(median $(ratios s j 1))
  cs=$(median $(col s 2)); cj=$(median $(col j 2))
  bs=$(median $(col s 3)); bj=$(median $(col j 3)); ij=$(median $(ratios s j 3 4))
  printf '%s, %s points\n' "$label" "$n"
  printf '  %-14s %8s %8s %9s %9s %9s\n' "" "wall s" "x wall" "CPU s" "busy s" "x busy"
  printf '  %-14s %8.3f %8s %9.3f %9.3f %9s\n' "serial" "$ws" "" "$cs" "$bs" ""
  printf '  %-14s %8.3f %8.2f %9.3f %9.3f %9.2f   (over serial)\n' "--jobs 2" "$wj" "$xj" "$cj" "$bj" "$ij"
  if [ $mpi_ok = 1 ]; then
    local w1 w2 x2 xn c1 c2 b1 b2 i2
    w1=$(median $(col m1 1)); w2=$(median $(col m2 1)); x2=$(median $(ratios m1 m2 1))
    xn=$(median $(paste "$tmp/m1.t" "$tmp/m2.t" | awk -v a="$s1" -v b="$s2" '{print ($1 - a) / ($7 - b)}'))
    c1=$(median $(col m1 2)); c2=$(median $(col m2 2))
    b1=$(median $(col m1 3)); b2=$(median $(col m2 3)); i2=$(median $(ratios m1 m2 3 4))
    printf '  %-14s %8.3f %8s %9.3f %9.3f %9s\n' "mpirun -np 1" "$w1" "" "$c1" "$b1" ""
    printf '  %-14s %8.3f %8.2f %9.3f %9.3f %9.2f   (over -np 1; wall net of start-up: %.2f)\n' \
      "mpirun -np 2" "$w2" "$x2" "$c2" "$b2" "$i2" "$xn"
    printf '  %-14s MPI_Init %.3f / %.3f s, the loop'"'"'s end to MPI_Finalize'"'"'s %.3f / %.3f s (-np 1 / -np 2, medians)\n' \
      "" "$(median $(col m1 5))" "$(median $(col m2 5))" "$(median $(col m1 6))" "$(median $(col m2 6))"
  fi
  printf '  same bytes as serial: %s\n' "$same"
}
# full: each about 2-2.5 s of serial work on a quiet machine (the spectrum line had 2000 points, 0.62 s, until
# start-up was most of its -np 2 run; the simulation line 8 x 8 points, 1.4 s once the accurate scheme got faster)
if [ "${SIZE:-full}" = small ]; then nc=(1000 300) ns=200 nz=4; else nc=(2000 1500) ns=8000 nz=11; fi
echo "bench_sweep: $rounds rounds, output in $base ($(df -T "$base" | awk 'NR==2{print $2}')), $(nproc) cores," \
  "load average at the start: $(cut -d' ' -f1-3 /proc/loadavg)"
capacity
if [ $mpi_ok = 1 ]; then
  startup
  printf 'start-up (median): mpirun -np 1 growphase sweep (one point) %.3f s, -np 2 %.3f s\n' "$s1" "$s2"
fi
want() { [ -z "${ONLY:-}" ] || [ "$ONLY" = "$1" ]; }
want closed && line "closed form: two_part" $((nc[0] * nc[1])) two-part-moduli --vary "L_l=0.01:100:${nc[0]}" \
  --vary "L_r=0.01:100:${nc[1]}" --quantity two_part
want spectrum && line "spectrum: two-part-moduli (certified default)" "$ns" two-part-moduli --vary "sigma_b=0.05:0.95:$ns" \
  --quantity spectrum
want simulation && line "simulation: time-stepper to t = 20" $((nz * nz)) S1 --vary "zeta=0.4:12:$nz" --vary "kappa=0.1:10:$nz:log" \
  t=20 --quantity simulation
echo "wall s, CPU s (user + sys of the whole process, mpirun's included), busy s (the threads' CPU time"
echo "evaluating, formatting and writing, summed): medians of $rounds alternated rounds; x wall: median of the"
echo "per-round wall-time ratios; x busy: serial (or -np 1) busy time over the critical path of the same round (the"
echo "sum over parallel regions of the busiest thread's CPU time, the most of any rank: the speed-up with a free core"
echo "per thread); load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
capacity
