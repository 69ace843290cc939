/*
 * isolayout/design.h - the design section: variables, goals, optimizer
 * settings (problem file key `design:`; format in docs/problem-format.md).
 *
 * A variable is one scalar x_i in [lo, hi] that drives one or more
 * isolator fields: field = factor * x_i (factor c for a set entry written
 * c*FIELD, -1 for one written with a leading '-', else 1).  A discrete
 * variable (iso_discrete) chooses one catalog part (model.h iso_part) for
 * the isolators of its set; parts are applied before the continuous
 * variables.  A goal scores the modal solution (objective.h).
 *
 * Ownership: a design belongs to the problem it was read with
 * (iso_problem_design()); the pointers returned here stay valid as long as
 * the problem does.
 */
#ifndef ISOLAYOUT_DESIGN_H
#define ISOLAYOUT_DESIGN_H

#include <stddef.h>

#include "isolayout/export.h"
#include "isolayout/frames.h"
#include "isolayout/modal.h"
#include "isolayout/model.h"

#ifdef __cplusplus
extern "C" {
#endif

#define ISO_MAX_GOALS 64

typedef struct iso_link {
  size_t isolator; /* index in the model */
  iso_field field;
  double factor;   /* field = factor * x, finite and != 0 (c*FIELD; -FIELD is -1) */
} iso_link;

typedef struct iso_variable {
  const char *name;
  size_t n_links;
  const iso_link *links;
  double lo, hi;   /* bounds, lo < hi */
  double start;    /* in [lo, hi] */
} iso_variable;

/* A discrete variable (docs/optimizer.md "Parts"): one part among parts
 * for every isolator of its set.  The parts are indices into the design's
 * catalog (iso_design_part()); a choice is an index into parts. */
typedef struct iso_discrete {
  const char *name;
  size_t n_parts;
  const size_t *parts;     /* [n_parts] */
  size_t n_isolators;
  const size_t *isolators; /* [n_isolators] indices in the model */
  size_t start;            /* the file's choice, < n_parts */
} iso_discrete;

typedef enum iso_goal_kind {
  ISO_GOAL_BAND = 0,   /* frequencies of modes inside [min_hz, max_hz] */
  ISO_GOAL_TARGET,     /* one mode at hz within a relative tolerance */
  ISO_GOAL_DECOUPLING, /* KED share of each mode's assigned DOF >= min_fraction */
  ISO_GOAL_SEPARATION, /* consecutive frequency ratios >= min_ratio */
  ISO_GOAL_TRA,        /* the roll mode's KED share of rotation about the TRA >= min_fraction */
  /* environment goals (environment.h); each "value <= max" */
  ISO_GOAL_GRMS,              /* psd: GRMS of a CG DOF or a point */
  ISO_GOAL_PEAK_ACCELERATION, /* half_sine, time_history: peak absolute acceleration, G */
  ISO_GOAL_SWAY,              /* largest isolator deflection / sway space */
  ISO_GOAL_ISOLATOR_LOAD,     /* static: largest isolator load / rated load */
  ISO_GOAL_STATIC_DEFLECTION, /* static: a CG DOF, or the largest isolator deflection */
  ISO_GOAL_TRANSMISSIBILITY,  /* |T| of a CG DOF or a point at one frequency */
  ISO_GOAL_MOUNT_FORCE,       /* the largest isolator force into the structure (local axes) */
  ISO_GOAL_TRANSMITTED_FORCE, /* the total force into the structure, |F| */
  ISO_GOAL_KIND_COUNT
} iso_goal_kind;

typedef struct iso_goal {
  iso_goal_kind kind;
  double weight;       /* > 0, default 1 */
  int hard;            /* a constraint rather than a penalty */
  unsigned modes;      /* band: bit j selects mode j+1 (ascending) */
  int dof;             /* band: the mode assigned to this DOF, or -1 */
  int mode;            /* target: 0-based mode index */
  unsigned dofs;       /* decoupling: bit k selects modes assigned to DOF k */
  double min_hz, max_hz; /* band */
  double hz, tolerance;  /* target */
  double min_fraction;   /* decoupling, tra */
  iso_frame frame;       /* decoupling: the frame of the shares and the assignment
                            (default the model frame); tra: ISO_FRAME_TRA */
  double min_ratio;      /* separation */
  /* environment goals */
  char environment[64];  /* the environment's name */
  const struct iso_environment *env; /* bound by the problem loader */
  int has_at;            /* a point (at) rather than a CG DOF (dof) */
  double at[3];          /* model frame */
  int axis;              /* the point's axis, -1 = the largest of the three */
  double max;            /* the limit: GRMS, G, fraction, length, |T| */
  int input;             /* transmissibility: base input axis 0..2 */
  double at_hz;          /* transmissibility: frequency */
  char isolator[64];     /* mount_force: one isolator's name ("" = every isolator) */
  int iso_index;         /* mount_force: its index, bound by the loader; -1 = every one */
} iso_goal;

typedef struct iso_optimizer_settings {
  char algorithm[64];       /* "auto" or an NLopt name, e.g. "LN_BOBYQA" */
  char local_algorithm[64]; /* for G_MLSL*, AUGLAG*; "" = default */
  size_t max_evaluations;   /* default 20000 */
  double max_seconds;       /* default 60; 0 = no limit */
  unsigned long seed;       /* default 1; also shifts auto's low-discrepancy sample */
  double margin;            /* auto aims every goal item at g <= -margin (default
                               1e-3), so that a satisfied answer is inside its goals */
  size_t max_combinations;  /* parts: every combination is searched when there
                               are at most this many (default 256; 0 = 256) */
} iso_optimizer_settings;

/* What "best" means among the layouts that meet every goal (`objective:`
 * in the design section; docs/optimizer.md).  ISO_OBJ_NONE: the goals
 * alone (the first layout that meets them).  ISO_OBJ_MARGIN: the smallest
 * normalized margin -g over every goal item, maximized.  ISO_OBJ_MEASURE:
 * the value of measure (a goal whose limit is not used: decoupling ->
 * smallest KED share of the selected DOFs, separation -> smallest
 * ratio, target -> the mode's frequency, band with dof -> the frequency of
 * the mode assigned to it, an environment goal -> its value, e.g.
 * mount_force -> the largest isolator force into the structure,
 * transmitted_force -> the magnitude of the total force). */
typedef enum iso_objective_kind {
  ISO_OBJ_NONE = 0,
  ISO_OBJ_MARGIN,
  ISO_OBJ_MEASURE,
  ISO_OBJ_YIELD /* the smoothed robust yield (isolayout/robust.h), maximized */
} iso_objective_kind;

typedef struct iso_objective_spec {
  iso_objective_kind kind;
  int maximize;          /* 1: larger is better; 0: smaller */
  char quantity[32];     /* as written: "margin", "decoupling", "frequency", "grms", ... */
  iso_goal measure;      /* ISO_OBJ_MEASURE */
} iso_objective_spec;

/* Tolerances a robust layout is designed for (`robust:` in the design
 * section; docs/optimizer.md "Robust layouts").  They mean what
 * `isolayout tolerance` means (docs/sweeps.md): every isolator stiffness
 * axis gets its own factor, stiffness and mass are relative, the CG offset
 * is absolute (model length units, one draw per axis); normal: 3 sigma =
 * the tolerance, uniform: the half-width. */
typedef struct iso_robust_spec {
  int enabled;          /* the design has a robust section */
  double stiffness;     /* relative, >= 0 (0: not varied) */
  double mass;          /* relative, >= 0 */
  double cg;            /* absolute, length units, >= 0 */
  int uniform;          /* 1: uniform, 0: normal (default) */
  size_t samples;       /* the search's fixed samples (default 64) */
  unsigned long seed;   /* of the search's samples (default 1) */
  double min_yield;     /* a constraint on the smoothed yield, 0 = none */
  double smoothing;     /* logistic width, in units of g (default 0.002) */
  size_t verify_samples; /* draws of the independent check (default 10000) */
} iso_robust_spec;

typedef struct iso_design iso_design;

ISO_API size_t iso_design_variable_count(const iso_design *d);
ISO_API const iso_variable *iso_design_variable(const iso_design *d, size_t i);
ISO_API size_t iso_design_goal_count(const iso_design *d);
ISO_API const iso_goal *iso_design_goal(const iso_design *d, size_t i);
ISO_API const iso_optimizer_settings *iso_design_settings(const iso_design *d);
/* The design's objective (kind ISO_OBJ_NONE when it has none). */
ISO_API const iso_objective_spec *iso_design_objective(const iso_design *d);
/* How many objectives `objective:` gives: 0 (none), 1 (a mapping) or 2
 * (a list of two, the trade-off `isolayout pareto` draws;
 * iso_design_objective() is then the first).  _at(): objective i, NULL
 * past the count. */
ISO_API size_t iso_design_objective_count(const iso_design *d);
ISO_API const iso_objective_spec *iso_design_objective_at(const iso_design *d, size_t i);
/* The design's tolerances (enabled 0 when it has no robust section). */
ISO_API const iso_robust_spec *iso_design_robust(const iso_design *d);
/* A copy the caller owns (free with iso_design_free(), which accepts
 * NULL); NULL when out of memory.  Sweeps and the optimizer change copies:
 * bounds, settings. */
ISO_API iso_design *iso_design_clone(const iso_design *d);
ISO_API void iso_design_free(iso_design *d);
/* New bounds [lo, hi] of variable (the start is clamped into them).
 * ISO_EINVAL; ISO_ERANGE for empty or non-finite bounds or bounds that
 * would allow a negative stiffness. */
ISO_API iso_status iso_design_set_bounds(iso_design *d, size_t variable, double lo, double hi);
/* Replaces the settings (for the settings a run actually used). */
ISO_API iso_status iso_design_set_settings(iso_design *d, const iso_optimizer_settings *s);
/* "band", "target", "decoupling", "separation". */
ISO_API const char *iso_goal_kind_name(iso_goal_kind k);
/* One line describing g, e.g. "band: mode of DOF z in [40, 55] Hz" or
 * "grms of CG z in random_z <= 3", into buf[n] (cut to fit); returns buf.
 * The one description every report (report.md, report.html, summary.md)
 * shows. */
ISO_API const char *iso_goal_describe(const iso_goal *g, char *buf, size_t n);

/* ---- parts ---------------------------------------------------------------
 * The discrete variables and the catalog they choose from. */
ISO_API size_t iso_design_discrete_count(const iso_design *d);
ISO_API const iso_discrete *iso_design_discrete(const iso_design *d, size_t i);
ISO_API size_t iso_design_part_count(const iso_design *d);
ISO_API const iso_part *iso_design_part(const iso_design *d, size_t i);
/* Makes every isolator of discrete variable k the part
 * parts[choice[k]] (choice NULL: the starts).  ISO_EINVAL for a choice out
 * of range. */
ISO_API iso_status iso_design_apply_parts(const iso_design *d, const size_t *choice,
                                          iso_model *m);
/* The number of combinations of parts (the product of the variables' part
 * counts; SIZE_MAX when it overflows; 1 without discrete variables). */
ISO_API size_t iso_design_combinations(const iso_design *d);

/* Sets every linked field of m to factor * x[i]. */
ISO_API iso_status iso_design_apply(const iso_design *d, const double *x, iso_model *m);

#ifdef __cplusplus
}
#endif
#endif
