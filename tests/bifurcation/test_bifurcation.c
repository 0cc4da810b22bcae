/*
 * test_bifurcation.c - the semi-discrete model, Hopf points, Lyapunov
 * coefficients and periodic orbits against independent references:
 * the 2x2 closed form of the active model (rho_bc = rho0), the exact neumann
 * dispersion relation (gp_spectrum_exact), the Hopf normal form (l1 = 2a/w),
 * the Brusselator (l1 from Guckenheimer-Holmes' planar formula,
 * tests/bifurcation/brusselator_l1.py), finite differences of F, and long
 * runs of the same ODE with the transient discarded.
 *
 * Usage: test_bifurcation CASE (one ctest per case).
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "growphase/gp_bifurcation.h"
#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"

#include "bif_check.h"

static void set(gp_params *p, const char *name, double v) {
  if (gp_params_set_value(p, gp_param_lookup(name), v)) {
    printf("FAIL: set %s = %g: %s\n", name, v, gp_last_error());
    exit(1);
  }
}

static gp_bif_tissue *tissue(gp_params *p, int N, const char *param) {
  gp_bif_tissue *t = NULL;
  int st = gp_bif_tissue_alloc(p, N, param ? gp_param_lookup(param) : -1, &t);
  if (st) {
    printf("FAIL: tissue N = %d: %s\n", N, gp_last_error());
    exit(1);
  }
  return t;
}

/* the closed-form kappa at which mode n's 2x2 trace vanishes (rho_bc = rho0):
 * trace = -P/G - rho0 k Q/(lambda G) - kappa - D k^2/lambda^2 = 0; det = P kD/G > 0 there,
 * so the crossing is a Hopf point with omega^2 = det */
static double kappa_mode(const gp_model *m, int n, double *omega) {
  double lam = m->part[0].E / (m->part[0].E - m->s), k = n * 3.14159265358979323846 / m->L0;
  double G = m->part[0].gamma * lam + m->part[0].eta * k * k / lam, P = m->part[0].E * k * k / (lam * lam);
  double Q = m->zeta * m->df0 * k;
  double kap = -P / G - m->rho0 * k * Q / (lam * G) - m->D * k * k / (lam * lam);
  if (omega)
    *omega = sqrt(P * (kap + m->D * k * k / (lam * lam)) / G);
  return kap;
}

/* every closed-form eigenvalue of modes 1..nmodes is matched by one of the discrete spectrum */
static double match_closed_form(gp_params *p, int N, int nmodes) {
  gp_bif_tissue *t = tissue(p, N, NULL);
  gp_bif_ode ode;
  gp_bif_tissue_ode(t, &ode);
  int n = ode.n;
  double *re = malloc((size_t)n * 8), *im = malloc((size_t)n * 8), worst = 0;
  int st = gp_bif_steady_eigs(&ode, re, im);
  if (st) {
    printf("FAIL: eigs: %s\n", gp_last_error());
    exit(1);
  }
  for (int k = 1; k <= nmodes; k++) {
    double r[2], i2[2];
    gp_spectrum_active_mode(gp_bif_tissue_model(t), k, r, i2);
    for (int a = 0; a < 2; a++) {
      double best = INFINITY;
      for (int j = 0; j < n; j++)
        best = fmin(best, hypot(re[j] - r[a], im[j] - i2[a]));
      worst = fmax(worst, best / hypot(r[a], i2[a]));
    }
  }
  free(re);
  free(im);
  gp_bif_tissue_free(t);
  return worst;
}

static int case_model(void) {
  gp_params p;
  gp_params_init(&p);
  set(&p, "zeta", 2);
  set(&p, "kappa", 0.1);
  /* steady state: F(y*) is the rounding of E(1 - 1/lambda*) - zeta f(rho0) and of D applied to
   * lambda* X (|D| ~ N^2/L0): 1e-12 at N = 48 is 100x the measured 7e-15 */
  gp_bif_tissue *t = tissue(&p, 48, NULL);
  gp_bif_ode ode;
  gp_bif_tissue_ode(t, &ode);
  double *y = malloc((size_t)ode.n * 8), *f = malloc((size_t)ode.n * 8), mx = 0;
  ode.steady(ode.ctx, y);
  check_st("F(y*)", ode.rhs(ode.ctx, y, f, 0, NULL, NULL));
  for (int i = 0; i < ode.n; i++)
    mx = fmax(mx, fabs(f[i]));
  check("|F(y*)|_inf (x = lambda* X, rho = rho0)", mx, 0, 1e-12);
  check("L* = lambda* L0 (observable)", ode.observe(ode.ctx, y, NULL), 20, 1e-14);
  free(y);
  free(f);
  gp_bif_tissue_free(t);
  /* spectrum against the 2x2 closed form, modes 1..10 (the smooth eigenfunctions cos, sin
   * converge spectrally: measured 1e-13 at N = 48; tolerance 1e-10) */
  check("S3: Chebyshev N = 48 vs 2x2 closed form, modes 1..10", match_closed_form(&p, 48, 10), 0, 1e-10);
  set(&p, "kappa", 1);
  check("S1: Chebyshev N = 48 vs 2x2 closed form, modes 1..10", match_closed_form(&p, 48, 10), 0, 1e-10);
  gp_params q;
  gp_params_init(&q);
  set(&q, "zeta", 3);
  set(&q, "kappa", 0.3);
  set(&q, "L0", 7);
  set(&q, "D", 0.05);
  set(&q, "eta", 1.7);
  set(&q, "gamma", 0.6);
  check("zeta 3, kappa 0.3, L0 7, D 0.05, eta 1.7, gamma 0.6: N = 48 vs closed form, modes 1..8",
        match_closed_form(&q, 48, 8), 0, 1e-10);
  /* convergence in the mesh: spectral (geometric) on modes 1..7 of S3 */
  set(&p, "kappa", 0.1);
  double e16 = match_closed_form(&p, 16, 7), e24 = match_closed_form(&p, 24, 7), e32 = match_closed_form(&p, 32, 7);
  printf("S3 modes 1..7: max rel err N = 16: %.2e, 24: %.2e, 32: %.2e\n", e16, e24, e32);
  check_true("spectral convergence: err(24) < err(16)/100 and err(32) < err(24)/100 (or at rounding)",
             e24 < e16 / 100 && (e32 < e24 / 100 || e32 < 1e-13));
  return 0;
}

static int case_neumann(void) {
  gp_params p;
  gp_params_init(&p);
  set(&p, "zeta", 2);
  set(&p, "kappa", 0.1);
  gp_params_set(&p, "rho_bc", "neumann");
  gp_model m;
  gp_params q = p;
  gp_model_from_params(&q, &m, 1, 0);
  gp_spectrum_eig ex[6];
  int cnt = 0;
  check_st("exact neumann dispersion relation", gp_spectrum_exact(&m, 6, ex, &cnt));
  gp_bif_tissue *t = tissue(&p, 48, NULL);
  gp_bif_ode ode;
  gp_bif_tissue_ode(t, &ode);
  double *re = malloc((size_t)ode.n * 8), *im = malloc((size_t)ode.n * 8);
  check_st("eigs", gp_bif_steady_eigs(&ode, re, im));
  /* the exact solver agrees with the converged poly Galerkin to a few 1e-12; the Chebyshev
   * collocation's end rows (rho_X = 0 eliminated) converge spectrally: tolerance 1e-9 */
  for (int k = 0; k < 6; k++) {
    char w[80];
    snprintf(w, sizeof w, "neumann eigenvalue %d (both sorted least stable first): re", k + 1);
    check(w, re[k], ex[k].re, 1e-9);
    snprintf(w, sizeof w, "neumann eigenvalue %d: im", k + 1);
    check(w, im[k], ex[k].im, 1e-9);
  }
  free(re);
  free(im);
  gp_bif_tissue_free(t);
  return 0;
}

static int case_jacobian(void) {
  /* the forward-mode Jacobian against central differences of F at a state far from the steady
   * one; h = 1e-5: truncation h^2 |F'''| ~ 1e-10, rounding eps |F|/h ~ 1e-11; tolerance 1e-7 */
  for (int bc = 0; bc < 2; bc++) {
    gp_params p;
    gp_params_init(&p);
    set(&p, "zeta", 2);
    set(&p, "kappa", 0.1);
    if (bc)
      gp_params_set(&p, "rho_bc", "neumann");
    gp_bif_tissue *t = tissue(&p, 24, NULL);
    gp_bif_ode ode;
    gp_bif_tissue_ode(t, &ode);
    int n = ode.n;
    double *y = malloc((size_t)n * 8), *v = malloc((size_t)n * 8), *Jv = malloc((size_t)n * 8),
           *yp = malloc((size_t)n * 8), *fp = malloc((size_t)n * 8), *fm = malloc((size_t)n * 8);
    ode.steady(ode.ctx, y);
    const double *X = gp_bif_tissue_nodes(t);
    for (int j = 1; j <= 24; j++)
      y[j - 1] += 0.3 * sin(3.1 * X[j] / 10) + 0.1 * X[j] / 10;
    for (int j = 1; j < 24; j++)
      y[24 + j - 1] += 0.2 * sin(2 * 3.14159265358979 * X[j] / 10);
    for (int i = 0; i < n; i++)
      v[i] = cos(0.7 * i + 0.2);
    check_st("J v", ode.rhs(ode.ctx, y, NULL, 1, v, Jv));
    double h = 1e-5, err = 0, nrm = 0;
    for (int i = 0; i < n; i++)
      yp[i] = y[i] + h * v[i];
    ode.rhs(ode.ctx, yp, fp, 0, NULL, NULL);
    for (int i = 0; i < n; i++)
      yp[i] = y[i] - h * v[i];
    ode.rhs(ode.ctx, yp, fm, 0, NULL, NULL);
    for (int i = 0; i < n; i++) {
      err = fmax(err, fabs(Jv[i] - (fp[i] - fm[i]) / (2 * h)));
      nrm = fmax(nrm, fabs(Jv[i]));
    }
    check(bc ? "neumann: J v vs central difference (rel. to |J v|)" : "rho0: J v vs central difference", err / nrm, 0,
          1e-7);
    free(y);
    free(v);
    free(Jv);
    free(yp);
    free(fp);
    free(fm);
    gp_bif_tissue_free(t);
  }
  return 0;
}

static int case_normal_form(void) {
  /* x' = mu x - w y + (a x - b y) r^2, y' = w x + mu y + (b x + a y) r^2: Hopf at mu = 0,
   * omega = w, l1 = 2a/w with <q, q> = 1 (the derivation is in gp_bifurcation.h's reference
   * and brusselator_l1.py).  F is cubic, so J is quadratic and the central differences for B
   * and C are exact up to rounding (eps/h^2 ~ 6e-9 for C): tolerance 1e-7 */
  double as[2] = {-0.7, 0.4};
  for (int k = 0; k < 2; k++) {
    gp_bif_normal_form s = {0, 1.3, as[k], 0.3};
    gp_bif_ode ode;
    gp_bif_normal_form_ode(&s, &ode);
    gp_bif_hopf h;
    check_st("locate", gp_bif_hopf_locate(&ode, -0.5, 0.4, 1e-13, &h));
    check("normal form: mu_c", h.param, 0, 1e-12);
    check("normal form: omega", h.omega, 1.3, 1e-12);
    check("normal form: d re mu/d mu", h.dmu, 1, 1e-9);
    check(k ? "normal form (subcritical a = 0.4): l1 = 2a/w" : "normal form (supercritical a = -0.7): l1 = 2a/w", h.l1,
          2 * as[k] / 1.3, 1e-7);
    check_true("l1 error estimate below 1e-7 |l1|", h.l1_err < 1e-7 * fabs(h.l1));
    gp_bif_hopf_clear(&h);
  }
  return 0;
}

static int case_brusselator(void) {
  /* l1 = -(A^2 + 2)/(2 A (2 A^2 + 1)) (brusselator_l1.py: Guckenheimer-Holmes' planar formula in
   * rotation coordinates, converted to <q, q> = 1): -1/2 at A = 1, -1/6 at A = 2.  F is cubic:
   * the differences are exact up to rounding; tolerance 1e-7 */
  double As[2] = {1, 2};
  for (int k = 0; k < 2; k++) {
    double A = As[k];
    gp_bif_brusselator s = {A, 1.5};
    gp_bif_ode ode;
    gp_bif_brusselator_ode(&s, &ode);
    gp_bif_hopf h;
    check_st("locate", gp_bif_hopf_locate(&ode, 0.5 + A * A, 1.7 + A * A, 1e-13, &h));
    check("Brusselator: B_c = 1 + A^2", h.param, 1 + A * A, 1e-12);
    check("Brusselator: omega = A", h.omega, A, 1e-10);
    check("Brusselator: l1", h.l1, -(A * A + 2) / (2 * A * (2 * A * A + 1)), 1e-7);
    gp_bif_hopf_clear(&h);
  }
  return 0;
}

static int case_lyapunov_s3(void) {
  /* S3's family: zeta = 2, rho_bc = rho0, kappa varied.  The Hopf point of the first unstable
   * mode against the closed form (max over n of the trace root; 1e-10), and l1 converged in the
   * mesh: N = 48 vs 64 (measured 1.0e-6 relative; goal 1e-4) */
  gp_params p;
  gp_params_init(&p);
  set(&p, "zeta", 2);
  set(&p, "kappa", 0.1);
  gp_model m;
  gp_params q = p;
  gp_model_from_params(&q, &m, 1, 0);
  double kc = -INFINITY, om = 0;
  int nc = 0;
  for (int n = 1; n <= 40; n++) {
    double o, k = kappa_mode(&m, n, &o);
    if (k > kc) {
      kc = k;
      om = o;
      nc = n;
    }
  }
  double l1[2];
  int Ns[2] = {48, 64};
  for (int i = 0; i < 2; i++) {
    gp_bif_tissue *t = tissue(&p, Ns[i], "kappa");
    gp_bif_ode ode;
    gp_bif_tissue_ode(t, &ode);
    gp_bif_hopf h;
    check_st("locate", gp_bif_hopf_locate(&ode, 0.1, 1.0, 1e-13, &h));
    check("kappa_c vs the closed form (1e-10 absolute)", h.param, kc, 1e-10 / kc);
    check("omega vs sqrt(det) of the closed form", h.omega, om, 1e-10);
    check("d re mu/d kappa = -1/2 (the trace falls by 1)", h.dmu, -0.5, 1e-6);
    check_true("mode index = the closed form's", gp_bif_tissue_mode_index(t, h.qre, h.qim) == nc);
    check_true("finite-difference error of l1 below 1e-6 |l1|", h.l1_err < 1e-6 * fabs(h.l1));
    printf("N = %d: kappa_c = %.16g (closed form %.16g, mode %d), l1 = %.10g +- %.1e\n", Ns[i], h.param, kc, nc, h.l1,
           h.l1_err);
    l1[i] = h.l1;
    gp_bif_hopf_clear(&h);
    gp_bif_tissue_free(t);
  }
  check("l1 mesh-converged: N = 48 vs 64", l1[0], l1[1], 1e-4);
  check_true("supercritical (l1 < 0)", l1[1] < 0);
  return 0;
}

static int case_orbit_brusselator(void) {
  /* Brusselator A = 1 near and away from onset: the shot orbit against a long run of the same
   * ODE (transient 4000 discarded: the deviation decays like exp(-2 mu t), mu = (B - B_c)/2,
   * e^-40 by then at B = 2.01).
   * Period and amplitude to 1e-7 (crossing times and extremes interpolated on 0.01 samples);
   * the trivial multiplier to 1e-8 (integration tolerance 1e-11) */
  gp_bif_brusselator s = {1, 1.5};
  gp_bif_ode ode;
  gp_bif_brusselator_ode(&s, &ode);
  gp_bif_hopf h;
  check_st("locate", gp_bif_hopf_locate(&ode, 1.5, 2.7, 1e-13, &h));
  double dev[2], Bs[2] = {2.01, 2.04};
  for (int k = 0; k < 2; k++) {
    double y[2], T;
    check_st("guess", gp_bif_orbit_guess_hopf(&ode, &h, Bs[k], y, &T));
    gp_bif_orbit o;
    check_st("shoot", gp_bif_orbit_shoot(&ode, y, T, 1e-11, &o));
    double per, mn, mx, mean;
    int nc;
    check_st("long run", gp_bif_long_run(&ode, y, 4000, 200, 1e-11, &per, &mn, &mx, &mean, &nc));
    check("Brusselator orbit: period vs long run", o.period, per, 1e-7);
    check("Brusselator orbit: x amplitude vs long run", o.L_max - o.L_min, mx - mn, 1e-7);
    check("Brusselator orbit: trivial multiplier |m - 1|", o.trivial_dist, 0, 1e-8);
    check_true("Brusselator orbit stable (supercritical)", o.stable == 1);
    double amp = 0.5 * (o.L_max - o.L_min), law = h.L_coef * sqrt(Bs[k] - h.param);
    dev[k] = fabs(amp / law - 1);
    printf("B = %g: amplitude %.10g, square-root law %.10g, deviation %.2e\n", Bs[k], amp, law, dev[k]);
    gp_bif_orbit_clear(&o);
  }
  /* the square-root law holds to O(B - B_c): the deviation falls at least 2x from 0.04 to 0.01 */
  check_true("square-root law: deviation shrinks toward onset", dev[0] < dev[1] / 2 && dev[0] < 0.05);
  gp_bif_hopf_clear(&h);
  return 0;
}

static int case_orbit_tissue(void) {
  /* S3's family at N = 32, kappa = kappa_c - 0.005: shooting from the Hopf guess vs a long run
   * of the same ODE from the same guess (3000 discarded: the slowest multiplier 0.934 per period
   * leaves 1e-4 of the initial 2e-3 deviation, 3e-7 absolute on an amplitude 0.25).
   * Period to 1e-7, amplitude to 1e-5, trivial multiplier to 1e-8 */
  gp_params p;
  gp_params_init(&p);
  set(&p, "zeta", 2);
  set(&p, "kappa", 0.1);
  gp_bif_tissue *t = tissue(&p, 32, "kappa");
  gp_bif_ode ode;
  gp_bif_tissue_ode(t, &ode);
  gp_bif_hopf h;
  check_st("locate", gp_bif_hopf_locate(&ode, 0.1, 1.0, 1e-13, &h));
  double kap = h.param - 0.005, T;
  double *y = malloc((size_t)ode.n * 8);
  check_st("guess", gp_bif_orbit_guess_hopf(&ode, &h, kap, y, &T));
  gp_bif_orbit o;
  check_st("shoot", gp_bif_orbit_shoot(&ode, y, T, 1e-10, &o));
  double per, mn, mx, mean;
  int nc;
  check_st("guess", gp_bif_orbit_guess_hopf(&ode, &h, kap, y, &T));
  check_st("long run", gp_bif_long_run(&ode, y, 3000, 20 * T, 1e-10, &per, &mn, &mx, &mean, &nc));
  check("tissue orbit: period vs long run", o.period, per, 1e-7);
  check("tissue orbit: L amplitude vs long run", o.L_max - o.L_min, mx - mn, 1e-5);
  check("tissue orbit: L_mean vs long run", o.L_mean, mean, 1e-6);
  check("tissue orbit: trivial multiplier |m - 1|", o.trivial_dist, 0, 1e-8);
  check_true("tissue orbit stable", o.stable == 1);
  printf("kappa = %.10g: period %.12g, L %.10g .. %.10g, amplitude %.8g, square-root law %.8g\n", kap, o.period,
         o.L_min, o.L_max, 0.5 * (o.L_max - o.L_min), h.L_coef * sqrt(0.005));
  free(y);
  gp_bif_orbit_clear(&o);
  gp_bif_hopf_clear(&h);
  gp_bif_tissue_free(t);
  return 0;
}

static double kappa_c_closed(double zeta, int *mode) {
  gp_params p;
  gp_params_init(&p);
  set(&p, "zeta", zeta);
  gp_model m;
  gp_model_from_params(&p, &m, 1, 0);
  double kc = -INFINITY;
  for (int n = 1; n <= 60; n++) {
    double k = kappa_mode(&m, n, NULL);
    if (k > kc) {
      kc = k;
      *mode = n;
    }
  }
  return kc;
}

static double kappa_n_closed(double zeta, int n) {
  gp_params p;
  gp_params_init(&p);
  set(&p, "zeta", zeta);
  gp_model m;
  gp_model_from_params(&p, &m, 1, 0);
  return kappa_mode(&m, n, NULL);
}

static int case_boundary(void) {
  /* the boundary kappa_c(zeta) against the closed form max_n kappa_n (the 2x2 trace root per
   * mode, rho_bc = rho0) within 1e-10 absolute, the mode index, and the double-Hopf points
   * (kappa_n = kappa_{n+1}, by bisection on the closed form to 1e-14) within 1e-8 in zeta
   * (the events are bisected to 1e-9 relative) */
  gp_params p;
  gp_params_init(&p);
  set(&p, "zeta", 2);
  double vals[5] = {1.8, 1.9, 2.0, 2.1, 2.2};
  gp_bif_boundary_result r;
  check_st("boundary",
           gp_bif_boundary(&p, 48, gp_param_lookup("zeta"), vals, 5, gp_param_lookup("kappa"), 10, 1e-3, 1e-12, &r));
  check_true("five points", r.n == 5);
  for (int i = 0; i < r.n; i++) {
    int mode = 0;
    double kc = kappa_c_closed(vals[i], &mode);
    char w[96];
    snprintf(w, sizeof w, "zeta = %g: kappa_c vs closed form (abs 1e-10)", vals[i]);
    check(w, r.points[i].along, kc, 1e-10 / kc);
    snprintf(w, sizeof w, "zeta = %g: mode %d = closed form's %d", vals[i], r.points[i].mode, mode);
    check_true(w, r.points[i].mode == mode);
    check_true("supercritical (l1 < 0, beyond its error)", r.points[i].l1 < -10 * r.points[i].l1_err);
  }
  int ndh = 0;
  for (int i = 0; i < r.nevents; i++) {
    const gp_bif_boundary_event *e = &r.ev[i];
    if (strcmp(e->type, "double_hopf"))
      continue;
    ndh++;
    int n = e->mode_a;
    double a = 1.6, b = 2.4;
    /* kappa_n - kappa_{n+1} changes sign at the switch */
    double ga = kappa_n_closed(a, n) - kappa_n_closed(a, n + 1);
    for (int it = 0; it < 200 && b - a > 1e-14; it++) {
      double mid = 0.5 * (a + b), gm = kappa_n_closed(mid, n) - kappa_n_closed(mid, n + 1);
      if ((gm > 0) == (ga > 0)) {
        a = mid;
        ga = gm;
      } else {
        b = mid;
      }
    }
    char w[96];
    snprintf(w, sizeof w, "double Hopf %d -> %d: zeta vs closed form", n, e->mode_b);
    check(w, e->value, 0.5 * (a + b), 1e-8);
    check_true("the critical mode steps by one", e->mode_b == n + 1);
  }
  check_true("double Hopf points 6 -> 7, 7 -> 8, 8 -> 9 found (zeta 1.8 .. 2.2)", ndh >= 3);
  gp_bif_boundary_free(&r);
  return 0;
}

static int case_boundary_l1(void) {
  /* l1 on the boundary from the meshes that grow with the mode (criticality.c's N1 = max(48, 4n + 8),
   * N1 + 16): at zeta = 2.25 (mode 9) with the boundary on mesh N = 32, against l1 located directly
   * (gp_bif_hopf_locate, its own Brent and Kuznetsov path) on N = 96, the l1 of S3's family being
   * converged there to ~5e-7 relative (README: N >= 56 agree to 5e-7 at mode 7).  Tolerance: the stated
   * l1_err plus 1e-6 |l1| for the reference's own mesh error. */
  gp_params p;
  gp_params_init(&p);
  set(&p, "zeta", 2.25);
  double vals[1] = {2.25};
  gp_bif_boundary_result r;
  check_st("boundary at zeta = 2.25, N = 32",
           gp_bif_boundary(&p, 32, gp_param_lookup("zeta"), vals, 1, gp_param_lookup("kappa"), 10, 1e-3, 1e-12, &r));
  if (r.n != 1)
    return 0;
  const gp_bif_boundary_point *q = &r.points[0];
  gp_bif_tissue *t = tissue(&p, 96, "kappa");
  gp_bif_ode ode;
  gp_bif_tissue_ode(t, &ode);
  gp_bif_hopf h;
  memset(&h, 0, sizeof h);
  check_st("reference Hopf point on N = 96",
           gp_bif_hopf_locate(&ode, q->along * (1 - 1e-3), q->along * (1 + 1e-3), 1e-13, &h));
  printf("mode %d, meshes %d, %d: l1 = %.10g +- %.2e (mesh difference %.2e); on N = 32: %.10g; N = 96: %.10g\n",
         q->mode, q->N1, q->N2, q->l1, q->l1_err, q->l1_mesh_diff, q->l1_N, h.l1);
  check_true("mode 9, meshes 48 and 64", q->mode == 9 && q->N1 == 48 && q->N2 == 64);
  check_true("l1 within its stated error of the N = 96 value",
             fabs(q->l1 - h.l1) <= q->l1_err + 1e-6 * fabs(h.l1) && q->l1_err < 1e-2 * fabs(h.l1));
  gp_bif_hopf_clear(&h);
  gp_bif_tissue_free(t);
  gp_bif_boundary_free(&r);
  return 0;
}

static int case_bad_input(void) {
  gp_params p;
  gp_params_init(&p);
  gp_bif_tissue *t = NULL;
  set(&p, "sigma_b", 0.5);
  check_true("imposed stress refused (EINVAL)", gp_bif_tissue_alloc(&p, 32, -1, &t) == GP_EINVAL && !t);
  gp_params_init(&p);
  set(&p, "zeta", 2);
  gp_params_set(&p, "rho_bc", "zero");
  check_true("rho_bc = zero refused (EDOM)", gp_bif_tissue_alloc(&p, 32, -1, &t) == GP_EDOM && !t);
  gp_params_init(&p);
  set(&p, "zeta", 2);
  check_true("N = 4 refused (EINVAL)", gp_bif_tissue_alloc(&p, 4, -1, &t) == GP_EINVAL && !t);
  set(&p, "zeta", 10); /* s = 2.5 > E: no steady state */
  check_true("zeta = 10 (s > E) refused (EDOM)", gp_bif_tissue_alloc(&p, 32, -1, &t) == GP_EDOM && !t);
  gp_bif_normal_form s = {0, 1, -1, 0};
  gp_bif_ode ode;
  gp_bif_normal_form_ode(&s, &ode);
  gp_bif_hopf h;
  check_true("no sign change: ENOCONV", gp_bif_hopf_locate(&ode, 0.1, 0.2, 1e-12, &h) == GP_ENOCONV);
  return 0;
}

static int case_integrator_bdf(void) {
  /* The stiff integrator (CVODE BDF with the exact Jacobian) against the explicit rk8pd on the
   * same orbit (S3's family at N = 32, kappa = kappa_c - 0.005, shot from the same Hopf guess):
   * both at tolerance 1e-10, whose global errors over a period are ~1e-9 relative (BDF's local
   * error control is looser in practice than rk8pd's: 2e-9 measured on the period); tolerance
   * 2e-8 relative on the period and L extremes.  The trivial multiplier within 1e-7 of 1
   * for both (the monodromy at tolerance 1e-10). */
  gp_params p;
  gp_params_init(&p);
  set(&p, "zeta", 2);
  set(&p, "kappa", 0.1);
  gp_bif_tissue *t = tissue(&p, 32, "kappa");
  gp_bif_ode ode;
  gp_bif_tissue_ode(t, &ode);
  gp_bif_hopf h;
  check_st("locate", gp_bif_hopf_locate(&ode, 0.1, 1.0, 1e-13, &h));
  double kap = h.param - 0.005, T;
  double *y = malloc((size_t)ode.n * 8);
  gp_bif_orbit ob, ok;
  check_st("guess", gp_bif_orbit_guess_hopf(&ode, &h, kap, y, &T));
  check_st("shoot bdf", gp_bif_orbit_shoot_with(GP_BIF_BDF, &ode, y, T, 1e-10, &ob));
  check_st("guess", gp_bif_orbit_guess_hopf(&ode, &h, kap, y, &T));
  check_st("shoot rk8pd", gp_bif_orbit_shoot_with(GP_BIF_RK8PD, &ode, y, T, 1e-10, &ok));
  check("bdf vs rk8pd: period", ob.period, ok.period, 2e-8);
  check("bdf vs rk8pd: L_min", ob.L_min, ok.L_min, 2e-8);
  check("bdf vs rk8pd: L_max", ob.L_max, ok.L_max, 2e-8);
  check("bdf vs rk8pd: L_mean", ob.L_mean, ok.L_mean, 2e-8);
  check("bdf vs rk8pd: largest other |m|", ob.max_nontrivial, ok.max_nontrivial, 1e-6);
  check("bdf: trivial multiplier |m - 1|", ob.trivial_dist, 0, 1e-7);
  check("rk8pd: trivial multiplier |m - 1|", ok.trivial_dist, 0, 1e-7);
  /* one period of the state alone and with the variational equation: the same end state */
  double *y1 = malloc((size_t)ode.n * 8), *y2 = malloc((size_t)ode.n * 8), *Phi = malloc((size_t)ode.n * ode.n * 8);
  memcpy(y1, ob.y0, (size_t)ode.n * 8);
  memcpy(y2, ob.y0, (size_t)ode.n * 8);
  check_st("bdf state", gp_bif_integrate_with(GP_BIF_BDF, &ode, y1, ob.period, 1e-10, NULL, NULL, NULL, NULL));
  check_st("bdf state + variational",
           gp_bif_integrate_with(GP_BIF_BDF, &ode, y2, ob.period, 1e-10, Phi, NULL, NULL, NULL));
  check("bdf: L after a period, with and without the variational equation", y2[31], y1[31], 1e-8);
  free(y1);
  free(y2);
  free(Phi);
  free(y);
  gp_bif_orbit_clear(&ob);
  gp_bif_orbit_clear(&ok);
  gp_bif_hopf_clear(&h);
  gp_bif_tissue_free(t);
  return 0;
}

/* Bautin normal form in polar form r' = r (b1 + b2 r^2 - r^4), theta' = w + c r^2, written in
 * x, y (rho = r^2); parameter b1.  Orbits r^2 = (b2 +- sqrt(b2^2 + 4 b1))/2, a fold of cycles at
 * b1 = -b2^2/4 (r^2 = b2/2), period 2 pi/(w + c r^2), the nontrivial multiplier
 * exp(T d/dr[r (b1 + b2 r^2 - r^4)]) = exp(2 r^2 (b2 - 2 r^2) T). */
typedef struct bautin {
  double b1, b2, w, c;
} bautin;
static int bautin_rhs(void *ctx, const double *u, double *f, int m, const double *V, double *JV) {
  const bautin *s = ctx;
  double x = u[0], y = u[1], rho = x * x + y * y, g = s->b1 + s->b2 * rho - rho * rho, wt = s->w + s->c * rho;
  if (f) {
    f[0] = g * x - wt * y;
    f[1] = wt * x + g * y;
  }
  if (m > 0) {
    double gr = s->b2 - 2 * rho; /* dg/drho */
    double gx = 2 * x * gr, gy = 2 * y * gr, wx = 2 * s->c * x, wy = 2 * s->c * y;
    double a = g + x * gx - y * wx, b = x * gy - wt - y * wy, c = wt + x * wx + y * gx, d = x * wy + g + y * gy;
    for (int k = 0; k < m; k++) {
      JV[2 * k] = a * V[2 * k] + b * V[2 * k + 1];
      JV[2 * k + 1] = c * V[2 * k] + d * V[2 * k + 1];
    }
  }
  return GP_OK;
}
static int bautin_set(void *ctx, double v) {
  ((bautin *)ctx)->b1 = v;
  return GP_OK;
}
static int bautin_steady(void *ctx, double *u) {
  (void)ctx;
  u[0] = u[1] = 0;
  return GP_OK;
}
static double bautin_obs(void *ctx, const double *u, double *g) {
  (void)ctx;
  if (g) {
    g[0] = 1;
    g[1] = 0;
  }
  return u[0];
}

static int case_fold_bautin(void) {
  /* Pseudo-arclength continuation from the (subcritical) Hopf point at b1 = 0 through the fold of
   * cycles at b1 = -b2^2/4 = -0.04 and back, on the exact Bautin branch.  Tolerances: the fold to
   * 1e-6 relative (regula falsi on dp/ds to |dp/ds| < 1e-6: p(s) is quadratic there, so the error
   * is ~1e-10; the central difference dphi/dp adds ~1e-6 to dp/ds), the amplitude there to 1e-5 (r^2 is
 * a square root of p_f - p at a fold: 1e-10 in p gives 1e-5 in r^2); every point's amplitude r
   * (max - min of x over 2, sampled on 2048 points with parabolic refinement: O(h^3) ~ 1e-9) to
   * 1e-7, the period to 1e-8 (integration tolerance 1e-11), the nontrivial multiplier to 1e-6
   * (monodromy at tolerance 1e-8), the trivial one within 1e-6 of 1; the inner branch unstable,
   * the outer stable; near onset the square-root law within 10% (its O(b1) correction). */
  bautin s = {0.02, 0.4, 1.0, 0.5};
  gp_bif_ode ode = {2, &s, bautin_rhs, bautin_set, bautin_steady, NULL, bautin_obs};
  gp_bif_hopf h;
  memset(&h, 0, sizeof h);
  check_st("locate the Hopf point", gp_bif_hopf_locate(&ode, -0.1, 0.05, 1e-13, &h));
  check("Hopf point b1", h.param, 0, 1e-10);
  check_true("subcritical (l1 > 0)", h.l1 > 0);
  gp_bif_branch b;
  int st = gp_bif_orbit_continue(GP_BIF_AUTO, &ode, &h, -0.1, 0.05, 30, 1e-11, &b);
  check_st("continue", st);
  if (st)
    return 0;
  int nfold = 0, bad_amp = 0, bad_T = 0, bad_m = 0, bad_stab = 0, bad_triv = 0, outer = 0;
  double e_amp = 0, e_T = 0, e_m = 0;
  for (int i = 0; i < b.n; i++) {
    const gp_bif_branch_point *pt = &b.pts[i];
    double b1 = pt->param, disc = sqrt(s.b2 * s.b2 + 4 * b1), r = pt->amplitude;
    double r2a = 0.5 * (s.b2 - disc), r2b = 0.5 * (s.b2 + disc);
    double r2 = (r2a > 0 && fabs(r * r - r2a) < fabs(r * r - r2b)) ? r2a : r2b;
    int is_outer = r2 == r2b;
    outer += is_outer;
    double Tex = 2 * M_PI / (s.w + s.c * r2), mex = exp(2 * r2 * (s.b2 - 2 * r2) * Tex);
    /* the nontrivial multiplier: the one not nearest 1 */
    double m = pt->orbit.trivial_index == 0 ? pt->orbit.mre[1] : pt->orbit.mre[0];
    double ea = fabs(r - sqrt(r2)) / sqrt(r2), et = fabs(pt->orbit.period - Tex) / Tex, em = fabs(m - mex) / mex;
    e_amp = fmax(e_amp, ea);
    e_T = fmax(e_T, et);
    e_m = fmax(e_m, em);
    bad_amp += !(ea <= 1e-7);
    bad_T += !(et <= 1e-8);
    bad_m += !(em <= 1e-6);
    bad_triv += !(pt->orbit.trivial_dist <= 1e-6);
    bad_stab += pt->orbit.stable != (is_outer ? 1 : 0);
    printf("b1 = %+.10f r = %.10f (exact %.10f) T = %.10f (exact %.10f) m = %.8g (exact %.8g) stable %d dp/ds %+.3f it "
           "%d ds %.3g\n",
           b1, r, sqrt(r2), pt->orbit.period, Tex, m, mex, pt->orbit.stable, pt->tangent_param, pt->orbit.newton_iters,
           pt->ds);
  }
  for (int k = 0; k < b.nevents; k++) {
    printf("event %s at b1 = %.12g (bracket %.2e), amplitude %.10g\n", b.ev[k].type, b.ev[k].param, b.ev[k].bracket,
           b.ev[k].amplitude);
    if (!strcmp(b.ev[k].type, "fold")) {
      nfold++;
      check("fold of cycles at b1 = -b2^2/4", b.ev[k].param, -s.b2 * s.b2 / 4, 1e-6);
      check("fold amplitude r = sqrt(b2/2)", b.ev[k].amplitude, sqrt(s.b2 / 2), 1e-5);
      check_true("fold: unstable before, stable after", b.ev[k].stable_before == 0 && b.ev[k].stable_after == 1);
    }
  }
  printf("end: %s; max errors: amplitude %.2e, period %.2e, multiplier %.2e\n", b.end, e_amp, e_T, e_m);
  check_true("one fold", nfold == 1);
  check_true("the branch reaches the outer (stable) orbits", outer >= 3);
  check_true("amplitudes within 1e-7 of the exact branch", bad_amp == 0);
  check_true("periods within 1e-8 of 2 pi/(w + c r^2)", bad_T == 0);
  check_true("nontrivial multipliers within 1e-6 of exp(2 r^2 (b2 - 2 r^2) T)", bad_m == 0);
  check_true("trivial multiplier within 1e-6 of 1 at every point", bad_triv == 0);
  check_true("stability: inner branch unstable, outer stable", bad_stab == 0);
  check("square-root law at the first point (ratio)", b.pts[0].amplitude / b.pts[0].sqrt_law, 1, 0.1);
  check_true("the branch ends by leaving the range", strstr(b.end, "left the range") != NULL);
  gp_bif_branch_free(&b);
  gp_bif_hopf_clear(&h);
  return 0;
}

/* Two 4-D systems with an exact orbit branch born at a supercritical Hopf point at p = 0 in the
 * (x, y) plane: x' = (p - r^2) x - w y, y' = w x + (p - r^2) y (r^2 = x^2 + y^2; the orbit r^2 = p,
 * period T = 2 pi/w, radial multiplier exp(-2 p T)), with a transverse plane (a, b) that is a = b = 0
 * on the orbit.
 * Moebius (period doubling): (a, b)' = s (a, b) + c [[x, y], [y, -x]] (a, b) + (w/2) J (a, b)
 *   - (a^2 + b^2)(a, b), J the quarter turn.  On the orbit c [[x, y], [y, -x]] = c r Q(theta), Q the
 *   reflection R(theta/2) diag(1, -1) R(-theta/2), so in the frame u = R(-theta/2)(a, b), which turns by
 *   half a turn per revolution (the (w/2) J term cancels its rotation), u' = diag(s + c r, s - c r) u:
 *   multipliers -exp(T (s +- c sqrt p)) (the half turn gives the sign).  With s = -1, c = 1: a
 *   multiplier through -1 exactly at p = 1 (r = 1).  Smooth in Cartesian form (no theta/2 in it).
 * Torus: the complex transverse coordinate z = a + i b, z' = (s + r^2 + i (w0 + w)) z - |z|^2 z, the
 *   frame turning with the orbit (i w z): multipliers exp(T (s + p)) exp(+-i 2 pi w0/w); with s = -0.5
 *   the pair crosses the unit circle exactly at p = 0.5 at angle 2 pi w0/w. */
typedef struct twist {
  double p, w, s, c, w0;
  int torus;
} twist;
static int twist_rhs(void *ctx, const double *u, double *f, int m, const double *V, double *JV) {
  const twist *t = ctx;
  double x = u[0], y = u[1], a = u[2], b = u[3], r2 = x * x + y * y, q = a * a + b * b, g = t->p - r2;
  double J[16];
  /* rows x, y */
  J[0] = g - 2 * x * x, J[1] = -2 * x * y - t->w, J[2] = 0, J[3] = 0;
  J[4] = t->w - 2 * x * y, J[5] = g - 2 * y * y, J[6] = 0, J[7] = 0;
  if (!t->torus) {
    if (f) {
      f[2] = t->s * a + t->c * (x * a + y * b) - 0.5 * t->w * b - q * a;
      f[3] = t->s * b + t->c * (y * a - x * b) + 0.5 * t->w * a - q * b;
    }
    J[8] = t->c * a, J[9] = t->c * b, J[10] = t->s + t->c * x - q - 2 * a * a,
    J[11] = t->c * y - 0.5 * t->w - 2 * a * b;
    J[12] = -t->c * b, J[13] = t->c * a, J[14] = t->c * y + 0.5 * t->w - 2 * a * b,
    J[15] = t->s - t->c * x - q - 2 * b * b;
  } else {
    double sg = t->s + r2 - q, om = t->w0 + t->w;
    if (f) {
      f[2] = sg * a - om * b;
      f[3] = om * a + sg * b;
    }
    J[8] = 2 * x * a, J[9] = 2 * y * a, J[10] = sg - 2 * a * a, J[11] = -om - 2 * a * b;
    J[12] = 2 * x * b, J[13] = 2 * y * b, J[14] = om - 2 * a * b, J[15] = sg - 2 * b * b;
  }
  if (f) {
    f[0] = g * x - t->w * y;
    f[1] = t->w * x + g * y;
  }
  for (int k = 0; k < m; k++)
    for (int i = 0; i < 4; i++) {
      double sum = 0;
      for (int j = 0; j < 4; j++)
        sum += J[4 * i + j] * V[4 * k + j];
      JV[4 * k + i] = sum;
    }
  return GP_OK;
}
static int twist_set(void *ctx, double v) {
  ((twist *)ctx)->p = v;
  return GP_OK;
}
static int twist_steady(void *ctx, double *u) {
  (void)ctx;
  u[0] = u[1] = u[2] = u[3] = 0;
  return GP_OK;
}

/* the Jacobian against central differences of F (h = 1e-6: truncation ~1e-12, rounding ~1e-10) */
static void twist_check_jacobian(twist *t, const char *what) {
  double u[4] = {0.7, -0.4, 0.3, 0.2}, Jv[4], V[16] = {0}, fp[4], fm[4], worst = 0;
  for (int j = 0; j < 4; j++)
    V[5 * j] = 1;
  double J[16];
  twist_rhs(t, u, NULL, 4, V, J);
  for (int j = 0; j < 4; j++) {
    double up[4], um[4];
    memcpy(up, u, sizeof up);
    memcpy(um, u, sizeof um);
    up[j] += 1e-6;
    um[j] -= 1e-6;
    twist_rhs(t, up, fp, 0, NULL, NULL);
    twist_rhs(t, um, fm, 0, NULL, NULL);
    for (int i = 0; i < 4; i++) {
      Jv[i] = (fp[i] - fm[i]) / 2e-6;
      worst = fmax(worst, fabs(Jv[i] - J[4 * j + i]));
    }
  }
  char msg[96];
  snprintf(msg, sizeof msg, "%s: Jacobian against central differences (max error %.1e)", what, worst);
  check_true(msg, worst < 1e-8);
}

/* the branch from the Hopf point at p = 0 over [-0.2, to] with count steps: exactly one event of `type`
 * at p_exact with multiplier angle `angle`; every point's period 2 pi/w, amplitude sqrt(p) and
 * crossing multiplier against the exact ones */
static void twist_branch(twist *t, double to, int count, const char *type, double p_exact, double angle) {
  gp_bif_ode ode = {4, t, twist_rhs, twist_set, twist_steady, NULL, NULL};
  twist_check_jacobian(t, type);
  gp_bif_hopf h;
  memset(&h, 0, sizeof h);
  check_st("locate the Hopf point", gp_bif_hopf_locate(&ode, -0.2, 0.1, 1e-13, &h));
  check("Hopf point p = 0", h.param, 0, 1e-10);
  gp_bif_branch b;
  int st = gp_bif_orbit_continue(GP_BIF_AUTO, &ode, &h, -0.2, to, count, 1e-11, &b);
  check_st("continue", st);
  if (st)
    return;
  double e_amp = 0, e_T = 0, e_m = 0, T = 2 * M_PI / t->w;
  int bad_stab = 0;
  for (int i = 0; i < b.n; i++) {
    const gp_bif_branch_point *pt = &b.pts[i];
    const gp_bif_orbit *o = &pt->orbit;
    double p = pt->param, mod = t->torus ? exp(T * (t->s + p)) : exp(T * (t->s + t->c * sqrt(p)));
    /* the multiplier of the transverse mode that crosses: nearest mod in modulus among the nontrivial ones */
    double best = INFINITY;
    for (int k = 0; k < o->nmult; k++)
      if (k != o->trivial_index)
        best = fmin(best, fabs(hypot(o->mre[k], o->mim[k]) - mod) / mod);
    e_amp = fmax(e_amp, fabs(pt->amplitude - sqrt(p)) / sqrt(p));
    e_T = fmax(e_T, fabs(o->period - T) / T);
    e_m = fmax(e_m, best);
    bad_stab += o->stable != (p < p_exact ? 1 : 0) && fabs(p - p_exact) > 1e-3;
    printf("p = %.10f amplitude %.10f period %.12f |m|max %.10f stable %d\n", p, pt->amplitude, o->period,
           o->max_nontrivial, o->stable);
  }
  int nev = 0, nother = 0;
  for (int k = 0; k < b.nevents; k++) {
    const gp_bif_branch_event *e = &b.ev[k];
    printf("event %s at p = %.15g (bracket %.2e), period %.12g, amplitude %.12g, m = %.12g %+.12gi (|m| - 1 = "
           "%.2e), angle %.12g\n",
           e->type, e->param, e->bracket, e->period, e->amplitude, e->mult_re, e->mult_im,
           hypot(e->mult_re, e->mult_im) - 1, e->angle);
    if (!strcmp(e->type, type)) {
      nev++;
      /* the location: the multiplier is good to ~1e-8 (monodromy at tol 1e-8; the Bautin test finds
       * 1.1e-8), d|m|/dp = T c/(2 sqrt p) = pi (Moebius) or T = 2 pi (torus), so p to ~1e-8: 1e-7 allowed */
      check("event parameter", e->param, p_exact, 1e-7);
      check_true("event bracket reported and below 1e-6", e->bracket >= 0 && e->bracket < 1e-6);
      /* period: exact 2 pi/w on the whole branch, shot at tol 1e-11: 1e-9 */
      check("event period 2 pi/w", e->period, T, 1e-9);
      /* amplitude sqrt(p) (max - min of x over 2, 2048 samples, parabola: ~1e-9) with the 1e-7 in p: 1e-7 */
      check("event amplitude sqrt(p)", e->amplitude, sqrt(p_exact), 1e-7);
      /* the multiplier on the unit circle (|m| - 1 ~ 1e-8 from the location) at the angle: 1e-7 */
      check("event |m|", hypot(e->mult_re, e->mult_im), 1, 1e-7);
      check("event angle", e->angle, angle, 1e-7);
      check_true("stable before, unstable after", e->stable_before == 1 && e->stable_after == 0);
    } else if (strcmp(e->type, "branch_end"))
      nother++;
  }
  printf("end: %s; max errors: amplitude %.2e, period %.2e, multiplier %.2e\n", b.end, e_amp, e_T, e_m);
  check_true("exactly one such event", nev == 1);
  check_true("no other event (no fold, no unlocated stability change)", nother == 0);
  /* as case_fold_bautin: amplitudes 1e-7 (O(h^3) sampling and the shooting), periods 1e-8, the multipliers
   * (monodromy at tol 1e-8) 1e-6 */
  check_true("amplitudes within 1e-7 of sqrt(p)", e_amp <= 1e-7);
  check_true("periods within 1e-8 of 2 pi/w", e_T <= 1e-8);
  check_true("the crossing multiplier's modulus within 1e-6 at every point", e_m <= 1e-6);
  check_true("stable below the event, unstable above (1e-3 away from it)", bad_stab == 0);
  check_true("the branch ends by leaving the range", strstr(b.end, "left the range") != NULL);
  gp_bif_branch_free(&b);
  gp_bif_hopf_clear(&h);
}

static int case_period_doubling(void) {
  twist t = {0.05, 1.0, -1.0, 1.0, 0, 0};
  twist_branch(&t, 1.5, 12, "period_doubling", 1.0, M_PI);
  return 0;
}

static int case_torus(void) {
  twist t = {0.05, 1.0, -0.5, 0, 0.2, 1};
  twist_branch(&t, 1.0, 10, "torus", 0.5, 2 * M_PI * 0.2);
  return 0;
}

static int case_damped_newton(void) {
  /* The globalised shooting (BDF): from a run of only 400 (zeta = 2, kappa = 0.12, N = 16) the full Newton
   * step leaves the model's domain (a negative stretch; the undamped iteration stopped there with exit 3)
   * and plain halving does not lower the residual; the damped iteration with its flow-step fallback must
   * find the orbit that a run of 3000 leads to (its Newton converges undamped: an independent path to the
   * same orbit).  Tolerances: both shot at tol 1e-10 with BDF, whose global error is ~1e-9 relative
   * (case_integrator_bdf): period and L extremes to 1e-7; the trivial multiplier within 1e-6 of 1. */
  gp_params p;
  gp_params_init(&p);
  set(&p, "zeta", 2);
  set(&p, "kappa", 0.12);
  gp_bif_tissue *t = tissue(&p, 16, NULL);
  gp_bif_ode ode;
  gp_bif_tissue_ode(t, &ode);
  gp_bif_orbit a, b;
  double rp, ra;
  int st = gp_bif_orbit_from_run_with(GP_BIF_BDF, &ode, 400, 1e-10, &a, &rp, &ra);
  check_st("orbit from a run of 400 (BDF)", st);
  int st2 = gp_bif_orbit_from_run_with(GP_BIF_BDF, &ode, 3000, 1e-10, &b, &rp, &ra);
  check_st("reference: orbit from a run of 3000 (BDF)", st2);
  if (!st && !st2) {
    printf("t_skip 400: period %.12g, %d iterations, %d halvings, %d flow steps; t_skip 3000: period %.12g, %d "
           "iterations, %d halvings, %d flow steps\n",
           a.period, a.newton_iters, a.backtracks, a.flow_steps, b.period, b.newton_iters, b.backtracks, b.flow_steps);
    check_true("the damping was needed from t_skip 400", a.backtracks + a.flow_steps > 0);
    check("period against the t_skip 3000 orbit", a.period, b.period, 1e-7);
    check("L_min against the t_skip 3000 orbit", a.L_min, b.L_min, 1e-7);
    check("L_max against the t_skip 3000 orbit", a.L_max, b.L_max, 1e-7);
    check_true("trivial multiplier within 1e-6 of 1", a.trivial_dist <= 1e-6);
    check_true("stable", a.stable == 1);
  }
  gp_bif_orbit_clear(&a);
  gp_bif_orbit_clear(&b);
  gp_bif_tissue_free(t);
  return 0;
}

static int case_driver(void) {
  /* gp_bif_orbit_solve (the orbit command as one call): its refusals, and the Hopf start at zeta = 2
   * against independent references: the Hopf point against the rho_bc = rho0 closed form
   * kappa_c = 0.15275330216397 (MODEL.md's 2x2 per mode, trace zero; N = 32 resolves the critical
   * mode n = 7 to far better than the 1e-8 allowed, as case_boundary), and the trivial Floquet
   * multiplier of an autonomous orbit, exactly 1, within 1e-6 (the monodromy at tolerance 1e-10 is
   * good to ~1e-8, case_integrator_bdf). */
  gp_params p;
  gp_params_init(&p);
  set(&p, "zeta", 2);
  gp_params_set(&p, "rho_bc", "zero");
  gp_bif_orbit_opts o;
  gp_bif_orbit_opts_init(&o);
  gp_bif_orbit_report r;
  check_true("rho_bc = zero refused (EDOM), not admitted", gp_bif_orbit_solve(&p, &o, &r) == GP_EDOM && !r.admitted);
  gp_bif_orbit_report_free(&r);
  gp_params_init(&p);
  set(&p, "zeta", 2);
  set(&p, "kappa", 0.1478);
  o.integrator = 7;
  check_true("integrator 7 refused (EINVAL)", gp_bif_orbit_solve(&p, &o, &r) == GP_EINVAL);
  gp_bif_orbit_report_free(&r);
  gp_bif_orbit_opts_init(&o);
  o.start = GP_BIF_START_HOPF;
  o.hopf_param = GP_BIF_PARAM_NONE;
  check_true("a Hopf start without a parameter refused (EINVAL)", gp_bif_orbit_solve(&p, &o, &r) == GP_EINVAL);
  gp_bif_orbit_report_free(&r);
  gp_bif_orbit_opts_init(&o);
  o.start = GP_BIF_START_HOPF;
  check_st("start hopf, zeta = 2, kappa = 0.1478, N = 32", gp_bif_orbit_solve(&p, &o, &r));
  check_true("a Hopf point and one orbit", r.admitted && r.have_hopf && r.have_orbit && !r.have_branch);
  check("Hopf kappa against the closed form", r.hopf.param, 0.15275330216397, 1e-8);
  check_true("critical mode 7", r.hopf_mode == 7);
  check_true("trivial multiplier within 1e-6 of 1", r.orbit.trivial_dist <= 1e-6);
  check_true("kappa an input of the result", r.inputs.used[gp_param_lookup("kappa")]);
  check_true("X: N + 1 nodes from 0", r.X && r.X[0] == 0 && r.X[r.mesh] > 0 && r.n == 2 * r.mesh - 1);
  gp_bif_orbit_report_free(&r);
  return 0;
}

int main(int argc, char **argv) {
  const char *c = argc > 1 ? argv[1] : "";
  static const struct {
    const char *name;
    int (*fn)(void);
  } cases[] = {{"model", case_model},
               {"neumann", case_neumann},
               {"jacobian", case_jacobian},
               {"normal_form", case_normal_form},
               {"brusselator", case_brusselator},
               {"lyapunov_s3", case_lyapunov_s3},
               {"orbit_brusselator", case_orbit_brusselator},
               {"orbit_tissue", case_orbit_tissue},
               {"boundary", case_boundary},
               {"bad_input", case_bad_input},
               {"integrator_bdf", case_integrator_bdf},
               {"fold_bautin", case_fold_bautin},
               {"driver", case_driver},
               {"period_doubling", case_period_doubling},
               {"torus", case_torus},
               {"damped_newton", case_damped_newton},
               {"boundary_l1", case_boundary_l1}};
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
    if (!strcmp(c, cases[i].name)) {
      cases[i].fn();
      return check_summary();
    }
  fprintf(stderr, "unknown case '%s'\n", c);
  return 2;
}
