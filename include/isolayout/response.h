/*
 * isolayout/response.h - steady-state response to base excitation.
 *
 * Acceleration transmissibility (seed equations 30-35, by modal
 * superposition).  With base acceleration a along axis d and the body's
 * motion relative to the base r, M r'' + C r' + K r = -M e_d a.  Each mode
 * q_j'' + 2 zeta_j w_j q_j' + w_j^2 q_j = -Gamma_jd a, so the absolute
 * acceleration of CG DOF k per unit base acceleration is
 *   T_k(w) = e_dk + sum_j phi_jk Gamma_jd w^2 / (w_j^2 - w^2 + 2 i zeta_j w_j w).
 * Translations are G per G (dimensionless); rotations are rad/s^2 per
 * unit base acceleration in length/s^2, i.e. rad per length (rad/in |
 * rad/m).  A point at offset r from the CG accelerates as t + theta x r.
 *
 * A rigid-body mode (0 Hz) has H = -1 at every frequency: an unrestrained
 * DOF does not follow the base.
 */
#ifndef ISOLAYOUT_RESPONSE_H
#define ISOLAYOUT_RESPONSE_H

#include "isolayout/export.h"
#include "isolayout/modal.h"
#include "isolayout/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* T of the six CG DOFs at f_hz for base input along axis input (0..2).
 * zeta: modal damping ratios by ascending mode.  OUT: re[6], im[6].
 * ISO_EINVAL for a bad axis or frequency (< 0 or not finite);
 * ISO_ENONFINITE when T is not finite (an undamped mode exactly at f_hz). */
ISO_API iso_status iso_transmissibility(const iso_modes *modes,
                                        const double zeta[6], int input,
                                        double f_hz, double re[6],
                                        double im[6]);

/* Translation of a point at offset r from the CG given the six CG values
 * (linear, so apply it to real and imaginary parts alike).  OUT: p[3]. */
ISO_API void iso_point_motion(const double cg6[6], const double r[3],
                              double p[3]);

#ifdef __cplusplus
}
#endif
#endif
