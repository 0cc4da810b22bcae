/*
 * gp_closed.h - the paper's closed forms, evaluated to double precision over
 * the whole input range (no overflow of cosh, no 0*inf, no cancellation in
 * 1 - sech or in the two-part velocity matrix as L -> 0).
 *
 * Two layers: plain functions of doubles (gp_closed_*), and the quantity
 * table behind `growphase eval`, whose entries take a gp_params and fill a
 * gp_result.  Every closed form states the assumptions it rests on in the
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
int gp_closed_midpoint(const gp_part *pt, double s, double L, double L0, double *k, double *logsep,
                       double *factor);

/* ---- two-part tissue on the growing branch (S5, S6) --------------------- */
typedef struct gp_two_part {
  double v_l, v_I, v_r, dLdt;  /* edge and interface velocities, eq. (S-matrix) */
  double w_l, w_r, Delta;      /* asymptotic edge speeds and interface drift */
  int valid;                   /* s > max(E) and -w_l < Delta < w_r */
  double fraction_l, fraction_r; /* asymptotic fractions (NAN unless valid) */
  double phi;                  /* L_l0/L0, NAN if not given */
  double residual;             /* Delta - (phi w_r - (1 - phi) w_l), NAN if phi is */
  double z_ratio;              /* Z_l/Z_r preserving phi with Z_r, E fixed; NAN if none */
} gp_two_part;
/* `phi` may be NAN.  Parts l = pl, r = pr, current lengths Ll, Lr. */
int gp_closed_two_part(const gp_part *pl, const gp_part *pr, double s, double Ll, double Lr, double phi,
                       gp_two_part *out);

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

/* ---- the quantity table behind `growphase eval` ------------------------ */
typedef struct gp_quantity {
  const char *name;
  const char *summary;
  const char *inputs;  /* human-readable list of the inputs */
  const char *outputs; /* human-readable list of the outputs */
  int (*eval)(gp_params *p, gp_result *r);
  unsigned flags; /* GP_QUANTITY_* */
} gp_quantity;

/* The quantity calls a non-reentrant library (ARPACK keeps Fortran SAVE
 * state): never evaluate it from two threads at once. */
#define GP_QUANTITY_SERIAL 1u

int gp_quantity_count(void);
const gp_quantity *gp_quantity_at(int i);
/* NULL if unknown. */
const gp_quantity *gp_quantity_lookup(const char *name);
/* Comma-separated list of quantity names. */
const char *gp_quantity_names(void);

#ifdef __cplusplus
}
#endif
#endif /* GP_CLOSED_H */
