/*
 * scene.c - scene files parsed with inih (Debian's libinih).
 *
 * inih calls a handler per key; the handler validates the section and key,
 * refuses duplicates and bad values, and records the first error with the
 * line number, which a custom line reader counts (inih's own handler has no
 * line number in Debian's build).  The reader also refuses over-long lines
 * and binary data, which inih would otherwise split or pass through.
 */
#include <ini.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "growphase/gp_scene.h"
#include "growphase/gp_status.h"

static const char *const claim_names[] = {"none",     "steady_ratio", "threshold", "growth_rate",
                                          "fraction", "mixed",        "oscillates"};

const char *gp_claim_name(gp_claim c) {
  if ((int)c < 0 || (int)c > GP_CLAIM_OSCILLATES)
    return "?";
  return claim_names[c];
}

int gp_claim_lookup(const char *name) {
  for (int i = 0; i <= GP_CLAIM_OSCILLATES; i++)
    if (strcmp(claim_names[i], name) == 0)
      return i;
  return -1;
}

static const struct {
  const char *key;
  unsigned bit;
} question_keys[] = {
    {"steady_size", GP_Q_STEADY_SIZE}, {"growth_rate", GP_Q_GROWTH_RATE}, {"relaxation_rate", GP_Q_RELAXATION_RATE},
    {"spectrum", GP_Q_SPECTRUM},       {"fractions", GP_Q_FRACTIONS},     {"trajectory", GP_Q_TRAJECTORY},
};
#define NQUESTIONS (sizeof question_keys / sizeof question_keys[0])

/* Keys seen so far, for duplicate detection ("section.key"). */
#define MAX_SEEN 256

typedef struct parse_state {
  gp_scene *sc;
  const char *label;
  /* line reader over a string */
  const char *text;
  size_t pos, len;
  int line;
  int failed;
  int fail_line;
  char msg[600];
  char seen[MAX_SEEN][80];
  int nseen;
  int has_section;
} parse_state;

static int fail(parse_state *ps, const char *fmt, const char *a, const char *b) {
  if (!ps->failed) {
    char m[400];
    snprintf(m, sizeof m, fmt, a ? a : "", b ? b : "");
    snprintf(ps->msg, sizeof ps->msg, "%s:%d: %s", ps->label, ps->line, m);
    ps->failed = 1;
    ps->fail_line = ps->line;
  }
  return 0; /* tells inih this line is an error */
}

/* inih reader: one line per call, counting lines; refuses binary data and over-long lines. */
static char *reader(char *str, int num, void *stream) {
  parse_state *ps = stream;
  if (ps->failed || ps->pos >= ps->len)
    return NULL;
  ps->line++;
  size_t n = 0;
  while (ps->pos < ps->len) {
    char c = ps->text[ps->pos++];
    if (c == '\0' || ((unsigned char)c < 0x20 && c != '\n' && c != '\r' && c != '\t')) {
      fail(ps, "binary data (control character) in a scene file%s%s", NULL, NULL);
      return NULL;
    }
    if (n + 1 >= (size_t)num || n + 1 >= GP_SCENE_MAX_LINE) {
      char lim[32];
      snprintf(lim, sizeof lim, "%d", (num < GP_SCENE_MAX_LINE ? num : GP_SCENE_MAX_LINE) - 1);
      fail(ps, "line longer than %s characters%s", lim, NULL);
      return NULL;
    }
    str[n++] = c;
    if (c == '\n')
      break;
  }
  str[n] = '\0';
  return str;
}

static int yes_no(const char *v, int *out) {
  if (!strcasecmp(v, "yes") || !strcasecmp(v, "true") || !strcmp(v, "1")) {
    *out = 1;
    return 1;
  }
  if (!strcasecmp(v, "no") || !strcasecmp(v, "false") || !strcmp(v, "0")) {
    *out = 0;
    return 1;
  }
  return 0;
}

static int handler(void *user, const char *section, const char *name, const char *value) {
  parse_state *ps = user;
  gp_scene *sc = ps->sc;
  if (ps->failed)
    return 0;
  if (!section[0])
    return fail(ps, "key '%s' outside any section (sections: scene, params, left, right, questions)%s", name, NULL);
  char key[80];
  snprintf(key, sizeof key, "%.30s.%.40s", section, name);
  for (int i = 0; i < ps->nseen; i++)
    if (strcmp(ps->seen[i], key) == 0)
      return fail(ps, "key '%s' given twice in section [%s]", name, section);
  if (ps->nseen >= MAX_SEEN)
    return fail(ps, "too many keys (more than 256)%s%s", NULL, NULL);
  snprintf(ps->seen[ps->nseen++], sizeof ps->seen[0], "%s", key);

  if (!strcmp(section, "scene")) {
    if (!strcmp(name, "name"))
      snprintf(sc->name, sizeof sc->name, "%s", value);
    else if (!strcmp(name, "model")) {
      if (strcmp(value, "imposed") && strcmp(value, "active"))
        return fail(ps, "model = '%.60s': must be imposed or active%s", value, NULL);
      snprintf(sc->model, sizeof sc->model, "%s", value);
    } else if (!strcmp(name, "paper"))
      snprintf(sc->paper, sizeof sc->paper, "%s", value);
    else if (!strcmp(name, "claim")) {
      int c = gp_claim_lookup(value);
      if (c < 0)
        return fail(ps,
                    "claim = '%.60s': must be one of none, steady_ratio, threshold, growth_rate, fraction, "
                    "mixed, oscillates%s",
                    value, NULL);
      sc->claim = (gp_claim)c;
    } else if (!strcmp(name, "value")) {
      char *end;
      double x = strtod(value, &end);
      if (end == value || *end || !isfinite(x))
        return fail(ps, "value = '%.60s' is not a finite number%s", value, NULL);
      sc->value = x;
    } else
      return fail(ps, "unknown key '%s' in [scene] (known: name, model, paper, claim, value)%s", name, NULL);
    return 1;
  }
  if (!strcmp(section, "params") || !strcmp(section, "left") || !strcmp(section, "right")) {
    char pname[64];
    if (strcmp(section, "params")) {
      const char *suffix = section[0] == 'l' ? "l" : "r";
      if (!strcmp(name, "L0"))
        snprintf(pname, sizeof pname, "L_%s0", suffix);
      else if (!strcmp(name, "E") || !strcmp(name, "eta") || !strcmp(name, "gamma"))
        snprintf(pname, sizeof pname, "%s_%s", name, suffix);
      else
        return fail(ps, "unknown key '%s' in [%s] (known: E, eta, gamma, L0)", name, section);
    } else
      snprintf(pname, sizeof pname, "%.60s", name);
    int id = gp_param_lookup(pname);
    if (id < 0)
      return fail(ps, "unknown parameter '%s' in [params]; known parameters: %s", name, gp_param_names());
    if ((id == GP_P_SIGMA_B && sc->params.given[GP_P_ZETA]) || (id == GP_P_ZETA && sc->params.given[GP_P_SIGMA_B]))
      return fail(ps,
                  "both sigma_b and zeta given: a scene is driven either by an imposed stress (sigma_b) or by "
                  "activity (zeta)%s%s",
                  NULL, NULL);
    if (sc->params.given[id])
      return fail(ps, "parameter '%s' given twice (in [params] and in a part section)%s", pname, NULL);
    if (gp_params_set(&sc->params, pname, value) != GP_OK)
      return fail(ps, "%s%s", gp_last_error(), NULL);
    return 1;
  }
  if (!strcmp(section, "questions")) {
    if (!strcmp(name, "t_end")) {
      char *end;
      double x = strtod(value, &end);
      if (end == value || *end || !isfinite(x) || !(x > 0))
        return fail(ps, "t_end = '%.60s' must be a finite number > 0%s", value, NULL);
      sc->t_end = x;
      return 1;
    }
    for (size_t i = 0; i < NQUESTIONS; i++)
      if (!strcmp(name, question_keys[i].key)) {
        int b;
        if (!yes_no(value, &b))
          return fail(ps, "%s = '%.60s' must be yes or no", name, value);
        if (b)
          sc->questions |= question_keys[i].bit;
        else
          sc->questions &= ~question_keys[i].bit;
        return 1;
      }
    return fail(ps,
                "unknown question '%s' (known: steady_size, growth_rate, relaxation_rate, spectrum, fractions, "
                "trajectory, t_end)%s",
                name, NULL);
  }
  return fail(ps, "unknown section [%s] (sections: scene, params, left, right, questions)%s", section, NULL);
}

static void scene_init(gp_scene *sc) {
  memset(sc, 0, sizeof *sc);
  sc->value = NAN;
  sc->t_end = NAN;
  gp_params_init(&sc->params);
}

int gp_scene_load_string(const char *text, const char *label, gp_scene *sc) {
  scene_init(sc);
  parse_state *ps = calloc(1, sizeof *ps);
  if (!ps)
    return gp_error(GP_ENOMEM, "out of memory parsing %s", label);
  ps->sc = sc;
  ps->label = label;
  ps->text = text;
  ps->len = strlen(text);
  snprintf(sc->file, sizeof sc->file, "%s", label);
  int r = ini_parse_stream(reader, ps, handler, ps);
  int st = GP_OK;
  if (r != 0 && (!ps->failed || r < ps->fail_line))
    st = gp_error(GP_EPARSE, "%s:%d: malformed line (expected [section], key = value, or a ; comment)", label, r);
  else if (ps->failed)
    st = gp_error(GP_EPARSE, "%s", ps->msg);
  else if (r != 0)
    st = gp_error(GP_EPARSE, "%s:%d: malformed line (expected [section], key = value, or a ; comment)", label, r);
  else if (ps->nseen == 0)
    st = gp_error(GP_EPARSE, "%s: no keys: a scene needs at least [scene] or [params]", label);
  else if (!sc->params.given[GP_P_SIGMA_B] && !sc->params.given[GP_P_ZETA])
    st = gp_error(GP_EPARSE, "%s: no drive: give sigma_b (imposed) or zeta (active) in [params]", label);
  else if (sc->model[0] && strcmp(sc->model, sc->params.given[GP_P_ZETA] ? "active" : "imposed"))
    st = gp_error(GP_EPARSE, "%s: model = %s disagrees with the drive given (%s)", label, sc->model,
                  sc->params.given[GP_P_ZETA] ? "zeta: active" : "sigma_b: imposed");
  if (!st && !sc->model[0])
    snprintf(sc->model, sizeof sc->model, "%s", sc->params.given[GP_P_ZETA] ? "active" : "imposed");
  free(ps);
  return st;
}

int gp_scene_load(const char *path, gp_scene *sc) {
  FILE *f = fopen(path, "rb");
  if (!f)
    return gp_error(GP_EINVAL, "cannot open scene file %s (the file must exist and be readable)", path);
  if (fseek(f, 0, SEEK_END) != 0) {
    fclose(f);
    return gp_error(GP_EIO, "cannot read scene file %s", path);
  }
  long n = ftell(f);
  if (n < 0 || n > (1L << 20)) {
    fclose(f);
    return gp_error(GP_EPARSE, "%s: larger than 1 MiB, not a scene file", path);
  }
  rewind(f);
  char *buf = malloc((size_t)n + 1);
  if (!buf) {
    fclose(f);
    return gp_error(GP_ENOMEM, "out of memory reading %s", path);
  }
  size_t got = fread(buf, 1, (size_t)n, f);
  fclose(f);
  if (got != (size_t)n) {
    free(buf);
    return gp_error(GP_EIO, "cannot read scene file %s", path);
  }
  buf[n] = '\0';
  if (memchr(buf, '\0', (size_t)n)) {
    free(buf);
    return gp_error(GP_EPARSE, "%s: binary data (NUL byte) in a scene file", path);
  }
  int st = gp_scene_load_string(buf, path, sc);
  free(buf);
  return st;
}
