/*
 * bench_spectrum.c - timings of the spectrum module (a benchmark: prints
 * figures, asserts nothing).
 *
 * Main table (issue 15): every two-part scene (at sigma_b = 0.5, where the
 * uniform state is steady) and the active cases S1 and S3 with rho_bc =
 * rho0 and neumann, in the per-part polynomial basis at pencil dimension
 * ~ DIM (default 2048: p = DIM/2 per part), the basis that is accurate
 * there (every eigenvalue is checked against the exact relation,
 * gp_spectrum_exact).  Dense (dsygvx on the inverted pencil, K = 6
 * eigenpairs; dggev + inverse iteration for the active pencils) and ARPACK
 * (shift-invert; band-factored after a reverse Cuthill-McKee ordering,
 * banded.c; for the active pencils with the shift planned as
 * gp_spectrum_compute plans it: a coarse dense solve at N = 48, whose time
 * is counted in ARPACK's) on the same pencil, runs alternated (dense first
 * in even runs, ARPACK first in odd ones); per case the median wall and CPU
 * (process, all threads) times, the ratio of the medians and the smallest
 * per-run ratio, and the largest relative differences dense-ARPACK and
 * ARPACK-exact.
 *
 * --cosine NMAX adds the former tables: the cosine basis N = 32 ... NMAX for
 * two-part-untuned 1:2 (K_E diagonal) and two-part-moduli (K_E dense), and
 * the cost of 1e-10 per method; --scipy SCRIPT (bench/spectrum_scipy.py)
 * solves the cosine pencils also with SciPy (eigh, eigsh) through
 * /usr/bin/python3, side by side.
 * Usage: bench_spectrum [DIM] [--runs R] [--active-runs R] [--no-active]
 *                       [--no-imposed] [--cosine NMAX] [--scipy SCRIPT [--scipy-nmax N]]
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"
#include "spectrum/spectrum_impl.h"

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

static double cpu(void) {
  struct timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static gp_model model_of(const char *const *a) {
  gp_params p;
  gp_params_init(&p);
  for (; *a; a++)
    gp_params_assign(&p, *a);
  gp_model m;
  gp_model_from_params(&p, &m, 1, 0);
  return m;
}

#define KB 6 /* modes compared */
#define KA 8 /* asked of ARPACK for the active pencils (K + 2, as gp_spectrum_compute) */
#define RMAX 15

/* The shift of gp_spectrum_compute's ARPACK path (spectrum.c, plan_shift):
 * coarse dense solve at N = 48, sigma just right of the K least-stable
 * values, nev = the coarse values in the disc about sigma that holds them. */
static int plan(const gp_model *m, int K, gp_spectrum_arpack_opts *ao, gp_spectrum_eig *coarse) {
  int dc, nc = 0;
  gp_spectrum_system_dim(m, GP_BASIS_POLY, 48, &dc);
  gp_spectrum_system *c = gp_spectrum_system_alloc(dc);
  gp_spectrum_eig *e = malloc((size_t)dc * sizeof *e);
  int st =
      !c || !e || gp_spectrum_assemble(m, GP_BASIS_POLY, 48, c) || gp_spectrum_solve_dense(c, dc, e, &nc) || nc < K;
  if (!st) {
    double scale = hypot(e[K - 1].re, e[K - 1].im) + hypot(e[0].re, e[0].im);
    double sigma = fmax(0.0, e[0].re) + 0.05 * scale + 1e-300, R = 0;
    for (int j = 0; j < K; j++)
      R = fmax(R, hypot(e[j].re - sigma, e[j].im));
    int cnt = 0;
    for (int j = 0; j < nc; j++)
      cnt += hypot(e[j].re - sigma, e[j].im) <= 1.05 * R;
    ao->sigma = sigma;
    ao->nev = cnt + 2 + (m->kappa == 0 && m->rho_bc == GP_RHO_BC_NEUMANN);
    memcpy(coarse, e, (size_t)K * sizeof *e);
  }
  gp_spectrum_system_free(c);
  free(e);
  return st;
}

/* Largest relative distance from each of the first K of ref to the nearest of x (conjugates included). */
static double maxdiff(const gp_spectrum_eig *ref, const gp_spectrum_eig *x, int nx, int K) {
  double w = 0;
  for (int j = 0; j < K; j++) {
    double best = INFINITY;
    for (int k = 0; k < nx; k++)
      best = fmin(
          best, fmin(hypot(ref[j].re - x[k].re, ref[j].im - x[k].im), hypot(ref[j].re - x[k].re, ref[j].im + x[k].im)));
    w = fmax(w, best / hypot(ref[j].re, ref[j].im));
  }
  return w;
}

typedef struct bcase {
  const char *name;
  const char *a[12];
} bcase;

static const bcase cases[] = {
    {"two-part-untuned-1to1",
     {"sigma_b=0.5", "E_l=1", "E_r=1", "eta_l=1.5", "gamma_l=1.5", "eta_r=1", "gamma_r=1", "L_l0=15", "L_r0=15", NULL}},
    {"two-part-untuned-1to2",
     {"sigma_b=0.5", "E_l=1", "E_r=1", "eta_l=1.5", "gamma_l=1.5", "eta_r=1", "gamma_r=1", "L_l0=10", "L_r0=20", NULL}},
    {"two-part-untuned-1to3",
     {"sigma_b=0.5", "E_l=1", "E_r=1", "eta_l=1.5", "gamma_l=1.5", "eta_r=1", "gamma_r=1", "L_l0=7.5", "L_r0=22.5",
      NULL}},
    {"two-part-moduli",
     {"sigma_b=0.5", "E_l=1", "E_r=1.25", "eta_l=1.5", "gamma_l=1.5", "eta_r=1", "gamma_r=1", "L_l0=15", "L_r0=15",
      NULL}},
    {"two-part-matched",
     {"sigma_b=0.5", "E_l=1", "E_r=1", "eta_l=2", "gamma_l=2", "eta_r=1", "gamma_r=1", "L_l0=10", "L_r0=20", NULL}},
    {"two-part-mixed",
     {"sigma_b=0.5", "E_l=1", "E_r=3", "eta_l=1", "gamma_l=1", "eta_r=1", "gamma_r=1", "L_l0=15", "L_r0=15", NULL}},
    {"S1 (rho_bc = rho0)", {"zeta=2", "kappa=1", NULL}},
    {"S1 (rho_bc = neumann)", {"zeta=2", "kappa=1", "rho_bc=neumann", NULL}},
    {"S3 (rho_bc = rho0)", {"zeta=2", "kappa=0.1", NULL}},
    {"S3 (rho_bc = neumann)", {"zeta=2", "kappa=0.1", "rho_bc=neumann", NULL}},
};

/* Dense and ARPACK on the same poly pencil of dimension ~ target, runs alternated. */
static int poly_case(const bcase *c, int target, int runs, double *ratio_med, double *ratio_min, double *dexact) {
  gp_model m = model_of(c->a);
  int p = target / 2, dim;
  gp_spectrum_system_dim(&m, GP_BASIS_POLY, p, &dim);
  gp_spectrum_system *s = gp_spectrum_system_alloc(dim);
  double t0 = now();
  if (!s || gp_spectrum_assemble(&m, GP_BASIS_POLY, p, s))
    return fprintf(stderr, "%s: %s\n", c->name, gp_last_error()), 1;
  double tasm = now() - t0;
  gp_spectrum_eig ex[KB];
  if (gp_spectrum_exact(&m, KB, ex, NULL))
    return fprintf(stderr, "%s: exact: %s\n", c->name, gp_last_error()), 1;
  double td[RMAX], ta[RMAX], cd[RMAX], ca[RMAX], rr[RMAX], rc[RMAX], dda = 0, dax = 0, ddx = 0;
  int bw = -1;
  for (int r = 0; r < runs; r++) {
    gp_spectrum_eig d[KA], e[KA];
    int nd = 0, ne = 0;
    for (int half = 0; half < 2; half++) {
      int arp = (r % 2) ^ half; /* even runs: dense, ARPACK; odd: ARPACK, dense */
      double w0 = now(), c0 = cpu();
      if (arp) {
        gp_spectrum_arpack_opts ao;
        gp_spectrum_arpack_stat ast;
        gp_spectrum_arpack_defaults(&ao);
        int K = s->symmetric ? KB : KA;
        gp_spectrum_eig coarse[KA];
        if (!s->symmetric && plan(&m, K, &ao, coarse))
          return fprintf(stderr, "%s: shift plan: %s\n", c->name, gp_last_error()), 1;
        /* the complex-shift completion where the real shift missed a coarse value (arpack.c) */
        if (gp_spectrum_solve_arpack_near(s, K, &ao, coarse, s->symmetric ? 0 : K, K, &ast, e, &ne))
          return fprintf(stderr, "%s: arpack: %s\n", c->name, gp_last_error()), 1;
        ta[r] = now() - w0, ca[r] = cpu() - c0;
        bw = ast.banded ? ast.bandwidth : -1;
      } else {
        if (gp_spectrum_solve_dense(s, KB, d, &nd))
          return fprintf(stderr, "%s: dense: %s\n", c->name, gp_last_error()), 1;
        td[r] = now() - w0, cd[r] = cpu() - c0;
      }
    }
    rr[r] = td[r] / ta[r], rc[r] = cd[r] / ca[r];
    dda = fmax(dda, maxdiff(d, e, ne, KB));
    dax = fmax(dax, maxdiff(ex, e, ne, KB));
    ddx = fmax(ddx, maxdiff(ex, d, nd, KB));
  }
  double mtd = median(td, runs), mta = median(ta, runs), mcd = median(cd, runs), mca = median(ca, runs);
  double rmin = rr[0], cmin = rc[0];
  for (int r = 1; r < runs; r++)
    rmin = fmin(rmin, rr[r]), cmin = fmin(cmin, rc[r]);
  char bws[16];
  snprintf(bws, sizeof bws, bw < 0 ? "dense" : "%d", bw);
  printf("%-22s %5d %4d %8.2f %9.3f %9.3f %9.4f %9.4f %7.1f %7.1f %7.1f %7.1f %5s %9.1e %9.1e %9.1e\n", c->name, dim,
         runs, tasm, mtd, mcd, mta, mca, mtd / mta, rmin, mcd / mca, cmin, bws, dda, ddx, dax);
  fflush(stdout);
  *ratio_med = mtd / mta, *ratio_min = rmin, *dexact = fmax(dax, dda);
  gp_spectrum_system_free(s);
  return 0;
}

int main(int argc, char **argv) {
  int target = 2048, runs = 5, aruns = 3, active = 1, imposed = 1, nmax = 0, scipy_nmax = 2048;
  const char *script = NULL;
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--scipy") && i + 1 < argc)
      script = argv[++i];
    else if (!strcmp(argv[i], "--scipy-nmax") && i + 1 < argc)
      scipy_nmax = atoi(argv[++i]);
    else if (!strcmp(argv[i], "--cosine") && i + 1 < argc)
      nmax = atoi(argv[++i]);
    else if (!strcmp(argv[i], "--runs") && i + 1 < argc)
      runs = atoi(argv[++i]);
    else if (!strcmp(argv[i], "--active-runs") && i + 1 < argc)
      aruns = atoi(argv[++i]);
    else if (!strcmp(argv[i], "--no-active"))
      active = 0;
    else if (!strcmp(argv[i], "--no-imposed"))
      imposed = 0;
    else
      target = atoi(argv[i]);
  }
  if (target < 64 || target > 8192 || runs < 1 || runs > RMAX || aruns < 1 || aruns > RMAX) {
    fprintf(stderr, "bench_spectrum: DIM must be in [64, 8192], --runs and --active-runs in [1, %d]\n", RMAX);
    return 2;
  }
  printf("poly basis (p = %d per part), K = %d; dense and ARPACK on the same pencil, runs alternated;\n", target / 2,
         KB);
  printf("medians of wall and CPU (all threads) seconds; ratio = dense/ARPACK (of the medians, and the least run),\n"
         "wall and CPU; band = bandwidth of the ordered shift-invert matrix; max relative differences\n");
  printf("%-22s %5s %4s %8s %9s %9s %9s %9s %7s %7s %7s %7s %5s %9s %9s %9s\n", "case", "dim", "runs", "assembly",
         "dense", "dense cpu", "arpack", "arp cpu", "ratio", "min", "cpu rat", "cpu min", "band", "dense-arp",
         "dense-ex", "arpack-ex");
  int ncase = (int)(sizeof cases / sizeof cases[0]), met = 0, tried = 0;
  for (int k = 0; k < ncase; k++) {
    int act = strncmp(cases[k].name, "two-part", 8) != 0;
    if ((act && !active) || (!act && !imposed))
      continue;
    double rm, rmin, dx;
    if (poly_case(&cases[k], target, act ? aruns : runs, &rm, &rmin, &dx))
      return 1;
    tried++;
    met += rmin >= 5 && dx <= 1e-10; /* wall time, every run */
  }
  printf("\ngoal (issue 15): ARPACK >= 5x faster than dense at dimension %d in every run, eigenvalues within 1e-10 "
         "of the exact relation: %d of %d cases %s\n",
         target, met, tried, met == tried ? "met" : "NOT met");
  if (nmax <= 0)
    return 0;
  gp_model m = model();
  double r_untuned = 0, d_untuned = 0, r_moduli = 0, d_moduli = 0;
  if (table(&m, "two-part-untuned 1:2, sigma_b = 0.5 (K_E diagonal: equal moduli)", nmax, &r_untuned, &d_untuned))
    return 1;
  gp_model mm = model_moduli();
  if (table(&mm, "two-part-moduli, sigma_b = 0.5 (K_E dense: E_r = 1.25)", nmax < 2048 ? nmax : 2048, &r_moduli,
            &d_moduli))
    return 1;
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
