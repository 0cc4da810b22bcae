/*
 * run.c - whole runs of the material-mesh stepper: output rows every DT_OUT,
 * and for the accurate scheme the control of the spatial error.
 *
 * Accurate scheme: the time error is held below tol by an embedded pair (and
 * measured: the last level is run again at a 10x looser time tolerance, or a tighter one when the sum is above tol, the
 * difference added to the estimate, gp_stepper_run_test):
 * the additive ARK4(3)6L[2]SA with the diffusion implicit (the default,
 * stepper.c) or Dormand-Prince 8(5,3) (gsl_odeiv2_step_rk8pd; Hairer,
 * Norsett & Wanner, "Solving ODEs I", II.5 and II.10).  The P1 space discretisation is second
 * order, so L_h - L = C h^2 + O(h^4) and |L_h - L_{h/2}|/3 estimates the error
 * of L_{h/2} (Richardson; Hairer-Norsett-Wanner II.9) once h is small enough
 * for the h^2 term to dominate, which three levels check (the observed order,
 * see gp_stepper_run).  The run is repeated on meshes halved until the
 * estimate is below tol at every output time (skipping the levels that the
 * observed order predicts cannot meet it, gp_stepper_run_test); the rows of the
 * finest run are returned, with the estimate in L_err.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "growphase/gp_status.h"
#include "growphase/gp_stepper.h"
#include "stepper/stepper_impl.h"

/* The level skip's prediction takes the order to be at least P1's asymptotic 2 (run.c, below). */
#define GP_SKIP_ORDER 2.0

void gp_stepper_traj_init(gp_stepper_traj *tr) {
  memset(tr, 0, sizeof *tr);
  tr->dx_used = tr->dt_used = tr->tol = NAN;
  tr->dt_limit[0] = tr->dt_limit[1] = NAN;
  tr->observed_order = NAN;
  tr->time_err = NAN;
  tr->est_div = NAN;
  tr->dt_limit_by[0] = tr->dt_limit_by[1] = "";
  tr->dt_limit_term[0] = tr->dt_limit_term[1] = GP_DT_VISCOUS;
}

void gp_stepper_traj_free(gp_stepper_traj *tr) {
  free(tr->t);
  free(tr->L);
  free(tr->dLdt);
  free(tr->L_l);
  free(tr->L_r);
  free(tr->L_err);
  gp_stepper_traj_init(tr);
}

static int traj_reserve(gp_stepper_traj *tr, size_t cap) {
  double **a[] = {&tr->t, &tr->L, &tr->dLdt, &tr->L_l, &tr->L_r, &tr->L_err};
  for (size_t k = 0; k < sizeof a / sizeof a[0]; k++) {
    double *p = realloc(*a[k], cap * sizeof(double));
    if (!p)
      return gp_error(GP_ENOMEM, "no memory for %zu output rows", cap);
    *a[k] = p;
  }
  tr->cap = cap;
  return GP_OK;
}

static int traj_push(gp_stepper_traj *tr, const gp_stepper_state *st) {
  if (tr->n == tr->cap) {
    int e = traj_reserve(tr, tr->cap ? 2 * tr->cap : 1024);
    if (e)
      return e;
  }
  size_t i = tr->n++;
  tr->t[i] = st->t;
  tr->L[i] = st->L;
  tr->dLdt[i] = st->dLdt;
  tr->L_l[i] = st->L_l;
  tr->L_r[i] = st->L_r;
  tr->L_err[i] = NAN;
  return GP_OK;
}

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* One run at the options' dx (and dt); rows into tr (emptied first). */
static int run_once(const gp_model *m, const gp_stepper_opts *o, const gp_stepper_test_opts *to, gp_stepper_traj *tr,
                    gp_stepper_snapshot_fn snap, void *ud) {
  long cap;
  int st = gp_stepper_nodes_needed(m, o, &cap);
  if (st)
    return st;
  gp_stepper *s = gp_stepper_alloc((int)cap);
  if (!s)
    return gp_error(GP_ENOMEM, "no memory for a %ld-node stepper workspace", cap);
  tr->n = 0;
  tr->failed = 0;
  tr->message[0] = '\0';
  st = gp_stepper_init_test(s, m, o, to);
  if (st) {
    gp_stepper_free(s);
    return st;
  }
  const gp_stepper_opts *ro = gp_stepper_options(s);
  tr->dt_limit[0] = gp_stepper_dt_limit(s, &tr->dt_limit_by[0]);
  (void)gp_stepper_dt_limit_term(s, &tr->dt_limit_term[0]);
  gp_stepper_state ss;
  st = gp_stepper_get(s, &ss);
  if (!st)
    st = traj_push(tr, &ss);
  if (!st && snap && snap(s, 0.0, ud))
    st = gp_error(GP_EINTR, "stopped by the snapshot writer at t = 0");
  long nout = (long)ceil(ro->t_end / ro->every - 1e-9);
  /* ark4 without field snapshots: steps chosen by the error control alone,
   * the rows interpolated (cubic Hermite) instead of every output time ending
   * a step (which made >= t_end/every steps per level).  Not for rk8pd: the
   * cubic's error goes as h^4, and rk8pd's steps grow as tol^(1/8), so the
   * rows would be off by ~sqrt(tol) (3.6e-5 at tol 1e-6 on imposed-determinate);
   * ark4's steps grow as tol^(1/4), which keeps the cubic at the level of tol. */
  const int dense =
      !snap && ro->scheme == GP_SCHEME_ACCURATE && ro->integrator == GP_INTEGRATOR_ARK4 && !(to && to->h_fixed > 0);
  for (long k = 1; k <= nout && !st; k++) {
    double tk = k == nout ? ro->t_end : (double)k * ro->every;
    int st2;
    if (dense) {
      st = gp_stepper_advance_dense(s, tk, ro->t_end, &ss);
      st2 = st == GP_EUNSTABLE ? gp_stepper_get(s, &ss) : GP_OK;
    } else {
      st = gp_stepper_advance(s, tk);
      st2 = gp_stepper_get(s, &ss);
    }
    if (st == GP_EUNSTABLE) {
      /* keep the last good state as the final row */
      tr->failed = 1;
      snprintf(tr->message, sizeof tr->message, "%s", gp_last_error());
      if (!st2 && ss.t > tr->t[tr->n - 1])
        traj_push(tr, &ss);
      gp_error(GP_EUNSTABLE, "%s", tr->message);
      break;
    }
    if (!st)
      st = st2;
    if (!st)
      st = traj_push(tr, &ss);
    if (!st && snap && snap(s, ss.t, ud))
      st = gp_error(GP_EINTR, "stopped by the snapshot writer at t = %g", ss.t);
    if (!st && o->stop && *o->stop)
      st = gp_error(GP_EINTR, "stopped at t = %g", ss.t);
    if (!st && o->progress) /* gp_progress.h: the level is counted from the passes' dx */
      st =
          gp_progress_stepper(o->progress, ro->scheme == GP_SCHEME_ACCURATE, k == 1, ss.t, ro->t_end, ro->dx, ss.nodes);
  }
  gp_stepper_get(s, &ss);
  tr->dt_limit[1] = gp_stepper_dt_limit(s, &tr->dt_limit_by[1]);
  (void)gp_stepper_dt_limit_term(s, &tr->dt_limit_term[1]);
  tr->steps += ss.steps;
  tr->rejected += ss.rejected;
  tr->retaken += ss.retaken;
  tr->integrator = ro->integrator;
  tr->mesh = ro->mesh;
  tr->remeshes += ss.remeshes;
  tr->rhs_evals += ss.rhs_evals;
  tr->nodes_final = ss.nodes;
  tr->dx_used = ro->dx;
  tr->dt_used = ro->scheme == GP_SCHEME_PAPER ? ro->dt : NAN;
  tr->tol = ro->tol;
  gp_stepper_free(s);
  return st;
}

/* The work of every run of a ladder (levels, time-error passes), summed: the trajectory reports the total. */
typedef struct ladder_work {
  long steps, rejected, retaken, remeshes, rhs_evals;
} ladder_work;

static void work_add(ladder_work *w, const gp_stepper_traj *t) {
  w->steps += t->steps, w->rejected += t->rejected, w->retaken += t->retaken;
  w->remeshes += t->remeshes, w->rhs_evals += t->rhs_evals;
}

/* A looser time pass (lt, tt set by the caller) into *loose (the caller frees it), its work added to w; the
 * status of run_once (GP_EINTR is the caller's to pass on). */
static int loose_pass(const gp_model *m, const gp_stepper_opts *lt, const gp_stepper_test_opts *tt,
                      gp_stepper_traj *loose, ladder_work *w) {
  gp_stepper_traj_init(loose);
  int sl = run_once(m, lt, tt, loose, NULL, NULL);
  work_add(w, loose);
  return sl;
}

/* The order p of L_h = L + C h^p from three levels h1 = b h2, h2 = a h3, h3 and the ratio R of their
 * differences, R = |L_1 - L_2|/|L_2 - L_3| = a^p (b^p - 1)/(a^p - 1) (2^p for a = b = 2), by
 * bisection on [0.25, 8] (the right side grows with p); the ends when R is outside. */
static double order_of(double R, double a, double b) {
  double lo = 0.25, hi = 8.0;
  for (int it = 0; it < 60; it++) {
    double p = 0.5 * (lo + hi), ap = pow(a, p), f = ap * (pow(b, p) - 1.0) / (ap - 1.0);
    if (f < R)
      lo = p;
    else
      hi = p;
  }
  return 0.5 * (lo + hi);
}

/* The order for the Richardson estimate on ends meshes, or NAN for the level difference itself.  The
 * ends mesh's L depends on its remeshing instants, so one observed order is not trusted (plain
 * Richardson with it was 1.26x below the error of imposed-determinate at tol 1e-6); it is used when
 * (i) two successive triples of levels show P1's order, praw (these levels h, 2h..) and pprev (the
 * levels before), both in [1.5, 2.5] and within 0.5 of each other, and (ii) every row whose difference
 * |L_h - L_2h| is at least half the largest has its own order (from its own two differences) too: the
 * largest difference is divided by 2^p - 1 with p the least of praw, pprev, those rows' orders and 2,
 * less the spread |praw - pprev|, and that is the estimate at every row (the orders are those of the
 * largest differences, so the estimate is one of the largest error, not of each row's: on
 * imposed-indeterminate the largest difference is at t = 100 and the largest error at t = 20, where the
 * row's order is 1.8 against the 2.2 of the largest differences).  NAN when p < 1. */
static double rows_order(const gp_stepper_traj *tr, const gp_stepper_traj *prev, const gp_stepper_traj *prev2,
                         size_t nr, double a, double b) {
  if (prev2->n < nr)
    nr = prev2->n;
  double d1 = 0, r = INFINITY;
  for (size_t i = 0; i < nr; i++)
    d1 = fmax(d1, fabs(tr->L[i] - prev->L[i]));
  /* the least order is that of the least ratio of the two differences (order_of grows with it) */
  for (size_t i = 0; i < nr && d1 > 0; i++) {
    double e1 = fabs(tr->L[i] - prev->L[i]), e0 = fabs(prev->L[i] - prev2->L[i]);
    if (e1 >= 0.5 * d1)
      r = fmin(r, e0 / e1);
  }
  if (!isfinite(r))
    return NAN;
  double p = a == 2.0 && b == 2.0 ? log2(r) : order_of(r, a, b);
  return isfinite(p) ? p : NAN;
}
static double ends_order(const gp_stepper_traj *tr, const gp_stepper_traj *prev, const gp_stepper_traj *prev2,
                         size_t nr, double praw, double pprev, double a, double b) {
  if (!(praw >= 1.5 && praw <= 2.5 && pprev >= 1.5 && pprev <= 2.5 && fabs(praw - pprev) <= 0.5))
    return NAN;
  double p = fmin(fmin(2.0, fmin(praw, pprev)), rows_order(tr, prev, prev2, nr, a, b)) - fabs(praw - pprev);
  return p >= 1.0 ? p : NAN;
}

int gp_stepper_run(const gp_model *m, const gp_stepper_opts *o, gp_stepper_traj *tr, gp_stepper_snapshot_fn snap,
                   void *ud) {
  return gp_stepper_run_test(m, o, NULL, tr, snap, ud);
}

int gp_stepper_run_test(const gp_model *m, const gp_stepper_opts *o, const gp_stepper_test_opts *to,
                        gp_stepper_traj *tr, gp_stepper_snapshot_fn snap, void *ud) {
  double t0 = now();
  gp_stepper_traj_free(tr);
  int st;
  if (o->scheme == GP_SCHEME_PAPER) {
    st = run_once(m, o, to, tr, snap, ud);
    tr->levels = 1;
    tr->seconds = now() - t0;
    return st;
  }
  /* accurate: mesh halving until the Richardson estimate meets tol.  Three
   * levels at least, so that the order is observed, not assumed: with
   * d0 = max |L_2h - L_4h| and d1 = max |L_h - L_2h| over the output rows,
   * p = log2(d0/d1) clamped to [1, 2], and the error of L_h is estimated as
   * |L_h - L_2h|/(2^p - 1): d1/3 when the second order is seen, up to d1 itself
   * when the meshes are too coarse for it (e.g. S2 at tol 0.1, where assuming
   * p = 2 on dx = 0.4, 0.2 under-estimated the error by 2.7x). */
  gp_stepper_opts lo = *o;
  double ell = m->part[0].ell;
  if (m->nparts == 2 && m->part[1].ell < ell)
    ell = m->part[1].ell;
  if (isnan(lo.tol))
    lo.tol = 1e-6 * m->L0;
  if (isnan(lo.dx))
    lo.dx = fmin(ell, m->L0 / 10.0);
  gp_stepper_traj prev, prev2;
  gp_stepper_traj_init(&prev);
  gp_stepper_traj_init(&prev2);
  st = run_once(m, &lo, to, &prev, NULL, NULL);
  tr->levels = 1;
  ladder_work w = {0};
  work_add(&w, &prev);
  double d0 = NAN;
  /* a, b: the ratios of dx between the finest level and the one before, and that one and the one
   * before it (2 but after a skip, below); jumped: the level was reached by a skip (it cannot be the
   * last: the estimate comes from a plain halving) */
  double next = 0.5, a = 2.0, b = 2.0, pprev = NAN, et_c = NAN; /* et_c: the time error seen by the skip */
  int jumped = 0;
  for (int level = 1; !st && level < 12; level++) {
    b = a;
    a = 1.0 / next;
    jumped = next < 0.5;
    lo.dx *= next;
    next = 0.5;
    if (snap && snap(NULL, -1.0, ud)) { /* a new level: the writer discards earlier snapshots */
      st = gp_error(GP_EINTR, "stopped by the snapshot writer");
      break;
    }
    gp_stepper_traj_free(tr);
    st = run_once(m, &lo, to, tr, snap, ud);
    tr->levels = level + 1;
    work_add(&w, tr);
    if (st && st != GP_EUNSTABLE)
      break;
    size_t nr = tr->n < prev.n ? tr->n : prev.n;
    double d1 = 0;
    for (size_t i = 0; i < nr; i++)
      d1 = fmax(d1, fabs(tr->L[i] - prev.L[i]));
    double p = 2.0, praw = NAN;
    if (isfinite(d0) && d1 > 0) {
      praw = a == 2.0 && b == 2.0 ? log2(d0 / d1) : order_of(d0 / d1, a, b);
      p = fmin(2.0, fmax(1.0, praw));
    }
    double div = pow(a, p) - 1.0, emax = 0;
    /* Adaptive meshes: their L depends on the remeshing instants (which element
     * reaches its allowed size first), so the level differences are not smooth
     * in dx and may cross zero: against uniform refinement, |L_h - L_2h|/3 was
     * 1.5-4x below the actual error on two-part-moduli (tests/stepper, group
     * adaptive).  There the estimate is the level difference itself (no
     * Richardson gain assumed) and its running maximum over the rows so far. */
    const int adaptive = tr->mesh == GP_MESH_ADAPTIVE || tr->mesh == GP_MESH_ENDS, split = tr->mesh == GP_MESH_SPLIT;
    if (adaptive)
      div = 1.0;
    /* Ends meshes, once the order is seen twice: the Richardson estimate of the largest difference,
     * |L_h - L_2h| / (2^p - 1) over all rows (see ends_order). */
    double pe = tr->mesh == GP_MESH_ENDS ? ends_order(tr, &prev, &prev2, nr, praw, pprev, a, b) : NAN;
    if (isfinite(pe))
      div = pow(a, pe) - 1.0;
    /* Split meshes: the Richardson estimate, but its running maximum over the rows: their L
     * depends slightly on the split instants (where the steps end), and the plain estimate was 2.5%
     * below the error at one of three reference times of imposed-determinate at tol 1e-6
     * (1.21e-7 against 1.24e-7; tests/stepper, group split). */
    for (size_t i = 0; i < nr; i++) {
      tr->L_err[i] = fabs(tr->L[i] - prev.L[i]) / div;
      if ((adaptive || split) && i > 0 && tr->L_err[i - 1] > tr->L_err[i])
        tr->L_err[i] = tr->L_err[i - 1];
      emax = fmax(emax, tr->L_err[i]);
    }
    for (size_t i = 0; isfinite(pe) && i < nr; i++)
      tr->L_err[i] = emax;
    tr->observed_order = praw;
    tr->est_div = div;
    if (st)
      break;
    if (level >= 2 && emax <= lo.tol && !jumped)
      break;
    /* Skipping levels: once three plain halvings show the order of P1 (1.5..2.5), the estimate
     * E (h'/h)^p predicts the dx that meets 0.7 tol (the margin: without it sigma_b=3 eta=4 skipped one
     * level instead of two; S3 runs a level finer than the plain ladder with or without it, 802 nodes
     * against 402, its coarse levels over-predicting its error); when that is three or more
     * halvings away, the levels between are skipped but the last: the run goes to 2 h' and then to
     * h', whose estimate comes from that plain halving as always (the order then from the three
     * levels 4 h.., 2 h', h' with the skip's ratio, order_of).  A level's time goes with its nodes
     * (S2: the steps per level are almost the same at every dx), so the ladder cost about twice its
     * finest level; this skips the levels between. */
    /* The prediction takes the order to be at least 2 (GP_SKIP_ORDER, P1's asymptotic order) even where the
     * coarse levels show less (1.5..2): a prediction that falls short costs one plain halving more (a
     * quarter of the last level's nodes), one that is too fine costs twice the last level and its
     * time-error pass.  With the observed order, two-part-mixed to t = 20 at tol 2e-4 (the order 1.5 of
     * dx = 0.5, 0.25, 0.125) went on to dx = 0.00195 with an estimate of 5e-5; with 2 it stops at
     * 0.0039 with 1.9e-4 (error 5e-5 against the uniform reference at tol 2e-6), 0.22 -> 0.11 CPU s. */
    if (level >= 2 && !jumped && a == 2.0 && b == 2.0 && praw >= 1.5 && praw <= 2.5 && emax > lo.tol) {
      /* ends meshes: the target level's estimate will be the Richardson one (ends_order) when its orders
       * agree, the difference over 2^GP_SKIP_ORDER - 1 = 3 (the order the prediction assumes); where they
       * do not, the prediction falls short and one more plain halving follows (a quarter of the last
       * level's nodes).  Only when this level's rows of large difference show P1's order already (their
       * least order >= 1.5): two-part-mixed at tol 2e-4 (rows' order 1.2 at dx = 0.125, the levels' order
       * 1.6-1.7 below) fell short with it. */
      const int ant = tr->mesh == GP_MESH_ENDS && !isfinite(pe) && rows_order(tr, &prev, &prev2, nr, a, b) >= 1.5;
      int k = (int)ceil(log2(emax / (0.7 * lo.tol)) / fmax(praw, GP_SKIP_ORDER));
      int ka = (int)ceil(log2(emax / (exp2(GP_SKIP_ORDER) - 1.0) / (0.7 * lo.tol)) / fmax(praw, GP_SKIP_ORDER));
      /* ... and only where the time error leaves the room: the last level's looser pass adds it, and a
       * sum above tol runs a 10x tighter pass (1.8-2.4x the level's steps), likelier when the spatial
       * estimate lands near 0.7 tol, as the anticipated one does.  So the looser pass is run on this
       * (coarse) level, once, and the anticipation kept where its time error is at most 0.1 tol (S3 to
       * t = 40 at tol 8.4e-5: 3.7e-2 tol; S1 to t = 200 at tol 1e-5: 0.21 tol, where anticipating had the
       * last level at 7.7e-6 and the tighter pass run, 1.2x the time; imposed-indeterminate at tol 5.5e-4:
       * 0.36 tol).  It only chooses the levels; the estimate is the same either way. */
      if (ant && ka < k && k >= 3 && !(to && to->h_fixed > 0)) {
        if (isnan(et_c)) {
          gp_stepper_test_opts tt;
          if (to)
            tt = *to;
          else
            gp_stepper_test_opts_init(&tt);
          tt.atol_scale = 10.0 * (tt.atol_scale > 0 ? tt.atol_scale : 1.0);
          gp_stepper_opts lt = lo;
          lt.progress = NULL;
          gp_stepper_traj loose;
          int sl = loose_pass(m, &lt, &tt, &loose, &w);
          if (sl == GP_EINTR)
            st = sl;
          et_c = INFINITY;
          if (!sl && loose.n == tr->n) {
            et_c = 0;
            for (size_t i = 0; i < tr->n; i++)
              et_c = fmax(et_c, fabs(loose.L[i] - tr->L[i]));
          }
          gp_stepper_traj_free(&loose);
          if (st)
            break;
        }
        if (et_c <= 0.1 * lo.tol)
          k = ka;
      }
      if (k >= 3)
        next = exp2(-(double)(k - 1));
    }
    if (level == 11) {
      st = gp_error(GP_ENOCONV,
                    "the accurate scheme reached dx = %.3g with an estimated error %.3g in L above tol = %.3g", lo.dx,
                    emax, lo.tol);
      break;
    }
    d0 = d1;
    pprev = praw;
    gp_stepper_traj tmp = prev2;
    prev2 = prev;
    prev = *tr;
    *tr = tmp;
  }
  /* The time integration's error.  The level differences cannot see it: both levels share it (the
   * integrators hold it per step to gp_stp_atol, 1e-3 tol per component), and once the level skip
   * has taken the spatial error far below tol it is what is left (S2 with D = 1 to t = 20 at tol
   * 1e-3: error 1.4e-4 against a level-difference estimate of 6.6e-5).  So the last level is run
   * again at a 10x looser time tolerance, and the time error of the last level's rows (the ones
   * returned) is estimated by the difference of the two runs, |L(10 atol) - L(atol)|, with its running
   * maximum over the rows, added to the spatial estimate.  It bounds err(atol) when the time error
   * grows by 2x or more for 10x in atol, i.e. as atol^q with q >= 0.3: |L(10 a) - L(a)| >=
   * err(10 a) - err(a) = (10^q - 1) err(a); tolerance proportionality is q = 1, the difference then
   * being 9x the error.  The looser run takes ~10^(-1/4) = 0.56x the steps of the level (ARK4's steps
   * go as atol^(1/4)), where a run at 10x tighter took 1.8x (S2 to t = 100 at tol 1e-3: 13220 steps
   * against 6396).  Not with fixed steps (test knob). */
  /* When the sum is above tol, or the looser run fails, the level is run again at 10x tighter instead
   * (its rows then returned, the estimate the difference |L(atol) - L(atol/10)|, which bounds the
   * tighter run's error under the same q >= 0.3), repeated at 10x tighter again while the sum stays
   * above tol (up to 1e-3 of the ladder's atol: S3 to t = 400 at tol 1e-3 had a time term of 8.8e-4),
   * the difference then taken between the last two passes; above tol after that, the estimate is
   * reported as it is. */
  if (!st && !(to && to->h_fixed > 0) && tr->n > 0) {
    gp_stepper_test_opts tt;
    if (to)
      tt = *to;
    else
      gp_stepper_test_opts_init(&tt);
    double scale = tt.atol_scale > 0 ? tt.atol_scale : 1.0;
    double *sp = malloc(tr->n * sizeof(double)); /* the spatial estimate */
    if (!sp)
      st = gp_error(GP_ENOMEM, "no memory for %zu output rows", tr->n);
    for (size_t i = 0; !st && i < tr->n; i++)
      sp[i] = tr->L_err[i];
    /* no progress reports: the pass is no new mesh level (gp_progress_stepper counts a level at each
     * finer dx and would start a new run at the same dx); o->stop is still honoured */
    gp_stepper_opts lt = lo;
    lt.progress = NULL;
    int done = 0;
    if (!st) {
      /* the looser run: no snapshots (the returned rows and fields are the level's own) */
      gp_stepper_traj loose;
      tt.atol_scale = 10.0 * scale;
      int sl = loose_pass(m, &lt, &tt, &loose, &w);
      if (sl == GP_EINTR)
        st = sl;
      if (!sl && loose.n == tr->n) {
        double et = 0, total = 0;
        for (size_t i = 0; i < tr->n; i++) {
          et = fmax(et, fabs(loose.L[i] - tr->L[i]));
          total = fmax(total, sp[i] + et);
        }
        if (total <= lo.tol) {
          et = 0;
          for (size_t i = 0; i < tr->n; i++) {
            et = fmax(et, fabs(loose.L[i] - tr->L[i]));
            tr->L_err[i] = sp[i] + et;
          }
          tr->time_err = et;
          done = 1;
        }
      }
      gp_stepper_traj_free(&loose);
    }
    for (int pass = 0; !st && !done && pass < 3; pass++) {
      scale *= 0.1;
      tt.atol_scale = scale;
      gp_stepper_traj fine;
      gp_stepper_traj_init(&fine);
      if (snap && snap(NULL, -1.0, ud))
        st = gp_error(GP_EINTR, "stopped by the snapshot writer");
      if (!st)
        st = run_once(m, &lt, &tt, &fine, snap, ud);
      if (!st && fine.n != tr->n)
        st = gp_error(GP_EINVAL, "the time-error pass gave %zu rows against %zu", fine.n, tr->n);
      double total = 0;
      if (!st) {
        work_add(&w, &fine);
        double et = 0;
        for (size_t i = 0; i < fine.n; i++) {
          et = fmax(et, fabs(fine.L[i] - tr->L[i]));
          fine.L_err[i] = sp[i] + et;
          total = fmax(total, fine.L_err[i]);
        }
        fine.levels = tr->levels;
        fine.observed_order = tr->observed_order;
        fine.est_div = tr->est_div;
        fine.time_err = et;
        gp_stepper_traj tmp = *tr;
        *tr = fine;
        fine = tmp;
      }
      gp_stepper_traj_free(&fine);
      if (st || total <= lo.tol)
        break;
    }
    free(sp);
  }
  gp_stepper_traj_free(&prev2);
  gp_stepper_traj_free(&prev);
  tr->steps = w.steps;
  tr->rejected = w.rejected;
  tr->retaken = w.retaken;
  tr->remeshes = w.remeshes;
  tr->rhs_evals = w.rhs_evals;
  tr->seconds = now() - t0;
  return st;
}
