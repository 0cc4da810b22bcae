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
#include <complex.h>
#include <lapacke.h>
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"
#include "spectrum/sort.h"
#include "spectrum/spectrum_impl.h"

double gp_spectrum_fnorm(const double *M, int n) {
  /* One pass of plain squares; only if that overflowed or lost the small
   * entries to underflow (largest entry outside [2^-500, 2^500]) a second
   * pass scaled by a power of two near the largest entry (exact scaling). */
  size_t nn = (size_t)n * (size_t)n;
  double amax = 0, ssq = 0;
  for (size_t k = 0; k < nn; k++) {
    double a = fabs(M[k]);
    amax = a > amax ? a : amax;
    ssq += a * a;
  }
  if (amax == 0 || (amax < 0x1p500 && amax > 0x1p-500) || !isfinite(amax))
    return isnan(ssq) ? ssq : amax == 0 ? 0.0 : isfinite(amax) ? sqrt(ssq) : amax;
  int ex;
  frexp(amax, &ex);
  double sc = ldexp(1.0, -ex);
  ssq = 0;
  for (size_t k = 0; k < nn; k++) {
    double a = M[k] * sc;
    ssq += a * a;
  }
  return sqrt(ssq) / sc;
}

/* Fortran BLAS (OpenBLAS); the hidden length of the character argument last. */
extern void dgemv_(const char *trans, const int *m, const int *n, const double *alpha, const double *a, const int *lda,
                   const double *x, const int *incx, const double *beta, double *y, const int *incy, size_t trans_len);

void gp_spectrum_gemv(int n, const double *M, const double *x, double *y) {
  const int one = 1;
  const double alpha = 1.0, beta = 0.0;
  dgemv_("N", &n, &n, &alpha, M, &n, x, &one, &beta, y, &one, 1);
}

/* y = M' x. */
static void gemv_t(int n, const double *M, const double *x, double *y) {
  const int one = 1;
  const double alpha = 1.0, beta = 0.0;
  dgemv_("T", &n, &n, &alpha, M, &n, x, &one, &beta, y, &one, 1);
}

void gp_spectrum_bandwidth(const double *M, int n, int *kl, int *ku) {
  int l = 0, u = 0;
  for (int j = 0; j < n; j++) {
    const double *c = M + (size_t)j * n;
    int first = 0, last = n - 1;
    while (first < j && c[first] == 0)
      first++;
    while (last > j && c[last] == 0)
      last--;
    if (j - first > u)
      u = j - first;
    if (last - j > l)
      l = last - j;
  }
  *kl = l, *ku = u;
}

double gp_spectrum_residual_from(int n, const double *axr, const double *bxr, const double *axi, const double *bxi,
                                 double nA, double nB, double mr, double mi, const double *xr, const double *xi) {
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

double gp_spectrum_residual(const double *A, const double *B, int n, double nA, double nB, double mr, double mi,
                            const double *xr, const double *xi, double *work) {
  double *axr = work, *bxr = work + n, *axi = work + 2 * n, *bxi = work + 3 * n;
  gp_spectrum_gemv(n, A, xr, axr);
  gp_spectrum_gemv(n, B, xr, bxr);
  if (xi) {
    gp_spectrum_gemv(n, A, xi, axi);
    gp_spectrum_gemv(n, B, xi, bxi);
  }
  return gp_spectrum_residual_from(n, axr, bxr, axi, bxi, nA, nB, mr, mi, xr, xi);
}

extern void dgemm_(const char *ta, const char *tb, const int *m, const int *n, const int *k, const double *alpha,
                   const double *a, const int *lda, const double *b, const int *ldb, const double *beta, double *c,
                   const int *ldc, size_t la, size_t lb);

int gp_spectrum_certify_sym(const double *A, const double *B, int n, double nA, double nB, int K, const double *mu,
                            const double *Z, gp_spectrum_eig *out) {
  double *w = malloc(4 * (size_t)n * (size_t)K * sizeof *w);
  if (!w)
    return gp_error(GP_ENOMEM, "spectrum: no memory for the certificates (dimension %d, %d modes)", n, K);
  double *AZ = w, *BZ = w + (size_t)n * K, *aA = w + 2 * (size_t)n * K, *aB = w + 3 * (size_t)n * K;
  const double one = 1, zero = 0;
  /* One pass over A and one over B for all K vectors (BLAS 3). */
  dgemm_("N", "N", &n, &K, &n, &one, A, &n, Z, &n, &zero, AZ, &n, 1, 1);
  dgemm_("N", "N", &n, &K, &n, &one, B, &n, Z, &n, &zero, BZ, &n, 1, 1);
  /* |A||x| and |B||x| for all K vectors in one more pass over each. */
  memset(aA, 0, 2 * (size_t)n * K * sizeof *aA);
  for (int j = 0; j < n; j++) {
    const double *Aj = A + (size_t)j * n, *Bj = B + (size_t)j * n;
    for (int k = 0; k < K; k++) {
      double zj = fabs(Z[(size_t)k * n + j]), *ca = aA + (size_t)k * n, *cb = aB + (size_t)k * n;
      for (int i = 0; i < n; i++) {
        ca[i] += fabs(Aj[i]) * zj;
        cb[i] += fabs(Bj[i]) * zj;
      }
    }
  }
  for (int k = 0; k < K; k++) {
    const double *x = Z + (size_t)k * n, *ax = AZ + (size_t)k * n, *bx = BZ + (size_t)k * n;
    double rr = 0, xx = 0, xa = 0, xb = 0, aa = 0, bb = 0;
    for (int i = 0; i < n; i++) {
      double r = ax[i] - mu[k] * bx[i];
      rr += r * r, xx += x[i] * x[i];
      xa += x[i] * ax[i], xb += x[i] * bx[i];
      aa += fabs(x[i]) * aA[(size_t)k * n + i], bb += fabs(x[i]) * aB[(size_t)k * n + i];
    }
    double den = (nA + fabs(mu[k]) * nB) * sqrt(xx);
    out[k].residual = den > 0 ? sqrt(rr) / den : INFINITY;
    out[k].cond = aa / fabs(xa) + bb / fabs(xb);
  }
  free(w);
  return GP_OK;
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

/* The rounding bound of an eigenvalue mu of a general pencil, from its right vector x and left vector y
 * (y^H A = mu y^H B), in units of DBL_EPSILON relative to |mu| (as cond of a symmetric pencil):
 *   (|y|'|A||x| + |mu| |y|'|B||x|) / (|mu| |y^H B x|)   the componentwise condition of mu under relative
 *                                                       perturbations of the entries (their assembly's rounding;
 *                                                       Higham and Higham, SIAM J. Matrix Anal. Appl. 20 (1998)
 *                                                       493, Sec. 3), plus
 *   |y^H (A x - mu B x)| / (|mu| |y^H B x|) / (8 DBL_EPSILON)
 * the first-order distance from mu to the assembled pencil's eigenvalue (exact where x is its eigenvector:
 * then A x - mu B x = (mu0 - mu) B x), counted twice by the caller's 16 DBL_EPSILON (1 + cond).  The second
 * term is what the solver's own error leaves: QZ returned mu 1.8e-11 off (relative) at c = 1 - 1e-5 (kappa 1,
 * rho_hat 1.7, rho0 0.9, cosine N = 128) for a normwise residual 1.6e-28, the eigenvalue being ~1e16 times as
 * sensitive to normwise perturbations.  From the products A x, B x, |A||x|, |B||x| (axi, bxi, xi-parts and
 * yi NULL for real ones). */
double gp_spectrum_cond_from(int n, double mr, double mi, const double *axr, const double *axi, const double *bxr,
                             const double *bxi, const double *aax, const double *abx, const double *yr,
                             const double *yi) {
  double s1r = 0, s1i = 0, s2r = 0, s2i = 0, a1 = 0, b1 = 0;
  for (int i = 0; i < n; i++) {
    double ai = axi ? axi[i] : 0, bi = bxi ? bxi[i] : 0, vi = yi ? yi[i] : 0;
    double rr = axr[i] - (mr * bxr[i] - mi * bi), ri = ai - (mr * bi + mi * bxr[i]);
    s1r += yr[i] * rr + vi * ri, s1i += yr[i] * ri - vi * rr;
    s2r += yr[i] * bxr[i] + vi * bi, s2i += yr[i] * bi - vi * bxr[i];
    double ay = hypot(yr[i], vi);
    a1 += ay * aax[i], b1 += ay * abx[i];
  }
  double amu = hypot(mr, mi), den = amu * hypot(s2r, s2i);
  if (!(den > 0))
    return INFINITY;
  return (a1 + amu * b1) / den + hypot(s1r, s1i) / (8 * DBL_EPSILON * den);
}

/* gp_spectrum_cond_from on the dense A, B; work 6 n. */
double gp_spectrum_cond_gen(const double *A, const double *B, int n, double mr, double mi, const double *xr,
                            const double *xi, const double *yr, const double *yi, double *work) {
  double *axr = work, *axi = work + n, *bxr = work + 2 * n, *bxi = work + 3 * n, *aax = work + 4 * n,
         *abx = work + 5 * n;
  gp_spectrum_gemv(n, A, xr, axr);
  gp_spectrum_gemv(n, B, xr, bxr);
  if (xi) {
    gp_spectrum_gemv(n, A, xi, axi);
    gp_spectrum_gemv(n, B, xi, bxi);
  }
  memset(aax, 0, 2 * (size_t)n * sizeof *aax);
  for (int j = 0; j < n; j++) {
    double ax = xi ? hypot(xr[j], xi[j]) : fabs(xr[j]);
    const double *Aj = A + (size_t)j * n, *Bj = B + (size_t)j * n;
    if (ax == 0)
      continue;
    for (int i = 0; i < n; i++)
      aax[i] += fabs(Aj[i]) * ax, abx[i] += fabs(Bj[i]) * ax;
  }
  return gp_spectrum_cond_from(n, mr, mi, axr, xi ? axi : NULL, bxr, xi ? bxi : NULL, aax, abx, yr, yi);
}

/* Index sort for the dggev output (re descending, im descending). */
typedef struct idx_eig {
  double re, im;
  int col;  /* column of VR holding the real part */
  int conj; /* 0 real, +1 first of a pair (imag part in col + 1), -1 second (imag part -col(+1)) */
} idx_eig;

static int cmp_idx(const void *pa, const void *pb) {
  const idx_eig *a = pa, *b = pb;
  return gp_spectrum_order(a->re, a->im, b->re, b->im);
}

/* Inverted symmetric pencil, K < n wanted modes: B x = theta K_E x with
 * dsygvx, range 'I' for the K largest theta (theta = -1/mu: the smallest
 * |mu|).  Returns 1 (nothing written) if K_E is not numerically positive
 * definite, so that the caller falls back to the direct form; a, b are n x n
 * scratch, work 8 n. */
static int sym_inverted_subset(const gp_spectrum_system *s, int K, double nA, double nB, double *a, double *b,
                               double *work, gp_spectrum_eig *out, int *nout) {
  int n = s->dim;
  size_t nn = (size_t)n * (size_t)n;
  memcpy(a, s->B, nn * sizeof *a);
  for (size_t k = 0; k < nn; k++)
    b[k] = -s->A[k];
  double *w = work + 4 * n, *z = malloc((size_t)n * (size_t)K * sizeof *z);
  lapack_int *ifail = malloc((size_t)n * sizeof *ifail), m = 0;
  if (!z || !ifail) {
    free(z), free(ifail);
    return gp_error(GP_ENOMEM, "spectrum: no memory for the dsygvx eigenvectors (dimension %d)", n);
  }
  lapack_int info = LAPACKE_dsygvx(LAPACK_COL_MAJOR, 1, 'V', 'I', 'U', n, a, n, b, n, 0.0, 0.0, n - K + 1, n,
                                   2 * LAPACKE_dlamch('S'), &m, w, z, n, ifail);
  int st = GP_OK;
  if (info > n) {
    st = 1;
  } else if (info != 0 || m != K) {
    st = gp_error(GP_ELAPACK, "spectrum: dsygvx: %d of the %d wanted eigenvectors did not converge (info = %d)",
                  (int)(info > 0 ? info : K - m), K, (int)info);
  } else {
    /* Ascending theta: the largest theta (least stable mu) last; reverse in place. */
    for (int k = 0; k < K / 2; k++)
      for (int i = 0; i < n; i++) {
        double t = z[(size_t)k * n + i];
        z[(size_t)k * n + i] = z[(size_t)(K - 1 - k) * n + i];
        z[(size_t)(K - 1 - k) * n + i] = t;
      }
    double *mu = work;
    for (int k = 0; k < K; k++) {
      mu[k] = -1.0 / w[K - 1 - k];
      out[k].re = mu[k];
      out[k].im = 0;
      out[k].drift = NAN;
      out[k].resolved = 0;
    }
    st = gp_spectrum_certify_sym(s->A, s->B, n, nA, nB, K, mu, z, out);
    if (!st)
      *nout = K;
  }
  free(z), free(ifail);
  return st;
}

/* Eigenvector of the general pencil for a known eigenvalue mu (from QZ) by
 * inverse iteration: (A - mu B) y = B x, LU once (real dgetrf for real mu,
 * zgetrf for complex), three steps from a fixed start.  mu is an eigenvalue
 * to backward error ~ DBL_EPSILON, so A - mu B is nearly singular and one
 * step already gives the vector to that accuracy (Peters and Wilkinson,
 * Comm. ACM 22 (1979) 150); an exactly singular LU (info > 0) is retried
 * at mu (1 + 4 DBL_EPSILON).  xr, xi (n each) receive the vector. */
/* LU of a small matrix: OpenBLAS's getf2 (unblocked, single-threaded)
 * below dimension 512, where the threaded getrf spent most of a default
 * two-part active spectrum (37% of its CPU time in getrf_parallel's
 * synchronisation at dimension 191); getrf above. */
extern void dgetf2_(const int *m, const int *n, double *a, const int *lda, int *ipiv, int *info);
extern void zgetf2_(const int *m, const int *n, double complex *a, const int *lda, int *ipiv, int *info);
static lapack_int lu_real(int n, double *R, lapack_int *piv) {
  if (n > 512 || sizeof(lapack_int) != sizeof(int))
    return LAPACKE_dgetrf(LAPACK_COL_MAJOR, n, n, R, n, piv);
  int info = 0;
  dgetf2_(&n, &n, R, &n, (int *)piv, &info);
  return info;
}
static lapack_int lu_complex(int n, double complex *C, lapack_int *piv) {
  if (n > 512 || sizeof(lapack_int) != sizeof(int))
    return LAPACKE_zgetrf(LAPACK_COL_MAJOR, n, n, C, n, piv);
  int info = 0;
  zgetf2_(&n, &n, C, &n, (int *)piv, &info);
  return info;
}

static void start(double *v, int n) {
  uint64_t r = 0x9E3779B97F4A7C15ull;
  for (int i = 0; i < n; i++) {
    r ^= r << 13, r ^= r >> 7, r ^= r << 17;
    v[i] = 0.5 + (double)(r >> 11) * 0x1p-53;
  }
}

/* The left vector y (y^H (A - mu B) = 0) by three steps of (A - mu B)^H y <- B' y on the LU in C. */
static int left_vector(const gp_spectrum_system *s, double mi, const double complex *C, const lapack_int *piv,
                       double *yr, double *yi, double *work) {
  int n = s->dim;
  double complex *y = (double complex *)work; /* 2n doubles */
  double *bt = work + 2 * n;                  /* 2n doubles */
  start(yr, n);
  memset(yi, 0, (size_t)n * sizeof *yi);
  for (int it = 0; it < 3; it++) {
    gemv_t(n, s->B, yr, bt);
    if (mi != 0)
      gemv_t(n, s->B, yi, bt + n);
    double scale = 0;
    if (mi == 0) {
      LAPACKE_dgetrs_work(LAPACK_COL_MAJOR, 'T', n, 1, (const double *)C, n, piv, bt, n);
      for (int i = 0; i < n; i++)
        scale = fmax(scale, fabs(bt[i]));
      for (int i = 0; i < n; i++)
        yr[i] = bt[i] / scale;
    } else {
      for (int i = 0; i < n; i++)
        y[i] = bt[i] + I * bt[n + i];
      LAPACKE_zgetrs_work(LAPACK_COL_MAJOR, 'C', n, 1, C, n, piv, y, n);
      for (int i = 0; i < n; i++)
        scale = fmax(scale, cabs(y[i]));
      for (int i = 0; i < n; i++)
        yr[i] = creal(y[i]) / scale, yi[i] = cimag(y[i]) / scale;
    }
    if (!(scale > 0) || !isfinite(scale))
      return gp_error(GP_ELAPACK, "spectrum: inverse iteration for the left vector broke down");
  }
  return GP_OK;
}

/* yr, yi (NULL: none): the left vector too, from the same LU. */
static int inverse_vector(const gp_spectrum_system *s, double mr, double mi, double complex *C, lapack_int *piv,
                          double *xr, double *xi, double *yr, double *yi, double *work) {
  int n = s->dim;
  size_t nn = (size_t)n * (size_t)n;
  double complex *y = (double complex *)work; /* 2n doubles */
  double *bt = work + 2 * n;                  /* 2n doubles */
  for (int tries = 0; tries < 3; tries++) {
    lapack_int info;
    if (mi == 0) {
      double *R = (double *)C;
      for (size_t k = 0; k < nn; k++)
        R[k] = s->A[k] - mr * s->B[k];
      info = lu_real(n, R, piv);
    } else {
      double complex mu = mr + I * mi;
      for (size_t k = 0; k < nn; k++)
        C[k] = s->A[k] - mu * s->B[k];
      info = lu_complex(n, C, piv);
    }
    if (info < 0)
      return gp_error(GP_ELAPACK, "spectrum: getrf argument %d is invalid", (int)-info);
    if (info > 0) {
      mr *= 1 + 4 * DBL_EPSILON, mi *= 1 + 4 * DBL_EPSILON;
      continue;
    }
    uint64_t r = 0x9E3779B97F4A7C15ull;
    for (int i = 0; i < n; i++) {
      r ^= r << 13, r ^= r >> 7, r ^= r << 17;
      xr[i] = 0.5 + (double)(r >> 11) * 0x1p-53;
      xi[i] = 0;
    }
    for (int it = 0; it < 3; it++) {
      gp_spectrum_gemv(n, s->B, xr, bt);
      if (mi != 0) /* real mu: xi stays 0 (its product was computed and not read) */
        gp_spectrum_gemv(n, s->B, xi, bt + n);
      double scale = 0;
      if (mi == 0) {
        LAPACKE_dgetrs_work(LAPACK_COL_MAJOR, 'N', n, 1, (const double *)C, n, piv, bt, n);
        for (int i = 0; i < n; i++)
          scale = fmax(scale, fabs(bt[i]));
        for (int i = 0; i < n; i++)
          xr[i] = bt[i] / scale, xi[i] = 0;
      } else {
        for (int i = 0; i < n; i++)
          y[i] = bt[i] + I * bt[n + i];
        LAPACKE_zgetrs_work(LAPACK_COL_MAJOR, 'N', n, 1, C, n, piv, y, n);
        for (int i = 0; i < n; i++)
          scale = fmax(scale, cabs(y[i]));
        for (int i = 0; i < n; i++)
          xr[i] = creal(y[i]) / scale, xi[i] = cimag(y[i]) / scale;
      }
      if (!(scale > 0) || !isfinite(scale))
        return gp_error(GP_ELAPACK, "spectrum: inverse iteration for mu = %g%+gi broke down", mr, mi);
    }
    return yr ? left_vector(s, mi, C, piv, yr, yi, work) : GP_OK;
  }
  return gp_error(GP_ELAPACK, "spectrum: A - mu B is exactly singular for mu = %g%+gi and its neighbours", mr, mi);
}

int gp_spectrum_inverse_vector(const gp_spectrum_system *s, double mr, double mi, void *C, void *piv, double *xr,
                               double *xi, double *yr, double *yi, double *work) {
  return inverse_vector(s, mr, mi, C, piv, xr, xi, yr, yi, work);
}

int gp_spectrum_solve_dense(const gp_spectrum_system *s, int K, gp_spectrum_eig *out, int *nout) {
  return gp_spectrum_solve_dense_form(s, K, GP_DENSE_INVERTED, out, nout);
}

static int solve_dense(const gp_spectrum_system *s, int K, int nvec, gp_dense_form form, gp_spectrum_eig *out,
                       int *nout);

int gp_spectrum_solve_dense_form(const gp_spectrum_system *s, int K, gp_dense_form form, gp_spectrum_eig *out,
                                 int *nout) {
  return solve_dense(s, K, K, form, out, nout);
}

int gp_spectrum_solve_dense_nvec(const gp_spectrum_system *s, int K, int nvec, gp_spectrum_eig *out, int *nout) {
  return solve_dense(s, K, s->symmetric ? K : nvec, GP_DENSE_INVERTED, out, nout);
}

/* nvec <= K: general pencils compute eigenvectors (and residuals) for the
 * first nvec eigenvalues only; the others get residual NAN. */
static int solve_dense(const gp_spectrum_system *s, int K, int nvec, gp_dense_form form, gp_spectrum_eig *out,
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
    if (inv && K < n) {
      /* Only the K wanted eigenpairs: dsygvx (Cholesky of K_E, reduction to
       * standard form, tridiagonalisation, bisection for eigenvalues il..iu
       * and inverse iteration for their K vectors only). */
      int stx = sym_inverted_subset(s, K, nA, nB, a, b, work, out, nout);
      if (stx != 1) {
        free(a), free(b), free(work);
        return stx;
      }
      inv = 0; /* -A not numerically positive definite: the direct form */
    }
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
    /* Few modes wanted: eigenvalues only from QZ, then the K eigenvectors by
     * inverse iteration (one LU each, BLAS 3) instead of all n vectors
     * (dtgevc and the back-transformation with the accumulated Z). */
    int few = 8 * K <= n || nvec == 0;
    memcpy(a, s->A, nn * sizeof *a);
    memcpy(b, s->B, nn * sizeof *b);
    double *ar = malloc(3 * (size_t)n * sizeof *ar), *vr = few ? NULL : malloc(2 * nn * sizeof *vr);
    /* left vectors (the rounding bounds, cond) for a caller that reports its values, nvec <= MODES_MAX; not for
     * a whole spectrum (brute-force counts, K = n - 2: VL and the bounds were 1.23x the CPU time of
     * spectrum.track_neumann) */
    int left = !few && nvec <= GP_SPECTRUM_MODES_MAX;
    double *vl = left ? vr + nn : NULL, *cw = malloc(8 * (size_t)n * sizeof *cw); /* cw: left vector, products */
    idx_eig *ix = malloc((size_t)n * sizeof *ix);
    if (!ar || (!few && !vr) || !ix || !cw) {
      free(ar), free(vr), free(ix), free(a), free(b), free(work), free(cw);
      return gp_error(GP_ENOMEM, "spectrum: no memory for dggev eigenvectors (dimension %d)", n);
    }
    double *ai = ar + n, *be = ar + 2 * n;
    lapack_int info = LAPACKE_dggev(LAPACK_COL_MAJOR, left ? 'V' : 'N', few ? 'N' : 'V', n, a, n, b, n, ar, ai, be, vl,
                                    left ? n : 1, vr, few ? 1 : n);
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
        double complex *C = NULL;
        lapack_int *piv = NULL;
        double *vv = NULL, *iwork = NULL;
        if (few) {
          free(a), free(b);
          a = b = NULL;
          C = malloc(nn * sizeof *C);
          piv = malloc((size_t)n * sizeof *piv);
          vv = malloc(2 * (size_t)n * sizeof *vv);
          iwork = malloc(4 * (size_t)n * sizeof *iwork);
          if (!C || !piv || !vv || !iwork)
            st = gp_error(GP_ENOMEM, "spectrum: no memory for inverse iteration (dimension %d)", n);
        }
        for (int j = 0; j < m && k < K && !st; j++, k++) {
          out[k].re = ix[j].re;
          out[k].im = ix[j].im;
          out[k].drift = NAN;
          out[k].resolved = 0;
          out[k].cond = NAN;
          const double *xr, *xim = NULL;
          if (few && k >= nvec) {
            out[k].residual = NAN;
            continue;
          }
          if (few) {
            /* The conjugate of the previous mode takes the conjugate vector. */
            int again = !(k > 0 && ix[j].im != 0 && ix[j].re == ix[j - 1].re && ix[j].im == -ix[j - 1].im);
            if (again)
              st = inverse_vector(s, ix[j].re, ix[j].im, C, piv, vv, vv + n, cw, cw + n, iwork);
            else
              for (int r = 0; r < n; r++)
                vv[n + r] = -vv[n + r], cw[n + r] = -cw[n + r];
            if (st)
              break;
            xr = vv;
            xim = ix[j].im != 0 ? vv + n : NULL;
          } else {
            xr = vr + (size_t)ix[j].col * n;
            if (left) {
              memcpy(cw, vl + (size_t)ix[j].col * n, (size_t)n * sizeof *cw);
              memset(cw + n, 0, (size_t)n * sizeof *cw);
            }
            if (ix[j].conj) {
              /* VR(:, col) + i VR(:, col + 1) belongs to the eigenvalue whose im has the sign of ai[col]; VL
               * alike (LAPACK's dggev: u(j) = VL(:, j) + i VL(:, j + 1), u(j)^H A = mu(j) u(j)^H B). */
              double sgn = (ai[ix[j].col] > 0) == (ix[j].im > 0) ? 1.0 : -1.0;
              for (int r = 0; r < n; r++) {
                xi[r] = sgn * vr[(size_t)(ix[j].col + 1) * n + r];
                if (left)
                  cw[n + r] = sgn * vl[(size_t)(ix[j].col + 1) * n + r];
              }
              xim = xi;
            }
          }
          out[k].residual = gp_spectrum_residual(s->A, s->B, n, nA, nB, ix[j].re, ix[j].im, xr, xim, work);
          /* the rounding bound of the values a caller reports (the first nvec) */
          if (left && k < nvec)
            out[k].cond =
                gp_spectrum_cond_gen(s->A, s->B, n, ix[j].re, ix[j].im, xr, xim, cw, xim ? cw + n : NULL, cw + 2 * n);
        }
        if (!st)
          *nout = k;
        free(C), free(piv), free(vv), free(iwork);
      }
    }
    free(ar), free(vr), free(ix), free(cw);
  }
  free(a), free(b), free(work);
  return st;
}
