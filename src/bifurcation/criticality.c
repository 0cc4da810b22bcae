/*
 * criticality.c - the first Lyapunov coefficient at a Hopf point that the
 * linear spectrum (`track`) located, on the semi-discrete model.
 *
 * On each of two meshes N1 < N2 the pair nearest (0, omega) is followed by a
 * secant iteration on its real part from the event's parameter value (the
 * continuum and the semi-discrete Hopf points differ by the discretisation
 * error, ~1e-10 at N = 48 for the modes N resolves), then l1 by Kuznetsov's
 * formula at that point (gp_bif_lyapunov, for that pair even if others are
 * unstable).  The error stated is max(the finite-difference estimate on N2,
 * |l1(N1) - l1(N2)|); the verdict is "undecided" unless |l1| > 10 times it.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bifurcation/bif_impl.h"
#include "growphase/gp_bifurcation.h"
#include "growphase/gp_status.h"

/* re and im of the steady state's eigenvalue with im > 0 nearest (0, omega) at par; others: how many
 * other eigenvalues have re > 0 (a pair counts 2) */
static int pair_at(const gp_bif_ode *ode, double par, double omega, double *re, double *im, int *others, double *wr,
                   double *wi) {
  int st = ode->set_param(ode->ctx, par);
  GP_TRY(st, gp_bif_steady_eigs(ode, wr, wi));
  if (st)
    return st;
  int best = -1, n = ode->n;
  for (int i = 0; i < n; i++)
    if (wi[i] > 0 && (best < 0 || fabs(wr[i]) + fabs(wi[i] - omega) < fabs(wr[best]) + fabs(wi[best] - omega)))
      best = i;
  if (best < 0)
    return gp_error(GP_EDOM, "criticality: no complex pair in the semi-discrete spectrum at %g", par);
  *re = wr[best];
  *im = wi[best];
  if (others) {
    int k = 0;
    for (int i = 0; i < n; i++)
      if (wr[i] > 0 && !(fabs(wr[i] - wr[best]) == 0 && fabs(fabs(wi[i]) - wi[best]) == 0))
        k++;
    *others = k;
  }
  return GP_OK;
}

static int on_mesh(const gp_params *p, int id, double value, double omega, int N, gp_bif_criticality *c, double *l1,
                   double *l1err) {
  gp_bif_tissue *t = NULL;
  int st = gp_bif_tissue_alloc(p, N, id, &t);
  if (st)
    return st;
  gp_bif_ode ode;
  gp_bif_tissue_ode(t, &ode);
  int n = ode.n;
  double *wr = malloc((size_t)n * sizeof *wr), *wi = malloc((size_t)n * sizeof *wi);
  if (!wr || !wi)
    st = gp_error(GP_ENOMEM, "criticality: no memory");
  /* secant on re of the followed pair */
  double x0 = value, x1 = value + 1e-7 * fmax(fabs(value), 1e-3), f0 = 0, f1 = 0, im = omega;
  GP_TRY(st, pair_at(&ode, x0, omega, &f0, &im, NULL, wr, wi));
  GP_TRY(st, pair_at(&ode, x1, im, &f1, &im, NULL, wr, wi));
  int it, ok = 0;
  for (it = 0; !st && it < 30; it++) {
    if (f1 == f0) {
      ok = fabs(f1) <= 1e-12 * fmax(1, im);
      break;
    }
    double x2 = x1 - f1 * (x1 - x0) / (f1 - f0);
    x0 = x1;
    f0 = f1;
    x1 = x2;
    st = pair_at(&ode, x1, im, &f1, &im, NULL, wr, wi);
    if (!st && (fabs(f1) <= 1e-12 * fmax(1, im) || fabs(x1 - x0) <= 1e-14 * fmax(1, fabs(x1)))) {
      ok = 1;
      break;
    }
  }
  if (!st && (!ok || !(fabs(x1 - value) <= 1e-3 * fmax(1, fabs(value)))))
    st = gp_error(GP_ENOCONV,
                  "criticality: the pair near omega = %g did not reach the imaginary axis near %g on the mesh N = %d "
                  "(secant at %g, re = %g)",
                  omega, value, N, x1, f1);
  gp_bif_hopf h;
  memset(&h, 0, sizeof h);
  if (!st) {
    /* d re/d par by a central difference */
    double dp = 1e-6 * (1 + fabs(x1)), ap, am, ia;
    st = pair_at(&ode, x1 + dp, im, &ap, &ia, NULL, wr, wi);
    GP_TRY(st, pair_at(&ode, x1 - dp, im, &am, &ia, NULL, wr, wi));
    GP_TRY(st, pair_at(&ode, x1, im, &f1, &im, &c->others_unstable, wr, wi));
    h.param = x1;
    h.dmu = (ap - am) / (2 * dp);
    h.hopf = 1;
    GP_TRY(st, bif_lyapunov_target(&ode, &h, im));
  }
  if (!st) {
    c->param = x1;
    c->omega = h.omega;
    c->dmu = h.dmu;
    c->mode = gp_bif_tissue_mode_index(t, h.qre, h.qim);
    *l1 = h.l1;
    *l1err = h.l1_err;
  }
  gp_bif_hopf_clear(&h);
  free(wr);
  free(wi);
  gp_bif_tissue_free(t);
  return st;
}

const char *gp_bif_verdict_word(int verdict) {
  return verdict < 0 ? "supercritical" : verdict > 0 ? "subcritical" : "undecided";
}

int gp_bif_hopf_criticality(const gp_params *p, int id, double value, double omega, int mode_hint,
                            gp_bif_criticality *c) {
  memset(c, 0, sizeof *c);
  c->l1 = c->l1_err = NAN;
  if (!p || id < 0 || id >= GP_NPARAMS)
    return gp_error(GP_EINVAL, "criticality: a parameter id in 0 .. %d is needed", GP_NPARAMS - 1);
  if (!isfinite(value) || !(omega > 0) || !isfinite(omega))
    return gp_error(GP_EINVAL, "criticality: the Hopf point needs a finite parameter value and omega > 0 (got %g, %g)",
                    value, omega);
  int N1 = 48;
  if (mode_hint > 0)
    N1 = (int)fmax(N1, 4 * mode_hint + 8);
  if (N1 + 16 > GP_BIF_NMAX)
    return gp_error(GP_EDOM, "criticality: mode %d needs a mesh beyond N = %d", mode_hint, GP_BIF_NMAX);
  int N2 = N1 + 16;
  double la = NAN, ea = NAN, lb = NAN, eb = NAN;
  gp_bif_criticality tmp;
  memset(&tmp, 0, sizeof tmp);
  int st = on_mesh(p, id, value, omega, N1, &tmp, &la, &ea);
  GP_TRY(st, on_mesh(p, id, value, omega, N2, c, &lb, &eb));
  if (st)
    return st;
  c->N1 = N1;
  c->N2 = N2;
  c->l1 = lb;
  c->l1_mesh_diff = fabs(lb - la);
  c->l1_err = fmax(eb, c->l1_mesh_diff);
  c->verdict = fabs(c->l1) > 10 * c->l1_err ? (c->l1 < 0 ? -1 : 1) : 0;
  if (tmp.mode != c->mode)
    c->verdict = 0; /* the meshes disagree on the mode: not resolved */
  return GP_OK;
}
