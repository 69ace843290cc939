/*
 * isolayout/objective.h - goals scored on the modal solution.
 *
 * f(x) = sum over soft goals of weight * penalty(x), plus the same for hard
 * goals when the algorithm cannot take constraints (auto and
 * unconstrained NLopt algorithms weigh them by ISO_HARD_WEIGHT).
 *
 * Each goal is a set of items with a signed violation g (g <= 0 when the
 * item is met) and penalty = sum max(0, g)^2:
 *   band        per selected mode: g = max(ln(min_hz/f), ln(f/max_hz))
 *   target      g = max(ln(f / (hz (1 + tol))), ln(hz (1 - tol) / f))
 *   decoupling  per selected mode: g = min_fraction - KED share of the DOF
 *               the mode is assigned to
 *   separation  per consecutive pair: g = ln(min_ratio) - ln(f_{j+1}/f_j)
 *   environment goals (grms, peak_acceleration, sway, isolator_load,
 *               static_deflection, transmissibility, mount_force,
 *               transmitted_force): g = ln(value / max),
 *               the value from environment.h's analyses (sqrt of the
 *               degenerate penalty when the response does not exist, e.g. a
 *               static load on an unrestrained layout, or is not finite;
 *               such a goal is never satisfied and its value is NaN)
 * So the objective is 0 exactly when every goal is met.  As a constraint a
 * hard goal is c(x) = max over its items of g <= 0.  Frequencies below
 * ISO_FREQ_FLOOR_HZ are taken as that floor in the logarithms, so a
 * rigid-body mode gives a large but finite penalty; a layout the solver
 * rejects scores ISO_DEGENERATE_PENALTY.
 *
 * An objective that measures an environment quantity (design.h
 * ISO_OBJ_MEASURE, e.g. {minimize: mount_force}) is scored by the same
 * code: the search's one-goal copy of the design with the measure as its
 * goal (limit +inf), whose value is the objective.
 *
 * Gradients are analytic for the modal goals; environment goals are
 * differentiated by central differences (h = 1e-6 of each variable's range).
 *
 * Modes are tied to DOFs one-to-one by the assignment that maximizes the
 * total KED share (a 6x6 assignment problem, solved exactly).
 *
 * Ownership: iso_objective_new() copies the model; the design must outlive
 * the objective.  An objective holds its own
 * workspace: one per thread.
 */
#ifndef ISOLAYOUT_OBJECTIVE_H
#define ISOLAYOUT_OBJECTIVE_H

#include <stddef.h>

#include "isolayout/design.h"
#include "isolayout/export.h"
#include "isolayout/modal.h"
#include "isolayout/model.h"

#ifdef __cplusplus
extern "C" {
#endif

#define ISO_HARD_WEIGHT 1000.0
#define ISO_FREQ_FLOOR_HZ 1e-3
#define ISO_DEGENERATE_PENALTY 1e6

typedef struct iso_goal_result {
  double value;   /* band: worst-placed frequency, Hz; target: frequency, Hz;
                     decoupling: smallest share; separation: smallest ratio */
  double margin;  /* > 0 inside: band Hz to the nearer edge (negative
                     outside); target: tolerance - relative error;
                     decoupling: share - min_fraction; separation:
                     ratio - min_ratio (smallest over the goal's items) */
  double violation; /* max item g (<= 0 when met) */
  double penalty;   /* weight * sum max(0, g)^2 (before ISO_HARD_WEIGHT) */
  int satisfied;
} iso_goal_result;

typedef struct iso_evaluation {
  iso_status status;            /* of the modal solve */
  double objective;
  iso_modes modes;              /* valid when status == ISO_OK */
  int assignment[6];            /* mode j -> DOF */
  size_t n_goals;
  iso_goal_result goal[ISO_MAX_GOALS];
  size_t n_satisfied;
} iso_evaluation;

typedef struct iso_objective iso_objective;

/* hard_as_constraints: leave hard goals out of f (the caller adds them as
 * constraints through iso_objective_constraint()). */
ISO_API iso_objective *iso_objective_new(const iso_model *base, const iso_design *d,
                                         int hard_as_constraints);
ISO_API void iso_objective_free(iso_objective *o);
ISO_API size_t iso_objective_dimension(const iso_objective *o);

/* f(x); grad (may be NULL) gets df/dx from the analytic eigen-derivatives.
 * OUT: *ev (may be NULL) the full scoring. */
ISO_API double iso_objective_eval(iso_objective *o, const double *x, double *grad,
                                  iso_evaluation *ev);
/* The scoring of the last iso_objective_eval() or _constraint() call; valid
 * until the next call.  Reading it avoids copying an iso_evaluation. */
ISO_API const iso_evaluation *iso_objective_last(const iso_objective *o);
/* The hard goal g (index into the design's goals) as c(x) <= 0. */
ISO_API double iso_objective_constraint(iso_objective *o, size_t goal, const double *x,
                                        double *grad);
/* The model at x (for reports).  OUT: m must be a clone of the base. */
ISO_API iso_status iso_objective_model_at(const iso_objective *o, const double *x,
                                          iso_model *m);

/* One-to-one mode -> DOF assignment maximizing sum ked[j][assign[j]]. */
ISO_API void iso_assign_modes(const double ked[6][6], int assign[6]);

#ifdef __cplusplus
}
#endif
#endif
