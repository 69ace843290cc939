/*
 * sweep_report.c - the summary of a finished sweep (isolayout/sweep_run.h):
 * DIR/summary.md and its pictures, and DIR/report.html (summary.md's text,
 * the base layout in 3D, the frequencies' histograms and scatters against
 * each parameter; html_page.c), from DIR/results.csv read back (so a
 * report can be made again, and a baseline can be any earlier run's
 * directory).
 *
 * Statistics of a column are over its finite values (a failed case leaves
 * its outputs empty): min, the 5th, 50th and 95th percentiles (linear
 * interpolation between order statistics, Hyndman & Fan type 7: with the
 * k sorted values x_0..x_{k-1}, P(p) = x_a + (h - a)(x_{a+1} - x_a) where
 * h = (k - 1) p, a = floor(h)), and max.
 *
 * Yield (tolerance studies): the fraction of cases whose outcome is ok,
 * i.e. every goal met (a failed case counts as not meeting them), with the
 * Wilson score interval at 95 % (E. B. Wilson, JASA 22 (1927) 209-212):
 *   (p + z^2/2n +/- z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n),  z = 1.959964,
 * which stays inside [0, 1] and is honest near 0 and 1 where the normal
 * approximation is not.  The worst case is the one with the largest
 * objective (the sum of the goals' penalties).
 */
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "isolayout/sweep_run.h"
#include "isolayout/outdir.h"
#include "report_int.h"
#include "sweep_int.h"
#include "plot_int.h"
#include "util_int.h"

#define Z95 1.959963984540054
#define MAX_SCATTER 3          /* parameters drawn against the frequencies */
#define SCATTER_POINTS 250     /* cases per scatter picture */
#define LIST_CHANGED 50        /* baseline changes listed in summary.md */
#define LIST_REASONS 10        /* most common reasons listed */

static const char *const outcome_names[3] = {"ok", "unmet", "failed"};
static const char *const plan_names[3] = {"grid", "latin_hypercube", "monte_carlo"};
static const char *const action_names[3] = {"modes", "optimize", "response"};

/* iso_wilson_interval() is in src/util/wilson.c (the search layer uses it too). */

/* ---- results.csv read back --------------------------------------------------- */

typedef struct table {
  size_t n_cols;          /* every column */
  char **names;           /* [n_cols] */
  size_t n_num;           /* numeric columns: n_cols - 3 (after case, outcome, reason) */
  size_t n_param;         /* the numeric columns before f1 */
  size_t n_rows;
  size_t *idx;            /* [n_rows] case index */
  unsigned char *outcome; /* [n_rows] 0 ok, 1 unmet, 2 failed */
  char **reason;          /* [n_rows], NULL when empty */
  double *v;              /* [n_rows][n_num], NAN when empty */
} table;

static void table_free(table *t)
{
  for (size_t c = 0; t->names && c < t->n_cols; c++)
    free(t->names[c]);
  free(t->names);
  for (size_t r = 0; t->reason && r < t->n_rows; r++)
    free(t->reason[r]);
  free(t->reason);
  free(t->idx);
  free(t->outcome);
  free(t->v);
  memset(t, 0, sizeof *t);
}

/* One CSV field at *p (RFC 4180 quoting) into out[cap] (cut to fit).
 * Advances *p past the field and its comma; returns 1 when the row ends
 * after it (newline or end of text), 0 when another field follows. */
static int csv_field(const char **p, const char *end, char *out, size_t cap)
{
  const char *s = *p;
  size_t n = 0;
  if (s < end && *s == '"') {
    s++;
    while (s < end) {
      if (*s == '"') {
        if (s + 1 < end && s[1] == '"') {
          if (n + 1 < cap)
            out[n++] = '"';
          s += 2;
          continue;
        }
        s++;
        break;
      }
      if (n + 1 < cap)
        out[n++] = *s;
      s++;
    }
  }
  while (s < end && *s != ',' && *s != '\n') {
    if (n + 1 < cap && *s != '\r')
      out[n++] = *s;
    s++;
  }
  out[n] = '\0';
  int last = s >= end || *s == '\n';
  *p = s < end ? s + 1 : s;
  return last;
}

static char *read_file(const char *path, size_t *len)
{
  FILE *f = fopen(path, "rb");
  if (!f)
    return NULL;
  size_t cap = 1 << 16, n = 0;
  char *buf = malloc(cap);
  while (buf) {
    if (n == cap) {
      char *q = realloc(buf, cap * 2);
      if (!q) {
        free(buf);
        buf = NULL;
        break;
      }
      buf = q;
      cap *= 2;
    }
    size_t r = fread(buf + n, 1, cap - n, f);
    n += r;
    if (r == 0)
      break;
  }
  if (buf && ferror(f)) {
    free(buf);
    buf = NULL;
  }
  fclose(f);
  *len = n;
  return buf;
}

/* DIR/results.csv into t.  ISO_OK; ISO_ENOTFOUND (no such file), ISO_EIO
 * (it cannot be read), ISO_EPARSE (it is not a sweep's results: its header
 * or a row), ISO_ENOMEM; msg says which. */
static iso_status load_table(const char *dir, table *t, char *msg, size_t msz)
{
  char path[1200];
  snprintf(path, sizeof path, "%s/results.csv", dir);
  memset(t, 0, sizeof *t);
  size_t len = 0;
  char *text = read_file(path, &len);
  if (!text) {
    int err = errno;
    snprintf(msg, msz, "cannot read %s: %s", path, strerror(err));
    return err == ENOENT || err == ENOTDIR ? ISO_ENOTFOUND : err == ENOMEM ? ISO_ENOMEM : ISO_EIO;
  }
  iso_status st = ISO_ENOMEM;
  const char *p = text, *end = text + len;
  char *field = malloc(4096);
  if (!field)
    goto done;
  /* header */
  size_t cap = 16;
  t->names = malloc(cap * sizeof *t->names);
  if (!t->names)
    goto done;
  for (int last = 0; !last && p < end;) {
    last = csv_field(&p, end, field, 4096);
    if (t->n_cols == cap) {
      char **q = realloc(t->names, 2 * cap * sizeof *q);
      if (!q)
        goto done;
      t->names = q;
      cap *= 2;
    }
    if (!(t->names[t->n_cols] = strdup(field)))
      goto done;
    t->n_cols++;
  }
  st = ISO_EPARSE;
  if (t->n_cols < 4 || strcmp(t->names[0], "case") || strcmp(t->names[1], "outcome") ||
      strcmp(t->names[2], "reason")) {
    snprintf(msg, msz, "%s is not a sweep's results (header)", path);
    goto done;
  }
  t->n_num = t->n_cols - 3;
  t->n_param = t->n_num;
  for (size_t c = 3; c < t->n_cols; c++)
    if (!strcmp(t->names[c], "f1")) {
      t->n_param = c - 3;
      break;
    }
  size_t rows = 0;
  for (const char *q = p; q < end; q++)
    rows += *q == '\n';
  if (end > p && end[-1] != '\n')
    rows++;
  st = ISO_ENOMEM;
  t->idx = malloc((rows ? rows : 1) * sizeof *t->idx);
  t->outcome = malloc(rows ? rows : 1);
  t->reason = calloc(rows ? rows : 1, sizeof *t->reason);
  t->v = malloc((rows ? rows : 1) * (t->n_num ? t->n_num : 1) * sizeof *t->v);
  if (!t->idx || !t->outcome || !t->reason || !t->v)
    goto done;
  st = ISO_EPARSE;
  while (p < end && t->n_rows < rows) {
    size_t r = t->n_rows;
    int last = 0;
    size_t c = 0;
    char *e;
    for (; !last && p < end; c++) {
      last = csv_field(&p, end, field, 4096);
      if (c == 0) {
        t->idx[r] = (size_t)strtoull(field, &e, 10);
        if (e == field || *e)
          break;
      } else if (c == 1) {
        int o = !strcmp(field, "ok") ? 0 : !strcmp(field, "unmet") ? 1 : !strcmp(field, "failed") ? 2 : -1;
        if (o < 0)
          break;
        t->outcome[r] = (unsigned char)o;
      } else if (c == 2) {
        if (field[0] && !(t->reason[r] = strdup(field))) {
          st = ISO_ENOMEM;
          goto done;
        }
      } else if (c < t->n_cols) {
        double v = strtod(field, &e);
        t->v[r * t->n_num + (c - 3)] = field[0] && !*e ? v : NAN;
      }
    }
    if (c != t->n_cols || !last) {
      snprintf(msg, msz, "%s: row %zu does not match the header", path, r + 1);
      t->n_rows = r + 1; /* free its reason too */
      goto done;
    }
    t->n_rows++;
  }
  st = ISO_OK;
done:
  if (st == ISO_ENOMEM)
    snprintf(msg, msz, "out of memory reading %s", path);
  free(field);
  free(text);
  if (st != ISO_OK)
    table_free(t);
  return st;
}

static size_t column(const table *t, const char *name)
{
  for (size_t c = 3; c < t->n_cols; c++)
    if (!strcmp(t->names[c], name))
      return c - 3;
  return (size_t)-1;
}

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
static size_t column_stats(const table *t, size_t c, double *scratch, double q[5])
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

/* Markdown table text: '|' escaped, control bytes as spaces. */
static void md_text(FILE *f, const char *s)
{
  for (; s && *s; s++) {
    if (*s == '|')
      fputs("\\|", f);
    else
      fputc((unsigned char)*s < 0x20 ? ' ' : *s, f);
  }
}

static void stats_table(FILE *f, const table *t, size_t from, size_t to, double *scratch)
{
  fprintf(f, "| column | cases | min | p5 | p50 | p95 | max |\n");
  fprintf(f, "|---|---:|---:|---:|---:|---:|---:|\n");
  for (size_t c = from; c < to; c++) {
    double q[5];
    size_t k = column_stats(t, c, scratch, q);
    fprintf(f, "| `");
    md_text(f, t->names[c + 3]);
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
static void outcome_by_parameter(FILE *f, const table *t)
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
    md_text(f, t->names[c + 3]);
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

static void common_reasons(FILE *f, const table *t)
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
    md_text(f, rc[i].text);
    fprintf(f, " | %zu | %zu |\n", rc[i].count, rc[i].first);
  }
  if (u > LIST_REASONS)
    fprintf(f, "\n(%zu other reasons.)\n", u - LIST_REASONS);
  fprintf(f, "\n");
  free(rc);
}

/* ---- pictures ---------------------------------------------------------------------- */

/* Draws the pictures and writes their lines of summary.md. */
static void pictures(FILE *md, iso_outdir *od, const table *t)
{
  size_t fc[6];
  for (int j = 0; j < 6; j++) {
    char name[8];
    snprintf(name, sizeof name, "f%d", j + 1);
    fc[j] = column(t, name);
    if (fc[j] == (size_t)-1 || t->n_rows == 0)
      return;
  }
  double *f[6] = {NULL}, *x = malloc(t->n_rows * sizeof *x);
  int ok = x != NULL;
  for (int j = 0; j < 6 && ok; j++)
    ok = (f[j] = malloc(t->n_rows * sizeof *f[j])) != NULL;
  if (ok) {
    for (int j = 0; j < 6; j++)
      for (size_t r = 0; r < t->n_rows; r++)
        f[j][r] = t->v[r * t->n_num + fc[j]];
    fprintf(md, "## Pictures\n\n");
    char path[1200], title[128];
    snprintf(title, sizeof title, "Natural frequencies over %zu cases", t->n_rows);
    const double *const *cf = (const double *const *)f;
    if (iso_outdir_claim(od, "frequencies.svg", path, sizeof path) == ISO_OK &&
        iso__plot_sweep_histograms(path, cf, t->n_rows, title) == ISO_OK)
      fprintf(md, "![histograms of the six frequencies](frequencies.svg)\n\n");
    else
      fprintf(md, "(frequencies.svg could not be drawn.)\n\n");
    for (size_t c = 0; c < t->n_param && c < MAX_SCATTER; c++) {
      char stem[ISO_OUTDIR_NAME_MAX + 1], name[ISO_OUTDIR_NAME_MAX + 16];
      for (size_t r = 0; r < t->n_rows; r++)
        x[r] = t->v[r * t->n_num + c];
      /* A safe file name from the column name (outdir.h: '*' as "all"). */
      if (iso_outdir_stem(od, t->names[c + 3], stem, sizeof stem) != ISO_OK)
        snprintf(stem, sizeof stem, "%zu", c + 1);
      snprintf(name, sizeof name, "scatter_%s.svg", stem);
      if (iso_outdir_claim(od, name, path, sizeof path) == ISO_OK &&
          iso__plot_sweep_scatter(path, x, cf, t->n_rows, t->names[c + 3], SCATTER_POINTS) ==
              ISO_OK) {
        fprintf(md, "![frequencies against ");
        md_text(md, t->names[c + 3]);
        fprintf(md, "](scatter_%s.svg)\n\n", stem);
      } else
        fprintf(md, "(scatter_%s.svg could not be drawn.)\n\n", stem);
    }
  }
  for (int j = 0; j < 6; j++)
    free(f[j]);
  free(x);
}

/* ---- baseline ------------------------------------------------------------------------ */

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
  table t;
  iso_status st = load_table(baseline_dir, &t, message, message_size);
  if (st == ISO_ENOTFOUND)
    snprintf(message, message_size, "no results.csv in %.600s (%s)", baseline_dir,
             "is it the directory of an earlier sweep run?");
  if (st != ISO_OK)
    return st;
  baseline_identity(s, baseline_dir, t.n_rows, b);
  table_free(&t);
  return ISO_OK;
}

static iso_status baseline(FILE *md, iso_outdir *od, const iso_sweep *s, const char *bdir,
                           const table *t, iso_sweep_summary *sum, char *msg, size_t msz)
{
  table b;
  iso_status st = load_table(bdir, &b, msg, msz);
  if (st != ISO_OK)
    return st;
  sum->have_baseline = 1;
  iso_sweep_baseline id;
  baseline_identity(s, bdir, b.n_rows, &id);
  /* Both tables are in case order; walk them together. */
  iso_outfile *of;
  st = iso_outdir_begin(od, "baseline_changes.csv", &of);
  if (st != ISO_OK) {
    table_free(&b);
    snprintf(msg, msz, "%s", iso_outdir_message(od));
    return st;
  }
  FILE *f = iso_outfile_stream(of);
  fprintf(f, "case,baseline,now,reason\n");
  size_t moved[3][3] = {{0}};
  fprintf(md, "## Against the baseline\n\n");
  fprintf(md, "Baseline: `");
  md_text(md, bdir);
  fprintf(md, "` (%zu cases; this run %zu).\n\n", b.n_rows, t->n_rows);
  if (!id.same) {
    fprintf(md, "**Warning:** ");
    md_text(md, id.warning);
    fprintf(md, ".\n\n");
  }
  size_t i = 0, k = 0, listed = 0;
  while (i < t->n_rows || k < b.n_rows) {
    if (k >= b.n_rows || (i < t->n_rows && t->idx[i] < b.idx[k])) {
      sum->baseline_missing++;
      i++;
      continue;
    }
    if (i >= t->n_rows || b.idx[k] < t->idx[i]) {
      sum->baseline_missing++;
      k++;
      continue;
    }
    int was = b.outcome[k], now = t->outcome[i];
    moved[was][now]++;
    if (was != now) {
      sum->baseline_changed++;
      fprintf(f, "%zu,%s,%s,", t->idx[i], outcome_names[was], outcome_names[now]);
      const char *r = t->reason[i] ? t->reason[i] : "";
      fputc('"', f);
      for (const char *q = r; *q; q++) {
        if (*q == '"')
          fputc('"', f);
        fputc(*q, f);
      }
      fputs("\"\n", f);
      if (listed++ == 0)
        fprintf(md, "| case | baseline | now | reason now |\n|---:|---|---|---|\n");
      if (listed <= LIST_CHANGED) {
        fprintf(md, "| %zu | %s | %s | ", t->idx[i], outcome_names[was], outcome_names[now]);
        md_text(md, r);
        fprintf(md, " |\n");
      }
    }
    i++;
    k++;
  }
  if ((st = iso_outfile_end(of, 1)) != ISO_OK) {
    table_free(&b);
    snprintf(msg, msz, "%s", iso_outdir_message(od));
    return st;
  }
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
        fprintf(md, "%s %s -> %s: %zu", any ? ";" : "", outcome_names[a], outcome_names[c],
                moved[a][c]);
        any = 1;
      }
  fprintf(md, "%s\n\n", any ? "." : " none.");
  table_free(&b);
  return ISO_OK;
}

/* ---- report.html ---------------------------------------------------------------------- */

/* report.html: the text of summary.md (md), the base layout, the cases'
 * frequencies and parameters column by column. */
static iso_status write_page(iso_outdir *od, const iso_sweep *s, const table *t, const char *md)
{
  const iso_problem *base = iso_sweep_base(s);
  const iso_model *m = iso_problem_model(base);
  size_t n = t->n_rows, fc[6];
  int have_f = n > 0;
  for (int j = 0; j < 6 && have_f; j++) {
    char name[8];
    snprintf(name, sizeof name, "f%d", j + 1);
    have_f = (fc[j] = column(t, name)) != (size_t)-1;
  }
  size_t np = have_f ? t->n_param : 0;
  double *col = have_f ? malloc((6 + np) * n * sizeof *col) : NULL;
  const double **param = calloc(np ? np : 1, sizeof *param);
  const char **pname = calloc(np ? np : 1, sizeof *pname);
  iso__html_sweep sw = {n, {NULL}, np, pname, param};
  if (have_f && (!col || !param || !pname)) {
    free(col);
    free(param);
    free(pname);
    return ISO_ENOMEM;
  }
  for (size_t c = 0; have_f && c < 6 + np; c++) {
    size_t from = c < 6 ? fc[c] : c - 6;
    for (size_t r = 0; r < n; r++)
      col[c * n + r] = t->v[r * t->n_num + from];
    if (c < 6)
      sw.f[c] = col + c * n;
    else {
      param[c - 6] = col + c * n;
      pname[c - 6] = t->names[c - 6 + 3];
    }
  }
  char title[256];
  const char *name = iso_model_name(m);
  snprintf(title, sizeof title, "Sweep summary%s%s", name[0] ? ": " : "", name);
  iso__html_page pg = {title, md,   m,    iso_problem_design(base), NULL, NULL,
                       0,     NULL, NULL, have_f ? &sw : NULL, NULL};
  iso_status st = iso__html_page_write(od, "report.html", &pg);
  free(col);
  free(param);
  free(pname);
  return st;
}

/* ---- summary.md ----------------------------------------------------------------------- */

static void header(FILE *f, const iso_sweep *s, const table *t)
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
    md_text(f, t->names[c + 3]);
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

static void worst_case(FILE *f, const table *t, iso_sweep_summary *sum)
{
  size_t oc = column(t, "objective");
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
          outcome_names[t->outcome[wr]]);
  if (t->reason[wr]) {
    fprintf(f, " (");
    md_text(f, t->reason[wr]);
    fprintf(f, ")");
  }
  fprintf(f, ".\n\n| column | value |\n|---|---:|\n");
  for (size_t c = 0; c < t->n_num; c++) {
    double v = t->v[wr * t->n_num + c];
    fprintf(f, "| `");
    md_text(f, t->names[c + 3]);
    if (isfinite(v))
      fprintf(f, "` | %.6g |\n", v);
    else
      fprintf(f, "` | - |\n");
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
  table t;
  iso_status st = load_table(dir, &t, message, message_size);
  if (st != ISO_OK)
    return st == ISO_ENOTFOUND || st == ISO_EPARSE ? ISO_EIO : st;
  /* This run's parameters are the sweep's columns (a run without the
   * frequency columns has no "f1" to end them). */
  size_t np = iso_sweep_column_count(s);
  t.n_param = np < t.n_num ? np : t.n_num;
  for (size_t r = 0; r < t.n_rows; r++) {
    sum->ok += t.outcome[r] == 0;
    sum->unmet += t.outcome[r] == 1;
    sum->failed += t.outcome[r] == 2;
  }
  sum->cases = t.n_rows;
  sum->tolerance = iso_sweep_is_tolerance(s);
  sum->yield = t.n_rows ? (double)sum->ok / (double)t.n_rows : NAN;
  iso_wilson_interval(sum->ok, t.n_rows, Z95, &sum->yield_lo, &sum->yield_hi);

  /* summary.md is written into memory first: report.html shows the same text */
  double *scratch = malloc((t.n_rows ? t.n_rows : 1) * sizeof *scratch);
  char *md = NULL;
  size_t md_len = 0;
  FILE *f = scratch ? open_memstream(&md, &md_len) : NULL;
  if (!f) {
    st = ISO_ENOMEM;
    snprintf(message, message_size, "out of memory");
    goto done;
  }
  header(f, s, &t);
  fprintf(f, "## Outcomes\n\n| outcome | cases | share |\n|---|---:|---:|\n");
  size_t counts[3] = {sum->ok, sum->unmet, sum->failed};
  for (int o = 0; o < 3; o++)
    fprintf(f, "| %s | %zu | %.2f %% |\n", outcome_names[o], counts[o],
            t.n_rows ? 100.0 * (double)counts[o] / (double)t.n_rows : 0.0);
  fprintf(f, "\nok: every goal met (or no goals) and no isolator over a limit; unmet: some "
             "goal or limit missed; failed: the case could not be evaluated (reason in the "
             "row).\n\n");
  if (sum->tolerance) {
    fprintf(f, "## Yield\n\n**%.2f %%** of the cases meet every goal (%zu of %zu); Wilson "
               "95 %% interval **%.2f %% - %.2f %%**.\n\n",
            100 * sum->yield, sum->ok, t.n_rows, 100 * sum->yield_lo, 100 * sum->yield_hi);
  }
  goals_list(f, s);
  worst_case(f, &t, sum);
  if (t.n_param) {
    fprintf(f, "## Parameters\n\n");
    stats_table(f, &t, 0, t.n_param, scratch);
  }
  fprintf(f, "## Outputs\n\nOver the cases that have the value (failed cases have none); "
             "frequencies in Hz, ascending per case (f1 is each case's lowest mode).\n\n");
  stats_table(f, &t, t.n_param, t.n_num, scratch);
  outcome_by_parameter(f, &t);
  common_reasons(f, &t);
  if (baseline_dir) {
    st = baseline(f, od, s, baseline_dir, &t, sum, message, message_size);
    if (st != ISO_OK) {
      fclose(f);
      goto done;
    }
  }
  pictures(f, od, &t);
  if (fclose(f) != 0) {
    st = ISO_ENOMEM;
    snprintf(message, message_size, "out of memory");
    goto done;
  }
  if ((st = iso__report_text_write(od, "summary.md", md, md_len)) != ISO_OK ||
      (st = write_page(od, s, &t, md)) != ISO_OK)
    snprintf(message, message_size, "%s",
             st == ISO_ENOMEM ? "out of memory" : iso_outdir_message(od));
done:
  free(md);
  free(scratch);
  table_free(&t);
  /* A results.csv missing or not a sweep's is a file that cannot be read
   * (the contract of iso_sweep_report()). */
  return st == ISO_ENOTFOUND || st == ISO_EPARSE ? ISO_EIO : st;
}
