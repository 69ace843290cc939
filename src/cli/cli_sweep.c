/*
 * cli_sweep.c - what `isolayout sweep` shares between its threaded run
 * (cmd_sweep.c) and its MPI run (cmd_sweep_mpi.c), and with `isolayout
 * tolerance`: the stop signals, the progress line, the exit status of a
 * run, the checks before a run (its size, the --baseline directory;
 * cli_sweep.h) and the report printed after a complete run.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "cli_sweep.h"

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

/* ---- before a run: its size ------------------------------------------------ */

int cli_sweep_parse_bytes(const char *s, uint64_t *out)
{
  static const char units[] = "kMGTP";
  char *end;
  errno = 0;
  double v = strtod(s, &end);
  if (end == s || errno || !isfinite(v) || !(v > 0))
    return -1;
  if (*end) {
    const char *u = strchr(units, *end == 'K' ? 'k' : *end);
    if (!u)
      return -1;
    v *= pow(1000.0, (double)(u - units + 1));
    end++;
  }
  if (*end == 'B')
    end++;
  if (*end || !(v >= 1) || v >= 1.8e19)
    return -1;
  *out = (uint64_t)v;
  return 0;
}

/* "812 B", "590 kB", "4.37 MB", "146 GB" (decimal units, 3 digits). */
static void bytes_text(char *buf, size_t n, uint64_t b)
{
  static const char *const units[] = {"kB", "MB", "GB", "TB", "PB", "EB"};
  if (b < 1000) {
    snprintf(buf, n, "%u B", (unsigned)b);
    return;
  }
  double v = (double)b / 1000;
  int u = 0;
  while (v >= 999.5 && u < 5) {
    v /= 1000;
    u++;
  }
  snprintf(buf, n, "%.3g %s", v, units[u]);
}

int cli_sweep_check_size(const char *cmd, const char *label, const iso_sweep *s, int yes,
                         uint64_t max_bytes, int check, const char *smaller)
{
  iso_sweep_size z;
  if (iso_sweep_estimate(s, &z) != ISO_OK) {
    fprintf(stderr, "isolayout %s: error: out of memory\n", cmd);
    return CLI_FAILED;
  }
  uint64_t limit = max_bytes ? max_bytes : ISO_SWEEP_MAX_BYTES;
  char all[32], jn[32], csv[32], jl[32], lim[32];
  bytes_text(all, sizeof all, z.total);
  bytes_text(jn, sizeof jn, z.journal);
  bytes_text(csv, sizeof csv, z.csv);
  bytes_text(jl, sizeof jl, z.jsonl);
  bytes_text(lim, sizeof lim, limit);
  if (z.total > limit && !yes) {
    fprintf(stderr,
            "isolayout %s: error: %s: %zu cases would write about %s (%s journal, %s "
            "results.csv, %s results.jsonl), over the %s limit; run it with --yes to write "
            "it all the same (or set the limit with --max-bytes SIZE), or make it smaller (%s)\n",
            cmd, label, z.cases, all, jn, csv, jl, lim, smaller);
    return CLI_BAD_INPUT;
  }
  if (check)
    printf("%s: ok (%zu case%s; journal and results about %s)\n", label, z.cases,
           z.cases == 1 ? "" : "s", all);
  else
    fprintf(stderr,
            "isolayout %s: %s: %zu case%s; journal and results about %s (%s journal, %s "
            "results.csv, %s results.jsonl)\n",
            cmd, label, z.cases, z.cases == 1 ? "" : "s", all, jn, csv, jl);
  return CLI_OK;
}

/* ---- before a run: the baseline ------------------------------------------------ */

int cli_sweep_check_baseline_of(const char *cmd, const iso_sweep *s, const char *baseline)
{
  if (!baseline)
    return CLI_OK;
  iso_sweep_baseline b;
  char msg[1200];
  iso_status st = iso_sweep_baseline_check(s, baseline, &b, msg, sizeof msg);
  if (st == ISO_ENOMEM) {
    fprintf(stderr, "isolayout %s: error: %s\n", cmd, msg);
    return CLI_FAILED;
  }
  if (st != ISO_OK) {
    fprintf(stderr, "isolayout %s: error: --baseline %s: %s\n", cmd, baseline, msg);
    return CLI_BAD_INPUT;
  }
  if (!b.same)
    fprintf(stderr, "isolayout %s: warning: --baseline %s\n", cmd, b.warning);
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
  printf("wrote %s/results.csv, results.jsonl, summary.md, report.html and pictures\n", dir);
}
