/*
 * assemble.c - Galerkin pencil A x = mu B x of the linearisation about the
 * uniform steady state, in the material coordinate (see gp_spectrum.h).
 *
 * Derivation (confirmed by the tests in tests/spectrum against the closed
 * forms of S3, the 2x2 mode systems and the two-part dispersion relation):
 * with x = x* + q, rho = rho0 + r, lambda = lambda* + q_X,
 *   delta sigma = (E/lambda*^2) q_X + (eta/lambda*) q_tX - zeta f'(rho0) r,
 *   gamma lambda* q_t = d_X delta sigma,  delta sigma = 0 at both ends,
 *   lambda* r_t = -rho0 q_tX - kappa lambda* r + d_X((D/lambda*) r_X)
 * (the density equation multiplied by lambda*, so that the weak form is
 * symmetric in the diffusion term and the flux (D/lambda*) r_X, i.e.
 * D d_x rho, is continuous at the interface).  Testing the force balance
 * with phi_m and integrating by parts uses delta sigma = 0 at the ends as
 * a natural condition, so any cosine is admissible for q.
 *
 * Cosine basis: every entry is a sum over the (one or two) parts of
 * integrals of cos(m t) cos(n t), sin sin, sin cos over [x0, x1] with
 * t = pi X'/L0, written through
 *   C(k) = int cos(k t) dX' = L0/(k pi) [sin(k pi x1/L0) - sin(k pi x0/L0)],
 *   S(k) = int sin(k pi X'/L0) dX' = L0/(k pi) [cos(k pi x0/L0) - cos(k pi x1/L0)],
 * with product-to-sum formulas; sin(pi y) and cos(pi y) are evaluated with
 * exact argument reduction, so a homogeneous tissue gives exactly diagonal
 * matrices.  C and S are tabulated once per part (O(N) trigonometric calls),
 * so assembly is O(N^2).
 *
 * Polynomial basis (the remedy for the interface kink): per part the
 * integrated-Legendre (hierarchical p-FEM) shape functions of Szabo and
 * Babuska, "Finite Element Analysis" (1991), Sec. 3.1:
 *   (1 - xi)/2, (1 + xi)/2, N_j = (P_j - P_{j-2})/sqrt(2(2j - 1)), j = 2..p,
 * continuous at the interface, integrated with (p + 2)-point Gauss-Legendre
 * rules (exact for the degree-2p integrands).
 *
 * Deflation of the translation: the pencil is first assembled with q basis
 * function 0 equal to the constant (phi_0 = 1, or the sum of the vertex
 * functions); row and column 0 of A vanish and B(r, 0) = B(0, r) = 0, so
 * restricting q to the B-orthogonal complement of the constant is the Schur
 * complement B[1:,1:] - B[1:,0] B[0,1:]/B[0,0], A[1:,1:] - exactly.
 */
#include <float.h>
#include <gsl/gsl_integration.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"
#include "core/gsl_init.h"
#include "spectrum/spectrum_impl.h"

/* sin(pi k t), cos(pi k t) with exact reduction k t = n/2 + f, |f| <= 1/4:
 * the product k t is split exactly (fma) into hi + lo, hi - n/2 is exact, so
 * the argument carries one rounding of f, not k t DBL_EPSILON (which grew
 * the cosine entries' error like N and made the near-threshold two-part
 * rate 1.7x further off than its rounding estimate at N = 200). */
static void sincospi(double k, double t, double *s, double *c) {
  double y = k * t, lo = fma(k, t, -y);
  double n = nearbyint(2.0 * y);
  double f = (y - 0.5 * n) + lo; /* y - n/2 exact */
  double sf = sin(M_PI * f), cf = cos(M_PI * f);
  long q = (long)fmod(n, 4.0);
  if (q < 0)
    q += 4;
  switch (q) {
  case 0:
    *s = sf, *c = cf;
    break;
  case 1:
    *s = cf, *c = -sf;
    break;
  case 2:
    *s = -sf, *c = -cf;
    break;
  default:
    *s = -cf, *c = sf;
    break;
  }
}

int gp_spectrum_check_model(const gp_model *m, double lambda[2]) {
  if (m->drive == GP_DRIVE_NONE)
    return gp_error(GP_EINVAL, "spectrum: no drive: give sigma_b (imposed stress) or zeta (active model)");
  if (m->nparts == 1 && m->d != 1)
    return gp_error(GP_EDOM, "spectrum: the linearisation is one-dimensional; d = %d must be 1", m->d);
  for (int a = 0; a < m->nparts; a++) {
    int st = gp_model_steady_stretch(m, a, &lambda[a]);
    if (st)
      return st;
  }
  if (m->nparts == 1)
    lambda[1] = lambda[0];
  if (m->drive == GP_DRIVE_ACTIVE) {
    if (m->rho_bc == GP_RHO_BC_ZERO)
      return gp_error(GP_EDOM, "spectrum: rho_bc = zero has no uniform steady state (rho = rho0 inside cannot meet "
                               "rho = 0 at the ends), so there is no uniform state to linearise about; use "
                               "rho_bc = rho0 or rho_bc = neumann");
    if (m->kappa == 0 && m->D == 0)
      return gp_error(GP_EDOM, "spectrum: with kappa = 0 and D = 0 every density profile is steady (a continuum of "
                               "neutral modes); give kappa > 0 or D > 0");
  }
  return GP_OK;
}

/* Full (undeflated) sizes of the q and r bases. */
static int full_sizes(const gp_model *m, gp_spectrum_basis kind, int N, int *nqf, int *nrf) {
  int active = m->drive == GP_DRIVE_ACTIVE;
  if (kind == GP_BASIS_COSINE) {
    *nqf = N;
    *nrf = active ? N : 0;
  } else if (kind == GP_BASIS_POLY) {
    int np = m->nparts;
    *nqf = np * N + 1;
    *nrf = active ? (m->rho_bc == GP_RHO_BC_NEUMANN ? np * N + 1 : np * N - 1) : 0;
  } else {
    return gp_error(GP_EINVAL, "spectrum: unknown basis %d", (int)kind);
  }
  return GP_OK;
}

int gp_spectrum_system_dim(const gp_model *m, gp_spectrum_basis kind, int nbasis, int *dim) {
  double lam[2];
  int st = gp_spectrum_check_model(m, lam);
  if (st)
    return st;
  if (nbasis < 2 || nbasis > GP_SPECTRUM_NBASIS_MAX)
    return gp_error(GP_EINVAL, "spectrum: basis size N = %d must be an integer from 2 to %d", nbasis,
                    GP_SPECTRUM_NBASIS_MAX);
  int nqf = 0, nrf = 0;
  if ((st = full_sizes(m, kind, nbasis, &nqf, &nrf)))
    return st;
  *dim = nqf - 1 + nrf;
  return GP_OK;
}

gp_spectrum_system *gp_spectrum_system_alloc(int dim_max) {
  if (dim_max < 1)
    return NULL;
  gp_spectrum_system *s = calloc(1, sizeof *s);
  if (!s)
    return NULL;
  size_t n1 = (size_t)dim_max + 1;
  s->A = malloc(n1 * n1 * sizeof *s->A);
  s->B = malloc(n1 * n1 * sizeof *s->B);
  if (!s->A || !s->B) {
    gp_spectrum_system_free(s);
    return NULL;
  }
  s->cap = dim_max;
  return s;
}

void gp_spectrum_system_free(gp_spectrum_system *s) {
  if (!s)
    return;
  free(s->A);
  free(s->B);
  free(s);
}

/* Coefficients of the pencil per part. */
typedef struct coef {
  double wM[2], wKeta[2], wKE[2], wW[2], wKD[2]; /* gamma lam, eta/lam, E/lam^2, lam, D/lam */
  double wC;                                     /* zeta f'(rho0) */
  double rho0, kappa;
  double x0[2], x1[2]; /* part intervals in X' */
} coef;

static void fill_coef(const gp_model *m, const double lam[2], coef *c) {
  for (int a = 0; a < 2; a++) {
    const gp_part *pt = &m->part[m->nparts == 1 ? 0 : a];
    c->wM[a] = pt->gamma * lam[a];
    c->wKeta[a] = pt->eta / lam[a];
    c->wKE[a] = pt->E / (lam[a] * lam[a]);
    c->wW[a] = lam[a];
    c->wKD[a] = m->D / lam[a];
  }
  /* zeta f'(rho0), f' from double-double (its numerator cancels where f' changes sign) */
  double lam0, df0 = m->df0;
  if (m->drive == GP_DRIVE_ACTIVE && gp_spectrum_active_coef(m, 0, &lam0, &df0))
    df0 = m->df0, gp_clear_error();
  c->wC = m->zeta * df0;
  c->rho0 = m->rho0;
  c->kappa = m->kappa;
  if (m->nparts == 1) {
    c->x0[0] = 0, c->x1[0] = m->L0;
  } else {
    c->x0[0] = 0, c->x1[0] = m->part[0].L0;
    c->x0[1] = m->part[0].L0, c->x1[1] = m->L0;
  }
}

/* ---- cosine basis ---------------------------------------------------------- */

/* Tables C_a(k), S_a(k), k = 0..kmax for the part [x0, x1] of [0, L0]. */
static void trig_tables(double x0, double x1, double L0, int kmax, double *C, double *S) {
  double t0 = x0 / L0, t1 = x1 / L0;
  if (x1 == L0)
    t1 = 1.0;
  for (int k = 0; k <= kmax; k++) {
    if (k == 0) {
      C[0] = x1 - x0;
      S[0] = 0;
      continue;
    }
    double s0, c0, s1, c1;
    sincospi(k, t0, &s0, &c0);
    sincospi(k, t1, &s1, &c1);
    double f = L0 / (k * M_PI);
    C[k] = f * (s1 - s0);
    S[k] = f * (c0 - c1);
  }
}

/* Integrals over one part from the tables (k may be negative: C even, S odd). */
#define CT(k) (C[abs(k)])
#define ST(k) ((k) < 0 ? -S[-(k)] : S[(k)])
#define ICC(m, n) (0.5 * (CT((m) - (n)) + CT((m) + (n))))
#define ISS(m, n) (0.5 * (CT((m) - (n)) - CT((m) + (n))))
#define ISC(m, n) (0.5 * (ST((m) + (n)) + ST((m) - (n)))) /* int sin(m t) cos(n t) */

static int assemble_cosine(const gp_model *m, const coef *c, int N, int ld, double *A, double *B) {
  int np = m->nparts, active = m->drive == GP_DRIVE_ACTIVE, neu = m->rho_bc == GP_RHO_BC_NEUMANN;
  int kmax = 2 * N + 2;
  double *tab = malloc(4 * (size_t)(kmax + 1) * sizeof *tab);
  if (!tab)
    return gp_error(GP_ENOMEM, "spectrum: no memory for the trigonometric tables (N = %d)", N);
  double *Ct[2] = {tab, tab + (kmax + 1)}, *St[2] = {tab + 2 * (kmax + 1), tab + 3 * (kmax + 1)};
  for (int a = 0; a < np; a++)
    trig_tables(c->x0[a], c->x1[a], m->L0, kmax, Ct[a], St[a]);
  double w = M_PI / m->L0;
  /* q block: n = 0..N-1 at position n. */
  for (int j = 0; j < N; j++)
    for (int i = 0; i < N; i++) {
      double mass = 0, keta = 0, ke = 0;
      for (int a = 0; a < np; a++) {
        const double *C = Ct[a];
        mass += c->wM[a] * ICC(i, j);
        double ss = ISS(i, j);
        keta += c->wKeta[a] * ss;
        ke += c->wKE[a] * ss;
      }
      double kk = (i * w) * (j * w);
      GP_AT(B, ld, i, j) = mass + kk * keta;
      GP_AT(A, ld, i, j) = -kk * ke;
    }
  if (active) {
    /* r block: rho0: sin(n t), n = j + 1; neumann: cos(n t), n = j. */
    for (int j = 0; j < N; j++) {
      int nj = neu ? j : j + 1;
      for (int i = 0; i < N; i++) {
        /* int phi_i' psi_j over the whole tissue (weight 1). */
        double cq = 0;
        for (int a = 0; a < np; a++) {
          const double *C = Ct[a], *S = St[a];
          cq += neu ? ISC(i, nj) : ISS(i, nj);
        }
        cq *= -(i * w);
        GP_AT(A, ld, i, N + j) = c->wC * cq; /* C */
        GP_AT(B, ld, i, N + j) = 0;
        GP_AT(B, ld, N + j, i) = c->rho0 * cq; /* rho0 H, H = C^T / wC */
        GP_AT(A, ld, N + j, i) = 0;
      }
      for (int i = 0; i < N; i++) {
        int ni = neu ? i : i + 1;
        double wr = 0, kd = 0;
        for (int a = 0; a < np; a++) {
          const double *C = Ct[a];
          double vv = neu ? ICC(ni, nj) : ISS(ni, nj); /* psi psi */
          double dd = neu ? ISS(ni, nj) : ICC(ni, nj); /* psi' psi' / (ni w)(nj w) */
          wr += c->wW[a] * vv;
          kd += c->wKD[a] * dd;
        }
        kd *= (ni * w) * (nj * w);
        GP_AT(B, ld, N + i, N + j) = wr;
        GP_AT(A, ld, N + i, N + j) = -c->kappa * wr - kd;
      }
    }
  }
  free(tab);
  return GP_OK;
}

/* ---- polynomial basis ------------------------------------------------------- */

/* Hierarchical shape functions on [-1, 1]: index 0 left vertex, 1 right
 * vertex, 2..p bubbles N_j; values v[] and xi-derivatives d[]. */
static void shape(int p, double xi, double *v, double *d, double *P) {
  P[0] = 1;
  if (p >= 1)
    P[1] = xi;
  for (int j = 2; j <= p; j++)
    P[j] = ((2 * j - 1) * xi * P[j - 1] - (j - 1) * P[j - 2]) / j;
  v[0] = 0.5 * (1 - xi), d[0] = -0.5;
  v[1] = 0.5 * (1 + xi), d[1] = 0.5;
  for (int j = 2; j <= p; j++) {
    v[j] = (P[j] - P[j - 2]) / sqrt(2.0 * (2 * j - 1));
    d[j] = sqrt(0.5 * (2 * j - 1)) * P[j - 1];
  }
}

/* Global index of local function l of part a in the q basis (vertices
 * 0..np, then bubbles part by part), and in the r basis (-1: removed). */
static int qmap(int np, int p, int a, int l) {
  if (l < 2) {
    int v = a + l;
    /* Two parts: the interface vertex takes index 0 and becomes the constant
     * below, so the remaining vertex functions are the end hats, each
     * supported in one part: K_E is then block diagonal by part, and near a
     * part's threshold (E_a/lambda_a^2 ~ eps^2) it is graded instead of
     * mixing scales eps^2 and 1 in one entry (see scaling.c). */
    if (np == 2)
      return v == 1 ? 0 : v == 0 ? 1 : 2;
    return v;
  }
  return (np + 1) + a * (p - 1) + (l - 2);
}
static int rmap(int np, int p, int a, int l, int neu) {
  if (neu)
    return qmap(np, p, a, l);
  /* rho0: the end vertices 0 and np are removed; the interface vertex (np = 2) stays. */
  if (l < 2) {
    int v = a + l;
    if (v == 0 || v == np)
      return -1;
    return v - 1; /* only v = 1 when np = 2 */
  }
  return (np - 1) + a * (p - 1) + (l - 2);
}

/* Legendre degrees of local function l (value: der = 0, derivative: der =
 * 1): vertices {0, 1} and {0}; N_l (l >= 2) {l - 2, l} and {l - 1}.  Two
 * functions whose degree sets are disjoint have a zero integral (exactly:
 * the (p + 2)-point rule integrates the degree <= 2p products exactly). */
/* Gauss-Legendre nodes x and weights w of n points on [-1, 1]: Newton on
 * P_n from Tricomi's start cos(pi (k + 3/4)/(n + 1/2)) until the step is
 * below 2 ulps, w = 2/((1 - x^2) P_n'(x)^2).  GSL's glfixed rule is used up
 * to GL_GSL_MAX points only: above its precomputed sizes it loses accuracy
 * (max_j |(2j + 1)/2 sum w P_j^2 - 1| = 1.2e-11 at 66 points, 3e-10 at
 * 258, 5.8e-9 at 1026; this rule: 6.8e-15, 2.3e-14, 5.2e-14), which put
 * errors of 1e-10 relative into the poly eigenvalues at degree p = 256. */
enum { GL_GSL_MAX = 40 };
static void gauss_legendre(int n, double *x, double *w) {
  for (int k = 0; k < (n + 1) / 2; k++) {
    double z = cos(M_PI * (k + 0.75) / (n + 0.5)), p1 = 1, p0 = 0;
    for (int it = 0; it < 100; it++) {
      p1 = 1, p0 = 0;
      for (int j = 1; j <= n; j++) {
        double pm = p0;
        p0 = p1;
        p1 = ((2 * j - 1) * z * p0 - (j - 1) * pm) / j;
      }
      double dz = p1 / (n * (z * p1 - p0) / (z * z - 1));
      z -= dz;
      if (fabs(dz) <= 2 * DBL_EPSILON && it > 0)
        break;
    }
    p1 = 1, p0 = 0;
    for (int j = 1; j <= n; j++) {
      double pm = p0;
      p0 = p1;
      p1 = ((2 * j - 1) * z * p0 - (j - 1) * pm) / j;
    }
    double pd = n * (z * p1 - p0) / (z * z - 1);
    x[k] = -z, x[n - 1 - k] = z;
    w[k] = w[n - 1 - k] = 2 / ((1 - z) * (1 + z) * pd * pd);
  }
}

static int leg_degrees(int l, int der, int deg[2]) {
  if (l < 2) {
    deg[0] = 0, deg[1] = 1;
    return der ? 1 : 2;
  }
  deg[0] = der ? l - 1 : l - 2, deg[1] = l;
  return der ? 1 : 2;
}
static int leg_overlap(int li, int di, int lj, int dj) {
  int a[2], b[2], na = leg_degrees(li, di, a), nb = leg_degrees(lj, dj, b);
  for (int x = 0; x < na; x++)
    for (int y = 0; y < nb; y++)
      if (a[x] == b[y])
        return 1;
  return 0;
}

static int assemble_poly(const gp_model *m, const coef *c, int p, int nqf, int nrf, int ld, double *A, double *B) {
  int np = m->nparts, active = m->drive == GP_DRIVE_ACTIVE, neu = m->rho_bc == GP_RHO_BC_NEUMANN;
  int ng = p + 2;
  gp_gsl_init(); /* GSL's aborting handler off, once (core/gsl_init.c), before its first call here */
  gsl_integration_glfixed_table *gl = ng <= GL_GSL_MAX ? gsl_integration_glfixed_table_alloc((size_t)ng) : NULL;
  double *buf = malloc(3 * (size_t)(p + 1) * sizeof *buf), *xw = malloc(2 * (size_t)ng * sizeof *xw);
  if ((ng <= GL_GSL_MAX && !gl) || !buf || !xw) {
    if (gl)
      gsl_integration_glfixed_table_free(gl);
    free(buf), free(xw);
    return gp_error(GP_ENOMEM, "spectrum: no memory for the Gauss-Legendre rule (p = %d)", p);
  }
  double *v = buf, *d = buf + (p + 1), *P = buf + 2 * (p + 1);
  if (!gl)
    gauss_legendre(ng, xw, xw + ng);
  int dim = nqf + nrf;
  for (int j = 0; j < dim; j++)
    for (int i = 0; i < dim; i++)
      GP_AT(A, ld, i, j) = GP_AT(B, ld, i, j) = 0;
  for (int a = 0; a < np; a++) {
    double h = c->x1[a] - c->x0[a], J = 0.5 * h;
    for (int g = 0; g < ng; g++) {
      double xi, wg;
      if (gl)
        gsl_integration_glfixed_point(-1, 1, (size_t)g, &xi, &wg, gl);
      else
        xi = xw[g], wg = xw[ng + g];
      shape(p, xi, v, d, P);
      for (int lj = 0; lj <= p; lj++)
        for (int k = 0; k < 7; k++) {
          /* The pairs that can be nonzero: vertex-vertex, vertex-(N_2, N_3),
           * and N_i N_j with |i - j| <= 2 (band_pair). */
          int li = lj < 2 ? (k < 4 ? k : p + 1) : k < 2 ? k : lj - 4 + k;
          if (li > p || (lj >= 2 && k >= 2 && li < 2) || (lj >= 2 && k < 2 && lj > 3))
            continue;
          /* Entries that vanish analytically (Legendre orthogonality) are
           * exact zeros, not rounding noise: the pencil is then banded (to a
           * permutation, banded.c) for the shift-invert solver. */
          int zv = !leg_overlap(li, 0, lj, 0), zd = !leg_overlap(li, 1, lj, 1);
          int zdv = !leg_overlap(li, 1, lj, 0), zvd = !leg_overlap(li, 0, lj, 1);
          double vv = zv ? 0 : wg * J * v[li] * v[lj]; /* int u v dX */
          double dd = zd ? 0 : wg * d[li] * d[lj] / J; /* int u' v' dX */
          double dv = zdv ? 0 : wg * d[li] * v[lj];    /* int u' v dX (u = li) */
          double vd = zvd ? 0 : wg * v[li] * d[lj];    /* int u v' dX */
          int qi = qmap(np, p, a, li), qj = qmap(np, p, a, lj);
          GP_AT(B, ld, qi, qj) += c->wM[a] * vv + c->wKeta[a] * dd;
          GP_AT(A, ld, qi, qj) -= c->wKE[a] * dd;
          if (!active)
            continue;
          int ri = rmap(np, p, a, li, neu), rj = rmap(np, p, a, lj, neu);
          if (rj >= 0) /* C(q_i, r_j) = wC int phi_i' psi_j */
            GP_AT(A, ld, qi, nqf + rj) += c->wC * dv;
          if (ri >= 0) /* rho0 H(r_i, q_j) = rho0 int psi_i phi_j' */
            GP_AT(B, ld, nqf + ri, qj) += c->rho0 * vd;
          if (ri >= 0 && rj >= 0) {
            GP_AT(B, ld, nqf + ri, nqf + rj) += c->wW[a] * vv;
            GP_AT(A, ld, nqf + ri, nqf + rj) -= c->kappa * c->wW[a] * vv + c->wKD[a] * dd;
          }
        }
    }
  }
  if (gl)
    gsl_integration_glfixed_table_free(gl);
  free(buf), free(xw);
  /* Change of q basis: function 0 becomes the constant (sum of the vertex
   * functions 0..np); row and column 0 become sums over the vertices. */
  for (int M = 0; M < 2; M++) {
    double *X = M ? B : A;
    for (int j = 0; j < dim; j++)
      for (int vtx = 1; vtx <= np; vtx++)
        GP_AT(X, ld, 0, j) += GP_AT(X, ld, vtx, j);
    for (int i = 0; i < dim; i++)
      for (int vtx = 1; vtx <= np; vtx++)
        GP_AT(X, ld, i, 0) += GP_AT(X, ld, i, vtx);
  }
  /* Entries that vanish analytically (derivatives of the constant). */
  for (int i = 0; i < dim; i++) {
    GP_AT(A, ld, i, 0) = GP_AT(A, ld, 0, i) = 0;
    if (i >= nqf)
      GP_AT(B, ld, i, 0) = GP_AT(B, ld, 0, i) = 0;
  }
  return GP_OK;
}

/* ---- deflation and driver -------------------------------------------------- */

/* The active model's s = zeta f(rho0) is a rounded double, and lambda* = E/(E - s) formed from it is off by
 * s/(E - s) times its rounding: at c = 1 - 1e-3 (issue 12: zeta = 2.5113749999999997, rho_hat 1.7, rho0 0.9)
 * the pencil's entries, and mu_n ~ lambda*^-3, were 2.8e-13 off while the err (rounding relative to the
 * assembled pencil, and the N-vs-2N drift, which the same entries at N and 2N do not see) said 3.6e-15.  So
 * the active model's lambda* comes from its double-double value (active_modes.c), rounded once, and eps from
 * it; the imposed drive's s = sigma_b is an input (exact), and E - s is formed with one rounding (fma). */
int gp_spectrum_base_of(const gp_model *m, gp_spectrum_base *b) {
  int st = gp_spectrum_check_model(m, b->lambda);
  if (st)
    return st;
  for (int a = 0; a < 2; a++) {
    const gp_part *pt = &m->part[m->nparts == 1 ? 0 : a];
    double Ed = (m->nparts == 1 ? m->d : 1) * pt->E, df0;
    b->eps[a] = fma(-1.0, m->s, Ed) / Ed;
    if (m->drive != GP_DRIVE_ACTIVE)
      continue;
    /* the exact s at or above E though its double is below: no steady state (refused, with the message) */
    if ((st = gp_spectrum_active_coef(m, m->nparts == 1 ? 0 : a, &b->lambda[a], &df0)))
      return st;
    b->eps[a] = 1.0 / b->lambda[a];
  }
  return GP_OK;
}

int gp_spectrum_base_at_eps(const gp_model *m, double eps, gp_spectrum_base *b) {
  if (m->drive != GP_DRIVE_IMPOSED)
    return gp_error(GP_EINVAL, "spectrum: a base state at a given eps = 1 - s/E is for the imposed-stress model "
                               "(give sigma_b, not zeta)");
  if (!(eps > 0 && eps <= 1))
    return gp_error(GP_EINVAL, "spectrum: eps = 1 - s/E = %g must be in (0, 1]", eps);
  if (m->nparts == 1 && m->d != 1)
    return gp_error(GP_EDOM, "spectrum: the linearisation is one-dimensional; d = %d must be 1", m->d);
  double Ec = m->part[0].E;
  if (m->nparts == 2)
    Ec = fmin(Ec, m->part[1].E);
  for (int a = 0; a < 2; a++) {
    double Ea = m->part[m->nparts == 1 ? 0 : a].E;
    b->eps[a] = Ea == Ec ? eps : ((Ea - Ec) + Ec * eps) / Ea;
    b->lambda[a] = 1.0 / b->eps[a];
  }
  return GP_OK;
}

int gp_spectrum_assemble(const gp_model *m, gp_spectrum_basis kind, int nbasis, gp_spectrum_system *s) {
  gp_spectrum_base b;
  int st = gp_spectrum_base_of(m, &b);
  if (st)
    return st;
  return gp_spectrum_assemble_base(m, &b, kind, nbasis, s);
}

int gp_spectrum_assemble_base(const gp_model *m, const gp_spectrum_base *b, gp_spectrum_basis kind, int nbasis,
                              gp_spectrum_system *s) {
  int st, dim;
  if ((st = gp_spectrum_system_dim(m, kind, nbasis, &dim)))
    return st;
  if (!s || dim > s->cap)
    return gp_error(GP_EINVAL, "spectrum: workspace of dimension %d is too small for %d", s ? s->cap : 0, dim);
  const double *lam = b->lambda;
  coef c;
  fill_coef(m, lam, &c);
  int nqf = 0, nrf = 0;
  full_sizes(m, kind, nbasis, &nqf, &nrf);
  int ld = dim + 1;
  st = kind == GP_BASIS_COSINE ? assemble_cosine(m, &c, nbasis, ld, s->A, s->B)
                               : assemble_poly(m, &c, nbasis, nqf, nrf, ld, s->A, s->B);
  if (st)
    return st;
  /* Schur complement on index 0; row 0 and column 0 of B saved first. */
  double *b0 = malloc(2 * (size_t)ld * sizeof *b0);
  if (!b0)
    return gp_error(GP_ENOMEM, "spectrum: no memory for the deflation (dimension %d)", dim);
  double *col0 = b0, *row0 = b0 + ld;
  for (int i = 0; i < ld; i++) {
    col0[i] = GP_AT(s->B, ld, i, 0);
    row0[i] = GP_AT(s->B, ld, 0, i);
  }
  double b00 = col0[0];
  for (int j = 1; j < ld; j++)
    for (int i = 1; i < ld; i++) {
      GP_AT(s->A, dim, i - 1, j - 1) = GP_AT(s->A, ld, i, j);
      GP_AT(s->B, dim, i - 1, j - 1) = GP_AT(s->B, ld, i, j) - col0[i] * row0[j] / b00;
    }
  free(b0);
  s->dim = dim;
  s->nq = nqf - 1;
  s->nr = nrf;
  s->symmetric = m->drive != GP_DRIVE_ACTIVE;
  s->extra_neutral = m->drive == GP_DRIVE_ACTIVE && m->kappa == 0 && m->rho_bc == GP_RHO_BC_NEUMANN;
  s->neutral = 1 + s->extra_neutral;
  s->basis = kind;
  s->nbasis = nbasis;
  return GP_OK;
}

/* Basis values at the evaluation points, once per pencil and grid (they were recomputed, with 2 p
 * square roots per point in shape(), for every eigenvector: 18% of a default two-part spectrum's
 * CPU time).  The values and the order of the sums are those of the direct evaluation, so the
 * results are the same to the last bit. */
struct gp_spectrum_evaltab {
  int npts, nb, nq, nr, cosine, active;
  int *part;          /* npts: part of each point (poly) */
  int *gq[2], *gr[2]; /* poly: q and r index of local function l per part (-1: none); q index already - 1 */
  double *val;        /* npts x nb: poly v[l]; cosine: cos(n pi X/L0), n = 1..p-1 */
  double *rval;       /* cosine: npts x nr: the r basis functions */
  double *wgt, wsum;  /* npts: trapezoidal weight times gamma lambda*, and their sum */
};

gp_spectrum_evaltab *gp_spectrum_eval_plan(const gp_model *m, const gp_spectrum_system *s, int npts) {
  double lam[2];
  if (gp_spectrum_check_model(m, lam) || npts < 2)
    return NULL;
  int np = m->nparts, p = s->nbasis, neu = m->rho_bc == GP_RHO_BC_NEUMANN, active = m->drive == GP_DRIVE_ACTIVE;
  int cosine = s->basis == GP_BASIS_COSINE, nb = cosine ? (p > 1 ? p - 1 : 0) : p + 1;
  gp_spectrum_evaltab *t = calloc(1, sizeof *t);
  if (!t)
    return NULL;
  t->npts = npts, t->nb = nb, t->nq = s->nq, t->nr = s->nr, t->cosine = cosine, t->active = active;
  t->part = malloc((size_t)npts * sizeof *t->part);
  t->val = malloc(((size_t)npts * (nb > 0 ? nb : 1)) * sizeof *t->val);
  t->wgt = malloc((size_t)npts * sizeof *t->wgt);
  int *maps = malloc(4 * (size_t)(p + 1) * sizeof *maps);
  double *buf = malloc(3 * (size_t)(p + 1) * sizeof *buf);
  if (cosine && active && s->nr > 0)
    t->rval = malloc((size_t)npts * s->nr * sizeof *t->rval);
  if (!t->part || !t->val || !t->wgt || !maps || !buf || (cosine && active && s->nr > 0 && !t->rval)) {
    free(maps), free(buf);
    t->gq[0] = NULL;
    gp_spectrum_eval_tab_free(t);
    return NULL;
  }
  for (int a = 0; a < 2; a++) {
    t->gq[a] = maps + (size_t)(2 * a) * (p + 1), t->gr[a] = maps + (size_t)(2 * a + 1) * (p + 1);
    for (int l = 0; l <= p && !cosine; l++) {
      int aa = a < np ? a : 0;
      t->gq[a][l] = qmap(np, p, aa, l) - 1; /* < 0: the constant (deflated) */
      t->gr[a][l] = active ? rmap(np, p, aa, l, neu) : -1;
    }
  }
  double L0 = m->L0, x0[2] = {0, m->nparts == 2 ? m->part[0].L0 : m->L0}, x1[2] = {x0[1], m->L0};
  double *v = buf, *d = buf + (p + 1), *P = buf + 2 * (p + 1);
  t->wsum = 0;
  for (int k = 0; k < npts; k++) {
    double X = L0 * k / (npts - 1);
    int a = np == 2 && X > x0[1] ? 1 : 0;
    double h = x1[a] - x0[a], tt = 2 * (X - x0[a]) / h - 1;
    double *row = t->val + (size_t)k * nb;
    t->part[k] = a;
    if (cosine) {
      for (int n = 1; n < p; n++)
        row[n - 1] = cos(n * M_PI * X / L0);
      for (int n = 0; n < s->nr && active; n++)
        t->rval[(size_t)k * s->nr + n] = neu ? cos(n * M_PI * X / L0) : sin((n + 1) * M_PI * X / L0);
    } else {
      shape(p, tt, v, d, P);
      memcpy(row, v, (size_t)(p + 1) * sizeof *row);
    }
    t->wgt[k] = (k == 0 || k == npts - 1 ? 0.5 : 1.0) * m->part[a].gamma * lam[a];
    t->wsum += t->wgt[k];
  }
  free(buf);
  return t;
}

void gp_spectrum_eval_tab_free(gp_spectrum_evaltab *t) {
  if (!t)
    return;
  free(t->part), free(t->val), free(t->rval), free(t->wgt), free(t->gq[0]);
  free(t);
}

void gp_spectrum_eval_tab(const gp_spectrum_evaltab *t, const double *xr, const double *xi, double *qr, double *qi,
                          double *rr, double *ri) {
  int nb = t->nb, nq = t->nq;
  double mr = 0, mi = 0;
  for (int k = 0; k < t->npts; k++) {
    const double *row = t->val + (size_t)k * nb;
    double sq_r = 0, sq_i = 0, sr_r = 0, sr_i = 0;
    if (t->cosine) {
      for (int n = 1; n <= nb; n++) {
        double c = row[n - 1];
        sq_r += xr[n - 1] * c, sq_i += xi ? xi[n - 1] * c : 0;
      }
      for (int n = 0; n < t->nr && t->active; n++) {
        double c = t->rval[(size_t)k * t->nr + n];
        sr_r += xr[nq + n] * c, sr_i += xi ? xi[nq + n] * c : 0;
      }
    } else {
      const int *gq = t->gq[t->part[k]], *gr = t->gr[t->part[k]];
      for (int l = 0; l < nb; l++) {
        int g = gq[l];
        if (g >= 0)
          sq_r += xr[g] * row[l], sq_i += xi ? xi[g] * row[l] : 0;
        g = gr[l];
        if (g >= 0)
          sr_r += xr[nq + g] * row[l], sr_i += xi ? xi[nq + g] * row[l] : 0;
      }
    }
    qr[k] = sq_r, qi[k] = sq_i, rr[k] = sr_r, ri[k] = sr_i;
    mr += t->wgt[k] * sq_r, mi += t->wgt[k] * sq_i;
  }
  /* the constant part of q: int gamma lambda* q = 0 (the deflated translation) */
  for (int k = 0; k < t->npts; k++)
    qr[k] -= mr / t->wsum, qi[k] -= mi / t->wsum;
}

int gp_spectrum_eval(const gp_model *m, const gp_spectrum_system *s, const double *xr, const double *xi, int npts,
                     double *qr, double *qi, double *rr, double *ri) {
  double lam[2];
  int st = gp_spectrum_check_model(m, lam);
  if (st)
    return st;
  gp_spectrum_evaltab *t = gp_spectrum_eval_plan(m, s, npts);
  if (!t)
    return gp_error(GP_ENOMEM, "spectrum: no memory to evaluate an eigenfunction");
  gp_spectrum_eval_tab(t, xr, xi, qr, qi, rr, ri);
  gp_spectrum_eval_tab_free(t);
  return GP_OK;
}
