/*
 * test_table.c - the quantity table (src/quantity/): every closed-form entry is the closed/
 * function of its name; method options reach the quantity that takes them and are refused
 * by one that does not.  Reference for the options path: the exact solver's slowest rate of
 * the one-part imposed model is the closed form S3, -(1 - s/E) alpha_1^2 (the `relaxation`
 * quantity, n = 1), to 1e-12 relative (the exact solver evaluates the same closed form; the
 * margin covers the different order of operations).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "growphase/gp_closed.h"
#include "growphase/gp_quantity.h"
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
  static const struct {
    const char *name;
    int (*fn)(gp_params *, gp_result *);
  } closed[] = {{"regime", gp_closed_quantity_regime},
                {"steady", gp_closed_quantity_steady},
                {"velocity", gp_closed_quantity_velocity},
                {"growth_rate", gp_closed_quantity_growth_rate},
                {"growing_length", gp_closed_quantity_growing_length},
                {"midpoint", gp_closed_quantity_midpoint},
                {"two_part", gp_closed_quantity_two_part},
                {"fractions", gp_closed_quantity_fractions},
                {"mixed", gp_closed_quantity_mixed},
                {"green", gp_closed_quantity_green},
                {"relaxation", gp_closed_quantity_relaxation},
                {"regulation", gp_closed_quantity_regulation},
                {"seth_hill", gp_closed_quantity_seth_hill}};
  for (size_t i = 0; i < sizeof closed / sizeof closed[0]; i++) {
    const gp_quantity *q = gp_quantity_lookup(closed[i].name);
    CHECK(q && q->eval == closed[i].fn && q->opts == 0 && q->eval_opts == NULL, closed[i].name);
  }
  const gp_quantity *sp = gp_quantity_lookup("spectrum"), *sim = gp_quantity_lookup("simulation"),
                    *st = gp_quantity_lookup("steady"), *rx = gp_quantity_lookup("relaxation");
  CHECK(sp && sp->eval_opts && (sp->opts & GP_QOPT_SOLVER) && !(sp->opts & GP_QOPT_SCHEME), "spectrum options");
  CHECK(sim && sim->eval_opts && (sim->opts & GP_QOPT_SCHEME) && !(sim->opts & GP_QOPT_SOLVER), "simulation options");

  gp_params p;
  gp_result r;
  gp_quantity_opts o;
  gp_quantity_opts_init(&o);
  o.given = GP_QOPT_SOLVER;
  o.solver = GP_SOLVER_EXACT;
  gp_params_init(&p);
  gp_params_assign(&p, "sigma_b=0.5");
  gp_result_init(&r, "steady");
  CHECK(gp_quantity_eval(st, &p, &o, &r) == GP_EINVAL && strstr(gp_last_error(), "--solver"),
        "steady refuses --solver, naming it");
  gp_result_clear(&r);

  o.given = GP_QOPT_SOLVER | GP_QOPT_MODES;
  o.nmodes = 2;
  gp_params_init(&p);
  gp_params_assign(&p, "sigma_b=0.5");
  gp_result_init(&r, "spectrum");
  CHECK(gp_quantity_eval(sp, &p, &o, &r) == GP_OK, "spectrum with --solver exact --modes 2");
  const gp_out *solver = gp_result_get(&r, "solver");
  CHECK(solver && !strcmp(solver->word, "exact"), "the exact solver ran");
  CHECK(gp_result_get(&r, "mu2_re") && !gp_result_get(&r, "mu3_re"), "K = 2 modes from --modes");
  double mu1 = num(&r, "mu1_re");
  gp_result_clear(&r);
  gp_params_init(&p);
  gp_params_assign(&p, "sigma_b=0.5");
  gp_params_assign(&p, "n=1");
  gp_result_init(&r, "relaxation");
  CHECK(gp_quantity_eval(rx, &p, NULL, &r) == GP_OK, "relaxation n = 1");
  double rate = num(&r, "rate");
  CHECK(fabs(mu1 - rate) <= 1e-12 * fabs(rate), "spectrum mu1 (exact solver) = S3's -(1 - s/E) alpha_1^2");
  gp_result_clear(&r);

  gp_params_init(&p);
  gp_params_assign(&p, "sigma_b=0.5");
  gp_params_assign(&p, "n=3");
  gp_result_init(&r, "spectrum");
  CHECK(gp_quantity_eval(sp, &p, &o, &r) == GP_EINVAL && strstr(gp_last_error(), "--modes"),
        "n and --modes together are refused");
  gp_result_clear(&r);
  printf("%s\n", fails ? "FAILED" : "ok");
  return fails ? 1 : 0;
}
