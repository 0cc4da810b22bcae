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
#include <complex.h>
#include <float.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_poly.h>
#include <gsl/gsl_roots.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"
#include "core/gsl_init.h"
#include "spectrum/count.h"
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

/* Phi(nu) - n pi without forming Phi near n pi.  Phi = phl + A - atan2(sl, cl)
 * + k_r L_r, A = atan2(Z_l sl, Z_r cl), and phl - atan2(sl, cl) = 2 pi j
 * exactly (an integer), so Phi - n pi = (A - p pi) + k_r L_r, p = n - 2j;
 * A - p pi is the angle of (Z_r cl, Z_l sl) turned by p pi (an exact sign
 * change for odd p), taken by atan2 near 0 where it is accurate relative to
 * itself, plus a whole number of turns.  Formed as Phi - n pi in double,
 * the root carries an absolute phase noise ~ DBL_EPSILON |Phi| over a slope
 * that can be tiny: near the threshold with Z_l << Z_r (eps = 1e-8,
 * L_l0 = 100: Phi' nu ~ 1e-5) the root was 2.8e-11 off (mpmath: 50 digits).
 * *noise (may be NULL): a bound on the rounding of the value returned. */
static double phase_rel(double nu, const two_part *t, double *noise) {
  double k[2], Z[2];
  for (int a = 0; a < 2; a++) {
    double G = t->G0[a] - nu * t->Ge[a];
    k[a] = sqrt(t->gl[a] * nu / G);
    Z[a] = sqrt(t->gl[a] * nu * G);
  }
  double phl = k[0] * t->len[0], phr = k[1] * t->len[1];
  double sl = sin(phl), cl = cos(phl);
  double j = nearbyint((phl - atan2(sl, cl)) / (2 * M_PI));
  double n = nearbyint(t->target / M_PI), p = n - 2 * j;
  double sg = fmod(fabs(p), 2.0) == 1.0 ? -1.0 : 1.0;
  double A = atan2(Z[0] * sl, Z[1] * cl), As = atan2(sg * Z[0] * sl, sg * Z[1] * cl);
  double turns = nearbyint((A - p * M_PI - As) / (2 * M_PI));
  double v = As + phr + 2 * M_PI * turns;
  if (noise) /* each term to a few ulps; sl, cl, k are functions of nu (their rounding is an input error) */
    *noise = 8 * DBL_EPSILON * (fabs(As) + phr + 2 * M_PI * fabs(turns));
  return v;
}

static double phase_f(double nu, void *p) { return phase_rel(nu, (const two_part *)p, NULL); }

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
  gp_gsl_init(); /* GSL's aborting handler off, once (core/gsl_init.c) */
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
    out[n - 1].mode = 0;
    {
      /* Error bound: the bracket, plus the rounding of the phase (~ 16
       * DBL_EPSILON (|Phi| + 1), its inputs included) over its slope. */
      double h = 1e-6 * r, n0, n1, n2;
      double dphi = (phase_rel(r + h, &t, &n1) - phase_rel(r - h, &t, &n2)) / (2 * h);
      double v = phase_rel(r, &t, &n0);
      /* noise of the phase difference at r (its value there is itself a bound on the distance to the
       * root over the slope); the inputs' rounding (gamma lambda, E/lambda^2, nu) moves the root by a
       * few DBL_EPSILON relative (Phi depends on them through square roots) */
      double noise = 2 * n0 + fabs(v);
      double slope_err = (n1 + n2) / (2 * h);
      out[n - 1].err =
          (x1 - x0) / r + 8 * DBL_EPSILON + (dphi > 2 * slope_err ? 2 * noise / ((dphi - slope_err) * r) : INFINITY);
    }
    lo = r;
  }
  gsl_root_fsolver_free(sv);
  return st;
}

/* The eigenfunction of the two-part relation at nu = -mu (0 < nu < nu_acc): q = cos(k_l X') on the left
 * part and, from the continuity of q and w = G q_X at the interface, cos(phl) cos(k_r Y)
 * - (Z_l/Z_r) sin(phl) sin(k_r Y), Y = X' - L_l0, on the right (phl = k_l L_l0; the Pruefer form of the
 * header); at X'_k = k L0/(npts - 1).  1 (nothing written) outside (0, nu_acc). */
int gp_spectrum_exact_two_part_q(const gp_model *m, const gp_spectrum_base *b, double nu, int npts, double *q) {
  if (m->drive != GP_DRIVE_IMPOSED || m->nparts != 2 || npts < 2 || !(nu > 0))
    return 1;
  double k[2], Z[2];
  for (int a = 0; a < 2; a++) {
    const gp_part *pt = &m->part[a];
    double gl = pt->gamma * b->lambda[a], G = pt->E / (b->lambda[a] * b->lambda[a]) - nu * pt->eta / b->lambda[a];
    if (!(G > 0))
      return 1;
    k[a] = sqrt(gl * nu / G), Z[a] = sqrt(gl * nu * G);
  }
  double Ll = m->part[0].L0, phl = k[0] * Ll, cl = cos(phl), sl = (Z[0] / Z[1]) * sin(phl);
  for (int i = 0; i < npts; i++) {
    double X = m->L0 * i / (npts - 1);
    q[i] = X > Ll ? cl * cos(k[1] * (X - Ll)) - sl * sin(k[1] * (X - Ll)) : cos(k[0] * X);
  }
  return isfinite(cl) && isfinite(sl) ? GP_OK : 1;
}

/* ---- active model, rho_bc = neumann, homogeneous mechanics ----------------
 *
 * With e^{mu t} and S = delta sigma, w = q_X, G = E/lambda*^2 + mu eta/lambda*,
 * Cz = zeta f'(rho0): S = G w - Cz r, the X-derivative of the force balance
 * gamma lambda* mu w = S_XX, and the density equation (times lambda*)
 * lambda* mu r = -rho0 mu w - kappa lambda* r + (D/lambda*) r_XX give, with
 * w = (S + Cz r)/G, the constant-coefficient system u'' = M(mu) u for
 * u = (S, r):
 *   M11 = gamma lambda* mu/G,               M12 = M11 Cz,
 *   M21 = lambda* rho0 mu/(D G),            M22 = (lambda* / D)((mu + kappa) lambda* + rho0 mu Cz/G),
 * with S = 0 and r_X = 0 at X' = 0 and X' = L0 (q = S_X/(gamma lambda* mu);
 * the translation q = const has S = r = 0 and is not a solution here).
 * From u(0) = (0, r0), u'(0) = (S0', 0):
 *   u(L) = Ch u(0) + Sh u'(0),  u'(L) = M Sh u(0) + Ch u'(0),
 *   Ch = cosh(sqrt(M) L0),  Sh = sinh(sqrt(M) L0) sqrt(M)^{-1}
 * (entire functions of M, so no branch of the square root is chosen), and
 * S(L) = r_X(L) = 0 leaves the 2x2 determinant
 *   D(mu) = Ch12 Ch21 - Sh11 (M Sh)22 = 0.
 * Evaluated as it stands D is rounding noise (its terms grow like
 * e^{(z1 + z2) L0}, z_j^2 the eigenvalues of M); it is evaluated in the
 * scaled form Dh of neu_det below, which is exact algebra, not an
 * approximation.
 * Checks: Cz = 0 gives the passive rates (Sh11 = 0: M11 = -(n pi/L0)^2) and
 * the density rates -kappa - D k^2/lambda*^2 ((M Sh)22 = 0); D(0) != 0 for
 * kappa > 0 (mu = 0 is not a rate), D(0) = 0 for kappa = 0 (the extra
 * neutral mode).  D is real on the real axis and analytic except at
 * mu = -E/(eta lambda*) (G = 0), where the rates accumulate.
 *
 * Roots: Galerkin estimates (per-part polynomial basis, an independent
 * discretisation) are refined on D itself: real estimates by a sign-change
 * bracket and GSL's Brent solver, complex ones by complex Newton (central
 * difference derivative).  No root is missed: the argument principle,
 * (1/2 pi) times the change of arg D along a rectangle that holds the
 * refined roots and keeps clear of the accumulation point, must equal the
 * number of refined roots inside, or the solver fails (GP_ENOCONV). */
typedef struct neu_par {
  double gl, P0, Ge, Cz, rho0, kappa, D, lam, L;
} neu_par;

/* count.c's proven bound on the eigenvalues with re >= 0: |mu| <= rho0 |zeta f'(rho0)|/eta
 * (Ge = eta/lambda*, Cz = zeta f'(rho0)); as gp_neu_bound. */
static double neu_bound(const neu_par *p) { return p->rho0 * fabs(p->Cz) / (p->lam * p->Ge); }

/* M(mu) and, multiplied by G, its characteristic polynomial pieces. */
static void neu_M(double complex mu, const neu_par *p, double complex m[4]) {
  double complex G = p->P0 + mu * p->Ge;
  m[0] = p->gl * mu / G;
  m[1] = m[0] * p->Cz;
  m[2] = p->lam * p->rho0 * mu / (p->D * G);
  m[3] = (p->lam / p->D) * ((mu + p->kappa) * p->lam + p->rho0 * mu * p->Cz / G);
}

/* tanh(zL)/z and z tanh(zL), even in z; sech(zL). */
static double complex tanc(double complex z, double L) {
  return cabs(z * L) < 1e-5 ? L * (1 - z * z * L * L / 3) : ctanh(z * L) / z;
}

/* The scaled dispersion function.  With eigenvectors v_j = (m12, nu_j - m11)
 * of M, c_j = cosh(z_j L), s_j = sinh(z_j L), A = nu2 - m11, B = nu1 - m11,
 * the determinant above is, exactly,
 *   D (nu1 - nu2)^2 = -2AB + 2AB c1 c2 - s1 s2 (A^2 z2/z1 + B^2 z1/z2),
 * (using s_j^2 = c_j^2 - 1), whose terms are ~ e^{(z1 + z2) L}: evaluated
 * as it stands the determinant is pure rounding noise once Re(z L) ~ 30.
 * Dividing by c1 c2 gives the well-scaled
 *   Dh = 2AB (1 - sech(z1 L) sech(z2 L)) - A^2 (t1/z1)(t2 z2) - B^2 (t1 z1)(t2/z2),
 * t_j = tanh(z_j L), even in each z_j and symmetric under nu1 <-> nu2, so it
 * is analytic in mu away from G = 0 and from the poles c1 c2 = 0; its extra
 * zeros are those of (nu1 - nu2)^2.  Roots are sought on Dh; the counting
 * in neu_count corrects for its poles and extra zeros. */
/* log cosh(w) without overflow (any branch). */
static double complex log_cosh(double complex w) {
  return creal(w) >= 0 ? w + clog(0.5 * (1 + cexp(-2 * w))) : -w + clog(0.5 * (1 + cexp(2 * w)));
}

/* Dh; *terms (may be NULL) the size of its terms; *logfac (may be NULL)
 * log(c1 c2) - 2 log(nu1 - nu2), so that log D = log Dh + *logfac. */
static double complex neu_det_t(double complex mu, const neu_par *p, double *terms, double complex *logfac) {
  double complex m[4];
  neu_M(mu, p, m);
  double complex half = 0.5 * (m[0] - m[3]), delta = csqrt(half * half + m[1] * m[2]), mid = 0.5 * (m[0] + m[3]);
  double complex nu1 = mid + delta, nu2 = mid - delta;
  double complex z1 = csqrt(nu1), z2 = csqrt(nu2);
  double complex A = -half - delta, B = -half + delta; /* nu2 - m11, nu1 - m11 */
  double L = p->L;
  double complex sech12 = 1 / (ccosh(z1 * L) * ccosh(z2 * L));
  if (!isfinite(cabs(sech12)))
    sech12 = 0;
  double complex tz1 = tanc(z1, L), tz2 = tanc(z2, L);
  double complex t0 = 2 * A * B * (1 - sech12), t1 = A * A * tz1 * (nu2 * tz2), t2 = B * B * (nu1 * tz1) * tz2;
  if (terms) /* the size of the terms: the rounding noise of Dh is ~ DBL_EPSILON times it */
    *terms = cabs(t0) + cabs(t1) + cabs(t2) + 2 * cabs(A * B) * (1 + cabs(sech12));
  if (logfac)
    *logfac = log_cosh(z1 * L) + log_cosh(z2 * L) - 2 * clog(nu1 - nu2);
  return t0 - t1 - t2;
}

static double complex neu_det(double complex mu, const neu_par *p) { return neu_det_t(mu, p, NULL, NULL); }

/* |nu1 - nu2|/(|nu1| + |nu2|) at mu: near 0 at the zeros of (nu1 - nu2)^2,
 * which are zeros of Dh but not of D. */
static double neu_split(double complex mu, const neu_par *p) {
  double complex m[4];
  neu_M(mu, p, m);
  double complex half = 0.5 * (m[0] - m[3]), delta = csqrt(half * half + m[1] * m[2]), mid = 0.5 * (m[0] + m[3]);
  return 2 * cabs(delta) / (cabs(mid + delta) + cabs(mid - delta) + 1e-300);
}

/* Roots mu of G det(M(mu) - nu I) = 0 (a quadratic in mu): G det = (gl lam^2/D) mu (mu + kappa)
 * - nu (gl mu + G m22) + nu^2 G, with G m22 = (lam/D)((mu + kappa) lam G + rho0 Cz mu). */
static int neu_nu_roots(const neu_par *p, double nu, double complex r[2]) {
  double k = p->lam / p->D;
  /* G m22 = k (lam (mu + kappa)(P0 + Ge mu) + rho0 Cz mu) = k (lam Ge mu^2 + (lam P0 + lam kappa Ge + rho0 Cz) mu + lam kappa P0) */
  double a2 = p->gl * p->lam * p->lam / p->D - nu * k * p->lam * p->Ge;
  double a1 = p->gl * p->lam * p->lam * p->kappa / p->D - nu * p->gl -
              nu * k * (p->lam * p->P0 + p->lam * p->kappa * p->Ge + p->rho0 * p->Cz) + nu * nu * p->Ge;
  double a0 = -nu * k * p->lam * p->kappa * p->P0 + nu * nu * p->P0;
  if (a2 == 0)
    return 0;
  double complex dsc = csqrt((double complex)(a1 * a1 - 4 * a2 * a0));
  double complex q = -0.5 * (a1 + (a1 >= 0 ? dsc : -dsc));
  r[0] = q / a2;
  r[1] = q != 0 ? a0 / q : 0;
  return 2;
}

static double neu_det_real(double x, void *p) { return creal(neu_det(x, p)); }

/* log D = log Dh + log(c1 c2) - 2 log(nu1 - nu2) (imaginary part modulo 2 pi):
 * D itself has no poles off the accumulation point, so its winding number
 * counts its zeros directly; its modulus (~ e^{(z1 + z2) L}) stays in
 * logarithms.  Dh, in contrast, has poles (c1 c2 = 0) and zeros interlaced
 * densely along the real axis once lambda* L0 is long, and its winding is
 * unreliable there. */
/* 0: wind log D; 1: wind log Dh (then poles and extra zeros are corrected for).  Per thread: sweep --jobs,
 * report and Python threads count roots at once. */
static _Thread_local int neu_form;
static double complex neu_logD(double complex mu, const neu_par *p, int *bad) {
  double complex lf;
  double T;
  double complex dh = neu_det_t(mu, p, &T, &lf);
  /* a sample where Dh is at its rounding noise has no reliable argument */
  if (!(cabs(dh) > 1e3 * DBL_EPSILON * T) || !isfinite(cabs(dh)) || !isfinite(cabs(lf))) {
    *bad = 1;
    return 0;
  }
  return neu_form ? clog(dh) : clog(dh) + lf;
}

static double wrap_pi(double d) { return d - 2 * M_PI * nearbyint(d / (2 * M_PI)); }

/* Change of arg D from a to b, subdividing until each piece turns by less
 * than pi/4 and |D| changes by less than a factor 4. */
static double arg_change(double complex a, double complex la, double complex b, double complex lb, const neu_par *p,
                         int depth, int *bad) {
  double dphi = wrap_pi(cimag(lb) - cimag(la)), lr = fabs(creal(lb) - creal(la));
  if ((fabs(dphi) < M_PI / 4 && lr < 1.4) || depth > 40) {
    if (depth > 40)
      *bad = 1;
    return dphi;
  }
  double complex m = 0.5 * (a + b), lm = neu_logD(m, p, bad);
  if (*bad)
    return 0;
  return arg_change(a, la, m, lm, p, depth + 1, bad) + arg_change(m, lm, b, lb, p, depth + 1, bad);
}

/* (1/2 pi) times the change of arg D along the rectangle, M samples per edge (*wind), and from the same
 * samples with M/2 per edge (*whalf, M even): the coarse piece between samples 2i and 2i + 2 is taken
 * whole where it turns by less than pi/4 and |D| changes by less than a factor 4, and is otherwise split
 * at sample 2i + 1 into the two fine pieces, which is what arg_change does with it (it splits at the
 * midpoint, the same point up to a rounding); so the coarse winding needs no samples of its own (it was a
 * pass of its own: a third of the contour's evaluations). */
static int neu_winding(const neu_par *p, double x0, double x1, double y0, double y1, int M, double *wind,
                       double *whalf) {
  double complex corner[5] = {x0 + I * y0, x1 + I * y0, x1 + I * y1, x0 + I * y1, x0 + I * y0};
  double total = 0, half = 0;
  int bad = 0;
  for (int e = 0; e < 4 && !bad; e++) {
    double complex a = corner[e], la = neu_logD(a, p, &bad), la2 = la;
    double c_prev = 0;
    for (int i = 0; i < M && !bad; i++) {
      double complex b = corner[e] + (corner[e + 1] - corner[e]) * (i + 1) / M, lb = neu_logD(b, p, &bad);
      if (bad)
        break;
      double c = arg_change(a, la, b, lb, p, 0, &bad);
      total += c;
      if (i % 2 == 0)
        c_prev = c;
      else {
        double dphi = wrap_pi(cimag(lb) - cimag(la2)), lr = fabs(creal(lb) - creal(la2));
        half += fabs(dphi) < M_PI / 4 && lr < 1.4 ? dphi : c_prev + c;
        la2 = lb;
      }
      a = b, la = lb;
    }
  }
  *wind = total / (2 * M_PI), *whalf = half / (2 * M_PI);
  return bad;
}

/* Zeros of D in the rectangle by the argument principle: the winding number
 * is computed with M/2 and M samples per edge (one pass, neu_winding), M
 * doubled from 128 until both agree and are integers (up to 4096 samples
 * per edge). */
static int neu_count_form(const neu_par *p, int form, double x0, double x1, double y0, double y1, int *count) {
  double w1 = NAN, w2 = NAN;
  int ok = 0;
  neu_form = form;
  for (int M = 128; M <= 4096 && !ok; M *= 2) { /* w1: the winding with M/2 samples per edge */
    if (neu_winding(p, x0, x1, y0, y1, M, &w2, &w1))
      return 1; /* a sample at the noise floor: this contour cannot be used */
    ok = isfinite(w1) && fabs(w1 - w2) < 0.25 && fabs(w2 - nearbyint(w2)) < 0.1;
  }
  if (!ok)
    return 1;
  int poles = 0, extra = 0;
  if (form == 1) {
    /* Zeros of Dh = zeros of D + zeros of (nu1 - nu2)^2 - poles (c1 c2 = 0,
     * i.e. nu_j = -((n + 1/2) pi/L)^2).  Both are roots of polynomials in mu:
     * G^2 (nu1 - nu2)^2 = (gl mu - G m22)^2 + 4 G m12 G m21 (a quartic), and
     * the quadratics of neu_nu_roots. */
#define INSIDE(z) (creal(z) > x0 && creal(z) < x1 && cimag(z) > y0 && cimag(z) < y1)
    for (int n = 0; n < 20000; n++) {
      double nu = -((n + 0.5) * M_PI / p->L) * ((n + 0.5) * M_PI / p->L);
      double complex r[2];
      int nr = neu_nu_roots(p, nu, r);
      for (int j = 0; j < nr; j++)
        poles += INSIDE(r[j]);
    }
    double k = p->lam / p->D;
    double k2 = k * p->lam * p->Ge, k1 = k * (p->lam * p->P0 + p->lam * p->kappa * p->Ge + p->rho0 * p->Cz),
           k0 = k * p->lam * p->kappa * p->P0;
    double e2 = -k2, e1 = p->gl - k1, e0 = -k0; /* gl mu - G m22 */
    double c4 = e2 * e2, c3 = 2 * e2 * e1, c2 = e1 * e1 + 2 * e2 * e0 + 4 * p->gl * p->Cz * p->lam * p->rho0 / p->D,
           c1 = 2 * e1 * e0, c0 = e0 * e0;
    double cf[5] = {c0, c1, c2, c3, c4}, zr[8];
    gsl_poly_complex_workspace *w = gsl_poly_complex_workspace_alloc(5);
    if (!w || gsl_poly_complex_solve(cf, 5, w, zr) != GSL_SUCCESS) {
      gsl_poly_complex_workspace_free(w);
      return 1;
    }
    gsl_poly_complex_workspace_free(w);
    for (int j = 0; j < 4; j++)
      extra += INSIDE(zr[2 * j] + I * zr[2 * j + 1]);
#undef INSIDE
  }
  *count = (int)lround(w2) + poles - extra;
  return GP_OK;
}

/* Roots of D in the rectangle by the argument principle, on log D (no
 * poles) or on Dh (poles and the zeros of (nu1 - nu2)^2 corrected for),
 * each on the rectangle and on two enlarged ones; a count is used only if
 * no sample on its contour lies at the noise floor of Dh and the winding
 * number has settled (M and 2M samples per edge agree).  *count: -1 when
 * no contour gave a reliable count; *disagree: a reliable count other than
 * `found`. */
static void neu_count(const neu_par *p, double x0, double x1, double y0, double y1, int found, int offset, int *count,
                      int *disagree) {
  *count = -1, *disagree = 0;
  for (int v = 0; v < 3; v++) {
    double xx1 = x1 * (1 + 0.37 * v) + 0.05 * v, yy0 = y0 * (1 + 0.41 * v) - 0.05 * v, yy1 = -yy0;
    (void)y1;
    for (int form = 0; form < 2; form++) {
      int c;
      if (neu_count_form(p, form, x0, xx1, yy0, yy1, &c))
        continue;
      c -= offset;
      if (c == found) {
        *count = c;
        return;
      }
      *disagree = 1, *count = c;
    }
  }
}

/* Error bound of a computed root x of Dh: the rounding noise of Dh there
 * (32 DBL_EPSILON times the size of its terms, plus |Dh(x)|) divided by
 * |Dh'(x)| (a simple root), or, where that exceeds sqrt(2 noise/|Dh''|),
 * the latter (a double or nearly double root, whose error is ~ sqrt of the
 * noise); a factor 2 for the finite-difference derivatives.  Absolute. */
static double neu_err(const neu_par *p, double complex x) {
  double T;
  double complex f = neu_det_t(x, p, &T, NULL);
  double ax = cabs(x) > 0 ? cabs(x) : 1e-300, h1 = 1e-6 * ax, h2 = 1e-3 * ax;
  double complex d1 = (neu_det(x + h1, p) - neu_det(x - h1, p)) / (2 * h1);
  double complex d2 = (neu_det(x + h2, p) - 2 * f + neu_det(x - h2, p)) / (h2 * h2);
  double noise = 32 * DBL_EPSILON * T + cabs(f);
  double e1 = cabs(d1) > 0 ? noise / cabs(d1) : INFINITY, e2 = cabs(d2) > 0 ? sqrt(2 * noise / cabs(d2)) : INFINITY;
  return 2 * (e1 <= e2 ? e1 : e2);
}

/* Dh in long double (x86: 64-bit significand; the same algebra as neu_det_t).  In double, the
 * rounding of the sums through which mu enters (mu + kappa, P0 + mu Ge, the entries of M and the
 * discriminant) leaves a band of noise about a root that is wider than 32 DBL_EPSILON times the size
 * of Dh's terms: the roots refined from different estimates differed by up to 9e-13 relative
 * (zeta 3.025, kappa 30) against a bound of 1.6e-14, and 31 of 756 roots on the neumann plane
 * were further from the converged poly Galerkin value (N = 128/256) than their bound, by up to 220
 * times.  A few Newton steps on this Dh put the root within a rounding of the double result. */
typedef long double complex neu_ldc;
static neu_ldc neu_det_ld(neu_ldc mu, const neu_par *p) {
  long double P0 = p->P0, Ge = p->Ge, gl = p->gl, Cz = p->Cz, rho0 = p->rho0, kap = p->kappa, D = p->D, lam = p->lam;
  long double L = p->L;
  neu_ldc G = P0 + mu * Ge, m0 = gl * mu / G, m1 = m0 * Cz, m2 = lam * rho0 * mu / (D * G);
  neu_ldc m3 = (lam / D) * ((mu + kap) * lam + rho0 * mu * Cz / G);
  neu_ldc half = 0.5L * (m0 - m3), delta = csqrtl(half * half + m1 * m2), mid = 0.5L * (m0 + m3);
  neu_ldc nu1 = mid + delta, nu2 = mid - delta, z1 = csqrtl(nu1), z2 = csqrtl(nu2);
  neu_ldc A = -half - delta, B = -half + delta;
  neu_ldc sech12 = 1 / (ccoshl(z1 * L) * ccoshl(z2 * L));
  if (!isfinite(cabsl(sech12)))
    sech12 = 0;
  neu_ldc tz1 = cabsl(z1 * L) < 1e-5L ? L * (1 - z1 * z1 * L * L / 3) : ctanhl(z1 * L) / z1;
  neu_ldc tz2 = cabsl(z2 * L) < 1e-5L ? L * (1 - z2 * z2 * L * L / 3) : ctanhl(z2 * L) / z2;
  return 2 * A * B * (1 - sech12) - A * A * tz1 * (nu2 * tz2) - B * B * (nu1 * tz1) * tz2;
}

/* A root x of D (from the double refinement) polished by Newton on neu_det_ld (real roots on the real
 * axis), with its error bound *eabs (absolute): the noise band of neu_det_ld about the root, measured
 * (not modelled): the largest deviation nu of Dh from its tangent at 16 points within 16 DBL_EPSILON |x|
 * of x (along the axis for a real root, both directions for a complex one), over |Dh'|, doubled, plus
 * the rounding of x to double; a root closer than that span to another shows as curvature in nu.  x
 * unchanged and *eabs = -1 where Newton does not settle (a step below 16 DBL_EPSILON relative, or one that no
 * longer halves the last and is below 1e-10) within 12 steps or moves x by more than 1e-8
 * relative (another root, or a nearly double one: the double bound stands). */
static double complex neu_polish(const neu_par *p, double complex x0, double *eabs) {
  int real = cimag(x0) == 0, ok = 0;
  neu_ldc x = x0, df = 0;
  long double last = INFINITY;
  *eabs = -1;
  for (int it = 0; it < 12 && !ok; it++) {
    long double h = 1e-7L * cabsl(x);
    neu_ldc f = neu_det_ld(x, p);
    df = (neu_det_ld(x + h, p) - neu_det_ld(x - h, p)) / (2 * h);
    if (real)
      f = creall(f), df = creall(df);
    neu_ldc dx = f / df;
    if (!isfinite(cabsl(dx)))
      return x0;
    x -= dx;
    if (cabsl(x - (neu_ldc)x0) > 1e-8L * cabsl((neu_ldc)x0))
      return x0;
    /* settled: below 16 DBL_EPSILON, or no longer shrinking (the noise of Dh, which the band below measures) */
    long double ax = cabsl(dx);
    ok = it > 0 && (ax <= 16 * DBL_EPSILON * cabsl(x) || (ax > 0.5L * last && ax <= 1e-10L * cabsl(x)));
    last = ax;
  }
  if (!ok)
    return x0;
  double complex xd = real ? (double complex)(double)creall(x) : (double)creall(x) + I * (double)cimagl(x);
  neu_ldc xs = real ? (neu_ldc)creal(xd) : (neu_ldc)xd, f0 = neu_det_ld(xs, p);
  if (real)
    f0 = creall(f0);
  long double s = 2 * DBL_EPSILON * cabsl(xs), nu = cabsl(f0);
  for (int j = -8; j <= 8; j++) {
    for (int dir = 0; dir < (real ? 1 : 2); dir++) {
      if (j == 0)
        continue;
      neu_ldc d = dir ? I * (j * s) : (neu_ldc)(j * s), f = neu_det_ld(xs + d, p);
      if (real)
        f = creall(f);
      long double r = cabsl(f - (f0 + df * d));
      nu = r > nu ? r : nu;
    }
  }
  /* the rounding of the coefficients (lambda* and those derived from it, a few operations each): the change
   * of Dh when each is moved by 4 DBL_EPSILON relative */
  long double sens = 0;
  for (int c = 0; c < 9; c++) {
    neu_par q = *p;
    double *v[9] = {&q.gl, &q.P0, &q.Ge, &q.Cz, &q.rho0, &q.kappa, &q.D, &q.lam, &q.L};
    *v[c] *= 1 + 4 * DBL_EPSILON;
    neu_ldc f = neu_det_ld(xs, &q);
    sens += cabsl((real ? creall(f) : f) - f0);
  }
  if (!(cabsl(df) > 0) || !isfinite(nu) || !isfinite(sens))
    return x0;
  *eabs = (double)(2 * (nu + sens) / cabsl(df)) + DBL_EPSILON * cabs(xd);
  return xd;
}

static int neu_refine_real(const neu_par *p, double mu0, double hmax, double *mu, double *width) {
  /* Bracket by expanding about the estimate (no further than hmax: half the
   * distance to the nearest other estimate), then Brent to 2e-16 relative;
   * a sign change through a pole of Dh is rejected (1: fall back to Newton). */
  double h = 1e-9 * fabs(mu0) + 1e-300, a = mu0 - h, b = mu0 + h;
  double fa = neu_det_real(a, (void *)p), fb = neu_det_real(b, (void *)p);
  for (int it = 0; it < 60 && (fa > 0) == (fb > 0) && 2 * h <= hmax; it++) {
    h *= 2;
    a = mu0 - h, b = mu0 + h;
    fa = neu_det_real(a, (void *)p), fb = neu_det_real(b, (void *)p);
  }
  if ((fa > 0) == (fb > 0))
    return 1; /* no sign change near the estimate */
  gsl_root_fsolver *sv = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (!sv)
    return gp_error(GP_ENOMEM, "spectrum exact: no memory for the root solver");
  gsl_function F = {neu_det_real, (void *)p};
  gsl_root_fsolver_set(sv, &F, a, b);
  int status = GSL_CONTINUE;
  for (int it = 0; it < 500 && status == GSL_CONTINUE; it++) {
    if (gsl_root_fsolver_iterate(sv) != GSL_SUCCESS)
      break;
    status = gsl_root_test_interval(gsl_root_fsolver_x_lower(sv), gsl_root_fsolver_x_upper(sv), 0, 2e-16);
  }
  *mu = gsl_root_fsolver_root(sv);
  *width = (gsl_root_fsolver_x_upper(sv) - gsl_root_fsolver_x_lower(sv)) / fabs(*mu);
  gsl_root_fsolver_free(sv);
  double T, f = cabs(neu_det_t(*mu, p, &T, NULL));
  if (!(f <= 1e6 * DBL_EPSILON * T))
    return 1; /* a pole, not a root */
  return *width < 1e-13 ? GP_OK : 1;
}

static int neu_refine_complex(const neu_par *p, double complex mu0, double complex *mu, double *step) {
  /* Newton until the relative step is at rounding level (below 4 eps, or no
   * longer decreasing once below 1e-7); steps that shrink only linearly
   * (ratio ~ 1/2: a double root) switch to the doubled step, which
   * converges quadratically to a double root. */
  double complex x = mu0;
  double last = INFINITY;
  double mult = 1;
  for (int it = 0; it < 120; it++) {
    double complex h = 1e-7 * cabs(x);
    double complex f = neu_det(x, p), df = (neu_det(x + h, p) - neu_det(x - h, p)) / (2 * h);
    double complex dx = mult * f / df;
    double rel = cabs(dx) / cabs(x);
    if (!isfinite(rel))
      break;
    if (rel >= last && last < 1e-7) {
      *mu = x, *step = last;
      return GP_OK;
    }
    if (it > 3 && mult == 1 && rel > 0.35 * last && rel < 0.65 * last && last < 1e-2)
      mult = 2, dx *= 2;
    x -= dx;
    last = rel;
    if (last < 4 * DBL_EPSILON) {
      *mu = x, *step = last;
      return GP_OK;
    }
  }
  return 1;
}

typedef struct neu_root {
  double complex mu;
  double res, err; /* bracket width or last step; error bound (absolute) */
  int mult;
} neu_root;

static int cmp_root(const void *pa, const void *pb) {
  const neu_root *a = pa, *b = pb;
  if (creal(a->mu) != creal(b->mu))
    return creal(a->mu) > creal(b->mu) ? -1 : 1;
  return cimag(a->mu) > cimag(b->mu) ? -1 : cimag(a->mu) < cimag(b->mu) ? 1 : 0;
}

/* One attempt: Galerkin estimates at degree P (Kx of them), refined on Dh,
 * then counted.  Returns GP_OK with the roots when the count agrees, 1 when
 * it does not (*why says how), 2 when no degree can make it agree (given up), another status on a hard
 * failure. */
static int neu_attempt(const gp_model *m, const neu_par *p, int K, int P, int Kx, neu_root *root, int *nroot,
                       int *count, char *why, size_t whylen) {
  int dim, ne = 0, st;
  if ((st = gp_spectrum_system_dim(m, GP_BASIS_POLY, P, &dim)))
    return st;
  if (Kx > dim)
    Kx = dim;
  gp_spectrum_system *s = gp_spectrum_system_alloc(dim);
  gp_spectrum_eig *est = malloc((size_t)Kx * sizeof *est);
  if (!s || !est) {
    gp_spectrum_system_free(s), free(est);
    return gp_error(GP_ENOMEM, "spectrum exact: no memory for the Galerkin estimates");
  }
  st = gp_spectrum_assemble(m, GP_BASIS_POLY, P, s);
  if (!st) /* eigenvalues only (QZ without dtgevc and the back-transformation): the estimates need no vectors */
    st = gp_spectrum_solve_dense_nvec(s, Kx, 0, est, &ne);
  gp_spectrum_system_free(s);
  if (st) {
    free(est);
    return st;
  }
  int nr = 0;
  for (int j = 0; j < ne; j++) {
    if (est[j].im < 0) /* conjugate of the previous root */
      continue;
    double complex e0 = est[j].re + I * est[j].im, mu = e0;
    double dmin = INFINITY, res = 0;
    for (int k = 0; k < ne; k++)
      if (k != j)
        dmin = fmin(dmin, hypot(est[k].re - est[j].re, est[k].im - est[j].im));
    int rst = 1;
    if (est[j].im == 0) {
      double x = est[j].re;
      rst = neu_refine_real(p, est[j].re, isfinite(dmin) ? 0.5 * dmin : 1e-3 * fabs(x), &x, &res);
      if (rst == GP_OK)
        mu = x;
      else if (rst != 1) {
        free(est);
        return rst;
      }
    }
    if (rst == 1) /* complex estimate, or a real one without a sign change: Newton in the plane */
      rst = neu_refine_complex(p, e0, &mu, &res);
    if (rst)
      continue; /* not refined: the count below decides whether it mattered */
    if (fabs(cimag(mu)) <= 1e-13 * cabs(mu))
      mu = creal(mu);
    double eld;
    mu = neu_polish(p, mu, &eld);
    if (cabs(mu - e0) > 1e-3 * cabs(e0) + 1e-12)
      continue; /* converged to some other root: the estimate of that root refines it */
    if (neu_split(mu, p) < 1e-6)
      continue; /* a zero of (nu1 - nu2)^2, not of D */
    double err = eld >= 0 ? eld : neu_err(p, mu);
    /* A real estimate that Newton took off the axis by less than the root's own error bound: a
     * (nearly) double real root, at which Dh's noise gives Newton a spurious imaginary part
     * (zeta 2.75, kappa 0: two real roots 1.5e-12 apart, refined to 0.73833426167 +- 2.2e-11 i with
     * a bound of 6e-8, and counted as a pair of double roots: 4 where the contour holds 2). */
    if (est[j].im == 0 && cimag(mu) != 0 && fabs(cimag(mu)) <= err)
      mu = creal(mu);
    int dup = -1;
    for (int k = 0; k < nr && dup < 0; k++) {
      double d = fmin(cabs(root[k].mu - mu), cabs(conj(root[k].mu) - mu));
      if (d <= 1e-10 * cabs(mu) || d <= fmax(err, root[k].err))
        dup = k;
    }
    if (dup >= 0) { /* two estimates, one root: a double root when they were apart */
      root[dup].mult++;
      root[dup].err = fmax(root[dup].err, fmax(err, cabs(root[dup].mu - mu)));
      continue;
    }
    root[nr++] = (neu_root){.mu = creal(mu) + I * fabs(cimag(mu)), .res = res, .err = err, .mult = 1};
    if (cimag(mu) != 0)
      root[nr] = root[nr - 1], root[nr].mu = conj(root[nr].mu), nr++;
  }
  free(est);
  /* the conjugate copies carry the multiplicity of their pair */
  for (int k = 0; k < nr; k++)
    if (cimag(root[k].mu) < 0)
      for (int q = 0; q < nr; q++)
        if (root[q].mu == conj(root[k].mu))
          root[k].mult = root[q].mult, root[k].err = root[q].err;
  qsort(root, (size_t)nr, sizeof *root, cmp_root);
  if (m->kappa == 0) /* the extra neutral mode mu = 0: drop it */
    for (int j = 0; j < nr; j++)
      if (cabs(root[j].mu) <= 1e-12 * (cabs(root[0].mu) + 1e-300) || root[j].mu == 0) {
        memmove(root + j, root + j + 1, (size_t)(nr - j - 1) * sizeof *root);
        nr--;
        break;
      }
  /* The first Kp roots (with multiplicity) hold the K wanted; a pair is not
   * split and the vertical side of the contour is put in a gap of real parts
   * of at least 1e-3 of the scale (never next to a root). */
  int Kp = 0, have = 0;
  while (Kp < nr && have < K)
    have += root[Kp++].mult;
  while (Kp < nr && cimag(root[Kp - 1].mu) > 0)
    Kp++;
  double scale = 0, acc = -p->P0 / p->Ge;
  for (int j = 0; j < nr; j++)
    scale = fmax(scale, cabs(root[j].mu));
  while (Kp < nr && creal(root[Kp - 1].mu) - creal(root[Kp].mu) < 1e-3 * scale)
    Kp++;
  if (Kp >= nr) {
    snprintf(why, whylen, "only %d distinct roots were refined from %d Galerkin estimates at p = %d", nr, ne, P);
    return 1;
  }
  double maxim = 0, sc = 0;
  for (int j = 0; j < Kp; j++)
    maxim = fmax(maxim, fabs(cimag(root[j].mu))), sc = fmax(sc, cabs(root[j].mu));
  double x0 = 0.5 * (creal(root[Kp - 1].mu) + creal(root[Kp].mu)), x1 = fmax(creal(root[0].mu), 0) + 0.5 * sc + 0.1;
  double y1 = 2 * maxim + sc + 0.1;
  /* The contour must also hold the roots that the estimates at degree P cannot see: the neumann roots of
   * high n lie near the bulk modes, the 2x2 systems of k = n pi/L0 (those of rho_bc = rho0), every one of
   * which past the bound of active_modes.c is stable and real.  So the contour reaches past every bulk
   * mode right of x0, as it does past the refined roots: zeta 3.7, kappa 1 has the unstable pair
   * 0.196 +- 0.191i at n = 75, which p = 40 does not resolve; the contour about the refined roots
   * (x <= 0.1) did not hold it, and the relation certified a stable spectrum (-4.2e-5 first). */
  {
    gp_model mb = *m;
    mb.rho_bc = GP_RHO_BC_RHO0;
    int nb = 0;
    if (gp_spectrum_active_mode_bound(&mb, &nb)) {
      snprintf(why, whylen, "no bound on the modes that may lie right of %g (%s)", x0, gp_last_error());
      gp_clear_error();
      return 1;
    }
    double bx = -INFINITY, by = 0, bs = 0;
    long nright = 0;
    for (int n = 1; n <= nb; n++) {
      double re[2], im[2];
      if (gp_spectrum_active_mode(&mb, n, re, im))
        break;
      for (int j = 0; j < 2; j++)
        if (re[j] > x0)
          bx = fmax(bx, re[j]), by = fmax(by, fabs(im[j])), bs = fmax(bs, hypot(re[j], im[j])), nright++;
    }
    /* The roots of high n lie near the bulk modes: with far more of those right of x0 than the estimates
     * at any degree tried can refine (4 K + 40), no count can agree; give up now, with the reason, instead
     * of counting ~1e4-1e5 roots on every contour at every degree (zeta = 3.9999, kappa = 0.1: 290 s) */
    if (nright > 4 * (long)(4 * K + 40) + 100) {
      snprintf(why, whylen,
               "about %ld bulk modes (rho0 tissue) lie right of x = %g, the vertical side of the contour, far more "
               "than the %d roots the Galerkin estimates can refine",
               nright, x0, 4 * K + 40);
      return 2;
    }
    if (bx > -INFINITY)
      x1 = fmax(x1, fmax(bx, 0) + 0.5 * bs + 0.1), y1 = fmax(y1, 2 * by + bs + 0.1);
  }
  /* And every unstable root, wherever the estimates are: each eigenvalue with re >= 0 has
   * |mu| <= R = rho0 |zeta f'(rho0)|/eta (proven in count.c), so the contour reaches past R on the right
   * and above and below.  Without it the count's completeness rested on the degree-P estimates seeing
   * every unstable root: with the estimates started at P = 24, zeta 3.575 kappa 1 had its contour end at
   * x ~ 0.1, the unstable pairs 0.1528 +- 0.2879i (n = 53) outside it, and was certified stable. */
  {
    double R = 1.05 * neu_bound(p) + 0.01;
    if (isfinite(R))
      x1 = fmax(x1, R), y1 = fmax(y1, R);
  }
  /* And every stable root right of x0: the real ones are on [x0, 0), every non-real one has |mu| <= Rc
   * (count.c's second bound), so the contour reaches past Rc above and below.  Without it a stable pair
   * with re in (x0, 0) and |im| beyond the estimates' reach could be missed, and the order of the stable
   * roots (not the verdict) would be wrong. */
  {
    gp_neu_rel rel = {.gl = p->gl,
                      .P0 = p->P0,
                      .Ge = p->Ge,
                      .Cz = p->Cz,
                      .rho0 = p->rho0,
                      .kappa = p->kappa,
                      .D = p->D,
                      .lam = p->lam,
                      .ell = 0.5 * p->L,
                      .L0 = p->L};
    double Rc = 1.05 * gp_neu_complex_bound(&rel) + 0.01;
    if (isfinite(Rc) && x0 < 0)
      y1 = fmax(y1, Rc);
  }
  if (!(x0 > acc)) {
    snprintf(why, whylen, "the first %d roots reach the accumulation point %g", Kp, acc);
    return 1;
  }
  int inside = 0, cnt = -1, disagree = 0;
  for (int j = 0; j < nr; j++)
    inside += creal(root[j].mu) > x0 ? root[j].mult : 0;
  /* mu = 0 (kappa = 0) is inside and not among the roots */
  neu_count(p, x0, x1, -y1, y1, inside, m->kappa == 0 && x0 < 0, &cnt, &disagree);
  if (cnt != inside) {
    if (cnt < 0)
      snprintf(why, whylen,
               "no contour about [%g, %g] x [%g, %g] gave a reliable argument-principle count (the dispersion "
               "function is at its rounding noise there)",
               x0, x1, -y1, y1);
    else
      snprintf(why, whylen,
               "the argument principle counts %d roots in [%g, %g] x [%g, %g] but %d were refined from the "
               "Galerkin estimates at p = %d",
               cnt, x0, x1, -y1, y1, inside, P);
    return 1;
  }
  *count = cnt;
  *nroot = nr;
  return GP_OK;
}

/* ---- mode index from the relation's own eigenfunction ---------------------
 *
 * The problem is symmetric about the centre, Y = X' - L0/2 (constant coefficients, S = r_X = 0 at both
 * ends), so a simple root's eigenfunction is even or odd in Y.  With v_j the eigenvectors of M(mu),
 * z_j = sqrt(nu_j) (Re z_j >= 0) and h = L0/2, u = (S, r) is
 *   even S: sum_j a_j v_j e^{-z_j h} cosh(z_j Y),  odd S: sum_j b_j v_j e^{-z_j h} sinh(z_j Y),
 * and S(h) = r_X(h) = 0 leave the 2x2 systems (cp_j = 1 + e^{-2 z_j h}, cm_j = 1 - e^{-2 z_j h})
 *   even: [v_10 cp_1, v_20 cp_2; v_11 z_1 cm_1, v_21 z_2 cm_2] a = 0,
 *   odd:  [v_10 cm_1, v_20 cm_2; v_11 z_1 cp_1, v_21 z_2 cp_2] b = 0
 * (their determinants are the two factors of D).  The displacement is q = S_X/(gamma lambda* mu), so
 *   q ~ sum_j a_j v_j0 z_j (e^{z_j(Y - h)} - e^{-z_j(Y + h)})   (even S; odd S: b_j and +),
 * every exponent of real part <= 0 and no division (cosh(z h) may vanish): this two-ended form does
 * not overflow or lose the boundary layers however long the tissue (the shooting form from X' = 0
 * grows like e^{z L0}).  The index is then the one definition's (gp_spectrum_mode_index: the dominant
 * trapezoidal cosine coefficient, n <= 96 on 385 points) on this q instead of on the poly P = 48
 * pencil's eigenvector by inverse iteration (spectrum.c's pass, 27% of a default neumann spectrum's
 * instructions).  1 (left to that pass, unchanged) where the answer could depend on which
 * eigenfunction is used: nu_1 ~ nu_2 (eigenvectors ill-conditioned), a parity that is not clear (a
 * root of the other parity within ~1e-7), q at the rounding level of its terms (a density-only mode),
 * a second cosine coefficient within 1% of the first, or n > 16 (the P = 48 pencil stops resolving
 * the eigenfunctions at n ~ 23: its indices there are not the relation's).  Test
 * spectrum.neumann_modes: the same index as the Galerkin route on a grid of the plane. */
enum { NEU_MODE_NPG = 385, NEU_MODE_NMAX = 96 }; /* spectrum.c's MODE_NPG, MODE_NMAX (P = 48) */

/* The pieces of the even/odd forms at mu: z_j, v_j (form[j]: which of the two eigenvector forms, chosen
 * here when < 0), cp_j = 1 + e^{-2 z_j h} = 2 e^{-z_j h} cosh(z_j h), cm_j = 1 - e^{-2 z_j h}, and the
 * determinants of the even and odd systems.  nu_1 - m11 = B = delta - half, nu_2 - m11 = A = -half - delta,
 * nu_1 - m22 = -A, nu_2 - m22 = -B and A B = -m12 m21: the one of A, B without cancellation is formed
 * directly, the other from the product; likewise the smaller nu from nu_1 nu_2 = det M. */
typedef struct neu_sym_t {
  double complex z[2], v[2][2], cp[2], cm[2], T[2][2][2]; /* T[odd]: the system */
} neu_sym_t;

static void neu_sym(const neu_par *p, double complex mu, int form[2], neu_sym_t *s) {
  double complex m[4];
  neu_M(mu, p, m);
  double complex half = 0.5 * (m[0] - m[3]), delta = csqrt(half * half + m[1] * m[2]), pr = m[1] * m[2], A, B;
  if (cabs(half + delta) >= cabs(delta - half))
    A = -half - delta, B = -pr / A;
  else
    B = delta - half, A = -pr / B;
  double complex nu[2] = {m[0] + B, m[0] + A};
  if (cabs(nu[0]) < cabs(nu[1]))
    nu[0] = (m[0] * m[3] - pr) / nu[1];
  else if (cabs(nu[0]) > 0)
    nu[1] = (m[0] * m[3] - pr) / nu[0];
  double h = 0.5 * p->L;
  for (int j = 0; j < 2; j++) {
    double complex a0 = m[1], a1 = j ? A : B, b0 = j ? -B : -A, b1 = m[2];
    if (form[j] < 0)
      form[j] = cabs(b0) + cabs(b1) > cabs(a0) + cabs(a1);
    s->v[j][0] = form[j] ? b0 : a0, s->v[j][1] = form[j] ? b1 : a1;
    s->z[j] = csqrt(nu[j]);
    double complex g = cexp(-2 * s->z[j] * h);
    s->cp[j] = 1 + g, s->cm[j] = 1 - g;
    s->T[0][0][j] = s->v[j][0] * s->cp[j], s->T[0][1][j] = s->v[j][1] * s->z[j] * s->cm[j];
    s->T[1][0][j] = s->v[j][0] * s->cm[j], s->T[1][1][j] = s->v[j][1] * s->z[j] * s->cp[j];
  }
}

static double complex det2(double complex (*T)[2]) { return T[0][0] * T[1][1] - T[0][1] * T[1][0]; }

static int neu_mode(const neu_par *p, double complex mu, const double *ctab, int *mode) {
  if (!(neu_split(mu, p) >= 1e-6))
    return 1;
  int form[2] = {-1, -1};
  neu_sym_t s, s1;
  neu_sym(p, mu, form, &s);
  /* The parity: the determinant that vanishes at mu, i.e. that grows by far when mu moves by 1e-7
   * relative (a simple root known to ~1e-14: |det(mu)|/|det(mu + d)| ~ 1e-7), while the other stays
   * (ratio ~ 1 unless a root of that parity lies within ~d: then neither is taken). */
  neu_sym(p, mu + 1e-7 * cabs(mu), form, &s1);
  double rho[2];
  for (int o = 0; o < 2; o++)
    rho[o] = cabs(det2(s.T[o])) / cabs(det2(s1.T[o]));
  int odd = rho[1] < rho[0];
  if (!(rho[odd] <= 1e-3 && rho[!odd] >= 0.5) || !(cabs(s.v[0][0]) + cabs(s.v[0][1]) > 0) ||
      !(cabs(s.v[1][0]) + cabs(s.v[1][1]) > 0))
    return 1;
  /* the null vector from the row that is least reduced by cancellation relative to its terms' size */
  double complex(*T)[2] = s.T[odd];
  double sz[2];
  for (int r = 0; r < 2; r++) {
    double nat = 0;
    for (int j = 0; j < 2; j++)
      nat += 2 * cabs(s.v[j][r]) * (r ? cabs(s.z[j]) : 1);
    sz[r] = (cabs(T[r][0]) + cabs(T[r][1])) / (nat + DBL_MIN);
  }
  int row = sz[1] > sz[0];
  double complex c[2] = {T[row][1], -T[row][0]}, w[2];
  for (int j = 0; j < 2; j++)
    w[j] = c[j] * s.v[j][0] * s.z[j];
  /* q on the half grid k <= N/2 (N = npg - 1): q is odd about the centre for an even S, even for an odd
   * S, so c_n vanishes for n of the other parity and is twice the half sum otherwise (the point k = N/2
   * once); the trapezoidal weights (1/2 at k = 0) folded into q.  The mean that spectrum.c removes is
   * left: the trapezoidal cosine sums of a constant vanish for 1 <= n < 2N. */
  enum { N = NEU_MODE_NPG - 1, NH = N / 2 };
  double qr[NH + 1], qi[NH + 1], qmax = 0, tmax = 0, h = 0.5 * p->L;
  for (int k = 0; k <= NH; k++) {
    double Y = p->L * k / N - h;
    double complex q = 0;
    for (int j = 0; j < 2; j++) {
      double complex e = cexp(s.z[j] * (Y - h)), f = cexp(-s.z[j] * (Y + h)), term = w[j] * (odd ? e + f : e - f);
      q += term;
      tmax = fmax(tmax, cabs(term));
    }
    qmax = fmax(qmax, cabs(q));
    double wk = k == 0 ? 1.0 : k == NH ? 0.5 : 2.0; /* 2 x the trapezoidal weight, the centre once */
    qr[k] = wk * creal(q), qi[k] = wk * cimag(q);
  }
  if (!(qmax > 1e-8 * tmax) || !isfinite(qmax))
    return 1;
  double best = -1, second = -1;
  int n0 = 0;
  for (int n = odd ? 2 : 1; n <= NEU_MODE_NMAX; n += 2) {
    double cr = 0, ci = 0;
    for (int k = 0, ik = 0; k <= NH; k++, ik = ik + n >= 2 * N ? ik + n - 2 * N : ik + n)
      cr += ctab[ik] * qr[k], ci += ctab[ik] * qi[k];
    double a = hypot(cr, ci);
    if (a > best)
      second = best, best = a, n0 = n;
    else if (a > second)
      second = a;
  }
  /* n <= 16: the poly P = 48 pencil's eigenfunctions agree with these up to n = 22 on the test's grid
   * (1416 roots; from n = 23 on its index is not the relation's: it no longer resolves them) */
  if (!(second < 0.99 * best) || n0 > 16)
    return 1;
  *mode = n0;
  return GP_OK;
}

static int exact_neumann(const gp_model *m, const double lam[2], int K, gp_spectrum_eig *out, int *count) {
  const gp_part *pt = &m->part[0];
  neu_par p = {.gl = pt->gamma * lam[0],
               .P0 = pt->E / (lam[0] * lam[0]),
               .Ge = pt->eta / lam[0],
               .Cz = m->zeta * m->df0,
               .rho0 = m->rho0,
               .kappa = m->kappa,
               .D = m->D,
               .lam = lam[0],
               .L = m->L0};
  if (!(m->D > 0))
    return gp_error(GP_EDOM, "spectrum exact: the neumann dispersion relation needs D > 0 (D = %g)", m->D);
  /* Galerkin estimates (per-part polynomial basis), refined on Dh; if the
   * count disagrees, more estimates at a higher degree. */
  /* p = 128 and 160 only where 96 still disagrees with the count: a nearly double root whose Galerkin
   * estimates merge at p = 96 (zeta 12, kappa 1, E 3.5 on the fresh-machine build: 8 counted, 7 refined) */
  static const int Ps[5] = {40, 64, 96, 128, 160};
  int st = 1, nr = 0, cnt = 0, Kmax = 4 * K + 40;
  neu_root *root = malloc(2 * (size_t)Kmax * sizeof *root);
  if (!root)
    return gp_error(GP_ENOMEM, "spectrum exact: no memory");
  char why[400] = "";
  gp_gsl_init();                         /* GSL's aborting handler off, once (core/gsl_init.c) */
  for (int a = 0; a < 5 && st == 1; a++) /* 2: given up (no degree can do better) */
    st = neu_attempt(m, &p, K, Ps[a], a == 0 ? K + 8 : (a == 1 ? 2 * K + 16 : Kmax), root, &nr, &cnt, why, sizeof why);
  if (st == 1 || st == 2)
    st = gp_error(GP_ENOCONV,
                  "spectrum exact: %s; the neumann dispersion relation could not certify the roots here: use "
                  "--family poly (the Galerkin path, certified by its N-to-2N drift)",
                  why);
  if (!st) {
    if (count)
      *count = cnt;
    int k = 0;
    for (int j = 0; j < nr && k < K; j++)
      for (int c = 0; c < root[j].mult && k < K; c++, k++) {
        double a = cabs(root[j].mu);
        out[k] = (gp_spectrum_eig){.re = creal(root[j].mu),
                                   .im = cimag(root[j].mu),
                                   .residual = root[j].res,
                                   .drift = NAN,
                                   .cond = NAN,
                                   .err = a > 0 ? root[j].err / a : root[j].err,
                                   .resolved = 1};
      }
    if (k < K)
      st = gp_error(GP_ENOCONV, "spectrum exact: only %d of the %d roots asked for were found", k, K);
    /* mode indices from the relation's eigenfunction (simple roots; a conjugate shares its root's) */
    double ctab[2 * (NEU_MODE_NPG - 1)];
    for (int i = 0; i < 2 * (NEU_MODE_NPG - 1); i++) /* cos(pi i/(npg - 1)) over one period */
      ctab[i] = cos(M_PI * i / (NEU_MODE_NPG - 1));
    for (int j = 0; j < K && !st; j++) {
      if (j > 0 && out[j].im != 0 && out[j].re == out[j - 1].re && out[j].im == -out[j - 1].im) {
        out[j].mode = out[j - 1].mode;
        continue;
      }
      int simple = 1, mj = 0;
      for (int i = 0; i < nr; i++)
        if (creal(root[i].mu) == out[j].re && cimag(root[i].mu) == out[j].im)
          simple = root[i].mult == 1;
      if (simple && neu_mode(&p, out[j].re + I * out[j].im, ctab, &mj) == GP_OK)
        out[j].mode = mj;
    }
  }
  free(root);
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
      out[n - 1] = (gp_spectrum_eig){.re = -eps * a2,
                                     .im = 0,
                                     .residual = 0,
                                     .drift = NAN,
                                     .resolved = 1,
                                     .cond = NAN,
                                     .err = 8 * DBL_EPSILON,
                                     .mode = n};
    }
    return GP_OK;
  }
  if (m->drive == GP_DRIVE_IMPOSED)
    return exact_two_part(m, lam, K, out, count);
  if (m->nparts == 1 && m->rho_bc == GP_RHO_BC_RHO0) {
    /* The 2x2 closed forms; the least-stable K over every mode, by branch and bound (active_modes.c; was
     * every mode up to the bound + 4 K + 2000 evaluated and sorted: 1.4 M at zeta 3.9999, 2 s). */
    return gp_spectrum_active_modes_top(m, K, out, NULL);
  }
  if (m->nparts == 1 && m->rho_bc == GP_RHO_BC_NEUMANN)
    return exact_neumann(m, lam, K, out, count);
  return gp_error(GP_EINVAL,
                  "spectrum: no exact solver for the active model with %s%s; exact references exist for "
                  "imposed stress (one or two parts) and the active model with one part (rho_bc = rho0 "
                  "or neumann); use --solver dense or arpack",
                  m->nparts == 2 ? "two-part mechanics" : "rho_bc = ", m->nparts == 2 ? "" : gp_rho_bc_name(m->rho_bc));
}
