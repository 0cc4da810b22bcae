/*
 * test_bad_input.c - refusals with a status and a message, never a partial
 * or NaN spectrum: no uniform steady state (rho_bc = zero, s >= E), a
 * continuum of neutral modes (kappa = D = 0), K < 1, N < K + 1, N whose
 * pencil would not fit in memory (refused before allocating), and a
 * solver with no exact reference for the case.
 */
#include <string.h>

#include "check.h"
#include "growphase/gp_spectrum.h"
#include "model_helper.h"

static void expect(const char *what, gp_model m, int K, int N, gp_spectrum_solver sv, int want) {
  gp_spectrum_opts o;
  gp_spectrum_opts_defaults(&o);
  o.nmodes = K, o.nbasis = N, o.solver = sv;
  gp_spectrum_result r;
  gp_clear_error();
  int st = gp_spectrum_compute(&m, &o, &r);
  char buf[1200];
  snprintf(buf, sizeof buf, "%s -> %s (%s)", what, gp_status_name(st), gp_last_error());
  check_true(buf, st == want && strlen(gp_last_error()) > 20);
}

int main(void) {
  expect("rho_bc = zero", make_model("zeta=2", "rho_bc=zero", NULL), 6, 64, GP_SOLVER_DENSE, GP_EDOM);
  expect("sigma_b = E", make_model("sigma_b=1", NULL), 6, 64, GP_SOLVER_DENSE, GP_EDOM);
  expect("sigma_b > E_r", make_model("sigma_b=1.2", "E_r=1.1", "E_l=2", NULL), 6, 64, GP_SOLVER_DENSE, GP_EDOM);
  expect("kappa = D = 0", make_model("zeta=2", "kappa=0", "D=0", NULL), 6, 64, GP_SOLVER_DENSE, GP_EDOM);
  expect("K = 0", make_model("sigma_b=0.5", NULL), 0, 64, GP_SOLVER_DENSE, GP_EINVAL);
  expect("N < K + 1", make_model("sigma_b=0.5", NULL), 6, 6, GP_SOLVER_DENSE, GP_EINVAL);
  expect("N beyond memory", make_model("zeta=2", NULL), 6, 10000, GP_SOLVER_DENSE, GP_ENOMEM);
  expect("N beyond the limit", make_model("sigma_b=0.5", NULL), 6, 20001, GP_SOLVER_DENSE, GP_EINVAL);
  /* neumann with one part now has an exact solver; with two parts it has none. */
  expect("exact for two-part neumann",
         make_model("zeta=2", "rho_bc=neumann", "E_l=1", "E_r=1.5", "L_l0=4", "L_r0=6", NULL), 6, 64, GP_SOLVER_EXACT,
         GP_EINVAL);
  return check_summary();
}
