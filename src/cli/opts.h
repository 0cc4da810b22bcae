/*
 * opts.h - the one option parser of the growphase command.
 *
 * Every command describes its options as a table (in the manner of SUNDIALS'
 * arkode_cli.c): long name, kind, where the value goes, default and range
 * text, help, and when the option applies.  cli_parse reads argv against the
 * table: `--opt value` and `--opt=value`, `-h`/`--help`, positionals (the
 * scene or quantity) and name=value parameters.  Every argv element is
 * accounted for: an unknown option, a missing or bad value, an option or
 * parameter given twice, too many positionals, or an option that does not
 * apply to the chosen scheme/solver/quantity is an error (exit 2) that says
 * why.
 *
 * Applicability is data: an option has up to two conditions {selector,
 * mask}; the selector is an enum option of the same table and the mask the
 * set of its words under which the option applies.  A condition whose
 * selector does not itself apply is not checked.
 */
#ifndef GP_CLI_OPTS_H
#define GP_CLI_OPTS_H

#include <stdio.h>

#include "growphase/gp_grid.h"
#include "growphase/gp_params.h"

typedef enum cli_kind {
  CLI_FLAG,   /* no value: *(int *)dst = ival */
  CLI_INT,    /* integer in [lo, hi]: int */
  CLI_DOUBLE, /* finite number in the range lo, hi (lo_open, hi_open): double */
  CLI_ENUM,   /* a word of `words`: int (its index) */
  CLI_STRING, /* any text: const char * */
  CLI_OUTPUT, /* a path, "-" for standard output: const char * */
  CLI_GRID,   /* FROM:TO:COUNT[:log]: gp_grid */
  CLI_VARY    /* NAME=FROM:TO:COUNT[:log]: cli_vary[max] */
} cli_kind;

typedef struct cli_vary {
  int id; /* parameter */
  gp_grid g;
} cli_vary;

/* A word-set condition: the option applies when option `sel` holds one of the words in `mask`. */
typedef struct cli_cond {
  const char *sel; /* long name of an enum option of the same table; NULL: no condition */
  unsigned mask;   /* bit k: word k of sel */
} cli_cond;

typedef struct cli_opt {
  const char *name; /* long name without "--" */
  cli_kind kind;
  void *dst;
  const char *metavar; /* value placeholder in the usage ("T", "FILE.csv") */
  const char *def;     /* default, as text ("" or NULL: none) */
  const char *help;
  double lo, hi; /* CLI_INT, CLI_DOUBLE range */
  int lo_open, hi_open;
  const char *const *words; /* CLI_ENUM: NULL-terminated */
  int ival;                 /* CLI_FLAG: the value stored */
  int max;                  /* times it may be given (0 means 1); CLI_VARY: the size of dst */
  gp_grid_limits lim;       /* CLI_GRID, CLI_VARY (lim.max_count 0: the defaults) */
  cli_cond cond[2];
  const char *why; /* appended to the error when the option does not apply */
  unsigned qopt;   /* sweep: the GP_QOPT_* bit this option sets (0: none) */
  /* filled by cli_parse */
  int given;
} cli_opt;

typedef struct cli_cmd {
  const char *name;
  const char *summary;
  const char *positional; /* "SCENE", "QUANTITY" or NULL */
  const char *pos_help;   /* what the positional is */
  int min_pos, max_pos;   /* max_pos < 0: any number */
  int params;             /* accepts name=value parameters */
  const char *example;
  const char *notes; /* more help text, or NULL */
  cli_opt *opts;
  int nopts;
} cli_cmd;

/* What cli_parse found besides the options. */
typedef struct cli_args {
  const char **pos; /* positionals */
  int npos;
  const char **assign; /* name=value parameters, each name once */
  int nassign;
} cli_args;

/* cli_parse returns CLI_OK, CLI_EXIT_HELP (help printed on stdout: exit 0)
 * or 2 (the error printed on stderr). */
#define CLI_OK 0
#define CLI_EXIT_HELP (-1)
/* The --json flag every command has, into the int `var`. */
#define CLI_JSON_OPT(var)                                                                                              \
  { .name = "json", .kind = CLI_FLAG, .dst = &(var), .ival = 1, .def = "off", .help = "print the result as JSON" }
int cli_parse(cli_cmd *c, int argc, char **argv, cli_args *a);
void cli_args_free(cli_args *a);
/* Apply the name=value parameters to p (after a scene's): 0, or the CLI exit code of the error. */
int cli_apply_params(const cli_args *a, gp_params *p);
/* The starting parameters of a command whose one optional positional is a SCENE (a path or a name, as
 * cli_load_scene), with its name=value arguments applied: 0, or the exit status (the error printed). */
int cli_scene_params(const cli_args *a, gp_params *p);
/* cli_parse, then cli_scene_params (a command without positionals: its name=value parameters applied
 * to p), for commands that need nothing else of cli_args: CLI_OK, CLI_EXIT_HELP or the exit status. */
int cli_parse_params(cli_cmd *c, int argc, char **argv, gp_params *p);
/* The option named `name` of c (NULL if none). */
cli_opt *cli_find(cli_cmd *c, const char *name);
/* Print the help of c (usage, options with default and range, example). */
void cli_help(FILE *f, const cli_cmd *c);
/* Print the one-line usage of c ("growphase NAME ..."). */
void cli_usage_line(FILE *f, const cli_cmd *c);
/* "-" (standard output)? */
int cli_is_stdout(const char *path);

/* The number of table entries. */
#define CLI_NOPTS(t) ((int)(sizeof(t) / sizeof((t)[0])))

#endif
