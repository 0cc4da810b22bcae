/*
 * gp_params.h - the one parameter set every growphase module takes.
 *
 * Names, defaults and meanings follow MODEL.md.  A single table (the X-macro
 * GP_PARAM_LIST) drives parsing, validation with the allowed range per name,
 * `--list`, and the JSON echo of inputs: adding a parameter is one line.
 *
 * A gp_params records, per name, its value, whether the user gave it, and
 * whether a computation read it (gp_par marks it), so that output can echo
 * exactly the parameters a result depends on, defaults included.
 */
#ifndef GP_PARAMS_H
#define GP_PARAMS_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Allowed ranges. */
typedef enum gp_range {
  GP_R_POS,    /* finite, > 0 */
  GP_R_NONNEG, /* finite, >= 0 */
  GP_R_FINITE, /* finite */
  GP_R_INT1,   /* integer >= 1 */
  GP_R_INT0,   /* integer >= 0 */
  GP_R_ENUM    /* one of a list of words (rho_bc) */
} gp_range;

/* PX(id, name, default (NAN = none), range, group, description)
 * group: 'm' material/model, 'a' active, '2' two-part, 'q' quantity input. */
#define GP_PARAM_LIST(PX)                                                                                              \
  PX(E, "E", 1.0, GP_R_POS, 'm', "elastic modulus")                                                                    \
  PX(ETA, "eta", 1.0, GP_R_POS, 'm', "viscosity")                                                                      \
  PX(GAMMA, "gamma", 1.0, GP_R_POS, 'm', "substrate friction")                                                         \
  PX(L0, "L0", 10.0, GP_R_POS, 'm', "initial length")                                                                  \
  PX(SIGMA_B, "sigma_b", NAN, GP_R_FINITE, 'm', "imposed boundary stress (imposed-stress model)")                      \
  PX(ZETA, "zeta", NAN, GP_R_FINITE, 'a', "active-stress strength (active model)")                                     \
  PX(RHO0, "rho0", 1.0, GP_R_POS, 'a', "logistic carrying capacity")                                                   \
  PX(RHO_HAT, "rho_hat", 1.5, GP_R_POS, 'a', "mechanical set point, f(rho_hat) = 0")                                   \
  PX(RHO_S, "rho_s", 1.0, GP_R_POS, 'a', "saturation density of f")                                                    \
  PX(KAPPA, "kappa", 1.0, GP_R_NONNEG, 'a', "birth-death rate")                                                        \
  PX(D, "D", 0.1, GP_R_NONNEG, 'a', "density diffusivity (numerical regularisation)")                                  \
  PX(RHO_BC, "rho_bc", 0.0, GP_R_ENUM, 'a', "density boundary condition: rho0, zero or neumann")                       \
  PX(DIM, "d", 1.0, GP_R_INT1, 'm', "spatial dimension of the isotropic steady state")                                 \
  PX(E_L, "E_l", NAN, GP_R_POS, '2', "elastic modulus of the left part")                                               \
  PX(E_R, "E_r", NAN, GP_R_POS, '2', "elastic modulus of the right part")                                              \
  PX(ETA_L, "eta_l", NAN, GP_R_POS, '2', "viscosity of the left part")                                                 \
  PX(ETA_R, "eta_r", NAN, GP_R_POS, '2', "viscosity of the right part")                                                \
  PX(GAMMA_L, "gamma_l", NAN, GP_R_POS, '2', "friction of the left part")                                              \
  PX(GAMMA_R, "gamma_r", NAN, GP_R_POS, '2', "friction of the right part")                                             \
  PX(L_L0, "L_l0", NAN, GP_R_POS, '2', "initial length of the left part")                                              \
  PX(L_R0, "L_r0", NAN, GP_R_POS, '2', "initial length of the right part")                                             \
  PX(X, "x", NAN, GP_R_FINITE, 'q', "position in the current configuration")                                           \
  PX(Y, "y", NAN, GP_R_FINITE, 'q', "source position (Green's function)")                                              \
  PX(L, "L", NAN, GP_R_POS, 'q', "current length")                                                                     \
  PX(T, "t", NAN, GP_R_NONNEG, 'q', "time")                                                                            \
  PX(N, "n", NAN, GP_R_INT0, 'q', "mode number")                                                                       \
  PX(RHO, "rho", NAN, GP_R_NONNEG, 'q', "cell number density")                                                         \
  PX(LAMBDA, "lambda", NAN, GP_R_POS, 'q', "stretch dx/dX")                                                            \
  PX(M, "m", NAN, GP_R_FINITE, 'q', "Seth-Hill index")                                                                 \
  PX(L_L, "L_l", NAN, GP_R_POS, 'q', "current length of the left part")                                                \
  PX(L_R, "L_r", NAN, GP_R_POS, 'q', "current length of the right part")

typedef enum gp_param_id {
#define GP_X_ID(id, name, def, range, group, desc) GP_P_##id,
  GP_PARAM_LIST(GP_X_ID)
#undef GP_X_ID
      GP_NPARAMS
} gp_param_id;

/* Values of rho_bc. */
enum { GP_RHO_BC_RHO0 = 0, GP_RHO_BC_ZERO = 1, GP_RHO_BC_NEUMANN = 2 };

typedef struct gp_param_info {
  const char *name;
  double def; /* NAN: no default */
  gp_range range;
  char group;
  const char *desc;
} gp_param_info;

typedef struct gp_params {
  double v[GP_NPARAMS];
  unsigned char given[GP_NPARAMS]; /* set by the user (argv or scene file) */
  unsigned char used[GP_NPARAMS];  /* read by a computation (gp_par) */
} gp_params;

/* Table entry of parameter `id`. */
const gp_param_info *gp_param_info_of(int id);
/* Index of the parameter called `name`, or -1. */
int gp_param_lookup(const char *name);
/* Text of the allowed range of parameter `id` ("> 0", "one of rho0, zero, neumann"). */
const char *gp_param_range_text(int id);
/* Comma-separated list of every parameter name (for error messages). */
const char *gp_param_names(void);

/* Fill with defaults; nothing given, nothing used. */
void gp_params_init(gp_params *p);
/* Set `name` from text; validates the value.  GP_EINVAL on an unknown name
 * (the message lists the known ones) or a value outside the allowed range. */
int gp_params_set(gp_params *p, const char *name, const char *value);
/* Set from "name=value".  GP_EINVAL on a malformed assignment. */
int gp_params_assign(gp_params *p, const char *assignment);
/* Set a numeric value directly (validated as gp_params_set). */
int gp_params_set_value(gp_params *p, int id, double value);

/* Value of `id`, marking it used.  NAN if it has no value. */
double gp_par(gp_params *p, int id);
/* 1 if `id` has a value (given or by default). */
int gp_par_has(const gp_params *p, int id);
/* GP_EINVAL "missing required parameter" unless `id` has a value; marks it used. */
int gp_par_require(gp_params *p, int id, const char *who);
/* Mark every parameter unused (before a new computation). */
void gp_params_clear_used(gp_params *p);

/* Name of the rho_bc value `v` ("rho0", "zero", "neumann"). */
const char *gp_rho_bc_name(int v);

#ifdef __cplusplus
}
#endif
#endif /* GP_PARAMS_H */
