/*
 * test_certificates.c - the error estimate printed with an eigenvalue is a
 * bound: on held-out two-part cases built to be hard (equal and contrasting
 * moduli, long parts, a 1:29 length ratio, a part near its threshold,
 * near-coincident roots from two weakly coupled parts with equal k L), the
 * actual relative error of every Galerkin eigenvalue that gp_spectrum_compute
 * returns (cosine basis N = 32..256, poly family N = 6..24, forced) against
 * the exact two-part dispersion relation (Pruefer-counted roots, Brent to
 * 2e-16; an independent method) must not exceed its `err`.  The exact
 * relation's own err must be below 1e-12 (the reference is that good).
 * The default path (AUTO) must return every eigenvalue within 1e-10 of the
 * reference.
 */
#include <stdlib.h>

#include "check.h"
#include "growphase/gp_spectrum.h"
#include "model_helper.h"

enum { K = 6, KX = 24 };

static double nearest(const gp_spectrum_eig *ex, int n, double re) {
  double best = INFINITY, v = NAN;
  for (int j = 0; j < n; j++)
    if (fabs(ex[j].re - re) < best)
      best = fabs(ex[j].re - re), v = ex[j].re;
  return v;
}

static void run(const char *name, gp_model m) {
  gp_spectrum_eig ex[KX];
  int cnt;
  char what[300];
  int st = gp_spectrum_exact(&m, KX, ex, &cnt);
  snprintf(what, sizeof what, "%s: exact solver", name);
  check_true(what, st == GP_OK);
  if (st)
    return;
  double wex = 0;
  for (int j = 0; j < K; j++)
    wex = fmax(wex, ex[j].err);
  snprintf(what, sizeof what, "%s: exact err %.2e <= 1e-12", name, wex);
  check_true(what, wex <= 1e-12);
  static const struct {
    gp_spectrum_basis fam;
    int N;
  } cfg[] = {{GP_BASIS_COSINE, 32}, {GP_BASIS_COSINE, 64}, {GP_BASIS_COSINE, 256}, {GP_BASIS_POLY, 6},
             {GP_BASIS_POLY, 8},    {GP_BASIS_POLY, 12},   {GP_BASIS_POLY, 24}};
  int bad = 0, tested = 0;
  double worst_ratio = 0;
  for (size_t c = 0; c < sizeof cfg / sizeof cfg[0]; c++) {
    gp_spectrum_opts o;
    gp_spectrum_opts_defaults(&o);
    o.solver = GP_SOLVER_DENSE, o.basis = cfg[c].fam, o.nbasis = cfg[c].N, o.fixed_basis = o.fixed_family = 1;
    gp_spectrum_result r;
    if (gp_spectrum_compute(&m, &o, &r)) {
      printf("note: %s %s N = %d: %s\n", name, gp_spectrum_basis_name(cfg[c].fam), cfg[c].N, gp_last_error());
      continue;
    }
    for (int j = 0; j < r.n; j++) {
      double ref = nearest(ex, KX, r.eig[j].re), act = fabs(r.eig[j].re - ref) / fabs(ref);
      tested++;
      if (isfinite(r.eig[j].err) && act > r.eig[j].err) {
        bad++;
        printf("FAIL detail: %s %s N = %d mode %d: actual %.3e > err %.3e\n", name, gp_spectrum_basis_name(cfg[c].fam),
               cfg[c].N, j + 1, act, r.eig[j].err);
      }
      if (isfinite(r.eig[j].err) && r.eig[j].err > 0)
        worst_ratio = fmax(worst_ratio, act / r.eig[j].err);
    }
    gp_spectrum_result_free(&r);
  }
  snprintf(what, sizeof what, "%s: %d Galerkin eigenvalues, none above its err (largest actual/err %.2f)", name, tested,
           worst_ratio);
  check_true(what, bad == 0 && tested > 0);
  /* the default: within 1e-10 and certified */
  gp_spectrum_opts o;
  gp_spectrum_opts_defaults(&o);
  gp_spectrum_result r;
  st = gp_spectrum_compute(&m, &o, &r);
  double worst = 0;
  for (int j = 0; j < r.n && !st; j++)
    worst = fmax(worst, fabs(r.eig[j].re - ex[j].re) / fabs(ex[j].re));
  snprintf(what, sizeof what, "%s: default (%s) within 1e-10 of the exact relation (%.2e), none unresolved", name,
           gp_spectrum_method_name(r.method), worst);
  check_true(what, st == GP_OK && worst <= 1e-10 && r.unresolved == 0);
}

int main(void) {
  run("untuned 15/15",
      make_model("sigma_b=0.5", "E_l=1", "E_r=1", "eta_l=1.5", "gamma_l=1.5", "L_l0=15", "L_r0=15", NULL));
  run("moduli 1/2.5", make_model("sigma_b=0.5", "E_l=1", "E_r=2.5", "L_l0=10", "L_r0=20", NULL));
  run("long parts 40/60", make_model("sigma_b=0.5", "E_l=1", "E_r=1.5", "eta_l=2", "L_l0=40", "L_r0=60", NULL));
  run("length ratio 2/58", make_model("sigma_b=0.5", "E_l=1", "E_r=1", "gamma_l=3", "L_l0=2", "L_r0=58", NULL));
  run("near threshold", make_model("sigma_b=0.99", "E_l=1", "E_r=1.5", "L_l0=10", "L_r0=10", NULL));
  /* gamma_l = 100 with L_l0 = L_r0/10: k_l L_l0 ~ k_r L_r0, the two parts weakly coupled (impedance ratio 10):
   * near-coincident pairs of roots */
  run("near-coincident",
      make_model("sigma_b=0.5", "E_l=1", "E_r=1", "gamma_l=100", "gamma_r=1", "L_l0=2", "L_r0=20", NULL));
  return check_summary();
}
