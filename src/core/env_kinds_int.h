/*
 * env_kinds_int.h - the mathematics of each kind of environment
 * (env_kinds.c), called by the analyses and goal queries of environment.c:
 * PSD mean squares, a transient's input samples and output series, the
 * static deflection, a sine sweep's grid and peak.  Buffers are the
 * caller's (the workspace keeps them between evaluations) and grow as
 * needed; nothing here keeps state.
 */
#ifndef ISOLAYOUT_ENV_KINDS_INT_H
#define ISOLAYOUT_ENV_KINDS_INT_H

#include <stddef.h>

#include "env_out_int.h"

/* The PSD's quadrature nodes (kept between evaluations). */
typedef struct psd_plan {
  size_t n_nodes, cap;
  double *f, *wS; /* node frequency and weight * S(f) (G^2/Hz * Hz) */
} psd_plan;

/* A transient's base input, piecewise linear through (t[k], a[k]). */
typedef struct samples {
  size_t n, cap;
  double *t, *a; /* s, length/s^2 */
} samples;

/* ln(a / b) for a, b > 0, as a difference of logs when the ratio over- or
 * underflows. */
double iso__env_log_ratio(double a, double b);

/* Mean squares ms[n_out] of the outputs o under the PSD env (per G^2 of
 * input); the quadrature nodes go into plan.  ISO_EINVAL with a message
 * for an undamped mode inside the band or unusable frequencies;
 * ISO_ENOMEM. */
iso_status iso__env_psd_mean_squares(const iso_model *m, const iso_modes *md, const damp *z,
                                     const iso_environment *env, const output *o, size_t n_out,
                                     double *ms, psd_plan *plan);

/* The base input (length/s^2, g_len per G) of a half_sine or time_history
 * env for the modes md, appended to s; ISO_ERANGE with a message when it
 * needs more samples than a transient may take; ISO_ENOMEM. */
iso_status iso__env_transient_input(const iso_model *m, const iso_modes *md,
                                    const iso_environment *env, double g_len, samples *s);

/* The series y[n] of output o from the modal time histories q, q' ([6 n],
 * mode by mode). */
void iso__env_transient_series(const iso_modes *md, const double zeta[6], const output *o,
                               const double *q, const double *qd, size_t n, double *y);

/* The static deflection u (translations, rotations of the CG) under the
 * static env; ISO_ERANGE with a message for an unrestrained layout or a
 * stiffness that is not positive definite, ISO_ENONFINITE for a load that
 * overflows. */
iso_status iso__env_static_deflection(const iso_model *m, const iso_modes *md,
                                      const iso_environment *env, double g_len, double u[6]);

/* |Y| of output o at f_hz per unit input along d. */
double iso__env_amplitude_at(const iso_modes *md, const damp *z, int d, const output *o,
                             double f_hz);

/* A sine sweep's grid over [fa, fb] in g[cap] (200 a decade plus every
 * mode's window), sorted; returns its length. */
size_t iso__env_sine_grid(const iso_modes *md, const double zeta[6], double fa, double fb,
                          double *g, size_t cap);

/* The largest |Y| of output o (n_o 1), or the largest magnitude over a
 * period of the harmonic vector of outputs o[0..2] (n_o 3: a transmitted
 * total's force, iso__harmonic_peak()), over the grid g[n], refined by
 * golden-section search around the grid's maximum; NaN is returned, not
 * skipped. */
double iso__env_sweep_peak(const iso_modes *md, const damp *z, int d, const output *o, int n_o,
                           const double *g, size_t n);

/* The same largest value (n_o 1 or 3 as above) over the listed
 * frequencies f[n]; NaN is returned, not skipped. */
double iso__env_sine_top(const iso_modes *md, const damp *z, int d, const output *o, int n_o,
                         const double *f, size_t n);

#endif
