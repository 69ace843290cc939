/*
 * optimize_int.h - the design search's private parts.
 *
 * The continuous search (optimize.c) is built in rooms, each calling only
 * the ones below it:
 *   optimize.c            the public entry points, the NLopt driver of a
 *                         named algorithm and the result's scoring
 *   optimize_auto.c       auto's global (Halton) and local (LN_BOBYQA)
 *                         stages until every goal is met
 *   optimize_objective.c  auto's objective phase once every goal is met
 *   optimize_eval.c       the one evaluation wrapper (budgets, history,
 *                         the rule of "best"), the NLopt callbacks and a
 *                         bounded local run
 * The mixed search of parts (discrete.c) runs iso__optimize_continuous()
 * for each combination of parts.
 */
#ifndef ISOLAYOUT_OPTIMIZE_INT_H
#define ISOLAYOUT_OPTIMIZE_INT_H

#include <nlopt.h>

#include "isolayout/optimize.h"

/* iso_optimize() of the continuous variables alone, base's parts as they
 * are (the design's discrete variables are not searched). */
iso_status iso__optimize_continuous(const iso_model *base, const iso_design *d,
                                    const iso_optimize_options *opt, iso_optimize_result *res);

/* One search's state, shared by the rooms above. */
typedef struct iso__search {
  iso_objective *obj;
  const iso_design *d;
  const iso_optimize_options *opt;
  iso_optimize_result *res;
  size_t n;
  const double *lo, *hi; /* bounds */
  int unit;              /* x given in the unit cube */
  double *xs;            /* [n] scratch: unit -> design scaling */
  double *xc;            /* [n] the same for constraints */
  size_t budget;
  double t0, last_progress;
  nlopt_opt running;     /* for nlopt_force_stop */
  int stopping;
  size_t best_sat;
  size_t hist_cap;       /* entries allocated in res->history(_best) */
  int hist_lost;         /* the history could not grow: it is truncated */
  int mode;              /* ISO__MODE_*: what iso__opt_evaluate() returns */
  double margin;         /* settings.margin */
  const iso_objective_spec *spec; /* the design's objective; NULL: none */
  iso_objective *mobj;   /* an environment measure's own scorer, or NULL */
  iso_design *mdesign;   /* its one-goal design */
  double best_score, best_hard; /* of the best point */
  double best_inside;    /* its shifted penalty: 0 when every item is the margin inside */
  double *shift;         /* [n] auto: the seed's rotation of the Halton sample */
  int constrained;       /* SCORE: the goals are NLopt constraints */
  size_t stall_limit;    /* auto's objective phase: the runs in a row without a better
                            score that end it */
  /* robust layouts (docs/optimizer.md "Robust layouts") */
  iso_robust *rob;       /* the search's fixed samples, or NULL */
  double min_yield;      /* the yield constraint, 0: none */
  int yield_constraint;  /* the yield is an NLopt constraint (else a penalty) */
  double *rob_x;         /* [n] the point rob_last belongs to */
  int rob_have;          /* rob_last is valid */
  iso_robust_result rob_last;
} iso__search;

/* What iso__opt_evaluate() returns to the algorithm (optimize_eval.c's top). */
enum { ISO__MODE_PENALTY = 0, ISO__MODE_SHIFTED, ISO__MODE_SCORE };

/* The context of one NLopt constraint: goal index, or n_goal for the yield. */
typedef struct iso__hard_ctx {
  iso__search *s;
  size_t goal;
} iso__hard_ctx;

/* A global-stage point: its value and its index in the sample. */
typedef struct iso__candidate {
  double f;
  size_t index;
} iso__candidate;

/* ---- optimize_eval.c ---- */
double iso__opt_now(void);
void iso__opt_progress(iso__search *s, int force);
double iso__opt_full_objective(const iso_design *d, const iso_evaluation *ev);
int iso__opt_grow_history(iso__search *s);
const iso_robust_result *iso__opt_robust_at(iso__search *s, const double *x,
                                            const iso_evaluation *ev);
double iso__opt_yield_violation(const iso__search *s, const iso_robust_result *rr);
double iso__opt_yield_penalty(double g, double shift);
double iso__opt_measure_value(iso__search *s, const double *x, const iso_evaluation *ev);
/* The one place an evaluation happens (x in the unit cube when s->unit). */
double iso__opt_evaluate(iso__search *s, const double *xin, double *grad);
double iso__opt_nlopt_objective(unsigned n, const double *x, double *grad, void *data);
double iso__opt_nlopt_constraint(unsigned n, const double *u, double *grad, void *data);
int iso__opt_clamp_int(size_t v);
/* One bounded local run from u (unit cube; in: start, out: end), at most
 * maxeval evaluations (see optimize_eval.c); alg NLOPT_NUM_ALGORITHMS: the
 * mode's own.  Returns 0, -1 when out of memory. */
int iso__opt_polish(iso__search *s, nlopt_algorithm alg, double *u, size_t maxeval,
                    double step);
/* OUT: u, the unit-cube point of the best layout. */
void iso__opt_best_unit(const iso__search *s, double *u);

/* ---- optimize_objective.c ---- */
/* auto's objective phase from a layout that meets every goal; cand_u and c
 * the global stage's candidates (have of them, best first). */
void iso__opt_objective_phase(iso__search *s, const double *cand_u, const iso__candidate *c,
                              size_t have);

/* ---- optimize_auto.c ---- */
iso_status iso__opt_run_auto(iso__search *s);

#endif
