/* cli.h - shared pieces of the growphase command: output writers, atomic files, errors. */
#ifndef GP_CLI_H
#define GP_CLI_H

#include <stdio.h>

#include "growphase/gp_params.h"
#include "growphase/gp_result.h"
#include "growphase/gp_scene.h"

/* Print "growphase: error: <last library error>" on stderr; return the exit code for `status`. */
int cli_fail(int status);
/* Print a usage error (exit code 2). */
int cli_usage_error(const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 1, 2)))
#endif
    ;

struct cJSON;
/* Write a result as an aligned two-column table. */
void cli_print_table(FILE *f, const gp_result *r);
/* Write {"quantity", "inputs", "outputs", "method", ...} as JSON (cJSON). */
int cli_print_json(FILE *f, const gp_result *r, const gp_params *p, const char *command);
/* Write `root` (consumed) as one JSON object inside the envelope every command shares
 * (data/schema/growphase.schema.json): {"growphase": version, "command", "status": "ok", ...root's members}. */
int cli_json_write(FILE *f, struct cJSON *root, const char *command);
/* OpenBLAS's thread count set to n (when the BLAS linked is OpenBLAS; a no-op otherwise); returns the
 * count before, for restoring (0 if unknown: restoring 0 is a no-op). */
int cli_blas_threads_set(int n);
/* Add {"inputs": {every parameter the computation used, defaults included}} to a JSON object. */
void cli_json_add_inputs(struct cJSON *root, const gp_params *p);
/* Numbers formatted to round-trip (15 digits, 17 where needed). */
size_t cli_num(char *buf, size_t n, double v); /* returns the length written (n > 25 holds any number) */

/* Files written whole or not at all: write to PATH.tmp.PID, fsync, rename. */
typedef struct cli_atomic {
  FILE *f;
  char path[4096];
  char tmp[4200];
} cli_atomic;
int cli_atomic_open(cli_atomic *a, const char *path);
int cli_atomic_commit(cli_atomic *a);
void cli_atomic_abort(cli_atomic *a);

/* Scene by path (contains '/' or ends in .ini), by name in $GROWPHASE_DATA/scenes,
 * the source tree's data/scenes, the installed data, or the built-in table. */
int cli_load_scene(const char *name, gp_scene *sc);

/* Subcommands. */
int cmd_eval(int argc, char **argv);
int cmd_profile(int argc, char **argv);
int cmd_report(int argc, char **argv);
int cmd_sweep(int argc, char **argv);
int cmd_run(int argc, char **argv);
int cmd_validate(int argc, char **argv);
int cmd_spectrum(int argc, char **argv);
int cmd_scaling(int argc, char **argv);
int cmd_track(int argc, char **argv);
int cmd_simulate(int argc, char **argv);
int cmd_orbit(int argc, char **argv);
int cmd_boundary(int argc, char **argv);
/* cmd_orbit.c: `run`'s periodic orbit of an unstable, oscillatory scene (0 shown, 1 not admitted, 2 failed) */
int cli_scene_orbit(const gp_params *p, int json, struct cJSON *into);

#endif
