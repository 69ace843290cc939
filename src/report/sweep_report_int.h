/*
 * sweep_report_int.h - the pieces of a sweep's summary (not API): results.csv
 * read back into a table (sweep_table.c), its statistics (sweep_stats.c), the
 * comparison with a baseline run (sweep_baseline.c), the pictures and
 * report.html (sweep_page.c); sweep_report.c writes summary.md from them.
 */
#ifndef ISOLAYOUT_SWEEP_REPORT_INT_H
#define ISOLAYOUT_SWEEP_REPORT_INT_H

#include <stddef.h>
#include <stdio.h>

#include "isolayout/outdir.h"
#include "isolayout/report.h"
#include "isolayout/sweep_run.h"

/* ---- results.csv read back (sweep_table.c) ---- */

typedef struct iso__sweep_table {
  size_t n_cols;          /* every column */
  char **names;           /* [n_cols] */
  size_t n_num;           /* numeric columns: n_cols - 3 (after case, outcome, reason) */
  size_t n_param;         /* the numeric columns before f1 */
  size_t n_rows;
  size_t *idx;            /* [n_rows] case index */
  unsigned char *outcome; /* [n_rows] 0 ok, 1 unmet, 2 failed */
  char **reason;          /* [n_rows], NULL when empty */
  double *v;              /* [n_rows][n_num], NAN when empty */
} iso__sweep_table;

/* DIR/results.csv into t.  ISO_OK; ISO_ENOTFOUND (no such file), ISO_EIO
 * (it cannot be read), ISO_EPARSE (it is not a sweep's results: its header
 * or a row), ISO_ENOMEM; msg says which.  On failure t is freed. */
iso_status iso__sweep_table_load(const char *dir, iso__sweep_table *t, char *msg, size_t msz);
/* Frees what t holds and zeroes it. */
void iso__sweep_table_free(iso__sweep_table *t);
/* The numeric column named name (an index into a row of v), or (size_t)-1. */
size_t iso__sweep_column(const iso__sweep_table *t, const char *name);
/* Markdown table text: '|' escaped, control bytes as spaces. */
void iso__md_cell(FILE *f, const char *s);

/* The outcome codes of the table's rows: 0 ok, 1 unmet, 2 failed. */
static inline const char *iso__sweep_outcome_name(int o)
{
  return o == 0 ? "ok" : o == 1 ? "unmet" : "failed";
}

/* ---- statistics, as sections of summary.md (sweep_stats.c) ---- */

/* The min / p5 / p50 / p95 / max table of numeric columns [from, to);
 * scratch holds n_rows doubles. */
void iso__sweep_stats_table(FILE *f, const iso__sweep_table *t, size_t from, size_t to,
                            double *scratch);
/* The ok share in each quarter of every parameter. */
void iso__sweep_outcome_by_parameter(FILE *f, const iso__sweep_table *t);
/* The most common reasons of the unmet and failed cases. */
void iso__sweep_common_reasons(FILE *f, const iso__sweep_table *t);
/* The case of the largest objective, into sum's worst_case and
 * worst_objective too. */
void iso__sweep_worst_case(FILE *f, const iso__sweep_table *t, iso_sweep_summary *sum);

/* ---- the baseline (sweep_baseline.c) ---- */

/* Compares t case by case with the run in bdir: DIR/baseline_changes.csv
 * and the section of summary.md (md); the counts into sum.  ISO_OK, or the
 * baseline's load failure or the file's write failure (msg says which). */
iso_status iso__sweep_baseline_write(FILE *md, iso_outdir *od, const iso_sweep *s,
                                     const char *bdir, const iso__sweep_table *t,
                                     iso_sweep_summary *sum, char *msg, size_t msz);

/* ---- pictures and report.html (sweep_page.c) ---- */

/* Draws frequencies.svg and the scatters and writes their lines of
 * summary.md (a picture that cannot be drawn is said so). */
void iso__sweep_pictures(FILE *md, iso_outdir *od, const iso__sweep_table *t);
/* report.html: the text of summary.md (md), the base layout, the cases'
 * frequencies and parameters.  ISO_OK, ISO_ENOMEM or ISO_EIO. */
iso_status iso__sweep_page_write(iso_outdir *od, const iso_sweep *s, const iso__sweep_table *t,
                                 const char *md);

#endif
