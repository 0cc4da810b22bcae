/*
 * test_shortest.c - gp_format_double (Ryu digits printed as %.Pg, src/core/shortest.c) against the
 * independent reference it replaced: the shortest of snprintf("%.15g"), "%.16g", "%.17g" that strtod
 * reads back to the same double.  Every string must be identical (the CLI's digits do not change)
 * and must read back exactly.  Inputs: 2x10^6 random bit patterns (every exponent, subnormals), 2x10^5
 * random doubles in [-1e3, 1e3] (the CLI's usual range), every power of 2 and of 10 in range, the
 * neighbours of each (nextafter), short exact decimals and dyadic fractions m/2^k (ties and trailing
 * zeros: Ryu's rare branches), integers near 2^53, and the extremes (DBL_MIN, DBL_MAX, the smallest
 * subnormal).
 *
 * usage: test_shortest [random_count]
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "growphase/gp_result.h"

static long checked, failed;

static void reference(char *buf, size_t size, double v) {
  for (int prec = 15; prec <= 17; prec++) {
    snprintf(buf, size, "%.*g", prec, v);
    if (strtod(buf, NULL) == v)
      return;
  }
}

static void check(double v) {
  if (!isfinite(v))
    return;
  char a[64], b[64];
  gp_format_double(a, sizeof a, v);
  reference(b, sizeof b, v);
  checked++;
  if (strcmp(a, b) != 0 || strtod(a, NULL) != v) {
    if (failed < 20)
      printf("FAIL %a: got \"%s\", reference \"%s\"\n", v, a, b);
    failed++;
  }
}

static void check_around(double v) {
  check(v);
  check(-v);
  check(nextafter(v, INFINITY));
  check(nextafter(v, -INFINITY));
}

static uint64_t state = 0x9E3779B97F4A7C15ull; /* splitmix64: reproducible */
static uint64_t next(void) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

int main(int argc, char **argv) {
  long nrand = argc > 1 ? atol(argv[1]) : 2000000;
  for (long i = 0; i < nrand; i++) {
    uint64_t bits = next();
    double v;
    memcpy(&v, &bits, sizeof v);
    check(v);
  }
  printf("%s random bit patterns: %ld checked\n", failed ? "FAIL" : "PASS", checked);
  long f0 = failed;
  for (long i = 0; i < nrand / 10; i++)
    check(((double)(next() >> 11) / 9007199254740992.0 - 0.5) * 2e3);
  printf("%s random doubles in [-1e3, 1e3]\n", failed > f0 ? "FAIL" : "PASS");
  f0 = failed;
  for (int e = -1074; e <= 1023; e++)
    check_around(ldexp(1.0, e));
  for (int e = -323; e <= 308; e++)
    check_around(strtod((char[16]){0}, NULL) + pow(10.0, e)); /* pow rounds: also the neighbours */
  for (int e = -323; e <= 308; e++) {
    char s[16];
    snprintf(s, sizeof s, "1e%d", e);
    check_around(strtod(s, NULL)); /* the double nearest 10^e */
  }
  printf("%s powers of 2 and 10 and their neighbours\n", failed > f0 ? "FAIL" : "PASS");
  f0 = failed;
  for (int m = 1; m <= 50000; m++)
    for (int k = 0; k <= 60; k += 3)
      check(ldexp((double)m, -k)); /* dyadic fractions: exact decimals, ties at the last digit */
  for (int m = 1; m <= 100000; m++) {
    char s[32];
    snprintf(s, sizeof s, "%d.%05d", m / 7, m); /* short decimals: trailing zeros in the interval */
    check_around(strtod(s, NULL));
    snprintf(s, sizeof s, "%de-%d", m, m % 330);
    check_around(strtod(s, NULL));
  }
  printf("%s dyadic fractions and short decimals\n", failed > f0 ? "FAIL" : "PASS");
  f0 = failed;
  for (int64_t i = -3000; i <= 3000; i++) {
    check((double)((1LL << 53) + i));
    check((double)((1LL << 54) + 2 * i));
    check((double)(100000000000000000LL + 16 * i));
  }
  check_around(DBL_MIN);
  check_around(DBL_MAX);
  check_around(4.9406564584124654e-324);
  check_around(2.2250738585072009e-308); /* the largest subnormal */
  check(0.0);
  check(-0.0);
  printf("%s integers near 2^53 and 1e17, extremes\n", failed > f0 ? "FAIL" : "PASS");
  printf("%ld checked, %ld failed\n", checked, failed);
  return failed ? 1 : 0;
}
