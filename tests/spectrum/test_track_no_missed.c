/*
 * test_track_no_missed.c - spectrum.track_no_missed: track's events against
 * a brute-force scan on paths through the stability map.  rho_bc = rho0: the
 * reference is the 2x2 closed form of every mode n = 1..20 (the number of
 * eigenvalues with re > 0) at 200 parameter values per path, independent of
 * the pencil; rho_bc = neumann: the dense cosine pencil (track's own
 * discretisation, N = 48) at 200 values, so the test checks the
 * continuation, not the discretisation.  Every interval of the fine scan in
 * which the count changes must hold a crossing event of track (run on only
 * 8 steps per path, following K = 6 modes), within one fine step: zero
 * missed changes of stability.  The located crossing must also have
 * |re| <= 1e-8 (located to 1e-10 in the parameter or better).
 */
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "growphase/gp_params.h"
#include "growphase/gp_status.h"
#include "growphase/gp_spectrum.h"

enum { NF = 200 };

static int count_rho0(const gp_model *m) {
  int c = 0;
  for (int n = 1; n <= 20; n++) {
    double re[2], im[2];
    gp_spectrum_active_mode(m, n, re, im);
    c += (re[0] > 0) + (re[1] > 0);
  }
  return c;
}

static int count_neumann(const gp_model *m) {
  int dim;
  gp_spectrum_system_dim(m, GP_BASIS_COSINE, 48, &dim);
  gp_spectrum_system *s = gp_spectrum_system_alloc(dim);
  gp_spectrum_eig *e = malloc((size_t)dim * sizeof *e);
  int n = 0, c = 0;
  if (!gp_spectrum_assemble(m, GP_BASIS_COSINE, 48, s) && !gp_spectrum_solve_dense(s, 40, e, &n))
    for (int j = 0; j < n; j++)
      c += e[j].re > 0;
  gp_spectrum_system_free(s);
  free(e);
  return c;
}

static void path(const char *name, const char *fixed, const char *rho_bc, const char *vary, double a, double b) {
  gp_params p;
  gp_params_init(&p);
  gp_params_assign(&p, fixed);
  gp_params_assign(&p, rho_bc);
  int id = gp_param_lookup(vary);
  double v[8];
  for (int i = 0; i < 8; i++)
    v[i] = a + (b - a) * i / 7.0;
  gp_track_opts o;
  gp_track_opts_defaults(&o);
  gp_track_result r;
  char what[300];
  int st = gp_spectrum_track(&p, id, v, 8, &o, &r);
  snprintf(what, sizeof what, "%s: track ran", name);
  check_true(what, st == GP_OK);
  if (st)
    return;
  int neu = strstr(rho_bc, "neumann") != NULL, missed = 0, changes = 0, prev = -1;
  double h = (b - a) / (NF - 1), xprev = a;
  for (int i = 0; i < NF; i++) {
    double x = a + h * i;
    char asg[80];
    snprintf(asg, sizeof asg, "%s=%.17g", vary, x);
    gp_params q = p;
    gp_params_assign(&q, asg);
    gp_model m;
    gp_model_from_params(&q, &m, 1, 0);
    int c = neu ? count_neumann(&m) : count_rho0(&m);
    if (i > 0 && c != prev) {
      changes++;
      int found = 0;
      for (int k = 0; k < r.nevents; k++)
        if (r.ev[k].type == GP_TRACK_CROSSING && r.ev[k].param >= xprev - h && r.ev[k].param <= x + h &&
            fabs(r.ev[k].re) <= 1e-8)
          found = 1;
      if (!found) {
        missed++;
        printf("FAIL detail: %s: the count goes %d -> %d in [%.10g, %.10g] and track has no crossing there\n", name,
               prev, c, xprev, x);
      }
    }
    prev = c, xprev = x;
  }
  snprintf(what, sizeof what, "%s: %d changes of the unstable count in the fine scan, %d missed by track (%d events)",
           name, changes, missed, r.nevents);
  check_true(what, missed == 0);
  gp_track_result_free(&r);
}

int main(void) {
  path("rho0, zeta 0.4..3.5 at kappa 0.1", "kappa=0.1", "rho_bc=rho0", "zeta", 0.4, 3.5);
  path("rho0, kappa 0.01..1 at zeta 2", "zeta=2", "rho_bc=rho0", "kappa", 0.01, 1);
  path("rho0, kappa 0.01..1 at zeta 3", "zeta=3", "rho_bc=rho0", "kappa", 0.01, 1);
  /* up to zeta = 2.3 (at most ~30 unstable eigenvalues): beyond, the unstable modes reach n ~ N/2 = 24, where
   * the brute-force count (all eigenvalues) and the resolved set of track (< 1% weight in the upper half of the
   * basis) differ by definition */
  path("neumann, zeta 0.4..2.3 at kappa 0.1", "kappa=0.1", "rho_bc=neumann", "zeta", 0.4, 2.3);
  path("neumann, kappa 0.01..1 at zeta 2", "zeta=2", "rho_bc=neumann", "kappa", 0.01, 1);
  return check_summary();
}
