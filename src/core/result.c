/* result.c - named outputs of a computation. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "growphase/gp_result.h"
#include "growphase/gp_status.h"
#include "core/shortest.h"

static const char *const verdict_names[] = {
#define GP_X_NAME(code, name) name,
    GP_VERDICT_LIST(GP_X_NAME)
#undef GP_X_NAME
};

const char *gp_verdict_name(gp_verdict v) { return (unsigned)v < GP_VERDICT_COUNT ? verdict_names[v] : "unknown"; }

int gp_verdict_parse(const char *name) {
  for (int i = 0; name && i < GP_VERDICT_COUNT; i++)
    if (strcmp(name, verdict_names[i]) == 0)
      return i;
  return -1;
}

/* Copy src into dst[n], truncated, always terminated (snprintf's "%s" without its formatting cost). */
static void copy_text(char *dst, size_t n, const char *src) {
  size_t len = strlen(src);
  if (len >= n)
    len = n - 1;
  memcpy(dst, src, len);
  dst[len] = '\0';
}

void gp_result_init(gp_result *r, const char *quantity) {
  /* Only the header: outputs are zeroed one by one as they are added (push), so
   * that the ~9 kB of slots a result holds are not cleared on every evaluation
   * (profile and sweep evaluate millions). */
  copy_text(r->quantity, sizeof r->quantity, quantity ? quantity : "");
  r->nout = 0;
  r->method[0] = r->reason[0] = r->assumptions[0] = '\0';
  r->seconds = NAN;
}

void gp_result_clear(gp_result *r) {
  for (int i = 0; i < r->nout; i++)
    free(r->out[i].arr);
  char q[GP_NAME_MAX];
  memcpy(q, r->quantity, sizeof q);
  gp_result_init(r, q);
}

static gp_out *push(gp_result *r, const char *name, gp_out_kind kind) {
  if (r->nout >= GP_RESULT_MAX_OUT) {
    gp_error(GP_ENOMEM, "too many outputs in result %s", r->quantity);
    return NULL;
  }
  gp_out *o = &r->out[r->nout++];
  memset(o, 0, sizeof *o);
  copy_text(o->name, sizeof o->name, name);
  o->kind = kind;
  o->err = NAN;
  return o;
}

int gp_result_num_err(gp_result *r, const char *name, double v, double err) {
  if (!isfinite(v))
    return gp_error(GP_EOVERFLOW,
                    "%s: output %s is not a finite double (%g); the inputs are beyond the range "
                    "in which it is representable",
                    r->quantity, name, v);
  gp_out *o = push(r, name, GP_OUT_NUM);
  if (!o)
    return GP_ENOMEM;
  o->num = v;
  o->err = err;
  return GP_OK;
}

int gp_result_num(gp_result *r, const char *name, double v) { return gp_result_num_err(r, name, v, NAN); }

int gp_result_word(gp_result *r, const char *name, const char *w) {
  gp_out *o = push(r, name, GP_OUT_WORD);
  if (!o)
    return GP_ENOMEM;
  snprintf(o->word, sizeof o->word, "%s", w);
  return GP_OK;
}

int gp_result_bool(gp_result *r, const char *name, int b) {
  gp_out *o = push(r, name, GP_OUT_BOOL);
  if (!o)
    return GP_ENOMEM;
  o->b = b ? 1 : 0;
  return GP_OK;
}

int gp_result_null(gp_result *r, const char *name) { return push(r, name, GP_OUT_NULL) ? GP_OK : GP_ENOMEM; }

int gp_result_array(gp_result *r, const char *name, const double *v, size_t n) {
  for (size_t i = 0; i < n; i++)
    if (!isfinite(v[i]))
      return gp_error(GP_EOVERFLOW, "%s: element %zu of output %s is not finite", r->quantity, i, name);
  double *copy = malloc((n ? n : 1) * sizeof *copy);
  if (!copy)
    return gp_error(GP_ENOMEM, "out of memory for output %s", name);
  gp_out *o = push(r, name, GP_OUT_ARRAY);
  if (!o) {
    free(copy);
    return GP_ENOMEM;
  }
  if (n)
    memcpy(copy, v, n * sizeof *copy);
  o->arr = copy;
  o->n = n;
  return GP_OK;
}

const gp_out *gp_result_get(const gp_result *r, const char *name) {
  for (int i = 0; i < r->nout; i++)
    if (strcmp(r->out[i].name, name) == 0)
      return &r->out[i];
  return NULL;
}

void gp_format_double(char *buf, size_t size, double v) { gp_shortest_format(buf, size, v); }
