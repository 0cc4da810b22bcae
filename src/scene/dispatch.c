/*
 * dispatch.c - "model no more than a scene needs": for each question of a
 * scene, the cheapest method whose assumptions the scene meets.
 *
 *   question         closed form (when exact)            else
 *   regime           s against d E / min, max E_a        + spectrum: an unstable
 *                                                          steady state is "oscillatory"
 *   steady_size      Lstar/L0 = 1/(1 - s/dE) (exact, any    time-stepper when the
 *                    kappa) if the steady state is stable  steady state is unstable
 *   relaxation_rate  -(1 - s/E) alpha_1^2 (imposed, one   spectrum (2x2 closed form
 *                    part: S3)                            for rho_bc = rho0, Galerkin
 *                                                          or dispersion otherwise)
 *   growth_rate      2(s - E)/Z, w_l + w_r (imposed;      time-stepper at the threshold
 *                    active only for kappa tau >= 10)     and for finite kappa tau
 *   fractions        Z_r/(Z_l+Z_r) + 2 Delta/(dL/dt)      time-stepper (active, finite
 *                    (asymptotic, L_a >> ell_a)            kappa tau)
 *   spectrum         -                                    spectrum (auto solver)
 *   trajectory       -                                    time-stepper (always)
 */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "growphase/gp_closed.h"
#include "growphase/gp_model.h"
#include "growphase/gp_scene.h"
#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"
#include "growphase/gp_stepper.h"

/* kappa tau above which the density is held at rho0 well enough for the active
 * growth rate's closed form (the paper's "kappa tau >> 1"). */
#define GP_KAPPA_TAU_CLOSED 10.0

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

void gp_answer_opts_init(gp_answer_opts *o) {
  o->scheme = 0;
  o->t_end = NAN;
  o->quick = 0;
  o->progress = NULL;
}

static gp_answer *next(gp_answer *out, int *n, const char *q) {
  gp_answer *a = &out[(*n)++];
  memset(a, 0, sizeof *a);
  snprintf(a->question, sizeof a->question, "%s", q);
  a->value = a->err = a->closed = a->period = NAN;
  a->outcome = a->stable = -1;
  a->amplitude = GP_AMPLITUDE_UNKNOWN;
  a->L_min = a->L_max = a->max_multiplier = a->mesh_err_period = a->mesh_err_amplitude = NAN;
  return a;
}

typedef struct sim {
  int done, status;
  gp_stepper_summary sum;
  double frac_final; /* L_l/L at the end (two parts) */
  double seconds, dt, dx, t_end, tol;
  char msg[256];
} sim;

static void run_sim(const gp_model *m, const gp_answer_opts *o, double t_end, sim *s) {
  if (s->done)
    return;
  s->done = 1;
  gp_stepper_opts so;
  gp_stepper_opts_init(&so);
  so.scheme = o->scheme ? GP_SCHEME_ACCURATE : GP_SCHEME_PAPER;
  /* the accurate scheme at 1e-4 L0 in L: ten times inside the tightest claim tolerance (2e-3 on a
   * fraction or trajectory) where L ~ L0, and affordable on every scene (S2 to t = 100, L = 544:
   * 3.6 min; its default 1e-6 L0 would take hours there) */
  if (o->scheme)
    so.tol = 1e-4 * m->L0;
  so.t_end = t_end;
  so.progress = o->progress;
  s->t_end = t_end;
  gp_stepper_traj tr;
  gp_stepper_traj_init(&tr);
  double t0 = now();
  s->status = gp_stepper_run(m, &so, &tr, NULL, NULL);
  s->seconds = now() - t0;
  s->dt = tr.dt_used;
  s->dx = tr.dx_used;
  s->tol = tr.tol;
  gp_stepper_expect ex;
  if (s->status == GP_OK)
    s->status = gp_trajectory_expect(m, &ex);
  if (s->status == GP_OK)
    s->status = gp_stepper_classify(&tr, &ex, &s->sum);
  s->frac_final = tr.n ? tr.L_l[tr.n - 1] / tr.L[tr.n - 1] : NAN;
  if (s->status)
    snprintf(s->msg, sizeof s->msg, "%s", gp_last_error());
  gp_stepper_traj_free(&tr);
}

static void sim_method(gp_answer *a, const sim *s, const gp_answer_opts *o) {
  if (o->scheme)
    snprintf(a->method, sizeof a->method,
             "time-stepper (accurate scheme, tol = %.3g in L, final dx = %.3g, t_end = %g)", s->tol, s->dx, s->t_end);
  else
    snprintf(a->method, sizeof a->method, "time-stepper (paper scheme, dt = %.3g, dx = %.3g, t_end = %g)", s->dt, s->dx,
             s->t_end);
  a->seconds = s->seconds;
  a->status = s->status;
  snprintf(a->method_name, sizeof a->method_name, "time-stepper");
  if (s->status)
    snprintf(a->text, sizeof a->text, "failed: %.170s", s->msg);
  else {
    a->outcome = (int)s->sum.regime;
    a->amplitude = (int)s->sum.amplitude;
    a->period = s->sum.oscillation_period;
  }
}

typedef struct spec {
  int done, status;
  gp_spectrum_result r;
  double seconds;
  char msg[256];
} spec;

static void run_spec(const gp_model *m, spec *s) {
  if (s->done)
    return;
  s->done = 1;
  gp_spectrum_opts so;
  gp_spectrum_opts_defaults(&so);
  double t0 = now();
  s->status = gp_spectrum_compute(m, &so, &s->r);
  s->seconds = now() - t0;
  if (s->status)
    snprintf(s->msg, sizeof s->msg, "%s", gp_last_error());
}

static void spec_method(gp_answer *a, const spec *s) {
  snprintf(a->method, sizeof a->method, "spectrum (%s solver, %d unknowns)", gp_spectrum_solver_name(s->r.solver),
           s->r.dim);
  a->seconds = s->seconds;
  a->status = s->status;
  snprintf(a->method_name, sizeof a->method_name, "spectrum");
  if (s->status)
    snprintf(a->text, sizeof a->text, "failed: %.170s", s->msg);
  else {
    a->stable = s->r.stable;
    a->oscillatory = s->r.oscillatory;
  }
}

int gp_scene_answer(const gp_scene *sc, const gp_answer_opts *o, gp_answer *out, int *n) {
  *n = 0;
  gp_params p = sc->params;
  gp_model m;
  int st = gp_model_from_params(&p, &m, 1, 0);
  if (st)
    return st;
  double thr_lo, thr_hi;
  gp_regime g = gp_model_regime(&m, &thr_lo, &thr_hi);
  int active = m.drive == GP_DRIVE_ACTIVE;
  double tau = m.part[0].tau > m.part[1].tau ? m.part[0].tau : m.part[1].tau;
  double t_end = !isnan(o->t_end) ? o->t_end : !isnan(sc->t_end) ? sc->t_end : 200.0 * tau;
  if (o->quick && t_end > 60 * tau)
    t_end = 60 * tau;
  sim sm = {0};
  spec sp = {0};
  /* the active closed forms hold rho = rho0 throughout; rho = 0 at the ends with diffusion has no uniform
   * state: then only the time-stepper answers (the same rule as `eval`, src/closed/quantities.c) */
  int no_uniform = active && m.D > 0 && m.rho_bc == GP_RHO_BC_ZERO;
  int has_steady = g == GP_REGIME_DETERMINATE && !no_uniform;
  int steady_unstable = 0;
  if (has_steady && (active || m.nparts == 2)) {
    run_spec(&m, &sp);
    /* not confirmed stable: unstable, or a spectrum that cannot tell (stable = -1) */
    steady_unstable = sp.status == GP_OK && sp.r.stable != 1;
  }

  /* regime */
  {
    gp_answer *a = next(out, n, "regime");
    double t0 = now();
    if (steady_unstable) {
      snprintf(a->text, sizeof a->text, "%s by the closed form, but its steady state is %s%s", gp_regime_name(g),
               sp.r.stable < 0 ? "of a stability the spectrum cannot tell" : "linearly unstable",
               sp.r.oscillatory ? " with complex eigenvalues: oscillatory" : "");
      snprintf(a->method, sizeof a->method, "closed form + spectrum (%s solver)", gp_spectrum_solver_name(sp.r.solver));
      snprintf(a->reason, sizeof a->reason,
               "the phase rule s < E is exact for the existence of the steady state; "
               "whether it is reached is a linear question");
    } else {
      snprintf(a->text, sizeof a->text, "%s (control %.6g)", gp_regime_name(g), m.s / thr_lo);
      snprintf(a->method, sizeof a->method, "closed form");
      snprintf(a->reason, sizeof a->reason, "the phase is set by s against d E (or the parts' moduli), exactly");
    }
    a->value = m.s / thr_lo;
    a->seconds = now() - t0 + (sp.done ? sp.seconds : 0);
  }

  if (sc->questions & GP_Q_STEADY_SIZE) {
    gp_answer *a = next(out, n, "steady_size");
    double t0 = now();
    if (no_uniform) {
      run_sim(&m, o, t_end, &sm);
      sim_method(a, &sm, o);
      if (!sm.status) {
        a->value = sm.sum.L_final / m.L0;
        snprintf(a->text, sizeof a->text, "%s; L/L0 = %.6g at t = %g", gp_outcome_name(sm.sum.regime), a->value, t_end);
      }
      snprintf(a->reason, sizeof a->reason,
               "rho_bc = zero with D > 0 holds the density at 0 at the ends: no uniform steady state, and the "
               "closed form L*/L0 = E/(E - s) (rho = rho0 throughout) does not apply");
    } else if (g == GP_REGIME_DETERMINATE) {
      double ll = NAN, lr = NAN;
      gp_model_steady_stretch(&m, 0, &ll);
      if (m.nparts == 2)
        gp_model_steady_stretch(&m, 1, &lr);
      double ratio = m.nparts == 1 ? ll : (m.part[0].L0 * ll + m.part[1].L0 * lr) / m.L0;
      if (steady_unstable) {
        run_sim(&m, o, t_end, &sm);
        sim_method(a, &sm, o);
        a->closed = ratio;
        if (!sm.status) {
          a->value = sm.sum.L_final / m.L0;
          snprintf(a->text, sizeof a->text, "%s; L/L0 = %.6g at t = %g", gp_outcome_name(sm.sum.regime), a->value,
                   t_end);
        }
        snprintf(a->reason, sizeof a->reason,
                 "the closed-form steady state L*/L0 = %.6g exists but is %s, so the tissue "
                 "need not reach it",
                 ratio, sp.r.stable < 0 ? "not known to be stable" : "linearly unstable");
        snprintf(a->note, sizeof a->note, "closed form %.6g beside; the difference is the unstable transient", ratio);
      } else {
        a->value = ratio;
        a->err = 4e-16 * ratio;
        snprintf(a->text, sizeof a->text, "L*/L0 = %.15g", ratio);
        snprintf(a->method, sizeof a->method, "closed form");
        snprintf(a->reason, sizeof a->reason, "exact: v = 0, rho = rho0, lambda* = E/(E - s) for any kappa%s",
                 active || m.nparts == 2 ? "; the spectrum confirms it is stable" : "");
      }
    } else if (g == GP_REGIME_MIXED) {
      gp_mixed mx;
      a->status = gp_closed_mixed(&m.part[0], &m.part[1], m.s, &mx);
      a->value = mx.L_stop;
      snprintf(a->text, sizeof a->text,
               "the %s part stops at L = %.12g (not its drag-free %.6g); the %s part grows "
               "for ever",
               mx.stop ? "right" : "left", mx.L_stop, mx.L_naive, mx.stop ? "left" : "right");
      snprintf(a->method, sizeof a->method, "closed form (mixed-regime drag, growphase)");
      snprintf(a->reason, sizeof a->reason,
               "the growing part's interface layer drags the stopped part through the "
               "substrate at V = %.4g, so its stress is not uniform",
               mx.V);
      snprintf(a->note, sizeof a->note,
               "asymptotic (growing part long against ell, quasi-static); the time-stepper "
               "agrees to 0.04%% on two-part-mixed; E/(E - s) alone would give %.6g",
               mx.L_naive);
    } else {
      snprintf(a->text, sizeof a->text, "none: %s (s = %.6g >= %.6g), no steady state", gp_regime_name(g), m.s, thr_lo);
      snprintf(a->method, sizeof a->method, "closed form");
      snprintf(a->reason, sizeof a->reason, "the elastic stress is bounded by E: no strain balances s >= E");
    }
    if (!sm.done || a->seconds == 0)
      a->seconds += now() - t0;
  }

  if (sc->questions & GP_Q_RELAXATION_RATE) {
    gp_answer *a = next(out, n, "relaxation_rate");
    double t0 = now();
    if (no_uniform) {
      snprintf(a->text, sizeof a->text, "none: no uniform steady state to relax to (rho_bc = zero, D > 0)");
      snprintf(a->method, sizeof a->method, "closed form");
      snprintf(a->reason, sizeof a->reason,
               "the linearisation needs a uniform steady state; the trajectory question shows what happens");
    } else if (g != GP_REGIME_DETERMINATE) {
      snprintf(a->text, sizeof a->text, "none: no steady state to relax to (%s)", gp_regime_name(g));
      snprintf(a->method, sizeof a->method, "closed form");
      snprintf(a->reason, sizeof a->reason, "the regime has no steady state");
    } else if (!active && m.nparts == 1) {
      gp_relaxation rl;
      gp_closed_relaxation(&m.part[0], m.s, m.L0, 1, &rl);
      a->value = rl.rate;
      a->err = 4e-16 * fabs(rl.rate);
      snprintf(a->text, sizeof a->text, "mu_1 = %.15g (decay time %.6g)", rl.rate, -1 / rl.rate);
      snprintf(a->method, sizeof a->method, "closed form (S3)");
      snprintf(a->reason, sizeof a->reason, "a linear question with an exact answer: -(1 - s/E) alpha_1^2");
      snprintf(a->note, sizeof a->note, "linear: the approach from L0 is faster while far from L* (nonlinear)");
    } else {
      run_spec(&m, &sp);
      spec_method(a, &sp);
      if (!sp.status && sp.r.n > 0) {
        a->value = sp.r.eig[0].re;
        a->err = isnan(sp.r.eig[0].drift) ? NAN : sp.r.eig[0].drift * fabs(sp.r.eig[0].re);
        snprintf(a->text, sizeof a->text, "mu_1 = %.12g%+.6gi%s", sp.r.eig[0].re, sp.r.eig[0].im,
                 sp.r.eig[0].re >= 0 ? " (unstable)" : "");
      }
      snprintf(a->reason, sizeof a->reason, "a linear question: the least-stable eigenvalue of the linearisation");
      snprintf(a->note, sizeof a->note, "linear, about the steady state");
    }
    if (a->seconds == 0)
      a->seconds = now() - t0;
  }

  if (sc->questions & GP_Q_GROWTH_RATE) {
    gp_answer *a = next(out, n, "growth_rate");
    double t0 = now();
    double closed = NAN;
    if (g == GP_REGIME_INDETERMINATE)
      closed = m.nparts == 1 ? 2 * (m.s - m.part[0].E) / m.part[0].Z
                             : (m.s - m.part[0].E) / m.part[0].Z + (m.s - m.part[1].E) / m.part[1].Z;
    else if (g == GP_REGIME_MIXED) {
      int grow = m.s > m.part[0].E ? 0 : 1;
      closed = (m.s - m.part[grow].E) / m.part[grow].Z;
    }
    int closed_ok = !isnan(closed) && (!active || m.kappa * tau >= GP_KAPPA_TAU_CLOSED) && !no_uniform;
    if (g == GP_REGIME_DETERMINATE && !steady_unstable && !no_uniform) {
      snprintf(a->text, sizeof a->text, "0: the tissue comes to rest");
      a->value = 0;
      snprintf(a->method, sizeof a->method, "closed form");
      snprintf(a->reason, sizeof a->reason, "determinate: a stable steady state exists");
    } else if (closed_ok) {
      a->value = closed;
      snprintf(a->text, sizeof a->text, "dL/dt -> %.15g", closed);
      snprintf(a->method, sizeof a->method, "closed form");
      snprintf(a->reason, sizeof a->reason, "%s",
               g == GP_REGIME_MIXED ? "the growing part's edge speed w_a"
                                    : "the asymptote 2(s - E)/Z (sum of the edge speeds)");
      snprintf(a->note, sizeof a->note, "asymptotic: L >> ell%s", active ? ", kappa tau >> 1" : "");
    } else {
      run_sim(&m, o, t_end, &sm);
      sim_method(a, &sm, o);
      a->closed = closed;
      if (!sm.status) {
        a->value = sm.sum.dLdt_final;
        if (g == GP_REGIME_THRESHOLD && !isnan(sm.sum.growth_exponent))
          snprintf(a->text, sizeof a->text, "%s; dL/dt = %.6g at t = %g, L - L0 ~ t^%.3g",
                   gp_outcome_name(sm.sum.regime), sm.sum.dLdt_final, t_end, sm.sum.growth_exponent);
        else
          snprintf(a->text, sizeof a->text, "%s; dL/dt = %.6g at t = %g", gp_outcome_name(sm.sum.regime),
                   sm.sum.dLdt_final, t_end);
      }
      if (g == GP_REGIME_THRESHOLD) {
        snprintf(a->reason, sizeof a->reason, "at the threshold neither special solution applies: no closed form");
        snprintf(a->note, sizeof a->note, "the growing-branch rate 2(s - E)/Z is 0 here; L still diverges");
      } else if (no_uniform) {
        snprintf(a->reason, sizeof a->reason,
                 "rho_bc = zero with D > 0: no uniform state, so no closed form holds; the full model answers");
      } else if (steady_unstable) {
        snprintf(a->reason, sizeof a->reason, "the steady state is %s: only the full model says what happens",
                 sp.r.stable < 0 ? "not known to be stable" : "unstable");
      } else {
        snprintf(a->reason, sizeof a->reason, "the closed form 2(s - E)/Z assumes kappa tau >> 1; here kappa tau = %g",
                 m.kappa * tau);
        if (!sm.status)
          snprintf(a->note, sizeof a->note,
                   "closed form %.6g beside: the density-gradient correction O(max d_x rho) "
                   "is %+.3g at t = %g",
                   closed, sm.sum.dLdt_final - closed, t_end);
      }
    }
    if (a->seconds == 0)
      a->seconds = now() - t0;
  }

  if (sc->questions & GP_Q_FRACTIONS) {
    gp_answer *a = next(out, n, "fractions");
    double t0 = now();
    if (m.nparts != 2) {
      snprintf(a->text, sizeof a->text, "none: a homogeneous tissue");
      snprintf(a->method, sizeof a->method, "closed form");
    } else {
      gp_two_part tp;
      gp_closed_two_part(&m.part[0], &m.part[1], m.s, 1e6 * m.part[0].ell, 1e6 * m.part[1].ell, m.part[0].L0 / m.L0,
                         &tp);
      if (!tp.valid) {
        snprintf(a->text, sizeof a->text, "none: %s",
                 g == GP_REGIME_INDETERMINATE ? "the interface outruns an edge (-w_l < Delta < w_r fails)"
                                              : "not both parts grow");
        snprintf(a->method, sizeof a->method, "closed form");
      } else if ((active && m.kappa * tau < GP_KAPPA_TAU_CLOSED) || tp.Delta != 0 || no_uniform) {
        /* The closed form's assumptions fail: density gradients (finite kappa tau), or an interface that
         * drifts (Delta != 0: the growing branch u = x cannot hold on the side the interface moves into,
         * and the full model does not reach the shifted fraction).  The full model answers. */
        run_sim(&m, o, t_end, &sm);
        sim_method(a, &sm, o);
        a->closed = tp.fraction_l;
        if (!sm.status) {
          a->value = sm.frac_final;
          snprintf(a->text, sizeof a->text, "L_l/L = %.6g at t = %g (closed form %.6g, impedance-only value %.6g)",
                   sm.frac_final, t_end, tp.fraction_l, m.part[1].Z / (m.part[0].Z + m.part[1].Z));
        }
        if (tp.Delta != 0)
          snprintf(a->reason, sizeof a->reason,
                   "E_l != E_r: the closed form assumes the interface drifts at Delta = "
                   "%.4g on the growing branch u = x, which the full model does not keep",
                   tp.Delta);
        else
          snprintf(a->reason, sizeof a->reason, "the closed form neglects density gradients (kappa tau = %g)",
                   m.kappa * tau);
        snprintf(a->note, sizeof a->note,
                 "closed form %.6g beside; the full model's fraction at t = %g differs by %+.3g", tp.fraction_l, t_end,
                 sm.status ? NAN : sm.frac_final - tp.fraction_l);
      } else {
        a->value = tp.fraction_l;
        snprintf(a->text, sizeof a->text, "L_l/L -> %.15g (started at %.6g%s)", tp.fraction_l, m.part[0].L0 / m.L0,
                 fabs(tp.residual) < 1e-12 ? ": preserved" : "");
        snprintf(a->method, sizeof a->method, "closed form (S6)");
        snprintf(a->reason, sizeof a->reason,
                 "asymptotic edge speeds w_a and interface drift Delta are exact as "
                 "L_a/ell_a -> infinity");
        snprintf(a->note, sizeof a->note,
                 "asymptotic: at early times (L_a ~ ell_a) the fractions still drift; the "
                 "trajectory question shows the drift");
      }
    }
    if (a->seconds == 0)
      a->seconds = now() - t0;
  }

  if (sc->questions & GP_Q_SPECTRUM) {
    gp_answer *a = next(out, n, "spectrum");
    if (!has_steady) {
      snprintf(a->text, sizeof a->text, "none: no uniform steady state (%s)",
               no_uniform ? "rho_bc = zero, D > 0" : gp_regime_name(g));
      snprintf(a->method, sizeof a->method, "closed form");
      snprintf(a->reason, sizeof a->reason, "linearisation needs a steady state");
    } else {
      run_spec(&m, &sp);
      spec_method(a, &sp);
      if (!sp.status && sp.r.n > 0) {
        a->value = sp.r.eig[0].re;
        snprintf(a->text, sizeof a->text, "%s%s; least stable mu = %.10g%+.6gi; %d unresolved",
                 sp.r.stable < 0 ? "cannot tell whether stable"
                 : sp.r.stable   ? "stable"
                                 : "unstable",
                 sp.r.oscillatory ? ", oscillatory" : "", sp.r.eig[0].re, sp.r.eig[0].im, sp.r.unresolved);
      }
      snprintf(a->reason, sizeof a->reason, "a linear question");
    }
  }

  if (sc->questions & GP_Q_TRAJECTORY) {
    gp_answer *a = next(out, n, "trajectory");
    run_sim(&m, o, t_end, &sm);
    sim_method(a, &sm, o);
    if (!sm.status) {
      a->value = sm.sum.L_final / m.L0;
      int k = snprintf(a->text, sizeof a->text, "%s; L/L0 = %.6g at t = %g", gp_outcome_name(sm.sum.regime), a->value,
                       t_end);
      if (!isnan(sm.sum.oscillation_period) && k > 0)
        snprintf(a->text + k, sizeof a->text - (size_t)k, "; period %.4g, amplitude %s", sm.sum.oscillation_period,
                 gp_amplitude_name(sm.sum.amplitude));
    }
    snprintf(a->reason, sizeof a->reason, "a transient: only the full nonlinear model has it");
  }
  for (int i = 0; i < *n; i++) {
    out[i].regime = (int)g;
    out[i].steady_unstable = steady_unstable;
    if (!out[i].method_name[0])
      snprintf(out[i].method_name, sizeof out[i].method_name, "%.63s", out[i].method);
  }
  return GP_OK;
}
