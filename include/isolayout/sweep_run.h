/*
 * isolayout/sweep_run.h - running a sweep (sweep.h) on threads and the
 * corners of a tolerance study; its summary report is in report.h.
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
 * run was interrupted.  iso_sweep_report() (report.h) then reads
 * results.csv back and writes DIR/summary.md and its pictures.
 *
 * Ownership: every struct here is a plain caller-owned value; nothing is
 * allocated for the caller.  The sweep is only read (it may be shared).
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

#ifdef __cplusplus
}
#endif
#endif
