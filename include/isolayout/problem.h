/*
 * isolayout/problem.h - problem files (YAML 1.2; JSON is valid YAML).
 *
 * The format is documented in docs/problem-format.md.  Loading validates
 * the whole file: on any error nothing is returned but a diagnostic with
 * the file, the 1-based line and column of the offending node and a
 * message.  Input is treated as hostile: files over ISO_PROBLEM_MAX_BYTES,
 * binary data, aliases, nesting deeper than ISO_PROBLEM_MAX_DEPTH and
 * more than ISO_PROBLEM_MAX_NODES nodes are refused with a diagnostic.
 *
 * Ownership: *out is the caller's, freed with iso_problem_free() (accepts
 * NULL).  The model returned by iso_problem_model() belongs to the problem.
 */
#ifndef ISOLAYOUT_PROBLEM_H
#define ISOLAYOUT_PROBLEM_H

#include <stddef.h>

#include "isolayout/design.h"
#include "isolayout/environment.h"
#include "isolayout/export.h"
#include "isolayout/model.h"
#include "isolayout/status.h"

#ifdef __cplusplus
extern "C" {
#endif

#define ISO_PROBLEM_MAX_BYTES ((size_t)64 << 20) /* 64 MiB */
#define ISO_PROBLEM_MAX_DEPTH 32
#define ISO_PROBLEM_MAX_NODES ((size_t)2 << 20) /* 100,000 isolators need ~1.4 Mi */

/* Where and what: FILE:LINE:COL: error: MESSAGE. */
typedef struct iso_diag {
  char file[1024];    /* as given by the caller */
  int line;           /* 1-based */
  int column;         /* 1-based */
  char message[1024]; /* one line, no trailing newline */
} iso_diag;

typedef struct iso_problem iso_problem;

/* Reads and validates path.  OUT: *out on ISO_OK; *diag on failure.
 * Returns ISO_OK, ISO_EIO (cannot read), ISO_EPARSE (invalid) or
 * ISO_ENOMEM. */
ISO_API iso_status iso_problem_load(const char *path, iso_problem **out,
                                    iso_diag *diag);

/* The same from memory; name is used in diagnostics. */
ISO_API iso_status iso_problem_load_string(const char *name, const char *text,
                                           size_t len, iso_problem **out,
                                           iso_diag *diag);

ISO_API void iso_problem_free(iso_problem *p);

/* The layout; with a design section, at the design's start point. */
ISO_API const iso_model *iso_problem_model(const iso_problem *p);
/* The design section, or NULL when the file has none. */
ISO_API const iso_design *iso_problem_design(const iso_problem *p);

/* The environments section (environment.h): count, i-th, and by name
 * (ISO_ENOTFOUND when there is none of that name). */
ISO_API size_t iso_problem_environment_count(const iso_problem *p);
ISO_API const iso_environment *iso_problem_environment(const iso_problem *p, size_t i);
ISO_API iso_status iso_problem_find_environment(const iso_problem *p, const char *name,
                                                size_t *index);

#ifdef __cplusplus
}
#endif
#endif
