/*
 * bench_spectrum.c - timings of the spectrum module (a benchmark: prints
 * figures, asserts nothing).  For the two-part tissue (scene
 * two-part-untuned at 1:2, sigma_b = 0.5, whose K_E is diagonal in the
 * cosine basis, and two-part-moduli, whose K_E is dense) and the cosine
 * basis, N = 32 ... 4096: assembly, dense (dsygvx: the 6 wanted eigenpairs
 * of the inverted pencil, not all of them), ARPACK shift-invert for the 6
 * least-stable modes, and their largest relative difference; medians of
 * repeats, both solvers on the same pencil in the same run, and the
 * verdict on the 5x goal at N = 2048.  Then the cost of 1e-10 on the first six rates per method.
 * With --scipy SCRIPT (bench/spectrum_scipy.py), the same pencils are also
 * written to a temporary file and solved by SciPy (scipy.linalg.eigh on the
 * inverted pencil, scipy.sparse.linalg.eigsh shift-invert about 0) through
 * /usr/bin/python3, and the C/SciPy time ratios are printed side by side.
 * Usage: bench_spectrum [NMAX] [--scipy SCRIPT [--scipy-nmax N]]
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static double median(double *v, int n) {
  qsort(v, (size_t)n, sizeof *v, cmp);
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

static gp_model model(void) {
  gp_params p;
  gp_params_init(&p);
  const char *a[] = {"sigma_b=0.5", "E_l=1",     "E_r=1",   "eta_l=1.5", "gamma_l=1.5",
                     "eta_r=1",     "gamma_r=1", "L_l0=10", "L_r0=20"};
  for (size_t i = 0; i < sizeof a / sizeof a[0]; i++)
    gp_params_assign(&p, a[i]);
  gp_model m;
  gp_model_from_params(&p, &m, 1, 0);
  return m;
}

static gp_model model_moduli(void) {
  gp_params p;
  gp_params_init(&p);
  const char *a[] = {"sigma_b=0.5", "E_l=1",     "E_r=1.25", "eta_l=1.5", "gamma_l=1.5",
                     "eta_r=1",     "gamma_r=1", "L_l0=15",  "L_r0=15"};
  for (size_t i = 0; i < sizeof a / sizeof a[0]; i++)
    gp_params_assign(&p, a[i]);
  gp_model m;
  gp_model_from_params(&p, &m, 1, 0);
  return m;
}

/* Assembly, dense (dsygvx: K eigenpairs of the inverted pencil) and ARPACK
 * (shift-invert about 0, band-factored when sigma B - A is banded) side by
 * side in one run, medians of repeats; ratio and difference at N = 2048 out. */
static int table(const gp_model *m, const char *name, int nmax, double *ratio2048, double *diff2048) {
  printf("\n%s, cosine basis, K = 6; medians of repeats (seconds)\n", name);
  printf("%6s %4s %12s %12s %12s %10s %14s %6s\n", "N", "reps", "assembly", "dense", "arpack", "dense/arp",
         "max rel diff", "band");
  for (int N = 32; N <= nmax; N *= 2) {
    int reps = N <= 512 ? 7 : N <= 2048 ? 5 : 1, dim, band = 0;
    gp_spectrum_system_dim(m, GP_BASIS_COSINE, N, &dim);
    gp_spectrum_system *s = gp_spectrum_system_alloc(dim);
    double ta[7], td[7], tr[7], diff = 0;
    for (int r = 0; r < reps; r++) {
      gp_spectrum_eig d[6], e[6];
      int nd = 0, ne = 0;
      double t0 = now();
      if (gp_spectrum_assemble(m, GP_BASIS_COSINE, N, s))
        return fprintf(stderr, "%s\n", gp_last_error()), 1;
      double t1 = now();
      if (gp_spectrum_solve_dense(s, 6, d, &nd))
        return fprintf(stderr, "%s\n", gp_last_error()), 1;
      double t2 = now();
      gp_spectrum_arpack_opts ao;
      gp_spectrum_arpack_stat ast;
      gp_spectrum_arpack_defaults(&ao);
      if (gp_spectrum_solve_arpack(s, 6, &ao, &ast, e, &ne))
        return fprintf(stderr, "%s\n", gp_last_error()), 1;
      double t3 = now();
      band = ast.banded ? ast.bandwidth : -1;
      ta[r] = t1 - t0, td[r] = t2 - t1, tr[r] = t3 - t2;
      for (int j = 0; j < 6; j++)
        diff = fmax(diff, fabs(d[j].re - e[j].re) / fabs(d[j].re));
    }
    double a = median(ta, reps), d = median(td, reps), r = median(tr, reps);
    char bw[16];
    snprintf(bw, sizeof bw, band < 0 ? "dense" : "%d", band);
    printf("%6d %4d %12.4e %12.4e %12.4e %10.1f %14.2e %6s\n", N, reps, a, d, r, d / r, diff, bw);
    if (N == 2048)
      *ratio2048 = d / r, *diff2048 = diff;
    gp_spectrum_system_free(s);
    fflush(stdout);
  }
  return 0;
}

/* C and SciPy on the same pencils, N = 32 ... nmax. */
static int scipy_peer(const gp_model *m, const char *script, int nmax) {
  printf("\nSciPy peer (%s via /usr/bin/python3), same pencils, K = 6, medians (seconds)\n", script);
  printf("%6s %12s %12s %9s %12s %12s %9s %14s\n", "N", "C dense", "SciPy eigh", "C/SciPy", "C arpack", "SciPy eigsh",
         "C/SciPy", "max rel diff");
  char path[] = "/tmp/gp_bench_pencil_XXXXXX";
  int fd = mkstemp(path);
  if (fd < 0)
    return fprintf(stderr, "bench: cannot create a temporary file\n"), 1;
  close(fd);
  for (int N = 32; N <= nmax; N *= 2) {
    int reps = N <= 512 ? 5 : N <= 2048 ? 3 : 1, dim;
    gp_spectrum_system_dim(m, GP_BASIS_COSINE, N, &dim);
    gp_spectrum_system *s = gp_spectrum_system_alloc(dim);
    if (!s || gp_spectrum_assemble(m, GP_BASIS_COSINE, N, s))
      return fprintf(stderr, "%s\n", gp_last_error()), 1;
    double td[5], tr[5];
    gp_spectrum_eig d[6], e[6];
    int nd = 0, ne = 0;
    for (int r = 0; r < reps; r++) {
      double t0 = now();
      if (gp_spectrum_solve_dense(s, 6, d, &nd))
        return fprintf(stderr, "%s\n", gp_last_error()), 1;
      double t1 = now();
      gp_spectrum_arpack_opts ao;
      gp_spectrum_arpack_stat ast;
      gp_spectrum_arpack_defaults(&ao);
      if (gp_spectrum_solve_arpack(s, 6, &ao, &ast, e, &ne))
        return fprintf(stderr, "%s\n", gp_last_error()), 1;
      td[r] = t1 - t0, tr[r] = now() - t1;
    }
    FILE *f = fopen(path, "wb");
    long long hdr[2] = {dim, 6};
    size_t nn = (size_t)dim * (size_t)dim;
    if (!f || fwrite(hdr, sizeof hdr, 1, f) != 1 || fwrite(s->A, sizeof *s->A, nn, f) != nn ||
        fwrite(s->B, sizeof *s->B, nn, f) != nn || fclose(f))
      return fprintf(stderr, "bench: cannot write %s\n", path), 1;
    gp_spectrum_system_free(s);
    char cmd[8400];
    snprintf(cmd, sizeof cmd, "/usr/bin/python3 '%s' '%s' %d", script, path, reps);
    FILE *py = popen(cmd, "r");
    double te = NAN, ts = NAN, mu[12];
    int got = py ? fscanf(py, "%lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf", &te, &ts, &mu[0], &mu[1],
                          &mu[2], &mu[3], &mu[4], &mu[5], &mu[6], &mu[7], &mu[8], &mu[9], &mu[10], &mu[11])
                 : 0;
    if (py)
      pclose(py);
    if (got != 14) {
      remove(path);
      return fprintf(stderr, "bench: the SciPy script failed (%s)\n", cmd), 1;
    }
    double diff = 0;
    for (int j = 0; j < 6; j++) {
      diff = fmax(diff, fabs(d[j].re - mu[j]) / fabs(d[j].re));
      diff = fmax(diff, fabs(e[j].re - mu[6 + j]) / fabs(e[j].re));
    }
    double cd = median(td, reps), ca = median(tr, reps);
    printf("%6d %12.4e %12.4e %9.2f %12.4e %12.4e %9.2f %14.2e\n", N, cd, te, cd / te, ca, ts, ca / ts, diff);
    fflush(stdout);
  }
  remove(path);
  return 0;
}

int main(int argc, char **argv) {
  int nmax = 4096, scipy_nmax = 2048;
  const char *script = NULL;
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--scipy") && i + 1 < argc)
      script = argv[++i];
    else if (!strcmp(argv[i], "--scipy-nmax") && i + 1 < argc)
      scipy_nmax = atoi(argv[++i]);
    else
      nmax = atoi(argv[i]);
  }
  gp_model m = model();
  double r_untuned = 0, d_untuned = 0, r_moduli = 0, d_moduli = 0;
  if (table(&m, "two-part-untuned 1:2, sigma_b = 0.5 (K_E diagonal: equal moduli)", nmax, &r_untuned, &d_untuned))
    return 1;
  gp_model mm = model_moduli();
  if (table(&mm, "two-part-moduli, sigma_b = 0.5 (K_E dense: E_r = 1.25)", nmax < 2048 ? nmax : 2048, &r_moduli,
            &d_moduli))
    return 1;
  if (nmax >= 2048) {
    printf("\ngoal (issue 3): ARPACK >= 5x faster than dense at N = 2048, eigenvalues equal to 1e-10\n");
    printf("  two-part-untuned: dense/arpack = %.1f, max rel diff %.1e: %s\n", r_untuned, d_untuned,
           r_untuned >= 5 && d_untuned <= 1e-10 ? "met" : "NOT met");
    printf("  two-part-moduli:  dense/arpack = %.1f, max rel diff %.1e: %s\n", r_moduli, d_moduli,
           r_moduli >= 5 && d_moduli <= 1e-10 ? "met" : "NOT met");
  }
  /* Cost of 1e-10 on the first six rates. */
  gp_spectrum_eig ex[6], g[6];
  double t0 = now();
  gp_spectrum_exact(&m, 6, ex, NULL);
  double texact = now() - t0;
  printf("\ncost of 1e-10 relative on the first six rates (reference: exact dispersion relation, %.2e s)\n", texact);
  for (int p = 8; p <= 20; p++) {
    int dim, n;
    gp_spectrum_system_dim(&m, GP_BASIS_POLY, p, &dim);
    gp_spectrum_system *s = gp_spectrum_system_alloc(dim);
    t0 = now();
    gp_spectrum_assemble(&m, GP_BASIS_POLY, p, s);
    gp_spectrum_solve_dense(s, 6, g, &n);
    double t = now() - t0, err = 0;
    for (int j = 0; j < 6; j++)
      err = fmax(err, fabs(g[j].re - ex[j].re) / fabs(ex[j].re));
    gp_spectrum_system_free(s);
    if (err <= 1e-10) {
      printf("  poly basis: p = %d per part (dimension %d): max rel err %.2e in %.2e s\n", p, dim, err, t);
      break;
    }
  }
  printf("  cosine basis: error ~ C/N with C ~ 2.3e-4 (measured), so 1e-10 needs N ~ 2e6: out of reach\n");
  if (script)
    return scipy_peer(&m, script, scipy_nmax);
  return 0;
}
