/*
 * test_active_rho0.c - the Galerkin pencil of the active model with
 * rho_bc = rho0 and one part against the 2x2 closed forms of each mode
 * (gp_spectrum_active_mode, src/spectrum/active_modes.c), for a stable
 * (kappa = 1) and an oscillatory-unstable (kappa = 0.1) case.  In the
 * cos/sin basis the pencil is block diagonal, so every eigenvalue of modes
 * 1..N-1 must agree to rounding: 1e-12 relative to the largest modulus
 * (dggev's backward-stable bound, eps times the condition of the 2x2
 * blocks, here below 1e3).  The last density function sin(N t) has no
 * partner and gives -(kappa + D k_N^2/lambda*^2) exactly.
 */
#include <stdlib.h>

#include "check.h"
#include "growphase/gp_spectrum.h"
#include "model_helper.h"

static void run(const char *kappa, int N) {
  gp_model m = make_model("zeta=2", kappa, NULL);
  int dim;
  gp_spectrum_system_dim(&m, GP_BASIS_COSINE, N, &dim);
  gp_spectrum_system *s = gp_spectrum_system_alloc(dim);
  check_true("assemble", gp_spectrum_assemble(&m, GP_BASIS_COSINE, N, s) == GP_OK && dim == 2 * N - 1);
  gp_spectrum_eig *e = malloc((size_t)dim * sizeof *e), *ref = malloc((size_t)dim * sizeof *ref);
  int n = 0;
  check_true("dense", gp_spectrum_solve_dense(s, dim, e, &n) == GP_OK && n == dim);
  int k = 0;
  for (int j = 1; j < N; j++) {
    double re[2], im[2];
    gp_spectrum_active_mode(&m, j, re, im);
    for (int i = 0; i < 2; i++)
      ref[k++] = (gp_spectrum_eig){.re = re[i], .im = im[i]};
  }
  double lam = 1 / (1 - m.s / m.part[0].E), kN = N * M_PI / m.L0;
  ref[k++] = (gp_spectrum_eig){.re = -(m.kappa + m.D * kN * kN / (lam * lam)), .im = 0};
  gp_spectrum_sort(ref, k);
  double scale = 0, worst = 0;
  for (int j = 0; j < k; j++)
    scale = fmax(scale, hypot(ref[j].re, ref[j].im));
  for (int j = 0; j < k; j++)
    worst = fmax(worst, hypot(e[j].re - ref[j].re, e[j].im - ref[j].im) / scale);
  char what[128];
  snprintf(what, sizeof what, "%s N=%d: all %d eigenvalues vs 2x2 closed forms (max error / max |mu|)", kappa, N, k);
  check_rel(what, 1 + worst, 1, 1e-12);
  /* The least-stable six to 1e-12 relative each. */
  for (int j = 0; j < 6; j++) {
    snprintf(what, sizeof what, "%s N=%d: mode %d re", kappa, N, j + 1);
    check_rel(what, e[j].re, ref[j].re, 1e-12);
    snprintf(what, sizeof what, "%s N=%d: mode %d im", kappa, N, j + 1);
    check_rel(what, fabs(e[j].im), fabs(ref[j].im), 1e-12);
  }
  free(e);
  free(ref);
  gp_spectrum_system_free(s);
}

int main(void) {
  run("kappa=1", 32);
  run("kappa=0.1", 48);
  /* The paper's S1 (kappa = 1) is stable; S3 (kappa = 0.1) has an oscillatory instability. */
  gp_spectrum_opts o;
  gp_spectrum_opts_defaults(&o);
  gp_spectrum_result r;
  gp_model s1 = make_model("zeta=2", "kappa=1", NULL), s3 = make_model("zeta=2", "kappa=0.1", NULL);
  check_true("S1 stable", gp_spectrum_compute(&s1, &o, &r) == GP_OK && r.stable && r.unresolved == 0);
  check_true("S3 unstable and oscillatory",
             gp_spectrum_compute(&s3, &o, &r) == GP_OK && !r.stable && r.oscillatory && r.eig[0].im != 0);
  /* exact solver = the same closed forms, sorted */
  gp_spectrum_eig ex[6];
  check_true("exact ok", gp_spectrum_exact(&s3, 6, ex, NULL) == GP_OK);
  for (int j = 0; j < 6; j++)
    check_rel("S3: dense vs exact re", r.eig[j].re, ex[j].re, 1e-12);
  return check_summary();
}
