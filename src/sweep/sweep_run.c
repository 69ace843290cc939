/*
 * sweep_run.c - the threaded runner (isolayout/sweep_run.h): threads that
 * run cases with their own worker (sweep_worker.c) and hand the lines to
 * the journal (sweep_journal.c).
 *
 * The journal (sweep_journal.c) records each finished case; a runner
 * thread hands its finished lines over THREAD_BATCH at a time, or
 * THREAD_BATCH_SECONDS after its batch's first case started (one mutex
 * acquisition), and the runner's otherwise idle main thread calls
 * iso__journal_tick() a few times a second so the lines of slow cases
 * reach the disk within about half a second.  A fresh run also streams
 * results.csv and results.jsonl in case order while it goes (the ordered
 * writer); a resumed one writes them from the journal at the end.  Every
 * file goes through the directory the journal holds (isolayout/outdir.h).
 */
#define _GNU_SOURCE /* sync_file_range() (Linux; guarded below) */
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "isolayout/sweep_run.h"
#include "outdir_int.h"
#include "sweep_int.h"
#include "text_int.h"
#include "util_int.h"

#define JOURNAL_SYNC_SECONDS 0.5         /* the journal's sync period (sweep_journal.c) */
#define MAX_JOBS 1024

/* ---- the threaded runner --------------------------------------------------------------- */

/* A thread's finished lines: cases first .. first + n - 1, consecutive,
 * handed to the journal (and to the ordered writer) at most THREAD_BATCH
 * at a time or when the oldest is THREAD_BATCH_SECONDS old: one mutex
 * acquisition per batch. */
#define THREAD_BATCH 32
#define THREAD_BATCH_SECONDS 0.1
/* The ordered writer gives up (the results are then written from the
 * journal at the end) when this much waits behind one slow case. */
#define ORDERED_MAX_BYTES ((size_t)256 << 20)

typedef struct out_batch {
  struct out_batch *next;
  size_t first, n;
  size_t idx[THREAD_BATCH];
  int out[THREAD_BATCH];
  iso_sbuf text;
  double since;        /* when its first case started */
} out_batch;

/* results.csv and results.jsonl written in case order while a fresh run
 * goes: batches wait in a list until the one starting at the frontier
 * arrives, so rows are copied once, while still in cache, and the end of
 * the run has only the files to close. */
typedef struct ordered_out {
  atomic_int on;       /* streaming; 0 when never started or abandoned */
  int started;         /* mu is initialized */
  pthread_mutex_t mu;
  size_t frontier;     /* the next case to write */
  out_batch *waiting;  /* batches past the frontier */
  size_t waiting_bytes;
  int writing;         /* a thread is writing ready batches (mutex released) */
  out_batch *spare;    /* empty batches to reuse */
  iso_outfile *of[2];  /* csv, jsonl (temporary names until the end) */
  FILE *f[2];          /* their streams */
  int fd[2];           /* their descriptors, for the main thread's writeback */
  char *iobuf[2];
} ordered_out;

typedef struct run_ctx {
  const iso_sweep *s;
  iso_journal *j;
  size_t n;
  size_t chunk;         /* consecutive cases handed out at once */
  int one_at_a_time;    /* not modes: each case goes to the journal as it ends */
  atomic_size_t next;   /* the next case to hand out */
  atomic_size_t ran;    /* finished by this run */
  atomic_int error;     /* first failure of a thread (iso_status) */
  const volatile sig_atomic_t *stop;
  pthread_mutex_t mu;   /* guards running, with cv */
  pthread_cond_t cv;
  size_t running;
  ordered_out ord;
} run_ctx;

static void fail_run(run_ctx *c, iso_status st)
{
  int zero = 0;
  atomic_compare_exchange_strong(&c->error, &zero, (int)st);
}

static void batch_free(out_batch *b)
{
  while (b) {
    out_batch *next = b->next;
    iso__sb_free(&b->text);
    free(b);
    b = next;
  }
}

/* Opens the temporary results files and writes the header. */
static void ordered_start(run_ctx *c)
{
  ordered_out *o = &c->ord;
  static const char *const names[2] = {"results.csv", "results.jsonl"};
  char *head = iso__sweep_csv_header(c->s);
  if (!head || pthread_mutex_init(&o->mu, NULL) != 0) {
    free(head);
    return;
  }
  o->started = 1;
  atomic_store(&o->on, 1);
  for (int k = 0; k < 2; k++) {
    o->of[k] = NULL;
    if (iso_outdir_begin(iso__journal_outdir(c->j), names[k], &o->of[k]) != ISO_OK)
      o->of[k] = NULL;
    o->f[k] = iso_outfile_stream(o->of[k]);
    o->fd[k] = iso_outfile_fd(o->of[k]);
    o->iobuf[k] = malloc((size_t)1 << 20);
    if (!o->f[k])
      atomic_store(&o->on, 0);
    else if (o->iobuf[k])
      setvbuf(o->f[k], o->iobuf[k], _IOFBF, (size_t)1 << 20);
  }
  if (atomic_load(&o->on) && (fputs(head, o->f[0]) < 0 || fputc('\n', o->f[0]) < 0))
    atomic_store(&o->on, 0);
  free(head);
}

/* Starts the writeback of what the results files hold so far (Linux;
 * elsewhere the fsync at the end does it all). */
static void ordered_writeback(run_ctx *c)
{
#ifdef SYNC_FILE_RANGE_WRITE
  ordered_out *o = &c->ord;
  if (!atomic_load(&o->on))
    return;
  for (int k = 0; k < 2; k++)
    if (o->fd[k] >= 0) /* not fileno(): a worker may be writing the stream */
      sync_file_range(o->fd[k], 0, 0, SYNC_FILE_RANGE_WRITE);
#else
  (void)c;
#endif
}

/* Closes the temporary files: renamed into place when keep, else removed.
 * Returns 0 when the results are in place. */
static int ordered_end(run_ctx *c, int keep)
{
  ordered_out *o = &c->ord;
  int ok = keep && atomic_load(&o->on) && o->frontier == c->n;
  for (int k = 0; k < 2; k++) {
    if (!o->of[k])
      continue;
    if (iso_outfile_end(o->of[k], ok) != ISO_OK)
      ok = 0;
    o->of[k] = NULL;
    o->f[k] = NULL;
    o->fd[k] = -1;
    free(o->iobuf[k]);
    o->iobuf[k] = NULL;
  }
  batch_free(o->waiting);
  batch_free(o->spare);
  o->waiting = o->spare = NULL;
  if (o->started)
    pthread_mutex_destroy(&o->mu);
  o->started = 0;
  atomic_store(&o->on, 0);
  return ok ? 0 : -1;
}

/* Writes the batch's rows: the CSV and the JSON field of each line. */
static int ordered_write(ordered_out *o, const out_batch *b)
{
  const char *p = b->text.p, *end = p + b->text.len;
  for (size_t k = 0; k < b->n; k++) {
    const char *nl = memchr(p, '\n', (size_t)(end - p));
    const char *t1 = nl ? memchr(p, '\t', (size_t)(nl - p)) : NULL;
    const char *t2 = t1 ? memchr(t1 + 1, '\t', (size_t)(nl - t1 - 1)) : NULL;
    const char *t3 = t2 ? memchr(t2 + 1, '\t', (size_t)(nl - t2 - 1)) : NULL;
    if (!t3 || nl - t3 < 18)
      return -1;
    const char *json_end = nl - 17; /* the tab before the check */
    if (fwrite(t2 + 1, 1, (size_t)(t3 - t2 - 1), o->f[0]) != (size_t)(t3 - t2 - 1) ||
        fputc('\n', o->f[0]) < 0 ||
        fwrite(t3 + 1, 1, (size_t)(json_end - t3 - 1), o->f[1]) != (size_t)(json_end - t3 - 1) ||
        fputc('\n', o->f[1]) < 0)
      return -1;
    p = nl + 1;
  }
  return 0;
}

/* Takes the batches now at the frontier off the waiting list, in order
 * (caller holds the mutex).  Returns their chain. */
static out_batch *ordered_ready(ordered_out *o)
{
  out_batch *head = NULL, **tail = &head;
  for (;;) {
    out_batch **q = &o->waiting;
    while (*q && (*q)->first != o->frontier)
      q = &(*q)->next;
    if (!*q)
      break;
    out_batch *r = *q;
    *q = r->next;
    o->frontier += r->n;
    o->waiting_bytes -= r->text.len;
    r->next = NULL;
    *tail = r;
    tail = &r->next;
  }
  return head;
}

/* Gives the batch to the ordered writer (which keeps it until its turn)
 * and returns an empty one for the thread to fill next, or NULL when out
 * of memory.  One thread at a time writes the batches that are ready, with
 * the mutex released, so the others only wait for the list. */
static out_batch *ordered_put(run_ctx *c, out_batch *b)
{
  ordered_out *o = &c->ord;
  pthread_mutex_lock(&o->mu);
  if (atomic_load(&o->on)) {
    b->next = o->waiting;
    o->waiting = b;
    o->waiting_bytes += b->text.len;
    b = NULL;
    while (!o->writing && atomic_load(&o->on)) {
      out_batch *ready = ordered_ready(o);
      if (!ready)
        break;
      o->writing = 1;
      pthread_mutex_unlock(&o->mu);
      int bad = 0;
      out_batch *last = ready;
      for (out_batch *r = ready; r; r = r->next) {
        bad = bad || ordered_write(o, r) != 0;
        last = r;
      }
      pthread_mutex_lock(&o->mu);
      o->writing = 0;
      if (bad)
        atomic_store(&o->on, 0);
      last->next = o->spare;
      o->spare = ready;
    }
    if (o->waiting_bytes > ORDERED_MAX_BYTES)
      atomic_store(&o->on, 0); /* one case holds up too much: the journal writes them */
  }
  if (!atomic_load(&o->on) && !o->writing) {
    /* Not streaming: the thread keeps its own batch; drop what waits. */
    batch_free(o->waiting);
    o->waiting = NULL;
    o->waiting_bytes = 0;
  }
  if (!b && o->spare) {
    b = o->spare;
    o->spare = b->next;
  }
  pthread_mutex_unlock(&o->mu);
  if (!b) {
    b = calloc(1, sizeof *b);
    if (b && iso__sb_grow(&b->text, THREAD_BATCH * 2048)) {
      free(b);
      b = NULL;
    }
  }
  if (b) {
    b->n = 0;
    b->text.len = 0;
    b->next = NULL;
  }
  return b;
}

/* Hands the batch over; returns the batch to fill next (the same one when
 * not streaming), or NULL after a failure (recorded in c->error). */
static out_batch *batch_flush(run_ctx *c, out_batch *b)
{
  if (b->n == 0)
    return b;
  iso_status st = iso__journal_add(c->j, b->text.p, b->text.len, b->idx, b->out, b->n);
  if (st != ISO_OK) {
    fail_run(c, st);
    batch_free(b); /* not on the ordered writer's list yet */
    return NULL;
  }
  atomic_fetch_add(&c->ran, b->n);
  if (!atomic_load(&c->ord.on)) {
    b->n = 0;
    b->text.len = 0;
    return b;
  }
  out_batch *next = ordered_put(c, b);
  if (!next)
    fail_run(c, ISO_ENOMEM);
  return next;
}

static void *run_thread(void *arg)
{
  run_ctx *c = arg;
  out_batch *b = calloc(1, sizeof *b);
  iso_sweep_worker *w = iso__sweep_worker_new(c->s);
  if (!w || !b || iso__sb_grow(&b->text, THREAD_BATCH * 2048))
    fail_run(c, ISO_ENOMEM);
  if (w)
    iso__sweep_worker_stop_on(w, c->stop);
  while (w && b && !(c->stop && *c->stop) && atomic_load(&c->error) == 0) {
    size_t first = atomic_fetch_add(&c->next, c->chunk);
    if (first >= c->n)
      break;
    size_t last = first + c->chunk < c->n ? first + c->chunk : c->n;
    for (size_t i = first; i < last && b; i++) {
      if (c->stop && *c->stop)
        break;
      if (iso__journal_done(c->j, i))
        continue;
      /* A batch holds consecutive cases only, and only modes cases (tens
       * of microseconds each): an optimize or response case may take long,
       * and the cases before it must not wait in the batch meanwhile. */
      if (b->n && (b->first + b->n != i || c->one_at_a_time) && !(b = batch_flush(c, b)))
        break;
      if (b->n == 0)
        b->since = iso__now_seconds(); /* the batch's age counts from its first case's start */
      const char *line;
      size_t len;
      int out = iso__sweep_run_case(w, i, &line, &len);
      if (out < 0)
        break; /* stopped: not recorded, the case runs again next time */
      if (b->n == 0)
        b->first = i;
      iso__sb_put(&b->text, line, len);
      if (b->text.oom) {
        fail_run(c, ISO_ENOMEM);
        break;
      }
      b->idx[b->n] = i;
      b->out[b->n++] = out;
      if (b->n == THREAD_BATCH || iso__now_seconds() - b->since >= THREAD_BATCH_SECONDS)
        b = batch_flush(c, b);
    }
    if (b)
      b = batch_flush(c, b); /* the chunk's last lines: the next chunk is not adjacent */
  }
  if (b)
    b = batch_flush(c, b);
  batch_free(b);
  iso__sweep_worker_free(w);
  pthread_mutex_lock(&c->mu);
  c->running--;
  pthread_cond_signal(&c->cv);
  pthread_mutex_unlock(&c->mu);
  return NULL;
}

static void report_progress(const iso_sweep_run_options *o, const run_ctx *c, double t0)
{
  if (!o || !o->progress)
    return;
  iso_sweep_progress p = {iso__journal_count(c->j), c->n, iso__journal_failures(c->j),
                          iso__journal_unmet(c->j), atomic_load(&((run_ctx *)c)->ran),
                          iso__now_seconds() - t0};
  o->progress(&p, o->user);
}

static size_t online_cores(void)
{
  long n = sysconf(_SC_NPROCESSORS_ONLN);
  return n > 0 ? (size_t)n : 1;
}

/* The progress interval the options ask for (0.25 s by default). */
static double progress_every(const iso_sweep_run_options *o)
{
  return o && o->progress_interval > 0 ? o->progress_interval : 0.25;
}

/* Starts up to jobs threads and, on this otherwise idle thread, keeps the
 * run moving until they end: progress, the journal's fdatasync, and an
 * early start of the results' writeback so that their fsync at the end has
 * little left to do.  Returns how many threads ran. */
static size_t run_threads(run_ctx *c, pthread_t *tid, size_t jobs,
                          const iso_sweep_run_options *o, double t0)
{
  size_t started = 0;
  pthread_mutex_lock(&c->mu);
  for (; started < jobs; started++) {
    c->running++;
    if (pthread_create(&tid[started], NULL, run_thread, c) != 0) {
      c->running--;
      break;
    }
  }
  double every = progress_every(o);
  if (every > JOURNAL_SYNC_SECONDS / 2)
    every = JOURNAL_SYNC_SECONDS / 2;
  double next_report = iso__now_seconds() + progress_every(o);
  while (c->running > 0) {
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    double t = (double)ts.tv_nsec * 1e-9 + every;
    ts.tv_sec += (time_t)t;
    ts.tv_nsec = (long)((t - floor(t)) * 1e9);
    pthread_cond_timedwait(&c->cv, &c->mu, &ts);
    if (c->running == 0)
      break;
    pthread_mutex_unlock(&c->mu);
    iso__journal_tick(c->j);
    ordered_writeback(c);
    if (iso__now_seconds() >= next_report) {
      report_progress(o, c, t0);
      next_report += progress_every(o);
    }
    pthread_mutex_lock(&c->mu);
  }
  pthread_mutex_unlock(&c->mu);
  for (size_t k = 0; k < started; k++)
    pthread_join(tid[k], NULL);
  return started;
}

/* The run's end: the statistics, and the results (already written in
 * order while the cases ran in a fresh run, else from the journal). */
static iso_status run_end(run_ctx *c, iso_status status, iso_sweep_run_stats *st,
                          const iso_sweep_run_options *o, double t0)
{
  iso_journal *j = c->j;
  iso_status fl = iso__journal_flush(j);
  if (status == ISO_OK)
    status = fl;
  st->ran = atomic_load(&c->ran);
  st->done = iso__journal_count(j);
  st->failed = iso__journal_failures(j);
  st->unmet = iso__journal_unmet(j);
  st->ok = st->done - st->failed - st->unmet;
  report_progress(o, c, t0);
  if (status == ISO_OK && st->done < c->n) {
    st->interrupted = 1;
    status = iso__set_message(st->message, sizeof st->message, ISO_EINTERRUPTED,
                              "interrupted: %zu of %zu cases done", st->done, c->n);
  }
  int streamed = ordered_end(c, status == ISO_OK) == 0;
  if (status == ISO_OK && !streamed) {
    status = iso__journal_finish(j, c->s);
    if (status != ISO_OK) /* "cannot write DIR/results.csv: No space left on device" */
      iso__journal_error_message(j, st->message, sizeof st->message);
  } else if (!st->message[0] && status == ISO_EIO) {
    iso__journal_error_message(j, st->message, sizeof st->message);
  } else if (!st->message[0]) {
    iso__set_message(st->message, sizeof st->message, status, "%s", iso_strerror(status));
  }
  return status;
}

iso_status iso_sweep_run(const iso_sweep *s, const char *dir, const iso_sweep_run_options *o,
                         iso_sweep_run_stats *st_out)
{
  iso_sweep_run_stats st_local, *st = st_out ? st_out : &st_local;
  memset(st, 0, sizeof *st);
  if (!s || !dir || !*dir)
    return iso__set_message(st->message, sizeof st->message, ISO_EINVAL,
                            "no sweep or no directory");
  if (o && (o->jobs > MAX_JOBS || o->progress_interval < 0))
    return iso__set_message(st->message, sizeof st->message, ISO_EINVAL,
                            "jobs must be at most %d and the progress interval >= 0", MAX_JOBS);
  double t0 = iso__now_seconds();
  iso_journal *j = NULL;
  unsigned flags = (o && o->restart ? ISO_OUTDIR_RESTART : 0) |
                   (o && o->force ? ISO_OUTDIR_FORCE : 0);
  iso_status status = iso__journal_open(dir, s, flags, &j, st->message, sizeof st->message);
  if (status != ISO_OK)
    return status;
  size_t n = iso_sweep_case_count(s);
  st->total = n;
  st->resumed = iso__journal_count(j);
  size_t jobs = o && o->jobs ? o->jobs : online_cores();
  size_t left = n - st->resumed;
  if (jobs > left)
    jobs = left ? left : 1;

  run_ctx c = {.s = s, .j = j, .n = n, .stop = o ? o->stop : NULL,
               .one_at_a_time = iso_sweep_get_action(s) != ISO_SWEEP_MODES};
  /* Chunks of consecutive cases (whole batches) when there are many per
   * thread; one at a time when few, so slow cases still spread out. */
  c.chunk = n / (jobs * 64);
  c.chunk = c.chunk < 1 ? 1 : c.chunk > THREAD_BATCH ? THREAD_BATCH : c.chunk;
  atomic_init(&c.ord.on, 0);
  if (st->resumed == 0 && left > 0)
    ordered_start(&c);
  iso__journal_sync_elsewhere(j, left > 0);
  atomic_init(&c.next, 0);
  atomic_init(&c.ran, 0);
  atomic_init(&c.error, 0);
  pthread_t *tid = calloc(jobs, sizeof *tid);
  int have_mu = tid && pthread_mutex_init(&c.mu, NULL) == 0;
  if (!have_mu || pthread_cond_init(&c.cv, NULL) != 0) {
    if (have_mu)
      pthread_mutex_destroy(&c.mu);
    free(tid);
    ordered_end(&c, 0);
    iso__journal_close(j);
    return ISO_ENOMEM;
  }
  size_t started = left > 0 ? run_threads(&c, tid, jobs, o, t0) : 0;
  free(tid);
  pthread_cond_destroy(&c.cv);
  pthread_mutex_destroy(&c.mu);
  if (left > 0 && started == 0)
    atomic_store(&c.error, (int)ISO_ENOMEM);
  st->jobs = started;
  status = run_end(&c, (iso_status)atomic_load(&c.error), st, o, t0);
  iso__journal_close(j);
  st->wall_seconds = iso__now_seconds() - t0;
  st->cases_per_second = st->wall_seconds > 0 ? (double)st->ran / st->wall_seconds : 0;
  return status;
}
