/*
 * cmd_sweep.c - `growphase sweep SCENE --vary name=FROM:TO:COUNT[:log] [--vary ...]
 *               --quantity Q [name=value ...] [--out FILE.csv] [--resume] [--jobs J]`
 *
 * A grid over one or two parameters of any quantity of the `eval` table,
 * evaluated in parallel with OpenMP and written as CSV with a header row, in
 * grid order whatever the number of threads or ranks.  The points go in
 * chunks, each cut into blocks of consecutive points that the threads
 * evaluate and format into their own buffers; a chunk's rows are written in
 * one writev(2) and the file is fsync'ed after every chunk (chunks grow until
 * one takes ~0.1 s), so an interrupted sweep leaves only whole rows;
 * --resume drops a partial last line, checks the header and continues after
 * the last whole row.  A point that fails becomes a row with status "failed"
 * and the message, never an invented value.  ARPACK, the one solver that is
 * not reentrant, serialises its own iteration (src/spectrum/arpack.c), so the
 * points of every quantity run concurrently.
 *
 * Built with -DGP_MPI=ON and launched as `mpirun -np K growphase sweep ...`,
 * the blocks of each chunk are dealt round-robin to the ranks (each still
 * using its OpenMP threads); rank 0 gathers the formatted blocks (one gather
 * of their lengths, one of their bytes per chunk) and writes them in grid
 * order: the file is the serial one, byte for byte.
 */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <limits.h>
#include <sys/stat.h>
#include <sys/uio.h>
#include <time.h>
#include <unistd.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#ifdef GP_HAVE_MPI
#include <mpi.h>
#endif

#include "cli.h"
#include "growphase/gp_closed.h"
#include "growphase/gp_quantity.h"
#include "growphase/gp_status.h"
#include "ncout.h"
#include "opts.h"
#include "progress.h"

static volatile sig_atomic_t stop_signal;

static double sweep_now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}
static void on_signal(int sig) { stop_signal = sig; }

/* CSV field: quoted if it holds a comma, quote or newline. */
static void csv_text(char *dst, size_t n, const char *s) {
  if (!strpbrk(s, ",\"\n\r")) {
    snprintf(dst, n, "%s", s);
    return;
  }
  size_t o = 0;
  if (o < n - 1)
    dst[o++] = '"';
  for (; *s && o + 3 < n; s++) {
    char c = (*s == '\n' || *s == '\r') ? ' ' : *s;
    if (c == '"')
      dst[o++] = '"';
    dst[o++] = c;
  }
  dst[o++] = '"';
  dst[o] = '\0';
}

/* ---- --out FILE.nc: the sweep runs into a temporary CSV (its chunks, signals,
 * MPI and failed rows unchanged), which is then stored as a netCDF table.  Every
 * number in that CSV reads back to the same double (15-17 digits), so the file
 * holds the computed values exactly. */

/* Split one CSV line into fields (quotes as csv_text writes them); returns the count. */
static int csv_split(char *line, char **field, int max) {
  int n = 0;
  char *p = line;
  while (n < max) {
    char *f = p, *w = p;
    if (*p == '"') {
      p++;
      for (;;) {
        if (*p == '"' && p[1] == '"') {
          *w++ = '"';
          p += 2;
        } else if (*p == '"') {
          p++;
          break;
        } else if (*p == '\0') {
          break;
        } else {
          *w++ = *p++;
        }
      }
    } else {
      while (*p && *p != ',' && *p != '\n' && *p != '\r')
        *w++ = *p++;
    }
    char end = *p;
    *w = '\0';
    field[n++] = f;
    if (end != ',')
      break;
    p++;
  }
  return n;
}

typedef struct sweep {
  const gp_quantity *q;
  gp_params base;
  gp_quantity_opts qo; /* the method options given */
  cli_vary ax[2];
  int nax;
  long total;
  char cols[GP_RESULT_MAX_OUT][GP_NAME_MAX]; /* output columns (numbers, words, bools) */
  int colk[GP_RESULT_MAX_OUT];               /* where the probe's result held each column: tried first */
  int ncols;
  gp_params probe; /* the first point that evaluated, with the parameters it read marked used */
} sweep;

static int csv_to_netcdf(const char *csv, const char *nc_path, const sweep *sw, const char *title);

static void point_params(const sweep *sw, long i, gp_params *p, double vals[2]) {
  *p = sw->base;
  long k1 = sw->nax == 2 ? sw->ax[1].g.count : 1;
  long idx[2] = {i / k1, i % k1};
  for (int a = 0; a < sw->nax; a++) {
    vals[a] = gp_grid_point(&sw->ax[a].g, idx[a]); /* the formula of gp_grid.h, as track, scaling, profile */
    gp_clear_error();
  }
}

/* A growing text buffer: the rows of one block of points. */
typedef struct sbuf {
  char *p;
  size_t n, cap;
  int oom;
} sbuf;

static void sb_put(sbuf *b, const char *s, size_t l) {
  if (b->oom)
    return;
  if (b->n + l + 1 > b->cap) {
    size_t cap = b->cap ? 2 * b->cap : 4096;
    while (cap < b->n + l + 1)
      cap *= 2;
    char *q = realloc(b->p, cap);
    if (!q) {
      b->oom = 1;
      return;
    }
    b->p = q;
    b->cap = cap;
  }
  memcpy(b->p + b->n, s, l);
  b->n += l;
  b->p[b->n] = '\0';
}
static void sb_str(sbuf *b, const char *s) { sb_put(b, s, strlen(s)); }

/* Evaluate point i and append its CSV row (with newline) to b; returns 1 if the point failed. */
static int eval_row(const sweep *sw, long i, sbuf *b) {
  gp_params p;
  double vals[2];
  point_params(sw, i, &p, vals);
  gp_result r;
  gp_result_init(&r, sw->q->name);
  int st = GP_OK;
  for (int a = 0; a < sw->nax && !st; a++)
    st = gp_params_set_value(&p, sw->ax[a].id, vals[a]);
  if (!st) /* ARPACK, the one solver that is not reentrant, serialises itself (src/spectrum/arpack.c) */
    st = gp_quantity_eval(sw->q, &p, &sw->qo, &r);
  char buf[40];
  for (int a = 0; a < sw->nax; a++) {
    cli_num(buf, sizeof buf, vals[a]);
    sb_str(b, buf);
    sb_put(b, ",", 1);
  }
  sb_str(b, st ? "failed" : "ok");
  for (int c = 0; c < sw->ncols; c++) {
    const gp_out *o = NULL;
    if (!st)
      o = sw->colk[c] < r.nout && strcmp(r.out[sw->colk[c]].name, sw->cols[c]) == 0 ? &r.out[sw->colk[c]]
                                                                                    : gp_result_get(&r, sw->cols[c]);
    sb_put(b, ",", 1);
    if (o && o->kind == GP_OUT_NUM) {
      cli_num(buf, sizeof buf, o->num);
      sb_str(b, buf);
    } else if (o && o->kind == GP_OUT_WORD) {
      sb_str(b, o->word);
    } else if (o && o->kind == GP_OUT_BOOL) {
      sb_str(b, o->b ? "true" : "false");
    }
  }
  sb_put(b, ",", 1);
  if (st) {
    char full[600], msg[700];
    snprintf(full, sizeof full, "%s: %s", gp_status_name(st), gp_last_error());
    csv_text(msg, sizeof msg, full);
    sb_str(b, msg);
  }
  sb_put(b, "\n", 1);
  gp_result_clear(&r);
  return st != GP_OK;
}

static int write_all(int fd, const char *s) {
  size_t n = strlen(s);
  while (n) {
    ssize_t w = write(fd, s, n);
    if (w < 0) {
      if (errno == EINTR)
        continue;
      return -1;
    }
    s += w;
    n -= (size_t)w;
  }
  return 0;
}

/* Write the buffers of iov[0..n) in order (writev, IOV_MAX at a time; partial writes continued). */
static int write_iov(int fd, struct iovec *iov, long n) {
  while (n > 0) {
    int k = n < IOV_MAX ? (int)n : IOV_MAX;
    ssize_t w = writev(fd, iov, k);
    if (w < 0) {
      if (errno == EINTR)
        continue;
      return -1;
    }
    while (n > 0 && (size_t)w >= iov->iov_len) { /* whole buffers written */
      w -= (ssize_t)iov->iov_len;
      iov++, n--;
    }
    if (n > 0 && w > 0) {
      iov->iov_base = (char *)iov->iov_base + w;
      iov->iov_len -= (size_t)w;
    }
  }
  return 0;
}

/* Read an existing sweep file: its header (empty if none) and the number of
 * whole data rows; truncate a partial last line.  Returns -1 on error. */
static long resume_scan(const char *path, char *header, size_t hsize) {
  FILE *f = fopen(path, "r+");
  if (!f)
    return -1;
  long rows = -1, good_end = 0;
  char *line = NULL;
  size_t cap = 0;
  ssize_t n;
  header[0] = '\0';
  while ((n = getline(&line, &cap, f)) > 0) {
    if (line[n - 1] != '\n')
      break; /* a partial line: dropped */
    if (rows < 0)
      snprintf(header, hsize, "%s", line);
    rows++;
    good_end += n; /* not ftell: an lseek per line took seconds on a million rows */
  }
  free(line);
  fclose(f);
  if (truncate(path, good_end) != 0)
    return -1;
  return rows < 0 ? 0 : rows;
}

/* Rank 0: open the output (or resume it), write the header; sets *fd, *start. */
static int open_output(const char *out, int resume, const char *header, long total, int *fd, long *start) {
  *fd = STDOUT_FILENO;
  *start = 0;
  if (!out)
    return write_all(*fd, header) != 0 ? gp_error(GP_EIO, "sweep: cannot write to stdout") : GP_OK;
  if (resume && access(out, F_OK) == 0) {
    char old[8192];
    long done = resume_scan(out, old, sizeof old);
    if (done < 0)
      return gp_error(GP_EIO, "sweep: cannot read %s to resume: %s", out, strerror(errno));
    if (old[0] && strcmp(old, header) != 0)
      return gp_error(GP_EINVAL, "sweep: %s has a different header; it is not this sweep (remove it or drop --resume)",
                      out);
    if (done > total)
      return gp_error(GP_EINVAL, "sweep: %s has %ld rows, more than this sweep's %ld points", out, done, total);
    *start = done; /* whole data rows already written */
    *fd = open(out, O_WRONLY | O_APPEND);
    if (*fd >= 0 && !old[0] && write_all(*fd, header) != 0)
      *fd = -1;
  } else {
    *fd = open(out, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (*fd >= 0 && write_all(*fd, header) != 0)
      *fd = -1;
  }
  if (*fd < 0)
    return gp_error(GP_EIO, "sweep: cannot write %s: %s", out, strerror(errno));
  return GP_OK;
}

/* ---- one chunk of points --------------------------------------------------
 * The chunk [c0, c1) is cut into blocks of bs consecutive points (bs = 1 for
 * costly points, whose chunks are small; hundreds for cheap ones), block k
 * belonging to rank k mod nranks.  Each rank's OpenMP threads evaluate and
 * format its blocks (dynamic schedule over blocks), each block into its own
 * buffer; rank 0 receives the other ranks' blocks in one gather of their
 * lengths and one of their bytes and lays them out in grid order.  The
 * blocks depend only on the chunk, so the text is the serial text. */
typedef struct chunk_out {
  struct iovec *iov; /* rank 0: the chunk's rows in grid order, block by block */
  long niov;
  char **own; /* the buffers iov points into */
  long nown;
  long failed; /* rank 0: rows with status failed */
  int bad;     /* 1: out of memory (on any rank); 2: a point skipped after a signal */
} chunk_out;

static void chunk_free(chunk_out *co) {
  for (long j = 0; j < co->nown; j++)
    free(co->own[j]);
  free(co->own);
  free(co->iov);
}

static long block_size(long len, int jobs, int nranks) {
  long bs = len / (64L * jobs * nranks);
  return bs < 1 ? 1 : bs;
}

static void run_chunk(const sweep *sw, long c0, long c1, int jobs, int rank, int nranks, chunk_out *co) {
  long len = c1 - c0, bs = block_size(len, jobs, nranks), nb = (len + bs - 1) / bs;
  long mine = rank < nb ? (nb - rank + nranks - 1) / nranks : 0;
  sbuf *blk = calloc((size_t)(mine ? mine : 1), sizeof *blk);
  long *nfail = calloc((size_t)(mine ? mine : 1), sizeof *nfail);
  int bad = !blk || !nfail;
  memset(co, 0, sizeof *co);
#pragma omp parallel for schedule(dynamic, 1) reduction(| : bad)
  for (long j = 0; j < mine; j++) {
    if (bad)
      continue;
    long k = rank + j * nranks, i0 = c0 + k * bs, i1 = i0 + bs < c1 ? i0 + bs : c1;
    for (long i = i0; i < i1; i++) {
      if (stop_signal) {
        bad |= 2; /* the chunk is not written */
        break;
      }
      nfail[j] += eval_row(sw, i, &blk[j]);
    }
    bad |= blk[j].oom;
  }
  if (nranks == 1) {
    co->iov = calloc((size_t)(mine ? mine : 1), sizeof *co->iov);
    co->own = calloc((size_t)(mine ? mine : 1), sizeof *co->own);
    bad |= !co->iov || !co->own;
    for (long j = 0; j < mine && co->iov && co->own; j++) {
      co->own[co->nown++] = blk[j].p; /* handed over */
      co->iov[co->niov++] = (struct iovec){blk[j].p, blk[j].n};
      blk[j].p = NULL;
      co->failed += nfail[j];
    }
  }
#ifdef GP_HAVE_MPI
  else {
    /* this rank's blocks, concatenated, and their lengths; then its failures and its bad flag */
    sbuf cat = {0};
    long *meta = calloc((size_t)mine + 2, sizeof *meta);
    bad |= meta == NULL;
    for (long j = 0; j < mine && meta; j++) {
      sb_put(&cat, blk[j].p ? blk[j].p : "", blk[j].n);
      meta[j] = (long)blk[j].n;
      meta[mine] += nfail[j];
    }
    bad |= cat.oom;
    if (meta)
      meta[mine + 1] = bad;
    int *mc = NULL, *md = NULL, *bc = NULL, *bd = NULL;
    long *allmeta = NULL;
    char *all = NULL;
    if (rank == 0) {
      mc = calloc((size_t)nranks, sizeof *mc), md = calloc((size_t)nranks, sizeof *md);
      bc = calloc((size_t)nranks, sizeof *bc), bd = calloc((size_t)nranks, sizeof *bd);
      long tot = 0;
      for (int r = 0; r < nranks && mc && md; r++) {
        md[r] = (int)tot;
        mc[r] = (int)((r < nb ? (nb - r + nranks - 1) / nranks : 0) + 2);
        tot += mc[r];
      }
      allmeta = calloc((size_t)tot, sizeof *allmeta);
    }
    long dummy[2] = {0, 1};
    MPI_Gatherv(meta ? meta : dummy, meta ? (int)mine + 2 : 2, MPI_LONG, allmeta, mc, md, MPI_LONG, 0, MPI_COMM_WORLD);
    long tot = 0;
    if (rank == 0) {
      for (int r = 0; r < nranks && allmeta && bc && bd; r++) {
        long b = 0;
        for (int j = 0; j < mc[r] - 2; j++)
          b += allmeta[md[r] + j];
        bc[r] = (int)b;
        bd[r] = (int)tot;
        tot += b;
        co->failed += allmeta[md[r] + mc[r] - 2];
        bad |= (int)allmeta[md[r] + mc[r] - 1];
      }
      all = malloc((size_t)tot + 1);
      bad |= !allmeta || !bc || !bd || !all;
    }
    MPI_Gatherv(cat.p ? cat.p : "", (int)cat.n, MPI_CHAR, all, bc, bd, MPI_CHAR, 0, MPI_COMM_WORLD);
    if (rank == 0 && !bad) {
      /* block k is rank k mod nranks's block k / nranks */
      long *cur = calloc((size_t)nranks, sizeof *cur);
      co->iov = calloc((size_t)nb, sizeof *co->iov);
      co->own = malloc(sizeof *co->own);
      bad |= !cur || !co->iov || !co->own;
      if (co->own) {
        co->own[co->nown++] = all; /* handed over */
        all = NULL;
      }
      for (long k = 0; k < nb && !bad; k++) {
        int r = (int)(k % nranks);
        long l = allmeta[md[r] + k / nranks];
        co->iov[co->niov++] = (struct iovec){co->own[0] + bd[r] + cur[r], (size_t)l};
        cur[r] += l;
      }
      free(cur);
    }
    free(all), free(allmeta), free(mc), free(md), free(bc), free(bd), free(meta), free(cat.p);
  }
#endif
  for (long j = 0; j < mine && blk; j++)
    free(blk[j].p);
  free(blk);
  free(nfail);
  co->bad = bad;
}

/* The method options a quantity may take (gp_quantity.h), each applying to the
 * quantities whose mask has its bit (filled in from the quantity table). */
static const char *const solver_words[] = {"auto", "dense", "arpack", "exact", NULL};
static const char *const family_words[] = {"cosine", "poly", NULL};
static const char *const scheme_words[] = {"paper", "accurate", NULL};
static const char *const integrator_words[] = {"auto", "rk8pd", "ark4", "arkode", NULL};

int cmd_sweep(int argc, char **argv) {
  const char *out = "-";
  int resume = 0, jobs = 1, qi = -1;
  int solver = GP_SOLVER_AUTO, nbasis = 64, family = GP_BASIS_COSINE, nmodes = 6, scheme = GP_SCHEME_PAPER,
      integrator = GP_INTEGRATOR_AUTO;
  double tol = NAN, dt = NAN;
  sweep sw;
  memset(&sw, 0, sizeof sw);
  const char *qwords[33];
  int nq = gp_quantity_count() < 32 ? gp_quantity_count() : 32;
  for (int i = 0; i < nq; i++)
    qwords[i] = gp_quantity_at(i)->name;
  qwords[nq] = NULL;
  cli_opt opts[] = {
      {.name = "vary",
       .kind = CLI_VARY,
       .dst = sw.ax,
       .max = 2,
       .metavar = "NAME=FROM:TO:COUNT[:log]",
       .def = "required",
       .help = "a parameter and its grid (two --vary: the product grid, the last varying fastest)",
       .lim = {.min_count = 1, .max_count = 10000000}},
      {.name = "quantity",
       .kind = CLI_ENUM,
       .dst = &qi,
       .words = qwords,
       .metavar = "Q",
       .def = "required",
       .help = "the quantity evaluated at each point (`growphase eval --list`)"},
      {.name = "out",
       .kind = CLI_OUTPUT,
       .dst = &out,
       .metavar = "FILE.csv|FILE.nc|-",
       .def = "-",
       .help = "the table: CSV (whole rows, resumable), or FILE.nc as netCDF-4 (dimension point, a variable per "
               "column, the parameters as attributes; written whole at the end)"},
      {.name = "resume",
       .kind = CLI_FLAG,
       .dst = &resume,
       .ival = 1,
       .def = "off",
       .help = "continue an interrupted sweep of the same grid in --out FILE.csv"},
      {.name = "jobs",
       .kind = CLI_INT,
       .dst = &jobs,
       .metavar = "J",
       .def = "1",
       .help = "OpenMP threads",
       .lo = 1,
       .hi = 1024},
      {.name = "solver",
       .kind = CLI_ENUM,
       .dst = &solver,
       .words = solver_words,
       .def = "auto",
       .help = "spectrum: the eigenvalue solver",
       .qopt = GP_QOPT_SOLVER},
      {.name = "basis",
       .kind = CLI_INT,
       .dst = &nbasis,
       .metavar = "N",
       .def = "max(64, 2K + 2)",
       .help = "spectrum: basis size",
       .lo = 2,
       .hi = GP_SPECTRUM_NBASIS_MAX,
       .cond = {{0}, {"solver", 0x7u}},
       .why = "the exact solver has no basis",
       .qopt = GP_QOPT_BASIS},
      {.name = "family",
       .kind = CLI_ENUM,
       .dst = &family,
       .words = family_words,
       .def = "cosine",
       .help = "spectrum: basis family",
       .cond = {{0}, {"solver", 0x7u}},
       .why = "the exact solver has no basis",
       .qopt = GP_QOPT_FAMILY},
      {.name = "modes",
       .kind = CLI_INT,
       .dst = &nmodes,
       .metavar = "K",
       .def = "n, else 6",
       .help = "spectrum: the number of least-stable eigenvalues (instead of the parameter n)",
       .lo = 1,
       .hi = GP_SPECTRUM_MODES_MAX,
       .qopt = GP_QOPT_MODES},
      {.name = "tol",
       .kind = CLI_DOUBLE,
       .dst = &tol,
       .metavar = "TOL",
       .def = "spectrum 1e-10 (relative); simulation 1e-6 L0 (absolute, in L)",
       .help = "spectrum: eigenvalue tolerance; simulation: the accurate scheme's tolerance in L",
       .lo = 0,
       .lo_open = 1,
       .hi = INFINITY,
       .cond = {{0}, {"scheme", 0x2u}},
       .why = "the paper scheme takes the paper's dt and dx, not a tolerance",
       .qopt = GP_QOPT_TOL},
      {.name = "scheme",
       .kind = CLI_ENUM,
       .dst = &scheme,
       .words = scheme_words,
       .def = "paper",
       .help = "simulation: the time-stepping scheme",
       .qopt = GP_QOPT_SCHEME},
      {.name = "integrator",
       .kind = CLI_ENUM,
       .dst = &integrator,
       .words = integrator_words,
       .def = "auto (ark4)",
       .help = "simulation: the accurate scheme's time integrator",
       .cond = {{0}, {"scheme", 0x2u}},
       .why = "the paper scheme is forward Euler",
       .qopt = GP_QOPT_INTEGRATOR},
      {.name = "dt",
       .kind = CLI_DOUBLE,
       .dst = &dt,
       .metavar = "DT",
       .def = "1e-2 tau",
       .help = "simulation: the paper scheme's time step",
       .lo = 0,
       .lo_open = 1,
       .hi = INFINITY,
       .cond = {{0}, {"scheme", 0x1u}},
       .why = "the accurate scheme chooses its steps from --tol",
       .qopt = GP_QOPT_DT},
  };
  /* the quantities each method option applies to: from the quantity table's masks */
  for (int k = 0; k < CLI_NOPTS(opts); k++) {
    if (!opts[k].qopt)
      continue;
    unsigned mask = 0;
    for (int i = 0; i < nq; i++)
      if (gp_quantity_at(i)->opts & opts[k].qopt)
        mask |= 1u << i;
    opts[k].cond[0] = (cli_cond){"quantity", mask};
  }
  cli_cmd cmd = {.name = "sweep",
                 .summary = "A quantity over a grid of one or two parameters, as CSV in grid order (OpenMP threads, "
                            "whole rows, --resume after an interruption).",
                 .positional = "SCENE",
                 .pos_help = "a .ini path or a reference scene name: the parameters at every point",
                 .min_pos = 1,
                 .max_pos = 1,
                 .params = 1,
                 .example = "growphase sweep imposed-determinate --vary sigma_b=0.1:0.9:9 --quantity steady --out -",
                 .opts = opts,
                 .nopts = CLI_NOPTS(opts)};
  cli_args args;
  int rc = cli_parse(&cmd, argc, argv, &args);
  if (rc)
    return rc == CLI_EXIT_HELP ? 0 : rc;
  sw.nax = cli_find(&cmd, "vary")->given;
  sw.q = gp_quantity_at(qi);
  gp_quantity_opts_init(&sw.qo);
  for (int k = 0; k < CLI_NOPTS(opts); k++)
    if (opts[k].qopt && opts[k].given)
      sw.qo.given |= opts[k].qopt;
  sw.qo.solver = (gp_spectrum_solver)solver;
  sw.qo.nbasis = nbasis;
  sw.qo.family = (gp_spectrum_basis)family;
  sw.qo.nmodes = nmodes;
  sw.qo.tol = tol;
  sw.qo.scheme = (gp_scheme)scheme;
  sw.qo.integrator = (gp_integrator)integrator;
  sw.qo.dt = dt;
  if (cli_is_stdout(out))
    out = NULL; /* "-": standard output */
  int st = GP_OK;
  if (resume && !out)
    st = gp_error(GP_EINVAL, "sweep: --resume needs --out FILE.csv");
  const char *nc_out = NULL; /* --out FILE.nc: the CSV goes to a temporary file first */
  char csv_tmp[4200];
  if (!st && out && cli_nc_path(out)) {
    if (resume)
      st = gp_error(GP_EINVAL, "sweep: --resume needs --out FILE.csv (a netCDF file is written once, at the end)");
    nc_out = out;
    snprintf(csv_tmp, sizeof csv_tmp, "%s.csv.tmp.%ld", out, (long)getpid());
    out = csv_tmp;
  }
  gp_scene sc;
  if (!st)
    st = cli_load_scene(args.pos[0], &sc);
  if (st) {
    cli_args_free(&args);
    return cli_fail(st);
  }
  sw.base = sc.params;
  rc = cli_apply_params(&args, &sw.base);
  cli_args_free(&args);
  if (rc)
    return rc;
  sw.probe = sw.base; /* until a point evaluates */
  if (sw.nax == 2 && sw.ax[0].id == sw.ax[1].id)
    return cli_fail(gp_error(GP_EINVAL, "sweep: the two --vary axes name the same parameter"));
  sw.total = sw.ax[0].g.count * (sw.nax == 2 ? sw.ax[1].g.count : 1);
  if (sw.total > 100000000)
    return cli_fail(gp_error(GP_EINVAL, "sweep: %ld points is more than the limit of 1e8", sw.total));

  int rank = 0, nranks = 1;
#ifdef GP_HAVE_MPI
  int inited = 0;
  MPI_Initialized(&inited);
  if (!inited)
    MPI_Init(NULL, NULL);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &nranks);
  if (nranks > 1 && rank != 0)
    out = NULL; /* only rank 0 writes */
#endif
  (void)rank;

  /* Output columns: from the first point that evaluates (the probe). */
  for (long i = 0; i < sw.total && sw.ncols == 0; i++) {
    gp_params p;
    double vals[2];
    point_params(&sw, i, &p, vals);
    int ok = 1;
    for (int a = 0; a < sw.nax && ok; a++)
      ok = gp_params_set_value(&p, sw.ax[a].id, vals[a]) == GP_OK;
    if (!ok)
      continue;
    gp_result r;
    gp_result_init(&r, sw.q->name);
    if (gp_quantity_eval(sw.q, &p, &sw.qo, &r) == GP_OK && (sw.probe = p, 1))
      for (int k = 0; k < r.nout; k++)
        if (r.out[k].kind != GP_OUT_ARRAY) {
          sw.colk[sw.ncols] = k;
          snprintf(sw.cols[sw.ncols++], GP_NAME_MAX, "%s", r.out[k].name);
        }
    gp_result_clear(&r);
    if (i > 1000)
      break;
  }
  char header[8192];
  size_t off = 0;
  for (int a = 0; a < sw.nax; a++)
    off += (size_t)snprintf(header + off, sizeof header - off, "%s,", gp_param_info_of(sw.ax[a].id)->name);
  off += (size_t)snprintf(header + off, sizeof header - off, "status");
  for (int c = 0; c < sw.ncols; c++)
    off += (size_t)snprintf(header + off, sizeof header - off, ",%s", sw.cols[c]);
  snprintf(header + off, sizeof header - off, ",message\n");

  int fd = STDOUT_FILENO;
  long start = 0;
  int sst = GP_OK;
  if (rank == 0)
    sst = open_output(out, resume, header, sw.total, &fd, &start);
#ifdef GP_HAVE_MPI
  if (nranks > 1) {
    MPI_Bcast(&sst, 1, MPI_INT, 0, MPI_COMM_WORLD);
    MPI_Bcast(&start, 1, MPI_LONG, 0, MPI_COMM_WORLD);
  }
#endif
  if (sst) {
#ifdef GP_HAVE_MPI
    MPI_Finalize();
#endif
    return rank == 0 ? cli_fail(sst) : gp_status_exit_code(sst);
  }

  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigaction(SIGINT, &sa, NULL);
  sigaction(SIGTERM, &sa, NULL);
  /* One OpenBLAS thread per point, whatever --jobs and the ranks: the points are the parallelism, and
   * OpenBLAS's own threads on each point's small pencils spun against the other workers (spectrum
   * points with --jobs 2: 0.56x the serial rate; bench/bench_sweep.sh).  The same for --jobs 1, so that
   * the bytes do not depend on --jobs or the number of ranks. */
  cli_blas_threads_set(1);
#ifdef _OPENMP
  omp_set_num_threads(jobs);
#else
  if (jobs > 1)
    fprintf(stderr, "growphase: note: built without OpenMP; --jobs %d runs serially\n", jobs);
#endif
  cli_progress prog; /* points done of n on a terminal's stderr (progress.h), not over rows on a terminal's stdout */
  cli_progress_begin(&prog, "sweep", "points", sw.total);
  prog.on = prog.on && rank == 0 && (out || !isatty(STDOUT_FILENO));
  prog.done = start;
  long chunk = 8L * jobs * nranks;
  long failed = 0;
  int io_error = 0;
  double last_chunk_seconds = 1.0;
  for (long c0 = start; c0 < sw.total; c0 += chunk) {
    /* Chunks grow (doubling, up to 2^18 points) until one takes ~0.1 s: cheap closed forms are not
     * throttled by a parallel region, a round of collectives and an fsync per handful of rows, while
     * an interruption still loses at most ~0.2 s of work.  The chunk size does not change the file. */
    if (c0 > start && last_chunk_seconds < 0.1 && chunk < (1L << 18))
      chunk *= 2;
    if (nranks == 1 && (stop_signal || io_error))
      break;
#ifdef GP_HAVE_MPI
    if (nranks > 1) {
      /* rank 0 decides for everyone (the chunk, and whether to stop), so that no rank waits for a
       * gather that never comes */
      long ctl[2] = {chunk, (stop_signal ? 1 : 0) | (io_error ? 2 : 0)};
      MPI_Bcast(ctl, 2, MPI_LONG, 0, MPI_COMM_WORLD);
      chunk = ctl[0];
      if (ctl[1]) {
        if ((ctl[1] & 1) && !stop_signal)
          stop_signal = SIGTERM;
        break;
      }
    }
#endif
    double chunk_t0 = sweep_now();
    long c1 = c0 + chunk < sw.total ? c0 + chunk : sw.total;
    chunk_out co;
    run_chunk(&sw, c0, c1, jobs, rank, nranks, &co);
    if (rank != 0) {
      chunk_free(&co);
      continue;
    }
    if ((co.bad & 2) && !stop_signal)
      stop_signal = SIGTERM; /* another rank was signalled */
    if ((co.bad & 1) && !stop_signal)
      io_error = 2;
    /* the chunk's rows, in grid order, in one write; none of them once a signal has come */
    if (!io_error && !stop_signal) {
      failed += co.failed;
      if (write_iov(fd, co.iov, co.niov) != 0)
        io_error = 1;
      if (out && fsync(fd) != 0)
        io_error = 1;
    }
    chunk_free(&co);
    last_chunk_seconds = sweep_now() - chunk_t0;
    if (prog.on)
      cli_progress_count(&prog, c1 - c0);
  }
  cli_progress_end(&prog);
#ifdef GP_HAVE_MPI
  MPI_Finalize();
#endif
  if (rank != 0)
    return stop_signal ? 128 + (int)stop_signal : 0;
  if (out && close(fd) != 0)
    io_error = 1;
  if (nc_out) { /* the table as netCDF, or nothing */
    int nst = io_error || stop_signal ? GP_OK : csv_to_netcdf(csv_tmp, nc_out, &sw, sw.q->name);
    unlink(csv_tmp);
    if (nst)
      return cli_fail(nst);
    if (stop_signal) {
      fprintf(stderr,
              "growphase: interrupted by signal %d: %s was not written (a netCDF sweep is written whole "
              "at the end; use --out FILE.csv to keep whole rows and --resume)\n",
              (int)stop_signal, nc_out);
      return 128 + (int)stop_signal;
    }
    out = nc_out;
  }
  if (io_error == 1)
    return cli_fail(gp_error(GP_EIO, "sweep: write to %s failed: %s", out ? out : "stdout", strerror(errno)));
  if (io_error == 2)
    return cli_fail(gp_error(GP_ENOMEM, "sweep: out of memory"));
  if (stop_signal) {
    fprintf(stderr, "growphase: interrupted by signal %d: %s holds whole rows only; rerun with --resume to continue\n",
            (int)stop_signal, out ? out : "the output");
    return 128 + (int)stop_signal;
  }
  if (failed)
    fprintf(stderr, "growphase: note: %ld of %ld points failed (rows with status failed name the reason)\n", failed,
            sw.total);
  return 0;
}

static int csv_to_netcdf(const char *csv, const char *nc_path, const sweep *sw, const char *title) {
  FILE *f = fopen(csv, "r");
  if (!f)
    return gp_error(GP_EIO, "sweep: cannot read back %s: %s", csv, strerror(errno));
  char *line = NULL;
  size_t cap = 0;
  enum { MAXC = GP_RESULT_MAX_OUT + 4 };
  char *field[MAXC];
  int st = GP_OK, ncols = 0;
  char names[MAXC][GP_NAME_MAX];
  if (getline(&line, &cap, f) < 0) {
    st = gp_error(GP_EIO, "sweep: %s is empty", csv);
  } else {
    ncols = csv_split(line, field, MAXC);
    for (int c = 0; c < ncols; c++)
      snprintf(names[c], GP_NAME_MAX, "%s", field[c]);
  }
  size_t nrows = 0, rcap = 0;
  char **cells = NULL; /* nrows x ncols copies */
  while (!st && getline(&line, &cap, f) > 0) {
    if (nrows == rcap) {
      rcap = rcap ? 2 * rcap : 1024;
      char **bigger = realloc(cells, rcap * (size_t)ncols * sizeof *cells);
      if (!bigger) {
        st = gp_error(GP_ENOMEM, "sweep: out of memory for the netCDF table");
        break;
      }
      cells = bigger;
    }
    int n = csv_split(line, field, MAXC);
    for (int c = 0; c < ncols; c++)
      cells[nrows * (size_t)ncols + (size_t)c] = strdup(c < n ? field[c] : "");
    nrows++;
  }
  free(line);
  fclose(f);
  cli_nc_column col[MAXC];
  double *num[MAXC] = {0};
  for (int c = 0; c < ncols && !st; c++) {
    /* a column is numeric when every non-empty cell reads as a whole number; else text */
    int numeric = strcmp(names[c], "status") != 0 && strcmp(names[c], "message") != 0;
    for (size_t r = 0; r < nrows && numeric; r++) {
      const char *t = cells[r * (size_t)ncols + (size_t)c];
      char *end;
      if (*t) {
        (void)strtod(t, &end);
        numeric = *end == '\0';
      }
    }
    col[c].name = names[c];
    col[c].is_text = !numeric;
    col[c].num = NULL;
    col[c].text = NULL;
    if (numeric) {
      num[c] = malloc((nrows ? nrows : 1) * sizeof *num[c]);
      if (!num[c]) {
        st = gp_error(GP_ENOMEM, "sweep: out of memory for the netCDF table");
        break;
      }
      for (size_t r = 0; r < nrows; r++) {
        const char *t = cells[r * (size_t)ncols + (size_t)c];
        num[c][r] = *t ? strtod(t, NULL) : NAN;
      }
      col[c].num = num[c];
    }
  }
  const char **text = NULL;
  if (!st && nrows > 0) {
    text = malloc(nrows * (size_t)ncols * sizeof *text);
    if (!text)
      st = gp_error(GP_ENOMEM, "sweep: out of memory for the netCDF table");
    for (int c = 0; c < ncols && !st; c++) {
      for (size_t r = 0; r < nrows; r++)
        text[(size_t)c * nrows + r] = cells[r * (size_t)ncols + (size_t)c];
      if (col[c].is_text)
        col[c].text = text + (size_t)c * nrows;
    }
  }
  if (!st) {
    gp_params given = sw->probe; /* every parameter a point read, defaults included, but the axes */
    for (int i = 0; i < GP_NPARAMS; i++)
      given.used[i] = given.used[i] || sw->base.given[i];
    for (int a = 0; a < sw->nax; a++)
      given.used[sw->ax[a].id] = 0;
    const gp_quantity_opts *qo = &sw->qo;
    cli_nc_meta meta = {
        .params = &given,
        .scheme = (qo->given & GP_QOPT_SCHEME) ? (qo->scheme == GP_SCHEME_ACCURATE ? "accurate" : "paper") : NULL,
        .integrator = (qo->given & GP_QOPT_INTEGRATOR) ? gp_integrator_name(qo->integrator) : NULL,
        .tol = (qo->given & GP_QOPT_TOL) ? qo->tol : NAN,
        .dt = (qo->given & GP_QOPT_DT) ? qo->dt : NAN,
        .dx = NAN};
    char t[160];
    snprintf(t, sizeof t, "growphase sweep of %s over %s%s%s", title, gp_param_info_of(sw->ax[0].id)->name,
             sw->nax == 2 ? " and " : "", sw->nax == 2 ? gp_param_info_of(sw->ax[1].id)->name : "");
    st = cli_nc_write_table(nc_path, col, ncols, nrows, &meta, t);
  }
  for (size_t i = 0; i < nrows * (size_t)ncols; i++)
    free(cells[i]);
  free(cells);
  free(text);
  for (int c = 0; c < ncols; c++)
    free(num[c]);
  return st;
}
