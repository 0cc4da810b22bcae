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
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"

int gp_spectrum_active_mode(const gp_model *m, int n, double re[2], double im[2]) {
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
  double tr = -(P + c * Q) / G - kD;
  double det = P * kD / G;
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
