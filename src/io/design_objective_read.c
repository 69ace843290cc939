/*
 * design_objective_read.c - `objective:` of a design section
 * (docs/optimizer.md "Objective" and "Two objectives"):
 *
 *   objective: {maximize|minimize: QUANTITY, ...}      one objective
 *   objective: [{...}, {...}]                           the two of a trade-off
 *
 * A quantity that measures a goal takes that goal's keys without its
 * limit, weight and hard, and is read by the goal reader's helpers
 * (design_goal_read.c); its measure is an iso_goal whose limit is +inf.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "design_read_int.h"

/* ---- objective ------------------------------------------------------------ */

/* The objectives by name: the goal kind each measures and the keys it takes. */
static const char *const obj_margin_keys[] = {"maximize", NULL};
static const char *const obj_yield_keys[] = {"maximize", NULL};
static const char *const obj_dec_keys[] = {"maximize", "dofs", NULL};
static const char *const obj_sep_keys[] = {"maximize", NULL};
static const char *const obj_freq_keys[] = {"maximize", "minimize", "mode", "dof", NULL};
static const char *const obj_grms_keys[] = {"minimize", "environment", "dof", "at", "axis", NULL};
static const char *const obj_frac_keys[] = {"minimize", "environment", NULL};
static const char *const obj_defl_keys[] = {"minimize", "environment", "dof", NULL};
static const char *const obj_tr_keys[] = {"minimize", "input", "dof", "at", "axis", "at_hz", NULL};
static const char *const obj_mount_keys[] = {"minimize", "environment", "isolator", "axis", NULL};
typedef struct objective_entry {
  const char *name;
  int kind;  /* iso_goal_kind, or -1 for margin, -2 for frequency, -3 for yield */
  int sense; /* 1 maximize only, 0 minimize only, 2 either */
  const char *const *keys;
} objective_entry;
static const objective_entry objective_table[] = {
    {"margin", -1, 1, obj_margin_keys},
    {"yield", -3, 1, obj_yield_keys},
    {"decoupling", ISO_GOAL_DECOUPLING, 1, obj_dec_keys},
    {"separation", ISO_GOAL_SEPARATION, 1, obj_sep_keys},
    {"frequency", -2, 2, obj_freq_keys},
    {"grms", ISO_GOAL_GRMS, 0, obj_grms_keys},
    {"peak_acceleration", ISO_GOAL_PEAK_ACCELERATION, 0, obj_grms_keys},
    {"sway", ISO_GOAL_SWAY, 0, obj_frac_keys},
    {"isolator_load", ISO_GOAL_ISOLATOR_LOAD, 0, obj_frac_keys},
    {"static_deflection", ISO_GOAL_STATIC_DEFLECTION, 0, obj_defl_keys},
    {"transmissibility", ISO_GOAL_TRANSMISSIBILITY, 0, obj_tr_keys},
    {"mount_force", ISO_GOAL_MOUNT_FORCE, 0, obj_mount_keys},
    {"transmitted_force", ISO_GOAL_TRANSMITTED_FORCE, 0, obj_frac_keys},
};

/* The quantity's name and sense: one of maximize or minimize, naming a known
 * objective that may be taken that way; sets o's sense and measure defaults. */
static const objective_entry *objective_quantity(iso_pctx *c, const ynode *n,
                                                 iso_objective_spec *o, const ynode **q_out,
                                                 const char **name_out)
{
  if (iso__pexpect_map(c, n, "design.objective"))
    return NULL;
  const ynode *mx = iso__pget(n, "maximize"), *mn = iso__pget(n, "minimize");
  if (!!mx == !!mn) {
    iso__pfail(c, n, "design.objective takes exactly one of maximize or minimize");
    return NULL;
  }
  const ynode *q = mx ? mx : mn;
  const char *name;
  if (iso__pstring(c, q, mx ? "maximize" : "minimize", &name))
    return NULL;
  memset(o, 0, sizeof *o);
  o->maximize = mx != NULL;
  iso_goal *g = &o->measure;
  g->weight = 1;
  g->dof = -1;
  g->axis = -1;
  size_t t = 0, nt = sizeof objective_table / sizeof objective_table[0];
  while (t < nt && strcmp(objective_table[t].name, name) != 0)
    t++;
  if (t == nt) {
    iso__pfail(c, q, "unknown objective '%s' (margin, yield, decoupling, separation, "
                     "frequency, grms, peak_acceleration, sway, isolator_load, "
                     "static_deflection, transmissibility, mount_force, "
                     "transmitted_force)",
               name);
    return NULL;
  }
  if (objective_table[t].sense != 2 && objective_table[t].sense != o->maximize) {
    iso__pfail(c, q, "%s is an objective to %s", name,
               objective_table[t].sense ? "maximize" : "minimize");
    return NULL;
  }
  *q_out = q;
  *name_out = name;
  return &objective_table[t];
}

/* frequency: of one mode (a target at 1 Hz, so the measure is the frequency)
 * or of the mode dominated by one dof (a band without limits). */
static int read_frequency_objective(iso_pctx *c, const ynode *n, iso_goal *g)
{
  const ynode *mode = iso__pget(n, "mode"), *dof = iso__pget(n, "dof");
  if (!!mode == !!dof)
    return iso__pfail(c, n, "a frequency objective takes exactly one of mode or dof");
  if (dof) {
    g->kind = ISO_GOAL_BAND;
    g->min_hz = 0;
    g->max_hz = HUGE_VAL;
    return iso__design_dof_read(c, dof, &g->dof);
  }
  double m;
  if (iso__pnumber(c, mode, "mode", &m))
    return -1;
  if (m != floor(m) || m < 1 || m > 6)
    return iso__pfail(c, mode, "mode must be 1..6, got %g", m);
  g->kind = ISO_GOAL_TARGET;
  g->mode = (int)m - 1;
  g->hz = 1;
  g->tolerance = 0.5;
  return 0;
}

/* `objective: {maximize|minimize: QUANTITY, ...}` (docs/optimizer.md):
 * the quantity's keys are those of the goal of that name, without its
 * limit, weight and hard. */
static int read_objective(iso_pctx *c, const ynode *n, iso_objective_spec *o, int robust,
                          iso_goal_pos *pos)
{
  /* Which quantity, and its keys. */
  const ynode *q = NULL;
  const char *name = NULL;
  const objective_entry *t = objective_quantity(c, n, o, &q, &name);
  if (!t)
    return -1;
  *pos = (iso_goal_pos){q->line, q->col, 0, 0};
  iso_goal *g = &o->measure;
  char what[48];
  snprintf(what, sizeof what, "%s objective", name);
  if (iso__pcheck_keys(c, n, what, t->keys))
    return -1;
  snprintf(o->quantity, sizeof o->quantity, "%s", name);
  /* The objectives that are not a goal's measure, then the measure's own keys. */
  switch (t->kind) {
  case -1:
    o->kind = ISO_OBJ_MARGIN;
    return 0;
  case -3:
    if (!robust)
      return iso__pfail(c, q, "objective yield needs a design.robust section (the "
                              "tolerances the yield is taken under)");
    o->kind = ISO_OBJ_YIELD;
    return 0;
  case -2:
    o->kind = ISO_OBJ_MEASURE;
    return read_frequency_objective(c, n, g);
  default:
    o->kind = ISO_OBJ_MEASURE;
    g->kind = (iso_goal_kind)t->kind;
    break;
  }
  if (g->kind == ISO_GOAL_DECOUPLING) {
    return iso__design_dofs_read(c, iso__pget(n, "dofs"), &g->dofs);
  }
  if (g->kind == ISO_GOAL_SEPARATION) {
    g->min_ratio = 1;
    return 0;
  }
  return iso__env_goal_read(c, n, what, g, 0, pos);
}

/* `objective:` is one mapping, or a list of two for the trade-off of
 * `isolayout pareto` (docs/optimizer.md "Two objectives"): the design
 * then searches the first when it is used as one objective. */
int iso__objectives_read(iso_pctx *c, const ynode *n, iso_design *d, iso_goal_pos pos[2])
{
  if (n->kind != YN_SEQ) {
    if (read_objective(c, n, &d->objective, d->robust.enabled, &pos[0]))
      return -1;
    d->objectives[0] = d->objective;
    d->n_objectives = 1;
    return 0;
  }
  if (n->n != 2)
    return iso__pfail(c, n, "design.objective lists %zu objective%s: a trade-off "
                            "(isolayout pareto) takes exactly two, and one objective is "
                            "a mapping, {maximize: ...} or {minimize: ...}",
                      n->n, n->n == 1 ? "" : "s");
  for (size_t i = 0; i < 2; i++)
    if (read_objective(c, n->item[i], &d->objectives[i], d->robust.enabled, &pos[i]))
      return -1;
  d->objective = d->objectives[0];
  d->n_objectives = 2;
  return 0;
}
