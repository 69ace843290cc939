/*
 * design_int.h - the design's private layout.  Its reader is in the io
 * layer (design_read_int.h).
 */
#ifndef ISOLAYOUT_DESIGN_INT_H
#define ISOLAYOUT_DESIGN_INT_H

#include "isolayout/design.h"

typedef struct iso_var_int {
  char *name;
  iso_link *links;
  size_t n_links, cap_links;
  double lo, hi, start;
  char **set_text;       /* [n_links], the set entries as written */
  size_t relax;          /* 1 + the discrete variable this one relaxes (the mixed
                            search's own designs, discrete.c), 0: an ordinary one */
} iso_var_int;

/* A discrete variable: which part its isolators are. */
typedef struct iso_disc_int {
  char *name;
  size_t n_parts;
  size_t *parts;   /* [n_parts] indices into the design's catalog */
  size_t n_iso;
  size_t *iso;     /* [n_iso] isolators it makes that part */
  size_t start;    /* index into parts */
} iso_disc_int;

struct iso_design {
  size_t n_disc;
  iso_disc_int *disc;  /* [n_disc], applied before the continuous variables */
  iso_discrete *dpub;  /* public views of disc, [n_disc] */
  size_t n_part;
  iso_part *part;      /* [n_part] the file's catalog; names owned */
  size_t n_var;
  iso_var_int *var;
  iso_variable *pub; /* public views of var, [n_var] */
  size_t n_goal;
  iso_goal goal[ISO_MAX_GOALS];
  iso_optimizer_settings opt;
  iso_objective_spec objective; /* the one searched: objectives[0] under a list */
  size_t n_objectives;          /* 0, 1, or 2 for a list (isolayout pareto) */
  iso_objective_spec objectives[2];
  iso_robust_spec robust;
  size_t n_refresh;
  size_t *refresh; /* isolators whose stiffness or rotation a variable drives */
};

void iso__design_free(iso_design *d);
/* design_parts.c: the discrete variables and the catalog of d freed, or
 * copied into c (0, or -1 out of memory with what was copied left for
 * iso__design_parts_free()). */
void iso__design_parts_free(iso_design *d);
int iso__design_parts_clone(const iso_design *d, iso_design *c);
/* The relaxation of discrete variable k at t in [0, n_parts - 1]: every
 * field its parts set, interpolated linearly between parts[floor(t)] and
 * the next, on each of its isolators (named after the nearer part). */
void iso__design_relax_apply(const iso_design *d, size_t k, double t, iso_model *m);
/* Whether [lo, hi] can be variable j's bounds (iso_design_set_bounds()'s
 * rule): 0; 1 when they are not finite or empty; 2 when a stiffness the
 * variable drives could go negative, *link (may be NULL) that link. */
int iso__design_bounds_check(const iso_design *d, size_t j, double lo, double hi, size_t *link);

#endif
