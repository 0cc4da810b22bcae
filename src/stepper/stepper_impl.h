/*
 * stepper_impl.h - private state of the material-mesh time-stepper (src/stepper/).
 *
 * The module by job:
 *   stepper.c        the driver: options, workspace, initial mesh, the scheme
 *                    type chosen from the options, advance/get/fields;
 *   mesh.c           the mesh: uniform and adaptive meshes, remeshing and its timing;
 *   kernels.c        the velocity and diffusion kernels: nodal density, the
 *                    fused LDL^T velocity sweep (minor_pivot), the LAPACK
 *                    reference path, the rates and the backward-Euler diffusion;
 *   scheme_paper.c   the paper's forward Euler (diffusion backward Euler);
 *   scheme_ark4.c    the accurate scheme's ARK4(3)6L[2]SA IMEX integrator;
 *   scheme_rk8pd.c   the accurate scheme's GSL rk8pd integrator;
 *   scheme_arkode.c  the accurate scheme's SUNDIALS ARKODE integrator (optional);
 *   run.c            whole runs and the mesh-halving error control.
 * Each scheme is a gp_stepper_type (in the manner of GSL's gsl_odeiv2_step_type):
 * a const table of its name and functions, which the driver calls.
 */
#ifndef GP_STEPPER_IMPL_H
#define GP_STEPPER_IMPL_H

#include <gsl/gsl_odeiv2.h>

#include "growphase/gp_stepper.h"
#include "stepper/stepper_test.h"

/* Elements are built at dx/GP_BUILD_RATIO so that they stay below dx for a while. */
#define GP_BUILD_RATIO 1.5

/* A time-stepping scheme.  Function pointers may be NULL where noted. */
typedef struct gp_stepper_type {
  const char *name;
  /* Hermite dense output: advance(.., dense = 1) records s->hm_* (gp_stepper_advance_dense) */
  int dense_output;
  /* after gp_stepper_init has built the initial mesh: checks and set-up (NULL: none) */
  int (*init)(gp_stepper *s);
  /* steps until s->t >= tgt, none beyond t_stop (tgt itself when dense is 0) */
  int (*advance)(gp_stepper *s, double tgt, double t_stop, int dense);
  /* rejected steps held by the integrator and not yet in s->rejected (NULL: none) */
  long (*pending_rejected)(const gp_stepper *s);
  /* release what init/advance allocated (NULL: nothing); the workspace stays usable */
  void (*free)(gp_stepper *s);
} gp_stepper_type;

extern const gp_stepper_type gp_stepper_type_paper, gp_stepper_type_ark4, gp_stepper_type_rk8pd;
/* SUNDIALS ARKODE's ARKStep (scheme_arkode.c); its name is "unavailable" without GP_HAVE_ARKODE */
extern const gp_stepper_type gp_stepper_type_arkode;
extern const int gp_stepper_have_arkode;

struct gp_stepper {
  int cap;   /* node capacity */
  int n;     /* nodes */
  int nel_l; /* elements in the left part (n - 1 for one part) */
  gp_model m;
  gp_stepper_opts o;
  gp_stepper_test_opts tst;    /* test-only knobs (stepper_test.h) */
  const gp_stepper_type *type; /* the scheme, from o (set by gp_stepper_init) */
  int active;                  /* density field present */
  int dirichlet;               /* rho fixed at the end nodes (D > 0 and rho_bc = rho0 or zero) */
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
  double *ha;        /* adaptive meshes: each element's allowed size (remesh when one reaches it) */
  double remesh_loc; /* ark4: the remeshing window (gp_stp_remesh_window) */
  double dxmax;      /* largest element of the state x (paper scheme, fused path) */
  int vvalid;        /* v is the velocity of the current state */
  /* accurate scheme, rk8pd: y = [x, c] */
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
  void *ak;    /* accurate, ARKODE: the integrator's state (scheme_arkode.c) */
  int fault;   /* last rhs fault: 0 none, 1 lambda <= 0, 2 not finite, 3 rho < 0 */
  int M_fresh; /* s->M holds the dual lengths of the positions the next gp_stp_nodal_density is given (ark4) */
  /* gp_stepper_get's loops over the nodes for the state at getc_t, getc_remeshes, getc_n (stepper.c) */
  int getc_valid, getc_n;
  long getc_remeshes;
  double getc_t, getc[5];
};

/* Advance the accurate scheme's adaptive ark4 integrator until its time is at
 * least tgt, its steps no longer than to t_stop (the run's end), and fill st
 * with the current state, its t, L, dLdt, L_l, L_r interpolated at tgt
 * (cubic Hermite through the last step).  The stepper's own time may then be
 * beyond tgt: for whole runs without field snapshots (run.c). */
int gp_stepper_advance_dense(gp_stepper *s, double tgt, double t_stop, gp_stepper_state *st);

/* ---- stepper.c ---------------------------------------------------------- */
double gp_stp_min_tau(const gp_model *m);
/* The accurate integrators' absolute tolerance per component: 1e-3 tol (times tst.atol_scale if set). */
double gp_stp_atol(const gp_stepper *s);

/* ---- mesh.c: the mesh and remeshing --------------------------------------- */
/* Dual-cell lengths M_i of the current positions. */
void gp_stp_dual_lengths(int n, const double *x, double *M);
/* Uniform mesh of [x0, x1] with `ne` elements written at nodes off..off+ne. */
void gp_stp_uniform(double *x, int off, int ne, double x0, double x1);
/* Elements for a part of length len at spacing <= dx/GP_BUILD_RATIO (2 at least). */
int gp_stp_elements_for(double len, double dx);
/* Remesh each part to a uniform mesh at spacing <= dx/GP_BUILD_RATIO. */
int gp_stp_remesh(gp_stepper *s);
double gp_stp_max_element(int n, const double *x);
/* The accurate scheme's remeshing instant: located with the largest element (ratio) in [dx, dx (1 + loc)],
 * loc = GP_REMESH_LOCATE (rk8pd, arkode) or s->remesh_loc (ark4: gp_stp_remesh_window). */
#define GP_REMESH_LOCATE 1e-4
/* The window for ark4 from the options (stepper.c). */
double gp_stp_remesh_window(const gp_stepper_opts *o, const gp_model *m);
/* Accurate scheme: the factor by which to retake a step that overshot the remeshing size (1: none). */
double gp_stp_remesh_shorten(double dx, double loc, double before, double after);
/* Accurate scheme: the next step capped at the predicted remeshing instant. */
double gp_stp_remesh_cap(double h_next, double h, double dx, double loc, double before, double after);
/* Accurate scheme: the first step after a remeshing, capped at the instant its largest element (`now`)
 * reaches the remeshing size at the relative growth rate of the step of length h that went from
 * `before` to `after`. */
double gp_stp_remesh_first(double h_next, double h, double dx, double loc, double before, double after, double now);
int gp_stp_needs_remesh(const gp_stepper *s);
/* Split meshes: cut every element longer than dx into equal pieces (no transfer error; mesh.c). */
int gp_stp_split(gp_stepper *s);
/* Split meshes: the next step capped at the predicted instant the largest element reaches dx (1 + slack). */
double gp_stp_split_cap(double h_next, double h, double dx, double before, double after);
/* Adaptive meshes: the largest ratio of an element of x to its allowed size s->ha (remesh above 1). */
double gp_stp_max_ratio(const gp_stepper *s, const double *x);
/* End and interface nodes of the current mesh (the interface is the right end for one part). */
void gp_stp_marks_of(const gp_stepper *s, const double *a, double out[3]);

/* ---- kernels.c: velocity and diffusion ---------------------------------- */
/* Density and f at the nodes from the cell contents c and positions x. Returns 0 or a fault. */
int gp_stp_nodal_density(gp_stepper *s, const double *x, const double *c);
/* Velocity of (x, c) into v: nodal density and f (active), then the solve (fused or LAPACK). */
int gp_stp_solve_velocity(gp_stepper *s, const double *x, const double *c, double *v);
/* The fused single-sweep solve; with vold, the positions x + dt vold into xn on the way. */
int gp_stp_solve_velocity_fused(gp_stepper *s, const double *x, const double *vold, double dt, double *xn, double *v);
const char *gp_stp_fault_text(int f);
/* Rate of the cell contents: turnover (and, when with_diff, diffusion). */
void gp_stp_density_rate(gp_stepper *s, const double *x, const double *c, const double *v, double *dc, int with_diff);
/* Diffusion rate -K(x) rho of the nodal density in s->rho (0 at Dirichlet ends). */
void gp_stp_diffusion_rate(gp_stepper *s, const double *x, double *dc);
/* Backward-Euler diffusion on the mesh x over dt: c <- M rho with (M + dt K) rho = c. */
int gp_stp_implicit_diffusion(gp_stepper *s, const double *x, double *c, double dt);
/* Newton correction of an implicit diffusion stage: bc <- (I + g K M^{-1})^{-1} bc on the c-block. */
int gp_stp_diffusion_newton(gp_stepper *s, const double *x, double g, double *bc);
/* 0 if the mesh is monotone and the contents finite and >= 0, else a fault. */
int gp_stp_check_state(gp_stepper *s, const double *x, const double *c);
/* The paper scheme's active step (one part, implicit diffusion) in six passes: 0 with the new state in
 * xo, co and its velocity in w2 (the same bits as the passes); 1: not taken, the current state intact. */
int gp_stp_paper_active_step(gp_stepper *s, double dt);
/* The least and largest stretch dx/dX of the elements (kernels.c). */
void gp_stp_stretch_range(const gp_stepper *s, double *lmin, double *lmax);

#endif
