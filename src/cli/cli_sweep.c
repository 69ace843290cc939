/*
 * cli_sweep.c - what `isolayout sweep` shares between its threaded run
 * (cmd_sweep.c) and its MPI run (cmd_sweep_mpi.c): the stop signals, the
 * progress line, the exit status of a run, the --baseline check and the
 * report printed after a complete run.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"

volatile sig_atomic_t cli_stop_flag;

static void on_stop(int sig)
{
  (void)sig;
  cli_stop_flag = 1;
}

void cli_catch_stop(cli_stop_saved *saved)
{
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_stop;
  sigemptyset(&sa.sa_mask);
  cli_stop_flag = 0;
  sigaction(SIGINT, &sa, &saved->old_int);
  sigaction(SIGTERM, &sa, &saved->old_term);
}

void cli_release_stop(const cli_stop_saved *saved)
{
  sigaction(SIGINT, &saved->old_int, NULL);
  sigaction(SIGTERM, &saved->old_term, NULL);
}

/* "m:ss" or "h:mm:ss"; "--:--" when unknown. */
static void clock_text(char *buf, size_t n, double s)
{
  if (!isfinite(s) || s < 0) {
    snprintf(buf, n, "--:--");
    return;
  }
  unsigned long t = (unsigned long)(s + 0.5);
  if (t >= 3600)
    snprintf(buf, n, "%lu:%02lu:%02lu", t / 3600, t / 60 % 60, t % 60);
  else
    snprintf(buf, n, "%lu:%02lu", t / 60, t % 60);
}

void cli_sweep_progress(const iso_sweep_progress *p, int tty)
{
  enum { W = 28 };
  double frac = p->total ? (double)p->done / (double)p->total : 1;
  int fill = (int)(frac * W);
  char bar[W + 1];
  for (int k = 0; k < W; k++)
    bar[k] = k < fill ? '#' : '.';
  bar[W] = '\0';
  double rate = p->elapsed_seconds > 0 ? (double)p->done_this_run / p->elapsed_seconds : 0;
  char eta[32];
  clock_text(eta, sizeof eta, rate > 0 ? (double)(p->total - p->done) / rate : NAN);
  fprintf(stderr, "%s  [%s] %zu/%zu %5.1f %%  %.0f cases/s  ETA %s  failed %zu  unmet %zu %s",
          tty ? "\r" : "", bar, p->done, p->total, 100 * frac, rate, eta, p->failures,
          p->unmet, tty ? "" : "\n");
  fflush(stderr);
}

int cli_sweep_status(const char *cmd, iso_status rs, size_t done, size_t total,
                     const char *message)
{
  const char *text = message && message[0] ? message : iso_strerror(rs);
  switch (rs) {
  case ISO_OK:
    return CLI_OK;
  case ISO_EINTERRUPTED:
    fprintf(stderr,
            "isolayout %s: interrupted: %zu of %zu cases done; run the same command again to "
            "continue\n",
            cmd, done, total);
    return CLI_INTERRUPTED;
  case ISO_EINVAL: /* a directory of another sweep, or a bad argument */
  case ISO_EBUSY:  /* a directory in use */
  case ISO_EEXIST: /* a directory holding files isolayout did not write */
    fprintf(stderr, "isolayout %s: error: %s\n", cmd, text);
    return CLI_BAD_INPUT;
  default:
    fprintf(stderr, "isolayout %s: error: %s\n", cmd, text);
    return CLI_FAILED;
  }
}

int cli_sweep_check_baseline(const char *cmd, const char *baseline)
{
  if (!baseline)
    return CLI_OK;
  char path[1200];
  snprintf(path, sizeof path, "%s/results.csv", baseline);
  if (access(path, R_OK) != 0)
    return cli_usage_error(cmd, "--baseline %s: no results.csv there (%s)", baseline,
                           strerror(errno));
  return CLI_OK;
}

int cli_sweep_report(const char *cmd, const iso_sweep *s, const char *dir, const char *baseline,
                     iso_sweep_summary *sum)
{
  char msg[1024];
  iso_status st = iso_sweep_report(s, dir, baseline, sum, msg, sizeof msg);
  if (st != ISO_OK) {
    fprintf(stderr, "isolayout %s: error: %s\n", cmd, msg);
    return st == ISO_EBUSY ? CLI_BAD_INPUT : CLI_FAILED;
  }
  return CLI_OK;
}

void cli_sweep_print_baseline(const char *baseline, const iso_sweep_summary *sum,
                              const char *dir)
{
  if (!sum->have_baseline)
    return;
  printf("baseline %s: %zu case%s changed outcome", baseline, sum->baseline_changed,
         sum->baseline_changed == 1 ? "" : "s");
  if (sum->baseline_missing)
    printf(", %zu in only one run", sum->baseline_missing);
  printf(" (listed in %s/baseline_changes.csv)\n", dir);
}

void cli_sweep_print_outcomes(const char *path, const iso_sweep_summary *sum, const char *dir,
                              const char *baseline)
{
  printf("%s: %zu cases: %zu ok, %zu unmet, %zu failed\n", path, sum->cases, sum->ok,
         sum->unmet, sum->failed);
  if (sum->tolerance)
    printf("yield %.2f %% (95 %% interval %.2f %% - %.2f %%)\n", 100 * sum->yield,
           100 * sum->yield_lo, 100 * sum->yield_hi);
  cli_sweep_print_baseline(baseline, sum, dir);
  printf("wrote %s/results.csv, results.jsonl, summary.md and pictures\n", dir);
}
