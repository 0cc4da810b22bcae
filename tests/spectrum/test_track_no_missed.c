/*
 * test_track_no_missed.c - spectrum.track_no_missed: track's events against
 * a brute-force scan on paths through the stability map.  rho_bc = rho0: the
 * reference is the 2x2 closed form of every mode n = 1..20 (the number of
 * eigenvalues with re > 0) at 200 parameter values per path, independent of
 * the pencil; rho_bc = neumann: the dense cosine pencil (track's own
 * discretisation with --basis 48, forced: the default is the dispersion
 * relation, tested in test_track_neumann.c) at 200 values, so the test
 * checks the continuation, not the discretisation.  Every interval of the fine scan in
 * which the count changes must hold a crossing event of track (run on only
 * 8 steps per path, following K = 6 modes), within one fine step: zero
 * missed changes of stability.  The located crossing must also have
 * |re| <= 1e-8 (located to 1e-10 in the parameter or better).
 *
 * Towards c = zeta f(rho0)/E -> 1 (rho_bc = rho0, `exact_path`): the unstable
 * band of the 2x2 systems reaches n ~ 14/(1 - c) (n = 528 at zeta = 3.9,
 * kappa = 0.1), so the reference counts every mode n = 1..NREF = 20000 at
 * 200 values, with the 2x2 matrix of MODEL.md written out here and its
 * eigenvalues from the complex quadratic formula (not the library's formula
 * or its mode bound).  Checks, per path: in every fine interval the changes
 * of the unstable count and of the complex-pair count equal the sums of
 * track's events there (a crossing moves a pair: +-2; a merge +-1) - zero
 * missed, none spurious; every event of mode n has this test's tr_n
 * (crossing) or tr_n^2 - 4 det_n (merge) change sign across
 * param -+ 1e-10 max(1, |param|) (located to 1e-10 in the parameter, with
 * the right mode index) and a crossing's frequency equals sqrt(det_n) there
 * to 1e-8 relative (sqrt(det) varies by O(1) per unit of the parameter, so an
 * error of 1e-10 in the parameter moves it by ~1e-10).
 */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "track_grid.h"
#include "growphase/gp_params.h"
#include "growphase/gp_status.h"
#include "growphase/gp_spectrum.h"

enum { NF = 200 };

static int count_rho0(const gp_model *m) {
  int c = 0;
  for (int n = 1; n <= 20; n++) {
    double re[2], im[2];
    gp_spectrum_active_mode(m, n, re, im);
    c += (re[0] > 0) + (re[1] > 0);
  }
  return c;
}

static int count_neumann(const gp_model *m) {
  int dim;
  gp_spectrum_system_dim(m, GP_BASIS_COSINE, 48, &dim);
  gp_spectrum_system *s = gp_spectrum_system_alloc(dim);
  gp_spectrum_eig *e = malloc((size_t)dim * sizeof *e);
  int n = 0, c = 0;
  if (!gp_spectrum_assemble(m, GP_BASIS_COSINE, 48, s) && !gp_spectrum_solve_dense(s, 40, e, &n))
    for (int j = 0; j < n; j++)
      c += e[j].re > 0;
  gp_spectrum_system_free(s);
  free(e);
  return c;
}

static void path(const char *name, const char *fixed, const char *rho_bc, const char *vary, double a, double b) {
  gp_params p;
  gp_track_result r;
  double v[8];
  int id;
  char what[300];
  /* neumann: the pencil path (--basis 48), whose continuation this scan checks; the default (the dispersion
   * relation, count.c) is checked against the poly pencil in spectrum.track_neumann */
  int st = track_grid8(&p, fixed, rho_bc, vary, a, b, strstr(rho_bc, "neumann") != NULL, &id, v, &r);
  snprintf(what, sizeof what, "%s: track ran", name);
  check_true(what, st == GP_OK);
  if (st)
    return;
  int neu = strstr(rho_bc, "neumann") != NULL, missed = 0, changes = 0, prev = -1;
  double h = (b - a) / (NF - 1), xprev = a;
  for (int i = 0; i < NF; i++) {
    double x = a + h * i;
    char asg[80];
    snprintf(asg, sizeof asg, "%s=%.17g", vary, x);
    gp_params q = p;
    gp_params_assign(&q, asg);
    gp_model m;
    gp_model_from_params(&q, &m, 1, 0);
    int c = neu ? count_neumann(&m) : count_rho0(&m);
    if (i > 0 && c != prev) {
      changes++;
      int found = 0;
      for (int k = 0; k < r.nevents; k++)
        if (r.ev[k].type == GP_TRACK_CROSSING && r.ev[k].param >= xprev - h && r.ev[k].param <= x + h &&
            fabs(r.ev[k].re) <= 1e-8)
          found = 1;
      if (!found) {
        missed++;
        printf("FAIL detail: %s: the count goes %d -> %d in [%.10g, %.10g] and track has no crossing there\n", name,
               prev, c, xprev, x);
      }
    }
    prev = c, xprev = x;
  }
  snprintf(what, sizeof what, "%s: %d changes of the unstable count in the fine scan, %d missed by track (%d events)",
           name, changes, missed, r.nevents);
  check_true(what, missed == 0);
  gp_track_result_free(&r);
}

enum { NREF = 20000 };

/* Mode n of MODEL.md's 2x2 system at model m: trace, determinant and the two eigenvalues. */
static void ref_mode(const gp_model *m, int n, double *tr, double *det, double complex mu[2]) {
  double lam = m->part[0].E / (m->part[0].E - m->zeta * m->f0); /* lambda* = E/(E - zeta f(rho0)) */
  double k = n * M_PI / m->L0, E = m->part[0].E, eta = m->part[0].eta, gam = m->part[0].gamma;
  double G = gam * lam + eta * k * k / lam, P = E * k * k / (lam * lam), Q = m->zeta * m->df0 * k;
  double kD = m->kappa + m->D * k * k / (lam * lam), c = m->rho0 * k / lam;
  double a11 = -P / G, a12 = -Q / G, a21 = -c * P / G, a22 = -c * Q / G - kD;
  *tr = a11 + a22;
  *det = a11 * a22 - a12 * a21;
  double complex sq = csqrt((double complex)((a11 - a22) * (a11 - a22) + 4 * a12 * a21));
  mu[0] = 0.5 * (*tr + sq), mu[1] = 0.5 * (*tr - sq);
}

static void ref_counts(const gp_model *m, int *unstable, int *pairs) {
  *unstable = *pairs = 0;
  for (int n = 1; n <= NREF; n++) {
    double tr, det;
    double complex mu[2];
    ref_mode(m, n, &tr, &det, mu);
    *unstable += (creal(mu[0]) > 0) + (creal(mu[1]) > 0);
    *pairs += cimag(mu[0]) != 0;
  }
}

static gp_model model_with(const gp_params *p, const char *vary, double x) {
  char asg[80];
  snprintf(asg, sizeof asg, "%s=%.17g", vary, x);
  gp_params q = *p;
  gp_params_assign(&q, asg);
  gp_model m;
  gp_model_from_params(&q, &m, 1, 0);
  return m;
}

static void exact_path(const char *name, const char *fixed, const char *fixed2, const char *vary, double a, double b) {
  gp_params p;
  gp_track_result r;
  double v[8];
  int id;
  char what[400];
  int st = track_grid8(&p, fixed, fixed2, vary, a, b, 0, &id, v, &r);
  snprintf(what, sizeof what, "%s: track ran (%s)", name, st ? gp_last_error() : "ok");
  check_true(what, st == GP_OK);
  if (st)
    return;
  snprintf(what, sizeof what, "%s: by the exact mode systems, no event dropped (%d events, %d dropped)", name,
           r.nevents, r.events_dropped);
  check_true(what, r.method == GP_METHOD_CLOSED_FORM && r.events_dropped == 0);
  /* every event where this test's closed form changes sign, for its mode n */
  int wrong = 0;
  for (int q = 0; q < r.nevents; q++) {
    const gp_track_event *e = &r.ev[q];
    double d = 1e-10 * fmax(1, fabs(e->param)), f[2], tr, det;
    double complex mu[2];
    for (int s = 0; s < 2; s++) {
      gp_model m = model_with(&p, vary, e->param + (s ? d : -d));
      ref_mode(&m, e->mode_index, &tr, &det, mu);
      f[s] = e->type == GP_TRACK_CROSSING ? tr : tr * tr - 4 * det;
    }
    gp_model m = model_with(&p, vary, e->param);
    ref_mode(&m, e->mode_index, &tr, &det, mu);
    int ok = e->located && e->mode_index >= 1 && (f[0] > 0) != (f[1] > 0);
    if (e->type == GP_TRACK_CROSSING)
      ok = ok && fabs(e->freq - sqrt(det)) <= 1e-8 * sqrt(det);
    if (!ok && wrong++ < 5)
      printf("FAIL detail: %s: event %s of n = %d at %.17g: reference %g, %g across +-%.0e; freq %.12g vs %.12g\n",
             name, e->type == GP_TRACK_CROSSING ? "crossing" : "merge", e->mode_index, e->param, f[0], f[1], d, e->freq,
             sqrt(det));
  }
  snprintf(what, sizeof what, "%s: every one of %d events located to 1e-10 with its mode n (and frequency)", name,
           r.nevents);
  check_true(what, wrong == 0);
  /* fine scan: the count changes of each interval equal the sums of track's events in it */
  int missed = 0, changes = 0, u0 = 0, p0 = 0;
  double h = (b - a) / (NF - 1);
  for (int i = 0; i < NF; i++) {
    double x = i == NF - 1 ? b : a + h * i, xp = a + h * (i - 1);
    gp_model m = model_with(&p, vary, x);
    int u, pc;
    ref_counts(&m, &u, &pc);
    if (i > 0) {
      int du = 0, dp = 0;
      for (int q = 0; q < r.nevents; q++)
        if (r.ev[q].param > fmin(xp, x) && r.ev[q].param <= fmax(xp, x)) {
          if (r.ev[q].type == GP_TRACK_CROSSING)
            du += r.ev[q].to_complex ? 2 : -2;
          else
            dp += r.ev[q].to_complex ? 1 : -1;
        }
      changes += (u != u0) + (pc != p0);
      if (du != u - u0 || dp != pc - p0) {
        if (missed++ < 5)
          printf("FAIL detail: %s: in (%.12g, %.12g] the reference counts go %d -> %d unstable, %d -> %d pairs; "
                 "track's events there add %+d, %+d\n",
                 name, xp, x, u0, u, p0, pc, du, dp);
      }
    }
    u0 = u, p0 = pc;
  }
  snprintf(what, sizeof what,
           "%s: %d fine intervals with a count change (%d unstable at the end), %d not matched by track's events", name,
           changes, u0, missed);
  check_true(what, missed == 0 && changes > 0);
  gp_track_result_free(&r);
}

int main(void) {
  /* towards c -> 1 by the exact mode systems (the default for rho_bc = rho0) */
  exact_path("rho0, zeta 0.4..3.9 at kappa 0.1 (c -> 0.975)", "kappa=0.1", NULL, "zeta", 0.4, 3.9);
  exact_path("rho0, zeta 3.5..3.96 at kappa 0.1 (c -> 0.99)", "kappa=0.1", NULL, "zeta", 3.5, 3.96);
  exact_path("rho0, zeta 3.6..3.95 at kappa 1", "kappa=1", NULL, "zeta", 3.6, 3.95);
  exact_path("rho0, kappa 0.01..2 at zeta 3.9", "zeta=3.9", NULL, "kappa", 0.01, 2);
  exact_path("rho0, kappa 0..0.5 at zeta 3.8, D = 0.02", "zeta=3.8", "D=0.02", "kappa", 0, 0.5);
  path("rho0, zeta 0.4..3.5 at kappa 0.1", "kappa=0.1", "rho_bc=rho0", "zeta", 0.4, 3.5);
  path("rho0, kappa 0.01..1 at zeta 2", "zeta=2", "rho_bc=rho0", "kappa", 0.01, 1);
  path("rho0, kappa 0.01..1 at zeta 3", "zeta=3", "rho_bc=rho0", "kappa", 0.01, 1);
  /* up to zeta = 2.3 (at most ~30 unstable eigenvalues): beyond, the unstable modes reach n ~ N/2 = 24, where
   * the brute-force count (all eigenvalues) and the resolved set of track (< 1% weight in the upper half of the
   * basis) differ by definition */
  path("neumann, zeta 0.4..2.3 at kappa 0.1", "kappa=0.1", "rho_bc=neumann", "zeta", 0.4, 2.3);
  path("neumann, kappa 0.01..1 at zeta 2", "zeta=2", "rho_bc=neumann", "kappa", 0.01, 1);
  return check_summary();
}
