/* progress.c - progress reports through a caller's hook, and cancellation (gp_progress.h). */
#include "growphase/gp_progress.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "growphase/gp_status.h"

void gp_progress_hook_init(gp_progress_hook *h, gp_progress_fn fn, void *user) {
  h->fn = fn;
  h->user = user;
  h->cancelled = 0;
  h->level = 0;
  h->last_dx = NAN;
}

void gp_progress_init(gp_progress *p, const char *stage) {
  p->stage = stage;
  p->item = NULL;
  p->fraction = NAN;
  p->t = p->t_end = NAN;
  p->level = 0;
  p->dx = NAN;
  p->nodes = 0;
  p->done = p->total = 0;
}

static int cancelled(const gp_progress *p) {
  if (p->level > 0 && isfinite(p->t) && p->stage && strcmp(p->stage, "accurate scheme") == 0)
    return gp_error(GP_EINTR, "cancelled by the progress callback (%s, mesh level %d, at t = %g)", p->stage, p->level,
                    p->t);
  if (isfinite(p->t))
    return gp_error(GP_EINTR, "cancelled by the progress callback (%s, at t = %g)", p->stage ? p->stage : "", p->t);
  if (p->total > 0)
    return gp_error(GP_EINTR, "cancelled by the progress callback (%s, after %ld of %ld)", p->stage, p->done, p->total);
  return gp_error(GP_EINTR, "cancelled by the progress callback (%s)", p->stage ? p->stage : "");
}

int gp_progress_report(gp_progress_hook *h, const gp_progress *p) {
  if (!h)
    return GP_OK;
  if (h->cancelled)
    return cancelled(p);
  if (!h->fn)
    return GP_OK;
  if (h->fn(p, h->user) != 0) {
    h->cancelled = 1;
    return cancelled(p);
  }
  return GP_OK;
}

int gp_progress_stepper(gp_progress_hook *h, int accurate, int first, double t, double t_end, double dx, int nodes) {
  if (!h)
    return GP_OK;
  if (first) {
    /* a finer mesh than the last pass's: the next level of the same run; else a new run */
    h->level = h->level > 0 && isfinite(h->last_dx) && dx < h->last_dx ? h->level + 1 : 1;
    h->last_dx = dx;
  }
  gp_progress p;
  gp_progress_init(&p, accurate ? "accurate scheme" : "paper scheme");
  p.t = t;
  p.t_end = t_end;
  p.fraction = t_end > 0 ? fmin(1.0, fmax(0.0, t / t_end)) : NAN;
  p.level = h->level > 0 ? h->level : 1;
  p.dx = dx;
  p.nodes = nodes;
  return gp_progress_report(h, &p);
}
