/*
 * cmd_pareto.c - `isolayout pareto FILE --points N [--out DIR]`: the
 * trade-off between the two objectives design.objective lists, by the
 * epsilon-constraint method (isolayout/pareto.h), written to DIR
 * (default FILE's stem + ".pareto"): pareto.csv, pareto.svg, report.md,
 * report.html and best_KK.yaml per point (iso_pareto_report_write()).
 * argv, printing and exit codes only.  Exit 0 when some point meets every
 * goal, 1 when none does, 2 for bad input, 3 for a numerical failure.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "isolayout/pareto.h"
#include "isolayout/report.h"

typedef struct pareto_args {
  const char *path, *out, *algorithm;
  size_t points, max_evals;
  int has_points, has_max_evals, has_seed, has_max_seconds, force, restart;
  unsigned long seed;
  double max_seconds;
} pareto_args;

static int parse_value(pareto_args *a, const char *s, const char *v)
{
  size_t sz;
  double dv;
  if (!strcmp(s, "--out")) {
    a->out = v;
  } else if (!strcmp(s, "--algorithm")) {
    a->algorithm = v;
  } else if (!strcmp(s, "--points")) {
    if (cli_parse_size(v, &sz) || sz < 2 || sz > ISO_PARETO_MAX_POINTS)
      return cli_usage_error("pareto", "--points needs an integer in [2, %d]",
                             ISO_PARETO_MAX_POINTS);
    a->points = sz;
    a->has_points = 1;
  } else if (!strcmp(s, "--max-evaluations")) {
    if (cli_parse_size(v, &sz) || sz == 0)
      return cli_usage_error("pareto", "--max-evaluations needs a positive integer");
    a->max_evals = sz;
    a->has_max_evals = 1;
  } else if (!strcmp(s, "--seed")) {
    if (cli_parse_size(v, &sz) || sz > 4294967295u)
      return cli_usage_error("pareto", "--seed needs an integer in [0, 2^32)");
    a->seed = (unsigned long)sz;
    a->has_seed = 1;
  } else {
    if (cli_parse_double(v, &dv) || dv < 0)
      return cli_usage_error("pareto", "--max-seconds needs a number >= 0");
    a->max_seconds = dv;
    a->has_max_seconds = 1;
  }
  return CLI_OK;
}

static int parse_args(int argc, char **argv, pareto_args *a)
{
  static const char *const valued[] = {"--out",  "--algorithm",   "--points",
                                       "--seed", "--max-seconds", "--max-evaluations", NULL};
  memset(a, 0, sizeof *a);
  for (int i = 1; i < argc; i++) {
    const char *s = argv[i];
    if (!strcmp(s, "--force") || !strcmp(s, "--restart")) {
      *(!strcmp(s, "--force") ? &a->force : &a->restart) = 1;
      continue;
    }
    size_t k = 0;
    while (valued[k] && strcmp(valued[k], s))
      k++;
    if (valued[k]) {
      if (i + 1 >= argc)
        return cli_usage_error("pareto", "%s needs a value", s);
      int rc = parse_value(a, s, argv[++i]);
      if (rc)
        return rc;
      continue;
    }
    if (s[0] == '-' && s[1])
      return cli_usage_error("pareto", "unknown option '%s'", s);
    if (a->path)
      return cli_usage_error("pareto", "more than one FILE");
    a->path = s;
  }
  if (!a->path)
    return cli_usage_error("pareto", "missing FILE");
  if (!a->has_points)
    return cli_usage_error("pareto", "missing --points N (the points of the trade-off, >= 2)");
  return CLI_OK;
}

/* The design's objectives as pareto needs them, or a positioned error. */
static int check_design(const char *path, const iso_problem *p, const iso_design *d)
{
  int line[2], col[2]; /* where the objectives are */
  for (size_t k = 0; k < 2; k++)
    iso_problem_objective_position(p, k, &line[k], &col[k]);
  size_t n = d ? iso_design_objective_count(d) : 0;
  if (!d || n == 0) {
    fprintf(stderr, "%s:1:1: error: pareto needs a design section whose objective lists two "
                    "objectives, e.g. objective: [{maximize: decoupling}, {minimize: grms, "
                    "environment: random}]\n",
            path);
    return CLI_BAD_INPUT;
  }
  const iso_objective_spec *o0 = iso_design_objective_at(d, 0);
  if (n == 1) {
    fprintf(stderr, "%s:%d:%d: error: pareto needs two objectives and design.objective gives "
                    "one: list two, objective: [{...}, {...}] (or use isolayout optimize)\n",
            path, line[0], col[0]);
    return CLI_BAD_INPUT;
  }
  for (size_t k = 0; k < 2; k++) {
    const iso_objective_spec *o = iso_design_objective_at(d, k);
    if (o->kind == ISO_OBJ_YIELD) {
      fprintf(stderr, "%s:%d:%d: error: pareto does not take the yield objective (keep "
                      "min_yield in design.robust instead)\n",
              path, line[k], col[k]);
      return CLI_BAD_INPUT;
    }
  }
  const iso_objective_spec *o1 = iso_design_objective_at(d, 1);
  if (!iso_pareto_can_limit(o0) && !iso_pareto_can_limit(o1)) {
    fprintf(stderr, "%s:%d:%d: error: pareto holds one objective under a limit, and margin "
                    "cannot be one: make one of the two another quantity\n",
            path, line[1], col[1]);
    return CLI_BAD_INPUT;
  }
  return CLI_OK;
}

static void default_out(const char *path, char *buf, size_t n)
{
  const char *base = strrchr(path, '/');
  base = base ? base + 1 : path;
  const char *dot = strrchr(base, '.');
  size_t len = dot && dot != base ? (size_t)(dot - base) : strlen(base);
  snprintf(buf, n, "%.*s.pareto", (int)len, base);
}

/* The settings every search runs with: the file's, then the options. */
static int settings(const pareto_args *a, const iso_design *d, iso_optimizer_settings *s)
{
  *s = *iso_design_settings(d);
  if (a->algorithm) {
    if (strlen(a->algorithm) >= sizeof s->algorithm ||
        (strcmp(a->algorithm, "auto") && iso_optimize_algorithm_known(a->algorithm) == 0))
      return cli_usage_error("pareto", "unknown algorithm '%s'", a->algorithm);
    strcpy(s->algorithm, a->algorithm);
  }
  if (s->algorithm[1] == 'D')
    return cli_usage_error("pareto", "the objectives have no gradient for %s: use auto or a "
                                     "derivative-free algorithm (LN_COBYLA, GN_ISRES, ...)",
                           s->algorithm);
  if (a->has_max_evals)
    s->max_evaluations = a->max_evals;
  if (a->has_seed)
    s->seed = a->seed;
  if (a->has_max_seconds)
    s->max_seconds = a->max_seconds;
  return CLI_OK;
}

static void report_warning(void *user, const char *message)
{
  (void)user;
  fprintf(stderr, "isolayout pareto: warning: %s\n", message);
}

static void print_result(const pareto_args *a, const iso_pareto_result *r, const char *dir)
{
  printf("%s: %zu points, %zu on the front, %zu dominated, %zu not meeting every goal"
         "%s\n",
         a->path, r->n_points, r->n_front, r->n_dominated, r->n_unsatisfied,
         r->interrupted ? " (interrupted)" : "");
  for (size_t i = 0; i < r->n_points; i++) {
    const iso_pareto_point *p = &r->point[i];
    const char *what = !p->satisfied ? "goals not met (removed)"
                       : p->dominated ? "dominated (removed)"
                                      : "front";
    printf("  point %2zu: objective 1 %.6g, objective 2 %.6g  %s\n", i + 1, p->value[0],
           p->value[1], what);
  }
  printf("wrote %s/pareto.csv, pareto.svg, report.md, report.html and best_01.yaml .. "
         "best_%02zu.yaml\n",
         dir, r->n_points);
}

int cmd_pareto(int argc, char **argv)
{
  pareto_args a;
  int rc = parse_args(argc, argv, &a);
  if (rc)
    return rc;
  iso_problem *p = NULL;
  int load_rc = cli_load(a.path, &p);
  if (load_rc != CLI_OK)
    return load_rc;
  const iso_design *d = iso_problem_design(p);
  iso_optimize_options o;
  memset(&o, 0, sizeof o);
  o.stop = &cli_stop_flag;
  o.progress_interval = 0.25;
  if ((rc = check_design(a.path, p, d)) != CLI_OK || (rc = settings(&a, d, &o.settings)) != CLI_OK) {
    iso_problem_free(p);
    return rc;
  }
  char dir[ISO_OUTDIR_PATH_MAX + 8];
  if (a.out)
    snprintf(dir, sizeof dir, "%s", a.out);
  else
    default_out(a.path, dir, sizeof dir);
  iso_outdir *od = NULL;
  unsigned flags = ISO_OUTDIR_REPLACE | (a.force ? ISO_OUTDIR_FORCE : 0) |
                   (a.restart ? ISO_OUTDIR_RESTART : 0);
  if ((rc = cli_open_outdir("pareto", dir, flags, &od)) != CLI_OK) {
    iso_problem_free(p);
    return rc;
  }
  cli_stop_saved saved;
  cli_catch_stop(&saved);
  iso_pareto_result r;
  iso_status st = iso_pareto(iso_problem_model(p), d, a.points, &o, &r);
  if (st != ISO_OK) {
    cli_release_stop(&saved);
    fprintf(stderr, "isolayout pareto: error: %s\n", iso_strerror(st));
    iso_outdir_close(od, 0, NULL, 0);
    iso_problem_free(p);
    return st == ISO_EINVAL || st == ISO_ERANGE ? CLI_BAD_INPUT : CLI_FAILED;
  }
  iso_pareto_report in = {a.path, p, d, &r, &o.settings, report_warning, NULL};
  st = iso_pareto_report_write(od, &in);
  if (st != ISO_OK)
    fprintf(stderr, "isolayout pareto: error: %s\n",
            st == ISO_EIO ? iso_outdir_message(od) : iso_strerror(st));
  int closed = cli_close_outdir("pareto", od, st == ISO_OK);
  cli_release_stop(&saved);
  if (st != ISO_OK || closed != CLI_OK)
    rc = CLI_FAILED;
  else {
    print_result(&a, &r, dir);
    rc = r.n_front ? CLI_OK : CLI_UNMET;
  }
  iso_pareto_result_free(&r);
  iso_problem_free(p);
  return rc;
}
