/*
 * plot_env_draw.c - the numbers and drawing helpers the environment
 * pictures share (plot_env_int.h): legend values, a PSD's mean square,
 * curves thinned for drawing, lines through runs of finite points, the
 * frequency axis and the legend to the right of a panel.  Moved out of
 * plot_env.c unchanged.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <plplot.h>

#include "plot_env_int.h"
#include "plot_int.h"

double iso__env_max_abs(const double *v, size_t n)
{
  double a = 0.0;
  for (size_t i = 0; v && i < n; i++)
    if (isfinite(v[i]) && fabs(v[i]) > a)
      a = fabs(v[i]);
  return a;
}

/* Mean square of a PSD given by breakpoints, log-log between them (a
 * power law on each segment); NAN when the breakpoints do not make one. */
double iso__env_psd_mean_square(const iso_environment *e)
{
  if (!e->f_hz || !e->value || e->n < 2)
    return NAN;
  double ms = 0.0;
  for (size_t s = 0; s + 1 < e->n; s++) {
    double f0 = e->f_hz[s], f1 = e->f_hz[s + 1], s0 = e->value[s], s1 = e->value[s + 1];
    if (!(f0 > 0.0 && f1 > f0 && s0 > 0.0 && s1 > 0.0 && isfinite(f1) && isfinite(s0) &&
          isfinite(s1)))
      return NAN;
    double r = log(f1 / f0), a = log(s1 / s0) / r;
    ms += fabs(a + 1.0) < 1e-9 ? s0 * f0 * r : s0 * f0 / (a + 1.0) * (exp((a + 1.0) * r) - 1.0);
  }
  return ms;
}

/* A value for a legend, three significant digits ("1400", not
 * "1.4e+03", below a million): "n/a" when not finite, "0" when it counts
 * as zero. */
void iso__env_fmt_value(char *out, size_t cap, double v, double zero_amp)
{
  if (!isfinite(v))
    snprintf(out, cap, "n/a");
  else if (fabs(v) <= zero_amp)
    snprintf(out, cap, "0");
  else if (fabs(v) >= 999.5 && fabs(v) < 999500.0) {
    double q = pow(10.0, floor(log10(fabs(v))) - 2.0);
    snprintf(out, cap, "%.0f", round(v / q) * q);
  } else
    snprintf(out, cap, "%.3g", v);
}

/* ---- drawing helpers ---------------------------------------------------------- */

/* Points drawn per curve at most: past it each bucket of consecutive
 * points keeps its lowest and highest (and a break where it has a
 * non-finite value), so the envelope stays and the file stays small. */

/* Curve (E->x, y) into E->tx, E->ty, thinned to CURVE_MAX_POINTS.
 * Returns the count. */
size_t iso__env_thin(const env_pic *E, const double *y)
{
  const size_t n = E->n;
  if (n <= CURVE_MAX_POINTS) {
    memcpy(E->tx, E->x, n * sizeof *E->tx);
    memcpy(E->ty, y, n * sizeof *E->ty);
    return n;
  }
  size_t buckets = CURVE_MAX_POINTS / 3, k = 0;
  for (size_t b = 0; b < buckets; b++) {
    size_t i0 = (size_t)((double)b * (double)n / (double)buckets);
    size_t i1 = (size_t)((double)(b + 1) * (double)n / (double)buckets);
    i1 = i1 > n ? n : i1;
    size_t lo = n, hi = n, gap = n;
    for (size_t i = i0; i < i1; i++) {
      if (!(isfinite(E->x[i]) && isfinite(y[i]))) {
        gap = gap == n ? i : gap;
        continue;
      }
      if (lo == n || y[i] < y[lo])
        lo = i;
      if (hi == n || y[i] > y[hi])
        hi = i;
    }
    size_t keep[3] = {lo, hi, gap}; /* in index order, each once */
    for (int p = 1; p < 3; p++)
      for (int q = p; q > 0 && keep[q] < keep[q - 1]; q--) {
        size_t t = keep[q];
        keep[q] = keep[q - 1];
        keep[q - 1] = t;
      }
    for (int p = 0; p < 3; p++) {
      if (keep[p] == n || (p > 0 && keep[p] == keep[p - 1]))
        continue;
      E->tx[k] = E->x[keep[p]];
      E->ty[k] = keep[p] == gap ? NAN : y[keep[p]];
      k++;
    }
  }
  return k;
}

/* (x[i], y[i]) as lines through runs of finite points (a non-finite value
 * breaks the line; a lone point is a "+"). */
void iso__env_line_runs(const env_pic *E, const double *y)
{
  size_t n = iso__env_thin(E, y), start = 0;
  for (size_t i = 0; i <= n; i++) {
    if (i < n && isfinite(E->tx[i]) && isfinite(E->ty[i]))
      continue;
    size_t k = i - start;
    if (k >= 2)
      plline((PLINT)k, E->tx + start, E->ty + start);
    else if (k == 1)
      plptex(E->tx[start], E->ty[start], 1.0, 0.0, 0.5, "+");
    start = i + 1;
  }
}

/* A frequency axis (log10 [wlo, whi]) with labels even when it holds less
 * than two powers of ten. */
void iso__env_freq_axes(double wlo, double whi, const char *yopt)
{
  int decades = floor(whi + 1e-9) - ceil(wlo - 1e-9) >= 1.0;
  iso__axes(decades ? "bclnst" : "bclst", yopt);
  if (!decades)
    iso__freq_labels(wlo, whi);
}


void iso__env_legend_add(iso__env_legend *g, PLINT colour, PLINT style, PLFLT width, const char *text)
{
  int i = g->n++;
  g->opt[i] = PL_LEGEND_LINE;
  g->tcol[i] = C_BLACK;
  g->lcol[i] = colour;
  g->lsty[i] = style;
  g->lw[i] = width;
  snprintf(g->text[i], sizeof g->text[i], "%s", text);
}

/* The legend outside the viewport, to the right. */
void iso__env_legend_draw(const iso__env_legend *g)
{
  PLCHAR_VECTOR text[4];
  for (int i = 0; i < g->n; i++)
    text[i] = g->text[i];
  PLFLT w, h;
  pllegend(&w, &h, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
           PL_POSITION_VIEWPORT | PL_POSITION_OUTSIDE | PL_POSITION_RIGHT, 0.015, 0.0, 0.04,
           C_WHITE, C_BLACK, 1, 0, 0, g->n, g->opt, 0.8, 0.65, 1.8, 0.0, g->tcol, text, NULL,
           NULL, NULL, NULL, g->lcol, g->lsty, g->lw, NULL, NULL, NULL, NULL);
}

