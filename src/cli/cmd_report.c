/*
 * cmd_report.c - `growphase report`: for every reference scene, what the
 * paper states beside what growphase computes, the method and the agreement.
 * For now the methods are the closed forms (and the exact 2x2 mode spectrum
 * of the active model); later issues add the spectrum and time-stepper.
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
#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"

typedef struct row {
  char scene[40], paper[96], answer[160], method[64], agree[160];
  double paper_value, value;
} row;

/* Relative agreement of two numbers to within the closed forms' 1e-13. */
static int close_to(double a, double b) { return fabs(a - b) <= 1e-13 * fmax(1.0, fabs(b)); }

static int report_scene(const gp_ref_scene *sc, row *rw) {
  gp_params p;
  gp_params_init(&p);
  int st = gp_ref_scene_apply(sc, &p);
  if (st)
    return st;
  gp_model m;
  if ((st = gp_model_from_params(&p, &m, 1, 0)))
    return st;
  snprintf(rw->scene, sizeof rw->scene, "%s", sc->name);
  snprintf(rw->paper, sizeof rw->paper, "%s", sc->paper);
  rw->paper_value = sc->value;
  rw->value = NAN;
  gp_regime g = gp_model_regime(&m, NULL, NULL);
  const char *rg = gp_regime_name(g);
  snprintf(rw->method, sizeof rw->method, "closed form");
  switch (sc->claim) {
  case GP_CLAIM_NONE:
    snprintf(rw->answer, sizeof rw->answer, "%s", rg);
    snprintf(rw->agree, sizeof rw->agree, "(no claim)");
    break;
  case GP_CLAIM_STEADY_RATIO: {
    double lam;
    if ((st = gp_model_steady_stretch(&m, 0, &lam)))
      return st;
    rw->value = lam;
    snprintf(rw->answer, sizeof rw->answer, "%s, L*/L0 = %.15g", rg, lam);
    snprintf(rw->agree, sizeof rw->agree, "%s", close_to(lam, sc->value) && g == GP_REGIME_DETERMINATE ? "yes" : "NO");
    if (m.drive == GP_DRIVE_ACTIVE) {
      double re[2], im[2];
      int unstable = 0;
      for (int n = 1; n <= 64; n++) {
        if ((st = gp_spectrum_active_mode(&m, n, re, im)))
          return st;
        if (re[0] >= 0)
          unstable++;
      }
      snprintf(rw->method, sizeof rw->method, "closed form + 2x2 modes");
      if (unstable)
        snprintf(rw->agree, sizeof rw->agree, "NO: %d of modes 1..64 unstable", unstable);
      else
        snprintf(rw->agree + strlen(rw->agree), sizeof rw->agree - strlen(rw->agree), " (modes 1..64 stable)");
    }
    break;
  }
  case GP_CLAIM_THRESHOLD: {
    double lam;
    int none = gp_model_steady_stretch(&m, 0, &lam) == GP_EDOM;
    gp_clear_error();
    double rate, asym;
    if ((st = gp_closed_growth_rate(&m.part[0], m.s, m.L0, &rate, &asym)))
      return st;
    rw->value = asym;
    snprintf(rw->answer, sizeof rw->answer, "%s: no steady state, growing-branch rate 2(s-E)/Z = %.3g", rg, asym);
    snprintf(rw->agree, sizeof rw->agree, "%s (the transient needs the time-stepper)",
             none && g == GP_REGIME_THRESHOLD && asym == 0 ? "consistent" : "NO");
    break;
  }
  case GP_CLAIM_GROWTH_RATE: {
    double rate, asym;
    if (g != GP_REGIME_INDETERMINATE) {
      snprintf(rw->answer, sizeof rw->answer, "%s", rg);
      snprintf(rw->agree, sizeof rw->agree, "NO");
      break;
    }
    if ((st = gp_closed_growth_rate(&m.part[0], m.s, m.L0, &rate, &asym)))
      return st;
    rw->value = asym;
    snprintf(rw->answer, sizeof rw->answer, "%s, dL/dt -> %.15g", rg, asym);
    if (m.drive == GP_DRIVE_ACTIVE)
      snprintf(rw->agree, sizeof rw->agree, "%s (closed form assumes kappa tau >> 1; kappa tau = %g)",
               close_to(asym, sc->value) ? "yes" : "NO", m.kappa * m.part[0].tau);
    else
      snprintf(rw->agree, sizeof rw->agree, "%s", close_to(asym, sc->value) ? "yes" : "NO");
    break;
  }
  case GP_CLAIM_FRACTION: {
    gp_two_part tp;
    double phi = m.part[0].L0 / m.L0;
    if ((st = gp_closed_two_part(&m.part[0], &m.part[1], m.s, 1e6, 1e6, phi, &tp)))
      return st;
    if (!tp.valid) {
      snprintf(rw->answer, sizeof rw->answer, "%s, no valid fractions", rg);
      snprintf(rw->agree, sizeof rw->agree, "NO");
      break;
    }
    rw->value = tp.fraction_l;
    snprintf(rw->answer, sizeof rw->answer, "%s, L_l/L -> %.15g (start %.4g)", rg, tp.fraction_l, phi);
    snprintf(rw->agree, sizeof rw->agree, "%s (asymptotic: L_a >> ell_a)",
             close_to(tp.fraction_l, sc->value) ? "yes" : "NO");
    break;
  }
  case GP_CLAIM_MIXED: {
    double lr;
    int right_stops = gp_model_steady_stretch(&m, 1, &lr) == GP_OK;
    int left_grows = m.s > m.part[0].E;
    gp_clear_error();
    double wl = (m.s - m.part[0].E) / m.part[0].Z;
    rw->value = right_stops ? lr * m.part[1].L0 : NAN;
    snprintf(rw->answer, sizeof rw->answer, "%s: right stops at L_r* = %.15g, left edge speed -> %.15g", rg,
             rw->value, wl);
    snprintf(rw->agree, sizeof rw->agree, "%s (the left speed needs L_l >> ell_l)",
             g == GP_REGIME_MIXED && right_stops && left_grows ? "yes" : "NO");
    break;
  }
  case GP_CLAIM_OSCILLATES: {
    double re[2], im[2];
    int first = 0, last = 0, osc_unstable = 0;
    double lam;
    if ((st = gp_model_steady_stretch(&m, 0, &lam)))
      return st;
    for (int n = 1; n <= 64; n++) {
      if ((st = gp_spectrum_active_mode(&m, n, re, im)))
        return st;
      if (re[0] >= 0) {
        if (!first)
          first = n;
        last = n;
        if (im[0] != 0)
          osc_unstable++;
      }
    }
    snprintf(rw->method, sizeof rw->method, "2x2 mode spectrum (exact)");
    if (first)
      snprintf(rw->answer, sizeof rw->answer, "steady state unstable: modes n = %d..%d grow, %s", first, last,
               osc_unstable ? "oscillating" : "monotonically");
    else
      snprintf(rw->answer, sizeof rw->answer, "steady state linearly stable (L*/L0 = %.15g)", lam);
    snprintf(rw->agree, sizeof rw->agree, "%s",
             first && osc_unstable ? (first == 1 ? "yes" : "partly: oscillatory, but not the n = 1 whole-tissue mode")
                                   : "NO");
    break;
  }
  }
  return GP_OK;
}

int cmd_report(int argc, char **argv) {
  int json = 0;
  for (int i = 1; i < argc; i++) {
    if (strcmp(argv[i], "--json") == 0)
      json = 1;
    else
      return cli_usage_error("report: unknown argument %s (options: --json)", argv[i]);
  }
  int n = gp_ref_scene_count();
  row *rows = calloc((size_t)n, sizeof *rows);
  if (!rows)
    return cli_usage_error("out of memory");
  for (int i = 0; i < n; i++) {
    int st = report_scene(gp_ref_scene_at(i), &rows[i]);
    if (st) {
      free(rows);
      return cli_fail(st);
    }
  }
  if (json) {
    cJSON *root = cJSON_CreateObject();
    cJSON *arr = cJSON_AddArrayToObject(root, "scenes");
    for (int i = 0; i < n; i++) {
      cJSON *o = cJSON_CreateObject();
      cJSON_AddStringToObject(o, "scene", rows[i].scene);
      cJSON_AddStringToObject(o, "paper", rows[i].paper);
      if (isnan(rows[i].paper_value))
        cJSON_AddNullToObject(o, "paper_value");
      else
        cJSON_AddNumberToObject(o, "paper_value", rows[i].paper_value);
      cJSON_AddStringToObject(o, "growphase", rows[i].answer);
      if (isnan(rows[i].value))
        cJSON_AddNullToObject(o, "value");
      else
        cJSON_AddNumberToObject(o, "value", rows[i].value);
      cJSON_AddStringToObject(o, "method", rows[i].method);
      cJSON_AddStringToObject(o, "agreement", rows[i].agree);
      cJSON_AddItemToArray(arr, o);
    }
    char *s = cJSON_Print(root);
    if (s)
      printf("%s\n", s);
    free(s);
    cJSON_Delete(root);
  } else {
    int w[5] = {5, 5, 9, 6, 9};
    for (int i = 0; i < n; i++) {
      int l[5] = {(int)strlen(rows[i].scene), (int)strlen(rows[i].paper), (int)strlen(rows[i].answer),
                  (int)strlen(rows[i].method), (int)strlen(rows[i].agree)};
      for (int k = 0; k < 5; k++)
        if (l[k] > w[k])
          w[k] = l[k];
    }
    printf("%-*s | %-*s | %-*s | %-*s | %s\n", w[0], "scene", w[1], "paper", w[2], "growphase", w[3], "method",
           "agreement");
    for (int k = 0; k < w[0] + w[1] + w[2] + w[3] + w[4] + 12; k++)
      putchar('-');
    putchar('\n');
    for (int i = 0; i < n; i++)
      printf("%-*s | %-*s | %-*s | %-*s | %s\n", w[0], rows[i].scene, w[1], rows[i].paper, w[2], rows[i].answer,
             w[3], rows[i].method, rows[i].agree);
  }
  free(rows);
  return 0;
}
