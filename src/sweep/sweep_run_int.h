/*
 * sweep_run_int.h - internals of the threaded runner (sweep_run.c) and its
 * summary (sweep_report.c, plot_sweep.c), beyond the worker and journal of
 * sweep_int.h.
 *
 * Pictures use the machinery of plot_int.h: same file handling as every
 * picture (temporary name, rename when complete, ISO_EIO and no file when
 * it cannot be drawn).  PLplot: one thread at a time.
 */
#ifndef ISOLAYOUT_SWEEP_RUN_INT_H
#define ISOLAYOUT_SWEEP_RUN_INT_H

#include <stddef.h>

#include "isolayout/status.h"

/* v as printf("%.17g") writes it, into out[32] (no terminator); returns
 * the length, 0 for a non-finite v (an empty CSV cell, a JSON null).  The
 * rows' number format: exact, and several times faster than printf. */
size_t iso__sweep_format_double(char *out, double v);

/* Sorts v[n] ascending (no NaN) in O(n): a least-significant-digit radix
 * sort of the values' bit patterns turned into ordered unsigned keys.
 * With rows (may be NULL), rows[] is permuted along, and equal values keep
 * their order (the sort is stable).  Falls back to qsort without memory. */
void iso__sort_doubles(double *v, size_t *rows, size_t n);

/* Six panels, a histogram of f[j][0..n) (Hz) for each mode j; non-finite
 * entries (failed cases) are left out and counted in the panel's title. */
iso_status iso__plot_sweep_histograms(const char *path, const double *const f[6], size_t n,
                                      const char *title);

/* The six frequencies f[j][k] (Hz) against x[k], one colour per mode, at
 * most max_points cases (evenly spaced by index) drawn.  xlabel is raw
 * text. */
iso_status iso__plot_sweep_scatter(const char *path, const double *x, const double *const f[6],
                                   size_t n, const char *xlabel, size_t max_points);

#endif
