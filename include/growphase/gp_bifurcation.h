/*
 * gp_bifurcation.h - beyond linear stability: the semi-discrete model as an
 * ODE system, Hopf points and their first Lyapunov coefficient, periodic
 * orbits by shooting, and the stability boundary as a curve.
 *
 * The semi-discrete model (src/bifurcation/tissue.c): the active model, one
 * homogeneous part, in the material coordinate X in [0, L0], by Chebyshev
 * collocation on the N + 1 Lobatto points.  State y = (xi_1..xi_N,
 * rho_1..rho_{N-1}), n = 2N - 1: the displacement from the left end
 * xi_j = x_j - x_0 at the other nodes (lambda = D xi, xi_0 = 0) and the density
 * at the interior nodes; the end densities follow from the boundary condition
 * (rho = rho0, or rho_X = 0 eliminated exactly).  Per evaluation the velocity
 * solves d_X((eta/lambda) v_X) - gamma lambda v = -d_X sigma_e,
 * sigma_e = E (1 - 1/lambda) - zeta f(rho), with eta v_X/lambda = -sigma_e at
 * both ends (stress-free), by one dense LU; then xi_t = v - v_0 (so lambda_t = v_X) and
 * rho_t = -rho v_X/lambda + kappa rho (1 - rho/rho0) + (D/lambda) d_X(rho_X/lambda).
 * The rigid translation is not in the state (x = x(0) + int lambda dX), so
 * the Jacobian has no exact zero eigenvalue.  The Jacobian is analytic
 * (forward-mode derivatives of every step, the LU reused): exact to rounding.
 */
#ifndef GP_BIFURCATION_H
#define GP_BIFURCATION_H

#include "growphase/gp_model.h"
#include "growphase/gp_params.h"

#ifdef __cplusplus
extern "C" {
#endif

/* An autonomous ODE y' = F(y; par) with its Jacobian, the common interface of
 * the tissue model and the reference systems (Hopf normal form, Brusselator),
 * so that every test runs the same code path as the tissue.
 *   rhs: F(y) into f (may be NULL), and J(y) V into JV for m >= 0 directions
 *        V (n x m, column-major); returns a status.
 *   set_param: set the continuation parameter (GP_EINVAL/GP_EDOM if refused).
 *   steady: the steady state at the current parameter into y.
 *   weights: n positive weights of the inner product <u, v> = sum w u v used
 *        to normalise the Hopf eigenvector (quadrature weights for the tissue,
 *        so that l1 converges with the mesh); NULL = Euclidean.
 *   observe: the scalar recorded along orbits (the tissue: L = int lambda dX),
 *        its gradient into g (n values). */
typedef struct gp_bif_ode {
  int n;
  void *ctx;
  int (*rhs)(void *ctx, const double *y, double *f, int m, const double *V, double *JV);
  int (*set_param)(void *ctx, double value);
  int (*steady)(void *ctx, double *y);
  const double *weights;
  double (*observe)(void *ctx, const double *y, double *g);
} gp_bif_ode;

/* ---- the tissue ---------------------------------------------------------- */
typedef struct gp_bif_tissue gp_bif_tissue;
#define GP_BIF_NMAX 256
/* The semi-discrete model of p with N Chebyshev intervals (8 <= N <= GP_BIF_NMAX),
 * continued in parameter `param_id` (-1: none).  GP_EINVAL unless the model is
 * active (zeta given), one part, d = 1, rho_bc = rho0 or neumann (rho_bc = zero
 * has no uniform steady state: GP_EDOM).  *out owns its workspace. */
int gp_bif_tissue_alloc(const gp_params *p, int N, int param_id, gp_bif_tissue **out);
void gp_bif_tissue_free(gp_bif_tissue *t);
/* The ODE view of the tissue (pointers into t). */
void gp_bif_tissue_ode(gp_bif_tissue *t, gp_bif_ode *ode);
/* Current model, nodes X (N + 1) and mesh size N. */
const gp_model *gp_bif_tissue_model(const gp_bif_tissue *t);
const double *gp_bif_tissue_nodes(const gp_bif_tissue *t);
int gp_bif_tissue_N(const gp_bif_tissue *t);
/* Mode index of a (complex) eigenvector: the n >= 1 whose sin(n pi X/L0)
 * (rho0) or cos(n pi X/L0) (neumann) carries the largest share of its
 * density part (the lambda part if the density part vanishes). */
int gp_bif_tissue_mode_index(const gp_bif_tissue *t, const double *vre, const double *vim);

/* The state y_from of `from` interpolated (Chebyshev, barycentric) onto the mesh of `to`
 * (same L0 and boundary condition): to continue an orbit from one mesh to another. */
int gp_bif_tissue_interpolate(const gp_bif_tissue *from, const double *y_from, const gp_bif_tissue *to, double *y_to);
/* The state y on all N + 1 nodes: the displacement from the left end xi (xi_0 = 0) and the density
 * rho (the ends from the boundary condition), for evaluating it elsewhere (barycentric interpolation
 * on the nodes gp_bif_tissue_nodes). */
int gp_bif_tissue_fields(const gp_bif_tissue *t, const double *y, double *xi, double *rho);

/* ---- reference systems with known Lyapunov coefficients ------------------ */
/* Hopf normal form x' = mu x - w y + (a x - b y)(x^2 + y^2),
 * y' = w x + mu y + (b x + a y)(x^2 + y^2); parameter mu; Hopf at mu = 0
 * with l1 = 2a/w for the Euclidean normalisation <q, q> = 1. */
typedef struct gp_bif_normal_form {
  double mu, w, a, b;
} gp_bif_normal_form;
void gp_bif_normal_form_ode(gp_bif_normal_form *s, gp_bif_ode *ode);
/* Brusselator x' = A - (B + 1) x + x^2 y, y' = B x - x^2 y; parameter B;
 * steady (A, B/A), Hopf at B = 1 + A^2, omega = A. */
typedef struct gp_bif_brusselator {
  double A, B;
} gp_bif_brusselator;
void gp_bif_brusselator_ode(gp_bif_brusselator *s, gp_bif_ode *ode);

/* ---- linearisation -------------------------------------------------------- */
/* Dense Jacobian at y (n x n, column-major). */
int gp_bif_jacobian(const gp_bif_ode *ode, const double *y, double *J);
/* Eigenvalues of the Jacobian at the steady state, largest real part first
 * (of a pair the one with im > 0 first); re, im have n entries. */
int gp_bif_steady_eigs(const gp_bif_ode *ode, double *re, double *im);

/* ---- Hopf points ------------------------------------------------------------
 * The spectral abscissa a(par) = max Re mu of the steady state's Jacobian is
 * bracketed on [lo, hi] (a sign change required, GP_ENOCONV otherwise) and
 * its root found by Brent to xtol; there the critical eigenvalue must be a
 * complex pair (im > 1e-8: a Hopf point; otherwise `real_crossing`).
 * First Lyapunov coefficient (Kuznetsov, Elements of Applied Bifurcation
 * Theory, 3rd ed., eq. 10.52):
 *   l1 = 1/(2 w) Re[<p, C(q,q,qb)> - 2 <p, B(q, A^-1 B(q,qb))> + <p, B(qb, (2iw - A)^-1 B(q,q))>],
 * A q = i w q with <q, q>_W = 1 (the ODE's weights), A^T p = -i w p,
 * sum conj(p) q = 1.  B(u, v) = [J(y + h u) - J(y - h u)] v/(2h) and
 * C(u, v, w) by the second mixed central difference of J v in u and w
 * (h = 2e-5 and 2e-4 times |y| + 1 over |u|: truncation O(h^2) ~ 1e-10 and
 * 1e-8, rounding eps/h and eps/h^2); l1_err is |l1(h) - l1(2h)| (exact for
 * polynomial F, whose J is a polynomial of degree <= 2). */
typedef struct gp_bif_hopf {
  double param;      /* located parameter */
  double bracket;    /* final Brent bracket width */
  double omega;      /* imaginary part of the critical eigenvalue */
  double dmu;        /* d Re mu/d par at the Hopf point (central difference) */
  double l1;         /* first Lyapunov coefficient */
  double l1_err;     /* its finite-difference error estimate */
  int hopf;          /* 1: complex pair; 0: a real eigenvalue crosses */
  int mode;          /* tissue: mode index of the critical eigenvector (0 otherwise) */
  double L_coef;     /* |L amplitude| ~ L_coef sqrt(|par - param|) on the side where the orbit exists */
  double *qre, *qim; /* critical eigenvector (n each, owned; gp_bif_hopf_clear) */
} gp_bif_hopf;
int gp_bif_hopf_locate(const gp_bif_ode *ode, double lo, double hi, double xtol, gp_bif_hopf *h);
/* l1 (and omega, q, mode left as is) at the current parameter, which must be a
 * Hopf point: the critical pair's real part |re| <= 1e-6 (GP_EDOM otherwise). */
int gp_bif_lyapunov(const gp_bif_ode *ode, gp_bif_hopf *h);
void gp_bif_hopf_clear(gp_bif_hopf *h);
/* The change of stability nearest `value` (scanning value * factor^k and value / factor^k,
 * k = 1..maxsteps, for a sign change of the spectral abscissa), then gp_bif_hopf_locate
 * on that step.  The ODE's parameter must be positive along the scan. */
int gp_bif_hopf_near(const gp_bif_ode *ode, double value, double factor, int maxsteps, double xtol, gp_bif_hopf *h);

/* ---- time integration and periodic orbits -------------------------------- */
/* Integrate y' = F over [0, T] (rk8pd, GSL, relative and absolute tolerance
 * tol); if Phi is not NULL, the variational equation Phi' = J Phi from
 * Phi(0) = I alongside (n x n, column-major, out: the monodromy for T = period).
 * If obs_min/max/mean are not NULL, the observable's extremes and time mean
 * over the interval (sampled at every step and at nsample equispaced times). */
int gp_bif_integrate(const gp_bif_ode *ode, double *y, double T, double tol, double *Phi, double *obs_min,
                     double *obs_max, double *obs_mean);

typedef struct gp_bif_orbit {
  double period;
  double L_min, L_max, L_mean;
  int nmult;
  double *mre, *mim;   /* Floquet multipliers (n), largest modulus first; owned */
  double trivial_dist; /* |m - 1| of the multiplier nearest 1 */
  int trivial_index;
  double max_nontrivial; /* largest |m| among the others */
  int stable;            /* 1 stable, 0 unstable, -1 cannot tell (within 1e-6 of 1) */
  int newton_iters;      /* Newton (or chord) iterations */
  int monodromies;       /* variational integrations (Newton matrices + the final multipliers) */
  double residual;       /* ||phi_T(y0) - y0||_inf / (||y0||_inf) at the end */
  double *y0;            /* a point on the orbit (n), owned */
  int backtracks;        /* halvings of Newton steps (a trial point outside the domain or no fall in the residual) */
  int flow_steps;        /* iterations that took one period of the flow instead (no damped step lowered it) */
} gp_bif_orbit;
/* Newton shooting for (y0, T) with the phase condition F(y_k).(y_{k+1} - y_k) = 0 at
 * each iterate; the monodromy by the variational equations.  Damped: a step whose trial
 * point leaves the model's domain or does not lower the residual is halved (up to 12
 * times; o->backtracks).  Converged when the step is below 1e-9 and the residual below
 * 1e-7 relative.  GP_ENOCONV (with the residual reached, or why no damped step works)
 * otherwise, or if the orbit collapses onto the steady state. */
int gp_bif_orbit_shoot(const gp_bif_ode *ode, const double *y_guess, double T_guess, double tol, gp_bif_orbit *o);
/* Initial guess on the Hopf branch at parameter par: y* + 2 Re(z q), |z| from
 * the square-root law (requires l1 and dmu; GP_EDOM if the orbit is on the
 * other side). */
int gp_bif_orbit_guess_hopf(const gp_bif_ode *ode, const gp_bif_hopf *h, double par, double *y, double *T);
void gp_bif_orbit_clear(gp_bif_orbit *o);
/* The orbit a run settles onto: from the steady state perturbed by 1e-4, integrate
 * t_skip, estimate the period from the crossings over the next max(200, t_skip/10),
 * and shoot from there (run_period, run_amplitude: the run's estimates; may be NULL).
 * GP_ENOCONV if the run comes to rest or the shooting fails (an irregular run). */
int gp_bif_orbit_from_run(const gp_bif_ode *ode, double t_skip, double tol, gp_bif_orbit *o, double *run_period,
                          double *run_amplitude);
/* A long run of the same ODE from y: t_skip discarded (transient), then t_measure
 * sampled every 0.01 (at most 2e6 samples): the observable's extremes (parabola-
 * refined) and mean, and the period from the mean of the intervals between upward
 * crossings of the mean (each located on the cubic through four samples).
 * GP_ENOCONV if fewer than two crossings. */
int gp_bif_long_run(const gp_bif_ode *ode, double *y, double t_skip, double t_measure, double tol, double *period,
                    double *L_min, double *L_max, double *L_mean, int *ncross);

/* ---- the integrator (added: the functions above use GP_BIF_AUTO) ----------
 * GP_BIF_BDF: SUNDIALS CVODE, variable-order BDF with the exact Jacobian (dense LU;
 *   with the variational equation a block-diagonal modified Newton, src/bifurcation/stiff.c),
 *   for the stiff tissue (its diffusion rate grows like N^4); GP_EINVAL if growphase was
 *   built without CVODE.
 * GP_BIF_RK8PD: GSL's explicit rk8pd (the first implementation).
 * GP_BIF_AUTO: rk8pd for systems of at most GP_BIF_SMALL unknowns (the reference systems: not
 *   stiff, and BDF's global error at a given tolerance is ~100x rk8pd's: 1e-7 against 1e-9
 *   on the Bautin branch at tol 1e-11), otherwise BDF when available (gp_bif_integrator_default()). */
enum { GP_BIF_AUTO = 0, GP_BIF_BDF = 1, GP_BIF_RK8PD = 2 };
#define GP_BIF_SMALL 8
int gp_bif_integrator_default(void);
const char *gp_bif_integrator_name(int method); /* "bdf", "rk8pd" */
int gp_bif_integrate_with(int method, const gp_bif_ode *ode, double *y, double T, double tol, double *Phi,
                          double *obs_min, double *obs_max, double *obs_mean);
int gp_bif_orbit_shoot_with(int method, const gp_bif_ode *ode, const double *y_guess, double T_guess, double tol,
                            gp_bif_orbit *o);
int gp_bif_orbit_from_run_with(int method, const gp_bif_ode *ode, double t_skip, double tol, gp_bif_orbit *o,
                               double *run_period, double *run_amplitude);
int gp_bif_long_run_with(int method, const gp_bif_ode *ode, double *y, double t_skip, double t_measure, double tol,
                         double *period, double *L_min, double *L_max, double *L_mean, int *ncross);

/* ---- the stability boundary as a curve (src/bifurcation/boundary.c) --------
 * For each values[i] of parameter vid, the value of parameter aid at which
 * the steady state first loses stability going from `from` to `to` (the
 * state must be stable at `from` for the first point; later points continue
 * from the secant prediction), located by Brent to xtol, with the mode index,
 * omega and l1 there (l1 on meshes that grow with the mode, below).  Events between neighbouring points, located by
 * bisection in vid to 1e-9 relative: "double_hopf" (the critical mode changes:
 * two pairs on the imaginary axis at once), "hopf_meets_real" (the critical
 * eigenvalue becomes real), "generalized_hopf" (l1 changes sign). */
typedef struct gp_bif_boundary_point {
  double value, along; /* NAME, NAME2 */
  double bracket;      /* Brent bracket in NAME2 */
  double omega, l1, l1_err;
  int mode, hopf;
  /* l1 and l1_err above are gp_bif_hopf_criticality's at this point (meshes N1 = max(48, 4 mode + 8)
   * and N2 = N1 + 16, l1 from N2, l1_err = max(finite-difference estimate, |l1(N1) - l1(N2)|)); l1_N
   * is l1 on the boundary's own mesh N (the sign the generalized_hopf search bisects), l1_mesh_diff
   * |l1(N1) - l1(N2)|.  If the criticality meshes fail or disagree on the mode: l1 = l1_N,
   * l1_err >= |l1| ("undecided"), N1 = N2 = 0, l1_mesh_diff NAN. */
  double l1_N, l1_mesh_diff;
  int N1, N2;
} gp_bif_boundary_point;
typedef struct gp_bif_boundary_event {
  char type[24];
  double value, along;
  int mode_a, mode_b; /* the critical modes on either side */
  double bracket;     /* bisection width in NAME */
} gp_bif_boundary_event;
#define GP_BIF_EVENTS_MAX 64
typedef struct gp_bif_boundary_result {
  int n;
  gp_bif_boundary_point *points; /* owned: gp_bif_boundary_free */
  int nevents;
  gp_bif_boundary_event ev[GP_BIF_EVENTS_MAX];
} gp_bif_boundary_result;
int gp_bif_boundary(const gp_params *p, int N, int vid, const double *values, int count, int aid, double from,
                    double to, double xtol, gp_bif_boundary_result *r);
void gp_bif_boundary_free(gp_bif_boundary_result *r);
/* The defaults of `growphase boundary` and gp.boundary, one set for both front ends: mesh N = 48,
 * xtol = 1e-12 and the range of NAME2 = aid searched when none is given: kappa from 10 down to
 * 1e-3, any other parameter from 100x its value in p down to 1/100 of it (GP_EINVAL, naming the
 * parameter, if that value is not positive; from, to NAN then; the value is read with gp_par, so
 * marked used).  aid = -1: mesh and xtol only
 * (p may be NULL). */
typedef struct gp_bif_boundary_defaults_t {
  int mesh;
  double xtol;
  double from, to;
} gp_bif_boundary_defaults_t;
int gp_bif_boundary_defaults(gp_params *p, int aid, gp_bif_boundary_defaults_t *d);
/* Words for the result: what an event type means; a point's criticality (gp_bif_criticality_word
 * at a Hopf point, else "real crossing (no Hopf point)"). */
const char *gp_bif_boundary_event_what(const char *type);
const char *gp_bif_boundary_point_word(const gp_bif_boundary_point *q);

/* ---- the orbit branch by pseudo-arclength continuation (src/bifurcation/branch.c) ----
 * From the Hopf point h (located on this ODE, with l1 and dmu) over the parameter range
 * from .. to (which must contain h->param): a first orbit shot at a fixed parameter from
 * the square-root law's guess, then bordered Newton on (y, T, p) with the phase condition
 * and the pseudo-arclength condition in the scaled norm
 * |dz|^2 = |dy|^2/n + (dT/T_hopf)^2 + (dp/|to - from|)^2, step 1/count (adapted in
 * [1/(256 count), 2/count]), until the branch leaves the range, the orbit shrinks onto a
 * steady state, 4 count + 8 points, or the corrector fails at the smallest step
 * ("branch_end").  Events: "fold" (dp/ds changes sign; located by regula falsi on dp/ds,
 * `bracket` the parameter interval of the last two evaluations), "period_doubling" (a real
 * multiplier through -1) and "torus" (Neimark-Sacker: a complex pair through the unit circle),
 * each located by regula falsi on |m| - 1 of that multiplier along the step (re-shooting at
 * intermediate points; `bracket` the parameter interval still bracketing the sign change,
 * mult_re/mult_im/angle the multiplier there), "stability_change" (the verdict differs between
 * neighbours otherwise; not located: `bracket` the interval).
 * Every point's orbit has its Floquet multipliers (monodromy at max(tol, 1e-8)). */
typedef struct gp_bif_branch_point {
  double param;
  gp_bif_orbit orbit;   /* period, L range, multipliers, stable, y0 (owned) */
  double amplitude;     /* (L_max - L_min)/2 */
  double sqrt_law;      /* h->L_coef sqrt|param - h->param| (NAN without L_coef) */
  double tangent_param; /* dp/ds of the unit tangent */
  double ds;            /* the step that reached this point (0 for the first) */
} gp_bif_branch_point;
typedef struct gp_bif_branch_event {
  char type[24]; /* "fold", "stability_change", "branch_end" */
  double param, period, amplitude, bracket;
  int index;                       /* the branch point before it */
  int stable_before, stable_after; /* 1, 0, -1 cannot tell, -2 not applicable */
  /* period_doubling, torus: the crossing Floquet multiplier at the located point and its argument
   * (pi for period doubling, the torus angle theta in (0, pi) for a pair exp(+-i theta)); NAN otherwise */
  double mult_re, mult_im, angle;
} gp_bif_branch_event;
typedef struct gp_bif_branch {
  int n, cap;
  gp_bif_branch_point *pts; /* owned: gp_bif_branch_free */
  int nevents;
  gp_bif_branch_event ev[GP_BIF_EVENTS_MAX];
  char end[200]; /* why the continuation stopped */
} gp_bif_branch;
int gp_bif_orbit_continue(int method, const gp_bif_ode *ode, const gp_bif_hopf *h, double from, double to, int count,
                          double tol, gp_bif_branch *b);
void gp_bif_branch_free(gp_bif_branch *b);

/* ---- the orbit command as one call (src/bifurcation/driver.c) -------------
 * What `growphase orbit` and gp.orbit compute, in this order: the semi-discrete model
 * of p on `mesh` intervals; the Hopf point (with `vary`: located along it in
 * [vary_from, vary_to]; with start hopf: the one nearest the given value of hopf_param,
 * gp_bif_hopf_near with factor 1.1, 40 steps), GP_EDOM if the steady state loses
 * stability there through a real eigenvalue; then either one orbit (start run:
 * gp_bif_orbit_from_run_with t_skip; start hopf: shooting from the square-root law's
 * guess), shot again on `check_mesh` intervals from the first one interpolated if
 * check_mesh > 0, or (vary) the branch by gp_bif_orbit_continue with vary_count.
 * Options are not range-checked here beyond what the called functions check (the front
 * ends check them against their option tables). */
enum { GP_BIF_START_DEFAULT = -1, GP_BIF_START_RUN = 0, GP_BIF_START_HOPF = 1 };
#define GP_BIF_PARAM_NONE (-2) /* hopf_param: no continuation parameter (start run only) */
typedef struct gp_bif_orbit_opts {
  int mesh;       /* N, 8..GP_BIF_NMAX (32) */
  int start;      /* GP_BIF_START_*: default run, hopf with vary */
  int hopf_param; /* parameter id; -1: kappa (with vary: the vary parameter); GP_BIF_PARAM_NONE */
  double t_skip;  /* start run: the run's length (3000) */
  double tol;     /* Newton tolerance of the shooting (1e-10) */
  int check_mesh; /* N2 > 0: the mesh check; 0 none */
  int integrator; /* GP_BIF_AUTO (gp_bif_integrator_default()), GP_BIF_BDF, GP_BIF_RK8PD */
  int vary;       /* parameter id of the branch, -1: one orbit */
  double vary_from, vary_to;
  int vary_count;
  /* (added) the P1 time-stepper's cross-check of one orbit: check_run > 0 periods of the accurate
   * scheme (gp_stepper_run, ark4, uniform meshes halved to check_run_tol in L) started from the orbit's
   * state y0 (the Chebyshev fields interpolated onto each level's P1 mesh), its period and L extremes
   * measured against the orbit's; 0 none */
  double check_run;
  double check_run_tol; /* absolute tolerance in L of that run (NAN: 1e-6 L0) */
  /* (added) start run: 0 on `mesh` itself; else the start run and a first orbit on start_mesh
   * intervals (cheaper: the run is most of the cost), that orbit interpolated onto `mesh` and shot
   * there (the run's period is checked against the start_mesh orbit, the ODE it ran) */
  int start_mesh;
} gp_bif_orbit_opts;
void gp_bif_orbit_opts_init(gp_bif_orbit_opts *o);
/* The P1 accurate time-stepper (src/stepper) run from an orbit's state for `periods` orbit periods.
 * Upward crossings of the orbit's L_mean (each on the cubic through four rows; rows every period/400);
 * the run's answer is its last whole period: period = the last interval between crossings, L extremes
 * within it (parabola through three rows); the drifts are the last period's values minus the previous
 * one's (how far the run still moves: its transient).  The run's own error: L_err, the stepper's
 * Richardson estimate of L (largest over the rows); amplitude_err = L_err/amplitude, period_err =
 * 2 L_err/(|dL/dt| at the crossings (smallest) * period).  The relative differences include the orbit's
 * mesh error (the Chebyshev mesh) and the run's transient (the P1 orbit differs from the Chebyshev one
 * by the P1 error, which the run approaches like the largest nontrivial multiplier per period). */
typedef struct gp_bif_run_check {
  double periods, tol;                    /* asked for; tol the stepper's (absolute in L) */
  double period, L_min, L_max, amplitude; /* the run's last period; amplitude = (L_max - L_min)/2 */
  double period_mean;                     /* mean interval between the first and last crossings */
  double period_drift, amplitude_drift;   /* last period minus the one before */
  double period_rel, amplitude_rel;       /* (run - orbit)/orbit */
  double L_err, period_err, amplitude_err;
  double dx;      /* the finest level's element length */
  int levels;     /* mesh levels run */
  int crossings;  /* upward crossings measured */
  double seconds; /* wall-clock time of the run (all levels) */
} gp_bif_run_check;
typedef struct gp_bif_orbit_report {
  int admitted;       /* 1 once the semi-discrete model was built (0: p refused by gp_bif_tissue_alloc) */
  int mesh;           /* N */
  int n;              /* unknowns of the semi-discrete model (2N - 1): the length of orbit.y0 */
  int method;         /* the integrator used (GP_BIF_BDF or GP_BIF_RK8PD) */
  int param_id;       /* the parameter of the Hopf point / branch (-1 none) */
  int start_hopf;     /* 1: started from the Hopf point */
  int have_hopf;      /* hopf below is filled */
  gp_bif_hopf hopf;   /* owned */
  int hopf_mode;      /* gp_bif_tissue_mode_index of its eigenvector */
  int have_orbit;     /* one orbit (no vary): orbit, X below */
  gp_bif_orbit orbit; /* owned */
  double *X;          /* the N + 1 Chebyshev nodes (owned) */
  double run_period, run_amplitude, t_skip; /* start run: the run's estimates (NAN otherwise) */
  int run_agrees;                           /* start run: |run_period - period| <= 1e-3 period */
  double settle_time;   /* period ln(1e-8)/ln|m|max: a run's time to settle onto a stable orbit to 1e-8 (NAN) */
  int check_mesh;       /* N2 > 0: check below is filled */
  gp_bif_orbit check;   /* owned */
  int have_branch;      /* vary: branch below is filled */
  gp_bif_branch branch; /* owned */
  double seconds;       /* wall-clock time of the computation */
  gp_params inputs;     /* p with the parameters the result depends on marked used (the JSON's "inputs") */
  /* (added) check_run > 0: the P1 time-stepper from the orbit's state (see gp_bif_orbit_opts) */
  int have_run_check;
  gp_bif_run_check run_check;
  /* (added) start_mesh > 0: the start run's mesh and the period and L extremes of the orbit shot there */
  int start_mesh;
  double start_period, start_L_min, start_L_max;
} gp_bif_orbit_report;
/* Fills *r (gp_bif_orbit_report_free it whatever the status; on failure only `admitted`
 * and what was computed before the failure are meaningful). */
int gp_bif_orbit_solve(const gp_params *p, const gp_bif_orbit_opts *o, gp_bif_orbit_report *r);
void gp_bif_orbit_report_free(gp_bif_orbit_report *r);
/* Words for the result: the method sentence of the integrator, the criticality of l1 +- l1_err
 * ("undecided" if |l1| <= 10 l1_err, else "supercritical"/"subcritical"), the stability verdict
 * of an orbit's `stable`, and what a branch event type means. */
const char *gp_bif_orbit_method(int method);
const char *gp_bif_criticality_word(double l1, double l1_err);
const char *gp_bif_stable_word(int stable);
const char *gp_bif_branch_event_what(const char *type);

/* ---- criticality of a Hopf point found by the linear spectrum (src/bifurcation/criticality.c) ----
 * The Hopf point of parameter `id` at `value` (a `track` crossing with frequency omega = |im| > 0,
 * mode index mode_hint or 0) on the semi-discrete model of p: on the meshes N1 = max(48,
 * 4 mode_hint + 8) and N2 = N1 + 16 the pair nearest (0, omega) is followed by a secant on its
 * real part from `value` to |re| <= 1e-12, and l1 (Kuznetsov's formula, gp_bif_lyapunov) computed
 * there for that pair, also where other eigenvalues are unstable (others_unstable > 0: the orbit
 * born there is unstable whatever l1).  l1 from N2; l1_err = max(its finite-difference estimate,
 * |l1(N1) - l1(N2)|); verdict -1 supercritical, +1 subcritical, 0 undecided (|l1| <= 10 l1_err, or
 * the two meshes disagree on the mode).  Refused like gp_bif_tissue_alloc: GP_EINVAL unless the
 * model is active, one part, d = 1, rho_bc = rho0 or neumann (rho_bc = zero: GP_EDOM). */
typedef struct gp_bif_criticality {
  double param;        /* the semi-discrete Hopf point (mesh N2) */
  double omega, dmu;   /* frequency, d re mu/d par */
  double l1, l1_err;   /* first Lyapunov coefficient and its error estimate */
  double l1_mesh_diff; /* |l1(N1) - l1(N2)| */
  int verdict;         /* -1 supercritical, 1 subcritical, 0 undecided */
  int mode;            /* mode index of the critical eigenvector (N2) */
  int others_unstable; /* other eigenvalues with re > 0 there */
  int N1, N2;
} gp_bif_criticality;
int gp_bif_hopf_criticality(const gp_params *p, int id, double value, double omega, int mode_hint,
                            gp_bif_criticality *c);
const char *gp_bif_verdict_word(int verdict); /* "supercritical", "subcritical", "undecided" */

#ifdef __cplusplus
}
#endif
#endif /* GP_BIFURCATION_H */
