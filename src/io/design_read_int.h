/*
 * design_read_int.h - the reader of a problem's `design:` section.
 */
#ifndef ISOLAYOUT_DESIGN_READ_INT_H
#define ISOLAYOUT_DESIGN_READ_INT_H

#include "design_int.h"
#include "problem_int.h"

/* Reads `design:` against the model (isolator names).  0 or -1. */
int iso__design_read(iso_pctx *c, const ynode *n, const iso_model *m, iso_design **out);
/* Ties environment goals to the environments they name and checks what
 * they need (kind, isolator limits, damping).  at: where to report a
 * missing damping section.  0 or -1. */
struct iso_env_set;
int iso__design_bind(iso_pctx *c, iso_design *d, const struct iso_env_set *envs,
                     const iso_model *m, const ynode *at);

#endif
