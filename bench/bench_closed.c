/*
 * bench_closed.c - ns per evaluation of the closed forms (a benchmark: it
 * prints figures and asserts nothing).  Medians of 11 repeats, measured side
 * by side with the naive formulas in one run, so the ratio is meaningful on a
 * noisy machine.
 *   velocity: a 1e6-point profile across a tissue of L/ell = 20;
 *   two_part: 1e6 evaluations at varying part lengths.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "growphase/gp_closed.h"

#define NPTS 1000000
#define REPEATS 11

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

static int cmp(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static double median(double *v, int n) {
  qsort(v, (size_t)n, sizeof *v, cmp);
  return v[n / 2];
}

static volatile double sink;

int main(void) {
  gp_part pt = {1, 1, 1, 1, 1, 1, 10};
  pt.eta = 2.5;
  pt.gamma = 0.3;
  pt.ell = sqrt(pt.eta / pt.gamma);
  pt.Z = sqrt(pt.eta * pt.gamma);
  double L = 20 * pt.ell, s = 1.5;
  double tv[REPEATS], tn[REPEATS], tt[REPEATS], ttn[REPEATS];
  for (int r = 0; r < REPEATS; r++) {
    double acc = 0, t0 = now();
    for (int i = 0; i < NPTS; i++) {
      double v, x = -0.5 * L + L * i / (NPTS - 1.0);
      gp_closed_velocity(&pt, s, x, L, &v);
      acc += v;
    }
    tv[r] = (now() - t0) / NPTS * 1e9;
    t0 = now();
    for (int i = 0; i < NPTS; i++) {
      double x = -0.5 * L + L * i / (NPTS - 1.0);
      acc += (s - pt.E) / pt.Z / cosh(0.5 * L / pt.ell) * sinh(x / pt.ell);
    }
    tn[r] = (now() - t0) / NPTS * 1e9;
    gp_part l = pt, rr = pt;
    rr.E = 1.25;
    t0 = now();
    for (int i = 0; i < NPTS; i++) {
      gp_two_part tp;
      gp_closed_two_part(&l, &rr, 2.0, 1e-3 + 1e-5 * i, 2e-3 + 2e-5 * i, 0.4, &tp);
      acc += tp.dLdt;
    }
    tt[r] = (now() - t0) / NPTS * 1e9;
    t0 = now();
    for (int i = 0; i < NPTS; i++) { /* the paper's matrix, literally */
      double a = (1e-3 + 1e-5 * i) / l.ell, b = (2e-3 + 2e-5 * i) / rr.ell;
      double Sl = 1 / cosh(a), Sr = 1 / cosh(b), Tl = tanh(a), Tr = tanh(b), D = 1 / (l.Z * Tl + rr.Z * Tr);
      acc += D * (((1 - Sl) * (1 + Sr) + rr.Z / l.Z * Tl * Tr) * (2.0 - l.E) +
                  ((1 + Sl) * (1 - Sr) + l.Z / rr.Z * Tl * Tr) * (2.0 - rr.E));
    }
    ttn[r] = (now() - t0) / NPTS * 1e9;
    sink = acc;
  }
  double mv = median(tv, REPEATS), mn = median(tn, REPEATS), mt = median(tt, REPEATS), mtn = median(ttn, REPEATS);
  printf("closed-form benchmark (median of %d repeats of 1e6 evaluations)\n", REPEATS);
  printf("%-34s %10s %10s %8s\n", "quantity", "ns/eval", "naive", "ratio");
  printf("%-34s %10.1f %10.1f %8.2f\n", "velocity (1e6-point profile)", mv, mn, mv / mn);
  printf("%-34s %10.1f %10.1f %8.2f\n", "two_part (all outputs)", mt, mtn, mt / mtn);
  printf("naive = the paper's formula evaluated literally (overflows past L/ell ~ 1400; 0/0 as L -> 0)\n");
  return 0;
}
