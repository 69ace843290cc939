/*
 * design.c - the design (see isolayout/design.h): its variables applied to
 * a model (the optimizer's hot path: no allocation), accessors, clone and
 * bounds.  The reader of the `design:` section is design_read.c.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "design_int.h"
#include "env_int.h"
#include "isolayout/design.h"
#include "isolayout/frames.h"
#include "model_int.h"

static const char *const goal_names[ISO_GOAL_KIND_COUNT] = {
    "band", "target", "decoupling", "separation", "tra", "grms", "peak_acceleration", "sway",
    "isolator_load", "static_deflection", "transmissibility", "mount_force",
    "transmitted_force"};

const char *iso_goal_kind_name(iso_goal_kind k)
{
  return k >= 0 && k < ISO_GOAL_KIND_COUNT ? goal_names[k] : "?";
}

const char *iso_goal_describe(const iso_goal *g, char *buf, size_t n)
{
  switch (g->kind) {
  case ISO_GOAL_BAND:
    if (g->dof >= 0)
      snprintf(buf, n, "band: mode of DOF %s in [%g, %g] Hz", iso_dof_name(g->dof), g->min_hz,
               g->max_hz);
    else if (g->modes == 0x3f)
      snprintf(buf, n, "band: all modes in [%g, %g] Hz", g->min_hz, g->max_hz);
    else {
      int len = snprintf(buf, n, "band: modes");
      for (int j = 0; j < 6 && len < (int)n; j++)
        if ((g->modes >> j) & 1u)
          len += snprintf(buf + len, n - (size_t)len, " %d", j + 1);
      if (len < (int)n)
        snprintf(buf + len, n - (size_t)len, " in [%g, %g] Hz", g->min_hz, g->max_hz);
    }
    break;
  case ISO_GOAL_TARGET:
    snprintf(buf, n, "target: mode %d at %g Hz +/- %g %%", g->mode + 1, g->hz,
             100 * g->tolerance);
    break;
  case ISO_GOAL_DECOUPLING:
    snprintf(buf, n, "decoupling: KED share >= %g%s%s%s", g->min_fraction,
             g->dofs == 0x3f ? " (all modes)" : " (selected DOFs)",
             g->frame.kind != ISO_FRAME_MODEL ? ", frame " : "",
             g->frame.kind != ISO_FRAME_MODEL ? iso_frame_kind_name(g->frame.kind) : "");
    break;
  case ISO_GOAL_SEPARATION:
    snprintf(buf, n, "separation: consecutive ratio >= %g", g->min_ratio);
    break;
  case ISO_GOAL_TRA:
    snprintf(buf, n, "tra: roll mode's share of rotation about the TRA >= %g", g->min_fraction);
    break;
  case ISO_GOAL_GRMS:
  case ISO_GOAL_PEAK_ACCELERATION:
  case ISO_GOAL_SWAY:
  case ISO_GOAL_ISOLATOR_LOAD:
  case ISO_GOAL_STATIC_DEFLECTION:
  case ISO_GOAL_TRANSMISSIBILITY: {
    char where[96] = "";
    if (g->has_at)
      snprintf(where, sizeof where, " at (%g, %g, %g)%s%s", g->at[0], g->at[1], g->at[2],
               g->axis >= 0 ? " along " : "", g->axis >= 0 ? iso_dof_name(g->axis) : "");
    else if (g->dof >= 0)
      snprintf(where, sizeof where, " of CG %s", iso_dof_name(g->dof));
    if (g->kind == ISO_GOAL_TRANSMISSIBILITY)
      snprintf(buf, n, "transmissibility%s at %g Hz, input %s, <= %g", where, g->at_hz,
               iso_dof_name(g->input), g->max);
    else
      snprintf(buf, n, "%s%s in %s <= %g", iso_goal_kind_name(g->kind), where, g->environment,
               g->max);
    break;
  }
  case ISO_GOAL_MOUNT_FORCE:
  case ISO_GOAL_TRANSMITTED_FORCE:
    snprintf(buf, n, "%s%s%s%s%s in %s <= %g", iso_goal_kind_name(g->kind),
             g->isolator[0] ? " of " : "", g->isolator, g->axis >= 0 ? " along local " : "",
             g->axis >= 0 ? iso_dof_name(g->axis) : "", g->environment, g->max);
    break;
  case ISO_GOAL_KIND_COUNT:
    buf[0] = 0;
    break;
  }
  return buf;
}

size_t iso_design_variable_count(const iso_design *d) { return d->n_var; }
const iso_variable *iso_design_variable(const iso_design *d, size_t i)
{
  return i < d->n_var ? &d->pub[i] : NULL;
}
size_t iso_design_goal_count(const iso_design *d) { return d->n_goal; }
const iso_goal *iso_design_goal(const iso_design *d, size_t i)
{
  return i < d->n_goal ? &d->goal[i] : NULL;
}
const iso_optimizer_settings *iso_design_settings(const iso_design *d) { return &d->opt; }
const iso_objective_spec *iso_design_objective(const iso_design *d) { return &d->objective; }
const iso_robust_spec *iso_design_robust(const iso_design *d) { return &d->robust; }
size_t iso_design_objective_count(const iso_design *d) { return d->n_objectives; }
const iso_objective_spec *iso_design_objective_at(const iso_design *d, size_t i)
{
  return i < d->n_objectives ? &d->objectives[i] : NULL;
}

iso_status iso_design_set_settings(iso_design *d, const iso_optimizer_settings *s)
{
  if (!d || !s)
    return ISO_EINVAL;
  d->opt = *s;
  return ISO_OK;
}

/* Runs inside the objective: fields are written directly and each touched
 * isolator's body-axis stiffness is recomputed once, not once per field. */
iso_status iso_design_apply(const iso_design *d, const double *x, iso_model *m)
{
  for (size_t i = 0; i < d->n_var; i++)
    if (d->var[i].relax && isfinite(x[i]))
      iso__design_relax_apply(d, d->var[i].relax - 1, x[i], m);
  for (size_t i = 0; i < d->n_var; i++) {
    if (!isfinite(x[i]))
      return iso__model_error(m, ISO_ERANGE, "variable %s is not finite", d->var[i].name);
    for (size_t l = 0; l < d->var[i].n_links; l++) {
      const iso_link *k = &d->var[i].links[l];
      double v = k->factor * x[i];
      if (v < 0 && k->field >= ISO_FIELD_KX && k->field <= ISO_FIELD_KZ)
        return iso__model_error(m, ISO_ERANGE, "variable %s gives %s.%s = %g < 0",
                                d->var[i].name, m->iso[k->isolator].name,
                                iso_field_name(k->field), v);
      *iso__field_slot(&m->iso[k->isolator], k->field) = v;
    }
  }
  for (size_t r = 0; r < d->n_refresh; r++)
    iso__mount_refresh(&m->iso[d->refresh[r]]);
  return ISO_OK;
}

void iso__design_free(iso_design *d)
{
  if (!d)
    return;
  for (size_t i = 0; i < d->n_var; i++) {
    free(d->var[i].name);
    for (size_t l = 0; l < d->var[i].n_links; l++)
      free(d->var[i].set_text[l]);
    free(d->var[i].set_text);
    free(d->var[i].links);
  }
  free(d->var);
  free(d->pub);
  free(d->refresh);
  iso__design_parts_free(d);
  free(d);
}

/* ---- copies (sweeps change bounds) ---------------------------------------- */

static char *dup_text(const char *s)
{
  size_t n = strlen(s) + 1;
  char *t = malloc(n);
  if (t)
    memcpy(t, s, n);
  return t;
}

/* A deep copy: variables with their links, set entries as written and
 * public views; goals (whose environment pointers still point into the
 * problem the original was read with: a clone must not outlive it); the
 * optimizer settings; the refresh list. */
iso_design *iso_design_clone(const iso_design *d)
{
  if (!d)
    return NULL;
  iso_design *c = calloc(1, sizeof *c);
  if (!c)
    return NULL;
  memcpy(c->goal, d->goal, sizeof c->goal);
  c->n_goal = d->n_goal;
  c->opt = d->opt;
  c->objective = d->objective;
  c->n_objectives = d->n_objectives;
  memcpy(c->objectives, d->objectives, sizeof c->objectives);
  c->robust = d->robust;
  if (iso__design_parts_clone(d, c))
    goto fail;
  if (d->n_var) {
    c->var = calloc(d->n_var, sizeof *c->var);
    c->pub = calloc(d->n_var, sizeof *c->pub);
    if (!c->var || !c->pub)
      goto fail;
  }
  for (size_t i = 0; i < d->n_var; i++) {
    const iso_var_int *v = &d->var[i];
    iso_var_int *w = &c->var[i];
    c->n_var = i + 1; /* iso__design_free releases what is built */
    w->lo = v->lo;
    w->hi = v->hi;
    w->start = v->start;
    w->relax = v->relax;
    if (!(w->name = dup_text(v->name)))
      goto fail;
    if (v->n_links) {
      w->links = malloc(v->n_links * sizeof *w->links);
      w->set_text = calloc(v->n_links, sizeof *w->set_text);
      if (!w->links || !w->set_text)
        goto fail;
      memcpy(w->links, v->links, v->n_links * sizeof *w->links);
      w->n_links = w->cap_links = v->n_links;
      for (size_t l = 0; l < v->n_links; l++)
        if (v->set_text[l] && !(w->set_text[l] = dup_text(v->set_text[l])))
          goto fail;
    }
    c->pub[i] = (iso_variable){w->name, w->n_links, w->links, w->lo, w->hi, w->start};
  }
  if (d->n_refresh) {
    c->refresh = malloc(d->n_refresh * sizeof *c->refresh);
    if (!c->refresh)
      goto fail;
    memcpy(c->refresh, d->refresh, d->n_refresh * sizeof *c->refresh);
    c->n_refresh = d->n_refresh;
  }
  return c;
fail:
  iso__design_free(c);
  return NULL;
}

void iso_design_free(iso_design *d) { iso__design_free(d); }

/* New bounds for one variable: finite, lo < hi, and no negative stiffness
 * for the fields it drives (as the design reader requires); the start is
 * clamped into [lo, hi]. */
int iso__design_bounds_check(const iso_design *d, size_t j, double lo, double hi, size_t *link)
{
  if (!isfinite(lo) || !isfinite(hi) || !(lo < hi))
    return 1;
  const iso_var_int *v = &d->var[j];
  for (size_t l = 0; l < v->n_links; l++) {
    const iso_link *k = &v->links[l];
    double lowest = k->factor * (k->factor > 0 ? lo : hi);
    if (k->field >= ISO_FIELD_KX && k->field <= ISO_FIELD_KZ && lowest < 0) {
      if (link)
        *link = l;
      return 2;
    }
  }
  return 0;
}

iso_status iso_design_set_bounds(iso_design *d, size_t variable, double lo, double hi)
{
  if (!d || variable >= d->n_var)
    return ISO_EINVAL;
  if (iso__design_bounds_check(d, variable, lo, hi, NULL))
    return ISO_ERANGE;
  iso_var_int *v = &d->var[variable];
  v->lo = lo;
  v->hi = hi;
  if (v->start < lo)
    v->start = lo;
  if (v->start > hi)
    v->start = hi;
  d->pub[variable].lo = lo;
  d->pub[variable].hi = hi;
  d->pub[variable].start = v->start;
  return ISO_OK;
}
