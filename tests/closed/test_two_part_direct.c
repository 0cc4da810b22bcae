/*
 * test_two_part_direct.c - the two-part velocity problem solved directly and
 * compared with (a) the paper's 3x3 matrix of Sec. S5 evaluated literally in
 * long double and (b) growphase's rewritten closed form.
 *
 * Direct solve: in part a the growing branch u = x gives ell_a^2 v'' = v and
 * sigma = E_a + eta_a dv/dx; sigma = s at both ends, v and sigma continuous
 * at the interface: a 4x4 system in a bounded exponential basis, solved with
 * LAPACKE_dgesv (partial pivoting), whose info is checked.  This is a
 * different route from the paper's cosh/sinh elimination.
 *
 * Tolerances, relative to max(|v_l|, |v_r|, T_l |w_l|, T_r |w_r|) (the edge
 * speeds and the edge terms they are sums of set the scale; v_I may vanish), for part lengths L_a/ell_a in [1e-2, 30]: closed form and
 * paper's matrix vs the direct solve 1e-11 (the direct solve's own error is
 * about cond(M) eps ~ 1e3 x 2e-16, seen up to 7e-13); closed form vs the
 * paper's matrix 1e-13 (both accurate to a few ulps there).  The paper's literal
 * matrix is evaluated in long double, so its 0/0 as L -> 0 costs at most
 * ~1e4 ulps of long double (1e-15) at L/ell = 1e-2.
 * Random parameters: moduli in [0.5, 3], eta, gamma in [0.2, 5], s in [0, 5].
 */
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "growphase/gp_closed.h"

static double urand(unsigned long *st, double a, double b) {
  *st = *st * 6364136223846793005UL + 1442695040888963407UL;
  return a + (b - a) * (double)(*st >> 11) / 9007199254740992.0;
}

static void part(gp_part *p, double E, double eta, double gamma) {
  p->E = E;
  p->eta = eta;
  p->gamma = gamma;
  p->ell = sqrt(eta / gamma);
  p->Z = sqrt(eta * gamma);
  p->tau = eta / E;
  p->L0 = 1;
}

int main(void) {
  unsigned long st = 20261214UL;
  int fails = 0, n = 0;
  double worst_direct = 0, worst_paper = 0, worst_cp = 0;
  for (int it = 0; it < 2000; it++) {
    gp_part l, r;
    part(&l, urand(&st, 0.5, 3), urand(&st, 0.2, 5), urand(&st, 0.2, 5));
    part(&r, urand(&st, 0.5, 3), urand(&st, 0.2, 5), urand(&st, 0.2, 5));
    double s = urand(&st, 0, 5);
    double Ll = l.ell * exp(urand(&st, log(1e-2), log(30.0)));
    double Lr = r.ell * exp(urand(&st, log(1e-2), log(30.0)));
    double a = Ll / l.ell, b = Lr / r.ell;
    /* Bounded exponential basis in each part (entries of modulus <= max(Z, 1),
     * so the system is well conditioned for any length):
     *   left  v = P e^{-th} + Q e^{th - a},   sigma = E_l + Z_l (-P e^{-th} + Q e^{th - a})
     *   right v = R e^{-th'} + U e^{th' - b}, sigma = E_r + Z_r (-R e^{-th'} + U e^{th' - b}) */
    double ea = exp(-a), eb = exp(-b);
    double M[16] = {
        -l.Z,      l.Z * ea, 0,         0,         /* sigma(x_l) = s */
        ea,        1,        -1,        -eb,       /* v continuous at x_I */
        -l.Z * ea, l.Z,      r.Z,       -r.Z * eb, /* sigma continuous at x_I */
        0,         0,        -r.Z * eb, r.Z,       /* sigma(x_r) = s */
    };
    double rhs[4] = {s - l.E, 0, r.E - l.E, s - r.E};
    lapack_int ipiv[4];
    lapack_int info = LAPACKE_dgesv(LAPACK_ROW_MAJOR, 4, 1, M, 4, ipiv, rhs, 1);
    if (info != 0) {
      printf("FAIL dgesv info = %d\n", (int)info);
      fails++;
      continue;
    }
    double vl = rhs[0] + rhs[1] * ea, vI = rhs[2] + rhs[3] * eb, vr = rhs[2] * eb + rhs[3];

    /* The paper's 3x3 matrix (S5), literally, in long double. */
    long double Sl = 1.0L / coshl(a), Sr = 1.0L / coshl(b), Tl = tanhl(a), Tr = tanhl(b);
    long double D = 1.0L / (l.Z * Tl + r.Z * Tr);
    long double f1 = (long double)l.E - s, f2 = (long double)r.E - l.E, f3 = (long double)s - r.E;
    long double pvl = D * ((1 + (long double)r.Z / l.Z * Tl * Tr) * f1 + Sl * f2 + Sl * Sr * f3);
    long double pvI = D * (Sl * f1 + f2 + Sr * f3);
    long double pvr = D * (Sl * Sr * f1 + Sr * f2 + (1 + (long double)l.Z / r.Z * Tl * Tr) * f3);
    long double pdL = D * (((1 - Sl) * (1 + Sr) + (long double)r.Z / l.Z * Tl * Tr) * -f1 +
                           ((1 + Sl) * (1 - Sr) + (long double)l.Z / r.Z * Tl * Tr) * f3);

    gp_two_part tp;
    if (gp_closed_two_part(&l, &r, s, Ll, Lr, NAN, &tp)) {
      printf("FAIL gp_closed_two_part returned an error\n");
      fails++;
      continue;
    }
    /* Natural scale: the edge speeds and the edge terms T_a w_a they are made of. */
    double scale = fmax(fmax(fabs(vl), fabs(vr)), fmax(fabs(tanh(a) * tp.w_l), fabs(tanh(b) * tp.w_r)));
    double e1 =
        fmax(fmax(fabs(tp.v_l - vl), fabs(tp.v_I - vI)), fmax(fabs(tp.v_r - vr), fabs(tp.dLdt - (vr - vl)))) / scale;
    double e2 = fmax(fmax(fabsl(pvl - vl), fabsl(pvI - vI)), fmaxl(fabsl(pvr - vr), fabsl(pdL - (vr - vl)))) / scale;
    double e3 =
        fmax(fmax(fabsl(pvl - tp.v_l), fabsl(pvI - tp.v_I)), fmaxl(fabsl(pvr - tp.v_r), fabsl(pdL - tp.dLdt))) / scale;
    if (e3 > worst_cp)
      worst_cp = e3;
    if (!(e3 <= 1e-13)) {
      printf("FAIL case %d: a = %g, b = %g: closed form vs paper matrix %.3g [%.17g %.17g %.17g %.17g %.17g %.17g "
             "%.17g %.17g %.17g]\n",
             it, a, b, e3, l.E, l.eta, l.gamma, r.E, r.eta, r.gamma, s, Ll, Lr);
      fails++;
    }
    if (e1 > worst_direct)
      worst_direct = e1;
    if (e2 > worst_paper)
      worst_paper = e2;
    if (!(e1 <= 1e-11) || !(e2 <= 1e-11)) {
      printf("FAIL case %d: a = %g, b = %g: closed form vs direct %.3g, paper matrix vs direct %.3g\n", it, a, b, e1,
             e2);
      fails++;
    }
    n++;
  }
  printf("%s two_part closed form vs direct 4x4 solve: worst %.3g (relative to max edge speed), %d cases\n",
         worst_direct <= 1e-11 ? "PASS" : "FAIL", worst_direct, n);
  printf("%s paper's 3x3 matrix (S5, long double) vs direct 4x4 solve: worst %.3g\n",
         worst_paper <= 1e-11 ? "PASS" : "FAIL", worst_paper);
  printf("%s two_part closed form vs the paper's 3x3 matrix: worst %.3g\n", worst_cp <= 1e-13 ? "PASS" : "FAIL",
         worst_cp);
  printf("%d failures\n", fails);
  return fails ? 1 : 0;
}
