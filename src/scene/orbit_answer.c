/*
 * orbit_answer.c - where an oscillating scene settles: the periodic orbit of the
 * semi-discrete model (src/bifurcation, gp_bif_orbit_solve) as a scene answer, and
 * its place in the judgement of an "oscillates" claim.
 *
 * Cost and mesh (S3, measured; README "Beyond linear stability"): the start run is
 * most of an orbit's cost; see gp_scene_orbit for the meshes and run lengths chosen.  The mesh errors against N = 96 are
 * the measured ones for S3 (N = 48: 6.2e-4 in the period, 2.1e-3 in the L amplitude;
 * N = 80: 2.7e-5, 2.4e-5; N = 80 also agrees with the P1 accurate time-stepper started
 * from its state to 7.7e-6 and 1.7e-5, `growphase orbit S3 --mesh 80 --check-run 6`);
 * for other scenes they are not known and said so.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "growphase/gp_bifurcation.h"
#include "growphase/gp_scene.h"
#include "growphase/gp_status.h"

/* the measured mesh errors (relative, against N = 96) of the orbit of a reference scene */
static void known_mesh_error(const gp_scene *sc, int mesh, double *ep, double *ea) {
  *ep = *ea = NAN;
  if (strcmp(sc->name, "S3") != 0)
    return;
  gp_params ref;
  gp_params_init(&ref);
  const gp_ref_scene *r = gp_ref_scene_lookup("S3");
  if (!r || gp_ref_scene_apply(r, &ref) != GP_OK)
    return;
  /* only for the reference parameters themselves (a scene file named S3 with others gets none) */
  for (int i = 0; i < GP_NPARAMS; i++)
    if (ref.given[i] != sc->params.given[i] || (ref.given[i] && ref.v[i] != sc->params.v[i]))
      return;
  if (mesh == 48) {
    *ep = 6.2e-4;
    *ea = 2.1e-3;
  } else if (mesh == 80) {
    *ep = 2.7e-5;
    *ea = 2.4e-5;
  }
}

int gp_scene_orbit(const gp_scene *sc, const gp_answer_opts *o, gp_answer *a) {
  gp_bif_orbit_opts oo;
  gp_bif_orbit_opts_init(&oo);
  /* report: N = 48, its own start run to t = 1000 (S3: the same orbit as from t = 3000, to 2e-9 in the
   * period, in 4.4 s of CPU against 6.3 s; a start run on N = 32 saves nothing at N = 48), shot at tol
   * 1e-8 (3.5 s of CPU against 5.0 s at 1e-10; the period moves by 2e-7, the trivial multiplier is within
   * 1.2e-6 of 1: both far below the mesh error 6.2e-4), redone from
   * t = 3000 if the run's period disagrees with the orbit's (it had not settled: the orbit may not be
   * the one it goes to).  --accurate: N = 80 from a start run on N = 32 to t = 3000 (15.6 s of CPU
   * against 36 s from an N = 80 run; the same orbit to 2e-9; from t = 1000 N = 32 reaches another
   * orbit, period 23.16) */
  oo.mesh = o->scheme ? 80 : 48;
  oo.start_mesh = o->scheme ? 32 : 0;
  oo.t_skip = o->scheme ? 3000 : 1000;
  oo.tol = o->scheme ? 1e-10 : 1e-8;
  oo.start = GP_BIF_START_RUN;
  oo.hopf_param = GP_BIF_PARAM_NONE;
  gp_bif_orbit_report r;
  int st = gp_bif_orbit_solve(&sc->params, &oo, &r);
  if (!r.admitted) {
    gp_bif_orbit_report_free(&r);
    return 0;
  }
  if ((st || !r.run_agrees) && oo.t_skip < 3000) {
    double spent = r.seconds;
    gp_bif_orbit_report_free(&r);
    oo.t_skip = 3000;
    st = gp_bif_orbit_solve(&sc->params, &oo, &r);
    r.seconds += spent;
  }
  memset(a, 0, sizeof *a);
  snprintf(a->question, sizeof a->question, "orbit");
  a->value = a->err = a->closed = a->period = NAN;
  a->L_min = a->L_max = a->max_multiplier = NAN;
  a->outcome = a->stable = -1;
  a->amplitude = GP_AMPLITUDE_UNKNOWN;
  a->mesh = oo.mesh;
  a->start_mesh = oo.start_mesh > 0 ? oo.start_mesh : oo.mesh;
  known_mesh_error(sc, oo.mesh, &a->mesh_err_period, &a->mesh_err_amplitude);
  a->seconds = r.seconds;
  a->status = st;
  snprintf(a->method_name, sizeof a->method_name, "periodic orbit");
  snprintf(a->method, sizeof a->method,
           "semi-discrete model (Chebyshev, N = %d; start run to t = %g on N = %d), Newton shooting, %s at tol %g",
           oo.mesh, oo.t_skip, oo.start_mesh > 0 ? oo.start_mesh : oo.mesh, gp_bif_integrator_name(r.method), oo.tol);
  snprintf(a->reason, sizeof a->reason,
           "where the oscillation settles, with its period and amplitude (a run approaches it only like |m| a "
           "period); the claim is judged from the trajectory, the cheaper method (S3: 0.45 s of CPU against 3.5 s)");
  if (st) {
    snprintf(a->text, sizeof a->text, "not found: %.170s", gp_last_error());
  } else {
    const gp_bif_orbit *ob = &r.orbit;
    a->value = a->period = ob->period;
    a->L_min = ob->L_min;
    a->L_max = ob->L_max;
    a->max_multiplier = ob->max_nontrivial;
    a->stable = ob->stable;
    a->outcome = GP_OUTCOME_OSCILLATES;
    a->amplitude = ob->stable == 1 ? GP_AMPLITUDE_SETTLED : GP_AMPLITUDE_UNKNOWN;
    int k = snprintf(a->text, sizeof a->text, "%s periodic orbit: period %.6g, L %.6g .. %.6g (amplitude %.5g)",
                     ob->stable == 1   ? "a stable"
                     : ob->stable == 0 ? "an unstable"
                                       : "a (stability undecided)",
                     ob->period, ob->L_min, ob->L_max, 0.5 * (ob->L_max - ob->L_min));
    if (k > 0 && isfinite(a->mesh_err_period))
      snprintf(a->text + k, sizeof a->text - (size_t)k, "; N = %d, within %.1e (period), %.1e (amplitude) of N = 96",
               oo.mesh, a->mesh_err_period, a->mesh_err_amplitude);
    else if (k > 0)
      snprintf(a->text + k, sizeof a->text - (size_t)k, "; N = %d, mesh error not estimated", oo.mesh);
    if (!r.run_agrees)
      snprintf(a->note, sizeof a->note,
               "the start run's period %.8g differs from its mesh's orbit (%.8g) by more than 1e-3: it had not "
               "settled, the orbit may not be where it goes",
               r.run_period, oo.start_mesh > 0 ? r.start_period : r.orbit.period);
    else
      snprintf(a->note, sizeof a->note, "the start run's period %.8g agrees with the N = %d orbit's %.8g", r.run_period,
               oo.start_mesh > 0 ? oo.start_mesh : oo.mesh, oo.start_mesh > 0 ? r.start_period : r.orbit.period);
  }
  gp_bif_orbit_report_free(&r);
  return 1;
}

int gp_scene_judge_orbit(const gp_scene *sc, const gp_answer *orbit, gp_judgement *j) {
  if (j->nans >= GP_SCENE_MAX_ANSWERS)
    return gp_error(GP_EINVAL, "judge: no room for the orbit answer");
  j->ans[j->nans++] = *orbit;
  j->seconds += orbit->seconds;
  j->failed += orbit->status != GP_OK;
  if (sc->claim != GP_CLAIM_OSCILLATES || j->agreement == GP_AGREE_FAILED)
    return GP_OK;
  snprintf(j->method, sizeof j->method, "spectrum + time-stepper (orbit beside)");
  size_t k = strlen(j->reason);
  if (orbit->status)
    snprintf(j->reason + k, sizeof j->reason - k, "; the periodic orbit was not found (see orbit)");
  else
    snprintf(j->reason + k, sizeof j->reason - k,
             "; it settles onto %s periodic orbit of period %.5g, L amplitude %.4g",
             orbit->stable == 1   ? "a stable"
             : orbit->stable == 0 ? "an unstable"
                                  : "a",
             orbit->period, 0.5 * (orbit->L_max - orbit->L_min));
  return GP_OK;
}
