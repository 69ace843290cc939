/*
 * outdir.c - output directories (isolayout/outdir.h): the lock, the
 * manifest, safe names and the temporary-file-and-rename writer that every
 * file isolayout writes goes through.
 *
 * Opening:  mkdir -p; open the directory once (every later name is
 *           resolved relative to that descriptor); create DIR/.lock with
 *           O_NOFOLLOW and flock() it without waiting.  A lock file that a
 *           finishing run removed between our open and our flock is
 *           detected (the name no longer leads to our inode) and taken
 *           again.  Then the manifest DIR/.isolayout is read and the
 *           directory listed: a name neither listed nor ours (the lock,
 *           the manifest, a temporary file of a killed run, which is
 *           removed, or of a live process, which is left) makes the
 *           directory foreign.
 * Manifest: "isolayout output\n" then one name a line.  It is rewritten
 *           (temporary file and rename) before a new name is first
 *           renamed into place, so a killed run never leaves a file that
 *           the next run would take for the user's.
 * Writing:  ".<name>.<pid>.<n>.tmp" created with O_CREAT | O_EXCL |
 *           O_NOFOLLOW | O_CLOEXEC (another name if it exists), written,
 *           fdatasync()ed, closed and renameat() onto the name: rename
 *           replaces a symlink planted at the name instead of following
 *           it.  The directory is fsync()ed when the run ends.
 */
#define _GNU_SOURCE
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "isolayout/outdir.h"
#include "outdir_int.h"
#include "util_int.h"

#define LOCK_NAME ".lock"
#define MANIFEST_NAME ".isolayout"
#define MANIFEST_HEAD "isolayout output\n"
#define MANIFEST_MAX ((size_t)16 << 20)
#define FOREIGN_SHOWN 3 /* names quoted in the refusal */

typedef struct strlist {
  char **v;
  size_t n, cap;
} strlist;

typedef struct stem_entry {
  char *raw, *stem;
} stem_entry;

struct iso_outdir {
  char path[ISO_OUTDIR_PATH_MAX + 1]; /* as given */
  unsigned flags;
  int dfd;               /* the directory */
  int lock_fd;           /* DIR/.lock, flock()ed; -1: unguarded */
  int created;           /* this run made the directory */
  int wrote;             /* this run renamed a file into place */
  pthread_mutex_t mu;    /* guards everything below */
  strlist old;           /* the manifest as found */
  strlist now;           /* names this run claimed */
  stem_entry *stems;     /* iso_outdir_stem()'s map */
  size_t n_stems, cap_stems;
  char message[1400];
};

struct iso_outfile {
  iso_outdir *od;
  FILE *f;
  char name[ISO_OUTDIR_NAME_MAX + 1];
  char tmp[ISO_OUTDIR_NAME_MAX + 64];
};

/* ---- small helpers ---------------------------------------------------------- */

static iso_status set_msg(iso_outdir *od, iso_status st, const char *fmt, ...) ISO_PRINTF(3, 4);
static iso_status set_msg(iso_outdir *od, iso_status st, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(od->message, sizeof od->message, fmt, ap);
  va_end(ap);
  return st;
}

/* The reason of errno for a message ("No space left on device"). */
static const char *reason(int err) { return err ? strerror(err) : "input/output error"; }

static int list_has(const strlist *l, const char *s)
{
  for (size_t k = 0; k < l->n; k++)
    if (strcmp(l->v[k], s) == 0)
      return 1;
  return 0;
}

static int list_add(strlist *l, const char *s)
{
  if (l->n == l->cap) {
    size_t cap = l->cap ? 2 * l->cap : 16;
    char **v = realloc(l->v, cap * sizeof *v);
    if (!v)
      return -1;
    l->v = v;
    l->cap = cap;
  }
  char *c = iso__strdup(s);
  if (!c)
    return -1;
  l->v[l->n++] = c;
  return 0;
}

static void list_free(strlist *l)
{
  for (size_t k = 0; k < l->n; k++)
    free(l->v[k]);
  free(l->v);
  memset(l, 0, sizeof *l);
}

/* A name isolayout may create: one component, no leading '.', no '/',
 * no control byte, 1..ISO_OUTDIR_NAME_MAX bytes. */
static int name_ok(const char *name)
{
  size_t n = name ? strlen(name) : 0;
  if (n == 0 || n > ISO_OUTDIR_NAME_MAX || name[0] == '.')
    return 0;
  for (size_t k = 0; k < n; k++)
    if (name[k] == '/' || (unsigned char)name[k] < 0x20 || name[k] == 0x7f)
      return 0;
  return 1;
}

/* ---- the manifest ------------------------------------------------------------ */

static iso_status read_manifest(iso_outdir *od)
{
  int fd = openat(od->dfd, MANIFEST_NAME, O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) {
    if (errno == ENOENT)
      return ISO_OK;
    return set_msg(od, errno == ELOOP ? ISO_EEXIST : ISO_EIO, "cannot read %s/%s: %s",
                   od->path, MANIFEST_NAME, errno == ELOOP ? "it is a symbolic link"
                                                           : strerror(errno));
  }
  struct stat sb;
  if (fstat(fd, &sb) != 0 || !S_ISREG(sb.st_mode) || (size_t)sb.st_size > MANIFEST_MAX) {
    close(fd);
    return set_msg(od, ISO_EEXIST, "%s/%s is not an isolayout manifest", od->path,
                   MANIFEST_NAME);
  }
  char *buf;
  size_t got;
  iso_status rs = iso__read_all(fd, (size_t)sb.st_size, &buf, &got);
  int read_errno = errno;
  close(fd);
  if (rs == ISO_EIO)
    return set_msg(od, ISO_EIO, "cannot read %s/%s: %s", od->path, MANIFEST_NAME,
                   strerror(read_errno));
  if (rs != ISO_OK)
    return rs;
  size_t hl = strlen(MANIFEST_HEAD);
  iso_status st = ISO_OK;
  if (got < hl || memcmp(buf, MANIFEST_HEAD, hl) != 0) {
    st = set_msg(od, ISO_EEXIST, "%s/%s is not an isolayout manifest", od->path, MANIFEST_NAME);
  } else {
    /* A cut last line (a crash while it was written) is dropped: the
     * manifest is always replaced whole, so that cannot happen, but a
     * hand-edited one must not be trusted further. */
    for (char *p = buf + hl; *p && st == ISO_OK;) {
      char *nl = strchr(p, '\n');
      if (!nl)
        break;
      *nl = '\0';
      if (name_ok(p) && !list_has(&od->old, p) && list_add(&od->old, p) != 0)
        st = ISO_ENOMEM;
      p = nl + 1;
    }
  }
  free(buf);
  return st;
}

/* Writes the manifest: the old names and this run's (all of them while
 * the run goes; at a good end with REPLACE, this run's only).  Caller
 * holds the mutex. */
static int write_manifest(iso_outdir *od, int only_now)
{
  size_t size = strlen(MANIFEST_HEAD) + 1;
  for (size_t k = 0; k < od->old.n; k++)
    size += strlen(od->old.v[k]) + 1;
  for (size_t k = 0; k < od->now.n; k++)
    size += strlen(od->now.v[k]) + 1;
  char *buf = malloc(size);
  if (!buf) {
    errno = ENOMEM;
    return -1;
  }
  size_t len = 0;
  len += (size_t)sprintf(buf, "%s", MANIFEST_HEAD);
  for (size_t k = 0; k < od->now.n; k++)
    len += (size_t)sprintf(buf + len, "%s\n", od->now.v[k]);
  if (!only_now)
    for (size_t k = 0; k < od->old.n; k++)
      if (!list_has(&od->now, od->old.v[k]))
        len += (size_t)sprintf(buf + len, "%s\n", od->old.v[k]);
  int rc = iso__replace_at(od->dfd, MANIFEST_NAME, buf, len);
  int err = errno;
  free(buf);
  errno = err;
  return rc;
}

/* Records name as this run's; the manifest is rewritten when it is new to
 * it.  ISO_OK, ISO_EINVAL (not a name isolayout creates), ISO_EIO. */
static iso_status claim(iso_outdir *od, const char *name)
{
  if (!name_ok(name))
    return set_msg(od, ISO_EINVAL, "'%s' is not a file name isolayout writes", name ? name : "");
  pthread_mutex_lock(&od->mu);
  iso_status st = ISO_OK;
  if (!list_has(&od->now, name)) {
    int listed = list_has(&od->old, name);
    if (list_add(&od->now, name) != 0)
      st = set_msg(od, ISO_ENOMEM, "out of memory");
    else if (!listed && write_manifest(od, 0) != 0)
      st = set_msg(od, errno == ENOMEM ? ISO_ENOMEM : ISO_EIO, "cannot write %s/%s: %s",
                   od->path, MANIFEST_NAME, reason(errno));
  }
  pthread_mutex_unlock(&od->mu);
  return st;
}

/* ---- opening and closing ---------------------------------------------------- */

/* Takes DIR/.lock.  ISO_OK (od->lock_fd -1 when the filesystem has no
 * flock), ISO_EBUSY, ISO_EIO. */
static iso_status take_lock(iso_outdir *od)
{
  for (int tries = 0; tries < 20; tries++) {
    int fd = openat(od->dfd, LOCK_NAME, O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd < 0)
      return set_msg(od, ISO_EIO, "cannot write in %s: %s", od->path,
                     errno == ELOOP ? "its .lock is a symbolic link" : strerror(errno));
    if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
      int err = errno;
      close(fd);
      if (err == EWOULDBLOCK)
        return set_msg(od, ISO_EBUSY,
                       "%s is in use by another isolayout run (wait for it, or give another "
                       "--out)",
                       od->path);
      od->lock_fd = -1; /* no flock here (ENOLCK, EOPNOTSUPP): unguarded */
      return ISO_OK;
    }
    /* The holder before us may have removed the file after we opened it:
     * then the lock is on a file no one else will find. */
    struct stat a, b;
    if (fstat(fd, &a) == 0 && fstatat(od->dfd, LOCK_NAME, &b, AT_SYMLINK_NOFOLLOW) == 0 &&
        a.st_dev == b.st_dev && a.st_ino == b.st_ino) {
      od->lock_fd = fd;
      return ISO_OK;
    }
    close(fd);
  }
  return set_msg(od, ISO_EBUSY, "%s is in use by another isolayout run", od->path);
}

/* Lists the directory: removes temporary files of killed runs and
 * counts (and names a few of) the entries that are not isolayout's. */
static iso_status scan(iso_outdir *od, size_t *n_foreign, char *shown, size_t shown_size)
{
  int fd = openat(od->dfd, ".", O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  DIR *d = fd >= 0 ? fdopendir(fd) : NULL;
  if (!d) {
    if (fd >= 0)
      close(fd);
    return set_msg(od, ISO_EIO, "cannot list %s: %s", od->path, strerror(errno));
  }
  *n_foreign = 0;
  shown[0] = '\0';
  for (struct dirent *e; (e = readdir(d)) != NULL;) {
    const char *s = e->d_name;
    if (!strcmp(s, ".") || !strcmp(s, "..") || !strcmp(s, LOCK_NAME) ||
        !strcmp(s, MANIFEST_NAME) || list_has(&od->old, s))
      continue;
    if (iso__is_temp_name(s)) {
      /* A killed run's goes; a live process's stays (one that lost its
       * lock when DIR/.lock was removed under it is still writing). */
      if (!iso__temp_owner_alive(s))
        unlinkat(od->dfd, s, 0);
      continue;
    }
    if ((*n_foreign)++ < FOREIGN_SHOWN) {
      size_t l = strlen(shown);
      snprintf(shown + l, shown_size - l, "%s'%.80s'", l ? ", " : "", s);
    }
  }
  closedir(d);
  return ISO_OK;
}

static void free_handle(iso_outdir *od)
{
  if (od->lock_fd >= 0) {
    unlinkat(od->dfd, LOCK_NAME, 0);
    close(od->lock_fd);
  }
  if (od->dfd >= 0)
    close(od->dfd);
  list_free(&od->old);
  list_free(&od->now);
  for (size_t k = 0; k < od->n_stems; k++) {
    free(od->stems[k].raw);
    free(od->stems[k].stem);
  }
  free(od->stems);
  pthread_mutex_destroy(&od->mu);
  free(od);
}

/* Removes what a failed open made: the lock, and the directory when this
 * run created it. */
static void undo_open(iso_outdir *od)
{
  int created = od->created;
  char path[sizeof od->path];
  memcpy(path, od->path, sizeof path);
  free_handle(od);
  if (created)
    rmdir(path);
}

iso_status iso_outdir_open(const char *path, unsigned flags, iso_outdir **out, char *message,
                           size_t message_size)
{
  if (message && message_size)
    message[0] = '\0';
  if (!out)
    return ISO_EINVAL;
  *out = NULL;
#define FAIL_EARLY(st, ...)                                                                    \
  do {                                                                                         \
    if (message && message_size)                                                               \
      snprintf(message, message_size, __VA_ARGS__);                                            \
    return st;                                                                                 \
  } while (0)
  if (!path || !*path)
    FAIL_EARLY(ISO_EINVAL, "no output directory");
  if (strlen(path) > ISO_OUTDIR_PATH_MAX)
    FAIL_EARLY(ISO_EINVAL, "output directory name too long (over %d bytes)", ISO_OUTDIR_PATH_MAX);
  struct stat sb;
  if (stat(path, &sb) == 0 && !S_ISDIR(sb.st_mode))
    FAIL_EARLY(ISO_EINVAL, "%s exists and is not a directory", path);
#undef FAIL_EARLY
  iso_outdir *od = calloc(1, sizeof *od);
  if (!od)
    return ISO_ENOMEM;
  if (pthread_mutex_init(&od->mu, NULL) != 0) {
    free(od);
    return ISO_ENOMEM;
  }
  od->dfd = od->lock_fd = -1;
  od->flags = flags;
  snprintf(od->path, sizeof od->path, "%s", path);
  iso_status st = ISO_OK;
  int made = iso__make_dirs(path);
  if (made < 0)
    st = set_msg(od, ISO_EIO, "cannot create %s: %s", path, strerror(errno));
  od->created = made == 1;
  if (st == ISO_OK && (od->dfd = open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC)) < 0)
    st = set_msg(od, ISO_EIO, "cannot open %s: %s", path, strerror(errno));
  if (st == ISO_OK)
    st = take_lock(od);
  if (st == ISO_OK)
    st = read_manifest(od);
  size_t n_foreign = 0;
  char shown[400];
  if (st == ISO_OK)
    st = scan(od, &n_foreign, shown, sizeof shown);
  if (st == ISO_OK && n_foreign && !(flags & (ISO_OUTDIR_FORCE | ISO_OUTDIR_RESTART)))
    st = set_msg(od, ISO_EEXIST,
                 "%s holds files isolayout did not write (%s%s); give another --out, or "
                 "--force to write there anyway",
                 path, shown, n_foreign > FOREIGN_SHOWN ? " and more" : "");
  if (st == ISO_OK && (flags & ISO_OUTDIR_RESTART)) {
    for (size_t k = 0; k < od->old.n && st == ISO_OK; k++)
      if (unlinkat(od->dfd, od->old.v[k], 0) != 0 && errno != ENOENT)
        st = set_msg(od, ISO_EIO, "cannot remove %s/%s: %s", path, od->old.v[k],
                     strerror(errno));
    if (st == ISO_OK) {
      list_free(&od->old);
      if (unlinkat(od->dfd, MANIFEST_NAME, 0) != 0 && errno != ENOENT)
        st = set_msg(od, ISO_EIO, "cannot remove %s/%s: %s", path, MANIFEST_NAME,
                     strerror(errno));
    }
  }
  if (st != ISO_OK) {
    if (message && message_size)
      snprintf(message, message_size, "%s", od->message);
    undo_open(od);
    return st;
  }
  *out = od;
  return ISO_OK;
}

iso_status iso_outdir_close(iso_outdir *od, int ok, char *message, size_t message_size)
{
  if (message && message_size)
    message[0] = '\0';
  if (!od)
    return ISO_OK;
  iso_status st = ISO_OK;
  pthread_mutex_lock(&od->mu);
  int wrote = od->wrote || od->now.n > 0;
  if (ok && (od->flags & ISO_OUTDIR_REPLACE)) {
    for (size_t k = 0; k < od->old.n; k++)
      if (!list_has(&od->now, od->old.v[k]))
        unlinkat(od->dfd, od->old.v[k], 0);
    if (write_manifest(od, 1) != 0)
      st = set_msg(od, errno == ENOMEM ? ISO_ENOMEM : ISO_EIO, "cannot write %s/%s: %s",
                   od->path, MANIFEST_NAME, reason(errno));
  }
  pthread_mutex_unlock(&od->mu);
  if (wrote && fsync(od->dfd) != 0 && errno != EINVAL && st == ISO_OK)
    st = set_msg(od, ISO_EIO, "cannot sync %s: %s", od->path, strerror(errno));
  if (st != ISO_OK && message && message_size)
    snprintf(message, message_size, "%s", od->message);
  if (!wrote && od->created) {
    undo_open(od); /* nothing of ours in it: as if the run never came */
    return st;
  }
  free_handle(od);
  return st;
}

const char *iso_outdir_path(const iso_outdir *od) { return od ? od->path : ""; }
const char *iso_outdir_message(const iso_outdir *od) { return od ? od->message : ""; }

/* ---- names ------------------------------------------------------------------ */

static uint32_t fnv32(const char *s)
{
  uint32_t h = 2166136261u;
  for (; *s; s++)
    h = (h ^ (unsigned char)*s) * 16777619u;
  return h;
}

iso_status iso_outdir_stem(iso_outdir *od, const char *raw, char *out, size_t size)
{
  if (!od || !raw || !out || size < ISO_OUTDIR_NAME_MAX + 1)
    return ISO_EINVAL;
  /* Room for a prefix ("env_"), a collision number and a suffix. */
  enum { STEM_MAX = ISO_OUTDIR_NAME_MAX - 40 };
  char s[STEM_MAX + 1];
  size_t n = 0;
  int cut = 0;
  for (const char *p = raw; *p; p++) {
    char c = *p;
    const char *put = NULL;
    char one[2] = {0, 0};
    if (c == '*')
      put = "all";
    else {
      one[0] = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '.' || c == '_' || c == '-'
                   ? c
                   : '_';
      put = one;
    }
    size_t l = strlen(put);
    if (n + l > STEM_MAX - 9) {
      cut = 1;
      break;
    }
    memcpy(s + n, put, l);
    n += l;
  }
  s[n] = '\0';
  if (n == 0)
    s[n++] = '_', s[n] = '\0';
  if (s[0] == '.')
    s[0] = '_';
  if (cut)
    n += (size_t)snprintf(s + n, sizeof s - n, "-%08x", (unsigned)fnv32(raw));
  pthread_mutex_lock(&od->mu);
  iso_status st = ISO_OK;
  for (size_t k = 0; k < od->n_stems; k++)
    if (strcmp(od->stems[k].raw, raw) == 0) {
      snprintf(out, size, "%s", od->stems[k].stem);
      pthread_mutex_unlock(&od->mu);
      return ISO_OK;
    }
  char cand[ISO_OUTDIR_NAME_MAX + 1];
  snprintf(cand, sizeof cand, "%s", s);
  for (unsigned long v = 2;; v++) {
    int taken = 0;
    for (size_t k = 0; k < od->n_stems && !taken; k++)
      taken = strcasecmp(od->stems[k].stem, cand) == 0;
    if (!taken)
      break;
    snprintf(cand, sizeof cand, "%s-%lu", s, v);
  }
  if (od->n_stems == od->cap_stems) {
    size_t cap = od->cap_stems ? 2 * od->cap_stems : 8;
    stem_entry *e = realloc(od->stems, cap * sizeof *e);
    if (!e)
      st = ISO_ENOMEM;
    else {
      od->stems = e;
      od->cap_stems = cap;
    }
  }
  if (st == ISO_OK) {
    char *r = iso__strdup(raw), *c = iso__strdup(cand);
    if (!r || !c) {
      free(r);
      free(c);
      st = ISO_ENOMEM;
    } else {
      od->stems[od->n_stems].raw = r;
      od->stems[od->n_stems++].stem = c;
      snprintf(out, size, "%s", cand);
    }
  }
  pthread_mutex_unlock(&od->mu);
  return st;
}

/* ---- writing ---------------------------------------------------------------- */

iso_status iso_outdir_write(iso_outdir *od, const char *name, const void *data, size_t len)
{
  if (!od || (!data && len))
    return ISO_EINVAL;
  iso_status st = claim(od, name);
  if (st != ISO_OK)
    return st;
  if (iso__replace_at(od->dfd, name, data, len) != 0)
    return set_msg(od, ISO_EIO, "cannot write %s/%s: %s", od->path, name, reason(errno));
  od->wrote = 1;
  return ISO_OK;
}

iso_status iso_outdir_begin(iso_outdir *od, const char *name, iso_outfile **out)
{
  if (!od || !out)
    return ISO_EINVAL;
  *out = NULL;
  if (!name_ok(name))
    return set_msg(od, ISO_EINVAL, "'%s' is not a file name isolayout writes", name ? name : "");
  iso_outfile *of = calloc(1, sizeof *of);
  if (!of)
    return ISO_ENOMEM;
  of->od = od;
  snprintf(of->name, sizeof of->name, "%s", name);
  int fd = iso__open_temp(od->dfd, name, of->tmp, sizeof of->tmp);
  if (fd < 0) {
    free(of);
    return set_msg(od, ISO_EIO, "cannot write %s/%s: %s", od->path, name, reason(errno));
  }
  of->f = fdopen(fd, "w");
  if (!of->f) {
    close(fd);
    unlinkat(od->dfd, of->tmp, 0);
    free(of);
    return ISO_ENOMEM;
  }
  *out = of;
  return ISO_OK;
}

FILE *iso_outfile_stream(iso_outfile *of) { return of ? of->f : NULL; }
int iso_outfile_fd(const iso_outfile *of) { return of && of->f ? fileno(of->f) : -1; }

iso_status iso_outfile_end(iso_outfile *of, int keep)
{
  if (!of)
    return ISO_OK;
  iso_outdir *od = of->od;
  int bad = !keep;
  int err = 0;
  if (!bad && (fflush(of->f) != 0 || fdatasync(fileno(of->f)) != 0)) {
    bad = 1;
    err = errno;
  } else if (!bad && ferror(of->f)) {
    bad = 1; /* an earlier write failed; its errno is gone by now */
    err = EIO;
  }
  if (fclose(of->f) != 0 && !bad) {
    bad = 1;
    err = errno;
  }
  iso_status st = ISO_OK;
  if (!bad) {
    st = claim(od, of->name);
    if (st == ISO_OK && renameat(od->dfd, of->tmp, od->dfd, of->name) != 0) {
      err = errno;
      st = ISO_EIO;
    }
    if (st == ISO_OK)
      od->wrote = 1;
    else if (st == ISO_EIO && err)
      set_msg(od, ISO_EIO, "cannot write %s/%s: %s", od->path, of->name, reason(err));
  } else if (keep) {
    st = set_msg(od, ISO_EIO, "cannot write %s/%s: %s", od->path, of->name, reason(err));
  }
  if (st != ISO_OK || bad)
    unlinkat(od->dfd, of->tmp, 0);
  free(of);
  return st;
}

iso_status iso_outdir_claim(iso_outdir *od, const char *name, char *path, size_t size)
{
  if (!od || !path || size == 0)
    return ISO_EINVAL;
  iso_status st = claim(od, name);
  if (st != ISO_OK)
    return st;
  if ((size_t)snprintf(path, size, "%s/%s", od->path, name) >= size)
    return ISO_EINVAL;
  od->wrote = 1;
  return ISO_OK;
}

iso_status iso_outdir_append(iso_outdir *od, const char *name, int truncate, int *fd)
{
  if (!od || !fd)
    return ISO_EINVAL;
  *fd = -1;
  iso_status st = claim(od, name);
  if (st != ISO_OK)
    return st;
  int f = openat(od->dfd, name,
                 O_RDWR | O_CREAT | O_APPEND | O_NOFOLLOW | O_CLOEXEC | (truncate ? O_TRUNC : 0),
                 0666);
  if (f < 0)
    return set_msg(od, ISO_EIO, "cannot open %s/%s: %s", od->path, name,
                   errno == ELOOP ? "it is a symbolic link" : strerror(errno));
  struct stat sb;
  if (fstat(f, &sb) != 0 || !S_ISREG(sb.st_mode)) {
    close(f);
    return set_msg(od, ISO_EIO, "cannot open %s/%s: not a regular file", od->path, name);
  }
  od->wrote = 1;
  *fd = f;
  return ISO_OK;
}

iso_status iso_outdir_read(iso_outdir *od, const char *name, size_t max, char **data,
                           size_t *len)
{
  if (!od || !data || !len || !name_ok(name))
    return ISO_EINVAL;
  *data = NULL;
  *len = 0;
  int fd = openat(od->dfd, name, O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0)
    return errno == ENOENT ? ISO_ENOTFOUND
                           : set_msg(od, ISO_EIO, "cannot read %s/%s: %s", od->path, name,
                                     strerror(errno));
  struct stat sb;
  iso_status st = ISO_OK;
  if (fstat(fd, &sb) != 0 || !S_ISREG(sb.st_mode))
    st = set_msg(od, ISO_EIO, "cannot read %s/%s: not a regular file", od->path, name);
  else if ((size_t)sb.st_size > max)
    st = ISO_ERANGE;
  if (st == ISO_OK && (st = iso__read_all(fd, (size_t)sb.st_size, data, len)) == ISO_EIO)
    st = set_msg(od, ISO_EIO, "cannot read %s/%s: %s", od->path, name, strerror(errno));
  close(fd);
  return st;
}

iso_status iso_outdir_remove(iso_outdir *od, const char *name)
{
  if (!od || !name_ok(name))
    return ISO_EINVAL;
  pthread_mutex_lock(&od->mu);
  int ours = list_has(&od->old, name) || list_has(&od->now, name);
  pthread_mutex_unlock(&od->mu);
  if (!ours)
    return ISO_OK;
  if (unlinkat(od->dfd, name, 0) != 0 && errno != ENOENT)
    return set_msg(od, ISO_EIO, "cannot remove %s/%s: %s", od->path, name, strerror(errno));
  return ISO_OK;
}

int iso_outdir_listed(const iso_outdir *od, const char *name)
{
  if (!od || !name)
    return 0;
  pthread_mutex_lock(&((iso_outdir *)od)->mu);
  int r = list_has(&od->old, name);
  pthread_mutex_unlock(&((iso_outdir *)od)->mu);
  return r;
}

int iso_outdir_exists(const iso_outdir *od, const char *name)
{
  struct stat sb;
  return od && name_ok(name) && fstatat(od->dfd, name, &sb, AT_SYMLINK_NOFOLLOW) == 0;
}
