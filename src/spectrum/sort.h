/* sort.h - the one order of eigenvalues, least stable first (sort.c), private to the spectrum module. */
#ifndef GP_SPECTRUM_SORT_H
#define GP_SPECTRUM_SORT_H

/* qsort's sign for a before b: re descending, then im descending (gp_spectrum_sort's order). */
int gp_spectrum_order(double are, double aim, double bre, double bim);

#endif
