/*
 * optimize.c - the design search (see isolayout/optimize.h): its public
 * entry points, the driver of a named NLopt algorithm (every NLopt
 * algorithm in the unit cube, hard goals or, with an objective, every goal
 * as constraints where it takes them) and the scoring of the result.  auto
 * is in optimize_auto.c, the evaluation wrapper and the rule of "best" in
 * optimize_eval.c (optimize_int.h lists the rooms).
 */
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <nlopt.h>

#include "design_int.h"
#include "optimize_int.h"
#include "isolayout/robust.h"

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

/* LD_MMA under a gradient-based outer algorithm (LD_AUGLAG, GD_MLSL...),
 * LN_BOBYQA otherwise. */
static nlopt_algorithm default_local(const char *name)
{
  return name[1] == 'D' ? NLOPT_LD_MMA : NLOPT_LN_BOBYQA;
}

static int takes_constraints(const char *name, size_t n);

/* The local optimizer of G_MLSL and AUGLAG (the settings' local_algorithm,
 * or default_local()), into *local for the caller to destroy. */
static iso_status set_local(iso__search *s, nlopt_opt o, const char *name, nlopt_opt *local)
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
    nlopt_set_maxeval(*local, iso__opt_clamp_int(s->budget / 10 > 100 ? s->budget / 10 : 100));
    nlopt_set_local_optimizer(o, *local);
  }
  return ISO_OK;
}

/* Hard goals as constraints where the algorithm takes them; with an
 * objective every goal is one, and the algorithm sees the score.  hc holds
 * n_goal + 1 contexts, the last for the yield constraint. */
static void add_constraints(iso__search *s, nlopt_opt o, const char *name, iso__hard_ctx *hc)
{
  size_t n = s->n;
  if (s->spec) {
    s->mode = ISO__MODE_SCORE;
    s->constrained = takes_constraints(name, n);
    nlopt_set_stopval(o, -HUGE_VAL);
  }
  for (size_t g = 0; g < s->d->n_goal; g++) {
    if (!s->d->goal[g].hard && !(s->spec && s->constrained))
      continue;
    hc[g] = (iso__hard_ctx){s, g};
    if (nlopt_add_inequality_constraint(o, iso__opt_nlopt_constraint, &hc[g], 0.0) !=
        NLOPT_SUCCESS) {
      nlopt_remove_inequality_constraints(o);
      break;
    }
  }
  /* The yield constraint likewise, where the algorithm takes constraints. */
  if (s->min_yield > 0 && takes_constraints(name, n)) {
    size_t g = s->d->n_goal;
    hc[g] = (iso__hard_ctx){s, g};
    s->yield_constraint =
        nlopt_add_inequality_constraint(o, iso__opt_nlopt_constraint, &hc[g], 0.0) == NLOPT_SUCCESS;
  }
}

static iso_status run_nlopt(iso__search *s, const char *name)
{
  size_t n = s->n;
  nlopt_algorithm alg = nlopt_algorithm_from_string(name);
  if ((int)alg < 0)
    return ISO_EINVAL;
  nlopt_opt o = nlopt_create(alg, (unsigned)n), local = NULL;
  iso__hard_ctx *hc = calloc(s->d->n_goal + 1, sizeof *hc);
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
  nlopt_set_min_objective(o, iso__opt_nlopt_objective, s);
  nlopt_set_maxeval(o, iso__opt_clamp_int(s->budget));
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
  int ok =
      nlopt_add_inequality_constraint(o, iso__opt_nlopt_constraint, NULL, 0.0) == NLOPT_SUCCESS;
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
static int measure_scorer(iso__search *s, const iso_model *base)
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

static void ending_text(const iso__search *s, int is_auto)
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
    snprintf(r->ending, sizeof r->ending, "no improvement in %zu local runs in a row",
             s->stall_limit);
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
static void score_result(iso__search *s, const char *alg, int is_auto)
{
  const iso_design *d = s->d;
  const iso_objective_spec *spec = s->spec;
  iso_optimize_result *res = s->res;
  iso_objective_eval(s->obj, res->x, NULL, &res->best);
  res->best.objective = res->objective = iso__opt_full_objective(d, &res->best);
  int yield_met = 1;
  if (s->rob) {
    res->has_robust = 1;
    res->robust = *iso__opt_robust_at(s, res->x, &res->best);
    double gy = iso__opt_yield_violation(s, &res->robust);
    res->best.objective = res->objective += iso__opt_yield_penalty(gy, 0);
    yield_met = !(gy > 0);
  }
  if (spec)
    res->objective_value = iso__opt_measure_value(s, res->x, &res->best);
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
  iso__opt_progress(s, 1);
}

/* The bounds, the start point and auto's rotation of the Halton sample
 * (drawn from the seed); lo and hi become s->lo and s->hi. */
static void set_bounds(iso__search *s, double *lo, double *hi)
{
  uint64_t stream = (uint64_t)s->opt->settings.seed;
  for (size_t i = 0; i < s->n; i++) {
    lo[i] = s->d->var[i].lo;
    hi[i] = s->d->var[i].hi;
    s->res->x_start[i] = s->d->var[i].start;
    s->shift[i] = (double)(splitmix(&stream) >> 11) * 0x1.0p-53; /* [0, 1) */
  }
  s->lo = lo;
  s->hi = hi;
}

/* What the search allocated for itself (not the result's arrays). */
static void search_free(iso__search *s)
{
  free(s->xs);
  free(s->xc);
  free(s->shift);
  iso_objective_free(s->obj);
  iso_robust_free(s->rob);
  free(s->rob_x);
  iso_objective_free(s->mobj);
  iso_design_free(s->mdesign);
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
  iso__search s = {0};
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
  if (!res->x || !res->x_start || iso__opt_grow_history(&s) || !lo || !hi || !s.xs || !s.xc ||
      !s.shift || !s.obj || measure_scorer(&s, base) ||
      (rs->enabled && (!s.rob || !s.rob_x)))
    goto done;
  set_bounds(&s, lo, hi);
  s.t0 = s.last_progress = iso__opt_now();
  nlopt_srand(opt->settings.seed);
  st = is_auto ? iso__opt_run_auto(&s) : run_nlopt(&s, alg);
  if (st)
    goto done;
  if (res->evaluations == 0) { /* stopped before the first evaluation */
    s.unit = 0;
    iso__opt_evaluate(&s, res->x_start, NULL);
  }
  res->wall_seconds = iso__opt_now() - s.t0;
  res->history_length = res->evaluations < s.hist_cap ? res->evaluations : s.hist_cap;
  /* Score the best point in full. */
  score_result(&s, alg, is_auto);
  st = ISO_OK;
done:
  free(lo);
  free(hi);
  search_free(&s);
  if (st)
    iso_optimize_result_free(res);
  return st;
}
