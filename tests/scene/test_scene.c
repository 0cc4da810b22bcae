/*
 * test_scene.c - scene files: every data/scenes/NAME.ini parses and agrees with
 * the built-in reference table (same parameters given, same values, same
 * claim); malformed scenes fail with GP_EPARSE and the right line number.
 * usage: test_scene SCENE_DIR
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "growphase/gp_scene.h"
#include "growphase/gp_status.h"

static int fails, passes;

static void check(int ok, const char *what, const char *detail) {
  if (ok)
    passes++;
  else {
    fails++;
    printf("FAIL %s: %s\n", what, detail);
  }
}

static void bad(const char *text, const char *want, const char *what) {
  gp_scene sc;
  int st = gp_scene_load_string(text, "t.ini", &sc);
  const char *msg = gp_last_error();
  char d[800];
  snprintf(d, sizeof d, "status %s, message '%s', wanted '%s'", gp_status_name(st), msg, want);
  check(st == GP_EPARSE && strstr(msg, want) != NULL, what, d);
}

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: %s SCENE_DIR\n", argv[0]);
    return 2;
  }
  for (int i = 0; i < gp_ref_scene_count(); i++) {
    const gp_ref_scene *ref = gp_ref_scene_at(i);
    char path[1024];
    snprintf(path, sizeof path, "%s/%s.ini", argv[1], ref->name);
    gp_scene sc, bi;
    int st = gp_scene_load(path, &sc);
    check(st == GP_OK, path, gp_last_error());
    if (st)
      continue;
    gp_ref_scene_to_scene(ref, &bi);
    char d[512];
    int same = strcmp(sc.name, ref->name) == 0 && sc.claim == ref->claim && strcmp(sc.model, bi.model) == 0 &&
               ((isnan(sc.value) && isnan(ref->value)) || fabs(sc.value - ref->value) <= 1e-15 * fabs(ref->value));
    for (int id = 0; id < GP_NPARAMS; id++)
      if (sc.params.given[id] != bi.params.given[id] || (sc.params.given[id] && sc.params.v[id] != bi.params.v[id])) {
        same = 0;
        snprintf(d, sizeof d, "parameter %s differs from the built-in table", gp_param_info_of(id)->name);
        check(0, path, d);
      }
    check(same, path, "name, model, claim or value differ from the built-in table");
  }
  bad("[scene]\nname = x\n[params]\nsigma_b = 0.5\netta = 1\n", "t.ini:5: unknown parameter 'etta'", "unknown key");
  bad("[params]\nsigma_b = 0.5\nsigma_b = 0.6\n", "t.ini:3: key 'sigma_b' given twice", "duplicate key");
  bad("[params]\nsigma_b = 0.5\neta = -1\n", "t.ini:3: parameter eta = -1 is out of range", "bad value");
  bad("[params]\nsigma_b = nan\n", "t.ini:2:", "NaN value");
  bad("sigma_b = 0.5\n", "t.ini:1: key 'sigma_b' outside any section", "no section");
  bad("[params\nsigma_b = 0.5\n", "t.ini:1: malformed line", "unterminated section");
  bad("[params]\nsigma_b 0.5\n", "t.ini:2: malformed line", "no equals sign");
  bad("[paramz]\nsigma_b = 0.5\n", "t.ini:2: unknown section [paramz]", "unknown section");
  bad("[params]\nsigma_b = 0.5\n[left]\nnu = 3\n", "t.ini:4: unknown key 'nu' in [left]", "unknown part key");
  bad("[params]\nsigma_b = 0.5\nE_l = 1\n[left]\nE = 2\n", "t.ini:5: parameter 'E_l' given twice", "part twice");
  bad("[params]\nsigma_b = 0.5\n[questions]\nspectrum = maybe\n", "t.ini:4: spectrum = 'maybe' must be yes or no",
      "bad yes/no");
  bad("[params]\nsigma_b = 0.5\n[questions]\nt_end = -3\n", "t.ini:4: t_end", "bad t_end");
  bad("[scene]\nclaim = wins\n[params]\nsigma_b = 1\n", "t.ini:2: claim = 'wins'", "bad claim");
  bad("[scene]\nmodel = active\n[params]\nsigma_b = 1\n", "model = active disagrees", "model vs drive");
  bad("[params]\nkappa = 1\n", "no drive", "no drive");
  bad("[params]\nsigma_b = 1\nkappa = 1\nzeta = 2\n", "t.ini:4: both sigma_b and zeta", "both drives");
  {
    char line[300] = "[params]\nsigma_b = 0.5 ; ";
    size_t off = strlen(line);
    memset(line + off, 'x', 200);
    strcpy(line + off + 200, "\n");
    bad(line, "t.ini:2: line longer than 199 characters", "a 224-character line");
  }
  bad("", "no keys", "empty file");
  bad("; only a comment\n", "no keys", "comment only");
  bad("[params]\nsigma_b = 0.5\x01\n", "t.ini:2: binary data", "binary data");
  {
    size_t n = 10u << 20; /* a 10 MB line */
    char *big = malloc(n + 32);
    strcpy(big, "[params]\nsigma_b = ");
    size_t off = strlen(big);
    memset(big + off, '1', n);
    big[off + n] = '\n';
    big[off + n + 1] = '\0';
    bad(big, "t.ini:2: line longer than", "10 MB line");
    free(big);
  }
  {
    gp_scene sc;
    int st = gp_scene_load_string(
        "[params]\nzeta = 2 ; inline comment\nkappa=0.1\n[left]\nE = 2\nL0 = 4\n[right]\nL0 = 6\n", "ok.ini", &sc);
    check(st == GP_OK && sc.params.v[GP_P_ZETA] == 2 && sc.params.v[GP_P_KAPPA] == 0.1 && sc.params.v[GP_P_E_L] == 2 &&
              sc.params.v[GP_P_L_L0] == 4 && sc.params.v[GP_P_L_R0] == 6 && strcmp(sc.model, "active") == 0,
          "a well-formed scene", gp_last_error());
  }
  {
    gp_scene sc;
    int st = gp_scene_load("/nonexistent/x.ini", &sc);
    check(st == GP_EINVAL && strstr(gp_last_error(), "/nonexistent/x.ini"), "missing file", gp_last_error());
  }
  printf("%d passed, %d failed\n", passes, fails);
  return fails ? 1 : 0;
}
