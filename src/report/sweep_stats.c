/*
 * sweep_stats.c - the statistics sections of a sweep's summary.md
 * (sweep_report_int.h): the columns' order statistics, the outcome against
 * each parameter, the common reasons and the worst case.
 *
 * Statistics of a column are over its finite values (a failed case leaves
 * its outputs empty): min, the 5th, 50th and 95th percentiles (linear
 * interpolation between order statistics, Hyndman & Fan type 7: with the
 * k sorted values x_0..x_{k-1}, P(p) = x_a + (h - a)(x_{a+1} - x_a) where
 * h = (k - 1) p, a = floor(h)), and max.  The worst case is the one with
 * the largest objective (the sum of the goals' penalties).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sweep_report_int.h"
#include "util_int.h"

#define LIST_REASONS 10        /* most common reasons listed */

/* ---- statistics -------------------------------------------------------------- */

static double quantile(const double *x, size_t k, double p)
{
  double h = (double)(k - 1) * p;
  size_t a = (size_t)floor(h);
  if (a + 1 >= k)
    return x[k - 1];
  return x[a] + (h - (double)a) * (x[a + 1] - x[a]);
}

/* min, p5, p50, p95, max of column c over its finite values; returns how
 * many there were. */
static size_t column_stats(const iso__sweep_table *t, size_t c, double *scratch, double q[5])
{
  size_t k = 0;
  for (size_t r = 0; r < t->n_rows; r++) {
    double v = t->v[r * t->n_num + c];
    if (isfinite(v))
      scratch[k++] = v;
  }
  if (k == 0)
    return 0;
  iso__sort_doubles(scratch, NULL, k);
  q[0] = scratch[0];
  q[1] = quantile(scratch, k, 0.05);
  q[2] = quantile(scratch, k, 0.50);
  q[3] = quantile(scratch, k, 0.95);
  q[4] = scratch[k - 1];
  return k;
}


void iso__sweep_stats_table(FILE *f, const iso__sweep_table *t, size_t from, size_t to,
                            double *scratch)
{
  fprintf(f, "| column | cases | min | p5 | p50 | p95 | max |\n");
  fprintf(f, "|---|---:|---:|---:|---:|---:|---:|\n");
  for (size_t c = from; c < to; c++) {
    double q[5];
    size_t k = column_stats(t, c, scratch, q);
    fprintf(f, "| `");
    iso__md_cell(f, t->names[c + 3]);
    fprintf(f, "` | %zu |", k);
    for (int i = 0; i < 5; i++) {
      if (k)
        fprintf(f, " %.6g |", q[i]);
      else
        fprintf(f, " - |");
    }
    fprintf(f, "\n");
  }
  fprintf(f, "\n");
}

/* ---- outcome against each parameter -------------------------------------------------- */

/* For each parameter, the cases in four quarters by its value (ties kept
 * in case order) and the share that is ok in each: where the failures
 * gather. */
void iso__sweep_outcome_by_parameter(FILE *f, const iso__sweep_table *t)
{
  if (t->n_param == 0 || t->n_rows < 8)
    return;
  double *val = malloc(t->n_rows * sizeof *val);
  size_t *row = malloc(t->n_rows * sizeof *row);
  if (!val || !row) {
    free(val);
    free(row);
    return;
  }
  fprintf(f, "## Outcome against each parameter\n\nThe cases split into four quarters by "
             "the parameter's value; each cell is the share of the quarter that is ok, with "
             "the quarter's range.\n\n");
  fprintf(f, "| parameter | lowest quarter | second | third | highest quarter |\n");
  fprintf(f, "|---|---:|---:|---:|---:|\n");
  for (size_t c = 0; c < t->n_param; c++) {
    size_t k = 0;
    for (size_t i = 0; i < t->n_rows; i++) {
      double v = t->v[i * t->n_num + c];
      if (isfinite(v)) {
        val[k] = v;
        row[k++] = i;
      }
    }
    if (k < 8)
      continue;
    iso__sort_doubles(val, row, k);
    fprintf(f, "| `");
    iso__md_cell(f, t->names[c + 3]);
    fprintf(f, "` |");
    for (int q = 0; q < 4; q++) {
      size_t a = k * (size_t)q / 4, b = k * (size_t)(q + 1) / 4, ok = 0;
      for (size_t i = a; i < b; i++)
        ok += t->outcome[row[i]] == 0;
      fprintf(f, " %.1f %% (%.4g - %.4g) |", 100.0 * (double)ok / (double)(b - a), val[a],
              val[b - 1]);
    }
    fprintf(f, "\n");
  }
  fprintf(f, "\n");
  free(val);
  free(row);
}

/* ---- common reasons ------------------------------------------------------------- */

typedef struct reason_count {
  const char *text;
  size_t count, first;
} reason_count;

static int cmp_reason_text(const void *a, const void *b)
{
  const reason_count *x = a, *y = b;
  int c = strcmp(x->text, y->text);
  return c ? c : (x->first > y->first) - (x->first < y->first);
}

static int cmp_reason_count(const void *a, const void *b)
{
  const reason_count *x = a, *y = b;
  if (x->count != y->count)
    return x->count < y->count ? 1 : -1;
  return (x->first > y->first) - (x->first < y->first);
}

void iso__sweep_common_reasons(FILE *f, const iso__sweep_table *t)
{
  size_t k = 0;
  for (size_t r = 0; r < t->n_rows; r++)
    k += t->outcome[r] != 0 && t->reason[r] != NULL;
  if (k == 0)
    return;
  reason_count *rc = malloc(k * sizeof *rc);
  if (!rc)
    return;
  k = 0;
  for (size_t r = 0; r < t->n_rows; r++)
    if (t->outcome[r] != 0 && t->reason[r])
      rc[k++] = (reason_count){t->reason[r], 1, t->idx[r]};
  qsort(rc, k, sizeof *rc, cmp_reason_text);
  size_t u = 0;
  for (size_t i = 0; i < k; i++) {
    if (u && !strcmp(rc[u - 1].text, rc[i].text)) {
      rc[u - 1].count++;
      continue;
    }
    rc[u++] = rc[i];
  }
  qsort(rc, u, sizeof *rc, cmp_reason_count);
  fprintf(f, "## Why cases were unmet or failed\n\n");
  fprintf(f, "| reason | cases | first case |\n|---|---:|---:|\n");
  for (size_t i = 0; i < u && i < LIST_REASONS; i++) {
    fprintf(f, "| ");
    iso__md_cell(f, rc[i].text);
    fprintf(f, " | %zu | %zu |\n", rc[i].count, rc[i].first);
  }
  if (u > LIST_REASONS)
    fprintf(f, "\n(%zu other reasons.)\n", u - LIST_REASONS);
  fprintf(f, "\n");
  free(rc);
}

/* ---- worst case ---------------------------------------------------------------------- */

void iso__sweep_worst_case(FILE *f, const iso__sweep_table *t, iso_sweep_summary *sum)
{
  size_t oc = iso__sweep_column(t, "objective");
  if (oc == (size_t)-1)
    return;
  long worst = -1;
  size_t wr = 0;
  double wv = -INFINITY;
  for (size_t r = 0; r < t->n_rows; r++) {
    double v = t->v[r * t->n_num + oc];
    if (isfinite(v) && v > wv) {
      wv = v;
      wr = r;
      worst = (long)t->idx[r];
    }
  }
  sum->worst_case = worst;
  sum->worst_objective = worst >= 0 ? wv : NAN;
  if (worst < 0)
    return;
  fprintf(f, "## Worst case\n\n");
  if (wv <= 0) {
    fprintf(f, "Every scored case meets every goal (objective 0).\n\n");
    return;
  }
  fprintf(f, "Case %ld has the largest objective, %.6g; outcome %s", worst, wv,
          iso__sweep_outcome_name(t->outcome[wr]));
  if (t->reason[wr]) {
    fprintf(f, " (");
    iso__md_cell(f, t->reason[wr]);
    fprintf(f, ")");
  }
  fprintf(f, ".\n\n| column | value |\n|---|---:|\n");
  for (size_t c = 0; c < t->n_num; c++) {
    double v = t->v[wr * t->n_num + c];
    fprintf(f, "| `");
    iso__md_cell(f, t->names[c + 3]);
    if (isfinite(v))
      fprintf(f, "` | %.6g |\n", v);
    else
      fprintf(f, "` | - |\n");
  }
  fprintf(f, "\n");
}
