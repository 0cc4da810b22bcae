/*
 * stepper.c - the full 1-D model on a P1 mesh whose nodes are material points.
 *
 * Method: updated-Lagrangian P1 finite elements (Belytschko, Liu & Moran,
 * "Nonlinear Finite Elements for Continua and Structures", Wiley 2000, ch. 4),
 * as in the paper's Sec. S8, written in the material coordinate X.
 *
 * Derivation (confirms MODEL.md).  With x(X,t), lambda = d_X x and u = x - X,
 * d_x u = 1 - 1/lambda and d_x v = d_t lambda/lambda, so the paper's stress
 * sigma = E d_x u + eta d_x v - zeta f(rho) is
 *   sigma = E (1 - 1/lambda) + (eta/lambda) d_X v - zeta f(rho),
 * and d_x sigma = gamma v is d_X sigma = gamma lambda v.  Weak form with the
 * stress condition sigma = sb at both ends (natural):
 *   int (eta/lambda) v_X w_X + int gamma lambda v w
 *     = sb (w(X_r) - w(X_l)) - int [E (1 - 1/lambda) - zeta f] w_X   for all w.
 * With P1 v and lambda constant per element (nodes are material points, so
 * lambda_e = (x_{e+1} - x_e)/(X_{e+1} - X_e) exactly) this is one symmetric
 * positive-definite tridiagonal system per velocity evaluation, solved by
 * one fused assemble-and-eliminate sweep (solve_velocity_fused; LDL^T without
 * pivoting, stable for SPD) or, with the test knob lapack (stepper_test.h), assembled and solved by
 * LAPACK dptsv: bench_stepper measures the fused sweep 1.7-2x faster in
 * node-steps per second (no calls, one pass forward and one back instead of
 * assembly, dpttrf, dpttrs, update, check and remesh-test passes).
 * The friction term uses the consistent mass gamma lambda h [2 1; 1 2]/6, as
 * FEniCS would; the active stress per element is the mean of nodal f.
 * On the paper's moving mesh, u_i = x_i - X_i at every node, so its Eulerian
 * P1 form on the current mesh is this same discrete system.
 *
 * Density: D_t rho = -rho d_x v + kappa rho (1 - rho/rho0) + D d_x^2 rho is,
 * at fixed X, d_t(rho lambda) = lambda kappa rho (1 - rho/rho0) + D d_X((1/lambda) d_X rho).
 * Discretised with a lumped (row-sum) mass: node i carries the cell content
 * c_i = rho_i M_i of its dual cell M_i = (x_{i+1} - x_{i-1})/2, so dilution by
 * the motion is exact (c_i is constant without turnover and diffusion: cell
 * number is conserved to rounding, and rho stays positive), and diffusion is
 * the P1 stiffness with flux D (rho_{e+1} - rho_e)/(x_{e+1} - x_e).  With D > 0
 * and rho_bc = rho0 or zero the end nodes hold rho = rho_bc; with D = 0 the
 * density needs no boundary condition and none is imposed.
 *
 * Paper scheme: forward Euler for the positions and the turnover, backward
 * Euler for the diffusion (see gp_stepper_dt_limit for why it must be), and
 * remeshing of each part to a uniform mesh (X and rho interpolated linearly,
 * ends and interface kept) once an element exceeds dx.
 *
 * This file is the driver (options, workspace, initial mesh, the scheme type
 * chosen from the options, advance/get/fields); the mesh, the kernels and
 * each scheme have files of their own (the list in stepper_impl.h).
 */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "growphase/gp_status.h"
#include "stepper/stepper_impl.h"

void gp_stepper_test_opts_init(gp_stepper_test_opts *t) { memset(t, 0, sizeof *t); }

double gp_stp_atol(const gp_stepper *s) { return 1e-3 * s->o.tol * (s->tst.atol_scale > 0 ? s->tst.atol_scale : 1.0); }

void gp_stepper_opts_init(gp_stepper_opts *o) {
  memset(o, 0, sizeof *o);
  o->scheme = GP_SCHEME_PAPER;
  o->dt = NAN;
  o->dx = NAN;
  o->tol = NAN;
  o->t_end = NAN;
  o->every = NAN;
  o->lambda_init = 1.0;
}

gp_stepper *gp_stepper_alloc(int max_nodes) {
  if (max_nodes < 3)
    return NULL;
  gp_stepper *s = calloc(1, sizeof *s);
  if (!s)
    return NULL;
  size_t n = (size_t)max_nodes;
  s->cap = max_nodes;
  double **arr[] = {&s->X, &s->x,  &s->c,  &s->v,  &s->rho, &s->fn, &s->M,  &s->d, &s->e,
                    &s->b, &s->xo, &s->co, &s->w1, &s->w2,  &s->lf, &s->zf, &s->ha};
  for (size_t k = 0; k < sizeof arr / sizeof arr[0]; k++) {
    *arr[k] = malloc(n * sizeof(double));
    if (!*arr[k]) {
      gp_stepper_free(s);
      return NULL;
    }
  }
  s->y = malloc(2 * n * sizeof(double));
  if (!s->y) {
    gp_stepper_free(s);
    return NULL;
  }
  return s;
}

void gp_stepper_free(gp_stepper *s) {
  if (!s)
    return;
  if (s->type && s->type->free)
    s->type->free(s);
  free(s->X);
  free(s->x);
  free(s->c);
  free(s->v);
  free(s->rho);
  free(s->fn);
  free(s->M);
  free(s->d);
  free(s->e);
  free(s->b);
  free(s->xo);
  free(s->co);
  free(s->w1);
  free(s->w2);
  free(s->lf);
  free(s->zf);
  free(s->ha);
  free(s->y);
  free(s->ark);
  free(s);
}

const char *gp_integrator_name(gp_integrator i) {
  switch (i) {
  case GP_INTEGRATOR_AUTO:
    return "auto";
  case GP_INTEGRATOR_RK8PD:
    return "rk8pd";
  case GP_INTEGRATOR_ARK4:
    return "ark4";
  case GP_INTEGRATOR_ARKODE:
    return "arkode";
  }
  return "unknown";
}

int gp_integrator_parse(const char *name) {
  for (int i = GP_INTEGRATOR_AUTO; i <= GP_INTEGRATOR_ARKODE; i++)
    if (name && strcmp(name, gp_integrator_name((gp_integrator)i)) == 0)
      return i;
  return -1;
}

const char *gp_mesh_name(gp_mesh m) {
  switch (m) {
  case GP_MESH_AUTO:
    return "auto";
  case GP_MESH_UNIFORM:
    return "uniform";
  case GP_MESH_ADAPTIVE:
    return "adaptive";
  case GP_MESH_SPLIT:
    return "split";
  case GP_MESH_ENDS:
    return "ends";
  }
  return "unknown";
}

int gp_mesh_parse(const char *name) {
  for (int i = GP_MESH_AUTO; i <= GP_MESH_ENDS; i++)
    if (name && strcmp(name, gp_mesh_name((gp_mesh)i)) == 0)
      return i;
  return -1;
}

const gp_stepper_opts *gp_stepper_options(const gp_stepper *s) { return &s->o; }

double gp_stp_min_tau(const gp_model *m) {
  double t = m->part[0].tau;
  if (m->nparts == 2 && m->part[1].tau < t)
    t = m->part[1].tau;
  return t;
}
static double min_ell(const gp_model *m) {
  double l = m->part[0].ell;
  if (m->nparts == 2 && m->part[1].ell < l)
    l = m->part[1].ell;
  return l;
}

/* ark4's remeshing window (mesh.c, gp_stp_remesh_shorten): the largest element is let reach
 * dx (1 + loc) with loc = 10 tol/ell in [GP_REMESH_LOCATE, 1e-2], not GP_REMESH_LOCATE = 1e-4 at every
 * tol.  Where the remeshing happens inside the window moves L (the transfer error depends on the
 * instant): imposed-threshold to t = 200 at dx = 0.125, one output time against 1000, moved by 6e-5
 * with loc = 1e-2 (ctest -R stepper.ark holds it to 1e-6 at tol 1e-7, where loc is 1e-4); the
 * window therefore scales with tol.  A wider window lets the steps run past the remeshing instant
 * less often retaken: sigma_b=3 eta=4 to t = 100 at tol 1e-3 (loc 5e-3) took 714 steps and 189
 * retakes per level at 1e-4, 257 and none at 1e-2 (same L to 4e-7). */
double gp_stp_remesh_window(const gp_stepper_opts *o, const gp_model *m) {
  double w = 10.0 * o->tol / min_ell(m);
  return w > 1e-2 ? 1e-2 : w < GP_REMESH_LOCATE ? GP_REMESH_LOCATE : w;
}

double gp_stepper_dt_limit_term(gp_stepper *s, gp_dt_term *term) {
  /* Forward Euler is stable while dt * (largest decay rate) <= 2.  The rates:
   *  - viscous relaxation: the generalised eigenvalues of K_E q = mu (M + K_eta) q
   *    are bounded by max_e E/(eta lambda_e) (element by element K_E/K_eta =
   *    E/(eta lambda), M >= 0), independent of dx: limit 2 tau lambda_min.
   *  - turnover kappa |1 - 2 rho/rho0|; activity rho zeta |f'(rho)|/eta (the
   *    density response of the active stress at high wavenumber);
   *  - explicit diffusion with the lumped mass: 4 D/dx_min^2 (D dt/dx^2 <= 1/2;
   *    with the consistent mass FEniCS uses it would be 12 D/dx^2, 1/6).
   * The bound adds the rates, so it is sufficient, and sharp when one dominates. */
  double rv = 0, rt = 0, ra = 0, rd = 0, dxmin = INFINITY;
  for (int k = 0; k < s->n - 1; k++) {
    const gp_part *p = &s->m.part[k < s->nel_l ? 0 : 1];
    double dxe = s->x[k + 1] - s->x[k];
    double lam = dxe / (s->X[k + 1] - s->X[k]);
    double r = p->E / (p->eta * lam);
    if (r > rv)
      rv = r;
    if (dxe < dxmin)
      dxmin = dxe;
  }
  if (s->active) {
    double etamin = s->m.part[0].eta;
    if (s->m.nparts == 2 && s->m.part[1].eta < etamin)
      etamin = s->m.part[1].eta;
    if (s->vvalid == 0)
      gp_stp_nodal_density(s, s->x, s->c);
    for (int i = 0; i < s->n; i++) {
      double df;
      gp_regulation(s->rho[i], s->m.rho_hat, s->m.rho_s, NULL, &df);
      double r = s->rho[i] * fabs(s->m.zeta * df) / etamin;
      if (r > ra)
        ra = r;
      r = s->m.kappa * fabs(1.0 - 2.0 * s->rho[i] / s->m.rho0);
      if (r > rt)
        rt = r;
    }
    if (s->tst.explicit_diffusion && s->m.D > 0)
      rd = 4.0 * s->m.D / (dxmin * dxmin);
  }
  double tot = rv + rt + ra + rd;
  if (term) {
    *term = GP_DT_VISCOUS;
    double big = rv;
    if (rd > big) {
      big = rd;
      *term = GP_DT_DIFFUSION;
    }
    if (ra > big) {
      big = ra;
      *term = GP_DT_ACTIVITY;
    }
    if (rt > big)
      *term = GP_DT_TURNOVER;
  }
  return tot > 0 ? 2.0 / tot : INFINITY;
}

const char *gp_dt_term_name(gp_dt_term t) {
  static const char *const names[] = {"viscous relaxation", "explicit diffusion", "activity", "turnover"};
  return (unsigned)t < sizeof names / sizeof names[0] ? names[t] : "unknown";
}

double gp_stepper_dt_limit(gp_stepper *s, const char **which) {
  static const char *const text[] = {"viscous relaxation (dt <= 2 tau lambda_min)",
                                     "explicit diffusion (D dt/dx^2 <= 1/2)",
                                     "activity (dt <= 2 eta/(rho zeta |f'(rho)|))", "turnover (dt <= 2/kappa)"};
  gp_dt_term t;
  double lim = gp_stepper_dt_limit_term(s, &t);
  if (which)
    *which = text[t];
  return lim;
}

int gp_stepper_nodes_needed(const gp_model *m, const gp_stepper_opts *o, long *nodes) {
  double dx = isnan(o->dx) ? 5e-2 * min_ell(m) : o->dx;
  double T = isfinite(o->t_end) ? o->t_end : 0.0;
  /* Largest length: the steady length (x2 for transients), or linear growth at
   * a speed bounded by the excess drive over the smallest impedance. */
  double Zmin = m->part[0].Z, Emin = m->part[0].E;
  if (m->nparts == 2) {
    Zmin = fmin(Zmin, m->part[1].Z);
    Emin = fmin(Emin, m->part[1].E);
  }
  double drive = fabs(m->sigma_b);
  if (m->drive == GP_DRIVE_ACTIVE) {
    /* |f| <= |rho_hat|/(2 rho_s) + 1 bounds the active stress */
    drive = fabs(m->zeta) * (m->rho_hat / (2.0 * m->rho_s) + 1.0);
  }
  double speed = 2.0 * fmax(drive - 0.5 * Emin, 0.0) / Zmin + 0.05 * m->L0 / gp_stp_min_tau(m);
  double Lmax = 4.0 * m->L0 * fmax(1.0, o->lambda_init) + speed * T;
  double need = Lmax * GP_BUILD_RATIO / dx * (o->scheme == GP_SCHEME_ACCURATE ? 2.0 : 1.0) + 16;
  if (need > 2e8)
    return gp_error(GP_ENOMEM, "the run could need %.3g nodes (L up to %.3g at dx = %.3g); shorten t_end or raise dx",
                    need, Lmax, dx);
  *nodes = (long)need;
  return GP_OK;
}

/* The scheme type of the (resolved) options. */
static const gp_stepper_type *type_of(const gp_stepper_opts *o) {
  if (o->scheme == GP_SCHEME_PAPER)
    return &gp_stepper_type_paper;
  switch (o->integrator) {
  case GP_INTEGRATOR_RK8PD:
    return &gp_stepper_type_rk8pd;
  case GP_INTEGRATOR_ARKODE:
    return &gp_stepper_type_arkode;
  default:
    return &gp_stepper_type_ark4;
  }
}

int gp_stepper_init_test(gp_stepper *s, const gp_model *m, const gp_stepper_opts *o, const gp_stepper_test_opts *t) {
  if (t)
    s->tst = *t;
  else
    gp_stepper_test_opts_init(&s->tst);
  if (m->drive == GP_DRIVE_NONE)
    return gp_error(GP_EINVAL, "no drive: give sigma_b (imposed boundary stress) or zeta (active-stress strength)");
  s->m = *m;
  s->o = *o;
  gp_stepper_opts *op = &s->o;
  if (!(op->t_end > 0) || !isfinite(op->t_end))
    return gp_error(GP_EINVAL, "t_end = %g must be a finite number > 0", op->t_end);
  if (!(op->lambda_init > 0) || !isfinite(op->lambda_init))
    return gp_error(GP_EINVAL, "lambda_init = %g must be > 0", op->lambda_init);
  if (isnan(op->tol))
    op->tol = 1e-6 * m->L0;
  if (!(op->tol > 0))
    return gp_error(GP_EINVAL, "--tol %g must be > 0", op->tol);
  if (isnan(op->dt))
    op->dt = 1e-2 * gp_stp_min_tau(m);
  if (!(op->dt > 0) || !isfinite(op->dt))
    return gp_error(GP_EINVAL, "--dt %g must be a finite number > 0", op->dt);
  if (isnan(op->dx))
    op->dx = 5e-2 * min_ell(m);
  if (!(op->dx > 0) || !isfinite(op->dx))
    return gp_error(GP_EINVAL, "--dx %g must be a finite number > 0", op->dx);
  if (isnan(op->every))
    op->every = op->t_end / 1000.0;
  if (!(op->every > 0))
    return gp_error(GP_EINVAL, "--every %g must be > 0", op->every);
  if (op->integrator < GP_INTEGRATOR_AUTO || op->integrator > GP_INTEGRATOR_ARKODE)
    return gp_error(GP_EINVAL, "integrator %d: one of auto, rk8pd, ark4, arkode", (int)op->integrator);
  /* ark4 by default: implicit diffusion, and dense output (its rows need no
   * step to end on them); rk8pd is kept as the independent check and for
   * few outputs at tight tolerances (bench_stepper: 3-15x slower than ark4 on
   * the reference scenes at the default 1000 rows, similar at 20 rows) */
  if (op->integrator == GP_INTEGRATOR_AUTO)
    op->integrator = GP_INTEGRATOR_ARK4;
  s->remesh_loc = op->integrator == GP_INTEGRATOR_ARK4 ? gp_stp_remesh_window(op, m) : GP_REMESH_LOCATE;
  const double h_fixed = s->tst.h_fixed;
  if (!(h_fixed >= 0) || !isfinite(h_fixed))
    return gp_error(GP_EINVAL, "h_fixed = %g must be a finite number >= 0 (0: adaptive steps)", h_fixed);
  if (op->mesh < GP_MESH_AUTO || op->mesh > GP_MESH_ENDS)
    return gp_error(GP_EINVAL, "mesh %d: one of auto, uniform, adaptive, split, ends", (int)op->mesh);
  /* uniform meshes by default.  Split meshes take 3.2x fewer velocity solves on sigma_b=3 eta=4
   * (no step retaken to land on a remeshing), but their L depends on where the output times cut
   * the steps by 1.4e-6 on imposed-threshold at dx = 0.125 (uniform: 1e-8), and with the density
   * they lose: S2's tissue flows through its pattern, so a split mesh merges and splits at almost
   * every step and each change starts a fast diffusive transient that the step control rejects.
   * Adaptive meshes are faster on some scenes (bench/bench_stepper_mesh.py) but their L depends on
   * the remeshing instants at the level of the coarse levels' error (README).
   * With ark4 (adaptive steps) the default is the ends mesh: L and dL/dt are set at the ends, so
   * elements of dx there and 16 dx inside give the uniform mesh's L at a fraction of its nodes (S2 to
   * t = 20 at tol 1e-3: 4961 nodes against 22533, 1.16 against 3.63 CPU s, error 9e-5 against 4.2e-4;
   * sigma_b=3 eta=4 to t = 100: 0.27 against 0.79 CPU s), with the cautious estimate of adaptive meshes
   * (the level difference, run.c), which held on all twelve reference scenes (README). */
  if (op->mesh == GP_MESH_AUTO)
    op->mesh = op->scheme == GP_SCHEME_ACCURATE && op->integrator == GP_INTEGRATOR_ARK4 && h_fixed == 0
                   ? GP_MESH_ENDS
                   : GP_MESH_UNIFORM;
  if ((op->mesh == GP_MESH_ADAPTIVE || op->mesh == GP_MESH_SPLIT || op->mesh == GP_MESH_ENDS) &&
      !(op->scheme == GP_SCHEME_ACCURATE && op->integrator == GP_INTEGRATOR_ARK4))
    return gp_error(GP_EINVAL, "--mesh %s is for the accurate scheme's ark4 integrator only", gp_mesh_name(op->mesh));
  if (h_fixed > 0 && !(op->scheme == GP_SCHEME_ACCURATE && op->integrator == GP_INTEGRATOR_ARK4))
    return gp_error(GP_EINVAL, "h_fixed is for the accurate scheme's ark4 integrator only");

  s->active = m->drive == GP_DRIVE_ACTIVE;
  s->sb = m->drive == GP_DRIVE_IMPOSED ? m->sigma_b : 0.0;
  s->dirichlet = s->active && m->D > 0 && m->rho_bc != GP_RHO_BC_NEUMANN;
  s->rho_bc = m->rho_bc == GP_RHO_BC_ZERO ? 0.0 : m->rho0;
  s->t = 0;
  s->steps = s->remeshes = s->rhs_evals = 0;
  s->getc_valid = 0;
  s->M_fresh = 0;
  s->t0 = 0;
  s->steps0 = 0;
  s->vvalid = 0;
  if (s->type && s->type->free) /* what the previous run's scheme holds */
    s->type->free(s);
  s->type = type_of(op);
  s->rejected = 0;
  s->retaken = 0;
  s->ark_k0 = 0;
  s->hm_valid = 0;
  s->h = 0;

  /* Initial mesh: x in (-L0/2, L0/2) times lambda_init, left part first. */
  int ne[2];
  double len[2] = {m->part[0].L0, m->nparts == 2 ? m->part[1].L0 : 0.0};
  int total = 0;
  for (int p = 0; p < m->nparts; p++) {
    ne[p] = gp_stp_elements_for(len[p] * op->lambda_init, op->dx);
    total += ne[p];
  }
  if (total + 1 > s->cap)
    return gp_error(GP_ENOMEM, "the initial mesh needs %d nodes at dx = %.3g, more than the %d allocated", total + 1,
                    op->dx, s->cap);
  double Xl = -0.5 * m->L0;
  gp_stp_uniform(s->X, 0, ne[0], Xl, Xl + len[0]);
  if (m->nparts == 2)
    gp_stp_uniform(s->X, ne[0], ne[1], Xl + len[0], 0.5 * m->L0);
  s->n = total + 1;
  s->nel_l = m->nparts == 2 ? ne[0] : s->n - 1;
  for (int k = 0; k < s->n - 1; k++)
    s->ha[k] = op->dx; /* the initial mesh is uniform; adaptive meshes from the first remeshing */
  for (int i = 0; i < s->n; i++)
    s->x[i] = op->lambda_init * s->X[i];
  if (op->initial_state) {
    if (m->nparts != 1)
      return gp_error(GP_EINVAL, "an initial state is for one part only");
    for (int i = 0; i < s->n; i++) {
      double xi = NAN, r = m->rho0;
      if (op->initial_state(op->initial_ctx, s->X[i], &xi, &r) || !isfinite(xi) || !(r >= 0) || !isfinite(r) ||
          (i > 0 && !(xi > s->x[i - 1])))
        return gp_error(GP_EINVAL, "the initial state at X = %.6g is refused or not a state (x = %g, rho = %g)",
                        s->X[i], xi, r);
      s->x[i] = xi;
      s->w1[i] = r;
    }
  }
  if (s->active) {
    gp_stp_dual_lengths(s->n, s->x, s->M);
    for (int i = 0; i < s->n; i++) {
      double r = (s->dirichlet && (i == 0 || i == s->n - 1)) ? s->rho_bc : op->initial_state ? s->w1[i] : m->rho0;
      s->c[i] = r * s->M[i];
    }
  }
  return s->type->init ? s->type->init(s) : GP_OK;
}

int gp_stepper_init(gp_stepper *s, const gp_model *m, const gp_stepper_opts *o) {
  return gp_stepper_init_test(s, m, o, NULL);
}

int gp_stepper_advance_dense(gp_stepper *s, double tgt, double t_stop, gp_stepper_state *st) {
  if (!(s->type->dense_output && s->tst.h_fixed == 0))
    return gp_error(GP_EINVAL, "dense output is for the accurate scheme's adaptive steps only");
  /* (run.c uses it with ark4 only: see there why not with rk8pd) */
  if (!(tgt <= t_stop))
    return gp_error(GP_EINVAL, "dense output at t = %g beyond the stop time %g", tgt, t_stop);
  int e = s->type->advance(s, tgt, t_stop, 1);
  int e2 = gp_stepper_get(s, st);
  if (e)
    return e;
  if (e2)
    return e2;
  if (s->t > tgt && s->hm_valid && s->hm_t0 <= tgt && tgt <= s->hm_t1) {
    /* cubic Hermite in time through the step's two ends (positions and velocities):
     * error O(h^4) in the positions, O(h^3) in the velocities */
    double h = s->hm_t1 - s->hm_t0, th = (tgt - s->hm_t0) / h, th2 = th * th, th3 = th2 * th;
    double h00 = 2 * th3 - 3 * th2 + 1, h10 = th3 - 2 * th2 + th, h01 = -2 * th3 + 3 * th2, h11 = th3 - th2;
    double d00 = (6 * th2 - 6 * th) / h, d10 = 3 * th2 - 4 * th + 1, d01 = (-6 * th2 + 6 * th) / h,
           d11 = 3 * th2 - 2 * th;
    double xm[3], vm[3];
    for (int k = 0; k < 3; k++) {
      xm[k] = h00 * s->hm_x0[k] + h * h10 * s->hm_v0[k] + h01 * s->hm_x1[k] + h * h11 * s->hm_v1[k];
      vm[k] = d00 * s->hm_x0[k] + d10 * s->hm_v0[k] + d01 * s->hm_x1[k] + d11 * s->hm_v1[k];
    }
    st->t = tgt;
    st->L = xm[2] - xm[0];
    st->dLdt = vm[2] - vm[0];
    if (s->m.nparts == 2) {
      st->L_l = xm[1] - xm[0];
      st->L_r = xm[2] - xm[1];
    } else {
      st->L_l = st->L;
      st->L_r = 0;
    }
  }
  return GP_OK;
}

int gp_stepper_advance(gp_stepper *s, double tgt) { return s->type->advance(s, tgt, tgt, 0); }

int gp_stepper_get(gp_stepper *s, gp_stepper_state *st) {
  int n = s->n;
  if (!s->vvalid) {
    int f = gp_stp_solve_velocity(s, s->x, s->c, s->v);
    if (f)
      return gp_error(GP_EUNSTABLE, "the state at t = %.9g has no velocity: %s", s->t, gp_stp_fault_text(f));
    s->vvalid = 1;
  }
  st->t = s->t;
  st->L = s->x[n - 1] - s->x[0];
  st->dLdt = s->v[n - 1] - s->v[0];
  if (s->m.nparts == 2) {
    st->L_l = s->x[s->nel_l] - s->x[0];
    st->L_r = s->x[n - 1] - s->x[s->nel_l];
  } else {
    st->L_l = st->L;
    st->L_r = 0;
  }
  /* this runs at every output time (1000 times a run by default): two elements at a time; and with
   * dense output most rows fall inside one step (S3 to t = 40 at tol 8e-5: 130 steps for 1000 rows), so
   * the loops over the nodes are kept for the state they were made for (its t, remeshings and nodes:
   * every step moves t, every remeshing or split counts; gp_stepper_init clears it) */
  if (s->getc_valid && s->getc_t == s->t && s->getc_remeshes == s->remeshes && s->getc_n == n) {
    st->lambda_min = s->getc[0];
    st->lambda_max = s->getc[1];
    st->cells = s->getc[2];
    st->rho_min = s->getc[3];
    st->rho_max = s->getc[4];
  } else {
    gp_stp_stretch_range(s, &st->lambda_min, &st->lambda_max);
    st->cells = 0;
    st->rho_min = st->rho_max = NAN;
    if (s->active) {
      st->rho_min = INFINITY;
      st->rho_max = -INFINITY;
      for (int i = 0; i < n; i++) {
        st->cells += s->c[i];
        st->rho_min = s->rho[i] < st->rho_min ? s->rho[i] : st->rho_min;
        st->rho_max = s->rho[i] > st->rho_max ? s->rho[i] : st->rho_max;
      }
    }
    s->getc[0] = st->lambda_min;
    s->getc[1] = st->lambda_max;
    s->getc[2] = st->cells;
    s->getc[3] = st->rho_min;
    s->getc[4] = st->rho_max;
    s->getc_t = s->t;
    s->getc_remeshes = s->remeshes;
    s->getc_n = n;
    s->getc_valid = 1;
  }
  st->nodes = n;
  st->steps = s->steps;
  st->remeshes = s->remeshes;
  st->rhs_evals = s->rhs_evals;
  st->rejected = s->rejected + (s->type->pending_rejected ? s->type->pending_rejected(s) : 0);
  st->retaken = s->retaken;
  return GP_OK;
}

int gp_stepper_fields(gp_stepper *s, double *x, double *u, double *v, double *rho, int *nodes) {
  gp_stepper_state st;
  int e = gp_stepper_get(s, &st);
  if (e)
    return e;
  for (int i = 0; i < s->n; i++) {
    if (x)
      x[i] = s->x[i];
    if (u)
      u[i] = s->x[i] - s->X[i];
    if (v)
      v[i] = s->v[i];
    if (rho)
      rho[i] = s->active ? s->rho[i] : NAN;
  }
  if (nodes)
    *nodes = s->n;
  return GP_OK;
}
