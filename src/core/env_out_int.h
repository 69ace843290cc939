/*
 * env_out_int.h - the outputs of the environment analyses (environment.c):
 * what an output is (modal coefficients, a kind, a role for messages), the
 * damping and input of an analysis, and the modal factors at a frequency
 * (env_outputs.c).  See isolayout/environment.h for the output equations.
 */
#ifndef ISOLAYOUT_ENV_OUT_INT_H
#define ISOLAYOUT_ENV_OUT_INT_H

#include <stddef.h>

#include "isolayout/environment.h"

enum { OUT_ACC = 0, OUT_DISP = 1 };

/* What an output is, for messages: a CG DOF, a point's or an isolator's
 * axis. */
enum { ROLE_CG = 0, ROLE_POINT = 1, ROLE_ISOLATOR = 2, ROLE_FORCE = 3, ROLE_TOTAL = 4 };

/* One output: c_j, kind, and for acceleration u_d per input axis. */
typedef struct output {
  double P[6]; /* the output is P . (t, theta): P = (u, r x u) */
  double c[6]; /* c_j = P . phi_j */
  int rotation; /* a CG rotation: per length/s^2 of input, not per G */
  int kind;
  double ud[4]; /* u . e_d for d = x, y, z; 0 for a load input (d = 3) */
  /* A transmitted total (OUT_DISP): the coefficient of q_j is c_j + i (ci_j
   * + w cv_j) (K_eta and the modal viscous damping), and cv_j q_j' in a
   * transient.  0 for every other output. */
  double ci[6], cv[6];
  int role, comp; /* ROLE_*, and the DOF (CG) or axis 0..2 */
  size_t index;   /* the point's or the isolator's index */
} output;

/* The damping of an analysis: the modal viscous ratios, and with loss
 * factors the hysteretic H = Phi^T K_eta Phi (response.h).  grid[] are
 * the ratios the frequency grids, windows and undamped-mode checks use:
 * zeta_j plus the mode's equivalent H_jj / (2 lambda_j) (eta / 2 of an
 * SDOF); zeta itself without loss factors. */
typedef struct damp {
  double zeta[6], grid[6];
  int has_loss;
  double H[6][6];
  /* The input: a base acceleration (load 0), or with load 1 the modal
   * forces gload_j = -phi_j . W of a load W at the CG (the sign of
   * -Gamma_jd, so that q_j = phi_j . W / D_j). */
  int load;
  double gload[6];
} damp;

/* Gamma_jd H_j at w for every mode: the acceleration factor w^2 / D_j
 * (ha) and the displacement factor -1 / D_j (hd), both times Gamma_jd. */
typedef struct modal_factors {
  double ar[6], ai[6], dr[6], di[6];
  double w; /* rad/s */
} modal_factors;

/* What the factors need of the modes, computed once per solution. */
typedef struct modal_consts {
  double lam[6], c2[6], g[6]; /* w_j^2, 2 zeta_j w_j, Gamma_jd */
  const double (*H)[6];       /* hysteretic H, or NULL */
} modal_consts;

/* The input index the modal factors take: the base axis, or 3 (no u_d
 * term) for a load. */
int iso__env_input_index(const iso_environment *env);
/* The CG DOF k (acceleration). */
void iso__env_cg_output(const iso_modes *md, int k, output *o);
/* Motion (kind OUT_ACC or OUT_DISP) along unit u of the body point at
 * offset r from the CG. */
void iso__env_along(const iso_modes *md, const double u[3], const double r[3], int kind,
                    output *o);
/* Each isolator's deflection along its three local axes: o[3 i + l]. */
void iso__env_isolator_outputs(const iso_model *m, const iso_modes *md, output *o);
/* The transmitted forces: 3 per isolator (model frame), then the 6 totals
 * (force, moment about the CG); the static stiffness when use_static. */
void iso__env_transmitted_outputs(const iso_model *m, const iso_modes *md, const double zeta[6],
                                  int use_static, output *o);
/* The output list of an analysis (6 CG DOFs, 3 per point, 3 per isolator,
 * the transmitted forces); NULL when out of memory.  OUT: *count. */
output *iso__env_make_outputs(const iso_model *m, const iso_modes *md, const double zeta[6],
                              int use_static, const double (*pts)[3], size_t n_pts,
                              size_t *count);
/* The damping of an analysis (zeta may be NULL: none), then its input. */
void iso__env_damp_of(const iso_model *m, const iso_modes *md, const double zeta[6], damp *z);
void iso__env_input_of(const iso_model *m, const iso_modes *md, const iso_environment *env,
                       damp *z);
/* The factors' constants for input d (iso__env_input_index). */
void iso__env_modal_consts(const iso_modes *md, const damp *z, int d, modal_consts *mc);
/* Gamma_jd H_j at w (rad/s), with the exact complex solve under loss factors. */
void iso__env_factors_fast(const modal_consts *mc, double w, modal_factors *mf);
void iso__env_factors_at(const iso_modes *md, const damp *z, int d, double w,
                         modal_factors *mf);
/* Y of output o per unit input at the factors' frequency. */
void iso__env_output_at(const output *o, const modal_factors *mf, int d, double *re,
                        double *im);
/* Physical scale of an output per G of input (per unit of a load). */
double iso__env_output_scale(const output *o, const iso_environment *env, double g_len);

#endif
