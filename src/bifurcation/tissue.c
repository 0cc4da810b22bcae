/*
 * tissue.c - the semi-discrete active tissue as an ODE system y' = F(y).
 *
 * Chebyshev collocation in the material coordinate X in [0, L0] on the Lobatto
 * points X_j = L0 sin^2(pi j/(2N)), j = 0..N (see gp_bifurcation.h for the
 * equations).  The differentiation matrix is the barycentric one
 * D_ij = (c_i/c_j)(-1)^(i+j)/(X_i - X_j) with the diagonal as the negative row
 * sum (exact on constants); the differences X_i - X_j are formed from sines
 * (no cancellation near the ends).  The steady state lambda = lambda*,
 * rho = rho0 is then an exact zero of F up to the rounding of
 * E (1 - 1/lambda*) - zeta f(rho0).
 *
 * The Jacobian is forward-mode: every intermediate quantity carries its
 * derivative along m directions at once, the velocity's derivative solving
 * M dv = d rhs - dM v with the same LU as v (no step size, exact to rounding).
 */
#include <cblas.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "growphase/gp_bifurcation.h"
#include "growphase/gp_status.h"

struct gp_bif_tissue {
  gp_params p;
  int pid;
  gp_model m;
  int N, np1, n, neumann;
  double lam_star;
  double *X, *D, *wq, *W;
  double *c0, *cN; /* neumann: rho_0 = c0 . rho_int, rho_N = cN . rho_int (np1 entries, ends unused) */
  /* workspace */
  double *M, *lam, *rho, *sig, *v, *w, *g, *Dg, *tmp;
  double *A1, *A2, *A3, *A4; /* np1 x (n + 1) each */
  lapack_int *ipiv;
};

static int build_model(gp_bif_tissue *t) {
  gp_params q = t->p;
  int st = gp_model_from_params(&q, &t->m, 1, 0);
  if (st)
    return st;
  if (t->m.drive != GP_DRIVE_ACTIVE)
    return gp_error(GP_EINVAL, "bifurcation: the active model only (give zeta, not sigma_b)");
  if (t->m.nparts != 1 || t->m.d != 1)
    return gp_error(GP_EINVAL, "bifurcation: one homogeneous part in d = 1 only (two parts are not implemented)");
  if (t->m.rho_bc == GP_RHO_BC_ZERO)
    return gp_error(GP_EDOM, "bifurcation: rho_bc = zero has no uniform steady state (allowed: rho0, neumann)");
  st = gp_model_steady_stretch(&t->m, 0, &t->lam_star);
  if (st)
    return st;
  return GP_OK;
}

int gp_bif_tissue_alloc(const gp_params *p, int N, int param_id, gp_bif_tissue **out) {
  *out = NULL;
  if (N < 8 || N > GP_BIF_NMAX)
    return gp_error(GP_EINVAL, "bifurcation: mesh N = %d must be an integer from 8 to %d", N, GP_BIF_NMAX);
  gp_bif_tissue *t = calloc(1, sizeof *t);
  if (!t)
    return gp_error(GP_ENOMEM, "bifurcation: no memory");
  t->p = *p;
  t->pid = param_id;
  int st = build_model(t);
  if (st) {
    free(t);
    return st;
  }
  t->N = N;
  t->np1 = N + 1;
  t->n = 2 * N - 1;
  t->neumann = t->m.rho_bc == GP_RHO_BC_NEUMANN;
  size_t np1 = (size_t)t->np1, nn = (size_t)t->n;
  size_t big = np1 * (nn + 1);
  t->X = calloc(np1, sizeof(double));
  t->D = calloc(np1 * np1, sizeof(double));
  t->wq = calloc(np1, sizeof(double));
  t->W = calloc(nn, sizeof(double));
  t->c0 = calloc(np1, sizeof(double));
  t->cN = calloc(np1, sizeof(double));
  t->M = calloc(np1 * np1, sizeof(double));
  t->lam = calloc(np1, sizeof(double));
  t->rho = calloc(np1, sizeof(double));
  t->sig = calloc(np1, sizeof(double));
  t->v = calloc(np1, sizeof(double));
  t->w = calloc(np1, sizeof(double));
  t->g = calloc(np1, sizeof(double));
  t->Dg = calloc(np1, sizeof(double));
  t->tmp = calloc(np1, sizeof(double));
  t->A1 = calloc(big, sizeof(double));
  t->A2 = calloc(big, sizeof(double));
  t->A3 = calloc(big, sizeof(double));
  t->A4 = calloc(big, sizeof(double));
  t->ipiv = calloc(np1, sizeof(lapack_int));
  if (!t->X || !t->D || !t->wq || !t->W || !t->c0 || !t->cN || !t->M || !t->lam || !t->rho || !t->sig || !t->v ||
      !t->w || !t->g || !t->Dg || !t->tmp || !t->A1 || !t->A2 || !t->A3 || !t->A4 || !t->ipiv) {
    gp_bif_tissue_free(t);
    return gp_error(GP_ENOMEM, "bifurcation: no memory for N = %d", N);
  }
  double L0 = t->m.L0;
  const double pi = 3.14159265358979323846;
  for (int j = 0; j <= N; j++) {
    double s = sin(pi * j / (2.0 * N));
    t->X[j] = L0 * s * s;
  }
  for (int i = 0; i <= N; i++) {
    double ci = (i == 0 || i == N) ? 2 : 1, diag = 0;
    for (int j = 0; j <= N; j++) {
      if (j == i)
        continue;
      double cj = (j == 0 || j == N) ? 2 : 1;
      /* X_i - X_j = (L0/2)(cos th_j - cos th_i) = L0 sin((th_i + th_j)/2) sin((th_i - th_j)/2) */
      double dx = L0 * sin(pi * (i + j) / (2.0 * N)) * sin(pi * (i - j) / (2.0 * N));
      double d = (ci / cj) * (((i + j) % 2) ? -1.0 : 1.0) / dx;
      t->D[i + (size_t)j * np1] = d;
      diag -= d;
    }
    t->D[i + (size_t)i * np1] = diag;
  }
  /* Clenshaw-Curtis weights (Trefethen, Spectral Methods in MATLAB, clencurt), scaled to [0, L0]. */
  {
    double *v = t->tmp;
    for (int j = 1; j < N; j++)
      v[j] = 1;
    if (N % 2 == 0) {
      t->wq[0] = t->wq[N] = 1.0 / ((double)N * N - 1);
      for (int k = 1; k < N / 2; k++)
        for (int j = 1; j < N; j++)
          v[j] -= 2 * cos(2.0 * k * pi * j / N) / (4.0 * k * k - 1);
      for (int j = 1; j < N; j++)
        v[j] -= cos(pi * j) / ((double)N * N - 1);
    } else {
      t->wq[0] = t->wq[N] = 1.0 / ((double)N * N);
      for (int k = 1; k <= (N - 1) / 2; k++)
        for (int j = 1; j < N; j++)
          v[j] -= 2 * cos(2.0 * k * pi * j / N) / (4.0 * k * k - 1);
    }
    for (int j = 1; j < N; j++)
      t->wq[j] = 2 * v[j] / N;
    for (int j = 0; j <= N; j++)
      t->wq[j] *= L0 / 2;
  }
  for (int j = 1; j <= N; j++)
    t->W[j - 1] = t->wq[j];
  for (int j = 1; j < N; j++)
    t->W[N + j - 1] = t->wq[j];
  if (t->neumann) {
    /* rows 0 and N of D rho = 0 solved for rho_0, rho_N */
    double a = t->D[0], b = t->D[(size_t)N * np1], c = t->D[N], d = t->D[N + (size_t)N * np1];
    double det = a * d - b * c;
    for (int j = 1; j < N; j++) {
      double r0 = -t->D[0 + (size_t)j * np1], rN = -t->D[N + (size_t)j * np1];
      t->c0[j] = (d * r0 - b * rN) / det;
      t->cN[j] = (-c * r0 + a * rN) / det;
    }
  }
  *out = t;
  return GP_OK;
}

void gp_bif_tissue_free(gp_bif_tissue *t) {
  if (!t)
    return;
  free(t->X);
  free(t->D);
  free(t->wq);
  free(t->W);
  free(t->c0);
  free(t->cN);
  free(t->M);
  free(t->lam);
  free(t->rho);
  free(t->sig);
  free(t->v);
  free(t->w);
  free(t->g);
  free(t->Dg);
  free(t->tmp);
  free(t->A1);
  free(t->A2);
  free(t->A3);
  free(t->A4);
  free(t->ipiv);
  free(t);
}

const gp_model *gp_bif_tissue_model(const gp_bif_tissue *t) { return &t->m; }
const double *gp_bif_tissue_nodes(const gp_bif_tissue *t) { return t->X; }
int gp_bif_tissue_N(const gp_bif_tissue *t) { return t->N; }

/* density at all nodes from the interior part r (stride 1, N - 1 values) */
static void rho_full(const gp_bif_tissue *t, const double *r, double *full, double endval) {
  int N = t->N;
  for (int j = 1; j < N; j++)
    full[j] = r[j - 1];
  if (t->neumann) {
    double a = 0, b = 0;
    for (int j = 1; j < N; j++) {
      a += t->c0[j] * r[j - 1];
      b += t->cN[j] * r[j - 1];
    }
    full[0] = a;
    full[N] = b;
  } else {
    full[0] = full[N] = endval;
  }
}

static void dmat(const gp_bif_tissue *t, const double *B, int m, double *C) {
  /* C = D B, B and C np1 x m column-major */
  int np1 = t->np1;
  if (m == 1)
    cblas_dgemv(CblasColMajor, CblasNoTrans, np1, np1, 1.0, t->D, np1, B, 1, 0.0, C, 1);
  else
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, np1, m, np1, 1.0, t->D, np1, B, np1, 0.0, C, np1);
}

static int tissue_rhs(void *ctx, const double *y, double *f, int m, const double *V, double *JV) {
  gp_bif_tissue *t = ctx;
  const gp_model *md = &t->m;
  int N = t->N, np1 = t->np1, n = t->n;
  size_t ld = (size_t)np1;
  double E = md->part[0].E, eta = md->part[0].eta, gam = md->part[0].gamma;
  double zeta = md->zeta, rho0 = md->rho0, kap = md->kappa, Dd = md->D;
  double *lam = t->lam, *rho = t->rho, *sig = t->sig, *v = t->v, *w = t->w, *g = t->g, *Dg = t->Dg;
  /* lambda = D xi with xi_0 = 0 */
  t->tmp[0] = 0;
  for (int j = 1; j <= N; j++)
    t->tmp[j] = y[j - 1];
  dmat(t, t->tmp, 1, lam);
  for (int j = 0; j <= N; j++) {
    if (!(lam[j] > 0) || !isfinite(lam[j]))
      return gp_error(GP_EDOM, "bifurcation: stretch lambda = %g at node %d (must be > 0)", lam[j], j);
  }
  rho_full(t, y + N, rho, rho0);
  for (int j = 0; j <= N; j++) {
    double fr, dfr;
    gp_regulation(rho[j], md->rho_hat, md->rho_s, &fr, &dfr);
    sig[j] = E * (1 - 1 / lam[j]) - zeta * fr;
    t->tmp[j] = dfr; /* f'(rho_j) */
  }
  /* M = D diag(eta/lam) D - gamma diag(lam) (interior rows), (eta/lam_i) D_i. (end rows) */
  for (int j = 0; j <= N; j++)
    for (int i = 0; i <= N; i++)
      t->A1[i + j * ld] = eta / lam[i] * t->D[i + j * ld];
  cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, np1, np1, np1, 1.0, t->D, np1, t->A1, np1, 0.0, t->M, np1);
  for (int j = 0; j <= N; j++) {
    t->M[0 + j * ld] = t->A1[0 + j * ld];
    t->M[N + j * ld] = t->A1[N + j * ld];
  }
  for (int i = 1; i < N; i++)
    t->M[i + i * ld] -= gam * lam[i];
  dmat(t, sig, 1, v);
  for (int i = 1; i < N; i++)
    v[i] = -v[i];
  v[0] = -sig[0];
  v[N] = -sig[N];
  lapack_int info = LAPACKE_dgetrf(LAPACK_COL_MAJOR, np1, np1, t->M, np1, t->ipiv);
  if (info == 0)
    info = LAPACKE_dgetrs(LAPACK_COL_MAJOR, 'N', np1, 1, t->M, np1, t->ipiv, v, np1);
  if (info != 0)
    return gp_error(GP_ELAPACK, "bifurcation: velocity solve failed (dgetrf/dgetrs info %d)", (int)info);
  dmat(t, v, 1, w); /* w = v_X */
  dmat(t, rho, 1, g);
  for (int j = 0; j <= N; j++)
    g[j] /= lam[j]; /* g = rho_X/lambda */
  dmat(t, g, 1, Dg);
  if (f) {
    for (int j = 1; j <= N; j++)
      f[j - 1] = v[j] - v[0];
    for (int j = 1; j < N; j++)
      f[N + j - 1] = -rho[j] * w[j] / lam[j] + kap * rho[j] * (1 - rho[j] / rho0) + Dd / lam[j] * Dg[j];
  }
  if (m <= 0)
    return GP_OK;
  if (m > n + 1)
    return gp_error(GP_EINVAL, "bifurcation: %d directions (at most %d)", m, n + 1);
  /* A1 = d lambda (np1 x m), A2 = d rho (full), A3 = d sigma + H, then the right-hand side */
  double *dl = t->A1, *dr = t->A2, *S = t->A3, *R = t->A4;
  for (int k = 0; k < m; k++) {
    const double *Vk = V + (size_t)k * n;
    S[k * ld] = 0;
    for (int j = 1; j <= N; j++)
      S[j + k * ld] = Vk[j - 1];
    rho_full(t, Vk + N, dr + k * ld, 0.0);
  }
  dmat(t, S, m, dl); /* d lambda = D d xi */
  for (int k = 0; k < m; k++) {
    for (int j = 0; j <= N; j++) {
      double dsig = E * dl[j + k * ld] / (lam[j] * lam[j]) - zeta * t->tmp[j] * dr[j + k * ld];
      double H = -eta * w[j] / (lam[j] * lam[j]) * dl[j + k * ld];
      S[j + k * ld] = dsig + H;
      R[j + k * ld] = dsig; /* kept for the end rows */
    }
  }
  /* interior rows: -D (dsig + H) + gamma v dlam; end rows: -dsig + eta w dlam/lam^2 */
  for (int k = 0; k < m; k++) {
    double e0 = -R[0 + k * ld] + eta * w[0] * dl[0 + k * ld] / (lam[0] * lam[0]);
    double eN = -R[N + k * ld] + eta * w[N] * dl[N + k * ld] / (lam[N] * lam[N]);
    R[0 + k * ld] = e0;
    R[N + k * ld] = eN;
  }
  /* interior rows of R from D S, column by column through tmp (f'(rho) in tmp is no longer needed) */
  for (int k = 0; k < m; k++) {
    cblas_dgemv(CblasColMajor, CblasNoTrans, np1, np1, 1.0, t->D, np1, S + k * ld, 1, 0.0, t->tmp, 1);
    for (int i = 1; i < N; i++)
      R[i + k * ld] = -t->tmp[i] + gam * v[i] * dl[i + k * ld];
  }
  info = LAPACKE_dgetrs(LAPACK_COL_MAJOR, 'N', np1, m, t->M, np1, t->ipiv, R, np1); /* R = d v */
  if (info != 0)
    return gp_error(GP_ELAPACK, "bifurcation: velocity derivative solve failed (dgetrs info %d)", (int)info);
  dmat(t, R, m, S); /* S = d w */
  for (int k = 0; k < m; k++) {
    double *JVk = JV + (size_t)k * n;
    for (int j = 1; j <= N; j++)
      JVk[j - 1] = R[j + k * ld] - R[0 + k * ld];
  }
  /* d g = (D d rho)/lam - (D rho) d lam/lam^2 = D drho/lam - g dlam/lam;  R <- D drho */
  dmat(t, dr, m, R);
  for (int k = 0; k < m; k++)
    for (int j = 0; j <= N; j++)
      R[j + k * ld] = R[j + k * ld] / lam[j] - g[j] * dl[j + k * ld] / lam[j];
  for (int k = 0; k < m; k++) {
    double *JVk = JV + (size_t)k * n;
    cblas_dgemv(CblasColMajor, CblasNoTrans, np1, np1, 1.0, t->D, np1, R + k * ld, 1, 0.0, t->tmp, 1);
    for (int j = 1; j < N; j++) {
      double drj = dr[j + k * ld], dlj = dl[j + k * ld], dwj = S[j + k * ld];
      double dT = -Dd * dlj / (lam[j] * lam[j]) * Dg[j] + Dd / lam[j] * t->tmp[j];
      JVk[N + j - 1] = -drj * w[j] / lam[j] - rho[j] * dwj / lam[j] + rho[j] * w[j] * dlj / (lam[j] * lam[j]) +
                       kap * drj * (1 - 2 * rho[j] / rho0) + dT;
    }
  }
  return GP_OK;
}

static int tissue_set_param(void *ctx, double value) {
  gp_bif_tissue *t = ctx;
  if (t->pid < 0)
    return gp_error(GP_EINVAL, "bifurcation: no continuation parameter chosen");
  gp_params save = t->p;
  int st = gp_params_set_value(&t->p, t->pid, value);
  if (!st)
    st = build_model(t);
  if (st) {
    t->p = save;
    build_model(t);
  }
  return st;
}

static int tissue_steady(void *ctx, double *y) {
  gp_bif_tissue *t = ctx;
  for (int j = 1; j <= t->N; j++)
    y[j - 1] = t->lam_star * t->X[j];
  for (int j = 1; j < t->N; j++)
    y[t->N + j - 1] = t->m.rho0;
  return GP_OK;
}

static double tissue_observe(void *ctx, const double *y, double *grad) {
  gp_bif_tissue *t = ctx;
  if (grad) {
    for (int j = 0; j < t->n; j++)
      grad[j] = j == t->N - 1;
  }
  return y[t->N - 1]; /* L = x_N - x_0 */
}

void gp_bif_tissue_ode(gp_bif_tissue *t, gp_bif_ode *ode) {
  ode->n = t->n;
  ode->ctx = t;
  ode->rhs = tissue_rhs;
  ode->set_param = tissue_set_param;
  ode->steady = tissue_steady;
  ode->weights = t->W;
  ode->observe = tissue_observe;
}

int gp_bif_tissue_mode_index(const gp_bif_tissue *t, const double *vre, const double *vim) {
  int N = t->N, best = 0;
  const double pi = 3.14159265358979323846;
  double L0 = t->m.L0, bestv = -1, tot = 0;
  double *br = calloc((size_t)t->np1, sizeof *br), *bi = calloc((size_t)t->np1, sizeof *bi);
  double *xr = calloc((size_t)t->np1, sizeof *xr), *xi = calloc((size_t)t->np1, sizeof *xi);
  if (!br || !bi || !xr || !xi) {
    free(br);
    free(bi);
    free(xr);
    free(xi);
    return 0;
  }
  rho_full(t, vre + N, br, 0.0);
  rho_full(t, vim + N, bi, 0.0);
  for (int j = 0; j <= N; j++)
    tot += br[j] * br[j] + bi[j] * bi[j];
  int use_rho = tot > 0;
  if (!use_rho) {
    /* the displacement part: d lambda = D d xi ~ sin */
    for (int j = 1; j <= N; j++) {
      xr[j] = vre[j - 1];
      xi[j] = vim[j - 1];
    }
    dmat(t, xr, 1, br);
    dmat(t, xi, 1, bi);
  }
  for (int k = 1; k <= N / 2; k++) {
    double pr = 0, pim = 0;
    for (int j = 0; j <= N; j++) {
      /* rho0: density ~ sin(k pi X/L0); neumann: ~ cos; d lambda = q_X ~ sin in both */
      double phi = (use_rho && t->neumann) ? cos(k * pi * t->X[j] / L0) : sin(k * pi * t->X[j] / L0);
      pr += t->wq[j] * br[j] * phi;
      pim += t->wq[j] * bi[j] * phi;
    }
    double val = pr * pr + pim * pim;
    if (val > bestv) {
      bestv = val;
      best = k;
    }
  }
  free(br);
  free(bi);
  free(xr);
  free(xi);
  return best;
}

/* barycentric Lagrange interpolation on the Lobatto points of t (weights (-1)^j, halved at the ends) */
static double bary(const gp_bif_tissue *t, const double *f, double x) {
  int N = t->N;
  double num = 0, den = 0;
  for (int j = 0; j <= N; j++) {
    double d = x - t->X[j];
    if (d == 0)
      return f[j];
    double w = ((j % 2) ? -1.0 : 1.0) * ((j == 0 || j == N) ? 0.5 : 1.0) / d;
    num += w * f[j];
    den += w;
  }
  return num / den;
}

int gp_bif_tissue_interpolate(const gp_bif_tissue *from, const double *y_from, const gp_bif_tissue *to, double *y_to) {
  if (from->m.L0 != to->m.L0 || from->neumann != to->neumann)
    return gp_error(GP_EINVAL, "bifurcation: interpolation between different domains or boundary conditions");
  int N = from->N, M = to->N;
  double *xi = calloc((size_t)N + 1, sizeof *xi), *r = calloc((size_t)N + 1, sizeof *r);
  if (!xi || !r) {
    free(xi);
    free(r);
    return gp_error(GP_ENOMEM, "bifurcation: no memory");
  }
  for (int j = 1; j <= N; j++)
    xi[j] = y_from[j - 1];
  rho_full(from, y_from + N, r, from->m.rho0);
  for (int j = 1; j <= M; j++)
    y_to[j - 1] = bary(from, xi, to->X[j]);
  for (int j = 1; j < M; j++)
    y_to[M + j - 1] = bary(from, r, to->X[j]);
  free(xi);
  free(r);
  return GP_OK;
}

int gp_bif_tissue_fields(const gp_bif_tissue *t, const double *y, double *xi, double *rho) {
  int N = t->N;
  xi[0] = 0;
  for (int j = 1; j <= N; j++)
    xi[j] = y[j - 1];
  rho_full(t, y + N, rho, t->m.rho0);
  return GP_OK;
}
