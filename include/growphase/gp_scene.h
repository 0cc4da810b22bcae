/*
 * gp_scene.h - scenes: a tissue (one part or two), a drive (imposed stress
 * or activity) and the questions asked of it.
 *
 * Scene files (data/scenes/NAME.ini) are parsed with inih.  Format:
 *
 *   [scene]
 *   name   = imposed-determinate
 *   model  = imposed            ; imposed | active (must agree with the drive given)
 *   paper  = Lstar/L0 = 2, exponential approach
 *   claim  = steady_ratio       ; steady_ratio | threshold | growth_rate | fraction | mixed | oscillates
 *   value  = 2                  ; the paper's number, if any
 *   [params]                    ; any MODEL.md parameter
 *   sigma_b = 0.5
 *   [left]                      ; two-part tissues: E, eta, gamma, L0 of each part
 *   E = 1 ...
 *   [right]
 *   ...
 *   [questions]                 ; yes/no each
 *   steady_size = yes           ; steady_size growth_rate relaxation_rate spectrum fractions trajectory
 *   t_end = 200                 ; time horizon of the trajectory question
 *
 * Unknown sections or keys, a key given twice, both drives, a bad value, a
 * line of more than 199 characters, binary data: GP_EPARSE, with
 * "FILE:LINE: message".
 * The reference scenes of MODEL.md are also built in (gp_ref_scene_*), so
 * that `growphase report` needs no files; a test checks that the files and
 * the built-in table agree.
 */
#ifndef GP_SCENE_H
#define GP_SCENE_H

#include "growphase/gp_model.h"
#include "growphase/gp_params.h"
#include "growphase/gp_result.h"
#include "growphase/gp_stepper.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum gp_claim {
  GP_CLAIM_NONE = 0,
  GP_CLAIM_STEADY_RATIO, /* comes to rest at Lstar/L0 = value */
  GP_CLAIM_THRESHOLD,    /* diverges without a linear regime */
  GP_CLAIM_GROWTH_RATE,  /* dL/dt -> value */
  GP_CLAIM_FRACTION,     /* L_l/L -> value */
  GP_CLAIM_MIXED,        /* left grows for ever, right stops */
  GP_CLAIM_OSCILLATES    /* oscillates as a whole */
} gp_claim;

/* Questions a scene asks (bit mask). */
enum {
  GP_Q_STEADY_SIZE = 1 << 0,
  GP_Q_GROWTH_RATE = 1 << 1,
  GP_Q_RELAXATION_RATE = 1 << 2,
  GP_Q_SPECTRUM = 1 << 3,
  GP_Q_FRACTIONS = 1 << 4,
  GP_Q_TRAJECTORY = 1 << 5
};

/* Longest line accepted, newline included: Debian's inih reads at most INI_MAX_LINE = 200 bytes a line
 * (longer lines would be split silently), so growphase refuses them. */
#define GP_SCENE_MAX_LINE 200

typedef struct gp_scene {
  char name[64];
  char file[512];
  char model[32]; /* "imposed" or "active" */
  char paper[256];
  gp_claim claim;
  double value; /* NAN if none */
  unsigned questions;
  double t_end; /* NAN if not given */
  gp_params params;
} gp_scene;

/* ---- scene files ------------------------------------------------------- */
/* Parse a scene file into sc (sc->params starts from the defaults). */
int gp_scene_load(const char *path, gp_scene *sc);
/* Parse scene text (for tests and fuzzing); `label` names it in messages. */
int gp_scene_load_string(const char *text, const char *label, gp_scene *sc);
/* Name of a claim ("steady_ratio", ...) and its inverse (-1 if unknown). */
const char *gp_claim_name(gp_claim c);
int gp_claim_lookup(const char *name);

/* ---- the built-in reference scenes -------------------------------------- */
typedef struct gp_ref_scene {
  const char *name;
  const char *model;  /* "imposed", "active", "imposed, two parts" */
  const char *params; /* space-separated name=value beyond the defaults */
  const char *paper;  /* what the paper says, in words */
  gp_claim claim;
  double value; /* the paper's number (NAN if none) */
} gp_ref_scene;

int gp_ref_scene_count(void);
const gp_ref_scene *gp_ref_scene_at(int i);
const gp_ref_scene *gp_ref_scene_lookup(const char *name);
/* Apply a scene's parameters to p (after gp_params_init). */
int gp_ref_scene_apply(const gp_ref_scene *s, gp_params *p);
/* Fill a gp_scene from the built-in table (questions: all that apply). */
int gp_ref_scene_to_scene(const gp_ref_scene *s, gp_scene *sc);

/* ---- the least model that answers a question ----------------------------
 * gp_scene_answer answers each question of a scene with the cheapest method
 * whose assumptions the scene meets: a closed form where one is exact, the
 * spectrum where the question is linear, the time-stepper only where nothing
 * cheaper holds (the threshold, finite kappa tau, an unstable steady state,
 * a trajectory).  Where a closed form's assumption fails, the time-stepper
 * answers and the closed form is shown beside it, with the difference. */
typedef struct gp_answer {
  char question[32]; /* steady_size, growth_rate, relaxation_rate, spectrum, fractions, trajectory, regime */
  double value;      /* NAN when the answer is a word */
  double err;        /* estimated absolute error, NAN if none stated */
  char text[192];    /* the answer in words, with its value */
  char method[128];  /* closed form / spectrum (solver, basis) / time-stepper (scheme, dt, dx) */
  char reason[256];  /* why this method */
  double closed;     /* the closed form shown beside a time-stepper answer (NAN if none) */
  char note[256];    /* assumptions, or the difference explained */
  double seconds;
  int status; /* GP_OK, or the failure of the method (text says what) */
  /* the answer as data, for front ends (none reads `text` for structure) */
  char method_name[64]; /* the method without its details: "closed form", "closed form (S6)", "time-stepper", ... */
  int regime;           /* gp_regime of the scene by the phase rule (every answer) */
  int steady_unstable;  /* 1: the steady state exists but is linearly unstable (spectrum) */
  int outcome;          /* gp_outcome of the trajectory for time-stepper answers, -1 otherwise */
  int amplitude;        /* gp_amplitude of an oscillating trajectory, GP_AMPLITUDE_UNKNOWN otherwise */
  double period;        /* its period, NAN otherwise */
  int stable;           /* spectrum answers: 1 stable, 0 unstable, -1 not a spectrum answer */
  int oscillatory;      /* spectrum answers: complex eigenvalues among the least stable */
  /* (added) the "orbit" answer (gp_scene_orbit); NAN / 0 in the others */
  double L_min, L_max;                        /* the orbit's L range (value = period = its period) */
  double max_multiplier;                      /* largest nontrivial |Floquet multiplier| */
  int mesh, start_mesh;                       /* Chebyshev intervals of the orbit and of its start run */
  double mesh_err_period, mesh_err_amplitude; /* relative, against the finest mesh measured (NAN: not known) */
} gp_answer;

#define GP_SCENE_MAX_ANSWERS 8

/* Options for the time-stepper answers: scheme 0 paper / 1 accurate; t_end
 * overrides the scene's (NAN: the scene's, else 200 tau). */
typedef struct gp_answer_opts {
  int scheme;
  double t_end;
  int quick;                         /* 1: shorter runs (tests) */
  struct gp_progress_hook *progress; /* the time-stepper runs report through it (gp_progress.h); NULL: none */
} gp_answer_opts;
void gp_answer_opts_init(gp_answer_opts *o);

/* Answer every question of sc; *n answers.  Returns GP_OK unless the scene
 * itself is invalid (each answer carries its own status). */
int gp_scene_answer(const gp_scene *sc, const gp_answer_opts *o, gp_answer *out, int *n);

/* The `simulation` quantity (src/scene/quantity_sim.c): one time-stepper run
 * to t = the parameter t, summarised, the closed forms beside; with
 * options `o` (NULL: the paper scheme at its defaults; o->t_end is replaced
 * by t). */
struct gp_stepper_opts;
int gp_scene_simulation_quantity(gp_params *p, gp_result *r);
int gp_scene_simulation_quantity_opts(gp_params *p, const struct gp_stepper_opts *o, gp_result *r);
/* ---- the paper's claim judged (src/scene/judge.c) -------------------------
 * gp_scene_judge answers the questions that test a scene's claim (the least
 * model, gp_scene_answer) and says whether growphase agrees, as data: the
 * agreement, the numbers compared, the tolerance and the reason in words. */
typedef enum gp_agreement {
  GP_AGREE_YES = 0,
  GP_AGREE_NO,
  GP_AGREE_PARTLY,
  GP_AGREE_FAILED, /* a method failed: no judgement */
  GP_AGREE_NONE    /* the scene makes no claim */
} gp_agreement;
/* "yes", "no", "partly", "failed", "none". */
const char *gp_agreement_name(gp_agreement a);

/* How the claim was judged. */
typedef enum gp_judge_basis {
  GP_JUDGE_EXACT = 0,   /* closed form against the paper's number, to 1e-13 */
  GP_JUDGE_FULL_MODEL,  /* the full model's number against the paper's, to 2%: the closed form's assumptions fail */
  GP_JUDGE_OUTCOME,     /* the trajectory's verdict (threshold: no linear regime) */
  GP_JUDGE_REGIME,      /* the phase rule and a growth rate (mixed regime) */
  GP_JUDGE_OSCILLATION, /* the trajectory oscillates, and how */
  GP_JUDGE_NOTHING      /* no claim, or a failure */
} gp_judge_basis;

typedef struct gp_judgement {
  gp_agreement agreement;
  gp_judge_basis basis;
  double paper_value; /* the paper's number (NAN if none) */
  double value;       /* growphase's number compared with it (NAN if none) */
  double difference;  /* |value - paper_value|/|paper_value| (NAN if none) */
  double tolerance;   /* on difference (NAN if not a numerical comparison) */
  char reason[256];   /* why, in words ("" for a plain yes/no) */
  int main;           /* index of the answer that carries growphase's side */
  int failed;         /* answers whose method failed */
  double seconds;     /* of all the answers */
  char method[64];    /* the method's name for a table */
  int nans;
  gp_answer ans[GP_SCENE_MAX_ANSWERS];
} gp_judgement;
/* The questions that test claim c (GP_Q_* mask). */
unsigned gp_claim_questions(gp_claim c);
/* Answer sc's claim questions and judge the claim.  GP_OK unless the scene is invalid. */
int gp_scene_judge(const gp_scene *sc, const gp_answer_opts *o, gp_judgement *j);

/* ---- where an oscillating scene settles (src/scene/orbit_answer.c) ---------
 * gp_scene_orbit answers the question "orbit" for a scene the semi-discrete model admits (active, one
 * part, d = 1, rho_bc = rho0 or neumann): the periodic orbit a run settles onto (gp_bif_orbit_solve,
 * BDF, N = 48 from its own run to t = 1000 (t = 3000 if that run's period disagrees with the orbit's);
 * o->scheme accurate: N = 80 from a start run to t = 3000 on N = 32), with
 * its period, L range, stability and the mesh error measured for that scene where known (S3: against
 * N = 96).  Returns 1 and fills *a (a->status the method's), or 0 if the scene is not admitted (*a
 * untouched).  gp_scene_judge_orbit appends that answer to a judgement and, for an "oscillates" claim,
 * says in the reason where the oscillation settles; the verdict itself stays the trajectory's (the
 * cheaper method: the orbit's start run alone is ~10x a paper-scheme run to t = 400). */
int gp_scene_orbit(const gp_scene *sc, const gp_answer_opts *o, gp_answer *a);
int gp_scene_judge_orbit(const gp_scene *sc, const gp_answer *orbit, gp_judgement *j);

/* ---- what a trajectory should do (src/scene/expect.c) --------------------
 * The references of gp_stepper_classify for model m: L* and whether it exists
 * (phase rule) and is stable, the slowest decay rate mu_1 (closed form S3,
 * the exact 2x2 modes of the active model, or the spectrum), the growing
 * branch's asymptote of dL/dt.  Unknowns are NAN / -1 (rho_bc = zero with
 * D > 0: nothing is known).  A failing spectrum leaves mu_1 unknown. */
int gp_trajectory_expect(const gp_model *m, gp_stepper_expect *ex);

/* ---- the summary of a run (src/scene/simulate_result.c) ------------------
 * The outputs of `growphase simulate` for trajectory tr of model m run with
 * options o, classified as sum against the references ex (gp_stepper_classify,
 * gp_trajectory_expect): regime, evidence, the fitted rates, L*, mu_1 and the
 * closed forms beside, the cost; method, reason and assumptions set.
 * scene_name (or NULL) is reported as output "scene".  r must be initialised
 * (gp_result_init); GP_OK unless an output does not fit. */
int gp_simulate_result(gp_result *r, const gp_model *m, const gp_stepper_opts *o, const gp_stepper_traj *tr,
                       const gp_stepper_summary *sum, const gp_stepper_expect *ex, const char *scene_name);

/* ---- validating another solver's trajectory (src/scene/validate.c) -------
 * Claims about a trajectory L(t) of scene sc (rows t, L, dL/dt, and L_l, L_r
 * for two parts), each with its verdict: HOLDS or FAILS only with evidence
 * (FAILS: the difference exceeds the tolerance by more than the error of
 * what it is compared with), CANNOT_TELL with the reason when the data
 * cannot judge it (a tail not yet exponential, not yet linear), INFO for
 * figures shown beside.  Claims and tolerances:
 *   trajectory L(t)     max |L - L_gp|/L_gp against growphase's accurate
 *                       time-stepper (tol 1e-5 of the largest L) at the
 *                       file's times; tol 2e-3 (a first-order scheme at the
 *                       paper's dt, dx is ~1e-3 off)
 *   steady size L*      the file's tail extrapolated (L_end + (dL/dt)_end/rate,
 *                       with the fitted rate and with the model's mu_1; their
 *                       difference is the extrapolation's error) against the
 *                       closed form; tol 1e-2
 *   approach rate       the tail's fitted rate against mu_1, only from the
 *                       linear regime; tol 10%
 *   growth rate         (dL/dt)_end against 2(s - E)/Z tanh(L/2 ell) (one
 *                       imposed part) or growphase's trajectory; tol 2e-2
 *   fraction L_l/L      at t_end against growphase's trajectory; tol 2e-3
 *   asymptotic fraction the closed form S6 (info: the drift towards it is slow) */
typedef struct gp_check {
  char name[32];
  gp_verdict verdict;
  double expected, observed;
  double difference; /* (observed - expected)/|expected| (NAN if none) */
  double tolerance;  /* on |difference| */
  double error;      /* the estimated error of the comparison itself (relative, NAN if none) */
  char reason[192];  /* how each side was obtained, or why it cannot be told */
} gp_check;

#define GP_VALIDATE_MAX_CHECKS 8
typedef struct gp_validation {
  int n;
  gp_check check[GP_VALIDATE_MAX_CHECKS];
  gp_verdict verdict; /* FAILS if one fails; else CANNOT_TELL if one cannot be told; else HOLDS */
  int fails, untold;
  size_t rows;
  double t_first, t_last;
  double seconds; /* growphase's own run */
} gp_validation;
/* Judge trajectory obs (at least 3 rows, t increasing) against scene sc.
 * GP_EINVAL if sc has two parts and obs lacks L_l, L_r (NAN); the statuses of
 * growphase's own run otherwise. */
int gp_validate_trajectory(const gp_scene *sc, const gp_stepper_traj *obs, gp_validation *v);
/* The same, growphase's own run reporting through `progress` (gp_progress.h; NULL: none); a cancelled
 * run returns GP_EINTR. */
int gp_validate_trajectory_progress(const gp_scene *sc, const gp_stepper_traj *obs, struct gp_progress_hook *progress,
                                    gp_validation *v);

#ifdef __cplusplus
}
#endif
#endif /* GP_SCENE_H */
