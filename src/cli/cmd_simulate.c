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
#include "growphase/gp_closed.h"
#include "growphase/gp_model.h"
#include "growphase/gp_scene.h"
#include "growphase/gp_status.h"
#include "growphase/gp_stepper.h"

static const char usage_text[] =
    "simulate [SCENE] [name=value ...] [--t-end T] [--scheme paper|accurate] [--dt DT] [--dx DX] [--tol TOL] "
    "[--integrator auto|rk8pd|ark4] [--every DT_OUT] [--out FILE.csv|-] [--fields FILE.csv] [--json] [--force]";

typedef struct fields_writer {
  cli_atomic a;
  int open;
  int two;
  double *x, *u, *v, *rho;
  int cap;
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

static int num_or_null(gp_result *r, const char *name, double v) {
  return isfinite(v) ? gp_result_num(r, name, v) : gp_result_null(r, name);
}

static int parse_pos(const char *opt, const char *txt, double *v) {
  char *end;
  *v = strtod(txt, &end);
  if (*end || !isfinite(*v) || !(*v > 0))
    return cli_usage_error("simulate: %s %s must be a finite number > 0", opt, txt);
  return 0;
}

/* The summary of a run as a result: the verdict, the numbers it rests on, the closed forms beside. */
static int simulate_result(gp_result *r, const gp_model *m, const gp_stepper_opts *o, const gp_stepper_traj *tr,
                           const gp_stepper_summary *sum, const gp_stepper_expect *ex, const char *scene_name) {
  int accurate = o->scheme == GP_SCHEME_ACCURATE;
  double emax = NAN;
  if (accurate) {
    emax = 0;
    for (size_t i = 0; i < tr->n; i++)
      if (!isnan(tr->L_err[i]))
        emax = fmax(emax, tr->L_err[i]);
  }
  const gp_part *p0 = &m->part[0];
  int e = GP_OK;
  if (scene_name)
    GP_TRY(e, gp_result_word(r, "scene", scene_name));
  GP_TRY(e, gp_result_word(r, "regime", gp_outcome_name(sum->regime)));
  /* the verdict's evidence: the rule, the reason in words, the numbers it rests on */
  GP_TRY(e, gp_result_word(r, "evidence", gp_evidence_name(sum->evidence)));
  GP_TRY(e, gp_result_num(r, "t_end", tr->t[tr->n - 1]));
  GP_TRY(e, gp_result_num_err(r, "L_final", sum->L_final, emax));
  if (m->nparts == 2) {
    GP_TRY(e, gp_result_num(r, "L_l_final", tr->L_l[tr->n - 1]));
    GP_TRY(e, gp_result_num(r, "L_r_final", tr->L_r[tr->n - 1]));
    GP_TRY(e, gp_result_num(r, "fraction_l_final", tr->L_l[tr->n - 1] / sum->L_final));
  }
  GP_TRY(e, gp_result_num(r, "dLdt_final", sum->dLdt_final));
  GP_TRY(e, num_or_null(r, "L_err_tail", sum->L_err));
  GP_TRY(e, num_or_null(r, "L_minus_L_star", sum->deviation));
  GP_TRY(e, num_or_null(r, "relaxation_rate", sum->relaxation_rate));
  if (isfinite(sum->relaxation_rate)) {
    GP_TRY(e, gp_result_bool(r, "relaxation_fit_in_linear_regime", sum->relaxation_linear));
    GP_TRY(e, gp_result_num(r, "relaxation_window_start", sum->relaxation_window[0]));
    GP_TRY(e, gp_result_num(r, "relaxation_window_end", sum->relaxation_window[1]));
    GP_TRY(e, num_or_null(r, "relaxation_rate_ratio", sum->rate_ratio));
    GP_TRY(e, num_or_null(r, "L_extrapolated", sum->L_extrapolated));
  }
  GP_TRY(e, num_or_null(r, "dLdt_tail_change", sum->tail_change));
  GP_TRY(e, num_or_null(r, "growth_rate", sum->growth_rate));
  GP_TRY(e, num_or_null(r, "growth_exponent", sum->growth_exponent));
  GP_TRY(e, num_or_null(r, "oscillation_period", sum->oscillation_period));
  if (sum->oscillation_decays < 0)
    GP_TRY(e, gp_result_null(r, "oscillation_decays"));
  else
    GP_TRY(e, gp_result_bool(r, "oscillation_decays", sum->oscillation_decays));
  if (isfinite(sum->oscillation_period)) {
    GP_TRY(e, gp_result_word(r, "oscillation_amplitude", gp_amplitude_name(sum->amplitude)));
    GP_TRY(e, num_or_null(r, "oscillation_amplitude_rate", sum->amplitude_rate));
  }
  GP_TRY(e, gp_result_num(r, "dLdt_sign_changes", sum->crossings));
  if (sum->regime == GP_OUTCOME_UNDECIDED)
    GP_TRY(e, num_or_null(r, "t_end_needed_estimate", sum->t_end_needed));
  /* the analytic values beside the numbers (the references of the verdict) */
  gp_regime reg = gp_model_regime(m, NULL, NULL);
  GP_TRY(e, gp_result_word(r, "analytic_regime", gp_regime_name(reg)));
  if (isfinite(ex->L_star))
    GP_TRY(e, gp_result_num(r, "L_star", ex->L_star));
  if (isfinite(ex->mu1)) {
    /* the slowest decay rate of the model itself: the active spectrum for the active model (S1: 0.01234,
     * not the passive S3 0.01204) */
    GP_TRY(e, gp_result_num(r, "relaxation_rate_slowest", ex->mu1));
    GP_TRY(e, gp_result_word(r, "relaxation_rate_slowest_by", ex->mu1_source));
  }
  if (m->nparts == 1 && reg == GP_REGIME_DETERMINATE && m->drive == GP_DRIVE_IMPOSED) {
    gp_relaxation rx;
    if (!gp_closed_relaxation(p0, m->s, m->L0, 1, &rx))
      GP_TRY(e, gp_result_num(r, "relaxation_rate_S3", -rx.rate));
  } else if (m->nparts == 1 && reg == GP_REGIME_INDETERMINATE) {
    double dLdt, asym;
    if (!gp_closed_growth_rate(p0, m->s, sum->L_final, &dLdt, &asym)) {
      GP_TRY(e, gp_result_num(r, "growth_rate_closed_form", dLdt));
      GP_TRY(e, gp_result_num(r, "growth_rate_asymptotic", asym));
    }
  } else if (isfinite(ex->growth_asymptote))
    GP_TRY(e, gp_result_num(r, "growth_rate_asymptotic", ex->growth_asymptote));
  GP_TRY(e, gp_result_num(r, "steps", (double)tr->steps));
  GP_TRY(e, gp_result_num(r, "remeshes", (double)tr->remeshes));
  GP_TRY(e, gp_result_num(r, "velocity_solves", (double)tr->rhs_evals));
  GP_TRY(e, gp_result_num(r, "nodes_final", tr->nodes_final));
  GP_TRY(e, gp_result_num(r, "dx", tr->dx_used));
  if (accurate) {
    GP_TRY(e, gp_result_num(r, "tol", tr->tol));
    GP_TRY(e, gp_result_num(r, "L_err_max", emax));
    GP_TRY(e, gp_result_num(r, "mesh_levels", tr->levels));
    GP_TRY(e, num_or_null(r, "observed_order_in_dx", tr->observed_order));
    GP_TRY(e, gp_result_word(r, "integrator", gp_integrator_name(tr->integrator)));
    GP_TRY(e, gp_result_num(r, "rejected_steps", (double)tr->rejected));
    GP_TRY(e, gp_result_num(r, "steps_retaken_to_remesh", (double)tr->retaken));
  } else
    GP_TRY(e, gp_result_num(r, "dt", tr->dt_used));
  /* the forward-Euler limit of the paper scheme (its diffusion is implicit, so no diffusion term) */
  for (int k = 0; k < 2; k++) {
    char by[64]; /* the term's name, without its formula (a library string cut at its formula) */
    snprintf(by, sizeof by, "%s", tr->dt_limit_by[k]);
    by[strcspn(by, "(")] = '\0';
    size_t bl = strlen(by);
    while (bl > 0 && by[bl - 1] == ' ')
      by[--bl] = '\0';
    GP_TRY(e, num_or_null(r, k ? "dt_limit_final" : "dt_limit_initial", tr->dt_limit[k]));
    GP_TRY(e, gp_result_word(r, k ? "dt_limit_final_by" : "dt_limit_initial_by", by));
  }
  GP_TRY(e, gp_result_num(r, "seconds", tr->seconds));
  r->seconds = tr->seconds;
  snprintf(r->method, sizeof r->method, "%s",
           accurate ? (tr->integrator == GP_INTEGRATOR_ARK4
                           ? "time-stepper, accurate (ark4: IMEX, diffusion implicit; P1 material mesh halved to tol)"
                           : "time-stepper, accurate (rk8pd; P1 material mesh halved to tol)")
                    : "time-stepper, paper (forward Euler, P1 material mesh, implicit diffusion)");
  snprintf(r->reason, sizeof r->reason, "%s", sum->reason); /* the verdict's reason, with its numbers */
  snprintf(r->assumptions, sizeof r->assumptions,
           "1-D, initial u = 0, rho = rho0; regime read from the run up to t_end against the model's L*, slowest "
           "rate and asymptote (see evidence and reason)");
  return e;
}

int cmd_simulate(int argc, char **argv) {
  gp_stepper_opts o;
  gp_stepper_opts_init(&o);
  const char *out = NULL, *fields = NULL;
  int json = 0;
  gp_params p;
  gp_params_init(&p);
  /* command-line parameters (a scene's own may be overridden once each) */
  unsigned char cli_given[GP_NPARAMS];
  memset(cli_given, 0, sizeof cli_given);
  const char *scene_arg = NULL;
  gp_scene scene;
  memset(&scene, 0, sizeof scene);
  /* first pass: the scene, so that name=value overrides apply on top of it */
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    if (a[0] == '-' && a[1] == '-') {
      if (strcmp(a, "--json") && strcmp(a, "--force") && i + 1 < argc)
        i++; /* the option's value */
      continue;
    }
    if (strchr(a, '='))
      continue;
    if (scene_arg)
      return cli_usage_error(
          "simulate: more than one scene given ('%s' and '%s'); simulate runs one\nusage: growphase %s", scene_arg, a,
          usage_text);
    scene_arg = a;
  }
  if (scene_arg) {
    int st = cli_load_scene(scene_arg, &scene);
    if (st)
      return cli_fail(st);
    p = scene.params;
  }
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    int more = i + 1 < argc;
    double val;
    if (strcmp(a, "--t-end") == 0 && more) {
      if (parse_pos(a, argv[++i], &val))
        return 2;
      o.t_end = val;
    } else if (strcmp(a, "--dt") == 0 && more) {
      if (parse_pos(a, argv[++i], &val))
        return 2;
      o.dt = val;
    } else if (strcmp(a, "--dx") == 0 && more) {
      if (parse_pos(a, argv[++i], &val))
        return 2;
      o.dx = val;
    } else if (strcmp(a, "--tol") == 0 && more) {
      if (parse_pos(a, argv[++i], &val))
        return 2;
      o.tol = val;
    } else if (strcmp(a, "--every") == 0 && more) {
      if (parse_pos(a, argv[++i], &val))
        return 2;
      o.every = val;
    } else if (strcmp(a, "--scheme") == 0 && more) {
      const char *sc = argv[++i];
      if (strcmp(sc, "paper") == 0)
        o.scheme = GP_SCHEME_PAPER;
      else if (strcmp(sc, "accurate") == 0)
        o.scheme = GP_SCHEME_ACCURATE;
      else
        return cli_usage_error("simulate: --scheme %s: one of paper, accurate", sc);
    } else if (strcmp(a, "--integrator") == 0 && more) {
      const char *nm = argv[++i];
      int k = gp_integrator_parse(nm);
      if (k < 0)
        return cli_usage_error("simulate: --integrator %s: one of auto, rk8pd, ark4", nm);
      o.integrator = (gp_integrator)k;
    } else if (strcmp(a, "--out") == 0 && more)
      out = argv[++i];
    else if (strcmp(a, "--fields") == 0 && more)
      fields = argv[++i];
    else if (strcmp(a, "--json") == 0)
      json = 1;
    else if (strcmp(a, "--force") == 0)
      o.force = 1;
    else if (a[0] == '-' && a[1] == '-')
      return cli_usage_error("simulate: unknown or incomplete option %s\nusage: growphase %s", a, usage_text);
    else if (!strchr(a, '='))
      continue; /* the scene, loaded above */
    else {
      const char *eq = strchr(a, '=');
      char name[64];
      size_t len = (size_t)(eq - a);
      if (len > 0 && len < sizeof name) {
        memcpy(name, a, len);
        name[len] = '\0';
        int id = gp_param_lookup(name);
        if (id >= 0 && cli_given[id])
          return cli_usage_error("simulate: parameter %s is given twice", name);
        if (id >= 0)
          cli_given[id] = 1;
      }
      int st = gp_params_assign(&p, a);
      if (st)
        return cli_fail(st);
    }
  }
  if (isnan(o.t_end) && scene_arg && isfinite(scene.t_end) && scene.t_end > 0)
    o.t_end = scene.t_end;
  if (isnan(o.t_end))
    return cli_usage_error("simulate: give --t-end T (the end time, > 0)%s\nusage: growphase %s",
                           scene_arg ? "; the scene gives no [questions] t_end" : "", usage_text);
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
  if (fields) {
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
  st = gp_stepper_run(&m, &o, &tr, fields ? snapshot_or_signal : NULL, &fw);
  int interrupted = st == GP_EINTR && sim_signal;
  if (interrupted)
    st = GP_OK; /* keep what was computed: whole rows up to the last output time */
  free(fw.x);
  free(fw.u);
  free(fw.v);
  free(fw.rho);
  if (st) {
    if (fw.open)
      cli_atomic_abort(&fw.a);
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
      cli_atomic_abort(&fw.a);
    gp_stepper_traj_free(&tr);
    return cli_fail(st);
  }
  int accurate = o.scheme == GP_SCHEME_ACCURATE;
  if (out) {
    if (strcmp(out, "-") == 0)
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
    st = cli_atomic_commit(&fw.a);
    fw.open = 0;
  }
  if (st) {
    if (fw.open)
      cli_atomic_abort(&fw.a);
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
  int e = simulate_result(&r, &m, &o, &tr, &sum, &ex, scene_arg ? (scene.name[0] ? scene.name : scene_arg) : NULL);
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
    st = cli_print_json(stdout, &r, &p);
  else
    cli_print_table(stdout, &r);
  gp_result_clear(&r);
  return st ? cli_fail(st) : 0;
}
