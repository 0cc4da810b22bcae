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

/* orbit.c: the Floquet multipliers of the monodromy Phi (overwritten) into o (mre, mim allocated
 * if NULL), sorted, with the trivial one, the largest other and the verdict. */
int bif_orbit_floquet(gp_bif_orbit *o, double *Phi, int n);
/* orbit.c, for sampled observables: the extreme of the parabola through (-1, a), (0, b), (1, c) if it
 * lies in [-1, 1] (else b), and the root s in [0, 1] of the cubic through (-1, f0) .. (2, f3) of an
 * upward crossing between f1 < 0 and f2 >= 0 (Newton from the linear root). */
double bif_parabola_extreme(double a, double b, double c, int want_max);
double bif_cubic_crossing(double f0, double f1, double f2, double f3);

/* stiff.c: CVODE BDF with the exact Jacobian (and the variational equation if Phi), the
 * observable at the ends of nseg equal pieces into obs (nseg + 1 values, may be NULL);
 * GP_EINVAL without SUNDIALS CVODE (bif_stiff_available() == 0). */
int bif_stiff_available(void);
/* hopf.c: gp_bif_lyapunov for the pair nearest (0, omega) instead of the critical one (a Hopf
 * point of a state with other unstable eigenvalues) */
int bif_lyapunov_target(const gp_bif_ode *ode, gp_bif_hopf *h, double omega);
int bif_stiff_integrate(const gp_bif_ode *ode, double *y, double T, double tol, double *Phi, double *obs, int nseg,
                        long *nsteps);

#endif
