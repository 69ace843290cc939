/*
 * design_goal_read.c - the goals of a design section (docs/optimizer.md
 * "Goals"), read into iso_goal with a positioned diagnostic for every
 * error, and the binding of environment goals to the environments they
 * name once the environments are read:
 *
 *   goals: [{band: {modes | dof, min_hz, max_hz}}, {target: {mode, hz, tolerance}},
 *           {decoupling: {min_fraction, dofs, frame}}, {separation: {min_ratio}},
 *           {tra: {min_fraction}}, environment goals (grms, peak_acceleration, sway,
 *           isolator_load, static_deflection, transmissibility, mount_force,
 *           transmitted_force)]
 *
 * Every goal also takes weight (> 0, default 1) and hard (a boolean).  The
 * objective reader (design_objective_read.c) reads an objective's measure
 * with the same helpers, without the limit.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "design_read_int.h"
#include "env_read_int.h"
#include "model_int.h"

/* ---- goals --------------------------------------------------------------- */

static int read_modes(iso_pctx *c, const ynode *n, unsigned *mask)
{
  if (n->kind == YN_SCALAR && !n->quoted && strcmp(n->text, "all") == 0) {
    *mask = 0x3f;
    return 0;
  }
  if (n->kind != YN_SEQ || n->n == 0)
    return iso__pfail(c, n, "modes must be 'all' or a list of mode numbers 1..6");
  *mask = 0;
  for (size_t i = 0; i < n->n; i++) {
    double v;
    if (iso__pnumber(c, n->item[i], "mode number", &v))
      return -1;
    if (v != floor(v) || v < 1 || v > 6)
      return iso__pfail(c, n->item[i], "mode numbers are 1..6 (ascending order), got %g", v);
    *mask |= 1u << (int)(v - 1);
  }
  return 0;
}

int iso__design_dof_read(iso_pctx *c, const ynode *n, int *dof)
{
  const char *s;
  if (iso__pstring(c, n, "dof", &s))
    return -1;
  *dof = iso_dof_from_name(s);
  if (*dof == ISO_NDOF)
    return iso__pfail(c, n, "unknown dof '%s'; dofs are x y z rx ry rz", s);
  return 0;
}

/* `dofs: [z, rx]` (e may be NULL: every DOF) as a bit mask. */
int iso__design_dofs_read(iso_pctx *c, const ynode *e, unsigned *mask)
{
  *mask = 0x3f;
  if (!e)
    return 0;
  if (iso__pexpect_seq(c, e, "dofs"))
    return -1;
  if (e->n == 0)
    return iso__pfail(c, e, "dofs must list at least one of x y z rx ry rz");
  *mask = 0;
  for (size_t i = 0; i < e->n; i++) {
    int dof;
    if (iso__design_dof_read(c, e->item[i], &dof))
      return -1;
    *mask |= 1u << dof;
  }
  return 0;
}

static int positive(iso_pctx *c, const ynode *n, const char *what, double *v)
{
  if (iso__pnumber(c, n, what, v))
    return -1;
  if (!(*v > 0))
    return iso__pfail(c, n, "%s must be > 0, got %g", what, *v);
  return 0;
}

/* dof: or at: (+ axis:) for goals on a CG DOF or a body point. */
static int read_output(iso_pctx *c, const ynode *p, const char *what, iso_goal *g, int need)
{
  const ynode *dof = iso__pget(p, "dof"), *at = iso__pget(p, "at"), *axis = iso__pget(p, "axis");
  if (need && !!dof == !!at)
    return iso__pfail(c, p, "a %s takes exactly one of dof or at", what);
  if (dof && at)
    return iso__pfail(c, at, "a %s takes dof or at, not both", what);
  if (dof && iso__design_dof_read(c, dof, &g->dof))
    return -1;
  if (at) {
    if (iso__pvector(c, at, "at", 3, g->at))
      return -1;
    g->has_at = 1;
  }
  if (axis) {
    if (!at)
      return iso__pfail(c, axis, "axis applies to a point (at)");
    int a;
    if (iso__design_dof_read(c, axis, &a))
      return -1;
    if (a > 2)
      return iso__pfail(c, axis, "axis of a point is x, y or z");
    g->axis = a;
  }
  return 0;
}

/* mount_force: `isolator: NAME` (bound to its index by bind_goal) and
 * `axis: x|y|z` (a local axis), both optional. */
static int read_mount_selection(iso_pctx *c, const ynode *p, iso_goal *g)
{
  const ynode *e;
  const char *s;
  g->iso_index = -1;
  if ((e = iso__pget(p, "isolator"))) {
    if (iso__pstring(c, e, "isolator", &s))
      return -1;
    if (!s[0] || strlen(s) >= sizeof g->isolator)
      return iso__pfail(c, e, "isolator must be an isolator's name");
    strcpy(g->isolator, s);
    g->iso_index = -2; /* bound later */
  }
  if ((e = iso__pget(p, "axis"))) {
    if (iso__design_dof_read(c, e, &g->axis))
      return -1;
    if (g->axis > 2)
      return iso__pfail(c, e, "axis is an isolator's local axis: x, y or z");
  }
  return 0;
}

int iso__env_goal_read(iso_pctx *c, const ynode *p, const char *what, iso_goal *g,
                       int need_limit, iso_goal_pos *pos)
{
  const ynode *e;
  const char *s;
  if (g->kind != ISO_GOAL_TRANSMISSIBILITY) {
    if (!(e = iso__prequire(c, p, what, "environment")) ||
        iso__pstring(c, e, "environment", &s))
      return -1;
    if (strlen(s) >= sizeof g->environment)
      return iso__pfail(c, e, "environment name is too long");
    strcpy(g->environment, s);
    pos->env_line = e->line;
    pos->env_col = e->col;
  }
  const char *limit = g->kind == ISO_GOAL_PEAK_ACCELERATION ? "max_g"
                      : g->kind == ISO_GOAL_SWAY || g->kind == ISO_GOAL_ISOLATOR_LOAD
                          ? "max_fraction"
                          : "max";
  g->max = HUGE_VAL; /* an objective measures the value; no limit */
  if (need_limit && (!(e = iso__prequire(c, p, what, limit)) || positive(c, e, limit, &g->max)))
    return -1;
  switch (g->kind) {
  case ISO_GOAL_GRMS:
  case ISO_GOAL_PEAK_ACCELERATION:
    return read_output(c, p, what, g, 1);
  case ISO_GOAL_STATIC_DEFLECTION:
    return read_output(c, p, what, g, 0);
  case ISO_GOAL_TRANSMISSIBILITY:
    if (!(e = iso__prequire(c, p, what, "input")) || iso__design_dof_read(c, e, &g->input))
      return -1;
    if (g->input > 2)
      return iso__pfail(c, e, "input is a base excitation axis: x, y or z");
    if (!(e = iso__prequire(c, p, what, "at_hz")) || positive(c, e, "at_hz", &g->at_hz))
      return -1;
    return read_output(c, p, what, g, 1);
  case ISO_GOAL_MOUNT_FORCE:
    return read_mount_selection(c, p, g);
  default:
    return 0;
  }
}

/* One environment goal (or objective measure) tied to its environment;
 * where: its positions, role "goal" or "objective", for the messages. */
static int bind_goal(iso_pctx *c, iso_goal *g, const iso_goal_pos *where, const char *role,
                     const iso_env_set *envs, const iso_model *m, const ynode *at)
{
  ynode pos = {YN_SCALAR, where->env_line, where->env_col, 0, NULL, 0, 0, NULL, 0, NULL};
  ynode gpos = {YN_SCALAR, where->line, where->col, 0, NULL, 0, 0, NULL, 0, NULL};
  if (g->frame.kind == ISO_FRAME_TRA && !m->has_crank)
    return iso__pfail(c, &gpos, "a %s needs body.crank_axis (the torque direction the "
                                "torque roll axis is taken from)",
                      g->kind == ISO_GOAL_TRA ? "tra goal" : "decoupling goal in the tra frame");
  if (g->kind < ISO_GOAL_GRMS)
    return 0;
  if (g->kind != ISO_GOAL_TRANSMISSIBILITY) {
    const iso_environment *env = NULL;
    for (size_t k = 0; envs && k < envs->n; k++)
      if (strcmp(envs->env[k].name, g->environment) == 0)
        env = &envs->env[k];
    if (!env)
      return iso__pfail(c, &pos, "no environment named '%s'", g->environment);
    iso_env_kind k = env->kind;
    int ok = g->kind == ISO_GOAL_GRMS                ? k == ISO_ENV_PSD
             : g->kind == ISO_GOAL_PEAK_ACCELERATION ? (k == ISO_ENV_HALF_SINE ||
                                                        k == ISO_ENV_TIME_HISTORY)
             : g->kind == ISO_GOAL_ISOLATOR_LOAD ||
                     g->kind == ISO_GOAL_STATIC_DEFLECTION
                 ? k == ISO_ENV_STATIC
                 : 1;
    if (!ok)
      return iso__pfail(c, &pos, "a %s %s cannot use the %s environment '%s'",
                        iso_goal_kind_name(g->kind), role, iso_env_kind_name(k), env->name);
    g->env = env;
  }
  if (g->kind == ISO_GOAL_MOUNT_FORCE && g->isolator[0]) {
    g->iso_index = -1;
    for (size_t k = 0; k < m->n_iso && g->iso_index < 0; k++)
      if (m->iso[k].name && strcmp(m->iso[k].name, g->isolator) == 0)
        g->iso_index = (int)k;
    if (g->iso_index < 0)
      return iso__pfail(c, &gpos, "a mount_force %s names no isolator '%s'", role,
                        g->isolator);
  }
  if (g->kind == ISO_GOAL_SWAY || g->kind == ISO_GOAL_ISOLATOR_LOAD) {
    int any = 0;
    for (size_t k = 0; k < m->n_iso; k++)
      any |= g->kind == ISO_GOAL_SWAY ? m->iso[k].sway_space > 0 : m->iso[k].rated_load > 0;
    if (!any)
      return iso__pfail(c, &gpos, "a %s %s needs isolators with a %s",
                        iso_goal_kind_name(g->kind), role,
                        g->kind == ISO_GOAL_SWAY ? "sway_space" : "rated_load");
  }
  int dynamic =
      g->kind == ISO_GOAL_TRANSMISSIBILITY || (g->env && g->env->kind != ISO_ENV_STATIC);
  if (dynamic && !m->has_damping)
    return iso__pfail(c, at, "a %s %s needs a damping section", iso_goal_kind_name(g->kind),
                      role);
  return 0;
}

int iso__design_bind(iso_pctx *c, iso_design *d, const iso_design_pos *pos,
                     const iso_env_set *envs, const iso_model *m, const ynode *at)
{
  for (size_t i = 0; i < d->n_goal; i++)
    if (bind_goal(c, &d->goal[i], &pos->goal[i], "goal", envs, m, at))
      return -1;
  /* d->objective is a copy of d->objectives[0]. */
  if (d->objective.kind == ISO_OBJ_MEASURE &&
      bind_goal(c, &d->objective.measure, &pos->objective[0], "objective", envs, m, at))
    return -1;
  for (size_t i = 0; i < d->n_objectives; i++)
    if (d->objectives[i].kind == ISO_OBJ_MEASURE &&
        bind_goal(c, &d->objectives[i].measure, &pos->objective[i], "objective", envs, m, at))
      return -1;
  return 0;
}

/* The keys each goal kind takes, indexed by iso_goal_kind. */
static const char *const goal_band_keys[] = {"modes", "dof", "min_hz", "max_hz", "weight", "hard", NULL};
static const char *const goal_target_keys[] = {"mode", "hz", "tolerance", "weight", "hard", NULL};
static const char *const goal_dec_keys[] = {"min_fraction", "dofs", "frame", "weight", "hard", NULL};
static const char *const goal_sep_keys[] = {"min_ratio", "weight", "hard", NULL};
static const char *const goal_tra_keys[] = {"min_fraction", "weight", "hard", NULL};
static const char *const goal_grms_keys[] = {"environment", "dof", "at", "axis", "max", "weight", "hard", NULL};
static const char *const goal_peak_keys[] = {"environment", "dof", "at", "axis", "max_g", "weight", "hard", NULL};
static const char *const goal_frac_keys[] = {"environment", "max_fraction", "weight", "hard", NULL};
static const char *const goal_defl_keys[] = {"environment", "dof", "max", "weight", "hard", NULL};
static const char *const goal_tr_keys[] = {"input", "dof", "at", "axis", "at_hz", "max", "weight", "hard", NULL};
static const char *const goal_mount_keys[] = {"environment", "isolator", "axis", "max", "weight",
                                              "hard", NULL};
static const char *const goal_total_keys[] = {"environment", "max", "weight", "hard", NULL};
static const char *const *const goal_keysets[] = {
    goal_band_keys, goal_target_keys, goal_dec_keys,  goal_sep_keys,   goal_tra_keys,
    goal_grms_keys, goal_peak_keys,   goal_frac_keys, goal_frac_keys,  goal_defl_keys,
    goal_tr_keys,   goal_mount_keys,  goal_total_keys};

/* A goal is a mapping of exactly one known kind; sets the kind and defaults
 * of *g and returns the kind's key in *key and its parameters in *p. */
static int goal_kind(iso_pctx *c, const ynode *n, iso_goal *g, const ynode **key, const ynode **p)
{
  static const char *const kinds[] = {"band",          "target",           "decoupling",
                                      "separation",    "tra",              "grms",
                                      "peak_acceleration",
                                      "sway",          "isolator_load",    "static_deflection",
                                      "transmissibility", "mount_force",   "transmitted_force",
                                      NULL};
  if (iso__pexpect_map(c, n, "a goal") || iso__pcheck_keys(c, n, "a goal", kinds))
    return -1;
  if (n->n != 1)
    return iso__pfail(c, n, "a goal is a mapping with exactly one kind (band, target, "
                            "decoupling, separation, tra, grms, peak_acceleration, sway, "
                            "isolator_load, static_deflection, transmissibility, mount_force, "
                            "transmitted_force)");
  *key = n->item[0];
  *p = n->item[1];
  memset(g, 0, sizeof *g);
  g->weight = 1;
  g->dof = -1;
  g->axis = -1;
  for (int k = 0; k < ISO_GOAL_KIND_COUNT; k++)
    if (strcmp((*key)->text, iso_goal_kind_name((iso_goal_kind)k)) == 0)
      g->kind = (iso_goal_kind)k;
  return 0;
}

/* band: one of modes or dof, and the band [min_hz, max_hz]. */
static int read_band_goal(iso_pctx *c, const ynode *p, const char *what, iso_goal *g)
{
  const ynode *modes = iso__pget(p, "modes"), *dof = iso__pget(p, "dof"), *e;
  if (!!modes == !!dof)
    return iso__pfail(c, p, "a band goal takes exactly one of modes or dof");
  if (modes && read_modes(c, modes, &g->modes))
    return -1;
  if (dof && iso__design_dof_read(c, dof, &g->dof))
    return -1;
  if (!(e = iso__prequire(c, p, what, "min_hz")) || iso__pnumber(c, e, "min_hz", &g->min_hz))
    return -1;
  if (g->min_hz < 0)
    return iso__pfail(c, e, "min_hz must be >= 0, got %g", g->min_hz);
  if (!(e = iso__prequire(c, p, what, "max_hz")) || positive(c, e, "max_hz", &g->max_hz))
    return -1;
  if (!(g->max_hz > g->min_hz))
    return iso__pfail(c, e, "max_hz %g must be above min_hz %g", g->max_hz, g->min_hz);
  return 0;
}

/* target: mode 1..6 at hz, within a relative tolerance (default 0.01). */
static int read_target_goal(iso_pctx *c, const ynode *p, const char *what, iso_goal *g)
{
  const ynode *e;
  double mode;
  if (!(e = iso__prequire(c, p, what, "mode")) || iso__pnumber(c, e, "mode", &mode))
    return -1;
  if (mode != floor(mode) || mode < 1 || mode > 6)
    return iso__pfail(c, e, "mode must be 1..6, got %g", mode);
  g->mode = (int)mode - 1;
  if (!(e = iso__prequire(c, p, what, "hz")) || positive(c, e, "hz", &g->hz))
    return -1;
  g->tolerance = 0.01;
  if ((e = iso__pget(p, "tolerance"))) {
    if (iso__pnumber(c, e, "tolerance", &g->tolerance))
      return -1;
    if (!(g->tolerance >= 0 && g->tolerance < 1))
      return iso__pfail(c, e, "tolerance is relative and must be in [0, 1), got %g",
                        g->tolerance);
  }
  return 0;
}

/* decoupling and tra: min_fraction in (0, 1]; decoupling also reads its
 * dofs and frame, tra is all six in the TRA frame. */
static int read_fraction_goal(iso_pctx *c, const ynode *p, const char *what, iso_goal *g)
{
  const ynode *e;
  if (!(e = iso__prequire(c, p, what, "min_fraction")) ||
      iso__pnumber(c, e, "min_fraction", &g->min_fraction))
    return -1;
  if (!(g->min_fraction > 0 && g->min_fraction <= 1))
    return iso__pfail(c, e, "min_fraction must be in (0, 1], got %g", g->min_fraction);
  if (g->kind == ISO_GOAL_TRA) {
    g->frame.kind = ISO_FRAME_TRA;
    g->dofs = 0x3f;
    return 0;
  }
  if (iso__design_dofs_read(c, iso__pget(p, "dofs"), &g->dofs))
    return -1;
  if ((e = iso__pget(p, "frame")) && iso__frame_read(c, e, &g->frame))
    return -1;
  return 0;
}

/* separation: min_ratio >= 1. */
static int read_separation_goal(iso_pctx *c, const ynode *p, const char *what, iso_goal *g)
{
  const ynode *e;
  if (!(e = iso__prequire(c, p, what, "min_ratio")) ||
      iso__pnumber(c, e, "min_ratio", &g->min_ratio))
    return -1;
  if (!(g->min_ratio >= 1))
    return iso__pfail(c, e, "min_ratio must be >= 1, got %g", g->min_ratio);
  return 0;
}

int iso__goal_read(iso_pctx *c, const ynode *n, iso_goal *g, iso_goal_pos *pos)
{
  const ynode *key = NULL, *p = NULL, *e;
  /* The kind, then its keys, then the weight and hard every kind takes. */
  if (goal_kind(c, n, g, &key, &p))
    return -1;
  *pos = (iso_goal_pos){key->line, key->col, 0, 0};
  char what[32];
  snprintf(what, sizeof what, "%s goal", key->text);
  if (iso__pexpect_map(c, p, what) || iso__pcheck_keys(c, p, what, goal_keysets[g->kind]))
    return -1;
  if ((e = iso__pget(p, "weight")) && positive(c, e, "weight", &g->weight))
    return -1;
  if ((e = iso__pget(p, "hard")) && iso__pbool(c, e, "hard", &g->hard))
    return -1;
  /* The kind's own parameters. */
  switch (g->kind) {
  case ISO_GOAL_BAND:
    return read_band_goal(c, p, what, g);
  case ISO_GOAL_TARGET:
    return read_target_goal(c, p, what, g);
  case ISO_GOAL_DECOUPLING:
  case ISO_GOAL_TRA:
    return read_fraction_goal(c, p, what, g);
  case ISO_GOAL_SEPARATION:
    return read_separation_goal(c, p, what, g);
  case ISO_GOAL_GRMS:
  case ISO_GOAL_PEAK_ACCELERATION:
  case ISO_GOAL_SWAY:
  case ISO_GOAL_ISOLATOR_LOAD:
  case ISO_GOAL_STATIC_DEFLECTION:
  case ISO_GOAL_TRANSMISSIBILITY:
  case ISO_GOAL_MOUNT_FORCE:
  case ISO_GOAL_TRANSMITTED_FORCE:
    return iso__env_goal_read(c, p, what, g, 1, pos);
  case ISO_GOAL_KIND_COUNT:
    break;
  }
  return 0;
}
