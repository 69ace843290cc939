/*
 * cli.h - shared pieces of the command-line program: the only code in
 * isolayout that prints, parses argv or decides exit statuses.
 *
 * Exit statuses: 0 success, 1 a result that is not what was asked for
 * (unmet goals), 2 bad input or usage, 3 a numerical failure.
 */
#ifndef ISOLAYOUT_CLI_H
#define ISOLAYOUT_CLI_H

#include <stdio.h>

#include "isolayout.h"

enum { CLI_OK = 0, CLI_UNMET = 1, CLI_BAD_INPUT = 2, CLI_FAILED = 3 };

/* Loads FILE or prints FILE:LINE:COL: error: ... and returns NULL. */
iso_problem *cli_load(const char *path);
void cli_print_diag(const iso_diag *d);
/* "isolayout CMD: error: ..." on stderr; returns CLI_BAD_INPUT. */
int cli_usage_error(const char *cmd, const char *fmt, ...) ISO_PRINTF(2, 3);
/* Strict conversions of option values; 0 on success. */
int cli_parse_double(const char *s, double *out);
int cli_parse_size(const char *s, size_t *out);
/* "X,Y,Z" -> v[3]. */
int cli_parse_point(const char *s, double v[3]);
/* A JSON string literal. */
void cli_json_string(FILE *f, const char *s);
/* %.17g, or null for a non-finite value. */
void cli_json_number(FILE *f, double v);
void cli_json_array(FILE *f, const double *v, size_t n);
/* Warns on stderr about rigid-body (0 Hz) modes. */
void cli_warn_rigid(const char *path, const iso_modes *r);

int cmd_modes(int argc, char **argv);
int cmd_check(int argc, char **argv);
int cmd_frf(int argc, char **argv);
int cmd_bench(int argc, char **argv);
int cmd_optimize(int argc, char **argv);
int cmd_response(int argc, char **argv);
int cmd_sweep(int argc, char **argv);
int cmd_tolerance(int argc, char **argv);

#endif
