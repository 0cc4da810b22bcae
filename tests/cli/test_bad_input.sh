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
echo "$pass passed, $fail failed"
rm -f /tmp/gp_err.$$
[ $fail -eq 0 ]
