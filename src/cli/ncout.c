/* ncout.c - netCDF-4 field and table files (CF-1.8), libnetcdf loaded on first use (see ncout.h). */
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

struct cli_nc_fields {
  char path[4096], tmp[4200];
  cli_nc_meta meta;
  int id, open;
  int dim_t, dim_X, var_X, var_t, var_L, var_dLdt, var[FV_N];
  int has_rho;
  size_t nrec;  /* records in the file */
  int nX;       /* the material grid: from the first snapshot */
  double *X;    /* nX */
  int B, nbuf;  /* records buffered per write (one HDF5 write per variable per B records), buffered now */
  double *buf;  /* FV_N x B x nX, by variable, then record */
  double *tbuf; /* 3 x B: t, L, dLdt */
  double *Xs;   /* the snapshot's material coordinates (cap) */
  double *work; /* cap */
  int cap;
};

static int fields_create(cli_nc_fields *w) {
  const char *p = w->path;
  NC_TRY(p, nc.create(w->tmp, NC_CLOBBER | NC_NETCDF4, &w->id));
  w->open = 1;
  w->nrec = 0;
  w->nX = 0;
  return GP_OK;
}

int cli_nc_fields_open(cli_nc_fields **out, const char *path, const cli_nc_meta *meta) {
  *out = NULL;
  int st = nc_ready();
  if (st)
    return st;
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
  if ((st = fields_create(w))) {
    free(w);
    return st;
  }
  *out = w;
  return GP_OK;
}

/* Define the file's variables once the grid is known (the first snapshot). */
static int fields_define(cli_nc_fields *w) {
  const char *p = w->path;
  int id = w->id;
  NC_TRY(p, nc.def_dim(id, "time", NC_UNLIMITED, &w->dim_t));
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
    NC_TRY(p, nc.def_var_chunking(id, w->var[k], NC_CHUNKED, chunk));
    NC_TRY(p, put_text(id, w->var[k], "long_name", fv_long[k]));
    NC_TRY(p, put_text(id, w->var[k], "units", fv_units[k]));
  }
  NC_TRY(p, nc.def_var(id, "L", NC_DOUBLE, 1, &w->dim_t, &w->var_L));
  NC_TRY(p, put_text(id, w->var_L, "long_name", "tissue length x_r - x_l"));
  NC_TRY(p, put_text(id, w->var_L, "units", "ell"));
  NC_TRY(p, nc.def_var(id, "dLdt", NC_DOUBLE, 1, &w->dim_t, &w->var_dLdt));
  NC_TRY(p, put_text(id, w->var_dLdt, "long_name", "rate of change of the length v_r - v_l"));
  NC_TRY(p, put_text(id, w->var_dLdt, "units", "ell/tau"));
  NC_TRY(p, nc.enddef(id));
  size_t start = 0, count = (size_t)w->nX;
  NC_TRY(p, nc.put_vara_double(id, w->var_X, &start, &count, w->X));
  return GP_OK;
}

int cli_nc_fields_restart(cli_nc_fields *w) {
  if (w->open)
    nc.close(w->id);
  w->open = 0;
  unlink(w->tmp);
  free(w->X);
  free(w->buf);
  free(w->tbuf);
  w->X = w->buf = w->tbuf = NULL;
  w->nbuf = 0;
  return fields_create(w);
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

/* Write the buffered records: one HDF5 write per variable. */
static int flush(cli_nc_fields *w) {
  const char *p = w->path;
  size_t start[2] = {w->nrec, 0}, count[2] = {(size_t)w->nbuf, (size_t)w->nX};
  for (int k = 0; k < FV_N; k++) {
    if (k == FV_RHO && !w->has_rho)
      continue;
    NC_TRY(p, nc.put_vara_double(w->id, w->var[k], start, count, w->buf + (size_t)k * (size_t)w->B * (size_t)w->nX));
  }
  NC_TRY(p, nc.put_vara_double(w->id, w->var_t, start, count, w->tbuf));
  NC_TRY(p, nc.put_vara_double(w->id, w->var_L, start, count, w->tbuf + w->B));
  NC_TRY(p, nc.put_vara_double(w->id, w->var_dLdt, start, count, w->tbuf + 2 * w->B));
  w->nrec += (size_t)w->nbuf;
  w->nbuf = 0;
  return GP_OK;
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
    w->X = malloc((size_t)n * sizeof *w->X);
    w->buf = malloc((size_t)FV_N * (size_t)w->B * (size_t)n * sizeof *w->buf);
    w->tbuf = malloc(3 * (size_t)w->B * sizeof *w->tbuf);
    if (!w->X || !w->buf || !w->tbuf)
      return gp_error(GP_ENOMEM, "out of memory for the netCDF writer");
    memcpy(w->X, w->Xs, (size_t)n * sizeof *w->X);
    if ((st = fields_define(w)))
      return st;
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
  return w->nbuf == w->B ? flush(w) : GP_OK;
}

static void fields_free(cli_nc_fields *w) {
  free(w->X);
  free(w->buf);
  free(w->tbuf);
  free(w->Xs);
  free(w->work);
  free(w);
}

int cli_nc_fields_commit(cli_nc_fields *w, const cli_nc_meta *meta, double L_err_max) {
  const char *p = w->path;
  int st = GP_OK;
  if (meta)
    w->meta = *meta;
  if (w->nbuf > 0)
    st = flush(w);
  if (!st && w->nrec == 0)
    st = gp_error(GP_EIO, "cannot write %s: no snapshot was recorded", p);
  int e = NC_NOERR;
  if (!st && (e = nc.redef(w->id)) != NC_NOERR)
    st = nc_fail(p, "nc_redef", e);
  if (!st)
    st = put_meta(w->id, p, &w->meta, "growphase simulate: field snapshots on the material coordinate");
  if (!st && isfinite(L_err_max) &&
      (e = nc.put_att_double(w->id, NC_GLOBAL, "L_error_estimate", NC_DOUBLE, 1, &L_err_max)) != NC_NOERR)
    st = nc_fail(p, "the error estimate", e);
  if (!st && !isfinite(L_err_max) &&
      (e = put_text(w->id, NC_GLOBAL, "L_error_estimate",
                    "none: the paper scheme gives no estimate (first order in dt, second in dx)")) != NC_NOERR)
    st = nc_fail(p, "the error estimate", e);
  if (!st && (e = nc.enddef(w->id)) != NC_NOERR)
    st = nc_fail(p, "nc_enddef", e);
  e = nc.close(w->id);
  w->open = 0;
  if (!st && e != NC_NOERR)
    st = nc_fail(p, "nc_close", e);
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
  if (w->open)
    nc.close(w->id);
  unlink(w->tmp);
  fields_free(w);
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
