/*
 * bench_stepper.c - speed of the material-mesh stepper (prints figures, never asserts).
 *
 *  1. node-steps per second of the paper scheme (forward Euler, one velocity
 *     solve per step; with the density also one diffusion solve) on
 *     imposed-determinate and S1 to t = 20, the LAPACK dptsv reference path
 *     (before) and the fused path (after) side by side, medians;
 *  2. time to accuracy in L(20) of imposed-determinate and of S1 for both
 *     schemes (S1: the accurate scheme with ark4 and rk8pd), against the
 *     Chebyshev-DOP853 references 14.9809793554871 and 15.0888168247836
 *     (tests/stepper/reference_eulerian.py).
 * Usage: bench_stepper [repeats]
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "growphase/gp_status.h"
#include "growphase/gp_stepper.h"
#include "stepper/stepper_test.h" /* private: the test knob lapack (the reference path) */

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static gp_model model(const char *a, const char *b) {
  gp_params p;
  gp_params_init(&p);
  gp_params_assign(&p, a);
  if (b)
    gp_params_assign(&p, b);
  gp_model m;
  gp_model_from_params(&p, &m, 1, 0);
  return m;
}

/* Node-steps per second of the paper scheme to t = 20, the reference path
 * (test knob lapack = 1: assembly, LAPACK dptsv, separate update/check/remesh-test
 * passes, i.e. the stepper before the fused solve) and the default fused path,
 * interleaved repeat by repeat so that the machine's load hits both alike. */
static void node_steps(const char *name, const gp_model *m, int reps) {
  long cap;
  gp_stepper_opts o;
  gp_stepper_opts_init(&o);
  o.t_end = 20;
  gp_stepper_nodes_needed(m, &o, &cap);
  gp_stepper *s = gp_stepper_alloc((int)cap);
  double *times[2] = {malloc((size_t)reps * sizeof(double)), malloc((size_t)reps * sizeof(double))};
  double best[2] = {INFINITY, INFINITY}, ns[2] = {0, 0}, Lend[2] = {NAN, NAN};
  for (int r = 0; r < reps; r++)
    for (int path = 0; path < 2; path++) {
      gp_stepper_test_opts to;
      gp_stepper_test_opts_init(&to);
      to.lapack = path == 0;
      gp_stepper_init_test(s, m, &o, &to);
      double t0 = now();
      /* node-steps counted per step with the current node count */
      double cnt = 0;
      gp_stepper_state a, b;
      for (int k = 1; k <= 20; k++) {
        gp_stepper_get(s, &a);
        gp_stepper_advance(s, (double)k);
        gp_stepper_get(s, &b);
        cnt += (double)(b.steps - a.steps) * 0.5 * (a.nodes + b.nodes);
      }
      double dt = now() - t0;
      times[path][r] = dt;
      ns[path] = cnt;
      Lend[path] = b.L;
      if (dt < best[path])
        best[path] = dt;
    }
  const char *label[2] = {"before: assemble + dptsv", "after: fused LDL^T sweep"};
  for (int path = 0; path < 2; path++) {
    qsort(times[path], (size_t)reps, sizeof(double), cmp_double);
    double med = reps % 2 ? times[path][reps / 2] : 0.5 * (times[path][reps / 2 - 1] + times[path][reps / 2]);
    printf("%-20s %-26s median %.4f s, best %.4f s of %d: %.3g node-steps/s (median), %.3g (best); L(20) = %.13g\n",
           name, label[path], med, best[path], reps, ns[path] / med, ns[path] / best[path], Lend[path]);
    free(times[path]);
  }
  gp_stepper_free(s);
}

/* Time to accuracy in L(20): the paper scheme over dt, the accurate scheme
 * over tol with both integrators (with the density rk8pd only to 1e-4, beyond
 * which it takes minutes), errors against the Chebyshev-DOP853 reference.
 * Rows every 1 (20 rows): few outputs, where rk8pd's long steps are not cut. */
static void one(const char *label, const gp_model *m, double ref, gp_stepper_opts *o) {
  o->t_end = 20;
  gp_stepper_traj tr;
  gp_stepper_traj_init(&tr);
  int st = gp_stepper_run(m, o, &tr, NULL, NULL);
  if (st) {
    printf("%-15s failed: %s\n", label, gp_last_error());
    gp_stepper_traj_free(&tr);
    return;
  }
  char par[32];
  snprintf(par, sizeof par, "%g", o->scheme == GP_SCHEME_PAPER ? o->dt : o->tol);
  printf("%-15s %-10s %-10g %-12.3g %-10.4f %ld steps, %ld velocity solves", label, par, tr.dx_used,
         fabs(tr.L[tr.n - 1] - ref), tr.seconds, tr.steps, tr.rhs_evals);
  if (o->scheme == GP_SCHEME_ACCURATE)
    printf(", %d mesh levels, %ld rejected", tr.levels, tr.rejected);
  printf("\n");
  gp_stepper_traj_free(&tr);
}

static void time_to_accuracy(const char *name, const gp_model *m, double ref, int active) {
  printf("\ntime to accuracy, %s L(20) (reference %.13g)\n", name, ref);
  printf("%-15s %-10s %-10s %-12s %-10s\n", "scheme", "dt|tol", "dx", "error", "seconds");
  const double dts[4] = {0.04, 0.02, 0.01, 0.005};
  for (int k = 0; k < 4; k++) {
    gp_stepper_opts o;
    gp_stepper_opts_init(&o);
    o.every = 20;
    o.dt = dts[k];
    one("paper", m, ref, &o);
  }
  const double tols[5] = {1e-2, 1e-3, 1e-4, 1e-5, 1e-6};
  for (int it = 0; it < 2; it++)
    for (int k = 0; k < 5; k++) {
      if (active && it == 1 && tols[k] < 1e-4)
        continue;
      gp_stepper_opts o;
      gp_stepper_opts_init(&o);
      o.scheme = GP_SCHEME_ACCURATE;
      o.integrator = it == 0 ? GP_INTEGRATOR_ARK4 : GP_INTEGRATOR_RK8PD;
      o.every = 1;
      o.tol = tols[k];
      char label[32];
      snprintf(label, sizeof label, "accurate/%s", gp_integrator_name(o.integrator));
      one(label, m, ref, &o);
    }
}

int main(int argc, char **argv) {
  int reps = argc > 1 ? atoi(argv[1]) : 11;
  if (reps < 1)
    reps = 1;
  gp_model det = model("sigma_b=0.5", NULL), s1 = model("zeta=2", "kappa=1");
  node_steps("imposed-determinate", &det, reps);
  node_steps("S1 (density)", &s1, reps);

  time_to_accuracy("imposed-determinate", &det, 14.9809793554871, 0);
  time_to_accuracy("S1 (density, D = 0.1)", &s1, 15.0888168247836, 1);
  return 0;
}
