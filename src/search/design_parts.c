/*
 * design_parts.c - the design's discrete variables and its catalog
 * (isolayout/design.h, docs/optimizer.md "Parts"): accessors, applying a
 * choice of parts to a model, the number of combinations, copies.  The
 * reader is src/io/part_read.c.
 *
 * A choice c[k] makes every isolator of discrete variable k the catalog
 * part parts[c[k]] (iso_model_apply_part(): the fields the part lists,
 * and its name).  The continuous variables are applied after it
 * (iso_design_apply()), so a field that both drive is the continuous
 * variable's.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "design_int.h"
#include "model_int.h"

size_t iso_design_discrete_count(const iso_design *d) { return d->n_disc; }
const iso_discrete *iso_design_discrete(const iso_design *d, size_t i)
{
  return i < d->n_disc ? &d->dpub[i] : NULL;
}
size_t iso_design_part_count(const iso_design *d) { return d->n_part; }
const iso_part *iso_design_part(const iso_design *d, size_t i)
{
  return i < d->n_part ? &d->part[i] : NULL;
}

iso_status iso_design_apply_parts(const iso_design *d, const size_t *choice, iso_model *m)
{
  if (!d || !m)
    return ISO_EINVAL;
  for (size_t k = 0; k < d->n_disc; k++) {
    const iso_disc_int *v = &d->disc[k];
    size_t c = choice ? choice[k] : v->start;
    if (c >= v->n_parts)
      return ISO_EINVAL;
    const iso_part *p = &d->part[v->parts[c]];
    for (size_t i = 0; i < v->n_iso; i++) {
      iso_status st = iso_model_apply_part(m, v->iso[i], p);
      if (st)
        return st;
    }
  }
  return ISO_OK;
}

size_t iso_design_combinations(const iso_design *d)
{
  size_t n = 1;
  for (size_t k = 0; k < d->n_disc; k++) {
    size_t p = d->disc[k].n_parts;
    if (p && n > SIZE_MAX / p)
      return SIZE_MAX;
    n *= p;
  }
  return n;
}

static double lerp(double a, double b, double w) { return a + w * (b - a); }

/* Runs inside the objective of the relaxed search: no allocation. */
void iso__design_relax_apply(const iso_design *d, size_t k, double t, iso_model *m)
{
  const iso_disc_int *v = &d->disc[k];
  double top = (double)(v->n_parts - 1);
  t = t < 0 ? 0 : t > top ? top : t;
  size_t i0 = (size_t)t;
  if (i0 + 1 >= v->n_parts)
    i0 = v->n_parts > 1 ? v->n_parts - 2 : 0;
  size_t i1 = v->n_parts > 1 ? i0 + 1 : i0;
  double w = t - (double)i0;
  const iso_part *a = &d->part[v->parts[i0]], *b = &d->part[v->parts[i1]];
  for (size_t j = 0; j < v->n_iso; j++) {
    iso_mount *mt = &m->iso[v->iso[j]];
    for (int l = 0; l < 3; l++) {
      if (a->fields & ISO_PART_STIFFNESS)
        mt->k[l] = lerp(a->stiffness[l], b->stiffness[l], w);
      if (a->fields & ISO_PART_STATIC_STIFFNESS)
        mt->ks[l] = lerp(a->static_stiffness[l], b->static_stiffness[l], w);
    }
    if (a->fields & ISO_PART_STATIC_STIFFNESS) {
      mt->has_ks = 1;
      mt->dyn_factor = 0;
    }
    if (a->fields & ISO_PART_DYNAMIC_FACTOR) {
      mt->has_ks = 0;
      mt->dyn_factor = lerp(a->dynamic_factor, b->dynamic_factor, w);
    }
    if (a->fields & ISO_PART_RATED_LOAD)
      mt->rated_load = lerp(a->rated_load, b->rated_load, w);
    if (a->fields & ISO_PART_SWAY_SPACE)
      mt->sway_space = lerp(a->sway_space, b->sway_space, w);
    if (a->fields & ISO_PART_LOSS_FACTOR)
      mt->loss = lerp(a->loss_factor, b->loss_factor, w);
    strcpy(mt->part, (w < 0.5 ? a : b)->name);
    iso__mount_refresh(mt);
  }
}

/* ---- memory ---------------------------------------------------------------- */

void iso__design_parts_free(iso_design *d)
{
  for (size_t k = 0; k < d->n_disc; k++) {
    free(d->disc[k].name);
    free(d->disc[k].parts);
    free(d->disc[k].iso);
  }
  free(d->disc);
  free(d->dpub);
  for (size_t i = 0; i < d->n_part; i++)
    free((char *)d->part[i].name);
  free(d->part);
  d->disc = NULL;
  d->dpub = NULL;
  d->part = NULL;
  d->n_disc = d->n_part = 0;
}

static void *dup_bytes(const void *s, size_t n)
{
  void *t = malloc(n ? n : 1);
  if (t && n)
    memcpy(t, s, n);
  return t;
}

int iso__design_parts_clone(const iso_design *d, iso_design *c)
{
  if (d->n_part) {
    if (!(c->part = calloc(d->n_part, sizeof *c->part)))
      return -1;
    for (size_t i = 0; i < d->n_part; i++) {
      c->part[i] = d->part[i];
      c->part[i].name = NULL;
      c->n_part = i + 1;
      if (!(c->part[i].name = dup_bytes(d->part[i].name, strlen(d->part[i].name) + 1)))
        return -1;
    }
  }
  if (!d->n_disc)
    return 0;
  c->disc = calloc(d->n_disc, sizeof *c->disc);
  c->dpub = calloc(d->n_disc, sizeof *c->dpub);
  if (!c->disc || !c->dpub)
    return -1;
  for (size_t k = 0; k < d->n_disc; k++) {
    const iso_disc_int *v = &d->disc[k];
    iso_disc_int *w = &c->disc[k];
    c->n_disc = k + 1;
    *w = (iso_disc_int){NULL, v->n_parts, NULL, v->n_iso, NULL, v->start};
    w->name = dup_bytes(v->name, strlen(v->name) + 1);
    w->parts = dup_bytes(v->parts, v->n_parts * sizeof *v->parts);
    w->iso = dup_bytes(v->iso, v->n_iso * sizeof *v->iso);
    if (!w->name || !w->parts || !w->iso)
      return -1;
    c->dpub[k] = (iso_discrete){w->name, w->n_parts, w->parts, w->n_iso, w->iso, w->start};
  }
  return 0;
}
