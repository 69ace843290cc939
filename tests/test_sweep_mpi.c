/*
 * test_sweep_mpi.c - iso_sweep_run_mpi() called directly, under mpiexec
 * (tests/sweep_mpi.cmake gives each case its number of ranks): one rank
 * runs the cases itself and writes the threaded runner's files; a stop on
 * rank 0 alone ends every rank's call with ISO_EINTERRUPTED and a second
 * call resumes, with the outcome counts of an uninterrupted run; a stop
 * before the start runs nothing; a bad argument on one rank is agreed on
 * by every rank (no rank is left waiting).
 */
#include <errno.h>
#include <mpi.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "isolayout/sweep.h"
#include "isolayout/sweep_mpi.h"
#include "isolayout/sweep_run.h"
#include "test.h"

#define PROBLEMS ISO_SOURCE_DIR "/problems/"

static int rank, size;
static char tmp_dir[256];

/* A directory every rank sees (rank 0 makes it). */
static void make_tmp(void)
{
  if (rank == 0) {
    snprintf(tmp_dir, sizeof tmp_dir, "%s/isolayout-mpi.XXXXXX",
             getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
    if (!mkdtemp(tmp_dir)) {
      fprintf(stderr, "mkdtemp: %s\n", strerror(errno));
      MPI_Abort(MPI_COMM_WORLD, 2);
    }
  }
  MPI_Bcast(tmp_dir, sizeof tmp_dir, MPI_CHAR, 0, MPI_COMM_WORLD);
}

static void cleanup_tmp(void)
{
  MPI_Barrier(MPI_COMM_WORLD);
  if (rank != 0 || !tmp_dir[0])
    return;
  char cmd[400];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmp_dir);
  if (system(cmd) != 0)
    fprintf(stderr, "could not remove %s\n", tmp_dir);
}

static void path_in(char *buf, size_t n, const char *name)
{
  snprintf(buf, n, "%s/%s", tmp_dir, name);
}

/* A modes monte_carlo sweep of n cases, loaded on every rank. */
static iso_sweep *load_sweep(size_t n)
{
  char path[512];
  snprintf(path, sizeof path, "%s/sweep%zu.yaml", tmp_dir, n);
  if (rank == 0) {
    FILE *f = fopen(path, "w");
    if (!f)
      MPI_Abort(MPI_COMM_WORLD, 2);
    fprintf(f,
            "base: %sseed_band_study.yaml\naction: modes\nplan: monte_carlo\nsamples: %zu\n"
            "seed: 4\nparameters:\n"
            "  - {field: body.mass, tolerance: {relative: 0.2, distribution: uniform}}\n"
            "  - {field: \"*.k*\", tolerance: {relative: 0.3, distribution: normal}}\n",
            PROBLEMS, n);
    fclose(f);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  iso_sweep *s = NULL;
  iso_diag d;
  if (iso_sweep_load(path, &s, &d) != ISO_OK) {
    fprintf(stderr, "%s:%d:%d: %s\n", d.file, d.line, d.column, d.message);
    MPI_Abort(MPI_COMM_WORLD, 2);
  }
  return s;
}

static char *read_file(const char *path, size_t *len)
{
  FILE *f = fopen(path, "rb");
  if (!f)
    return NULL;
  size_t cap = 1 << 16, n = 0, k;
  char *p = malloc(cap);
  while (p && (k = fread(p + n, 1, cap - n, f)) > 0) {
    n += k;
    if (n == cap) {
      char *q = realloc(p, cap *= 2);
      if (!q)
        free(p);
      p = q;
    }
  }
  fclose(f);
  *len = n;
  return p;
}

/* DIR_A/name and DIR_B/name hold the same bytes (checked on rank 0). */
static void same_file(const char *a, const char *b, const char *name)
{
  if (rank != 0)
    return;
  char pa[600], pb[600];
  snprintf(pa, sizeof pa, "%s/%s", a, name);
  snprintf(pb, sizeof pb, "%s/%s", b, name);
  size_t na = 0, nb = 0;
  char *x = read_file(pa, &na), *y = read_file(pb, &nb);
  if (!x || !y)
    FAILF("cannot read %s or %s", pa, pb);
  else if (na != nb || memcmp(x, y, na) != 0)
    FAILF("%s and %s differ (%zu vs %zu bytes)", pa, pb, na, nb);
  free(x);
  free(y);
}

/* The threaded runner's run into dir (rank 0), for reference. */
static void threaded(const iso_sweep *s, const char *dir, iso_sweep_run_stats *st)
{
  if (rank == 0) {
    iso_sweep_run_options o = {1, 0, NULL, NULL, NULL, 0, 0};
    iso_status rc = iso_sweep_run(s, dir, &o, st);
    if (rc != ISO_OK)
      FAILF("threaded run: %s: %s", iso_status_name(rc), st->message);
  }
  MPI_Bcast(st, (int)sizeof *st, MPI_BYTE, 0, MPI_COMM_WORLD);
}

static int exists(const char *dir, const char *name)
{
  char p[600];
  snprintf(p, sizeof p, "%s/%s", dir, name);
  return access(p, F_OK) == 0;
}

/* ---- cases ------------------------------------------------------------------ */

/* One rank: rank 0 runs the cases itself; the files are the threaded
 * runner's, and so are the counts. */
static void one_rank_equals_threads(void)
{
  iso_sweep *s = load_sweep(1500);
  char a[512], b[512];
  path_in(a, sizeof a, "mpi");
  path_in(b, sizeof b, "threads");
  iso_sweep_mpi_stats st;
  iso_status rc = iso_sweep_run_mpi(s, a, NULL, &st);
  ASSERT_EQ_INT(rc, ISO_OK);
  ASSERT_EQ_INT(st.ranks, size);
  ASSERT_EQ_INT(st.total, 1500);
  ASSERT_EQ_INT(st.done, 1500);
  ASSERT_EQ_INT(st.ran, 1500);
  ASSERT_EQ_INT(st.resumed, 0);
  ASSERT_EQ_INT(st.ok + st.unmet + st.failed, 1500);
  ASSERT_EQ_INT(st.interrupted, 0);
  iso_sweep_run_stats t;
  threaded(s, b, &t);
  ASSERT_EQ_INT(st.ok, t.ok);
  ASSERT_EQ_INT(st.unmet, t.unmet);
  ASSERT_EQ_INT(st.failed, t.failed);
  same_file(a, b, "results.csv");
  same_file(a, b, "results.jsonl");
  iso_sweep_free(s);
}

static volatile sig_atomic_t stop_flag;

/* Progress on rank 0: stop once 2000 cases are done. */
static void stop_at_2000(const iso_sweep_progress *p, void *user)
{
  size_t *calls = user;
  (*calls)++;
  if (p->done >= 2000)
    stop_flag = 1;
}

/* A stop on rank 0 only: every rank returns ISO_EINTERRUPTED, nothing but
 * the journal is written; the second call resumes and ends with the
 * uninterrupted run's files and counts (the unmet cases of the first call
 * included). */
static void stop_on_rank0_then_resume(void)
{
  iso_sweep *s = load_sweep(20000);
  char a[512], b[512];
  path_in(a, sizeof a, "mpi");
  path_in(b, sizeof b, "threads");
  size_t calls = 0;
  stop_flag = 0;
  iso_sweep_run_options o = {0, 0, &stop_flag, stop_at_2000, &calls, 1e-6, 0};
  iso_sweep_mpi_stats st;
  iso_status rc = iso_sweep_run_mpi(s, a, &o, &st);
  ASSERT_EQ_INT(rc, ISO_EINTERRUPTED);
  ASSERT_EQ_INT(st.interrupted, 1);
  ASSERT_TRUE(st.done >= 2000 && st.done < 20000);
  ASSERT_EQ_INT(st.ran, st.done);
  if (rank == 0)
    ASSERT_TRUE(calls > 0);
  else
    ASSERT_EQ_INT(calls, 0); /* progress is rank 0's */
  ASSERT_TRUE(!exists(a, "results.csv"));
  size_t first = st.done;

  stop_flag = 0;
  o.progress = NULL;
  rc = iso_sweep_run_mpi(s, a, &o, &st);
  ASSERT_EQ_INT(rc, ISO_OK);
  ASSERT_EQ_INT(st.resumed, first);
  ASSERT_EQ_INT(st.ran, 20000 - first);
  ASSERT_EQ_INT(st.done, 20000);
  iso_sweep_run_stats t;
  threaded(s, b, &t);
  ASSERT_EQ_INT(st.ok, t.ok);
  ASSERT_EQ_INT(st.unmet, t.unmet);
  ASSERT_EQ_INT(st.failed, t.failed);
  same_file(a, b, "results.csv");
  same_file(a, b, "results.jsonl");
  iso_sweep_free(s);
}

/* A stop already set: nothing runs, on any rank. */
static void stop_before_start(void)
{
  iso_sweep *s = load_sweep(500);
  char a[512];
  path_in(a, sizeof a, "mpi");
  stop_flag = 1;
  iso_sweep_run_options o = {0, 0, &stop_flag, NULL, NULL, 0, 0};
  iso_sweep_mpi_stats st;
  iso_status rc = iso_sweep_run_mpi(s, a, &o, &st);
  ASSERT_EQ_INT(rc, ISO_EINTERRUPTED);
  ASSERT_EQ_INT(st.ran, 0);
  ASSERT_EQ_INT(st.done, 0);
  ASSERT_TRUE(!exists(a, "results.csv"));
  stop_flag = 0;
  iso_sweep_free(s);
}

/* No directory on rank 0: every rank gets ISO_EINVAL and the message (a
 * rank that went on alone would wait forever: the CTest timeout). */
static void bad_argument_agreed(void)
{
  iso_sweep *s = load_sweep(500);
  char a[512];
  path_in(a, sizeof a, "mpi");
  iso_sweep_mpi_stats st;
  iso_status rc = iso_sweep_run_mpi(s, rank == 0 ? NULL : a, NULL, &st);
  ASSERT_EQ_INT(rc, ISO_EINVAL);
  ASSERT_TRUE(strstr(st.message, "no output directory") != NULL);
  rc = iso_sweep_run_mpi(rank == size - 1 ? NULL : s, a, NULL, &st);
  ASSERT_EQ_INT(rc, ISO_EINVAL);
  ASSERT_TRUE(strstr(st.message, "no sweep") != NULL);
  ASSERT_TRUE(!exists(a, "journal"));
  iso_sweep_free(s);
}

static const test_case cases[] = {
    {"one_rank_equals_threads", one_rank_equals_threads},
    {"stop_on_rank0_then_resume", stop_on_rank0_then_resume},
    {"stop_before_start", stop_before_start},
    {"bad_argument_agreed", bad_argument_agreed},
};

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  make_tmp();
  int ran = 0;
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    if (argc > 1 && strcmp(argv[1], cases[i].name) != 0)
      continue;
    int before = test_failures;
    cases[i].fn();
    int mine = test_failures - before, all = 0;
    MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
    if (rank == 0)
      printf("%s %s (%d ranks)\n", all ? "FAIL" : "PASS", cases[i].name, size);
    test_failures = before + all;
    ran++;
  }
  cleanup_tmp();
  MPI_Finalize();
  if (!ran) {
    if (rank == 0)
      fprintf(stderr, "no test named '%s'\n", argc > 1 ? argv[1] : "");
    return 2;
  }
  return test_failures ? 1 : 0;
}
