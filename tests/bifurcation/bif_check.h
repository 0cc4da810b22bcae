/* bif_check.h - the PASS/FAIL checks shared by the bifurcation tests (each test file counts its own). */
#ifndef GP_TEST_BIF_CHECK_H
#define GP_TEST_BIF_CHECK_H

#include <math.h>
#include <stdio.h>

#include "growphase/gp_status.h"

static int fails, checks;
/* |got - want| / |want| (absolute where want = 0) within tol, got finite */
static inline void check(const char *what, double got, double want, double tol) {
  double err = fabs(got - want) / (want != 0 ? fabs(want) : 1.0);
  int ok = err <= tol && isfinite(got);
  checks++;
  fails += !ok;
  printf("%s: %s: got %.17g want %.17g rel err %.2e (tol %.1e)\n", ok ? "PASS" : "FAIL", what, got, want, err, tol);
}
static inline void check_true(const char *what, int c) {
  checks++;
  fails += !c;
  printf("%s: %s\n", c ? "PASS" : "FAIL", what);
}
static inline void check_st(const char *what, int st) {
  checks++;
  fails += st != GP_OK;
  printf("%s: %s (status %d %s)\n", st ? "FAIL" : "PASS", what, st, st ? gp_last_error() : "");
}

#endif
