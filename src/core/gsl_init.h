/* gsl_init.h - private: the library's one-time set-up of GSL (src/core/gsl_init.c). */
#ifndef GP_GSL_INIT_H
#define GP_GSL_INIT_H

/* Turn GSL's default error handler (which prints and aborts) off, once per
 * process, thread-safely (pthread_once).  Every library function that calls
 * GSL calls this first and then reads GSL's status returns; no other library
 * code touches GSL's process-global handler. */
void gp_gsl_init(void);

#endif
