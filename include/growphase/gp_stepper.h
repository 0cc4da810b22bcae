/*
 * gp_stepper.h - the full nonlinear 1-D model integrated in time on a P1 mesh
 * whose nodes are material points (an updated-Lagrangian scheme, Belytschko,
 * Liu & Moran, "Nonlinear finite elements for continua and structures", ch. 4;
 * paper Sec. S8).
 *
 * The model in the material coordinate X (MODEL.md, confirmed in
 * src/stepper/stepper.c and by tests/stepper against an independent
 * Chebyshev discretisation of the paper's Eulerian equations, Sec. S3):
 *   lambda = dx/dX,  sigma = E (1 - 1/lambda) + (eta/lambda) d_X v - zeta f(rho),
 *   d_X sigma = gamma lambda v,  sigma = sigma_b (imposed) or 0 (active) at both ends,
 *   d_t (rho lambda) = lambda kappa rho (1 - rho/rho0) + D d_X((1/lambda) d_X rho).
 *
 * Life cycle: gp_stepper_alloc(max_nodes) -> gp_stepper_init(model, opts) ->
 * gp_stepper_advance(t) ... (get length, fields) -> gp_stepper_free.  Or the
 * whole run at once: gp_stepper_run, which fills a gp_stepper_traj and then
 * gp_stepper_analyse classifies it.  Workspaces are sized from integers and
 * never own each other; memory is O(max_nodes).  The caller frees what it
 * allocates (gp_stepper_traj_free for a trajectory filled by gp_stepper_run).
 */
#ifndef GP_STEPPER_H
#define GP_STEPPER_H

#include <signal.h>
#include <stddef.h>

#include "growphase/gp_model.h"
#include "growphase/gp_progress.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum gp_scheme {
  GP_SCHEME_PAPER = 0, /* forward Euler (diffusion backward Euler), periodic remeshing */
  GP_SCHEME_ACCURATE   /* adaptive in time (see gp_integrator), mesh refined until the L error meets tol */
} gp_scheme;

/* Time integrator of the accurate scheme. */
typedef enum gp_integrator {
  GP_INTEGRATOR_AUTO = 0, /* ARK4 */
  GP_INTEGRATOR_RK8PD,    /* explicit Dormand-Prince 8(5,3), gsl_odeiv2_step_rk8pd */
  GP_INTEGRATOR_ARK4,     /* additive Runge-Kutta ARK4(3)6L[2]SA (Kennedy & Carpenter 2003):
                             diffusion implicit (ESDIRK, one SPD tridiagonal solve per stage),
                             motion and turnover explicit; embedded third-order error estimate */
  GP_INTEGRATOR_ARKODE    /* the same tableau on SUNDIALS ARKODE's ARKStep (its step control, root
                             finding for the remeshing instant, ARKStepResize); optional at build
                             time: gp_stepper_init refuses it with GP_EINVAL when absent */
} gp_integrator;
/* "auto", "rk8pd", "ark4", "arkode"; gp_integrator_parse returns -1 for an unknown name. */
const char *gp_integrator_name(gp_integrator i);
int gp_integrator_parse(const char *name);
/* The ARK4 tableau (row-major s x s explicit and implicit matrices, the weights
 * b and the embedded weights bh); returns the number of stages s.  Exposed so
 * that tests can check its order conditions independently. */
int gp_stepper_ark_tableau(const double **ae, const double **ai, const double **b, const double **bh);

/* The accurate scheme's meshes, both halved level by level until the error estimate meets tol. */
typedef enum gp_mesh {
  GP_MESH_AUTO = 0, /* ends with the accurate scheme's ark4 (adaptive steps), else uniform (the default) */
  GP_MESH_UNIFORM,  /* each part remeshed uniformly at dx when its largest element reaches dx */
  GP_MESH_ADAPTIVE, /* element sizes from dx (where the solution is most curved) to 16 dx, set at each
                       remeshing by equidistributing a second-derivative indicator (src/stepper/mesh.c) */
  GP_MESH_SPLIT,    /* ark4 only: uniform at the start, then each element longer than dx cut into equal
                       pieces at the end of a step, no other node moved (src/stepper/mesh.c) */
  GP_MESH_ENDS      /* ark4 only: elements of dx within 2 ell of the ends and the interface, graded to 16 dx
                       in the interior, set at each remeshing (src/stepper/mesh.c) */
} gp_mesh;
/* "auto", "uniform", "adaptive", "split", "ends"; gp_mesh_parse returns -1 for an unknown name. */
const char *gp_mesh_name(gp_mesh m);
int gp_mesh_parse(const char *name);

/* The user's inputs (outputs are in gp_stepper_state and gp_stepper_traj; the
 * test-only knobs - fixed steps, the LAPACK reference path, explicit
 * diffusion - are in the private src/stepper/stepper_test.h). */
typedef struct gp_stepper_opts {
  gp_scheme scheme;
  double dt;                         /* paper: time step; default (NAN) 1e-2 tau (smallest tau of the parts) */
  double dx;                         /* largest current element length; default (NAN) 5e-2 ell (paper) or from tol */
  double tol;                        /* accurate: target absolute error in L(t); default (NAN) 1e-6 L0 */
  double t_end;                      /* end time (> 0) */
  double every;                      /* output interval; default (NAN) t_end/1000 */
  double lambda_init;                /* initial uniform stretch; 1 (u = 0) is the paper's initial state */
  int force;                         /* run even beyond the forward-Euler stability limit */
  gp_integrator integrator;          /* accurate: time integrator (default AUTO) */
  volatile sig_atomic_t *stop;       /* if given and nonzero at an output time, gp_stepper_run stops there
                                  with GP_EINTR, keeping the rows so far (for signal handlers) */
  struct gp_progress_hook *progress; /* if given, called at every output time with the pass's mesh level and t
                                        (gp_progress.h); a nonzero return stops the run there with GP_EINTR */
  gp_mesh mesh;                      /* accurate: the meshes (gp_mesh; default AUTO: ends with ark4, else uniform) */
  /* An initial state other than the uniform one (NULL: x = lambda_init X, rho = rho0).  One part only:
   * called by gp_stepper_init (so once per mesh level of the accurate scheme) for every node of the
   * initial mesh, with its material coordinate X in [-L0/2, L0/2] (left end first), it returns the
   * node's position *x (increasing in X) and density *rho (ignored without the active drive; the
   * Dirichlet ends keep rho_bc).  A nonzero return refuses the state (GP_EINVAL).  The initial mesh is
   * built for the stretch lambda_init: give the state's largest stretch, so that no element starts
   * above dx.  (Added for `growphase orbit --check-run`: the orbit's state on the P1 mesh.) */
  int (*initial_state)(void *ctx, double X, double *x, double *rho);
  void *initial_ctx;
} gp_stepper_opts;

/* Defaults: paper scheme, everything else NAN/0 except lambda_init = 1. */
void gp_stepper_opts_init(gp_stepper_opts *o);

typedef struct gp_stepper gp_stepper;

/* Workspace for at most `max_nodes` nodes (>= 3).  NULL if out of memory. */
gp_stepper *gp_stepper_alloc(int max_nodes);
void gp_stepper_free(gp_stepper *s);
/* Node capacity needed to run `m` to t_end at the options' dx (an upper
 * estimate of the largest length reached, divided by the element length). */
int gp_stepper_nodes_needed(const gp_model *m, const gp_stepper_opts *o, long *nodes);

/* Mesh the initial state (x in (-L0/2, L0/2), u = 0 or lambda_init, rho = rho0,
 * left part first) and resolve the defaults of `o`.  GP_EINVAL on bad options,
 * GP_EUNSTABLE if dt is beyond the forward-Euler limit and !force. */
int gp_stepper_init(gp_stepper *s, const gp_model *m, const gp_stepper_opts *o);
/* Advance to time t (>= current time; the paper scheme stops on the step
 * that reaches t, rounding to whole steps).  On blow-up (NaN, lambda <= 0,
 * rho < 0) the state is the last good one and GP_EUNSTABLE names its time. */
int gp_stepper_advance(gp_stepper *s, double t);

/* Current time, total length, its rate, and the part lengths (L_l = L, L_r = 0 for one part). */
typedef struct gp_stepper_state {
  double t, L, dLdt, L_l, L_r;
  double lambda_min, lambda_max, rho_min, rho_max;
  double cells; /* total cell number, sum of rho over the lumped dual cells */
  int nodes;
  long steps, remeshes, rhs_evals;
  long rejected; /* accurate scheme: rejected trial steps */
  long retaken;  /* accurate scheme: steps retaken shorter so as to remesh when the largest element reaches dx */
} gp_stepper_state;
int gp_stepper_get(gp_stepper *s, gp_stepper_state *st);
/* Copy the nodal fields (each array of length >= nodes; NULL to skip):
 * current position x, displacement u = x - X, velocity v, density rho. */
int gp_stepper_fields(gp_stepper *s, double *x, double *u, double *v, double *rho, int *nodes);
/* Resolved options (defaults filled in by gp_stepper_init). */
const gp_stepper_opts *gp_stepper_options(const gp_stepper *s);
/* Forward-Euler stability limit of the current state: the largest stable dt
 * and which term sets it ("viscous relaxation", "diffusion", "turnover", "activity"). */
double gp_stepper_dt_limit(gp_stepper *s, const char **which);
/* The term that sets the limit, as data (the text above adds its formula). */
typedef enum gp_dt_term { GP_DT_VISCOUS = 0, GP_DT_DIFFUSION, GP_DT_ACTIVITY, GP_DT_TURNOVER } gp_dt_term;
/* "viscous relaxation", "explicit diffusion", "activity", "turnover". */
const char *gp_dt_term_name(gp_dt_term t);
/* gp_stepper_dt_limit with the term as an enum (term may be NULL). */
double gp_stepper_dt_limit_term(gp_stepper *s, gp_dt_term *term);

/* ---- whole runs --------------------------------------------------------- */
typedef struct gp_stepper_traj {
  size_t n, cap;
  double *t, *L, *dLdt, *L_l, *L_r;
  double *L_err; /* accurate scheme: estimated error of L (NAN for the paper scheme) */
  long steps, remeshes, rhs_evals;
  int nodes_final;
  double dx_used, dt_used, tol;
  int levels; /* accurate: mesh levels run (3 at least) */
  double
      observed_order; /* accurate: log2 of the ratio of the last two level differences (2 expected), NAN if unknown */
  gp_integrator integrator; /* accurate: the integrator used (AUTO resolved) */
  long rejected;            /* accurate: rejected steps (error too large or a fault in a trial stage) */
  long retaken;             /* accurate: steps retaken shorter to remesh on time (see gp_stepper_state) */
  double seconds;
  double dt_limit[2]; /* forward-Euler stability limit (gp_stepper_dt_limit) of the initial and the final state */
  const char *dt_limit_by[2];  /* the term that sets each, with its formula (a static string) */
  gp_dt_term dt_limit_term[2]; /* the same term as data */
  int failed;                  /* 1 if the run stopped early (blow-up); t[n-1] is the last good time */
  char message[256];
  gp_mesh mesh;    /* accurate: the meshes used (AUTO resolved) */
  double time_err; /* accurate: the estimate of the time integration's error in L, the largest over the rows
                      (|L(10 atol) - L(atol)| on the last level, or, when the sum was above tol,
                      |L(atol) - L(atol/10)| or between the two tightest passes; included in L_err), NAN if none */
  double est_div;  /* accurate: the spatial estimate is |L_h - L_2h| / est_div (1: the level difference itself;
                      2^p - 1: Richardson with the order p, row by row on uniform and split meshes, of the
                      largest difference at every row on ends meshes; run.c), NAN if none */
} gp_stepper_traj;
void gp_stepper_traj_init(gp_stepper_traj *tr);
void gp_stepper_traj_free(gp_stepper_traj *tr);

/* Called at every output time with the workspace (fields may be read). Nonzero stops the run. */
typedef int (*gp_stepper_snapshot_fn)(gp_stepper *s, double t, void *user_data);

/* Integrate `m` with options `o` from 0 to o->t_end, recording a row every
 * o->every.  The accurate scheme repeats the run on meshes halved until the
 * estimated error of L (|L_h - L_{2h}|/(2^p - 1), Richardson with the order p
 * observed over three levels at least, clamped to [1, 2]; p = 2 for P1 in the
 * asymptotic range) is below tol at every output time (once three halvings show
 * an order in 1.5..2.5, the levels between the predicted final dx's coarser
 * neighbour and the current one are skipped; the estimate still comes from a
 * plain halving).  On blow-up the
 * trajectory up to the last good time is kept, tr->failed is set and the
 * status is GP_EUNSTABLE. */
int gp_stepper_run(const gp_model *m, const gp_stepper_opts *o, gp_stepper_traj *tr, gp_stepper_snapshot_fn snap,
                   void *user_data);

/* ---- classifying a trajectory -------------------------------------------
 * A verdict rests on evidence, and the evidence is in the summary:
 *   REST        the deviation from L* stays within the trajectory's own error
 *               estimate over its last tenth (accurate scheme), or ln|dL/dt|
 *               has a linear tail whose rate agrees with the slowest decay
 *               rate mu_1 of the linearisation and the distance to L* agrees
 *               with (dL/dt)/mu_1;
 *   GROWS       dL/dt has settled at its closed-form asymptote, or has settled
 *               (not falling) with L beyond 3 times any steady size;
 *   OSCILLATES  dL/dt changes sign at least 3 times: period, and whether the
 *               swings of L grow, decay or have settled;
 *   UNDECIDED   otherwise, with the reason and an estimate of the t_end that
 *               would decide (NAN where none can be given).
 * The references (L*, mu_1, the asymptote) come from the model: gp_stepper_expect,
 * filled by gp_trajectory_expect (gp_scene.h).  gp_stepper_analyse without
 * them classifies from the trajectory alone, more cautiously (REST only when
 * the remaining change (dL/dt)/rate is below 1e-4 L; GROWS only when dL/dt
 * has settled, is not falling and L > 3 L(0)). */
typedef enum gp_outcome {
  GP_OUTCOME_REST = 0, /* "comes to rest" */
  GP_OUTCOME_GROWS,    /* "grows without bound" */
  GP_OUTCOME_OSCILLATES,
  GP_OUTCOME_UNDECIDED /* "undecided by t_end" */
} gp_outcome;
const char *gp_outcome_name(gp_outcome o);
/* "rest", "grows", "oscillates", "undecided": one word, for JSON and CSV. */
const char *gp_outcome_word(gp_outcome o);

/* The rule a verdict rests on. */
typedef enum gp_evidence {
  GP_EVIDENCE_NONE = 0,       /* undecided */
  GP_EVIDENCE_WITHIN_ERROR,   /* REST: |L - L*| within the trajectory's error estimate */
  GP_EVIDENCE_TAIL_RATE,      /* REST: exponential tail at the rate mu_1, pointing at L* */
  GP_EVIDENCE_TAIL_ALONE,     /* REST without references: remaining change < 1e-4 L */
  GP_EVIDENCE_ASYMPTOTE,      /* GROWS: dL/dt settled at its asymptote */
  GP_EVIDENCE_BEYOND_STEADY,  /* GROWS: dL/dt settled, L beyond 3 times any steady size */
  GP_EVIDENCE_SETTLED_RISING, /* GROWS without references: dL/dt settled, not falling, L > 3 L(0) */
  GP_EVIDENCE_SIGN_CHANGES    /* OSCILLATES: >= 3 sign changes of dL/dt */
} gp_evidence;
/* "none", "within_error_estimate", "tail_rate", ... */
const char *gp_evidence_name(gp_evidence e);

/* Trend of an oscillation's swings (ln of the swing fitted against time). */
typedef enum gp_amplitude {
  GP_AMPLITUDE_UNKNOWN = 0, /* fewer than 3 swings */
  GP_AMPLITUDE_GROWS,       /* more than 5% a period */
  GP_AMPLITUDE_DECAYS,      /* less than -5% a period */
  GP_AMPLITUDE_SETTLED      /* within 5% a period */
} gp_amplitude;
/* "unknown", "grows", "decays", "settled". */
const char *gp_amplitude_name(gp_amplitude a);

/* What the model says a trajectory should do (NAN / -1 where unknown). */
typedef struct gp_stepper_expect {
  int steady_exists;       /* 1 a uniform steady state exists, 0 none (phase rule), -1 unknown */
  int steady_stable;       /* 1 linearly stable, 0 unstable, -1 unknown */
  double L_star;           /* its total length */
  double mu1;              /* slowest decay rate (> 0) of the linearisation about it */
  double growth_asymptote; /* limit of dL/dt on the growing branch (> 0) */
  char mu1_source[96];     /* "closed form (S3)", "2x2 closed form, odd modes", "spectrum (dense, N = 64)" */
} gp_stepper_expect;
/* Everything unknown. */
void gp_stepper_expect_init(gp_stepper_expect *e);

typedef struct gp_stepper_summary {
  gp_outcome regime;
  gp_evidence evidence;
  char reason[256]; /* the verdict and the numbers it rests on, in words */
  double t_final, L_final, dLdt_final;
  double L_err; /* the trajectory's own error estimate of L over its tail (accurate: max(tol, L_err)); NAN if none */
  /* references used (copied from gp_stepper_expect; NAN if none) */
  double L_star, mu1, growth_asymptote;
  double deviation;       /* L_final - L_star */
  double relaxation_rate; /* fitted decay rate of |dL/dt| (REST, or a decaying tail), else NAN */
  double relaxation_window[2];
  int relaxation_linear;     /* 1 if the window is the linear regime (|dL/dt| <= 1e-4 of its largest)
                                or the rates of its two halves agree to 3%; 0 otherwise (the rate may
                                then be biased high by the nonlinear approach: S1 at t = 200, 12%) */
  double rate_ratio;         /* relaxation_rate / mu1 */
  double L_extrapolated;     /* L_final + dLdt_final / relaxation_rate (the tail's limit), NAN if no tail */
  double tail_change;        /* (dL/dt(end) - dL/dt(70% of rows))/|dL/dt(end)|: 0 when settled */
  double growth_rate;        /* dL/dt at the end (GROWS), else NAN */
  double growth_exponent;    /* fitted p of L - L0 ~ t^p over the second half (GROWS/UNDECIDED), else NAN */
  double oscillation_period; /* from the zero crossings of dL/dt, NAN if fewer than 3 */
  int oscillation_decays;    /* -1 unknown, 0 no, 1 yes (amplitude == DECAYS) */
  gp_amplitude amplitude;    /* trend of the swings */
  double amplitude_rate;     /* fitted d ln(swing)/dt, NAN if fewer than 3 swings */
  int crossings;             /* sign changes of dL/dt */
  double t_end_needed;       /* UNDECIDED: an estimate of the t_end that would decide, NAN if none */
} gp_stepper_summary;
/* Classify from the trajectory alone (see above). */
int gp_stepper_analyse(const gp_stepper_traj *tr, gp_stepper_summary *sum);
/* Classify against the model's references `ex` (NULL: as gp_stepper_analyse). */
int gp_stepper_classify(const gp_stepper_traj *tr, const gp_stepper_expect *ex, gp_stepper_summary *sum);

#ifdef __cplusplus
}
#endif
#endif /* GP_STEPPER_H */
