/*
 * sort.c - eigenvalues least stable first (gp_spectrum_sort), in a file of its own: the closed forms
 * (active_modes.c) use it and must not pull the dense solvers, and with them LAPACKE and OpenBLAS, into
 * a link (tools/fuzz links its harnesses with GSL and inih alone).
 */
#include <stdlib.h>

#include "growphase/gp_spectrum.h"

static int cmp_eig(const void *pa, const void *pb) {
  const gp_spectrum_eig *a = pa, *b = pb;
  if (a->re != b->re)
    return a->re > b->re ? -1 : 1;
  if (a->im != b->im)
    return a->im > b->im ? -1 : 1;
  return 0;
}

void gp_spectrum_sort(gp_spectrum_eig *e, int n) { qsort(e, (size_t)n, sizeof *e, cmp_eig); }
