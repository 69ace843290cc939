/*
 * cmd_optimize.c - `isolayout optimize`: search the design section's
 * variables, then write the best layout and its report:
 *   DIR/best.yaml      complete problem file at the best point
 *   DIR/report.md      summary, variables, goals, modes, convergence, pictures
 *   DIR/history.csv    evaluation, objective, best so far
 *   DIR/summary.json   the --json summary
 *   DIR/layout.svg, convergence.svg, transmissibility_{x,y,z}.svg,
 *   DIR/env_<stem>.svg (one per environment; stem: a safe file name)
 * (written by iso_optimize_report_write(), isolayout/report.h).
 * DIR is taken (locked, checked to hold only isolayout's files) before the
 * search, through isolayout/outdir.h: every file is written under a fresh
 * temporary name and renamed when complete; files of the previous run that
 * this one does not write are removed.  Ctrl-C or SIGTERM stops the
 * search; the best layout found so far is still written.
 */
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"
#include "cli_search.h"
#include "isolayout/report.h"

static void show_progress(const iso_progress *p, void *user)
{
  (void)user;
  fprintf(stderr, "\r  %8zu evaluations  best %-12.6g  goals met %zu/%zu  %7.1f s ",
          p->evaluations, p->best_objective, p->goals_met, p->goals, p->elapsed_seconds);
  fflush(stderr);
}

/* ---- files --------------------------------------------------------------- */

static void report_warning(void *user, const char *message)
{
  (void)user;
  fprintf(stderr, "isolayout optimize: warning: %s\n", message);
}

/* The run's files (isolayout/report.h); errors are printed here. */
static int write_outputs(const cli_search_args *a, iso_outdir *od, const iso_problem *p,
                         const iso_design *d, const iso_optimize_result *r,
                         const iso_robust_result *ver)
{
  iso_optimize_report in = {a->path, p, d, r, ver, report_warning, NULL};
  iso_status st = iso_optimize_report_write(od, &in);
  if (st == ISO_OK)
    return 0;
  fprintf(stderr, "isolayout optimize: error: %s\n",
          st == ISO_ERANGE ? "a time history is too long to be written in a form "
                             "isolayout reads back (over 64 MiB as CSV)"
          : st == ISO_EIO  ? iso_outdir_message(od)
                           : iso_strerror(st));
  return -1;
}

/* What optimize needs of the problem: a design with one objective.
 * CLI_OK, or CLI_BAD_INPUT with the positioned message printed. */
static int check_design(const cli_search_args *a, const iso_problem *p, const iso_design *d)
{
  if (!d) {
    fprintf(stderr, "%s:1:1: error: optimize needs a 'design' section (variables and goals)\n",
            a->path);
    return CLI_BAD_INPUT;
  }
  if (iso_design_objective_count(d) == 2) {
    int line, col; /* the first objective's position */
    iso_problem_objective_position(p, 0, &line, &col);
    fprintf(stderr, "%s:%d:%d: error: design.objective lists two objectives and optimize "
                    "searches one: use isolayout pareto %s --points N for their trade-off, "
                    "or keep one objective (a mapping)\n",
            a->path, line, col, a->path);
    return CLI_BAD_INPUT;
  }
  return CLI_OK;
}

/* The design's settings with the command line's on top.  CLI_OK, or the
 * usage error printed. */
static int search_settings(const cli_search_args *a, const iso_design *d,
                           iso_optimize_options *o)
{
  *o = (iso_optimize_options){*iso_design_settings(d), &cli_stop_flag, NULL, NULL, 0.25, 0};
  int objective = iso_design_objective(d)->kind != ISO_OBJ_NONE;
  return cli_search_settings("optimize", a, d, objective ? "the design's objective has" : NULL,
                             &o->settings);
}

/* The answer's yield on an independent sample (docs/optimizer.md), with
 * parts at the chosen ones. */
static iso_status verify_yield(const iso_problem *p, const iso_design *d,
                               const iso_optimize_result *r, iso_robust_result *ver)
{
  iso_model *chosen = r->choice ? iso_model_clone(iso_problem_model(p)) : NULL;
  iso_status st = r->choice && (!chosen || iso_design_apply_parts(d, r->choice, chosen))
                      ? ISO_ENOMEM
                      : iso_robust_verify(chosen ? chosen : iso_problem_model(p), d,
                                          iso_design_robust(d), r->x, ver);
  iso_model_free(chosen);
  return st;
}

/* The result on stdout: summary.json's object with --json, else a few
 * lines. */
static void print_result(const cli_search_args *a, const char *dir, const iso_design *d,
                         const iso_optimize_result *r, const iso_robust_result *ver)
{
  if (a->json) {
    char best_path[ISO_OUTDIR_PATH_MAX + 24];
    snprintf(best_path, sizeof best_path, "%s/best.yaml", dir);
    iso_optimize_summary_json(stdout, d, r, best_path, ver);
    return;
  }
  printf("%s: %s\n", a->path, r->message);
  printf("objective %.6g; goals met %zu of %zu%s\n", r->objective, r->best.n_satisfied,
         r->best.n_goals, r->interrupted ? " (interrupted: best so far written)" : "");
  printf("frequencies (Hz):");
  for (int j = 0; j < 6; j++)
    printf(" %.3f", r->best.modes.freq_hz[j]);
  printf("\nvariables:");
  for (size_t i = 0; i < r->n; i++)
    printf(" %s=%.6g", iso_design_variable(d, i)->name, r->x[i]);
  for (size_t k = 0; k < r->n_discrete; k++) {
    const iso_discrete *v = iso_design_discrete(d, k);
    printf(" %s=%s", v->name, iso_design_part(d, v->parts[r->choice[k]])->name);
  }
  if (ver)
    printf("\nyield %.2f %% of %zu independent draws (95 %% interval %.2f %% - %.2f %%); "
           "%.2f %% of the search's %zu samples",
           100 * ver->yield, ver->samples, 100 * ver->lo, 100 * ver->hi, 100 * r->robust.yield,
           r->robust.samples);
  printf("\nwrote %s/best.yaml, report.md, report.html, history.csv, summary.json and "
         "pictures\n",
         dir);
}

int cmd_optimize(int argc, char **argv)
{
  cli_search_args a;
  int rc = cli_search_parse("optimize", CLI_SEARCH_JSON, argc, argv, &a);
  if (rc)
    return rc;
  iso_problem *p = NULL;
  if ((rc = cli_load(a.path, &p)) != CLI_OK)
    return rc;
  const iso_design *d = iso_problem_design(p);
  iso_optimize_options o;
  if ((rc = check_design(&a, p, d)) != CLI_OK || (rc = search_settings(&a, d, &o)) != CLI_OK) {
    iso_problem_free(p);
    return rc;
  }
  /* The output directory is taken before the search: a path that cannot
   * hold the results, or a directory in use or holding other files, is
   * refused now, not after an hour of search. */
  char dir[ISO_OUTDIR_PATH_MAX + 8];
  iso_outdir *od = NULL;
  if ((rc = cli_search_outdir("optimize", &a, ".out", dir, sizeof dir, &od)) != CLI_OK) {
    iso_problem_free(p);
    return rc;
  }
  int tty = isatty(STDERR_FILENO);
  if (tty)
    o.progress = show_progress;
  /* SIGINT and SIGTERM stop the search; the best layout so far is still
   * written (and the signals stay caught while it is, so no temporary
   * file is left half-written). */
  cli_stop_saved saved;
  cli_catch_stop(&saved);
  iso_optimize_result r;
  iso_status st = iso_optimize(iso_problem_model(p), d, &o, &r);
  if (tty)
    fprintf(stderr, "\n");
  if (st) {
    cli_release_stop(&saved);
    fprintf(stderr, "isolayout optimize: error: %s\n", iso_strerror(st));
    iso_outdir_close(od, 0, NULL, 0);
    iso_problem_free(p);
    return st == ISO_EINVAL ? CLI_BAD_INPUT : CLI_FAILED;
  }
  iso_robust_result ver, *verp = NULL;
  if (iso_design_robust(d)->enabled) {
    if ((st = verify_yield(p, d, &r, &ver)) != ISO_OK) {
      cli_release_stop(&saved);
      fprintf(stderr, "isolayout optimize: error: the yield check: %s\n", iso_strerror(st));
      iso_outdir_close(od, 0, NULL, 0);
      iso_optimize_result_free(&r);
      iso_problem_free(p);
      return CLI_FAILED;
    }
    verp = &ver;
  }
  int wrote = write_outputs(&a, od, p, d, &r, verp) == 0;
  int closed = cli_close_outdir("optimize", od, wrote);
  cli_release_stop(&saved);
  if (!wrote || closed != CLI_OK) {
    rc = CLI_FAILED;
  } else {
    print_result(&a, dir, d, &r, verp);
    rc = r.outcome == ISO_OPT_SATISFIED     ? CLI_OK
         : r.outcome == ISO_OPT_UNSATISFIED ? CLI_UNMET
                                            : CLI_FAILED;
  }
  iso_optimize_result_free(&r);
  iso_problem_free(p);
  return rc;
}
