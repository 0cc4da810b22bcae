/* track_grid.h - the spectrum tests' paths: `track` over 8 evenly spaced values of one parameter. */
#ifndef GP_TEST_TRACK_GRID_H
#define GP_TEST_TRACK_GRID_H
#include "growphase/gp_params.h"
#include "growphase/gp_spectrum.h"

/* p from the defaults with the assignments fixed and fixed2 (NULL: none), *id the varied parameter, v[0..7]
 * from a to b; track with the default options (fixed_pencil: o.fixed, the Galerkin pencil as given).  The
 * status of gp_spectrum_track (r holds the result only when it is GP_OK). */
static int track_grid8(gp_params *p, const char *fixed, const char *fixed2, const char *vary, double a, double b,
                       int fixed_pencil, int *id, double v[8], gp_track_result *r) {
  gp_params_init(p);
  gp_params_assign(p, fixed);
  if (fixed2)
    gp_params_assign(p, fixed2);
  *id = gp_param_lookup(vary);
  for (int i = 0; i < 8; i++)
    v[i] = a + (b - a) * i / 7.0;
  gp_track_opts o;
  gp_track_opts_defaults(&o);
  o.fixed = fixed_pencil;
  return gp_spectrum_track(p, *id, v, 8, &o, r);
}
#endif
