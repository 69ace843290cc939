/*
 * optimize.c - the design search (see isolayout/optimize.h).
 *
 * Every evaluation goes through one wrapper that counts it, keeps the best
 * point, records the history, enforces the evaluation and time budgets and
 * the caller's stop flag (nlopt_force_stop), and reports progress.  The
 * search strategies only decide where to evaluate, and which function of
 * the evaluation the algorithm sees (the mode):
 *
 *   PENALTY  the objective layer's f: the penalties (hard goals weighted
 *            by ISO_HARD_WEIGHT, or left to constraints)
 *   SHIFTED  the same penalties with every item's g moved by the margin:
 *            sum w max(0, g + margin)^2 over each goal's worst item; it is 0
 *            only inside the goals, so a polish that reaches the boundary
 *            from outside does not stop there on its step tolerance
 *   SCORE    the objective's score (smaller is better), with the goals as
 *            constraints c = g + margin <= 0 where the algorithm takes them
 *            and as a shifted penalty where it does not
 *
 * "Best" is one rule whatever the algorithm saw: a layout that meets every
 * hard goal beats one that does not; then one that meets every goal beats
 * one that does not; among those that meet every goal one the margin
 * inside them beats one that is not, two such compare by the objective
 * (with none, both are equally good: the first stays), two that are not by
 * the shifted penalty (the nearer inside); among the others the smaller
 * violation (the hard-weighted penalty) wins.
 */
#include <float.h>
#include <limits.h>
#include <stdint.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <nlopt.h>

#include "design_int.h"
#include "isolayout/optimize.h"
#include "optimize_int.h"
#include "isolayout/robust.h"

typedef struct search {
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
  int mode;              /* MODE_*: what evaluate() returns */
  double margin;         /* settings.margin */
  const iso_objective_spec *spec; /* the design's objective; NULL: none */
  iso_objective *mobj;   /* an environment measure's own scorer, or NULL */
  iso_design *mdesign;   /* its one-goal design */
  double best_score, best_hard; /* of the best point */
  double best_inside;    /* its shifted penalty: 0 when every item is the margin inside */
  double *shift;         /* [n] auto: the seed's rotation of the Halton sample */
  int constrained;       /* SCORE: the goals are NLopt constraints */
  size_t stalled_runs;   /* auto's objective phase: runs in a row without a better score */
  /* robust layouts (docs/optimizer.md "Robust layouts") */
  iso_robust *rob;       /* the search's fixed samples, or NULL */
  double min_yield;      /* the yield constraint, 0: none */
  int yield_constraint;  /* the yield is an NLopt constraint (else a penalty) */
  double *rob_x;         /* [n] the point rob_last belongs to */
  int rob_have;          /* rob_last is valid */
  iso_robust_result rob_last;
} search;

enum { MODE_PENALTY = 0, MODE_SHIFTED, MODE_SCORE };

static double now_seconds(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

const char *iso_opt_outcome_name(iso_opt_outcome o)
{
  switch (o) {
  case ISO_OPT_SATISFIED:
    return "satisfied";
  case ISO_OPT_UNSATISFIED:
    return "unsatisfied";
  case ISO_OPT_FAILED:
    break;
  }
  return "failed";
}

/* -1 when name is not an NLopt algorithm name (NLopt's own table). */
static int algorithm_unknown(const char *name)
{
  return (int)nlopt_algorithm_from_string(name) < 0 ? -1 : 0;
}

int iso_optimize_algorithm_known(const char *name)
{
  return strcmp(name, "auto") == 0 || algorithm_unknown(name) == 0;
}

const char *iso_optimize_code_name(int code)
{
  const char *s = nlopt_result_to_string((nlopt_result)code);
  return s ? s : "?";
}

static int out_of_budget(search *s)
{
  if (s->opt->stop && *s->opt->stop) {
    s->res->interrupted = 1;
    return 1;
  }
  if (s->res->evaluations >= s->budget)
    return 1;
  double ms = s->opt->settings.max_seconds;
  return ms > 0 && now_seconds() - s->t0 >= ms;
}

static void progress(search *s, int force)
{
  if (!s->opt->progress)
    return;
  double t = now_seconds();
  if (!force && t - s->last_progress < s->opt->progress_interval)
    return;
  s->last_progress = t;
  iso_progress p = {s->res->evaluations, s->res->objective, s->best_sat,
                    s->d->n_goal, t - s->t0};
  s->opt->progress(&p, s->opt->user);
}

/* The objective with hard goals as weighted penalties, whatever the
 * algorithm saw: what "best" and the history mean. */
static double full_objective(const iso_design *d, const iso_evaluation *ev)
{
  if (ev->status != ISO_OK)
    return ev->objective;
  double f = 0;
  for (size_t g = 0; g < d->n_goal; g++)
    f += ev->goal[g].penalty * (d->goal[g].hard ? ISO_HARD_WEIGHT : 1.0);
  return f;
}

/* History grows by doubling (a handful of reallocations per run), so a
 * huge evaluation budget costs nothing until it is used. */
static int grow_history(search *s)
{
  size_t cap = s->hist_cap ? 2 * s->hist_cap : 4096;
  double *h = realloc(s->res->history, cap * sizeof *h);
  if (!h)
    return -1;
  s->res->history = h;
  double *b = realloc(s->res->history_best, cap * sizeof *b);
  if (!b)
    return -1;
  s->res->history_best = b;
  s->hist_cap = cap;
  return 0;
}

/* Unit box -> bounds.  lo + u (hi - lo) can round past hi at u = 1: clamp,
 * so the best point always lies inside the bounds best.yaml declares. */
static double unscale(const search *s, size_t i, double u)
{
  double x = s->lo[i] + u * (s->hi[i] - s->lo[i]);
  return x < s->lo[i] ? s->lo[i] : x > s->hi[i] ? s->hi[i] : x;
}

/* The shifted penalty (see the top): every goal's worst item moved by the
 * margin. */
static double shifted_penalty(const search *s, const iso_evaluation *ev)
{
  if (ev->status != ISO_OK)
    return ISO_DEGENERATE_PENALTY;
  double f = 0;
  for (size_t g = 0; g < s->d->n_goal; g++) {
    double v = ev->goal[g].violation + s->margin;
    if (v > 0)
      f += s->d->goal[g].weight * (s->d->goal[g].hard ? ISO_HARD_WEIGHT : 1.0) * v * v;
  }
  return f;
}

/* The hard goals' part of the violation (0 when every hard goal is met). */
static double hard_violation(const iso_design *d, const iso_evaluation *ev)
{
  if (ev->status != ISO_OK)
    return ev->objective;
  double f = 0;
  for (size_t g = 0; g < d->n_goal; g++)
    if (d->goal[g].hard && !ev->goal[g].satisfied)
      f += ev->goal[g].penalty + DBL_MIN; /* met exactly at g = 0: penalty 0 */
  return f;
}

/* The robust result of the layout at x (ev: its nominal scoring), kept for
 * the constraint call at the same x.  A layout that cannot be solved has
 * yield 0. */
static const iso_robust_result *robust_at(search *s, const double *x, const iso_evaluation *ev)
{
  if (s->rob_have && memcmp(s->rob_x, x, s->n * sizeof *x) == 0)
    return &s->rob_last;
  if (ev->status != ISO_OK ||
      iso_robust_eval(s->rob, x, &ev->modes, &s->rob_last) != ISO_OK) {
    memset(&s->rob_last, 0, sizeof s->rob_last);
    s->rob_last.hi = 1;
  }
  memcpy(s->rob_x, x, s->n * sizeof *x);
  s->rob_have = 1;
  return &s->rob_last;
}

/* The yield constraint's violation min_yield - smoothed yield (<= 0: met;
 * -inf without a constraint). */
static double yield_violation(const search *s, const iso_robust_result *rr)
{
  return s->min_yield > 0 && rr ? s->min_yield - rr->smoothed : -INFINITY;
}

/* Its penalty, weighted as a hard goal's: ISO_HARD_WEIGHT max(0, g + shift)^2. */
static double yield_penalty(double g, double shift)
{
  double v = g + shift;
  return v > 0 ? ISO_HARD_WEIGHT * v * v : 0.0;
}

static double floor_freq(double f) { return f > ISO_FREQ_FLOOR_HZ ? f : ISO_FREQ_FLOOR_HZ; }

/* The objective's value at x (ev: its scoring); NAN when it has none. */
static double measure_value(search *s, const double *x, const iso_evaluation *ev)
{
  const iso_objective_spec *o = s->spec;
  if (ev->status != ISO_OK)
    return NAN;
  if (o->kind == ISO_OBJ_YIELD)
    return robust_at(s, x, ev)->smoothed;
  if (o->kind == ISO_OBJ_MARGIN) {
    double m = INFINITY;
    for (size_t g = 0; g < s->d->n_goal; g++)
      if (-ev->goal[g].violation < m)
        m = -ev->goal[g].violation;
    return m;
  }
  const iso_goal *g = &o->measure;
  double v = INFINITY;
  switch (g->kind) {
  case ISO_GOAL_DECOUPLING:
    for (int j = 0; j < 6; j++)
      if ((g->dofs >> ev->assignment[j]) & 1u && ev->modes.ked[j][ev->assignment[j]] < v)
        v = ev->modes.ked[j][ev->assignment[j]];
    return v;
  case ISO_GOAL_SEPARATION:
    for (int j = 0; j + 1 < 6; j++) {
      double r = floor_freq(ev->modes.freq_hz[j + 1]) / floor_freq(ev->modes.freq_hz[j]);
      v = r < v ? r : v;
    }
    return v;
  case ISO_GOAL_TARGET:
    return ev->modes.freq_hz[g->mode];
  case ISO_GOAL_BAND:
    for (int j = 0; j < 6; j++)
      if (ev->assignment[j] == g->dof)
        return ev->modes.freq_hz[j];
    return NAN;
  default: /* an environment quantity: its own one-goal scorer */
    iso_objective_eval(s->mobj, x, NULL, NULL);
    return iso_objective_last(s->mobj)->goal[0].value;
  }
}

/* Smaller is better; +inf for a value that could not be measured.
 * inside: the evaluation's shifted penalty, the score without an
 * objective. */
static double score_of(const search *s, double value, double inside)
{
  if (!s->spec)
    return inside;
  if (!isfinite(value))
    return value == -INFINITY && !s->spec->maximize ? -INFINITY : INFINITY;
  return s->spec->maximize ? -value : value;
}

/* The one rule of "best" (see the top). */
static int better(const search *s, double viol, double hard, double inside, double score,
                  size_t n_sat)
{
  const iso_optimize_result *r = s->res;
  if (r->evaluations == 0)
    return 1;
  if ((hard <= 0) != (s->best_hard <= 0))
    return hard <= 0;
  if (viol <= 0 && r->objective <= 0) {
    /* both meet every goal: one the margin inside them wins; between two
     * such, the score; between two that are not, the nearer inside */
    if ((inside <= 0) != (s->best_inside <= 0))
      return inside <= 0;
    return inside <= 0 ? score < s->best_score : inside < s->best_inside;
  }
  if (viol != r->objective)
    return viol < r->objective;
  return n_sat > s->best_sat;
}

/* The one place an evaluation happens. */
static double evaluate(search *s, const double *xin, double *grad)
{
  const double *x = xin;
  if (s->unit) {
    for (size_t i = 0; i < s->n; i++)
      s->xs[i] = unscale(s, i, xin[i]);
    x = s->xs;
  }
  double f = iso_objective_eval(s->obj, x, grad, NULL);
  const iso_evaluation *ev = iso_objective_last(s->obj);
  double full = full_objective(s->d, ev);
  double hard = hard_violation(s->d, ev);
  double value = s->spec ? measure_value(s, x, ev) : NAN;
  double inside = shifted_penalty(s, ev);
  if (s->min_yield > 0) {
    /* the yield constraint counts as a hard goal: in the violation, the
     * hard part and the shifted penalty; in f unless NLopt takes it */
    double gy = yield_violation(s, robust_at(s, x, ev));
    double py = yield_penalty(gy, 0);
    full += py;
    hard += gy > 0 ? py + DBL_MIN : 0;
    inside += yield_penalty(gy, s->margin);
    if (!s->yield_constraint)
      f += py;
  }
  double score = score_of(s, value, inside);
  if (grad && s->unit)
    for (size_t i = 0; i < s->n; i++)
      grad[i] *= s->hi[i] - s->lo[i];
  iso_optimize_result *r = s->res;
  if (better(s, full, hard, inside, score, ev->n_satisfied)) {
    r->objective = full;
    memcpy(r->x, x, s->n * sizeof *x);
    s->best_sat = ev->n_satisfied;
    s->best_score = score;
    s->best_hard = hard;
    s->best_inside = inside;
    r->objective_value = value;
  }
  size_t e = r->evaluations++;
  if (full <= 0 && !r->first_feasible_evaluation) {
    r->first_feasible_evaluation = e + 1;
    r->first_feasible_value = value;
  }
  if (e >= s->hist_cap && grow_history(s))
    s->hist_lost = 1;
  if (e < s->hist_cap) {
    r->history[e] = full;
    r->history_best[e] = r->objective;
  }
  progress(s, 0);
  if (out_of_budget(s)) {
    s->stopping = 1;
    if (s->running)
      nlopt_force_stop(s->running);
  }
  if (s->mode == MODE_SHIFTED)
    return inside;
  if (s->mode == MODE_SCORE) {
    double sc = isfinite(score) ? score : 1e300;
    return s->constrained ? sc : sc + 1e4 * inside;
  }
  return f;
}

static double nlopt_objective(unsigned n, const double *x, double *grad, void *data)
{
  (void)n;
  return evaluate(data, x, grad);
}

typedef struct hard_ctx {
  search *s;
  size_t goal;
} hard_ctx;

static double nlopt_constraint(unsigned n, const double *u, double *grad, void *data)
{
  (void)n;
  hard_ctx *h = data;
  search *s = h->s;
  for (size_t i = 0; i < s->n; i++)
    s->xc[i] = unscale(s, i, u[i]);
  double c;
  if (h->goal == s->d->n_goal) { /* the yield constraint (no gradient) */
    iso_objective_eval(s->obj, s->xc, NULL, NULL);
    c = yield_violation(s, robust_at(s, s->xc, iso_objective_last(s->obj)));
    if (grad)
      memset(grad, 0, s->n * sizeof *grad);
  } else {
    c = iso_objective_constraint(s->obj, h->goal, s->xc, grad);
  }
  if (s->mode == MODE_SCORE)
    c += s->margin; /* the objective's search keeps every goal this far inside */
  if (grad)
    for (size_t i = 0; i < s->n; i++)
      grad[i] *= s->hi[i] - s->lo[i];
  return c;
}

/* NLopt counts evaluations in an int; our own wrapper enforces the rest. */
static int clamp_int(size_t v) { return v > (size_t)INT_MAX ? INT_MAX : (int)v; }

/* Radical inverse in base b of i: the Halton sequence's coordinate. */
static double halton(size_t i, unsigned b)
{
  double f = 1, r = 0;
  while (i > 0) {
    f /= b;
    r += f * (double)(i % b);
    i /= b;
  }
  return r;
}

static unsigned nth_prime(size_t k)
{
  unsigned p = 1;
  for (size_t found = 0; found <= k;) {
    p++;
    int prime = 1;
    for (unsigned q = 2; q * q <= p; q++)
      if (p % q == 0)
        prime = 0;
    found += (size_t)prime;
  }
  return p;
}

typedef struct candidate {
  double f;
  size_t index;
} candidate;

static int cmp_candidate(const void *a, const void *b)
{
  const candidate *x = a, *y = b;
  if (x->f != y->f)
    return x->f < y->f ? -1 : 1;
  return x->index < y->index ? -1 : x->index > y->index;
}

static double nlopt_constraint(unsigned n, const double *u, double *grad, void *data);

/* One bounded local run from u (unit cube), at most maxeval: LN_BOBYQA on
 * the current mode's function (stopping at 0), or with goals LN_COBYLA
 * under every goal as a constraint (the objective's phase), or alg (the
 * objective phase's subplex run) when it is not NLOPT_NUM_ALGORITHMS. */
static int polish_with(search *s, nlopt_algorithm alg, double *u, size_t maxeval, double step)
{
  size_t n = s->n;
  int cobyla = s->mode == MODE_SCORE && s->constrained;
  if (alg == NLOPT_NUM_ALGORITHMS)
    alg = cobyla ? NLOPT_LN_COBYLA : NLOPT_LN_BOBYQA;
  nlopt_opt o = nlopt_create(alg, (unsigned)n);
  if (!o)
    return -1;
  hard_ctx *hc = NULL;
  if (cobyla) {
    hc = calloc(s->d->n_goal + 1, sizeof *hc);
    if (!hc) {
      nlopt_destroy(o);
      return -1;
    }
    /* every goal, and the yield constraint as goal index n_goal */
    size_t ng = s->d->n_goal + (s->min_yield > 0);
    for (size_t g = 0; g < ng; g++) {
      hc[g] = (hard_ctx){s, g};
      nlopt_add_inequality_constraint(o, nlopt_constraint, &hc[g], 0.0);
    }
  }
  double *lb = calloc(n, sizeof *lb), *ub = malloc(n * sizeof *ub), *dx = malloc(n * sizeof *dx);
  if (!lb || !ub || !dx) {
    free(lb), free(ub), free(dx);
    nlopt_destroy(o);
    return -1;
  }
  for (size_t i = 0; i < n; i++) {
    ub[i] = 1;
    dx[i] = step;
  }
  nlopt_set_lower_bounds(o, lb);
  nlopt_set_upper_bounds(o, ub);
  nlopt_set_initial_step(o, dx);
  nlopt_set_min_objective(o, nlopt_objective, s);
  nlopt_set_stopval(o, s->mode == MODE_SCORE ? -HUGE_VAL : 0.0);
  nlopt_set_maxeval(o, clamp_int(maxeval));
  nlopt_set_xtol_rel(o, 1e-10);
  nlopt_set_ftol_abs(o, 1e-14);
  double f;
  s->running = o;
  nlopt_result rc = nlopt_optimize(o, u, &f);
  s->running = NULL;
  s->res->nlopt_code = rc;
  s->res->local_runs++;
  free(lb), free(ub), free(dx);
  free(hc);
  nlopt_destroy(o);
  return 0;
}

static int polish(search *s, double *u, size_t maxeval, double step)
{
  return polish_with(s, NLOPT_NUM_ALGORITHMS, u, maxeval, step);
}

/* The unit-cube point of the best layout. */
static void best_unit(const search *s, double *u)
{
  for (size_t i = 0; i < s->n; i++)
    u[i] = (s->res->x[i] - s->lo[i]) / (s->hi[i] - s->lo[i]);
}

/* A polish of the shifted penalties from the best point (u: scratch);
 * the mode is the penalties' again afterwards. */
static int push(search *s, double *u, size_t maxeval)
{
  best_unit(s, u);
  s->mode = MODE_SHIFTED;
  int rc = polish(s, u, maxeval, 0.02);
  s->mode = MODE_PENALTY;
  return rc;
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
static void objective_phase(search *s, const double *cand_u, const candidate *c, size_t have)
{
  size_t n = s->n;
  iso_optimize_result *r = s->res;
  double *u = malloc(n * sizeof *u);
  if (!u)
    return;
  s->mode = MODE_SCORE;
  s->constrained = 1;
  size_t stalled = MAX_STALLED, next = 0, runs = 0, subplex = 0;
  double step = 0.1, after_subplex = s->best_score;
  while (!s->stopping) {
    if (stalled >= MAX_STALLED) {
      size_t left = s->budget - r->evaluations, share = left / 4 * 3;
      /* another subplex run only when the COBYLA runs moved its answer */
      if (subplex >= MAX_SUBPLEX || share < 40 * n ||
          (subplex > 0 && !(s->best_score < after_subplex)))
        break;
      best_unit(s, u);
      s->constrained = 0;
      int rc = polish_with(s, NLOPT_LN_SBPLX, u, share, 0.05);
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
      best_unit(s, u);
    } else {
      memcpy(u, cand_u + c[next].index * n, n * sizeof *u);
      next++;
    }
    size_t left = s->budget - r->evaluations;
    size_t share = left / 4 > 40 * n ? left / 4 : 40 * n;
    if (share > left)
      share = left;
    if (share < 2 * n + 2 || polish(s, u, share, step))
      break;
    runs++;
    stalled = s->best_score < before ? 0 : stalled + 1;
    step = step > 0.005 ? step / 2 : 0.1;
  }
  s->stalled_runs = stalled;
  free(u);
}

static iso_status run_auto(search *s)
{
  size_t n = s->n;
  iso_optimize_result *r = s->res;
  s->unit = 1;
  size_t samples = 20 * n;
  if (samples < 64)
    samples = 64;
  if (samples > s->budget / 4)
    samples = s->budget / 4;
  double *u = malloc((samples + 1) * n * sizeof *u);
  candidate *c = malloc((samples + 1) * sizeof *c);
  unsigned *base = malloc(n * sizeof *base);
  if (!u || !c || !base) {
    free(u), free(c), free(base);
    return ISO_ENOMEM;
  }
  for (size_t i = 0; i < n; i++) {
    base[i] = nth_prime(i);
    u[i] = (r->x_start[i] - s->lo[i]) / (s->hi[i] - s->lo[i]);
  }
  double *x0 = malloc(n * sizeof *x0);
  if (!x0) {
    free(u), free(c), free(base);
    return ISO_ENOMEM;
  }
  /* Rounds until satisfied, out of budget or stopped.  Each round: a
   * global stage (round 0: the start and Halton points 1..samples; later
   * rounds: the next samples points of the sequence), then a local stage
   * that polishes from the round's best candidates in turn, each polish
   * getting a quarter of what is left, at least 40 n evaluations. */
  for (size_t round = 0; !s->stopping && (round == 0 || r->objective > 0); round++) {
    size_t have = 0;
    for (size_t k = round ? 1 : 0; k <= samples && !s->stopping; k++) {
      double *uk = u + k * n;
      if (k > 0)
        for (size_t i = 0; i < n; i++)
          uk[i] = fmod(halton(round * samples + k, base[i]) + s->shift[i], 1.0);
      c[have].f = evaluate(s, uk, NULL);
      c[have].index = k;
      have++;
      if (r->objective <= 0)
        break;
    }
    qsort(c, have, sizeof *c, cmp_candidate);
    size_t k;
    for (k = 0; k < have && !s->stopping && r->objective > 0; k++) {
      memcpy(x0, u + c[k].index * n, n * sizeof *x0);
      size_t left = s->budget - r->evaluations;
      size_t share = left / 4 > 40 * n ? left / 4 : 40 * n;
      if (share > left)
        share = left;
      if (share < 2 * n + 2 || polish(s, x0, share, 0.1))
        break;
      /* A polish of the penalties that ended outside the goals, by however
       * little (its function is flat at their boundary), is pushed on
       * with every item aimed the margin inside. */
      if (r->objective > 0 && s->margin > 0 && !s->stopping && push(s, x0, share))
        break;
    }
    if (k < have && !s->stopping && r->objective > 0)
      break; /* the budget is too small for another polish */
    /* Met: moved the margin inside the goals, where a polish can. */
    if (r->objective <= 0 && s->margin > 0 && s->best_inside > 0 && !s->stopping) {
      size_t left = s->budget - r->evaluations, share = 40 * n < left ? 40 * n : left;
      if (share >= 2 * n + 2)
        push(s, x0, share);
    }
    if (r->objective <= 0 && s->spec) {
      /* Every goal met: the objective's phase, its extra starts being the
       * round's candidates in the order of their violation. */
      objective_phase(s, u, c, have);
      break;
    }
  }
  free(x0), free(u), free(c), free(base);
  return ISO_OK;
}

/* LD_MMA under a gradient-based outer algorithm (LD_AUGLAG, GD_MLSL...),
 * LN_BOBYQA otherwise. */
static nlopt_algorithm default_local(const char *name)
{
  return name[1] == 'D' ? NLOPT_LD_MMA : NLOPT_LN_BOBYQA;
}

static int takes_constraints(const char *name, size_t n);

/* The local optimizer of G_MLSL and AUGLAG (the settings' local_algorithm,
 * or default_local()), into *local for the caller to destroy. */
static iso_status set_local(search *s, nlopt_opt o, const char *name, nlopt_opt *local)
{
  const char *lname = s->opt->settings.local_algorithm;
  if (!strncmp(name, "G_MLSL", 6) || !strncmp(name, "AUGLAG", 6)) {
    nlopt_algorithm la =
        lname[0] ? nlopt_algorithm_from_string(lname) : default_local(name);
    if ((int)la < 0)
      return ISO_EINVAL;
    *local = nlopt_create(la, (unsigned)s->n);
    if (!*local)
      return ISO_ENOMEM;
    nlopt_set_xtol_rel(*local, 1e-8);
    nlopt_set_ftol_abs(*local, 1e-14);
    nlopt_set_maxeval(*local, clamp_int(s->budget / 10 > 100 ? s->budget / 10 : 100));
    nlopt_set_local_optimizer(o, *local);
  }
  return ISO_OK;
}

/* Hard goals as constraints where the algorithm takes them; with an
 * objective every goal is one, and the algorithm sees the score.  hc holds
 * n_goal + 1 contexts, the last for the yield constraint. */
static void add_constraints(search *s, nlopt_opt o, const char *name, hard_ctx *hc)
{
  size_t n = s->n;
  if (s->spec) {
    s->mode = MODE_SCORE;
    s->constrained = takes_constraints(name, n);
    nlopt_set_stopval(o, -HUGE_VAL);
  }
  for (size_t g = 0; g < s->d->n_goal; g++) {
    if (!s->d->goal[g].hard && !(s->spec && s->constrained))
      continue;
    hc[g] = (hard_ctx){s, g};
    if (nlopt_add_inequality_constraint(o, nlopt_constraint, &hc[g], 0.0) != NLOPT_SUCCESS) {
      nlopt_remove_inequality_constraints(o);
      break;
    }
  }
  /* The yield constraint likewise, where the algorithm takes constraints. */
  if (s->min_yield > 0 && takes_constraints(name, n)) {
    size_t g = s->d->n_goal;
    hc[g] = (hard_ctx){s, g};
    s->yield_constraint =
        nlopt_add_inequality_constraint(o, nlopt_constraint, &hc[g], 0.0) == NLOPT_SUCCESS;
  }
}

static iso_status run_nlopt(search *s, const char *name)
{
  size_t n = s->n;
  nlopt_algorithm alg = nlopt_algorithm_from_string(name);
  if ((int)alg < 0)
    return ISO_EINVAL;
  nlopt_opt o = nlopt_create(alg, (unsigned)n), local = NULL;
  hard_ctx *hc = calloc(s->d->n_goal + 1, sizeof *hc);
  double *x = malloc(n * sizeof *x);
  iso_status st = ISO_ENOMEM;
  if (!o || !hc || !x)
    goto done;
  st = ISO_OK;
  /* NLopt works in the unit box [0, 1]^n: steps, tolerances and populations
   * then mean the same for every variable, whatever its units. */
  s->unit = 1;
  nlopt_srand(s->opt->settings.seed);
  for (size_t i = 0; i < n; i++) {
    x[i] = 0;
    s->xc[i] = 1;
  }
  nlopt_set_lower_bounds(o, x);
  nlopt_set_upper_bounds(o, s->xc);
  nlopt_set_min_objective(o, nlopt_objective, s);
  nlopt_set_maxeval(o, clamp_int(s->budget));
  nlopt_set_stopval(o, s->opt->full_budget ? -HUGE_VAL : 0.0);
  nlopt_set_xtol_rel(o, 1e-10);
  if ((st = set_local(s, o, name, &local)))
    goto done;
  add_constraints(s, o, name, hc);
  for (size_t i = 0; i < n; i++)
    x[i] = (s->res->x_start[i] - s->lo[i]) / (s->hi[i] - s->lo[i]);
  double f;
  s->running = o;
  s->res->nlopt_code = nlopt_optimize(o, x, &f);
  s->running = NULL;
done:
  free(x);
  free(hc);
  nlopt_destroy(local);
  nlopt_destroy(o);
  return st;
}

static int takes_constraints(const char *name, size_t n)
{
  nlopt_algorithm alg = nlopt_algorithm_from_string(name);
  if ((int)alg < 0)
    return 0;
  nlopt_opt o = nlopt_create(alg, (unsigned)(n ? n : 1));
  if (!o)
    return 0;
  int ok = nlopt_add_inequality_constraint(o, nlopt_constraint, NULL, 0.0) == NLOPT_SUCCESS;
  nlopt_destroy(o);
  return ok;
}

void iso_optimize_result_free(iso_optimize_result *res)
{
  if (!res)
    return;
  free(res->x);
  free(res->x_start);
  free(res->history);
  free(res->history_best);
  free(res->choice);
  memset(res, 0, sizeof *res);
}

/* splitmix64: the seed's stream for auto's rotation. */
static uint64_t splitmix(uint64_t *x)
{
  uint64_t z = (*x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/* An environment measure's own scorer: a one-goal copy of the design. */
static int measure_scorer(search *s, const iso_model *base)
{
  const iso_objective_spec *o = s->spec;
  if (!o || o->kind != ISO_OBJ_MEASURE || o->measure.kind < ISO_GOAL_GRMS)
    return 0;
  s->mdesign = iso_design_clone(s->d);
  if (!s->mdesign)
    return -1;
  s->mdesign->goal[0] = o->measure;
  s->mdesign->n_goal = 1;
  s->mobj = iso_objective_new(base, s->mdesign, 0);
  return s->mobj ? 0 : -1;
}

static void ending_text(const search *s, int is_auto)
{
  iso_optimize_result *r = s->res;
  const char *e = r->interrupted ? "interrupted"
                  : r->evaluations >= s->budget ? "evaluation budget spent"
                  : s->opt->settings.max_seconds > 0 &&
                          r->wall_seconds >= s->opt->settings.max_seconds
                      ? "time limit reached"
                  : NULL;
  if (e)
    snprintf(r->ending, sizeof r->ending, "%s", e);
  else if (is_auto && s->spec && r->objective <= 0)
    snprintf(r->ending, sizeof r->ending, "no improvement in %d local runs in a row",
             MAX_STALLED);
  else if (is_auto && r->objective <= 0)
    snprintf(r->ending, sizeof r->ending, "every goal met");
  else
    snprintf(r->ending, sizeof r->ending, "%s (NLopt: %s)",
             is_auto ? "the local runs converged" : "the algorithm ended",
             iso_optimize_code_name(r->nlopt_code));
}

/* The result at the best point: its full score (with the yield penalty
 * under tolerances), the objective's value, the outcome, and the ending
 * and message texts; then the last progress report. */
static void score_result(search *s, const char *alg, int is_auto)
{
  const iso_design *d = s->d;
  const iso_objective_spec *spec = s->spec;
  iso_optimize_result *res = s->res;
  iso_objective_eval(s->obj, res->x, NULL, &res->best);
  res->best.objective = res->objective = full_objective(d, &res->best);
  int yield_met = 1;
  if (s->rob) {
    res->has_robust = 1;
    res->robust = *robust_at(s, res->x, &res->best);
    double gy = yield_violation(s, &res->robust);
    res->best.objective = res->objective += yield_penalty(gy, 0);
    yield_met = !(gy > 0);
  }
  if (spec)
    res->objective_value = measure_value(s, res->x, &res->best);
  if (res->best.status != ISO_OK)
    res->outcome = ISO_OPT_FAILED;
  else if (res->best.n_satisfied == d->n_goal && yield_met)
    res->outcome = ISO_OPT_SATISFIED;
  else
    res->outcome = ISO_OPT_UNSATISFIED;
  ending_text(s, is_auto);
  snprintf(res->message, sizeof res->message, "%s after %zu evaluations%s (%s)",
           iso_opt_outcome_name(res->outcome), res->evaluations,
           res->interrupted ? ", interrupted" : "",
           is_auto ? (spec ? "auto: Halton sample + LN_BOBYQA polish + LN_COBYLA objective"
                           : "auto: Halton sample + LN_BOBYQA polish")
                   : alg);
  progress(s, 1);
}

iso_status iso__optimize_continuous(const iso_model *base, const iso_design *d,
                                    const iso_optimize_options *opt, iso_optimize_result *res)
{
  memset(res, 0, sizeof *res);
  const char *alg = opt->settings.algorithm;
  int is_auto = alg[0] == '\0' || strcmp(alg, "auto") == 0;
  if (!is_auto && algorithm_unknown(alg))
    return ISO_EINVAL;
  const iso_objective_spec *spec = iso_design_objective(d);
  if (spec->kind == ISO_OBJ_NONE)
    spec = NULL;
  /* The objective has no analytic gradient: gradient-based algorithms
   * cannot search it. */
  if (spec && !is_auto && alg[1] == 'D')
    return ISO_EINVAL;
  size_t n = d->n_var;
  int hard_c = 0;
  for (size_t g = 0; g < d->n_goal; g++)
    if (d->goal[g].hard && !is_auto)
      hard_c = takes_constraints(alg, n);
  search s = {0};
  s.d = d;
  s.opt = opt;
  s.res = res;
  s.n = n;
  s.spec = spec;
  s.margin = opt->settings.margin >= 0 ? opt->settings.margin : 0;
  s.budget = opt->settings.max_evaluations ? opt->settings.max_evaluations : 20000;
  res->n = n;
  res->settings = opt->settings;
  if (is_auto)
    strcpy(res->settings.algorithm, "auto");
  res->objective_value = res->first_feasible_value = NAN;
  res->x = calloc(n, sizeof *res->x);
  res->x_start = malloc(n * sizeof *res->x_start);
  double *lo = malloc(n * sizeof *lo), *hi = malloc(n * sizeof *hi);
  s.xs = malloc(n * sizeof *s.xs);
  s.xc = malloc(n * sizeof *s.xc);
  s.shift = malloc(n * sizeof *s.shift);
  s.obj = iso_objective_new(base, d, hard_c && !spec);
  const iso_robust_spec *rs = iso_design_robust(d);
  if (rs->enabled) {
    s.rob = iso_robust_new(base, d, rs, rs->samples, rs->seed, 0);
    s.rob_x = malloc((n ? n : 1) * sizeof *s.rob_x);
    s.min_yield = rs->min_yield;
  }
  iso_status st = ISO_ENOMEM;
  if (!res->x || !res->x_start || grow_history(&s) || !lo || !hi || !s.xs || !s.xc ||
      !s.shift || !s.obj || measure_scorer(&s, base) ||
      (rs->enabled && (!s.rob || !s.rob_x)))
    goto done;
  uint64_t stream = (uint64_t)opt->settings.seed;
  for (size_t i = 0; i < n; i++) {
    lo[i] = d->var[i].lo;
    hi[i] = d->var[i].hi;
    res->x_start[i] = d->var[i].start;
    s.shift[i] = (double)(splitmix(&stream) >> 11) * 0x1.0p-53; /* [0, 1) */
  }
  s.lo = lo;
  s.hi = hi;
  s.t0 = s.last_progress = now_seconds();
  nlopt_srand(opt->settings.seed);
  st = is_auto ? run_auto(&s) : run_nlopt(&s, alg);
  if (st)
    goto done;
  if (res->evaluations == 0) { /* stopped before the first evaluation */
    s.unit = 0;
    evaluate(&s, res->x_start, NULL);
  }
  res->wall_seconds = now_seconds() - s.t0;
  res->history_length = res->evaluations < s.hist_cap ? res->evaluations : s.hist_cap;
  /* Score the best point in full. */
  score_result(&s, alg, is_auto);
  st = ISO_OK;
done:
  free(lo);
  free(hi);
  free(s.xs);
  free(s.xc);
  free(s.shift);
  iso_objective_free(s.obj);
  iso_robust_free(s.rob);
  free(s.rob_x);
  iso_objective_free(s.mobj);
  iso_design_free(s.mdesign);
  if (st)
    iso_optimize_result_free(res);
  return st;
}
