/*
 * sweep_report.c - the summary of a finished sweep (isolayout/report.h):
 * DIR/summary.md and its pictures, and DIR/report.html (summary.md's text,
 * the base layout in 3D, the frequencies' histograms and scatters against
 * each parameter; html_page.c), from DIR/results.csv read back (so a
 * report can be made again, and a baseline can be any earlier run's
 * directory).
 *
 * The pieces are in sweep_report_int.h: the table read back (sweep_table.c),
 * its statistics (sweep_stats.c), the baseline (sweep_baseline.c), the
 * pictures and the page (sweep_page.c); this file writes summary.md from
 * them, in memory first (report.html shows the same text), then the files.
 *
 * Yield (tolerance studies): the fraction of cases whose outcome is ok,
 * i.e. every goal met (a failed case counts as not meeting them), with the
 * Wilson score interval at 95 % (E. B. Wilson, JASA 22 (1927) 209-212):
 *   (p + z^2/2n +/- z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n),  z = 1.959964,
 * which stays inside [0, 1] and is honest near 0 and 1 where the normal
 * approximation is not.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "isolayout/report.h"
#include "isolayout/sweep_run.h"
#include "isolayout/outdir.h"
#include "isolayout/wilson.h"
#include "report_int.h"
#include "sweep_int.h"
#include "sweep_report_int.h"
#include "util_int.h"

#define Z95 1.959963984540054

static const char *const plan_names[3] = {"grid", "latin_hypercube", "monte_carlo"};
static const char *const action_names[3] = {"modes", "optimize", "response"};

/* iso_wilson_interval() is in src/util/wilson.c (the search layer uses it too). */

/* ---- summary.md ----------------------------------------------------------------------- */

static void header(FILE *f, const iso_sweep *s, const iso__sweep_table *t)
{
  const iso_model *m = iso_problem_model(iso_sweep_base(s));
  const char *name = iso_model_name(m);
  iso_sweep_action a = iso_sweep_get_action(s);
  iso_sweep_plan p = iso_sweep_get_plan(s);
  fprintf(f, "# Sweep summary%s%s\n\n", name[0] ? ": " : "", name);
  fprintf(f, "Base problem: %zu isolators, %s units.  Action **%s**, plan **%s**%s: %zu cases, "
             "%zu parameter%s",
          iso_model_isolator_count(m), iso_units_name(iso_model_units(m)),
          (unsigned)a < 3 ? action_names[a] : "?", (unsigned)p < 3 ? plan_names[p] : "?",
          iso_sweep_is_tolerance(s) ? " (tolerance study)" : "", t->n_rows, t->n_param,
          t->n_param == 1 ? "" : "s");
  for (size_t c = 0; c < t->n_param && c < 12; c++) {
    fprintf(f, "%s`", c ? ", " : " (");
    iso__md_cell(f, t->names[c + 3]);
    fprintf(f, "`");
  }
  fprintf(f, "%s.\n\n", t->n_param > 12 ? ", ...)" : t->n_param ? ")" : "");
  fprintf(f, "Every number below is read back from `results.csv` (one row per case; "
             "`results.jsonl` holds the same with each goal's value and margin).\n\n");
}

/* The base design's goals, numbered as the rows' reasons number them. */
static void goals_list(FILE *f, const iso_sweep *s)
{
  const iso_design *d = iso_problem_design(iso_sweep_base(s));
  size_t n = d ? iso_design_goal_count(d) : 0;
  if (n == 0)
    return;
  fprintf(f, "## Goals\n\nThe base problem's goals, scored on every case%s:\n\n",
          iso_sweep_get_action(s) == ISO_SWEEP_OPTIMIZE ? " at its optimized layout" : "");
  for (size_t k = 0; k < n; k++) {
    const iso_goal *g = iso_design_goal(d, k);
    char buf[160];
    fprintf(f, "%zu. %s%s", k + 1, iso_goal_describe(g, buf, sizeof buf),
            g->hard ? " (hard)" : "");
    fprintf(f, "\n");
  }
  fprintf(f, "\n");
}

static iso_status report_locked(iso_outdir *od, const iso_sweep *s, const char *dir,
                                const char *baseline_dir, iso_sweep_summary *sum_out,
                                char *message, size_t message_size);

/* The report holds the directory too (isolayout/outdir.h, its lock): a run
 * started meanwhile is refused instead of clearing the files being read.
 * The run before it has taken the directory, so files it did not write
 * are no reason to refuse here. */
iso_status iso_sweep_report(const iso_sweep *s, const char *dir, const char *baseline_dir,
                            iso_sweep_summary *sum_out, char *message, size_t message_size)
{
  iso_outdir *od = NULL;
  if (s && dir && *dir) {
    iso_status st = iso_outdir_open(dir, ISO_OUTDIR_FORCE, &od, message, message_size);
    if (st != ISO_OK) {
      if (sum_out)
        memset(sum_out, 0, sizeof *sum_out);
      return st;
    }
  }
  iso_status st = report_locked(od, s, dir, baseline_dir, sum_out, message, message_size);
  char closing[512];
  iso_status cl = iso_outdir_close(od, st == ISO_OK, closing, sizeof closing);
  if (st == ISO_OK && cl != ISO_OK) {
    st = cl;
    if (message && message_size)
      snprintf(message, message_size, "%s", closing);
  }
  return st;
}

/* The outcome counts and the yield with its interval, into sum. */
static void count_outcomes(const iso_sweep *s, const iso__sweep_table *t, iso_sweep_summary *sum)
{
  for (size_t r = 0; r < t->n_rows; r++) {
    sum->ok += t->outcome[r] == 0;
    sum->unmet += t->outcome[r] == 1;
    sum->failed += t->outcome[r] == 2;
  }
  sum->cases = t->n_rows;
  sum->tolerance = iso_sweep_is_tolerance(s);
  sum->yield = t->n_rows ? (double)sum->ok / (double)t->n_rows : NAN;
  iso_wilson_interval(sum->ok, t->n_rows, Z95, &sum->yield_lo, &sum->yield_hi);
}

/* The outcomes' table and, for a tolerance study, the yield. */
static void outcomes(FILE *f, const iso__sweep_table *t, const iso_sweep_summary *sum)
{
  fprintf(f, "## Outcomes\n\n| outcome | cases | share |\n|---|---:|---:|\n");
  size_t counts[3] = {sum->ok, sum->unmet, sum->failed};
  for (int o = 0; o < 3; o++)
    fprintf(f, "| %s | %zu | %.2f %% |\n", iso__sweep_outcome_name(o), counts[o],
            t->n_rows ? 100.0 * (double)counts[o] / (double)t->n_rows : 0.0);
  fprintf(f, "\nok: every goal met (or no goals) and no isolator over a limit; unmet: some "
             "goal or limit missed; failed: the case could not be evaluated (reason in the "
             "row).\n\n");
  if (sum->tolerance) {
    fprintf(f, "## Yield\n\n**%.2f %%** of the cases meet every goal (%zu of %zu); Wilson "
               "95 %% interval **%.2f %% - %.2f %%**.\n\n",
            100 * sum->yield, sum->ok, t->n_rows, 100 * sum->yield_lo, 100 * sum->yield_hi);
  }
}

/* summary.md's text, section by section, into f (baseline_dir may be
 * NULL).  ISO_OK, or the baseline's failure (message says why). */
static iso_status summary(FILE *f, iso_outdir *od, const iso_sweep *s, const iso__sweep_table *t,
                          const char *baseline_dir, iso_sweep_summary *sum, double *scratch,
                          char *message, size_t message_size)
{
  header(f, s, t);
  outcomes(f, t, sum);
  goals_list(f, s);
  iso__sweep_worst_case(f, t, sum);
  if (t->n_param) {
    fprintf(f, "## Parameters\n\n");
    iso__sweep_stats_table(f, t, 0, t->n_param, scratch);
  }
  fprintf(f, "## Outputs\n\nOver the cases that have the value (failed cases have none); "
             "frequencies in Hz, ascending per case (f1 is each case's lowest mode).\n\n");
  iso__sweep_stats_table(f, t, t->n_param, t->n_num, scratch);
  iso__sweep_outcome_by_parameter(f, t);
  iso__sweep_common_reasons(f, t);
  if (baseline_dir) {
    iso_status st =
        iso__sweep_baseline_write(f, od, s, baseline_dir, t, sum, message, message_size);
    if (st != ISO_OK)
      return st;
  }
  iso__sweep_pictures(f, od, t);
  return ISO_OK;
}

/* Validate, read results.csv back, count, write summary.md into memory
 * (report.html shows the same text), then summary.md and report.html. */
static iso_status report_locked(iso_outdir *od, const iso_sweep *s, const char *dir,
                                const char *baseline_dir, iso_sweep_summary *sum_out,
                                char *message, size_t message_size)
{
  char dummy[8];
  if (!message || message_size == 0) {
    message = dummy;
    message_size = sizeof dummy;
  }
  message[0] = '\0';
  iso_sweep_summary sum_local, *sum = sum_out ? sum_out : &sum_local;
  memset(sum, 0, sizeof *sum);
  sum->worst_case = -1;
  sum->worst_objective = NAN;
  if (!s || !dir || !*dir) {
    snprintf(message, message_size, "no sweep or no directory");
    return ISO_EINVAL;
  }
  iso__sweep_table t;
  iso_status st = iso__sweep_table_load(dir, &t, message, message_size);
  if (st != ISO_OK)
    return st == ISO_ENOTFOUND || st == ISO_EPARSE ? ISO_EIO : st;
  /* This run's parameters are the sweep's columns (a run without the
   * frequency columns has no "f1" to end them). */
  size_t np = iso_sweep_column_count(s);
  t.n_param = np < t.n_num ? np : t.n_num;
  count_outcomes(s, &t, sum);

  double *scratch = malloc((t.n_rows ? t.n_rows : 1) * sizeof *scratch);
  char *md = NULL;
  size_t md_len = 0;
  FILE *f = scratch ? open_memstream(&md, &md_len) : NULL;
  if (!f) {
    st = ISO_ENOMEM;
    snprintf(message, message_size, "out of memory");
    goto done;
  }
  st = summary(f, od, s, &t, baseline_dir, sum, scratch, message, message_size);
  if (fclose(f) != 0 && st == ISO_OK) {
    st = ISO_ENOMEM;
    snprintf(message, message_size, "out of memory");
  }
  if (st != ISO_OK)
    goto done;
  if ((st = iso__report_text_write(od, "summary.md", md, md_len)) != ISO_OK ||
      (st = iso__sweep_page_write(od, s, &t, md)) != ISO_OK)
    snprintf(message, message_size, "%s",
             st == ISO_ENOMEM ? "out of memory" : iso_outdir_message(od));
done:
  free(md);
  free(scratch);
  iso__sweep_table_free(&t);
  /* A results.csv missing or not a sweep's is a file that cannot be read
   * (the contract of iso_sweep_report()). */
  return st == ISO_ENOTFOUND || st == ISO_EPARSE ? ISO_EIO : st;
}
