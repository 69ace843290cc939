/*
 * plot_int.h - the machinery the pictures share (plot.c), for the files
 * that draw pictures of their own (plot_env.c).
 *
 * A picture is drawn on a stream of its own: iso__pic_begin() saves the
 * current PLplot stream, makes a new one that renders the "svg" device
 * into memory (open_memstream handed over with plsfile) and installs an
 * abort handler; the caller draws; iso__pic_end() ends the stream,
 * restores the previous one and, if nothing failed, writes the bytes to
 * a fresh temporary name and renames that onto PATH (ISO_EIO otherwise, leaving no
 * file).  Nothing is printed on stdout or stderr, and the same input gives
 * the same bytes.  PLplot keeps global state: one thread at a time.
 */
#ifndef ISOLAYOUT_PLOT_INT_H
#define ISOLAYOUT_PLOT_INT_H

#include <stddef.h>
#include <stdio.h>

#include <plplot.h>

#include "isolayout/status.h"

/* Palette (cmap0 indices), set on every stream by iso__pic_begin(). */
enum {
  C_WHITE = 0,
  C_BLACK,
  C_GRID,
  C_RED,
  C_GREEN,
  C_BLUE,
  C_BAND,       /* band goal shading, translucent */
  C_RANGE,      /* position range fill, translucent */
  C_RANGE_EDGE, /* position range outline */
  C_MODE,       /* natural frequency lines */
  C_HISTORY,    /* objective per evaluation */
  C_BAR,        /* bars within their limit */
  C_BAR_OVER,   /* bars over their limit */
  C_BAR_OTHER,  /* bars on a second scale */
  C_COUNT
};

typedef struct iso_picture {
  PLINT prev_stream; /* restored when done */
  FILE *mem;         /* PLplot's output file; PLplot closes it */
  char *buf;         /* what open_memstream collected */
  size_t len;
} iso_picture;

/* Opens a w x h point page on a fresh stream.  On ISO_OK the caller draws
 * and then calls iso__pic_end(), which tears everything down (also after
 * a failure while drawing).  ISO_EIO when there is no "svg" device or no
 * free stream, ISO_ENOMEM. */
iso_status iso__pic_begin(iso_picture *p, PLINT w, PLINT h);
/* Marks the picture being drawn as failed (it is then not written). */
void iso__pic_fail(void);
/* Ends the stream and, when everything went well, writes path. */
iso_status iso__pic_end(iso_picture *p, const char *path);

/* ---- pictures in a child process (plot_child.c) ---- */

/* The longest a picture may take to draw; then its child is killed and the
 * picture reported failed (ISO_EIO).  The largest pictures the program
 * draws (a sweep's scatter of 5,000 cases) take well under a second. */
#define ISO_PICTURE_SECONDS 60

/* Draws the picture for path (in the child); args is the caller's. */
typedef iso_status (*iso_pic_draw_fn)(const char *path, const void *args);
/* Runs draw(path, args) in a child process and writes what it drew to
 * path (a fresh temporary name renamed onto it).  ISO_OK; ISO_EIO when
 * the child failed, crashed or hung; ISO_ENOMEM; ISO_EINVAL from draw. */
iso_status iso__pic_isolated(const char *path, iso_pic_draw_fn draw, const void *args);
/* The same with another time limit (tests). */
iso_status iso__pic_isolated_for(const char *path, iso_pic_draw_fn draw, const void *args,
                                 double seconds);
/* The finished picture: to the parent through the pipe in a drawing
 * child, else straight to path. */
iso_status iso__pic_deliver(const char *path, const char *buf, size_t len);

/* Copies text for PLplot: '#' (PLplot's escape) doubled, control bytes and
 * invalid UTF-8 replaced by '?', cut (at a character boundary) to fit. */
void iso__pl_escape(char *out, size_t cap, const char *in);
/* plptex of escaped raw text; nothing for an empty string (the svg device
 * prints a complaint to stdout for those). */
void iso__text_at(PLFLT x, PLFLT y, PLFLT just, const char *raw);
/* plmtex of text already in PLplot syntax; nothing for an empty string. */
void iso__mtext(const char *side, PLFLT disp, PLFLT pos, PLFLT just, const char *text);
void iso__line2(PLFLT x0, PLFLT y0, PLFLT x1, PLFLT y1);
/* Light grid, then the box and labels in black (plbox options). */
void iso__axes(const char *xopt, const char *yopt);

/* log10 of a value for a log axis: -INFINITY for "zero" (<= floor), NAN
 * if not finite. */
double iso__log_value(double v, double floor_value);
/* Decade-aligned [lo, hi] (log10) for the finite entries of v[n] (log10
 * values) within max_decades of the largest; [-1, 1] when there is none. */
void iso__log_range(const double *v, size_t n, double max_decades, double *lo, double *hi);
/* Draws (x[i], y[i]) (log10 values) as one line through its finite points
 * (-INFINITY, "zero", drawn at zero_y when that is finite; a lone point as
 * a "+").  Reorders x and y in place. */
void iso__line_log(size_t n, PLFLT *x, PLFLT *y, double zero_y);
/* Labels for a log frequency axis [wlo, whi] (log10 Hz) holding fewer
 * than two powers of ten, where PLplot writes one label or none. */
void iso__freq_labels(double wlo, double whi);
/* A filled disc of radius r mm at (x, y), in the current colour (plpoin's
 * symbols are font glyphs on the svg device). */
void iso__disc(PLFLT x, PLFLT y, double r);
/* World units per mm in the current viewport, along x and y. */
void iso__world_per_mm(double *wx, double *wy);

/* ---- sweep pictures (plot_sweep.c) ---- */

/* Six panels, a histogram of f[j][0..n) (Hz) for each mode j; non-finite
 * entries (failed cases) are left out and counted in the panel's title. */
iso_status iso__plot_sweep_histograms(const char *path, const double *const f[6], size_t n,
                                      const char *title);

/* The six frequencies f[j][k] (Hz) against x[k], one colour per mode, at
 * most max_points cases (evenly spaced by index) drawn.  xlabel is raw
 * text. */
iso_status iso__plot_sweep_scatter(const char *path, const double *x, const double *const f[6],
                                   size_t n, const char *xlabel, size_t max_points);

/* ---- the trade-off picture (plot_pareto.c) ---- */

/* Objective 2 (v2) against objective 1 (v1) for n points: kind[i] 1 on
 * the front, 0 dominated, -1 not drawn (goals not met); label[i] the
 * number written beside each point; name1, name2 the axes (raw text). */
iso_status iso__plot_pareto(const char *path, const double *v1, const double *v2,
                            const int *kind, const size_t *label, size_t n,
                            const char *name1, const char *name2);

/* The box each isolator's position can take: per axis [lo, hi] and whether
 * a variable drives it. */
typedef struct iso_span {
  double lo[3], hi[3];
  int driven[3];
} iso_span;

/* span[i] for the n isolators at pos[i]: [pos, pos] on an axis no variable
 * of d (NULL: none) drives, the bounds' image where one does.  Returns 1
 * when some axis is driven. */
struct iso_design;
int iso__position_spans(const struct iso_design *d, size_t n, const double (*pos)[3],
                        iso_span *span);

#endif
