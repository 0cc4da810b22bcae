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
  const char *crit = m.nparts == 1 ? "the tissue" : sum.critical == 0 ? "left part" : sum.critical == 1 ? "right part" : "both parts";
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
    char *txt = cJSON_Print(root);
    cJSON_Delete(root);
    if (txt)
      printf("%s\n", txt);
    free(txt);
  } else {
    printf("threshold scaling of %s (%s basis N = %d): mu_1 ~ -%.15g eps^3; crossover eps_c = %.6g\n", crit,
           gp_spectrum_basis_name(o.basis), o.nbasis, sum.coefficient, sum.eps_c);
    printf("%-10s %-23s %-23s %-23s %-23s %-23s %-12s %-12s %-12s %-12s %-9s %-9s %-9s\n", "eps", "exact", "dense",
           "dense_direct", "arpack", "asymptote", "p_exact", "err_dense", "err_direct", "err_arpack", "est_dense",
           "est_direct", "est_arpack");
    for (int i = 0; i < count; i++) {
      const gp_scaling_point *q = &pts[i];
      char b[6][40];
      fmt(b[0], 40, q->mu[GP_SCALING_EXACT]);
      fmt(b[1], 40, q->mu[GP_SCALING_DENSE]);
      fmt(b[2], 40, q->mu[GP_SCALING_DENSE_DIRECT]);
      fmt(b[3], 40, q->mu[GP_SCALING_ARPACK]);
      fmt(b[4], 40, q->asymptote);
      printf("%-10.3e %-23s %-23s %-23s %-23s %-23s %-12.9f %-12.2e %-12.2e %-12.2e %-9.1e %-9.1e %-9.1e\n", q->eps, b[0],
             b[1], b[2], b[3], b[4], q->exponent[GP_SCALING_EXACT], q->err[GP_SCALING_DENSE],
             q->err[GP_SCALING_DENSE_DIRECT], q->err[GP_SCALING_ARPACK], q->est[GP_SCALING_DENSE],
             q->est[GP_SCALING_DENSE_DIRECT], q->est[GP_SCALING_ARPACK]);
    }
    printf("\naccuracy limits (claimed: the estimate says accurate down to this eps; lost: the error against the "
           "exact rate first exceeds the tolerance here):\n");
    for (int k = 0; k < GP_SCALING_NSOLVERS; k++)
      printf("  %-13s 1e-8: claimed down to %-10.3g lost at %-10.3g   1e-3: claimed down to %-10.3g lost at %.3g\n",
             gp_scaling_solver_name((gp_scaling_solver)k), sum.claimed[k][0], sum.lost[k][0], sum.claimed[k][1],
             sum.lost[k][1]);
    printf("exponent of the exact rate at the smallest eps: %.12f; naive 1 - s/E (s rounded) at eps = %.3g: rel err "
           "%.2e\n",
           pts[count - 1].exponent[GP_SCALING_EXACT], pts[count - 1].eps, pts[count - 1].naive_err);
  }
  free(eps), free(pts);
  return 0;
}
