/* spectrum_impl.h - private helpers of the spectrum module. */
#ifndef GP_SPECTRUM_IMPL_H
#define GP_SPECTRUM_IMPL_H

#include <stddef.h>

#include <lapacke.h>

#include "growphase/gp_spectrum.h"

/* Element (i, j) of a column-major matrix with leading dimension ld. */
#define GP_AT(M, ld, i, j) ((M)[(size_t)(j) * (size_t)(ld) + (size_t)(i)])

/* Steady stretches lambda*_a of the parts and the domain checks shared by
 * assembly and the exact solver (GP_EDOM, GP_EINVAL with a message). */
int gp_spectrum_check_model(const gp_model *m, double lambda[2]);

/* The active model's lambda*_a (part a) and f'(rho0) from double-double (active_modes.c): each within a few
 * ulps however close s = zeta f(rho0) is to E_a, where E_a/(E_a - s) with s in double amplifies the rounding
 * of s by s/(E_a - s). */
int gp_spectrum_active_coef(const gp_model *m, int a, double *lam, double *df0);

/* Frobenius norm of an n x n column-major matrix. */
double gp_spectrum_fnorm(const double *M, int n);
/* ||A x - mu B x|| / ((||A|| + |mu| ||B||) ||x||) for x = xr + i xi (xi may be NULL),
 * mu = mr + i mi; nA, nB the Frobenius norms; work has 4 n doubles. */
double gp_spectrum_residual(const double *A, const double *B, int n, double nA, double nB, double mr, double mi,
                            const double *xr, const double *xi, double *work);
/* The same from the products A xr, B xr, A xi, B xi (the last two unused if xi is NULL): the tail
 * shared with the band form's residual (banded.c). */
double gp_spectrum_residual_from(int n, const double *axr, const double *bxr, const double *axi, const double *bxi,
                                 double nA, double nB, double mr, double mi, const double *xr, const double *xi);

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

/* gp_spectrum_eval with the basis values at the npts points tabulated once (plan) for many vectors
 * (tab: the same numbers, bitwise); plan returns NULL without memory. */
typedef struct gp_spectrum_evaltab gp_spectrum_evaltab;
gp_spectrum_evaltab *gp_spectrum_eval_plan(const gp_model *m, const gp_spectrum_system *s, int npts);
void gp_spectrum_eval_tab(const gp_spectrum_evaltab *t, const double *xr, const double *xi, double *qr, double *qi,
                          double *rr, double *ri);
void gp_spectrum_eval_tab_free(gp_spectrum_evaltab *t);

/* delta u of the two-part imposed-stress relation's eigenfunction at nu = -mu on npts points of
 * [0, L0] (exact.c); 1 where the relation has none (not two parts imposed, nu outside (0, nu_acc)). */
int gp_spectrum_exact_two_part_q(const gp_model *m, const gp_spectrum_base *b, double nu, int npts, double *q);

/* Eigenvector of the pencil for a known eigenvalue mr + i mi by inverse
 * iteration (dense.c); C n x n complex scratch, piv n, work 4 n; xr, xi n;
 * yr, yi n: the left vector too (y^H A = mu y^H B), or NULL. */
int gp_spectrum_inverse_vector(const gp_spectrum_system *s, double mr, double mi, void *C, void *piv, double *xr,
                               double *xi, double *yr, double *yi, double *work);
/* The rounding bound of an eigenvalue of a general pencil in units of DBL_EPSILON relative to |mu| (dense.c):
 * its componentwise condition from the right and left vectors plus its first-order distance to the pencil's
 * eigenvalue, |y^H (A x - mu B x)|/|y^H B x|, over 8 DBL_EPSILON |mu|; from the products A x, B x, |A||x|,
 * |B||x| (the imaginary parts NULL for a real x, yi NULL for a real y), or (cond_gen) on the dense A, B with
 * work 6 n. */
double gp_spectrum_cond_from(int n, double mr, double mi, const double *axr, const double *axi, const double *bxr,
                             const double *bxi, const double *aax, const double *abx, const double *yr,
                             const double *yi);
double gp_spectrum_cond_gen(const double *A, const double *B, int n, double mr, double mi, const double *xr,
                            const double *xi, const double *yr, const double *yi, double *work);

/* gp_spectrum_solve_dense (inverted form) with eigenvectors and residuals
 * for the first nvec <= K eigenvalues only (general pencils; the others'
 * residual is NAN): the drift check needs eigenvalues, not vectors. */
int gp_spectrum_solve_dense_nvec(const gp_spectrum_system *s, int K, int nvec, gp_spectrum_eig *out, int *nout);

/* The shift-invert operator of a sparse pencil in band form (banded.c):
 * compressed columns of A (k = 0) and B (k = 1), a bandwidth-reducing
 * permutation (reverse Cuthill-McKee, or the natural order where that is
 * as narrow) and the band factor of sigma B - A (symmetric, Cholesky) or
 * A - sigma B (LU).  perm[i] is the unknown at band position i. */
typedef struct gp_band_op {
  int n, sym, banded; /* banded: 8 x bandwidth < n, so the band form pays */
  int kl, ku, ldab;   /* of P F P' (symmetric: kl = ku, upper storage) */
  int *perm, *iperm;
  int *cp[2], *ri[2]; /* column pointers, row indices */
  double *val[2];
  double *AB, *w; /* band factor, n scratch */
  lapack_int *piv;
  lapack_complex_double *ABz, *wz; /* complex shift: band factor of A - sigma B, n scratch */
  lapack_int *pivz;
} gp_band_op;

/* Plans the band form of s: op->banded = 0 (and nothing allocated) for a
 * pencil with more than n^2/16 nonzeros in A or B, or whose ordered band is
 * not narrow; GP_ENOMEM otherwise only. */
int gp_band_plan(const gp_spectrum_system *s, gp_band_op *op);
/* Factors the band at shift sigma; *info is LAPACK's (0: success). */
int gp_band_factor(gp_band_op *op, double sigma, int *info);
/* y <- F^{-1} y in place (F as factored). */
void gp_band_solve(gp_band_op *op, double *y);
/* The rounding bound (gp_spectrum_cond_from) of an eigenvalue mu = mr + i mi of the general pencil in band
 * form, from its right and left vectors by inverse iteration on a band LU of A - mu B of its own. */
int gp_band_cond_gen(const gp_band_op *op, double mr, double mi, double *cond);
/* y = A x (which = 0) or B x (which = 1) from the compressed columns. */
void gp_band_mv(const gp_band_op *op, int which, const double *x, double *y);
/* Frobenius norm of A (0) or B (1). */
double gp_band_fnorm(const gp_band_op *op, int which);
/* gp_spectrum_residual and gp_spectrum_cond_sym on the compressed columns
 * (work: 4 n doubles). */
double gp_band_residual(const gp_band_op *op, double nA, double nB, double mr, double mi, const double *xr,
                        const double *xi, double *work);
double gp_band_cond_sym(const gp_band_op *op, const double *x, double *work);
void gp_band_free(gp_band_op *op);
/* The same for a complex shift sr + i si (general pencils, zgbtrf). */
int gp_band_factor_z(gp_band_op *op, double sr, double si, int *info);
void gp_band_solve_z(gp_band_op *op, lapack_complex_double *y);
void gp_band_mv_z(const gp_band_op *op, int which, const lapack_complex_double *x, lapack_complex_double *y);

/* gp_spectrum_solve_arpack for a general pencil, completed by complex
 * shifts: after the real-shift solve (o), every complex value of targets
 * (estimates of wanted eigenvalues, e.g. a coarse solve) with no computed
 * eigenvalue within 5% of it gets a shift-invert solve about itself
 * (znaupd, mode 1), whose values and their conjugates join the set.  The
 * least-stable K of the union are returned.  Symmetric pencils, or no
 * targets: gp_spectrum_solve_arpack.  targets[nplan..nt-1] (accurate values,
 * e.g. a finer level's) only complete the set: each one missing, real or
 * complex, gets a shift of its own; they do not widen the real shift's disc. */
int gp_spectrum_solve_arpack_near(const gp_spectrum_system *s, int K, const gp_spectrum_arpack_opts *o,
                                  const gp_spectrum_eig *targets, int nt, int nplan, gp_spectrum_arpack_stat *stat,
                                  gp_spectrum_eig *out, int *nout);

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
/* The least-stable K eigenvalues (with err, mode index) over every mode, by branch and bound on the trace and
 * determinant over ranges of n (active_modes.c); *evals (if not NULL) the modes evaluated. */
int gp_spectrum_active_modes_top(const gp_model *m, int K, gp_spectrum_eig *out, long *evals);

#endif
