/* cli_scene.c - find a scene by name or path: a file, the data directory, or the built-in table. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "opts.h"
#include "growphase/gp_status.h"

int cli_load_scene(const char *name, gp_scene *sc) {
  if (strchr(name, '/') || (strlen(name) > 4 && strcmp(name + strlen(name) - 4, ".ini") == 0))
    return gp_scene_load(name, sc);
  const char *dirs[3] = {getenv("GROWPHASE_DATA"), GP_SOURCE_DATADIR, GP_DATADIR};
  for (int i = 0; i < 3; i++) {
    if (!dirs[i] || !dirs[i][0])
      continue;
    char path[4096];
    snprintf(path, sizeof path, "%s/scenes/%s.ini", dirs[i], name);
    if (access(path, R_OK) == 0)
      return gp_scene_load(path, sc);
  }
  const gp_ref_scene *ref = gp_ref_scene_lookup(name);
  if (ref)
    return gp_ref_scene_to_scene(ref, sc);
  char known[1024];
  size_t off = 0;
  known[0] = '\0';
  for (int i = 0; i < gp_ref_scene_count() && off < sizeof known - 64; i++)
    off += (size_t)snprintf(known + off, sizeof known - off, "%s%s", i ? ", " : "", gp_ref_scene_at(i)->name);
  return gp_error(GP_EINVAL, "unknown scene '%s': give a path to a .ini file or one of %s", name, known);
}

int cli_scene_params(const cli_args *a, gp_params *p) {
  if (a->npos) {
    gp_scene sc;
    int st = cli_load_scene(a->pos[0], &sc);
    if (st)
      return cli_fail(st);
    *p = sc.params;
  }
  return cli_apply_params(a, p);
}

int cli_parse_params(cli_cmd *c, int argc, char **argv, gp_params *p) {
  cli_args args;
  int rc = cli_parse(c, argc, argv, &args);
  if (rc)
    return rc;
  rc = cli_scene_params(&args, p);
  cli_args_free(&args);
  return rc;
}
