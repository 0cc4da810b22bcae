/*
 * gp_result.h - what every answer carries: named outputs (numbers with an
 * optional error estimate, words, booleans, nulls, number arrays), the method
 * that produced them, why it was chosen, the assumptions it rests on, and what
 * it cost.  Writers (table, JSON, CSV) live in the CLI.
 */
#ifndef GP_RESULT_H
#define GP_RESULT_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Verdicts of a check (validate's claims, report's agreement): X(code, name).
 * A verdict is HOLDS or FAILS only with evidence; otherwise CANNOT_TELL with its reason. */
#define GP_VERDICT_LIST(X)                                                                                             \
  X(GP_VERDICT_HOLDS, "holds")                                                                                         \
  X(GP_VERDICT_FAILS, "fails")                                                                                         \
  X(GP_VERDICT_CANNOT_TELL, "cannot_tell")                                                                             \
  X(GP_VERDICT_INFO, "info")
typedef enum gp_verdict {
#define GP_X_ENUM(code, name) code,
  GP_VERDICT_LIST(GP_X_ENUM)
#undef GP_X_ENUM
      GP_VERDICT_COUNT
} gp_verdict;
/* "holds", "fails", "cannot_tell", "info"; gp_verdict_parse returns -1 if unknown. */
const char *gp_verdict_name(gp_verdict v);
int gp_verdict_parse(const char *name);

typedef enum gp_out_kind { GP_OUT_NUM, GP_OUT_WORD, GP_OUT_BOOL, GP_OUT_NULL, GP_OUT_ARRAY } gp_out_kind;

#define GP_RESULT_MAX_OUT 64
#define GP_NAME_MAX 40

typedef struct gp_out {
  char name[GP_NAME_MAX];
  gp_out_kind kind;
  double num;    /* GP_OUT_NUM */
  double err;    /* estimated absolute error, NAN if none stated */
  char word[32]; /* GP_OUT_WORD */
  int b;         /* GP_OUT_BOOL */
  double *arr;   /* GP_OUT_ARRAY, owned by the result */
  size_t n;
} gp_out;

typedef struct gp_result {
  char quantity[GP_NAME_MAX];
  int nout;
  gp_out out[GP_RESULT_MAX_OUT];
  char method[96];       /* "closed form", "spectrum (dense, N=64)", ... */
  char reason[256];      /* why this method answers the question */
  char assumptions[512]; /* what the answer rests on */
  double seconds;
} gp_result;

/* Empty result for `quantity`. */
void gp_result_init(gp_result *r, const char *quantity);
/* Free owned arrays and empty the result. */
void gp_result_clear(gp_result *r);
/* Append outputs.  A non-finite number makes gp_result_num return GP_EOVERFLOW
 * (and records the output's name): a result never carries NaN or inf. */
int gp_result_num(gp_result *r, const char *name, double v);
int gp_result_num_err(gp_result *r, const char *name, double v, double err);
int gp_result_word(gp_result *r, const char *name, const char *w);
int gp_result_bool(gp_result *r, const char *name, int b);
int gp_result_null(gp_result *r, const char *name);
/* Copies `n` values. */
int gp_result_array(gp_result *r, const char *name, const double *v, size_t n);
/* Output called `name`, or NULL. */
const gp_out *gp_result_get(const gp_result *r, const char *name);

/* Shortest "%.Ng" (N = 15..17) that reads back to exactly v. */
void gp_format_double(char *buf, size_t size, double v);

#ifdef __cplusplus
}
#endif
#endif /* GP_RESULT_H */
