/*
 * stepper_test.h - private: test-only knobs of the time-stepper, for
 * tests/stepper and bench/bench_stepper.c (not part of the public API; the
 * public gp_stepper_opts holds the user's inputs only).
 */
#ifndef GP_STEPPER_TEST_H
#define GP_STEPPER_TEST_H

#include "growphase/gp_stepper.h"

typedef struct gp_stepper_test_opts {
  double h_fixed;         /* accurate, ARK4 only: > 0 takes fixed steps of this size without error
                             control (for measuring the order in time); 0 (default) adaptive */
  int lapack;             /* 1: assemble, then LAPACK dptsv, in separate passes (the reference path,
                             kept for benchmarks and tests); 0 (default): the fused single-sweep
                             LDL^T solve, which gives the same velocities to rounding (~1e-15) */
  int explicit_diffusion; /* paper scheme: forward Euler for diffusion too (limit D dt/dx^2 <= 1/2) */
  double atol_scale;      /* accurate: the integrators' absolute tolerance is 1e-3 tol times this
                             (0, the default: 1); gp_stepper_run uses 10 (and 0.1 when that
                             estimate is too large) on its last level to measure the time
                             integration's error (run.c) */
} gp_stepper_test_opts;

/* Defaults: all off (the library's behaviour without test knobs). */
void gp_stepper_test_opts_init(gp_stepper_test_opts *t);

/* gp_stepper_init and gp_stepper_run with test knobs (t == NULL: the defaults). */
int gp_stepper_init_test(gp_stepper *s, const gp_model *m, const gp_stepper_opts *o, const gp_stepper_test_opts *t);
int gp_stepper_run_test(const gp_model *m, const gp_stepper_opts *o, const gp_stepper_test_opts *t, gp_stepper_traj *tr,
                        gp_stepper_snapshot_fn snap, void *user_data);

#endif
