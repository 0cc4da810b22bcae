/*
 * fuzz_check.h - invariants shared by the libFuzzer harnesses of tests/fuzz.
 *
 * An error return is a normal outcome for hostile input; what must hold is
 * the library's contract: an error leaves a non-empty one-line message, a
 * success never carries a NaN or an infinity, and every parameter holds a
 * value inside its allowed range (or its default).  A broken invariant
 * aborts, which libFuzzer reports as a crash and saves the input.
 */
#ifndef GP_FUZZ_CHECK_H
#define GP_FUZZ_CHECK_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "growphase/gp_closed.h"
#include "growphase/gp_params.h"
#include "growphase/gp_result.h"
#include "growphase/gp_status.h"

/* Abort with a message naming the broken invariant. */
#define FUZZ_CHECK(cond, what)                                                                                         \
  do {                                                                                                                 \
    if (!(cond)) {                                                                                                     \
      fprintf(stderr, "fuzz: invariant broken: %s (%s) at %s:%d; last error: '%s'\n", (what), #cond, __FILE__,         \
              __LINE__, gp_last_error());                                                                              \
      abort();                                                                                                         \
    }                                                                                                                  \
  } while (0)

/* After a call returned `st` != GP_OK: a known code and a non-empty one-line message. */
static inline void fuzz_check_error(int st, const char *who) {
  FUZZ_CHECK(st > GP_OK && st < GP_STATUS_COUNT, who);
  const char *msg = gp_last_error();
  FUZZ_CHECK(msg != NULL && msg[0] != '\0', who);
  FUZZ_CHECK(strchr(msg, '\n') == NULL, who);
  FUZZ_CHECK(gp_last_status() == st, who);
}

/* 1 if x is allowed for parameter `id` (the ranges of gp_params.h). */
static inline int fuzz_param_in_range(int id, double x) {
  const gp_param_info *in = gp_param_info_of(id);
  if (!isfinite(x))
    return 0;
  switch (in->range) {
  case GP_R_POS:
    return x > 0;
  case GP_R_NONNEG:
    return x >= 0;
  case GP_R_FINITE:
    return 1;
  case GP_R_INT1:
    return x == floor(x) && x >= 1;
  case GP_R_INT0:
    return x == floor(x) && x >= 0;
  case GP_R_ENUM:
    return x == 0 || x == 1 || x == 2;
  }
  return 0;
}

/* Every given parameter is in range; every other one still holds its default. */
static inline void fuzz_check_params(const gp_params *p, const char *who) {
  for (int id = 0; id < GP_NPARAMS; id++) {
    double def = gp_param_info_of(id)->def;
    FUZZ_CHECK(p->given[id] == 0 || p->given[id] == 1, who);
    if (p->given[id])
      FUZZ_CHECK(fuzz_param_in_range(id, p->v[id]), who);
    else
      FUZZ_CHECK(isnan(def) ? isnan(p->v[id]) : p->v[id] == def, who);
  }
}

/* A successful result: a bounded number of outputs, every number and array element finite. */
static inline void fuzz_check_result(const gp_result *r, const char *who) {
  FUZZ_CHECK(r->nout >= 0 && r->nout <= GP_RESULT_MAX_OUT, who);
  for (int i = 0; i < r->nout; i++) {
    const gp_out *o = &r->out[i];
    FUZZ_CHECK(memchr(o->name, '\0', sizeof o->name) != NULL && o->name[0] != '\0', who);
    switch (o->kind) {
    case GP_OUT_NUM:
      FUZZ_CHECK(isfinite(o->num), who);
      break;
    case GP_OUT_ARRAY:
      FUZZ_CHECK(o->n == 0 || o->arr != NULL, who);
      for (size_t k = 0; k < o->n; k++)
        FUZZ_CHECK(isfinite(o->arr[k]), who);
      break;
    case GP_OUT_BOOL:
      FUZZ_CHECK(o->b == 0 || o->b == 1, who);
      break;
    case GP_OUT_WORD:
      FUZZ_CHECK(memchr(o->word, '\0', sizeof o->word) != NULL, who);
      break;
    case GP_OUT_NULL:
      break;
    }
  }
}

/* A closed form as a quantity (gp_closed.h): the harnesses call these directly, not through the
 * quantity table (src/quantity/), so that they link only closed/ and core/ (and scene/ for scenes). */
typedef struct fuzz_quantity {
  const char *name;
  int (*eval)(gp_params *p, gp_result *r);
} fuzz_quantity;

/* Evaluate quantity `q` on a copy of p (quantities may fill in defaults) and check the outcome. */
static inline void fuzz_eval_quantity(const fuzz_quantity *q, const gp_params *p) {
  gp_params c = *p;
  gp_result r;
  gp_result_init(&r, q->name);
  gp_clear_error();
  int st = q->eval(&c, &r);
  if (st == GP_OK)
    fuzz_check_result(&r, q->name);
  else
    fuzz_check_error(st, q->name);
  gp_result_clear(&r);
  FUZZ_CHECK(r.nout == 0, "gp_result_clear empties the result");
}

#endif /* GP_FUZZ_CHECK_H */
