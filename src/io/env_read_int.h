/*
 * env_read_int.h - the reader of a problem's `environments:` section.
 */
#ifndef ISOLAYOUT_ENV_READ_INT_H
#define ISOLAYOUT_ENV_READ_INT_H

#include "env_int.h"
#include "problem_int.h"

/* Reads `environments:` (a sequence).  base_dir: directory that relative
 * time_history `file:` paths are resolved against ("" = working dir).
 * 0, or -1 after a positioned diagnostic (CSV errors name the CSV file and
 * its line in the message, at the position of the `file:` value). */
int iso__env_read(iso_pctx *c, const ynode *n, const char *base_dir, const iso_model *m,
                  iso_env_set **out);
#endif
