/*
 * quantity.c - the table of quantities behind `growphase eval` and
 * `growphase sweep` (gp_quantity.h): the closed forms (src/closed/), the
 * spectrum quantities (src/spectrum/) and a time-stepper run summarised
 * (src/scene/), with the method options each takes.
 */
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>

#include "growphase/gp_closed.h"
#include "growphase/gp_quantity.h"
#include "growphase/gp_scene.h"
#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"
#include "growphase/gp_stepper.h"

void gp_quantity_opts_init(gp_quantity_opts *o) {
  memset(o, 0, sizeof *o);
  o->tol = NAN;
  o->dt = NAN;
}

/* spectrum: solver, basis N and family, modes K, eigenvalue tolerance. */
static int spectrum_opts(gp_params *p, const gp_quantity_opts *q, gp_result *r) {
  gp_spectrum_opts o;
  gp_spectrum_opts_defaults(&o);
  o.nmodes = 0; /* from n */
  o.nbasis = 0; /* max(64, 2K + 2) */
  if (q->given & GP_QOPT_SOLVER)
    o.solver = q->solver;
  if (q->given & GP_QOPT_BASIS) {
    o.nbasis = q->nbasis;
    o.fixed_basis = 1; /* as spectrum --basis: that N, no exact solver */
  }
  if (q->given & GP_QOPT_FAMILY) {
    o.basis = q->family;
    o.fixed_family = 1; /* as spectrum --family */
  }
  if (q->given & GP_QOPT_MODES)
    o.nmodes = q->nmodes;
  if (q->given & GP_QOPT_TOL)
    o.tol = q->tol;
  return gp_spectrum_quantity_opts(p, &o, r);
}

/* simulation: scheme, its tolerance and integrator (accurate) or time step (paper). */
static int simulation_opts(gp_params *p, const gp_quantity_opts *q, gp_result *r) {
  gp_stepper_opts o;
  gp_stepper_opts_init(&o);
  if (q->given & GP_QOPT_SCHEME)
    o.scheme = q->scheme;
  if (q->given & GP_QOPT_TOL)
    o.tol = q->tol;
  if (q->given & GP_QOPT_INTEGRATOR)
    o.integrator = q->integrator;
  if (q->given & GP_QOPT_DT)
    o.dt = q->dt;
  return gp_scene_simulation_quantity_opts(p, &o, r);
}

#define SPECTRUM_QOPTS (GP_QOPT_SOLVER | GP_QOPT_BASIS | GP_QOPT_FAMILY | GP_QOPT_MODES | GP_QOPT_TOL)
#define SIMULATION_QOPTS (GP_QOPT_SCHEME | GP_QOPT_TOL | GP_QOPT_INTEGRATOR | GP_QOPT_DT)

static const gp_quantity gp_quantities[] = {
    {"regime", "phase of the tissue and its control parameter",
     "sigma_b | zeta (+rho0, rho_hat, rho_s), E, d; or E_l, E_r",
     "regime, control, threshold[, threshold_upper, drive_stress]", gp_closed_quantity_regime, 0, NULL, 0},
    {"steady", "steady-state size (error where none exists)", "as regime, L0; two parts: L_l0, L_r0",
     "length_ratio, length, strain, volume_ratio | length_l, length_r, strain_l, strain_r", gp_closed_quantity_steady,
     0, NULL, 0},
    {"velocity", "v*(x) on the growing branch", "drive, E, eta, gamma, x, L", "v", gp_closed_quantity_velocity, 0, NULL,
     0},
    {"growth_rate", "dL/dt on the growing branch", "drive, E, eta, gamma, L (two parts: L_l, L_r)",
     "dLdt, dLdt_asymptotic", gp_closed_quantity_growth_rate, 0, NULL, 0},
    {"growing_length", "L(t) solving dL/dt = 2 w tanh(L/2 ell)", "drive, E, eta, gamma, L0, t", "L",
     gp_closed_quantity_growing_length, 0, NULL, 0},
    {"midpoint", "strain rate at the midpoint and total separation", "drive, E, eta, gamma, L, L0",
     "strain_rate, log_separation, separation_factor", gp_closed_quantity_midpoint, 0, NULL, 0},
    {"two_part", "two-part velocities (3x3 matrix of S5) and fractions (S6)",
     "drive, E_l, E_r, eta_l, eta_r, gamma_l, gamma_r, L_l, L_r[, L_l0, L_r0]",
     "v_l, v_I, v_r, dLdt, w_l, w_r, Delta, fraction_l, fraction_r, proportions_valid, proportion_residual, "
     "impedance_ratio_to_preserve",
     gp_closed_quantity_two_part, 0, NULL, 0},
    {"fractions", "asymptotic length fractions (error outside -w_l < Delta < w_r)",
     "drive, E_l, E_r, eta_l, eta_r, gamma_l, gamma_r", "fraction_l, fraction_r, impedance_fraction_l, shift",
     gp_closed_quantity_fractions, 0, NULL, 0},
    {"mixed", "mixed regime: length of the part that stops, under the growing part's drag",
     "drive, E_l, E_r, eta_l, eta_r, gamma_l, gamma_r, L_l0, L_r0",
     "stops, L_stop, L_stop_drag_free, drift_velocity, w_grow", gp_closed_quantity_mixed, 0, NULL, 0},
    {"green", "Green's function of gamma - eta d_x^2, no-flux ends", "eta, gamma, x, y, L", "G, integral",
     gp_closed_quantity_green, 0, NULL, 0},
    {"relaxation", "linear relaxation rate of mode n", "drive, E, eta, gamma, L0, n",
     "alpha2, rate, eps, eps3_asymptote", gp_closed_quantity_relaxation, 0, NULL, 0},
    {"active_modes", "exact 2x2 eigenvalues of the active model, rho_bc = rho0, modes 1..n",
     "zeta, rho0, rho_hat, rho_s, kappa, D, E, eta, gamma, L0, n",
     "mu_re, mu_im (arrays of 2n: two eigenvalues per mode), stable, oscillatory", gp_spectrum_active_modes_quantity, 0,
     NULL, 0},
    {"simulation", "the time-stepper to t (paper scheme), summarised, closed forms beside",
     "drive, E, eta, gamma, L0, kappa, D, rho_bc, part parameters, t (end time)",
     "outcome, control, kappa_tau, L_ratio, rate_scaled, L_ratio_closed, rate_scaled_closed, relaxation_rate, "
     "oscillation_period, steps",
     gp_scene_simulation_quantity, 0, simulation_opts, SIMULATION_QOPTS},
    {"regulation", "regulation function f and f'", "rho, rho_hat, rho_s", "f, df", gp_closed_quantity_regulation, 0,
     NULL, 0},
    {"seth_hill", "Seth-Hill strain and its threshold", "lambda, m", "strain, threshold", gp_closed_quantity_seth_hill,
     0, NULL, 0},
    {"spectrum", "the K least-stable eigenvalues about the steady state (Galerkin, drift-checked)",
     "model parameters, n = K (default 6)",
     "mu1_re, mu1_im, ..., stable, oscillatory, neutral_modes, unresolved, solver", gp_spectrum_quantity,
     GP_QUANTITY_SERIAL, spectrum_opts, SPECTRUM_QOPTS},
};

int gp_quantity_count(void) { return (int)(sizeof gp_quantities / sizeof gp_quantities[0]); }

const gp_quantity *gp_quantity_at(int i) {
  if (i < 0 || i >= gp_quantity_count())
    return NULL;
  return &gp_quantities[i];
}

const gp_quantity *gp_quantity_lookup(const char *name) {
  for (int i = 0; i < gp_quantity_count(); i++)
    if (strcmp(gp_quantities[i].name, name) == 0)
      return &gp_quantities[i];
  return NULL;
}

static char gp_quantity_names_buf[512];
static pthread_once_t gp_quantity_names_once = PTHREAD_ONCE_INIT;
static void gp_quantity_names_fill(void) { /* once: callers in several threads (sweep --jobs, Python) see it whole */
  size_t off = 0;
  for (int i = 0; i < gp_quantity_count(); i++)
    off += (size_t)snprintf(gp_quantity_names_buf + off, sizeof gp_quantity_names_buf - off, "%s%s", i ? ", " : "",
                            gp_quantities[i].name);
}

const char *gp_quantity_names(void) {
  pthread_once(&gp_quantity_names_once, gp_quantity_names_fill);
  return gp_quantity_names_buf;
}

/* The option of each GP_QOPT_* bit, as the CLI spells it. */
static const char *const qopt_names[] = {"--solver", "--basis",  "--family",     "--modes",
                                         "--tol",    "--scheme", "--integrator", "--dt"};

int gp_quantity_eval(const gp_quantity *q, gp_params *p, const gp_quantity_opts *o, gp_result *r) {
  if (!o || o->given == 0)
    return q->eval(p, r);
  unsigned bad = o->given & ~q->opts;
  for (int k = 0; bad && k < (int)(sizeof qopt_names / sizeof qopt_names[0]); k++)
    if (bad & (1u << k))
      return gp_error(GP_EINVAL, "%s: the method option %s does not apply to this quantity", q->name, qopt_names[k]);
  if (bad || !q->eval_opts)
    return gp_error(GP_EINVAL, "%s: takes no method options", q->name);
  return q->eval_opts(p, o, r);
}
