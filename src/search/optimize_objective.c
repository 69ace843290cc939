/*
 * optimize_objective.c - auto's objective phase (docs/optimizer.md
 * "Search"): from a layout that meets every goal, search the design's
 * objective with every goal kept the margin inside.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "optimize_int.h"

/* The objective's phase of auto, from a layout that meets every goal:
 * first an LN_SBPLX run, with three quarters of what is left, from the
 * best point on the objective plus 1e4 times the shifted penalties; then
 * LN_COBYLA runs maximizing (or minimizing) the objective with every goal
 * as a constraint kept the margin inside, from the best point with
 * shrinking first steps and then from the global stage's next candidates
 * that met the goals, until ISO__MAX_STALLED runs in a row bring no
 * improvement or the budget is spent; then, when those runs improved on
 * the subplex answer, one more subplex run and COBYLA runs again
 * (MAX_SUBPLEX subplex runs in all).  COBYLA's linear models stall at the
 * kink of an objective that is a smallest value (decoupling: the smallest
 * KED share of several modes), where a subplex search still moves. */
#define MAX_SUBPLEX 2
void iso__opt_objective_phase(iso__search *s, const double *cand_u, const iso__candidate *c,
                              size_t have)
{
  size_t n = s->n;
  iso_optimize_result *r = s->res;
  double *u = malloc(n * sizeof *u);
  if (!u)
    return;
  s->mode = ISO__MODE_SCORE;
  s->constrained = 1;
  size_t stalled = ISO__MAX_STALLED, next = 0, runs = 0, subplex = 0;
  double step = 0.1, after_subplex = s->best_score;
  while (!s->stopping) {
    if (stalled >= ISO__MAX_STALLED) {
      size_t left = s->budget - r->evaluations, share = left / 4 * 3;
      /* another subplex run only when the COBYLA runs moved its answer */
      if (subplex >= MAX_SUBPLEX || share < 40 * n ||
          (subplex > 0 && !(s->best_score < after_subplex)))
        break;
      iso__opt_best_unit(s, u);
      s->constrained = 0;
      int rc = iso__opt_polish(s, NLOPT_LN_SBPLX, u, share, 0.05);
      s->constrained = 1;
      subplex++;
      after_subplex = s->best_score;
      if (rc)
        break;
      stalled = 0;
      step = 0.1;
      continue;
    }
    double before = s->best_score;
    if (runs % 2 == 0 || next >= have) {
      iso__opt_best_unit(s, u);
    } else {
      memcpy(u, cand_u + c[next].index * n, n * sizeof *u);
      next++;
    }
    size_t left = s->budget - r->evaluations;
    size_t share = left / 4 > 40 * n ? left / 4 : 40 * n;
    if (share > left)
      share = left;
    if (share < 2 * n + 2 || iso__opt_polish(s, NLOPT_NUM_ALGORITHMS, u, share, step))
      break;
    runs++;
    stalled = s->best_score < before ? 0 : stalled + 1;
    step = step > 0.005 ? step / 2 : 0.1;
  }
  s->stalled_runs = stalled;
  free(u);
}
