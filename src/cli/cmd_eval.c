/* cmd_eval.c - `growphase eval` (closed forms) and `growphase profile` (a closed form on a grid). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "growphase/gp_closed.h"
#include "growphase/gp_quantity.h"
#include "growphase/gp_status.h"

static void list_quantities(void) {
  printf("%-16s  %-60s  %s\n", "quantity", "inputs", "outputs");
  for (int i = 0; i < gp_quantity_count(); i++) {
    const gp_quantity *q = gp_quantity_at(i);
    printf("%-16s  %-60s  %s\n", q->name, q->inputs, q->outputs);
  }
  printf("\nparameters (name, default, allowed range, meaning):\n");
  for (int i = 0; i < GP_NPARAMS; i++) {
    const gp_param_info *pi = gp_param_info_of(i);
    char def[32] = "-";
    if (pi->range == GP_R_ENUM)
      snprintf(def, sizeof def, "%s", gp_rho_bc_name((int)pi->def));
    else if (!isnan(pi->def))
      cli_num(def, sizeof def, pi->def);
    printf("  %-8s %-6s %-28s %s\n", pi->name, def, gp_param_range_text(i), pi->desc);
  }
}

/* Warn about parameters given but not read by the computation. */
static void warn_unused(const gp_params *p, const char *who) {
  for (int i = 0; i < GP_NPARAMS; i++)
    if (p->given[i] && !p->used[i])
      fprintf(stderr, "growphase: note: parameter %s was given but %s does not use it\n", gp_param_info_of(i)->name,
              who);
}

/* Parse name=value arguments; a name given twice is an error. */
static int parse_assignments(gp_params *p, int n, char **args) {
  for (int i = 0; i < n; i++) {
    const char *eq = strchr(args[i], '=');
    if (eq) {
      char name[64];
      size_t len = (size_t)(eq - args[i]);
      if (len > 0 && len < sizeof name) {
        memcpy(name, args[i], len);
        name[len] = '\0';
        int id = gp_param_lookup(name);
        if (id >= 0 && p->given[id])
          return gp_error(GP_EINVAL, "parameter %s is given twice", name);
      }
    }
    int st = gp_params_assign(p, args[i]);
    if (st)
      return st;
  }
  return GP_OK;
}

int cmd_eval(int argc, char **argv) {
  int json = 0;
  const char *qname = NULL;
  char **assign = calloc((size_t)argc + 1, sizeof *assign);
  int na = 0;
  if (!assign)
    return cli_usage_error("out of memory");
  for (int i = 1; i < argc; i++) {
    if (strcmp(argv[i], "--json") == 0)
      json = 1;
    else if (strcmp(argv[i], "--list") == 0) {
      list_quantities();
      free(assign);
      return 0;
    } else if (argv[i][0] == '-' && argv[i][1] == '-') {
      free(assign);
      return cli_usage_error("eval: unknown option %s (options: --json, --list)", argv[i]);
    } else if (!strchr(argv[i], '=') && !qname)
      qname = argv[i];
    else
      assign[na++] = argv[i];
  }
  if (!qname) {
    free(assign);
    return cli_usage_error("eval: name a quantity (one of %s); `growphase eval --list` describes them",
                           gp_quantity_names());
  }
  const gp_quantity *q = gp_quantity_lookup(qname);
  if (!q) {
    free(assign);
    return cli_usage_error("eval: unknown quantity '%s'; known quantities: %s", qname, gp_quantity_names());
  }
  gp_params p;
  gp_params_init(&p);
  int st = parse_assignments(&p, na, assign);
  free(assign);
  if (st)
    return cli_fail(st);
  gp_result r;
  gp_result_init(&r, q->name);
  st = q->eval(&p, &r);
  if (st) {
    gp_result_clear(&r);
    return cli_fail(st);
  }
  warn_unused(&p, q->name);
  if (json)
    st = cli_print_json(stdout, &r, &p);
  else
    cli_print_table(stdout, &r);
  gp_result_clear(&r);
  return st ? cli_fail(st) : 0;
}

/* ---- profile ----------------------------------------------------------- */

int cmd_profile(int argc, char **argv) {
  const char *qname = NULL, *out = NULL, *vary = NULL;
  long points = 101;
  char **assign = calloc((size_t)argc + 1, sizeof *assign);
  int na = 0;
  if (!assign)
    return cli_usage_error("out of memory");
  for (int i = 1; i < argc; i++) {
    if (strcmp(argv[i], "--points") == 0 && i + 1 < argc) {
      char *end;
      points = strtol(argv[++i], &end, 10);
      if (*end || points < 2 || points > 100000000) {
        free(assign);
        return cli_usage_error("profile: --points %s must be an integer from 2 to 1e8", argv[i]);
      }
    } else if (strcmp(argv[i], "--out") == 0 && i + 1 < argc)
      out = argv[++i];
    else if (strcmp(argv[i], "--vary") == 0 && i + 1 < argc)
      vary = argv[++i];
    else if (argv[i][0] == '-' && argv[i][1] == '-') {
      free(assign);
      return cli_usage_error("profile: unknown or incomplete option %s (options: --points N, --vary NAME=FROM:TO, "
                             "--out FILE.csv)",
                             argv[i]);
    } else if (!strchr(argv[i], '=') && !qname)
      qname = argv[i];
    else
      assign[na++] = argv[i];
  }
  const gp_quantity *q = qname ? gp_quantity_lookup(qname) : NULL;
  if (!q) {
    free(assign);
    return cli_usage_error("profile: name a quantity (one of %s)", gp_quantity_names());
  }
  gp_params p;
  gp_params_init(&p);
  int st = parse_assignments(&p, na, assign);
  free(assign);
  if (st)
    return cli_fail(st);

  /* The grid: --vary NAME=FROM:TO, or the quantity's natural variable. */
  int vid = -1;
  double from = NAN, to = NAN;
  if (vary) {
    char name[64];
    const char *eq = strchr(vary, '=');
    size_t len = eq ? (size_t)(eq - vary) : 0;
    if (!eq || len == 0 || len >= sizeof name || sscanf(eq + 1, "%lf:%lf", &from, &to) != 2 || !isfinite(from) ||
        !isfinite(to))
      return cli_usage_error("profile: --vary %s must be NAME=FROM:TO with finite numbers", vary);
    memcpy(name, vary, len);
    name[len] = '\0';
    vid = gp_param_lookup(name);
    if (vid < 0)
      return cli_usage_error("profile: --vary: unknown parameter '%s'; known: %s", name, gp_param_names());
  } else if (strcmp(q->name, "velocity") == 0 || strcmp(q->name, "green") == 0) {
    vid = strcmp(q->name, "velocity") == 0 ? GP_P_X : GP_P_Y;
    if (!p.given[GP_P_L])
      return cli_usage_error("profile %s: give L (the current length); the grid spans [-L/2, L/2]", q->name);
    from = -0.5 * p.v[GP_P_L];
    to = 0.5 * p.v[GP_P_L];
  } else if (strcmp(q->name, "growing_length") == 0) {
    vid = GP_P_T;
    if (!p.given[GP_P_T])
      return cli_usage_error("profile growing_length: give t (the end time); the grid spans [0, t]");
    from = 0;
    to = p.v[GP_P_T];
  } else {
    return cli_usage_error("profile %s: say which parameter to grid with --vary NAME=FROM:TO", q->name);
  }

  cli_atomic a = {0};
  FILE *f = stdout;
  if (out) {
    if ((st = cli_atomic_open(&a, out)))
      return cli_fail(st);
    f = a.f;
  }
  gp_result r;
  gp_result_init(&r, q->name);
  for (long i = 0; i < points && !st; i++) {
    /* Endpoints exactly, interior points by linear interpolation. */
    double val = i == 0 ? from : i == points - 1 ? to : from + (to - from) * ((double)i / (double)(points - 1));
    if ((st = gp_params_set_value(&p, vid, val)))
      break;
    gp_result_clear(&r);
    if ((st = q->eval(&p, &r)))
      break;
    if (i == 0) {
      fprintf(f, "%s", gp_param_info_of(vid)->name);
      for (int k = 0; k < r.nout; k++)
        if (r.out[k].kind == GP_OUT_NUM)
          fprintf(f, ",%s", r.out[k].name);
      fprintf(f, "\n");
    }
    char buf[40];
    cli_num(buf, sizeof buf, val);
    fprintf(f, "%s", buf);
    for (int k = 0; k < r.nout; k++)
      if (r.out[k].kind == GP_OUT_NUM) {
        cli_num(buf, sizeof buf, r.out[k].num);
        fprintf(f, ",%s", buf);
      }
    fprintf(f, "\n");
  }
  gp_result_clear(&r);
  if (st) {
    if (out)
      cli_atomic_abort(&a);
    return cli_fail(st);
  }
  if (out && (st = cli_atomic_commit(&a)))
    return cli_fail(st);
  return 0;
}
