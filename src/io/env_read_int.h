/*
 * env_read_int.h - the reader of a problem's `environments:` section
 * (environment_read.c) and its time-history CSV loader (env_csv.c).
 */
#ifndef ISOLAYOUT_ENV_READ_INT_H
#define ISOLAYOUT_ENV_READ_INT_H

#include "env_int.h"
#include "problem_int.h"

/* Where an environment is in the file: its mapping (1-based line and
 * column; a block mapping starts at its first key). */
typedef struct iso_env_pos {
  int line, col;
} iso_env_pos;

/* Reads `environments:` (a sequence).  base_dir: directory that relative
 * time_history `file:` paths are resolved against ("" = working dir).
 * OUT: *out, and *pos (malloc'ed, [(*out)->n], NULL for none; the caller
 * frees it).  0, or -1 after a positioned diagnostic (CSV errors name the
 * CSV file and its line in the message, at the position of the `file:`
 * value); *out and *pos are NULL then. */
int iso__env_read(iso_pctx *c, const ynode *n, const char *base_dir, const iso_model *m,
                  iso_env_set **out, iso_env_pos **pos);

/* The most samples a time history takes (a CSV's or inline). */
#define ENV_MAX_SAMPLES ((size_t)10000000)

/* The checks of sample i (time t in s, acceleration a in G) of a time
 * history that starts at t0, after t_prev: a times G, the step and the span
 * from t0 must be doubles.  0, or 1 (a * G), 2 (the step), 3 (the span). */
int iso__env_sample_usable(double g_len, double t0, double t_prev, double t, double a,
                           size_t i);

/* Reads the time-history CSV at path (shown as the problem file wrote it)
 * into env's t_s, value and n (set only on success).  0, or
 * -1 after a diagnostic at `at` naming the CSV and its line. */
int iso__env_read_csv(iso_pctx *c, const ynode *at, const char *shown, const char *path,
                      double g_len, iso_environment *env);
#endif
