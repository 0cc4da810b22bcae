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
int gp_stp_remesh(gp_stepper *s) {
  int n = s->n;
  int nparts = s->m.nparts;
  int nodes_of[2][2] = {{0, s->nel_l}, {s->nel_l, n - 1}};
  int ne[2] = {0, 0}, total = 0;
  for (int p = 0; p < nparts; p++) {
    double len = s->x[nodes_of[p][1]] - s->x[nodes_of[p][0]];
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
  double lim = s->o.dx;
  for (int k = 0; k < s->n - 1; k++)
    if (s->x[k + 1] - s->x[k] > lim)
      return 1;
  return 0;
}

/* End and interface nodes of the current mesh (the interface is the right end for one part). */
void gp_stp_marks_of(const gp_stepper *s, const double *a, double out[3]) {
  out[0] = a[0];
  out[1] = a[s->nel_l];
  out[2] = a[s->n - 1];
}
