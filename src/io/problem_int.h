/*
 * problem_int.h - helpers the problem-file readers share: diagnostics at a
 * node, key checking with "did you mean", typed scalar and vector reads.
 * Every helper returns 0 on success and -1 after filling the diagnostic.
 */
#ifndef ISOLAYOUT_PROBLEM_INT_H
#define ISOLAYOUT_PROBLEM_INT_H

#include "isolayout/frames.h"
#include "isolayout/modal.h"
#include "isolayout/problem.h"
#include "yaml_int.h"

struct iso_frame_set;

typedef struct iso_pctx {
  iso_diag *diag;
  int oom; /* a failure was for want of memory (ISO_ENOMEM, not ISO_EPARSE) */
  const struct iso_frame_set *frames; /* the file's frames: section, once read (or NULL) */
} iso_pctx;

int iso__pfail(iso_pctx *c, const ynode *n, const char *fmt, ...) ISO_PRINTF(3, 4);
/* iso__pfail() for an allocation that failed: also sets c->oom. */
int iso__poom(iso_pctx *c, const ynode *n, const char *fmt, ...) ISO_PRINTF(3, 4);
/* The value under key in map, or NULL. */
const ynode *iso__pget(const ynode *map, const char *key);
/* n must be a mapping (what names it in the message). */
int iso__pexpect_map(iso_pctx *c, const ynode *n, const char *what);
int iso__pexpect_seq(iso_pctx *c, const ynode *n, const char *what);
/* Rejects duplicate keys, non-scalar keys and keys not in allowed
 * (NULL-terminated), suggesting the closest allowed key. */
int iso__pcheck_keys(iso_pctx *c, const ynode *map, const char *what,
                     const char *const *allowed);
/* A required key: its node, or NULL after a "missing key" diagnostic. */
const ynode *iso__prequire(iso_pctx *c, const ynode *map, const char *what,
                           const char *key);
int iso__pnumber(iso_pctx *c, const ynode *n, const char *what, double *out);
int iso__pvector(iso_pctx *c, const ynode *n, const char *what, size_t len,
                 double *out);
int iso__pstring(iso_pctx *c, const ynode *n, const char *what, const char **out);
int iso__pbool(iso_pctx *c, const ynode *n, const char *what, int *out);

/* Levenshtein distance (64 for words over 63 characters) and whether a
 * candidate at that distance is close enough to suggest ("did you mean"). */
size_t iso__edit_distance(const char *a, const char *b);
int iso__pnear(const char *word, size_t distance);

/* ---- reading files (problem and sweep files) ------------------------------ */
/* Reads a whole regular file of at most ISO_PROBLEM_MAX_BYTES.  OUT: *text
 * (malloc'd, NUL-terminated; the caller frees it), *len.  what names the
 * file in messages ("problem file").  On failure fills diag's line, column
 * (1, 1) and message, not its file, and returns ISO_EIO, ISO_EPARSE (too
 * large) or ISO_ENOMEM. */
iso_status iso__read_file(const char *path, const char *what, char **text, size_t *len,
                          iso_diag *diag);
/* The size limit and the binary-data (NUL byte) check: ISO_OK or ISO_EPARSE
 * with diag's line, column and message (the NUL's position). */
iso_status iso__check_text(const char *text, size_t len, iso_diag *diag);
/* Control characters in the message are written as \xNN (one-line
 * diagnostics). */
void iso__diag_sanitize(iso_diag *diag);

/* ---- mount-model keys (mount_read.c) ------------------------------------- */
/* What a mapping (an isolator or defaults) says of the mount model; a NULL
 * node means the key is absent. */
typedef struct iso_mount_keys {
  const ynode *at; /* the mapping */
  const ynode *axes_node, *order_node, *ks_node, *df_node, *loss_node;
  double axes[3][3]; /* rows: local x, y, z in the model frame */
  int order;         /* iso_rotation_order */
  double ks[3], df, loss;
} iso_mount_keys;

/* The keys allowed besides an isolator's other keys. */
#define ISO_MOUNT_KEYS "axes", "rotation_order", "static_stiffness", "dynamic_factor", \
                       "loss_factor"
/* Reads the mount keys of map (what names it) and their conflicts. */
int iso__mount_keys_read(iso_pctx *c, const ynode *map, const char *what, iso_mount_keys *k);
/* Applies own over dflt to isolator i (own_rotation: the isolator gives
 * its own rotation angles, so the default axes do not apply). */
int iso__mount_keys_apply(iso_pctx *c, const iso_mount_keys *own, const iso_mount_keys *dflt,
                          int own_rotation, iso_model *m, size_t i);

/* ---- frames (frame_read.c) ----------------------------------------------- */
/* A `frame:` value: model | principal | tra | {axes: [...], origin: cg | [x, y, z]}
 * | a name of c->frames. */
int iso__frame_read(iso_pctx *c, const ynode *n, iso_frame *f);

/* The top-level `frames:` section: named frames of the {axes, origin} form. */
typedef struct iso_named_frame {
  char *name;      /* malloc'd */
  iso_frame frame; /* ISO_FRAME_AXES */
} iso_named_frame;

typedef struct iso_frame_set {
  size_t n;
  iso_named_frame *f; /* [n], in file order */
} iso_frame_set;

/* Reads frames: (a mapping NAME: {axes, origin}) into *set (freed with
 * iso__frames_free(), also after a failure).  Positioned errors: a
 * reserved name (model, principal, tra, axes, cg), a duplicate name, the
 * frame errors of iso__frame_read(). */
int iso__frames_read(iso_pctx *c, const ynode *n, iso_frame_set *set);
void iso__frames_free(iso_frame_set *set);
/* The frame called name: model, principal, tra or one of set's (set may be
 * NULL).  OUT: *f.  0, or -1 when there is none of that name. */
int iso__frame_by_name(const iso_frame_set *set, const char *name, iso_frame *f);
/* "a name of frames: a, b" (or that the file has none) for messages,
 * truncated to cap. */
void iso__frames_list(const iso_frame_set *set, char *out, size_t cap);

/* Where a name was given, for the uniqueness checks of isolators and
 * environments. */
typedef struct iso_name_ref {
  const char *name;
  const ynode *node;
  size_t index; /* order in the file */
} iso_name_ref;

/* Sorts refs by name (n log n) and returns the second use of the name whose
 * second use comes first in the file, with *first its first use; NULL when
 * every name is unique. */
const iso_name_ref *iso__find_duplicate(iso_name_ref *refs, size_t n,
                                        const iso_name_ref **first);

#endif
