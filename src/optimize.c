/*
 * optimize.c - the design search (see isolayout/optimize.h).
 *
 * Every evaluation goes through one wrapper that counts it, keeps the best
 * point, records the history, enforces the evaluation and time budgets and
 * the caller's stop flag (nlopt_force_stop), and reports progress.  The
 * search strategies only decide where to evaluate.
 */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <nlopt.h>

#include "design_int.h"
#include "isolayout/optimize.h"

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
} search;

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
  if (grad && s->unit)
    for (size_t i = 0; i < s->n; i++)
      grad[i] *= s->hi[i] - s->lo[i];
  iso_optimize_result *r = s->res;
  size_t e = r->evaluations++;
  if (e == 0 || full < r->objective ||
      (full == r->objective && ev->n_satisfied > s->best_sat)) {
    r->objective = full;
    memcpy(r->x, x, s->n * sizeof *x);
    s->best_sat = ev->n_satisfied;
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
  double c = iso_objective_constraint(s->obj, h->goal, s->xc, grad);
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

/* One bounded LN_BOBYQA polish from u0 (unit cube), at most maxeval. */
static int polish(search *s, double *u, size_t maxeval, double step)
{
  size_t n = s->n;
  nlopt_opt o = nlopt_create(NLOPT_LN_BOBYQA, (unsigned)n);
  if (!o)
    return -1;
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
  nlopt_set_stopval(o, 0.0);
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
  nlopt_destroy(o);
  return 0;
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
          uk[i] = halton(round * samples + k, base[i]);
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
    }
    if (k < have && !s->stopping && r->objective > 0)
      break; /* the budget is too small for another polish */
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

static iso_status run_nlopt(search *s, const char *name)
{
  size_t n = s->n;
  nlopt_algorithm alg = nlopt_algorithm_from_string(name);
  if ((int)alg < 0)
    return ISO_EINVAL;
  nlopt_opt o = nlopt_create(alg, (unsigned)n), local = NULL;
  hard_ctx *hc = calloc(s->d->n_goal, sizeof *hc);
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
  const char *lname = s->opt->settings.local_algorithm;
  if (!strncmp(name, "G_MLSL", 6) || !strncmp(name, "AUGLAG", 6)) {
    nlopt_algorithm la =
        lname[0] ? nlopt_algorithm_from_string(lname) : default_local(name);
    if ((int)la < 0) {
      st = ISO_EINVAL;
      goto done;
    }
    local = nlopt_create(la, (unsigned)n);
    if (!local) {
      st = ISO_ENOMEM;
      goto done;
    }
    nlopt_set_xtol_rel(local, 1e-8);
    nlopt_set_ftol_abs(local, 1e-14);
    nlopt_set_maxeval(local, clamp_int(s->budget / 10 > 100 ? s->budget / 10 : 100));
    nlopt_set_local_optimizer(o, local);
  }
  /* Hard goals as constraints where the algorithm takes them. */
  for (size_t g = 0; g < s->d->n_goal; g++) {
    if (!s->d->goal[g].hard)
      continue;
    hc[g] = (hard_ctx){s, g};
    if (nlopt_add_inequality_constraint(o, nlopt_constraint, &hc[g], 0.0) != NLOPT_SUCCESS) {
      nlopt_remove_inequality_constraints(o);
      break;
    }
  }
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
  memset(res, 0, sizeof *res);
}

iso_status iso_optimize(const iso_model *base, const iso_design *d,
                        const iso_optimize_options *opt, iso_optimize_result *res)
{
  memset(res, 0, sizeof *res);
  const char *alg = opt->settings.algorithm;
  int is_auto = alg[0] == '\0' || strcmp(alg, "auto") == 0;
  if (!is_auto && algorithm_unknown(alg))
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
  s.budget = opt->settings.max_evaluations ? opt->settings.max_evaluations : 20000;
  res->n = n;
  res->x = calloc(n, sizeof *res->x);
  res->x_start = malloc(n * sizeof *res->x_start);
  double *lo = malloc(n * sizeof *lo), *hi = malloc(n * sizeof *hi);
  s.xs = malloc(n * sizeof *s.xs);
  s.xc = malloc(n * sizeof *s.xc);
  s.obj = iso_objective_new(base, d, hard_c);
  iso_status st = ISO_ENOMEM;
  if (!res->x || !res->x_start || grow_history(&s) || !lo || !hi ||
      !s.xs || !s.xc || !s.obj)
    goto done;
  for (size_t i = 0; i < n; i++) {
    lo[i] = d->var[i].lo;
    hi[i] = d->var[i].hi;
    res->x_start[i] = d->var[i].start;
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
  iso_objective_eval(s.obj, res->x, NULL, &res->best);
  res->best.objective = res->objective = full_objective(d, &res->best);
  if (res->best.status != ISO_OK)
    res->outcome = ISO_OPT_FAILED;
  else if (res->best.n_satisfied == d->n_goal)
    res->outcome = ISO_OPT_SATISFIED;
  else
    res->outcome = ISO_OPT_UNSATISFIED;
  snprintf(res->message, sizeof res->message, "%s after %zu evaluations%s (%s)",
           iso_opt_outcome_name(res->outcome), res->evaluations,
           res->interrupted ? ", interrupted" : "",
           is_auto ? "auto: Halton sample + LN_BOBYQA polish" : alg);
  progress(&s, 1);
  st = ISO_OK;
done:
  free(lo);
  free(hi);
  free(s.xs);
  free(s.xc);
  iso_objective_free(s.obj);
  if (st)
    iso_optimize_result_free(res);
  return st;
}
