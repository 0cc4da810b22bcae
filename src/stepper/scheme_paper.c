/*
 * scheme_paper.c - the paper's scheme (Sec. S8): forward Euler for the
 * positions and the turnover, backward Euler for the diffusion (see
 * gp_stepper_dt_limit for why it must be), remeshing once an element exceeds dx.
 */
#include <math.h>

#include "growphase/gp_status.h"
#include "stepper/stepper_impl.h"

/* Exchanges two of the stepper's buffers (the state and its next value). */
static inline void swap_buf(double **a, double **b) {
  double *t = *a;
  *a = *b;
  *b = t;
}

/* Imposed model, fused path: the position update, the new velocity's
 * assembly and forward elimination in one sweep, the back substitution in a
 * second (solve_velocity_fused).  On a fault the state and its velocity are
 * untouched. */
static int paper_step_imposed(gp_stepper *s) {
  if (!s->vvalid) {
    int f = gp_stp_solve_velocity(s, s->x, s->c, s->v);
    if (f)
      return f;
    s->vvalid = 1;
  }
  int f = gp_stp_solve_velocity_fused(s, s->x, s->v, s->o.dt, s->xo, s->w2);
  if (f)
    return f;
  swap_buf(&s->x, &s->xo);
  swap_buf(&s->v, &s->w2);
  s->steps++;
  s->t = s->t0 + (double)(s->steps - s->steps0) * s->o.dt;
  return 0;
}

static int paper_step(gp_stepper *s) {
  if (!s->active && !s->tst.lapack)
    return paper_step_imposed(s);
  int n = s->n;
  double dt = s->o.dt;
  if (!s->vvalid && s->active && !s->tst.lapack) {
    /* (after a remesh) the current velocity first, as below, so that this step too can take the
     * six-pass path; v is then the current state's, whatever the step does */
    int f = gp_stp_solve_velocity(s, s->x, s->c, s->v);
    if (f)
      return f;
    s->vvalid = 1;
  }
  if (s->vvalid && !gp_stp_paper_active_step(s, dt)) {
    /* the whole step in six passes (kernels.c), the same bits as the passes below */
    swap_buf(&s->x, &s->xo);
    swap_buf(&s->c, &s->co);
    swap_buf(&s->v, &s->w2);
    s->steps++;
    s->t = s->t0 + (double)(s->steps - s->steps0) * dt;
    return 0;
  }
  if (!s->vvalid) {
    int f = gp_stp_solve_velocity(s, s->x, s->c, s->v);
    if (f)
      return f;
  }
  /* new state into xo/co, then swap */
  for (int i = 0; i < n; i++)
    s->xo[i] = s->x[i] + dt * s->v[i];
  if (s->active) {
    gp_stp_density_rate(s, s->x, s->c, s->v, s->w2, s->tst.explicit_diffusion);
    for (int i = 0; i < n; i++)
      s->co[i] = s->c[i] + dt * s->w2[i];
  }
  int f = gp_stp_check_state(s, s->xo, s->co);
  if (f)
    return f;
  if (s->active && !s->tst.explicit_diffusion) {
    if ((f = gp_stp_implicit_diffusion(s, s->xo, s->co, dt)))
      return f;
    if ((f = gp_stp_check_state(s, s->xo, s->co)))
      return f;
  }
  swap_buf(&s->x, &s->xo);
  swap_buf(&s->c, &s->co);
  s->steps++;
  s->t = s->t0 + (double)(s->steps - s->steps0) * dt;
  /* the velocity of the new state, for dL/dt and the next step */
  f = gp_stp_solve_velocity(s, s->x, s->c, s->v);
  if (f) {
    /* undo: the new state has no velocity */
    swap_buf(&s->x, &s->xo);
    swap_buf(&s->c, &s->co);
    s->steps--;
    s->t = s->t0 + (double)(s->steps - s->steps0) * dt;
    s->vvalid = 0;
    return f;
  }
  s->vvalid = 1;
  return 0;
}

/* Steps until t >= tgt (to within rounding of a whole number of steps). */
static int paper_advance(gp_stepper *s, double tgt, double t_stop, int dense) {
  (void)t_stop;
  (void)dense;
  double dt = s->o.dt;
  while (s->t < tgt - 1e-9 * dt) {
    int f = paper_step(s);
    if (f)
      return gp_error(GP_EUNSTABLE,
                      "the paper scheme blew up in the step after t = %.9g (the last good time, step %ld): %s. "
                      "dt = %.3g; the forward-Euler limit of the last good state is dt <= %.3g; lower --dt",
                      s->t, s->steps, gp_stp_fault_text(f), dt, gp_stepper_dt_limit(s, NULL));
    /* the fused velocity solve measured the largest element as it went (the imposed step's, and the
     * active step's solve for the new state's velocity): no scan of the mesh; an adaptive mesh's
     * (active) and the LAPACK reference path's test as before */
    const int measured = !s->tst.lapack && (!s->active || s->o.mesh != GP_MESH_ADAPTIVE);
    if (measured ? s->dxmax > s->o.dx : gp_stp_needs_remesh(s)) {
      int st = gp_stp_remesh(s);
      if (st)
        return st;
    }
  }
  return GP_OK;
}

/* dt within the forward-Euler limit of the initial state, unless forced. */
static int paper_init(gp_stepper *s) {
  const char *which;
  double lim = gp_stepper_dt_limit(s, &which);
  if (s->o.dt > lim && !s->o.force)
    return gp_error(GP_EUNSTABLE,
                    "--dt %.6g is beyond the forward-Euler stability limit dt <= %.6g of the initial state, set by %s; "
                    "lower --dt, use --scheme accurate, or pass --force to run anyway",
                    s->o.dt, lim, which);
  return GP_OK;
}

const gp_stepper_type gp_stepper_type_paper = {
    .name = "paper",
    .dense_output = 0,
    .init = paper_init,
    .advance = paper_advance,
    .pending_rejected = NULL,
    .free = NULL,
};
