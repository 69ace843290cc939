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

/* ---- hysteretic (loss-factor) damping ------------------------------------
 * With loss factors eta_i the mounts' stiffness is K + i K_eta (K_eta =
 * sum eta_i K_i, iso_model_loss_matrix()).  In the modal coordinates of
 * the modes of K (Phi^T M Phi = I) the base-excitation equations are,
 * exactly (all six modes, no modal approximation),
 *   (Lambda - w^2 I + i w C + i H) q = -Gamma_d a,
 *   C = diag(2 zeta_j w_j) (the modal viscous damping), H = Phi^T K_eta Phi,
 * a complex 6x6 system solved by LU with partial pivoting (LAPACK zgesv).
 * The two dampings add: zeta's viscous C built from the modes plus the
 * hysteretic imaginary stiffness.  An SDOF with eta alone peaks at
 * |T| = sqrt(1 + eta^2) / eta at its natural frequency. */

/* H = Phi^T K_eta Phi: OUT H[j][k] = phi_j^T K_eta phi_k.  Returns 1 when
 * the model has a loss factor (H not all zero), 0 otherwise (H zeroed). */
ISO_API int iso_modes_loss_matrix(const iso_model *m, const iso_modes *modes,
                                  double H[6][6]);

/* T as iso_transmissibility(), with the hysteretic H of
 * iso_modes_loss_matrix() (NULL: exactly iso_transmissibility()). */
ISO_API iso_status iso_transmissibility_loss(const iso_modes *modes,
                                             const double zeta[6],
                                             const double H[6][6], int input,
                                             double f_hz, double re[6],
                                             double im[6]);

/* Modal coordinates per unit base acceleration with hysteretic H:
 * q = -(Lambda - w^2 + i w c2 + i H)^-1 g, c2[j] = 2 zeta_j w_j, g =
 * Gamma_d.  OUT: qr[6], qi[6].  Returns 0, or -1 when the system is
 * singular (a rigid-body mode at w = 0) or the result is not finite. */
ISO_API int iso_modal_loss_solve(const double lambda[6], const double c2[6],
                                 const double H[6][6], const double g[6],
                                 double w, double qr[6], double qi[6]);

/* Translation of a point at offset r from the CG given the six CG values
 * (linear, so apply it to real and imaginary parts alike).  OUT: p[3]. */
ISO_API void iso_point_motion(const double cg6[6], const double r[3],
                              double p[3]);

#ifdef __cplusplus
}
#endif
#endif
