/* count.h - counting the roots of the neumann dispersion relation (count.c), private to the spectrum module. */
#ifndef GP_SPECTRUM_COUNT_H
#define GP_SPECTRUM_COUNT_H

#include <complex.h>

#include "growphase/gp_model.h"

/* The relation of one symmetry class (cls 0: S, r even about the midpoint; 1: odd) of the active one-part
 * model with rho_bc = neumann (count.c). */
typedef struct gp_neu_rel {
  double gl, P0, Ge, Cz, rho0, kappa, D, lam, ell; /* ell = L0/2 */
  double L0;
  int cls;
  long *work;  /* when set, incremented at each evaluation of the relation (the caller's work budget) */
  long budget; /* with work: past it every contour is unusable (the counts return 1) */
  int strict;  /* 1: the contours also resolve the log-derivative (|d mu| |D'/D| < 1 on each piece): for edges
                * that pass close above real roots, where two of them under one piece hide a turn of 2 pi */
} gp_neu_rel;

/* GP_EDOM unless m is the active one-part model with rho_bc = neumann, D > 0 and kappa > 0. */
int gp_neu_rel_of(const gp_model *m, int cls, gp_neu_rel *r);
/* The proven bound: every eigenvalue with re >= 0 has |mu| <= rho0 |zeta f'(rho0)|/eta (count.c). */
double gp_neu_bound(const gp_neu_rel *r);
/* The proven bound on the non-real eigenvalues: every eigenvalue with im mu != 0 has |mu| <= this (count.c);
 * 0 when zeta f'(rho0) >= 0 (every eigenvalue real). */
double gp_neu_complex_bound(const gp_neu_rel *r);
/* The class's scaled relation H (zeros: the class's eigenvalues; poles where cosh(z_j ell) = 0). */
double complex gp_neu_h(const gp_neu_rel *r, double complex mu);
/* Roots in the rectangle [x0, x1] x [y0, y1] by the argument principle on log D (no poles); GP_OK, or 1 when
 * the contour cannot be used (a sample at the noise floor, or the winding did not settle). */
int gp_neu_count(const gp_neu_rel *r, double x0, double x1, double y0, double y1, int *count);
/* Roots inside the closed polygon c[0..nv-1] (counter-clockwise, no root on it), as gp_neu_count. */
int gp_neu_count_polygon(const gp_neu_rel *r, const double complex *c, int nv, int *count);
/* Roots in the box [-R, R] x [eps, R] outside the indentation [mu* - d, mu* + d] x [eps, hi] about the
 * accumulation point of real roots mu* = -P0/Ge (G = 0): the contour keeps away from it (at height eps above it
 * the cost grows like 1/eps).  GP_OK, or 1 (unusable contour, or the indentation does not fit). */
int gp_neu_count_upper(const gp_neu_rel *r, double R, double eps, double d, double hi, int *count);
/* log D of the class at mu (the entire relation D = c1 c2 H, modulus in logarithms); *bad set where the sample
 * is at the relation's noise floor */
double complex gp_neu_logd(const gp_neu_rel *r, double complex mu, int *bad);
/* |d(z_j ell)/d mu| (the larger): the rate at which the relation's oscillating factors turn at mu (real roots
 * near the accumulation point mu* lie about pi over this apart) */
double gp_neu_phase_rate(const gp_neu_rel *r, double complex mu);
/* Newton on H from mu0; GP_OK when converged (|step| <= 1e-13 |mu|) within `maxmove` of mu0, else 1. */
int gp_neu_newton(const gp_neu_rel *r, double complex mu0, double maxmove, double complex *mu);
/* The roots in a rectangle: argument-principle bisection and Newton.  *n the number found (at most cap);
 * GP_OK when they are `count` distinct roots (the count of the box), 1 otherwise. */
int gp_neu_roots_in(const gp_neu_rel *r, double x0, double x1, double y0, double y1, int count, double complex *out,
                    int cap, int *n);
/* As gp_neu_roots_in, given nk distinct roots `known` (Newton-converged): a sub-box whose count equals the number
 * of known roots inside it is not subdivided (those are its roots), so the bisection only isolates the others. */
int gp_neu_roots_known(const gp_neu_rel *r, double x0, double x1, double y0, double y1, int count,
                       const double complex *known, int nk, double complex *out, int cap, int *n);
/* 0 when every root of the class in the disc |mu - mu*| < d/2 about mu* = -P0/Ge is real (proof in count.c,
 * by samples of analytic functions on the circles of radius d and d/2), 1 when that could not be shown. */
int gp_neu_real_disc(const gp_neu_rel *r, double d);
/* The largest radius rmax/2^k (k < 24) of a disc about mu* proven (gp_neu_real_disc) to hold only real roots of
 * the class; 0 when none is found. */
double gp_neu_real_radius(const gp_neu_rel *r, double rmax);
/* Mode index of root mu (gp_spectrum_mode_index's definition, the dominant cosine of q, in closed form). */
int gp_neu_mode_index(const gp_neu_rel *r, double complex mu);

#endif
