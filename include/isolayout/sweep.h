/*
 * isolayout/sweep.h - parameter sweeps and tolerance studies.
 *
 * A sweep file (YAML; docs/sweeps.md) names a base problem, an action
 * (modes | optimize | response), a plan (grid | latin_hypercube |
 * monte_carlo) and parameters that change fields of the base problem.
 * Case i of a sweep is a pure function of the sweep file, the base problem
 * and i: its inputs and random draws come from a generator seeded with
 * (seed, i), so any number of threads or MPI ranks, in any order, produce
 * the same cases and the same result rows.
 *
 * Ownership: iso_sweep_load() returns a sweep the caller frees with
 * iso_sweep_free() (accepts NULL).  A sweep is read-only once loaded and
 * may be shared by threads; per-thread state lives in an iso_sweep_worker.
 */
#ifndef ISOLAYOUT_SWEEP_H
#define ISOLAYOUT_SWEEP_H

#include <stddef.h>
#include <stdint.h>

#include "isolayout/design.h"
#include "isolayout/export.h"
#include "isolayout/model.h"
#include "isolayout/problem.h"
#include "isolayout/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum iso_sweep_action {
  ISO_SWEEP_MODES = 0,
  ISO_SWEEP_OPTIMIZE,
  ISO_SWEEP_RESPONSE
} iso_sweep_action;

typedef enum iso_sweep_plan {
  ISO_PLAN_GRID = 0,
  ISO_PLAN_LATIN_HYPERCUBE,
  ISO_PLAN_MONTE_CARLO
} iso_sweep_plan;

typedef struct iso_sweep iso_sweep;

/* Reads and validates a sweep file and its base problem.  Errors in either
 * are FILE:LINE:COL diagnostics.  Returns ISO_OK, ISO_EIO, ISO_EPARSE,
 * ISO_ENOMEM. */
ISO_API iso_status iso_sweep_load(const char *path, iso_sweep **out, iso_diag *diag);
/* The tolerance study of a problem: monte_carlo over every isolator
 * stiffness with the given relative tolerance (normal, sigma = relative /
 * 3 unless uniform), action modes, scoring the problem's goals.  The path
 * is used as given (any bytes).  Returns ISO_OK; ISO_EINVAL for an
 * argument out of range (diag at the problem file's 1:1); ISO_EIO,
 * ISO_EPARSE (diag at the problem file's own position, 1:1 when it cannot
 * be read); ISO_ENOMEM. */
ISO_API iso_status iso_sweep_tolerance(const char *problem_path, double relative,
                                       int uniform, size_t samples, unsigned long seed,
                                       iso_sweep **out, iso_diag *diag);
ISO_API void iso_sweep_free(iso_sweep *s);

ISO_API size_t iso_sweep_case_count(const iso_sweep *s);
ISO_API iso_sweep_action iso_sweep_get_action(const iso_sweep *s);
ISO_API iso_sweep_plan iso_sweep_get_plan(const iso_sweep *s);
ISO_API const iso_problem *iso_sweep_base(const iso_sweep *s);
/* A 64-bit fingerprint of the sweep file's and the base problem's bytes
 * (and of the tolerance settings): a changed sweep is refused against an
 * existing output directory. */
ISO_API uint64_t iso_sweep_fingerprint(const iso_sweep *s);
/* The columns a case's parameters fill, e.g. "body.mass", "I3.kz". */
ISO_API size_t iso_sweep_column_count(const iso_sweep *s);
ISO_API const char *iso_sweep_column_name(const iso_sweep *s, size_t c);
/* Whether the sweep is a tolerance study (a yield is reported). */
ISO_API int iso_sweep_is_tolerance(const iso_sweep *s);

/* Case i: OUT: values[iso_sweep_column_count()] and m, d set to the case's
 * layout and design (m a clone of the base model, d a clone of the base
 * design or NULL when the base has none).  Returns ISO_OK, ISO_ERANGE (the
 * case's inputs are invalid: negative mass, ...; the message says which),
 * ISO_EINVAL (i out of range). */
ISO_API iso_status iso_sweep_case(const iso_sweep *s, size_t i, double *values, iso_model *m,
                                  iso_design *d, char *message, size_t message_size);


#ifdef __cplusplus
}
#endif
#endif
