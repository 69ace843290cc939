/*
 * design_read.c - reads the design section of a problem file (format in
 * docs/optimizer.md) against the model, with a positioned diagnostic for
 * every error:
 *
 *   design:
 *     variables: [{name, set: [I1.x, -I4.x, "*.ky", 0.55*I1.kx], bounds: [lo, hi], start},
 *                 {name, parts: [P1, P2], set: [I1, I2], start: P1}]
 *     goals: [{band: {...}}, {target: {...}}, {decoupling: {...}}, {separation: {...}},
 *             environment goals]
 *     optimizer: {algorithm, local_algorithm, max_evaluations, max_seconds, seed}
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <nlopt.h>

#include "design_read_int.h"
#include "env_read_int.h"
#include "model_int.h"

/* ---- variables ----------------------------------------------------------- */

/* The fields already driven, [n_iso * ISO_FIELD_COUNT]: variable index + 1. */
typedef struct claim_map {
  size_t *owner;
  const iso_var_int *vars; /* to name the owner */
} claim_map;

static int add_link(iso_pctx *c, const ynode *at, iso_var_int *v, size_t vi, claim_map *cl,
                    size_t iso, iso_field f, double factor, const iso_model *m)
{
  size_t slot = iso * ISO_FIELD_COUNT + (size_t)f;
  if (cl->owner[slot] == vi + 1)
    return iso__pfail(c, at, "%s.%s is listed twice in variable '%s'", m->iso[iso].name,
                      iso_field_name(f), v->name);
  if (cl->owner[slot])
    return iso__pfail(c, at, "%s.%s is already driven by variable '%s'; a field can have "
                             "only one variable",
                      m->iso[iso].name, iso_field_name(f), cl->vars[cl->owner[slot] - 1].name);
  const iso_mount *mt = &m->iso[iso];
  if (f >= ISO_FIELD_RX && (mt->has_axes || mt->rot_order != ISO_ROT_ZYX))
    return iso__pfail(c, at, "%s.%s: a design can turn only isolators given by rotation "
                             "angles in the default order zyx (this one has %s)",
                      mt->name, iso_field_name(f), mt->has_axes ? "axes" : "a rotation_order");
  cl->owner[slot] = vi + 1;
  /* links and set_text grow together, so that they always have n_links
   * entries (set_text NULL but for the first link of each entry). */
  if (v->n_links == v->cap_links) {
    size_t cap = v->cap_links ? 2 * v->cap_links : 4;
    iso_link *p = realloc(v->links, cap * sizeof *p);
    if (!p)
      return iso__poom(c, at, "out of memory");
    v->links = p;
    char **t = realloc(v->set_text, cap * sizeof *t);
    if (!t)
      return iso__poom(c, at, "out of memory");
    v->set_text = t;
    v->cap_links = cap;
  }
  v->links[v->n_links] = (iso_link){iso, f, factor};
  v->set_text[v->n_links++] = NULL;
  return 0;
}

/* The factor of a set entry: c*FIELD (c a number, finite and not 0),
 * -FIELD (-1) or FIELD (1).  OUT: *factor, *rest the FIELD part. */
static int set_factor(iso_pctx *c, const ynode *e, const char *s, double *factor,
                      const char **rest)
{
  *factor = 1;
  *rest = s;
  char *end;
  double v = strtod(s, &end);
  if (end != s && *end == '*') {
    if (!isfinite(v) || v == 0)
      return iso__pfail(c, e, "the factor of set entry '%s' must be a finite number other "
                              "than 0, got %g", s, v);
    *factor = v;
    *rest = end + 1;
  } else if (*s == '-') {
    *factor = -1;
    *rest = s + 1;
  }
  return 0;
}

static int read_set_entry(iso_pctx *c, const ynode *e, iso_var_int *v, size_t vi,
                          claim_map *cl, const iso_model *m)
{
  const char *s;
  if (iso__pstring(c, e, "a set entry", &s))
    return -1;
  double sign = 1;
  const char *p = s;
  if (set_factor(c, e, s, &sign, &p))
    return -1;
  const char *dot = strrchr(p, '.');
  if (!dot || dot == p || !dot[1])
    return iso__pfail(c, e, "set entry '%s' must be ISOLATOR.FIELD, e.g. I1.x or *.ky", s);
  iso_field f = iso_field_from_name(dot + 1);
  if (f == ISO_FIELD_COUNT)
    return iso__pfail(c, e, "unknown field '%s' in '%s'; fields are x y z kx ky kz rx ry rz",
                      dot + 1, s);
  size_t nlen = (size_t)(dot - p);
  size_t before = v->n_links;
  if (nlen == 1 && *p == '*') {
    for (size_t i = 0; i < m->n_iso; i++)
      if (add_link(c, e, v, vi, cl, i, f, sign, m))
        return -1;
  } else {
    size_t i;
    for (i = 0; i < m->n_iso; i++)
      if (strlen(m->iso[i].name) == nlen && strncmp(m->iso[i].name, p, nlen) == 0)
        break;
    if (i == m->n_iso)
      return iso__pfail(c, e, "no isolator named '%.*s' (in set entry '%s')", (int)nlen, p, s);
    if (add_link(c, e, v, vi, cl, i, f, sign, m))
      return -1;
  }
  /* Keep the entry's text with its first link (best.yaml writes it back). */
  char *text = malloc(strlen(s) + 1);
  if (!text)
    return iso__poom(c, e, "out of memory");
  strcpy(text, s);
  v->set_text[before] = text;
  return 0;
}

static int read_variable(iso_pctx *c, const ynode *n, size_t vi, iso_design *d,
                         claim_map *cl, const iso_model *m)
{
  static const char *const keys[] = {"name", "set", "bounds", "start", NULL};
  char what[64];
  snprintf(what, sizeof what, "design variable %zu", vi + 1);
  if (iso__pexpect_map(c, n, what) || iso__pcheck_keys(c, n, what, keys))
    return -1;
  iso_var_int *v = &d->var[vi];
  const ynode *e;
  const char *name;
  if (!(e = iso__prequire(c, n, what, "name")) || iso__pstring(c, e, "variable name", &name))
    return -1;
  for (size_t j = 0; j < vi; j++)
    if (strcmp(d->var[j].name, name) == 0)
      return iso__pfail(c, e, "duplicate variable name '%s'", name);
  if (!(v->name = malloc(strlen(name) + 1)))
    return iso__poom(c, e, "out of memory");
  strcpy(v->name, name);
  if (!(e = iso__prequire(c, n, what, "set")) || iso__pexpect_seq(c, e, "set"))
    return -1;
  if (e->n == 0)
    return iso__pfail(c, e, "set must name at least one field");
  for (size_t i = 0; i < e->n; i++)
    if (read_set_entry(c, e->item[i], v, vi, cl, m))
      return -1;
  double b[2];
  if (!(e = iso__prequire(c, n, what, "bounds")) || iso__pvector(c, e, "bounds", 2, b))
    return -1;
  if (!(b[0] < b[1]))
    return iso__pfail(c, e, "bounds [%g, %g] are empty: the lower must be below the upper",
                      b[0], b[1]);
  v->lo = b[0];
  v->hi = b[1];
  const iso_link *l0 = &v->links[0];
  v->start = iso_model_get_field(m, l0->isolator, l0->field) / l0->factor;
  if ((e = iso__pget(n, "start"))) {
    if (iso__pnumber(c, e, "start", &v->start))
      return -1;
  }
  if (!(v->start >= v->lo && v->start <= v->hi))
    return iso__pfail(c, e ? e : n,
                      "start %.17g of variable '%s'%s is outside its bounds [%.17g, %.17g]",
                      v->start, v->name, e ? "" : " (the layout's value, as no start is given)",
                      v->lo, v->hi);
  for (size_t l = 0; l < v->n_links; l++) {
    const iso_link *k = &v->links[l];
    double lowest = k->factor * (k->factor > 0 ? v->lo : v->hi); /* smallest field value */
    if (k->field >= ISO_FIELD_KX && k->field <= ISO_FIELD_KZ && lowest < 0)
      return iso__pfail(c, iso__pget(n, "bounds"),
                        "bounds of '%s' allow a negative stiffness (%s.%s = %g)", v->name,
                        m->iso[k->isolator].name, iso_field_name(k->field), lowest);
  }
  return 0;
}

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

static int read_dof(iso_pctx *c, const ynode *n, int *dof)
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
static int read_dofs(iso_pctx *c, const ynode *e, unsigned *mask)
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
    if (read_dof(c, e->item[i], &dof))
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
  if (dof && read_dof(c, dof, &g->dof))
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
    if (read_dof(c, axis, &a))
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
    if (read_dof(c, e, &g->axis))
      return -1;
    if (g->axis > 2)
      return iso__pfail(c, e, "axis is an isolator's local axis: x, y or z");
  }
  return 0;
}

static int read_env_goal(iso_pctx *c, const ynode *p, const char *what, iso_goal *g,
                         int need_limit)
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
    g->env_line = e->line;
    g->env_col = e->col;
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
    if (!(e = iso__prequire(c, p, what, "input")) || read_dof(c, e, &g->input))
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

/* One environment goal (or objective measure) tied to its environment. */
static int bind_goal(iso_pctx *c, iso_goal *g, const iso_env_set *envs, const iso_model *m,
                     const ynode *at)
{
  ynode pos = {YN_SCALAR, g->env_line, g->env_col, 0, NULL, 0, 0, NULL, 0, NULL};
  ynode gpos = {YN_SCALAR, g->line, g->col, 0, NULL, 0, 0, NULL, 0, NULL};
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
      return iso__pfail(c, &pos, "a %s goal cannot use the %s environment '%s'",
                        iso_goal_kind_name(g->kind), iso_env_kind_name(k), env->name);
    g->env = env;
  }
  if (g->kind == ISO_GOAL_MOUNT_FORCE && g->isolator[0]) {
    g->iso_index = -1;
    for (size_t k = 0; k < m->n_iso && g->iso_index < 0; k++)
      if (m->iso[k].name && strcmp(m->iso[k].name, g->isolator) == 0)
        g->iso_index = (int)k;
    if (g->iso_index < 0)
      return iso__pfail(c, &gpos, "a mount_force goal names no isolator '%s'", g->isolator);
  }
  if (g->kind == ISO_GOAL_SWAY || g->kind == ISO_GOAL_ISOLATOR_LOAD) {
    int any = 0;
    for (size_t k = 0; k < m->n_iso; k++)
      any |= g->kind == ISO_GOAL_SWAY ? m->iso[k].sway_space > 0 : m->iso[k].rated_load > 0;
    if (!any)
      return iso__pfail(c, &gpos, "a %s goal needs isolators with a %s",
                        iso_goal_kind_name(g->kind),
                        g->kind == ISO_GOAL_SWAY ? "sway_space" : "rated_load");
  }
  int dynamic =
      g->kind == ISO_GOAL_TRANSMISSIBILITY || (g->env && g->env->kind != ISO_ENV_STATIC);
  if (dynamic && !m->has_damping)
    return iso__pfail(c, at, "a %s goal needs a damping section", iso_goal_kind_name(g->kind));
  return 0;
}

int iso__design_bind(iso_pctx *c, iso_design *d, const iso_env_set *envs, const iso_model *m,
                     const ynode *at)
{
  for (size_t i = 0; i < d->n_goal; i++)
    if (bind_goal(c, &d->goal[i], envs, m, at))
      return -1;
  if (d->objective.kind == ISO_OBJ_MEASURE && bind_goal(c, &d->objective.measure, envs, m, at))
    return -1;
  for (size_t i = 0; i < d->n_objectives; i++)
    if (d->objectives[i].kind == ISO_OBJ_MEASURE &&
        bind_goal(c, &d->objectives[i].measure, envs, m, at))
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

/* A goal is a mapping of exactly one known kind; sets the kind, position and
 * defaults of *g and returns the kind's key in *key and its parameters in *p. */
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
  g->line = (*key)->line;
  g->col = (*key)->col;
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
  if (dof && read_dof(c, dof, &g->dof))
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
  if (read_dofs(c, iso__pget(p, "dofs"), &g->dofs))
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

static int read_goal(iso_pctx *c, const ynode *n, iso_goal *g)
{
  const ynode *key = NULL, *p = NULL, *e;
  /* The kind, then its keys, then the weight and hard every kind takes. */
  if (goal_kind(c, n, g, &key, &p))
    return -1;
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
    return read_env_goal(c, p, what, g, 1);
  case ISO_GOAL_KIND_COUNT:
    break;
  }
  return 0;
}

/* ---- optimizer ----------------------------------------------------------- */

/* ---- objective ------------------------------------------------------------ */

/* `objective: {maximize|minimize: QUANTITY, ...}` (docs/optimizer.md):
 * the quantity's keys are those of the goal of that name, without its
 * limit, weight and hard. */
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
  g->line = q->line;
  g->col = q->col;
  size_t t = 0, nt = sizeof objective_table / sizeof objective_table[0];
  while (t < nt && strcmp(objective_table[t].name, name) != 0)
    t++;
  if (t == nt) {
    iso__pfail(c, q, "unknown objective '%s' (margin, yield, decoupling, separation, "
                     "frequency, grms, peak_acceleration, sway, isolator_load, "
                     "static_deflection, transmissibility)",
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
    return read_dof(c, dof, &g->dof);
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
static int read_objective(iso_pctx *c, const ynode *n, iso_objective_spec *o, int robust)
{
  /* Which quantity, and its keys. */
  const ynode *q = NULL;
  const char *name = NULL;
  const objective_entry *t = objective_quantity(c, n, o, &q, &name);
  if (!t)
    return -1;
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
    return read_dofs(c, iso__pget(n, "dofs"), &g->dofs);
  }
  if (g->kind == ISO_GOAL_SEPARATION) {
    g->min_ratio = 1;
    return 0;
  }
  return read_env_goal(c, n, what, g, 0);
}

/* `objective:` is one mapping, or a list of two for the trade-off of
 * `isolayout pareto` (docs/optimizer.md "Two objectives"): the design
 * then searches the first when it is used as one objective. */
static int read_objectives(iso_pctx *c, const ynode *n, iso_design *d)
{
  if (n->kind != YN_SEQ) {
    if (read_objective(c, n, &d->objective, d->robust.enabled))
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
    if (read_objective(c, n->item[i], &d->objectives[i], d->robust.enabled))
      return -1;
  d->objective = d->objectives[0];
  d->n_objectives = 2;
  return 0;
}

static int read_name(iso_pctx *c, const ynode *e, char *dst, size_t size, const char *what)
{
  const char *s;
  if (iso__pstring(c, e, what, &s))
    return -1;
  if (strlen(s) >= size)
    return iso__pfail(c, e, "%s is too long", what);
  strcpy(dst, s);
  return 0;
}

/* An NLopt algorithm name, by NLopt's own table. */
static int algorithm_unknown(const char *name)
{
  return (int)nlopt_algorithm_from_string(name) < 0;
}

static int read_optimizer(iso_pctx *c, const ynode *n, iso_optimizer_settings *o)
{
  static const char *const keys[] = {"algorithm", "local_algorithm", "max_evaluations",
                                     "max_seconds", "seed", "margin", "max_combinations",
                                     NULL};
  if (iso__pexpect_map(c, n, "design.optimizer") ||
      iso__pcheck_keys(c, n, "design.optimizer", keys))
    return -1;
  const ynode *e;
  double v;
  if ((e = iso__pget(n, "algorithm"))) {
    if (read_name(c, e, o->algorithm, sizeof o->algorithm, "algorithm"))
      return -1;
    if (strcmp(o->algorithm, "auto") != 0 && algorithm_unknown(o->algorithm))
      return iso__pfail(c, e, "unknown algorithm '%s': use auto or an NLopt name such as "
                              "LN_BOBYQA, LD_MMA, GN_ISRES, G_MLSL_LDS, AUGLAG",
                        o->algorithm);
  }
  if ((e = iso__pget(n, "local_algorithm"))) {
    if (read_name(c, e, o->local_algorithm, sizeof o->local_algorithm, "local_algorithm"))
      return -1;
    if (algorithm_unknown(o->local_algorithm))
      return iso__pfail(c, e, "unknown local_algorithm '%s'", o->local_algorithm);
  }
  if ((e = iso__pget(n, "max_evaluations"))) {
    if (iso__pnumber(c, e, "max_evaluations", &v))
      return -1;
    if (v != floor(v) || v < 1 || v > 1e12)
      return iso__pfail(c, e, "max_evaluations must be an integer in [1, 1e12], got %g", v);
    o->max_evaluations = (size_t)v;
  }
  if ((e = iso__pget(n, "max_seconds"))) {
    if (iso__pnumber(c, e, "max_seconds", &o->max_seconds))
      return -1;
    if (o->max_seconds < 0)
      return iso__pfail(c, e, "max_seconds must be >= 0, got %g", o->max_seconds);
  }
  if ((e = iso__pget(n, "seed"))) {
    if (iso__pnumber(c, e, "seed", &v))
      return -1;
    if (v != floor(v) || v < 0 || v > 4294967295.0)
      return iso__pfail(c, e, "seed must be an integer in [0, 2^32), got %g", v);
    o->seed = (unsigned long)v;
  }
  if ((e = iso__pget(n, "max_combinations"))) {
    if (iso__pnumber(c, e, "max_combinations", &v))
      return -1;
    if (v != floor(v) || v < 1 || v > 1e9)
      return iso__pfail(c, e, "max_combinations must be an integer in [1, 1e9], got %g", v);
    o->max_combinations = (size_t)v;
  }
  if ((e = iso__pget(n, "margin"))) {
    if (iso__pnumber(c, e, "margin", &o->margin))
      return -1;
    if (!(o->margin >= 0 && o->margin <= 0.1))
      return iso__pfail(c, e, "margin must be in [0, 0.1], got %g", o->margin);
  }
  return 0;
}

/* ---- robust ---------------------------------------------------------------- */

/* A number in [lo, hi) (hi_open) or [lo, hi]. */
static int number_in(iso_pctx *c, const ynode *e, const char *what, double lo, double hi,
                     int hi_open, double *v)
{
  if (iso__pnumber(c, e, what, v))
    return -1;
  if (!(*v >= lo && (hi_open ? *v < hi : *v <= hi)))
    return iso__pfail(c, e, "%s must be in [%g, %g%c, got %g", what, lo, hi,
                      hi_open ? ')' : ']', *v);
  return 0;
}

/* An integer in [lo, hi] (range: how the message writes it). */
static int integer_in(iso_pctx *c, const ynode *e, const char *what, double lo, double hi,
                      const char *range, double *v)
{
  if (iso__pnumber(c, e, what, v))
    return -1;
  if (*v != floor(*v) || *v < lo || *v > hi)
    return iso__pfail(c, e, "%s must be an integer in %s, got %g", what, range, *v);
  return 0;
}

/* `robust: {stiffness, mass, cg, distribution, samples, seed, min_yield,
 * smoothing, verify_samples}` (docs/optimizer.md "Robust layouts"). */
static int read_robust(iso_pctx *c, const ynode *n, iso_robust_spec *r)
{
  static const char *const keys[] = {"stiffness", "mass",      "cg",        "distribution",
                                     "samples",   "seed",      "min_yield", "smoothing",
                                     "verify_samples", NULL};
  if (iso__pexpect_map(c, n, "design.robust") || iso__pcheck_keys(c, n, "design.robust", keys))
    return -1;
  *r = (iso_robust_spec){1, 0, 0, 0, 0, 64, 1, 0, 0.002, 10000};
  const ynode *e;
  double v;
  if ((e = iso__pget(n, "stiffness")) &&
      number_in(c, e, "robust stiffness (relative)", 0, 1, 1, &r->stiffness))
    return -1;
  if ((e = iso__pget(n, "mass")) && number_in(c, e, "robust mass (relative)", 0, 1, 1, &r->mass))
    return -1;
  if ((e = iso__pget(n, "cg"))) {
    if (iso__pnumber(c, e, "robust cg", &r->cg))
      return -1;
    if (!(r->cg >= 0 && isfinite(r->cg)))
      return iso__pfail(c, e, "robust cg (absolute, length units) must be finite and >= 0, "
                              "got %g", r->cg);
  }
  if ((e = iso__pget(n, "distribution"))) {
    const char *s;
    if (iso__pstring(c, e, "distribution", &s))
      return -1;
    if (strcmp(s, "normal") && strcmp(s, "uniform"))
      return iso__pfail(c, e, "robust distribution must be normal or uniform, got '%.40s'", s);
    r->uniform = !strcmp(s, "uniform");
  }
  if ((e = iso__pget(n, "samples"))) {
    if (integer_in(c, e, "robust samples", 1, 1e6, "[1, 10^6]", &v))
      return -1;
    r->samples = (size_t)v;
  }
  if ((e = iso__pget(n, "seed"))) {
    if (integer_in(c, e, "robust seed", 0, 4294967295.0, "[0, 2^32)", &v))
      return -1;
    r->seed = (unsigned long)v;
  }
  if ((e = iso__pget(n, "min_yield")) && number_in(c, e, "min_yield", 0, 1, 1, &r->min_yield))
    return -1;
  if ((e = iso__pget(n, "smoothing"))) {
    if (iso__pnumber(c, e, "smoothing", &r->smoothing))
      return -1;
    if (!(r->smoothing > 0 && r->smoothing <= 1))
      return iso__pfail(c, e, "smoothing must be in (0, 1], got %g", r->smoothing);
  }
  if ((e = iso__pget(n, "verify_samples"))) {
    if (integer_in(c, e, "verify_samples", 10000, 1e8, "[10000, 10^8]", &v))
      return -1;
    r->verify_samples = (size_t)v;
  }
  if (r->stiffness == 0 && r->mass == 0 && r->cg == 0)
    return iso__pfail(c, n, "design.robust needs a tolerance above 0 (stiffness, mass or cg)");
  return 0;
}

/* ---- the section --------------------------------------------------------- */

/* A variable's name, unique over both kinds. */
static int name_unique(iso_pctx *c, const ynode *item, const iso_design *d, int discrete)
{
  const ynode *e = iso__pget(item, "name");
  const char *name = discrete ? d->disc[d->n_disc - 1].name : d->var[d->n_var - 1].name;
  for (size_t j = 0; j + (discrete ? 1 : 0) < d->n_disc; j++)
    if (strcmp(d->disc[j].name, name) == 0)
      return iso__pfail(c, e, "duplicate variable name '%s'", name);
  for (size_t j = 0; discrete && j < d->n_var; j++)
    if (strcmp(d->var[j].name, name) == 0)
      return iso__pfail(c, e, "duplicate variable name '%s'", name);
  return 0;
}

/* Every variable: `parts:` makes a discrete one (part_read.c). */
static int read_variables(iso_pctx *c, const ynode *vars, iso_design *d, claim_map *cl,
                          const iso_model *m, const iso_catalog *cat, size_t *owner)
{
  for (size_t i = 0; i < vars->n; i++) {
    const ynode *item = vars->item[i];
    int discrete = item->kind == YN_MAP && iso__pget(item, "parts");
    if (discrete) {
      if (iso__discrete_read(c, item, d, d->n_disc, cat, m, owner))
        return -1;
    } else {
      size_t vi = d->n_var++;
      if (read_variable(c, item, vi, d, cl, m))
        return -1;
      d->pub[vi] = (iso_variable){d->var[vi].name, d->var[vi].n_links, d->var[vi].links,
                                  d->var[vi].lo, d->var[vi].hi, d->var[vi].start};
    }
    if (name_unique(c, item, d, discrete))
      return -1;
  }
  return 0;
}

int iso__design_read(iso_pctx *c, const ynode *n, const iso_model *m, const iso_catalog *cat,
                     iso_design **out)
{
  static const char *const keys[] = {"variables", "goals", "objective", "optimizer",
                                     "robust", NULL};
  *out = NULL;
  if (iso__pexpect_map(c, n, "design") || iso__pcheck_keys(c, n, "design", keys))
    return -1;
  iso_design *d = calloc(1, sizeof *d);
  claim_map cl = {NULL, NULL};
  size_t *disc_owner = NULL;
  if (!d)
    return iso__poom(c, n, "out of memory");
  strcpy(d->opt.algorithm, "auto");
  d->opt.max_evaluations = 20000;
  d->opt.max_seconds = 60;
  d->opt.seed = 1;
  d->opt.margin = 1e-3;
  d->opt.max_combinations = 256;
  const ynode *vars, *goals, *e;
  if (!(vars = iso__prequire(c, n, "design", "variables")) ||
      iso__pexpect_seq(c, vars, "design.variables"))
    goto fail;
  if (vars->n == 0) {
    iso__pfail(c, vars, "design.variables must list at least one variable");
    goto fail;
  }
  cl.owner = calloc(m->n_iso * ISO_FIELD_COUNT, sizeof *cl.owner);
  d->var = calloc(vars->n, sizeof *d->var);
  d->pub = calloc(vars->n, sizeof *d->pub);
  d->disc = calloc(vars->n, sizeof *d->disc);
  d->dpub = calloc(vars->n, sizeof *d->dpub);
  disc_owner = calloc(m->n_iso ? m->n_iso : 1, sizeof *disc_owner);
  cl.vars = d->var;
  if (!cl.owner || !d->var || !d->pub || !d->disc || !d->dpub || !disc_owner) {
    iso__poom(c, n, "out of memory");
    goto fail;
  }
  if (read_variables(c, vars, d, &cl, m, cat, disc_owner) ||
      iso__design_catalog_copy(c, n, d, cat))
    goto fail;
  if (!(goals = iso__prequire(c, n, "design", "goals")) ||
      iso__pexpect_seq(c, goals, "design.goals"))
    goto fail;
  if (goals->n == 0 || goals->n > ISO_MAX_GOALS) {
    iso__pfail(c, goals, "design.goals must list 1 to %d goals", ISO_MAX_GOALS);
    goto fail;
  }
  for (size_t i = 0; i < goals->n; i++) {
    if (read_goal(c, goals->item[i], &d->goal[i]))
      goto fail;
    d->n_goal = i + 1;
  }
  if ((e = iso__pget(n, "robust")) && read_robust(c, e, &d->robust))
    goto fail;
  if ((e = iso__pget(n, "objective")) && read_objectives(c, e, d))
    goto fail;
  if ((e = iso__pget(n, "optimizer")) && read_optimizer(c, e, &d->opt))
    goto fail;
  /* The isolators whose kb depends on a variable, each once. */
  d->refresh = malloc(m->n_iso * sizeof *d->refresh);
  if (!d->refresh) {
    iso__poom(c, n, "out of memory");
    goto fail;
  }
  for (size_t i = 0; i < m->n_iso; i++)
    for (int f = ISO_FIELD_KX; f < ISO_FIELD_COUNT; f++)
      if (cl.owner[i * ISO_FIELD_COUNT + (size_t)f]) {
        d->refresh[d->n_refresh++] = i;
        break;
      }
  free(cl.owner);
  free(disc_owner);
  *out = d;
  return 0;
fail:
  free(cl.owner);
  free(disc_owner);
  iso__design_free(d);
  return -1;
}
