/*
 * problem_write.c - a model (and design) back to a problem file
 * (see isolayout/report.h).  Every number is written with %.17g, which
 * reads back to the same double, so the written file re-analyzes to the
 * same modes bit for bit.
 */
#include <stdio.h>
#include <string.h>

#include "design_int.h"
#include "isolayout/report.h"
#include "model_int.h"

/* A YAML double-quoted string (JSON escapes are valid YAML). */
static void quote(FILE *f, const char *s)
{
  fputc('"', f);
  for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
    if (*p == '"' || *p == '\\')
      fprintf(f, "\\%c", *p);
    else if (*p < 0x20)
      fprintf(f, "\\x%02x", *p);
    else
      fputc(*p, f);
  }
  fputc('"', f);
}

static void vec(FILE *f, const double *v, size_t n)
{
  fputc('[', f);
  for (size_t i = 0; i < n; i++)
    fprintf(f, "%s%.17g", i ? ", " : "", v[i]);
  fputc(']', f);
}

static void write_goal(FILE *f, const iso_goal *g)
{
  fprintf(f, "    - {%s: {", iso_goal_kind_name(g->kind));
  switch (g->kind) {
  case ISO_GOAL_BAND:
    if (g->dof >= 0) {
      fprintf(f, "dof: %s", iso_dof_name(g->dof));
    } else if (g->modes == 0x3f) {
      fprintf(f, "modes: all");
    } else {
      fprintf(f, "modes: [");
      int first = 1;
      for (int j = 0; j < 6; j++)
        if ((g->modes >> j) & 1u) {
          fprintf(f, "%s%d", first ? "" : ", ", j + 1);
          first = 0;
        }
      fprintf(f, "]");
    }
    fprintf(f, ", min_hz: %.17g, max_hz: %.17g", g->min_hz, g->max_hz);
    break;
  case ISO_GOAL_TARGET:
    fprintf(f, "mode: %d, hz: %.17g, tolerance: %.17g", g->mode + 1, g->hz, g->tolerance);
    break;
  case ISO_GOAL_DECOUPLING:
    fprintf(f, "min_fraction: %.17g", g->min_fraction);
    if (g->dofs != 0x3f) {
      fprintf(f, ", dofs: [");
      int first = 1;
      for (int k = 0; k < 6; k++)
        if ((g->dofs >> k) & 1u) {
          fprintf(f, "%s%s", first ? "" : ", ", iso_dof_name(k));
          first = 0;
        }
      fprintf(f, "]");
    }
    break;
  case ISO_GOAL_SEPARATION:
    fprintf(f, "min_ratio: %.17g", g->min_ratio);
    break;
  case ISO_GOAL_GRMS:
  case ISO_GOAL_PEAK_ACCELERATION:
  case ISO_GOAL_SWAY:
  case ISO_GOAL_ISOLATOR_LOAD:
  case ISO_GOAL_STATIC_DEFLECTION:
  case ISO_GOAL_TRANSMISSIBILITY:
    if (g->kind == ISO_GOAL_TRANSMISSIBILITY) {
      fprintf(f, "input: %s, at_hz: %.17g", iso_dof_name(g->input), g->at_hz);
    } else {
      fprintf(f, "environment: ");
      quote(f, g->environment);
    }
    if (g->has_at) {
      fprintf(f, ", at: ");
      vec(f, g->at, 3);
      if (g->axis >= 0)
        fprintf(f, ", axis: %s", iso_dof_name(g->axis));
    } else if (g->dof >= 0) {
      fprintf(f, ", dof: %s", iso_dof_name(g->dof));
    }
    fprintf(f, ", %s: %.17g",
            g->kind == ISO_GOAL_PEAK_ACCELERATION ? "max_g"
            : g->kind == ISO_GOAL_SWAY || g->kind == ISO_GOAL_ISOLATOR_LOAD ? "max_fraction"
                                                                             : "max",
            g->max);
    break;
  case ISO_GOAL_KIND_COUNT:
    break;
  }
  fprintf(f, ", weight: %.17g, hard: %s}}\n", g->weight, g->hard ? "true" : "false");
}

static void write_design(FILE *f, const iso_design *d, const double *x)
{
  fprintf(f, "design:\n  variables:\n");
  for (size_t i = 0; i < d->n_var; i++) {
    const iso_var_int *v = &d->var[i];
    fprintf(f, "    - {name: ");
    quote(f, v->name);
    fprintf(f, ", set: [");
    int first = 1;
    for (size_t l = 0; l < v->n_links; l++)
      if (v->set_text[l]) {
        if (!first)
          fputs(", ", f);
        quote(f, v->set_text[l]);
        first = 0;
      }
    fprintf(f, "], bounds: [%.17g, %.17g], start: %.17g}\n", v->lo, v->hi,
            x ? x[i] : v->start);
  }
  fprintf(f, "  goals:\n");
  for (size_t g = 0; g < d->n_goal; g++)
    write_goal(f, &d->goal[g]);
  const iso_optimizer_settings *o = &d->opt;
  fprintf(f, "  optimizer: {algorithm: ");
  quote(f, o->algorithm);
  if (o->local_algorithm[0]) {
    fprintf(f, ", local_algorithm: ");
    quote(f, o->local_algorithm);
  }
  fprintf(f, ", max_evaluations: %zu, max_seconds: %.17g, seed: %lu}\n", o->max_evaluations,
          o->max_seconds, o->seed);
}

iso_status iso_problem_write(FILE *f, const iso_model *m, const iso_design *d, const double *x)
{
  fprintf(f, "# Written by isolayout.\n");
  if (m->name && m->name[0]) {
    fprintf(f, "name: ");
    quote(f, m->name);
    fputc('\n', f);
  }
  fprintf(f, "units: %s\n", iso_units_name(m->units));
  if (m->units == ISO_UNITS_IN_LBF)
    fprintf(f, "gravity: %.17g\n", m->gravity);
  fprintf(f, "body:\n  mass: %.17g\n  inertia: {tensor: [", m->mass);
  for (int i = 0; i < 3; i++) {
    fputs(i ? ", " : "", f);
    vec(f, m->inertia[i], 3);
  }
  fprintf(f, "]}\n  cg: ");
  vec(f, m->cg, 3);
  fprintf(f, "\nisolators:\n");
  for (size_t i = 0; i < m->n_iso; i++) {
    const iso_mount *mt = &m->iso[i];
    fprintf(f, "  - {name: ");
    quote(f, mt->name);
    fprintf(f, ", position: ");
    vec(f, mt->pos, 3);
    fprintf(f, ", stiffness: ");
    vec(f, mt->k, 3);
    fprintf(f, ", rotation: ");
    vec(f, mt->rot, 3);
    if (mt->rated_load > 0)
      fprintf(f, ", rated_load: %.17g", mt->rated_load);
    if (mt->sway_space > 0)
      fprintf(f, ", sway_space: %.17g", mt->sway_space);
    fprintf(f, "}\n");
  }
  if (m->has_damping) {
    fprintf(f, "damping:\n  ratios: ");
    vec(f, m->zeta, 6);
    fputc('\n', f);
  }
  if (d)
    write_design(f, d, x);
  return ferror(f) ? ISO_EIO : ISO_OK;
}
