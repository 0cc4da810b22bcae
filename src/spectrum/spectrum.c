/*
 * spectrum.c - linear stability of the steady state: assemble at N, solve,
 * solve again at 2N and certify each eigenvalue by its drift (the
 * resolution check of Dedalus' eigentools and of Chebfun: an eigenvalue is
 * reported as resolved only if it survives doubling the basis; Boyd,
 * Chebyshev and Fourier Spectral Methods, 2nd ed., Sec. 7.5).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"
#include "spectrum/spectrum_impl.h"

/* Refuse pencils whose dense storage would pass this many bytes. */
#define GP_SPECTRUM_MEM_LIMIT (6.0e9)

const char *gp_spectrum_solver_name(gp_spectrum_solver s) {
  switch (s) {
  case GP_SOLVER_AUTO:
    return "auto";
  case GP_SOLVER_DENSE:
    return "dense";
  case GP_SOLVER_ARPACK:
    return "arpack";
  case GP_SOLVER_EXACT:
    return "exact";
  }
  return "?";
}

int gp_spectrum_solver_parse(const char *w) {
  for (int s = GP_SOLVER_AUTO; s <= GP_SOLVER_EXACT; s++)
    if (strcmp(w, gp_spectrum_solver_name((gp_spectrum_solver)s)) == 0)
      return s;
  return -1;
}

void gp_spectrum_opts_defaults(gp_spectrum_opts *o) {
  o->nmodes = 6;
  o->nbasis = 64;
  o->solver = GP_SOLVER_AUTO;
  o->basis = GP_BASIS_COSINE;
  o->check = 1;
  o->drift_tol = 1e-8;
  o->tol = 1e-10;
  o->eigenfunctions = 0;
}

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Bytes the solver needs for a pencil of dimension n (A, B, copies, vectors). */
static double bytes_needed(int n, gp_spectrum_solver s) {
  double nn = (double)n * (double)n * 8.0;
  return (s == GP_SOLVER_ARPACK ? 3.0 : 5.0) * nn;
}

/* Shift for the non-symmetric ARPACK solve.  Shift-invert finds the
 * eigenvalues nearest sigma, which need not be the least stable (the
 * oscillatory instability of the active model lies further from 0 than
 * stable real modes).  A coarse dense solve (N = 48 at most) locates the K
 * least-stable modes; sigma is put just right of them and nev is the
 * number of coarse eigenvalues in the disc about sigma that holds them,
 * so that the K least-stable modes are among the Ritz values returned. */
static int plan_shift(const gp_model *m, const gp_spectrum_opts *o, int N, int K, gp_spectrum_arpack_opts *ao) {
  int Nc = N < 48 ? N : 48, dc, st, nc = 0;
  if ((st = gp_spectrum_system_dim(m, o->basis, Nc, &dc)))
    return st;
  gp_spectrum_system *c = gp_spectrum_system_alloc(dc);
  gp_spectrum_eig *e = malloc((size_t)dc * sizeof *e);
  if (!c || !e) {
    gp_spectrum_system_free(c);
    free(e);
    return gp_error(GP_ENOMEM, "spectrum: no memory for the coarse solve that places the ARPACK shift");
  }
  st = gp_spectrum_assemble(m, o->basis, Nc, c);
  if (!st)
    st = gp_spectrum_solve_dense(c, dc, e, &nc);
  if (!st && nc < K)
    st = gp_error(GP_EINVAL, "spectrum: the coarse solve has only %d modes, fewer than K = %d", nc, K);
  if (!st) {
    double scale = hypot(e[K - 1].re, e[K - 1].im) + hypot(e[0].re, e[0].im);
    double sigma = fmax(0.0, e[0].re) + 0.05 * scale + 1e-300;
    double R = 0;
    for (int j = 0; j < K; j++)
      R = fmax(R, hypot(e[j].re - sigma, e[j].im));
    int cnt = 0;
    for (int j = 0; j < nc; j++)
      if (hypot(e[j].re - sigma, e[j].im) <= 1.05 * R)
        cnt++;
    ao->sigma = sigma;
    ao->nev = cnt + 2 + (m->kappa == 0 && m->rho_bc == GP_RHO_BC_NEUMANN);
  }
  gp_spectrum_system_free(c);
  free(e);
  return st;
}

static int solve_at(const gp_model *m, const gp_spectrum_opts *o, gp_spectrum_solver solver, int N, int K,
                    gp_spectrum_eig *out, int *nout, int *dim, double *sigma_out, int *nev_out) {
  int st, d;
  if ((st = gp_spectrum_system_dim(m, o->basis, N, &d)))
    return st;
  *dim = d;
  if (bytes_needed(d, solver) > GP_SPECTRUM_MEM_LIMIT)
    return gp_error(GP_ENOMEM,
                    "spectrum: N = %d gives a pencil of dimension %d that needs %.3g GB with the %s solver; the "
                    "limit is %.3g GB: lower --basis%s",
                    N, d, bytes_needed(d, solver) / 1e9, gp_spectrum_solver_name(solver), GP_SPECTRUM_MEM_LIMIT / 1e9,
                    o->check ? " (the drift check also solves at 2N)" : "");
  gp_spectrum_system *s = gp_spectrum_system_alloc(d);
  if (!s)
    return gp_error(GP_ENOMEM, "spectrum: no memory for a pencil of dimension %d", d);
  if (K > d - (solver == GP_SOLVER_ARPACK ? 3 : 0)) {
    gp_spectrum_system_free(s);
    return gp_error(GP_EINVAL, "spectrum: %d modes asked for but the pencil has dimension %d at N = %d; raise --basis",
                    K, d, N);
  }
  gp_spectrum_arpack_opts ao;
  gp_spectrum_arpack_defaults(&ao);
  if (solver == GP_SOLVER_ARPACK && m->drive == GP_DRIVE_ACTIVE)
    st = plan_shift(m, o, N, K, &ao);
  if (!st)
    st = gp_spectrum_assemble(m, o->basis, N, s);
  if (!st) {
    if (solver == GP_SOLVER_ARPACK) {
      st = gp_spectrum_solve_arpack(s, K, &ao, out, nout);
      if (sigma_out)
        *sigma_out = ao.sigma, *nev_out = ao.nev;
    } else {
      st = gp_spectrum_solve_dense(s, K, out, nout);
    }
  }
  gp_spectrum_system_free(s);
  if (!st) /* never a partial or NaN spectrum */
    for (int j = 0; j < *nout; j++)
      if (!isfinite(out[j].re) || !isfinite(out[j].im))
        return gp_error(GP_EOVERFLOW, "spectrum: eigenvalue %d is not finite", j + 1);
  return st;
}

int gp_spectrum_compute(const gp_model *m, const gp_spectrum_opts *o, gp_spectrum_result *r) {
  memset(r, 0, sizeof *r);
  int K = o->nmodes, N = o->nbasis, st;
  double lam[2];
  if ((st = gp_spectrum_check_model(m, lam)))
    return st;
  if (K < 1 || K > GP_SPECTRUM_MODES_MAX)
    return gp_error(GP_EINVAL, "spectrum: --modes K = %d must be an integer from 1 to %d", K, GP_SPECTRUM_MODES_MAX);
  if (N < K + 1 || N > GP_SPECTRUM_NBASIS_MAX)
    return gp_error(GP_EINVAL, "spectrum: --basis N = %d must be an integer from K + 1 = %d to %d", N, K + 1,
                    GP_SPECTRUM_NBASIS_MAX);
  double t0 = now();
  gp_spectrum_solver solver = o->solver;
  r->neutral_modes = 1 + (m->drive == GP_DRIVE_ACTIVE && m->kappa == 0 && m->rho_bc == GP_RHO_BC_NEUMANN);
  if (solver == GP_SOLVER_EXACT) {
    st = gp_spectrum_exact(m, K, r->eig, &r->roots_counted);
    if (st)
      return st;
    r->n = K;
  } else {
    int d;
    if ((st = gp_spectrum_system_dim(m, o->basis, N, &d)))
      return st;
    if (solver == GP_SOLVER_AUTO)
      solver = d <= 1200 ? GP_SOLVER_DENSE : GP_SOLVER_ARPACK;
    if (o->check) { /* refuse before allocating anything */
      int d2;
      if ((st = gp_spectrum_system_dim(m, o->basis, 2 * N, &d2)))
        return st;
      if (bytes_needed(d2, solver) > GP_SPECTRUM_MEM_LIMIT)
        return gp_error(GP_ENOMEM,
                        "spectrum: the drift check at 2N = %d needs %.3g GB (limit %.3g GB); lower --basis or "
                        "give --no-check",
                        2 * N, bytes_needed(d2, solver) / 1e9, GP_SPECTRUM_MEM_LIMIT / 1e9);
    }
    int nout = 0;
    if ((st = solve_at(m, o, solver, N, K, r->eig, &nout, &r->dim, &r->sigma, &r->nev)))
      return st;
    r->n = nout;
    if (o->check) {
      int K2 = solver == GP_SOLVER_ARPACK ? K + 2 : 2 * K + 4, n2 = 0, d2;
      /* no more modes than the 2N pencil has (small bases: two parts at N = 8 give 15) */
      if ((st = gp_spectrum_system_dim(m, o->basis, 2 * N, &d2)))
        return st;
      int kmax = d2 - (solver == GP_SOLVER_ARPACK ? 3 : 0);
      if (K2 > kmax)
        K2 = kmax > K ? kmax : K;
      gp_spectrum_eig *e2 = malloc((size_t)K2 * sizeof *e2);
      if (!e2)
        return gp_error(GP_ENOMEM, "spectrum: no memory");
      st = solve_at(m, o, solver, 2 * N, K2, e2, &n2, &d2, NULL, NULL);
      if (st) {
        free(e2);
        return st;
      }
      for (int j = 0; j < r->n; j++) {
        double best = INFINITY, ref = 0;
        for (int k = 0; k < n2; k++) {
          double dd = hypot(r->eig[j].re - e2[k].re, r->eig[j].im - e2[k].im);
          if (dd < best)
            best = dd, ref = hypot(e2[k].re, e2[k].im);
        }
        r->eig[j].drift = ref > 0 ? best / ref : best;
      }
      free(e2);
    }
  }
  r->solver = solver;
  r->checked = solver == GP_SOLVER_EXACT || o->check;
  r->stable = 1;
  for (int j = 0; j < r->n; j++) {
    gp_spectrum_eig *e = &r->eig[j];
    e->resolved = solver == GP_SOLVER_EXACT ? 1 : (o->check ? e->drift <= o->drift_tol : 0);
    if (!e->resolved && r->checked)
      r->unresolved++;
    if (e->re >= 0)
      r->stable = 0;
    if (e->im != 0)
      r->oscillatory = 1;
  }
  r->seconds = now() - t0;
  return GP_OK;
}

const char *gp_spectrum_basis_name(gp_spectrum_basis b) { return b == GP_BASIS_POLY ? "poly" : "cosine"; }

int gp_spectrum_basis_parse(const char *word) {
  if (!strcmp(word, "cosine"))
    return GP_BASIS_COSINE;
  if (!strcmp(word, "poly"))
    return GP_BASIS_POLY;
  return -1;
}
