/* cmd_spectrum.c - `growphase spectrum`: growth rates of the linearisation about the steady state. */
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"
#include "opts.h"

static int print_json(const gp_spectrum_result *r, const gp_spectrum_opts *o, const gp_params *p, const char *suggest) {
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
    cJSON_AddNumberToObject(x, "drift", e->drift);
    cJSON_AddNumberToObject(x, "err", e->err);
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
  if (r->stable < 0)
    cJSON_AddNullToObject(root, "stable");
  else
    cJSON_AddBoolToObject(root, "stable", r->stable);
  cJSON_AddBoolToObject(root, "oscillatory", r->oscillatory);
  cJSON_AddNumberToObject(root, "unresolved", r->unresolved);
  cJSON_AddStringToObject(root, "solver", gp_spectrum_solver_name(r->solver));
  cJSON_AddStringToObject(root, "method", gp_spectrum_method_name(r->method));
  cJSON_AddNumberToObject(root, "tol", r->tol);
  cJSON_AddStringToObject(root, "tried", r->tried);
  if (r->unresolved && suggest[0]) /* the command that may certify them (the CLI's; the package has the basis) */
    cJSON_AddStringToObject(root, "suggested_command", suggest);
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
  return cli_json_write(stdout, root, "spectrum");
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
         r->neutral_modes > 1 ? " and the density dilation" : "",
         r->stable < 0 ? "cannot tell"
         : r->stable   ? "yes"
                       : "no",
         r->oscillatory ? "yes" : "no");
  if (r->unresolved)
    printf("tried: %s\n", r->tried);
}

static const char *const solver_words[] = {"auto", "dense", "arpack", "exact", NULL};
static const char *const family_words[] = {"cosine", "poly", NULL};

int cmd_spectrum(int argc, char **argv) {
  gp_spectrum_opts o;
  gp_spectrum_opts_defaults(&o);
  int json = 0, solver = (int)o.solver, family = (int)o.basis, nocheck = 0, eigf = 0;
  gp_params p;
  gp_params_init(&p);
  cli_opt opts[] = {
      {.name = "modes",
       .kind = CLI_INT,
       .dst = &o.nmodes,
       .metavar = "K",
       .def = "6",
       .help = "the least-stable eigenvalues reported",
       .lo = 1,
       .hi = GP_SPECTRUM_MODES_MAX},
      {.name = "solver",
       .kind = CLI_ENUM,
       .dst = &solver,
       .words = solver_words,
       .def = "auto",
       .help = "the eigenvalue solver (exact: closed forms and dispersion relations)"},
      {.name = "basis",
       .kind = CLI_INT,
       .dst = &o.nbasis,
       .metavar = "N",
       .def = "auto: the least costly method that certifies --tol (exact relation, else poly N = 24, 48, ...)",
       .help = "Galerkin basis size N, forced (no exact solver, no escalation); reported values are mu(2N)",
       .lo = 2,
       .hi = GP_SPECTRUM_NBASIS_MAX,
       .cond = {{"solver", 0x7u}},
       .why = "the exact solver has no basis"},
      {.name = "family",
       .kind = CLI_ENUM,
       .dst = &family,
       .words = family_words,
       .def = "auto (poly where no exact relation exists)",
       .help = "Galerkin basis family, forced (no exact solver); cosine is the design's baseline",
       .cond = {{"solver", 0x7u}},
       .why = "the exact solver has no basis"},
      {.name = "drift-tol",
       .kind = CLI_DOUBLE,
       .dst = &o.drift_tol,
       .metavar = "TOL",
       .def = "0 (--tol decides)",
       .help = "a forced Galerkin eigenvalue is resolved when it moves by at most this (relative) between N and 2N",
       .lo = 0,
       .lo_open = 1,
       .hi = INFINITY,
       .cond = {{"solver", 0x7u}},
       .why = "the exact solver has no basis to double"},
      {.name = "no-check",
       .kind = CLI_FLAG,
       .dst = &nocheck,
       .ival = 1,
       .def = "off (solve again at 2N)",
       .help = "skip the solve at 2N (the eigenvalues are then unchecked)",
       .cond = {{"solver", 0x7u}},
       .why = "the exact solver has no basis to double"},
      {.name = "tol",
       .kind = CLI_DOUBLE,
       .dst = &o.tol,
       .metavar = "TOL",
       .def = "1e-10",
       .help = "target relative accuracy of every requested eigenvalue (each reports an error bound, err)",
       .lo = 0,
       .lo_open = 1,
       .hi = 1,
       .hi_open = 1},
      {.name = "eigenfunctions",
       .kind = CLI_FLAG,
       .dst = &eigf,
       .ival = 1,
       .def = "off",
       .help = "also return each eigenfunction (delta u, delta rho on a grid of X)"},
      CLI_JSON_OPT(json),
  };
  cli_cmd c = {.name = "spectrum",
               .summary = "Growth rates of the linearisation about the steady state: the K least-stable eigenvalues, "
                          "each with an error bound, certified to --tol by the least costly method.",
               .params = 1,
               .example = "growphase spectrum zeta=2 kappa=0.1 --modes 4",
               .opts = opts,
               .nopts = CLI_NOPTS(opts)};
  int rc = cli_parse_params(&c, argc, argv, &p);
  if (rc)
    return rc == CLI_EXIT_HELP ? 0 : rc;
  o.solver = (gp_spectrum_solver)solver;
  o.basis = (gp_spectrum_basis)family;
  if (nocheck)
    o.check = 0;
  o.eigenfunctions = eigf;
  o.fixed_basis = cli_find(&c, "basis")->given > 0;
  o.fixed_family = cli_find(&c, "family")->given > 0;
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
  /* what may certify the unresolved ones: this command with the suggested basis (library: suggest_nbasis) */
  char suggest[1024] = "";
  if (r.unresolved && r.suggest_nbasis > 0) {
    size_t len = (size_t)snprintf(suggest, sizeof suggest, "growphase spectrum");
    for (int i = 1; i < argc && len < sizeof suggest; i++) {
      const char *a = argv[i];
      if (!strcmp(a, "--basis") || !strcmp(a, "--family") || !strcmp(a, "--solver")) {
        i++;
        continue;
      }
      if (!strncmp(a, "--basis=", 8) || !strncmp(a, "--family=", 9) || !strncmp(a, "--solver=", 9))
        continue;
      len += (size_t)snprintf(suggest + len, sizeof suggest - len, " %s", a);
    }
    if (len < sizeof suggest)
      snprintf(suggest + len, sizeof suggest - len, " --family poly --basis %d", r.suggest_nbasis);
    fprintf(stderr,
            "growphase: note: a larger poly basis may certify the unresolved ones (check pencil of dimension %d): "
            "%s\n",
            r.suggest_dim, suggest);
  } else if (r.unresolved && r.suggest_why[0])
    fprintf(stderr, "growphase: note: %s\n", r.suggest_why);
  if (json)
    st = print_json(&r, &o, &p, suggest);
  else
    print_table(&r, &o);
  gp_spectrum_result_free(&r);
  return st ? cli_fail(st) : 0;
}
