/*
 * mesh.c - the time-stepper's mesh: uniform meshes of the parts, remeshing
 * (X and rho interpolated linearly in the current position, ends and
 * interface kept, cell number conserved where it is a conserved quantity)
 * and, for the accurate scheme, the location in time of the remeshing instant.
 */
#include <math.h>
#include <string.h>

#include "growphase/gp_status.h"
#include "stepper/stepper_impl.h"

/* Dual-cell lengths M_i of the current positions. */
void gp_stp_dual_lengths(int n, const double *x, double *M) {
  M[0] = 0.5 * (x[1] - x[0]);
  for (int i = 1; i < n - 1; i++)
    M[i] = 0.5 * (x[i + 1] - x[i - 1]);
  M[n - 1] = 0.5 * (x[n - 1] - x[n - 2]);
}

/* Uniform mesh of [x0, x1] with `ne` elements written at nodes off..off+ne. */
void gp_stp_uniform(double *x, int off, int ne, double x0, double x1) {
  for (int k = 0; k <= ne; k++)
    x[off + k] = k == ne ? x1 : x0 + (x1 - x0) * ((double)k / ne);
}

int gp_stp_elements_for(double len, double dx) {
  double q = ceil(len * GP_BUILD_RATIO / dx - 1e-9);
  return q < 2 ? 2 : (int)q;
}

/* Remesh each part to a uniform mesh at spacing <= dx/GP_BUILD_RATIO.  X and rho
 * are interpolated linearly in the current position; ends and interface stay. */
/* ---- adaptive meshes (accurate scheme, --mesh adaptive) -------------------
 * At each remeshing the element sizes follow a target h(x) = dx g(x) with
 * g = clamp(W/w(x), 1, GP_ADAPT_COARSEN): w is the square root of the largest
 * of the normalised second derivatives of the velocity, the density and the
 * inverse stretch 1/lambda (the P1 interpolation error of f over an element
 * of size h is h^2 |f''|/8, so h ~ |f''|^(-1/2) equidistributes it), W its
 * maximum: the most active place gets elements of dx, as on the uniform mesh
 * at that dx, quiet ones up to GP_ADAPT_COARSEN dx.  g is widened by a window
 * and graded (neighbouring targets within GP_ADAPT_GRADE) so that a moving
 * feature stays inside fine elements until the next remeshing.  Because the
 * target is dx times a function of the solution, halving dx halves every
 * element: the mesh-halving Richardson estimate applies as on uniform meshes.
 * Each element carries its allowed size ha (the target at its centre when it
 * was built, at target/GP_BUILD_RATIO); the mesh is rebuilt when an element
 * reaches it. */
#define GP_ADAPT_COARSEN 16.0
#define GP_ADAPT_REF 0.5
#define GP_ADAPT_GRADE 2.0
#define GP_ADAPT_WINDOW 0.5

/* Target sizes g (in units of dx) at the nodes of the current mesh into tg. */
static int adapt_target(gp_stepper *s, double *tg) {
  const int n = s->n;
  int f = gp_stp_solve_velocity(s, s->x, s->c, s->v);
  if (f)
    return f;
  s->vvalid = 1;
  double *w = s->e; /* the indicator at the nodes */
  for (int i = 0; i < n; i++)
    w[i] = 0;
  /* three fields: v and rho at the nodes, 1/lambda at the element centres */
  for (int fld = 0; fld < 3; fld++) {
    if (fld == 1 && !s->active)
      continue;
    const double *x = s->x;
    int m = fld == 2 ? n - 1 : n;
    double lo = INFINITY, hi = -INFINITY;
    for (int i = 0; i < m; i++) {
      double val = fld == 0 ? s->v[i] : fld == 1 ? s->rho[i] : (s->X[i + 1] - s->X[i]) / (x[i + 1] - x[i]);
      lo = val < lo ? val : lo;
      hi = val > hi ? val : hi;
    }
    double range = hi - lo;
    if (!(range > 1e-12 * (fabs(hi) + fabs(lo))) || !isfinite(range))
      continue;
    for (int i = 1; i < m - 1; i++) {
      double fm, f0, fp, xm, x0, xp;
      if (fld == 2) {
        fm = (s->X[i] - s->X[i - 1]) / (x[i] - x[i - 1]);
        f0 = (s->X[i + 1] - s->X[i]) / (x[i + 1] - x[i]);
        fp = (s->X[i + 2] - s->X[i + 1]) / (x[i + 2] - x[i + 1]);
        xm = 0.5 * (x[i - 1] + x[i]);
        x0 = 0.5 * (x[i] + x[i + 1]);
        xp = 0.5 * (x[i + 1] + x[i + 2]);
      } else {
        const double *a = fld == 0 ? s->v : s->rho;
        fm = a[i - 1], f0 = a[i], fp = a[i + 1];
        xm = x[i - 1], x0 = x[i], xp = x[i + 1];
      }
      /* (at the interface of two parts the one-sided quotients still bound the kink) */
      double d2 = 2.0 * ((fp - f0) / (xp - x0) - (f0 - fm) / (x0 - xm)) / (xp - xm);
      double val = sqrt(fabs(d2) / range);
      if (!isfinite(val))
        continue;
      /* the element-centred field: to both of the element's nodes */
      int i0 = i, i1 = fld == 2 ? i + 1 : i;
      if (val > w[i0])
        w[i0] = val;
      if (val > w[i1])
        w[i1] = val;
    }
  }
  /* the end nodes carry their neighbours' value */
  if (n > 2) {
    w[0] = w[0] > w[1] ? w[0] : w[1];
    w[n - 1] = w[n - 1] > w[n - 2] ? w[n - 1] : w[n - 2];
  }
  /* lengths in units of the smallest ell: the reference indicator, the window
   * and the grading are independent of dx (a maximum of w as the reference
   * was not: a kink in 1/lambda made it grow as dx shrank, which coarsened the
   * boundary layers and broke the convergence in dx) */
  double ell = s->m.part[0].ell;
  if (s->m.nparts == 2 && s->m.part[1].ell < ell)
    ell = s->m.part[1].ell;
  const double W = GP_ADAPT_REF / ell;
  const double win = GP_ADAPT_WINDOW * ell;
  int k0 = 0, k1 = 0;
  for (int i = 0; i < n; i++) {
    /* window: the largest indicator within win of x_i */
    while (s->x[k0] < s->x[i] - win)
      k0++;
    while (k1 < n - 1 && s->x[k1 + 1] <= s->x[i] + win)
      k1++;
    double wi = 0;
    for (int k = k0; k <= k1; k++)
      if (w[k] > wi)
        wi = w[k];
    double g = wi > 0 ? W / wi : GP_ADAPT_COARSEN;
    tg[i] = g < 1.0 ? 1.0 : g > GP_ADAPT_COARSEN ? GP_ADAPT_COARSEN : g;
  }
  /* grading in position: tg_j <= tg_i + GP_ADAPT_GRADE |x_j - x_i|/ell, two sweeps */
  const double slope = GP_ADAPT_GRADE / ell;
  for (int i = 1; i < n; i++) {
    double c = tg[i - 1] + slope * (s->x[i] - s->x[i - 1]);
    tg[i] = tg[i] < c ? tg[i] : c;
  }
  for (int i = n - 2; i >= 0; i--) {
    double c = tg[i + 1] + slope * (s->x[i + 1] - s->x[i]);
    tg[i] = tg[i] < c ? tg[i] : c;
  }
  return 0;
}

/* Cumulative integral of 1/(dx tg) over the old nodes a..b into cum[a..b]; returns the total. */
static double adapt_cumulative(const double *x, const double *tg, double dx, int a, int b, double *cum) {
  cum[a] = 0;
  for (int i = a; i < b; i++)
    cum[i + 1] = cum[i] + 0.5 * (x[i + 1] - x[i]) * (1.0 / tg[i] + 1.0 / tg[i + 1]) / dx;
  return cum[b];
}

int gp_stp_remesh(gp_stepper *s) {
  int n = s->n;
  int nparts = s->m.nparts;
  int nodes_of[2][2] = {{0, s->nel_l}, {s->nel_l, n - 1}};
  int ne[2] = {0, 0}, total = 0;
  const int adaptive = s->o.scheme == GP_SCHEME_ACCURATE && s->o.mesh == GP_MESH_ADAPTIVE;
  double *tg = s->w1, *cum = s->d;
  if (adaptive) {
    int f = adapt_target(s, tg);
    if (f)
      return gp_error(GP_EUNSTABLE, "the state at t = %.9g has no velocity for remeshing: %s", s->t,
                      gp_stp_fault_text(f));
  }
  for (int p = 0; p < nparts; p++) {
    double len = s->x[nodes_of[p][1]] - s->x[nodes_of[p][0]];
    if (adaptive) {
      double I = adapt_cumulative(s->x, tg, s->o.dx, nodes_of[p][0], nodes_of[p][1], cum);
      ne[p] = gp_stp_elements_for(I, 1.0);
    } else
      ne[p] = gp_stp_elements_for(len, s->o.dx);
    total += ne[p];
  }
  if (total + 1 > s->cap)
    return gp_error(GP_ENOMEM,
                    "the tissue has grown to L = %.6g at t = %.6g and needs %d nodes at dx = %.3g, more than the %d "
                    "allocated; raise the node capacity or dx",
                    s->x[n - 1] - s->x[0], s->t, total + 1, s->o.dx, s->cap);
  if (s->active)
    gp_stp_nodal_density(s, s->x, s->c);
  /* old arrays into scratch: xo = x, co = X, w2 = rho */
  memcpy(s->xo, s->x, (size_t)n * sizeof(double));
  memcpy(s->co, s->X, (size_t)n * sizeof(double));
  if (s->active)
    memcpy(s->w2, s->rho, (size_t)n * sizeof(double));
  int off = 0;
  for (int p = 0; p < nparts; p++) {
    if (adaptive) {
      /* new node k where the cumulative integral of 1/h reaches k/ne of its total */
      int a = nodes_of[p][0], b = nodes_of[p][1];
      double I = adapt_cumulative(s->xo, tg, s->o.dx, a, b, cum);
      int j = a;
      s->x[off] = s->xo[a];
      for (int k = 1; k < ne[p]; k++) {
        double ck = I * ((double)k / ne[p]);
        while (j < b - 1 && cum[j + 1] <= ck)
          j++;
        double th = (ck - cum[j]) / (cum[j + 1] - cum[j]);
        s->x[off + k] = s->xo[j] + th * (s->xo[j + 1] - s->xo[j]);
      }
      s->x[off + ne[p]] = s->xo[b];
      /* allowed sizes: the target at each new element's centre */
      j = a;
      for (int k = 0; k < ne[p]; k++) {
        double xc = 0.5 * (s->x[off + k] + s->x[off + k + 1]);
        while (j < b - 1 && s->xo[j + 1] <= xc)
          j++;
        double th = (xc - s->xo[j]) / (s->xo[j + 1] - s->xo[j]);
        th = th < 0 ? 0 : th > 1 ? 1 : th;
        s->ha[off + k] = s->o.dx * (tg[j] + th * (tg[j + 1] - tg[j]));
      }
    } else
      gp_stp_uniform(s->x, off, ne[p], s->xo[nodes_of[p][0]], s->xo[nodes_of[p][1]]);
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
    gp_stp_dual_lengths(nn, s->x, s->M);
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

double gp_stp_max_element(int n, const double *x) {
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
double gp_stp_remesh_shorten(double dx, double before, double after) {
  if (!(after > dx * (1.0 + GP_REMESH_LOCATE)) || !(before < dx))
    return 1.0;
  double f = (dx * (1.0 + 0.5 * GP_REMESH_LOCATE) - before) / (after - before);
  return f < 0.02 ? 0.02 : f > 0.98 ? 0.98 : f;
}

/* After an accepted step of length h in which the largest element went from
 * `before` to `after`: the next step, no longer than the linear prediction of
 * when it reaches the remeshing size (so that steps land on the remeshing
 * instead of overshooting it and being retaken). */
double gp_stp_remesh_cap(double h_next, double h, double dx, double before, double after) {
  double g = (after - before) / h;
  if (!(g > 0) || !(after < dx))
    return h_next;
  double hc = (dx * (1.0 + 0.5 * GP_REMESH_LOCATE) - after) / g;
  return hc < h_next ? hc : h_next;
}

int gp_stp_needs_remesh(const gp_stepper *s) {
  if (s->o.mesh == GP_MESH_ADAPTIVE)
    return gp_stp_max_ratio(s, s->x) > 1.0;
  double lim = s->o.dx;
  for (int k = 0; k < s->n - 1; k++)
    if (s->x[k + 1] - s->x[k] > lim)
      return 1;
  return 0;
}

double gp_stp_max_ratio(const gp_stepper *s, const double *x) {
  double m = 0;
  for (int k = 0; k < s->n - 1; k++) {
    double d = (x[k + 1] - x[k]) / s->ha[k];
    m = d > m ? d : m;
  }
  return m;
}

/* End and interface nodes of the current mesh (the interface is the right end for one part). */
void gp_stp_marks_of(const gp_stepper *s, const double *a, double out[3]) {
  out[0] = a[0];
  out[1] = a[s->nel_l];
  out[2] = a[s->n - 1];
}
