/*
 * outdir_int.h - the file helpers under isolayout/outdir.h, for the
 * library's own writers that take a path (the pictures) and for the
 * journal.
 */
#ifndef ISOLAYOUT_OUTDIR_INT_H
#define ISOLAYOUT_OUTDIR_INT_H

#include <stddef.h>

#include "isolayout/outdir.h"

/* Writes len bytes as the file path through a fresh temporary name in the
 * same directory (O_EXCL | O_NOFOLLOW), synced and renamed: a symlink at
 * path is replaced, never followed.  ISO_EIO (errno set), ISO_EINVAL,
 * ISO_ENOMEM. */
iso_status iso__file_replace(const char *path, const void *data, size_t len);

/* write(2) until done (EINTR retried); 0, or -1 with errno (EIO for a
 * zero-length write). */
int iso__write_all(int fd, const void *data, size_t n);

#endif
