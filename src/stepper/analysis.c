/*
 * analysis.c - what a trajectory L(t) did, and the evidence for it (the rules
 * are in gp_stepper.h): came to rest (within the trajectory's own error
 * estimate of L*, or an exponential tail of dL/dt at the slowest rate mu_1 of
 * the linearisation, pointing at L*), grows without bound (dL/dt settled at
 * its asymptote, or settled with L far beyond any steady size), oscillates
 * (dL/dt changes sign; period from the crossings, the trend of the swings
 * between them), or undecided by t_end, with the reason and an estimate of
 * the t_end that would decide.  Rates are fitted by least squares on
 * ln|dL/dt| where the approach has become linear; L - L0 ~ t^p is fitted
 * for growth (the threshold sigma_b = E has p ~ 1/2).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "growphase/gp_status.h"
#include "growphase/gp_stepper.h"

const char *gp_outcome_name(gp_outcome o) {
  switch (o) {
  case GP_OUTCOME_REST:
    return "comes to rest";
  case GP_OUTCOME_GROWS:
    return "grows without bound";
  case GP_OUTCOME_OSCILLATES:
    return "oscillates";
  case GP_OUTCOME_UNDECIDED:
    return "undecided by t_end";
  }
  return "?";
}

const char *gp_outcome_word(gp_outcome o) {
  switch (o) {
  case GP_OUTCOME_REST:
    return "rest";
  case GP_OUTCOME_GROWS:
    return "grows";
  case GP_OUTCOME_OSCILLATES:
    return "oscillates";
  case GP_OUTCOME_UNDECIDED:
    return "undecided";
  }
  return "?";
}

const char *gp_evidence_name(gp_evidence e) {
  switch (e) {
  case GP_EVIDENCE_NONE:
    return "none";
  case GP_EVIDENCE_WITHIN_ERROR:
    return "within_error_estimate";
  case GP_EVIDENCE_TAIL_RATE:
    return "tail_rate";
  case GP_EVIDENCE_TAIL_ALONE:
    return "tail_alone";
  case GP_EVIDENCE_ASYMPTOTE:
    return "asymptote";
  case GP_EVIDENCE_BEYOND_STEADY:
    return "beyond_steady";
  case GP_EVIDENCE_SETTLED_RISING:
    return "settled_rising";
  case GP_EVIDENCE_SIGN_CHANGES:
    return "sign_changes";
  }
  return "?";
}

const char *gp_amplitude_name(gp_amplitude a) {
  switch (a) {
  case GP_AMPLITUDE_UNKNOWN:
    return "unknown";
  case GP_AMPLITUDE_GROWS:
    return "grows";
  case GP_AMPLITUDE_DECAYS:
    return "decays";
  case GP_AMPLITUDE_SETTLED:
    return "settled";
  }
  return "?";
}

void gp_stepper_expect_init(gp_stepper_expect *e) {
  memset(e, 0, sizeof *e);
  e->steady_exists = e->steady_stable = -1;
  e->L_star = e->mu1 = e->growth_asymptote = NAN;
}

/* Least-squares slope of y on x over rows [a, b). */
static double slope(const double *x, const double *y, size_t a, size_t b) {
  double n = (double)(b - a), sx = 0, sy = 0;
  for (size_t i = a; i < b; i++) {
    sx += x[i];
    sy += y[i];
  }
  double mx = sx / n, my = sy / n, sxx = 0, sxy = 0;
  for (size_t i = a; i < b; i++) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  return sxx > 0 ? sxy / sxx : NAN;
}

int gp_stepper_analyse(const gp_stepper_traj *tr, gp_stepper_summary *sum) {
  return gp_stepper_classify(tr, NULL, sum);
}

/* Exponential fit of |dL/dt| on the rows whose |dL/dt| lies in [lo, hi]
 * (the first to the last such row, skipping the others).  Returns 1 and the
 * rate when the tail decays and its two halves agree to 10%. */
static int fit_tail(const double *t, const double *dL, size_t w0, size_t w1, double lo, double hi, double *rate,
                    double *spread, double win[2], int *nrows) {
  size_t m = w1 - w0, k = 0;
  double *x = malloc(m * sizeof *x), *y = malloc(m * sizeof *y);
  if (!x || !y) {
    free(x);
    free(y);
    return -1;
  }
  for (size_t i = w0; i < w1; i++) {
    double ad = fabs(dL[i]);
    if (ad > 0 && ad <= hi && ad >= lo) {
      x[k] = t[i];
      y[k] = log(ad);
      k++;
    }
  }
  int ok = 0;
  *nrows = (int)k;
  if (k >= 8) {
    size_t h = k / 2;
    double s_all = slope(x, y, 0, k), s1 = slope(x, y, 0, h), s2 = slope(x, y, h, k);
    if (s_all < 0 && s1 < 0 && s2 < 0 && fabs(s1 - s2) <= 0.1 * fabs(s_all)) {
      ok = 1;
      *rate = -s_all;
      *spread = fabs(s1 - s2) / fabs(s_all);
      win[0] = x[0];
      win[1] = x[k - 1];
    }
  }
  free(x);
  free(y);
  return ok;
}

int gp_stepper_classify(const gp_stepper_traj *tr, const gp_stepper_expect *ex, gp_stepper_summary *sum) {
  memset(sum, 0, sizeof *sum);
  sum->relaxation_rate = sum->growth_rate = sum->growth_exponent = sum->oscillation_period = NAN;
  sum->relaxation_window[0] = sum->relaxation_window[1] = NAN;
  sum->L_err = sum->L_star = sum->mu1 = sum->growth_asymptote = sum->deviation = NAN;
  sum->rate_ratio = sum->L_extrapolated = sum->tail_change = sum->amplitude_rate = sum->t_end_needed = NAN;
  sum->relaxation_linear = 0;
  sum->oscillation_decays = -1;
  sum->amplitude = GP_AMPLITUDE_UNKNOWN;
  sum->regime = GP_OUTCOME_UNDECIDED;
  sum->evidence = GP_EVIDENCE_NONE;
  size_t n = tr->n;
  if (n == 0)
    return gp_error(GP_EINVAL, "an empty trajectory cannot be classified");
  const double *t = tr->t, *L = tr->L, *dL = tr->dLdt;
  double tf = t[n - 1];
  sum->t_final = tf;
  sum->L_final = L[n - 1];
  sum->dLdt_final = dL[n - 1];
  if (ex) {
    sum->L_star = ex->L_star;
    sum->mu1 = ex->mu1 > 0 ? ex->mu1 : NAN;
    sum->growth_asymptote = ex->growth_asymptote > 0 ? ex->growth_asymptote : NAN;
    sum->deviation = L[n - 1] - ex->L_star;
  }
  if (n < 8) { /* too few rows to classify: undecided (lower --every) */
    snprintf(sum->reason, sizeof sum->reason, "%zu rows are too few to classify (8 at least): lower --every", n);
    return GP_OK;
  }
  /* tail: the last 30% of the rows */
  size_t a = (size_t)(0.7 * (double)n);
  if (n - a < 6)
    a = n - 6;
  /* the trajectory's own error estimate of L over the tail (accurate scheme: it met tol at every row) */
  double e_L = NAN;
  if (tr->L_err) {
    for (size_t i = a; i < n; i++)
      if (isfinite(tr->L_err[i]))
        e_L = isnan(e_L) ? tr->L_err[i] : fmax(e_L, tr->L_err[i]);
    if (isfinite(e_L) && isfinite(tr->tol))
      e_L = fmax(e_L, tr->tol);
  }
  sum->L_err = e_L;

  double maxd = 0, Lmax = 0;
  for (size_t i = 0; i < n; i++) {
    maxd = fmax(maxd, fabs(dL[i]));
    Lmax = fmax(Lmax, L[i]);
  }
  double tspan = tf - t[0];
  double floor_d = 1e-11 * Lmax / (tspan > 0 ? tspan : 1.0); /* rounding level of dL/dt */
  double thr = fmax(1e-6 * maxd, floor_d);
  /* noise of dL/dt over the tail (second differences; a smooth exponential tail has none to speak of):
   * the adaptive steps of the accurate scheme leave ~1e-8 in S3-like runs */
  double noise = 0;
  for (size_t i = a + 1; i + 1 < n; i++)
    noise = fmax(noise, 0.25 * fabs(dL[i - 1] - 2 * dL[i] + dL[i + 1]));

  /* sign changes of dL/dt above the noise threshold, and the swings of L between them */
  double *sw = malloc(n * sizeof *sw), *tsw = malloc(n * sizeof *tsw);
  if (!sw || !tsw) {
    free(sw);
    free(tsw);
    return gp_error(GP_ENOMEM, "no memory to classify %zu rows", n);
  }
  int sign = 0, nc = 0, nsw = 0;
  double tc_first = NAN, tc_last = NAN, Lc_prev = NAN;
  for (size_t i = 1; i < n; i++) {
    if (fabs(dL[i]) < thr)
      continue;
    int sg = dL[i] > 0 ? 1 : -1;
    if (sign != 0 && sg != sign) {
      double tc = t[i - 1] + (t[i] - t[i - 1]) * dL[i - 1] / (dL[i - 1] - dL[i]);
      if (!isfinite(tc))
        tc = t[i];
      double Lc = L[i];
      if (nc == 0)
        tc_first = tc;
      else {
        sw[nsw] = fabs(Lc - Lc_prev);
        tsw[nsw] = tc;
        nsw++;
      }
      tc_last = tc;
      Lc_prev = Lc;
      nc++;
    }
    sign = sg;
  }
  sum->crossings = nc;
  double swing_last = nsw ? sw[nsw - 1] : NAN;
  double tc_from = tc_first;
  if (nc >= 3) {
    /* the period over the later half of the crossings, an even number of half-periods (two at least):
     * a trajectory still on its way to its orbit changes its period (S3 to t = 400: 27.6 over all the
     * crossings, 25.9 over the later half, 26.02 on the orbit it settles onto) */
    int c0 = (nc - 1) / 2;
    if ((nc - 1 - c0) % 2)
      c0--;
    tc_from = c0 == 0 ? tc_first : tsw[c0 - 1];
    sum->oscillation_period = 2.0 * (tc_last - tc_from) / (nc - 1 - c0);
    if (nsw >= 3) {
      /* ln(swing) against time over the later half of the swings (3 at least) */
      int k0 = nsw / 2;
      if (nsw - k0 < 3)
        k0 = nsw - 3;
      double *ls = malloc((size_t)nsw * sizeof *ls);
      if (!ls) {
        free(sw);
        free(tsw);
        return gp_error(GP_ENOMEM, "no memory to classify %zu rows", n);
      }
      int okl = 1;
      for (int k = 0; k < nsw; k++) {
        if (!(sw[k] > 0))
          okl = 0;
        ls[k] = okl ? log(sw[k]) : 0;
      }
      if (okl) {
        sum->amplitude_rate = slope(tsw, ls, (size_t)k0, (size_t)nsw);
        double per = sum->amplitude_rate * sum->oscillation_period; /* ln change a period */
        sum->amplitude = per > 0.05 ? GP_AMPLITUDE_GROWS : per < -0.05 ? GP_AMPLITUDE_DECAYS : GP_AMPLITUDE_SETTLED;
      }
      free(ls);
      sum->oscillation_decays = sum->amplitude == GP_AMPLITUDE_UNKNOWN ? -1 : sum->amplitude == GP_AMPLITUDE_DECAYS;
    }
  }
  free(sw);
  free(tsw);

  /* sign changes whose swings of L stay within the trajectory's error estimate (or rounding) are noise, not an
   * oscillation: the accurate scheme's adaptive steps leave ~1e-8 in dL/dt of a tissue at rest */
  int noise_crossings = nc >= 3 && !(swing_last > fmax(isfinite(e_L) ? 10 * e_L : 0, 1e-9 * L[n - 1]));
  double dl_a = dL[a], dl_b = dL[n - 1];
  sum->tail_change = fabs(dl_b) > 0 ? (dl_b - dl_a) / fabs(dl_b) : NAN;

  /* exponential tail: the window where |dL/dt| <= 1e-4 max (the linear regime: at 1e-2 the nonlinear
   * approach biases the rate by 2%), above the rounding floor and the noise */
  int have_fit = 0;
  double spread = NAN;
  if (nc < 3 || noise_crossings || sum->amplitude == GP_AMPLITUDE_DECAYS) {
    double hi = 1e-4 * maxd, lo = fmax(1e4 * floor_d, 100 * noise);
    size_t w0 = n, w1 = n;
    for (size_t i = 0; i < n; i++) {
      double ad = fabs(dL[i]);
      if (ad <= hi && ad >= lo && t[i] > 0) {
        if (w0 == n)
          w0 = i;
        w1 = i + 1;
      }
    }
    int rows = 0, linear = 1;
    int f = w0 < n ? fit_tail(t, dL, w0, w1, lo, hi, &sum->relaxation_rate, &spread, sum->relaxation_window, &rows) : 0;
    if (f < 0)
      return gp_error(GP_ENOMEM, "no memory to fit %zu rows", n);
    if (!f) { /* not yet in the linear regime: the last 30% of the rows */
      linear = 0;
      f = fit_tail(t, dL, a, n, fmax(floor_d, 100 * noise), INFINITY, &sum->relaxation_rate, &spread,
                   sum->relaxation_window, &rows);
      if (f < 0)
        return gp_error(GP_ENOMEM, "no memory to fit %zu rows", n);
    }
    have_fit = f == 1;
    if (!have_fit)
      sum->relaxation_rate = NAN;
    else {
      /* linear enough also when the halves' rates agree to 3%: the local rate still drifting towards its
       * linear value shows as a difference between them, 1.8-2.7 times smaller than the bias, so 3% keeps
       * the bias under 10% (S1: 4.4% at t_end = 200 with the rate 12% high; 1.0% at t_end = 400, 1.4%
       * high; FEniCS imposed-determinate to t = 300: 2.3%, 4.2% high) */
      sum->relaxation_linear = linear || spread <= 0.03;
      sum->L_extrapolated = L[n - 1] + dl_b / sum->relaxation_rate;
      if (isfinite(sum->mu1))
        sum->rate_ratio = sum->relaxation_rate / sum->mu1;
    }
  }

  double Ls = sum->L_star, mu = sum->mu1, A = sum->growth_asymptote;
  int refs = ex && (isfinite(Ls) || isfinite(mu) || isfinite(A) || ex->steady_exists >= 0);
  char *why = sum->reason;
  size_t wz = sizeof sum->reason;

  /* ---- oscillates */
  if (nc >= 3 && !noise_crossings && !(sum->amplitude == GP_AMPLITUDE_DECAYS && swing_last < 1e-4 * L[n - 1])) {
    sum->regime = GP_OUTCOME_OSCILLATES;
    sum->evidence = GP_EVIDENCE_SIGN_CHANGES;
    snprintf(why, wz, "dL/dt changes sign %d times; period %.4g (t >= %.4g); amplitude %s (%+.3g a period)", nc,
             sum->oscillation_period, tc_from, gp_amplitude_name(sum->amplitude),
             isfinite(sum->amplitude_rate) ? sum->amplitude_rate * sum->oscillation_period : NAN);
    goto growth_fit;
  }

  /* ---- comes to rest, within the trajectory's own error estimate */
  if (ex && isfinite(Ls) && ex->steady_stable != 0 && isfinite(e_L)) {
    size_t b0 = n - (n / 10 > 3 ? n / 10 : 3);
    int within = 1;
    for (size_t i = b0; i < n; i++)
      if (!(fabs(L[i] - Ls) <= e_L))
        within = 0;
    if (within) {
      sum->regime = GP_OUTCOME_REST;
      sum->evidence = GP_EVIDENCE_WITHIN_ERROR;
      snprintf(why, wz,
               "|L - L*| <= %.3g (the trajectory's error estimate) over t in [%g, %g]; L - L* = %.3g at the end", e_L,
               t[b0], tf, L[n - 1] - Ls);
      goto growth_fit;
    }
  }
  /* ---- comes to rest, an exponential tail at the slowest rate, pointing at L* */
  if (have_fit && ex && isfinite(Ls) && ex->steady_stable != 0) {
    double gap = Ls - L[n - 1], pred = isfinite(mu) ? dl_b / mu : dl_b / sum->relaxation_rate;
    double slack = isfinite(e_L) ? e_L : 0;
    int rate_ok = isfinite(mu) ? (sum->relaxation_linear ? fabs(sum->rate_ratio - 1) <= 0.1
                                                         : sum->rate_ratio >= 0.9 && sum->rate_ratio <= 1.5)
                               : sum->relaxation_linear;
    int gap_ok = isfinite(mu) ? fabs(gap - pred) <= 0.2 * fabs(gap) + slack
                              : fabs(sum->L_extrapolated - Ls) <= 1e-3 * fabs(Ls - L[0]) + slack;
    if (rate_ok && gap_ok) {
      sum->regime = GP_OUTCOME_REST;
      sum->evidence = GP_EVIDENCE_TAIL_RATE;
      if (isfinite(mu))
        snprintf(why, wz,
                 "exponential tail at rate %.4g = %.3f mu_1 (mu_1 = %.4g, %s regime); L* - L = %.3g against "
                 "(dL/dt)/mu_1 = %.3g",
                 sum->relaxation_rate, sum->rate_ratio, mu, sum->relaxation_linear ? "linear" : "nonlinear", gap, pred);
      else
        snprintf(why, wz, "linear exponential tail at rate %.4g extrapolates to %.8g, L* = %.8g", sum->relaxation_rate,
                 sum->L_extrapolated, Ls);
      goto growth_fit;
    }
  }
  /* ---- comes to rest, from the trajectory alone (no steady size known) */
  if (have_fit && sum->relaxation_linear && (!ex || (isnan(Ls) && ex->steady_exists != 0)) &&
      fabs(dl_b) / sum->relaxation_rate <= 1e-4 * L[n - 1]) {
    sum->regime = GP_OUTCOME_REST;
    sum->evidence = GP_EVIDENCE_TAIL_ALONE;
    snprintf(why, wz, "linear exponential tail at rate %.4g; the remaining change (dL/dt)/rate = %.3g < 1e-4 L",
             sum->relaxation_rate, fabs(dl_b) / sum->relaxation_rate);
    goto growth_fit;
  }
  /* ---- grows without bound */
  {
    int settled = dl_b > thr && fabs(dl_b - dl_a) <= 0.02 * fabs(dl_b) && L[n - 1] > L[0];
    if (settled && isfinite(A) && fabs(dl_b - A) <= 0.02 * A) {
      sum->regime = GP_OUTCOME_GROWS;
      sum->evidence = GP_EVIDENCE_ASYMPTOTE;
      sum->growth_rate = dl_b;
      snprintf(why, wz, "dL/dt = %.6g has settled (%+.2g%% over the last 30%% of rows) at its asymptote %.6g (%+.2g%%)",
               dl_b, 100 * sum->tail_change, A, 100 * (dl_b - A) / A);
      goto growth_fit;
    }
    int beyond = ex && (ex->steady_exists == 0 || (isfinite(Ls) && L[n - 1] >= 3 * Ls));
    if (settled && dl_b >= 0.995 * dl_a && beyond) {
      sum->regime = GP_OUTCOME_GROWS;
      sum->evidence = GP_EVIDENCE_BEYOND_STEADY;
      sum->growth_rate = dl_b;
      if (ex->steady_exists == 0)
        snprintf(why, wz, "dL/dt = %.6g has settled (%+.2g%% over the last 30%% of rows) and no steady state exists",
                 dl_b, 100 * sum->tail_change);
      else
        snprintf(why, wz, "dL/dt = %.6g has settled (%+.2g%%) with L = %.6g beyond 3 L* = %.6g", dl_b,
                 100 * sum->tail_change, L[n - 1], 3 * Ls);
      goto growth_fit;
    }
    /* without references a very slow approach to a distant L* (mu t << 1) looks the same as growth, except for
     * its falling dL/dt: settled to 0.2%, falling by less than 0.1% (remeshing leaves ~1e-5 of noise) */
    if (!refs && settled && fabs(dl_b - dl_a) <= 2e-3 * fabs(dl_b) && dl_b >= (1 - 1e-3) * dl_a &&
        L[n - 1] > 3 * L[0]) {
      sum->regime = GP_OUTCOME_GROWS;
      sum->evidence = GP_EVIDENCE_SETTLED_RISING;
      sum->growth_rate = dl_b;
      snprintf(why, wz, "dL/dt = %.6g has settled (%+.2g%%), not falling, with L = %.6g > 3 L(0)", dl_b,
               100 * sum->tail_change, L[n - 1]);
      goto growth_fit;
    }
  }
  /* ---- undecided: say why, and how long a run would decide */
  {
    double need = 2 * tf;
    int k = 0;
    if (ex && isfinite(Ls) && ex->steady_stable != 0 && isfinite(mu) && (Ls - L[n - 1]) * dl_b > 0) {
      /* approaching L*: the tail is linear once |dL/dt| < 1e-4 of its largest, about ln(...)/mu_1 later */
      double lr = fabs(dl_b) > 1e-4 * maxd ? log(fabs(dl_b) / (1e-4 * maxd)) / mu : 0;
      need = fmax(1.5 * tf, (tf + lr) / 0.7);
      k = snprintf(
          why, wz, "L = %.6g is still approaching L* = %.6g (dL/dt = %.3g); the tail %s the slowest rate mu_1 = %.4g",
          L[n - 1], Ls, dl_b,
          have_fit
              ? (sum->rate_ratio > 1.5 || sum->rate_ratio < 0.9 ? "decays at a rate unlike" : "is not yet linear at")
              : "is not yet exponential at",
          mu);
      if (have_fit && k > 0 && (size_t)k < wz)
        k += snprintf(why + k, wz - (size_t)k, " (fitted %.4g)", sum->relaxation_rate);
    } else if (dl_b > thr && isfinite(A)) {
      snprintf(why, wz, "dL/dt = %.6g has not settled at its asymptote %.6g (%+.2g%%; %+.2g%% over the last 30%%)",
               dl_b, A, 100 * (dl_b - A) / A, 100 * sum->tail_change);
    } else if (ex && ex->steady_exists == 0 && dl_b > 0 && dl_b < 0.995 * dl_a) {
      need = NAN;
      snprintf(why, wz,
               "no steady state exists, but dL/dt = %.3g keeps falling (%+.2g%% over the last 30%% of rows) without "
               "settling: slow growth or a late stop cannot be told from the trajectory (no t_end decides it)",
               dl_b, 100 * sum->tail_change);
    } else if (ex && ex->steady_stable == 0 && isfinite(Ls)) {
      snprintf(why, wz,
               "the steady state L* = %.6g is unstable and L = %.6g has neither settled nor left it far behind", Ls,
               L[n - 1]);
    } else if (!ex) {
      snprintf(why, wz, "no reference (L*, mu_1, asymptote) was given and the trajectory alone does not decide");
    } else {
      snprintf(why, wz,
               "neither an exponential tail, nor a settled dL/dt (%+.2g%% over the last 30%% of rows), nor "
               "3 sign changes",
               100 * sum->tail_change);
    }
    sum->t_end_needed = need;
  }

growth_fit:
  if (sum->regime == GP_OUTCOME_GROWS || sum->regime == GP_OUTCOME_UNDECIDED) {
    /* L - L0 ~ t^p over the second half */
    size_t b0 = n / 2;
    double *lx = malloc((n - b0) * sizeof *lx), *ly = malloc((n - b0) * sizeof *ly);
    if (!lx || !ly) {
      free(lx);
      free(ly);
      return gp_error(GP_ENOMEM, "no memory to fit %zu rows", n - b0);
    }
    size_t m = 0;
    for (size_t i = b0; i < n; i++) {
      double g = L[i] - L[0];
      if (g > 0 && t[i] > 0) {
        lx[m] = log(t[i]);
        ly[m] = log(g);
        m++;
      }
    }
    if (m >= 4)
      sum->growth_exponent = slope(lx, ly, 0, m);
    free(lx);
    free(ly);
  }
  return GP_OK;
}
