/*
 * sweep_def_int.h - the layout of a loaded sweep, shared by its reader
 * (sweep_read.c) and its cases (sweep.c).
 */
#ifndef ISOLAYOUT_SWEEP_DEF_INT_H
#define ISOLAYOUT_SWEEP_DEF_INT_H

#include <stddef.h>
#include <stdint.h>

#include "isolayout/sweep.h"
#include "model_int.h"
#include "problem_int.h"

#define MAX_SAMPLES 100000000.0      /* 10^8 cases for the random plans */
#define MAX_LHS_ENTRIES 100000000.0  /* samples x range parameters (permutations) */
#define MAX_GRID_CASES 1000000000.0  /* 10^9 grid cases */
#define MAX_SEED 9007199254740992.0  /* 2^53: every integer up to it is exact */

typedef enum tkind {
  T_MASS = 0, /* body.mass */
  T_CG,       /* body.cg.<sub>, sub 0..2 */
  T_INERTIA,  /* body.inertia.<entry>, sub 0..5: Jx Jy Jz Jxy Jxz Jyz */
  T_ISO,      /* isolator index, sub: iso_field */
  T_LIMIT,    /* isolator index, sub 0 rated_load, 1 sway_space, 2 loss_factor,
                 3 dynamic_factor (mount scalars that leave kb alone) */
  T_LO,       /* design variable index: lower bound */
  T_HI,       /* design variable index: upper bound */
  T_DAMPING   /* damping.ratio (all six ratios) */
} tkind;

typedef struct target {
  tkind kind;
  int sub;
  size_t index;
} target;

typedef enum pkind { P_VALUES = 0, P_RANGE, P_TOLERANCE } pkind;

typedef struct param {
  pkind kind;
  char *label;     /* the field path as written */
  size_t n_target;
  target *t;       /* [n_target] */
  size_t n_values;
  double *values;  /* values: [n_values] */
  double from, to; /* range */
  size_t count;    /* range: grid points (0 when not given) */
  int log;         /* range: scale log */
  double relative; /* tolerance */
  int uniform;     /* tolerance: distribution uniform (else normal) */
  size_t col;      /* first column */
  size_t levels;   /* grid: values or points */
  size_t stride;   /* grid: cases between consecutive levels */
  uint32_t *perm;  /* latin hypercube range parameter: [samples] strata */
} param;

struct iso_sweep {
  iso_problem *base;
  iso_sweep_action action;
  iso_sweep_plan plan;
  size_t samples;
  uint64_t seed;
  size_t n_param;
  param *p;
  size_t n_case;
  size_t n_col;
  char **col;        /* [n_col] column names */
  unsigned outputs;  /* ISO__SWEEP_OUT_* bits */
  uint64_t fingerprint;
  int tolerance;     /* a tolerance study: some parameter is a tolerance */
  int has_body;      /* a parameter sets a body scalar */
  int has_damping;   /* a parameter sets damping.ratio */
  int has_bounds;    /* a parameter sets design bounds */
  size_t n_refresh;
  size_t *refresh;   /* isolators whose stiffness or rotation a parameter sets */
};

/* The T_LIMIT subs by name, and their storage in a mount. */
static const char *const iso__limit_names[4] = {"rated_load", "sway_space", "loss_factor",
                                                "dynamic_factor"};

static inline double *iso__limit_slot(iso_mount *mt, int sub)
{
  return sub == 0 ? &mt->rated_load : sub == 1 ? &mt->sway_space : sub == 2 ? &mt->loss
                                                                          : &mt->dyn_factor;
}

static inline double iso__limit_value(const iso_mount *mt, int sub)
{
  return sub == 0 ? mt->rated_load : sub == 1 ? mt->sway_space : sub == 2 ? mt->loss
                                                                       : mt->dyn_factor;
}

#define PERM_TAG 0x4c48535f5045524dULL /* "LHS_PERM": the latin hypercube permutations' stream */

/* ---- field paths (sweep_fields.c) ---- */

/* The closest of a NULL-terminated list, or NULL when none is close. */
const char *iso__sweep_nearest(const char *word, const char *const *cands);
/* Resolves the field path at `at` into p's targets against the base
 * problem.  0, or -1 after a positioned diagnostic. */
int iso__sweep_read_path(iso_pctx *c, const ynode *at, const char *path,
                         const iso_problem *base, param *p);
/* The column name of target t (malloc'd), or NULL out of memory. */
char *iso__sweep_target_name(const iso_sweep *s, const target *t);

#endif
