/*
 * cmd_sweep_mpi.h - `isolayout sweep` on MPI ranks (built with
 * -DISOLAYOUT_MPI=ON, which defines ISOLAYOUT_HAVE_MPI; docs/mpi.md).
 */
#ifndef ISOLAYOUT_CMD_SWEEP_MPI_H
#define ISOLAYOUT_CMD_SWEEP_MPI_H

#include <stddef.h>
#include <stdint.h>

/* Called by cmd_sweep() once its arguments are parsed (not for --check).
 * When no MPI launcher (mpirun, mpiexec, srun) started the process, or it
 * is the only rank, or ISOLAYOUT_NO_MPI is set, returns -1 and the
 * threaded runner goes on (with one rank, after MPI_Init and MPI_Finalize).
 * A task of an srun step of several tasks without an MPI plugin is refused
 * (CLI_BAD_INPUT): they would all write the same files.  Otherwise this is
 * the whole command on this rank: every rank loads path, rank 0
 * coordinates and writes out (iso_sweep_run_mpi), rank 0 alone prints and
 * writes the summary; returns the exit status, the same on every rank.
 * jobs: the --jobs value, 0 when not given (ignored under MPI, with a
 * note); baseline: --baseline DIR2 or NULL; yes, max_bytes: --yes and
 * --max-bytes (0: not given), the size limit (cli_sweep_check_size()). */
int iso_cli_sweep_mpi(const char *path, const char *out, int restart, int force, size_t jobs,
                      const char *baseline, int yes, uint64_t max_bytes);

/* For the commands that do not run on MPI ranks (e.g. `isolayout
 * tolerance`): when started on more than one rank, prints an error (rank 0
 * only) and returns CLI_BAD_INPUT, so that N copies do not write one
 * directory; otherwise returns -1. */
int iso_cli_mpi_refuse(const char *cmd);

#endif
