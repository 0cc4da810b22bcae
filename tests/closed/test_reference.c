/*
 * test_reference.c - every closed-form quantity against the 60-digit mpmath
 * tables of data/reference/ (made by data/reference/make_reference.py, an
 * independent evaluation: direct formulas in high precision, a direct 4x4
 * solve for the two-part velocities, quadrature for the Green integral).
 *
 * Tolerance: a row fails if any output deviates by more than 1e-13 relative
 * (the failure threshold; the target is a few ulps and the worst
 * error found is printed per output, in units of DBL_EPSILON).  References
 * below 1e-290 (beyond the normal double range once rounded) must come out
 * below 1e-290 too.  A residual whose exact value is 0 (the terms cancel
 * exactly) must come out within 1e-15 absolute (its terms are O(1)).  Strings, booleans and nulls must match
 * exactly.  Rows outside a quantity's domain (the growing branch below s = E) must be refused with GP_EDOM
 * naming the assumption (checked against the phase rule computed from the row).
 *
 * usage: test_reference DIR [QUANTITY...]
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "growphase/gp_closed.h"
#include "growphase/gp_quantity.h"
#include "growphase/gp_model.h"
#include "growphase/gp_status.h"

#define TOL 1e-13
#define TINY 1e-290
#define MAXCOL 64

static int split(char *line, char **cells) {
  int n = 0;
  char *s = line;
  for (;;) {
    cells[n++] = s;
    char *c = strchr(s, ',');
    if (!c || n == MAXCOL)
      break;
    *c = '\0';
    s = c + 1;
  }
  char *nl = strpbrk(cells[n - 1], "\r\n");
  if (nl)
    *nl = '\0';
  return n;
}

typedef struct worst {
  char name[48];
  double err;
  int line;
} worst;

static int check_file(const char *dir, const char *file, const char *quantity, double *global_worst) {
  char path[1024];
  snprintf(path, sizeof path, "%s/%s.csv", dir, file);
  FILE *f = fopen(path, "r");
  if (!f) {
    printf("FAIL %s: cannot open %s\n", file, path);
    return 1;
  }
  const gp_quantity *q = gp_quantity_lookup(quantity);
  if (!q) {
    printf("FAIL %s: unknown quantity %s\n", file, quantity);
    fclose(f);
    return 1;
  }
  static char line[1 << 16], header[1 << 16];
  char *hcells[MAXCOL], *cells[MAXCOL];
  int nh = 0, lineno = 0, rows = 0, failures = 0, refused = 0;
  worst w[MAXCOL];
  memset(w, 0, sizeof w);
  while (fgets(line, sizeof line, f)) {
    lineno++;
    if (line[0] == '#' || line[0] == '\n')
      continue;
    if (nh == 0) {
      memcpy(header, line, sizeof header);
      nh = split(header, hcells);
      for (int i = 0; i < nh; i++)
        snprintf(w[i].name, sizeof w[i].name, "%s", hcells[i]);
      continue;
    }
    int nc = split(line, cells);
    if (nc != nh) {
      printf("FAIL %s:%d: %d cells, header has %d\n", file, lineno, nc, nh);
      failures++;
      continue;
    }
    gp_params p;
    gp_params_init(&p);
    int st = GP_OK;
    for (int i = 0; i < nc && !st; i++)
      if (strncmp(hcells[i], "out.", 4) != 0 && cells[i][0])
        st = gp_params_set(&p, hcells[i], cells[i]);
    gp_result r;
    gp_result_init(&r, quantity);
    if (!st)
      st = q->eval(&p, &r);
    if (st == GP_EDOM) {
      /* The tables hold rows on both sides of each closed form's domain: a refusal must be a row outside it,
       * by the phase rule computed here (the growing branch needs s > E, or s > max(E_l, E_r) for two parts),
       * and the message must name that assumption. */
      int outside = 0;
      const char *need = "";
      gp_params p2;
      gp_params_init(&p2);
      for (int i = 0; i < nc; i++)
        if (strncmp(hcells[i], "out.", 4) != 0 && cells[i][0])
          (void)gp_params_set(&p2, hcells[i], cells[i]);
      gp_model m2;
      if (gp_model_from_params(&p2, &m2, 1, !strcmp(quantity, "two_part")) == GP_OK) {
        if (m2.nparts == 1 && strcmp(quantity, "relaxation") && strcmp(quantity, "steady")) {
          outside = !(m2.s > m2.part[0].E);
          need = "s > E";
        } else if (m2.nparts == 2) {
          outside = !(m2.s > fmax(m2.part[0].E, m2.part[1].E));
          need = "s > max(E_l, E_r)";
        }
      }
      if (!outside || !strstr(gp_last_error(), need)) {
        printf("FAIL %s:%d: %s refused a row %s its domain (%s): %s\n", file, lineno, quantity,
               outside ? "outside" : "inside", need, gp_last_error());
        failures++;
      } else
        refused++;
      gp_result_clear(&r);
      continue;
    }
    if (st) {
      printf("FAIL %s:%d: %s returned %s: %s\n", file, lineno, quantity, gp_status_name(st), gp_last_error());
      failures++;
      gp_result_clear(&r);
      continue;
    }
    rows++;
    for (int i = 0; i < nc; i++) {
      if (strncmp(hcells[i], "out.", 4) != 0)
        continue;
      const char *name = hcells[i] + 4, *ref = cells[i];
      const gp_out *o = gp_result_get(&r, name);
      int bad = 0;
      double err = 0;
      if (!o) {
        printf("FAIL %s:%d: output %s missing\n", file, lineno, name);
        failures++;
        continue;
      }
      if (strcmp(ref, "null") == 0) {
        bad = o->kind != GP_OUT_NULL;
      } else if (strcmp(ref, "true") == 0 || strcmp(ref, "false") == 0) {
        bad = o->kind != GP_OUT_BOOL || o->b != (ref[0] == 't');
      } else {
        char *end;
        double x = strtod(ref, &end);
        if (end == ref) { /* a word */
          bad = o->kind != GP_OUT_WORD || strcmp(o->word, ref) != 0;
        } else if (o->kind != GP_OUT_NUM) {
          bad = 1;
        } else if (x == 0.0 && ref[0] != '-' && strstr(name, "residual")) {
          /* An exact zero that is a difference of O(1) terms (a residual of a
           * condition that holds exactly) can be met only to their rounding. */
          err = fabs(o->num);
          bad = !(err <= 1e-15);
        } else if (fabs(x) < TINY) {
          bad = !(fabs(o->num) < TINY);
        } else {
          err = fabs(o->num - x) / fabs(x);
          bad = !(err <= TOL);
        }
      }
      if (err > w[i].err) {
        w[i].err = err;
        w[i].line = lineno;
      }
      if (bad) {
        char got[64] = "?";
        if (o->kind == GP_OUT_NUM)
          gp_format_double(got, sizeof got, o->num);
        else if (o->kind == GP_OUT_WORD)
          snprintf(got, sizeof got, "%s", o->word);
        else if (o->kind == GP_OUT_BOOL)
          snprintf(got, sizeof got, "%s", o->b ? "true" : "false");
        else if (o->kind == GP_OUT_NULL)
          snprintf(got, sizeof got, "null");
        printf("FAIL %s:%d: %s = %s, reference %s (rel. err %.3g)\n", file, lineno, name, got, ref, err);
        failures++;
      }
    }
    gp_result_clear(&r);
  }
  fclose(f);
  for (int i = 0; i < nh; i++)
    if (strncmp(w[i].name, "out.", 4) == 0) {
      printf("%s %-14s %-28s worst rel. err %.3g (%.1f eps) at line %d\n", failures ? "FAIL" : "PASS", file,
             w[i].name + 4, w[i].err, w[i].err / DBL_EPSILON, w[i].line);
      if (w[i].err > *global_worst)
        *global_worst = w[i].err;
    }
  if (refused)
    printf("PASS %-14s %d rows outside the domain refused (GP_EDOM naming the assumption)\n", file, refused);
  if (rows == 0) {
    printf("FAIL %s: no rows\n", file);
    failures++;
  }
  return failures;
}

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: %s DIR [FILE[:QUANTITY]...]\n", argv[0]);
    return 2;
  }
  static const char *const all[] = {"regime",     "steady:steady", "steady_two_part:steady",
                                    "velocity",   "growth_rate",   "growing_length",
                                    "midpoint",   "two_part",      "green",
                                    "relaxation", "regulation",    "seth_hill",
                                    NULL};
  const char *const *list = all;
  if (argc > 2)
    list = (const char *const *)argv + 2;
  int fails = 0;
  double gw = 0;
  for (int i = 0; list[i] && (argc == 2 || i < argc - 2); i++) {
    char file[128], quantity[128];
    snprintf(file, sizeof file, "%s", list[i]);
    char *c = strchr(file, ':');
    if (c) {
      *c = '\0';
      snprintf(quantity, sizeof quantity, "%s", c + 1);
    } else
      snprintf(quantity, sizeof quantity, "%s", file);
    fails += check_file(argv[1], file, quantity, &gw);
  }
  printf("worst relative error over all tables: %.3g (%.1f eps)\n", gw, gw / DBL_EPSILON);
  printf("%d failures\n", fails);
  return fails ? 1 : 0;
}
