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
 * pivoting, stable for SPD) or, with opts.lapack, assembled and solved by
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
 */
#include <float.h>
#include <gsl/gsl_errno.h>
#include <lapack.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "growphase/gp_status.h"
#include "stepper/stepper_impl.h"

/* Elements are built at dx/GP_BUILD_RATIO so that they stay below dx for a while. */
#define GP_BUILD_RATIO 1.5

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
  double **arr[] = {&s->X, &s->x, &s->c,  &s->v,  &s->rho, &s->fn, &s->M,  &s->d,
                    &s->e, &s->b, &s->xo, &s->co, &s->w1,  &s->w2, &s->lf, &s->zf};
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

static void ode_free(gp_stepper *s) {
  if (s->ge) {
    s->rejected += (long)s->ge->failed_steps;
    gsl_odeiv2_evolve_free(s->ge);
  }
  if (s->gc)
    gsl_odeiv2_control_free(s->gc);
  if (s->gs)
    gsl_odeiv2_step_free(s->gs);
  s->ge = NULL;
  s->gc = NULL;
  s->gs = NULL;
}

void gp_stepper_free(gp_stepper *s) {
  if (!s)
    return;
  ode_free(s);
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
  }
  return "unknown";
}

int gp_integrator_parse(const char *name) {
  for (int i = GP_INTEGRATOR_AUTO; i <= GP_INTEGRATOR_ARK4; i++)
    if (name && strcmp(name, gp_integrator_name((gp_integrator)i)) == 0)
      return i;
  return -1;
}

const gp_stepper_opts *gp_stepper_options(const gp_stepper *s) { return &s->o; }

static double min_tau(const gp_model *m) {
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

/* Dual-cell lengths M_i of the current positions. */
static void dual_lengths(int n, const double *x, double *M) {
  M[0] = 0.5 * (x[1] - x[0]);
  for (int i = 1; i < n - 1; i++)
    M[i] = 0.5 * (x[i + 1] - x[i - 1]);
  M[n - 1] = 0.5 * (x[n - 1] - x[n - 2]);
}

/* f(rho) = rho (rho_hat - rho)/(rho^2 + rho_s^2) with one division where rho^2
 * cannot overflow (rho, rho_s below 1e150), else gp_regulation's scaled form. */
static inline double regulation(double r, double rho_hat, double rs2) {
  if (r < 1e150 && rs2 < 1e300)
    return r * (rho_hat - r) / (r * r + rs2);
  double f;
  gp_regulation(r, rho_hat, sqrt(rs2), &f, NULL);
  return f;
}

/* Density and f at the nodes from the cell contents c and positions x. */
static int nodal_density(gp_stepper *s, const double *x, const double *c) {
  int n = s->n;
  const double rho_hat = s->m.rho_hat, rs2 = s->m.rho_s * s->m.rho_s;
  dual_lengths(n, x, s->M);
  for (int i = 0; i < n; i++) {
    double r = c[i] / s->M[i];
    if (s->dirichlet && (i == 0 || i == n - 1))
      r = s->rho_bc;
    if (!isfinite(r))
      return s->fault = 2;
    if (r < 0)
      return s->fault = 3;
    s->rho[i] = r;
    s->fn[i] = regulation(r, rho_hat, rs2);
  }
  return 0;
}

/* Velocity of the configuration (x, c) into v: one SPD tridiagonal solve,
 * assembled in one pass and solved by LAPACK dptsv (the reference path,
 * opts.lapack = 1; solve_velocity_fused below is the default).
 * Returns 0, or a fault code (1 lambda <= 0, 2 not finite, 3 rho < 0, 4 LAPACK). */
static int solve_velocity_lapack(gp_stepper *s, const double *x, const double *c, double *v) {
  int n = s->n;
  s->fault = 0;
  if (s->active) {
    int f = nodal_density(s, x, c);
    if (f)
      return f;
  }
  double *d = s->d, *e = s->e, *b = v;
  const double zeta = s->m.zeta;
  d[0] = 0.0;
  b[0] = -s->sb;
  for (int k = 0; k < n - 1; k++) {
    const gp_part *p = &s->m.part[k < s->nel_l ? 0 : 1];
    double h = s->X[k + 1] - s->X[k];
    double dxe = x[k + 1] - x[k];
    if (!(dxe > 0))
      return s->fault = isfinite(dxe) ? 1 : 2;
    double a = p->eta / dxe;          /* eta/(lambda h) */
    double mm = p->gamma * dxe / 6.0; /* gamma lambda h / 6 */
    double se = p->E * (dxe - h) / dxe;
    if (s->active)
      se -= zeta * 0.5 * (s->fn[k] + s->fn[k + 1]);
    d[k] += a + 2.0 * mm;
    d[k + 1] = a + 2.0 * mm;
    e[k] = mm - a;
    b[k] += se;
    b[k + 1] = -se;
  }
  b[n - 1] += s->sb;
  int nn = n, nrhs = 1, info = 0;
  LAPACK_dptsv(&nn, &nrhs, d, e, b, &nn, &info);
  s->rhs_evals++;
  if (info != 0)
    return s->fault = 4;
  if (!isfinite(b[0]) || !isfinite(b[n - 1]))
    return s->fault = 2;
  return 0;
}

/* One pivot of LDL^T for an SPD tridiagonal matrix from its leading principal
 * minors, P_k = d_k P_{k-1} - e_{k-1}^2 P_{k-2}: sets *invD = 1/D_k =
 * P_{k-1}/P_k and shifts (*Pm1, *Pm2) = (P_k, P_{k-1}), rescaled by exact
 * powers of two to stay in range.  The recurrence carried from row to row is a
 * multiply and an fma; the division is off it (Thomas' D_k = d_k - e^2/D_{k-1}
 * has it on it).  The rounding is that of LDL^T: each D_k is the same
 * difference, scaled by P_{k-1}.  Returns 0, 4 if the pivot is not positive
 * (as dptsv's info > 0), 2 if it is not finite. */
static inline int minor_pivot(double d, double e, double *Pm1, double *Pm2, double *invD) {
  double P = d * *Pm1 - (e * e) * *Pm2, p1 = *Pm1;
  if (!(P > 0))
    return isfinite(P) ? 4 : 2;
  *invD = p1 / P;
  if (P > 0x1p600 || P < 0x1p-600) {
    const double sc = P > 1.0 ? 0x1p-600 : 0x1p600;
    P *= sc;
    p1 *= sc;
  }
  *Pm2 = p1;
  *Pm1 = P;
  return 0;
}

/* The same system solved in one sweep: each element is assembled as the
 * forward elimination of the LDL^T factorisation (Thomas algorithm for an SPD
 * tridiagonal matrix, Golub & Van Loan 4.3.6; no pivoting needed) reaches it,
 * and the back substitution writes v.  When `vold` is given the positions are
 * those one forward-Euler step on, xn_i = x_i + dt vold_i, written into `xn`
 * as the sweep goes (the paper scheme's position update fused with its next
 * solve), and the largest element is left in s->dxmax for the remeshing test.
 * Memory traffic: one pass forward, one back, over arrays in cache; one
 * division per element (1/dxe) and one per node (1/D).  Returns 0 or a fault
 * code as solve_velocity (4: a pivot D_i <= 0, as dptsv's info > 0). */
static int solve_velocity_fused(gp_stepper *s, const double *x, const double *vold, double dt, double *xn, double *v) {
  const int n = s->n;
  s->fault = 0;
  double *restrict lf = s->lf, *restrict zf = s->zf;
  const double *restrict X = s->X;
  const double zeta = s->m.zeta, sb = s->sb;
  const double *fn = s->fn;
  const int active = s->active;
  double dxmax = 0.0;
  /* row 0 before its element: d = 0, b = -sb; no coupling to the left.  The
   * pivots from the leading principal minors (minor_pivot, P_{-1} = 1,
   * P_{-2} = 0), so the sweep is not bound by a division's latency per node. */
  double dk = 0.0, bk = -sb, lk = 0.0, zprev = 0.0, eprev = 0.0;
  double Pm1 = 1.0, Pm2 = 0.0; /* P_{k-1}, P_{k-2} */
  double xl = vold ? x[0] + dt * vold[0] : x[0];
  if (vold)
    xn[0] = xl;
  int k0 = 0;
  for (int p = 0; p < s->m.nparts; p++) {
    const int k1 = p == 0 ? s->nel_l : n - 1;
    const double eta = s->m.part[p].eta, gam6 = s->m.part[p].gamma / 6.0, E = s->m.part[p].E;
    for (int k = k0; k < k1; k++) {
      double xr = vold ? x[k + 1] + dt * vold[k + 1] : x[k + 1];
      if (vold)
        xn[k + 1] = xr;
      const double dxe = xr - xl;
      if (!(dxe > 0))
        return s->fault = isfinite(dxe) ? 1 : 2;
      dxmax = dxe > dxmax ? dxe : dxmax;
      const double inv = 1.0 / dxe;
      const double a = eta * inv;                  /* eta/(lambda h) */
      const double mm = gam6 * dxe;                /* gamma lambda h / 6 */
      double se = E - E * (X[k + 1] - X[k]) * inv; /* E (1 - 1/lambda) */
      if (active)
        se -= zeta * 0.5 * (fn[k] + fn[k + 1]);
      const double diag = a + 2.0 * mm, off = mm - a;
      /* finish row k: eliminate its coupling to row k-1 */
      dk += diag;
      bk += se;
      double invD;
      const int f = minor_pivot(dk, eprev, &Pm1, &Pm2, &invD);
      if (f)
        return s->fault = f;
      const double z = bk - lk * zprev;
      zf[k] = z * invD;
      lk = off * invD; /* l_{k+1} */
      lf[k + 1] = lk;
      zprev = z;
      eprev = off;
      /* start row k+1 with this element's share */
      dk = diag;
      bk = -se;
      xl = xr;
    }
    k0 = k1;
  }
  /* last row */
  bk += sb;
  {
    double invD;
    const int f = minor_pivot(dk, eprev, &Pm1, &Pm2, &invD);
    if (f)
      return s->fault = f;
    v[n - 1] = (bk - lk * zprev) * invD;
  }
  for (int i = n - 2; i >= 0; i--)
    v[i] = zf[i] - lf[i + 1] * v[i + 1];
  s->rhs_evals++;
  s->dxmax = dxmax;
  if (!isfinite(v[0]) || !isfinite(v[n - 1]))
    return s->fault = 2;
  return 0;
}

/* Velocity of (x, c): nodal density and f (active), then the solve. */
static int solve_velocity(gp_stepper *s, const double *x, const double *c, double *v) {
  if (s->o.lapack)
    return solve_velocity_lapack(s, x, c, v);
  s->fault = 0;
  if (s->active) {
    int f = nodal_density(s, x, c);
    if (f)
      return f;
  }
  return solve_velocity_fused(s, x, NULL, 0.0, NULL, v);
}

static const char *fault_text(int f) {
  switch (f) {
  case 1:
    return "an element inverted (lambda <= 0)";
  case 2:
    return "a value became NaN or infinite";
  case 3:
    return "the density became negative";
  case 4:
    return "the velocity system was not positive definite (LAPACK dptsv info != 0)";
  }
  return "unknown fault";
}

/* Rate of the cell contents: turnover (and, when `with_diff`, diffusion) at (x, c)
 * with velocity v and the nodal density already computed. */
static void density_rate(gp_stepper *s, const double *x, const double *c, const double *v, double *dc, int with_diff) {
  int n = s->n;
  const double kap = s->m.kappa, r0 = s->m.rho0, D = s->m.D;
  for (int i = 0; i < n; i++)
    dc[i] = kap * c[i] * (1.0 - s->rho[i] / r0);
  if (with_diff && D > 0) {
    for (int k = 0; k < n - 1; k++) {
      double F = D * (s->rho[k + 1] - s->rho[k]) / (x[k + 1] - x[k]);
      dc[k] += F;
      dc[k + 1] -= F;
    }
  }
  if (s->dirichlet) { /* keep c = rho_bc M at the end nodes */
    dc[0] = s->rho_bc * 0.5 * (v[1] - v[0]);
    dc[n - 1] = s->rho_bc * 0.5 * (v[n - 1] - v[n - 2]);
  }
}

/* Solve the SPD tridiagonal system (diagonal d[0..m-1], off-diagonal e[0..m-2])
 * for the right side b in place, by LDL^T with the pivots from the leading
 * principal minors (minor_pivot, as solve_velocity_fused).  w: scratch of length m.  Returns 0, or 4 if a
 * pivot is not positive (as dptsv's info > 0), 2 if not finite. */
static int spd_tridiag_solve(int m, const double *d, const double *e, double *b, double *w) {
  double Pm1 = 1.0, Pm2 = 0.0, ep = 0.0, l = 0.0, zp = 0.0;
  for (int k = 0; k < m; k++) {
    double invD;
    const int f = minor_pivot(d[k], ep, &Pm1, &Pm2, &invD);
    if (f)
      return f;
    const double z = b[k] - l * zp;
    zp = z;
    b[k] = z * invD; /* z_k / D_k */
    if (k < m - 1) {
      ep = e[k];
      l = ep * invD; /* l_{k+1} */
      w[k + 1] = l;
    }
  }
  for (int k = m - 2; k >= 0; k--)
    b[k] -= w[k + 1] * b[k + 1];
  return 0;
}

/* Backward-Euler diffusion on the mesh x: given contents cs (after turnover),
 * solve M rho + dt K rho = cs for rho (end nodes fixed if Dirichlet), set c = M rho. */
static int implicit_diffusion(gp_stepper *s, const double *x, double *c, double dt) {
  int n = s->n;
  const double D = s->m.D;
  dual_lengths(n, x, s->M);
  if (!(D > 0)) {
    return 0;
  }
  int lo = s->dirichlet ? 1 : 0, hi = s->dirichlet ? n - 2 : n - 1; /* unknown range */
  int m = hi - lo + 1;
  double *d = s->d, *e = s->e, *b = s->w1;
  const double dtD = dt * D;
  /* one division per element: its conductance dt D/dx serves both of its nodes */
  double gl = lo > 0 ? dtD / (x[lo] - x[lo - 1]) : 0.0;
  for (int i = lo; i <= hi; i++) {
    double gr = i < n - 1 ? dtD / (x[i + 1] - x[i]) : 0.0;
    d[i - lo] = s->M[i] + gl + gr;
    if (i < hi)
      e[i - lo] = -gr;
    b[i - lo] = c[i];
    gl = gr;
  }
  if (s->dirichlet) {
    b[0] += dt * D / (x[1] - x[0]) * s->rho_bc;
    b[m - 1] += dt * D / (x[n - 1] - x[n - 2]) * s->rho_bc;
  }
  if (s->o.lapack) {
    int nrhs = 1, info = 0;
    LAPACK_dptsv(&m, &nrhs, d, e, b, &m, &info);
    if (info != 0)
      return s->fault = 4;
  } else {
    int f = spd_tridiag_solve(m, d, e, b, s->lf);
    if (f)
      return s->fault = f;
  }
  for (int i = lo; i <= hi; i++)
    c[i] = s->M[i] * b[i - lo];
  if (s->dirichlet) {
    c[0] = s->rho_bc * s->M[0];
    c[n - 1] = s->rho_bc * s->M[n - 1];
  }
  return 0;
}

/* Uniform mesh of [x0, x1] with `ne` elements written at nodes off..off+ne. */
static void uniform(double *x, int off, int ne, double x0, double x1) {
  for (int k = 0; k <= ne; k++)
    x[off + k] = k == ne ? x1 : x0 + (x1 - x0) * ((double)k / ne);
}

static int elements_for(double len, double dx) {
  double q = ceil(len * GP_BUILD_RATIO / dx - 1e-9);
  return q < 2 ? 2 : (int)q;
}

/* Remesh each part to a uniform mesh at spacing <= dx/GP_BUILD_RATIO.  X and rho
 * are interpolated linearly in the current position; ends and interface stay. */
static int remesh(gp_stepper *s) {
  int n = s->n;
  int nparts = s->m.nparts;
  int nodes_of[2][2] = {{0, s->nel_l}, {s->nel_l, n - 1}};
  int ne[2] = {0, 0}, total = 0;
  for (int p = 0; p < nparts; p++) {
    double len = s->x[nodes_of[p][1]] - s->x[nodes_of[p][0]];
    ne[p] = elements_for(len, s->o.dx);
    total += ne[p];
  }
  if (total + 1 > s->cap)
    return gp_error(GP_ENOMEM,
                    "the tissue has grown to L = %.6g at t = %.6g and needs %d nodes at dx = %.3g, more than the %d "
                    "allocated; raise the node capacity or dx",
                    s->x[n - 1] - s->x[0], s->t, total + 1, s->o.dx, s->cap);
  if (s->active)
    nodal_density(s, s->x, s->c);
  /* old arrays into scratch: xo = x, co = X, w2 = rho */
  memcpy(s->xo, s->x, (size_t)n * sizeof(double));
  memcpy(s->co, s->X, (size_t)n * sizeof(double));
  if (s->active)
    memcpy(s->w2, s->rho, (size_t)n * sizeof(double));
  int off = 0;
  for (int p = 0; p < nparts; p++) {
    uniform(s->x, off, ne[p], s->xo[nodes_of[p][0]], s->xo[nodes_of[p][1]]);
    off += ne[p];
  }
  int nn = total + 1;
  int j = 0; /* old element containing the new node */
  for (int i = 0; i < nn; i++) {
    double xi = s->x[i];
    while (j < n - 2 && s->xo[j + 1] <= xi)
      j++;
    double th = (xi - s->xo[j]) / (s->xo[j + 1] - s->xo[j]);
    if (th < 0)
      th = 0;
    if (th > 1)
      th = 1;
    s->X[i] = s->co[j] + th * (s->co[j + 1] - s->co[j]);
    if (s->active)
      s->rho[i] = s->w2[j] + th * (s->w2[j + 1] - s->w2[j]);
  }
  /* keep end and interface reference positions exact */
  s->X[0] = s->co[0];
  s->X[nn - 1] = s->co[n - 1];
  if (nparts == 2)
    s->X[ne[0]] = s->co[s->nel_l];
  s->n = nn;
  s->nel_l = nparts == 2 ? ne[0] : nn - 1;
  if (s->active) {
    /* rho interpolated linearly.  Without Dirichlet ends (D = 0, or neumann)
     * the total cell number is a conserved quantity, so the contents are then
     * scaled to keep it exactly (second order locally, conservative globally);
     * with Dirichlet ends the total is not conserved and no scaling is done. */
    double before = 0, after = 0;
    for (int i = 0; i < n; i++)
      before += s->c[i];
    dual_lengths(nn, s->x, s->M);
    for (int i = 0; i < nn; i++) {
      s->c[i] = s->rho[i] * s->M[i];
      if (s->dirichlet && (i == 0 || i == nn - 1))
        s->c[i] = s->rho_bc * s->M[i];
      after += s->c[i];
    }
    double scale = after > 0 ? before / after : 1.0;
    if (!s->dirichlet && scale > 0 && isfinite(scale))
      for (int i = 0; i < nn; i++)
        s->c[i] *= scale;
  }
  s->remeshes++;
  s->vvalid = 0;
  return GP_OK;
}

static double max_element(int n, const double *x) {
  double m = 0;
  for (int k = 0; k < n - 1; k++) {
    double d = x[k + 1] - x[k];
    m = d > m ? d : m;
  }
  return m;
}

/* The accurate scheme remeshes when the largest element reaches dx, located in
 * time to within GP_REMESH_LOCATE dx: a step that overshoots further is
 * retaken shorter (its length from the linear growth of the largest element
 * over the step).  Without this the remeshing instant, and with it an O(dx^2)
 * transfer error, depended on the step sequence: imposed-threshold's L(200)
 * moved by 3e-4 at dx = 0.125 between 36 long steps and 1004 short ones, so
 * the mesh-halving estimate could not converge below that. */
#define GP_REMESH_LOCATE 1e-4
static double remesh_shorten(double dx, double before, double after) {
  if (!(after > dx * (1.0 + GP_REMESH_LOCATE)) || !(before < dx))
    return 1.0;
  double f = (dx * (1.0 + 0.5 * GP_REMESH_LOCATE) - before) / (after - before);
  return f < 0.02 ? 0.02 : f > 0.98 ? 0.98 : f;
}

/* After an accepted step of length h in which the largest element went from
 * `before` to `after`: the next step, no longer than the linear prediction of
 * when it reaches the remeshing size (so that steps land on the remeshing
 * instead of overshooting it and being retaken). */
static double remesh_cap(double h_next, double h, double dx, double before, double after) {
  double g = (after - before) / h;
  if (!(g > 0) || !(after < dx))
    return h_next;
  double hc = (dx * (1.0 + 0.5 * GP_REMESH_LOCATE) - after) / g;
  return hc < h_next ? hc : h_next;
}

static int needs_remesh(const gp_stepper *s) {
  double lim = s->o.dx;
  for (int k = 0; k < s->n - 1; k++)
    if (s->x[k + 1] - s->x[k] > lim)
      return 1;
  return 0;
}

double gp_stepper_dt_limit(gp_stepper *s, const char **which) {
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
      nodal_density(s, s->x, s->c);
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
    if (s->o.explicit_diffusion && s->m.D > 0)
      rd = 4.0 * s->m.D / (dxmin * dxmin);
  }
  double tot = rv + rt + ra + rd;
  if (which) {
    *which = "viscous relaxation (dt <= 2 tau lambda_min)";
    double big = rv;
    if (rd > big) {
      big = rd;
      *which = "explicit diffusion (D dt/dx^2 <= 1/2)";
    }
    if (ra > big) {
      big = ra;
      *which = "activity (dt <= 2 eta/(rho zeta |f'(rho)|))";
    }
    if (rt > big)
      *which = "turnover (dt <= 2/kappa)";
  }
  return tot > 0 ? 2.0 / tot : INFINITY;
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
  double speed = 2.0 * fmax(drive - 0.5 * Emin, 0.0) / Zmin + 0.05 * m->L0 / min_tau(m);
  double Lmax = 4.0 * m->L0 * fmax(1.0, o->lambda_init) + speed * T;
  double need = Lmax * GP_BUILD_RATIO / dx * (o->scheme == GP_SCHEME_ACCURATE ? 2.0 : 1.0) + 16;
  if (need > 2e8)
    return gp_error(GP_ENOMEM, "the run could need %.3g nodes (L up to %.3g at dx = %.3g); shorten t_end or raise dx",
                    need, Lmax, dx);
  *nodes = (long)need;
  return GP_OK;
}

int gp_stepper_init(gp_stepper *s, const gp_model *m, const gp_stepper_opts *o) {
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
    op->dt = 1e-2 * min_tau(m);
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
  if (op->integrator < GP_INTEGRATOR_AUTO || op->integrator > GP_INTEGRATOR_ARK4)
    return gp_error(GP_EINVAL, "integrator %d: one of auto, rk8pd, ark4", (int)op->integrator);
  /* ark4 by default: implicit diffusion, and dense output (its rows need no
   * step to end on them); rk8pd is kept as the independent check and for
   * few outputs at tight tolerances (bench_stepper: 3-15x slower than ark4 on
   * the reference scenes at the default 1000 rows, similar at 20 rows) */
  if (op->integrator == GP_INTEGRATOR_AUTO)
    op->integrator = GP_INTEGRATOR_ARK4;
  if (!(op->h_fixed >= 0) || !isfinite(op->h_fixed))
    return gp_error(GP_EINVAL, "h_fixed = %g must be a finite number >= 0 (0: adaptive steps)", op->h_fixed);
  if (op->h_fixed > 0 && !(op->scheme == GP_SCHEME_ACCURATE && op->integrator == GP_INTEGRATOR_ARK4))
    return gp_error(GP_EINVAL, "h_fixed is for the accurate scheme's ark4 integrator only");

  s->active = m->drive == GP_DRIVE_ACTIVE;
  s->sb = m->drive == GP_DRIVE_IMPOSED ? m->sigma_b : 0.0;
  s->dirichlet = s->active && m->D > 0 && m->rho_bc != GP_RHO_BC_NEUMANN;
  s->rho_bc = m->rho_bc == GP_RHO_BC_ZERO ? 0.0 : m->rho0;
  s->t = 0;
  s->steps = s->remeshes = s->rhs_evals = 0;
  s->t0 = 0;
  s->steps0 = 0;
  s->vvalid = 0;
  ode_free(s);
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
    ne[p] = elements_for(len[p] * op->lambda_init, op->dx);
    total += ne[p];
  }
  if (total + 1 > s->cap)
    return gp_error(GP_ENOMEM, "the initial mesh needs %d nodes at dx = %.3g, more than the %d allocated", total + 1,
                    op->dx, s->cap);
  double Xl = -0.5 * m->L0;
  uniform(s->X, 0, ne[0], Xl, Xl + len[0]);
  if (m->nparts == 2)
    uniform(s->X, ne[0], ne[1], Xl + len[0], 0.5 * m->L0);
  s->n = total + 1;
  s->nel_l = m->nparts == 2 ? ne[0] : s->n - 1;
  for (int i = 0; i < s->n; i++)
    s->x[i] = op->lambda_init * s->X[i];
  if (s->active) {
    dual_lengths(s->n, s->x, s->M);
    for (int i = 0; i < s->n; i++) {
      double r = (s->dirichlet && (i == 0 || i == s->n - 1)) ? s->rho_bc : m->rho0;
      s->c[i] = r * s->M[i];
    }
  }
  if (op->scheme == GP_SCHEME_PAPER) {
    const char *which;
    double lim = gp_stepper_dt_limit(s, &which);
    if (op->dt > lim && !op->force)
      return gp_error(
          GP_EUNSTABLE,
          "--dt %.6g is beyond the forward-Euler stability limit dt <= %.6g of the initial state, set by %s; "
          "lower --dt, use --scheme accurate, or pass --force to run anyway",
          op->dt, lim, which);
  }
  return GP_OK;
}

/* ---- paper scheme -------------------------------------------------------- */

static int check_state(gp_stepper *s, const double *x, const double *c) {
  for (int k = 0; k < s->n - 1; k++) {
    double dxe = x[k + 1] - x[k];
    if (!(dxe > 0))
      return isfinite(dxe) ? 1 : 2;
  }
  if (s->active)
    for (int i = 0; i < s->n; i++) {
      if (!isfinite(c[i]))
        return 2;
      if (c[i] < 0)
        return 3;
    }
  return 0;
}

/* Imposed model, fused path: the position update, the new velocity's
 * assembly and forward elimination in one sweep, the back substitution in a
 * second (solve_velocity_fused).  On a fault the state and its velocity are
 * untouched. */
static int paper_step_imposed(gp_stepper *s) {
  if (!s->vvalid) {
    int f = solve_velocity(s, s->x, s->c, s->v);
    if (f)
      return f;
    s->vvalid = 1;
  }
  int f = solve_velocity_fused(s, s->x, s->v, s->o.dt, s->xo, s->w2);
  if (f)
    return f;
  double *t = s->x;
  s->x = s->xo;
  s->xo = t;
  t = s->v;
  s->v = s->w2;
  s->w2 = t;
  s->steps++;
  s->t = s->t0 + (double)(s->steps - s->steps0) * s->o.dt;
  return 0;
}

static int paper_step(gp_stepper *s) {
  if (!s->active && !s->o.lapack)
    return paper_step_imposed(s);
  int n = s->n;
  double dt = s->o.dt;
  if (!s->vvalid) {
    int f = solve_velocity(s, s->x, s->c, s->v);
    if (f)
      return f;
  }
  /* new state into xo/co, then swap */
  for (int i = 0; i < n; i++)
    s->xo[i] = s->x[i] + dt * s->v[i];
  if (s->active) {
    density_rate(s, s->x, s->c, s->v, s->w2, s->o.explicit_diffusion);
    for (int i = 0; i < n; i++)
      s->co[i] = s->c[i] + dt * s->w2[i];
  }
  int f = check_state(s, s->xo, s->co);
  if (f)
    return f;
  if (s->active && !s->o.explicit_diffusion) {
    if ((f = implicit_diffusion(s, s->xo, s->co, dt)))
      return f;
    if ((f = check_state(s, s->xo, s->co)))
      return f;
  }
  double *t;
  t = s->x;
  s->x = s->xo;
  s->xo = t;
  t = s->c;
  s->c = s->co;
  s->co = t;
  s->steps++;
  s->t = s->t0 + (double)(s->steps - s->steps0) * dt;
  /* the velocity of the new state, for dL/dt and the next step */
  f = solve_velocity(s, s->x, s->c, s->v);
  if (f) {
    /* undo: the new state has no velocity */
    t = s->x;
    s->x = s->xo;
    s->xo = t;
    t = s->c;
    s->c = s->co;
    s->co = t;
    s->steps--;
    s->t = s->t0 + (double)(s->steps - s->steps0) * dt;
    s->vvalid = 0;
    return f;
  }
  s->vvalid = 1;
  return 0;
}

/* ---- accurate scheme: method of lines, gsl_odeiv2 rk8pd ----------------- */

static int ode_rhs(double t, const double y[], double dydt[], void *params) {
  (void)t;
  gp_stepper *s = params;
  int n = s->n;
  const double *x = y, *c = y + n;
  int f = solve_velocity(s, x, c, dydt);
  if (f)
    return f == 2 ? GSL_EBADFUNC : GSL_FAILURE; /* GSL_FAILURE: retry with a smaller step */
  if (s->active)
    density_rate(s, x, c, dydt, dydt + n, 1);
  return GSL_SUCCESS;
}

static int ode_setup(gp_stepper *s) {
  ode_free(s);
  gsl_set_error_handler_off(); /* GSL's default handler aborts; we return status codes */
  int n = s->n;
  s->ydim = (size_t)(s->active ? 2 * n : n);
  memcpy(s->y, s->x, (size_t)n * sizeof(double));
  if (s->active)
    memcpy(s->y + n, s->c, (size_t)n * sizeof(double));
  s->sys.function = ode_rhs;
  s->sys.jacobian = NULL;
  s->sys.dimension = s->ydim;
  s->sys.params = s;
  s->gs = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, s->ydim);
  /* Per-step error per component below 1e-3 tol: L = x_r - x_l accumulates it
   * over the run (checked against tol by the mesh-refinement loop). */
  s->gc = gsl_odeiv2_control_standard_new(1e-3 * s->o.tol, 0.0, 1.0, 0.0);
  s->ge = gsl_odeiv2_evolve_alloc(s->ydim);
  if (!s->gs || !s->gc || !s->ge) {
    ode_free(s);
    return gp_error(GP_ENOMEM, "no memory for the ODE integrator (%zu unknowns)", s->ydim);
  }
  gsl_odeiv2_step_set_driver(s->gs, NULL);
  if (!(s->h > 0))
    s->h = 1e-3 * min_tau(&s->m);
  return GP_OK;
}

static void ode_unpack(gp_stepper *s) {
  int n = s->n;
  memcpy(s->x, s->y, (size_t)n * sizeof(double));
  if (s->active)
    memcpy(s->c, s->y + n, (size_t)n * sizeof(double));
}

/* End and interface nodes of the current mesh (the interface is the right end for one part). */
static void marks_of(const gp_stepper *s, const double *a, double out[3]) {
  out[0] = a[0];
  out[1] = a[s->nel_l];
  out[2] = a[s->n - 1];
}

/* rk8pd steps until s->t >= tgt, none beyond t_stop (tgt itself when `dense`
 * is 0); with `dense`, each step's two ends are recorded for the Hermite
 * rows of gp_stepper_advance_dense (the velocity at each step's end: one solve more per step,
 * 1/13 of the step's). */
static int accurate_advance_to(gp_stepper *s, double tgt, double t_stop, int dense) {
  if (!s->ge) {
    int st = ode_setup(s);
    if (st)
      return st;
  }
  while (s->t < tgt) {
    double t = s->t;
    if (dense) {
      if (!s->vvalid) {
        int f = solve_velocity(s, s->x, s->c, s->v);
        if (f)
          return gp_error(GP_EUNSTABLE, "the state at t = %.9g has no velocity: %s", s->t, fault_text(f));
        s->vvalid = 1;
      }
      s->hm_t0 = s->t;
      marks_of(s, s->x, s->hm_x0);
      marks_of(s, s->v, s->hm_v0);
    }
    double dmax0 = max_element(s->n, s->x);
    int st = gsl_odeiv2_evolve_apply(s->ge, s->gc, s->gs, &s->sys, &t, t_stop, &s->h, s->y);
    if (st != GSL_SUCCESS || !(s->h > 1e-14 * (1.0 + fabs(t)))) {
      return gp_error(GP_EUNSTABLE,
                      "the accurate scheme failed at t = %.9g (last good time): %s; step size %.3g; the state is "
                      "the last good one",
                      s->t, s->fault ? fault_text(s->fault) : "the integrator could not take a step", s->h);
    }
    const double dmax1 = max_element(s->n, s->y);
    double shorten = remesh_shorten(s->o.dx, dmax0, dmax1);
    if (shorten < 1.0) { /* overshot the remeshing size: retake the step shorter from the last state */
      s->h = (t - s->t) * shorten;
      memcpy(s->y, s->x, (size_t)s->n * sizeof(double));
      if (s->active)
        memcpy(s->y + s->n, s->c, (size_t)s->n * sizeof(double));
      gsl_odeiv2_evolve_reset(s->ge);
      gsl_odeiv2_step_reset(s->gs);
      s->retaken++;
      continue;
    }
    s->h = remesh_cap(s->h, t - s->t, s->o.dx, dmax0, dmax1);
    s->t = t;
    s->steps++;
    ode_unpack(s);
    int f = check_state(s, s->x, s->c);
    if (f)
      return gp_error(GP_EUNSTABLE, "the accurate scheme's state became invalid at t = %.9g: %s", s->t, fault_text(f));
    s->vvalid = 0;
    if (dense) {
      f = solve_velocity(s, s->x, s->c, s->v);
      if (f)
        return gp_error(GP_EUNSTABLE, "the accurate scheme's state at t = %.9g has no velocity: %s", s->t,
                        fault_text(f));
      s->vvalid = 1;
      s->hm_t1 = s->t;
      marks_of(s, s->x, s->hm_x1);
      marks_of(s, s->v, s->hm_v1);
      s->hm_valid = 1;
    }
    if (needs_remesh(s)) {
      if ((st = remesh(s)))
        return st;
      if ((st = ode_setup(s)))
        return st;
    }
  }
  return GP_OK;
}

static int accurate_advance(gp_stepper *s, double tgt) { return accurate_advance_to(s, tgt, tgt, 0); }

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

/* Diffusion rate -K(x) rho of the nodal density in s->rho (0 at Dirichlet ends). */
static void diffusion_rate(gp_stepper *s, const double *x, double *dc) {
  int n = s->n;
  const double D = s->m.D;
  for (int i = 0; i < n; i++)
    dc[i] = 0.0;
  if (D > 0)
    for (int k = 0; k < n - 1; k++) {
      double F = D * (s->rho[k + 1] - s->rho[k]) / (x[k + 1] - x[k]);
      dc[k] += F;
      dc[k + 1] -= F;
    }
  if (s->dirichlet)
    dc[0] = dc[n - 1] = 0.0;
}

/* Rates of stage state (x, c) into kE (2n: velocity, explicit content rate) and kI (n). */
static int ark_rates(gp_stepper *s, const double *x, const double *c, double *kE, double *kI) {
  int n = s->n;
  int f = solve_velocity(s, x, c, kE); /* also the nodal density and f */
  if (f)
    return f;
  if (s->active) {
    density_rate(s, x, c, kE, kE + n, 0);
    diffusion_rate(s, x, kI);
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
    for (int q = 0; q < n; q++) {
      double ax = 0, ac = 0;
      for (int j = 0; j < i; j++) {
        ax += ARK_AE[i][j] * kE[j][q];
        if (act)
          ac += ARK_AE[i][j] * kE[j][n + q] + ARK_AI[i][j] * kI[j][q];
      }
      Xs[q] = s->x[q] + h * ax;
      if (act)
        Cs[q] = s->c[q] + h * ac;
    }
    for (int k = 0; k < n - 1; k++)
      if (!(Xs[k + 1] - Xs[k] > 0))
        return isfinite(Xs[k + 1] - Xs[k]) ? 1 : 2;
    if (act) {
      int f = implicit_diffusion(s, Xs, Cs, h * ARK_GAMMA);
      if (f)
        return f;
    }
    int f = ark_rates(s, Xs, Cs, kE[i], kI[i]);
    if (f)
      return f;
  }
  double emax = 0;
  for (int q = 0; q < n; q++) {
    double sx = 0, ex = 0, sc = 0, ec = 0;
    for (int j = 0; j < ARK_S; j++) {
      sx += ARK_B[j] * kE[j][q];
      ex += (ARK_B[j] - ARK_BH[j]) * kE[j][q];
      if (act) {
        double k = kE[j][n + q] + kI[j][q];
        sc += ARK_B[j] * k;
        ec += (ARK_B[j] - ARK_BH[j]) * k;
      }
    }
    xn[q] = s->x[q] + h * sx;
    emax = fmax(emax, fabs(h * ex));
    if (act) {
      cn[q] = s->c[q] + h * sc;
      emax = fmax(emax, fabs(h * ec));
    }
  }
  *err = emax / atol;
  if (!isfinite(*err))
    return 2;
  return check_state(s, xn, act ? cn : s->c);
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
  const double hfix = s->o.h_fixed, atol = 1e-3 * s->o.tol;
  double *kE0 = s->ark, *kI0 = s->ark + (size_t)(2 * ARK_S) * s->cap;
  if (!(s->h > 0))
    s->h = hfix > 0 ? hfix : 1e-3 * min_tau(&s->m);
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
                      fault_text(f));
    }
    if (f || (hfix == 0 && err > 1.0)) {
      s->rejected++;
      double fac = f ? 0.25 : fmax(0.2, 0.9 * pow(err, -0.25));
      s->h = h * fac;
      if (!(s->h > 1e-14 * (1.0 + fabs(s->t))))
        return gp_error(GP_EUNSTABLE,
                        "the accurate scheme (ark4) failed at t = %.9g (last good time): %s; step size %.3g; the state "
                        "is the last good one",
                        s->t, f ? fault_text(f) : "the error estimate stays above tol", s->h);
      continue;
    }
    const double dm0 = max_element(s->n, s->x), dm1 = max_element(s->n, s->xo);
    double shorten = hfix > 0 ? 1.0 : remesh_shorten(s->o.dx, dm0, dm1);
    if (shorten < 1.0) { /* overshot the remeshing size: retake the step shorter */
      s->h = h * shorten;
      s->retaken++;
      continue;
    }
    /* accept */
    if (dense) {
      s->hm_t0 = s->t;
      marks_of(s, s->x, s->hm_x0);
      marks_of(s, kE0, s->hm_v0); /* the first stage's rates: the velocity at the step's start */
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
    s->steps++;
    s->ark_k0 = 0;
    s->vvalid = 0;
    if (hfix == 0) {
      double fac = err > 0 ? fmin(4.0, fmax(0.2, 0.9 * pow(err, -0.25))) : 4.0;
      /* a step shortened to land on t_stop does not shrink the next one */
      s->h = last ? fmax(s->h, h * fac) : h * fac;
      s->h = remesh_cap(s->h, h, s->o.dx, dm0, dm1);
    }
    if (dense) {
      /* the velocity at the step's end: the next step's first stage, on this mesh */
      f = ark_rates(s, s->x, s->c, kE0, kI0);
      if (f)
        return gp_error(GP_EUNSTABLE, "the accurate scheme's state at t = %.9g has no velocity: %s", s->t,
                        fault_text(f));
      s->ark_k0 = 1;
      s->hm_t1 = s->t;
      marks_of(s, s->x, s->hm_x1);
      marks_of(s, kE0, s->hm_v1);
      s->hm_valid = 1;
    }
    if (needs_remesh(s)) {
      int st = remesh(s);
      s->ark_k0 = 0;
      if (st)
        return st;
    }
  }
  return GP_OK;
}

static int ark_advance(gp_stepper *s, double tgt) { return ark_advance_to(s, tgt, tgt, 0); }

int gp_stepper_advance_dense(gp_stepper *s, double tgt, double t_stop, gp_stepper_state *st) {
  if (!(s->o.scheme == GP_SCHEME_ACCURATE && s->o.h_fixed == 0))
    return gp_error(GP_EINVAL, "dense output is for the accurate scheme's adaptive steps only");
  /* (run.c uses it with ark4 only: see there why not with rk8pd) */
  if (!(tgt <= t_stop))
    return gp_error(GP_EINVAL, "dense output at t = %g beyond the stop time %g", tgt, t_stop);
  int ark = s->o.integrator == GP_INTEGRATOR_ARK4;
  int e = ark ? ark_advance_to(s, tgt, t_stop, 1) : accurate_advance_to(s, tgt, t_stop, 1);
  if (ark && s->ark_k0) { /* the velocity of the current state is the next step's first stage */
    memcpy(s->v, s->ark, (size_t)s->n * sizeof(double));
    s->vvalid = 1;
  }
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

int gp_stepper_advance(gp_stepper *s, double tgt) {
  if (s->o.scheme == GP_SCHEME_ACCURATE)
    return s->o.integrator == GP_INTEGRATOR_ARK4 ? ark_advance(s, tgt) : accurate_advance(s, tgt);
  double dt = s->o.dt;
  /* steps until t >= tgt (to within rounding of a whole number of steps) */
  while (s->t < tgt - 1e-9 * dt) {
    int f = paper_step(s);
    if (f)
      return gp_error(GP_EUNSTABLE,
                      "the paper scheme blew up in the step after t = %.9g (the last good time, step %ld): %s. "
                      "dt = %.3g; the forward-Euler limit of the last good state is dt <= %.3g; lower --dt",
                      s->t, s->steps, fault_text(f), dt, gp_stepper_dt_limit(s, NULL));
    /* the fused imposed step measured the largest element as it went */
    if (!s->active && !s->o.lapack ? s->dxmax > s->o.dx : needs_remesh(s)) {
      int st = remesh(s);
      if (st)
        return st;
    }
  }
  return GP_OK;
}

int gp_stepper_get(gp_stepper *s, gp_stepper_state *st) {
  int n = s->n;
  if (!s->vvalid) {
    int f = solve_velocity(s, s->x, s->c, s->v);
    if (f)
      return gp_error(GP_EUNSTABLE, "the state at t = %.9g has no velocity: %s", s->t, fault_text(f));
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
  /* comparisons, not fmin/fmax: those are library calls at the baseline x86-64
   * ISA, and this runs at every output time (1000 times a run by default) */
  double lmin = INFINITY, lmax = 0;
  for (int k = 0; k < n - 1; k++) {
    double lam = (s->x[k + 1] - s->x[k]) / (s->X[k + 1] - s->X[k]);
    lmin = lam < lmin ? lam : lmin;
    lmax = lam > lmax ? lam : lmax;
  }
  st->lambda_min = lmin;
  st->lambda_max = lmax;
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
  st->nodes = n;
  st->steps = s->steps;
  st->remeshes = s->remeshes;
  st->rhs_evals = s->rhs_evals;
  st->rejected = s->rejected + (s->ge ? (long)s->ge->failed_steps : 0);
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
