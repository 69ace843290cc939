/*
 * sweep.c - sweep files and the cases they define (see isolayout/sweep.h;
 * the format is documented in docs/sweeps.md).
 *
 *   base: ../problems/seed_band_study.yaml
 *   action: modes | optimize | response
 *   plan: grid | latin_hypercube | monte_carlo
 *   samples: 1000
 *   seed: 7
 *   parameters:
 *     - {field: body.mass, values: [4.5, 5.0, 5.5]}
 *     - {field: "*.kz", range: {from: 500, to: 5000, count: 10, scale: log}}
 *     - {field: "*.k*", tolerance: {relative: 0.15, distribution: normal}}
 *   outputs: [frequencies_hz, goals, objective, variables]
 *
 * Loading (sweep_read.c) reads the sweep file through the problem reader's YAML tree and
 * positioned helpers, then the base problem, and resolves every parameter's
 * field path into targets (body scalars, isolator fields, design bounds,
 * damping).  A case is then a pure function of (sweep, base, case index):
 * grid cases decompose the index, random cases draw from a splitmix64
 * stream seeded with (seed, index) only, and latin hypercube strata come
 * from per-parameter permutations computed once at load time.
 */
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "design_int.h"
#include "isolayout/sweep.h"
#include "model_int.h"
#include "rng_int.h"
#include "sweep_def_int.h"
#include "sweep_int.h"

void iso_sweep_free(iso_sweep *s)
{
  if (!s)
    return;
  for (size_t i = 0; i < s->n_param; i++) {
    free(s->p[i].label);
    free(s->p[i].t);
    free(s->p[i].values);
    free(s->p[i].perm);
  }
  free(s->p);
  for (size_t c = 0; c < s->n_col; c++)
    free(s->col[c]);
  free(s->col);
  free(s->refresh);
  iso_problem_free(s->base);
  free(s);
}

size_t iso_sweep_case_count(const iso_sweep *s) { return s->n_case; }
iso_sweep_action iso_sweep_get_action(const iso_sweep *s) { return s->action; }
iso_sweep_plan iso_sweep_get_plan(const iso_sweep *s) { return s->plan; }
const iso_problem *iso_sweep_base(const iso_sweep *s) { return s->base; }
uint64_t iso_sweep_fingerprint(const iso_sweep *s) { return s->fingerprint; }
size_t iso_sweep_column_count(const iso_sweep *s) { return s->n_col; }
const char *iso_sweep_column_name(const iso_sweep *s, size_t c)
{
  return c < s->n_col ? s->col[c] : NULL;
}
int iso_sweep_is_tolerance(const iso_sweep *s) { return s->tolerance; }
unsigned iso__sweep_outputs(const iso_sweep *s) { return s->outputs; }


/* body.inertia.<entry> sub 0..5 (Jx Jy Jz Jxy Jxz Jyz): its row and column */
static const int inertia_row[6] = {0, 1, 2, 0, 0, 1}, inertia_colm[6] = {0, 1, 2, 1, 2, 2};

/* ---- cases --------------------------------------------------------------- */

/* Grid point k of a range: from and to exact at the ends. */
static double range_level(const param *p, size_t k)
{
  if (k == 0)
    return p->from;
  if (k + 1 == p->count)
    return p->to;
  double t = (double)k / (double)(p->count - 1);
  return p->log ? p->from * pow(p->to / p->from, t) : p->from + (p->to - p->from) * t;
}

/* A range's value at u in [0, 1): uniform, or log-uniform for scale log. */
static double range_at(const param *p, double u)
{
  return p->log ? p->from * pow(p->to / p->from, u) : p->from + (p->to - p->from) * u;
}

static void set_msg(char *msg, size_t size, const char *fmt, ...) ISO_PRINTF(3, 4);
static void set_msg(char *msg, size_t size, const char *fmt, ...)
{
  if (!msg || !size)
    return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, size, fmt, ap);
  va_end(ap);
}

/* The first failure of a case: its status and message (later ones are
 * ignored, but the case's values are still all filled in). */
typedef struct case_err {
  iso_status st;
  char *msg;
  size_t size;
} case_err;

#define CASE_FAIL(e, ...)                                                                      \
  do {                                                                                         \
    if ((e)->st == ISO_OK) {                                                                   \
      (e)->st = ISO_ERANGE;                                                                    \
      set_msg((e)->msg, (e)->size, __VA_ARGS__);                                               \
    }                                                                                          \
  } while (0)

/* 1. The draws of case i, in file order: values and ranges give their
 * value, tolerances a factor per target (turned into the value later). */
static void case_draws(const iso_sweep *s, size_t i, double *v)
{
  iso_rng r = iso__rng_stream(s->seed, 0, (uint64_t)i);
  for (size_t k = 0; k < s->n_param; k++) {
    const param *p = &s->p[k];
    double u;
    size_t level;
    switch (p->kind) {
    case P_VALUES:
      if (s->plan == ISO_PLAN_GRID) {
        level = (i / p->stride) % p->levels;
      } else {
        level = (size_t)(iso__rng_uniform(&r) * (double)p->n_values);
        if (level >= p->n_values)
          level = p->n_values - 1;
      }
      v[p->col] = p->values[level];
      break;
    case P_RANGE:
      if (s->plan == ISO_PLAN_GRID) {
        v[p->col] = range_level(p, (i / p->stride) % p->levels);
      } else if (s->plan == ISO_PLAN_LATIN_HYPERCUBE) {
        u = ((double)p->perm[i] + iso__rng_uniform(&r)) / (double)s->samples;
        if (u >= 1)
          u = nextafter(1.0, 0.0);
        v[p->col] = range_at(p, u);
      } else {
        v[p->col] = range_at(p, iso__rng_uniform(&r));
      }
      break;
    case P_TOLERANCE:
      for (size_t t = 0; t < p->n_target; t++)
        v[p->col + t] = p->uniform ? 1.0 + p->relative * (2.0 * iso__rng_uniform(&r) - 1.0)
                                   : 1.0 + p->relative / 3.0 * iso__rng_normal(&r);
      break;
    }
  }
}

/* 2. The design's bounds lo[], hi[] (file order; a bound that breaks
 * iso_design_set_bounds()'s rule fails the case and keeps the base's),
 * and each start x[] clamped into them; d, when given, takes all three. */
static void case_bounds(const iso_sweep *s, const iso_design *bd, double *v, double *lo,
                        double *hi, double *x, iso_design *d, case_err *e)
{
  const iso_model *bm = iso_problem_model(s->base);
  size_t nv = bd->n_var;
  for (size_t j = 0; j < nv; j++) {
    lo[j] = bd->var[j].lo;
    hi[j] = bd->var[j].hi;
  }
  for (size_t k = 0; k < s->n_param && s->has_bounds; k++) {
    const param *p = &s->p[k];
    for (size_t t = 0; t < p->n_target; t++) {
      const target *tg = &p->t[t];
      if (tg->kind != T_LO && tg->kind != T_HI)
        continue;
      double *b = tg->kind == T_LO ? &lo[tg->index] : &hi[tg->index];
      double val = p->kind == P_TOLERANCE ? *b * v[p->col + t] : v[p->col];
      if (p->kind == P_TOLERANCE)
        v[p->col + t] = val;
      *b = val;
    }
  }
  for (size_t j = 0; j < nv; j++) {
    const iso_var_int *var = &bd->var[j];
    size_t l = 0;
    int bad = s->has_bounds ? iso__design_bounds_check(bd, j, lo[j], hi[j], &l) : 0;
    if (bad == 1)
      CASE_FAIL(e, "design.%s: bounds [%g, %g] are empty (the lower must be below the upper)",
                var->name, lo[j], hi[j]);
    else if (bad == 2)
      CASE_FAIL(e, "design.%s: bounds [%g, %g] allow a negative stiffness (%s.%s = %g)",
                var->name, lo[j], hi[j], bm->iso[var->links[l].isolator].name,
                iso_field_name(var->links[l].field),
                var->links[l].factor * (var->links[l].factor > 0 ? lo[j] : hi[j]));
    if (bad) {
      lo[j] = var->lo;
      hi[j] = var->hi;
    }
    x[j] = var->start < lo[j] ? lo[j] : var->start > hi[j] ? hi[j] : var->start;
  }
  if (d)
    for (size_t j = 0; j < nv; j++) {
      d->var[j].lo = d->pub[j].lo = lo[j];
      d->var[j].hi = d->pub[j].hi = hi[j];
      d->var[j].start = d->pub[j].start = x[j];
    }
}

/* 3. The isolator fields the sweep sets go back to the base's values (the
 * caller may reuse m). */
static void case_reset(const iso_sweep *s, iso_model *m)
{
  const iso_model *bm = iso_problem_model(s->base);
  for (size_t k = 0; k < s->n_param; k++) {
    const param *p = &s->p[k];
    for (size_t t = 0; t < p->n_target; t++) {
      const target *tg = &p->t[t];
      if (tg->kind == T_ISO) {
        iso_field f = (iso_field)tg->sub;
        *iso__field_slot(&m->iso[tg->index], f) = iso_model_get_field(bm, tg->index, f);
      } else if (tg->kind == T_LIMIT) {
        *iso__limit_slot(&m->iso[tg->index], tg->sub) =
            iso__limit_value(&bm->iso[tg->index], tg->sub);
      }
    }
  }
}

/* The body and damping values a case builds before setting them. */
typedef struct case_body {
  double mass, cg[3], J[3][3], zeta[6];
} case_body;

/* Where target tg writes (sign: -1 for the inertia products, which enter
 * the tensor negated); NULL for design bounds (step 2). */
static double *target_slot(const target *tg, iso_model *m, case_body *b, double *sign)
{
  *sign = 1;
  switch (tg->kind) {
  case T_MASS:
    return &b->mass;
  case T_CG:
    return &b->cg[tg->sub];
  case T_INERTIA:
    *sign = tg->sub >= 3 ? -1 : 1;
    return &b->J[inertia_row[tg->sub]][inertia_colm[tg->sub]];
  case T_ISO:
    return iso__field_slot(&m->iso[tg->index], (iso_field)tg->sub);
  case T_LIMIT:
    return iso__limit_slot(&m->iso[tg->index], tg->sub);
  case T_DAMPING:
    return &b->zeta[0];
  case T_LO:
  case T_HI:
    break;
  }
  return NULL;
}

/* Whether val may go into target tg: 1, or 0 after failing the case. */
static int target_value_ok(const target *tg, const iso_model *m, double val, case_err *e)
{
  if (tg->kind == T_ISO) {
    const char *fn = iso_field_name((iso_field)tg->sub), *in = m->iso[tg->index].name;
    if (!isfinite(val)) {
      CASE_FAIL(e, "%s of %s must be finite", fn, in);
      return 0;
    }
    if (iso__field_negative((iso_field)tg->sub, val)) {
      CASE_FAIL(e, "%s of %s must be >= 0, got %g", fn, in, val);
      return 0;
    }
  } else if (tg->kind == T_LIMIT && tg->sub == 3 && !(isfinite(val) && val >= 1)) {
    CASE_FAIL(e, "dynamic_factor of %s must be finite and >= 1, got %g", m->iso[tg->index].name,
              val);
    return 0;
  } else if (tg->kind == T_LIMIT && !(isfinite(val) && val >= 0)) {
    CASE_FAIL(e, "%s of %s must be finite and >= 0%s, got %g", iso__limit_names[tg->sub],
              m->iso[tg->index].name, tg->sub < 2 ? " (0 = no limit)" : "", val);
    return 0;
  }
  return 1;
}

/* 4. Body, isolator and damping fields in file order; a tolerance
 * multiplies the value the field has at that point. */
static void case_fields(const iso_sweep *s, double *v, iso_model *m, case_err *e)
{
  const iso_model *bm = iso_problem_model(s->base);
  case_body b = {.mass = bm->mass};
  memcpy(b.cg, bm->cg, sizeof b.cg);
  memcpy(b.J, bm->inertia, sizeof b.J);
  if (bm->has_damping)
    memcpy(b.zeta, bm->zeta, sizeof b.zeta);
  for (size_t k = 0; k < s->n_param; k++) {
    const param *p = &s->p[k];
    int tol = p->kind == P_TOLERANCE;
    for (size_t t = 0; t < p->n_target; t++) {
      const target *tg = &p->t[t];
      double sign, *slot = target_slot(tg, m, &b, &sign);
      if (!slot)
        continue;
      double val = tol ? sign * *slot * v[p->col + t] : v[p->col];
      if (tol)
        v[p->col + t] = val;
      if (!target_value_ok(tg, m, val, e))
        continue;
      *slot = sign * val;
      if (tg->kind == T_INERTIA)
        b.J[inertia_colm[tg->sub]][inertia_row[tg->sub]] = sign * val;
      if (tg->kind == T_DAMPING)
        for (int j = 1; j < 6; j++)
          b.zeta[j] = val;
    }
  }
  for (size_t k = 0; k < s->n_refresh; k++)
    iso__mount_refresh(&m->iso[s->refresh[k]]);
  if (s->has_body) {
    if (iso_model_set_mass(m, b.mass) != ISO_OK)
      CASE_FAIL(e, "body.mass: %s", iso_model_errmsg(m));
    if (iso_model_set_cg(m, b.cg) != ISO_OK)
      CASE_FAIL(e, "body.cg: %s", iso_model_errmsg(m));
    if (iso_model_set_inertia(m, (const double(*)[3])b.J) != ISO_OK)
      CASE_FAIL(e, "body.inertia: %s", iso_model_errmsg(m));
  }
  if (s->has_damping && iso_model_set_damping(m, b.zeta) != ISO_OK)
    CASE_FAIL(e, "damping.ratio: %s", iso_model_errmsg(m));
}

iso_status iso_sweep_case(const iso_sweep *s, size_t i, double *values, iso_model *m,
                          iso_design *d, char *message, size_t message_size)
{
  if (message && message_size)
    message[0] = '\0';
  if (!s || !m) {
    set_msg(message, message_size, "no sweep or no model");
    return ISO_EINVAL;
  }
  if (i >= s->n_case) {
    set_msg(message, message_size, "case %zu is out of range: the sweep has %zu cases", i,
            s->n_case);
    return ISO_EINVAL;
  }
  const iso_model *bm = iso_problem_model(s->base);
  const iso_design *bd = iso_problem_design(s->base);
  if (m->n_iso != bm->n_iso || m->units != bm->units) {
    set_msg(message, message_size, "the model is not a clone of the sweep's base model");
    return ISO_EINVAL;
  }
  if (d && (!bd || d->n_var != bd->n_var))
    d = NULL; /* not a clone of the base design: left alone */
  double *v = values, *scratch = NULL, *lo = NULL;
  size_t nv = bd ? bd->n_var : 0;
  if ((!v && !(v = scratch = malloc((s->n_col + 1) * sizeof *v))) ||
      (nv && !(lo = malloc(3 * nv * sizeof *lo)))) {
    free(scratch);
    set_msg(message, message_size, "out of memory");
    return ISO_ENOMEM;
  }
  case_err e = {ISO_OK, message, message_size};
  case_draws(s, i, v);
  if (bd)
    case_bounds(s, bd, v, lo, lo + nv, lo + 2 * nv, d, &e);
  case_reset(s, m);
  /* the design's start drives its fields, then the sweep's fields go on */
  if (bd && iso_design_apply(bd, lo + 2 * nv, m) != ISO_OK)
    CASE_FAIL(&e, "design start: %s", iso_model_errmsg(m));
  case_fields(s, v, m, &e);
  free(scratch);
  free(lo);
  return e.st;
}
