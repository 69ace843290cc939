/*
 * sweep_journal.c - the journal that makes sweeps resumable (sweep_int.h):
 * DIR/journal, one line per finished case, and the results files written
 * from it.
 *
 * Lines come from the runners in batches (iso__journal_add: one mutex
 * acquisition per batch) and are written as whole lines with one write(2)
 * outside the mutex, JOURNAL_BATCH bytes or JOURNAL_BATCH_SECONDS old at a
 * time, and fdatasync()ed at most every JOURNAL_SYNC_SECONDS.  An
 * otherwise idle loop calls iso__journal_tick() a few times a second,
 * which writes lines that have waited too long and syncs, so the lines of
 * slow cases reach the disk within about half a second.  A kill loses at
 * most the lines not yet written; a power loss may also cut the last line,
 * which its FNV-1a check catches: opening the journal keeps the whole,
 * checked lines up to the first that is not and truncates the rest, and
 * those cases run again.  A case found twice (two runs that both ran it,
 * after the lock file was removed under them) is counted once.  The
 * results are written in case order from the journal when the last case is
 * in.
 *
 * The directory is opened through isolayout/outdir.h: its lock, its
 * manifest (what --restart removes) and every file written in it.
 */
#define _GNU_SOURCE /* MAP_POPULATE (Linux; guarded below) */
#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "isolayout/outdir.h"
#include "outdir_int.h"
#include "sweep_int.h"
#include "util_int.h"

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
};

/* The whole file, mapped read-only (its pages are the page cache's: a
 * journal just written is not copied).  NULL (errno set) on failure; *len
 * its size.  An empty file gives a pointer to a static empty string. */
static char *map_all(int fd, size_t *len)
{
  static const char empty[1];
  struct stat sb;
  if (fstat(fd, &sb) != 0)
    return NULL;
  *len = (size_t)sb.st_size;
  if (*len == 0)
    return (char *)empty; /* never written: the mapping is read-only */
#ifndef MAP_POPULATE
#define MAP_POPULATE 0
#endif
  void *p = mmap(NULL, *len, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
  return p == MAP_FAILED ? NULL : p;
}

static void unmap_all(char *p, size_t len)
{
  if (len)
    munmap(p, len);
}

/* The pieces of one journal line p[0..len) (len includes the '\n').
 * Returns 0 when the line is whole, its case is in range and, with check,
 * its FNV check matches (checked when a journal is opened; at the finish
 * every line is one that was checked then or written by this process). */
typedef struct jline {
  size_t index;
  int outcome;
  const char *csv, *json;
  size_t csv_len, json_len;
} jline;

static int parse_line(const char *p, size_t len, size_t n_cases, int check, jline *out)
{
  /* ... "\t" 16 hex "\n" at the end */
  if (len < 4 + 1 + 18 || p[len - 1] != '\n' || p[len - 18] != '\t')
    return -1;
  uint64_t want = 0;
  for (size_t k = len - 17; k < len - 1; k++) {
    char c = p[k];
    int v = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
    if (v < 0)
      return -1;
    want = want << 4 | (uint64_t)v;
  }
  size_t body = len - 18;
  if (check && iso__fnv1a(p, body) != want)
    return -1;
  size_t k = 0, idx = 0;
  if (k >= body || p[k] < '0' || p[k] > '9')
    return -1;
  while (k < body && p[k] >= '0' && p[k] <= '9') {
    if (idx > (SIZE_MAX - 9) / 10)
      return -1;
    idx = idx * 10 + (size_t)(p[k++] - '0');
  }
  if (k + 2 >= body || p[k] != '\t' || p[k + 1] < '0' || p[k + 1] > '2' || p[k + 2] != '\t')
    return -1;
  out->index = idx;
  out->outcome = p[k + 1] - '0';
  const char *csv = p + k + 3, *end = p + body;
  const char *tab = memchr(csv, '\t', (size_t)(end - csv));
  if (!tab || idx >= n_cases)
    return -1;
  out->csv = csv;
  out->csv_len = (size_t)(tab - csv);
  out->json = tab + 1;
  out->json_len = (size_t)(end - tab - 1);
  return 0;
}

/* DIR/sweep.id: what sweep the directory belongs to. */
static iso_status write_id(iso_outdir *od, uint64_t fp, size_t n)
{
  char text[128];
  int len = snprintf(text, sizeof text, "isolayout sweep\nfingerprint %016llx\ncases %zu\n",
                     (unsigned long long)fp, n);
  return iso_outdir_write(od, "sweep.id", text, (size_t)len);
}

/* 1: the id names this sweep; 0: another; -1: no readable id. */
static int check_id(iso_outdir *od, uint64_t fp, size_t n, unsigned long long *found)
{
  char *text = NULL;
  size_t len = 0;
  if (iso_outdir_read(od, "sweep.id", 256, &text, &len) != ISO_OK)
    return -1;
  unsigned long long got = 0;
  size_t cases = 0;
  int rc = sscanf(text, "isolayout sweep\nfingerprint %llx\ncases %zu", &got, &cases) == 2;
  free(text);
  if (!rc)
    return 0;
  *found = got;
  return got == (unsigned long long)fp && cases == n;
}

void iso__journal_close(iso_journal *j);

iso_status iso__journal_open(const char *dir, const iso_sweep *s, unsigned flags,
                             iso_journal **out, char *message, size_t message_size)
{
  if (message && message_size)
    message[0] = '\0';
  if (!dir || !*dir || !s || !out)
    return iso__set_message(message, message_size, ISO_EINVAL, "no output directory");
  *out = NULL;
  int restart = (flags & ISO_OUTDIR_RESTART) != 0;
  iso_outdir *od = NULL;
  iso_status refused = iso_outdir_open(dir, flags, &od, message, message_size);
  if (refused != ISO_OK)
    return refused;
  size_t n = iso_sweep_case_count(s);
  uint64_t fp = iso_sweep_fingerprint(s);
  unsigned long long found = 0;
  int id = check_id(od, fp, n, &found);
  if (!restart && id == 0)
    refused = iso__set_message(message, message_size, ISO_EINVAL,
                      "%s holds the cases of a different sweep (fingerprint %016llx, this "
                      "sweep %016llx); run with --restart to discard them, or give another "
                      "--out",
                      dir, found, (unsigned long long)fp);
  else if (!restart && id < 0 && iso_outdir_exists(od, "journal"))
    refused = iso__set_message(message, message_size, ISO_EINVAL,
                      "%s holds a journal but no sweep.id: not this sweep's; run with "
                      "--restart to discard it, or give another --out",
                      dir);
  int fresh = restart || id != 1; /* the journal starts empty */
  if (!refused && fresh && write_id(od, fp, n) != ISO_OK)
    refused = iso__set_message(message, message_size, ISO_EIO, "%s", iso_outdir_message(od));
  if (refused) {
    iso_outdir_close(od, 0, NULL, 0);
    return refused;
  }

  iso_journal *j = calloc(1, sizeof *j);
  if (!j) {
    iso_outdir_close(od, 0, NULL, 0);
    return ISO_ENOMEM;
  }
  j->od = od;
  j->fd = -1;
  snprintf(j->path, sizeof j->path, "%s/journal", dir);
  j->n = n;
  j->state = calloc(n ? n : 1, 1);
  if (!j->state || pthread_mutex_init(&j->mu, NULL) != 0) {
    iso__journal_close(j);
    return ISO_ENOMEM;
  }
  j->have_mu = 1;
  iso_status opened = iso_outdir_append(od, "journal", fresh, &j->fd);
  if (opened != ISO_OK) {
    iso__set_message(message, message_size, opened, "%s", iso_outdir_message(od));
    iso__journal_close(j);
    return opened;
  }

  /* The finished cases: every whole, checked line up to the first that is
   * not (cut short by a power loss), where the file is truncated.  Two
   * runs that both ran a case (after DIR/.lock was removed under the
   * first) leave two lines for it: the first counts, the second is kept
   * in the file and skipped. */
  size_t len = 0;
  char *buf = map_all(j->fd, &len);
  if (!buf) {
    iso_status st = iso__set_message(message, message_size, errno == ENOMEM ? ISO_ENOMEM : ISO_EIO,
                            "cannot read %s: %s", j->path, strerror(errno));
    iso__journal_close(j);
    return st;
  }
  size_t pos = 0;
  size_t count = 0, failures = 0, unmet = 0;
  while (pos < len) {
    const char *nl = memchr(buf + pos, '\n', len - pos);
    jline L;
    if (!nl || parse_line(buf + pos, (size_t)(nl - buf) + 1 - pos, n, 1, &L) != 0)
      break;
    pos = (size_t)(nl - buf) + 1;
    if (j->state[L.index])
      continue; /* a second run's line for the same case: the first counts */
    j->state[L.index] = (unsigned char)(1 + L.outcome);
    count++;
    failures += L.outcome == 2;
    unmet += L.outcome == 1;
  }
  unmap_all(buf, len);
  if (pos < len && (ftruncate(j->fd, (off_t)pos) != 0 || fsync(j->fd) != 0)) {
    iso_status st = iso__set_message(message, message_size, ISO_EIO, "cannot truncate %s: %s",
                            j->path, strerror(errno));
    iso__journal_close(j);
    return st;
  }
  atomic_store(&j->count, count);
  atomic_store(&j->failures, failures);
  atomic_store(&j->unmet, unmet);
  j->last_sync = iso__now_seconds();
  *out = j;
  return ISO_OK;
}

int iso__journal_done(const iso_journal *j, size_t i) { return i < j->n && j->state[i] != 0; }
size_t iso__journal_count(const iso_journal *j)
{
  return atomic_load(&((iso_journal *)j)->count);
}
size_t iso__journal_failures(const iso_journal *j)
{
  return atomic_load(&((iso_journal *)j)->failures);
}
size_t iso__journal_unmet(const iso_journal *j)
{
  return atomic_load(&((iso_journal *)j)->unmet);
}

/* Records a failed write or sync (caller holds the mutex): the first one
 * is the journal's error. */
static void journal_failed(iso_journal *j, int err)
{
  if (j->error != ISO_OK)
    return;
  j->error = ISO_EIO;
  j->error_errno = err;
}

void iso__journal_error_message(iso_journal *j, char *msg, size_t n)
{
  pthread_mutex_lock(&j->mu);
  int err = j->error != ISO_OK ? j->error_errno : 0;
  pthread_mutex_unlock(&j->mu);
  iso__set_message(msg, n, ISO_EIO, "cannot write %s: %s", j->path,
          err ? strerror(err) : "input/output error");
}

/* Writes the pending lines (caller holds the mutex; no append in flight:
 * the journal is flushed once the appending threads are done). */
static iso_status write_pending(iso_journal *j)
{
  if (j->pending_len == 0 || j->error)
    return j->error;
  if (iso__write_all(j->fd, j->pending, j->pending_len) != 0)
    journal_failed(j, errno);
  j->pending_len = 0;
  j->dirty = 1;
  return j->error;
}

/* The case index and outcome at the start of one of our lines (no check):
 * 0, or -1 when it is not a journal line of a case in range. */
static int line_head(const iso_journal *j, const char *line, size_t len, size_t *idx,
                     int *outcome)
{
  size_t k = 0, i = 0;
  while (k < len && k < 19 && line[k] >= '0' && line[k] <= '9') /* no overflow */
    i = i * 10 + (size_t)(line[k++] - '0');
  if (k == 0 || k + 2 >= len || line[k] != '\t' || line[k + 1] < '0' || line[k + 1] > '2' ||
      line[len - 1] != '\n' || i >= j->n)
    return -1;
  *idx = i;
  *outcome = line[k + 1] - '0';
  return 0;
}

/* A batch of whole lines taken out of the journal to be written with the
 * mutex released. */
typedef struct jbatch {
  char *p;
  size_t len, cap;
} jbatch;

/* Takes the pending lines out (caller holds the mutex) and carries on
 * with the spare buffer, so that other threads append while this one
 * writes. */
static jbatch take_pending(iso_journal *j)
{
  jbatch b = {j->pending, j->pending_len, j->pending_cap};
  j->pending = j->spare;
  j->pending_cap = j->spare_cap;
  j->pending_len = 0;
  j->spare = NULL;
  j->spare_cap = 0;
  return b;
}

/* fdatasync() outside the mutex; a failure is the journal's error (Linux
 * reports a lost writeback once only). */
static void journal_sync(iso_journal *j)
{
  if (fdatasync(j->fd) == 0)
    return;
  int err = errno;
  pthread_mutex_lock(&j->mu);
  journal_failed(j, err);
  pthread_mutex_unlock(&j->mu);
}

/* Writes a batch from take_pending() (mutex released), keeps its buffer as
 * the spare, and syncs when may_sync and the last sync is
 * JOURNAL_SYNC_SECONDS old.  Returns the journal's status. */
static iso_status write_batch(iso_journal *j, jbatch b, double now, int may_sync)
{
  int bad = iso__write_all(j->fd, b.p, b.len) != 0;
  int err = errno;
  int sync = 0;
  pthread_mutex_lock(&j->mu);
  if (bad)
    journal_failed(j, err);
  iso_status st = j->error;
  if (!j->spare) {
    j->spare = b.p;
    j->spare_cap = b.cap;
  } else
    free(b.p);
  j->dirty = 1;
  if (st == ISO_OK && may_sync && now - j->last_sync >= JOURNAL_SYNC_SECONDS) {
    sync = 1;
    j->dirty = 0;
    j->last_sync = now;
  }
  pthread_mutex_unlock(&j->mu);
  if (sync)
    journal_sync(j);
  return st;
}

/* Appends n whole lines text[0..len) of cases idx[], outcomes out[] under
 * one acquisition of the mutex; the batch that fills up (JOURNAL_BATCH
 * bytes, or its oldest line JOURNAL_BATCH_SECONDS old) is written after the
 * mutex is released. */
iso_status iso__journal_add(iso_journal *j, const char *text, size_t len, const size_t *idx,
                              const int *out, size_t n)
{
  double now = iso__now_seconds();
  jbatch batch = {NULL, 0, 0};
  pthread_mutex_lock(&j->mu);
  iso_status st = j->error;
  for (size_t k = 0; k < n && st == ISO_OK; k++)
    if (j->state[idx[k]])
      st = ISO_EINVAL; /* a case is never recorded twice */
  if (st == ISO_OK && j->pending_len + len > j->pending_cap) {
    size_t cap = j->pending_cap ? j->pending_cap : JOURNAL_BATCH + 4096;
    while (cap < j->pending_len + len)
      cap *= 2;
    char *q = realloc(j->pending, cap);
    if (!q)
      st = ISO_ENOMEM;
    else {
      j->pending = q;
      j->pending_cap = cap;
    }
  }
  if (st == ISO_OK) {
    if (j->pending_len == 0)
      j->pending_since = now;
    memcpy(j->pending + j->pending_len, text, len);
    j->pending_len += len;
    size_t failed = 0, unmet = 0;
    for (size_t k = 0; k < n; k++) {
      j->state[idx[k]] = (unsigned char)(1 + out[k]);
      failed += out[k] == 2;
      unmet += out[k] == 1;
    }
    atomic_fetch_add(&j->count, n);
    atomic_fetch_add(&j->failures, failed);
    atomic_fetch_add(&j->unmet, unmet);
    if (j->pending_len >= JOURNAL_BATCH || now - j->pending_since >= JOURNAL_BATCH_SECONDS)
      batch = take_pending(j);
  }
  int may_sync = !j->sync_elsewhere;
  pthread_mutex_unlock(&j->mu);
  return batch.p ? write_batch(j, batch, now, may_sync) : st;
}

iso_status iso__journal_append(iso_journal *j, const char *line, size_t len)
{
  size_t idx;
  int out;
  if (!j || !line || line_head(j, line, len, &idx, &out) != 0)
    return ISO_EINVAL;
  return iso__journal_add(j, line, len, &idx, &out, 1);
}

void iso__journal_tick(iso_journal *j)
{
  double now = iso__now_seconds();
  jbatch batch = {NULL, 0, 0};
  int sync = 0;
  pthread_mutex_lock(&j->mu);
  if (j->error == ISO_OK && j->pending_len > 0 &&
      now - j->pending_since >= JOURNAL_BATCH_SECONDS)
    batch = take_pending(j);
  else if (j->dirty && now - j->last_sync >= JOURNAL_SYNC_SECONDS) {
    sync = 1;
    j->dirty = 0;
    j->last_sync = now;
  }
  pthread_mutex_unlock(&j->mu);
  if (batch.p)
    write_batch(j, batch, now, 1);
  else if (sync)
    journal_sync(j);
}

/* Flushes and syncs; the status of every write so far. */
iso_status iso__journal_flush(iso_journal *j)
{
  pthread_mutex_lock(&j->mu);
  iso_status st = write_pending(j);
  if (st == ISO_OK && j->dirty && fdatasync(j->fd) != 0) {
    journal_failed(j, errno);
    st = j->error;
  }
  j->dirty = 0;
  pthread_mutex_unlock(&j->mu);
  return st;
}

/* One results file: n spans of the journal (one per case, in case order)
 * plus a newline each, written to DIR/name through a temporary file; head
 * (may be NULL) first. */
typedef struct results_file {
  const iso_journal *j;
  const char *name, *head, *base;
  const size_t *off, *len;
  iso_status status; /* OUT */
} results_file;

static iso_status write_results(const iso_journal *j, const char *name, const char *head,
                                const char *base, const size_t *off, const size_t *len)
{
  iso_outfile *of;
  iso_status st = iso_outdir_begin(j->od, name, &of);
  if (st != ISO_OK)
    return st;
  FILE *f = iso_outfile_stream(of);
  static const size_t bufsize = (size_t)1 << 20;
  char *iobuf = malloc(bufsize);
  if (iobuf)
    setvbuf(f, iobuf, _IOFBF, bufsize);
  if (head) {
    fputs(head, f);
    fputc('\n', f);
  }
  for (size_t i = 0; i < j->n; i++) {
    fwrite(base + off[i], 1, len[i], f);
    fputc('\n', f);
  }
  st = iso_outfile_end(of, 1);
  free(iobuf);
  return st;
}

static void *write_results_thread(void *arg)
{
  results_file *r = arg;
  r->status = write_results(r->j, r->name, r->head, r->base, r->off, r->len);
  return NULL;
}

iso_status iso__journal_finish(iso_journal *j, const iso_sweep *s)
{
  if (!j || !s)
    return ISO_EINVAL;
  iso_status st = iso__journal_flush(j);
  if (st != ISO_OK)
    return st;
  if (iso__journal_count(j) != j->n)
    return ISO_EINVAL;
  struct stat sb;
  if (fstat(j->fd, &sb) != 0)
    return ISO_EIO;
  size_t size = (size_t)sb.st_size;
  size_t *off = calloc((j->n ? j->n : 1) * 4, sizeof *off);
  if (!off)
    return ISO_ENOMEM;
  size_t *csv_off = off, *csv_len = off + j->n, *json_off = off + 2 * j->n,
         *json_len = off + 3 * j->n;
  size_t mapped = 0;
  char *map = map_all(j->fd, &mapped);
  if (!map || mapped != size) {
    if (map)
      unmap_all(map, mapped);
    free(off);
    return ISO_EIO;
  }
  /* Each case's line, in case order (the journal holds them in the order
   * they finished). */
  unsigned char *seen = calloc(j->n ? j->n : 1, 1);
  size_t found = 0, pos = 0;
  st = seen ? ISO_OK : ISO_ENOMEM;
  while (st == ISO_OK && pos < size) {
    const char *nl = memchr(map + pos, '\n', size - pos);
    jline L;
    if (!nl || parse_line(map + pos, (size_t)(nl - map) + 1 - pos, j->n, 0, &L) != 0) {
      st = ISO_EIO; /* the file changed under us */
      break;
    }
    if (seen[L.index]) { /* a duplicate (see iso__journal_open): the first counts */
      pos = (size_t)(nl - map) + 1;
      continue;
    }
    seen[L.index] = 1;
    found++;
    csv_off[L.index] = (size_t)(L.csv - map);
    csv_len[L.index] = L.csv_len;
    json_off[L.index] = (size_t)(L.json - map);
    json_len[L.index] = L.json_len;
    pos = (size_t)(nl - map) + 1;
  }
  if (st == ISO_OK && found != j->n)
    st = ISO_EIO;
  /* The two files at once: each is mostly copying and its fsync. */
  char *head = st == ISO_OK ? iso__sweep_csv_header(s) : NULL;
  if (st == ISO_OK && !head)
    st = ISO_ENOMEM;
  if (st == ISO_OK) {
    results_file jr = {j, "results.jsonl", NULL, map, json_off, json_len, ISO_OK};
    pthread_t t;
    int threaded = pthread_create(&t, NULL, write_results_thread, &jr) == 0;
    st = write_results(j, "results.csv", head, map, csv_off, csv_len);
    if (threaded)
      pthread_join(t, NULL);
    else
      write_results_thread(&jr);
    if (st == ISO_OK)
      st = jr.status;
  }
  unmap_all(map, size);
  free(head);
  free(seen);
  free(off);
  return st;
}

void iso__journal_close(iso_journal *j)
{
  if (!j)
    return;
  if (j->have_mu && j->fd >= 0)
    iso__journal_flush(j);
  if (j->fd >= 0)
    close(j->fd);
  iso_outdir_close(j->od, 1, NULL, 0); /* syncs and releases the directory */
  if (j->have_mu)
    pthread_mutex_destroy(&j->mu);
  free(j->pending);
  free(j->spare);
  free(j->state);
  free(j);
}


iso_outdir *iso__journal_outdir(iso_journal *j) { return j ? j->od : NULL; }

void iso__journal_sync_elsewhere(iso_journal *j, int on)
{
  pthread_mutex_lock(&j->mu);
  j->sync_elsewhere = on;
  pthread_mutex_unlock(&j->mu);
}
