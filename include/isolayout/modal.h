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
 * holds a non-finite number or the solution overflows (K/M beyond the
 * doubles); ISO_ERANGE when roots fall below the solver's rounding bound
 * that the stiffness matrix does not leave free (modes spread wider than
 * double precision resolves: they are not rigid-body modes).  An ISO_OK
 * solution is finite throughout. */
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

/* ---- solves near a nominal layout ----------------------------------------
 *
 * A robust evaluation solves many samples K_s = K + dK (and optionally
 * M_s = M + dM) that differ from a nominal layout by a few percent.
 * iso_modal_solve_near() solves a sample in the nominal's modal basis Phi
 * (Phi^T M Phi = I): C = Phi'^T K_s Phi' is nearly diagonal, where Phi' =
 * Phi when M_s is M and Phi' = Phi L^-T with Phi^T M_s Phi = L L^T
 * otherwise; Jacobi rotations diagonalize C = Q D Q^T (for changes of a
 * few percent: two sweeps and a second-order finish, about a third of the
 * time of a LAPACK solve) and the sample's modes are Phi' Q.  When the
 * basis is poor for the sample it falls back to iso_modal_solve_matrices()
 * (LAPACK, the reference) and says so.  Either way *out is the complete
 * solution with the meaning iso_modal_solve_matrices() gives it (ascending
 * lambda, the same sign convention, participation, effective mass, ked,
 * dominant DOF, n_rigid, the matrices), so a caller can use either.
 * Where the compiler targets x86-64, the solve is also built for AVX2 and
 * that build is taken at run time on a CPU that has it (about 20 % faster);
 * the two builds give the same bits.
 *
 * Ownership: iso_modal_basis and iso_modal_near_info are plain caller-owned
 * structs (no allocation, nothing to free); iso_modal_basis_set() copies
 * what it needs from the nominal solution.  A basis is read-only during
 * solves, so threads may share one; each thread needs its own workspace.
 * The tuning fields of a basis are set to their documented defaults by
 * iso_modal_basis_set() and may be changed by the caller afterwards.
 */

/* Which solver produced a solution. */
typedef enum iso_modal_path {
  ISO_MODAL_PATH_BASIS = 0, /* Jacobi in the nominal modal basis */
  ISO_MODAL_PATH_LAPACK = 1 /* iso_modal_solve_matrices() */
} iso_modal_path;

/* Why iso_modal_solve_near() fell back to LAPACK. */
typedef enum iso_modal_fallback {
  ISO_MODAL_FALLBACK_NONE = 0, /* it did not: the basis path was used */
  ISO_MODAL_FALLBACK_BASIS,    /* basis unusable: the nominal has rigid-body
                                  roots or two roots closer than min_gap */
  ISO_MODAL_FALLBACK_MASS,     /* Phi^T M_s Phi is not positive definite */
  ISO_MODAL_FALLBACK_COUPLING, /* an off-diagonal of C above max_coupling
                                  times the gap of its diagonal entries */
  ISO_MODAL_FALLBACK_SWEEPS,   /* Jacobi not converged in max_sweeps */
  ISO_MODAL_FALLBACK_RIGID,    /* a root at the rigid-body rounding bound
                                  (iso_modal_solve_matrices() decides it) */
  ISO_MODAL_FALLBACK_RESIDUAL, /* residual above max_residual */
  ISO_MODAL_FALLBACK_INPUT     /* nothing solved: a NULL argument
                                  (ISO_EINVAL) or a non-finite M or K
                                  (ISO_ENONFINITE) */
} iso_modal_fallback;

/* The nominal modal basis and the limits of its use. */
typedef struct iso_modal_basis {
  double mass[6][6];  /* nominal M, consistent units */
  double shape[6][6]; /* [mode][dof], nominal phi, Phi^T M Phi = I */
  double lambda[6];   /* nominal eigenvalues, (rad/s)^2, ascending */
  int n_rigid;        /* the nominal's rigid-body roots; with any, every
                         solve falls back (FALLBACK_BASIS) */
  /* Tuning; iso_modal_basis_set() sets the defaults given here. */
  double min_gap;      /* relative gap (lambda_j+1 - lambda_j) / lambda_j+1
                          at or below which nominal roots count as repeated
                          (default sqrt(DBL_EPSILON): the shapes of such a
                          pair are determined to no better than that) */
  double max_coupling; /* largest |C_pq| / |C_pp - C_qq| accepted before the
                          sweeps (default 1: no pair turned by more than
                          about 32 degrees) */
  int max_sweeps;      /* Jacobi sweeps allowed (default 6; two are usual
                          for changes of a few percent) */
  double max_residual; /* largest accepted residual of a basis solution, as
                          iso_modal_near_info.residual measures it (default
                          64 n eps sqrt(cond M), n = 6, a rounding bound;
                          cond M estimated from the nominal) */
} iso_modal_basis;

/* What iso_modal_solve_near() did. */
typedef struct iso_modal_near_info {
  iso_modal_path path;       /* the solver whose answer *out holds */
  iso_modal_fallback reason; /* NONE on the basis path */
  int sweeps;                /* Jacobi sweeps made (0 if none ran) */
  double coupling;           /* max |C_pq| / |C_pp - C_qq| before the sweeps
                                (NAN if not reached) */
  double residual;           /* max over modes of |K phi - lambda M phi|_inf /
                                ((|K|_max + lambda |M|_max) |phi|_inf) of the
                                basis solution (NAN if not reached) */
} iso_modal_near_info;

/* Fills *b from a nominal solution of iso_modal_solve() or
 * iso_modal_solve_matrices() (its mass, shapes and eigenvalues) and sets
 * the tuning fields to their defaults.  OUT: *b.  Returns ISO_OK;
 * ISO_EINVAL for a NULL argument or eigenvalues not ascending;
 * ISO_ENONFINITE when the nominal holds a non-finite number.  A nominal
 * with rigid-body or repeated roots gives ISO_OK too: the solves with its
 * basis fall back (ISO_MODAL_FALLBACK_BASIS), judged at each solve with
 * the basis' current min_gap. */
ISO_API iso_status iso_modal_basis_set(iso_modal_basis *b, const iso_modes *nominal);

/* Solves K phi = lambda M phi for a sample near the basis' nominal layout:
 * in the basis when it is good for the sample, else with
 * iso_modal_solve_matrices(w, M, K, gravity, out).  M, K and gravity mean
 * what they mean there; M and K may be out->mass and out->stiffness.  w is
 * used only on the fallback (its cached mass factor follows M as usual).
 * Neither path allocates.  OUT: *out, and *info unless info is NULL
 * (filled on every return: info->path says which solver's answer *out
 * holds).  Returns ISO_OK, or on the fallback whatever
 * iso_modal_solve_matrices() returns (ISO_EMASS, ISO_ECONVERGE, ISO_ERANGE,
 * ISO_ENONFINITE); ISO_EINVAL for a NULL w, b, out, M or K; ISO_ENONFINITE
 * when M or K holds a non-finite number (both with reason
 * ISO_MODAL_FALLBACK_INPUT, nothing solved). */
ISO_API iso_status iso_modal_solve_near(iso_modal_work *w, const iso_modal_basis *b,
                                        const double M[6][6], const double K[6][6],
                                        double gravity, iso_modes *out,
                                        iso_modal_near_info *info);

#ifdef __cplusplus
}
#endif
/* What this header declared before frames and sanity had their own headers. */
#include "isolayout/frames.h"
#include "isolayout/sanity.h"

#endif
