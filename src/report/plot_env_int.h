/*
 * plot_env_int.h - what the environment pictures share (not API): the
 * picture's state and the drawing helpers (plot_env_draw.c), the panel of
 * the transmitted force (plot_env_force.c) and the static picture
 * (plot_static.c), which plot_env.c draws under its title.
 */
#ifndef ISOLAYOUT_PLOT_ENV_INT_H
#define ISOLAYOUT_PLOT_ENV_INT_H

#include <plplot.h>

#include "isolayout/environment.h"
#include "isolayout/model.h"

/* ---- the curves' picture (plot_env.c) ------------------------------------ */

/* A curve's points drawn at most: past it each bucket of consecutive
 * points keeps its lowest and highest (and a break where it has a
 * non-finite value), so the envelope stays and the file stays small. */
#define CURVE_MAX_POINTS 6000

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
  /* sine, psd: the total force into the structure at curve_x
   * (iso__force_curves(): Fx, Fy, Fz and |F|), or NULL when it could not
   * be computed (force[0] NULL) */
  double *force[4];  /* [n] */
} env_pic;

typedef struct iso__env_legend {
  int n;
  PLINT opt[4], tcol[4], lcol[4], lsty[4];
  PLFLT lw[4];
  char text[4][96];
} iso__env_legend;

/* ---- helpers (plot_env_draw.c) ------------------------------------------- */

/* The largest finite |v[i]| (0 for none; v may be NULL). */
double iso__env_max_abs(const double *v, size_t n);
/* Mean square of a PSD given by breakpoints, log-log between them (a
 * power law on each segment); NAN when the breakpoints do not make one. */
double iso__env_psd_mean_square(const iso_environment *e);
/* A value for a legend, three significant digits ("1400", not
 * "1.4e+03", below a million): "n/a" when not finite, "0" when it counts
 * as zero (|v| <= zero_amp). */
void iso__env_fmt_value(char *out, size_t cap, double v, double zero_amp);
/* Curve (E->x, y) into E->tx, E->ty, thinned to CURVE_MAX_POINTS.
 * Returns the count. */
size_t iso__env_thin(const env_pic *E, const double *y);
/* (x[i], y[i]) as lines through runs of finite points (a non-finite value
 * breaks the line; a lone point is a "+"). */
void iso__env_line_runs(const env_pic *E, const double *y);
/* A frequency axis (log10 [wlo, whi]) with labels even when it holds less
 * than two powers of ten. */
void iso__env_freq_axes(double wlo, double whi, const char *yopt);
void iso__env_legend_add(iso__env_legend *g, PLINT colour, PLINT style, PLFLT width,
                         const char *text);
/* The legend outside the viewport, to the right. */
void iso__env_legend_draw(const iso__env_legend *g);

/* ---- the transmitted force (plot_env_force.c) ---------------------------- */

/* Fills E->force (the caller's [4][E->n] cells) for a sine or psd result:
 * the modes of E->m solved afresh, the damping of E->m.  Leaves
 * E->force[0] NULL when the result is of another kind or the force
 * cannot be computed. */
void iso__env_force_prepare(env_pic *E, double *cells);
/* The force panel in viewport rows [vy0, vy1] over log10 frequencies
 * [wlo, whi]: Fx, Fy, Fz and |F| with the result's values in the legend. */
void iso__env_force_panel(env_pic *E, PLFLT vy0, PLFLT vy1, double wlo, double whi);

/* ---- the static picture (plot_static.c) ---------------------------------- */

/* Scratch of the static picture: [n] each, px and py [2 n + 4] (n the
 * isolators), allocated by the caller so nothing is allocated while
 * drawing. */
typedef struct iso__bar_work {
  double *frac, *defl, *other;
  PLFLT *px, *py;
} iso__bar_work;

/* Draws the bars of res (a static result, one row per isolator of m)
 * into the current page below its title; len_unit names the model's
 * length unit. */
void iso__plot_static(const iso_model *m, const iso_env_result *res, const char *len_unit,
                      const iso__bar_work *W);

#endif
