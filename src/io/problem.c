/*
 * problem.c - problem file -> model (format in docs/problem-format.md).
 *
 * Reading goes: bytes (size and binary checks) -> libyaml events -> a
 * position-carrying tree (yaml.c) -> checked sections -> iso_model.  Any
 * failure stops at the first error, fills the diagnostic with the node's
 * line and column, and frees everything built so far.
 */
#include <ctype.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "design_read_int.h"
#include "env_read_int.h"
#include "isolayout/frames.h"
#include "isolayout/modal.h"
#include "isolayout/problem.h"
#include "model_int.h"
#include "problem_int.h"

struct iso_problem {
  iso_model *model;   /* at the design's start point when there is a design */
  iso_design *design; /* NULL without a design section */
  iso_env_set *envs;  /* NULL without an environments section */
  iso_env_pos *env_pos; /* [envs->n]: where the environments are (the reader's) */
  iso_goal_pos objective_pos[2]; /* where the design's objectives are (the reader's) */
  iso_frame_set frames; /* the frames: section (n = 0 without one) */
};

/* ---- sections ------------------------------------------------------------ */

static int read_inertia(iso_pctx *c, const ynode *n, double J[3][3])
{
  memset(J, 0, 9 * sizeof(double));
  if (n->kind == YN_SEQ) {
    double d[3];
    if (iso__pvector(c, n, "body.inertia", 3, d))
      return -1;
    for (int i = 0; i < 3; i++)
      J[i][i] = d[i];
    return 0;
  }
  if (n->kind != YN_MAP)
    return iso__pfail(c, n,
                      "body.inertia must be [Jx, Jy, Jz], a mapping {Jx, Jy, Jz, Jxy, "
                      "Jxz, Jyz} or {tensor: [[..],[..],[..]]}");
  const ynode *tensor = iso__pget(n, "tensor");
  if (tensor) {
    static const char *const keys[] = {"tensor", NULL};
    if (iso__pcheck_keys(c, n, "body.inertia", keys))
      return -1;
    if (tensor->kind != YN_SEQ || tensor->n != 3)
      return iso__pfail(c, tensor, "body.inertia.tensor must be a 3x3 list of lists");
    for (int i = 0; i < 3; i++)
      if (iso__pvector(c, tensor->item[i], "body.inertia.tensor row", 3, J[i]))
        return -1;
    return 0;
  }
  static const char *const keys[] = {"Jx", "Jy", "Jz", "Jxy", "Jxz", "Jyz", NULL};
  if (iso__pcheck_keys(c, n, "body.inertia", keys))
    return -1;
  double v[6] = {0, 0, 0, 0, 0, 0};
  for (int i = 0; i < 6; i++) {
    const ynode *e = i < 3 ? iso__prequire(c, n, "body.inertia", keys[i]) : iso__pget(n, keys[i]);
    if (i < 3 && !e)
      return -1;
    if (e && iso__pnumber(c, e, keys[i], &v[i]))
      return -1;
  }
  /* Products of inertia Jxy = integral x y dm enter the tensor negated. */
  J[0][0] = v[0];
  J[1][1] = v[1];
  J[2][2] = v[2];
  J[0][1] = J[1][0] = -v[3];
  J[0][2] = J[2][0] = -v[4];
  J[1][2] = J[2][1] = -v[5];
  return 0;
}

static int read_body(iso_pctx *c, const ynode *body, iso_model *m)
{
  static const char *const keys[] = {"mass", "inertia", "cg", "size", "crank_axis", NULL};
  if (iso__pexpect_map(c, body, "body") || iso__pcheck_keys(c, body, "body", keys))
    return -1;
  const ynode *n;
  double mass, J[3][3], cg[3];
  if (!(n = iso__prequire(c, body, "body", "mass")) || iso__pnumber(c, n, "body.mass", &mass))
    return -1;
  if (!(mass > 0))
    return iso__pfail(c, n, "body.mass must be > 0, got %g", mass);
  /* The solve works on mass / gravity (consistent units): it must be a
   * normal double, or its Cholesky factor and K / M lose every digit. */
  double mc = mass / m->gravity;
  if (!(mc >= DBL_MIN && mc <= DBL_MAX))
    return iso__pfail(c, n,
                      "body.mass %g is too %s to compute with: %s is %g, outside the normal "
                      "doubles (%g to %g)",
                      mass, mc > 1 ? "large" : "small",
                      m->units == ISO_UNITS_SI          ? "it"
                      : m->units == ISO_UNITS_MM_N_KG ? "mass / 1000 (N s^2/mm)"
                                                      : "mass / gravity (lbf s^2/in)",
                      mc,
                      DBL_MIN, DBL_MAX);
  iso_model_set_mass(m, mass);
  if (!(n = iso__prequire(c, body, "body", "inertia")) || read_inertia(c, n, J))
    return -1;
  for (int i = 0; i < 3; i++) {
    double jc = J[i][i] / m->gravity;
    if (J[i][i] > 0 && !(jc >= DBL_MIN && jc <= DBL_MAX))
      return iso__pfail(c, n,
                        "body.inertia: J%c %g is too %s to compute with: %s is %g, outside "
                        "the normal doubles (%g to %g)",
                        "xyz"[i], J[i][i], jc > 1 ? "large" : "small",
                        m->units == ISO_UNITS_SI ? "it" : "J / gravity", jc, DBL_MIN, DBL_MAX);
  }
  if (iso_model_set_inertia(m, J))
    return iso__pfail(c, n, "body.inertia: %s", iso_model_errmsg(m));
  if ((n = iso__pget(body, "cg"))) {
    if (iso__pvector(c, n, "body.cg", 3, cg))
      return -1;
    iso_model_set_cg(m, cg);
  }
  /* size: the body's box for pictures (report.html), centred on the CG */
  if ((n = iso__pget(body, "size"))) {
    double size[3];
    if (iso__pvector(c, n, "body.size", 3, size))
      return -1;
    if (iso_model_set_body_size(m, size))
      return iso__pfail(c, n, "body.size: every side must be finite and > 0, got [%g, %g, %g]",
                        size[0], size[1], size[2]);
  }
  /* crank_axis: the torque direction, for the torque roll axis (modes) */
  if ((n = iso__pget(body, "crank_axis"))) {
    double c3[3];
    if (iso__pvector(c, n, "body.crank_axis", 3, c3))
      return -1;
    double len = sqrt(c3[0] * c3[0] + c3[1] * c3[1] + c3[2] * c3[2]);
    if (len == 0)
      return iso__pfail(c, n, "body.crank_axis is the zero vector: give the crankshaft's "
                              "direction, e.g. [0, 1, 0]");
    if (iso_model_set_crank_axis(m, c3))
      return iso__pfail(c, n, "body.crank_axis: a unit vector (direction cosines) is "
                              "needed, got [%g, %g, %g] of length %g",
                        c3[0], c3[1], c3[2], len);
  }
  return 0;
}

typedef struct defaults {
  int has_k, has_rot, has_rated, has_sway;
  double k[3], rot[3];
  double rated_load, sway_space;
  iso_mount_keys mount; /* axes, rotation_order, static stiffness, loss */
} defaults;

/* rated_load, sway_space: numbers >= 0 (0 = no limit). */
static int read_limit(iso_pctx *c, const ynode *n, const char *what, double *v)
{
  if (iso__pnumber(c, n, what, v))
    return -1;
  if (!(*v >= 0))
    return iso__pfail(c, n, "%s must be >= 0 (0 = no limit), got %g", what, *v);
  return 0;
}

static int check_stiffness(iso_pctx *c, const ynode *n, const char *what, const double k[3])
{
  for (int i = 0; i < 3; i++)
    if (k[i] < 0)
      return iso__pfail(c, n->kind == YN_SEQ ? n->item[i] : n,
                        "%s must be >= 0, got %g", what, k[i]);
  return 0;
}

static int read_defaults(iso_pctx *c, const ynode *n, defaults *d)
{
  static const char *const keys[] = {"stiffness",  "rotation", "rated_load",
                                     "sway_space", ISO_MOUNT_KEYS, NULL};
  if (iso__pexpect_map(c, n, "defaults") || iso__pcheck_keys(c, n, "defaults", keys) ||
      iso__mount_keys_read(c, n, "defaults", &d->mount))
    return -1;
  const ynode *v;
  if ((v = iso__pget(n, "stiffness"))) {
    if (iso__pvector(c, v, "defaults.stiffness", 3, d->k) ||
        check_stiffness(c, v, "defaults.stiffness", d->k))
      return -1;
    d->has_k = 1;
  }
  if ((v = iso__pget(n, "rotation"))) {
    if (iso__pvector(c, v, "defaults.rotation", 3, d->rot))
      return -1;
    d->has_rot = 1;
  }
  if ((v = iso__pget(n, "rated_load"))) {
    if (read_limit(c, v, "defaults.rated_load", &d->rated_load))
      return -1;
    d->has_rated = 1;
  }
  if ((v = iso__pget(n, "sway_space"))) {
    if (read_limit(c, v, "defaults.sway_space", &d->sway_space))
      return -1;
    d->has_sway = 1;
  }
  return 0;
}

/* Isolator i, the mapping e: its fields (what it leaves out from defaults
 * or its part), added to m; ref names it for the duplicate check. */
static int read_isolator(iso_pctx *c, const ynode *e, size_t i, const defaults *d, iso_model *m,
                         iso_catalog *cat, iso_name_ref *ref)
{
  static const char *const keys[] = {"name",       "position",   "stiffness",    "rotation",
                                     "rated_load", "sway_space", "part",
                                     ISO_MOUNT_KEYS, NULL};
  const ynode *v;
  char what[64];
  snprintf(what, sizeof what, "isolator %zu", i + 1);
  /* Its keys, its mount keys and its part. */
  iso_mount_keys own;
  const iso_part *part;
  if (iso__pexpect_map(c, e, what) || iso__pcheck_keys(c, e, what, keys) ||
      iso__mount_keys_read(c, e, what, &own) ||
      iso__isolator_part(c, e, cat, &part, &cat->own[i]))
    return -1;
  cat->iso_part[i] = part;
  iso_isolator iso = {NULL, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  char name[32];
  /* Its name, or I<n>. */
  ref->node = e;
  if ((v = iso__pget(e, "name"))) {
    if (iso__pstring(c, v, "isolator name", &iso.name))
      return -1;
    if (!iso.name[0])
      return iso__pfail(c, v, "isolator name must not be empty");
    ref->node = v;
  } else {
    snprintf(name, sizeof name, "I%zu", i + 1);
    iso.name = name;
  }
  /* Position, stiffness and rotation, each its own or the default. */
  if (!(v = iso__prequire(c, e, what, "position")) ||
      iso__pvector(c, v, "position", 3, iso.position))
    return -1;
  if ((v = iso__pget(e, "stiffness"))) {
    if (iso__pvector(c, v, "stiffness", 3, iso.stiffness) ||
        check_stiffness(c, v, "stiffness", iso.stiffness))
      return -1;
  } else if (d->has_k) {
    memcpy(iso.stiffness, d->k, sizeof iso.stiffness);
  } else if (!(part && (part->fields & ISO_PART_STIFFNESS))) {
    return iso__pfail(c, e, "%s has no stiffness (and defaults gives none)", what);
  }
  if ((v = iso__pget(e, "rotation"))) {
    if (iso__pvector(c, v, "rotation", 3, iso.rotation_deg))
      return -1;
  } else if (d->has_rot && !own.axes_node) {
    memcpy(iso.rotation_deg, d->rot, sizeof iso.rotation_deg);
  }
  /* Its limits. */
  double rated = d->has_rated ? d->rated_load : 0, sway = d->has_sway ? d->sway_space : 0;
  if ((v = iso__pget(e, "rated_load")) && read_limit(c, v, "rated_load", &rated))
    return -1;
  if ((v = iso__pget(e, "sway_space")) && read_limit(c, v, "sway_space", &sway))
    return -1;
  /* Into the model: the isolator, its mount keys, then its part. */
  iso_status ms = iso_model_add_isolator(m, &iso);
  if (!ms)
    ms = iso_model_set_isolator_limits(m, i, rated, sway);
  if (ms) {
    iso__pfail(c, e, "%s: %s", what, iso_model_errmsg(m));
    c->oom |= ms == ISO_ENOMEM;
    return -1;
  }
  if (iso__mount_keys_apply(c, &own, &d->mount, iso__pget(e, "rotation") != NULL, m, i))
    return -1;
  if (part && iso_model_apply_part(m, i, part))
    return iso__pfail(c, iso__pget(e, "part"), "%s", iso_model_errmsg(m));
  ref->name = m->iso[i].name;
  ref->index = i;
  return 0;
}

static int read_isolators(iso_pctx *c, const ynode *list, const defaults *d, iso_model *m,
                          iso_catalog *cat)
{
  if (iso__pexpect_seq(c, list, "isolators"))
    return -1;
  if (list->n == 0)
    return iso__pfail(c, list, "isolators must list at least one isolator");
  if (iso__catalog_isolators(c, list, cat, list->n))
    return -1;
  iso_name_ref *refs = malloc(list->n * sizeof *refs);
  if (!refs)
    return iso__poom(c, list, "out of memory reading %zu isolators", list->n);
  int rc = -1;
  for (size_t i = 0; i < list->n; i++)
    if (read_isolator(c, list->item[i], i, d, m, cat, &refs[i]))
      goto done;
  /* Names must be unique. */
  const iso_name_ref *first = NULL, *dup = iso__find_duplicate(refs, list->n, &first);
  if (dup) {
    iso__pfail(c, dup->node, "duplicate isolator name '%s'", dup->name);
    goto done;
  }
  rc = 0;
done:
  free(refs);
  return rc;
}

static int read_damping(iso_pctx *c, const ynode *n, iso_model *m)
{
  static const char *const keys[] = {"ratio", "Q", "ratios", NULL};
  if (iso__pexpect_map(c, n, "damping") || iso__pcheck_keys(c, n, "damping", keys))
    return -1;
  if (n->n != 1)
    return iso__pfail(c, n, "damping takes exactly one of ratio, Q or ratios");
  const ynode *key = n->item[0], *v = n->item[1];
  double z[6];
  if (strcmp(key->text, "ratios") == 0) {
    if (iso__pvector(c, v, "damping.ratios", 6, z))
      return -1;
    for (int j = 0; j < 6; j++)
      if (!(z[j] >= 0 && z[j] < 1))
        return iso__pfail(c, v->item[j], "damping ratio must be in [0, 1), got %g", z[j]);
  } else if (strcmp(key->text, "Q") == 0) {
    double q;
    if (iso__pnumber(c, v, "damping.Q", &q))
      return -1;
    if (!(q > 0.5))
      return iso__pfail(c, v, "damping.Q must be > 0.5 (ratio 1/(2Q) below 1), got %g", q);
    for (int j = 0; j < 6; j++)
      z[j] = 1.0 / (2.0 * q);
  } else {
    double r;
    if (iso__pnumber(c, v, "damping.ratio", &r))
      return -1;
    if (!(r >= 0 && r < 1))
      return iso__pfail(c, v, "damping ratio must be in [0, 1), got %g", r);
    for (int j = 0; j < 6; j++)
      z[j] = r;
  }
  iso_model_set_damping(m, z);
  return 0;
}

/* Where a failed solve of the file's layout is reported: body.mass when
 * the DOF with the largest K_ii / M_ii is a translation, body.inertia when
 * it is a rotation (the usual culprit: a mass or an inertia in the wrong
 * units), the isolators when both ends of the spread are translations (the
 * same mass: the stiffnesses differ); *hi and *lo the largest and smallest
 * K_ii / M_ii over restrained DOFs, in (rad/s)^2, with their DOFs. */
static const ynode *solve_blame(const ynode *root, const iso_model *m, double *hi, int *dhi,
                                double *lo, int *dlo)
{
  double M[6][6], K[6][6];
  iso_model_mass_matrix(m, M);
  iso_model_stiffness_matrix(m, K);
  *hi = 0;
  *lo = INFINITY;
  *dhi = *dlo = 0;
  for (int i = 0; i < 6; i++) {
    if (!(K[i][i] > 0))
      continue;
    double r = K[i][i] / M[i][i];
    if (r > *hi || isnan(r)) {
      *hi = r;
      *dhi = i;
    }
    if (r < *lo) {
      *lo = r;
      *dlo = i;
    }
  }
  const ynode *body = iso__pget(root, "body");
  if (*dhi < 3 && *dlo < 3 && *hi / *lo > 1)
    return iso__pget(root, "isolators");
  const ynode *at = iso__pget(body, *dhi < 3 ? "mass" : "inertia");
  return at ? at : body;
}

/* The file's layout is solved once: a body whose modes cannot be computed
 * in double precision, or a transient environment that would take more
 * samples than an analysis may, is bad input, reported here at its line
 * rather than as a failed analysis.  A file with a design section is not
 * judged on its start point (the search may leave it, and scores the
 * layouts it cannot solve as rejected); its analyses refuse such a layout
 * with the same messages. */
static int check_layout(iso_pctx *c, const ynode *root, const iso_model *m,
                        const iso_env_set *envs)
{
  iso_modal_work *w = iso_modal_work_new();
  if (!w)
    return iso__poom(c, root, "out of memory");
  iso_modes md;
  iso_status st = iso_modal_solve(w, m, &md);
  iso_modal_work_free(w);
  if (st) {
    double hi, lo;
    int dhi, dlo;
    const ynode *at = solve_blame(root, m, &hi, &dhi, &lo, &dlo);
    if (st == ISO_ENONFINITE)
      return iso__pfail(c, at,
                        "the modes of this body on these isolators are not finite in double "
                        "precision (stiffness over mass, K/M, is %g (rad/s)^2 along %s); "
                        "check the units of body.mass, body.inertia and the stiffnesses",
                        hi, iso_dof_name(dhi));
    if (st == ISO_ERANGE)
      return iso__pfail(c, at,
                        "the modes of this body on these isolators span more than double "
                        "precision resolves: stiffness over mass, K/M, is %.3g (rad/s)^2 along "
                        "%s but %.3g along %s (a ratio of %.2g), and modes below 1e-13 of the "
                        "highest cannot be told from 0 Hz; check the units of body.mass and "
                        "body.inertia against each other and the stiffnesses",
                        hi, iso_dof_name(dhi), lo, iso_dof_name(dlo), hi / lo);
    if (st == ISO_EMASS)
      return iso__pfail(c, iso__pget(root, "body"),
                        "the mass matrix (body.mass and body.inertia%s) is not positive "
                        "definite in double precision",
                        m->units == ISO_UNITS_SI ? "" : " over the gravity divisor");
    c->oom |= st == ISO_ENOMEM;
    return iso__pfail(c, iso__pget(root, "isolators"), "the modal solution of this layout "
                      "failed: %s", iso_strerror(st));
  }
  const ynode *list = iso__pget(root, "environments");
  for (size_t i = 0; envs && list && i < envs->n && i < list->n; i++) {
    const iso_environment *e = &envs->env[i];
    if (e->kind != ISO_ENV_HALF_SINE && e->kind != ISO_ENV_TIME_HISTORY)
      continue;
    char why[400];
    double n;
    if (iso__env_transient_size(&md, e, &n, why, sizeof why) == ISO_OK)
      continue;
    const ynode *map = list->item[i], *at = NULL;
    static const char *const keys[] = {"duration_ms", "duration_s", "samples", "file"};
    for (size_t k = 0; k < 4 && !at; k++)
      at = iso__pget(map, keys[k]);
    const ynode *file = iso__pget(map, "file");
    if (file && at == file) /* name the CSV, as every error about it does */
      return iso__pfail(c, at, "environment '%s': %.200s: %s", e->name, file->text, why);
    return iso__pfail(c, at ? at : map, "environment '%s': %s", e->name, why);
  }
  return 0;
}

/* An unknown units name, with the closest known one when it is near. */
static int unknown_units(iso_pctx *c, const ynode *n, const char *s)
{
  static const char *const names[] = {"in-lbf", "SI", "mm-N-kg"};
  size_t best = 0, bd = (size_t)-1;
  for (size_t i = 0; i < 3; i++) {
    char low[16], in[64];
    size_t j;
    for (j = 0; names[i][j]; j++)
      low[j] = (char)tolower((unsigned char)names[i][j]);
    low[j] = '\0';
    for (j = 0; s[j] && j < sizeof in - 1; j++)
      in[j] = (char)tolower((unsigned char)s[j]);
    in[j] = '\0';
    size_t dd = iso__edit_distance(in, low);
    if (dd < bd)
      bd = dd, best = i;
  }
  if (iso__pnear(s, bd))
    return iso__pfail(c, n, "unknown units '%.40s'; did you mean '%s'? (units are in-lbf, SI "
                            "or mm-N-kg, in any case)", s, names[best]);
  return iso__pfail(c, n, "units must be 'in-lbf', 'SI' or 'mm-N-kg' (in any case), got '%.40s'",
                    s);
}

/* The optional name and gravity (in-lbf only, > 0) of the problem file. */
static int read_name_gravity(iso_pctx *c, const ynode *root, iso_units units, iso_model *m)
{
  const ynode *n;
  const char *s;
  if ((n = iso__pget(root, "name"))) {
    if (iso__pstring(c, n, "name", &s))
      return -1;
    if (iso_model_set_name(m, s))
      return iso__poom(c, n, "out of memory");
  }
  if ((n = iso__pget(root, "gravity"))) {
    double g;
    if (iso__pnumber(c, n, "gravity", &g))
      return -1;
    if (units != ISO_UNITS_IN_LBF)
      return iso__pfail(c, n, "gravity applies to in-lbf units only (%s masses are in kg)",
                        iso_units_name(units));
    if (!(g > 0))
      return iso__pfail(c, n, "gravity must be > 0, got %g", g);
    iso_model_set_gravity(m, g);
  }
  return 0;
}

/* The model is the layout at the design's start point: its start parts,
 * then its start values. */
static int apply_design_start(iso_pctx *c, const ynode *n, const iso_design *d, iso_model *m)
{
  if (iso_design_apply_parts(d, NULL, m))
    return iso__pfail(c, n, "design start parts: %s", iso_model_errmsg(m));
  double *x = malloc(d->n_var * sizeof *x);
  if (!x)
    return iso__poom(c, n, "out of memory");
  for (size_t i = 0; i < d->n_var; i++)
    x[i] = d->var[i].start;
  iso_status st = iso_design_apply(d, x, m);
  free(x);
  if (st) {
    iso__pfail(c, n, "design start point: %s", iso_model_errmsg(m));
    c->oom |= st == ISO_ENOMEM;
    return -1;
  }
  return 0;
}

static int read_problem(iso_pctx *c, const ynode *root, const char *base_dir, iso_model **out,
                        iso_design **dout, iso_env_set **eout, iso_env_pos **epos,
                        iso_catalog *cat, iso_design_pos *pos, iso_frame_set *frames)
{
  static const char *const keys[] = {"name",      "units",   "gravity",      "body",   "defaults",
                                     "isolators", "damping", "environments", "design",
                                     "catalog",   "frames",  NULL};
  *out = NULL;
  *dout = NULL;
  *eout = NULL;
  if (iso__pexpect_map(c, root, "the problem file") ||
      iso__pcheck_keys(c, root, "the problem file", keys))
    return -1;
  const ynode *n;
  const char *s;
  iso_units units;
  if (!(n = iso__prequire(c, root, "the problem file", "units")) ||
      iso__pstring(c, n, "units", &s))
    return -1;
  int u = iso_units_from_name(s);
  if (u < 0)
    return unknown_units(c, n, s);
  units = (iso_units)u;

  /* The model, then its sections in reading order. */
  iso_model *m = iso_model_new(units);
  if (!m)
    return iso__poom(c, root, "out of memory");
  if (read_name_gravity(c, root, units, m))
    goto fail;
  if (!(n = iso__prequire(c, root, "the problem file", "body")) || read_body(c, n, m))
    goto fail;
  defaults d;
  memset(&d, 0, sizeof d);
  if ((n = iso__pget(root, "defaults")) && read_defaults(c, n, &d))
    goto fail;
  if (iso__catalog_read(c, iso__pget(root, "catalog"), cat))
    goto fail;
  if (!(n = iso__prequire(c, root, "the problem file", "isolators")) ||
      read_isolators(c, n, &d, m, cat))
    goto fail;
  if ((n = iso__pget(root, "damping")) && read_damping(c, n, m))
    goto fail;
  /* Before the design: decoupling goals may name frames. */
  if ((n = iso__pget(root, "frames")) && iso__frames_read(c, n, frames))
    goto fail;
  c->frames = frames;
  /* Before the design: design goals may name environments. */
  if ((n = iso__pget(root, "environments")) && iso__env_read(c, n, base_dir, m, eout, epos))
    goto fail;
  if ((n = iso__pget(root, "design"))) {
    if (iso__design_read(c, n, m, cat, dout, pos) ||
        iso__design_bind(c, *dout, pos, *eout, m, n) ||
        apply_design_start(c, n, *dout, m))
      goto fail;
  }
  if (!*dout && check_layout(c, root, m, *eout))
    goto fail;
  *out = m;
  return 0;
fail:
  iso__frames_free(frames);
  c->frames = NULL;
  iso__design_free(*dout);
  *dout = NULL;
  iso__env_free(*eout);
  *eout = NULL;
  free(*epos);
  *epos = NULL;
  iso_model_free(m);
  return -1;
}

/* ---- entry points -------------------------------------------------------- */

static void set_file(iso_diag *diag, const char *name)
{
  snprintf(diag->file, sizeof diag->file, "%s", name);
}

static iso_status fail_at(iso_diag *diag, int line, int col, iso_status st,
                          const char *msg, const char *detail)
{
  diag->line = line;
  diag->column = col;
  snprintf(diag->message, sizeof diag->message, "%s%s%s", msg, detail ? ": " : "",
           detail ? detail : "");
  return st;
}

iso_status iso_problem_load_string(const char *name, const char *text, size_t len,
                                   iso_problem **out, iso_diag *diag)
{
  *out = NULL;
  set_file(diag, name);
  iso_status cs = iso__check_text(text, len, diag);
  if (cs)
    return cs;
  ytree *t = NULL;
  iso_status ps = iso__ytree_parse(text, len, &t, diag);
  if (ps != ISO_OK) {
    iso__diag_sanitize(diag);
    return ps;
  }
  /* Relative time-history files are found beside the problem file: the
   * directory part of name ("" when it has none). */
  const char *slash = strrchr(name, '/');
  size_t dlen = slash ? (size_t)(slash - name) + 1 : 0;
  char *base_dir = malloc(dlen + 1);
  if (!base_dir) {
    iso__ytree_free(t);
    return fail_at(diag, 1, 1, ISO_ENOMEM, "out of memory", NULL);
  }
  memcpy(base_dir, name, dlen);
  base_dir[dlen] = '\0';
  iso_pctx c = {diag, 0, NULL};
  iso_model *m = NULL;
  iso_design *d = NULL;
  iso_env_set *e = NULL;
  iso_env_pos *epos = NULL;
  iso_catalog cat = {0};
  iso_design_pos pos;
  memset(&pos, 0, sizeof pos);
  iso_frame_set frames = {0, NULL};
  int rc = read_problem(&c, iso__ytree_root(t), base_dir, &m, &d, &e, &epos, &cat, &pos,
                        &frames);
  iso__catalog_free(&cat);
  free(base_dir);
  iso__ytree_free(t);
  if (rc) {
    iso__diag_sanitize(diag);
    return c.oom ? ISO_ENOMEM : ISO_EPARSE;
  }
  iso_problem *p = calloc(1, sizeof *p);
  if (!p) {
    iso__frames_free(&frames);
    iso__design_free(d);
    iso__env_free(e);
    free(epos);
    iso_model_free(m);
    return fail_at(diag, 1, 1, ISO_ENOMEM, "out of memory", NULL);
  }
  p->model = m;
  p->design = d;
  p->envs = e;
  p->env_pos = epos;
  memcpy(p->objective_pos, pos.objective, sizeof p->objective_pos);
  p->frames = frames;
  *out = p;
  return ISO_OK;
}

iso_status iso_problem_load(const char *path, iso_problem **out, iso_diag *diag)
{
  *out = NULL;
  set_file(diag, path);
  char *text;
  size_t size;
  iso_status s = iso__read_file(path, "problem file", &text, &size, diag);
  if (s)
    return s;
  s = iso_problem_load_string(path, text, size, out, diag);
  free(text);
  return s;
}

void iso_problem_free(iso_problem *p)
{
  if (!p)
    return;
  iso__frames_free(&p->frames);
  iso__design_free(p->design);
  iso__env_free(p->envs);
  free(p->env_pos);
  iso_model_free(p->model);
  free(p);
}

const iso_model *iso_problem_model(const iso_problem *p) { return p->model; }

const iso_design *iso_problem_design(const iso_problem *p) { return p->design; }

size_t iso_problem_environment_count(const iso_problem *p) { return p->envs ? p->envs->n : 0; }

const iso_environment *iso_problem_environment(const iso_problem *p, size_t i)
{
  return p->envs && i < p->envs->n ? &p->envs->env[i] : NULL;
}

iso_status iso_problem_objective_position(const iso_problem *p, size_t i, int *line, int *col)
{
  int ok = p && p->design && i < p->design->n_objectives && i < 2;
  *line = ok ? p->objective_pos[i].line : 1;
  *col = ok ? p->objective_pos[i].col : 1;
  return ok ? ISO_OK : ISO_ENOTFOUND;
}

iso_status iso_problem_environment_position(const iso_problem *p, size_t i, int *line, int *col)
{
  int ok = p && p->env_pos && i < iso_problem_environment_count(p);
  *line = ok ? p->env_pos[i].line : 1;
  if (col)
    *col = ok ? p->env_pos[i].col : 1;
  return ok ? ISO_OK : ISO_ENOTFOUND;
}

iso_status iso_problem_find_environment(const iso_problem *p, const char *name, size_t *index)
{
  if (!name)
    return ISO_EINVAL;
  for (size_t i = 0; i < iso_problem_environment_count(p); i++)
    if (strcmp(p->envs->env[i].name, name) == 0) {
      if (index)
        *index = i;
      return ISO_OK;
    }
  return ISO_ENOTFOUND;
}

size_t iso_problem_frame_count(const iso_problem *p) { return p->frames.n; }

const char *iso_problem_frame_name(const iso_problem *p, size_t i)
{
  return i < p->frames.n ? p->frames.f[i].name : NULL;
}

iso_status iso_problem_find_frame(const iso_problem *p, const char *name, iso_frame *out)
{
  if (!p || !name || !out)
    return ISO_EINVAL;
  return iso__frame_by_name(&p->frames, name, out) == 0 ? ISO_OK : ISO_ENOTFOUND;
}
