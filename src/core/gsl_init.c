/*
 * gsl_init.c - GSL's error handler, set once for the whole process.
 *
 * GSL's default error handler prints a message and calls abort(); the library
 * never exits, so it reads GSL's status returns instead and needs the handler
 * off.  The handler is one process-global pointer: saving and restoring it
 * around each call (as mixed.c, exact.c and track.c did) races when two
 * threads do it at once (sweep --jobs), and one thread's restore can put the
 * aborting handler back under another thread's GSL call.  So it is switched
 * off once, on first use, under pthread_once, and never touched again
 * (gp_status.h documents this for applications that use GSL themselves).
 */
#include "core/gsl_init.h"

#include <gsl/gsl_errno.h>
#include <pthread.h>

static pthread_once_t gp_gsl_once = PTHREAD_ONCE_INIT;

static void gsl_init_once(void) { gsl_set_error_handler_off(); }

void gp_gsl_init(void) { pthread_once(&gp_gsl_once, gsl_init_once); }
