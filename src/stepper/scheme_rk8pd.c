/*
 * scheme_rk8pd.c - the accurate scheme's explicit integrator: the method of
 * lines on y = [x, c] with GSL's Dormand-Prince 8(5,3) (gsl_odeiv2_step_rk8pd;
 * Hairer, Norsett & Wanner, "Solving ODEs I", II.5 and II.10).
 */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <string.h>

#include "core/gsl_init.h"
#include "growphase/gp_status.h"
#include "stepper/stepper_impl.h"

static void ode_free(gp_stepper *s) {
  if (s->ge) {
    s->rejected += (long)s->ge->failed_steps;
    gsl_odeiv2_evolve_free(s->ge);
  }
  if (s->gc)
    gsl_odeiv2_control_free(s->gc);
  if (s->gs)
    gsl_odeiv2_step_free(s->gs);
  s->ge = NULL;
  s->gc = NULL;
  s->gs = NULL;
}

static int ode_rhs(double t, const double y[], double dydt[], void *params) {
  (void)t;
  gp_stepper *s = params;
  int n = s->n;
  const double *x = y, *c = y + n;
  int f = gp_stp_solve_velocity(s, x, c, dydt);
  if (f)
    return f == 2 ? GSL_EBADFUNC : GSL_FAILURE; /* GSL_FAILURE: retry with a smaller step */
  if (s->active)
    gp_stp_density_rate(s, x, c, dydt, dydt + n, 1);
  return GSL_SUCCESS;
}

static int ode_setup(gp_stepper *s) {
  ode_free(s);
  gp_gsl_init(); /* GSL's default handler aborts: off, once (core/gsl_init.c); we read its statuses */
  int n = s->n;
  s->ydim = (size_t)(s->active ? 2 * n : n);
  memcpy(s->y, s->x, (size_t)n * sizeof(double));
  if (s->active)
    memcpy(s->y + n, s->c, (size_t)n * sizeof(double));
  s->sys.function = ode_rhs;
  s->sys.jacobian = NULL;
  s->sys.dimension = s->ydim;
  s->sys.params = s;
  s->gs = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, s->ydim);
  /* Per-step error per component below 1e-3 tol: L = x_r - x_l accumulates it
   * over the run (checked against tol by the mesh-refinement loop). */
  s->gc = gsl_odeiv2_control_standard_new(gp_stp_atol(s), 0.0, 1.0, 0.0);
  s->ge = gsl_odeiv2_evolve_alloc(s->ydim);
  if (!s->gs || !s->gc || !s->ge) {
    ode_free(s);
    return gp_error(GP_ENOMEM, "no memory for the ODE integrator (%zu unknowns)", s->ydim);
  }
  gsl_odeiv2_step_set_driver(s->gs, NULL);
  if (!(s->h > 0))
    s->h = 1e-3 * gp_stp_min_tau(&s->m);
  return GP_OK;
}

static void ode_unpack(gp_stepper *s) {
  int n = s->n;
  memcpy(s->x, s->y, (size_t)n * sizeof(double));
  if (s->active)
    memcpy(s->c, s->y + n, (size_t)n * sizeof(double));
}

/* rk8pd steps until s->t >= tgt, none beyond t_stop (tgt itself when `dense`
 * is 0); with `dense`, each step's two ends are recorded for the Hermite
 * rows of gp_stepper_advance_dense (the velocity at each step's end: one solve more per step,
 * 1/13 of the step's). */
static int accurate_advance_to(gp_stepper *s, double tgt, double t_stop, int dense) {
  if (!s->ge) {
    int st = ode_setup(s);
    if (st)
      return st;
  }
  while (s->t < tgt) {
    double t = s->t;
    if (dense) {
      if (!s->vvalid) {
        int f = gp_stp_solve_velocity(s, s->x, s->c, s->v);
        if (f)
          return gp_error(GP_EUNSTABLE, "the state at t = %.9g has no velocity: %s", s->t, gp_stp_fault_text(f));
        s->vvalid = 1;
      }
      s->hm_t0 = s->t;
      gp_stp_marks_of(s, s->x, s->hm_x0);
      gp_stp_marks_of(s, s->v, s->hm_v0);
    }
    double dmax0 = gp_stp_max_element(s->n, s->x);
    int st = gsl_odeiv2_evolve_apply(s->ge, s->gc, s->gs, &s->sys, &t, t_stop, &s->h, s->y);
    if (st != GSL_SUCCESS || !(s->h > 1e-14 * (1.0 + fabs(t)))) {
      return gp_error(GP_EUNSTABLE,
                      "the accurate scheme failed at t = %.9g (last good time): %s; step size %.3g; the state is "
                      "the last good one",
                      s->t, s->fault ? gp_stp_fault_text(s->fault) : "the integrator could not take a step", s->h);
    }
    const double dmax1 = gp_stp_max_element(s->n, s->y);
    double shorten = gp_stp_remesh_shorten(s->o.dx, GP_REMESH_LOCATE, dmax0, dmax1);
    if (shorten < 1.0) { /* overshot the remeshing size: retake the step shorter from the last state */
      s->h = (t - s->t) * shorten;
      memcpy(s->y, s->x, (size_t)s->n * sizeof(double));
      if (s->active)
        memcpy(s->y + s->n, s->c, (size_t)s->n * sizeof(double));
      gsl_odeiv2_evolve_reset(s->ge);
      gsl_odeiv2_step_reset(s->gs);
      s->retaken++;
      continue;
    }
    s->h = gp_stp_remesh_cap(s->h, t - s->t, s->o.dx, GP_REMESH_LOCATE, dmax0, dmax1);
    s->t = t;
    s->steps++;
    ode_unpack(s);
    int f = gp_stp_check_state(s, s->x, s->c);
    if (f)
      return gp_error(GP_EUNSTABLE, "the accurate scheme's state became invalid at t = %.9g: %s", s->t,
                      gp_stp_fault_text(f));
    s->vvalid = 0;
    if (dense) {
      f = gp_stp_solve_velocity(s, s->x, s->c, s->v);
      if (f)
        return gp_error(GP_EUNSTABLE, "the accurate scheme's state at t = %.9g has no velocity: %s", s->t,
                        gp_stp_fault_text(f));
      s->vvalid = 1;
      s->hm_t1 = s->t;
      gp_stp_marks_of(s, s->x, s->hm_x1);
      gp_stp_marks_of(s, s->v, s->hm_v1);
      s->hm_valid = 1;
    }
    if (gp_stp_needs_remesh(s)) {
      if ((st = gp_stp_remesh(s)))
        return st;
      if ((st = ode_setup(s)))
        return st;
    }
  }
  return GP_OK;
}

static long rk8pd_pending_rejected(const gp_stepper *s) { return s->ge ? (long)s->ge->failed_steps : 0; }

const gp_stepper_type gp_stepper_type_rk8pd = {
    .name = "rk8pd",
    .dense_output = 1,
    .init = NULL,
    .advance = accurate_advance_to,
    .pending_rejected = rk8pd_pending_rejected,
    .free = ode_free,
};
