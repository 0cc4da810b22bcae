/*
 * orbit.c - time integration of a gp_bif_ode (with its variational equation)
 * and periodic orbits by Newton shooting with the period as an unknown.
 *
 * Integrator: GSL's rk8pd (explicit Dormand-Prince 8(5,3)) with relative and
 * absolute tolerance tol on the state and on the variational matrix.  The
 * tissue's semi-discrete system is mildly stiff only (its largest rate is the
 * density diffusion, ~0.048 N^4 (2/L0)^2 D/lambda*^2 ~ 50 at N = 32), so an
 * explicit method is efficient here.  Observables are sampled at nsample
 * equispaced times per interval, and extremes refined by a parabola through
 * the three samples around the discrete extreme (error O(h^3)).
 */
#include <float.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include "bifurcation/bif_impl.h"
#include "growphase/gp_bifurcation.h"
#include "growphase/gp_status.h"

typedef struct ivp {
  const gp_bif_ode *ode;
  int var; /* integrate Phi too */
  int st;
} ivp;

static int ivp_fn(double t, const double *y, double *f, void *vp) {
  (void)t;
  ivp *c = vp;
  int n = c->ode->n;
  int st = c->ode->rhs(c->ode->ctx, y, f, c->var ? n : 0, c->var ? y + n : NULL, c->var ? f + n : NULL);
  if (st) {
    if (!c->st)
      c->st = st;
    return GSL_EBADFUNC;
  }
  return GSL_SUCCESS;
}

#define NSAMPLE 2048

/* values at -1, 0, 1; the extreme of the interpolating parabola if inside [-1, 1] */
double bif_parabola_extreme(double a, double b, double c, int want_max) {
  double den = a - 2 * b + c;
  if (den == 0)
    return b;
  double x = 0.5 * (a - c) / den;
  if (!(fabs(x) <= 1))
    return b;
  double v = b - 0.25 * (a - c) * x;
  return want_max ? fmax(v, b) : fmin(v, b);
}

/* The root s in [0, 1] of the cubic through (-1, f0), (0, f1), (1, f2), (2, f3), for an upward crossing
 * between the middle two (f1 < 0 <= f2): Newton on the Lagrange cubic from the linear root. */
double bif_cubic_crossing(double f0, double f1, double f2, double f3) {
  double s = f1 / (f1 - f2);
  for (int it = 0; it < 8; it++) {
    double l0 = -s * (s - 1) * (s - 2) / 6, l1 = (s + 1) * (s - 1) * (s - 2) / 2, l2 = -(s + 1) * s * (s - 2) / 2,
           l3 = (s + 1) * s * (s - 1) / 6;
    double p = f0 * l0 + f1 * l1 + f2 * l2 + f3 * l3;
    double d0 = -(3 * s * s - 6 * s + 2) / 6, d1 = (3 * s * s - 4 * s - 1) / 2, d2 = -(3 * s * s - 2 * s - 2) / 2,
           d3 = (3 * s * s - 1) / 6;
    double dp = f0 * d0 + f1 * d1 + f2 * d2 + f3 * d3;
    if (dp == 0)
      break;
    s -= p / dp;
  }
  return s;
}

/* integrate over [0, T] in nseg equal pieces, recording the observable at the ends of each piece */
static int integrate_sampled(int method, const gp_bif_ode *ode, double *y, double T, double tol, double *Phi,
                             double *obs, int nseg) {
  if (method == GP_BIF_AUTO)
    method = ode->n > GP_BIF_SMALL ? gp_bif_integrator_default() : GP_BIF_RK8PD;
  if (method == GP_BIF_BDF)
    return bif_stiff_integrate(ode, y, T, tol, Phi, obs, nseg, NULL);
  if (method != GP_BIF_RK8PD)
    return gp_error(GP_EINVAL, "bifurcation: integrator %d unknown (allowed: GP_BIF_AUTO, GP_BIF_BDF, GP_BIF_RK8PD)",
                    method);
  int n = ode->n, var = Phi != NULL;
  size_t dim = (size_t)n * (var ? (size_t)n + 1 : 1);
  double *u = malloc(dim * sizeof *u);
  if (!u)
    return gp_error(GP_ENOMEM, "bifurcation: no memory for the integration (dimension %zu)", dim);
  memcpy(u, y, (size_t)n * sizeof *u);
  if (var) {
    memset(u + n, 0, (size_t)n * n * sizeof *u);
    for (int i = 0; i < n; i++)
      u[n + i + (size_t)i * n] = 1;
  }
  ivp c = {ode, var, GP_OK};
  gsl_odeiv2_system sys = {ivp_fn, NULL, dim, &c};
  gsl_error_handler_t *old = gsl_set_error_handler_off();
  gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_standard_new(&sys, gsl_odeiv2_step_rk8pd, 1e-3, tol, tol, 1, 0);
  int st = GP_OK;
  if (!d)
    st = gp_error(GP_ENOMEM, "bifurcation: no memory for the GSL driver");
  if (!st)
    gsl_odeiv2_driver_set_nmax(d, 10000000);
  double t = 0;
  if (!st && obs)
    obs[0] = ode->observe ? ode->observe(ode->ctx, u, NULL) : u[0];
  for (int k = 1; !st && k <= nseg; k++) {
    double tk = k == nseg ? T : T * k / nseg;
    int g = gsl_odeiv2_driver_apply(d, &t, tk, u);
    if (c.st)
      st = c.st;
    else if (g != GSL_SUCCESS)
      st = gp_error(GP_ENOCONV, "bifurcation: rk8pd failed at t = %g (GSL status %d)", t, g);
    else if (obs)
      obs[k] = ode->observe ? ode->observe(ode->ctx, u, NULL) : u[0];
  }
  for (int i = 0; !st && i < n; i++)
    if (!isfinite(u[i]))
      st = gp_error(GP_EOVERFLOW, "bifurcation: the state is not finite at t = %g", t);
  if (!st) {
    memcpy(y, u, (size_t)n * sizeof *u);
    if (var)
      memcpy(Phi, u + n, (size_t)n * n * sizeof *u);
  }
  if (d)
    gsl_odeiv2_driver_free(d);
  gsl_set_error_handler(old);
  free(u);
  return st;
}

static void obs_stats(const double *o, int nseg, double *mn, double *mx, double *mean) {
  int imin = 0, imax = 0;
  double s = 0;
  for (int k = 0; k <= nseg; k++) {
    if (o[k] < o[imin])
      imin = k;
    if (o[k] > o[imax])
      imax = k;
    s += (k == 0 || k == nseg) ? 0.5 * o[k] : o[k];
  }
  if (mean)
    *mean = s / nseg;
  if (mn)
    *mn = (imin > 0 && imin < nseg) ? bif_parabola_extreme(o[imin - 1], o[imin], o[imin + 1], 0) : o[imin];
  if (mx)
    *mx = (imax > 0 && imax < nseg) ? bif_parabola_extreme(o[imax - 1], o[imax], o[imax + 1], 1) : o[imax];
}

int gp_bif_integrator_default(void) { return bif_stiff_available() ? GP_BIF_BDF : GP_BIF_RK8PD; }

const char *gp_bif_integrator_name(int method) {
  if (method == GP_BIF_AUTO)
    method = gp_bif_integrator_default();
  return method == GP_BIF_BDF ? "bdf" : method == GP_BIF_RK8PD ? "rk8pd" : "unknown";
}

int gp_bif_integrate(const gp_bif_ode *ode, double *y, double T, double tol, double *Phi, double *obs_min,
                     double *obs_max, double *obs_mean) {
  return gp_bif_integrate_with(GP_BIF_AUTO, ode, y, T, tol, Phi, obs_min, obs_max, obs_mean);
}

int gp_bif_integrate_with(int method, const gp_bif_ode *ode, double *y, double T, double tol, double *Phi,
                          double *obs_min, double *obs_max, double *obs_mean) {
  if (!(T >= 0) || !isfinite(T))
    return gp_error(GP_EINVAL, "bifurcation: integration time %g must be finite and >= 0", T);
  if (!(tol > 0 && tol < 1e-2))
    return gp_error(GP_EINVAL, "bifurcation: tolerance %g must be in (0, 0.01)", tol);
  int want = obs_min || obs_max || obs_mean;
  double *o = want ? malloc((NSAMPLE + 1) * sizeof *o) : NULL;
  if (want && !o)
    return gp_error(GP_ENOMEM, "bifurcation: no memory");
  int st = integrate_sampled(method, ode, y, T, tol, Phi, o, want ? NSAMPLE : 1);
  if (!st && want)
    obs_stats(o, NSAMPLE, obs_min, obs_max, obs_mean);
  free(o);
  return st;
}

void gp_bif_orbit_clear(gp_bif_orbit *o) {
  free(o->mre);
  free(o->mim);
  free(o->y0);
  memset(o, 0, sizeof *o);
}

int bif_orbit_floquet(gp_bif_orbit *o, double *Phi, int n) {
  int st = GP_OK;
  if (!o->mre)
    o->mre = malloc((size_t)n * sizeof *o->mre);
  if (!o->mim)
    o->mim = malloc((size_t)n * sizeof *o->mim);
  if (!o->mre || !o->mim)
    return gp_error(GP_ENOMEM, "orbit: no memory");
  {
    lapack_int info = LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'N', n, Phi, n, o->mre, o->mim, NULL, n, NULL, n);
    if (info != 0)
      st = gp_error(GP_ELAPACK, "orbit: dgeev on the monodromy failed (info %d)", (int)info);
    if (!st) {
      o->nmult = n;
      /* sort by modulus, largest first */
      for (int i = 1; i < n; i++)
        for (int j = i; j > 0 && hypot(o->mre[j], o->mim[j]) > hypot(o->mre[j - 1], o->mim[j - 1]); j--) {
          double a = o->mre[j], b = o->mim[j];
          o->mre[j] = o->mre[j - 1];
          o->mim[j] = o->mim[j - 1];
          o->mre[j - 1] = a;
          o->mim[j - 1] = b;
        }
      int ti = 0;
      for (int i = 1; i < n; i++)
        if (hypot(o->mre[i] - 1, o->mim[i]) < hypot(o->mre[ti] - 1, o->mim[ti]))
          ti = i;
      o->trivial_index = ti;
      o->trivial_dist = hypot(o->mre[ti] - 1, o->mim[ti]);
      o->max_nontrivial = 0;
      for (int i = 0; i < n; i++)
        if (i != ti)
          o->max_nontrivial = fmax(o->max_nontrivial, hypot(o->mre[i], o->mim[i]));
      double margin = fmax(1e-6, 10 * o->trivial_dist);
      o->stable = o->max_nontrivial < 1 - margin ? 1 : (o->max_nontrivial > 1 + margin ? 0 : -1);
    }
  }
  return st;
}

/* the shooting residual at (y, T): yT = phi_T(y), F(y), F(yT), ||yT - y||/||y|| (max norms) and ||y|| */
static int shoot_eval(int method, const gp_bif_ode *ode, const double *y, double T, double tol, double *yT, double *fr,
                      double *fT, double *res, double *ny) {
  memcpy(yT, y, (size_t)ode->n * sizeof *yT);
  int st = gp_bif_integrate_with(method, ode, yT, T, tol, NULL, NULL, NULL, NULL);
  GP_TRY(st, ode->rhs(ode->ctx, y, fr, 0, NULL, NULL));
  GP_TRY(st, ode->rhs(ode->ctx, yT, fT, 0, NULL, NULL));
  if (st)
    return st;
  double m = 0, r = 0;
  for (int i = 0; i < ode->n; i++) {
    m = fmax(m, fabs(y[i]));
    r = fmax(r, fabs(yT[i] - y[i]));
  }
  *ny = m;
  *res = r / fmax(m, 1e-300);
  return GP_OK;
}

int gp_bif_orbit_shoot(const gp_bif_ode *ode, const double *y_guess, double T_guess, double tol, gp_bif_orbit *o) {
  return gp_bif_orbit_shoot_with(GP_BIF_AUTO, ode, y_guess, T_guess, tol, o);
}

int gp_bif_orbit_shoot_with(int method, const gp_bif_ode *ode, const double *y_guess, double T_guess, double tol,
                            gp_bif_orbit *o) {
  int n = ode->n, st = GP_OK;
  memset(o, 0, sizeof *o);
  if (!(T_guess > 0) || !isfinite(T_guess))
    return gp_error(GP_EINVAL, "orbit: period guess %g must be > 0", T_guess);
  size_t nn = (size_t)n * n, n1 = (size_t)n + 1;
  double *y = malloc((size_t)n * 8), *yT = malloc((size_t)n * 8), *Phi = malloc(nn * 8), *fr = malloc((size_t)n * 8),
         *fT = malloc((size_t)n * 8), *K = malloc(n1 * n1 * 8), *rhs = malloc(n1 * 8), *ys = malloc((size_t)n * 8);
  lapack_int *piv = malloc(n1 * sizeof *piv);
  if (!y || !yT || !Phi || !fr || !fT || !K || !rhs || !ys || !piv)
    st = gp_error(GP_ENOMEM, "orbit: no memory (n = %d)", n);
  double T = T_guess, res = INFINITY, step = INFINITY;
  int it = 0, conv = 0;
  if (!st) {
    memcpy(y, y_guess, (size_t)n * 8);
    st = ode->steady(ode->ctx, ys);
  }
  /* Newton with the monodromy (variational equations at the looser tolerance
   * tol_phi: the Newton direction needs it only to a few digits) recomputed only
   * when the residual did not fall by 3x (a chord iteration otherwise); the
   * residual itself always from a plain integration at tol.
   * Globalised: a step whose trial point cannot be integrated (it left the model's
   * domain, e.g. a negative stretch) or whose residual does not fall
   * (res_trial > (1 - 1e-4 lam) res, Armijo-like, unless below 1e-7, where the
   * integration's own error makes the test meaningless) is first retried as a full
   * Newton step with a fresh monodromy if it was a chord step, then halved, at most
   * 4 times (o->backtracks counts the halvings); if no halved step lowers the residual,
   * the iterate moves by one period of the flow, y <- phi_T(y) (o->flow_steps), which
   * stays in the domain and, in a stable orbit's basin, lowers the residual by ~|m|max.
   * Far from the orbit the residual need not fall along the Newton direction even for
   * tiny steps (orbit zeta=2 kappa=0.12 --mesh 16 --t-skip 400: 7e-3 falls by 4e-5
   * relative at a step of 2.4e-4; plain Armijo stalls there), which is why the flow
   * step is the fallback and not more halvings. */
  double tol_phi = fmax(tol, 1e-8), res_prev = INFINITY, ny = 0;
  int need_phi = 1, fresh = 0;
  double *yt = !st ? malloc((size_t)n * 8) : NULL, *yTt = !st ? malloc((size_t)n * 8) : NULL,
         *frt = !st ? malloc((size_t)n * 8) : NULL, *fTt = !st ? malloc((size_t)n * 8) : NULL;
  if (!st && (!yt || !yTt || !frt || !fTt))
    st = gp_error(GP_ENOMEM, "orbit: no memory (n = %d)", n);
  GP_TRY(st, shoot_eval(method, ode, y, T, tol, yT, fr, fT, &res, &ny));
  for (it = 1; !st && it <= 40; it++) {
    if (!(res < res_prev / 3))
      need_phi = 1;
    res_prev = res;
    fresh = 0;
    if (need_phi) {
      memcpy(yt, y, (size_t)n * 8);
      st = gp_bif_integrate_with(method, ode, yt, T, tol_phi, Phi, NULL, NULL, NULL);
      if (st)
        break;
      need_phi = 0;
      fresh = 1;
      o->newton_iters++; /* counts monodromy evaluations until the end */
    }
    /* [[Phi - I, fT], [fr^T, 0]] (dy, dT) = -(yT - y, 0) */
    for (int j = 0; j < n; j++) {
      for (int i = 0; i < n; i++)
        K[i + j * n1] = Phi[i + (size_t)j * n] - (i == j);
      K[n + j * n1] = fr[j];
    }
    for (int i = 0; i < n; i++) {
      K[i + (size_t)n * n1] = fT[i];
      rhs[i] = -(yT[i] - y[i]);
    }
    K[n + (size_t)n * n1] = 0;
    rhs[n] = 0;
    lapack_int info = LAPACKE_dgesv(LAPACK_COL_MAJOR, (lapack_int)n1, 1, K, (lapack_int)n1, piv, rhs, (lapack_int)n1);
    if (info != 0) {
      st = gp_error(GP_ENOCONV, "orbit: the shooting Newton matrix is singular (dgesv info %d)", (int)info);
      break;
    }
    step = 0;
    for (int i = 0; i < n; i++)
      step = fmax(step, fabs(rhs[i]));
    step /= fmax(ny, 1e-300);
    double dT = rhs[n];
    /* damp steps that would change the period by more than 20% */
    double lam = fabs(dT) > 0.2 * T ? 0.2 * T / fabs(dT) : 1;
    if (lam == 1 && step < 1e-9 && res < 1e-7) {
      /* converged: the last (tiny) step without another integration */
      for (int i = 0; i < n; i++)
        y[i] += rhs[i];
      T += dT;
      conv = 1;
      break;
    }
    int accepted = 0, retry = 0;
    double res_t = INFINITY, ny_t = 0;
    for (int bt = 0; !st && !accepted; bt++) {
      double Tt = T + lam * dT;
      int ts = GP_OK;
      for (int i = 0; i < n; i++)
        yt[i] = y[i] + lam * rhs[i];
      if (!(Tt > 0))
        ts = gp_error(GP_ENOCONV, "orbit: Newton drove the period to %g", Tt);
      GP_TRY(ts, shoot_eval(method, ode, yt, Tt, tol, yTt, frt, fTt, &res_t, &ny_t));
      if (ts == GP_ENOMEM || ts == GP_EINVAL) {
        st = ts;
        break;
      }
      if (!ts && (res_t <= (1 - 1e-4 * lam) * res || res_t < 1e-7)) {
        accepted = 1;
        T = Tt;
        break;
      }
      if (!fresh) {
        /* a chord step: retry from here with the Newton matrix of this point */
        retry = 1;
        break;
      }
      if (bt == 4) {
        /* no damped Newton step lowers the residual: one period of the flow instead (y <- phi_T(y), which a
         * stable orbit's basin keeps and which lowers the residual by ~|m|max per period) */
        memcpy(yt, yT, (size_t)n * 8);
        ts = shoot_eval(method, ode, yt, T, tol, yTt, frt, fTt, &res_t, &ny_t);
        if (ts) {
          st = gp_error(ts, "orbit: no damped Newton step lowers the residual (%.2e) and the flow step failed (%s)",
                        res, gp_last_error());
          break;
        }
        o->flow_steps++;
        accepted = 1;
        break;
      }
      lam *= 0.5;
      o->backtracks++;
    }
    if (st)
      break;
    if (retry) {
      need_phi = 1;
      res_prev = INFINITY;
      continue;
    }
    memcpy(y, yt, (size_t)n * 8);
    memcpy(yT, yTt, (size_t)n * 8);
    memcpy(fr, frt, (size_t)n * 8);
    memcpy(fT, fTt, (size_t)n * 8);
    res = res_t;
    ny = ny_t;
    double dist = 0, scale = 0;
    for (int i = 0; i < n; i++) {
      dist = fmax(dist, fabs(y[i] - ys[i]));
      scale = fmax(scale, fabs(ys[i]));
    }
    if (dist < 1e-7 * fmax(scale, 1)) {
      st = gp_error(GP_ENOCONV, "orbit: Newton collapsed onto the steady state (distance %g)", dist);
      break;
    }
  }
  free(yt);
  free(yTt);
  free(frt);
  free(fTt);
  if (!st && !conv)
    st = gp_error(GP_ENOCONV, "orbit: Newton shooting did not converge in 40 iterations (residual %.2e, step %.2e)",
                  res, step);
  if (!st) {
    /* final: monodromy, multipliers and the observable along the converged orbit */
    o->mre = malloc((size_t)n * 8);
    o->mim = malloc((size_t)n * 8);
    o->y0 = malloc((size_t)n * 8);
    if (!o->mre || !o->mim || !o->y0)
      st = gp_error(GP_ENOMEM, "orbit: no memory");
    memcpy(yT, y, (size_t)n * 8);
    GP_TRY(st, gp_bif_integrate_with(method, ode, yT, T, tol, NULL, &o->L_min, &o->L_max, &o->L_mean));
    memcpy(yT, y, (size_t)n * 8);
    GP_TRY(st, gp_bif_integrate_with(method, ode, yT, T, tol, Phi, NULL, NULL, NULL));
    if (!st) {
      double m = 0, r = 0;
      for (int i = 0; i < n; i++) {
        m = fmax(m, fabs(y[i]));
        r = fmax(r, fabs(yT[i] - y[i]));
      }
      o->residual = r / m;
      memcpy(o->y0, y, (size_t)n * 8);
      o->period = T;
      o->monodromies = o->newton_iters + 1;
      o->newton_iters = it;
      st = bif_orbit_floquet(o, Phi, n);
    }
  }
  if (st)
    gp_bif_orbit_clear(o);
  free(y);
  free(yT);
  free(Phi);
  free(fr);
  free(fT);
  free(K);
  free(rhs);
  free(ys);
  free(piv);
  return st;
}

int gp_bif_long_run(const gp_bif_ode *ode, double *y, double t_skip, double t_measure, double tol, double *period,
                    double *L_min, double *L_max, double *L_mean, int *ncross) {
  return gp_bif_long_run_with(GP_BIF_AUTO, ode, y, t_skip, t_measure, tol, period, L_min, L_max, L_mean, ncross);
}

int gp_bif_long_run_with(int method, const gp_bif_ode *ode, double *y, double t_skip, double t_measure, double tol,
                         double *period, double *L_min, double *L_max, double *L_mean, int *ncross) {
  int st = gp_bif_integrate_with(method, ode, y, t_skip, tol, NULL, NULL, NULL, NULL);
  if (st)
    return st;
  int nseg = (int)fmin(2e6, fmax(NSAMPLE, ceil(t_measure / 0.01)));
  double *o = malloc(((size_t)nseg + 1) * sizeof *o);
  if (!o)
    return gp_error(GP_ENOMEM, "bifurcation: no memory");
  st = integrate_sampled(method, ode, y, t_measure, tol, NULL, o, nseg);
  if (!st) {
    double mean;
    obs_stats(o, nseg, L_min, L_max, &mean);
    *L_mean = mean;
    /* upward crossings of the mean, located by cubic interpolation through 4 samples */
    double h = t_measure / nseg, first = NAN, last = NAN;
    int nc = 0;
    for (int k = 1; k + 1 < nseg; k++) {
      if (o[k] - mean < 0 && o[k + 1] - mean >= 0) {
        double s = bif_cubic_crossing(o[k - 1] - mean, o[k] - mean, o[k + 1] - mean, o[k + 2] - mean);
        double tc = (k + s) * h;
        if (nc == 0)
          first = tc;
        last = tc;
        nc++;
      }
    }
    *ncross = nc;
    if (nc >= 2) {
      /* the mean over the whole periods between the first and last crossing */
      int k0 = (int)ceil(first / h), k1 = (int)floor(last / h);
      double sm = 0;
      for (int k = k0; k <= k1; k++)
        sm += (k == k0 || k == k1) ? 0.5 * o[k] : o[k];
      if (k1 > k0)
        *L_mean = sm / (k1 - k0);
    }
    *period = nc >= 2 ? (last - first) / (nc - 1) : NAN;
    if (nc < 2)
      st = gp_error(GP_ENOCONV, "bifurcation: fewer than two oscillations in the measured interval (%g)", t_measure);
  }
  free(o);
  return st;
}

int gp_bif_orbit_from_run(const gp_bif_ode *ode, double t_skip, double tol, gp_bif_orbit *o, double *run_period,
                          double *run_amplitude) {
  return gp_bif_orbit_from_run_with(GP_BIF_AUTO, ode, t_skip, tol, o, run_period, run_amplitude);
}

int gp_bif_orbit_from_run_with(int method, const gp_bif_ode *ode, double t_skip, double tol, gp_bif_orbit *o,
                               double *run_period, double *run_amplitude) {
  int n = ode->n;
  double *y = malloc((size_t)n * 8);
  if (!y)
    return gp_error(GP_ENOMEM, "orbit: no memory");
  int st = ode->steady(ode->ctx, y);
  /* a small deterministic perturbation of every component */
  for (int i = 0; i < n; i++)
    y[i] += 1e-4 * (1 + fabs(y[i])) * sin(1.7 * i + 0.3);
  double T = NAN, mn = NAN, mx = NAN, mean = NAN;
  int nc = 0;
  /* the period estimate from the oscillation after the transient; measured over
   * 0.1 t_skip (at least 200 time units) */
  double tol_run = fmax(tol, 1e-7);
  GP_TRY(st, gp_bif_long_run_with(method, ode, y, t_skip, fmax(200, 0.1 * t_skip), tol_run, &T, &mn, &mx, &mean, &nc));
  if (!st) {
    if (run_period)
      *run_period = T;
    if (run_amplitude)
      *run_amplitude = 0.5 * (mx - mn);
    if (!(0.5 * (mx - mn) > 1e-6 * fabs(mean)))
      st = gp_error(GP_ENOCONV, "orbit: the run came to rest (L amplitude %g after t = %g): no orbit to follow",
                    0.5 * (mx - mn), t_skip);
  }
  GP_TRY(st, gp_bif_orbit_shoot_with(method, ode, y, T, tol, o));
  free(y);
  return st;
}
