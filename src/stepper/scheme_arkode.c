/*
 * scheme_arkode.c - the accurate scheme on SUNDIALS ARKODE's ARKStep
 * (Reynolds, Gardner, Woodward & Chinomona, ACM TOMS 49 (2023) 19), the same
 * additive ARK4(3)6L[2]SA tableau as scheme_ark4.c (ARKODE's built-in
 * ARK436L2SA_ERK_6_3_4 / ARK436L2SA_DIRK_6_3_4) and the same split of
 * y = [x, c]: the velocity, turnover and Dirichlet-end content rates explicit
 * (fe), the diffusion -K(x) rho implicit (fi).  Without a density (imposed
 * drive) or with D = 0 there is no implicit part and ARKStep runs the
 * explicit table alone.
 *
 * The implicit stages are solved by ARKODE's Newton iteration with a custom
 * matrix-embedded linear solver: the c-block of the Newton matrix,
 * I + gamma K M^{-1}, is the SPD tridiagonal system of the backward-Euler
 * diffusion (gp_stp_diffusion_newton); the x-block is the identity (fi has
 * no x component).  The coupling of fi_c to x is left out of the Newton
 * matrix, so the iteration is a modified Newton that fixes x in its first
 * iterate and is exact in c from then on (fi is linear in c at fixed x).
 *
 * Remeshing: ARKODE's root finding locates the instant at which the largest
 * element reaches dx (g = dx - max element, decreasing); the state there
 * (ARKODE's interpolant) is remeshed and the integration restarted on the new
 * mesh by ARKStepResize.  Output rows are ARKODE's interpolant at the output
 * times (ARK_NORMAL: the steps are not cut by them).  Error control: ARKODE's
 * weighted RMS norm of the embedded estimate with the same absolute tolerance
 * as ark4 and rk8pd (1e-3 tol per component, no relative part); ARKODE's own
 * step-size controller (PID).  Errors and warnings are recorded, never printed.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "growphase/gp_status.h"
#include "stepper/stepper_impl.h"

#ifdef GP_HAVE_ARKODE
#include <arkode/arkode_arkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

const int gp_stepper_have_arkode = 1;

typedef struct ak_state {
  SUNContext ctx;
  void *mem;
  N_Vector y; /* [x, c] on the current mesh */
  SUNLinearSolver ls;
  int implicit;   /* the diffusion is treated implicitly */
  long nst, nrej; /* ARKODE's counters read so far (since the last resize) */
  char msg[256];  /* ARKODE's last error or warning */
} ak_state;

static void ak_err(int code, const char *module, const char *function, char *msg, void *ud) {
  (void)code;
  (void)module;
  ak_state *a = ud;
  snprintf(a->msg, sizeof a->msg, "%s: %s", function, msg);
}

/* Fault codes to ARKODE: 1 (recoverable: a smaller step is tried), -1 (NaN: stop). */
static int ak_flag(int f) { return f == 0 ? 0 : f == 2 ? -1 : 1; }

static int ak_fe(double t, N_Vector y, N_Vector ydot, void *ud) {
  (void)t;
  gp_stepper *s = ud;
  const ak_state *a = s->ak;
  const int n = s->n;
  const double *x = N_VGetArrayPointer(y), *c = x + n;
  double *o = N_VGetArrayPointer(ydot);
  int f = gp_stp_solve_velocity(s, x, c, o); /* also the nodal density and f */
  if (f)
    return ak_flag(f);
  if (s->active)
    gp_stp_density_rate(s, x, c, o, o + n, !a->implicit);
  return 0;
}

static int ak_fi(double t, N_Vector y, N_Vector ydot, void *ud) {
  (void)t;
  gp_stepper *s = ud;
  const int n = s->n;
  const double *x = N_VGetArrayPointer(y), *c = x + n;
  double *o = N_VGetArrayPointer(ydot);
  memset(o, 0, (size_t)n * sizeof(double));
  for (int k = 0; k < n - 1; k++)
    if (!(x[k + 1] - x[k] > 0))
      return ak_flag(isfinite(x[k + 1] - x[k]) ? 1 : 2);
  int f = gp_stp_nodal_density(s, x, c);
  if (f)
    return ak_flag(f);
  gp_stp_diffusion_rate(s, x, o + n);
  return 0;
}

static int ak_root(double t, N_Vector y, double *g, void *ud) {
  (void)t;
  gp_stepper *s = ud;
  g[0] = s->o.dx - gp_stp_max_element(s->n, N_VGetArrayPointer(y));
  return 0;
}

/* ---- the linear solver: the tridiagonal Newton correction ---------------- */
static SUNLinearSolver_Type ls_type(SUNLinearSolver S) {
  (void)S;
  return SUNLINEARSOLVER_MATRIX_EMBEDDED;
}
static SUNLinearSolver_ID ls_id(SUNLinearSolver S) {
  (void)S;
  return SUNLINEARSOLVER_CUSTOM;
}
static int ls_setup(SUNLinearSolver S, SUNMatrix A) {
  (void)S;
  (void)A;
  return SUNLS_SUCCESS;
}
static int ls_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, double tol) {
  (void)A;
  (void)tol;
  gp_stepper *s = S->content;
  const ak_state *a = s->ak;
  N_Vector z;
  double gamma;
  if (ARKStepGetCurrentState(a->mem, &z) || ARKStepGetCurrentGamma(a->mem, &gamma))
    return SUNLS_PACKAGE_FAIL_UNREC;
  N_VScale(1.0, b, x); /* the x-block is the identity */
  int f = gp_stp_diffusion_newton(s, N_VGetArrayPointer(z), gamma, N_VGetArrayPointer(x) + s->n);
  return f ? SUNLS_PACKAGE_FAIL_REC : SUNLS_SUCCESS;
}
static int ls_free(SUNLinearSolver S) {
  SUNLinSolFreeEmpty(S);
  return SUNLS_SUCCESS;
}

/* ---- set-up, resize, free ------------------------------------------------ */
static void ak_free(gp_stepper *s) {
  ak_state *a = s->ak;
  if (!a)
    return;
  if (a->mem)
    ARKStepFree(&a->mem);
  if (a->ls)
    SUNLinSolFree(a->ls);
  if (a->y)
    N_VDestroy(a->y);
  if (a->ctx)
    SUNContext_Free(&a->ctx);
  free(a);
  s->ak = NULL;
}

/* A vector holding the current state [x, c] (NULL if out of memory). */
static N_Vector ak_pack(gp_stepper *s, SUNContext ctx) {
  const int n = s->n;
  N_Vector y = N_VNew_Serial((sunindextype)(s->active ? 2 * n : n), ctx);
  if (!y)
    return NULL;
  double *p = N_VGetArrayPointer(y);
  memcpy(p, s->x, (size_t)n * sizeof(double));
  if (s->active)
    memcpy(p + n, s->c, (size_t)n * sizeof(double));
  return y;
}

static void ak_unpack(gp_stepper *s) {
  const ak_state *a = s->ak;
  const int n = s->n;
  const double *p = N_VGetArrayPointer(a->y);
  memcpy(s->x, p, (size_t)n * sizeof(double));
  if (s->active)
    memcpy(s->c, p + n, (size_t)n * sizeof(double));
}

/* Read ARKODE's step counters into the stepper's (they may restart at a resize). */
static void ak_count(gp_stepper *s) {
  ak_state *a = s->ak;
  long nst = 0, att = 0;
  ARKStepGetNumSteps(a->mem, &nst);
  ARKStepGetNumStepAttempts(a->mem, &att);
  if (nst >= a->nst && att - nst >= a->nrej) {
    s->steps += nst - a->nst;
    s->rejected += (att - nst) - a->nrej;
  }
  a->nst = nst;
  a->nrej = att - nst;
}

static int ak_fail(gp_stepper *s, const char *what, int flag) {
  const ak_state *a = s->ak;
  return gp_error(GP_ENOMEM, "the arkode integrator: %s failed (%s%s%s)", what, ARKStepGetReturnFlagName(flag),
                  a && a->msg[0] ? ": " : "", a ? a->msg : "");
}

static int ak_setup(gp_stepper *s) {
  ak_state *a = calloc(1, sizeof *a);
  if (!a)
    return gp_error(GP_ENOMEM, "no memory for the arkode integrator");
  s->ak = a;
  if (SUNContext_Create(NULL, &a->ctx)) {
    a->ctx = NULL;
    ak_free(s);
    return gp_error(GP_ENOMEM, "the arkode integrator: SUNContext_Create failed");
  }
  a->y = ak_pack(s, a->ctx);
  if (!a->y) {
    ak_free(s);
    return gp_error(GP_ENOMEM, "no memory for the arkode state (%d nodes)", s->n);
  }
  a->implicit = s->active && s->m.D > 0;
  a->mem = ARKStepCreate(ak_fe, a->implicit ? ak_fi : NULL, s->t, a->y, a->ctx);
  if (!a->mem) {
    ak_free(s);
    return gp_error(GP_ENOMEM, "the arkode integrator: ARKStepCreate failed");
  }
  int fl = ARKStepSetErrHandlerFn(a->mem, ak_err, a);
  if (!fl)
    fl = ARKStepSetUserData(a->mem, s);
  if (!fl)
    fl = ARKStepSetTableNum(a->mem, a->implicit ? ARKODE_ARK436L2SA_DIRK_6_3_4 : ARKODE_DIRK_NONE,
                            ARKODE_ARK436L2SA_ERK_6_3_4);
  if (!fl)
    fl = ARKStepSStolerances(a->mem, 0.0, gp_stp_atol(s));
  if (!fl)
    fl = ARKStepSetMaxNumSteps(a->mem, 100000000L);
  if (!fl)
    fl = ARKStepSetInitStep(a->mem, 1e-3 * gp_stp_min_tau(&s->m));
  if (!fl)
    fl = ARKStepRootInit(a->mem, 1, ak_root);
  int dir = -1;
  if (!fl)
    fl = ARKStepSetRootDirection(a->mem, &dir);
  if (!fl)
    fl = ARKStepSetNoInactiveRootWarn(a->mem);
  if (!fl && a->implicit) {
    a->ls = SUNLinSolNewEmpty(a->ctx);
    if (!a->ls) {
      ak_free(s);
      return gp_error(GP_ENOMEM, "no memory for the arkode linear solver");
    }
    a->ls->content = s;
    a->ls->ops->gettype = ls_type;
    a->ls->ops->getid = ls_id;
    a->ls->ops->setup = ls_setup;
    a->ls->ops->solve = ls_solve;
    a->ls->ops->free = ls_free;
    fl = ARKStepSetLinearSolver(a->mem, a->ls, NULL);
  }
  if (fl) {
    int st = ak_fail(s, "set-up", fl);
    ak_free(s);
    return st;
  }
  return GP_OK;
}

/* After remeshing at s->t: restart ARKODE from the new mesh's state. */
static int ak_resize(gp_stepper *s) {
  ak_state *a = s->ak;
  ak_count(s);
  N_Vector y = ak_pack(s, a->ctx);
  if (!y)
    return gp_error(GP_ENOMEM, "no memory for the arkode state (%d nodes)", s->n);
  int fl = ARKStepResize(a->mem, y, 1.0, s->t, NULL, NULL);
  N_VDestroy(a->y);
  a->y = y;
  if (!fl && a->implicit)
    fl = ARKStepSetLinearSolver(a->mem, a->ls, NULL);
  if (fl)
    return ak_fail(s, "ARKStepResize", fl);
  long nst = 0, att = 0;
  ARKStepGetNumSteps(a->mem, &nst);
  ARKStepGetNumStepAttempts(a->mem, &att);
  a->nst = nst;
  a->nrej = att - nst;
  return GP_OK;
}

/* Until s->t >= tgt: the state at tgt or at a remeshing instant before it,
 * from ARKODE's interpolant (ARKODE's own time may be beyond). */
static int ak_advance(gp_stepper *s, double tgt, double t_stop, int dense) {
  (void)t_stop;
  (void)dense;
  if (!s->ak) {
    int st = ak_setup(s);
    if (st)
      return st;
  }
  ak_state *a = s->ak;
  while (s->t < tgt - 1e-12 * (1.0 + fabs(tgt))) {
    double tret = s->t;
    a->msg[0] = '\0';
    int fl = ARKStepEvolve(a->mem, tgt, a->y, &tret, ARK_NORMAL);
    ak_count(s);
    if (fl < 0)
      return gp_error(GP_EUNSTABLE,
                      "the accurate scheme (arkode) failed after t = %.9g (last good time): ARKODE %s%s%s; the "
                      "state is the last good one",
                      s->t, ARKStepGetReturnFlagName(fl), a->msg[0] ? ": " : "", a->msg);
    ak_unpack(s);
    s->t = fl == ARK_ROOT_RETURN ? tret : tgt;
    s->vvalid = 0;
    int f = gp_stp_check_state(s, s->x, s->c);
    if (f)
      return gp_error(GP_EUNSTABLE, "the accurate scheme's (arkode) state became invalid at t = %.9g: %s", s->t,
                      gp_stp_fault_text(f));
    if (fl == ARK_ROOT_RETURN || gp_stp_needs_remesh(s)) {
      int st = gp_stp_remesh(s);
      if (!st)
        st = ak_resize(s);
      if (st)
        return st;
    }
  }
  return GP_OK;
}

const gp_stepper_type gp_stepper_type_arkode = {
    .name = "arkode",
    .dense_output = 0, /* its rows are ARKODE's own interpolant */
    .init = NULL,
    .advance = ak_advance,
    .pending_rejected = NULL,
    .free = ak_free,
};

#else /* !GP_HAVE_ARKODE */

const int gp_stepper_have_arkode = 0;

static int ak_unavailable(gp_stepper *s) {
  (void)s;
  return gp_error(GP_EINVAL, "--integrator arkode: this growphase was built without SUNDIALS ARKODE "
                             "(install libsundials-dev and rebuild); use ark4 or rk8pd");
}

static int ak_advance(gp_stepper *s, double tgt, double t_stop, int dense) {
  (void)tgt;
  (void)t_stop;
  (void)dense;
  return ak_unavailable(s);
}

const gp_stepper_type gp_stepper_type_arkode = {
    .name = "arkode",
    .dense_output = 0,
    .init = ak_unavailable,
    .advance = ak_advance,
    .pending_rejected = NULL,
    .free = NULL,
};
#endif
