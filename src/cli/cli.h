/*
 * cli.h - shared pieces of the command-line program: the only code in
 * isolayout that prints, parses argv or decides exit statuses.
 *
 * Exit statuses: 0 success, 1 a result that is not what was asked for
 * (unmet goals), 2 bad input or usage, 3 a numerical failure, 130 a sweep
 * stopped by SIGINT or SIGTERM (run it again to continue).
 */
#ifndef ISOLAYOUT_CLI_H
#define ISOLAYOUT_CLI_H

#include <signal.h>
#include <stdio.h>

#include "isolayout.h"

enum { CLI_OK = 0, CLI_UNMET = 1, CLI_BAD_INPUT = 2, CLI_FAILED = 3, CLI_INTERRUPTED = 130 };

/* Loads FILE into *out: CLI_OK, or after FILE:LINE:COL: error: ... on
 * stderr CLI_BAD_INPUT (CLI_FAILED when memory ran out). */
int cli_load(const char *path, iso_problem **out);
void cli_print_diag(const iso_diag *d);
/* "isolayout CMD: error: ..." on stderr; returns CLI_BAD_INPUT. */
int cli_usage_error(const char *cmd, const char *fmt, ...) ISO_PRINTF(2, 3);
/* Strict conversions of option values; 0 on success. */
int cli_parse_double(const char *s, double *out);
int cli_parse_size(const char *s, size_t *out);
/* "X,Y,Z" -> v[3]. */
int cli_parse_point(const char *s, double v[3]);
/* JSON values: the report's writers, iso_report_json_string(), _number()
 * (%.17g, or null for a non-finite value) and _array() (isolayout/report.h). */
void cli_json_string(FILE *f, const char *s);
void cli_json_number(FILE *f, double v);
void cli_json_array(FILE *f, const double *v, size_t n);
/* A command's default output directory: the problem file's stem + suffix
 * (".out") in the working directory, into buf[n]. */
void cli_default_out(const char *path, const char *suffix, char *buf, size_t n);
/* Opens the output directory of CMD (isolayout/outdir.h) or prints why it
 * cannot (exit status CLI_BAD_INPUT for a path that is not a usable
 * directory, one in use or holding other files; CLI_FAILED for an I/O
 * failure) and returns that status; CLI_OK with *od set. */
int cli_open_outdir(const char *cmd, const char *dir, unsigned flags, iso_outdir **od);
/* Closes it; with its message on stderr and CLI_FAILED when the final
 * writes failed, else CLI_OK. */
int cli_close_outdir(const char *cmd, iso_outdir *od, int ok);
/* Warns on stderr about rigid-body (0 Hz) modes. */
/* The plausibility warnings (iso_sanity_check) on stderr, "PATH: warning:
 * ...", one a line; OUT: *s for the JSON "warnings" array. */
void cli_warn_sanity(const char *path, const iso_model *m, const iso_modes *r, iso_sanity *s);
/* , "warnings": [...] */
void cli_json_warnings(FILE *f, const iso_sanity *s);
void cli_warn_rigid(const char *path, const iso_modes *r);

/* Sweeps (cli_sweep.c), threaded or under MPI.  SIGINT and SIGTERM set
 * cli_stop_flag between cli_catch_stop() and cli_release_stop(). */
extern volatile sig_atomic_t cli_stop_flag;
typedef struct cli_stop_saved {
  struct sigaction old_int, old_term;
} cli_stop_saved;
void cli_catch_stop(cli_stop_saved *saved);
void cli_release_stop(const cli_stop_saved *saved);
/* The progress bar on stderr: redrawn in place on a terminal (tty), else
 * a line of its own. */
void cli_sweep_progress(const iso_sweep_progress *p, int tty);
/* A run's status as the exit status, with its message on stderr. */
int cli_sweep_status(const char *cmd, iso_status rs, size_t done, size_t total,
                     const char *message);

/* After a complete run: DIR/summary.md (iso_sweep_report(), OUT: *sum).
 * CLI_OK, or with the reason on stderr CLI_BAD_INPUT (another run took
 * DIR meanwhile) or CLI_FAILED. */
int cli_sweep_report(const char *cmd, const iso_sweep *s, const char *dir, const char *baseline,
                     iso_sweep_summary *sum);
/* "baseline DIR2: N cases changed outcome ..." when there was one. */
void cli_sweep_print_baseline(const char *baseline, const iso_sweep_summary *sum,
                              const char *dir);
/* The lines `isolayout sweep` prints after its report: counts, yield,
 * baseline, the files written. */
void cli_sweep_print_outcomes(const char *path, const iso_sweep_summary *sum, const char *dir,
                              const char *baseline);

int cmd_modes(int argc, char **argv);
int cmd_check(int argc, char **argv);
int cmd_frf(int argc, char **argv);
int cmd_bench(int argc, char **argv);
int cmd_optimize(int argc, char **argv);
int cmd_pareto(int argc, char **argv);
int cmd_response(int argc, char **argv);
int cmd_sweep(int argc, char **argv);
int cmd_tolerance(int argc, char **argv);

#endif
