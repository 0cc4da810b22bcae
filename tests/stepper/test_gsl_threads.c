/*
 * test_gsl_threads.c - the library's GSL-using functions from two threads at
 * once (as sweep --jobs runs them) give the serial results, bit for bit, and
 * GSL's process-global error handler is set once by the library and never
 * restored (src/core/gsl_init.c; before, mixed.c, exact.c and track.c saved
 * and restored it around each call and stepper.c switched it off: a data race
 * by construction).  The race itself cannot be shown deterministically (nor by
 * ThreadSanitizer: the handler is written inside uninstrumented libgsl); what
 * is checked is that the handler is off after the first GSL-using call and
 * unchanged by the threads (the old save/restore fails the first check), and
 * that concurrent results equal the serial ones.
 *
 * Work per thread: the mixed-regime closed form (Brent, gsl_root) on 50
 * tissues, the exact spectrum of a two-part imposed model (Brent) and of S1
 * (Neumann Newton/Brent refinement), a spectrum track along kappa, and short
 * accurate-scheme runs with rk8pd (gsl_odeiv2) and ark4.  Reference: the same
 * calls made serially first.  Tolerance: exact equality - the threads share
 * nothing but GSL's handler pointer and the per-thread error record, so any
 * difference is a bug (a race or shared state), not rounding.
 */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>

#include "growphase/gp_closed.h"
#include "growphase/gp_params.h"
#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"
#include "growphase/gp_stepper.h"

enum { NMIX = 50, K = 6, NTRACK = 8, NOUT = 4 * NMIX + 4 * K + NTRACK * K + 2 };

static gp_part part(double E, double eta, double gamma, double L0) {
  gp_part p = {E, eta, gamma, eta / E, sqrt(eta / gamma), sqrt(eta * gamma), L0};
  return p;
}

static int model_of(const char *const *a, gp_model *m) {
  gp_params p;
  gp_params_init(&p);
  for (int i = 0; a[i]; i++)
    if (gp_params_assign(&p, a[i]))
      return 1;
  return gp_model_from_params(&p, m, 1, 0);
}

typedef struct job {
  double out[NOUT];
  int n;
  int status; /* first failure, GP_OK if none */
  char msg[256];
} job;

static void put(job *j, double v) {
  if (j->n < NOUT)
    j->out[j->n++] = v;
}

static void fail(job *j, int st, const char *what) {
  if (st && !j->status) {
    j->status = st;
    snprintf(j->msg, sizeof j->msg, "%s: %s", what, gp_last_error());
  }
}

static double run_L(const gp_model *m, gp_integrator integ, job *j) {
  gp_stepper_opts o;
  gp_stepper_opts_init(&o);
  o.scheme = GP_SCHEME_ACCURATE;
  o.integrator = integ;
  o.tol = 1e-3;
  o.t_end = 2;
  o.every = 1;
  gp_stepper_traj tr;
  gp_stepper_traj_init(&tr);
  int st = gp_stepper_run(m, &o, &tr, NULL, NULL);
  fail(j, st, integ == GP_INTEGRATOR_RK8PD ? "stepper rk8pd" : "stepper ark4");
  double L = tr.n ? tr.L[tr.n - 1] : NAN;
  gp_stepper_traj_free(&tr);
  return L;
}

static void *work(void *arg) {
  job *j = arg;
  j->n = 0;
  j->status = GP_OK;
  j->msg[0] = '\0';
  for (int k = 0; k < NMIX; k++) {
    double Eg = 0.5 + 0.01 * k, Ea = Eg + 0.2 + 0.013 * k, s = 0.5 * (Eg + Ea), ga = 0.1 + 0.02 * k;
    gp_part g = part(Eg, 0.09, 1.0, 10), a = part(Ea, ga, ga, 5 + k);
    gp_mixed mx;
    fail(j, gp_closed_mixed(&g, &a, s, &mx), "closed mixed");
    put(j, mx.L_stop), put(j, mx.L_naive), put(j, mx.V), put(j, mx.w_grow);
  }
  const char *two[] = {"E_l=1",     "E_r=1.25",    "eta_l=1.5", "gamma_l=1.5", "eta_r=1",
                       "gamma_r=1", "sigma_b=0.5", "L_l0=10",   "L_r0=20",     NULL};
  const char *s1[] = {"zeta=2", "kappa=1", "rho_bc=neumann", NULL}; /* neumann: the exact Newton/Brent path */
  const char *const *models[2] = {two, s1};
  gp_model m[2];
  for (int q = 0; q < 2; q++) {
    if (model_of(models[q], &m[q])) {
      fail(j, GP_EINVAL, "model");
      return NULL;
    }
    gp_spectrum_eig e[K];
    int st = gp_spectrum_exact(&m[q], K, e, NULL);
    fail(j, st, q ? "exact spectrum S1" : "exact spectrum two-part");
    for (int i = 0; i < K; i++)
      put(j, st ? NAN : e[i].re), put(j, st ? NAN : e[i].im);
  }
  gp_params p;
  gp_params_init(&p);
  gp_params_assign(&p, "zeta=2");
  double v[NTRACK];
  for (int i = 0; i < NTRACK; i++)
    v[i] = exp(log(0.01) * i / (NTRACK - 1.0));
  gp_track_opts to;
  gp_track_opts_defaults(&to);
  to.nmodes = K;
  gp_track_result r;
  int st = gp_spectrum_track(&p, GP_P_KAPPA, v, NTRACK, &to, &r);
  fail(j, st, "track");
  for (int i = 0; i < NTRACK * K; i++)
    put(j, st ? NAN : r.re[i]);
  if (!st)
    gp_track_result_free(&r);
  put(j, run_L(&m[1], GP_INTEGRATOR_RK8PD, j));
  put(j, run_L(&m[1], GP_INTEGRATOR_ARK4, j));
  return NULL;
}

int main(void) {
  int fails = 0;
  /* the library has not touched GSL's handler yet (NULL: GSL's default) */
  gsl_error_handler_t *h0 = gsl_set_error_handler(NULL);
  /* one GSL-using call (the closed form): the handler is off after it and
   * stays off (the old save/restore put GSL's aborting default back here) */
  gp_part l = part(1, 1, 1, 15), r = part(3, 1, 1, 15);
  gp_mixed mx;
  int st0 = gp_closed_mixed(&l, &r, 2, &mx);
  gsl_error_handler_t *hm = gsl_set_error_handler(NULL);
  gsl_set_error_handler(hm);
  if (st0 || hm == NULL) {
    printf("FAIL after gp_closed_mixed (status %d) GSL's handler is %p (want the library's 'off', not NULL)\n", st0,
           (void *)hm);
    fails++;
  }
  job serial, par[2];
  work(&serial);
  if (serial.status || serial.n != NOUT) {
    printf("FAIL serial run: %s (%d of %d values)\n", serial.msg, serial.n, NOUT);
    return 1;
  }
  /* after the first use, the library's handler is off (a non-NULL no-op handler) */
  gsl_error_handler_t *h1 = gsl_set_error_handler(NULL);
  gsl_set_error_handler(h1);
  if (h0 != NULL || h1 != hm) {
    printf("FAIL GSL's handler: before the library %p (want NULL), after %p (want the same 'off' as after the first "
           "call)\n",
           (void *)h0, (void *)h1);
    fails++;
  }
  pthread_t th[2];
  for (int t = 0; t < 2; t++)
    if (pthread_create(&th[t], NULL, work, &par[t])) {
      printf("FAIL pthread_create\n");
      return 1;
    }
  for (int t = 0; t < 2; t++)
    pthread_join(th[t], NULL);
  for (int t = 0; t < 2; t++) {
    if (par[t].status || par[t].n != NOUT) {
      printf("FAIL thread %d: %s (%d of %d values)\n", t, par[t].msg, par[t].n, NOUT);
      fails++;
      continue;
    }
    int diff = 0;
    for (int i = 0; i < NOUT; i++)
      if (memcmp(&par[t].out[i], &serial.out[i], sizeof(double)) != 0) {
        if (diff++ < 5)
          printf("FAIL thread %d value %d: %.17g, serial %.17g\n", t, i, par[t].out[i], serial.out[i]);
      }
    fails += diff != 0;
  }
  gsl_error_handler_t *h2 = gsl_set_error_handler(NULL);
  gsl_set_error_handler(h2);
  if (h2 != h1) {
    printf("FAIL GSL's handler changed under the threads (%p, was %p)\n", (void *)h2, (void *)h1);
    fails++;
  }
  printf("%d values per thread (mixed, exact x2, track, rk8pd, ark4); S1 (neumann) L(2): rk8pd %.15g, ark4 %.15g; %s\n",
         NOUT, serial.out[NOUT - 2], serial.out[NOUT - 1], fails ? "FAILED" : "threads equal serial");
  return fails ? 1 : 0;
}
