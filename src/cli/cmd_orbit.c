/*
 * cmd_orbit.c - `growphase orbit [SCENE] [name=value ...] [--mesh N] [--start run|hopf]
 *               [--hopf-param NAME] [--t-skip T] [--tol TOL] [--vary NAME=FROM:TO:COUNT] [--json]`
 *
 * The limit cycle of the semi-discrete model (Chebyshev collocation with N
 * intervals, gp_bifurcation.h) by Newton shooting with the period as an
 * unknown: started from a run's late state (--start run, the default) or from
 * the Hopf point's eigenvector with the square-root law's amplitude
 * (--start hopf, the Hopf point located along --hopf-param, default kappa).
 * With --vary the branch is continued from its Hopf point in NAME over
 * FROM..TO by pseudo-arclength continuation (gp_bif_orbit_continue: nominal
 * step 1/COUNT of the scaled arclength), folds of cycles located, each point
 * with the amplitude the square-root law predicts and its ratio to it.
 */
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "cli.h"
#include "growphase/gp_grid.h"
#include "opts.h"
#include "growphase/gp_bifurcation.h"
#include "growphase/gp_status.h"

static cJSON *orbit_json(const gp_bif_orbit *o, cJSON *x) {
  cJSON_AddNumberToObject(x, "period", o->period);
  cJSON_AddNumberToObject(x, "L_min", o->L_min);
  cJSON_AddNumberToObject(x, "L_mean", o->L_mean);
  cJSON_AddNumberToObject(x, "L_max", o->L_max);
  cJSON *m = cJSON_AddArrayToObject(x, "floquet_multipliers");
  for (int i = 0; i < o->nmult; i++) {
    cJSON *e = cJSON_CreateObject();
    cJSON_AddNumberToObject(e, "re", o->mre[i]);
    cJSON_AddNumberToObject(e, "im", o->mim[i]);
    cJSON_AddItemToArray(m, e);
  }
  cJSON_AddNumberToObject(x, "trivial_multiplier_distance", o->trivial_dist);
  cJSON_AddNumberToObject(x, "largest_nontrivial_multiplier", o->max_nontrivial);
  if (o->stable < 0)
    cJSON_AddNullToObject(x, "stable");
  else
    cJSON_AddBoolToObject(x, "stable", o->stable);
  cJSON_AddNumberToObject(x, "newton_iterations", o->newton_iters);
  cJSON_AddNumberToObject(x, "monodromy_evaluations", o->monodromies);
  cJSON_AddNumberToObject(x, "residual", o->residual);
  cJSON_AddNumberToObject(x, "newton_backtracks", o->backtracks);
  cJSON_AddNumberToObject(x, "flow_steps", o->flow_steps);
  return x;
}

static const char *const start_words[] = {"run", "hopf", NULL};
static const char *const integrator_words[] = {"bdf", "rk8pd", NULL};

int cmd_orbit(int argc, char **argv) {
  gp_params p;
  gp_params_init(&p);
  int json = 0, N = 32, N2 = 0, start_word = 0, Ns = 0;
  double t_skip = 3000, tol = 1e-10;
  const char *hopf_param = NULL;
  cli_vary vary[1];
  int integ_word = 0;
  double check_run = 0, check_run_tol = NAN;
  cli_opt opts[] = {
      {.name = "integrator",
       .kind = CLI_ENUM,
       .dst = &integ_word,
       .words = integrator_words,
       .def = "bdf (rk8pd if built without SUNDIALS CVODE)",
       .help = "time integrator: CVODE BDF with the exact Jacobian (stiff), or GSL's explicit rk8pd"},
      {.name = "mesh",
       .kind = CLI_INT,
       .dst = &N,
       .metavar = "N",
       .def = "32",
       .help = "Chebyshev collocation points of the semi-discrete model",
       .lo = 8,
       .hi = GP_BIF_NMAX},
      {.name = "start",
       .kind = CLI_ENUM,
       .dst = &start_word,
       .words = start_words,
       .def = "run (hopf with --vary)",
       .help = "the first guess: a run's late state, or the Hopf eigenvector scaled by the square-root law"},
      {.name = "hopf-param",
       .kind = CLI_STRING,
       .dst = &hopf_param,
       .metavar = "NAME",
       .def = "kappa (the --vary parameter with --vary)",
       .help = "the parameter along which the Hopf point is located"},
      {.name = "t-skip",
       .kind = CLI_DOUBLE,
       .dst = &t_skip,
       .metavar = "T",
       .def = "3000",
       .help = "length of the run whose late state starts the shooting (--start run)",
       .lo = 0,
       .hi = 1e6},
      {.name = "tol",
       .kind = CLI_DOUBLE,
       .dst = &tol,
       .metavar = "TOL",
       .def = "1e-10",
       .help = "Newton tolerance of the shooting",
       .lo = 1e-13,
       .hi = 1e-4},
      {.name = "start-mesh",
       .kind = CLI_INT,
       .dst = &Ns,
       .metavar = "NS",
       .def = "the --mesh",
       .help = "the start run (and a first orbit) on NS intervals, then the orbit shot on --mesh from it "
               "(--start run)",
       .lo = 8,
       .hi = GP_BIF_NMAX},
      {.name = "check-mesh",
       .kind = CLI_INT,
       .dst = &N2,
       .metavar = "N2",
       .def = "none",
       .help = "shoot the orbit again on a second mesh and report the differences",
       .lo = 8,
       .hi = GP_BIF_NMAX},
      {.name = "check-run",
       .kind = CLI_DOUBLE,
       .dst = &check_run,
       .metavar = "PERIODS",
       .def = "none",
       .help = "run the P1 accurate time-stepper from the orbit's state for PERIODS periods and compare its "
               "period and L amplitude with the orbit's",
       .lo = 3,
       .hi = 1000},
      {.name = "check-run-tol",
       .kind = CLI_DOUBLE,
       .dst = &check_run_tol,
       .metavar = "TOL",
       .def = "1e-6 L0",
       .help = "absolute tolerance in L of the --check-run time-stepper",
       .lo = 1e-12,
       .hi = 1},
      {.name = "vary",
       .kind = CLI_VARY,
       .dst = vary,
       .metavar = "NAME=FROM:TO:COUNT",
       .def = "none",
       .help = "continue the branch from its Hopf point over this grid",
       .lim = {.min_count = 2, .max_count = 1000, .distinct = 1}},
      CLI_JSON_OPT(json),
  };
  cli_cmd c = {.name = "orbit",
               .summary = "The periodic orbit an unstable uniform state settles onto: period, L range, Floquet "
                          "multipliers and stability, by Newton shooting on the semi-discrete model.",
               .positional = "SCENE",
               .pos_help = "a .ini path or a reference scene name: the starting parameters",
               .min_pos = 0,
               .max_pos = 1,
               .params = 1,
               .example = "growphase orbit zeta=2 kappa=0.1478 --start hopf",
               .opts = opts,
               .nopts = CLI_NOPTS(opts)};
  int rc = cli_parse_params(&c, argc, argv, &p);
  if (rc)
    return rc == CLI_EXIT_HELP ? 0 : rc;
  gp_bif_orbit_opts oo;
  gp_bif_orbit_opts_init(&oo);
  oo.mesh = N;
  oo.t_skip = t_skip;
  oo.tol = tol;
  oo.check_mesh = N2;
  oo.check_run = check_run;
  oo.start_mesh = Ns;
  if (cli_find(&c, "check-run-tol")->given)
    oo.check_run_tol = check_run_tol;
  if (check_run > 0 && cli_find(&c, "vary")->given)
    return cli_usage_error("orbit: --check-run is for one orbit, not with --vary");
  if (cli_find(&c, "integrator")->given)
    oo.integrator = integ_word == 0 ? GP_BIF_BDF : GP_BIF_RK8PD;
  if (cli_find(&c, "start")->given)
    oo.start = start_word == 1 ? GP_BIF_START_HOPF : GP_BIF_START_RUN;
  if (hopf_param && (oo.hopf_param = gp_param_lookup(hopf_param)) < 0)
    return cli_usage_error("orbit: --hopf-param: unknown parameter %s (known: %s)", hopf_param, gp_param_names());
  if (cli_find(&c, "vary")->given) {
    const gp_grid *vg = &vary[0].g;
    oo.vary = vary[0].id;
    oo.vary_from = vg->from;
    oo.vary_to = vg->to;
    oo.vary_count = (int)vg->count;
  }
  gp_bif_orbit_report r;
  int st = gp_bif_orbit_solve(&p, &oo, &r);
  if (st) {
    gp_bif_orbit_report_free(&r);
    return cli_fail(st);
  }
  const char *hname = r.param_id >= 0 ? gp_param_info_of(r.param_id)->name : "";
  const gp_bif_hopf *h = &r.hopf;
  const gp_bif_orbit *o = &r.orbit;
  cJSON *root = cJSON_CreateObject(), *events = NULL;
  cJSON_AddStringToObject(root, "command", "orbit");
  cJSON_AddNumberToObject(root, "mesh", r.mesh);
  if (r.have_hopf) {
    cJSON *hj = cJSON_AddObjectToObject(root, "hopf");
    cJSON_AddStringToObject(hj, "parameter", hname);
    cJSON_AddNumberToObject(hj, hname, h->param);
    cJSON_AddNumberToObject(hj, "omega", h->omega);
    cJSON_AddNumberToObject(hj, "mode_index", r.hopf_mode);
    cJSON_AddNumberToObject(hj, "lyapunov", h->l1);
    cJSON_AddNumberToObject(hj, "lyapunov_err", h->l1_err);
    cJSON_AddStringToObject(hj, "criticality", gp_bif_criticality_word(h->l1, h->l1_err));
    cJSON_AddNumberToObject(hj, "dmu_dparam", h->dmu);
    cJSON_AddNumberToObject(hj, "L_amplitude_coefficient", h->L_coef);
  }
  if (r.have_orbit) {
    orbit_json(o, root);
    cJSON_AddStringToObject(root, "start", r.start_hopf ? "hopf" : "run");
    if (r.check_mesh > 0) {
      const gp_bif_orbit *o2 = &r.check;
      cJSON *mc = cJSON_AddObjectToObject(root, "mesh_check");
      cJSON_AddNumberToObject(mc, "mesh", r.check_mesh);
      orbit_json(o2, mc);
      cJSON_AddNumberToObject(mc, "period_difference", o2->period - o->period);
      cJSON_AddNumberToObject(mc, "L_min_difference", o2->L_min - o->L_min);
      cJSON_AddNumberToObject(mc, "L_max_difference", o2->L_max - o->L_max);
      if (!json)
        printf("mesh check N = %d: period %.12g (diff %+.2e), L_min %.12g (%+.2e), L_mean %.12g, L_max %.12g "
               "(%+.2e), stable %s (|m|max %.8f, |m_trivial - 1| %.1e)\n",
               r.check_mesh, o2->period, o2->period - o->period, o2->L_min, o2->L_min - o->L_min, o2->L_mean, o2->L_max,
               o2->L_max - o->L_max, gp_bif_stable_word(o2->stable), o2->max_nontrivial, o2->trivial_dist);
    }
    if (r.have_run_check) {
      const gp_bif_run_check *k = &r.run_check;
      cJSON *x = cJSON_AddObjectToObject(root, "run_check");
      cJSON_AddStringToObject(x, "method",
                              "P1 accurate time-stepper (ark4, uniform meshes halved to tol) from the orbit's state "
                              "interpolated onto each mesh level");
      cJSON_AddNumberToObject(x, "periods", k->periods);
      cJSON_AddNumberToObject(x, "tol", k->tol);
      cJSON_AddNumberToObject(x, "period", k->period);
      cJSON_AddNumberToObject(x, "L_min", k->L_min);
      cJSON_AddNumberToObject(x, "L_max", k->L_max);
      cJSON_AddNumberToObject(x, "L_amplitude", k->amplitude);
      cJSON_AddNumberToObject(x, "orbit_L_amplitude", 0.5 * (o->L_max - o->L_min));
      cJSON_AddNumberToObject(x, "period_relative_difference", k->period_rel);
      cJSON_AddNumberToObject(x, "amplitude_relative_difference", k->amplitude_rel);
      cJSON_AddNumberToObject(x, "period_mean", k->period_mean);
      cJSON_AddNumberToObject(x, "period_drift", k->period_drift);
      cJSON_AddNumberToObject(x, "amplitude_drift", k->amplitude_drift);
      cJSON_AddNumberToObject(x, "L_error_estimate", k->L_err);
      cJSON_AddNumberToObject(x, "period_error_estimate", k->period_err);
      cJSON_AddNumberToObject(x, "amplitude_error_estimate", k->amplitude_err);
      cJSON_AddNumberToObject(x, "crossings", k->crossings);
      cJSON_AddNumberToObject(x, "levels", k->levels);
      cJSON_AddNumberToObject(x, "dx", k->dx);
      cJSON_AddNumberToObject(x, "seconds", k->seconds);
      if (!json)
        printf("check run (P1 accurate time-stepper from the orbit's state, %.4g periods, tol %.2g in L, %d levels, "
               "dx %.3g, %.3g s): period %.10g (rel. diff %+.2e, own error %.1e), L %.10g .. %.10g, amplitude %.8g "
               "(rel. diff %+.2e, own error %.1e); last period against the one before: %+.1e in the period, %+.1e in "
               "the amplitude\n",
               k->periods, k->tol, k->levels, k->dx, k->seconds, k->period, k->period_rel, k->period_err, k->L_min,
               k->L_max, k->amplitude, k->amplitude_rel, k->amplitude_err, k->period_drift, k->amplitude_drift);
    }
    if (r.start_mesh > 0) {
      cJSON *x = cJSON_AddObjectToObject(root, "start_orbit");
      cJSON_AddNumberToObject(x, "mesh", r.start_mesh);
      cJSON_AddNumberToObject(x, "period", r.start_period);
      cJSON_AddNumberToObject(x, "L_min", r.start_L_min);
      cJSON_AddNumberToObject(x, "L_max", r.start_L_max);
      if (!json)
        printf("start orbit N = %d: period %.12g, L %.12g .. %.12g\n", r.start_mesh, r.start_period, r.start_L_min,
               r.start_L_max);
    }
    if (!r.start_hopf) {
      cJSON_AddNumberToObject(root, "run_period", r.run_period);
      cJSON_AddNumberToObject(root, "run_L_amplitude", r.run_amplitude);
      cJSON_AddNumberToObject(root, "t_skip", r.t_skip);
    }
  } else if (r.have_branch) {
    const gp_bif_branch *b = &r.branch;
    cJSON *branch = cJSON_AddArrayToObject(root, "branch");
    events = cJSON_AddArrayToObject(root, "events");
    for (int i = 0; i < b->n; i++) {
      const gp_bif_branch_point *pt = &b->pts[i];
      const gp_bif_orbit *ob = &pt->orbit;
      cJSON *x = orbit_json(ob, cJSON_CreateObject());
      cJSON_AddNumberToObject(x, hname, pt->param);
      cJSON_AddNumberToObject(x, "L_amplitude", pt->amplitude);
      cJSON_AddNumberToObject(x, "sqrt_law_L_amplitude", pt->sqrt_law);
      cJSON_AddNumberToObject(x, "sqrt_law_ratio", pt->amplitude / pt->sqrt_law);
      cJSON_AddNumberToObject(x, "tangent_param", pt->tangent_param);
      cJSON_AddItemToArray(branch, x);
      if (!json)
        printf("%s = %-14.10g period %-14.10g L %.8g .. %.8g  amplitude %-11.6g (sqrt law x %-8.5f) stable %s "
               "(|m|max %.6f, |m_trivial - 1| %.1e)\n",
               hname, pt->param, ob->period, ob->L_min, ob->L_max, pt->amplitude, pt->amplitude / pt->sqrt_law,
               gp_bif_stable_word(ob->stable), ob->max_nontrivial, ob->trivial_dist);
    }
    for (int k = 0; k < b->nevents; k++) {
      const gp_bif_branch_event *ev = &b->ev[k];
      cJSON *e = cJSON_CreateObject();
      cJSON_AddStringToObject(e, "type", ev->type);
      cJSON_AddNumberToObject(e, hname, ev->param);
      cJSON_AddNumberToObject(e, "period", ev->period);
      if (isfinite(ev->amplitude))
        cJSON_AddNumberToObject(e, "L_amplitude", ev->amplitude);
      if (isfinite(ev->bracket))
        cJSON_AddNumberToObject(e, "bracket", ev->bracket);
      cJSON_AddNumberToObject(e, "after_point", ev->index);
      if (isfinite(ev->angle)) {
        cJSON_AddNumberToObject(e, "multiplier_re", ev->mult_re);
        cJSON_AddNumberToObject(e, "multiplier_im", ev->mult_im);
        cJSON_AddNumberToObject(e, "angle", ev->angle);
      }
      cJSON_AddStringToObject(e, "what", gp_bif_branch_event_what(ev->type));
      cJSON_AddItemToArray(events, e);
    }
    cJSON_AddStringToObject(root, "branch_end", b->end);
    if (b->n > 0)
      cJSON_AddNumberToObject(root, "sqrt_law_ratio_first", b->pts[0].amplitude / b->pts[0].sqrt_law);
    if (!json)
      printf("branch end: %s\n", b->end);
  }
  cJSON_AddNumberToObject(root, "seconds", r.seconds);
  cJSON_AddStringToObject(root, "method", gp_bif_orbit_method(r.method));
  cJSON_AddStringToObject(root, "integrator", gp_bif_integrator_name(r.method));
  if (json) {
    cli_json_add_inputs(root, &r.inputs);
    cJSON *out = root;
    root = NULL; /* consumed by the writer */
    (void)cli_json_write(stdout, out, "orbit");
  } else {
    if (r.have_hopf)
      printf("Hopf point: %s = %.12g, omega = %.10g, mode %d, l1 = %.8g +- %.1e (%s); L amplitude ~ %.6g sqrt(|%s - "
             "%.8g|)\n",
             hname, h->param, h->omega, r.hopf_mode, h->l1, h->l1_err, gp_bif_criticality_word(h->l1, h->l1_err),
             h->L_coef, hname, h->param);
    if (r.have_orbit) {
      printf("period    %.12g\nL_min     %.12g\nL_mean    %.12g\nL_max     %.12g\nstable    %s\n", o->period, o->L_min,
             o->L_mean, o->L_max, gp_bif_stable_word(o->stable));
      printf("trivial multiplier: |m - 1| = %.2e; largest other |m| = %.10g\n", o->trivial_dist, o->max_nontrivial);
      printf("Floquet multipliers (largest |m| first, 8 of %d):\n", o->nmult);
      for (int i = 0; i < o->nmult && i < 8; i++)
        printf("  %+.12f %+.12fi  |m| = %.12f\n", o->mre[i], o->mim[i], hypot(o->mre[i], o->mim[i]));
      if (!r.start_hopf)
        printf("run (t_skip = %g): period %.10g, L amplitude %.8g\n", r.t_skip, r.run_period, r.run_amplitude);
      printf("Newton iterations %d (%d step halvings, %d flow steps), monodromies %d, residual %.1e\n", o->newton_iters,
             o->backtracks, o->flow_steps, o->monodromies, o->residual);
    } else {
      cJSON *e;
      cJSON_ArrayForEach(e, events) {
        char *js = cJSON_PrintUnformatted(e);
        printf("event: %s\n", js ? js : "");
        free(js);
      }
    }
    printf("mesh N = %d, %.2f s\n", r.mesh, r.seconds);
  }
  cJSON_Delete(root);
  gp_bif_orbit_report_free(&r);
  return 0;
}

/* `run`: where an unstable uniform state goes, for a scene the semi-discrete model admits
 * (active, one part, d = 1, rho_bc = rho0 or neumann): the orbit a run settles onto (N = 48,
 * BDF, started from a run of 3000 at tolerance 1e-7), with the time a run would need to settle
 * onto it to 1e-8 (ln 1e-8/ln |m|max periods).  Returns 0 and fills `into` / prints, or 1 if
 * the scene is not admitted (nothing printed), or 2 if the orbit failed (said so). */
int cli_scene_orbit(const gp_params *p, int json, cJSON *into) {
  gp_bif_orbit_opts oo;
  gp_bif_orbit_opts_init(&oo);
  oo.mesh = 48;
  oo.start = GP_BIF_START_RUN;
  oo.hopf_param = GP_BIF_PARAM_NONE;
  gp_bif_orbit_report r;
  int st = gp_bif_orbit_solve(p, &oo, &r);
  if (!r.admitted) {
    gp_bif_orbit_report_free(&r);
    return 1;
  }
  const gp_bif_orbit *o = &r.orbit;
  double secs = r.seconds, t_skip = r.t_skip, run_T = r.run_period, settle = r.settle_time;
  const char *integ = gp_bif_integrator_name(r.method);
  int rc = 0;
  if (st) {
    rc = 2;
    if (json) {
      cJSON *x = cJSON_AddObjectToObject(into, "orbit");
      cJSON_AddNullToObject(x, "period");
      cJSON_AddStringToObject(x, "status", gp_status_name(st));
      cJSON_AddStringToObject(x, "reason", gp_last_error());
    } else {
      printf("  %-16s not found: %s\n", "orbit", gp_last_error());
    }
  } else {
    double amp = 0.5 * (o->L_max - o->L_min);
    int settled = r.run_agrees;
    if (json) {
      cJSON *x = orbit_json(o, cJSON_AddObjectToObject(into, "orbit"));
      cJSON_AddNumberToObject(x, "L_amplitude", amp);
      cJSON_AddNumberToObject(x, "mesh", r.mesh);
      cJSON_AddStringToObject(x, "integrator", integ);
      cJSON_AddNumberToObject(x, "t_skip", t_skip);
      cJSON_AddNumberToObject(x, "run_period", run_T);
      cJSON_AddBoolToObject(x, "run_agrees", settled);
      if (isfinite(settle))
        cJSON_AddNumberToObject(x, "settle_time_1e-8", settle);
      cJSON_AddNumberToObject(x, "seconds", secs);
      cJSON_AddStringToObject(x, "method",
                              "semi-discrete model (Chebyshev, N = 48), Newton shooting from a run's state at t = "
                              "3000; mesh error ~6e-4 in the period and 2e-3 in the L amplitude on S3 (against "
                              "N = 96)");
    } else {
      printf("  %-16s period %.8g, L %.8g .. %.8g (amplitude %.6g), %s periodic orbit (|m|max %.4f)\n", "orbit",
             o->period, o->L_min, o->L_max, amp,
             o->stable < 0 ? "stability undecided:" : (o->stable ? "a stable" : "an unstable"), o->max_nontrivial);
      printf("  %-16s   method: semi-discrete model (Chebyshev N = 48, %s), Newton shooting from a run's state at t "
             "= %g, %.3g s\n",
             "", integ, t_skip, secs);
      printf("  %-16s   why: a run settles onto it only like %.4f per period: to 1e-8 after t = %.4g; the run's "
             "period %.8g %s\n",
             "", o->max_nontrivial, settle, run_T,
             settled ? "agrees (the start was on its way there)"
                     : "differs by more than 1e-3: the run had not settled, the orbit may not be where it goes");
    }
  }
  gp_bif_orbit_report_free(&r);
  return rc;
}
