/* status.c - status names and the per-thread error record. */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "growphase/gp_status.h"

static _Thread_local char gp_err_msg[1024];
static _Thread_local int gp_err_status;

const char *gp_status_name(int status) {
  switch (status) {
#define GP_X_NAME(code, value, name, desc)                                                                             \
  case value:                                                                                                          \
    return name;
    GP_STATUS_LIST(GP_X_NAME)
#undef GP_X_NAME
  default:
    return "unknown-status";
  }
}

const char *gp_status_desc(int status) {
  switch (status) {
#define GP_X_DESC(code, value, name, desc)                                                                             \
  case value:                                                                                                          \
    return desc;
    GP_STATUS_LIST(GP_X_DESC)
#undef GP_X_DESC
  default:
    return "unknown status";
  }
}

int gp_error(int status, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(gp_err_msg, sizeof gp_err_msg, fmt, ap);
  va_end(ap);
  gp_err_status = status;
  return status;
}

const char *gp_last_error(void) { return gp_err_msg; }
int gp_last_status(void) { return gp_err_status; }
void gp_clear_error(void) {
  gp_err_msg[0] = '\0';
  gp_err_status = GP_OK;
}

#ifndef GP_VERSION_STRING
#error "GP_VERSION_STRING must be defined by the build (CMake project version)"
#endif
const char *gp_version(void) { return GP_VERSION_STRING; }

int gp_status_exit_code(int status) {
  switch (status) {
  case GP_OK:
    return 0;
  case GP_EINVAL:
  case GP_EDOM:
  case GP_EPARSE:
    return 2;
  case GP_EIO:
    return 4;
  case GP_EINTR:
    return 130;
  default:
    return 3;
  }
}
