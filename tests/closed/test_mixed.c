/*
 * test_mixed.c - the mixed-regime length of the stopped part (gp_closed_mixed):
 * the root satisfies its equation to rounding, lies below the drag-free
 * L_a0/(1 - s/E_a), tends to it as gamma_a -> 0, mirrors left/right, and
 * gives 30.32 on two-part-mixed (the time-stepper's 30.31 is checked in
 * tests/stepper).  Tolerances: 1e-13 relative residual (a Brent root to 4e-16
 * of a well-conditioned monotone function); 1e-6 for the gamma -> 0 limit
 * (the correction is O(gamma)).
 */
#include <math.h>
#include <stdio.h>

#include "growphase/gp_closed.h"

static gp_part part(double E, double eta, double gamma, double L0) {
  gp_part p = {E, eta, gamma, eta / E, sqrt(eta / gamma), sqrt(eta * gamma), L0};
  return p;
}

int main(void) {
  int fails = 0, passes = 0;
#define CHECK(c, ...)                                                                                                  \
  do {                                                                                                                 \
    if (c)                                                                                                             \
      passes++;                                                                                                        \
    else {                                                                                                             \
      fails++;                                                                                                         \
      printf("FAIL " __VA_ARGS__);                                                                                     \
      printf("\n");                                                                                                    \
    }                                                                                                                  \
  } while (0)
  gp_part l = part(1, 1, 1, 15), r = part(3, 1, 1, 15);
  gp_mixed mx;
  CHECK(gp_closed_mixed(&l, &r, 2, &mx) == 0, "two-part-mixed solves");
  CHECK(mx.stop == 1 && fabs(mx.L_stop - 30.3227) < 1e-4 && mx.L_naive == 45, "two-part-mixed: L_r = %.10g", mx.L_stop);
  double res = (3 - 2) * mx.L_stop + 1 * (2 - 1) * mx.L_stop * mx.L_stop / (2 * (1 + mx.L_stop)) - 3 * 15;
  CHECK(fabs(res) <= 1e-13 * 45, "residual %.3g", res);
  gp_mixed mm;
  gp_closed_mixed(&r, &l, 2, &mm); /* mirrored: the left part stops */
  CHECK(mm.stop == 0 && fabs(mm.L_stop - mx.L_stop) <= 1e-14 * mx.L_stop && mm.V == -mx.V, "mirror symmetry");
  gp_part rs = part(3, 1e-10, 1e-10, 15); /* vanishing friction: no drag */
  gp_closed_mixed(&l, &rs, 2, &mx);
  CHECK(fabs(mx.L_stop - 45) < 1e-6 * 45, "gamma -> 0 gives the drag-free 45: %.12g", mx.L_stop);
  for (int k = 0; k < 200;
       k++) { /* random tissues: the root is below the drag-free length and satisfies its equation */
    double Eg = 0.5 + 0.01 * k, Ea = Eg + 0.2 + 0.013 * k, s = 0.5 * (Eg + Ea), ga = 0.1 + 0.02 * k,
           Zg = 0.3 + 0.01 * k;
    gp_part g = part(Eg, Zg * Zg / 1.0, 1.0, 10), a = part(Ea, ga, ga, 5 + k);
    g.Z = Zg;
    gp_mixed o;
    int st = gp_closed_mixed(&g, &a, s, &o);
    double rr = (Ea - s) * o.L_stop + ga * (s - Eg) * o.L_stop * o.L_stop / (2 * (Zg + ga * o.L_stop)) - Ea * a.L0;
    CHECK(st == 0 && o.L_stop > 0 && o.L_stop < o.L_naive && fabs(rr) <= 1e-13 * Ea * a.L0, "random case %d", k);
  }
  CHECK(gp_closed_mixed(&l, &r, 3.5, &mx) != 0, "s above both moduli is refused");
  printf("%d passed, %d failed\n", passes, fails);
  return fails ? 1 : 0;
}
