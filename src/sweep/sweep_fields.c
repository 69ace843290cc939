/*
 * sweep_fields.c - the field paths of sweep parameters ("body.mass",
 * "*.kz", "design.kv.bounds", ...) resolved into targets, and a target's
 * column name (sweep_def_int.h).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "design_int.h"
#include "model_int.h"
#include "problem_int.h"
#include "sweep_def_int.h"
#include "sweep_int.h"
#include "util_int.h"

static const char *const body_paths[] = {
    "body.mass",        "body.cg.x",        "body.cg.y",         "body.cg.z",
    "body.inertia.Jx",  "body.inertia.Jy",  "body.inertia.Jz",   "body.inertia.Jxy",
    "body.inertia.Jxz", "body.inertia.Jyz", "damping.ratio",     NULL};
static const char *const inertia_names[6] = {"Jx", "Jy", "Jz", "Jxy", "Jxz", "Jyz"};
static const char *const iso_fields[] = {"x",  "y",  "z",  "kx",         "ky",         "kz",
                                         "rx", "ry", "rz", "rated_load", "sway_space", "k*",
                                         "loss_factor", "dynamic_factor", NULL};

/* The closest of a NULL-terminated list, or NULL when none is close. */
const char *iso__sweep_nearest(const char *word, const char *const *cands)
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
  const char *hint = iso__sweep_nearest(path, body_paths);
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
    const char *hint = iso__sweep_nearest(fname, iso_fields);
    if (hint)
      return iso__pfail(c, at, "unknown isolator field '%.40s' in '%.80s'; did you mean '%s'?",
                        fname, path, hint);
    return iso__pfail(c, at,
                      "unknown isolator field '%.40s' in '%.80s'; fields are x y z kx ky kz "
                      "rx ry rz rated_load sway_space loss_factor dynamic_factor and k* (kx, "
                      "ky and kz)",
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
      rc = push_target(c, at, p, cap, T_LIMIT, f < 11 ? f - 9 : f - 10, i);
    else
      rc = push_target(c, at, p, cap, T_ISO, f, i);
    if (rc)
      return -1;
  }
  return 0;
}

int iso__sweep_read_path(iso_pctx *c, const ynode *at, const char *path,
                         const iso_problem *base, param *p)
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
char *iso__sweep_target_name(const iso_sweep *s, const target *t)
{
  const iso_model *m = iso_problem_model(s->base);
  const iso_design *d = iso_problem_design(s->base);
  char buf[64];
  const char *pre = NULL, *suf = NULL;
  switch (t->kind) {
  case T_MASS:
    return iso__strdup("body.mass");
  case T_CG:
    snprintf(buf, sizeof buf, "body.cg.%c", "xyz"[t->sub]);
    return iso__strdup(buf);
  case T_INERTIA:
    snprintf(buf, sizeof buf, "body.inertia.%s", inertia_names[t->sub]);
    return iso__strdup(buf);
  case T_DAMPING:
    return iso__strdup("damping.ratio");
  case T_ISO:
    pre = m->iso[t->index].name;
    suf = iso_field_name((iso_field)t->sub);
    break;
  case T_LIMIT:
    pre = m->iso[t->index].name;
    suf = iso__limit_names[t->sub];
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

