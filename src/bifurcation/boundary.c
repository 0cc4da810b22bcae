/*
 * boundary.c - the stability boundary of the uniform state as a curve:
 * for each value of NAME on a grid, the value of NAME2 at which the spectral
 * abscissa of the semi-discrete model's Jacobian crosses zero, with the mode,
 * the frequency and the first Lyapunov coefficient there; codimension-2
 * points between grid points located by bisection in NAME.
 *
 * The first point scans NAME2 from FROM (where the state must be stable)
 * towards TO and takes the first sign change; each later point brackets the
 * root around the secant prediction from the previous two (widening the
 * bracket until the sign changes).  The spectral abscissa is the largest real
 * part over all modes, so its root moves continuously across a switch of the
 * critical mode (the boundary has a kink there, a double-Hopf point).  A
 * stability window that opens between FROM and the continued root away from
 * the prediction would be missed; the scan of the first point is the only
 * global search.
 *
 * l1 is reported from gp_bif_hopf_criticality at each grid point (meshes N1 = max(48, 4n + 8) and
 * N1 + 16 for mode n, the mesh difference in the error): on the boundary's own mesh it is not
 * converged for the higher modes (n >= 9 at N = 64).  The generalized-Hopf search bisects the sign
 * of l1 on mesh N (l1_N), as every intermediate point has only that.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bifurcation/bif_impl.h"
#include "growphase/gp_bifurcation.h"
#include "growphase/gp_status.h"

typedef struct bpt_ctx {
  const gp_params *p;
  int N, vid, aid;
  double xtol;
} bpt_ctx;

/* one boundary point at NAME = v: root of the abscissa in NAME2 within [a, b] (a sign change
 * required), then omega, mode and l1 */
static int solve_in(const bpt_ctx *c, gp_bif_tissue *t, gp_bif_ode *ode, double a, double b, int with_l1,
                    gp_bif_boundary_point *pt) {
  gp_bif_hopf h;
  memset(&h, 0, sizeof h);
  (void)with_l1; /* gp_bif_hopf_locate always computes l1 at a Hopf point */
  int st = gp_bif_hopf_locate(ode, a, b, c->xtol, &h);
  if (st)
    return st;
  pt->along = h.param;
  pt->bracket = h.bracket;
  pt->omega = h.omega;
  pt->hopf = h.hopf;
  pt->l1 = h.hopf ? h.l1 : NAN;
  pt->l1_err = h.hopf ? h.l1_err : NAN;
  pt->l1_N = pt->l1;
  pt->l1_mesh_diff = NAN;
  pt->mode = h.hopf ? gp_bif_tissue_mode_index(t, h.qre, h.qim) : 0;
  gp_bif_hopf_clear(&h);
  return GP_OK;
}

static int with_tissue(const bpt_ctx *c, double v, gp_bif_tissue **t, gp_bif_ode *ode) {
  gp_params q = *c->p;
  int st = gp_params_set_value(&q, c->vid, v);
  GP_TRY(st, gp_bif_tissue_alloc(&q, c->N, c->aid, t));
  if (!st)
    gp_bif_tissue_ode(*t, ode);
  return st;
}

/* the first point: scan [from, to] in nscan steps for the first stable -> unstable change */
static int first_point(const bpt_ctx *c, double v, double from, double to, gp_bif_boundary_point *pt) {
  gp_bif_tissue *t = NULL;
  gp_bif_ode ode;
  int st = with_tissue(c, v, &t, &ode);
  if (st)
    return st;
  const int nscan = 80;
  int geo = from > 0 && to > 0;
  double prev = from, aprev;
  st = bif_abscissa(&ode, from, &aprev, NULL);
  if (!st && !(aprev < 0))
    st = gp_error(GP_EDOM, "boundary: the steady state is not stable at the start of the range (abscissa %g at %g)",
                  aprev, from);
  int found = 0;
  for (int k = 1; !st && k <= nscan; k++) {
    double x = geo ? from * pow(to / from, (double)k / nscan) : from + (to - from) * k / nscan, ax;
    st = bif_abscissa(&ode, x, &ax, NULL);
    if (!st && ax >= 0) {
      st = solve_in(c, t, &ode, prev, x, 1, pt);
      found = 1;
      break;
    }
    prev = x;
    aprev = ax;
  }
  if (!st && !found)
    st = gp_error(GP_ENOCONV, "boundary: the steady state stays stable over the whole range [%g, %g]", from, to);
  pt->value = v;
  gp_bif_tissue_free(t);
  return st;
}

/* a later point: bracket around the prediction, widening */
static int next_point(const bpt_ctx *c, double v, double pred, double scale, double lo, double hi,
                      gp_bif_boundary_point *pt) {
  gp_bif_tissue *t = NULL;
  gp_bif_ode ode;
  int st = with_tissue(c, v, &t, &ode);
  if (st)
    return st;
  double d = fmax(scale, 1e-6 * fmax(1, fabs(pred)));
  int found = 0;
  for (int k = 0; !st && k < 30; k++, d *= 2) {
    double a = fmax(lo, pred - d), b = fmin(hi, pred + d), fa, fb;
    st = bif_abscissa(&ode, a, &fa, NULL);
    GP_TRY(st, bif_abscissa(&ode, b, &fb, NULL));
    if (!st && fa * fb <= 0) {
      st = solve_in(c, t, &ode, a, b, 1, pt);
      found = 1;
      break;
    }
    if (a <= lo && b >= hi)
      break;
  }
  if (!st && !found)
    st = gp_error(GP_ENOCONV, "boundary: lost the boundary at %g (no sign change near %g)", v, pred);
  pt->value = v;
  gp_bif_tissue_free(t);
  return st;
}

static void add_event(gp_bif_boundary_result *r, const char *type, double v, double along, int ma, int mb,
                      double width) {
  if (r->nevents >= GP_BIF_EVENTS_MAX)
    return;
  gp_bif_boundary_event *e = &r->ev[r->nevents++];
  snprintf(e->type, sizeof e->type, "%s", type);
  e->value = v;
  e->along = along;
  e->mode_a = ma;
  e->mode_b = mb;
  e->bracket = width;
}

/* l1 of a located Hopf point from the criticality meshes; if that fails, the mesh-N value is kept with
 * an error no smaller than |l1| (so the verdict reads "undecided") */
static void crit_point(const bpt_ctx *c, gp_bif_boundary_point *pt) {
  pt->l1_N = pt->l1;
  pt->l1_mesh_diff = NAN;
  pt->N1 = pt->N2 = 0;
  if (!pt->hopf)
    return;
  gp_params q = *c->p;
  gp_bif_criticality cr;
  int st = gp_params_set_value(&q, c->vid, pt->value);
  GP_TRY(st, gp_bif_hopf_criticality(&q, c->aid, pt->along, pt->omega, pt->mode, &cr));
  if (!st && cr.mode == pt->mode) {
    pt->l1 = cr.l1;
    pt->l1_err = cr.l1_err;
    pt->l1_mesh_diff = cr.l1_mesh_diff;
    pt->N1 = cr.N1;
    pt->N2 = cr.N2;
  } else {
    pt->l1_err = fmax(pt->l1_err, fabs(pt->l1));
  }
}

/* bisection in NAME between two boundary points whose `key` differs */
typedef int (*keyfn)(const gp_bif_boundary_point *p);
static int key_mode(const gp_bif_boundary_point *p) { return p->mode; }
static int key_hopf(const gp_bif_boundary_point *p) { return p->hopf; }
static int key_l1(const gp_bif_boundary_point *p) { return p->hopf ? (p->l1_N < 0 ? -1 : 1) : 0; }

static int bisect(const bpt_ctx *c, const gp_bif_boundary_point *A, const gp_bif_boundary_point *B, keyfn key,
                  double lo, double hi, double vtol, gp_bif_boundary_point *left, gp_bif_boundary_point *right) {
  *left = *A;
  *right = *B;
  int st = GP_OK;
  while (!st && fabs(right->value - left->value) > vtol) {
    double vm = 0.5 * (left->value + right->value);
    double pred = left->along + (right->along - left->along) * (vm - left->value) / (right->value - left->value);
    gp_bif_boundary_point m;
    memset(&m, 0, sizeof m);
    st = next_point(c, vm, pred, fabs(right->along - left->along) + 1e-9, lo, hi, &m);
    if (st)
      break;
    if (key(&m) == key(left))
      *left = m;
    else
      *right = m;
  }
  return st;
}

int gp_bif_boundary(const gp_params *p, int N, int vid, const double *values, int count, int aid, double from,
                    double to, double xtol, gp_bif_boundary_result *r) {
  memset(r, 0, sizeof *r);
  if (vid < 0 || aid < 0 || vid == aid)
    return gp_error(GP_EINVAL, "boundary: --vary and --along must name two different parameters");
  if (count < 1 || !values)
    return gp_error(GP_EINVAL, "boundary: at least one value of the varied parameter is needed");
  if (!(from != to) || !isfinite(from) || !isfinite(to))
    return gp_error(GP_EINVAL, "boundary: the range of the second parameter must have FROM != TO, both finite");
  r->points = calloc((size_t)count, sizeof *r->points);
  if (!r->points)
    return gp_error(GP_ENOMEM, "boundary: no memory for %d points", count);
  bpt_ctx c = {p, N, vid, aid, xtol};
  double lo = fmin(from, to), hi = fmax(from, to);
  int st = first_point(&c, values[0], from, to, &r->points[0]);
  if (!st)
    r->n = 1;
  for (int i = 1; !st && i < count; i++) {
    const gp_bif_boundary_point *q1 = &r->points[i - 1];
    double pred = q1->along, scale = 1e-3 * fmax(1e-3, fabs(q1->along));
    if (i >= 2) {
      const gp_bif_boundary_point *q2 = &r->points[i - 2];
      double s = (values[i] - q1->value) / (q1->value - q2->value);
      pred = q1->along + s * (q1->along - q2->along);
      scale = fmax(scale, 0.5 * fabs(q1->along - q2->along));
    }
    st = next_point(&c, values[i], pred, scale, lo, hi, &r->points[i]);
    if (!st)
      r->n = i + 1;
  }
  /* l1 at each Hopf point on meshes that grow with the mode (gp_bif_hopf_criticality: N1 = max(48,
   * 4 n + 8) and N1 + 16, the mesh difference in l1_err); the search above keeps mesh N */
  for (int i = 0; !st && i < r->n; i++)
    crit_point(&c, &r->points[i]);
  /* codimension-2 points between neighbours */
  for (int i = 1; !st && i < r->n; i++) {
    const gp_bif_boundary_point *A = &r->points[i - 1], *B = &r->points[i];
    double vtol = 1e-9 * fmax(1, fabs(A->value));
    gp_bif_boundary_point L, R;
    if (A->hopf != B->hopf) {
      st = bisect(&c, A, B, key_hopf, lo, hi, vtol, &L, &R);
      if (!st)
        add_event(r, "hopf_meets_real", 0.5 * (L.value + R.value), 0.5 * (L.along + R.along), L.mode, R.mode,
                  fabs(R.value - L.value));
    } else if (A->hopf && A->mode != B->mode) {
      /* every switch between A and B, left to right: bisect keeps the left end's mode */
      gp_bif_boundary_point cur = *A;
      for (int guard = 0; !st && cur.mode != B->mode && guard < 32; guard++) {
        st = bisect(&c, &cur, B, key_mode, lo, hi, vtol, &L, &R);
        if (!st)
          add_event(r, "double_hopf", 0.5 * (L.value + R.value), 0.5 * (L.along + R.along), L.mode, R.mode,
                    fabs(R.value - L.value));
        cur = R;
      }
    }
    if (!st && A->hopf && B->hopf && A->mode == B->mode && key_l1(A) != key_l1(B)) {
      st = bisect(&c, A, B, key_l1, lo, hi, vtol, &L, &R);
      if (!st)
        add_event(r, "generalized_hopf", 0.5 * (L.value + R.value), 0.5 * (L.along + R.along), L.mode, R.mode,
                  fabs(R.value - L.value));
    }
  }
  if (st && r->n == 0) {
    gp_bif_boundary_free(r);
  }
  return st;
}

void gp_bif_boundary_free(gp_bif_boundary_result *r) {
  free(r->points);
  r->points = NULL;
  r->n = 0;
}

int gp_bif_boundary_defaults(gp_params *p, int aid, gp_bif_boundary_defaults_t *d) {
  memset(d, 0, sizeof *d);
  d->mesh = 48;
  d->xtol = 1e-12;
  d->from = d->to = NAN;
  if (aid == -1)
    return GP_OK;
  if (aid < 0 || aid >= GP_NPARAMS || !p)
    return gp_error(GP_EINVAL, "boundary: unknown parameter id %d for NAME2 (or no parameters)", aid);
  const char *name = gp_param_info_of(aid)->name;
  if (!strcmp(name, "kappa")) {
    d->from = 10;
    d->to = 1e-3;
    return GP_OK;
  }
  double v = gp_par(p, aid);
  if (!(v > 0))
    return gp_error(GP_EINVAL,
                    "boundary: give the range of %s (%s=FROM:TO): its value %g is not positive, so there is no "
                    "default range 100x .. 1/100x of it",
                    name, name, v);
  d->from = 100 * v;
  d->to = v / 100;
  return GP_OK;
}

const char *gp_bif_boundary_event_what(const char *type) {
  if (!strcmp(type, "double_hopf"))
    return "double Hopf: two complex pairs on the imaginary axis at once (the critical mode changes)";
  if (!strcmp(type, "hopf_meets_real"))
    return "a Hopf crossing meets a real crossing (the critical eigenvalue becomes real)";
  return "generalized Hopf (Bautin): the first Lyapunov coefficient changes sign";
}

const char *gp_bif_boundary_point_word(const gp_bif_boundary_point *q) {
  return q->hopf ? gp_bif_criticality_word(q->l1, q->l1_err) : "real crossing (no Hopf point)";
}
