/*
 * quantity.c - the `spectrum` quantity of `growphase eval` (and so of
 * `growphase sweep`): the K least-stable eigenvalues of the linearisation
 * about the steady state, as gp_spectrum_compute finds them by default (the
 * method that certifies every rate to 1e-10: the exact relation where one
 * exists, else the poly Galerkin family raised until it certifies).  Each
 * rate carries its error bound err |mu|; `stable` is that of the whole
 * spectrum (the least-stable eigenvalue of the method).  Registered with GP_QUANTITY_SERIAL: the
 * ARPACK path is not reentrant.  No timing is reported, so a sweep's CSV
 * does not depend on the number of threads.
 */
#include <math.h>
#include <stdio.h>

#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"

/* Outputs per mode (re, im, mode) and the six summary outputs must fit a gp_result. */
#define QUANTITY_MODES_MAX ((GP_RESULT_MAX_OUT - 6) / 3)

int gp_spectrum_quantity(gp_params *p, gp_result *r) { return gp_spectrum_quantity_opts(p, NULL, r); }

int gp_spectrum_quantity_opts(gp_params *p, const gp_spectrum_opts *given, gp_result *r) {
  gp_model m;
  int st = gp_model_from_params(p, &m, 1, 0);
  if (st)
    return st;
  if (m.drive == GP_DRIVE_ACTIVE) {
    (void)gp_par(p, GP_P_KAPPA);
    (void)gp_par(p, GP_P_D);
    (void)gp_par(p, GP_P_RHO_BC);
  }
  int K = 6;
  if (given && given->nmodes > 0) {
    if (p->given[GP_P_N])
      return gp_error(GP_EINVAL, "spectrum: give the number of modes once: n = K or --modes K, not both");
    if (given->nmodes > QUANTITY_MODES_MAX)
      return gp_error(GP_EINVAL, "spectrum: --modes %d must be an integer from 1 to %d", given->nmodes,
                      QUANTITY_MODES_MAX);
    K = given->nmodes;
  } else if (p->given[GP_P_N]) {
    double n = gp_par(p, GP_P_N);
    if (!(n >= 1 && n <= QUANTITY_MODES_MAX))
      return gp_error(GP_EINVAL, "spectrum: n = %g (the number of modes K) must be an integer from 1 to %d", n,
                      QUANTITY_MODES_MAX);
    K = (int)n;
  }
  gp_spectrum_opts o;
  gp_spectrum_opts_defaults(&o);
  if (given)
    o = *given;
  o.nmodes = K;
  o.nbasis = given && given->nbasis > 0 ? given->nbasis
             : 2 * K + 2 > 64           ? 2 * K + 2
                                        : 64; /* the default path chooses its own size */
  gp_spectrum_result res;
  if ((st = gp_spectrum_compute(&m, &o, &res)))
    return st;
  if (res.n < K)
    return gp_error(GP_ENOCONV, "spectrum: only %d of the %d modes asked for were found; lower n", res.n, K);
  char name[GP_NAME_MAX];
  for (int j = 0; j < K && !st; j++) {
    const gp_spectrum_eig *e = &res.eig[j];
    double err = isfinite(e->err) ? e->err * hypot(e->re, e->im) : NAN;
    snprintf(name, sizeof name, "mu%d_re", j + 1);
    st = gp_result_num_err(r, name, e->re, err);
    snprintf(name, sizeof name, "mu%d_im", j + 1);
    if (!st)
      st = gp_result_num_err(r, name, e->im, e->im != 0 ? err : 0.0);
  }
  if (!st)
    st = res.stable < 0 ? gp_result_null(r, "stable") : gp_result_bool(r, "stable", res.stable);
  if (!st)
    st = gp_result_bool(r, "oscillatory", res.oscillatory);
  if (!st)
    st = gp_result_num(r, "neutral_modes", res.neutral_modes);
  if (!st)
    st = gp_result_num(r, "unresolved", res.unresolved);
  if (!st)
    st = gp_result_word(r, "solver", gp_spectrum_solver_name(res.solver));
  o.nbasis = given && given->nbasis > 0 ? given->nbasis
             : 2 * K + 2 > 64           ? 2 * K + 2
                                        : 64; /* the default path chooses its own size */
  snprintf(r->reason, sizeof r->reason,
           "linearisation about the uniform steady state; the K = %d least-stable eigenvalues, each with an error "
           "bound, certified to tol = %g by the least costly method (tried: %.60s)",
           K, res.tol, res.tried);
  snprintf(r->assumptions, sizeof r->assumptions,
           "linear, about rho = rho0, lambda = lambda*; the translation (and, for kappa = 0 with neumann, the "
           "density dilation) excluded as neutral_modes; sorted by real part, least stable first; errors are bounds "
           "(exact relations: bracket and rounding; Galerkin: twice the drift of the finer value); stable is that of "
           "the whole spectrum; muK_mode is the mode index n (dominant cosine of delta u)");
  return st;
}
