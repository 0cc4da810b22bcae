/*
 * test_faults.c - numerical faults are reported, never turned into numbers:
 * LAPACK info != 0 (a "symmetric-definite" pencil that is not definite) gives GP_ELAPACK with the routine and info in the message;
 * ARPACK stopped after one restart gives GP_EARPACK saying how many
 * converged and what to raise; neither returns eigenvalues.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "growphase/gp_model.h"
#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"

static int fails, passes;
static void check(int ok, const char *what) {
  if (ok)
    passes++;
  else {
    fails++;
    printf("FAIL %s (message: %s)\n", what, gp_last_error());
  }
}

int main(void) {
  /* 1. LAPACK: neither B nor -A is positive definite. */
  gp_spectrum_system *s = gp_spectrum_system_alloc(8);
  s->dim = s->nq = 8;
  s->nr = 0;
  s->symmetric = 1;
  s->basis = GP_BASIS_COSINE;
  s->nbasis = 9;
  memset(s->A, 0, 64 * sizeof(double));
  memset(s->B, 0, 64 * sizeof(double));
  for (int i = 0; i < 8; i++) {
    s->A[i * 9] = (i % 2) ? 1.0 : -1.0; /* -A indefinite: the (inverted) symmetric solve factors -A */
    s->B[i * 9] = -1.0;                 /* and B not definite either */
  }
  gp_spectrum_eig e[8];
  int n = -1;
  int st = gp_spectrum_solve_dense(s, 3, e, &n);
  check(st == GP_ELAPACK && strstr(gp_last_error(), "dsyg") && n <= 0,
        "dense solve of an indefinite pencil: GP_ELAPACK naming the LAPACK routine, no eigenvalues");
  gp_spectrum_system_free(s);

  /* 2. ARPACK: a two-part pencil with one restart allowed. */
  gp_params p;
  gp_model m;
  gp_params_init(&p);
  const char *a[] = {"sigma_b=0.5", "E_l=1", "E_r=1.25", "eta_l=1.5", "gamma_l=1.5", "L_l0=15", "L_r0=15"};
  for (size_t i = 0; i < sizeof a / sizeof a[0]; i++)
    gp_params_assign(&p, a[i]);
  gp_model_from_params(&p, &m, 1, 0);
  int dim;
  gp_spectrum_system_dim(&m, GP_BASIS_COSINE, 400, &dim);
  s = gp_spectrum_system_alloc(dim);
  st = gp_spectrum_assemble(&m, GP_BASIS_COSINE, 400, s);
  check(st == GP_OK, "assemble");
  gp_spectrum_arpack_opts ao;
  gp_spectrum_arpack_defaults(&ao);
  ao.maxiter = 1;
  ao.ncv = 8;
  gp_spectrum_eig ee[12];
  n = -1;
  st = gp_spectrum_solve_arpack(s, 6, &ao, NULL, ee, &n);
  check(st == GP_EARPACK && strstr(gp_last_error(), "converged") &&
            (strstr(gp_last_error(), "raise") || strstr(gp_last_error(), "increase")),
        "ARPACK with maxiter = 1: GP_EARPACK saying how many converged and what to raise");
  gp_spectrum_system_free(s);

  /* 3. The band path (poly family, banded.c) reports the same way: one restart allowed. */
  gp_spectrum_system_dim(&m, GP_BASIS_POLY, 200, &dim);
  s = gp_spectrum_system_alloc(dim);
  check(gp_spectrum_assemble(&m, GP_BASIS_POLY, 200, s) == GP_OK, "assemble poly");
  gp_spectrum_arpack_stat ast;
  n = -1;
  st = gp_spectrum_solve_arpack(s, 6, &ao, &ast, ee, &n);
  check(st == GP_EARPACK && ast.banded && strstr(gp_last_error(), "converged") && strstr(gp_last_error(), "raise"),
        "band-form ARPACK with maxiter = 1: GP_EARPACK saying how many converged and what to raise");
  gp_spectrum_system_free(s);

  /* 4. A band factorisation that fails: a general diagonal pencil shifted onto its eigenvalue -6. */
  s = gp_spectrum_system_alloc(32);
  s->dim = s->nq = 32;
  s->nr = 0;
  s->symmetric = 0;
  s->extra_neutral = 0;
  memset(s->A, 0, 32 * 32 * sizeof(double));
  memset(s->B, 0, 32 * 32 * sizeof(double));
  for (int i = 0; i < 32; i++)
    s->A[i * 33] = -(i + 1.0), s->B[i * 33] = 1.0;
  gp_spectrum_arpack_defaults(&ao);
  ao.sigma = -6;
  n = -1;
  st = gp_spectrum_solve_arpack(s, 3, &ao, &ast, ee, &n);
  check(st == GP_ELAPACK && strstr(gp_last_error(), "dgbtrf") && strstr(gp_last_error(), "another shift") && n <= 0,
        "band LU of A - sigma B singular: GP_ELAPACK naming dgbtrf and what to do, no eigenvalues");
  gp_spectrum_system_free(s);
  printf("%d passed, %d failed\n", passes, fails);
  return fails ? 1 : 0;
}
