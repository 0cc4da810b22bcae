/*
 * validate.c - another solver's trajectory judged against what growphase
 * predicts for a scene (the claims and tolerances are in gp_scene.h).  Each
 * claim says HOLDS or FAILS only with evidence, and CANNOT_TELL, with the
 * reason, when the trajectory cannot judge it: a steady size is extrapolated
 * from the tail with the fitted rate and with the model's slowest rate mu_1,
 * and the difference of the two is the extrapolation's error, so a tail that
 * is not yet linear widens the error instead of failing the claim.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "growphase/gp_closed.h"
#include "growphase/gp_model.h"
#include "growphase/gp_scene.h"
#include "growphase/gp_status.h"
#include "growphase/gp_stepper.h"

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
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

/* A claim judged from |difference| against tol, with `err` the error of the comparison itself:
 * HOLDS if |d| + err <= tol, FAILS if |d| - err > tol, else CANNOT_TELL. */
static gp_check *add(gp_validation *v, const char *name, double exp, double obs, double tol, double err,
                     const char *reason) {
  gp_check *k = &v->check[v->n++];
  snprintf(k->name, sizeof k->name, "%s", name);
  k->expected = exp;
  k->observed = obs;
  k->difference = (obs - exp) / (fabs(exp) > 0 ? fabs(exp) : 1.0);
  k->tolerance = tol;
  k->error = err;
  double e = isfinite(err) ? err : 0;
  if (!isfinite(k->difference))
    k->verdict = GP_VERDICT_CANNOT_TELL;
  else if (fabs(k->difference) + e <= tol)
    k->verdict = GP_VERDICT_HOLDS;
  else if (fabs(k->difference) - e > tol)
    k->verdict = GP_VERDICT_FAILS;
  else
    k->verdict = GP_VERDICT_CANNOT_TELL;
  snprintf(k->reason, sizeof k->reason, "%s", reason);
  return k;
}

static gp_check *untold(gp_validation *v, const char *name, double exp, double obs, double tol, const char *reason) {
  gp_check *k = add(v, name, exp, obs, tol, NAN, reason);
  k->verdict = GP_VERDICT_CANNOT_TELL;
  return k;
}

int gp_validate_trajectory(const gp_scene *sc, const gp_stepper_traj *obs, gp_validation *v) {
  return gp_validate_trajectory_progress(sc, obs, NULL, v);
}

int gp_validate_trajectory_progress(const gp_scene *sc, const gp_stepper_traj *obs, gp_progress_hook *progress,
                                    gp_validation *v) {
  memset(v, 0, sizeof *v);
  v->verdict = GP_VERDICT_CANNOT_TELL;
  if (obs->n < 3)
    return gp_error(GP_EINVAL, "validate: a trajectory needs at least 3 rows (has %zu)", obs->n);
  gp_params p = sc->params;
  gp_model m;
  int st = gp_model_from_params(&p, &m, 1, 0);
  if (st)
    return st;
  size_t n = obs->n;
  if (m.nparts == 2 && !(obs->L_l && obs->L_r && isfinite(obs->L_l[n - 1]) && isfinite(obs->L_r[n - 1])))
    return gp_error(GP_EINVAL, "validate: scene %s is a two-part tissue: the trajectory needs columns L_l and L_r",
                    sc->name);
  v->rows = n;
  v->t_first = obs->t[0];
  v->t_last = obs->t[n - 1];
  /* growphase's own prediction: the accurate scheme over the file's time span, to 1e-5 of the trajectory's
   * largest L (absolute): 200 times inside the trajectory claim's 2e-3 relative where L is largest (and inside
   * it wherever L > L_max/200); the scheme's default, 1e-6 L0, made S2 to t = 100 (L = 544) take > 500 s */
  double t_end = obs->t[n - 1], Lmax = 0;
  for (size_t i = 0; i < n; i++)
    Lmax = fmax(Lmax, obs->L[i]);
  gp_stepper_opts so;
  gp_stepper_opts_init(&so);
  so.scheme = GP_SCHEME_ACCURATE;
  so.t_end = t_end;
  so.every = t_end / 2000;
  so.tol = 1e-5 * fmax(Lmax, m.L0);
  so.progress = progress;
  gp_stepper_traj ref;
  gp_stepper_traj_init(&ref);
  double t0 = now();
  st = gp_stepper_run(&m, &so, &ref, NULL, NULL);
  v->seconds = now() - t0;
  if (st) {
    gp_stepper_traj_free(&ref);
    return st;
  }
  char how[192];
  /* trajectory */
  {
    double worst = -1;
    size_t wi = 0;
    for (size_t i = 0; i < n; i++) {
      double Lg = interp(ref.t, ref.L, ref.n, obs->t[i]);
      double e = fabs(obs->L[i] - Lg) / Lg;
      if (e > worst) {
        worst = e;
        wi = i;
      }
    }
    double Lg = interp(ref.t, ref.L, ref.n, obs->t[wi]);
    snprintf(how, sizeof how, "max over %zu rows of |L - L_growphase|/L_growphase (worst at t = %g)", n, obs->t[wi]);
    add(v, "trajectory L(t)", Lg, obs->L[wi], 2e-3, so.tol / Lg, how);
  }
  gp_stepper_expect ex;
  gp_stepper_summary s;
  if ((st = gp_trajectory_expect(&m, &ex)) || (st = gp_stepper_classify(obs, &ex, &s))) {
    gp_stepper_traj_free(&ref);
    return st;
  }
  gp_regime g = gp_model_regime(&m, NULL, NULL);
  double Le = obs->L[n - 1], dLe = obs->dLdt[n - 1];
  if (g == GP_REGIME_DETERMINATE && isfinite(ex.L_star)) {
    double Ls = ex.L_star, r = s.relaxation_rate, mu = ex.mu1;
    if (s.regime == GP_OUTCOME_GROWS)
      add(v, "steady size L*", Ls, Le, 1e-2, 0, "the trajectory grows without bound (L > 3 L*, dL/dt settled)");
    else if (!isfinite(r))
      untold(v, "steady size L*", Ls, Le, 1e-2,
             "cannot tell: the trajectory ends before its approach is exponential (run it longer)");
    else {
      double x_fit = Le + dLe / r, x_mu = isfinite(mu) ? Le + dLe / mu : NAN;
      double x = s.relaxation_linear || !isfinite(x_mu) ? x_fit : x_mu;
      /* the extrapolation's error: the two extrapolations' difference (in the linear regime they agree), or the
       * whole extrapolated step when the tail is not linear and no mu_1 is known */
      double err = isfinite(x_mu) ? fabs(x_fit - x_mu) : s.relaxation_linear ? 0 : fabs(dLe / r);
      snprintf(
          how, sizeof how,
          "closed form; observed: L_end + (dL/dt)_end/rate, rate %s %.4g (the %s tail's fit %.4g): "
          "extrapolation error %.2g",
          s.relaxation_linear || !isfinite(x_mu) ? "fitted" : "mu_1 =", s.relaxation_linear || !isfinite(x_mu) ? r : mu,
          s.relaxation_linear ? "linear" : "not yet linear", r, err);
      gp_check *k = add(v, "steady size L*", Ls, x, 1e-2, err / Ls, how);
      if (k->verdict == GP_VERDICT_CANNOT_TELL) {
        size_t z = strlen(k->reason);
        snprintf(k->reason + z, sizeof k->reason - z, "; cannot tell: run it longer");
      }
    }
    if (!isfinite(r))
      untold(v, "approach rate", mu, NAN, 0.1, "cannot tell: no exponential tail in the trajectory (run it longer)");
    else if (!s.relaxation_linear)
      untold(v, "approach rate", mu, r, 0.1,
             "cannot tell: the tail's rate still drifts (its halves differ by > 3%): not yet linear (run it longer)");
    else if (!isfinite(mu))
      untold(v, "approach rate", mu, r, 0.1, "cannot tell: the model's slowest rate is not known here");
    else {
      snprintf(how, sizeof how, "slowest rate mu_1 (%s); observed: fitted exponential tail (linear regime)",
               ex.mu1_source);
      add(v, "approach rate", mu, r, 0.1, NAN, how);
    }
  } else if (g == GP_REGIME_INDETERMINATE || g == GP_REGIME_THRESHOLD || g == GP_REGIME_MIXED) {
    double expct;
    const char *w;
    if (m.drive == GP_DRIVE_IMPOSED && m.nparts == 1 && g == GP_REGIME_INDETERMINATE) {
      expct = 2 * (m.s - m.part[0].E) / m.part[0].Z * tanh(0.5 * Le / m.part[0].ell);
      w = "2(s - E)/Z tanh(L/2 ell) at the final L (exact on the growing branch)";
    } else {
      expct = ref.dLdt[ref.n - 1];
      w = "growphase's accurate trajectory at t_end";
    }
    add(v, "growth rate", expct, dLe, 2e-2, NAN, w);
  }
  if (m.nparts == 2) {
    double fo = obs->L_l[n - 1] / obs->L[n - 1];
    double fg = ref.L_l[ref.n - 1] / ref.L[ref.n - 1];
    add(v, "fraction L_l/L", fg, fo, 2e-3, so.tol / ref.L[ref.n - 1], "growphase's accurate trajectory at t_end");
    gp_two_part tp;
    if (gp_closed_two_part(&m.part[0], &m.part[1], m.s, 1e6, 1e6, NAN, &tp) == GP_OK && tp.valid) {
      gp_check *k = add(v, "asymptotic fraction", tp.fraction_l, fo, 0, NAN,
                        "closed form (S6), reached as L_a/ell_a -> infinity: informational");
      k->verdict = GP_VERDICT_INFO;
    }
  }
  gp_stepper_traj_free(&ref);
  for (int i = 0; i < v->n; i++) {
    v->fails += v->check[i].verdict == GP_VERDICT_FAILS;
    v->untold += v->check[i].verdict == GP_VERDICT_CANNOT_TELL;
  }
  v->verdict = v->fails ? GP_VERDICT_FAILS : v->untold ? GP_VERDICT_CANNOT_TELL : GP_VERDICT_HOLDS;
  return GP_OK;
}
