/*
 * cmd_report.c - `growphase report`: for every reference scene, what the
 * paper states beside what growphase computes, the method and the agreement.
 * Each claim is answered by the least model that can (src/scene/dispatch.c):
 * closed forms where exact, the spectrum for linear questions, the
 * time-stepper where a closed form's assumptions fail (S2's kappa tau = 1,
 * the threshold, S3's oscillation).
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
#include "opts.h"

typedef struct row {
  char scene[64], paper[256], answer[200], method[128], agree[512];
  double paper_value, value, seconds;
} row;

/* The questions that test a claim of the paper. */
static unsigned claim_questions(gp_claim c) {
  switch (c) {
  case GP_CLAIM_STEADY_RATIO:
    return GP_Q_STEADY_SIZE;
  case GP_CLAIM_THRESHOLD:
  case GP_CLAIM_GROWTH_RATE:
    return GP_Q_GROWTH_RATE;
  case GP_CLAIM_FRACTION:
    return GP_Q_FRACTIONS;
  case GP_CLAIM_MIXED:
    return GP_Q_STEADY_SIZE | GP_Q_GROWTH_RATE;
  case GP_CLAIM_OSCILLATES:
    return GP_Q_SPECTRUM | GP_Q_TRAJECTORY;
  case GP_CLAIM_NONE:
    break;
  }
  return GP_Q_TRAJECTORY;
}

static const gp_answer *find(const gp_answer *a, int n, const char *q) {
  for (int i = 0; i < n; i++)
    if (!strcmp(a[i].question, q))
      return &a[i];
  return NULL;
}

/* Answer the claim's questions with the least model (dispatch.c) and judge the claim. */
static int report_scene(const gp_scene *sc0, const gp_answer_opts *ao, row *rw, int *failed) {
  gp_scene sc = *sc0;
  sc.questions = claim_questions(sc.claim);
  gp_answer ans[GP_SCENE_MAX_ANSWERS];
  int n = 0;
  int st = gp_scene_answer(&sc, ao, ans, &n);
  if (st)
    return st;
  snprintf(rw->scene, sizeof rw->scene, "%s", sc.name);
  snprintf(rw->paper, sizeof rw->paper, "%s", sc.paper);
  rw->paper_value = sc.value;
  rw->value = NAN;
  const gp_answer *main = n > 1 ? &ans[1] : &ans[0], *regime = &ans[0];
  for (int i = 0; i < n; i++)
    if (ans[i].status)
      (*failed)++;
  double sec = 0;
  for (int i = 0; i < n; i++)
    sec += ans[i].seconds;
  rw->seconds = sec;
  snprintf(rw->method, sizeof rw->method, "%.60s", main->method);
  char *paren = strchr(rw->method, '(');
  if (paren && strncmp(rw->method, "time-stepper", 12) == 0)
    paren[-1] = '\0'; /* the table keeps the method's name; JSON has the details */
  switch (sc.claim) {
  case GP_CLAIM_STEADY_RATIO:
  case GP_CLAIM_GROWTH_RATE:
  case GP_CLAIM_FRACTION: {
    rw->value = main->value;
    snprintf(rw->answer, sizeof rw->answer, "%s", main->text);
    double rel = fabs(main->value - sc.value) / fmax(fabs(sc.value), 1e-300);
    if (main->status)
      snprintf(rw->agree, sizeof rw->agree, "FAILED: %s", main->text);
    else if (isnan(main->closed))
      snprintf(rw->agree, sizeof rw->agree, "%s", rel <= 1e-13 ? "yes" : "NO");
    else
      snprintf(rw->agree, sizeof rw->agree, "%s: full model %.4g vs %.4g (%s)", rel <= 0.02 ? "yes" : "NO", main->value,
               sc.value, main->reason);
    break;
  }
  case GP_CLAIM_THRESHOLD: {
    rw->value = main->value;
    snprintf(rw->answer, sizeof rw->answer, "%s", main->text);
    int no_linear = strstr(main->text, "undecided") || strstr(main->text, "grows");
    snprintf(rw->agree, sizeof rw->agree, "%s",
             main->status ? "FAILED"
             : no_linear  ? "yes: still growing, sublinearly"
                          : "NO");
    break;
  }
  case GP_CLAIM_MIXED: {
    const gp_answer *gr = find(ans, n, "growth_rate");
    rw->value = main->value;
    snprintf(rw->answer, sizeof rw->answer, "%s", main->text);
    snprintf(rw->agree, sizeof rw->agree, "%s",
             strstr(regime->text, "mixed") && gr && gr->value > 0
                 ? "yes, but the stopped part is dragged: shorter than E/(E - s) says"
                 : "NO");
    break;
  }
  case GP_CLAIM_OSCILLATES: {
    const gp_answer *tj = find(ans, n, "trajectory"), *sp = find(ans, n, "spectrum");
    snprintf(rw->answer, sizeof rw->answer, "%s", tj ? tj->text : main->text);
    if (tj)
      snprintf(rw->method, sizeof rw->method, "spectrum + time-stepper");
    int osc = tj && strstr(tj->text, "oscillates");
    snprintf(rw->agree, sizeof rw->agree, "%s",
             osc ? "partly: L oscillates, but growing, from unstable oscillatory modes n > 1 (see spectrum)" : "NO");
    if (sp && sp->status == GP_OK)
      rw->value = sp->value;
    break;
  }
  case GP_CLAIM_NONE:
    snprintf(rw->answer, sizeof rw->answer, "%s", main->text);
    snprintf(rw->agree, sizeof rw->agree, "(no claim)");
    break;
  }
  return GP_OK;
}

int cmd_report(int argc, char **argv) {
  int json = 0;
  gp_answer_opts ao;
  gp_answer_opts_init(&ao);
  cli_opt opts[] = {
      {.name = "json", .kind = CLI_FLAG, .dst = &json, .ival = 1, .def = "off", .help = "print the rows as JSON"},
      {.name = "accurate",
       .kind = CLI_FLAG,
       .dst = &ao.scheme,
       .ival = 1,
       .def = "off (the paper scheme)",
       .help = "time-stepper runs with the accurate scheme"},
  };
  cli_cmd c = {.name = "report",
               .summary = "Every reference scene: what the paper states beside what growphase computes, the method "
                          "and the agreement.",
               .example = "growphase report",
               .opts = opts,
               .nopts = CLI_NOPTS(opts)};
  cli_args args;
  int rc = cli_parse(&c, argc, argv, &args);
  if (rc)
    return rc == CLI_EXIT_HELP ? 0 : rc;
  cli_args_free(&args);
  int n = gp_ref_scene_count();
  row *rows = calloc((size_t)n, sizeof *rows);
  if (!rows)
    return cli_usage_error("out of memory");
  int failed = 0;
  for (int i = 0; i < n; i++) {
    gp_scene sc;
    int st = cli_load_scene(gp_ref_scene_at(i)->name, &sc);
    if (!st)
      st = report_scene(&sc, &ao, &rows[i], &failed);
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
      cJSON_AddNumberToObject(o, "seconds", rows[i].seconds);
      cJSON_AddItemToArray(arr, o);
    }
    int jst = cli_json_write(stdout, root, "report");
    if (jst) {
      free(rows);
      return cli_fail(jst);
    }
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
      printf("%-*s | %-*s | %-*s | %-*s | %s\n", w[0], rows[i].scene, w[1], rows[i].paper, w[2], rows[i].answer, w[3],
             rows[i].method, rows[i].agree);
  }
  free(rows);
  if (failed) {
    fprintf(stderr, "growphase: error: %d method(s) failed; see the table\n", failed);
    return 3;
  }
  return 0;
}
