/*
 * isolayout/optimize.h - search the design variables with NLopt.
 *
 * algorithm "auto": rounds of a global stage that evaluates a Halton
 * low-discrepancy sample covering the bounds (and, first, the start point),
 * rotated by the seed, and local polishes (NLopt LN_BOBYQA in the
 * unit-scaled box) of the goals' penalties with every item aimed the
 * settings' margin inside, from the round's best points in turn, until
 * every goal is satisfied, the budget is spent or the caller stops it.
 * Hard goals enter its penalties weighted by ISO_HARD_WEIGHT, and a layout
 * that meets every hard goal always beats one that does not.  With an
 * objective (design.h), once every goal is met, the objective phase: for a
 * decoupling objective, LN_COBYLA on the epigraph of its smallest share and
 * LN_SBPLX on the objective and the goals' shifted penalties in turn until
 * two runs in a row bring nothing, then COBYLA from the global stage's
 * candidates; for any other, an LN_SBPLX run, then LN_COBYLA runs with
 * every goal as a constraint until three in a row bring nothing, and once
 * more both when the COBYLA runs improved (docs/optimizer.md "Search").
 *
 * Any other name is an NLopt algorithm ("LN_BOBYQA", "LD_MMA",
 * "GN_ISRES", "G_MLSL_LDS", "AUGLAG", ...), looked up with
 * nlopt_algorithm_from_string().  Gradient-based ones get the analytic
 * gradient; algorithms that take inequality constraints get the hard goals
 * as constraints; G_MLSL* and AUGLAG* use local_algorithm (default
 * LN_BOBYQA, or LD_MMA under a gradient-based outer algorithm).
 *
 * Deterministic: the same problem, settings and seed give the same result
 * bit for bit (nlopt_srand(seed) before each NLopt run).
 *
 * Ownership: the result's arrays are allocated by iso_optimize() and freed
 * by iso_optimize_result_free().
 */
#ifndef ISOLAYOUT_OPTIMIZE_H
#define ISOLAYOUT_OPTIMIZE_H

#include <signal.h>
#include <stddef.h>

#include "isolayout/design.h"
#include "isolayout/export.h"
#include "isolayout/model.h"
#include "isolayout/objective.h"
#include "isolayout/robust.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum iso_opt_outcome {
  ISO_OPT_SATISFIED = 0, /* every goal met at the best point */
  ISO_OPT_UNSATISFIED,   /* budget spent or search ended with goals unmet */
  ISO_OPT_FAILED         /* no valid layout evaluated, or NLopt failed */
} iso_opt_outcome;

typedef struct iso_progress {
  size_t evaluations;
  double best_objective;
  size_t goals_met, goals;
  double elapsed_seconds;
} iso_progress;

typedef struct iso_optimize_options {
  iso_optimizer_settings settings;          /* start from iso_design_settings() */
  const volatile sig_atomic_t *stop;        /* set non-zero to stop (SIGINT); may be NULL */
  void (*progress)(const iso_progress *p, void *user); /* may be NULL */
  void *user;
  double progress_interval;                 /* seconds between progress calls */
  int full_budget;                          /* do not stop when every goal is met
                                               (benchmarks) */
} iso_optimize_options;

typedef struct iso_optimize_result {
  iso_opt_outcome outcome;
  int interrupted;           /* stopped by *stop */
  size_t n;                  /* variables */
  double *x;                 /* [n] best point */
  double *x_start;           /* [n] start point */
  double objective;          /* at x */
  size_t evaluations;
  double wall_seconds;
  int nlopt_code;            /* last NLopt result code */
  char message[256];         /* how the search ended, one line */
  iso_evaluation best;       /* full scoring at x */
  double *history;           /* [history_length] objective of each evaluation */
  double *history_best;      /* [history_length] best so far */
  size_t history_length;     /* = evaluations unless memory ran out */
  size_t local_runs;         /* auto: local polishes started */
  /* with an objective (iso_design_objective()): */
  double objective_value;    /* its value at x (NAN: none, or not measurable) */
  size_t first_feasible_evaluation; /* 1-based; 0: no evaluated layout met every goal */
  double first_feasible_value; /* the objective's value there */
  iso_optimizer_settings settings; /* the settings the search ran with */
  char ending[96];           /* how it ended: "every goal met", "evaluation budget
                                spent", "no improvement in 3 local runs", ... */
  /* with a robust section (iso_design_robust()): */
  int has_robust;
  iso_robust_result robust;  /* the yield at x on the search's own samples */
  /* with discrete variables (iso_design_discrete(); docs/optimizer.md "Parts"): */
  size_t n_discrete;
  size_t *choice;            /* [n_discrete] the chosen part of each: an index into
                                its parts (iso_design_apply_parts() makes the layout) */
  size_t combinations;       /* of parts (SIZE_MAX: more than a size_t counts) */
  size_t combinations_searched; /* continuous searches run, one per combination */
  size_t evaluations_per_combination; /* the budget of each of them */
  int relaxed;               /* 1: relaxed search, nearest parts, neighbourhood;
                                0: every combination */
  size_t relaxed_evaluations; /* evaluations of the relaxed search */
} iso_optimize_result;

/* Runs the search; with discrete variables, the mixed search of parts
 * (docs/optimizer.md "Parts"): every combination of parts when there are
 * at most settings.max_combinations, each with the continuous search on
 * an equal share of max_evaluations (and of max_seconds); otherwise a
 * relaxed continuous search on half the budget (each part variable a
 * continuous index interpolating its parts' fields), its nearest parts,
 * then a neighbourhood search (one part up or down in each variable, the
 * best move taken while one improves) sharing the other half.  The best
 * of those by the one rule of "best" wins; res->x is its continuous
 * point, res->choice its parts.
 * OUT: *res (free with iso_optimize_result_free()).
 * Returns ISO_OK when a search ran (see res->outcome), ISO_EINVAL for an
 * unknown algorithm, ISO_ENOMEM. */
ISO_API iso_status iso_optimize(const iso_model *base, const iso_design *d,
                                const iso_optimize_options *opt, iso_optimize_result *res);
ISO_API void iso_optimize_result_free(iso_optimize_result *res);
ISO_API const char *iso_opt_outcome_name(iso_opt_outcome o); /* "satisfied", ... */
/* 1 when name is an NLopt algorithm name (or "auto"), else 0. */
ISO_API int iso_optimize_algorithm_known(const char *name);
/* NLopt's name of a result code ("SUCCESS", "MAXEVAL_REACHED", ...). */
ISO_API const char *iso_optimize_code_name(int code);

#ifdef __cplusplus
}
#endif
#endif
