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
 *  3. work-precision of the accurate scheme's two ARK4(3)6L[2]SA integrators side
 *     by side, the hand-written ark4 and SUNDIALS ARKODE's ARKStep (arkode),
 *     on S1 and two-part-moduli to t = 20, S2 to t = 5 and sigma_b=3 eta=4 to
 *     t = 20, runs alternated, CPU seconds (medians); errors of L(t_end)
 *     against ark4 at tol 1e-6 (both converge to it: the same discretisation).
 *  4. ("levels" only) where the accurate scheme's time goes: one mesh level at a
 *     time, uniform, adaptive and split meshes, on S2 and sigma_b=3 eta=4.
 * Usage: bench_stepper [repeats] [arkode|levels]   ("arkode": section 3 only),
 *        bench_stepper 1 one S2|sb3eta4 MESH DX  (one level, L at 20 rows)
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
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

static double cpu_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* One accurate-scheme run: L(T), CPU seconds, steps; NAN on failure. */
static double acc_run(const gp_model *m, gp_integrator integ, double tol, double T, double *sec, long *steps) {
  gp_stepper_opts o;
  gp_stepper_opts_init(&o);
  o.scheme = GP_SCHEME_ACCURATE;
  o.integrator = integ;
  o.tol = tol;
  o.t_end = T;
  o.every = T / 20;
  gp_stepper_traj tr;
  gp_stepper_traj_init(&tr);
  double t0 = cpu_now();
  int st = gp_stepper_run(m, &o, &tr, NULL, NULL);
  *sec = cpu_now() - t0;
  *steps = tr.steps;
  double L = st || !tr.n ? NAN : tr.L[tr.n - 1];
  if (st)
    printf("  (%s tol %g failed: %s)\n", gp_integrator_name(integ), tol, gp_last_error());
  gp_stepper_traj_free(&tr);
  return L;
}

static void arkode_vs_ark4(int reps) {
  struct {
    const char *name, *a[12];
    double T;
  } sc[] = {
      {"S1", {"zeta=2", "kappa=1", NULL}, 20},
      {"S2 (t = 5)", {"zeta=10", "kappa=1", NULL}, 5},
      {"two-part-moduli",
       {"sigma_b=2", "E_l=1", "eta_l=1.5", "gamma_l=1.5", "L_l0=15", "E_r=1.25", "eta_r=1", "gamma_r=1", "L_r0=15",
        NULL},
       20},
      {"sigma_b=3 eta=4", {"sigma_b=3", "eta=4", NULL}, 20},
  };
  const double tols[] = {1e-2, 1e-3, 1e-4};
  if (reps > 5)
    reps = 5;
  printf("\nwork-precision, hand-written ark4 vs ARKODE ARKStep (same tableau), CPU s medians of %d, L(T) error vs "
         "ark4 at tol 1e-6\n",
         reps);
  printf("%-17s %-7s %-12s %-10s %-7s %-12s %-10s %-7s %s\n", "scene", "tol", "ark4 err", "ark4 s", "steps",
         "arkode err", "arkode s", "steps", "arkode/ark4 time");
  for (size_t k = 0; k < sizeof sc / sizeof sc[0]; k++) {
    gp_params p;
    gp_params_init(&p);
    for (int i = 0; sc[k].a[i]; i++)
      gp_params_assign(&p, sc[k].a[i]);
    gp_model m;
    gp_model_from_params(&p, &m, 1, 0);
    double sec;
    long steps;
    double ref = acc_run(&m, GP_INTEGRATOR_ARK4, 1e-6, sc[k].T, &sec, &steps);
    for (size_t q = 0; q < sizeof tols / sizeof tols[0]; q++) {
      double t[2][5], L[2] = {NAN, NAN};
      long ns[2] = {0, 0};
      for (int r = 0; r < reps; r++)
        for (int w = 0; w < 2; w++)
          L[w] = acc_run(&m, w ? GP_INTEGRATOR_ARKODE : GP_INTEGRATOR_ARK4, tols[q], sc[k].T, &t[w][r], &ns[w]);
      double med[2];
      for (int w = 0; w < 2; w++) {
        qsort(t[w], (size_t)reps, sizeof(double), cmp_double);
        med[w] = reps % 2 ? t[w][reps / 2] : 0.5 * (t[w][reps / 2 - 1] + t[w][reps / 2]);
      }
      printf("%-17s %-7g %-12.3g %-10.4f %-7ld %-12.3g %-10.4f %-7ld %.2f\n", sc[k].name, tols[q], fabs(L[0] - ref),
             med[0], ns[0], fabs(L[1] - ref), med[1], ns[1], med[1] / med[0]);
    }
  }
}

/* Where the accurate scheme's time goes: one mesh level at a time (what
 * gp_stepper_run repeats with dx halved), uniform, adaptive and split meshes, at
 * tol = 1e-3 (S2: 1e-4 L0) on S2 to t = 20 and sigma_b=3 eta=4 to t = 100:
 * L(T), steps, rejected and retaken steps, remeshings, velocity solves, nodes,
 * seconds (median of reps). */
static void levels(int reps) {
  struct {
    const char *name;
    gp_model m;
    double T;
  } cs[] = {{"S2", model("zeta=10", "kappa=1"), 20}, {"sigma_b=3 eta=4", model("sigma_b=3", "eta=4"), 100}};
  printf("%-16s %-8s %-8s %-16s %-6s %-5s %-5s %-7s %-7s %-6s %s\n", "case", "mesh", "dx", "L(T)", "steps", "rej",
         "ret", "remesh", "solves", "nodes", "s (median)");
  for (int c = 0; c < 2; c++)
    for (int mesh = GP_MESH_UNIFORM; mesh <= GP_MESH_ENDS; mesh++)
      for (double dx = 0.25; dx > 0.01; dx *= 0.5) {
        gp_stepper_opts o;
        gp_stepper_opts_init(&o);
        o.scheme = GP_SCHEME_ACCURATE;
        o.mesh = (gp_mesh)mesh;
        o.tol = 1e-3;
        o.dx = dx;
        o.t_end = cs[c].T;
        o.every = cs[c].T;
        long cap;
        gp_stepper_nodes_needed(&cs[c].m, &o, &cap);
        double t[64];
        gp_stepper_state st = {0};
        for (int r = 0; r < reps && r < 64; r++) {
          gp_stepper *s = gp_stepper_alloc((int)cap);
          double t0 = now();
          if (gp_stepper_init(s, &cs[c].m, &o) || gp_stepper_advance(s, cs[c].T) || gp_stepper_get(s, &st)) {
            printf("failed: %s\n", gp_last_error());
            gp_stepper_free(s);
            return;
          }
          t[r] = now() - t0;
          gp_stepper_free(s);
        }
        int nr = reps < 64 ? reps : 64;
        qsort(t, (size_t)nr, sizeof t[0], cmp_double);
        printf("%-16s %-8s %-8.5g %-16.10f %-6ld %-5ld %-5ld %-7ld %-7ld %-6d %.3g\n", cs[c].name,
               gp_mesh_name((gp_mesh)mesh), dx, st.L, st.steps, st.rejected, st.retaken, st.remeshes, st.rhs_evals,
               st.nodes, t[nr / 2]);
      }
}

/* One mesh level (bench_stepper 1 one CASE MESH DX; CASE S2 or sb3eta4, tol 1e-3): L at 20 rows ("row t L
 * nodes"), then L(T), steps, rejected, retaken, remeshings, velocity solves, nodes and wall seconds, as levels(). */
static void one_level(const char *cname, const char *mname, double dx) {
  int s2 = strcmp(cname, "S2") == 0;
  gp_model m = s2 ? model("zeta=10", "kappa=1") : model("sigma_b=3", "eta=4");
  double T = s2 ? 20 : 100;
  gp_stepper_opts o;
  gp_stepper_opts_init(&o);
  o.scheme = GP_SCHEME_ACCURATE;
  o.mesh = (gp_mesh)gp_mesh_parse(mname);
  o.tol = 1e-3;
  o.dx = dx;
  o.t_end = T;
  o.every = T;
  long cap;
  gp_stepper_nodes_needed(&m, &o, &cap);
  gp_stepper_state st = {0};
  gp_stepper *s = gp_stepper_alloc((int)cap);
  double t0 = now();
  if (gp_stepper_init(s, &m, &o)) {
    printf("failed: %s\n", gp_last_error());
    gp_stepper_free(s);
    return;
  }
  for (int k = 1; k <= 20; k++) {
    if (gp_stepper_advance(s, T * k / 20.0) || gp_stepper_get(s, &st)) {
      printf("failed: %s\n", gp_last_error());
      gp_stepper_free(s);
      return;
    }
    printf("row %g %.10f %d\n", st.t, st.L, st.nodes);
  }
  printf("%-8s %-8s %-8.5g %-16.10f %-6ld %-5ld %-5ld %-7ld %-7ld %-6d %.3g\n", cname, mname, dx, st.L, st.steps,
         st.rejected, st.retaken, st.remeshes, st.rhs_evals, st.nodes, now() - t0);
  gp_stepper_free(s);
}

int main(int argc, char **argv) {
  int reps = argc > 1 ? atoi(argv[1]) : 11;
  if (argc > 5 && strcmp(argv[2], "one") == 0) {
    one_level(argv[3], argv[4], atof(argv[5]));
    return 0;
  }
  if (reps < 1)
    reps = 1;
  if (argc > 2 && strcmp(argv[2], "arkode") == 0) {
    arkode_vs_ark4(reps);
    return 0;
  }
  if (argc > 2 && strcmp(argv[2], "levels") == 0) {
    levels(reps);
    return 0;
  }
  gp_model det = model("sigma_b=0.5", NULL), s1 = model("zeta=2", "kappa=1");
  node_steps("imposed-determinate", &det, reps);
  node_steps("S1 (density)", &s1, reps);

  time_to_accuracy("imposed-determinate", &det, 14.9809793554871, 0);
  time_to_accuracy("S1 (density, D = 0.1)", &s1, 15.0888168247836, 1);
  arkode_vs_ark4(reps);
  return 0;
}
