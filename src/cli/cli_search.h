/*
 * cli_search.h - what `isolayout optimize` and `isolayout pareto` share
 * (cli_search.c): their options, the search settings made from the design
 * and the options, and the output directory they take before the search.
 * Each function prints its usage error or refusal on stderr and returns an
 * exit status (CLI_OK when the command may go on).
 */
#ifndef ISOLAYOUT_CLI_SEARCH_H
#define ISOLAYOUT_CLI_SEARCH_H

#include <stddef.h>

#include "cli.h"

/* The options a search command may take beyond the shared ones (FILE,
 * --out, --algorithm, --max-evaluations, --seed, --max-seconds, --force,
 * --restart). */
enum { CLI_SEARCH_JSON = 1u, CLI_SEARCH_POINTS = 2u };

typedef struct cli_search_args {
  const char *path, *out, *algorithm; /* FILE; NULL when not given */
  size_t max_evals, points;
  int has_max_evals, has_seed, has_max_seconds, has_points, json, force, restart;
  unsigned long seed;
  double max_seconds; /* s */
} cli_search_args;

/* Parses argv of command cmd ("optimize") into *a, with the options in
 * extra (CLI_SEARCH_*) besides the shared ones; FILE is required. */
int cli_search_parse(const char *cmd, unsigned extra, int argc, char **argv,
                     cli_search_args *a);

/* The design's settings with the options on top.  no_gradient, what has
 * no gradient with its verb ("the objectives have"), refuses a gradient
 * algorithm (NLopt "?D_..."); NULL when any algorithm may run. */
int cli_search_settings(const char *cmd, const cli_search_args *a, const iso_design *d,
                        const char *no_gradient, iso_optimizer_settings *s);

/* Takes the output directory (--out or cli_default_out() with suffix, into
 * dir[n]) with --force and --restart, before the search: a path that
 * cannot hold the results or a directory in use is refused now.  CLI_OK
 * with *od set, or the status cli_open_outdir() printed. */
int cli_search_outdir(const char *cmd, const cli_search_args *a, const char *suffix, char *dir,
                      size_t n, iso_outdir **od);

#endif
