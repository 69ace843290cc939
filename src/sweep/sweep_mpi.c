/*
 * sweep_mpi.c - a sweep on MPI ranks: rank 0 coordinates and writes, the
 * other ranks run cases (isolayout/sweep_mpi.h, docs/mpi.md).
 *
 * Protocol (a private duplicate of MPI_COMM_WORLD, so no tag is shared
 * with anyone else):
 *   worker -> 0  TAG_REPORT  bytes: report_head, then per finished case a
 *                            result_head and its journal line.  The first
 *                            report of a worker is empty: a request.
 *   0 -> worker  TAG_WORK    uint64 case indices (a chunk, increasing), or
 *                TAG_STOP    nothing: leave the loop.
 * Every report gets exactly one answer, so a worker has at most one chunk
 * and rank 0 knows what each worker holds.  Rank 0 hands out each
 * unfinished case once, in increasing order, and appends each line it gets
 * back to the journal; the journal then writes the results in case order,
 * so neither the number of ranks nor their speed shows in the files.
 *
 * Chunk size: about CHUNK_SECONDS of work per chunk, from the measured
 * time per case (one case until there is a measurement), at most a
 * 1/(2 workers) share of what is left (the tail stays balanced) and at most
 * CHUNK_BYTES of journal lines.  Cheap cases (a modes sweep: tens of
 * microseconds) travel in thousands.  An optimize case travels alone,
 * whatever the average: its time is unpredictable (a millisecond when the
 * start point is feasible, the whole budget when not), and a finished case
 * must not wait in a worker's chunk behind a long one.
 *
 * Rank 0 polls with MPI_Iprobe and, when idle, sleeps up to a millisecond
 * between polls (MPI's blocking calls spin): it checks *stop and leaves the
 * cores to the workers.  Waits in collectives are polled the same way.
 */
#include <limits.h>
#include <stdarg.h>
#include <mpi.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "isolayout/sweep_mpi.h"
#include "sweep_int.h"
#include "util_int.h"

enum { TAG_REPORT = 1, TAG_WORK = 2, TAG_STOP = 3 };
enum { STOP_SIGNAL = 1, STOP_NOMEM = 2 }; /* report_head.stopped */

#define CHUNK_SECONDS 0.05
#define CHUNK_MAX 4096
#define CHUNK_BYTES (16u << 20)

typedef struct report_head {
  uint64_t n;       /* result records that follow */
  uint32_t stopped; /* 0, STOP_SIGNAL (its *stop was set), STOP_NOMEM */
  uint32_t reserved;
  double seconds; /* time spent running them */
} report_head;

typedef struct result_head {
  uint64_t index;
  uint64_t len; /* bytes of the journal line that follow */
  int32_t outcome;
  uint32_t reserved;
} result_head;

typedef struct bytes {
  unsigned char *p;
  size_t len, cap;
} bytes;

static int bytes_reserve(bytes *b, size_t need)
{
  if (need <= b->cap)
    return 0;
  size_t cap = b->cap ? b->cap : 4096;
  while (cap < need)
    cap *= 2;
  unsigned char *p = realloc(b->p, cap);
  if (!p)
    return -1;
  b->p = p;
  b->cap = cap;
  return 0;
}

static int bytes_put(bytes *b, const void *data, size_t n)
{
  if (bytes_reserve(b, b->len + n))
    return -1;
  memcpy(b->p + b->len, data, n);
  b->len += n;
  return 0;
}

static void nap(long usec)
{
  struct timespec ts = {0, usec * 1000L};
  nanosleep(&ts, NULL);
}

/* After `idle` fruitless polls: poll again at once for the first 10, then
 * sleep 1, 2, 4 ... up to 1024 microseconds. */
static void back_off(unsigned idle)
{
  if (idle > 10)
    nap(1L << (idle - 10 > 10 ? 10 : idle - 10));
}

/* Waits for a non-blocking collective without spinning a core, e.g. while
 * rank 0 reads the journal or writes the results. */
static void wait_politely(MPI_Request *r)
{
  int done = 0;
  for (unsigned idle = 1; MPI_Test(r, &done, MPI_STATUS_IGNORE) == MPI_SUCCESS && !done; idle++)
    back_off(idle);
}

static int stopped(const volatile sig_atomic_t *stop)
{
  return stop && *stop;
}

/* ---- the other ranks ---------------------------------------------------- */

typedef struct worker {
  iso_sweep_worker *w;
  uint64_t *in; /* CHUNK_MAX case indices: a chunk always fits */
  bytes out;    /* the next report */
} worker;

static int worker_init(worker *k, const iso_sweep *s)
{
  memset(k, 0, sizeof *k);
  k->w = iso__sweep_worker_new(s);
  k->in = malloc(CHUNK_MAX * sizeof *k->in);
  if (!k->w || !k->in || bytes_reserve(&k->out, sizeof(report_head) + 65536))
    return -1;
  return 0;
}

static void worker_free(worker *k)
{
  if (k->w)
    iso__sweep_worker_free(k->w);
  free(k->in);
  free(k->out.p);
}

/* Reports, then runs the chunk it gets back, until rank 0 says stop. */
static void worker_loop(MPI_Comm comm, worker *k, const volatile sig_atomic_t *stop)
{
  report_head h = {0};
  k->out.len = sizeof h;
  memcpy(k->out.p, &h, sizeof h);
  iso__sweep_worker_stop_on(k->w, stop);
  for (;;) {
    MPI_Send(k->out.p, (int)k->out.len, MPI_BYTE, 0, TAG_REPORT, comm);
    MPI_Status ms;
    MPI_Recv(k->in, CHUNK_MAX, MPI_UINT64_T, 0, MPI_ANY_TAG, comm, &ms);
    if (ms.MPI_TAG != TAG_WORK)
      break;
    int n = 0;
    MPI_Get_count(&ms, MPI_UINT64_T, &n);
    double t0 = MPI_Wtime();
    h = (report_head){0};
    k->out.len = sizeof h;
    for (int m = 0; m < n; m++) {
      if (stopped(stop)) {
        h.stopped = STOP_SIGNAL;
        break;
      }
      const char *line = NULL;
      size_t len = 0;
      int outcome = iso__sweep_run_case(k->w, (size_t)k->in[m], &line, &len);
      if (outcome < 0) {
        h.stopped = STOP_SIGNAL; /* cut short: not reported, it runs again */
        break;
      }
      result_head r = {k->in[m], len, outcome, 0};
      size_t before = k->out.len;
      if (bytes_put(&k->out, &r, sizeof r) || bytes_put(&k->out, line, len) ||
          k->out.len > INT_MAX) {
        k->out.len = before; /* return what fits, stop the run */
        h.stopped = STOP_NOMEM;
        break;
      }
      h.n++;
    }
    h.seconds = MPI_Wtime() - t0;
    memcpy(k->out.p, &h, sizeof h);
  }
}

/* ---- rank 0 --------------------------------------------------------------- */

typedef struct chunk {
  uint64_t *idx;
  size_t n, cap;
} chunk;

typedef struct coordinator {
  MPI_Comm comm;
  iso_journal *j;
  size_t count;   /* cases in the sweep */
  size_t next;    /* first case not yet considered for handing out */
  size_t left;    /* unfinished cases not handed out yet */
  size_t workers; /* ranks that run cases */
  int one_at_a_time; /* optimize: chunks of one case */
  chunk *held;    /* per rank: the chunk it holds */
  double busy;    /* seconds spent in cases, all ranks */
  size_t timed;   /* cases in busy */
  size_t line_bytes;
  iso_sweep_mpi_stats *stats;
  iso_status err; /* the first failure; it stops the run */
  char *message;
  size_t message_size;
  void (*progress)(const iso_sweep_progress *p, void *user);
  void *user;
  double interval, t_start, t_shown;
} coordinator;

static void fail(coordinator *c, iso_status st, const char *fmt, ...) ISO_PRINTF(3, 4);
static void fail(coordinator *c, iso_status st, const char *fmt, ...)
{
  if (c->err != ISO_OK)
    return;
  c->err = st;
  if (c->message && c->message_size) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(c->message, c->message_size, fmt, ap);
    va_end(ap);
  }
}

/* The journal refused a line: its own reason for a failed write. */
static void journal_fail(coordinator *c, iso_status st)
{
  char why[1400];
  if (st == ISO_EIO)
    iso__journal_error_message(c->j, why, sizeof why);
  else
    snprintf(why, sizeof why, "cannot append to the journal: %s", iso_strerror(st));
  fail(c, st, "%s", why);
}

static void count_outcome(coordinator *c, int outcome)
{
  c->stats->ran++;
  c->stats->done++;
  if (outcome == 0)
    c->stats->ok++;
  else if (outcome == 1)
    c->stats->unmet++;
  else
    c->stats->failed++;
}

static void maybe_progress(coordinator *c)
{
  if (!c->progress)
    return;
  double now = MPI_Wtime();
  if (now - c->t_shown < c->interval)
    return;
  c->t_shown = now;
  iso_sweep_progress p = {c->stats->done, c->stats->total, c->stats->failed,
                          c->stats->unmet, c->stats->ran, now - c->t_start};
  c->progress(&p, c->user);
}

static size_t chunk_size(const coordinator *c)
{
  size_t n = 1;
  if (c->timed && !c->one_at_a_time) {
    double per = c->busy / (double)c->timed;
    n = per > CHUNK_SECONDS / CHUNK_MAX ? (size_t)(CHUNK_SECONDS / per) : CHUNK_MAX;
    size_t per_bytes = c->line_bytes / c->timed + sizeof(result_head);
    if (n > CHUNK_BYTES / per_bytes)
      n = CHUNK_BYTES / per_bytes;
  }
  size_t share = c->left / (2 * c->workers);
  if (n > share)
    n = share;
  return n ? n : 1;
}

/* Fills ch with the next unfinished cases; 0 when there are none. */
static size_t next_chunk(coordinator *c, chunk *ch)
{
  size_t want = chunk_size(c);
  ch->n = 0;
  if (want > ch->cap) {
    uint64_t *p = realloc(ch->idx, want * sizeof *p);
    if (p) {
      ch->idx = p;
      ch->cap = want;
    } else if (!ch->cap) {
      fail(c, ISO_ENOMEM, "%s", "out of memory");
      return 0;
    } else {
      want = ch->cap;
    }
  }
  while (ch->n < want && c->next < c->count) {
    size_t i = c->next++;
    if (iso__journal_done(c->j, i))
      continue;
    ch->idx[ch->n++] = i;
    c->left--;
  }
  return ch->n;
}

/* Checks and journals one report from rank src, which held ch.  Returns
 * its stopped field (STOP_NOMEM also for a malformed report). */
static unsigned take_report(coordinator *c, int src, chunk *ch, const unsigned char *p,
                            size_t n)
{
  report_head h;
  unsigned why = STOP_NOMEM;
  if (n < sizeof h) {
    fail(c, ISO_EBUG, "a malformed message from MPI rank %d", src);
    goto out;
  }
  memcpy(&h, p, sizeof h);
  size_t at = sizeof h;
  if (h.n > ch->n) {
    fail(c, ISO_EBUG, "MPI rank %d returned more cases than it was given", src);
    goto out;
  }
  for (size_t k = 0; k < h.n; k++) {
    result_head r;
    if (n - at < sizeof r) {
      fail(c, ISO_EBUG, "a truncated message from MPI rank %d", src);
      goto out;
    }
    memcpy(&r, p + at, sizeof r);
    at += sizeof r;
    uint64_t line_index = 0; /* the case the line itself names */
    size_t q = 0;
    while (q < 19 && q < r.len && r.len <= n - at && p[at + q] >= '0' && p[at + q] <= '9')
      line_index = line_index * 10 + (uint64_t)(p[at + q++] - '0');
    if (r.index != ch->idx[k] || r.len == 0 || r.len > n - at || p[at + r.len - 1] != '\n' ||
        r.outcome < 0 || r.outcome > 2 || q == 0 || line_index != r.index) {
      fail(c, ISO_EBUG, "MPI rank %d returned a malformed result for case %llu", src,
           (unsigned long long)ch->idx[k]);
      goto out;
    }
    if (c->err == ISO_OK) {
      iso_status st = iso__journal_append(c->j, (const char *)p + at, (size_t)r.len);
      if (st == ISO_OK)
        count_outcome(c, r.outcome);
      else
        journal_fail(c, st);
    }
    c->line_bytes += (size_t)r.len;
    at += (size_t)r.len;
  }
  c->timed += (size_t)h.n;
  c->busy += h.seconds;
  why = h.stopped;
  if (why == STOP_NOMEM)
    fail(c, ISO_ENOMEM, "MPI rank %d ran out of memory", src);
out:
  ch->n = 0;
  return why;
}

/* Serves reports until every worker has been told to stop.  A worker gets
 * its next chunk before its report is journaled, so it is not idle while
 * rank 0 writes. */
static void coordinate(coordinator *c, const volatile sig_atomic_t *stop)
{
  bytes in = {0};
  chunk spare = {0}; /* the chunk a report answers, once the worker holds the next */
  size_t active = c->workers;
  int stopping = 0;
  unsigned idle = 0;
  while (active > 0) {
    if (!stopping && stopped(stop)) {
      stopping = 1;
      c->stats->interrupted = 1;
    }
    int flag = 0;
    MPI_Status ms;
    MPI_Iprobe(MPI_ANY_SOURCE, TAG_REPORT, c->comm, &flag, &ms);
    if (!flag) {
      back_off(++idle);
      if (idle > 10) {
        iso__journal_tick(c->j); /* lines of slow cases reach the disk */
        maybe_progress(c);
      }
      continue;
    }
    idle = 0;
    int count = 0, src = ms.MPI_SOURCE;
    MPI_Get_count(&ms, MPI_BYTE, &count);
    if (count < 0 || bytes_reserve(&in, (size_t)count)) {
      /* No room for the message: it cannot even be drained.  The journal
       * has everything so far; end the job (a later run continues). */
      MPI_Abort(c->comm, 3);
      break;
    }
    MPI_Recv(in.p, count, MPI_BYTE, src, TAG_REPORT, c->comm, MPI_STATUS_IGNORE);
    report_head h = {0};
    if ((size_t)count >= sizeof h)
      memcpy(&h, in.p, sizeof h);
    if (h.stopped == STOP_SIGNAL && !stopping)
      c->stats->interrupted = 1;
    if (h.stopped || c->err != ISO_OK)
      stopping = 1;
    chunk done = c->held[src];
    c->held[src] = spare;
    spare = done;
    chunk *ch = &c->held[src];
    if (!stopping && next_chunk(c, ch)) {
      MPI_Send(ch->idx, (int)ch->n, MPI_UINT64_T, src, TAG_WORK, c->comm);
    } else {
      ch->n = 0;
      MPI_Send(NULL, 0, MPI_UINT64_T, src, TAG_STOP, c->comm);
      active--;
    }
    if (take_report(c, src, &spare, in.p, (size_t)count) || c->err != ISO_OK)
      stopping = 1;
    maybe_progress(c);
  }
  free(spare.idx);
  free(in.p);
}

/* One rank: run the cases here. */
static void run_here(coordinator *c, iso_sweep_worker *w, const volatile sig_atomic_t *stop)
{
  iso__sweep_worker_stop_on(w, stop);
  for (size_t i = 0; i < c->count; i++) {
    if (iso__journal_done(c->j, i))
      continue;
    if (stopped(stop)) {
      c->stats->interrupted = 1;
      break;
    }
    const char *line = NULL;
    size_t len = 0;
    double t0 = MPI_Wtime();
    int outcome = iso__sweep_run_case(w, i, &line, &len);
    if (outcome < 0) {
      c->stats->interrupted = 1;
      break;
    }
    c->busy += MPI_Wtime() - t0;
    c->timed++;
    iso_status st = iso__journal_append(c->j, line, len);
    if (st != ISO_OK) {
      journal_fail(c, st);
      break;
    }
    iso__journal_tick(c->j);
    count_outcome(c, outcome);
    maybe_progress(c);
  }
}

/* ---- entry ---------------------------------------------------------------- */

/* Every rank checks that it holds rank 0's sweep and can set up (k, or
 * rank 0's c->held): ISO_OK on every rank, or the same failure on all with
 * the first failing rank's reason in c->message. */
static int32_t check_ranks(coordinator *c, worker *k, const iso_sweep *s, const char *dir,
                           int rank, int size)
{
  uint64_t fp = s ? iso_sweep_fingerprint(s) : 0;
  uint64_t info[2] = {fp, (uint64_t)c->count};
  MPI_Bcast(info, 2, MPI_UINT64_T, 0, c->comm);
  int bad = 0; /* 1 a different sweep, 2 out of memory, 3 no sweep or no dir */
  if (!s || (rank == 0 && !dir))
    bad = 3;
  else if (info[0] != fp || info[1] != (uint64_t)c->count)
    bad = 1;
  else if ((rank != 0 || size == 1) ? worker_init(k, s) != 0
                                    : !(c->held = calloc((size_t)size, sizeof *c->held)))
    bad = 2;
  int mine = bad ? rank * 4 + bad : INT_MAX, first = INT_MAX;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, c->comm);
  if (first == INT_MAX)
    return ISO_OK;
  char *message = c->message;
  size_t message_size = c->message_size;
  if (first % 4 == 1) {
    c->stats->bad_rank = first / 4;
    iso__set_message(message, message_size, ISO_OK,
                     "MPI rank %d loaded a different sweep than rank 0 (does every rank "
                     "read the same files?)",
                     first / 4);
  } else if (first % 4 == 2) {
    iso__set_message(message, message_size, ISO_OK, "MPI rank %d is out of memory", first / 4);
  } else {
    iso__set_message(message, message_size, ISO_OK,
                     "MPI rank %d has no sweep or no output directory", first / 4);
  }
  return first % 4 == 2 ? ISO_ENOMEM : ISO_EINVAL;
}

/* Rank 0 opens the journal, before any case runs, and tells every rank
 * how that went. */
static int32_t open_journal(coordinator *c, const iso_sweep *s, const char *dir,
                            const iso_sweep_run_options *o, int rank)
{
  int32_t st = ISO_OK;
  if (rank == 0) {
    unsigned flags = (o->restart ? ISO_OUTDIR_RESTART : 0) | (o->force ? ISO_OUTDIR_FORCE : 0);
    st = iso__journal_open(dir, s, flags, &c->j, c->message, c->message_size);
    if (st == ISO_OK) {
      iso_sweep_mpi_stats *stats = c->stats;
      stats->resumed = stats->done = iso__journal_count(c->j);
      stats->failed = iso__journal_failures(c->j);
      stats->unmet = iso__journal_unmet(c->j);
      stats->ok = stats->done - stats->failed - stats->unmet;
      c->left = c->count - stats->resumed;
    }
  }
  MPI_Request req;
  MPI_Ibcast(&st, 1, MPI_INT32_T, 0, c->comm, &req); /* rank 0 may read a long journal */
  wait_politely(&req);
  return st;
}

/* Rank 0's end of a run that started: the results from the journal when
 * every case is done, else ISO_EINTERRUPTED. */
static int32_t finish(coordinator *c, const iso_sweep *s)
{
  iso_sweep_mpi_stats *stats = c->stats;
  int32_t st = c->err;
  if (st == ISO_OK && stats->done == c->count) {
    stats->interrupted = 0; /* a stop that came after the last case */
    st = iso__journal_finish(c->j, s);
    if (st != ISO_OK) /* "cannot write DIR/results.csv: No space left on device" */
      iso__journal_error_message(c->j, c->message, c->message_size);
  } else if (st == ISO_OK) {
    st = ISO_EINTERRUPTED;
    stats->interrupted = 1;
  }
  return st;
}

iso_status iso_sweep_run_mpi(const iso_sweep *s, const char *dir,
                             const iso_sweep_run_options *o, iso_sweep_mpi_stats *stats)
{
  static const iso_sweep_run_options defaults;
  iso_sweep_mpi_stats scratch;
  if (!o)
    o = &defaults;
  if (!stats)
    stats = &scratch;
  memset(stats, 0, sizeof *stats);
  stats->bad_rank = -1;
  char *message = stats->message;
  size_t message_size = sizeof stats->message;
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized)
    return iso__set_message(message, message_size, ISO_EINVAL, "%s", "MPI is not initialized");
  MPI_Comm comm;
  if (MPI_Comm_dup(MPI_COMM_WORLD, &comm) != MPI_SUCCESS)
    return iso__set_message(message, message_size, ISO_EBUG, "%s", "MPI_Comm_dup failed");
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);

  coordinator c;
  memset(&c, 0, sizeof c);
  c.comm = comm;
  c.count = s ? iso_sweep_case_count(s) : 0;
  c.workers = size > 1 ? (size_t)size - 1 : 1;
  c.one_at_a_time = s && iso_sweep_get_action(s) == ISO_SWEEP_OPTIMIZE;
  c.stats = stats;
  c.message = message;
  c.message_size = message_size;
  c.progress = o->progress;
  c.user = o->user;
  c.interval = o->progress_interval > 0 ? o->progress_interval : 0.25;
  c.t_start = c.t_shown = MPI_Wtime();
  stats->ranks = size;
  stats->total = c.count;

  worker k;
  memset(&k, 0, sizeof k);
  int32_t st = check_ranks(&c, &k, s, dir, rank, size);
  if (st == ISO_OK)
    st = open_journal(&c, s, dir, o, rank);
  if (st == ISO_OK) {
    if (rank != 0)
      worker_loop(comm, &k, o->stop);
    else if (size == 1)
      run_here(&c, k.w, o->stop);
    else
      coordinate(&c, o->stop);
  }
  if (rank == 0 && st == ISO_OK)
    st = finish(&c, s);
  if (c.j)
    iso__journal_close(c.j);
  if (c.held)
    for (int r = 0; r < size; r++)
      free(c.held[r].idx);
  free(c.held);
  worker_free(&k);

  /* Every rank returns rank 0's status and statistics. */
  stats->wall_seconds = MPI_Wtime() - c.t_start;
  stats->cases_per_second = stats->wall_seconds > 0 ? (double)stats->ran / stats->wall_seconds : 0;
  stats->busy_seconds = c.busy;
  MPI_Request req;
  MPI_Ibcast(stats, (int)sizeof *stats, MPI_BYTE, 0, comm, &req); /* after the results */
  wait_politely(&req);
  MPI_Bcast(&st, 1, MPI_INT32_T, 0, comm);
  MPI_Comm_free(&comm);
  return (iso_status)st;
}
