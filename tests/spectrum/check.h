/* check.h - PASS/FAIL lines and a summary exit status for the spectrum tests. */
#ifndef GP_TEST_CHECK_H
#define GP_TEST_CHECK_H
#include <float.h>
#include <math.h>
#include <stdio.h>

static int check_failures, check_count;

/* |got - want| <= tol * |want| (tol a multiple of DBL_EPSILON or a stated bound). */
static inline void check_rel(const char *what, double got, double want, double tol) {
  double err = fabs(got - want) / (want != 0 ? fabs(want) : 1.0);
  int ok = err <= tol && isfinite(got);
  check_count++;
  if (!ok)
    check_failures++;
  printf("%s: %s: got %.17g want %.17g rel err %.2e (tol %.2e)\n", ok ? "PASS" : "FAIL", what, got, want, err, tol);
}

static inline void check_true(const char *what, int cond) {
  check_count++;
  if (!cond)
    check_failures++;
  printf("%s: %s\n", cond ? "PASS" : "FAIL", what);
}

static inline int check_summary(void) {
  printf("%d of %d checks failed\n", check_failures, check_count);
  return check_failures ? 1 : 0;
}

#define TOL_EPS(k) ((k)*DBL_EPSILON)
#endif
