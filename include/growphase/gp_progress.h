/*
 * gp_progress.h - progress reports from long computations, and cancellation.
 *
 * A computation that can take more than a second (the time-stepper, most of
 * all its accurate scheme with its mesh levels; a scene's answers; a
 * validation) takes an optional hook: a callback and its user data.  The
 * library calls it with a gp_progress record - what it is doing and how far
 * it is - at every output time of a time-stepper run (1000 times a run by
 * default: a callback that draws should limit its own rate, as the CLI's
 * does at 10 Hz).  The library never prints: rendering is the caller's.
 *
 * Cancellation: a callback that returns nonzero asks the computation to stop.
 * The library stops at that report and returns GP_EINTR with the message
 * "cancelled by the progress callback ..." (naming where); the hook remembers
 * it (hook->cancelled), and every later report through the same hook returns
 * GP_EINTR at once without calling back, so that a computation made of many
 * runs (a scene's answers) stops as a whole.  Like the SUNDIALS callbacks
 * (SUNDIALS' user-supplied functions return 0 on success, nonzero to stop),
 * the callback must not unwind through the library (no longjmp, no C++ or
 * foreign-language exceptions): it returns.
 *
 * Threads: the callback runs on the computing thread.  A hook carries the
 * library's bookkeeping (the mesh-level count, the cancelled flag), so give
 * each concurrent computation its own hook (several hooks may share one
 * callback and user data, which must then be thread-safe).
 */
#ifndef GP_PROGRESS_H
#define GP_PROGRESS_H

#ifdef __cplusplus
extern "C" {
#endif

/* What is being done and how far it is (NAN / 0 / NULL where a field does not apply). */
typedef struct gp_progress {
  const char *stage; /* "paper scheme", "accurate scheme", or a front end's: "report", "sweep", "validate" */
  const char *item;  /* what the stage works on (a scene's name), or NULL */
  double fraction;   /* of the current pass, in [0, 1]: t/t_end for a time-stepper run; NAN if unknown */
  double t, t_end;   /* time-stepper: time reached and end time; NAN otherwise */
  int level;         /* accurate scheme: mesh level of this pass, 1, 2, ... (the mesh halved each level, at
                        least 3 levels); paper scheme: 1; 0 if not a time-stepper */
  double dx;         /* time-stepper: the pass's largest element length; NAN otherwise */
  int nodes;         /* time-stepper: nodes of the current mesh; 0 otherwise */
  long done, total;  /* items done of total (scenes, points); 0, 0 if not counted */
} gp_progress;

/* Nonzero return: cancel (see above). */
typedef int (*gp_progress_fn)(const gp_progress *p, void *user);

typedef struct gp_progress_hook {
  gp_progress_fn fn;
  void *user;
  int cancelled; /* set by the library once fn asked to stop */
  /* the library's bookkeeping (gp_progress_hook_init clears it) */
  int level;
  double last_dx;
} gp_progress_hook;

/* A hook calling fn with user (fn may be NULL: reports are then dropped). */
void gp_progress_hook_init(gp_progress_hook *h, gp_progress_fn fn, void *user);
/* A record with every field "does not apply" and the given stage. */
void gp_progress_init(gp_progress *p, const char *stage);
/* Report p through h (h or h->fn NULL: GP_OK).  GP_EINTR, recorded with
 * gp_error, if the callback asks to stop now or did before. */
int gp_progress_report(gp_progress_hook *h, const gp_progress *p);

/* For the time-stepper: one output time of a pass at largest element length dx
 * with `nodes` nodes; first = 1 at a pass's first report.  The mesh level
 * counts passes: 1 at a first pass whose dx is not below the previous pass's
 * (a new run), one more at each pass on a finer mesh (the accurate scheme's
 * next level). */
int gp_progress_stepper(gp_progress_hook *h, int accurate, int first, double t, double t_end, double dx, int nodes);

#ifdef __cplusplus
}
#endif
#endif /* GP_PROGRESS_H */
