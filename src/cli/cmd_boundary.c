/*
 * cmd_boundary.c - `growphase boundary [SCENE] [name=value ...] --vary NAME=FROM:TO:COUNT
 *                  --along NAME2[=FROM:TO] [--mesh N] [--xtol T] [--json]`
 *
 * The stability boundary of the uniform state as a curve: for each value of
 * NAME, the value of NAME2 at which the steady state first loses stability
 * going from FROM to TO along NAME2 (the defaults of range, mesh and xtol are
 * the library's, gp_bif_boundary_defaults: one set for the CLI and gp.boundary), with the
 * critical mode, omega and the first Lyapunov coefficient; codimension-2
 * points between grid points (gp_bifurcation.h: double_hopf,
 * hopf_meets_real, generalized_hopf).
 */
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cli.h"
#include "growphase/gp_grid.h"
#include "opts.h"
#include "growphase/gp_bifurcation.h"
#include "growphase/gp_status.h"

int cmd_boundary(int argc, char **argv) {
  gp_params p;
  gp_params_init(&p);
  gp_bif_boundary_defaults_t dflt;
  (void)gp_bif_boundary_defaults(&p, -1, &dflt); /* mesh and xtol */
  int json = 0, N = dflt.mesh, vid = -1, aid = -1, count = 0, have_range = 0;
  double afrom = 0, ato = 0, xtol = dflt.xtol;
  char def_mesh[16], def_xtol[24];
  snprintf(def_mesh, sizeof def_mesh, "%d", dflt.mesh);
  snprintf(def_xtol, sizeof def_xtol, "%g", dflt.xtol);
  char along_help[200];
  gp_bif_boundary_defaults_t kd;
  (void)gp_bif_boundary_defaults(&p, gp_param_lookup("kappa"), &kd);
  snprintf(along_help, sizeof along_help,
           "the parameter at which the uniform state first loses stability, and the range searched (without one: "
           "kappa scans %g .. %g, another parameter 100x .. 1/100x its value)",
           kd.from, kd.to);
  const char *along = NULL;
  cli_vary vary[1];
  cli_opt opts[] = {
      {.name = "vary",
       .kind = CLI_VARY,
       .dst = vary,
       .metavar = "NAME=FROM:TO:COUNT",
       .def = "required",
       .help = "the parameter along the curve and its grid",
       .lim = {.min_count = 1, .max_count = 10000, .distinct = 1}},
      {.name = "along",
       .kind = CLI_STRING,
       .dst = &along,
       .metavar = "NAME2[=FROM:TO]",
       .def = "required",
       .help = along_help},
      {.name = "mesh",
       .kind = CLI_INT,
       .dst = &N,
       .metavar = "N",
       .def = def_mesh,
       .help = "Chebyshev collocation points (resolve the critical mode: 64 near zeta = 3)",
       .lo = 8,
       .hi = GP_BIF_NMAX},
      {.name = "xtol",
       .kind = CLI_DOUBLE,
       .dst = &xtol,
       .metavar = "T",
       .def = def_xtol,
       .help = "tolerance of each point in NAME2 (relative, absolute below 1)",
       .lo = 1e-15,
       .hi = 1e-3},
      CLI_JSON_OPT(json),
  };
  cli_cmd c = {.name = "boundary",
               .summary = "The stability boundary of the uniform state as a curve: for each value of NAME, the NAME2 "
                          "at which it first loses stability, with the mode, frequency, Lyapunov coefficient and the "
                          "codimension-2 points on the way.",
               .positional = "SCENE",
               .pos_help = "a .ini path or a reference scene name: the starting parameters",
               .min_pos = 0,
               .max_pos = 1,
               .params = 1,
               .example = "growphase boundary zeta=2 --vary zeta=1.8:2:2 --along kappa",
               .opts = opts,
               .nopts = CLI_NOPTS(opts)};
  int rc = cli_parse_params(&c, argc, argv, &p);
  if (rc)
    return rc == CLI_EXIT_HELP ? 0 : rc;
  if (!cli_find(&c, "vary")->given || !along)
    return cli_usage_error("boundary: --vary NAME=FROM:TO:COUNT and --along NAME2 are required (growphase boundary "
                           "--help)");
  vid = vary[0].id;
  const gp_grid *vg = &vary[0].g;
  count = (int)vg->count;
  {
    const char *eq = strchr(along, '=');
    char name[64];
    size_t len = eq ? (size_t)(eq - along) : strlen(along);
    if (len == 0 || len >= sizeof name)
      return cli_usage_error("boundary: --along %s must be NAME2[=FROM:TO]", along);
    memcpy(name, along, len);
    name[len] = '\0';
    aid = gp_param_lookup(name);
    if (aid < 0)
      return cli_usage_error("boundary: --along: unknown parameter %s (known: %s)", name, gp_param_names());
    if (eq) {
      char *end;
      afrom = strtod(eq + 1, &end);
      if (*end != ':')
        return cli_usage_error("boundary: --along %s must be NAME2=FROM:TO", along);
      ato = strtod(end + 1, &end);
      if (*end || !isfinite(afrom) || !isfinite(ato) || !(afrom != ato))
        return cli_usage_error("boundary: --along %s must be NAME2=FROM:TO with FROM != TO", along);
      have_range = 1;
    }
  }
  if (!have_range) {
    if (gp_bif_boundary_defaults(&p, aid, &dflt))
      return cli_usage_error("%s", gp_last_error());
    afrom = dflt.from;
    ato = dflt.to;
  }
  double *vals = malloc((size_t)count * sizeof *vals);
  if (!vals)
    return cli_fail(gp_error(GP_ENOMEM, "boundary: no memory"));
  for (int i = 0; i < count; i++)
    vals[i] = gp_grid_point(vg, i);
  struct timespec t0, t1;
  clock_gettime(CLOCK_MONOTONIC, &t0);
  gp_bif_boundary_result r;
  int st = gp_bif_boundary(&p, N, vid, vals, count, aid, afrom, ato, xtol, &r);
  clock_gettime(CLOCK_MONOTONIC, &t1);
  free(vals);
  double secs = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
  if (st && r.n == 0)
    return cli_fail(st);
  const char *vn = gp_param_info_of(vid)->name, *an = gp_param_info_of(aid)->name;
  if (json) {
    cJSON *root = cJSON_CreateObject();
    cJSON_AddStringToObject(root, "command", "boundary");
    cJSON_AddStringToObject(root, "vary", vn);
    cJSON_AddStringToObject(root, "along", an);
    cJSON_AddNumberToObject(root, "along_from", afrom);
    cJSON_AddNumberToObject(root, "along_to", ato);
    cJSON_AddNumberToObject(root, "mesh", N);
    cJSON_AddNumberToObject(root, "xtol", xtol);
    cJSON *pts = cJSON_AddArrayToObject(root, "points");
    for (int i = 0; i < r.n; i++) {
      const gp_bif_boundary_point *q = &r.points[i];
      cJSON *x = cJSON_CreateObject();
      cJSON_AddNumberToObject(x, vn, q->value);
      cJSON_AddNumberToObject(x, an, q->along);
      cJSON_AddNumberToObject(x, "bracket", q->bracket);
      cJSON_AddNumberToObject(x, "mode_index", q->mode);
      cJSON_AddNumberToObject(x, "omega", q->omega);
      if (q->hopf) {
        cJSON_AddNumberToObject(x, "lyapunov", q->l1);
        cJSON_AddNumberToObject(x, "lyapunov_err", q->l1_err);
        if (q->N1 > 0) {
          cJSON *ms = cJSON_AddArrayToObject(x, "lyapunov_meshes");
          cJSON_AddItemToArray(ms, cJSON_CreateNumber(q->N1));
          cJSON_AddItemToArray(ms, cJSON_CreateNumber(q->N2));
          cJSON_AddNumberToObject(x, "lyapunov_mesh_difference", q->l1_mesh_diff);
        } else {
          cJSON_AddNullToObject(x, "lyapunov_meshes");
        }
        cJSON_AddNumberToObject(x, "lyapunov_on_mesh", q->l1_N);
      } else {
        cJSON_AddNullToObject(x, "lyapunov");
      }
      cJSON_AddStringToObject(x, "criticality", gp_bif_boundary_point_word(q));
      cJSON_AddItemToArray(pts, x);
    }
    cJSON *evs = cJSON_AddArrayToObject(root, "events");
    for (int i = 0; i < r.nevents; i++) {
      const gp_bif_boundary_event *e = &r.ev[i];
      cJSON *x = cJSON_CreateObject();
      cJSON_AddStringToObject(x, "type", e->type);
      cJSON_AddStringToObject(x, "what", gp_bif_boundary_event_what(e->type));
      cJSON_AddNumberToObject(x, vn, e->value);
      cJSON_AddNumberToObject(x, an, e->along);
      cJSON_AddNumberToObject(x, "mode_before", e->mode_a);
      cJSON_AddNumberToObject(x, "mode_after", e->mode_b);
      cJSON_AddNumberToObject(x, "bracket", e->bracket);
      cJSON_AddItemToArray(evs, x);
    }
    if (st)
      cJSON_AddStringToObject(root, "stopped", gp_last_error());
    cJSON_AddNumberToObject(root, "seconds", secs);
    cli_json_add_inputs(root, &p);
    (void)cli_json_write(stdout, root, "boundary");
  } else {
    printf("%-14s %-22s %-5s %-18s %-18s %s\n", vn, an, "mode", "omega", "l1", "criticality");
    for (int i = 0; i < r.n; i++) {
      const gp_bif_boundary_point *q = &r.points[i];
      char b[40];
      cli_num(b, sizeof b, q->along);
      printf("%-14.10g %-22s %-5d %-18.12g %-18.10g %s\n", q->value, b, q->mode, q->omega, q->hopf ? q->l1 : NAN,
             gp_bif_boundary_point_word(q));
    }
    printf("\nevents (%d):\n", r.nevents);
    for (int i = 0; i < r.nevents; i++) {
      const gp_bif_boundary_event *e = &r.ev[i];
      printf("  %s = %.12g, %s = %.12g: %s (modes %d -> %d; located to %.1e in %s)\n", vn, e->value, an, e->along,
             gp_bif_boundary_event_what(e->type), e->mode_a, e->mode_b, e->bracket, vn);
    }
    if (st)
      printf("stopped early: %s\n", gp_last_error());
    printf("mesh N = %d, %.2f s\n", N, secs);
  }
  gp_bif_boundary_free(&r);
  return st ? cli_fail(st) : 0;
}
