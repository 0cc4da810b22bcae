/*
 * refsys.c - reference ODEs with known Hopf points and Lyapunov coefficients,
 * written against the same gp_bif_ode interface as the tissue so that the
 * tests run the tissue's code path (analytic Jacobians).
 */
#include "growphase/gp_bifurcation.h"
#include "growphase/gp_status.h"

static int nf_rhs(void *ctx, const double *y, double *f, int m, const double *V, double *JV) {
  const gp_bif_normal_form *s = ctx;
  double x = y[0], z = y[1], r2 = x * x + z * z;
  if (f) {
    f[0] = s->mu * x - s->w * z + (s->a * x - s->b * z) * r2;
    f[1] = s->w * x + s->mu * z + (s->b * x + s->a * z) * r2;
  }
  /* d/dx, d/dz of each component */
  double j00 = s->mu + s->a * r2 + (s->a * x - s->b * z) * 2 * x;
  double j01 = -s->w - s->b * r2 + (s->a * x - s->b * z) * 2 * z;
  double j10 = s->w + s->b * r2 + (s->b * x + s->a * z) * 2 * x;
  double j11 = s->mu + s->a * r2 + (s->b * x + s->a * z) * 2 * z;
  for (int k = 0; k < m; k++) {
    const double *v = V + 2 * k;
    JV[2 * k] = j00 * v[0] + j01 * v[1];
    JV[2 * k + 1] = j10 * v[0] + j11 * v[1];
  }
  return GP_OK;
}
static int nf_set(void *ctx, double v) {
  ((gp_bif_normal_form *)ctx)->mu = v;
  return GP_OK;
}
static int nf_steady(void *ctx, double *y) {
  (void)ctx;
  y[0] = y[1] = 0;
  return GP_OK;
}
static double nf_obs(void *ctx, const double *y, double *g) {
  (void)ctx;
  if (g) {
    g[0] = 1;
    g[1] = 0;
  }
  return y[0];
}
void gp_bif_normal_form_ode(gp_bif_normal_form *s, gp_bif_ode *ode) {
  ode->n = 2;
  ode->ctx = s;
  ode->rhs = nf_rhs;
  ode->set_param = nf_set;
  ode->steady = nf_steady;
  ode->weights = NULL;
  ode->observe = nf_obs;
}

static int br_rhs(void *ctx, const double *y, double *f, int m, const double *V, double *JV) {
  const gp_bif_brusselator *s = ctx;
  double x = y[0], z = y[1];
  if (f) {
    f[0] = s->A - (s->B + 1) * x + x * x * z;
    f[1] = s->B * x - x * x * z;
  }
  double j00 = -(s->B + 1) + 2 * x * z, j01 = x * x, j10 = s->B - 2 * x * z, j11 = -x * x;
  for (int k = 0; k < m; k++) {
    const double *v = V + 2 * k;
    JV[2 * k] = j00 * v[0] + j01 * v[1];
    JV[2 * k + 1] = j10 * v[0] + j11 * v[1];
  }
  return GP_OK;
}
static int br_set(void *ctx, double v) {
  ((gp_bif_brusselator *)ctx)->B = v;
  return GP_OK;
}
static int br_steady(void *ctx, double *y) {
  const gp_bif_brusselator *s = ctx;
  y[0] = s->A;
  y[1] = s->B / s->A;
  return GP_OK;
}
void gp_bif_brusselator_ode(gp_bif_brusselator *s, gp_bif_ode *ode) {
  ode->n = 2;
  ode->ctx = s;
  ode->rhs = br_rhs;
  ode->set_param = br_set;
  ode->steady = br_steady;
  ode->weights = NULL;
  ode->observe = nf_obs;
}
