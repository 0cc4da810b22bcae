/* plane_random.h - pseudo-random points of the active model's parameter plane for the spectrum tests
 * (xorshift64: the same points on every machine). */
#ifndef GP_TEST_PLANE_RANDOM_H
#define GP_TEST_PLANE_RANDOM_H
#include <math.h>
#include <stdio.h>

static double plane_uniform(unsigned long long *s, double a, double b) {
  *s ^= *s << 13, *s ^= *s >> 7, *s ^= *s << 17;
  return a + (b - a) * (double)(*s >> 11) / 9007199254740992.0;
}

/* One point as six name=value assignments: zeta in [0.2, 3.9], kappa in [1e-3, 100] and D in [0.01, 10]
 * log-uniform, L0 in [2, 32], eta in [0.1, 10] log-uniform, rho0 in [0.5, 2]. */
static void plane_point(unsigned long long *s, char b[6][64]) {
  snprintf(b[0], 64, "zeta=%.17g", plane_uniform(s, 0.2, 3.9));
  snprintf(b[1], 64, "kappa=%.17g", exp(plane_uniform(s, log(1e-3), log(100))));
  snprintf(b[2], 64, "D=%.17g", exp(plane_uniform(s, log(0.01), log(10))));
  snprintf(b[3], 64, "L0=%.17g", plane_uniform(s, 2, 32));
  snprintf(b[4], 64, "eta=%.17g", exp(plane_uniform(s, log(0.1), log(10))));
  snprintf(b[5], 64, "rho0=%.17g", plane_uniform(s, 0.5, 2));
}
#endif
