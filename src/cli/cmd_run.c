/*
 * cmd_run.c - `growphase run SCENE... [name=value ...] [--scheme paper|accurate]
 *             [--t-end T] [--quick] [--json]`: every question of each scene,
 * answered by the least model that can (src/scene/dispatch.c), with the
 * method, why it was chosen, its cost and, where a closed form's assumptions
 * fail, the closed form beside the time-stepper's answer.
 */
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "growphase/gp_model.h"
#include "growphase/gp_scene.h"
#include "growphase/gp_status.h"
#include "growphase/gp_stepper.h"
#include "opts.h"
#include "progress.h"

static const char *const scheme_words[] = {"paper", "accurate", NULL};

static int scene_unstable_oscillatory(const gp_answer *a, int n) {
  for (int i = 0; i < n; i++)
    if (a[i].steady_unstable && strstr(a[i].text, "oscillat"))
      return 1;
  return 0;
}

int cmd_run(int argc, char **argv) {
  int json = 0;
  gp_answer_opts ao;
  gp_answer_opts_init(&ao);
  cli_opt opts[] = {
      {.name = "json", .kind = CLI_FLAG, .dst = &json, .ival = 1, .def = "off", .help = "print the answers as JSON"},
      {.name = "scheme",
       .kind = CLI_ENUM,
       .dst = &ao.scheme,
       .words = scheme_words,
       .def = "paper",
       .help = "the time-stepper's scheme where one is needed"},
      {.name = "t-end",
       .kind = CLI_DOUBLE,
       .dst = &ao.t_end,
       .metavar = "T",
       .def = "the scene's [questions] t_end",
       .help = "end time of the time-stepper runs",
       .lo = 0,
       .lo_open = 1,
       .hi = INFINITY},
      {.name = "quick", .kind = CLI_FLAG, .dst = &ao.quick, .ival = 1, .def = "off", .help = "shorter runs (tests)"},
  };
  cli_cmd c = {.name = "run",
               .summary = "Answer each question of a scene with the least model that can, saying which, why, and at "
                          "what cost; the closed form beside where its assumptions fail.",
               .positional = "SCENE",
               .pos_help = "a .ini path or a reference scene name",
               .min_pos = 1,
               .max_pos = -1,
               .params = 1,
               .example = "growphase run S1 --quick",
               .opts = opts,
               .nopts = CLI_NOPTS(opts)};
  cli_args args;
  int rc = cli_parse(&c, argc, argv, &args);
  if (rc)
    return rc == CLI_EXIT_HELP ? 0 : rc;
  int ns = args.npos, st = GP_OK;
  gp_scene *all = calloc((size_t)ns, sizeof *all);
  if (!all)
    st = gp_error(GP_ENOMEM, "run: out of memory");
  for (int k = 0; k < ns && !st; k++) {
    st = cli_load_scene(args.pos[k], &all[k]);
    for (int i = 0; i < args.nassign && !st; i++)
      st = gp_params_assign(&all[k].params, args.assign[i]);
    if (!st && all[k].questions == 0)
      all[k].questions = GP_Q_TRAJECTORY;
  }
  cli_args_free(&args);
  if (st) {
    free(all);
    return cli_fail(st);
  }
  int failures = 0;
  cJSON *root = json ? cJSON_CreateObject() : NULL;
  cJSON *arr = root ? cJSON_AddArrayToObject(root, "scenes") : NULL;
  for (int k = 0; k < ns; k++) {
    gp_answer ans[GP_SCENE_MAX_ANSWERS];
    int n = 0;
    cli_progress prog; /* the time-stepper runs, on a terminal only, cleared before the scene is printed */
    cli_progress_slot pslot;
    cli_progress_begin(&prog, "run", NULL, 0);
    ao.progress = prog.on ? cli_progress_slot_init(&pslot, &prog, all[k].name) : NULL;
    st = gp_scene_answer(&all[k], &ao, ans, &n);
    cli_progress_end(&prog);
    if (st) {
      free(all);
      cJSON_Delete(root);
      return cli_fail(st);
    }
    if (json) {
      cJSON *o = cJSON_CreateObject();
      cJSON_AddStringToObject(o, "scene", all[k].name);
      cJSON_AddStringToObject(o, "file", all[k].file);
      cJSON_AddStringToObject(o, "paper", all[k].paper);
      cJSON *aa = cJSON_AddArrayToObject(o, "answers");
      for (int i = 0; i < n; i++) {
        cJSON *x = cJSON_CreateObject();
        cJSON_AddStringToObject(x, "question", ans[i].question);
        cJSON_AddNumberToObject(x, "value", ans[i].value);
        cJSON_AddNumberToObject(x, "error_estimate", ans[i].err);
        cJSON_AddStringToObject(x, "answer", ans[i].text);
        cJSON_AddStringToObject(x, "method", ans[i].method);
        cJSON_AddStringToObject(x, "reason", ans[i].reason);
        cJSON_AddNumberToObject(x, "closed_form_beside", ans[i].closed);
        cJSON_AddStringToObject(x, "note", ans[i].note);
        cJSON_AddNumberToObject(x, "seconds", ans[i].seconds);
        cJSON_AddStringToObject(x, "status", gp_status_name(ans[i].status));
        /* the answer as data: the scene's phase, the trajectory's verdict, the spectrum's stability */
        cJSON_AddStringToObject(x, "regime", gp_regime_name((gp_regime)ans[i].regime));
        cJSON_AddBoolToObject(x, "steady_state_unstable", ans[i].steady_unstable);
        if (ans[i].outcome >= 0)
          cJSON_AddStringToObject(x, "outcome", gp_outcome_word((gp_outcome)ans[i].outcome));
        else
          cJSON_AddNullToObject(x, "outcome");
        if (ans[i].stable >= 0)
          cJSON_AddBoolToObject(x, "stable", ans[i].stable);
        else
          cJSON_AddNullToObject(x, "stable");
        cJSON_AddStringToObject(x, "method_name", ans[i].method_name);
        cJSON_AddItemToArray(aa, x);
      }
      if (!ao.quick && scene_unstable_oscillatory(ans, n))
        (void)cli_scene_orbit(&all[k].params, 1, o);
      cJSON_AddItemToArray(arr, o);
    } else {
      printf("scene %s (%s)%s%s\n", all[k].name, all[k].file, all[k].paper[0] ? ": the paper says " : "", all[k].paper);
      for (int i = 0; i < n; i++) {
        printf("  %-16s %s\n", ans[i].question, ans[i].text);
        printf("  %-16s   method: %s, %.3g s\n", "", ans[i].method, ans[i].seconds);
        if (ans[i].reason[0])
          printf("  %-16s   why: %s\n", "", ans[i].reason);
        if (!isnan(ans[i].closed))
          printf("  %-16s   closed form beside: %.15g\n", "", ans[i].closed);
        if (ans[i].note[0])
          printf("  %-16s   note: %s\n", "", ans[i].note);
      }
      if (!ao.quick && scene_unstable_oscillatory(ans, n))
        (void)cli_scene_orbit(&all[k].params, 0, NULL);
    }
    for (int i = 0; i < n; i++)
      if (ans[i].status) {
        failures++;
        fprintf(stderr, "growphase: error: scene %s, %s: %s\n", all[k].name, ans[i].question, ans[i].text);
      }
  }
  if (root) {
    int jst = cli_json_write(stdout, root, "run");
    if (jst) {
      free(all);
      return cli_fail(jst);
    }
  }
  free(all);
  return failures ? 3 : 0;
}
