/*
 * track.c - continuation of the least-stable eigenvalues along one
 * parameter, with modes matched by eigenvector overlap and the merge and
 * crossing points located by Brent's method (GSL; Brent, Algorithms for
 * Minimization without Derivatives, 1973, Ch. 4).  See gp_spectrum.h.
 */
#include <complex.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"
#include "core/gsl_init.h"
#include "spectrum/count.h"
#include "spectrum/spectrum_impl.h"

void gp_track_opts_defaults(gp_track_opts *o) {
  o->nmodes = 6;
  o->nbasis = 48;
  o->basis = GP_BASIS_COSINE;
  o->xtol = 1e-12;
  o->fixed = 0;
  o->keep_partial = 0;
}

void gp_track_result_free(gp_track_result *r) {
  if (!r)
    return;
  free(r->param), free(r->re), free(r->im), free(r->overlap), free(r->mode_index), free(r->unstable), free(r->pairs);
  free(r->pairs_near);
  r->param = r->re = r->im = r->overlap = NULL;
  r->mode_index = r->unstable = r->pairs = r->pairs_near = NULL;
}

/* Whole-spectrum counts: eigenvalues with re > 0 and complex pairs (im > 0). */
typedef struct counts {
  int unstable, pairs;
} counts;

/* All eigenpairs at one parameter value: m eigenvalues (infinite ones and
 * the exact neutral modes dropped), unit complex vectors vr + i vi (columns
 * of length vlen).  The pencil: vlen = dim.  The exact mode systems
 * (closed = 1): the 2-vectors (a, b) of each mode's 2x2 system, modes
 * 1..mcap/2 stored (two eigenvalues each, n[] their mode), and the counts
 * taken over every mode up to the bound of active_modes.c (cnt). */
typedef struct eigs {
  int closed, vlen, mcap;
  counts cnt;
  int dim, m, nq, N, cosine;
  int *n; /* mode index of each eigenvalue (cosine basis: the dominant q coefficient; else 0) */
  double *re, *im, *vr, *vi;
  gp_spectrum_system *sys;
  double *a, *b, *ar, *ai, *be, *V; /* dggev workspace */
} eigs;

static void eigs_free(eigs *e) {
  gp_spectrum_system_free(e->sys);
  free(e->re), free(e->vr), free(e->a), free(e->ar), free(e->V), free(e->n);
  memset(e, 0, sizeof *e);
}

static int eigs_alloc_closed(eigs *e, int mcap) {
  memset(e, 0, sizeof *e);
  e->closed = 1, e->vlen = 2, e->mcap = e->dim = mcap;
  e->re = malloc(2 * (size_t)mcap * sizeof *e->re);
  e->vr = malloc(4 * (size_t)mcap * sizeof *e->vr);
  e->n = malloc((size_t)mcap * sizeof *e->n);
  if (!e->re || !e->vr || !e->n) {
    eigs_free(e);
    return gp_error(GP_ENOMEM, "track: no memory for %d mode eigenvalues", mcap);
  }
  e->im = e->re + mcap;
  e->vi = e->vr + 2 * (size_t)mcap;
  return GP_OK;
}

static int eigs_alloc(eigs *e, int dim) {
  memset(e, 0, sizeof *e);
  size_t n = (size_t)dim, nn = n * n;
  e->dim = e->vlen = e->mcap = dim;
  e->sys = gp_spectrum_system_alloc(dim);
  e->re = malloc(2 * n * sizeof *e->re);
  e->vr = malloc(2 * nn * sizeof *e->vr);
  e->a = malloc(2 * nn * sizeof *e->a);
  e->ar = malloc(3 * n * sizeof *e->ar);
  e->V = malloc(nn * sizeof *e->V);
  e->n = malloc(n * sizeof *e->n);
  if (!e->sys || !e->re || !e->vr || !e->a || !e->ar || !e->V || !e->n) {
    eigs_free(e);
    return gp_error(GP_ENOMEM, "track: no memory for pencils of dimension %d", dim);
  }
  e->im = e->re + n;
  e->vi = e->vr + nn;
  e->b = e->a + nn;
  e->ai = e->ar + n;
  e->be = e->ar + 2 * n;
  return GP_OK;
}

/* Model at parameter value v. */
static int model_at(const gp_params *p0, int id, double v, gp_model *m) {
  gp_params p = *p0;
  int st = gp_params_set_value(&p, id, v);
  if (!st)
    st = gp_model_from_params(&p, m, 1, 0);
  return st;
}

/* The exact mode systems at v: every mode n = 1.. up to the bound counted, modes 1..mcap/2 stored. */
static int solve_closed(const gp_params *p0, int id, double v, eigs *e) {
  gp_model m;
  int st = model_at(p0, id, v, &m), nmax;
  if (st || (st = gp_spectrum_active_mode_bound(&m, &nmax)))
    return st;
  int ns = e->mcap / 2, k = 0;
  e->cnt.unstable = e->cnt.pairs = 0;
  for (int n = 1; n <= (nmax > ns ? nmax : ns); n++) {
    double J[4], tr, det, re[2], im[2];
    if ((st = gp_spectrum_active_mode_jac(&m, n, J, &tr, &det)) || (st = gp_spectrum_active_mode(&m, n, re, im)))
      return st;
    e->cnt.unstable += (re[0] > 0) + (re[1] > 0);
    e->cnt.pairs += im[0] > 0;
    if (n > ns)
      continue;
    for (int b = 0; b < 2; b++, k++) {
      /* eigenvector of J for mu: (J1, mu - J0) or (mu - J3, J2), the larger */
      double ur = J[1], ui = 0, wr = re[b] - J[0], wi = im[b];
      double u2r = re[b] - J[3], u2i = im[b], w2r = J[2], w2i = 0;
      if (hypot(u2r, u2i) + fabs(w2r) > fabs(ur) + hypot(wr, wi))
        ur = u2r, ui = u2i, wr = w2r, wi = w2i;
      double nrm = sqrt(ur * ur + ui * ui + wr * wr + wi * wi);
      if (!(nrm > 0))
        ur = 1, ui = wr = wi = 0, nrm = 1;
      e->re[k] = re[b], e->im[k] = im[b], e->n[k] = n;
      e->vr[2 * k] = ur / nrm, e->vi[2 * k] = ui / nrm, e->vr[2 * k + 1] = wr / nrm, e->vi[2 * k + 1] = wi / nrm;
    }
  }
  e->m = k;
  return GP_OK;
}

static int solve_at(const gp_params *p0, int id, double v, const gp_track_opts *o, eigs *e) {
  if (e->closed)
    return solve_closed(p0, id, v, e);
  gp_model m;
  int st = model_at(p0, id, v, &m), dim;
  if (st)
    return st;
  if ((st = gp_spectrum_system_dim(&m, o->basis, o->nbasis, &dim)))
    return st;
  if (dim != e->dim)
    return gp_error(GP_EINVAL,
                    "track: the pencil dimension changes along the parameter (%d to %d); vary a "
                    "parameter that keeps the model's kind",
                    e->dim, dim);
  if ((st = gp_spectrum_assemble(&m, o->basis, o->nbasis, e->sys)))
    return st;
  int n = dim;
  size_t nn = (size_t)n * (size_t)n;
  memcpy(e->a, e->sys->A, nn * sizeof *e->a);
  memcpy(e->b, e->sys->B, nn * sizeof *e->b);
  lapack_int info =
      LAPACKE_dggev(LAPACK_COL_MAJOR, 'N', 'V', n, e->a, n, e->b, n, e->ar, e->ai, e->be, NULL, 1, e->V, n);
  if (info != 0)
    return gp_error(GP_ELAPACK, "track: dggev failed at %s = %.17g (info = %d)", gp_param_info_of(id)->name, v,
                    (int)info);
  int k = 0;
  for (int j = 0; j < n; j++) {
    if (!(e->be[j] != 0))
      continue;
    int pair = e->ai[j] != 0 && j + 1 < n;
    for (int c = 0; c < (pair ? 2 : 1); c++) {
      double sg = c ? -1.0 : 1.0;
      e->re[k] = e->ar[j] / e->be[j];
      e->im[k] = pair ? sg * e->ai[j] / e->be[j] : 0.0;
      if (c == 1)
        e->im[k] = -e->im[k - 1];
      double *xr = e->vr + (size_t)k * n, *xi = e->vi + (size_t)k * n, nrm = 0;
      for (int i = 0; i < n; i++) {
        xr[i] = e->V[(size_t)j * n + i];
        xi[i] = pair ? sg * e->V[(size_t)(j + 1) * n + i] : 0.0;
        nrm += xr[i] * xr[i] + xi[i] * xi[i];
      }
      nrm = sqrt(nrm);
      for (int i = 0; i < n; i++)
        xr[i] /= nrm, xi[i] /= nrm;
      k++;
    }
    if (pair)
      j++;
  }
  e->m = k;
  if (e->sys->extra_neutral && k > 0) { /* drop the exact neutral mode (nearest 0) */
    int jm = 0;
    for (int j = 1; j < k; j++)
      if (hypot(e->re[j], e->im[j]) < hypot(e->re[jm], e->im[jm]))
        jm = j;
    e->m = --k;
    e->re[jm] = e->re[k], e->im[jm] = e->im[k];
    memcpy(e->vr + (size_t)jm * n, e->vr + (size_t)k * n, (size_t)n * sizeof *e->vr);
    memcpy(e->vi + (size_t)jm * n, e->vi + (size_t)k * n, (size_t)n * sizeof *e->vi);
  }
  /* Mode index: the dominant cosine of delta u (q coefficient i is cos((i + 1) pi X'/L0)). */
  e->nq = e->sys->nq, e->N = o->nbasis, e->cosine = o->basis == GP_BASIS_COSINE;
  for (int j = 0; j < e->m; j++) {
    int b = 0;
    double best = -1, tail = 0, all = 0;
    for (int i = 0; i < n && e->cosine; i++) {
      double a = hypot(e->vr[(size_t)j * n + i], e->vi[(size_t)j * n + i]);
      int idx = i < e->nq ? i + 1 : i - e->nq + 1; /* q: cos(idx ...); r: the idx-th density function */
      all += a * a;
      if (idx > e->N / 2)
        tail += a * a;
      if (i < e->nq && a > best)
        best = a, b = i + 1;
    }
    /* resolved: less than 1% of the eigenvector's weight in the upper half of the basis (else n = 0) */
    e->n[j] = tail <= 1e-2 * all ? b : 0;
  }
  return GP_OK;
}

/* Whole-spectrum counts among the resolved eigenvalues (pencil: mode index
 * <= N/2; all for the poly family; the exact mode systems: every mode). */
static int resolved_eig(const eigs *e, int k) { return e->closed || !e->cosine || e->n[k] > 0; }
static counts count_of(const eigs *e) {
  if (e->closed)
    return e->cnt;
  counts c = {0, 0};
  for (int k = 0; k < e->m; k++)
    if (resolved_eig(e, k)) {
      c.unstable += e->re[k] > 0;
      c.pairs += e->im[k] > 0;
    }
  return c;
}

/* |v^H w| for unit vectors. */
static double overlap(const double *vr, const double *vi, const double *wr, const double *wi, int n) {
  double sr = 0, si = 0;
  for (int i = 0; i < n; i++) {
    sr += vr[i] * wr[i] + vi[i] * wi[i];
    si += vr[i] * wi[i] - vi[i] * wr[i];
  }
  return hypot(sr, si);
}

/* Root-finding context. */
typedef struct refine {
  const gp_params *p0;
  int id;
  const gp_track_opts *o;
  eigs *e;
  double x0, x1;         /* bracket ends */
  double r0, i0, r1, i1; /* tracked eigenvalue at the ends */
  int type;
  int failed;
  double re, im; /* the eigenvalue at the last evaluation */
} refine;

static double refine_f(double x, void *vp) {
  refine *c = vp;
  if (solve_at(c->p0, c->id, x, c->o, c->e)) {
    c->failed = 1;
    return NAN;
  }
  double t = (x - c->x0) / (c->x1 - c->x0);
  double pr = c->r0 + t * (c->r1 - c->r0), pi = c->i0 + t * (c->i1 - c->i0);
  const eigs *e = c->e;
  int best = 0;
  for (int k = 1; k < e->m; k++)
    if (hypot(e->re[k] - pr, e->im[k] - pi) < hypot(e->re[best] - pr, e->im[best] - pi))
      best = k;
  c->re = e->re[best], c->im = e->im[best];
  if (c->type == GP_TRACK_CROSSING)
    return e->re[best];
  if (e->im[best] != 0)
    return -4 * e->im[best] * e->im[best];
  double dmin = INFINITY;
  for (int k = 0; k < e->m; k++)
    if (k != best && e->im[k] == 0)
      dmin = fmin(dmin, fabs(e->re[k] - e->re[best]));
  return isfinite(dmin) ? dmin * dmin : 1.0;
}

static int locate(refine *c, gsl_root_fsolver *sv, gp_track_event *ev) {
  gsl_function F = {refine_f, c};
  double f0 = refine_f(c->x0, c), f1 = refine_f(c->x1, c);
  if (c->failed)
    return gp_error(GP_ELAPACK, "track: a solve inside the bracket [%.17g, %.17g] failed", c->x0, c->x1);
  if (f0 == 0 || f1 == 0 || (f0 < 0) == (f1 < 0)) {
    /* The prediction picked another eigenvalue at an end: take the end as the point. */
    ev->param = f0 == 0 ? c->x0 : c->x1;
    ev->bracket = f0 == 0 || f1 == 0 ? 0 : fabs(c->x1 - c->x0);
    ev->re = c->re, ev->im = c->im;
    return GP_OK;
  }
  double lo = fmin(c->x0, c->x1), hi = fmax(c->x0, c->x1);
  if (gsl_root_fsolver_set(sv, &F, lo, hi) != GSL_SUCCESS)
    return gp_error(GP_ENOCONV, "track: Brent could not start on [%.17g, %.17g]", lo, hi);
  int status = GSL_CONTINUE;
  for (int it = 0; it < 200 && status == GSL_CONTINUE; it++) {
    if (gsl_root_fsolver_iterate(sv) != GSL_SUCCESS || c->failed)
      break;
    lo = gsl_root_fsolver_x_lower(sv), hi = gsl_root_fsolver_x_upper(sv);
    double scale = fmax(fabs(lo), 1.0);
    status = hi - lo <= c->o->xtol * scale ? GSL_SUCCESS : GSL_CONTINUE;
  }
  if (c->failed)
    return gp_error(GP_ELAPACK, "track: a solve inside the bracket failed");
  if (status != GSL_SUCCESS)
    return gp_error(GP_ENOCONV, "track: Brent did not reach xtol = %g on [%.17g, %.17g]", c->o->xtol, lo, hi);
  ev->param = gsl_root_fsolver_root(sv);
  ev->bracket = hi - lo;
  refine_f(ev->param, c);
  ev->re = c->re, ev->im = c->im;
  return GP_OK;
}

/* The eigenvalue that a change of counts from ca (at x0, eigenpairs e0) to
 * cb (at x1, e1) is due to: the resolved eigenvalue with re > 0 nearest the
 * axis on the unstable side (crossing), or the complex pair with the
 * smallest im on the complex side (merge). */
static int culprit(const eigs *e, int type) {
  int b = -1;
  for (int k = 0; k < e->m; k++) {
    if (!resolved_eig(e, k))
      continue;
    if (type == GP_TRACK_CROSSING && e->re[k] > 0 && e->im[k] >= 0 && (b < 0 || e->re[k] < e->re[b]))
      b = k;
    if (type == GP_TRACK_MERGE && e->im[k] > 0 && (b < 0 || e->im[k] < e->im[b]))
      b = k;
  }
  return b;
}

static int add_event(gp_track_result *r, const gp_track_event *ev, double xtol) {
  for (int q = 0; q < r->nevents; q++)
    if (r->ev[q].type == ev->type && fabs(r->ev[q].param - ev->param) <= 1e4 * xtol * fmax(1, fabs(ev->param)) &&
        (r->method != GP_METHOD_CLOSED_FORM || r->ev[q].mode_index == ev->mode_index))
      return 0; /* the same event (a tracked mode and the count, or the two members of a pair) */
  if (r->nevents < GP_TRACK_EVENTS_MAX)
    r->ev[r->nevents++] = *ev;
  else
    r->events_dropped++;
  return 1;
}

/* Changes of the whole-spectrum counts in (x0, x1]: bisection on "counts
 * differ from those at the left end" to xtol, one change after the other.
 * Each event's eigenvalue (re, im, index) is stored in ev[] (up to 64);
 * *nev their number. */
static int count_events(const gp_params *p, int id, const gp_track_opts *o, eigs *w, double x0, counts c0, double x1,
                        counts c1, gp_track_event *ev, int *nev) {
  *nev = 0;
  int st;
  for (int guard = 0; guard < 64 && (c0.unstable != c1.unstable || c0.pairs != c1.pairs); guard++) {
    double lo = x0, hi = x1;
    counts chi = c1;
    while (fabs(hi - lo) > o->xtol * fmax(1.0, fabs(lo))) {
      double mid = 0.5 * (lo + hi);
      if (mid == lo || mid == hi)
        break;
      if ((st = solve_at(p, id, mid, o, w)))
        return st;
      counts cm = count_of(w);
      if (cm.unstable == c0.unstable && cm.pairs == c0.pairs)
        lo = mid;
      else
        hi = mid, chi = cm;
    }
    for (int type = 0; type < 2; type++) {
      int changed = type == GP_TRACK_CROSSING ? chi.unstable != c0.unstable : chi.pairs != c0.pairs;
      if (!changed)
        continue;
      int up = type == GP_TRACK_CROSSING ? chi.unstable > c0.unstable : chi.pairs > c0.pairs;
      /* the eigenvalue is read on the side where it exists (unstable, or complex) */
      if ((st = solve_at(p, id, up ? hi : lo, o, w)))
        return st;
      int k = culprit(w, type);
      gp_track_event e = {.type = (gp_track_event_type)type,
                          .param = 0.5 * (lo + hi),
                          .bracket = fabs(hi - lo),
                          .re = k >= 0 ? w->re[k] : NAN,
                          .im = k >= 0 ? fabs(w->im[k]) : NAN,
                          .mode = -1,
                          .to_complex = up,
                          .mode_index = k >= 0 ? w->n[k] : 0,
                          .freq = k >= 0 ? fabs(w->im[k]) : NAN,
                          .counted = 1};
      /* A count can also change because an eigenvalue's resolution changes across the bracket; then
       * the culprit is not at the axis and the event is no change of stability (seen near c -> 1 with
       * cosine N = 48: "crossings" with re = 3e-3). */
      double mag = k >= 0 ? fmax(1.0, hypot(w->re[k], w->im[k])) : 1.0;
      e.located = k >= 0 && (type == GP_TRACK_CROSSING ? fabs(w->re[k]) <= 1e-8 * mag : fabs(w->im[k]) <= 1e-4 * mag);
      if (*nev < 64)
        ev[(*nev)++] = e;
    }
    x0 = hi, c0 = chi;
  }
  return GP_OK;
}

/* ---- the exact mode systems (active, rho_bc = rho0, one part) ------------
 * Mode n is unstable exactly where its trace tr_n > 0 (det > 0 always) and
 * complex where tr_n^2/4 - det_n < 0, so every change of the counts is a
 * sign change of one of these closed-form functions of the parameter: each
 * interval of the grid is cut into CLOSED_SUB pieces, every mode up to the
 * largest bound of active_modes.c at their ends is sampled at each cut, and
 * each sign change is located by Brent on that mode's function. */
enum { CLOSED_SUB = 32 };

typedef struct mode_ctx {
  const gp_params *p0;
  int id, n, type, failed;
} mode_ctx;

static double mode_f(double u, void *vp) {
  mode_ctx *c = vp;
  gp_model m;
  double J[4], tr, det;
  if (model_at(c->p0, c->id, u, &m) || gp_spectrum_active_mode_jac(&m, c->n, J, &tr, &det)) {
    c->failed = 1;
    return NAN;
  }
  double h = 0.5 * tr;
  return c->type == GP_TRACK_CROSSING ? tr : h * h - det;
}

/* tr_n and the discriminant h^2 - det (h = tr/2) of modes 1..nm at model m. */
static int closed_signs(const gp_model *m, int nm, double *tr, double *di) {
  for (int n = 1; n <= nm; n++) {
    double J[4], t, det;
    int st = gp_spectrum_active_mode_jac(m, n, J, &t, &det);
    if (st)
      return st;
    tr[n - 1] = t, di[n - 1] = 0.25 * t * t - det;
  }
  return GP_OK;
}

/* Every event of every mode in (x0, x1], appended to *ev (grown as needed). */
static int closed_events(const gp_params *p, int id, const gp_track_opts *o, gsl_root_fsolver *sv, double x0, double x1,
                         gp_track_event **ev, int *nev, int *cap) {
  double u[CLOSED_SUB + 1];
  int nm = 0, st = GP_OK;
  for (int s = 0; s <= CLOSED_SUB; s++) {
    u[s] = s == CLOSED_SUB ? x1 : x0 + (x1 - x0) * s / CLOSED_SUB;
    gp_model m;
    int b;
    if ((st = model_at(p, id, u[s], &m)) || (st = gp_spectrum_active_mode_bound(&m, &b)))
      return st;
    nm = b > nm ? b : nm;
  }
  double *t0 = malloc(4 * (size_t)nm * sizeof *t0);
  if (!t0)
    return gp_error(GP_ENOMEM, "track: no memory for %d modes", nm);
  double *d0 = t0 + nm, *t1 = d0 + nm, *d1 = t1 + nm;
  gp_model m;
  if ((st = model_at(p, id, u[0], &m)) || (st = closed_signs(&m, nm, t0, d0)))
    goto out;
  for (int s = 1; s <= CLOSED_SUB && !st; s++) {
    if ((st = model_at(p, id, u[s], &m)) || (st = closed_signs(&m, nm, t1, d1)))
      break;
    for (int n = 1; n <= nm && !st; n++)
      for (int type = 0; type < 2 && !st; type++) {
        double fa = type == GP_TRACK_CROSSING ? t0[n - 1] : d0[n - 1];
        double fb = type == GP_TRACK_CROSSING ? t1[n - 1] : d1[n - 1];
        int sa = type == GP_TRACK_CROSSING ? fa > 0 : fa < 0, sb = type == GP_TRACK_CROSSING ? fb > 0 : fb < 0;
        if (sa == sb)
          continue;
        mode_ctx c = {p, id, n, type, 0};
        gsl_function F = {mode_f, &c};
        double lo = fmin(u[s - 1], u[s]), hi = fmax(u[s - 1], u[s]), root = fa == 0 ? u[s - 1] : u[s];
        if (fa != 0 && fb != 0) {
          if (gsl_root_fsolver_set(sv, &F, lo, hi) != GSL_SUCCESS) {
            st = gp_error(GP_ENOCONV, "track: Brent could not start on [%.17g, %.17g] (mode %d)", lo, hi, n);
            break;
          }
          int ok = 0;
          for (int it = 0; it < 300 && !ok; it++) {
            if (gsl_root_fsolver_iterate(sv) != GSL_SUCCESS || c.failed)
              break;
            lo = gsl_root_fsolver_x_lower(sv), hi = gsl_root_fsolver_x_upper(sv);
            ok = hi - lo <= o->xtol * fmax(fabs(lo), 1.0);
          }
          if (!ok) {
            st = gp_error(GP_ENOCONV, "track: Brent did not reach xtol = %g for mode %d on [%.17g, %.17g]", o->xtol, n,
                          lo, hi);
            break;
          }
          root = gsl_root_fsolver_root(sv);
        } else
          lo = hi = root;
        gp_model mr;
        double re[2], im[2];
        if ((st = model_at(p, id, root, &mr)) || (st = gp_spectrum_active_mode(&mr, n, re, im)))
          break;
        if (*nev == *cap) {
          int nc = *cap ? 2 * *cap : 64;
          gp_track_event *q = realloc(*ev, (size_t)nc * sizeof *q);
          if (!q) {
            st = gp_error(GP_ENOMEM, "track: no memory for %d events", nc);
            break;
          }
          *ev = q, *cap = nc;
        }
        (*ev)[(*nev)++] = (gp_track_event){.type = (gp_track_event_type)type,
                                           .param = root,
                                           .bracket = hi - lo,
                                           .re = re[0],
                                           .im = fabs(im[0]),
                                           .mode = -1,
                                           .to_complex = sb,
                                           .mode_index = n,
                                           .freq = fabs(im[0]),
                                           .counted = 1,
                                           .located = 1};
      }
    memcpy(t0, t1, 2 * (size_t)nm * sizeof *t0); /* t1, d1 follow t0, d0 */
  }
out:
  free(t0);
  return st;
}

/* ---- the neumann dispersion relation (active, rho_bc = neumann, one part) --
 * count.c: the relation factors into an even and an odd class; every
 * eigenvalue with re >= 0 has |mu| <= R (proven there), and with kappa > 0
 * no real root crosses re = 0, so every change of the unstable count is a
 * complex pair crossing the imaginary axis.  At each value the unstable
 * count of each class is the argument-principle count on [0, R'] x [-R', R']
 * (two rectangles, R' = 1.1 R + 0.01 and 1.37 R' + 0.013, that must agree),
 * and the complex roots near the axis (the strip |re| < w, im > eps) are
 * found by argument-principle bisection and Newton.  Between values, each
 * strip root is continued by Newton (and each new one back); one whose real
 * part changes sign is a crossing, located by Brent on re mu(p) to xtol.
 * The crossings of each class must add up to the change of its count; an
 * interval where they do not (or a root that moves more than w/2, or one
 * continued onto another) is halved, up to NEU_DEPTH times, before "cannot
 * tell". */
enum { NEU_SUB = 4, NEU_DEPTH = 14, NEU_ROOTS = 400 };

typedef struct neu_state {
  double p;
  int N[2], pairs[2], ns[2];
  double Rp[2], w[2], eps[2];
  int ntb[2]; /* the complex roots near the real axis (neu_thin; -1: not yet found) */
  double complex tb[2][NEU_ROOTS];
  double Rc[2], peps[2], pd[2], mstar[2]; /* the pair count's box: [-Rc, Rc] x [peps, Rc], indented by pd about mu* */
  int near[2]; /* the complex pairs in the indentation (neu_near_count, at grid values; -1: unknown or not counted) */
  int near_done[2]; /* 1: neu_near_count ran for this state */
  double complex s[2][NEU_ROOTS];
} neu_state;

/* The work budget of one neu_track run: evaluations of the relation (about 0.4 us each).  Near c -> 1 the
 * number of roots grows like lambda* (about 1e5 unstable at zeta 3.999, kappa 0.1) and the crossings with it;
 * where a grid interval would cost more than the budget, track says it cannot tell instead of running for hours. */
#define NEU_BUDGET 50000000L
static _Thread_local long *neu_work;
/* The complex pairs are followed while that stays affordable: where the merges of an interval cannot be made to
 * add up within NEU_PAIR_DEPTH halvings or 1/25 of the work budget (2e6 evaluations, ~1 s) (near c -> 1: hundreds of real critical
 * points), the pairs stop being followed (reported unknown from there on, with the reason) and the crossings
 * (the unstable count) go on as before. */
enum { NEU_PAIR_DEPTH = 12 };
typedef struct neu_pairs_ctl {
  int off;
  int edge; /* pieces where a complex root crossed the indentation's edge (neu_merges, edge_ok) */
  double at;
  long work;
  char why[320];
} neu_pairs_ctl;
static _Thread_local neu_pairs_ctl neu_pc;

static int neu_rel_at(const gp_params *p0, int id, double v, int cls, gp_neu_rel *rel) {
  gp_model m;
  int st = model_at(p0, id, v, &m);
  if (!st && !(st = gp_neu_rel_of(&m, cls, rel)))
    rel->work = neu_work, rel->budget = NEU_BUDGET;
  return st;
}

static int neu_over_budget(int id, double a, double b) {
  if (!neu_work || *neu_work <= NEU_BUDGET)
    return GP_OK;
  return gp_error(GP_ENOCONV,
                  "track: cannot tell the crossings between %s = %.17g and %.17g within the work budget (%.1e "
                  "evaluations of the dispersion relation): the roots by the imaginary axis are too many there "
                  "(c -> 1); give a path that stays further from c = 1 or a finer grid",
                  gp_param_info_of(id)->name, a, b, (double)NEU_BUDGET);
}

/* The complex pairs of class c: every non-real eigenvalue has |mu| <= Rc (proven, count.c), so the pairs are
 * the roots in the upper half of the box [-Rc', Rc'] x [eps, Rc'] (Rc' = 1.05 Rc + 0.01, eps = 1e-10 Rc'),
 * counted by the argument principle, the bottom edge resolving the log-derivative (strict: two real roots
 * under one piece of it hide a turn of 2 pi).  The real roots accumulate at mu* = -P0/Ge (G = 0), inside the
 * disc (|mu*| = P0/Ge < Rc): at height eps above it the contour's cost grows like 1/eps, so the box is indented
 * by [mu* - d, mu* + d] x [eps, d/4], d = 0.2 |mu*|.  The pairs inside the indentation (the "near" pairs) are
 * counted apart, at the grid values only (neu_near_count): there a pair can wander through the accumulating
 * real roots, splitting and merging again every ~1e-5 of the parameter (zeta 2, kappa 0.525 .. 0.534: about 150
 * such events), so their merges are not followed.  Not counted: pairs with im < eps (within ~1e-20 of a merge in
 * the parameter).  A root crossing an edge of the indentation changes the count with no merge: accepted by
 * neu_merges where the near counts account for it, else track stops following the pairs.  The edges are moved
 * where one cannot be used. */
static int neu_pair_count(const gp_neu_rel *rel0, neu_state *S, int c) {
  gp_neu_rel r1 = *rel0, *rel = &r1;
  r1.strict = 1;
  double Rc = gp_neu_complex_bound(rel), ms = -rel->P0 / rel->Ge;
  S->pairs[c] = 0, S->Rc[c] = S->peps[c] = S->pd[c] = 0, S->mstar[c] = ms, S->ntb[c] = -1, S->near[c] = 0;
  S->near_done[c] = 0;
  if (!(Rc > 0))
    return GP_OK; /* zeta f'(rho0) >= 0: every eigenvalue is real */
  S->near[c] = -1;
  static const double fr[4] = {1.05, 1.13, 1.21, 1.08}, fe[4] = {1e-10, 3.7e-10, 1.3e-9, 2.1e-10},
                      fd[4] = {0.2, 0.17, 0.23, 0.19};
  for (int t = 0; t < 4; t++) {
    double R = fr[t] * Rc + 0.01, eps = fe[t] * R, d = fd[t] * fabs(ms);
    int cnt;
    if (gp_neu_count_upper(rel, R, eps, d, 0.25 * d, &cnt))
      continue;
    S->pairs[c] = cnt, S->Rc[c] = R, S->peps[c] = eps, S->pd[c] = d;
    return GP_OK;
  }
  return 1;
}

/* The near pairs of class c (in the indentation [mu* - d, mu* + d] x [eps, d/4] of neu_pair_count): about mu* a
 * disc of radius r holds only real roots (gp_neu_real_disc, proven in count.c; the largest r = d/2^k, k < 24),
 * so they are the roots in the indentation less a smaller one, [mu* - a, mu* + a] x [eps, a/4] (a < 0.97 r: inside
 * the disc), by the argument principle.  S->near[c] stays -1 where no disc is found or no contour can be used. */
static void neu_near_count(const gp_neu_rel *rel0, neu_state *S, int c) {
  if (S->near_done[c] || !(S->Rc[c] > 0))
    return;
  S->near_done[c] = 1;
  gp_neu_rel r1 = *rel0, *rel = &r1;
  r1.strict = 1;
  double ms = S->mstar[c], d = S->pd[c], eps = S->peps[c], rin = gp_neu_real_radius(rel, d);
  static const double fp[4] = {0.97, 0.85, 0.91, 0.79};
  for (int t = 0; t < 4 && rin > 0; t++) {
    double a = fp[t] * rin;
    double complex poly[8] = {ms - d + I * eps, ms - a + I * eps, ms - a + I * 0.25 * a, ms + a + I * 0.25 * a,
                              ms + a + I * eps, ms + d + I * eps, ms + d + I * 0.25 * d, ms - d + I * 0.25 * d};
    int cnt;
    if (!gp_neu_count_polygon(rel, poly, 8, &cnt)) {
      S->near[c] = cnt;
      return;
    }
  }
}

/* prev (may be NULL): a state nearby whose strip roots, continued by Newton, are tried first (the strip's
 * count decides; argument-principle bisection only where they do not make it up); the complex pairs are
 * counted at every state (neu_pair_count), the near pairs where `pairs` is set (a grid value) */
static int neu_census(const gp_params *p0, int id, double v, neu_state *S, const neu_state *prev, int pairs) {
  S->p = v;
  const char *pn = gp_param_info_of(id)->name;
  for (int c = 0; c < 2; c++) {
    gp_neu_rel rel;
    int st = neu_rel_at(p0, id, v, c, &rel);
    if (st)
      return st;
    double R = gp_neu_bound(&rel);
    /* the unstable count: two rectangles about the bounded region must agree (edges moved where one cannot be
     * used: a sample at the relation's noise floor) */
    static const double fac[4] = {1.1, 1.37, 1.6, 1.23};
    int got = 0, cnt[4], ok = 0;
    for (int f = 0; f < 4 && !ok; f++) {
      double Rp = fac[f] * R + 0.01 * (1 + f);
      if (gp_neu_count(&rel, 0, Rp, -Rp, Rp, &cnt[got]))
        continue;
      if (got == 0)
        S->Rp[c] = Rp;
      for (int g = 0; g < got; g++)
        ok |= cnt[g] == cnt[got];
      got++;
    }
    if (!ok)
      return gp_error(GP_ENOCONV,
                      "track: cannot tell the unstable count at %s = %.17g (%s class): no two rectangles about "
                      "|mu| <= %g gave the same argument-principle count (a root on the imaginary axis there?)",
                      pn, v, c ? "odd" : "even", R);
    S->N[c] = cnt[got - 1];
    double Rp = S->Rp[c];
    /* the complex roots near the axis */
    ok = 0;
    double w = 0.02 * Rp, eps = 1e-6 * Rp;
    if (prev) /* the same strip as the state it continues (one contour along a piece) */
      w = prev->w[c], eps = prev->eps[c];
    for (int t = 0; t < 6 && !ok; t++, w *= 1.13, eps *= 1.7) {
      int cs, nc = 0;
      if (gp_neu_count(&rel, -w, w, eps, Rp, &cs) || cs > NEU_ROOTS)
        continue;
      for (int k = 0; prev && k < prev->ns[c] && nc <= cs; k++) {
        double complex mu;
        if (gp_neu_newton(&rel, prev->s[c][k], 0.5 * w, &mu) ||
            !(fabs(creal(mu)) < w && cimag(mu) > eps && cimag(mu) < Rp))
          continue;
        int dup = 0;
        for (int j = 0; j < nc && !dup; j++)
          dup = cabs(S->s[c][j] - mu) <= 1e-8 * fmax(cabs(mu), 1e-3);
        if (!dup && nc < NEU_ROOTS)
          S->s[c][nc++] = mu;
      }
      if (nc == cs)
        S->ns[c] = nc;
      else {
        /* bisection isolates only the roots the continued ones do not account for */
        double complex tmp[NEU_ROOTS];
        if (gp_neu_roots_known(&rel, -w, w, eps, Rp, cs, S->s[c], nc, tmp, NEU_ROOTS, &S->ns[c]))
          continue;
        memcpy(S->s[c], tmp, (size_t)S->ns[c] * sizeof *tmp);
      }
      S->w[c] = w, S->eps[c] = eps;
      ok = 1;
    }
    if (!ok)
      return gp_error(GP_ENOCONV,
                      "track: cannot tell the roots near the imaginary axis at %s = %.17g (%s class): the "
                      "argument-principle bisection of six strips about re = 0 did not isolate them",
                      pn, v, c ? "odd" : "even");
    if (neu_pc.off) { /* pairs no longer followed */
      S->pairs[c] = 0, S->Rc[c] = S->peps[c] = S->pd[c] = 0, S->mstar[c] = 0, S->ntb[c] = -1, S->near[c] = -1;
      S->near_done[c] = 1;
    } else if ((st = neu_pair_count(&rel, S, c))) {
      if (st == 1)
        st = gp_error(GP_ENOCONV,
                      "track: cannot tell the complex pairs at %s = %.17g (%s class): no contour about the disc "
                      "|mu| <= %g that holds them could be used",
                      pn, v, c ? "odd" : "even", gp_neu_complex_bound(&rel));
      return st;
    } else if (pairs)
      neu_near_count(&rel, S, c);
  }
  return GP_OK;
}

typedef struct neu_ctx {
  const gp_params *p0;
  int id, cls, failed;
  double pa, pb, lastx;
  double complex ma, mb, last;
  int have;
} neu_ctx;

static int neu_follow(const gp_params *p0, int id, int c, double pa, double complex a, double pb, double maxmove,
                      double complex *b);

/* re mu(x) on the branch through (pa, ma) and (pb, mb): followed by substeps from the nearest point of the
 * branch already known (an end or the last evaluation), so that Brent sees one continuous function */
static double neu_re_at(double x, void *vp) {
  neu_ctx *c = vp;
  double xs = c->pa;
  double complex ms = c->ma, mu;
  if (fabs(c->pb - x) < fabs(xs - x))
    xs = c->pb, ms = c->mb;
  if (c->have && fabs(c->lastx - x) < fabs(xs - x))
    xs = c->lastx, ms = c->last;
  double move = 0.5 * cabs(c->mb - c->ma) + 1e-3 * cabs(ms) + 1e-9;
  if (x == xs)
    mu = ms;
  else if (neu_follow(c->p0, c->id, c->cls, xs, ms, x, move, &mu)) {
    c->failed = 1;
    return NAN;
  }
  c->last = mu, c->lastx = x, c->have = 1;
  return creal(mu);
}

/* one crossing of class cls between (pa, ma) and (pb, mb), located by Brent on re mu(p) */
static int neu_locate(const gp_params *p0, int id, int cls, const gp_track_opts *o, gsl_root_fsolver *sv, double pa,
                      double complex ma, double pb, double complex mb, gp_track_event *ev) {
  neu_ctx c = {p0, id, cls, 0, pa, pb, pa, ma, mb, ma, 0};
  gsl_function F = {neu_re_at, &c};
  double lo = fmin(pa, pb), hi = fmax(pa, pb), root;
  int ok = 0;
  if (gsl_root_fsolver_set(sv, &F, lo, hi) == GSL_SUCCESS && !c.failed)
    for (int it = 0; it < 300 && !ok && !c.failed; it++) {
      if (gsl_root_fsolver_iterate(sv) != GSL_SUCCESS)
        break;
      lo = gsl_root_fsolver_x_lower(sv), hi = gsl_root_fsolver_x_upper(sv);
      ok = hi - lo <= o->xtol * fmax(fabs(lo), 1.0);
    }
  if (!ok || c.failed)
    return 1;
  root = gsl_root_fsolver_root(sv);
  neu_re_at(root, &c);
  if (c.failed)
    return 1;
  gp_neu_rel rel;
  int st = neu_rel_at(p0, id, root, cls, &rel);
  if (st)
    return st;
  double mag = fmax(1.0, cabs(c.last));
  *ev = (gp_track_event){.type = GP_TRACK_CROSSING,
                         .param = root,
                         .bracket = hi - lo,
                         .re = creal(c.last),
                         .im = fabs(cimag(c.last)),
                         .mode = -1,
                         .to_complex = creal(mb) > 0,
                         .mode_index = gp_neu_mode_index(&rel, c.last),
                         .freq = fabs(cimag(c.last)),
                         .counted = 1,
                         .located = fabs(creal(c.last)) <= 1e-8 * mag};
  return GP_OK;
}

typedef struct neu_out {
  gp_track_event *ev;
  int n, cap;
  double complex *mub; /* the event's root at the right end of its interval */
  double *pmb;         /* merges: the parameter of mub (a column joins from there, not from the double root) */
  int *cls;
} neu_out;

static int neu_push(neu_out *q, const gp_track_event *e, double complex mub, int cls) {
  if (q->n == q->cap) {
    int nc = q->cap ? 2 * q->cap : 64;
    gp_track_event *a = realloc(q->ev, (size_t)nc * sizeof *a);
    if (a)
      q->ev = a;
    double complex *b = realloc(q->mub, (size_t)nc * sizeof *b);
    if (b)
      q->mub = b;
    int *c = realloc(q->cls, (size_t)nc * sizeof *c);
    if (c)
      q->cls = c;
    double *d = realloc(q->pmb, (size_t)nc * sizeof *d);
    if (d)
      q->pmb = d;
    if (!a || !b || !c || !d)
      return gp_error(GP_ENOMEM, "track: no memory for %d events", nc);
    q->cap = nc;
  }
  q->ev[q->n] = *e, q->mub[q->n] = mub, q->cls[q->n] = cls, q->pmb[q->n] = NAN, q->n++;
  return GP_OK;
}

static int in_strip(double complex z, const neu_state *S, int c) {
  return fabs(creal(z)) < S->w[c] && cimag(z) > S->eps[c] && cimag(z) < S->Rp[c];
}

/* Root a at A continued to b at B (class c): where re changes sign, the crossing located, appended to q and
 * counted in *net (+1 a loss of stability); `named` is the root a failure names. */
static int neu_cross(const gp_params *p0, int id, const gp_track_opts *o, gsl_root_fsolver *sv, const neu_state *A,
                     const neu_state *B, int c, double complex a, double complex b, double complex named, neu_out *q,
                     int *net, char *why, size_t nwhy) {
  if ((creal(a) > 0) == (creal(b) > 0))
    return GP_OK;
  gp_track_event e;
  int st = neu_locate(p0, id, c, o, sv, A->p, a, B->p, b, &e);
  if (st) {
    if (st == 1)
      snprintf(why, nwhy, "Brent on re mu did not converge for the root %.10g%+.10gi", creal(named), cimag(named));
    return st;
  }
  /* the column that joins holds the located root continued to B (b itself may lie on another branch: the
   * 0.4..2.3 path's n = 15 column read 3.5e-3+0.4535i at zeta 2.3, the root continued is 0.0211+0.4397i) */
  double complex mb = NAN;
  if (neu_follow(p0, id, c, e.param, e.re + I * copysign(e.im, cimag(b)), B->p, 0.5 * fmin(A->w[c], B->w[c]), &mb))
    mb = NAN;
  if ((st = neu_push(q, &e, mb, c)))
    return st;
  *net += creal(b) > 0 ? 1 : -1;
  return GP_OK;
}

/* Root a of class c at parameter pa continued to pb: Newton at substeps of the parameter with a secant
 * predictor, each substep halved (to 1/1024 of the interval) where Newton does not converge within maxmove of
 * the prediction or misses the secant prediction (near c -> 1 the roots by the real axis lie ~1e-4 apart, and a single Newton step over a piece
 * left the basin; the whole interval was then halved, each half with a new census). */
static int neu_follow(const gp_params *p0, int id, int c, double pa, double complex a, double pb, double maxmove,
                      double complex *b) {
  if (pa == pb) {
    *b = a;
    return GP_OK;
  }
  double x = pa, h = (pb - pa) / 64, hmin = fabs(pb - pa) / 65536;
  double complex mu = a, v = 0;
  int first = 1;
  for (int it = 0; it < 8192; it++) {
    if (fabs(h) > fabs(pb - x))
      h = pb - x;
    gp_neu_rel rel;
    double complex guess = mu + v * h, z;
    int st = neu_rel_at(p0, id, x + h, c, &rel);
    if (st)
      return st;
    /* accepted where the secant prediction is good to a fifth of the step's move (a jump onto another root
     * misses it by the whole move): a step of the whole piece with no prediction landed on other roots */
    if (!gp_neu_newton(&rel, guess, maxmove, &z) &&
        (first || cabs(z - guess) <= 0.2 * cabs(z - mu) + 1e-12 * fmax(cabs(z), 1e-3))) {
      first = 0;
      v = (z - mu) / h, mu = z, x += h;
      if (x == pb) {
        *b = mu;
        return GP_OK;
      }
      h *= 2;
    } else if (fabs(h *= 0.25) < hmin)
      return 1;
  }
  return 1;
}

/* The crossings between states A and B (class c) appended to q; 1: the interval must be halved (or, at the
 * depth limit, *why says why it cannot tell). */
static int neu_interval(const gp_params *p0, int id, const gp_track_opts *o, gsl_root_fsolver *sv, const neu_state *A,
                        const neu_state *B, int c, neu_out *q, char *why, size_t nwhy) {
  gp_neu_rel ra, rb;
  int st, n0 = q->n, net = 0;
  if ((st = neu_rel_at(p0, id, A->p, c, &ra)) || (st = neu_rel_at(p0, id, B->p, c, &rb)))
    return st;
  double step = 0.5 * fmin(A->w[c], B->w[c]);
  char matched[NEU_ROOTS];
  memset(matched, 0, sizeof matched);
  for (int k = 0; k < A->ns[c]; k++) {
    double complex a = A->s[c][k], b;
    if ((st = neu_follow(p0, id, c, A->p, a, B->p, step, &b)) > 1)
      return st;
    if (st) {
      /* a root away from the axis that does not continue (a pair about to split into two real roots at the
       * strip's bottom edge, zeta 3.8347 at kappa 0.1: -0.0134 + 2.3e-4 i) cannot cross in this piece unless it
       * moves by more than its distance to the axis; the count check below decides */
      if (fabs(creal(a)) > 0.25 * A->w[c])
        continue;
      snprintf(why, nwhy, "the root %.10g%+.10gi did not continue by Newton within %.3g", creal(a), cimag(a), step);
      return 1;
    }
    int j = -1;
    for (int m = 0; m < B->ns[c]; m++)
      if (cabs(B->s[c][m] - b) <= 1e-8 * fmax(cabs(b), 1e-3))
        j = m;
    /* a root that stays on one side, away from the axis at both ends, has no crossing to give; where it went
     * among the roots by the real axis (a pair splitting there, ~1e-4 apart near c -> 1) the backward loop and
     * the count check below see */
    int far = (creal(a) > 0) == (creal(b) > 0) && fabs(creal(a)) > 0.25 * A->w[c] && fabs(creal(b)) > 0.25 * B->w[c];
    if (far && j < 0)
      continue;
    if (in_strip(b, B, c) && j < 0) {
      snprintf(why, nwhy, "the root %.10g%+.10gi continued onto no root of the next strip", creal(a), cimag(a));
      return 1;
    }
    if (j >= 0) {
      if (matched[j]++ && !far) {
        snprintf(why, nwhy, "two roots continued onto one (%.10g%+.10gi)", creal(b), cimag(b));
        return 1;
      }
    }
    if ((st = neu_cross(p0, id, o, sv, A, B, c, a, b, a, q, &net, why, nwhy)))
      return st;
  }
  for (int m = 0; m < B->ns[c]; m++) {
    if (matched[m])
      continue;
    double complex b = B->s[c][m], a;
    if ((st = neu_follow(p0, id, c, B->p, b, A->p, step, &a)) > 1)
      return st;
    if (st) {
      if (fabs(creal(b)) > 0.25 * B->w[c]) /* as above */
        continue;
      snprintf(why, nwhy, "the root %.10g%+.10gi did not continue back by Newton within %.3g", creal(b), cimag(b),
               step);
      return 1;
    }
    if ((creal(a) > 0) == (creal(b) > 0) && fabs(creal(a)) > 0.25 * A->w[c] && fabs(creal(b)) > 0.25 * B->w[c])
      continue; /* as above: no crossing from this root */
    if (in_strip(a, A, c)) {
      snprintf(why, nwhy, "the root %.10g%+.10gi continues back into the strip but no root there reached it", creal(b),
               cimag(b));
      return 1;
    }
    if ((st = neu_cross(p0, id, o, sv, A, B, c, a, b, b, q, &net, why, nwhy)))
      return st;
  }
  if (2 * net != B->N[c] - A->N[c]) {
    snprintf(why, nwhy,
             "the %s class's unstable count goes %d -> %d but the crossings found near the axis add up to %+d (a "
             "pair crossing with frequency below %.1e, or faster than the strip is wide)",
             c ? "odd" : "even", A->N[c], B->N[c], 2 * net, A->eps[c]);
    q->n = n0;
    return 1;
  }
  return GP_OK;
}

/* ---- merges: two real roots of a class meeting and leaving as a complex pair, or a pair splitting.  D of a
 * class is real on the real axis; where two real roots are about to meet (or a pair has just left them) D has
 * a critical point x_c between them, and q = D(x_c)/D''(x_c) is a smooth function of the parameter: q < 0 two
 * real roots x_c +- sqrt(-2 q), q > 0 a pair x_c +- i sqrt(2 q) (to leading order), q = 0 the double root.  So
 * a merge is a sign change of q(p) along the path, located by Brent to xtol, and every change of a class's
 * pair count must be made up by them (else the interval is halved, then "cannot tell"). */

/* D/exp(sc) at real x (D is real there) */
static double neu_dre(const gp_neu_rel *rel, double x, double sc) {
  int bad = 0;
  return creal(cexp(gp_neu_logd(rel, x, &bad) - sc));
}

/* the critical point of D on the real axis by Newton on D' = 0 (central differences) from x0, within maxmove;
 * q = D/D'' there.  GP_OK or 1. */
static int neu_crit(const gp_neu_rel *rel, double x0, double maxmove, double *xc, double *q) {
  double x = x0, last = INFINITY;
  for (int it = 0; it < 60; it++) {
    double h = 1e-6 * fmax(fabs(x), 1e-2);
    int bad = 0;
    double l0 = creal(gp_neu_logd(rel, x - h, &bad)), l1 = creal(gp_neu_logd(rel, x + h, &bad));
    double sc = isfinite(l0) && (!isfinite(l1) || l0 > l1) ? l0 : l1;
    if (!isfinite(sc))
      return 1;
    double dm = neu_dre(rel, x - h, sc), d0 = neu_dre(rel, x, sc), dp = neu_dre(rel, x + h, sc);
    double d1 = (dp - dm) / (2 * h), d2 = (dp - 2 * d0 + dm) / (h * h);
    if (!(isfinite(d1) && isfinite(d2) && d2 != 0))
      return 1;
    double dx = d1 / d2;
    if (fabs(dx) > 0.5 * maxmove)
      dx = copysign(0.5 * maxmove, dx);
    x -= dx;
    if (fabs(x - x0) > maxmove)
      return 1;
    double rel_ = fabs(dx) / fmax(fabs(x), 1e-2);
    /* converged, or stalled at the differences' rounding (D' = 0 to ~1e-7 relative where the relation's terms
     * cancel most: q's error is then of order dx^2 / 2, below 1e-14 |x|^2) */
    if (rel_ <= 1e-13 || (rel_ >= 0.5 * last && last < 1e-6) || (it == 59 && rel_ < 1e-6)) {
      *xc = x;
      *q = neu_dre(rel, x, sc) / d2;
      return isfinite(*q) ? GP_OK : 1;
    }
    last = rel_;
  }
  return 1;
}

/* the critical point continued from (pa, xa) to pb by substeps with a secant predictor (as neu_follow) */
typedef struct neu_brk {
  double p0, x0, p1, x1; /* a substep over which q changes sign: (p0, x0) -> (p1, x1) */
  int pos0;              /* q > 0 at p0 */
} neu_brk;

/* the critical point continued from (pa, xa) to pb by substeps (at most 1/hcap of the interval) with a secant
 * predictor (as neu_follow); with brk, the substeps over which q changes sign are recorded (at most nbmax) */
static int neu_crit_follow(const gp_params *p0, int id, int c, double pa, double xa, double pb, double maxmove,
                           double *xb, double *qb, int hcap, neu_brk *brk, int *nbrk, int nbmax) {
  double x = pa, hmax = fabs(pb - pa) / hcap, h = (pb - pa) / hcap, hmin = fabs(pb - pa) / 65536, xc = xa, v = 0;
  double q = NAN, qprev = NAN;
  int first = 1;
  if (nbrk)
    *nbrk = 0;
  if (fabs(pb - pa) <= 1e-14 * fmax(fabs(pa), 1.0)) { /* (substeps below rounding would not move) */
    gp_neu_rel rel;
    int st = neu_rel_at(p0, id, pb, c, &rel);
    if (st)
      return st;
    if (neu_crit(&rel, xa, maxmove, xb, qb))
      return 1;
    return GP_OK;
  }
  for (int it = 0; it < 4096; it++) {
    if (fabs(h) > fabs(pb - x))
      h = pb - x;
    gp_neu_rel rel;
    double guess = xc + v * h, z;
    int st = neu_rel_at(p0, id, x + h, c, &rel);
    if (st)
      return st;
    if (first && isnan(qprev)) { /* q at the start */
      gp_neu_rel ra;
      double xs;
      if ((st = neu_rel_at(p0, id, pa, c, &ra)))
        return st;
      if (neu_crit(&ra, xa, maxmove, &xs, &qprev))
        return 1;
    }
    /* accepted where the secant prediction holds to a fifth of the move, or to the critical point's own
     * rounding (1e-9..1e-8 relative where the relation's terms cancel: D' from differences of D; q's error
     * is second order in it) */
    if (!neu_crit(&rel, guess, maxmove, &z, &q) &&
        (first || fabs(z - guess) <= 0.2 * fabs(z - xc) + 1e-7 * fmax(fabs(z), 1e-2))) {
      first = 0;
      if (brk && (q > 0) != (qprev > 0)) {
        if (*nbrk >= nbmax)
          return 1;
        brk[(*nbrk)++] = (neu_brk){x, xc, x + h, z, qprev > 0};
      }
      v = (z - xc) / h, xc = z, x += h, qprev = q;
      if (x == pb) {
        *xb = xc, *qb = q;
        return GP_OK;
      }
      h = fabs(2 * h) > hmax ? copysign(hmax, h) : 2 * h;
    } else if (fabs(h *= 0.25) < hmin)
      return 1;
  }
  return 1;
}

typedef struct neu_mctx {
  const gp_params *p0;
  int id, cls, failed;
  double pa, xa, pb, xb, lastp, lastx, move, lastq;
  int have;
} neu_mctx;

static double neu_q_at(double x, void *vp) {
  neu_mctx *c = vp;
  double ps = c->pa, xs = c->xa, xc, q;
  if (fabs(c->pb - x) < fabs(ps - x))
    ps = c->pb, xs = c->xb;
  if (c->have && fabs(c->lastp - x) < fabs(ps - x))
    ps = c->lastp, xs = c->lastx;
  if (neu_crit_follow(c->p0, c->id, c->cls, ps, xs, x, c->move, &xc, &q, 16, NULL, NULL, 0)) {
    c->failed = 1;
    return NAN;
  }
  c->lastp = x, c->lastx = xc, c->lastq = q, c->have = 1;
  return q;
}

/* the merges of class c between A and B appended to q; 1: the interval must be halved (*why says why) */
/* The critical points of D (class c) on the real axis at S (cached in S: x in the real part, q in the imaginary
 * part) with |q| < Qmax = (0.3 Rc')^2/2 (two real roots closer than 0.6 Rc', or a pair with im < 0.3 Rc'):
 * sign changes of the differences of D on a grid over [-Rc', mu* - d] and [mu* + d, Rc'] (spacing Rc'/512, finer
 * where the oscillating factors turn fast: towards mu*), each refined by Newton on D'. */
static double Qmax_of(const neu_state *S, int c) { return 0.045 * S->Rc[c] * S->Rc[c]; }

static int neu_scan(const gp_neu_rel *rel, neu_state *S, int c) {
  if (S->ntb[c] >= 0)
    return GP_OK;
  double R = S->Rc[c], ms = S->mstar[c], d = S->pd[c], h0 = R / 512, Qmax = Qmax_of(S, c);
  double xs[2][2] = {{-R, ms - d}, {ms + d, R}};
  int tot = 0;
  for (int b = 0; b < 2; b++) {
    int bad = 0, sprev = 0;
    double lp = NAN, sp = 0, x = xs[b][0], xprev = x;
    for (int it = 0; it < 200000 && x <= xs[b][1]; it++) {
      double complex l = gp_neu_logd(rel, x, &bad);
      double lr = creal(l), sg = cos(cimag(l)) >= 0 ? 1 : -1;
      /* the step: at most Rc'/512 and a twentieth of the local spacing of the oscillating factors' zeros */
      double h = fmin(h0, 0.15 / fmax(gp_neu_phase_rate(rel, x), 1e-300));
      if (!isfinite(lr)) { /* D = 0 exactly at a grid point: no difference to take there */
        sprev = 0, lp = NAN;
      } else {
        if (isfinite(lp)) {
          double m = fmax(lr, lp), dd = sg * exp(lr - m) - sp * exp(lp - m);
          int sd = dd > 0 ? 1 : dd < 0 ? -1 : 0;
          if (sprev && sd && sd != sprev) { /* D' changes sign near xprev */
            double xc, q;
            if (!neu_crit(rel, xprev, 2 * (x - xprev), &xc, &q) && fabs(q) < Qmax) {
              int dup = 0;
              for (int k = 0; k < tot && !dup; k++)
                dup = fabs(creal(S->tb[c][k]) - xc) <= 1e-9 * fmax(fabs(xc), 1e-2);
              if (!dup) {
                if (tot >= NEU_ROOTS)
                  return 1;
                S->tb[c][tot++] = xc + I * q;
              }
            }
          }
          if (sd)
            sprev = sd;
        }
        lp = lr, sp = sg;
      }
      if (x == xs[b][1])
        break;
      xprev = x, x = fmin(x + h, xs[b][1]);
    }
  }
  S->ntb[c] = tot;
  return GP_OK;
}

static int neu_merges(const gp_params *p0, int id, const gp_track_opts *o, gsl_root_fsolver *sv, neu_state *A,
                      neu_state *B, int c, int edge_ok, neu_out *q, char *why, size_t nwhy) {
  int dP = B->pairs[c] - A->pairs[c];
  if (!(A->Rc[c] > 0) && !(B->Rc[c] > 0))
    return GP_OK; /* every eigenvalue real at both ends (zeta f'(rho0) >= 0): dP = 0, nothing to follow */
  if (!(A->Rc[c] > 0 && B->Rc[c] > 0)) {
    if (dP == 0)
      return GP_OK;
    snprintf(why, nwhy, "zeta f'(rho0) changes sign between %.17g and %.17g (every eigenvalue real on one side)", A->p,
             B->p);
    return 1;
  }
  int n0 = q->n, net = 0, st;
  neu_state *side[2] = {A, B};
  for (int sd = 0; sd < 2; sd++) {
    neu_state *S = side[sd], *O = side[1 - sd];
    gp_neu_rel rel;
    if ((st = neu_rel_at(p0, id, S->p, c, &rel)))
      return st;
    if (neu_scan(&rel, S, c)) {
      snprintf(why, nwhy, "more than %d critical points of the %s class's relation on the real axis at %.17g",
               NEU_ROOTS, c ? "odd" : "even", S->p);
      q->n = n0;
      return 3;
    }
    for (int k = 0; k < S->ntb[c]; k++) {
      double xs = creal(S->tb[c][k]), qs = cimag(S->tb[c][k]), xo, qo;
      double move = 0.5 * S->Rc[c] / 512 + 2 * sqrt(fabs(qs));
      neu_brk br[8];
      int nb = 0;
      if ((st = neu_crit_follow(p0, id, c, S->p, xs, O->p, move, &xo, &qo, 16, br, &nb, 8)) > 1)
        return st;
      if (st)
        continue; /* a critical point that does not continue (an inflection: no merge there) */
      for (int j = 0; j < nb; j++) {
        /* q changes sign over this substep: Brent */
        neu_mctx mc = {p0, id, c, 0, br[j].p0, br[j].x0, br[j].p1, br[j].x1, br[j].p0, br[j].x0, move, NAN, 0};
        gsl_function F = {neu_q_at, &mc};
        double lo = fmin(br[j].p0, br[j].p1), hi = fmax(br[j].p0, br[j].p1);
        int ok = 0;
        if (gsl_root_fsolver_set(sv, &F, lo, hi) == GSL_SUCCESS && !mc.failed)
          for (int it = 0; it < 300 && !ok && !mc.failed; it++) {
            if (gsl_root_fsolver_iterate(sv) != GSL_SUCCESS)
              break;
            lo = gsl_root_fsolver_x_lower(sv), hi = gsl_root_fsolver_x_upper(sv);
            ok = hi - lo <= o->xtol * fmax(fabs(lo), 1.0);
          }
        double root = gsl_root_fsolver_root(sv);
        if (ok && !mc.failed)
          neu_q_at(root, &mc);
        /* q also changes sign through a pole, where D'' = 0 (a maximum and a minimum of D meeting): no merge there
         * (Brent closes on the pole, or the critical point does not continue); the count check decides */
        if (!ok || mc.failed || !(fabs(mc.lastq) <= 1e-6 * Qmax_of(A, c)))
          continue;
        int dup = 0;
        for (int e = n0; e < q->n && !dup; e++)
          dup = q->cls[e] == c && q->ev[e].type == GP_TRACK_MERGE &&
                fabs(q->ev[e].param - root) <= 1e3 * o->xtol * fmax(fabs(root), 1.0) &&
                fabs(q->ev[e].re - mc.lastx) <= 1e-6 * fmax(fabs(mc.lastx), 1e-3);
        if (dup)
          continue;
        gp_neu_rel rr;
        if ((st = neu_rel_at(p0, id, root, c, &rr)))
          return st;
        /* q > 0 (a pair) after the event along the path (A -> B): two real roots met */
        int to_complex = S == A ? !br[j].pos0 : br[j].pos0;
        gp_track_event e = {.type = GP_TRACK_MERGE,
                            .param = root,
                            .bracket = hi - lo,
                            .re = mc.lastx,
                            .im = 0,
                            .mode = -1,
                            .to_complex = to_complex,
                            .mode_index = gp_neu_mode_index(&rr, mc.lastx),
                            .freq = 0,
                            .counted = 1,
                            .located = 1};
        /* the root that joins the tracked columns, at B: the pair or one of the two real roots */
        double complex mb = NAN;
        double xb, qb;
        gp_neu_rel rb;
        if ((st = neu_rel_at(p0, id, B->p, c, &rb)))
          return st;
        if (!neu_crit_follow(p0, id, c, root, mc.lastx, B->p, move, &xb, &qb, 16, NULL, NULL, 0)) {
          double hs = sqrt(2 * fabs(qb));
          if (qb > 0 && !gp_neu_newton(&rb, xb + I * hs, 0.5 * hs + 1e-12, &mb))
            mb = creal(mb) + I * fabs(cimag(mb));
          else if (!(qb > 0) && !gp_neu_newton(&rb, xb + hs, 0.5 * hs + 1e-12, &mb))
            mb = creal(mb);
          else
            mb = NAN;
        }
        if ((st = neu_push(q, &e, mb, c)))
          return st;
        q->pmb[q->n - 1] = B->p;
        net += to_complex ? 1 : -1;
      }
    }
  }
  if (net != dP && edge_ok) {
    /* A complex root crossing the indentation's edge moves a pair between `pairs` and the near pairs with no
     * merge: accepted (the merges found kept) where the near counts at both ends make the change of the total
     * equal to the merges found.  Only on a piece already halved NEU_PAIR_DEPTH times, so that a missed merge
     * outside would have to coincide with an opposite one inside within it. */
    gp_neu_rel ra, rb;
    if ((st = neu_rel_at(p0, id, A->p, c, &ra)) || (st = neu_rel_at(p0, id, B->p, c, &rb)))
      return st;
    neu_near_count(&ra, A, c);
    neu_near_count(&rb, B, c);
    if (A->near[c] >= 0 && B->near[c] >= 0 && dP + B->near[c] - A->near[c] == net) {
      neu_pc.edge++;
      return GP_OK;
    }
  }
  if (net != dP) {
    snprintf(why, nwhy,
             "the %s class's complex pairs go %d -> %d but the merges found add up to %+d (a pair leaving the real "
             "axis faster than the critical points were followed, or a complex root crossing the edge of the "
             "indentation about mu* = %.6g)",
             c ? "odd" : "even", A->pairs[c], B->pairs[c], net, A->mstar[c]);
    q->n = n0;
    return 1;
  }
  return GP_OK;
}

/* (A, B] by NEU_SUB pieces, each halved while neu_interval asks (to NEU_DEPTH) */
static int neu_span(const gp_params *p0, int id, const gp_track_opts *o, gsl_root_fsolver *sv, neu_state *A,
                    neu_state *B, int depth, neu_out *q, neu_state *scratch) {
  char why[300] = "";
  int n0 = q->n, st = GP_OK;
  for (int c = 0; c < 2 && !st; c++)
    st = neu_interval(p0, id, o, sv, A, B, c, q, why, sizeof why);
  int n1 = q->n;
  if (!st && !neu_pc.off) {
    long w0 = neu_work ? *neu_work : 0;
    for (int c = 0; c < 2 && !st; c++)
      st = neu_merges(p0, id, o, sv, A, B, c, depth >= NEU_PAIR_DEPTH, q, why, sizeof why);
    neu_pc.work += (neu_work ? *neu_work : 0) - w0;
    if (st == 3 || (st == 1 && (depth >= NEU_PAIR_DEPTH || neu_pc.work > NEU_BUDGET / 25))) {
      neu_pc.off = 1, neu_pc.at = A->p, q->n = n1, st = GP_OK;
      snprintf(neu_pc.why, sizeof neu_pc.why, "%s (between %.17g and %.17g)", why, A->p, B->p);
    }
  }
  if (st != 1)
    return st;
  q->n = n0;
  if (depth >= NEU_DEPTH)
    return gp_error(GP_ENOCONV,
                    "track: cannot tell the crossings between %s = %.17g and %.17g: %s, down to intervals of %.3g",
                    gp_param_info_of(id)->name, A->p, B->p, why, fabs(B->p - A->p));
  if ((st = neu_over_budget(id, A->p, B->p)))
    return st;
  neu_state *M = scratch;
  if ((st = neu_census(p0, id, 0.5 * (A->p + B->p), M, A, 0)))
    return st;
  if ((st = neu_span(p0, id, o, sv, A, M, depth + 1, q, scratch + 1)))
    return st;
  return neu_span(p0, id, o, sv, M, B, depth + 1, q, scratch + 1);
}

static int cmp_event(const void *a, const void *b) {
  double x = ((const gp_track_event *)a)->param, y = ((const gp_track_event *)b)->param;
  return x < y ? -1 : x > y;
}

static int neu_track(const gp_params *p, int id, const double *values, int n, const gp_track_opts *o,
                     gp_track_result *r) {
  int K = o->nmodes, KC = K + 32, st = GP_OK, Kc = 0;
  long work = 0;
  double nb0 = values[0], nb1 = values[0]; /* the interval the budget is spent on */
  size_t nk = (size_t)n * KC;
  neu_state *S = malloc((NEU_DEPTH + 4) * sizeof *S); /* [0]: left end, [1]: right end, [2]: piece, then scratch */
  double complex *col = malloc((size_t)KC * sizeof *col);
  int *ccls = malloc((size_t)KC * sizeof *ccls), *alive = malloc((size_t)KC * sizeof *alive);
  neu_out q = {0};
  gsl_root_fsolver *sv = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  r->param = malloc((size_t)n * sizeof *r->param);
  r->re = malloc(nk * sizeof *r->re);
  r->im = malloc(nk * sizeof *r->im);
  r->overlap = malloc(nk * sizeof *r->overlap);
  r->mode_index = malloc(nk * sizeof *r->mode_index);
  r->unstable = malloc((size_t)n * sizeof *r->unstable);
  r->pairs = malloc((size_t)n * sizeof *r->pairs);
  r->pairs_near = malloc((size_t)n * sizeof *r->pairs_near);
  if (!S || !col || !ccls || !alive || !sv || !r->param || !r->re || !r->im || !r->overlap || !r->mode_index ||
      !r->unstable || !r->pairs || !r->pairs_near) {
    st = gp_error(GP_ENOMEM, "track: no memory for %d steps", n);
    goto out;
  }
  for (size_t k = 0; k < nk; k++)
    r->re[k] = r->im[k] = r->overlap[k] = NAN, r->mode_index[k] = 0;
  r->method = GP_METHOD_DISPERSION;
  gp_gsl_init();
  neu_work = &work;
  memset(&neu_pc, 0, sizeof neu_pc);
  r->pairs_stop = NAN;
  for (int i = 0; i < n && !st; i++) {
    neu_state *B = &S[1];
    work = 0, neu_pc.work = 0; /* the budget is per grid interval */
    nb0 = values[i > 0 ? i - 1 : 0], nb1 = values[i];
    if (i == 0 && (st = neu_census(p, id, values[i], B, NULL, 1)))
      break;
    if (i == 0) { /* the K strip roots with the largest real parts (of both classes) */
      int used[2][NEU_ROOTS];
      memset(used, 0, sizeof used);
      for (Kc = 0; Kc < K; Kc++) {
        int bc = -1, bk = -1;
        for (int c = 0; c < 2; c++)
          for (int k = 0; k < B->ns[c]; k++)
            if (!used[c][k] && (bc < 0 || creal(B->s[c][k]) > creal(B->s[bc][bk])))
              bc = c, bk = k;
        if (bc < 0)
          break;
        used[bc][bk] = 1, col[Kc] = B->s[bc][bk], ccls[Kc] = bc, alive[Kc] = 1;
      }
    } else {
      /* pieces of (values[i-1], values[i]]; the columns continued piece by piece */
      for (int s = 1; s <= NEU_SUB && !st; s++) {
        neu_state *P = &S[2];
        double v = s == NEU_SUB ? values[i] : values[i - 1] + (values[i] - values[i - 1]) * s / NEU_SUB;
        if ((st = neu_census(p, id, v, P, &S[0], s == NEU_SUB)))
          break;
        if (s == NEU_SUB)
          *B = *P;
        int n0 = q.n;
        if ((st = neu_span(p, id, o, sv, &S[0], P, 0, &q, &S[3])) ||
            (st = neu_over_budget(id, values[i - 1], values[i])))
          break;
        for (int j = 0; j < Kc; j++) { /* continued by substeps (one Newton over the piece jumped roots) */
          double complex mu;
          if (alive[j] && neu_follow(p, id, ccls[j], S[0].p, col[j], v, P->w[ccls[j]], &mu))
            alive[j] = 0;
          else if (alive[j])
            col[j] = mu;
        }
        for (int e = n0; e < q.n; e++) /* a crossing's root joins the tracked columns */
          if (Kc < KC && !isnan(creal(q.mub[e]))) {
            /* followed from the event to the piece's end v (an event of a halved piece has mub at the half's end) */
            const gp_track_event *x = &q.ev[e];
            double complex mv;
            if (x->type == GP_TRACK_MERGE
                    ? neu_follow(p, id, q.cls[e], q.pmb[e], q.mub[e], v, P->w[q.cls[e]], &mv)
                    : neu_follow(p, id, q.cls[e], x->param, x->re + I * copysign(x->im, cimag(q.mub[e])), v,
                                 P->w[q.cls[e]], &mv))
              continue;
            q.ev[e].mode = Kc;
            col[Kc] = mv, ccls[Kc] = q.cls[e], alive[Kc] = 1;
            Kc++;
          }
        S[0] = *P;
      }
      if (st)
        break;
    }
    S[0] = *B;
    r->param[i] = values[i];
    r->unstable[i] = B->N[0] + B->N[1];
    r->pairs[i] = neu_pc.off ? -1 : B->pairs[0] + B->pairs[1];
    r->pairs_min_im = fmax(r->pairs_min_im, fmax(B->peps[0], B->peps[1]));
    r->pairs_near[i] = B->near[0] < 0 || B->near[1] < 0 ? -1 : B->near[0] + B->near[1];
    for (int j = 0; j < Kc; j++) {
      gp_neu_rel rel;
      size_t a = (size_t)i * KC + j;
      if (!alive[j] || neu_rel_at(p, id, values[i], ccls[j], &rel))
        continue;
      r->re[a] = creal(col[j]), r->im[a] = cimag(col[j]), r->overlap[a] = 1;
      r->mode_index[a] = gp_neu_mode_index(&rel, col[j]);
    }
    r->nsteps = i + 1;
  }
  if (st && work > NEU_BUDGET) /* a count or a continuation that stopped at the budget: say so */
    st = neu_over_budget(id, nb0, nb1);
  /* keep_partial: the path up to the last grid value reached, its events only (those of the interval that
   * failed, found in its finished pieces, lie past it and are dropped) */
  int keep = st == GP_ENOCONV && o->keep_partial && r->nsteps >= 2 && r->nsteps < n;
  if (keep) {
    snprintf(r->partial_why, sizeof r->partial_why, "%s", gp_last_error());
    r->partial = 1, r->partial_status = st, r->partial_stop = values[r->nsteps];
  }
  if (!st || keep) {
    /* the columns compacted to stride Kc; events in parameter order */
    if (Kc == 0)
      Kc = 1;
    for (int i = 0; i < r->nsteps; i++)
      for (int j = 0; j < Kc; j++) {
        size_t a = (size_t)i * Kc + j, b = (size_t)i * KC + j;
        r->re[a] = r->re[b], r->im[a] = r->im[b], r->overlap[a] = r->overlap[b], r->mode_index[a] = r->mode_index[b];
      }
    r->K = Kc;
    int desc = values[1] < values[0];
    qsort(q.ev, (size_t)q.n, sizeof *q.ev, cmp_event);
    double last = values[r->nsteps - 1];
    for (int e = 0; e < q.n; e++) {
      const gp_track_event *x = &q.ev[desc ? q.n - 1 - e : e];
      if (keep && (desc ? x->param < last : x->param > last))
        continue;
      if (r->nevents < GP_TRACK_EVENTS_MAX)
        r->ev[r->nevents++] = *x;
      else
        r->events_dropped++;
    }
    if (keep)
      st = GP_OK;
  }
out:
  r->pairs_edge = neu_pc.edge;
  if (neu_pc.off) {
    r->pairs_stop = neu_pc.at;
    snprintf(r->pairs_why, sizeof r->pairs_why, "%s", neu_pc.why);
  }
  neu_work = NULL;
  if (st)
    gp_track_result_free(r);
  free(S), free(col), free(ccls), free(alive), free(q.ev), free(q.mub), free(q.cls), free(q.pmb);
  gsl_root_fsolver_free(sv);
  return st;
}

int gp_spectrum_track(const gp_params *p, int id, const double *values, int n, const gp_track_opts *o,
                      gp_track_result *r) {
  memset(r, 0, sizeof *r);
  int K = o->nmodes, st;
  if (id < 0 || id >= GP_NPARAMS)
    return gp_error(GP_EINVAL, "track: unknown parameter (known: %s)", gp_param_names());
  const char *pname = gp_param_info_of(id)->name;
  if (n < 2)
    return gp_error(GP_EINVAL, "track: --vary %s needs COUNT >= 2 values (got %d)", pname, n);
  if (K < 1 || K > GP_SPECTRUM_MODES_MAX)
    return gp_error(GP_EINVAL, "track: --modes K = %d must be an integer from 1 to %d", K, GP_SPECTRUM_MODES_MAX);
  if (!(o->xtol > 0 && o->xtol < 1e-2))
    return gp_error(GP_EINVAL, "track: xtol = %g must be in (0, 0.01)", o->xtol);
  for (int i = 1; i < n; i++)
    if ((values[i] - values[i - 1]) * (values[1] - values[0]) <= 0)
      return gp_error(GP_EINVAL, "track: the values of %s must be strictly monotone", pname);
  gp_model m;
  if ((st = model_at(p, id, values[0], &m)))
    return st;
  /* rho_bc = neumann: the dispersion relation's counts over the whole right half-plane (count.c) */
  int neu = !o->fixed;
  for (int i = 0; i < n && neu; i++) {
    gp_model mi;
    gp_neu_rel rel;
    neu = !model_at(p, id, values[i], &mi) && !gp_neu_rel_of(&mi, 0, &rel);
  }
  if (neu)
    return neu_track(p, id, values, n, o, r);
  int dim, closed = !o->fixed && m.drive == GP_DRIVE_ACTIVE && m.nparts == 1 && m.rho_bc == GP_RHO_BC_RHO0;
  int nbmax = 0;
  if (closed) {
    /* the exact mode systems: store the modes up to 5/4 of the largest bound on the grid (plus 16), so
     * that a tracked mode stays stored between grid values; the counts and events take every mode */
    for (int i = 0; i < n; i++) {
      int b;
      if ((st = model_at(p, id, values[i], &m)) || (st = gp_spectrum_active_mode_bound(&m, &b)))
        return st;
      nbmax = b > nbmax ? b : nbmax;
    }
    dim = 2 * (nbmax + nbmax / 4 + 16);
    if (dim < 2 * K + 2)
      dim = 2 * K + 2;
  } else if ((st = gp_spectrum_system_dim(&m, o->basis, o->nbasis, &dim)))
    return st;
  int band = 0;
  if (!closed && m.drive == GP_DRIVE_ACTIVE && m.nparts == 1)
    for (int i = 0; i < n; i++) { /* the rho0 mode systems as a predictor of the modes the counts need */
      gp_model mb;
      int b;
      if (!model_at(p, id, values[i], &mb)) {
        mb.rho_bc = GP_RHO_BC_RHO0;
        if (!gp_spectrum_active_mode_bound(&mb, &b) && b > band)
          band = b;
      }
    }
  if (!closed && dim > 4000)
    return gp_error(GP_EINVAL,
                    "track: --basis N = %d gives dimension %d; the tracker solves densely, so keep the "
                    "dimension at most 4000",
                    o->nbasis, dim);
  if (K > dim - 1)
    return gp_error(GP_EINVAL, "track: %d modes asked for but the pencil has dimension %d; raise --basis", K, dim);
  int KC = K + 32 < dim ? K + 32 : dim; /* column capacity: the K asked for plus modes added by events */
  eigs e;
  if ((st = closed ? eigs_alloc_closed(&e, dim) : eigs_alloc(&e, dim)))
    return st;
  int vl = e.vlen; /* vector length: dim (pencil) or 2 (mode systems) */
  gp_track_event *cev_all = NULL;
  int ncev = 0, ccap = 0;
  size_t nk = (size_t)n * (size_t)KC;
  r->param = malloc((size_t)n * sizeof *r->param);
  r->re = malloc(nk * sizeof *r->re);
  r->im = malloc(nk * sizeof *r->im);
  r->overlap = malloc(nk * sizeof *r->overlap);
  r->mode_index = malloc(nk * sizeof *r->mode_index);
  r->unstable = malloc((size_t)n * sizeof *r->unstable);
  r->pairs = malloc((size_t)n * sizeof *r->pairs);
  double *pv = malloc(2 * (size_t)KC * vl * sizeof *pv); /* previous vectors: re then im */
  double *score = malloc((size_t)KC * dim * sizeof *score);
  int *used = malloc((size_t)dim * sizeof *used), *pick = malloc((size_t)KC * sizeof *pick);
  gsl_root_fsolver *sv = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  eigs e2;
  memset(&e2, 0, sizeof e2);
  if (!r->param || !r->re || !r->im || !r->overlap || !r->mode_index || !r->unstable || !r->pairs || !pv || !score ||
      !used || !pick || !sv || (closed ? eigs_alloc_closed(&e2, dim) : eigs_alloc(&e2, dim))) {
    st = gp_error(GP_ENOMEM, "track: no memory for %d steps of %d modes", n, K);
    goto out;
  }
  for (size_t q = 0; q < nk; q++)
    r->re[q] = r->im[q] = r->overlap[q] = NAN, r->mode_index[q] = 0;
  int Kc = K; /* columns in use */
  r->method = closed ? GP_METHOD_CLOSED_FORM : GP_METHOD_GALERKIN;
  r->modes_counted = nbmax;
  r->band_reach = band, r->basis_reach = closed ? 0 : o->nbasis / 2;
  gp_gsl_init(); /* GSL's aborting handler off, once (core/gsl_init.c) */
  for (int i = 0; i < n && !st; i++) {
    if ((st = solve_at(p, id, values[i], o, &e)))
      break;
    r->param[i] = values[i];
    counts ci = count_of(&e);
    r->unstable[i] = ci.unstable, r->pairs[i] = ci.pairs;
    double *re = r->re + (size_t)i * KC, *im = r->im + (size_t)i * KC, *ov = r->overlap + (size_t)i * KC;
    int *mi = r->mode_index + (size_t)i * KC;
    if (e.m < K) {
      st = gp_error(GP_EINVAL, "track: only %d finite eigenvalues at %s = %.17g, fewer than K = %d", e.m, pname,
                    values[i], K);
      break;
    }
    if (i == 0) {
      /* K least stable (re descending, im descending) by selection. */
      for (int k = 0; k < e.m; k++)
        used[k] = 0;
      for (int j = 0; j < K; j++) {
        int b = -1;
        for (int k = 0; k < e.m; k++)
          if (!used[k] && (b < 0 || e.re[k] > e.re[b] || (e.re[k] == e.re[b] && e.im[k] > e.im[b])))
            b = k;
        used[b] = 1, pick[j] = b, ov[j] = 1;
      }
    } else {
      /* Greedy assignment by overlap; a tie between conjugates goes to the
       * one whose imaginary part keeps its sign. */
      for (int j = 0; j < Kc; j++)
        for (int k = 0; k < e.m; k++) {
          double prev_im = r->im[(size_t)(i - 1) * KC + j];
          double sgn = (e.im[k] > 0) == (prev_im > 0) ? 1e-9 : 0;
          /* the mode systems are uncoupled: a mode keeps its n */
          int other = closed && r->mode_index[(size_t)(i - 1) * KC + j] != e.n[k];
          score[(size_t)j * dim + k] = other ? 0
                                             : overlap(pv + (size_t)j * vl, pv + (size_t)(KC + j) * vl,
                                                       e.vr + (size_t)k * vl, e.vi + (size_t)k * vl, vl) +
                                                   sgn;
        }
      for (int k = 0; k < e.m; k++)
        used[k] = 0;
      for (int j = 0; j < Kc; j++)
        pick[j] = -1;
      for (int step = 0; step < Kc && step < e.m; step++) {
        int bj = -1, bk = -1;
        for (int j = 0; j < Kc; j++)
          if (pick[j] < 0)
            for (int k = 0; k < e.m; k++)
              if (!used[k] && (bj < 0 || score[(size_t)j * dim + k] > score[(size_t)bj * dim + bk]))
                bj = j, bk = k;
        pick[bj] = bk, used[bk] = 1, ov[bj] = fmin(1.0, score[(size_t)bj * dim + bk]);
      }
    }
    /* Whole-spectrum counts changed since the previous step: locate, report, and track the mode. */
    if (i > 0 && closed) {
      /* every mode's events in (values[i-1], values[i]]; they must add up to the change of the counts */
      ncev = 0;
      if ((st = closed_events(p, id, o, sv, values[i - 1], values[i], &cev_all, &ncev, &ccap)))
        break;
      int du = 0, dp = 0;
      for (int q = 0; q < ncev; q++)
        if (cev_all[q].type == GP_TRACK_CROSSING)
          du += cev_all[q].to_complex ? 2 : -2;
        else
          dp += cev_all[q].to_complex ? 1 : -1;
      if (du != ci.unstable - r->unstable[i - 1] || dp != ci.pairs - r->pairs[i - 1]) {
        st = gp_error(GP_ENOCONV,
                      "track: cannot tell: between %s = %.17g and %.17g the counts change by %+d unstable, %+d pairs, "
                      "but the mode-by-mode scan (%d cuts) found events adding up to %+d, %+d (two events of one "
                      "mode closer than a cut); give more grid points",
                      pname, values[i - 1], values[i], ci.unstable - r->unstable[i - 1], ci.pairs - r->pairs[i - 1],
                      CLOSED_SUB, du, dp);
        break;
      }
      for (int q = 0; q < ncev; q++) {
        int col = -1;
        gp_track_event *ev = &cev_all[q];
        for (int j = 0; j < Kc && col < 0; j++)
          if (pick[j] >= 0 && e.n[pick[j]] == ev->mode_index)
            col = j;
        int k = 2 * (ev->mode_index - 1); /* stored in mode order: mode n is at 2 (n - 1), 2 (n - 1) + 1 */
        if (col < 0 && Kc < KC && k + 1 < e.m && !used[k]) {
          col = Kc++;
          pick[col] = k, used[k] = 1, ov[col] = 1;
        }
        ev->mode = col;
        add_event(r, ev, o->xtol);
      }
    }
    if (i > 0 && !closed && (ci.unstable != r->unstable[i - 1] || ci.pairs != r->pairs[i - 1])) {
      gp_track_event cev[64];
      int nce = 0;
      counts cp = {r->unstable[i - 1], r->pairs[i - 1]};
      if ((st = count_events(p, id, o, &e2, values[i - 1], cp, values[i], ci, cev, &nce)))
        break;
      for (int q = 0; q < nce; q++) {
        /* the tracked column holding the culprit at step i, or a new one */
        int col = -1, kbest = -1;
        double dbest = INFINITY;
        for (int k = 0; k < e.m; k++) {
          double d =
              fmin(hypot(e.re[k] - cev[q].re, e.im[k] - cev[q].im), hypot(e.re[k] - cev[q].re, e.im[k] + cev[q].im));
          if (isfinite(cev[q].re) && d < dbest)
            dbest = d, kbest = k;
        }
        for (int j = 0; j < Kc && kbest >= 0; j++) {
          int k = pick[j];
          if (k >= 0 && e.re[k] == e.re[kbest] && fabs(e.im[k]) == fabs(e.im[kbest]))
            col = j;
        }
        if (col < 0 && kbest >= 0 && Kc < KC && !used[kbest]) {
          col = Kc++;
          pick[col] = kbest, used[kbest] = 1, ov[col] = 1;
        }
        cev[q].mode = col;
        add_event(r, &cev[q], o->xtol);
      }
    }
    for (int j = 0; j < Kc; j++) {
      int k = pick[j];
      if (k < 0)
        continue;
      re[j] = e.re[k], im[j] = e.im[k], mi[j] = e.n[k];
      memcpy(pv + (size_t)j * vl, e.vr + (size_t)k * vl, (size_t)vl * sizeof *pv);
      memcpy(pv + (size_t)(KC + j) * vl, e.vi + (size_t)k * vl, (size_t)vl * sizeof *pv);
    }
    r->nsteps = i + 1;
    if (i == 0 || closed)
      continue; /* the mode systems' events all came from the scan above */
    /* Events of the tracked modes in (values[i-1], values[i]). */
    const double *re0 = r->re + (size_t)(i - 1) * KC, *im0 = r->im + (size_t)(i - 1) * KC;
    for (int j = 0; j < Kc && !st; j++)
      for (int type = 0; type < 2 && !st; type++) {
        if (isnan(re0[j]))
          continue; /* a column that joined at this step */
        int hit = type == GP_TRACK_MERGE ? (im0[j] == 0) != (im[j] == 0) : (re0[j] < 0) != (re[j] < 0);
        if (!hit)
          continue;
        refine c = {p, id, o, &e2, values[i - 1], values[i], re0[j], im0[j], re[j], im[j], type, 0, 0, 0};
        gp_track_event ev = {.type = (gp_track_event_type)type,
                             .mode = j,
                             .to_complex = type == GP_TRACK_MERGE ? im0[j] == 0 : re0[j] < 0,
                             .mode_index = mi[j],
                             .counted = 0};
        if ((st = locate(&c, sv, &ev)))
          break;
        ev.freq = fabs(ev.im);
        double mag = fmax(1.0, hypot(ev.re, ev.im));
        ev.located = type == GP_TRACK_CROSSING ? fabs(ev.re) <= 1e-8 * mag : fabs(ev.im) <= 1e-4 * mag;
        add_event(r, &ev, o->xtol);
      }
  }
  if (!st) { /* compact the columns to stride Kc */
    for (int i = 0; i < r->nsteps; i++)
      for (int j = 0; j < Kc; j++) {
        size_t a = (size_t)i * Kc + j, b = (size_t)i * KC + j;
        r->re[a] = r->re[b], r->im[a] = r->im[b], r->overlap[a] = r->overlap[b], r->mode_index[a] = r->mode_index[b];
      }
    r->K = Kc;
    /* events in parameter order */
    for (int a = 1; a < r->nevents; a++)
      for (int b = a; b > 0 && (r->ev[b].param - r->ev[b - 1].param) * (values[1] - values[0]) < 0; b--) {
        gp_track_event t = r->ev[b];
        r->ev[b] = r->ev[b - 1], r->ev[b - 1] = t;
      }
  }
out:
  if (st)
    gp_track_result_free(r);
  free(pv), free(score), free(used), free(pick), free(cev_all);
  gsl_root_fsolver_free(sv);
  eigs_free(&e);
  eigs_free(&e2);
  return st;
}
