/*
 * discrete.c - the mixed search of parts and continuous variables
 * (isolayout/optimize.h iso_optimize(); docs/optimizer.md "Parts").
 *
 * A combination c (one part per discrete variable, c[k] an index into its
 * parts) fixes the model: iso_design_apply_parts() on a copy of the base.
 * The continuous variables are then searched on it (optimize.c, the
 * budget below), and combinations compare by the one rule of "best"
 * (optimize.c's top comment) applied to their results: a layout that
 * meets every hard goal beats one that does not; then one that meets every
 * goal; among those, one whose every goal item is the margin inside
 * (g <= -margin); then the objective's value (without an objective the
 * first such stays); among the others the smaller penalty.
 *
 * Few combinations (at most settings.max_combinations): every one, each
 * with max_evaluations / combinations evaluations (at least 1) and an equal
 * share of max_seconds.  Many: a relaxed search on max_evaluations / 2,
 * each discrete variable a continuous index t in [0, parts - 1] whose
 * fields interpolate linearly between its parts sorted by their
 * stiffness sum; t rounded to the nearest part; then a neighbourhood
 * search from there: each sweep tries one part up and one down in every
 * variable (a continuous search each, on the other half of the budget
 * shared as (max_evaluations / 2) / (1 + 2 * variables)), moves to the
 * best if it beats the current, and ends when no move does, the budget is
 * spent or the caller stops it.  Without continuous variables a
 * combination is one layout: its search is one evaluation.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "design_int.h"
#include "isolayout/optimize.h"
#include "optimize_int.h"

#define DEFAULT_MAX_COMBINATIONS 256

/* ---- the rule of "best" between two searches' results -------------------- */

static int hard_met(const iso_design *d, const iso_optimize_result *r)
{
  for (size_t g = 0; g < d->n_goal; g++)
    if (d->goal[g].hard && !(r->best.goal[g].violation <= 0))
      return 0;
  return 1;
}

static int inside(const iso_design *d, const iso_optimize_result *r)
{
  for (size_t g = 0; g < d->n_goal; g++)
    if (!(r->best.goal[g].violation <= -r->settings.margin))
      return 0;
  return 1;
}

/* Smaller is better; +inf when the objective could not be measured. */
static double score(const iso_design *d, const iso_optimize_result *r)
{
  double v = r->objective_value;
  if (d->objective.kind == ISO_OBJ_NONE)
    return 0;
  if (!isfinite(v))
    return INFINITY;
  return d->objective.maximize ? -v : v;
}

/* 1 when a beats b. */
static int beats(const iso_design *d, const iso_optimize_result *a, const iso_optimize_result *b)
{
  int oka = a->best.status == ISO_OK, okb = b->best.status == ISO_OK;
  if (oka != okb)
    return oka;
  int ha = hard_met(d, a), hb = hard_met(d, b);
  if (ha != hb)
    return ha;
  int sa = a->outcome == ISO_OPT_SATISFIED, sb = b->outcome == ISO_OPT_SATISFIED;
  if (sa != sb)
    return sa;
  if (sa) {
    int ia = inside(d, a), ib = inside(d, b);
    if (ia != ib)
      return ia;
    return score(d, a) < score(d, b);
  }
  return a->objective < b->objective;
}

/* ---- one combination --------------------------------------------------------- */

typedef struct mixed {
  const iso_model *base;
  const iso_design *d;
  const iso_optimize_options *opt;
  iso_optimize_result *best; /* the caller's result */
  int have;                  /* best holds a result */
  size_t *cur;               /* [n_disc] scratch */
  size_t used;               /* evaluations so far */
  double seconds;            /* the searches' wall time so far */
  size_t budget;
  double *hist, *hist_best;  /* the searches' histories, one after another */
  size_t hist_n, hist_cap;
  int nomem;
} mixed;

static void keep_history(mixed *x, const iso_optimize_result *r)
{
  if (x->hist_n + r->history_length > x->hist_cap) {
    size_t cap = 2 * (x->hist_n + r->history_length) + 64;
    double *h = realloc(x->hist, cap * sizeof *h);
    if (!h) {
      x->nomem = 1;
      return;
    }
    x->hist = h;
    double *hb = realloc(x->hist_best, cap * sizeof *hb);
    if (!hb) {
      x->nomem = 1;
      return;
    }
    x->hist_best = hb;
    x->hist_cap = cap;
  }
  for (size_t i = 0; i < r->history_length; i++) {
    double v = r->history[i];
    double prev = x->hist_n ? x->hist_best[x->hist_n - 1] : INFINITY;
    x->hist[x->hist_n] = v;
    x->hist_best[x->hist_n++] = v < prev ? v : prev;
  }
}

/* The continuous search on combination c with budget evals and seconds;
 * the result replaces best when it beats it.  OUT: *won.  ISO_OK or the
 * search's failure. */
static iso_status try_combination(mixed *x, const size_t *c, size_t evals, double seconds,
                                  int *won)
{
  *won = 0;
  iso_model *m = iso_model_clone(x->base);
  if (!m)
    return ISO_ENOMEM;
  iso_status st = iso_design_apply_parts(x->d, c, m);
  if (st) {
    iso_model_free(m);
    return st;
  }
  iso_optimize_options o = *x->opt;
  o.settings.max_evaluations = evals ? evals : 1;
  o.settings.max_seconds = seconds;
  iso_optimize_result r;
  st = iso__optimize_continuous(m, x->d, &o, &r);
  iso_model_free(m);
  if (st)
    return st;
  x->used += r.evaluations;
  x->seconds += r.wall_seconds;
  x->best->combinations_searched++;
  keep_history(x, &r);
  if (!x->have || beats(x->d, &r, x->best)) {
    size_t *choice = x->best->choice;
    iso_optimize_result keep = *x->best;
    *x->best = r;
    x->best->choice = choice;
    memcpy(choice, c, x->d->n_disc * sizeof *choice);
    /* the mixed search's own counts stay */
    x->best->n_discrete = keep.n_discrete;
    x->best->combinations = keep.combinations;
    x->best->combinations_searched = keep.combinations_searched;
    x->best->evaluations_per_combination = keep.evaluations_per_combination;
    x->best->relaxed = keep.relaxed;
    x->best->relaxed_evaluations = keep.relaxed_evaluations;
    x->best->interrupted |= keep.interrupted;
    keep.choice = NULL;
    if (x->have)
      iso_optimize_result_free(&keep);
    x->have = 1;
    *won = 1;
  } else {
    iso_optimize_result_free(&r);
  }
  return ISO_OK;
}

static int stopped(const mixed *x)
{
  return (x->opt->stop && *x->opt->stop) || x->best->interrupted;
}

/* ---- every combination --------------------------------------------------- */

static iso_status enumerate(mixed *x, size_t n_comb)
{
  const iso_design *d = x->d;
  size_t per = d->n_var ? x->budget / n_comb : 1;
  double secs = x->opt->settings.max_seconds > 0 ? x->opt->settings.max_seconds / (double)n_comb
                                                 : 0;
  x->best->evaluations_per_combination = per ? per : 1;
  memset(x->cur, 0, d->n_disc * sizeof *x->cur);
  for (size_t i = 0; i < n_comb && !stopped(x); i++) {
    int won;
    iso_status st = try_combination(x, x->cur, per, secs, &won);
    if (st)
      return st;
    for (size_t k = d->n_disc; k-- > 0;) { /* the next combination, the last variable fastest */
      if (++x->cur[k] < d->disc[k].n_parts)
        break;
      x->cur[k] = 0;
    }
  }
  return ISO_OK;
}

/* ---- many combinations: relax, round, neighbourhood ----------------------- */

typedef struct sort_key {
  double key;
  size_t part;
} sort_key;

static int cmp_key(const void *a, const void *b)
{
  const sort_key *p = a, *q = b;
  if (p->key != q->key)
    return p->key < q->key ? -1 : 1;
  return p->part < q->part ? -1 : p->part > q->part;
}

/* A copy of d whose parts lists are sorted by stiffness sum and whose
 * discrete variables are also continuous indices (relax). */
static iso_design *relaxed_design(const iso_design *d)
{
  iso_design *r = iso_design_clone(d);
  if (!r)
    return NULL;
  size_t n = r->n_var + r->n_disc;
  iso_var_int *v = realloc(r->var, n * sizeof *v);
  if (!v)
    goto fail;
  r->var = v;
  iso_variable *pub = realloc(r->pub, n * sizeof *pub);
  if (!pub)
    goto fail;
  r->pub = pub;
  for (size_t k = 0; k < r->n_disc; k++) {
    iso_disc_int *dk = &r->disc[k];
    sort_key *keys = malloc(dk->n_parts * sizeof *keys);
    if (!keys)
      goto fail;
    for (size_t i = 0; i < dk->n_parts; i++) {
      const iso_part *p = &r->part[dk->parts[i]];
      keys[i] = (sort_key){p->stiffness[0] + p->stiffness[1] + p->stiffness[2], dk->parts[i]};
    }
    qsort(keys, dk->n_parts, sizeof *keys, cmp_key);
    size_t start = dk->parts[dk->start];
    for (size_t i = 0; i < dk->n_parts; i++) {
      dk->parts[i] = keys[i].part;
      if (keys[i].part == start)
        dk->start = i;
    }
    free(keys);
    iso_var_int *w = &r->var[r->n_var];
    memset(w, 0, sizeof *w);
    if (!(w->name = malloc(strlen(dk->name) + 1)))
      goto fail;
    strcpy(w->name, dk->name);
    r->n_var++;
    w->relax = k + 1;
    w->lo = 0;
    w->hi = dk->n_parts > 1 ? (double)(dk->n_parts - 1) : 1;
    w->start = (double)dk->start;
  }
  for (size_t i = 0; i < r->n_var; i++)
    r->pub[i] = (iso_variable){r->var[i].name, r->var[i].n_links, r->var[i].links,
                               r->var[i].lo,   r->var[i].hi,      r->var[i].start};
  return r;
fail:
  iso_design_free(r);
  return NULL;
}

/* The relaxed search; OUT: start, the nearest parts (indices into d's own
 * lists) of its best point. */
static iso_status relaxed_start(mixed *x, size_t evals, size_t *start)
{
  const iso_design *d = x->d;
  iso_design *r = relaxed_design(d);
  if (!r)
    return ISO_ENOMEM;
  iso_optimize_options o = *x->opt;
  o.settings.max_evaluations = evals ? evals : 1;
  if (o.settings.max_seconds > 0)
    o.settings.max_seconds /= 2;
  iso_optimize_result res;
  iso_status st = iso__optimize_continuous(x->base, r, &o, &res);
  if (st) {
    iso_design_free(r);
    return st;
  }
  x->used += res.evaluations;
  x->seconds += res.wall_seconds;
  x->best->relaxed_evaluations = res.evaluations;
  x->best->interrupted = res.interrupted;
  keep_history(x, &res);
  for (size_t k = 0; k < d->n_disc; k++) {
    double t = res.x[d->n_var + k];
    size_t i = (size_t)floor(t + 0.5), cat = r->disc[k].parts[i < r->disc[k].n_parts ? i : 0];
    for (size_t j = 0; j < d->disc[k].n_parts; j++)
      if (d->disc[k].parts[j] == cat)
        start[k] = j;
  }
  iso_optimize_result_free(&res);
  iso_design_free(r);
  return ISO_OK;
}

/* Neighbours in the stiffness order: sorted[k][i] the list index of the
 * i-th stiffest-but-one...: the position of each list index in it. */
static iso_status neighbourhood(mixed *x, size_t *c)
{
  const iso_design *d = x->d;
  iso_design *r = relaxed_design(d); /* only for its sorted lists */
  if (!r)
    return ISO_ENOMEM;
  size_t per = d->n_var ? (x->budget / 2) / (1 + 2 * d->n_disc) : 1;
  double secs = x->opt->settings.max_seconds > 0
                    ? x->opt->settings.max_seconds / 2 / (double)(1 + 2 * d->n_disc)
                    : 0;
  x->best->evaluations_per_combination = per ? per : 1;
  int won;
  iso_status st = try_combination(x, c, per, secs, &won);
  size_t *trial = malloc(d->n_disc * sizeof *trial), *next = malloc(d->n_disc * sizeof *next);
  if (!trial || !next)
    st = ISO_ENOMEM;
  for (int moved = 1; !st && moved && x->used < x->budget && !stopped(x);) {
    moved = 0;
    memcpy(next, c, d->n_disc * sizeof *next);
    for (size_t k = 0; !st && k < d->n_disc && x->used < x->budget; k++) {
      const iso_disc_int *rk = &r->disc[k];
      size_t pos = 0;
      for (size_t i = 0; i < rk->n_parts; i++)
        if (rk->parts[i] == d->disc[k].parts[c[k]])
          pos = i;
      for (int dir = -1; dir <= 1 && !st; dir += 2) {
        if ((dir < 0 && pos == 0) || (dir > 0 && pos + 1 >= rk->n_parts))
          continue;
        if (x->used + x->best->evaluations_per_combination > x->budget || stopped(x))
          break; /* no room for another search */
        memcpy(trial, c, d->n_disc * sizeof *trial);
        for (size_t j = 0; j < d->disc[k].n_parts; j++)
          if (d->disc[k].parts[j] == rk->parts[dir < 0 ? pos - 1 : pos + 1])
            trial[k] = j;
        st = try_combination(x, trial, per, secs, &won);
        if (won) {
          memcpy(next, trial, d->n_disc * sizeof *next);
          moved = 1;
        }
      }
    }
    memcpy(c, next, d->n_disc * sizeof *c);
  }
  free(trial);
  free(next);
  iso_design_free(r);
  return st;
}

/* ---- the entry point ------------------------------------------------------ */

iso_status iso_optimize(const iso_model *base, const iso_design *d,
                        const iso_optimize_options *opt, iso_optimize_result *res)
{
  if (!d->n_disc)
    return iso__optimize_continuous(base, d, opt, res);
  memset(res, 0, sizeof *res);
  size_t n_comb = iso_design_combinations(d);
  size_t max_comb = opt->settings.max_combinations ? opt->settings.max_combinations
                                                   : DEFAULT_MAX_COMBINATIONS;
  mixed x = {base, d, opt, res, 0, NULL, 0, 0, 0, NULL, NULL, 0, 0, 0};
  x.budget = opt->settings.max_evaluations ? opt->settings.max_evaluations : 20000;
  x.cur = calloc(d->n_disc, sizeof *x.cur);
  res->choice = calloc(d->n_disc, sizeof *res->choice);
  iso_status st = ISO_ENOMEM;
  if (!x.cur || !res->choice)
    goto done;
  res->n_discrete = d->n_disc;
  res->combinations = n_comb;
  if (n_comb <= max_comb) {
    st = enumerate(&x, n_comb);
  } else {
    res->relaxed = 1;
    st = relaxed_start(&x, x.budget / 2, x.cur);
    if (!st)
      st = neighbourhood(&x, x.cur);
  }
  if (!st && x.nomem)
    st = ISO_ENOMEM;
  if (st || !x.have)
    goto done;
  /* The whole search's counts, budget and history. */
  res->evaluations = x.used;
  iso_optimizer_settings used = opt->settings; /* with the searches' algorithm name */
  memcpy(used.algorithm, res->settings.algorithm, sizeof used.algorithm);
  res->settings = used;
  free(res->history);
  free(res->history_best);
  res->history = x.hist;
  res->history_best = x.hist_best;
  res->history_length = x.hist_n;
  x.hist = x.hist_best = NULL;
  res->interrupted = opt->stop && *opt->stop;
  res->wall_seconds = x.seconds;
  snprintf(res->ending, sizeof res->ending, "%s",
           res->interrupted ? "interrupted"
           : res->relaxed   ? "the neighbourhood search found no better part"
           : res->combinations_searched == n_comb ? "every combination of parts searched"
                                                  : "stopped");
  snprintf(res->message, sizeof res->message,
           "%s after %zu evaluations%s (parts: %zu combination%s searched of %zu, %s; "
           "auto within each)",
           iso_opt_outcome_name(res->outcome), res->evaluations,
           res->interrupted ? ", interrupted" : "", res->combinations_searched,
           res->combinations_searched == 1 ? "" : "s", n_comb,
           res->relaxed ? "relaxed search + neighbourhood" : "every one");
  free(x.cur);
  return ISO_OK;
done:
  free(x.cur);
  free(x.hist);
  free(x.hist_best);
  size_t *choice = res->choice;
  if (x.have)
    iso_optimize_result_free(res);
  else
    free(choice);
  memset(res, 0, sizeof *res);
  return st ? st : ISO_ENOMEM;
}
