/*
 * plot_env.c - the picture of one environment's response (report.h),
 * drawn with the machinery of plot.c (plot_int.h: a fresh svg stream into
 * memory, the abort handler, temporary file and rename).
 *
 *   psd           log-log, three panels: the input PSD (dashed) and the
 *                 response PSDs of the CG translations (G^2/Hz), each with
 *                 its GRMS in the legend; the rotations ((rad/s^2)^2/Hz,
 *                 RMS in the legend) below; the force PSD of the total
 *                 force into the structure at the bottom (plot_env_force.c).
 *   half_sine,    linear axes, two panels: the input (dashed) and the CG
 *   time_history  absolute accelerations x, y, z (G) against time (ms when
 *                 the span is under a second), peaks in the legend; the
 *                 rotations (rad/s^2) below.  A panel's values are drawn
 *                 in units of 10^p (p a multiple of 3, said in the axis
 *                 label) when they are large or small, so the tick labels
 *                 stay short.
 *   sine          log-log, three panels: the input amplitude (dashed) and the
 *                 steady-state amplitudes against frequency (dots at the
 *                 frequencies of a list), the rotations, and the amplitude
 *                 of the total force into the structure (plot_env_force.c).
 *   static        a bar per isolator (plot_static.c).
 *
 * What counts as zero: a CG value whose amplitude is at most 1e-12 of the
 * input's (for rotations, of the input times G over the layout's size:
 * the rotation a lever of that size would turn it into), as round-off of
 * an exact zero of a decoupled DOF is far below that.  Such a curve is not
 * drawn and its legend value reads 0.  On log axes zeros, negative and
 * non-finite values are left out of the line; on linear axes non-finite
 * values break it.  Every number comes from the result: nothing is
 * recomputed but the input's GRMS (from the PSD's breakpoints) and the
 * force curves (from the layout's modes, before drawing starts; without
 * them the force panel is left out).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <plplot.h>

#include "isolayout/model.h"
#include "isolayout/report.h"
#include "plot_env_int.h"
#include "plot_int.h"

#define ZERO_REL 1e-12

/* Curves are held in doubles and handed to PLplot as they are. */
_Static_assert(sizeof(PLFLT) == sizeof(double), "PLplot built with double precision");

static const char *const dof_name[6] = {"x", "y", "z", "rx", "ry", "rz"};
static const char *const axis_name[3] = {"x", "y", "z"};
static const PLINT dof_colour[3] = {C_RED, C_GREEN, C_BLUE};


/* ---- numbers ----------------------------------------------------------------- */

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

/* Legend texts of a panel: "x: 1.23 GRMS", and what became of the curve
 * when it is not drawn (why: "zero", "off scale", "no data"; NULL). */
static void dof_text(char *out, size_t cap, const env_pic *E, int dof, const char *why)
{
  char v[32];
  iso__env_fmt_value(v, sizeof v, E->res->cg[dof], ZERO_REL * E->ref_cg[dof >= 3]);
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

/* The panel's curves as log10 values into E->y[0..nc): DOFs first..first+2
 * and, with nc 4, the input.  An amplitude at most ZERO_REL of the
 * reference is zero (PSDs are squares). */
static void log_values(env_pic *E, int first, int nc, int psd)
{
  const iso_env_result *R = E->res;
  double zero_amp = ZERO_REL * E->ref[first >= 3];
  double floor_value = psd ? zero_amp * zero_amp : zero_amp;
  for (int k = 0; k < nc; k++) {
    const double *src = k < 3 ? R->curve[first + k] : R->curve_input;
    for (size_t i = 0; i < E->n; i++)
      E->y[k][i] = isfinite(E->x[i]) ? iso__log_value(src[i], floor_value) : NAN;
  }
}

/* The panel's decades: the range of all the curves, within 8 (PSD) or 6
 * decades of the top; [-1, 1] with nothing finite. */
static void log_yrange(const env_pic *E, int nc, int psd, double *ylo, double *yhi)
{
  const size_t n = E->n;
  double top = -INFINITY;
  *ylo = -1.0;
  *yhi = 1.0;
  for (int k = 0; k < nc; k++)
    for (size_t i = 0; i < n; i++)
      if (isfinite(E->y[k][i]) && E->y[k][i] > top)
        top = E->y[k][i];
  if (isfinite(top)) {
    double lo = INFINITY, span = psd ? 8.0 : 6.0;
    for (int k = 0; k < nc; k++)
      for (size_t i = 0; i < n; i++)
        if (isfinite(E->y[k][i]) && E->y[k][i] >= top - span && E->y[k][i] < lo)
          lo = E->y[k][i];
    double two[2] = {lo, top};
    iso__log_range(two, 2, span, ylo, yhi);
  }
}

/* What each curve k holds, for its legend: shown (a value in the range),
 * zero (an exact zero), fin (a finite value). */
typedef struct curve_flags {
  int shown[4], zero[4], fin[4];
} curve_flags;

/* Draws the curves, the input first, under the responses; a sine at a
 * few frequencies as dots.  Returns whether a response is shown. */
static int log_curves(env_pic *E, int nc, double ylo, double yhi, curve_flags *cf)
{
  const size_t n = E->n;
  int dots = E->kind == ISO_ENV_SINE && (!E->env->sweep || n < 20) && n <= 200;
  int any_shown = 0;
  for (int k = nc - 1; k >= 0; k--) {
    cf->shown[k] = cf->zero[k] = cf->fin[k] = 0;
    for (size_t i = 0; i < n; i++) {
      cf->shown[k] |= isfinite(E->y[k][i]) && E->y[k][i] >= ylo;
      cf->zero[k] |= E->y[k][i] == -INFINITY;
      cf->fin[k] |= isfinite(E->y[k][i]);
    }
    if (k < 3)
      any_shown |= cf->shown[k];
    plcol0(k < 3 ? dof_colour[k] : C_BLACK);
    plwidth(k < 3 ? 1.6 : 1.2);
    pllsty(k < 3 ? 1 : 2);
    size_t finite = 0;
    for (size_t i = 0; i < n; i++)
      finite += isfinite(E->x[i]) && isfinite(E->y[k][i]);
    if (!dots || finite >= 2) /* a lone dot needs no "+" */
      iso__line_log(iso__env_thin(E, E->y[k]), E->tx, E->ty, NAN);
    pllsty(1);
    if (dots)
      for (size_t i = 0; i < n; i++)
        if (isfinite(E->x[i]) && isfinite(E->y[k][i]) && E->y[k][i] >= ylo &&
            E->y[k][i] <= yhi)
          iso__disc(E->x[i], E->y[k][i], k < 3 ? 0.9 : 0.6);
  }
  plwidth(1.0);
  plcol0(C_BLACK);
  return any_shown;
}

/* The legend: the input (its GRMS or peak) and each DOF, with why a DOF
 * is not seen when others are. */
static void log_legend(env_pic *E, int first, int with_input, int psd, const curve_flags *cf,
                       int any_shown)
{
  iso__env_legend g = {0};
  if (with_input) {
    char t[96], v[32];
    if (E->env->input == ISO_INPUT_LOAD) { /* the curve is the load's scale, not G */
      snprintf(t, sizeof t, "input: the load's scale");
    } else if (psd) {
      double ms = iso__env_psd_mean_square(E->env);
      iso__env_fmt_value(v, sizeof v, sqrt(ms), 0.0);
      snprintf(t, sizeof t, isfinite(ms) ? "input: %s GRMS" : "input", v);
    } else {
      iso__env_fmt_value(v, sizeof v, iso__env_max_abs(E->res->curve_input, E->n), 0.0);
      snprintf(t, sizeof t, "input: %s G", v);
    }
    iso__env_legend_add(&g, C_BLACK, 2, 1.2, t);
  }
  for (int k = 0; k < 3; k++) {
    char t[96];
    const char *why = cf->shown[k] || !any_shown ? NULL
                      : cf->fin[k]               ? "off scale"
                      : cf->zero[k]              ? "zero"
                                                 : "no data";
    dof_text(t, sizeof t, E, first + k, why);
    iso__env_legend_add(&g, dof_colour[k], 1, 1.6, t);
  }
  iso__env_legend_draw(&g);
}

/* One panel: DOFs first..first+2 and, for the translations, the input:
 * values, range, frame, curves, a note when no response shows, legend. */
static void log_panel(env_pic *E, int first, PLFLT vy0, PLFLT vy1, const char *ylabel,
                      const char *title, int with_input, double wlo, double whi)
{
  const int psd = E->kind == ISO_ENV_PSD;
  int nc = with_input ? 4 : 3;
  log_values(E, first, nc, psd);
  double ylo, yhi;
  log_yrange(E, nc, psd, &ylo, &yhi);
  plvpor(0.11, 0.65, vy0, vy1);
  plwind(wlo, whi, ylo, yhi);
  iso__env_freq_axes(wlo, whi, "bclnstv");
  iso__mtext("l", 4.0, 0.5, 0.5, ylabel);
  iso__mtext("t", 0.8, 0.5, 0.5, title);
  curve_flags cf;
  int any_shown = log_curves(E, nc, ylo, yhi, &cf);
  if (!any_shown) {
    int any_fin = 0, any_zero = 0;
    for (int k = 0; k < 3; k++) {
      any_fin |= cf.fin[k];
      any_zero |= cf.zero[k];
    }
    plptex(0.5 * (wlo + whi), 0.5 * (ylo + yhi), 1.0, 0.0, 0.5,
           E->n == 0  ? "no curve"
           : any_fin  ? "below the range of the input"
           : any_zero ? "zero (below 1e-12 of the input) everywhere"
                      : "no finite values");
  }
  log_legend(E, first, with_input, psd, &cf, any_shown);
}

/* ---- half_sine and time_history: linear panels ---------------------------- */

/* The panel's curves into E->y[0..nc) (DOFs first..first+2, then the
 * input), with which have finite values (fin) and which are round-off
 * only (zero: not drawn).  Returns 1 when every response is zero. */
static int linear_values(env_pic *E, int first, int nc, double zero_amp, int zero[4], int fin[4])
{
  const iso_env_result *R = E->res;
  int all_zero = 1;
  for (int k = 0; k < nc; k++) {
    const double *src = k < 3 ? R->curve[first + k] : R->curve_input;
    fin[k] = 0;
    for (size_t i = 0; i < E->n; i++) {
      E->y[k][i] = isfinite(E->x[i]) ? src[i] : NAN;
      fin[k] |= isfinite(E->y[k][i]);
    }
    /* a response of round-off only (an exact zero) is not drawn */
    zero[k] = fin[k] && !(iso__env_max_abs(E->y[k], E->n) > zero_amp);
    if (k < 3 && fin[k] && !zero[k])
      all_zero = 0;
  }
  return all_zero;
}

/* The range of what is drawn, with zero, in units of 10^p (p a multiple
 * of 3) so that the tick labels stay short: scales E->y by 10^-p, sets
 * [*ylo, *yhi] and returns p. */
static int linear_scale(env_pic *E, int nc, const int zero[4], double zero_amp, double *ylo,
                        double *yhi)
{
  const size_t n = E->n;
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
  *ylo = -1.0;
  *yhi = 1.0;
  if (big > zero_amp && isfinite(big)) {
    double pad = 0.06 * (hi - lo);
    *ylo = (lo - pad) * mult;
    *yhi = (hi + pad) * mult;
  }
  for (int k = 0; k < nc; k++)
    for (size_t i = 0; i < n && p != 0; i++)
      E->y[k][i] *= mult;
  return p;
}

/* The legend: the input's peak and each DOF, with why one is not drawn. */
static void linear_legend(env_pic *E, int first, int with_input, const int zero[4],
                          const int fin[4])
{
  const size_t n = E->n;
  iso__env_legend g = {0};
  if (with_input) {
    char t[96], v[32];
    double peak = E->kind == ISO_ENV_HALF_SINE && isfinite(E->env->peak_g)
                      ? fabs(E->env->peak_g)
                      : iso__env_max_abs(E->res->curve_input, n);
    iso__env_fmt_value(v, sizeof v, peak, 0.0);
    snprintf(t, sizeof t, "input: peak %s G", v);
    iso__env_legend_add(&g, C_BLACK, 2, 1.2, t);
  }
  for (int k = 0; k < 3; k++) {
    char t[96];
    const char *why = n == 0 ? NULL : !fin[k] ? "no data" : zero[k] ? "zero" : NULL;
    dof_text(t, sizeof t, E, first + k, why);
    iso__env_legend_add(&g, dof_colour[k], 1, 1.4, t);
  }
  iso__env_legend_draw(&g);
}

/* One panel against time: values, scale, frame, curves (the input first,
 * under the responses), a note when nothing moves, legend. */
static void linear_panel(env_pic *E, int first, PLFLT vy0, PLFLT vy1, const char *what,
                         const char *unit, const char *title, int with_input, double xlo,
                         double xhi)
{
  const size_t n = E->n;
  double zero_amp = ZERO_REL * E->ref[first >= 3];
  int nc = with_input ? 4 : 3;
  int zero[4], fin[4];
  int all_zero = linear_values(E, first, nc, zero_amp, zero, fin);
  double ylo, yhi;
  int p = linear_scale(E, nc, zero, zero_amp, &ylo, &yhi);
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
  for (int k = nc - 1; k >= 0; k--) {
    if (k < 3 && zero[k])
      continue;
    plcol0(k < 3 ? dof_colour[k] : C_BLACK);
    plwidth(k < 3 ? 1.4 : 1.2);
    pllsty(k < 3 ? 1 : 2);
    iso__env_line_runs(E, E->y[k]);
    pllsty(1);
  }
  plwidth(1.0);
  plcol0(C_BLACK);
  if (n == 0)
    plptex(0.5 * (xlo + xhi), 0.5 * (ylo + yhi), 1.0, 0.0, 0.5, "no curve");
  else if (all_zero)
    plptex(0.5 * (xlo + xhi), 0.5 * (ylo + yhi) + 0.08 * (yhi - ylo), 1.0, 0.0, 0.5,
           "zero (below 1e-12 of the input) throughout");
  linear_legend(E, first, with_input, zero, fin);
}

/* ---- curves: the two panels ------------------------------------------------ */

/* The abscissa of every sample into E->x: time (in ms when the record
 * is shorter than a second) or log10 frequency; OUT: its window
 * [*xlo, *xhi], padded when it is empty or a single value. */
static void curve_abscissa(env_pic *E, int transient, double *xlo_out, double *xhi_out)
{
  const iso_env_result *R = E->res;
  const size_t n = E->n;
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
  *xlo_out = xlo;
  *xhi_out = xhi;
}

/* What zero is judged against: the input's amplitude (for rotations,
 * times G over the layout's size); failing that, the panel's largest.
 * Sets E->ref and E->ref_cg (a PSD's CG values against its GRMS). */
static void curve_references(env_pic *E)
{
  const iso_env_result *R = E->res;
  const size_t n = E->n;
  double in = iso__env_max_abs(R->curve_input, n);
  if (E->kind == ISO_ENV_PSD)
    in = sqrt(in);
  double lever = iso_model_g(E->m) / layout_size(E->m);
  E->ref[0] = in;
  E->ref[1] = in * lever;
  for (int r = 0; r < 2; r++)
    if (!(E->ref[r] > 0.0 && isfinite(E->ref[r]))) {
      double big = 0.0;
      for (int k = 3 * r; k < 3 * r + 3; k++) {
        double v = iso__env_max_abs(R->curve[k], n);
        big = v > big ? v : big;
      }
      E->ref[r] = E->kind == ISO_ENV_PSD ? sqrt(big) : big;
    }
  E->ref_cg[0] = E->ref[0];
  E->ref_cg[1] = E->ref[1];
  double grms = E->kind == ISO_ENV_PSD ? sqrt(iso__env_psd_mean_square(E->env)) : NAN;
  if (grms > 0.0 && isfinite(grms)) {
    E->ref_cg[0] = grms;
    E->ref_cg[1] = grms * lever;
  }
}

/* The two panels: translations with the input above, rotations below. */
static void curve_picture(env_pic *E)
{
  const int transient = E->kind == ISO_ENV_HALF_SINE || E->kind == ISO_ENV_TIME_HISTORY;
  double xlo, xhi;
  curve_abscissa(E, transient, &xlo, &xhi);
  curve_references(E);

  if (E->kind == ISO_ENV_PSD || E->kind == ISO_ENV_SINE) {
    /* three panels with the transmitted force, two without */
    const int psd = E->kind == ISO_ENV_PSD, three = E->force[0] != NULL;
    const PLFLT vy[3][2] = {{three ? 0.655 : 0.53, 0.895},
                            {three ? 0.36 : 0.09, three ? 0.60 : 0.44},
                            {0.065, 0.305}};
    log_panel(E, 0, vy[0][0], vy[0][1], psd ? "PSD (G#u2#d/Hz)" : "amplitude (G)",
              "input and CG translations", 1, xlo, xhi);
    log_panel(E, 3, vy[1][0], vy[1][1],
              psd ? "PSD ((rad/s#u2#d)#u2#d/Hz)" : "amplitude (rad/s#u2#d)", "CG rotations", 0,
              xlo, xhi);
    if (three)
      iso__env_force_panel(E, vy[2][0], vy[2][1], xlo, xhi);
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
    double ms = iso__env_psd_mean_square(e);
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

/* 1 when the result can be drawn for the environment: a static result
 * with a row per isolator, or curves with every array present. */
static int plot_args_ok(const iso_model *m, const iso_environment *env, const iso_env_result *res)
{
  if (res->kind < 0 || res->kind >= ISO_ENV_KIND_COUNT || res->kind != env->kind)
    return 0;
  if (res->kind == ISO_ENV_STATIC)
    return !((res->n_iso > 0 && !res->iso) || res->n_iso != iso_model_isolator_count(m));
  if (env->input != ISO_INPUT_LOAD && (env->axis < 0 || env->axis > 2))
    return 0;
  if (res->n_curve > 0 && (!res->curve_x || !res->curve_input))
    return 0;
  for (int k = 0; k < 6; k++)
    if (res->n_curve > 0 && !res->curve[k])
      return 0;
  return 1;
}

/* All the scratch up front, so nothing is allocated while drawing: 11
 * arrays of cells (curves: x, 2 scratch, 4 curves, 4 force curves, filled
 * here; static: 3 series, px, py) handed out to E or W.  Returns the block
 * to free, or NULL. */
static double *plot_work(env_pic *E, iso__bar_work *W)
{
  const iso_env_result *res = E->res;
  size_t cells = (E->kind == ISO_ENV_STATIC ? res->n_iso : res->n_curve);
  cells = cells ? cells : 1;
  if (cells > ((size_t)-1) / (12 * sizeof(double)))
    return NULL;
  double *work = malloc((11 * cells + 8) * sizeof *work);
  if (!work)
    return NULL;
  if (E->kind == ISO_ENV_STATIC) {
    W->frac = work;
    W->defl = work + cells;
    W->other = work + 2 * cells;
    W->px = work + 3 * cells;
    W->py = work + 5 * cells + 4;
  } else {
    E->n = res->n_curve;
    E->x = work;
    E->tx = work + cells;
    E->ty = work + 2 * cells;
    for (int k = 0; k < 4; k++)
      E->y[k] = work + (size_t)(3 + k) * cells;
    iso__env_force_prepare(E, work + 7 * cells);
  }
  return work;
}

/* The picture's title: the environment's name and kind. */
static void plot_title(const iso_environment *env, iso_env_kind kind, char *title, size_t cap)
{
  char name[200];
  snprintf(name, sizeof name, "%s", env->name && *env->name ? env->name : "environment");
  if (kind == ISO_ENV_STATIC)
    snprintf(title, cap, "%s: static, load factors (%.3g, %.3g, %.3g) G", name, env->load_g[0],
             env->load_g[1], env->load_g[2]);
  else if (env->input == ISO_INPUT_LOAD)
    snprintf(title, cap, "%s: %s, load input: force (%.3g, %.3g, %.3g), moment (%.3g, %.3g, "
             "%.3g)", name, kind_text(kind), env->force[0], env->force[1], env->force[2],
             env->moment[0], env->moment[1], env->moment[2]);
  else
    snprintf(title, cap, "%s: %s, base input along %s", name, kind_text(kind),
             axis_name[env->axis]);
}

static iso_status environment_draw(const char *path, const iso_model *m,
                                   const iso_environment *env, const iso_env_result *res)
{
  if (!path || !*path || !m || !env || !res || !plot_args_ok(m, env, res))
    return ISO_EINVAL;
  iso_env_kind kind = res->kind;
  env_pic E;
  memset(&E, 0, sizeof E);
  E.m = m;
  E.env = env;
  E.res = res;
  E.kind = kind;
  E.len_unit = iso_units_length(iso_model_units(m));
  iso__bar_work W;
  memset(&W, 0, sizeof W);
  double *work = plot_work(&E, &W);
  if (!work)
    return ISO_ENOMEM;

  char title[320], sub[240];
  plot_title(env, kind, title, sizeof title);
  input_line(&E, sub, sizeof sub);
  if (env->input == ISO_INPUT_LOAD) /* the input curve is the load's scale, not G */
    snprintf(sub, sizeof sub, "%s", kind == ISO_ENV_PSD ? "the load times a random scalar "
             "of the PSD given (1/Hz)" : "the load's amplitude at each frequency");

  iso_picture pic;
  iso_status st = iso__pic_begin(&pic, 900, kind == ISO_ENV_STATIC ? 600
                                           : E.force[0]           ? 1180
                                                                  : 860);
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
  if (kind == ISO_ENV_STATIC)
    iso__plot_static(m, res, E.len_unit, &W);
  else
    curve_picture(&E);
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
