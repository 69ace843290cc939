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
 * in (a resumed run; a fresh one streams them as it goes, sweep_run.c).
 *
 * Neither needs the journal in memory: opening it reads it JOURNAL_READ
 * bytes at a time (a line may span two reads, or be longer than the
 * buffer) and notes where each case's line is (16 bytes per case); the
 * finish looks for the lines appended since, then two threads write
 * results.csv and results.jsonl, each reading the lines in case order
 * through its own JOURNAL_READ window (pread; the lines are nearly in case
 * order, so a window serves many).
 *
 * The estimate of what a run writes (iso_sweep_estimate()) is here too: it
 * knows the journal line and the results' rows.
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
  uint64_t *line_off;  /* [n] where each finished case's line is in the file, */
  size_t *line_len;    /* [n] and its length (0: not found yet); NULL until needed */
  size_t located;      /* cases with a line_len */
  uint64_t located_end; /* the lines before this offset are located */
  char finish_msg[ISO_OUTDIR_PATH_MAX + 256]; /* why iso__journal_finish() failed ("" until then) */
};

/* ---- reading the journal -------------------------------------------------- */

/* The journal is read JOURNAL_READ bytes at a time, when it is opened (its
 * lines checked) and when the results are written from it (in case order,
 * through a window), so neither needs the whole file in memory: a line may
 * span two reads, or be longer than the buffer (a tolerance study of a
 * large layout has megabytes per case). */
#define JOURNAL_READ ((size_t)1 << 20)
#define LINE_TAIL 18 /* "\t", 16 hex digits, "\n" */

static uint64_t fnv_more(uint64_t h, const char *p, size_t n)
{
  for (size_t i = 0; i < n; i++) {
    h ^= (unsigned char)p[i];
    h *= 0x100000001b3ULL;
  }
  return h;
}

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
  c->h = 0xcbf29ce484222325ULL;
}

static void check_body(jcheck *c, const char *p, size_t n)
{
  if (c->hash)
    c->h = fnv_more(c->h, p, n);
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

/* What a scan calls for each good line: where it is in the file (offset,
 * length with its newline), its case and outcome. */
typedef void (*line_fn)(void *ctx, uint64_t off, size_t len, size_t index, int outcome);

/* Reads fd from byte from to its end, JOURNAL_READ bytes at a time, and
 * calls fn for each line up to the first that is not good (jcheck; a last
 * line cut short is not).  OUT: *good_end, where that line starts (the
 * end of the file when every line is good).  Returns 0; 1 when it stopped
 * at a line that is not good; -1 (errno set) when reading failed. */
static int scan_lines(int fd, uint64_t from, size_t n_cases, int hash, line_fn fn, void *ctx,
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
static int locate_alloc(iso_journal *j)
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
  iso_status ws = ISO_OK;
  if (!refused && fresh && (ws = write_id(od, fp, n)) != ISO_OK)
    refused = iso__set_message(message, message_size, ws, "%s", iso_outdir_message(od));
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
  struct stat sb;
  if (fstat(j->fd, &sb) != 0) {
    iso_status st = iso__set_message(message, message_size, ISO_EIO, "cannot read %s: %s",
                                     j->path, strerror(errno));
    iso__journal_close(j);
    return st;
  }
  if (sb.st_size > 0 && locate_alloc(j) != 0) {
    iso__journal_close(j);
    return iso__set_message(message, message_size, ISO_ENOMEM, "out of memory");
  }
  uint64_t good_end = 0;
  open_counts oc = {j, 0, 0};
  int scanned = sb.st_size > 0 ? scan_lines(j->fd, 0, n, 1, count_line, &oc, &good_end) : 0;
  if (scanned < 0) {
    iso_status st = iso__set_message(message, message_size, errno == ENOMEM ? ISO_ENOMEM : ISO_EIO,
                            "cannot read %s: %s", j->path, strerror(errno));
    iso__journal_close(j);
    return st;
  }
  if (scanned > 0 && (ftruncate(j->fd, (off_t)good_end) != 0 || fsync(j->fd) != 0)) {
    iso_status st = iso__set_message(message, message_size, ISO_EIO, "cannot truncate %s: %s",
                            j->path, strerror(errno));
    iso__journal_close(j);
    return st;
  }
  atomic_store(&j->count, j->located);
  atomic_store(&j->failures, oc.failures);
  atomic_store(&j->unmet, oc.unmet);
  j->located_end = good_end;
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

/* ---- the results, from the journal ------------------------------------------ */

/* A line appended since the journal was opened, found at the finish. */
static void locate_line(void *ctx, uint64_t off, size_t len, size_t index, int outcome)
{
  iso_journal *j = ctx;
  (void)outcome;
  if (j->line_len[index])
    return; /* a duplicate (see iso__journal_open): the first counts */
  j->line_off[index] = off;
  j->line_len[index] = len;
  j->located++;
}

/* A JOURNAL_READ window on the journal, read with pread(). */
typedef struct jwindow {
  int fd;
  char *buf;   /* [JOURNAL_READ] */
  uint64_t at; /* file offset of buf[0] */
  size_t have; /* bytes in buf */
} jwindow;

/* Bytes [off, off + n) of the journal (n <= JOURNAL_READ) through the
 * window, which is read anew when they are not in it: from off, or a
 * little before it for a step back (the lines of two threads' batches
 * interleave, so case order steps back a batch now and then).  NULL with
 * errno set on a read error, errno 0 when the file is shorter. */
static const char *window_get(jwindow *w, uint64_t off, size_t n)
{
  if (off >= w->at && off - w->at + n <= w->have)
    return w->buf + (off - w->at);
  uint64_t back = off < w->at ? JOURNAL_READ / 8 : 0;
  if (back > off)
    back = off;
  if (n > JOURNAL_READ - back)
    back = 0;
  w->at = off - back;
  w->have = 0;
  while (w->have < JOURNAL_READ) {
    ssize_t r = pread(w->fd, w->buf + w->have, JOURNAL_READ - w->have,
                      (off_t)(w->at + w->have));
    if (r < 0 && errno == EINTR)
      continue;
    if (r < 0)
      return NULL;
    if (r == 0)
      break;
    w->have += (size_t)r;
  }
  if (back + n > w->have) {
    errno = 0;
    return NULL;
  }
  return w->buf + back;
}

/* One results file, written from the journal by its own thread: part 0
 * the CSV row of each line, 1 its JSON object, each with a newline, in
 * case order; head (may be NULL) first.  The caller opened of and ends it
 * (iso_outfile_end), after the thread has written and synced it. */
typedef struct results_file {
  const iso_journal *j;
  int part;
  const char *head;
  iso_outfile *of;
  char *iobuf;   /* of's stream buffer: freed once of is ended */
  int read_err;  /* OUT: reading the journal failed (errno, or -1: it changed) */
  int write_err; /* OUT: writing or syncing of failed (errno, or -1) */
} results_file;

/* Copies the part of the line at off, len (a good line) to f through w,
 * in pieces of at most JOURNAL_READ bytes.  0, or -1 with r's error set. */
static int copy_part(results_file *r, jwindow *w, FILE *f, uint64_t off, size_t len)
{
  size_t body = len - LINE_TAIL; /* the JSON ends at the last tab */
  int tabs = 0;                  /* the head has two, the CSV row ends at the third */
  for (size_t done = 0; done < body;) {
    size_t n = body - done < JOURNAL_READ ? body - done : JOURNAL_READ;
    const char *p = window_get(w, off + done, n);
    if (!p) {
      r->read_err = errno ? errno : -1;
      return -1;
    }
    size_t k = 0;
    while (k < n && tabs < 3) {
      const char *t = memchr(p + k, '\t', n - k);
      size_t upto = t ? (size_t)(t - p) : n;
      if (tabs == 2 && r->part == 0 && fwrite(p + k, 1, upto - k, f) != upto - k)
        goto write_failed;
      k = t ? upto + 1 : n;
      tabs += t != NULL;
    }
    if (k < n && r->part == 1 && fwrite(p + k, 1, n - k, f) != n - k)
      goto write_failed;
    done += n;
    if (tabs == 3 && r->part == 0)
      break; /* the rest is the JSON object */
  }
  if (tabs < 3) {
    r->read_err = -1; /* not the line it was */
    return -1;
  }
  if (fputc('\n', f) == EOF)
    goto write_failed;
  return 0;
write_failed:
  r->write_err = errno ? errno : -1;
  return -1;
}

static void *write_results(void *arg)
{
  results_file *r = arg;
  const iso_journal *j = r->j;
  FILE *f = iso_outfile_stream(r->of);
  jwindow w = {j->fd, malloc(JOURNAL_READ), 0, 0};
  if (!w.buf || !f) {
    r->write_err = ENOMEM;
    free(w.buf);
    return NULL;
  }
  if ((r->iobuf = malloc(JOURNAL_READ)))
    setvbuf(f, r->iobuf, _IOFBF, JOURNAL_READ);
  errno = 0;
  if (r->head && (fputs(r->head, f) == EOF || fputc('\n', f) == EOF))
    r->write_err = errno ? errno : -1;
  for (size_t i = 0; i < j->n && !r->write_err; i++)
    if (copy_part(r, &w, f, j->line_off[i], j->line_len[i]) != 0)
      break;
  /* Written and synced here, so that the two files' syncs overlap; the
   * caller's iso_outfile_end() then has nothing left to wait for. */
  errno = 0;
  if (!r->write_err && !r->read_err &&
      (fflush(f) != 0 || fdatasync(iso_outfile_fd(r->of)) != 0))
    r->write_err = errno ? errno : -1;
  free(w.buf);
  return NULL;
}

/* The finish's failure as a sentence, into j->finish_msg (the first one
 * stays); returns st. */
static iso_status finish_failed(iso_journal *j, iso_status st, const char *fmt, ...)
    ISO_PRINTF(3, 4);
static iso_status finish_failed(iso_journal *j, iso_status st, const char *fmt, ...)
{
  if (j->finish_msg[0])
    return st;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(j->finish_msg, sizeof j->finish_msg, fmt, ap);
  va_end(ap);
  return st;
}

static const char *err_text(int err) { return err > 0 ? strerror(err) : "input/output error"; }

/* Ends r's file (kept when every step went well) and says why not. */
static iso_status end_results(iso_journal *j, results_file *r, const char *name, int keep)
{
  const char *dir = iso_outdir_path(j->od);
  if (r->read_err) {
    iso_outfile_end(r->of, 0);
    return r->read_err > 0 ? finish_failed(j, ISO_EIO, "cannot read %s: %s", j->path,
                                           strerror(r->read_err))
                           : finish_failed(j, ISO_EIO, "%s changed while the results were "
                                                       "written from it", j->path);
  }
  if (r->write_err) {
    iso_outfile_end(r->of, 0);
    return r->write_err == ENOMEM ? finish_failed(j, ISO_ENOMEM, "out of memory writing %s/%s",
                                                  dir, name)
                                  : finish_failed(j, ISO_EIO, "cannot write %s/%s: %s", dir,
                                                  name, err_text(r->write_err));
  }
  iso_status st = iso_outfile_end(r->of, keep);
  if (keep && st != ISO_OK)
    finish_failed(j, st, "%s", iso_outdir_message(j->od));
  return keep ? st : ISO_OK;
}

iso_status iso__journal_finish(iso_journal *j, const iso_sweep *s)
{
  if (!j || !s)
    return ISO_EINVAL;
  j->finish_msg[0] = '\0';
  iso_status st = iso__journal_flush(j);
  if (st != ISO_OK)
    return st;
  if (iso__journal_count(j) != j->n)
    return finish_failed(j, ISO_EINVAL, "%s: %zu of %zu cases are finished", j->path,
                         iso__journal_count(j), j->n);
  /* Where each case's line is (the journal holds them in the order they
   * finished): the lines found when the journal was opened are located,
   * those this run appended are looked for now.  Then the two files at
   * once, each read in case order. */
  char *head = iso__sweep_csv_header(s);
  if (!head || (!j->line_len && locate_alloc(j) != 0)) {
    st = finish_failed(j, ISO_ENOMEM, "out of memory writing the results in %s",
                       iso_outdir_path(j->od));
    goto done;
  }
  uint64_t good_end = 0;
  int scanned = scan_lines(j->fd, j->located_end, j->n, 0, locate_line, j, &good_end);
  if (scanned < 0) {
    st = errno == ENOMEM ? finish_failed(j, ISO_ENOMEM, "out of memory reading %s", j->path)
                         : finish_failed(j, ISO_EIO, "cannot read %s: %s", j->path,
                                         strerror(errno));
    goto done;
  }
  j->located_end = good_end;
  /* Every case located: what follows (a line another run is writing,
   * after DIR/.lock was removed under this one) is not needed. */
  if (j->located != j->n) {
    st = finish_failed(j, ISO_EIO, "%s changed while the results were written from it",
                       j->path);
    goto done;
  }
  results_file r[2] = {{j, 0, head, NULL, NULL, 0, 0}, {j, 1, NULL, NULL, NULL, 0, 0}};
  static const char *const names[2] = {"results.csv", "results.jsonl"};
  for (int k = 0; k < 2 && st == ISO_OK; k++)
    if ((st = iso_outdir_begin(j->od, names[k], &r[k].of)) != ISO_OK)
      finish_failed(j, st, "%s", iso_outdir_message(j->od));
  if (st == ISO_OK) {
    pthread_t t;
    int threaded = pthread_create(&t, NULL, write_results, &r[1]) == 0;
    write_results(&r[0]);
    if (threaded)
      pthread_join(t, NULL);
    else
      write_results(&r[1]);
  }
  /* Both ended, kept only when both were written (a failure drops the
   * other file too); the first failure is told. */
  int keep = st == ISO_OK;
  for (int k = 0; k < 2; k++)
    keep = keep && !r[k].read_err && !r[k].write_err;
  for (int k = 0; k < 2; k++) {
    if (!r[k].of)
      continue;
    iso_status e = end_results(j, &r[k], names[k], keep && st == ISO_OK);
    if (st == ISO_OK && e != ISO_OK)
      st = e;
  }
  free(r[0].iobuf);
  free(r[1].iobuf);
done:
  free(head);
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

/* ---- the size of a run (iso_sweep_estimate(), isolayout/sweep_run.h) ------------ */

/* Every number is taken to be ISO_SWEEP_VALUE_WIDTH bytes wide; the text
 * around the numbers (names, keys, punctuation) is counted exactly as
 * sweep_run.c writes it, for a case that misses its first goal (the
 * reason "goals not met: 1 KIND"), or an ok one without goals. */
#define LIT(s) (sizeof(s) - 1)

/* Bytes of a JSON string of s as the rows write it: quoted, '"' and '\\'
 * escaped, control bytes turned into spaces. */
static uint64_t json_text_len(const char *s)
{
  uint64_t n = 2;
  for (; *s; s++)
    n += 1 + (*s == '"' || *s == '\\');
  return n;
}

/* ", \"name\": " */
static uint64_t json_key_len(const char *s) { return LIT(", ") + json_text_len(s) + LIT(": "); }

static uint64_t digits(uint64_t v)
{
  uint64_t n = 1;
  while (v >= 10) {
    v /= 10;
    n++;
  }
  return n;
}

/* The digits of 0, 1, ..., n - 1 together. */
static uint64_t index_digits(uint64_t n)
{
  uint64_t total = 0, lo = 0, hi = 10, d = 1;
  while (lo < n) {
    uint64_t top = hi < n ? hi : n;
    total += (top - lo) * d;
    if (hi > UINT64_MAX / 10)
      break;
    lo = hi;
    hi *= 10;
    d++;
  }
  return total;
}

static uint64_t add_sat(uint64_t a, uint64_t b) { return a > UINT64_MAX - b ? UINT64_MAX : a + b; }
static uint64_t mul_sat(uint64_t a, uint64_t b)
{
  return a && b > UINT64_MAX / a ? UINT64_MAX : a * b;
}

iso_status iso_sweep_estimate(const iso_sweep *s, iso_sweep_size *out)
{
  if (!s || !out)
    return ISO_EINVAL;
  memset(out, 0, sizeof *out);
  const uint64_t W = ISO_SWEEP_VALUE_WIDTH;
  const iso_problem *p = iso_sweep_base(s);
  const iso_design *d = iso_problem_design(p);
  iso_sweep_action act = iso_sweep_get_action(s);
  unsigned outputs = iso__sweep_outputs(s);
  size_t n_col = iso_sweep_column_count(s);
  size_t n_goals = d ? iso_design_goal_count(d) : 0;
  /* case (digits counted below), outcome, reason */
  const char *outcome = n_goals ? "unmet" : "ok";
  char reason[64] = "";
  if (n_goals)
    snprintf(reason, sizeof reason, "goals not met: 1 %s",
             iso_goal_kind_name(iso_design_goal(d, 0)->kind));
  uint64_t csv = LIT(",") + strlen(outcome) + LIT(",") + strlen(reason);
  uint64_t json = LIT("{\"case\": ") + LIT(", \"outcome\": \"") + strlen(outcome) +
                  LIT("\", \"reason\": ") + json_text_len(reason);
  /* parameters */
  csv += n_col * (1 + W);
  json += LIT(", \"parameters\": {") + n_col * W + LIT("}");
  for (size_t c = 0; c < n_col; c++)
    json += json_key_len(iso_sweep_column_name(s, c)) - (c ? 0 : LIT(", "));
  /* frequencies, objective, goals */
  if (outputs & ISO__SWEEP_OUT_FREQUENCIES) {
    csv += 6 * (1 + W);
    json += LIT(", \"frequencies_hz\": [") + 6 * W + 5 * LIT(", ") + LIT("]");
  }
  if (outputs & ISO__SWEEP_OUT_OBJECTIVE) {
    csv += 1 + W;
    json += LIT(", \"objective\": ") + W;
  }
  if (outputs & ISO__SWEEP_OUT_GOALS) {
    csv += 2 * (1 + digits(n_goals));
    json += LIT(", \"goals_met\": ") + digits(n_goals) + LIT(", \"goals\": [") + LIT("]");
    for (size_t g = 0; g < n_goals; g++)
      json += (g ? LIT(", ") : 0) + LIT("{\"kind\": \"") +
              strlen(iso_goal_kind_name(iso_design_goal(d, g)->kind)) +
              LIT("\", \"satisfied\": true, \"value\": ") + W + LIT(", \"margin\": ") + W +
              LIT("}");
  }
  /* optimize: evaluations and the best point */
  if (act == ISO_SWEEP_OPTIMIZE && d && (outputs & ISO__SWEEP_OUT_VARIABLES)) {
    size_t n_var = iso_design_variable_count(d);
    uint64_t ev = digits(iso_design_settings(d)->max_evaluations);
    csv += 1 + ev + n_var * (1 + W);
    json += LIT(", \"evaluations\": ") + ev + LIT(", \"variables\": {") + n_var * W + LIT("}");
    for (size_t v = 0; v < n_var; v++)
      json += json_key_len(iso_design_variable(d, v)->name) - (v ? 0 : LIT(", "));
  }
  /* response: per environment max sway, max load and the CG's six values */
  if (act == ISO_SWEEP_RESPONSE) {
    size_t n_env = iso_problem_environment_count(p);
    json += LIT(", \"environments\": {") + LIT("}");
    for (size_t e = 0; e < n_env; e++) {
      csv += 8 * (1 + W);
      json += json_key_len(iso_problem_environment(p, e)->name) - (e ? 0 : LIT(", ")) +
              LIT("{\"max_sway\": ") + W + LIT(", \"max_load\": ") + W + LIT(", \"cg\": [") +
              6 * W + 5 * LIT(", ") + LIT("]}");
    }
  }
  json += LIT("}");
  /* The files: a journal line is "<i>\t<o>\t<csv>\t<json>\t<16 hex>\n"; the
   * results hold the row and the object with a newline each, and the
   * CSV its header.  The case index is in the line three times. */
  uint64_t n = iso_sweep_case_count(s), dg = index_digits(n);
  char *head = iso__sweep_csv_header(s);
  if (!head)
    return ISO_ENOMEM;
  uint64_t head_len = strlen(head) + 1;
  free(head);
  out->cases = (size_t)n;
  out->row_bytes = csv + 1 + json + 1;
  out->journal = add_sat(mul_sat(n, csv + json + LIT("\t0\t\t\t") + 16 + 1), mul_sat(3, dg));
  out->csv = add_sat(add_sat(head_len, mul_sat(n, csv + 1)), dg);
  out->jsonl = add_sat(mul_sat(n, json + 1), dg);
  out->total = add_sat(add_sat(out->journal, out->csv), out->jsonl);
  return ISO_OK;
}
