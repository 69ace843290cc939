/*
 * design_int.h - the design's private layout and its reader.
 */
#ifndef ISOLAYOUT_DESIGN_INT_H
#define ISOLAYOUT_DESIGN_INT_H

#include "isolayout/design.h"
#include "problem_int.h"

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
  iso_objective_spec objective;
  iso_robust_spec robust;
  size_t n_refresh;
  size_t *refresh; /* isolators whose stiffness or rotation a variable drives */

};

/* Reads `design:` against the model (isolator names).  0 or -1. */
int iso__design_read(iso_pctx *c, const ynode *n, const iso_model *m, iso_design **out);
void iso__design_free(iso_design *d);
/* Ties environment goals to the environments they name and checks what
 * they need (kind, isolator limits, damping).  at: where to report a
 * missing damping section.  0 or -1. */
struct iso_env_set;
int iso__design_bind(iso_pctx *c, iso_design *d, const struct iso_env_set *envs,
                     const iso_model *m, const ynode *at);

#endif
