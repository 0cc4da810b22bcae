/* main.c - uses the installed library: Lstar/L0 = 2 at sigma_b/E = 1/2. */
#include <growphase/gp_model.h>
#include <growphase/gp_params.h>
#include <stdio.h>

int main(void) {
  gp_params p;
  gp_model m;
  double lam;
  gp_params_init(&p);
  if (gp_params_assign(&p, "sigma_b=0.5") || gp_model_from_params(&p, &m, 1, 0) ||
      gp_model_steady_stretch(&m, 0, &lam) || lam != 2.0) {
    printf("FAIL installed growphase\n");
    return 1;
  }
  printf("PASS installed growphase: L*/L0 = %g\n", lam);
  return 0;
}
