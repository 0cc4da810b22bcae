/*
 * judge.c - a scene's claim (what the paper says) judged against growphase's
 * answers, as data: the agreement, the numbers compared, the tolerance and
 * the reason.  The judgement reads the answers' numbers and enums (outcome,
 * regime, amplitude), never their text.
 *   steady_ratio, growth_rate, fraction: the closed form against the paper's
 *     number to 1e-13 (exact); where the closed form's assumptions fail, the
 *     full model's number to 2% (a first-order time-stepper at the paper's
 *     dt, dx is ~1e-3 off; the claims that fail miss by 10% and more);
 *   threshold: no linear regime: the trajectory is undecided or grows;
 *   mixed: the phase rule says mixed and the growing part's rate is > 0;
 *   oscillates: the trajectory oscillates (partly: it grows as it does).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "growphase/gp_model.h"
#include "growphase/gp_scene.h"
#include "growphase/gp_status.h"
#include "growphase/gp_stepper.h"

const char *gp_agreement_name(gp_agreement a) {
  switch (a) {
  case GP_AGREE_YES:
    return "yes";
  case GP_AGREE_NO:
    return "no";
  case GP_AGREE_PARTLY:
    return "partly";
  case GP_AGREE_FAILED:
    return "failed";
  case GP_AGREE_NONE:
    return "none";
  }
  return "?";
}

unsigned gp_claim_questions(gp_claim c) {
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

static int find(const gp_judgement *j, const char *q) {
  for (int i = 0; i < j->nans; i++)
    if (!strcmp(j->ans[i].question, q))
      return i;
  return -1;
}

int gp_scene_judge(const gp_scene *sc0, const gp_answer_opts *o, gp_judgement *j) {
  memset(j, 0, sizeof *j);
  gp_scene sc = *sc0;
  sc.questions = gp_claim_questions(sc.claim);
  int st = gp_scene_answer(&sc, o, j->ans, &j->nans);
  if (st)
    return st;
  j->paper_value = sc.value;
  j->value = j->difference = j->tolerance = NAN;
  j->main = j->nans > 1 ? 1 : 0;
  const gp_answer *main = &j->ans[j->main], *regime = &j->ans[0];
  for (int i = 0; i < j->nans; i++) {
    j->failed += j->ans[i].status != GP_OK;
    j->seconds += j->ans[i].seconds;
  }
  snprintf(j->method, sizeof j->method, "%s", main->method_name);
  j->agreement = GP_AGREE_NO;
  j->basis = GP_JUDGE_NOTHING;
  switch (sc.claim) {
  case GP_CLAIM_STEADY_RATIO:
  case GP_CLAIM_GROWTH_RATE:
  case GP_CLAIM_FRACTION:
    j->value = main->value;
    j->difference = fabs(main->value - sc.value) / fmax(fabs(sc.value), 1e-300);
    if (main->status) {
      j->agreement = GP_AGREE_FAILED;
      snprintf(j->reason, sizeof j->reason, "%s", main->text);
    } else if (isnan(main->closed)) {
      j->basis = GP_JUDGE_EXACT;
      j->tolerance = 1e-13;
      j->agreement = j->difference <= j->tolerance ? GP_AGREE_YES : GP_AGREE_NO;
    } else {
      j->basis = GP_JUDGE_FULL_MODEL;
      j->tolerance = 0.02;
      j->agreement = j->difference <= j->tolerance ? GP_AGREE_YES : GP_AGREE_NO;
      snprintf(j->reason, sizeof j->reason, "%s", main->reason);
    }
    break;
  case GP_CLAIM_THRESHOLD:
    j->value = main->value;
    j->basis = GP_JUDGE_OUTCOME;
    if (main->status)
      j->agreement = GP_AGREE_FAILED;
    else if (main->outcome == GP_OUTCOME_UNDECIDED || main->outcome == GP_OUTCOME_GROWS) {
      j->agreement = GP_AGREE_YES;
      snprintf(j->reason, sizeof j->reason, "still growing, sublinearly");
    }
    break;
  case GP_CLAIM_MIXED: {
    int gr = find(j, "growth_rate");
    j->value = main->value;
    j->basis = GP_JUDGE_REGIME;
    if (regime->regime == GP_REGIME_MIXED && gr >= 0 && j->ans[gr].value > 0) {
      j->agreement = GP_AGREE_YES;
      snprintf(j->reason, sizeof j->reason, "but the stopped part is dragged: shorter than E/(E - s) says");
    }
    break;
  }
  case GP_CLAIM_OSCILLATES: {
    int tj = find(j, "trajectory"), sp = find(j, "spectrum");
    j->basis = GP_JUDGE_OSCILLATION;
    if (tj >= 0) {
      j->main = tj;
      snprintf(j->method, sizeof j->method, "spectrum + time-stepper");
      const gp_answer *t = &j->ans[tj];
      if (t->status)
        j->agreement = GP_AGREE_FAILED;
      else if (t->outcome == GP_OUTCOME_OSCILLATES) {
        j->agreement = GP_AGREE_PARTLY;
        if (t->amplitude == GP_AMPLITUDE_GROWS)
          snprintf(j->reason, sizeof j->reason,
                   "L oscillates, but growing, from unstable oscillatory modes n > 1 (see spectrum)");
        else
          snprintf(j->reason, sizeof j->reason, "L oscillates (amplitude %s)%s",
                   gp_amplitude_name((gp_amplitude)t->amplitude),
                   sp >= 0 && j->ans[sp].stable == 0 ? ", from unstable oscillatory modes (see spectrum)" : "");
      }
    }
    if (sp >= 0 && j->ans[sp].status == GP_OK)
      j->value = j->ans[sp].value;
    break;
  }
  case GP_CLAIM_NONE:
    j->agreement = GP_AGREE_NONE;
    break;
  }
  return GP_OK;
}
