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
#include <stdio.h>

#include "isolayout/design.h"
#include "isolayout/environment.h"
#include "isolayout/export.h"
#include "isolayout/frames.h"
#include "isolayout/modal.h"
#include "isolayout/model.h"
#include "isolayout/outdir.h"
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

/* Where objective i of the design section is in the file: the value of its
 * `maximize` or `minimize` key (1-based line and column), for a command's
 * positioned message about an objective once the file is loaded (the
 * reader keeps parser positions; the public structs do not carry them).
 * OUT: *line, *col (1, 1 when there is no objective i).  ISO_OK, or
 * ISO_ENOTFOUND past iso_design_objective_count(). */
ISO_API iso_status iso_problem_objective_position(const iso_problem *p, size_t i, int *line,
                                                  int *col);

/* The environments section (environment.h): count, i-th, and by name
 * (ISO_ENOTFOUND when there is none of that name). */
ISO_API size_t iso_problem_environment_count(const iso_problem *p);
ISO_API const iso_environment *iso_problem_environment(const iso_problem *p, size_t i);
ISO_API iso_status iso_problem_find_environment(const iso_problem *p, const char *name,
                                                size_t *index);
/* Where environment i is in the file: its mapping (1-based line and column;
 * a block mapping starts at its first key), for a command's positioned
 * message about an environment (as iso_problem_objective_position()).
 * OUT: *line, *col (col may be NULL; 1, 1 when there is no environment i).
 * ISO_OK, or ISO_ENOTFOUND past iso_problem_environment_count(). */
ISO_API iso_status iso_problem_environment_position(const iso_problem *p, size_t i, int *line,
                                                    int *col);

/* The frames of the `frames:` section (frames.h, iso_frame; docs/problem-format.md):
 * count, i-th name (NULL past the end), and a frame by name: model,
 * principal, tra or one of the section's.  OUT: *out.  ISO_ENOTFOUND when
 * there is no frame of that name. */
ISO_API size_t iso_problem_frame_count(const iso_problem *p);
ISO_API const char *iso_problem_frame_name(const iso_problem *p, size_t i);
ISO_API iso_status iso_problem_find_frame(const iso_problem *p, const char *name,
                                          iso_frame *out);

/* ---- writing problem files ------------------------------------------------ */

/* Writes m (and d, with each variable's start set to x[i]; x may be NULL
 * for the design's own starts) as a complete problem file that
 * iso_problem_load() reads back to the same model.  Numbers are written
 * with 17 significant digits.  With a catalog in d, the catalog too, and
 * `part:` (not the part's fields) on each isolator that still holds its
 * part's values; each part variable starts at the part m's isolators are.
 * Returns ISO_OK or ISO_EIO. */
ISO_API iso_status iso_problem_write(FILE *f, const iso_model *m, const iso_design *d,
                                     const double *x);

/* Appends the problem's `environments:` section (if any) in a form
 * iso_problem_load() reads back to the same values: after
 * iso_problem_write(), this makes best.yaml complete. */
ISO_API iso_status iso_problem_write_environments(FILE *f, const iso_problem *p);

/* Writes DIR/name (isolayout/outdir.h) as iso_problem_write() and
 * iso_problem_write_environments() together would (p may be NULL: no
 * environments), except that a time history of more than 4096 samples is
 * written beside it as DIR/history_<stem>.csv and named by `file:`, so
 * that the file loads back whatever the record's length.  ISO_OK; ISO_EIO
 * (iso_outdir_message() says why); ISO_ERANGE when a record's CSV would
 * pass the reader's 64 MiB limit (nothing is written). */
ISO_API iso_status iso_problem_write_file(iso_outdir *od, const char *name,
                                          const iso_model *m, const iso_design *d,
                                          const double *x, const iso_problem *p);

#ifdef __cplusplus
}
#endif
#endif
