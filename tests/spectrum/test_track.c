/*
 * test_track.c - `gp_spectrum_track` against the 2x2 closed form of the
 * active model (rho_bc = rho0, one part), along kappa.
 *
 * Mode n has trace tr = a - kappa and determinant det = g (kappa + d0), with
 * g = P/G, d0 = D k^2/lambda*^2, a = -(P + c Q)/G - d0 (gp_spectrum.h), so
 *   crossing (tr = 0, complex there since det > 0): kappa = a;
 *   merge (tr^2 = 4 det):  kappa = a + 2 g +- 2 sqrt(g (a + g + d0)).
 * Checks: every tracked mode stays on one closed-form branch at every step
 * (matching by overlap, although the modes change rank along the way);
 * every event found is an analytic one of its type to 1e-10 in kappa; every
 * analytic event of a tracked mode inside the range is found.
 */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "growphase/gp_spectrum.h"
#include "model_helper.h"

#define NMODES 200

typedef struct an {
  double cross, merge[2];
} an;

static void analytic(const gp_model *m, int n, an *out) {
  double lam;
  gp_model_steady_stretch(m, 0, &lam);
  const gp_part *pt = &m->part[0];
  double k = n * M_PI / m->L0;
  double G = pt->gamma * lam + pt->eta * k * k / lam, P = pt->E * k * k / (lam * lam), Q = m->zeta * m->df0 * k;
  double c = m->rho0 * k / lam, d0 = m->D * k * k / (lam * lam), g = P / G;
  double a = -(P + c * Q) / G - d0;
  out->cross = a > 0 ? a : NAN;
  double h = g * (a + g + d0);
  out->merge[0] = h >= 0 ? a + 2 * g - 2 * sqrt(h) : NAN;
  out->merge[1] = h >= 0 ? a + 2 * g + 2 * sqrt(h) : NAN;
}

/* Closed-form branch (n, b) of eigenvalue mu at model mm, or -1. */
static int branch_of(const gp_model *mm, double re, double im, int *b) {
  for (int n = 1; n <= NMODES; n++) {
    double r[2], i[2];
    gp_spectrum_active_mode(mm, n, r, i);
    for (int j = 0; j < 2; j++)
      if (hypot(r[j] - re, i[j] - im) <= 1e-9 * fmax(hypot(re, im), 1e-3)) {
        *b = j;
        return n;
      }
  }
  return -1;
}

int main(void) {
  gp_params p;
  gp_params_init(&p);
  gp_params_assign(&p, "zeta=2");
  double v[30];
  for (int i = 0; i < 30; i++)
    v[i] = exp(log(1.0) + (log(0.01) - log(1.0)) * i / 29.0);
  gp_track_opts o;
  gp_track_opts_defaults(&o);
  o.nmodes = 6;
  gp_track_result r;
  int st = gp_spectrum_track(&p, GP_P_KAPPA, v, 30, &o, &r);
  if (st)
    printf("track: %s\n", gp_last_error());
  check_true("track runs", st == GP_OK && r.nsteps == 30);
  if (st)
    return check_summary();
  char what[240];
  /* each tracked mode on one branch n throughout */
  int nof[6];
  for (int j = 0; j < 6; j++) {
    int stay = 1, n0 = -1, b;
    for (int i = 0; i < r.nsteps; i++) {
      char kv[40];
      snprintf(kv, sizeof kv, "kappa=%.17g", v[i]);
      gp_model mm = make_model("zeta=2", kv, NULL);
      int n = branch_of(&mm, r.re[i * r.K + j], r.im[i * r.K + j], &b);
      if (i == 0)
        n0 = n;
      if (n != n0 || n < 0)
        stay = 0;
    }
    nof[j] = n0;
    snprintf(what, sizeof what, "tracked mode %d stays on closed-form mode n = %d at all 30 steps", j + 1, n0);
    check_true(what, stay);
  }
  /* every event is analytic */
  gp_model m = make_model("zeta=2", NULL); /* kappa does not enter a, g, d0 */
  int nmerge = 0, ncross = 0;
  for (int q = 0; q < r.nevents; q++) {
    const gp_track_event *e = &r.ev[q];
    double best = INFINITY, want = NAN;
    int bn = 0;
    for (int n = 1; n <= NMODES; n++) {
      an x;
      analytic(&m, n, &x);
      double c[2] = {e->type == GP_TRACK_CROSSING ? x.cross : x.merge[0],
                     e->type == GP_TRACK_CROSSING ? NAN : x.merge[1]};
      for (int k = 0; k < 2; k++)
        if (fabs(c[k] - e->param) < best)
          best = fabs(c[k] - e->param), want = c[k], bn = n;
    }
    snprintf(what, sizeof what,
             "%s of tracked mode %d at kappa = %.15g vs analytic (n = %d) %.15g: |diff| %.1e <= 1e-10",
             e->type == GP_TRACK_MERGE ? "merge" : "crossing", e->mode + 1, e->param, bn, want, best);
    check_true(what, best <= 1e-10);
    if (e->type == GP_TRACK_MERGE)
      nmerge++;
    else
      ncross++;
  }
  check_true("merges found", nmerge >= 3);
  check_true("crossings found", ncross >= 3);
  /* every analytic event of a tracked mode in (0.01, 1) is found */
  for (int j = 0; j < 6; j++) {
    if (nof[j] < 1)
      continue;
    an x;
    analytic(&m, nof[j], &x);
    double ks[3] = {x.cross, x.merge[0], x.merge[1]};
    for (int k = 0; k < 3; k++) {
      if (!(ks[k] > 0.01 && ks[k] < 1))
        continue;
      int found = 0;
      for (int q = 0; q < r.nevents; q++)
        if ((r.ev[q].type == GP_TRACK_CROSSING) == (k == 0) && fabs(r.ev[q].param - ks[k]) <= 1e-10)
          found = 1;
      snprintf(what, sizeof what, "analytic %s of n = %d at kappa = %.15g found", k ? "merge" : "crossing", nof[j],
               ks[k]);
      check_true(what, found);
    }
  }
  gp_track_result_free(&r);
  /* bad input */
  double bad[3] = {0.1, 0.2, 0.15};
  check_true("non-monotone grid refused", gp_spectrum_track(&p, GP_P_KAPPA, bad, 3, &o, &r) == GP_EINVAL);
  o.nmodes = 0;
  check_true("K = 0 refused", gp_spectrum_track(&p, GP_P_KAPPA, v, 30, &o, &r) == GP_EINVAL);
  return check_summary();
}
