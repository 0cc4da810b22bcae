/* params.c - the parameter table: parsing, validation, defaults, use tracking. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "growphase/gp_params.h"
#include "growphase/gp_status.h"

static const gp_param_info gp_param_table[GP_NPARAMS] = {
#define GP_X_INFO(id, name, def, range, group, desc) {name, def, range, group, desc},
    GP_PARAM_LIST(GP_X_INFO)
#undef GP_X_INFO
};

static const char *const gp_rho_bc_names[] = {"rho0", "zero", "neumann"};

/* Largest accepted integer parameter values (refuse absurd requests early). */
#define GP_MAX_DIM 3
#define GP_MAX_MODE 10000000.0

const gp_param_info *gp_param_info_of(int id) {
  if (id < 0 || id >= GP_NPARAMS)
    return NULL;
  return &gp_param_table[id];
}

int gp_param_lookup(const char *name) {
  for (int i = 0; i < GP_NPARAMS; i++)
    if (strcmp(gp_param_table[i].name, name) == 0)
      return i;
  return -1;
}

const char *gp_param_range_text(int id) {
  if (id == GP_P_DIM)
    return "an integer from 1 to 3";
  if (id == GP_P_N)
    return "an integer from 0 to 1e7";
  switch (gp_param_table[id].range) {
  case GP_R_POS:
    return "a finite number > 0";
  case GP_R_NONNEG:
    return "a finite number >= 0";
  case GP_R_FINITE:
    return "a finite number";
  case GP_R_INT1:
    return "an integer >= 1";
  case GP_R_INT0:
    return "an integer >= 0";
  case GP_R_ENUM:
    return "one of rho0, zero, neumann";
  }
  return "?";
}

static char gp_param_names_buf[1024];
static pthread_once_t gp_param_names_once = PTHREAD_ONCE_INIT;
static void gp_param_names_fill(void) { /* once: callers in several threads (sweep --jobs, Python) see it whole */
  size_t off = 0;
  for (int i = 0; i < GP_NPARAMS; i++)
    off += (size_t)snprintf(gp_param_names_buf + off, sizeof gp_param_names_buf - off, "%s%s", i ? ", " : "",
                            gp_param_table[i].name);
}

const char *gp_param_names(void) {
  pthread_once(&gp_param_names_once, gp_param_names_fill);
  return gp_param_names_buf;
}

const char *gp_rho_bc_name(int v) {
  if (v < 0 || v > 2)
    return "?";
  return gp_rho_bc_names[v];
}

void gp_params_init(gp_params *p) {
  for (int i = 0; i < GP_NPARAMS; i++) {
    p->v[i] = gp_param_table[i].def;
    p->given[i] = 0;
    p->used[i] = 0;
  }
}

static int check_value(int id, double x, const char *text) {
  const gp_param_info *in = &gp_param_table[id];
  const char *shown = text ? text : "";
  char num[64];
  int ok = isfinite(x);
  switch (in->range) {
  case GP_R_POS:
    ok = ok && x > 0;
    break;
  case GP_R_NONNEG:
    ok = ok && x >= 0;
    break;
  case GP_R_FINITE:
    break;
  case GP_R_INT1:
  case GP_R_INT0:
    ok = ok && x == floor(x) && x >= (in->range == GP_R_INT1 ? 1 : 0);
    if (id == GP_P_DIM)
      ok = ok && x <= GP_MAX_DIM;
    if (id == GP_P_N)
      ok = ok && x <= GP_MAX_MODE;
    break;
  case GP_R_ENUM:
    ok = ok && x >= 0 && x <= 2 && x == floor(x);
    break;
  }
  if (!ok && !text) { /* the value as a number, formatted only for the message */
    snprintf(num, sizeof num, "%.17g", x);
    shown = num;
  }
  if (!ok)
    return gp_error(GP_EINVAL, "parameter %s = %s is out of range: must be %s (%s)", in->name, shown,
                    gp_param_range_text(id), in->desc);
  return GP_OK;
}

int gp_params_set_value(gp_params *p, int id, double value) {
  if (id < 0 || id >= GP_NPARAMS)
    return gp_error(GP_EINVAL, "unknown parameter index %d", id);
  int st = check_value(id, value, NULL);
  if (st)
    return st;
  p->v[id] = value;
  p->given[id] = 1;
  return GP_OK;
}

/* A copy of text safe to echo in a message: at most 64 characters, control characters as '?'. */
static const char *shown(const char *text, char *buf, size_t n) {
  size_t i = 0;
  for (; text[i] && i + 1 < n && i < 64; i++)
    buf[i] = ((unsigned char)text[i] < 0x20 || text[i] == 0x7f) ? '?' : text[i];
  buf[i] = '\0';
  return buf;
}

int gp_params_set(gp_params *p, const char *name, const char *value_raw) {
  char vbuf[80], nbuf[80];
  const char *value = value_raw;
  int id = gp_param_lookup(name);
  name = id >= 0 ? name : shown(name, nbuf, sizeof nbuf);
  if (id < 0)
    return gp_error(GP_EINVAL, "unknown parameter '%s'; known parameters: %s", name, gp_param_names());
  if (value_raw == NULL || value_raw[0] == '\0')
    return gp_error(GP_EINVAL, "parameter %s has an empty value: must be %s", name, gp_param_range_text(id));
  double x;
  if (gp_param_table[id].range == GP_R_ENUM) {
    int k = -1;
    for (int j = 0; j < 3; j++)
      if (strcmp(value_raw, gp_rho_bc_names[j]) == 0)
        k = j;
    value = shown(value_raw, vbuf, sizeof vbuf);
    if (k < 0)
      return gp_error(GP_EINVAL, "parameter %s = '%.64s' is not allowed: must be %s", name, value,
                      gp_param_range_text(id));
    x = k;
  } else {
    char *end = NULL;
    errno = 0;
    x = strtod(value_raw, &end);
    value = shown(value_raw, vbuf, sizeof vbuf);
    while (end && *end && isspace((unsigned char)*end))
      end++;
    if (end == value_raw || (end && *end != '\0'))
      return gp_error(GP_EINVAL, "parameter %s = '%.64s' is not a number: must be %s", name, value,
                      gp_param_range_text(id));
    if (errno == ERANGE && !isfinite(x))
      return gp_error(GP_EINVAL, "parameter %s = '%.64s' overflows a double: must be %s", name, value,
                      gp_param_range_text(id));
  }
  int st = check_value(id, x, value);
  if (st)
    return st;
  p->v[id] = x;
  p->given[id] = 1;
  return GP_OK;
}

int gp_params_assign(gp_params *p, const char *assignment) {
  const char *eq = strchr(assignment, '=');
  if (!eq || eq == assignment)
    return gp_error(GP_EINVAL, "expected name=value, got '%.64s'", assignment);
  char name[64];
  size_t n = (size_t)(eq - assignment);
  if (n >= sizeof name)
    return gp_error(GP_EINVAL, "parameter name too long in '%.64s'", assignment);
  memcpy(name, assignment, n);
  name[n] = '\0';
  return gp_params_set(p, name, eq + 1);
}

double gp_par(gp_params *p, int id) {
  p->used[id] = 1;
  return p->v[id];
}

int gp_par_has(const gp_params *p, int id) { return !isnan(p->v[id]); }

int gp_par_require(gp_params *p, int id, const char *who) {
  p->used[id] = 1;
  if (isnan(p->v[id]))
    return gp_error(GP_EINVAL, "%s needs parameter %s (%s), which must be %s", who, gp_param_table[id].name,
                    gp_param_table[id].desc, gp_param_range_text(id));
  return GP_OK;
}

void gp_params_clear_used(gp_params *p) { memset(p->used, 0, sizeof p->used); }
