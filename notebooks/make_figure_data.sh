#!/usr/bin/env bash
# make_figure_data.sh - write every figure's data, as CSV, under data/figures/.
#
#   notebooks/make_figure_data.sh            # full data (about 10-15 min on 2 cores)
#   QUICK=1 notebooks/make_figure_data.sh    # small versions in ~1 min, written to
#                                            # $OUT (default /tmp/growphase-figures-quick)
#
# Environment: GP (the growphase binary; default build-nb/growphase, else
# build/growphase), OUT (output folder), JOBS (sweep threads, default 2),
# QUICK (0 or 1).  Notebooks read $GP_FIGURE_DATA (default data/figures).
#
# Only the growphase CLI computes anything here.  notebooks/json2csv.py
# reshapes JSON summaries into CSV rows and awk trims field snapshots to six
# significant digits (to keep the committed data small); neither does numerics.
# Units throughout (MODEL.md defaults E = eta = gamma = 1, L0 = 10): times in
# tau = eta/E, lengths in ell = sqrt(eta/gamma), stresses in E, rates in 1/tau,
# velocities in ell/tau.  Each CSV (except the resumable sweep fig2a.csv, whose
# columns data/figures/README.md describes) starts with '# ' comment lines that
# give the command and the units, then one header row.
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$ROOT"
QUICK=${QUICK:-0}
JOBS=${JOBS:-2}
if [[ -z "${GP:-}" ]]; then
  if [[ -x build-nb/growphase ]]; then GP=$ROOT/build-nb/growphase; else GP=$ROOT/build/growphase; fi
fi
[[ -x "$GP" ]] || { echo "make_figure_data.sh: no growphase binary at $GP (build it first)" >&2; exit 2; }
if [[ "$QUICK" == 1 ]]; then OUT=${OUT:-/tmp/growphase-figures-quick}; else OUT=${OUT:-$ROOT/data/figures}; fi
mkdir -p "$OUT"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
J2C="/usr/bin/python3 $ROOT/notebooks/json2csv.py"
UNITS="units: t in tau = eta/E; x, u, L, L_l, L_r in ell = sqrt(eta/gamma) (L0 = 10 ell); v, dLdt in ell/tau; rho in rho0"
T0=$(date +%s)
say() { echo "[make_figure_data $(( $(date +%s) - T0 ))s] $*" >&2; }
q() { if [[ "$QUICK" == 1 ]]; then echo "$2"; else echo "$1"; fi; }  # q FULL QUICK

# with_comment DEST COMMENT SRC: DEST = comment lines + SRC
with_comment() {
  { printf '%s\n' "$2" | sed 's/^/# /'; cat "$3"; } > "$1.part" && mv "$1.part" "$1"
}

# sim NAME COMMENT ARGS...: growphase simulate ARGS --out, L(t) rows to $OUT/NAME.csv,
# the JSON summary to $TMP/NAME.json (collected into a *_runs.csv by the caller)
sim() {
  local name=$1 comment=$2
  shift 2
  "$GP" simulate "$@" --out "$TMP/$name.csv" --json > "$TMP/$name.json"
  with_comment "$OUT/$name.csv" "$comment
command: growphase simulate $*
$UNITS" "$TMP/$name.csv"
}

# sweep NAME COMMENT ARGS...: growphase sweep ARGS --out, rows to $OUT/NAME.csv
sweep() {
  local name=$1 comment=$2
  shift 2
  "$GP" sweep "$@" --jobs "$JOBS" --out "$TMP/$name.csv" 2> "$TMP/$name.err" || { cat "$TMP/$name.err" >&2; return 1; }
  with_comment "$OUT/$name.csv" "$comment
command: growphase sweep $* --jobs $JOBS
$UNITS" "$TMP/$name.csv"
}

TWO_UNTUNED="E_l=1 E_r=1 eta_l=1.5 gamma_l=1.5 eta_r=1 gamma_r=1 sigma_b=2"
TWO_MATCHED="E_l=1 E_r=1 eta_l=2 gamma_l=2 eta_r=1 gamma_r=1 sigma_b=2 L_l0=10 L_r0=20"

# ---- Fig. 2(a): phase diagram (the resumable sweep; also feeds Fig. 2(c)) ----------
if [[ "$QUICK" == 1 ]]; then
  say "fig2a (quick grid)"
  "$GP" sweep S1 --vary zeta=0.4:12:6 --vary kappa=0.1:10:3:log t=30 --quantity simulation \
    --jobs "$JOBS" --out "$OUT/fig2a.csv" 2> "$TMP/fig2a.err" || { cat "$TMP/fig2a.err" >&2; exit 1; }
else
  say "fig2a: growphase sweep S1 --vary zeta=0.4:12:15 --vary kappa=0.01:100:9:log t=100 --quantity simulation --resume"
  resume=""
  [[ -s "$OUT/fig2a.csv" ]] && resume="--resume"
  "$GP" sweep S1 --vary zeta=0.4:12:15 --vary kappa=0.01:100:9:log t=100 --quantity simulation \
    --jobs "$JOBS" --out "$OUT/fig2a.csv" $resume 2> "$TMP/fig2a.err" || { cat "$TMP/fig2a.err" >&2; exit 1; }
fi
say "fig2a closed forms: steady (c < 1) and growth_rate (c > 1) on fine grids of zeta"
sweep fig2_closed_steady "closed form L*/L0 = 1/(1 - c), c = zeta f(rho0)/E = zeta/4 (length_ratio)" \
  S1 --vary zeta=0:3.96:100 --quantity steady
sweep fig2_closed_rate "closed form asymptotic growth rate dLdt_asymptotic = 2 (c - 1) E/Z (ell/tau); (tau/L0) dL/dt = dLdt_asymptotic/10" \
  S2 --vary zeta=4.04:12:100 --quantity growth_rate L=1000

# ---- Fig. 2(b): L(t) for three values of c --------------------------------------------
say "fig2b: L(t) at c = 0.5, 1, 2.5 (kappa tau = 1)"
TB=$(q 300 40)
for z in 2 4 10; do
  sim "fig2b_zeta$z" "Fig. 2(b): L(t), zeta = $z (c = zeta/4), kappa tau = 1, paper scheme" \
    zeta=$z kappa=1 --t-end "$TB" --every "$(q 1 1)"
done
$J2C rows "$OUT/fig2b_runs.csv" zeta:2,c:0.5="$TMP/fig2b_zeta2.json" zeta:4,c:1="$TMP/fig2b_zeta4.json" \
  zeta:10,c:2.5="$TMP/fig2b_zeta10.json"
sweep fig2b_closed_growing "closed form L(t) of the perennially growing solution at c = 2.5 (growing_length)" \
  S2 --vary t=0:"$TB":61 --quantity growing_length

# ---- Fig. 2(c): L*/L0 from long runs (the growth rate comes from fig2a.csv) ----------
say "fig2c: long runs for L*/L0 below the threshold"
sweep fig2c_steady "Fig. 2(c): L(t_end)/L0 from the time-stepper, long runs below the threshold (L_ratio), beside L_ratio_closed" \
  S1 --vary zeta="$(q 0.4:2.8:7 0.4:2.8:3)" $(q "--vary kappa=0.1:10:3:log" "kappa=1") t="$(q 1000 100)" --quantity simulation

# ---- Fig. 3: two-part fractions against log t -----------------------------------------
say "fig3: two-part tissue, 1:1, 1:2, 1:3 and matched"
T3=$(q 400 60)
sim fig3_1to1 "Fig. 3: untuned two-part tissue, L_l0:L_r0 = 1:1 (Z_l = 1.5, Z_r = 1)" $TWO_UNTUNED L_l0=15 L_r0=15 --t-end "$T3" --every 0.25
sim fig3_1to2 "Fig. 3: untuned two-part tissue, L_l0:L_r0 = 1:2" $TWO_UNTUNED L_l0=10 L_r0=20 --t-end "$T3" --every 0.25
sim fig3_1to3 "Fig. 3: untuned two-part tissue, L_l0:L_r0 = 1:3" $TWO_UNTUNED L_l0=7.5 L_r0=22.5 --t-end "$T3" --every 0.25
sim fig3_matched "Fig. 3: impedance-matched two-part tissue, Z_l/Z_r = 2 = L_r0/L_l0" $TWO_MATCHED --t-end "$T3" --every 0.25
$J2C rows "$OUT/fig3_runs.csv" case:1to1="$TMP/fig3_1to1.json" case:1to2="$TMP/fig3_1to2.json" \
  case:1to3="$TMP/fig3_1to3.json" case:matched="$TMP/fig3_matched.json"
"$GP" eval fractions $TWO_UNTUNED --json > "$TMP/fr_untuned.json"
"$GP" eval fractions E_l=1 E_r=1 eta_l=2 gamma_l=2 eta_r=1 gamma_r=1 sigma_b=2 --json > "$TMP/fr_matched.json"
$J2C rows --comment "closed-form asymptotic fractions (growphase eval fractions ... --json)" "$OUT/fig3_closed.csv" \
  case:untuned="$TMP/fr_untuned.json" case:matched="$TMP/fr_matched.json"

# ---- Fig. S1: imposed stress, sigma_b/E = 0.5, 1, 1.5 ----------------------------------
say "figS1: imposed stress"
TS1=$(q 400 40)
sim figS1_sb0.5 "Fig. S1: imposed stress sigma_b/E = 0.5" sigma_b=0.5 --t-end "$TS1" --every 0.5
sim figS1_sb1 "Fig. S1: imposed stress sigma_b/E = 1" sigma_b=1 --t-end "$TS1" --every 0.5
sim figS1_sb1.5 "Fig. S1: imposed stress sigma_b/E = 1.5" sigma_b=1.5 --t-end "$TS1" --every 0.5
$J2C rows "$OUT/figS1_runs.csv" sigma_b:0.5="$TMP/figS1_sb0.5.json" sigma_b:1="$TMP/figS1_sb1.json" \
  sigma_b:1.5="$TMP/figS1_sb1.5.json"

# ---- the eps^3 law ----------------------------------------------------------------
say "eps3: growphase scaling, L0 = 10 and L0 = 1"
NEPS=$(q 41 9)
"$GP" scaling --eps 0.9:1e-8:"$NEPS" --solver all --json > "$TMP/sc10.json"
"$GP" scaling L0=1 --eps 0.9:1e-8:"$NEPS" --solver all --json > "$TMP/sc1.json"
"$GP" scaling --eps 0.9:1e-8:"$NEPS" --solver dense --family poly --basis 16 --json > "$TMP/sc10p.json"
$J2C scaling --comment "growphase scaling [L0=1] --eps 0.9:1e-8:$NEPS --solver all --json (and --family poly --basis 16); eps = 1 - sigma_b/E; mu1 in 1/tau" \
  "$OUT/eps3_scaling.csv" L0:10,family:cosine="$TMP/sc10.json" L0:1,family:cosine="$TMP/sc1.json" \
  L0:10,family:poly="$TMP/sc10p.json"
if [[ "$QUICK" != 1 ]]; then
  say "eps3: time-stepper relaxation rates at a few eps"
  args=()
  for sb in 0.3 0.5 0.7; do
    "$GP" simulate sigma_b=$sb --t-end 1500 --every 5 --json > "$TMP/relax_$sb.json"
    args+=(sigma_b:$sb="$TMP/relax_$sb.json")
  done
  $J2C rows --comment "time-stepper relaxation_rate (growphase simulate sigma_b=S --t-end 1500 --json) beside relaxation_rate_S3 (closed form, 1/tau)" \
    "$OUT/eps3_stepper.csv" "${args[@]}"
fi

# ---- Movies S1-S3: field snapshots ---------------------------------------------------
say "movies: field snapshots (dx = 0.2, six significant digits)"
movie() {
  local name=$1 comment=$2
  shift 2
  "$GP" simulate "$@" --dx 0.2 --fields "$TMP/$name.raw" --json > "$TMP/$name.json"
  awk -F, 'NR == 1 { print; next }
    { r = ($6 == "") ? "" : sprintf("%.6g", $6); printf "%.6g,%s,%.6g,%.6g,%.6g,%s\n", $1, $2, $3, $4, $5, r }' \
    "$TMP/$name.raw" > "$TMP/$name.csv"
  with_comment "$OUT/$name.csv" "$comment
command: growphase simulate $* --dx 0.2 --fields FILE (values trimmed to 6 significant digits)
$UNITS" "$TMP/$name.csv"
}
movie movieS1_fields "Movie S1: c = 0.5, kappa tau = 1 (scene S1)" zeta=2 kappa=1 --t-end "$(q 300 30)" --every "$(q 5 3)"
movie movieS2_fields "Movie S2: c = 2.5, kappa tau = 1 (scene S2)" zeta=10 kappa=1 --t-end "$(q 30 6)" --every "$(q 1 1)"
movie movieS3_fields "Movie S3: c = 0.5, kappa tau = 0.1 (scene S3)" zeta=2 kappa=0.1 --t-end "$(q 400 40)" --every "$(q 4 4)"
$J2C rows "$OUT/movies_runs.csv" movie:S1="$TMP/movieS1_fields.json" movie:S2="$TMP/movieS2_fields.json" \
  movie:S3="$TMP/movieS3_fields.json"

# ---- work-precision: spectra -------------------------------------------------------
say "work-precision: spectra of two-part-untuned 1:2 at sigma_b = 0.5"
TP12="E_l=1 E_r=1 eta_l=1.5 gamma_l=1.5 eta_r=1 gamma_r=1 sigma_b=0.5 L_l0=10 L_r0=20"
args=()
spec() {  # spec LABEL ARGS...
  local lab=$1
  shift
  local f="$TMP/spec_${#args[@]}.json"
  "$GP" spectrum $TP12 --modes 6 "$@" --json > "$f" 2>> "$TMP/spec.err" || { cat "$TMP/spec.err" >&2; return 1; }
  args+=("$lab=$f")
}
spec method:exact,N:0 --solver exact
for N in $(q "12 16 32 64 128 256 512" "16 64"); do spec method:cosine-dense,N:$N --basis "$N" --solver dense; done
for N in $(q "32 64 128 256 512 1024" "32"); do spec method:cosine-arpack,N:$N --basis "$N" --solver arpack; done
for N in $(q "7 8 10 12 16 24 32 48 64" "8 16"); do spec method:poly-dense,N:$N --family poly --basis "$N" --solver dense; done
for N in $(q "8 16 32 64" "8"); do spec method:poly-arpack,N:$N --family poly --basis "$N" --solver arpack; done
$J2C rows --comment "growphase spectrum $TP12 --modes 6 [--solver S --basis N --family F] --json; mu in 1/tau; seconds as reported (they include the N-versus-2N drift check)" \
  "$OUT/wp_spectrum.csv" "${args[@]}"

# ---- work-precision: time-stepper ----------------------------------------------------
say "work-precision: time-stepper on imposed-determinate, L(20)"
args=()
STP_MODEL=sigma_b=0.5
stp() {  # stp LABEL ARGS...: growphase simulate $STP_MODEL --t-end 20 ARGS --json, one row
  local lab=$1
  shift
  STP_N=$((${STP_N:-0} + 1))
  local f="$TMP/stp_$STP_N.json"
  "$GP" simulate "$STP_MODEL" --t-end 20 "$@" --json > "$f"
  args+=("$lab=$f")
}
stp method:reference --scheme accurate --tol "$(q 1e-8 1e-6)"
for dt in $(q "0.08 0.04 0.02 0.01 0.005 0.0025" "0.04 0.01"); do stp method:paper-dt,dt:$dt --scheme paper --dt "$dt"; done
for dx in $(q "0.4 0.2 0.1 0.05 0.025" "0.2 0.05"); do stp method:paper-dx,dx:$dx --scheme paper --dt 0.0025 --dx "$dx"; done
for tol in $(q "1e-2 1e-3 1e-4 1e-5 1e-6 1e-7" "1e-3 1e-4"); do stp method:accurate,tol:$tol --scheme accurate --tol "$tol"; done
$J2C rows --comment "growphase simulate sigma_b=0.5 --t-end 20 [--scheme paper --dt DT --dx DX | --scheme accurate --tol TOL] --json; error of L_final against the method=reference row; L in ell" \
  "$OUT/wp_stepper.csv" "${args[@]}"
say "work-precision: time-stepper on S1 (density, D = 0.1), L(20)"
args=()
STP_MODEL=S1
for dt in $(q "0.04 0.02 0.01 0.005 0.0025" "0.04 0.01"); do stp method:paper-dt,dt:$dt --scheme paper --dt "$dt"; done
for tol in $(q "1e-2 1e-3 1e-4 1e-5 1e-6" "1e-2 1e-3"); do stp method:accurate-ark4,tol:$tol --scheme accurate --tol "$tol" --integrator ark4; done
for tol in $(q "1e-2 1e-3 1e-4" "1e-2"); do stp method:accurate-rk8pd,tol:$tol --scheme accurate --tol "$tol" --integrator rk8pd; done
$J2C rows --comment "growphase simulate S1 --t-end 20 [--scheme paper --dt DT | --scheme accurate --tol TOL --integrator ark4|rk8pd] --json; error of L_final against the Eulerian Chebyshev reference 15.0888168247836 (tests/stepper/reference_eulerian.py); L in ell" \
  "$OUT/wp_stepper_active.csv" "${args[@]}"
if ls "$OUT"/fenics*.csv > /dev/null 2>&1; then say "FEniCS peer data found (bench/fenics_peer.py): $(ls "$OUT"/fenics*.csv)"; fi

# ---- work-precision: closed form against the time-stepper --------------------------
say "work-precision: closed form against time-stepper for L*, dL/dt, fractions"
"$GP" run imposed-determinate imposed-indeterminate two-part-untuned-1to1 --json > "$TMP/run.json" 2> "$TMP/run.err" || true
$J2C run --comment "growphase run imposed-determinate imposed-indeterminate two-part-untuned-1to1 --json: each question answered by the least model, with its seconds" \
  "$OUT/wp_closed_run.csv" "$TMP/run.json"
args=()
for T in $(q "25 50 100 200 400 800 1600" "25 100"); do
  "$GP" simulate sigma_b=0.5 --t-end "$T" --json > "$TMP/cl_L_$T.json"; args+=(number:Lstar,t_end:$T="$TMP/cl_L_$T.json")
done
for T in $(q "10 25 50 100 200 400" "10 50"); do
  "$GP" simulate sigma_b=1.5 --t-end "$T" --json > "$TMP/cl_v_$T.json"; args+=(number:dLdt,t_end:$T="$TMP/cl_v_$T.json")
done
for T in $(q "12.5 25 50 100 200 400" "12.5 25"); do
  "$GP" simulate $TWO_UNTUNED L_l0=15 L_r0=15 --t-end "$T" --json > "$TMP/cl_f_$T.json"; args+=(number:fraction,t_end:$T="$TMP/cl_f_$T.json")
done
$J2C rows --comment "time-stepper (paper scheme) for the numbers the closed forms give: L* (sigma_b = 0.5, L_final vs L_star = 20), dL/dt (sigma_b = 1.5, dLdt_final vs 2(sigma_b - E)/Z = 1), fraction_l (two-part 1:1, vs 0.4); growphase simulate ... --t-end T --json" \
  "$OUT/wp_closed_stepper.csv" "${args[@]}"

# ---- stability map of the active model -----------------------------------------------
say "stability map: growphase sweep S1 --quantity spectrum and active_modes over c < 1"
sweep stability_spectrum "least-stable eigenvalues mu1.. (1/tau) about the steady state, Galerkin (auto solver), c = zeta/4 < 1" \
  S1 --vary zeta="$(q 0.1:3.9:25 0.2:3.8:5)" --vary kappa="$(q 0.01:100:21:log 0.01:100:5:log)" --quantity spectrum n=2
sweep stability_active_modes "closed form 2x2-per-mode spectrum, modes 1..40: stable / oscillatory (any complex pair)" \
  S1 --vary zeta="$(q 0.1:3.9:25 0.2:3.8:5)" --vary kappa="$(q 0.01:100:21:log 0.01:100:5:log)" --quantity active_modes n=40

say "done: $(du -sh "$OUT" | cut -f1) in $OUT"
