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
/* The `spectrum` quantity (src/spectrum/quantity.c): the K = n (default 6)
 * least-stable eigenvalues, mu1_re, mu1_im, ..., stable, oscillatory,
 * neutral_modes, unresolved, solver.  Not reentrant (ARPACK). */
int gp_spectrum_quantity(gp_params *p, gp_result *r);
struct gp_spectrum_opts;
/* The same with method options o (NULL: the defaults above): o->nmodes <= 0
 * takes K from n (default 6), o->nbasis <= 0 takes N = max(64, 2K + 2); the
 * solver, basis family and tol are o's.  GP_EINVAL if K is given both ways. */
int gp_spectrum_quantity_opts(gp_params *p, const struct gp_spectrum_opts *o, gp_result *r);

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
  int nbasis;    /* N */
  double *A, *B; /* dim x dim, column-major, leading dimension dim */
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

/* The steady state a pencil is formed about: per part eps_a = 1 - s/E_a and
 * lambda*_a = 1/eps_a.  gp_spectrum_base_of takes them from the model's s;
 * gp_spectrum_base_at_eps puts the critical part (smallest E) at exactly
 * eps, the other at eps_a = ((E_a - E_c) + E_c eps)/E_a, without forming
 * s = E_c (1 - eps) and recomputing 1 - s/E_c from it (which loses
 * DBL_EPSILON/eps relative: 1e-8 at eps = 1e-8).  Imposed stress only for
 * _at_eps (GP_EINVAL otherwise); eps in (0, 1]. */
typedef struct gp_spectrum_base {
  double eps[2];
  double lambda[2];
} gp_spectrum_base;
int gp_spectrum_base_of(const gp_model *m, gp_spectrum_base *b);
int gp_spectrum_base_at_eps(const gp_model *m, double eps, gp_spectrum_base *b);
/* gp_spectrum_assemble about a given base state. */
int gp_spectrum_assemble_base(const gp_model *m, const gp_spectrum_base *b, gp_spectrum_basis kind, int nbasis,
                              gp_spectrum_system *s);

/* ---- eigenvalues with certificates -------------------------------------- */
typedef struct gp_spectrum_eig {
  double re, im;   /* the growth rate mu */
  double residual; /* ||A x - mu B x|| / ((||A|| + |mu| ||B||) ||x||), Frobenius norms */
  double drift;    /* |mu(N) - mu(2N)| / |mu(2N)| (NAN if not computed) */
  int resolved;    /* drift <= drift_tol */
  int mode;        /* mode index n (0 if not determined); one definition, see gp_spectrum_mode_index */
  double cond;     /* rounding: |delta mu|/|mu| <~ cond * DBL_EPSILON (symmetric pencils; NAN otherwise).
                    * The componentwise condition of mu under relative perturbations of the entries
                    * of A and B, (|x|'|A||x|/|x'Ax| + |x|'|B||x|/|x'Bx|), plus, for a solver whose
                    * error is absolute in the spectral radius rho (dense on A x = mu B x), rho/|mu|. */
  double err;      /* bound on the relative error |mu - mu_exact|/|mu| of the value reported (see
                    * gp_spectrum_compute for how each method bounds it; NAN if not bounded) */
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
/* "cosine", "poly"; gp_spectrum_basis_parse returns -1 if unknown. */
const char *gp_spectrum_basis_name(gp_spectrum_basis b);
int gp_spectrum_basis_parse(const char *word);

/* Dense solve: the K least-stable eigenvalues (largest real part first;
 * of a complex pair the one with im > 0 first), residuals filled, drift NAN.
 * *nout = min(K, available).  GP_ELAPACK on info != 0.
 * Symmetric pencils are solved inverted (GP_DENSE_INVERTED): with the
 * translation deflated -A = K_E is positive definite, and dsygvd on
 * B x = theta (-A) x, theta = -1/mu, gives the least-stable (smallest |mu|)
 * modes with an error relative to |mu| instead of to the spectral radius
 * max|mu| (which near the threshold is eps^-2 times larger: see scaling.c). */
typedef enum gp_dense_form { GP_DENSE_INVERTED = 0, GP_DENSE_DIRECT = 1 } gp_dense_form;
int gp_spectrum_solve_dense(const gp_spectrum_system *s, int K, gp_spectrum_eig *out, int *nout);
/* As gp_spectrum_solve_dense with the form chosen (GP_DENSE_DIRECT: dsygvd on
 * A x = mu B x, the baseline; general pencils ignore the form). */
int gp_spectrum_solve_dense_form(const gp_spectrum_system *s, int K, gp_dense_form form, gp_spectrum_eig *out,
                                 int *nout);

/* ARPACK options; gp_spectrum_arpack_defaults fills them. */
typedef struct gp_spectrum_arpack_opts {
  int ncv;      /* Lanczos/Arnoldi basis size (0: min(dim, max(2 nev + 1, 20))) */
  int maxiter;  /* restarts (default 500) */
  double tol;   /* relative accuracy of the Ritz values (0: machine precision) */
  double sigma; /* real shift (default 0; the translation is deflated) */
  int nev;      /* Ritz values wanted (0: K for symmetric pencils, K + 1 otherwise) */
} gp_spectrum_arpack_opts;
void gp_spectrum_arpack_defaults(gp_spectrum_arpack_opts *o);
/* What an ARPACK solve did (outputs only; the options above are inputs). */
typedef struct gp_spectrum_arpack_stat {
  int nconv;     /* Ritz values that converged */
  int iters;     /* restarts used */
  int banded;    /* 1 if A - sigma B was factored in band storage (dpbtrf/dgbtrf) */
  int bandwidth; /* its bandwidth (symmetric: superdiagonals; general: kl + ku) */
  int nev;       /* Ritz values asked for */
  double sigma;  /* the shift used (moved off 0 when the pencil has an extra neutral mode) */
} gp_spectrum_arpack_stat;
/* ARPACK shift-invert solve for the K eigenvalues nearest sigma, returned
 * least stable first, with residuals against the original pencil.
 * GP_EARPACK (with the number converged and what to raise) on failure.
 * Not reentrant: ARPACK keeps Fortran SAVE state. */
int gp_spectrum_solve_arpack(const gp_spectrum_system *s, int K, const gp_spectrum_arpack_opts *o,
                             gp_spectrum_arpack_stat *stat, gp_spectrum_eig *out, int *nout);

/* Exact references, least stable first, K >= 1 modes (translation excluded):
 *   imposed stress, one part: -(1 - s/E) alpha_n^2 (S3);
 *   imposed stress, two parts: roots of the dispersion relation
 *     G_l k_l sin(k_l L_l0) cos(k_r L_r0) + G_r k_r sin(k_r L_r0) cos(k_l L_l0) = 0,
 *     G_a = E_a/lambda_a^2 + mu eta_a/lambda_a, k_a^2 = -gamma_a lambda_a mu/G_a,
 *     bracketed by a Pruefer phase whose value /pi counts the roots, and
 *     refined with GSL's Brent solver to 1e-15 relative;
 *   active, rho_bc = rho0, one part: the 2x2 closed forms, all modes 1..N
 *     sorted;
 *   active, rho_bc = neumann, one part: roots of the 2x2 boundary
 *     determinant of u'' = M(mu) u, u = (delta sigma, r) (src/spectrum/exact.c,
 *     evaluated in a scaled form), seeded by a poly-basis Galerkin solve
 *     (p = 40), refined on the determinant by Brent (real) or Newton
 *     (complex), and counted by the argument principle on a rectangle that
 *     holds them (GP_ENOCONV if the count disagrees); *count is that count.
 * `residual` holds the root's bracket width (neumann complex roots: the last
 * Newton step) relative to |mu|.  *count
 * (may be NULL) receives the number of roots the phase count says lie in
 * the searched interval (two-part only, else K). */
int gp_spectrum_exact(const gp_model *m, int K, gp_spectrum_eig *out, int *count);
/* gp_spectrum_exact about a given base state (imposed stress only). */
int gp_spectrum_exact_base(const gp_model *m, const gp_spectrum_base *b, int K, gp_spectrum_eig *out, int *count);

/* Sort eigenvalues least stable first (re descending, then im descending). */
void gp_spectrum_sort(gp_spectrum_eig *e, int n);

/* ---- the whole computation: a method that certifies to tol -------------- *
 *
 * With solver AUTO (and neither fixed_basis nor fixed_family set) the least
 * costly method that certifies every requested eigenvalue to o->tol:
 *   1. the exact relation where one exists (GP_METHOD_CLOSED_FORM: imposed
 *      stress, one part, and the active model with rho_bc = rho0, one part;
 *      GP_METHOD_DISPERSION: imposed stress, two parts, and the active model
 *      with rho_bc = neumann, one part);
 *   2. otherwise, or where it cannot certify, the Galerkin pencil with the
 *      per-part polynomial family, N = 24, 48, 96, ... (each level reuses
 *      the previous solve) until every err <= tol or the pencil at 2N would
 *      pass dimension 512.
 * The method with the smaller largest err is kept when none certifies; the
 * eigenvalues with err > tol are then flagged unresolved and `tried` lists
 * each method tried with its outcome.  A forced solver (DENSE, ARPACK),
 * fixed_family or fixed_basis give the Galerkin pencil at N (escalated from
 * N only with fixed_family and not fixed_basis); EXACT the exact relation.
 *
 * Error bounds (eig.err, relative to |mu|):
 *   closed forms: rounding of the formula (8 DBL_EPSILON; for the 2x2 roots
 *   near a double root, the root error of the perturbed discriminant);
 *   dispersion relations: the final bracket width (or Newton step) plus the
 *   rounding noise of the relation divided by its derivative there (the
 *   square root form near a double root);
 *   Galerkin: the value reported is the one of the finer level 2N, and
 *   err = c |mu(2N) - mu(N)|/|mu(2N)| + 16 DBL_EPSILON (1 + cond), c = 1
 *   (poly: exponential convergence, so the error of mu(2N) is far below the
 *   drift) or c = 2 (cosine: order 1 at the interface kink, where
 *   err(2N) ~ drift; the factor 2 is the margin).  Matching between N and 2N
 *   is by rank for symmetric pencils (Ritz values of nested spaces converge
 *   monotonically, Poincare separation) and by nearest eigenvalue (mutual,
 *   conjugates included) otherwise; an eigenvalue without a mutual match has
 *   err = INFINITY, except in a cluster (another fine eigenvalue nearer its
 *   match but within twice the drift of it: the drift plus the cluster's
 *   width is then the drift used).  With check = 0, err is NAN. */
typedef struct gp_spectrum_opts {
  int nmodes; /* K (default 6) */
  int nbasis; /* N (default 64) */
  gp_spectrum_solver solver;
  gp_spectrum_basis basis;
  int check;          /* solve again at 2N for the drift (default 1) */
  double drift_tol;   /* forced Galerkin paths: resolved when err <= max(tol, drift_tol) (default 0: tol) */
  double tol;         /* target relative accuracy of every requested eigenvalue (default 1e-10) */
  int eigenfunctions; /* 1: return each eigenfunction (delta u, delta rho on a grid of X) (default 0) */
  int fixed_basis;    /* 1: N = nbasis as given (the CLI's --basis): no exact solver, no escalation */
  int fixed_family;   /* 1: the family `basis` as given (the CLI's --family): no exact solver */
} gp_spectrum_opts;
void gp_spectrum_opts_defaults(gp_spectrum_opts *o);

typedef enum gp_spectrum_method {
  GP_METHOD_NONE = 0,
  GP_METHOD_CLOSED_FORM, /* S3 closed form, or the 2x2 mode systems of rho_bc = rho0 */
  GP_METHOD_DISPERSION,  /* the two-part or the neumann dispersion relation */
  GP_METHOD_GALERKIN     /* the pencil, family and N in the result */
} gp_spectrum_method;
/* "none", "closed_form", "dispersion", "galerkin". */
const char *gp_spectrum_method_name(gp_spectrum_method m);

/* Points of the eigenfunction grid: X' = i L0/(GP_SPECTRUM_EF_POINTS - 1). */
#define GP_SPECTRUM_EF_POINTS 101

typedef struct gp_spectrum_result {
  int n;                   /* eigenvalues in eig[] */
  gp_spectrum_eig eig[64]; /* least stable first */
  int neutral_modes;
  int stable;      /* the least-stable eigenvalue of the whole spectrum (eig[0]) has re < 0; -1: cannot tell (a
               * Galerkin window that does not reach a locally unstable band of modes: see `tried`) */
  int oscillatory; /* a reported resolved eigenvalue has im != 0 */
  int unresolved;  /* reported modes whose err exceeds the tolerance */
  gp_spectrum_solver solver; /* the solver that ran (auto resolved) */
  int dim;                   /* pencil dimension of the values reported (Galerkin) */
  int roots_counted;         /* exact solver: roots the phase count found */
  int checked;               /* drift computed (solve at 2N ran) */
  double sigma;              /* ARPACK: the shift used */
  int nev;                   /* ARPACK: Ritz values asked for */
  double seconds;
  gp_spectrum_method method;      /* the method whose values are reported */
  gp_spectrum_basis family;       /* Galerkin: the basis family */
  int nbasis;                     /* Galerkin: N of the values reported (the finer level of the check) */
  double tol;                     /* the tolerance applied */
  char tried[1024];               /* the methods tried, in order, with their outcome */
  gp_spectrum_arpack_stat arpack; /* ARPACK: what the last solve did */
  /* Eigenfunctions (opts.eigenfunctions): for eigenvalue j, delta u and
   * delta rho at X'_i = i L0/(GP_SPECTRUM_EF_POINTS - 1), i = 0..100,
   * real and imaginary parts, ef_u_re[j * GP_SPECTRUM_EF_POINTS + i], ...
   * Normalised so that max_i |delta u_i| = 1 with delta u real and
   * positive where |delta u| is largest (imposed stress: delta rho = 0).
   * Owned by the result: gp_spectrum_result_free (NULL when not asked). */
  double *ef_u_re, *ef_u_im, *ef_r_re, *ef_r_im;
  /* When eigenvalues stay unresolved after the default's ladder: the forced basis that may certify them
   * (suggest_nbasis > 0: `--family poly --basis suggest_nbasis`, a check pencil of dimension suggest_dim,
   * beyond the default's limit of 512), else 0 and suggest_why says why none is suggested. */
  int suggest_nbasis, suggest_dim;
  char suggest_why[160];
} gp_spectrum_result;
#define GP_SPECTRUM_MODES_MAX 64
/* Linear stability of model m: GP_EDOM without a uniform steady state,
 * GP_EINVAL for K < 1, K > GP_SPECTRUM_MODES_MAX, N < K + 1 or N too large,
 * GP_ENOMEM if the pencil would not fit (refused before allocating).
 * Every eigenvalue carries its mode index (gp_spectrum_mode_index). */
int gp_spectrum_compute(const gp_model *m, const gp_spectrum_opts *o, gp_spectrum_result *r);
/* Frees the eigenfunction arrays of r (safe on a result without them). */
void gp_spectrum_result_free(gp_spectrum_result *r);

/* ---- mode index: one definition ------------------------------------------
 *
 * The mode index n of an eigenfunction is the dominant cosine index of its
 * displacement perturbation delta u = q over the material interval
 * X' in [0, L0]: the n >= 1 that maximises |int_0^L0 q(X') cos(n pi X'/L0) dX'|
 * (q complex for an oscillatory mode; the translation, n = 0, is deflated).
 * For the closed forms q = cos(n pi X'/L0) exactly, so n is the n of
 * k = n pi/L0 in MODEL.md and of `eval active_modes` (S3's unstable pair is
 * n = 7); both eigenvalues of one 2x2 mode system share n.  Two parts under
 * imposed stress: q is the dispersion relation's own eigenfunction at the
 * eigenvalue; so for the neumann relation's roots (one part, rho_bc =
 * neumann) where that gives n <= 16 without a near-tie (exact.c).  Otherwise q comes from the polynomial Galerkin pencil at
 * degree 48 at the eigenvalue (inverse iteration).  Projected on a 385-point
 * grid with the trapezoidal rule, n <= 96.  0 when it could not be determined. */
int gp_spectrum_mode_index(const gp_model *m, double re, double im, int *mode);

/* ---- near the threshold (src/spectrum/scaling.c) -------------------------
 *
 * The slowest rate mu_1 as the critical part (smallest E) approaches its
 * threshold, eps = 1 - s/E_c -> 0, imposed stress, one or two parts.  One
 * part: mu_1 = -eps alpha_1^2 = -E pi^2 eps^3/(gamma L0^2 + eta pi^2 eps^2)
 * (S3), asymptote -(E pi^2/(gamma L0^2)) eps^3, crossover where
 * gamma L0^2/eps^2 = eta pi^2, eps_c = L0 sqrt(gamma/eta)/pi.  Two parts,
 * one critical: the critical part is stretched 1/eps and its friction
 * (~ 1/eps) outweighs the other part's, which moves with the interface as a
 * free end: mu_1 -> -(E_c pi^2/(gamma_c L_c0^2)) eps^3 with an O(eps)
 * correction (measured by `growphase scaling`).  Both critical (E_l = E_r):
 * the coefficient is the first rate of -(E q')' = nu gamma q, free ends. */
typedef enum gp_scaling_solver {
  GP_SCALING_DENSE = 0,    /* dsygvd on the inverted pencil (the fix) */
  GP_SCALING_DENSE_DIRECT, /* dsygvd on A x = mu B x (the baseline) */
  GP_SCALING_ARPACK,       /* dsaupd shift-invert, sigma = 0 */
  GP_SCALING_EXACT,        /* closed form (one part) or dispersion relation (two parts) */
  GP_SCALING_NSOLVERS
} gp_scaling_solver;
/* "dense", "dense_direct", "arpack", "exact". */
const char *gp_scaling_solver_name(gp_scaling_solver s);

typedef struct gp_scaling_opts {
  int nbasis;              /* N (default 64) */
  gp_spectrum_basis basis; /* default cosine */
  unsigned solvers;        /* bit (1u << gp_scaling_solver); default all; exact always runs */
  int check;               /* drift against 2N in the error estimate (default 1) */
} gp_scaling_opts;
void gp_scaling_opts_defaults(gp_scaling_opts *o);

typedef struct gp_scaling_point {
  double eps;
  double asymptote;                     /* -(coefficient) eps^3 */
  double mu[GP_SCALING_NSOLVERS];       /* mu_1 (NAN: not run or failed) */
  double est[GP_SCALING_NSOLVERS];      /* estimated relative error of mu_1: 2 drift + 16 cond DBL_EPSILON */
  double err[GP_SCALING_NSOLVERS];      /* |mu - exact|/|exact| (the check of est) */
  double exponent[GP_SCALING_NSOLVERS]; /* d ln|mu_1|/d ln eps, centred differences on the grid */
  double exponent_analytic;             /* one part: 3 - 2x/(1 + x), x = eta pi^2 eps^2/(gamma L0^2); else NAN */
  double naive_err;                     /* dense with s = E_c (1 - eps) and 1 - s/E_c recomputed, vs exact */
} gp_scaling_point;

typedef struct gp_scaling_summary {
  double coefficient; /* mu_1 ~ -coefficient eps^3 */
  double eps_c;       /* crossover of the critical part */
  int critical;       /* 0 left (or only) part, 1 right, 2 both */
  /* Per solver and tolerance (1e-8, 1e-3): the smallest grid eps down to
   * which the estimate says the solver is accurate (NAN: nowhere), and the
   * largest grid eps at which the actual error first exceeds it (NAN: never). */
  double claimed[GP_SCALING_NSOLVERS][2];
  double lost[GP_SCALING_NSOLVERS][2];
} gp_scaling_summary;

/* mu_1 for each eps[0..n-1] (strictly decreasing, in (0, 1]) of the
 * imposed-stress model m (its sigma_b is ignored: the base state is put at
 * each eps by gp_spectrum_base_at_eps).  A solver that fails at a point
 * leaves NAN there and the run continues; GP_EINVAL for bad input. */
int gp_spectrum_scaling(const gp_model *m, const double *eps, int n, const gp_scaling_opts *o, gp_scaling_point *pts,
                        gp_scaling_summary *sum);

/* ---- following eigenvalues along a parameter (src/spectrum/track.c) ------
 *
 * The K least-stable eigenvalues at the first parameter value are followed
 * along the grid: at each step the whole pencil is solved (dense dggev, its
 * eigenvectors kept) and each tracked mode takes the eigenvalue whose
 * eigenvector has the largest overlap |v_prev^H w|/(|v_prev| |w|) with its
 * previous one (greedy assignment, largest overlaps first), not the one of
 * the same rank.  Between steps, a tracked eigenvalue that changes from
 * real to complex (or back) brackets a merge of a real pair into a complex
 * pair (onset of oscillation), and a real part that changes sign brackets
 * a loss (or gain) of stability; each is located by GSL's Brent solver to
 * xtol in the parameter, evaluating at p the eigenvalue nearest the value
 * predicted by linear interpolation from the bracket's ends (warm start),
 * with g(p) = -(2 im)^2 (complex) or +(distance to the nearest other real
 * eigenvalue)^2 (real) for a merge, and g(p) = re for a crossing.
 *
 * Whole-spectrum counts (nothing is missed by following only K modes): at
 * every step the number of eigenvalues with re > 0 and of complex pairs
 * (im > 0) over the whole resolved spectrum (the eigenvalues whose
 * eigenvector has less than 1% of its weight in the upper half of the
 * cosine basis; every eigenvalue for the poly family) is counted; where a count
 * changes between steps the change is located by bisection to xtol in the
 * parameter (several changes in one interval one after the other), reported
 * as an event with the eigenvalue that causes it, its mode index and
 * frequency |im|, and that mode is added to the tracked set (its column is
 * NAN before the step it joins). */
#define GP_TRACK_EVENTS_MAX 4096
typedef enum gp_track_event_type { GP_TRACK_MERGE = 0, GP_TRACK_CROSSING = 1 } gp_track_event_type;
typedef struct gp_track_event {
  gp_track_event_type type;
  double param;   /* located value */
  double bracket; /* width of the final Brent (or bisection) bracket */
  double re, im;  /* the eigenvalue there */
  int mode;       /* index of the tracked mode (0-based column) */
  int to_complex; /* merge: 1 real -> complex along the grid; crossing: 1 re goes - -> + */
  int mode_index; /* n of the eigenvalue's eigenfunction (0 if not determined) */
  double freq;    /* |im| there */
  int counted;    /* 1: found by the whole-spectrum count; 0: by a tracked mode */
  int located;    /* 1: the event is where its eigenvalue says (crossing: |re| <= 1e-8 max(1, |mu|); merge:
                   * |im| <= 1e-4 max(1, |mu|)); 0: the count changed because an eigenvalue entered or left
                   * the resolved set at this basis, not because it crossed: no change of stability is claimed */
} gp_track_event;
typedef struct gp_track_opts {
  int nmodes;              /* K (default 6) */
  int nbasis;              /* N (default 48) */
  gp_spectrum_basis basis; /* default cosine */
  double xtol;             /* parameter tolerance (default 1e-12 relative, absolute below 1) */
  int fixed;               /* 1: the Galerkin pencil of basis/nbasis as given (the CLI's --basis, --family);
                            * 0 (default): the exact mode systems where they exist (active, rho_bc = rho0,
                            * one part), else that pencil */
  int keep_partial;        /* 1: where the neumann relation's path refuses (GP_ENOCONV) after two or more grid
                            * values, return GP_OK with the path up to the last value reached and `partial`
                            * set (the CLI's text table); 0 (default): the error only */
} gp_track_opts;
void gp_track_opts_defaults(gp_track_opts *o);
typedef struct gp_track_result {
  int nsteps, K;   /* K: tracked columns (the K asked for plus the modes events added) */
  double *param;   /* nsteps */
  double *re, *im; /* nsteps x K, row-major by step */
  double *overlap; /* nsteps x K: overlap of the match (1 at step 0; NAN before a column joins) */
  int *mode_index; /* nsteps x K: mode index n of the tracked eigenvalue (0: not determined) */
  int *unstable;   /* nsteps: eigenvalues with re > 0 over the whole resolved spectrum */
  int *pairs;      /* nsteps: complex pairs over the whole resolved spectrum (GP_METHOD_DISPERSION: but those of
                    * pairs_near) */
  int nevents;
  gp_track_event ev[GP_TRACK_EVENTS_MAX];
  int method;          /* GP_METHOD_CLOSED_FORM (every mode's 2x2 system), GP_METHOD_DISPERSION (rho_bc = neumann:
                       * argument-principle counts of the relation, count.c) or GP_METHOD_GALERKIN (the pencil) */
  int modes_counted;   /* closed form: the largest mode bound n_max along the grid (modes beyond are stable, real) */
  int events_dropped;  /* events found beyond GP_TRACK_EVENTS_MAX (not stored) */
  int unresolved;      /* Galerkin: events whose count change could not be resolved (located = 0) */
  int band_reach;      /* Galerkin, active one part (neumann): the largest mode bound of the rho0 mode systems
                       * on the grid (a predictor of how far unstable or complex modes reach), else 0 */
  int basis_reach;     /* Galerkin: the modes the counts resolve (n <= N/2) */
  int *pairs_near;     /* GP_METHOD_DISPERSION (else NULL): nsteps: the complex pairs inside the box about mu* that
                        * `pairs` leaves out (see pairs_min_im), counted at each value (a disc about mu* proven to
                        * hold only real roots, track.c), their merges not located; -1: unknown there */
  double pairs_min_im; /* GP_METHOD_DISPERSION (neumann, count.c): `pairs` counts every complex pair with
                        * im > pairs_min_im (all lie in the proven disc |mu| <= gp_neu_complex_bound) except in
                        * the box |re - mu*| < 0.2 |mu*|, im < 0.05 |mu*| about the real roots' accumulation
                        * point mu* = -E/(lambda* eta) (track.c); those are pairs_near; else 0 */
  int pairs_edge;      /* GP_METHOD_DISPERSION: pieces of the path where a complex root crossed the edge of that box
                        * (`pairs` and pairs_near change with no merge; their sum does not) */
  double pairs_stop;   /* GP_METHOD_DISPERSION: the pairs are not followed from this value on (pairs[i] = -1,
                        * unknown; too costly near c -> 1); NAN where followed throughout, else 0 */
  char pairs_why[320]; /* with pairs_stop: why */
  int partial;         /* keep_partial: the path stopped early; its nsteps values and their events are complete,
                        * values[nsteps] (partial_stop) was not reached, for the reason partial_why */
  int partial_status;  /* with partial: the status the path stopped with */
  double partial_stop; /* with partial: the first grid value not reached */
  char partial_why[480];
} gp_track_result;
/* Track along parameter `id` over values[0..n-1] (monotone), the other
 * parameters from p.  The result owns its arrays (gp_track_result_free).
 * GP_EINVAL for bad input (naming the parameter and range), GP_EDOM where
 * a value has no steady state, GP_ELAPACK on a failed solve. */
int gp_spectrum_track(const gp_params *p, int id, const double *values, int n, const gp_track_opts *o,
                      gp_track_result *r);
void gp_track_result_free(gp_track_result *r);

#ifdef __cplusplus
}
#endif
#endif /* GP_SPECTRUM_H */
