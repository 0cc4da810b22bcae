/*
 * cmd_validate.c - `growphase validate SCENE --trajectory FILE.csv [name=value ...] [--json]`
 *
 * Checks someone else's solver against what growphase predicts for a scene.
 * The trajectory is a CSV with a header naming at least `t` and `L` (and
 * `L_l`, `L_r` for two parts; `dLdt` is optional, else finite differences).
 * The claims, their tolerances and verdicts are computed in the library
 * (gp_validate_trajectory, src/scene/validate.c; listed in gp_scene.h); this
 * file reads the CSV and renders the result.
 * Exit status 0 when every claim holds, 1 when one does not, 2 for bad input.
 */
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "growphase/gp_closed.h"
#include "growphase/gp_model.h"
#include "growphase/gp_scene.h"
#include "growphase/gp_status.h"
#include "growphase/gp_stepper.h"
#include "opts.h"
#include "progress.h"

/* Read t, L (dLdt, L_l, L_r) columns into tr. */
static int read_traj(const char *path, gp_stepper_traj *tr, int *has_parts) {
  FILE *f = fopen(path, "r");
  if (!f)
    return gp_error(GP_EINVAL, "validate: cannot open trajectory %s (the file must exist and be readable)", path);
  char *line = NULL;
  size_t cap = 0;
  int lineno = 0, ct = -1, cL = -1, cd = -1, cl = -1, cr = -1, ncol = 0, st = GP_OK;
  size_t rcap = 0;
  gp_stepper_traj_init(tr);
  while (getline(&line, &cap, f) > 0 && !st) {
    lineno++;
    if (line[0] == '#' || line[0] == '\n')
      continue;
    line[strcspn(line, "\r\n")] = '\0';
    char *save = NULL, *tok;
    int k = 0;
    if (ct < 0 && cL < 0 && ncol == 0) {
      for (tok = strtok_r(line, ",", &save); tok; tok = strtok_r(NULL, ",", &save), k++) {
        while (*tok == ' ')
          tok++;
        if (!strcmp(tok, "t"))
          ct = k;
        else if (!strcmp(tok, "L"))
          cL = k;
        else if (!strcmp(tok, "dLdt"))
          cd = k;
        else if (!strcmp(tok, "L_l"))
          cl = k;
        else if (!strcmp(tok, "L_r"))
          cr = k;
      }
      ncol = k;
      if (ct < 0 || cL < 0)
        st = gp_error(GP_EPARSE, "%s:%d: the header must name columns t and L (got %d columns)", path, lineno, ncol);
      continue;
    }
    double v[5] = {NAN, NAN, NAN, NAN, NAN};
    for (tok = strtok_r(line, ",", &save); tok; tok = strtok_r(NULL, ",", &save), k++) {
      char *end;
      double x = strtod(tok, &end);
      int want = k == ct || k == cL || k == cd || k == cl || k == cr;
      if (want && (end == tok || (*end && *end != ' ') || !isfinite(x))) {
        st = gp_error(GP_EPARSE, "%s:%d: column %d is not a finite number: '%.40s'", path, lineno, k + 1, tok);
        break;
      }
      if (k == ct)
        v[0] = x;
      else if (k == cL)
        v[1] = x;
      else if (k == cd)
        v[2] = x;
      else if (k == cl)
        v[3] = x;
      else if (k == cr)
        v[4] = x;
    }
    if (st)
      break;
    if (k != ncol) {
      st = gp_error(GP_EPARSE, "%s:%d: %d columns, the header has %d", path, lineno, k, ncol);
      break;
    }
    if (tr->n && !(v[0] > tr->t[tr->n - 1])) {
      st = gp_error(GP_EPARSE, "%s:%d: times must increase (t = %g after %g)", path, lineno, v[0], tr->t[tr->n - 1]);
      break;
    }
    if (!(v[1] > 0)) {
      st = gp_error(GP_EPARSE, "%s:%d: L = %g must be > 0", path, lineno, v[1]);
      break;
    }
    if (tr->n == rcap) {
      rcap = rcap ? 2 * rcap : 1024;
      double **a[] = {&tr->t, &tr->L, &tr->dLdt, &tr->L_l, &tr->L_r, &tr->L_err};
      for (int j = 0; j < 6; j++) {
        double *p = realloc(*a[j], rcap * sizeof(double));
        if (!p) {
          st = gp_error(GP_ENOMEM, "validate: out of memory reading %s", path);
          break;
        }
        *a[j] = p;
      }
      if (st)
        break;
      tr->cap = rcap;
    }
    size_t i = tr->n++;
    tr->t[i] = v[0];
    tr->L[i] = v[1];
    tr->dLdt[i] = v[2];
    tr->L_l[i] = v[3];
    tr->L_r[i] = v[4];
    tr->L_err[i] = NAN;
  }
  free(line);
  fclose(f);
  if (!st && tr->n < 3)
    st = gp_error(GP_EPARSE, "%s: a trajectory needs at least 3 rows (has %zu)", path, tr->n);
  if (st) {
    gp_stepper_traj_free(tr); /* the caller owns nothing on failure */
    return st;
  }
  *has_parts = cl >= 0 && cr >= 0;
  if (cd < 0) /* dL/dt by finite differences (second order inside) */
    for (size_t i = 0; i < tr->n; i++) {
      size_t a = i ? i - 1 : 0, b = i + 1 < tr->n ? i + 1 : tr->n - 1;
      tr->dLdt[i] = (tr->L[b] - tr->L[a]) / (tr->t[b] - tr->t[a]);
    }
  return GP_OK;
}

/* The table and JSON words of a verdict (validate's wording since it began). */
static const char *verdict_word(gp_verdict v) {
  switch (v) {
  case GP_VERDICT_HOLDS:
    return "holds";
  case GP_VERDICT_FAILS:
    return "FAILS";
  case GP_VERDICT_CANNOT_TELL:
    return "cannot tell";
  case GP_VERDICT_INFO:
  case GP_VERDICT_COUNT:
    break;
  }
  return "info";
}

/* Render the validation (computed in src/scene/validate.c). */
static void print_validation(const gp_validation *v, const char *scene, const char *path, int json) {
  if (json) {
    cJSON *root = cJSON_CreateObject();
    cJSON_AddStringToObject(root, "scene", scene);
    cJSON_AddStringToObject(root, "trajectory", path);
    cJSON_AddNumberToObject(root, "rows", (double)v->rows);
    cJSON *arr = cJSON_AddArrayToObject(root, "claims");
    for (int i = 0; i < v->n; i++) {
      const gp_check *c = &v->check[i];
      cJSON *o = cJSON_CreateObject();
      cJSON_AddStringToObject(o, "claim", c->name);
      cJSON_AddNumberToObject(o, "expected", c->expected);
      cJSON_AddNumberToObject(o, "observed", c->observed);
      cJSON_AddNumberToObject(o, "relative_difference", c->difference);
      cJSON_AddNumberToObject(o, "tolerance", c->tolerance);
      cJSON_AddNumberToObject(o, "comparison_error", c->error);
      cJSON_AddStringToObject(o, "verdict", verdict_word(c->verdict));
      cJSON_AddStringToObject(o, "verdict_code", gp_verdict_name(c->verdict));
      cJSON_AddStringToObject(o, "how", c->reason);
      cJSON_AddItemToArray(arr, o);
    }
    cJSON_AddBoolToObject(root, "valid", v->fails == 0);
    cJSON_AddStringToObject(root, "verdict", gp_verdict_name(v->verdict));
    (void)cli_json_write(stdout, root, "validate"); /* an I/O error is recorded; the exit status is the verdict's */
    return;
  }
  printf("validate %s against scene %s (%zu rows, t = %g .. %g)\n", path, scene, v->rows, v->t_first, v->t_last);
  printf("%-20s %-22s %-22s %-11s %-9s %s\n", "claim", "expected", "observed", "rel. diff", "tolerance", "verdict");
  for (int i = 0; i < v->n; i++) {
    const gp_check *c = &v->check[i];
    char e[32], o[32];
    cli_num(e, sizeof e, c->expected);
    cli_num(o, sizeof o, c->observed);
    printf("%-20s %-22s %-22s %-11.3g %-9.3g %s\n", c->name, e, o, c->difference, c->tolerance,
           verdict_word(c->verdict));
    printf("%-20s   (%s)\n", "", c->reason);
  }
  if (v->fails)
    printf("NOT VALID: see the claims that fail\n");
  else if (v->untold)
    printf("valid so far: every claim that can be judged holds (%d cannot be told from this trajectory)\n", v->untold);
  else
    printf("valid: every claim holds\n");
}

int cmd_validate(int argc, char **argv) {
  const char *path = NULL;
  int json = 0, st = GP_OK;
  cli_opt opts[] = {
      {.name = "trajectory",
       .kind = CLI_STRING,
       .dst = &path,
       .metavar = "FILE.csv",
       .def = "required",
       .help = "the other solver's trajectory: a CSV with columns t, L (L_l, L_r for two parts; dLdt optional)"},
      {.name = "json", .kind = CLI_FLAG, .dst = &json, .ival = 1, .def = "off", .help = "print the claims as JSON"},
  };
  cli_cmd cmd = {.name = "validate",
                 .summary = "Check another solver's trajectory against what growphase predicts for a scene, claim by "
                            "claim, each with a stated tolerance (exit 1 if a claim fails).",
                 .positional = "SCENE",
                 .pos_help = "a .ini path or a reference scene name",
                 .min_pos = 1,
                 .max_pos = 1,
                 .params = 1,
                 .example = "growphase simulate imposed-determinate --t-end 20 --out traj.csv && "
                            "growphase validate imposed-determinate --trajectory traj.csv",
                 .opts = opts,
                 .nopts = CLI_NOPTS(opts)};
  cli_args args;
  int rc = cli_parse(&cmd, argc, argv, &args);
  if (rc)
    return rc == CLI_EXIT_HELP ? 0 : rc;
  gp_scene sc;
  st = cli_load_scene(args.pos[0], &sc);
  for (int i = 0; i < args.nassign && !st; i++)
    st = gp_params_assign(&sc.params, args.assign[i]);
  cli_args_free(&args);
  gp_stepper_traj obs;
  int parts = 0;
  if (!st)
    st = read_traj(path, &obs, &parts);
  if (st)
    return cli_fail(st);
  gp_validation v;
  cli_progress prog; /* growphase's own run, on a terminal only (progress.h) */
  cli_progress_slot pslot;
  cli_progress_begin(&prog, "validate", NULL, 0);
  st = gp_validate_trajectory_progress(&sc, &obs, prog.on ? cli_progress_slot_init(&pslot, &prog, "reference") : NULL,
                                       &v);
  cli_progress_end(&prog);
  if (st == GP_EINVAL && !parts) /* a two-part scene without L_l, L_r: say which file */
    st = gp_error(GP_EPARSE, "%s: scene %s is a two-part tissue: the trajectory needs columns L_l and L_r", path,
                  sc.name);
  gp_stepper_traj_free(&obs);
  if (st)
    return cli_fail(st);
  print_validation(&v, sc.name, path, json);
  return v.fails ? 1 : 0;
}
