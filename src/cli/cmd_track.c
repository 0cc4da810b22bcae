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
#include "growphase/gp_spectrum.h"
#include "growphase/gp_status.h"

#define TRACK_MAX_POINTS 100000

static const char *event_text(const gp_track_event *e) {
  if (e->type == GP_TRACK_MERGE)
    return e->to_complex ? "merge: real pair -> complex pair" : "split: complex pair -> real pair";
  return e->to_complex ? "crossing: re goes - -> + (loss of stability)" : "crossing: re goes + -> - (stabilised)";
}

int cmd_track(int argc, char **argv) {
  gp_track_opts o;
  gp_track_opts_defaults(&o);
  gp_params p;
  gp_params_init(&p);
  int json = 0, id = -1, count = 0, logsp = 0;
  double from = 0, to = 0;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    if (!strcmp(a, "--json"))
      json = 1;
    else if (!strcmp(a, "--vary") && i + 1 < argc) {
      const char *v = argv[++i], *eq = strchr(v, '=');
      char name[64];
      if (!eq || (size_t)(eq - v) >= sizeof name)
        return cli_usage_error("track: --vary %s must be NAME=FROM:TO:COUNT[:log]", v);
      memcpy(name, v, (size_t)(eq - v));
      name[eq - v] = '\0';
      id = gp_param_lookup(name);
      if (id < 0)
        return cli_usage_error("track: --vary: unknown parameter %s (known: %s)", name, gp_param_names());
      char *end;
      from = strtod(eq + 1, &end);
      if (*end != ':')
        return cli_usage_error("track: --vary %s must be NAME=FROM:TO:COUNT[:log]", v);
      to = strtod(end + 1, &end);
      if (*end != ':')
        return cli_usage_error("track: --vary %s must be NAME=FROM:TO:COUNT[:log]", v);
      long c = strtol(end + 1, &end, 10);
      if (!strcmp(end, ":log"))
        logsp = 1;
      else if (*end)
        return cli_usage_error("track: --vary %s must be NAME=FROM:TO:COUNT[:log]", v);
      if (c < 2 || c > TRACK_MAX_POINTS || !(from != to) || !isfinite(from) || !isfinite(to) ||
          (logsp && !(from > 0 && to > 0)))
        return cli_usage_error("track: --vary %s: COUNT must be an integer from 2 to %d, FROM != TO, and both > 0 "
                               "with :log",
                               v, TRACK_MAX_POINTS);
      count = (int)c;
    } else if (!strcmp(a, "--modes") && i + 1 < argc) {
      char *end;
      long v = strtol(argv[++i], &end, 10);
      if (*end || v < 1 || v > GP_SPECTRUM_MODES_MAX)
        return cli_usage_error("track: --modes %s must be an integer from 1 to %d", argv[i], GP_SPECTRUM_MODES_MAX);
      o.nmodes = (int)v;
    } else if (!strcmp(a, "--basis") && i + 1 < argc) {
      char *end;
      long v = strtol(argv[++i], &end, 10);
      if (*end || v < 2 || v > 2000)
        return cli_usage_error("track: --basis %s must be an integer from 2 to 2000", argv[i]);
      o.nbasis = (int)v;
    } else if (!strcmp(a, "--family") && i + 1 < argc) {
      const char *f = argv[++i];
      int b = gp_spectrum_basis_parse(f);
      if (b < 0)
        return cli_usage_error("track: --family %s must be cosine or poly", f);
      o.basis = (gp_spectrum_basis)b;
    } else if (!strcmp(a, "--xtol") && i + 1 < argc) {
      char *end;
      o.xtol = strtod(argv[++i], &end);
      if (*end || !(o.xtol > 0 && o.xtol < 1e-2))
        return cli_usage_error("track: --xtol %s must be a number in (0, 0.01)", argv[i]);
    } else if (a[0] == '-' && a[1] == '-') {
      return cli_usage_error("track: unknown or incomplete option %s (options: --vary NAME=FROM:TO:COUNT[:log], "
                             "--modes K, --basis N, --family cosine|poly, --xtol T, --json)",
                             a);
    } else if (strchr(a, '=')) {
      int st = gp_params_assign(&p, a);
      if (st)
        return cli_fail(st);
    } else {
      return cli_usage_error("track: unexpected argument '%s' (give name=value parameters)", a);
    }
  }
  if (id < 0)
    return cli_usage_error("track: --vary NAME=FROM:TO:COUNT is required");
  double *v = malloc((size_t)count * sizeof *v);
  if (!v)
    return cli_fail(gp_error(GP_ENOMEM, "track: no memory for %d values", count));
  for (int i = 0; i < count; i++) {
    double f = (double)i / (count - 1);
    v[i] = i == 0           ? from
           : i == count - 1 ? to
           : logsp          ? exp(log(from) + (log(to) - log(from)) * f)
                            : from * (1 - f) + to * f;
  }
  gp_track_result r;
  int st = gp_spectrum_track(&p, id, v, count, &o, &r);
  free(v);
  if (st)
    return cli_fail(st);
  const char *pname = gp_param_info_of(id)->name;
  int K = r.K;
  if (json) {
    cJSON *root = cJSON_CreateObject();
    cJSON_AddStringToObject(root, "command", "track");
    cJSON_AddStringToObject(root, "parameter", pname);
    cJSON_AddNumberToObject(root, "modes", K);
    cJSON_AddNumberToObject(root, "basis", o.nbasis);
    cJSON *steps = cJSON_AddArrayToObject(root, "steps");
    for (int i = 0; i < r.nsteps; i++) {
      cJSON *s = cJSON_CreateObject();
      cJSON_AddNumberToObject(s, pname, r.param[i]);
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
      cJSON_AddNumberToObject(s, "complex_pairs", r.pairs[i]);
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
      cJSON_AddNumberToObject(x, "mode", e->mode + 1);
      cJSON_AddNumberToObject(x, "re", e->re);
      cJSON_AddNumberToObject(x, "im", e->im);
      if (e->mode_index > 0)
        cJSON_AddNumberToObject(x, "mode_index", e->mode_index);
      else
        cJSON_AddNullToObject(x, "mode_index");
      cJSON_AddNumberToObject(x, "frequency", e->freq);
      cJSON_AddStringToObject(x, "found_by", e->counted ? "whole-spectrum count" : "tracked mode");
      cJSON_AddItemToArray(evs, x);
    }
    char *txt = cJSON_Print(root);
    cJSON_Delete(root);
    if (txt)
      printf("%s\n", txt);
    free(txt);
  } else {
    printf("%-14s", pname);
    for (int j = 0; j < K; j++)
      printf("  col %-2d n = %-3d (re, im)%6s", j + 1, r.mode_index[j] > 0 ? r.mode_index[j] : 0, "");
    printf("  min overlap  unstable  pairs\n");
    for (int i = 0; i < r.nsteps; i++) {
      double mo = 1;
      printf("%-14.8g", r.param[i]);
      for (int j = 0; j < K; j++) {
        printf("  %+.6e %+.6e", r.re[(size_t)i * K + j], r.im[(size_t)i * K + j]);
        if (!isnan(r.overlap[(size_t)i * K + j]))
          mo = fmin(mo, r.overlap[(size_t)i * K + j]);
      }
      printf("  %.4f       %-8d  %d\n", mo, r.unstable[i], r.pairs[i]);
    }
    printf("\nevents (%d):\n", r.nevents);
    for (int q = 0; q < r.nevents; q++) {
      const gp_track_event *e = &r.ev[q];
      char b[40];
      cli_num(b, sizeof b, e->param);
      printf("  %s = %-22s col %-2d n = %-3d %-46s mu = %+.10e %+.10ei (bracket %.1e)\n", pname, b, e->mode + 1,
             e->mode_index, event_text(e), e->re, e->im, e->bracket);
    }
  }
  gp_track_result_free(&r);
  return 0;
}
