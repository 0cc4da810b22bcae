/*
 * test_dense_arpack.c - the dense (LAPACKE) and ARPACK shift-invert paths
 * agree on the least-stable modes of the same pencil: two-part imposed
 * stress (dsygvd vs dsaupd), the active model with rho_bc = rho0 in the
 * oscillatory-unstable regime (dggev vs dnaupd with the planned shift),
 * rho_bc = neumann (coupled modes), neumann with kappa = 0 (a second exact
 * neutral mode, dropped by both) and two-part active mechanics.  Tolerance
 * 1e-10 relative to |mu| (both are backward stable; ARPACK is run to
 * machine precision), and residual certificates below 1e-12.
 * Also the neumann spectrum in two independent bases: the poly basis is
 * converged (p = 40 vs 48 to 1e-10) and the cosine basis, whose functions
 * all have zero end slope while the eigenfunctions do not, converges to it
 * algebraically (order >= 0.8 between N = 200 and 400).
 */
#include <stdlib.h>

#include "check.h"
#include "growphase/gp_spectrum.h"
#include "model_helper.h"

static int solve(const gp_model *m, gp_spectrum_basis b, int N, int K, int arpack, gp_spectrum_eig *e) {
  int dim, n = 0;
  gp_spectrum_system_dim(m, b, N, &dim);
  gp_spectrum_system *s = gp_spectrum_system_alloc(dim);
  int st = gp_spectrum_assemble(m, b, N, s);
  if (!st) {
    if (arpack) {
      gp_spectrum_arpack_opts ao;
      gp_spectrum_arpack_defaults(&ao);
      st = gp_spectrum_solve_arpack(s, K, &ao, NULL, e, &n);
    } else {
      st = gp_spectrum_solve_dense(s, K, e, &n);
    }
  }
  gp_spectrum_system_free(s);
  if (st)
    printf("solver error: %s\n", gp_last_error());
  return st || n != K ? -1 : 0;
}

static void compare(const char *name, gp_model m, int N, int K) {
  gp_spectrum_eig d[16], a[16];
  char what[160];
  check_true(name, solve(&m, GP_BASIS_COSINE, N, K, 0, d) == 0);
  /* For the active model the ARPACK path is driven as gp_spectrum_compute drives it (planned shift). */
  gp_spectrum_opts o;
  gp_spectrum_opts_defaults(&o);
  o.nmodes = K, o.nbasis = N, o.solver = GP_SOLVER_ARPACK, o.check = 0;
  gp_spectrum_result r;
  int st = gp_spectrum_compute(&m, &o, &r);
  if (st)
    printf("arpack: %s\n", gp_last_error());
  check_true("arpack path ran", st == GP_OK && r.n == K && r.solver == GP_SOLVER_ARPACK);
  for (int j = 0; j < K && !st; j++)
    a[j] = r.eig[j];
  for (int j = 0; j < K && !st; j++) {
    double err = hypot(d[j].re - a[j].re, d[j].im - a[j].im) / hypot(d[j].re, d[j].im);
    snprintf(what, sizeof what, "%s: mode %d dense (%.15g%+.15gi) vs arpack (%.15g%+.15gi)", name, j + 1, d[j].re,
             d[j].im, a[j].re, a[j].im);
    check_rel(what, 1 + err, 1, 1e-10);
    snprintf(what, sizeof what, "%s: mode %d residuals %.1e %.1e < 1e-12", name, j + 1, d[j].residual, a[j].residual);
    check_true(what, d[j].residual < 1e-12 && a[j].residual < 1e-12);
  }
}

int main(void) {
  compare("two-part imposed",
          make_model("sigma_b=0.5", "E_l=1", "E_r=1", "eta_l=1.5", "gamma_l=1.5", "eta_r=1", "gamma_r=1", "L_l0=10",
                     "L_r0=20", NULL),
          256, 6);
  compare("active rho0 kappa=0.1", make_model("zeta=2", "kappa=0.1", NULL), 64, 4);
  compare("active rho0 kappa=1", make_model("zeta=2", "kappa=1", NULL), 64, 4);
  compare("active neumann kappa=0.5", make_model("zeta=2", "kappa=0.5", "rho_bc=neumann", NULL), 64, 4);
  compare("active neumann kappa=0", make_model("zeta=2", "kappa=0", "rho_bc=neumann", NULL), 48, 4);
  compare("active two-part rho0", make_model("zeta=2", "kappa=0.5", "E_l=1", "E_r=1.5", "L_l0=4", "L_r0=6", NULL), 48,
          4);
  /* neumann in two bases: poly converged; cosine converges algebraically towards it. */
  gp_model nm = make_model("zeta=2", "kappa=0.5", "rho_bc=neumann", NULL);
  gp_spectrum_eig c1[4], c2[4], p[4], p2[4];
  check_true("neumann cosine N=200", solve(&nm, GP_BASIS_COSINE, 200, 4, 0, c1) == 0);
  check_true("neumann cosine N=400", solve(&nm, GP_BASIS_COSINE, 400, 4, 0, c2) == 0);
  check_true("neumann poly p=40", solve(&nm, GP_BASIS_POLY, 40, 4, 0, p) == 0);
  check_true("neumann poly p=48", solve(&nm, GP_BASIS_POLY, 48, 4, 0, p2) == 0);
  for (int j = 0; j < 4; j++) {
    check_rel("neumann poly p=40 vs p=48 (converged)", p[j].re, p2[j].re, 1e-10);
    double e1 = hypot(c1[j].re - p2[j].re, c1[j].im - p2[j].im), e2 = hypot(c2[j].re - p2[j].re, c2[j].im - p2[j].im);
    char what[128];
    snprintf(what, sizeof what, "neumann cosine mode %d: error %.2e (N=200) -> %.2e (N=400), order %.2f >= 0.8", j + 1,
             e1, e2, log2(e1 / e2));
    check_true(what, log2(e1 / e2) >= 0.8 && e2 < 2e-2 * hypot(p2[j].re, p2[j].im));
  }
  return check_summary();
}
