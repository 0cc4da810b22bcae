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

/* ---- domains: what each quantity assumes; a request outside it is GP_EDOM naming the assumption that fails
 * and what answers instead ---- */
static const struct {
  const char *name, *domain;
} gp_domains[] = {
    {"regime", "any drive stress s and moduli E > 0"},
    {"steady", "a uniform steady state: s < d E (one part) or s < min(E_l, E_r); active: rho = rho0 throughout "
               "(rho_bc = rho0 or neumann, or D = 0)"},
    {"velocity", "the growing branch: one part, s > E, L > 0, |x| <= L/2; active: rho = rho0 throughout (rho_bc "
                 "!= zero or D = 0)"},
    {"growth_rate", "the growing branch: s > E, L > 0 (one part) or s > max(E_l, E_r), L_l, L_r > 0 (two parts); "
                    "active: rho = rho0 throughout (rho_bc != zero or D = 0)"},
    {"growing_length", "the growing branch: one part, s > E, L0 > 0, t >= 0; active: rho = rho0 throughout"},
    {"midpoint", "the growing branch: one part, s > E, L, L0 > 0; active: rho = rho0 throughout"},
    {"two_part", "both parts on the growing branch: s > max(E_l, E_r), L_l, L_r > 0; fractions also need "
                 "-w_l < Delta < w_r (else null)"},
    {"fractions", "both parts growing, s > max(E_l, E_r), and -w_l < Delta < w_r"},
    {"mixed", "the mixed regime: min(E_l, E_r) < s < max(E_l, E_r)"},
    {"green", "eta, gamma > 0, L > 0, |x|, |y| <= L/2"},
    {"relaxation", "a steady state to relax to: one part, s < E, L0 > 0; active: rho = rho0 throughout"},
    {"active_modes", "the active model, one part, rho_bc = rho0, a uniform steady state (s < E)"},
    {"simulation", "one-dimensional tissues, t > 0"},
    {"regulation", "rho >= 0"},
    {"seth_hill", "lambda > 0"},
    {"spectrum", "a uniform steady state (s below every threshold; active: rho_bc != zero or D = 0)"},
};

const char *gp_closed_domain(const char *quantity) {
  for (size_t i = 0; i < sizeof gp_domains / sizeof gp_domains[0]; i++)
    if (strcmp(gp_domains[i].name, quantity) == 0)
      return gp_domains[i].domain;
  return NULL;
}

/* Append src to dst[n] (truncated, terminated), returning the new length: snprintf's "%s" without its
 * formatting cost, which profile and sweep pay at every point. */
static size_t put_text(char *dst, size_t n, size_t at, const char *src) {
  size_t len = strlen(src);
  if (at + len >= n)
    len = at < n ? n - 1 - at : 0;
  memcpy(dst + at, src, len);
  dst[at + len] = '\0';
  return at + len;
}

static void closed_method(gp_result *r, const char *assumptions) {
  put_text(r->method, sizeof r->method, 0, "closed form");
  put_text(r->reason, sizeof r->reason, 0, "an exact expression exists; no discretisation is needed");
  size_t at = put_text(r->assumptions, sizeof r->assumptions, 0, assumptions);
  const char *dom = gp_closed_domain(r->quantity);
  if (dom)
    put_text(r->assumptions, sizeof r->assumptions, put_text(r->assumptions, sizeof r->assumptions, at, "; domain: "),
             dom);
}

/* The active model's closed forms hold the density at rho0; with rho = 0 at the ends and diffusion it is not:
 * no uniform state, and only the time-stepper answers. */
static int uniform_density(gp_params *p, const gp_model *m, const char *who) {
  if (m->drive != GP_DRIVE_ACTIVE)
    return GP_OK;
  (void)gp_par(p, GP_P_RHO_BC);
  (void)gp_par(p, GP_P_D);
  if (m->D > 0 && m->rho_bc == GP_RHO_BC_ZERO)
    return gp_error(GP_EDOM,
                    "%s: assumes rho = rho0 throughout, but rho_bc = zero with D = %.17g > 0 holds the density at 0 "
                    "at the ends: there is no uniform state; use simulate (the full model), or rho_bc = rho0",
                    who, m->D);
  return GP_OK;
}

/* One part on the growing branch u = x: s > E. */
static int growing_one(const gp_model *m, const char *who) {
  if (m->s > m->part[0].E)
    return GP_OK;
  if (m->s == m->part[0].E)
    return gp_error(GP_EDOM,
                    "%s: the growing branch u = x needs s > E; at the threshold s = E = %.17g it does not hold (L "
                    "grows sublinearly): use simulate",
                    who, m->part[0].E);
  return gp_error(GP_EDOM,
                  "%s: the growing branch u = x needs s > E (here s = %.17g < E = %.17g): the tissue comes to rest; "
                  "ask for steady (its size) or relaxation (its rate of approach)",
                  who, m->s, m->part[0].E);
}

/* Both parts on the growing branch: s > max(E_l, E_r). */
static int growing_two(const gp_model *m, const char *who) {
  double lo = fmin(m->part[0].E, m->part[1].E), hi = fmax(m->part[0].E, m->part[1].E);
  if (m->s > hi)
    return GP_OK;
  if (m->s > lo && m->s < hi)
    return gp_error(GP_EDOM,
                    "%s: the growing branch u = x in both parts needs s > max(E_l, E_r) = %.17g (here s = %.17g): "
                    "the %s part stops (mixed regime); ask for mixed",
                    who, hi, m->s, m->part[0].E > m->s ? "left" : "right");
  return gp_error(GP_EDOM,
                  "%s: the growing branch u = x in both parts needs s > max(E_l, E_r) = %.17g (here s = %.17g): %s; "
                  "ask for steady",
                  who, hi, m->s,
                  m->s == hi ? "at the threshold s = max(E_l, E_r) no closed form holds (use simulate)"
                             : "both parts come to rest");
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
  TRY(uniform_density(p, &m, "steady"));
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
  TRY(uniform_density(p, &m, "velocity"));
  TRY(growing_one(&m, "velocity"));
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

static int two_part_eval(gp_params *p, gp_model *m, gp_two_part *tp, const char *who) {
  TRY(gp_model_from_params(p, m, 1, 1));
  TRY(uniform_density(p, m, who));
  if (strcmp(who, "fractions") != 0) /* fractions says its own */
    TRY(growing_two(m, who));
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
    TRY(two_part_eval(p, &m, &tp, "growth_rate"));
    TRY(gp_result_num(r, "dLdt", tp.dLdt));
    TRY(gp_result_num(r, "dLdt_asymptotic", tp.w_l + tp.w_r));
    closed_method(r, "growing branch u = x in both parts (s > max(E_l, E_r)); asymptote for L_a >> ell_a");
    return GP_OK;
  }
  TRY(gp_par_require(p, GP_P_L, "growth_rate"));
  TRY(uniform_density(p, &m, "growth_rate"));
  TRY(growing_one(&m, "growth_rate"));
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
  TRY(uniform_density(p, &m, "growing_length"));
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
  TRY(uniform_density(p, &m, "midpoint"));
  TRY(growing_one(&m, "midpoint"));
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
  TRY(two_part_eval(p, &m, &tp, "two_part"));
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
  TRY(two_part_eval(p, &m, &tp, "fractions"));
  p->used[GP_P_L_L] = p->given[GP_P_L_L];
  p->used[GP_P_L_R] = p->given[GP_P_L_R];
  if (!(m.s > m.part[0].E && m.s > m.part[1].E))
    return gp_error(GP_EDOM,
                    "fractions: both parts must grow, s > max(E_l, E_r) (here s = %.17g, max(E_l, E_r) = %.17g); "
                    "otherwise at least one part comes to rest and its length, not a fraction, is the answer (ask "
                    "for mixed or steady)",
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
  TRY(uniform_density(p, &m, "mixed"));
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
  TRY(uniform_density(p, &m, "relaxation"));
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
