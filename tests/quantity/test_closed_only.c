/*
 * test_closed_only.c - the closed forms as quantities, built from src/closed/ and src/core/
 * alone (CMakeLists.txt compiles only those sources into this test): a closed-forms-only
 * consumer needs neither the quantity table nor spectrum/, scene/, stepper/, LAPACKE or ARPACK.
 * References are exact values: L* / L0 = 1/(1 - s/E) = 2 at s/E = 1/2, the Seth-Hill strain
 * (lambda - 1)/1 = 1 at lambda = 2, m = 1, and f(rho) = rho (rho_hat - rho)/(rho^2 + rho_s^2)
 * evaluated here (to 1 ulp-level rounding: 4 DBL_EPSILON relative).
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "growphase/gp_closed.h"
#include "growphase/gp_status.h"

static int fails;
#define CHECK(c, what)                                                                                                 \
  do {                                                                                                                 \
    if (!(c)) {                                                                                                        \
      printf("FAIL %s (%s)\n", what, gp_last_error());                                                                 \
      fails++;                                                                                                         \
    }                                                                                                                  \
  } while (0)

static double num(const gp_result *r, const char *name) {
  const gp_out *o = gp_result_get(r, name);
  return o && o->kind == GP_OUT_NUM ? o->num : NAN;
}

int main(void) {
  gp_params p;
  gp_result r;
  gp_params_init(&p);
  CHECK(gp_params_assign(&p, "sigma_b=0.5") == GP_OK, "assign sigma_b");
  gp_result_init(&r, "steady");
  CHECK(gp_closed_quantity_steady(&p, &r) == GP_OK, "steady evaluates");
  CHECK(num(&r, "length_ratio") == 2.0, "steady: L* / L0 = 1/(1 - s/E) = 2");
  gp_result_clear(&r);

  gp_result_init(&r, "regime");
  CHECK(gp_closed_quantity_regime(&p, &r) == GP_OK, "regime evaluates");
  const gp_out *g = gp_result_get(&r, "regime");
  CHECK(g && g->kind == GP_OUT_WORD && !strcmp(g->word, "determinate"), "regime at s/E = 1/2 is determinate");
  CHECK(num(&r, "control") == 0.5, "control s/E = 0.5");
  gp_result_clear(&r);

  gp_params_init(&p);
  CHECK(gp_params_assign(&p, "lambda=2") == GP_OK && gp_params_assign(&p, "m=1") == GP_OK, "assign lambda, m");
  gp_result_init(&r, "seth_hill");
  CHECK(gp_closed_quantity_seth_hill(&p, &r) == GP_OK, "seth_hill evaluates");
  CHECK(num(&r, "strain") == 1.0, "Seth-Hill strain (2^1 - 1)/1 = 1");
  gp_result_clear(&r);

  gp_params_init(&p);
  CHECK(gp_params_assign(&p, "rho=0.7") == GP_OK, "assign rho");
  gp_result_init(&r, "regulation");
  CHECK(gp_closed_quantity_regulation(&p, &r) == GP_OK, "regulation evaluates");
  double rho = 0.7, rh = gp_par(&p, GP_P_RHO_HAT), rs = gp_par(&p, GP_P_RHO_S);
  double f = rho * (rh - rho) / (rho * rho + rs * rs);
  CHECK(fabs(num(&r, "f") - f) <= 4 * DBL_EPSILON * fabs(f), "f(rho) = rho (rho_hat - rho)/(rho^2 + rho_s^2)");
  gp_result_clear(&r);

  /* a refused input: a message naming the parameter, no outputs */
  gp_params_init(&p);
  CHECK(gp_params_assign(&p, "sigma_b=1.5") == GP_OK, "assign sigma_b");
  gp_result_init(&r, "steady");
  CHECK(gp_closed_quantity_steady(&p, &r) == GP_EDOM && gp_last_error()[0] && r.nout == 0,
        "steady at s > E is GP_EDOM with a message");
  gp_result_clear(&r);
  printf("%s\n", fails ? "FAILED" : "ok");
  return fails ? 1 : 0;
}
