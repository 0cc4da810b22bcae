/*
 * driver.c - the orbit command as one library call (gp_bif_orbit_solve): the
 * Hopf point, the first guess, the start run, Newton shooting, the mesh check
 * and the pseudo-arclength branch, in the order `growphase orbit` has always
 * done them, so that the CLI (src/cli/cmd_orbit.c, and `run`'s orbit) and the
 * Python package (gp.orbit) only render the report.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "growphase/gp_bifurcation.h"
#include "growphase/gp_status.h"

static double drv_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void gp_bif_orbit_opts_init(gp_bif_orbit_opts *o) {
  memset(o, 0, sizeof *o);
  o->mesh = 32;
  o->start = GP_BIF_START_DEFAULT;
  o->hopf_param = -1;
  o->t_skip = 3000;
  o->tol = 1e-10;
  o->check_mesh = 0;
  o->integrator = GP_BIF_AUTO;
  o->vary = -1;
}

const char *gp_bif_orbit_method(int method) {
  if (method == GP_BIF_AUTO)
    method = gp_bif_integrator_default();
  return method == GP_BIF_BDF ? "Chebyshev collocation in X (N intervals), Newton shooting on CVODE BDF with the exact "
                                "Jacobian, monodromy by the variational equations"
                              : "Chebyshev collocation in X (N intervals), Newton shooting on rk8pd, monodromy by the "
                                "variational equations";
}

const char *gp_bif_criticality_word(double l1, double l1_err) {
  return fabs(l1) <= 10 * l1_err ? "undecided" : (l1 < 0 ? "supercritical" : "subcritical");
}

const char *gp_bif_stable_word(int s) {
  return s < 0 ? "cannot tell (a multiplier within 1e-6 of the unit circle)" : (s ? "yes" : "no");
}

const char *gp_bif_branch_event_what(const char *type) {
  if (!strcmp(type, "fold"))
    return "fold of cycles: d(parameter)/ds changes sign (located by regula falsi)";
  if (!strcmp(type, "period_doubling"))
    return "period doubling (flip): a real Floquet multiplier crosses -1 (located by regula falsi on |m| - 1)";
  if (!strcmp(type, "torus"))
    return "Neimark-Sacker (torus): a complex pair of Floquet multipliers crosses the unit circle at angle +-angle "
           "(located by regula falsi on |m| - 1)";
  if (!strcmp(type, "stability_change"))
    return "a Floquet multiplier crosses the unit circle between these points (not located; not a fold)";
  return "the continuation stopped";
}

/* the same orbit on a second mesh, shot from the first one interpolated */
static int drv_check_mesh(const gp_params *p, int N2, int hid, const gp_bif_tissue *t, int method, double tol,
                          gp_bif_orbit_report *r) {
  gp_bif_tissue *t2 = NULL;
  int st = gp_bif_tissue_alloc(p, N2, hid, &t2);
  gp_bif_ode ode2;
  if (!st)
    gp_bif_tissue_ode(t2, &ode2);
  double *y2 = !st ? malloc((size_t)ode2.n * sizeof *y2) : NULL;
  if (!st && !y2)
    st = gp_error(GP_ENOMEM, "orbit: no memory");
  GP_TRY(st, gp_bif_tissue_interpolate(t, r->orbit.y0, t2, y2));
  GP_TRY(st, gp_bif_orbit_shoot_with(method, &ode2, y2, r->orbit.period, tol, &r->check));
  if (!st)
    r->check_mesh = N2;
  free(y2);
  gp_bif_tissue_free(t2);
  return st;
}

int gp_bif_orbit_solve(const gp_params *p, const gp_bif_orbit_opts *o, gp_bif_orbit_report *r) {
  memset(r, 0, sizeof *r);
  r->run_period = r->run_amplitude = r->t_skip = r->settle_time = NAN;
  r->param_id = -1;
  if (!p || !o)
    return gp_error(GP_EINVAL, "orbit: no parameters or options given");
  int method = o->integrator == GP_BIF_AUTO ? gp_bif_integrator_default() : o->integrator;
  if (method != GP_BIF_BDF && method != GP_BIF_RK8PD)
    return gp_error(GP_EINVAL, "orbit: integrator %d unknown (allowed: GP_BIF_AUTO, GP_BIF_BDF, GP_BIF_RK8PD)",
                    o->integrator);
  int vid = o->vary, hid = o->hopf_param;
  if (hid == -1)
    hid = gp_param_lookup("kappa");
  if (vid >= 0)
    hid = vid;
  int start_hopf = o->start == GP_BIF_START_DEFAULT ? vid >= 0 : o->start == GP_BIF_START_HOPF;
  if (hid < 0 && (vid >= 0 || start_hopf))
    return gp_error(GP_EINVAL, "orbit: a Hopf start needs a parameter (hopf_param)");
  if (hid < 0)
    hid = -1;
  r->inputs = *p;
  r->mesh = o->mesh;
  r->method = method;
  r->param_id = hid;
  r->start_hopf = start_hopf;
  double t0 = drv_now();
  gp_bif_tissue *t = NULL;
  int st = gp_bif_tissue_alloc(p, o->mesh, hid, &t);
  if (st)
    return st;
  r->admitted = 1;
  gp_bif_ode ode;
  gp_bif_tissue_ode(t, &ode);
  r->n = ode.n;
  const char *hname = hid >= 0 ? gp_param_info_of(hid)->name : "";
  double hval = hid >= 0 ? gp_par(&r->inputs, hid) : NAN; /* marks it used: an input of the result */
  gp_bif_hopf *h = &r->hopf;
  /* the Hopf point: along the varied parameter in [from, to], else near the given value */
  if (vid >= 0)
    st = gp_bif_hopf_locate(&ode, o->vary_from, o->vary_to, 1e-12 * fmax(1, fabs(hval)), h);
  else if (start_hopf)
    st = gp_bif_hopf_near(&ode, hval, 1.1, 40, 1e-12 * fmax(1, fabs(hval)), h);
  if ((vid >= 0 || start_hopf) && !st && !h->hopf)
    st = gp_error(GP_EDOM,
                  "orbit: the steady state loses stability at %s = %.10g through a real eigenvalue: no Hopf "
                  "point, no orbit born there",
                  hname, h->param);
  r->have_hopf = !st && (vid >= 0 || start_hopf);
  if (r->have_hopf)
    r->hopf_mode = gp_bif_tissue_mode_index(t, h->qre, h->qim);
  if (!st && vid < 0) {
    int n = ode.n;
    if (hid >= 0)
      st = ode.set_param(ode.ctx, hval);
    if (!st && start_hopf) {
      double *y = malloc((size_t)n * sizeof *y), T = 0;
      if (!y)
        st = gp_error(GP_ENOMEM, "orbit: no memory");
      GP_TRY(st, gp_bif_orbit_guess_hopf(&ode, h, hval, y, &T));
      GP_TRY(st, gp_bif_orbit_shoot_with(method, &ode, y, T, o->tol, &r->orbit));
      free(y);
    } else if (!st) {
      st = gp_bif_orbit_from_run_with(method, &ode, o->t_skip, o->tol, &r->orbit, &r->run_period, &r->run_amplitude);
      r->t_skip = o->t_skip;
    }
    if (!st) {
      r->have_orbit = 1;
      int N = gp_bif_tissue_N(t);
      r->X = malloc((size_t)(N + 1) * sizeof *r->X);
      if (!r->X)
        st = gp_error(GP_ENOMEM, "orbit: no memory");
      else
        memcpy(r->X, gp_bif_tissue_nodes(t), (size_t)(N + 1) * sizeof *r->X);
      const gp_bif_orbit *ob = &r->orbit;
      if (ob->max_nontrivial > 0 && ob->max_nontrivial < 1)
        r->settle_time = ob->period * log(1e-8) / log(ob->max_nontrivial);
      if (!start_hopf)
        r->run_agrees = fabs(r->run_period - ob->period) <= 1e-3 * ob->period;
    }
    if (!st && o->check_mesh > 0)
      st = drv_check_mesh(p, o->check_mesh, hid, t, method, o->tol, r);
  } else if (!st) {
    /* the branch from the Hopf point by pseudo-arclength continuation over [from, to] */
    st = gp_bif_orbit_continue(method, &ode, h, o->vary_from, o->vary_to, o->vary_count, o->tol, &r->branch);
    if (!st)
      r->have_branch = 1;
  }
  r->seconds = drv_now() - t0;
  gp_bif_tissue_free(t);
  return st;
}

void gp_bif_orbit_report_free(gp_bif_orbit_report *r) {
  if (!r)
    return;
  gp_bif_hopf_clear(&r->hopf);
  gp_bif_orbit_clear(&r->orbit);
  gp_bif_orbit_clear(&r->check);
  gp_bif_branch_free(&r->branch);
  free(r->X);
  r->X = NULL;
  r->have_branch = r->have_orbit = r->have_hopf = 0;
}
