/*
 * sweep_journal_int.h - the journal's layout, shared by its two files:
 * sweep_journal.c (opening, checking and appending lines) and
 * sweep_results.c (the results files written from it at the finish).
 */
#ifndef ISOLAYOUT_SWEEP_JOURNAL_INT_H
#define ISOLAYOUT_SWEEP_JOURNAL_INT_H

#include <pthread.h>
#include <stdatomic.h>
#include <stdint.h>

#include "isolayout/outdir.h"
#include "sweep_int.h"

#define JOURNAL_BATCH ((size_t)64 << 10) /* bytes of lines written at once */
#define JOURNAL_BATCH_SECONDS 0.25       /* oldest pending line */
#define JOURNAL_SYNC_SECONDS 0.5         /* between fdatasync() calls */

struct iso_journal {
  iso_outdir *od;      /* DIR: its lock, manifest and writer (isolayout/outdir.h) */
  char path[ISO_OUTDIR_PATH_MAX + 16]; /* DIR/journal, for messages */
  int fd;
  size_t n;            /* cases */
  unsigned char *state; /* [n]: 0 not finished, else 1 + outcome */
  atomic_size_t count, failures, unmet;
  pthread_mutex_t mu;
  int have_mu;
  char *pending;       /* whole lines not yet written */
  size_t pending_len, pending_cap;
  char *spare;         /* a written batch's buffer, to reuse (NULL: none) */
  size_t spare_cap;
  double pending_since; /* when the oldest pending line came */
  double last_sync;
  int dirty;           /* written since the last fdatasync */
  int sync_elsewhere;  /* the threaded runner's idle thread syncs (iso__journal_tick), not append */
  iso_status error;    /* first write error; the journal takes no more lines */
  int error_errno;     /* its errno */
  uint64_t *line_off;  /* [n] where each finished case's line is in the file, */
  size_t *line_len;    /* [n] and its length (0: not found yet); NULL until needed */
  size_t located;      /* cases with a line_len */
  uint64_t located_end; /* the lines before this offset are located */
  char finish_msg[ISO_OUTDIR_PATH_MAX + 256]; /* why iso__journal_finish() failed ("" until then) */
};

/* The journal is read JOURNAL_READ bytes at a time, when it is opened (its
 * lines checked) and when the results are written from it (in case order,
 * through a window), so neither needs the whole file in memory: a line may
 * span two reads, or be longer than the buffer (a tolerance study of a
 * large layout has megabytes per case). */
#define JOURNAL_READ ((size_t)1 << 20)
#define LINE_TAIL 18 /* "\t", 16 hex digits, "\n" */

/* What a scan calls for each good line: where it is in the file (offset,
 * length with its newline), its case and outcome. */
typedef void (*line_fn)(void *ctx, uint64_t off, size_t len, size_t index, int outcome);

/* Reads fd from byte from to its end and calls fn for each good line up to
 * the first that is not (sweep_journal.c says what good is).  OUT:
 * *good_end, where that line starts.  0; 1 when it stopped at a line that
 * is not good; -1 (errno set) when reading failed. */
int iso__journal_scan(int fd, uint64_t from, size_t n_cases, int hash, line_fn fn, void *ctx,
                      uint64_t *good_end);
/* The line_off and line_len arrays, none located yet.  0 or -1. */
int iso__journal_locate_alloc(iso_journal *j);

#endif
