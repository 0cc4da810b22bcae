/*
 * exact.c - exact growth rates of the linearisation, the references that the
 * Galerkin paths are tested against.
 *
 * Two-part tissue under imposed stress.  With e^{mu t}, mu = -nu, each part
 * obeys G_a q_XX = gamma_a lambda_a mu q, G_a = E_a/lambda_a^2 - nu eta_a/lambda_a,
 * so for 0 < nu < nu_acc = min_a E_a/(lambda_a eta_a) the solutions are
 * cos(k_a X) with k_a^2 = gamma_a lambda_a nu/G_a; q and w = G q_X are
 * continuous at the interface and w = 0 at both ends.  Writing
 * (q, w) = R (cos phi, -Z_a sin phi), Z_a = G_a k_a = sqrt(gamma_a lambda_a nu G_a),
 * the Pruefer phase starts at phi = 0 at X_l, grows by k_l L_l0 across the
 * left part, is mapped at the interface by tan phi_r = (Z_l/Z_r) tan phi_l
 * (same quadrant, so multiples of pi/2 are fixed) and grows by k_r L_r0.
 * Eigenvalues are the nu with Phi(nu) = n pi, n = 1, 2, ... (n = 0 is the
 * translation): Phi increases with nu, so floor(Phi(nu)/pi) counts the
 * eigenvalues in (0, nu) and no root can be missed (Pruefer's method: Coddington
 * and Levinson, Theory of ODEs, Ch. 8, Sec. 2).  The determinant form of the
 * same condition is
 *   F(nu) = Z_l sin(k_l L_l0) cos(k_r L_r0) + Z_r sin(k_r L_r0) cos(k_l L_l0) = 0.
 * Each root is refined with GSL's Brent solver on Phi - n pi.  Only the
 * K least-stable modes are sought; they lie below nu_acc, where the
 * eigenvalues accumulate (G_a -> 0: the viscous limit -1/(lambda_a tau_a)).
 */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <math.h>
#include <stdlib.h>

#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"
#include "spectrum/spectrum_impl.h"

typedef struct two_part {
  double gl[2], G0[2], Ge[2], len[2]; /* gamma lambda, E/lambda^2, eta/lambda, part length */
  double target;                      /* n pi */
} two_part;

static double phase(double nu, const two_part *t) {
  double k[2], Z[2];
  for (int a = 0; a < 2; a++) {
    double G = t->G0[a] - nu * t->Ge[a];
    k[a] = sqrt(t->gl[a] * nu / G);
    Z[a] = sqrt(t->gl[a] * nu * G);
  }
  double phl = k[0] * t->len[0];
  double sl = sin(phl), cl = cos(phl);
  double d = atan2(Z[0] * sl, Z[1] * cl) - atan2(sl, cl);
  if (d > M_PI)
    d -= 2 * M_PI;
  else if (d < -M_PI)
    d += 2 * M_PI;
  return phl + d + k[1] * t->len[1];
}

static double phase_f(double nu, void *p) {
  const two_part *t = p;
  return phase(nu, t) - t->target;
}

static int exact_two_part(const gp_model *m, const double lam[2], int K, gp_spectrum_eig *out, int *count) {
  two_part t;
  double nu_acc = INFINITY;
  for (int a = 0; a < 2; a++) {
    const gp_part *pt = &m->part[a];
    t.gl[a] = pt->gamma * lam[a];
    t.G0[a] = pt->E / (lam[a] * lam[a]);
    t.Ge[a] = pt->eta / lam[a];
    t.len[a] = pt->L0;
    nu_acc = fmin(nu_acc, t.G0[a] / t.Ge[a]);
  }
  /* An upper end with at least K roots below it. */
  double hi = 0;
  for (int j = 1; j <= 1000; j++) {
    hi = nu_acc * (1 - ldexp(1.0, -j));
    if (phase(hi, &t) > (K + 0.5) * M_PI)
      break;
    if (j == 1000 || hi == nu_acc)
      return gp_error(GP_ENOCONV, "spectrum exact: could not bracket %d roots below the accumulation point %g", K,
                      -nu_acc);
  }
  if (count)
    *count = (int)floor(phase(hi, &t) / M_PI);
  gsl_root_fsolver *sv = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (!sv)
    return gp_error(GP_ENOMEM, "spectrum exact: no memory for the root solver");
  gsl_error_handler_t *old = gsl_set_error_handler_off();
  int st = GP_OK;
  double lo = 0;
  for (int n = 1; n <= K && !st; n++) {
    t.target = n * M_PI;
    /* Bracket [a, b] with Phi(a) < n pi <= Phi(b) by bisection in [lo, hi]. */
    double a = lo, b = hi;
    for (int it = 0; it < 200 && phase(0.5 * (a + b), &t) > t.target + M_PI; it++)
      b = 0.5 * (a + b);
    gsl_function F = {phase_f, &t};
    if (gsl_root_fsolver_set(sv, &F, a, b) != GSL_SUCCESS) {
      st = gp_error(GP_ENOCONV, "spectrum exact: root %d is not bracketed in [%g, %g]", n, -a, -b);
      break;
    }
    int status = GSL_CONTINUE;
    for (int it = 0; it < 500 && status == GSL_CONTINUE; it++) {
      if (gsl_root_fsolver_iterate(sv) != GSL_SUCCESS)
        break;
      double x0 = gsl_root_fsolver_x_lower(sv), x1 = gsl_root_fsolver_x_upper(sv);
      status = gsl_root_test_interval(x0, x1, 0, 2e-16);
    }
    double x0 = gsl_root_fsolver_x_lower(sv), x1 = gsl_root_fsolver_x_upper(sv), r = gsl_root_fsolver_root(sv);
    if (status != GSL_SUCCESS && (x1 - x0) > 1e-14 * r) {
      st = gp_error(GP_ENOCONV, "spectrum exact: Brent did not converge on root %d (bracket [%g, %g])", n, -x1, -x0);
      break;
    }
    out[n - 1].re = -r;
    out[n - 1].im = 0;
    out[n - 1].residual = (x1 - x0) / r;
    out[n - 1].drift = NAN;
    out[n - 1].cond = NAN;
    out[n - 1].resolved = 1;
    lo = r;
  }
  gsl_set_error_handler(old);
  gsl_root_fsolver_free(sv);
  return st;
}

int gp_spectrum_exact(const gp_model *m, int K, gp_spectrum_eig *out, int *count) {
  gp_spectrum_base b;
  int st = gp_spectrum_base_of(m, &b);
  if (st)
    return st;
  return gp_spectrum_exact_base(m, &b, K, out, count);
}

int gp_spectrum_exact_base(const gp_model *m, const gp_spectrum_base *b, int K, gp_spectrum_eig *out, int *count) {
  const double *lam = b->lambda;
  int st = GP_OK;
  if (K < 1)
    return gp_error(GP_EINVAL, "spectrum exact: number of modes K = %d must be >= 1", K);
  if (count)
    *count = K;
  if (m->drive == GP_DRIVE_IMPOSED && m->nparts == 1) {
    /* S3: mu_n = -eps alpha_n^2, alpha_n^2 = E n^2 pi^2/(gamma L*^2 + eta n^2 pi^2), L* = L0/eps. */
    const gp_part *pt = &m->part[0];
    double eps = b->eps[0];
    for (int n = 1; n <= K; n++) {
      double k2 = (double)n * n * M_PI * M_PI;
      double a2 = pt->E * k2 * eps * eps / (pt->gamma * m->L0 * m->L0 + pt->eta * k2 * eps * eps);
      out[n - 1] = (gp_spectrum_eig){.re = -eps * a2, .im = 0, .residual = 0, .drift = NAN, .resolved = 1, .cond = NAN};
    }
    return GP_OK;
  }
  if (m->drive == GP_DRIVE_IMPOSED)
    return exact_two_part(m, lam, K, out, count);
  if (m->nparts == 1 && m->rho_bc == GP_RHO_BC_RHO0) {
    /* The 2x2 closed forms; the least-stable K among modes 1..nmax. */
    int nmax = 4 * K + 2000;
    gp_spectrum_eig *all = malloc(2 * (size_t)nmax * sizeof *all);
    if (!all)
      return gp_error(GP_ENOMEM, "spectrum exact: no memory for %d modes", nmax);
    for (int n = 1; n <= nmax && !st; n++) {
      double re[2], im[2];
      st = gp_spectrum_active_mode(m, n, re, im);
      for (int j = 0; j < 2; j++)
        all[2 * (n - 1) + j] = (gp_spectrum_eig){.re = re[j], .im = im[j], .residual = 0, .drift = NAN, .resolved = 1, .cond = NAN};
    }
    if (!st) {
      gp_spectrum_sort(all, 2 * nmax);
      for (int j = 0; j < K; j++)
        out[j] = all[j];
    }
    free(all);
    return st;
  }
  return gp_error(GP_EINVAL, "spectrum: no exact solver for the active model with %s%s; exact references exist for "
                             "imposed stress (one or two parts) and the active model with rho_bc = rho0 and one "
                             "part; use --solver dense or arpack",
                  m->nparts == 2 ? "two-part mechanics" : "rho_bc = ",
                  m->nparts == 2 ? "" : gp_rho_bc_name(m->rho_bc));
}
