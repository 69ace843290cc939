/*
 * sweep_results.c - results.csv and results.jsonl written from the journal
 * (iso__journal_finish(), sweep_int.h): when the last case is in, the
 * lines appended since the journal was opened are located, then two
 * threads write the two files, each reading the lines in case order
 * through its own JOURNAL_READ window (pread; the lines are nearly in case
 * order, so a window serves many).
 */
#include <errno.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "isolayout/outdir.h"
#include "sweep_int.h"
#include "sweep_journal_int.h"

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
  if (!head || (!j->line_len && iso__journal_locate_alloc(j) != 0)) {
    st = finish_failed(j, ISO_ENOMEM, "out of memory writing the results in %s",
                       iso_outdir_path(j->od));
    goto done;
  }
  uint64_t good_end = 0;
  int scanned = iso__journal_scan(j->fd, j->located_end, j->n, 0, locate_line, j, &good_end);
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
