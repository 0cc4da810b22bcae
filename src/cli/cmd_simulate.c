/*
 * cmd_simulate.c - `growphase simulate`: the full nonlinear model integrated in
 * time on a material mesh (src/stepper/), rows of L(t) as CSV, field snapshots,
 * and a summary (regime, fitted rates, cost) as a table or JSON.
 *
 * An optional SCENE (a .ini path or a reference scene name, found as by
 * `growphase run`: cli_load_scene) gives the starting parameters; name=value
 * arguments then override them, and --t-end defaults to the scene's
 * [questions] t_end.  Without a scene the parameters start from the defaults
 * and --t-end is required.
 */
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "ncout.h"
#include "growphase/gp_closed.h"
#include "growphase/gp_model.h"
#include "growphase/gp_scene.h"
#include "growphase/gp_status.h"
#include "growphase/gp_stepper.h"
#include "opts.h"
#include "progress.h"

typedef struct fields_writer {
  cli_atomic a;
  cli_nc_fields *nc; /* --fields FILE.nc: netCDF-4 instead of CSV */
  int open;
  int to_stdout; /* --fields -: the snapshots go to standard output */
  int two;
  double *x, *u, *v, *rho;
  int cap;
  int nc_status; /* the netCDF writer's failure, if it stopped the run, and its message */
  char nc_msg[1024];
} fields_writer;

static int write_fields_header(FILE *f) { return fprintf(f, "t,node,x,u,v,rho\n") < 0; }

/* SIGINT/SIGTERM: the run stops at the next output time; the files then hold
 * the trajectory up to there (whole rows, written atomically) and the exit
 * status is 128 + the signal. */
static volatile sig_atomic_t sim_signal;
static void on_sim_signal(int sig) { sim_signal = sig; }
static int snapshot(gp_stepper *s, double t, void *ud);
static int snapshot_or_signal(gp_stepper *s, double t, void *ud) {
  if (sim_signal)
    return 1;
  fields_writer *w = ud;
  return w->open ? snapshot(s, t, ud) : 0;
}

static int snapshot(gp_stepper *s, double t, void *ud) {
  fields_writer *w = ud;
  FILE *f = w->a.f;
  if (!s && w->nc) /* a new mesh level of the accurate scheme: start the file again */
    return cli_nc_fields_restart(w->nc) != GP_OK;
  if (!s) { /* a new mesh level of the accurate scheme: start the file again */
    fflush(f);
    if (ftruncate(fileno(f), 0) != 0)
      return 1;
    rewind(f);
    return write_fields_header(f);
  }
  gp_stepper_state st;
  if (gp_stepper_get(s, &st))
    return 1;
  if (st.nodes > w->cap) {
    int cap = 2 * st.nodes;
    double *p[4];
    double **q[4] = {&w->x, &w->u, &w->v, &w->rho};
    for (int k = 0; k < 4; k++) {
      p[k] = realloc(*q[k], (size_t)cap * sizeof(double));
      if (!p[k])
        return 1;
      *q[k] = p[k];
    }
    w->cap = cap;
  }
  int n;
  if (gp_stepper_fields(s, w->x, w->u, w->v, w->rho, &n))
    return 1;
  if (w->nc) {
    int e = cli_nc_fields_append(w->nc, t, n, w->x, w->u, w->v, isnan(w->rho[0]) ? NULL : w->rho);
    if (e && !w->nc_status) {
      w->nc_status = e;
      snprintf(w->nc_msg, sizeof w->nc_msg, "%s", gp_last_error());
    }
    return e != GP_OK;
  }
  char bt[32], b1[32], b2[32], b3[32], b4[32];
  cli_num(bt, sizeof bt, t);
  for (int i = 0; i < n; i++) {
    cli_num(b1, sizeof b1, w->x[i]);
    cli_num(b2, sizeof b2, w->u[i]);
    cli_num(b3, sizeof b3, w->v[i]);
    if (isnan(w->rho[i]))
      snprintf(b4, sizeof b4, "%s", "");
    else
      cli_num(b4, sizeof b4, w->rho[i]);
    if (fprintf(f, "%s,%d,%s,%s,%s,%s\n", bt, i, b1, b2, b3, b4) < 0)
      return 1;
  }
  return 0;
}

static void fields_abort(fields_writer *w) {
  if (w->nc)
    cli_nc_fields_abort(w->nc);
  else if (!w->to_stdout)
    cli_atomic_abort(&w->a);
  w->nc = NULL;
  w->open = 0;
}

static int write_rows(FILE *f, const gp_stepper_traj *tr, int two, int accurate) {
  fprintf(f, "t,L,dLdt%s%s\n", two ? ",L_l,L_r" : "", accurate ? ",L_err" : "");
  char b[5][32];
  for (size_t i = 0; i < tr->n; i++) {
    cli_num(b[0], 32, tr->t[i]);
    cli_num(b[1], 32, tr->L[i]);
    cli_num(b[2], 32, tr->dLdt[i]);
    fprintf(f, "%s,%s,%s", b[0], b[1], b[2]);
    if (two) {
      cli_num(b[3], 32, tr->L_l[i]);
      cli_num(b[4], 32, tr->L_r[i]);
      fprintf(f, ",%s,%s", b[3], b[4]);
    }
    if (accurate) {
      if (isnan(tr->L_err[i]))
        fprintf(f, ",");
      else {
        cli_num(b[0], 32, tr->L_err[i]);
        fprintf(f, ",%s", b[0]);
      }
    }
    fprintf(f, "\n");
  }
  return ferror(f) ? gp_error(GP_EIO, "writing the rows failed") : GP_OK;
}

static const char *const scheme_words[] = {"paper", "accurate", NULL};
static const char *const integrator_words[] = {"auto", "rk8pd", "ark4", "arkode", NULL};
static const char *const mesh_words[] = {"auto", "uniform", "adaptive", "split", "ends", NULL};

int cmd_simulate(int argc, char **argv) {
  gp_stepper_opts o;
  gp_stepper_opts_init(&o);
  const char *out = NULL, *fields = NULL;
  int json = 0, scheme = (int)o.scheme, integrator = (int)o.integrator, mesh = (int)o.mesh;
  gp_params p;
  gp_params_init(&p);
  cli_opt opts[] = {
      {.name = "t-end",
       .kind = CLI_DOUBLE,
       .dst = &o.t_end,
       .metavar = "T",
       .def = "the scene's [questions] t_end (without a scene: required)",
       .help = "end time",
       .lo = 0,
       .lo_open = 1,
       .hi = INFINITY},
      {.name = "scheme",
       .kind = CLI_ENUM,
       .dst = &scheme,
       .words = scheme_words,
       .def = "paper",
       .help = "paper: forward Euler at the paper's dt, dx; accurate: adaptive in time, mesh halved to --tol"},
      {.name = "dt",
       .kind = CLI_DOUBLE,
       .dst = &o.dt,
       .metavar = "DT",
       .def = "1e-2 tau",
       .help = "time step of the paper scheme",
       .lo = 0,
       .lo_open = 1,
       .hi = INFINITY,
       .cond = {{"scheme", 0x1u}},
       .why = "the accurate scheme chooses its steps from --tol"},
      {.name = "dx",
       .kind = CLI_DOUBLE,
       .dst = &o.dx,
       .metavar = "DX",
       .def = "5e-2 ell (paper), from --tol (accurate)",
       .help = "largest current element length",
       .lo = 0,
       .lo_open = 1,
       .hi = INFINITY},
      {.name = "tol",
       .kind = CLI_DOUBLE,
       .dst = &o.tol,
       .metavar = "TOL",
       .def = "1e-6 L0",
       .help = "target absolute error in L(t) of the accurate scheme",
       .lo = 0,
       .lo_open = 1,
       .hi = INFINITY,
       .cond = {{"scheme", 0x2u}},
       .why = "the paper scheme takes the paper's dt and dx, not a tolerance"},
      {.name = "integrator",
       .kind = CLI_ENUM,
       .dst = &integrator,
       .words = integrator_words,
       .def = "auto (ark4)",
       .help = "time integrator of the accurate scheme",
       .cond = {{"scheme", 0x2u}},
       .why = "the paper scheme is forward Euler"},
      {.name = "mesh",
       .kind = CLI_ENUM,
       .dst = &mesh,
       .words = mesh_words,
       .def = "auto (ends with ark4, else uniform)",
       .help = "meshes of the accurate scheme: uniform, adaptive (element sizes from a curvature indicator), split "
               "(elements cut where they reach dx, no step retaken) or ends (elements of dx within 2 ell of the ends "
               "and the interface, 16 dx inside: L is set there; fields inside coarser); adaptive, split and ends with "
               "ark4 only",
       .cond = {{"scheme", 0x2u}},
       .why = "the paper scheme remeshes uniformly at the paper's dx"},
      {.name = "every",
       .kind = CLI_DOUBLE,
       .dst = &o.every,
       .metavar = "DT_OUT",
       .def = "t_end/1000",
       .help = "output interval of the rows (and the --fields snapshots)",
       .lo = 0,
       .lo_open = 1,
       .hi = INFINITY},
      {.name = "out",
       .kind = CLI_OUTPUT,
       .dst = &out,
       .metavar = "FILE.csv|-",
       .def = "none",
       .help = "rows t, L, dLdt (L_l, L_r; L_err) as CSV; with -, the summary goes to stderr"},
      {.name = "fields",
       .kind = CLI_OUTPUT,
       .dst = &fields,
       .metavar = "FILE.nc|FILE.csv|-",
       .def = "none",
       .help = "snapshots at every output time: FILE.nc as CF netCDF-4 (x, u, v, rho, lambda over time and the "
               "material coordinate X; the parameters, scheme, tolerance and error estimate as attributes), "
               "else CSV t, node, x, u, v, rho; with -, CSV on stdout and the summary on stderr"},
      {.name = "json", .kind = CLI_FLAG, .dst = &json, .ival = 1, .def = "off", .help = "print the summary as JSON"},
      {.name = "force",
       .kind = CLI_FLAG,
       .dst = &o.force,
       .ival = 1,
       .def = "off",
       .help = "run even beyond the forward-Euler stability limit",
       .cond = {{"scheme", 0x1u}},
       .why = "only the paper scheme has a forward-Euler limit"},
  };
  cli_cmd c = {.name = "simulate",
               .summary = "Integrate the full nonlinear model in time on a material mesh: rows of L(t), field "
                          "snapshots, and a summary (regime, fitted rates, cost).",
               .positional = "SCENE",
               .pos_help = "a .ini path or a reference scene name: the starting parameters",
               .min_pos = 0,
               .max_pos = 1,
               .params = 1,
               .example = "growphase simulate sigma_b=0.5 --t-end 20 --out -",
               .opts = opts,
               .nopts = CLI_NOPTS(opts)};
  cli_args args;
  int rc = cli_parse(&c, argc, argv, &args);
  if (rc)
    return rc == CLI_EXIT_HELP ? 0 : rc;
  o.scheme = (gp_scheme)scheme;
  o.integrator = (gp_integrator)integrator;
  o.mesh = (gp_mesh)mesh;
  const char *scene_arg = args.npos ? args.pos[0] : NULL;
  gp_scene scene;
  memset(&scene, 0, sizeof scene);
  if (scene_arg) {
    int st = cli_load_scene(scene_arg, &scene);
    if (st) {
      cli_args_free(&args);
      return cli_fail(st);
    }
    p = scene.params;
  }
  /* command-line parameters (a scene's own may be overridden once each) */
  unsigned char cli_given[GP_NPARAMS];
  memset(cli_given, 0, sizeof cli_given);
  for (int i = 0; i < args.nassign; i++) {
    char name[64];
    size_t len = strcspn(args.assign[i], "=");
    snprintf(name, sizeof name, "%.*s", (int)(len < sizeof name ? len : sizeof name - 1), args.assign[i]);
    int id = gp_param_lookup(name);
    if (id >= 0)
      cli_given[id] = 1;
  }
  rc = cli_apply_params(&args, &p);
  cli_args_free(&args);
  if (rc)
    return rc;
  if (cli_is_stdout(out) && cli_is_stdout(fields))
    return cli_usage_error("simulate: --out - and --fields - would both write to standard output; give one a file");
  if (cli_is_stdout(fields) && o.scheme == GP_SCHEME_ACCURATE)
    return cli_usage_error("simulate: --fields - does not apply to --scheme accurate: its snapshots start again at "
                           "each mesh level, which needs a file");
  /* data on standard output: the summary goes to standard error */
  FILE *summary = cli_is_stdout(out) || cli_is_stdout(fields) ? stderr : stdout;
  if (isnan(o.t_end) && scene_arg && isfinite(scene.t_end) && scene.t_end > 0)
    o.t_end = scene.t_end;
  if (isnan(o.t_end))
    return cli_usage_error("simulate: give --t-end T (the end time, > 0)%s (`growphase simulate --help`)",
                           scene_arg ? "; the scene gives no [questions] t_end" : "");
  gp_model m;
  int st = gp_model_from_params(&p, &m, 1, 0);
  if (st)
    return cli_fail(st);
  if (m.d != 1)
    return cli_usage_error("simulate: the time-stepper is one-dimensional; d = %d is not supported", m.d);
  if (m.drive == GP_DRIVE_ACTIVE) {
    (void)gp_par(&p, GP_P_KAPPA);
    (void)gp_par(&p, GP_P_D);
    if (m.D > 0)
      (void)gp_par(&p, GP_P_RHO_BC);
  }

  fields_writer fw;
  memset(&fw, 0, sizeof fw);
  fw.two = m.nparts == 2;
  if (fields && cli_nc_path(fields)) {
    cli_nc_meta meta = {.params = &p, .tol = NAN, .dt = NAN, .dx = NAN, .two_parts = m.nparts == 2};
    if ((st = cli_nc_fields_open(&fw.nc, fields, &meta)))
      return cli_fail(st);
    fw.open = 1;
  } else if (cli_is_stdout(fields)) {
    fw.a.f = stdout;
    fw.to_stdout = 1;
    fw.open = 1;
    write_fields_header(fw.a.f);
  } else if (fields) {
    if ((st = cli_atomic_open(&fw.a, fields)))
      return cli_fail(st);
    fw.open = 1;
    write_fields_header(fw.a.f);
  }
  gp_stepper_traj tr;
  gp_stepper_traj_init(&tr);
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_sim_signal;
  sigaction(SIGINT, &sa, NULL);
  sigaction(SIGTERM, &sa, NULL);
  /* the snapshot writer only with --fields: without it the accurate scheme's
   * ark4 interpolates its rows instead of ending a step at every output time */
  o.stop = &sim_signal;
  cli_progress prog; /* the progress line, on a terminal only (progress.h) */
  cli_progress_slot pslot;
  cli_progress_begin(&prog, "simulate", NULL, 0);
  o.progress = prog.on ? cli_progress_slot_init(&pslot, &prog, NULL) : NULL;
  st = gp_stepper_run(&m, &o, &tr, fields ? snapshot_or_signal : NULL, &fw);
  cli_progress_end(&prog);
  o.progress = NULL;
  if (st == GP_EINTR && fw.nc_status) /* the netCDF writer stopped the run: say why */
    st = gp_error(fw.nc_status, "%s", fw.nc_msg);
  int interrupted = st == GP_EINTR && sim_signal;
  if (interrupted)
    st = GP_OK; /* keep what was computed: whole rows up to the last output time */
  free(fw.x);
  free(fw.u);
  free(fw.v);
  free(fw.rho);
  if (st) {
    if (fw.open)
      fields_abort(&fw);
    gp_stepper_traj_free(&tr);
    int code = cli_fail(st);
    if (st == GP_EUNSTABLE)
      fprintf(stderr, "growphase: no output files were written\n");
    return code;
  }
  gp_stepper_summary sum;
  gp_stepper_expect ex;
  st = interrupted ? GP_OK : gp_trajectory_expect(&m, &ex);
  if (!st && !interrupted)
    st = gp_stepper_classify(&tr, &ex, &sum);
  if (st) {
    if (fw.open)
      fields_abort(&fw);
    gp_stepper_traj_free(&tr);
    return cli_fail(st);
  }
  int accurate = o.scheme == GP_SCHEME_ACCURATE;
  if (out) {
    if (cli_is_stdout(out))
      st = write_rows(stdout, &tr, fw.two, accurate);
    else {
      cli_atomic a;
      if (!(st = cli_atomic_open(&a, out))) {
        st = write_rows(a.f, &tr, fw.two, accurate);
        if (st)
          cli_atomic_abort(&a);
        else
          st = cli_atomic_commit(&a);
      }
    }
  }
  if (!st && fw.open) {
    double emax_nc = NAN;
    for (size_t i = 0; accurate && i < tr.n; i++)
      if (!isnan(tr.L_err[i]))
        emax_nc = isnan(emax_nc) ? tr.L_err[i] : fmax(emax_nc, tr.L_err[i]);
    if (fw.nc) {
      cli_nc_meta meta = {.params = &p,
                          .scene = scene_arg ? (scene.name[0] ? scene.name : scene_arg) : NULL,
                          .scheme = accurate ? "accurate" : "paper",
                          .integrator = accurate ? gp_integrator_name(tr.integrator) : NULL,
                          .tol = accurate ? tr.tol : NAN,
                          .dt = accurate ? NAN : tr.dt_used,
                          .dx = tr.dx_used,
                          .two_parts = fw.two};
      st = cli_nc_fields_commit(fw.nc, &meta, emax_nc);
    } else {
      st = fw.to_stdout ? (fflush(stdout) ? gp_error(GP_EIO, "writing the fields to stdout failed") : GP_OK)
                        : cli_atomic_commit(&fw.a);
    }
    fw.nc = NULL;
    fw.open = 0;
  }
  if (st) {
    if (fw.open)
      fields_abort(&fw);
    gp_stepper_traj_free(&tr);
    return cli_fail(st);
  }

  if (interrupted) {
    fprintf(stderr, "growphase: interrupted by signal %d at t = %g: %s hold the trajectory up to there\n",
            (int)sim_signal, tr.n ? tr.t[tr.n - 1] : 0.0,
            out || fields ? "the output files" : "no files were asked for; nothing");
    gp_stepper_traj_free(&tr);
    return 128 + (int)sim_signal;
  }
  gp_result r;
  gp_result_init(&r, "simulate");
  int e = gp_simulate_result(&r, &m, &o, &tr, &sum, &ex, scene_arg ? (scene.name[0] ? scene.name : scene_arg) : NULL);
  gp_stepper_traj_free(&tr);
  if (e) {
    gp_result_clear(&r);
    return cli_fail(e);
  }
  for (int i = 0; i < GP_NPARAMS; i++)
    if (p.given[i] && !p.used[i])
      fprintf(stderr, "growphase: note: parameter %s was given%s but simulate does not use it\n",
              gp_param_info_of(i)->name, cli_given[i] ? "" : " by the scene");
  if (json)
    st = cli_print_json(summary, &r, &p, "simulate");
  else
    cli_print_table(summary, &r);
  gp_result_clear(&r);
  return st ? cli_fail(st) : 0;
}
