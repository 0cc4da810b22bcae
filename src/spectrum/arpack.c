/*
 * arpack.c - the K eigenvalues of the Galerkin pencil nearest a real shift
 * sigma by ARPACK shift-invert (Lehoucq, Sorensen and Yang, ARPACK Users'
 * Guide, SIAM 1998, Sec. 3.2 and 4.2).
 *
 * Symmetric-definite pencils: dsaupd/dseupd, bmat = 'G', mode 3,
 * OP = (A - sigma B)^{-1} B in the B inner product; with the translation
 * deflated and sigma >= 0, sigma B - A = K_E + sigma B is positive definite
 * and factored once by Cholesky (dpotrf).  General pencils: dnaupd/dneupd,
 * bmat = 'I', mode 1 on OP = (A - sigma B)^{-1} B (LU, dgetrf), whose
 * eigenvalues theta give mu = sigma + 1/theta.  The factorisation is the
 * O(n^3/3) "plan"; every Arnoldi step costs O(n^2).
 *
 * ARPACK's iparam/ipntr slots are named below; every info code is turned
 * into the sentence of its documentation.  ARPACK is not reentrant (its
 * reverse-communication routines keep their state in Fortran SAVE variables):
 * the Arnoldi iteration and the post-processing of one solve hold a
 * process-wide mutex, so callers on several threads are safe and only that
 * part is serialised (the assembly, the factorisation and the certificates
 * run concurrently).
 */
#include <arpack.h>
#include <complex.h>
#include <stdint.h>
#include <lapacke.h>
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"
#include "spectrum/spectrum_impl.h"

enum { IP_ISHIFT = 0, IP_MAXITER = 2, IP_NCONV = 4, IP_MODE = 6, IP_NUMOP = 8 };
enum { PT_X = 0, PT_Y = 1, PT_BX = 2 };

static pthread_mutex_t arpack_lock = PTHREAD_MUTEX_INITIALIZER; /* ARPACK's SAVE variables */

void gp_spectrum_arpack_defaults(gp_spectrum_arpack_opts *o) {
  memset(o, 0, sizeof *o);
  o->maxiter = 500;
  o->tol = 0;
  o->sigma = 0;
}

static const char *aupd_info(int info) {
  switch (info) {
  case 1:
    return "the maximum number of restarts was taken; raise maxiter or ncv";
  case 3:
    return "no shifts could be applied during a restart cycle; raise ncv relative to nev";
  case -1:
    return "N must be positive";
  case -2:
    return "NEV must be positive";
  case -3:
    return "NCV must exceed NEV (by 2 for the non-symmetric solver) and be at most N";
  case -4:
    return "the maximum number of restarts must be positive";
  case -7:
    return "the private work array WORKL is too short";
  case -8:
    return "the eigenvalue calculation of the small projected matrix failed";
  case -9:
    return "the starting vector is zero";
  case -9999:
    return "an Arnoldi factorisation could not be built; raise ncv";
  default:
    return "an ARPACK input error";
  }
}

static const char *eupd_info(int info) {
  switch (info) {
  case -14:
    return "no Ritz value converged to the requested accuracy; raise maxiter or ncv, or loosen tol";
  case -15:
    return "howmny/select/nev are inconsistent with the factorisation";
  case 1:
    return "the Schur form could not be reordered (dtrsen); raise ncv";
  default:
    return "an ARPACK input error in the post-processing";
  }
}

/* Deterministic starting vector (reproducible results). */
static void start_vector(double *r, int n) {
  uint64_t x = 0x9E3779B97F4A7C15ull;
  for (int i = 0; i < n; i++) {
    x ^= x << 13, x ^= x >> 7, x ^= x << 17;
    r[i] = 0.5 + (double)(x >> 11) * 0x1p-53;
  }
}

/* pre: a band plan of s made by the caller (kept), or NULL (planned here). */
/* The rounding bound cond of the m eigenvalues e of a general pencil (gp_spectrum_cond_from): right and left
 * vectors by inverse iteration at each value, on a band LU (banded) or a dense one; a conjugate takes its
 * partner's.  The Ritz vectors give no left vectors, and without them the err had only 16 DBL_EPSILON for the
 * pencil's rounding (shift-invert ARPACK 4.5e-11 off at c = 1 - 1e-7, kappa 0.01, for err 1.2e-14). */
static int general_conds(const gp_spectrum_system *s, gp_band_op *bp, int banded, gp_spectrum_eig *e, int m) {
  if (s->symmetric || m <= 0)
    return GP_OK;
  int n = s->dim, st = GP_OK;
  void *C = NULL, *piv = NULL;
  double *w = NULL;
  if (!banded) {
    C = malloc((size_t)n * (size_t)n * sizeof(double complex));
    piv = malloc((size_t)n * sizeof(lapack_int));
    w = malloc(14 * (size_t)n * sizeof *w);
    if (!C || !piv || !w) {
      free(C), free(piv), free(w);
      return gp_error(GP_ENOMEM, "spectrum: no memory for the rounding bounds (dimension %d)", n);
    }
  }
  for (int j = 0; j < m && !st; j++) {
    if (j > 0 && e[j].im != 0 && e[j].re == e[j - 1].re && e[j].im == -e[j - 1].im) {
      e[j].cond = e[j - 1].cond;
      continue;
    }
    int cst;
    if (banded) {
      cst = gp_band_cond_gen(bp, e[j].re, e[j].im, &e[j].cond);
    } else {
      double *xr = w, *xi = w + n, *yr = w + 2 * n, *yi = w + 3 * n, *work = w + 4 * n;
      cst = gp_spectrum_inverse_vector(s, e[j].re, e[j].im, C, piv, xr, xi, yr, yi, work);
      if (!cst)
        e[j].cond = gp_spectrum_cond_gen(s->A, s->B, n, e[j].re, e[j].im, xr, e[j].im != 0 ? xi : NULL, yr,
                                         e[j].im != 0 ? yi : NULL, w + 8 * n);
    }
    if (cst == GP_ENOMEM)
      st = cst;
    else if (cst) /* no vectors at this value: no bound (err infinite) */
      e[j].cond = INFINITY, gp_clear_error();
  }
  free(C), free(piv), free(w);
  return st;
}

static int solve_real(const gp_spectrum_system *s, int K, const gp_spectrum_arpack_opts *o,
                      gp_spectrum_arpack_stat *stat_out, gp_spectrum_eig *out, int *nout, gp_band_op *pre) {
  gp_spectrum_arpack_stat stat_local, *stat = stat_out ? stat_out : &stat_local;
  memset(stat, 0, sizeof *stat);
  int n = s->dim;
  size_t nn = (size_t)n * (size_t)n;
  int extra = s->extra_neutral;
  int nev = o->nev > 0 ? o->nev : (s->symmetric ? K : K + 1) + extra; /* +1: a complex pair is not split */
  if (K < 1)
    return gp_error(GP_EINVAL, "spectrum: number of modes K = %d must be >= 1", K);
  int ncv = o->ncv > 0 ? o->ncv : (2 * nev + 1 > 20 ? 2 * nev + 1 : 20);
  if (ncv > n)
    ncv = n;
  if (nev >= ncv - (s->symmetric ? 0 : 1))
    return gp_error(GP_EINVAL,
                    "spectrum: ARPACK needs %s nev = %d (pencil dimension %d); raise --basis or use --solver dense",
                    s->symmetric ? "ncv > nev for" : "ncv >= nev + 2 for", nev, n);
  double sigma = o->sigma;
  stat->nev = nev;
  if (s->symmetric && sigma < 0)
    return gp_error(GP_EINVAL, "spectrum: ARPACK shift sigma = %g must be >= 0 for the symmetric pencil", sigma);

  /* A sparse pencil whose graph orders into a narrow band (the poly family)
   * is factored, applied and certified in band and compressed-column form
   * (banded.c): no O(n^2) step after the two reads of A and B. */
  gp_band_op bop_own, *bp = pre ? pre : &bop_own;
  if (!pre) {
    int pst = gp_band_plan(s, &bop_own);
    if (pst)
      return pst;
  }
  int sparse = bp->banded;
  double nA = sparse ? gp_band_fnorm(bp, 0) : gp_spectrum_fnorm(s->A, n),
         nB = sparse ? gp_band_fnorm(bp, 1) : gp_spectrum_fnorm(s->B, n);
  double *F = sparse ? NULL : malloc(nn * sizeof *F);
  lapack_int *piv = s->symmetric || sparse ? NULL : malloc((size_t)n * sizeof *piv);
  int lworkl = s->symmetric ? ncv * (ncv + 8) : 3 * ncv * ncv + 6 * ncv;
  double *resid = malloc((size_t)n * sizeof *resid), *v = malloc((size_t)n * ncv * sizeof *v),
         *workd = malloc(3 * (size_t)n * sizeof *workd), *workl = malloc((size_t)lworkl * sizeof *workl),
         *tmp = malloc(5 * (size_t)n * sizeof *tmp), *dr = malloc(2 * (size_t)(nev + 1) * sizeof *dr),
         *z = malloc((size_t)n * (nev + 1) * sizeof *z), *workev = malloc(3 * (size_t)ncv * sizeof *workev);
  a_int *select = calloc((size_t)ncv, sizeof *select);
  int st = GP_OK, kl = 0, ku = 0, band = 0, ldab = 1, locked = 0;
  double *AB = NULL;
  if (extra && sigma == 0) /* A is singular: shift off the neutral mode, which is then dropped */
    sigma = -1e-6 * nA / nB;
  stat->sigma = sigma;
  if ((!sparse && !F) || (!s->symmetric && !sparse && !piv) || !resid || !v || !workd || !workl || !tmp || !dr || !z ||
      !workev || !select) {
    st = gp_error(GP_ENOMEM, "spectrum: no memory for ARPACK (dimension %d, ncv %d)", n, ncv);
    goto done;
  }
  if (sparse) {
    int binfo = 0;
    if ((st = gp_band_factor(bp, sigma, &binfo)))
      goto done;
    if (binfo != 0) {
      st = gp_error(GP_ELAPACK,
                    "spectrum: %s of the band of A - sigma B (bandwidth %d) failed (info = %d): sigma = %g is an "
                    "eigenvalue or the pencil is singular; choose another shift",
                    s->symmetric ? "dpbtrf" : "dgbtrf", s->symmetric ? bp->ku : bp->kl + bp->ku, binfo, sigma);
      goto done;
    }
    stat->bandwidth = s->symmetric ? bp->ku : bp->kl + bp->ku;
    stat->banded = 1;
    goto factored;
  }
  /* F = sigma B - A (symmetric: Cholesky) or A - sigma B (LU). */
  for (size_t k = 0; k < nn; k++)
    F[k] = s->symmetric ? sigma * s->B[k] - s->A[k] : s->A[k] - sigma * s->B[k];
  /* A banded F (exact zeros outside the band) is factored in band storage:
   * O(n k^2) instead of O(n^3/3), and O(n k) per solve.  The homogeneous
   * cosine pencil and, at sigma = 0, the two-part pencil with equal moduli
   * (K_E = int (E/lambda*^2) phi' phi' is then diagonal: the per-part
   * integrals of sin sin cancel exactly) have k = 0. */
  gp_spectrum_bandwidth(F, n, &kl, &ku);
  band = s->symmetric ? 8 * ku < n : 8 * (kl + ku) < n;
  ldab = s->symmetric ? ku + 1 : 2 * kl + ku + 1;
  if (band) {
    AB = calloc((size_t)ldab * (size_t)n, sizeof *AB);
    if (!AB) {
      st = gp_error(GP_ENOMEM, "spectrum: no memory for the band factorisation (dimension %d)", n);
      goto done;
    }
    for (int j = 0; j < n; j++)
      for (int i = j - ku < 0 ? 0 : j - ku; i <= (s->symmetric ? j : (j + kl < n ? j + kl : n - 1)); i++)
        AB[(size_t)j * ldab + (size_t)((s->symmetric ? ku : kl + ku) + i - j)] = GP_AT(F, n, i, j);
  }
  lapack_int info = band ? (s->symmetric ? LAPACKE_dpbtrf(LAPACK_COL_MAJOR, 'U', n, ku, AB, ldab)
                                         : LAPACKE_dgbtrf(LAPACK_COL_MAJOR, n, n, kl, ku, AB, ldab, piv))
                         : (s->symmetric ? LAPACKE_dpotrf(LAPACK_COL_MAJOR, 'U', n, F, n)
                                         : LAPACKE_dgetrf(LAPACK_COL_MAJOR, n, n, F, n, piv));
  if (info != 0) {
    st = gp_error(GP_ELAPACK,
                  "spectrum: %s of A - sigma B failed (info = %d): sigma = %g is an eigenvalue or the "
                  "pencil is singular; choose another shift",
                  s->symmetric ? (band ? "dpbtrf" : "dpotrf") : (band ? "dgbtrf" : "dgetrf"), (int)info, sigma);
    goto done;
  }
  stat->bandwidth = s->symmetric ? ku : kl + ku;
  stat->banded = band;
factored:;
  a_int iparam[11] = {0}, ipntr[14] = {0};
  iparam[IP_ISHIFT] = 1;
  iparam[IP_MAXITER] = o->maxiter;
  iparam[IP_MODE] = s->symmetric ? 3 : 1;
  a_int ido = 0, ainfo = 1;
  start_vector(resid, n);
  const char *bmat = s->symmetric ? "G" : "I";
  pthread_mutex_lock(&arpack_lock);
  locked = 1;
  for (;;) {
    if (s->symmetric)
      dsaupd_c(&ido, bmat, n, "LM", nev, o->tol, resid, ncv, v, n, iparam, ipntr, workd, workl, lworkl, &ainfo);
    else
      dnaupd_c(&ido, bmat, n, "LM", nev, o->tol, resid, ncv, v, n, iparam, ipntr, workd, workl, lworkl, &ainfo);
    if (ido == 99)
      break;
    double *x = workd + ipntr[PT_X] - 1, *y = workd + ipntr[PT_Y] - 1;
    if (ido == 2) { /* y = B x */
      if (sparse)
        gp_band_mv(bp, 1, x, y);
      else
        gp_spectrum_gemv(n, s->B, x, y);
    } else if (ido == -1 || ido == 1) { /* y = (A - sigma B)^{-1} B x */
      const double *bx = x;
      if (s->symmetric && ido == 1) {
        bx = workd + ipntr[PT_BX] - 1;
      } else {
        if (sparse)
          gp_band_mv(bp, 1, x, tmp);
        else
          gp_spectrum_gemv(n, s->B, x, tmp);
        bx = tmp;
      }
      memmove(y, bx, (size_t)n * sizeof *y);
      if (sparse) {
        gp_band_solve(bp, y);
        if (s->symmetric)
          for (int i = 0; i < n; i++) /* (A - sigma B)^{-1} = -(sigma B - A)^{-1} */
            y[i] = -y[i];
        continue;
      }
      /* The _work solvers: the plain LAPACKE wrappers scan the whole n x n
       * factor for NaNs on every call, which doubled the cost of a step. */
      if (s->symmetric) {
        if (band)
          LAPACKE_dpbtrs_work(LAPACK_COL_MAJOR, 'U', n, ku, 1, AB, ldab, y, n);
        else
          LAPACKE_dpotrs_work(LAPACK_COL_MAJOR, 'U', n, 1, F, n, y, n);
        for (int i = 0; i < n; i++) /* (A - sigma B)^{-1} = -(sigma B - A)^{-1} */
          y[i] = -y[i];
      } else if (band) {
        LAPACKE_dgbtrs_work(LAPACK_COL_MAJOR, 'N', n, kl, ku, 1, AB, ldab, piv, y, n);
      } else {
        LAPACKE_dgetrs_work(LAPACK_COL_MAJOR, 'N', n, 1, F, n, piv, y, n);
      }
    } else {
      st = gp_error(GP_EARPACK, "spectrum: ARPACK requested an unsupported operation (ido = %d)", (int)ido);
      goto done;
    }
  }
  stat->iters = iparam[IP_MAXITER];
  stat->nconv = iparam[IP_NCONV];
  if (ainfo < 0 || (ainfo == 1 && iparam[IP_NCONV] < nev)) {
    st = gp_error(GP_EARPACK,
                  "spectrum: ARPACK %s: info = %d: %s (%d of %d wanted Ritz values converged after %d restarts, "
                  "ncv = %d)",
                  s->symmetric ? "dsaupd" : "dnaupd", (int)ainfo, aupd_info(ainfo), (int)iparam[IP_NCONV], nev,
                  (int)iparam[IP_MAXITER], ncv);
    goto done;
  }
  a_int einfo = 0;
  double *di = dr + nev + 1;
  if (s->symmetric)
    dseupd_c(1, "A", select, dr, z, n, sigma, bmat, n, "LM", nev, o->tol, resid, ncv, v, n, iparam, ipntr, workd, workl,
             lworkl, &einfo);
  else
    dneupd_c(1, "A", select, dr, di, z, n, sigma, 0.0, workev, bmat, n, "LM", nev, o->tol, resid, ncv, v, n, iparam,
             ipntr, workd, workl, lworkl, &einfo);
  if (einfo != 0) {
    st = gp_error(GP_EARPACK, "spectrum: ARPACK %s: info = %d: %s (%d of %d converged)",
                  s->symmetric ? "dseupd" : "dneupd", (int)einfo, eupd_info(einfo), (int)iparam[IP_NCONV], nev);
    goto done;
  }
  pthread_mutex_unlock(&arpack_lock);
  locked = 0;
  int nconv = iparam[IP_NCONV];
  stat->nconv = nconv;
  if (nconv > nev + 1)
    nconv = nev + 1;
  /* Collect (mu, vector) pairs. */
  gp_spectrum_eig *e = malloc((size_t)(nconv + 1) * sizeof *e);
  int *col = malloc((size_t)(nconv + 1) * sizeof *col), *cj = malloc((size_t)(nconv + 1) * sizeof *cj);
  if (!e || !col || !cj) {
    free(e), free(col), free(cj);
    st = gp_error(GP_ENOMEM, "spectrum: no memory for the Ritz pairs");
    goto done;
  }
  int m = 0;
  for (int j = 0; j < nconv; j++) {
    double mr, mi;
    if (s->symmetric) {
      mr = dr[j], mi = 0; /* dseupd returns the eigenvalues of the pencil in mode 3 */
    } else {
      double tr = dr[j], ti = di[j], t2 = tr * tr + ti * ti; /* mu = sigma + 1/theta */
      mr = sigma + tr / t2;
      mi = ti == 0 ? 0.0 : -ti / t2;
    }
    e[m].re = mr, e[m].im = mi, e[m].drift = NAN, e[m].resolved = 0;
    col[m] = j;
    cj[m] = 0;
    if (!s->symmetric && di[j] != 0) {
      if (j + 1 >= nconv) /* an unpaired half of a complex pair: drop it */
        break;
      cj[m] = 1; /* z(:, j) + i z(:, j + 1) belongs to theta_j */
      m++;
      e[m] = e[m - 1];
      e[m].im = -mi;
      col[m] = j;
      cj[m] = -1;
      j++;
    }
    m++;
  }
  if (s->symmetric && m > 0 && sparse) {
    for (int j = 0; j < m; j++) {
      e[j].residual = gp_band_residual(bp, nA, nB, e[j].re, 0, z + (size_t)j * n, NULL, tmp);
      e[j].cond = gp_band_cond_sym(bp, z + (size_t)j * n, tmp);
    }
  } else if (s->symmetric && m > 0) { /* real pairs, column j of z for e[j]: one batched certificate */
    int cst = gp_spectrum_certify_sym(s->A, s->B, n, nA, nB, m, dr, z, e);
    if (cst) {
      free(e), free(col), free(cj);
      st = cst;
      goto done;
    }
  }
  for (int j = 0; j < m && !s->symmetric; j++) {
    const double *xr = z + (size_t)col[j] * n, *xi = NULL;
    if (cj[j]) {
      for (int r = 0; r < n; r++)
        tmp[4 * (size_t)n + r] = cj[j] * z[(size_t)(col[j] + 1) * n + r];
      xi = tmp + 4 * (size_t)n;
    }
    e[j].residual = sparse ? gp_band_residual(bp, nA, nB, e[j].re, e[j].im, xr, xi, tmp)
                           : gp_spectrum_residual(s->A, s->B, n, nA, nB, e[j].re, e[j].im, xr, xi, tmp);
    e[j].cond = s->symmetric ? gp_spectrum_cond_sym(s->A, s->B, n, xr) : NAN;
  }

  if (extra && m > 0) { /* drop the exact neutral mode */
    int jmin = 0;
    for (int j = 1; j < m; j++)
      if (hypot(e[j].re, e[j].im) < hypot(e[jmin].re, e[jmin].im))
        jmin = j;
    e[jmin] = e[--m];
  }
  gp_spectrum_sort(e, m);
  int k = m < K ? m : K;
  /* the rounding bounds of the k returned (all m Ritz values: 1.34x the CPU time of zeta=3.8 kappa=0 neumann) */
  if (!s->symmetric && (st = general_conds(s, bp, sparse, e, k))) {
    free(e), free(col), free(cj);
    goto done;
  }
  if (k < K && m < K) {
    st = gp_error(GP_EARPACK,
                  "spectrum: ARPACK returned %d of the %d modes asked for; raise ncv or use --solver "
                  "dense",
                  k, K);
  }
  memcpy(out, e, (size_t)k * sizeof *e);
  *nout = k;
  free(e), free(col), free(cj);
done:
  if (locked)
    pthread_mutex_unlock(&arpack_lock);
  free(AB);
  if (!pre)
    gp_band_free(&bop_own);
  free(F), free(piv), free(resid), free(v), free(workd), free(workl), free(tmp), free(dr), free(z), free(workev),
      free(select);
  return st;
}

int gp_spectrum_solve_arpack(const gp_spectrum_system *s, int K, const gp_spectrum_arpack_opts *o,
                             gp_spectrum_arpack_stat *stat_out, gp_spectrum_eig *out, int *nout) {
  return solve_real(s, K, o, stat_out, out, nout, NULL);
}

/* Shift-invert about the complex sigma = sr + i si (znaupd/zneupd, mode 1 on
 * OP = (A - sigma B)^{-1} B, band LU zgbtrf): the nev eigenvalues nearest
 * sigma, mu = sigma + 1/theta, each with its conjugate (the pencil is real). */
static int solve_cshift(const gp_spectrum_system *s, gp_band_op *bop, double nA, double nB, double sr, double si,
                        int nev, int maxiter, gp_spectrum_eig *e, int *ne) {
  int n = s->dim, ncv = 2 * nev + 1 > 20 ? 2 * nev + 1 : 20, st = GP_OK, locked = 0, info = 0;
  if (ncv > n)
    ncv = n;
  int lworkl = 3 * ncv * ncv + 5 * ncv;
  double complex *resid = malloc((size_t)n * sizeof *resid), *v = malloc((size_t)n * ncv * sizeof *v),
                 *workd = malloc(3 * (size_t)n * sizeof *workd), *workl = malloc((size_t)lworkl * sizeof *workl),
                 *d = malloc((size_t)(nev + 1) * sizeof *d), *z = malloc((size_t)n * (nev + 1) * sizeof *z),
                 *workev = malloc(2 * (size_t)ncv * sizeof *workev), *tmp = malloc((size_t)n * sizeof *tmp);
  double *rwork = malloc((size_t)ncv * sizeof *rwork), *rv = malloc(6 * (size_t)n * sizeof *rv);
  a_int *select = calloc((size_t)ncv, sizeof *select);
  *ne = 0;
  if (!resid || !v || !workd || !workl || !d || !z || !workev || !tmp || !rwork || !rv || !select) {
    st = gp_error(GP_ENOMEM, "spectrum: no memory for the complex-shift ARPACK solve (dimension %d)", n);
    goto out;
  }
  if ((st = gp_band_factor_z(bop, sr, si, &info)))
    goto out;
  if (info != 0) {
    st = gp_error(GP_ELAPACK,
                  "spectrum: zgbtrf of the band of A - sigma B failed (info = %d): sigma = %g%+gi is an eigenvalue; "
                  "choose another shift",
                  info, sr, si);
    goto out;
  }
  start_vector(rv, n);
  for (int i = 0; i < n; i++)
    resid[i] = rv[i];
  a_int iparam[11] = {0}, ipntr[14] = {0}, ido = 0, ainfo = 1, einfo = 0;
  iparam[IP_ISHIFT] = 1;
  iparam[IP_MAXITER] = maxiter;
  iparam[IP_MODE] = 1;
  pthread_mutex_lock(&arpack_lock);
  locked = 1;
  for (;;) {
    znaupd_c(&ido, "I", n, "LM", nev, 0.0, resid, ncv, v, n, iparam, ipntr, workd, workl, lworkl, rwork, &ainfo);
    if (ido == 99)
      break;
    if (ido != -1 && ido != 1) {
      st = gp_error(GP_EARPACK, "spectrum: ARPACK requested an unsupported operation (ido = %d)", (int)ido);
      goto out;
    }
    double complex *x = workd + ipntr[PT_X] - 1, *y = workd + ipntr[PT_Y] - 1;
    gp_band_mv_z(bop, 1, x, tmp);
    memcpy(y, tmp, (size_t)n * sizeof *y);
    gp_band_solve_z(bop, y);
  }
  if (ainfo < 0 || (ainfo == 1 && iparam[IP_NCONV] < nev)) {
    st = gp_error(GP_EARPACK,
                  "spectrum: ARPACK znaupd (shift %g%+gi): info = %d: %s (%d of %d wanted Ritz values converged "
                  "after %d restarts, ncv = %d)",
                  sr, si, (int)ainfo, aupd_info(ainfo), (int)iparam[IP_NCONV], nev, (int)iparam[IP_MAXITER], ncv);
    goto out;
  }
  zneupd_c(1, "A", select, d, z, n, sr + I * si, workev, "I", n, "LM", nev, 0.0, resid, ncv, v, n, iparam, ipntr, workd,
           workl, lworkl, rwork, &einfo);
  if (einfo != 0) {
    st = gp_error(GP_EARPACK, "spectrum: ARPACK zneupd (shift %g%+gi): info = %d: %s", sr, si, (int)einfo,
                  eupd_info(einfo));
    goto out;
  }
  pthread_mutex_unlock(&arpack_lock);
  locked = 0;
  int nconv = iparam[IP_NCONV] < nev ? iparam[IP_NCONV] : nev;
  for (int j = 0; j < nconv; j++) {
    double complex mu = (sr + I * si) + 1.0 / d[j];
    double *xr = rv + 4 * (size_t)n, *xi = rv + 5 * (size_t)n;
    for (int i = 0; i < n; i++)
      xr[i] = creal(z[(size_t)j * n + i]), xi[i] = cimag(z[(size_t)j * n + i]);
    gp_spectrum_eig x = {0};
    x.re = creal(mu), x.im = cimag(mu), x.drift = NAN, x.cond = NAN;
    if (si == 0 && fabs(x.im) <= 1e-12 * cabs(mu)) /* a real shift's real eigenvalue (the pencil is real) */
      x.im = 0;
    x.residual = gp_band_residual(bop, nA, nB, x.re, x.im, xr, xi, rv);
    e[(*ne)++] = x;
    if (x.im != 0) {
      x.im = -x.im;
      e[(*ne)++] = x;
    }
  }
  st = general_conds(s, bop, 1, e, *ne);
out:
  if (locked)
    pthread_mutex_unlock(&arpack_lock);
  free(resid), free(v), free(workd), free(workl), free(d), free(z), free(workev), free(tmp), free(rwork), free(rv),
      free(select);
  return st;
}

/* A target counts as found when a computed eigenvalue is within this
 * relative distance: the coarse estimates (poly N = 48) are far better than
 * that, and neighbouring complex modes can be closer than 5% (S3 with
 * rho_bc = neumann: 0.0692 + 0.2152i and 0.0602 + 0.2076i, 5.3%). */
#define NEAR_TOL 1e-3
/* Complex-shift Ritz pairs are kept only with a residual below this: the
 * converged ones have ~1e-16, an unconverged one 1e-5 or more. */
#define CSHIFT_RES 1e-10
/* An accurate target (a finer level's value, err ~1e-8 and better) counts as found within this: members
 * of a real cluster are 4.6e-4 apart (zeta = 3.6, kappa = 0.5, neumann: 0.25494 and 0.25482). */
#define NEAR_ACC 1e-6

static double dist_c(const gp_spectrum_eig *a, const gp_spectrum_eig *b) {
  return fmin(hypot(a->re - b->re, a->im - b->im), hypot(a->re - b->re, a->im + b->im));
}

int gp_spectrum_solve_arpack_near(const gp_spectrum_system *s, int K, const gp_spectrum_arpack_opts *o,
                                  const gp_spectrum_eig *targets, int nt, int nplan, gp_spectrum_arpack_stat *stat,
                                  gp_spectrum_eig *out, int *nout) {
  if (s->symmetric || nt <= 0 || !targets)
    return gp_spectrum_solve_arpack(s, K, o, stat, out, nout);
  gp_band_op bop;
  int st = gp_band_plan(s, &bop);
  if (st)
    return st;
  if (!bop.banded) { /* complex shifts only in band form; the caller's completeness check reports a gap */
    st = solve_real(s, K, o, stat, out, nout, &bop);
    gp_band_free(&bop);
    return st;
  }
  /* The real shift is asked only for the targets in the disc about sigma
   * through the farthest real target (any eigenvalue inside has re >= that
   * target's, so it is a target too): a disc reaching the complex targets
   * can hold a cluster (S1: ~1000 eigenvalues at re = -0.5 at dimension
   * 2048, inside the disc through -0.42 +- 0.36i) that stalls the Arnoldi
   * iteration; the complex targets get their own shifts below. */
  gp_spectrum_arpack_opts o2 = *o;
  int ncomplex = 0;
  double R = 0;
  if (nplan > nt)
    nplan = nt;
  for (int t = 0; t < nplan; t++) {
    if (targets[t].im != 0)
      ncomplex++;
    else
      R = fmax(R, fabs(targets[t].re - o->sigma));
  }
  if (ncomplex && R == 0) { /* no real target: the disc through the nearest ones, whole (nev through a
                              * cluster of equal |theta| stalls the iteration) */
    R = INFINITY;
    for (int t = 0; t < nplan; t++)
      R = fmin(R, hypot(targets[t].re - o->sigma, targets[t].im));
  }
  if (ncomplex) {
    int cnt = 0;
    for (int t = 0; t < nplan; t++)
      cnt += hypot(targets[t].re - o->sigma, targets[t].im) <= 1.05 * R;
    o2.nev = cnt + 2 + s->extra_neutral;
  }
  *nout = -1;
  st = solve_real(s, K, &o2, stat, out, nout, &bop);
  if (st && (st != GP_EARPACK || *nout < 0)) { /* a failure, not "fewer than K": reported as it is */
    gp_band_free(&bop);
    return st;
  }
  st = GP_OK; /* fewer than K from the real shift: the complex shifts below complete the set */
  enum { NEV_C = 4 };
  int cap = *nout + 2 * NEV_C * nt, m = *nout, missing = 0;
  for (int t = 0; t < nt; t++) {
    double best = INFINITY;
    for (int j = 0; j < *nout; j++)
      best = fmin(best, dist_c(&out[j], &targets[t]));
    missing += (t >= nplan ? targets[t].im >= 0 : targets[t].im > 0) &&
               best > (t >= nplan ? NEAR_ACC : NEAR_TOL) * hypot(targets[t].re, targets[t].im);
  }
  if (!missing) {
    gp_band_free(&bop);
    return *nout < K ? gp_error(GP_EARPACK,
                                "spectrum: ARPACK returned %d of the %d modes asked for; raise ncv or "
                                "use --solver dense",
                                *nout, K)
                     : GP_OK;
  }
  gp_spectrum_eig *u = malloc((size_t)cap * sizeof *u), got[2 * NEV_C];
  if (!u) {
    gp_band_free(&bop);
    return gp_error(GP_ENOMEM, "spectrum: no memory for the complex-shift eigenvalues");
  }
  memcpy(u, out, (size_t)m * sizeof *u);
  double nA = gp_band_fnorm(&bop, 0), nB = gp_band_fnorm(&bop, 1);
  for (int t = 0; t < nt && !st; t++) {
    if (!(targets[t].im > 0 || (t >= nplan && targets[t].im == 0)))
      continue;
    double best = INFINITY;
    for (int j = 0; j < m; j++)
      best = fmin(best, dist_c(&u[j], &targets[t]));
    if (best <= (t >= nplan ? NEAR_ACC : NEAR_TOL) * hypot(targets[t].re, targets[t].im))
      continue;
    int ng = 0;
    /* Off the target by 2% of its modulus: a shift on an eigenvalue (the
     * coarse estimate is that accurate) makes theta ~ 1e15 there and leaves
     * the other Ritz values with residuals of 1e-4 (S3, neumann). */
    double off = 0.02 * hypot(targets[t].re, targets[t].im);
    st = solve_cshift(s, &bop, nA, nB, targets[t].re + off, targets[t].im, NEV_C, o->maxiter, got, &ng);
    if (st == GP_EARPACK && t >= nplan) { /* a completing shift that did not converge: the target stays
                                           * missing, and the caller's completeness checks flag it */
      gp_clear_error();
      st = GP_OK, ng = 0;
    }
    for (int k = 0; k < ng && !st; k++) {
      int dup = !(got[k].residual <= CSHIFT_RES); /* not converged: dropped */
      for (int j = 0; j < m && !dup; j++)
        dup = hypot(u[j].re - got[k].re, u[j].im - got[k].im) <= 1e-8 * hypot(got[k].re, got[k].im);
      if (!dup && m < cap)
        u[m++] = got[k];
    }
    if (stat)
      stat->nconv += ng;
  }
  gp_band_free(&bop);
  if (!st) {
    gp_spectrum_sort(u, m);
    int k = m < K ? m : K;
    memcpy(out, u, (size_t)k * sizeof *u);
    *nout = k;
    if (k < K)
      st = gp_error(GP_EARPACK,
                    "spectrum: ARPACK returned %d of the %d modes asked for with %d complex shifts; "
                    "use --solver dense",
                    k, K, missing);
  }
  free(u);
  return st;
}
