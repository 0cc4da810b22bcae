/*
 * cmd_sweep.c - `growphase sweep SCENE --vary name=FROM:TO:COUNT[:log] [--vary ...]
 *               --quantity Q [name=value ...] [--out FILE.csv] [--resume] [--jobs J]`
 *
 * A grid over one or two parameters of any quantity of the `eval` table,
 * evaluated in parallel with OpenMP and written as CSV with a header row, in
 * grid order whatever the number of threads or ranks.  The points go in
 * chunks, each cut into blocks of consecutive points that the threads
 * evaluate and format into their own buffers; a chunk's rows are written
 * (one writev) while the next chunk is computed, and the file is fsync'ed at
 * most once a second (chunks grow until one takes ~0.1 s), so an interrupted
 * sweep leaves only whole rows; --resume drops a partial last line (or a line
 * with a hole), checks the header and continues after the last whole row.  A
 * point that fails becomes a row with status "failed" and the message, never
 * an invented value.  ARPACK, the one solver that is not reentrant,
 * serialises its own iteration (src/spectrum/arpack.c), so the points of
 * every quantity run concurrently.
 *
 * Built with -DGP_MPI=ON and launched as `mpirun -np K growphase sweep ...`,
 * the blocks of each chunk are dealt to the ranks (each still using its
 * OpenMP threads); into a file each rank writes its own blocks at their
 * offsets, to standard output rank 0 gathers them: the file is the serial
 * one, byte for byte (the pipeline: "the run" below).
 */
#define _GNU_SOURCE /* pwritev, sched_getaffinity (glibc) under -std=c11 */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <sched.h>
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
#include <dirent.h>
#include <mpi.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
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

/* Room for l more bytes and a NUL: 0, or -1 (out of memory, remembered). */
static int sb_reserve(sbuf *b, size_t l) {
  if (b->oom)
    return -1;
  if (b->n + l + 1 > b->cap) {
    size_t cap = b->cap ? 2 * b->cap : 4096;
    while (cap < b->n + l + 1)
      cap *= 2;
    char *q = realloc(b->p, cap);
    if (!q) {
      b->oom = 1;
      return -1;
    }
    b->p = q;
    b->cap = cap;
  }
  return 0;
}
static void sb_put(sbuf *b, const char *s, size_t l) {
  if (sb_reserve(b, l) != 0)
    return;
  memcpy(b->p + b->n, s, l);
  b->n += l;
  b->p[b->n] = '\0';
}
static void sb_str(sbuf *b, const char *s) { sb_put(b, s, strlen(s)); }
/* A number, formatted in place (cli_num: the shortest digits that read back to v). */
static void sb_num(sbuf *b, double v) {
  enum { ROOM = 40 };
  if (sb_reserve(b, ROOM) != 0)
    return;
  b->n += cli_num(b->p + b->n, ROOM, v); /* its length: a strlen read back the row being written */
}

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
  for (int a = 0; a < sw->nax; a++) {
    sb_num(b, vals[a]);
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
      sb_num(b, o->num);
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
    if (line[n - 1] != '\n' || memchr(line, '\0', (size_t)n))
      break; /* a partial line, or one with a hole (MPI ranks write their blocks at offsets; a rank killed
              * mid-chunk leaves zeros): dropped, with everything after it */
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
    *start = done;             /* whole data rows already written */
    *fd = open(out, O_WRONLY); /* not O_APPEND: under MPI the ranks pwritev at offsets, which O_APPEND ignores */
    if (*fd >= 0 && lseek(*fd, 0, SEEK_END) < 0)
      *fd = -1;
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

/* ---- the run: chunks through a pipeline ------------------------------------
 * The points go in chunks [c0, c1), each cut into blocks of bs consecutive
 * points (bs = 1 for costly points, whose chunks are small; thousands for
 * cheap ones).  Blocks are dealt to the ranks in rounds of nranks, the order
 * reversed every other round (0 1, 1 0, 0 1, ...: a cost that grows along the
 * grid is not always given to the same rank); each rank's OpenMP threads
 * evaluate and format its blocks (dynamic schedule), each block into its own
 * buffer, kept from chunk to chunk.  The text depends only on the points, so
 * it is the serial text whatever --jobs, ranks and chunks.
 *
 * A chunk is written while the next one is computed: in each parallel region
 * the master thread first writes the chunk before (one writev; fsync at most
 * once a second) and then joins the other threads on this region's blocks.
 * With --jobs 1 and one rank this is the serial order, compute then write.
 *
 * Under MPI a chunk's control data (every block's byte count, failed rows,
 * flags for a signal, a failed write or memory, and the region's seconds) go
 * to every rank in one nonblocking all-gather, posted when the chunk is done
 * and completed only after the next chunk is computed, so that no rank waits
 * for another's chunk unless it is a whole chunk behind.  Into a regular file
 * that every rank opens on rank 0's host, each rank then writes its own blocks
 * at their offsets (pwritev: no bytes gathered); otherwise (standard output,
 * another host) rank 0 gathers the bytes (a nonblocking gather, completed a
 * chunk later) and writes them.  Every decision (the chunk size from the
 * slowest rank's seconds, whether to stop) is taken from the gathered data, so
 * every rank takes it alike and posts the same collectives.  Waiting ranks
 * sleep between MPI_Test calls (not MPI's busy polling, which took the core
 * that another rank or the writer needed). */
enum { F_OOM = 1, F_SIGNAL = 2, F_IO = 4, F_STALL = 8 };
enum { ST_FREE, ST_POSTED, ST_BYTES, ST_READY };
enum { MODE_LOCAL, MODE_PWRITE, MODE_GATHER };
#define NSLOTS 5

typedef struct slot {
  int stage;
  long q, c0, c1, bs, nb, mine;
  int ranges; /* the blocks dealt as one range per rank (block_owner) */
  sbuf *blk;  /* this rank's blocks: buffers kept from chunk to chunk */
  long *bfail;
  int *bflag;
  long cap;                           /* entries of blk, bfail, bflag */
  long nfail;                         /* this rank's failed rows */
  int flags;                          /* this rank's F_* */
  double secs;                        /* this rank's region: the busiest thread's CPU seconds */
  long allfail, *len, len_cap, bytes; /* every rank: failed rows, each block's bytes, the chunk's */
  int allflags;                       /* every rank's F_* */
  double maxsecs;                     /* the most of secs over the ranks */
  off_t off0;                         /* MODE_PWRITE: where the chunk starts in the file */
  long bytes_iter;                    /* MODE_GATHER: the iteration that posted the gather */
#ifdef GP_HAVE_MPI
  long *meta, *allmeta, meta_cap, allmeta_cap;
  int *mc, *md, *bc, *bd; /* per rank: counts and displacements (kept until the collective completes) */
  MPI_Request mreq, breq;
  sbuf cat; /* MODE_GATHER: this rank's blocks, concatenated */
  char *all;
  size_t all_cap;
#endif
} slot;

typedef struct runner {
  const sweep *sw;
  int jobs, rank, nranks, mode;
  int fd, fd_reg;   /* fd_reg: a regular file, fsync'ed */
  off_t next_off;   /* MODE_PWRITE: where the next chunk starts */
  double last_sync; /* when the file was last fsync'ed */
  int write_errno;  /* this rank's failed write (errno), 0 if none */
  int polling;      /* MPI: the master thread tests the requests between its blocks */
  slot s[NSLOTS];
  struct iovec *iov;
  long iov_cap;
  long *cur;     /* MODE_GATHER, rank 0: per rank, the bytes of its blocks laid out so far */
  double *busy;  /* per thread: CPU seconds evaluating, formatting and writing */
  double *rbusy; /* per thread: the same in the current region */
  double crit;   /* the sum over regions of the busiest thread's CPU seconds: the time with a core per thread */
  double write_cpu, wait_wall;
} runner;

static double thread_cpu(void) {
  struct timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static long block_size(long len, int jobs, int nranks) {
  long bs = len / (256L * jobs * nranks); /* ~1 ms of closed forms in a full chunk: short tails at a region's end */
  return bs < 1 ? 1 : bs;
}
/* How a chunk's nb blocks go to the ranks.  Costly points (blocks of fewer than RANGE_BS points): in
 * rounds of nranks blocks, every other round in reverse.  Cheap points: each rank one range of
 * consecutive blocks, the ranges' order reversed every other chunk (a cost that grows along the grid
 * evens out over two chunks), so that a rank writes its part of a chunk in one pwritev.  Dealt in
 * rounds, a rank wrote two blocks (~50 KB of closed-form rows) per pwritev, each run starting and
 * ending in a page the other rank also wrote: 0.084-0.100 CPU s against 0.061-0.075 for the same
 * 320 MB as one range per chunk (a test program, into /dev/shm); in the sweep of 3,000,000 two_part
 * points on two ranks, 6,842 -> 593 pwritev calls and 0.124-0.139 -> 0.095-0.119 s of write CPU per rank. */
enum { RANGE_BS = 8 };
static int rank_pos(long q, int r, int n) { return q % 2 ? n - 1 - r : r; } /* an involution: also pos -> rank */
/* Block k's rank, and which of that rank's blocks it is (*idx). */
static int block_owner(long q, long nb, int ranges, long k, int n, long *idx) {
  if (ranges) {
    int pos = n - 1;
    while (pos > 0 && nb * pos / n > k)
      pos--;
    if (idx)
      *idx = k - nb * pos / n;
    return rank_pos(q, pos, n);
  }
  if (idx)
    *idx = k / n;
  int pos = (int)(k % n);
  return (k / n) % 2 ? n - 1 - pos : pos;
}
/* Rank r's j-th block, and how many of nb it has. */
static long block_of(long q, long nb, int ranges, long j, int r, int n) {
  if (ranges)
    return nb * rank_pos(q, r, n) / n + j;
  return j * n + (j % 2 ? n - 1 - r : r);
}
static long block_count(long q, long nb, int ranges, int r, int n) {
  if (ranges) {
    int pos = rank_pos(q, r, n);
    return nb * (pos + 1) / n - nb * pos / n;
  }
  long f = nb / n, rem = nb % n;
  return f + ((f % 2 ? n - 1 - r : r) < rem);
}

static int grow(void **p, long *cap, long need, size_t size) {
  if (need <= *cap)
    return 0;
  long c = *cap ? *cap : 16;
  while (c < need)
    c *= 2;
  void *q = realloc(*p, (size_t)c * size);
  if (!q)
    return -1;
  *p = q;
  *cap = c;
  return 0;
}

/* Set a free slot up for the chunk [c0, c1): returns 0, or F_OOM (then the slot has no blocks). */
static int slot_setup(runner *R, slot *s, long q, long c0, long c1) {
  s->q = q, s->c0 = c0, s->c1 = c1;
  s->bs = block_size(c1 - c0, R->jobs, R->nranks);
  s->nb = (c1 - c0 + s->bs - 1) / s->bs;
  s->ranges = R->nranks > 1 && s->bs >= RANGE_BS;
  s->mine = block_count(q, s->nb, s->ranges, R->rank, R->nranks);
  s->nfail = 0, s->flags = 0, s->secs = 0, s->allfail = 0, s->allflags = 0, s->maxsecs = 0, s->bytes = 0;
  if (s->mine > s->cap) { /* more blocks: new buffers start empty */
    long cap = s->cap ? s->cap : 16;
    while (cap < s->mine)
      cap *= 2;
    sbuf *b = realloc(s->blk, (size_t)cap * sizeof *b);
    if (b) {
      memset(b + s->cap, 0, (size_t)(cap - s->cap) * sizeof *b);
      s->blk = b;
    }
    long *f = b ? realloc(s->bfail, (size_t)cap * sizeof *f) : NULL;
    if (f)
      s->bfail = f;
    int *g = f ? realloc(s->bflag, (size_t)cap * sizeof *g) : NULL;
    if (g)
      s->bflag = g, s->cap = cap;
  }
  void *l = s->len;
  if (s->cap < s->mine || grow(&l, &s->len_cap, s->nb, sizeof *s->len) != 0) {
    s->mine = 0; /* evaluates nothing, and says so */
    s->flags = F_OOM;
    return F_OOM;
  }
  s->len = l;
  return 0;
}

static void slot_free(slot *s) {
  for (long j = 0; j < s->cap; j++)
    free(s->blk[j].p);
  free(s->blk), free(s->bfail), free(s->bflag), free(s->len);
#ifdef GP_HAVE_MPI
  free(s->meta), free(s->allmeta), free(s->mc), free(s->md), free(s->bc), free(s->bd), free(s->cat.p), free(s->all);
#endif
}

/* Write iov[0..n) at offset off (pwritev, IOV_MAX at a time; partial writes continued). */
static int pwrite_iov(int fd, struct iovec *iov, long n, off_t off) {
  while (n > 0) {
    int k = n < IOV_MAX ? (int)n : IOV_MAX;
    ssize_t w = pwritev(fd, iov, k, off);
    if (w < 0) {
      if (errno == EINTR)
        continue;
      return -1;
    }
    off += w;
    while (n > 0 && (size_t)w >= iov->iov_len) {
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

/* Write this rank's part of a chunk whose control data every rank has (stage ST_READY); 0 or -1 (errno). */
static int write_slot(runner *R, slot *s) {
  void *v = R->iov;
  if (grow(&v, &R->iov_cap, s->nb + 1, sizeof *R->iov) != 0) {
    errno = ENOMEM;
    return -1;
  }
  R->iov = v;
  long n = 0;
  int rc = 0;
  if (R->mode == MODE_LOCAL) {
    for (long j = 0; j < s->mine; j++)
      if (s->blk[j].n)
        R->iov[n++] = (struct iovec){s->blk[j].p, s->blk[j].n};
    rc = write_iov(R->fd, R->iov, n);
  } else if (R->mode == MODE_PWRITE) {
    /* this rank's blocks at their offsets, runs of adjacent ones in one pwritev */
    off_t off = s->off0, run = 0;
    for (long k = 0, j = 0; k < s->nb && !rc; k++) {
      if (block_owner(s->q, s->nb, s->ranges, k, R->nranks, NULL) == R->rank) {
        if (n == 0)
          run = off;
        if (s->blk[j].n)
          R->iov[n++] = (struct iovec){s->blk[j].p, s->blk[j].n};
        j++;
      } else if (n) {
        rc = pwrite_iov(R->fd, R->iov, n, run);
        n = 0;
      }
      off += s->len[k];
    }
    if (n && !rc)
      rc = pwrite_iov(R->fd, R->iov, n, run);
  }
#ifdef GP_HAVE_MPI
  else if (R->rank == 0) { /* MODE_GATHER: rank r's j-th block follows its blocks before it */
    memset(R->cur, 0, (size_t)R->nranks * sizeof *R->cur);
    for (long k = 0; k < s->nb; k++) {
      int r = block_owner(s->q, s->nb, s->ranges, k, R->nranks, NULL);
      if (s->len[k])
        R->iov[n++] = (struct iovec){s->all + s->bd[r] + R->cur[r], (size_t)s->len[k]};
      R->cur[r] += s->len[k];
    }
    rc = write_iov(R->fd, R->iov, n);
  }
#endif
  if (!rc && R->fd_reg && sweep_now() - R->last_sync >= 1.0) {
    rc = fsync(R->fd);
    R->last_sync = sweep_now();
  }
  return rc;
}

#ifdef GP_HAVE_MPI
/* Complete a request, sleeping between tests (MPI's own wait polls a core flat out). */
static void mpi_wait_idle(runner *R, MPI_Request *r) {
  double t0 = sweep_now();
  long ns = 10000;
  for (;;) {
    int done = 0;
    MPI_Test(r, &done, MPI_STATUS_IGNORE);
    if (done)
      break;
    struct timespec d = {0, ns};
    nanosleep(&d, NULL);
    if (ns < 500000)
      ns *= 2;
  }
  R->wait_wall += sweep_now() - t0;
}
/* Let the pending collectives progress (the master thread, between its blocks). */
static void mpi_poke(runner *R) {
  for (int i = 0; i < NSLOTS; i++) {
    int done;
    if (R->s[i].stage == ST_POSTED)
      MPI_Test(&R->s[i].mreq, &done, MPI_STATUS_IGNORE);
    else if (R->s[i].stage == ST_BYTES)
      MPI_Test(&R->s[i].breq, &done, MPI_STATUS_IGNORE);
  }
}
/* Before MPI_Finalize: TCP_NODELAY on every TCP socket of the process.  Open MPI 4.1's PMIx client
 * (PMIx 4.2) talks to its server in mpirun over loopback TCP without TCP_NODELAY, and MPI_Finalize's
 * fence sends a few small messages in a row: Nagle's algorithm held them until the server's delayed
 * acknowledgement of the one before (~40 ms), 0.042 s of a 0.05 s MPI_Finalize (strace, one rank or
 * two alike).  The option changes when bytes leave, never which bytes; Open MPI's own TCP transport
 * sets it already, and a descriptor that is not a TCP socket refuses it harmlessly. */
static void mpi_sockets_nodelay(void) {
  DIR *d = opendir("/proc/self/fd"); /* the open descriptors (a getsockopt on each of 4096 took 4 ms) */
  if (!d)
    return;
  struct dirent *e;
  while ((e = readdir(d))) {
    char *end;
    long fd = strtol(e->d_name, &end, 10);
    int type = 0, dom = 0, one = 1;
    socklen_t l = sizeof type;
    if (*end || end == e->d_name || fd < 0 || fd > INT_MAX || fd == dirfd(d) ||
        getsockopt((int)fd, SOL_SOCKET, SO_TYPE, &type, &l) != 0 || type != SOCK_STREAM)
      continue;
    l = sizeof dom;
    if (getsockopt((int)fd, SOL_SOCKET, SO_DOMAIN, &dom, &l) != 0 || (dom != AF_INET && dom != AF_INET6))
      continue;
    (void)setsockopt((int)fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  }
  closedir(d);
}
static void mpi_oom(void) {
  fprintf(stderr, "growphase: error: sweep: out of memory for the ranks' control data\n");
  MPI_Abort(MPI_COMM_WORLD, 5);
}
#endif

/* The master thread writes w once per region. */
static void do_write(runner *R, slot *w, int *done, int *werr) {
  if (*done)
    return;
  *done = 1;
  double c0 = thread_cpu();
  if (w && !R->write_errno && write_slot(R, w) != 0)
    *werr = errno ? errno : EIO;
  R->write_cpu += thread_cpu() - c0;
}

/* One parallel region: every thread evaluates s's blocks (if any), the master writing w (if any) first,
 * or, on rank r of n, before its first block at or past r/n of them: the ranks' writes into one file
 * (which the kernel serialises on its inode) come at different times instead of all at once. */
static void region(runner *R, slot *w, slot *s, int *werr) {
  const sweep *sw = R->sw;
  long mine = s ? s->mine : 0, at = mine * R->rank / R->nranks;
  int wdone = 0;
  *werr = 0;
#pragma omp parallel
  {
    int tid = 0;
#ifdef _OPENMP
    tid = omp_get_thread_num();
#endif
    double c0 = thread_cpu();
#pragma omp for schedule(dynamic, 1) nowait
    for (long j = 0; j < mine; j++) {
      if (tid == 0 && j >= at)
        do_write(R, w, &wdone, werr);
      long k = block_of(s->q, s->nb, s->ranges, j, R->rank, R->nranks), i0 = s->c0 + k * s->bs,
           i1 = i0 + s->bs < s->c1 ? i0 + s->bs : s->c1;
      /* The block's buffer, failures and flags in locals, stored once at its end: adjacent blocks' sbufs
       * and counters share cache lines, and the threads updating them row by row (two evaluating
       * adjacent blocks at once) took 1.7x the serial CPU time per closed-form point with --jobs 2. */
      sbuf b = s->blk[j];
      long nfail = 0;
      int flag = 0;
      b.n = 0, b.oom = 0;
      for (long i = i0; i < i1; i++) {
        if (stop_signal) {
          flag |= F_SIGNAL; /* the chunk is not written */
          break;
        }
        nfail += eval_row(sw, i, &b);
      }
      if (b.oom)
        flag |= F_OOM;
      s->blk[j] = b, s->bfail[j] = nfail, s->bflag[j] = flag;
#ifdef GP_HAVE_MPI
      if (R->polling && tid == 0)
        mpi_poke(R);
#endif
    }
    if (tid == 0)
      do_write(R, w, &wdone, werr); /* if the master took no block at or past `at` */
    if (tid < R->jobs)
      R->rbusy[tid] = thread_cpu() - c0;
  }
  double most = 0;
  for (int t = 0; t < R->jobs; t++) {
    R->busy[t] += R->rbusy[t];
    most = R->rbusy[t] > most ? R->rbusy[t] : most;
    R->rbusy[t] = 0;
  }
  R->crit += most;
  if (s) {
    for (long j = 0; j < mine; j++)
      s->nfail += s->bfail[j], s->flags |= s->bflag[j];
    s->secs = most; /* CPU, not wall: on a loaded machine wall time would keep the chunks small */
  }
}

/* The chunk's control data to every rank: at once with one rank, else posted (ST_POSTED). */
static void exchange_post(runner *R, slot *s) {
  if (R->nranks == 1) {
    s->bytes = 0;
    for (long k = 0; k < s->nb; k++)
      s->bytes += s->len[k] = k < s->mine ? (long)s->blk[k].n : 0;
    s->allfail = s->nfail, s->allflags = s->flags, s->maxsecs = s->secs;
    s->stage = ST_READY;
    return;
  }
#ifdef GP_HAVE_MPI
  int n = R->nranks;
  void *m = s->meta, *am = s->allmeta;
  if (grow(&m, &s->meta_cap, s->mine + 3, sizeof *s->meta) ||
      grow(&am, &s->allmeta_cap, s->nb + 3L * n, sizeof *s->allmeta))
    mpi_oom();
  s->meta = m, s->allmeta = am;
  if (!s->mc && (!(s->mc = malloc((size_t)n * sizeof *s->mc)) || !(s->md = malloc((size_t)n * sizeof *s->md)) ||
                 !(s->bc = malloc((size_t)n * sizeof *s->bc)) || !(s->bd = malloc((size_t)n * sizeof *s->bd))))
    mpi_oom();
  for (long j = 0; j < s->mine; j++)
    s->meta[j] = (long)s->blk[j].n;
  s->meta[s->mine] = s->nfail;
  s->meta[s->mine + 1] = s->flags;
  s->meta[s->mine + 2] = (long)(1e6 * s->secs);
  for (int r = 0, d = 0; r < n; r++) {
    s->mc[r] = (int)block_count(s->q, s->nb, s->ranges, r, n) + 3;
    s->md[r] = d;
    d += s->mc[r];
  }
  MPI_Iallgatherv(s->meta, (int)s->mine + 3, MPI_LONG, s->allmeta, s->mc, s->md, MPI_LONG, MPI_COMM_WORLD, &s->mreq);
  s->stage = ST_POSTED;
#endif
}

#ifdef GP_HAVE_MPI
/* Complete the control data; in MODE_GATHER post the gather of the bytes of a chunk to be written. */
static void exchange_finish(runner *R, slot *s, long stop_at, long iter) {
  int n = R->nranks;
  mpi_wait_idle(R, &s->mreq);
  s->allfail = 0, s->allflags = 0, s->maxsecs = 0, s->bytes = 0;
  for (int r = 0; r < n; r++) {
    const long *m = s->allmeta + s->md[r];
    int c = s->mc[r] - 3;
    s->allfail += m[c];
    s->allflags |= (int)m[c + 1];
    if (1e-6 * (double)m[c + 2] > s->maxsecs)
      s->maxsecs = 1e-6 * (double)m[c + 2];
  }
  for (long k = 0; k < s->nb; k++) {
    long idx;
    int r = block_owner(s->q, s->nb, s->ranges, k, n, &idx);
    s->bytes += s->len[k] = s->allmeta[s->md[r] + idx];
  }
  if (R->mode == MODE_PWRITE) {
    s->off0 = R->next_off;
    R->next_off += s->bytes;
  }
  if (R->mode != MODE_GATHER || s->allflags || s->q >= stop_at) {
    s->stage = ST_READY;
    return;
  }
  s->cat.n = 0;
  for (long j = 0; j < s->mine; j++)
    sb_put(&s->cat, s->blk[j].p ? s->blk[j].p : "", s->blk[j].n);
  if (s->cat.oom)
    mpi_oom();
  if (R->rank == 0) {
    long tot = 0;
    for (int r = 0; r < n; r++) {
      long b = 0;
      for (int j = 0; j < s->mc[r] - 3; j++)
        b += s->allmeta[s->md[r] + j];
      s->bc[r] = (int)b, s->bd[r] = (int)tot;
      tot += b;
    }
    if (tot + 1 > (long)s->all_cap) {
      free(s->all);
      s->all_cap = (size_t)tot + 1;
      if (!(s->all = malloc(s->all_cap)))
        mpi_oom();
    }
  }
  MPI_Igatherv(s->cat.p ? s->cat.p : "", (int)s->cat.n, MPI_CHAR, s->all, s->bc, s->bd, MPI_CHAR, 0, MPI_COMM_WORLD,
               &s->breq);
  s->bytes_iter = iter;
  s->stage = ST_BYTES;
}
#endif

typedef struct run_result {
  long failed;  /* rows with status failed, written */
  int flags;    /* F_* of any rank */
  int io_errno; /* this rank's failed write */
} run_result;

/* Run the sweep from point start; rank 0's progress in prog. */
static void run_sweep(runner *R, long start, cli_progress *prog, run_result *res) {
  const sweep *sw = R->sw;
  long stop_at = LONG_MAX, next_write = 0, nq = 0, c_next = start, iter = 0;
  long chunk = 8L * R->jobs * R->nranks;
  /* The most points in a chunk: 2^16 for one rank (below).  A rank of several holds three chunks at
   * once (one computed, one whose control data are in flight, one written) where one process holds two,
   * so with 2^16 each of two ranks held 3/4 of the serial run's rows in its buffers rather than half,
   * and first touching them costs: ~8.6 us per page here (a VM; 6,300 page faults per rank of two
   * against 8,100 for one, 3,000,000 two_part points).  Several ranks: 2/3 of 2^17, the ranks' rows
   * in flight together as many as one process's. */
  long cap = R->nranks > 1 ? (1L << 17) / 3 : 1L << 16;
  double last_secs = 1.0; /* the latest chunk's maxsecs that every rank knows */
  memset(res, 0, sizeof *res);
  for (;; iter++) {
    slot *w = NULL, *s = NULL;
    for (int i = 0; i < NSLOTS; i++)
      if (R->s[i].stage == ST_READY && R->s[i].q == next_write && R->s[i].q < stop_at)
        w = &R->s[i];
    if (stop_at == LONG_MAX && c_next < sw->total) {
      /* Chunks grow (doubling, up to 2^16 points: ~14 MB of closed-form rows, which are still in cache
       * when they are written; 2^18 took 1.68x rather than 1.89x serial CPU on the critical path with
       * --jobs 2, and more with 2 ranks) until one takes ~0.1 s of CPU time on the busiest
       * thread of the slowest rank: cheap points are not throttled by a parallel region and a collective
       * per handful of rows, while an interruption still loses only a few tenths of a second of work
       * (more on a loaded machine).  2^14 took 10-11% less CPU per point on two free cores (1,000,000
       * two_part points: serial 0.826 against 0.920 s, --jobs 2's critical path 0.411 against 0.463 s),
       * but 4x the regions, and at each region's end libgomp's idle thread spins (~9 ms here) before it
       * sleeps: on a loaded machine that took the session's own CPU share (3.71 against 2.45 CPU s for
       * 3,000,000 points with --jobs 2, load 17).  The chunk size does not change the file. */
      if (c_next > start && last_secs < 0.1 && chunk < cap)
        chunk = R->nranks > 1 && 2 * chunk > cap ? cap : 2 * chunk;
      for (int i = 0; i < NSLOTS && !s; i++)
        if (R->s[i].stage == ST_FREE)
          s = &R->s[i];
      if (s) {
        long c1 = c_next + chunk < sw->total ? c_next + chunk : sw->total;
        if (slot_setup(R, s, nq++, c_next, c1) != 0 && R->nranks > 1) {
#ifdef GP_HAVE_MPI
          mpi_oom(); /* the other ranks expect this rank's block counts */
#endif
        }
        c_next = c1;
      }
    }
    int pending = 0;
    for (int i = 0; i < NSLOTS; i++)
      pending |= R->s[i].stage == ST_POSTED || R->s[i].stage == ST_BYTES;
    if (!w && !s && !pending)
      break;
    int werr = 0;
    region(R, w, s, &werr);
    if (w) {
      if (werr && !R->write_errno)
        R->write_errno = werr;
      if (!werr && !R->write_errno) {
        res->failed += w->allfail;
        if (prog->on)
          cli_progress_count(prog, w->c1 - w->c0);
      }
      w->stage = ST_FREE;
      next_write++;
    }
    /* every slot not written (stop_at) is dropped once its collectives are complete */
    for (int i = 0; i < NSLOTS; i++)
      if (R->s[i].stage == ST_READY && R->s[i].q >= stop_at)
        R->s[i].stage = ST_FREE;
    if (s) {
      if (R->write_errno)
        s->flags |= F_IO;
      exchange_post(R, s);
    }
#ifdef GP_HAVE_MPI
    /* gathers posted an iteration ago, then the control data of every chunk but the one just posted
     * (all of them once nothing more is computed), in chunk order */
    for (long q = next_write; q < nq; q++)
      for (int i = 0; i < NSLOTS; i++) {
        slot *t = &R->s[i];
        if (t->q != q || t->stage == ST_FREE || t->stage == ST_READY)
          continue;
        if (t->stage == ST_BYTES && (t->bytes_iter < iter || !s)) {
          mpi_wait_idle(R, &t->breq);
          t->stage = ST_READY;
        } else if (t->stage == ST_POSTED && t != s) {
          exchange_finish(R, t, stop_at, iter);
          if (t->allflags && q < stop_at)
            stop_at = q;
          last_secs = t->maxsecs;
          res->flags |= t->allflags;
        }
      }
#endif
    if (s && s->stage == ST_READY) { /* one rank: known at once */
      if (s->allflags && s->q < stop_at)
        stop_at = s->q;
      last_secs = s->maxsecs;
      res->flags |= s->allflags;
    }
    if (R->write_errno && R->nranks == 1 && nq < stop_at)
      stop_at = nq;
  }
  if (stop_at == LONG_MAX && (c_next < sw->total || next_write < nq))
    res->flags |= F_STALL; /* cannot happen (a chunk needs at most 4 of the NSLOTS slots); said if it does */
  if (R->fd_reg && !R->write_errno && fsync(R->fd) != 0)
    R->write_errno = errno;
#ifdef GP_HAVE_MPI
  if (R->nranks > 1) { /* whether any rank's write failed (its last chunks were not in any control data) */
    int mine = R->write_errno ? F_IO : 0, any = 0;
    MPI_Request rq;
    MPI_Iallreduce(&mine, &any, 1, MPI_INT, MPI_BOR, MPI_COMM_WORLD, &rq);
    mpi_wait_idle(R, &rq);
    res->flags |= any;
  }
#endif
  res->io_errno = R->write_errno;
}

#ifdef GP_HAVE_MPI
/* MODE_PWRITE when rank 0 writes a regular file that every rank opens, on rank 0's host, as the same
 * file (device and inode); else MODE_GATHER (standard output, or ranks on other hosts, where the same
 * path may be another file or a network file system's cache). */
static void mpi_choose_mode(runner *R, const char *path) {
  long info[4] = {0, 0, 0, 0}; /* regular, device, inode, where the data start */
  char p[4200] = "", host[MPI_MAX_PROCESSOR_NAME + 1] = "", host0[MPI_MAX_PROCESSOR_NAME + 1] = "";
  int hl = 0;
  MPI_Get_processor_name(host, &hl);
  struct stat st;
  if (R->rank == 0) {
    if (path && fstat(R->fd, &st) == 0 && S_ISREG(st.st_mode) && strlen(path) < sizeof p) {
      info[0] = 1, info[1] = (long)st.st_dev, info[2] = (long)st.st_ino, info[3] = (long)R->next_off;
      snprintf(p, sizeof p, "%s", path);
    }
    memcpy(host0, host, sizeof host0);
  }
  MPI_Bcast(info, 4, MPI_LONG, 0, MPI_COMM_WORLD);
  MPI_Bcast(p, (int)sizeof p, MPI_CHAR, 0, MPI_COMM_WORLD);
  MPI_Bcast(host0, (int)sizeof host0, MPI_CHAR, 0, MPI_COMM_WORLD);
  int ok = (int)info[0];
  if (ok && R->rank != 0) {
    R->fd = strcmp(host, host0) == 0 ? open(p, O_WRONLY) : -1;
    ok = R->fd >= 0 && fstat(R->fd, &st) == 0 && (long)st.st_dev == info[1] && (long)st.st_ino == info[2];
  }
  int all = 0;
  MPI_Allreduce(&ok, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (all) {
    R->mode = MODE_PWRITE;
    R->next_off = (off_t)info[3];
    R->fd_reg = 1;
  } else {
    R->mode = MODE_GATHER;
    if (R->rank != 0 && R->fd >= 0)
      close(R->fd);
    if (R->rank != 0)
      R->fd = -1, R->fd_reg = 0;
  }
}
#endif

/* The method options a quantity may take (gp_quantity.h), each applying to the
 * quantities whose mask has its bit (filled in from the quantity table). */
static const char *const solver_words[] = {"auto", "dense", "arpack", "exact", NULL};
static const char *const family_words[] = {"cosine", "poly", NULL};
static const char *const scheme_words[] = {"paper", "accurate", NULL};
static const char *const integrator_words[] = {"auto", "rk8pd", "ark4", "arkode", NULL};

int cmd_sweep(int argc, char **argv) {
  double t_start = sweep_now(), t_init = 0; /* GROWPHASE_SWEEP_STATS: the phases' wall seconds */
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

  int rank = 0, nranks = 1, provided = 0;
#ifdef GP_HAVE_MPI
  int inited = 0;
  MPI_Initialized(&inited);
  if (!inited) {
    /* Open MPI 4.1 picks its point-to-point layer (pml) by opening every one it has, cm with the psm,
     * psm2 and ofi transports and ucx among them, each probing for fabric hardware: ~0.2 s of MPI_Init
     * on a machine without any (0.28 -> 0.07 s, two ranks, Open MPI 4.1.4). A sweep exchanges a few
     * rows of results per chunk, which ob1 (shared memory within a node, TCP between nodes) carries
     * well, so default to it; a pml the user chose (OMPI_MCA_pml set, e.g. =ucx) is kept. Other MPIs
     * ignore the variable. */
    setenv("OMPI_MCA_pml", "ob1", 0);
    /* PMIx (the client in this process): its job data in a hash table here rather than the shared-memory
     * store, which mpirun's PMIx server built for the first client by touching two 4 MB segments
     * (~10 ms each, at ~8.6 us a page fault in this VM) while MPI_Init waited for the reply.  A sweep's
     * few ranks read little job data; a user's PMIX_MCA_gds is kept. */
    setenv("PMIX_MCA_gds", "hash", 0);
    t_init = sweep_now();
    MPI_Init_thread(NULL, NULL, MPI_THREAD_FUNNELED, &provided); /* MPI from the main (master) thread only */
  } else
    MPI_Query_thread(&provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &nranks);
  t_init = t_init > 0 ? sweep_now() - t_init : 0;
  if (nranks > 1 && rank != 0)
    out = NULL; /* only rank 0 writes */
#endif
  (void)rank, (void)provided;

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
    mpi_sockets_nodelay();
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
  cpu_set_t cpus;
  if (rank == 0 && jobs > 1 && sched_getaffinity(0, sizeof cpus, &cpus) == 0 && CPU_COUNT(&cpus) < jobs)
    fprintf(stderr,
            "growphase: note: this process may run on %d core(s), fewer than --jobs %d: the threads share them%s\n",
            CPU_COUNT(&cpus), jobs,
            nranks > 1 || getenv("OMPI_COMM_WORLD_SIZE")
                ? " (mpirun binds each rank to a core: add --bind-to none, or --map-by slot:PE=J)"
                : "");
#else
  if (jobs > 1)
    fprintf(stderr, "growphase: note: built without OpenMP; --jobs %d runs serially\n", jobs);
#endif
  cli_progress prog; /* points done of n on a terminal's stderr (progress.h), not over rows on a terminal's stdout */
  cli_progress_begin(&prog, "sweep", "points", sw.total);
  prog.on = prog.on && rank == 0 && (out || !isatty(STDOUT_FILENO));
  prog.done = start;
  runner R;
  memset(&R, 0, sizeof R);
  R.sw = &sw, R.jobs = jobs, R.rank = rank, R.nranks = nranks, R.fd = rank == 0 ? fd : -1, R.mode = MODE_LOCAL;
  R.busy = calloc((size_t)jobs, sizeof *R.busy);
  R.rbusy = calloc((size_t)jobs, sizeof *R.rbusy);
  R.cur = calloc((size_t)nranks, sizeof *R.cur);
  R.last_sync = sweep_now();
  struct stat fst;
  if (rank == 0 && fstat(fd, &fst) == 0 && S_ISREG(fst.st_mode)) {
    R.fd_reg = 1; /* fsync'ed; a pipe or a terminal is not */
    R.next_off = lseek(fd, 0, SEEK_CUR);
  }
  if (!R.busy || !R.rbusy || !R.cur)
    return cli_fail(gp_error(GP_ENOMEM, "sweep: out of memory"));
#ifdef GP_HAVE_MPI
  if (nranks > 1) {
    R.polling = provided >= MPI_THREAD_FUNNELED;
    mpi_choose_mode(&R, out);
  }
#endif
  double loop_t0 = sweep_now();
  run_result res;
  run_sweep(&R, start, &prog, &res);
  double t_loop1 = sweep_now();
  cli_progress_end(&prog);
  char stats[1536] = "";                 /* printed after MPI_Finalize, whose time it includes */
  if (getenv("GROWPHASE_SWEEP_STATS")) { /* bench/bench_sweep.sh: each thread's busy CPU time, per rank */
    char busy[1024] = "";
    size_t bo = 0;
    for (int t = 0; t < jobs && bo + 24 < sizeof busy; t++)
      bo += (size_t)snprintf(busy + bo, sizeof busy - bo, "%s%.4f", t ? "," : "", R.busy[t]);
    snprintf(stats, sizeof stats,
             "growphase: sweep stats: rank=%d nranks=%d jobs=%d mode=%s loop_wall=%.4f wait_wall=%.4f "
             "write_cpu=%.4f crit_cpu=%.4f busy_cpu=%s init_wall=%.4f setup_wall=%.4f",
             rank, nranks, jobs,
             R.mode == MODE_LOCAL    ? "local"
             : R.mode == MODE_PWRITE ? "pwrite"
                                     : "gather",
             t_loop1 - loop_t0, R.wait_wall, R.write_cpu, R.crit, busy, t_init, loop_t0 - t_start - t_init);
  }
  for (int i = 0; i < NSLOTS; i++)
    slot_free(&R.s[i]);
  free(R.iov), free(R.busy), free(R.rbusy), free(R.cur);
  long failed = res.failed;
  if ((res.flags & F_SIGNAL) && !stop_signal)
    stop_signal = SIGTERM; /* another rank was signalled */
  int io_error = res.io_errno || (res.flags & F_IO) ? 1 : (res.flags & F_OOM) ? 2 : (res.flags & F_STALL) ? 3 : 0;
#ifdef GP_HAVE_MPI
  if (rank != 0 && R.fd >= 0)
    close(R.fd);
  mpi_sockets_nodelay();
  MPI_Finalize();
#endif
  if (stats[0]) /* finalize_wall: from the loop's end, MPI_Finalize included */
    fprintf(stderr, "%s finalize_wall=%.4f\n", stats, sweep_now() - t_loop1);
  if (rank != 0)
    return stop_signal ? 128 + (int)stop_signal : 0;
  if (out && close(fd) != 0 && !io_error) {
    io_error = 1;
    res.io_errno = errno;
  }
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
    return cli_fail(gp_error(GP_EIO, "sweep: write to %s failed: %s", out ? out : "stdout",
                             res.io_errno ? strerror(res.io_errno) : "on another rank"));
  if (io_error == 2)
    return cli_fail(gp_error(GP_ENOMEM, "sweep: out of memory"));
  if (io_error == 3)
    return cli_fail(gp_error(GP_EIO, "sweep: internal error: the chunk pipeline stopped before the last point"));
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
