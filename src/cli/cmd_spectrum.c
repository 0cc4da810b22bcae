/* cmd_spectrum.c - `growphase spectrum`: growth rates of the linearisation about the steady state. */
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"

static int parse_int(const char *opt, const char *s, long lo, long hi, int *out) {
  char *end;
  long v = strtol(s, &end, 10);
  if (!*s || *end || v < lo || v > hi)
    return cli_usage_error("spectrum: %s %s must be an integer from %ld to %ld", opt, s, lo, hi);
  *out = (int)v;
  return 0;
}

static void add_num_or_null(cJSON *x, const char *k, double v) {
  if (isfinite(v))
    cJSON_AddNumberToObject(x, k, v);
  else
    cJSON_AddNullToObject(x, k);
}

static int print_json(const gp_spectrum_result *r, const gp_spectrum_opts *o, const gp_params *p) {
  cJSON *root = cJSON_CreateObject();
  cJSON_AddStringToObject(root, "command", "spectrum");
  cli_json_add_inputs(root, p);
  cJSON *ev = cJSON_AddArrayToObject(root, "eigenvalues");
  for (int j = 0; j < r->n; j++) {
    const gp_spectrum_eig *e = &r->eig[j];
    cJSON *x = cJSON_CreateObject();
    cJSON_AddNumberToObject(x, "re", e->re);
    cJSON_AddNumberToObject(x, "im", e->im);
    cJSON_AddNumberToObject(x, "residual", e->residual);
    add_num_or_null(x, "drift", e->drift);
    add_num_or_null(x, "err", e->err);
    if (r->checked)
      cJSON_AddBoolToObject(x, "resolved", e->resolved);
    else
      cJSON_AddNullToObject(x, "resolved");
    if (e->mode > 0)
      cJSON_AddNumberToObject(x, "mode_index", e->mode);
    else
      cJSON_AddNullToObject(x, "mode_index");
    if (r->ef_u_re) {
      cJSON *f = cJSON_AddObjectToObject(x, "eigenfunction");
      size_t off = (size_t)j * GP_SPECTRUM_EF_POINTS;
      double X[GP_SPECTRUM_EF_POINTS];
      for (int i = 0; i < GP_SPECTRUM_EF_POINTS; i++)
        X[i] = i / (double)(GP_SPECTRUM_EF_POINTS - 1);
      cJSON_AddItemToObject(f, "X_over_L0", cJSON_CreateDoubleArray(X, GP_SPECTRUM_EF_POINTS));
      cJSON_AddItemToObject(f, "du_re", cJSON_CreateDoubleArray(r->ef_u_re + off, GP_SPECTRUM_EF_POINTS));
      cJSON_AddItemToObject(f, "du_im", cJSON_CreateDoubleArray(r->ef_u_im + off, GP_SPECTRUM_EF_POINTS));
      cJSON_AddItemToObject(f, "drho_re", cJSON_CreateDoubleArray(r->ef_r_re + off, GP_SPECTRUM_EF_POINTS));
      cJSON_AddItemToObject(f, "drho_im", cJSON_CreateDoubleArray(r->ef_r_im + off, GP_SPECTRUM_EF_POINTS));
      cJSON_AddStringToObject(f, "normalisation", "max |du| = 1, du real and positive there");
    }
    cJSON_AddItemToArray(ev, x);
  }
  cJSON_AddNumberToObject(root, "neutral_modes", r->neutral_modes);
  cJSON_AddBoolToObject(root, "stable", r->stable);
  cJSON_AddBoolToObject(root, "oscillatory", r->oscillatory);
  cJSON_AddNumberToObject(root, "unresolved", r->unresolved);
  cJSON_AddStringToObject(root, "solver", gp_spectrum_solver_name(r->solver));
  cJSON_AddStringToObject(root, "method", gp_spectrum_method_name(r->method));
  cJSON_AddNumberToObject(root, "tol", r->tol);
  cJSON_AddStringToObject(root, "tried", r->tried);
  if (r->method != GP_METHOD_GALERKIN) {
    cJSON_AddNullToObject(root, "basis");
    cJSON_AddNumberToObject(root, "roots_counted", r->roots_counted);
  } else {
    cJSON_AddNumberToObject(root, "basis", o->nbasis);
    cJSON_AddStringToObject(root, "basis_family", gp_spectrum_basis_name(r->family));
    cJSON_AddNumberToObject(root, "N", r->nbasis);
    cJSON_AddNumberToObject(root, "dim", r->dim);
    cJSON_AddNumberToObject(root, "drift_tol", o->drift_tol);
    if (r->solver == GP_SOLVER_ARPACK) {
      cJSON_AddNumberToObject(root, "arpack_sigma", r->sigma);
      cJSON_AddNumberToObject(root, "arpack_nev", r->nev);
      cJSON_AddNumberToObject(root, "arpack_nconv", r->arpack.nconv);
      cJSON_AddNumberToObject(root, "arpack_iters", r->arpack.iters);
    }
  }
  cJSON_AddNumberToObject(root, "seconds", r->seconds);
  char *s = cJSON_Print(root);
  cJSON_Delete(root);
  if (!s)
    return gp_error(GP_ENOMEM, "JSON output failed");
  printf("%s\n", s);
  free(s);
  return GP_OK;
}

static void print_table(const gp_spectrum_result *r, const gp_spectrum_opts *o) {
  (void)o;
  printf("method %s (solver %s", gp_spectrum_method_name(r->method), gp_spectrum_solver_name(r->solver));
  if (r->method == GP_METHOD_GALERKIN)
    printf(", %s basis N = %d, pencil dimension %d", gp_spectrum_basis_name(r->family), r->nbasis, r->dim);
  printf("), tol %.1e, %.3g s\n", r->tol, r->seconds);
  printf("%4s  %4s  %-24s  %-24s  %-10s  %-10s  %s\n", "rank", "n", "re", "im", "residual", "err", "resolved");
  for (int j = 0; j < r->n; j++) {
    const gp_spectrum_eig *e = &r->eig[j];
    char re[40], im[40];
    cli_num(re, sizeof re, e->re);
    cli_num(im, sizeof im, e->im);
    printf("%4d  %4d  %-24s  %-24s  %-10.2e  %-10.2e  %s\n", j + 1, e->mode, re, im, e->residual, e->err,
           !r->checked   ? "unchecked"
           : e->resolved ? "yes"
                         : "NO (unresolved)");
  }
  printf("neutral_modes %d (translation%s), stable %s, oscillatory %s\n", r->neutral_modes,
         r->neutral_modes > 1 ? " and the density dilation" : "", r->stable ? "yes" : "no",
         r->oscillatory ? "yes" : "no");
  if (r->unresolved)
    printf("tried: %s\n", r->tried);
}

int cmd_spectrum(int argc, char **argv) {
  gp_spectrum_opts o;
  gp_spectrum_opts_defaults(&o);
  int json = 0, rc;
  gp_params p;
  gp_params_init(&p);
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    if (strcmp(a, "--json") == 0)
      json = 1;
    else if (strcmp(a, "--no-check") == 0)
      o.check = 0;
    else if (strcmp(a, "--modes") == 0 && i + 1 < argc) {
      if ((rc = parse_int("--modes", argv[++i], 1, GP_SPECTRUM_MODES_MAX, &o.nmodes)))
        return rc;
    } else if (strcmp(a, "--basis") == 0 && i + 1 < argc) {
      if ((rc = parse_int("--basis", argv[++i], 2, GP_SPECTRUM_NBASIS_MAX, &o.nbasis)))
        return rc;
      o.fixed_basis = 1;
    } else if (strcmp(a, "--tol") == 0 && i + 1 < argc) {
      char *end;
      o.tol = strtod(argv[++i], &end);
      if (*end || !(o.tol > 0 && o.tol < 1))
        return cli_usage_error("spectrum: --tol %s must be a number in (0, 1)", argv[i]);
    } else if (strcmp(a, "--eigenfunctions") == 0) {
      o.eigenfunctions = 1;
    } else if (strcmp(a, "--solver") == 0 && i + 1 < argc) {
      int s = gp_spectrum_solver_parse(argv[++i]);
      if (s < 0)
        return cli_usage_error("spectrum: --solver %s must be one of dense, arpack, exact, auto", argv[i]);
      o.solver = (gp_spectrum_solver)s;
    } else if (strcmp(a, "--family") == 0 && i + 1 < argc) {
      const char *f = argv[++i];
      int b = gp_spectrum_basis_parse(f);
      if (b < 0)
        return cli_usage_error("spectrum: --family %s must be cosine or poly", f);
      o.basis = (gp_spectrum_basis)b;
      o.fixed_family = 1;
    } else if (strcmp(a, "--drift-tol") == 0 && i + 1 < argc) {
      char *end;
      o.drift_tol = strtod(argv[++i], &end);
      if (*end || !(o.drift_tol > 0))
        return cli_usage_error("spectrum: --drift-tol %s must be a number > 0", argv[i]);
    } else if (a[0] == '-' && a[1] == '-') {
      return cli_usage_error("spectrum: unknown or incomplete option %s (options: --modes K, --basis N, --solver "
                             "dense|arpack|exact|auto, --family cosine|poly, --drift-tol TOL, --no-check, --json)",
                             a);
    } else if (strchr(a, '=')) {
      const char *eq = strchr(a, '=');
      char name[64];
      size_t len = (size_t)(eq - a);
      if (len > 0 && len < sizeof name) {
        memcpy(name, a, len);
        name[len] = '\0';
        int id = gp_param_lookup(name);
        if (id >= 0 && p.given[id])
          return cli_fail(gp_error(GP_EINVAL, "parameter %s is given twice", name));
      }
      int st = gp_params_assign(&p, a);
      if (st)
        return cli_fail(st);
    } else {
      return cli_usage_error("spectrum: unexpected argument '%s' (scene files are not supported yet; give "
                             "name=value parameters)",
                             a);
    }
  }
  gp_model m;
  int st = gp_model_from_params(&p, &m, 1, 0);
  if (st)
    return cli_fail(st);
  if (m.drive == GP_DRIVE_ACTIVE) {
    (void)gp_par(&p, GP_P_KAPPA);
    (void)gp_par(&p, GP_P_D);
    (void)gp_par(&p, GP_P_RHO_BC);
  }
  if (o.nbasis < o.nmodes + 1)
    return cli_usage_error("spectrum: --basis N = %d must exceed --modes K = %d", o.nbasis, o.nmodes);
  gp_spectrum_result r;
  st = gp_spectrum_compute(&m, &o, &r);
  if (st)
    return cli_fail(st);
  for (int i = 0; i < GP_NPARAMS; i++)
    if (p.given[i] && !p.used[i])
      fprintf(stderr, "growphase: note: parameter %s was given but spectrum does not use it\n",
              gp_param_info_of(i)->name);
  if (r.unresolved)
    fprintf(stderr,
            "growphase: note: %d of %d eigenvalues are not certified to tol = %g; they are flagged unresolved "
            "(tried: %s)%s\n",
            r.unresolved, r.n, r.tol, r.tried,
            o.solver != GP_SOLVER_AUTO || o.fixed_basis || o.fixed_family
                ? "; a method was forced: without --solver/--family/--basis, spectrum uses the exact relation "
                  "where one exists, else the poly family raised until it certifies"
                : "");
  if (json)
    st = print_json(&r, &o, &p);
  else
    print_table(&r, &o);
  gp_spectrum_result_free(&r);
  return st ? cli_fail(st) : 0;
}
