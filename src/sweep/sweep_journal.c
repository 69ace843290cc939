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
 * in (sweep_results.c; a fresh run streams them as it goes, sweep_run.c).
 *
 * Neither needs the journal in memory: opening it reads it JOURNAL_READ
 * bytes at a time (a line may span two reads, or be longer than the
 * buffer) and notes where each case's line is (16 bytes per case), which
 * the finish (sweep_results.c) reads the lines back by.
 *
 * The directory is opened through isolayout/outdir.h: its lock, its
 * manifest (what --restart removes) and every file written in it.
 */
#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "isolayout/outdir.h"
#include "isolayout/sweep_run.h"
#include "outdir_int.h"
#include "rng_int.h"
#include "sweep_int.h"
#include "sweep_journal_int.h"
#include "util_int.h"

/* ---- reading the journal -------------------------------------------------- */


/* The checks of one journal line "<i>\t<outcome>\t<csv>\t<json>\t<check>\n",
 * fed its body (everything before the last tab) in pieces, then given its
 * tail.  A line is good when its body starts with decimal digits (no
 * overflow), a tab, an outcome 0..2 and a tab, holds one more tab (between
 * the CSV row and the JSON object), its case is in range, its tail is a
 * tab, 16 lowercase hex digits and the newline, and, with hash, those
 * digits are the FNV-1a 64 of the body (checked when a journal is opened;
 * at the finish every line is one that was checked then or written by this
 * process). */
typedef enum jstate { J_FIRST, J_DIGITS, J_OUTCOME, J_TAB, J_CSV, J_JSON, J_BAD } jstate;

typedef struct jcheck {
  jstate state;
  size_t index;  /* the case */
  int outcome;
  int hash;      /* check the FNV */
  uint64_t h;    /* FNV-1a 64 of the body so far */
  size_t len;    /* bytes of the body so far */
} jcheck;

static void check_begin(jcheck *c, int hash)
{
  memset(c, 0, sizeof *c);
  c->state = J_FIRST;
  c->hash = hash;
  c->h = ISO__FNV_OFFSET;
}

static void check_body(jcheck *c, const char *p, size_t n)
{
  if (c->hash)
    c->h = iso__fnv1a_more(c->h, p, n);
  c->len += n;
  size_t k = 0;
  while (k < n && c->state < J_CSV) { /* the head, a byte at a time */
    char ch = p[k++];
    switch (c->state) {
    case J_FIRST:
    case J_DIGITS:
      if (ch >= '0' && ch <= '9') {
        if (c->index > (SIZE_MAX - 9) / 10) {
          c->state = J_BAD;
          break;
        }
        c->index = c->index * 10 + (size_t)(ch - '0');
        c->state = J_DIGITS;
      } else
        c->state = c->state == J_DIGITS && ch == '\t' ? J_OUTCOME : J_BAD;
      break;
    case J_OUTCOME:
      c->outcome = ch - '0';
      c->state = ch >= '0' && ch <= '2' ? J_TAB : J_BAD;
      break;
    default: /* J_TAB */
      c->state = ch == '\t' ? J_CSV : J_BAD;
      break;
    }
  }
  if (c->state == J_CSV && k < n && memchr(p + k, '\t', n - k))
    c->state = J_JSON;
}

/* 0 when the line whose body was fed and whose tail is t[LINE_TAIL] is
 * good, else -1. */
static int check_end(const jcheck *c, const char *t, size_t n_cases)
{
  if (c->state != J_JSON || c->index >= n_cases || t[0] != '\t' || t[LINE_TAIL - 1] != '\n')
    return -1;
  uint64_t want = 0;
  for (int k = 1; k < LINE_TAIL - 1; k++) {
    char ch = t[k];
    int v = ch >= '0' && ch <= '9' ? ch - '0' : ch >= 'a' && ch <= 'f' ? ch - 'a' + 10 : -1;
    if (v < 0)
      return -1;
    want = want << 4 | (uint64_t)v;
  }
  return c->hash && c->h != want ? -1 : 0;
}

/* Reads fd from byte from to its end, JOURNAL_READ bytes at a time, and
 * calls fn for each line up to the first that is not good (jcheck; a last
 * line cut short is not).  OUT: *good_end, where that line starts (the
 * end of the file when every line is good).  Returns 0; 1 when it stopped
 * at a line that is not good; -1 (errno set) when reading failed. */
int iso__journal_scan(int fd, uint64_t from, size_t n_cases, int hash, line_fn fn, void *ctx,
                      uint64_t *good_end)
{
  *good_end = from;
  char *buf = malloc(JOURNAL_READ);
  if (!buf) {
    errno = ENOMEM;
    return -1;
  }
  /* buf[0, have) holds the file from byte base; the current line starts at
   * buf[start] (a long line: its first c.len bytes were checked already and
   * dropped); its newline is not in buf[start, scan). */
  uint64_t base = from, line_off = from;
  size_t have = 0, start = 0, scan = 0;
  jcheck c;
  check_begin(&c, hash);
  int rc = 0;
  for (;;) {
    const char *nl = scan < have ? memchr(buf + scan, '\n', have - scan) : NULL;
    if (nl) {
      size_t end = (size_t)(nl - buf) + 1, seg = end - start;
      if (seg < LINE_TAIL) { /* only a short line: a long one keeps its last bytes */
        rc = 1;
        break;
      }
      check_body(&c, buf + start, seg - LINE_TAIL);
      if (check_end(&c, buf + end - LINE_TAIL, n_cases) != 0) {
        rc = 1;
        break;
      }
      fn(ctx, line_off, c.len + LINE_TAIL, c.index, c.outcome);
      line_off = base + end;
      start = scan = end;
      check_begin(&c, hash);
      continue;
    }
    /* No newline in what was read: make room, then read on. */
    if (start > 0) {
      memmove(buf, buf + start, have - start);
      base += start;
      have -= start;
      start = 0;
    }
    if (have == JOURNAL_READ) {
      /* A line longer than the buffer: check all of it but the last
       * LINE_TAIL bytes, which may be its tail, and keep those. */
      check_body(&c, buf, have - LINE_TAIL);
      memmove(buf, buf + have - LINE_TAIL, LINE_TAIL);
      base += have - LINE_TAIL;
      have = LINE_TAIL;
      if (c.state == J_BAD) {
        rc = 1;
        break;
      }
    }
    scan = have;
    ssize_t r = pread(fd, buf + have, JOURNAL_READ - have, (off_t)(base + have));
    if (r < 0 && errno == EINTR)
      continue;
    if (r < 0) {
      rc = -1;
      break;
    }
    if (r == 0) {
      rc = have > start || c.len > 0; /* a last line cut short */
      break;
    }
    have += (size_t)r;
  }
  int err = errno;
  *good_end = line_off;
  free(buf);
  errno = err;
  return rc;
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

/* The line_off and line_len arrays, none located yet.  0 or -1. */
int iso__journal_locate_alloc(iso_journal *j)
{
  j->line_off = calloc(j->n ? j->n : 1, sizeof *j->line_off);
  j->line_len = calloc(j->n ? j->n : 1, sizeof *j->line_len);
  j->located = 0;
  j->located_end = 0;
  return j->line_off && j->line_len ? 0 : -1;
}

/* The outcomes counted while the journal is opened. */
typedef struct open_counts {
  iso_journal *j;
  size_t failures, unmet; /* the count is j->located */
} open_counts;

/* A good line found when the journal is opened: its case is finished,
 * unless an earlier line recorded it (the first counts), and where its
 * line is is kept for the finish. */
static void count_line(void *ctx, uint64_t off, size_t len, size_t index, int outcome)
{
  open_counts *oc = ctx;
  iso_journal *j = oc->j;
  if (j->state[index])
    return; /* a second run's line for the same case */
  j->state[index] = (unsigned char)(1 + outcome);
  j->line_off[index] = off;
  j->line_len[index] = len;
  j->located++;
  oc->failures += outcome == 2;
  oc->unmet += outcome == 1;
}

/* The directory, checked to hold this sweep's cases or none (sweep.id
 * written when the journal starts empty).  ISO_OK with *od and *fresh. */
static iso_status open_dir(const char *dir, const iso_sweep *s, unsigned flags, iso_outdir **od,
                           int *fresh, char *message, size_t message_size)
{
  int restart = (flags & ISO_OUTDIR_RESTART) != 0;
  iso_status refused = iso_outdir_open(dir, flags, od, message, message_size);
  if (refused != ISO_OK)
    return refused;
  size_t n = iso_sweep_case_count(s);
  uint64_t fp = iso_sweep_fingerprint(s);
  unsigned long long found = 0;
  int id = check_id(*od, fp, n, &found);
  if (!restart && id == 0)
    refused = iso__set_message(message, message_size, ISO_EINVAL,
                               "%s holds the cases of a different sweep (fingerprint %016llx, "
                               "this sweep %016llx); run with --restart to discard them, or "
                               "give another --out",
                               dir, found, (unsigned long long)fp);
  else if (!restart && id < 0 && iso_outdir_exists(*od, "journal"))
    refused = iso__set_message(message, message_size, ISO_EINVAL,
                               "%s holds a journal but no sweep.id: not this sweep's; run with "
                               "--restart to discard it, or give another --out",
                               dir);
  *fresh = restart || id != 1; /* the journal starts empty */
  iso_status ws = ISO_OK;
  if (!refused && *fresh && (ws = write_id(*od, fp, n)) != ISO_OK)
    refused = iso__set_message(message, message_size, ws, "%s", iso_outdir_message(*od));
  if (refused) {
    iso_outdir_close(*od, 0, NULL, 0);
    *od = NULL;
  }
  return refused;
}

/* The finished cases: every whole, checked line up to the first that is
 * not (cut short by a power loss), where the file is truncated.  Two runs
 * that both ran a case (after DIR/.lock was removed under the first) leave
 * two lines for it: the first counts, the second is kept in the file and
 * skipped. */
static iso_status read_finished(iso_journal *j, char *message, size_t message_size)
{
  struct stat sb;
  if (fstat(j->fd, &sb) != 0)
    return iso__set_message(message, message_size, ISO_EIO, "cannot read %s: %s", j->path,
                            strerror(errno));
  if (sb.st_size > 0 && iso__journal_locate_alloc(j) != 0)
    return iso__set_message(message, message_size, ISO_ENOMEM, "out of memory");
  uint64_t good_end = 0;
  open_counts oc = {j, 0, 0};
  int scanned = sb.st_size > 0 ? iso__journal_scan(j->fd, 0, j->n, 1, count_line, &oc, &good_end) : 0;
  if (scanned < 0)
    return iso__set_message(message, message_size, errno == ENOMEM ? ISO_ENOMEM : ISO_EIO,
                            "cannot read %s: %s", j->path, strerror(errno));
  if (scanned > 0 && (ftruncate(j->fd, (off_t)good_end) != 0 || fsync(j->fd) != 0))
    return iso__set_message(message, message_size, ISO_EIO, "cannot truncate %s: %s", j->path,
                            strerror(errno));
  atomic_store(&j->count, j->located);
  atomic_store(&j->failures, oc.failures);
  atomic_store(&j->unmet, oc.unmet);
  j->located_end = good_end;
  return ISO_OK;
}

iso_status iso__journal_open(const char *dir, const iso_sweep *s, unsigned flags,
                             iso_journal **out, char *message, size_t message_size)
{
  if (message && message_size)
    message[0] = '\0';
  if (!dir || !*dir || !s || !out)
    return iso__set_message(message, message_size, ISO_EINVAL, "no output directory");
  *out = NULL;
  iso_outdir *od = NULL;
  int fresh = 0;
  iso_status st = open_dir(dir, s, flags, &od, &fresh, message, message_size);
  if (st != ISO_OK)
    return st;
  iso_journal *j = calloc(1, sizeof *j);
  if (!j) {
    iso_outdir_close(od, 0, NULL, 0);
    return ISO_ENOMEM;
  }
  j->od = od;
  j->fd = -1;
  snprintf(j->path, sizeof j->path, "%s/journal", dir);
  j->n = iso_sweep_case_count(s);
  j->state = calloc(j->n ? j->n : 1, 1);
  if (!j->state || pthread_mutex_init(&j->mu, NULL) != 0) {
    iso__journal_close(j);
    return ISO_ENOMEM;
  }
  j->have_mu = 1;
  st = iso_outdir_append(od, "journal", fresh, &j->fd);
  if (st != ISO_OK)
    iso__set_message(message, message_size, st, "%s", iso_outdir_message(od));
  else
    st = read_finished(j, message, message_size);
  if (st != ISO_OK) {
    iso__journal_close(j);
    return st;
  }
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
  int failed = j->error != ISO_OK, err = failed ? j->error_errno : 0;
  pthread_mutex_unlock(&j->mu);
  if (!failed && j->finish_msg[0])
    iso__set_message(msg, n, ISO_EIO, "%s", j->finish_msg);
  else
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
  free(j->line_off);
  free(j->line_len);
  free(j);
}


iso_outdir *iso__journal_outdir(iso_journal *j) { return j ? j->od : NULL; }

void iso__journal_sync_elsewhere(iso_journal *j, int on)
{
  pthread_mutex_lock(&j->mu);
  j->sync_elsewhere = on;
  pthread_mutex_unlock(&j->mu);
}
