/*
 * discrete.c - the mixed search of parts and continuous variables
 * (isolayout/optimize.h iso_optimize(); docs/optimizer.md "Parts").
 *
 * A combination c (one part per discrete variable, c[k] an index into its
 * parts) fixes the model: iso_design_apply_parts() on a copy of the base.
 * The continuous variables are then searched on it (optimize.c, the
 * budget below), and combinations compare by the one rule of "best"
 * (optimize_eval.c's top comment) applied to their results: a layout that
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
 * stiffness sum; then a neighbourhood search on the other half of the
 * budget, a continuous search for each combination tried, with (max_evaluations
 * / 2) / (1 + 2 * variables) evaluations, and none tried twice:
 *   - descents from the corners of the relaxed point's cell (t rounded to
 *     the nearest parts first, then the others nearest first): each sweep
 *     tries one part down and one up in every variable, moves to the best
 *     if it beats the current; when none does, the wider moves (two parts
 *     in one variable, one in each of two variables); back to the one-step
 *     moves after a move, the descent's end when neither set finds one;
 *   - then, with budget left, the combinations nearest t (|t - c|_1 in
 *     the stiffness order, at most 65536 of them considered) not tried
 *     yet, each a start of a descent when it beats the best;
 * until the budget is spent or the caller stops it.  On 40 seeded random
 * catalogs (tests/test_parts_relaxed.c: 216 combinations, 100
 * evaluations) this finds the exact best in 27, against 12 for the single
 * one-step descent from the rounded point.  Without continuous variables
 * a combination is one layout: its search is one evaluation.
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

/* The relaxed search; OUT: t[n_disc], its best point's continuous index
 * of each discrete variable (a position in the stiffness order). */
static iso_status relaxed_start(mixed *x, size_t evals, double *t)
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
  for (size_t k = 0; k < d->n_disc; k++)
    t[k] = res.x[d->n_var + k];
  iso_optimize_result_free(&res);
  iso_design_free(r);
  return ISO_OK;
}

/* The local search's state: combinations as positions in each variable's
 * stiffness order (r's sorted lists), and the ones searched so far: none
 * is searched twice, as one searched once has been compared with the best
 * already and the best only gets better. */
typedef struct local {
  mixed *x;
  iso_design *r;       /* the sorted lists */
  size_t n;            /* discrete variables */
  size_t *seen;        /* [cap][n] positions searched */
  size_t n_seen, cap;
  size_t per;          /* evaluations per combination */
  double secs;
  size_t *trial;       /* [n] scratch: list indices */
  long *cur, *next, *cand; /* [n] positions */
  int full;            /* no room for another search, or stopped */
} local;

static int seen_before(const local *L, const size_t *pos)
{
  for (size_t i = 0; i < L->n_seen; i++)
    if (!memcmp(L->seen + i * L->n, pos, L->n * sizeof *pos))
      return 1;
  return 0;
}

/* The continuous search at positions pos, unless out of range or searched
 * before (recorded as searched when it runs).  OUT: *won (it beat the
 * best); L->full when there is no room for it. */
static iso_status try_positions(local *L, const long *pos, int *won)
{
  const iso_design *d = L->x->d;
  *won = 0;
  for (size_t k = 0; k < L->n; k++)
    if (pos[k] < 0 || (size_t)pos[k] >= L->r->disc[k].n_parts)
      return ISO_OK;
  if (L->n_seen == L->cap) {
    size_t cap = 2 * L->cap + 16;
    size_t *s2 = realloc(L->seen, cap * L->n * sizeof *s2);
    if (!s2)
      return ISO_ENOMEM;
    L->seen = s2;
    L->cap = cap;
  }
  size_t *row = L->seen + L->n_seen * L->n;
  for (size_t k = 0; k < L->n; k++)
    row[k] = (size_t)pos[k];
  if (seen_before(L, row))
    return ISO_OK;
  if (L->x->used + L->per > L->x->budget || stopped(L->x)) {
    L->full = 1;
    return ISO_OK;
  }
  L->n_seen++;
  for (size_t k = 0; k < L->n; k++) {
    size_t part = L->r->disc[k].parts[pos[k]];
    for (size_t j = 0; j < d->disc[k].n_parts; j++)
      if (d->disc[k].parts[j] == part)
        L->trial[k] = j;
  }
  return try_combination(L->x, L->trial, L->per, L->secs, won);
}

/* One move of the neighbourhood of the given level from L->cur: level 1,
 * one variable one step (down, then up); level 2, one variable two steps
 * or two variables one step each.  The last winner goes to L->next. */
static iso_status try_moves(local *L, int level, int *moved)
{
  size_t n = L->n;
  iso_status st = ISO_OK;
  int won;
  for (size_t k = 0; !st && !L->full && k < n; k++)
    for (int dir = -1; dir <= 1 && !st && !L->full; dir += 2)
      for (size_t l = level == 1 ? n : k; !st && !L->full && l <= n; l++)
        for (int e = -1; e <= 1 && !st && !L->full; e += 2) {
          if ((l == k || l == n) && e > 0)
            continue; /* a single-variable move: once */
          memcpy(L->cand, L->cur, n * sizeof *L->cand);
          L->cand[k] += l == k ? 2 * dir : dir;
          if (l != k && l != n)
            L->cand[l] += e;
          if ((st = try_positions(L, L->cand, &won)) == ISO_OK && won) {
            memcpy(L->next, L->cand, n * sizeof *L->next);
            *moved = 1;
          }
        }
  return st;
}

/* The descent from L->cur (searched already): the level-1 neighbourhood, moving to its best
 * while that beats the best so far; when it does not, the level-2 one;
 * back to level 1 after a move; ends when neither finds a better one. */
static iso_status descend(local *L)
{
  iso_status st = ISO_OK;
  for (int level = 1; !st && !L->full && level <= 2;) {
    int moved = 0;
    st = try_moves(L, level, &moved);
    if (moved) {
      memcpy(L->cur, L->next, L->n * sizeof *L->cur);
      level = 1;
    } else {
      level++;
    }
  }
  return st;
}
/* A start of the descent: a corner of the relaxed point's cell. */
typedef struct corner {
  double dist; /* |t - corner|_1 */
  size_t mask; /* the variables taken on the far side of t */
} corner;

static int cmp_corner(const void *a, const void *b)
{
  const corner *p = a, *q = b;
  if (p->dist != q->dist)
    return p->dist < q->dist ? -1 : 1;
  return p->mask < q->mask ? -1 : p->mask > q->mask;
}

/* Corner mask's positions into pos: each variable's t rounded to the
 * nearest position, or for the bits of mask (among the first CORNER_BITS
 * variables) the position on the other side of t.  Returns |t - pos|_1,
 * INFINITY for a corner outside the lists. */
#define CORNER_BITS 10
static double corner_positions(const local *L, const double *t, size_t mask, long *pos)
{
  double dist = 0;
  for (size_t k = 0; k < L->n; k++) {
    long near = (long)floor(t[k] + 0.5);
    long far = t[k] >= (double)near ? near + 1 : near - 1;
    pos[k] = k < CORNER_BITS && (mask >> k) & 1 ? far : near;
    if (pos[k] < 0 || (size_t)pos[k] >= L->r->disc[k].n_parts)
      return INFINITY;
    dist += fabs(t[k] - (double)pos[k]);
  }
  return dist;
}

/* Combination number c (mixed radix, the last variable fastest) as
 * positions into pos; returns |t - pos|_1. */
static double ring_positions(const local *L, const double *t, size_t c, long *pos)
{
  double dist = 0;
  for (size_t k = L->n; k-- > 0;) {
    size_t np = L->r->disc[k].n_parts;
    pos[k] = (long)(c % np);
    c /= np;
    dist += fabs(t[k] - (double)pos[k]);
  }
  return dist;
}

/* With budget left after the corners: the combinations nearest t not
 * searched yet, nearest first, and a descent from each that beats the
 * best (up to RING_MAX combinations; beyond, none). */
#define RING_MAX 65536
static iso_status ring(local *L, const double *t)
{
  size_t total = iso_design_combinations(L->x->d);
  if (L->full || total == 0 || total > RING_MAX)
    return ISO_OK;
  corner *cs = malloc(total * sizeof *cs);
  if (!cs)
    return ISO_ENOMEM;
  for (size_t c = 0; c < total; c++)
    cs[c] = (corner){ring_positions(L, t, c, L->cur), c};
  qsort(cs, total, sizeof *cs, cmp_corner);
  iso_status st = ISO_OK;
  for (size_t i = 0; !st && !L->full && i < total; i++) {
    int won;
    ring_positions(L, t, cs[i].mask, L->cur);
    st = try_positions(L, L->cur, &won);
    if (!st && won)
      st = descend(L);
  }
  free(cs);
  return st;
}

/* The neighbourhood search from the relaxed point t: descents (descend())
 * from the corners of t's cell, nearest first (the first is t rounded to
 * the nearest parts), each from a corner not searched yet; then ring().
 * Until the budget runs out or the caller stops it. */
static iso_status neighbourhood(mixed *x, const double *t)
{
  const iso_design *d = x->d;
  local L;
  memset(&L, 0, sizeof L);
  L.x = x;
  L.n = d->n_disc;
  L.r = relaxed_design(d); /* only for its sorted lists */
  L.per = d->n_var ? (x->budget / 2) / (1 + 2 * d->n_disc) : 1;
  L.secs = x->opt->settings.max_seconds > 0
               ? x->opt->settings.max_seconds / 2 / (double)(1 + 2 * d->n_disc)
               : 0;
  x->best->evaluations_per_combination = L.per ? L.per : 1;
  size_t nc = (size_t)1 << (L.n < CORNER_BITS ? L.n : CORNER_BITS);
  corner *cs = malloc(nc * sizeof *cs);
  L.trial = malloc(L.n * sizeof *L.trial);
  L.cur = malloc(L.n * sizeof *L.cur);
  L.next = malloc(L.n * sizeof *L.next);
  L.cand = malloc(L.n * sizeof *L.cand);
  iso_status st = L.r && cs && L.trial && L.cur && L.next && L.cand ? ISO_OK : ISO_ENOMEM;
  for (size_t m = 0; !st && m < nc; m++)
    cs[m] = (corner){corner_positions(&L, t, m, L.cur), m};
  if (!st)
    qsort(cs, nc, sizeof *cs, cmp_corner);
  for (size_t i = 0; !st && !L.full && i < nc && isfinite(cs[i].dist); i++) {
    corner_positions(&L, t, cs[i].mask, L.cur);
    int won;
    size_t before = L.n_seen;
    st = try_positions(&L, L.cur, &won);
    if (!st && L.n_seen > before)
      st = descend(&L); /* from a corner not searched before */
  }
  if (!st)
    st = ring(&L, t);
  free(cs);
  free(L.trial);
  free(L.cur);
  free(L.next);
  free(L.cand);
  free(L.seen);
  iso_design_free(L.r);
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
    double *t = malloc(d->n_disc * sizeof *t);
    st = t ? relaxed_start(&x, x.budget / 2, t) : ISO_ENOMEM;
    if (!st)
      st = neighbourhood(&x, t);
    free(t);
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
