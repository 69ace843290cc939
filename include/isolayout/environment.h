/*
 * isolayout/environment.h - the environments a layout must survive, and
 * the responses to them (problem file key `environments:`; isolator keys
 * `rated_load`, `sway_space`).  Format in docs/environments.md.
 *
 * Kinds: psd (random base acceleration, G^2/Hz, log-log between points),
 * half_sine (a base acceleration pulse), time_history (a recorded base
 * acceleration, piecewise linear between samples), sine (steady-state base
 * acceleration, a sweep or a list of frequencies), static (quasi-static load
 * factors on the body).  "G" is the file's gravity (in-lbf: the gravity
 * divisor, in/s^2) or 9.80665 m/s^2 (SI): iso_model_g().
 *
 * Every response is a linear output of the modal solution (modal.h).  For
 * base acceleration a along axis d and mode j with D_j = w_j^2 - w^2 +
 * 2 i zeta_j w_j w, the relative modal coordinate is q_j = -Gamma_jd a / D_j;
 * an output is
 *   absolute acceleration along unit u at offset r:  u_d a + sum_j c_j q_j''
 *   relative displacement along u at offset r:       sum_j c_j q_j
 * with c_j = (u, r x u) . phi_j, the output's modal coefficients.  CG DOFs
 * are u = e_k at r = 0 (rotations use the rotational components), points
 * are translations at r = point - cg, and an isolator's deflection along its
 * local axis l is u = R e_l at its offset; its force is k_l times that.
 *
 * Ownership: environments belong to the problem (iso_problem_environment());
 * iso_env_result arrays are allocated by iso_env_analyze() and released by
 * iso_env_result_free().
 */
#ifndef ISOLAYOUT_ENVIRONMENT_H
#define ISOLAYOUT_ENVIRONMENT_H

#include <stddef.h>

#include "isolayout/export.h"
#include "isolayout/modal.h"
#include "isolayout/model.h"
#include "isolayout/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum iso_env_kind {
  ISO_ENV_PSD = 0,
  ISO_ENV_HALF_SINE,
  ISO_ENV_TIME_HISTORY,
  ISO_ENV_SINE,
  ISO_ENV_STATIC,
  ISO_ENV_KIND_COUNT
} iso_env_kind;

/* What drives an environment: a base acceleration along `axis`, or a load
 * (force and moment at a point) on the body. */
typedef enum iso_env_input { ISO_INPUT_BASE = 0, ISO_INPUT_LOAD = 1 } iso_env_input;

typedef struct iso_environment {
  const char *name;
  iso_env_kind kind;
  int axis;              /* base input axis 0..2 (x, y, z); -1 for static and load input */
  size_t n;              /* psd: breakpoints; time_history: samples; sine: frequencies */
  const double *f_hz;    /* psd breakpoints (ascending), sine frequencies (ascending) */
  const double *value;   /* psd: G^2/Hz (> 0); time_history: acceleration, G */
  const double *t_s;     /* time_history: seconds, strictly ascending */
  double peak_g;         /* half_sine */
  double duration_s;     /* half_sine */
  double amplitude_g;    /* sine */
  int sweep;             /* sine: f_hz[0]..f_hz[1] log-swept (n == 2) */
  double load_g[3];      /* static: load factors along x, y, z, G (0 0 0: none) */
  iso_env_input input;   /* sine, psd: ISO_INPUT_LOAD when force/moment drive it */
  int has_load;          /* static, sine, psd: force/moment given */
  double force[3];       /* model frame, force units (sine: amplitude; psd: per unit of the PSD) */
  double moment[3];      /* model frame, force x length, likewise */
  double at[3];          /* where the force acts, model frame (default: the CG) */
  int has_at;            /* at: given (else at = the CG at analysis time) */
} iso_environment;

ISO_API const char *iso_env_kind_name(iso_env_kind k); /* "psd", "half_sine", ... */

/* The isolators' limits the analyses compare with (rated load, sway space)
 * are the model's: iso_model_set_isolator_limits() in isolayout/model.h. */

/* ---- analyses ------------------------------------------------------------ */

typedef struct iso_env_isolator {
  double deflection[3]; /* local axes: RMS (psd), peak |.| (half_sine, time_history,
                           sine), signed value (static); length */
  double force[3];      /* k_l * deflection_l; force */
  double sway_fraction; /* max_l |deflection_l| (3 x RMS for psd) / sway_space; NaN: no limit */
  double load_fraction; /* |force| (vector magnitude) / rated_load; NaN: no limit */
  /* The force the isolator passes into the structure, k (1 + i eta) x in
   * frf, sine and psd (the hysteretic part included), k x in transients
   * and k_static x in static; along its local axes and in the model frame.
   * Signed for static (the force on the structure; the body gets minus
   * it), RMS for psd, peak |.| otherwise, each component on its own. */
  double transmitted[3];
  double transmitted_model[3];
} iso_env_isolator;

typedef struct iso_env_result {
  iso_env_kind kind;
  /* CG DOFs: GRMS (psd), peak absolute acceleration (half_sine,
   * time_history), largest steady-state amplitude (sine), in G for
   * translations and rad/s^2 for rotations; static: deflection (length,
   * rad). */
  double cg[6];
  size_t n_points;
  double (*point)[3];      /* [n_points]: the same for each point's translations, G or length */
  size_t n_iso;
  iso_env_isolator *iso;   /* [n_iso] */
  /* Curves for pictures and CSV (NULL for static):
   *   psd: frequency grid, response PSD of the CG DOFs (G^2/Hz, (rad/s^2)^2/Hz)
   *   transient: time, absolute acceleration of the CG DOFs
   *   sine: frequency grid, steady-state amplitude of the CG DOFs */
  size_t n_curve;
  double *curve_x;         /* [n_curve] */
  double *curve[6];        /* [6][n_curve] */
  double *curve_input;     /* [n_curve]: the input (PSD, G; acceleration; amplitude) */
  double max_sway_fraction, max_load_fraction; /* over isolators with limits; NaN if none */
  iso_env_input input;     /* what drove it: a base acceleration or a load */
  /* The total force (x, y, z) and moment about the CG (x, y, z) into the
   * structure: (K + i K_eta + i w C) X for frf, sine and psd (C the modal
   * viscous damping), K X + C X' for transients, K_static X for static
   * (it equals the applied load there).  Model frame; RMS, peak |.| per
   * component or signed, as the isolators' transmitted forces. */
  double transmitted[6];
  double max_mount_force;  /* largest |transmitted| over isolators and local axes */
  double transmitted_force; /* static, psd: |transmitted[0..2]| (exact); sine: the exact
                               max over f and t of |F(t)|; transients: |.|, a bound */
} iso_env_result;

/* Analyzes one environment for a solved layout.  points: n_points offsets
 * in the model frame (may be NULL).  zeta: modal damping (ignored for
 * static).  OUT: *res, every number in it finite (a fraction is NaN only
 * for an isolator without that limit).  Returns ISO_OK, ISO_EINVAL (bad
 * environment, an undamped mode inside a PSD or sweep band), ISO_ERANGE
 * (static load on an unrestrained layout, more time steps than a transient
 * may take), ISO_ENONFINITE (a response that overflows double precision),
 * ISO_ENOMEM; on failure *res holds nothing and iso_model_errmsg(m) says
 * why, naming the quantity (docs/environments.md, "Numbers that are
 * reported"). */
ISO_API iso_status iso_env_analyze(const iso_model *m, const iso_modes *modes,
                                   const double zeta[6], const iso_environment *env,
                                   const double (*points)[3], size_t n_points,
                                   iso_env_result *res);
ISO_API void iso_env_result_free(iso_env_result *res);

/* ---- loads on the body --------------------------------------------------- */

/* The load (force, moment at `at`) as a generalized force at the CG:
 * W = (F, M + (at - cg) x F).  at NULL: the CG. */
ISO_API void iso_load_at_cg(const iso_model *m, const double force[3], const double moment[3],
                            const double at[3], double wrench[6]);

/* Steady-state response to a harmonic load W (iso_load_at_cg) on the body
 * at f_hz, the base held still: the CG displacement X (6: length, rad) per
 * unit load, and the total force and moment about the CG into the
 * structure, T = (K + i K_eta + i w C) X (C the modal viscous damping of
 * zeta, K_eta the loss factors'), solved exactly in the modal coordinates
 * (q = (Lambda - w^2 + i w c2 + i H)^-1 Phi^T W).  OUT: x_re, x_im, t_re,
 * t_im [6] (t may be NULL).  ISO_OK, ISO_ERANGE when the system is singular
 * (an undamped mode at f, a rigid mode at 0 Hz). */
ISO_API iso_status iso_load_frf(const iso_model *m, const iso_modes *modes, const double zeta[6],
                                const double wrench[6], double f_hz, double x_re[6],
                                double x_im[6], double t_re[6], double t_im[6]);

/* The same for a base acceleration along axis (0..2) at f_hz > 0: X is
 * the body's displacement relative to the base per unit base acceleration
 * (length/s^2; times G for "per G"), T the force and moment into the
 * structure (-M times the body's absolute acceleration). */
ISO_API iso_status iso_base_frf(const iso_model *m, const iso_modes *modes, const double zeta[6],
                                int axis, double f_hz, double x_re[6], double x_im[6],
                                double t_re[6], double t_im[6]);

/* Isolator i's force into the structure (model frame) for a complex
 * relative displacement X of the CG: (1 + i eta_i) R diag(k) R^T (t +
 * theta x r_i).  OUT: f_re[3], f_im[3]. */
ISO_API void iso_isolator_force(const iso_model *m, size_t i, const double x_re[6],
                                const double x_im[6], double f_re[3], double f_im[3]);

#ifdef __cplusplus
}
#endif
#endif
