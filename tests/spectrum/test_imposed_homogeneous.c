/*
 * test_imposed_homogeneous.c - the Galerkin rates of a homogeneous tissue
 * under imposed stress reproduce the paper's S3 closed form
 *   mu_m = -(1 - sigma_b/E) alpha_m^2,  alpha_m^2 = E m^2 pi^2/(gamma L*^2 + eta m^2 pi^2),
 * written here independently of the library (L* = L0 E/(E - sigma_b)),
 * for every mode the basis holds (m = 1..N-1), dense and ARPACK, to 1e-13
 * relative (the bound; the entries are exact integrals, so the
 * only error is rounding, about 10 eps).
 */
#include <stdlib.h>

#include "check.h"
#include "growphase/gp_spectrum.h"
#include "model_helper.h"

static double s3_rate(double E, double eta, double gamma, double L0, double sb, int m) {
  double Ls = L0 * E / (E - sb);
  double k2 = (double)m * m * M_PI * M_PI;
  return -(1 - sb / E) * E * k2 / (gamma * Ls * Ls + eta * k2);
}

static void run(const char *sb, double sbv, const char *E, double Ev, int N) {
  gp_model m = make_model(sb, E, "eta=1.3", "gamma=0.7", "L0=12", NULL);
  int dim;
  gp_spectrum_system_dim(&m, GP_BASIS_COSINE, N, &dim);
  gp_spectrum_system *s = gp_spectrum_system_alloc(dim);
  int st = gp_spectrum_assemble(&m, GP_BASIS_COSINE, N, s);
  check_true("assemble ok", st == GP_OK && s->dim == N - 1 && s->symmetric);
  gp_spectrum_eig *e = malloc((size_t)dim * sizeof *e);
  int n = 0;
  st = gp_spectrum_solve_dense(s, dim, e, &n);
  check_true("dense ok, all N-1 modes", st == GP_OK && n == N - 1);
  double worst = 0, worst_res = 0;
  for (int j = 0; j < n; j++) {
    double want = s3_rate(Ev, 1.3, 0.7, 12, sbv, j + 1);
    double err = fabs(e[j].re - want) / fabs(want);
    if (err > worst)
      worst = err;
    if (e[j].residual > worst_res)
      worst_res = e[j].residual;
  }
  char what[160];
  snprintf(what, sizeof what, "%s %s N=%d dense: max rel error over modes 1..%d", sb, E, N, N - 1);
  check_rel(what, 1 + worst, 1, 1e-13);
  snprintf(what, sizeof what, "%s %s N=%d dense: max residual %.2e <= 100 eps", sb, E, N, worst_res);
  check_true(what, worst_res <= TOL_EPS(100));
  gp_spectrum_arpack_opts ao;
  gp_spectrum_arpack_defaults(&ao);
  int K = 6;
  st = gp_spectrum_solve_arpack(s, K, &ao, NULL, e, &n);
  check_true("arpack ok", st == GP_OK && n == K);
  for (int j = 0; j < n && !st; j++) {
    snprintf(what, sizeof what, "%s %s N=%d arpack mode %d", sb, E, N, j + 1);
    check_rel(what, e[j].re, s3_rate(Ev, 1.3, 0.7, 12, sbv, j + 1), 1e-13);
  }
  free(e);
  gp_spectrum_system_free(s);
}

int main(void) {
  run("sigma_b=0.5", 0.5, "E=1", 1, 64);
  run("sigma_b=0.9", 0.9, "E=1.1", 1.1, 200);
  run("sigma_b=-2", -2, "E=1", 1, 48); /* compression */
  run("sigma_b=0.999", 0.999, "E=1", 1, 32);
  /* The exact solver is the same closed form. */
  gp_model m = make_model("sigma_b=0.5", NULL);
  gp_spectrum_eig e[6];
  check_true("exact ok", gp_spectrum_exact(&m, 6, e, NULL) == GP_OK);
  for (int j = 0; j < 6; j++)
    check_rel("exact vs S3", e[j].re, s3_rate(1, 1, 1, 10, 0.5, j + 1), TOL_EPS(8));
  /* Through gp_spectrum_compute: neutral translation counted, every mode resolved. */
  gp_spectrum_opts o;
  gp_spectrum_opts_defaults(&o);
  gp_spectrum_result r;
  check_true("compute ok", gp_spectrum_compute(&m, &o, &r) == GP_OK);
  check_true("neutral_modes = 1, stable, not oscillatory, all resolved",
             r.neutral_modes == 1 && r.stable && !r.oscillatory && r.unresolved == 0 && r.n == 6);
  return check_summary();
}
