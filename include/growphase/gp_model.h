/*
 * gp_model.h - what the parameters imply before any method runs.
 *
 * The drive (imposed stress sigma_b, or activity zeta with the density
 * parameters), one part or two, the drive stress s (sigma_b, or zeta f(rho0)
 * as the paper maps the active model onto the imposed one), the derived
 * scales per part, the regime and the steady state where it exists.
 */
#ifndef GP_MODEL_H
#define GP_MODEL_H

#include "growphase/gp_params.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum gp_drive { GP_DRIVE_NONE = 0, GP_DRIVE_IMPOSED, GP_DRIVE_ACTIVE } gp_drive;

typedef enum gp_regime {
  GP_REGIME_DETERMINATE = 0, /* comes to rest at L* (s below every threshold) */
  GP_REGIME_INDETERMINATE,   /* grows for ever (s above every threshold) */
  GP_REGIME_MIXED,           /* two parts: one stops, the other grows */
  GP_REGIME_THRESHOLD        /* s equals a part's modulus times d */
} gp_regime;

/* Material of one part; derived scales tau = eta/E, ell = sqrt(eta/gamma), Z = sqrt(eta gamma). */
typedef struct gp_part {
  double E, eta, gamma;
  double tau, ell, Z;
  double L0; /* initial (reference) length of the part */
} gp_part;

typedef struct gp_model {
  gp_drive drive;
  int nparts; /* 1 or 2; part[0] is the left (or only) part */
  gp_part part[2];
  int d;          /* spatial dimension of the isotropic steady state (1 part only) */
  double L0;      /* total initial length */
  double s;       /* drive stress: sigma_b or zeta f(rho0) */
  double sigma_b; /* imposed stress (0 for the active model) */
  double zeta;    /* activity (0 for the imposed model) */
  double rho0, rho_hat, rho_s, kappa, D;
  int rho_bc;
  double f0;  /* f(rho0) */
  double df0; /* f'(rho0) */
} gp_model;

/* Build the model from parameters.  `need_drive`: error if neither sigma_b
 * nor zeta is given.  Two parts when any part parameter (E_l ... L_r0) is
 * given or `force_two` is set; a part parameter not given takes the
 * homogeneous value (E, eta, gamma), and L_l0 = L_r0 = L0/2 if neither is
 * given.  Marks the parameters it reads as used.  GP_EINVAL on conflicts
 * (sigma_b and zeta both given, only one of L_l0/L_r0, d > 1 with two parts). */
int gp_model_from_params(gp_params *p, gp_model *m, int need_drive, int force_two);

/* Regime of the model; also the threshold value(s) of s: lo = d E (one part)
 * or min(E_l, E_r), hi = max(E_l, E_r) (= lo for one part). */
gp_regime gp_model_regime(const gp_model *m, double *thr_lo, double *thr_hi);
/* "determinate", "indeterminate", "mixed", "threshold". */
const char *gp_regime_name(gp_regime r);

/* Regulation function f(rho) = rho (rho_hat - rho)/(rho^2 + rho_s^2) and its derivative. */
void gp_regulation(double rho, double rho_hat, double rho_s, double *f, double *df);

/* Stretch of part `a` in the steady state, lambda* = E_a/(E_a - s) (1-D),
 * or d E/(d E - s) for one part in d dimensions.  GP_EDOM if no steady state. */
int gp_model_steady_stretch(const gp_model *m, int a, double *lambda);

#ifdef __cplusplus
}
#endif
#endif /* GP_MODEL_H */
