/*
 * cmd_scaling.c - `growphase scaling [name=value ...] --eps FROM:TO:COUNT
 *                 [--solver dense|arpack|exact|all] [--basis N] [--family cosine|poly] [--no-check] [--json]`
 *
 * The slowest rate mu_1 for eps = 1 - s/E_c log-spaced from FROM down to TO
 * (imposed stress, one or two parts; sigma_b is replaced at each eps), by
 * each solver, beside the exact rate, the eps^3 asymptote and the local
 * exponent d ln|mu_1|/d ln eps; then each solver's accuracy limit.
 */
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"
#include "opts.h"

#define SCALING_MAX_POINTS 10000

static void add_num(cJSON *o, const char *k, double v) {
  if (isfinite(v))
    cJSON_AddNumberToObject(o, k, v);
  else
    cJSON_AddNullToObject(o, k);
}

/* v in `form`, or "-" when it is missing (NAN) */
static void short_num(char *b, size_t n, double v, const char *form) {
  if (isnan(v))
    snprintf(b, n, "-");
  else
    snprintf(b, n, form, v);
}

static void fmt(char *b, size_t n, double v) {
  if (isnan(v))
    snprintf(b, n, "-");
  else
    snprintf(b, n, "%.15e", v);
}

/* The table in at most 100 columns: the exact rate, then one block per solver that ran, then the limits. */
static void print_narrow(const gp_scaling_point *pts, int count, const gp_scaling_summary *sum, const char *crit,
                         const gp_scaling_opts *o) {
  printf("threshold scaling of %s (%s basis N = %d):\n  mu_1 ~ -%.15g eps^3; crossover eps_c = %.6g\n", crit,
         gp_spectrum_basis_name(o->basis), o->nbasis, sum->coefficient, sum->eps_c);
  int ran[GP_SCALING_NSOLVERS];
  for (int k = 0; k < GP_SCALING_NSOLVERS; k++) {
    ran[k] = 0;
    for (int i = 0; i < count; i++)
      ran[k] |= !isnan(pts[i].mu[k]);
  }
  char b[40], b2[40];
  printf("\nexact rate:\n%-10s %-23s %-23s %s\n", "eps", "exact", "asymptote", "p_exact");
  for (int i = 0; i < count; i++) {
    fmt(b, sizeof b, pts[i].mu[GP_SCALING_EXACT]);
    fmt(b2, sizeof b2, pts[i].asymptote);
    printf("%-10.3e %-23s %-23s %.9f\n", pts[i].eps, b, b2, pts[i].exponent[GP_SCALING_EXACT]);
  }
  for (int k = 0; k < GP_SCALING_NSOLVERS; k++) {
    if (!ran[k] || k == GP_SCALING_EXACT)
      continue;
    const char *nm = gp_scaling_solver_name((gp_scaling_solver)k);
    printf("\n%s:\n%-10s %-23s %-12s %-12s %s\n", nm, "eps", "mu1", "rel err", "est rel err", "exponent");
    for (int i = 0; i < count; i++) {
      char e1[16], e2[16], p[24];
      fmt(b, sizeof b, pts[i].mu[k]);
      short_num(e1, sizeof e1, pts[i].err[k], "%.2e");
      short_num(e2, sizeof e2, pts[i].est[k], "%.1e");
      short_num(p, sizeof p, pts[i].exponent[k], "%.9f");
      printf("%-10.3e %-23s %-12s %-12s %s\n", pts[i].eps, b, e1, e2, p);
    }
  }
  int any = 0;
  for (int k = 0; k < GP_SCALING_NSOLVERS; k++)
    any |= ran[k] && k != GP_SCALING_EXACT;
  if (any) {
    printf("\naccuracy limits (claimed: the estimate says the rate is accurate to the tolerance down to this\n"
           "eps; lost: its error against the exact rate first exceeds the tolerance here):\n");
    printf("  %-13s %-16s %-17s %-16s %s\n", "solver", "claimed (1e-8)", "lost (1e-8)", "claimed (1e-3)",
           "lost (1e-3)");
    for (int k = 0; k < GP_SCALING_NSOLVERS; k++) {
      if (!ran[k] || k == GP_SCALING_EXACT)
        continue;
      char c[2][24], l[2][40];
      for (int t = 0; t < 2; t++) {
        short_num(c[t], sizeof c[t], sum->claimed[k][t], "%.3g");
        if (isnan(sum->lost[k][t]))
          snprintf(l[t], sizeof l[t], "not in the range");
        else
          snprintf(l[t], sizeof l[t], "%.3g", sum->lost[k][t]);
      }
      printf("  %-13s %-16s %-17s %-16s %s\n", gp_scaling_solver_name((gp_scaling_solver)k), c[0], l[0], c[1], l[1]);
    }
  }
  const gp_scaling_point *last = &pts[count - 1];
  printf("\nexponent of the exact rate at the smallest eps: %.12f\n", last->exponent[GP_SCALING_EXACT]);
  if (isnan(last->naive_err))
    printf("naive 1 - s/E (s rounded) at eps = %.3g: not computed (it uses the dense solver)\n", last->eps);
  else
    printf("naive 1 - s/E (s rounded) at eps = %.3g: rel err %.2e\n", last->eps, last->naive_err);
}

static const char *const solver_words[] = {"dense", "arpack", "exact", "all", NULL};
static const char *const family_words[] = {"cosine", "poly", NULL};

int cmd_scaling(int argc, char **argv) {
  gp_scaling_opts o;
  gp_scaling_opts_defaults(&o);
  gp_grid grid = {.from = 0.5, .to = 1e-8, .count = 31, .log = 1};
  int json = 0, wide = 0, solver = 3, family = (int)o.basis, nocheck = 0;
  gp_params p;
  gp_params_init(&p);
  cli_opt opts[] = {
      {.name = "eps",
       .kind = CLI_GRID,
       .dst = &grid,
       .metavar = "FROM:TO:COUNT[:log]",
       .def = "0.5:1e-8:31",
       .help = "the grid of eps = 1 - s/E_c, 1 >= FROM > TO > 0 (log-spaced)",
       .lim = {.min_count = 2, .max_count = SCALING_MAX_POINTS, .default_log = 1, .distinct = 1, .log_only = 1}},
      {.name = "solver",
       .kind = CLI_ENUM,
       .dst = &solver,
       .words = solver_words,
       .def = "all",
       .help = "the solvers compared with the exact rate (exact: the exact rate alone)"},
      {.name = "basis",
       .kind = CLI_INT,
       .dst = &o.nbasis,
       .metavar = "N",
       .def = "64",
       .help = "basis size",
       .lo = 3,
       .hi = GP_SPECTRUM_NBASIS_MAX / 2,
       .cond = {{"solver", 0xBu}},
       .why = "the exact rate has no basis"},
      {.name = "family",
       .kind = CLI_ENUM,
       .dst = &family,
       .words = family_words,
       .def = "cosine",
       .help = "basis family",
       .cond = {{"solver", 0xBu}},
       .why = "the exact rate has no basis"},
      {.name = "no-check",
       .kind = CLI_FLAG,
       .dst = &nocheck,
       .ival = 1,
       .def = "off (the drift against 2N enters the error estimate)",
       .help = "leave the 2N drift out of the error estimate",
       .cond = {{"solver", 0xBu}},
       .why = "the exact rate has no drift"},
      {.name = "wide",
       .kind = CLI_FLAG,
       .dst = &wide,
       .ival = 1,
       .def = "off (at most 100 columns)",
       .help = "one row per eps with every solver's columns"},
      CLI_JSON_OPT(json),
  };
  cli_cmd c = {.name = "scaling",
               .summary = "The slowest rate mu_1 near the threshold, by every solver, beside the exact rate, the eps^3 "
                          "asymptote and the local exponent; then each solver's accuracy limit (imposed stress).",
               .params = 1,
               .example = "growphase scaling --eps 0.5:1e-8:8 --solver dense",
               .opts = opts,
               .nopts = CLI_NOPTS(opts)};
  int rc = cli_parse_params(&c, argc, argv, &p);
  if (rc)
    return rc == CLI_EXIT_HELP ? 0 : rc;
  if (!(grid.from > 0 && grid.from <= 1 && grid.to > 0 && grid.to < grid.from))
    return cli_usage_error("scaling: --eps %.17g:%.17g:%ld must have 1 >= FROM > TO > 0", grid.from, grid.to,
                           grid.count);
  o.basis = (gp_spectrum_basis)family;
  if (nocheck)
    o.check = 0;
  static const unsigned solver_bits[] = {(1u << GP_SCALING_DENSE) | (1u << GP_SCALING_DENSE_DIRECT),
                                         1u << GP_SCALING_ARPACK, 0, (1u << GP_SCALING_NSOLVERS) - 1};
  o.solvers = solver_bits[solver];
  int count = (int)grid.count;
  if (p.given[GP_P_ZETA])
    return cli_fail(gp_error(GP_EINVAL, "scaling: the threshold scaling is for the imposed-stress model; zeta "
                                        "(active model) is not supported: give the materials (E, eta, gamma, L0 "
                                        "or the part parameters)"));
  if (!p.given[GP_P_SIGMA_B])
    gp_params_set_value(&p, GP_P_SIGMA_B, 0.0); /* replaced at each eps */
  gp_model m;
  int st = gp_model_from_params(&p, &m, 1, 0);
  if (st)
    return cli_fail(st);
  double *eps = malloc((size_t)count * sizeof *eps);
  gp_scaling_point *pts = malloc((size_t)count * sizeof *pts);
  if (!eps || !pts) {
    free(eps), free(pts);
    return cli_fail(gp_error(GP_ENOMEM, "scaling: no memory for %d points", count));
  }
  for (int i = 0; i < count; i++)
    eps[i] = gp_grid_point(&grid, i); /* the formula of gp_grid.h, as sweep, track, profile */
  gp_scaling_summary sum;
  st = gp_spectrum_scaling(&m, eps, count, &o, pts, &sum);
  if (st) {
    free(eps), free(pts);
    return cli_fail(st);
  }
  const char *crit = m.nparts == 1       ? "the tissue"
                     : sum.critical == 0 ? "left part"
                     : sum.critical == 1 ? "right part"
                                         : "both parts";
  if (json) {
    cJSON *root = cJSON_CreateObject();
    cJSON_AddStringToObject(root, "command", "scaling");
    cJSON_AddNumberToObject(root, "parts", m.nparts);
    cJSON_AddStringToObject(root, "critical", crit);
    cJSON_AddNumberToObject(root, "coefficient", sum.coefficient);
    cJSON_AddNumberToObject(root, "eps_c", sum.eps_c);
    cJSON_AddNumberToObject(root, "basis", o.nbasis);
    cJSON_AddStringToObject(root, "basis_family", gp_spectrum_basis_name(o.basis));
    cJSON *rows = cJSON_AddArrayToObject(root, "points");
    for (int i = 0; i < count; i++) {
      cJSON *r = cJSON_CreateObject();
      char ev[40]; /* round-trip digits: cJSON's own 15 may be an ulp off, and the grid must read back exactly */
      cli_num(ev, sizeof ev, pts[i].eps);
      cJSON_AddRawToObject(r, "eps", ev);
      add_num(r, "asymptote", pts[i].asymptote);
      add_num(r, "exponent_analytic", pts[i].exponent_analytic);
      add_num(r, "naive_rel_err", pts[i].naive_err);
      for (int k = 0; k < GP_SCALING_NSOLVERS; k++) {
        cJSON *s = cJSON_AddObjectToObject(r, gp_scaling_solver_name((gp_scaling_solver)k));
        add_num(s, "mu1", pts[i].mu[k]);
        add_num(s, "est_rel_err", pts[i].est[k]);
        add_num(s, "rel_err", pts[i].err[k]);
        add_num(s, "exponent", pts[i].exponent[k]);
      }
      cJSON_AddItemToArray(rows, r);
    }
    cJSON *lim = cJSON_AddObjectToObject(root, "limits");
    for (int k = 0; k < GP_SCALING_NSOLVERS; k++) {
      cJSON *s = cJSON_AddObjectToObject(lim, gp_scaling_solver_name((gp_scaling_solver)k));
      add_num(s, "claimed_1e-8_down_to", sum.claimed[k][0]);
      add_num(s, "lost_1e-8_at", sum.lost[k][0]);
      add_num(s, "claimed_1e-3_down_to", sum.claimed[k][1]);
      add_num(s, "lost_1e-3_at", sum.lost[k][1]);
    }
    int jst = cli_json_write(stdout, root, "scaling");
    if (jst)
      return cli_fail(jst);
  } else if (!wide) {
    print_narrow(pts, count, &sum, crit, &o);
  } else {
    printf("threshold scaling of %s (%s basis N = %d): mu_1 ~ -%.15g eps^3; crossover eps_c = %.6g\n", crit,
           gp_spectrum_basis_name(o.basis), o.nbasis, sum.coefficient, sum.eps_c);
    /* the columns of the solvers that ran (--solver picks them); "-" where a value is missing */
    int ran[GP_SCALING_NSOLVERS];
    for (int k = 0; k < GP_SCALING_NSOLVERS; k++) {
      ran[k] = 0;
      for (int i = 0; i < count; i++)
        ran[k] |= !isnan(pts[i].mu[k]);
    }
    printf("%-10s", "eps");
    for (int k = 0; k < GP_SCALING_NSOLVERS; k++)
      if (ran[k])
        printf(" %-23s", gp_scaling_solver_name((gp_scaling_solver)k));
    printf(" %-23s %-12s", "asymptote", "p_exact");
    for (int k = 0; k < GP_SCALING_NSOLVERS; k++)
      if (ran[k] && k != GP_SCALING_EXACT)
        printf(" err_%-12s est_%-12s", gp_scaling_solver_name((gp_scaling_solver)k),
               gp_scaling_solver_name((gp_scaling_solver)k));
    printf("\n");
    for (int i = 0; i < count; i++) {
      const gp_scaling_point *q = &pts[i];
      char b[40];
      printf("%-10.3e", q->eps);
      for (int k = 0; k < GP_SCALING_NSOLVERS; k++)
        if (ran[k]) {
          fmt(b, sizeof b, q->mu[k]);
          printf(" %-23s", b);
        }
      fmt(b, sizeof b, q->asymptote);
      printf(" %-23s %-12.9f", b, q->exponent[GP_SCALING_EXACT]);
      for (int k = 0; k < GP_SCALING_NSOLVERS; k++)
        if (ran[k] && k != GP_SCALING_EXACT) {
          char e1[16], e2[16];
          short_num(e1, sizeof e1, q->err[k], "%.2e");
          short_num(e2, sizeof e2, q->est[k], "%.1e");
          printf(" %-16s %-16s", e1, e2);
        }
      printf("\n");
    }
    printf("\naccuracy limits (claimed: the estimate says accurate down to this eps; lost: the error against the "
           "exact rate first exceeds the tolerance here):\n");
    for (int k = 0; k < GP_SCALING_NSOLVERS; k++) {
      if (!ran[k] || k == GP_SCALING_EXACT)
        continue;
      char c0[24], l0[40], c1[24], l1[40];
      short_num(c0, sizeof c0, sum.claimed[k][0], "%.3g");
      short_num(c1, sizeof c1, sum.claimed[k][1], "%.3g");
      if (isnan(sum.lost[k][0]))
        snprintf(l0, sizeof l0, "not in the range");
      else
        snprintf(l0, sizeof l0, "%.3g", sum.lost[k][0]);
      if (isnan(sum.lost[k][1]))
        snprintf(l1, sizeof l1, "not in the range");
      else
        snprintf(l1, sizeof l1, "%.3g", sum.lost[k][1]);
      printf("  %-13s 1e-8: claimed down to %-10s lost at %-17s 1e-3: claimed down to %-10s lost at %s\n",
             gp_scaling_solver_name((gp_scaling_solver)k), c0, l0, c1, l1);
    }
    char naive[24];
    short_num(naive, sizeof naive, pts[count - 1].naive_err, "%.2e");
    printf("exponent of the exact rate at the smallest eps: %.12f; naive 1 - s/E (s rounded) at eps = %.3g: rel err "
           "%s\n",
           pts[count - 1].exponent[GP_SCALING_EXACT], pts[count - 1].eps, naive);
  }
  free(eps), free(pts);
  return 0;
}
