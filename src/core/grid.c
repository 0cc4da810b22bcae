/* grid.c - the grid syntax FROM:TO:COUNT[:log|:lin] and its point formula (gp_grid.h). */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "growphase/gp_grid.h"
#include "growphase/gp_status.h"

void gp_grid_limits_init(gp_grid_limits *l) {
  l->min_count = 1;
  l->max_count = 10000000;
  l->default_log = 0;
  l->distinct = 0;
  l->log_only = 0;
}

/* A finite double ending at ':' (consumed); 0 on success. */
static int field_double(const char **s, double *v) {
  char *end;
  errno = 0;
  *v = strtod(*s, &end);
  if (end == *s || *end != ':' || !isfinite(*v))
    return -1;
  *s = end + 1;
  return 0;
}

int gp_grid_parse(const char *text, const char *what, const gp_grid_limits *lim, gp_grid *g) {
  gp_grid_limits def;
  if (!lim) {
    gp_grid_limits_init(&def);
    lim = &def;
  }
  const char *form = lim->log_only      ? "FROM:TO:COUNT[:log] (log-spaced)"
                     : lim->default_log ? "FROM:TO:COUNT[:lin] (log-spaced unless :lin)"
                                        : "FROM:TO:COUNT[:log]";
  if (!text)
    return gp_error(GP_EINVAL, "%s: expected %s", what, form);
  const char *s = text;
  if (field_double(&s, &g->from) || field_double(&s, &g->to))
    return gp_error(GP_EINVAL, "%s %s: expected %s with finite numbers FROM and TO", what, text, form);
  char *end;
  errno = 0;
  long c = strtol(s, &end, 10);
  if (end == s || errno || (*end && *end != ':'))
    return gp_error(GP_EINVAL, "%s %s: expected %s; COUNT must be an integer from %ld to %ld", what, text, form,
                    lim->min_count, lim->max_count);
  if (c < lim->min_count || c > lim->max_count)
    return gp_error(GP_EINVAL, "%s %s: COUNT = %ld must be an integer from %ld to %ld", what, text, c, lim->min_count,
                    lim->max_count);
  g->count = c;
  g->log = lim->default_log || lim->log_only;
  if (*end == ':') {
    if (!strcmp(end + 1, "log"))
      g->log = 1;
    else if (!strcmp(end + 1, "lin") && !lim->log_only)
      g->log = 0;
    else
      return gp_error(GP_EINVAL, "%s %s: the optional fourth field must be %s", what, text,
                      lim->log_only ? "'log' (this grid is always log-spaced)" : "'log' or 'lin'");
  }
  if (g->log && !(g->from > 0 && g->to > 0))
    return gp_error(GP_EINVAL, "%s %s: a log axis needs FROM > 0 and TO > 0", what, text);
  if (lim->distinct && !(g->from != g->to))
    return gp_error(GP_EINVAL, "%s %s: FROM and TO must differ", what, text);
  return GP_OK;
}

double gp_grid_point(const gp_grid *g, long i) {
  if (i <= 0 || g->count <= 1)
    return g->from;
  if (i >= g->count - 1)
    return g->to;
  double f = (double)i / (double)(g->count - 1);
  if (g->log) {
    /* In base 10, so that a grid between powers of ten hits the decades exactly
     * (0.1:10:5:log gives 1 and 10^0.5, not 1.0000000000000004 as e^(ln 0.1 + ...) does):
     * log10 of a power of ten is the exact integer, and pow(10, k) is exact for integer k. */
    double a = log10(g->from), b = log10(g->to);
    return pow(10.0, a + (b - a) * f);
  }
  return g->from * (1 - f) + g->to * f;
}
