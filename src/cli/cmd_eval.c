/* cmd_eval.c - `growphase eval` (closed forms) and `growphase profile` (a closed form on a grid). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "growphase/gp_closed.h"
#include "growphase/gp_quantity.h"
#include "growphase/gp_status.h"
#include "opts.h"

static void list_quantities(void) {
  printf("%-16s  %-60s  %s\n", "quantity", "inputs", "outputs");
  for (int i = 0; i < gp_quantity_count(); i++) {
    const gp_quantity *q = gp_quantity_at(i);
    printf("%-16s  %-60s  %s\n", q->name, q->inputs, q->outputs);
    const char *dom = gp_closed_domain(q->name); /* outside it the quantity refuses (exit 2), naming what answers */
    if (dom)
      printf("%-16s  domain: %s\n", "", dom);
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

int cmd_eval(int argc, char **argv) {
  int json = 0, list = 0;
  cli_opt opts[] = {
      CLI_JSON_OPT(json),
      {.name = "list",
       .kind = CLI_FLAG,
       .dst = &list,
       .ival = 1,
       .def = "off",
       .help = "list the quantities, their inputs and outputs, and the parameters"},
  };
  cli_cmd c = {.name = "eval",
               .summary = "Evaluate a closed form (or any quantity of the table) at one point.",
               .positional = "QUANTITY",
               .min_pos = 0,
               .max_pos = 1,
               .params = 1,
               .example = "growphase eval steady sigma_b=0.5",
               .opts = opts,
               .nopts = CLI_NOPTS(opts)};
  cli_args a;
  int rc = cli_parse(&c, argc, argv, &a);
  if (rc)
    return rc == CLI_EXIT_HELP ? 0 : rc;
  if (list) {
    cli_args_free(&a);
    list_quantities();
    return 0;
  }
  const char *qname = a.npos ? a.pos[0] : NULL;
  if (!qname) {
    cli_args_free(&a);
    return cli_usage_error("eval: name a quantity (one of %s); `growphase eval --list` describes them",
                           gp_quantity_names());
  }
  const gp_quantity *q = gp_quantity_lookup(qname);
  if (!q) {
    cli_args_free(&a);
    return cli_usage_error("eval: unknown quantity '%s'; known quantities: %s", qname, gp_quantity_names());
  }
  gp_params p;
  gp_params_init(&p);
  rc = cli_apply_params(&a, &p);
  cli_args_free(&a);
  if (rc)
    return rc;
  int st;
  gp_result r;
  gp_result_init(&r, q->name);
  st = q->eval(&p, &r);
  if (st) {
    gp_result_clear(&r);
    return cli_fail(st);
  }
  warn_unused(&p, q->name);
  if (json)
    st = cli_print_json(stdout, &r, &p, "eval");
  else
    cli_print_table(stdout, &r);
  gp_result_clear(&r);
  return st ? cli_fail(st) : 0;
}

/* ---- profile ----------------------------------------------------------- */

int cmd_profile(int argc, char **argv) {
  const char *out = "-";
  int points = 101;
  cli_vary vary[1];
  cli_opt opts[] = {
      {.name = "vary",
       .kind = CLI_VARY,
       .dst = vary,
       .metavar = "NAME=FROM:TO:COUNT[:log]",
       .def = "the quantity's own variable (x of velocity, y of green: [-L/2, L/2]; t of growing_length: [0, t])",
       .help = "the parameter to grid and its grid",
       .lim = {.min_count = 2, .max_count = 100000000}},
      {.name = "points",
       .kind = CLI_INT,
       .dst = &points,
       .metavar = "N",
       .def = "101",
       .help = "points of the quantity's own grid (without --vary; with it, COUNT gives them)",
       .lo = 2,
       .hi = 100000000},
      {.name = "out", .kind = CLI_OUTPUT, .dst = &out, .metavar = "FILE.csv|-", .def = "-", .help = "the CSV"},
  };
  cli_cmd c = {.name = "profile",
               .summary = "A closed form on a grid of one parameter, as CSV (a header row, then one row a point).",
               .positional = "QUANTITY",
               .min_pos = 0,
               .max_pos = 1,
               .params = 1,
               .example = "growphase profile velocity sigma_b=1.5 L=20 --points 1000 --out v.csv",
               .opts = opts,
               .nopts = CLI_NOPTS(opts)};
  cli_args args;
  int rc = cli_parse(&c, argc, argv, &args);
  if (rc)
    return rc == CLI_EXIT_HELP ? 0 : rc;
  const gp_quantity *q = args.npos ? gp_quantity_lookup(args.pos[0]) : NULL;
  if (!q) {
    cli_args_free(&args);
    return cli_usage_error("profile: name a quantity (one of %s)", gp_quantity_names());
  }
  if (cli_find(&c, "vary")->given && cli_find(&c, "points")->given) {
    cli_args_free(&args);
    return cli_usage_error("profile: --points does not apply with --vary: the grid's COUNT gives the points");
  }
  gp_params p;
  gp_params_init(&p);
  rc = cli_apply_params(&args, &p);
  cli_args_free(&args);
  if (rc)
    return rc;
  int st = GP_OK;

  /* The grid: --vary NAME=FROM:TO:COUNT[:log], or the quantity's natural variable. */
  int vid = -1;
  gp_grid grid = {.count = points};
  if (cli_find(&c, "vary")->given) {
    vid = vary[0].id;
    grid = vary[0].g;
  } else if (strcmp(q->name, "velocity") == 0 || strcmp(q->name, "green") == 0) {
    vid = strcmp(q->name, "velocity") == 0 ? GP_P_X : GP_P_Y;
    if (!p.given[GP_P_L])
      return cli_usage_error("profile %s: give L (the current length); the grid spans [-L/2, L/2]", q->name);
    grid.from = -0.5 * p.v[GP_P_L];
    grid.to = 0.5 * p.v[GP_P_L];
  } else if (strcmp(q->name, "growing_length") == 0) {
    vid = GP_P_T;
    if (!p.given[GP_P_T])
      return cli_usage_error("profile growing_length: give t (the end time); the grid spans [0, t]");
    grid.from = 0;
    grid.to = p.v[GP_P_T];
  } else {
    return cli_usage_error("profile %s: say which parameter to grid with --vary NAME=FROM:TO:COUNT[:log]", q->name);
  }
  long npoints = grid.count;
  int to_stdout = cli_is_stdout(out);

  cli_atomic a = {0};
  FILE *f = stdout;
  if (!to_stdout) {
    if ((st = cli_atomic_open(&a, out)))
      return cli_fail(st);
    f = a.f;
  }
  /* The points in blocks, each formatted into one buffer (reused: no fresh pages to fault in) and written
   * in one fwrite (a million rows: some 120 writes, not 3 million fprintf calls); a failing point stops
   * the output.  Serial: two OpenMP threads took 80% more CPU (waiting to write in order) for little
   * less wall time on this loaded 2-core machine. */
  enum { PROFILE_BLOCK = 8192 };
  long nblk = (npoints + PROFILE_BLOCK - 1) / PROFILE_BLOCK;
  char first_msg[512] = "";
  {
    gp_params pk = p;
    gp_result r;
    gp_result_init(&r, q->name);
    size_t cap = 0;
    char *t = NULL;
    for (long k = 0; k < nblk && !st; k++) {
      long i0 = k * PROFILE_BLOCK, i1 = i0 + PROFILE_BLOCK < npoints ? i0 + PROFILE_BLOCK : npoints;
      size_t off = 0;
      int s = GP_OK;
      char msg[512] = "";
      for (long i = i0; i < i1 && !s; i++) {
        double val = gp_grid_point(&grid, i); /* the formula of gp_grid.h, as sweep and track */
        if ((s = gp_params_set_value(&pk, vid, val)))
          break;
        gp_result_clear(&r);
        if ((s = q->eval(&pk, &r)))
          break;
        size_t need = off + 26 * (size_t)(r.nout + 1) + 2 + (i == 0 ? (size_t)(r.nout + 1) * GP_NAME_MAX : 0);
        if (need > cap) { /* a row: at most 25 characters a number */
          size_t nc = 2 * need > 65536 ? 2 * need : 65536;
          char *bigger = realloc(t, nc);
          if (!bigger) {
            s = gp_error(GP_ENOMEM, "profile: out of memory");
            break;
          }
          t = bigger;
          cap = nc;
        }
        if (i == 0) {
          off += (size_t)snprintf(t + off, cap - off, "%s", gp_param_info_of(vid)->name);
          for (int o = 0; o < r.nout; o++)
            if (r.out[o].kind == GP_OUT_NUM)
              off += (size_t)snprintf(t + off, cap - off, ",%s", r.out[o].name);
          t[off++] = '\n';
        }
        off += cli_num(t + off, cap - off, val);
        for (int o = 0; o < r.nout; o++)
          if (r.out[o].kind == GP_OUT_NUM) {
            t[off++] = ',';
            off += cli_num(t + off, cap - off, r.out[o].num);
          }
        t[off++] = '\n';
      }
      if (s)
        snprintf(msg, sizeof msg, "%s", gp_last_error());
      {
        if (!st && s) {
          st = s;
          snprintf(first_msg, sizeof first_msg, "%s", msg);
        } else if (!st && off && fwrite(t, 1, off, f) != off)
          st = gp_error(GP_EIO, "profile: cannot write %s", to_stdout ? "stdout" : out);
      }
    }
    gp_result_clear(&r);
    free(t);
  }
  if (st)
    gp_error(st, "%s", first_msg);
  if (st) {
    if (!to_stdout)
      cli_atomic_abort(&a);
    return cli_fail(st);
  }
  if (!to_stdout && (st = cli_atomic_commit(&a)))
    return cli_fail(st);
  return 0;
}
