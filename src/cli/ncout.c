/* ncout.c - netCDF-4 field and table files (CF-1.8), libnetcdf loaded on first use (see ncout.h). */
#define _DEFAULT_SOURCE /* MAP_ANONYMOUS, MAP_NORESERVE, MADV_HUGEPAGE (glibc) under -std=c11 */
#include "ncout.h"

#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <netcdf.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

#include "growphase/gp_status.h"

/* ---- libnetcdf, loaded once ---------------------------------------------- */
static struct {
  int ok;
  char why[256];
  int (*create)(const char *, int, int *);
  int (*def_dim)(int, const char *, size_t, int *);
  int (*def_var)(int, const char *, nc_type, int, const int *, int *);
  int (*def_var_chunking)(int, int, int, const size_t *);
  int (*def_var_fill)(int, int, int, const void *);
  int (*put_att_text)(int, int, const char *, size_t, const char *);
  int (*put_att_double)(int, int, const char *, nc_type, size_t, const double *);
  int (*enddef)(int);
  int (*redef)(int);
  int (*close)(int);
  int (*put_vara_double)(int, int, const size_t *, const size_t *, const double *);
  int (*put_vara_string)(int, int, const size_t *, const size_t *, const char **);
  const char *(*strerror)(int);
} nc;
static pthread_once_t nc_once = PTHREAD_ONCE_INIT;

static void nc_load(void) {
  static const char *const names[] = {"libnetcdf.so.19", "libnetcdf.so"};
  void *h = NULL;
  for (size_t i = 0; !h && i < sizeof names / sizeof names[0]; i++)
    h = dlopen(names[i], RTLD_NOW | RTLD_LOCAL);
  if (!h) {
    snprintf(nc.why, sizeof nc.why, "netCDF output needs libnetcdf (Debian: libnetcdf19): %s", dlerror());
    return;
  }
#define LOAD(field, sym)                                                                                               \
  do {                                                                                                                 \
    *(void **)(&nc.field) = dlsym(h, sym);                                                                             \
    if (!nc.field) {                                                                                                   \
      snprintf(nc.why, sizeof nc.why, "libnetcdf has no %s", sym);                                                     \
      return;                                                                                                          \
    }                                                                                                                  \
  } while (0)
  LOAD(create, "nc_create");
  LOAD(def_dim, "nc_def_dim");
  LOAD(def_var, "nc_def_var");
  LOAD(def_var_chunking, "nc_def_var_chunking");
  LOAD(def_var_fill, "nc_def_var_fill");
  LOAD(put_att_text, "nc_put_att_text");
  LOAD(put_att_double, "nc_put_att_double");
  LOAD(enddef, "nc_enddef");
  LOAD(redef, "nc_redef");
  LOAD(close, "nc_close");
  LOAD(put_vara_double, "nc_put_vara_double");
  LOAD(put_vara_string, "nc_put_vara_string");
  LOAD(strerror, "nc_strerror");
#undef LOAD
  nc.ok = 1;
}

static int nc_ready(void) {
  pthread_once(&nc_once, nc_load);
  return nc.ok ? GP_OK : gp_error(GP_EIO, "%s", nc.why);
}

/* Record the first netCDF error with the file name; return GP_EIO. */
static int nc_fail(const char *path, const char *what, int e) {
  (void)what; /* the call that failed, for a debugger; the message names the file and netCDF's reason */
  return gp_error(GP_EIO, "cannot write %s (netCDF: %s)", path, nc.strerror(e));
}
#define NC_TRY(path, call)                                                                                             \
  do {                                                                                                                 \
    int nc_e_ = (call);                                                                                                \
    if (nc_e_ != NC_NOERR)                                                                                             \
      return nc_fail(path, #call, nc_e_);                                                                              \
  } while (0)

int cli_nc_path(const char *path) {
  size_t n = path ? strlen(path) : 0;
  return n > 3 && strcmp(path + n - 3, ".nc") == 0;
}

static int put_text(int id, int var, const char *name, const char *v) {
  return nc.put_att_text(id, var, name, strlen(v), v);
}

/* Global attributes: conventions, version, every used parameter, the method. */
static int put_meta(int id, const char *path, const cli_nc_meta *m, const char *title) {
  NC_TRY(path, put_text(id, NC_GLOBAL, "Conventions", "CF-1.8"));
  NC_TRY(path, put_text(id, NC_GLOBAL, "title", title));
  NC_TRY(path, put_text(id, NC_GLOBAL, "source", "growphase"));
  NC_TRY(path, put_text(id, NC_GLOBAL, "growphase_version", gp_version()));
  if (m->scene)
    NC_TRY(path, put_text(id, NC_GLOBAL, "scene", m->scene));
  if (m->scheme)
    NC_TRY(path, put_text(id, NC_GLOBAL, "scheme", m->scheme));
  if (m->integrator)
    NC_TRY(path, put_text(id, NC_GLOBAL, "integrator", m->integrator));
  const double num[3] = {m->tol, m->dt, m->dx};
  const char *const numname[3] = {"tolerance", "dt", "dx"};
  for (int k = 0; k < 3; k++)
    if (isfinite(num[k]))
      NC_TRY(path, nc.put_att_double(id, NC_GLOBAL, numname[k], NC_DOUBLE, 1, &num[k]));
  if (m->params) {
    for (int i = 0; i < GP_NPARAMS; i++) {
      if (!m->params->used[i] || isnan(m->params->v[i]))
        continue;
      const gp_param_info *pi = gp_param_info_of(i);
      char name[64];
      snprintf(name, sizeof name, "param_%s", pi->name);
      if (pi->range == GP_R_ENUM)
        NC_TRY(path, put_text(id, NC_GLOBAL, name, gp_rho_bc_name((int)m->params->v[i])));
      else
        NC_TRY(path, nc.put_att_double(id, NC_GLOBAL, name, NC_DOUBLE, 1, &m->params->v[i]));
    }
  }
  return GP_OK;
}

static int finish_file(const char *tmp, const char *path) {
  int fd = open(tmp, O_RDONLY);
  int bad = fd < 0 || fsync(fd) != 0;
  if (fd >= 0)
    close(fd);
  if (bad || rename(tmp, path) != 0) {
    int e = errno;
    unlink(tmp);
    return gp_error(GP_EIO, "cannot write %s: %s", path, strerror(e));
  }
  return GP_OK;
}

/* ---- field snapshots ------------------------------------------------------ */
enum { FV_X, FV_U, FV_V, FV_RHO, FV_LAMBDA, FV_N };
static const char *const fv_name[FV_N] = {"x", "u", "v", "rho", "lambda"};
static const char *const fv_long[FV_N] = {"current position", "displacement x - X", "velocity dx/dt at fixed X",
                                          "cell density", "stretch dx/dX"};
static const char *const fv_units[FV_N] = {"ell", "ell", "ell/tau", "rho0", "1"};

/* The writer thread.  libnetcdf and HDF5 are loaded, the file created and every block of records
 * written on a thread of its own, so that the simulation goes on meanwhile: the main thread only
 * copies each snapshot onto the material grid into one of two buffers and hands a full one over
 * (double buffering; it waits only if the writer is still busy with the other).  Every netCDF call is
 * made by the writer, one job at a time, so HDF5 (not thread-safe in Debian's serial build) is never
 * entered by two threads.  Measured (README, "Field and sweep output"): the fixed cost of loading the
 * libraries and creating the file (0.05-0.15 s under load) and the HDF5 writes now overlap the run. */
typedef enum nc_job { JOB_NONE = 0, JOB_OPEN, JOB_FLUSH, JOB_RESTART, JOB_CLOSE, JOB_WHOLE, JOB_QUIT } nc_job;

/* Snapshots are kept in memory up to this many bytes and written at the end in one pass: a fixed time
 * dimension, contiguous variables, one write per variable and block (HDF5's chunk cache, with its
 * buffer allocation and clearing per chunk, was 40% of the writing cost).  Beyond it they are streamed:
 * time unlimited, chunked, one block written while the next is filled. */
#define FIELDS_MEMORY_MAX ((size_t)128 << 20)

typedef struct fields_block {
  double *v, *t; /* FV_N x B x nX and 3 x B, as buf and tbuf */
  int n;
} fields_block;

struct cli_nc_fields {
  char path[4096], tmp[4200];
  cli_nc_meta meta;
  double L_err_max;
  int id, open, defined;
  int dim_t, dim_X, var_X, var_t, var_L, var_dLdt, var[FV_N];
  int has_rho;
  size_t nrec;          /* records in the file (the writer's) */
  int nX;               /* the material grid: from the first snapshot */
  double *X;            /* nX */
  int B, nbuf;          /* records buffered per write (one HDF5 write per variable per B records), buffered now */
  double *buf;          /* FV_N x B x nX, by variable, then record: filled by the main thread */
  double *tbuf;         /* 3 x B: t, L, dLdt */
  double *wbuf, *wtbuf; /* the other pair: being written by the writer thread */
  int wn;               /* records in wbuf */
  fields_block *blk;    /* full blocks kept in memory (not streaming) */
  int nblk, blk_cap;
  size_t bytes; /* their size */
  int streaming;
  double *arena;     /* FIELDS_MEMORY_MAX bytes reserved (touched as used), in transparent huge pages where the
                    system allows: the blocks kept in memory are carved from it (page faults on 4 kB pages
                    were a third of the cost of taking the snapshots) */
  size_t arena_used; /* doubles */
  double *Xs;        /* the snapshot's material coordinates (cap) */
  double *work;      /* cap */
  int cap;
  /* the writer thread and its one pending job */
  pthread_t th;
  int th_on;
  pthread_mutex_t mu;
  pthread_cond_t cv;
  nc_job job;
  int err; /* the first failure of a job (a gp_status), with its message */
  char errmsg[1024];
};

static int fields_create(cli_nc_fields *w) {
  const char *p = w->path;
  NC_TRY(p, nc.create(w->tmp, NC_CLOBBER | NC_NETCDF4, &w->id));
  w->open = 1;
  w->defined = 0;
  w->nrec = 0;
  return GP_OK;
}

static int put_attrs(cli_nc_fields *w);

/* Define the file's variables once the grid is known: time unlimited (streaming: the first block), or
 * nrec_fixed records (written whole at the end). */
static int fields_define(cli_nc_fields *w, size_t nrec_fixed) {
  const char *p = w->path;
  int id = w->id;
  NC_TRY(p, nc.def_dim(id, "time", nrec_fixed ? nrec_fixed : NC_UNLIMITED, &w->dim_t));
  NC_TRY(p, nc.def_dim(id, "X", (size_t)w->nX, &w->dim_X));
  NC_TRY(p, nc.def_var(id, "time", NC_DOUBLE, 1, &w->dim_t, &w->var_t));
  NC_TRY(p, put_text(id, w->var_t, "standard_name", "time"));
  NC_TRY(p, put_text(id, w->var_t, "units", "tau"));
  NC_TRY(p, put_text(id, w->var_t, "axis", "T"));
  NC_TRY(p, nc.def_var(id, "X", NC_DOUBLE, 1, &w->dim_X, &w->var_X));
  NC_TRY(p, put_text(id, w->var_X, "long_name", "material coordinate (initial position)"));
  NC_TRY(p, put_text(id, w->var_X, "units", "ell"));
  NC_TRY(p, put_text(id, w->var_X, "axis", "X"));
  int dims[2] = {w->dim_t, w->dim_X};
  size_t chunk[2] = {(size_t)w->B, (size_t)w->nX};
  for (int k = 0; k < FV_N; k++) {
    if (k == FV_RHO && !w->has_rho)
      continue;
    NC_TRY(p, nc.def_var(id, fv_name[k], NC_DOUBLE, 2, dims, &w->var[k]));
    if (nrec_fixed) { /* written whole at the end: contiguous, and no fill values written first */
      NC_TRY(p, nc.def_var_chunking(id, w->var[k], NC_CONTIGUOUS, NULL));
      NC_TRY(p, nc.def_var_fill(id, w->var[k], 1, NULL));
    } else {
      NC_TRY(p, nc.def_var_chunking(id, w->var[k], NC_CHUNKED, chunk));
    }
    NC_TRY(p, put_text(id, w->var[k], "long_name", fv_long[k]));
    NC_TRY(p, put_text(id, w->var[k], "units", fv_units[k]));
  }
  NC_TRY(p, nc.def_var(id, "L", NC_DOUBLE, 1, &w->dim_t, &w->var_L));
  NC_TRY(p, put_text(id, w->var_L, "long_name", "tissue length x_r - x_l"));
  NC_TRY(p, put_text(id, w->var_L, "units", "ell"));
  NC_TRY(p, nc.def_var(id, "dLdt", NC_DOUBLE, 1, &w->dim_t, &w->var_dLdt));
  NC_TRY(p, put_text(id, w->var_dLdt, "long_name", "rate of change of the length v_r - v_l"));
  NC_TRY(p, put_text(id, w->var_dLdt, "units", "ell/tau"));
  if (nrec_fixed) { /* the attributes now: no redef at the end */
    int st = put_attrs(w);
    if (st)
      return st;
  }
  NC_TRY(p, nc.enddef(id));
  size_t start = 0, count = (size_t)w->nX;
  NC_TRY(p, nc.put_vara_double(id, w->var_X, &start, &count, w->X));
  w->defined = 1;
  return GP_OK;
}

/* Write one block of n records at record nrec: one HDF5 write per variable. */
static int write_block(cli_nc_fields *w, const double *v, const double *tv, int n) {
  const char *p = w->path;
  size_t start[2] = {w->nrec, 0}, count[2] = {(size_t)n, (size_t)w->nX};
  for (int k = 0; k < FV_N; k++) {
    if (k == FV_RHO && !w->has_rho)
      continue;
    NC_TRY(p, nc.put_vara_double(w->id, w->var[k], start, count, v + (size_t)k * (size_t)w->B * (size_t)w->nX));
  }
  NC_TRY(p, nc.put_vara_double(w->id, w->var_t, start, count, tv));
  NC_TRY(p, nc.put_vara_double(w->id, w->var_L, start, count, tv + w->B));
  NC_TRY(p, nc.put_vara_double(w->id, w->var_dLdt, start, count, tv + 2 * w->B));
  w->nrec += (size_t)n;
  return GP_OK;
}

/* Streaming: write the handed-over block (wbuf, wn records). */
static int flush(cli_nc_fields *w) {
  if (!w->defined) {
    int st = fields_define(w, 0);
    if (st)
      return st;
  }
  int st = write_block(w, w->wbuf, w->wtbuf, w->wn);
  w->wn = 0;
  return st;
}

/* The global attributes and the error estimate (in define mode). */
static int put_attrs(cli_nc_fields *w) {
  const char *p = w->path;
  int st = put_meta(w->id, p, &w->meta, "growphase simulate: field snapshots on the material coordinate"), e;
  if (!st && isfinite(w->L_err_max) &&
      (e = nc.put_att_double(w->id, NC_GLOBAL, "L_error_estimate", NC_DOUBLE, 1, &w->L_err_max)) != NC_NOERR)
    st = nc_fail(p, "the error estimate", e);
  if (!st && !isfinite(w->L_err_max) &&
      (e = put_text(w->id, NC_GLOBAL, "L_error_estimate",
                    "none: the paper scheme gives no estimate (first order in dt, second in dx)")) != NC_NOERR)
    st = nc_fail(p, "the error estimate", e);
  return st;
}

/* Streaming: the attributes, and close. */
static int fields_close(cli_nc_fields *w) {
  const char *p = w->path;
  int st = GP_OK, e = NC_NOERR;
  if (w->nrec == 0)
    st = gp_error(GP_EIO, "cannot write %s: no snapshot was recorded", p);
  if (!st && (e = nc.redef(w->id)) != NC_NOERR)
    st = nc_fail(p, "nc_redef", e);
  if (!st)
    st = put_attrs(w);
  if (!st && (e = nc.enddef(w->id)) != NC_NOERR)
    st = nc_fail(p, "nc_enddef", e);
  e = nc.close(w->id);
  w->open = 0;
  if (!st && e != NC_NOERR)
    st = nc_fail(p, "nc_close", e);
  return st;
}

/* Not streaming: the whole file from the blocks in memory and the partial one (buf, nbuf), and close. */
static int fields_whole(cli_nc_fields *w) {
  size_t total = (size_t)w->nbuf;
  for (int b = 0; b < w->nblk; b++)
    total += (size_t)w->blk[b].n;
  if (total == 0)
    return gp_error(GP_EIO, "cannot write %s: no snapshot was recorded", w->path);
  int st = fields_define(w, total);
  for (int b = 0; b < w->nblk && !st; b++)
    st = write_block(w, w->blk[b].v, w->blk[b].t, w->blk[b].n);
  if (!st && w->nbuf > 0)
    st = write_block(w, w->buf, w->tbuf, w->nbuf);
  int e = nc.close(w->id);
  w->open = 0;
  if (!st && e != NC_NOERR)
    st = nc_fail(w->path, "nc_close", e);
  return st;
}

/* Run one job (on the writer thread, or inline without one); failures are kept in w->err. */
static void do_job(cli_nc_fields *w, nc_job job) {
  int st = GP_OK;
  if (w->err && job != JOB_QUIT)
    return; /* after a failure nothing more is written; the owner sees w->err */
  switch (job) {
  case JOB_OPEN:
    st = nc_ready();
    if (!st)
      st = fields_create(w);
    break;
  case JOB_FLUSH:
    st = flush(w);
    break;
  case JOB_RESTART:
    if (w->open)
      nc.close(w->id);
    w->open = 0;
    st = fields_create(w);
    break;
  case JOB_CLOSE:
    st = fields_close(w);
    break;
  case JOB_WHOLE:
    st = fields_whole(w);
    break;
  case JOB_QUIT:
    if (w->open)
      nc.close(w->id);
    w->open = 0;
    break;
  case JOB_NONE:
    break;
  }
  if (st && !w->err) {
    pthread_mutex_lock(&w->mu);
    w->err = st;
    snprintf(w->errmsg, sizeof w->errmsg, "%s", gp_last_error());
    pthread_mutex_unlock(&w->mu);
  }
}

static void *writer(void *arg) {
  cli_nc_fields *w = arg;
  pthread_mutex_lock(&w->mu);
  for (;;) {
    while (w->job == JOB_NONE)
      pthread_cond_wait(&w->cv, &w->mu);
    nc_job job = w->job;
    pthread_mutex_unlock(&w->mu);
    do_job(w, job);
    pthread_mutex_lock(&w->mu);
    w->job = JOB_NONE;
    pthread_cond_broadcast(&w->cv);
    if (job == JOB_QUIT)
      break;
  }
  pthread_mutex_unlock(&w->mu);
  return NULL;
}

/* Wait until the writer is idle; its first failure, re-recorded on this thread. */
static int idle(cli_nc_fields *w) {
  if (w->th_on) {
    pthread_mutex_lock(&w->mu);
    while (w->job != JOB_NONE)
      pthread_cond_wait(&w->cv, &w->mu);
    pthread_mutex_unlock(&w->mu);
  }
  return w->err ? gp_error(w->err, "%s", w->errmsg) : GP_OK;
}

/* Hand a job to the writer once it is idle (inline without a thread); wait for it if asked. */
static int post(cli_nc_fields *w, nc_job job, int wait) {
  int st = idle(w);
  if (st && job != JOB_QUIT)
    return st;
  if (!w->th_on) {
    do_job(w, job);
    return idle(w);
  }
  pthread_mutex_lock(&w->mu);
  w->job = job;
  pthread_cond_broadcast(&w->cv);
  pthread_mutex_unlock(&w->mu);
  return wait ? idle(w) : GP_OK;
}

/* n doubles from the arena, else from malloc (NULL if neither). */
static double *blk_alloc(cli_nc_fields *w, size_t n) {
  if (w->arena && (w->arena_used + n) * sizeof(double) <= FIELDS_MEMORY_MAX) {
    double *p = w->arena + w->arena_used;
    w->arena_used += n;
    return p;
  }
  return malloc(n * sizeof(double));
}

static void blk_free(cli_nc_fields *w, double *p) {
  if (!(w->arena && p >= w->arena && p < w->arena + FIELDS_MEMORY_MAX / sizeof(double)))
    free(p);
}

static void free_blocks(cli_nc_fields *w) {
  for (int b = 0; b < w->nblk; b++) {
    blk_free(w, w->blk[b].v);
    blk_free(w, w->blk[b].t);
  }
  w->nblk = 0;
  w->bytes = 0;
}

/* Drop every buffer (a new mesh level, or the end). */
static void free_buffers(cli_nc_fields *w) {
  free_blocks(w);
  blk_free(w, w->buf);
  blk_free(w, w->tbuf);
  blk_free(w, w->wbuf);
  blk_free(w, w->wtbuf);
  w->buf = w->tbuf = w->wbuf = w->wtbuf = NULL;
  w->nbuf = w->wn = 0;
  w->arena_used = 0;
}

static void fields_free(cli_nc_fields *w) {
  if (w->th_on) {
    (void)post(w, JOB_QUIT, 1);
    pthread_join(w->th, NULL);
    w->th_on = 0;
  } else if (w->open) {
    do_job(w, JOB_QUIT);
  }
  pthread_mutex_destroy(&w->mu);
  pthread_cond_destroy(&w->cv);
  free(w->X);
  free_buffers(w);
  free(w->blk);
  if (w->arena)
    munmap(w->arena, FIELDS_MEMORY_MAX);
  free(w->Xs);
  free(w->work);
  free(w);
}

int cli_nc_fields_open(cli_nc_fields **out, const char *path, const cli_nc_meta *meta) {
  *out = NULL;
  cli_nc_fields *w = calloc(1, sizeof *w);
  if (!w)
    return gp_error(GP_ENOMEM, "out of memory for the netCDF writer");
  if (strlen(path) >= sizeof w->path) {
    free(w);
    return gp_error(GP_EINVAL, "output path too long");
  }
  snprintf(w->path, sizeof w->path, "%s", path);
  snprintf(w->tmp, sizeof w->tmp, "%s.tmp.%ld", path, (long)getpid());
  w->meta = *meta;
  w->L_err_max = NAN;
  /* the temporary file now, so that an unwritable place is refused before the run (nc_create,
   * on the writer thread, replaces it) */
  int fd = open(w->tmp, O_WRONLY | O_CREAT | O_TRUNC, 0666);
  if (fd < 0) {
    int e = errno;
    free(w);
    return gp_error(GP_EIO, "cannot write %s: %s", path, strerror(e));
  }
  close(fd);
  void *a = mmap(NULL, FIELDS_MEMORY_MAX, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (a != MAP_FAILED) {
    w->arena = a;
#ifdef MADV_HUGEPAGE
    (void)madvise(a, FIELDS_MEMORY_MAX, MADV_HUGEPAGE); /* a hint: without it, 4 kB pages */
#endif
  }
  pthread_mutex_init(&w->mu, NULL);
  pthread_cond_init(&w->cv, NULL);
  w->th_on = pthread_create(&w->th, NULL, writer, w) == 0; /* without a thread: the same jobs inline */
  int st = post(w, JOB_OPEN, 0);
  if (st) {
    unlink(w->tmp);
    fields_free(w);
    return st;
  }
  *out = w;
  return GP_OK;
}

int cli_nc_fields_restart(cli_nc_fields *w) {
  int st = idle(w);
  if (st)
    return st;
  free(w->X);
  w->X = NULL;
  free_buffers(w);
  w->nX = 0;
  w->streaming = 0;
  return post(w, JOB_RESTART, 0);
}

static int grow(cli_nc_fields *w, int n) {
  if (n <= w->cap)
    return GP_OK;
  int cap = 2 * n;
  double *a = realloc(w->Xs, (size_t)cap * sizeof *a);
  if (!a)
    return gp_error(GP_ENOMEM, "out of memory for the netCDF writer");
  w->Xs = a;
  double *b = realloc(w->work, (size_t)cap * sizeof *b);
  if (!b)
    return gp_error(GP_ENOMEM, "out of memory for the netCDF writer");
  w->work = b;
  w->cap = cap;
  return GP_OK;
}

/* Linear interpolation of nodal values f (on the sorted material nodes Xs[0..n-1]) at X. */
static double interp(const double *Xs, const double *f, int n, double X, int *hint) {
  int j = *hint;
  while (j < n - 2 && Xs[j + 1] < X)
    j++;
  while (j > 0 && Xs[j] > X)
    j--;
  *hint = j;
  double h = Xs[j + 1] - Xs[j];
  double s = h > 0 ? (X - Xs[j]) / h : 0.0;
  if (s < 0)
    s = 0;
  if (s > 1)
    s = 1;
  return f[j] + s * (f[j + 1] - f[j]);
}

/* Where variable k of the next buffered record goes. */
static double *slot(cli_nc_fields *w, int k) {
  return w->buf + ((size_t)k * (size_t)w->B + (size_t)w->nbuf) * (size_t)w->nX;
}

static int hand_over(cli_nc_fields *w);

/* A full buffer: kept in memory, or (beyond FIELDS_MEMORY_MAX, from then on) streamed. */
static int block_full(cli_nc_fields *w) {
  if (w->streaming)
    return hand_over(w);
  if (w->nblk == 0) { /* the first block: the file must be open by now (else say why, before the whole run) */
    int st = idle(w);
    if (st)
      return st;
  }
  size_t nv = (size_t)FV_N * (size_t)w->B * (size_t)w->nX, nt = 3 * (size_t)w->B;
  if (w->bytes + (nv + nt) * sizeof(double) <= FIELDS_MEMORY_MAX) {
    if (w->nblk == w->blk_cap) {
      int cap = w->blk_cap ? 2 * w->blk_cap : 16;
      fields_block *nb = realloc(w->blk, (size_t)cap * sizeof *nb);
      if (!nb)
        return gp_error(GP_ENOMEM, "out of memory for the netCDF writer");
      w->blk = nb;
      w->blk_cap = cap;
    }
    double *v = blk_alloc(w, nv), *t = blk_alloc(w, nt);
    if (!v || !t) {
      blk_free(w, v);
      blk_free(w, t);
      return gp_error(GP_ENOMEM, "out of memory for the netCDF writer");
    }
    w->blk[w->nblk++] = (fields_block){w->buf, w->tbuf, w->nbuf};
    w->bytes += (nv + nt) * sizeof(double);
    w->buf = v;
    w->tbuf = t;
    w->nbuf = 0;
    return GP_OK;
  }
  /* too much for memory: stream from now on, the blocks kept so far first, in order */
  w->streaming = 1;
  int st = GP_OK;
  for (int b = 0; b < w->nblk && !st; b++) {
    st = idle(w);
    if (st)
      break;
    blk_free(w, w->wbuf); /* written (or the spare) */
    blk_free(w, w->wtbuf);
    w->wbuf = w->blk[b].v;
    w->wtbuf = w->blk[b].t;
    w->wn = w->blk[b].n;
    w->blk[b].v = w->blk[b].t = NULL;
    st = post(w, JOB_FLUSH, 0);
  }
  free_blocks(w);
  return st ? st : hand_over(w);
}

/* Hand the filled buffer to the writer (once it is done with the other) and fill the other. */
static int hand_over(cli_nc_fields *w) {
  int st = idle(w);
  if (st)
    return st;
  double *b = w->wbuf, *tb = w->wtbuf;
  w->wbuf = w->buf;
  w->wtbuf = w->tbuf;
  w->wn = w->nbuf;
  w->buf = b;
  w->tbuf = tb;
  w->nbuf = 0;
  return post(w, JOB_FLUSH, 0);
}

int cli_nc_fields_append(cli_nc_fields *w, double t, int n, const double *x, const double *u, const double *v,
                         const double *rho) {
  if (n < 2)
    return gp_error(GP_EINVAL, "a snapshot needs 2 nodes at least");
  int st = grow(w, n);
  if (st)
    return st;
  for (int i = 0; i < n; i++)
    w->Xs[i] = x[i] - u[i];
  if (w->nX == 0) { /* the first snapshot fixes the material grid */
    w->nX = n;
    w->has_rho = rho != NULL;
    w->B = 32768 / n; /* about 256 kB per variable and write */
    w->B = w->B < 1 ? 1 : w->B > 256 ? 256 : w->B;
    w->nbuf = 0;
    size_t nb = (size_t)FV_N * (size_t)w->B * (size_t)n;
    w->X = malloc((size_t)n * sizeof *w->X);
    w->buf = blk_alloc(w, nb);
    w->tbuf = blk_alloc(w, 3 * (size_t)w->B);
    w->wbuf = malloc(nb * sizeof *w->wbuf); /* streaming only: untouched otherwise */
    w->wtbuf = malloc(3 * (size_t)w->B * sizeof *w->wtbuf);
    if (!w->X || !w->buf || !w->tbuf || !w->wbuf || !w->wtbuf)
      return gp_error(GP_ENOMEM, "out of memory for the netCDF writer");
    memcpy(w->X, w->Xs, (size_t)n * sizeof *w->X);
  }
  const double *src[4] = {x, u, v, rho};
  for (int k = 0; k < 4; k++) {
    if (!src[k])
      continue;
    double *dst = slot(w, k);
    if (n == w->nX && memcmp(w->Xs, w->X, (size_t)n * sizeof *w->X) == 0) {
      memcpy(dst, src[k], (size_t)n * sizeof *dst);
    } else {
      int hint = 0;
      for (int i = 0; i < w->nX; i++)
        dst[i] = interp(w->Xs, src[k], n, w->X[i], &hint);
    }
  }
  /* lambda = dx/dX: per element on the snapshot's mesh; at a grid point the
   * mean of the two elements beside the node it falls on, else its element's. */
  double *lam = slot(w, FV_LAMBDA);
  for (int e = 0; e < n - 1; e++) {
    double h = w->Xs[e + 1] - w->Xs[e];
    w->work[e] = h > 0 ? (x[e + 1] - x[e]) / h : NAN;
  }
  int hint = 0;
  for (int i = 0; i < w->nX; i++) {
    double X = w->X[i];
    (void)interp(w->Xs, x, n, X, &hint);
    int e = hint;
    double tolX = 1e-12 * (fabs(X) + 1);
    if (fabs(X - w->Xs[e]) <= tolX)
      lam[i] = e > 0 ? 0.5 * (w->work[e - 1] + w->work[e]) : w->work[e];
    else if (fabs(X - w->Xs[e + 1]) <= tolX)
      lam[i] = e + 1 < n - 1 ? 0.5 * (w->work[e] + w->work[e + 1]) : w->work[e];
    else
      lam[i] = w->work[e];
  }
  w->tbuf[w->nbuf] = t;
  w->tbuf[w->B + w->nbuf] = x[n - 1] - x[0];
  w->tbuf[2 * w->B + w->nbuf] = v[n - 1] - v[0];
  w->nbuf++;
  return w->nbuf == w->B ? block_full(w) : GP_OK;
}

int cli_nc_fields_commit(cli_nc_fields *w, const cli_nc_meta *meta, double L_err_max) {
  int st = GP_OK;
  if (w->streaming && w->nbuf > 0)
    st = hand_over(w);
  if (!st)
    st = idle(w); /* the writer is done: its fields may be set */
  if (!st) {
    if (meta)
      w->meta = *meta;
    w->L_err_max = L_err_max;
    st = post(w, w->streaming ? JOB_CLOSE : JOB_WHOLE, 1);
  }
  if (!st)
    st = finish_file(w->tmp, w->path);
  else
    unlink(w->tmp);
  fields_free(w);
  return st;
}

void cli_nc_fields_abort(cli_nc_fields *w) {
  if (!w)
    return;
  char tmp[sizeof w->tmp];
  snprintf(tmp, sizeof tmp, "%s", w->tmp);
  fields_free(w); /* closes the file on the writer thread first */
  unlink(tmp);
}

/* ---- tables ----------------------------------------------------------------- */
static int table_body(int id, const char *path, const cli_nc_column *cols, int ncols, size_t nrows,
                      const cli_nc_meta *meta, const char *title) {
  int dim;
  NC_TRY(path, nc.def_dim(id, "point", nrows, &dim));
  int *var = calloc((size_t)ncols, sizeof *var);
  if (!var)
    return gp_error(GP_ENOMEM, "out of memory for the netCDF writer");
  int st = GP_OK;
  const double fill = NAN;
  for (int c = 0; c < ncols && !st; c++) {
    int e = nc.def_var(id, cols[c].name, cols[c].is_text ? NC_STRING : NC_DOUBLE, 1, &dim, &var[c]);
    if (e == NC_NOERR && !cols[c].is_text)
      e = nc.def_var_fill(id, var[c], 0, &fill);
    if (e != NC_NOERR)
      st = nc_fail(path, cols[c].name, e);
  }
  if (!st)
    st = put_meta(id, path, meta, title);
  int e;
  if (!st && (e = nc.enddef(id)) != NC_NOERR)
    st = nc_fail(path, "nc_enddef", e);
  size_t start = 0, count = nrows;
  for (int c = 0; c < ncols && !st && nrows > 0; c++) {
    e = cols[c].is_text ? nc.put_vara_string(id, var[c], &start, &count, (const char **)cols[c].text)
                        : nc.put_vara_double(id, var[c], &start, &count, cols[c].num);
    if (e != NC_NOERR)
      st = nc_fail(path, cols[c].name, e);
  }
  free(var);
  return st;
}

int cli_nc_write_table(const char *path, const cli_nc_column *cols, int ncols, size_t nrows, const cli_nc_meta *meta,
                       const char *title) {
  int st = nc_ready();
  if (st)
    return st;
  char tmp[4200];
  snprintf(tmp, sizeof tmp, "%s.tmp.%ld", path, (long)getpid());
  int id;
  NC_TRY(path, nc.create(tmp, NC_CLOBBER | NC_NETCDF4, &id));
  st = table_body(id, path, cols, ncols, nrows, meta, title);
  int e = nc.close(id);
  if (!st && e != NC_NOERR)
    st = nc_fail(path, "nc_close", e);
  if (st) {
    unlink(tmp);
    return st;
  }
  return finish_file(tmp, path);
}
