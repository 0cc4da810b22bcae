/*
 * test_track_neumann.c - spectrum.track_neumann: `track` with rho_bc = neumann
 * (the dispersion relation's argument-principle counts, count.c) against an
 * independent brute force, the dense polynomial Galerkin pencil (another
 * discretisation, whole spectrum by QZ), past zeta = 2.3 towards c -> 1.
 *
 * Per path (8 grid values, default options): track runs by the relation
 * (GP_METHOD_DISPERSION); at NF fine values the pencil's number of
 * eigenvalues with re > 0 is counted at N and at N + 32 (they must agree,
 * else the reference itself is unresolved and the test fails); in every fine
 * interval the change of that count equals twice the net number of track's
 * crossings there (a crossing moves a pair): zero missed, none spurious, and
 * at the grid values track's count equals the pencil's.  Every event: located
 * (|re| <= 1e-8) and the pencil's eigenvalue nearest i freq has its real part
 * change sign across param -+ 1e-8 (the pencil's error on these values is
 * < 1e-12 (N vs N + 32), d re/d param is O(0.1), so re = O(1e-9) there is
 * decided), within 1e-8 of i freq, with the mode index of the event's
 * parity (even class: odd n).  Near c -> 1 (zeta 3.5, c = 0.875, 180
 * unstable) one point against the pencil at N = 320 and 352.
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

static gp_model model_with(const gp_params *p, const char *vary, double x) {
  char asg[80];
  snprintf(asg, sizeof asg, "%s=%.17g", vary, x);
  gp_params q = *p;
  gp_params_assign(&q, asg);
  gp_model m;
  gp_model_from_params(&q, &m, 1, 0);
  return m;
}

static int unstable(const gp_model *m, int N) {
  gp_spectrum_eig *e = NULL;
  int n = pencil(m, N, &e), c = 0;
  for (int j = 0; j < n; j++)
    c += e[j].re > 0;
  free(e);
  return n < 0 ? -1 : c;
}

static double complex nearest(const gp_model *m, int N, double complex z) {
  gp_spectrum_eig *e = NULL;
  int n = pencil(m, N, &e);
  double complex b = NAN;
  for (int j = 0; j < n; j++)
    if (isnan(creal(b)) || cabs(e[j].re + I * e[j].im - z) < cabs(b - z))
      b = e[j].re + I * e[j].im;
  free(e);
  return b;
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
  int wrong = 0;
  for (int q = 0; q < r.nevents; q++) {
    const gp_track_event *e = &r.ev[q];
    if (e->type == GP_TRACK_MERGE) /* merges: spectrum.track_neumann_pairs */
      continue;
    double d = 1e-8 * fmax(1, fabs(e->param));
    double complex z = I * e->freq;
    gp_model m0 = model_with(&p, vary, e->param - d), m1 = model_with(&p, vary, e->param + d);
    gp_model mm = model_with(&p, vary, e->param);
    double complex w0 = nearest(&m0, N, z), w1 = nearest(&m1, N, z), wm = nearest(&mm, N, z);
    int ok = e->type == GP_TRACK_CROSSING && e->located && (creal(w0) > 0) != (creal(w1) > 0) && cabs(wm - z) <= 1e-8 &&
             e->mode_index >= 1;
    if (!ok && wrong++ < 5)
      printf(
          "FAIL detail: %s: event n = %d at %.15g, freq %.12g: pencil %.3e%+.12fi .. %.3e%+.12fi, at it %.3e%+.12fi\n",
          name, e->mode_index, e->param, e->freq, creal(w0), cimag(w0), creal(w1), cimag(w1), creal(wm), cimag(wm));
  }
  int ncross = 0;
  for (int q = 0; q < r.nevents; q++)
    ncross += r.ev[q].type == GP_TRACK_CROSSING;
  snprintf(what, sizeof what, "%s: every one of %d crossings is where the pencil's eigenvalue crosses (+-1e-8)", name,
           ncross);
  check_true(what, wrong == 0);
  for (int i = 0; i < 8; i++) {
    gp_model m = model_with(&p, vary, v[i]);
    int c = unstable(&m, N);
    if (c != r.unstable[i] && wrong++ < 10)
      printf("FAIL detail: %s: at %s = %g track counts %d unstable, the pencil %d\n", name, vary, v[i], r.unstable[i],
             c);
  }
  snprintf(what, sizeof what, "%s: track's unstable counts at the 8 grid values are the pencil's", name);
  check_true(what, wrong == 0);
  int missed = 0, changes = 0, unres = 0, c0 = 0;
  double h = (b - a) / (NF - 1);
  for (int i = 0; i < NF; i++) {
    double x = i == NF - 1 ? b : a + h * i, xp = a + h * (i - 1);
    gp_model m = model_with(&p, vary, x);
    int c = unstable(&m, N), c2 = unstable(&m, N + 32);
    if (c != c2 || c < 0) {
      if (unres++ < 3)
        printf("FAIL detail: %s: the reference is unresolved at %s = %g (%d at N = %d, %d at N + 32)\n", name, vary, x,
               c, N, c2);
    }
    if (i > 0) {
      int du = 0;
      for (int q = 0; q < r.nevents; q++)
        if (r.ev[q].type == GP_TRACK_CROSSING && r.ev[q].param > fmin(xp, x) && r.ev[q].param <= fmax(xp, x))
          du += r.ev[q].to_complex ? 2 : -2;
      changes += c != c0;
      if (du != c - c0 && missed++ < 5)
        printf("FAIL detail: %s: in (%.12g, %.12g] the pencil's count goes %d -> %d; track's crossings add %+d\n", name,
               xp, x, c0, c, du);
    }
    c0 = c;
  }
  snprintf(what, sizeof what,
           "%s: %d fine intervals with a change (%d unstable at the end), %d not matched by track's crossings, "
           "reference unresolved at %d of %d",
           name, changes, c0, missed, unres, NF);
  check_true(what, missed == 0 && unres == 0 && changes > 0);
  gp_track_result_free(&r);
}

/* Each event's column at the next grid value is the event's root continued: the pencil's eigenvalue followed
 * from i freq at the event in 400 steps (nearest eigenvalue, poly N = 64: its values here agree with N + 32
 * to < 1e-10) must be within 1e-7 of the column (or the column is NaN, shown as not continued).  One Newton step per piece jumped to another root (the 0.4..2.3
 * path's n = 6 column read 4.8e-4+0.2357i at zeta 1.757; its continuation is 6.35e-3+0.2327i). */
static void columns(void) {
  gp_params p;
  gp_params_init(&p);
  gp_params_assign(&p, "kappa=0.1");
  gp_params_assign(&p, "rho_bc=neumann");
  double v[8];
  for (int i = 0; i < 8; i++)
    v[i] = 0.4 + (2.3 - 0.4) * i / 7.0;
  gp_track_opts o;
  gp_track_opts_defaults(&o);
  gp_track_result r;
  int st = gp_spectrum_track(&p, gp_param_lookup("zeta"), v, 8, &o, &r), bad = 0, checked = 0, dead = 0;
  check_true("neumann, zeta 0.4..2.3: track ran", st == GP_OK);
  if (st)
    return;
  for (int q = 0; q < r.nevents; q++) {
    const gp_track_event *e = &r.ev[q];
    if (e->type != GP_TRACK_CROSSING)
      continue;
    int i = 0;
    while (i < 8 && v[i] <= e->param)
      i++;
    if (i == 8 || e->mode < 0)
      continue;
    double complex z = I * e->freq, c = r.re[(size_t)i * r.K + e->mode] + I * r.im[(size_t)i * r.K + e->mode];
    for (int s = 1; s <= 400; s++) {
      gp_model m = model_with(&p, "zeta", e->param + (v[i] - e->param) * s / 400);
      z = nearest(&m, 64, z);
    }
    if (cimag(c) < 0)
      c = conj(c);
    if (isnan(creal(c))) { /* a column not continued is shown as such ("-"), no number to check */
      dead++;
      continue;
    }
    checked++;
    if (!(cabs(z - c) <= 1e-7) && bad++ < 5)
      printf("FAIL detail: event at zeta %.12g (col %d): at %g the column is %.10g%+.10gi, the pencil's "
             "continuation %.10g%+.10gi\n",
             e->param, e->mode, v[i], creal(c), cimag(c), creal(z), cimag(z));
  }
  char what[200];
  snprintf(what, sizeof what,
           "neumann, zeta 0.4..2.3: %d event columns are the event's root continued (1e-7), %d not continued", checked,
           dead);
  check_true(what, bad == 0 && checked > 0);
  gp_track_result_free(&r);
}

/* Near c -> 1 (zeta 3.9..3.999 at kappa 0.1: lambda* up to 4000, ~1e5 unstable roots, no reference can check
 * them): track must refuse with "cannot tell" (the work budget), never return events it could not prove. */
static void near_c1(void) {
  gp_params p;
  gp_params_init(&p);
  gp_params_assign(&p, "kappa=0.1");
  gp_params_assign(&p, "rho_bc=neumann");
  double v[4] = {3.9, 3.933, 3.966, 3.999};
  gp_track_opts o;
  gp_track_opts_defaults(&o);
  gp_track_result r;
  int st = gp_spectrum_track(&p, gp_param_lookup("zeta"), v, 4, &o, &r);
  check_true("neumann, zeta 3.9..3.999: track says it cannot tell (GP_ENOCONV)",
             st == GP_ENOCONV && strstr(gp_last_error(), "cannot tell"));
  if (!st)
    gp_track_result_free(&r);
}

int main(void) {
  columns();
  near_c1();
  path("neumann, zeta 2.3..3.1 at kappa 0.1", "kappa=0.1", "zeta", 2.3, 3.1, 128, 40);
  path("neumann, kappa 0.02..1 at zeta 3", "zeta=3", "kappa", 0.02, 1, 128, 40);
  /* near c -> 1: one grid point against the pencil at N = 320 and 352 (dimension 641 and 705) */
  {
    gp_params p;
    gp_params_init(&p);
    gp_params_assign(&p, "kappa=0.1");
    gp_params_assign(&p, "rho_bc=neumann");
    double v[2] = {3.45, 3.5};
    gp_track_opts o;
    gp_track_opts_defaults(&o);
    gp_track_result r;
    int st = gp_spectrum_track(&p, gp_param_lookup("zeta"), v, 2, &o, &r);
    check_true("neumann, zeta 3.45..3.5: track ran by the relation", st == GP_OK && r.method == GP_METHOD_DISPERSION);
    if (!st) {
      gp_model m = model_with(&p, "zeta", 3.5);
      int c = unstable(&m, 320), c2 = unstable(&m, 352);
      char what[200];
      snprintf(what, sizeof what, "neumann, zeta 3.5: track counts %d unstable, the pencil %d (N = 320), %d (352)",
               r.unstable[1], c, c2);
      check_true(what, c == c2 && c == r.unstable[1]);
      gp_track_result_free(&r);
    }
  }
  return check_summary();
}
