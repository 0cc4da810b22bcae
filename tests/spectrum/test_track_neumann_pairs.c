/*
 * test_track_neumann_pairs.c - spectrum.track_neumann_pairs: `track` with
 * rho_bc = neumann counts the complex pairs over the whole spectrum and
 * locates every merge (two real roots meeting and leaving as a complex pair)
 * and split, against an independent brute force: the dense polynomial
 * Galerkin pencil (another discretisation, whole spectrum by QZ).
 *
 * Reference count at a value: the pencil's eigenvalues with im > 1e-6 outside
 * track's indentation about the real roots' accumulation point mu* = -P0/Ge
 * (|re - mu*| < 0.2 |mu*|, im < 0.05 |mu*|: track does not count there; the
 * number the pencil has there is printed) that are converged (N and N + 32 agree to 1e-8 max(1, |mu|)); the reference is
 * unresolved (and the test fails) where an eigenvalue with im > 1e-6 inside
 * the proven disc |mu| <= 1.05 Rc + 0.01 (gp_neu_complex_bound) is not
 * converged, or where one lies outside it.  Pencil eigenvalues with
 * 0 < im <= 1e-6 are not counted: two real roots of the two classes (which do
 * not interact) that nearly coincide come out of the non-symmetric QZ as such
 * a pair, and a genuine pair has im that small only within ~1e-12 of a merge
 * in the parameter.
 *
 * Per path (8 grid values): track's pair counts at the grid values are the
 * reference's; at NF fine values, in every fine interval the change of the
 * reference count equals the net number of track's merges there (+1 real ->
 * complex, -1 complex -> real): zero missed, none spurious.  Every merge: at
 * param -+ delta (delta = 1e-9 max(1, |param|)) the pencil's eigenvalues
 * nearest the event's mu are two real ones on one side and a complex pair on
 * the other, the way the event says, within 1e-3 of mu (the split there is
 * sqrt(2 |dq/dp| delta) ~ 1e-5, the pencil's error near the double root
 * ~sqrt(1e-16) = 1e-8), with a mode index and frequency 0.
 *
 * The near pairs (those in the indentation, which track counts apart at each
 * grid value, outside a disc about mu* proven to hold only real roots): at the
 * 8 grid values of the three paths and of two more through the region where
 * a pair wanders among the real roots near mu* (zeta 2, kappa 0.52 .. 0.66;
 * kappa 0.6, zeta 1.6 .. 2.4), track's count must equal the refined pencil's
 * (ref_near: the pencil's near-double real roots of the two classes come out
 * of QZ as complex pairs with im up to 5e-4, and genuine pairs there are
 * accurate to only ~1e-5, so each candidate is refined by Newton on the
 * relation; the count itself, which is under test, is the argument principle
 * and the disc's proof).  At least 8 of those values must have near pairs.
 * It can fail: with the inner indentation 16 times the proven disc, 11 values
 * disagree.
 *
 * Edge crossings: on kappa 0.05..1 at zeta 2 with eta = 5 and with D = 5 a
 * complex root crosses the indentation's edge (`pairs` changes with no
 * merge); track must accept it by the near counts (pairs_edge > 0), follow the
 * pairs to the end (the code before stopped at kappa 0.183 and 0.380), and
 * give the pencil's `pairs` and near pairs at the 8 grid values.
 */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "track_grid.h"
#include "pencil.h"
#include "growphase/gp_params.h"
#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"
#include "spectrum/count.h"

static gp_model model_with(const gp_params *p, const char *vary, double x) {
  char asg[80];
  snprintf(asg, sizeof asg, "%s=%.17g", vary, x);
  gp_params q = *p;
  gp_params_assign(&q, asg);
  gp_model m;
  gp_model_from_params(&q, &m, 1, 0);
  return m;
}

/* the reference pair count (-1: unresolved) */
static int ref_pairs(const gp_model *m, int N, int *inside) {
  gp_neu_rel rel;
  if (gp_neu_rel_of(m, 0, &rel))
    return -1;
  double R = 1.05 * gp_neu_complex_bound(&rel) + 0.01, ms = -rel.P0 / rel.Ge;
  gp_spectrum_eig *e1 = NULL, *e2 = NULL;
  int n1 = pencil(m, N, &e1), n2 = pencil(m, N + 32, &e2), c = 0, bad = n1 < 0 || n2 < 0;
  for (int j = 0; j < n1 && !bad; j++) {
    double complex z = e1[j].re + I * e1[j].im;
    if (!(e1[j].im > 1e-6 * fmax(1, cabs(z))))
      continue;
    if (fabs(e1[j].re - ms) < 0.2 * fabs(ms) && e1[j].im < 0.05 * fabs(ms)) {
      (*inside)++; /* in track's indentation about mu*: not counted there (nor here) */
      continue;
    }
    double best = INFINITY;
    for (int k = 0; k < n2; k++)
      best = fmin(best, cabs(z - (e2[k].re + I * e2[k].im)));
    if (best <= 1e-8 * fmax(1, cabs(z)) && cabs(z) > R)
      bad = 1; /* a converged non-real eigenvalue outside the proven disc */
    else if (best <= 1e-8 * fmax(1, cabs(z)))
      c++;
    else if (cabs(z) <= R)
      bad = 1; /* not converged inside the disc */
  }
  free(e1), free(e2);
  return bad ? -1 : c;
}

/* The reference near count (the complex pairs in the box |re - mu*| < 0.2 |mu*|, im < 0.05 |mu*| that track counts
 * apart): the pencil's eigenvalues at N = 192 with im > 1e-9 in a box 10% larger, each refined by Newton on each
 * class's relation (within a quarter of its distance to mu*); the distinct roots that stay non-real
 * (im > 1e-12 |mu|) and lie in the box.  -1 when the pencil could not be solved. */
static int ref_near(const gp_model *m) {
  gp_neu_rel rel[2];
  if (gp_neu_rel_of(m, 0, &rel[0]) || gp_neu_rel_of(m, 1, &rel[1]))
    return -1;
  double ms = -rel[0].P0 / rel[0].Ge, a = fabs(ms);
  gp_spectrum_eig *e = NULL;
  int n = pencil(m, 192, &e), c = 0;
  if (n < 0)
    return -1;
  double complex found[2][64];
  int nf[2] = {0, 0};
  for (int j = 0; j < n; j++) {
    double complex z = e[j].re + I * e[j].im;
    if (!(e[j].im > 1e-9) || fabs(e[j].re - ms) > 0.22 * a || e[j].im > 0.055 * a)
      continue;
    for (int k = 0; k < 2; k++) {
      double complex mu;
      if (gp_neu_newton(&rel[k], z, 0.25 * cabs(z - ms), &mu) || !(fabs(cimag(mu)) > 1e-12 * cabs(mu)))
        continue;
      mu = creal(mu) + I * fabs(cimag(mu));
      if (!(fabs(creal(mu) - ms) < 0.2 * a && cimag(mu) < 0.05 * a))
        continue;
      int dup = 0;
      for (int q = 0; q < nf[k] && !dup; q++)
        dup = cabs(found[k][q] - mu) <= 1e-9 * cabs(mu);
      if (!dup && nf[k] < 64)
        found[k][nf[k]++] = mu, c++;
    }
  }
  free(e);
  return c;
}

/* 1 when the pencil's two eigenvalues nearest x are real (want_real) or a conjugate pair, within 1e-3 of x */
static int near_kind(const gp_model *m, int N, double x, int want_real) {
  gp_spectrum_eig *e = NULL;
  int n = pencil(m, N, &e), i1 = -1, i2 = -1;
  for (int j = 0; j < n; j++) {
    double d = hypot(e[j].re - x, e[j].im);
    if (i1 < 0 || d < hypot(e[i1].re - x, e[i1].im))
      i2 = i1, i1 = j;
    else if (i2 < 0 || d < hypot(e[i2].re - x, e[i2].im))
      i2 = j;
  }
  int ok = i2 >= 0 && hypot(e[i1].re - x, e[i1].im) < 1e-3 && hypot(e[i2].re - x, e[i2].im) < 1e-3;
  if (ok)
    ok = want_real ? e[i1].im == 0 && e[i2].im == 0 : e[i1].im != 0 && e[i1].im == -e[i2].im;
  free(e);
  return ok;
}

static int total_near; /* grid values with near pairs, over the paths */

/* At the 8 grid values: track's near pairs against the refined pencil's (ref_near), and with pairs also
 * `pairs` against the pencil's converged pairs outside the box (ref_pairs, N = 128); counts the values with
 * near pairs into total_near. */
static void grid_near(const char *name, const gp_params *p, const char *vary, const double v[8],
                      const gp_track_result *r, int pairs) {
  int wrong = 0, nnear = 0, inside = 0;
  char what[400];
  for (int i = 0; i < 8; i++) {
    gp_model m = model_with(p, vary, v[i]);
    int c = ref_near(&m), cp = pairs ? ref_pairs(&m, 128, &inside) : r->pairs[i];
    nnear += c > 0;
    if ((c != r->pairs_near[i] || cp != r->pairs[i]) && wrong++ < 10)
      printf("FAIL detail: %s: at %s = %.17g track counts %d pairs + %d near, the pencil %d + %d (refined)\n", name,
             vary, v[i], r->pairs[i], r->pairs_near[i], cp, c);
  }
  snprintf(what, sizeof what, "%s: track's %s at the 8 grid values are the pencil's (%d with near pairs)", name,
           pairs ? "pairs and near pairs" : "near pairs", nnear);
  check_true(what, wrong == 0);
  total_near += nnear;
}

static void path(const char *name, const char *fixed, const char *vary, double a, double b, int N, int NF) {
  gp_params p;
  gp_track_result r;
  double v[8];
  int id;
  char what[400];
  int st = track_grid8(&p, fixed, "rho_bc=neumann", vary, a, b, 0, &id, v, &r);
  snprintf(what, sizeof what, "%s: track ran by the relation (%s)", name, st ? gp_last_error() : "ok");
  check_true(what, st == GP_OK && r.method == GP_METHOD_DISPERSION);
  if (st)
    return;
  int wrong = 0, merges = 0, inside = 0;
  for (int q = 0; q < r.nevents; q++) {
    const gp_track_event *e = &r.ev[q];
    if (e->type != GP_TRACK_MERGE)
      continue;
    merges++;
    double d = 1e-9 * fmax(1, fabs(e->param));
    gp_model m0 = model_with(&p, vary, e->param - d), m1 = model_with(&p, vary, e->param + d);
    /* along increasing param: to_complex means real before, complex after (for an increasing grid) */
    int inc = b > a, real_before = inc ? e->to_complex : !e->to_complex;
    int ok = e->located && e->mode_index >= 1 && e->freq == 0 && near_kind(&m0, N, e->re, real_before) &&
             near_kind(&m1, N, e->re, !real_before);
    if (!ok && wrong++ < 5)
      printf("FAIL detail: %s: merge n = %d at %.15g, mu = %.10g (to_complex %d): the pencil does not change there\n",
             name, e->mode_index, e->param, e->re, e->to_complex);
  }
  snprintf(what, sizeof what, "%s: each of %d merges is where two of the pencil's real eigenvalues meet (+-1e-9)", name,
           merges);
  check_true(what, wrong == 0 && merges > 0);
  for (int i = 0; i < 8; i++) {
    gp_model m = model_with(&p, vary, v[i]);
    int c = ref_pairs(&m, N, &inside);
    if (c != r.pairs[i] && wrong++ < 10)
      printf("FAIL detail: %s: at %s = %g track counts %d pairs, the pencil %d\n", name, vary, v[i], r.pairs[i], c);
  }
  snprintf(what, sizeof what, "%s: track's complex pair counts at the 8 grid values are the pencil's", name);
  check_true(what, wrong == 0);
  grid_near(name, &p, vary, v, &r, 0);
  int missed = 0, changes = 0, unres = 0, c0 = 0;
  double h = (b - a) / (NF - 1);
  for (int i = 0; i < NF; i++) {
    double x = i == NF - 1 ? b : a + h * i, xp = a + h * (i - 1);
    gp_model m = model_with(&p, vary, x);
    int c = ref_pairs(&m, N, &inside);
    if (c < 0 && unres++ < 3)
      printf("FAIL detail: %s: the reference is unresolved at %s = %g\n", name, vary, x);
    if (i > 0) {
      int dp = 0;
      for (int q = 0; q < r.nevents; q++)
        if (r.ev[q].type == GP_TRACK_MERGE && r.ev[q].param > fmin(xp, x) && r.ev[q].param <= fmax(xp, x))
          dp += r.ev[q].to_complex ? 1 : -1;
      changes += c != c0;
      if (dp != c - c0 && missed++ < 5)
        printf("FAIL detail: %s: in (%.12g, %.12g] the pencil's pairs go %d -> %d; track's merges add %+d\n", name, xp,
               x, c0, c, dp);
    }
    c0 = c;
  }
  snprintf(what, sizeof what,
           "%s: %d fine intervals with a change of the pairs (%d at the end), %d not matched by track's merges, "
           "reference unresolved at %d of %d (pencil pairs in the indentation about mu*, not counted: %d)",
           name, changes, c0, missed, unres, NF, inside);
  check_true(what, missed == 0 && unres == 0 && changes > 0);
  gp_track_result_free(&r);
}

/* the near pairs alone, at the 8 grid values of a path where a pair wanders among the real roots near mu*;
 * edge: a path where complex roots cross the indentation's edge (pairs_edge > 0), followed to the end, where
 * `pairs` at the grid values must also be the pencil's */
static void near_path(const char *name, const char *fixed, const char *extra, const char *vary, double a, double b,
                      int edge) {
  gp_params p;
  gp_track_result r;
  double v[8];
  int id = gp_param_lookup(vary);
  char what[800];
  gp_params_init(&p);
  gp_params_assign(&p, fixed);
  gp_params_assign(&p, "rho_bc=neumann");
  if (extra)
    gp_params_assign(&p, extra);
  for (int i = 0; i < 8; i++)
    v[i] = a + (b - a) * i / 7.0;
  gp_track_opts o;
  gp_track_opts_defaults(&o);
  int st = gp_spectrum_track(&p, id, v, 8, &o, &r);
  snprintf(what, sizeof what, "%s: track ran by the relation (%s)", name, st ? gp_last_error() : "ok");
  check_true(what, st == GP_OK && r.method == GP_METHOD_DISPERSION);
  if (st)
    return;
  grid_near(name, &p, vary, v, &r, edge);
  if (edge) {
    snprintf(what, sizeof what,
             "%s: complex roots cross the indentation's edge (%d pieces) and the pairs are followed "
             "to the end (%s)",
             name, r.pairs_edge, isnan(r.pairs_stop) ? "yes" : r.pairs_why);
    check_true(what, r.pairs_edge > 0 && isnan(r.pairs_stop));
  }
  gp_track_result_free(&r);
}

int main(void) {
  path("neumann pairs, zeta 0.4..2.3 at kappa 0.1", "kappa=0.1", "zeta", 0.4, 2.3, 128, 48);
  path("neumann pairs, kappa 0.05..1 at zeta 2", "zeta=2", "kappa", 0.05, 1, 128, 48);
  path("neumann pairs, zeta 2.9..2.3 at kappa 0.1 (descending)", "kappa=0.1", "zeta", 2.9, 2.3, 128, 40);
  near_path("neumann near pairs, kappa 0.52..0.66 at zeta 2", "zeta=2", NULL, "kappa", 0.52, 0.66, 0);
  near_path("neumann near pairs, zeta 1.6..2.4 at kappa 0.6", "kappa=0.6", NULL, "zeta", 1.6, 2.4, 0);
  near_path("neumann edge crossings, kappa 0.05..1 at zeta 2, eta 5", "zeta=2", "eta=5", "kappa", 0.05, 1, 1);
  near_path("neumann edge crossings, kappa 0.05..1 at zeta 2, D 5", "zeta=2", "D=5", "kappa", 0.05, 1, 1);
  check_true("near pairs at 8 grid values at least (the near counts are tested)", total_near >= 8);
  return check_summary();
}
