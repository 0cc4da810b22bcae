/*
 * scheme_ark4.c - the accurate scheme's default integrator: the additive
 * Runge-Kutta ARK4(3)6L[2]SA, diffusion implicit, the rest explicit.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "growphase/gp_status.h"
#include "stepper/stepper_impl.h"

/* ---- accurate scheme, ARK4: diffusion implicit, the rest explicit -------- */
/*
 * Additive Runge-Kutta ARK4(3)6L[2]SA of Kennedy & Carpenter, "Additive
 * Runge-Kutta schemes for convection-diffusion-reaction equations", Appl.
 * Numer. Math. 44 (2003) 139-181 (coefficients as in SUNDIALS ARKODE's
 * ARK436L2SA tables): six stages, fourth order with an embedded third-order
 * solution; the implicit tableau is an L-stable, stiffly accurate ESDIRK with
 * gamma = 1/4.  The split of y = [x, c]:
 *   explicit  dx/dt = v(x, c)        (the velocity solve; its rates are bounded
 *                                      by E/(eta lambda), independent of dx)
 *             dc/dt = turnover        (and, at Dirichlet ends, rho_bc dM/dt)
 *   implicit  dc/dt = -K(x) rho       (diffusion, rate 4 D/dx^2: the stiffness)
 * The x part of every stage is explicit, so each implicit stage is linear:
 * (M(x) + h gamma K(x)) rho = r, the SPD tridiagonal system of the paper
 * scheme's backward-Euler diffusion (implicit_diffusion).  Per step: six
 * velocity solves and five diffusion solves; a rejected step reuses the
 * first stage.  Step control: max-norm of the embedded difference against
 * the same absolute tolerance as rk8pd's (1e-3 tol per component),
 * h <- h min(4, max(0.2, 0.9 err^(-1/4))) (Hairer, Norsett & Wanner I, II.4).
 */
#define ARK_S 6
static const double ARK_AE[ARK_S][ARK_S] = {
    {0, 0, 0, 0, 0, 0},
    {1.0 / 2, 0, 0, 0, 0, 0},
    {13861.0 / 62500, 6889.0 / 62500, 0, 0, 0, 0},
    {-116923316275.0 / 2393684061468, -2731218467317.0 / 15368042101831, 9408046702089.0 / 11113171139209, 0, 0, 0},
    {-451086348788.0 / 2902428689909, -2682348792572.0 / 7519795681897, 12662868775082.0 / 11960479115383,
     3355817975965.0 / 11060851509271, 0, 0},
    {647845179188.0 / 3216320057751, 73281519250.0 / 8382639484533, 552539513391.0 / 3454668386233,
     3354512671639.0 / 8306763924573, 4040.0 / 17871, 0}};
static const double ARK_AI[ARK_S][ARK_S] = {
    {0, 0, 0, 0, 0, 0},
    {1.0 / 4, 1.0 / 4, 0, 0, 0, 0},
    {8611.0 / 62500, -1743.0 / 31250, 1.0 / 4, 0, 0, 0},
    {5012029.0 / 34652500, -654441.0 / 2922500, 174375.0 / 388108, 1.0 / 4, 0, 0},
    {15267082809.0 / 155376265600, -71443401.0 / 120774400, 730878875.0 / 902184768, 2285395.0 / 8070912, 1.0 / 4, 0},
    {82889.0 / 524892, 0, 15625.0 / 83664, 69875.0 / 102672, -2260.0 / 8211, 1.0 / 4}};
static const double ARK_B[ARK_S] = {82889.0 / 524892, 0, 15625.0 / 83664, 69875.0 / 102672, -2260.0 / 8211, 1.0 / 4};
static const double ARK_BH[ARK_S] = {4586570599.0 / 29645900160, 0,
                                     178811875.0 / 945068544,    814220225.0 / 1159782912,
                                     -3700637.0 / 11593932,      61727.0 / 225920};
static const double ARK_GAMMA = 1.0 / 4;

int gp_stepper_ark_tableau(const double **ae, const double **ai, const double **b, const double **bh) {
  *ae = &ARK_AE[0][0];
  *ai = &ARK_AI[0][0];
  *b = ARK_B;
  *bh = ARK_BH;
  return ARK_S;
}

/* Rates of stage state (x, c) into kE (2n: velocity, explicit content rate) and kI (n). */
static int ark_rates(gp_stepper *s, const double *x, const double *c, double *kE, double *kI) {
  int n = s->n;
  int f = gp_stp_solve_velocity(s, x, c, kE); /* also the nodal density and f */
  if (f)
    return f;
  if (s->active) {
    gp_stp_density_rate(s, x, c, kE, kE + n, 0);
    gp_stp_diffusion_rate(s, x, kI);
  }
  return 0;
}

/* One trial step of size h from (s->x, s->c): the solution into (xn, cn) and
 * the max-norm of the embedded error over atol into *err.  Returns 0 or a fault. */
static int ark_step(gp_stepper *s, double h, double atol, double *xn, double *cn, double *err) {
  const int n = s->n, cap = s->cap, act = s->active;
  double *kE[ARK_S], *kI[ARK_S];
  for (int i = 0; i < ARK_S; i++) {
    kE[i] = s->ark + (size_t)i * 2 * cap;
    kI[i] = s->ark + (size_t)(2 * ARK_S) * cap + (size_t)i * cap;
  }
  double *Xs = s->ark + (size_t)(3 * ARK_S) * cap, *Cs = Xs + cap;
  if (!s->ark_k0) {
    int f = ark_rates(s, s->x, s->c, kE[0], kI[0]);
    if (f)
      return f;
    s->ark_k0 = 1;
  }
  for (int i = 1; i < ARK_S; i++) {
    /* the stage state, one stage's rates at a time over the nodes (contiguous, vectorised; the
     * zero coefficients skipped) */
    {
      const double a0 = h * ARK_AE[i][0];
      const double *k0 = kE[0];
      for (int q = 0; q < n; q++)
        Xs[q] = s->x[q] + a0 * k0[q];
      for (int j = 1; j < i; j++) {
        const double a = h * ARK_AE[i][j];
        const double *kj = kE[j];
        if (a != 0)
          for (int q = 0; q < n; q++)
            Xs[q] += a * kj[q];
      }
    }
    if (act) {
      const double a0 = h * ARK_AE[i][0], b0 = h * ARK_AI[i][0];
      const double *k0 = kE[0] + n, *l0 = kI[0];
      for (int q = 0; q < n; q++)
        Cs[q] = s->c[q] + a0 * k0[q] + b0 * l0[q];
      for (int j = 1; j < i; j++) {
        const double a = h * ARK_AE[i][j], b = h * ARK_AI[i][j];
        const double *kj = kE[j] + n, *lj = kI[j];
        if (a != 0 || b != 0)
          for (int q = 0; q < n; q++)
            Cs[q] += a * kj[q] + b * lj[q];
      }
    }
    for (int k = 0; k < n - 1; k++)
      if (!(Xs[k + 1] - Xs[k] > 0))
        return isfinite(Xs[k + 1] - Xs[k]) ? 1 : 2;
    if (act) {
      int f = gp_stp_implicit_diffusion(s, Xs, Cs, h * ARK_GAMMA);
      if (f)
        return f;
      s->M_fresh = 1; /* its dual lengths are those of Xs: the velocity solve's nodal density takes them */
    }
    int f = ark_rates(s, Xs, Cs, kE[i], kI[i]);
    if (f)
      return f;
  }
  /* the solution and the embedded difference, as above; the largest |difference| without fmax (a libm
   * call per component), a NaN carried by the sum `bad` instead */
  double emax = 0, bad = 0;
  {
    double *ex = s->w1;
    const double b0 = h * ARK_B[0], e0 = h * (ARK_B[0] - ARK_BH[0]);
    const double *k0 = kE[0];
    for (int q = 0; q < n; q++) {
      xn[q] = s->x[q] + b0 * k0[q];
      ex[q] = e0 * k0[q];
    }
    for (int j = 1; j < ARK_S; j++) {
      const double b = h * ARK_B[j], e = h * (ARK_B[j] - ARK_BH[j]);
      const double *kj = kE[j];
      if (b != 0 || e != 0)
        for (int q = 0; q < n; q++) {
          xn[q] += b * kj[q];
          ex[q] += e * kj[q];
        }
    }
    for (int q = 0; q < n; q++) {
      double a = fabs(ex[q]);
      emax = a > emax ? a : emax;
      bad += ex[q];
    }
  }
  if (act) {
    double *ec = s->w1;
    const double b0 = h * ARK_B[0], e0 = h * (ARK_B[0] - ARK_BH[0]);
    const double *k0 = kE[0] + n, *l0 = kI[0];
    for (int q = 0; q < n; q++) {
      double k = k0[q] + l0[q];
      cn[q] = s->c[q] + b0 * k;
      ec[q] = e0 * k;
    }
    for (int j = 1; j < ARK_S; j++) {
      const double b = h * ARK_B[j], e = h * (ARK_B[j] - ARK_BH[j]);
      const double *kj = kE[j] + n, *lj = kI[j];
      if (b != 0 || e != 0)
        for (int q = 0; q < n; q++) {
          double k = kj[q] + lj[q];
          cn[q] += b * k;
          ec[q] += e * k;
        }
    }
    for (int q = 0; q < n; q++) {
      double a = fabs(ec[q]);
      emax = a > emax ? a : emax;
      bad += ec[q];
    }
  }
  if (!isfinite(bad))
    return 2;
  *err = emax / atol;
  if (!isfinite(*err))
    return 2;
  return gp_stp_check_state(s, xn, act ? cn : s->c);
}

/* Steps until s->t >= tgt; no step goes beyond t_stop (tgt itself when
 * `dense` is 0).  With `dense`, each accepted step also records the end and
 * interface positions and velocities at both of its ends (s->hm_*), for the
 * cubic Hermite interpolation of the output rows (gp_stepper_advance_dense). */
static int ark_advance_to(gp_stepper *s, double tgt, double t_stop, int dense) {
  if (!s->ark) {
    s->ark = malloc((size_t)(3 * ARK_S + 2) * (size_t)s->cap * sizeof(double));
    if (!s->ark)
      return gp_error(GP_ENOMEM, "no memory for the ARK4 stages (%d nodes)", s->cap);
    s->ark_k0 = 0;
  }
  const double hfix = s->tst.h_fixed, atol = gp_stp_atol(s);
  double *kE0 = s->ark, *kI0 = s->ark + (size_t)(2 * ARK_S) * s->cap;
  if (!(s->h > 0))
    s->h = hfix > 0 ? hfix : 1e-3 * gp_stp_min_tau(&s->m);
  double dm0c = NAN; /* the largest element (ratio) of s->x, once computed */
  while (s->t < tgt - 1e-12 * (1.0 + fabs(tgt))) {
    double h = s->h, rest = t_stop - s->t;
    int last = h >= rest;
    if (last)
      h = rest;
    double err = 0;
    int f = ark_step(s, h, atol, s->xo, s->co, &err);
    if (hfix > 0 && f) {
      return gp_error(GP_EUNSTABLE,
                      "the ark4 scheme at the fixed step h = %.3g failed after t = %.9g (last good time): %s", h, s->t,
                      gp_stp_fault_text(f));
    }
    if (f || (hfix == 0 && err > 1.0)) {
      s->rejected++;
      double fac = f ? 0.25 : fmax(0.2, 0.9 * pow(err, -0.25));
      s->h = h * fac;
      if (!(s->h > 1e-14 * (1.0 + fabs(s->t))))
        return gp_error(GP_EUNSTABLE,
                        "the accurate scheme (ark4) failed at t = %.9g (last good time): %s; step size %.3g; the state "
                        "is the last good one",
                        s->t, f ? gp_stp_fault_text(f) : "the error estimate stays above tol", s->h);
      continue;
    }
    /* the largest element against dx, or on adaptive meshes the largest ratio to its allowed size against 1 */
    const int adaptive = s->o.mesh == GP_MESH_ADAPTIVE || s->o.mesh == GP_MESH_ENDS, split = s->o.mesh == GP_MESH_SPLIT;
    const double dref = adaptive ? 1.0 : s->o.dx;
    /* (the state's own value is the last accepted step's end value, or the remeshed mesh's: kept in dm0c) */
    if (isnan(dm0c))
      dm0c = adaptive ? gp_stp_max_ratio(s, s->x) : gp_stp_max_element(s->n, s->x);
    const double dm0 = dm0c, dm1 = adaptive ? gp_stp_max_ratio(s, s->xo) : gp_stp_max_element(s->n, s->xo);
    /* (split meshes: no instant to locate, elements longer than dx are cut after the step) */
    double shorten = hfix > 0 || split ? 1.0 : gp_stp_remesh_shorten(dref, s->remesh_loc, dm0, dm1);
    if (shorten < 1.0) { /* overshot the remeshing size: retake the step shorter */
      s->h = h * shorten;
      s->retaken++;
      continue;
    }
    /* accept */
    if (dense) {
      s->hm_t0 = s->t;
      gp_stp_marks_of(s, s->x, s->hm_x0);
      gp_stp_marks_of(s, kE0, s->hm_v0); /* the first stage's rates: the velocity at the step's start */
    }
    double *t = s->x;
    s->x = s->xo;
    s->xo = t;
    if (s->active) {
      t = s->c;
      s->c = s->co;
      s->co = t;
    }
    s->t = last ? t_stop : s->t + h;
    dm0c = dm1;
    s->steps++;
    s->ark_k0 = 0;
    s->vvalid = 0;
    if (hfix == 0) {
      double fac = err > 0 ? fmin(4.0, fmax(0.2, 0.9 * pow(err, -0.25))) : 4.0;
      /* a step shortened to land on t_stop does not shrink the next one */
      s->h = last ? fmax(s->h, h * fac) : h * fac;
      /* split meshes: the next step ends near the instant the largest element reaches dx (to
       * GP_SPLIT_SLACK), so that the split, at the end of the step that crosses it, comes at an
       * instant set by the solution, not by the output times' cuts (imposed-threshold's L(200) at
       * dx = 0.125 between 1 and 1000 targets: 3.4e-6 without the cap, 1.4e-6 with it; uniform
       * meshes with the located remeshing 1e-8) */
      s->h =
          split ? gp_stp_split_cap(s->h, h, dref, dm0, dm1) : gp_stp_remesh_cap(s->h, h, dref, s->remesh_loc, dm0, dm1);
    }
    if (dense) {
      /* the velocity at the step's end: the next step's first stage, on this mesh */
      f = ark_rates(s, s->x, s->c, kE0, kI0);
      if (f)
        return gp_error(GP_EUNSTABLE, "the accurate scheme's state at t = %.9g has no velocity: %s", s->t,
                        gp_stp_fault_text(f));
      s->ark_k0 = 1;
      s->hm_t1 = s->t;
      gp_stp_marks_of(s, s->x, s->hm_x1);
      gp_stp_marks_of(s, kE0, s->hm_v1);
      s->hm_valid = 1;
    }
    if (split) {
      long r0 = s->remeshes;
      int st = gp_stp_split(s);
      if (s->remeshes != r0) {
        s->ark_k0 = 0;
        dm0c = NAN;
      }
      if (st)
        return st;
    } else if (dm1 > dref) { /* gp_stp_needs_remesh: the largest element (ratio) of the state above dref */
      int st = gp_stp_remesh(s);
      s->ark_k0 = 0;
      if (st)
        return st;
      /* the first step on the new mesh aimed at its remeshing instant too: the largest element (ratio)
       * taken to grow at the relative rate of the step that ended here (without it, that step had no
       * growth to go by and overshot the next remeshing size, and was retaken: once per remeshing) */
      dm0c = adaptive ? gp_stp_max_ratio(s, s->x) : gp_stp_max_element(s->n, s->x);
      if (hfix == 0)
        s->h = gp_stp_remesh_first(s->h, h, dref, s->remesh_loc, dm0, dm1, dm0c);
    }
  }
  return GP_OK;
}

/* With dense output the caller reads the current state's velocity: it is the
 * next step's first stage when that has been computed. */
static int ark_advance(gp_stepper *s, double tgt, double t_stop, int dense) {
  int e = ark_advance_to(s, tgt, t_stop, dense);
  if (dense && s->ark_k0) {
    memcpy(s->v, s->ark, (size_t)s->n * sizeof(double));
    s->vvalid = 1;
  }
  return e;
}

const gp_stepper_type gp_stepper_type_ark4 = {
    .name = "ark4",
    .dense_output = 1,
    .init = NULL,
    .advance = ark_advance,
    .pending_rejected = NULL,
    .free = NULL,
};
