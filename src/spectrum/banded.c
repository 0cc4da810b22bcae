/*
 * banded.c - the shift-invert operator of a sparse Galerkin pencil in band
 * form, for ARPACK (arpack.c).
 *
 * The per-part polynomial pencil (integrated Legendre, assemble.c) has
 * exact zeros wherever the Legendre degrees of two shape functions do not
 * meet: N_i N_j vanishes unless |i - j| in {0, 2}, N_i' N_j' unless i = j,
 * N_i' N_j unless |i - j| = 1, and the vertex functions meet N_2, N_3 only.
 * In the assembled order (vertices first, then the bubbles part by part,
 * then the density block) those few entries are scattered over the whole
 * matrix; the reverse Cuthill-McKee ordering of the graph of A and B
 * (George and Liu, "Computer Solution of Large Sparse Positive Definite
 * Systems", 1981, Sec. 4.3, with their pseudo-peripheral start node) makes
 * P (A - sigma B) P' banded with bandwidth ~ 5 (imposed stress, two parts)
 * or ~ 10 (active, q and r interleaved), independent of the dimension.
 *
 * The factorisation is then O(n k^2) (LAPACK dpbtrf for the
 * symmetric-definite sigma B - A, dgbtrf with partial pivoting otherwise)
 * instead of the O(n^3/3) of a dense one, every solve O(n k), and the B x
 * products of the Arnoldi steps, the residuals and the componentwise
 * conditions run on the compressed columns of A and B (O(nnz)) instead of
 * dense O(n^2) passes.  The dense arrays are read twice at the start (count
 * and fill of the compressed columns), which is O(n^2) memory traffic
 * without arithmetic.
 */
#include <complex.h>
#include <float.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "growphase/gp_status.h"
#include "spectrum/spectrum_impl.h"

void gp_band_free(gp_band_op *op) {
  if (!op)
    return;
  free(op->perm), free(op->iperm), free(op->AB), free(op->piv), free(op->w), free(op->ABz), free(op->pivz),
      free(op->wz);
  for (int k = 0; k < 2; k++)
    free(op->cp[k]), free(op->ri[k]), free(op->val[k]);
  memset(op, 0, sizeof *op);
}

/* Compressed columns of the n x n column-major M (its exact nonzeros). */
static int to_csc(const double *M, int n, int **cp, int **ri, double **val) {
  size_t nnz = 0, nn = (size_t)n * (size_t)n;
  for (size_t k = 0; k < nn; k++)
    nnz += M[k] != 0;
  *cp = malloc(((size_t)n + 1) * sizeof **cp);
  *ri = malloc((nnz ? nnz : 1) * sizeof **ri);
  *val = malloc((nnz ? nnz : 1) * sizeof **val);
  if (!*cp || !*ri || !*val)
    return GP_ENOMEM;
  size_t q = 0;
  for (int j = 0; j < n; j++) {
    (*cp)[j] = (int)q;
    const double *c = M + (size_t)j * n;
    for (int i = 0; i < n; i++)
      if (c[i] != 0)
        (*ri)[q] = i, (*val)[q++] = c[i];
  }
  (*cp)[n] = (int)q;
  return GP_OK;
}

/* Number of exact nonzeros of M, stopping once it exceeds cap. */
static size_t count_nz(const double *M, int n, size_t cap) {
  size_t nnz = 0;
  for (int j = 0; j < n && nnz <= cap; j++) {
    const double *c = M + (size_t)j * n;
    for (int i = 0; i < n; i++)
      nnz += c[i] != 0;
  }
  return nnz;
}

/* Bandwidths (lower, upper) of the union of the patterns under iperm. */
static void perm_bandwidth(const gp_band_op *op, const int *iperm, int *kl, int *ku) {
  int l = 0, u = 0;
  for (int k = 0; k < 2; k++)
    for (int j = 0; j < op->n; j++)
      for (int q = op->cp[k][j]; q < op->cp[k][j + 1]; q++) {
        int d = (iperm ? iperm[op->ri[k][q]] - iperm[j] : op->ri[k][q] - j);
        if (d > l)
          l = d;
        if (-d > u)
          u = -d;
      }
  *kl = l, *ku = u;
}

/* Breadth-first search from s over the nodes whose mark is not stamp
 * (neighbour lists are sorted by increasing degree); appends to out,
 * returns the count, the start of the last level in *last and the number
 * of levels in *levels. */
static int bfs(int s, const int *xadj, const int *adj, int *mark, int stamp, int *out, int *last, int *levels) {
  int head = 0, tail = 0, level_end = 1;
  out[tail++] = s;
  mark[s] = stamp;
  *last = 0, *levels = 1;
  while (head < tail) {
    if (head == level_end) {
      *last = head, (*levels)++;
      level_end = tail;
    }
    int v = out[head++];
    for (int k = xadj[v]; k < xadj[v + 1]; k++) {
      int w = adj[k];
      if (mark[w] != stamp)
        mark[w] = stamp, out[tail++] = w;
    }
  }
  return tail;
}

/* Insertion sort of a (short) neighbour list by degree, then index. */
static void sort_by_degree(int *a, int m, const int *deg) {
  for (int i = 1; i < m; i++) {
    int x = a[i], j = i - 1;
    while (j >= 0 && (deg[a[j]] > deg[x] || (deg[a[j]] == deg[x] && a[j] > x)))
      a[j + 1] = a[j], j--;
    a[j + 1] = x;
  }
}

/* Reverse Cuthill-McKee ordering of the symmetrised graph of A and B. */
static int rcm(gp_band_op *op, int *perm) {
  int n = op->n;
  size_t ne = 0;
  for (int k = 0; k < 2; k++)
    ne += (size_t)op->cp[k][n];
  int *xadj = calloc((size_t)n + 1, sizeof *xadj), *adj = malloc(2 * (ne ? ne : 1) * sizeof *adj),
      *deg = calloc((size_t)n, sizeof *deg), *mark = calloc((size_t)n, sizeof *mark),
      *tmp = malloc((size_t)n * sizeof *tmp), *fill = malloc((size_t)n * sizeof *fill);
  int st = GP_OK;
  if (!xadj || !adj || !deg || !mark || !tmp || !fill) {
    st = GP_ENOMEM;
    goto out;
  }
  for (int k = 0; k < 2; k++)
    for (int j = 0; j < n; j++)
      for (int q = op->cp[k][j]; q < op->cp[k][j + 1]; q++)
        if (op->ri[k][q] != j)
          deg[j]++, deg[op->ri[k][q]]++;
  for (int i = 0; i < n; i++)
    xadj[i + 1] = xadj[i] + deg[i];
  memcpy(fill, xadj, (size_t)n * sizeof *fill);
  for (int k = 0; k < 2; k++)
    for (int j = 0; j < n; j++)
      for (int q = op->cp[k][j]; q < op->cp[k][j + 1]; q++) {
        int i = op->ri[k][q];
        if (i != j)
          adj[fill[j]++] = i, adj[fill[i]++] = j;
      }
  for (int i = 0; i < n; i++)
    sort_by_degree(adj + xadj[i], xadj[i + 1] - xadj[i], deg);
  int cnt = 0, stamp = 0;
  for (;;) {
    int s = -1;
    for (int i = 0; i < n; i++)
      if (mark[i] >= 0 && (s < 0 || deg[i] < deg[s]))
        s = i;
    if (s < 0)
      break;
    /* Pseudo-peripheral start: the least-degree node of the last level, while the depth grows. */
    int depth = 0, last, levels;
    for (int it = 0; it < 8; it++) {
      int m = bfs(s, xadj, adj, mark, ++stamp, tmp, &last, &levels);
      for (int k = 0; k < m; k++) /* unmark: only the final search below claims nodes */
        mark[tmp[k]] = 0;
      if (levels <= depth)
        break;
      depth = levels;
      int best = tmp[last];
      for (int k = last; k < m; k++)
        if (deg[tmp[k]] < deg[best])
          best = tmp[k];
      if (best == s)
        break;
      s = best;
    }
    cnt += bfs(s, xadj, adj, mark, -1, perm + cnt, &last, &levels); /* -1: claimed for good */
  }
  for (int i = 0; i < n / 2; i++) { /* reverse */
    int t = perm[i];
    perm[i] = perm[n - 1 - i], perm[n - 1 - i] = t;
  }
out:
  free(xadj), free(adj), free(deg), free(mark), free(tmp), free(fill);
  return st;
}

int gp_band_plan(const gp_spectrum_system *s, gp_band_op *op) {
  memset(op, 0, sizeof *op);
  int n = s->dim;
  /* Dense pencils (the cosine basis with unequal moduli) stay dense: not
   * worth compressing beyond an eighth of the entries. */
  size_t cap = (size_t)n * (size_t)n / 16;
  if (n < 16 || count_nz(s->A, n, cap) > cap || count_nz(s->B, n, cap) > cap)
    return GP_OK;
  op->n = n;
  op->sym = s->symmetric;
  op->perm = malloc((size_t)n * sizeof *op->perm);
  op->iperm = malloc((size_t)n * sizeof *op->iperm);
  op->w = malloc((size_t)n * sizeof *op->w);
  if (!op->perm || !op->iperm || !op->w || to_csc(s->A, n, &op->cp[0], &op->ri[0], &op->val[0]) ||
      to_csc(s->B, n, &op->cp[1], &op->ri[1], &op->val[1]) || rcm(op, op->perm)) {
    gp_band_free(op);
    return gp_error(GP_ENOMEM, "spectrum: no memory for the band ordering (dimension %d)", n);
  }
  for (int i = 0; i < n; i++)
    op->iperm[op->perm[i]] = i;
  int kl0, ku0, kl1, ku1;
  perm_bandwidth(op, NULL, &kl0, &ku0);
  perm_bandwidth(op, op->iperm, &kl1, &ku1);
  int w0 = op->sym ? ku0 : kl0 + ku0, w1 = op->sym ? ku1 : kl1 + ku1;
  if (w0 <= w1) { /* the natural order is as good (the diagonal cosine pencils) */
    for (int i = 0; i < n; i++)
      op->perm[i] = op->iperm[i] = i;
    kl1 = kl0, ku1 = ku0, w1 = w0;
  }
  if (op->sym)
    kl1 = ku1 = kl1 > ku1 ? kl1 : ku1;
  op->kl = kl1, op->ku = ku1;
  op->banded = 8 * w1 < n;
  op->ldab = op->sym ? ku1 + 1 : 2 * kl1 + ku1 + 1;
  return GP_OK;
}

int gp_band_factor(gp_band_op *op, double sigma, int *info_out) {
  int n = op->n, ldab = op->ldab, kl = op->kl, ku = op->ku;
  free(op->AB), free(op->piv);
  op->AB = calloc((size_t)ldab * (size_t)n, sizeof *op->AB);
  op->piv = op->sym ? NULL : malloc((size_t)n * sizeof *op->piv);
  if (!op->AB || (!op->sym && !op->piv))
    return gp_error(GP_ENOMEM, "spectrum: no memory for the band factorisation (dimension %d)", n);
  /* symmetric: sigma B - A (upper band); general: A - sigma B. */
  for (int k = 0; k < 2; k++) {
    double f = op->sym ? (k ? sigma : -1.0) : (k ? -sigma : 1.0);
    for (int j = 0; j < n; j++)
      for (int q = op->cp[k][j]; q < op->cp[k][j + 1]; q++) {
        int pi = op->iperm[op->ri[k][q]], pj = op->iperm[j];
        if (op->sym && pi > pj)
          continue;
        op->AB[(size_t)pj * ldab + (size_t)((op->sym ? ku : kl + ku) + pi - pj)] += f * op->val[k][q];
      }
  }
  lapack_int info = op->sym ? LAPACKE_dpbtrf(LAPACK_COL_MAJOR, 'U', n, ku, op->AB, ldab)
                            : LAPACKE_dgbtrf(LAPACK_COL_MAJOR, n, n, kl, ku, op->AB, ldab, op->piv);
  *info_out = (int)info;
  return GP_OK;
}

void gp_band_solve(gp_band_op *op, double *y) {
  int n = op->n;
  double *w = op->w;
  for (int k = 0; k < n; k++)
    w[k] = y[op->perm[k]];
  if (op->sym)
    LAPACKE_dpbtrs_work(LAPACK_COL_MAJOR, 'U', n, op->ku, 1, op->AB, op->ldab, w, n);
  else
    LAPACKE_dgbtrs_work(LAPACK_COL_MAJOR, 'N', n, op->kl, op->ku, 1, op->AB, op->ldab, op->piv, w, n);
  for (int k = 0; k < n; k++)
    y[op->perm[k]] = w[k];
}

/* y = M x (which = 0: A, 1: B); absolute values of M and x with abs. */
static void csc_mv(const gp_band_op *op, int which, const double *x, double *y, int abs) {
  int n = op->n;
  memset(y, 0, (size_t)n * sizeof *y);
  const int *cp = op->cp[which], *ri = op->ri[which];
  const double *v = op->val[which];
  for (int j = 0; j < n; j++) {
    double xj = abs ? fabs(x[j]) : x[j];
    for (int q = cp[j]; q < cp[j + 1]; q++)
      y[ri[q]] += (abs ? fabs(v[q]) : v[q]) * xj;
  }
}

void gp_band_mv(const gp_band_op *op, int which, const double *x, double *y) { csc_mv(op, which, x, y, 0); }

double gp_band_fnorm(const gp_band_op *op, int which) {
  const double *v = op->val[which];
  int nnz = op->cp[which][op->n];
  double amax = 0;
  for (int q = 0; q < nnz; q++)
    amax = fmax(amax, fabs(v[q]));
  if (amax == 0 || !isfinite(amax))
    return amax;
  double ssq = 0;
  for (int q = 0; q < nnz; q++)
    ssq += (v[q] / amax) * (v[q] / amax);
  return amax * sqrt(ssq);
}

double gp_band_residual(const gp_band_op *op, double nA, double nB, double mr, double mi, const double *xr,
                        const double *xi, double *work) {
  int n = op->n;
  double *axr = work, *bxr = work + n, *axi = work + 2 * n, *bxi = work + 3 * n;
  csc_mv(op, 0, xr, axr, 0);
  csc_mv(op, 1, xr, bxr, 0);
  if (xi) {
    csc_mv(op, 0, xi, axi, 0);
    csc_mv(op, 1, xi, bxi, 0);
  }
  return gp_spectrum_residual_from(n, axr, bxr, axi, bxi, nA, nB, mr, mi, xr, xi);
}

double gp_band_cond_sym(const gp_band_op *op, const double *x, double *work) {
  int n = op->n;
  double *ax = work, *bx = work + n, *aa = work + 2 * n, *ab = work + 3 * n;
  csc_mv(op, 0, x, ax, 0);
  csc_mv(op, 1, x, bx, 0);
  csc_mv(op, 0, x, aa, 1);
  csc_mv(op, 1, x, ab, 1);
  double sa = 0, sb = 0, xa = 0, xb = 0;
  for (int i = 0; i < n; i++) {
    sa += fabs(x[i]) * aa[i], sb += fabs(x[i]) * ab[i];
    xa += x[i] * ax[i], xb += x[i] * bx[i];
  }
  return sa / fabs(xa) + sb / fabs(xb);
}

/* ---- complex shifts: F = A - sigma B with sigma = sr + i si (LU, zgbtrf) ---- */

int gp_band_factor_z(gp_band_op *op, double sr, double si, int *info_out) {
  int n = op->n, kl = op->kl, ku = op->ku, ldab = 2 * kl + ku + 1;
  free(op->ABz), free(op->pivz);
  op->ABz = calloc((size_t)ldab * (size_t)n, sizeof *op->ABz);
  op->pivz = malloc((size_t)n * sizeof *op->pivz);
  op->wz = op->wz ? op->wz : malloc((size_t)n * sizeof *op->wz);
  if (!op->ABz || !op->pivz || !op->wz)
    return gp_error(GP_ENOMEM, "spectrum: no memory for the complex band factorisation (dimension %d)", n);
  for (int k = 0; k < 2; k++)
    for (int j = 0; j < n; j++)
      for (int q = op->cp[k][j]; q < op->cp[k][j + 1]; q++) {
        int pi = op->iperm[op->ri[k][q]], pj = op->iperm[j];
        double v = op->val[k][q];
        op->ABz[(size_t)pj * ldab + (size_t)(kl + ku + pi - pj)] += k ? -(sr + I * si) * v : v;
      }
  *info_out = (int)LAPACKE_zgbtrf(LAPACK_COL_MAJOR, n, n, kl, ku, op->ABz, ldab, op->pivz);
  return GP_OK;
}

void gp_band_solve_z(gp_band_op *op, double complex *y) {
  int n = op->n;
  double complex *w = op->wz;
  for (int k = 0; k < n; k++)
    w[k] = y[op->perm[k]];
  LAPACKE_zgbtrs_work(LAPACK_COL_MAJOR, 'N', n, op->kl, op->ku, 1, op->ABz, 2 * op->kl + op->ku + 1, op->pivz, w, n);
  for (int k = 0; k < n; k++)
    y[op->perm[k]] = w[k];
}

void gp_band_mv_z(const gp_band_op *op, int which, const double complex *x, double complex *y) {
  int n = op->n;
  memset(y, 0, (size_t)n * sizeof *y);
  const int *cp = op->cp[which], *ri = op->ri[which];
  const double *v = op->val[which];
  for (int j = 0; j < n; j++)
    for (int q = cp[j]; q < cp[j + 1]; q++)
      y[ri[q]] += v[q] * x[j];
}

/* ---- the rounding bound of an eigenvalue of a general pencil (dense.c's gp_spectrum_cond_from) ---- */

int gp_band_cond_gen(const gp_band_op *op, double mr, double mi, double *cond) {
  int n = op->n, kl = op->kl, ku = op->ku, ldab = 2 * kl + ku + 1;
  double complex *F = calloc((size_t)ldab * (size_t)n, sizeof *F), *v = malloc(3 * (size_t)n * sizeof *v);
  lapack_int *piv = malloc((size_t)n * sizeof *piv);
  double *w = malloc(10 * (size_t)n * sizeof *w);
  int st = GP_OK;
  if (!F || !v || !piv || !w) {
    st = gp_error(GP_ENOMEM, "spectrum: no memory for the rounding bound (dimension %d)", n);
    goto out;
  }
  /* P (A - mu B) P' in band form, LU; an exactly singular one at mu (1 + 4 eps) */
  for (int tries = 0;; tries++) {
    memset(F, 0, (size_t)ldab * (size_t)n * sizeof *F);
    for (int k = 0; k < 2; k++)
      for (int j = 0; j < n; j++)
        for (int q = op->cp[k][j]; q < op->cp[k][j + 1]; q++) {
          int pi = op->iperm[op->ri[k][q]], pj = op->iperm[j];
          double val = op->val[k][q];
          F[(size_t)pj * ldab + (size_t)(kl + ku + pi - pj)] += k ? -(mr + I * mi) * val : val;
        }
    lapack_int info = LAPACKE_zgbtrf(LAPACK_COL_MAJOR, n, n, kl, ku, F, ldab, piv);
    if (info == 0)
      break;
    if (info < 0 || tries == 2) {
      st = gp_error(GP_ELAPACK, "spectrum: zgbtrf at mu = %g%+gi failed (info = %d)", mr, mi, (int)info);
      goto out;
    }
    mr *= 1 + 4 * DBL_EPSILON, mi *= 1 + 4 * DBL_EPSILON;
  }
  /* x: (A - mu B) x <- B x; y: (A - mu B)^H y <- B' y; three steps each from a fixed start, in band order */
  double complex *x = v, *y = v + n, *t = v + 2 * n;
  for (int pass = 0; pass < 2; pass++) {
    double complex *z = pass ? y : x;
    for (int i = 0; i < n; i++)
      z[i] = 0.5 + 0.5 * sin(1.0 + i);
    for (int it = 0; it < 3; it++) {
      /* t = B z (pass 0) or B' z (pass 1), in the original order, then permuted */
      memset(t, 0, (size_t)n * sizeof *t);
      for (int j = 0; j < n; j++)
        for (int q = op->cp[1][j]; q < op->cp[1][j + 1]; q++) {
          int i = op->ri[1][q];
          if (pass)
            t[op->iperm[j]] += op->val[1][q] * z[op->iperm[i]];
          else
            t[op->iperm[i]] += op->val[1][q] * z[op->iperm[j]];
        }
      LAPACKE_zgbtrs_work(LAPACK_COL_MAJOR, pass ? 'C' : 'N', n, kl, ku, 1, F, ldab, piv, t, n);
      double sc = 0;
      for (int i = 0; i < n; i++)
        sc = fmax(sc, cabs(t[i]));
      if (!(sc > 0) || !isfinite(sc)) {
        st = gp_error(GP_ELAPACK, "spectrum: inverse iteration at mu = %g%+gi broke down", mr, mi);
        goto out;
      }
      for (int i = 0; i < n; i++)
        z[i] = t[i] / sc;
    }
  }
  /* back to the original order (z[iperm[i]] is unknown i) and the products */
  double *xr = w, *xi = w + n, *yr = w + 2 * n, *yi = w + 3 * n, *axr = w + 4 * n, *axi = w + 5 * n, *bxr = w + 6 * n,
         *bxi = w + 7 * n, *aax = w + 8 * n, *abx = w + 9 * n;
  for (int i = 0; i < n; i++) {
    double complex a = x[op->iperm[i]], b = y[op->iperm[i]];
    xr[i] = creal(a), xi[i] = cimag(a), yr[i] = creal(b), yi[i] = cimag(b);
  }
  csc_mv(op, 0, xr, axr, 0), csc_mv(op, 0, xi, axi, 0), csc_mv(op, 1, xr, bxr, 0), csc_mv(op, 1, xi, bxi, 0);
  double *ax = (double *)t; /* |x|, in t's storage */
  for (int i = 0; i < n; i++)
    ax[i] = hypot(xr[i], xi[i]);
  csc_mv(op, 0, ax, aax, 1), csc_mv(op, 1, ax, abx, 1);
  *cond = gp_spectrum_cond_from(n, mr, mi, axr, axi, bxr, bxi, aax, abx, yr, yi);
out:
  free(F), free(v), free(piv), free(w);
  return st;
}
