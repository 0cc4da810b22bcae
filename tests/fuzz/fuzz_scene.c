/*
 * fuzz_scene.c - libFuzzer harness for the scene-file parser.
 *
 * The input (NUL-terminated copy) is parsed with gp_scene_load_string.
 * Checked: a refusal is GP_EPARSE (or GP_ENOMEM) with a one-line message
 * that starts with the label, "fuzz.ini:"; an accepted scene has a model
 * that agrees with its drive, a claim from the known list,
 * NUL-terminated strings, finite numbers, and parameters in range.  The
 * accepted scene's parameters are then fed to gp_model_from_params and to
 * a few quantities of the `eval` table (regime, steady, growth_rate,
 * fractions), whose successes must carry only finite numbers.
 *
 * Build and run: tools/fuzz scene.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_check.h"
#include "growphase/gp_closed.h"
#include "growphase/gp_model.h"
#include "growphase/gp_scene.h"
#include "growphase/gp_status.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define LABEL "fuzz.ini"

static void check_accepted(gp_scene *sc) {
  FUZZ_CHECK(memchr(sc->name, '\0', sizeof sc->name) != NULL, "scene name is NUL-terminated");
  FUZZ_CHECK(memchr(sc->paper, '\0', sizeof sc->paper) != NULL, "scene paper is NUL-terminated");
  FUZZ_CHECK(strcmp(sc->file, LABEL) == 0, "scene file is the label");
  FUZZ_CHECK(sc->params.given[GP_P_SIGMA_B] || sc->params.given[GP_P_ZETA], "an accepted scene has a drive");
  FUZZ_CHECK(strcmp(sc->model, sc->params.given[GP_P_ZETA] ? "active" : "imposed") == 0,
             "the model agrees with the drive");
  FUZZ_CHECK((int)sc->claim >= GP_CLAIM_NONE && (int)sc->claim <= GP_CLAIM_OSCILLATES, "claim is known");
  FUZZ_CHECK(isnan(sc->value) || isfinite(sc->value), "value is finite or absent");
  FUZZ_CHECK(isnan(sc->t_end) || (isfinite(sc->t_end) && sc->t_end > 0), "t_end is > 0 or absent");
  fuzz_check_params(&sc->params, "scene parameters");

  gp_model m;
  gp_params c = sc->params;
  gp_clear_error();
  int st = gp_model_from_params(&c, &m, 1, 0);
  if (st != GP_OK) {
    fuzz_check_error(st, "gp_model_from_params on a scene");
    return;
  }
  static const fuzz_quantity quantities[] = {{"regime", gp_closed_quantity_regime},
                                             {"steady", gp_closed_quantity_steady},
                                             {"growth_rate", gp_closed_quantity_growth_rate},
                                             {"fractions", gp_closed_quantity_fractions}};
  for (size_t i = 0; i < sizeof quantities / sizeof quantities[0]; i++)
    fuzz_eval_quantity(&quantities[i], &sc->params);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  char *text = malloc(size + 1);
  if (!text)
    return 0;
  memcpy(text, data, size);
  text[size] = '\0';
  gp_scene *sc = malloc(sizeof *sc);
  if (!sc) {
    free(text);
    return 0;
  }
  gp_clear_error();
  int st = gp_scene_load_string(text, LABEL, sc);
  if (st == GP_OK)
    check_accepted(sc);
  else {
    fuzz_check_error(st, "gp_scene_load_string");
    FUZZ_CHECK(st == GP_EPARSE || st == GP_ENOMEM, "a scene is refused with GP_EPARSE (or GP_ENOMEM)");
    if (st == GP_EPARSE)
      FUZZ_CHECK(strncmp(gp_last_error(), LABEL ":", sizeof LABEL) == 0, "a parse error starts with 'LABEL:'");
  }
  free(sc);
  free(text);
  return 0;
}
