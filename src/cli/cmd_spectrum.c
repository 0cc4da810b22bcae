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
    if (isnan(e->drift))
      cJSON_AddNullToObject(x, "drift");
    else
      cJSON_AddNumberToObject(x, "drift", e->drift);
    if (r->checked)
      cJSON_AddBoolToObject(x, "resolved", e->resolved);
    else
      cJSON_AddNullToObject(x, "resolved");
    cJSON_AddItemToArray(ev, x);
  }
  cJSON_AddNumberToObject(root, "neutral_modes", r->neutral_modes);
  cJSON_AddBoolToObject(root, "stable", r->stable);
  cJSON_AddBoolToObject(root, "oscillatory", r->oscillatory);
  cJSON_AddNumberToObject(root, "unresolved", r->unresolved);
  cJSON_AddStringToObject(root, "solver", gp_spectrum_solver_name(r->solver));
  if (r->solver == GP_SOLVER_EXACT) {
    cJSON_AddNullToObject(root, "basis");
    cJSON_AddNumberToObject(root, "roots_counted", r->roots_counted);
  } else {
    cJSON_AddNumberToObject(root, "basis", o->nbasis);
    cJSON_AddStringToObject(root, "basis_family", gp_spectrum_basis_name(o->basis));
    cJSON_AddNumberToObject(root, "dim", r->dim);
    cJSON_AddNumberToObject(root, "drift_tol", o->drift_tol);
    if (r->solver == GP_SOLVER_ARPACK) {
      cJSON_AddNumberToObject(root, "arpack_sigma", r->sigma);
      cJSON_AddNumberToObject(root, "arpack_nev", r->nev);
    }
  }
  cJSON_AddNumberToObject(root, "seconds", r->seconds);
  return cli_json_write(stdout, root, "spectrum");
}

static void print_table(const gp_spectrum_result *r, const gp_spectrum_opts *o) {
  printf("solver %s", gp_spectrum_solver_name(r->solver));
  if (r->solver != GP_SOLVER_EXACT)
    printf(", %s basis N = %d (pencil dimension %d)", gp_spectrum_basis_name(o->basis), o->nbasis, r->dim);
  printf(", %.3g s\n", r->seconds);
  printf("%4s  %-24s  %-24s  %-10s  %-10s  %s\n", "mode", "re", "im", "residual", "drift", "resolved");
  for (int j = 0; j < r->n; j++) {
    const gp_spectrum_eig *e = &r->eig[j];
    char re[40], im[40];
    cli_num(re, sizeof re, e->re);
    cli_num(im, sizeof im, e->im);
    printf("%4d  %-24s  %-24s  %-10.2e  %-10.2e  %s\n", j + 1, re, im, e->residual, e->drift,
           !r->checked   ? "unchecked"
           : e->resolved ? "yes"
                         : "NO (unresolved)");
  }
  printf("neutral_modes %d (translation%s), stable %s, oscillatory %s\n", r->neutral_modes,
         r->neutral_modes > 1 ? " and the density dilation" : "", r->stable ? "yes" : "no",
         r->oscillatory ? "yes" : "no");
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
            "growphase: note: %d of %d eigenvalues drift by more than %g between N = %d and 2N; they are "
            "flagged unresolved\n",
            r.unresolved, r.n, o.drift_tol, o.nbasis);
  if (json)
    st = print_json(&r, &o, &p);
  else
    print_table(&r, &o);
  return st ? cli_fail(st) : 0;
}
