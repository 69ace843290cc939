/*
 * files.c - files below the output directories (outdir.c): every write
 * through a fresh temporary name (O_EXCL | O_NOFOLLOW), synced and renamed
 * into place; the temporary names and their owners; mkdir -p
 * (outdir_int.h); and the whole-file read the readers share (util_int.h):
 * the bytes of an open file, read to its known size into one
 * NUL-terminated buffer.  What a caller checks first (a regular file, a
 * size limit, a path not followed through a link) and how it words a
 * failure stay its own.
 */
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

int iso__write_all(int fd, const void *data, size_t n)
{
  const char *p = data;
  while (n > 0) {
    ssize_t w = write(fd, p, n);
    if (w < 0 && errno == EINTR)
      continue;
    if (w <= 0) {
      if (w == 0)
        errno = EIO;
      return -1;
    }
    p += w;
    n -= (size_t)w;
  }
  return 0;
}

/* ".<name>.<pid>.<n>.tmp": a temporary file of ours (perhaps a killed
 * run's). */
int iso__is_temp_name(const char *s)
{
  size_t n = strlen(s);
  if (n < 8 || s[0] != '.' || strcmp(s + n - 4, ".tmp") != 0)
    return 0;
  /* the two numbers before ".tmp" */
  size_t k = n - 4;
  for (int part = 0; part < 2; part++) {
    size_t end = k;
    while (k > 0 && s[k - 1] >= '0' && s[k - 1] <= '9')
      k--;
    if (k == end || k == 0 || s[k - 1] != '.')
      return 0;
    k--;
  }
  return k > 1;
}

/* The process that made a temporary file (its pid is the name's first
 * number) is running. */
int iso__temp_owner_alive(const char *s)
{
  size_t n = strlen(s), k = n - 4; /* before ".tmp" */
  while (k > 0 && s[k - 1] != '.')
    k--; /* the counter */
  size_t end = k - 1, b = end;
  while (b > 0 && s[b - 1] != '.')
    b--; /* the pid */
  long pid = 0;
  for (size_t i = b; i < end; i++)
    pid = pid * 10 + (s[i] - '0');
  if (pid <= 0 || pid > 4194304)
    return 0;
  return kill((pid_t)pid, 0) == 0 || errno == EPERM;
}

/* Creates a fresh temporary file for name in dfd: OUT: tmp[cap]. */
int iso__open_temp(int dfd, const char *name, char *tmp, size_t cap)
{
  for (int tries = 0; tries < 100; tries++) {
    /* One counter for the process: names differ across threads and
     * directories, and taking it needs no lock (claim() holds od->mu). */
    static atomic_ulong seq;
    unsigned long n = atomic_fetch_add(&seq, 1) + 1;
    snprintf(tmp, cap, ".%s.%ld.%lu.tmp", name, (long)getpid(), n);
    int fd = openat(dfd, tmp, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd >= 0 || errno != EEXIST)
      return fd;
  }
  errno = EEXIST;
  return -1;
}

/* The temporary-file-and-rename write of data as name in dfd. */
int iso__replace_at(int dfd, const char *name, const void *data, size_t len)
{
  char tmp[ISO_OUTDIR_NAME_MAX + 64];
  int fd = iso__open_temp(dfd, name, tmp, sizeof tmp);
  if (fd < 0)
    return -1;
  int bad = iso__write_all(fd, data, len) != 0 || fdatasync(fd) != 0;
  int err = errno;
  if (close(fd) != 0 && !bad) {
    bad = 1;
    err = errno;
  }
  if (!bad && renameat(dfd, tmp, dfd, name) != 0) {
    bad = 1;
    err = errno;
  }
  if (bad) {
    unlinkat(dfd, tmp, 0);
    errno = err;
    return -1;
  }
  return 0;
}

iso_status iso__file_replace(const char *path, const void *data, size_t len)
{
  if (!path || !*path || (!data && len))
    return ISO_EINVAL;
  const char *slash = strrchr(path, '/');
  const char *base = slash ? slash + 1 : path;
  if (strlen(base) > ISO_OUTDIR_NAME_MAX || !*base || !strcmp(base, ".") || !strcmp(base, ".."))
    return ISO_EINVAL;
  char *dir = NULL;
  if (slash) {
    size_t n = slash == path ? 1 : (size_t)(slash - path);
    dir = strndup(path, n);
    if (!dir)
      return ISO_ENOMEM;
  }
  int dfd = open(dir ? dir : ".", O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  free(dir);
  if (dfd < 0)
    return ISO_EIO;
  int rc = iso__replace_at(dfd, base, data, len);
  int err = errno;
  close(dfd);
  errno = err;
  return rc == 0 ? ISO_OK : ISO_EIO;
}

/* mkdir -p; 1 when the last component was made now, 0 when it was there,
 * -1 with errno. */
int iso__make_dirs(const char *dir)
{
  char buf[ISO_OUTDIR_PATH_MAX + 1];
  snprintf(buf, sizeof buf, "%s", dir);
  size_t n = strlen(buf);
  while (n > 1 && buf[n - 1] == '/')
    buf[--n] = '\0';
  for (char *p = buf + 1; *p; p++)
    if (*p == '/') {
      *p = '\0';
      if (mkdir(buf, 0777) != 0 && errno != EEXIST)
        return -1;
      *p = '/';
    }
  if (mkdir(buf, 0777) == 0)
    return 1;
  return errno == EEXIST ? 0 : -1;
}

iso_status iso__read_all(int fd, size_t size, char **text, size_t *len)
{
  *text = NULL;
  *len = 0;
  if (size == (size_t)-1)
    return ISO_ENOMEM;
  char *buf = malloc(size + 1);
  if (!buf)
    return ISO_ENOMEM;
  size_t got = 0;
  while (got < size) {
    ssize_t r = read(fd, buf + got, size - got);
    if (r < 0 && errno == EINTR)
      continue;
    if (r < 0) {
      int e = errno;
      free(buf);
      errno = e;
      return ISO_EIO;
    }
    if (r == 0)
      break;
    got += (size_t)r;
  }
  buf[got] = '\0';
  *text = buf;
  *len = got;
  return ISO_OK;
}
