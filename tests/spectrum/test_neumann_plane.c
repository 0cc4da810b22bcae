/*
 * test_neumann_plane.c - the exact neumann dispersion relation on a 12 x 10
 * grid of the (zeta, kappa) plane, c = zeta f(rho0)/E from 0.069 to 0.825
 * (zeta = 0.275 i, i = 1..12, E = 1; above c ~ 0.85 the unstable modes crowd into
 * clusters that neither the relation nor the Galerkin pencil at dimension
 * 512 separate) and kappa in [0, 100], plus D and L0 at the ends of the
 * scenes' ranges, and zeta = 12 with E = 3.5 and 13 (c = 0.857, 0.23) and
 * zeta = 3.6 (c = 0.9): it must not fail (none of the 138 points may refuse;
 * zeta 2.75 and 3.3 at kappa 0 and 0.1 refused before: a nearly double real
 * root, 1.5e-12 apart, that Newton took off the axis by less than its own
 * error bound and that was counted as a double pair), its count must hold
 * the K roots, and
 * each root must agree with the poly Galerkin pencil at degree 64 (converged:
 * degrees 48 and 64 agree to ~1e-12 wherever the Galerkin pencil itself is
 * well conditioned) within max(2e-10, 2 (err_exact + drift_48_64)): the
 * exact root carries its own error bound, the Galerkin value its drift,
 * and a root that its bound says is known to 1e-7 only (a nearly double
 * root) is checked to that bound, not to 1e-10.
 */
#include <stdlib.h>

#include "check.h"
#include "growphase/gp_spectrum.h"
#include "model_helper.h"

enum { K = 6, KG = 20 };

static int poly(const gp_model *m, int P, gp_spectrum_eig *e, int *n) {
  int dim, st = gp_spectrum_system_dim(m, GP_BASIS_POLY, P, &dim);
  if (st)
    return st;
  gp_spectrum_system *s = gp_spectrum_system_alloc(dim);
  st = gp_spectrum_assemble(m, GP_BASIS_POLY, P, s);
  if (!st)
    st = gp_spectrum_solve_dense(s, KG, e, n);
  gp_spectrum_system_free(s);
  return st;
}

static double nearest(const gp_spectrum_eig *g, int n, const gp_spectrum_eig *x) {
  double best = INFINITY;
  for (int j = 0; j < n; j++)
    best = fmin(best, hypot(g[j].re - x->re, g[j].im - x->im));
  return best;
}

static int fails, worst_bad;

static void point(const char *extra1, const char *extra2, double zeta, double kappa) {
  char z[64], k[64], what[300];
  snprintf(z, sizeof z, "zeta=%.17g", zeta);
  snprintf(k, sizeof k, "kappa=%.17g", kappa);
  gp_model m = make_model(z, k, "rho_bc=neumann", extra1, extra2, NULL);
  gp_spectrum_eig ex[K], g48[KG], g64[KG];
  int cnt = 0, n48 = 0, n64 = 0;
  int st = gp_spectrum_exact(&m, K, ex, &cnt);
  if (st) {
    /* A known limitation (README): the relation then refuses with a message;
     * the default path must still certify every root by the Galerkin pencil. */
    fails++;
    printf("note: zeta %g kappa %g %s %s: exact refused: %s\n", zeta, kappa, extra1 ? extra1 : "", extra2 ? extra2 : "",
           gp_last_error());
    gp_spectrum_opts o;
    gp_spectrum_opts_defaults(&o);
    gp_spectrum_result r;
    st = gp_spectrum_compute(&m, &o, &r);
    snprintf(what, sizeof what, "zeta %g kappa %g: the default certifies all %d roots where exact refused (%s)", zeta,
             kappa, K, st ? gp_last_error() : gp_spectrum_method_name(r.method));
    check_true(what, st == GP_OK && r.unresolved == 0 && r.method == GP_METHOD_GALERKIN);
    return;
  }
  if (poly(&m, 48, g48, &n48) || poly(&m, 64, g64, &n64)) {
    printf("note: the Galerkin reference failed at zeta %g kappa %g\n", zeta, kappa);
    return;
  }
  for (int j = 0; j < K; j++) {
    double a = hypot(ex[j].re, ex[j].im), d = nearest(g64, n64, &ex[j]) / a;
    double drift = 0;
    /* drift of the Galerkin value between degree 48 and 64 */
    int b = 0;
    for (int i = 1; i < n64; i++)
      if (hypot(g64[i].re - ex[j].re, g64[i].im - ex[j].im) < hypot(g64[b].re - ex[j].re, g64[b].im - ex[j].im))
        b = i;
    drift = nearest(g48, n48, &g64[b]) / a;
    double tol = fmax(2e-10, 2 * (ex[j].err + drift));
    if (!(d <= tol) || cnt < K) {
      worst_bad++;
      snprintf(what, sizeof what, "zeta %g kappa %g %s %s root %d %.15g%+.15gi: |exact - poly64| %.2e > %.2e", zeta,
               kappa, extra1 ? extra1 : "", extra2 ? extra2 : "", j + 1, ex[j].re, ex[j].im, d, tol);
      check_true(what, 0);
    }
  }
  /* Completeness: each of the pencil's K least stable that is converged (degrees 48 and 64 within 1e-8)
   * must be among the relation's roots, within 1e-6 relative: a missed root is O(1) away, the accuracy of
   * each root is the check above.  (Within the check above's tolerance instead, a fresh Debian 12 machine
   * failed at zeta 2.475 kappa 0.01, where the two boundary modes 0.53379093 are 8e-10 apart and the
   * relation's refinement of that nearly double root, flagged with err 4.6e-10, differs with the rounding.)  The check above cannot see a root the
   * relation missed: zeta 3.3, kappa 0, D = 1 (and L0 = 30) certified 0.0239 +- 0.0819i as least stable
   * while the two boundary modes 0.59659512 (one of each symmetry class) lay right of its contour. */
  for (int j = 0; j < K && j < n64; j++) {
    double a = hypot(g64[j].re, g64[j].im), drift = nearest(g48, n48, &g64[j]) / a;
    if (!(drift <= 1e-8))
      continue;
    double best = INFINITY;
    for (int i = 0; i < K; i++) {
      double d = hypot(g64[j].re - ex[i].re, fabs(g64[j].im) - fabs(ex[i].im)) / a;
      best = fmin(best, d / 1e-6);
    }
    if (!(best <= 1)) {
      worst_bad++;
      snprintf(
          what, sizeof what,
          "zeta %g kappa %g %s %s: the pencil's %d-th least stable %.12g%+.12gi is not among the relation's %d roots",
          zeta, kappa, extra1 ? extra1 : "", extra2 ? extra2 : "", j + 1, g64[j].re, g64[j].im, K);
      check_true(what, 0);
    }
  }
}

int main(void) {
  static const double kap[10] = {0, 0.01, 0.03, 0.1, 0.3, 1, 3, 10, 30, 100};
  int npts = 0;
  for (int i = 1; i <= 12; i++)
    for (int j = 0; j < 10; j++, npts++)
      point(NULL, NULL, 0.275 * i, kap[j]);
  /* D and L0 across the scenes' ranges, at S1 and S3 */
  static const char *DL[][2] = {{"D=0.1", "L0=10"}, {"D=10", "L0=10"}, {"D=1", "L0=5"}, {"D=1", "L0=40"}};
  for (int i = 0; i < 4; i++)
    for (int j = 0; j < 2; j++, npts++)
      point(DL[i][0], DL[i][1], 2, j ? 0.1 : 1);
  /* larger zeta with stiffer tissue, and c = 0.9 */
  static const double kap2[3] = {0, 1, 30};
  for (int j = 0; j < 3; j++, npts += 2) {
    point("E=3.5", NULL, 12, kap2[j]);
    point("E=13", NULL, 12, kap2[j]);
  }
  static const double kap3[4] = {0, 0.1, 1, 100};
  for (int j = 0; j < 4; j++, npts++)
    point(NULL, NULL, 3.6, kap3[j]);
  /* near-double boundary modes right of the estimates' contour (missed before the bound R reached it) */
  point("D=1", NULL, 3.3, 0), point("L0=30", NULL, 3.3, 0), npts += 2;
  char what[200];
  snprintf(what, sizeof what, "%d points: the exact relation refused at %d (none allowed), disagreed at %d roots", npts,
           fails, worst_bad);
  check_true(what, fails == 0 && worst_bad == 0);
  return check_summary();
}
