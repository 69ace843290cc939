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
 * Loading reads the sweep file through the problem reader's YAML tree and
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
#include "problem_int.h"
#include "sweep_int.h"

#define MAX_SAMPLES 100000000.0      /* 10^8 cases for the random plans */
#define MAX_LHS_ENTRIES 100000000.0  /* samples x range parameters (permutations) */
#define MAX_GRID_CASES 1000000000.0  /* 10^9 grid cases */
#define MAX_SEED 9007199254740992.0  /* 2^53: every integer up to it is exact */
#define TWO_PI 6.283185307179586476925286766559

/* ---- the sweep ----------------------------------------------------------- */

typedef enum tkind {
  T_MASS = 0, /* body.mass */
  T_CG,       /* body.cg.<sub>, sub 0..2 */
  T_INERTIA,  /* body.inertia.<entry>, sub 0..5: Jx Jy Jz Jxy Jxz Jyz */
  T_ISO,      /* isolator index, sub: iso_field */
  T_LIMIT,    /* isolator index, sub 0 rated_load, 1 sway_space */
  T_LO,       /* design variable index: lower bound */
  T_HI,       /* design variable index: upper bound */
  T_DAMPING   /* damping.ratio (all six ratios) */
} tkind;

typedef struct target {
  tkind kind;
  int sub;
  size_t index;
} target;

typedef enum pkind { P_VALUES = 0, P_RANGE, P_TOLERANCE } pkind;

typedef struct param {
  pkind kind;
  char *label;     /* the field path as written */
  size_t n_target;
  target *t;       /* [n_target] */
  size_t n_values;
  double *values;  /* values: [n_values] */
  double from, to; /* range */
  size_t count;    /* range: grid points (0 when not given) */
  int log;         /* range: scale log */
  double relative; /* tolerance */
  int uniform;     /* tolerance: distribution uniform (else normal) */
  size_t col;      /* first column */
  size_t levels;   /* grid: values or points */
  size_t stride;   /* grid: cases between consecutive levels */
  uint32_t *perm;  /* latin hypercube range parameter: [samples] strata */
} param;

struct iso_sweep {
  iso_problem *base;
  iso_sweep_action action;
  iso_sweep_plan plan;
  size_t samples;
  uint64_t seed;
  size_t n_param;
  param *p;
  size_t n_case;
  size_t n_col;
  char **col;        /* [n_col] column names */
  unsigned outputs;  /* ISO__SWEEP_OUT_* bits */
  uint64_t fingerprint;
  int tolerance;     /* a tolerance study: some parameter is a tolerance */
  int has_body;      /* a parameter sets a body scalar */
  int has_damping;   /* a parameter sets damping.ratio */
  int has_bounds;    /* a parameter sets design bounds */
  size_t n_refresh;
  size_t *refresh;   /* isolators whose stiffness or rotation a parameter sets */
};

static char *dup_str(const char *s)
{
  size_t n = strlen(s) + 1;
  char *t = malloc(n);
  if (t)
    memcpy(t, s, n);
  return t;
}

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

/* ---- fingerprint and random numbers -------------------------------------- */

#define FNV_OFFSET 0xcbf29ce484222325ULL
#define FNV_PRIME 0x100000001b3ULL

static uint64_t fnv1a(uint64_t h, const void *data, size_t len)
{
  const unsigned char *p = data;
  for (size_t i = 0; i < len; i++) {
    h ^= p[i];
    h *= FNV_PRIME;
  }
  return h;
}

/* A length (8 bytes, little endian) then the bytes: concatenations of
 * different splits hash differently. */
static uint64_t fnv1a_block(uint64_t h, const void *data, size_t len)
{
  unsigned char n[8];
  uint64_t l = (uint64_t)len;
  for (int i = 0; i < 8; i++)
    n[i] = (unsigned char)(l >> (8 * i));
  return fnv1a(fnv1a(h, n, 8), data, len);
}

#define GOLDEN 0x9e3779b97f4a7c15ULL
#define PERM_TAG 0x4c48535f5045524dULL /* "LHS_PERM" */

/* splitmix64's output function (a bijection of 64-bit words). */
static uint64_t mix64(uint64_t z)
{
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

typedef struct rng {
  uint64_t s;
} rng;

/* The stream of (seed, tag, k): state mix64(mix64(seed ^ tag) ^ k * GOLDEN),
 * then splitmix64 steps.  Cases use tag 0 and k = the case index. */
static rng rng_stream(uint64_t seed, uint64_t tag, uint64_t k)
{
  rng r = {mix64(mix64(seed ^ tag) ^ (k * GOLDEN))};
  return r;
}

static uint64_t rng_next(rng *r)
{
  r->s += GOLDEN;
  return mix64(r->s);
}

/* [0, 1): the top 53 bits. */
static double rng_uniform(rng *r) { return (double)(rng_next(r) >> 11) * 0x1p-53; }

/* Standard normal by Box-Muller from two uniforms: u1 in (0, 1], u2 in
 * [0, 1); z = sqrt(-2 ln u1) cos(2 pi u2) (the sine half is not used, so
 * every normal costs exactly two draws). */
static double rng_normal(rng *r)
{
  double u1 = (double)((rng_next(r) >> 11) + 1) * 0x1p-53;
  double u2 = rng_uniform(r);
  return sqrt(-2.0 * log(u1)) * cos(TWO_PI * u2);
}

/* ---- field paths --------------------------------------------------------- */

static const char *const body_paths[] = {
    "body.mass",        "body.cg.x",        "body.cg.y",         "body.cg.z",
    "body.inertia.Jx",  "body.inertia.Jy",  "body.inertia.Jz",   "body.inertia.Jxy",
    "body.inertia.Jxz", "body.inertia.Jyz", "damping.ratio",     NULL};
static const char *const inertia_names[6] = {"Jx", "Jy", "Jz", "Jxy", "Jxz", "Jyz"};
static const int inertia_row[6] = {0, 1, 2, 0, 0, 1}, inertia_colm[6] = {0, 1, 2, 1, 2, 2};
static const char *const iso_fields[] = {"x",  "y",  "z",  "kx",         "ky",         "kz",
                                         "rx", "ry", "rz", "rated_load", "sway_space", "k*",
                                         NULL};

/* The closest of a NULL-terminated list, or NULL when none is close. */
static const char *nearest(const char *word, const char *const *cands)
{
  const char *best = NULL;
  size_t bd = 0;
  for (const char *const *a = cands; *a; a++) {
    size_t d = iso__edit_distance(word, *a);
    if (!best || d < bd) {
      best = *a;
      bd = d;
    }
  }
  return best && iso__pnear(word, bd) ? best : NULL;
}

static int push_target(iso_pctx *c, const ynode *at, param *p, size_t *cap, tkind kind,
                       int sub, size_t index)
{
  if (p->n_target == *cap) {
    size_t nc = *cap ? 2 * *cap : 4;
    target *t = realloc(p->t, nc * sizeof *t);
    if (!t)
      return iso__poom(c, at, "out of memory");
    p->t = t;
    *cap = nc;
  }
  p->t[p->n_target++] = (target){kind, sub, index};
  return 0;
}

static int fail_path(iso_pctx *c, const ynode *at, const char *path)
{
  const char *hint = nearest(path, body_paths);
  if (hint)
    return iso__pfail(c, at, "unknown field path '%.80s'; did you mean '%s'?", path, hint);
  return iso__pfail(c, at,
                    "unknown field path '%.80s'; paths are body.mass, body.cg.x|y|z, "
                    "body.inertia.Jx|Jy|Jz|Jxy|Jxz|Jyz, ISOLATOR.FIELD, *.FIELD, "
                    "design.VARIABLE.lo|hi and damping.ratio",
                    path);
}

static int read_body_path(iso_pctx *c, const ynode *at, const char *path, param *p,
                          size_t *cap)
{
  for (int k = 0; k < 10; k++)
    if (strcmp(path, body_paths[k]) == 0) {
      if (k == 0)
        return push_target(c, at, p, cap, T_MASS, 0, 0);
      if (k < 4)
        return push_target(c, at, p, cap, T_CG, k - 1, 0);
      return push_target(c, at, p, cap, T_INERTIA, k - 4, 0);
    }
  return fail_path(c, at, path);
}

static int read_design_path(iso_pctx *c, const ynode *at, const char *path,
                            const iso_design *d, param *p, size_t *cap)
{
  if (!d)
    return iso__pfail(c, at, "'%.80s': the base problem has no design section", path);
  const char *rest = path + strlen("design.");
  const char *dot = strrchr(rest, '.');
  int hi = dot && strcmp(dot, ".hi") == 0;
  if (!dot || dot == rest || (!hi && strcmp(dot, ".lo") != 0))
    return iso__pfail(c, at,
                      "'%.80s' is not a design path: use design.VARIABLE.lo or "
                      "design.VARIABLE.hi (the variable's bounds)",
                      path);
  size_t nlen = (size_t)(dot - rest);
  for (size_t v = 0; v < d->n_var; v++)
    if (strlen(d->var[v].name) == nlen && strncmp(d->var[v].name, rest, nlen) == 0)
      return push_target(c, at, p, cap, hi ? T_HI : T_LO, 0, v);
  char name[128];
  snprintf(name, sizeof name, "%.*s", (int)(nlen < 100 ? nlen : 100), rest);
  const char *best = NULL;
  size_t bd = 0;
  for (size_t v = 0; v < d->n_var; v++) {
    size_t e = iso__edit_distance(name, d->var[v].name);
    if (!best || e < bd) {
      best = d->var[v].name;
      bd = e;
    }
  }
  if (best && iso__pnear(name, bd))
    return iso__pfail(c, at, "no design variable named '%s' in the base problem; did you mean "
                             "'%.80s'?",
                      name, best);
  return iso__pfail(c, at, "no design variable named '%s' in the base problem", name);
}

static int read_isolator_path(iso_pctx *c, const ynode *at, const char *path,
                              const iso_model *m, param *p, size_t *cap)
{
  const char *dot = strrchr(path, '.');
  if (!dot || dot == path || !dot[1])
    return fail_path(c, at, path);
  const char *fname = dot + 1;
  int f = -1;
  for (int k = 0; iso_fields[k]; k++)
    if (strcmp(fname, iso_fields[k]) == 0)
      f = k;
  if (f < 0) {
    const char *hint = nearest(fname, iso_fields);
    if (hint)
      return iso__pfail(c, at, "unknown isolator field '%.40s' in '%.80s'; did you mean '%s'?",
                        fname, path, hint);
    return iso__pfail(c, at,
                      "unknown isolator field '%.40s' in '%.80s'; fields are x y z kx ky kz "
                      "rx ry rz rated_load sway_space and k* (kx, ky and kz)",
                      fname, path);
  }
  size_t nlen = (size_t)(dot - path);
  size_t lo = 0, hi = m->n_iso;
  if (!(nlen == 1 && path[0] == '*')) {
    size_t i;
    for (i = 0; i < m->n_iso; i++)
      if (strlen(m->iso[i].name) == nlen && strncmp(m->iso[i].name, path, nlen) == 0)
        break;
    if (i == m->n_iso) {
      char name[128];
      snprintf(name, sizeof name, "%.*s", (int)(nlen < 100 ? nlen : 100), path);
      const char *best = NULL;
      size_t bd = 0;
      for (size_t k = 0; k < m->n_iso; k++) {
        size_t e = iso__edit_distance(name, m->iso[k].name);
        if (!best || e < bd) {
          best = m->iso[k].name;
          bd = e;
        }
      }
      if (best && iso__pnear(name, bd))
        return iso__pfail(c, at, "no isolator named '%s' in the base problem; did you mean "
                                 "'%.80s'?",
                          name, best);
      return iso__pfail(c, at, "no isolator named '%s' in the base problem", name);
    }
    lo = i;
    hi = i + 1;
  }
  for (size_t i = lo; i < hi; i++) {
    int rc = 0;
    if (f == 11) /* k* */
      for (int k = ISO_FIELD_KX; k <= ISO_FIELD_KZ && !rc; k++)
        rc = push_target(c, at, p, cap, T_ISO, k, i);
    else if (f >= 9)
      rc = push_target(c, at, p, cap, T_LIMIT, f - 9, i);
    else
      rc = push_target(c, at, p, cap, T_ISO, f, i);
    if (rc)
      return -1;
  }
  return 0;
}

static int read_path(iso_pctx *c, const ynode *at, const char *path, const iso_problem *base,
                     param *p)
{
  size_t cap = 0;
  if (strncmp(path, "body.", 5) == 0)
    return read_body_path(c, at, path, p, &cap);
  if (strncmp(path, "damping.", 8) == 0) {
    if (strcmp(path, "damping.ratio") == 0)
      return push_target(c, at, p, &cap, T_DAMPING, 0, 0);
    return fail_path(c, at, path);
  }
  if (strncmp(path, "design.", 7) == 0)
    return read_design_path(c, at, path, iso_problem_design(base), p, &cap);
  return read_isolator_path(c, at, path, iso_problem_model(base), p, &cap);
}

/* The column name of one target ("I3.kz", "body.inertia.Jxy", ...). */
static char *target_name(const iso_sweep *s, const target *t)
{
  const iso_model *m = iso_problem_model(s->base);
  const iso_design *d = iso_problem_design(s->base);
  char buf[64];
  const char *pre = NULL, *suf = NULL;
  switch (t->kind) {
  case T_MASS:
    return dup_str("body.mass");
  case T_CG:
    snprintf(buf, sizeof buf, "body.cg.%c", "xyz"[t->sub]);
    return dup_str(buf);
  case T_INERTIA:
    snprintf(buf, sizeof buf, "body.inertia.%s", inertia_names[t->sub]);
    return dup_str(buf);
  case T_DAMPING:
    return dup_str("damping.ratio");
  case T_ISO:
    pre = m->iso[t->index].name;
    suf = iso_field_name((iso_field)t->sub);
    break;
  case T_LIMIT:
    pre = m->iso[t->index].name;
    suf = t->sub ? "sway_space" : "rated_load";
    break;
  case T_LO:
  case T_HI: {
    const char *v = d->var[t->index].name;
    char *r = malloc(strlen(v) + 11);
    if (r)
      sprintf(r, "design.%s.%s", v, t->kind == T_HI ? "hi" : "lo");
    return r;
  }
  }
  char *r = malloc(strlen(pre) + strlen(suf) + 2);
  if (r)
    sprintf(r, "%s.%s", pre, suf);
  return r;
}

/* ---- reading ------------------------------------------------------------- */

/* An integer-valued number in [lo, hi]. */
static int read_count(iso_pctx *c, const ynode *n, const char *what, double lo, double hi,
                      double *v)
{
  if (iso__pnumber(c, n, what, v))
    return -1;
  if (*v != floor(*v) || *v < lo || *v > hi)
    return iso__pfail(c, n, "%s must be an integer in [%.0f, %.0f], got %g", what, lo, hi, *v);
  return 0;
}

static int read_values(iso_pctx *c, const ynode *n, param *p)
{
  if (iso__pexpect_seq(c, n, "values"))
    return -1;
  if (n->n == 0)
    return iso__pfail(c, n, "values must list at least one value");
  if (!(p->values = malloc(n->n * sizeof *p->values)))
    return iso__poom(c, n, "out of memory");
  for (size_t i = 0; i < n->n; i++)
    if (iso__pnumber(c, n->item[i], "a value", &p->values[i]))
      return -1;
  p->n_values = n->n;
  p->levels = n->n;
  return 0;
}

static int read_range(iso_pctx *c, const ynode *n, iso_sweep_plan plan, param *p)
{
  static const char *const keys[] = {"from", "to", "count", "scale", NULL};
  if (iso__pexpect_map(c, n, "range") || iso__pcheck_keys(c, n, "range", keys))
    return -1;
  const ynode *from, *to, *e;
  if (!(from = iso__prequire(c, n, "range", "from")) ||
      iso__pnumber(c, from, "range from", &p->from))
    return -1;
  if (!(to = iso__prequire(c, n, "range", "to")) || iso__pnumber(c, to, "range to", &p->to))
    return -1;
  if ((e = iso__pget(n, "scale"))) {
    const char *s;
    if (iso__pstring(c, e, "range scale", &s))
      return -1;
    if (strcmp(s, "log") == 0)
      p->log = 1;
    else if (strcmp(s, "linear") != 0)
      return iso__pfail(c, e, "range scale must be linear or log, got '%.40s'", s);
  }
  if (p->log) {
    if (!(p->from > 0))
      return iso__pfail(c, from, "a log range needs from > 0, got %g", p->from);
    if (!(p->to > 0))
      return iso__pfail(c, to, "a log range needs to > 0, got %g", p->to);
  }
  if (p->from == p->to)
    return iso__pfail(c, to, "range from and to are both %g: use values for one value",
                      p->from);
  if ((e = iso__pget(n, "count"))) {
    double v;
    if (iso__pnumber(c, e, "range count", &v))
      return -1;
    if (v != floor(v) || v < 2 || v > MAX_GRID_CASES)
      return iso__pfail(c, e,
                        "range count must be an integer >= 2 (from and to are both points), "
                        "got %g",
                        v);
    p->count = (size_t)v;
  } else if (plan == ISO_PLAN_GRID) {
    return iso__pfail(c, n, "a grid range needs count (the number of points, >= 2)");
  }
  p->levels = p->count;
  return 0;
}

static int read_tolerance(iso_pctx *c, const ynode *n, iso_sweep_plan plan, param *p)
{
  static const char *const keys[] = {"relative", "distribution", NULL};
  if (plan == ISO_PLAN_GRID)
    return iso__pfail(c, n,
                      "a tolerance needs plan latin_hypercube or monte_carlo; a grid takes "
                      "values or range parameters");
  if (iso__pexpect_map(c, n, "tolerance") || iso__pcheck_keys(c, n, "tolerance", keys))
    return -1;
  const ynode *e;
  if (!(e = iso__prequire(c, n, "tolerance", "relative")) ||
      iso__pnumber(c, e, "tolerance relative", &p->relative))
    return -1;
  if (!(p->relative > 0 && p->relative < 1))
    return iso__pfail(c, e, "tolerance relative must be in (0, 1), got %g", p->relative);
  if ((e = iso__pget(n, "distribution"))) {
    const char *s;
    if (iso__pstring(c, e, "tolerance distribution", &s))
      return -1;
    if (strcmp(s, "uniform") == 0)
      p->uniform = 1;
    else if (strcmp(s, "normal") != 0)
      return iso__pfail(c, e, "tolerance distribution must be normal or uniform, got '%.40s'",
                        s);
  }
  return 0;
}

/* Field ownership by design variables: [n_iso * ISO_FIELD_COUNT], variable + 1. */
static size_t *driven_map(const iso_design *d, size_t n_iso)
{
  size_t *own = calloc(n_iso * ISO_FIELD_COUNT + 1, sizeof *own);
  if (!own || !d)
    return own;
  for (size_t v = 0; v < d->n_var; v++)
    for (size_t l = 0; l < d->var[v].n_links; l++) {
      const iso_link *k = &d->var[v].links[l];
      own[k->isolator * ISO_FIELD_COUNT + (size_t)k->field] = v + 1;
    }
  return own;
}

static int read_parameter(iso_pctx *c, const ynode *n, size_t pi, iso_sweep *s,
                          const size_t *driven)
{
  static const char *const keys[] = {"field", "values", "range", "tolerance", NULL};
  char what[48];
  snprintf(what, sizeof what, "parameter %zu", pi + 1);
  if (iso__pexpect_map(c, n, what) || iso__pcheck_keys(c, n, what, keys))
    return -1;
  param *p = &s->p[pi];
  const ynode *f, *values = iso__pget(n, "values"), *range = iso__pget(n, "range"),
                  *tol = iso__pget(n, "tolerance");
  const char *path;
  if (!(f = iso__prequire(c, n, what, "field")) || iso__pstring(c, f, "field", &path))
    return -1;
  if ((values != NULL) + (range != NULL) + (tol != NULL) != 1)
    return iso__pfail(c, n, "a parameter takes exactly one of values, range or tolerance");
  if (!(p->label = dup_str(path)))
    return iso__poom(c, f, "out of memory");
  if (read_path(c, f, path, s->base, p))
    return -1;
  if (values) {
    p->kind = P_VALUES;
    if (read_values(c, values, p))
      return -1;
  } else if (range) {
    p->kind = P_RANGE;
    if (read_range(c, range, s->plan, p))
      return -1;
  } else {
    p->kind = P_TOLERANCE;
    if (read_tolerance(c, tol, s->plan, p))
      return -1;
  }
  const iso_model *m = iso_problem_model(s->base);
  const iso_design *d = iso_problem_design(s->base);
  for (size_t k = 0; k < p->n_target; k++) {
    const target *t = &p->t[k];
    if (t->kind == T_ISO && s->action == ISO_SWEEP_OPTIMIZE) {
      size_t v = driven[t->index * ISO_FIELD_COUNT + (size_t)t->sub];
      if (v)
        return iso__pfail(c, f,
                          "%s.%s is driven by design variable '%s': with action optimize the "
                          "optimizer sets it (sweep design.%s.lo or design.%s.hi instead)",
                          m->iso[t->index].name, iso_field_name((iso_field)t->sub),
                          d->var[v - 1].name, d->var[v - 1].name, d->var[v - 1].name);
    }
    if (t->kind == T_DAMPING && p->kind == P_TOLERANCE) {
      double z[6];
      if (iso_model_get_damping(m, z) != ISO_OK)
        return iso__pfail(c, f, "a tolerance on damping.ratio needs a base problem with "
                                "damping");
      for (int j = 1; j < 6; j++)
        if (z[j] != z[0])
          return iso__pfail(c, f, "a tolerance on damping.ratio needs a uniform damping ratio "
                                  "in the base problem (it has ratios)");
    }
    s->has_body |= t->kind == T_MASS || t->kind == T_CG || t->kind == T_INERTIA;
    s->has_damping |= t->kind == T_DAMPING;
    s->has_bounds |= t->kind == T_LO || t->kind == T_HI;
  }
  return 0;
}

/* Merge sort of column indices by (name, index). */
static void sort_columns(char *const *names, size_t *idx, size_t *tmp, size_t n)
{
  for (size_t w = 1; w < n; w *= 2) {
    for (size_t lo = 0; lo < n; lo += 2 * w) {
      size_t mid = lo + w < n ? lo + w : n, hi = lo + 2 * w < n ? lo + 2 * w : n;
      size_t a = lo, b = mid, o = lo;
      while (a < mid && b < hi) {
        int cmp = strcmp(names[idx[a]], names[idx[b]]);
        tmp[o++] = (cmp < 0 || (cmp == 0 && idx[a] < idx[b])) ? idx[a++] : idx[b++];
      }
      while (a < mid)
        tmp[o++] = idx[a++];
      while (b < hi)
        tmp[o++] = idx[b++];
    }
    memcpy(idx, tmp, n * sizeof *idx);
  }
}

/* Column names, and the check that no column is set by two parameters. */
static int make_columns(iso_pctx *c, const ynode *params, iso_sweep *s)
{
  size_t n = 0;
  for (size_t i = 0; i < s->n_param; i++) {
    s->p[i].col = n;
    n += s->p[i].kind == P_TOLERANCE ? s->p[i].n_target : 1;
  }
  s->col = calloc(n, sizeof *s->col);
  size_t *owner = malloc(n * sizeof *owner), *idx = malloc(n * sizeof *idx),
         *tmp = malloc(n * sizeof *tmp);
  int rc = 0;
  if (!s->col || !owner || !idx || !tmp) {
    rc = iso__poom(c, params, "out of memory");
    goto done;
  }
  s->n_col = n;
  for (size_t i = 0; i < s->n_param && !rc; i++) {
    const param *p = &s->p[i];
    size_t k = p->kind == P_TOLERANCE ? p->n_target : 1;
    for (size_t j = 0; j < k && !rc; j++) {
      s->col[p->col + j] = p->kind == P_TOLERANCE ? target_name(s, &p->t[j]) : dup_str(p->label);
      owner[p->col + j] = i;
      if (!s->col[p->col + j])
        rc = iso__poom(c, params, "out of memory");
    }
  }
  if (rc)
    goto done;
  for (size_t j = 0; j < n; j++)
    idx[j] = j;
  sort_columns(s->col, idx, tmp, n);
  /* The earliest column that repeats an earlier one; indices ascend within
   * a name, so the one before it in sorted order is that name's first. */
  size_t dup = n, first = n;
  for (size_t j = 1; j < n; j++)
    if (strcmp(s->col[idx[j]], s->col[idx[j - 1]]) == 0 && (dup == n || idx[j] < dup)) {
      dup = idx[j];
      first = idx[j - 1];
    }
  if (dup < n) {
    const ynode *pn = params->item[owner[dup]];
    const ynode *fn = iso__pget(pn, "field");
    rc = iso__pfail(c, fn ? fn : pn, "column '%.80s' is set by two parameters (%zu and %zu)",
                    s->col[dup], owner[first] + 1, owner[dup] + 1);
  }
done:
  free(owner);
  free(idx);
  free(tmp);
  return rc;
}

static int make_plan(iso_pctx *c, const ynode *root, const ynode *params, iso_sweep *s)
{
  if (s->plan == ISO_PLAN_GRID) {
    double total = 1;
    for (size_t i = s->n_param; i-- > 0;) {
      param *p = &s->p[i];
      p->stride = (size_t)total;
      total *= (double)p->levels;
      if (total > MAX_GRID_CASES)
        return iso__pfail(c, params, "the grid has more than 10^9 cases (the product of every "
                                     "parameter's values or points)");
    }
    s->n_case = (size_t)total;
    return 0;
  }
  s->n_case = s->samples;
  if (s->plan != ISO_PLAN_LATIN_HYPERCUBE)
    return 0;
  size_t n_range = 0;
  for (size_t i = 0; i < s->n_param; i++)
    n_range += s->p[i].kind == P_RANGE;
  if ((double)n_range * (double)s->samples > MAX_LHS_ENTRIES)
    return iso__pfail(c, iso__pget(root, "samples"),
                      "latin_hypercube keeps samples x range parameters strata: %zu x %zu is "
                      "over the 10^8 limit",
                      s->samples, n_range);
  for (size_t i = 0; i < s->n_param; i++) {
    param *p = &s->p[i];
    if (p->kind != P_RANGE)
      continue;
    if (!(p->perm = malloc(s->samples * sizeof *p->perm)))
      return iso__poom(c, params, "out of memory for the latin hypercube strata");
    for (size_t k = 0; k < s->samples; k++)
      p->perm[k] = (uint32_t)k;
    /* Fisher-Yates from the stream (seed, PERM_TAG, parameter index). */
    rng r = rng_stream(s->seed, PERM_TAG, (uint64_t)i);
    for (size_t k = s->samples; k-- > 1;) {
      size_t j = (size_t)(rng_uniform(&r) * (double)(k + 1));
      if (j > k)
        j = k;
      uint32_t t = p->perm[k];
      p->perm[k] = p->perm[j];
      p->perm[j] = t;
    }
  }
  return 0;
}

static int read_outputs(iso_pctx *c, const ynode *n, iso_sweep *s)
{
  static const char *const names[] = {"frequencies_hz", "goals", "objective", "variables", NULL};
  const iso_design *d = iso_problem_design(s->base);
  if (!n) {
    s->outputs = ISO__SWEEP_OUT_FREQUENCIES;
    if (d)
      s->outputs |= ISO__SWEEP_OUT_GOALS | ISO__SWEEP_OUT_OBJECTIVE | ISO__SWEEP_OUT_VARIABLES;
    return 0;
  }
  if (iso__pexpect_seq(c, n, "outputs"))
    return -1;
  if (n->n == 0)
    return iso__pfail(c, n, "outputs must list at least one of frequencies_hz, goals, "
                            "objective, variables");
  for (size_t i = 0; i < n->n; i++) {
    const char *o;
    if (iso__pstring(c, n->item[i], "an output", &o))
      return -1;
    int k;
    for (k = 0; names[k]; k++)
      if (strcmp(o, names[k]) == 0)
        break;
    if (!names[k]) {
      const char *hint = nearest(o, names);
      if (hint)
        return iso__pfail(c, n->item[i], "unknown output '%.40s'; did you mean '%s'?", o, hint);
      return iso__pfail(c, n->item[i],
                        "unknown output '%.40s'; outputs are frequencies_hz, goals, objective, "
                        "variables",
                        o);
    }
    unsigned bit = 1u << k;
    if (s->outputs & bit)
      return iso__pfail(c, n->item[i], "output '%s' is listed twice", o);
    if (k > 0 && !d)
      return iso__pfail(c, n->item[i], "output '%s' needs a base problem with a design section",
                        o);
    s->outputs |= bit;
  }
  return 0;
}

/* Where the base problem is: relative paths are beside the sweep file. */
static char *resolve_base(const char *sweep_name, const char *base, int as_given)
{
  const char *slash = strrchr(sweep_name, '/');
  size_t dlen = !as_given && base[0] != '/' && slash ? (size_t)(slash - sweep_name) + 1 : 0;
  char *r = malloc(dlen + strlen(base) + 1);
  if (!r)
    return NULL;
  memcpy(r, sweep_name, dlen);
  strcpy(r + dlen, base);
  return r;
}

/* Loads the base problem (its bytes feed the fingerprint).  tol: a
 * tolerance study, whose read errors name the problem file itself. */
static iso_status load_base(iso_pctx *c, const ynode *at, const char *path, int tol,
                            iso_sweep *s, uint64_t *h)
{
  iso_diag bd;
  memset(&bd, 0, sizeof bd);
  snprintf(bd.file, sizeof bd.file, "%s", path);
  char *text;
  size_t len;
  iso_status st = iso__read_file(path, "problem file", &text, &len, &bd);
  if (st) {
    if (tol) {
      *c->diag = bd;
    } else {
      iso__pfail(c, at, "cannot read the base problem '%.400s': %s", path, bd.message);
    }
    return st;
  }
  *h = fnv1a_block(*h, text, len);
  st = iso_problem_load_string(path, text, len, &s->base, c->diag);
  free(text);
  return st;
}

/* Reads a sweep from text.  name: for diagnostics and for resolving a
 * relative base.  tol: a generated tolerance study of the problem file
 * name (the text has no base key: the path, whatever bytes it holds, is
 * not YAML), whose diagnostics all name that file: a read error or an
 * error inside it at its own position, anything else (the generated text
 * has no position the user could look up) at 1:1.  h: the fingerprint so
 * far, which the base problem's bytes complete. */
static iso_status load_text(const char *name, const char *text, size_t len, int tol,
                            uint64_t h, iso_sweep **out, iso_diag *diag)
{
  *out = NULL;
  snprintf(diag->file, sizeof diag->file, "%s", name);
  iso_status st = iso__check_text(text, len, diag);
  if (st)
    return st;
  ytree *tree = NULL;
  st = iso__ytree_parse(text, len, &tree, diag);
  if (st != ISO_OK) {
    iso__diag_sanitize(diag);
    return st;
  }
  static const char *const keys[] = {"base",       "action",  "plan", "samples", "seed",
                                     "parameters", "outputs", NULL};
  iso_pctx c = {diag, 0};
  const ynode *root = iso__ytree_root(tree), *n, *params = NULL;
  char *base_path = NULL;
  size_t *driven = NULL;
  int in_base = 0; /* the diagnostic is the base problem's own */
  iso_sweep *s = calloc(1, sizeof *s);
  st = ISO_EPARSE;
  if (!s) {
    iso__pfail(&c, root, "out of memory");
    st = ISO_ENOMEM;
    goto done;
  }
  s->seed = 1;
  if (iso__pexpect_map(&c, root, "the sweep file") ||
      iso__pcheck_keys(&c, root, "the sweep file", keys))
    goto done;
  const char *str;
  if ((n = iso__pget(root, "action"))) {
    if (iso__pstring(&c, n, "action", &str))
      goto done;
    static const char *const actions[] = {"modes", "optimize", "response", NULL};
    int k;
    for (k = 0; actions[k] && strcmp(str, actions[k]) != 0; k++)
      ;
    if (!actions[k]) {
      const char *hint = nearest(str, actions);
      if (hint)
        iso__pfail(&c, n, "unknown action '%.40s'; did you mean '%s'?", str, hint);
      else
        iso__pfail(&c, n, "unknown action '%.40s'; actions are modes, optimize, response", str);
      goto done;
    }
    s->action = (iso_sweep_action)k;
  }
  if ((n = iso__pget(root, "plan"))) {
    if (iso__pstring(&c, n, "plan", &str))
      goto done;
    static const char *const plans[] = {"grid", "latin_hypercube", "monte_carlo", NULL};
    int k;
    for (k = 0; plans[k] && strcmp(str, plans[k]) != 0; k++)
      ;
    if (!plans[k]) {
      const char *hint = nearest(str, plans);
      if (hint)
        iso__pfail(&c, n, "unknown plan '%.40s'; did you mean '%s'?", str, hint);
      else
        iso__pfail(&c, n, "unknown plan '%.40s'; plans are grid, latin_hypercube, monte_carlo",
                   str);
      goto done;
    }
    s->plan = (iso_sweep_plan)k;
  }
  double v;
  if ((n = iso__pget(root, "samples"))) {
    if (s->plan == ISO_PLAN_GRID) {
      iso__pfail(&c, n, "samples applies to plans latin_hypercube and monte_carlo; a grid "
                        "has one case per combination of values");
      goto done;
    }
    if (read_count(&c, n, "samples", 1, MAX_SAMPLES, &v))
      goto done;
    s->samples = (size_t)v;
  } else if (s->plan != ISO_PLAN_GRID) {
    iso__pfail(&c, root, "plan %s needs samples (the number of cases)",
               s->plan == ISO_PLAN_MONTE_CARLO ? "monte_carlo" : "latin_hypercube");
    goto done;
  }
  if ((n = iso__pget(root, "seed"))) {
    if (read_count(&c, n, "seed", 0, MAX_SEED, &v))
      goto done;
    s->seed = (uint64_t)v;
  }
  /* The base problem. */
  if (tol)
    str = name;
  else if (!(n = iso__prequire(&c, root, "the sweep file", "base")) ||
           iso__pstring(&c, n, "base", &str))
    goto done;
  if (!str[0]) {
    iso__pfail(&c, n, "base must name the base problem file");
    goto done;
  }
  if (!(base_path = resolve_base(name, str, tol))) {
    iso__pfail(&c, tol ? root : n, "out of memory");
    st = ISO_ENOMEM;
    goto done;
  }
  if ((st = load_base(&c, tol ? root : n, base_path, tol, s, &h)) != ISO_OK) {
    in_base = 1;
    goto done; /* an error inside the base keeps the base's FILE:LINE:COL */
  }
  snprintf(diag->file, sizeof diag->file, "%s", name);
  st = ISO_EPARSE;
  const iso_model *m = iso_problem_model(s->base);
  const iso_design *d = iso_problem_design(s->base);
  n = iso__pget(root, "action");
  if (s->action == ISO_SWEEP_OPTIMIZE && !d) {
    iso__pfail(&c, n, "action optimize needs a base problem with a design section");
    goto done;
  }
  if (s->action == ISO_SWEEP_RESPONSE && iso_problem_environment_count(s->base) == 0) {
    iso__pfail(&c, n, "action response needs a base problem with an environments section");
    goto done;
  }
  /* Parameters. */
  if (!(params = iso__prequire(&c, root, "the sweep file", "parameters")) ||
      iso__pexpect_seq(&c, params, "parameters"))
    goto done;
  if (params->n == 0) {
    iso__pfail(&c, params, "parameters must list at least one parameter");
    goto done;
  }
  if (!(s->p = calloc(params->n, sizeof *s->p)) || !(driven = driven_map(d, m->n_iso))) {
    iso__pfail(&c, params, "out of memory");
    st = ISO_ENOMEM;
    goto done;
  }
  for (size_t i = 0; i < params->n; i++) {
    s->n_param = i + 1;
    if (read_parameter(&c, params->item[i], i, s, driven))
      goto done;
    s->tolerance |= s->p[i].kind == P_TOLERANCE;
  }
  if (make_columns(&c, params, s) || make_plan(&c, root, params, s) ||
      read_outputs(&c, iso__pget(root, "outputs"), s))
    goto done;
  /* The isolators whose body-axis stiffness a case must recompute. */
  {
    unsigned char *mark = calloc(m->n_iso + 1, 1);
    if (!mark) {
      iso__pfail(&c, params, "out of memory");
      st = ISO_ENOMEM;
      goto done;
    }
    size_t count = 0;
    for (size_t i = 0; i < s->n_param; i++)
      for (size_t k = 0; k < s->p[i].n_target; k++) {
        const target *t = &s->p[i].t[k];
        if (t->kind == T_ISO && t->sub >= ISO_FIELD_KX && !mark[t->index]) {
          mark[t->index] = 1;
          count++;
        }
      }
    s->refresh = malloc((count + 1) * sizeof *s->refresh);
    if (!s->refresh) {
      free(mark);
      iso__pfail(&c, params, "out of memory");
      st = ISO_ENOMEM;
      goto done;
    }
    for (size_t i = 0; i < m->n_iso; i++)
      if (mark[i])
        s->refresh[s->n_refresh++] = i;
    free(mark);
  }
  s->fingerprint = h;
  st = ISO_OK;
done:
  if (st == ISO_EPARSE && c.oom)
    st = ISO_ENOMEM;
  if (st != ISO_OK) {
    if (tol && !in_base) {
      snprintf(diag->file, sizeof diag->file, "%s", name);
      diag->line = diag->column = 1;
    }
    iso__diag_sanitize(diag);
    iso_sweep_free(s);
    s = NULL;
  }
  free(driven);
  free(base_path);
  iso__ytree_free(tree);
  *out = s;
  return st;
}

iso_status iso_sweep_load(const char *path, iso_sweep **out, iso_diag *diag)
{
  *out = NULL;
  snprintf(diag->file, sizeof diag->file, "%s", path);
  char *text;
  size_t len;
  iso_status st = iso__read_file(path, "sweep file", &text, &len, diag);
  if (st)
    return st;
  /* The fingerprint: the sweep file's bytes, then the base problem's. */
  st = load_text(path, text, len, 0, fnv1a_block(FNV_OFFSET, text, len), out, diag);
  free(text);
  return st;
}

iso_status iso_sweep_tolerance(const char *problem_path, double relative, int uniform,
                               size_t samples, unsigned long seed, iso_sweep **out,
                               iso_diag *diag)
{
  *out = NULL;
  /* An argument out of range has no position in the file: 1:1, as for
   * the other errors about the whole file. */
  snprintf(diag->file, sizeof diag->file, "%s", problem_path ? problem_path : "");
  diag->line = diag->column = 1;
  if (!problem_path || !problem_path[0]) {
    snprintf(diag->message, sizeof diag->message, "no problem file given");
    return ISO_EINVAL;
  }
  if (!(relative > 0 && relative < 1)) {
    snprintf(diag->message, sizeof diag->message,
             "the relative tolerance must be in (0, 1), got %g", relative);
    return ISO_EINVAL;
  }
  if (samples < 1 || (double)samples > MAX_SAMPLES) {
    snprintf(diag->message, sizeof diag->message,
             "samples must be in [1, 10^8], got %zu", samples);
    return ISO_EINVAL;
  }
  if ((double)seed > MAX_SEED) {
    snprintf(diag->message, sizeof diag->message, "seed must be in [0, 2^53], got %lu", seed);
    return ISO_EINVAL;
  }
  /* The sweep file this study is, in memory, but for its base: the path
   * goes to load_text() as it is (a path is bytes, not YAML text). */
  char settings[256];
  int sl = snprintf(settings, sizeof settings,
                    "action: modes\nplan: monte_carlo\nsamples: %zu\nseed: %lu\n"
                    "parameters:\n  - {field: \"*.k*\", tolerance: {relative: %.17g, "
                    "distribution: %s}}\n",
                    samples, seed, relative, uniform ? "uniform" : "normal");
  /* The fingerprint: the settings (not the path: the same study run from
   * another directory is the same study), then the problem's bytes. */
  uint64_t h = fnv1a_block(FNV_OFFSET, "isolayout tolerance study\n", 26);
  h = fnv1a_block(h, settings, (size_t)sl);
  return load_text(problem_path, settings, (size_t)sl, 1, h, out, diag);
}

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
  double *v = values, *scratch = NULL, *lo = NULL, *hi = NULL, *x = NULL;
  size_t nv = bd ? bd->n_var : 0;
  if (!v && !(v = scratch = malloc((s->n_col + 1) * sizeof *v)))
    goto nomem;
  if (nv && !(lo = malloc(3 * nv * sizeof *lo)))
    goto nomem;
  hi = lo + nv;
  x = hi + nv;

  /* 1. The draws, in file order: values and ranges give their value,
   * tolerances a factor per target (turned into the value below). */
  rng r = rng_stream(s->seed, 0, (uint64_t)i);
  for (size_t k = 0; k < s->n_param; k++) {
    const param *p = &s->p[k];
    double u;
    size_t level;
    switch (p->kind) {
    case P_VALUES:
      if (s->plan == ISO_PLAN_GRID) {
        level = (i / p->stride) % p->levels;
      } else {
        level = (size_t)(rng_uniform(&r) * (double)p->n_values);
        if (level >= p->n_values)
          level = p->n_values - 1;
      }
      v[p->col] = p->values[level];
      break;
    case P_RANGE:
      if (s->plan == ISO_PLAN_GRID) {
        v[p->col] = range_level(p, (i / p->stride) % p->levels);
      } else if (s->plan == ISO_PLAN_LATIN_HYPERCUBE) {
        u = ((double)p->perm[i] + rng_uniform(&r)) / (double)s->samples;
        if (u >= 1)
          u = nextafter(1.0, 0.0);
        v[p->col] = range_at(p, u);
      } else {
        v[p->col] = range_at(p, rng_uniform(&r));
      }
      break;
    case P_TOLERANCE:
      for (size_t t = 0; t < p->n_target; t++)
        v[p->col + t] = p->uniform ? 1.0 + p->relative * (2.0 * rng_uniform(&r) - 1.0)
                                   : 1.0 + p->relative / 3.0 * rng_normal(&r);
      break;
    }
  }

  case_err e = {ISO_OK, message, message_size};

  /* 2. Design bounds (file order), then each start clamped into its
   * bounds. */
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
    if (s->has_bounds) {
      if (!(isfinite(lo[j]) && isfinite(hi[j]) && lo[j] < hi[j])) {
        CASE_FAIL(&e, "design.%s: bounds [%g, %g] are empty (the lower must be below the upper)",
                  var->name, lo[j], hi[j]);
        lo[j] = var->lo;
        hi[j] = var->hi;
      }
      for (size_t l = 0; l < var->n_links; l++) {
        const iso_link *k = &var->links[l];
        double lowest = k->sign > 0 ? lo[j] : -hi[j];
        if (k->field >= ISO_FIELD_KX && k->field <= ISO_FIELD_KZ && lowest < 0) {
          CASE_FAIL(&e, "design.%s: bounds [%g, %g] allow a negative stiffness (%s.%s = %g)",
                    var->name, lo[j], hi[j], bm->iso[k->isolator].name,
                    iso_field_name(k->field), lowest);
          lo[j] = var->lo;
          hi[j] = var->hi;
          break;
        }
      }
    }
    x[j] = var->start < lo[j] ? lo[j] : var->start > hi[j] ? hi[j] : var->start;
  }
  if (d)
    for (size_t j = 0; j < nv; j++) {
      d->var[j].lo = d->pub[j].lo = lo[j];
      d->var[j].hi = d->pub[j].hi = hi[j];
      d->var[j].start = d->pub[j].start = x[j];
    }

  /* 3. The isolator fields the sweep sets go back to the base's values
   * (the caller may reuse m), then the design start drives its fields. */
  for (size_t k = 0; k < s->n_param; k++) {
    const param *p = &s->p[k];
    for (size_t t = 0; t < p->n_target; t++) {
      const target *tg = &p->t[t];
      if (tg->kind == T_ISO) {
        iso_field f = (iso_field)tg->sub;
        *iso__field_slot(&m->iso[tg->index], f) = iso_model_get_field(bm, tg->index, f);
      } else if (tg->kind == T_LIMIT) {
        m->iso[tg->index].rated_load = bm->iso[tg->index].rated_load;
        m->iso[tg->index].sway_space = bm->iso[tg->index].sway_space;
      }
    }
  }
  if (bd && iso_design_apply(bd, x, m) != ISO_OK)
    CASE_FAIL(&e, "design start: %s", iso_model_errmsg(m));

  /* 4. Body, isolator and damping fields in file order; a tolerance
   * multiplies the value the field has at that point. */
  double mass = bm->mass, cg[3], J[3][3], zeta[6];
  memcpy(cg, bm->cg, sizeof cg);
  memcpy(J, bm->inertia, sizeof J);
  if (bm->has_damping)
    memcpy(zeta, bm->zeta, sizeof zeta);
  else
    memset(zeta, 0, sizeof zeta);
  for (size_t k = 0; k < s->n_param; k++) {
    const param *p = &s->p[k];
    int tol = p->kind == P_TOLERANCE;
    for (size_t t = 0; t < p->n_target; t++) {
      const target *tg = &p->t[t];
      double *slot = NULL, sign = 1;
      switch (tg->kind) {
      case T_MASS:
        slot = &mass;
        break;
      case T_CG:
        slot = &cg[tg->sub];
        break;
      case T_INERTIA:
        slot = &J[inertia_row[tg->sub]][inertia_colm[tg->sub]];
        sign = tg->sub >= 3 ? -1 : 1; /* products enter the tensor negated */
        break;
      case T_ISO:
        slot = iso__field_slot(&m->iso[tg->index], (iso_field)tg->sub);
        break;
      case T_LIMIT:
        slot = tg->sub ? &m->iso[tg->index].sway_space : &m->iso[tg->index].rated_load;
        break;
      case T_DAMPING:
        slot = &zeta[0];
        break;
      case T_LO:
      case T_HI:
        continue;
      }
      double val = tol ? sign * *slot * v[p->col + t] : v[p->col];
      if (tol)
        v[p->col + t] = val;
      if (tg->kind == T_ISO) {
        const char *fn = iso_field_name((iso_field)tg->sub), *in = m->iso[tg->index].name;
        if (!isfinite(val)) {
          CASE_FAIL(&e, "%s of %s must be finite", fn, in);
          continue;
        }
        if (tg->sub >= ISO_FIELD_KX && tg->sub <= ISO_FIELD_KZ && val < 0) {
          CASE_FAIL(&e, "%s of %s must be >= 0, got %g", fn, in, val);
          continue;
        }
      } else if (tg->kind == T_LIMIT && !(isfinite(val) && val >= 0)) {
        CASE_FAIL(&e, "%s of %s must be finite and >= 0 (0 = no limit), got %g",
                  tg->sub ? "sway_space" : "rated_load", m->iso[tg->index].name, val);
        continue;
      }
      *slot = sign * val;
      if (tg->kind == T_INERTIA)
        J[inertia_colm[tg->sub]][inertia_row[tg->sub]] = sign * val;
      if (tg->kind == T_DAMPING)
        for (int j = 1; j < 6; j++)
          zeta[j] = val;
    }
  }
  for (size_t k = 0; k < s->n_refresh; k++)
    iso__mount_refresh(&m->iso[s->refresh[k]]);
  if (s->has_body) {
    if (iso_model_set_mass(m, mass) != ISO_OK)
      CASE_FAIL(&e, "body.mass: %s", iso_model_errmsg(m));
    if (iso_model_set_cg(m, cg) != ISO_OK)
      CASE_FAIL(&e, "body.cg: %s", iso_model_errmsg(m));
    if (iso_model_set_inertia(m, (const double(*)[3])J) != ISO_OK)
      CASE_FAIL(&e, "body.inertia: %s", iso_model_errmsg(m));
  }
  if (s->has_damping && iso_model_set_damping(m, zeta) != ISO_OK)
    CASE_FAIL(&e, "damping.ratio: %s", iso_model_errmsg(m));
  free(scratch);
  free(lo);
  return e.st;
nomem:
  free(scratch);
  free(lo);
  set_msg(message, message_size, "out of memory");
  return ISO_ENOMEM;
}
