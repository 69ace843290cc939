/*
 * isolayout/modal.h - the 6-DOF modal solution K phi = lambda M phi.
 *
 * The generalized symmetric-definite eigenproblem is solved with LAPACK
 * (dsygv through LAPACKE's _work interface).  A workspace holds LAPACK's
 * scratch, sized once by iso_modal_work_new(); iso_modal_solve() then
 * allocates nothing, so it can run inside an optimizer's objective.
 *
 * Results, all in consistent units (see model.h) unless marked otherwise:
 *   lambda[j]       eigenvalue (rad/s)^2, ascending; rigid-body roots are
 *                   reported as exactly 0
 *   freq_hz[j]      sqrt(lambda)/(2 pi)
 *   shape[j][k]     mode j, DOF k; phi^T M phi = I; the sign makes the
 *                   largest-magnitude entry positive
 *   participation   Gamma[j][k] = phi_j^T M e_k
 *   effective_mass  Gamma^2 in the input's mass units (lbm, lbm in^2 |
 *                   kg, kg m^2); summed over modes it gives
 *                   effective_mass_total[k] = M[k][k] in input units
 *   ked[j][k]       phi_jk (M phi_j)_k, the kinetic-energy share of DOF k in
 *                   mode j; each row sums to 1.  With products of inertia
 *                   the rotational entries couple through J and one of them
 *                   can be slightly negative (the row still sums to 1)
 *   dominant_dof[j] argmax_k ked[j][k]
 *   n_rigid         how many roots were rigid-body (0 Hz) modes: a DOF the
 *                   isolators leave unrestrained
 *
 * Ownership: the workspace is the caller's (iso_modal_work_free() accepts
 * NULL).  iso_modes is a plain caller-owned struct.  One workspace per
 * thread.
 */
#ifndef ISOLAYOUT_MODAL_H
#define ISOLAYOUT_MODAL_H

#include "isolayout/export.h"
#include "isolayout/model.h"
#include "isolayout/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct iso_modes {
  double mass[6][6];               /* M, consistent units */
  double stiffness[6][6];          /* K, force/length, force, force*length */
  double lambda[6];                /* (rad/s)^2, ascending, >= 0 */
  double freq_hz[6];               /* Hz */
  double shape[6][6];              /* [mode][dof], mass-normalized */
  double participation[6][6];      /* [mode][dof], Gamma */
  double effective_mass[6][6];     /* [mode][dof], input mass units */
  double effective_mass_total[6];  /* [dof], input mass units */
  double ked[6][6];                /* [mode][dof], shares, rows sum to 1 */
  int dominant_dof[6];             /* [mode] */
  int n_rigid;                     /* modes at 0 Hz */
  double gravity;                  /* mass divisor the effective masses used */
} iso_modes;

typedef struct iso_modal_work iso_modal_work;

/* NULL when out of memory. */
ISO_API iso_modal_work *iso_modal_work_new(void);
ISO_API void iso_modal_work_free(iso_modal_work *w);

/* Assemble M and K from the model and solve.  OUT: *out.
 * Returns ISO_OK; ISO_EMASS when the mass matrix is not positive definite;
 * ISO_ECONVERGE when LAPACK did not converge; ISO_ENONFINITE when the model
 * holds a non-finite number. */
ISO_API iso_status iso_modal_solve(iso_modal_work *w, const iso_model *m,
                                   iso_modes *out);

/* Solve given matrices (consistent units) instead of a model; gravity is
 * the divisor that turns consistent masses back into input units (1 for
 * SI).  Same returns as iso_modal_solve(). */
ISO_API iso_status iso_modal_solve_matrices(iso_modal_work *w,
                                            const double M[6][6],
                                            const double K[6][6],
                                            double gravity, iso_modes *out);

/* Largest |K phi - lambda M phi| over modes, relative to
 * max(|K|, lambda_max |M|): a check the caller judges, not the solver. */
ISO_API double iso_modes_residual(const iso_modes *r);

#ifdef __cplusplus
}
#endif
#endif
