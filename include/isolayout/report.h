/*
 * isolayout/report.h - files that describe a layout: the pictures (PLplot,
 * SVG device).  The problem file writer (best.yaml) is in problem.h.
 *
 * Pictures are written to a temporary name beside path and renamed into
 * place only when complete, so a failure leaves no partial file.  PLplot
 * keeps global state: call these from one thread at a time.
 */
#ifndef ISOLAYOUT_REPORT_H
#define ISOLAYOUT_REPORT_H

#include <stddef.h>
#include <stdio.h>

#include "isolayout/design.h"
#include "isolayout/environment.h"
#include "isolayout/export.h"
#include "isolayout/modal.h"
#include "isolayout/model.h"
#include "isolayout/outdir.h"
#include "isolayout/problem.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Three views (X-Y, X-Z, Y-Z) of the isolators with their names, the CG,
 * and for every isolator whose position a variable drives, the box its
 * position can take within the bounds.  d may be NULL. */
ISO_API iso_status iso_plot_layout(const char *path, const iso_model *m, const iso_design *d);

/* Objective of every evaluation and the best so far, log scale. */
ISO_API iso_status iso_plot_convergence(const char *path, const double *history,
                                        const double *best, size_t n);

/* |T| of the six CG DOFs (translations G/G, rotations rad/s^2 per
 * length/s^2) for base input along axis input (0..2), log-log between
 * fmin and fmax, with the frequency band of each band goal of d (NULL: none)
 * shaded and the natural frequencies marked. */
ISO_API iso_status iso_plot_transmissibility(const char *path, const iso_modes *modes,
                                             const double zeta[6], int input, double fmin,
                                             double fmax, const iso_design *d);
/* The same with the hysteretic H of iso_modes_loss_matrix() (NULL: the
 * picture above), |T| from iso_transmissibility_loss(). */
ISO_API iso_status iso_plot_transmissibility_loss(const char *path, const iso_modes *modes,
                                                  const double zeta[6], const double H[6][6],
                                                  int input, double fmin, double fmax,
                                                  const iso_design *d);

/* One environment's response (environment.h): psd, the response PSDs of
 * the CG DOFs over the input PSD with each curve's GRMS in the legend;
 * half_sine and time_history, the input and the CG absolute accelerations
 * against time; sine, the steady-state amplitudes against frequency;
 * static, a bar chart of the isolators' deflections against their sway
 * space.  Same file handling as the other pictures. */
ISO_API iso_status iso_plot_environment(const char *path, const iso_model *m,
                                        const iso_environment *env, const iso_env_result *res);

#ifdef __cplusplus
}
#endif
#endif
