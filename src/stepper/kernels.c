/*
 * kernels.c - the time-stepper's velocity and diffusion kernels (the method
 * is described in stepper.c): nodal density and regulation, the SPD
 * tridiagonal velocity system solved by one fused assemble-and-eliminate
 * sweep (LDL^T with the pivots from the leading principal minors,
 * minor_pivot) or by the LAPACK dptsv reference path (test knob lapack), the
 * rates of the cell contents, and the backward-Euler diffusion solve.
 */
#include <lapack.h>
#include <math.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#include <immintrin.h>
#endif

#include "growphase/gp_status.h"
#include "stepper/stepper_impl.h"

/* f(rho) = rho (rho_hat - rho)/(rho^2 + rho_s^2) with one division where rho^2
 * cannot overflow (rho, rho_s below 1e150), else gp_regulation's scaled form. */
static inline double regulation(double r, double rho_hat, double rs2) {
  if (r < 1e150 && rs2 < 1e300)
    return r * (rho_hat - r) / (r * r + rs2);
  double f;
  gp_regulation(r, rho_hat, sqrt(rs2), &f, NULL);
  return f;
}

/* Density and f at the nodes from the cell contents c and positions x.  The interior nodes two at a
 * time in SSE2 where both take regulation's one-division form (0 <= rho < 1e150: the usual case),
 * the same operations as the scalar loop (the same bits); a pair that does not is left to the
 * scalar loop, which faults or scales in order as it always has. */
int gp_stp_nodal_density(gp_stepper *s, const double *x, const double *c) {
  int n = s->n;
  const double rho_hat = s->m.rho_hat, rs2 = s->m.rho_s * s->m.rho_s;
  if (!s->M_fresh) /* (ark4's implicit stages have just made them for this x) */
    gp_stp_dual_lengths(n, x, s->M);
  s->M_fresh = 0;
  int i = 0;
#if defined(__SSE2__)
  if (rs2 < 1e300) {
    const double *restrict M = s->M;
    double *restrict rho = s->rho, *restrict fn = s->fn;
    const int lo = s->dirichlet ? 1 : 0, hi = s->dirichlet ? n - 1 : n; /* the nodes c/M gives */
    if (lo == 1) {
      if (!(n > 1))
        goto scalar;
      rho[0] = s->rho_bc;
      if (!isfinite(rho[0]))
        return s->fault = 2;
      if (rho[0] < 0)
        return s->fault = 3;
      fn[0] = regulation(rho[0], rho_hat, rs2);
    }
    const __m128d vh = _mm_set1_pd(rho_hat), vs = _mm_set1_pd(rs2), zero = _mm_setzero_pd(), big = _mm_set1_pd(1e150);
    for (i = lo; i + 2 <= hi; i += 2) {
      const __m128d r = _mm_div_pd(_mm_loadu_pd(c + i), _mm_loadu_pd(M + i));
      if (_mm_movemask_pd(_mm_and_pd(_mm_cmpge_pd(r, zero), _mm_cmplt_pd(r, big))) != 3)
        break;
      _mm_storeu_pd(rho + i, r);
      _mm_storeu_pd(fn + i, _mm_div_pd(_mm_mul_pd(r, _mm_sub_pd(vh, r)), _mm_add_pd(_mm_mul_pd(r, r), vs)));
    }
  }
scalar:
#endif
  for (; i < n; i++) {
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
 * test knob lapack = 1; solve_velocity_fused below is the default).
 * Returns 0, or a fault code (1 lambda <= 0, 2 not finite, 3 rho < 0, 4 LAPACK). */
static int solve_velocity_lapack(gp_stepper *s, const double *x, const double *c, double *v) {
  int n = s->n;
  s->fault = 0;
  if (s->active) {
    int f = gp_stp_nodal_density(s, x, c);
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
static int solve_velocity_sweep(gp_stepper *s, const double *x, const double *vold, double dt, double *xn, double *v) {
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

/* The elements' entries of the velocity system, in a pass of its own with no dependence from element
 * to element: each element's diagonal share dg = eta/dxe + 2 gamma dxe/6, off-diagonal
 * of = gamma dxe/6 - eta/dxe and load se = E (1 - h/dxe) [- zeta (f_k + f_k+1)/2], two elements at a
 * time in SSE2 (the x86-64 baseline; GCC does not vectorise the loop itself: the max and the checks
 * are not IEEE-safe reductions for it).  The very operations of solve_velocity_sweep, each rounded
 * once as there (IEEE division, products and sums are the same bits in a vector lane): the results
 * are the same bits.  Returns 1 if an element is not positive or not finite (the caller then takes
 * the sweep, which reports it in order), else 0, and the largest element in *dxmax. */
static int element_entries(const gp_stepper *s, const double *restrict xe, double *restrict dg, double *restrict of,
                           double *restrict sv, double *dxmax) {
  const int n = s->n, active = s->active;
  const double *restrict X = s->X, *restrict fn = s->fn;
  const double zeta = s->m.zeta;
  double mx = 0.0;
  int bad = 0;
  int k0 = 0;
  for (int p = 0; p < s->m.nparts; p++) {
    const int k1 = p == 0 ? s->nel_l : n - 1;
    const double eta = s->m.part[p].eta, gam6 = s->m.part[p].gamma / 6.0, E = s->m.part[p].E;
    int k = k0;
#if defined(__SSE2__)
    {
      const __m128d veta = _mm_set1_pd(eta), vg6 = _mm_set1_pd(gam6), vE = _mm_set1_pd(E), one = _mm_set1_pd(1.0),
                    two = _mm_set1_pd(2.0), half = _mm_set1_pd(0.5), vz = _mm_set1_pd(zeta), zero = _mm_setzero_pd(),
                    inf = _mm_set1_pd(INFINITY);
      __m128d vmx = _mm_setzero_pd(), ok = _mm_castsi128_pd(_mm_set1_epi32(-1));
      for (; k + 2 <= k1; k += 2) {
        const __m128d dxe = _mm_sub_pd(_mm_loadu_pd(xe + k + 1), _mm_loadu_pd(xe + k));
        ok = _mm_and_pd(ok, _mm_and_pd(_mm_cmpgt_pd(dxe, zero), _mm_cmplt_pd(dxe, inf)));
        vmx = _mm_max_pd(dxe, vmx);
        const __m128d inv = _mm_div_pd(one, dxe), a = _mm_mul_pd(veta, inv), mm = _mm_mul_pd(vg6, dxe);
        const __m128d h = _mm_sub_pd(_mm_loadu_pd(X + k + 1), _mm_loadu_pd(X + k));
        __m128d se = _mm_sub_pd(vE, _mm_mul_pd(_mm_mul_pd(vE, h), inv));
        if (active)
          se = _mm_sub_pd(se,
                          _mm_mul_pd(_mm_mul_pd(vz, half), _mm_add_pd(_mm_loadu_pd(fn + k), _mm_loadu_pd(fn + k + 1))));
        _mm_storeu_pd(dg + k, _mm_add_pd(a, _mm_mul_pd(two, mm)));
        _mm_storeu_pd(of + k, _mm_sub_pd(mm, a));
        _mm_storeu_pd(sv + k, se);
      }
      bad |= _mm_movemask_pd(ok) != 3;
      double m2[2];
      _mm_storeu_pd(m2, vmx);
      mx = m2[0] > mx ? m2[0] : mx;
      mx = m2[1] > mx ? m2[1] : mx;
    }
#endif
    for (; k < k1; k++) {
      const double dxe = xe[k + 1] - xe[k];
      bad |= !(dxe > 0) | !(dxe < INFINITY);
      mx = dxe > mx ? dxe : mx;
      const double inv = 1.0 / dxe, a = eta * inv, mm = gam6 * dxe;
      double se = E - E * (X[k + 1] - X[k]) * inv;
      if (active)
        se -= zeta * 0.5 * (fn[k] + fn[k + 1]);
      dg[k] = a + 2.0 * mm;
      of[k] = mm - a;
      sv[k] = se;
    }
    k0 = k1;
  }
  *dxmax = mx;
  return bad;
}

/* The solve of solve_velocity_sweep in three passes: the positions (with vold), the elements'
 * entries (element_entries: its divisions vectorised), then the elimination, whose row-to-row
 * recurrences are left with one division a row (the pivot's) instead of two, and the back
 * substitution.  Every number is formed by the same operations in the same order as in the single
 * sweep, so the velocity, the positions and dxmax are the same bits (tests/stepper: paper-scheme
 * trajectories against the LAPACK reference path; `simulate SCENE --json --out` bytes unchanged on
 * the twelve reference scenes).  Anything abnormal (an element not positive or not finite, a pivot
 * out of order) is left to the sweep, which reports it as it always has. */
int gp_stp_solve_velocity_fused(gp_stepper *s, const double *x, const double *vold, double dt, double *xn, double *v) {
  const int n = s->n;
  s->fault = 0;
  const double *xe = x;
  if (vold) {
    for (int i = 0; i < n; i++)
      xn[i] = x[i] + dt * vold[i];
    xe = xn;
  }
  double *restrict dg = s->d, *restrict of = s->e, *restrict sv = s->b;
  double dxmax;
  if (element_entries(s, xe, dg, of, sv, &dxmax))
    return solve_velocity_sweep(s, xe, NULL, 0.0, NULL, v);
  double *restrict lf = s->lf, *restrict zf = s->zf;
  const double sb = s->sb;
  double Pm1 = 1.0, Pm2 = 0.0, lk = 0.0, zprev = 0.0;
  double dprev = 0.0, bprev = -sb, eprev = 0.0;
  for (int k = 0; k < n - 1; k++) {
    const double dk = dprev + dg[k], bk = bprev + sv[k];
    double invD;
    if (minor_pivot(dk, eprev, &Pm1, &Pm2, &invD))
      return solve_velocity_sweep(s, xe, NULL, 0.0, NULL, v);
    const double z = bk - lk * zprev;
    zf[k] = z * invD;
    lk = of[k] * invD;
    lf[k + 1] = lk;
    zprev = z;
    eprev = of[k];
    dprev = dg[k];
    bprev = -sv[k];
  }
  {
    double invD;
    if (minor_pivot(dprev, eprev, &Pm1, &Pm2, &invD))
      return solve_velocity_sweep(s, xe, NULL, 0.0, NULL, v);
    v[n - 1] = (bprev + sb - lk * zprev) * invD;
  }
  /* the same operations with the unknown carried in a register (through v, not restrict, each was
   * reloaded from the store just made: twice the chain's latency); the same bits */
  double vi = v[n - 1];
  for (int i = n - 2; i >= 0; i--) {
    vi = zf[i] - lf[i + 1] * vi;
    v[i] = vi;
  }
  s->rhs_evals++;
  s->dxmax = dxmax;
  if (!isfinite(v[0]) || !isfinite(v[n - 1]))
    return s->fault = 2;
  return 0;
}

/* The accurate scheme's solve: the system of gp_stp_solve_velocity_fused eliminated from both ends at
 * once, towards the middle row m = n/2 (a twisted factorisation, "burn at both ends"): rows 0..m-1
 * from the top as there, rows n-1..m+1 from the bottom in the same loop (the same LDL^T recurrence,
 * minor_pivot, on the reversed system), the middle unknown from its Schur complement
 * g = d_m - e_{m-1}^2/D_{m-1} - e_m^2/D'_{m+1} (> 0 for an SPD matrix), and the two back
 * substitutions outwards, again in one loop.  The two halves' recurrences are independent, so the
 * processor runs them side by side: the elimination's time was that of one chain of dependent
 * multiplies and subtractions through all n rows, now through n/2.  The rounding is that of LDL^T on
 * each half (not the same bits as the one-way sweep: the paper scheme keeps that one).  Anything
 * abnormal is left to the sweep, which reports it in order, as the one-way solve does.  n >= 8. */
static int solve_velocity_twisted(gp_stepper *s, const double *x, double *v) {
  const int n = s->n, m = n / 2;
  s->fault = 0;
  double *restrict dg = s->d, *restrict of = s->e, *restrict sv = s->b;
  double dxmax;
  if (element_entries(s, x, dg, of, sv, &dxmax))
    return solve_velocity_sweep(s, x, NULL, 0.0, NULL, v);
  double *restrict lf = s->lf, *restrict zf = s->zf; /* top half at 0..m, bottom half at m+1..n-1 */
  const double sb = s->sb;
  /* top: row k from its two elements k-1, k; bottom: row j from j-1, j (the last row's load sb) */
  double Pm1 = 1.0, Pm2 = 0.0, lk = 0.0, zprev = 0.0, dprev = 0.0, bprev = -sb, eprev = 0.0;
  double Qm1 = 1.0, Qm2 = 0.0, uk = 0.0, wnext = 0.0, dnext = 0.0, bnext = sb, enext = 0.0;
  for (int k = 0; k < m || k < n - 1 - m; k++) {
    if (k < m) {
      const double dk = dprev + dg[k], bk = bprev + sv[k];
      double invD;
      if (minor_pivot(dk, eprev, &Pm1, &Pm2, &invD))
        return solve_velocity_sweep(s, x, NULL, 0.0, NULL, v);
      const double z = bk - lk * zprev;
      zf[k] = z * invD;
      lk = of[k] * invD;
      lf[k + 1] = lk;
      zprev = z;
      eprev = of[k];
      dprev = dg[k];
      bprev = -sv[k];
    }
    const int j = n - 1 - k;
    if (j > m) {
      const double dj = dg[j - 1] + dnext, bj = -sv[j - 1] + bnext;
      double invD;
      if (minor_pivot(dj, enext, &Qm1, &Qm2, &invD))
        return solve_velocity_sweep(s, x, NULL, 0.0, NULL, v);
      const double w = bj - uk * wnext;
      zf[j] = w * invD;
      uk = of[j - 1] * invD;
      lf[j] = uk;
      wnext = w;
      enext = of[j - 1];
      dnext = dg[j - 1];
      bnext = sv[j - 1];
    }
  }
  const double dm = dg[m - 1] + dg[m], bm = -sv[m - 1] + sv[m];
  const double g = dm - of[m - 1] * lf[m] - of[m] * lf[m + 1];
  if (!(g > 0) || !(g < INFINITY))
    return solve_velocity_sweep(s, x, NULL, 0.0, NULL, v);
  v[m] = (bm - of[m - 1] * zf[m - 1] - of[m] * zf[m + 1]) / g;
  /* (the unknowns carried in registers: through v the compiler reloaded each one from the store just
   * made, v not being restrict, which doubled the chain's latency) */
  double vu = v[m], vd = v[m];
  for (int k = 1; k <= m || m + k <= n - 1; k++) {
    if (k <= m) {
      vu = zf[m - k] - lf[m - k + 1] * vu;
      v[m - k] = vu;
    }
    if (m + k <= n - 1) {
      vd = zf[m + k] - lf[m + k] * vd;
      v[m + k] = vd;
    }
  }
  s->rhs_evals++;
  s->dxmax = dxmax;
  if (!isfinite(v[0]) || !isfinite(v[n - 1]))
    return s->fault = 2;
  return 0;
}

/* Velocity of (x, c): nodal density and f (active), then the solve. */
int gp_stp_solve_velocity(gp_stepper *s, const double *x, const double *c, double *v) {
  if (s->tst.lapack)
    return solve_velocity_lapack(s, x, c, v);
  s->fault = 0;
  if (s->active) {
    int f = gp_stp_nodal_density(s, x, c);
    if (f)
      return f;
  }
  if (s->o.scheme == GP_SCHEME_ACCURATE && s->n >= 8)
    return solve_velocity_twisted(s, x, v);
  return gp_stp_solve_velocity_fused(s, x, NULL, 0.0, NULL, v);
}

const char *gp_stp_fault_text(int f) {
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
void gp_stp_density_rate(gp_stepper *s, const double *x, const double *c, const double *v, double *dc, int with_diff) {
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
  /* (the unknown carried in a register, as in the velocity solve's back substitution; the same bits) */
  double bk = b[m - 1];
  for (int k = m - 2; k >= 0; k--) {
    bk = b[k] - w[k + 1] * bk;
    b[k] = bk;
  }
  return 0;
}

/* The system of spd_tridiag_solve eliminated from both ends at once towards the middle row q = m/2,
 * as solve_velocity_twisted (the accurate scheme's: two independent recurrences, the middle unknown
 * from its Schur complement, the two back substitutions in one loop).  w: scratch of length m.
 * Returns 0, or 4 / 2 as spd_tridiag_solve.  m >= 8. */
static int spd_tridiag_solve_twisted(int m, const double *restrict d, const double *restrict e, double *restrict b,
                                     double *restrict w) {
  const int q = m / 2;
  double Pm1 = 1.0, Pm2 = 0.0, ep = 0.0, l = 0.0, zp = 0.0;
  double Qm1 = 1.0, Qm2 = 0.0, en = 0.0, u = 0.0, zn = 0.0;
  for (int k = 0; k < q || k < m - 1 - q; k++) {
    if (k < q) {
      double invD;
      const int f = minor_pivot(d[k], ep, &Pm1, &Pm2, &invD);
      if (f)
        return f;
      const double z = b[k] - l * zp;
      zp = z;
      b[k] = z * invD;
      ep = e[k];
      l = ep * invD; /* l_{k+1} */
      w[k + 1] = l;
    }
    const int j = m - 1 - k;
    if (j > q) {
      double invD;
      const int f = minor_pivot(d[j], en, &Qm1, &Qm2, &invD);
      if (f)
        return f;
      const double z = b[j] - u * zn;
      zn = z;
      b[j] = z * invD;
      en = e[j - 1];
      u = en * invD; /* the multiplier of row j on row j - 1 */
      w[j] = u;
    }
  }
  const double g = d[q] - e[q - 1] * w[q] - e[q] * w[q + 1];
  if (!(g > 0))
    return isfinite(g) ? 4 : 2;
  double bu = (b[q] - e[q - 1] * b[q - 1] - e[q] * b[q + 1]) / g, bd = bu;
  b[q] = bu;
  for (int k = 1; k <= q || q + k <= m - 1; k++) {
    if (k <= q) {
      bu = b[q - k] - w[q - k + 1] * bu;
      b[q - k] = bu;
    }
    if (q + k <= m - 1) {
      bd = b[q + k] - w[q + k] * bd;
      b[q + k] = bd;
    }
  }
  return 0;
}

/* Backward-Euler diffusion on the mesh x: given contents cs (after turnover),
 * solve M rho + dt K rho = cs for rho (end nodes fixed if Dirichlet), set c = M rho. */
int gp_stp_implicit_diffusion(gp_stepper *s, const double *x, double *c, double dt) {
  int n = s->n;
  const double D = s->m.D;
  gp_stp_dual_lengths(n, x, s->M);
  if (!(D > 0)) {
    return 0;
  }
  int lo = s->dirichlet ? 1 : 0, hi = s->dirichlet ? n - 2 : n - 1; /* unknown range */
  int m = hi - lo + 1;
  double *d = s->d, *e = s->e, *b = s->w1;
  const double dtD = dt * D;
  /* one division per element: its conductance dt D/dx serves both of its nodes (g[k], element k,
   * in a loop of its own that the compiler vectorises; g[-1] = g[n-1] = 0 at the free ends) */
  double *restrict g = s->zf; /* scratch here: the velocity solve's, free between solves */
  for (int k = 0; k < n - 1; k++)
    g[k] = dtD / (x[k + 1] - x[k]);
  /* the free ends (no element beyond them) apart, so that the interior loop has no branches */
  const double *restrict M = s->M;
  const int i0 = lo > 0 ? lo : 1, i1 = hi < n - 1 ? hi : n - 2;
  if (lo == 0) {
    d[0] = M[0] + 0.0 + g[0];
    if (0 < hi)
      e[0] = -g[0];
    b[0] = c[0];
  }
  for (int i = i0; i <= i1; i++) {
    d[i - lo] = M[i] + g[i - 1] + g[i];
    b[i - lo] = c[i];
  }
  for (int i = i0; i <= i1 && i < hi; i++)
    e[i - lo] = -g[i];
  if (hi == n - 1) {
    d[hi - lo] = M[hi] + g[hi - 1] + 0.0;
    b[hi - lo] = c[hi];
  }
  if (s->dirichlet) {
    b[0] += dt * D / (x[1] - x[0]) * s->rho_bc;
    b[m - 1] += dt * D / (x[n - 1] - x[n - 2]) * s->rho_bc;
  }
  if (s->tst.lapack) {
    int nrhs = 1, info = 0;
    LAPACK_dptsv(&m, &nrhs, d, e, b, &m, &info);
    if (info != 0)
      return s->fault = 4;
  } else {
    /* the accurate scheme's from both ends (the paper scheme keeps the one-way solve's bits) */
    int f = s->o.scheme == GP_SCHEME_ACCURATE && m >= 8 ? spd_tridiag_solve_twisted(m, d, e, b, s->lf)
                                                        : spd_tridiag_solve(m, d, e, b, s->lf);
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

int gp_stp_check_state(gp_stepper *s, const double *x, const double *c) {
#if defined(__SSE2__)
  { /* the usual verdict (all well) two at a time; anything else from the loops below, in order */
    const int n = s->n;
    const __m128d zero = _mm_setzero_pd(), inf = _mm_set1_pd(INFINITY);
    __m128d ok = _mm_castsi128_pd(_mm_set1_epi32(-1));
    int k = 0;
    for (; k + 2 <= n - 1; k += 2)
      ok = _mm_and_pd(ok, _mm_cmpgt_pd(_mm_sub_pd(_mm_loadu_pd(x + k + 1), _mm_loadu_pd(x + k)), zero));
    int good = _mm_movemask_pd(ok) == 3;
    for (; good && k < n - 1; k++)
      good = x[k + 1] - x[k] > 0;
    if (good && s->active) {
      int i = 0;
      for (; i + 2 <= n; i += 2) {
        const __m128d ci = _mm_loadu_pd(c + i);
        ok = _mm_and_pd(ok, _mm_and_pd(_mm_cmpge_pd(ci, zero), _mm_cmplt_pd(ci, inf)));
      }
      good = _mm_movemask_pd(ok) == 3;
      for (; good && i < n; i++)
        good = c[i] >= 0 && c[i] < INFINITY;
    }
    if (good)
      return 0;
  }
#endif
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

/* Diffusion rate -K(x) rho of the nodal density in s->rho (0 at Dirichlet ends). */
void gp_stp_diffusion_rate(gp_stepper *s, const double *x, double *dc) {
  int n = s->n;
  const double D = s->m.D;
  if (D > 0 && n > 1) {
    /* the fluxes F_k of the elements first, in a loop of their own that the compiler vectorises
     * (a division each), then dc_i = F_i - F_{i-1}: the same sums as accumulating each flux into
     * its two nodes (0 - F_{i-1} + F_i), the same bits */
    const double *restrict rho = s->rho;
    double *restrict F = s->zf; /* scratch: the velocity solve's, free between solves */
    for (int k = 0; k < n - 1; k++)
      F[k] = D * (rho[k + 1] - rho[k]) / (x[k + 1] - x[k]);
    dc[0] = 0.0 + F[0];
    for (int i = 1; i < n - 1; i++)
      dc[i] = -F[i - 1] + F[i];
    dc[n - 1] = 0.0 - F[n - 2];
  } else
    for (int i = 0; i < n; i++)
      dc[i] = 0.0;
  if (s->dirichlet)
    dc[0] = dc[n - 1] = 0.0;
}

/* Newton correction of an implicit diffusion stage (the ARKODE integrator's
 * linear solver): with the diffusion rate fi_c = -K(x) rho and rho = c/M(x)
 * (interior nodes; at Dirichlet ends rho = rho_bc does not depend on c and
 * fi_c = 0), the c-block of the Newton matrix is I - g dfi_c/dc =
 * I + g K M^{-1}.  Solves it for bc in place: with dc = M drho,
 * (M + g K) drho = bc on the unknown nodes, bc = M drho there (the ends keep bc).  The same SPD
 * tridiagonal system as gp_stp_implicit_diffusion. */
int gp_stp_diffusion_newton(gp_stepper *s, const double *x, double g, double *bc) {
  const int n = s->n;
  const double D = s->m.D;
  if (!(D > 0))
    return 0;
  gp_stp_dual_lengths(n, x, s->M);
  int lo = s->dirichlet ? 1 : 0, hi = s->dirichlet ? n - 2 : n - 1;
  int m = hi - lo + 1;
  double *d = s->d, *e = s->e, *b = s->w1;
  const double gD = g * D;
  double gl = lo > 0 ? gD / (x[lo] - x[lo - 1]) : 0.0;
  for (int i = lo; i <= hi; i++) {
    double gr = i < n - 1 ? gD / (x[i + 1] - x[i]) : 0.0;
    d[i - lo] = s->M[i] + gl + gr;
    if (i < hi)
      e[i - lo] = -gr;
    b[i - lo] = bc[i];
    gl = gr;
  }
  int f = spd_tridiag_solve(m, d, e, b, s->lf);
  if (f)
    return s->fault = f;
  for (int i = lo; i <= hi; i++)
    bc[i] = s->M[i] * b[i - lo];
  return 0;
}

/* The least and largest stretch dx/dX over the elements, as gp_stepper_get's loop had them
 * (lam < lmin ? lam : lmin, lam > lmax ? lam : lmax from INFINITY and 0): two elements at a time in
 * SSE2, whose minpd/maxpd are those very comparisons (a NaN stretch is passed over as there); it runs
 * at every output time, a division per element. */
void gp_stp_stretch_range(const gp_stepper *s, double *lmin, double *lmax) {
  const int n = s->n;
  const double *restrict x = s->x, *restrict X = s->X;
  double mn = INFINITY, mx = 0;
  int k = 0;
#if defined(__SSE2__)
  __m128d vmn = _mm_set1_pd(INFINITY), vmx = _mm_setzero_pd();
  for (; k + 2 <= n - 1; k += 2) {
    const __m128d lam = _mm_div_pd(_mm_sub_pd(_mm_loadu_pd(x + k + 1), _mm_loadu_pd(x + k)),
                                   _mm_sub_pd(_mm_loadu_pd(X + k + 1), _mm_loadu_pd(X + k)));
    vmn = _mm_min_pd(lam, vmn);
    vmx = _mm_max_pd(lam, vmx);
  }
  double a[2], b[2];
  _mm_storeu_pd(a, vmn);
  _mm_storeu_pd(b, vmx);
  for (int j = 0; j < 2; j++) {
    mn = a[j] < mn ? a[j] : mn;
    mx = b[j] > mx ? b[j] : mx;
  }
#endif
  for (; k < n - 1; k++) {
    const double lam = (x[k + 1] - x[k]) / (X[k + 1] - X[k]);
    mn = lam < mn ? lam : mn;
    mx = lam > mx ? lam : mx;
  }
  *lmin = mn;
  *lmax = mx;
}

/* 1/r0 when x/r0 == x*(1/r0) for every x (r0 a power of two whose reciprocal is finite: both are the
 * exact x 2^-k rounded once), else 0 (divide). */
static double exact_reciprocal(double r0) {
  int ex;
  if (!(r0 > 0) || !isfinite(r0) || frexp(r0, &ex) != 0.5)
    return 0.0;
  const double q = 1.0 / r0;
  return isfinite(q) && q * r0 == 1.0 ? q : 0.0;
}

/* The invariants of gp_stp_paper_active_step's passes. */
typedef struct { /* (no restrict on the members: GCC 12 then finds no vector type for their loads) */
  const double *x, *c, *v, *X;
  double *rho, *fn;
  double *xo, *co, *M, *dg, *of, *sv, *wb, *lf, *vi, *g, *dxe, *vn;
  double sb, dt, dtD, kap, r0, ir0, rbc, eta, gam6, E, rho_hat, rs2, zh;
  int n, dir, lo, hi, m;
} pa_ctx;

/* 1 if every a[i] (i < k) is >= 0 (> 0 when `pos`) and finite, else 0: two at a time in SSE2, an OR
 * of comparisons the vectoriser leaves scalar when written as one. */
static inline __attribute__((always_inline)) int pa_all_within(const double *restrict a, int k, int pos) {
  int i = 0;
#if defined(__SSE2__)
  const __m128d zero = _mm_setzero_pd(), inf = _mm_set1_pd(INFINITY);
  __m128d ok = _mm_castsi128_pd(_mm_set1_epi32(-1));
  if (pos)
    for (; i + 2 <= k; i += 2) {
      const __m128d q = _mm_loadu_pd(a + i);
      ok = _mm_and_pd(ok, _mm_and_pd(_mm_cmpgt_pd(q, zero), _mm_cmplt_pd(q, inf)));
    }
  else
    for (; i + 2 <= k; i += 2) {
      const __m128d q = _mm_loadu_pd(a + i);
      ok = _mm_and_pd(ok, _mm_and_pd(_mm_cmpge_pd(q, zero), _mm_cmplt_pd(q, inf)));
    }
  if (_mm_movemask_pd(ok) != 3)
    return 0;
#endif
  for (; i < k; i++)
    if (!(pos ? a[i] > 0 : a[i] >= 0) || !(a[i] < INFINITY))
      return 0;
  return 1;
}

/* 1 if every a[i] (i < k) is >= 0 and below `top` (as pa_all_within). */
static inline __attribute__((always_inline)) int pa_all_below(const double *restrict a, int k, double top) {
  int i = 0;
#if defined(__SSE2__)
  const __m128d zero = _mm_setzero_pd(), tp = _mm_set1_pd(top);
  __m128d ok = _mm_castsi128_pd(_mm_set1_epi32(-1));
  for (; i + 2 <= k; i += 2) {
    const __m128d q = _mm_loadu_pd(a + i);
    ok = _mm_and_pd(ok, _mm_and_pd(_mm_cmpge_pd(q, zero), _mm_cmplt_pd(q, tp)));
  }
  if (_mm_movemask_pd(ok) != 3)
    return 0;
#endif
  for (; i < k; i++)
    if (!(a[i] >= 0) || !(a[i] < top))
      return 0;
  return 1;
}

/* Each element's length, conductance dt D/dxe and the velocity system's entries and load (as
 * element_entries; its arguments plain pointers: GCC 12 vectorises this loop only so). */
static inline __attribute__((always_inline)) void pa_elements(int n, const double *restrict X,
                                                              const double *restrict xo, double *restrict dxe,
                                                              double *restrict g, double *restrict dg,
                                                              double *restrict of, double *restrict sv, double dtD,
                                                              double eta, double gam6, double E) {
  for (int k = 0; k < n - 1; k++) {
    const double h = xo[k + 1] - xo[k];
    dxe[k] = h;
    g[k] = dtD / h;
    const double inv = 1.0 / h, a = eta * inv, mm = gam6 * h;
    dg[k] = a + 2.0 * mm;
    of[k] = mm - a;
    sv[k] = E - E * (X[k + 1] - X[k]) * inv;
  }
}

/* The passes with no recurrence, written for the compiler's vectoriser (each value by the same
 * operations as the scalar code: a vector lane rounds as a scalar does, no FMA under -std=c11).
 * Pass 1: positions, turnover contents and their check, each element's length, its conductance
 * dt D/dxe, 1/dxe, the velocity system's entries and load, the dual lengths.  Returns the OR of
 * the checks (nonzero: something abnormal). */
static inline __attribute__((always_inline)) int pa_pass1_body(const pa_ctx *C) {
  const int n = C->n;
  const double *restrict x = C->x, *restrict c = C->c, *restrict v = C->v, *restrict X = C->X, *restrict rho = C->rho;
  double *restrict xo = C->xo, *restrict wb = C->wb, *restrict g = C->g, *restrict dg = C->dg, *restrict of = C->of,
                   *restrict sv = C->sv, *restrict M = C->M, *restrict dxe = C->dxe;
  const double dt = C->dt, kap = C->kap, r0 = C->r0, ir0 = C->ir0, dtD = C->dtD, eta = C->eta, gam6 = C->gam6, E = C->E;
  int bad = 0;
  for (int i = 0; i < n; i++)
    xo[i] = x[i] + dt * v[i];
  if (ir0 != 0.0)
    for (int i = 0; i < n; i++)
      wb[i] = c[i] + dt * (kap * c[i] * (1.0 - rho[i] * ir0));
  else
    for (int i = 0; i < n; i++)
      wb[i] = c[i] + dt * (kap * c[i] * (1.0 - rho[i] / r0));
  if (C->dir) { /* keep c = rho_bc M at the end nodes */
    wb[0] = c[0] + dt * (C->rbc * 0.5 * (v[1] - v[0]));
    wb[n - 1] = c[n - 1] + dt * (C->rbc * 0.5 * (v[n - 1] - v[n - 2]));
  }
  bad |= !pa_all_within(wb, n, 0);
  pa_elements(n, X, xo, dxe, g, dg, of, sv, dtD, eta, gam6, E);
  bad |= !pa_all_within(dxe, n - 1, 1);
  M[0] = 0.5 * (xo[1] - xo[0]);
  for (int i = 1; i < n - 1; i++)
    M[i] = 0.5 * (xo[i + 1] - xo[i - 1]);
  M[n - 1] = 0.5 * (xo[n - 1] - xo[n - 2]);
  return bad;
}

#if defined(__SSE2__)
/* Pass 1 from node k on (the nodes and elements a vector loop left), and the Dirichlet ends, by the
 * scalar code of pa_pass1_body; its checks' OR (the vector loop's are the caller's). */
static inline __attribute__((always_inline)) int pa_pass1_tail(const pa_ctx *C, int k) {
  const int n = C->n;
  const double *restrict x = C->x, *restrict c = C->c, *restrict v = C->v, *restrict X = C->X, *restrict rho = C->rho;
  double *restrict xo = C->xo, *restrict wb = C->wb, *restrict g = C->g, *restrict dg = C->dg, *restrict of = C->of,
                   *restrict sv = C->sv, *restrict M = C->M, *restrict dxe = C->dxe;
  const double dt = C->dt, kap = C->kap, r0 = C->r0, ir0 = C->ir0, dtD = C->dtD, eta = C->eta, gam6 = C->gam6, E = C->E;
  int bad = 0;
  for (int i = k; i < n; i++)
    xo[i] = x[i] + dt * v[i];
  if (ir0 != 0.0)
    for (int i = k; i < n; i++)
      wb[i] = c[i] + dt * (kap * c[i] * (1.0 - rho[i] * ir0));
  else
    for (int i = k; i < n; i++)
      wb[i] = c[i] + dt * (kap * c[i] * (1.0 - rho[i] / r0));
  if (C->dir) { /* keep c = rho_bc M at the end nodes */
    wb[0] = c[0] + dt * (C->rbc * 0.5 * (v[1] - v[0]));
    wb[n - 1] = c[n - 1] + dt * (C->rbc * 0.5 * (v[n - 1] - v[n - 2]));
    bad |= !(wb[0] >= 0) || !(wb[0] < INFINITY);
  }
  bad |= !pa_all_within(wb + k, n - k, 0);
  for (int e = k; e < n - 1; e++) {
    const double h = xo[e + 1] - xo[e];
    dxe[e] = h;
    g[e] = dtD / h;
    const double inv = 1.0 / h, a = eta * inv, mm = gam6 * h;
    dg[e] = a + 2.0 * mm;
    of[e] = mm - a;
    sv[e] = E - E * (X[e + 1] - X[e]) * inv;
  }
  bad |= !pa_all_within(dxe + k, n - 1 - k, 1);
  M[0] = 0.5 * (xo[1] - xo[0]);
  for (int i = k > 1 ? k : 1; i < n - 1; i++)
    M[i] = 0.5 * (xo[i + 1] - xo[i - 1]);
  M[n - 1] = 0.5 * (xo[n - 1] - xo[n - 2]);
  return bad;
}

/* Pass 1 as one loop, two nodes and their two elements at a time in SSE2: the same values by the
 * same operations as pa_pass1_body (each xo[k+2] formed twice, the same bits both times), whose
 * element loop is bound by its two divisions while the other loops (positions, turnover, dual
 * lengths, checks) ran after it; here they run beside them.  The nodes and elements the vector
 * loop leaves (the last two or three) by the scalar code of pa_pass1_body. */
static inline __attribute__((always_inline)) int pa_pass1_sse(const pa_ctx *C) {
  const int n = C->n;
  const double *restrict x = C->x, *restrict c = C->c, *restrict v = C->v, *restrict X = C->X, *restrict rho = C->rho;
  double *restrict xo = C->xo, *restrict wb = C->wb, *restrict g = C->g, *restrict dg = C->dg, *restrict of = C->of,
                   *restrict sv = C->sv, *restrict M = C->M, *restrict dxe = C->dxe;
  const double dt = C->dt, kap = C->kap, r0 = C->r0, ir0 = C->ir0, dtD = C->dtD, eta = C->eta, gam6 = C->gam6, E = C->E;
  const __m128d DT = _mm_set1_pd(dt), KAP = _mm_set1_pd(kap), R0 = _mm_set1_pd(r0), IR0 = _mm_set1_pd(ir0),
                DTD = _mm_set1_pd(dtD), ETA = _mm_set1_pd(eta), GAM6 = _mm_set1_pd(gam6), EE = _mm_set1_pd(E),
                ONE = _mm_set1_pd(1.0), TWO = _mm_set1_pd(2.0), HALF = _mm_set1_pd(0.5), zero = _mm_setzero_pd(),
                inf = _mm_set1_pd(INFINITY);
  __m128d okv = _mm_castsi128_pd(_mm_set1_epi32(-1));
  /* with Dirichlet ends node 0's turnover content is replaced below: not checked here */
  __m128d skip0 = C->dir ? _mm_castsi128_pd(_mm_set_epi32(0, 0, -1, -1)) : zero;
  const int mul = ir0 != 0.0;
  int k = 0;
  __m128d XOp = zero; /* xo[k-2..k-1] */
  for (; k + 2 <= n - 1; k += 2) {
    const __m128d XO0 = _mm_add_pd(_mm_loadu_pd(x + k), _mm_mul_pd(DT, _mm_loadu_pd(v + k)));
    const __m128d XO1 = _mm_add_pd(_mm_loadu_pd(x + k + 1), _mm_mul_pd(DT, _mm_loadu_pd(v + k + 1)));
    _mm_storeu_pd(xo + k, XO0);
    const __m128d CC = _mm_loadu_pd(c + k), RR = _mm_loadu_pd(rho + k);
    const __m128d Q = mul ? _mm_mul_pd(RR, IR0) : _mm_div_pd(RR, R0);
    const __m128d WB = _mm_add_pd(CC, _mm_mul_pd(DT, _mm_mul_pd(_mm_mul_pd(KAP, CC), _mm_sub_pd(ONE, Q))));
    _mm_storeu_pd(wb + k, WB);
    const __m128d H = _mm_sub_pd(XO1, XO0);
    _mm_storeu_pd(dxe + k, H);
    _mm_storeu_pd(g + k, _mm_div_pd(DTD, H));
    const __m128d INV = _mm_div_pd(ONE, H), A = _mm_mul_pd(ETA, INV), MM = _mm_mul_pd(GAM6, H);
    _mm_storeu_pd(dg + k, _mm_add_pd(A, _mm_mul_pd(TWO, MM)));
    _mm_storeu_pd(of + k, _mm_sub_pd(MM, A));
    const __m128d DX = _mm_sub_pd(_mm_loadu_pd(X + k + 1), _mm_loadu_pd(X + k));
    _mm_storeu_pd(sv + k, _mm_sub_pd(EE, _mm_mul_pd(_mm_mul_pd(EE, DX), INV)));
    /* M[k..k+1] = 0.5 (xo[k+1..k+2] - xo[k-1..k]); M[0] (an end) is set after the loop */
    _mm_storeu_pd(M + k, _mm_mul_pd(HALF, _mm_sub_pd(XO1, _mm_shuffle_pd(XOp, XO0, 1))));
    XOp = XO0;
    const __m128d okw = _mm_or_pd(_mm_and_pd(_mm_cmpge_pd(WB, zero), _mm_cmplt_pd(WB, inf)), skip0);
    okv = _mm_and_pd(okv, _mm_and_pd(okw, _mm_and_pd(_mm_cmpgt_pd(H, zero), _mm_cmplt_pd(H, inf))));
    skip0 = zero;
  }
  return (_mm_movemask_pd(okv) != 3) | pa_pass1_tail(C, k);
}
#endif

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
/* pa_pass1_sse four nodes at a time, for CPUs with AVX2 (chosen at run time; the same operations,
 * no FMA: -std=c11 does not contract, and the function's target has no FMA) */
__attribute__((target("avx2"))) static int pa_pass1_avx2(const pa_ctx *C) {
  const int n = C->n;
  const double *restrict x = C->x, *restrict c = C->c, *restrict v = C->v, *restrict X = C->X, *restrict rho = C->rho;
  double *restrict xo = C->xo, *restrict wb = C->wb, *restrict g = C->g, *restrict dg = C->dg, *restrict of = C->of,
                   *restrict sv = C->sv, *restrict M = C->M, *restrict dxe = C->dxe;
  const __m256d DT = _mm256_set1_pd(C->dt), KAP = _mm256_set1_pd(C->kap), R0 = _mm256_set1_pd(C->r0),
                IR0 = _mm256_set1_pd(C->ir0), DTD = _mm256_set1_pd(C->dtD), ETA = _mm256_set1_pd(C->eta),
                GAM6 = _mm256_set1_pd(C->gam6), EE = _mm256_set1_pd(C->E), ONE = _mm256_set1_pd(1.0),
                TWO = _mm256_set1_pd(2.0), HALF = _mm256_set1_pd(0.5), zero = _mm256_setzero_pd(),
                inf = _mm256_set1_pd(INFINITY);
  __m256d okv = _mm256_castsi256_pd(_mm256_set1_epi32(-1));
  __m256d skip0 = C->dir ? _mm256_castsi256_pd(_mm256_set_epi64x(0, 0, 0, -1)) : zero;
  const int mul = C->ir0 != 0.0;
  int k = 0;
  __m256d XOp = zero; /* xo[k-4..k-1] */
  for (; k + 4 <= n - 1; k += 4) {
    const __m256d XO0 = _mm256_add_pd(_mm256_loadu_pd(x + k), _mm256_mul_pd(DT, _mm256_loadu_pd(v + k)));
    const __m256d XO1 = _mm256_add_pd(_mm256_loadu_pd(x + k + 1), _mm256_mul_pd(DT, _mm256_loadu_pd(v + k + 1)));
    _mm256_storeu_pd(xo + k, XO0);
    const __m256d CC = _mm256_loadu_pd(c + k), RR = _mm256_loadu_pd(rho + k);
    const __m256d Q = mul ? _mm256_mul_pd(RR, IR0) : _mm256_div_pd(RR, R0);
    const __m256d WB =
        _mm256_add_pd(CC, _mm256_mul_pd(DT, _mm256_mul_pd(_mm256_mul_pd(KAP, CC), _mm256_sub_pd(ONE, Q))));
    _mm256_storeu_pd(wb + k, WB);
    const __m256d H = _mm256_sub_pd(XO1, XO0);
    _mm256_storeu_pd(dxe + k, H);
    _mm256_storeu_pd(g + k, _mm256_div_pd(DTD, H));
    const __m256d INV = _mm256_div_pd(ONE, H), A = _mm256_mul_pd(ETA, INV), MM = _mm256_mul_pd(GAM6, H);
    _mm256_storeu_pd(dg + k, _mm256_add_pd(A, _mm256_mul_pd(TWO, MM)));
    _mm256_storeu_pd(of + k, _mm256_sub_pd(MM, A));
    const __m256d DX = _mm256_sub_pd(_mm256_loadu_pd(X + k + 1), _mm256_loadu_pd(X + k));
    _mm256_storeu_pd(sv + k, _mm256_sub_pd(EE, _mm256_mul_pd(_mm256_mul_pd(EE, DX), INV)));
    /* xo[k-1..k+2]: [XOp3, XO0_0, XO0_1, XO0_2]; M[0] (an end) is set by the tail */
    const __m256d XOm = _mm256_shuffle_pd(_mm256_permute2f128_pd(XOp, XO0, 0x21), XO0, 5);
    _mm256_storeu_pd(M + k, _mm256_mul_pd(HALF, _mm256_sub_pd(XO1, XOm)));
    XOp = XO0;
    const __m256d okw =
        _mm256_or_pd(_mm256_and_pd(_mm256_cmp_pd(WB, zero, _CMP_GE_OQ), _mm256_cmp_pd(WB, inf, _CMP_LT_OQ)), skip0);
    okv = _mm256_and_pd(
        okv, _mm256_and_pd(okw, _mm256_and_pd(_mm256_cmp_pd(H, zero, _CMP_GT_OQ), _mm256_cmp_pd(H, inf, _CMP_LT_OQ))));
    skip0 = zero;
  }
  return (_mm256_movemask_pd(okv) != 15) | pa_pass1_tail(C, k);
}

/* The fused pass 3 (diffusion back substitution) and 4 of pa_step_body four nodes at a time (lane 0
 * node i - 3 .. lane 3 node i), from node i < hi down while i - 3 >= lo, as its two-node SSE2 loop
 * does with two: the four chain links scalar, the rest in AVX2 lanes.  Returns the next i; wn,
 * fnext, dxmax, ok carried as there. */
__attribute__((target("avx2"))) static int pa_back4_avx2(const pa_ctx *C, int i, double *wn_io, double *fnext_io,
                                                         double *dxmax_io, int *ok_io) {
  const int lo = C->lo;
  const double *restrict M = C->M, *restrict lf = C->lf;
  double *restrict wb = C->wb, *restrict co = C->co, *restrict rho = C->rho, *restrict sv = C->sv, *restrict fe = C->fn;
  const __m256d RH = _mm256_set1_pd(C->rho_hat), RS2 = _mm256_set1_pd(C->rs2), ZH = _mm256_set1_pd(C->zh),
                zero = _mm256_setzero_pd(), inf = _mm256_set1_pd(INFINITY), big = _mm256_set1_pd(1e150);
  __m256d okv = _mm256_castsi256_pd(_mm256_set1_epi32(-1)), vdx = _mm256_set1_pd(*dxmax_io);
  double wn = *wn_io, fnext = *fnext_io;
  for (; i - 3 >= lo; i -= 4) {
    const int k = i - lo;
    const double w3 = wb[k] - lf[k + 1] * wn;
    wb[k] = w3;
    const double w2 = wb[k - 1] - lf[k] * w3;
    wb[k - 1] = w2;
    const double w1 = wb[k - 2] - lf[k - 1] * w2;
    wb[k - 2] = w1;
    const double w0 = wb[k - 3] - lf[k - 2] * w1;
    wb[k - 3] = w0;
    wn = w0;
    const __m256d Mv = _mm256_loadu_pd(M + i - 3);
    const __m256d CI = _mm256_mul_pd(Mv, _mm256_set_pd(w3, w2, w1, w0));
    _mm256_storeu_pd(co + i - 3, CI);
    const __m256d R = _mm256_div_pd(CI, Mv);
    _mm256_storeu_pd(rho + i - 3, R);
    const __m256d F = _mm256_div_pd(_mm256_mul_pd(R, _mm256_sub_pd(RH, R)), _mm256_add_pd(_mm256_mul_pd(R, R), RS2));
    vdx = _mm256_max_pd(_mm256_loadu_pd(fe + i - 3), vdx); /* the lengths (all > 0, finite): any order */
    _mm256_storeu_pd(fe + i - 3, F);
    /* [f_{i-2}, f_{i-1}, f_i, f_{i+1}] */
    const __m256d FN = _mm256_blend_pd(_mm256_permute4x64_pd(F, 0xF9), _mm256_set1_pd(fnext), 8);
    _mm256_storeu_pd(sv + i - 3, _mm256_sub_pd(_mm256_loadu_pd(sv + i - 3), _mm256_mul_pd(ZH, _mm256_add_pd(F, FN))));
    fnext = _mm256_cvtsd_f64(F);
    okv = _mm256_and_pd(
        okv, _mm256_and_pd(_mm256_and_pd(_mm256_cmp_pd(CI, zero, _CMP_GE_OQ), _mm256_cmp_pd(CI, inf, _CMP_LT_OQ)),
                           _mm256_and_pd(_mm256_cmp_pd(R, zero, _CMP_GE_OQ), _mm256_cmp_pd(R, big, _CMP_LT_OQ))));
  }
  double dd[4];
  _mm256_storeu_pd(dd, vdx);
  double mx = dd[0];
  for (int j = 1; j < 4; j++)
    mx = dd[j] > mx ? dd[j] : mx;
  *dxmax_io = mx;
  *wn_io = wn;
  *fnext_io = fnext;
  *ok_io &= _mm256_movemask_pd(okv) == 15;
  return i;
}

/* 1 if the CPU has AVX2 (libgcc's CPU model, set by its constructor: a load, no state of ours, so
 * safe from the sweep's threads) */
static int pa_avx2(void) { return __builtin_cpu_supports("avx2") != 0; }
#define PA_HAVE_AVX2 1
#endif

/* Passes 1-6 of gp_stp_paper_active_step: 0 and the largest element in *dxmax, or 1. */
static int pa_step_body(const pa_ctx *C, double *dxmax_out) {
  const int n = C->n, dir = C->dir;
#if defined(PA_HAVE_AVX2)
  if (pa_avx2() ? pa_pass1_avx2(C) : pa_pass1_sse(C)) /* reads rho (the current state's) */
#elif defined(__SSE2__)
  if (pa_pass1_sse(C)) /* reads rho (the current state's) */
#else
  if (pa_pass1_body(C))
#endif
    return 1;
  { /* (2) forward */
    const int lo = C->lo, hi = C->hi, m = C->m;
    const double *restrict M = C->M, *restrict g = C->g, *restrict dg = C->dg;
    double *restrict wb = C->wb, *restrict lf = C->lf, *restrict vi = C->vi, *restrict of = C->of;
    double Pm1 = 1.0, Pm2 = 0.0, ep = 0.0, l = 0.0, zp = 0.0; /* the diffusion's (spd_tridiag_solve) */
    double Qm1 = 1.0, Qm2 = 0.0, dprev = 0.0, eprev = 0.0;    /* the velocity's pivots */
    int bad = 0;
    for (int i = 0; i < n; i++) {
#if defined(__SSE2__)
      if (i == 2) {
        /* the interior nodes 2..n-3 (each an unknown of the diffusion, none next to a Dirichlet end, not
         * the last): the two pivot recurrences as the two lanes of one vector, the same operations */
        __m128d PM1 = _mm_set_pd(Qm1, Pm1), PM2 = _mm_set_pd(Qm2, Pm2), okv = _mm_castsi128_pd(_mm_set1_epi32(-1));
        const __m128d zero = _mm_setzero_pd(), big = _mm_set1_pd(0x1p600), small = _mm_set1_pd(0x1p-600);
        double gl = g[1];
        for (; i < n - 2; i++) {
          const double gr = g[i], dgi = dg[i], ofi = of[i];
          const double d = M[i] + gl + gr, dk = dprev + dgi;
          const __m128d E = _mm_set_pd(eprev, ep);
          __m128d PQ = _mm_sub_pd(_mm_mul_pd(_mm_set_pd(dk, d), PM1), _mm_mul_pd(_mm_mul_pd(E, E), PM2));
          okv = _mm_and_pd(okv, _mm_cmpgt_pd(PQ, zero));
          const __m128d IV = _mm_div_pd(PM1, PQ); /* [1/D of the diffusion's row, 1/D of the velocity's] */
          __m128d P1 = PM1;
          if (_mm_movemask_pd(_mm_or_pd(_mm_cmpgt_pd(PQ, big), _mm_cmplt_pd(PQ, small)))) {
            double pq[2], p1v[2];
            _mm_storeu_pd(pq, PQ);
            _mm_storeu_pd(p1v, P1);
            for (int j = 0; j < 2; j++)
              if (pq[j] > 0x1p600 || pq[j] < 0x1p-600) {
                const double sc = pq[j] > 1.0 ? 0x1p-600 : 0x1p600;
                pq[j] *= sc;
                p1v[j] *= sc;
              }
            PQ = _mm_loadu_pd(pq);
            P1 = _mm_loadu_pd(p1v);
          }
          PM2 = P1;
          PM1 = PQ;
          const double iv0 = _mm_cvtsd_f64(IV);
          const double z = wb[i] - l * zp;
          zp = z;
          wb[i - lo] = z * iv0;
          ep = -gr;
          const __m128d LM = _mm_mul_pd(_mm_set_pd(ofi, ep), IV); /* [l of the diffusion, l of the velocity] */
          l = _mm_cvtsd_f64(LM);
          lf[i - lo + 1] = l;
          _mm_storeh_pd(of + i, LM);
          _mm_storeh_pd(vi + i, IV);
          eprev = ofi;
          dprev = dgi;
          gl = gr;
        }
        double t[2];
        _mm_storeu_pd(t, PM1);
        Pm1 = t[0];
        Qm1 = t[1];
        _mm_storeu_pd(t, PM2);
        Pm2 = t[0];
        Qm2 = t[1];
        bad |= _mm_movemask_pd(okv) != 3;
      }
#endif
      const int row = i >= lo && i <= hi, last = i == n - 1;
      const double gl = i > 0 ? g[i - 1] : 0.0, gr = last ? 0.0 : g[i];
      const double dgi = last ? 0.0 : dg[i], ofi = last ? 0.0 : of[i];
      double P = 1.0, p1 = 1.0;
      if (row)
        P = (M[i] + gl + gr) * Pm1 - (ep * ep) * Pm2, p1 = Pm1;
      const double dk = last ? dprev : dprev + dgi;
      double Q = dk * Qm1 - (eprev * eprev) * Qm2, q1 = Qm1;
      bad |= !(P > 0) | !(Q > 0);
      double iv[2];
#if defined(__SSE2__)
      _mm_storeu_pd(iv, _mm_div_pd(_mm_set_pd(q1, p1), _mm_set_pd(Q, P)));
#else
      iv[0] = p1 / P;
      iv[1] = q1 / Q;
#endif
      if (row) {
        if (P > 0x1p600 || P < 0x1p-600) {
          const double sc = P > 1.0 ? 0x1p-600 : 0x1p600;
          P *= sc;
          p1 *= sc;
        }
        Pm2 = p1;
        Pm1 = P;
        const int r = i - lo;
        double b = wb[i];
        if (dir && r == 0)
          b += gl * C->rbc;
        if (dir && r == m - 1)
          b += gr * C->rbc;
        const double z = b - l * zp;
        zp = z;
        wb[r] = z * iv[0];
        if (r < m - 1) {
          ep = -gr;
          l = ep * iv[0];
          lf[r + 1] = l;
        }
      }
      if (Q > 0x1p600 || Q < 0x1p-600) {
        const double sc = Q > 1.0 ? 0x1p-600 : 0x1p600;
        Q *= sc;
        q1 *= sc;
      }
      Qm2 = q1;
      Qm1 = Q;
      vi[i] = iv[1]; /* 1/D_i of the velocity's LDL^T */
      if (!last) {
        of[i] = ofi * iv[1]; /* now its multiplier l_{i+1} */
        eprev = ofi;
        dprev = dgi;
      }
    }
    if (bad)
      return 1;
  }
  double dxmax = 0.0;
  { /* (3) backward, with (4) in its shadow: the diffusion's back substitution, the new contents, their
     * check, the new nodal density and f (as nodal_density), the velocity system's loads: the same
     * operations on each value as when (4) was a vectorised pass of its own, in the chain's idle
     * slots; only the checks' order differs, and they only raise a flag */
    const int lo = C->lo, hi = C->hi, m = C->m;
    const double *restrict M = C->M, *restrict lf = C->lf;
    double *restrict wb = C->wb, *restrict co = C->co, *restrict rho = C->rho, *restrict sv = C->sv;
    double *fe = C->fn; /* = C->dxe: element i's length, read before node i's new f overwrites it */
    const double rho_hat = C->rho_hat, rs2 = C->rs2, zh = C->zh, rbc = C->rbc;
    const double fbc = rbc * (rho_hat - rbc) / (rbc * rbc + rs2);
    int ok = 1;
    double wn = 0.0, fnext = 0.0;
    /* one node, as below two at a time */
#define PA_BACK_ROW(i)                                                                                                 \
  do {                                                                                                                 \
    double f;                                                                                                          \
    if ((i) < n - 1)                                                                                                   \
      dxmax = fe[(i)] > dxmax ? fe[(i)] : dxmax;                                                                       \
    if ((i) >= lo && (i) <= hi) {                                                                                      \
      const int k = (i)-lo;                                                                                            \
      double w = wb[k];                                                                                                \
      if (k < m - 1)                                                                                                   \
        w -= lf[k + 1] * wn;                                                                                           \
      wb[k] = w;                                                                                                       \
      wn = w;                                                                                                          \
      const double ci = M[(i)] * w;                                                                                    \
      co[(i)] = ci;                                                                                                    \
      const double r = ci / M[(i)];                                                                                    \
      rho[(i)] = r;                                                                                                    \
      f = r * (rho_hat - r) / (r * r + rs2);                                                                           \
      ok &= (ci >= 0) & (ci < INFINITY) & (r >= 0) & (r < 1e150);                                                      \
    } else {                                                                                                           \
      const double ci = rbc * M[(i)];                                                                                  \
      co[(i)] = ci;                                                                                                    \
      rho[(i)] = rbc;                                                                                                  \
      f = fbc;                                                                                                         \
      ok &= (ci >= 0) & (ci < INFINITY) & (rbc >= 0) & (rbc < 1e150);                                                  \
    }                                                                                                                  \
    fe[(i)] = f;                                                                                                       \
    if ((i) < n - 1)                                                                                                   \
      sv[(i)] -= zh * (f + fnext);                                                                                     \
    fnext = f;                                                                                                         \
  } while (0)
    int i = n - 1;
#if defined(__SSE2__)
    /* the rows above the last with a subtraction (k < m - 1) by themselves; then nodes i and i - 1
     * together while both are interior rows below the top one: their two chain links scalar, the
     * rest of them in the lanes of SSE2 vectors (lane 0 node i - 1, lane 1 node i) */
    for (; i >= 0 && !(i >= lo && i < hi); i--)
      PA_BACK_ROW(i);
#if defined(PA_HAVE_AVX2)
    if (i >= lo + 3 && i < hi && pa_avx2())
      i = pa_back4_avx2(C, i, &wn, &fnext, &dxmax, &ok);
#endif
    if (i >= lo + 1 && i < hi) {
      const __m128d RH = _mm_set1_pd(rho_hat), RS2 = _mm_set1_pd(rs2), ZH = _mm_set1_pd(zh), zero = _mm_setzero_pd(),
                    inf = _mm_set1_pd(INFINITY), big = _mm_set1_pd(1e150);
      __m128d okv = _mm_castsi128_pd(_mm_set1_epi32(-1)), vdx = _mm_set1_pd(dxmax);
      for (; i - 1 >= lo; i -= 2) {
        const int k = i - lo;
        const double w1 = wb[k] - lf[k + 1] * wn;
        wb[k] = w1;
        const double w0 = wb[k - 1] - lf[k] * w1;
        wb[k - 1] = w0;
        wn = w0;
        const __m128d Mv = _mm_loadu_pd(M + i - 1);
        const __m128d CI = _mm_mul_pd(Mv, _mm_set_pd(w1, w0));
        _mm_storeu_pd(co + i - 1, CI);
        const __m128d R = _mm_div_pd(CI, Mv);
        _mm_storeu_pd(rho + i - 1, R);
        const __m128d F = _mm_div_pd(_mm_mul_pd(R, _mm_sub_pd(RH, R)), _mm_add_pd(_mm_mul_pd(R, R), RS2));
        vdx = _mm_max_pd(_mm_loadu_pd(fe + i - 1), vdx); /* the lengths (all > 0, finite): any order */
        _mm_storeu_pd(fe + i - 1, F);
        const __m128d FN = _mm_shuffle_pd(F, _mm_set_sd(fnext), 1); /* [f_i, f_{i+1}] */
        _mm_storeu_pd(sv + i - 1, _mm_sub_pd(_mm_loadu_pd(sv + i - 1), _mm_mul_pd(ZH, _mm_add_pd(F, FN))));
        fnext = _mm_cvtsd_f64(F);
        okv = _mm_and_pd(okv, _mm_and_pd(_mm_and_pd(_mm_cmpge_pd(CI, zero), _mm_cmplt_pd(CI, inf)),
                                         _mm_and_pd(_mm_cmpge_pd(R, zero), _mm_cmplt_pd(R, big))));
      }
      double dd[2];
      _mm_storeu_pd(dd, vdx);
      dxmax = dd[0] > dd[1] ? dd[0] : dd[1];
      ok &= _mm_movemask_pd(okv) == 3;
    }
#endif
    for (; i >= 0; i--)
      PA_BACK_ROW(i);
#undef PA_BACK_ROW
    if (!ok)
      return 1;
  }
  { /* (5) the velocity's right side through its L (1/D_k in zf from pass 2), (6) the back substitution */
    const double *restrict sv = C->sv, *restrict vl = C->of;
    double *restrict zf = C->vi, *restrict vn = C->vn;
    const double sb = C->sb;
    double lk = 0.0, zprev = 0.0, bprev = -sb;
    for (int k = 0; k < n - 1; k++) {
      const double bk = bprev + sv[k];
      const double z = bk - lk * zprev;
      zf[k] = z * zf[k];
      lk = vl[k];
      zprev = z;
      bprev = -sv[k];
    }
    vn[n - 1] = (bprev + sb - lk * zprev) * zf[n - 1];
    for (int i = n - 2; i >= 0; i--)
      vn[i] = zf[i] - vl[i] * vn[i + 1];
    if (!isfinite(vn[0]) || !isfinite(vn[n - 1]))
      return 1;
  }
  *dxmax_out = dxmax;
  return 0;
}

/* One step of the paper scheme on an active one-part model with backward-Euler diffusion (D > 0),
 * from a state whose velocity v, nodal density rho and f fn are current, in five passes instead of
 * sixteen: (1) the work without a recurrence before the solves, one loop two nodes at a time in
 * SSE2, four under AVX2 (pa_pass1_sse, pa_pass1_avx2); (2) forward: the diffusion system's rows and
 * their elimination and the velocity system's pivots, the two pivot recurrences as the lanes of one
 * SSE2 vector (one division for both); (3) backward: the diffusion's back substitution, and in its
 * chain's idle slots the new contents c = M rho, their check, the new nodal density and f and the
 * velocity system's loads, two nodes at a time in SSE2 (four under AVX2); (4) the velocity's right
 * side through its L; (5) its back substitution into w2.  Every number is formed by the very
 * operations, in the same order, of gp_stp_density_rate, gp_stp_check_state,
 * gp_stp_implicit_diffusion (spd_tridiag_solve) and gp_stp_solve_velocity (nodal_density,
 * element_entries, the elimination; rho/r0 as rho*(1/r0) only where r0 is a power of two, where
 * the two are the same bits; no FMA), so the new state, its velocity, density and dxmax are the
 * same bits.  Returns 0 with the new state in xo, co, its velocity in w2 and M, rho, fn, dxmax of
 * it (the caller swaps); 1 on anything else (a check that fails, a density outside regulation's
 * one-division form, a pivot out of order, too few nodes), with M, rho and fn of the current state
 * restored and x, c, v untouched: the caller then takes the step by the passes, which report any
 * fault in order as they always have.  (AVX2 and AVX-512 copies of the six separate passes
 * measured no faster on this Zen 5, S2 51.3-54.0 ms CPU under SSE2 against 51.9-54.7 ms with
 * AVX-512; the fused pass 1 is bound by its instructions, not its loads, and AVX2 took S2 from
 * 46.6 to 43.4 ms.) */
int gp_stp_paper_active_step(gp_stepper *s, double dt) {
  const int n = s->n;
  if (!s->active || s->tst.lapack || s->tst.explicit_diffusion || s->m.nparts != 1 || s->nel_l != n - 1 || n < 8 ||
      !(s->m.D > 0))
    return 1;
  const double rs2 = s->m.rho_s * s->m.rho_s;
  if (!(rs2 < 1e300))
    return 1;
  const int dir = s->dirichlet;
  const pa_ctx C = {.x = s->x,
                    .c = s->c,
                    .v = s->v,
                    .X = s->X,
                    .rho = s->rho,
                    .fn = s->fn,
                    .xo = s->xo,
                    .co = s->co,
                    .M = s->M,
                    .dg = s->d,
                    .of = s->e,
                    .sv = s->b,
                    .wb = s->w1,
                    .lf = s->lf,
                    .vi = s->zf,
                    .g = s->co,   /* the conductances, read in pass 2 before pass 3 writes co */
                    .dxe = s->fn, /* the elements' lengths, read in pass 3 before pass 4 writes fn */
                    .vn = s->w2,
                    .sb = s->sb,
                    .dt = dt,
                    .dtD = dt * s->m.D,
                    .kap = s->m.kappa,
                    .r0 = s->m.rho0,
                    .ir0 = exact_reciprocal(s->m.rho0),
                    .rbc = s->rho_bc,
                    .eta = s->m.part[0].eta,
                    .gam6 = s->m.part[0].gamma / 6.0,
                    .E = s->m.part[0].E,
                    .rho_hat = s->m.rho_hat,
                    .rs2 = rs2,
                    .zh = s->m.zeta * 0.5,
                    .n = n,
                    .dir = dir,
                    .lo = dir ? 1 : 0,
                    .hi = dir ? n - 2 : n - 1,
                    .m = dir ? n - 2 : n};
  double dxmax;
  const int bad = pa_step_body(&C, &dxmax);
  if (bad)
    goto restore;
  s->fault = 0;
  s->rhs_evals++;
  s->dxmax = dxmax;
  return 0;
restore:
  /* the current state's M, density and f (the same bits: it had them from this very computation) */
  gp_stp_nodal_density(s, s->x, s->c);
  return 1;
}
