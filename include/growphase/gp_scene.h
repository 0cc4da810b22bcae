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
 * Unknown sections or keys, a key given twice, a bad value, a line longer
 * than GP_SCENE_MAX_LINE, binary data: GP_EPARSE, with "FILE:LINE: message".
 * The reference scenes of MODEL.md are also built in (gp_ref_scene_*), so
 * that `growphase report` needs no files; a test checks that the files and
 * the built-in table agree.
 */
#ifndef GP_SCENE_H
#define GP_SCENE_H

#include "growphase/gp_params.h"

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

#define GP_SCENE_MAX_LINE 4096

typedef struct gp_scene {
  char name[64];
  char file[512];
  char model[32];  /* "imposed" or "active" */
  char paper[256];
  gp_claim claim;
  double value;    /* NAN if none */
  unsigned questions;
  double t_end;    /* NAN if not given */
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
  double value;       /* the paper's number (NAN if none) */
} gp_ref_scene;

int gp_ref_scene_count(void);
const gp_ref_scene *gp_ref_scene_at(int i);
const gp_ref_scene *gp_ref_scene_lookup(const char *name);
/* Apply a scene's parameters to p (after gp_params_init). */
int gp_ref_scene_apply(const gp_ref_scene *s, gp_params *p);
/* Fill a gp_scene from the built-in table (questions: all that apply). */
int gp_ref_scene_to_scene(const gp_ref_scene *s, gp_scene *sc);

#ifdef __cplusplus
}
#endif
#endif /* GP_SCENE_H */
