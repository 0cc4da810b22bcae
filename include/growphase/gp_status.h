/*
 * gp_status.h - status codes and the error record of the growphase library.
 *
 * Every library function that can fail returns one of these codes; it never
 * exits and never prints.  On failure it also records a one-line message
 * (naming the parameter and the allowed range, or the numerical fault and
 * what to change) that gp_last_error() returns.  The record is per thread.
 *
 * GSL: the library turns GSL's default error handler (which prints and calls
 * abort()) off once, on the first call of a library function that uses GSL,
 * with gsl_set_error_handler_off() under pthread_once, and never touches it
 * again: it reads GSL's status returns instead, and the handler is one
 * process-global pointer, so saving and restoring it per call would race
 * between threads (sweep --jobs).  An application that uses GSL itself and
 * wants a handler of its own should install it after its first library call.
 */
#ifndef GP_STATUS_H
#define GP_STATUS_H

#ifdef __cplusplus
extern "C" {
#endif

/* X(code, value, name, description) -- one list, so codes and names never drift. */
#define GP_STATUS_LIST(X)                                                                                              \
  X(GP_OK, 0, "ok", "success")                                                                                         \
  X(GP_EINVAL, 1, "invalid-input", "a parameter is missing, unknown or out of range")                                  \
  X(GP_EDOM, 2, "outside-domain", "the request is outside the model's domain")                                         \
  X(GP_EPARSE, 3, "parse-error", "malformed input text")                                                               \
  X(GP_ENOMEM, 4, "no-memory", "memory could not be allocated or would exceed the limit")                              \
  X(GP_ELAPACK, 5, "lapack-failed", "a LAPACK routine returned info != 0")                                             \
  X(GP_EARPACK, 6, "arpack-failed", "ARPACK did not converge or reported an error")                                    \
  X(GP_ENOCONV, 7, "not-converged", "an iterative method did not converge")                                            \
  X(GP_EUNSTABLE, 8, "unstable", "a time-stepper became unstable")                                                     \
  X(GP_EOVERFLOW, 9, "overflow", "a result is not representable as a finite double")                                   \
  X(GP_EIO, 10, "io-error", "a file could not be read or written")                                                     \
  X(GP_EINTR, 11, "interrupted", "interrupted by a signal")

typedef enum gp_status {
#define GP_X_ENUM(code, value, name, desc) code = value,
  GP_STATUS_LIST(GP_X_ENUM)
#undef GP_X_ENUM
      GP_STATUS_COUNT
} gp_status;

/* Short machine-readable name of a status code ("invalid-input"). */
const char *gp_status_name(int status);
/* One-sentence description of a status code. */
const char *gp_status_desc(int status);

/* Record an error for this thread (printf-style) and return `status`. */
int gp_error(int status, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
/* Message of the last error recorded on this thread ("" if none). */
const char *gp_last_error(void);
/* Status of the last error recorded on this thread. */
int gp_last_status(void);
/* Forget the last error. */
void gp_clear_error(void);

/* Combine two statuses by precedence (the idea of GSL's GSL_ERROR_SELECT_2):
 * the first error wins, GP_OK only if both are GP_OK.  Never OR statuses:
 * two codes OR-ed give a value that is no status. */
static inline int gp_status_select(int first, int second) { return first != GP_OK ? first : second; }
/* Evaluate `call` only while `st` is GP_OK; keep the first error. */
#define GP_TRY(st, call)                                                                                               \
  do {                                                                                                                 \
    if ((st) == GP_OK)                                                                                                 \
      (st) = (call);                                                                                                   \
  } while (0)

/* The library's version, "MAJOR.MINOR.PATCH" (the CMake project version). */
const char *gp_version(void);

/* Exit status the CLI uses for a library status: 0 ok, 2 bad input or
 * outside the domain, 3 numerical failure, 4 I/O, 130 interrupted. */
int gp_status_exit_code(int status);

#ifdef __cplusplus
}
#endif
#endif /* GP_STATUS_H */
