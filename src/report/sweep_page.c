/*
 * sweep_page.c - a sweep summary's pictures (frequencies.svg, a histogram
 * per mode, and scatter_<parameter>.svg, the first parameters against the
 * six frequencies; plot_sweep.c) and its report.html (summary.md's text,
 * the base layout in 3D, the same histograms and scatters drawn by the
 * page; html_page.c), from the results table (sweep_report_int.h).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "isolayout/outdir.h"
#include "isolayout/sweep_run.h"
#include "report_int.h"
#include "sweep_int.h"
#include "plot_int.h"
#include "sweep_report_int.h"

#define MAX_SCATTER 3          /* parameters drawn against the frequencies */
#define SCATTER_POINTS 250     /* cases per scatter picture */


/* Draws the pictures and writes their lines of summary.md. */
void iso__sweep_pictures(FILE *md, iso_outdir *od, const iso__sweep_table *t)
{
  size_t fc[6];
  for (int j = 0; j < 6; j++) {
    char name[8];
    snprintf(name, sizeof name, "f%d", j + 1);
    fc[j] = iso__sweep_column(t, name);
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
        iso__md_cell(md, t->names[c + 3]);
        fprintf(md, "](scatter_%s.svg)\n\n", stem);
      } else
        fprintf(md, "(scatter_%s.svg could not be drawn.)\n\n", stem);
    }
  }
  for (int j = 0; j < 6; j++)
    free(f[j]);
  free(x);
}

/* ---- report.html ---------------------------------------------------------------------- */

/* report.html: the text of summary.md (md), the base layout, the cases'
 * frequencies and parameters column by column. */
iso_status iso__sweep_page_write(iso_outdir *od, const iso_sweep *s, const iso__sweep_table *t,
                                 const char *md)
{
  const iso_problem *base = iso_sweep_base(s);
  const iso_model *m = iso_problem_model(base);
  size_t n = t->n_rows, fc[6];
  int have_f = n > 0;
  for (int j = 0; j < 6 && have_f; j++) {
    char name[8];
    snprintf(name, sizeof name, "f%d", j + 1);
    have_f = (fc[j] = iso__sweep_column(t, name)) != (size_t)-1;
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
