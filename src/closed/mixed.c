/*
 * mixed.c - the mixed regime of a two-part tissue: the stiffer part stops,
 * but under the drag of the growing part's interface layer (derivation in
 * gp_closed.h).  Not in the paper, which says only that the part with
 * E_a > s "stops growing"; its length is not L_a0/(1 - s/E_a).  Confirmed by
 * the time-stepper (tests/stepper: two-part-mixed stops at 30.31, this
 * formula gives 30.32; the drag-free value is 45).
 */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <math.h>

#include "core/gsl_init.h"
#include "growphase/gp_closed.h"
#include "growphase/gp_status.h"

typedef struct mixed_args {
  double Ea, s, ga, Eg, Zg, La0;
} mixed_args;

static double mixed_f(double L, void *vp) {
  const mixed_args *a = vp;
  return (a->Ea - a->s) * L + a->ga * (a->s - a->Eg) * L * L / (2.0 * (a->Zg + a->ga * L)) - a->Ea * a->La0;
}

int gp_closed_mixed(const gp_part *pl, const gp_part *pr, double s, gp_mixed *o) {
  int stop;
  if (pl->E > s && s > pr->E)
    stop = 0;
  else if (pr->E > s && s > pl->E)
    stop = 1;
  else
    return gp_error(GP_EDOM,
                    "mixed: needs min(E_l, E_r) < s < max(E_l, E_r) (here s = %.17g, E_l = %.17g, E_r = %.17g)", s,
                    pl->E, pr->E);
  const gp_part *a = stop ? pr : pl, *g = stop ? pl : pr;
  mixed_args ma = {a->E, s, a->gamma, g->E, g->Z, a->L0};
  o->stop = stop;
  o->L_naive = a->L0 * a->E / (a->E - s);
  o->w_grow = (s - g->E) / g->Z;
  gsl_function F = {mixed_f, &ma};
  gp_gsl_init(); /* GSL's aborting handler off, once (core/gsl_init.c) */
  gsl_root_fsolver *rs = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (!rs)
    return gp_error(GP_ENOMEM, "mixed: no memory for the root finder");
  double lo = 0.0, hi = o->L_naive;
  int st = gsl_root_fsolver_set(rs, &F, lo, hi), it = 0;
  double root = NAN;
  while (st == GSL_SUCCESS && it++ < 200) {
    st = gsl_root_fsolver_iterate(rs);
    root = gsl_root_fsolver_root(rs);
    lo = gsl_root_fsolver_x_lower(rs);
    hi = gsl_root_fsolver_x_upper(rs);
    if (gsl_root_test_interval(lo, hi, 0.0, 4e-16) == GSL_SUCCESS)
      break;
  }
  gsl_root_fsolver_free(rs);
  if (st != GSL_SUCCESS || !isfinite(root))
    return gp_error(GP_ENOCONV, "mixed: the root finder did not converge (bracket [0, %.6g])", o->L_naive);
  o->L_stop = root;
  double V = (s - g->E) / (g->Z + a->gamma * root);
  o->V = stop ? V : -V; /* pushed away from the growing part: +x when the right part stops */
  return GP_OK;
}
