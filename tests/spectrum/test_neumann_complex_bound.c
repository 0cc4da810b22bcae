/*
 * test_neumann_complex_bound.c - spectrum.neumann_complex_bound: the bound
 * on the non-real eigenvalues of the active one-part model with
 * rho_bc = neumann (gp_neu_complex_bound, proven in count.c) against an
 * independent discretisation: the dense polynomial Galerkin pencil, whole
 * spectrum by QZ.
 *
 * At 120 pseudo-random points of the plane (zeta in [0.2, 3.9], kappa in
 * [1e-3, 100] and D in [0.01, 10] log-uniform, L0 in [2, 32], eta in
 * [0.1, 10] log-uniform, rho0 in [0.5, 2]) every eigenvalue of the pencil at
 * N = 96 with |im| > 1e-8 |mu| that the pencil at N = 128 reproduces to
 * 1e-6 |mu| (a converged eigenvalue; unconverged ones are not the
 * relation's) must have |mu| <= the bound.  The bound is a proof, so no
 * tolerance is given to it; the pencil's eigenvalues that pass the filter
 * are within 1e-6 relative of the relation's, far inside the margin the
 * test prints (the largest |mu|/bound, 0.974 when written: the bound is
 * nearly sharp).  The test can fail: with the bound's sqrt(C rho0 E'/lam)
 * term halved, or the bound scaled by 0.8, it fails at 23 points.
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

static unsigned long long rng = 88172645463325252ULL;

int main(void) {
  double worst = 0;
  int checked = 0, points = 0;
  for (int t = 0; t < 120; t++) {
    char b[6][64];
    plane_point(&rng, b);
    gp_params p;
    gp_params_init(&p);
    int bad = gp_params_assign(&p, "rho_bc=neumann") != GP_OK;
    for (int k = 0; k < 6; k++)
      bad |= gp_params_assign(&p, b[k]) != GP_OK;
    gp_model m;
    gp_neu_rel r;
    if (bad) {
      check_true("parameters accepted", 0);
      continue;
    }
    if (gp_model_from_params(&p, &m, 1, 0) || gp_neu_rel_of(&m, 0, &r)) {
      printf("skip (outside the model's domain: %s): %s %s\n", gp_last_error(), b[0], b[5]);
      continue;
    }
    double Rc = gp_neu_complex_bound(&r);
    gp_spectrum_eig *e1 = NULL, *e2 = NULL;
    int n1 = pencil(&m, 96, &e1), n2 = pencil(&m, 128, &e2), over = 0;
    if (n1 < 0 || n2 < 0) {
      check_true("pencil solved", 0);
      free(e1), free(e2);
      continue;
    }
    points++;
    for (int i = 0; i < n1; i++) {
      double complex z = e1[i].re + I * e1[i].im;
      if (fabs(cimag(z)) <= 1e-8 * fmax(1, cabs(z)))
        continue;
      double best = INFINITY;
      for (int j = 0; j < n2; j++)
        best = fmin(best, cabs(e2[j].re + I * e2[j].im - z));
      if (best > 1e-6 * fmax(1, cabs(z)))
        continue;
      checked++;
      over += cabs(z) > Rc;
      worst = fmax(worst, Rc > 0 ? cabs(z) / Rc : INFINITY);
    }
    if (over)
      printf("FAIL: %s %s %s %s %s %s: %d non-real eigenvalues beyond the bound %.6g\n", b[0], b[1], b[2], b[3], b[4],
             b[5], over, Rc);
    check_count++, check_failures += over > 0;
    free(e1), free(e2);
  }
  printf("%d points, %d converged non-real eigenvalues, largest |mu|/bound %.4f\n", points, checked, worst);
  check_true("at least 1000 non-real eigenvalues checked", checked >= 1000);
  return check_summary();
}
