/*
 * progress.h - the command's progress line on stderr (gp_progress.h reports, rendered).
 *
 * Only when stderr is a terminal (isatty(2)): one line, rewritten with '\r',
 * at most 10 times a second and not before the work has run 0.3 s (short
 * commands show nothing; $GROWPHASE_PROGRESS_DELAY sets that delay, for tests), cut to the terminal's width so that it never wraps,
 * and cleared by cli_progress_end, before anything else is printed on stderr.
 * Never on stdout: --json output and tables are untouched.
 * Thread-safe: the callbacks and counters may be called from OpenMP threads.
 */
#ifndef GP_CLI_PROGRESS_H
#define GP_CLI_PROGRESS_H

#include <pthread.h>

#include "growphase/gp_progress.h"

typedef struct cli_progress {
  int on;                 /* stderr is a terminal */
  pthread_mutex_t mu;     /* guards what follows */
  const char *cmd;        /* "simulate", "report", ... */
  const char *unit;       /* of the count: "scenes", "points"; NULL: no count */
  long done, total;       /* the command's own count */
  double t0, last, delay; /* start, last drawn (monotonic seconds), seconds before the first drawing */
  int shown;              /* characters on the line now */
  char inner[200];        /* the latest library report, in words */
} cli_progress;

/* A progress hook with what it reports on (one per concurrent computation). */
typedef struct cli_progress_slot {
  cli_progress *cp;
  const char *item; /* e.g. the scene's name, or NULL */
  gp_progress_hook hook;
} cli_progress_slot;

/* Start: `cmd` names the line; `unit` and `total` the command's count (NULL, 0: none). */
void cli_progress_begin(cli_progress *p, const char *cmd, const char *unit, long total);
/* A hook for the library (gp_stepper_opts.progress, gp_answer_opts.progress) reporting into p, about `item`.
 * The hook is &slot->hook; it never cancels. */
gp_progress_hook *cli_progress_slot_init(cli_progress_slot *slot, cli_progress *p, const char *item);
/* `add` more items of the count are done (and item `item` finished, or NULL). */
void cli_progress_count(cli_progress *p, long add);
/* Clear the line (call before printing anything else on stderr, and at the end). */
void cli_progress_end(cli_progress *p);

#endif
