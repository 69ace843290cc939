/*
 * isolayout/sweep_mpi.h - running a sweep on MPI ranks (docs/mpi.md).
 * Only in a library built with -DISOLAYOUT_MPI=ON.
 *
 * Rank 0 coordinates and is the only rank that touches the output
 * directory: it opens the journal (a resumed run skips the finished
 * cases), hands unfinished case indices to the other ranks in chunks on
 * request, appends the journal lines they send back, and at the end writes
 * results.csv and results.jsonl in case order, byte for byte the files of
 * the threaded runner.  With one rank, rank 0 runs the cases itself.
 *
 * The caller has initialized MPI (MPI_Init) and every rank of
 * MPI_COMM_WORLD calls iso_sweep_run_mpi() with the same sweep (a sweep is
 * deterministic; a rank whose sweep differs in fingerprint or case count
 * is refused before any case runs).  Messages are raw bytes: the ranks
 * must share one architecture (a homogeneous cluster).
 *
 * Stopping: *stop non-zero on rank 0 stops handing out work; the cases
 * already handed out are collected and journaled, then the journal is
 * closed and ISO_EINTERRUPTED returned (a later run continues).  *stop on
 * another rank makes it return the cases it finished and stops the whole
 * run the same way (mpirun and Slurm signal every rank).
 */
#ifndef ISOLAYOUT_SWEEP_MPI_H
#define ISOLAYOUT_SWEEP_MPI_H

#include <stddef.h>

#include "isolayout/export.h"
#include "isolayout/status.h"
#include "isolayout/sweep.h"
#include "isolayout/sweep_run.h"

#ifdef __cplusplus
extern "C" {
#endif

/* iso_sweep_run_stats with ranks instead of threads. */
typedef struct iso_sweep_mpi_stats {
  size_t total;            /* cases in the sweep */
  size_t done;             /* finished, including earlier runs' */
  size_t resumed;          /* finished by earlier runs (found in the journal) */
  size_t ran;              /* finished by this run */
  size_t ok, unmet, failed; /* outcomes among done */
  int ranks;               /* size of MPI_COMM_WORLD */
  double wall_seconds;     /* this run, on rank 0 */
  double cases_per_second; /* ran / wall_seconds */
  double busy_seconds;     /* time spent in cases this run, summed over the ranks */
  int interrupted;         /* stopped by *stop before the last case */
  int bad_rank;            /* the first rank whose sweep differs from rank 0's, or -1 */
  char message[512];       /* why the run failed or was refused, one line */
} iso_sweep_mpi_stats;

/* Runs the unfinished cases of s into dir, as iso_sweep_run() does, on the
 * ranks of MPI_COMM_WORLD; every rank calls it.  Of o (may be NULL) it
 * uses restart, force, stop, progress (called on rank 0 only), user and
 * progress_interval; jobs is ignored (one case at a time per rank).  Only
 * rank 0 uses dir and restart.  OUT: *st (may be NULL): rank 0's, on every
 * rank.  Returns rank 0's status on every rank: ISO_OK when every case is
 * finished and results.csv/.jsonl are written; ISO_EINTERRUPTED when a stop
 * ended the run first (the finished cases are kept: run again to
 * continue); ISO_EINVAL when dir holds a different sweep and restart is 0,
 * or a rank loaded a different sweep than rank 0 (st->bad_rank), or s is
 * NULL on some rank or dir on rank 0 (st->message says which); ISO_EBUSY
 * when another run has dir (as iso_sweep_run()); ISO_EIO,
 * ISO_ENOMEM; ISO_EBUG for a malformed message between ranks.  Every
 * failure is agreed on by all ranks before any returns: none is left
 * waiting. */
ISO_API iso_status iso_sweep_run_mpi(const iso_sweep *s, const char *dir,
                                     const iso_sweep_run_options *o, iso_sweep_mpi_stats *st);

#ifdef __cplusplus
}
#endif
#endif
