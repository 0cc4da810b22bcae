/*
 * test_scaling.c - the threshold scaling mu_1 ~ eps^3 (S3) and the honesty
 * of each solver's accuracy estimate as eps = 1 - s/E -> 0.
 *
 * - The exact rate at eps (formed from eps) equals gp_closed_relaxation
 *   where s = E (1 - eps) is exact (eps = 2^-k, E = 1).
 * - The local exponent of the exact closed form by centred differences is
 *   within 0.01 of 3 at eps = 1e-4, and matches 3 - 2x/(1 + x) across the
 *   crossover (L0 = 1, eps_c = 1/pi).
 * - For one part (cosine), two parts (cosine: kink-limited; poly: the
 *   remedy), every solver and both tolerances 1e-8 and 1e-3: wherever the
 *   estimate says "accurate to tol" the error against the exact rate is
 *   within tol.
 * - Regression for the fixes: two parts, poly basis, eps = 1e-8: the
 *   inverted dense pencil and ARPACK reach 1e-10 where the direct dense
 *   pencil has lost every digit; the rate formed from eps beats the naive
 *   1 - s/E at eps = 1e-8.
 * - The two-part exponent approaches 3 (within 1e-4 at eps = 1e-6).
 */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "growphase/gp_closed.h"
#include "growphase/gp_spectrum.h"
#include "model_helper.h"

#define NPTS 18

static void grid(double from, double to, int n, double *e) {
  for (int i = 0; i < n; i++)
    e[i] = i == 0 ? from : i == n - 1 ? to : exp(log(from) + (log(to) - log(from)) * i / (n - 1));
}

static void honest(const char *name, const gp_scaling_point *p, int n) {
  const double tols[2] = {1e-8, 1e-3};
  for (int k = 0; k < GP_SCALING_NSOLVERS; k++)
    for (int t = 0; t < 2; t++) {
      int claims = 0, bad = 0;
      double worst = 0;
      for (int i = 0; i < n; i++)
        if (p[i].est[k] <= tols[t]) {
          claims++;
          if (!(p[i].err[k] <= tols[t]))
            bad++;
          worst = fmax(worst, p[i].err[k] / tols[t]);
        }
      char what[200];
      snprintf(what, sizeof what, "%s: %s at tol %.0e: %d points claimed, %d wrong (worst err/tol %.2e)", name,
               gp_scaling_solver_name((gp_scaling_solver)k), tols[t], claims, bad, worst);
      check_true(what, bad == 0);
    }
}

int main(void) {
  gp_scaling_opts o;
  gp_scaling_point p[NPTS];
  gp_scaling_summary s;
  double eps[NPTS];
  char what[200];

  /* exact reference vs gp_closed_relaxation where s is exact */
  gp_model m1 = make_model("sigma_b=0", NULL);
  for (int k = 1; k <= 26; k += 5) {
    double e = ldexp(1.0, -k);
    gp_spectrum_base b;
    gp_spectrum_eig ex[1];
    gp_relaxation r;
    gp_spectrum_base_at_eps(&m1, e, &b);
    gp_spectrum_exact_base(&m1, &b, 1, ex, NULL);
    gp_closed_relaxation(&m1.part[0], 1.0 - e, m1.L0, 1, &r);
    snprintf(what, sizeof what, "exact at eps = 2^-%d equals gp_closed_relaxation", k);
    check_rel(what, ex[0].re, r.rate, TOL_EPS(4));
  }

  /* exponent of the exact closed form at eps = 1e-4 */
  double e3[3] = {1e-4 * 1.25, 1e-4, 1e-4 / 1.25};
  gp_scaling_opts_defaults(&o);
  o.solvers = 0;
  gp_scaling_point q[3];
  check_true("scaling runs (exact only)", gp_spectrum_scaling(&m1, e3, 3, &o, q, &s) == GP_OK);
  snprintf(what, sizeof what, "exponent at eps = 1e-4 is %.12f, within 0.01 of 3", q[1].exponent[GP_SCALING_EXACT]);
  check_true(what, fabs(q[1].exponent[GP_SCALING_EXACT] - 3) < 0.01);
  check_rel("eps^3 coefficient E pi^2/(gamma L0^2)", s.coefficient, M_PI * M_PI / 100, TOL_EPS(4));

  /* across the crossover: L0 = 1, eps_c = 1/pi */
  gp_model mc = make_model("sigma_b=0", "L0=1", NULL);
  double ef[60];
  gp_scaling_point pf[60];
  grid(0.9, 0.01, 60, ef);
  check_true("scaling runs (crossover)", gp_spectrum_scaling(&mc, ef, 60, &o, pf, &s) == GP_OK);
  check_rel("crossover eps_c = L0 sqrt(gamma/eta)/pi", s.eps_c, 1 / M_PI, TOL_EPS(4));
  for (int i = 5; i < 59; i += 10) { /* centred differences in ln eps, spacing 0.076: O(h^2) ~ 1e-3 */
    snprintf(what, sizeof what, "exponent at eps = %.3g (centred) vs 3 - 2x/(1 + x)", ef[i]);
    check_rel(what, pf[i].exponent[GP_SCALING_EXACT], pf[i].exponent_analytic, 2e-3);
  }

  /* honesty: one part, cosine */
  gp_scaling_opts_defaults(&o);
  grid(0.5, 1e-8, NPTS, eps);
  check_true("scaling runs (one part)", gp_spectrum_scaling(&m1, eps, NPTS, &o, p, &s) == GP_OK);
  honest("one part, cosine N = 64", p, NPTS);
  check_true("one part: the naive 1 - s/E loses > 1e-9 at eps = 1e-8", p[NPTS - 1].naive_err > 1e-9);
  check_rel("one part: dense at eps = 1e-8 (formed from eps)", p[NPTS - 1].mu[GP_SCALING_DENSE],
            p[NPTS - 1].mu[GP_SCALING_EXACT], TOL_EPS(16));

  /* honesty: two parts (left part critical), cosine and poly */
  gp_model m2 = make_model("sigma_b=0", "E_l=1", "E_r=1.25", "eta_l=1.5", "gamma_l=1.5", "eta_r=1", "gamma_r=1",
                           "L_l0=15", "L_r0=15", NULL);
  check_true("scaling runs (two parts, cosine)", gp_spectrum_scaling(&m2, eps, NPTS, &o, p, &s) == GP_OK);
  honest("two parts, cosine N = 64", p, NPTS);
  check_true("two parts: the left part is critical", s.critical == 0);
  check_rel("two-part coefficient E_l pi^2/(gamma_l L_l0^2)", s.coefficient, M_PI * M_PI / (1.5 * 225), TOL_EPS(4));
  o.basis = GP_BASIS_POLY;
  o.nbasis = 24;
  check_true("scaling runs (two parts, poly)", gp_spectrum_scaling(&m2, eps, NPTS, &o, p, &s) == GP_OK);
  honest("two parts, poly p = 24", p, NPTS);
  const gp_scaling_point *z = &p[NPTS - 1];
  check_rel("two parts, poly, eps = 1e-8: inverted dense", z->mu[GP_SCALING_DENSE], z->mu[GP_SCALING_EXACT], 1e-10);
  check_rel("two parts, poly, eps = 1e-8: arpack", z->mu[GP_SCALING_ARPACK], z->mu[GP_SCALING_EXACT], 1e-10);
  snprintf(what, sizeof what, "two parts, poly, eps = 1e-8: the direct dense form has lost it (rel err %.2e > 1e-2)",
           z->err[GP_SCALING_DENSE_DIRECT]);
  check_true(what, !(z->err[GP_SCALING_DENSE_DIRECT] <= 1e-2));

  /* the two-part exponent approaches 3 */
  double e6[3] = {1e-6 * 1.25, 1e-6, 1e-6 / 1.25};
  o.solvers = 0;
  check_true("scaling runs (two parts, exact)", gp_spectrum_scaling(&m2, e6, 3, &o, q, &s) == GP_OK);
  snprintf(what, sizeof what, "two-part exponent at eps = 1e-6 is %.12f, within 1e-4 of 3",
           q[1].exponent[GP_SCALING_EXACT]);
  check_true(what, fabs(q[1].exponent[GP_SCALING_EXACT] - 3) < 1e-4);
  snprintf(what, sizeof what, "two-part mu_1/asymptote at eps = 1e-6 is %.12f, within 1e-4 of 1",
           q[1].mu[GP_SCALING_EXACT] / q[1].asymptote);
  check_true(what, fabs(q[1].mu[GP_SCALING_EXACT] / q[1].asymptote - 1) < 1e-4);

  /* bad input */
  double bad[2] = {1e-3, 1e-2};
  check_true("increasing eps grid refused", gp_spectrum_scaling(&m1, bad, 2, &o, p, &s) == GP_EINVAL);
  gp_model ma = make_model("zeta=2", NULL);
  check_true("active model refused", gp_spectrum_scaling(&ma, eps, 2, &o, p, &s) == GP_EINVAL);
  return check_summary();
}
