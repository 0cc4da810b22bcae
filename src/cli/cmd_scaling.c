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

#define SCALING_MAX_POINTS 10000

static int parse_grid(const char *s, double *from, double *to, int *count) {
  char *end;
  *from = strtod(s, &end);
  if (*end != ':')
    return -1;
  *to = strtod(end + 1, &end);
  if (*end != ':')
    return -1;
  long c = strtol(end + 1, &end, 10);
  if (*end || c < 2 || c > SCALING_MAX_POINTS)
    return -1;
  *count = (int)c;
  return (*from > 0 && *from <= 1 && *to > 0 && *to < *from) ? 0 : -1;
}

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

int cmd_scaling(int argc, char **argv) {
  gp_scaling_opts o;
  gp_scaling_opts_defaults(&o);
  double from = 0.5, to = 1e-8;
  int count = 31, json = 0;
  gp_params p;
  gp_params_init(&p);
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    if (!strcmp(a, "--json"))
      json = 1;
    else if (!strcmp(a, "--no-check"))
      o.check = 0;
    else if (!strcmp(a, "--eps") && i + 1 < argc) {
      if (parse_grid(argv[++i], &from, &to, &count))
        return cli_usage_error("scaling: --eps %s must be FROM:TO:COUNT with 1 >= FROM > TO > 0 and COUNT an "
                               "integer from 2 to %d",
                               argv[i], SCALING_MAX_POINTS);
    } else if (!strcmp(a, "--basis") && i + 1 < argc) {
      char *end;
      long v = strtol(argv[++i], &end, 10);
      if (*end || v < 3 || v > GP_SPECTRUM_NBASIS_MAX / 2)
        return cli_usage_error("scaling: --basis %s must be an integer from 3 to %d", argv[i],
                               GP_SPECTRUM_NBASIS_MAX / 2);
      o.nbasis = (int)v;
    } else if (!strcmp(a, "--family") && i + 1 < argc) {
      const char *f = argv[++i];
      int b = gp_spectrum_basis_parse(f);
      if (b < 0)
        return cli_usage_error("scaling: --family %s must be cosine or poly", f);
      o.basis = (gp_spectrum_basis)b;
    } else if (!strcmp(a, "--solver") && i + 1 < argc) {
      const char *w = argv[++i];
      if (!strcmp(w, "all"))
        o.solvers = (1u << GP_SCALING_NSOLVERS) - 1;
      else if (!strcmp(w, "dense"))
        o.solvers = (1u << GP_SCALING_DENSE) | (1u << GP_SCALING_DENSE_DIRECT);
      else if (!strcmp(w, "arpack"))
        o.solvers = 1u << GP_SCALING_ARPACK;
      else if (!strcmp(w, "exact"))
        o.solvers = 0;
      else
        return cli_usage_error("scaling: --solver %s must be one of dense, arpack, exact, all", w);
    } else if (a[0] == '-' && a[1] == '-') {
      return cli_usage_error("scaling: unknown or incomplete option %s (options: --eps FROM:TO:COUNT, --solver "
                             "dense|arpack|exact|all, --basis N, --family cosine|poly, --no-check, --json)",
                             a);
    } else if (strchr(a, '=')) {
      int st = gp_params_assign(&p, a);
      if (st)
        return cli_fail(st);
    } else {
      return cli_usage_error("scaling: unexpected argument '%s' (give name=value parameters)", a);
    }
  }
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
    eps[i] = i == 0 ? from : i == count - 1 ? to : exp(log(from) + (log(to) - log(from)) * i / (count - 1));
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
      add_num(r, "eps", pts[i].eps);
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
    printf("exponent of the exact rate at the smallest eps: %.12f; naive 1 - s/E (s rounded) at eps = %.3g: rel err "
           "%.2e\n",
           pts[count - 1].exponent[GP_SCALING_EXACT], pts[count - 1].eps, pts[count - 1].naive_err);
  }
  free(eps), free(pts);
  return 0;
}
