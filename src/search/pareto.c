/*
 * pareto.c - the trade-off between a design's two objectives by the
 * epsilon-constraint method (isolayout/pareto.h; docs/optimizer.md "Two
 * objectives"; V. Chankong and Y. Y. Haimes, Multiobjective Decision
 * Making, 1983, ch. 4).
 *
 * With S the searched objective and L the limited one: anchor a = best S
 * alone, anchor b = best L alone, and between them the searches
 *   best S subject to L(x) no worse than eps_k,
 *   eps_k = L_a + (L_b - L_a) k / (n - 1),  k = 1 .. n - 2,
 * each a full iso_optimize() run on a copy of the design with one more
 * hard goal, the limit, written as the goal the objective measures:
 *   an environment value (grms, sway, ...)   value <= eps  (max = eps)
 *   decoupling                               share >= eps  (min_fraction)
 *   separation                               ratio >= eps  (min_ratio)
 *   a frequency, maximized / minimized       band [eps, inf) / [0, eps]
 * Both objectives are then measured at each point's layout by the goals'
 * own scoring (the objective's measure as a goal without a limit), so the
 * values are those optimize reports.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "design_int.h"
#include "isolayout/objective.h"
#include "isolayout/pareto.h"
#include "util_int.h"

int iso_pareto_can_limit(const iso_objective_spec *o)
{
  return o && o->kind == ISO_OBJ_MEASURE;
}

void iso_pareto_result_free(iso_pareto_result *res)
{
  if (!res)
    return;
  for (size_t i = 0; res->point && i < res->n_points; i++)
    free(res->point[i].x);
  free(res->point);
  memset(res, 0, sizeof *res);
}

/* a no worse than b in both objectives and better in one. */
static int dominates(const double a[2], const double b[2], const int maximize[2])
{
  int better = 0;
  for (int k = 0; k < 2; k++) {
    double da = maximize[k] ? a[k] : -a[k], db = maximize[k] ? b[k] : -b[k];
    if (da < db)
      return 0;
    better |= da > db;
  }
  return better;
}

size_t iso_pareto_mark_dominated(size_t n, const double (*v)[2], const int maximize[2],
                                 const int *valid, int *dominated)
{
  size_t count = 0;
  for (size_t i = 0; i < n; i++) {
    dominated[i] = 0;
    for (size_t j = 0; j < n && (!valid || valid[i]); j++)
      if (j != i && (!valid || valid[j]) && dominates(v[j], v[i], maximize)) {
        dominated[i] = 1;
        count++;
        break;
      }
  }
  return count;
}

/* The hard goal "objective o no worse than eps". */
static iso_goal limit_goal(const iso_objective_spec *o, double eps)
{
  iso_goal g = o->measure;
  g.weight = 1;
  g.hard = 1;
  switch (g.kind) {
  case ISO_GOAL_DECOUPLING:
    g.min_fraction = eps;
    break;
  case ISO_GOAL_SEPARATION:
    g.min_ratio = eps;
    break;
  case ISO_GOAL_TARGET: /* mode N's frequency: a band on that mode */
    g.kind = ISO_GOAL_BAND;
    g.modes = 1u << g.mode;
    g.dof = -1;
    /* fall through */
  case ISO_GOAL_BAND:
    g.min_hz = o->maximize ? eps : 0;
    g.max_hz = o->maximize ? HUGE_VAL : eps;
    break;
  default: /* an environment value: value <= max */
    g.max = eps;
    break;
  }
  return g;
}

/* Measures both objectives and the goals: a copy of the design whose goals
 * are its own followed by each measured objective as a goal. */
typedef struct scorer {
  iso_design *d;
  iso_objective *obj;
  size_t n_goal;       /* the design's own goals */
  const iso_objective_spec *spec[2];
} scorer;

static iso_status scorer_new(scorer *sc, const iso_model *base, const iso_design *d)
{
  memset(sc, 0, sizeof *sc);
  sc->n_goal = d->n_goal;
  if (d->n_goal + 2 > ISO_MAX_GOALS)
    return ISO_ERANGE;
  if (!(sc->d = iso_design_clone(d)))
    return ISO_ENOMEM;
  for (size_t k = 0; k < 2; k++) {
    sc->spec[k] = &d->objectives[k];
    if (sc->spec[k]->kind == ISO_OBJ_MEASURE) {
      iso_goal *g = &sc->d->goal[sc->d->n_goal++];
      *g = sc->spec[k]->measure;
      g->hard = 0;
    }
  }
  sc->d->n_objectives = 0;
  sc->d->objective.kind = ISO_OBJ_NONE;
  sc->obj = iso_objective_new(base, sc->d, 0);
  return sc->obj ? ISO_OK : ISO_ENOMEM;
}

static void scorer_free(scorer *sc)
{
  iso_objective_free(sc->obj);
  iso_design_free(sc->d);
}

/* Both objectives at x and whether every goal of the design is met. */
static void score_point(scorer *sc, iso_pareto_point *p)
{
  iso_objective_eval(sc->obj, p->x, NULL, NULL);
  const iso_evaluation *ev = iso_objective_last(sc->obj);
  p->value[0] = p->value[1] = NAN;
  p->satisfied = 0;
  if (ev->status != ISO_OK)
    return;
  double margin = INFINITY;
  int met = 1;
  for (size_t g = 0; g < sc->n_goal; g++) {
    met &= ev->goal[g].satisfied;
    if (-ev->goal[g].violation < margin)
      margin = -ev->goal[g].violation;
  }
  size_t next = sc->n_goal;
  for (size_t k = 0; k < 2; k++)
    p->value[k] = sc->spec[k]->kind == ISO_OBJ_MEASURE ? ev->goal[next++].value : margin;
  p->satisfied = met;
}

/* One full search of objective `searched` (with the limit when lim is not
 * NULL) into point p. */
static iso_status search_point(const iso_model *base, const iso_design *d, size_t searched,
                               const iso_goal *lim, const iso_optimize_options *opt,
                               iso_pareto_point *p)
{
  iso_design *c = iso_design_clone(d);
  if (!c)
    return ISO_ENOMEM;
  c->objective = d->objectives[searched];
  c->n_objectives = 1;
  c->objectives[0] = c->objective;
  if (lim)
    c->goal[c->n_goal++] = *lim;
  iso_optimize_result r;
  iso_status st = iso_optimize(base, c, opt, &r);
  iso_design_free(c);
  if (st != ISO_OK)
    return st;
  memcpy(p->x, r.x, r.n * sizeof *p->x);
  p->outcome = r.outcome;
  p->evaluations = r.evaluations;
  p->objective = r.objective;
  iso_optimize_result_free(&r);
  return ISO_OK;
}

static int stopped(const iso_optimize_options *opt) { return opt->stop && *opt->stop; }

/* The anchors, then the limited searches between them. */
static iso_status run_points(const iso_model *base, const iso_design *d, size_t n_points,
                             const iso_optimize_options *opt, scorer *sc,
                             iso_pareto_result *res)
{
  size_t L = res->limited, S = 1 - L;
  iso_pareto_point *a = &res->point[0], *b = &res->point[n_points - 1];
  iso_status st;
  a->anchor = (int)S + 1;
  b->anchor = (int)L + 1;
  if ((st = search_point(base, d, S, NULL, opt, a)) != ISO_OK)
    return st;
  score_point(sc, a);
  if (!stopped(opt)) {
    if ((st = search_point(base, d, L, NULL, opt, b)) != ISO_OK)
      return st;
    score_point(sc, b);
  }
  double la = a->value[L], lb = b->value[L];
  for (size_t k = 1; k + 1 < n_points; k++) {
    iso_pareto_point *p = &res->point[k];
    p->epsilon = la + (lb - la) * (double)k / (double)(n_points - 1);
    if (stopped(opt) || !isfinite(p->epsilon))
      continue; /* not searched: an interruption, or an anchor without a value */
    iso_goal lim = limit_goal(&d->objectives[L], p->epsilon);
    if ((st = search_point(base, d, S, &lim, opt, p)) != ISO_OK)
      return st;
    score_point(sc, p);
  }
  return ISO_OK;
}

/* A point takes part in the front when it meets every goal and both
 * objectives have a value there. */
static int on_front_candidate(const iso_pareto_point *p)
{
  return p->satisfied && isfinite(p->value[0]) && isfinite(p->value[1]);
}

/* Marks the dominated points and counts.  ISO_ENOMEM. */
static iso_status count_points(const iso_design *d, iso_pareto_result *res)
{
  size_t n = res->n_points;
  double(*v)[2] = malloc(n * sizeof *v);
  int *flags = calloc(2 * n, sizeof *flags); /* valid[n], then dominated[n] */
  int maximize[2] = {d->objectives[0].maximize, d->objectives[1].maximize};
  if (!v || !flags) {
    free(v);
    free(flags);
    return ISO_ENOMEM;
  }
  for (size_t i = 0; i < n; i++) {
    v[i][0] = res->point[i].value[0];
    v[i][1] = res->point[i].value[1];
    flags[i] = on_front_candidate(&res->point[i]);
  }
  iso_pareto_mark_dominated(n, (const double(*)[2])v, maximize, flags, flags + n);
  for (size_t i = 0; i < n; i++) {
    iso_pareto_point *p = &res->point[i];
    p->dominated = flags[n + i];
    res->evaluations += p->evaluations;
    if (!flags[i])
      res->n_unsatisfied++;
    else if (p->dominated)
      res->n_dominated++;
    else
      res->n_front++;
  }
  free(v);
  free(flags);
  return ISO_OK;
}

iso_status iso_pareto(const iso_model *base, const iso_design *d, size_t n_points,
                      const iso_optimize_options *opt, iso_pareto_result *res)
{
  if (res)
    memset(res, 0, sizeof *res);
  if (!base || !d || !opt || !res || d->n_objectives != 2 || n_points < 2 ||
      n_points > ISO_PARETO_MAX_POINTS || d->objectives[0].kind == ISO_OBJ_YIELD ||
      d->objectives[1].kind == ISO_OBJ_YIELD)
    return ISO_EINVAL;
  int can1 = iso_pareto_can_limit(&d->objectives[1]);
  if (!can1 && !iso_pareto_can_limit(&d->objectives[0]))
    return ISO_EINVAL;
  if (d->n_goal + 2 > ISO_MAX_GOALS)
    return ISO_ERANGE;
  res->limited = can1 ? 1 : 0;
  res->n = d->n_var;
  scorer sc;
  iso_status st = scorer_new(&sc, base, d);
  if (st == ISO_OK && !(res->point = calloc(n_points, sizeof *res->point)))
    st = ISO_ENOMEM;
  for (size_t i = 0; st == ISO_OK && i < n_points; i++) {
    res->point[i].epsilon = NAN;
    res->point[i].value[0] = res->point[i].value[1] = NAN;
    res->point[i].outcome = ISO_OPT_FAILED; /* until searched */
    if (!(res->point[i].x = calloc(d->n_var ? d->n_var : 1, sizeof(double))))
      st = ISO_ENOMEM;
    for (size_t v = 0; st == ISO_OK && v < d->n_var; v++)
      res->point[i].x[v] = d->var[v].start; /* a point not searched keeps the start */
  }
  res->n_points = res->point ? n_points : 0;
  double t0 = iso__now_seconds();
  if (st == ISO_OK)
    st = run_points(base, d, n_points, opt, &sc, res);
  scorer_free(&sc);
  if (st != ISO_OK) {
    iso_pareto_result_free(res);
    return st;
  }
  res->wall_seconds = iso__now_seconds() - t0;
  res->interrupted = stopped(opt);
  if ((st = count_points(d, res)) != ISO_OK)
    iso_pareto_result_free(res);
  return st;
}
