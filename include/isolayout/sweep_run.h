/*
 * isolayout/sweep_run.h - running a sweep (sweep.h) on threads, its
 * summary report, and the corners of a tolerance study.
 *
 * iso_sweep_run() runs every case of a sweep into an output directory:
 *   DIR/sweep.id       the sweep's fingerprint (a changed sweep is refused)
 *   DIR/journal        one checked line per finished case, appended as cases
 *                      finish, so an interrupted run (Ctrl-C, kill -9, power
 *                      loss) continues where it stopped when run again
 *   DIR/results.csv    one row per case in case order, written at the end
 *   DIR/results.jsonl  one JSON object per case in case order
 *   DIR/.lock          flock()ed by a run or a report while it works: one
 *                      at a time per directory (ISO_EBUSY for the second)
 * Rows are a pure function of the sweep and the case index, so the files
 * are byte-identical whatever the number of threads and however often the
 * run was interrupted.  iso_sweep_report() then reads results.csv back and
 * writes DIR/summary.md and its pictures.
 *
 * Ownership: every struct here is a plain caller-owned value; nothing is
 * allocated for the caller.  The sweep is only read (it may be shared).
 * The report draws pictures with PLplot: one thread at a time.
 */
#ifndef ISOLAYOUT_SWEEP_RUN_H
#define ISOLAYOUT_SWEEP_RUN_H

#include <signal.h>
#include <stddef.h>

#include "isolayout/export.h"
#include "isolayout/status.h"
#include "isolayout/sweep.h"
#include "isolayout/wilson.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Where a run stands, for a progress display. */
typedef struct iso_sweep_progress {
  size_t done;            /* finished cases, including earlier runs' */
  size_t total;           /* cases in the sweep */
  size_t failures;        /* outcome "failed" among done */
  size_t unmet;           /* outcome "unmet" among done */
  size_t done_this_run;   /* finished by this run (the rate's numerator) */
  double elapsed_seconds; /* since this run started */
} iso_sweep_progress;

typedef struct iso_sweep_run_options {
  size_t jobs;                       /* threads; 0 = every online core */
  int restart;                       /* remove what the last run in DIR wrote (its
                                        manifest, isolayout/outdir.h) and start over */
  const volatile sig_atomic_t *stop; /* non-zero: hand out no more cases (SIGINT,
                                        SIGTERM); may be NULL */
  void (*progress)(const iso_sweep_progress *p, void *user); /* may be NULL; called
                                        from the calling thread */
  void *user;
  double progress_interval;          /* seconds between progress calls; 0 = 0.25 */
  int force;                         /* write into a DIR holding files isolayout did
                                        not write (ISO_OUTDIR_FORCE) */
} iso_sweep_run_options;

typedef struct iso_sweep_run_stats {
  size_t total;          /* cases in the sweep */
  size_t done;           /* finished, including earlier runs' */
  size_t resumed;        /* finished by earlier runs (found in the journal) */
  size_t ran;            /* finished by this run */
  size_t ok, unmet, failed; /* outcomes among done */
  size_t jobs;           /* threads used */
  double wall_seconds;   /* this run */
  double cases_per_second; /* ran / wall_seconds */
  int interrupted;       /* stopped by *stop before the last case */
  char message[512];     /* why the run failed or was refused, one line */
} iso_sweep_run_stats;

/* Runs the sweep into dir (created if missing).  OUT: *st (may be NULL).
 * Returns ISO_OK when every case is finished and results.csv/.jsonl are
 * written; ISO_EINTERRUPTED when *stop ended the run first (the finished
 * cases are kept: run again to continue); ISO_EINVAL when dir holds a
 * different sweep and restart is 0, or for bad options (st->message says
 * which); ISO_EBUSY when another run has dir (one run per directory at a
 * time: DIR/.lock); ISO_EIO, ISO_ENOMEM.  Failed and unmet cases do not
 * stop a run: they are outcomes (st->failed, st->unmet). */
ISO_API iso_status iso_sweep_run(const iso_sweep *s, const char *dir,
                                 const iso_sweep_run_options *o, iso_sweep_run_stats *st);

/* ---- report -------------------------------------------------------------- */

typedef struct iso_sweep_summary {
  size_t cases, ok, unmet, failed;
  int tolerance;           /* the sweep is a tolerance study */
  double yield;            /* ok / cases: every goal met */
  double yield_lo, yield_hi; /* Wilson score 95 % interval of the yield */
  long worst_case;         /* case with the largest objective, -1 if none */
  double worst_objective;
  int have_baseline;
  size_t baseline_changed; /* cases whose outcome differs from the baseline's */
  size_t baseline_missing; /* cases in only one of the two runs */
} iso_sweep_summary;

/* Reads dir/results.csv (and baseline_dir/results.csv when baseline_dir is
 * not NULL) and writes dir/summary.md: the outcomes, the yield (tolerance
 * studies), the goals, the worst case (largest objective), min / p5 / p50 /
 * p95 / max of every parameter and output column, the share of ok cases in
 * each quarter of every parameter, the most common reasons and the
 * baseline comparison; plus the pictures frequencies.svg (a histogram per
 * mode) and scatter_<column>.svg (the first three parameters against the
 * six frequencies).  The changed cases also go to
 * dir/baseline_changes.csv.  The same results give the same bytes.  OUT:
 * *sum (may be NULL); message (may be NULL) says what went wrong.  Returns
 * ISO_OK, ISO_EBUSY (a run holds dir), ISO_EIO (a file cannot be read or
 * written, or results.csv is not a sweep's), ISO_ENOMEM.  A picture
 * that cannot be drawn is left out and noted in summary.md. */
ISO_API iso_status iso_sweep_report(const iso_sweep *s, const char *dir,
                                    const char *baseline_dir, iso_sweep_summary *sum,
                                    char *message, size_t message_size);

/* ---- tolerance corners ----------------------------------------------------- */

#define ISO_SWEEP_CORNERS 8

/* The base layout with its stiffnesses scaled: all of them by (1 - r) and
 * by (1 + r), then each axis family (every isolator's kx, ky or kz) by
 * (1 - r) and (1 + r) with the others nominal. */
typedef struct iso_sweep_corner {
  char name[16];       /* "all -r", "all +r", "kx -r", ... */
  double scale[3];     /* factors on kx, ky, kz */
  int outcome;         /* 0 ok, 1 goals unmet, 2 failed */
  double freq_hz[6];   /* valid unless failed */
  double objective;    /* NaN without goals or when failed */
  size_t goals_met, goals;
  char reason[256];    /* unmet goals or why it failed; "" when ok */
} iso_sweep_corner;

/* Solves and scores the ISO_SWEEP_CORNERS corners of the sweep's base
 * problem at relative tolerance r (0 <= r < 1), the same way a modes case
 * is scored.  OUT: c[ISO_SWEEP_CORNERS].  Returns ISO_OK, ISO_EINVAL (r out
 * of range), ISO_ENOMEM. */
ISO_API iso_status iso_sweep_corners(const iso_sweep *s, double r,
                                     iso_sweep_corner c[ISO_SWEEP_CORNERS]);

/* ---- the size of a run ------------------------------------------------------ */

/* What a run writes, estimated before it starts, so that a sweep of 10^8
 * cases (or a tolerance study of a layout with 10^5 isolators) is not
 * discovered by a full disk.  The CLI refuses a run above
 * ISO_SWEEP_MAX_BYTES unless told otherwise (--yes, --max-bytes). */
#define ISO_SWEEP_MAX_BYTES 10000000000ULL /* 10 GB */
/* Bytes of one number in the rows: %.17g of a typical value is 17
 * significant digits and the point (the worked sweeps average 17.6 - 17.7
 * over every value of their rows; an integer or a short value is less, a
 * negative or a tiny one a few bytes more). */
#define ISO_SWEEP_VALUE_WIDTH 18

typedef struct iso_sweep_size {
  size_t cases;           /* cases in the sweep */
  uint64_t row_bytes;     /* one case's CSV row and JSON object with their newlines */
  uint64_t journal;       /* bytes of DIR/journal (a line per case: index, outcome, row,
                             object, check) */
  uint64_t csv;           /* of DIR/results.csv (header and rows) */
  uint64_t jsonl;         /* of DIR/results.jsonl */
  uint64_t total;         /* the three together (summary.md and the pictures, a few MB at
                             most, are not counted) */
} iso_sweep_size;

/* Estimates the files a run of s writes, from its columns: every number
 * ISO_SWEEP_VALUE_WIDTH bytes, the rest of the row (names, keys, the goals'
 * kinds, punctuation) exactly as a case that misses its first goal writes
 * it, so the estimate is within about 10 % for real sweeps (above for
 * sweeps of short integer values).  The outputs: key is honoured.  OUT:
 * *out.  Returns ISO_OK, ISO_EINVAL, ISO_ENOMEM.  Nothing is run. */
ISO_API iso_status iso_sweep_estimate(const iso_sweep *s, iso_sweep_size *out);

/* ---- the baseline of a report --------------------------------------------------- */

/* What a --baseline directory holds, against this sweep. */
typedef struct iso_sweep_baseline {
  size_t cases;                   /* rows of its results.csv */
  int same;                       /* 1: its sweep.id names this sweep (fingerprint and
                                     case count) and it holds as many cases */
  int has_id;                     /* its sweep.id could be read */
  unsigned long long fingerprint; /* what its sweep.id says (when has_id) */
  size_t id_cases;                /* the case count its sweep.id says (when has_id) */
  char warning[1024];             /* when not same: one sentence starting with the
                                     directory, how it differs and that it is compared
                                     all the same */
} iso_sweep_baseline;

/* Checks a baseline directory before a run, so that a typo or a wrong
 * directory does not cost the whole sweep: baseline_dir/results.csv must
 * be a sweep's results (the header and every row read as
 * iso_sweep_report() reads them).  A baseline of another sweep is not an
 * error: the outcomes are compared case by case all the same, and
 * iso_sweep_report() writes out->warning into summary.md.  OUT: *out (may
 * be NULL); message (may be NULL) says what is wrong.  Returns ISO_OK;
 * ISO_ENOTFOUND (no such directory or no results.csv in it); ISO_EIO (it
 * cannot be read); ISO_EPARSE (it is not a sweep's results.csv);
 * ISO_EINVAL; ISO_ENOMEM. */
ISO_API iso_status iso_sweep_baseline_check(const iso_sweep *s, const char *baseline_dir,
                                            iso_sweep_baseline *out, char *message,
                                            size_t message_size);

#ifdef __cplusplus
}
#endif
#endif
