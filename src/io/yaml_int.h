/*
 * yaml_int.h - a small read-only tree over libyaml's event stream.
 *
 * libyaml parses; this keeps, for every node, its kind, its text (for
 * scalars) and its 1-based line and column, which the problem loader needs
 * for FILE:LINE:COL diagnostics on mappings and sequences as well as on
 * scalars.  Building from events also lets the loader refuse hostile input
 * before it costs anything: aliases, depth, node count.
 */
#ifndef ISOLAYOUT_YAML_INT_H
#define ISOLAYOUT_YAML_INT_H

#include <stddef.h>

#include "isolayout/problem.h"

typedef enum ynode_kind { YN_SCALAR, YN_SEQ, YN_MAP } ynode_kind;

typedef struct ynode {
  ynode_kind kind;
  int line, col;       /* 1-based */
  int quoted;          /* scalar written with quotes or as a block scalar */
  char *text;          /* scalar text, NUL-terminated (may hold NULs) */
  size_t len;          /* scalar length */
  size_t n;            /* SEQ: items; MAP: pairs */
  struct ynode **item; /* SEQ: item[i]; MAP: key item[2i], value item[2i+1] */
  size_t cap;
  struct ynode *next;  /* the tree's list of containers (for freeing) */
} ynode;

typedef struct ytree ytree;

/* Parses text.  OUT: *out on ISO_OK (NULL otherwise).  Returns ISO_OK,
 * ISO_EPARSE (invalid; an empty stream too) or ISO_ENOMEM, and on failure
 * fills diag (its file field is left to the caller). */
iso_status iso__ytree_parse(const char *text, size_t len, ytree **out, iso_diag *diag);
const ynode *iso__ytree_root(const ytree *t);
void iso__ytree_free(ytree *t);

#endif
