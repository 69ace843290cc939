/*
 * cmd_sweep_mpi.c - `isolayout sweep FILE [--out DIR] [--restart]
 * [--baseline DIR2]` started by mpirun, mpiexec or srun with more than one
 * rank (docs/mpi.md): every rank loads the sweep, rank 0 coordinates and
 * writes DIR (isolayout/sweep_mpi.h), the other ranks run cases; then rank
 * 0 writes the summary and prints what the threaded command prints.  Only
 * rank 0 prints.  SIGINT or SIGTERM (mpirun and Slurm send it to every
 * rank) stops the run; the finished cases stay in DIR/journal and the same
 * command - with any number of ranks, or none - continues.
 *
 * Exit status, the same on every rank and as in cmd_sweep.c: 0 every case
 * ok, 1 some case unmet or failed, 2 bad input (also a DIR holding another
 * sweep without --restart or one another run is using, or ranks that read
 * different files), 3 an I/O or memory failure, 130 interrupted.
 */
#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"
#include "cli_sweep.h"
#include "cmd_sweep_mpi.h"
#include "isolayout/sweep.h"
#include "isolayout/sweep_mpi.h"
#include "isolayout/sweep_run.h"

static long env_long(const char *name)
{
  const char *v = getenv(name);
  if (!v || !*v)
    return -1;
  char *end;
  long n = strtol(v, &end, 10);
  return *end || n < 0 ? -1 : n;
}

enum { NOT_MPI = -1, SRUN_WITHOUT_MPI = -2 };

/* Ranks announced by the launcher, before MPI_Init: NOT_MPI when no MPI
 * launcher started this process (or ISOLAYOUT_NO_MPI is set), 0 when one
 * did but does not say how many (PMIx under srun --mpi=pmix, MPICH's
 * hydra), SRUN_WITHOUT_MPI for a task of a several-task srun step without
 * an MPI plugin: N lone copies that would all run the whole sweep into one
 * directory. */
static long launcher_size(void)
{
  const char *no = getenv("ISOLAYOUT_NO_MPI");
  if (no && *no && strcmp(no, "0"))
    return NOT_MPI;
  long n = env_long("OMPI_COMM_WORLD_SIZE"); /* Open MPI's mpirun */
  if (n < 0)
    n = env_long("PMI_SIZE"); /* PMI-1/2: MPICH, Intel MPI, srun --mpi=pmi2 */
  if (n >= 0)
    return n;
  if (getenv("PMIX_RANK") || getenv("PMI_RANK") || getenv("MPI_LOCALNRANKS"))
    return 0;
  if (env_long("SLURM_STEP_NUM_TASKS") > 1)
    return SRUN_WITHOUT_MPI;
  return NOT_MPI;
}

/* Rank 0 of an srun step without MPI says why every task stops. */
static int refuse_srun(const char *cmd)
{
  if (env_long("SLURM_PROCID") <= 0)
    fprintf(stderr,
            "isolayout %s: error: srun started %ld tasks but no MPI: each would run everything "
            "into the same files; use srun --mpi=pmix (or pmi2), or mpirun, or set "
            "ISOLAYOUT_NO_MPI=1 if the tasks really are independent\n",
            cmd, env_long("SLURM_STEP_NUM_TASKS"));
  return CLI_BAD_INPUT;
}

/* Waits for a non-blocking collective without spinning a core: the other
 * ranks wait here while rank 0 writes the summary. */
static void wait_politely(MPI_Request *r)
{
  int done = 0;
  for (unsigned idle = 1; MPI_Test(r, &done, MPI_STATUS_IGNORE) == MPI_SUCCESS && !done; idle++)
    if (idle > 10) { /* then sleep 1, 2, 4 ... 1024 microseconds */
      struct timespec ts = {0, 1000L << (idle - 10 > 10 ? 10 : idle - 10)};
      nanosleep(&ts, NULL);
    }
}

/* ---- progress ------------------------------------------------------------ */

/* On a terminal: the threaded command's progress bar.  Otherwise (a batch
 * job's log) one line a minute. */
typedef struct progress_state {
  int tty;
  double shown; /* elapsed_seconds of the last line, log mode */
} progress_state;

static void show_progress(const iso_sweep_progress *p, void *user)
{
  progress_state *ps = user;
  if (!ps->tty) {
    if (p->elapsed_seconds - ps->shown < 60)
      return;
    ps->shown = p->elapsed_seconds;
  }
  cli_sweep_progress(p, ps->tty);
}

/* ---- the command ------------------------------------------------------------ */

/* Rank 0, after a complete run: summary.md, then the threaded command's
 * lines. */
static int report(const char *path, const iso_sweep *s, const char *dir, const char *baseline,
                  const iso_sweep_mpi_stats *st)
{
  iso_sweep_summary sum;
  if (cli_sweep_report("sweep", s, dir, baseline, &sum) != CLI_OK)
    return CLI_FAILED;
  cli_sweep_print_outcomes(path, &sum, dir, baseline);
  printf("%zu cases run in %.3f s: %.0f cases/s on %d MPI ranks (rank 0 coordinates)", st->ran,
         st->wall_seconds, st->cases_per_second, st->ranks);
  if (st->resumed)
    printf(" (%zu finished by an earlier run)", st->resumed);
  printf("\n");
  return sum.unmet || sum.failed ? CLI_UNMET : CLI_OK;
}

int iso_cli_mpi_refuse(const char *cmd)
{
  long announced = launcher_size();
  if (announced == SRUN_WITHOUT_MPI)
    return refuse_srun(cmd);
  if (announced < 0 || announced == 1)
    return -1;
  /* MPI_Init even to refuse: MPI_Finalize keeps the other ranks from
   * exiting (and mpirun from killing rank 0) before rank 0 has printed. */
  if (MPI_Init(NULL, NULL) != MPI_SUCCESS)
    return -1;
  int size = 1, rank = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (size > 1 && rank == 0) {
    fprintf(stderr,
            "isolayout %s: error: started on %d MPI ranks, which would all write the same "
            "files; only `isolayout sweep` runs on MPI ranks (docs/mpi.md)\n",
            cmd, size);
    fflush(stderr);
  }
  MPI_Finalize();
  return size > 1 ? CLI_BAD_INPUT : -1;
}

/* Starts MPI when the launcher announces more than one rank.  1: running
 * on *size > 1 ranks, this one *rank; 0: the caller returns *rc (-1: not
 * under MPI, or one rank: the threaded runner, with --jobs; else an exit
 * status, the reason printed). */
static int start_ranks(int *rank, int *size, int *rc)
{
  long announced = launcher_size();
  *rc = -1;
  if (announced == SRUN_WITHOUT_MPI) {
    *rc = refuse_srun("sweep");
    return 0;
  }
  if (announced < 0 || announced == 1)
    return 0;
  if (MPI_Init(NULL, NULL) != MPI_SUCCESS) {
    fprintf(stderr, "isolayout sweep: error: MPI_Init failed\n");
    *rc = CLI_FAILED;
    return 0;
  }
  *rank = 0;
  *size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, rank);
  MPI_Comm_size(MPI_COMM_WORLD, size);
  if (*size == 1) {
    MPI_Finalize();
    return 0;
  }
  return 1;
}

/* Every rank loads the sweep; if one cannot, every rank stops (rank 0
 * says why).  CLI_OK or CLI_BAD_INPUT. */
static int load_everywhere(const char *path, int rank, int size, iso_sweep **s)
{
  iso_diag d;
  memset(&d, 0, sizeof d);
  iso_status ls = iso_sweep_load(path, s, &d);
  int mine = ls == ISO_OK ? size : rank, first = size;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (first == size)
    return CLI_OK;
  if (rank == 0 && ls != ISO_OK)
    cli_print_diag(&d);
  else if (rank == 0)
    fprintf(stderr, "isolayout sweep: error: MPI rank %d cannot load %s (is it on a "
                    "filesystem every node sees?)\n",
            first, path);
  return CLI_BAD_INPUT;
}

/* The run on every rank, with Ctrl-C and SIGTERM caught and rank 0's
 * progress on stderr.  Returns the runner's status; OUT: *st. */
static iso_status run_ranks(const iso_sweep *s, const char *out, int restart, int force,
                            int rank, iso_sweep_mpi_stats *st)
{
  cli_stop_saved saved;
  cli_catch_stop(&saved);
  progress_state ps = {isatty(STDERR_FILENO), 0};
  iso_sweep_run_options o;
  memset(&o, 0, sizeof o);
  o.restart = restart;
  o.force = force;
  o.stop = &cli_stop_flag;
  o.progress = rank == 0 ? show_progress : NULL;
  o.user = &ps;
  o.progress_interval = 0.2;
  int tty = rank == 0 && ps.tty;
  iso_status rs = iso_sweep_run_mpi(s, out, &o, st);
  cli_release_stop(&saved);
  if (tty && rs != ISO_EINVAL && rs != ISO_EBUSY && rs != ISO_EEXIST)
    fputc('\n', stderr);
  return rs;
}

/* Start, load on every rank, rank 0's checks (the size it will write and
 * the baseline, as the threaded command checks them; every rank stops on
 * its verdict), the run, rank 0's report; every rank ends with rank 0's
 * exit status. */
int iso_cli_sweep_mpi(const char *path, const char *out, int restart, int force, size_t jobs,
                      const char *baseline, int yes, uint64_t max_bytes)
{
  int rank, size, rc;
  if (!start_ranks(&rank, &size, &rc))
    return rc;
  iso_sweep *s = NULL;
  if ((rc = load_everywhere(path, rank, size, &s)) != CLI_OK)
    goto done;
  if (rank == 0 && !(rc = cli_sweep_check_baseline_of("sweep", s, baseline)))
    rc = cli_sweep_check_size("sweep", path, s, yes, max_bytes, 0, CLI_SWEEP_SMALLER);
  MPI_Bcast(&rc, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (rc)
    goto done;
  if (rank == 0 && jobs > 1)
    fprintf(stderr, "isolayout sweep: note: --jobs is ignored under MPI (%d ranks: rank 0 "
                    "coordinates, each other rank runs one case at a time)\n",
            size);
  iso_sweep_mpi_stats st;
  iso_status rs = run_ranks(s, out, restart, force, rank, &st);
  if (rank == 0) {
    rc = cli_sweep_status("sweep", rs, st.done, st.total, st.message);
    if (rc == CLI_OK)
      rc = report(path, s, out, baseline, &st);
    fflush(stdout);
  }
  /* The other ranks wait (without spinning) for rank 0's exit status. */
  MPI_Request req;
  MPI_Ibcast(&rc, 1, MPI_INT, 0, MPI_COMM_WORLD, &req);
  wait_politely(&req);
done:
  iso_sweep_free(s);
  MPI_Finalize();
  return rc;
}
