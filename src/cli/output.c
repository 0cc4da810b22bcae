/* output.c - table and JSON writers, atomic files and error printing for the CLI. */
#include <cjson/cJSON.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "core/shortest.h"
#include "growphase/gp_status.h"

int cli_fail(int status) {
  const char *msg = gp_last_error();
  fprintf(stderr, "growphase: error: %s\n", msg && *msg ? msg : gp_status_desc(status));
  return gp_status_exit_code(status);
}

int cli_usage_error(const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  fprintf(stderr, "growphase: error: ");
  vfprintf(stderr, fmt, ap);
  fprintf(stderr, "\n");
  va_end(ap);
  return 2;
}

/* gp_format_double's digits (core/shortest.c), and their length: no strlen per number on the
 * profile's million rows. */
size_t cli_num(char *buf, size_t n, double v) {
  int len = gp_shortest_format(buf, n, v);
  return n == 0 ? 0 : (size_t)len < n ? (size_t)len : n - 1;
}

static void value_text(const gp_out *o, char *buf, size_t n) {
  switch (o->kind) {
  case GP_OUT_NUM:
    cli_num(buf, n, o->num);
    break;
  case GP_OUT_WORD:
    snprintf(buf, n, "%s", o->word);
    break;
  case GP_OUT_BOOL:
    snprintf(buf, n, "%s", o->b ? "true" : "false");
    break;
  case GP_OUT_NULL:
    snprintf(buf, n, "null");
    break;
  case GP_OUT_ARRAY: {
    size_t off = (size_t)snprintf(buf, n, "[");
    for (size_t i = 0; i < o->n && off + 30 < n; i++) {
      char t[32];
      cli_num(t, sizeof t, o->arr[i]);
      off += (size_t)snprintf(buf + off, n - off, "%s%s", i ? ", " : "", t);
    }
    snprintf(buf + off, n - off, "]");
    break;
  }
  }
}

void cli_print_table(FILE *f, const gp_result *r) {
  int w = 8;
  for (int i = 0; i < r->nout; i++) {
    int l = (int)strlen(r->out[i].name);
    if (l > w)
      w = l;
  }
  fprintf(f, "%-*s  %s\n", w, "quantity", r->quantity);
  for (int i = 0; i < r->nout; i++) {
    char buf[8192];
    value_text(&r->out[i], buf, sizeof buf);
    fprintf(f, "%-*s  %s\n", w, r->out[i].name, buf);
  }
  if (r->method[0])
    fprintf(f, "%-*s  %s\n", w, "method", r->method);
  if (r->reason[0]) /* why that method, or (simulate) why the verdict, e.g. why it is undecided */
    fprintf(f, "%-*s  %s\n", w, "reason", r->reason);
  if (r->assumptions[0])
    fprintf(f, "%-*s  %s\n", w, "assumes", r->assumptions);
}

static cJSON *out_json(const gp_out *o) {
  switch (o->kind) {
  case GP_OUT_NUM:
    return cJSON_CreateNumber(o->num);
  case GP_OUT_WORD:
    return cJSON_CreateString(o->word);
  case GP_OUT_BOOL:
    return cJSON_CreateBool(o->b);
  case GP_OUT_NULL:
    return cJSON_CreateNull();
  case GP_OUT_ARRAY:
    return cJSON_CreateDoubleArray(o->arr, (int)o->n);
  }
  return cJSON_CreateNull();
}

void cli_json_add_inputs(cJSON *root, const gp_params *p) {
  cJSON *in = cJSON_AddObjectToObject(root, "inputs");
  if (!p)
    return;
  for (int i = 0; i < GP_NPARAMS; i++) {
    if (!p->used[i] || isnan(p->v[i]))
      continue;
    const gp_param_info *pi = gp_param_info_of(i);
    if (pi->range == GP_R_ENUM)
      cJSON_AddStringToObject(in, pi->name, gp_rho_bc_name((int)p->v[i]));
    else
      cJSON_AddNumberToObject(in, pi->name, p->v[i]);
  }
}

/* cJSON prints a number with 15 digits whenever they read back to within a relative DBL_EPSILON, not
 * exactly (0.026376651081984597 came out as 0.0263766510819846, one ulp off): every number becomes a raw
 * token printed by gp_format_double, which reads back to the same double. */
static int exact_numbers(cJSON *node) {
  for (cJSON *c = node->child; c;) {
    cJSON *next = c->next;
    if (cJSON_IsNumber(c)) {
      char buf[40];
      gp_format_double(buf, sizeof buf, c->valuedouble);
      /* a non-finite number stays what cJSON makes of it, null (a value not there, never "nan") */
      cJSON *raw = isfinite(c->valuedouble) ? cJSON_CreateRaw(buf) : cJSON_CreateNull();
      int ok = raw && (cJSON_IsObject(node) ? cJSON_ReplaceItemInObjectCaseSensitive(node, c->string, raw)
                                            : cJSON_ReplaceItemViaPointer(node, c, raw));
      if (!ok) {
        cJSON_Delete(raw);
        return GP_ENOMEM;
      }
    } else if ((cJSON_IsObject(c) || cJSON_IsArray(c)) && exact_numbers(c)) {
      return GP_ENOMEM;
    }
    c = next;
  }
  return GP_OK;
}

int cli_json_write(FILE *f, cJSON *root, const char *command) {
  if (!root)
    return gp_error(GP_ENOMEM, "JSON output failed (out of memory)");
  cJSON *env = cJSON_CreateObject();
  if (!env) {
    cJSON_Delete(root);
    return gp_error(GP_ENOMEM, "JSON output failed (out of memory)");
  }
  /* The envelope first, then the command's own members in their order. */
  cJSON_AddStringToObject(env, "growphase", gp_version());
  cJSON_AddStringToObject(env, "command", command);
  cJSON_AddStringToObject(env, "status", "ok");
  cJSON_DeleteItemFromObjectCaseSensitive(root, "command");
  while (root->child) {
    cJSON *c = cJSON_DetachItemViaPointer(root, root->child);
    cJSON_AddItemToObject(env, c->string, c); /* the key string is copied */
  }
  cJSON_Delete(root);
  if (exact_numbers(env)) {
    cJSON_Delete(env);
    return gp_error(GP_ENOMEM, "JSON output failed (out of memory)");
  }
  char *s = cJSON_Print(env);
  cJSON_Delete(env);
  if (!s)
    return gp_error(GP_ENOMEM, "JSON output failed (out of memory)");
  int bad = fprintf(f, "%s\n", s) < 0 || fflush(f) != 0;
  free(s);
  return bad ? gp_error(GP_EIO, "cannot write the JSON output: %s", strerror(errno)) : GP_OK;
}

int cli_print_json(FILE *f, const gp_result *r, const gp_params *p, const char *command) {
  cJSON *root = cJSON_CreateObject();
  if (!root)
    return gp_error(GP_ENOMEM, "JSON output failed (out of memory)");
  cJSON_AddStringToObject(root, "quantity", r->quantity);
  cli_json_add_inputs(root, p);
  cJSON *out = cJSON_AddObjectToObject(root, "outputs");
  for (int i = 0; i < r->nout; i++)
    cJSON_AddItemToObject(out, r->out[i].name, out_json(&r->out[i]));
  if (r->method[0])
    cJSON_AddStringToObject(root, "method", r->method);
  if (r->reason[0])
    cJSON_AddStringToObject(root, "reason", r->reason);
  if (r->assumptions[0])
    cJSON_AddStringToObject(root, "assumptions", r->assumptions);
  if (!isnan(r->seconds))
    cJSON_AddNumberToObject(root, "seconds", r->seconds);
  return cli_json_write(f, root, command);
}

int cli_atomic_open(cli_atomic *a, const char *path) {
  memset(a, 0, sizeof *a);
  if (strlen(path) >= sizeof a->path)
    return gp_error(GP_EINVAL, "output path too long");
  snprintf(a->path, sizeof a->path, "%s", path);
  snprintf(a->tmp, sizeof a->tmp, "%s.tmp.%ld", path, (long)getpid());
  a->f = fopen(a->tmp, "w");
  if (!a->f)
    return gp_error(GP_EIO, "cannot write %s: %s", a->tmp, strerror(errno));
  return GP_OK;
}

int cli_atomic_commit(cli_atomic *a) {
  int bad = fflush(a->f) != 0 || ferror(a->f);
  if (!bad)
    bad = fsync(fileno(a->f)) != 0;
  if (fclose(a->f) != 0)
    bad = 1;
  a->f = NULL;
  if (bad || rename(a->tmp, a->path) != 0) {
    int e = errno;
    unlink(a->tmp);
    return gp_error(GP_EIO, "cannot write %s: %s", a->path, strerror(e));
  }
  return GP_OK;
}

void cli_atomic_abort(cli_atomic *a) {
  if (a->f)
    fclose(a->f);
  a->f = NULL;
  if (a->tmp[0])
    unlink(a->tmp);
}

/* Weak: the CLI links OpenBLAS (statically, or through the library); with another BLAS these are NULL. */
extern void openblas_set_num_threads(int) __attribute__((weak));
extern int openblas_get_num_threads(void) __attribute__((weak));
extern int blas_thread_shutdown_(void) __attribute__((weak)); /* OpenBLAS's (pthread build); no-op if no pool */

int cli_blas_threads_set(int n) {
  if (n <= 0 || !openblas_set_num_threads || !openblas_get_num_threads)
    return 0;
  int before = openblas_get_num_threads();
  openblas_set_num_threads(n);
  /* One thread: the pool's workers would get no work, but OpenBLAS 0.3.21's openblas_set_num_threads
   * starts the pool if it is not running (the CLI defers its start, src/cli/main.c), and each idle
   * worker then spins on sched_yield for ~0.1 s before it sleeps: a core taken from sweep's threads
   * (closed-form points with --jobs 2: 0.11 s of a 0.65 s sweep's wall time beyond its busiest thread).
   * Stopped here; OpenBLAS starts the pool again itself if a later call asks for threads. */
  if (n == 1 && blas_thread_shutdown_)
    blas_thread_shutdown_();
  return before;
}
