/*
 * fuzz_params.c - libFuzzer harness for the name=value argument parser.
 *
 * The input is split at NUL and newline bytes into assignments, each passed
 * to gp_params_assign as the CLI passes an argv word.  Checked:
 *   - a refused assignment returns GP_EINVAL with a message and leaves the
 *     parameter set exactly as it was;
 *   - an accepted one marks its name given, with a value in range;
 * and, when every assignment was accepted, gp_model_from_params and each
 * closed form of the `eval` table either fail with a message or return only
 * finite numbers.  The table's numerical entries (spectrum, simulation) are
 * left out: they cost milliseconds to seconds a call, and their inputs reach
 * them through the same parser and model.
 *
 * Build and run: tools/fuzz params.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_check.h"
#include "growphase/gp_closed.h"
#include "growphase/gp_model.h"
#include "growphase/gp_params.h"
#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* The closed forms of the `eval` table (microseconds each); active_modes is the exact 2x2
 * spectrum (src/spectrum/active_modes.c, which needs nothing else of spectrum/). */
static const fuzz_quantity closed_forms[] = {{"regime", gp_closed_quantity_regime},
                                             {"steady", gp_closed_quantity_steady},
                                             {"velocity", gp_closed_quantity_velocity},
                                             {"growth_rate", gp_closed_quantity_growth_rate},
                                             {"growing_length", gp_closed_quantity_growing_length},
                                             {"midpoint", gp_closed_quantity_midpoint},
                                             {"two_part", gp_closed_quantity_two_part},
                                             {"fractions", gp_closed_quantity_fractions},
                                             {"green", gp_closed_quantity_green},
                                             {"relaxation", gp_closed_quantity_relaxation},
                                             {"active_modes", gp_spectrum_active_modes_quantity},
                                             {"regulation", gp_closed_quantity_regulation},
                                             {"seth_hill", gp_closed_quantity_seth_hill}};

/* One assignment: refused cleanly or accepted into range. */
static int assign_one(gp_params *p, const char *tok) {
  gp_params before = *p;
  gp_clear_error();
  int st = gp_params_assign(p, tok);
  if (st != GP_OK) {
    fuzz_check_error(st, "gp_params_assign refused");
    FUZZ_CHECK(st == GP_EINVAL, "gp_params_assign refuses with GP_EINVAL");
    FUZZ_CHECK(memcmp(&before, p, sizeof before) == 0, "a refused assignment leaves the parameters unchanged");
    return 0;
  }
  const char *eq = strchr(tok, '=');
  FUZZ_CHECK(eq != NULL && eq != tok, "an accepted assignment has the form name=value");
  char name[64];
  size_t n = (size_t)(eq - tok);
  FUZZ_CHECK(n < sizeof name, "an accepted name is shorter than 64 bytes");
  memcpy(name, tok, n);
  name[n] = '\0';
  int id = gp_param_lookup(name);
  FUZZ_CHECK(id >= 0, "an accepted name is a known parameter");
  FUZZ_CHECK(p->given[id] == 1, "an accepted parameter is marked given");
  FUZZ_CHECK(fuzz_param_in_range(id, p->v[id]), "an accepted value is in range");
  return 1;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  char *buf = malloc(size + 1);
  if (!buf)
    return 0;
  memcpy(buf, data, size);
  buf[size] = '\0';

  gp_params p;
  gp_params_init(&p);
  int all_ok = 1, ntok = 0;
  size_t start = 0;
  for (size_t i = 0; i <= size; i++) {
    if (i < size && buf[i] != '\0' && buf[i] != '\n')
      continue;
    buf[i] = '\0';
    if (i > start) { /* empty tokens (a trailing newline) are skipped */
      ntok++;
      all_ok &= assign_one(&p, buf + start);
    }
    start = i + 1;
  }
  fuzz_check_params(&p, "parameters after the assignments");

  if (all_ok && ntok > 0) {
    gp_model m;
    gp_params c = p;
    gp_clear_error();
    int st = gp_model_from_params(&c, &m, 0, 0);
    if (st != GP_OK)
      fuzz_check_error(st, "gp_model_from_params");
    else {
      FUZZ_CHECK(m.nparts == 1 || m.nparts == 2, "a model has one or two parts");
      FUZZ_CHECK(m.d >= 1 && m.d <= 3, "a model's dimension is 1, 2 or 3");
    }
    for (size_t i = 0; i < sizeof closed_forms / sizeof closed_forms[0]; i++)
      fuzz_eval_quantity(&closed_forms[i], &p);
  }
  free(buf);
  return 0;
}
