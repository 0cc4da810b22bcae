/*
 * test_verdicts.c - the time-stepper's verdicts (gp_stepper_classify against
 * gp_trajectory_expect) on short, long, resting, growing, oscillating and
 * near-threshold runs of both schemes: every verdict is right or
 * "undecided", never wrong.  The truth of each row comes from an independent
 * fact, not from the classifier: the phase rule s < E (a steady state L*
 * exists, closed form), the sign of the spectrum (dense Galerkin, or the
 * exact 2x2 modes), the exact growth rate 2(s - E)/Z.  Rows marked `decide`
 * must also reach the true verdict (so the table can fail by saying
 * "undecided" everywhere); rows marked `undecided` have too little evidence
 * and must say so (the regression cases of issue 12).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "growphase/gp_closed.h"
#include "growphase/gp_model.h"
#include "growphase/gp_params.h"
#include "growphase/gp_scene.h"
#include "growphase/gp_spectrum.h"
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

static int model_of(const char *args, gp_model *m, gp_params *p) {
  gp_params_init(p);
  char buf[256];
  snprintf(buf, sizeof buf, "%s", args);
  for (char *save = NULL, *tok = strtok_r(buf, " ", &save); tok; tok = strtok_r(NULL, " ", &save))
    if (gp_params_assign(p, tok))
      return 1;
  return gp_model_from_params(p, m, 1, 0);
}

/* The truth from independent facts: REST when a steady state exists (s below every threshold, exact) and is
 * linearly stable (spectrum); OSCILLATES when it is unstable with a complex pair; GROWS when no steady state
 * exists (s >= E: the growing branch, or the threshold's sublinear divergence). */
static gp_outcome truth(const gp_model *m, int *amplitude_grows) {
  *amplitude_grows = 0;
  gp_regime g = gp_model_regime(m, NULL, NULL);
  if (g != GP_REGIME_DETERMINATE)
    return GP_OUTCOME_GROWS;
  if (m->drive == GP_DRIVE_IMPOSED && m->nparts == 1)
    return GP_OUTCOME_REST; /* S3: every mode decays, -(1 - s/E) alpha_n^2 < 0 */
  gp_spectrum_opts so;
  gp_spectrum_result r;
  gp_spectrum_opts_defaults(&so);
  if (gp_spectrum_compute(m, &so, &r) || r.n == 0)
    return GP_OUTCOME_UNDECIDED;
  if (r.eig[0].re < 0)
    return GP_OUTCOME_REST;
  *amplitude_grows = 1;
  return r.oscillatory ? GP_OUTCOME_OSCILLATES : GP_OUTCOME_UNDECIDED;
}

enum { ANY = 0, DECIDE, UNDECIDED };

typedef struct row {
  const char *what, *params;
  int accurate;
  double t_end, dx;
  int want; /* ANY: right or undecided; DECIDE: must be right; UNDECIDED: must be undecided */
} row;

static void run_row(const row *w, int use_refs) {
  gp_model m;
  gp_params p;
  char what[256];
  if (model_of(w->params, &m, &p)) {
    snprintf(what, sizeof what, "%s: parameters", w->what);
    check(0, what);
    return;
  }
  gp_stepper_opts o;
  gp_stepper_opts_init(&o);
  o.scheme = w->accurate ? GP_SCHEME_ACCURATE : GP_SCHEME_PAPER;
  o.t_end = w->t_end;
  if (w->dx > 0)
    o.dx = w->dx;
  if (w->accurate)
    o.tol = 1e-5 * m.L0;
  gp_stepper_traj tr;
  gp_stepper_traj_init(&tr);
  int st = gp_stepper_run(&m, &o, &tr, NULL, NULL);
  gp_stepper_expect ex;
  gp_stepper_summary s;
  if (!st)
    st = gp_trajectory_expect(&m, &ex);
  if (!st)
    st = gp_stepper_classify(&tr, use_refs ? &ex : NULL, &s);
  gp_stepper_traj_free(&tr);
  if (st) {
    snprintf(what, sizeof what, "%s: run failed: %s", w->what, gp_last_error());
    check(0, what);
    return;
  }
  int amp_grows;
  gp_outcome tv = truth(&m, &amp_grows);
  printf("%-46s %-9s %s t=%-6g -> %-20s [%s] truth %s; %s\n", w->what, w->accurate ? "accurate" : "paper",
         use_refs ? "refs" : "alone", w->t_end, gp_outcome_name(s.regime), gp_evidence_name(s.evidence),
         gp_outcome_name(tv), s.reason);
  int right = s.regime == tv;
  if (right && tv == GP_OUTCOME_OSCILLATES)
    right = !amp_grows || s.amplitude == GP_AMPLITUDE_GROWS || s.amplitude == GP_AMPLITUDE_UNKNOWN;
  snprintf(what, sizeof what, "%s (%s, %s, t_end %g): %s is right or undecided (truth %s)", w->what,
           w->accurate ? "accurate" : "paper", use_refs ? "with references" : "alone", w->t_end,
           gp_outcome_name(s.regime), gp_outcome_name(tv));
  check(right || s.regime == GP_OUTCOME_UNDECIDED, what);
  /* every verdict carries its evidence */
  snprintf(what, sizeof what, "%s: the verdict names its evidence and reason", w->what);
  check((s.regime == GP_OUTCOME_UNDECIDED) == (s.evidence == GP_EVIDENCE_NONE) && s.reason[0] != '\0', what);
  if (use_refs && w->want == DECIDE) {
    snprintf(what, sizeof what, "%s (%s, t_end %g): decided (%s), as the truth %s", w->what,
             w->accurate ? "accurate" : "paper", w->t_end, gp_outcome_name(s.regime), gp_outcome_name(tv));
    check(right, what);
  }
  if (use_refs && w->want == UNDECIDED) {
    snprintf(what, sizeof what, "%s (%s, t_end %g): undecided (too little evidence), got %s", w->what,
             w->accurate ? "accurate" : "paper", w->t_end, gp_outcome_name(s.regime));
    check(s.regime == GP_OUTCOME_UNDECIDED, what);
  }
  if (s.regime == GP_OUTCOME_REST) {
    /* the numbers it rests on: L* and, from a tail, the rate against mu_1 */
    snprintf(what, sizeof what, "%s: REST carries L* and |L - L*| or a rate consistent with mu_1", w->what);
    check(!use_refs || (isfinite(s.L_star) && (s.evidence == GP_EVIDENCE_WITHIN_ERROR ||
                                               (isfinite(s.rate_ratio) && s.rate_ratio >= 0.9 && s.rate_ratio <= 1.5))),
          what);
  }
  if (s.regime == GP_OUTCOME_UNDECIDED && use_refs) {
    snprintf(what, sizeof what, "%s: UNDECIDED gives a t_end estimate beyond t_end, or says none exists", w->what);
    check(isnan(s.t_end_needed) ? strstr(s.reason, "no t_end") != NULL : s.t_end_needed > w->t_end, what);
  }
}

int main(void) {
  static const row rows[] = {
      /* resting (imposed, one part: L* = 20, S3) */
      {"imposed-determinate long", "sigma_b=0.5", 0, 1000, 0, DECIDE},
      {"imposed-determinate short", "sigma_b=0.5", 0, 5, 0, UNDECIDED},
      {"imposed-determinate medium", "sigma_b=0.5", 0, 200, 0, ANY},
      /* issue 12: within 1e-7 of L*, undecided before */
      {"imposed-determinate accurate, at rest", "sigma_b=0.5", 1, 1500, 0, DECIDE},
      {"imposed-determinate accurate short", "sigma_b=0.5", 1, 20, 0, UNDECIDED},
      /* active resting (S1; the 2x2 modes, not S3, give mu_1) */
      {"S1 long", "zeta=2 kappa=1", 0, 1000, 0, DECIDE},
      {"S1 to t = 200", "zeta=2 kappa=1", 0, 200, 0, ANY},
      /* issue 12: dL/dt = 1.29 at L = 13 of L* = 100 said "comes to rest" */
      {"active zeta = 3.6 to t = 2", "zeta=3.6", 0, 2, 0, UNDECIDED},
      /* growing */
      {"imposed-indeterminate", "sigma_b=1.5", 0, 60, 0, DECIDE},
      {"imposed-indeterminate short", "sigma_b=1.5", 0, 3, 0, ANY},
      {"imposed-indeterminate accurate", "sigma_b=1.5", 1, 40, 0, ANY},
      {"S2 active growing, kappa tau = 1", "zeta=10 kappa=1", 0, 40, 0, ANY},
      {"two-part-moduli", "E_l=1 E_r=1.25 eta_l=1.5 gamma_l=1.5 sigma_b=2 L_l0=15 L_r0=15", 0, 400, 0.1, DECIDE},
      /* near the threshold: a very slow approach must not be called growth, nor slow growth rest */
      {"threshold sigma_b = E", "sigma_b=1", 0, 200, 0, ANY},
      {"near threshold, determinate (L* = 1000)", "sigma_b=0.99", 0, 300, 0, ANY},
      {"near threshold, determinate accurate", "sigma_b=0.99", 1, 100, 0, ANY},
      {"near threshold, indeterminate", "sigma_b=1.01", 0, 300, 0, ANY},
      /* oscillating (S3: unstable complex pairs) */
      {"S3 oscillating", "zeta=2 kappa=0.1", 0, 300, 0, DECIDE},
      {"S3 oscillating short", "zeta=2 kappa=0.1", 0, 20, 0, ANY},
  };
  int nr = (int)(sizeof rows / sizeof rows[0]);
  for (int i = 0; i < nr; i++) {
    run_row(&rows[i], 1);
    run_row(&rows[i], 0);
  }
  /* issue 12: `simulate sigma_b=0.5 --scheme accurate --t-end 1500` (default tol 1e-6 L0) is at rest within
   * 1e-7 of L* and gives its relaxation rate: against S3's (1 - s/E) alpha_1^2, 1% (the fit's window is the
   * linear regime; the accurate scheme's dL/dt noise, ~1e-8, sets its lower end) */
  {
    gp_model m;
    gp_params p;
    model_of("sigma_b=0.5", &m, &p);
    gp_stepper_opts o;
    gp_stepper_opts_init(&o);
    o.scheme = GP_SCHEME_ACCURATE;
    o.t_end = 1500;
    gp_stepper_traj tr;
    gp_stepper_traj_init(&tr);
    gp_stepper_expect ex;
    gp_stepper_summary s;
    int st = gp_stepper_run(&m, &o, &tr, NULL, NULL);
    if (!st)
      st = gp_trajectory_expect(&m, &ex);
    if (!st)
      st = gp_stepper_classify(&tr, &ex, &s);
    gp_stepper_traj_free(&tr);
    gp_relaxation rl;
    gp_closed_relaxation(&m.part[0], m.s, m.L0, 1, &rl);
    printf("accurate sigma_b = 0.5 to 1500: %s [%s], rate %.6g (S3 %.6g)\n", gp_outcome_name(s.regime),
           gp_evidence_name(s.evidence), s.relaxation_rate, -rl.rate);
    check(st == GP_OK && s.regime == GP_OUTCOME_REST, "accurate sigma_b = 0.5 to 1500 comes to rest");
    check(st == GP_OK && fabs(s.relaxation_rate + rl.rate) <= 0.01 * -rl.rate,
          "accurate sigma_b = 0.5 to 1500: relaxation rate within 1% of S3");
  }
  /* issue 12: the slowest rate of S1 is the active model's (0.01234), not the passive S3 (0.01204); checked
   * against the dense Galerkin spectrum (a different method from the 2x2 closed form expect.c uses), 1e-6 */
  {
    gp_model m;
    gp_params p;
    model_of("zeta=2 kappa=1", &m, &p);
    gp_stepper_expect ex;
    gp_trajectory_expect(&m, &ex);
    gp_spectrum_opts so;
    gp_spectrum_result r;
    gp_spectrum_opts_defaults(&so);
    so.solver = GP_SOLVER_DENSE;
    int st = gp_spectrum_compute(&m, &so, &r);
    gp_relaxation rl;
    gp_closed_relaxation(&m.part[0], m.s, m.L0, 1, &rl);
    printf("S1 mu_1 = %.10g (%s); dense spectrum %.10g; passive S3 %.10g\n", ex.mu1, ex.mu1_source,
           st ? NAN : -r.eig[0].re, -rl.rate);
    check(st == GP_OK && fabs(ex.mu1 + r.eig[0].re) <= 1e-6 * ex.mu1, "S1: mu_1 is the active spectrum's");
    check(fabs(ex.mu1 + rl.rate) > 0.02 * ex.mu1, "S1: mu_1 is not the passive S3 rate");
  }
  printf("%d passed, %d failed\n", passes, fails);
  return fails != 0;
}
