/*
 * plot_curves.c - iso_plot_convergence (the objective of every evaluation,
 * thin, and the best so far, thick, log y) and iso_plot_transmissibility
 * (|T| of the CG translations, G/G, top, and rotations, bottom, against
 * frequency, log-log, with band goals shaded and the natural frequencies
 * as dashed lines), isolayout/report.h.  Drawn with the machinery of
 * plot.c (plot_int.h).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <plplot.h>

#include "isolayout/report.h"
#include "isolayout/response.h"
#include "outdir_int.h"
#include "plot_int.h"

/* On a log axis a value at or below the floor (zero, negative) counts as
 * zero: objectives below 1e-16, and |T| below 1e-12 (round-off of exact
 * zeros, e.g. of an unrestrained DOF, is around 1e-16 of the input). */
#define CONV_FLOOR 1e-16
#define TR_FLOOR 1e-12

/* ---- convergence -------------------------------------------------------------- */

/* Keeps at most this many points per curve (min and max of each bucket). */
#define CONV_MAX_POINTS 4000

/* Fills x[], y[] (log10) with the curve v[n], thinned to CONV_MAX_POINTS by
 * keeping the extremes of each bucket in order.  Returns the count. */
static size_t conv_points(const double *v, size_t n, PLFLT *x, PLFLT *y)
{
  if (n <= CONV_MAX_POINTS) {
    for (size_t i = 0; i < n; i++) {
      x[i] = (PLFLT)(i + 1);
      y[i] = iso__log_value(v[i], CONV_FLOOR);
    }
    return n;
  }
  size_t buckets = CONV_MAX_POINTS / 2, k = 0;
  for (size_t b = 0; b < buckets; b++) {
    size_t i0 = (size_t)((double)b * (double)n / (double)buckets);
    size_t i1 = (size_t)((double)(b + 1) * (double)n / (double)buckets);
    if (i1 > n)
      i1 = n;
    size_t imin = n, imax = n;
    for (size_t i = i0; i < i1; i++) {
      double lv = iso__log_value(v[i], CONV_FLOOR);
      if (isnan(lv)) /* -INFINITY (zero) is a value, the lowest */
        continue;
      if (imin == n || lv < iso__log_value(v[imin], CONV_FLOOR))
        imin = i;
      if (imax == n || lv > iso__log_value(v[imax], CONV_FLOOR))
        imax = i;
    }
    if (imin == n)
      continue;
    size_t first = imin < imax ? imin : imax, second = imin < imax ? imax : imin;
    x[k] = (PLFLT)(first + 1);
    y[k++] = iso__log_value(v[first], CONV_FLOOR);
    if (second != first) {
      x[k] = (PLFLT)(second + 1);
      y[k++] = iso__log_value(v[second], CONV_FLOOR);
    }
  }
  return k;
}

/* The objective axis's range over both series' log values (-1..1 when
 * there are none); -1 when out of memory. */
static int conv_yrange(const PLFLT *hy, size_t nh, const PLFLT *by, size_t nb, double *ylo,
                       double *yhi)
{
  *ylo = -1.0;
  *yhi = 1.0;
  if (nh + nb == 0)
    return 0;
  double *all = malloc((nh + nb) * sizeof *all);
  if (!all)
    return -1;
  memcpy(all, hy, nh * sizeof *all);
  memcpy(all + nh, by, nb * sizeof *all);
  iso__log_range(all, nh + nb, 16.0, ylo, yhi);
  free(all);
  return 0;
}

/* The notes under the curves: no finite value at all, or values <= 0 drawn
 * on the bottom axis (log -infinity). */
static void conv_notes(const PLFLT *hy, size_t nh, const PLFLT *by, size_t nb, double xmid,
                       double ymid)
{
  int zeros = 0, values = 0; /* values <= 0 go on the bottom axis */
  for (size_t i = 0; i < nh; i++) {
    zeros |= hy[i] == -INFINITY;
    values |= !isnan(hy[i]);
  }
  for (size_t i = 0; i < nb; i++) {
    zeros |= by[i] == -INFINITY;
    values |= !isnan(by[i]);
  }
  if (!values) {
    plcol0(C_BLACK);
    plptex(xmid, ymid, 1.0, 0.0, 0.5, "no finite objective values");
  }
  if (zeros) {
    plschr(0.0, 0.6);
    plcol0(C_BLACK);
    iso__mtext("b", 4.5, 0.0, 0.0, "values <= 0 are drawn on the bottom axis");
    plschr(0.0, 0.8);
  }
}

/* The legend of the two curves, top right. */
static void conv_legend(void)
{
  PLINT opt[2] = {PL_LEGEND_LINE, PL_LEGEND_LINE};
  PLINT tcol[2] = {C_BLACK, C_BLACK}, lcol[2] = {C_HISTORY, C_RED}, lsty[2] = {1, 1};
  PLFLT lw[2] = {0.8, 2.5};
  PLCHAR_VECTOR text[2] = {"objective per evaluation", "best so far"};
  PLFLT lgw, lgh;
  pllegend(&lgw, &lgh, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
           PL_POSITION_VIEWPORT | PL_POSITION_INSIDE | PL_POSITION_TOP | PL_POSITION_RIGHT,
           0.02, 0.03, 0.08, C_WHITE, C_BLACK, 1, 0, 0, 2, opt, 1.0, 0.8, 2.0, 0.0, tcol, text,
           NULL, NULL, NULL, NULL, lcol, lsty, lw, NULL, NULL, NULL, NULL);
}

static void conv_panel(const double *history, const double *best, size_t n)
{
  plvpor(0.10, 0.95, 0.12, 0.88);
  size_t cap = n < CONV_MAX_POINTS ? n : CONV_MAX_POINTS;
  PLFLT *hx = NULL, *hy = NULL, *bx = NULL, *by = NULL;
  size_t nh = 0, nb = 0;
  if (n > 0) {
    hx = malloc(cap * sizeof *hx);
    hy = malloc(cap * sizeof *hy);
    bx = malloc(cap * sizeof *bx);
    by = malloc(cap * sizeof *by);
    if (!hx || !hy || !bx || !by) {
      iso__pic_fail();
      goto out;
    }
    nh = conv_points(history, n, hx, hy);
    nb = conv_points(best, n, bx, by);
  }

  double ylo, yhi;
  if (conv_yrange(hy, nh, by, nb, &ylo, &yhi)) {
    iso__pic_fail();
    goto out;
  }
  double xlo = 1.0, xhi = n > 1 ? (double)n : 2.0;
  if (n <= 1)
    xlo = 0.0;
  plwind(xlo, xhi, ylo, yhi);
  plsxax(7, 0); /* evaluation numbers in full, not "(x10^5)" */
  iso__axes("bcnst", "bclnstv");
  iso__mtext("b", 3.0, 0.5, 0.5, "evaluation");
  iso__mtext("l", 4.0, 0.5, 0.5, "objective");
  char title[96];
  snprintf(title, sizeof title, "Convergence: %zu evaluation%s", n, n == 1 ? "" : "s");
  plschr(0.0, 1.0);
  iso__mtext("t", 1.5, 0.5, 0.5, title);
  plschr(0.0, 0.8);
  if (n == 0) {
    plptex(0.5 * (xlo + xhi), 0.5 * (ylo + yhi), 1.0, 0.0, 0.5, "no evaluations");
    goto out;
  }

  conv_notes(hy, nh, by, nb, 0.5 * (xlo + xhi), 0.5 * (ylo + yhi));
  plcol0(C_HISTORY);
  plwidth(0.8);
  iso__line_log(nh, hx, hy, ylo);
  plcol0(C_RED);
  plwidth(2.5);
  iso__line_log(nb, bx, by, ylo);
  plwidth(1.0);
  conv_legend();
out:
  free(hx);
  free(hy);
  free(bx);
  free(by);
}

static iso_status convergence_draw(const char *path, const double *history, const double *best,
                                       size_t n)
{
  if (!path || !*path || (n > 0 && !history))
    return ISO_EINVAL;
  double *own = NULL;
  if (n > 0 && !best) { /* derive the best so far */
    own = malloc(n * sizeof *own);
    if (!own)
      return ISO_ENOMEM;
    double b = NAN;
    for (size_t i = 0; i < n; i++) {
      if (isfinite(history[i]) && !(history[i] >= b))
        b = history[i];
      own[i] = b;
    }
    best = own;
  }
  iso_picture pic;
  iso_status st = iso__pic_begin(&pic, 900, 600);
  if (st == ISO_OK) {
    conv_panel(history, best, n);
    st = iso__pic_end(&pic, path);
  }
  free(own);
  return st;
}

typedef struct convergence_args {
  const double *history;
  const double *best;
  size_t n;
} convergence_args;

static iso_status convergence_thunk(const char *path, const void *args)
{
  const convergence_args *a = args;
  return convergence_draw(path, a->history, a->best, a->n);
}

iso_status iso_plot_convergence(const char *path, const double *history, const double *best,
                                size_t n)
{
  convergence_args a = {history, best, n};
  return iso__pic_isolated(path, convergence_thunk, &a);
}

/* ---- transmissibility --------------------------------------------------------- */

#define TR_POINTS 400

typedef struct tr_data {
  PLFLT lf[TR_POINTS];       /* log10 f */
  double lt[6][TR_POINTS];   /* log10 |T| per DOF, NAN where not finite */
  double flo, fhi;           /* requested range, Hz */
  double wlo, whi;           /* the same in log10 Hz: the plot window */
  const iso_modes *modes;
  const iso_design *d;
  int n_bands;
} tr_data;

static int tr_band(const tr_data *T, size_t i, double *lo, double *hi)
{
  const iso_goal *g = iso_design_goal(T->d, i);
  if (!g || g->kind != ISO_GOAL_BAND)
    return 0;
  *lo = g->min_hz > T->flo ? g->min_hz : T->flo;
  *hi = g->max_hz < T->fhi ? g->max_hz : T->fhi;
  return isfinite(*lo) && isfinite(*hi) && *lo > 0.0 && *lo < *hi;
}

/* Labels for a log frequency axis [wlo, whi] (log10 Hz) holding fewer
 * than two powers of ten, where PLplot writes one label or none: at the
 * 1, 2, 5 multiples inside when there are two or more, else at every
 * multiple 1..9 inside and, when that makes fewer than two, at the ends. */
static void freq_label(double lv, double wlo, double whi)
{
  char t[32];
  snprintf(t, sizeof t, "%.3g", pow(10.0, lv));
  plmtex("b", 1.6, (lv - wlo) / (whi - wlo), 0.5, t);
}

void iso__freq_labels(double wlo, double whi)
{
  double inside[2][24]; /* [0]: 1, 2, 5 multiples; [1]: all */
  int n[2] = {0, 0};
  for (double k = floor(wlo); k <= floor(whi) + 0.5; k += 1.0)
    for (int m = 1; m <= 9; m++) {
      double lv = k + log10((double)m);
      if (lv < wlo - 1e-9 || lv > whi + 1e-9)
        continue;
      if (n[0] < 24 && (m == 1 || m == 2 || m == 5))
        inside[0][n[0]++] = lv;
      if (n[1] < 24)
        inside[1][n[1]++] = lv;
    }
  int use = n[0] >= 2 ? 0 : 1;
  for (int i = 0; i < n[use]; i++)
    freq_label(inside[use][i], wlo, whi);
  if (n[use] >= 2)
    return;
  double gap = 0.15 * (whi - wlo);
  if (n[use] == 0 || inside[use][0] - wlo > gap)
    freq_label(wlo, wlo, whi);
  if (n[use] == 0 || whi - inside[use][0] > gap)
    freq_label(whi, wlo, whi);
}

/* One panel: DOFs first..first+2 of T. */
/* The band goals, shaded behind everything. */
static void tr_bands(const tr_data *T, double ylo, double yhi)
{
  size_t ng = T->d ? iso_design_goal_count(T->d) : 0;
  plcol0(C_BAND);
  for (size_t i = 0; i < ng; i++) {
    double lo, hi;
    if (!tr_band(T, i, &lo, &hi))
      continue;
    PLFLT x0 = log10(lo), x1 = log10(hi);
    PLFLT px[4] = {x0, x1, x1, x0}, py[4] = {ylo, ylo, yhi, yhi};
    plfill(4, px, py);
  }
}

/* The natural frequencies in the range, dashed, labelled f1 .. f6. */
static void tr_modes(const tr_data *T, double ylo, double yhi)
{
  plcol0(C_MODE);
  pllsty(2);
  plschr(0.0, 0.6);
  for (int j = 0; j < 6; j++) {
    double f = T->modes->freq_hz[j];
    if (!(isfinite(f) && f > 0.0 && f >= T->flo && f <= T->fhi))
      continue;
    PLFLT x = log10(f);
    iso__line2(x, ylo, x, yhi);
    char lab[16];
    snprintf(lab, sizeof lab, "f%d", j + 1);
    plptex(x, yhi - (j % 2 ? 0.09 : 0.04) * (yhi - ylo), 1.0, 0.0, 0.5, lab);
  }
  pllsty(1);
  plschr(0.0, 0.8);
}

/* The key: the three DOFs (marked off scale or zero where the curve is
 * not in the window) and the band goals. */
static void tr_legend(const tr_data *T, int first, const PLINT colour[3], const int shown[3],
                      const int zero[3], int any_shown)
{
  PLINT opt[4], tcol[4], lcol[4], lsty[4], bcol[4], bpat[4];
  PLFLT lw[4], bsc[4], blw[4];
  PLCHAR_VECTOR text[4];
  static const char *const dof[6] = {"x", "y", "z", "rx", "ry", "rz"};
  static const char *const dof_off[6] = {"x (off scale)",  "y (off scale)",  "z (off scale)",
                                         "rx (off scale)", "ry (off scale)", "rz (off scale)"};
  static const char *const dof_zero[6] = {"x (zero)",  "y (zero)",  "z (zero)",
                                          "rx (zero)", "ry (zero)", "rz (zero)"};
  int nl = 0;
  for (int k = 0; k < 3; k++, nl++) {
    opt[nl] = PL_LEGEND_LINE;
    tcol[nl] = C_BLACK;
    lcol[nl] = colour[k];
    lsty[nl] = 1;
    lw[nl] = 1.6;
    bcol[nl] = C_WHITE;
    bpat[nl] = 0;
    bsc[nl] = 0.5;
    blw[nl] = 1.0;
    text[nl] = shown[k] || !any_shown ? dof[first + k]
               : zero[k]                ? dof_zero[first + k]
                                        : dof_off[first + k];
  }
  if (T->n_bands) {
    opt[nl] = PL_LEGEND_COLOR_BOX;
    tcol[nl] = C_BLACK;
    lcol[nl] = C_BLACK;
    lsty[nl] = 1;
    lw[nl] = 1.0;
    bcol[nl] = C_BAND;
    bpat[nl] = 0;
    bsc[nl] = 0.6;
    blw[nl] = 1.0;
    text[nl] = "band goal";
    nl++;
  }
  PLFLT lgw, lgh;
  pllegend(&lgw, &lgh, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
           PL_POSITION_VIEWPORT | PL_POSITION_OUTSIDE | PL_POSITION_RIGHT, 0.015, 0.0, 0.04,
           C_WHITE, C_BLACK, 1, 0, 0, nl, opt, 0.8, 0.7, 1.8, 0.0, tcol, text, bcol, bpat, bsc,
           blw, lcol, lsty, lw, NULL, NULL, NULL, NULL);
}

/* One panel: DOFs first .. first + 2 between viewport heights vy0, vy1. */
static void tr_panel(const tr_data *T, int first, PLFLT vy0, PLFLT vy1, const char *ylabel,
                     const char *title)
{
  static const PLINT colour[3] = {C_RED, C_GREEN, C_BLUE};
  double ylo, yhi;
  iso__log_range(T->lt[first], 3 * TR_POINTS, 7.0, &ylo, &yhi);
  plvpor(0.11, 0.79, vy0, vy1);
  plwind(T->wlo, T->whi, ylo, yhi);
  tr_bands(T, ylo, yhi);
  int decades = floor(T->whi + 1e-9) - ceil(T->wlo - 1e-9) >= 1.0; /* two or more */
  iso__axes(decades ? "bclnst" : "bclst", "bclnstv");
  if (!decades)
    iso__freq_labels(T->wlo, T->whi);
  iso__mtext("l", 4.0, 0.5, 0.5, ylabel);
  iso__mtext("t", 0.8, 0.5, 0.5, title);
  tr_modes(T, ylo, yhi);

  int shown[3], zero[3], any_shown = 0; /* does the curve reach the range? */
  for (int k = 0; k < 3; k++) {
    PLFLT x[TR_POINTS], y[TR_POINTS];
    memcpy(x, T->lf, sizeof x);
    shown[k] = 0;
    zero[k] = 1;
    for (int i = 0; i < TR_POINTS; i++) {
      y[i] = T->lt[first + k][i];
      shown[k] |= isfinite(y[i]) && y[i] >= ylo;
      zero[k] &= y[i] == -INFINITY;
    }
    any_shown |= shown[k];
    plcol0(colour[k]);
    plwidth(1.6);
    iso__line_log(TR_POINTS, x, y, NAN);
  }
  plwidth(1.0);
  if (!any_shown) {
    plcol0(C_BLACK);
    plptex(0.5 * (T->wlo + T->whi), 0.5 * (ylo + yhi), 1.0, 0.0, 0.5,
           "|T| is zero (below 1e-12) everywhere");
  }
  tr_legend(T, first, colour, shown, zero, any_shown);
}

static iso_status transmissibility_draw(const char *path, const iso_modes *modes,
                                        const double zeta[6], const double H[6][6], int input,
                                        double fmin, double fmax, const iso_design *d)
{
  if (!path || !*path || !modes || !zeta || input < 0 || input > 2 || !isfinite(fmin) ||
      !isfinite(fmax) || !(fmin > 0.0) || !(fmax > fmin))
    return ISO_EINVAL;
  tr_data *T = calloc(1, sizeof *T);
  if (!T)
    return ISO_ENOMEM;
  T->modes = modes;
  T->d = d;
  T->flo = fmin;
  T->fhi = fmax;
  double l0 = log10(fmin), l1 = log10(fmax);
  for (int i = 0; i < TR_POINTS; i++) {
    double lf = l0 + (l1 - l0) * (double)i / (double)(TR_POINTS - 1);
    double f = i == TR_POINTS - 1 ? fmax : i == 0 ? fmin : pow(10.0, lf);
    T->lf[i] = lf;
    double re[6], im[6];
    int ok = iso_transmissibility_loss(modes, zeta, H, input, f, re, im) == ISO_OK;
    for (int k = 0; k < 6; k++)
      T->lt[k][i] = ok ? iso__log_value(hypot(re[k], im[k]), TR_FLOOR) : NAN;
  }
  T->wlo = l0;
  T->whi = l1;
  size_t ng = d ? iso_design_goal_count(d) : 0;
  for (size_t i = 0; i < ng; i++) {
    double lo, hi;
    T->n_bands += tr_band(T, i, &lo, &hi);
  }

  iso_picture pic;
  iso_status st = iso__pic_begin(&pic, 900, 860);
  if (st == ISO_OK) {
    static const char *const axis[3] = {"x", "y", "z"};
    char title[64];
    plvpor(0.0, 1.0, 0.0, 1.0);
    plwind(0.0, 1.0, 0.0, 1.0);
    plcol0(C_BLACK);
    plschr(0.0, 1.1);
    snprintf(title, sizeof title, "Transmissibility, base input along %s", axis[input]);
    plptex(0.5, 0.965, 1.0, 0.0, 0.5, title);
    plschr(0.0, 0.8);
    tr_panel(T, 0, 0.53, 0.90, "|T| (G/G)", "CG translations");
    tr_panel(T, 3, 0.09, 0.46, "|T| (rad/s#u2#d per length/s#u2#d)", "CG rotations");
    plcol0(C_BLACK);
    iso__mtext("b", 3.0, 0.5, 0.5, "frequency (Hz)");
    st = iso__pic_end(&pic, path);
  }
  free(T);
  return st;
}

typedef struct transmissibility_args {
  const iso_modes *modes;
  const double *zeta;
  const double (*H)[6];
  int input;
  double fmin, fmax;
  const iso_design *d;
} transmissibility_args;

static iso_status transmissibility_thunk(const char *path, const void *args)
{
  const transmissibility_args *a = args;
  return transmissibility_draw(path, a->modes, a->zeta, a->H, a->input, a->fmin, a->fmax, a->d);
}

/* Both draw in a child process (plot_child.c), like every picture. */
iso_status iso_plot_transmissibility_loss(const char *path, const iso_modes *modes,
                                          const double zeta[6], const double H[6][6], int input,
                                          double fmin, double fmax, const iso_design *d)
{
  transmissibility_args a = {modes, zeta, H, input, fmin, fmax, d};
  return iso__pic_isolated(path, transmissibility_thunk, &a);
}

iso_status iso_plot_transmissibility(const char *path, const iso_modes *modes,
                                     const double zeta[6], int input, double fmin, double fmax,
                                     const iso_design *d)
{
  return iso_plot_transmissibility_loss(path, modes, zeta, NULL, input, fmin, fmax, d);
}
