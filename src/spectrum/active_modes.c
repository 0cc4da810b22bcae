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
 *
 * Accuracy near c = s/E -> 1 (s = zeta f(rho0)): lambda* = E/(E - s) amplifies a relative error of s by
 * s/(E - s) (40000x at zeta = 3.9999), and f(rho0) rounded to double has a few ulps.  So f(rho0), s, E - s
 * and lambda* are formed here in double-double (closed/dd.h) from the double inputs, and lambda* is rounded
 * once: every entry then carries a few ulps, independent of 1/(1 - c).  f'(rho0) is formed in
 * double-double too (its numerator cancels where f' changes sign), with an absolute error bound.
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "closed/dd.h"
#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"
#include "spectrum/spectrum_impl.h"

/* Unit roundoff of double-double: every operation below (Dekker/Knuth with fma) is within 8 DDU relative of
 * its exact result (for the sloppy sum: of |a| + |b|); DDU = 2^-104 (the true figures are ~2^-105 .. 2^-104
 * for one operation, Joldes, Muller, Popescu, ACM TOMS 2017; 8x covers several in a row). */
#define DDU 0x1p-104

static dd dd_prod(double a, double b) {
  double p = a * b;
  dd r = {p, fma(a, b, -p)};
  return r;
}

static dd dd_add(dd a, dd b) {
  dd s = dd_diff(a.hi, -b.hi); /* two_sum(a.hi, b.hi), exact */
  double e = s.lo + (a.lo + b.lo);
  double h = s.hi + e;
  dd r = {h, e - (h - s.hi)};
  return r;
}

static dd dd_neg(dd a) {
  dd r = {-a.hi, -a.lo};
  return r;
}

static dd dd_div(dd a, dd b) {
  double q1 = a.hi / b.hi;
  dd r = dd_add(a, dd_neg(dd_mul(dd_from(q1), b)));
  double q2 = (r.hi + r.lo) / b.hi;
  double h = q1 + q2;
  dd o = {h, q2 - (h - q1)};
  return o;
}

/* The per-model quantities of the modes: lambda* (one rounding of the double-double value), f'(rho0) and
 * their error bounds.  ulam: relative error of lam beyond its final rounding (the double-double error of
 * E - s, amplified by (E + |s|)/(E - s)); adf: absolute error of df0. */
typedef struct mode_ctx {
  double lam, df0, ulam, adf;
  double E, eta, gamma, zeta, rho0, kappa, D, L0;
} mode_ctx;

static int mode_ctx_init(const gp_model *m, mode_ctx *c) {
  double lam0;
  int st = gp_model_steady_stretch(m, 0, &lam0); /* the domain check and its message */
  if (st)
    return st;
  const gp_part *pt = &m->part[0];
  c->E = pt->E, c->eta = pt->eta, c->gamma = pt->gamma, c->zeta = m->zeta, c->rho0 = m->rho0;
  c->kappa = m->kappa, c->D = m->D, c->L0 = m->L0;
  double big = fmax(m->rho0, m->rho_s);
  if (!(big > 0 && isfinite(big) && m->rho_s > 0 && isfinite(m->rho_hat))) {
    /* not reached for validated inputs: the double values, with the old amplified bound */
    c->lam = lam0, c->df0 = m->df0;
    c->ulam = 4 * DBL_EPSILON * (1 + fabs(lam0 - 1)), c->adf = 8 * DBL_EPSILON * fabs(m->df0);
    return GP_OK;
  }
  /* f is invariant under scaling rho, rho_hat, rho_s by t = 2^-e (exact), f' scales by t */
  int e = ilogb(big);
  double t = ldexp(1.0, -e), r = m->rho0 * t, rs = m->rho_s * t, h = m->rho_hat * t;
  dd den = dd_add(dd_prod(r, r), dd_prod(rs, rs)); /* in [1, 8) */
  dd f = dd_div(dd_mul(dd_from(r), dd_diff(h, r)), den);
  /* f' = (h (rs - r)(rs + r) - 2 r rs^2)/den^2, the two terms may cancel */
  dd t1 = dd_mul(dd_from(h), dd_mul(dd_diff(rs, r), dd_diff(rs, -r)));
  dd t2 = dd_mul(dd_from(2 * r), dd_prod(rs, rs));
  dd den2 = dd_mul(den, den);
  dd df = dd_div(dd_add(t1, dd_neg(t2)), den2);
  c->df0 = (df.hi + df.lo) * t;
  /* each of t1, t2 within 8 DDU relative (two products of exact sums), their sum within 8 DDU (|t1| + |t2|),
   * den2 and the division 8 DDU each: 40 DDU (|t1| + |t2|)/den2, then the rounding to double (half an ulp) */
  c->adf = (40 * DDU * (fabs(t1.hi) + fabs(t2.hi)) / den2.hi) * t * (1 + 1e-15) + 0.5 * DBL_EPSILON * fabs(c->df0);
  /* s = zeta f (f within 24 DDU: a product, a sum of positives, a quotient; s 32 DDU), E - s within
   * 32 DDU |s| + 8 DDU (E + |s|), lambda* = E/(E - s) within that over E - s plus 8 DDU */
  double dim = m->nparts == 1 ? m->d : 1;
  dd Ed = dd_prod(dim, pt->E), s = dd_mul(dd_from(m->zeta), f);
  dd gap = dd_add(Ed, dd_neg(s));
  if (!(gap.hi > 0))
    return gp_error(GP_EDOM, "no steady state: s = zeta f(rho0) = %.17g is not below E = %.17g in double-double", s.hi,
                    Ed.hi);
  dd lam = dd_div(Ed, gap);
  c->lam = lam.hi + lam.lo;
  c->ulam = (40 * DDU * (fabs(Ed.hi) + fabs(s.hi)) / gap.hi + 8 * DDU) * (1 + 1e-15);
  return GP_OK;
}

/* lambda*_a of part a and f'(rho0), each from its double-double value rounded once (the Galerkin assembly's
 * coefficients, assemble.c): mode_ctx_init on the model with part a in place of part 0. */
int gp_spectrum_active_coef(const gp_model *m, int a, double *lam, double *df0) {
  gp_model c = *m;
  c.part[0] = m->part[a];
  mode_ctx x;
  int st = mode_ctx_init(&c, &x);
  if (st)
    return st;
  *lam = x.lam, *df0 = x.df0;
  return GP_OK;
}

typedef struct mode_ent {
  double G, P, Q, kD, c, k;
} mode_ent;

static void mode_entries(const mode_ctx *x, int n, mode_ent *o) {
  double lam = x->lam, k = n * M_PI / x->L0;
  o->G = x->gamma * lam + x->eta * k * k / lam;
  o->P = x->E * k * k / (lam * lam);
  o->Q = x->zeta * x->df0 * k;
  o->kD = x->kappa + x->D * k * k / (lam * lam);
  o->c = x->rho0 * k / lam;
  o->k = k;
}

static void mode_roots(double tr, double det, double re[2], double im[2]) {
  double h = 0.5 * tr;
  double disc = h * h - det;
  if (disc >= 0) {
    double sq = sqrt(disc);
    /* the root of larger magnitude, h + sign(h) sqrt(disc), without cancellation; the other from the product
     * det (was h - sign(h) sqrt(disc): the smaller root by cancellation and the larger as det over it, off by
     * 3.7e-12 relative at zeta = 3.9999 kappa = 0.1, n = 237247, where det/h^2 = 3e-5) */
    double big = h + copysign(sq, h == 0 ? -1.0 : h);
    double small = big != 0 ? det / big : 0.0;
    re[0] = fmax(big, small);
    re[1] = fmin(big, small);
    im[0] = im[1] = 0.0;
  } else {
    re[0] = re[1] = h;
    im[0] = sqrt(-disc);
    im[1] = -im[0];
  }
}

int gp_spectrum_active_mode_jac(const gp_model *m, int n, double J[4], double *tr, double *det) {
  mode_ctx x;
  int st = mode_ctx_init(m, &x);
  if (st)
    return st;
  mode_ent e;
  mode_entries(&x, n, &e);
  double P = e.P, Q = e.Q, G = e.G, kD = e.kD, c = e.c;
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
  mode_roots(tr, det, re, im);
  return GP_OK;
}

/* A bound on the absolute rounding error of both roots of mode n from gp_spectrum_active_mode, against the
 * exact roots for the double inputs.  With u = DBL_EPSILON/2 (the unit roundoff):
 *  - lambda* is within u + ulam relative (its double-double value rounded once; ulam ~ 1e-27 at zeta 3.9999:
 *    mode_ctx_init), k = n M_PI/L0 within 3 u (M_PI within u of pi, two roundings);
 *  - so G = gamma lam + eta k^2/lam (a sum of positives: 3 roundings + 2 dk + dlam at most) within 11 u,
 *    P = E k^2/lam^2 within 4 u + 2 dk + 2 dlam = 12 u, kD within 12 u, c = rho0 k/lam within 6 u,
 *    Q = zeta df0 k within 5 u + adf |zeta k| (df0's absolute error), c Q within 12 u + |c zeta k| adf;
 *    all of these are below ue = 16 DBL_EPSILON = 32 u (plus 4 ulam for the powers of lam, second order
 *    products of ~1e-15 terms included in the margin);
 *  - the trace -(P + c Q)/G - kD: the sum P + c Q (which may cancel), its quotient by G and the subtraction of
 *    kD (which cancels where the mode is near neutral: at zeta = 3.9, n = 238, 1.9 - 1.4 = 0.5) are each
 *    bounded by the absolute values, so tr is within ue ((|P| + |c Q|)/G + kD) + |c zeta k| adf/G, and
 *    det = P kD/G (positive factors) within ue det;
 *  - the roots h +- sqrt(h^2 - det), h = tr/2, move by dh plus ddisc/(2 sqrt|disc|) (or sqrt(ddisc) near
 *    a double root), ddisc = 2 |h| dh + ue det + 8 DBL_EPSILON (h^2 + det), plus their own rounding
 *    8 DBL_EPSILON (|h| + sqrt|disc|).
 * Before, lambda* was formed from s = zeta f(rho0) in double and ue carried a factor 1 + 2 |lambda* - 1| (the
 * rounding of s amplified): 5.1e-10 at zeta = 3.9999 for an actual error 3.7e-12 (that of a neighbouring
 * cluster member, the ranking being within err); tests/spectrum/test_clusters_c095.py checks this bound
 * against mpmath at c = 0.95 .. 0.999998 and at f(rho0) not a short binary fraction. */
static double mode_errabs(const mode_ctx *x, const mode_ent *e) {
  double k = e->k;
  double ue = 16 * DBL_EPSILON + 4 * x->ulam;
  double G = e->G, P = e->P, cQ = e->c * e->Q, kD = e->kD;
  double tr = -(P + cQ) / G - kD, det = P * kD / G, h = 0.5 * tr, disc = h * h - det;
  double dq = fabs(e->c * x->zeta * k) * x->adf / G * (1 + 64 * DBL_EPSILON);
  double dh = 0.5 * (ue * ((fabs(P) + fabs(cQ)) / G + kD) + dq);
  double dd_ = 2 * fabs(h) * dh + ue * det + 8 * DBL_EPSILON * (h * h + det);
  double sd = sqrt(fabs(disc));
  return dh + (sd > 0 ? fmin(dd_ / (2 * sd), sqrt(dd_)) : sqrt(dd_)) + 8 * DBL_EPSILON * (fabs(h) + sd);
}

double gp_spectrum_active_mode_errabs(const gp_model *m, int n) {
  mode_ctx x;
  if (mode_ctx_init(m, &x))
    return INFINITY;
  mode_ent e;
  mode_entries(&x, n, &e);
  return mode_errabs(&x, &e);
}

/* In x = k^2, with a = gamma lambda*, b = eta/lambda*, p = E/lambda*^2, d = D/lambda*^2 and
 * s = -(p + (rho0/lambda*) zeta f'(rho0)):  G = a + b x,  tr = -(A x^2 + B x + C)/G with
 * A = d b, B = kappa b + d a - s, C = kappa a; det = p x (kappa + d x)/G.  So tr > 0 exactly
 * between the roots of A x^2 + B x + C, and tr^2 < 4 det exactly where the quartic
 * R(x) = (A x^2 + B x + C)^2 - 4 p x (kappa + d x)(a + b x) is negative; its positive roots are
 * below Fujiwara's bound 2 max(|c3/c4|, |c2/c4|^(1/2), |c1/c4|^(1/3), |c0/(2 c4)|^(1/4)). */
static int mode_bound(const gp_model *m, double limit, int *nmax) {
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
  if (!(n < limit))
    return gp_error(GP_EDOM,
                    "the 2x2 modes of rho_bc = rho0 may be unstable or complex up to n = %.3g: too many to count", n);
  *nmax = (int)n + 1;
  return GP_OK;
}

int gp_spectrum_active_mode_bound(const gp_model *m, int *nmax) { return mode_bound(m, 1e7, nmax); }

/* The least-stable K eigenvalues of modes 1..nend by branch and bound: over modes n1..n2 (x = k^2 in
 * [x1, x2]) h = tr/2 = num(x)/(2 G(x)) with num = -(A x^2 + B x + C) concave (A >= 0) and G = a + b x > 0
 * increasing, so h <= h_up = max num/(2 G(x1)) (or over 2 G(x2) where max num < 0), and det = p x (kappa +
 * d x)/G >= det_lo = p x1 (kappa + d x1)/G(x2).  A root's real part is h (complex pair) or h +- sqrt(h^2 -
 * det); for h < 0 both are negative (det > 0), for 0 <= h <= h_up the larger is at most h_up + sqrt(max(h_up^2 -
 * det_lo, 0)) (increasing in h there, decreasing in det).  That bound, widened by 1e-10 of the terms of num
 * (their rounding and the coefficients', far below) and 1e-12 relative, prunes a range once it is below the
 * K-th largest value found so far (less 1e-9 of it, covering that value's own err); only while that value is
 * positive, so a stable spectrum is scanned mode by mode as before.  zeta = 3.9999 kappa = 0.1: 5006 modes
 * evaluated of 1.08 10^6 (1.18 s -> < 0.01 s CPU); zeta = 3.99999: 21007 (the mode bound is past 1e7). */
typedef struct bb_state {
  const mode_ctx *x;
  double a, b, p, d, A, B, Babs, C, kap;
  gp_spectrum_eig *buf;
  int nbuf, cap, K;
  double thr;
  long evals, cap_evals;
  int abandoned;
} bb_state;

static double bb_x(const bb_state *q, double n) {
  double k = n * M_PI / q->x->L0;
  return k * k;
}

static double bb_upper(const bb_state *q, int n1, int n2) {
  double x1 = bb_x(q, n1) * (1 - 1e-15), x2 = bb_x(q, n2) * (1 + 1e-15), xc;
  if (q->A > 0)
    xc = fmin(fmax(-q->B / (2 * q->A), x1), x2);
  else
    xc = q->B < 0 ? x2 : x1;
  double num = -((q->A * xc + q->B) * xc + q->C);
  num += 1e-10 * ((q->A * x2 + q->Babs) * x2 + fabs(q->C));
  double G1 = (q->a + q->b * x1) * (1 - 1e-15), G2 = (q->a + q->b * x2) * (1 + 1e-15);
  double hup = num / (2 * (num >= 0 ? G1 : G2));
  if (hup < 0)
    return -0.0; /* every root there has a negative real part */
  double dlo = q->p * x1 * (q->kap + q->d * x1) / G2 * (1 - 1e-12);
  return (hup + sqrt(fmax(hup * hup - dlo, 0))) * (1 + 1e-12);
}

static void bb_flush(bb_state *q) {
  gp_spectrum_sort(q->buf, q->nbuf);
  if (q->nbuf >= q->K)
    q->nbuf = q->K, q->thr = q->buf[q->K - 1].re;
}

static void bb_eval(bb_state *q, int n) {
  mode_ent e;
  mode_entries(q->x, n, &e);
  double tr = -(e.P + e.c * e.Q) / e.G - e.kD, det = e.P * e.kD / e.G, re[2], im[2];
  mode_roots(tr, det, re, im);
  double eabs = mode_errabs(q->x, &e), err[2];
  for (int j = 0; j < 2; j++) {
    double a = hypot(re[j], im[j]);
    err[j] = a > 0 ? eabs / a : INFINITY;
  }
  /* A real pair's smaller root is det over the larger (mode_roots), and so is the exact one (the product of the
   * exact roots is the exact det, whether they are real or a pair): its relative error is at most det's (ue,
   * mode_errabs) plus the larger root's, eabs/(|big| - eabs), plus the division's rounding.  The absolute
   * bound alone made it useless where |small| << |h| (stable modes near c -> 1: err 58 at -9.9e-17). */
  if (im[0] == 0 && re[0] != 0 && re[1] != 0) {
    int ib = fabs(re[0]) >= fabs(re[1]) ? 0 : 1;
    double big = fabs(re[ib]);
    if (eabs < 0.5 * big) {
      double eb = eabs / (big - eabs), es = (16 * DBL_EPSILON + 4 * q->x->ulam + eb + 2 * DBL_EPSILON) * (1 + 1e-10);
      err[1 - ib] = fmin(err[1 - ib], es);
    }
  }
  q->evals++;
  for (int j = 0; j < 2; j++) {
    if (!(re[j] >= q->thr))
      continue;
    if (q->nbuf == q->cap)
      bb_flush(q);
    q->buf[q->nbuf++] = (gp_spectrum_eig){
        .re = re[j], .im = im[j], .residual = 0, .drift = NAN, .resolved = 1, .cond = NAN, .err = err[j], .mode = n};
  }
}

static int bb_prunable(const bb_state *q, double ub) { return q->thr > 0 && ub < q->thr * (1 - 1e-9); }

static void bb_range(bb_state *q, int n1, int n2, double ub) {
  if (bb_prunable(q, ub) || q->abandoned)
    return;
  if (q->evals > q->cap_evals) {
    q->abandoned = 1;
    return;
  }
  if (n2 - n1 < 32) {
    for (int n = n1; n <= n2; n++)
      bb_eval(q, n);
    return;
  }
  int mid = n1 + (n2 - n1) / 2;
  double u1 = bb_upper(q, n1, mid), u2 = bb_upper(q, mid + 1, n2);
  if (u1 >= u2) {
    bb_range(q, n1, mid, u1);
    bb_range(q, mid + 1, n2, u2);
  } else {
    bb_range(q, mid + 1, n2, u2);
    bb_range(q, n1, mid, u1);
  }
}

int gp_spectrum_active_modes_top(const gp_model *m, int K, gp_spectrum_eig *out, long *evals) {
  mode_ctx x;
  int st = mode_ctx_init(m, &x), nb = 0, nobound = 0;
  if (st)
    return st;
  if (mode_bound(m, 1e9, &nb))
    nb = 0, nobound = 1; /* the modes up to 4 K + 2000, flagged below */
  double nend = (double)nb + 4.0 * K + 2000;
  if (!(nend < 2e9))
    return gp_error(GP_EDOM, "spectrum exact: %.3g modes of rho_bc = rho0 to search: too many", nend);
  bb_state q = {.x = &x, .K = K, .cap = 4 * K + 64, .thr = -INFINITY, .cap_evals = 20000000};
  double lam = x.lam;
  q.a = x.gamma * lam, q.b = x.eta / lam, q.p = x.E / (lam * lam), q.d = x.D / (lam * lam), q.kap = x.kappa;
  double sg = -(q.p + x.rho0 / lam * x.zeta * x.df0);
  q.A = q.d * q.b, q.B = q.kap * q.b + q.d * q.a - sg, q.C = q.kap * q.a;
  q.Babs = q.kap * q.b + q.d * q.a + q.p + fabs(x.rho0 / lam * x.zeta) * (fabs(x.df0) + x.adf);
  q.buf = malloc((size_t)q.cap * sizeof *q.buf);
  if (!q.buf)
    return gp_error(GP_ENOMEM, "spectrum exact: no memory for %d modes", q.cap);
  bb_range(&q, 1, (int)nend, INFINITY);
  bb_flush(&q);
  for (int j = 0; j < K; j++) {
    out[j] = q.buf[j];
    /* not every mode that may be less stable was looked at (no mode bound, or a stable spectrum, where
     * nothing prunes, with more than 2e7 modes to scan): the values are right for their modes but may not
     * be the least stable, so they are not certified (before, the nb = 0 fallback certified modes 1..3 at
     * zeta = 3.99999 kappa = 0.1, where n = 2372508 has re = 1.1056) */
    if (nobound || q.abandoned)
      out[j].err = INFINITY, out[j].resolved = 0;
  }
  free(q.buf);
  if (evals)
    *evals = q.evals;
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
