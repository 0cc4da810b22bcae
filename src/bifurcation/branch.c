/*
 * branch.c - pseudo-arclength continuation of a periodic-orbit branch from
 * its Hopf point, with folds of cycles located.
 *
 * Unknowns z = (y, T, p): a point on the orbit, the period, the parameter.
 * Equations (bordered Newton, n + 2 of them):
 *   phi_T(y; p) - y = 0                      (periodicity)
 *   F(y_prev; p_prev) . (y - y_prev) = 0      (phase: the previous point's)
 *   <t_prev, z - z_prev>_w - ds = 0           (pseudo-arclength)
 * with the Jacobian [[M - I, F(phi_T), dphi/dp], [F(y_prev)^T, 0, 0],
 * [w t_prev^T]], M the monodromy (variational equations) and dphi/dp by a
 * central difference of the flow in p (step 1e-5 of the parameter scale:
 * error ~ tol/h ~ 1e-5 relative, enough for a Newton direction; convergence is
 * judged on the residual).  The scaled inner product
 * <a, b>_w = sum a_y b_y/n + a_T b_T/T_0^2 + a_p b_p/S_p^2 (T_0 the Hopf
 * period, S_p = |to - from|).  Chord iterations: the matrix from the previous
 * point is reused until the residual fails to fall 3x.
 *
 * The unit tangent at each point solves the same matrix (phase row F(y)^T)
 * with the last row w t_prev and right-hand side e_{n+2}.  A fold of cycles is
 * where the tangent's parameter component dp/ds changes sign; it is located
 * by the Illinois variant of regula falsi on dp/ds(s) along the step from the
 * last point before it (each evaluation one corrector solve and one tangent),
 * until |dp/ds| < 1e-6 or 8 evaluations; near a fold p(s) = p_f + O(s - s_f)^2,
 * so the reported parameter is accurate to the square of the bracket in s
 * (`bracket`: the parameter change between the last two evaluations, an upper
 * bound of that error), the amplitude there only to its square root.
 *
 * Other bifurcations of the cycle from the Floquet multipliers (the trivial one excluded): where
 * the number of real negative multipliers outside the unit circle changes between neighbours, a
 * period doubling (a multiplier through -1); where the number of complex ones outside changes, a
 * Neimark-Sacker (torus) bifurcation (a pair through the unit circle at angle +-theta).  Each is
 * located by the Illinois regula falsi on g(s) = |m(s)| - 1 of that multiplier (for period
 * doubling the real negative one nearest -1, for a torus the complex one nearest the circle) along
 * the arclength step between the two points, each evaluation one corrector and one monodromy (at
 * tol_phi), until |g| <= 1e-10, 10 evaluations, or the parameter bracket below 1e-12 of the range;
 * `bracket` is the parameter interval still bracketing the sign change (an upper bound of the
 * location error, to which the multiplier's own error ~ tol_phi/|dg/dp| adds).  A crossing whose g
 * has the same sign at both ends (two multipliers at once, a pair meeting the real axis outside
 * the circle) is reported as `stability_change` (not located), as one of +1 without a fold.
 */
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bifurcation/bif_impl.h"
#include "growphase/gp_bifurcation.h"
#include "growphase/gp_status.h"

typedef struct bctx {
  const gp_bif_ode *ode;
  int method, n;
  double tol, tol_phi, wy, wT, wp, hp;
  /* linearisation at the last converged point */
  double *M, *phip, *fy;
  /* workspace */
  double *K, *rhs, *yT, *fT, *ya, *yb, *fref, *Mw;
  lapack_int *piv;
} bctx;

typedef struct zpt {
  double *y; /* n */
  double T, p;
  double *t; /* tangent, n + 2 */
} zpt;

static int flow(bctx *c, const double *y, double T, double p, double *out, double tol, double *Phi) {
  int st = c->ode->set_param(c->ode->ctx, p);
  if (st)
    return st;
  memcpy(out, y, (size_t)c->n * sizeof *out);
  return gp_bif_integrate_with(c->method, c->ode, out, T, tol, Phi, NULL, NULL, NULL);
}

/* M, dphi/dp and F(y) at (y, T, p); leaves the ODE at p */
static int linearise(bctx *c, const double *y, double T, double p) {
  int n = c->n;
  int st = flow(c, y, T, p - c->hp, c->ya, c->tol, NULL);
  GP_TRY(st, flow(c, y, T, p + c->hp, c->yb, c->tol, NULL));
  if (!st)
    for (int i = 0; i < n; i++)
      c->phip[i] = (c->yb[i] - c->ya[i]) / (2 * c->hp);
  GP_TRY(st, flow(c, y, T, p, c->yT, c->tol_phi, c->M));
  GP_TRY(st, c->ode->rhs(c->ode->ctx, y, c->fy, 0, NULL, NULL));
  return st;
}

/* the bordered matrix with rows [M - I, fT, phip], [fref^T, 0, 0], [last] into c->K, solved for rhs */
static int bordered_solve(bctx *c, const double *fT, const double *fref, const double *last, double *sol) {
  int n = c->n, n2 = n + 2;
  double *K = c->K;
  for (int j = 0; j < n; j++) {
    for (int i = 0; i < n; i++)
      K[i + (size_t)j * n2] = c->M[i + (size_t)j * n] - (i == j);
    K[n + (size_t)j * n2] = fref[j];
    K[n + 1 + (size_t)j * n2] = last[j];
  }
  for (int i = 0; i < n; i++) {
    K[i + (size_t)n * n2] = fT[i];
    K[i + (size_t)(n + 1) * n2] = c->phip[i];
  }
  K[n + (size_t)n * n2] = 0;
  K[n + (size_t)(n + 1) * n2] = 0;
  K[n + 1 + (size_t)n * n2] = last[n];
  K[n + 1 + (size_t)(n + 1) * n2] = last[n + 1];
  lapack_int info = LAPACKE_dgesv(LAPACK_COL_MAJOR, n2, 1, K, n2, c->piv, sol, n2);
  if (info != 0)
    return gp_error(GP_ENOCONV, "orbit continuation: the bordered Newton matrix is singular (dgesv info %d)",
                    (int)info);
  return GP_OK;
}

static double wdot(const bctx *c, const double *a, const double *b) {
  double s = 0;
  for (int i = 0; i < c->n; i++)
    s += c->wy * a[i] * b[i];
  return s + c->wT * a[c->n] * b[c->n] + c->wp * a[c->n + 1] * b[c->n + 1];
}

/* the unit tangent at the point just linearised (c->M, c->phip, c->fy), oriented along tprev */
static int tangent(bctx *c, const double *tprev, double *t) {
  int n = c->n;
  double *last = c->Mw; /* n + 2 scratch (Mw is n x n >= n + 2 for n >= 2) */
  for (int i = 0; i < n; i++)
    last[i] = c->wy * tprev[i];
  last[n] = c->wT * tprev[n];
  last[n + 1] = c->wp * tprev[n + 1];
  for (int i = 0; i < n + 2; i++)
    t[i] = i == n + 1 ? 1 : 0; /* right-hand side e_{n+2} */
  int st = bordered_solve(c, c->fy, c->fy, last, t);
  if (st)
    return st;
  double nr = sqrt(wdot(c, t, t));
  if (!(nr > 0) || !isfinite(nr))
    return gp_error(GP_ENOCONV, "orbit continuation: the tangent is not finite");
  for (int i = 0; i < n + 2; i++)
    t[i] /= nr;
  return GP_OK;
}

/* the corrector from zp along its tangent with arclength step ds into z (y, T, p); the chord matrix
 * is the one in c (from zp); *iters the Newton iterations */
static int corrector(bctx *c, const zpt *zp, double ds, zpt *z, int *iters) {
  int n = c->n, st = GP_OK;
  double *dz = c->rhs;
  for (int i = 0; i < n; i++)
    z->y[i] = zp->y[i] + ds * zp->t[i];
  z->T = zp->T + ds * zp->t[n];
  z->p = zp->p + ds * zp->t[n + 1];
  st = c->ode->set_param(c->ode->ctx, zp->p);
  GP_TRY(st, c->ode->rhs(c->ode->ctx, zp->y, c->fref, 0, NULL, NULL));
  double *last = malloc((size_t)(n + 2) * sizeof *last);
  if (!last)
    return gp_error(GP_ENOMEM, "orbit continuation: no memory");
  for (int i = 0; i < n; i++)
    last[i] = c->wy * zp->t[i];
  last[n] = c->wT * zp->t[n];
  last[n + 1] = c->wp * zp->t[n + 1];
  double res_prev = INFINITY, res = INFINITY, step = INFINITY;
  int conv = 0, it;
  for (it = 1; !st && it <= 16; it++) {
    GP_TRY(st, flow(c, z->y, z->T, z->p, c->yT, c->tol, NULL));
    GP_TRY(st, c->ode->rhs(c->ode->ctx, c->yT, c->fT, 0, NULL, NULL));
    if (st)
      break;
    double ny = 0, ph = 0, al = -ds;
    res = 0;
    for (int i = 0; i < n; i++) {
      ny = fmax(ny, fabs(z->y[i]));
      res = fmax(res, fabs(c->yT[i] - z->y[i]));
      ph += c->fref[i] * (z->y[i] - zp->y[i]);
      al += last[i] * (z->y[i] - zp->y[i]);
    }
    al += last[n] * (z->T - zp->T) + last[n + 1] * (z->p - zp->p);
    res /= fmax(ny, 1e-300);
    if (!(res < res_prev / 3) && it > 1) {
      /* the chord matrix is not good enough here: linearise at the current point */
      GP_TRY(st, linearise(c, z->y, z->T, z->p));
      if (st)
        break;
    }
    res_prev = res;
    for (int i = 0; i < n; i++)
      dz[i] = -(c->yT[i] - z->y[i]);
    dz[n] = -ph;
    dz[n + 1] = -al;
    st = bordered_solve(c, c->fT, c->fref, last, dz);
    if (st)
      break;
    step = 0;
    for (int i = 0; i < n; i++)
      step = fmax(step, fabs(dz[i]));
    step /= fmax(ny, 1e-300);
    double lam = fabs(dz[n]) > 0.2 * z->T ? 0.2 * z->T / fabs(dz[n]) : 1;
    for (int i = 0; i < n; i++)
      z->y[i] += lam * dz[i];
    z->T += lam * dz[n];
    z->p += lam * dz[n + 1];
    if (!(z->T > 0)) {
      st = gp_error(GP_ENOCONV, "orbit continuation: Newton drove the period to %g", z->T);
      break;
    }
    double sp = fabs(dz[n + 1]) * sqrt(c->wp);
    if (lam == 1 && step < 1e-9 && sp < 1e-9 && res < 1e-7) {
      conv = 1;
      break;
    }
  }
  free(last);
  *iters = it;
  if (!st && !conv)
    st = gp_error(GP_ENOCONV, "orbit continuation: the corrector did not converge (residual %.2e, step %.2e)", res,
                  step);
  return st;
}

void gp_bif_branch_free(gp_bif_branch *b) {
  for (int i = 0; i < b->n; i++)
    gp_bif_orbit_clear(&b->pts[i].orbit);
  free(b->pts);
  memset(b, 0, sizeof *b);
}

static void add_ev(gp_bif_branch *b, const char *type, double p, double T, double amp, double bracket, int index,
                   int sa, int sb) {
  if (b->nevents >= GP_BIF_EVENTS_MAX)
    return;
  gp_bif_branch_event *e = &b->ev[b->nevents++];
  snprintf(e->type, sizeof e->type, "%s", type);
  e->param = p;
  e->period = T;
  e->amplitude = amp;
  e->bracket = bracket;
  e->index = index;
  e->stable_before = sa;
  e->stable_after = sb;
  e->mult_re = e->mult_im = e->angle = NAN;
}

/* fill the branch point from the converged z: multipliers from c->M (copied), L statistics */
static int make_point(bctx *c, const zpt *z, const gp_bif_hopf *h, double ds, int iters, gp_bif_branch *b) {
  int n = c->n;
  if (b->n == b->cap) {
    int cap = b->cap ? 2 * b->cap : 16;
    gp_bif_branch_point *q = realloc(b->pts, (size_t)cap * sizeof *q);
    if (!q)
      return gp_error(GP_ENOMEM, "orbit continuation: no memory");
    b->pts = q;
    b->cap = cap;
  }
  gp_bif_branch_point *pt = &b->pts[b->n];
  memset(pt, 0, sizeof *pt);
  gp_bif_orbit *o = &pt->orbit;
  pt->param = z->p;
  pt->ds = ds;
  pt->tangent_param = z->t[n + 1];
  o->period = z->T;
  o->newton_iters = iters;
  o->y0 = malloc((size_t)n * sizeof *o->y0);
  if (!o->y0)
    return gp_error(GP_ENOMEM, "orbit continuation: no memory");
  memcpy(o->y0, z->y, (size_t)n * sizeof *o->y0);
  b->n++; /* owned from here on */
  int st = flow(c, z->y, z->T, z->p, c->yT, c->tol, NULL);
  if (!st) {
    double ny = 0, r = 0;
    for (int i = 0; i < n; i++) {
      ny = fmax(ny, fabs(z->y[i]));
      r = fmax(r, fabs(c->yT[i] - z->y[i]));
    }
    o->residual = r / ny;
    memcpy(c->yT, z->y, (size_t)n * sizeof *c->yT);
    st = gp_bif_integrate_with(c->method, c->ode, c->yT, z->T, c->tol, NULL, &o->L_min, &o->L_max, &o->L_mean);
  }
  if (!st) {
    memcpy(c->Mw, c->M, (size_t)n * n * sizeof *c->Mw);
    st = bif_orbit_floquet(o, c->Mw, n);
    o->monodromies = 1;
  }
  pt->amplitude = 0.5 * (o->L_max - o->L_min);
  pt->sqrt_law = h && h->L_coef > 0 ? h->L_coef * sqrt(fabs(z->p - h->param)) : NAN;
  return st;
}

static int zalloc(zpt *z, int n) {
  z->y = malloc((size_t)n * sizeof *z->y);
  z->t = malloc((size_t)(n + 2) * sizeof *z->t);
  return z->y && z->t ? GP_OK : gp_error(GP_ENOMEM, "orbit continuation: no memory");
}
static void zfree(zpt *z) {
  free(z->y);
  free(z->t);
}
static void zcopy(zpt *d, const zpt *s, int n) {
  memcpy(d->y, s->y, (size_t)n * sizeof *d->y);
  memcpy(d->t, s->t, (size_t)(n + 2) * sizeof *d->t);
  d->T = s->T;
  d->p = s->p;
}

/* locate the fold between za (tangent component ga) and the point at step s1 from it (gb) */
static int refine_fold(bctx *c, const zpt *za, double s1, double ga, double gb, zpt *zf, double *bracket) {
  int n = c->n, st = GP_OK, it = 0, side = 0;
  double s0 = 0, g0 = ga, g1 = gb, plast = NAN, pprev = za->p;
  /* the chord matrix from za for every corrector */
  double *M0 = malloc((size_t)n * n * sizeof *M0), *pp0 = malloc((size_t)n * sizeof *pp0);
  if (!M0 || !pp0) {
    free(M0);
    free(pp0);
    return gp_error(GP_ENOMEM, "orbit continuation: no memory");
  }
  st = linearise(c, za->y, za->T, za->p);
  if (!st) {
    memcpy(M0, c->M, (size_t)n * n * sizeof *M0);
    memcpy(pp0, c->phip, (size_t)n * sizeof *pp0);
  }
  zcopy(zf, za, n);
  for (it = 0; !st && it < 8; it++) {
    double s = s0 - g0 * (s1 - s0) / (g1 - g0);
    if (!(s > fmin(s0, s1) && s < fmax(s0, s1)))
      s = 0.5 * (s0 + s1);
    memcpy(c->M, M0, (size_t)n * n * sizeof *M0);
    memcpy(c->phip, pp0, (size_t)n * sizeof *pp0);
    int iters;
    st = corrector(c, za, s, zf, &iters);
    GP_TRY(st, linearise(c, zf->y, zf->T, zf->p));
    GP_TRY(st, tangent(c, za->t, zf->t));
    if (st)
      break;
    double g = zf->t[n + 1];
    pprev = plast;
    plast = zf->p;
    if ((g > 0) == (g0 > 0)) {
      s0 = s;
      g0 = g;
      if (side == -1)
        g1 *= 0.5;
      side = -1;
    } else {
      s1 = s;
      g1 = g;
      if (side == 1)
        g0 *= 0.5;
      side = 1;
    }
    if (fabs(g) < 1e-6)
      break;
  }
  *bracket = isfinite(pprev) ? fabs(plast - pprev) : fabs(plast - za->p);
  free(M0);
  free(pp0);
  return st;
}

/* ---- period doubling and torus points from the multipliers ---- */
enum { XK_PD = 1, XK_NS = 2 };

/* nontrivial multipliers outside the unit circle: real negative ones, complex ones */
static void out_counts(const gp_bif_orbit *o, int *neg, int *cplx) {
  *neg = *cplx = 0;
  for (int i = 0; i < o->nmult; i++) {
    if (i == o->trivial_index || !(hypot(o->mre[i], o->mim[i]) > 1))
      continue;
    if (o->mim[i] != 0)
      (*cplx)++;
    else if (o->mre[i] < 0)
      (*neg)++;
  }
}

/* the multiplier of this kind (period doubling: the real negative one nearest -1; torus: the one with
 * im > 0 nearest the unit circle), its g = |m| - 1; the index, -1 if there is none */
static int crossing_mult(const gp_bif_orbit *o, int kind, double *g) {
  int best = -1;
  double bd = INFINITY;
  for (int i = 0; i < o->nmult; i++) {
    if (i == o->trivial_index)
      continue;
    double d;
    if (kind == XK_PD && o->mim[i] == 0 && o->mre[i] < 0)
      d = fabs(o->mre[i] + 1);
    else if (kind == XK_NS && o->mim[i] > 0)
      d = fabs(hypot(o->mre[i], o->mim[i]) - 1);
    else
      continue;
    if (d < bd) {
      bd = d;
      best = i;
    }
  }
  if (best >= 0)
    *g = hypot(o->mre[best], o->mim[best]) - 1;
  return best;
}

/* locate g = 0 of the crossing multiplier between za (g = ga, s = 0) and the point at step s1 from it
 * (g = gb, parameter p1): the point into zf, the multiplier into *mre, *mim, the parameter interval
 * still bracketing the sign change into *bracket */
static int refine_mult(bctx *c, const zpt *za, double s1, double p1, int kind, double ga, double gb, zpt *zf,
                       double *mre, double *mim, double *bracket) {
  int n = c->n, st = GP_OK, side = 0;
  double s0 = 0, g0 = ga, g1 = gb, q0 = za->p, q1 = p1, ptol = 1e-12 / sqrt(c->wp);
  double *M0 = malloc((size_t)n * n * sizeof *M0), *pp0 = malloc((size_t)n * sizeof *pp0);
  gp_bif_orbit o;
  memset(&o, 0, sizeof o);
  if (!M0 || !pp0) {
    free(M0);
    free(pp0);
    return gp_error(GP_ENOMEM, "orbit continuation: no memory");
  }
  st = linearise(c, za->y, za->T, za->p);
  if (!st) {
    memcpy(M0, c->M, (size_t)n * n * sizeof *M0);
    memcpy(pp0, c->phip, (size_t)n * sizeof *pp0);
  }
  zcopy(zf, za, n);
  *mre = *mim = NAN;
  for (int it = 0; !st && it < 10; it++) {
    double s = s0 - g0 * (s1 - s0) / (g1 - g0);
    if (!(s > fmin(s0, s1) && s < fmax(s0, s1)))
      s = 0.5 * (s0 + s1);
    memcpy(c->M, M0, (size_t)n * n * sizeof *M0);
    memcpy(c->phip, pp0, (size_t)n * sizeof *pp0);
    int iters;
    st = corrector(c, za, s, zf, &iters);
    GP_TRY(st, linearise(c, zf->y, zf->T, zf->p));
    if (st)
      break;
    memcpy(c->Mw, c->M, (size_t)n * n * sizeof *c->Mw);
    st = bif_orbit_floquet(&o, c->Mw, n);
    double g = NAN;
    int k = st ? -1 : crossing_mult(&o, kind, &g);
    if (!st && k < 0)
      st = gp_error(GP_ENOCONV, "orbit continuation: the crossing multiplier was lost between the points");
    if (st)
      break;
    *mre = o.mre[k];
    *mim = o.mim[k];
    if ((g > 0) == (g0 > 0)) {
      s0 = s;
      g0 = g;
      q0 = zf->p;
      if (side == -1)
        g1 *= 0.5;
      side = -1;
    } else {
      s1 = s;
      g1 = g;
      q1 = zf->p;
      if (side == 1)
        g0 *= 0.5;
      side = 1;
    }
    if (fabs(g) <= 1e-10 || fabs(q1 - q0) <= ptol)
      break;
  }
  *bracket = fabs(q1 - q0);
  gp_bif_orbit_clear(&o);
  free(M0);
  free(pp0);
  return st;
}

int gp_bif_orbit_continue(int method, const gp_bif_ode *ode, const gp_bif_hopf *h, double from, double to, int count,
                          double tol, gp_bif_branch *b) {
  memset(b, 0, sizeof *b);
  if (!h || !h->hopf || !h->qre || !(h->l1 != 0) || !(h->dmu != 0))
    return gp_error(GP_EINVAL, "orbit continuation: a Hopf point with l1 and d mu/d par is needed to start from");
  if (!(count >= 2) || !(from != to) || !isfinite(from) || !isfinite(to))
    return gp_error(GP_EINVAL, "orbit continuation: the range %g .. %g must be finite and not empty, count >= 2", from,
                    to);
  if (!(tol > 0 && tol < 1e-4))
    return gp_error(GP_EINVAL, "orbit continuation: tolerance %g must be in (0, 1e-4)", tol);
  double lo = fmin(from, to), hi = fmax(from, to), Sp = hi - lo;
  if (!(h->param >= lo && h->param <= hi))
    return gp_error(GP_EDOM, "orbit continuation: the Hopf point %g is outside the range %g .. %g", h->param, lo, hi);
  int n = ode->n, st = GP_OK;
  bctx c;
  memset(&c, 0, sizeof c);
  c.ode = ode;
  c.method = method;
  c.n = n;
  c.tol = tol;
  c.tol_phi = fmax(tol, 1e-8);
  c.wy = 1.0 / n;
  double T0 = 2 * 3.14159265358979323846 / h->omega;
  c.wT = 1 / (T0 * T0);
  c.wp = 1 / (Sp * Sp);
  c.hp = 1e-5 * fmax(Sp, fabs(h->param));
  size_t nn = (size_t)n * n, n2 = (size_t)n + 2;
  c.M = malloc(nn * 8);
  c.Mw = malloc((nn > n2 ? nn : n2) * 8);
  c.phip = malloc((size_t)n * 8);
  c.fy = malloc((size_t)n * 8);
  c.K = malloc(n2 * n2 * 8);
  c.rhs = malloc(n2 * 8);
  c.yT = malloc((size_t)n * 8);
  c.fT = malloc((size_t)n * 8);
  c.ya = malloc((size_t)n * 8);
  c.yb = malloc((size_t)n * 8);
  c.fref = malloc((size_t)n * 8);
  c.piv = malloc(n2 * sizeof *c.piv);
  zpt za = {0}, zb = {0}, zf = {0};
  if (!c.M || !c.Mw || !c.phip || !c.fy || !c.K || !c.rhs || !c.yT || !c.fT || !c.ya || !c.yb || !c.fref || !c.piv)
    st = gp_error(GP_ENOMEM, "orbit continuation: no memory (n = %d)", n);
  GP_TRY(st, zalloc(&za, n));
  GP_TRY(st, zalloc(&zb, n));
  GP_TRY(st, zalloc(&zf, n));
  /* the first point: shooting at a fixed parameter from the square-root law's guess */
  double side = -h->dmu * h->l1 > 0 ? 1 : -1; /* the orbit exists where dmu (p - pc) l1 < 0 */
  double dp = 0.25 * Sp / count;
  if (side > 0)
    dp = fmin(dp, 0.999 * (hi - h->param));
  else
    dp = fmin(dp, 0.999 * (h->param - lo));
  if (!st && !(dp > 0))
    st =
        gp_error(GP_EDOM, "orbit continuation: the range %g .. %g has no room on the orbit's side of the Hopf point %g",
                 lo, hi, h->param);
  gp_bif_orbit o1;
  memset(&o1, 0, sizeof o1);
  for (int k = 0; !st && k < 6; k++, dp *= 0.25) {
    double T;
    int gs = gp_bif_orbit_guess_hopf(ode, h, h->param + side * dp, za.y, &T);
    if (!gs)
      gs = gp_bif_orbit_shoot_with(method, ode, za.y, T, tol, &o1);
    if (!gs) {
      memcpy(za.y, o1.y0, (size_t)n * 8);
      za.T = o1.period;
      za.p = h->param + side * dp;
      gp_bif_orbit_clear(&o1);
      break;
    }
    if (k == 5)
      st = gs;
  }
  GP_TRY(st, linearise(&c, za.y, za.T, za.p));
  if (!st) {
    for (int i = 0; i < n + 2; i++)
      zb.t[i] = 0;
    zb.t[n + 1] = side / sqrt(c.wp); /* the initial orientation: away from the Hopf point */
    st = tangent(&c, zb.t, za.t);
  }
  GP_TRY(st, make_point(&c, &za, h, 0, 1, b));
  double ds0 = 1.0 / count, ds = ds0, dsmax = 2.0 / count, dsmin = ds0 / 256;
  int maxpts = 4 * count + 8;
  snprintf(b->end, sizeof b->end, "the point limit (%d) was reached", maxpts);
  while (!st && b->n < maxpts) {
    int iters = 0;
    int cs = corrector(&c, &za, ds, &zb, &iters);
    GP_TRY(cs, linearise(&c, zb.y, zb.T, zb.p));
    GP_TRY(cs, tangent(&c, za.t, zb.t));
    if (cs) {
      /* restore the chord matrix at za and retry with a smaller step */
      ds *= 0.5;
      if (ds < dsmin) {
        snprintf(b->end, sizeof b->end, "the corrector failed at the smallest step (%.3g): %s", ds, gp_last_error());
        add_ev(b, "branch_end", za.p, za.T, b->pts[b->n - 1].amplitude, NAN, b->n - 1, -2, -2);
        break;
      }
      st = linearise(&c, za.y, za.T, za.p);
      continue;
    }
    if (zb.p < lo || zb.p > hi) {
      snprintf(b->end, sizeof b->end, "the branch left the range %g .. %g", lo, hi);
      break;
    }
    double ga = za.t[n + 1], gb = zb.t[n + 1];
    int prev = b->n - 1;
    st = make_point(&c, &zb, h, ds, iters, b);
    if (st)
      break;
    gp_bif_branch_point *pa = &b->pts[prev], *pb = &b->pts[b->n - 1];
    int fold = (ga > 0) != (gb > 0);
    if (fold) {
      /* the linearisation at zb is needed afterwards: saved in c by the last call; refine_fold overwrites it */
      double br = NAN;
      int fs = refine_fold(&c, &za, ds, ga, gb, &zf, &br);
      double amp = NAN;
      if (!fs) {
        memcpy(c.yT, zf.y, (size_t)n * 8);
        double mn, mx;
        fs = gp_bif_integrate_with(method, ode, c.yT, zf.T, tol, NULL, &mn, &mx, NULL);
        amp = 0.5 * (mx - mn);
      }
      if (!fs)
        add_ev(b, "fold", zf.p, zf.T, amp, br, prev, pa->orbit.stable, pb->orbit.stable);
      else
        add_ev(b, "fold", 0.5 * (za.p + zb.p), 0.5 * (za.T + zb.T), NAN, fabs(zb.p - za.p), prev, pa->orbit.stable,
               pb->orbit.stable);
      st = linearise(&c, zb.y, zb.T, zb.p);
    } else {
      /* period doubling and torus points: a change in the count of real negative / complex multipliers
       * outside the circle with |m| - 1 changing sign */
      int na, ca, nb, cb, located = 0;
      out_counts(&pa->orbit, &na, &ca);
      out_counts(&pb->orbit, &nb, &cb);
      for (int kind = XK_PD; !st && kind <= XK_NS; kind++) {
        double ga_ = NAN, gb_ = NAN, mr = NAN, mi = NAN, br = NAN;
        if (kind == XK_PD ? na == nb : ca == cb)
          continue;
        if (crossing_mult(&pa->orbit, kind, &ga_) < 0 || crossing_mult(&pb->orbit, kind, &gb_) < 0 ||
            (ga_ > 0) == (gb_ > 0))
          continue;
        int fs = refine_mult(&c, &za, ds, zb.p, kind, ga_, gb_, &zf, &mr, &mi, &br);
        double amp = NAN;
        if (!fs) {
          memcpy(c.yT, zf.y, (size_t)n * 8);
          double mn, mx;
          fs = gp_bif_integrate_with(method, ode, c.yT, zf.T, tol, NULL, &mn, &mx, NULL);
          amp = 0.5 * (mx - mn);
        }
        if (!fs) {
          add_ev(b, kind == XK_PD ? "period_doubling" : "torus", zf.p, zf.T, amp, br, prev, pa->orbit.stable,
                 pb->orbit.stable);
          gp_bif_branch_event *e = &b->ev[b->nevents - 1];
          e->mult_re = mr;
          e->mult_im = mi;
          e->angle = atan2(mi, mr);
          located++;
        }
        st = linearise(&c, zb.y, zb.T, zb.p);
      }
      if (!st && !located && pa->orbit.stable >= 0 && pb->orbit.stable >= 0 && pa->orbit.stable != pb->orbit.stable)
        add_ev(b, "stability_change", 0.5 * (za.p + zb.p), 0.5 * (za.T + zb.T), NAN, fabs(zb.p - za.p), prev,
               pa->orbit.stable, pb->orbit.stable);
    }
    if (!(pb->amplitude > 1e-9 * fabs(pb->orbit.L_mean) + 1e-12)) {
      snprintf(b->end, sizeof b->end, "the orbit shrank onto a steady state");
      break;
    }
    zcopy(&za, &zb, n);
    /* chord Newton to a step of 1e-9: 4-5 iterations when the predictor is good */
    if (iters <= 5)
      ds = fmin(dsmax, 1.5 * ds);
    else if (iters > 9)
      ds = fmax(dsmin, 0.5 * ds);
  }
  zfree(&za);
  zfree(&zb);
  zfree(&zf);
  free(c.M);
  free(c.Mw);
  free(c.phip);
  free(c.fy);
  free(c.K);
  free(c.rhs);
  free(c.yT);
  free(c.fT);
  free(c.ya);
  free(c.yb);
  free(c.fref);
  free(c.piv);
  if (st && b->n == 0)
    gp_bif_branch_free(b);
  return st;
}
