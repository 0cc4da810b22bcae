/* main.c - the growphase command: a table of subcommands. */
#include <stdio.h>
#include <string.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "cli.h"
#include "growphase/gp_status.h"

typedef struct command {
  const char *name;
  int (*fn)(int argc, char **argv);
  const char *summary;
} command;

static const command commands[] = {
    {"report", cmd_report, "every reference scene: the paper's statement beside growphase's answer"},
    {"run", cmd_run, "answer a scene's questions with the least model that can: run SCENE... [--json]"},
    {"validate", cmd_validate,
     "check another solver's trajectory against a scene: validate SCENE --trajectory FILE.csv [--json]"},
    {"eval", cmd_eval, "evaluate a closed form: eval QUANTITY name=value ... [--json] | eval --list"},
    {"simulate", cmd_simulate, "integrate the full model in time: simulate name=value ... --t-end T [--json]"},
    {"spectrum", cmd_spectrum,
     "growth rates about the steady state: spectrum name=value ... [--modes K] [--basis N] [--solver "
     "dense|arpack|exact|auto] [--json]"},
    {"scaling", cmd_scaling,
     "the slowest rate near the threshold, by every solver: scaling name=value ... --eps FROM:TO:COUNT [--solver "
     "dense|arpack|exact|all] [--basis N] [--json]"},
    {"track", cmd_track,
     "follow the least-stable eigenvalues along a parameter: track name=value ... --vary NAME=FROM:TO:COUNT[:log] "
     "[--modes K] [--json]"},
    {"sweep", cmd_sweep,
     "a quantity over a grid of one or two parameters: sweep SCENE --vary NAME=FROM:TO:COUNT[:log] --quantity Q [--out "
     "FILE.csv] [--resume] [--jobs J]"},
    {"orbit", cmd_orbit,
     "the limit cycle by shooting: orbit [SCENE] [name=value ...] [--vary NAME=FROM:TO:COUNT] [--json]"},
    {"boundary", cmd_boundary,
     "the stability boundary: boundary name=value ... --vary NAME=FROM:TO:COUNT --along NAME2 [--json]"},
    {"profile", cmd_profile, "a closed form on a grid as CSV: profile QUANTITY ... --points N [--out FILE.csv]"},
};

static void usage(FILE *f) {
  fprintf(f, "usage: growphase COMMAND [arguments]\n       growphase COMMAND --help | help COMMAND | help --usage | "
             "--version\n\ncommands:\n");
  for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
    fprintf(f, "  %-10s %s\n", commands[i].name, commands[i].summary);
  fprintf(f, "\nWith no command, growphase runs `report`.\n");
}

static const command *lookup(const char *name) {
  for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
    if (strcmp(name, commands[i].name) == 0)
      return &commands[i];
  return NULL;
}

static int unknown(const char *name) {
  fprintf(stderr, "growphase: error: unknown command '%s'\n", name);
  usage(stderr);
  return 2;
}

/* `growphase help [COMMAND | --usage]`: a command's help, or every command's usage line (from its option table). */
static int help(int argc, char **argv) {
  if (argc < 3) {
    usage(stdout);
    return 0;
  }
  if (argc > 3)
    return cli_usage_error("help: one command at a time (got '%s' after '%s')", argv[3], argv[2]);
  if (strcmp(argv[2], "--usage") == 0) {
    int rc = 0;
    for (size_t i = 0; i < sizeof commands / sizeof commands[0] && !rc; i++) {
      char *sub[] = {(char *)commands[i].name, "--usage", NULL};
      rc = commands[i].fn(2, sub);
    }
    return rc;
  }
  const command *c = lookup(argv[2]);
  if (!c)
    return unknown(argv[2]);
  char *sub[] = {(char *)c->name, "--help", NULL};
  return c->fn(2, sub);
}

#ifdef GP_LAZY_BLAS_THREADS
/* OpenBLAS's constructor (gotoblas_init, before main) calls blas_thread_init, which starts the thread
 * pool; its idle worker then spins on sched_yield for OpenBLAS's thread timeout (2^28 cycles, ~0.1 s
 * here) before it sleeps, a second core busy through every short process.  The link routes that call
 * here (-Wl,--wrap=blas_thread_init, CMakeLists.txt); before main it does nothing, so the pool stays
 * unstarted and OpenBLAS starts it itself at the first BLAS call that uses threads (exec_blas checks
 * blas_server_avail); the thread count (blas_cpu_number) is set as before. */
int __real_blas_thread_init(void);
int __wrap_blas_thread_init(void);
static int main_entered;
int __wrap_blas_thread_init(void) { return main_entered ? __real_blas_thread_init() : 0; }
#endif

int main(int argc, char **argv) {
#ifdef GP_LAZY_BLAS_THREADS
  main_entered = 1;
#endif
#if defined(__GLIBC__) && defined(M_MMAP_THRESHOLD) && defined(M_TRIM_THRESHOLD)
  /* The spectrum's pencils and LU copies (dimension 100 to 1000: 0.1 to 16 MB) are allocated and freed
   * level by level; above glibc's mmap threshold (128 kB at the start) each came fresh from mmap and was
   * zero-filled page by page at first touch, ~900 page faults in a default two-part Galerkin spectrum.
   * Blocks up to 32 MB from the heap, which keeps up to 64 MB free at its top, reuse those pages (600
   * faults; bench/bench_spectrum_default.py, README "spectrum").  Results are unchanged. */
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
#endif
  if (argc < 2)
    return cmd_report(1, argv);
  if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) {
    usage(stdout);
    return 0;
  }
  if (strcmp(argv[1], "--version") == 0) {
    printf("growphase %s\n", gp_version());
    return 0;
  }
  if (strcmp(argv[1], "help") == 0)
    return help(argc, argv);
  const command *c = lookup(argv[1]);
  if (c)
    return c->fn(argc - 1, argv + 1);
  return unknown(argv[1]);
}
