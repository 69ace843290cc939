/*
 * sweep_int.h - running sweeps: the per-thread worker that turns a case
 * index into its journal line, and the journal that makes runs resumable.
 * The threaded runner (sweep_run.c) and the MPI runner (sweep_mpi.c) are
 * both built from these two pieces, so they write identical files.
 *
 * Journal line of case i (one line, written with one write(2)):
 *   "<i>\t<outcome>\t<csv row>\t<json object>\t<check>\n"
 * outcome: 0 ok (every goal met, or no goals), 1 goals unmet, 2 failed;
 * check: 16 hex digits of FNV-1a 64 over everything before the last tab.
 * A line that is cut short or fails its check (power loss) is ignored and
 * its case run again; a case is never recorded twice.
 */
#ifndef ISOLAYOUT_SWEEP_INT_H
#define ISOLAYOUT_SWEEP_INT_H

#include <signal.h>
#include <stddef.h>
#include <stdint.h>

#include "isolayout/outdir.h"

#include "isolayout/sweep.h"

typedef struct iso_sweep_worker iso_sweep_worker;

/* NULL when out of memory.  One per thread (or MPI rank). */
iso_sweep_worker *iso__sweep_worker_new(const iso_sweep *s);
void iso__sweep_worker_free(iso_sweep_worker *w);
/* A long case (optimize) stops as soon as *stop is non-zero (NULL: never). */
void iso__sweep_worker_stop_on(iso_sweep_worker *w, const volatile sig_atomic_t *stop);
/* Runs case i.  OUT: *line, *len: its journal line (owned by w, valid until
 * the next call).  Returns the outcome (0, 1, 2), or -1 when the case was
 * cut short by the stop flag: it is not to be recorded, and runs again
 * when the run continues. */
int iso__sweep_run_case(iso_sweep_worker *w, size_t i, const char **line, size_t *len);
/* The CSV header row of results.csv (no newline), malloc'ed: the caller
 * frees it.  NULL when out of memory. */
char *iso__sweep_csv_header(const iso_sweep *s);
/* The outputs a sweep file asks for (its `outputs:` key; sweep.c reads it):
 * frequencies alone by default, and with a design the rest too.
 * Environment summaries are always written for action response. */
#define ISO__SWEEP_OUT_FREQUENCIES 1u
#define ISO__SWEEP_OUT_GOALS 2u
#define ISO__SWEEP_OUT_OBJECTIVE 4u
#define ISO__SWEEP_OUT_VARIABLES 8u
unsigned iso__sweep_outputs(const iso_sweep *s);

typedef struct iso_journal iso_journal;

/* Opens DIR (iso_outdir_open() with flags: ISO_OUTDIR_RESTART,
 * ISO_OUTDIR_FORCE) and DIR/journal (creating DIR/sweep.id).  A DIR made
 * by a different sweep (fingerprint) is refused with ISO_EINVAL and a
 * message, unless RESTART, which removes what the last run wrote.  Reads
 * the finished cases, 1 MiB at a time (the journal is never held whole),
 * and truncates the journal at its first line that is not whole and
 * checked.  The journal holds the directory until closed. */
iso_status iso__journal_open(const char *dir, const iso_sweep *s, unsigned flags,
                             iso_journal **out, char *message, size_t message_size);
/* The directory the journal holds, for the other files of the run. */
iso_outdir *iso__journal_outdir(iso_journal *j);
int iso__journal_done(const iso_journal *j, size_t i);
size_t iso__journal_count(const iso_journal *j);    /* finished cases */
size_t iso__journal_failures(const iso_journal *j); /* outcome 2 among them */
size_t iso__journal_unmet(const iso_journal *j);    /* outcome 1 among them */
/* Appends one line (thread-safe).  Lines are written in batches (64 KiB,
 * or the oldest a quarter second old when the next line comes) and
 * fdatasync()ed at most every half second. */
iso_status iso__journal_append(iso_journal *j, const char *line, size_t len);
/* Appends n whole lines text[0..len) of cases idx[] with outcomes out[]
 * under one acquisition of the mutex (a runner thread's batch).
 * ISO_EINVAL when a case is recorded already. */
iso_status iso__journal_add(iso_journal *j, const char *text, size_t len, const size_t *idx,
                            const int *out, size_t n);
/* on: an idle loop calls iso__journal_tick(), so appends never sync. */
void iso__journal_sync_elsewhere(iso_journal *j, int on);
/* Writes what is pending and syncs; the status of every write so far. */
iso_status iso__journal_flush(iso_journal *j);
/* Writes the lines waiting longer than the batch age and syncs when due:
 * called by an otherwise idle loop at least a few times a second, so a
 * finished case reaches the disk even when no other case follows soon. */
void iso__journal_tick(iso_journal *j);
/* "cannot write DIR/journal: REASON" for the journal's first failed write
 * or sync (after a call returned ISO_EIO); else, after
 * iso__journal_finish() failed, its sentence ("cannot write
 * DIR/results.csv: No space left on device", "cannot read DIR/journal:
 * ..."). */
void iso__journal_error_message(iso_journal *j, char *msg, size_t n);
/* Writes DIR/results.csv and DIR/results.jsonl in case order (temp + rename)
 * once every case is finished, reading the journal a window at a time
 * (memory: a few MB and 16 bytes per case, whatever the journal's size).
 * ISO_OK; ISO_EINVAL (cases missing); ISO_EIO, ISO_ENOMEM with the reason in
 * iso__journal_error_message(). */
iso_status iso__journal_finish(iso_journal *j, const iso_sweep *s);
void iso__journal_close(iso_journal *j);

#endif
