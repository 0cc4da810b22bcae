/*
 * test_banded_arpack.c - ARPACK's band-form shift-invert (banded.c) on the
 * per-part polynomial pencils gives the eigenvalues of the dense solver on
 * the same pencil and of the exact relations (independent references: the
 * two-part dispersion relation, the 2x2 closed form of rho_bc = rho0 and
 * the neumann dispersion relation, gp_spectrum_exact).
 *
 * Cases: two-part-moduli (E_r = 1.25, symmetric, dsaupd on dpbtrf) at poly
 * p = 96 (dimension 192); through gp_spectrum_compute with --solver arpack
 * --family poly --basis 96 (levels p = 96 and 192): S1 (zeta = 2, kappa =
 * 1) rho0, where the 5th/6th modes -0.4236 +- 0.3568i lie beyond an
 * accumulation of ~p/2 eigenvalues at re = -0.5 in the disc of the real
 * shift (the complex-shift completion, znaupd on zgbtrf, finds them), and
 * S3 (kappa = 0.1) neumann, three unstable pairs within 6% of each other.
 *
 * Tolerances: dense vs ARPACK 1e-12 relative: both are backward stable on
 * the same well-conditioned pencil (measured 1e-15 .. 5e-15); vs the exact
 * relation 1e-12: the poly basis is converged far below that at p = 96
 * (the truncation error is below 1e-15 from p = 32 on for the two-part
 * case, measured against the dispersion relation), so the difference is
 * rounding (measured <= 2.4e-14 at dimension 2048, bench_spectrum) plus
 * the exact solvers' own bounds (<= 2.5e-13 for S3 neumann, their `err`).
 * The band is checked to stay narrow (bandwidth <= 10 at any p).
 */
#include <stdlib.h>

#include "check.h"
#include "growphase/gp_spectrum.h"
#include "model_helper.h"

#define K 6

static double nearest(const gp_spectrum_eig *x, int n, const gp_spectrum_eig *ref) {
  double best = INFINITY;
  for (int k = 0; k < n; k++)
    best = fmin(best, fmin(hypot(ref->re - x[k].re, ref->im - x[k].im), hypot(ref->re - x[k].re, ref->im + x[k].im)));
  return best / hypot(ref->re, ref->im);
}

static void two_part(void) {
  gp_model m = make_model("sigma_b=0.5", "E_l=1", "E_r=1.25", "eta_l=1.5", "gamma_l=1.5", "eta_r=1", "gamma_r=1",
                          "L_l0=15", "L_r0=15", NULL);
  int dim;
  gp_spectrum_system_dim(&m, GP_BASIS_POLY, 96, &dim);
  gp_spectrum_system *s = gp_spectrum_system_alloc(dim);
  check_true("two-part poly p = 96 assembled", s && gp_spectrum_assemble(&m, GP_BASIS_POLY, 96, s) == GP_OK);
  gp_spectrum_eig d[K], a[K], x[K];
  int nd = 0, na = 0;
  gp_spectrum_arpack_opts ao;
  gp_spectrum_arpack_stat st;
  gp_spectrum_arpack_defaults(&ao);
  check_true("dense", gp_spectrum_solve_dense(s, K, d, &nd) == GP_OK && nd == K);
  int rc = gp_spectrum_solve_arpack(s, K, &ao, &st, a, &na);
  if (rc)
    printf("arpack: %s\n", gp_last_error());
  check_true("arpack", rc == GP_OK && na == K);
  char what[200];
  snprintf(what, sizeof what, "two-part: shift-invert factored in band form (banded %d, bandwidth %d <= 10)", st.banded,
           st.bandwidth);
  check_true(what, st.banded == 1 && st.bandwidth <= 10);
  check_true("exact", gp_spectrum_exact(&m, K, x, NULL) == GP_OK);
  for (int j = 0; j < K && nd == K && na == K; j++) {
    snprintf(what, sizeof what, "two-part mode %d: ARPACK vs dense", j + 1);
    check_rel(what, a[j].re, d[j].re, 1e-12);
    snprintf(what, sizeof what, "two-part mode %d: ARPACK vs the dispersion relation", j + 1);
    check_rel(what, a[j].re, x[j].re, 1e-12);
    snprintf(what, sizeof what, "two-part mode %d: residual %.1e < 1e-13", j + 1, a[j].residual);
    check_true(what, a[j].residual < 1e-13);
  }
  gp_spectrum_system_free(s);
}

static void active(const char *name, gp_model m) {
  gp_spectrum_opts o;
  gp_spectrum_opts_defaults(&o);
  o.nmodes = K, o.nbasis = 96, o.solver = GP_SOLVER_ARPACK, o.basis = GP_BASIS_POLY;
  o.fixed_basis = 1, o.fixed_family = 1;
  gp_spectrum_result ra, rd;
  int sa = gp_spectrum_compute(&m, &o, &ra);
  if (sa)
    printf("%s arpack: %s\n", name, gp_last_error());
  o.solver = GP_SOLVER_DENSE;
  int sd = gp_spectrum_compute(&m, &o, &rd);
  gp_spectrum_eig x[K];
  int sx = gp_spectrum_exact(&m, K, x, NULL);
  char what[200];
  snprintf(what, sizeof what, "%s: ARPACK (banded %d, bandwidth %d), dense and exact ran", name, ra.arpack.banded,
           ra.arpack.bandwidth);
  check_true(what, sa == GP_OK && sd == GP_OK && sx == GP_OK && ra.n == K && rd.n == K && ra.arpack.banded == 1 &&
                       ra.arpack.bandwidth <= 10);
  if (sa || sd || sx)
    return;
  for (int j = 0; j < K; j++) {
    snprintf(what, sizeof what, "%s mode %d (%.12g%+.12gi): ARPACK vs dense", name, j + 1, x[j].re, x[j].im);
    check_rel(what, 1 + nearest(ra.eig, K, &rd.eig[j]), 1, 1e-12);
    snprintf(what, sizeof what, "%s mode %d: ARPACK vs the exact relation", name, j + 1);
    check_rel(what, 1 + nearest(ra.eig, K, &x[j]), 1, 1e-12);
    snprintf(what, sizeof what, "%s mode %d: resolved by the ARPACK path (err %.1e)", name, j + 1, ra.eig[j].err);
    check_true(what, ra.eig[j].resolved);
  }
}

int main(void) {
  two_part();
  active("S1 rho0", make_model("zeta=2", "kappa=1", NULL));
  active("S3 neumann", make_model("zeta=2", "kappa=0.1", "rho_bc=neumann", NULL));
  return check_summary();
}
