/*
 * plot_env.c - the picture of one environment's response (report.h),
 * drawn with the machinery of plot.c (plot_int.h: a fresh svg stream into
 * memory, the abort handler, temporary file and rename).
 *
 *   psd           log-log, two panels: the input PSD (dashed) and the
 *                 response PSDs of the CG translations (G^2/Hz), each with
 *                 its GRMS in the legend; the rotations ((rad/s^2)^2/Hz,
 *                 RMS in the legend) below.
 *   half_sine,    linear axes, two panels: the input (dashed) and the CG
 *   time_history  absolute accelerations x, y, z (G) against time (ms when
 *                 the span is under a second), peaks in the legend; the
 *                 rotations (rad/s^2) below.  A panel's values are drawn
 *                 in units of 10^p (p a multiple of 3, said in the axis
 *                 label) when they are large or small, so the tick labels
 *                 stay short.
 *   sine          log-log, two panels: the input amplitude (dashed) and the
 *                 steady-state amplitudes against frequency (dots at the
 *                 frequencies of a list).
 *   static        a bar per isolator: its largest local-axis |deflection|
 *                 over its sway space (red above 1), with the line at 1.0
 *                 labelled "sway space" where no bar or value is in the
 *                 way; isolators without a sway space show their
 *                 deflection in grey on a second (right) scale whose top
 *                 stays below the line, or on the only scale when none has
 *                 one.  Names under the bars, upright and every k-th when
 *                 they would crowd; past 300 isolators each series is one
 *                 stepped outline instead of separate bars.
 *
 * What counts as zero: a CG value whose amplitude is at most 1e-12 of the
 * input's (for rotations, of the input times G over the layout's size:
 * the rotation a lever of that size would turn it into), as round-off of
 * an exact zero of a decoupled DOF is far below that.  Such a curve is not
 * drawn and its legend value reads 0.  On log axes zeros, negative and
 * non-finite values are left out of the line; on linear axes non-finite
 * values break it.  Every number comes from the result: nothing is
 * recomputed but the input's GRMS (from the PSD's breakpoints).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <plplot.h>

#include "isolayout/model.h"
#include "isolayout/report.h"
#include "plot_int.h"

#define ZERO_REL 1e-12

/* Curves are held in doubles and handed to PLplot as they are. */
_Static_assert(sizeof(PLFLT) == sizeof(double), "PLplot built with double precision");

static const char *const dof_name[6] = {"x", "y", "z", "rx", "ry", "rz"};
static const char *const axis_name[3] = {"x", "y", "z"};
static const PLINT dof_colour[3] = {C_RED, C_GREEN, C_BLUE};

typedef struct env_pic {
  const iso_model *m;
  const iso_environment *env;
  const iso_env_result *res;
  iso_env_kind kind;
  const char *len_unit;
  size_t n;          /* points per curve */
  double ref[2];     /* amplitude zero is judged against, curves: translations, rotations */
  double ref_cg[2];  /* the same for the CG values (psd: GRMS against the input's) */
  PLFLT *x;          /* [n] abscissa as plotted: log10 f or time (s | ms) */
  PLFLT *tx, *ty;    /* [n] scratch for the line helpers, which reorder */
  double *y[4];      /* [n] ordinates as plotted: 3 DOFs and the input */
  int time_ms;
} env_pic;

/* ---- numbers ----------------------------------------------------------------- */

static double finite_max_abs(const double *v, size_t n)
{
  double a = 0.0;
  for (size_t i = 0; v && i < n; i++)
    if (isfinite(v[i]) && fabs(v[i]) > a)
      a = fabs(v[i]);
  return a;
}

/* Mean square of a PSD given by breakpoints, log-log between them (a
 * power law on each segment); NAN when the breakpoints do not make one. */
static double psd_mean_square(const iso_environment *e)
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

/* The layout's size: the largest distance of an isolator from the CG. */
static double layout_size(const iso_model *m)
{
  double cg[3], L = 0.0;
  iso_model_get_cg(m, cg);
  size_t n = iso_model_isolator_count(m);
  for (size_t i = 0; i < n; i++) {
    iso_isolator iso;
    if (iso_model_get_isolator(m, i, &iso) != ISO_OK)
      continue;
    double d = hypot(hypot(iso.position[0] - cg[0], iso.position[1] - cg[1]),
                     iso.position[2] - cg[2]);
    if (isfinite(d) && d > L)
      L = d;
  }
  return L > 0.0 ? L : 1.0;
}

/* A value for a legend, three significant digits ("1400", not
 * "1.4e+03", below a million): "n/a" when not finite, "0" when it counts
 * as zero. */
static void fmt_value(char *out, size_t cap, double v, double zero_amp)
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
#define CURVE_MAX_POINTS 6000

/* Curve (E->x, y) into E->tx, E->ty, thinned to CURVE_MAX_POINTS.
 * Returns the count. */
static size_t thin(const env_pic *E, const double *y)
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
static void line_runs(const env_pic *E, const double *y)
{
  size_t n = thin(E, y), start = 0;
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
static void freq_axes(double wlo, double whi, const char *yopt)
{
  int decades = floor(whi + 1e-9) - ceil(wlo - 1e-9) >= 1.0;
  iso__axes(decades ? "bclnst" : "bclst", yopt);
  if (!decades)
    iso__freq_labels(wlo, whi);
}

typedef struct legend {
  int n;
  PLINT opt[4], tcol[4], lcol[4], lsty[4];
  PLFLT lw[4];
  char text[4][96];
} legend;

static void legend_add(legend *g, PLINT colour, PLINT style, PLFLT width, const char *text)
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
static void legend_draw(const legend *g)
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

/* Legend texts of a panel: "x: 1.23 GRMS", and what became of the curve
 * when it is not drawn (why: "zero", "off scale", "no data"; NULL). */
static void dof_text(char *out, size_t cap, const env_pic *E, int dof, const char *why)
{
  char v[32];
  fmt_value(v, sizeof v, E->res->cg[dof], ZERO_REL * E->ref_cg[dof >= 3]);
  const char *rot = "rad/s#u2#d";
  if (strcmp(v, "n/a") == 0)
    snprintf(out, cap, "%s: n/a", dof_name[dof]);
  else if (E->kind == ISO_ENV_PSD)
    snprintf(out, cap, dof < 3 ? "%s: %s GRMS" : "%s: %s %s RMS", dof_name[dof], v, rot);
  else if (E->kind == ISO_ENV_SINE)
    snprintf(out, cap, dof < 3 ? "%s: max %s G" : "%s: max %s %s", dof_name[dof], v, rot);
  else
    snprintf(out, cap, dof < 3 ? "%s: peak %s G" : "%s: peak %s %s", dof_name[dof], v, rot);
  if (why && !(strcmp(why, "zero") == 0 && strcmp(v, "0") == 0)) { /* "x: 0 G" says it */
    size_t l = strlen(out);
    snprintf(out + l, cap - l, " (%s)", why);
  }
}

/* ---- psd and sine: log-log panels ------------------------------------------- */

/* One panel: DOFs first..first+2 and, for the translations, the input. */
static void log_panel(env_pic *E, int first, PLFLT vy0, PLFLT vy1, const char *ylabel,
                      const char *title, int with_input, double wlo, double whi)
{
  const iso_env_result *R = E->res;
  const size_t n = E->n;
  const int psd = E->kind == ISO_ENV_PSD;
  /* zero: an amplitude at most ZERO_REL of the reference; PSDs are squares */
  double zero_amp = ZERO_REL * E->ref[first >= 3];
  double floor_value = psd ? zero_amp * zero_amp : zero_amp;
  int nc = with_input ? 4 : 3;
  for (int k = 0; k < nc; k++) {
    const double *src = k < 3 ? R->curve[first + k] : R->curve_input;
    for (size_t i = 0; i < n; i++)
      E->y[k][i] = isfinite(E->x[i]) ? iso__log_value(src[i], floor_value) : NAN;
  }
  double ylo = -1.0, yhi = 1.0, top = -INFINITY;
  for (int k = 0; k < nc; k++)
    for (size_t i = 0; i < n; i++)
      if (isfinite(E->y[k][i]) && E->y[k][i] > top)
        top = E->y[k][i];
  if (isfinite(top)) { /* the range of all the curves, within max decades of the top */
    double lo = INFINITY, span = psd ? 8.0 : 6.0;
    for (int k = 0; k < nc; k++)
      for (size_t i = 0; i < n; i++)
        if (isfinite(E->y[k][i]) && E->y[k][i] >= top - span && E->y[k][i] < lo)
          lo = E->y[k][i];
    double two[2] = {lo, top};
    iso__log_range(two, 2, span, &ylo, &yhi);
  }
  plvpor(0.11, 0.65, vy0, vy1);
  plwind(wlo, whi, ylo, yhi);
  freq_axes(wlo, whi, "bclnstv");
  iso__mtext("l", 4.0, 0.5, 0.5, ylabel);
  iso__mtext("t", 0.8, 0.5, 0.5, title);

  int dots = E->kind == ISO_ENV_SINE && (!E->env->sweep || n < 20) && n <= 200;
  int shown[4], zero[4], fin[4], any_shown = 0;
  for (int k = nc - 1; k >= 0; k--) { /* the input first, under the responses */
    shown[k] = zero[k] = fin[k] = 0;
    for (size_t i = 0; i < n; i++) {
      shown[k] |= isfinite(E->y[k][i]) && E->y[k][i] >= ylo;
      zero[k] |= E->y[k][i] == -INFINITY;
      fin[k] |= isfinite(E->y[k][i]);
    }
    if (k < 3)
      any_shown |= shown[k];
    plcol0(k < 3 ? dof_colour[k] : C_BLACK);
    plwidth(k < 3 ? 1.6 : 1.2);
    pllsty(k < 3 ? 1 : 2);
    size_t finite = 0;
    for (size_t i = 0; i < n; i++)
      finite += isfinite(E->x[i]) && isfinite(E->y[k][i]);
    if (!dots || finite >= 2) /* a lone dot needs no "+" */
      iso__line_log(thin(E, E->y[k]), E->tx, E->ty, NAN);
    pllsty(1);
    if (dots)
      for (size_t i = 0; i < n; i++)
        if (isfinite(E->x[i]) && isfinite(E->y[k][i]) && E->y[k][i] >= ylo &&
            E->y[k][i] <= yhi)
          iso__disc(E->x[i], E->y[k][i], k < 3 ? 0.9 : 0.6);
  }
  plwidth(1.0);
  plcol0(C_BLACK);
  if (!any_shown) {
    int any_fin = 0, any_zero = 0;
    for (int k = 0; k < 3; k++) {
      any_fin |= fin[k];
      any_zero |= zero[k];
    }
    plptex(0.5 * (wlo + whi), 0.5 * (ylo + yhi), 1.0, 0.0, 0.5,
           n == 0     ? "no curve"
           : any_fin  ? "below the range of the input"
           : any_zero ? "zero (below 1e-12 of the input) everywhere"
                      : "no finite values");
  }

  legend g = {0};
  if (with_input) {
    char t[96], v[32];
    if (psd) {
      double ms = psd_mean_square(E->env);
      fmt_value(v, sizeof v, sqrt(ms), 0.0);
      snprintf(t, sizeof t, isfinite(ms) ? "input: %s GRMS" : "input", v);
    } else {
      fmt_value(v, sizeof v, finite_max_abs(R->curve_input, n), 0.0);
      snprintf(t, sizeof t, "input: %s G", v);
    }
    legend_add(&g, C_BLACK, 2, 1.2, t);
  }
  for (int k = 0; k < 3; k++) {
    char t[96];
    const char *why = shown[k] || !any_shown ? NULL
                      : fin[k]               ? "off scale"
                      : zero[k]              ? "zero"
                                             : "no data";
    dof_text(t, sizeof t, E, first + k, why);
    legend_add(&g, dof_colour[k], 1, 1.6, t);
  }
  legend_draw(&g);
}

/* ---- half_sine and time_history: linear panels ---------------------------- */

static void linear_panel(env_pic *E, int first, PLFLT vy0, PLFLT vy1, const char *what,
                         const char *unit, const char *title, int with_input, double xlo,
                         double xhi)
{
  const iso_env_result *R = E->res;
  const size_t n = E->n;
  double zero_amp = ZERO_REL * E->ref[first >= 3];
  int nc = with_input ? 4 : 3;
  int zero[4], fin[4], all_zero = 1;
  for (int k = 0; k < nc; k++) {
    const double *src = k < 3 ? R->curve[first + k] : R->curve_input;
    fin[k] = 0;
    for (size_t i = 0; i < n; i++) {
      E->y[k][i] = isfinite(E->x[i]) ? src[i] : NAN;
      fin[k] |= isfinite(E->y[k][i]);
    }
    /* a response of round-off only (an exact zero) is not drawn */
    zero[k] = fin[k] && !(finite_max_abs(E->y[k], n) > zero_amp);
    if (k < 3 && fin[k] && !zero[k])
      all_zero = 0;
  }
  /* the range of what is drawn, with zero, in units of 10^p (p a multiple
   * of 3) so that the tick labels stay short */
  double lo = 0.0, hi = 0.0;
  for (int k = 0; k < nc; k++) {
    if (k < 3 && zero[k])
      continue;
    for (size_t i = 0; i < n; i++)
      if (isfinite(E->y[k][i])) {
        lo = E->y[k][i] < lo ? E->y[k][i] : lo;
        hi = E->y[k][i] > hi ? E->y[k][i] : hi;
      }
  }
  double big = fabs(lo) > fabs(hi) ? fabs(lo) : fabs(hi);
  int p = 0;
  if (big > zero_amp && isfinite(big) && (big >= 1000.0 || big < 0.1))
    p = 3 * (int)floor(log10(big) / 3.0 + 1e-9);
  double mult = pow(10.0, -p);
  double ylo = -1.0, yhi = 1.0;
  if (big > zero_amp && isfinite(big)) {
    double pad = 0.06 * (hi - lo);
    ylo = (lo - pad) * mult;
    yhi = (hi + pad) * mult;
  }
  for (int k = 0; k < nc; k++)
    for (size_t i = 0; i < n && p != 0; i++)
      E->y[k][i] *= mult;
  char ylabel[96];
  if (p)
    snprintf(ylabel, sizeof ylabel, "%s (10#u%d#d %s)", what, p, unit);
  else
    snprintf(ylabel, sizeof ylabel, "%s (%s)", what, unit);

  plvpor(0.11, 0.65, vy0, vy1);
  plwind(xlo, xhi, ylo, yhi);
  iso__axes("bcnst", "bcnstv");
  iso__mtext("l", 4.0, 0.5, 0.5, ylabel);
  iso__mtext("t", 0.8, 0.5, 0.5, title);
  for (int k = nc - 1; k >= 0; k--) { /* the input first, under the responses */
    if (k < 3 && zero[k])
      continue;
    plcol0(k < 3 ? dof_colour[k] : C_BLACK);
    plwidth(k < 3 ? 1.4 : 1.2);
    pllsty(k < 3 ? 1 : 2);
    line_runs(E, E->y[k]);
    pllsty(1);
  }
  plwidth(1.0);
  plcol0(C_BLACK);
  if (n == 0)
    plptex(0.5 * (xlo + xhi), 0.5 * (ylo + yhi), 1.0, 0.0, 0.5, "no curve");
  else if (all_zero)
    plptex(0.5 * (xlo + xhi), 0.5 * (ylo + yhi) + 0.08 * (yhi - ylo), 1.0, 0.0, 0.5,
           "zero (below 1e-12 of the input) throughout");

  legend g = {0};
  if (with_input) {
    char t[96], v[32];
    double peak = E->kind == ISO_ENV_HALF_SINE && isfinite(E->env->peak_g)
                      ? fabs(E->env->peak_g)
                      : finite_max_abs(R->curve_input, n);
    fmt_value(v, sizeof v, peak, 0.0);
    snprintf(t, sizeof t, "input: peak %s G", v);
    legend_add(&g, C_BLACK, 2, 1.2, t);
  }
  for (int k = 0; k < 3; k++) {
    char t[96];
    const char *why = n == 0 ? NULL : !fin[k] ? "no data" : zero[k] ? "zero" : NULL;
    dof_text(t, sizeof t, E, first + k, why);
    legend_add(&g, dof_colour[k], 1, 1.4, t);
  }
  legend_draw(&g);
}

/* ---- curves: the two panels ------------------------------------------------ */

static void curve_picture(env_pic *E)
{
  const iso_env_result *R = E->res;
  const size_t n = E->n;
  const int transient = E->kind == ISO_ENV_HALF_SINE || E->kind == ISO_ENV_TIME_HISTORY;
  double xlo = INFINITY, xhi = -INFINITY;
  for (size_t i = 0; i < n; i++) {
    double v = R->curve_x[i];
    E->x[i] = transient ? (isfinite(v) ? v : NAN) : (isfinite(v) && v > 0.0 ? log10(v) : NAN);
    if (isfinite(E->x[i])) {
      xlo = E->x[i] < xlo ? E->x[i] : xlo;
      xhi = E->x[i] > xhi ? E->x[i] : xhi;
    }
  }
  if (transient) {
    E->time_ms = !(xhi - xlo >= 1.0);
    if (E->time_ms)
      for (size_t i = 0; i < n; i++) {
        E->x[i] *= 1000.0;
      }
    if (isfinite(xlo)) {
      xlo *= E->time_ms ? 1000.0 : 1.0;
      xhi *= E->time_ms ? 1000.0 : 1.0;
    }
  }
  if (!(xlo <= xhi)) { /* nothing finite: an empty unit range (a decade) */
    xlo = 0.0;
    xhi = 1.0;
  } else if (!(xhi > xlo)) { /* one abscissa: a span around it */
    double half = transient ? (xlo != 0.0 ? 0.5 * fabs(xlo) : 1.0) : 0.5;
    xlo -= half;
    xhi += half;
  } else if (E->kind == ISO_ENV_SINE && !E->env->sweep) { /* dots at the ends stay whole */
    double pad = 0.04 * (xhi - xlo) > 0.02 ? 0.04 * (xhi - xlo) : 0.02;
    xlo -= pad;
    xhi += pad;
  }

  /* zero is judged against the input's amplitude (for rotations, times G
   * over the layout's size); failing that, against the panel's largest */
  double in = finite_max_abs(R->curve_input, n);
  if (E->kind == ISO_ENV_PSD)
    in = sqrt(in);
  double lever = iso_model_g(E->m) / layout_size(E->m);
  E->ref[0] = in;
  E->ref[1] = in * lever;
  for (int r = 0; r < 2; r++)
    if (!(E->ref[r] > 0.0 && isfinite(E->ref[r]))) {
      double big = 0.0;
      for (int k = 3 * r; k < 3 * r + 3; k++) {
        double v = finite_max_abs(R->curve[k], n);
        big = v > big ? v : big;
      }
      E->ref[r] = E->kind == ISO_ENV_PSD ? sqrt(big) : big;
    }
  E->ref_cg[0] = E->ref[0];
  E->ref_cg[1] = E->ref[1];
  double grms = E->kind == ISO_ENV_PSD ? sqrt(psd_mean_square(E->env)) : NAN;
  if (grms > 0.0 && isfinite(grms)) {
    E->ref_cg[0] = grms;
    E->ref_cg[1] = grms * lever;
  }

  if (E->kind == ISO_ENV_PSD) {
    log_panel(E, 0, 0.53, 0.88, "PSD (G#u2#d/Hz)", "input and CG translations", 1, xlo, xhi);
    log_panel(E, 3, 0.09, 0.44, "PSD ((rad/s#u2#d)#u2#d/Hz)", "CG rotations", 0, xlo, xhi);
    plcol0(C_BLACK);
    iso__mtext("b", 3.0, 0.5, 0.5, "frequency (Hz)");
  } else if (E->kind == ISO_ENV_SINE) {
    log_panel(E, 0, 0.53, 0.88, "amplitude (G)", "input and CG translations", 1, xlo, xhi);
    log_panel(E, 3, 0.09, 0.44, "amplitude (rad/s#u2#d)", "CG rotations", 0, xlo, xhi);
    plcol0(C_BLACK);
    iso__mtext("b", 3.0, 0.5, 0.5, "frequency (Hz)");
  } else {
    linear_panel(E, 0, 0.53, 0.88, "acceleration", "G", "input and CG translations", 1, xlo,
                 xhi);
    linear_panel(E, 3, 0.09, 0.44, "angular acceleration", "rad/s#u2#d", "CG rotations", 0,
                 xlo, xhi);
    plcol0(C_BLACK);
    iso__mtext("b", 3.0, 0.5, 0.5, E->time_ms ? "time (ms)" : "time (s)");
  }
}

/* ---- static: a bar per isolator ---------------------------------------------- */

/* Bars at most this many; past it each series is one stepped outline. */
#define BAR_MAX 300
/* Isolator names across under their bars at most this many; past it
 * upright, every k-th when they would crowd. */
#define NAME_MAX_HORIZONTAL 16

/* Draws series v[n] (NAN: no bar) in world y = v * scale, the part above
 * cut (when finite) in colour over. */
static void bars(const double *v, size_t n, double scale, double cut, PLINT colour,
                 PLINT over, PLFLT *px, PLFLT *py)
{
  if (n <= BAR_MAX) {
    for (size_t i = 0; i < n; i++) {
      if (!isfinite(v[i]))
        continue;
      double y = v[i] * scale, c = isfinite(cut) && y > cut ? cut : y;
      PLFLT x0 = (PLFLT)i + 0.15, x1 = (PLFLT)i + 0.85;
      PLFLT bx[4] = {x0, x1, x1, x0}, by[4] = {0.0, 0.0, c, c};
      plcol0(colour);
      if (c > 0.0)
        plfill(4, bx, by);
      if (y > c) {
        PLFLT ox[4] = {x0, x1, x1, x0}, oy[4] = {c, c, y, y};
        plcol0(over);
        plfill(4, ox, oy);
      }
    }
    return;
  }
  /* stepped outlines: [0, min(v, cut)] and [cut, v] where v > cut */
  for (int part = 0; part < 2; part++) {
    if (part == 1 && !isfinite(cut))
      break;
    size_t k = 0;
    double base = part ? cut : 0.0;
    px[k] = 0.0;
    py[k++] = base;
    int any = 0;
    for (size_t i = 0; i < n; i++) {
      double y = isfinite(v[i]) ? v[i] * scale : base;
      if (part == 0 && isfinite(cut) && y > cut)
        y = cut;
      if (y < base)
        y = base;
      any |= y > base;
      px[k] = (PLFLT)i;
      py[k++] = y;
      px[k] = (PLFLT)(i + 1);
      py[k++] = y;
    }
    px[k] = (PLFLT)n;
    py[k++] = base;
    if (any) {
      plcol0(part ? over : colour);
      plfill((PLINT)k, px, py);
    }
  }
}

/* Isolator i's name for the axis, escaped for PLplot; longer than cut
 * characters, its head and tail around an ellipsis (the tail is what
 * tells "mount_12" from "mount_13").  Returns its length in characters. */
static size_t bar_name(const iso_model *m, size_t i, size_t cut, char *t, size_t cap)
{
  iso_isolator iso;
  char name[256], out[512];
  if (iso_model_get_isolator(m, i, &iso) == ISO_OK && iso.name && iso.name[0])
    snprintf(name, sizeof name, "%s", iso.name);
  else
    snprintf(name, sizeof name, "%zu", i + 1);
  size_t start[256], chars = 0; /* byte offset of each character (UTF-8 stays whole) */
  for (size_t b = 0; name[b]; b++)
    if (((unsigned char)name[b] & 0xC0) != 0x80)
      start[chars++] = b;
  if (cut >= 3 && chars > cut) {
    size_t head = (cut - 1) / 2, tail = cut - 1 - head;
    size_t hb = start[head], tb = start[chars - tail];
    memcpy(out, name, hb);
    memcpy(out + hb, "\xe2\x80\xa6", 3); /* an ellipsis */
    snprintf(out + hb + 3, sizeof out - hb - 3, "%s", name + tb);
    chars = cut;
  } else {
    snprintf(out, sizeof out, "%s", name);
  }
  iso__pl_escape(t, cap, out);
  return chars;
}

/* Character height (mm) at scale s. */
static double char_mm(PLFLT s)
{
  PLFLT def, ht;
  plschr(0.0, s);
  plgchr(&def, &ht);
  return ht;
}

/* A glyph's width over its height, generously (sans-serif averages less). */
#define GLYPH_WIDTH 0.75
#define NAME_SCALE_H 0.65 /* names across, under the bars */
#define NAME_SCALE_V 0.55 /* names upright, when many */
#define NAME_CUT_H 10
#define NAME_CUT_V 12

/* Deflections are drawn times 10^-p, p a multiple of 3 that puts the
 * largest in [1, 1000) so that the tick labels stay short (PLplot's own
 * "(x10^-3)" lands far from its axis); the axis says "(10^p in)". */
static double length_axis(double dmax, const char *unit, const char *what, char *label,
                          size_t cap)
{
  int p = 0;
  if (dmax > 0.0 && isfinite(dmax))
    p = 3 * (int)floor(log10(dmax) / 3.0 + 1e-9);
  p = p < -12 ? -12 : p > 12 ? 12 : p;
  if (p == 0)
    snprintf(label, cap, "%s (%s)", what, unit);
  else
    snprintf(label, cap, "%s (10#u%d#d %s)", what, p, unit);
  return pow(10.0, -p);
}

/* Scratch of the static picture: [n] each, px and py [2 n + 4]. */
typedef struct bar_work {
  double *frac, *defl, *other;
  PLFLT *px, *py;
} bar_work;

static void static_picture(const env_pic *E, const bar_work *W)
{
  const iso_env_result *R = E->res;
  const size_t n = R->n_iso;
  double *frac = W->frac, *defl = W->defl, *other = W->other;
  PLFLT *px = W->px, *py = W->py;
  int n_frac = 0, n_other = 0;
  double fmax = 0.0, dmax_other = 0.0, dmax = 0.0;
  size_t worst = n;
  for (size_t i = 0; i < n; i++) {
    double d = NAN;
    for (int l = 0; l < 3; l++) {
      double v = fabs(R->iso[i].deflection[l]);
      if (isfinite(v) && !(v <= d))
        d = v;
    }
    defl[i] = d;
    double f = R->iso[i].sway_fraction;
    frac[i] = isfinite(f) && f >= 0.0 ? f : NAN;
    if (!isnan(frac[i])) {
      n_frac++;
      if (worst == n || frac[i] > fmax) {
        fmax = frac[i];
        worst = i;
      }
    }
    if (isfinite(d) && d > dmax)
      dmax = d;
  }
  for (size_t i = 0; i < n; i++) {
    other[i] = n_frac && isnan(frac[i]) ? defl[i] : NAN;
    if (!isnan(other[i])) {
      n_other++;
      dmax_other = other[i] > dmax_other ? other[i] : dmax_other;
    }
  }

  /* the names: across when they fit under their bars, else upright and
   * every step-th; the bottom margin makes room for them */
  PLFLT s0, s1, s2, s3;
  plgspa(&s0, &s1, &s2, &s3);
  double pw = s1 - s0, ph = s3 - s2;
  PLFLT vx0 = 0.11, vx1 = n_other ? 0.86 : 0.94;
  double width_mm = (vx1 - vx0) * pw, slot_mm = width_mm / (double)(n ? n : 1);
  double ht_h = char_mm(NAME_SCALE_H), ht_v = char_mm(NAME_SCALE_V), ht_l = char_mm(0.8);
  char t[160];
  size_t widest = 0;
  for (size_t i = 0; i < n && n <= NAME_MAX_HORIZONTAL; i++) {
    size_t c = bar_name(E->m, i, NAME_CUT_H, t, sizeof t);
    widest = c > widest ? c : widest;
  }
  int vertical = n > NAME_MAX_HORIZONTAL || (double)widest * GLYPH_WIDTH * ht_h > 0.92 * slot_mm;
  size_t step = 1;
  if (vertical) {
    size_t most = (size_t)(width_mm / (1.5 * ht_v));
    most = most < 1 ? 1 : most;
    step = n > most ? (n + most - 1) / most : 1;
    widest = 0;
    for (size_t i = 0; i < n; i += step) {
      size_t c = bar_name(E->m, i, NAME_CUT_V, t, sizeof t);
      widest = c > widest ? c : widest;
    }
  }
  double names_mm = vertical ? (0.6 + GLYPH_WIDTH * (double)widest) * ht_v : 2.4 * ht_h;
  double label_disp = vertical ? names_mm / ht_l + 1.4 : 3.0;
  PLFLT vy0 = (names_mm + 2.8 * ht_l) / ph + 0.02;
  vy0 = vy0 < 0.14 ? 0.14 : vy0 > 0.5 ? 0.5 : vy0;
  plschr(0.0, 0.8);
  plvpor(vx0, vx1, vy0, 0.86);

  /* scales: fractions (left) with the others' deflections on the right,
   * their tallest at 0.75 so that none reaches the sway-space line; or
   * the deflections alone */
  double ytop, dscale = 1.0, oscale = 1.0, omult = 1.0;
  char ylabel[96], olabel[96];
  if (n_frac) {
    ytop = fmax * 1.1 > 1.15 ? fmax * 1.1 : 1.15;
    snprintf(ylabel, sizeof ylabel, "max |deflection| / sway space");
    oscale = dmax_other > 0.0 ? 0.75 / dmax_other : 1.0;
    omult = length_axis(dmax_other, E->len_unit, "max |deflection|, no sway space", olabel,
                        sizeof olabel);
  } else {
    dscale = length_axis(dmax, E->len_unit, "max |deflection|", ylabel, sizeof ylabel);
    ytop = dmax > 0.0 ? dmax * dscale * 1.1 : 1.0;
  }
  double xhi = n ? (double)n : 1.0;
  plwind(0.0, xhi, 0.0, ytop);
  plcol0(C_GRID); /* a grid across only: the bars are the x axis */
  plwidth(0.5);
  plbox("", 0.0, 0, "g", 0.0, 0);
  plcol0(C_BLACK);
  plwidth(1.0);
  plbox("bc", 0.0, 0, "bcnstv", 0.0, 0);
  if (n_other) { /* the second scale on the right */
    plwind(0.0, xhi, 0.0, ytop / oscale * omult);
    plcol0(C_BLACK);
    plbox("", 0.0, 0, "cmstv", 0.0, 0);
    iso__mtext("r", 4.6, 0.5, 0.5, olabel);
    plwind(0.0, xhi, 0.0, ytop);
  }
  iso__mtext("l", 4.0, 0.5, 0.5, ylabel);

  if (n_frac)
    bars(frac, n, 1.0, 1.0, C_BAR, C_BAR_OVER, px, py);
  else
    bars(defl, n, dscale, NAN, C_BAR, C_BAR_OVER, px, py);
  if (n_other)
    bars(other, n, oscale, NAN, C_BAR_OTHER, C_BAR_OTHER, px, py);

  int values = n <= 24 && !vertical; /* their values above the bars */
  double vh = char_mm(0.55) / ((0.86 - vy0) * ph) * ytop; /* a value's height, world */
  if (n_frac) { /* the limit, labelled where nothing drawn reaches above it */
    plcol0(C_BLACK);
    plwidth(1.2);
    pllsty(2);
    iso__line2(0.0, 1.0, xhi, 1.0);
    pllsty(1);
    plwidth(1.0);
    static const char label[] = "sway space";
    double w = ((double)(sizeof label - 1) * GLYPH_WIDTH * char_mm(0.65) + 2.0) / slot_mm;
    double margin = 0.01 * xhi, *top = px; /* px is free again: the bars are drawn */
    for (size_t i = 0; i < n; i++) {
      double y = !isnan(frac[i]) ? frac[i] : isfinite(other[i]) ? other[i] * oscale : 0.0;
      top[i] = y + (values ? 0.015 * ytop + 1.2 * vh : 0.0);
    }
    /* the rightmost place (quarter-slot steps) where the label clears
     * every bar and value; the right end when there is none */
    double at = xhi - margin - w; /* left end of the label */
    int found = 0;
    for (double x = xhi - margin - w; x >= margin - 1e-9 && !found; x -= 0.25) {
      size_t i0 = x > 0.0 ? (size_t)x : 0, i1 = (size_t)ceil(x + w);
      int clear = 1;
      for (size_t i = i0; i < i1 && i < n && clear; i++)
        clear = top[i] <= 1.0;
      if (clear) {
        at = x;
        found = 1;
      }
    }
    if (!found || w > xhi - 2.0 * margin)
      at = xhi - margin - w;
    plschr(0.0, 0.65);
    plptex(at + w, 1.0 + 0.012 * ytop, 1.0, 0.0, 1.0, label);
  }
  plschr(0.0, 0.8);
  if (values) {
    plschr(0.0, 0.55);
    plcol0(C_BLACK);
    for (size_t i = 0; i < n; i++) {
      double v, y;
      char v_text[48];
      if (!n_frac || !isnan(frac[i])) {
        v = n_frac ? frac[i] : defl[i];
        y = n_frac ? v : v * dscale;
        if (n_frac)
          snprintf(v_text, sizeof v_text, "%.2f", v);
        else
          snprintf(v_text, sizeof v_text, "%.3g %s", v, E->len_unit);
      } else {
        v = other[i];
        y = v * oscale;
        snprintf(v_text, sizeof v_text, "%.3g %s", v, E->len_unit);
      }
      if (!isfinite(v)) {
        snprintf(v_text, sizeof v_text, "n/a");
        y = 0.0;
      }
      iso__text_at((PLFLT)i + 0.5, y + 0.015 * ytop, 0.5, v_text);
    }
    plschr(0.0, 0.8);
  }
  plcol0(C_BLACK);
  if (n == 0) {
    plptex(0.5 * xhi, 0.5 * ytop, 1.0, 0.0, 0.5, "no isolators");
  } else {
    plschr(0.0, vertical ? NAME_SCALE_V : NAME_SCALE_H);
    for (size_t i = 0; i < n; i += step) {
      if (bar_name(E->m, i, vertical ? NAME_CUT_V : NAME_CUT_H, t, sizeof t) == 0 || !t[0])
        continue;
      PLFLT pos = ((PLFLT)i + 0.5) / (PLFLT)n;
      if (vertical)
        plmtex("bv", 0.6, pos, 1.0, t);
      else
        plmtex("b", 1.4, pos, 0.5, t);
    }
    plschr(0.0, 0.8);
  }
  char xl[64];
  if (step > 1)
    snprintf(xl, sizeof xl, "isolator (every %zu%s named)", step,
             step % 10 == 1 && step % 100 != 11   ? "st"
             : step % 10 == 2 && step % 100 != 12 ? "nd"
             : step % 10 == 3 && step % 100 != 13 ? "rd"
                                                  : "th");
  else
    snprintf(xl, sizeof xl, "isolator");
  iso__mtext("b", label_disp, 0.5, 0.5, xl);

  char sub[400];
  if (n_frac && worst < n) {
    char esc[160];
    bar_name(E->m, worst, 24, esc, sizeof esc);
    snprintf(sub, sizeof sub,
             "largest local-axis |deflection| per isolator; most used: %s, %.2f of its sway "
             "space",
             esc, fmax);
  } else {
    snprintf(sub, sizeof sub,
             "largest local-axis |deflection| per isolator; no isolator has a sway space");
  }
  plschr(0.0, 0.7);
  iso__mtext("t", 0.8, 0.5, 0.5, sub);
  plschr(0.0, 0.8);
}

/* ---- the picture ------------------------------------------------------------- */

static const char *kind_text(iso_env_kind k)
{
  const char *s = iso_env_kind_name(k);
  return s ? s : "?";
}

/* The line under the title: what the input is. */
static void input_line(const env_pic *E, char *out, size_t cap)
{
  const iso_environment *e = E->env;
  const iso_env_result *R = E->res;
  size_t used = 0;
  out[0] = '\0';
  switch (E->kind) {
  case ISO_ENV_PSD: {
    double ms = psd_mean_square(e);
    if (isfinite(ms))
      used = (size_t)snprintf(out, cap, "random base acceleration, %.3g GRMS, %.4g to %.4g Hz",
                              sqrt(ms), e->f_hz[0], e->f_hz[e->n - 1]);
    break;
  }
  case ISO_ENV_HALF_SINE:
    used = (size_t)snprintf(out, cap, "half-sine pulse, %.3g G peak, %.3g ms", e->peak_g,
                            1000.0 * e->duration_s);
    break;
  case ISO_ENV_TIME_HISTORY:
    if (e->n >= 1 && e->t_s)
      used = (size_t)snprintf(out, cap, "recorded base acceleration, %zu samples over %.3g s",
                              e->n, e->t_s[e->n - 1] - e->t_s[0]);
    break;
  case ISO_ENV_SINE:
    if (e->sweep && e->n >= 2 && e->f_hz)
      used = (size_t)snprintf(out, cap, "sine sweep, %.3g G, %.4g to %.4g Hz", e->amplitude_g,
                              e->f_hz[0], e->f_hz[1]);
    else
      used = (size_t)snprintf(out, cap, "sine, %.3g G at %zu frequenc%s", e->amplitude_g, e->n,
                              e->n == 1 ? "y" : "ies");
    break;
  default:
    break;
  }
  if (used >= cap)
    used = strlen(out);
  if (E->kind != ISO_ENV_STATIC && isfinite(R->max_sway_fraction))
    snprintf(out + used, cap - used, "%slargest sway fraction %.2f%s", used ? "; " : "",
             R->max_sway_fraction, E->kind == ISO_ENV_PSD ? " (3 sigma)" : "");
}

static iso_status environment_draw(const char *path, const iso_model *m,
                                   const iso_environment *env, const iso_env_result *res)
{
  if (!path || !*path || !m || !env || !res || res->kind < 0 ||
      res->kind >= ISO_ENV_KIND_COUNT || res->kind != env->kind)
    return ISO_EINVAL;
  iso_env_kind kind = res->kind;
  if (kind == ISO_ENV_STATIC) {
    if ((res->n_iso > 0 && !res->iso) || res->n_iso != iso_model_isolator_count(m))
      return ISO_EINVAL;
  } else {
    if (env->input != ISO_INPUT_LOAD && (env->axis < 0 || env->axis > 2))
      return ISO_EINVAL;
    if (res->n_curve > 0 && (!res->curve_x || !res->curve_input))
      return ISO_EINVAL;
    for (int k = 0; k < 6; k++)
      if (res->n_curve > 0 && !res->curve[k])
        return ISO_EINVAL;
  }

  env_pic E;
  memset(&E, 0, sizeof E);
  E.m = m;
  E.env = env;
  E.res = res;
  E.kind = kind;
  E.len_unit = iso_units_length(iso_model_units(m));
  /* all the scratch up front: nothing is allocated while drawing */
  bar_work W;
  memset(&W, 0, sizeof W);
  size_t cells = (kind == ISO_ENV_STATIC ? res->n_iso : res->n_curve);
  cells = cells ? cells : 1;
  /* 7 arrays of cells: x, 2 scratch, 4 curves; static: 3 series, px, py */
  if (cells > ((size_t)-1) / (8 * sizeof(double)))
    return ISO_ENOMEM;
  double *work = malloc((7 * cells + 8) * sizeof *work);
  if (!work)
    return ISO_ENOMEM;
  if (kind == ISO_ENV_STATIC) {
    W.frac = work;
    W.defl = work + cells;
    W.other = work + 2 * cells;
    W.px = work + 3 * cells;
    W.py = work + 5 * cells + 4;
  } else {
    E.n = res->n_curve;
    E.x = work;
    E.tx = work + cells;
    E.ty = work + 2 * cells;
    for (int k = 0; k < 4; k++)
      E.y[k] = work + (size_t)(3 + k) * cells;
  }

  char title[320], name[200], sub[240];
  snprintf(name, sizeof name, "%s", env->name && *env->name ? env->name : "environment");
  if (kind == ISO_ENV_STATIC)
    snprintf(title, sizeof title, "%s: static, load factors (%.3g, %.3g, %.3g) G", name,
             env->load_g[0], env->load_g[1], env->load_g[2]);
  else if (env->input == ISO_INPUT_LOAD)
    snprintf(title, sizeof title, "%s: %s, load input: force (%.3g, %.3g, %.3g), moment (%.3g, "
             "%.3g, %.3g)", name, kind_text(kind), env->force[0], env->force[1], env->force[2],
             env->moment[0], env->moment[1], env->moment[2]);
  else
    snprintf(title, sizeof title, "%s: %s, base input along %s", name, kind_text(kind),
             axis_name[env->axis]);
  input_line(&E, sub, sizeof sub);
  if (env->input == ISO_INPUT_LOAD) /* the input curve is the load's scale, not G */
    snprintf(sub, sizeof sub, "%s", kind == ISO_ENV_PSD ? "the load times a random scalar "
             "of the PSD given (1/Hz)" : "the load's amplitude at each frequency");

  iso_picture pic;
  iso_status st = iso__pic_begin(&pic, 900, kind == ISO_ENV_STATIC ? 600 : 860);
  if (st != ISO_OK) {
    free(work);
    return st;
  }
  plvpor(0.0, 1.0, 0.0, 1.0);
  plwind(0.0, 1.0, 0.0, 1.0);
  plcol0(C_BLACK);
  plschr(0.0, 1.1);
  iso__text_at(0.5, kind == ISO_ENV_STATIC ? 0.955 : 0.965, 0.5, title);
  plschr(0.0, 0.7);
  if (sub[0] && kind != ISO_ENV_STATIC)
    iso__text_at(0.5, 0.935, 0.5, sub);
  plschr(0.0, 0.8);
  if (kind == ISO_ENV_STATIC) {
    static_picture(&E, &W);
  } else {
    curve_picture(&E);
  }
  st = iso__pic_end(&pic, path);
  free(work);
  return st;
}

typedef struct environment_args {
  const iso_model *m;
  const iso_environment *env;
  const iso_env_result *res;
} environment_args;

static iso_status environment_thunk(const char *path, const void *args)
{
  const environment_args *a = args;
  return environment_draw(path, a->m, a->env, a->res);
}

iso_status iso_plot_environment(const char *path, const iso_model *m, const iso_environment *env,
                                const iso_env_result *res)
{
  environment_args a = {m, env, res};
  return iso__pic_isolated(path, environment_thunk, &a);
}
