/*
 * test_active_neumann_exact.c - the active model with rho_bc = neumann and
 * homogeneous mechanics: the exact dispersion relation (src/spectrum/exact.c:
 * the 2x2 boundary determinant of u'' = M(mu) u, u = (delta sigma, r), in its
 * scaled form, roots refined by Brent (real) and Newton (complex), counted
 * by the argument principle) against the per-part polynomial Galerkin basis
 * at p = 48 (converged: p = 40 and 48 agree to ~1e-11), to 1e-10 relative,
 * for S1 (zeta = 2, kappa = 1: four real rates and a complex pair), S3
 * (kappa = 0.1: three unstable oscillatory pairs) and kappa = 0.5.  The
 * argument-principle count must be at least K (no root missed in the contour).
 */
#include <stdlib.h>

#include "check.h"
#include "growphase/gp_spectrum.h"
#include "model_helper.h"

static void run(const char *name, gp_model m) {
  enum { K = 6 };
  gp_spectrum_eig ex[K], g[K];
  int count = -1, dim, n = 0;
  char what[200];
  int st = gp_spectrum_exact(&m, K, ex, &count);
  if (st)
    printf("exact: %s\n", gp_last_error());
  check_true(name, st == GP_OK);
  /* the contour holds the K wanted roots and possibly a few more (it is put in a gap of the real parts) */
  snprintf(what, sizeof what, "%s: argument-principle count %d >= K = %d", name, count, K);
  check_true(what, count >= K);
  gp_spectrum_system_dim(&m, GP_BASIS_POLY, 48, &dim);
  gp_spectrum_system *s = gp_spectrum_system_alloc(dim);
  st = gp_spectrum_assemble(&m, GP_BASIS_POLY, 48, s);
  if (!st)
    st = gp_spectrum_solve_dense(s, K, g, &n);
  gp_spectrum_system_free(s);
  check_true("poly p=48 solve", st == GP_OK && n == K);
  for (int j = 0; j < K && n == K; j++) {
    double err = hypot(g[j].re - ex[j].re, g[j].im - ex[j].im) / hypot(ex[j].re, ex[j].im);
    snprintf(what, sizeof what, "%s: mode %d exact %.15g%+.15gi vs poly p=48 %.15g%+.15gi", name, j + 1, ex[j].re,
             ex[j].im, g[j].re, g[j].im);
    check_rel(what, 1 + err, 1, 1e-10);
  }
}

int main(void) {
  run("S1 neumann", make_model("zeta=2", "kappa=1", "rho_bc=neumann", NULL));
  run("S3 neumann", make_model("zeta=2", "kappa=0.1", "rho_bc=neumann", NULL));
  run("kappa=0.5 neumann", make_model("zeta=2", "kappa=0.5", "rho_bc=neumann", NULL));
  return check_summary();
}
