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
 *     objective: {maximize|minimize: QUANTITY, ...} or a list of two
 *     optimizer: {algorithm, local_algorithm, max_evaluations, max_seconds, seed}
 *     robust: {stiffness, mass, cg, ...}
 *
 * This file reads the continuous variables and the section as a whole; the
 * goals are design_goal_read.c's, the objective design_objective_read.c's,
 * the optimizer settings and robust tolerances design_settings_read.c's and
 * the part variables part_read.c's.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "design_read_int.h"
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

/* `goals:`, 1 to ISO_MAX_GOALS of them, into d->goal. */
static int read_goals(iso_pctx *c, const ynode *n, iso_design *d, iso_design_pos *pos)
{
  const ynode *goals;
  if (!(goals = iso__prequire(c, n, "design", "goals")) ||
      iso__pexpect_seq(c, goals, "design.goals"))
    return -1;
  if (goals->n == 0 || goals->n > ISO_MAX_GOALS)
    return iso__pfail(c, goals, "design.goals must list 1 to %d goals", ISO_MAX_GOALS);
  for (size_t i = 0; i < goals->n; i++) {
    if (iso__goal_read(c, goals->item[i], &d->goal[i], &pos->goal[i]))
      return -1;
    d->n_goal = i + 1;
  }
  return 0;
}

/* The isolators whose kb depends on a variable, each once (d->refresh). */
static int refresh_list(iso_pctx *c, const ynode *n, const claim_map *cl, const iso_model *m,
                        iso_design *d)
{
  d->refresh = malloc(m->n_iso * sizeof *d->refresh);
  if (!d->refresh)
    return iso__poom(c, n, "out of memory");
  for (size_t i = 0; i < m->n_iso; i++)
    for (int f = ISO_FIELD_KX; f < ISO_FIELD_COUNT; f++)
      if (cl->owner[i * ISO_FIELD_COUNT + (size_t)f]) {
        d->refresh[d->n_refresh++] = i;
        break;
      }
  return 0;
}

int iso__design_read(iso_pctx *c, const ynode *n, const iso_model *m, const iso_catalog *cat,
                     iso_design **out, iso_design_pos *pos)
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
  const ynode *vars, *e;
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
  memset(pos, 0, sizeof *pos);
  if (read_goals(c, n, d, pos))
    goto fail;
  if ((e = iso__pget(n, "robust")) && iso__robust_read(c, e, &d->robust))
    goto fail;
  if ((e = iso__pget(n, "objective")) && iso__objectives_read(c, e, d, pos->objective))
    goto fail;
  if ((e = iso__pget(n, "optimizer")) && iso__optimizer_read(c, e, &d->opt))
    goto fail;
  if (refresh_list(c, n, &cl, m, d))
    goto fail;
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
