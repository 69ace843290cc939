/*
 * design_read_int.h - the reader of a problem's `design:` section.
 */
#ifndef ISOLAYOUT_DESIGN_READ_INT_H
#define ISOLAYOUT_DESIGN_READ_INT_H

#include "design_int.h"
#include "problem_int.h"

/* ---- the catalog (part_read.c; docs/problem-format.md "Catalog") ---------- */
typedef struct iso_catalog {
  size_t n;
  iso_part *part;     /* [n]; names point into the YAML tree (valid while reading) */
  size_t n_iso;
  unsigned *own;      /* [n_iso] ISO_PART_* bits of the fields an isolator gives itself */
  const iso_part **iso_part; /* [n_iso] the part an isolator names (`part:`), or NULL */
} iso_catalog;

/* `catalog:` (n may be NULL: none); *cat is zeroed first.  0 or -1. */
int iso__catalog_read(iso_pctx *c, const ynode *n, iso_catalog *cat);
void iso__catalog_free(iso_catalog *cat);
/* Room for n_iso isolators' entries.  0 or -1. */
int iso__catalog_isolators(iso_pctx *c, const ynode *at, iso_catalog *cat, size_t n_iso);
/* An isolator mapping's `part:` (OUT: *part, NULL without one) and the
 * part fields it gives itself (*own), with the conflict between them (a
 * field given where the part sets it) as an error.  0 or -1. */
int iso__isolator_part(iso_pctx *c, const ynode *map, const iso_catalog *cat,
                       const iso_part **part, unsigned *own);
/* One discrete variable (a design variable with `parts:`) into d->disc[k];
 * owner[n_iso]: the discrete variable (index + 1) that already has the
 * isolator.  0 or -1. */
int iso__discrete_read(iso_pctx *c, const ynode *n, iso_design *d, size_t k,
                       const iso_catalog *cat, const iso_model *m, size_t *owner);
/* Copies the catalog into the design (its parts, names owned).  0 or -1. */
int iso__design_catalog_copy(iso_pctx *c, const ynode *at, iso_design *d,
                             const iso_catalog *cat);

/* ---- where goals are (the reader's side table) ----------------------------
 * Parser positions are no part of the public structs: the reader keeps
 * them here, beside the iso_goal each belongs to, for the errors it
 * reports once the whole file is read (iso__design_bind) and for a
 * command's messages about an objective (iso_problem_objective_position). */
typedef struct iso_goal_pos {
  int line, col;         /* the goal's kind key; an objective's maximize/minimize value */
  int env_line, env_col; /* its environment name (0, 0 without one) */
} iso_goal_pos;

typedef struct iso_design_pos {
  iso_goal_pos goal[ISO_MAX_GOALS]; /* [n_goal], as d->goal */
  iso_goal_pos objective[2];        /* [n_objectives], as d->objectives */
} iso_design_pos;

/* ---- the section's parts (design_goal_read.c, design_objective_read.c,
 * design_settings_read.c) --------------------------------------------------- */
/* `dof: D` (one of x y z rx ry rz) into *dof.  0 or -1. */
int iso__design_dof_read(iso_pctx *c, const ynode *n, int *dof);
/* `dofs: [z, rx]` (e may be NULL: every DOF) as a bit mask.  0 or -1. */
int iso__design_dofs_read(iso_pctx *c, const ynode *e, unsigned *mask);
/* The keys of an environment goal (or of an objective measuring one) in
 * mapping p, what naming it in messages; need_limit: its limit (max,
 * max_g, max_fraction) is required, else g->max is +inf.  0 or -1. */
int iso__env_goal_read(iso_pctx *c, const ynode *p, const char *what, iso_goal *g,
                       int need_limit, iso_goal_pos *pos);
/* One goal `{KIND: {...}}` into *g (zeroed first), OUT: *pos where it is.
 * 0 or -1. */
int iso__goal_read(iso_pctx *c, const ynode *n, iso_goal *g, iso_goal_pos *pos);
/* `objective:`, one mapping or a list of two, into d's objectives (d's
 * robust section read first: yield needs it), OUT: pos[n_objectives].
 * 0 or -1. */
int iso__objectives_read(iso_pctx *c, const ynode *n, iso_design *d, iso_goal_pos pos[2]);
/* `optimizer:` over the defaults in *o.  0 or -1. */
int iso__optimizer_read(iso_pctx *c, const ynode *n, iso_optimizer_settings *o);
/* `robust:` into *r.  0 or -1. */
int iso__robust_read(iso_pctx *c, const ynode *n, iso_robust_spec *r);

/* Reads `design:` against the model (isolator names) and the catalog.
 * OUT: *out, *pos where its goals and objectives are.  0 or -1. */
int iso__design_read(iso_pctx *c, const ynode *n, const iso_model *m, const iso_catalog *cat,
                     iso_design **out, iso_design_pos *pos);
/* Ties environment goals to the environments they name and checks what
 * they need (kind, isolator limits, damping).  at: where to report a
 * missing damping section.  0 or -1. */
struct iso_env_set;
int iso__design_bind(iso_pctx *c, iso_design *d, const iso_design_pos *pos,
                     const struct iso_env_set *envs, const iso_model *m, const ynode *at);

#endif
