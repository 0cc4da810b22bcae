/*
 * gp_closed.h - the paper's closed forms, evaluated to double precision over
 * the whole input range (no overflow of cosh, no 0*inf, no cancellation in
 * 1 - sech or in the two-part velocity matrix as L -> 0).
 *
 * Two layers: plain functions of doubles (gp_closed_*), and the closed
 * forms as quantities (gp_closed_quantity_*), which take a gp_params and
 * fill a gp_result: the entries of the quantity table (gp_quantity.h).  Every closed form states the assumptions it rests on in the
 * result (field `assumptions`).  References are to paper.tex (main text,
 * and supplementary sections S3-S9).
 */
#ifndef GP_CLOSED_H
#define GP_CLOSED_H

#include "growphase/gp_model.h"
#include "growphase/gp_params.h"
#include "growphase/gp_result.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- special-function helpers ---------------------------------------- */
/* sech(a), no overflow for any a. */
double gp_sech(double a);
/* 1 - sech(a), no cancellation for small a. */
double gp_one_minus_sech(double a);
/* -ln tanh(a) for a > 0 (no rounding of tanh to 1). */
double gp_neg_log_tanh(double a);

/* ---- homogeneous tissue on the growing branch u = x (main text, S4) ---- */
/* v*(x) = (s - E)/Z sech(L/2 ell) sinh(x/ell) for |x| <= L/2. */
int gp_closed_velocity(const gp_part *pt, double s, double x, double L, double *v);
/* dL/dt = 2 (s - E)/Z tanh(L/2 ell); *asym = 2 (s - E)/Z. */
int gp_closed_growth_rate(const gp_part *pt, double s, double L, double *dLdt, double *asym);
/* L(t) solving dL/dt = 2 w tanh(L/2 ell), L(0) = L0: L = 2 ell asinh(sinh(L0/2 ell) e^{w t/ell}). */
int gp_closed_growing_length(const gp_part *pt, double s, double L0, double t, double *L);
/* Midpoint strain rate k = (s - E)/eta sech(L/2 ell) and the total log
 * separation -ln tanh(L0/4 ell) (S4). */
int gp_closed_midpoint(const gp_part *pt, double s, double L, double L0, double *k, double *logsep, double *factor);

/* ---- two-part tissue on the growing branch (S5, S6) --------------------- */
typedef struct gp_two_part {
  double v_l, v_I, v_r, dLdt;    /* edge and interface velocities, eq. (S-matrix) */
  double w_l, w_r, Delta;        /* asymptotic edge speeds and interface drift */
  int valid;                     /* s > max(E) and -w_l < Delta < w_r */
  double fraction_l, fraction_r; /* asymptotic fractions (NAN unless valid) */
  double phi;                    /* L_l0/L0, NAN if not given */
  double residual;               /* Delta - (phi w_r - (1 - phi) w_l), NAN if phi is */
  double z_ratio;                /* Z_l/Z_r preserving phi with Z_r, E fixed; NAN if none */
} gp_two_part;
/* `phi` may be NAN.  Parts l = pl, r = pr, current lengths Ll, Lr. */
int gp_closed_two_part(const gp_part *pl, const gp_part *pr, double s, double Ll, double Lr, double phi,
                       gp_two_part *out);

/* ---- two parts, mixed regime: the stopping part under drag --------------
 * min(E_l, E_r) < s < max(E_l, E_r): part a (E_a > s) stops, part g grows.
 * The stopped part does not sit at its own L_a0/(1 - s/E_a): the growing
 * part's interface layer drags it through the substrate at
 *   V = (s - E_g)/(Z_g + gamma_a L_a)
 * (v = V e^{-|x - x_I|/ell_g} in g's layer, sigma_I = E_g + Z_g V; in a,
 * d_x sigma = gamma_a V, sigma = s at its free end), so its stress falls
 * linearly towards the interface and its length solves
 *   E_a L_a0 = (E_a - s) L_a + gamma_a (s - E_g) L_a^2 / (2 (Z_g + gamma_a L_a)),
 * found with GSL's Brent solver (one root in (0, L_a0 E_a/(E_a - s)]).
 * Assumes the growing part is long against ell_g and quasi-static drag.
 * `stop` = 0 (left stops) or 1 (right stops). */
typedef struct gp_mixed {
  int stop;       /* part that stops */
  double L_stop;  /* its final length */
  double L_naive; /* L_a0/(1 - s/E_a), the drag-free value */
  double V;       /* drift velocity of the stopped part (+x positive): pushed away from the growing part */
  double w_grow;  /* far edge speed of the growing part (s - E_g)/Z_g */
} gp_mixed;
int gp_closed_mixed(const gp_part *pl, const gp_part *pr, double s, gp_mixed *out);

/* ---- Green's function of gamma - eta d_x^2 with no-flux ends (S8) ------- */
int gp_closed_green(double eta, double gamma, double x, double y, double L, double *G, double *integral);

/* ---- linear relaxation about the steady state (S3) --------------------- */
typedef struct gp_relaxation {
  double eps;    /* 1 - s/E */
  double alpha2; /* E n^2 pi^2/(gamma L*^2 + eta n^2 pi^2), L* = L0/eps */
  double rate;   /* -eps alpha2 */
  double eps3;   /* -(E n^2 pi^2/(gamma L0^2)) eps^3, the threshold asymptote of rate */
} gp_relaxation;
int gp_closed_relaxation(const gp_part *pt, double s, double L0, double n, gp_relaxation *out);

/* ---- constitutive law (S2) --------------------------------------------- */
/* Seth-Hill strain (lambda^m - 1)/m (ln lambda at m = 0); *threshold = -1/m
 * for m < 0 (the bound on sigma/E), NAN otherwise. */
int gp_closed_seth_hill(double lambda, double m, double *strain, double *threshold);

/* ---- the closed forms as quantities ----------------------------------
 * Each reads its parameters from p (marking them used) and fills r with its
 * outputs, the method and its assumptions; the entries of the quantity table
 * (gp_quantity.h) of the same names. */
int gp_closed_quantity_regime(gp_params *p, gp_result *r);
int gp_closed_quantity_steady(gp_params *p, gp_result *r);
int gp_closed_quantity_velocity(gp_params *p, gp_result *r);
int gp_closed_quantity_growth_rate(gp_params *p, gp_result *r);
int gp_closed_quantity_growing_length(gp_params *p, gp_result *r);
int gp_closed_quantity_midpoint(gp_params *p, gp_result *r);
int gp_closed_quantity_two_part(gp_params *p, gp_result *r);
int gp_closed_quantity_fractions(gp_params *p, gp_result *r);
int gp_closed_quantity_mixed(gp_params *p, gp_result *r);
int gp_closed_quantity_green(gp_params *p, gp_result *r);
int gp_closed_quantity_relaxation(gp_params *p, gp_result *r);
int gp_closed_quantity_regulation(gp_params *p, gp_result *r);
int gp_closed_quantity_seth_hill(gp_params *p, gp_result *r);

/* ---- domains ------------------------------------------------------------
 * What each closed-form quantity assumes, in words ("the growing branch: one
 * part, s > E, ..."), for `eval --list` and the result's assumptions (which
 * end "; domain: ...").  A request outside it is GP_EDOM naming the
 * assumption that fails and what answers instead.  NULL for an unknown name. */
const char *gp_closed_domain(const char *quantity);

#ifdef __cplusplus
}
#endif
#endif /* GP_CLOSED_H */
