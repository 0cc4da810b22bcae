/*
 * active_modes.c - exact eigenvalues of the active model's linearisation
 * about its uniform steady state, rho_bc = rho0, homogeneous mechanics.
 *
 * Derivation (material coordinate X, perturbation x = x* + q, rho = rho0 + r):
 *   delta sigma = (E/lambda*^2) q_X + (eta/lambda*) q_tX - zeta f'(rho0) r,
 *   gamma lambda* q_t = d_X delta sigma,  delta sigma = 0 at the ends,
 *   r_t = -(rho0/lambda*) q_tX - kappa r + (D/lambda*^2) r_XX,  r = 0 at the ends.
 * q = a cos(kX'), r = b sin(kX') with k = n pi/L0 meets both end conditions
 * and each equation separately, giving the 2x2 system of gp_spectrum.h.
 * Its Jacobian has det = P kD/G > 0, so a mode is unstable exactly when the
 * trace -(P + c Q)/G - kD (c = rho0 k/lambda*) is positive.
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"
#include "spectrum/spectrum_impl.h"

int gp_spectrum_active_mode_jac(const gp_model *m, int n, double J[4], double *tr, double *det) {
  double lam;
  int st = gp_model_steady_stretch(m, 0, &lam);
  if (st)
    return st;
  const gp_part *pt = &m->part[0];
  double k = n * M_PI / m->L0;
  double G = pt->gamma * lam + pt->eta * k * k / lam;
  double P = pt->E * k * k / (lam * lam);
  double Q = m->zeta * m->df0 * k;
  double kD = m->kappa + m->D * k * k / (lam * lam);
  double c = m->rho0 * k / lam;
  /* J = [[-P/G, -Q/G], [-c P/G, -c Q/G - kD]] */
  J[0] = -P / G, J[1] = -Q / G, J[2] = -c * P / G, J[3] = -c * Q / G - kD;
  *tr = -(P + c * Q) / G - kD;
  *det = P * kD / G;
  return GP_OK;
}

int gp_spectrum_active_mode(const gp_model *m, int n, double re[2], double im[2]) {
  double J[4], tr, det;
  int st = gp_spectrum_active_mode_jac(m, n, J, &tr, &det);
  if (st)
    return st;
  double h = 0.5 * tr;
  double disc = h * h - det;
  if (disc >= 0) {
    double sq = sqrt(disc);
    double big = h - copysign(sq, h == 0 ? -1.0 : h); /* the root of larger magnitude */
    double small = big != 0 ? det / big : 0.0;
    re[0] = fmax(big, small);
    re[1] = fmin(big, small);
    im[0] = im[1] = 0.0;
  } else {
    re[0] = re[1] = h;
    im[0] = sqrt(-disc);
    im[1] = -im[0];
  }
  return GP_OK;
}

/* A bound on the absolute rounding error of both roots of mode n from gp_spectrum_active_mode: the
 * entries are formed with a relative error below u = 16 DBL_EPSILON (1 + 2 |lambda* - 1|) each (lambda* - 1 =
 * s/(E - s): the rounding of s amplified), before their sums, so the
 * trace -(P + c Q)/G - kD is off by up to u (|P| + |c Q|)/G + u kD (the sum cancels near c -> 1: at
 * zeta = 3.9, n = 238, 1.9 - 1.4 = 0.5), det = P kD/G (positive factors) by u det; the roots
 * h +- sqrt(h^2 - det) then move by dh = dtr/2 plus ddisc/(2 sqrt|disc|) (or sqrt(ddisc) near a double
 * root), ddisc = 2 |h| dh + u det + 8 DBL_EPSILON (h^2 + det), and their own rounding
 * 8 DBL_EPSILON (|h| + sqrt|disc|).  (Before, the trace's cancellation was left out and the bound,
 * 2.2e-15 relative there, was exceeded 3.4x against mpmath: tests/spectrum/test_clusters_c095.py.) */
double gp_spectrum_active_mode_errabs(const gp_model *m, int n) {
  double lam;
  if (gp_model_steady_stretch(m, 0, &lam))
    return INFINITY;
  const gp_part *pt = &m->part[0];
  /* lambda* = E/(E - s) carries the rounding of s = zeta f(rho0) amplified by s/(E - s) (19x at c = 0.95),
   * and the entries depend on lambda* up to its square: u grows by that factor */
  double k = n * M_PI / m->L0, u = 16 * DBL_EPSILON * (1 + 2 * fabs(lam - 1));
  double G = pt->gamma * lam + pt->eta * k * k / lam, P = pt->E * k * k / (lam * lam), Q = m->zeta * m->df0 * k;
  double kD = m->kappa + m->D * k * k / (lam * lam), c = m->rho0 * k / lam;
  double tr = -(P + c * Q) / G - kD, det = P * kD / G, h = 0.5 * tr, disc = h * h - det;
  double dh = 0.5 * u * ((fabs(P) + fabs(c * Q)) / G + kD);
  double dd = 2 * fabs(h) * dh + u * det + 8 * DBL_EPSILON * (h * h + det);
  double sd = sqrt(fabs(disc));
  return dh + (sd > 0 ? fmin(dd / (2 * sd), sqrt(dd)) : sqrt(dd)) + 8 * DBL_EPSILON * (fabs(h) + sd);
}

/* In x = k^2, with a = gamma lambda*, b = eta/lambda*, p = E/lambda*^2, d = D/lambda*^2 and
 * s = -(p + (rho0/lambda*) zeta f'(rho0)):  G = a + b x,  tr = -(A x^2 + B x + C)/G with
 * A = d b, B = kappa b + d a - s, C = kappa a; det = p x (kappa + d x)/G.  So tr > 0 exactly
 * between the roots of A x^2 + B x + C, and tr^2 < 4 det exactly where the quartic
 * R(x) = (A x^2 + B x + C)^2 - 4 p x (kappa + d x)(a + b x) is negative; its positive roots are
 * below Fujiwara's bound 2 max(|c3/c4|, |c2/c4|^(1/2), |c1/c4|^(1/3), |c0/(2 c4)|^(1/4)). */
int gp_spectrum_active_mode_bound(const gp_model *m, int *nmax) {
  double lam;
  int st = gp_model_steady_stretch(m, 0, &lam);
  if (st)
    return st;
  const gp_part *pt = &m->part[0];
  double a = pt->gamma * lam, b = pt->eta / lam, p = pt->E / (lam * lam), d = m->D / (lam * lam);
  double s = -(p + m->rho0 / lam * m->zeta * m->df0), kap = m->kappa;
  double A = d * b, B = kap * b + d * a - s, C = kap * a, xtr = 0, xcx = 0;
  if (A > 0) {
    double dq = B * B - 4 * A * C;
    if (dq > 0 && B < 0)
      xtr = (-B + sqrt(dq)) / (2 * A);
    double c4 = A * A, c3 = 2 * A * B - 4 * p * d * b, c2 = B * B + 2 * A * C - 4 * p * (kap * b + d * a),
           c1 = 2 * B * C - 4 * p * kap * a, c0 = C * C;
    xcx = 2 * fmax(fmax(fabs(c3 / c4), sqrt(fabs(c2 / c4))), fmax(cbrt(fabs(c1 / c4)), pow(fabs(c0 / (2 * c4)), 0.25)));
  } else {
    if (B < 0)
      return gp_error(GP_EDOM,
                      "the 2x2 modes of rho_bc = rho0 with D = 0 are unstable up to n = infinity here (the trace "
                      "tends to %g > 0): no mode count exists; give D > 0",
                      -B / b);
    double c2 = B * B - 4 * p * kap * b, c1 = 2 * B * C - 4 * p * kap * a, c0 = C * C;
    if (!(c2 > 0))
      return gp_error(GP_EDOM,
                      "the 2x2 modes of rho_bc = rho0 with D = 0 are complex up to n = infinity here: no pair count "
                      "exists; give D > 0");
    xcx = 2 * fmax(fabs(c1 / c2), sqrt(fabs(c0 / (2 * c2))));
  }
  double x = fmax(xtr, xcx) * (1 + 1e-9), n = sqrt(x) * m->L0 / M_PI;
  if (!(n < 1e7))
    return gp_error(GP_EDOM,
                    "the 2x2 modes of rho_bc = rho0 may be unstable or complex up to n = %.3g: too many to count", n);
  *nmax = (int)n + 1;
  return GP_OK;
}

int gp_spectrum_active_modes_quantity(gp_params *p, gp_result *r) {
  gp_model m;
  int st = gp_model_from_params(p, &m, 1, 0);
  if (st)
    return st;
  if (m.drive != GP_DRIVE_ACTIVE)
    return gp_error(GP_EINVAL, "active_modes is for the active model: give zeta (active-stress strength), not sigma_b");
  if (m.nparts != 1)
    return gp_error(GP_EINVAL, "active_modes is for homogeneous mechanics; part parameters were given");
  if (m.rho_bc != GP_RHO_BC_RHO0)
    return gp_error(GP_EINVAL,
                    "active_modes: the modes decouple only for rho_bc = rho0 (given rho_bc = %s); use "
                    "`growphase spectrum` for the coupled problem",
                    gp_rho_bc_name(m.rho_bc));
  (void)gp_par(p, GP_P_KAPPA);
  (void)gp_par(p, GP_P_D);
  (void)gp_par(p, GP_P_RHO_BC);
  if ((st = gp_par_require(p, GP_P_N, "active_modes")))
    return st;
  int n = (int)gp_par(p, GP_P_N);
  if (n < 1 || n > 100000)
    return gp_error(GP_EINVAL, "active_modes: n = %d must be an integer from 1 to 100000", n);
  double *re = malloc(2 * (size_t)n * sizeof *re), *im = malloc(2 * (size_t)n * sizeof *im);
  if (!re || !im) {
    free(re);
    free(im);
    return gp_error(GP_ENOMEM, "active_modes: no memory for %d modes", n);
  }
  int stable = 1, osc = 0;
  for (int j = 1; j <= n && !st; j++) {
    st = gp_spectrum_active_mode(&m, j, re + 2 * (j - 1), im + 2 * (j - 1));
    if (re[2 * (j - 1)] >= 0)
      stable = 0;
    if (im[2 * (j - 1)] != 0)
      osc = 1;
  }
  if (!st)
    st = gp_result_array(r, "mu_re", re, 2 * (size_t)n);
  if (!st)
    st = gp_result_array(r, "mu_im", im, 2 * (size_t)n);
  if (!st)
    st = gp_result_bool(r, "stable", stable);
  if (!st)
    st = gp_result_bool(r, "oscillatory", osc);
  free(re);
  free(im);
  snprintf(r->method, sizeof r->method, "closed form (2x2 per mode)");
  snprintf(r->reason, sizeof r->reason, "for rho_bc = rho0 the linearisation decouples into cos/sin modes");
  snprintf(r->assumptions, sizeof r->assumptions,
           "linear, about rho = rho0, lambda = lambda*; homogeneous mechanics; rho = rho0 at the ends; "
           "stable and oscillatory refer to modes 1..n only (an instability may sit at higher n: at c = 0.5, "
           "kappa tau = 0.1 modes 4..10 grow); the n = 0 translation is neutral");
  return st;
}
