/*
 * closed.c - the paper's closed forms in overflow- and cancellation-free form.
 *
 * Rewrites used throughout (a >= 0):
 *   sech(a)            = 2 e^{-a} / (1 + e^{-2a})
 *   1 - sech(a)        = 2 sinh^2(a/2) / cosh(a)          (a < 1)
 *   sech(a) sinh(b)    = e^{b-a} (1 - e^{-2b}) / (1 + e^{-2a})   (b >= 0)
 *   -ln tanh(a)        = 2 atanh(e^{-2a}) = ln((1 + q)/(1 - q)), q = e^{-2a}
 * Exponents that can be large are formed in double-double (dd.h), so that
 * the rounding of L/ell or of ell itself does not cost |arg| ulps.
 */
#include <math.h>

#include "dd.h"
#include "growphase/gp_closed.h"
#include "growphase/gp_status.h"

double gp_sech(double a) {
  a = fabs(a);
  double q = exp(-a);
  return 2.0 * q / (1.0 + q * q);
}

double gp_one_minus_sech(double a) {
  a = fabs(a);
  if (a < 1.0) {
    double sh = sinh(0.5 * a);
    return 2.0 * sh * sh / cosh(a);
  }
  return 1.0 - gp_sech(a);
}

double gp_neg_log_tanh(double a) {
  double q = exp(-2.0 * a);
  if (q < 0.5)
    return 2.0 * atanh(q);
  return log1p(q) - log(-expm1(-2.0 * a));
}

/* sech(A) with A = d * sqrt(gamma/eta) formed in double-double. */
static double sech_over_ell(double d, dd inv_ell) {
  dd a = dd_mul(dd_from(fabs(d)), inv_ell);
  double q = dd_exp((dd){-a.hi, -a.lo});
  return 2.0 * q / (1.0 + q * q);
}

static int check_length(const char *who, const char *name, double L) {
  if (!(L > 0) || !isfinite(L))
    return gp_error(GP_EINVAL, "%s: %s = %g must be a finite number > 0", who, name, L);
  return GP_OK;
}

int gp_closed_velocity(const gp_part *pt, double s, double x, double L, double *v) {
  int st = check_length("velocity", "L", L);
  if (st)
    return st;
  double half = 0.5 * L;
  double ax = fabs(x);
  if (!(ax <= half))
    return gp_error(GP_EDOM, "velocity: x = %.17g is outside the tissue: must satisfy -L/2 <= x <= L/2 = %.17g", x,
                    half);
  double w = (s - pt->E) / pt->Z;
  dd inv = dd_inv_ell(pt->eta, pt->gamma);
  dd arg = dd_mul(dd_diff(ax, half), inv); /* (|x| - L/2)/ell <= 0 */
  double e1 = dd_exp(arg);
  double b = ax * inv.hi;   /* |x|/ell */
  double a = half * inv.hi; /* L/(2 ell) */
  double val = w * e1 * (-expm1(-2.0 * b)) / (1.0 + exp(-2.0 * a));
  *v = x < 0 ? -val : val;
  return GP_OK;
}

int gp_closed_growth_rate(const gp_part *pt, double s, double L, double *dLdt, double *asym) {
  int st = check_length("growth_rate", "L", L);
  if (st)
    return st;
  double w2 = 2.0 * (s - pt->E) / pt->Z;
  *asym = w2;
  *dLdt = w2 * tanh(0.5 * L / pt->ell);
  return GP_OK;
}

/* ln sinh(a), a > 0, without overflow. */
static double log_sinh(double a) {
  if (a < 20.0)
    return log(sinh(a));
  return a + log1p(-exp(-2.0 * a)) - M_LN2;
}

int gp_closed_growing_length(const gp_part *pt, double s, double L0, double t, double *L) {
  int st = check_length("growing_length", "L0", L0);
  if (st)
    return st;
  if (!(t >= 0) || !isfinite(t))
    return gp_error(GP_EINVAL, "growing_length: t = %g must be a finite number >= 0", t);
  if (!(s > pt->E))
    return gp_error(GP_EDOM,
                    "growing_length: the growing branch u = x needs s > E (here s = %.17g, E = %.17g); below the "
                    "threshold the tissue comes to rest, ask for `steady`",
                    s, pt->E);
  double a0 = 0.5 * L0 / pt->ell;
  double k = (s - pt->E) * t / pt->eta; /* w t/ell, with Z ell = eta */
  /* asinh(y), y = sinh(a0) e^k, in logarithms where y would overflow: ln y = ln sinh(a0) + k, and
   * asinh(y) = ln y + ln 2 + 1/(4 y^2) + O(y^-4) for y > e^20 (sigma_b = 1.5, L0 = 1000, t = 1000:
   * y = e^1000/2, L = 2 ln(2 y) = 2000, where the direct product overflowed) */
  double sh0 = sinh(a0);
  double lny = a0 < 700.0 && sh0 > 1e-290 ? log(sh0) + k : log_sinh(a0) + k;
  double asn;
  if (lny < 700.0 && k < 700.0 && a0 < 700.0 && sh0 > 1e-290)
    asn = asinh(sh0 * exp(k));
  else if (lny > 20.0)
    asn = lny + M_LN2 + 0.25 * exp(-2.0 * lny);
  else
    asn = asinh(exp(lny));
  *L = 2.0 * pt->ell * asn;
  if (!isfinite(*L))
    return gp_error(GP_EOVERFLOW, "growing_length: L(t) overflows a double at t = %g", t);
  return GP_OK;
}

int gp_closed_midpoint(const gp_part *pt, double s, double L, double L0, double *k, double *logsep, double *factor) {
  int st = check_length("midpoint", "L", L);
  if (st || (st = check_length("midpoint", "L0", L0)))
    return st;
  dd inv = dd_inv_ell(pt->eta, pt->gamma);
  *k = (s - pt->E) / pt->eta * sech_over_ell(0.5 * L, inv);
  double a = 0.25 * L0 / pt->ell;
  /* -ln tanh(a) ~ 2 e^{-2a} for large a: form e^{-2a} in double-double. */
  dd a2 = dd_mul(dd_from(0.5 * L0), inv);
  double q2 = dd_exp((dd){-a2.hi, -a2.lo});
  *logsep = q2 < 0.5 ? 2.0 * atanh(q2) : gp_neg_log_tanh(a);
  /* coth(a) = (1 + q)/(1 - q), q = e^{-2a} */
  *factor = (1.0 + exp(-2.0 * a)) / (-expm1(-2.0 * a));
  return GP_OK;
}

/* ---- two parts --------------------------------------------------------- */

/* Positive root of A z^2 + B z + C = 0 with C < 0 < A (one positive root), or
 * the general case; NAN if none. */
static double positive_root(double A, double B, double C) {
  if (A == 0.0)
    return (B != 0.0 && -C / B > 0) ? -C / B : NAN;
  double disc = B * B - 4.0 * A * C;
  if (disc < 0)
    return NAN;
  double sq = sqrt(disc);
  double q = -0.5 * (B + copysign(sq, B));
  double r1 = q / A, r2 = (q != 0.0) ? C / q : NAN;
  double best = NAN;
  if (r1 > 0)
    best = r1;
  if (r2 > 0 && !(best > r2))
    best = (isnan(best) || r2 > best) ? r2 : best;
  return best;
}

int gp_closed_two_part(const gp_part *pl, const gp_part *pr, double s, double Ll, double Lr, double phi,
                       gp_two_part *o) {
  int st = check_length("two_part", "L_l", Ll);
  if (st || (st = check_length("two_part", "L_r", Lr)))
    return st;
  dd il = dd_inv_ell(pl->eta, pl->gamma), ir = dd_inv_ell(pr->eta, pr->gamma);
  double al = Ll * il.hi, ar = Lr * ir.hi; /* L_a/ell_a */
  double Sl = sech_over_ell(Ll, il), Sr = sech_over_ell(Lr, ir);
  double Cl = gp_one_minus_sech(al), Cr = gp_one_minus_sech(ar); /* 1 - S */
  double Tl = tanh(al), Tr = tanh(ar);
  double Zl = pl->Z, Zr = pr->Z;
  double pL = s - pl->E, pR = s - pr->E; /* excess stresses */
  double Dinv = Zl * Tl + Zr * Tr;
  /* Rows of the 3x3 matrix of S5 rewritten with p_a = s - E_a:
   *   v_I = D [(1 - S_l) p_l - (1 - S_r) p_r]
   *   v_l = S_l v_I - T_l p_l/Z_l,   v_r = S_r v_I + T_r p_r/Z_r
   * which is the paper's matrix (checked by a direct solve in the tests)
   * with the 0/0 of L -> 0 removed. */
  /* The numerator of v_I has two exact forms,
   *   (1 - S_l) p_l - (1 - S_r) p_r   (no 0/0 as L -> 0: S -> 1)
   *   (E_r - E_l) + S_r p_r - S_l p_l (no cancellation of 1 - S ~ 1 as L -> inf);
   * the rounding error of each is bounded by eps times the sum of the
   * magnitudes of its terms: use the form whose bound is smaller. */
  double dE = pr->E - pl->E;
  double nA = Cl * pL - Cr * pR, bA = fabs(Cl * pL) + fabs(Cr * pR);
  double nB = dE + (Sr * pR - Sl * pL), bB = fabs(dE) + fabs(Sr * pR) + fabs(Sl * pL);
  o->v_I = (bA <= bB ? nA : nB) / Dinv;
  o->w_l = pL / Zl;
  o->w_r = pR / Zr;
  o->v_l = Sl * o->v_I - Tl * o->w_l;
  o->v_r = Sr * o->v_I + Tr * o->w_r;
  /* dL/dt = v_r - v_l = (S_r - S_l) v_I + T_l w_l + T_r w_r, which equals the
   * paper's D [((1-S_l)(1+S_r) + Z_r/Z_l T_l T_r) p_l + ((1+S_l)(1-S_r) +
   * Z_l/Z_r T_l T_r) p_r] (S5; checked in the tests).  When both parts are
   * long, T_l w_l + T_r w_r = (w_l + w_r) - (1 - T_l) w_l - (1 - T_r) w_r
   * keeps the exact cancellation of opposite edge speeds (mixed regime). */
  double Ul = 2.0 / (exp(2.0 * al) + 1.0), Ur = 2.0 / (exp(2.0 * ar) + 1.0); /* 1 - tanh */
  double edge;
  if (al > 1.0 && ar > 1.0)
    edge = (o->w_l + o->w_r) - (Ul * o->w_l + Ur * o->w_r);
  else
    edge = Tl * o->w_l + Tr * o->w_r;
  /* S_r - S_l, from whichever pair is small (no cancellation of numbers near 1). */
  double dS = (Sl + Sr <= Cl + Cr) ? (Sr - Sl) : (Cl - Cr);
  o->dLdt = dS * o->v_I + edge;
  o->Delta = (pr->E - pl->E) / (Zl + Zr);
  o->valid = s > pl->E && s > pr->E && -o->w_l < o->Delta && o->Delta < o->w_r;
  if (o->valid) {
    double tot = o->w_l + o->w_r;
    o->fraction_l = (o->w_l + o->Delta) / tot;
    o->fraction_r = (o->w_r - o->Delta) / tot;
  } else {
    o->fraction_l = o->fraction_r = NAN;
  }
  o->phi = phi;
  if (isnan(phi)) {
    o->residual = NAN;
    o->z_ratio = NAN;
  } else {
    o->residual = o->Delta - (phi * o->w_r - (1.0 - phi) * o->w_l);
    /* Z_l/Z_r = x > 0 preserving phi = a/(a + b): (E_r - E_l)/(Z_r (1 + x)) = [a w_r - b (s - E_l)/(x Z_r)]/(a + b),
     * times Z_r (a + b) x (1 + x):
     *   a p_r x^2 + (a p_r - b p_l - (a + b)(E_r - E_l)) x - b p_l = 0.
     * Written in the part lengths a = L_l0, b = L_r0 (not 1 - phi, which rounds) and without Z_r in the
     * coefficients (w_r Z_r is not p_r in floating point), the equal-moduli case is exactly
     * (a x - b)(x + 1) p = 0, so x = b/a to a few ulps (it lost up to ~1,200 ulps near s = E). */
    double a = phi, b = 1.0 - phi;
    if (pl->L0 > 0 && pr->L0 > 0 && pl->L0 / (pl->L0 + pr->L0) == phi) {
      a = pl->L0;
      b = pr->L0;
    }
    double A = a * pR;
    double B = dE == 0.0 ? (a - b) * pL : a * pR - b * pL - (a + b) * dE;
    double C = -b * pL;
    o->z_ratio = positive_root(A, B, C);
  }
  return GP_OK;
}

/* ---- Green's function -------------------------------------------------- */

int gp_closed_green(double eta, double gamma, double x, double y, double L, double *G, double *integral) {
  int st = check_length("green", "L", L);
  if (st)
    return st;
  double half = 0.5 * L;
  if (!(fabs(x) <= half) || !(fabs(y) <= half))
    return gp_error(GP_EDOM, "green: x = %.17g and y = %.17g must both lie in [-L/2, L/2] = [%.17g, %.17g]", x, y,
                    -half, half);
  dd inv = dd_inv_ell(eta, gamma);
  double Z = sqrt(eta * gamma);
  double lo = fmin(x, y), hi = fmax(x, y);
  double p = (lo + half) * inv.hi;       /* (x< + L/2)/ell >= 0 */
  double q = (half - hi) * inv.hi;       /* (L/2 - x>)/ell >= 0 */
  double A = L * inv.hi;                 /* L/ell */
  dd sep = dd_mul(dd_diff(lo, hi), inv); /* -(x> - x<)/ell = p + q - A */
  /* G = (ell/eta) cosh p cosh q / sinh A
   *   = e^{p+q-A} (1 + e^{-2p})(1 + e^{-2q}) / (2 Z (1 - e^{-2A})) */
  double den = -expm1(-2.0 * A);
  *G = dd_exp(sep) * (1.0 + exp(-2.0 * p)) * (1.0 + exp(-2.0 * q)) / (2.0 * Z * den);
  /* integral over y of G: the antiderivative in each half,
   *   (ell/Z) [cosh q_x sinh p_x + cosh p_x sinh q_x] / sinh A,
   * with p_x = (x + L/2)/ell, q_x = (L/2 - x)/ell, p_x + q_x = A. */
  double px = (x + half) * inv.hi, qx = (half - x) * inv.hi;
  double P = exp(-2.0 * px), Q = exp(-2.0 * qx);
  double t1 = (1.0 + Q) * (-expm1(-2.0 * px)); /* 2 e^{-(p+q)} cosh q sinh p * 2 */
  double t2 = (1.0 + P) * (-expm1(-2.0 * qx));
  double ell = 1.0 / inv.hi;
  (void)A;
  *integral = ell / Z * (t1 + t2) / (2.0 * den); /* the factor e^{p_x + q_x - A} is exactly 1 */
  return GP_OK;
}

/* ---- relaxation -------------------------------------------------------- */

int gp_closed_relaxation(const gp_part *pt, double s, double L0, double n, gp_relaxation *o) {
  int st = check_length("relaxation", "L0", L0);
  if (st)
    return st;
  if (!(s < pt->E))
    return gp_error(GP_EDOM,
                    "relaxation: no steady state to relax to at s = %.17g >= E = %.17g (the tissue grows "
                    "perennially); ask for growth_rate",
                    s, pt->E);
  double eps = (pt->E - s) / pt->E;
  double k2 = n * n * M_PI * M_PI;
  /* alpha^2 = E k2/(gamma L*^2 + eta k2) with L* = L0/eps, written without L* (no overflow). */
  double e2 = eps * eps;
  o->eps = eps;
  o->alpha2 = pt->E * k2 * e2 / (pt->gamma * L0 * L0 + pt->eta * k2 * e2);
  o->rate = -eps * o->alpha2;
  o->eps3 = -(pt->E * k2 / (pt->gamma * L0 * L0)) * e2 * eps;
  return GP_OK;
}

/* ---- Seth-Hill --------------------------------------------------------- */

int gp_closed_seth_hill(double lambda, double m, double *strain, double *threshold) {
  if (!(lambda > 0) || !isfinite(lambda))
    return gp_error(GP_EINVAL, "seth_hill: lambda = %g must be a finite number > 0", lambda);
  double ln = log(lambda);
  *strain = (m == 0.0) ? ln : expm1(m * ln) / m;
  *threshold = m < 0 ? -1.0 / m : NAN;
  if (!isfinite(*strain))
    return gp_error(GP_EOVERFLOW, "seth_hill: (lambda^m - 1)/m overflows for lambda = %g, m = %g", lambda, m);
  return GP_OK;
}
