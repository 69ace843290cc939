/*
 * plot_sweep.c - the pictures of a sweep's summary (sweep_report_int.h),
 * drawn with the machinery of plot.c (plot_int.h).
 *
 *   histograms  six panels (2 rows x 3), one per mode in ascending order:
 *               the count of cases per frequency bin, linear axes, with
 *               ceil(sqrt(n)) bins clamped to [5, 40] over the mode's own
 *               range; the panel's title gives its median
 *   scatter     the six frequencies of each case against one parameter,
 *               one colour per mode, linear axes; past max_points cases
 *               every k-th case (by index) is drawn, so the picture stays
 *               small and the same input gives the same picture
 * Failed cases (non-finite frequencies) are left out of both and counted
 * in the titles.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <plplot.h>

#include "plot_int.h"
#include "util_int.h"

_Static_assert(sizeof(PLFLT) == sizeof(double), "PLplot built with double precision");

/* Two colours beyond the shared palette (cmap0 has 16 entries). */
enum { C_PURPLE = C_COUNT, C_TEAL };
static const PLINT mode_colour[6] = {C_RED, C_GREEN, C_BLUE, C_RANGE_EDGE, C_PURPLE, C_TEAL};

static void extra_colours(void)
{
  plscol0a(C_PURPLE, 140, 60, 170, 1.0);
  plscol0a(C_TEAL, 20, 150, 150, 1.0);
}

/* The finite entries of v[n], sorted, into out; returns their count. */
static size_t finite_sorted(const double *v, size_t n, double *out)
{
  size_t k = 0;
  for (size_t i = 0; i < n; i++)
    if (isfinite(v[i]))
      out[k++] = v[i];
  iso__sort_doubles(out, NULL, k);
  return k;
}

/* [lo, hi] for an axis.  A range within rounding of one value (a mode the
 * parameters do not move: 55.039061062631546 and ...554 Hz) cannot be
 * labelled, and PLplot's svg device loops forever trying: anything
 * narrower than 1e-6 of its magnitude (where %g labels would all read the
 * same) is drawn as +/- 1 % around its middle. */
static void widen(double *lo, double *hi)
{
  double mag = fabs(*lo) > fabs(*hi) ? fabs(*lo) : fabs(*hi);
  if (*hi - *lo > 1e-6 * mag)
    return;
  double mid = 0.5 * (*lo + *hi), d = mag > 0 ? 0.01 * mag : 0.5;
  *lo = mid - d;
  *hi = mid + d;
}

/* ---- histograms ------------------------------------------------------------ */

static void histogram_panel(const double *sorted, size_t k, size_t n, int j, PLFLT x0, PLFLT x1,
                            PLFLT y0, PLFLT y1, size_t *counts)
{
  char t[128];
  plvpor(x0, x1, y0, y1);
  /* Fewer than five values make no histogram: say so instead. */
  if (k < 5) {
    plwind(0.0, 1.0, 0.0, 1.0);
    iso__axes("bc", "bc");
    if (k == 0)
      snprintf(t, sizeof t, "mode %d: no values", j + 1);
    else
      snprintf(t, sizeof t, "f%d: %zu value%s, too few for a histogram", j + 1, k,
               k == 1 ? "" : "s");
    iso__mtext("t", 0.8, 0.5, 0.5, t);
    return;
  }
  double lo = sorted[0], hi = sorted[k - 1];
  widen(&lo, &hi);
  size_t nb = (size_t)ceil(sqrt((double)k));
  nb = nb < 5 ? 5 : nb > 40 ? 40 : nb;
  memset(counts, 0, nb * sizeof *counts);
  double wbin = (hi - lo) / (double)nb;
  for (size_t i = 0; i < k; i++) {
    size_t b = (size_t)((sorted[i] - lo) / wbin);
    counts[b < nb ? b : nb - 1]++;
  }
  size_t cmax = 1;
  for (size_t b = 0; b < nb; b++)
    cmax = counts[b] > cmax ? counts[b] : cmax;
  plwind(lo, hi, 0.0, 1.08 * (double)cmax);
  iso__axes("bcnst", "bcnstv");
  plcol0(mode_colour[j]);
  for (size_t b = 0; b < nb; b++) {
    if (counts[b] == 0)
      continue;
    PLFLT a = lo + wbin * (double)b, c = a + wbin;
    PLFLT bx[4] = {a, c, c, a}, by[4] = {0.0, 0.0, (double)counts[b], (double)counts[b]};
    plfill(4, bx, by);
  }
  plcol0(C_BLACK);
  double med = k % 2 ? sorted[k / 2] : 0.5 * (sorted[k / 2 - 1] + sorted[k / 2]);
  if (k < n)
    snprintf(t, sizeof t, "f%d: median %.4g Hz (%zu failed)", j + 1, med, n - k);
  else
    snprintf(t, sizeof t, "f%d: median %.4g Hz", j + 1, med);
  iso__mtext("t", 0.8, 0.5, 0.5, t);
  iso__mtext("b", 3.0, 0.5, 0.5, "Hz");
  iso__mtext("l", 4.2, 0.5, 0.5, "cases");
}

static iso_status histograms_draw(const char *path, const double *const f[6], size_t n,
                                       const char *title)
{
  if (!path || !*path || !f)
    return ISO_EINVAL;
  double *sorted = malloc((n ? n : 1) * sizeof *sorted);
  size_t counts[40];
  if (!sorted)
    return ISO_ENOMEM;
  iso_picture pic;
  iso_status st = iso__pic_begin(&pic, 1200, 700);
  if (st == ISO_OK) {
    extra_colours();
    for (int j = 0; j < 6; j++) {
      size_t k = finite_sorted(f[j], n, sorted);
      int row = j / 3, col = j % 3;
      PLFLT x0 = 0.075 + 0.322 * col, y1 = 0.86 - 0.455 * row;
      histogram_panel(sorted, k, n, j, x0, x0 + 0.255, y1 - 0.31, y1, counts);
    }
    plvpor(0.0, 1.0, 0.0, 1.0);
    plwind(0.0, 1.0, 0.0, 1.0);
    plschr(0.0, 1.0);
    iso__text_at(0.5, 0.95, 0.5, title);
    plschr(0.0, 0.8);
    st = iso__pic_end(&pic, path);
  }
  free(sorted);
  return st;
}

typedef struct histograms_args {
  const double *const *f;
  size_t n;
  const char *title;
} histograms_args;

static iso_status histograms_thunk(const char *path, const void *args)
{
  const histograms_args *a = args;
  return histograms_draw(path, a->f, a->n, a->title);
}

iso_status iso__plot_sweep_histograms(const char *path, const double *const f[6], size_t n,
                                      const char *title)
{
  histograms_args a = {f, n, title};
  return iso__pic_isolated(path, histograms_thunk, &a);
}

/* ---- scatter ------------------------------------------------------------------ */

/* The range of the drawn cases (every step-th with a finite x and some
 * finite frequency): OUT: the window before widening, how many are drawn
 * and how many left out. */
typedef struct scatter_range {
  double xlo, xhi, ylo, yhi;
  size_t drawn, left_out;
} scatter_range;

static scatter_range scatter_extent(const double *x, const double *const f[6], size_t n,
                                    size_t step)
{
  scatter_range r = {INFINITY, -INFINITY, INFINITY, -INFINITY, 0, 0};
  for (size_t i = 0; i < n; i += step) {
    if (!isfinite(x[i])) {
      r.left_out++;
      continue;
    }
    int any = 0;
    for (int j = 0; j < 6; j++)
      if (isfinite(f[j][i])) {
        r.ylo = f[j][i] < r.ylo ? f[j][i] : r.ylo;
        r.yhi = f[j][i] > r.yhi ? f[j][i] : r.yhi;
        any = 1;
      }
    if (!any) {
      r.left_out++;
      continue;
    }
    r.xlo = x[i] < r.xlo ? x[i] : r.xlo;
    r.xhi = x[i] > r.xhi ? x[i] : r.xhi;
    r.drawn++;
  }
  if (r.drawn == 0)
    r.xlo = r.xhi = r.ylo = r.yhi = 0;
  return r;
}

/* The frame's axis labels and title (how many cases, which were left out). */
static void scatter_labels(const char *xlabel, const scatter_range *r, size_t n, size_t step)
{
  char t[512], lab[200];
  iso__pl_escape(lab, sizeof lab, xlabel);
  iso__mtext("b", 3.0, 0.5, 0.5, lab);
  iso__mtext("l", 4.0, 0.5, 0.5, "natural frequency (Hz)");
  if (step > 1)
    snprintf(t, sizeof t, "Frequencies against %s: %zu of %zu cases (every %zu-th)", lab,
             r->drawn, n, step);
  else
    snprintf(t, sizeof t, "Frequencies against %s: %zu cases", lab, r->drawn);
  if (r->left_out)
    snprintf(t + strlen(t), sizeof t - strlen(t), ", %zu failed", r->left_out);
  plschr(0.0, 1.0);
  iso__mtext("t", 1.5, 0.5, 0.5, t);
  plschr(0.0, 0.8);
}

/* The points: a 0.9 mm square per case and mode, in the mode's colour. */
static void scatter_points(const double *x, const double *const f[6], size_t n, size_t step)
{
  double wx, wy;
  iso__world_per_mm(&wx, &wy);
  double hx = 0.45 * wx, hy = 0.45 * wy; /* half a 0.9 mm square */
  for (int j = 0; j < 6; j++) {
    plcol0(mode_colour[j]);
    for (size_t i = 0; i < n; i += step) {
      if (!isfinite(x[i]) || !isfinite(f[j][i]))
        continue;
      PLFLT bx[4] = {x[i] - hx, x[i] + hx, x[i] + hx, x[i] - hx};
      PLFLT by[4] = {f[j][i] - hy, f[j][i] - hy, f[j][i] + hy, f[j][i] + hy};
      plfill(4, bx, by);
    }
  }
}

/* The legend, right of the frame: a swatch per mode. */
static void scatter_legend(void)
{
  char t[16];
  plvpor(0.86, 0.99, 0.12, 0.88);
  plwind(0.0, 1.0, 0.0, 1.0);
  for (int j = 0; j < 6; j++) {
    PLFLT y = 0.95 - 0.06 * j;
    PLFLT bx[4] = {0.02, 0.14, 0.14, 0.02}, by[4] = {y - 0.015, y - 0.015, y + 0.015, y + 0.015};
    plcol0(mode_colour[j]);
    plfill(4, bx, by);
    plcol0(C_BLACK);
    snprintf(t, sizeof t, "f%d", j + 1);
    plptex(0.22, y - 0.01, 1.0, 0.0, 0.0, t);
  }
}

static iso_status scatter_draw(const char *path, const double *x, const double *const f[6],
                               size_t n, const char *xlabel, size_t max_points)
{
  if (!path || !*path || !x || !f || max_points == 0)
    return ISO_EINVAL;
  size_t step = (n + max_points - 1) / max_points;
  step = step ? step : 1;
  scatter_range r = scatter_extent(x, f, n, step);
  widen(&r.xlo, &r.xhi);
  widen(&r.ylo, &r.yhi);
  double xm = 0.03 * (r.xhi - r.xlo), ym = 0.05 * (r.yhi - r.ylo);
  iso_picture pic;
  iso_status st = iso__pic_begin(&pic, 900, 600);
  if (st != ISO_OK)
    return st;
  extra_colours();
  plvpor(0.10, 0.84, 0.12, 0.88);
  plwind(r.xlo - xm, r.xhi + xm, r.ylo - ym, r.yhi + ym);
  iso__axes("bcnst", "bcnstv");
  scatter_labels(xlabel, &r, n, step);
  scatter_points(x, f, n, step);
  scatter_legend();
  return iso__pic_end(&pic, path);
}

typedef struct scatter_args {
  const double *x;
  const double *const *f;
  size_t n;
  const char *xlabel;
  size_t max_points;
} scatter_args;

static iso_status scatter_thunk(const char *path, const void *args)
{
  const scatter_args *a = args;
  return scatter_draw(path, a->x, a->f, a->n, a->xlabel, a->max_points);
}

iso_status iso__plot_sweep_scatter(const char *path, const double *x, const double *const f[6],
                                   size_t n, const char *xlabel, size_t max_points)
{
  scatter_args a = {x, f, n, xlabel, max_points};
  return iso__pic_isolated(path, scatter_thunk, &a);
}
