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

#endif
