/* model.c - drive, parts, regime and steady stretch implied by the parameters. */
#include <math.h>
#include <stdio.h>

#include "growphase/gp_model.h"
#include "growphase/gp_status.h"

void gp_regulation(double rho, double rho_hat, double rho_s, double *f, double *df) {
  /* Scale by m = max(rho, rho_s) so that rho^2 cannot overflow. */
  double m = rho > rho_s ? rho : rho_s;
  double r = rho / m, rs = rho_s / m, h = rho_hat / m;
  double den = r * r + rs * rs; /* in [1, 2] */
  if (f)
    *f = r * (h - r) / den;
  if (df) {
    /* f' = (rho_hat (rho_s^2 - rho^2) - 2 rho rho_s^2)/(rho^2 + rho_s^2)^2 */
    double num = h * (rs - r) * (rs + r) - 2.0 * r * rs * rs;
    *df = num / (den * den) / m;
  }
}

static void fill_part(gp_part *pt, double E, double eta, double gamma, double L0) {
  pt->E = E;
  pt->eta = eta;
  pt->gamma = gamma;
  pt->tau = eta / E;
  pt->ell = sqrt(eta / gamma);
  pt->Z = sqrt(eta * gamma);
  pt->L0 = L0;
}

int gp_model_from_params(gp_params *p, gp_model *m, int need_drive, int force_two) {
  int has_sb = p->given[GP_P_SIGMA_B], has_z = p->given[GP_P_ZETA];
  if (has_sb && has_z)
    return gp_error(GP_EINVAL, "give either sigma_b (imposed-stress model) or zeta (active model), not both");
  if (need_drive && !has_sb && !has_z)
    return gp_error(GP_EINVAL, "no drive: give sigma_b (imposed boundary stress, a finite number) "
                               "or zeta (active-stress strength, a finite number)");
  m->drive = has_sb ? GP_DRIVE_IMPOSED : has_z ? GP_DRIVE_ACTIVE : GP_DRIVE_NONE;
  m->sigma_b = has_sb ? gp_par(p, GP_P_SIGMA_B) : 0.0;
  m->zeta = has_z ? gp_par(p, GP_P_ZETA) : 0.0;
  m->rho_bc = (int)p->v[GP_P_RHO_BC];
  if (m->drive == GP_DRIVE_ACTIVE) {
    m->rho0 = gp_par(p, GP_P_RHO0);
    m->rho_hat = gp_par(p, GP_P_RHO_HAT);
    m->rho_s = gp_par(p, GP_P_RHO_S);
    gp_regulation(m->rho0, m->rho_hat, m->rho_s, &m->f0, &m->df0);
    m->s = m->zeta * m->f0;
  } else {
    m->rho0 = p->v[GP_P_RHO0];
    m->rho_hat = p->v[GP_P_RHO_HAT];
    m->rho_s = p->v[GP_P_RHO_S];
    gp_regulation(m->rho0, m->rho_hat, m->rho_s, &m->f0, &m->df0);
    m->s = m->sigma_b;
  }
  m->kappa = p->v[GP_P_KAPPA];
  m->D = p->v[GP_P_D];

  int two = force_two;
  for (int id = GP_P_E_L; id <= GP_P_L_R0; id++)
    if (p->given[id])
      two = 1;
  m->d = 1;
  if (p->given[GP_P_DIM] || !two)
    m->d = (int)p->v[GP_P_DIM]; /* marked used by the quantities that depend on d */
  if (two && m->d != 1)
    return gp_error(GP_EINVAL, "parameter d = %d: a two-part tissue is one-dimensional, d must be 1", m->d);

  double E = gp_par(p, GP_P_E), eta = gp_par(p, GP_P_ETA), gamma = gp_par(p, GP_P_GAMMA);
  if (!two) {
    m->nparts = 1;
    m->L0 = gp_par(p, GP_P_L0);
    fill_part(&m->part[0], E, eta, gamma, m->L0);
    m->part[1] = m->part[0];
    return GP_OK;
  }
  m->nparts = 2;
  double Ll0, Lr0;
  int hl = p->given[GP_P_L_L0], hr = p->given[GP_P_L_R0];
  if (hl != hr)
    return gp_error(GP_EINVAL, "give both L_l0 and L_r0 (initial part lengths, each > 0), or neither");
  if (hl) {
    Ll0 = gp_par(p, GP_P_L_L0);
    Lr0 = gp_par(p, GP_P_L_R0);
  } else {
    double L0 = gp_par(p, GP_P_L0);
    Ll0 = Lr0 = 0.5 * L0;
  }
  m->L0 = Ll0 + Lr0;
#define PART_VALUE(id, dflt) (p->given[id] ? gp_par(p, id) : (dflt))
  fill_part(&m->part[0], PART_VALUE(GP_P_E_L, E), PART_VALUE(GP_P_ETA_L, eta), PART_VALUE(GP_P_GAMMA_L, gamma), Ll0);
  fill_part(&m->part[1], PART_VALUE(GP_P_E_R, E), PART_VALUE(GP_P_ETA_R, eta), PART_VALUE(GP_P_GAMMA_R, gamma), Lr0);
#undef PART_VALUE
  return GP_OK;
}

const char *gp_regime_name(gp_regime r) {
  switch (r) {
  case GP_REGIME_DETERMINATE:
    return "determinate";
  case GP_REGIME_INDETERMINATE:
    return "indeterminate";
  case GP_REGIME_MIXED:
    return "mixed";
  case GP_REGIME_THRESHOLD:
    return "threshold";
  }
  return "?";
}

gp_regime gp_model_regime(const gp_model *m, double *thr_lo, double *thr_hi) {
  double lo, hi;
  if (m->nparts == 1) {
    lo = hi = m->d * m->part[0].E;
  } else {
    lo = fmin(m->part[0].E, m->part[1].E);
    hi = fmax(m->part[0].E, m->part[1].E);
  }
  if (thr_lo)
    *thr_lo = lo;
  if (thr_hi)
    *thr_hi = hi;
  /* Compare s with d E exactly (fma), not with d E rounded. */
  double glo = m->nparts == 1 ? fma((double)m->d, m->part[0].E, -m->s) : lo - m->s;
  double ghi = m->nparts == 1 ? glo : hi - m->s;
  if (glo == 0 || ghi == 0)
    return GP_REGIME_THRESHOLD;
  if (glo > 0)
    return GP_REGIME_DETERMINATE;
  if (ghi < 0)
    return GP_REGIME_INDETERMINATE;
  return GP_REGIME_MIXED;
}

int gp_model_steady_stretch(const gp_model *m, int a, double *lambda) {
  double dim = m->nparts == 1 ? m->d : 1;
  double Ed = dim * m->part[a].E;
  double gap = fma(dim, m->part[a].E, -m->s); /* d E - s with one rounding */
  if (!(gap > 0))
    return gp_error(GP_EDOM,
                    "no steady state: the drive stress s = %.17g is not below %s%s = %.17g, so the tissue "
                    "grows perennially; ask for growth_rate or growing_length instead",
                    m->s, m->nparts == 1 && m->d > 1 ? "d*" : "", m->nparts == 2 ? (a ? "E_r" : "E_l") : "E", Ed);
  /* lambda* = dE/(dE - s), the gap formed exactly before rounding (fma). */
  *lambda = Ed / gap;
  return GP_OK;
}
