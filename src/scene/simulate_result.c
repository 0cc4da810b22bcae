/*
 * simulate_result.c - the summary of a time-stepper run as a result (gp_simulate_result,
 * gp_scene.h): the verdict of gp_stepper_classify with its evidence, the numbers it rests on,
 * the references and closed forms beside, and the cost.  One assembly for the CLI's
 * `simulate` (src/cli/cmd_simulate.c) and the Python package's gp.simulate.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "growphase/gp_closed.h"
#include "growphase/gp_result.h"
#include "growphase/gp_scene.h"
#include "growphase/gp_status.h"

static int num_or_null(gp_result *r, const char *name, double v) {
  return isfinite(v) ? gp_result_num(r, name, v) : gp_result_null(r, name);
}

/* The summary of a run as a result: the verdict, the numbers it rests on, the closed forms beside. */
int gp_simulate_result(gp_result *r, const gp_model *m, const gp_stepper_opts *o, const gp_stepper_traj *tr,
                       const gp_stepper_summary *sum, const gp_stepper_expect *ex, const char *scene_name) {
  int accurate = o->scheme == GP_SCHEME_ACCURATE;
  double emax = NAN;
  if (accurate) {
    emax = 0;
    for (size_t i = 0; i < tr->n; i++)
      if (!isnan(tr->L_err[i]))
        emax = fmax(emax, tr->L_err[i]);
  }
  const gp_part *p0 = &m->part[0];
  int e = GP_OK;
  if (scene_name)
    GP_TRY(e, gp_result_word(r, "scene", scene_name));
  GP_TRY(e, gp_result_word(r, "regime", gp_outcome_name(sum->regime)));
  /* the verdict's evidence: the rule, the reason in words, the numbers it rests on */
  GP_TRY(e, gp_result_word(r, "evidence", gp_evidence_name(sum->evidence)));
  GP_TRY(e, gp_result_num(r, "t_end", tr->t[tr->n - 1]));
  GP_TRY(e, gp_result_num_err(r, "L_final", sum->L_final, emax));
  if (m->nparts == 2) {
    GP_TRY(e, gp_result_num(r, "L_l_final", tr->L_l[tr->n - 1]));
    GP_TRY(e, gp_result_num(r, "L_r_final", tr->L_r[tr->n - 1]));
    GP_TRY(e, gp_result_num(r, "fraction_l_final", tr->L_l[tr->n - 1] / sum->L_final));
  }
  GP_TRY(e, gp_result_num(r, "dLdt_final", sum->dLdt_final));
  GP_TRY(e, num_or_null(r, "L_err_tail", sum->L_err));
  GP_TRY(e, num_or_null(r, "L_minus_L_star", sum->deviation));
  GP_TRY(e, num_or_null(r, "relaxation_rate", sum->relaxation_rate));
  if (isfinite(sum->relaxation_rate)) {
    GP_TRY(e, gp_result_bool(r, "relaxation_fit_in_linear_regime", sum->relaxation_linear));
    GP_TRY(e, gp_result_num(r, "relaxation_window_start", sum->relaxation_window[0]));
    GP_TRY(e, gp_result_num(r, "relaxation_window_end", sum->relaxation_window[1]));
    GP_TRY(e, num_or_null(r, "relaxation_rate_ratio", sum->rate_ratio));
    GP_TRY(e, num_or_null(r, "L_extrapolated", sum->L_extrapolated));
  }
  GP_TRY(e, num_or_null(r, "dLdt_tail_change", sum->tail_change));
  GP_TRY(e, num_or_null(r, "growth_rate", sum->growth_rate));
  GP_TRY(e, num_or_null(r, "growth_exponent", sum->growth_exponent));
  GP_TRY(e, num_or_null(r, "oscillation_period", sum->oscillation_period));
  if (sum->oscillation_decays < 0)
    GP_TRY(e, gp_result_null(r, "oscillation_decays"));
  else
    GP_TRY(e, gp_result_bool(r, "oscillation_decays", sum->oscillation_decays));
  if (isfinite(sum->oscillation_period)) {
    GP_TRY(e, gp_result_word(r, "oscillation_amplitude", gp_amplitude_name(sum->amplitude)));
    GP_TRY(e, num_or_null(r, "oscillation_amplitude_rate", sum->amplitude_rate));
  }
  GP_TRY(e, gp_result_num(r, "dLdt_sign_changes", sum->crossings));
  if (sum->regime == GP_OUTCOME_UNDECIDED)
    GP_TRY(e, num_or_null(r, "t_end_needed_estimate", sum->t_end_needed));
  /* the analytic values beside the numbers (the references of the verdict) */
  gp_regime reg = gp_model_regime(m, NULL, NULL);
  GP_TRY(e, gp_result_word(r, "analytic_regime", gp_regime_name(reg)));
  if (isfinite(ex->L_star))
    GP_TRY(e, gp_result_num(r, "L_star", ex->L_star));
  if (isfinite(ex->mu1)) {
    /* the slowest decay rate of the model itself: the active spectrum for the active model (S1: 0.01234,
     * not the passive S3 0.01204) */
    GP_TRY(e, gp_result_num(r, "relaxation_rate_slowest", ex->mu1));
    GP_TRY(e, gp_result_word(r, "relaxation_rate_slowest_by", ex->mu1_source));
  }
  if (m->nparts == 1 && reg == GP_REGIME_DETERMINATE && m->drive == GP_DRIVE_IMPOSED) {
    gp_relaxation rx;
    if (!gp_closed_relaxation(p0, m->s, m->L0, 1, &rx))
      GP_TRY(e, gp_result_num(r, "relaxation_rate_S3", -rx.rate));
  } else if (m->nparts == 1 && reg == GP_REGIME_INDETERMINATE) {
    double dLdt, asym;
    if (!gp_closed_growth_rate(p0, m->s, sum->L_final, &dLdt, &asym)) {
      GP_TRY(e, gp_result_num(r, "growth_rate_closed_form", dLdt));
      GP_TRY(e, gp_result_num(r, "growth_rate_asymptotic", asym));
    }
  } else if (isfinite(ex->growth_asymptote))
    GP_TRY(e, gp_result_num(r, "growth_rate_asymptotic", ex->growth_asymptote));
  GP_TRY(e, gp_result_num(r, "steps", (double)tr->steps));
  GP_TRY(e, gp_result_num(r, "remeshes", (double)tr->remeshes));
  GP_TRY(e, gp_result_num(r, "velocity_solves", (double)tr->rhs_evals));
  GP_TRY(e, gp_result_num(r, "nodes_final", tr->nodes_final));
  GP_TRY(e, gp_result_num(r, "dx", tr->dx_used));
  if (accurate) {
    GP_TRY(e, gp_result_num(r, "tol", tr->tol));
    GP_TRY(e, gp_result_num(r, "L_err_max", emax));
    /* its time-integration part (the last level against itself at a 10x looser time tolerance, or a tighter one when the sum was above tol: gp_stepper_run_test) */
    GP_TRY(e, num_or_null(r, "L_err_time", tr->time_err));
    GP_TRY(e, gp_result_num(r, "mesh_levels", tr->levels));
    GP_TRY(e, num_or_null(r, "observed_order_in_dx", tr->observed_order));
    GP_TRY(e, gp_result_word(r, "integrator", gp_integrator_name(tr->integrator)));
    GP_TRY(e, gp_result_word(r, "mesh", gp_mesh_name(tr->mesh)));
    GP_TRY(e, gp_result_num(r, "rejected_steps", (double)tr->rejected));
    GP_TRY(e, gp_result_num(r, "steps_retaken_to_remesh", (double)tr->retaken));
  } else
    GP_TRY(e, gp_result_num(r, "dt", tr->dt_used));
  /* the forward-Euler limit of the paper scheme (its diffusion is implicit, so no diffusion term) */
  for (int k = 0; k < 2; k++) {
    GP_TRY(e, num_or_null(r, k ? "dt_limit_final" : "dt_limit_initial", tr->dt_limit[k]));
    GP_TRY(e,
           gp_result_word(r, k ? "dt_limit_final_by" : "dt_limit_initial_by", gp_dt_term_name(tr->dt_limit_term[k])));
  }
  GP_TRY(e, gp_result_num(r, "seconds", tr->seconds));
  r->seconds = tr->seconds;
  snprintf(r->method, sizeof r->method, "%s",
           accurate
               ? (tr->integrator == GP_INTEGRATOR_ARK4
                      ? "time-stepper, accurate (ark4: IMEX, diffusion implicit; P1 material mesh halved to tol)"
                  : tr->integrator == GP_INTEGRATOR_ARKODE
                      ? "time-stepper, accurate (arkode: ARKStep IMEX ARK4(3)6L[2]SA; P1 material mesh halved to tol)"
                      : "time-stepper, accurate (rk8pd; P1 material mesh halved to tol)")
               : "time-stepper, paper (forward Euler, P1 material mesh, implicit diffusion)");
  snprintf(r->reason, sizeof r->reason, "%s", sum->reason); /* the verdict's reason, with its numbers */
  snprintf(r->assumptions, sizeof r->assumptions,
           "1-D, initial u = 0, rho = rho0; regime read from the run up to t_end against the model's L*, slowest "
           "rate and asymptote (see evidence and reason)");
  return e;
}
