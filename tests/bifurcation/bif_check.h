/* bif_check.h - the bifurcation tests' checks: the spectrum tests' PASS/FAIL lines (tests/spectrum/check.h)
 * with the names these tests use, and a check of a status code. */
#ifndef GP_TEST_BIF_CHECK_H
#define GP_TEST_BIF_CHECK_H

#include "../spectrum/check.h"
#include "growphase/gp_status.h"

/* |got - want| / |want| (absolute where want = 0) within tol, got finite */
static inline void check(const char *what, double got, double want, double tol) { check_rel(what, got, want, tol); }
static inline void check_st(const char *what, int st) {
  char line[512];
  snprintf(line, sizeof line, "%s (status %d %s)", what, st, st ? gp_last_error() : "");
  check_true(line, st == GP_OK);
}

#endif
