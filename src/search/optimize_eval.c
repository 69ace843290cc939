/*
 * optimize_eval.c - the design search's one evaluation wrapper (see
 * optimize_int.h for the rooms of the search).
 *
 * Every evaluation goes through iso__opt_evaluate(), which counts it, keeps
 * the best point, records the history, enforces the evaluation and time
 * budgets and the caller's stop flag (nlopt_force_stop), and reports
 * progress.  The search strategies only decide where to evaluate, and which
 * function of the evaluation the algorithm sees (the mode):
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
 *
 * Also here: the NLopt callbacks (objective and constraints, in the unit
 * cube) and one bounded local NLopt run, which every stage of auto uses.
 */
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <nlopt.h>

#include "design_int.h"
#include "optimize_int.h"
#include "isolayout/robust.h"

double iso__opt_now(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int out_of_budget(iso__search *s)
{
  if (s->opt->stop && *s->opt->stop) {
    s->res->interrupted = 1;
    return 1;
  }
  if (s->res->evaluations >= s->budget)
    return 1;
  double ms = s->opt->settings.max_seconds;
  return ms > 0 && iso__opt_now() - s->t0 >= ms;
}

void iso__opt_progress(iso__search *s, int force)
{
  if (!s->opt->progress)
    return;
  double t = iso__opt_now();
  if (!force && t - s->last_progress < s->opt->progress_interval)
    return;
  s->last_progress = t;
  iso_progress p = {s->res->evaluations, s->res->objective, s->best_sat,
                    s->d->n_goal, t - s->t0};
  s->opt->progress(&p, s->opt->user);
}

/* The objective with hard goals as weighted penalties, whatever the
 * algorithm saw: what "best" and the history mean. */
double iso__opt_full_objective(const iso_design *d, const iso_evaluation *ev)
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
int iso__opt_grow_history(iso__search *s)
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
static double unscale(const iso__search *s, size_t i, double u)
{
  double x = s->lo[i] + u * (s->hi[i] - s->lo[i]);
  return x < s->lo[i] ? s->lo[i] : x > s->hi[i] ? s->hi[i] : x;
}

/* The shifted penalty (see the top): every goal's worst item moved by the
 * margin. */
static double shifted_penalty(const iso__search *s, const iso_evaluation *ev)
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
const iso_robust_result *iso__opt_robust_at(iso__search *s, const double *x,
                                            const iso_evaluation *ev)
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
double iso__opt_yield_violation(const iso__search *s, const iso_robust_result *rr)
{
  return s->min_yield > 0 && rr ? s->min_yield - rr->smoothed : -INFINITY;
}

/* Its penalty, weighted as a hard goal's: ISO_HARD_WEIGHT max(0, g + shift)^2. */
double iso__opt_yield_penalty(double g, double shift)
{
  double v = g + shift;
  return v > 0 ? ISO_HARD_WEIGHT * v * v : 0.0;
}

static double floor_freq(double f) { return f > ISO_FREQ_FLOOR_HZ ? f : ISO_FREQ_FLOOR_HZ; }

/* The objective's value at x (ev: its scoring); NAN when it has none. */
double iso__opt_measure_value(iso__search *s, const double *x, const iso_evaluation *ev)
{
  const iso_objective_spec *o = s->spec;
  if (ev->status != ISO_OK)
    return NAN;
  if (o->kind == ISO_OBJ_YIELD)
    return iso__opt_robust_at(s, x, ev)->smoothed;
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
static double score_of(const iso__search *s, double value, double inside)
{
  if (!s->spec)
    return inside;
  if (!isfinite(value))
    return value == -INFINITY && !s->spec->maximize ? -INFINITY : INFINITY;
  return s->spec->maximize ? -value : value;
}

/* The one rule of "best" (see the top). */
static int better(const iso__search *s, double viol, double hard, double inside, double score,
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
double iso__opt_evaluate(iso__search *s, const double *xin, double *grad)
{
  const double *x = xin;
  if (s->unit) {
    for (size_t i = 0; i < s->n; i++)
      s->xs[i] = unscale(s, i, xin[i]);
    x = s->xs;
  }
  double f = iso_objective_eval(s->obj, x, grad, NULL);
  const iso_evaluation *ev = iso_objective_last(s->obj);
  double full = iso__opt_full_objective(s->d, ev);
  double hard = hard_violation(s->d, ev);
  double value = s->spec ? iso__opt_measure_value(s, x, ev) : NAN;
  double inside = shifted_penalty(s, ev);
  if (s->min_yield > 0) {
    /* the yield constraint counts as a hard goal: in the violation, the
     * hard part and the shifted penalty; in f unless NLopt takes it */
    double gy = iso__opt_yield_violation(s, iso__opt_robust_at(s, x, ev));
    double py = iso__opt_yield_penalty(gy, 0);
    full += py;
    hard += gy > 0 ? py + DBL_MIN : 0;
    inside += iso__opt_yield_penalty(gy, s->margin);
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
  if (e >= s->hist_cap && iso__opt_grow_history(s))
    s->hist_lost = 1;
  if (e < s->hist_cap) {
    r->history[e] = full;
    r->history_best[e] = r->objective;
  }
  iso__opt_progress(s, 0);
  if (out_of_budget(s)) {
    s->stopping = 1;
    if (s->running)
      nlopt_force_stop(s->running);
  }
  if (s->mode == ISO__MODE_SHIFTED)
    return inside;
  if (s->mode == ISO__MODE_SCORE) {
    double sc = isfinite(score) ? score : 1e300;
    return s->constrained ? sc : sc + 1e4 * inside;
  }
  return f;
}

double iso__opt_nlopt_objective(unsigned n, const double *x, double *grad, void *data)
{
  (void)n;
  return iso__opt_evaluate(data, x, grad);
}

double iso__opt_nlopt_constraint(unsigned n, const double *u, double *grad, void *data)
{
  (void)n;
  iso__hard_ctx *h = data;
  iso__search *s = h->s;
  for (size_t i = 0; i < s->n; i++)
    s->xc[i] = unscale(s, i, u[i]);
  double c;
  if (h->goal == s->d->n_goal) { /* the yield constraint (no gradient) */
    iso_objective_eval(s->obj, s->xc, NULL, NULL);
    c = iso__opt_yield_violation(s, iso__opt_robust_at(s, s->xc, iso_objective_last(s->obj)));
    if (grad)
      memset(grad, 0, s->n * sizeof *grad);
  } else {
    c = iso_objective_constraint(s->obj, h->goal, s->xc, grad);
  }
  if (s->mode == ISO__MODE_SCORE)
    c += s->margin; /* the objective's search keeps every goal this far inside */
  if (grad)
    for (size_t i = 0; i < s->n; i++)
      grad[i] *= s->hi[i] - s->lo[i];
  return c;
}

/* NLopt counts evaluations in an int; our own wrapper enforces the rest. */
int iso__opt_clamp_int(size_t v) { return v > (size_t)INT_MAX ? INT_MAX : (int)v; }

/* One bounded local run from u (unit cube), at most maxeval: LN_BOBYQA on
 * the current mode's function (stopping at 0), or with goals LN_COBYLA
 * under every goal as a constraint (the objective's phase), or alg (the
 * objective phase's subplex run) when it is not NLOPT_NUM_ALGORITHMS. */
int iso__opt_polish(iso__search *s, nlopt_algorithm alg, double *u, size_t maxeval,
                    double step)
{
  size_t n = s->n;
  int cobyla = s->mode == ISO__MODE_SCORE && s->constrained;
  if (alg == NLOPT_NUM_ALGORITHMS)
    alg = cobyla ? NLOPT_LN_COBYLA : NLOPT_LN_BOBYQA;
  nlopt_opt o = nlopt_create(alg, (unsigned)n);
  if (!o)
    return -1;
  iso__hard_ctx *hc = NULL;
  if (cobyla) {
    hc = calloc(s->d->n_goal + 1, sizeof *hc);
    if (!hc) {
      nlopt_destroy(o);
      return -1;
    }
    /* every goal, and the yield constraint as goal index n_goal */
    size_t ng = s->d->n_goal + (s->min_yield > 0);
    for (size_t g = 0; g < ng; g++) {
      hc[g] = (iso__hard_ctx){s, g};
      nlopt_add_inequality_constraint(o, iso__opt_nlopt_constraint, &hc[g], 0.0);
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
  nlopt_set_min_objective(o, iso__opt_nlopt_objective, s);
  nlopt_set_stopval(o, s->mode == ISO__MODE_SCORE ? -HUGE_VAL : 0.0);
  nlopt_set_maxeval(o, iso__opt_clamp_int(maxeval));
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

/* The unit-cube point of the best layout. */
void iso__opt_best_unit(const iso__search *s, double *u)
{
  for (size_t i = 0; i < s->n; i++)
    u[i] = (s->res->x[i] - s->lo[i]) / (s->hi[i] - s->lo[i]);
}
