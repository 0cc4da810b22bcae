/*
 * dense.c - dense solution of the Galerkin pencil with LAPACKE, and the
 * per-eigenvalue certificate shared by every solver.
 *
 * Symmetric-definite pencils (imposed stress): dsygvd, itype 1 (Cholesky
 * reduction of B, divide and conquer; Anderson et al., LAPACK Users' Guide,
 * 3rd ed., Sec. 2.3.5.1).  General pencils (active model): dggev (QZ;
 * Golub and Van Loan, Matrix Computations, 4th ed., Sec. 7.7).  The
 * certificate is the backward error of an eigenpair of the pencil,
 *   eta(x, mu) = ||A x - mu B x|| / ((||A|| + |mu| ||B||) ||x||)
 * (Higham and Higham, SIAM J. Matrix Anal. Appl. 20 (1998) 493, Thm. 2.1,
 * with Frobenius norms), computed against the original matrices.
 */
#include <cblas.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"
#include "spectrum/spectrum_impl.h"

double gp_spectrum_fnorm(const double *M, int n) {
  /* Scaled sum of squares (no overflow). */
  double scale = 0, ssq = 1;
  size_t nn = (size_t)n * (size_t)n;
  for (size_t k = 0; k < nn; k++) {
    double a = fabs(M[k]);
    if (a == 0)
      continue;
    if (scale < a) {
      ssq = 1 + ssq * (scale / a) * (scale / a);
      scale = a;
    } else {
      ssq += (a / scale) * (a / scale);
    }
  }
  return scale * sqrt(ssq);
}

double gp_spectrum_residual(const double *A, const double *B, int n, double nA, double nB, double mr, double mi,
                            const double *xr, const double *xi, double *work) {
  double *axr = work, *bxr = work + n, *axi = work + 2 * n, *bxi = work + 3 * n;
  cblas_dgemv(CblasColMajor, CblasNoTrans, n, n, 1.0, A, n, xr, 1, 0.0, axr, 1);
  cblas_dgemv(CblasColMajor, CblasNoTrans, n, n, 1.0, B, n, xr, 1, 0.0, bxr, 1);
  if (xi) {
    cblas_dgemv(CblasColMajor, CblasNoTrans, n, n, 1.0, A, n, xi, 1, 0.0, axi, 1);
    cblas_dgemv(CblasColMajor, CblasNoTrans, n, n, 1.0, B, n, xi, 1, 0.0, bxi, 1);
  }
  double rr = 0, xx = 0;
  for (int k = 0; k < n; k++) {
    double re = axr[k] - mr * bxr[k], im = -mi * bxr[k];
    xx += xr[k] * xr[k];
    if (xi) {
      re += mi * bxi[k];
      im += axi[k] - mr * bxi[k];
      xx += xi[k] * xi[k];
    }
    rr += re * re + im * im;
  }
  double den = (nA + hypot(mr, mi) * nB) * sqrt(xx);
  return den > 0 ? sqrt(rr) / den : INFINITY;
}

double gp_spectrum_cond_sym(const double *A, const double *B, int n, const double *x) {
  double aa = 0, xa = 0, bb = 0, xb = 0;
  for (int j = 0; j < n; j++) {
    double sa = 0, sb = 0, ta = 0, tb = 0;
    const double *Aj = A + (size_t)j * n, *Bj = B + (size_t)j * n;
    for (int i = 0; i < n; i++) {
      sa += fabs(Aj[i] * x[i]), ta += Aj[i] * x[i];
      sb += fabs(Bj[i] * x[i]), tb += Bj[i] * x[i];
    }
    aa += sa * fabs(x[j]), xa += ta * x[j];
    bb += sb * fabs(x[j]), xb += tb * x[j];
  }
  return aa / fabs(xa) + bb / fabs(xb);
}

static int cmp_eig(const void *pa, const void *pb) {
  const gp_spectrum_eig *a = pa, *b = pb;
  if (a->re != b->re)
    return a->re > b->re ? -1 : 1;
  if (a->im != b->im)
    return a->im > b->im ? -1 : 1;
  return 0;
}

void gp_spectrum_sort(gp_spectrum_eig *e, int n) { qsort(e, (size_t)n, sizeof *e, cmp_eig); }

/* Index sort for the dggev output (re descending, im descending). */
typedef struct idx_eig {
  double re, im;
  int col; /* column of VR holding the real part */
  int conj; /* 0 real, +1 first of a pair (imag part in col + 1), -1 second (imag part -col(+1)) */
} idx_eig;

static int cmp_idx(const void *pa, const void *pb) {
  const idx_eig *a = pa, *b = pb;
  if (a->re != b->re)
    return a->re > b->re ? -1 : 1;
  if (a->im != b->im)
    return a->im > b->im ? -1 : 1;
  return 0;
}

int gp_spectrum_solve_dense(const gp_spectrum_system *s, int K, gp_spectrum_eig *out, int *nout) {
  return gp_spectrum_solve_dense_form(s, K, GP_DENSE_INVERTED, out, nout);
}

int gp_spectrum_solve_dense_form(const gp_spectrum_system *s, int K, gp_dense_form form, gp_spectrum_eig *out,
                                 int *nout) {
  int n = s->dim;
  size_t nn = (size_t)n * (size_t)n;
  if (K < 1)
    return gp_error(GP_EINVAL, "spectrum: number of modes K = %d must be >= 1", K);
  double nA = gp_spectrum_fnorm(s->A, n), nB = gp_spectrum_fnorm(s->B, n);
  double *a = malloc(nn * sizeof *a), *b = malloc(nn * sizeof *b), *work = malloc(8 * (size_t)n * sizeof *work);
  if (!a || !b || !work) {
    free(a), free(b), free(work);
    return gp_error(GP_ENOMEM, "spectrum: no memory for the dense solve (dimension %d needs %.3g GB)", n,
                    2.0 * (double)nn * 8 / 1e9);
  }
  int st = GP_OK;
  if (s->symmetric) {
    double *w = work + 4 * n;
    lapack_int info = 1;
    int inv = form == GP_DENSE_INVERTED;
    if (inv) { /* B x = theta K_E x, theta = -1/mu > 0 */
      memcpy(a, s->B, nn * sizeof *a);
      for (size_t k = 0; k < nn; k++)
        b[k] = -s->A[k];
      info = LAPACKE_dsygvd(LAPACK_COL_MAJOR, 1, 'V', 'U', n, a, n, b, n, w);
      if (info != 0) /* -A not numerically positive definite: fall back to the direct form */
        inv = 0;
      else
        for (int j = 0; j < n; j++)
          w[j] = -1.0 / w[j]; /* ascending theta > 0 gives ascending mu < 0 */
    }
    if (!inv) {
      memcpy(a, s->A, nn * sizeof *a);
      memcpy(b, s->B, nn * sizeof *b);
      info = LAPACKE_dsygvd(LAPACK_COL_MAJOR, 1, 'V', 'U', n, a, n, b, n, w);
    }
    if (info != 0) {
      st = gp_error(GP_ELAPACK,
                    info > n ? "spectrum: dsygvd: B is not positive definite (leading minor %d); the basis is "
                               "degenerate"
                             : "spectrum: dsygvd failed to converge (info = %d)",
                    (int)(info > n ? info - n : info));
    } else {
      int k = 0;
      double rho = fmax(fabs(w[0]), fabs(w[n - 1]));
      for (int j = n - 1; j >= 0 && k < K; j--, k++) {
        out[k].re = w[j];
        out[k].im = 0;
        out[k].drift = NAN;
        out[k].resolved = 0;
        out[k].residual = gp_spectrum_residual(s->A, s->B, n, nA, nB, w[j], 0, a + (size_t)j * n, NULL, work);
        /* Direct form: dsygvd's error is absolute, ~ DBL_EPSILON max|mu|. */
        out[k].cond = gp_spectrum_cond_sym(s->A, s->B, n, a + (size_t)j * n) + (inv ? 0.0 : rho / fabs(w[j]));
      }
      *nout = k;
    }
  } else {
    memcpy(a, s->A, nn * sizeof *a);
    memcpy(b, s->B, nn * sizeof *b);
    double *ar = malloc(3 * (size_t)n * sizeof *ar), *vr = malloc(nn * sizeof *vr);
    idx_eig *ix = malloc((size_t)n * sizeof *ix);
    if (!ar || !vr || !ix) {
      free(ar), free(vr), free(ix), free(a), free(b), free(work);
      return gp_error(GP_ENOMEM, "spectrum: no memory for dggev eigenvectors (dimension %d)", n);
    }
    double *ai = ar + n, *be = ar + 2 * n;
    lapack_int info = LAPACKE_dggev(LAPACK_COL_MAJOR, 'N', 'V', n, a, n, b, n, ar, ai, be, NULL, 1, vr, n);
    if (info != 0) {
      st = gp_error(GP_ELAPACK, "spectrum: dggev failed (info = %d: %s)", (int)info,
                    info <= n ? "the QZ iteration failed" : "an error in dhgeqz/dtgevc");
    } else {
      int m = 0;
      for (int j = 0; j < n; j++) {
        if (!(be[j] > 0) && !(be[j] < 0)) {
          st = gp_error(GP_ELAPACK, "spectrum: dggev returned an infinite eigenvalue (beta = 0); B is singular");
          break;
        }
        ix[m].re = ar[j] / be[j];
        ix[m].im = ai[j] / be[j];
        if (ai[j] != 0) {
          /* Pair: columns j (real part) and j + 1 (imaginary part) for eigenvalue j; j + 1 is the conjugate. */
          ix[m].col = j;
          ix[m].conj = ai[j] / be[j] > 0 ? 1 : -1;
          m++;
          ix[m].re = ix[m - 1].re; /* exact conjugates: one real part for the pair */
          ix[m].im = -ix[m - 1].im;
          ix[m].col = j;
          ix[m].conj = -ix[m - 1].conj;
          m++;
          j++;
        } else {
          ix[m].col = j;
          ix[m].conj = 0;
          m++;
        }
      }
      if (!st) {
        if (s->extra_neutral) { /* drop the exact neutral mode: the eigenvalue nearest 0 */
          int jmin = 0;
          for (int j = 1; j < m; j++)
            if (hypot(ix[j].re, ix[j].im) < hypot(ix[jmin].re, ix[jmin].im))
              jmin = j;
          ix[jmin] = ix[--m];
        }
        qsort(ix, (size_t)m, sizeof *ix, cmp_idx);
        int k = 0;
        double *xi = work + 4 * n;
        for (int j = 0; j < m && k < K; j++, k++) {
          out[k].re = ix[j].re;
          out[k].im = ix[j].im;
          out[k].drift = NAN;
          out[k].resolved = 0;
          out[k].cond = NAN;
          const double *xr = vr + (size_t)ix[j].col * n;
          const double *xim = NULL;
          if (ix[j].conj) {
            /* VR(:, col) + i VR(:, col + 1) belongs to the eigenvalue whose im has the sign of ai[col]. */
            double sgn = (ai[ix[j].col] > 0) == (ix[j].im > 0) ? 1.0 : -1.0;
            for (int r = 0; r < n; r++)
              xi[r] = sgn * vr[(size_t)(ix[j].col + 1) * n + r];
            xim = xi;
          }
          out[k].residual = gp_spectrum_residual(s->A, s->B, n, nA, nB, ix[j].re, ix[j].im, xr, xim, work);
        }
        *nout = k;
      }
    }
    free(ar), free(vr), free(ix);
  }
  free(a), free(b), free(work);
  return st;
}
