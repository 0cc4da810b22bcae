/*
 * cmd_sweep.c - `growphase sweep SCENE --vary name=FROM:TO:COUNT[:log] [--vary ...]
 *               --quantity Q [name=value ...] [--out FILE.csv] [--resume] [--jobs J]`
 *
 * A grid over one or two parameters of any quantity of the `eval` table,
 * evaluated in parallel with OpenMP and written as CSV with a header row, in
 * grid order whatever the number of threads.  Rows are written whole (one
 * write(2) each) and the file is fsync'ed after every chunk, so an
 * interrupted sweep leaves only whole rows; --resume drops a partial last
 * line, checks the header and continues after the last whole row.  A point
 * that fails becomes a row with status "failed" and the message, never an
 * invented value.  Quantities flagged GP_QUANTITY_SERIAL (ARPACK is not
 * reentrant) are evaluated under one critical section.
 *
 * Built with -DGP_MPI=ON and launched as `mpirun -np K growphase sweep ...`,
 * the points of each chunk are dealt round-robin to the ranks (each still
 * using its OpenMP threads), gathered to rank 0 and written there in grid
 * order: the file is the serial one, row for row.
 */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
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

/* Evaluate point i into a freshly allocated CSV row (with newline). */
static char *eval_row(const sweep *sw, long i) {
  gp_params p;
  double vals[2];
  point_params(sw, i, &p, vals);
  gp_result r;
  gp_result_init(&r, sw->q->name);
  int st = GP_OK;
  for (int a = 0; a < sw->nax && !st; a++)
    st = gp_params_set_value(&p, sw->ax[a].id, vals[a]);
  if (!st) {
    if (sw->q->flags & GP_QUANTITY_SERIAL) {
#pragma omp critical(gp_serial_quantity)
      st = gp_quantity_eval(sw->q, &p, &sw->qo, &r);
    } else
      st = gp_quantity_eval(sw->q, &p, &sw->qo, &r);
  }
  size_t cap = 256 + (size_t)sw->ncols * 40;
  char *row = malloc(cap), buf[600];
  if (!row)
    return NULL;
  size_t off = 0;
  for (int a = 0; a < sw->nax; a++) {
    cli_num(buf, sizeof buf, vals[a]);
    off += (size_t)snprintf(row + off, cap - off, "%s,", buf);
  }
  off += (size_t)snprintf(row + off, cap - off, "%s", st ? "failed" : "ok");
  for (int c = 0; c < sw->ncols; c++) {
    const gp_out *o = st ? NULL : gp_result_get(&r, sw->cols[c]);
    buf[0] = '\0';
    if (o && o->kind == GP_OUT_NUM)
      cli_num(buf, sizeof buf, o->num);
    else if (o && o->kind == GP_OUT_WORD)
      snprintf(buf, sizeof buf, "%s", o->word);
    else if (o && o->kind == GP_OUT_BOOL)
      snprintf(buf, sizeof buf, "%s", o->b ? "true" : "false");
    off += (size_t)snprintf(row + off, cap - off, ",%s", buf);
  }
  char msg[700] = "";
  if (st) {
    char full[600];
    snprintf(full, sizeof full, "%s: %s", gp_status_name(st), gp_last_error());
    csv_text(msg, sizeof msg, full);
  }
  if (off + strlen(msg) + 3 > cap) {
    char *bigger = realloc(row, off + strlen(msg) + 3);
    if (!bigger) {
      free(row);
      gp_result_clear(&r);
      return NULL;
    }
    row = bigger;
    cap = off + strlen(msg) + 3;
  }
  snprintf(row + off, cap - off, ",%s\n", msg);
  gp_result_clear(&r);
  return row;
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
    good_end = ftell(f);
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

#ifdef GP_HAVE_MPI
/* Evaluate the points c0..c1-1 dealt round-robin over the ranks and gather
 * them on rank 0 into rows[] in grid order.  0 on success. */
static int mpi_chunk(const sweep *sw, long c0, long c1, int rank, int nranks, char **rows) {
  long mine = 0;
  for (long i = c0 + rank; i < c1; i += nranks)
    mine++;
  char **loc = calloc((size_t)(mine ? mine : 1), sizeof *loc);
  int bad = loc == NULL;
#pragma omp parallel for schedule(dynamic, 1)
  for (long k = 0; k < mine; k++)
    if (loc)
      loc[k] = eval_row(sw, c0 + rank + k * nranks);
  size_t len = 0;
  for (long k = 0; k < mine; k++)
    len += loc[k] ? strlen(loc[k]) : 0;
  char *buf = malloc(len + 1);
  size_t off = 0;
  for (long k = 0; k < mine; k++) {
    if (!loc[k])
      bad = 1;
    else if (buf) {
      memcpy(buf + off, loc[k], strlen(loc[k]));
      off += strlen(loc[k]);
    }
    free(loc[k]);
  }
  free(loc);
  if (!buf)
    bad = 1;
  int n = (int)off, *counts = NULL, *displs = NULL;
  char *all = NULL;
  if (rank == 0) {
    counts = calloc((size_t)nranks, sizeof *counts);
    displs = calloc((size_t)nranks, sizeof *displs);
  }
  MPI_Gather(&n, 1, MPI_INT, counts, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (rank == 0) {
    long tot = 0;
    for (int r = 0; r < nranks; r++) {
      displs[r] = (int)tot;
      tot += counts[r];
    }
    all = malloc((size_t)tot + 1);
  }
  MPI_Gatherv(buf, n, MPI_CHAR, all, counts, displs, MPI_CHAR, 0, MPI_COMM_WORLD);
  free(buf);
  int anybad = 0;
  MPI_Reduce(&bad, &anybad, 1, MPI_INT, MPI_MAX, 0, MPI_COMM_WORLD);
  if (rank == 0) {
    /* rank r's rows are points c0 + r, c0 + r + nranks, ... in order */
    for (int r = 0; r < nranks && all; r++) {
      char *p = all + displs[r], *end = p + counts[r];
      for (long i = c0 + r; i < c1 && p < end; i += nranks) {
        char *nl = memchr(p, '\n', (size_t)(end - p));
        size_t l = nl ? (size_t)(nl - p) + 1 : (size_t)(end - p);
        rows[i - c0] = malloc(l + 1);
        if (rows[i - c0]) {
          memcpy(rows[i - c0], p, l);
          rows[i - c0][l] = '\0';
        }
        p += l;
      }
    }
    free(all);
    free(counts);
    free(displs);
  }
  return anybad;
}
#endif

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
        if (r.out[k].kind != GP_OUT_ARRAY)
          snprintf(sw.cols[sw.ncols++], GP_NAME_MAX, "%s", r.out[k].name);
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
  long chunk = 8L * jobs;
  char **rows = calloc((size_t)chunk, sizeof *rows);
  if (!rows)
    return cli_fail(gp_error(GP_ENOMEM, "sweep: out of memory"));
  long failed = 0;
  int io_error = 0;
  double last_chunk_seconds = 1.0;
  long rows_cap = chunk;
  for (long c0 = start; c0 < sw.total; c0 += chunk) {
    /* Chunks grow (doubling, up to 65536 points) until one takes ~0.1 s: cheap closed forms are
     * not throttled by a parallel region and an fsync per handful of rows, while an interruption
     * still loses at most ~0.1 s of work.  The chunk size does not change the file. */
    if (c0 > start && last_chunk_seconds < 0.05 && chunk < 65536)
      chunk *= 2;
#ifdef GP_HAVE_MPI
    if (nranks > 1) /* every rank must use the same chunk: rank 0's */
      MPI_Bcast(&chunk, 1, MPI_LONG, 0, MPI_COMM_WORLD);
#endif
    if (chunk > rows_cap) {
      char **bigger = realloc(rows, (size_t)chunk * sizeof *rows);
      if (!bigger) {
        io_error = 2;
        chunk = rows_cap;
      } else {
        rows = bigger;
        memset(rows + rows_cap, 0, (size_t)(chunk - rows_cap) * sizeof *rows);
        rows_cap = chunk;
      }
    }
    double chunk_t0 = sweep_now();
    long c1 = c0 + chunk < sw.total ? c0 + chunk : sw.total;
    if (nranks == 1 && (stop_signal || io_error))
      break;
#ifdef GP_HAVE_MPI
    if (nranks > 1) {
      /* rank 0 decides for everyone, so that no rank waits for a gather that never comes */
      int halt = (stop_signal ? 1 : 0) | (io_error ? 2 : 0);
      MPI_Bcast(&halt, 1, MPI_INT, 0, MPI_COMM_WORLD);
      if (halt) {
        if ((halt & 1) && !stop_signal)
          stop_signal = SIGTERM;
        break;
      }
      if (mpi_chunk(&sw, c0, c1, rank, nranks, rows) != 0)
        io_error = 2;
      if (rank != 0)
        continue;
    } else
#endif
    {
#pragma omp parallel for schedule(dynamic, 1)
      for (long i = c0; i < c1; i++) {
        rows[i - c0] = stop_signal ? NULL : eval_row(&sw, i);
        if (prog.on)
          cli_progress_count(&prog, 1);
      }
    }
    /* the chunk's rows, in grid order, in one write; none of them once a signal has come */
    size_t blen = 0;
    for (long i = c0; i < c1; i++)
      blen += rows[i - c0] ? strlen(rows[i - c0]) : 0;
    char *batch = malloc(blen + 1);
    size_t boff = 0;
    if (!batch)
      io_error = 2;
    for (long i = c0; i < c1; i++) {
      char *rw = rows[i - c0];
      rows[i - c0] = NULL;
      if (!rw || stop_signal) {
        free(rw);
        if (!stop_signal)
          io_error = 2;
        continue;
      }
      if (strstr(rw, ",failed,"))
        failed++;
      if (batch) {
        size_t l = strlen(rw);
        memcpy(batch + boff, rw, l);
        boff += l;
      }
      free(rw);
    }
    if (batch) {
      batch[boff] = '\0';
      if (!io_error && !stop_signal && write_all(fd, batch) != 0)
        io_error = 1;
      free(batch);
    }
    if (out && fsync(fd) != 0)
      io_error = 1;
    last_chunk_seconds = sweep_now() - chunk_t0;
    if (prog.on && nranks > 1)
      cli_progress_count(&prog, c1 - c0);
  }
  cli_progress_end(&prog);
  free(rows);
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
