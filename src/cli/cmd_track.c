/*
 * cmd_track.c - `growphase track [name=value ...] --vary name=FROM:TO:COUNT[:log]
 *               [--modes K] [--basis N] [--family cosine|poly] [--xtol T] [--json]`
 *
 * Follows the K least-stable eigenvalues (at FROM) along one parameter,
 * matching modes by eigenvector overlap, and prints where a real pair
 * merges into a complex pair and where a real part crosses zero.
 */
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "growphase/gp_bifurcation.h"
#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"
#include "opts.h"

#define TRACK_MAX_POINTS 100000

static const char *event_text(const gp_track_event *e) {
  if (!e->located)
    return e->type == GP_TRACK_MERGE
               ? "cannot tell (not located): a pair count changed with no pair at the real axis: an eigenvalue "
                 "entered or left the resolved set of this basis; raise --basis (rho_bc = rho0 without --basis/"
                 "--family counts every mode exactly)"
               : "cannot tell (not located): the unstable count changed with no eigenvalue at re = 0: an "
                 "eigenvalue entered or left the resolved set of this basis; raise --basis (rho_bc = rho0 "
                 "without --basis/--family counts every mode exactly)";
  if (e->type == GP_TRACK_MERGE)
    return e->to_complex ? "merge: real pair -> complex pair" : "split: complex pair -> real pair";
  return e->to_complex ? "crossing: re goes - -> + (loss of stability)" : "crossing: re goes + -> - (stabilised)";
}

static const char *const family_words[] = {"cosine", "poly", NULL};
static const char *const hopf_words[] = {"first", "all", "none", NULL};

/* Hopf criticality of a located crossing through a complex pair, on the semi-discrete model
 * (gp_bifurcation.h); *why gets the reason when it is not computed (other cases, refused) */
static int track_criticality(const gp_params *p, int id, const gp_track_event *e, int before, int hopf,
                             gp_bif_criticality *c, char *why, size_t nwhy) {
  why[0] = 0;
  if (e->type != GP_TRACK_CROSSING || !e->located || !(e->freq > 1e-8)) {
    snprintf(why, nwhy, "not a Hopf point (a located crossing of a complex pair)");
    return 0;
  }
  if (hopf == 2 || (hopf == 0 && before > 0)) {
    snprintf(why, nwhy,
             hopf == 2 ? "not computed (--hopf none)"
                       : "not computed: %d other eigenvalues already have re > 0 (a secondary Hopf point); --hopf all "
                         "computes it",
             before);
    return 0;
  }
  int st = gp_bif_hopf_criticality(p, id, e->param, e->freq, e->mode_index, c);
  if (st)
    snprintf(why, nwhy, "not computed: %s", gp_last_error());
  return !st;
}

int cmd_track(int argc, char **argv) {
  gp_track_opts o;
  gp_track_opts_defaults(&o);
  gp_params p;
  gp_params_init(&p);
  int json = 0, family = (int)o.basis, hopf = 0;
  cli_vary vary[1];
  cli_opt opts[] = {
      {.name = "vary",
       .kind = CLI_VARY,
       .dst = vary,
       .metavar = "NAME=FROM:TO:COUNT[:log]",
       .def = "required",
       .help = "the parameter followed and its grid",
       .lim = {.min_count = 2, .max_count = TRACK_MAX_POINTS, .distinct = 1}},
      {.name = "modes",
       .kind = CLI_INT,
       .dst = &o.nmodes,
       .metavar = "K",
       .def = "6",
       .help = "the least-stable eigenvalues followed",
       .lo = 1,
       .hi = GP_SPECTRUM_MODES_MAX},
      {.name = "basis",
       .kind = CLI_INT,
       .dst = &o.nbasis,
       .metavar = "N",
       .def = "48",
       .help = "basis size of the dense solves (given, or --family: the pencil even where exact mode systems "
               "exist)",
       .lo = 2,
       .hi = 2000},
      {.name = "family",
       .kind = CLI_ENUM,
       .dst = &family,
       .words = family_words,
       .def = "cosine",
       .help = "basis family"},
      {.name = "xtol",
       .kind = CLI_DOUBLE,
       .dst = &o.xtol,
       .metavar = "T",
       .def = "1e-12",
       .help = "tolerance of an event's location in the parameter (relative, absolute below 1)",
       .lo = 0,
       .lo_open = 1,
       .hi = 1e-2,
       .hi_open = 1},
      {.name = "hopf",
       .kind = CLI_ENUM,
       .dst = &hopf,
       .words = hopf_words,
       .def = "first",
       .help = "first Lyapunov coefficient of the Hopf points: where the steady state loses stability (no other "
               "eigenvalue with re > 0), at every one, or none"},
      CLI_JSON_OPT(json),
  };
  cli_cmd c = {.name = "track",
               .summary = "Follow the least-stable eigenvalues along a parameter (matched by eigenvector overlap) and "
                          "locate where a real pair merges and where a real part crosses zero. Each row also "
                          "counts, over the whole spectrum, the eigenvalues with re > 0 (unstable) and the complex "
                          "pairs (pairs; with rho_bc = neumann, near: the pairs in a small box about the real roots' "
                          "accumulation point, counted apart, their merges not located).",
               .params = 1,
               .example = "growphase track zeta=2 --vary kappa=0.05:0.5:10 --modes 4",
               .opts = opts,
               .nopts = CLI_NOPTS(opts)};
  int rc = cli_parse_params(&c, argc, argv, &p);
  if (rc)
    return rc == CLI_EXIT_HELP ? 0 : rc;
  o.fixed = cli_find(&c, "basis")->given > 0 || cli_find(&c, "family")->given > 0;
  o.basis = (gp_spectrum_basis)family;
  o.keep_partial =
      !json; /* the text table shows the path up to a refusal; --json keeps its contract (the error only) */
  int id = vary[0].id, count = (int)vary[0].g.count;
  double *v = malloc((size_t)count * sizeof *v);
  if (!v)
    return cli_fail(gp_error(GP_ENOMEM, "track: no memory for %d values", count));
  for (int i = 0; i < count; i++)
    v[i] = gp_grid_point(&vary[0].g, i); /* the formula of gp_grid.h, as sweep, scaling, profile */
  gp_track_result r;
  int st = gp_spectrum_track(&p, id, v, count, &o, &r);
  free(v);
  if (st)
    return cli_fail(st);
  const char *pname = gp_param_info_of(id)->name;
  int K = r.K;
  /* other eigenvalues with re > 0 at each event: the count at the first step and the crossings before it */
  int *others = malloc(((size_t)r.nevents + 1) * sizeof *others);
  if (!others) {
    gp_track_result_free(&r);
    return cli_fail(gp_error(GP_ENOMEM, "track: no memory for %d events", r.nevents));
  }
  for (int q = 0, u = r.unstable[0]; q < r.nevents; q++) {
    const gp_track_event *e = &r.ev[q];
    int d = e->type == GP_TRACK_CROSSING && e->located ? (e->freq > 0 ? 2 : 1) : 0;
    others[q] = e->to_complex ? u : u - d;
    if (others[q] < 0)
      others[q] = 0;
    u += e->to_complex ? d : -d;
  }
  char method[400];
  if (r.method == GP_METHOD_CLOSED_FORM)
    snprintf(method, sizeof method, "closed_form (every mode's 2x2 system, n <= %d counted)", r.modes_counted);
  else if (r.method == GP_METHOD_DISPERSION)
    snprintf(method, sizeof method,
             "dispersion (argument principle; pairs: every complex pair with im > %.1e but those in the box "
             "|re - mu*| < 0.2 |mu*|, im < 0.05 |mu*| about the real roots' accumulation point mu*, their merges "
             "located; near: the pairs in that box, counted at each value, their merges not located; %d pieces "
             "where a complex root crossed the box's edge)",
             r.pairs_min_im, r.pairs_edge);
  else
    snprintf(method, sizeof method, "galerkin %s N = %d", gp_spectrum_basis_name(o.basis), o.nbasis);
  if (json) {
    cJSON *root = cJSON_CreateObject();
    cJSON_AddStringToObject(root, "command", "track");
    cJSON_AddStringToObject(root, "parameter", pname);
    cJSON_AddNumberToObject(root, "modes", K);
    cJSON_AddNumberToObject(root, "basis", o.nbasis);
    cJSON_AddStringToObject(root, "method",
                            r.method == GP_METHOD_CLOSED_FORM  ? "closed_form"
                            : r.method == GP_METHOD_DISPERSION ? "dispersion"
                                                               : "galerkin");
    if (r.method == GP_METHOD_DISPERSION) {
      cJSON_AddNumberToObject(root, "pairs_min_im", r.pairs_min_im);
      cJSON_AddNumberToObject(root, "pairs_edge_crossings", r.pairs_edge);
      cJSON_AddBoolToObject(root, "pairs_complete", isnan(r.pairs_stop));
      if (!isnan(r.pairs_stop)) {
        cJSON_AddNumberToObject(root, "pairs_stop", r.pairs_stop);
        cJSON_AddStringToObject(root, "pairs_stop_reason", r.pairs_why);
      }
    }
    cJSON_AddStringToObject(root, "method_detail", method);
    cJSON_AddNumberToObject(root, "events_dropped", r.events_dropped);
    if (r.method == GP_METHOD_GALERKIN) {
      cJSON_AddBoolToObject(root, "counts_complete", !(r.band_reach > r.basis_reach));
      cJSON_AddNumberToObject(root, "basis_reach", r.basis_reach);
      if (r.band_reach > 0)
        cJSON_AddNumberToObject(root, "band_reach", r.band_reach);
    }
    cJSON *steps = cJSON_AddArrayToObject(root, "steps");
    for (int i = 0; i < r.nsteps; i++) {
      cJSON *s = cJSON_CreateObject();
      char pv[40]; /* round-trip digits: cJSON's own 15 may be an ulp off, and the grid must read back exactly */
      cli_num(pv, sizeof pv, r.param[i]);
      cJSON_AddRawToObject(s, pname, pv);
      cJSON *ev = cJSON_AddArrayToObject(s, "eigenvalues");
      for (int j = 0; j < K; j++) {
        cJSON *x = cJSON_CreateObject();
        cJSON_AddNumberToObject(x, "re", r.re[(size_t)i * K + j]);
        cJSON_AddNumberToObject(x, "im", r.im[(size_t)i * K + j]);
        cJSON_AddNumberToObject(x, "overlap", r.overlap[(size_t)i * K + j]);
        if (r.mode_index[(size_t)i * K + j] > 0)
          cJSON_AddNumberToObject(x, "mode_index", r.mode_index[(size_t)i * K + j]);
        else
          cJSON_AddNullToObject(x, "mode_index");
        cJSON_AddItemToArray(ev, x);
      }
      cJSON_AddNumberToObject(s, "unstable", r.unstable[i]);
      if (r.pairs[i] >= 0)
        cJSON_AddNumberToObject(s, "complex_pairs", r.pairs[i]);
      else /* not followed here (near c -> 1, too costly): unknown */
        cJSON_AddNullToObject(s, "complex_pairs");
      if (r.pairs_near && r.pairs_near[i] >= 0)
        cJSON_AddNumberToObject(s, "complex_pairs_near", r.pairs_near[i]);
      else if (r.pairs_near) /* no disc about mu* proven to hold only real roots, or no contour usable */
        cJSON_AddNullToObject(s, "complex_pairs_near");
      cJSON_AddBoolToObject(s, "stable", r.unstable[i] == 0);
      cJSON_AddItemToArray(steps, s);
    }
    cJSON *evs = cJSON_AddArrayToObject(root, "events");
    for (int q = 0; q < r.nevents; q++) {
      const gp_track_event *e = &r.ev[q];
      cJSON *x = cJSON_CreateObject();
      cJSON_AddStringToObject(x, "type", e->type == GP_TRACK_MERGE ? "merge" : "crossing");
      cJSON_AddStringToObject(x, "what", event_text(e));
      cJSON_AddNumberToObject(x, pname, e->param);
      cJSON_AddNumberToObject(x, "bracket", e->bracket);
      if (e->mode >= 0)
        cJSON_AddNumberToObject(x, "mode", e->mode + 1);
      else /* the event's root joined no column (not continued past its interval) */
        cJSON_AddNullToObject(x, "mode");
      cJSON_AddNumberToObject(x, "re", e->re);
      cJSON_AddNumberToObject(x, "im", e->im);
      if (e->mode_index > 0)
        cJSON_AddNumberToObject(x, "mode_index", e->mode_index);
      else
        cJSON_AddNullToObject(x, "mode_index");
      cJSON_AddNumberToObject(x, "frequency", e->freq);
      cJSON_AddStringToObject(x, "found_by", e->counted ? "whole-spectrum count" : "tracked mode");
      cJSON_AddBoolToObject(x, "located", e->located);
      gp_bif_criticality cr;
      char why[256];
      if (track_criticality(&p, id, e, others[q], hopf, &cr, why, sizeof why)) {
        cJSON_AddNumberToObject(x, "lyapunov", cr.l1);
        cJSON_AddNumberToObject(x, "lyapunov_err", cr.l1_err);
        cJSON_AddStringToObject(x, "criticality", gp_bif_verdict_word(cr.verdict));
        cJSON_AddNumberToObject(x, "lyapunov_mesh", cr.N2);
        cJSON_AddNumberToObject(x, "other_unstable_eigenvalues", cr.others_unstable);
      } else if (e->type == GP_TRACK_CROSSING && e->located && e->freq > 1e-8) {
        cJSON_AddNullToObject(x, "lyapunov");
        cJSON_AddStringToObject(x, "criticality", why);
      }
      cJSON_AddItemToArray(evs, x);
    }
    int jst = cli_json_write(stdout, root, "track");
    if (jst)
      return cli_fail(jst);
  } else {
    printf("%-14s", pname);
    for (int j = 0; j < K; j++) {
      /* The column's n where it joins the tracked set (a column added by an event has no value before). */
      int i0 = 0;
      while (i0 < r.nsteps - 1 && isnan(r.re[(size_t)i0 * K + j]))
        i0++;
      int n0 = r.mode_index[(size_t)i0 * K + j];
      char nb[16] = "?"; /* a column with no value at any grid point (only at its events) */
      if (n0 > 0)
        snprintf(nb, sizeof nb, "%d", n0);
      printf("  col %-2d n = %-3s (re, im)%6s", j + 1, nb, "");
    }
    printf("  min overlap  unstable  pairs%s\n", r.pairs_near ? "  near" : "");
    for (int i = 0; i < r.nsteps; i++) {
      double mo = 1;
      printf("%-14.8g", r.param[i]);
      for (int j = 0; j < K; j++) {
        if (isnan(r.re[(size_t)i * K + j])) /* not tracked yet at this step (joins at a later event) */
          printf("  %-13s %-13s", "-", "-");
        else
          printf("  %+.6e %+.6e", r.re[(size_t)i * K + j], r.im[(size_t)i * K + j]);
        if (!isnan(r.overlap[(size_t)i * K + j]))
          mo = fmin(mo, r.overlap[(size_t)i * K + j]);
      }
      char pb[16] = "?"; /* not followed there (the note below says why) */
      if (r.pairs[i] >= 0)
        snprintf(pb, sizeof pb, "%d", r.pairs[i]);
      char nr[24] = ""; /* the near pairs (dispersion): ? where unknown */
      if (r.pairs_near && r.pairs_near[i] >= 0)
        snprintf(nr, sizeof nr, "  %d", r.pairs_near[i]);
      else if (r.pairs_near)
        snprintf(nr, sizeof nr, "  ?");
      printf("  %.4f       %-8d  %-5s%s\n", mo, r.unstable[i], pb, nr);
    }
    printf("\nmethod %s\nevents (%d):\n", method, r.nevents);
    for (int q = 0; q < r.nevents; q++) {
      const gp_track_event *e = &r.ev[q];
      char b[40], col[16];
      cli_num(b, sizeof b, e->param);
      if (e->mode >= 0)
        snprintf(col, sizeof col, "%d", e->mode + 1);
      else /* the event's root joined no column */
        snprintf(col, sizeof col, "-");
      printf("  %s = %-22s col %-2s n = %-3d %-46s mu = %+.10e %+.10ei (bracket %.1e)\n", pname, b, col, e->mode_index,
             event_text(e), e->re, e->im, e->bracket);
      gp_bif_criticality cr;
      char why[256];
      if (track_criticality(&p, id, e, others[q], hopf, &cr, why, sizeof why))
        printf("    Hopf: l1 = %.8g +- %.1e (%s; semi-discrete model N = %d, %d; %d other eigenvalues with re > 0)\n",
               cr.l1, cr.l1_err, gp_bif_verdict_word(cr.verdict), cr.N1, cr.N2, cr.others_unstable);
      else if (e->type == GP_TRACK_CROSSING && e->located && e->freq > 1e-8)
        printf("    Hopf: l1 %s\n", why);
    }
  }
  if (r.method == GP_METHOD_DISPERSION && !isnan(r.pairs_stop))
    fprintf(stderr,
            "growphase: note: the complex pairs (and merges) are not followed from %s = %.17g on (shown ?, null "
            "in JSON): %s; the unstable count and the crossings are complete\n",
            pname, r.pairs_stop, r.pairs_why);
  int nunres = 0;
  for (int q = 0; q < r.nevents; q++)
    nunres += !r.ev[q].located;
  if (nunres)
    fprintf(stderr,
            "growphase: note: %d of %d count changes cannot be told apart from changes of resolution at %s "
            "(located = false): the counts are those of the resolved eigenvalues only; raise --basis\n",
            nunres, r.nevents, method);
  if (r.band_reach > r.basis_reach)
    fprintf(stderr,
            "growphase: note: cannot tell whether the counts are complete: with rho_bc = rho0 the mode systems "
            "would be unstable or complex up to n = %d on this grid, beyond the n <= %d that %s resolves; the "
            "counts and events are those of the resolved modes (--basis %d or more, or rho_bc = rho0, which "
            "counts every mode exactly)\n",
            r.band_reach, r.basis_reach, method, 2 * r.band_reach + 2);
  if (r.events_dropped)
    fprintf(stderr, "growphase: note: %d more events were found than the %d stored; split the range\n",
            r.events_dropped, GP_TRACK_EVENTS_MAX);
  free(others);
  int ret = 0;
  if (r.partial) {
    /* the table above ends early: said on standard output too, so that a saved table cannot pass as whole */
    char b[40];
    cli_num(b, sizeof b, r.partial_stop);
    printf("\nSTOPPED EARLY: the path above ends at %s = %.17g; %s = %s and beyond were not reached (see the "
           "error)\n",
           pname, r.param[r.nsteps - 1], pname, b);
    ret = cli_fail(gp_error(r.partial_status, "%s (the rows and events printed are complete up to %s = %.17g)",
                            r.partial_why, pname, r.param[r.nsteps - 1]));
  }
  gp_track_result_free(&r);
  return ret;
}
