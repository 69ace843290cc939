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

/* ".<name>.<pid>.<n>.tmp": a temporary file of ours (perhaps a killed
 * run's), and whether the process that made it (its pid is the name's
 * first number) is running. */
int iso__is_temp_name(const char *s);
int iso__temp_owner_alive(const char *s);
/* Creates a fresh temporary file for name in dfd: its descriptor and the
 * name in tmp[cap], or -1 with errno. */
int iso__open_temp(int dfd, const char *name, char *tmp, size_t cap);
/* The temporary-file-and-rename write of data as name in dfd: 0, or -1
 * with errno (no temporary file left). */
int iso__replace_at(int dfd, const char *name, const void *data, size_t len);
/* mkdir -p; 1 when the last component was made now, 0 when it was there,
 * -1 with errno. */
int iso__make_dirs(const char *dir);

#endif
