/*
 * test_stepper.c - cross-checks of the material-mesh time-stepper (src/stepper/).
 *
 * One executable, one check group per argv[1] (each registered as its own
 * ctest).  Independent references: the paper's Eulerian equations (Sec. S3)
 * discretised by Chebyshev collocation and integrated by DOP853 at rtol 1e-12
 * (tests/stepper/reference_eulerian.py, values inline, converged to 1e-9
 * between N = 32 and 48), and the closed forms of gp_closed.h / gp_spectrum.h.
 * Each check prints PASS/FAIL with the value, the reference and the tolerance.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "growphase/gp_closed.h"
#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"
#include "growphase/gp_stepper.h"
#include "stepper/stepper_test.h" /* private: the test-only knobs */

static int fails = 0;

static void check(const char *what, double got, double want, double tol) {
  int ok = fabs(got - want) <= tol && isfinite(got);
  printf("%s: %s: got %.12g, want %.12g, |diff| %.3g <= %.3g\n", ok ? "PASS" : "FAIL", what, got, want,
         fabs(got - want), tol);
  if (!ok)
    fails++;
}
static void check_true(const char *what, int cond) {
  printf("%s: %s\n", cond ? "PASS" : "FAIL", what);
  if (!cond)
    fails++;
}

/* Model from "name=value" strings, NULL-terminated. */
static gp_model model(const char *const *a) {
  gp_params p;
  gp_params_init(&p);
  for (; *a; a++)
    if (gp_params_assign(&p, *a)) {
      printf("FAIL: bad parameter %s: %s\n", *a, gp_last_error());
      exit(1);
    }
  gp_model m;
  if (gp_model_from_params(&p, &m, 1, 0)) {
    printf("FAIL: model: %s\n", gp_last_error());
    exit(1);
  }
  return m;
}

static int run(const gp_model *m, gp_stepper_opts *o, gp_stepper_traj *tr) {
  gp_stepper_traj_init(tr);
  int st = gp_stepper_run(m, o, tr, NULL, NULL);
  if (st)
    printf("note: run status %s: %s\n", gp_status_name(st), gp_last_error());
  return st;
}

/* L at time t from a trajectory (rows at multiples of `every`). */
static double L_at(const gp_stepper_traj *tr, double t) {
  for (size_t i = 0; i < tr->n; i++)
    if (fabs(tr->t[i] - t) < 1e-6)
      return tr->L[i];
  return NAN;
}

static const char *const DET[] = {"sigma_b=0.5", NULL};
static const char *const THR[] = {"sigma_b=1", NULL};
static const char *const IND[] = {"sigma_b=1.5", NULL};
static const char *const S1[] = {"zeta=2", "kappa=1", NULL};

/* Chebyshev-DOP853 reference values of L(t) (reference_eulerian.py, N = 48). */
static const double REF_DET[3] = {12.4672477124636, 13.577793319712, 14.9809793554871}; /* t = 5, 10, 20 */
static const double REF_THR20 = 21.2261851610844;
static const double REF_IND5 = 18.5073004975453;
static const double REF_S1[3] = {12.6784318358278, 13.6981726648651, 15.0888168247836};
/* S1 with rho_bc = neumann (the end values from rho_s = 0; N = 32 and 48 agree to 8e-10) */
static const double REF_S1N[3] = {12.7545055335513, 13.666685439958, 15.0763794565236};

/* The material-coordinate model against the paper's Eulerian one. */
static void t_reference(void) {
  gp_stepper_opts o;
  gp_stepper_traj tr;
  const double ts[3] = {5, 10, 20};
  /* paper scheme: first-order error dt/2 * |d2L/dt2| integrated, ~7e-4 at t = 20 */
  gp_model m = model(DET);
  gp_stepper_opts_init(&o);
  o.t_end = 20;
  o.every = 5;
  run(&m, &o, &tr);
  for (int k = 0; k < 3; k++)
    check("imposed-determinate paper L(t) vs Eulerian Chebyshev", L_at(&tr, ts[k]), REF_DET[k], 1.5e-3);
  gp_stepper_traj_free(&tr);
  /* accurate scheme at tol 1e-6: the error must be below tol */
  o.scheme = GP_SCHEME_ACCURATE;
  o.tol = 1e-6;
  run(&m, &o, &tr);
  for (int k = 0; k < 3; k++)
    check("imposed-determinate accurate (tol 1e-6) L(t) vs Eulerian Chebyshev", L_at(&tr, ts[k]), REF_DET[k], 1e-6);
  gp_stepper_traj_free(&tr);
  /* threshold and indeterminate */
  m = model(THR);
  gp_stepper_opts_init(&o);
  o.t_end = 20;
  o.every = 5;
  run(&m, &o, &tr);
  /* first-order error ~ (dt/2) int |L''| dt: larger here, where L'' is larger */
  check("imposed-threshold paper L(20)", L_at(&tr, 20), REF_THR20, 5e-3);
  gp_stepper_traj_free(&tr);
  m = model(IND);
  o.t_end = 5;
  o.every = 1;
  run(&m, &o, &tr);
  check("imposed-indeterminate paper L(5) (initial dL/dt = 4: larger first-order error)", L_at(&tr, 5), REF_IND5, 1e-2);
  gp_stepper_traj_free(&tr);
  o.scheme = GP_SCHEME_ACCURATE;
  o.tol = 1e-5;
  run(&m, &o, &tr);
  check("imposed-indeterminate accurate (tol 1e-5) L(5)", L_at(&tr, 5), REF_IND5, 1e-5);
  gp_stepper_traj_free(&tr);
  /* active S1 (rho_bc = rho0, D = 0.1): the density equation too */
  m = model(S1);
  gp_stepper_opts_init(&o);
  o.t_end = 20;
  o.every = 5;
  run(&m, &o, &tr);
  for (int k = 0; k < 3; k++)
    check("S1 paper L(t) vs Eulerian Chebyshev", L_at(&tr, ts[k]), REF_S1[k], 2e-3);
  gp_stepper_traj_free(&tr);
  o.scheme = GP_SCHEME_ACCURATE;
  o.tol = 1e-5;
  run(&m, &o, &tr);
  for (int k = 0; k < 3; k++)
    check("S1 accurate (tol 1e-5) L(t) vs Eulerian Chebyshev", L_at(&tr, ts[k]), REF_S1[k], 1e-5);
  gp_stepper_traj_free(&tr);
  /* S1 with a no-flux density boundary (rho_bc = neumann): the other boundary path */
  const char *S1N[] = {"zeta=2", "kappa=1", "rho_bc=neumann", NULL};
  m = model(S1N);
  gp_stepper_opts_init(&o);
  o.t_end = 20;
  o.every = 5;
  run(&m, &o, &tr);
  for (int k = 0; k < 3; k++) /* measured 2.2e-3, 6.2e-4, 7.6e-4: first order in dt, as with rho0 */
    check("S1 neumann paper L(t) vs Eulerian Chebyshev", L_at(&tr, ts[k]), REF_S1N[k], 3e-3);
  gp_stepper_traj_free(&tr);
  o.scheme = GP_SCHEME_ACCURATE;
  o.tol = 1e-5;
  run(&m, &o, &tr);
  for (int k = 0; k < 3; k++)
    check("S1 neumann accurate (tol 1e-5) L(t) vs Eulerian Chebyshev", L_at(&tr, ts[k]), REF_S1N[k], 1e-5);
  gp_stepper_traj_free(&tr);
}

/* imposed-determinate: L -> 20 and the fitted rate = (1 - sigma_b/E) alpha_1^2 (S3). */
static void t_relaxation(void) {
  gp_model m = model(DET);
  gp_stepper_opts o;
  gp_stepper_opts_init(&o);
  o.t_end = 1000;
  o.every = 1;
  gp_stepper_traj tr;
  run(&m, &o, &tr);
  gp_stepper_summary s;
  gp_stepper_analyse(&tr, &s);
  check_true("imposed-determinate comes to rest", s.regime == GP_OUTCOME_REST);
  check("imposed-determinate L(1000) -> L* = 20", s.L_final, 20.0, 1e-4);
  gp_relaxation rx;
  gp_closed_relaxation(&m.part[0], m.s, m.L0, 1, &rx);
  /* forward Euler biases the rate by mu dt/2 = 6e-5 relative; the fit window
   * (|dL/dt| < 1e-4 max) leaves a nonlinear bias below 1e-3 */
  check("imposed-determinate fitted relaxation rate vs S3 (1 - s/E) alpha_1^2", s.relaxation_rate, -rx.rate,
        1.5e-3 * -rx.rate);
  gp_stepper_traj_free(&tr);
  /* the neutral mode is a translation, not a dilation: a uniformly dilated
   * steady state (lambda = 2.2 instead of 2) relaxes back to L* = 20 */
  o.t_end = 600;
  o.lambda_init = 2.2;
  run(&m, &o, &tr);
  check("dilated steady state returns to L* = 20 (dilation is not neutral)", tr.L[tr.n - 1], 20.0, 2e-3);
  gp_stepper_traj_free(&tr);
  o.lambda_init = 2.0;
  o.t_end = 50;
  run(&m, &o, &tr);
  check("the steady state lambda* = 2 stays put", tr.L[tr.n - 1], 20.0, 1e-10);
  gp_stepper_traj_free(&tr);
}

/* imposed-indeterminate: dL/dt -> 2 (sigma_b - E)/Z tanh(L/2 ell). */
static void t_growth(void) {
  gp_model m = model(IND);
  gp_stepper_opts o;
  gp_stepper_opts_init(&o);
  o.t_end = 60;
  o.every = 0.5;
  gp_stepper_traj tr;
  run(&m, &o, &tr);
  gp_stepper_summary s;
  gp_stepper_analyse(&tr, &s);
  check_true("imposed-indeterminate grows without bound", s.regime == GP_OUTCOME_GROWS);
  double dLdt, asym;
  gp_closed_growth_rate(&m.part[0], m.s, s.L_final, &dLdt, &asym);
  /* the u = x branch is approached exponentially; at t = 60 the gap is < 1e-3 */
  check("imposed-indeterminate dL/dt(60) vs 2(sigma_b - E)/Z tanh(L/2 ell)", s.dLdt_final, dLdt, 1e-3);
  check_true("imposed-indeterminate remeshed while growing", tr.remeshes > 10);
  gp_stepper_traj_free(&tr);
  /* threshold: no linear regime; L - L0 ~ t^p with 0 < p < 1 */
  m = model(THR);
  o.t_end = 200;
  o.every = 1;
  run(&m, &o, &tr);
  gp_stepper_analyse(&tr, &s);
  printf("note: threshold sigma_b = E: L(200) = %.6g, fitted exponent p = %.4f over t in [100, 200], regime %s\n",
         s.L_final, s.growth_exponent, gp_outcome_name(s.regime));
  check_true("threshold: growth exponent strictly between 0 and 1, regime not 'grows'",
             s.growth_exponent > 0.2 && s.growth_exponent < 0.8 && s.regime != GP_OUTCOME_GROWS);
  gp_stepper_traj_free(&tr);
}

static void t_two_part(void) {
  const char *ratios[3][2] = {{"L_l0=15", "L_r0=15"}, {"L_l0=10", "L_r0=20"}, {"L_l0=7.5", "L_r0=22.5"}};
  gp_stepper_opts o;
  gp_stepper_traj tr;
  for (int k = 0; k < 3; k++) {
    const char *a[] = {"E_l=1",     "E_r=1",     "eta_l=1.5",  "gamma_l=1.5", "eta_r=1",
                       "gamma_r=1", "sigma_b=2", ratios[k][0], ratios[k][1],  NULL};
    gp_model m = model(a);
    gp_stepper_opts_init(&o);
    o.t_end = 100;
    o.every = 1;
    o.dx = 0.1; /* fractions are insensitive to dx; halves the cost */
    run(&m, &o, &tr);
    double f0 = tr.L_l[0] / tr.L[0], f1 = tr.L_l[tr.n - 1] / tr.L[tr.n - 1];
    printf("note: untuned %s %s: L_l/L %.4f -> %.4f at t = 100 (asymptote Z_r/(Z_l+Z_r) = 0.4)\n", ratios[k][0],
           ratios[k][1], f0, f1);
    /* the distance to 0.4 shrinks at least 4x by t = 100 (measured 5.2-5.7x) */
    check_true("untuned fraction drifts toward 0.4 (distance shrinks >= 4x)", fabs(f1 - 0.4) <= 0.25 * fabs(f0 - 0.4));
    gp_stepper_traj_free(&tr);
  }
  const char *mt[] = {"E_l=1",     "E_r=1",     "eta_l=2", "gamma_l=2", "eta_r=1",
                      "gamma_r=1", "sigma_b=2", "L_l0=10", "L_r0=20",   NULL};
  gp_model m = model(mt);
  gp_stepper_opts_init(&o);
  o.t_end = 100;
  o.every = 1;
  o.dx = 0.1;
  run(&m, &o, &tr);
  double dev = 0, tdev = 0;
  for (size_t i = 0; i < tr.n; i++)
    if (fabs(tr.L_l[i] / tr.L[i] - 1.0 / 3.0) > dev) {
      dev = fabs(tr.L_l[i] / tr.L[i] - 1.0 / 3.0);
      tdev = tr.t[i];
    }
  printf("note: matched: largest |L_l/L - 1/3| = %.4g at t = %.3g; at t = 100: %.4g\n", dev, tdev,
         fabs(tr.L_l[tr.n - 1] / tr.L[tr.n - 1] - 1.0 / 3.0));
  /* the early transient, while the edge layers (~ell) are not yet screened
   * from each other, moves the fraction by < 1e-2; it returns to 1/3 */
  check("two-part-matched: max |L_l/L - 1/3| over t in [0, 100]", dev, 0.0, 1e-2);
  check("two-part-matched: L_l/L at t = 100", tr.L_l[tr.n - 1] / tr.L[tr.n - 1], 1.0 / 3.0, 1e-3);
  gp_stepper_traj_free(&tr);
}

/* two-part-mixed: the right part stops but is dragged through the substrate. */
static void t_mixed(void) {
  const char *a[] = {"E_l=1", "E_r=3", "sigma_b=2", "L_l0=15", "L_r0=15", NULL};
  gp_model m = model(a);
  gp_stepper_opts o;
  gp_stepper_opts_init(&o);
  o.t_end = 1000;
  o.every = 10;
  o.dx = 0.25;
  o.dt = 0.05;
  gp_stepper_traj tr;
  run(&m, &o, &tr);
  size_t n = tr.n;
  double Lr = tr.L_r[n - 1];
  double dLr = (tr.L_r[n - 1] - tr.L_r[n - 11]) / (tr.t[n - 1] - tr.t[n - 11]);
  double dLl = (tr.L_l[n - 1] - tr.L_l[n - 11]) / (tr.t[n - 1] - tr.t[n - 11]);
  /* Quasi-static drag: the right part, at rest in its own frame, translates at
   * V = (sigma_b - E_l)/(Z_l + gamma_r L_r) (the left part pushes it with the
   * speed of a free edge under the interface stress sigma_I = sigma_b - gamma_r V L_r),
   * so its stress rises linearly from sigma_I to sigma_b and
   * L_r0 = L_r - (sigma_I L_r + gamma_r V L_r^2/2)/E_r.  Solve for L_r by bisection. */
  double lo = 15, hi = 45;
  for (int it = 0; it < 200; it++) {
    double L = 0.5 * (lo + hi), V = 1.0 / (1.0 + L), sI = 2.0 - V * L;
    double g = L - (sI * L + V * L * L / 2) / 3.0 - 15.0;
    if (g > 0)
      hi = L;
    else
      lo = L;
  }
  printf("note: mixed: L_r(1000) = %.6g (paper's L*_r = 45; drag prediction %.6g), dL_r/dt = %.3g, dL_l/dt = %.4g\n",
         Lr, lo, dLr, dLl);
  check_true("mixed: right part nearly stopped (dL_r/dt < 2e-3) while the left grows (dL_l/dt > 0.9)",
             dLr < 2e-3 && dLl > 0.9);
  check("mixed: right part's length vs the drag prediction (not the paper's 45)", Lr, lo, 0.01 * lo);
  gp_stepper_traj_free(&tr);
}

static void t_active(void) {
  gp_stepper_opts o;
  gp_stepper_traj tr;
  gp_stepper_summary s;
  /* S1: L* / L0 = 2 whatever kappa; the rate equals the least stable odd mode of the 2x2 spectrum */
  const char *k1[] = {"zeta=2", "kappa=1", NULL}, *k3[] = {"zeta=2", "kappa=3", NULL};
  const char *const *ks[2] = {k1, k3};
  for (int k = 0; k < 2; k++) {
    gp_model m = model(ks[k]);
    gp_stepper_opts_init(&o);
    o.t_end = 1000;
    o.every = 1;
    run(&m, &o, &tr);
    gp_stepper_analyse(&tr, &s);
    check_true("S1 comes to rest", s.regime == GP_OUTCOME_REST);
    check("S1 L(1000)/L0 -> 2", s.L_final / 10.0, 2.0, 2e-4);
    double re[2], im[2];
    gp_spectrum_active_mode(&m, 1, re, im);
    check("S1 fitted relaxation rate vs 2x2 spectrum mode 1", s.relaxation_rate, -re[0], 2e-3 * -re[0]);
    gp_stepper_traj_free(&tr);
  }
  /* S2: growth rate -> 2 (c - 1) E/Z = 3 as kappa tau grows (non-monotonically) */
  double rate[3];
  const char *kk[3] = {"kappa=10", "kappa=30", "kappa=100"};
  for (int k = 0; k < 3; k++) {
    const char *a[] = {"zeta=10", kk[k], NULL};
    gp_model m = model(a);
    gp_stepper_opts_init(&o);
    o.t_end = 40;
    o.every = 0.5;
    run(&m, &o, &tr);
    gp_stepper_analyse(&tr, &s);
    rate[k] = s.dLdt_final;
    printf("note: S2 %s: dL/dt(40) = %.5g (asymptote 3), regime %s\n", kk[k], rate[k], gp_outcome_name(s.regime));
    gp_stepper_traj_free(&tr);
  }
  check_true("S2 growth rate approaches 3 as kappa grows",
             fabs(rate[2] - 3) < fabs(rate[1] - 3) && fabs(rate[1] - 3) < fabs(rate[0] - 3));
  check("S2 kappa = 100 growth rate vs 2(c-1)E/Z", rate[2], 3.0, 0.1);
  /* S3: oscillates; compare with the 2x2 spectrum's complex pairs */
  gp_model m = model((const char *[]){"zeta=2", "kappa=0.1", NULL});
  gp_stepper_opts_init(&o);
  o.t_end = 300;
  o.every = 0.5;
  run(&m, &o, &tr);
  gp_stepper_analyse(&tr, &s);
  double best = -1, per = NAN;
  for (int n = 1; n <= 15; n += 2) { /* L sees only the odd (antisymmetric) modes */
    double re[2], im[2];
    gp_spectrum_active_mode(&m, n, re, im);
    if (im[0] > 0 && re[0] > best) {
      best = re[0];
      per = 2 * M_PI / im[0];
    }
  }
  printf("note: S3: regime %s, period %.4g, decays %d; spectrum's least stable odd mode: growth %.4g, period %.4g\n",
         gp_outcome_name(s.regime), s.oscillation_period, s.oscillation_decays, best, per);
  check_true("S3 oscillates and does not decay (spectrum: growing complex pairs)",
             s.regime == GP_OUTCOME_OSCILLATES && s.oscillation_decays == 0 && best > 0);
  check("S3 oscillation period vs the least stable odd mode's 2 pi/Im mu", s.oscillation_period, per, 0.25 * per);
  gp_stepper_traj_free(&tr);
}

/* Order of convergence: paper scheme first order in dt; accurate error follows tol. */
static void t_order(void) {
  gp_model m = model(DET);
  gp_stepper_opts o;
  gp_stepper_traj tr;
  double err[3];
  const double dts[3] = {0.04, 0.02, 0.01};
  for (int k = 0; k < 3; k++) {
    gp_stepper_opts_init(&o);
    o.t_end = 10;
    o.every = 1;
    o.dt = dts[k];
    o.dx = 0.02; /* space error ~1e-6, below the dt error */
    run(&m, &o, &tr);
    err[k] = L_at(&tr, 10) - REF_DET[1];
    printf("note: paper scheme dt = %g: L(10) error %.4g\n", dts[k], err[k]);
    gp_stepper_traj_free(&tr);
  }
  check("paper scheme: error ratio dt 0.04 / 0.02 (first order: 2)", err[0] / err[1], 2.0, 0.1);
  check("paper scheme: error ratio dt 0.02 / 0.01 (first order: 2)", err[1] / err[2], 2.0, 0.1);
  const double tols[3] = {1e-4, 1e-5, 1e-6};
  double e2[3];
  for (int k = 0; k < 3; k++) {
    gp_stepper_opts_init(&o);
    o.scheme = GP_SCHEME_ACCURATE;
    o.t_end = 10;
    o.every = 1;
    o.tol = tols[k];
    run(&m, &o, &tr);
    e2[k] = fabs(L_at(&tr, 10) - REF_DET[1]);
    printf("note: accurate tol = %g: L(10) error %.3g, final dx %.4g, %d mesh levels\n", tols[k], e2[k], tr.dx_used,
           tr.levels);
    check_true("accurate: error in L(10) below tol", e2[k] <= tols[k]);
    gp_stepper_traj_free(&tr);
  }
  check_true("accurate: error decreases with tol", e2[2] < e2[1] && e2[1] < e2[0]);
}

/* Properties: cell number without turnover; monotone mesh; random parameters. */
static void t_properties(void) {
  gp_stepper_opts o;
  const char *bcs[2] = {"D=0", "D=0.1"};
  for (int k = 0; k < 2; k++) {
    const char *a[] = {"zeta=2", "kappa=0", bcs[k], "rho_bc=neumann", NULL};
    gp_model m = model(a);
    for (int sc = 0; sc < 2; sc++) {
      gp_stepper_opts_init(&o);
      o.scheme = sc ? GP_SCHEME_ACCURATE : GP_SCHEME_PAPER;
      o.t_end = 20; /* across remeshes (the transfer is conservative) */
      o.tol = 1e-4;
      long cap;
      gp_stepper_nodes_needed(&m, &o, &cap);
      gp_stepper *s = gp_stepper_alloc((int)cap);
      gp_stepper_init(s, &m, &o);
      gp_stepper_state st0, st1;
      gp_stepper_get(s, &st0);
      gp_stepper_advance(s, 20.0);
      gp_stepper_get(s, &st1);
      char what[160];
      snprintf(what, sizeof what, "cell number conserved, kappa = 0, %s, neumann, %s scheme (relative change)", bcs[k],
               sc ? "accurate" : "paper");
      /* rounding only: a sum of n contents, over steps of the same size */
      check(what, st1.cells / st0.cells - 1.0, 0.0, 1e-11);
      check_true("remeshed at least once, tissue moved", st1.remeshes > 0 && st1.L > st0.L * 1.05);
      gp_stepper_free(s);
    }
  }
  /* random imposed and active parameters: the mesh stays monotone (lambda > 0),
   * rho stays positive, and every row is finite */
  srand(12345);
  for (int k = 0; k < 12; k++) {
    char b[6][48];
    double u1 = rand() / (double)RAND_MAX, u2 = rand() / (double)RAND_MAX, u3 = rand() / (double)RAND_MAX;
    snprintf(b[0], 48, "E=%.4f", 0.5 + u1);
    snprintf(b[1], 48, "eta=%.4f", 0.5 + u2);
    snprintf(b[2], 48, "gamma=%.4f", 0.5 + u3);
    double u4 = rand() / (double)RAND_MAX;
    if (k % 2)
      snprintf(b[3], 48, "sigma_b=%.4f", -0.5 + 2.5 * u4);
    else
      snprintf(b[3], 48, "zeta=%.4f", 12 * u4);
    snprintf(b[4], 48, "kappa=%.4f", 0.1 + 2 * (rand() / (double)RAND_MAX));
    snprintf(b[5], 48, "rho_bc=%s", k % 3 == 0 ? "zero" : k % 3 == 1 ? "rho0" : "neumann");
    const char *a[] = {b[0], b[1], b[2], b[3], k % 2 ? NULL : b[4], b[5], NULL};
    gp_model m = model(a);
    gp_stepper_opts_init(&o);
    o.t_end = 10;
    o.every = 0.5;
    o.dx = 0.1;
    long cap;
    gp_stepper_nodes_needed(&m, &o, &cap);
    gp_stepper *s = gp_stepper_alloc((int)cap);
    int st = gp_stepper_init(s, &m, &o);
    int ok = st == GP_OK;
    for (int j = 1; j <= 20 && ok; j++) {
      ok = gp_stepper_advance(s, 0.5 * j) == GP_OK;
      gp_stepper_state ss;
      ok = ok && gp_stepper_get(s, &ss) == GP_OK;
      ok = ok && ss.lambda_min > 0 && isfinite(ss.L) && isfinite(ss.dLdt) && (k % 2 || ss.rho_min >= 0);
    }
    char what[320];
    snprintf(what, sizeof what, "random run %d (%s %s %s %s): monotone mesh, rho >= 0, finite", k, b[0], b[1], b[2],
             b[3]);
    check_true(what, ok);
    gp_stepper_free(s);
  }
}

/* The fused single-sweep solve (default) against the LAPACK dptsv reference
 * path (test knob lapack = 1): the same discrete scheme, so the same L(t) to rounding,
 * for one part, two parts (the part boundary inside the sweep) and the active model. */
static void t_paths(void) {
  const char *two[] = {"E_l=1",     "E_r=1.25",  "eta_l=1.5", "gamma_l=1.5", "eta_r=1",
                       "gamma_r=1", "sigma_b=2", "L_l0=10",   "L_r0=20",     NULL};
  const char *const *models[3] = {DET, two, S1};
  const char *names[3] = {"imposed-determinate", "two-part", "S1"};
  for (int k = 0; k < 3; k++) {
    gp_model m = model(models[k]);
    double L[2][2];
    for (int sc = 0; sc < 2; sc++)
      for (int path = 0; path < 2; path++) {
        gp_stepper_opts o;
        gp_stepper_opts_init(&o);
        o.scheme = sc ? GP_SCHEME_ACCURATE : GP_SCHEME_PAPER;
        o.tol = 1e-4;
        o.t_end = 10;
        o.every = 1;
        gp_stepper_test_opts to;
        gp_stepper_test_opts_init(&to);
        to.lapack = path;
        gp_stepper_traj tr;
        gp_stepper_traj_init(&tr);
        if (gp_stepper_run_test(&m, &o, &to, &tr, NULL, NULL))
          printf("note: run status: %s\n", gp_last_error());
        L[sc][path] = tr.L[tr.n - 1];
        gp_stepper_traj_free(&tr);
      }
    char what[160];
    snprintf(what, sizeof what, "%s paper scheme L(10): fused sweep vs LAPACK dptsv path (relative)", names[k]);
    check(what, L[0][0] / L[0][1] - 1.0, 0.0, 1e-12);
    /* adaptive steps: rounding moves the step sizes, so agreement is to well within tol, not to rounding */
    snprintf(what, sizeof what, "%s accurate scheme (tol 1e-4) L(10): fused sweep vs LAPACK dptsv path", names[k]);
    check(what, L[1][0] - L[1][1], 0.0, 1e-2 * 1e-4);
    /* The accurate scheme's own solves (velocity and diffusion eliminated from both ends, kernels.c) against
     * dptsv to rounding: fixed steps on one mesh level (no step control to amplify rounding), an odd and
     * an even node count (151 and 152 nodes for one part; 451 and 453 for the two parts), over 200 steps
     * and any remeshing they cross.  Rounding of ~1e-16 per solve, growing at most linearly over the steps
     * here: 1e-12 relative leaves a factor of ~50 over 2e-14 accumulated. */
    for (int q = 0; q < 2; q++) {
      double Lf[2];
      int nodes = 0;
      for (int path = 0; path < 2; path++) {
        gp_stepper_opts o;
        gp_stepper_opts_init(&o);
        o.scheme = GP_SCHEME_ACCURATE;
        o.tol = 1e-4;
        o.dx = q ? 0.0999 : 0.1;
        o.t_end = 2;
        gp_stepper_test_opts to;
        gp_stepper_test_opts_init(&to);
        to.lapack = path;
        to.h_fixed = 0.01;
        long cap;
        gp_stepper_nodes_needed(&m, &o, &cap);
        gp_stepper *s = gp_stepper_alloc((int)cap);
        gp_stepper_state st;
        Lf[path] = NAN;
        if (!gp_stepper_init_test(s, &m, &o, &to) && !gp_stepper_get(s, &st)) {
          nodes = st.nodes;
          if (!gp_stepper_advance(s, 2.0) && !gp_stepper_get(s, &st))
            Lf[path] = st.L;
        }
        if (isnan(Lf[path]))
          printf("note: run status: %s\n", gp_last_error());
        gp_stepper_free(s);
      }
      snprintf(what, sizeof what,
               "%s accurate scheme, fixed steps, %d initial nodes: L(2) twisted solves vs LAPACK dptsv (relative)",
               names[k], nodes);
      check(what, Lf[0] / Lf[1] - 1.0, 0.0, 1e-12);
    }
  }
}

/* Forward-Euler limits: refused without --force, blow-up detected with it. */
static void t_stability(void) {
  gp_model m = model(DET);
  gp_stepper_opts o;
  gp_stepper_opts_init(&o);
  o.t_end = 200;
  o.dt = 4.5; /* beyond 2 tau lambda_min = 2 at the start and 2 tau lambda* = 4 at rest */
  o.dx = 0.2;
  gp_stepper *s = gp_stepper_alloc(2000);
  int st = gp_stepper_init(s, &m, &o);
  check_true("dt = 4.5 tau refused (viscous limit 2 tau lambda_min)",
             st == GP_EUNSTABLE && strstr(gp_last_error(), "viscous") != NULL);
  o.force = 1;
  gp_stepper_init(s, &m, &o);
  st = gp_stepper_advance(s, 200);
  gp_stepper_state ss;
  gp_stepper_get(s, &ss);
  printf("note: forced dt = 4.5: %s\n", gp_last_error());
  check_true("forced dt = 4.5 tau blows up, detected, state is the last good one",
             st == GP_EUNSTABLE && strstr(gp_last_error(), "last good") && ss.lambda_min > 0 && isfinite(ss.L));
  o.force = 0;
  o.dt = 1.5;
  st = gp_stepper_init(s, &m, &o);
  if (!st)
    st = gp_stepper_advance(s, 200);
  gp_stepper_get(s, &ss);
  if (st)
    printf("note: %s\n", gp_last_error());
  check_true("dt = 1.5 tau (inside the limit) runs to t = 200", st == GP_OK && ss.t >= 200 - 1e-9 && ss.t < 200 + 1.5);
  gp_stepper_free(s);

  /* explicit diffusion: D dt/dx^2 <= 1/2 with the lumped mass */
  gp_model ma = model(S1);
  s = gp_stepper_alloc(20000);
  const double nu[2] = {0.4, 0.7};
  for (int k = 0; k < 2; k++) {
    gp_stepper_opts_init(&o);
    o.t_end = 2;
    gp_stepper_test_opts to;
    gp_stepper_test_opts_init(&to);
    to.explicit_diffusion = 1;
    o.force = 1;
    double h = sqrt(ma.D * 0.01 / nu[k]); /* initial element: dx/1.5 */
    o.dx = 1.5 * h * (1 + 1e-12);
    gp_stepper_init_test(s, &ma, &o, &to);
    st = gp_stepper_advance(s, 2.0);
    char what[120];
    snprintf(what, sizeof what, "explicit diffusion at D dt/dx^2 = %.1f %s", nu[k],
             k ? "blows up (detected)" : "is stable");
    check_true(what, k ? st == GP_EUNSTABLE : st == GP_OK);
  }
  /* the paper's own dt, dx, D with implicit diffusion: fine */
  gp_stepper_opts_init(&o);
  o.t_end = 2;
  st = gp_stepper_init(s, &ma, &o);
  if (!st)
    st = gp_stepper_advance(s, 2.0);
  check_true("paper dt, dx, D with backward-Euler diffusion runs", st == GP_OK);
  gp_stepper_free(s);
}

/* two-part-moduli (E_r = 1.25 != E_l = 1, Z_l = 1.5, Z_r = 1, sigma_b = 2,
 * L_l0 = L_r0 = 15): both edges grow, each at the free-edge speed
 * (sigma_b - E_a)/Z_a of the u = x branch, so dL/dt -> 1/1.5 + 0.75/1 = 17/12.
 * The paper's L_l/L -> 0.4 + 2 Delta/(dL/dt) = 0.541 (the scene's value) is
 * NOT what the full model does by t = 400: the fraction falls from 0.5 to
 * 0.479 by t = 50 and then keeps drifting down, logarithmically slowly
 * (measured dF/d ln t = -1.3e-3 over t in [100, 400]), towards the
 * equal-moduli asymptote Z_r/(Z_l + Z_r) = 0.4 and away from 0.541.  The
 * test pins these observations (see the notes it prints). */
static void t_moduli(void) {
  const char *a[] = {"E_l=1",     "E_r=1.25",  "eta_l=1.5", "gamma_l=1.5", "eta_r=1",
                     "gamma_r=1", "sigma_b=2", "L_l0=15",   "L_r0=15",     NULL};
  gp_model m = model(a);
  gp_stepper_opts o;
  gp_stepper_opts_init(&o);
  o.t_end = 400;
  o.every = 5;
  o.dx = 0.1; /* fractions are insensitive to dx (as for two-part-untuned) */
  gp_stepper_traj tr;
  run(&m, &o, &tr);
  gp_stepper_summary s;
  gp_stepper_analyse(&tr, &s);
  size_t n = tr.n;
  double F[4];
  const double ts[4] = {50, 100, 200, 400};
  for (int k = 0; k < 4; k++) {
    F[k] = NAN;
    for (size_t i = 0; i < n; i++)
      if (fabs(tr.t[i] - ts[k]) < 1e-6)
        F[k] = tr.L_l[i] / tr.L[i];
  }
  double paper = 0.4 + 2 * 0.1 / (17.0 / 12.0); /* 0.541, the scene's value (Delta = 0.1) */
  double slope = (F[3] - F[1]) / log(ts[3] / ts[1]);
  printf("note: two-part-moduli: L_l/L = %.5f, %.5f, %.5f, %.5f at t = 50, 100, 200, 400; dF/dln t = %.3g; paper's "
         "0.4 + 2 Delta/(dL/dt) = %.4f; dL/dt(400) = %.6g\n",
         F[0], F[1], F[2], F[3], slope, paper, s.dLdt_final);
  check_true("two-part-moduli grows without bound", s.regime == GP_OUTCOME_GROWS);
  check("two-part-moduli dL/dt(400) vs (sigma_b - E_l)/Z_l + (sigma_b - E_r)/Z_r = 17/12", s.dLdt_final, 17.0 / 12.0,
        2e-3);
  check_true("two-part-moduli fraction decreases monotonically over t = 50, 100, 200, 400",
             F[0] > F[1] && F[1] > F[2] && F[2] > F[3]);
  check("two-part-moduli L_l/L at t = 400 (measured 0.47629 at dx 0.1, 0.47629 at dx 0.05)", F[3], 0.4763, 2e-3);
  check("two-part-moduli logarithmic drift dF/dln t over t in [100, 400] (measured -1.3e-3)", slope, -1.3e-3, 4e-4);
  check_true("two-part-moduli: the full model is not at the paper's 0.541 by t = 400 (differs by > 0.05)",
             fabs(F[3] - paper) > 0.05);
  gp_stepper_traj_free(&tr);
}

/* ARK4 (the accurate scheme's default integrator):
 * (1) its tableau satisfies the additive order conditions to order 4 (the
 *     embedded weights to order 3) - an independent check of the typed
 *     coefficients (Kennedy & Carpenter 2003, Sec. 3; with b and c shared by
 *     both tableaux the coupling conditions are the mixed products below);
 * (2) at fixed steps on a fixed mesh it converges at fourth order in time to
 *     a different integrator (rk8pd, per-step tolerance 1e-13) on the same
 *     semi-discrete system; with the diffusion stiff (h 4 D/dx^2 up to 72)
 *     at a reduced order, as expected of an ESDIRK;
 * (3) adaptive, it meets the tolerance against that reference. */
static double ark_L(const gp_model *m, double dx, double T, gp_integrator integ, double h, double tol, long *steps,
                    long *remeshes) {
  gp_stepper_opts o;
  gp_stepper_opts_init(&o);
  o.scheme = GP_SCHEME_ACCURATE;
  o.integrator = integ;
  gp_stepper_test_opts to;
  gp_stepper_test_opts_init(&to);
  to.h_fixed = h;
  o.tol = tol;
  o.dx = dx;
  o.t_end = T;
  long cap;
  gp_stepper_nodes_needed(m, &o, &cap);
  gp_stepper *s = gp_stepper_alloc((int)cap);
  gp_stepper_state st;
  st.L = NAN;
  if (gp_stepper_init_test(s, m, &o, &to) || gp_stepper_advance(s, T) || gp_stepper_get(s, &st))
    printf("note: ark_L failed: %s\n", gp_last_error());
  *steps = st.steps;
  *remeshes = st.remeshes;
  gp_stepper_free(s);
  return st.L;
}

static int snap_nothing(gp_stepper *s, double t, void *ud) {
  (void)s;
  (void)t;
  (void)ud;
  return 0;
}

/* Dense output: without a snapshot writer, ark4's rows are interpolated (cubic
 * Hermite) between steps chosen by the error control alone; with one, every
 * output time ends a step.  The two trajectories must agree to well within
 * tol at every row, against the Chebyshev reference too. */
static void ark_dense(void) {
  const char *a[] = {"zeta=2", "kappa=1", NULL};
  gp_model m = model(a);
  gp_stepper_traj t1, t2;
  gp_stepper_opts o;
  gp_stepper_opts_init(&o);
  o.scheme = GP_SCHEME_ACCURATE;
  o.t_end = 20;
  o.every = 0.05;
  o.tol = 1e-5;
  gp_stepper_traj_init(&t1);
  gp_stepper_traj_init(&t2);
  int e1 = gp_stepper_run(&m, &o, &t1, NULL, NULL);
  int e2 = gp_stepper_run(&m, &o, &t2, snap_nothing, NULL);
  check_true("S1 accurate runs, dense rows and stepped rows", !e1 && !e2 && t1.n == t2.n && t1.n == 401);
  double dmax = 0, vmax = 0;
  for (size_t i = 0; i < t1.n && i < t2.n; i++) {
    dmax = fmax(dmax, fabs(t1.L[i] - t2.L[i]));
    vmax = fmax(vmax, fabs(t1.dLdt[i] - t2.dLdt[i]));
  }
  printf("note: S1 tol 1e-5, 400 rows: dense %ld steps, stepped %ld steps; max |L| difference %.3g, |dL/dt| %.3g\n",
         t1.steps, t2.steps, dmax, vmax);
  check("dense vs stepped rows: max |L difference| (tol 1e-5)", dmax, 0.0, 1e-6);
  check("dense vs stepped rows: max |dL/dt difference|", vmax, 0.0, 1e-5);
  check_true("dense output takes fewer steps", t1.steps < t2.steps);
  check("dense rows: L(5) vs Eulerian Chebyshev (tol 1e-5)", L_at(&t1, 5), REF_S1[0], 1e-5);
  check("dense rows: L(10) vs Eulerian Chebyshev (tol 1e-5)", L_at(&t1, 10), REF_S1[1], 1e-5);
  gp_stepper_traj_free(&t1);
  gp_stepper_traj_free(&t2);
}

/* The accurate scheme's result must not depend on where the output times cut
 * its steps: remeshing happens when the largest element reaches dx, located in
 * time (stepper.c, remesh_shorten).  imposed-threshold to t = 200 on one mesh
 * (dx = 0.125, no halving), rk8pd at tol 1e-7: one target against 1000 targets.
 * Before the remeshing was located the two differed by 2.9e-4; now ~1e-8. */
static void remesh_located(void) {
  const char *a[] = {"sigma_b=1", NULL};
  gp_model m = model(a);
  double L[2];
  long steps[2];
  for (int k = 0; k < 2; k++) {
    gp_stepper_opts o;
    gp_stepper_opts_init(&o);
    o.scheme = GP_SCHEME_ACCURATE;
    o.tol = 1e-7;
    o.dx = 0.125;
    o.t_end = 200;
    long cap;
    gp_stepper_nodes_needed(&m, &o, &cap);
    gp_stepper *s = gp_stepper_alloc((int)cap);
    gp_stepper_init(s, &m, &o);
    int nt = k ? 1000 : 1;
    for (int j = 1; j <= nt; j++)
      gp_stepper_advance(s, 200.0 * j / nt);
    gp_stepper_state st;
    gp_stepper_get(s, &st);
    L[k] = st.L;
    steps[k] = st.steps;
    gp_stepper_free(s);
  }
  printf("note: imposed-threshold L(200), dx 0.125: %ld steps %.12f, %ld steps %.12f\n", steps[0], L[0], steps[1],
         L[1]);
  check("accurate scheme: L(200) independent of the output times (one vs 1000 targets)", L[0], L[1], 1e-6);
}

static void t_ark(void) {
  remesh_located();
  ark_dense();
  const double *ae, *ai, *b, *bh;
  int S = gp_stepper_ark_tableau(&ae, &ai, &b, &bh);
  double c[16], worst = 0, worst_h = 0;
  for (int i = 0; i < S; i++) {
    double ce = 0, ci = 0;
    for (int j = 0; j < S; j++) {
      ce += ae[i * S + j];
      ci += ai[i * S + j];
    }
    c[i] = ce;
    worst = fmax(worst, fabs(ce - ci)); /* both tableaux share c */
  }
  const double *A[2] = {ae, ai};
  for (int w = 0; w < 2; w++) {
    const double *bb = w ? bh : b;
    double r = 0;
    double s1 = 0, s2 = 0, s3 = 0;
    for (int i = 0; i < S; i++) {
      s1 += bb[i];
      s2 += bb[i] * c[i];
      s3 += bb[i] * c[i] * c[i];
    }
    r = fmax(r, fmax(fabs(s1 - 1), fmax(fabs(s2 - 0.5), fabs(s3 - 1.0 / 3))));
    for (int p = 0; p < 2; p++) {
      double s = 0;
      for (int i = 0; i < S; i++)
        for (int j = 0; j < S; j++)
          s += bb[i] * A[p][i * S + j] * c[j];
      r = fmax(r, fabs(s - 1.0 / 6));
    }
    if (w == 0) { /* order 4, main weights only */
      double s4 = 0;
      for (int i = 0; i < S; i++)
        s4 += b[i] * c[i] * c[i] * c[i];
      r = fmax(r, fabs(s4 - 0.25));
      for (int p = 0; p < 2; p++) {
        double sa = 0, sb = 0;
        for (int i = 0; i < S; i++)
          for (int j = 0; j < S; j++) {
            sa += b[i] * c[i] * A[p][i * S + j] * c[j];
            sb += b[i] * A[p][i * S + j] * c[j] * c[j];
          }
        r = fmax(r, fmax(fabs(sa - 1.0 / 8), fabs(sb - 1.0 / 12)));
        for (int q = 0; q < 2; q++) {
          double sc = 0;
          for (int i = 0; i < S; i++)
            for (int j = 0; j < S; j++)
              for (int k = 0; k < S; k++)
                sc += b[i] * A[p][i * S + j] * A[q][j * S + k] * c[k];
          r = fmax(r, fabs(sc - 1.0 / 24));
        }
      }
      worst = fmax(worst, r);
    } else
      worst_h = r;
  }
  /* rationals of up to 14 digits rounded to double: a few eps */
  check("ARK4 tableau: largest residual of the order conditions 1-4 (b, shared c)", worst, 0.0, 1e-14);
  check("ARK4 tableau: largest residual of the order conditions 1-3 (embedded bh)", worst_h, 0.0, 1e-14);
  double bsum = 0;
  for (int i = 0; i < S; i++)
    bsum += fabs(b[i] - bh[i]);
  check_true("ARK4 tableau: the embedded weights differ from the main ones (an error estimate exists)", bsum > 1e-3);

  /* fixed steps on a fixed mesh: S1 (zeta = 2, kappa = 1, D = 0.1) to t = 2, no remeshing */
  const char *a[] = {"zeta=2", "kappa=1", NULL};
  gp_model m = model(a);
  const double dxs[2] = {0.5, 0.05};
  for (int g = 0; g < 2; g++) {
    long st, rm;
    double ref = ark_L(&m, dxs[g], 1.0, GP_INTEGRATOR_RK8PD, 0, 1e-10, &st, &rm);
    printf("note: dx = %g: rk8pd reference L(1) = %.15g (%ld steps, %ld remeshes)\n", dxs[g], ref, st, rm);
    check_true("fixed mesh (no remeshing) for the order study", rm == 0);
    double e[4];
    const double hs[4] = {0.2, 0.1, 0.05, 0.025};
    for (int k = 0; k < 4; k++) {
      double L = ark_L(&m, dxs[g], 1.0, GP_INTEGRATOR_ARK4, hs[k], 1.0, &st, &rm);
      e[k] = fabs(L - ref);
      printf("note: dx = %g, h = %g (h 4D/dx^2 = %.3g): |L(1) - rk8pd| = %.3g\n", dxs[g], hs[k],
             hs[k] * 4 * 0.1 / (dxs[g] * dxs[g] / 2.25), e[k]);
    }
    for (int k = 1; k < 4; k++) {
      char what[160];
      double p = log2(e[k - 1] / e[k]);
      if (g == 0) {
        /* not stiff (h 4D/dx^2 <= 0.72): the classical order; measured 3.998-4.020 */
        snprintf(what, sizeof what, "ARK4 order in time, not stiff, h %g -> %g (4)", hs[k - 1], hs[k]);
        check(what, p, 4.0, 0.1);
      } else {
        /* stiff (h 4D/dx^2 = 9..72): the ESDIRK's stage order 2 and the Dirichlet ends reduce it
         * (order reduction, Hairer & Wanner II, IV.15); measured 3.46-3.63, -> 4 as h 4D/dx^2 -> 0 */
        snprintf(what, sizeof what, "ARK4 order in time, stiff diffusion, h %g -> %g (between 3.3 and 4.2)", hs[k - 1],
                 hs[k]);
        check_true(what, p > 3.3 && p < 4.2);
        printf("note:   observed order %.3f\n", p);
      }
    }
    /* adaptive at tol = 1e-6 (per-step 1e-9): the global error in L stays below tol */
    double L = ark_L(&m, dxs[g], 1.0, GP_INTEGRATOR_ARK4, 0, 1e-6, &st, &rm);
    char what[160];
    snprintf(what, sizeof what, "ARK4 adaptive, tol 1e-6, dx = %g: L(1) vs rk8pd (%ld steps)", dxs[g], st);
    check(what, L, ref, 1e-6);
  }
}

/* The ARKODE integrator (SUNDIALS ARKStep, the same ARK4(3)6L[2]SA tableau)
 * against an independent integrator, rk8pd:
 * (1) on one fixed mesh to t = 1 (dx = 1: no remeshing), both at tol 1e-7
 *     (per-step absolute tolerance 1e-10 per component): the same
 *     semi-discrete system, so L(1) and dL/dt(1) agree to the time-integration
 *     error only; bound 1e-6 (tens of steps of local errors ~1e-10, arkode's
 *     in the RMS norm, so up to sqrt(nodes) larger per component);
 *     imposed one and two parts (explicit only), S1 with Dirichlet and
 *     Neumann density ends and with D = 0 (IMEX: the diffusion implicit by
 *     ARKODE's Newton iteration on our tridiagonal solve; D = 0 explicit only);
 * (2) whole accurate-scheme runs at tol 1e-3 to t = 10 with ARKODE's root
 *     finding at the remeshing and ARKStepResize: both meet tol against the
 *     exact L(t), so they agree to 2 tol at every row. */
static void t_arkode(void) {
  gp_model probe = model(DET);
  gp_stepper_opts o;
  gp_stepper_opts_init(&o);
  o.scheme = GP_SCHEME_ACCURATE;
  o.integrator = GP_INTEGRATOR_ARKODE;
  o.t_end = 1;
  gp_stepper *s = gp_stepper_alloc(1000);
  int st = gp_stepper_init(s, &probe, &o);
  if (st == GP_OK)
    st = gp_stepper_advance(s, 0.5);
  gp_stepper_free(s);
  if (st == GP_EINVAL && strstr(gp_last_error(), "without SUNDIALS")) {
    check_true("arkode unavailable in this build: refused with a message naming SUNDIALS", 1);
    return;
  }
  check_true("arkode runs (built with SUNDIALS ARKODE)", st == GP_OK);
  const char *two[] = {"E_l=1",     "E_r=1.25",  "eta_l=1.5", "gamma_l=1.5", "eta_r=1",
                       "gamma_r=1", "sigma_b=2", "L_l0=10",   "L_r0=20",     NULL};
  const char *two05[] = {"E_l=1",     "E_r=1.25",    "eta_l=1.5", "gamma_l=1.5", "eta_r=1",
                         "gamma_r=1", "sigma_b=0.5", "L_l0=10",   "L_r0=20",     NULL}; /* slow: no remeshing */
  const char *neu[] = {"zeta=2", "kappa=1", "rho_bc=neumann", NULL};
  const char *d0[] = {"zeta=2", "kappa=1", "D=0", NULL};
  const char *const *models[5] = {DET, two05, S1, neu, d0};
  const char *names[5] = {"imposed-determinate", "two-part", "S1", "S1 neumann", "S1 D = 0"};
  for (int k = 0; k < 5; k++) {
    gp_model m = model(models[k]);
    double L[2], V[2];
    long steps[2] = {0, 0}, rem[2] = {0, 0};
    for (int w = 0; w < 2; w++) {
      gp_stepper_opts_init(&o);
      o.scheme = GP_SCHEME_ACCURATE;
      o.integrator = w ? GP_INTEGRATOR_ARKODE : GP_INTEGRATOR_RK8PD;
      o.tol = 1e-7;
      o.dx = 1.0;
      o.t_end = 1;
      long cap;
      gp_stepper_nodes_needed(&m, &o, &cap);
      s = gp_stepper_alloc((int)cap);
      gp_stepper_state ss;
      ss.L = ss.dLdt = NAN;
      if (gp_stepper_init(s, &m, &o) || gp_stepper_advance(s, 1.0) || gp_stepper_get(s, &ss))
        printf("note: %s: %s\n", names[k], gp_last_error());
      L[w] = ss.L;
      V[w] = ss.dLdt;
      steps[w] = ss.steps;
      rem[w] = ss.remeshes;
      gp_stepper_free(s);
    }
    char what[200];
    snprintf(what, sizeof what, "%s fixed mesh L(1): arkode (%ld steps) vs rk8pd (%ld steps), no remeshing (%ld, %ld)",
             names[k], steps[1], steps[0], rem[1], rem[0]);
    check(what, L[1], L[0], 1e-6);
    check_true("  ... neither remeshed (a fixed semi-discrete system)", rem[0] == 0 && rem[1] == 0);
    snprintf(what, sizeof what, "%s fixed mesh dL/dt(1): arkode vs rk8pd", names[k]);
    check(what, V[1], V[0], 1e-6);
  }
  const char *const *runs[3] = {DET, two, S1};
  for (int k = 0; k < 3; k++) {
    gp_model m = model(runs[k]);
    gp_stepper_traj tr[2];
    for (int w = 0; w < 2; w++) {
      gp_stepper_opts_init(&o);
      o.scheme = GP_SCHEME_ACCURATE;
      o.integrator = w ? GP_INTEGRATOR_ARKODE : GP_INTEGRATOR_RK8PD;
      o.tol = 1e-3;
      o.t_end = 10;
      o.every = 0.5;
      run(&m, &o, &tr[w]);
    }
    double dmax = tr[0].n == tr[1].n && tr[0].n > 0 ? 0 : INFINITY;
    for (size_t i = 0; i < tr[0].n && i < tr[1].n; i++)
      dmax = fmax(dmax, fabs(tr[1].L[i] - tr[0].L[i]));
    char what[200];
    snprintf(what, sizeof what,
             "%s whole run tol 1e-3: max |L_arkode - L_rk8pd| over %zu rows (arkode: %ld remeshes, %d levels)",
             names[k], tr[1].n, tr[1].remeshes, tr[1].levels);
    check(what, dmax, 0.0, 2e-3);
    check_true("  ... arkode remeshed (root finding and ARKStepResize exercised)", tr[1].remeshes > 0);
    gp_stepper_traj_free(&tr[0]);
    gp_stepper_traj_free(&tr[1]);
  }
}

/* Adaptive meshes (--mesh adaptive): element sizes from a curvature indicator,
 * halved level by level like the uniform ones.  (1) Against the Chebyshev
 * references: the error is below tol, and the mesh-halving estimate L_err
 * bounds it at every reference time (a Richardson estimate is asymptotic, not a
 * bound: the check is that it is not optimistic here, where the reference is
 * known to 1e-9).  (2) Against uniform refinement at a 10x tighter tolerance
 * on a two-part scene and a large-eta one, where no Chebyshev reference exists:
 * the two differ by no more than the sum of their estimates.  (3) The adaptive
 * mesh uses fewer nodes than the uniform one at the same finest dx. */
static double err_at(const gp_stepper_traj *tr, double t) {
  for (size_t i = 0; i < tr->n; i++)
    if (fabs(tr->t[i] - t) < 1e-6)
      return tr->L_err[i];
  return NAN;
}
/* A mesh against uniform refinement (independent: another mesh, a 10x tighter tol, its own estimate):
 * `name` on mesh `mesh` (called `label`) at tol and the uniform mesh at tol/10, rows every T/4; at every
 * row the difference is within tol and within the sum of the two estimates.  The runs are left in tr[0]
 * (the mesh) and tr[1] (uniform) for the caller's own checks; the caller frees them. */
static void vs_uniform(const char *name, const char *const *par, double T, double tol, gp_mesh mesh, const char *label,
                       gp_stepper_traj tr[2]) {
  gp_model m = model(par);
  for (int k = 0; k < 2; k++) {
    gp_stepper_opts o;
    gp_stepper_opts_init(&o);
    o.scheme = GP_SCHEME_ACCURATE;
    o.mesh = k ? GP_MESH_UNIFORM : mesh;
    o.tol = k ? 0.1 * tol : tol;
    o.t_end = T;
    o.every = T / 4;
    char what[160];
    snprintf(what, sizeof what, "%s run completes", k ? "uniform" : label);
    check_true(what, run(&m, &o, &tr[k]) == GP_OK);
  }
  double dmax = 0, slack = INFINITY;
  for (size_t i = 0; i < tr[0].n && i < tr[1].n; i++) {
    double d = fabs(tr[0].L[i] - tr[1].L[i]);
    dmax = fmax(dmax, d);
    slack = fmin(slack, tr[0].L_err[i] + tr[1].L_err[i] - d);
    if (i > 0)
      printf("note: %s t = %g: %s %.10f (est %.3g), uniform %.10f (est %.3g), difference %.3g\n", name, tr[0].t[i],
             label, tr[0].L[i], tr[0].L_err[i], tr[1].L[i], tr[1].L_err[i], d);
  }
  char what[160];
  snprintf(what, sizeof what, "%s: %s (tol %g) within tol of uniform (tol %g)", name, label, tol, 0.1 * tol);
  check(what, dmax, 0.0, tol);
  snprintf(what, sizeof what, "%s: |%s - uniform| <= the sum of their estimates at every row", name, label);
  check_true(what, slack >= 0);
}

static void t_adaptive(void) {
  const double ts[3] = {5, 10, 20};
  struct {
    const char *name;
    const char *const *par;
    const double *ref;
    double tol;
  } cases[] = {{"imposed-determinate", DET, REF_DET, 1e-6}, {"S1", S1, REF_S1, 1e-5}};
  for (int c = 0; c < 2; c++) {
    gp_model m = model(cases[c].par);
    gp_stepper_opts o;
    gp_stepper_opts_init(&o);
    o.scheme = GP_SCHEME_ACCURATE;
    o.mesh = GP_MESH_ADAPTIVE;
    o.tol = cases[c].tol;
    o.t_end = 20;
    o.every = 5;
    gp_stepper_traj tr;
    check_true("adaptive run completes", run(&m, &o, &tr) == GP_OK);
    check_true("  ... and reports its meshes as adaptive", tr.mesh == GP_MESH_ADAPTIVE);
    for (int k = 0; k < 3; k++) {
      char what[160];
      double e = fabs(L_at(&tr, ts[k]) - cases[c].ref[k]), est = err_at(&tr, ts[k]);
      printf("note: %s adaptive t = %g: error %.3g, estimate %.3g, tol %.3g (%d levels, dx %.4g, %d nodes)\n",
             cases[c].name, ts[k], e, est, cases[c].tol, tr.levels, tr.dx_used, tr.nodes_final);
      snprintf(what, sizeof what, "%s adaptive (tol %g) L(%g) vs Eulerian Chebyshev", cases[c].name, cases[c].tol,
               ts[k]);
      check(what, L_at(&tr, ts[k]), cases[c].ref[k], cases[c].tol);
      /* the estimate is not optimistic; 1e-9: the reference's own accuracy */
      snprintf(what, sizeof what, "%s adaptive L(%g): the estimate bounds the error", cases[c].name, ts[k]);
      check_true(what, e <= est + 1e-9);
    }
    gp_stepper_traj_free(&tr);
  }
  /* against uniform refinement */
  static const char *const MOD[] = {"sigma_b=2", "E_l=1",     "E_r=1.25", "eta_l=1.5", "gamma_l=1.5",
                                    "eta_r=1",   "gamma_r=1", "L_l0=15",  "L_r0=15",   NULL};
  static const char *const ETA[] = {"sigma_b=3", "eta=4", NULL};
  struct {
    const char *name;
    const char *const *par;
    double T, tol;
  } uc[] = {{"two-part-moduli", MOD, 20, 3e-3}, {"sigma_b=3 eta=4", ETA, 40, 1e-3}};
  for (int c = 0; c < 2; c++) {
    gp_stepper_traj tr[2];
    vs_uniform(uc[c].name, uc[c].par, uc[c].T, uc[c].tol, GP_MESH_ADAPTIVE, "adaptive", tr);
    gp_stepper_traj_free(&tr[0]);
    gp_stepper_traj_free(&tr[1]);
  }
  /* fewer nodes at the same dx: one level each, imposed-threshold-like growth */
  {
    gp_model m = model(ETA);
    int nodes[2];
    for (int k = 0; k < 2; k++) {
      gp_stepper_opts o;
      gp_stepper_opts_init(&o);
      o.scheme = GP_SCHEME_ACCURATE;
      o.mesh = k ? GP_MESH_UNIFORM : GP_MESH_ADAPTIVE;
      o.tol = 1e-3;
      o.dx = 0.0625;
      o.t_end = 40;
      long cap;
      gp_stepper_nodes_needed(&m, &o, &cap);
      gp_stepper *s = gp_stepper_alloc((int)cap);
      gp_stepper_init(s, &m, &o);
      gp_stepper_advance(s, 40);
      gp_stepper_state st;
      gp_stepper_get(s, &st);
      nodes[k] = st.nodes;
      gp_stepper_free(s);
    }
    printf("note: sigma_b=3 eta=4 at t = 40, dx = 0.0625: %d nodes adaptive, %d uniform\n", nodes[0], nodes[1]);
    check_true("adaptive mesh: fewer nodes than the uniform one at the same dx", nodes[0] < nodes[1]);
  }
  /* refused where it is not implemented */
  {
    gp_model m = model(S1);
    gp_stepper_opts o;
    gp_stepper_opts_init(&o);
    o.scheme = GP_SCHEME_ACCURATE;
    o.mesh = GP_MESH_ADAPTIVE;
    o.integrator = GP_INTEGRATOR_RK8PD;
    o.t_end = 1;
    gp_stepper *s = gp_stepper_alloc(100);
    check_true("adaptive mesh with rk8pd refused (GP_EINVAL)", gp_stepper_init(s, &m, &o) == GP_EINVAL);
    o.scheme = GP_SCHEME_PAPER;
    o.integrator = GP_INTEGRATOR_AUTO;
    check_true("adaptive mesh with the paper scheme refused (GP_EINVAL)", gp_stepper_init(s, &m, &o) == GP_EINVAL);
    gp_stepper_free(s);
  }
}

/* Split meshes (--mesh split): elements longer than dx cut into pieces, those under dx/4 merged, no
 * step retaken.  (1) Against the Chebyshev references (imposed-determinate at tol 1e-6, S1 at 1e-5,
 * S1 with the density): the error is below tol and the mesh-halving estimate is not optimistic (the
 * reference is known to 1e-9).  (2) sigma_b=3 eta=4 to t = 40 against a uniform run at a 10x tighter
 * tol: within tol, and within the sum of the two estimates at every row.  (3) Without turnover and
 * with Neumann density ends the cell number is a conserved quantity: splits and merges keep it
 * (exact in exact arithmetic; bound 1e-11 relative, the rounding of ~1e4 content updates).  (4) The
 * split instant depends on where the steps end; the output times' cuts must move L by far less than
 * the spatial error the mesh halving has to see: imposed-threshold at dx = 0.125, one target against
 * 1000, below 1% of |L_0.125 - L_0.0625| (measured: 1.4e-6 against about 1e-3). */
static double split_one(const gp_model *m, double dx, double T, int targets) {
  gp_stepper_opts o;
  gp_stepper_opts_init(&o);
  o.scheme = GP_SCHEME_ACCURATE;
  o.mesh = GP_MESH_SPLIT;
  o.tol = 1e-7;
  o.dx = dx;
  o.t_end = T;
  long cap;
  gp_stepper_nodes_needed(m, &o, &cap);
  gp_stepper *s = gp_stepper_alloc((int)cap);
  gp_stepper_state st = {0};
  int e = gp_stepper_init(s, m, &o);
  for (int j = 1; j <= targets && !e; j++)
    e = gp_stepper_advance(s, T * j / targets);
  if (!e)
    e = gp_stepper_get(s, &st);
  gp_stepper_free(s);
  return e ? NAN : st.L;
}
/* The mesh's runs of imposed-determinate (tol 1e-6) and S1 (1e-5) to t = 20 against the Eulerian Chebyshev
 * references at t = 5, 10, 20: within tol, the estimate bounding the error (the reference to 1e-9). */
static void cheb_checks(gp_mesh mesh, const char *label, const char *word) {
  const double ts[3] = {5, 10, 20};
  struct {
    const char *name;
    const char *const *par;
    const double *ref;
    double tol;
  } cases[] = {{"imposed-determinate", DET, REF_DET, 1e-6}, {"S1", S1, REF_S1, 1e-5}};
  for (int c = 0; c < 2; c++) {
    gp_model m = model(cases[c].par);
    gp_stepper_opts o;
    gp_stepper_opts_init(&o);
    o.scheme = GP_SCHEME_ACCURATE;
    o.mesh = mesh;
    o.tol = cases[c].tol;
    o.t_end = 20;
    o.every = 5;
    gp_stepper_traj tr;
    char what[160];
    snprintf(what, sizeof what, "%s run completes", label);
    check_true(what, run(&m, &o, &tr) == GP_OK);
    snprintf(what, sizeof what, "  ... and reports its meshes as %s", word);
    check_true(what, tr.mesh == mesh);
    for (int k = 0; k < 3; k++) {
      double e = fabs(L_at(&tr, ts[k]) - cases[c].ref[k]), est = err_at(&tr, ts[k]);
      printf("note: %s %s t = %g: error %.3g, estimate %.3g, tol %.3g (%d levels, dx %.4g, %d nodes)\n", cases[c].name,
             word, ts[k], e, est, cases[c].tol, tr.levels, tr.dx_used, tr.nodes_final);
      snprintf(what, sizeof what, "%s %s (tol %g) L(%g) vs Eulerian Chebyshev", cases[c].name, word, cases[c].tol,
               ts[k]);
      check(what, L_at(&tr, ts[k]), cases[c].ref[k], cases[c].tol);
      snprintf(what, sizeof what, "%s %s L(%g): the estimate bounds the error", cases[c].name, word, ts[k]);
      check_true(what, e <= est + 1e-9);
    }
    gp_stepper_traj_free(&tr);
  }
}

static void t_split(void) {
  cheb_checks(GP_MESH_SPLIT, "split", "split");
  {
    static const char *const ETA[] = {"sigma_b=3", "eta=4", NULL};
    gp_stepper_traj tr[2];
    vs_uniform("sigma_b=3 eta=4", ETA, 40, 1e-3, GP_MESH_SPLIT, "split", tr);
    printf("note: sigma_b=3 eta=4 split: %ld steps, %ld retaken; uniform at 10x tighter tol: %ld steps, %ld retaken\n",
           tr[0].steps, tr[0].retaken, tr[1].steps, tr[1].retaken);
    check_true("split meshes retake no step", tr[0].retaken == 0);
    gp_stepper_traj_free(&tr[0]);
    gp_stepper_traj_free(&tr[1]);
  }
  {
    static const char *const CONS[] = {"zeta=2", "kappa=0", "rho_bc=neumann", NULL};
    gp_model m = model(CONS);
    gp_stepper_opts o;
    gp_stepper_opts_init(&o);
    o.scheme = GP_SCHEME_ACCURATE;
    o.mesh = GP_MESH_SPLIT;
    o.tol = 1e-4;
    o.dx = 0.05;
    o.t_end = 20;
    long cap;
    gp_stepper_nodes_needed(&m, &o, &cap);
    gp_stepper *s = gp_stepper_alloc((int)cap);
    gp_stepper_state a, b;
    int e = gp_stepper_init(s, &m, &o);
    if (!e)
      e = gp_stepper_get(s, &a);
    if (!e)
      e = gp_stepper_advance(s, 20);
    if (!e)
      e = gp_stepper_get(s, &b);
    check_true("split run without turnover completes", !e);
    printf("note: no turnover, Neumann ends: cells %.15g -> %.15g, %ld mesh changes, %d -> %d nodes\n", a.cells,
           b.cells, b.remeshes, a.nodes, b.nodes);
    check_true("  ... and changed its mesh", b.remeshes > 0);
    check("split mesh: cell number conserved (relative)", b.cells / a.cells, 1.0, 1e-11);
    gp_stepper_free(s);
  }
  {
    gp_model m = model(THR);
    double L1 = split_one(&m, 0.125, 200, 1), L1000 = split_one(&m, 0.125, 200, 1000);
    double Lf = split_one(&m, 0.0625, 200, 1);
    printf("note: imposed-threshold split L(200): dx 0.125 one target %.12f, 1000 targets %.12f; dx 0.0625 %.12f\n", L1,
           L1000, Lf);
    check_true("split: L(200) independent of the output times to 1% of the level difference",
               fabs(L1 - L1000) < 1e-2 * fabs(L1 - Lf));
  }
  {
    gp_model m = model(S1);
    gp_stepper_opts o;
    gp_stepper_opts_init(&o);
    o.scheme = GP_SCHEME_ACCURATE;
    o.mesh = GP_MESH_SPLIT;
    o.integrator = GP_INTEGRATOR_RK8PD;
    o.t_end = 1;
    gp_stepper *s = gp_stepper_alloc(100);
    check_true("split mesh with rk8pd refused (GP_EINVAL)", gp_stepper_init(s, &m, &o) == GP_EINVAL);
    gp_stepper_free(s);
  }
}

/* Meshes fine at the ends (--mesh ends): elements of dx within 2 ell of the ends (and the interface),
 * graded to 16 dx inside.  (1) Against the Chebyshev references (imposed-determinate at tol 1e-6, S1 at
 * 1e-5): the error is below tol and the estimate is not optimistic (the reference is known to 1e-9).
 * (2) Against uniform refinement at a 10x tighter tol on S2, a two-part scene and a large-eta one:
 * within tol, and within the sum of the two estimates at every row.  (3) The premise, on S2 at one
 * level: L(20) on the ends mesh is within 5% of a uniform level difference of the uniform mesh's L at
 * the same dx (the interior's coarse elements are not what L's error comes from), with fewer than
 * half the nodes.  (4) Refused where it is not implemented. */
static void t_ends(void) {
  cheb_checks(GP_MESH_ENDS, "ends-mesh", "ends");
  static const char *const S2P[] = {"zeta=10", "kappa=1", NULL};
  static const char *const MOD[] = {"sigma_b=2", "E_l=1",     "E_r=1.25", "eta_l=1.5", "gamma_l=1.5",
                                    "eta_r=1",   "gamma_r=1", "L_l0=15",  "L_r0=15",   NULL};
  static const char *const ETA[] = {"sigma_b=3", "eta=4", NULL};
  struct {
    const char *name;
    const char *const *par;
    double T, tol;
  } uc[] = {{"S2", S2P, 10, 1e-2}, {"two-part-moduli", MOD, 20, 3e-3}, {"sigma_b=3 eta=4", ETA, 40, 1e-3}};
  for (int c = 0; c < 3; c++) {
    gp_stepper_traj tr[2];
    vs_uniform(uc[c].name, uc[c].par, uc[c].T, uc[c].tol, GP_MESH_ENDS, "ends", tr);
    gp_stepper_traj_free(&tr[0]);
    gp_stepper_traj_free(&tr[1]);
  }
  /* the premise: S2 at one level, L(20) at dx = 0.03125 on both meshes and uniform at 0.0625 */
  {
    gp_model m = model(S2P);
    double L[3];
    int nodes[3];
    const double dxs[3] = {0.03125, 0.03125, 0.0625};
    for (int k = 0; k < 3; k++) {
      gp_stepper_opts o;
      gp_stepper_opts_init(&o);
      o.scheme = GP_SCHEME_ACCURATE;
      o.mesh = k ? GP_MESH_UNIFORM : GP_MESH_ENDS;
      o.tol = 1e-3;
      o.dx = dxs[k];
      o.t_end = 20;
      long cap;
      gp_stepper_nodes_needed(&m, &o, &cap);
      gp_stepper *s = gp_stepper_alloc((int)cap);
      gp_stepper_state st = {0};
      int ok =
          gp_stepper_init(s, &m, &o) == GP_OK && gp_stepper_advance(s, 20) == GP_OK && gp_stepper_get(s, &st) == GP_OK;
      check_true("S2 one level completes", ok);
      L[k] = st.L;
      nodes[k] = st.nodes;
      gp_stepper_free(s);
    }
    printf("note: S2 L(20) at dx = 0.03125: ends %.10f (%d nodes), uniform %.10f (%d nodes); uniform at 0.0625 "
           "%.10f\n",
           L[0], nodes[0], L[1], nodes[1], L[2]);
    check_true("S2 at dx = 0.03125: |L_ends - L_uniform| <= 5% of the uniform level difference",
               fabs(L[0] - L[1]) <= 0.05 * fabs(L[1] - L[2]));
    check_true("S2 at dx = 0.03125: the ends mesh has fewer than half the uniform mesh's nodes",
               2 * nodes[0] < nodes[1]);
  }
  {
    gp_model m = model(S1);
    gp_stepper_opts o;
    gp_stepper_opts_init(&o);
    o.scheme = GP_SCHEME_ACCURATE;
    o.mesh = GP_MESH_ENDS;
    o.integrator = GP_INTEGRATOR_RK8PD;
    o.t_end = 1;
    gp_stepper *s = gp_stepper_alloc(100);
    check_true("ends mesh with rk8pd refused (GP_EINVAL)", gp_stepper_init(s, &m, &o) == GP_EINVAL);
    o.scheme = GP_SCHEME_PAPER;
    o.integrator = GP_INTEGRATOR_AUTO;
    check_true("ends mesh with the paper scheme refused (GP_EINVAL)", gp_stepper_init(s, &m, &o) == GP_EINVAL);
    gp_stepper_free(s);
  }
}

/* The time integration's error in the estimate (issue 15): with D = 1, S2's level differences converge
 * at order 2 and the level skip takes the spatial error far below tol; what is left is the time
 * integration's error, which both levels share and their difference cannot see (before the time-error
 * term: error 1.4e-4 against an estimate of 6.6e-5 at tol 1e-3 and t = 20; at t = 10, the time used here
 * to keep the uniform reference's cost down, 8.7e-5 against 3.6e-5 + 1.2e-5, the reference's).  Against uniform refinement at a 10x
 * tighter tol (independent: another mesh, another tolerance, its own estimate), at every row the
 * difference is within the two estimates' sum, and within tol; the same for S2 with D = 4 and for
 * sigma_b=3 eta=4 (t = 100).  The time-error term itself is reported (time_err, finite, positive,
 * and part of L_err).  The reference scenes against the Chebyshev references are group ends. */
static void t_timeerr(void) {
  static const char *const S2D1[] = {"zeta=10", "kappa=1", "D=1", NULL};
  static const char *const S2D4[] = {"zeta=10", "kappa=1", "D=4", NULL};
  static const char *const ETA[] = {"sigma_b=3", "eta=4", NULL};
  struct {
    const char *name;
    const char *const *par;
    double T, tol;
  } uc[] = {{"S2 D=1", S2D1, 10, 1e-3}, {"S2 D=4", S2D4, 10, 1e-3}, {"sigma_b=3 eta=4", ETA, 100, 1e-3}};
  for (int c = 0; c < 3; c++) {
    gp_stepper_traj tr[2];
    vs_uniform(uc[c].name, uc[c].par, uc[c].T, uc[c].tol, GP_MESH_AUTO, "default", tr);
    printf("note: %s: time-error terms %.3g (default), %.3g (uniform reference)\n", uc[c].name, tr[0].time_err,
           tr[1].time_err);
    char what[160];
    snprintf(what, sizeof what, "%s: a time-error term is reported and is part of L_err", uc[c].name);
    check_true(what, isfinite(tr[0].time_err) && tr[0].time_err > 0 && tr[0].L_err[tr[0].n - 1] >= tr[0].time_err);
    gp_stepper_traj_free(&tr[0]);
    gp_stepper_traj_free(&tr[1]);
  }
}

/* The time-error term bounds the time error of the rows returned (run.c: the last level is run again at a
 * 10x looser time tolerance and |L(10 atol) - L(atol)| is the estimate, a bound when the time error goes
 * as atol^q with q >= 0.3).  Independent reference: the same mesh (the last level's dx and mesh kind)
 * integrated at a 100x tighter time tolerance, its steps ending at every output time (no Hermite
 * interpolation, which is part of the returned rows' time error); the spatial error is the same in both
 * and cancels.  At every row the difference is at most the reported time_err.  The reference's own time
 * error (below 1/100^0.3 = 1/4 of the returned rows' under the same assumption, 1/100 under tolerance
 * proportionality) is the only slack, and it is in the difference, not added to the bound. */
static void t_timebound(void) {
  static const char *const S2D1[] = {"zeta=10", "kappa=1", "D=1", NULL};
  static const char *const S2[] = {"zeta=10", "kappa=1", NULL};
  static const char *const ETA[] = {"sigma_b=3", "eta=4", NULL};
  struct {
    const char *name;
    const char *const *par;
    double T, tol;
  } uc[] = {{"S2 D=1", S2D1, 10, 1e-3}, {"S2", S2, 20, 1e-3}, {"sigma_b=3 eta=4", ETA, 100, 1e-3}};
  for (int c = 0; c < 3; c++) {
    gp_model m = model(uc[c].par);
    gp_stepper_traj tr;
    gp_stepper_opts o;
    gp_stepper_opts_init(&o);
    o.scheme = GP_SCHEME_ACCURATE;
    o.tol = uc[c].tol;
    o.t_end = uc[c].T;
    o.every = uc[c].T / 8;
    check_true("default run completes", run(&m, &o, &tr) == GP_OK);
    gp_stepper_opts r = o;
    r.dx = tr.dx_used;
    r.mesh = tr.mesh;
    gp_stepper_test_opts to;
    gp_stepper_test_opts_init(&to);
    to.atol_scale = 0.01;
    long cap;
    int st = gp_stepper_nodes_needed(&m, &r, &cap);
    gp_stepper *s = st ? NULL : gp_stepper_alloc((int)cap);
    st = s ? gp_stepper_init_test(s, &m, &r, &to) : GP_ENOMEM;
    double dmax = 0;
    int ok = !st && tr.n == 9 && isfinite(tr.time_err) && tr.time_err > 0;
    for (size_t i = 1; ok && i < tr.n; i++) {
      gp_stepper_state ss;
      ok = gp_stepper_advance(s, tr.t[i]) == GP_OK && gp_stepper_get(s, &ss) == GP_OK;
      if (!ok)
        printf("note: reference failed: %s\n", gp_last_error());
      double d = ok ? fabs(ss.L - tr.L[i]) : NAN;
      if (ok)
        printf("note: %s t = %g: returned %.10f, reference (atol/100) %.10f, difference %.3g\n", uc[c].name, tr.t[i],
               tr.L[i], ss.L, d);
      dmax = fmax(dmax, d);
    }
    gp_stepper_free(s);
    char what[200];
    snprintf(what, sizeof what, "%s (dx %.3g): the reference at 100x tighter time tolerance runs", uc[c].name,
             tr.dx_used);
    check_true(what, ok);
    printf("note: %s: time error against the reference %.3g, time_err %.3g, L_err %.3g\n", uc[c].name, dmax,
           tr.time_err, tr.L_err[tr.n - 1]);
    snprintf(what, sizeof what, "%s: the time error of the rows is within the reported time_err", uc[c].name);
    check_true(what, ok && dmax <= tr.time_err);
    gp_stepper_traj_free(&tr);
  }
}

/* The Richardson estimate on ends meshes (run.c, ends_order; issue 15): once two successive triples of
 * levels show P1's order (and every row with a large difference has it too), the spatial estimate is the
 * largest level difference over 2^p - 1, at every row, instead of the difference itself.  It must still
 * bound the error.  Independent references: uniform meshes at a 10x-100x tighter tol (another mesh,
 * another ladder, their own estimates, which are the slack: |L - ref| <= L_err + ref's L_err at every row,
 * a row of 1000 per run).  The cases: S3 to t = 40 at tol 8.4e-5 (bench_stepper_scenes.py's tol_g, the
 * paper scheme's error / 10: where the estimate lets the ladder stop at dx = 0.0078 instead of 0.0039),
 * imposed-determinate to t = 300 at its tol_g 3.7e-6, and imposed-indeterminate to t = 100 at tol
 * 5.5e-4 from dx = 0.125 (so that dx = 0.0156 is reached by plain halvings, with both orders seen there),
 * where its largest difference (t = 100) and its largest error (t = 20, the row's own order 1.4) are
 * apart: the Richardson estimate from the largest differences' order 2.2 alone was 2.84e-4 against an
 * error of 2.89e-4 at dx = 0.0156; with the rows' orders it is 5.2e-4 (tol 5.5e-4); and sigma_b=3
 * eta=4 to t = 100 at tol 1e-3 (issue 15's large-eta case: estimate 2.6e-4, error 2.4e-4, the closest
 * of these; the level difference's estimate was 1.9e-4 at dx = 0.0039, the Richardson one stops at
 * 0.0078).  With the estimate from the levels' orders alone (no rows' orders, no spread) this group
 * fails on imposed-indeterminate; with plain Richardson (p = 2) group ends fails too.  Also: the
 * estimate is the Richardson one where it is expected (S3 and imposed-determinate: est_div > 1) and the
 * level difference on the adaptive mesh (est_div = 1). */
static void t_richardson(void) {
  static const char *const S3P[] = {"zeta=2", "kappa=0.1", NULL};
  static const char *const ETA[] = {"sigma_b=3", "eta=4", NULL};
  struct {
    const char *name;
    const char *const *par;
    double T, tol, ref_tol, dx0;
    int richardson;
  } cs[] = {{"S3", S3P, 40, 8.4e-5, 1e-6, NAN, 1},
            {"imposed-determinate", DET, 300, 3.7e-6, 3e-8, NAN, 1},
            {"imposed-indeterminate", IND, 100, 5.5e-4, 3e-6, 0.125, 1},
            {"sigma_b=3 eta=4", ETA, 100, 1e-3, 1e-5, NAN, 1}};
  for (int c = 0; c < 4; c++) {
    gp_model m = model(cs[c].par);
    gp_stepper_traj tr[2];
    for (int k = 0; k < 2; k++) {
      gp_stepper_opts o;
      gp_stepper_opts_init(&o);
      o.scheme = GP_SCHEME_ACCURATE;
      o.mesh = k ? GP_MESH_UNIFORM : GP_MESH_ENDS;
      o.tol = k ? cs[c].ref_tol : cs[c].tol;
      o.t_end = cs[c].T;
      if (!k)
        o.dx = cs[c].dx0;
      char what[160];
      snprintf(what, sizeof what, "%s: %s run (tol %g) completes", cs[c].name, k ? "uniform" : "ends", o.tol);
      check_true(what, run(&m, &o, &tr[k]) == GP_OK);
    }
    double worst = 0, emax = 0;
    size_t wi = 0;
    int same = tr[0].n == tr[1].n;
    for (size_t i = 1; same && i < tr[0].n; i++) {
      double e = fabs(tr[0].L[i] - tr[1].L[i]), r = (e - tr[1].L_err[i]) / tr[0].L_err[i];
      emax = fmax(emax, e);
      if (r > worst) {
        worst = r;
        wi = i;
      }
    }
    printf("note: %s ends at tol %g: dx %.4g, %d nodes, %d levels, est_div %.3g, estimate %.3g (time %.3g); "
           "largest error %.3g; worst row t = %g: (error - reference estimate)/estimate %.3f\n",
           cs[c].name, cs[c].tol, tr[0].dx_used, tr[0].nodes_final, tr[0].levels, tr[0].est_div,
           tr[0].L_err[tr[0].n - 1], tr[0].time_err, emax, tr[0].t[wi], worst);
    char what[200];
    snprintf(what, sizeof what, "%s: the same rows as the reference", cs[c].name);
    check_true(what, same && tr[0].n > 100);
    snprintf(what, sizeof what, "%s: |L - uniform| <= L_err + uniform's L_err at every row", cs[c].name);
    check_true(what, same && worst <= 1.0);
    snprintf(what, sizeof what, "%s: L(%g) within tol of the uniform reference", cs[c].name, cs[c].T);
    check(what, tr[0].L[tr[0].n - 1], tr[1].L[tr[1].n - 1], cs[c].tol);
    if (cs[c].richardson) {
      snprintf(what, sizeof what, "%s: the estimate is the Richardson one (est_div > 1)", cs[c].name);
      check_true(what, tr[0].est_div > 1.0);
    }
    gp_stepper_traj_free(&tr[0]);
    gp_stepper_traj_free(&tr[1]);
  }
  {
    gp_model m = model(S1);
    gp_stepper_opts o;
    gp_stepper_opts_init(&o);
    o.scheme = GP_SCHEME_ACCURATE;
    o.mesh = GP_MESH_ADAPTIVE;
    o.tol = 1e-4;
    o.t_end = 20;
    gp_stepper_traj tr;
    check_true("S1 adaptive run completes", run(&m, &o, &tr) == GP_OK);
    check_true("adaptive mesh: the estimate is the level difference itself (est_div = 1)", tr.est_div == 1.0);
    gp_stepper_traj_free(&tr);
  }
}

int main(int argc, char **argv) {
  static const struct {
    const char *name;
    void (*fn)(void);
  } groups[] = {{"reference", t_reference},  {"relaxation", t_relaxation},
                {"growth", t_growth},        {"two_part", t_two_part},
                {"mixed", t_mixed},          {"active", t_active},
                {"order", t_order},          {"properties", t_properties},
                {"stability", t_stability},  {"moduli", t_moduli},
                {"paths", t_paths},          {"ark", t_ark},
                {"arkode", t_arkode},        {"adaptive", t_adaptive},
                {"split", t_split},          {"ends", t_ends},
                {"timeerr", t_timeerr},      {"timebound", t_timebound},
                {"richardson", t_richardson}};
  int ran = 0;
  for (size_t g = 0; g < sizeof groups / sizeof groups[0]; g++)
    if (argc < 2 || strcmp(argv[1], groups[g].name) == 0) {
      printf("== %s\n", groups[g].name);
      groups[g].fn();
      ran++;
    }
  if (!ran) {
    printf("unknown group %s\n", argc > 1 ? argv[1] : "");
    return 2;
  }
  printf("%s: %d failure(s)\n", fails ? "FAIL" : "PASS", fails);
  return fails ? 1 : 0;
}
