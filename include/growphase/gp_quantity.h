/*
 * gp_quantity.h - the table of quantities behind `growphase eval` and
 * `growphase sweep`: closed forms (src/closed/quantities.c), the spectrum
 * quantities (src/spectrum/quantity.c, active_modes.c) and a time-stepper
 * run summarised (src/scene/quantity_sim.c).  Each entry takes a gp_params
 * and fills a gp_result; entries with method options (the spectrum's solver
 * and basis, the time-stepper's scheme and tolerance) also take them as a
 * gp_quantity_opts, and say in a mask which options apply.
 *
 * The table lives above closed/, spectrum/ and scene/: a consumer of the
 * closed forms alone calls the gp_closed_quantity_* functions of
 * gp_closed.h and links only closed/ and core/.
 */
#ifndef GP_QUANTITY_H
#define GP_QUANTITY_H

#include "growphase/gp_params.h"
#include "growphase/gp_result.h"
#include "growphase/gp_spectrum.h"
#include "growphase/gp_stepper.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Method options of a quantity: a bit each (gp_quantity.opts says which apply). */
#define GP_QOPT_SOLVER 0x01u     /* spectrum: solver (auto, dense, arpack, exact) */
#define GP_QOPT_BASIS 0x02u      /* spectrum: basis size N */
#define GP_QOPT_FAMILY 0x04u     /* spectrum: basis family (cosine, poly) */
#define GP_QOPT_MODES 0x08u      /* spectrum: number of modes K (instead of the parameter n) */
#define GP_QOPT_TOL 0x10u        /* spectrum: eigenvalue tolerance; simulation: L tolerance (accurate scheme) */
#define GP_QOPT_SCHEME 0x20u     /* simulation: paper or accurate */
#define GP_QOPT_INTEGRATOR 0x40u /* simulation: integrator of the accurate scheme */
#define GP_QOPT_DT 0x80u         /* simulation: time step of the paper scheme */

/* Inputs only; a field is read only when its bit is set in `given`. */
typedef struct gp_quantity_opts {
  unsigned given; /* GP_QOPT_* bits of the fields set */
  gp_spectrum_solver solver;
  int nbasis;
  gp_spectrum_basis family;
  int nmodes;
  double tol;
  gp_scheme scheme;
  gp_integrator integrator;
  double dt;
} gp_quantity_opts;
/* Nothing given (every quantity uses its defaults). */
void gp_quantity_opts_init(gp_quantity_opts *o);

typedef struct gp_quantity {
  const char *name;
  const char *summary;
  const char *inputs;  /* human-readable list of the inputs */
  const char *outputs; /* human-readable list of the outputs */
  int (*eval)(gp_params *p, gp_result *r);
  unsigned flags; /* GP_QUANTITY_* */
  /* With method options (NULL for quantities without any: opts is then 0). */
  int (*eval_opts)(gp_params *p, const gp_quantity_opts *o, gp_result *r);
  unsigned opts; /* GP_QOPT_* bits that apply */
} gp_quantity;

/* The quantity calls a non-reentrant library (ARPACK keeps Fortran SAVE
 * state): never evaluate it from two threads at once. */
#define GP_QUANTITY_SERIAL 1u

int gp_quantity_count(void);
const gp_quantity *gp_quantity_at(int i);
/* NULL if unknown. */
const gp_quantity *gp_quantity_lookup(const char *name);
/* Comma-separated list of quantity names. */
const char *gp_quantity_names(void);
/* Evaluate q with options o (may be NULL): GP_EINVAL naming the option if o
 * gives one that q does not take. */
int gp_quantity_eval(const gp_quantity *q, gp_params *p, const gp_quantity_opts *o, gp_result *r);

#ifdef __cplusplus
}
#endif
#endif /* GP_QUANTITY_H */
