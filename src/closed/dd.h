/*
 * dd.h - a few double-double (unevaluated sum hi + lo) operations, private to
 * the closed forms.  They are used only for the arguments of exponentials
 * that may be large (|arg| up to ~745 before underflow): there an argument
 * rounded to one ulp would cost |arg| ulps in the result.  Algorithms from
 * Dekker (1971) and Knuth TAOCP vol. 2, sec. 4.2.2 (two_sum), with fma for
 * exact products (C11 fma).
 */
#ifndef GP_CLOSED_DD_H
#define GP_CLOSED_DD_H

#include <math.h>

typedef struct dd {
  double hi, lo;
} dd;

/* a - b exactly, as hi + lo. */
static inline dd dd_diff(double a, double b) {
  double s = a - b;
  double bb = s - a;
  double err = (a - (s - bb)) - (b + bb);
  dd r = {s, err};
  return r;
}

/* sqrt(gamma/eta) = 1/ell to about 2^-104 relative. */
static inline dd dd_inv_ell(double eta, double gamma) {
  double q = gamma / eta;
  double qlo = fma(-q, eta, gamma) / eta; /* remainder of the division */
  double s = sqrt(q);
  double slo = (fma(-s, s, q) + qlo) / (2.0 * s);
  dd r = {s, slo};
  return r;
}

/* (a.hi + a.lo) * (b.hi + b.lo), truncated to double-double. */
static inline dd dd_mul(dd a, dd b) {
  double p = a.hi * b.hi;
  double e = fma(a.hi, b.hi, -p) + (a.hi * b.lo + a.lo * b.hi);
  double s = p + e;
  dd r = {s, e - (s - p)};
  return r;
}

static inline dd dd_from(double a) {
  dd r = {a, 0.0};
  return r;
}

/* exp(a.hi + a.lo) = exp(a.hi) (1 + a.lo) to within an ulp. */
static inline double dd_exp(dd a) {
  double e = exp(a.hi);
  return e + e * a.lo;
}

#endif /* GP_CLOSED_DD_H */
