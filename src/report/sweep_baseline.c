/*
 * sweep_baseline.c - a sweep's outcomes against an earlier run's
 * (report.h: iso_sweep_baseline_check(); sweep_report_int.h): which
 * sweep the baseline's sweep.id names, and the cases that changed outcome,
 * listed in summary.md and DIR/baseline_changes.csv.  Both results tables
 * are in case order and are walked together; a case in only one of them
 * is counted as missing.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "isolayout/report.h"
#include "isolayout/sweep_run.h"
#include "isolayout/outdir.h"
#include "sweep_report_int.h"

#define LIST_CHANGED 50        /* baseline changes listed in summary.md */

/* Which sweep the baseline directory's sweep.id names, against this one
 * (rows: the cases in its results.csv), into *out with a warning sentence
 * when it is not this sweep's. */
static void baseline_identity(const iso_sweep *s, const char *bdir, size_t rows,
                              iso_sweep_baseline *out)
{
  memset(out, 0, sizeof *out);
  out->cases = rows;
  char path[1200], text[256];
  snprintf(path, sizeof path, "%s/sweep.id", bdir);
  FILE *f = fopen(path, "rb");
  size_t len = f ? fread(text, 1, sizeof text - 1, f) : 0;
  if (f)
    fclose(f);
  text[len] = '\0';
  out->has_id = sscanf(text, "isolayout sweep\nfingerprint %llx\ncases %zu", &out->fingerprint,
                       &out->id_cases) == 2;
  size_t n = iso_sweep_case_count(s);
  unsigned long long fp = (unsigned long long)iso_sweep_fingerprint(s);
  int same_sweep = out->has_id && out->fingerprint == fp && out->id_cases == n;
  out->same = same_sweep && rows == n;
  if (out->same)
    return;
  char counts[128] = "";
  if (rows != n)
    snprintf(counts, sizeof counts, "; it holds %zu case%s, this sweep %zu", rows,
             rows == 1 ? "" : "s", n);
  if (!out->has_id)
    snprintf(out->warning, sizeof out->warning,
             "%.600s has no sweep.id: which sweep made it cannot be told%s; its cases are "
             "compared with this run's by case number all the same",
             bdir, counts);
  else if (!same_sweep)
    snprintf(out->warning, sizeof out->warning,
             "%.600s was made by a different sweep (sweep.id fingerprint %016llx, %zu cases; "
             "this sweep %016llx, %zu cases: the sweep file or its base problem differ)%s; "
             "its cases are compared with this run's by case number all the same",
             bdir, out->fingerprint, out->id_cases, fp, n, counts);
  else
    snprintf(out->warning, sizeof out->warning,
             "%.600s is this sweep's, but%s; its cases are compared with this run's by case "
             "number all the same",
             bdir, counts + 1);
}

iso_status iso_sweep_baseline_check(const iso_sweep *s, const char *baseline_dir,
                                    iso_sweep_baseline *out, char *message, size_t message_size)
{
  char dummy[8];
  if (!message || message_size == 0) {
    message = dummy;
    message_size = sizeof dummy;
  }
  message[0] = '\0';
  iso_sweep_baseline local, *b = out ? out : &local;
  memset(b, 0, sizeof *b);
  if (!s || !baseline_dir || !*baseline_dir) {
    snprintf(message, message_size, "no sweep or no baseline directory");
    return ISO_EINVAL;
  }
  iso__sweep_table t;
  iso_status st = iso__sweep_table_load(baseline_dir, &t, message, message_size);
  if (st == ISO_ENOTFOUND)
    snprintf(message, message_size, "no results.csv in %.600s (%s)", baseline_dir,
             "is it the directory of an earlier sweep run?");
  if (st != ISO_OK)
    return st;
  baseline_identity(s, baseline_dir, t.n_rows, b);
  iso__sweep_table_free(&t);
  return ISO_OK;
}

/* The section's head in summary.md: which baseline, its size, and the
 * warning when it is not this sweep's. */
static void section_head(FILE *md, const char *bdir, size_t b_rows, size_t t_rows,
                         const iso_sweep_baseline *id)
{
  fprintf(md, "## Against the baseline\n\n");
  fprintf(md, "Baseline: `");
  iso__md_cell(md, bdir);
  fprintf(md, "` (%zu cases; this run %zu).\n\n", b_rows, t_rows);
  if (!id->same) {
    fprintf(md, "**Warning:** ");
    iso__md_cell(md, id->warning);
    fprintf(md, ".\n\n");
  }
}

/* One case that changed outcome: its row of baseline_changes.csv (the
 * reason always quoted) and, among the first LIST_CHANGED, of summary.md.
 * listed counts the changes so far, this one included. */
static void change_row(FILE *csv, FILE *md, size_t idx, int was, int now, const char *reason,
                       size_t listed)
{
  fprintf(csv, "%zu,%s,%s,", idx, iso__sweep_outcome_name(was), iso__sweep_outcome_name(now));
  const char *r = reason ? reason : "";
  fputc('"', csv);
  for (const char *q = r; *q; q++) {
    if (*q == '"')
      fputc('"', csv);
    fputc(*q, csv);
  }
  fputs("\"\n", csv);
  if (listed == 1)
    fprintf(md, "| case | baseline | now | reason now |\n|---:|---|---|---|\n");
  if (listed <= LIST_CHANGED) {
    fprintf(md, "| %zu | %s | %s | ", idx, iso__sweep_outcome_name(was),
            iso__sweep_outcome_name(now));
    iso__md_cell(md, r);
    fprintf(md, " |\n");
  }
}

/* Walks both tables (each in case order) together: a case in one only is
 * missing, a case in both moves from its baseline outcome to its outcome
 * now (moved[was][now]).  Returns how many changed. */
static size_t compare(FILE *csv, FILE *md, const iso__sweep_table *t, const iso__sweep_table *b,
                      iso_sweep_summary *sum, size_t moved[3][3])
{
  size_t i = 0, k = 0, listed = 0;
  while (i < t->n_rows || k < b->n_rows) {
    if (k >= b->n_rows || (i < t->n_rows && t->idx[i] < b->idx[k])) {
      sum->baseline_missing++;
      i++;
      continue;
    }
    if (i >= t->n_rows || b->idx[k] < t->idx[i]) {
      sum->baseline_missing++;
      k++;
      continue;
    }
    int was = b->outcome[k], now = t->outcome[i];
    moved[was][now]++;
    if (was != now) {
      sum->baseline_changed++;
      change_row(csv, md, t->idx[i], was, now, t->reason[i], ++listed);
    }
    i++;
    k++;
  }
  return listed;
}

/* The section's closing lines: the count of changes and the moves. */
static void section_tail(FILE *md, const iso_sweep_summary *sum, size_t moved[3][3],
                         size_t listed)
{
  if (listed > LIST_CHANGED)
    fprintf(md, "\n(%zu more in baseline_changes.csv.)\n", listed - LIST_CHANGED);
  if (listed)
    fprintf(md, "\n");
  fprintf(md, "**%zu case%s changed outcome**", sum->baseline_changed,
          sum->baseline_changed == 1 ? "" : "s");
  if (sum->baseline_missing)
    fprintf(md, "; %zu case%s in only one of the two runs", sum->baseline_missing,
            sum->baseline_missing == 1 ? "" : "s");
  fprintf(md, ".  Moves (baseline -> now):");
  int any = 0;
  for (int a = 0; a < 3; a++)
    for (int c = 0; c < 3; c++)
      if (a != c && moved[a][c]) {
        fprintf(md, "%s %s -> %s: %zu", any ? ";" : "", iso__sweep_outcome_name(a),
                iso__sweep_outcome_name(c), moved[a][c]);
        any = 1;
      }
  fprintf(md, "%s\n\n", any ? "." : " none.");
}

iso_status iso__sweep_baseline_write(FILE *md, iso_outdir *od, const iso_sweep *s,
                                     const char *bdir, const iso__sweep_table *t,
                                     iso_sweep_summary *sum, char *msg, size_t msz)
{
  iso__sweep_table b;
  iso_status st = iso__sweep_table_load(bdir, &b, msg, msz);
  if (st != ISO_OK)
    return st;
  sum->have_baseline = 1;
  iso_sweep_baseline id;
  baseline_identity(s, bdir, b.n_rows, &id);
  iso_outfile *of;
  if ((st = iso_outdir_begin(od, "baseline_changes.csv", &of)) != ISO_OK)
    goto fail;
  FILE *csv = iso_outfile_stream(of);
  fprintf(csv, "case,baseline,now,reason\n");
  section_head(md, bdir, b.n_rows, t->n_rows, &id);
  size_t moved[3][3] = {{0}};
  size_t listed = compare(csv, md, t, &b, sum, moved);
  if ((st = iso_outfile_end(of, 1)) != ISO_OK)
    goto fail;
  section_tail(md, sum, moved, listed);
  iso__sweep_table_free(&b);
  return ISO_OK;
fail:
  iso__sweep_table_free(&b);
  snprintf(msg, msz, "%s", iso_outdir_message(od));
  return st;
}
