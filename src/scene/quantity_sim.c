/*
 * quantity_sim.c - the `simulation` quantity of the eval table: one run of
 * the time-stepper to t (paper scheme, the paper's dt and dx), summarised,
 * with the closed forms beside.  It makes time-stepper summaries sweepable
 * (`growphase sweep S1 --vary zeta=... --vary kappa=... --quantity simulation`
 * is the data of the paper's Fig. 2(a)).
 */
#include <math.h>
#include <stdio.h>

#include "growphase/gp_closed.h"
#include "growphase/gp_model.h"
#include "growphase/gp_scene.h"
#include "growphase/gp_status.h"
#include "growphase/gp_stepper.h"

int gp_scene_simulation_quantity(gp_params *p, gp_result *r) { return gp_scene_simulation_quantity_opts(p, NULL, r); }

int gp_scene_simulation_quantity_opts(gp_params *p, const gp_stepper_opts *given, gp_result *r) {
  gp_model m;
  int st = gp_model_from_params(p, &m, 1, 0);
  if (st)
    return st;
  if ((st = gp_par_require(p, GP_P_T, "simulation (t is the end time)")))
    return st;
  double t_end = gp_par(p, GP_P_T);
  if (!(t_end > 0))
    return gp_error(GP_EINVAL, "simulation: t = %g is the end time and must be > 0", t_end);
  if (m.drive == GP_DRIVE_ACTIVE) {
    (void)gp_par(p, GP_P_KAPPA);
    (void)gp_par(p, GP_P_D);
    (void)gp_par(p, GP_P_RHO_BC);
  }
  gp_stepper_opts so;
  gp_stepper_opts_init(&so);
  if (given)
    so = *given;
  so.t_end = t_end;
  gp_stepper_traj tr;
  gp_stepper_traj_init(&tr);
  st = gp_stepper_run(&m, &so, &tr, NULL, NULL);
  gp_stepper_summary sum;
  gp_stepper_expect ex;
  if (!st)
    st = gp_trajectory_expect(&m, &ex);
  if (!st)
    st = gp_stepper_classify(&tr, &ex, &sum);
  if (st) {
    gp_stepper_traj_free(&tr);
    return st;
  }
  double tau = m.part[0].tau;
  double lo, hi;
  gp_regime g = gp_model_regime(&m, &lo, &hi);
  double closed_ratio = NAN, closed_rate = NAN;
  if (g == GP_REGIME_DETERMINATE) {
    double l0, l1 = NAN;
    gp_model_steady_stretch(&m, 0, &l0);
    if (m.nparts == 2)
      gp_model_steady_stretch(&m, 1, &l1);
    closed_ratio = m.nparts == 1 ? l0 : (l0 * m.part[0].L0 + l1 * m.part[1].L0) / m.L0;
  } else if (g == GP_REGIME_INDETERMINATE && m.nparts == 1) {
    closed_rate = tau / m.L0 * 2 * (m.s - m.part[0].E) / m.part[0].Z;
  }
  int e = GP_OK;
#define PUT(call)                                                                                                      \
  do {                                                                                                                 \
    if (!e)                                                                                                            \
      e = (call);                                                                                                      \
  } while (0)
  PUT(gp_result_word(r, "outcome", gp_outcome_name(sum.regime)));
  PUT(gp_result_num(r, "control", m.s / lo));
  PUT(gp_result_num(r, "kappa_tau", m.kappa * tau));
  PUT(gp_result_num(r, "L_ratio", sum.L_final / m.L0));
  PUT(gp_result_num(r, "rate_scaled", tau / m.L0 * sum.dLdt_final));
  PUT(isnan(closed_ratio) ? gp_result_null(r, "L_ratio_closed") : gp_result_num(r, "L_ratio_closed", closed_ratio));
  PUT(isnan(closed_rate) ? gp_result_null(r, "rate_scaled_closed")
                         : gp_result_num(r, "rate_scaled_closed", closed_rate));
  PUT(isnan(sum.relaxation_rate) ? gp_result_null(r, "relaxation_rate")
                                 : gp_result_num(r, "relaxation_rate", sum.relaxation_rate));
  PUT(isnan(sum.oscillation_period) ? gp_result_null(r, "oscillation_period")
                                    : gp_result_num(r, "oscillation_period", sum.oscillation_period));
  PUT(gp_result_num(r, "steps", (double)tr.steps));
#undef PUT
  r->seconds = tr.seconds; /* not an output: a sweep's CSV must not depend on timing */
  if (so.scheme == GP_SCHEME_ACCURATE)
    snprintf(r->method, sizeof r->method, "time-stepper (accurate scheme, %s, tol = %.3g, dx = %.3g)",
             gp_integrator_name(tr.integrator), tr.tol, tr.dx_used);
  else
    snprintf(r->method, sizeof r->method, "time-stepper (paper scheme, dt = %.3g, dx = %.3g)", tr.dt_used, tr.dx_used);
  snprintf(r->reason, sizeof r->reason, "a transient to t = %g: only the full model has it", t_end);
  snprintf(r->assumptions, sizeof r->assumptions,
           "outcome read from the run up to t; L_ratio and rate_scaled = (tau/L0) dL/dt at t; the closed forms beside "
           "(rate_scaled_closed assumes kappa tau >> 1)");
  gp_stepper_traj_free(&tr);
  return e;
}
