/* stepper_impl.h - private state of the material-mesh time-stepper (src/stepper/). */
#ifndef GP_STEPPER_IMPL_H
#define GP_STEPPER_IMPL_H

#include <gsl/gsl_odeiv2.h>

#include "growphase/gp_stepper.h"

struct gp_stepper {
  int cap;   /* node capacity */
  int n;     /* nodes */
  int nel_l; /* elements in the left part (n - 1 for one part) */
  gp_model m;
  gp_stepper_opts o;
  int active;    /* density field present */
  int dirichlet; /* rho fixed at the end nodes (D > 0 and rho_bc = rho0 or zero) */
  double rho_bc;
  double sb; /* stress at the ends: sigma_b (imposed) or 0 (active) */
  double t;
  double t0;
  long steps0; /* paper scheme: t = t0 + (steps - steps0) dt, no accumulated rounding */
  long steps, remeshes, rhs_evals;
  /* nodal arrays, each of length cap */
  double *X, *x, *c, *v, *rho, *fn, *M;
  double *d, *e, *b; /* tridiagonal system */
  double *xo, *co;   /* previous state (paper scheme) / remesh scratch */
  double *w1, *w2;   /* scratch */
  double *lf, *zf;   /* fused solve: LDL^T multipliers l_i and scaled right sides z_i/D_i */
  double dxmax;      /* largest element of the state x (paper scheme, fused path) */
  int vvalid;        /* v is the velocity of the current state */
  /* accurate scheme: y = [x, c] */
  double *y;
  size_t ydim;
  gsl_odeiv2_step *gs;
  gsl_odeiv2_control *gc;
  gsl_odeiv2_evolve *ge;
  gsl_odeiv2_system sys;
  double h;
  long rejected; /* accurate: rejected trial steps */
  long retaken;  /* accurate: steps retaken shorter to remesh when the largest element reaches dx */
  /* accurate, ARK4: stage rates kE[6] (2 cap each: velocity, then explicit
   * content rate), kI[6] (cap each: diffusion) and the stage state (2 cap) */
  double *ark;
  int ark_k0; /* the first stage's rates are those of the current state */
  /* dense output: the last accepted step's two ends, at the left end, interface, right end */
  double hm_t0, hm_t1, hm_x0[3], hm_v0[3], hm_x1[3], hm_v1[3];
  int hm_valid;
  int fault; /* last rhs fault: 0 none, 1 lambda <= 0, 2 not finite, 3 rho < 0 */
};

/* Advance the accurate scheme's adaptive ark4 integrator until its time is at
 * least tgt, its steps no longer than to t_stop (the run's end), and fill st
 * with the current state, its t, L, dLdt, L_l, L_r interpolated at tgt
 * (cubic Hermite through the last step).  The stepper's own time may then be
 * beyond tgt: for whole runs without field snapshots (run.c). */
int gp_stepper_advance_dense(gp_stepper *s, double tgt, double t_stop, gp_stepper_state *st);

#endif
