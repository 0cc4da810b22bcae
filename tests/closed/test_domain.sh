#!/bin/sh
# test_domain.sh - every `growphase eval` quantity at, just inside and just outside its domain
# (gp_closed_domain): inside exits 0; at the boundary of an open domain and outside it exits 2 with a
# message naming the assumption that fails (and, where one exists, what answers instead).  The
# boundaries are the paper's: the growing branch needs s > E (s > max(E_l, E_r) for two parts), a
# steady state s < E, the mixed regime min(E) < s < max(E); the active closed forms need rho = rho0
# throughout (rho_bc = zero with D > 0 has no uniform state).  "Just" is 1e-6 relative.
# usage: test_domain.sh path/to/growphase
gp=$1
fails=0
n=0
row() { # expected-rc regex args...
  want=$1; re=$2; shift 2
  n=$((n + 1))
  err=$("$gp" eval "$@" 2>&1 >/dev/null); rc=$?
  if [ "$rc" -ne "$want" ]; then
    echo "FAIL eval $*: exit $rc, want $want: $err"; fails=$((fails + 1))
  elif [ -n "$re" ] && ! printf '%s' "$err" | grep -qE "$re"; then
    echo "FAIL eval $*: message does not name the assumption /$re/: $err"; fails=$((fails + 1))
  else
    echo "ok   eval $* -> $rc"
  fi
}
# regime: any drive
row 0 "" regime sigma_b=0
row 0 "" regime sigma_b=-0.1
row 2 "E = .* out of range" regime sigma_b=1 E=0
# steady: s < E; active: rho = rho0 throughout
row 0 "" steady sigma_b=0.999999
row 2 "not below E" steady sigma_b=1
row 2 "not below E" steady sigma_b=1.000001
row 0 "" steady zeta=2 rho_bc=zero D=0
row 2 "rho_bc = zero .*no uniform state.*simulate" steady zeta=2 rho_bc=zero D=1e-9
row 0 "" steady zeta=2 rho_bc=neumann
# velocity: the growing branch s > E, |x| <= L/2
row 0 "" velocity sigma_b=1.000001 L=20 x=5
row 2 "needs s > E.*threshold.*simulate" velocity sigma_b=1 L=20 x=5
row 2 "needs s > E.*comes to rest.*steady" velocity sigma_b=0.999999 L=20 x=5
row 2 "needs s > E.*comes to rest" velocity sigma_b=0.5 L=20 x=5
row 0 "" velocity sigma_b=1.5 L=20 x=10
row 2 "outside the tissue" velocity sigma_b=1.5 L=20 x=10.00001
row 2 "rho_bc = zero" velocity zeta=8 rho_bc=zero L=20 x=5
# growth_rate: s > E (one part), s > max(E_l, E_r) (two)
row 0 "" growth_rate sigma_b=1.000001 L=20
row 2 "needs s > E" growth_rate sigma_b=1 L=20
row 2 "needs s > E.*steady" growth_rate sigma_b=0.999999 L=20
row 0 "" growth_rate sigma_b=1.2500013 E_r=1.25 L_l=10 L_r=10
row 2 "s > max\(E_l, E_r\).*threshold" growth_rate sigma_b=1.25 E_r=1.25 L_l=10 L_r=10
row 2 "s > max\(E_l, E_r\).*mixed" growth_rate sigma_b=1.2499988 E_r=1.25 L_l=10 L_r=10
# growing_length: s > E; finite where L is (logarithms)
row 0 "" growing_length sigma_b=1.000001 L0=10 t=1
row 2 "needs s > E" growing_length sigma_b=1 L0=10 t=1
row 2 "needs s > E" growing_length sigma_b=0.999999 L0=10 t=1
row 0 "" growing_length sigma_b=1.5 L0=1000 t=1000
# midpoint: s > E
row 0 "" midpoint sigma_b=1.000001 L=20
row 2 "needs s > E" midpoint sigma_b=1 L=20
row 2 "needs s > E.*steady" midpoint sigma_b=0.5 L=20
# two_part: both parts growing
row 0 "" two_part sigma_b=1.2500013 E_r=1.25 L_l=10 L_r=10
row 2 "s > max\(E_l, E_r\)" two_part sigma_b=1.25 E_r=1.25 L_l=10 L_r=10
row 2 "s > max\(E_l, E_r\).*mixed" two_part sigma_b=1.2499988 E_r=1.25 L_l=10 L_r=10
row 2 "s > max\(E_l, E_r\).*both parts come to rest.*steady" two_part sigma_b=0.5 L_l=10 L_r=10
# fractions: both growing and -w_l < Delta < w_r
row 0 "" fractions sigma_b=2 E_r=1.25
row 2 "both parts must grow, s > max\(E_l, E_r\)" fractions sigma_b=1.25 E_r=1.25
row 2 "both parts must grow, s > max\(E_l, E_r\)" fractions sigma_b=1.2 E_r=1.25
# Delta = (E_r - E_l)/(Z_l + Z_r) = 0.125 against w_r = s - 1.25: the boundary is s = 1.375
row 0 "" fractions sigma_b=1.3750014 E_r=1.25
row 2 "interface outruns an edge: need -w_l < Delta < w_r" fractions sigma_b=1.375 E_r=1.25
row 2 "interface outruns an edge: need -w_l < Delta < w_r" fractions sigma_b=1.3749986 E_r=1.25
# mixed: min(E) < s < max(E)
row 0 "" mixed sigma_b=2.999997 E_r=3
row 2 "min\(E_l, E_r\) < s < max\(E_l, E_r\)" mixed sigma_b=3 E_r=3
row 2 "min\(E_l, E_r\) < s < max\(E_l, E_r\)" mixed sigma_b=3.000003 E_r=3
row 2 "min\(E_l, E_r\) < s < max\(E_l, E_r\)" mixed sigma_b=1 E_r=3
# green: |x|, |y| <= L/2
row 0 "" green x=5 y=-5 L=10
row 2 "must both lie in \[-L/2, L/2\]" green x=5.000005 y=0 L=10
# relaxation: s < E
row 0 "" relaxation sigma_b=0.999999 n=1
row 2 "no steady state to relax to" relaxation sigma_b=1 n=1
row 2 "no steady state to relax to" relaxation sigma_b=1.000001 n=1
row 2 "rho_bc = zero" relaxation zeta=2 rho_bc=zero n=1
# active_modes: s < E (zeta f(rho0) = zeta/4 < 1), rho_bc = rho0
row 0 "" active_modes zeta=3.999996 n=2
row 2 "not below E" active_modes zeta=4 n=2
row 2 "not below E" active_modes zeta=4.000004 n=2
row 2 "rho_bc = rho0" active_modes zeta=2 rho_bc=zero n=2
# simulation: t > 0
row 0 "" simulation sigma_b=0.5 t=1
row 2 "t = 0 is the end time and must be > 0" simulation sigma_b=0.5 t=0
# regulation: rho >= 0
row 0 "" regulation rho=0
row 2 "rho = -1e-06 is out of range" regulation rho=-1e-06
# seth_hill: lambda > 0
row 0 "" seth_hill lambda=1e-300 m=1
row 2 "lambda = 0 is out of range" seth_hill lambda=0 m=1
# spectrum: a uniform steady state
row 0 "" spectrum sigma_b=0.999999 n=1
row 2 "not below E" spectrum sigma_b=1 n=1
row 2 "not below E" spectrum sigma_b=1.000001 n=1
row 2 "rho_bc = zero has no uniform steady state" spectrum zeta=2 rho_bc=zero n=1
echo "$n rows, $fails failed"
[ $fails -eq 0 ]
