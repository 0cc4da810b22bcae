/*
 * cmd_validate.c - `growphase validate SCENE --trajectory FILE.csv [name=value ...] [--json]`
 *
 * Checks someone else's solver against what growphase predicts for a scene.
 * The trajectory is a CSV with a header naming at least `t` and `L` (and
 * `L_l`, `L_r` for two parts; `dLdt` is optional, else finite differences).
 * Claims, each with its expected value, the observed one, the difference and
 * a stated tolerance:
 *   trajectory    max_t |L_obs - L_gp|/L_gp against growphase's accurate
 *                 time-stepper (tol 1e-6 L0) at the file's times;    tol 2e-3
 *                 (a first-order scheme at the paper's dt, dx is ~1e-3 off)
 *   steady size   L* extrapolated from the exponential tail of the file
 *                 (L_end + (dL/dt)_end/rate) against the closed form;  tol 1e-2
 *   approach rate the tail's fitted rate against mu_1 (closed form S3 or the
 *                 spectrum);      tol 10% (the nonlinear approach is faster)
 *   growth rate   (dL/dt)_end against 2(s - E)/Z tanh(L/2 ell) (imposed, one
 *                 part) or growphase's trajectory at t_end;        tol 2e-2
 *   (steady size and approach rate are "cannot tell", not failures, when the
 *   file ends before its approach is exponential)
 *   fractions     L_l/L at t_end against growphase's trajectory;  tol 2e-3,
 *                 and the asymptotic closed form (informational: the drift
 *                 towards it is slow)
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
#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"
#include "growphase/gp_stepper.h"
#include "opts.h"

typedef struct claim {
  char name[48];
  double expected, observed, diff, tol;
  int verdict; /* 1 holds, 0 fails, -1 informational */
  char how[160];
} claim;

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

/* Linear interpolation of y(t) from a trajectory (t increasing). */
static double interp(const double *t, const double *y, size_t n, double x) {
  if (x <= t[0])
    return y[0];
  if (x >= t[n - 1])
    return y[n - 1];
  size_t lo = 0, hi = n - 1;
  while (hi - lo > 1) {
    size_t mid = (lo + hi) / 2;
    if (t[mid] <= x)
      lo = mid;
    else
      hi = mid;
  }
  double f = (x - t[lo]) / (t[hi] - t[lo]);
  return y[lo] + f * (y[hi] - y[lo]);
}

static void add(claim *c, int *n, const char *name, double exp, double obs, double tol, int info, const char *how) {
  claim *k = &c[(*n)++];
  snprintf(k->name, sizeof k->name, "%s", name);
  k->expected = exp;
  k->observed = obs;
  k->diff = (obs - exp) / (fabs(exp) > 0 ? fabs(exp) : 1.0);
  k->tol = tol;
  k->verdict = info ? -1 : (isfinite(k->diff) && fabs(k->diff) <= tol);
  snprintf(k->how, sizeof k->how, "%s", how);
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
  gp_model m;
  if (!st)
    st = gp_model_from_params(&sc.params, &m, 1, 0);
  gp_stepper_traj obs, ref;
  gp_stepper_traj_init(&ref);
  int parts = 0;
  if (!st)
    st = read_traj(path, &obs, &parts);
  if (st)
    return cli_fail(st);
  if (m.nparts == 2 && !parts) {
    gp_stepper_traj_free(&obs);
    return cli_fail(gp_error(GP_EPARSE, "%s: scene %s is a two-part tissue: the trajectory needs columns L_l and L_r",
                             path, sc.name));
  }
  /* growphase's own prediction: the accurate scheme over the file's time span */
  double t_end = obs.t[obs.n - 1];
  gp_stepper_opts so;
  gp_stepper_opts_init(&so);
  so.scheme = GP_SCHEME_ACCURATE;
  so.t_end = t_end;
  so.every = t_end / 2000;
  /* 1e-5 of the trajectory's largest L, absolute: 200 times inside the trajectory claim's 2e-3
   * relative where L is largest (and inside it wherever L > L_max/200); the scheme's default,
   * 1e-6 L0, made S2 to t = 100 (L = 544) take more than 500 s */
  double Lmax = 0;
  for (size_t i = 0; i < obs.n; i++)
    Lmax = fmax(Lmax, obs.L[i]);
  so.tol = 1e-5 * fmax(Lmax, m.L0);
  st = gp_stepper_run(&m, &so, &ref, NULL, NULL);
  if (st) {
    gp_stepper_traj_free(&obs);
    gp_stepper_traj_free(&ref);
    return cli_fail(st);
  }
  claim c[12];
  int nc = 0;
  double worst = 0;
  size_t wi = 0;
  for (size_t i = 0; i < obs.n; i++) {
    double Lg = interp(ref.t, ref.L, ref.n, obs.t[i]);
    double e = fabs(obs.L[i] - Lg) / Lg;
    if (e > worst) {
      worst = e;
      wi = i;
    }
  }
  {
    char how[160];
    snprintf(how, sizeof how, "max over %zu rows of |L - L_growphase|/L_growphase (worst at t = %g)", obs.n, obs.t[wi]);
    add(c, &nc, "trajectory L(t)", interp(ref.t, ref.L, ref.n, obs.t[wi]), obs.L[wi], 2e-3, 0, how);
  }
  gp_stepper_summary so_obs;
  gp_stepper_analyse(&obs, &so_obs);
  gp_regime g = gp_model_regime(&m, NULL, NULL);
  if (g == GP_REGIME_DETERMINATE) {
    double lam = NAN, lr = NAN;
    gp_model_steady_stretch(&m, 0, &lam);
    if (m.nparts == 2)
      gp_model_steady_stretch(&m, 1, &lr);
    double Ls = m.nparts == 1 ? lam * m.L0 : lam * m.part[0].L0 + lr * m.part[1].L0;
    double rate = so_obs.relaxation_rate;
    /* A trajectory that ends before its approach has become exponential cannot say what it relaxes to:
     * those claims are then "cannot tell", not failures. */
    int tail = isfinite(rate) && rate > 0 && so_obs.regime == GP_OUTCOME_REST;
    double Lx = tail ? obs.L[obs.n - 1] + obs.dLdt[obs.n - 1] / rate : obs.L[obs.n - 1];
    add(c, &nc, "steady size L*", Ls, Lx, 1e-2, !tail,
        tail ? "closed form; observed: L_end + (dL/dt)_end/rate (tail extrapolation)"
             : "cannot tell: the trajectory ends before its approach is exponential (run it longer)");
    double mu = NAN;
    if (m.drive == GP_DRIVE_IMPOSED && m.nparts == 1) {
      gp_relaxation rl;
      if (gp_closed_relaxation(&m.part[0], m.s, m.L0, 1, &rl) == GP_OK)
        mu = -rl.rate;
    } else {
      gp_spectrum_opts spo;
      gp_spectrum_result spr;
      gp_spectrum_opts_defaults(&spo);
      if (gp_spectrum_compute(&m, &spo, &spr) == GP_OK && spr.n > 0)
        mu = -spr.eig[0].re;
    }
    /* the rate only from the linear regime: a tail fitted earlier is biased high by the nonlinear
     * approach (S1 to its t_end = 200: 0.0138 against 0.0123) */
    int lin = tail && so_obs.relaxation_linear;
    add(c, &nc, "approach rate", mu, rate, 0.1, !lin,
        lin    ? "slowest rate of the spectrum; observed: fitted exponential tail (linear regime)"
        : tail ? "cannot tell: the tail's rate still drifts (its halves differ by > 3%): not yet linear (run it longer)"
               : "cannot tell: no exponential tail in the trajectory (run it longer)");
  } else if (g == GP_REGIME_INDETERMINATE || g == GP_REGIME_THRESHOLD || g == GP_REGIME_MIXED) {
    double Le = obs.L[obs.n - 1], expct;
    const char *how;
    if (m.drive == GP_DRIVE_IMPOSED && m.nparts == 1 && g == GP_REGIME_INDETERMINATE) {
      expct = 2 * (m.s - m.part[0].E) / m.part[0].Z * tanh(0.5 * Le / m.part[0].ell);
      how = "2(s - E)/Z tanh(L/2 ell) at the final L (exact on the growing branch)";
    } else {
      expct = ref.dLdt[ref.n - 1];
      how = "growphase's accurate trajectory at t_end";
    }
    add(c, &nc, "growth rate", expct, obs.dLdt[obs.n - 1], 2e-2, 0, how);
  }
  if (m.nparts == 2) {
    double fo = obs.L_l[obs.n - 1] / obs.L[obs.n - 1];
    double fg = ref.L_l[ref.n - 1] / ref.L[ref.n - 1];
    add(c, &nc, "fraction L_l/L", fg, fo, 2e-3, 0, "growphase's accurate trajectory at t_end");
    gp_two_part tp;
    gp_closed_two_part(&m.part[0], &m.part[1], m.s, 1e6, 1e6, NAN, &tp);
    if (tp.valid)
      add(c, &nc, "asymptotic fraction", tp.fraction_l, fo, 0, 1,
          "closed form (S6), reached as L_a/ell_a -> infinity: informational");
  }
  int failed = 0;
  for (int i = 0; i < nc; i++)
    if (c[i].verdict == 0)
      failed++;
  if (json) {
    cJSON *root = cJSON_CreateObject();
    cJSON_AddStringToObject(root, "scene", sc.name);
    cJSON_AddStringToObject(root, "trajectory", path);
    cJSON_AddNumberToObject(root, "rows", (double)obs.n);
    cJSON *arr = cJSON_AddArrayToObject(root, "claims");
    for (int i = 0; i < nc; i++) {
      cJSON *o = cJSON_CreateObject();
      cJSON_AddStringToObject(o, "claim", c[i].name);
      cJSON_AddNumberToObject(o, "expected", c[i].expected);
      if (isfinite(c[i].observed))
        cJSON_AddNumberToObject(o, "observed", c[i].observed);
      else
        cJSON_AddNullToObject(o, "observed");
      if (isfinite(c[i].diff))
        cJSON_AddNumberToObject(o, "relative_difference", c[i].diff);
      else
        cJSON_AddNullToObject(o, "relative_difference");
      cJSON_AddNumberToObject(o, "tolerance", c[i].tol);
      cJSON_AddStringToObject(o, "verdict",
                              c[i].verdict < 0 ? (strncmp(c[i].how, "cannot tell", 11) ? "info" : "cannot tell")
                              : c[i].verdict   ? "holds"
                                               : "FAILS");
      cJSON_AddStringToObject(o, "how", c[i].how);
      cJSON_AddItemToArray(arr, o);
    }
    cJSON_AddBoolToObject(root, "valid", failed == 0);
    int jst = cli_json_write(stdout, root, "validate");
    if (jst) {
      gp_stepper_traj_free(&obs);
      gp_stepper_traj_free(&ref);
      return cli_fail(jst);
    }
  } else {
    printf("validate %s against scene %s (%zu rows, t = %g .. %g)\n", path, sc.name, obs.n, obs.t[0], t_end);
    printf("%-20s %-22s %-22s %-11s %-9s %s\n", "claim", "expected", "observed", "rel. diff", "tolerance", "verdict");
    for (int i = 0; i < nc; i++) {
      char e[32], o[32];
      cli_num(e, sizeof e, c[i].expected);
      cli_num(o, sizeof o, c[i].observed);
      printf("%-20s %-22s %-22s %-11.3g %-9.3g %s\n", c[i].name, e, o, c[i].diff, c[i].tol,
             c[i].verdict < 0 ? (strncmp(c[i].how, "cannot tell", 11) ? "info" : "cannot tell")
             : c[i].verdict   ? "holds"
                              : "FAILS");
      printf("%-20s   (%s)\n", "", c[i].how);
    }
    int untold = 0;
    for (int i = 0; i < nc; i++)
      untold += c[i].verdict < 0 && !strncmp(c[i].how, "cannot tell", 11);
    if (failed)
      printf("NOT VALID: see the claims that fail\n");
    else if (untold)
      printf("valid so far: every claim that can be judged holds (%d cannot be told from this trajectory)\n", untold);
    else
      printf("valid: every claim holds\n");
  }
  gp_stepper_traj_free(&obs);
  gp_stepper_traj_free(&ref);
  return failed ? 1 : 0;
}
