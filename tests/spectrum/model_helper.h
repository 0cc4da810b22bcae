/* model_helper.h - build a gp_model from "name=value" strings for the tests. */
#ifndef GP_TEST_MODEL_HELPER_H
#define GP_TEST_MODEL_HELPER_H
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

#include "growphase/gp_model.h"
#include "growphase/gp_params.h"
#include "growphase/gp_status.h"

/* NULL-terminated list of assignments. */
static gp_model make_model(const char *first, ...) {
  gp_params p;
  gp_params_init(&p);
  va_list ap;
  va_start(ap, first);
  for (const char *a = first; a; a = va_arg(ap, const char *))
    if (gp_params_assign(&p, a)) {
      fprintf(stderr, "bad assignment %s: %s\n", a, gp_last_error());
      exit(2);
    }
  va_end(ap);
  gp_model m;
  if (gp_model_from_params(&p, &m, 1, 0)) {
    fprintf(stderr, "model: %s\n", gp_last_error());
    exit(2);
  }
  return m;
}
#endif
