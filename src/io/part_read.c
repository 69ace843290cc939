/*
 * part_read.c - the parts of a problem file (docs/problem-format.md
 * "Catalog", docs/optimizer.md "Parts"):
 *
 *   catalog:
 *     - {part: G-100, stiffness: [kx, ky, kz], rated_load, sway_space,
 *        static_stiffness: [..] | dynamic_factor, loss_factor}
 *   isolators:
 *     - {name: FL, position: [..], part: G-100}
 *   design:
 *     variables:
 *       - {name: front, parts: [G-100, G-200], set: [FL, FR], start: G-100}
 *
 * A part sets every field it lists; an isolator that names a part must not
 * give those fields itself (nor an isolator in a discrete variable's set,
 * whose part the search chooses).  The parts of one discrete variable list
 * the same fields, so that every choice sets the same ones.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "design_read_int.h"
#include "model_int.h"

/* The part fields and the keys that give them. */
static const struct {
  unsigned bit;
  const char *key;
} part_keys[] = {
    {ISO_PART_STIFFNESS, "stiffness"},
    {ISO_PART_RATED_LOAD, "rated_load"},
    {ISO_PART_SWAY_SPACE, "sway_space"},
    {ISO_PART_STATIC_STIFFNESS, "static_stiffness"},
    {ISO_PART_DYNAMIC_FACTOR, "dynamic_factor"},
    {ISO_PART_LOSS_FACTOR, "loss_factor"},
};
#define N_PART_KEYS (sizeof part_keys / sizeof part_keys[0])

/* Static stiffness and dynamic factor are two ways to give one thing: a
 * part that gives either sets both. */
static unsigned covers(unsigned fields)
{
  if (fields & (ISO_PART_STATIC_STIFFNESS | ISO_PART_DYNAMIC_FACTOR))
    fields |= ISO_PART_STATIC_STIFFNESS | ISO_PART_DYNAMIC_FACTOR;
  return fields;
}

static int read_vec3(iso_pctx *c, const ynode *v, const char *what, double out[3])
{
  if (iso__pvector(c, v, what, 3, out))
    return -1;
  for (int i = 0; i < 3; i++)
    if (!(out[i] >= 0 && isfinite(out[i])))
      return iso__pfail(c, v->item[i], "%s must be finite and >= 0, got %g", what, out[i]);
  return 0;
}

static int read_scalar(iso_pctx *c, const ynode *v, const char *what, double lo, double *out)
{
  if (iso__pnumber(c, v, what, out))
    return -1;
  if (!(*out >= lo && isfinite(*out)))
    return iso__pfail(c, v, "%s must be finite and >= %g, got %g", what, lo, *out);
  return 0;
}

static int read_part(iso_pctx *c, const ynode *n, size_t i, iso_catalog *cat)
{
  static const char *const keys[] = {"part",       "stiffness",        "rated_load",
                                     "sway_space", "static_stiffness", "dynamic_factor",
                                     "loss_factor", NULL};
  char what[48];
  snprintf(what, sizeof what, "catalog entry %zu", i + 1);
  if (iso__pexpect_map(c, n, what) || iso__pcheck_keys(c, n, what, keys))
    return -1;
  iso_part *p = &cat->part[i];
  const ynode *e;
  if (!(e = iso__prequire(c, n, what, "part")) || iso__pstring(c, e, "part name", &p->name))
    return -1;
  if (!p->name[0] || strlen(p->name) >= ISO_PART_NAME_MAX)
    return iso__pfail(c, e, "a part name has 1 to %d characters", ISO_PART_NAME_MAX - 1);
  for (size_t j = 0; j < i; j++)
    if (strcmp(cat->part[j].name, p->name) == 0)
      return iso__pfail(c, e, "duplicate part '%s' in the catalog", p->name);
  if (iso__pget(n, "static_stiffness") && iso__pget(n, "dynamic_factor"))
    return iso__pfail(c, n, "part '%s' gives both static_stiffness and dynamic_factor; give "
                            "one (dynamic_factor = stiffness / static_stiffness)", p->name);
  if ((e = iso__pget(n, "stiffness")) && read_vec3(c, e, "stiffness", p->stiffness))
    return -1;
  if ((e = iso__pget(n, "rated_load")) && read_scalar(c, e, "rated_load", 0, &p->rated_load))
    return -1;
  if ((e = iso__pget(n, "sway_space")) && read_scalar(c, e, "sway_space", 0, &p->sway_space))
    return -1;
  if ((e = iso__pget(n, "static_stiffness")) &&
      read_vec3(c, e, "static_stiffness", p->static_stiffness))
    return -1;
  if ((e = iso__pget(n, "dynamic_factor")) &&
      read_scalar(c, e, "dynamic_factor", 1, &p->dynamic_factor))
    return -1;
  if ((e = iso__pget(n, "loss_factor")) && read_scalar(c, e, "loss_factor", 0, &p->loss_factor))
    return -1;
  for (size_t k = 0; k < N_PART_KEYS; k++)
    if (iso__pget(n, part_keys[k].key))
      p->fields |= part_keys[k].bit;
  if (!p->fields)
    return iso__pfail(c, n, "part '%s' sets no field (stiffness, rated_load, sway_space, "
                            "static_stiffness, dynamic_factor, loss_factor)", p->name);
  return 0;
}

int iso__catalog_read(iso_pctx *c, const ynode *n, iso_catalog *cat)
{
  memset(cat, 0, sizeof *cat);
  if (!n)
    return 0;
  if (iso__pexpect_seq(c, n, "catalog"))
    return -1;
  if (n->n == 0)
    return iso__pfail(c, n, "catalog must list at least one part");
  if (!(cat->part = calloc(n->n, sizeof *cat->part)))
    return iso__poom(c, n, "out of memory");
  cat->n = n->n;
  for (size_t i = 0; i < n->n; i++)
    if (read_part(c, n->item[i], i, cat))
      return -1;
  return 0;
}

void iso__catalog_free(iso_catalog *cat)
{
  free(cat->part);
  free(cat->own);
  free(cat->iso_part);
  memset(cat, 0, sizeof *cat);
}

int iso__catalog_isolators(iso_pctx *c, const ynode *at, iso_catalog *cat, size_t n_iso)
{
  cat->own = calloc(n_iso ? n_iso : 1, sizeof *cat->own);
  cat->iso_part = calloc(n_iso ? n_iso : 1, sizeof *cat->iso_part);
  if (!cat->own || !cat->iso_part)
    return iso__poom(c, at, "out of memory");
  cat->n_iso = n_iso;
  return 0;
}

/* The catalog part named name, or NULL (*index its position). */
static const iso_part *find_part(const iso_catalog *cat, const char *name, size_t *index)
{
  for (size_t i = 0; i < cat->n; i++)
    if (strcmp(cat->part[i].name, name) == 0) {
      if (index)
        *index = i;
      return &cat->part[i];
    }
  return NULL;
}

/* "unknown part 'X'" with the nearest catalog name when it is close. */
static int unknown_part(iso_pctx *c, const ynode *e, const iso_catalog *cat, const char *name)
{
  if (!cat->n)
    return iso__pfail(c, e, "part '%s' is not in the catalog: the file has no catalog "
                            "section", name);
  size_t best = 0, bd = (size_t)-1;
  for (size_t i = 0; i < cat->n; i++) {
    size_t dd = iso__edit_distance(name, cat->part[i].name);
    if (dd < bd)
      bd = dd, best = i;
  }
  if (iso__pnear(name, bd))
    return iso__pfail(c, e, "unknown part '%s'; did you mean '%s'?", name,
                      cat->part[best].name);
  return iso__pfail(c, e, "unknown part '%s' (the catalog has %zu parts)", name, cat->n);
}

int iso__isolator_part(iso_pctx *c, const ynode *map, const iso_catalog *cat,
                       const iso_part **part, unsigned *own)
{
  *part = NULL;
  *own = 0;
  for (size_t k = 0; k < N_PART_KEYS; k++)
    if (iso__pget(map, part_keys[k].key))
      *own |= part_keys[k].bit;
  const ynode *e = iso__pget(map, "part");
  if (!e)
    return 0;
  const char *name;
  if (iso__pstring(c, e, "part", &name))
    return -1;
  if (!(*part = find_part(cat, name, NULL)))
    return unknown_part(c, e, cat, name);
  unsigned clash = covers((*part)->fields) & *own;
  for (size_t k = 0; k < N_PART_KEYS; k++)
    if (clash & part_keys[k].bit)
      return iso__pfail(c, iso__pget(map, part_keys[k].key),
                        "%s is set by part '%s'; an isolator that names a part does not "
                        "give the fields the part sets",
                        part_keys[k].key, name);
  return 0;
}

/* parts: [..] of a discrete variable into v (catalog indices). */
static int read_part_list(iso_pctx *c, const ynode *e, iso_disc_int *v, const iso_catalog *cat)
{
  if (iso__pexpect_seq(c, e, "parts"))
    return -1;
  if (e->n == 0)
    return iso__pfail(c, e, "parts must list at least one part");
  if (!(v->parts = calloc(e->n, sizeof *v->parts)))
    return iso__poom(c, e, "out of memory");
  for (size_t i = 0; i < e->n; i++) {
    const char *name;
    if (iso__pstring(c, e->item[i], "part", &name))
      return -1;
    if (!find_part(cat, name, &v->parts[i]))
      return unknown_part(c, e->item[i], cat, name);
    for (size_t j = 0; j < i; j++)
      if (v->parts[j] == v->parts[i])
        return iso__pfail(c, e->item[i], "part '%s' is listed twice", name);
    if (cat->part[v->parts[i]].fields != cat->part[v->parts[0]].fields)
      return iso__pfail(c, e->item[i], "part '%s' does not set the same fields as '%s'; "
                                       "the parts of a variable set the same fields, so "
                                       "that every choice sets them all",
                        name, cat->part[v->parts[0]].name);
    v->n_parts = i + 1;
  }
  return 0;
}

/* One set entry (an isolator name, or "*" for every isolator). */
static int add_isolator(iso_pctx *c, const ynode *e, const iso_design *d, size_t k, size_t i,
                        const iso_catalog *cat, const iso_model *m, size_t *owner,
                        const iso_part *p0)
{
  iso_disc_int *v = &d->disc[k];
  if (owner[i] == k + 1)
    return iso__pfail(c, e, "isolator '%s' is listed twice in variable '%s'", m->iso[i].name,
                      v->name);
  if (owner[i])
    return iso__pfail(c, e, "isolator '%s' is already chosen by variable '%s'; an isolator "
                            "can have only one part variable",
                      m->iso[i].name, d->disc[owner[i] - 1].name);
  unsigned clash = covers(p0->fields) & cat->own[i];
  for (size_t f = 0; f < N_PART_KEYS; f++)
    if (clash & part_keys[f].bit)
      return iso__pfail(c, e, "isolator '%s' gives %s, which the parts of variable '%s' set; "
                              "leave it to the part",
                        m->iso[i].name, part_keys[f].key, v->name);
  owner[i] = k + 1;
  v->iso[v->n_iso++] = i;
  return 0;
}

static int read_iso_set(iso_pctx *c, const ynode *e, iso_design *d, size_t k,
                        const iso_catalog *cat, const iso_model *m, size_t *owner)
{
  iso_disc_int *v = &d->disc[k];
  if (iso__pexpect_seq(c, e, "set"))
    return -1;
  if (e->n == 0)
    return iso__pfail(c, e, "set must name at least one isolator");
  if (!(v->iso = calloc(m->n_iso, sizeof *v->iso)))
    return iso__poom(c, e, "out of memory");
  const iso_part *p0 = &cat->part[v->parts[0]];
  for (size_t j = 0; j < e->n; j++) {
    const char *s;
    if (iso__pstring(c, e->item[j], "a set entry", &s))
      return -1;
    if (strchr(s, '.'))
      return iso__pfail(c, e->item[j], "set entry '%s': a part variable's set names "
                                       "isolators (FL, or * for all), not fields", s);
    size_t i;
    if (strcmp(s, "*") == 0) {
      for (i = 0; i < m->n_iso; i++)
        if (add_isolator(c, e->item[j], d, k, i, cat, m, owner, p0))
          return -1;
      continue;
    }
    if (iso_model_find_isolator(m, s, &i))
      return iso__pfail(c, e->item[j], "no isolator named '%s'", s);
    if (add_isolator(c, e->item[j], d, k, i, cat, m, owner, p0))
      return -1;
  }
  return 0;
}

/* The start: `start:`, else the part the set's first isolator names when
 * the list has it, else the list's first. */
static int read_start(iso_pctx *c, const ynode *n, iso_disc_int *v, const iso_catalog *cat)
{
  const ynode *e = iso__pget(n, "start");
  v->start = 0;
  if (!e) {
    const iso_part *own = cat->iso_part[v->iso[0]];
    for (size_t i = 0; own && i < v->n_parts; i++)
      if (&cat->part[v->parts[i]] == own)
        v->start = i;
    return 0;
  }
  const char *s;
  if (iso__pstring(c, e, "start", &s))
    return -1;
  for (size_t i = 0; i < v->n_parts; i++)
    if (strcmp(cat->part[v->parts[i]].name, s) == 0) {
      v->start = i;
      return 0;
    }
  return iso__pfail(c, e, "start '%s' of variable '%s' is not one of its parts", s, v->name);
}

int iso__discrete_read(iso_pctx *c, const ynode *n, iso_design *d, size_t k,
                       const iso_catalog *cat, const iso_model *m, size_t *owner)
{
  static const char *const keys[] = {"name", "parts", "set", "start", NULL};
  char what[64];
  snprintf(what, sizeof what, "part variable %zu", k + 1);
  if (iso__pcheck_keys(c, n, what, keys))
    return -1;
  iso_disc_int *v = &d->disc[k];
  d->n_disc = k + 1;
  const ynode *e;
  const char *name;
  if (!(e = iso__prequire(c, n, what, "name")) || iso__pstring(c, e, "variable name", &name))
    return -1;
  if (!(v->name = malloc(strlen(name) + 1)))
    return iso__poom(c, e, "out of memory");
  strcpy(v->name, name);
  if (!(e = iso__prequire(c, n, what, "parts")) || read_part_list(c, e, v, cat))
    return -1;
  if (!(e = iso__prequire(c, n, what, "set")) || read_iso_set(c, e, d, k, cat, m, owner))
    return -1;
  if (read_start(c, n, v, cat))
    return -1;
  d->dpub[k] = (iso_discrete){v->name, v->n_parts, v->parts, v->n_iso, v->iso, v->start};
  return 0;
}

int iso__design_catalog_copy(iso_pctx *c, const ynode *at, iso_design *d,
                             const iso_catalog *cat)
{
  if (!cat->n)
    return 0;
  if (!(d->part = calloc(cat->n, sizeof *d->part)))
    return iso__poom(c, at, "out of memory");
  for (size_t i = 0; i < cat->n; i++) {
    d->part[i] = cat->part[i];
    d->part[i].name = NULL;
    d->n_part = i + 1;
    char *s = malloc(strlen(cat->part[i].name) + 1);
    if (!s)
      return iso__poom(c, at, "out of memory");
    strcpy(s, cat->part[i].name);
    d->part[i].name = s;
  }
  return 0;
}
