/*
 * isolayout/pareto.h - the trade-off between two objectives by the
 * epsilon-constraint method (docs/optimizer.md "Two objectives").
 *
 * The design lists two objectives (iso_design_objective_count() == 2).
 * One of them, the limited objective L, can be held under a limit as a
 * hard goal (any objective but margin); the other, S, is searched.  L is
 * the second unless only the first can be limited.  Two anchor searches
 * find each objective's best alone: a (S alone, L there = L_a) and b (L
 * alone, L_b).  The n - 2 points between are full searches of S with the
 * hard goal "L no worse than eps_k",
 *
 *   eps_k = L_a + (L_b - L_a) k / (n - 1),   k = 1 .. n - 2,
 *
 * so the points are spread evenly over L's range on the front.  Every
 * point is a full iso_optimize() run with the design's settings (each
 * with its own budget), every goal of the design still applies, and a
 * point that meets every goal is on the front unless another point
 * dominates it: no worse in both objectives and better in one.  Points
 * that meet every goal and are dominated, and points that do not meet
 * every goal, are kept in the result and marked; the front is the rest.
 *
 * Ownership: the result's arrays are allocated by iso_pareto() and freed
 * by iso_pareto_result_free() (which accepts a zeroed result).
 */
#ifndef ISOLAYOUT_PARETO_H
#define ISOLAYOUT_PARETO_H

#include <stddef.h>

#include "isolayout/design.h"
#include "isolayout/export.h"
#include "isolayout/model.h"
#include "isolayout/optimize.h"

#ifdef __cplusplus
extern "C" {
#endif

#define ISO_PARETO_MAX_POINTS 1000

typedef struct iso_pareto_point {
  double *x;              /* [n] the point's layout (variables) */
  double value[2];        /* objectives 1 and 2 at x (NAN: not measurable) */
  double epsilon;         /* the limit on the limited objective; NAN at anchors */
  int anchor;             /* 1: objective 1 alone, 2: objective 2 alone, 0: limited */
  int satisfied;          /* every goal of the design met at x */
  int dominated;          /* another satisfied point dominates it */
  iso_opt_outcome outcome; /* of its search (ISO_OPT_FAILED: not searched) */
  size_t evaluations;     /* of its search */
  double objective;       /* the penalties at x (iso_optimize_result.objective) */
} iso_pareto_point;

typedef struct iso_pareto_result {
  size_t n;               /* variables */
  size_t n_points;
  iso_pareto_point *point; /* [n_points], in the order of L from L_a to L_b */
  size_t limited;         /* 0 or 1: the objective held under eps */
  size_t n_front;         /* satisfied and not dominated */
  size_t n_dominated;     /* satisfied and dominated */
  size_t n_unsatisfied;
  size_t evaluations;     /* over every search */
  double wall_seconds;
  int interrupted;        /* stopped by opt->stop: the points after it are not
                             searched (outcome ISO_OPT_FAILED, values NAN, x the
                             design's start, 0 evaluations) */
} iso_pareto_result;

/* Whether objective o can be the limited one (anything but margin and
 * yield).  1 or 0. */
ISO_API int iso_pareto_can_limit(const iso_objective_spec *o);

/* Runs the n_points searches (2 .. ISO_PARETO_MAX_POINTS) with opt's
 * settings.  OUT: *res.  ISO_OK when the searches ran; ISO_EINVAL for a
 * design without two objectives, with none that can be limited, an
 * objective yield, or n_points out of range; ISO_ERANGE when the design
 * has no room for one more goal (ISO_MAX_GOALS); ISO_ENOMEM; another
 * iso_optimize() status. */
ISO_API iso_status iso_pareto(const iso_model *base, const iso_design *d, size_t n_points,
                              const iso_optimize_options *opt, iso_pareto_result *res);
ISO_API void iso_pareto_result_free(iso_pareto_result *res);

/* Marks the dominated points among n: valid[i] (NULL: all valid) says
 * which take part (an invalid point neither dominates nor is marked);
 * v[i][k] objective k of point i, maximize[k] its sense.  Point a
 * dominates b when it is no worse in both and better in one.  OUT:
 * dominated[n] (0 for invalid points).  Returns the count marked. */
ISO_API size_t iso_pareto_mark_dominated(size_t n, const double (*v)[2], const int maximize[2],
                                         const int *valid, int *dominated);

#ifdef __cplusplus
}
#endif
#endif
