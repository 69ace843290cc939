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
#include "cli_search.h"
#include "isolayout/pareto.h"
#include "isolayout/report.h"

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

static void report_warning(void *user, const char *message)
{
  (void)user;
  fprintf(stderr, "isolayout pareto: warning: %s\n", message);
}

static void print_result(const cli_search_args *a, const iso_pareto_result *r, const char *dir)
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
  cli_search_args a;
  int rc = cli_search_parse("pareto", CLI_SEARCH_POINTS, argc, argv, &a);
  if (rc)
    return rc;
  if (!a.has_points)
    return cli_usage_error("pareto", "missing --points N (the points of the trade-off, >= 2)");
  iso_problem *p = NULL;
  int load_rc = cli_load(a.path, &p);
  if (load_rc != CLI_OK)
    return load_rc;
  const iso_design *d = iso_problem_design(p);
  iso_optimize_options o;
  memset(&o, 0, sizeof o);
  o.stop = &cli_stop_flag;
  o.progress_interval = 0.25;
  if ((rc = check_design(a.path, p, d)) != CLI_OK ||
      (rc = cli_search_settings("pareto", &a, d, "the objectives have", &o.settings)) != CLI_OK) {
    iso_problem_free(p);
    return rc;
  }
  char dir[ISO_OUTDIR_PATH_MAX + 8];
  iso_outdir *od = NULL;
  if ((rc = cli_search_outdir("pareto", &a, ".pareto", dir, sizeof dir, &od)) != CLI_OK) {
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
