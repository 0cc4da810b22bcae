/*
 * track.c - continuation of the least-stable eigenvalues along one
 * parameter, with modes matched by eigenvector overlap and the merge and
 * crossing points located by Brent's method (GSL; Brent, Algorithms for
 * Minimization without Derivatives, 1973, Ch. 4).  See gp_spectrum.h.
 */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/gsl_init.h"
#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"
#include "spectrum/spectrum_impl.h"

void gp_track_opts_defaults(gp_track_opts *o) {
  o->nmodes = 6;
  o->nbasis = 48;
  o->basis = GP_BASIS_COSINE;
  o->xtol = 1e-12;
}

void gp_track_result_free(gp_track_result *r) {
  if (!r)
    return;
  free(r->param), free(r->re), free(r->im), free(r->overlap);
  r->param = r->re = r->im = r->overlap = NULL;
}

/* All eigenpairs of the pencil at one parameter value: m eigenvalues
 * (infinite ones and the exact neutral modes dropped), unit complex vectors
 * vr + i vi (columns of length dim). */
typedef struct eigs {
  int dim, m;
  double *re, *im, *vr, *vi;
  gp_spectrum_system *sys;
  double *a, *b, *ar, *ai, *be, *V; /* dggev workspace */
} eigs;

static void eigs_free(eigs *e) {
  gp_spectrum_system_free(e->sys);
  free(e->re), free(e->vr), free(e->a), free(e->ar), free(e->V);
  memset(e, 0, sizeof *e);
}

static int eigs_alloc(eigs *e, int dim) {
  memset(e, 0, sizeof *e);
  size_t n = (size_t)dim, nn = n * n;
  e->dim = dim;
  e->sys = gp_spectrum_system_alloc(dim);
  e->re = malloc(2 * n * sizeof *e->re);
  e->vr = malloc(2 * nn * sizeof *e->vr);
  e->a = malloc(2 * nn * sizeof *e->a);
  e->ar = malloc(3 * n * sizeof *e->ar);
  e->V = malloc(nn * sizeof *e->V);
  if (!e->sys || !e->re || !e->vr || !e->a || !e->ar || !e->V) {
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

static int solve_at(const gp_params *p0, int id, double v, const gp_track_opts *o, eigs *e) {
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
  return GP_OK;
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
  int dim;
  if ((st = gp_spectrum_system_dim(&m, o->basis, o->nbasis, &dim)))
    return st;
  if (dim > 4000)
    return gp_error(GP_EINVAL,
                    "track: --basis N = %d gives dimension %d; the tracker solves densely, so keep the "
                    "dimension at most 4000",
                    o->nbasis, dim);
  if (K > dim - 1)
    return gp_error(GP_EINVAL, "track: %d modes asked for but the pencil has dimension %d; raise --basis", K, dim);
  eigs e;
  if ((st = eigs_alloc(&e, dim)))
    return st;
  size_t nk = (size_t)n * (size_t)K;
  r->param = malloc((size_t)n * sizeof *r->param);
  r->re = malloc(nk * sizeof *r->re);
  r->im = malloc(nk * sizeof *r->im);
  r->overlap = malloc(nk * sizeof *r->overlap);
  double *pv = malloc(2 * (size_t)K * dim * sizeof *pv); /* previous vectors: re then im */
  double *score = malloc((size_t)K * dim * sizeof *score);
  int *used = malloc((size_t)dim * sizeof *used), *done = malloc((size_t)K * sizeof *done);
  gp_gsl_init(); /* GSL's aborting handler off, once (core/gsl_init.c) */
  gsl_root_fsolver *sv = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  eigs e2;
  memset(&e2, 0, sizeof e2);
  if (!r->param || !r->re || !r->im || !r->overlap || !pv || !score || !used || !done || !sv || eigs_alloc(&e2, dim)) {
    st = gp_error(GP_ENOMEM, "track: no memory for %d steps of %d modes", n, K);
    goto out;
  }
  r->K = K;
  for (int i = 0; i < n && !st; i++) {
    if ((st = solve_at(p, id, values[i], o, &e)))
      break;
    r->param[i] = values[i];
    double *re = r->re + (size_t)i * K, *im = r->im + (size_t)i * K, *ov = r->overlap + (size_t)i * K;
    if (e.m < K) {
      st = gp_error(GP_EINVAL, "track: only %d finite eigenvalues at %s = %.17g, fewer than K = %d", e.m, pname,
                    values[i], K);
      break;
    }
    int *pick = done; /* reuse: index chosen per tracked mode */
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
      for (int j = 0; j < K; j++)
        for (int k = 0; k < e.m; k++) {
          double prev_im = r->im[(size_t)(i - 1) * K + j];
          double sgn = (e.im[k] > 0) == (prev_im > 0) ? 1e-9 : 0;
          score[(size_t)j * dim + k] = overlap(pv + (size_t)j * dim, pv + (size_t)(K + j) * dim, e.vr + (size_t)k * dim,
                                               e.vi + (size_t)k * dim, dim) +
                                       sgn;
        }
      for (int k = 0; k < e.m; k++)
        used[k] = 0;
      for (int j = 0; j < K; j++)
        pick[j] = -1;
      for (int step = 0; step < K; step++) {
        int bj = -1, bk = -1;
        for (int j = 0; j < K; j++)
          if (pick[j] < 0)
            for (int k = 0; k < e.m; k++)
              if (!used[k] && (bj < 0 || score[(size_t)j * dim + k] > score[(size_t)bj * dim + bk]))
                bj = j, bk = k;
        pick[bj] = bk, used[bk] = 1, ov[bj] = fmin(1.0, score[(size_t)bj * dim + bk]);
      }
    }
    for (int j = 0; j < K; j++) {
      int k = pick[j];
      re[j] = e.re[k], im[j] = e.im[k];
      memcpy(pv + (size_t)j * dim, e.vr + (size_t)k * dim, (size_t)dim * sizeof *pv);
      memcpy(pv + (size_t)(K + j) * dim, e.vi + (size_t)k * dim, (size_t)dim * sizeof *pv);
    }
    r->nsteps = i + 1;
    if (i == 0)
      continue;
    /* Events in (values[i-1], values[i]). */
    const double *re0 = r->re + (size_t)(i - 1) * K, *im0 = r->im + (size_t)(i - 1) * K;
    for (int j = 0; j < K && !st; j++)
      for (int type = 0; type < 2 && !st; type++) {
        int hit = type == GP_TRACK_MERGE ? (im0[j] == 0) != (im[j] == 0) : (re0[j] < 0) != (re[j] < 0);
        if (!hit)
          continue;
        refine c = {p, id, o, &e2, values[i - 1], values[i], re0[j], im0[j], re[j], im[j], type, 0, 0, 0};
        gp_track_event ev = {
            (gp_track_event_type)type, 0, 0, 0, 0, j, type == GP_TRACK_MERGE ? im0[j] == 0 : re0[j] < 0};
        if ((st = locate(&c, sv, &ev)))
          break;
        int dup = 0; /* the conjugate of a tracked pair gives the same event */
        for (int q = 0; q < r->nevents; q++)
          if (r->ev[q].type == ev.type && fabs(r->ev[q].param - ev.param) <= 1e3 * o->xtol * fmax(1, fabs(ev.param)) &&
              fabs(r->ev[q].re - ev.re) <= 1e-8 * fmax(1e-300, fabs(ev.re)) + 1e-14)
            dup = 1;
        if (!dup && r->nevents < GP_TRACK_EVENTS_MAX)
          r->ev[r->nevents++] = ev;
      }
  }
out:
  if (st)
    gp_track_result_free(r);
  free(pv), free(score), free(used), free(done);
  gsl_root_fsolver_free(sv);
  eigs_free(&e);
  eigs_free(&e2);
  return st;
}
