/*
 * gp_spectrum.h - linear stability of the steady state.
 *
 * Exact references first: the active model with rho_bc = rho0 and
 * homogeneous mechanics closes mode by mode into 2x2 systems (derived in
 * MODEL.md's working notes and confirmed in src/spectrum/active_modes.c):
 * with k = n pi/L0, lambda* = E/(E - s), X' = X - X_l,
 *   q = a cos(k X'),  r = b sin(k X'),
 *   G a_t = -(P a + Q b),
 *   b_t  = -(rho0 k/lambda*)(P a + Q b)/G - kD b,
 *   G = gamma lambda* + eta k^2/lambda*,  P = E k^2/lambda*^2,
 *   Q = zeta f'(rho0) k,  kD = kappa + D k^2/lambda*^2.
 */
#ifndef GP_SPECTRUM_H
#define GP_SPECTRUM_H

#include "growphase/gp_model.h"
#include "growphase/gp_params.h"
#include "growphase/gp_result.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Eigenvalues of the 2x2 system of mode n >= 1 of the active model
 * (rho_bc = rho0, one part), least stable first: mu[0] = re0 + i im0,
 * mu[1] = re1 + i im1 (a complex pair has im0 = -im1 > 0). */
int gp_spectrum_active_mode(const gp_model *m, int n, double re[2], double im[2]);

/* The `active_modes` quantity of `growphase eval` (modes 1..n). */
int gp_spectrum_active_modes_quantity(gp_params *p, gp_result *r);

#ifdef __cplusplus
}
#endif
#endif /* GP_SPECTRUM_H */
