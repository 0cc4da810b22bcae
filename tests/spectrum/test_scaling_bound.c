/*
 * test_scaling_bound.c - `scaling`'s error estimates are bounds: on held-out
 * two-part cases built to be hard (long parts, unequal moduli, viscosities
 * and frictions, near-coincident moduli, a 2:58 length split), for every
 * Galerkin solver, both families and several basis sizes, at every eps from
 * 0.9 down to 1e-8, the actual error of mu_1 against the exact dispersion
 * relation never exceeds the printed estimate (est = INFINITY, "no bound",
 * is allowed; the reference's own bound is added to the estimate).
 *
 * The reference is checked first against mpmath (50 digits, findroot on
 * G_l k_l sin(k_l L_l0) cos(k_r L_r0) + G_r k_r sin(k_r L_r0) cos(k_l L_l0)
 * with the base state put at eps exactly as gp_spectrum_base_at_eps does) at
 * the point where the relation's phase, formed as Phi - n pi, had lost 2.8e-11
 * (eps = 1e-8, L_l0 = 100, Z_l/Z_r ~ 1e-5): tolerance 1e-14, the bound the
 * solver prints there (2e-15) with margin.
 */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "growphase/gp_spectrum.h"
#include "model_helper.h"

#define NPTS 7

int main(void) {
  char what[300];
  /* the reference against mpmath */
  gp_model mh = make_model("sigma_b=0", "E_l=1", "E_r=10", "eta_l=3", "gamma_l=0.5", "eta_r=0.1", "gamma_r=4",
                           "L_l0=100", "L_r0=5", NULL);
  gp_spectrum_base b;
  gp_spectrum_eig ex[1];
  check_true("base at eps = 1e-8", gp_spectrum_base_at_eps(&mh, 1e-8, &b) == GP_OK);
  check_true("exact at eps = 1e-8", gp_spectrum_exact_base(&mh, &b, 1, ex, NULL) == GP_OK);
  check_rel("exact mu_1 at eps = 1e-8, L_l0 = 100, vs mpmath", ex[0].re, -1.973920862671908479e-27, 1e-14);
  snprintf(what, sizeof what, "its bound %.2e covers its error", ex[0].err);
  check_true(what, fabs(ex[0].re + 1.973920862671908479e-27) / 1.973920862671908479e-27 <= ex[0].err);

  static const char *cases[][8] = {
      {"E_l=1", "E_r=10", "eta_l=3", "gamma_l=0.5", "eta_r=0.1", "gamma_r=4", "L_l0=100", "L_r0=5"},
      {"E_l=1", "E_r=3", "eta_l=1", "gamma_l=1", "eta_r=5", "gamma_r=0.2", "L_l0=40", "L_r0=80"},
      {"E_l=2", "E_r=1", "eta_l=0.2", "gamma_l=3", "eta_r=1", "gamma_r=1", "L_l0=2", "L_r0=58"},
      {"E_l=1", "E_r=1.0001", "eta_l=1", "gamma_l=1", "eta_r=1", "gamma_r=1", "L_l0=29", "L_r0=1"},
      {"E_l=1.5", "E_r=1", "eta_l=1", "gamma_l=1", "eta_r=4", "gamma_r=1", "L_l0=30", "L_r0=30"},
  };
  static const struct {
    gp_spectrum_basis fam;
    int N;
  } bases[] = {{GP_BASIS_COSINE, 16}, {GP_BASIS_COSINE, 64}, {GP_BASIS_POLY, 8}, {GP_BASIS_POLY, 12}};
  double eps[NPTS];
  for (int i = 0; i < NPTS; i++)
    eps[i] = exp(log(0.9) + (log(1e-8) - log(0.9)) * i / (NPTS - 1));
  int claims = 0, exceeded = 0;
  double worst = 0;
  for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
    gp_model m = make_model("sigma_b=0", cases[c][0], cases[c][1], cases[c][2], cases[c][3], cases[c][4], cases[c][5],
                            cases[c][6], cases[c][7], NULL);
    for (size_t k = 0; k < sizeof bases / sizeof bases[0]; k++) {
      gp_scaling_opts o;
      gp_scaling_opts_defaults(&o);
      o.basis = bases[k].fam, o.nbasis = bases[k].N;
      gp_scaling_point p[NPTS];
      gp_scaling_summary s;
      snprintf(what, sizeof what, "case %zu, %s N = %d: scaling runs", c, gp_spectrum_basis_name(o.basis), o.nbasis);
      check_true(what, gp_spectrum_scaling(&m, eps, NPTS, &o, p, &s) == GP_OK);
      for (int i = 0; i < NPTS; i++)
        for (int v = 0; v < GP_SCALING_EXACT; v++) {
          if (isnan(p[i].mu[v]) || !isfinite(p[i].est[v]))
            continue;
          claims++;
          double bound = p[i].est[v] + p[i].est[GP_SCALING_EXACT], ratio = p[i].err[v] / bound;
          worst = fmax(worst, ratio);
          if (!(p[i].err[v] <= bound)) {
            exceeded++;
            printf("FAIL: case %zu %s N = %d eps = %.3g %s: err %.3e > est %.3e\n", c, gp_spectrum_basis_name(o.basis),
                   o.nbasis, p[i].eps, gp_scaling_solver_name((gp_scaling_solver)v), p[i].err[v], bound);
          }
        }
    }
  }
  snprintf(what, sizeof what, "%d finite estimates, %d exceeded by the actual error (largest err/est %.3f)", claims,
           exceeded, worst);
  check_true(what, exceeded == 0 && claims > 300);
  return check_summary();
}
