/*
 * sort.c - eigenvalues least stable first (gp_spectrum_sort), in a file of its own: the closed forms
 * (active_modes.c) use it and must not pull the dense solvers, and with them LAPACKE and OpenBLAS, into
 * a link (tools/fuzz links its harnesses with GSL and inih alone).
 */
#include <stdlib.h>

#include "growphase/gp_spectrum.h"
#include "spectrum/sort.h"

int gp_spectrum_order(double are, double aim, double bre, double bim) {
  if (are != bre)
    return are > bre ? -1 : 1;
  if (aim != bim)
    return aim > bim ? -1 : 1;
  return 0;
}

static int cmp_eig(const void *pa, const void *pb) {
  const gp_spectrum_eig *a = pa, *b = pb;
  return gp_spectrum_order(a->re, a->im, b->re, b->im);
}

void gp_spectrum_sort(gp_spectrum_eig *e, int n) { qsort(e, (size_t)n, sizeof *e, cmp_eig); }
