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

static void add_num_or_null(cJSON *o, const char *k, double v) {
  if (isnan(v))
    cJSON_AddNullToObject(o, k);
  else
    cJSON_AddNumberToObject(o, k, v);
}

int cmd_run(int argc, char **argv) {
  int json = 0;
  gp_answer_opts ao;
  gp_answer_opts_init(&ao);
  const char **scenes = calloc((size_t)argc + 1, sizeof *scenes);
  char **assign = calloc((size_t)argc + 1, sizeof *assign);
  int ns = 0, na = 0, st = GP_OK;
  if (!scenes || !assign) {
    free(scenes);
    free(assign);
    return cli_usage_error("out of memory");
  }
  for (int i = 1; i < argc && !st; i++) {
    if (!strcmp(argv[i], "--json"))
      json = 1;
    else if (!strcmp(argv[i], "--quick"))
      ao.quick = 1;
    else if (!strcmp(argv[i], "--scheme") && i + 1 < argc) {
      i++;
      if (!strcmp(argv[i], "paper"))
        ao.scheme = 0;
      else if (!strcmp(argv[i], "accurate"))
        ao.scheme = 1;
      else
        st = gp_error(GP_EINVAL, "run: --scheme %s must be paper or accurate", argv[i]);
    } else if (!strcmp(argv[i], "--t-end") && i + 1 < argc) {
      char *end;
      ao.t_end = strtod(argv[++i], &end);
      if (*end || !isfinite(ao.t_end) || !(ao.t_end > 0))
        st = gp_error(GP_EINVAL, "run: --t-end %s must be a finite number > 0", argv[i]);
    } else if (argv[i][0] == '-' && argv[i][1] == '-')
      st = gp_error(GP_EINVAL,
                    "run: unknown or incomplete option %s (options: --json, --scheme paper|accurate, "
                    "--t-end T, --quick)",
                    argv[i]);
    else if (strchr(argv[i], '='))
      assign[na++] = argv[i];
    else
      scenes[ns++] = argv[i];
  }
  if (!st && ns == 0)
    st = gp_error(GP_EINVAL, "run: name at least one scene (a .ini file or a reference scene name)");
  gp_scene *all = st ? NULL : calloc((size_t)ns, sizeof *all);
  if (!st && !all)
    st = gp_error(GP_ENOMEM, "run: out of memory");
  for (int k = 0; k < ns && !st; k++) {
    st = cli_load_scene(scenes[k], &all[k]);
    for (int i = 0; i < na && !st; i++)
      st = gp_params_assign(&all[k].params, assign[i]);
    if (!st && all[k].questions == 0)
      all[k].questions = GP_Q_TRAJECTORY;
  }
  free(assign);
  free(scenes);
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
    st = gp_scene_answer(&all[k], &ao, ans, &n);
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
        add_num_or_null(x, "value", ans[i].value);
        add_num_or_null(x, "error_estimate", ans[i].err);
        cJSON_AddStringToObject(x, "answer", ans[i].text);
        cJSON_AddStringToObject(x, "method", ans[i].method);
        cJSON_AddStringToObject(x, "reason", ans[i].reason);
        add_num_or_null(x, "closed_form_beside", ans[i].closed);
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
    }
    for (int i = 0; i < n; i++)
      if (ans[i].status) {
        failures++;
        fprintf(stderr, "growphase: error: scene %s, %s: %s\n", all[k].name, ans[i].question, ans[i].text);
      }
  }
  if (root) {
    char *s = cJSON_Print(root);
    if (s)
      printf("%s\n", s);
    free(s);
    cJSON_Delete(root);
  }
  free(all);
  return failures ? 3 : 0;
}
