/*
 * force_curve_int.h - the total force into the structure over frequency
 * for a sine or psd environment (force_curve.c; not API), for pictures
 * beside the accelerations.
 */
#ifndef ISOLAYOUT_FORCE_CURVE_INT_H
#define ISOLAYOUT_FORCE_CURVE_INT_H

#include <stddef.h>

#include "isolayout/environment.h"
#include "isolayout/modal.h"

/* The largest magnitude over one period of the harmonic vector
 * Re((re + i im) e^(i w t)): with a = |re|^2 + |im|^2,
 * b = |re|^2 - |im|^2 and c = re . im,
 *   max_t |F(t)| = sqrt(a / 2 + sqrt(b^2 / 4 + c^2))
 * (the major semi-axis of the ellipse F traces), at most
 * sqrt(|F_x|^2 + |F_y|^2 + |F_z|^2) and equal to it when the components
 * are in phase. */
double iso__harmonic_peak(const double re[3], const double im[3]);

/* The total force T (force, model frame) into the structure at the n
 * frequencies f_hz (> 0) for environment env (sine or psd) of the solved
 * layout (md, zeta), with s[i] the input's scale there (an iso_env_result's
 * curve_input: G or G^2/Hz for a base input, the load's scale or its PSD
 * for a load).  T is iso_base_frf()'s per unit base acceleration times
 * iso_model_g() (per G), or iso_load_frf()'s for the environment's load.
 * OUT, each [n]:
 *   sine  F[c][i] = s |T_c| (c = x, y, z: amplitude),
 *         F[3][i] = s iso__harmonic_peak(T) (the largest |F(t)|);
 *   psd   F[c][i] = s |T_c|^2 (force PSD, force^2/Hz),
 *         F[3][i] = F[0][i] + F[1][i] + F[2][i] (the PSD of |F|^2: its
 *         integral is the mean square of the magnitude).
 * A frequency at which the response is singular (an undamped mode) gives
 * NAN.  ISO_OK, or ISO_EINVAL (another kind, bad arguments). */
iso_status iso__force_curves(const iso_model *m, const iso_modes *md, const double zeta[6],
                             const iso_environment *env, size_t n, const double *f_hz,
                             const double *s, double *const F[4]);

#endif
