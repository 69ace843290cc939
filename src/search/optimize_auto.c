/*
 * optimize_auto.c - the algorithm "auto" until every goal is met
 * (docs/optimizer.md "Search").
 *
 * Rounds of a global stage, a Halton low-discrepancy sample of the unit
 * cube rotated by the seed (a Cranley-Patterson shift), and a local stage of
 * LN_BOBYQA polishes of the penalties from the round's best points, each
 * followed, when it ends outside the goals, by a polish of the shifted
 * penalties (optimize_eval.c's top) that aims every item the margin inside.
 * With an objective, once every goal is met, the objective phase
 * (optimize_objective.c) takes the rest of the budget.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "optimize_int.h"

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

static int cmp_candidate(const void *a, const void *b)
{
  const iso__candidate *x = a, *y = b;
  if (x->f != y->f)
    return x->f < y->f ? -1 : 1;
  return x->index < y->index ? -1 : x->index > y->index;
}

/* A polish of the shifted penalties from the best point (u: scratch);
 * the mode is the penalties' again afterwards. */
static int push(iso__search *s, double *u, size_t maxeval)
{
  iso__opt_best_unit(s, u);
  s->mode = ISO__MODE_SHIFTED;
  int rc = iso__opt_polish(s, NLOPT_NUM_ALGORITHMS, u, maxeval, 0.02);
  s->mode = ISO__MODE_PENALTY;
  return rc;
}

iso_status iso__opt_run_auto(iso__search *s)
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
  iso__candidate *c = malloc((samples + 1) * sizeof *c);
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
      c[have].f = iso__opt_evaluate(s, uk, NULL);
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
      if (share < 2 * n + 2 || iso__opt_polish(s, NLOPT_NUM_ALGORITHMS, x0, share, 0.1))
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
      iso__opt_objective_phase(s, u, c, have);
      break;
    }
  }
  free(x0), free(u), free(c), free(base);
  return ISO_OK;
}
