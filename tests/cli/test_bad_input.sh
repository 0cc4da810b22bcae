#!/usr/bin/env bash
# test_bad_input.sh - table-driven bad input for the growphase CLI.
# Each case must exit with status 2, print one error line on stderr that
# contains the expected word (the parameter or the reason), and print nothing
# on stdout.   usage: test_bad_input.sh path/to/growphase
set -u
gp=$1
pass=0; fail=0
check() { # expected-word  args...
  local want=$1; shift
  local out err rc
  out=$("$gp" "$@" 2>/tmp/gp_err.$$); rc=$?
  err=$(cat /tmp/gp_err.$$)
  if [ $rc -ne 2 ] || [ -n "$out" ] || ! grep -q -- "$want" <<<"$err" || [ "$(grep -c 'error:' <<<"$err")" -ne 1 ]; then
    echo "FAIL growphase $* -> rc=$rc stdout='${out:0:80}' stderr='${err:0:200}' (wanted '$want')"
    fail=$((fail+1))
  else
    pass=$((pass+1))
  fi
}
check "eta"        eval velocity sigma_b=2 eta=-1 x=0 L=1
check "eta"        eval velocity sigma_b=2 eta=0 x=0 L=1
check "gamma"      eval velocity sigma_b=2 gamma=nan x=0 L=1
check "E"          eval velocity sigma_b=2 E=inf x=0 L=1
check "sigma_b"    eval velocity sigma_b=1e999 x=0 L=1
check "sigma_b"    eval velocity sigma_b= x=0 L=1
check "sigma_b"    eval velocity sigma_b=abc x=0 L=1
check "sigma_b"    eval velocity sigma_b=2x x=0 L=1
check "unknown parameter 'etta'" eval velocity sigma_b=2 etta=1 x=0 L=1
check "known parameters" eval velocity sigma_b=2 etta=1 x=0 L=1
check "needs parameter x" eval velocity sigma_b=2 L=1
check "given twice" eval velocity sigma_b=2 sigma_b=3 x=0 L=1
check "not both"   eval velocity sigma_b=2 zeta=3 x=0 L=1
check "no drive"   eval velocity x=0 L=1
check "outside the tissue" eval velocity sigma_b=2 x=3 L=1
check "grows perennially" eval steady sigma_b=1.5
check "grows perennially" eval steady zeta=4
check "E_l"        eval steady sigma_b=1.2 E_l=1 E_r=2 L_l0=1 L_r0=1
check "growing branch" eval growth_rate sigma_b=0.5 L=3
check "needs s > E" eval growing_length sigma_b=0.5 t=1
check "relaxation" eval relaxation sigma_b=1.5 n=1
check "integer"    eval relaxation sigma_b=0.5 n=1.5
check "integer"    eval steady sigma_b=0.5 d=4
check "rho_bc"     eval active_modes zeta=2 n=3 rho_bc=dirichlet
check "rho_bc = rho0" eval active_modes zeta=2 n=3 rho_bc=neumann
check "zeta"       eval active_modes sigma_b=0.5 n=3
check "interface outruns" eval fractions sigma_b=3.1 E_l=1 E_r=3
check "both parts must grow" eval fractions sigma_b=2 E_l=1 E_r=3
check "L_l0 and L_r0" eval steady sigma_b=0.5 E_l=1 E_r=2 L_l0=3
check "d = 2"      eval steady sigma_b=0.5 E_l=1 E_r=2 d=2
check "lambda"     eval seth_hill lambda=0 m=1
check "unknown quantity" eval velocityy sigma_b=2
check "name a quantity" eval
check "unknown option" eval velocity --jsn
check "unknown command" frobnicate
check "points"     profile velocity sigma_b=2 L=1 --points 1
check "give L"     profile velocity sigma_b=2
out=$("$gp" eval steady $'sigma_b=0.5\x1b[31mRED' 2>&1 >/dev/null)
if grep -q $'\x1b' <<<"$out" || [ -z "$out" ]; then echo "FAIL control characters echoed in a message"; fail=$((fail+1)); else pass=$((pass+1)); fi
# every subcommand
check "grows perennially" spectrum sigma_b=1.5
check "must exceed"   spectrum sigma_b=0.5 --basis 3 --modes 6
check "eta"           spectrum sigma_b=0.5 eta=-1
check "rho_bc = zero" spectrum zeta=2 rho_bc=zero
check "modes"         spectrum sigma_b=0.5 --modes 0
check "basis"         spectrum sigma_b=0.5 --basis 100000000
check "t-end"         simulate sigma_b=0.5
check "t-end"         simulate sigma_b=0.5 --t-end -1
check "sigma_b"       simulate sigma_b=nan --t-end 1
check "every"         simulate sigma_b=0.5 --t-end 10 --every 0
check "integrator"    simulate sigma_b=0.5 --t-end 10 --scheme accurate --integrator rk4
check "unknown scene" run nosuchscene
check "t-end"         run S1 --t-end -5
check "kapa"          sweep S1 --vary kapa=1:2:3 --quantity steady
check "COUNT"         sweep S1 --vary kappa=1:2:0 --quantity steady
check "log axis"      sweep S1 --vary kappa=-1:2:3:log --quantity steady
check "--vary NAME=FROM:TO:COUNT\[:log\] is required" sweep S1 --quantity steady
check "--quantity nope must be one of" sweep S1 --vary kappa=1:2:3 --quantity nope
check "unknown option" report --bogus
check "usage"         validate S1
check "cannot open"   validate S1 --trajectory /nonexistent.csv
check "unknown scene" sweep nosuchscene --vary kappa=1:2:3 --quantity steady
# no output file is left behind (or truncated) by a refused request
tmpd=$(mktemp -d)
files_ok() { # file args...
  local f=$1; shift
  "$gp" "$@" >/dev/null 2>&1
  if [ -e "$f" ] || ls "$f".tmp.* >/dev/null 2>&1; then echo "FAIL growphase $* left $f behind"; fail=$((fail+1)); else pass=$((pass+1)); fi
}
files_ok "$tmpd/p.csv" profile velocity sigma_b=2 L=1 --points 1 --out "$tmpd/p.csv"
files_ok "$tmpd/p2.csv" profile velocity sigma_b=2 eta=-1 L=1 --points 10 --out "$tmpd/p2.csv"
files_ok "$tmpd/s.csv" sweep S1 --vary kapa=1:2:3 --quantity steady --out "$tmpd/s.csv"
files_ok "$tmpd/m.csv" simulate sigma_b=nan --t-end 1 --out "$tmpd/m.csv"
files_ok "$tmpd/m2.csv" simulate sigma_b=0.5 --t-end 10 --dt 10 --out "$tmpd/m2.csv"
echo keep > "$tmpd/keep.csv"
"$gp" profile velocity sigma_b=2 x=9 L=1 --vary x=5:9:3 --out "$tmpd/keep.csv" >/dev/null 2>&1
if [ "$(cat "$tmpd/keep.csv")" = keep ]; then pass=$((pass+1)); else echo "FAIL a failed profile truncated an existing file"; fail=$((fail+1)); fi
rm -rf "$tmpd"
echo "$pass passed, $fail failed"
rm -f /tmp/gp_err.$$
[ $fail -eq 0 ]
