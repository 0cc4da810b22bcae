/*
 * stiff.c - the stiff integrator of a gp_bif_ode: SUNDIALS CVODE (variable-
 * order BDF, orders 1..5, Newton iteration) with the ODE's exact Jacobian.
 *
 * The tissue's Chebyshev diffusion makes the semi-discrete system stiff (its
 * fastest rate grows like N^4: ~50 at N = 32, ~800 at N = 64), so an explicit
 * method's step is bounded by stability, not accuracy; BDF's is not.
 *
 * State only (n unknowns): a dense SUNMatrix filled from the forward-mode
 * Jacobian (rhs with V = I) and SUNDIALS' dense LU.
 *
 * With the variational equation Phi' = J(y) Phi alongside (n (n + 1)
 * unknowns): the Newton matrix of the augmented system is block lower
 * triangular, diag blocks I - gamma J, the sub-diagonal -gamma (dJ/dy . Phi).
 * CVODE's Newton iteration is run on its block diagonal: SPGMR with the
 * Jacobian-times-vector of the block-diagonal operator (the cached J on every
 * block) and, as left preconditioner, the exact inverse of I - gamma J (one
 * dense LU of order n, n + 1 right-hand sides), so that GMRES converges in one
 * iteration.  This is a modified Newton iteration on the exact nonlinear
 * system of every step: the step's solution and CVODE's local error test are
 * those of the full augmented system (the neglected coupling only slows the
 * Newton convergence, which CVODE monitors).
 */
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bifurcation/bif_impl.h"
#include "growphase/gp_status.h"

#ifdef GP_HAVE_CVODE
#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_spgmr.h>
#include <sunmatrix/sunmatrix_dense.h>

typedef struct cvc {
  const gp_bif_ode *ode;
  int n, var, st, have_J;
  char dom[200]; /* the last out-of-domain state the right-hand side refused (recoverable: CVODE retries
                    with a smaller step; reported only if the integration fails) */
  double *Id, *Jw, *P;
  lapack_int *piv;
  char msg[200];
} cvc;

static int cv_f(sunrealtype t, N_Vector yv, N_Vector fv, void *ud) {
  (void)t;
  cvc *c = ud;
  const double *y = N_VGetArrayPointer(yv);
  double *f = N_VGetArrayPointer(fv);
  int n = c->n;
  int st = c->ode->rhs(c->ode->ctx, y, f, c->var ? n : 0, c->var ? y + n : NULL, c->var ? f + n : NULL);
  if (st == GP_EDOM) { /* a trial state outside the model (e.g. a negative stretch): a step too large */
    snprintf(c->dom, sizeof c->dom, "%s", gp_last_error());
    return 1;
  }
  if (st) {
    if (!c->st)
      c->st = st;
    return -1; /* unrecoverable: the status is kept */
  }
  for (int i = 0; i < n; i++)
    if (!isfinite(f[i]))
      return 1; /* recoverable: CVODE retries with a smaller step */
  return 0;
}

static int cv_jac(sunrealtype t, N_Vector yv, N_Vector fy, SUNMatrix J, void *ud, N_Vector t1, N_Vector t2,
                  N_Vector t3) {
  (void)t;
  (void)fy;
  (void)t1;
  (void)t2;
  (void)t3;
  cvc *c = ud;
  int st = c->ode->rhs(c->ode->ctx, N_VGetArrayPointer(yv), NULL, c->n, c->Id, SM_DATA_D(J));
  if (st && !c->st)
    c->st = st;
  return st ? -1 : 0;
}

static int cv_psetup(sunrealtype t, N_Vector yv, N_Vector fy, sunbooleantype jok, sunbooleantype *jcur,
                     sunrealtype gamma, void *ud) {
  (void)t;
  (void)fy;
  cvc *c = ud;
  int n = c->n;
  if (!jok || !c->have_J) {
    int st = c->ode->rhs(c->ode->ctx, N_VGetArrayPointer(yv), NULL, n, c->Id, c->Jw);
    if (st) {
      if (!c->st)
        c->st = st;
      return -1;
    }
    c->have_J = 1;
    *jcur = SUNTRUE;
  } else {
    *jcur = SUNFALSE;
  }
  size_t nn = (size_t)n * n;
  for (size_t k = 0; k < nn; k++)
    c->P[k] = -gamma * c->Jw[k];
  for (int i = 0; i < n; i++)
    c->P[i + (size_t)i * n] += 1;
  lapack_int info = LAPACKE_dgetrf(LAPACK_COL_MAJOR, n, n, c->P, n, c->piv);
  return info == 0 ? 0 : 1;
}

static int cv_psolve(sunrealtype t, N_Vector yv, N_Vector fy, N_Vector r, N_Vector z, sunrealtype gamma,
                     sunrealtype delta, int lr, void *ud) {
  (void)t;
  (void)yv;
  (void)fy;
  (void)gamma;
  (void)delta;
  (void)lr;
  cvc *c = ud;
  int n = c->n;
  double *zd = N_VGetArrayPointer(z);
  memcpy(zd, N_VGetArrayPointer(r), (size_t)n * (n + 1) * sizeof *zd);
  lapack_int info = LAPACKE_dgetrs(LAPACK_COL_MAJOR, 'N', n, n + 1, c->P, n, c->piv, zd, n);
  return info == 0 ? 0 : -1;
}

/* J v for the block-diagonal operator: the cached J on every block of n */
static int cv_jtimes(N_Vector v, N_Vector Jv, sunrealtype t, N_Vector yv, N_Vector fy, void *ud, N_Vector tmp) {
  (void)t;
  (void)yv;
  (void)fy;
  (void)tmp;
  cvc *c = ud;
  int n = c->n;
  const double *vd = N_VGetArrayPointer(v);
  double *o = N_VGetArrayPointer(Jv);
  for (int b = 0; b <= n; b++) {
    const double *vb = vd + (size_t)b * n;
    double *ob = o + (size_t)b * n;
    for (int i = 0; i < n; i++)
      ob[i] = 0;
    for (int j = 0; j < n; j++) {
      double s = vb[j];
      if (s == 0)
        continue;
      const double *col = c->Jw + (size_t)j * n;
      for (int i = 0; i < n; i++)
        ob[i] += col[i] * s;
    }
  }
  return 0;
}

static void cv_err(int code, const char *module, const char *function, char *msg, void *ud) {
  (void)module;
  cvc *c = ud;
  if (code < 0)
    snprintf(c->msg, sizeof c->msg, "%s: %s", function, msg);
}

int bif_stiff_available(void) { return 1; }

int bif_stiff_integrate(const gp_bif_ode *ode, double *y, double T, double tol, double *Phi, double *obs, int nseg,
                        long *nsteps) {
  int n = ode->n, var = Phi != NULL;
  sunindextype dim = (sunindextype)n * (var ? n + 1 : 1);
  cvc c;
  memset(&c, 0, sizeof c);
  c.ode = ode;
  c.n = n;
  c.var = var;
  SUNContext sctx = NULL;
  void *mem = NULL;
  N_Vector u = NULL;
  SUNMatrix A = NULL;
  SUNLinearSolver LS = NULL;
  int st = GP_OK;
  c.Id = calloc((size_t)n * n, sizeof *c.Id);
  if (var) {
    c.Jw = malloc((size_t)n * n * sizeof *c.Jw);
    c.P = malloc((size_t)n * n * sizeof *c.P);
    c.piv = malloc((size_t)n * sizeof *c.piv);
  }
  if (!c.Id || (var && (!c.Jw || !c.P || !c.piv)))
    st = gp_error(GP_ENOMEM, "bifurcation: no memory for the BDF integrator (n = %d)", n);
  else
    for (int i = 0; i < n; i++)
      c.Id[i + (size_t)i * n] = 1;
  if (!st && SUNContext_Create(NULL, &sctx))
    st = gp_error(GP_ENOMEM, "bifurcation: SUNContext_Create failed");
  if (!st && !(u = N_VNew_Serial(dim, sctx)))
    st = gp_error(GP_ENOMEM, "bifurcation: no memory for the BDF state (dimension %ld)", (long)dim);
  if (!st) {
    double *ud = N_VGetArrayPointer(u);
    memcpy(ud, y, (size_t)n * sizeof *ud);
    if (var) {
      memset(ud + n, 0, (size_t)n * n * sizeof *ud);
      for (int i = 0; i < n; i++)
        ud[n + i + (size_t)i * n] = 1;
    }
    mem = CVodeCreate(CV_BDF, sctx);
    if (!mem)
      st = gp_error(GP_ENOMEM, "bifurcation: CVodeCreate failed");
  }
  int fl = 0;
  if (!st) {
    fl = CVodeSetErrHandlerFn(mem, cv_err, &c);
    if (!fl)
      fl = CVodeInit(mem, cv_f, 0.0, u);
    if (!fl)
      fl = CVodeSetUserData(mem, &c);
    if (!fl)
      fl = CVodeSStolerances(mem, tol, tol);
    if (!fl)
      fl = CVodeSetMaxNumSteps(mem, 100000000L);
    if (!fl)
      fl = CVodeSetStopTime(mem, T);
    if (!fl && !var) {
      A = SUNDenseMatrix(n, n, sctx);
      LS = A ? SUNLinSol_Dense(u, A, sctx) : NULL;
      fl = LS ? CVodeSetLinearSolver(mem, LS, A) : -1;
      if (!fl)
        fl = CVodeSetJacFn(mem, cv_jac);
    } else if (!fl) {
      LS = SUNLinSol_SPGMR(u, SUN_PREC_LEFT, 5, sctx);
      fl = LS ? CVodeSetLinearSolver(mem, LS, NULL) : -1;
      if (!fl)
        fl = CVodeSetJacTimes(mem, NULL, cv_jtimes);
      if (!fl)
        fl = CVodeSetPreconditioner(mem, cv_psetup, cv_psolve);
    }
    if (fl)
      st = gp_error(GP_ENOMEM, "bifurcation: setting up CVODE failed (flag %d%s%s)", fl, c.msg[0] ? ": " : "", c.msg);
  }
  double t = 0;
  if (!st && obs)
    obs[0] = ode->observe ? ode->observe(ode->ctx, y, NULL) : y[0];
  for (int k = 1; !st && k <= nseg && T > 0; k++) {
    double tk = k == nseg ? T : T * k / nseg;
    fl = CVode(mem, tk, u, &t, CV_NORMAL);
    if (c.st)
      st = c.st;
    else if (fl == CV_FIRST_RHSFUNC_ERR && c.dom[0])
      st = gp_error(GP_ENOCONV,
                    "bifurcation: the state to integrate from is outside the model's domain (%s): "
                    "an iterate left it; try --integrator rk8pd, a longer --t-skip or a finer --mesh",
                    c.dom);
    else if (fl < 0 && c.dom[0])
      st = gp_error(GP_ENOCONV,
                    "bifurcation: CVODE BDF failed at t = %g (flag %d): the state left the model's domain "
                    "however small the step (%s); try --integrator rk8pd or a finer --mesh",
                    t, fl, c.dom);
    else if (fl < 0)
      st = gp_error(GP_ENOCONV, "bifurcation: CVODE BDF failed at t = %g (flag %d%s%s)", t, fl, c.msg[0] ? ": " : "",
                    c.msg);
    else if (obs) {
      const double *ud = N_VGetArrayPointer(u);
      obs[k] = ode->observe ? ode->observe(ode->ctx, ud, NULL) : ud[0];
    }
  }
  if (!st && T == 0 && obs)
    for (int k = 1; k <= nseg; k++)
      obs[k] = obs[0];
  if (!st) {
    const double *ud = N_VGetArrayPointer(u);
    for (int i = 0; i < n; i++)
      if (!isfinite(ud[i])) {
        st = gp_error(GP_EOVERFLOW, "bifurcation: the state is not finite at t = %g", t);
        break;
      }
    if (!st) {
      memcpy(y, ud, (size_t)n * sizeof *ud);
      if (var)
        memcpy(Phi, ud + n, (size_t)n * n * sizeof *ud);
    }
  }
  if (nsteps) {
    long ns = 0;
    if (mem)
      CVodeGetNumSteps(mem, &ns);
    *nsteps = ns;
  }
  if (mem)
    CVodeFree(&mem);
  if (LS)
    SUNLinSolFree(LS);
  if (A)
    SUNMatDestroy(A);
  if (u)
    N_VDestroy(u);
  if (sctx)
    SUNContext_Free(&sctx);
  free(c.Id);
  free(c.Jw);
  free(c.P);
  free(c.piv);
  return st;
}

#else

int bif_stiff_available(void) { return 0; }

int bif_stiff_integrate(const gp_bif_ode *ode, double *y, double T, double tol, double *Phi, double *obs, int nseg,
                        long *nsteps) {
  (void)ode;
  (void)y;
  (void)T;
  (void)tol;
  (void)Phi;
  (void)obs;
  (void)nseg;
  (void)nsteps;
  return gp_error(GP_EINVAL, "bifurcation: the BDF integrator needs SUNDIALS CVODE (install libsundials-dev and "
                             "rebuild); use the rk8pd integrator");
}

#endif
