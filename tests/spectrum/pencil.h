/* pencil.h - the brute-force reference of the spectrum tests: every eigenvalue of the dense polynomial
 * Galerkin pencil (another discretisation than the relations under test), by QZ. */
#ifndef GP_TEST_PENCIL_H
#define GP_TEST_PENCIL_H
#include <stdlib.h>

#include "growphase/gp_spectrum.h"

/* All eigenvalues of the poly pencil at N into a new array *out (the caller frees it); their number, or
 * -1 when the pencil could not be assembled or solved. */
static int pencil(const gp_model *m, int N, gp_spectrum_eig **out) {
  int dim, n = 0;
  if (gp_spectrum_system_dim(m, GP_BASIS_POLY, N, &dim))
    return -1;
  gp_spectrum_system *s = gp_spectrum_system_alloc(dim);
  *out = malloc((size_t)dim * sizeof **out);
  int st = gp_spectrum_assemble(m, GP_BASIS_POLY, N, s);
  if (!st)
    st = gp_spectrum_solve_dense(s, dim - 2, *out, &n);
  gp_spectrum_system_free(s);
  return st ? -1 : n;
}
#endif
