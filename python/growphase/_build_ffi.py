"""_build_ffi.py - the one cffi declaration of the growphase extension (API mode).

Every C declaration the Python package uses is here, and only here: the functions it
calls and the struct members it reads, with ``...;`` for the rest, so that cffi takes
the struct layouts from the real headers (include/growphase/*.h) when the extension is
compiled.  After a change to a public header only this file needs adapting.

CMake runs ``python3 _build_ffi.py OUT.c`` to emit the C source of the extension
``growphase._gp`` and compiles it itself (CMakeLists.txt, option GP_PYTHON), linked to
the static libgrowphase.a; nothing here compiles.
"""
import sys

import cffi

CDEF = r"""
/* gp_status.h */
typedef enum gp_status { GP_OK, GP_EINVAL, GP_EDOM, GP_EPARSE, GP_ENOMEM, GP_ELAPACK, GP_EARPACK,
  GP_ENOCONV, GP_EUNSTABLE, GP_EOVERFLOW, GP_EIO, GP_EINTR, ... } gp_status;
const char *gp_status_name(int status);
const char *gp_last_error(void);
int gp_last_status(void);
void gp_clear_error(void);
const char *gp_version(void);

/* gp_params.h */
#define GP_NPARAMS ...
typedef enum gp_range { GP_R_POS, GP_R_NONNEG, GP_R_FINITE, GP_R_INT1, GP_R_INT0, GP_R_ENUM, ... } gp_range;
typedef struct gp_param_info { const char *name; double def; gp_range range; char group; const char *desc; ...; }
  gp_param_info;
typedef struct gp_params { double v[...]; unsigned char given[...]; unsigned char used[...]; ...; } gp_params;
const gp_param_info *gp_param_info_of(int id);
int gp_param_lookup(const char *name);
const char *gp_param_range_text(int id);
void gp_params_init(gp_params *p);
int gp_params_assign(gp_params *p, const char *assignment);
int gp_params_set_value(gp_params *p, int id, double value);
double gp_par(gp_params *p, int id);
const char *gp_rho_bc_name(int v);

/* gp_result.h */
typedef enum gp_out_kind { GP_OUT_NUM, GP_OUT_WORD, GP_OUT_BOOL, GP_OUT_NULL, GP_OUT_ARRAY, ... } gp_out_kind;
typedef struct gp_out { char name[...]; gp_out_kind kind; double num; double err; char word[...]; int b;
  double *arr; size_t n; ...; } gp_out;
typedef struct gp_result { char quantity[...]; int nout; gp_out out[...]; char method[...]; char reason[...];
  char assumptions[...]; double seconds; ...; } gp_result;
void gp_result_init(gp_result *r, const char *quantity);
void gp_result_clear(gp_result *r);

/* gp_model.h */
typedef enum gp_drive { GP_DRIVE_NONE, GP_DRIVE_IMPOSED, GP_DRIVE_ACTIVE, ... } gp_drive;
typedef enum gp_regime { GP_REGIME_DETERMINATE, GP_REGIME_INDETERMINATE, GP_REGIME_MIXED, GP_REGIME_THRESHOLD, ... }
  gp_regime;
typedef struct gp_part { double E, eta, gamma; double tau, ell, Z; double L0; ...; } gp_part;
typedef struct gp_model { gp_drive drive; int nparts; gp_part part[2]; int d; double L0; double s; double D; ...; }
  gp_model;
int gp_model_from_params(gp_params *p, gp_model *m, int need_drive, int force_two);
gp_regime gp_model_regime(const gp_model *m, double *thr_lo, double *thr_hi);
const char *gp_regime_name(gp_regime r);
int gp_model_steady_stretch(const gp_model *m, int a, double *lambda);

/* gp_closed.h (the quantity table moves to gp_quantity.h, same names) */
typedef struct gp_relaxation { double rate; ...; } gp_relaxation;
int gp_closed_relaxation(const gp_part *pt, double s, double L0, double n, gp_relaxation *out);
int gp_closed_growth_rate(const gp_part *pt, double s, double L, double *dLdt, double *asym);
#define GP_QUANTITY_SERIAL ...
typedef struct gp_quantity { const char *name; const char *summary; const char *inputs; const char *outputs;
  unsigned flags; ...; } gp_quantity;
int gp_quantity_count(void);
const gp_quantity *gp_quantity_at(int i);
const gp_quantity *gp_quantity_lookup(const char *name);
const char *gp_quantity_names(void);
int gpy_quantity_eval(const gp_quantity *q, gp_params *p, gp_result *r);

/* gp_spectrum.h */
typedef enum gp_spectrum_basis { GP_BASIS_COSINE, GP_BASIS_POLY, ... } gp_spectrum_basis;
typedef enum gp_spectrum_solver { GP_SOLVER_AUTO, GP_SOLVER_DENSE, GP_SOLVER_ARPACK, GP_SOLVER_EXACT, ... }
  gp_spectrum_solver;
#define GP_SPECTRUM_MODES_MAX ...
#define GP_SPECTRUM_NBASIS_MAX ...
typedef struct gp_spectrum_eig { double re, im; double residual; double drift; int resolved; int mode; double err;
  ...; } gp_spectrum_eig;
typedef struct gp_spectrum_opts { int nmodes; int nbasis; gp_spectrum_solver solver; gp_spectrum_basis basis;
  int check; double drift_tol; double tol; int eigenfunctions; int fixed_basis; int fixed_family; ...; }
  gp_spectrum_opts;
typedef enum gp_spectrum_method { GP_METHOD_NONE, GP_METHOD_CLOSED_FORM, GP_METHOD_DISPERSION, GP_METHOD_GALERKIN,
  ... } gp_spectrum_method;
const char *gp_spectrum_method_name(gp_spectrum_method m);
#define GP_SPECTRUM_EF_POINTS ...
typedef struct gp_spectrum_arpack_stat { int nconv; int iters; ...; } gp_spectrum_arpack_stat;
typedef struct gp_spectrum_result { int n; gp_spectrum_eig eig[...]; int neutral_modes; int stable; int oscillatory;
  int unresolved; gp_spectrum_solver solver; int dim; int roots_counted; int checked; double sigma; int nev;
  double seconds; gp_spectrum_method method; gp_spectrum_basis family; int nbasis; double tol; char tried[...];
  gp_spectrum_arpack_stat arpack; double *ef_u_re, *ef_u_im, *ef_r_re, *ef_r_im; ...; } gp_spectrum_result;
const char *gp_spectrum_solver_name(gp_spectrum_solver s);
int gp_spectrum_solver_parse(const char *word);
const char *gp_spectrum_basis_name(gp_spectrum_basis b);
int gp_spectrum_basis_parse(const char *word);
void gp_spectrum_opts_defaults(gp_spectrum_opts *o);
int gp_spectrum_compute(const gp_model *m, const gp_spectrum_opts *o, gp_spectrum_result *r);
void gp_spectrum_result_free(gp_spectrum_result *r);

typedef enum gp_scaling_solver { GP_SCALING_DENSE, GP_SCALING_DENSE_DIRECT, GP_SCALING_ARPACK, GP_SCALING_EXACT,
  GP_SCALING_NSOLVERS, ... } gp_scaling_solver;
const char *gp_scaling_solver_name(gp_scaling_solver s);
typedef struct gp_scaling_opts { int nbasis; gp_spectrum_basis basis; unsigned solvers; int check; ...; }
  gp_scaling_opts;
void gp_scaling_opts_defaults(gp_scaling_opts *o);
typedef struct gp_scaling_point { double eps; double asymptote; double mu[...]; double est[...]; double err[...];
  double exponent[...]; double exponent_analytic; double naive_err; ...; } gp_scaling_point;
typedef struct gp_scaling_summary { double coefficient; double eps_c; int critical; double claimed[...][2];
  double lost[...][2]; ...; } gp_scaling_summary;
int gp_spectrum_scaling(const gp_model *m, const double *eps, int n, const gp_scaling_opts *o, gp_scaling_point *pts,
                        gp_scaling_summary *sum);

typedef enum gp_track_event_type { GP_TRACK_MERGE, GP_TRACK_CROSSING, ... } gp_track_event_type;
typedef struct gp_track_event { gp_track_event_type type; double param; double bracket; double re, im; int mode;
  int to_complex; int mode_index; double freq; int counted; int located; ...; } gp_track_event;
typedef struct gp_track_opts { int nmodes; int nbasis; gp_spectrum_basis basis; double xtol; int fixed; ...; }
  gp_track_opts;
void gp_track_opts_defaults(gp_track_opts *o);
typedef struct gp_track_result { int nsteps, K; double *param; double *re, *im; double *overlap; int nevents;
  gp_track_event ev[...]; int *mode_index; int *unstable; int *pairs; int *pairs_near; int method; int pairs_edge; double pairs_stop;
  char pairs_why[...]; ...; } gp_track_result;
int gp_spectrum_track(const gp_params *p, int id, const double *values, int n, const gp_track_opts *o,
                      gp_track_result *r);
void gp_track_result_free(gp_track_result *r);

/* gp_progress.h */
typedef struct gp_progress { const char *stage; const char *item; double fraction; double t, t_end; int level;
  double dx; int nodes; long done, total; ...; } gp_progress;
typedef int (*gp_progress_fn)(const gp_progress *p, void *user);
typedef struct gp_progress_hook { gp_progress_fn fn; void *user; int cancelled; ...; } gp_progress_hook;
void gp_progress_hook_init(gp_progress_hook *h, gp_progress_fn fn, void *user);
extern "Python" int gpy_progress(const gp_progress *p, void *user);

/* gp_stepper.h */
typedef enum gp_scheme { GP_SCHEME_PAPER, GP_SCHEME_ACCURATE, ... } gp_scheme;
typedef enum gp_integrator { GP_INTEGRATOR_AUTO, GP_INTEGRATOR_RK8PD, GP_INTEGRATOR_ARK4, ... } gp_integrator;
const char *gp_integrator_name(gp_integrator i);
int gp_integrator_parse(const char *name);
typedef struct gp_stepper_opts { gp_scheme scheme; double dt; double dx; double tol; double t_end; double every;
  int force; gp_integrator integrator; gp_progress_hook *progress; ...; } gp_stepper_opts;
void gp_stepper_opts_init(gp_stepper_opts *o);
typedef struct gp_stepper gp_stepper;
typedef struct gp_stepper_state { double t, L, dLdt, L_l, L_r; int nodes; ...; } gp_stepper_state;
int gp_stepper_get(gp_stepper *s, gp_stepper_state *st);
int gp_stepper_fields(gp_stepper *s, double *x, double *u, double *v, double *rho, int *nodes);
typedef struct gp_stepper_traj { size_t n; double *t, *L, *dLdt, *L_l, *L_r; double *L_err;
  long steps, remeshes, rhs_evals; int nodes_final; double dx_used, dt_used, tol; int levels; double observed_order;
  gp_integrator integrator; long rejected; long retaken; double seconds; double dt_limit[2];
  const char *dt_limit_by[2]; int failed; ...; } gp_stepper_traj;
void gp_stepper_traj_init(gp_stepper_traj *tr);
void gp_stepper_traj_free(gp_stepper_traj *tr);
typedef int (*gp_stepper_snapshot_fn)(gp_stepper *s, double t, void *user_data);
int gp_stepper_run(const gp_model *m, const gp_stepper_opts *o, gp_stepper_traj *tr, gp_stepper_snapshot_fn snap,
                   void *user_data);
typedef enum gp_outcome { GP_OUTCOME_REST, GP_OUTCOME_GROWS, GP_OUTCOME_OSCILLATES, GP_OUTCOME_UNDECIDED, ... }
  gp_outcome;
const char *gp_outcome_name(gp_outcome o);
typedef struct gp_stepper_summary { gp_outcome regime; double L_final, dLdt_final; double relaxation_rate;
  double relaxation_window[2]; int relaxation_linear; double growth_rate; double growth_exponent;
  double oscillation_period; int oscillation_decays; int crossings; ...; } gp_stepper_summary;
int gp_stepper_analyse(const gp_stepper_traj *tr, gp_stepper_summary *sum);
typedef struct gp_stepper_expect { ...; } gp_stepper_expect;
int gp_stepper_classify(const gp_stepper_traj *tr, const gp_stepper_expect *ex, gp_stepper_summary *sum);
extern "Python" int gpy_snapshot(gp_stepper *s, double t, void *user_data);

/* gp_scene.h */
typedef struct gp_scene { char name[...]; char file[...]; char model[...]; char paper[...]; int claim; double value;
  unsigned questions; double t_end; gp_params params; ...; } gp_scene;
int gp_scene_load(const char *path, gp_scene *sc);
const char *gp_claim_name(int c);
typedef struct gp_ref_scene { const char *name; ...; } gp_ref_scene;
int gp_ref_scene_count(void);
const gp_ref_scene *gp_ref_scene_at(int i);
const gp_ref_scene *gp_ref_scene_lookup(const char *name);
int gp_ref_scene_to_scene(const gp_ref_scene *s, gp_scene *sc);
typedef struct gp_answer { char question[...]; double value; double err; char text[...]; char method[...];
  char reason[...]; double closed; char note[...]; double seconds; int status; ...; } gp_answer;
#define GP_SCENE_MAX_ANSWERS ...
typedef struct gp_answer_opts { int scheme; double t_end; int quick; gp_progress_hook *progress; ...; } gp_answer_opts;
void gp_answer_opts_init(gp_answer_opts *o);
int gp_scene_answer(const gp_scene *sc, const gp_answer_opts *o, gp_answer *out, int *n);
int gp_trajectory_expect(const gp_model *m, gp_stepper_expect *ex);
typedef enum gp_verdict { GP_VERDICT_HOLDS, GP_VERDICT_FAILS, GP_VERDICT_CANNOT_TELL, GP_VERDICT_INFO, ... } gp_verdict;
const char *gp_verdict_name(gp_verdict v);
typedef struct gp_check { char name[...]; gp_verdict verdict; double expected, observed; double difference;
  double tolerance; double error; char reason[...]; ...; } gp_check;
typedef struct gp_validation { int n; gp_check check[...]; gp_verdict verdict; int fails, untold; size_t rows;
  double t_first, t_last; double seconds; ...; } gp_validation;
int gp_validate_trajectory(const gp_scene *sc, const gp_stepper_traj *obs, gp_validation *v);
int gp_validate_trajectory_progress(const gp_scene *sc, const gp_stepper_traj *obs, gp_progress_hook *progress,
                                    gp_validation *v);
int gp_simulate_result(gp_result *r, const gp_model *m, const gp_stepper_opts *o, const gp_stepper_traj *tr,
                       const gp_stepper_summary *sum, const gp_stepper_expect *ex, const char *scene_name);
"""

SOURCE = r"""
#include "growphase/gp_status.h"
#include "growphase/gp_params.h"
#include "growphase/gp_result.h"
#include "growphase/gp_model.h"
#include "growphase/gp_closed.h"
#if defined(__has_include)
#if __has_include("growphase/gp_quantity.h")
#include "growphase/gp_quantity.h"
#endif
#endif
#include "growphase/gp_spectrum.h"
#include "growphase/gp_progress.h"
#include "growphase/gp_stepper.h"
#include "growphase/gp_scene.h"
/* Call a quantity's evaluator (a function pointer in the table). */
static int gpy_quantity_eval(const gp_quantity *q, gp_params *p, gp_result *r) { return q->eval(p, r); }
"""


# The bifurcation module (growphase/_bif.py: gp.orbit, gp.boundary) and the grid parser its vary= uses
# (the CLI's grids, bit for bit); a block of its own.
CDEF_BIF = r"""
/* gp_grid.h */
typedef struct gp_grid { double from, to; long count; int log; } gp_grid;
typedef struct gp_grid_limits { long min_count, max_count; int default_log; int distinct; int log_only; }
  gp_grid_limits;
void gp_grid_limits_init(gp_grid_limits *l);
int gp_grid_parse(const char *text, const char *what, const gp_grid_limits *lim, gp_grid *g);
double gp_grid_point(const gp_grid *g, long i);

/* gp_bifurcation.h */
typedef struct gp_bif_ode { int n; void *ctx;
  int (*rhs)(void *ctx, const double *y, double *f, int m, const double *V, double *JV);
  int (*set_param)(void *ctx, double value); int (*steady)(void *ctx, double *y); const double *weights;
  double (*observe)(void *ctx, const double *y, double *g); ...; } gp_bif_ode;
typedef struct gp_bif_tissue gp_bif_tissue;
#define GP_BIF_NMAX ...
int gp_bif_tissue_alloc(const gp_params *p, int N, int param_id, gp_bif_tissue **out);
void gp_bif_tissue_free(gp_bif_tissue *t);
void gp_bif_tissue_ode(gp_bif_tissue *t, gp_bif_ode *ode);
const double *gp_bif_tissue_nodes(const gp_bif_tissue *t);
int gp_bif_tissue_N(const gp_bif_tissue *t);
int gp_bif_tissue_mode_index(const gp_bif_tissue *t, const double *vre, const double *vim);
int gp_bif_tissue_interpolate(const gp_bif_tissue *from, const double *y_from, const gp_bif_tissue *to, double *y_to);
typedef struct gp_bif_hopf { double param; double bracket; double omega; double dmu; double l1; double l1_err;
  int hopf; int mode; double L_coef; double *qre, *qim; ...; } gp_bif_hopf;
int gp_bif_hopf_locate(const gp_bif_ode *ode, double lo, double hi, double xtol, gp_bif_hopf *h);
void gp_bif_hopf_clear(gp_bif_hopf *h);
int gp_bif_hopf_near(const gp_bif_ode *ode, double value, double factor, int maxsteps, double xtol, gp_bif_hopf *h);
typedef struct gp_bif_orbit { double period; double L_min, L_max, L_mean; int nmult; double *mre, *mim;
  double trivial_dist; int trivial_index; double max_nontrivial; int stable; int newton_iters; int monodromies;
  double residual; double *y0; int backtracks; int flow_steps; ...; } gp_bif_orbit;
int gp_bif_orbit_shoot(const gp_bif_ode *ode, const double *y_guess, double T_guess, double tol, gp_bif_orbit *o);
int gp_bif_orbit_guess_hopf(const gp_bif_ode *ode, const gp_bif_hopf *h, double par, double *y, double *T);
void gp_bif_orbit_clear(gp_bif_orbit *o);
int gp_bif_orbit_from_run(const gp_bif_ode *ode, double t_skip, double tol, gp_bif_orbit *o, double *run_period,
                          double *run_amplitude);
typedef struct gp_bif_branch_point { double param; gp_bif_orbit orbit; double amplitude; double sqrt_law;
  double tangent_param; double ds; ...; } gp_bif_branch_point;
typedef struct gp_bif_branch_event { char type[...]; double param, period, amplitude, bracket; int index;
  int stable_before, stable_after; double mult_re, mult_im, angle; ...; } gp_bif_branch_event;
typedef struct gp_bif_branch { int n, cap; gp_bif_branch_point *pts; int nevents; gp_bif_branch_event ev[...];
  char end[...]; ...; } gp_bif_branch;
#define GP_BIF_AUTO ...
#define GP_BIF_BDF ...
#define GP_BIF_RK8PD ...
#define GP_BIF_START_DEFAULT ...
#define GP_BIF_START_RUN ...
#define GP_BIF_START_HOPF ...
typedef struct gp_bif_orbit_opts { int mesh; int start; int hopf_param; double t_skip; double tol; int check_mesh;
  int integrator; int vary; double vary_from, vary_to; int vary_count; double check_run; double check_run_tol;
  int start_mesh; ...; } gp_bif_orbit_opts;
typedef struct gp_bif_run_check { double periods, tol; double period, L_min, L_max, amplitude; double period_mean;
  double period_drift, amplitude_drift; double period_rel, amplitude_rel; double L_err, period_err, amplitude_err;
  double dx; int levels; int crossings; double seconds; ...; } gp_bif_run_check;
void gp_bif_orbit_opts_init(gp_bif_orbit_opts *o);
typedef struct gp_bif_orbit_report { int admitted; int mesh; int n; int method; int param_id; int start_hopf;
  int have_hopf; gp_bif_hopf hopf; int hopf_mode; int have_orbit; gp_bif_orbit orbit; double *X;
  double run_period, run_amplitude, t_skip; int run_agrees; double settle_time; int check_mesh; gp_bif_orbit check;
  int have_branch; gp_bif_branch branch; double seconds; gp_params inputs; int have_run_check;
  gp_bif_run_check run_check; int start_mesh; double start_period, start_L_min, start_L_max; ...; } gp_bif_orbit_report;
int gp_bif_orbit_solve(const gp_params *p, const gp_bif_orbit_opts *o, gp_bif_orbit_report *r);
void gp_bif_orbit_report_free(gp_bif_orbit_report *r);
const char *gp_bif_orbit_method(int method);
const char *gp_bif_criticality_word(double l1, double l1_err);
const char *gp_bif_branch_event_what(const char *type);
const char *gp_bif_integrator_name(int method);
typedef struct gp_bif_boundary_point { double value, along; double bracket; double omega, l1, l1_err; int mode, hopf;
  double l1_N, l1_mesh_diff; int N1, N2; ...; } gp_bif_boundary_point;
typedef struct gp_bif_boundary_event { char type[...]; double value, along; int mode_a, mode_b; double bracket; ...; }
  gp_bif_boundary_event;
typedef struct gp_bif_boundary_result { int n; gp_bif_boundary_point *points; int nevents;
  gp_bif_boundary_event ev[...]; ...; } gp_bif_boundary_result;
int gp_bif_boundary(const gp_params *p, int N, int vid, const double *values, int count, int aid, double from,
                    double to, double xtol, gp_bif_boundary_result *r);
void gp_bif_boundary_free(gp_bif_boundary_result *r);
typedef struct gp_bif_boundary_defaults_t { int mesh; double xtol; double from, to; ...; } gp_bif_boundary_defaults_t;
int gp_bif_boundary_defaults(gp_params *p, int aid, gp_bif_boundary_defaults_t *d);
const char *gp_bif_boundary_event_what(const char *type);
const char *gp_bif_boundary_point_word(const gp_bif_boundary_point *q);
"""
CDEF += CDEF_BIF
SOURCE += r"""
#include "growphase/gp_grid.h"
#include "growphase/gp_bifurcation.h"
"""


def builder():
    ffi = cffi.FFI()
    ffi.cdef(CDEF)
    ffi.set_source("growphase._gp", SOURCE)
    return ffi


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: _build_ffi.py OUT.c")
    builder().emit_c_code(sys.argv[1])
