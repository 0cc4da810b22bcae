/*
 * gp_scene.h - the reference scenes of MODEL.md (built in, so that
 * `growphase report` runs with no files) and what the paper says of each.
 */
#ifndef GP_SCENE_H
#define GP_SCENE_H

#include "growphase/gp_params.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum gp_claim {
  GP_CLAIM_STEADY_RATIO,   /* comes to rest at Lstar/L0 = value */
  GP_CLAIM_THRESHOLD,      /* diverges without a linear regime */
  GP_CLAIM_GROWTH_RATE,    /* dL/dt -> value */
  GP_CLAIM_FRACTION,       /* L_l/L -> value */
  GP_CLAIM_MIXED,          /* left grows for ever, right stops */
  GP_CLAIM_OSCILLATES      /* oscillates as a whole */
} gp_claim;

typedef struct gp_ref_scene {
  const char *name;
  const char *model;     /* "imposed", "active", "imposed, two parts" */
  const char *params;    /* space-separated name=value beyond the defaults */
  const char *paper;     /* what the paper says, in words */
  gp_claim claim;
  double value;          /* the paper's number (NAN if none) */
} gp_ref_scene;

int gp_ref_scene_count(void);
const gp_ref_scene *gp_ref_scene_at(int i);
const gp_ref_scene *gp_ref_scene_lookup(const char *name);
/* Apply a scene's parameters to p (after gp_params_init). */
int gp_ref_scene_apply(const gp_ref_scene *s, gp_params *p);

#ifdef __cplusplus
}
#endif
#endif /* GP_SCENE_H */
