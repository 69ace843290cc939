/*
 * sweep_columns.c - the columns of a sweep's results: the CSV header that
 * results.csv starts with and the journal is checked against, and the
 * size of a run's files from them (iso_sweep_estimate()).
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "isolayout/sweep.h"
#include "isolayout/sweep_run.h"
#include "sweep_int.h"
#include "text_int.h"

static const char *const cg_names[6] = {"cg_x", "cg_y", "cg_z", "cg_rx", "cg_ry", "cg_rz"};

/* The header row into b (see the column list at the top). */
static void build_header(const iso_sweep *s, iso_sbuf *b)
{
  const iso_problem *p = iso_sweep_base(s);
  const iso_design *d = iso_problem_design(p);
  iso_sweep_action act = iso_sweep_get_action(s);
  char name[512];
  iso__sb_puts(b, "case,outcome,reason");
  for (size_t c = 0; c < iso_sweep_column_count(s); c++) {
    snprintf(name, sizeof name, "%s", iso_sweep_column_name(s, c));
    iso__clean_text(name);
    iso__sb_putc(b, ',');
    iso__sb_csv_text(b, name);
  }
  unsigned out = iso__sweep_outputs(s);
  if (out & ISO__SWEEP_OUT_FREQUENCIES)
    iso__sb_puts(b, ",f1,f2,f3,f4,f5,f6");
  if (out & ISO__SWEEP_OUT_OBJECTIVE)
    iso__sb_puts(b, ",objective");
  if (out & ISO__SWEEP_OUT_GOALS)
    iso__sb_puts(b, ",goals_met,goals");
  if (act == ISO_SWEEP_OPTIMIZE && d && (out & ISO__SWEEP_OUT_VARIABLES)) {
    iso__sb_puts(b, ",evaluations");
    for (size_t v = 0; v < iso_design_variable_count(d); v++) {
      snprintf(name, sizeof name, "best.%s", iso_design_variable(d, v)->name);
      iso__clean_text(name);
      iso__sb_putc(b, ',');
      iso__sb_csv_text(b, name);
    }
    /* the chosen part of each part variable (docs/optimizer.md "Parts") */
    for (size_t k = 0; k < iso_design_discrete_count(d); k++) {
      snprintf(name, sizeof name, "best.%s", iso_design_discrete(d, k)->name);
      iso__clean_text(name);
      iso__sb_putc(b, ',');
      iso__sb_csv_text(b, name);
    }
  }
  if (act == ISO_SWEEP_RESPONSE)
    for (size_t e = 0; e < iso_problem_environment_count(p); e++) {
      const char *en = iso_problem_environment(p, e)->name;
      static const char *const what[4] = {"max_sway", "max_load", "mount_force",
                                          "transmitted_force"};
      for (int k = 0; k < 10; k++) {
        snprintf(name, sizeof name, "%s.%s", en,
                 k < 2 ? what[k] : k < 8 ? cg_names[k - 2] : what[k - 6]);
        iso__clean_text(name);
        iso__sb_putc(b, ',');
        iso__sb_csv_text(b, name);
      }
    }
}

char *iso__sweep_csv_header(const iso_sweep *s)
{
  iso_sbuf b = {0};
  build_header(s, &b);
  if (b.oom) {
    iso__sb_free(&b);
    return NULL;
  }
  return b.p;
}

/* ---- the size of a run (iso_sweep_estimate(), isolayout/sweep_run.h) ------------ */

/* Every number is taken to be ISO_SWEEP_VALUE_WIDTH bytes wide; the text
 * around the numbers (names, keys, punctuation) is counted exactly as
 * sweep_worker.c writes it, for a case that misses its first goal (the
 * reason "goals not met: 1 KIND"), or an ok one without goals. */
#define LIT(s) (sizeof(s) - 1)

/* Bytes of a JSON string of s as the rows write it: quoted, '"' and '\\'
 * escaped, control bytes turned into spaces. */
static uint64_t json_text_len(const char *s)
{
  uint64_t n = 2;
  for (; *s; s++)
    n += 1 + (*s == '"' || *s == '\\');
  return n;
}

/* ", \"name\": " */
static uint64_t json_key_len(const char *s) { return LIT(", ") + json_text_len(s) + LIT(": "); }

static uint64_t digits(uint64_t v)
{
  uint64_t n = 1;
  while (v >= 10) {
    v /= 10;
    n++;
  }
  return n;
}

/* The digits of 0, 1, ..., n - 1 together. */
static uint64_t index_digits(uint64_t n)
{
  uint64_t total = 0, lo = 0, hi = 10, d = 1;
  while (lo < n) {
    uint64_t top = hi < n ? hi : n;
    total += (top - lo) * d;
    if (hi > UINT64_MAX / 10)
      break;
    lo = hi;
    hi *= 10;
    d++;
  }
  return total;
}

static uint64_t add_sat(uint64_t a, uint64_t b) { return a > UINT64_MAX - b ? UINT64_MAX : a + b; }
static uint64_t mul_sat(uint64_t a, uint64_t b)
{
  return a && b > UINT64_MAX / a ? UINT64_MAX : a * b;
}

/* The lengths of one case's CSV row and JSON object, each value at its
 * widest (ISO_SWEEP_VALUE_WIDTH). */
typedef struct row_len {
  uint64_t csv, json;
} row_len;

#define W ((uint64_t)ISO_SWEEP_VALUE_WIDTH)

/* The case (digits counted by the caller), outcome, reason and the
 * parameters. */
static void row_start(const iso_sweep *s, const iso_design *d, row_len *r)
{
  size_t n_col = iso_sweep_column_count(s);
  size_t n_goals = d ? iso_design_goal_count(d) : 0;
  const char *outcome = n_goals ? "unmet" : "ok";
  char reason[64] = "";
  if (n_goals)
    snprintf(reason, sizeof reason, "goals not met: 1 %s",
             iso_goal_kind_name(iso_design_goal(d, 0)->kind));
  r->csv = LIT(",") + strlen(outcome) + LIT(",") + strlen(reason);
  r->json = LIT("{\"case\": ") + LIT(", \"outcome\": \"") + strlen(outcome) +
            LIT("\", \"reason\": ") + json_text_len(reason);
  r->csv += n_col * (1 + W);
  r->json += LIT(", \"parameters\": {") + n_col * W + LIT("}");
  for (size_t c = 0; c < n_col; c++)
    r->json += json_key_len(iso_sweep_column_name(s, c)) - (c ? 0 : LIT(", "));
}

/* The frequencies, the objective and the goals, as the sweep's outputs
 * ask. */
static void row_results(unsigned outputs, const iso_design *d, row_len *r)
{
  size_t n_goals = d ? iso_design_goal_count(d) : 0;
  if (outputs & ISO__SWEEP_OUT_FREQUENCIES) {
    r->csv += 6 * (1 + W);
    r->json += LIT(", \"frequencies_hz\": [") + 6 * W + 5 * LIT(", ") + LIT("]");
  }
  if (outputs & ISO__SWEEP_OUT_OBJECTIVE) {
    r->csv += 1 + W;
    r->json += LIT(", \"objective\": ") + W;
  }
  if (outputs & ISO__SWEEP_OUT_GOALS) {
    r->csv += 2 * (1 + digits(n_goals));
    r->json += LIT(", \"goals_met\": ") + digits(n_goals) + LIT(", \"goals\": [") + LIT("]");
    for (size_t g = 0; g < n_goals; g++)
      r->json += (g ? LIT(", ") : 0) + LIT("{\"kind\": \"") +
                 strlen(iso_goal_kind_name(iso_design_goal(d, g)->kind)) +
                 LIT("\", \"satisfied\": true, \"value\": ") + W + LIT(", \"margin\": ") + W +
                 LIT("}");
  }
}

/* optimize: the evaluations, the best point and its parts. */
static void row_optimize(const iso_design *d, row_len *r)
{
  size_t n_var = iso_design_variable_count(d);
  uint64_t ev = digits(iso_design_settings(d)->max_evaluations);
  r->csv += 1 + ev + n_var * (1 + W);
  r->json += LIT(", \"evaluations\": ") + ev + LIT(", \"variables\": {") + n_var * W + LIT("}");
  for (size_t v = 0; v < n_var; v++)
    r->json += json_key_len(iso_design_variable(d, v)->name) - (v ? 0 : LIT(", "));
  size_t n_disc = iso_design_discrete_count(d);
  if (n_disc)
    r->json += LIT(", \"parts\": {") + LIT("}");
  for (size_t k = 0; k < n_disc; k++) {
    const iso_discrete *v = iso_design_discrete(d, k);
    uint64_t longest = 0;
    for (size_t j = 0; j < v->n_parts; j++) {
      uint64_t len = json_text_len(iso_design_part(d, v->parts[j])->name);
      longest = len > longest ? len : longest;
    }
    r->csv += 1 + longest; /* a CSV field is no longer than its JSON string */
    r->json += json_key_len(v->name) - (k ? 0 : LIT(", ")) + longest;
  }
}

/* response: per environment max sway, max load, the CG's six values and
 * the forces. */
static void row_response(const iso_problem *p, row_len *r)
{
  size_t n_env = iso_problem_environment_count(p);
  r->json += LIT(", \"environments\": {") + LIT("}");
  for (size_t e = 0; e < n_env; e++) {
    r->csv += 10 * (1 + W);
    r->json += json_key_len(iso_problem_environment(p, e)->name) - (e ? 0 : LIT(", ")) +
               LIT("{\"max_sway\": ") + W + LIT(", \"max_load\": ") + W + LIT(", \"cg\": [") +
               6 * W + 5 * LIT(", ") + LIT("]") + LIT(", \"mount_force\": ") + W +
               LIT(", \"transmitted_force\": ") + W + LIT("}");
  }
}

#undef W

iso_status iso_sweep_estimate(const iso_sweep *s, iso_sweep_size *out)
{
  if (!s || !out)
    return ISO_EINVAL;
  memset(out, 0, sizeof *out);
  const iso_problem *p = iso_sweep_base(s);
  const iso_design *d = iso_problem_design(p);
  iso_sweep_action act = iso_sweep_get_action(s);
  unsigned outputs = iso__sweep_outputs(s);
  row_len r;
  row_start(s, d, &r);
  row_results(outputs, d, &r);
  if (act == ISO_SWEEP_OPTIMIZE && d && (outputs & ISO__SWEEP_OUT_VARIABLES))
    row_optimize(d, &r);
  if (act == ISO_SWEEP_RESPONSE)
    row_response(p, &r);
  r.json += LIT("}");
  /* The files: a journal line is "<i>\t<o>\t<csv>\t<json>\t<16 hex>\n"; the
   * results hold the row and the object with a newline each, and the
   * CSV its header.  The case index is in the line three times. */
  uint64_t n = iso_sweep_case_count(s), dg = index_digits(n);
  char *head = iso__sweep_csv_header(s);
  if (!head)
    return ISO_ENOMEM;
  uint64_t head_len = strlen(head) + 1;
  free(head);
  out->cases = (size_t)n;
  out->row_bytes = r.csv + 1 + r.json + 1;
  out->journal =
      add_sat(mul_sat(n, r.csv + r.json + LIT("\t0\t\t\t") + 16 + 1), mul_sat(3, dg));
  out->csv = add_sat(add_sat(head_len, mul_sat(n, r.csv + 1)), dg);
  out->jsonl = add_sat(mul_sat(n, r.json + 1), dg);
  out->total = add_sat(add_sat(out->journal, out->csv), out->jsonl);
  return ISO_OK;
}
