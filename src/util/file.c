/*
 * file.c - the whole-file read the readers share (util_int.h): the bytes
 * of an open file, read to its known size into one NUL-terminated buffer.
 * What a caller checks first (a regular file, a size limit, a path not
 * followed through a link) and how it words a failure stay its own.
 */
#include <errno.h>
#include <stdlib.h>
#include <unistd.h>

#include "util_int.h"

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
