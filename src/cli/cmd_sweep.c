/*
 * cmd_sweep.c - `isolayout sweep` and `isolayout tolerance`: run every case
 * of a sweep file (or of a problem's tolerance study) on threads into an
 * output directory, then write its summary:
 *   DIR/results.csv, results.jsonl   one row / object per case, case order
 *   DIR/summary.md, frequencies.svg, scatter_*.svg
 *   DIR/journal, sweep.id            what makes a run resumable
 * Ctrl-C (or SIGTERM) stops handing out cases; the finished ones are kept
 * and the same command continues the run.  So does a kill -9: the journal
 * keeps every line that reached the disk.
 *
 * Before a run: the number of cases and an estimate of what the run will
 * write (cli_sweep.h); above ISO_SWEEP_MAX_BYTES (or --max-bytes) a run is
 * refused unless --yes; a --baseline that is not a sweep's results is
 * refused, one of another sweep compared with a warning.
 *
 * Exit status: 0 every case ok, 1 some case unmet or failed (failed cases
 * never stop a sweep), 2 bad input or usage (also a DIR holding another
 * sweep without --restart, or one another run is using, a run over the
 * size limit, a bad --baseline), 3 an I/O or memory failure, 130
 * interrupted.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "cli_sweep.h"
#ifdef ISOLAYOUT_HAVE_MPI
#include "cmd_sweep_mpi.h"
#endif
#include "isolayout/sweep.h"
#include "isolayout/sweep_run.h"

typedef struct sweep_args {
  const char *cmd;
  const char *path, *out, *baseline;
  size_t jobs;
  int restart, force, check;
  int yes;            /* --yes: run even above the size limit */
  uint64_t max_bytes; /* --max-bytes: the size limit; 0 = ISO_SWEEP_MAX_BYTES */
  /* tolerance */
  double relative;
  int has_relative, uniform;
  size_t samples;
  unsigned long seed;
} sweep_args;

/* The options both commands take; 1 when s was one (i advanced past its
 * value), 0 when not, or an exit status through *rc. */
static int common_option(sweep_args *a, int argc, char **argv, int *i, int *rc)
{
  const char *s = argv[*i], *v = *i + 1 < argc ? argv[*i + 1] : NULL;
  *rc = CLI_OK;
  if (!strcmp(s, "--restart") || !strcmp(s, "--force") || !strcmp(s, "--yes")) {
    *(!strcmp(s, "--force") ? &a->force : !strcmp(s, "--yes") ? &a->yes : &a->restart) = 1;
    return 1;
  }
  if (strcmp(s, "--out") && strcmp(s, "--jobs") && strcmp(s, "--baseline") &&
      strcmp(s, "--max-bytes"))
    return 0;
  if (!v) {
    *rc = cli_usage_error(a->cmd, "%s needs a value", s);
    return 1;
  }
  (*i)++;
  if (!strcmp(s, "--out"))
    a->out = v;
  else if (!strcmp(s, "--baseline"))
    a->baseline = v;
  else if (!strcmp(s, "--max-bytes")) {
    if (cli_sweep_parse_bytes(v, &a->max_bytes))
      *rc = cli_usage_error(a->cmd, "--max-bytes needs a size in bytes, e.g. 50G or 500M");
  } else if (cli_parse_size(v, &a->jobs) || a->jobs == 0 || a->jobs > 1024)
    *rc = cli_usage_error(a->cmd, "--jobs needs an integer in [1, 1024]");
  return 1;
}

/* A word that is not an option: the FILE (once). */
static int take_file(sweep_args *a, const char *s)
{
  if (s[0] == '-' && s[1])
    return cli_usage_error(a->cmd, "unknown option '%s'", s);
  if (a->path)
    return cli_usage_error(a->cmd, "more than one FILE");
  a->path = s;
  return CLI_OK;
}

static int parse_sweep_args(int argc, char **argv, sweep_args *a)
{
  for (int i = 1; i < argc; i++) {
    int rc;
    if (common_option(a, argc, argv, &i, &rc)) {
      if (rc)
        return rc;
      continue;
    }
    const char *s = argv[i];
    if (!strcmp(s, "--check")) {
      a->check = 1;
      continue;
    }
    if ((rc = take_file(a, s)))
      return rc;
  }
  if (!a->path)
    return cli_usage_error(a->cmd, "missing FILE");
  return CLI_OK;
}

static int parse_tolerance_args(int argc, char **argv, sweep_args *a)
{
  a->samples = 1000;
  a->seed = 1;
  for (int i = 1; i < argc; i++) {
    int rc;
    if (common_option(a, argc, argv, &i, &rc)) {
      if (rc)
        return rc;
      continue;
    }
    const char *s = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
    if (!strcmp(s, "--uniform")) {
      a->uniform = 1;
      continue;
    }
    if (!strcmp(s, "--relative") || !strcmp(s, "--samples") || !strcmp(s, "--seed")) {
      size_t sz;
      if (!v)
        return cli_usage_error(a->cmd, "%s needs a value", s);
      i++;
      if (!strcmp(s, "--relative")) {
        if (cli_parse_double(v, &a->relative) || !(a->relative > 0 && a->relative < 1))
          return cli_usage_error(a->cmd, "--relative needs a number in (0, 1), e.g. 0.1");
        a->has_relative = 1;
      } else if (!strcmp(s, "--samples")) {
        if (cli_parse_size(v, &a->samples) || a->samples == 0 || a->samples > 100000000)
          return cli_usage_error(a->cmd, "--samples needs an integer in [1, 10^8]");
      } else {
        if (cli_parse_size(v, &sz) || sz > 4294967295u)
          return cli_usage_error(a->cmd, "--seed needs an integer in [0, 2^32)");
        a->seed = (unsigned long)sz;
      }
      continue;
    }
    if ((rc = take_file(a, s)))
      return rc;
  }
  if (!a->path)
    return cli_usage_error(a->cmd, "missing FILE");
  if (!a->has_relative)
    return cli_usage_error(a->cmd, "missing --relative R (the stiffness tolerance, e.g. 0.1)");
  return CLI_OK;
}

/* ---- progress ------------------------------------------------------------ */

static void show_progress(const iso_sweep_progress *p, void *user)
{
  (void)user;
  cli_sweep_progress(p, 1);
}

/* ---- running -------------------------------------------------------------- */

/* Runs the sweep with signals caught and the progress on a terminal.
 * Returns an exit status when the run did not complete, else CLI_OK and
 * *st filled. */
static int run(const sweep_args *a, const iso_sweep *s, const char *dir,
               iso_sweep_run_stats *st)
{
  iso_sweep_run_options o = {a->jobs, a->restart, &cli_stop_flag, NULL, NULL, 0.2, a->force};
  int tty = isatty(STDERR_FILENO);
  if (tty)
    o.progress = show_progress;
  cli_stop_saved saved;
  cli_catch_stop(&saved);
  iso_status rc = iso_sweep_run(s, dir, &o, st);
  cli_release_stop(&saved);
  if (tty && rc != ISO_EINVAL && rc != ISO_EBUSY && rc != ISO_EEXIST)
    fprintf(stderr, "\n");
  return cli_sweep_status(a->cmd, rc, st->done, st->total, st->message);
}

static void print_stats(const iso_sweep_run_stats *st)
{
  if (st->ran == 0) {
    printf("0 cases run: all %zu finished by an earlier run\n", st->total);
    return;
  }
  printf("%zu cases run in %.3f s: %.0f cases/s on %zu thread%s", st->ran, st->wall_seconds,
         st->cases_per_second, st->jobs, st->jobs == 1 ? "" : "s");
  if (st->resumed)
    printf(" (%zu finished by an earlier run)", st->resumed);
  printf("\n");
}

int cmd_sweep(int argc, char **argv)
{
  sweep_args a;
  memset(&a, 0, sizeof a);
  a.cmd = "sweep";
  int rc = parse_sweep_args(argc, argv, &a);
  if (rc)
    return rc;
  char dir[1024];
  if (a.out)
    snprintf(dir, sizeof dir, "%s", a.out);
  else
    cli_default_out(a.path, ".sweep", dir, sizeof dir);
#ifdef ISOLAYOUT_HAVE_MPI
  /* Under mpirun / srun with more than one rank the MPI runner is the
   * whole command. */
  if (!a.check) {
    int mrc = iso_cli_sweep_mpi(a.path, dir, a.restart, a.force, a.jobs, a.baseline, a.yes,
                                a.max_bytes);
    if (mrc >= 0)
      return mrc;
  }
#endif
  iso_sweep *s = NULL;
  iso_diag d;
  if (iso_sweep_load(a.path, &s, &d) != ISO_OK) {
    cli_print_diag(&d);
    return CLI_BAD_INPUT;
  }
  if ((!a.check && (rc = cli_sweep_check_baseline_of(a.cmd, s, a.baseline))) ||
      (rc = cli_sweep_check_size(a.cmd, a.path, s, a.yes, a.max_bytes, a.check,
                                 CLI_SWEEP_SMALLER)) ||
      a.check)
    goto done;
  iso_sweep_run_stats st;
  iso_sweep_summary sum;
  if ((rc = run(&a, s, dir, &st)) || (rc = cli_sweep_report(a.cmd, s, dir, a.baseline, &sum)))
    goto done;
  cli_sweep_print_outcomes(a.path, &sum, dir, a.baseline);
  print_stats(&st);
  rc = sum.unmet || sum.failed ? CLI_UNMET : CLI_OK;
done:
  iso_sweep_free(s);
  return rc;
}

/* ---- tolerance -------------------------------------------------------------- */

static void print_corners(const iso_sweep_corner *c)
{
  printf("corners (every isolator's stiffness scaled):\n");
  printf("  %-8s %-7s %9s %9s %9s %9s %9s %9s  %-6s %s\n", "corner", "outcome", "f1 Hz", "f2",
         "f3", "f4", "f5", "f6", "goals", "reason");
  static const char *const names[3] = {"ok", "unmet", "failed"};
  for (int k = 0; k < ISO_SWEEP_CORNERS; k++) {
    printf("  %-8s %-7s", c[k].name, names[c[k].outcome]);
    for (int j = 0; j < 6; j++)
      printf(" %9.4g", c[k].freq_hz[j]);
    char goals[32];
    snprintf(goals, sizeof goals, "%zu/%zu", c[k].goals_met, c[k].goals);
    printf("  %-6s %s\n", goals, c[k].reason);
  }
}

int cmd_tolerance(int argc, char **argv)
{
  sweep_args a;
  memset(&a, 0, sizeof a);
  a.cmd = "tolerance";
  int rc = parse_tolerance_args(argc, argv, &a);
  if (rc)
    return rc;
#ifdef ISOLAYOUT_HAVE_MPI
  /* Threads only: N ranks would each run the study into one directory. */
  if ((rc = iso_cli_mpi_refuse("tolerance")) >= 0)
    return rc;
#endif
  iso_sweep *s = NULL;
  iso_diag d;
  iso_status ls = iso_sweep_tolerance(a.path, a.relative, a.uniform, a.samples, a.seed, &s, &d);
  if (ls == ISO_EINVAL) /* an argument the checks above let through */
    return cli_usage_error(a.cmd, "%s", d.message);
  if (ls != ISO_OK) {
    cli_print_diag(&d);
    return ls == ISO_ENOMEM ? CLI_FAILED : CLI_BAD_INPUT;
  }
  char dir[1024];
  if (a.out)
    snprintf(dir, sizeof dir, "%s", a.out);
  else
    cli_default_out(a.path, ".tolerance", dir, sizeof dir);
  iso_sweep_run_stats st;
  iso_sweep_summary sum;
  iso_sweep_corner corners[ISO_SWEEP_CORNERS];
  if ((rc = cli_sweep_check_baseline_of(a.cmd, s, a.baseline)) ||
      (rc = cli_sweep_check_size(a.cmd, a.path, s, a.yes, a.max_bytes, 0,
                                 CLI_TOLERANCE_SMALLER)))
    goto done;
  if ((rc = run(&a, s, dir, &st)) || (rc = cli_sweep_report(a.cmd, s, dir, a.baseline, &sum)))
    goto done;
  if (iso_sweep_corners(s, a.relative, corners) != ISO_OK) {
    fprintf(stderr, "isolayout tolerance: error: out of memory\n");
    rc = CLI_FAILED;
    goto done;
  }
  printf("%s: stiffness tolerance +/- %g %% (%s), %zu samples, seed %lu\n", a.path,
         100 * a.relative, a.uniform ? "uniform" : "normal, sigma = tolerance / 3", a.samples,
         a.seed);
  printf("yield %.2f %%: %zu of %zu cases meet every goal (95 %% interval %.2f %% - %.2f %%); "
         "%zu unmet, %zu failed\n",
         100 * sum.yield, sum.ok, sum.cases, 100 * sum.yield_lo, 100 * sum.yield_hi, sum.unmet,
         sum.failed);
  if (sum.worst_case >= 0 && sum.worst_objective > 0)
    printf("worst case: %ld, objective %.6g (see %s/summary.md)\n", sum.worst_case,
           sum.worst_objective, dir);
  else if (sum.worst_case >= 0)
    printf("worst case: every case meets every goal (objective 0)\n");
  print_corners(corners);
  cli_sweep_print_baseline(a.baseline, &sum, dir);
  printf("wrote %s/results.csv, results.jsonl, summary.md, report.html and pictures\n", dir);
  print_stats(&st);
  rc = sum.unmet || sum.failed ? CLI_UNMET : CLI_OK;
done:
  iso_sweep_free(s);
  return rc;
}
