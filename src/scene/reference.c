/* reference.c - MODEL.md's reference scenes and the paper's statement for each. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "growphase/gp_scene.h"
#include "growphase/gp_status.h"

static const gp_ref_scene gp_ref_scenes[] = {
    {"imposed-determinate", "imposed", "sigma_b=0.5", "L*/L0 = 2, exponential approach", GP_CLAIM_STEADY_RATIO, 2.0},
    {"imposed-threshold", "imposed", "sigma_b=1", "L diverges, too slowly to reach a linear regime", GP_CLAIM_THRESHOLD,
     NAN},
    {"imposed-indeterminate", "imposed", "sigma_b=1.5", "dL/dt -> 2(sigma_b - E)/Z = 1", GP_CLAIM_GROWTH_RATE, 1.0},
    {"S1", "active", "zeta=2 kappa=1", "comes to rest at L*/L0 = 2", GP_CLAIM_STEADY_RATIO, 2.0},
    {"S2", "active", "zeta=10 kappa=1", "grows without bound, asymptotically linearly (2(c - 1)E/Z = 3)",
     GP_CLAIM_GROWTH_RATE, 3.0},
    {"S3", "active", "zeta=2 kappa=0.1", "oscillates as a whole", GP_CLAIM_OSCILLATES, NAN},
    {"two-part-untuned-1to1", "imposed, two parts",
     "E_l=1 E_r=1 eta_l=1.5 gamma_l=1.5 eta_r=1 gamma_r=1 sigma_b=2 L_l0=15 L_r0=15", "L_l/L -> Z_r/(Z_l + Z_r) = 0.4",
     GP_CLAIM_FRACTION, 0.4},
    {"two-part-untuned-1to2", "imposed, two parts",
     "E_l=1 E_r=1 eta_l=1.5 gamma_l=1.5 eta_r=1 gamma_r=1 sigma_b=2 L_l0=10 L_r0=20", "L_l/L -> Z_r/(Z_l + Z_r) = 0.4",
     GP_CLAIM_FRACTION, 0.4},
    {"two-part-untuned-1to3", "imposed, two parts",
     "E_l=1 E_r=1 eta_l=1.5 gamma_l=1.5 eta_r=1 gamma_r=1 sigma_b=2 L_l0=7.5 L_r0=22.5",
     "L_l/L -> Z_r/(Z_l + Z_r) = 0.4", GP_CLAIM_FRACTION, 0.4},
    {"two-part-moduli", "imposed, two parts",
     "E_l=1 E_r=1.25 eta_l=1.5 gamma_l=1.5 eta_r=1 gamma_r=1 sigma_b=2 L_l0=15 L_r0=15",
     "L_l/L -> 0.4 + 2 Delta/(dL/dt)", GP_CLAIM_FRACTION, 0.4 + 2.0 * (0.25 / 2.5) / (1.0 / 1.5 + 0.75)},
    {"two-part-matched", "imposed, two parts",
     "E_l=1 E_r=1 eta_l=2 gamma_l=2 eta_r=1 gamma_r=1 sigma_b=2 L_l0=10 L_r0=20", "fractions stay at 1/3 and 2/3",
     GP_CLAIM_FRACTION, 1.0 / 3.0},
    {"two-part-mixed", "imposed, two parts",
     "E_l=1 E_r=3 eta_l=1 gamma_l=1 eta_r=1 gamma_r=1 sigma_b=2 L_l0=15 L_r0=15",
     "left part grows for ever, right part stops", GP_CLAIM_MIXED, NAN},
};

int gp_ref_scene_count(void) { return (int)(sizeof gp_ref_scenes / sizeof gp_ref_scenes[0]); }

const gp_ref_scene *gp_ref_scene_at(int i) {
  if (i < 0 || i >= gp_ref_scene_count())
    return NULL;
  return &gp_ref_scenes[i];
}

const gp_ref_scene *gp_ref_scene_lookup(const char *name) {
  for (int i = 0; i < gp_ref_scene_count(); i++)
    if (strcmp(gp_ref_scenes[i].name, name) == 0)
      return &gp_ref_scenes[i];
  return NULL;
}

int gp_ref_scene_to_scene(const gp_ref_scene *s, gp_scene *sc) {
  memset(sc, 0, sizeof *sc);
  gp_params_init(&sc->params);
  snprintf(sc->name, sizeof sc->name, "%s", s->name);
  snprintf(sc->file, sizeof sc->file, "(built in)");
  snprintf(sc->model, sizeof sc->model, "%s", strncmp(s->model, "active", 6) ? "imposed" : "active");
  snprintf(sc->paper, sizeof sc->paper, "%s", s->paper);
  sc->claim = s->claim;
  sc->value = s->value;
  sc->t_end = NAN;
  sc->questions = GP_Q_TRAJECTORY;
  switch (s->claim) {
  case GP_CLAIM_STEADY_RATIO:
    sc->questions |= GP_Q_STEADY_SIZE | GP_Q_RELAXATION_RATE;
    break;
  case GP_CLAIM_THRESHOLD:
  case GP_CLAIM_GROWTH_RATE:
    sc->questions |= GP_Q_GROWTH_RATE;
    break;
  case GP_CLAIM_FRACTION:
    sc->questions |= GP_Q_FRACTIONS | GP_Q_GROWTH_RATE;
    break;
  case GP_CLAIM_MIXED:
    sc->questions |= GP_Q_STEADY_SIZE | GP_Q_GROWTH_RATE;
    break;
  case GP_CLAIM_OSCILLATES:
    sc->questions |= GP_Q_SPECTRUM;
    break;
  case GP_CLAIM_NONE:
    break;
  }
  return gp_ref_scene_apply(s, &sc->params);
}

int gp_ref_scene_apply(const gp_ref_scene *s, gp_params *p) {
  char buf[512], *save = NULL;
  snprintf(buf, sizeof buf, "%s", s->params);
  for (char *tok = strtok_r(buf, " ", &save); tok; tok = strtok_r(NULL, " ", &save)) {
    int st = gp_params_assign(p, tok);
    if (st)
      return st;
  }
  return GP_OK;
}
