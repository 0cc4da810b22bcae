/* spectrum_impl.h - private helpers of the spectrum module. */
#ifndef GP_SPECTRUM_IMPL_H
#define GP_SPECTRUM_IMPL_H

#include <stddef.h>

#include "growphase/gp_spectrum.h"

/* Element (i, j) of a column-major matrix with leading dimension ld. */
#define GP_AT(M, ld, i, j) ((M)[(size_t)(j) * (size_t)(ld) + (size_t)(i)])

/* Steady stretches lambda*_a of the parts and the domain checks shared by
 * assembly and the exact solver (GP_EDOM, GP_EINVAL with a message). */
int gp_spectrum_check_model(const gp_model *m, double lambda[2]);

/* Frobenius norm of an n x n column-major matrix. */
double gp_spectrum_fnorm(const double *M, int n);
/* ||A x - mu B x|| / ((||A|| + |mu| ||B||) ||x||) for x = xr + i xi (xi may be NULL),
 * mu = mr + i mi; nA, nB the Frobenius norms; work has 4 n doubles. */
double gp_spectrum_residual(const double *A, const double *B, int n, double nA, double nB, double mr, double mi,
                            const double *xr, const double *xi, double *work);

/* Componentwise condition of a real eigenvalue of a symmetric pencil with
 * eigenvector x: |x|'|A||x|/|x'Ax| + |x|'|B||x|/|x'Bx|. */
double gp_spectrum_cond_sym(const double *A, const double *B, int n, const double *x);

/* Residuals and componentwise conditions (as gp_spectrum_residual and
 * gp_spectrum_cond_sym) of K real eigenpairs (mu[k], Z(:, k)) of a
 * symmetric pencil at once: two dgemm and one more pass over A and B,
 * instead of 4 K matrix-vector passes.  Fills out[k].residual, .cond. */
int gp_spectrum_certify_sym(const double *A, const double *B, int n, double nA, double nB, int K, const double *mu,
                            const double *Z, gp_spectrum_eig *out);

/* y = M x for an n x n column-major M (leading dimension n), through the
 * Fortran BLAS dgemv_ of the LAPACK the library links (OpenBLAS).  Not
 * cblas_dgemv: GSL's pkg-config puts -lgslcblas before OpenBLAS, so the
 * CBLAS symbols bind to GSL's unblocked single-threaded reference CBLAS,
 * which made every ARPACK step and every residual ~5x slower than the
 * BLAS that SciPy uses (the cause of "eigsh is 2x faster"). */
void gp_spectrum_gemv(int n, const double *M, const double *x, double *y);

/* Lower and upper bandwidths of an n x n column-major matrix (exact zeros
 * outside the band). */
void gp_spectrum_bandwidth(const double *M, int n, int *kl, int *ku);

/* delta u = q and delta rho = r of the eigenvector x = xr + i xi (xi may be
 * NULL) of the pencil s (assembled for m) at npts equispaced points
 * X'_k = k L0/(npts - 1), the constant part of q restored from
 * int gamma lambda* q = 0 (trapezoidal rule on the grid). */
int gp_spectrum_eval(const gp_model *m, const gp_spectrum_system *s, const double *xr, const double *xi, int npts,
                     double *qr, double *qi, double *rr, double *ri);

/* Eigenvector of the pencil for a known eigenvalue mr + i mi by inverse
 * iteration (dense.c); C n x n complex scratch, piv n, work 4 n; xr, xi n. */
int gp_spectrum_inverse_vector(const gp_spectrum_system *s, double mr, double mi, void *C, void *piv, double *xr,
                               double *xi, double *work);

/* gp_spectrum_solve_dense (inverted form) with eigenvectors and residuals
 * for the first nvec <= K eigenvalues only (general pencils; the others'
 * residual is NAN): the drift check needs eigenvalues, not vectors. */
int gp_spectrum_solve_dense_nvec(const gp_spectrum_system *s, int K, int nvec, gp_spectrum_eig *out, int *nout);

/* Jacobian of the 2x2 system of mode n >= 1 (active model, rho_bc = rho0, one
 * part; gp_spectrum.h), row-major: J = [[J0, J1], [J2, J3]]; and its trace
 * and determinant (det = P kD/G > 0). */
int gp_spectrum_active_mode_jac(const gp_model *m, int n, double J[4], double *tr, double *det);
/* A mode bound of the same model: every mode n > *nmax is stable (trace < 0)
 * and real (trace^2 > 4 det), from the roots of the trace's quadratic and a
 * Fujiwara bound on the discriminant's quartic in x = k^2 (active_modes.c).
 * GP_EDOM when no bound exists (D = 0 with modes unstable or complex up to
 * n = infinity), with the reason. */
int gp_spectrum_active_mode_bound(const gp_model *m, int *nmax);
/* Absolute rounding error bound of both roots of mode n (active_modes.c). */
double gp_spectrum_active_mode_errabs(const gp_model *m, int n);

#endif
