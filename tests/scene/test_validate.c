/*
 * test_validate.c - gp_validate_trajectory (src/scene/validate.c): a claim
 * HOLDS or FAILS only with evidence and says "cannot tell" when the data
 * cannot judge it.  Trajectories: growphase's own paper scheme (correct to
 * ~1e-3 in L against the accurate scheme, so every claim that can be judged
 * must hold), and the same trajectory 1% off (the trajectory claim must
 * fail: 1e-2 against a 2e-3 tolerance and a 1e-5 reference error).  The
 * steady size's truth is the closed form L* = 20 of S1; the approach rate's
 * the active model's slowest rate.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "growphase/gp_scene.h"
#include "growphase/gp_status.h"
#include "growphase/gp_stepper.h"

static int fails, passes;

static void check(int ok, const char *what) {
  if (ok)
    passes++;
  else {
    fails++;
    printf("FAIL %s\n", what);
  }
}

static const gp_check *claim(const gp_validation *v, const char *name) {
  for (int i = 0; i < v->n; i++)
    if (!strcmp(v->check[i].name, name))
      return &v->check[i];
  return NULL;
}

static void show(const gp_validation *v, const char *label) {
  printf("%s: %s\n", label, gp_verdict_name(v->verdict));
  for (int i = 0; i < v->n; i++)
    printf("  %-20s %-11s expected %.10g observed %.10g diff %.3g tol %.3g (%s)\n", v->check[i].name,
           gp_verdict_name(v->check[i].verdict), v->check[i].expected, v->check[i].observed, v->check[i].difference,
           v->check[i].tolerance, v->check[i].reason);
}

static int s1_traj(const gp_scene *sc, double t_end, gp_stepper_traj *tr) {
  gp_params p = sc->params;
  gp_model m;
  int st = gp_model_from_params(&p, &m, 1, 0);
  gp_stepper_opts o;
  gp_stepper_opts_init(&o);
  o.t_end = t_end;
  gp_stepper_traj_init(tr);
  return st ? st : gp_stepper_run(&m, &o, tr, NULL, NULL);
}

int main(void) {
  gp_scene sc;
  if (gp_ref_scene_to_scene(gp_ref_scene_lookup("S1"), &sc)) {
    printf("FAIL no scene S1\n");
    return 1;
  }
  gp_stepper_traj tr;
  gp_validation v;
  /* issue 12: S1 to t = 100, growphase's own correct trajectory, said NOT VALID (the steady size was
   * extrapolated from a tail the next claim called not yet linear) */
  int st = s1_traj(&sc, 100, &tr);
  if (!st)
    st = gp_validate_trajectory(&sc, &tr, &v);
  check(st == GP_OK, "S1 to t = 100 validates");
  if (!st) {
    show(&v, "S1 to t = 100");
    check(v.fails == 0, "S1 to t = 100: no claim fails (the trajectory is growphase's own, correct to ~1e-3)");
    const gp_check *c = claim(&v, "trajectory L(t)");
    check(c && c->verdict == GP_VERDICT_HOLDS, "S1 to t = 100: the trajectory claim holds");
    c = claim(&v, "steady size L*");
    check(c && c->verdict != GP_VERDICT_FAILS && c->expected == 20.0, "S1 to t = 100: steady size L* = 20 not failed");
  }
  /* 1% off: the trajectory claim fails, with evidence */
  for (size_t i = 0; i < tr.n; i++) {
    tr.L[i] *= 1.01;
    tr.dLdt[i] *= 1.01;
  }
  if (!st)
    st = gp_validate_trajectory(&sc, &tr, &v);
  if (!st) {
    show(&v, "S1 to t = 100, 1% off");
    const gp_check *c = claim(&v, "trajectory L(t)");
    check(c && c->verdict == GP_VERDICT_FAILS && v.verdict == GP_VERDICT_FAILS,
          "S1 1% off: the trajectory claim fails (1e-2 > 2e-3 + 1e-5)");
  }
  gp_stepper_traj_free(&tr);
  /* to t = 1000 the tail is linear: the steady size and the approach rate hold */
  st = s1_traj(&sc, 1000, &tr);
  if (!st)
    st = gp_validate_trajectory(&sc, &tr, &v);
  check(st == GP_OK, "S1 to t = 1000 validates");
  if (!st) {
    show(&v, "S1 to t = 1000");
    const gp_check *c = claim(&v, "steady size L*");
    check(c && c->verdict == GP_VERDICT_HOLDS, "S1 to t = 1000: steady size holds");
    c = claim(&v, "approach rate");
    check(c && c->verdict == GP_VERDICT_HOLDS && fabs(c->expected - 0.012340041479) < 1e-9,
          "S1 to t = 1000: approach rate holds against the active mu_1 = 0.01234");
    check(v.verdict == GP_VERDICT_HOLDS, "S1 to t = 1000: valid");
  }
  gp_stepper_traj_free(&tr);
  printf("%d passed, %d failed\n", passes, fails);
  return fails != 0;
}
