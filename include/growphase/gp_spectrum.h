/*
 * gp_spectrum.h - linear stability of the steady state.
 *
 * Exact references first: the active model with rho_bc = rho0 and
 * homogeneous mechanics closes mode by mode into 2x2 systems (derived in
 * MODEL.md's working notes and confirmed in src/spectrum/active_modes.c):
 * with k = n pi/L0, lambda* = E/(E - s), X' = X - X_l,
 *   q = a cos(k X'),  r = b sin(k X'),
 *   G a_t = -(P a + Q b),
 *   b_t  = -(rho0 k/lambda*)(P a + Q b)/G - kD b,
 *   G = gamma lambda* + eta k^2/lambda*,  P = E k^2/lambda*^2,
 *   Q = zeta f'(rho0) k,  kD = kappa + D k^2/lambda*^2.
 */
#ifndef GP_SPECTRUM_H
#define GP_SPECTRUM_H

#include "growphase/gp_model.h"
#include "growphase/gp_params.h"
#include "growphase/gp_result.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Eigenvalues of the 2x2 system of mode n >= 1 of the active model
 * (rho_bc = rho0, one part), least stable first: mu[0] = re0 + i im0,
 * mu[1] = re1 + i im1 (a complex pair has im0 = -im1 > 0). */
int gp_spectrum_active_mode(const gp_model *m, int n, double re[2], double im[2]);

/* The `active_modes` quantity of `growphase eval` (modes 1..n). */
int gp_spectrum_active_modes_quantity(gp_params *p, gp_result *r);

/* ---- Galerkin linearisation (src/spectrum/assemble.c) -------------------
 *
 * The perturbation x = x* + q(X,t), rho = rho0 + r(X,t) about the steady
 * state, with e^{mu t} time dependence, is discretised by Galerkin in the
 * material coordinate X' = X - X_l in [0, L0] and written as the pencil
 *   A x = mu B x,   x = (q coefficients, r coefficients),
 *   B = [[M + K_eta, 0], [rho0 H, W]],  A = [[-K_E, C], [0, -kappa W - K_D]],
 * M = int gamma lambda* phi phi, K_eta = int (eta/lambda*) phi' phi',
 * K_E = int (E/lambda*^2) phi' phi', C = int zeta f'(rho0) phi' psi,
 * H = int psi phi', W = int lambda* psi psi, K_D = int (D/lambda*) psi' psi'.
 * Bases:
 *   GP_BASIS_COSINE  q: cos(n pi X'/L0), n = 0..N-1 (the stress condition is
 *                    natural); r: sin(n pi X'/L0), n = 1..N for rho_bc = rho0
 *                    (meets r = 0), cos(n pi X'/L0), n = 0..N-1 for neumann
 *                    (meets r_X = 0).  Entries are closed-form integrals of
 *                    products of trigonometric functions over each part.
 *   GP_BASIS_POLY    per-part integrated-Legendre (p-version FEM) basis of
 *                    degree N per part, continuous at the interface: the
 *                    remedy for the kink of q at the interface.  Integrals by
 *                    Gauss-Legendre rules that are exact for the polynomial
 *                    degree involved.
 * The rigid translation q = const (mu = 0 exactly: row 0 of the q equation
 * is d/dt int gamma lambda* q = 0) is deflated exactly by restricting q to
 * int gamma lambda* q = 0 (a Schur complement of B); it is counted in
 * `neutral`.  With kappa = 0 and rho_bc = neumann the uniform density
 * change with its dilation is a second exact neutral mode; it stays in the
 * pencil and solvers drop the eigenvalue nearest 0 (`extra_neutral`). */
typedef enum gp_spectrum_basis { GP_BASIS_COSINE = 0, GP_BASIS_POLY = 1 } gp_spectrum_basis;

typedef struct gp_spectrum_system {
  int cap;           /* allocated dimension */
  int dim;           /* nq + nr */
  int nq, nr;        /* q unknowns (after deflation), r unknowns (0: imposed stress) */
  int symmetric;     /* 1: A symmetric and B symmetric positive definite (imposed stress) */
  int neutral;       /* exact neutral modes removed or dropped by the solvers */
  int extra_neutral; /* 1: one exact neutral mode is still in the pencil */
  gp_spectrum_basis basis;
  int nbasis;        /* N */
  double *A, *B;     /* dim x dim, column-major, leading dimension dim */
} gp_spectrum_system;

/* Largest N accepted (the dense pencil of the active model at this N needs
 * about 2 x (2N)^2 doubles). */
#define GP_SPECTRUM_NBASIS_MAX 20000
/* Dimension of the pencil for model m, basis kind and N (GP_EINVAL for a bad N,
 * GP_EDOM when there is no uniform steady state to linearise about). */
int gp_spectrum_system_dim(const gp_model *m, gp_spectrum_basis kind, int nbasis, int *dim);
/* A workspace for pencils of dimension up to `dim_max`; NULL if out of memory. */
gp_spectrum_system *gp_spectrum_system_alloc(int dim_max);
void gp_spectrum_system_free(gp_spectrum_system *s);
/* Assemble the pencil of model m; s->cap must be at least the dimension. */
int gp_spectrum_assemble(const gp_model *m, gp_spectrum_basis kind, int nbasis, gp_spectrum_system *s);

/* ---- eigenvalues with certificates -------------------------------------- */
typedef struct gp_spectrum_eig {
  double re, im;   /* the growth rate mu */
  double residual; /* ||A x - mu B x|| / ((||A|| + |mu| ||B||) ||x||), Frobenius norms */
  double drift;    /* |mu(N) - mu(2N)| / |mu(2N)| (NAN if not computed) */
  int resolved;    /* drift <= drift_tol */
} gp_spectrum_eig;

typedef enum gp_spectrum_solver {
  GP_SOLVER_AUTO = 0,
  GP_SOLVER_DENSE,  /* LAPACKE dsygvd (symmetric-definite) or dggev */
  GP_SOLVER_ARPACK, /* shift-invert about 0: dsaupd/dseupd or dnaupd/dneupd */
  GP_SOLVER_EXACT   /* closed forms and the two-part dispersion relation */
} gp_spectrum_solver;
/* "auto", "dense", "arpack", "exact"; gp_spectrum_solver_parse returns -1 if unknown. */
const char *gp_spectrum_solver_name(gp_spectrum_solver s);
int gp_spectrum_solver_parse(const char *word);

/* Dense solve: the K least-stable eigenvalues (largest real part first;
 * of a complex pair the one with im > 0 first), residuals filled, drift NAN.
 * *nout = min(K, available).  GP_ELAPACK on info != 0. */
int gp_spectrum_solve_dense(const gp_spectrum_system *s, int K, gp_spectrum_eig *out, int *nout);

/* ARPACK options; gp_spectrum_arpack_defaults fills them. */
typedef struct gp_spectrum_arpack_opts {
  int ncv;      /* Lanczos/Arnoldi basis size (0: min(dim, max(2 nev + 1, 20))) */
  int maxiter;  /* restarts (default 3000) */
  double tol;   /* relative accuracy of the Ritz values (0: machine precision) */
  double sigma; /* real shift (default 0; the translation is deflated) */
  int nev;      /* Ritz values wanted (0: K for symmetric pencils, K + 1 otherwise) */
  int nconv;    /* out: Ritz values that converged */
  int iters;    /* out: restarts used */
} gp_spectrum_arpack_opts;
void gp_spectrum_arpack_defaults(gp_spectrum_arpack_opts *o);
/* ARPACK shift-invert solve for the K eigenvalues nearest sigma, returned
 * least stable first, with residuals against the original pencil.
 * GP_EARPACK (with the number converged and what to raise) on failure.
 * Not reentrant: ARPACK keeps Fortran SAVE state. */
int gp_spectrum_solve_arpack(const gp_spectrum_system *s, int K, gp_spectrum_arpack_opts *o, gp_spectrum_eig *out,
                             int *nout);

/* Exact references, least stable first, K >= 1 modes (translation excluded):
 *   imposed stress, one part: -(1 - s/E) alpha_n^2 (S3);
 *   imposed stress, two parts: roots of the dispersion relation
 *     G_l k_l sin(k_l L_l0) cos(k_r L_r0) + G_r k_r sin(k_r L_r0) cos(k_l L_l0) = 0,
 *     G_a = E_a/lambda_a^2 + mu eta_a/lambda_a, k_a^2 = -gamma_a lambda_a mu/G_a,
 *     bracketed by a Pruefer phase whose value /pi counts the roots, and
 *     refined with GSL's Brent solver to 1e-15 relative;
 *   active, rho_bc = rho0, one part: the 2x2 closed forms, all modes 1..N
 *     sorted.
 * `residual` holds the root's bracket width relative to |mu|.  *count
 * (may be NULL) receives the number of roots the phase count says lie in
 * the searched interval (two-part only, else K). */
int gp_spectrum_exact(const gp_model *m, int K, gp_spectrum_eig *out, int *count);

/* ---- the whole computation: N and 2N, drift, flags ---------------------- */
typedef struct gp_spectrum_opts {
  int nmodes;              /* K (default 6) */
  int nbasis;              /* N (default 64) */
  gp_spectrum_solver solver;
  gp_spectrum_basis basis;
  int check;               /* solve again at 2N for the drift (default 1) */
  double drift_tol;        /* resolved when drift <= drift_tol (default 1e-8) */
} gp_spectrum_opts;
void gp_spectrum_opts_defaults(gp_spectrum_opts *o);

typedef struct gp_spectrum_result {
  int n;                   /* eigenvalues in eig[] */
  gp_spectrum_eig eig[64]; /* least stable first */
  int neutral_modes;
  int stable;              /* every reported (resolved) real part < 0 */
  int oscillatory;         /* a reported resolved eigenvalue has im != 0 */
  int unresolved;          /* reported modes that failed the drift test */
  gp_spectrum_solver solver; /* the solver that ran (auto resolved) */
  int dim;                 /* pencil dimension at N */
  int roots_counted;       /* exact solver: roots the phase count found */
  int checked;             /* drift computed (solve at 2N ran) */
  double sigma;            /* ARPACK: the shift used */
  int nev;                 /* ARPACK: Ritz values asked for */
  double seconds;
} gp_spectrum_result;
#define GP_SPECTRUM_MODES_MAX 64
/* Linear stability of model m: GP_EDOM without a uniform steady state,
 * GP_EINVAL for K < 1, K > GP_SPECTRUM_MODES_MAX, N < K + 1 or N too large,
 * GP_ENOMEM if the pencil would not fit (refused before allocating). */
int gp_spectrum_compute(const gp_model *m, const gp_spectrum_opts *o, gp_spectrum_result *r);

#ifdef __cplusplus
}
#endif
#endif /* GP_SPECTRUM_H */
