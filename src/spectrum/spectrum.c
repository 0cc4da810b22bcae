/*
 * spectrum.c - linear stability of the steady state: assemble at N, solve,
 * solve again at 2N and certify each eigenvalue by its drift (the
 * resolution check of Dedalus' eigentools and of Chebfun: an eigenvalue is
 * reported as resolved only if it survives doubling the basis; Boyd,
 * Chebyshev and Fourier Spectral Methods, 2nd ed., Sec. 7.5).
 */
#include <complex.h>
#include <float.h>
#include <lapacke.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"
#include "spectrum/spectrum_impl.h"

/* Refuse pencils whose dense storage would pass this many bytes. */
#define GP_SPECTRUM_MEM_LIMIT (6.0e9)
/* The certified default's poly ladder goes on with ARPACK (band form) up to this pencil dimension
 * (poly N = 1024 for one part); the dense levels stop at 512. */
#define GP_SPECTRUM_LADDER_ARPACK_CAP 2100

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
  o->drift_tol = 0;
  o->fixed_basis = 0;
  o->fixed_family = 0;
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
const char *gp_spectrum_method_name(gp_spectrum_method m) {
  switch (m) {
  case GP_METHOD_CLOSED_FORM:
    return "closed_form";
  case GP_METHOD_DISPERSION:
    return "dispersion";
  case GP_METHOD_GALERKIN:
    return "galerkin";
  default:
    return "none";
  }
}

/* Shift for the non-symmetric ARPACK solve.  Shift-invert finds the
 * eigenvalues nearest sigma, which need not be the least stable (the
 * oscillatory instability of the active model lies further from 0 than
 * stable real modes).  A coarse dense solve (N = 48 at most) locates the K
 * least-stable modes; sigma is put just right of them and nev is the
 * number of coarse eigenvalues in the disc about sigma that holds them,
 * so that the K least-stable modes are among the Ritz values returned. */
static void plan_from(const gp_model *m, const gp_spectrum_eig *e, int nc, int K, gp_spectrum_arpack_opts *ao,
                      gp_spectrum_eig *coarse) {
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
  memcpy(coarse, e, (size_t)K * sizeof *e);
}

static double local_band_beyond(const gp_model *m, int N, int *part, double *n_hi);

/* wide: no level before this one to take targets from (a forced pair): the coarse solve goes on to 96, 192,
 * ... while the active model's locally unstable band reaches past its window n <= Nc/2 (the least stable may
 * be there: zeta = 3.7, kappa = 1, neumann, n = 51), up to dense dimension 512 and N/2. */
static int plan_shift(const gp_model *m, gp_spectrum_basis fam, int N, int K, int wide, gp_spectrum_arpack_opts *ao,
                      gp_spectrum_eig *coarse) {
  int Nc = N < 48 ? N : 48, dc, st, nc = 0, lp;
  double nh;
  if ((st = gp_spectrum_system_dim(m, fam, Nc, &dc)))
    return st;
  while (wide && m->drive == GP_DRIVE_ACTIVE && 4 * Nc <= N && local_band_beyond(m, Nc, &lp, &nh) > 1) {
    int d2;
    if (gp_spectrum_system_dim(m, fam, 2 * Nc, &d2) || d2 > 512)
      break;
    Nc *= 2, dc = d2;
  }
  gp_spectrum_system *c = gp_spectrum_system_alloc(dc);
  gp_spectrum_eig *e = malloc((size_t)dc * sizeof *e);
  if (!c || !e) {
    gp_spectrum_system_free(c);
    free(e);
    return gp_error(GP_ENOMEM, "spectrum: no memory for the coarse solve that places the ARPACK shift");
  }
  st = gp_spectrum_assemble(m, fam, Nc, c);
  if (!st)
    st = gp_spectrum_solve_dense(c, dc, e, &nc);
  if (!st && nc < K)
    st = gp_error(GP_EINVAL, "spectrum: the coarse solve has only %d modes, fewer than K = %d", nc, K);
  if (!st)
    plan_from(m, e, nc, K, ao, coarse);
  gp_spectrum_system_free(c);
  free(e);
  return st;
}

static double dist_conj(const gp_spectrum_eig *a, const gp_spectrum_eig *b) {
  return fmin(hypot(a->re - b->re, a->im - b->im), hypot(a->re - b->re, a->im + b->im));
}

/* nvec: the dense solve computes eigenvectors and residuals of the first nvec
 * eigenvalues only (a level that is only compared against needs none). */
static int solve_at(const gp_model *m, gp_spectrum_basis fam, gp_spectrum_solver solver, int N, int K, int nvec,
                    const gp_spectrum_eig *prev, int nprev, gp_spectrum_eig *out, int *nout, int *dim,
                    double *sigma_out, gp_spectrum_arpack_stat *ast) {
  int st, d;
  if ((st = gp_spectrum_system_dim(m, fam, N, &d)))
    return st;
  *dim = d;
  if (bytes_needed(d, solver) > GP_SPECTRUM_MEM_LIMIT)
    return gp_error(GP_ENOMEM,
                    "spectrum: N = %d gives a pencil of dimension %d that needs %.3g GB with the %s solver; the "
                    "limit is %.3g GB: lower --basis",
                    N, d, bytes_needed(d, solver) / 1e9, gp_spectrum_solver_name(solver), GP_SPECTRUM_MEM_LIMIT / 1e9);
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
  gp_spectrum_eig *coarse = NULL, *check = NULL, *tg = NULL;
  int ntg = 0;
  if (solver == GP_SOLVER_ARPACK && m->drive == GP_DRIVE_ACTIVE) {
    int have_prev = prev && nprev >= K;
    coarse = malloc((size_t)K * sizeof *coarse);
    tg = malloc((size_t)(K + (have_prev ? nprev : 0)) * sizeof *tg);
    st = coarse && tg ? plan_shift(m, fam, N, K, !have_prev, &ao, coarse) : gp_error(GP_ENOMEM, "spectrum: no memory");
    /* ARPACK's targets: the coarse solve's K least stable and the previous level's, which reach modes the
     * N = 48 coarse solve does not (zeta = 3.7, kappa = 1, neumann: the 5th and 6th least stable are the n =
     * 51 pair, beyond the coarse window; the level at N = 768 missed them while its drift against the level
     * before looked fine).  The real shift stays planned from the coarse values (its disc, through the
     * farthest real target, keeps clear of the complex ones: planned from the previous level's, its Arnoldi
     * stalled at N = 384; widened to the previous level's real ones, zeta = 3.6, kappa = 0.5, neumann stalled
     * at N = 384); a previous level's value it does not return gets its own shift (arpack.c).  The
     * completeness check below is against both. */
    if (!st) {
      memcpy(tg, coarse, (size_t)K * sizeof *tg);
      ntg = K;
      for (int j = 0; have_prev && j < nprev; j++) {
        int dup = 0;
        for (int t = 0; t < ntg && !dup; t++)
          dup = dist_conj(&prev[j], &tg[t]) <= 1e-3 * hypot(prev[j].re, prev[j].im);
        if (!dup && prev[j].im >= 0)
          tg[ntg++] = prev[j];
      }
    }
    if (!st && have_prev && !(check = malloc((size_t)K * sizeof *check)))
      st = gp_error(GP_ENOMEM, "spectrum: no memory");
    if (check)
      memcpy(check, prev, (size_t)K * sizeof *check);
  }
  if (!st)
    st = gp_spectrum_assemble(m, fam, N, s);
  if (!st) {
    if (solver == GP_SOLVER_ARPACK) {
      st = gp_spectrum_solve_arpack_near(s, K, &ao, tg, ntg, K, ast, out, nout); /* arpack.c */
      if (sigma_out)
        *sigma_out = ast->sigma;
    } else {
      st = gp_spectrum_solve_dense_nvec(s, K, nvec < K ? nvec : K, out, nout);
    }
  }
  gp_spectrum_system_free(s);
  if (!st) /* never a partial or NaN spectrum */
    for (int j = 0; j < *nout; j++) {
      if (!isfinite(out[j].re) || !isfinite(out[j].im)) {
        free(coarse), free(check), free(tg);
        return gp_error(GP_EOVERFLOW, "spectrum: eigenvalue %d is not finite", j + 1);
      }
      out[j].mode = 0;
      out[j].err = NAN; /* cond: the solver's (NAN where it has none yet) */
    }
  /* Completeness of the shift-invert solve: every one of the K least-stable
   * eigenvalues of the coarse dense solve needs an ARPACK eigenvalue within
   * 5% of it; where one is missing, the ARPACK values below its real part
   * cannot be trusted to be the least stable (cond = INFINITY marks
   * them, and the caller's err becomes INFINITY). */
  for (int pass = 0; pass < 2; pass++) {
    const gp_spectrum_eig *ref = pass ? check : coarse;
    for (int c = 0; !st && ref && c < K - 2; c++) { /* the K - 2 wanted (the caller asks for 2 spare) */
      double best = INFINITY;
      for (int j = 0; j < *nout; j++)
        best = fmin(best, dist_conj(&out[j], &ref[c]));
      if (best > 0.05 * hypot(ref[c].re, ref[c].im))
        for (int j = 0; j < *nout; j++)
          if (out[j].re < ref[c].re)
            out[j].cond = INFINITY;
    }
  }
  free(coarse), free(check), free(tg);
  return st;
}

/* Relative drift of fine eigenvalue j against the coarse level: by rank for
 * symmetric pencils, else by the nearest coarse eigenvalue (conjugates
 * alike), which must in turn have fine j (or its conjugate) as its nearest
 * fine eigenvalue; INFINITY without such a match. */
static double drift_of(const gp_spectrum_eig *f, int nf, int j, const gp_spectrum_eig *c, int nc, int symmetric) {
  double a = hypot(f[j].re, f[j].im);
  if (symmetric)
    return j < nc ? fabs(f[j].re - c[j].re) / (a > 0 ? a : 1) : INFINITY;
  int k = -1;
  double best = INFINITY;
  for (int i = 0; i < nc; i++) {
    double d = dist_conj(&f[j], &c[i]);
    if (d < best)
      best = d, k = i;
  }
  if (k < 0)
    return INFINITY;
  /* Another fine eigenvalue nearer to c[k]: j has no match of its own,
   * unless the two are within the drift of each other (a cluster, whose
   * members move by at most the drift plus the cluster's width). */
  double width = 0;
  for (int i = 0; i < nf; i++) {
    int same = i == j || (f[i].re == f[j].re && f[i].im == -f[j].im);
    if (same || !(dist_conj(&f[i], &c[k]) < best))
      continue;
    double sep = dist_conj(&f[i], &f[j]);
    if (sep > 2 * best)
      return INFINITY;
    width = fmax(width, sep);
  }
  return (best + width) / (a > 0 ? a : 1);
}

static void note(char *buf, size_t len, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void note(char *buf, size_t len, const char *fmt, ...) {
  size_t u = strlen(buf);
  if (u + 1 >= len)
    return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(buf + u, len - u, fmt, ap);
  va_end(ap);
}

static int vectors_pass(const gp_model *m, gp_spectrum_basis fam, int P, gp_spectrum_result *r, int want_mode,
                        int want_ef, int want_res);

/* The mode index of delta u = qr + i qi given on npg equispaced points of [0, L0]: the n = 1..nmax
 * maximising |c_n|, c_n = int q cos(n pi X'/L0) (trapezoidal); cos(n pi k/(npg - 1)) from the table
 * ctab (one period, 2 (npg - 1) entries) at n k mod 2 (npg - 1) (exact integer reduction; 37k cos calls
 * per eigenvalue were 12 to 24% of a default dispersion spectrum's CPU time). */
static int dominant_index(const double *qr, const double *qi, int npg, int nmax, const double *ctab) {
  double best = -1;
  int mode = 0;
  for (int n = 1; n <= nmax; n++) {
    double cr = 0, ci = 0;
    for (int k = 0, ik = 0; k < npg; k++, ik = ik + n >= 2 * (npg - 1) ? ik + n - 2 * (npg - 1) : ik + n) {
      double c = ctab[ik], wk = (k == 0 || k == npg - 1) ? 0.5 : 1.0;
      cr += wk * c * qr[k], ci += wk * c * qi[k];
    }
    double a = hypot(cr, ci);
    if (a > best)
      best = a, mode = n;
  }
  return mode;
}

/* The mode-index grid and range: those of the poly pencil at P = 48 (npg = 8 P + 1 points, n <= 2 P). */
enum { MODE_P = 48, MODE_NPG = 8 * MODE_P + 1, MODE_NMAX = 2 * MODE_P };

/* Two parts under imposed stress: the mode index of each real eigenvalue in (-nu_acc, 0) from the
 * relation's own eigenfunction (exact.c), on the grid and with the constant removed as for the pencil's
 * (vectors_pass), instead of the poly P = 48 pencil and inverse iteration (57% of a default two-part
 * spectrum's CPU time); the others (none for the relation's roots) are left to vectors_pass. */
static void exact_modes(const gp_model *m, gp_spectrum_result *r) {
  gp_spectrum_base b;
  if (m->drive != GP_DRIVE_IMPOSED || m->nparts != 2 || gp_spectrum_base_of(m, &b))
    return;
  int npg = MODE_NPG;
  double *q = malloc((4 * (size_t)npg - 2) * sizeof *q), *zero = q + npg, *ctab = q + 2 * npg;
  if (!q)
    return; /* vectors_pass does it (and reports the memory) */
  for (int k = 0; k < npg; k++)
    zero[k] = 0;
  for (int k = 0; k < 2 * (npg - 1); k++)
    ctab[k] = cos(M_PI * k / (npg - 1));
  for (int j = 0; j < r->n; j++) {
    gp_spectrum_eig *e = &r->eig[j];
    if (e->mode || e->im != 0 || gp_spectrum_exact_two_part_q(m, &b, -e->re, npg, q))
      continue;
    double wsum = 0, mq = 0;
    for (int k = 0; k < npg; k++) {
      int a = m->L0 * k / (npg - 1) > m->part[0].L0;
      double w = (k == 0 || k == npg - 1 ? 0.5 : 1.0) * m->part[a].gamma * b.lambda[a];
      wsum += w, mq += w * q[k];
    }
    for (int k = 0; k < npg; k++)
      q[k] -= mq / wsum;
    e->mode = dominant_index(q, zero, npg, MODE_NMAX, ctab);
  }
  free(q);
}

/* The Galerkin path: levels N0, 2 N0, ... (escalate) until every err <= tol
 * or the next pencil would pass dim_cap; a single pair N0, 2 N0 otherwise. */
static int galerkin(const gp_model *m, const gp_spectrum_opts *o, gp_spectrum_solver solver, gp_spectrum_basis fam,
                    int N0, int escalate, int dim_cap, double tol, gp_spectrum_result *r) {
  int K = o->nmodes, st, dA = 0, dB = 0, nA = 0, nB = 0, N = N0;
  /* The ladder of the certified default (auto, poly) goes on past the dense solver's dimension with
   * ARPACK on the band form of the poly pencil (banded.c: 70-600x cheaper than dense at dimension
   * 2048), up to GP_SPECTRUM_LADDER_ARPACK_CAP; every level's values are checked against the level
   * before it by the same drift, whatever the solver. */
  int ladder_arpack = escalate && fam == GP_BASIS_POLY && solver == GP_SOLVER_DENSE && o->solver == GP_SOLVER_AUTO;
  int KX = 2 * K + 4;
  gp_spectrum_eig *eA = malloc((size_t)KX * sizeof *eA), *eB = malloc((size_t)KX * sizeof *eB);
  if (!eA || !eB) {
    free(eA), free(eB);
    return gp_error(GP_ENOMEM, "spectrum: no memory");
  }
  int d0;
  if ((st = gp_spectrum_system_dim(m, fam, N, &d0)))
    goto out;
  int kx = solver == GP_SOLVER_ARPACK ? K + 2 : KX;
  kx = kx > d0 - (solver == GP_SOLVER_ARPACK ? 3 : 0) ? (d0 - (solver == GP_SOLVER_ARPACK ? 3 : 0)) : kx;
  if (kx < K)
    kx = K;
  if ((st = solve_at(m, fam, solver, N, kx, o->check ? 0 : K, NULL, 0, eA, &nA, &dA, &r->sigma, &r->arpack)))
    goto out;
  r->nev = r->arpack.nev;
  if (nA < K) {
    st = gp_error(GP_ENOCONV, "spectrum: only %d of the %d modes were found at N = %d", nA, K, N);
    goto out;
  }
  if (!o->check) {
    memcpy(r->eig, eA, (size_t)K * sizeof *eA);
    r->n = K, r->dim = dA, r->nbasis = N;
    note(r->tried, sizeof r->tried, "galerkin %s N = %d (unchecked); ", gp_spectrum_basis_name(fam), N);
    goto out;
  }
  double cfac = 2.0, worst = INFINITY;
  int first = N, NA = N; /* NA: the basis of eA (the reference; a level that lost values is not) */
  gp_spectrum_solver solver0 = solver, solverA = solver; /* the first level's and eA's solvers */
  for (;;) {
    int d2;
    if ((st = gp_spectrum_system_dim(m, fam, 2 * N, &d2)))
      goto out;
    if (ladder_arpack && d2 > dim_cap)
      solver = GP_SOLVER_ARPACK, r->solver = solver;
    if (bytes_needed(d2, solver) > GP_SPECTRUM_MEM_LIMIT) {
      st = gp_error(GP_ENOMEM,
                    "spectrum: the drift check at 2N = %d needs %.3g GB (limit %.3g GB); lower --basis or "
                    "give --no-check",
                    2 * N, bytes_needed(d2, solver) / 1e9, GP_SPECTRUM_MEM_LIMIT / 1e9);
      goto out;
    }
    kx = solver == GP_SOLVER_ARPACK ? K + 2 : KX;
    kx = kx > d2 - (solver == GP_SOLVER_ARPACK ? 3 : 0) ? (d2 - (solver == GP_SOLVER_ARPACK ? 3 : 0)) : kx;
    if (kx < K)
      kx = K;
    /* where the dense solve would take vectors by inverse iteration anyway (8 kx <= d2), none now: the
     * level may not be the last; the reported ones get theirs afterwards (vectors_pass) */
    int defer = solver == GP_SOLVER_DENSE && m->drive == GP_DRIVE_ACTIVE && 8 * kx <= d2;
    /* ARPACK's shift from the level before (it reaches further than the coarse solve), once it has kx */
    int use_prev = solver == GP_SOLVER_ARPACK && nA >= kx;
    st = solve_at(m, fam, solver, 2 * N, kx, defer ? 0 : K, use_prev ? eA : NULL, use_prev ? nA : 0, eB, &nB, &dB,
                  &r->sigma, &r->arpack);
    if (!st && nB < K)
      st = gp_error(GP_ENOCONV, "spectrum: only %d of the %d modes were found at N = %d", nB, K, 2 * N);
    if (st && ladder_arpack && solver == GP_SOLVER_ARPACK && N > first) {
      /* a level past the dense ones failed: the pair before it stands (flagged where its err is above tol),
       * and the failure is in `tried` */
      note(r->tried, sizeof r->tried, "galerkin poly N = %d (arpack): failed (%s); ", 2 * N, gp_last_error());
      gp_clear_error();
      gp_spectrum_eig *t = eA;
      eA = eB, eB = t, nB = nA, dB = dA, N = NA / 2, st = GP_OK;
      solver = solverA, r->solver = solverA;
      worst = 0;
      for (int j = 0; j < K; j++)
        worst = fmax(worst, eB[j].err);
      break;
    }
    if (st)
      goto out;
    worst = 0;
    for (int j = 0; j < K; j++) {
      double dr = drift_of(eB, nB, j, eA, nA, m->drive != GP_DRIVE_ACTIVE);
      double cond = isnan(eB[j].cond) ? 0 : eB[j].cond; /* INFINITY: ARPACK missed a least-stable mode */
      eB[j].drift = dr;
      eB[j].err = cfac * dr + 16 * DBL_EPSILON * (1 + cond);
      worst = fmax(worst, eB[j].err);
    }
    /* The drift the other way round: every one of the level before's K least stable that was itself well
     * converged (err <= 1e-5; a first level has none) needs a value here within 16 err + 1e-8 of it (relative;
     * neighbours in a cluster are 1e-3 apart and more: zeta = 3.7, kappa = 1, neumann, n = 51, 0.6%), else the
     * values below it are not certified (a solve that misses a mode, ARPACK's, still matches its found
     * values to the level before: zeta = 3.7, kappa = 1, neumann, the n = 51 pair at N = 768), and the
     * level before stays the reference of the next one. */
    int lost = 0;
    for (int c = 0; c < K && c < nA; c++) {
      double a = hypot(eA[c].re, eA[c].im), best = INFINITY;
      if (!(eA[c].err <= 1e-5) || !(eA[c].re > eB[nB - 1].re)) /* or pushed out of this level's window */
        continue;
      for (int j = 0; j < nB; j++)
        best = fmin(best, dist_conj(&eB[j], &eA[c]));
      if (best <= (16 * eA[c].err + 1e-8) * a)
        continue;
      lost++;
      for (int j = 0; j < K; j++)
        if (eB[j].re < eA[c].re)
          eB[j].err = INFINITY, worst = INFINITY;
    }
    if (lost)
      note(r->tried, sizeof r->tried, "galerkin %s N = %d (%s) lacks %d of N = %d's converged values; ",
           gp_spectrum_basis_name(fam), 2 * N, gp_spectrum_solver_name(solver), lost, NA);
    int d4 = 0;
    if (!(worst <= tol) && escalate && !gp_spectrum_system_dim(m, fam, 4 * N, &d4) &&
        d4 <= (ladder_arpack ? GP_SPECTRUM_LADDER_ARPACK_CAP : dim_cap) && 4 * N <= GP_SPECTRUM_NBASIS_MAX) {
      int flagged = 0; /* solve_at's completeness check against the level before (cond = INFINITY) */
      for (int j = 0; j < nB; j++)
        flagged |= isinf(eB[j].cond);
      if (flagged && !lost)
        note(r->tried, sizeof r->tried, "galerkin %s N = %d (%s) lacks a value of N = %d's; ",
             gp_spectrum_basis_name(fam), 2 * N, gp_spectrum_solver_name(solver), NA);
      if (lost || flagged) { /* the level before stays the reference (its values, at its N) */
        N *= 2;
        continue;
      }
      gp_spectrum_eig *t = eA;
      eA = eB, eB = t, nA = nB, dA = dB, N *= 2, NA = N;
      solverA = solver;
      continue;
    }
    break;
  }
  memcpy(r->eig, eB, (size_t)K * sizeof *eB);
  r->n = K, r->dim = dB, r->nbasis = 2 * N;
  r->checked = 1;
  /* residuals of the reported values on their pencil (poly 48: with the mode index, later; the active model's
   * now, with the mode index: their rounding bound, cond, needs the vectors) */
  if (!(fam == GP_BASIS_POLY && 2 * N == 48 && m->drive != GP_DRIVE_ACTIVE) &&
      (st = vectors_pass(m, fam, 2 * N, r, fam == GP_BASIS_POLY && 2 * N == 48, 0, 1)))
    goto out;
  /* the rounding bound of the values whose cond the level did not have (vectors deferred to vectors_pass) */
  for (int j = 0; j < K; j++) {
    gp_spectrum_eig *e = &r->eig[j];
    if (!isnan(e->cond))
      e->err = fmax(e->err, cfac * e->drift + 16 * DBL_EPSILON * (1 + e->cond));
  }
  note(r->tried, sizeof r->tried, "galerkin %s N = %d..%d (%s%s): largest err %.1e; ", gp_spectrum_basis_name(fam),
       first, 2 * N, gp_spectrum_solver_name(solver0), solver != solver0 ? ", then arpack in band form" : "", worst);
out:
  free(eA), free(eB);
  return st;
}

static int exact_kind(const gp_model *m) {
  if (m->drive == GP_DRIVE_IMPOSED)
    return m->nparts == 1 ? GP_METHOD_CLOSED_FORM : GP_METHOD_DISPERSION;
  if (m->drive == GP_DRIVE_ACTIVE && m->nparts == 1 && m->rho_bc == GP_RHO_BC_RHO0)
    return GP_METHOD_CLOSED_FORM;
  if (m->drive == GP_DRIVE_ACTIVE && m->nparts == 1 && m->rho_bc == GP_RHO_BC_NEUMANN && m->D > 0)
    return GP_METHOD_DISPERSION;
  return GP_METHOD_NONE;
}

static double worst_err(const gp_spectrum_eig *e, int n) {
  double w = 0;
  for (int j = 0; j < n; j++)
    w = isnan(e[j].err) ? INFINITY : fmax(w, e[j].err);
  return w;
}

/* Whether the n eigenvalues a are, as a set, the n of b within both error bounds (each err relative to
 * |mu|; a 50% margin and 8 ulps on top): a Galerkin result replaces the exact relation's uncertified one
 * only if it found the same least-stable eigenvalues, for its finite window of modes may miss those
 * (spectrum zeta=3.9999 kappa=0.1: the least stable are n ~ 237000 at re = 1.1055; poly N = 768 resolves
 * n <= ~384 and returned re = -1.5e-15, "stable"). */
static int same_eigenvalues(const gp_spectrum_eig *a, const gp_spectrum_eig *b, int n) {
  for (int j = 0; j < n; j++) {
    int found = 0;
    double ma = hypot(a[j].re, a[j].im);
    for (int k = 0; k < n && !found; k++) {
      double mb = hypot(b[k].re, b[k].im);
      double bound = 1.5 * (a[j].err * ma + b[k].err * mb) + 8 * DBL_EPSILON * fmax(ma, mb);
      found = hypot(a[j].re - b[k].re, a[j].im - b[k].im) <= bound;
    }
    if (!found)
      return 0;
  }
  return 1;
}

/* The active model's local (frozen-coefficient) instability: in the interior of part p the tissue is the
 * homogeneous one of that part, whose mode system at the continuous wavenumber k (material coordinate;
 * active_modes.c) has tr > 0 exactly for x = k^2 between the roots of A x^2 + B x + C.  The largest such k
 * over the parts in units of the basis's reach there, n = k L_p0/pi against N/2 (the reach `track` uses);
 * 0 when no part is locally unstable, INFINITY when D = 0 leaves the band open.  High-wavenumber modes of a
 * locally unstable band are there whatever the end conditions (neumann) or interface (two parts) do, and a
 * basis that does not reach them returns a window of the spectrum, not its least-stable part (spectrum
 * zeta=3.995 kappa=0.1 rho_bc=neumann: poly N = 768 said "stable" at re = -1.9e-10; the rho0 tissue's
 * least stable is n = 4740, re = 1.10). */
static double local_band_beyond(const gp_model *m, int N, int *part, double *n_hi) {
  double worst = 0;
  *part = 0, *n_hi = 0;
  for (int q = 0; q < m->nparts; q++) {
    double lam;
    if (gp_model_steady_stretch(m, q, &lam))
      continue;
    const gp_part *pt = &m->part[q];
    double a = pt->gamma * lam, b = pt->eta / lam, p = pt->E / (lam * lam), d = m->D / (lam * lam);
    double sg = -(p + m->rho0 / lam * m->zeta * m->df0), kap = m->kappa;
    double A = d * b, B = kap * b + d * a - sg, C = kap * a, x_hi = 0;
    if (A > 0) {
      double dq = B * B - 4 * A * C;
      if (dq > 0 && B < 0)
        x_hi = (-B + sqrt(dq)) / (2 * A);
    } else if (B < 0 || (B == 0 && C < 0))
      x_hi = INFINITY;
    if (!(x_hi > 0))
      continue;
    double n = sqrt(x_hi) * pt->L0 / M_PI, ratio = n / (0.5 * N);
    if (ratio > worst)
      worst = ratio, *part = q, *n_hi = n;
  }
  return worst;
}

/* Mode index (and, if asked, the eigenfunction) of every eigenvalue from
 * the polynomial Galerkin pencil at degree P (inverse iteration at the
 * eigenvalue); see gp_spectrum_mode_index. */
/* One pass of inverse iteration over the eigenvalues of r on the pencil of
 * family fam at degree P: mode indices (want_mode, P = 48 poly: the one
 * definition), eigenfunctions (want_ef) and the residuals that are NAN
 * (want_res: the Galerkin levels solve for eigenvalues only and the
 * reported values get their residual here, on the pencil they come from,
 * sharing the vectors with the mode index when that pencil is poly 48). */
static int vectors_pass(const gp_model *m, gp_spectrum_basis fam, int P, gp_spectrum_result *r, int want_mode,
                        int want_ef, int want_res) {
  int need = 0, need_res = 0;
  for (int j = 0; j < r->n; j++)
    need |= want_mode && r->eig[j].mode == 0,
        need_res |= want_res && (isnan(r->eig[j].residual) || (m->drive == GP_DRIVE_ACTIVE && isnan(r->eig[j].cond)));
  if (!need && !want_ef && !need_res)
    return GP_OK;
  int dim, st, npg = 8 * P + 1, nmax = 2 * P, npe = GP_SPECTRUM_EF_POINTS;
  if ((st = gp_spectrum_system_dim(m, fam, P, &dim)))
    return st;
  gp_spectrum_system *s = gp_spectrum_system_alloc(dim);
  gp_spectrum_evaltab *tg = NULL, *te = NULL;
  double complex *C = malloc((size_t)dim * dim * sizeof *C);
  lapack_int *piv = malloc((size_t)dim * sizeof *piv);
  double *w = malloc((14 * (size_t)dim + 6 * (size_t)npg) * sizeof *w);
  size_t nef = (size_t)r->n * npe;
  if (want_ef) {
    r->ef_u_re = calloc(4 * nef, sizeof *r->ef_u_re);
    if (r->ef_u_re)
      r->ef_u_im = r->ef_u_re + nef, r->ef_r_re = r->ef_u_re + 2 * nef, r->ef_r_im = r->ef_u_re + 3 * nef;
  }
  if (!s || !C || !piv || !w || (want_ef && !r->ef_u_re)) {
    st = gp_error(GP_ENOMEM, "spectrum: no memory for the eigenfunctions");
    goto out;
  }
  if ((st = gp_spectrum_assemble(m, fam, P, s)))
    goto out;
  /* the basis at the grid points once for every eigenvalue */
  if ((need && !(tg = gp_spectrum_eval_plan(m, s, npg))) || (want_ef && !(te = gp_spectrum_eval_plan(m, s, npe)))) {
    st = gp_error(GP_ENOMEM, "spectrum: no memory for the eigenfunctions");
    goto out;
  }
  double nA = need_res ? gp_spectrum_fnorm(s->A, dim) : 0, nB = need_res ? gp_spectrum_fnorm(s->B, dim) : 0;
  double *xr = w, *xi = w + dim, *work = w + 2 * dim, *yr = w + 6 * dim, *yi = w + 7 * dim, *cw = w + 8 * dim;
  double *g = w + 14 * dim;
  double *qr = g, *qi = g + npg, *rr = g + 2 * npg, *ri = g + 3 * npg, *ctab = g + 4 * npg;
  for (int k = 0; need && k < 2 * (npg - 1); k++) /* cos(pi k/(npg - 1)) over one period */
    ctab[k] = cos(M_PI * k / (npg - 1));
  for (int j = 0; j < r->n; j++) {
    gp_spectrum_eig *e = &r->eig[j];
    int conj_prev = j > 0 && e->im != 0 && e->re == r->eig[j - 1].re && e->im == -r->eig[j - 1].im;
    if (conj_prev) { /* the conjugate mode: conjugate eigenfunction, same index, same residual */
      if (want_mode && !e->mode)
        e->mode = r->eig[j - 1].mode;
      if (need_res && isnan(e->residual))
        e->residual = r->eig[j - 1].residual;
      if (need_res && isnan(e->cond))
        e->cond = r->eig[j - 1].cond;
      if (want_ef)
        for (int i = 0; i < npe; i++) {
          size_t a = (size_t)j * npe + i, b = (size_t)(j - 1) * npe + i;
          r->ef_u_re[a] = r->ef_u_re[b], r->ef_u_im[a] = -r->ef_u_im[b];
          r->ef_r_re[a] = r->ef_r_re[b], r->ef_r_im[a] = -r->ef_r_im[b];
        }
      continue;
    }
    int res_here = need_res && isnan(e->residual), cond_here = need_res && !s->symmetric && isnan(e->cond);
    if ((e->mode || !want_mode) && !want_ef && !res_here && !cond_here)
      continue;
    if ((st = gp_spectrum_inverse_vector(s, e->re, e->im, C, piv, xr, xi, cond_here ? yr : NULL, yi, work)))
      goto out;
    if (res_here) /* as the dense solve computes it (dense.c) */
      e->residual = gp_spectrum_residual(s->A, s->B, dim, nA, nB, e->re, e->im, xr, e->im != 0 ? xi : NULL, work);
    if (cond_here) /* the rounding bound of a general pencil's value (dense.c) */
      e->cond = gp_spectrum_cond_gen(s->A, s->B, dim, e->re, e->im, xr, e->im != 0 ? xi : NULL, yr,
                                     e->im != 0 ? yi : NULL, cw);
    if (want_mode && !e->mode) {
      gp_spectrum_eval_tab(tg, xr, e->im != 0 ? xi : NULL, qr, qi, rr, ri);
      e->mode = dominant_index(qr, qi, npg, nmax, ctab);
    }
    if (want_ef) {
      double *ur = r->ef_u_re + (size_t)j * npe, *ui = r->ef_u_im + (size_t)j * npe;
      double *vr = r->ef_r_re + (size_t)j * npe, *vi = r->ef_r_im + (size_t)j * npe;
      gp_spectrum_eval_tab(te, xr, e->im != 0 ? xi : NULL, ur, ui, vr, vi);
      int kmax = 0;
      for (int k = 1; k < npe; k++)
        if (hypot(ur[k], ui[k]) > hypot(ur[kmax], ui[kmax]))
          kmax = k;
      double complex ph = (ur[kmax] - I * ui[kmax]) / (hypot(ur[kmax], ui[kmax]) * hypot(ur[kmax], ui[kmax]));
      for (int k = 0; k < npe; k++) {
        double complex u = (ur[k] + I * ui[k]) * ph, v = (vr[k] + I * vi[k]) * ph;
        ur[k] = creal(u), ui[k] = cimag(u), vr[k] = creal(v), vi[k] = cimag(v);
        if (m->drive != GP_DRIVE_ACTIVE)
          vr[k] = vi[k] = 0;
      }
      ui[kmax] = 0;
    }
  }
out:
  gp_spectrum_eval_tab_free(tg), gp_spectrum_eval_tab_free(te);
  gp_spectrum_system_free(s);
  free(C), free(piv), free(w);
  return st;
}

static int modes_and_functions(const gp_model *m, gp_spectrum_result *r, int want_ef) {
  exact_modes(m, r);
  int res48 = r->method == GP_METHOD_GALERKIN && r->family == GP_BASIS_POLY && r->nbasis == 48;
  return vectors_pass(m, GP_BASIS_POLY, 48, r, 1, want_ef, res48);
}

int gp_spectrum_mode_index(const gp_model *m, double re, double im, int *mode) {
  gp_spectrum_result r;
  memset(&r, 0, sizeof r);
  r.n = 1;
  r.eig[0].re = re, r.eig[0].im = im;
  int st = modes_and_functions(m, &r, 0);
  *mode = st ? 0 : r.eig[0].mode;
  return st;
}

void gp_spectrum_result_free(gp_spectrum_result *r) {
  if (!r)
    return;
  free(r->ef_u_re);
  r->ef_u_re = r->ef_u_im = r->ef_r_re = r->ef_r_im = NULL;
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
  if (!(o->tol > 0 && o->tol < 1))
    return gp_error(GP_EINVAL, "spectrum: --tol %g must be in (0, 1)", o->tol);
  double t0 = now();
  gp_spectrum_solver solver = o->solver;
  r->neutral_modes = 1 + (m->drive == GP_DRIVE_ACTIVE && m->kappa == 0 && m->rho_bc == GP_RHO_BC_NEUMANN);
  int kind = exact_kind(m);
  int forced_galerkin = solver == GP_SOLVER_DENSE || solver == GP_SOLVER_ARPACK || o->fixed_basis || o->fixed_family;
  /* forced Galerkin paths keep the legacy drift threshold if one was given */
  double tol = forced_galerkin && o->drift_tol > 0 ? fmax(o->tol, o->drift_tol) : o->tol;
  r->tol = tol;
  gp_spectrum_result cand; /* the exact result kept when the Galerkin path does no better */
  int have_cand = 0;
  if (solver == GP_SOLVER_EXACT || (solver == GP_SOLVER_AUTO && !forced_galerkin && kind != GP_METHOD_NONE)) {
    st = gp_spectrum_exact(m, K, r->eig, &r->roots_counted);
    if (st && solver == GP_SOLVER_EXACT)
      return st;
    if (!st) {
      r->n = K, r->method = kind == GP_METHOD_NONE ? GP_METHOD_DISPERSION : (gp_spectrum_method)kind;
      r->solver = GP_SOLVER_EXACT, r->checked = 1;
      double w = worst_err(r->eig, K);
      note(r->tried, sizeof r->tried, "%s: largest err %.1e; ", gp_spectrum_method_name(r->method), w);
      if (!(w <= tol) && solver == GP_SOLVER_AUTO)
        cand = *r, have_cand = 1;
    } else {
      note(r->tried, sizeof r->tried, "%s: failed (%s); ", gp_spectrum_method_name((gp_spectrum_method)kind),
           gp_last_error());
    }
    if (st == GP_ENOMEM || st == GP_EDOM || st == GP_EINVAL)
      return st;
  } else if (solver == GP_SOLVER_AUTO && !forced_galerkin) {
    note(r->tried, sizeof r->tried, "no exact relation for this case; ");
  }
  if (r->method == GP_METHOD_NONE || have_cand) {
    gp_spectrum_basis fam = o->fixed_family || forced_galerkin ? o->basis : GP_BASIS_POLY;
    int escalate = solver == GP_SOLVER_AUTO && !o->fixed_basis;
    int N0 = o->fixed_basis || !escalate ? N : (fam == GP_BASIS_POLY ? (K + 2 > 24 ? K + 2 : 24) : N);
    if (solver == GP_SOLVER_AUTO) {
      int d;
      if ((st = gp_spectrum_system_dim(m, fam, 2 * N0, &d)))
        return st;
      /* ARPACK where it wins (README): poly pencils in band form above dimension 256, dense cosine ones above 1200 */
      solver = d <= (fam == GP_BASIS_POLY ? 256 : 1200) ? GP_SOLVER_DENSE : GP_SOLVER_ARPACK;
    }
    gp_spectrum_result g;
    memset(&g, 0, sizeof g);
    memcpy(g.tried, r->tried, sizeof g.tried);
    st = galerkin(m, o, solver, fam, N0, escalate, 512, tol, &g);
    /* ARPACK chosen here (not forced) and failed (no convergence: zeta 3.5, kappa 0.0566, neumann, poly
     * N = 192, K = 64, 2 of 4 Ritz values after 501 restarts): the dense solve of the same pencil instead,
     * where it fits, and `tried` says so */
    int dfit = 0;
    if (st == GP_EARPACK && o->solver == GP_SOLVER_AUTO && solver == GP_SOLVER_ARPACK &&
        !gp_spectrum_system_dim(m, fam, 2 * N0, &dfit) &&
        bytes_needed(dfit, GP_SOLVER_DENSE) <= GP_SPECTRUM_MEM_LIMIT) {
      char why[256];
      snprintf(why, sizeof why, "%s", gp_last_error());
      gp_clear_error();
      memset(&g, 0, sizeof g);
      memcpy(g.tried, r->tried, sizeof g.tried);
      note(g.tried, sizeof g.tried, "galerkin %s N = %d..%d (arpack): failed (%s); dense instead; ",
           gp_spectrum_basis_name(fam), N0, 2 * N0, why);
      solver = GP_SOLVER_DENSE;
      st = galerkin(m, o, solver, fam, N0, escalate, 512, tol, &g);
    }
    if (st && !have_cand)
      return st;
    int other_set = !st && have_cand && !same_eigenvalues(g.eig, cand.eig, K);
    if (!st && (!have_cand || (worst_err(g.eig, K) < worst_err(cand.eig, K) && !other_set))) {
      g.method = GP_METHOD_GALERKIN, g.family = fam, g.neutral_modes = r->neutral_modes;
      if (g.solver != GP_SOLVER_ARPACK) /* the ladder may have gone on with ARPACK */
        g.solver = solver;
      g.tol = tol;
      *r = g;
    } else {
      if (st)
        note(cand.tried, sizeof cand.tried, "galerkin: failed (%s); ", gp_last_error());
      else
        memcpy(cand.tried, g.tried, sizeof cand.tried);
      if (other_set) {
        /* the exact relation's set stands (its roots are complete: the closed form's every mode, the
         * relation's argument-principle count); a member it did not certify takes galerkin's value where the
         * two agree within both bounds and galerkin's is the smaller (zeta = 3.7, kappa = 1, neumann: the
         * relation's nearly double pair at n = 75 has err 2.5e-7, the poly ladder's 1e-12, but the ladder's
         * ARPACK level missed the n = 51 pair that the relation and the dense pencil have as 5th and 6th) */
        int used[GP_SPECTRUM_MODES_MAX] = {0}, took = 0;
        for (int j = 0; j < K; j++) {
          gp_spectrum_eig *c = &cand.eig[j];
          if (c->err <= tol)
            continue;
          for (int q = 0; q < K; q++) {
            if (used[q] || !(g.eig[q].err < c->err) || !same_eigenvalues(&g.eig[q], c, 1))
              continue;
            used[q] = 1, took++;
            *c = g.eig[q];
            break;
          }
        }
        if (took)
          gp_spectrum_sort(cand.eig, K);
        note(cand.tried, sizeof cand.tried,
             "galerkin's least-stable set is not the %s's (beyond both error bounds: a window short of it, or "
             "values ARPACK did not find), so the %s's set is kept, %d of its values from galerkin (where both "
             "agree and galerkin's err is smaller); ",
             gp_spectrum_method_name(cand.method), gp_spectrum_method_name(cand.method), took);
      }
      *r = cand;
    }
  }
  r->stable = r->n > 0 && r->eig[0].re < 0;
  int lpart = 0;
  double n_hi = 0, beyond = r->method == GP_METHOD_GALERKIN && m->drive == GP_DRIVE_ACTIVE
                                ? local_band_beyond(m, r->nbasis, &lpart, &n_hi)
                                : 0;
  if (beyond > 1) {
    /* the values returned are a window: none is certified as among the least stable, and "stable" is
     * undecided unless the window holds an unstable one */
    if (r->stable)
      r->stable = -1;
    note(r->tried, sizeof r->tried,
         "the %s part is locally unstable up to mode n ~ %.3g, beyond the basis's reach n <= N/2 = %d: the "
         "least stable may lie outside its window; ",
         m->nparts == 1 ? "one"
         : lpart == 0   ? "left"
                        : "right",
         n_hi, r->nbasis / 2);
  }
  r->unresolved = 0;
  for (int j = 0; j < r->n; j++) {
    gp_spectrum_eig *e = &r->eig[j];
    e->resolved = r->checked && e->err <= tol && !(beyond > 1);
    if (!e->resolved && r->checked)
      r->unresolved++;
    if (e->im != 0 && e->resolved)
      r->oscillatory = 1;
  }
  if (r->unresolved)
    note(r->tried, sizeof r->tried,
         beyond > 1 ? "%d of %d not certified (tol %.1e; the window above)" : "%d of %d above tol %.1e", r->unresolved,
         r->n, tol);
  r->suggest_nbasis = r->suggest_dim = 0, r->suggest_why[0] = 0;
  if (r->unresolved) {
    /* What may work: the poly family past the ladder's limit, at the next power of two above the finest
     * N tried (zeta = 3.8, kappa = 0, neumann: the ladder stops at N = 192 with a cluster of roots 1e-6
     * apart unresolved, err 2.8e-2; poly N = 256 (check at 512, dimension 1025) certifies them to 2e-12) */
    int Ns = 64, d = 0, nmode = 0;
    while (Ns <= (r->method == GP_METHOD_GALERKIN ? r->nbasis : 192))
      Ns *= 2;
    /* the closed form knows its modes: a basis reaches mode n from N ~ 2 n (zeta = 3.9999, kappa = 0.1: the
     * least stable are n ~ 237000, beyond every basis) */
    for (int j = 0; j < r->n && r->method == GP_METHOD_CLOSED_FORM; j++)
      if (!r->eig[j].resolved && r->eig[j].mode > nmode)
        nmode = r->eig[j].mode;
    while (nmode > 0 && Ns < 2 * nmode + 16 && Ns <= GP_SPECTRUM_NBASIS_MAX)
      Ns *= 2;
    while (beyond > 1 && Ns < 2 * n_hi + 16 && Ns <= GP_SPECTRUM_NBASIS_MAX)
      Ns *= 2;
    if (beyond > 1 && !(2 * n_hi + 16 <= GP_SPECTRUM_NBASIS_MAX / 2))
      snprintf(r->suggest_why, sizeof r->suggest_why,
               "no basis reaches the locally unstable modes (n up to %.3g needs N ~ %.3g > %d)", n_hi, 2 * n_hi + 16,
               GP_SPECTRUM_NBASIS_MAX / 2);
    else if (o->fixed_basis || o->fixed_family || o->solver != GP_SOLVER_AUTO)
      snprintf(r->suggest_why, sizeof r->suggest_why, "a method was forced: drop --solver/--family/--basis first");
    else if (nmode > 0 && 2 * Ns > GP_SPECTRUM_NBASIS_MAX)
      snprintf(r->suggest_why, sizeof r->suggest_why,
               "no basis reaches the unresolved modes (n up to %d needs poly N ~ %d > %d); err: the closed form's "
               "rounding, which grows as c -> 1",
               nmode, 2 * nmode + 16, GP_SPECTRUM_NBASIS_MAX / 2);
    else if (2 * Ns > GP_SPECTRUM_NBASIS_MAX || gp_spectrum_system_dim(m, GP_BASIS_POLY, 2 * Ns, &d) ||
             bytes_needed(d, d <= 1200 ? GP_SOLVER_DENSE : GP_SOLVER_ARPACK) > GP_SPECTRUM_MEM_LIMIT)
      snprintf(r->suggest_why, sizeof r->suggest_why, "no larger poly basis fits (N = %d would need more memory)", Ns);
    else
      r->suggest_nbasis = Ns, r->suggest_dim = d;
  }
  if ((st = modes_and_functions(m, r, o->eigenfunctions))) {
    gp_spectrum_result_free(r);
    return st;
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
