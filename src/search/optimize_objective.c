/*
 * optimize_objective.c - auto's objective phase (docs/optimizer.md
 * "Search"): from a layout that meets every goal, search the design's
 * objective with every goal kept the margin inside.
 *
 * Two schedules share the budget that is left:
 *   - a decoupling objective (the smallest KED share of some modes) runs
 *     LN_COBYLA on its epigraph (below), which has no kink, and LN_SBPLX on
 *     the objective plus the shifted penalties, in turn, each from the best
 *     layout so far with a third of what is left, until two runs in a row
 *     bring no improvement, then COBYLA on the epigraph from the global
 *     stage's candidates (epigraph_phase() below);
 *   - any other objective runs an LN_SBPLX run, then LN_COBYLA runs with
 *     every goal as a constraint (iso__opt_objective_phase() below).
 * Every run is scored by the one rule of "best" (optimize_eval.c), so what
 * a run's own function sees never decides the answer.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "design_int.h"
#include "optimize_int.h"

/* ---- the epigraph of a smallest share ------------------------------------
 * A decoupling objective is the smallest KED share of the modes of its
 * DOFs, s(x) = min_k share_k(x): a kink wherever two shares cross, which
 * is where its maximum usually lies and where the linear models of
 * LN_COBYLA stall.  Its epigraph has none: with one more variable tau,
 *
 *     minimize tau  subject to  -share_k(x) - tau <= 0  for each DOF k,
 *
 * and every goal kept the margin inside as before; each constraint is as
 * smooth as its share.  tau lies in [-1, 0] (a share in [0, 1]), and the
 * search still scores every point by the one rule of "best". */
typedef struct epigraph {
  iso__search *s;
  double share[6];  /* share of the mode assigned to each DOF at x */
  double *x;        /* [n] the point share belongs to */
  int have;
} epigraph;

typedef struct epi_piece {
  epigraph *e;
  int dof;
} epi_piece;

/* 1 when the objective is a decoupling (a smallest share) to maximize, in
 * the model frame: the pieces below are the model-frame shares of the
 * evaluation's assignment.  A decoupling in another frame (its shares and
 * assignment made in that frame by the objective layer) keeps the plain
 * schedule. */
static int has_epigraph(const iso__search *s)
{
  return s->spec && s->spec->kind == ISO_OBJ_MEASURE &&
         s->spec->measure.kind == ISO_GOAL_DECOUPLING && s->spec->maximize &&
         s->spec->measure.frame.kind == ISO_FRAME_MODEL;
}

static double epi_objective(unsigned n1, const double *z, double *grad, void *data)
{
  epigraph *e = data;
  iso__search *s = e->s;
  (void)grad;
  iso__opt_evaluate(s, z, NULL); /* counted, and scored for "best" */
  const iso_evaluation *ev = iso_objective_last(s->obj);
  for (int k = 0; k < 6; k++)
    e->share[k] = -1; /* no solution: every piece violated */
  if (ev->status == ISO_OK)
    for (int j = 0; j < 6; j++)
      e->share[ev->assignment[j]] = ev->modes.ked[j][ev->assignment[j]];
  memcpy(e->x, z, s->n * sizeof *z);
  e->have = 1;
  return z[n1 - 1];
}

static double epi_constraint(unsigned n1, const double *z, double *grad, void *data)
{
  const epi_piece *p = data;
  epigraph *e = p->e;
  (void)grad;
  if (!e->have || memcmp(e->x, z, e->s->n * sizeof *z) != 0)
    epi_objective(n1, z, NULL, e);
  return -e->share[p->dof] - z[n1 - 1];
}

/* One LN_COBYLA run on the epigraph from u (unit cube), at most maxeval
 * evaluations, first steps step.  Returns 0, -1 when out of memory. */
static int epigraph_polish(iso__search *s, const double *u, size_t maxeval, double step)
{
  size_t n = s->n, n1 = n + 1, ng = s->d->n_goal + (s->min_yield > 0);
  nlopt_opt o = nlopt_create(NLOPT_LN_COBYLA, (unsigned)n1);
  double *z = malloc(4 * n1 * sizeof *z);
  iso__hard_ctx *hc = calloc(ng ? ng : 1, sizeof *hc);
  epigraph e = {s, {0}, malloc(n1 * sizeof *e.x), 0};
  epi_piece piece[6];
  int rc = -1;
  if (!o || !z || !hc || !e.x)
    goto done;
  double *lb = z + n1, *ub = lb + n1, *dx = ub + n1;
  memcpy(z, u, n * sizeof *z);
  z[n] = isfinite(s->best_score) ? s->best_score : 0;
  for (size_t i = 0; i < n1; i++) {
    lb[i] = i < n ? 0 : -1;
    ub[i] = i < n ? 1 : 0;
    dx[i] = i < n ? step : step / 10;
  }
  for (size_t g = 0; g < ng; g++) { /* every goal, and the yield as goal n_goal */
    hc[g] = (iso__hard_ctx){s, g};
    nlopt_add_inequality_constraint(o, iso__opt_nlopt_constraint, &hc[g], 0.0);
  }
  for (int k = 0; k < 6; k++) {
    piece[k] = (epi_piece){&e, k};
    if ((s->spec->measure.dofs >> k) & 1u)
      nlopt_add_inequality_constraint(o, epi_constraint, &piece[k], 0.0);
  }
  nlopt_set_lower_bounds(o, lb);
  nlopt_set_upper_bounds(o, ub);
  nlopt_set_initial_step(o, dx);
  nlopt_set_min_objective(o, epi_objective, &e);
  nlopt_set_maxeval(o, iso__opt_clamp_int(maxeval));
  nlopt_set_xtol_rel(o, 1e-10);
  nlopt_set_ftol_abs(o, 1e-14);
  double f;
  s->running = o;
  s->res->nlopt_code = nlopt_optimize(o, z, &f);
  s->running = NULL;
  s->res->local_runs++;
  rc = 0;
done:
  free(e.x);
  free(hc);
  free(z);
  nlopt_destroy(o);
  return rc;
}

/* The schedule of a decoupling objective: LN_COBYLA on the epigraph and
 * LN_SBPLX on the objective plus 1e4 times the shifted penalties, in turn
 * (COBYLA first), each from the best layout with a third of what is left
 * (at least 40 evaluations per variable).  When EPI_IDLE runs in a row
 * bring no improvement, COBYLA runs on the epigraph from the global stage's
 * candidates (cand_u, c: have of them, best first) in turn, until one
 * improves (then the turns from the best layout again) or EPI_IDLE of them
 * in a row do not; the budget ends it too.  COBYLA's first steps halve from
 * one of its runs to the next (0.1 down to 0.005 of the box, then 0.1
 * again); subplex's are 0.05 of the box.  Each restart renews a method's
 * first steps, which both need on a problem whose answer sits on the
 * crossing of two shares. */
#define EPI_IDLE 2
static void epigraph_phase(iso__search *s, double *u, const double *cand_u,
                           const iso__candidate *c, size_t have)
{
  size_t n = s->n, next = 0, turn = 0, idle = 0, idle_cand = 0;
  iso_optimize_result *r = s->res;
  double step = 0.1;
  while (!s->stopping) {
    size_t left = s->budget - r->evaluations, share = left / 3;
    if (share < 40 * n)
      share = 40 * n < left ? 40 * n : left;
    int from_cand = idle >= EPI_IDLE;
    if (share < 2 * n + 2 || (from_cand && (next >= have || idle_cand >= EPI_IDLE)))
      break;
    double before = s->best_score;
    int rc;
    if (from_cand) {
      memcpy(u, cand_u + c[next++].index * n, n * sizeof *u);
      rc = epigraph_polish(s, u, share, 0.1);
    } else if (turn++ % 2 == 0) {
      iso__opt_best_unit(s, u);
      rc = epigraph_polish(s, u, share, step);
      step = step > 0.005 ? step / 2 : 0.1;
    } else {
      iso__opt_best_unit(s, u);
      s->constrained = 0;
      rc = iso__opt_polish(s, NLOPT_LN_SBPLX, u, share, 0.05);
      s->constrained = 1;
    }
    if (rc)
      break;
    int better = s->best_score < before;
    if (from_cand)
      idle_cand = better ? 0 : idle_cand + 1;
    idle = better ? 0 : idle + 1;
  }
}

/* The objective's phase of auto, from a layout that meets every goal:
 * first an LN_SBPLX run, with three quarters of what is left, from the
 * best point on the objective plus 1e4 times the shifted penalties; then
 * LN_COBYLA runs maximizing (or minimizing) the objective with every goal
 * as a constraint kept the margin inside, from the best point with
 * shrinking first steps and then from the global stage's next candidates
 * that met the goals, until MAX_STALLED runs in a row bring no
 * improvement or the budget is spent; then, when those runs improved on
 * the subplex answer, one more subplex run and COBYLA runs again
 * (MAX_SUBPLEX subplex runs in all).  COBYLA's linear models stall at the
 * kink of an objective that is a smallest value (decoupling: the smallest
 * KED share of several modes), where a subplex search still moves. */
#define MAX_STALLED 3
#define MAX_SUBPLEX 2
void iso__opt_objective_phase(iso__search *s, const double *cand_u, const iso__candidate *c,
                              size_t have)
{
  size_t n = s->n;
  iso_optimize_result *r = s->res;
  s->stall_limit = has_epigraph(s) ? EPI_IDLE : MAX_STALLED;
  double *u = malloc(n * sizeof *u);
  if (!u)
    return;
  s->mode = ISO__MODE_SCORE;
  s->constrained = 1;
  size_t stalled = MAX_STALLED, next = 0, runs = 0, subplex = 0;
  double step = 0.1, after_subplex = s->best_score;
  if (has_epigraph(s)) {
    epigraph_phase(s, u, cand_u, c, have);
    free(u);
    return;
  }
  while (!s->stopping) {
    if (stalled >= MAX_STALLED) {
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
  free(u);
}
