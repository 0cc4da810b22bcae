/*
 * test_neumann_modes.c - the mode index that the neumann dispersion relation
 * gives from its own eigenfunction (exact.c: the two-ended even/odd form)
 * against the one definition's Galerkin route (gp_spectrum_mode_index: the
 * poly pencil at degree 48 and inverse iteration at the eigenvalue), an
 * independent discretisation: on a grid of the (zeta, kappa) plane, D and L0
 * at the ends of the scenes' ranges, K = 12, every index the relation sets
 * must equal the Galerkin one (integers: no tolerance), and the relation must
 * set nearly all of those with n <= 16 (at least 97%: the test exercises the
 * new path; where it declines, spectrum.c's Galerkin pass decides, as
 * before).  Also the passive limit zeta = 0, where the mechanical rates have
 * q = cos(n pi X/L0) exactly (gamma lambda* mu/(E/lambda*^2 + mu eta/lambda*)
 * = -(n pi/L0)^2): their indices must be that n.
 */
#include <stdlib.h>

#include "check.h"
#include "growphase/gp_spectrum.h"
#include "model_helper.h"

enum { K = 12 };

static int set, total, differ, failed, low, lowset;

static void point(double zeta, double kappa, const char *extra1, const char *extra2) {
  char z[64], k[64];
  snprintf(z, sizeof z, "zeta=%.17g", zeta);
  snprintf(k, sizeof k, "kappa=%.17g", kappa);
  gp_model m = make_model(z, k, "rho_bc=neumann", extra1, extra2, NULL);
  gp_spectrum_eig e[K];
  int cnt = 0;
  if (gp_spectrum_exact(&m, K, e, &cnt)) { /* a known refusal (README): nothing to compare */
    gp_clear_error();
    failed++;
    return;
  }
  for (int j = 0; j < K; j++) {
    total++;
    int g = 0, gst = gp_spectrum_mode_index(&m, e[j].re, e[j].im, &g);
    low += !gst && g >= 1 && g <= 16;
    if (e[j].mode == 0)
      continue;
    set++;
    lowset += !gst && g >= 1 && g <= 16;
    if (gst || g != e[j].mode) {
      differ++;
      printf("  differ: zeta %g kappa %g %s %s: mu = %.12g%+.12gi relation n = %d, Galerkin n = %d\n", zeta, kappa,
             extra1 ? extra1 : "", extra2 ? extra2 : "", e[j].re, e[j].im, e[j].mode, g);
    }
  }
}

int main(void) {
  static const double kap[] = {0, 0.1, 1, 10, 100};
  for (int i = 1; i <= 13; i++)
    for (int c = 0; c < 5; c++)
      point(0.275 * i, kap[c], NULL, NULL);
  static const char *ext[][2] = {{"D=0.01", NULL}, {"D=1", NULL}, {"L0=3", NULL}, {"L0=30", NULL}, {"D=0.01", "L0=30"}};
  for (int x = 0; x < 5; x++)
    for (int i = 1; i <= 12; i += 3)
      for (int c = 0; c < 5; c += 2)
        point(0.275 * i, kap[c], ext[x][0], ext[x][1]);
  printf("relation set %d of %d indices (%d of the %d with Galerkin n <= 16; %d points refused), %d differ from the "
         "Galerkin route\n",
         set, total, lowset, low, failed, differ);
  check_true("every index the relation sets is the Galerkin one", differ == 0);
  /* it declines n > 16 (not resolved by the P = 48 pencil from n ~ 23), near-ties of two cosine
   * coefficients (within 1%) and roots close to one of the same parity: 14 of 1267 here */
  check_true("the relation sets at least 97% of the indices with Galerkin n <= 16", lowset >= 0.97 * low);
  /* zeta = 0: q = cos(n pi X/L0) for the mechanical rates mu_n (M11 = -(n pi/L0)^2, i.e.
   * gamma lambda* mu/(E/lambda*^2 + mu eta/lambda*) = -(n pi/L0)^2); each such root's index is n */
  gp_model m = make_model("zeta=0", "kappa=1", "rho_bc=neumann", NULL);
  gp_spectrum_base b;
  gp_spectrum_eig e[K];
  int cnt = 0, nmech = 0, ok = 1;
  check_true("zeta = 0: base state", gp_spectrum_base_of(&m, &b) == GP_OK);
  check_true("zeta = 0: the relation", gp_spectrum_exact(&m, K, e, &cnt) == GP_OK);
  double lam = b.lambda[0], P0 = m.part[0].E / (lam * lam), Ge = m.part[0].eta / lam, gl = m.part[0].gamma * lam;
  for (int n = 1; n <= 40; n++) {
    double k2 = (n * M_PI / m.L0) * (n * M_PI / m.L0), mu = -k2 * P0 / (gl + k2 * Ge);
    for (int j = 0; j < K; j++)
      if (e[j].im == 0 && fabs(e[j].re - mu) <= 1e-10 * fabs(mu)) {
        nmech++;
        if (e[j].mode != n) {
          ok = 0;
          printf("  zeta = 0: mu = %.15g (mechanical n = %d) has index %d\n", e[j].re, n, e[j].mode);
        }
      }
  }
  printf("zeta = 0: %d mechanical rates among the %d, each with its closed-form index: %s\n", nmech, K,
         ok ? "yes" : "no");
  check_true("zeta = 0: some mechanical rates", nmech >= 3);
  check_true("zeta = 0: the relation's index of each mechanical rate is its n", ok);
  return check_summary();
}
