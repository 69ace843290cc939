/*
 * cli_search.c - the options, settings and output directory that
 * `isolayout optimize` and `isolayout pareto` share (cli_search.h).
 */
#include <stdio.h>
#include <string.h>

#include "cli_search.h"
#include "isolayout/pareto.h"

/* The value v of option s. */
static int parse_value(const char *cmd, cli_search_args *a, const char *s, const char *v)
{
  size_t sz;
  double dv;
  if (!strcmp(s, "--out")) {
    a->out = v;
  } else if (!strcmp(s, "--algorithm")) {
    a->algorithm = v;
  } else if (!strcmp(s, "--points")) {
    if (cli_parse_size(v, &sz) || sz < 2 || sz > ISO_PARETO_MAX_POINTS)
      return cli_usage_error(cmd, "--points needs an integer in [2, %d]", ISO_PARETO_MAX_POINTS);
    a->points = sz;
    a->has_points = 1;
  } else if (!strcmp(s, "--max-evaluations")) {
    if (cli_parse_size(v, &sz) || sz == 0)
      return cli_usage_error(cmd, "--max-evaluations needs a positive integer");
    a->max_evals = sz;
    a->has_max_evals = 1;
  } else if (!strcmp(s, "--seed")) {
    if (cli_parse_size(v, &sz) || sz > 4294967295u)
      return cli_usage_error(cmd, "--seed needs an integer in [0, 2^32)");
    a->seed = (unsigned long)sz;
    a->has_seed = 1;
  } else {
    if (cli_parse_double(v, &dv) || dv < 0)
      return cli_usage_error(cmd, "--max-seconds needs a number >= 0");
    a->max_seconds = dv;
    a->has_max_seconds = 1;
  }
  return CLI_OK;
}

/* 1 when s is an option that takes a value for this command. */
static int takes_value(unsigned extra, const char *s)
{
  static const char *const valued[] = {"--out", "--algorithm", "--seed", "--max-seconds",
                                       "--max-evaluations", NULL};
  if (!strcmp(s, "--points"))
    return (extra & CLI_SEARCH_POINTS) != 0;
  for (size_t k = 0; valued[k]; k++)
    if (!strcmp(valued[k], s))
      return 1;
  return 0;
}

int cli_search_parse(const char *cmd, unsigned extra, int argc, char **argv,
                     cli_search_args *a)
{
  memset(a, 0, sizeof *a);
  for (int i = 1; i < argc; i++) {
    const char *s = argv[i];
    if ((extra & CLI_SEARCH_JSON) && !strcmp(s, "--json")) {
      a->json = 1;
      continue;
    }
    if (!strcmp(s, "--force") || !strcmp(s, "--restart")) {
      *(!strcmp(s, "--force") ? &a->force : &a->restart) = 1;
      continue;
    }
    if (takes_value(extra, s)) {
      if (i + 1 >= argc)
        return cli_usage_error(cmd, "%s needs a value", s);
      int rc = parse_value(cmd, a, s, argv[++i]);
      if (rc)
        return rc;
      continue;
    }
    if (s[0] == '-' && s[1])
      return cli_usage_error(cmd, "unknown option '%s'", s);
    if (a->path)
      return cli_usage_error(cmd, "more than one FILE");
    a->path = s;
  }
  if (!a->path)
    return cli_usage_error(cmd, "missing FILE");
  return CLI_OK;
}

int cli_search_settings(const char *cmd, const cli_search_args *a, const iso_design *d,
                        const char *no_gradient, iso_optimizer_settings *s)
{
  *s = *iso_design_settings(d);
  if (a->algorithm) {
    if (strlen(a->algorithm) >= sizeof s->algorithm ||
        (strcmp(a->algorithm, "auto") && iso_optimize_algorithm_known(a->algorithm) == 0))
      return cli_usage_error(cmd, "unknown algorithm '%s'", a->algorithm);
    strcpy(s->algorithm, a->algorithm);
  }
  if (no_gradient && s->algorithm[1] == 'D')
    return cli_usage_error(cmd, "%s no gradient for %s: use auto or a derivative-free "
                                "algorithm (LN_COBYLA, GN_ISRES, ...)",
                           no_gradient, s->algorithm);
  if (a->has_max_evals)
    s->max_evaluations = a->max_evals;
  if (a->has_seed)
    s->seed = a->seed;
  if (a->has_max_seconds)
    s->max_seconds = a->max_seconds;
  return CLI_OK;
}

int cli_search_outdir(const char *cmd, const cli_search_args *a, const char *suffix, char *dir,
                      size_t n, iso_outdir **od)
{
  if (a->out)
    snprintf(dir, n, "%s", a->out);
  else
    cli_default_out(a->path, suffix, dir, n);
  unsigned flags = ISO_OUTDIR_REPLACE | (a->force ? ISO_OUTDIR_FORCE : 0) |
                   (a->restart ? ISO_OUTDIR_RESTART : 0);
  return cli_open_outdir(cmd, dir, flags, od);
}
