/*
 * quantities.c - the closed forms as quantities (gp_closed_quantity_*, the
 * entries of the table in src/quantity/): each reads its parameters (marking
 * them used), evaluates a closed form and fills a gp_result with its
 * outputs, the method and its assumptions.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "growphase/gp_closed.h"
#include "growphase/gp_status.h"

#define TRY(expr)                                                                                                      \
  do {                                                                                                                 \
    int st_ = (expr);                                                                                                  \
    if (st_ != GP_OK)                                                                                                  \
      return st_;                                                                                                      \
  } while (0)

static void copy_text(char *dst, size_t n, const char *src) {
  size_t len = strlen(src);
  len = len < n ? len : n - 1;
  memcpy(dst, src, len);
  dst[len] = '\0';
}

static void closed_method(gp_result *r, const char *assumptions) {
  copy_text(r->method, sizeof r->method, "closed form");
  copy_text(r->reason, sizeof r->reason, "an exact expression exists; no discretisation is needed");
  copy_text(r->assumptions, sizeof r->assumptions, assumptions);
}

static int num_or_null(gp_result *r, const char *name, double v) {
  return isnan(v) ? gp_result_null(r, name) : gp_result_num(r, name, v);
}

/* The drive of the one-part model; active drives add a note. */
static int one_part(gp_params *p, gp_model *m, const char *who) {
  TRY(gp_model_from_params(p, m, 1, 0));
  if (m->nparts != 1)
    return gp_error(GP_EINVAL,
                    "%s is for a homogeneous tissue; part parameters (E_l ... L_r0) were given: "
                    "use two_part",
                    who);
  return GP_OK;
}

static int q_regime(gp_params *p, gp_result *r) {
  gp_model m;
  TRY(gp_model_from_params(p, &m, 1, 0));
  if (m.nparts == 1)
    (void)gp_par(p, GP_P_DIM);
  double lo, hi;
  gp_regime g = gp_model_regime(&m, &lo, &hi);
  TRY(gp_result_word(r, "regime", gp_regime_name(g)));
  TRY(gp_result_num(r, "control", m.s / lo));
  TRY(gp_result_num(r, "threshold", lo));
  if (m.nparts == 2)
    TRY(gp_result_num(r, "threshold_upper", hi));
  if (m.drive == GP_DRIVE_ACTIVE)
    TRY(gp_result_num(r, "drive_stress", m.s));
  closed_method(r, m.drive == GP_DRIVE_ACTIVE
                       ? "active model mapped onto the imposed one by s = zeta f(rho0) (exact for the steady "
                         "state at any kappa; for growth, kappa tau >> 1)"
                       : "control s/(d E) (one part) or s/min(E_l, E_r) (two parts)");
  return GP_OK;
}

static int q_steady(gp_params *p, gp_result *r) {
  gp_model m;
  TRY(gp_model_from_params(p, &m, 1, 0));
  if (m.nparts == 1) {
    double lam;
    (void)gp_par(p, GP_P_DIM);
    TRY(gp_model_steady_stretch(&m, 0, &lam));
    TRY(gp_result_num(r, "length_ratio", lam));
    TRY(gp_result_num(r, "length", m.L0 * lam));
    TRY(gp_result_num(r, "strain", m.s / (m.d * m.part[0].E)));
    TRY(gp_result_num(r, "volume_ratio", pow(lam, m.d)));
  } else {
    double ll, lr;
    TRY(gp_model_steady_stretch(&m, 0, &ll));
    TRY(gp_model_steady_stretch(&m, 1, &lr));
    double Ll = m.part[0].L0 * ll, Lr = m.part[1].L0 * lr;
    TRY(gp_result_num(r, "length_ratio", (Ll + Lr) / m.L0));
    TRY(gp_result_num(r, "length", Ll + Lr));
    TRY(gp_result_num(r, "length_l", Ll));
    TRY(gp_result_num(r, "length_r", Lr));
    TRY(gp_result_num(r, "strain_l", m.s / m.part[0].E));
    TRY(gp_result_num(r, "strain_r", m.s / m.part[1].E));
  }
  closed_method(r, "steady state v = 0, rho = rho0 (exact for any kappa); the size is relative to the "
                   "initial configuration");
  return GP_OK;
}

static int q_velocity(gp_params *p, gp_result *r) {
  gp_model m;
  TRY(one_part(p, &m, "velocity"));
  TRY(gp_par_require(p, GP_P_X, "velocity"));
  TRY(gp_par_require(p, GP_P_L, "velocity"));
  double v;
  TRY(gp_closed_velocity(&m.part[0], m.s, gp_par(p, GP_P_X), gp_par(p, GP_P_L), &v));
  TRY(gp_result_num(r, "v", v));
  closed_method(r, m.drive == GP_DRIVE_ACTIVE
                       ? "growing branch u = x; active model with rho = rho0 throughout (the density-gradient "
                         "term of eq. (v_activity) dropped, valid for kappa tau >> 1)"
                       : "growing branch u = x throughout the tissue");
  return GP_OK;
}

static int two_part_eval(gp_params *p, gp_model *m, gp_two_part *tp) {
  TRY(gp_model_from_params(p, m, 1, 1));
  TRY(gp_par_require(p, GP_P_L_L, "two_part"));
  TRY(gp_par_require(p, GP_P_L_R, "two_part"));
  double phi = NAN;
  if (p->given[GP_P_L_L0] && p->given[GP_P_L_R0])
    phi = m->part[0].L0 / m->L0;
  return gp_closed_two_part(&m->part[0], &m->part[1], m->s, gp_par(p, GP_P_L_L), gp_par(p, GP_P_L_R), phi, tp);
}

static int q_growth_rate(gp_params *p, gp_result *r) {
  gp_model m;
  TRY(gp_model_from_params(p, &m, 1, 0));
  if (m.nparts == 2) {
    gp_two_part tp;
    TRY(two_part_eval(p, &m, &tp));
    TRY(gp_result_num(r, "dLdt", tp.dLdt));
    TRY(gp_result_num(r, "dLdt_asymptotic", tp.w_l + tp.w_r));
    closed_method(r, "growing branch u = x in both parts (s > max(E_l, E_r)); asymptote for L_a >> ell_a");
    return GP_OK;
  }
  TRY(gp_par_require(p, GP_P_L, "growth_rate"));
  if (!(m.s > m.part[0].E))
    return gp_error(GP_EDOM,
                    "growth_rate: the growing branch u = x needs s > E (here s = %.17g, E = %.17g); the tissue "
                    "comes to rest: ask for steady (size) or relaxation (rate of approach)",
                    m.s, m.part[0].E);
  double g, a;
  TRY(gp_closed_growth_rate(&m.part[0], m.s, gp_par(p, GP_P_L), &g, &a));
  TRY(gp_result_num(r, "dLdt", g));
  TRY(gp_result_num(r, "dLdt_asymptotic", a));
  closed_method(r, m.drive == GP_DRIVE_ACTIVE
                       ? "growing branch u = x; density held at rho0 (kappa tau >> 1): the O(max d_x rho) "
                         "correction of eq. (growth_rate_1D_activity) is dropped"
                       : "growing branch u = x throughout the tissue; the asymptote needs L >> ell");
  return GP_OK;
}

static int q_growing_length(gp_params *p, gp_result *r) {
  gp_model m;
  TRY(one_part(p, &m, "growing_length"));
  TRY(gp_par_require(p, GP_P_T, "growing_length"));
  double L;
  TRY(gp_closed_growing_length(&m.part[0], m.s, m.L0, gp_par(p, GP_P_T), &L));
  TRY(gp_result_num(r, "L", L));
  closed_method(r, "the growth law dL/dt = 2 w tanh(L/2 ell) integrated exactly; it assumes u = x from t = 0, "
                   "which the real transient from u = 0 does not satisfy");
  return GP_OK;
}

static int q_midpoint(gp_params *p, gp_result *r) {
  gp_model m;
  TRY(one_part(p, &m, "midpoint"));
  TRY(gp_par_require(p, GP_P_L, "midpoint"));
  double k, ls, f;
  TRY(gp_closed_midpoint(&m.part[0], m.s, gp_par(p, GP_P_L), m.L0, &k, &ls, &f));
  TRY(gp_result_num(r, "strain_rate", k));
  TRY(gp_result_num(r, "log_separation", ls));
  TRY(gp_result_num(r, "separation_factor", f));
  closed_method(r, "growing branch u = x; the separation integral assumes the growth law holds from L0 on");
  return GP_OK;
}

static int q_two_part(gp_params *p, gp_result *r) {
  gp_model m;
  gp_two_part tp;
  TRY(two_part_eval(p, &m, &tp));
  TRY(gp_result_num(r, "v_l", tp.v_l));
  TRY(gp_result_num(r, "v_I", tp.v_I));
  TRY(gp_result_num(r, "v_r", tp.v_r));
  TRY(gp_result_num(r, "dLdt", tp.dLdt));
  TRY(gp_result_num(r, "w_l", tp.w_l));
  TRY(gp_result_num(r, "w_r", tp.w_r));
  TRY(gp_result_num(r, "Delta", tp.Delta));
  TRY(num_or_null(r, "fraction_l", tp.fraction_l));
  TRY(num_or_null(r, "fraction_r", tp.fraction_r));
  TRY(gp_result_bool(r, "proportions_valid", tp.valid));
  TRY(num_or_null(r, "proportion_residual", tp.residual));
  TRY(num_or_null(r, "impedance_ratio_to_preserve", tp.z_ratio));
  closed_method(r, "velocities: growing branch u = x in both parts; fractions: L_a >> ell_a, both parts "
                   "growing and -w_l < Delta < w_r (else null)");
  return GP_OK;
}

static int q_fractions(gp_params *p, gp_result *r) {
  gp_model m;
  gp_two_part tp;
  if (!p->given[GP_P_L_L])
    p->v[GP_P_L_L] = 1.0; /* the asymptotic fractions do not depend on the current lengths */
  if (!p->given[GP_P_L_R])
    p->v[GP_P_L_R] = 1.0;
  TRY(two_part_eval(p, &m, &tp));
  p->used[GP_P_L_L] = p->given[GP_P_L_L];
  p->used[GP_P_L_R] = p->given[GP_P_L_R];
  if (!(m.s > m.part[0].E && m.s > m.part[1].E))
    return gp_error(GP_EDOM,
                    "fractions: both parts must grow, s = %.17g > max(E_l, E_r) = %.17g; otherwise at least one "
                    "part comes to rest and its length, not a fraction, is the answer (ask for steady)",
                    m.s, fmax(m.part[0].E, m.part[1].E));
  if (!tp.valid)
    return gp_error(GP_EDOM,
                    "fractions: the interface outruns an edge: need -w_l < Delta < w_r, here w_l = %.17g, "
                    "Delta = %.17g, w_r = %.17g; the softer part consumes the stiffer one and no fixed "
                    "proportions exist",
                    tp.w_l, tp.Delta, tp.w_r);
  TRY(gp_result_num(r, "fraction_l", tp.fraction_l));
  TRY(gp_result_num(r, "fraction_r", tp.fraction_r));
  TRY(gp_result_num(r, "impedance_fraction_l", m.part[1].Z / (m.part[0].Z + m.part[1].Z)));
  TRY(gp_result_num(r, "shift", 2.0 * tp.Delta / (tp.w_l + tp.w_r)));
  closed_method(r, "asymptotic: L_a >> ell_a and a growing interface; at early times the fractions still drift");
  return GP_OK;
}

static int q_mixed(gp_params *p, gp_result *r) {
  gp_model m;
  TRY(gp_model_from_params(p, &m, 1, 1));
  gp_mixed mx;
  TRY(gp_closed_mixed(&m.part[0], &m.part[1], m.s, &mx));
  TRY(gp_result_word(r, "stops", mx.stop ? "right" : "left"));
  TRY(gp_result_num(r, "L_stop", mx.L_stop));
  TRY(gp_result_num(r, "L_stop_drag_free", mx.L_naive));
  TRY(gp_result_num(r, "drift_velocity", mx.V));
  TRY(gp_result_num(r, "w_grow", mx.w_grow));
  closed_method(r,
                "mixed regime; the growing part long against its ell (its interface layer drags the stopped "
                "part at V = (s - E_g)/(Z_g + gamma_a L_a)); quasi-static. Not in the paper: derived in gp_closed.h");
  return GP_OK;
}

static int q_green(gp_params *p, gp_result *r) {
  TRY(gp_par_require(p, GP_P_X, "green"));
  TRY(gp_par_require(p, GP_P_Y, "green"));
  TRY(gp_par_require(p, GP_P_L, "green"));
  double G, I;
  TRY(gp_closed_green(gp_par(p, GP_P_ETA), gp_par(p, GP_P_GAMMA), gp_par(p, GP_P_X), gp_par(p, GP_P_Y),
                      gp_par(p, GP_P_L), &G, &I));
  TRY(gp_result_num(r, "G", G));
  TRY(gp_result_num(r, "integral", I));
  closed_method(r, "Green's function of gamma - eta d_x^2 with d_x G = 0 at x = +-L/2 (S8)");
  return GP_OK;
}

static int q_relaxation(gp_params *p, gp_result *r) {
  gp_model m;
  TRY(one_part(p, &m, "relaxation"));
  TRY(gp_par_require(p, GP_P_N, "relaxation"));
  gp_relaxation o;
  TRY(gp_closed_relaxation(&m.part[0], m.s, m.L0, gp_par(p, GP_P_N), &o));
  TRY(gp_result_num(r, "alpha2", o.alpha2));
  TRY(gp_result_num(r, "rate", o.rate));
  TRY(gp_result_num(r, "eps", o.eps));
  TRY(gp_result_num(r, "eps3_asymptote", o.eps3));
  closed_method(r, m.drive == GP_DRIVE_ACTIVE
                       ? "linear, about the steady state; for the active model this is the kappa -> infinity "
                         "limit (density slaved to rho0): see active_modes for finite kappa"
                       : "linear, about the steady state (small perturbations only)");
  return GP_OK;
}

static int q_regulation(gp_params *p, gp_result *r) {
  TRY(gp_par_require(p, GP_P_RHO, "regulation"));
  double f, df;
  gp_regulation(gp_par(p, GP_P_RHO), gp_par(p, GP_P_RHO_HAT), gp_par(p, GP_P_RHO_S), &f, &df);
  TRY(gp_result_num(r, "f", f));
  TRY(gp_result_num(r, "df", df));
  closed_method(r, "f(rho) = rho (rho_hat - rho)/(rho^2 + rho_s^2), eq. (f_form)");
  return GP_OK;
}

static int q_seth_hill(gp_params *p, gp_result *r) {
  TRY(gp_par_require(p, GP_P_LAMBDA, "seth_hill"));
  TRY(gp_par_require(p, GP_P_M, "seth_hill"));
  double s, t;
  TRY(gp_closed_seth_hill(gp_par(p, GP_P_LAMBDA), gp_par(p, GP_P_M), &s, &t));
  TRY(gp_result_num(r, "strain", s));
  TRY(num_or_null(r, "threshold", t));
  closed_method(r, "Seth-Hill strain (lambda^m - 1)/m; a threshold sigma/E < -1/m exists only for m < 0 (S2)");
  return GP_OK;
}

/* The closed forms as quantities (gp_closed.h); the table behind `growphase eval` is src/quantity/. */
int gp_closed_quantity_regime(gp_params *p, gp_result *r) { return q_regime(p, r); }
int gp_closed_quantity_steady(gp_params *p, gp_result *r) { return q_steady(p, r); }
int gp_closed_quantity_velocity(gp_params *p, gp_result *r) { return q_velocity(p, r); }
int gp_closed_quantity_growth_rate(gp_params *p, gp_result *r) { return q_growth_rate(p, r); }
int gp_closed_quantity_growing_length(gp_params *p, gp_result *r) { return q_growing_length(p, r); }
int gp_closed_quantity_midpoint(gp_params *p, gp_result *r) { return q_midpoint(p, r); }
int gp_closed_quantity_two_part(gp_params *p, gp_result *r) { return q_two_part(p, r); }
int gp_closed_quantity_fractions(gp_params *p, gp_result *r) { return q_fractions(p, r); }
int gp_closed_quantity_mixed(gp_params *p, gp_result *r) { return q_mixed(p, r); }
int gp_closed_quantity_green(gp_params *p, gp_result *r) { return q_green(p, r); }
int gp_closed_quantity_relaxation(gp_params *p, gp_result *r) { return q_relaxation(p, r); }
int gp_closed_quantity_regulation(gp_params *p, gp_result *r) { return q_regulation(p, r); }
int gp_closed_quantity_seth_hill(gp_params *p, gp_result *r) { return q_seth_hill(p, r); }
