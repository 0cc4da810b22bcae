/* progress.c - the command's progress line on stderr (see progress.h). */
#include "progress.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <time.h>
#include <unistd.h>

enum { LINE_MAX_CHARS = 300 };
static const double DELAY = 0.3;    /* seconds before the first drawing: short commands show nothing
                                    ($GROWPHASE_PROGRESS_DELAY overrides it, for the tests) */
static const double INTERVAL = 0.1; /* 10 Hz */

static double mono(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int columns(void) {
  struct winsize ws;
  if (ioctl(STDERR_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 10)
    return ws.ws_col;
  return 80;
}

void cli_progress_begin(cli_progress *p, const char *cmd, const char *unit, long total) {
  memset(p, 0, sizeof *p);
  p->on = isatty(STDERR_FILENO);
  pthread_mutex_init(&p->mu, NULL);
  p->cmd = cmd;
  p->unit = unit;
  p->total = total;
  p->t0 = mono();
  p->last = -1;
  p->delay = DELAY;
  const char *d = getenv("GROWPHASE_PROGRESS_DELAY");
  char *end;
  double v = d ? strtod(d, &end) : NAN;
  if (d && end != d && v >= 0)
    p->delay = v;
}

/* Append printf-style to b (capacity cap, length *n), never past its end. */
static void add(char *b, size_t cap, size_t *n, const char *fmt, ...) __attribute__((format(printf, 4, 5)));
static void add(char *b, size_t cap, size_t *n, const char *fmt, ...) {
  if (*n + 1 >= cap)
    return;
  va_list ap;
  va_start(ap, fmt);
  int k = vsnprintf(b + *n, cap - *n, fmt, ap);
  va_end(ap);
  if (k > 0)
    *n = *n + (size_t)k < cap ? *n + (size_t)k : cap - 1;
}

/* Draw the line (p->mu held). */
static void draw(cli_progress *p, double now, int force) {
  if (!p->on || now - p->t0 < p->delay || (!force && now - p->last < INTERVAL))
    return;
  p->last = now;
  char line[LINE_MAX_CHARS + 1];
  size_t n = 0, cap = sizeof line;
  line[0] = '\0';
  add(line, cap, &n, "%s: ", p->cmd);
  if (p->unit && p->total > 0)
    add(line, cap, &n, "%ld of %ld %s%s", p->done, p->total, p->unit, p->inner[0] ? "; " : "");
  if (p->unit && p->total > 0 && !p->inner[0])
    add(line, cap, &n, " (%.0f%%)", 100.0 * (double)p->done / (double)p->total);
  if (p->inner[0])
    add(line, cap, &n, "%s", p->inner);
  add(line, cap, &n, "  %.0f s", now - p->t0);
  int w = columns() - 1; /* never the last column: some terminals wrap there */
  int len = (int)n < w ? (int)n : w;
  line[len] = '\0';
  /* rewrite: the new text, then blanks over what is left of the old one */
  fprintf(stderr, "\r%s%*s", line, p->shown > len ? p->shown - len : 0, "");
  if (p->shown > len)
    fprintf(stderr, "\r%s", line);
  fflush(stderr);
  p->shown = len;
}

static int on_report(const gp_progress *g, void *user) {
  cli_progress_slot *slot = user;
  cli_progress *p = slot->cp;
  /* a busy line (another thread drawing) skips this report: the next one comes soon */
  if (!p->on || pthread_mutex_trylock(&p->mu) != 0)
    return 0;
  double now = mono();
  if (now - p->t0 >= p->delay && now - p->last >= INTERVAL) {
    size_t n = 0, cap = sizeof p->inner;
    char *b = p->inner;
    b[0] = '\0';
    if (slot->item)
      add(b, cap, &n, "%s: ", slot->item);
    const char *stage = g->stage ? g->stage : "";
    int accurate = strcmp(stage, "accurate scheme") == 0;
    add(b, cap, &n, "%s", accurate ? "accurate" : strcmp(stage, "paper scheme") == 0 ? "paper" : stage);
    if (accurate && g->level > 0)
      add(b, cap, &n, " level %d (dx %.2g)", g->level, g->dx);
    if (isfinite(g->t) && isfinite(g->t_end))
      add(b, cap, &n, ", t = %.4g of %.4g", g->t, g->t_end);
    else if (g->total > 0)
      add(b, cap, &n, ", %ld of %ld", g->done, g->total);
    if (isfinite(g->fraction))
      add(b, cap, &n, " (%.0f%%)", 100.0 * g->fraction);
    draw(p, now, 1);
  }
  pthread_mutex_unlock(&p->mu);
  return 0;
}

gp_progress_hook *cli_progress_slot_init(cli_progress_slot *slot, cli_progress *p, const char *item) {
  slot->cp = p;
  slot->item = item;
  gp_progress_hook_init(&slot->hook, p->on ? on_report : NULL, slot);
  return &slot->hook;
}

void cli_progress_count(cli_progress *p, long add) {
  pthread_mutex_lock(&p->mu);
  p->done += add;
  if (p->done >= p->total)
    p->inner[0] = '\0';
  draw(p, mono(), 0);
  pthread_mutex_unlock(&p->mu);
}

void cli_progress_end(cli_progress *p) {
  pthread_mutex_lock(&p->mu);
  if (p->on && p->shown > 0) {
    fprintf(stderr, "\r%*s\r", p->shown, "");
    fflush(stderr);
  }
  p->shown = 0;
  p->on = 0; /* nothing more is drawn */
  pthread_mutex_unlock(&p->mu);
}
