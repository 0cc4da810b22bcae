#!/usr/bin/env bash
# test_simulate_scene.sh - `growphase simulate [SCENE]`: a reference scene name
# or a .ini path gives the parameters (as for `growphase run`), name=value
# overrides them, --t-end defaults to the scene's [questions] t_end, and the
# existing flags keep working.
# usage: test_simulate_scene.sh path/to/growphase path/to/data/scenes
set -u
gp=$1
scenes=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
pass=0; fail=0
ok() { if eval "$2"; then pass=$((pass+1)); else echo "FAIL $1"; fail=$((fail+1)); fi; }
val() { awk -v k="$1" '$1 == k { print $2 }' "$2"; }

"$gp" simulate sigma_b=0.5 --t-end 20 --every 1 --out "$tmp/a.csv" >"$tmp/a" 2>&1; rc=$?
ok "parameters only (no scene) still run (rc=$rc)" '[ $rc -eq 0 ]'
"$gp" simulate imposed-determinate --t-end 20 --every 1 --out "$tmp/b.csv" >"$tmp/b" 2>&1; rc=$?
ok "reference scene by name runs (rc=$rc)" '[ $rc -eq 0 ]'
ok "scene by name = its parameters by hand (same CSV)" 'cmp -s "$tmp/a.csv" "$tmp/b.csv"'
ok "the summary names the scene" 'grep -q "^scene *imposed-determinate" "$tmp/b"'
"$gp" simulate "$scenes/imposed-determinate.ini" --t-end 20 --every 1 --out "$tmp/c.csv" >/dev/null 2>&1; rc=$?
ok "scene by .ini path runs, same CSV (rc=$rc)" '[ $rc -eq 0 ] && cmp -s "$tmp/a.csv" "$tmp/c.csv"'
# override: sigma_b = 0.6 gives L* = 25
"$gp" simulate imposed-determinate sigma_b=0.6 --t-end 20 >"$tmp/d" 2>&1
ok "name=value overrides the scene (L_star 25)" '[ "$(val L_star "$tmp/d")" = 25 ]'
# t_end from the scene's [questions] t_end (200 for imposed-determinate)
"$gp" simulate imposed-determinate --every 1 --json >"$tmp/e.json" 2>&1; rc=$?
ok "t_end defaults to the scene's t_end = 200 (rc=$rc)" '[ $rc -eq 0 ] && grep -q "\"t_end\":[[:space:]]*200" "$tmp/e.json"'
ok "and is classified as coming to rest" 'grep -q "\"regime\":[[:space:]]*\"comes to rest\"" "$tmp/e.json"'
# an active scene with an override, in JSON
"$gp" simulate S1 kappa=3 --t-end 2 --json >"$tmp/f.json" 2>&1; rc=$?
ok "active scene S1 with kappa=3 (rc=$rc)" '[ $rc -eq 0 ] && grep -q "\"kappa\":[[:space:]]*3" "$tmp/f.json" && grep -q "\"zeta\":[[:space:]]*2" "$tmp/f.json"'
# a two-part scene file, accurate scheme, --dx, --tol, --out -
"$gp" simulate "$scenes/two-part-moduli.ini" --t-end 2 --every 1 --scheme accurate --tol 1e-3 --out - >"$tmp/g" 2>&1; rc=$?
ok "two-part-moduli.ini, accurate, rows with L_l, L_r (rc=$rc)" '[ $rc -eq 0 ] && grep -q "^t,L,dLdt,L_l,L_r,L_err" "$tmp/g"'
"$gp" simulate two-part-moduli --t-end 1 --dx 0.1 --dt 0.005 --fields "$tmp/fields.csv" >"$tmp/h" 2>&1; rc=$?
ok "two-part-moduli by name with --dx --dt --fields (rc=$rc)" '[ $rc -eq 0 ] && [ "$(val dt "$tmp/h")" = 0.005 ] && head -1 "$tmp/fields.csv" | grep -q "^t,node,x,u,v,rho"'
# errors
"$gp" simulate no-such-scene --t-end 1 >/dev/null 2>"$tmp/err"; rc=$?
ok "an unknown scene is an error naming the known ones (rc=$rc)" '[ $rc -ne 0 ] && grep -q "unknown scene" "$tmp/err" && grep -q "imposed-determinate" "$tmp/err"'
"$gp" simulate S1 S2 --t-end 1 >/dev/null 2>"$tmp/err"; rc=$?
ok "two scenes are refused (rc=$rc)" '[ $rc -eq 2 ] && grep -q "more than one scene" "$tmp/err"'
"$gp" simulate imposed-determinate sigma_b=0.6 sigma_b=0.7 --t-end 1 >/dev/null 2>"$tmp/err"; rc=$?
ok "a parameter given twice on the command line is refused (rc=$rc)" '[ $rc -eq 2 ] && grep -q "given twice" "$tmp/err"'
"$gp" simulate sigma_b=0.5 >/dev/null 2>"$tmp/err"; rc=$?
ok "without a scene --t-end is still required (rc=$rc)" '[ $rc -eq 2 ] && grep -q "t-end" "$tmp/err"'
printf '[scene]\nname = x\n[params]\nsigma_b = 0.5\n' > "$tmp/x.ini"
"$gp" simulate "$tmp/x.ini" >/dev/null 2>"$tmp/err"; rc=$?
ok "a scene without t_end needs --t-end (rc=$rc)" '[ $rc -eq 2 ] && grep -q "no \[questions\] t_end" "$tmp/err"'
"$gp" simulate "$tmp/x.ini" --t-end 1 >/dev/null 2>&1; rc=$?
ok "... and runs with it (rc=$rc)" '[ $rc -eq 0 ]'
# the accurate scheme's integrator: ark4 by default;
# --integrator overrides it, and the two agree on the same meshes to within tol (tol 1e-4:
# each run's L(T) is within tol of the truth, so they are within 2 tol of each other)
js() { /usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["outputs"][sys.argv[2]])' "$@"; }
"$gp" simulate S1 --t-end 5 --scheme accurate --tol 1e-4 --json >"$tmp/i1.json" 2>&1; rc=$?
ok "S1 accurate runs (rc=$rc)" '[ $rc -eq 0 ]'
ok "S1 accurate: integrator ark4 by default" '[ "$(js "$tmp/i1.json" integrator)" = ark4 ]'
ok "S1 accurate: three mesh levels at least, an observed order near 2" \
  '/usr/bin/python3 -c "import sys; l, p = int(float(sys.argv[1])), float(sys.argv[2]); sys.exit(not (l >= 3 and 1.5 < p < 2.5))" "$(js "$tmp/i1.json" mesh_levels)" "$(js "$tmp/i1.json" observed_order_in_dx)"'
"$gp" simulate S1 --t-end 5 --scheme accurate --tol 1e-4 --integrator rk8pd --json >"$tmp/i2.json" 2>&1; rc=$?
ok "S1 accurate --integrator rk8pd (rc=$rc)" '[ $rc -eq 0 ] && [ "$(js "$tmp/i2.json" integrator)" = rk8pd ]'
ok "ark4 and rk8pd agree on L(5) within 2 tol" \
  '/usr/bin/python3 -c "import sys; sys.exit(not abs(float(sys.argv[1]) - float(sys.argv[2])) <= 2e-4)" "$(js "$tmp/i1.json" L_final)" "$(js "$tmp/i2.json" L_final)"'
"$gp" simulate sigma_b=0.5 --t-end 5 --scheme accurate --tol 1e-4 --json >"$tmp/i3.json" 2>&1
ok "imposed accurate: integrator ark4 by default too" '[ "$(js "$tmp/i3.json" integrator)" = ark4 ]'
# the forward-Euler limit of the paper scheme is reported: 2 tau lambda for imposed-determinate at t = 0
"$gp" simulate sigma_b=0.5 --t-end 5 --json >"$tmp/i4.json" 2>&1
ok "paper scheme reports dt_limit_initial = 2 (viscous relaxation)" \
  '[ "$(js "$tmp/i4.json" dt_limit_initial)" = 2 ] && [ "$(js "$tmp/i4.json" dt_limit_initial_by)" = "viscous relaxation" ]'
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
