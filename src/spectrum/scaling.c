/*
 * scaling.c - the slowest relaxation rate as the tissue approaches its
 * threshold, eps = 1 - s/E -> 0, by every solver, with the exponent
 * d ln|mu_1|/d ln eps and each solver's accuracy against the exact rate.
 *
 * Why solvers lose mu_1 near the threshold, and what is done about it:
 * - the rate is formed from eps, not from s: s = E (1 - eps) is rounded to
 *   DBL_EPSILON absolutely, so 1 - s/E carries a relative error
 *   DBL_EPSILON/eps (gp_spectrum_base_at_eps avoids forming s);
 * - mu_1 ~ eps^3 while the spectral radius of the pencil is the viscous
 *   accumulation point max_a 1/(lambda_a tau_a) ~ eps (one part) or O(1)
 *   (two parts): a dense solve of A x = mu B x has an absolute error
 *   ~ DBL_EPSILON max|mu| (Wilkinson), i.e. relative eps^-2 or eps^-3 on
 *   mu_1.  Solving the inverted pencil B x = theta (-A) x (theta = -1/mu,
 *   -A = K_E positive definite once the translation is deflated) makes the
 *   wanted mode the largest one, computed with an error relative to itself
 *   (the dense analogue of shift-invert about 0, which ARPACK uses);
 * - what remains is the representation of K_E itself: in the cosine basis
 *   each entry of a two-part K_E sums E_c/lambda_c^2 ~ eps^2 and O(1)
 *   contributions of the other part, so rounding perturbs x'K_E x by
 *   ~ DBL_EPSILON while x'K_E x ~ eps^2 for the slow mode: relative
 *   eps^-2.  The per-part polynomial basis with the interface vertex
 *   deflated (assemble.c) makes K_E block diagonal by part (graded), which
 *   Cholesky and the eigensolver resolve componentwise.
 * Each mu_1 carries the estimate 2 drift + 16 cond DBL_EPSILON, with cond the
 * componentwise condition of mu under rounding of the entries (plus
 * max|mu|/|mu| for the direct dense form); tests/spectrum/test_scaling.c
 * checks that wherever the estimate claims a tolerance the error against
 * the exact rate is within it.
 */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"
#include "spectrum/spectrum_impl.h"

static const double scaling_tols[2] = {1e-8, 1e-3};

const char *gp_scaling_solver_name(gp_scaling_solver s) {
  static const char *names[GP_SCALING_NSOLVERS] = {"dense", "dense_direct", "arpack", "exact"};
  return (unsigned)s < GP_SCALING_NSOLVERS ? names[s] : "?";
}

void gp_scaling_opts_defaults(gp_scaling_opts *o) {
  o->nbasis = 64;
  o->basis = GP_BASIS_COSINE;
  o->solvers = (1u << GP_SCALING_NSOLVERS) - 1;
  o->check = 1;
}

/* Pruefer phase of -(E q')' = nu gamma q over the two parts, free ends
 * (the friction-elastic limit, lambda = 1, eta = 0); its first root
 * Phi = pi is the eps^3 coefficient when both parts are critical. */
static double phase0(double nu, const gp_model *m) {
  double k[2], Z[2];
  for (int a = 0; a < 2; a++) {
    k[a] = sqrt(m->part[a].gamma * nu / m->part[a].E);
    Z[a] = sqrt(m->part[a].gamma * nu * m->part[a].E);
  }
  double phl = k[0] * m->part[0].L0, sl = sin(phl), cl = cos(phl);
  double d = atan2(Z[0] * sl, Z[1] * cl) - atan2(sl, cl);
  if (d > M_PI)
    d -= 2 * M_PI;
  else if (d < -M_PI)
    d += 2 * M_PI;
  return phl + d + k[1] * m->part[1].L0;
}

static double both_critical_coefficient(const gp_model *m) {
  double lo = 0, hi = 1;
  while (phase0(hi, m) < M_PI && hi < 1e300)
    hi *= 2;
  for (int it = 0; it < 400 && hi - lo > 1e-16 * hi; it++) {
    double mid = 0.5 * (lo + hi);
    if (phase0(mid, m) < M_PI)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

/* mu_1 by one Galerkin solver about base b, with its cond; K = 1. */
static int galerkin_mu1(const gp_model *m, const gp_spectrum_base *b, const gp_scaling_opts *o, int N,
                        gp_scaling_solver which, double *mu, double *cond) {
  int dim, st, n = 0;
  if ((st = gp_spectrum_system_dim(m, o->basis, N, &dim)))
    return st;
  gp_spectrum_system *s = gp_spectrum_system_alloc(dim);
  if (!s)
    return gp_error(GP_ENOMEM, "scaling: no memory for a pencil of dimension %d", dim);
  gp_spectrum_eig e[2];
  st = gp_spectrum_assemble_base(m, b, o->basis, N, s);
  if (!st) {
    if (which == GP_SCALING_ARPACK) {
      gp_spectrum_arpack_opts ao;
      gp_spectrum_arpack_defaults(&ao);
      st = gp_spectrum_solve_arpack(s, 1, &ao, NULL, e, &n);
    } else {
      st = gp_spectrum_solve_dense_form(s, 1, which == GP_SCALING_DENSE ? GP_DENSE_INVERTED : GP_DENSE_DIRECT, e, &n);
    }
  }
  gp_spectrum_system_free(s);
  if (!st && n < 1)
    st = gp_error(GP_ENOCONV, "scaling: %s returned no eigenvalue", gp_scaling_solver_name(which));
  if (!st) {
    *mu = e[0].re;
    *cond = e[0].cond;
  }
  return st;
}

int gp_spectrum_scaling(const gp_model *m, const double *eps, int n, const gp_scaling_opts *o, gp_scaling_point *pts,
                        gp_scaling_summary *sum) {
  if (m->drive != GP_DRIVE_IMPOSED)
    return gp_error(GP_EINVAL, "scaling: the threshold scaling is for the imposed-stress model: give sigma_b "
                               "(its value is replaced by s = E_c (1 - eps) at each eps), not zeta");
  if (n < 1)
    return gp_error(GP_EINVAL, "scaling: the eps grid needs at least 1 point (COUNT = %d)", n);
  for (int i = 0; i < n; i++) {
    if (!(eps[i] > 0 && eps[i] <= 1))
      return gp_error(GP_EINVAL, "scaling: eps = %g must be in (0, 1]", eps[i]);
    if (i > 0 && !(eps[i] < eps[i - 1]))
      return gp_error(GP_EINVAL, "scaling: the eps grid must be strictly decreasing (FROM > TO)");
  }
  if (o->nbasis < 3 || o->nbasis > GP_SPECTRUM_NBASIS_MAX / 2)
    return gp_error(GP_EINVAL, "scaling: --basis N = %d must be an integer from 3 to %d", o->nbasis,
                    GP_SPECTRUM_NBASIS_MAX / 2);
  memset(sum, 0, sizeof *sum);
  /* Critical part(s), coefficient and crossover. */
  int c = 0;
  if (m->nparts == 2)
    c = m->part[0].E < m->part[1].E ? 0 : m->part[1].E < m->part[0].E ? 1 : 2;
  sum->critical = m->nparts == 2 ? c : 0;
  const gp_part *pc = &m->part[c == 2 ? 0 : c];
  if (c == 2)
    sum->coefficient = both_critical_coefficient(m);
  else
    sum->coefficient = pc->E * M_PI * M_PI / (pc->gamma * pc->L0 * pc->L0);
  sum->eps_c = pc->L0 * sqrt(pc->gamma / pc->eta) / M_PI;
  if (c == 2) /* the longer-wavelength scale of the whole tissue */
    sum->eps_c = m->L0 * sqrt(fmin(m->part[0].gamma / m->part[0].eta, m->part[1].gamma / m->part[1].eta)) / M_PI;

  for (int i = 0; i < n; i++) {
    gp_scaling_point *p = &pts[i];
    p->eps = eps[i];
    double e3 = eps[i] * eps[i] * eps[i];
    p->asymptote = -sum->coefficient * e3;
    if (m->nparts == 1) {
      double x = pc->eta * M_PI * M_PI * eps[i] * eps[i] / (pc->gamma * m->L0 * m->L0);
      p->exponent_analytic = 3 - 2 * x / (1 + x);
    } else {
      p->exponent_analytic = NAN;
    }
    gp_spectrum_base b;
    int st = gp_spectrum_base_at_eps(m, eps[i], &b);
    if (st)
      return st;
    for (int k = 0; k < GP_SCALING_NSOLVERS; k++)
      p->mu[k] = p->est[k] = p->err[k] = p->exponent[k] = NAN;
    gp_spectrum_eig ex[1];
    st = gp_spectrum_exact_base(m, &b, 1, ex, NULL);
    if (st)
      return st; /* the reference must exist */
    p->mu[GP_SCALING_EXACT] = ex[0].re;
    p->est[GP_SCALING_EXACT] = ex[0].err; /* bracket plus the relation's rounding over its slope */
    double ref = ex[0].re;
    for (int k = 0; k < GP_SCALING_EXACT; k++) {
      if (!(o->solvers & (1u << k)))
        continue;
      double mu, cond, mu2 = NAN, cond2, mu4 = NAN, cond4;
      int dim = 0;
      if (galerkin_mu1(m, &b, o, o->nbasis, (gp_scaling_solver)k, &mu, &cond) ||
          gp_spectrum_system_dim(m, o->basis, o->nbasis, &dim))
        continue; /* NAN: this solver failed at this eps */
      double tail = 0;
      if (o->check) {
        if (galerkin_mu1(m, &b, o, 2 * o->nbasis, (gp_scaling_solver)k, &mu2, &cond2))
          continue;
        /* The truncation error of mu(N) is the sum of the drifts of all later doublings.  With the
         * drift of the next doubling d2 as well, the tail is d1/(1 - q), q = d2/d1 (a geometric
         * tail; q >= 1/2 assumed, the cosine basis's order 1 at the interface kink; a margin of 1.25
         * for a ratio still settling (E_r = 1.0001 E_l, L_r0 = 1: 1.02x over 2 d1); at most 10 d1);
         * without a third level (4N beyond dimension 2048) 4 d1.  2 d1 alone was exceeded before the
         * asymptotic order set in (N = 16, eps = 0.9: 1.13x). */
        double d1 = fabs(mu - mu2);
        int d4;
        tail = 4 * d1;
        if (gp_spectrum_system_dim(m, o->basis, 4 * o->nbasis, &d4) == GP_OK && d4 <= 2048 &&
            4 * o->nbasis <= GP_SPECTRUM_NBASIS_MAX &&
            galerkin_mu1(m, &b, o, 4 * o->nbasis, (gp_scaling_solver)k, &mu4, &cond4) == GP_OK) {
          double q = d1 > 0 ? fabs(mu2 - mu4) / d1 : 0;
          tail = d1 * fmin(10.0, 1.25 / (1 - fmin(fmax(q, 0.5), 0.9)));
        }
        tail /= fabs(mu);
      }
      p->mu[k] = mu;
      /* The rounding term: cond (componentwise, at the computed vector) times the entries' and the
       * factorisations' relative rounding, taken as max(16, dim) DBL_EPSILON (LAPACK's bounds carry a
       * factor of the dimension; 16 alone was exceeded 4.5x by the cosine basis at N = 200 on two
       * parts near the threshold, where the rounding of the assembled K_E dominates).
       * e bounds |mu - mu_exact| relative to the computed |mu|; relative to the exact rate (what err
       * measures) that is e/(1 - e), and no bound at all once e reaches 1/2: the first-order
       * estimate is taken at the computed eigenvector and value, which then carry no digits (direct
       * dense at eps = 1e-8 gave e = 13 where the error was 4.6e9). */
      double e = tail + fmax(16.0, (double)dim) * cond * DBL_EPSILON + (k == GP_SCALING_ARPACK ? DBL_EPSILON : 0.0);
      p->est[k] = e < 0.5 ? e / (1 - e) : INFINITY;
    }
    for (int k = 0; k < GP_SCALING_NSOLVERS; k++)
      p->err[k] = fabs(p->mu[k] - ref) / fabs(ref);
    /* The fix it replaces: s rounded, 1 - s/E_c recomputed from it. */
    p->naive_err = NAN;
    if (o->solvers & (1u << GP_SCALING_DENSE)) {
      gp_model mn = *m;
      mn.s = mn.sigma_b = pc->E * (1 - eps[i]);
      gp_spectrum_base bn;
      double mu, cond;
      if (gp_spectrum_base_of(&mn, &bn) == GP_OK &&
          galerkin_mu1(&mn, &bn, o, o->nbasis, GP_SCALING_DENSE, &mu, &cond) == GP_OK)
        p->naive_err = fabs(mu - ref) / fabs(ref);
    }
  }
  gp_clear_error();
  /* Exponents: centred differences in ln eps (one-sided at the ends). */
  for (int k = 0; k < GP_SCALING_NSOLVERS; k++)
    for (int i = 0; i < n && n > 1; i++) {
      int a = i > 0 ? i - 1 : i, b = i < n - 1 ? i + 1 : i;
      pts[i].exponent[k] = (log(fabs(pts[b].mu[k])) - log(fabs(pts[a].mu[k]))) / (log(pts[b].eps) - log(pts[a].eps));
    }
  /* Accuracy limits per solver and tolerance. */
  for (int k = 0; k < GP_SCALING_NSOLVERS; k++)
    for (int t = 0; t < 2; t++) {
      sum->claimed[k][t] = sum->lost[k][t] = NAN;
      for (int i = 0; i < n; i++) {
        if (!(pts[i].est[k] <= scaling_tols[t]))
          break;
        sum->claimed[k][t] = pts[i].eps;
      }
      for (int i = 0; i < n; i++)
        if (!(pts[i].err[k] <= scaling_tols[t])) {
          sum->lost[k][t] = pts[i].eps;
          break;
        }
    }
  return GP_OK;
}
