/*
 * test_neumann_real_disc.c - spectrum.neumann_real_disc: the disc about the
 * real roots' accumulation point mu* = -P0/Ge in which every root of the
 * neumann relation is real (gp_neu_real_radius, proven in count.c) against
 * an independent discretisation: the dense polynomial Galerkin pencil, whole
 * spectrum by QZ.
 *
 * At 100 pseudo-random points of the plane (zeta in [0.2, 3.9], kappa in
 * [1e-3, 100] and D in [0.01, 10] log-uniform, L0 in [2, 32], eta in
 * [0.1, 10] log-uniform, rho0 in [0.5, 2]) and 24 points on zeta = 2,
 * kappa in [0.52, 0.64] (where a complex pair wanders among the real roots
 * 0.003-0.02 from mu*), every eigenvalue of the pencil at N = 160 within
 * 16 r of mu* (r the proven radius of its class) with im > 1e-9 is refined by
 * Newton on the class's relation (staying within a quarter of its distance to
 * mu*).  The pencil's near-double real roots of the two classes come out of the
 * non-symmetric QZ as complex pairs (im up to ~5e-4 at N = 192); Newton sends
 * those to the real axis.  A root that stays non-real (im > 1e-12 |mu|) must
 * lie outside the disc: |mu - mu*| >= r.  The claim is a proof, so it has no
 * tolerance; the test prints the smallest |mu - mu*|/r of the non-real roots
 * found (2.1 when written: the radii are halved in steps of 2, so that is
 * near the best they can be) and needs at least 20 of them within 16 r, so
 * that it tests something.  It can fail: without the winding checks of
 * cosh(z_s ell) and sinh(z_s ell)/z_s (poles of h inside the disc), the
 * smallest ratio is 0.16 and it fails.
 */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "check.h"
#include "pencil.h"
#include "plane_random.h"
#include "growphase/gp_params.h"
#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"
#include "spectrum/count.h"

static unsigned long long rng = 0x9E3779B97F4A7C15ULL;

static int points, unproven, near_found, near4, inside;
static double margin = INFINITY;

static void point(char b[6][64], int nb) {
  gp_params p;
  gp_params_init(&p);
  int bad = gp_params_assign(&p, "rho_bc=neumann") != GP_OK;
  for (int k = 0; k < nb; k++)
    bad |= gp_params_assign(&p, b[k]) != GP_OK;
  gp_model m;
  gp_neu_rel rel[2];
  if (bad || gp_model_from_params(&p, &m, 1, 0) || gp_neu_rel_of(&m, 0, &rel[0]) || gp_neu_rel_of(&m, 1, &rel[1]))
    return; /* outside the model's domain (no steady state) */
  if (!(gp_neu_complex_bound(&rel[0]) > 0))
    return; /* every eigenvalue real */
  double ms = -rel[0].P0 / rel[0].Ge, r[2];
  for (int c = 0; c < 2; c++) {
    r[c] = gp_neu_real_radius(&rel[c], 0.2 * fabs(ms));
    unproven += !(r[c] > 0);
  }
  gp_spectrum_eig *e = NULL;
  int n = pencil(&m, 160, &e);
  if (n < 0) {
    check_true("pencil solved", 0);
    return;
  }
  points++;
  for (int i = 0; i < n; i++) {
    double complex z = e[i].re + I * e[i].im;
    for (int c = 0; c < 2; c++) {
      double dz = cabs(z - ms);
      if (!(r[c] > 0) || !(e[i].im > 1e-9) || dz > 16 * r[c])
        continue;
      double complex mu;
      if (gp_neu_newton(&rel[c], z, 0.25 * dz, &mu) || !(fabs(cimag(mu)) > 1e-12 * cabs(mu)))
        continue; /* not a root of this class nearby, or a real one */
      near_found++;
      near4 += cabs(mu - ms) < 4 * r[c];
      double ratio = cabs(mu - ms) / r[c];
      margin = fmin(margin, ratio);
      if (ratio < 1) {
        inside++;
        printf("FAIL: %s %s %s %s %s %s (class %d): non-real root %.12g %+.6ei at %.4g r from mu* = %.6g (r = %.4g)\n",
               b[0], b[1], nb > 2 ? b[2] : "", nb > 3 ? b[3] : "", nb > 4 ? b[4] : "", nb > 5 ? b[5] : "", c, creal(mu),
               cimag(mu), ratio, ms, r[c]);
      }
    }
  }
  free(e);
}

int main(void) {
  char b[6][64];
  for (int t = 0; t < 100; t++) {
    plane_point(&rng, b);
    point(b, 6);
  }
  for (int t = 0; t < 24; t++) {
    snprintf(b[0], sizeof b[0], "zeta=2");
    snprintf(b[1], sizeof b[1], "kappa=%.17g", 0.52 + 0.005 * t);
    point(b, 2);
  }
  printf("%d points (%d classes with no disc proven), %d non-real roots within 16 r of mu* (%d within 4 r), smallest "
         "|mu - mu*|/r "
         "%.3f\n",
         points, unproven, near_found, near4, margin);
  check_true("no non-real root inside a proven disc", inside == 0);
  check_true("at least 20 non-real roots within 16 r checked", near_found >= 20);
  return check_summary();
}
