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
#include "growphase/gp_stepper.h"
#include "bifurcation/bif_impl.h"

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
  o->check_run = 0;
  o->check_run_tol = NAN;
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

/* The Chebyshev state on all nodes, evaluated at the stepper's nodes (barycentric on the Lobatto points). */
typedef struct cheb_state {
  int N;
  const double *X; /* nodes in [0, L0] */
  double *xi, *rho;
  double L0, L;
} cheb_state;

static double cheb_bary(const cheb_state *c, const double *f, double x) {
  double num = 0, den = 0;
  for (int j = 0; j <= c->N; j++) {
    double d = x - c->X[j];
    if (d == 0)
      return f[j];
    double w = ((j % 2) ? -1.0 : 1.0) * ((j == 0 || j == c->N) ? 0.5 : 1.0) / d;
    num += w * f[j];
    den += w;
  }
  return num / den;
}

/* gp_stepper_opts.initial_state: X in [-L0/2, L0/2]; the tissue centred on 0 */
static int cheb_initial(void *ctx, double X, double *x, double *rho) {
  const cheb_state *c = ctx;
  double Xc = fmin(c->L0, fmax(0, X + 0.5 * c->L0));
  *x = cheb_bary(c, c->xi, Xc) - 0.5 * c->L;
  *rho = cheb_bary(c, c->rho, Xc);
  return 0;
}

/* The upward crossing of `level` between rows k and k + 1 (uniform spacing from t[k]), on the cubic
 * through rows k - 1 .. k + 2. */
static double cross_time(const double *t, const double *L, size_t k, double level) {
  double s = bif_cubic_crossing(L[k - 1] - level, L[k] - level, L[k + 1] - level, L[k + 2] - level);
  return t[k] + s * (t[k + 1] - t[k]);
}

/* The P1 accurate time-stepper from the orbit's state y0 on the tissue t, for o->check_run periods. */
static int drv_check_run(const gp_bif_tissue *t, const gp_bif_orbit *ob, const gp_bif_orbit_opts *o,
                         gp_bif_run_check *rc) {
  memset(rc, 0, sizeof *rc);
  double t0 = drv_now();
  const gp_model *m = gp_bif_tissue_model(t);
  int N = gp_bif_tissue_N(t);
  cheb_state cs = {.N = N, .X = gp_bif_tissue_nodes(t), .L0 = m->L0};
  cs.xi = malloc((size_t)(N + 1) * sizeof *cs.xi);
  cs.rho = malloc((size_t)(N + 1) * sizeof *cs.rho);
  if (!cs.xi || !cs.rho) {
    free(cs.xi);
    free(cs.rho);
    return gp_error(GP_ENOMEM, "orbit: no memory");
  }
  gp_bif_tissue_fields(t, ob->y0, cs.xi, cs.rho);
  cs.L = cs.xi[N];
  /* the largest stretch of the state (sampled finely between the nodes), for the initial mesh */
  double lam_max = 0;
  int ns = 16 * N;
  double prev = 0;
  for (int k = 1; k <= ns; k++) {
    double Xk = m->L0 * k / ns, xk = cheb_bary(&cs, cs.xi, Xk);
    lam_max = fmax(lam_max, (xk - prev) / (m->L0 / ns));
    prev = xk;
  }
  gp_stepper_opts so;
  gp_stepper_opts_init(&so);
  so.scheme = GP_SCHEME_ACCURATE;
  so.tol = isnan(o->check_run_tol) ? 1e-6 * m->L0 : o->check_run_tol;
  so.every = ob->period / 400;
  so.t_end = so.every * ceil(400 * o->check_run - 1e-9);
  so.lambda_init = 1.02 * lam_max;
  so.initial_state = cheb_initial;
  so.initial_ctx = &cs;
  rc->periods = so.t_end / ob->period;
  rc->tol = so.tol;
  gp_stepper_traj tr;
  gp_stepper_traj_init(&tr);
  int st = gp_stepper_run(m, &so, &tr, NULL, NULL);
  free(cs.xi);
  free(cs.rho);
  if (!st) {
    rc->levels = tr.levels;
    rc->dx = tr.dx_used;
    size_t n = tr.n;
    double emax = 0, slope = INFINITY, tc[3] = {NAN, NAN, NAN}, first = NAN;
    size_t ic[3] = {0, 0, 0};
    int nc = 0;
    for (size_t i = 0; i < n; i++) {
      if (isfinite(tr.L_err[i]))
        emax = fmax(emax, tr.L_err[i]);
      if (i >= 1 && i + 2 < n && tr.L[i] < ob->L_mean && tr.L[i + 1] >= ob->L_mean) {
        double c = cross_time(tr.t, tr.L, i, ob->L_mean);
        if (nc == 0)
          first = c;
        tc[0] = tc[1];
        tc[1] = tc[2];
        tc[2] = c;
        ic[0] = ic[1];
        ic[1] = ic[2];
        ic[2] = i;
        nc++;
        slope = fmin(slope, fabs(tr.dLdt[i]));
      }
    }
    rc->crossings = nc;
    if (nc < 3)
      st = gp_error(GP_ENOCONV,
                    "orbit: the P1 run from the orbit's state crossed L_mean %d time(s) in %.4g periods: fewer "
                    "than the 3 needed for two periods (give more periods)",
                    nc, rc->periods);
    else {
      /* the last whole period (between the last two crossings) is the run's answer; the one before it
       * shows how far the run still moves from period to period (its transient) */
      double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
      for (int q = 0; q < 2; q++)
        for (size_t i = ic[q] + 1; i <= ic[q + 1]; i++) {
          if (tr.L[i] >= tr.L[i - 1] && tr.L[i] > tr.L[i + 1])
            hi[q] = fmax(hi[q], bif_parabola_extreme(tr.L[i - 1], tr.L[i], tr.L[i + 1], 1));
          if (tr.L[i] <= tr.L[i - 1] && tr.L[i] < tr.L[i + 1])
            lo[q] = fmin(lo[q], bif_parabola_extreme(tr.L[i - 1], tr.L[i], tr.L[i + 1], 0));
        }
      rc->period = tc[2] - tc[1];
      rc->period_mean = (tc[2] - first) / (nc - 1);
      rc->L_min = lo[1];
      rc->L_max = hi[1];
      rc->amplitude = 0.5 * (hi[1] - lo[1]);
      rc->period_drift = (tc[2] - tc[1]) - (tc[1] - tc[0]);
      rc->amplitude_drift = rc->amplitude - 0.5 * (hi[0] - lo[0]);
      double amp = 0.5 * (ob->L_max - ob->L_min);
      rc->period_rel = (rc->period - ob->period) / ob->period;
      rc->amplitude_rel = (rc->amplitude - amp) / amp;
      rc->L_err = emax;
      rc->amplitude_err = emax / rc->amplitude;
      rc->period_err = 2 * emax / (slope * rc->period);
      if (!isfinite(rc->amplitude) || !isfinite(rc->amplitude_drift))
        st = gp_error(GP_ENOCONV, "orbit: the P1 run's last periods have no L extremes");
    }
  }
  gp_stepper_traj_free(&tr);
  rc->seconds = drv_now() - t0;
  return st;
}

int gp_bif_orbit_solve(const gp_params *p, const gp_bif_orbit_opts *o, gp_bif_orbit_report *r) {
  memset(r, 0, sizeof *r);
  r->run_period = r->run_amplitude = r->t_skip = r->settle_time = NAN;
  r->start_period = r->start_L_min = r->start_L_max = NAN;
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
    } else if (!st && o->start_mesh > 0 && o->start_mesh != o->mesh) {
      /* the start run and a first orbit on the coarser mesh, then shot again on `mesh` from it */
      gp_bif_tissue *ts = NULL;
      gp_bif_orbit os;
      memset(&os, 0, sizeof os);
      double *y = malloc((size_t)n * sizeof *y);
      st = y ? gp_bif_tissue_alloc(p, o->start_mesh, hid, &ts) : gp_error(GP_ENOMEM, "orbit: no memory");
      gp_bif_ode odes;
      if (!st) {
        gp_bif_tissue_ode(ts, &odes);
        if (hid >= 0)
          st = odes.set_param(odes.ctx, hval);
      }
      GP_TRY(st, gp_bif_orbit_from_run_with(method, &odes, o->t_skip, o->tol, &os, &r->run_period, &r->run_amplitude));
      r->t_skip = o->t_skip;
      if (!st) {
        r->start_mesh = o->start_mesh;
        r->start_period = os.period;
        r->start_L_min = os.L_min;
        r->start_L_max = os.L_max;
      }
      GP_TRY(st, gp_bif_tissue_interpolate(ts, os.y0, t, y));
      GP_TRY(st, gp_bif_orbit_shoot_with(method, &ode, y, os.period, o->tol, &r->orbit));
      gp_bif_orbit_clear(&os);
      gp_bif_tissue_free(ts);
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
      if (!start_hopf) {
        double Tref = r->start_mesh > 0 ? r->start_period : ob->period; /* the orbit of the ODE that ran */
        r->run_agrees = fabs(r->run_period - Tref) <= 1e-3 * Tref;
      }
    }
    if (!st && o->check_mesh > 0)
      st = drv_check_mesh(p, o->check_mesh, hid, t, method, o->tol, r);
    if (!st && o->check_run > 0) {
      st = drv_check_run(t, &r->orbit, o, &r->run_check);
      r->have_run_check = !st;
    }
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
