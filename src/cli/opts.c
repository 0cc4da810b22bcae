/* opts.c - the one option parser of the growphase command (opts.h). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "growphase/gp_status.h"
#include "opts.h"

int cli_is_stdout(const char *path) { return path && strcmp(path, "-") == 0; }

cli_opt *cli_find(cli_cmd *c, const char *name) {
  for (int i = 0; i < c->nopts; i++)
    if (!strcmp(c->opts[i].name, name))
      return &c->opts[i];
  return NULL;
}

/* ---- text of an option for usage and help -------------------------------- */

static void words_text(char *b, size_t n, const char *const *w, const char *sep) {
  size_t off = 0;
  b[0] = '\0';
  for (int k = 0; w && w[k] && off < n; k++)
    off += (size_t)snprintf(b + off, n - off, "%s%s", k ? sep : "", w[k]);
}

static void num_text(char *b, size_t n, double v) {
  if (isinf(v))
    snprintf(b, n, "%s", v > 0 ? "inf" : "-inf");
  else
    snprintf(b, n, "%.15g", v);
}

/* The value placeholder: the words of an enum, else the metavar. */
static void metavar(char *b, size_t n, const cli_opt *o) {
  if (o->kind == CLI_ENUM && !o->metavar)
    words_text(b, n, o->words, "|");
  else
    snprintf(b, n, "%s", o->metavar ? o->metavar : "VALUE");
}

static const char *grid_form(const cli_opt *o) {
  return o->lim.log_only      ? "FROM:TO:COUNT[:log] (log-spaced)"
         : o->lim.default_log ? "FROM:TO:COUNT[:lin] (log-spaced unless :lin)"
                              : "FROM:TO:COUNT[:log]";
}

/* Print text from column col, wrapped at 100 columns with continuation lines indented by `indent`. */
static void wrap(FILE *f, int col, int indent, const char *text) {
  const char *s = text;
  while (*s) {
    size_t w = strcspn(s, " ");
    if (col > indent && col + 1 + (int)w > 100) {
      fprintf(f, "\n%*s", indent, "");
      col = indent;
    } else if (col > 0) {
      fputc(' ', f);
      col++;
    }
    fprintf(f, "%.*s", (int)w, s);
    col += (int)w;
    s += w;
    while (*s == ' ')
      s++;
  }
  fputc('\n', f);
}

/* The allowed values, as text. */
static void range_text(char *b, size_t n, const cli_opt *o) {
  char lo[32], hi[32], w[256];
  num_text(lo, sizeof lo, o->lo);
  num_text(hi, sizeof hi, o->hi);
  switch (o->kind) {
  case CLI_FLAG:
    snprintf(b, n, "a flag");
    break;
  case CLI_INT:
    snprintf(b, n, "an integer from %s to %s", lo, hi);
    break;
  case CLI_DOUBLE:
    if (isinf(o->hi))
      snprintf(b, n, "a number %s %s", o->lo_open ? ">" : ">=", lo);
    else
      snprintf(b, n, "a number in %s%s, %s%s", o->lo_open ? "(" : "[", lo, hi, o->hi_open ? ")" : "]");
    break;
  case CLI_ENUM:
    words_text(w, sizeof w, o->words, ", ");
    snprintf(b, n, "one of %s", w);
    break;
  case CLI_STRING:
    snprintf(b, n, "text");
    break;
  case CLI_OUTPUT:
    snprintf(b, n, "a file (written whole or not at all), or - for standard output");
    break;
  case CLI_GRID:
  case CLI_VARY: {
    long mx = o->lim.max_count ? o->lim.max_count : 10000000;
    long mn = o->lim.max_count ? o->lim.min_count : 1;
    snprintf(b, n, "%s%s, COUNT from %ld to %ld%s", o->kind == CLI_VARY ? "NAME=" : "", grid_form(o), mn, mx,
             o->lim.distinct ? ", FROM != TO" : "");
    break;
  }
  }
}

/* "only with --scheme accurate" for each condition. */
static void cond_text(char *b, size_t n, const cli_cmd *c, const cli_opt *o) {
  size_t off = 0;
  b[0] = '\0';
  for (int k = 0; k < 2; k++) {
    if (!o->cond[k].sel)
      continue;
    const cli_opt *s = cli_find((cli_cmd *)c, o->cond[k].sel);
    if (!s)
      continue;
    off += (size_t)snprintf(b + off, n > off ? n - off : 0, "%sonly with --%s ", off ? "; " : "", s->name);
    int first = 1;
    for (int w = 0; s->words && s->words[w]; w++)
      if (o->cond[k].mask & (1u << w)) {
        off += (size_t)snprintf(b + off, n > off ? n - off : 0, "%s%s", first ? "" : "|", s->words[w]);
        first = 0;
      }
  }
}

void cli_usage_line(FILE *f, const cli_cmd *c) {
  fprintf(f, "growphase %s", c->name);
  if (c->positional) {
    if (c->min_pos > 0)
      fprintf(f, " %s%s", c->positional, c->max_pos < 0 ? "..." : "");
    else
      fprintf(f, " [%s%s]", c->positional, c->max_pos < 0 ? "..." : "");
  }
  if (c->params)
    fprintf(f, " [name=value ...]");
  for (int i = 0; i < c->nopts; i++) {
    const cli_opt *o = &c->opts[i];
    char mv[256];
    metavar(mv, sizeof mv, o);
    int required = o->def && !strcmp(o->def, "required");
    fprintf(f, " %s--%s%s%s%s", required ? "" : "[", o->name, o->kind == CLI_FLAG ? "" : " ",
            o->kind == CLI_FLAG ? "" : mv, required ? "" : "]");
    if (o->max > 1)
      fprintf(f, " [--%s ...]", o->name);
  }
  fprintf(f, "\n");
}

void cli_help(FILE *f, const cli_cmd *c) {
  fprintf(f, "usage: ");
  cli_usage_line(f, c);
  fprintf(f, "\n");
  wrap(f, 0, 0, c->summary);
  if (c->positional || c->params) {
    fprintf(f, "\narguments:\n");
    if (c->positional) {
      char t[400];
      snprintf(t, sizeof t, "%s (%s)", c->pos_help ? c->pos_help : "",
               c->max_pos < 0    ? "one or more"
               : c->min_pos == 0 ? "optional, at most one"
                                 : "exactly one");
      fprintf(f, "  %-26s", c->positional);
      wrap(f, 28, 29, t);
    }
    if (c->params) {
      fprintf(f, "  %-26s", "name=value");
      wrap(f, 28, 29, "a model parameter, each name at most once (`growphase eval --list` lists them)");
    }
  }
  fprintf(f, "\noptions:\n");
  fprintf(f, "  %-26s this help\n", "-h, --help");
  for (int i = 0; i < c->nopts; i++) {
    const cli_opt *o = &c->opts[i];
    char mv[256], head[300], rng[300], cond[300], t[1200];
    metavar(mv, sizeof mv, o);
    snprintf(head, sizeof head, "--%s%s%s", o->name, o->kind == CLI_FLAG ? "" : " ", o->kind == CLI_FLAG ? "" : mv);
    range_text(rng, sizeof rng, o);
    cond_text(cond, sizeof cond, c, o);
    if (strlen(head) > 26)
      fprintf(f, "  %s\n  %-26s", head, "");
    else
      fprintf(f, "  %-26s", head);
    wrap(f, 28, 29, o->help);
    snprintf(t, sizeof t, "default: %s; allowed: %s%s", o->def && o->def[0] ? o->def : "none", rng,
             o->max > 1 ? "; may be given twice" : "");
    fprintf(f, "  %-26s", "");
    wrap(f, 28, 31, t);
    if (cond[0]) {
      snprintf(t, sizeof t, "applies %s%s%s", cond, o->why ? ": " : "", o->why ? o->why : "");
      fprintf(f, "  %-26s", "");
      wrap(f, 28, 31, t);
    }
  }
  if (c->notes) {
    fprintf(f, "\n");
    wrap(f, 0, 0, c->notes);
  }
  fprintf(f, "\nexample:\n  %s\n", c->example);
}

/* ---- parsing -------------------------------------------------------------- */

static int opt_error(const cli_cmd *c, const char *fmt, const char *a1, const char *a2) {
  char msg[1024];
  snprintf(msg, sizeof msg, fmt, a1, a2);
  return cli_usage_error("%s: %s", c->name, msg);
}

static int list_options_error(const cli_cmd *c, const char *what, const char *arg) {
  char list[4096];
  size_t off = 0;
  list[0] = '\0';
  for (int i = 0; i < c->nopts && off < sizeof list - 300; i++) {
    char mv[256];
    metavar(mv, sizeof mv, &c->opts[i]);
    off += (size_t)snprintf(list + off, sizeof list - off, "%s--%s%s%s", i ? ", " : "", c->opts[i].name,
                            c->opts[i].kind == CLI_FLAG ? "" : " ", c->opts[i].kind == CLI_FLAG ? "" : mv);
  }
  return cli_usage_error("%s: %s %s (options: %s%s-h); `growphase %s --help` describes them", c->name, what, arg, list,
                         c->nopts ? ", " : "", c->name);
}

/* Set option o from text v; 0 or the exit code 2 (message printed). */
static int set_value(const cli_cmd *c, cli_opt *o, const char *v) {
  char rng[300];
  range_text(rng, sizeof rng, o);
  char opt[80];
  snprintf(opt, sizeof opt, "--%s", o->name);
  switch (o->kind) {
  case CLI_FLAG:
    *(int *)o->dst = o->ival;
    return 0;
  case CLI_INT: {
    char *end;
    errno = 0;
    long x = strtol(v, &end, 10);
    if (!*v || *end || errno || (double)x < o->lo || (double)x > o->hi)
      return cli_usage_error("%s: %s %s must be %s", c->name, opt, v, rng);
    *(int *)o->dst = (int)x;
    return 0;
  }
  case CLI_DOUBLE: {
    char *end;
    double x = strtod(v, &end);
    int ok =
        *v && !*end && isfinite(x) && (o->lo_open ? x > o->lo : x >= o->lo) && (o->hi_open ? x < o->hi : x <= o->hi);
    if (!ok)
      return cli_usage_error("%s: %s %s must be %s", c->name, opt, v, rng);
    *(double *)o->dst = x;
    return 0;
  }
  case CLI_ENUM:
    for (int k = 0; o->words[k]; k++)
      if (!strcmp(o->words[k], v)) {
        *(int *)o->dst = k;
        return 0;
      }
    return cli_usage_error("%s: %s %s must be %s", c->name, opt, v, rng);
  case CLI_STRING:
  case CLI_OUTPUT:
    if (!*v)
      return cli_usage_error("%s: %s needs a non-empty value", c->name, opt);
    *(const char **)o->dst = v;
    return 0;
  case CLI_GRID:
  case CLI_VARY: {
    gp_grid_limits lim = o->lim;
    if (!lim.max_count)
      gp_grid_limits_init(&lim), lim.default_log = o->lim.default_log, lim.distinct = o->lim.distinct;
    gp_grid *g;
    char what[160];
    const char *spec = v;
    if (o->kind == CLI_VARY) {
      cli_vary *vy = (cli_vary *)o->dst + (o->given - 1);
      const char *eq = strchr(v, '=');
      char name[64];
      size_t len = eq ? (size_t)(eq - v) : 0;
      if (!eq || len == 0 || len >= sizeof name)
        return cli_usage_error("%s: %s %s: expected NAME=%s", c->name, opt, v, grid_form(o));
      memcpy(name, v, len);
      name[len] = '\0';
      vy->id = gp_param_lookup(name);
      if (vy->id < 0)
        return cli_usage_error("%s: %s: unknown parameter '%s'; known parameters: %s", c->name, opt, name,
                               gp_param_names());
      snprintf(what, sizeof what, "%s: %s %s", c->name, opt, name);
      spec = eq + 1;
      g = &vy->g;
    } else {
      snprintf(what, sizeof what, "%s: %s", c->name, opt);
      g = o->dst;
    }
    lim.log_only = o->lim.log_only;
    if (gp_grid_parse(spec, what, &lim, g) != GP_OK) {
      fprintf(stderr, "growphase: error: %s\n", gp_last_error());
      return 2;
    }
    return 0;
  }
  }
  return 2;
}

/* The word index an enum option holds (-1: none). */
static int enum_value(const cli_opt *s) { return s && s->kind == CLI_ENUM && s->dst ? *(int *)s->dst : -1; }

/* Does option o apply?  Else *sel and *mask are the condition that fails (its selector and mask). */
static int applies(cli_cmd *c, const cli_opt *o, int depth, const cli_opt **sel, unsigned *mask) {
  if (depth > 8)
    return 1;
  for (int k = 0; k < 2; k++) {
    if (!o->cond[k].sel)
      continue;
    const cli_opt *s = cli_find(c, o->cond[k].sel);
    const cli_opt *s2;
    unsigned m2;
    if (!s || !applies(c, s, depth + 1, &s2, &m2))
      continue; /* a selector that does not apply does not constrain */
    int v = enum_value(s);
    if (v >= 0 && !(o->cond[k].mask & (1u << v))) {
      *sel = s;
      *mask = o->cond[k].mask;
      return 0;
    }
  }
  return 1;
}

static int check_applicability(cli_cmd *c) {
  for (int i = 0; i < c->nopts; i++) {
    const cli_opt *o = &c->opts[i], *s;
    unsigned mask;
    if (!o->given || applies(c, o, 0, &s, &mask))
      continue;
    char ok[256];
    size_t off = 0;
    ok[0] = '\0';
    for (int w = 0; s->words[w]; w++)
      if (mask & (1u << w))
        off += (size_t)snprintf(ok + off, sizeof ok - off, "%s%s", off ? ", " : "", s->words[w]);
    return cli_usage_error("%s: --%s does not apply to --%s %s: it applies only with --%s %s%s%s", c->name, o->name,
                           s->name, s->words[enum_value(s)], s->name, ok, o->why ? "; " : "", o->why ? o->why : "");
  }
  return 0;
}

int cli_parse(cli_cmd *c, int argc, char **argv, cli_args *a) {
  memset(a, 0, sizeof *a);
  a->pos = calloc((size_t)argc + 1, sizeof *a->pos);
  a->assign = calloc((size_t)argc + 1, sizeof *a->assign);
  if (!a->pos || !a->assign) {
    cli_args_free(a);
    return cli_usage_error("out of memory");
  }
  for (int i = 0; i < c->nopts; i++)
    c->opts[i].given = 0;
  unsigned char seen[GP_NPARAMS];
  memset(seen, 0, sizeof seen);
  int rc = 0, only_pos = 0;
  for (int i = 1; i < argc && !rc; i++) {
    const char *arg = argv[i];
    if (!only_pos && (!strcmp(arg, "--help") || !strcmp(arg, "-h"))) {
      cli_help(stdout, c);
      cli_args_free(a);
      return CLI_EXIT_HELP;
    }
    if (!only_pos && !strcmp(arg, "--usage")) { /* hidden: `growphase help --usage` */
      cli_usage_line(stdout, c);
      cli_args_free(a);
      return CLI_EXIT_HELP;
    }
    if (!only_pos && !strcmp(arg, "--")) {
      only_pos = 1;
      continue;
    }
    if (!only_pos && arg[0] == '-' && arg[1] != '\0') {
      if (arg[1] != '-') {
        rc = list_options_error(c, "unknown option", arg);
        break;
      }
      const char *nm = arg + 2, *eq = strchr(nm, '=');
      size_t len = eq ? (size_t)(eq - nm) : strlen(nm);
      cli_opt *o = NULL;
      for (int k = 0; k < c->nopts; k++)
        if (strlen(c->opts[k].name) == len && !strncmp(c->opts[k].name, nm, len))
          o = &c->opts[k];
      if (!o) {
        rc = list_options_error(c, "unknown option", arg);
        break;
      }
      int max = o->max > 0 ? o->max : 1;
      if (o->given >= max) {
        rc = max == 1 ? opt_error(c, "option --%s is given twice%s", o->name, "")
                      : opt_error(c, "option --%s may be given at most %s times", o->name, max == 2 ? "two" : "a few");
        break;
      }
      o->given++;
      const char *val = NULL;
      if (o->kind == CLI_FLAG) {
        if (eq) {
          rc = opt_error(c, "option --%s takes no value (got '%s')", o->name, eq + 1);
          break;
        }
      } else if (eq)
        val = eq + 1;
      else if (i + 1 < argc && strncmp(argv[i + 1], "--", 2) != 0)
        val = argv[++i];
      else {
        char mv[256];
        metavar(mv, sizeof mv, o);
        rc = opt_error(c, "option --%s needs a value (%s)", o->name, mv);
        break;
      }
      rc = set_value(c, o, val);
      continue;
    }
    if (c->params && strchr(arg, '=')) {
      const char *eq = strchr(arg, '=');
      char name[64];
      size_t len = (size_t)(eq - arg);
      if (len > 0 && len < sizeof name) {
        memcpy(name, arg, len);
        name[len] = '\0';
        int id = gp_param_lookup(name);
        if (id >= 0 && seen[id]) {
          rc = opt_error(c, "parameter %s is given twice%s", name, "");
          break;
        }
        if (id >= 0)
          seen[id] = 1;
      }
      a->assign[a->nassign++] = arg;
      continue;
    }
    if (!c->positional) {
      rc = opt_error(c, "unexpected argument '%s'%s", arg,
                     c->params ? " (give name=value parameters and options)" : " (it takes options only)");
      break;
    }
    if (c->max_pos >= 0 && a->npos >= c->max_pos) {
      char low[64];
      snprintf(low, sizeof low, "%s", c->positional);
      for (char *p = low; *p; p++)
        *p = (char)(*p >= 'A' && *p <= 'Z' ? *p - 'A' + 'a' : *p);
      rc = cli_usage_error("%s: more than one %s given ('%s' and '%s'); %s takes one", c->name, low, a->pos[0], arg,
                           c->name);
      break;
    }
    a->pos[a->npos++] = arg;
  }
  if (!rc && a->npos < c->min_pos) {
    char low[64];
    snprintf(low, sizeof low, "%s", c->positional);
    for (char *p = low; *p; p++)
      *p = (char)(*p >= 'A' && *p <= 'Z' ? *p - 'A' + 'a' : *p);
    rc = cli_usage_error("%s: name a %s; usage: growphase %s %s ... (`growphase %s --help`)", c->name, low, c->name,
                         c->positional, c->name);
  }
  for (int i = 0; i < c->nopts && !rc; i++)
    if (c->opts[i].def && !strcmp(c->opts[i].def, "required") && !c->opts[i].given) {
      char mv[256];
      metavar(mv, sizeof mv, &c->opts[i]);
      rc = cli_usage_error("%s: --%s %s is required; usage: growphase %s ... --%s %s (`growphase %s --help`)", c->name,
                           c->opts[i].name, mv, c->name, c->opts[i].name, mv, c->name);
    }
  if (!rc)
    rc = check_applicability(c);
  if (rc)
    cli_args_free(a);
  return rc;
}

void cli_args_free(cli_args *a) {
  free(a->pos);
  free(a->assign);
  a->pos = NULL;
  a->assign = NULL;
  a->npos = a->nassign = 0;
}

int cli_apply_params(const cli_args *a, gp_params *p) {
  for (int i = 0; i < a->nassign; i++) {
    int st = gp_params_assign(p, a->assign[i]);
    if (st)
      return cli_fail(st);
  }
  return 0;
}
