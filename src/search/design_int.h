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
} iso_var_int;

struct iso_design {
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
/* Whether [lo, hi] can be variable j's bounds (iso_design_set_bounds()'s
 * rule): 0; 1 when they are not finite or empty; 2 when a stiffness the
 * variable drives could go negative, *link (may be NULL) that link. */
int iso__design_bounds_check(const iso_design *d, size_t j, double lo, double hi, size_t *link);

#endif
