/* bif_impl.h - private pieces shared by the bifurcation sources. */
#ifndef GP_BIF_IMPL_H
#define GP_BIF_IMPL_H

#include "growphase/gp_bifurcation.h"

/* Spectral abscissa (largest real part) of the steady state's Jacobian at parameter par,
 * and |im| of that eigenvalue (omega may be NULL).  Leaves the ODE at par. */
int bif_abscissa(const gp_bif_ode *ode, double par, double *a, double *omega);
/* Brent on the spectral abscissa over [lo, hi] with its end values flo, fhi (a sign change
 * required), to a bracket <= xtol. */
int bif_brent(const gp_bif_ode *ode, double lo, double hi, double flo, double fhi, double xtol, double *root,
              double *bracket);

#endif
