/*
 * gp_grid.h - one grid syntax and one point formula for every command that
 * evaluates on a grid (sweep --vary, track --vary, scaling --eps, profile
 * --vary): "FROM:TO:COUNT[:log|:lin]".
 *
 * Point i of COUNT (f = i/(COUNT - 1)): the endpoints exactly (point 0 is
 * FROM, point COUNT - 1 is TO), the interior
 *   linear  FROM (1 - f) + TO f
 *   log     10^(log10(FROM) + (log10(TO) - log10(FROM)) f)  (decades exact)
 * so that two commands given the same grid evaluate at bit-identical values.
 */
#ifndef GP_GRID_H
#define GP_GRID_H

#ifdef __cplusplus
extern "C" {
#endif

typedef struct gp_grid {
  double from, to;
  long count;
  int log; /* 1: log-spaced (FROM, TO > 0) */
} gp_grid;

/* Limits of a grid a caller accepts (the fields not set by gp_grid_limits_init are 0). */
typedef struct gp_grid_limits {
  long min_count, max_count; /* COUNT in [min_count, max_count] */
  int default_log;           /* spacing when neither :log nor :lin is written */
  int distinct;              /* 1: FROM != TO */
  int log_only;              /* 1: log-spaced always (:lin refused) */
} gp_grid_limits;
/* min_count 1, max_count 1e7, linear by default, FROM = TO allowed. */
void gp_grid_limits_init(gp_grid_limits *l);

/* Parse "FROM:TO:COUNT[:log|:lin]" (FROM, TO finite; COUNT an integer in the
 * limits; log needs FROM > 0 and TO > 0).  `what` names the option in the
 * message (for example "--vary zeta").  GP_EINVAL with a message on bad text. */
int gp_grid_parse(const char *text, const char *what, const gp_grid_limits *lim, gp_grid *g);
/* Point i (0 <= i < count) by the formula above. */
double gp_grid_point(const gp_grid *g, long i);

#ifdef __cplusplus
}
#endif
#endif /* GP_GRID_H */
