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
#include "progress.h"

typedef struct row {
  char scene[64], paper[256], answer[400], method[128], agree[512];
  double paper_value, value, seconds, difference, tolerance;
  gp_agreement agreement;
  /* computed in the parallel loop, rendered after it */
  gp_scene sc;
  gp_judgement j;
  int judged;
  int has_orbit; /* the orbit answer (gp_scene_orbit) below is filled: an "oscillates" scene it admits */
  gp_answer orbit;
} row;

/* The agreement in words, from the judgement's enums and numbers (src/scene/judge.c). */
static void agreement_text(const gp_judgement *j, char *buf, size_t n) {
  const char *word = j->agreement == GP_AGREE_YES      ? "yes"
                     : j->agreement == GP_AGREE_NO     ? "NO"
                     : j->agreement == GP_AGREE_PARTLY ? "partly"
                     : j->agreement == GP_AGREE_FAILED ? "FAILED"
                                                       : "(no claim)";
  if (j->basis == GP_JUDGE_FULL_MODEL && j->agreement != GP_AGREE_FAILED)
    snprintf(buf, n, "%s: full model %.4g vs %.4g (%s)", word, j->value, j->paper_value, j->reason);
  else if (j->basis == GP_JUDGE_REGIME && j->reason[0])
    snprintf(buf, n, "%s, %s", word, j->reason);
  else if (j->reason[0])
    snprintf(buf, n, "%s: %s", word, j->reason);
  else
    snprintf(buf, n, "%s", word);
}

/* Keep what the table shows of the judgement (the orbit answer appended first, if any). */
static void fill_row(row *rw, int *failed) {
  gp_judgement *j = &rw->j;
  const gp_scene *sc = &rw->sc;
  if (rw->has_orbit)
    (void)gp_scene_judge_orbit(sc, &rw->orbit, j); /* room: the claim questions leave it */
  snprintf(rw->scene, sizeof rw->scene, "%s", sc->name);
  snprintf(rw->paper, sizeof rw->paper, "%s", sc->paper);
  snprintf(rw->answer, sizeof rw->answer, "%s", j->ans[j->main].text);
  snprintf(rw->method, sizeof rw->method, "%s", j->method);
  agreement_text(j, rw->agree, sizeof rw->agree);
  rw->paper_value = j->paper_value;
  rw->value = j->value;
  rw->seconds = j->seconds;
  rw->difference = j->difference;
  rw->tolerance = j->tolerance;
  rw->agreement = j->agreement;
  *failed += j->failed;
}

/* Print `text` from column `col` on, wrapped at `width` with continuation lines indented to `indent`
 * (a word longer than the line is printed whole). */
static void print_wrapped(const char *text, int col, int indent, int width) {
  const char *p = text;
  int at = col, first = 1;
  for (;;) {
    while (*p == ' ')
      p++;
    if (!*p)
      break;
    int w = (int)strcspn(p, " ");
    if (!first && at + 1 + w > width) {
      printf("\n%*s", indent, "");
      at = indent;
      first = 1;
    }
    if (!first) {
      putchar(' ');
      at++;
    }
    printf("%.*s", w, p);
    at += w;
    p += w;
    first = 0;
  }
  putchar('\n');
}

/* One block per scene, at most 100 columns (the text wrapped). */
static void print_blocks(const row *rows, int n) {
  const int width = 100, indent = 14;
  static const char *const label[4] = {"paper", "growphase", "method", "agreement"};
  for (int i = 0; i < n; i++) {
    const char *field[4] = {rows[i].paper, rows[i].answer, rows[i].method, rows[i].agree};
    printf("%s%s\n", i ? "\n" : "", rows[i].scene);
    for (int k = 0; k < 4; k++) {
      printf("  %-*s", indent - 2, label[k]);
      print_wrapped(field[k], indent, indent, width);
    }
    if (rows[i].has_orbit) {
      const gp_answer *o = &rows[i].orbit;
      char buf[600];
      snprintf(buf, sizeof buf, "%s (%s, %.3g s)", o->text, o->method, o->seconds);
      printf("  %-*s", indent - 2, "orbit");
      print_wrapped(buf, indent, indent, width);
    }
  }
}

static void orbit_json(const gp_answer *o, cJSON *x) {
  cJSON_AddStringToObject(x, "status", gp_status_name(o->status));
  cJSON_AddStringToObject(x, "growphase", o->text);
  if (o->status == GP_OK) {
    cJSON_AddNumberToObject(x, "period", o->period);
    cJSON_AddNumberToObject(x, "L_min", o->L_min);
    cJSON_AddNumberToObject(x, "L_max", o->L_max);
    cJSON_AddNumberToObject(x, "L_amplitude", 0.5 * (o->L_max - o->L_min));
    if (o->stable < 0)
      cJSON_AddNullToObject(x, "stable");
    else
      cJSON_AddBoolToObject(x, "stable", o->stable);
    cJSON_AddNumberToObject(x, "largest_nontrivial_multiplier", o->max_multiplier);
  }
  cJSON_AddNumberToObject(x, "mesh", o->mesh);
  cJSON_AddNumberToObject(x, "start_mesh", o->start_mesh);
  if (isfinite(o->mesh_err_period)) {
    cJSON_AddNumberToObject(x, "mesh_error_period", o->mesh_err_period);
    cJSON_AddNumberToObject(x, "mesh_error_amplitude", o->mesh_err_amplitude);
  } else {
    cJSON_AddNullToObject(x, "mesh_error_period");
    cJSON_AddNullToObject(x, "mesh_error_amplitude");
  }
  cJSON_AddStringToObject(x, "method", o->method);
  cJSON_AddStringToObject(x, "reason", o->reason);
  cJSON_AddStringToObject(x, "note", o->note);
  cJSON_AddNumberToObject(x, "seconds", o->seconds);
}

/* The one-row-per-scene table (--wide). */
static void print_wide(row *rows, int n) {
  for (int i = 0; i < n; i++)
    if (rows[i].has_orbit) {
      size_t k = strlen(rows[i].answer);
      snprintf(rows[i].answer + k, sizeof rows[i].answer - k, "; orbit: %s", rows[i].orbit.text);
    }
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

static void print_json(const row *rows, int n) {
  cJSON *root = cJSON_CreateObject();
  cJSON *arr = cJSON_AddArrayToObject(root, "scenes");
  for (int i = 0; i < n; i++) {
    cJSON *o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "scene", rows[i].scene);
    cJSON_AddStringToObject(o, "paper", rows[i].paper);
    cJSON_AddNumberToObject(o, "paper_value", rows[i].paper_value);
    cJSON_AddStringToObject(o, "growphase", rows[i].answer);
    cJSON_AddNumberToObject(o, "value", rows[i].value);
    cJSON_AddStringToObject(o, "method", rows[i].method);
    cJSON_AddStringToObject(o, "agreement", rows[i].agree);
    cJSON_AddStringToObject(o, "agreement_code", gp_agreement_name(rows[i].agreement));
    cJSON_AddNumberToObject(o, "relative_difference", rows[i].difference);
    cJSON_AddNumberToObject(o, "tolerance", rows[i].tolerance);
    cJSON_AddNumberToObject(o, "seconds", rows[i].seconds);
    if (rows[i].has_orbit)
      orbit_json(&rows[i].orbit, cJSON_AddObjectToObject(o, "orbit"));
    cJSON_AddItemToArray(arr, o);
  }
  (void)cli_json_write(stdout, root, "report");
}

/* Render the rows: JSON, the wide table, or blocks that fit 100 columns. */
static void print_report(row *rows, int n, int json, int wide) {
  if (json)
    print_json(rows, n);
  else if (wide)
    print_wide(rows, n);
  else
    print_blocks(rows, n);
}

int cmd_report(int argc, char **argv) {
  int json = 0, wide = 0;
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
      {.name = "wide",
       .kind = CLI_FLAG,
       .dst = &wide,
       .ival = 1,
       .def = "off (one block a scene, at most 100 columns)",
       .help = "the one-row-per-scene table (about 400 columns; --json has no layout)"},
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
  int failed = 0, first_bad = -1, first_st = GP_OK;
  char first_msg[1024] = "";
  cli_progress prog; /* scenes done of n, and the time-stepper runs' t, on a terminal only (progress.h) */
  /* Scenes in parallel (OpenMP threads, dynamic: the time-stepper scenes cost seconds, the closed forms
   * microseconds).  Safe: the error record is per thread, GSL's handler is set once, and no reference
   * scene's default spectrum reaches ARPACK (not reentrant; it is used only above dimension 1200). The
   * rows keep the scenes' order, and the first failing scene in that order is the one reported. */
  /* The costly scenes first (longest-processing-time order; their seconds in one run on the loaded
   * machine: two-part-moduli 15, S2 13, S3 2.4, the threshold 0.7, the rest below 1e-4), so that the
   * two longest start at once on two threads instead of one waiting behind the others. */
  static const char *const costly[] = {"two-part-moduli", "S2", "S3", "imposed-threshold"};
  /* work items: first the orbits of the "oscillates" scenes (S3: ~4 s of one core, the longest item),
   * then the scenes; n + norb items */
  int *order = malloc((size_t)(2 * n) * sizeof *order), no = 0, norb = 0;
  if (!order) {
    free(rows);
    return cli_usage_error("out of memory");
  }
  for (int i = 0; i < n; i++)
    if (gp_ref_scene_at(i)->claim == GP_CLAIM_OSCILLATES)
      order[no++] = -1 - i, norb++;
  for (size_t k = 0; k < sizeof costly / sizeof costly[0]; k++)
    for (int i = 0; i < n; i++)
      if (strcmp(gp_ref_scene_at(i)->name, costly[k]) == 0)
        order[no++] = i;
  for (int i = 0; i < n; i++) {
    int listed = 0;
    for (int k = 0; k < no && !listed; k++)
      listed = order[k] == i;
    if (!listed)
      order[no++] = i;
  }
  cli_progress_begin(&prog, ao.scheme ? "report --accurate" : "report", "scenes and orbits", n + norb);
  /* One BLAS thread per item: the items already run on every core, and OpenBLAS's own threads on the
   * orbit's small dense LUs (order ~95) spun against them (report 4.3-5.0 s wall, 8.5-10 s CPU, against
   * 3.2 s and 6.4 s with one; the digits do not then depend on the number of OpenMP threads either). */
  int blas_threads = cli_blas_threads_set(1);
#pragma omp parallel for schedule(dynamic, 1)
  for (int k = 0; k < no; k++) {
    int i = order[k] >= 0 ? order[k] : -1 - order[k], orbit_item = order[k] < 0;
    gp_scene sc;
    gp_answer_opts aoi = ao;
    cli_progress_slot slot;
    aoi.progress = prog.on ? cli_progress_slot_init(&slot, &prog, gp_ref_scene_at(i)->name) : NULL;
    int st = cli_load_scene(gp_ref_scene_at(i)->name, &sc);
    if (!st && orbit_item)
      rows[i].has_orbit = gp_scene_orbit(&sc, &aoi, &rows[i].orbit);
    else if (!st) {
      rows[i].sc = sc;
      st = gp_scene_judge(&sc, &aoi, &rows[i].j);
      rows[i].judged = !st;
    }
    cli_progress_count(&prog, 1);
    if (st) {
#pragma omp critical(report_first_error)
      if (first_bad < 0 || i < first_bad) {
        first_bad = i;
        first_st = st;
        snprintf(first_msg, sizeof first_msg, "%s", gp_last_error());
      }
    }
  }
  for (int i = 0; i < n && first_bad < 0; i++)
    fill_row(&rows[i], &failed);
  cli_progress_end(&prog);
  cli_blas_threads_set(blas_threads);
  free(order);
  if (first_bad >= 0) {
    free(rows);
    gp_error(first_st, "%s", first_msg); /* this thread's record, for cli_fail */
    return cli_fail(first_st);
  }
  print_report(rows, n, json, wide);
  free(rows);
  if (failed) {
    fprintf(stderr, "growphase: error: %d method(s) failed; see the table\n", failed);
    return 3;
  }
  return 0;
}
