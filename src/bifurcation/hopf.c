/*
 * hopf.c - Jacobians and eigenvalues of a gp_bif_ode, Hopf points located in a
 * parameter, and the first Lyapunov coefficient by Kuznetsov's formula
 * (Elements of Applied Bifurcation Theory, 3rd ed., Sec. 10.2, eq. 10.52).
 */
#include <complex.h>
#include <float.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include "bifurcation/bif_impl.h"
#include "growphase/gp_bifurcation.h"
#include "growphase/gp_status.h"

int gp_bif_jacobian(const gp_bif_ode *ode, const double *y, double *J) {
  int n = ode->n;
  double *Id = calloc((size_t)n * n, sizeof *Id);
  if (!Id)
    return gp_error(GP_ENOMEM, "bifurcation: no memory for a %d x %d Jacobian", n, n);
  for (int i = 0; i < n; i++)
    Id[i + (size_t)i * n] = 1;
  int st = ode->rhs(ode->ctx, y, NULL, n, Id, J);
  free(Id);
  return st;
}

/* eigen-decomposition of J: eigenvalues sorted largest real part first
 * (order[] maps sorted -> LAPACK index); vectors if VL/VR not NULL */
typedef struct eigsys {
  int n;
  double *wr, *wi, *VL, *VR, *A;
} eigsys;

static void eigsys_free(eigsys *e) {
  free(e->wr);
  free(e->wi);
  free(e->VL);
  free(e->VR);
  free(e->A);
  memset(e, 0, sizeof *e);
}

static int eigsys_compute(const gp_bif_ode *ode, const double *y, int vectors, eigsys *e) {
  int n = ode->n;
  memset(e, 0, sizeof *e);
  e->n = n;
  e->wr = malloc((size_t)n * sizeof(double));
  e->wi = malloc((size_t)n * sizeof(double));
  e->A = malloc((size_t)n * n * sizeof(double));
  if (vectors) {
    e->VL = malloc((size_t)n * n * sizeof(double));
    e->VR = malloc((size_t)n * n * sizeof(double));
  }
  if (!e->wr || !e->wi || !e->A || (vectors && (!e->VL || !e->VR))) {
    eigsys_free(e);
    return gp_error(GP_ENOMEM, "bifurcation: no memory for the eigenproblem (n = %d)", n);
  }
  int st = gp_bif_jacobian(ode, y, e->A);
  if (st) {
    eigsys_free(e);
    return st;
  }
  double *Acopy = malloc((size_t)n * n * sizeof(double));
  if (!Acopy) {
    eigsys_free(e);
    return gp_error(GP_ENOMEM, "bifurcation: no memory");
  }
  memcpy(Acopy, e->A, (size_t)n * n * sizeof(double));
  lapack_int info = LAPACKE_dgeev(LAPACK_COL_MAJOR, vectors ? 'V' : 'N', vectors ? 'V' : 'N', n, Acopy, n, e->wr, e->wi,
                                  e->VL, n, e->VR, n);
  free(Acopy);
  if (info != 0) {
    eigsys_free(e);
    return gp_error(GP_ELAPACK, "bifurcation: dgeev failed (info %d)", (int)info);
  }
  return GP_OK;
}

/* index of the eigenvalue with the largest real part (of a pair, the one with im > 0) */
static int eigsys_critical(const eigsys *e) {
  int best = 0;
  for (int i = 1; i < e->n; i++)
    if (e->wr[i] > e->wr[best] || (e->wr[i] == e->wr[best] && e->wi[i] > e->wi[best]))
      best = i;
  return best;
}

static int cmp_eig(const void *a, const void *b) {
  const double *x = a, *y = b;
  if (x[0] != y[0])
    return x[0] < y[0] ? 1 : -1;
  return x[1] < y[1] ? 1 : (x[1] > y[1] ? -1 : 0);
}

int gp_bif_steady_eigs(const gp_bif_ode *ode, double *re, double *im) {
  int n = ode->n;
  double *y = malloc((size_t)n * sizeof *y), *pr = malloc((size_t)2 * n * sizeof *pr);
  if (!y || !pr) {
    free(y);
    free(pr);
    return gp_error(GP_ENOMEM, "bifurcation: no memory");
  }
  eigsys e;
  int st = ode->steady(ode->ctx, y);
  GP_TRY(st, eigsys_compute(ode, y, 0, &e));
  if (!st) {
    for (int i = 0; i < n; i++) {
      pr[2 * i] = e.wr[i];
      pr[2 * i + 1] = e.wi[i];
    }
    qsort(pr, (size_t)n, 2 * sizeof(double), cmp_eig);
    for (int i = 0; i < n; i++) {
      re[i] = pr[2 * i];
      im[i] = pr[2 * i + 1];
    }
    eigsys_free(&e);
  }
  free(y);
  free(pr);
  return st;
}

int bif_abscissa(const gp_bif_ode *ode, double par, double *a, double *omega) {
  int st = ode->set_param(ode->ctx, par);
  if (st)
    return st;
  int n = ode->n;
  double *y = malloc((size_t)n * sizeof *y);
  if (!y)
    return gp_error(GP_ENOMEM, "bifurcation: no memory");
  eigsys e;
  st = ode->steady(ode->ctx, y);
  GP_TRY(st, eigsys_compute(ode, y, 0, &e));
  if (!st) {
    int c = eigsys_critical(&e);
    *a = e.wr[c];
    if (omega)
      *omega = fabs(e.wi[c]);
    eigsys_free(&e);
  }
  free(y);
  return st;
}

typedef struct brent_ctx {
  const gp_bif_ode *ode;
  int st;
} brent_ctx;

static double brent_fn(double par, void *vp) {
  brent_ctx *b = vp;
  double a = 0;
  if (b->st)
    return 0;
  b->st = bif_abscissa(b->ode, par, &a, NULL);
  return a;
}

int bif_brent(const gp_bif_ode *ode, double lo, double hi, double flo, double fhi, double xtol, double *root,
              double *bracket) {
  if (!(flo * fhi <= 0))
    return gp_error(GP_ENOCONV, "bifurcation: no sign change of the spectral abscissa on [%g, %g]", lo, hi);
  if (flo == 0) {
    *root = lo;
    *bracket = 0;
    return GP_OK;
  }
  if (fhi == 0) {
    *root = hi;
    *bracket = 0;
    return GP_OK;
  }
  brent_ctx bc = {ode, GP_OK};
  gsl_function F = {brent_fn, &bc};
  gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (!s)
    return gp_error(GP_ENOMEM, "bifurcation: no memory for Brent");
  gsl_error_handler_t *old = gsl_set_error_handler_off();
  int gst = gsl_root_fsolver_set(s, &F, fmin(lo, hi), fmax(lo, hi));
  int it = 0, st = GP_OK;
  double x_lo = fmin(lo, hi), x_hi = fmax(lo, hi);
  while (gst == GSL_SUCCESS && it++ < 200) {
    gst = gsl_root_fsolver_iterate(s);
    if (bc.st)
      break;
    x_lo = gsl_root_fsolver_x_lower(s);
    x_hi = gsl_root_fsolver_x_upper(s);
    if (x_hi - x_lo <= xtol)
      break;
  }
  *root = gsl_root_fsolver_root(s);
  *bracket = x_hi - x_lo;
  gsl_root_fsolver_free(s);
  gsl_set_error_handler(old);
  if (bc.st)
    return bc.st;
  if (gst != GSL_SUCCESS || !(*bracket <= xtol))
    st = gp_error(GP_ENOCONV, "bifurcation: Brent stopped with bracket %g > xtol %g", *bracket, xtol);
  return st;
}

void gp_bif_hopf_clear(gp_bif_hopf *h) {
  free(h->qre);
  free(h->qim);
  h->qre = h->qim = NULL;
}

/* directional second derivatives of F by central differences of J v */
typedef struct dctx {
  const gp_bif_ode *ode;
  const double *y;
  int n;
  double scale; /* 1 + |y|_inf */
  double hB, hC;
  double *yp, *V, *JV1, *JV2, *JV0;
} dctx;

static double norm_inf(const double *u, int n) {
  double m = 0;
  for (int i = 0; i < n; i++)
    m = fmax(m, fabs(u[i]));
  return m;
}

/* The Jacobian-vector products J(y + h u) v_k into JV1 and J(y - h u) v_k into JV2, k = 0..1, with
 * h = step (1 + |y|) / |u| (both inf-norms); *h = 0 (and nothing evaluated) when u = 0. */
static int jv_pair(dctx *d, const double *u, const double *v2, double step, double *h) {
  int n = d->n;
  double nu = norm_inf(u, n);
  *h = 0;
  if (nu == 0)
    return GP_OK;
  *h = step * d->scale / nu;
  for (int i = 0; i < n; i++)
    d->yp[i] = d->y[i] + *h * u[i];
  int st = d->ode->rhs(d->ode->ctx, d->yp, NULL, 2, v2, d->JV1);
  for (int i = 0; i < n; i++)
    d->yp[i] = d->y[i] - *h * u[i];
  GP_TRY(st, d->ode->rhs(d->ode->ctx, d->yp, NULL, 2, v2, d->JV2));
  return st;
}

/* out_k = B(u, v_k), k = 0..1 (v given as two columns), by the central difference */
static int dB(dctx *d, const double *u, const double *v2, double *out2) {
  int n = d->n;
  double h;
  int st = jv_pair(d, u, v2, d->hB, &h);
  if (st)
    return st;
  for (int i = 0; i < 2 * n; i++)
    out2[i] = h == 0 ? 0 : (d->JV1[i] - d->JV2[i]) / (2 * h);
  return GP_OK;
}

/* out_k = C(u, u, v_k) by the second difference */
static int dC(dctx *d, const double *u, const double *v2, double *out2) {
  int n = d->n;
  double H;
  int st = jv_pair(d, u, v2, d->hC, &H);
  if (!st && H != 0)
    st = d->ode->rhs(d->ode->ctx, d->y, NULL, 2, v2, d->JV0);
  if (st)
    return st;
  for (int i = 0; i < 2 * n; i++)
    out2[i] = H == 0 ? 0 : (d->JV1[i] - 2 * d->JV0[i] + d->JV2[i]) / (H * H);
  return GP_OK;
}

/* B(q, r) for complex q = qa + i qb, r = ra + i rb */
static int dBc(dctx *d, const double complex *q, const double complex *r, double complex *out) {
  int n = d->n;
  double *a = malloc((size_t)n * sizeof *a), *b = malloc((size_t)n * sizeof *b), *v2 = malloc(2 * (size_t)n * 8),
         *o1 = malloc(2 * (size_t)n * 8), *o2 = malloc(2 * (size_t)n * 8);
  int st = GP_OK;
  if (!a || !b || !v2 || !o1 || !o2)
    st = gp_error(GP_ENOMEM, "bifurcation: no memory");
  if (!st) {
    for (int i = 0; i < n; i++) {
      a[i] = creal(q[i]);
      b[i] = cimag(q[i]);
      v2[i] = creal(r[i]);
      v2[n + i] = cimag(r[i]);
    }
    GP_TRY(st, dB(d, a, v2, o1)); /* B(qa, ra), B(qa, rb) */
    GP_TRY(st, dB(d, b, v2, o2)); /* B(qb, ra), B(qb, rb) */
    if (!st)
      for (int i = 0; i < n; i++)
        out[i] = (o1[i] - o2[n + i]) + I * (o1[n + i] + o2[i]);
  }
  free(a);
  free(b);
  free(v2);
  free(o1);
  free(o2);
  return st;
}

/* C(q, q, qbar) = C(a,a,a) + C(a,b,b) + i [C(a,a,b) + C(b,b,b)] */
static int dCqqq(dctx *d, const double complex *q, double complex *out) {
  int n = d->n;
  double *a = malloc((size_t)n * 8), *b = malloc((size_t)n * 8), *v2 = malloc(2 * (size_t)n * 8),
         *o1 = malloc(2 * (size_t)n * 8), *o2 = malloc(2 * (size_t)n * 8);
  int st = GP_OK;
  if (!a || !b || !v2 || !o1 || !o2)
    st = gp_error(GP_ENOMEM, "bifurcation: no memory");
  if (!st) {
    for (int i = 0; i < n; i++) {
      a[i] = v2[i] = creal(q[i]);
      b[i] = v2[n + i] = cimag(q[i]);
    }
    GP_TRY(st, dC(d, a, v2, o1)); /* C(a,a,a), C(a,a,b) */
    GP_TRY(st, dC(d, b, v2, o2)); /* C(b,b,a), C(b,b,b) */
    if (!st)
      for (int i = 0; i < n; i++)
        out[i] = (o1[i] + o2[i]) + I * (o1[n + i] + o2[n + i]);
  }
  free(a);
  free(b);
  free(v2);
  free(o1);
  free(o2);
  return st;
}

static double complex pair(const double complex *p, const double complex *v, int n) {
  double complex s = 0;
  for (int i = 0; i < n; i++)
    s += conj(p[i]) * v[i];
  return s;
}

/* l1 with steps (hB, hC) given q, p, A (n x n), omega */
static int l1_with_steps(const gp_bif_ode *ode, const double *y, const double *A, double omega, const double complex *q,
                         const double complex *p, double hB, double hC, double *l1) {
  int n = ode->n;
  dctx d = {ode, y, n, 1.0, hB, hC, NULL, NULL, NULL, NULL, NULL};
  d.yp = malloc((size_t)n * 8);
  d.JV1 = malloc(2 * (size_t)n * 8);
  d.JV2 = malloc(2 * (size_t)n * 8);
  d.JV0 = malloc(2 * (size_t)n * 8);
  double complex *qb = malloc((size_t)n * sizeof *qb), *t1 = malloc((size_t)n * sizeof *t1),
                 *t2 = calloc((size_t)n, sizeof *t2), *t3 = malloc((size_t)n * sizeof *t3),
                 *Mz = malloc((size_t)n * n * sizeof *Mz);
  double *Ar = malloc((size_t)n * n * 8), *rr = malloc((size_t)n * 8);
  lapack_int *piv = malloc((size_t)n * sizeof *piv);
  int st = GP_OK;
  if (!d.yp || !d.JV1 || !d.JV2 || !d.JV0 || !qb || !t1 || !t2 || !t3 || !Mz || !Ar || !rr || !piv)
    st = gp_error(GP_ENOMEM, "bifurcation: no memory for l1");
  double complex c1 = 0, c2 = 0, c3 = 0;
  if (!st) {
    for (int i = 0; i < n; i++)
      qb[i] = conj(q[i]);
    /* C(q, q, qbar) */
    st = dCqqq(&d, q, t1);
    if (!st)
      c1 = pair(p, t1, n);
    /* h11 = -A^-1 B(q, qbar) (real) */
    GP_TRY(st, dBc(&d, q, qb, t1));
    if (!st) {
      memcpy(Ar, A, (size_t)n * n * 8);
      for (int i = 0; i < n; i++)
        rr[i] = creal(t1[i]);
      lapack_int info = LAPACKE_dgesv(LAPACK_COL_MAJOR, n, 1, Ar, n, piv, rr, n);
      if (info != 0)
        st = gp_error(GP_ELAPACK, "bifurcation: A is singular at the Hopf point (dgesv info %d)", (int)info);
      for (int i = 0; i < n; i++)
        t2[i] = rr[i]; /* A^-1 B(q, qbar) */
    }
    GP_TRY(st, dBc(&d, q, t2, t3));
    if (!st)
      c2 = pair(p, t3, n);
    /* (2 i w - A)^-1 B(q, q) */
    GP_TRY(st, dBc(&d, q, q, t1));
    if (!st) {
      for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++)
          Mz[i + (size_t)j * n] = (i == j ? 2 * I * omega : 0) - A[i + (size_t)j * n];
      lapack_int info = LAPACKE_zgesv(LAPACK_COL_MAJOR, n, 1, Mz, n, piv, t1, n);
      if (info != 0)
        st = gp_error(GP_ELAPACK, "bifurcation: 2 i omega - A is singular (zgesv info %d)", (int)info);
    }
    GP_TRY(st, dBc(&d, qb, t1, t3));
    if (!st)
      c3 = pair(p, t3, n);
  }
  if (!st) {
    *l1 = creal(c1 - 2 * c2 + c3) / (2 * omega);
    if (!isfinite(*l1))
      st = gp_error(GP_EOVERFLOW, "bifurcation: l1 is not finite");
  }
  free(d.yp);
  free(d.JV1);
  free(d.JV2);
  free(d.JV0);
  free(qb);
  free(t1);
  free(t2);
  free(t3);
  free(Mz);
  free(Ar);
  free(rr);
  free(piv);
  return st;
}

#define HB 2e-5
#define HC 2e-4

/* the pair with im > 0 nearest (0, omega) */
static int eigsys_nearest(const eigsys *e, double omega) {
  int best = -1;
  for (int i = 0; i < e->n; i++)
    if (e->wi[i] > 0 &&
        (best < 0 || fabs(e->wr[i]) + fabs(e->wi[i] - omega) < fabs(e->wr[best]) + fabs(e->wi[best] - omega)))
      best = i;
  return best < 0 ? 0 : best;
}

static int lyapunov_impl(const gp_bif_ode *ode, gp_bif_hopf *h, double target);

int gp_bif_lyapunov(const gp_bif_ode *ode, gp_bif_hopf *h) { return lyapunov_impl(ode, h, -1); }

int bif_lyapunov_target(const gp_bif_ode *ode, gp_bif_hopf *h, double omega) { return lyapunov_impl(ode, h, omega); }

static int lyapunov_impl(const gp_bif_ode *ode, gp_bif_hopf *h, double target) {
  int n = ode->n;
  double *y = malloc((size_t)n * 8);
  double complex *q = malloc((size_t)n * sizeof *q), *p = malloc((size_t)n * sizeof *p);
  if (!y || !q || !p) {
    free(y);
    free(q);
    free(p);
    return gp_error(GP_ENOMEM, "bifurcation: no memory");
  }
  eigsys e;
  int st = ode->steady(ode->ctx, y);
  GP_TRY(st, eigsys_compute(ode, y, 1, &e));
  if (st) {
    free(y);
    free(q);
    free(p);
    return st;
  }
  int c = target > 0 ? eigsys_nearest(&e, target) : eigsys_critical(&e);
  double omega = e.wi[c];
  if (!(omega > 1e-8) || c + 1 >= n) {
    st = gp_error(GP_EDOM, "bifurcation: the critical eigenvalue %g%+gi is real: no Hopf point", e.wr[c], e.wi[c]);
  } else if (!(fabs(e.wr[c]) <= 1e-6 * fmax(1, omega))) {
    st = gp_error(GP_EDOM, "bifurcation: the critical pair %g +- %gi is not on the imaginary axis (|re| > 1e-6)",
                  e.wr[c], omega);
  }
  if (!st) {
    /* LAPACK stores the pair's vectors as columns c (re) and c + 1 (im) */
    for (int i = 0; i < n; i++) {
      q[i] = e.VR[i + (size_t)c * n] + I * e.VR[i + (size_t)(c + 1) * n];
      p[i] = e.VL[i + (size_t)c * n] + I * e.VL[i + (size_t)(c + 1) * n];
    }
    double nq = 0;
    for (int i = 0; i < n; i++)
      nq += (ode->weights ? ode->weights[i] : 1.0) * creal(q[i] * conj(q[i]));
    nq = sqrt(nq);
    for (int i = 0; i < n; i++)
      q[i] /= nq;
    double complex s = pair(p, q, n);
    if (!(cabs(s) > 0)) {
      st = gp_error(GP_ENOCONV, "bifurcation: left and right eigenvectors are orthogonal");
    } else {
      for (int i = 0; i < n; i++)
        p[i] /= conj(s);
    }
  }
  double l1a = 0, l1b = 0;
  GP_TRY(st, l1_with_steps(ode, y, e.A, omega, q, p, HB, HC, &l1a));
  GP_TRY(st, l1_with_steps(ode, y, e.A, omega, q, p, 2 * HB, 2 * HC, &l1b));
  if (!st) {
    h->omega = omega;
    /* Richardson on the O(h^2) truncation; the error stated is that of l1(h) before it (conservative) */
    h->l1 = (4 * l1a - l1b) / 3;
    h->l1_err = fabs(l1a - l1b) / 3 + 64 * DBL_EPSILON * fabs(l1a);
    gp_bif_hopf_clear(h);
    h->qre = malloc((size_t)n * 8);
    h->qim = malloc((size_t)n * 8);
    if (!h->qre || !h->qim) {
      gp_bif_hopf_clear(h);
      st = gp_error(GP_ENOMEM, "bifurcation: no memory");
    } else {
      for (int i = 0; i < n; i++) {
        h->qre[i] = creal(q[i]);
        h->qim[i] = cimag(q[i]);
      }
    }
  }
  if (!st && ode->observe) {
    double *g = malloc((size_t)n * 8);
    if (g) {
      ode->observe(ode->ctx, y, g);
      double complex gq = 0;
      for (int i = 0; i < n; i++)
        gq += g[i] * q[i];
      h->L_coef = (h->dmu != 0 && h->l1 != 0) ? 2 * cabs(gq) * sqrt(fabs(h->dmu) / (omega * fabs(h->l1))) : 0;
      free(g);
    }
  }
  eigsys_free(&e);
  free(y);
  free(q);
  free(p);
  return st;
}

int gp_bif_hopf_locate(const gp_bif_ode *ode, double lo, double hi, double xtol, gp_bif_hopf *h) {
  double flo, fhi, root, br;
  memset(h, 0, sizeof *h);
  int st = bif_abscissa(ode, lo, &flo, NULL);
  GP_TRY(st, bif_abscissa(ode, hi, &fhi, NULL));
  GP_TRY(st, bif_brent(ode, lo, hi, flo, fhi, xtol, &root, &br));
  if (st)
    return st;
  h->param = root;
  h->bracket = br;
  /* d Re mu/d par by a central difference (step 1e-6 (1 + |par|): error O(step^2)) */
  double dp = 1e-6 * (1 + fabs(root)), ap, am, om;
  st = bif_abscissa(ode, root + dp, &ap, NULL);
  GP_TRY(st, bif_abscissa(ode, root - dp, &am, NULL));
  GP_TRY(st, bif_abscissa(ode, root, &flo, &om));
  if (st)
    return st;
  h->dmu = (ap - am) / (2 * dp);
  h->omega = om;
  h->hopf = om > 1e-8;
  if (!h->hopf)
    return GP_OK;
  return gp_bif_lyapunov(ode, h);
}

int gp_bif_orbit_guess_hopf(const gp_bif_ode *ode, const gp_bif_hopf *h, double par, double *y, double *T) {
  if (!h->hopf || !h->qre || h->l1 == 0 || h->dmu == 0)
    return gp_error(GP_EINVAL, "bifurcation: a Hopf point with l1 and d mu/d par is needed for the guess");
  double mu = h->dmu * (par - h->param);
  double z2 = -mu / (h->omega * h->l1);
  if (!(z2 > 0))
    return gp_error(GP_EDOM,
                    "bifurcation: at %g the square-root law has no orbit (re mu = %g, l1 = %g: the orbit is on the "
                    "other side of the Hopf point %g)",
                    par, mu, h->l1, h->param);
  int st = ode->set_param(ode->ctx, par);
  GP_TRY(st, ode->steady(ode->ctx, y));
  if (st)
    return st;
  double z = sqrt(z2);
  for (int i = 0; i < ode->n; i++)
    y[i] += 2 * z * h->qre[i];
  *T = 2 * 3.14159265358979323846 / h->omega;
  return GP_OK;
}

int gp_bif_hopf_near(const gp_bif_ode *ode, double value, double factor, int maxsteps, double xtol, gp_bif_hopf *h) {
  if (!(factor > 1) || maxsteps < 1 || !(value != 0))
    return gp_error(GP_EINVAL, "bifurcation: the Hopf search needs a nonzero start value, factor > 1, steps >= 1");
  double a0;
  int st = bif_abscissa(ode, value, &a0, NULL);
  if (st)
    return st;
  double up = value, dn = value, aup = a0, adn = a0;
  for (int k = 1; k <= maxsteps; k++) {
    double nu = value * pow(factor, k), nd = value / pow(factor, k), a;
    st = bif_abscissa(ode, nu, &a, NULL);
    if (!st && a * a0 <= 0)
      return gp_bif_hopf_locate(ode, up, nu, xtol, h);
    if (!st) {
      up = nu;
      aup = a;
    }
    st = bif_abscissa(ode, nd, &a, NULL);
    if (!st && a * a0 <= 0)
      return gp_bif_hopf_locate(ode, nd, dn, xtol, h);
    if (!st) {
      dn = nd;
      adn = a;
    }
  }
  (void)aup;
  (void)adn;
  return gp_error(GP_ENOCONV, "bifurcation: no change of stability within a factor %g of %g", pow(factor, maxsteps),
                  value);
}
