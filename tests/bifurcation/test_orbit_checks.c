/*
 * test_orbit_checks.c - the P1 time-stepper started from a given state (the
 * gp_stepper_opts.initial_state hook) and the orbit's cross-check by it
 * (gp_bif_orbit_opts.check_run), against independent references:
 *   initial_state  the hook returning the uniform state x = lambda X, rho = rho0 must give
 *                  the same rows as the stepper's own uniform start at lambda_init = lambda
 *                  (an exact relation: the same nodes, the same arithmetic); a state that is
 *                  not one (x decreasing) is refused;
 *   check_run_s3   S3's orbit on the semi-discrete model (Chebyshev N = 48, from a start run
 *                  on N = 32) against the P1 accurate time-stepper (a different discretisation
 *                  and integrator) run from its state: their periods and L amplitudes agree to
 *                  the Chebyshev mesh's own error and the run's transient (tolerances below).
 *
 * Usage: test_orbit_checks CASE (one ctest per case).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "growphase/gp_bifurcation.h"
#include "growphase/gp_model.h"
#include "growphase/gp_params.h"
#include "growphase/gp_scene.h"
#include "growphase/gp_status.h"
#include "growphase/gp_stepper.h"

#include "bif_check.h"

static int s3_params(gp_params *p) {
  gp_params_init(p);
  return gp_ref_scene_apply(gp_ref_scene_lookup("S3"), p);
}

typedef struct uni {
  double lambda, rho0, sign;
} uni;
static int uniform_state(void *ctx, double X, double *x, double *rho) {
  const uni *u = ctx;
  *x = u->sign * u->lambda * X;
  *rho = u->rho0;
  return 0;
}

static void test_initial_state(void) {
  gp_params p;
  gp_model m;
  check_true("S3 parameters", s3_params(&p) == GP_OK && gp_model_from_params(&p, &m, 1, 0) == GP_OK);
  for (int scheme = 0; scheme < 2; scheme++) {
    gp_stepper_opts o;
    gp_stepper_opts_init(&o);
    o.scheme = scheme ? GP_SCHEME_ACCURATE : GP_SCHEME_PAPER;
    o.tol = 1e-3;
    o.t_end = 5;
    o.every = 0.5;
    o.lambda_init = 1.3;
    gp_stepper_traj a, b;
    gp_stepper_traj_init(&a);
    gp_stepper_traj_init(&b);
    int st = gp_stepper_run(&m, &o, &a, NULL, NULL);
    uni u = {1.3, m.rho0, 1};
    o.initial_state = uniform_state;
    o.initial_ctx = &u;
    int st2 = gp_stepper_run(&m, &o, &b, NULL, NULL);
    check_true(scheme ? "accurate: both runs" : "paper: both runs", st == GP_OK && st2 == GP_OK && a.n == b.n);
    double dmax = 0;
    for (size_t i = 0; i < a.n && i < b.n; i++)
      dmax = fmax(dmax, fabs(a.L[i] - b.L[i]));
    /* the same nodes and arithmetic: equal to rounding (x = 1.3 X is computed the same way) */
    check(scheme ? "accurate: max |L_hook - L_uniform| (abs)" : "paper: max |L_hook - L_uniform| (abs)", dmax, 0,
          1e-13);
    u.sign = -1; /* x decreasing in X: not a state */
    gp_stepper_traj_free(&b);
    st2 = gp_stepper_run(&m, &o, &b, NULL, NULL);
    check_true("a decreasing x is refused with GP_EINVAL", st2 == GP_EINVAL);
    gp_stepper_traj_free(&a);
    gp_stepper_traj_free(&b);
  }
}

static void test_check_run_s3(void) {
  gp_params p;
  check_true("S3 parameters", s3_params(&p) == GP_OK);
  gp_bif_orbit_opts oo;
  gp_bif_orbit_opts_init(&oo);
  oo.mesh = 48;
  oo.start_mesh = 32;
  oo.start = GP_BIF_START_RUN;
  oo.hopf_param = GP_BIF_PARAM_NONE;
  oo.check_run = 3;
  gp_bif_orbit_report r;
  int st = gp_bif_orbit_solve(&p, &oo, &r);
  check_true("orbit and check run", st == GP_OK && r.have_orbit && r.have_run_check);
  if (st == GP_OK && r.have_run_check) {
    const gp_bif_run_check *k = &r.run_check;
    double amp = 0.5 * (r.orbit.L_max - r.orbit.L_min);
    printf("orbit N = 48: period %.10g, amplitude %.8g; P1 run: period %.10g, amplitude %.8g, drifts %.2e %.2e, "
           "L_err %.2e, %d levels, %.3g s\n",
           r.orbit.period, amp, k->period, k->amplitude, k->period_drift, k->amplitude_drift, k->L_err, k->levels,
           k->seconds);
    /* Tolerances: the N = 48 orbit is 6.2e-4 (period) and 2.1e-3 (amplitude) from N = 96 (README), the
     * P1 run at tol 1e-6 L0 is within 1e-5 of the N = 80/96 orbits (README), and in 3 periods it has
     * moved from the N = 48 orbit's state only part of the way to its own orbit (|m| = 0.94 a period):
     * 2x the mesh error.  A wrong start fails: with the orbit's positions but rho = rho0 everywhere the
     * run is off by 2.7e-2 in the period and 8.3e-2 in the amplitude after 3 periods (tried). */
    check("P1 run's period against the orbit's", k->period, r.orbit.period, 1.3e-3);
    check("P1 run's L amplitude against the orbit's", k->amplitude, amp, 4.2e-3);
    check_true("the run's own error estimate is below its tolerance's scale (L_err <= 2 tol)", k->L_err <= 2 * k->tol);
  }
  gp_bif_orbit_report_free(&r);
}

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: test_orbit_checks initial_state|check_run_s3\n");
    return 2;
  }
  if (!strcmp(argv[1], "initial_state"))
    test_initial_state();
  else if (!strcmp(argv[1], "check_run_s3"))
    test_check_run_s3();
  else {
    fprintf(stderr, "unknown case %s\n", argv[1]);
    return 2;
  }
  return check_summary();
}
