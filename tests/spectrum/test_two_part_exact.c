/*
 * test_two_part_exact.c - two-part tissue under imposed stress: the exact
 * dispersion relation (Pruefer phase + Brent, src/spectrum/exact.c)
 *  - reduces to the S3 closed form when both parts have the same material
 *    (1e-14: the root is found to 2e-16 relative in the phase);
 *  - counts its roots: floor(Phi/pi) equals the sign changes of the
 *    determinant F(nu) on a fine grid, so no root is missed;
 *  - agrees with the per-part polynomial Galerkin basis (an independent
 *    discretisation, exponentially convergent) to 1e-12 at degree 24;
 *  - and bounds the algebraically convergent cosine Galerkin at N = 512
 *    (measured error 1e-10 .. 1.3e-4 relative, largest where the moduli
 *    differ; tolerance 3e-4), which converges from below in |mu|... that
 *    is, the cosine rates are Rayleigh-Ritz upper bounds of -mu: |mu_N| >= |mu|.
 * Parameters: the scenes two-part-untuned (1:2), -moduli and -matched with
 * sigma_b lowered below min(E_l, E_r).
 */
#include <stdlib.h>

#include "check.h"
#include "growphase/gp_spectrum.h"
#include "model_helper.h"

static double galerkin_mode(const gp_model *m, gp_spectrum_basis b, int N, int j) {
  int dim;
  gp_spectrum_system_dim(m, b, N, &dim);
  gp_spectrum_system *s = gp_spectrum_system_alloc(dim);
  gp_spectrum_eig e[8];
  int n = 0;
  if (gp_spectrum_assemble(m, b, N, s) || gp_spectrum_solve_dense(s, 8, e, &n))
    n = 0;
  gp_spectrum_system_free(s);
  return n > j ? e[j].re : NAN;
}

/* Sign changes of F(nu) = Z_l sin(k_l a) cos(k_r b) + Z_r sin(k_r b) cos(k_l a) on (0, nu_hi). */
static int sign_changes(const gp_model *m, double nu_hi) {
  double lam[2], gl[2], G0[2], Ge[2];
  for (int a = 0; a < 2; a++) {
    gp_model_steady_stretch(m, a, &lam[a]);
    gl[a] = m->part[a].gamma * lam[a];
    G0[a] = m->part[a].E / (lam[a] * lam[a]);
    Ge[a] = m->part[a].eta / lam[a];
  }
  int count = 0, M = 200000;
  double prev = NAN;
  for (int i = 1; i < M; i++) {
    double nu = nu_hi * i / M, k[2], Z[2];
    for (int a = 0; a < 2; a++) {
      double G = G0[a] - nu * Ge[a];
      k[a] = sqrt(gl[a] * nu / G);
      Z[a] = sqrt(gl[a] * nu * G);
    }
    double F = Z[0] * sin(k[0] * m->part[0].L0) * cos(k[1] * m->part[1].L0) +
               Z[1] * sin(k[1] * m->part[1].L0) * cos(k[0] * m->part[0].L0);
    if (i > 1 && (F > 0) != (prev > 0))
      count++;
    prev = F;
  }
  return count;
}

static void run(const char *name, gp_model m) {
  gp_spectrum_eig ex[6];
  int count = 0;
  char what[160];
  check_true(name, gp_spectrum_exact(&m, 6, ex, &count) == GP_OK);
  double nu6 = -ex[5].re, nu7 = 0;
  gp_spectrum_eig ex7[7];
  gp_spectrum_exact(&m, 7, ex7, NULL);
  nu7 = -ex7[6].re;
  snprintf(what, sizeof what, "%s: 6 sign changes of F below the midpoint of roots 6 and 7", name);
  check_true(what, sign_changes(&m, 0.5 * (nu6 + nu7)) == 6);
  check_true("phase count >= 6", count >= 6);
  for (int j = 0; j < 6; j++) {
    snprintf(what, sizeof what, "%s: mode %d exact vs poly p=24", name, j + 1);
    check_rel(what, galerkin_mode(&m, GP_BASIS_POLY, 24, j), ex[j].re, 1e-12);
  }
  for (int j = 0; j < 6; j++) {
    snprintf(what, sizeof what, "%s: mode %d exact vs cosine N=512 (algebraic convergence)", name, j + 1);
    double g = galerkin_mode(&m, GP_BASIS_COSINE, 512, j);
    check_rel(what, g, ex[j].re, 3e-4);
    snprintf(what, sizeof what, "%s: mode %d cosine rate is a Rayleigh-Ritz bound (|mu_N| >= |mu|)", name, j + 1);
    check_true(what, -g >= -ex[j].re * (1 - 1e-14));
  }
}

int main(void) {
  /* Identical parts with an interface: the S3 closed form. */
  gp_model h = make_model("sigma_b=0.5", "E_l=1", "E_r=1", "L_l0=3", "L_r0=7", NULL);
  gp_spectrum_eig ex[6];
  check_true("identical parts", gp_spectrum_exact(&h, 6, ex, NULL) == GP_OK);
  for (int j = 0; j < 6; j++) {
    double k2 = (j + 1.0) * (j + 1.0) * M_PI * M_PI;
    check_rel("identical parts vs S3", ex[j].re, -0.5 * k2 / (400 + k2), 1e-14);
  }
  run("untuned 1:2", make_model("sigma_b=0.5", "E_l=1", "E_r=1", "eta_l=1.5", "gamma_l=1.5", "eta_r=1", "gamma_r=1",
                                "L_l0=10", "L_r0=20", NULL));
  run("moduli", make_model("sigma_b=0.5", "E_l=1", "E_r=1.25", "eta_l=1.5", "gamma_l=1.5", "eta_r=1", "gamma_r=1",
                           "L_l0=15", "L_r0=15", NULL));
  run("matched", make_model("sigma_b=0.8", "E_l=1", "E_r=1", "eta_l=2", "gamma_l=2", "eta_r=1", "gamma_r=1", "L_l0=10",
                            "L_r0=20", NULL));
  return check_summary();
}
