/*
 * analysis.c - what a trajectory L(t) did: came to rest (exponential tail of
 * dL/dt, its rate fitted by least squares on ln|dL/dt| where the approach has
 * become linear), grows without bound (dL/dt settled to a positive constant),
 * oscillates (dL/dt changes sign; period from the crossings, decay from the
 * swings between them), or undecided by t_end (e.g. the threshold sigma_b = E,
 * where L - L0 ~ t^p is fitted instead).
 */
#include <math.h>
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
  memset(sum, 0, sizeof *sum);
  sum->relaxation_rate = sum->growth_rate = sum->growth_exponent = sum->oscillation_period = NAN;
  sum->relaxation_window[0] = sum->relaxation_window[1] = NAN;
  sum->relaxation_linear = 0;
  sum->oscillation_decays = -1;
  sum->regime = GP_OUTCOME_UNDECIDED;
  size_t n = tr->n;
  if (n == 0)
    return gp_error(GP_EINVAL, "an empty trajectory cannot be classified");
  sum->L_final = tr->L[n - 1];
  sum->dLdt_final = tr->dLdt[n - 1];
  if (n < 8) /* too few rows to classify: undecided (lower --every) */
    return GP_OK;
  const double *t = tr->t, *L = tr->L, *dL = tr->dLdt;
  sum->L_final = L[n - 1];
  sum->dLdt_final = dL[n - 1];
  double maxd = 0, Lmax = 0;
  for (size_t i = 0; i < n; i++) {
    maxd = fmax(maxd, fabs(dL[i]));
    Lmax = fmax(Lmax, L[i]);
  }
  double tspan = t[n - 1] - t[0];
  double floor_d = 1e-11 * Lmax / (tspan > 0 ? tspan : 1.0); /* rounding level of dL/dt */
  double thr = fmax(1e-6 * maxd, floor_d);

  /* sign changes of dL/dt above the noise threshold, and the swings of L between them */
  int sign = 0, nc = 0;
  double tc_first = NAN, tc_last = NAN, Lc_prev = NAN, swing_first = NAN, swing_last = NAN;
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
        double sw = fabs(Lc - Lc_prev);
        if (nc == 1)
          swing_first = sw;
        swing_last = sw;
      }
      tc_last = tc;
      Lc_prev = Lc;
      nc++;
    }
    sign = sg;
  }
  sum->crossings = nc;
  if (nc >= 3) {
    sum->oscillation_period = 2.0 * (tc_last - tc_first) / (nc - 1);
    if (nc >= 4)
      sum->oscillation_decays = swing_last < 0.95 * swing_first ? 1 : 0;
  }

  /* tail: the last 30% of the rows */
  size_t a = (size_t)(0.7 * (double)n);
  if (n - a < 6)
    a = n - 6;
  double dl_a = dL[a], dl_b = dL[n - 1];

  if (nc >= 3 && !(sum->oscillation_decays == 1 && swing_last < 1e-4 * L[n - 1])) {
    sum->regime = GP_OUTCOME_OSCILLATES;
  } else if (dl_b > thr && fabs(dl_b - dl_a) <= 0.02 * fabs(dl_b) && L[n - 1] > L[0]) {
    sum->regime = GP_OUTCOME_GROWS;
    sum->growth_rate = dl_b;
  } else {
    /* exponential approach: window where |dL/dt| <= 1e-4 max (the linear regime: at 1e-2 the
     * nonlinear approach biases the rate by 2%), above the rounding floor */
    double hi = 1e-4 * maxd, lo = 1e4 * floor_d;
    size_t w0 = n, w1 = n;
    for (size_t i = 0; i < n; i++) {
      double ad = fabs(dL[i]);
      if (ad <= hi && ad >= lo && t[i] > 0) {
        if (w0 == n)
          w0 = i;
        w1 = i + 1;
      }
    }
    int linear = 1;
    if (w0 == n || w1 - w0 < 8) {
      w0 = a;
      w1 = n;
      linear = 0;
    }
    size_t m = w1 - w0;
    double *lg = malloc(m * sizeof *lg);
    if (!lg)
      return gp_error(GP_ENOMEM, "no memory to fit %zu rows", m);
    int ok = 1;
    for (size_t i = w0; i < w1; i++) {
      if (!(fabs(dL[i]) > 0)) {
        ok = 0;
        break;
      }
      lg[i - w0] = log(fabs(dL[i]));
    }
    if (ok && m >= 8) {
      size_t h = m / 2;
      double s_all = slope(t + w0, lg, 0, m);
      double s1 = slope(t + w0, lg, 0, h), s2 = slope(t + w0, lg, h, m);
      if (s_all < 0 && s1 < 0 && s2 < 0 && fabs(s1 - s2) <= 0.1 * fabs(s_all)) {
        sum->regime = GP_OUTCOME_REST;
        sum->relaxation_rate = -s_all;
        sum->relaxation_window[0] = t[w0];
        sum->relaxation_window[1] = t[w1 - 1];
        /* linear enough also when the halves' rates agree to 3%: the local rate still drifting
         * towards its linear value shows as a difference between them, 1.8-2.7 times smaller than
         * the bias, so 3% keeps the bias under the 10% validate allows (S1: 4.4% at t_end = 200
         * with the rate 12% high; 1.0% at t_end = 400, 1.4% high; FEniCS imposed-determinate to
         * t = 300: 2.3%, 4.2% high) */
        sum->relaxation_linear = linear || fabs(s1 - s2) <= 0.03 * fabs(s_all);
      }
    }
    free(lg);
  }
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
