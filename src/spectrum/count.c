/*
 * count.c - counting the eigenvalues of the active one-part model with
 * rho_bc = neumann by its exact dispersion relation, over the whole right
 * half-plane (for `track`).
 *
 * Symmetry.  With S = delta sigma, w = q_X and u = (S, r), u'' = M(mu) u
 * (exact.c), S = 0 and r_X = 0 at both ends.  The reflection X' -> L0 - X'
 * maps q -> -q, S -> S, r -> r and keeps the equations and the end
 * conditions, so every eigenfunction is even or odd about the midpoint and
 * the relation factors into one per class on the half interval
 * Y = X' - L0/2 in [-ell, ell], ell = L0/2:
 *   even (cls 0): u = v1 cosh(z1 Y)/cosh(z1 ell) - v2 cosh(z2 Y)/cosh(z2 ell),
 *   odd  (cls 1): u = v1 sinh(z1 Y)/sinh(z1 ell) - v2 sinh(z2 Y)/sinh(z2 ell),
 * v_j = (m12, nu_j - m11) the eigenvectors of M, z_j^2 = nu_j (S(ell) = 0 is
 * built in; r_X(ell) = 0 is the relation).  With A = nu2 - m11,
 * B = nu1 - m11, t_j = tanh(z_j ell) and delta = nu1 - nu2 (Sylvester's
 * formula for the 2x2 functions of M, as in exact.c):
 *   D_even = c1 c2 H_even, H_even = (B z1 t1 - A z2 t2)/delta,
 *   D_odd  = c1 c2 H_odd,  H_odd  = (B t2/z2 - A t1/z1)/delta,
 * c_j = cosh(z_j ell).  D_even and D_odd are entire in mu away from G = 0
 * (even in each z_j, symmetric in nu1 <-> nu2), and their product is the
 * full relation of exact.c up to a non-vanishing factor.  Coincident roots
 * of the two classes (which cross without interacting) are then simple
 * roots of separate functions; the two boundary modes at the ends
 * (mu = 1.4288406088 at zeta 3.9, 7e-13 apart) are one root of each.
 *
 * Bound (proven).  Test S_X = gl mu q (gl = gamma lambda*) with q and the
 * density equation lambda* (mu + kappa) r + rho0 mu q_X - (D/lambda*) r_XX = 0
 * with r; the end conditions remove the boundary terms:
 *   gl mu |q|^2 + G |q_X|^2 = Cz z,                               (1)
 *   lambda* (mu + kappa) |r|^2 + (D/lambda*) |r_X|^2 + rho0 mu conj(z) = 0,  (2)
 * z = int conj(q_X) r, G = E/lambda*^2 + mu eta/lambda*, Cz = zeta f'(rho0).
 * For re mu >= 0, mu != 0: by (2) mu (lambda* |r|^2 + rho0 conj z) is real
 * and <= 0, so re(lambda* |r|^2 + rho0 conj z) <= 0 and
 * lambda* |r|^2 <= rho0 |z| <= rho0 |q_X| |r|, |r| <= (rho0/lambda*) |q_X|;
 * by (1), |mu| (eta/lambda*) |q_X|^2 <= |mu (gl |q|^2 + (eta/lambda*) |q_X|^2)
 * + (E/lambda*^2) |q_X|^2| = |Cz| |z| <= |Cz| (rho0/lambda*) |q_X|^2
 * (|mu a + b| >= |mu| a for a, b >= 0 and re mu >= 0).  So
 *   |mu| <= R = rho0 |zeta f'(rho0)|/eta
 * for every eigenvalue with re mu >= 0 (q_X = 0 forces q = 0 and then r = 0
 * for kappa > 0).  With kappa > 0, mu = 0 is no eigenvalue (S'' = 0 and
 * r'' = (lambda*^2 kappa/D) r with the end conditions leave only 0), so no
 * real root crosses the imaginary axis: every change of the unstable count
 * is a complex pair crossing it (a Hopf point).
 *
 * Bound on the non-real eigenvalues (proven).  With P = gl |q|^2 +
 * (eta/lambda*) |q_X|^2 > 0, Q = |q_X|^2 and E' = E/lambda*^2, (1) reads
 * mu P + E' Q = Cz z; put conj z into (2): lambda* (mu + kappa) |r|^2 +
 * (D/lambda*) |r_X|^2 + (rho0/Cz) (|mu|^2 P + mu E' Q) = 0.  Its imaginary
 * part is im mu (lambda* |r|^2 + (rho0/Cz) E' Q) = 0, so for im mu != 0:
 * Cz >= 0 is impossible (every eigenvalue is then real), and with Cz = -C < 0
 * lambda* |r|^2 = (rho0/C) E' Q; its real part then gives
 *   |mu|^2 P = kappa E' Q + (C D/(rho0 lambda*)) |r_X|^2.
 * The real part of (2) bounds (D/lambda*) |r_X|^2 <= lambda* (|mu| + kappa)
 * |r|^2 + rho0 |mu| |z|, |z| <= sqrt(Q) |r|, and P >= (eta/lambda*) Q:
 *   (eta/lambda*) |mu|^2 <= 2 kappa E' + |mu| (E' + sqrt(C rho0 E'/lambda*)),
 * a quadratic whose positive root bounds |mu| (gp_neu_complex_bound;
 * `spectrum.neumann_complex_bound` checks it against the pencil's converged
 * non-real eigenvalues on 108 points: largest |mu|/bound 0.974).
 *
 * Real roots about mu* (proven; gp_neu_real_disc).  As G -> 0 one root of
 * M, nu_b, grows like c/G (G nu_b -> c = mu* (gl + lambda* rho0 Cz/D)) and the
 * other, nu_s, stays finite; the real roots accumulate at mu* = -P0/Ge.  With
 * w = z_b ell, A_s = nu_s - m11, B_b = nu_b - m11, the relation of each class
 * reads (where B_b, tanh(z_s ell) and cosh(z_s ell) are finite and non-zero)
 *   even: tanh w = Q/w, Q = ell A_s z_s tanh(z_s ell)/B_b,
 *   odd:  coth w = Q/w, Q = ell A_s/(B_b tanh(z_s ell)/z_s),
 * and D = 0 exactly there (the factor cosh w, resp. sinh w, of D does not
 * vanish at a root).  h = (Q/w)^2 = Q^2/(ell^2 nu_b) is single-valued (even in
 * z_s and w).  On the disc U = {|mu - mu*| < d}: if
 *  (i)   G^2 delta^2 (a polynomial), G nu_b, G B_b, cosh(z_s ell) and
 *        sinh(z_s ell)/z_s (entire in nu_s) have winding number 0 on the
 *        circle (so no zero in U: delta, nu_b, 1/nu_b, B_b and h are analytic
 *        on the closed disc),
 *  (ii)  psi = 1/nu_b (= G/(G nu_b), 0 at mu*) maps the circle onto a curve
 *        star-shaped about 0 (its argument strictly increasing, one turn), so
 *        psi is one-to-one on the closed disc (Darboux),
 *  (iii) |h| <= 0.15 < tanh(1/2)^2 on the circle, hence in U (maximum
 *        modulus), and
 *  (iv)  min |w| on the circle of radius d/2 exceeds 1 + max |w| on the
 *        circle of radius d,
 * then every root in U' = {|mu - mu*| < d/2} is real.  Proof: |tanh w| and
 * |coth w| are >= tanh(1/2) = 0.462 outside the discs of radius 1/2 about
 * their zeros w_n (i pi n, resp. i pi (n + 1/2)), so by (iii) a root in U'
 * has w in such a disc Delta_n.  By (iv) and (ii), Delta_n's image in the
 * psi-plane lies in psi(U) (psi(U') is in |psi| <= ell^2/min_{d/2} |w|^2, Delta_n
 * is then in |w| > min_{d/2} |w| - 1 >= max_d |w|, and psi(U) holds the disc
 * |psi| < ell^2/max_d |w|^2), so its preimage V is a Jordan domain in U, mapped
 * onto the conjugation-symmetric region (psi real on the real axis).  On the
 * boundary of V, |Q/w| < 0.462 <= |tanh w| (|coth w|), so by Rouche the
 * relation has as many roots in V as tanh w (coth w), one (psi one-to-one).
 * V is symmetric under mu -> conj mu, as is the relation (real coefficients),
 * so that one root is real.  The circles are sampled at 256 and 512 points
 * (each step turning each function by less than pi/4; the largest |h| must
 * agree between the two), and d is halved until the checks hold
 * (`spectrum.neumann_real_disc` checks the claim against the pencil's
 * eigenvalues refined on the relation).  The complex pairs near mu* (e.g.
 * -0.50411 + 5.5e-5i at zeta 2, kappa 0.593, 0.0041 from mu*) then lie
 * outside a known disc, and track counts them.
 *
 * Counting.  The number of roots of a class with re > 0 is the winding
 * number of log D_class = log H + log c1 + log c2 (no poles; the modulus in
 * logarithms) along the rectangle [0, R'] x [-R', R'], R' > R, sampled
 * adaptively (each piece turning by less than pi/4 and |D| changing by
 * less than a factor 4), with M and 2M samples per edge that must agree; a
 * sample where H is at its rounding noise (1e3 DBL_EPSILON of its terms)
 * makes the contour unusable (1), and the caller moves it.
 *
 * Mode index (gp_spectrum_mode_index's definition: the n maximising
 * |int_0^L0 q cos(n pi X'/L0)|).  For the even class q ~ z1 sinh(z1 Y)/c1 -
 * z2 sinh(z2 Y)/c2 is odd about the midpoint (only odd n), for the odd class
 * q ~ z1 cosh(z1 Y)/s1 - z2 cosh(z2 Y)/s2 is even (even n); in both the
 * integrals are elementary and give c_n ~ k^2/((nu1 + k^2)(nu2 + k^2)),
 * k = n pi/L0, maximised over n of the class's parity.
 */
#include <complex.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "growphase/gp_status.h"
#include "spectrum/count.h"

int gp_neu_rel_of(const gp_model *m, int cls, gp_neu_rel *r) {
  if (!(m->drive == GP_DRIVE_ACTIVE && m->nparts == 1 && m->rho_bc == GP_RHO_BC_NEUMANN && m->D > 0 && m->kappa > 0))
    return gp_error(GP_EDOM, "count: the neumann relation count needs the active one-part model with D > 0, kappa > 0");
  double lam;
  int st = gp_model_steady_stretch(m, 0, &lam);
  if (st)
    return st;
  const gp_part *pt = &m->part[0];
  *r = (gp_neu_rel){.gl = pt->gamma * lam,
                    .P0 = pt->E / (lam * lam),
                    .Ge = pt->eta / lam,
                    .Cz = m->zeta * m->df0,
                    .rho0 = m->rho0,
                    .kappa = m->kappa,
                    .D = m->D,
                    .lam = lam,
                    .ell = 0.5 * m->L0,
                    .L0 = m->L0,
                    .cls = cls,
                    .work = NULL,
                    .budget = 0};
  return GP_OK;
}

double gp_neu_bound(const gp_neu_rel *r) { return r->rho0 * fabs(r->Cz) / (r->lam * r->Ge); }

double gp_neu_complex_bound(const gp_neu_rel *r) {
  if (!(r->Cz < 0))
    return 0; /* Cz >= 0: every eigenvalue is real */
  double C = -r->Cz, B = r->P0 + sqrt(C * r->rho0 * r->P0 / r->lam);
  return (B + sqrt(B * B + 8 * r->Ge * r->kappa * r->P0)) / (2 * r->Ge);
}

typedef struct neu_eval {
  double complex nu1, nu2, z1, z2, A, B;
} neu_eval;

static void neu_nus(const gp_neu_rel *p, double complex mu, neu_eval *e) {
  double complex G = p->P0 + mu * p->Ge;
  double complex m0 = p->gl * mu / G, m1 = m0 * p->Cz, m2 = p->lam * p->rho0 * mu / (p->D * G);
  double complex m3 = (p->lam / p->D) * ((mu + p->kappa) * p->lam + p->rho0 * mu * p->Cz / G);
  double complex half = 0.5 * (m0 - m3), delta = csqrt(half * half + m1 * m2), mid = 0.5 * (m0 + m3);
  e->nu1 = mid + delta, e->nu2 = mid - delta;
  e->z1 = csqrt(e->nu1), e->z2 = csqrt(e->nu2);
  e->A = -half - delta, e->B = -half + delta;
}

/* tanh(z ell)/z, even in z */
static double complex tanc(double complex z, double ell) {
  return cabs(z * ell) < 1e-5 ? ell * (1 - z * z * ell * ell / 3) : ctanh(z * ell) / z;
}

/* numerator of H and the size of its terms */
static double complex neu_num(const gp_neu_rel *p, const neu_eval *e, double *terms) {
  double complex a, b;
  if (p->cls == 0)
    a = e->B * e->z1 * ctanh(e->z1 * p->ell), b = e->A * e->z2 * ctanh(e->z2 * p->ell);
  else
    a = e->B * tanc(e->z2, p->ell), b = e->A * tanc(e->z1, p->ell);
  if (terms)
    *terms = cabs(a) + cabs(b);
  return a - b;
}

double complex gp_neu_h(const gp_neu_rel *p, double complex mu) {
  neu_eval e;
  neu_nus(p, mu, &e);
  return neu_num(p, &e, NULL) / (e.nu1 - e.nu2);
}

/* log |z| + i arg z: glibc's clog takes a slow exact path (a sort in __x2y2m1) near |z| = 1, where the
 * counts need no more than the argument and the modulus to a few ulps */
static double complex flog(double complex z) { return log(cabs(z)) + I * carg(z); }

static double complex log_cosh(double complex w) {
  return creal(w) >= 0 ? w + flog(0.5 * (1 + cexp(-2 * w))) : -w + flog(0.5 * (1 + cexp(2 * w)));
}

/* a sample of log D on a contour, with w_j = z_j ell (the phases of the cosh factors) */
typedef struct neu_sample {
  double complex mu, l, w1, w2;
  double dl; /* strict: |d log D/d mu| (else 0) */
} neu_sample;

static neu_sample neu_logD(const gp_neu_rel *p, double complex mu, int *bad) {
  neu_eval e;
  if (p->work && ++*p->work > p->budget)
    *bad = 1;
  neu_nus(p, mu, &e);
  double T;
  double complex num = neu_num(p, &e, &T), dl = e.nu1 - e.nu2;
  neu_sample s = {mu, flog(num) - flog(dl) + log_cosh(e.z1 * p->ell) + log_cosh(e.z2 * p->ell), e.z1 * p->ell,
                  e.z2 * p->ell, 0};
  if (!(cabs(num) > 1e3 * DBL_EPSILON * T) || !(cabs(dl) > 1e-8 * (cabs(e.nu1) + cabs(e.nu2))) ||
      !isfinite(creal(s.l)) || !isfinite(cimag(s.l)))
    *bad = 1;
  s.dl = 0;
  if (p->strict && !*bad) {
    double h = 1e-7 * fmax(cabs(mu), 1e-3);
    neu_eval f;
    neu_nus(p, mu + h, &f);
    double complex n2 = neu_num(p, &f, NULL),
                   l2 = flog(n2) - flog(f.nu1 - f.nu2) + log_cosh(f.z1 * p->ell) + log_cosh(f.z2 * p->ell);
    double dr = creal(l2) - creal(s.l), di = cimag(l2) - cimag(s.l);
    di -= 2 * M_PI * nearbyint(di / (2 * M_PI));
    s.dl = hypot(dr, di) / h;
    if (!isfinite(s.dl))
      *bad = 1;
  }
  return s;
}

double complex gp_neu_logd(const gp_neu_rel *p, double complex mu, int *bad) { return neu_logD(p, mu, bad).l; }

static double wrap_pi(double d) { return d - 2 * M_PI * nearbyint(d / (2 * M_PI)); }

/* change of w_j between two samples, up to the sign of z_j and the order of the pair (branch cuts) */
static double w_change(const neu_sample *a, const neu_sample *b) {
  double d[2];
  for (int o = 0; o < 2; o++) {
    double complex b1 = o ? b->w2 : b->w1, b2 = o ? b->w1 : b->w2;
    d[o] = fmin(cabs(b1 - a->w1), cabs(b1 + a->w1)) + fmin(cabs(b2 - a->w2), cabs(b2 + a->w2));
  }
  return fmin(d[0], d[1]);
}

double gp_neu_phase_rate(const gp_neu_rel *p, double complex mu) {
  int bad = 0;
  double h = 1e-7 * fmax(cabs(mu), 1e-3);
  neu_sample a = neu_logD(p, mu, &bad), b = neu_logD(p, mu + h, &bad);
  return w_change(&a, &b) / h;
}

/* Change of arg D from a to b, subdividing until each piece turns by less than pi/4, |D| changes by less
 * than a factor 4 and the cosh factors' arguments z_j ell move by less than 1/2 together (their phase turns
 * at the rate |d(z ell)/d mu|, ~ 300 per unit of mu near c -> 1: sampled more coarsely, a whole turn of
 * the wrapped difference is invisible) */
static double arg_change(const gp_neu_rel *p, const neu_sample *a, const neu_sample *b, int depth, int *bad) {
  double dphi = wrap_pi(cimag(b->l) - cimag(a->l)), lr = fabs(creal(b->l) - creal(a->l));
  if (fabs(dphi) < M_PI / 4 && lr < 1.4 && w_change(a, b) < 0.5 &&
      (!p->strict || cabs(b->mu - a->mu) * fmax(a->dl, b->dl) < 1))
    return dphi;
  if (depth > 44) {
    *bad = 1;
    return dphi;
  }
  neu_sample m = neu_logD(p, 0.5 * (a->mu + b->mu), bad);
  if (*bad)
    return 0;
  return arg_change(p, a, &m, depth + 1, bad) + arg_change(p, &m, b, depth + 1, bad);
}

/* winding number of D along the closed polygon c[0..nv-1] (c[nv] = c[0] implied), M samples per edge */
static int winding_poly(const gp_neu_rel *p0, const double complex *c, int nv, int M, double *wind) {
  double total = 0, ymin = INFINITY;
  int bad = 0;
  for (int k = 0; k < nv; k++)
    ymin = fmin(ymin, cimag(c[k]));
  for (int k = 0; k < nv && !bad; k++) {
    double complex c0 = c[k], c1 = c[(k + 1) % nv];
    /* strict: only the bottom edges that pass close above the real axis (where real roots can hide a turn) */
    gp_neu_rel pe = *p0;
    pe.strict = p0->strict && cimag(c0) == ymin && cimag(c1) == ymin &&
                fabs(ymin) < 0.02 * fmax(fmax(cabs(c0), cabs(c1)), 1e-3);
    const gp_neu_rel *p = &pe;
    neu_sample a = neu_logD(p, c0, &bad);
    for (int i = 0; i < M && !bad; i++) {
      neu_sample b = neu_logD(p, i + 1 == M ? c1 : c0 + (c1 - c0) * (i + 1) / M, &bad);
      if (bad)
        break;
      total += arg_change(p, &a, &b, 0, &bad);
      a = b;
    }
  }
  *wind = total / (2 * M_PI);
  return bad;
}

static int count_poly(const gp_neu_rel *p, const double complex *c, int nv, int *count) {
  double w1 = NAN, w2;
  for (int M = 16; M <= 1024; M *= 2) {
    if (winding_poly(p, c, nv, M, &w2))
      return 1;
    if (isfinite(w1) && fabs(w1 - w2) < 0.25 && fabs(w2 - nearbyint(w2)) < 0.1) {
      *count = (int)lround(w2);
      return *count >= 0 ? GP_OK : 1;
    }
    w1 = w2;
  }
  return 1;
}

int gp_neu_count_polygon(const gp_neu_rel *p, const double complex *c, int nv, int *count) {
  return count_poly(p, c, nv, count);
}

int gp_neu_count(const gp_neu_rel *p, double x0, double x1, double y0, double y1, int *count) {
  double complex c[4] = {x0 + I * y0, x1 + I * y0, x1 + I * y1, x0 + I * y1};
  return count_poly(p, c, 4, count);
}

int gp_neu_count_upper(const gp_neu_rel *p, double R, double eps, double d, double hi, int *count) {
  double ms = -p->P0 / p->Ge;
  if (!(ms - d > -R && ms + d < R && hi > eps && hi < R))
    return 1;
  double complex c[8] = {-R + I * eps,     ms - d + I * eps, ms - d + I * hi, ms + d + I * hi,
                         ms + d + I * eps, R + I * eps,      R + I * R,       -R + I * R};
  return count_poly(p, c, 8, count);
}

/* Newton on D itself (entire: no poles, unlike H, whose poles near c -> 1 crowd the roots so that Newton on
 * H left a root's basin after a parameter step of 2.5e-4), scaled by |D(x)| at each iterate: the step
 * D/D' does not depend on the scale. */
int gp_neu_newton(const gp_neu_rel *p0, double complex mu0, double maxmove, double complex *mu) {
  gp_neu_rel pn = *p0;
  pn.strict = 0;
  const gp_neu_rel *p = &pn;
  double complex x = mu0;
  double last = INFINITY;
  for (int it = 0; it < 80; it++) {
    double s = fmax(cabs(x), 1e-3), h = 1e-7 * s;
    int bad = 0;
    neu_sample a = neu_logD(p, x, &bad), b = neu_logD(p, x + h, &bad), c = neu_logD(p, x - h, &bad);
    double sc = creal(a.l);
    double complex f = cexp(I * cimag(a.l)), df = (cexp(b.l - sc) - cexp(c.l - sc)) / (2 * h);
    double complex dx = f / df;
    if (!isfinite(creal(dx)) || !isfinite(cimag(dx)))
      return 1;
    if (cabs(dx) > 0.5 * maxmove) /* damped: no jump out of the region */
      dx *= 0.5 * maxmove / cabs(dx);
    x -= dx;
    if (cabs(x - mu0) > maxmove)
      return 1;
    double rel = cabs(dx) / s;
    if (rel <= 1e-14 || (rel >= last && last < 1e-10)) {
      *mu = x;
      return GP_OK;
    }
    last = rel;
  }
  return 1;
}

static int in_box(double complex z, double x0, double x1, double y0, double y1) {
  return creal(z) > x0 && creal(z) < x1 && cimag(z) > y0 && cimag(z) < y1;
}

typedef struct known_roots {
  const double complex *z;
  int n;
} known_roots;

/* roots in the box with known count c; appended to out */
static int roots_rec(const gp_neu_rel *p, double x0, double x1, double y0, double y1, int c, double complex *out,
                     int cap, int *n, int depth, const known_roots *kr) {
  if (c == 0)
    return GP_OK;
  if (kr) { /* c roots in the box and c distinct known roots inside it: they are its roots */
    int k = 0;
    for (int j = 0; j < kr->n; j++)
      k += in_box(kr->z[j], x0, x1, y0, y1);
    if (k == c) {
      for (int j = 0; j < kr->n; j++)
        if (in_box(kr->z[j], x0, x1, y0, y1)) {
          if (*n >= cap)
            return 1;
          out[(*n)++] = kr->z[j];
        }
      return GP_OK;
    }
  }
  double w = x1 - x0, h = y1 - y0;
  if (c == 1) { /* Newton from the centre, and from the box's quarter points */
    double complex st[5] = {0.5 * (x0 + x1) + I * 0.5 * (y0 + y1), x0 + 0.25 * w + I * (y0 + 0.25 * h),
                            x0 + 0.75 * w + I * (y0 + 0.25 * h), x0 + 0.25 * w + I * (y0 + 0.75 * h),
                            x0 + 0.75 * w + I * (y0 + 0.75 * h)};
    for (int k = 0; k < 5; k++) {
      double complex mu;
      if (!gp_neu_newton(p, st[k], 2 * hypot(w, h), &mu) && in_box(mu, x0, x1, y0, y1)) {
        if (*n >= cap)
          return 1;
        out[(*n)++] = mu;
        return GP_OK;
      }
    }
  }
  if (depth > 40)
    return 1;
  /* split the longer side; the cut moved off a root (a bad contour) */
  static const double fr[5] = {0.5, 0.4713, 0.5287, 0.4417, 0.5583};
  for (int k = 0; k < 5; k++) {
    int ca, cb;
    if (w >= h) {
      double xm = x0 + fr[k] * w;
      if (gp_neu_count(p, x0, xm, y0, y1, &ca) || gp_neu_count(p, xm, x1, y0, y1, &cb) || ca + cb != c)
        continue;
      if (roots_rec(p, x0, xm, y0, y1, ca, out, cap, n, depth + 1, kr))
        return 1;
      return roots_rec(p, xm, x1, y0, y1, cb, out, cap, n, depth + 1, kr);
    } else {
      double ym = y0 + fr[k] * h;
      if (gp_neu_count(p, x0, x1, y0, ym, &ca) || gp_neu_count(p, x0, x1, ym, y1, &cb) || ca + cb != c)
        continue;
      if (roots_rec(p, x0, x1, y0, ym, ca, out, cap, n, depth + 1, kr))
        return 1;
      return roots_rec(p, x0, x1, ym, y1, cb, out, cap, n, depth + 1, kr);
    }
  }
  return 1;
}

static int roots_known(const gp_neu_rel *p, double x0, double x1, double y0, double y1, int count,
                       const known_roots *kr, double complex *out, int cap, int *n) {
  *n = 0;
  int st = roots_rec(p, x0, x1, y0, y1, count, out, cap, n, 0, kr);
  if (st || *n != count)
    return 1;
  for (int a = 0; a < *n; a++)
    for (int b = 0; b < a; b++)
      if (cabs(out[a] - out[b]) <= 1e-10 * fmax(cabs(out[a]), 1e-3))
        return 1;
  return GP_OK;
}

int gp_neu_roots_in(const gp_neu_rel *p, double x0, double x1, double y0, double y1, int count, double complex *out,
                    int cap, int *n) {
  return roots_known(p, x0, x1, y0, y1, count, NULL, out, cap, n);
}

int gp_neu_roots_known(const gp_neu_rel *p, double x0, double x1, double y0, double y1, int count,
                       const double complex *known, int nk, double complex *out, int cap, int *n) {
  for (int a = 0; a < nk; a++) /* the pruning needs distinct roots */
    for (int b = 0; b < a; b++)
      if (cabs(known[a] - known[b]) <= 1e-10 * fmax(cabs(known[a]), 1e-3))
        return roots_known(p, x0, x1, y0, y1, count, NULL, out, cap, n);
  known_roots kr = {known, nk};
  return roots_known(p, x0, x1, y0, y1, count, &kr, out, cap, n);
}

int gp_neu_mode_index(const gp_neu_rel *p, double complex mu) {
  neu_eval e;
  neu_nus(p, mu, &e);
  double kmax = 2 * sqrt(fmax(cabs(e.nu1), cabs(e.nu2))) + 20 * M_PI / p->L0;
  int nmax = (int)fmin(kmax * p->L0 / M_PI, 400000.0), best = 0;
  double bv = -1;
  for (int n = p->cls == 0 ? 1 : 2; n <= nmax; n += 2) {
    double k = n * M_PI / p->L0, k2 = k * k;
    double v = k2 / (cabs(e.nu1 + k2) * cabs(e.nu2 + k2));
    if (v > bv)
      bv = v, best = n;
  }
  return best;
}

/* One sample of the disc proof (gp_neu_real_disc) at mu: the G-scaled quantities, analytic about mu*. */
typedef struct disc_sample {
  double complex g2d2; /* G^2 delta^2 (a polynomial in mu) */
  double complex gd;   /* G delta, continued along the circle */
  double complex gnb;  /* G nu_b (nu_b the big root, -> c/G at mu*) */
  double complex gbb;  /* G (nu_b - m11) */
  double complex psi;  /* 1/nu_b */
  double complex cs;   /* cosh(z_s ell) (entire in nu_s: its zeros are poles of tanh(z_s ell)) */
  double complex sc;   /* sinh(z_s ell)/z_s (entire in nu_s: its zeros are the zeros of tanh(z_s ell)/z_s) */
  double h;            /* |h|: |Q/w|^2 */
  double w;            /* |w| = ell |nu_b|^(1/2) */
} disc_sample;

/* prev_gd: G delta at the previous sample (NAN: the first, where the big root is chosen as the larger) */
static disc_sample disc_at(const gp_neu_rel *p, double complex mu, double complex prev_gd, int first) {
  disc_sample s;
  double complex G = p->P0 + mu * p->Ge;
  double complex gm0 = p->gl * mu;
  double complex gm3 = (p->lam / p->D) * ((mu + p->kappa) * p->lam * G + p->rho0 * mu * p->Cz);
  double complex ghalf = 0.5 * (gm0 - gm3), gmid = 0.5 * (gm0 + gm3);
  s.g2d2 = ghalf * ghalf + gm0 * p->Cz * p->lam * p->rho0 * mu / p->D;
  double complex gd = csqrt(s.g2d2);
  if (first) {
    if (cabs(gmid - gd) > cabs(gmid + gd))
      gd = -gd;
  } else if (cabs(gd + prev_gd) < cabs(gd - prev_gd))
    gd = -gd;
  s.gd = gd;
  s.gnb = gmid + gd;
  double complex gdet = p->gl * mu * p->lam * p->lam * (mu + p->kappa) / p->D; /* G nu_b nu_s */
  double complex nb = s.gnb / G, ns = gdet / s.gnb, gns = G * ns;
  s.gbb = s.gnb - gm0;
  s.psi = G / s.gnb;
  s.w = p->ell * sqrt(cabs(nb));
  double complex ratio = (gns - gm0) / s.gbb; /* A_s/B_b = (nu_s - m11)/(nu_b - m11) */
  double complex zs = csqrt(ns), th = ctanh(zs * p->ell);
  s.cs = ccosh(zs * p->ell);
  s.sc = cabs(zs * p->ell) < 1e-5 ? p->ell * (1 + ns * p->ell * p->ell / 6) : csinh(zs * p->ell) / zs;
  double complex h;
  if (p->cls == 0) /* tanh w = Q/w, (Q/w)^2 = (A_s/B_b)^2 nu_s tanh^2(z_s ell)/nu_b */
    h = ratio * ratio * ns * th * th * s.psi;
  else { /* coth w = Q/w, (Q/w)^2 = (A_s/B_b)^2/(nu_b tanc_s^2), tanc_s = tanh(z_s ell)/z_s */
    double complex tc = tanc(zs, p->ell);
    h = ratio * ratio * s.psi / (tc * tc);
  }
  s.h = cabs(h);
  return s;
}

/* the change of arg f between samples, -1e9 when a step is not resolved (|change| >= pi/4) */
static double disc_darg(double complex a, double complex b) {
  double d = carg(b / a);
  return fabs(d) < M_PI / 4 ? d : -1e9;
}

/* The checks on the circle |mu - mu*| = rho with M samples: outer (rho = d) or inner (d/2).  Returns 1 when a
 * check fails; sets *hmax, *wmin, *wmax. */
static int disc_circle(const gp_neu_rel *p, double rho, int M, int outer, double *hmax, double *wmin, double *wmax) {
  double ms = -p->P0 / p->Ge;
  double wind[6] = {0, 0, 0, 0, 0, 0};
  disc_sample a = {0}, first = {0};
  *hmax = 0, *wmin = INFINITY, *wmax = 0;
  for (int k = 0; k <= M; k++) {
    double th = 2 * M_PI * k / M;
    disc_sample b = k == M ? first : disc_at(p, ms + rho * cexp(I * th), a.gd, k == 0);
    if (k == M && cabs(a.gd + first.gd) < cabs(a.gd - first.gd))
      return 1; /* G delta does not come back to itself: a branch point inside */
    if (k == 0)
      first = b;
    if (!(isfinite(b.h) && isfinite(b.w)) || !(cabs(b.gnb) >= 4 * cabs(b.gnb - 2 * b.gd)))
      return 1; /* the big root not well apart from the small one (|G nu_s| = |G nu_b - 2 G delta|) */
    *hmax = fmax(*hmax, b.h), *wmin = fmin(*wmin, b.w), *wmax = fmax(*wmax, b.w);
    if (k > 0) {
      double dg[6] = {disc_darg(a.psi, b.psi), disc_darg(a.g2d2, b.g2d2), disc_darg(a.gnb, b.gnb),
                      disc_darg(a.gbb, b.gbb), disc_darg(a.cs, b.cs),     disc_darg(a.sc, b.sc)};
      for (int j = 0; j < 6; j++) {
        if (dg[j] < -10)
          return 1;
        wind[j] += dg[j];
      }
      if (outer && !(dg[0] > 0))
        return 1; /* psi(circle) not star-shaped about 0 */
    }
    a = b;
  }
  if (!outer)
    return 0;
  for (int j = 1; j < 6; j++)
    if (fabs(wind[j]) > M_PI)
      return 1;                           /* a zero inside: G^2 delta^2 (branch point), G nu_b or G (nu_b - m11) */
  return fabs(wind[0] - 2 * M_PI) > M_PI; /* psi winds once */
}

int gp_neu_real_disc(const gp_neu_rel *p, double d) {
  if (!(d > 0) || !(p->Ge > 0))
    return 1;
  double h1, h2, wi, wo, dummy;
  /* (i)-(iii) on the circle of radius d at 256 and 512 samples, (iv) against the circle of radius d/2 */
  if (disc_circle(p, d, 256, 1, &h1, &dummy, &dummy) || disc_circle(p, d, 512, 1, &h2, &dummy, &wo))
    return 1;
  if (!(h2 <= 0.15) || h2 > 1.05 * h1 + 1e-3)
    return 1; /* |h| not below 0.15 (< tanh(1/2)^2 = 0.2135), or its maximum not resolved */
  if (disc_circle(p, 0.5 * d, 512, 0, &dummy, &wi, &dummy))
    return 1;
  return wi - 1 >= 1.02 * wo ? 0 : 1;
}

double gp_neu_real_radius(const gp_neu_rel *p, double rmax) {
  double d = 2 * rmax;
  for (int k = 0; k < 24; k++, d *= 0.5)
    if (!gp_neu_real_disc(p, d))
      return 0.5 * d;
  return 0;
}
