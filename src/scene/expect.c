/*
 * expect.c - what the model says a trajectory should do, for the verdicts of
 * gp_stepper_classify: the steady size L* (closed form), whether it exists
 * (the phase rule, exact) and is stable, the slowest decay rate mu_1 of the
 * linearisation (closed form S3 for one imposed part; the exact 2x2 modes of
 * the active model with rho_bc = rho0, the least stable of the modes L sees,
 * which are the odd ones; else the spectrum), and the asymptote of dL/dt on
 * the growing branch.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "growphase/gp_closed.h"
#include "growphase/gp_scene.h"
#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"

/* Modes of the 2x2 closed form scanned: n = 1..GP_EXPECT_MODES (the rates grow like n^2 beyond). */
#define GP_EXPECT_MODES 31

int gp_trajectory_expect(const gp_model *m, gp_stepper_expect *ex) {
  gp_stepper_expect_init(ex);
  double lo, hi;
  gp_regime g = gp_model_regime(m, &lo, &hi);
  int active = m->drive == GP_DRIVE_ACTIVE;
  /* the active model with rho = 0 at the ends and diffusion has no uniform steady state: the phase rule
   * does not apply and nothing is known */
  if (active && m->D > 0 && m->rho_bc == GP_RHO_BC_ZERO) {
    snprintf(ex->mu1_source, sizeof ex->mu1_source, "none: rho_bc = zero");
    return GP_OK;
  }
  if (g == GP_REGIME_DETERMINATE) {
    ex->steady_exists = 1;
    double ll = NAN, lr = NAN;
    int st = gp_model_steady_stretch(m, 0, &ll);
    if (!st && m->nparts == 2)
      st = gp_model_steady_stretch(m, 1, &lr);
    if (st)
      return st;
    ex->L_star = m->nparts == 1 ? ll * m->L0 : ll * m->part[0].L0 + lr * m->part[1].L0;
    if (!active && m->nparts == 1) {
      gp_relaxation rl;
      if (gp_closed_relaxation(&m->part[0], m->s, m->L0, 1, &rl) == GP_OK) {
        ex->mu1 = -rl.rate;
        ex->steady_stable = 1;
        snprintf(ex->mu1_source, sizeof ex->mu1_source, "closed form S3, n = 1");
      }
    } else if (active && m->nparts == 1 && (m->rho_bc == GP_RHO_BC_RHO0 || m->D == 0)) {
      double best_odd = -INFINITY, best = -INFINITY;
      for (int n = 1; n <= GP_EXPECT_MODES; n++) {
        double re[2], im[2];
        if (gp_spectrum_active_mode(m, n, re, im) != GP_OK)
          return GP_OK; /* unknown */
        best = fmax(best, re[0]);
        if (n % 2)
          best_odd = fmax(best_odd, re[0]);
      }
      ex->steady_stable = best < 0;
      if (best_odd < 0)
        ex->mu1 = -best_odd;
      snprintf(ex->mu1_source, sizeof ex->mu1_source, "2x2 closed form, odd n <= %d", GP_EXPECT_MODES);
    } else {
      gp_spectrum_opts so;
      gp_spectrum_result sr;
      gp_spectrum_opts_defaults(&so);
      if (gp_spectrum_compute(m, &so, &sr) == GP_OK && sr.n > 0 && sr.unresolved == 0) {
        ex->steady_stable = sr.stable;
        if (sr.eig[0].re < 0)
          ex->mu1 = -sr.eig[0].re;
        snprintf(ex->mu1_source, sizeof ex->mu1_source, "spectrum (%s)", gp_spectrum_solver_name(sr.solver));
      } else
        snprintf(ex->mu1_source, sizeof ex->mu1_source, "none: spectrum unresolved");
    }
    return GP_OK;
  }
  ex->steady_exists = 0;
  if (g == GP_REGIME_INDETERMINATE) {
    ex->growth_asymptote = m->nparts == 1 ? 2 * (m->s - m->part[0].E) / m->part[0].Z
                                          : (m->s - m->part[0].E) / m->part[0].Z + (m->s - m->part[1].E) / m->part[1].Z;
  } else if (g == GP_REGIME_MIXED) {
    int grow = m->s > m->part[0].E ? 0 : 1;
    ex->growth_asymptote = (m->s - m->part[grow].E) / m->part[grow].Z;
  }
  return GP_OK;
}
