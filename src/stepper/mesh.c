/*
 * mesh.c - the time-stepper's mesh: uniform meshes of the parts, remeshing
 * (X and rho interpolated linearly in the current position, ends and
 * interface kept, cell number conserved where it is a conserved quantity)
 * and, for the accurate scheme, the location in time of the remeshing instant.
 */
#include <math.h>
#include <string.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

/* ---- meshes fine at the ends (--mesh ends) ----------------------------------
 * L = x_r - x_l and dL/dt = v_r - v_l are set at the ends: on S2 to t = 20
 * the level differences of L grow linearly in time from t ~ 4 (a difference
 * in dL/dt), and with elements of dx within 2 ell of the ends and 2 dx
 * (or dx/2) elsewhere L(20) at dx = 0.0625 moved by 2.9e-4 (5.3e-5) against
 * a level difference of 0.032 to dx = 0.03125 (bench_stepper 1 one, with a
 * temporary switch): the bulk density pattern, which fills the tissue, is
 * not what L's error comes from; its boundary layers at the ends are (rho
 * from its trough to rho_bc within ~0.5 ell, v rising steeply).  The
 * interior's size: on S2 to t = 100 (L = 544, where the interior holds most
 * nodes) L at dx = 0.0156, 0.0078, 0.0039 moved by 6e-6, 2e-6, 4e-6 from 8 dx
 * to 16 dx (1.1e-4, 1.5e-5, 2e-6 to 32 dx, with 630 rejected steps at the
 * coarsest), against level differences of 8.9e-3 and 2.3e-3; 16 dx halves
 * S2's nodes (S3 and two-part-mixed then happened to need a level more
 * than with 8 dx: 0.035 against 0.024 s, 0.12 against 0.05 s).  So the
 * target is g = 1 within GP_ENDS_WIDTH ell of the ends (and of the interface
 * of two parts), GP_ENDS_COARSEN elsewhere, graded by GP_ADAPT_GRADE; g
 * depends on the geometry only, so halving dx halves every element. */
#define GP_ENDS_WIDTH 2.0
#define GP_ENDS_COARSEN 16.0

/* Grading of the targets tg in position (neighbouring targets within GP_ADAPT_GRADE). */
static void adapt_grade(const gp_stepper *s, double *tg, double ell) {
  const int n = s->n;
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
}

/* Target sizes g (in units of dx) at the nodes of the current mesh into tg. */
static int adapt_target(gp_stepper *s, double *tg) {
  const int n = s->n;
  double ell = s->m.part[0].ell;
  if (s->m.nparts == 2 && s->m.part[1].ell < ell)
    ell = s->m.part[1].ell;
  if (s->o.mesh == GP_MESH_ENDS) {
    const double xl = s->x[0], xr = s->x[n - 1], xi = s->x[s->nel_l], wd = GP_ENDS_WIDTH * ell;
    const int two = s->m.nparts == 2;
    for (int i = 0; i < n; i++) {
      double dist = fmin(s->x[i] - xl, xr - s->x[i]);
      if (two)
        dist = fmin(dist, fabs(s->x[i] - xi));
      tg[i] = dist < wd ? 1.0 : GP_ENDS_COARSEN;
    }
    adapt_grade(s, tg, ell);
    return 0;
  }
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
  adapt_grade(s, tg, ell);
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
  const int adaptive =
      s->o.scheme == GP_SCHEME_ACCURATE && (s->o.mesh == GP_MESH_ADAPTIVE || s->o.mesh == GP_MESH_ENDS);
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
/* Split meshes: steps aim at the largest element's reaching dx (1 + GP_SPLIT_SLACK). */
#ifndef GP_SPLIT_SLACK
#define GP_SPLIT_SLACK 1e-3
#endif

/* The window `loc` (GP_REMESH_LOCATE, or wider with ark4: gp_stp_remesh_window in stepper.c): the
 * remeshing happens with the largest element (ratio) in [dx, dx (1 + loc)].  The predictions below
 * take the largest element to grow exponentially (at a constant strain rate: ln(size) linear in time,
 * which is what a stretching element does), aiming at dx (1 + loc/2): the linear prediction they
 * replace fell short of the convex growth and overshot by 3-5% of dx, so that with a 1% window every
 * remeshing step was retaken (sigma_b=3 eta=4 at dx = 0.0078: 123 retakes in 251 steps, none now). */
double gp_stp_remesh_shorten(double dx, double loc, double before, double after) {
  if (!(after > dx * (1.0 + loc)) || !(before < dx))
    return 1.0;
  const double aim = dx * (1.0 + 0.5 * loc);
  double f = before > 0 ? log(aim / before) / log(after / before) : (aim - before) / (after - before);
  return f < 0.02 ? 0.02 : f > 0.98 ? 0.98 : f;
}

/* After an accepted step of length h in which the largest element went from
 * `before` to `after`: the next step, no longer than the predicted instant it
 * reaches the remeshing size (so that steps land on the remeshing
 * instead of overshooting it and being retaken). */
double gp_stp_remesh_cap(double h_next, double h, double dx, double loc, double before, double after) {
  if (!(after > before) || !(after < dx))
    return h_next;
  const double aim = dx * (1.0 + 0.5 * loc);
  double hc = before > 0 ? h * log(aim / after) / log(after / before) : (aim - after) * h / (after - before);
  return hc < h_next ? hc : h_next;
}

double gp_stp_remesh_first(double h_next, double h, double dx, double loc, double before, double after, double now) {
  if (!(before > 0) || !(after > before) || !(now > 0) || !(now < dx))
    return h_next;
  double hc = h * log(dx * (1.0 + 0.5 * loc) / now) / log(after / before);
  return hc > 0 && hc < h_next ? hc : h_next;
}

/* After an accepted step of length h in which the largest element went from `before` to `after`:
 * the next step, no longer than the linear prediction of when it reaches dx (1 + GP_SPLIT_SLACK).
 * (Aiming at every element's crossing instead made L independent of the output times to 8e-7
 * rather than 1.4e-6 on imposed-threshold at dx = 0.125, but took 27-84x the steps on
 * sigma_b=3 eta=4: the elements of a split mesh reach dx one by one.) */
double gp_stp_split_cap(double h_next, double h, double dx, double before, double after) {
  double g = (after - before) / h;
  if (!(g > 0) || !(after < dx))
    return h_next;
  double hc = (dx * (1.0 + GP_SPLIT_SLACK) - after) / g;
  return hc < h_next ? hc : h_next;
}

int gp_stp_needs_remesh(const gp_stepper *s) {
  if (s->o.mesh == GP_MESH_ADAPTIVE || s->o.mesh == GP_MESH_ENDS)
    return gp_stp_max_ratio(s, s->x) > 1.0;
  double lim = s->o.dx;
  for (int k = 0; k < s->n - 1; k++)
    if (s->x[k + 1] - s->x[k] > lim)
      return 1;
  return 0;
}

/* Two elements at a time in SSE2: the same divisions and comparisons (maxpd keeps the running maximum
 * when a ratio is NaN, as the scalar `d > m ? d : m`), so the same value. */
double gp_stp_max_ratio(const gp_stepper *s, const double *x) {
  double m = 0;
  int k = 0;
#if defined(__SSE2__)
  {
    const double *restrict ha = s->ha;
    __m128d vm = _mm_setzero_pd();
    for (; k + 2 <= s->n - 1; k += 2)
      vm = _mm_max_pd(_mm_div_pd(_mm_sub_pd(_mm_loadu_pd(x + k + 1), _mm_loadu_pd(x + k)), _mm_loadu_pd(ha + k)), vm);
    double a[2];
    _mm_storeu_pd(a, vm);
    m = a[0] > m ? a[0] : m;
    m = a[1] > m ? a[1] : m;
  }
#endif
  for (; k < s->n - 1; k++) {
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

/* ---- local splitting (accurate scheme, --mesh split) ----------------------
 * After an accepted step, every element longer than dx is cut into q =
 * ceil(GP_BUILD_RATIO len/dx) equal pieces; no other node moves.  The new
 * nodes' X and rho are interpolated linearly along the element.  Both are
 * exact for the discrete state: x(X) is P1, so X is linear in x inside an
 * element (the pieces have the parent's stretch), and the P1 interpolant of
 * rho is unchanged by nodes placed on it.  The cell contents c = rho M of the
 * new dual cells keep the total exactly (the trapezoid rule of a linear
 * function on the element equals that on its pieces), and c of the untouched
 * nodes changes only by the lost part of the parent's dual cell.  So a split
 * adds no transfer error, unlike remeshing the whole part (X and rho of every
 * node interpolated: an O(dx^2) error at each of S2's ~110 remeshings), and
 * its instant need not be located: a split one step later changes the
 * discretisation only over that step. */
/* Elements shorter than GP_SPLIT_MERGE dx lose a node (merged with the shorter neighbour). */
#define GP_SPLIT_MERGE 0.25
/* When an element exceeds dx, all elements longer than GP_SPLIT_BATCH dx are split with it. */
#ifndef GP_SPLIT_BATCH
#define GP_SPLIT_BATCH 1.0
#endif

/* Remove interior nodes next to elements shorter than GP_SPLIT_MERGE dx (the node shared with the
 * shorter neighbour; ends and the interface stay; removed nodes at least 3 apart, so that each kept
 * node loses at most one neighbour).  X of the kept nodes is unchanged; the removed node's content is
 * given to its two neighbours so that they keep their density to second order and the three together
 * keep their total exactly: c' = rho M' + delta/2 each, delta = (c_{j-1} + c_j + c_{j+1}) -
 * (rho_{j-1} M'_{j-1} + rho_{j+1} M'_{j+1}), which is O(h^3 rho'') (0 for a linear rho).  Unlike a
 * split, this is a transfer error (the P1 interpolant loses the kink at x_j), but only where the tissue
 * has been compressed to a quarter of dx.  Returns the number of nodes removed. */
static int split_coarsen(gp_stepper *s) {
  const int n = s->n;
  const double hmin = GP_SPLIT_MERGE * s->o.dx;
  int cnt = 0, last = -10;
  /* the removal marks go into the scratch w1 (as 0/1) */
  double *mark = s->w1;
  for (int i = 0; i < n; i++)
    mark[i] = 0;
  for (int k = 0; k < n - 1; k++) {
    if (!(s->x[k + 1] - s->x[k] < hmin))
      continue;
    double hl = k > 0 ? s->x[k] - s->x[k - 1] : INFINITY, hr = k < n - 2 ? s->x[k + 2] - s->x[k + 1] : INFINITY;
    int j = hl < hr ? k : k + 1; /* the node shared with the shorter neighbour */
    int ok = j > 0 && j < n - 1 && !(s->m.nparts == 2 && j == s->nel_l) && j - last >= 3;
    if (!ok) { /* the other neighbour */
      j = j == k ? k + 1 : k;
      ok = j > 0 && j < n - 1 && !(s->m.nparts == 2 && j == s->nel_l) && j - last >= 3;
    }
    if (!ok)
      continue;
    mark[j] = 1;
    last = j;
    cnt++;
  }
  if (!cnt)
    return 0;
  if (s->active)
    gp_stp_nodal_density(s, s->x, s->c); /* rho of the current state (checked by the step) */
  /* compact in place: kept nodes keep x, X, rho, c; the interface index moves left */
  int w = 0, nel_l = s->nel_l, new_l = nel_l;
  for (int i = 0; i < n; i++) {
    if (mark[i] > 0) {
      if (i < nel_l)
        new_l--;
      continue;
    }
    s->x[w] = s->x[i];
    s->X[w] = s->X[i];
    if (s->active) {
      s->rho[w] = s->rho[i];
      s->co[w] = s->c[i];
    }
    w++;
  }
  if (s->active) {
    /* old contents of the removed nodes, in order, into the scratch d */
    int r = 0;
    for (int i = 0; i < n; i++)
      if (mark[i] > 0)
        s->d[r++] = s->c[i];
    gp_stp_dual_lengths(w, s->x, s->M);
    for (int i = 0; i < w; i++)
      s->c[i] = (s->dirichlet && (i == 0 || i == w - 1) ? s->rho_bc : s->rho[i]) * s->M[i];
    /* each removed node sits between kept nodes a = its left neighbour and a + 1 */
    r = 0;
    int kept = -1;
    for (int i = 0; i < n; i++) {
      if (mark[i] > 0) {
        int a = kept, b = kept + 1; /* new indices of the neighbours */
        double before = s->co[a] + s->d[r++] + s->co[b];
        double delta = before - s->c[a] - s->c[b];
        int da = s->dirichlet && a == 0, db = s->dirichlet && b == w - 1;
        if (!da && !db) {
          s->c[a] += 0.5 * delta;
          s->c[b] += 0.5 * delta;
        } else if (!da)
          s->c[a] += delta;
        else if (!db)
          s->c[b] += delta;
      } else
        kept++;
    }
  }
  s->n = w;
  s->nel_l = s->m.nparts == 2 ? new_l : w - 1;
  return cnt;
}

static int split_done(gp_stepper *s, int removed) {
  if (removed) {
    s->remeshes++;
    s->vvalid = 0;
  }
  return GP_OK;
}
static int split_pieces(double len, double dx) {
  int q = gp_stp_elements_for(len, dx);
  return q < 2 ? 2 : q;
}

int gp_stp_split(gp_stepper *s) {
  int removed = split_coarsen(s);
  const int n = s->n;
  const double dx = s->o.dx;
  int add = 0;
  if (!(gp_stp_max_element(n, s->x) > dx))
    return split_done(s, removed);
  const double cut = GP_SPLIT_BATCH * dx;
  for (int k = 0; k < n - 1; k++) {
    double len = s->x[k + 1] - s->x[k];
    if (len > cut)
      add += split_pieces(len, dx) - 1;
  }
  if (add == 0)
    return split_done(s, removed);
  if (n + add > s->cap)
    return gp_error(GP_ENOMEM,
                    "the tissue has grown to L = %.6g at t = %.6g and needs %d nodes at dx = %.3g, more than the %d "
                    "allocated; raise the node capacity or dx",
                    s->x[n - 1] - s->x[0], s->t, n + add, dx, s->cap);
  if (s->active) {
    int f = gp_stp_nodal_density(s, s->x, s->c);
    if (f)
      return gp_error(GP_EUNSTABLE, "the state at t = %.9g cannot be split: %s", s->t, gp_stp_fault_text(f));
  }
  /* old arrays into scratch: xo = x, co = X, w2 = rho; then written back from the right */
  memcpy(s->xo, s->x, (size_t)n * sizeof(double));
  memcpy(s->co, s->X, (size_t)n * sizeof(double));
  if (s->active)
    memcpy(s->w2, s->rho, (size_t)n * sizeof(double));
  int j = 0, nel_l = s->nel_l, new_l = nel_l;
  for (int k = 0; k < n - 1; k++) {
    s->x[j] = s->xo[k];
    s->X[j] = s->co[k];
    if (s->active)
      s->rho[j] = s->w2[k];
    j++;
    double len = s->xo[k + 1] - s->xo[k];
    if (len > cut) {
      int q = split_pieces(len, dx);
      for (int r = 1; r < q; r++) {
        double th = (double)r / q;
        s->x[j] = s->xo[k] + th * len;
        s->X[j] = s->co[k] + th * (s->co[k + 1] - s->co[k]);
        if (s->active)
          s->rho[j] = s->w2[k] + th * (s->w2[k + 1] - s->w2[k]);
        j++;
      }
      if (k < nel_l)
        new_l += q - 1;
    }
  }
  s->x[j] = s->xo[n - 1];
  s->X[j] = s->co[n - 1];
  if (s->active)
    s->rho[j] = s->w2[n - 1];
  const int nn = j + 1;
  s->n = nn;
  s->nel_l = s->m.nparts == 2 ? new_l : nn - 1;
  if (s->active) {
    gp_stp_dual_lengths(nn, s->x, s->M);
    for (int i = 0; i < nn; i++)
      s->c[i] = s->rho[i] * s->M[i];
  }
  s->remeshes++;
  s->vvalid = 0;
  return GP_OK;
}
