/*
 * isolayout/outdir.h - output directories: the one way isolayout creates
 * the files it writes.
 *
 * A run (optimize --out, response --out, a sweep, a sweep's report) opens
 * its directory once with iso_outdir_open() and writes every file through
 * it.  What that guarantees:
 *
 *   - One run per directory.  DIR/.lock is flock()ed (without waiting) for
 *     as long as the directory is open; a second run gets ISO_EBUSY.  The
 *     lock file is removed when the run ends.  A filesystem without flock
 *     (Lustre without -o flock) runs unguarded.
 *   - The directory is owned.  DIR/.isolayout (the manifest) lists every
 *     file isolayout wrote there.  A directory holding anything else (the
 *     user's files, another program's) is refused with ISO_EEXIST unless
 *     ISO_OUTDIR_FORCE.  ISO_OUTDIR_RESTART first removes exactly the
 *     files the manifest lists (and so also takes a directory with other
 *     files, which stay).  ISO_OUTDIR_REPLACE: when the run ends well, the
 *     files the previous run listed and this one did not write are removed,
 *     so the directory holds one run's files (optimize, response).
 *   - A file name is a single component that isolayout chose: names that
 *     come from input files (environments, parameters) go through
 *     iso_outdir_stem(), which maps them to a safe name and resolves
 *     collisions.  Names with '/', a leading '.', control bytes, or over
 *     ISO_OUTDIR_NAME_MAX bytes are refused (ISO_EINVAL).
 *   - Every file is written to a fresh temporary name (O_CREAT | O_EXCL |
 *     O_NOFOLLOW, unique per process and file), synced, and renamed onto
 *     its name; the directory is synced when the run ends.  A symlink
 *     planted at any name is replaced, never followed, and a reader never
 *     sees a partial file.  A failed write leaves the previous file.
 *   - A run that fails before writing anything leaves nothing: a directory
 *     it created is removed again.
 *
 * Ownership: iso_outdir_open() returns a handle the caller frees with
 * iso_outdir_close(); an iso_outfile is ended (kept or dropped) with
 * iso_outfile_end() before its directory is closed.  A handle may be used
 * from several threads (the manifest is guarded by a mutex).
 */
#ifndef ISOLAYOUT_OUTDIR_H
#define ISOLAYOUT_OUTDIR_H

#include <stddef.h>
#include <stdio.h>

#include "isolayout/export.h"
#include "isolayout/status.h"

#ifdef __cplusplus
extern "C" {
#endif

#define ISO_OUTDIR_FORCE 1u   /* write into a directory holding files isolayout did not write */
#define ISO_OUTDIR_RESTART 2u /* remove the files the last run recorded, first */
#define ISO_OUTDIR_REPLACE 4u /* at a good end, remove the last run's files not written now */

#define ISO_OUTDIR_NAME_MAX 200 /* bytes of a file name */
#define ISO_OUTDIR_PATH_MAX 1000 /* bytes of the directory's path */

typedef struct iso_outdir iso_outdir;
typedef struct iso_outfile iso_outfile;

/* Opens (creating it and its parents) the output directory path.  OUT:
 * *od.  Returns ISO_OK; ISO_EINVAL when path is empty, too long or not a
 * directory; ISO_EBUSY when another run holds it; ISO_EEXIST when it holds
 * files isolayout did not write (without FORCE or RESTART); ISO_EIO when
 * it cannot be created, locked or written; ISO_ENOMEM.  message (may be
 * NULL) gets one sentence naming the directory and the cause. */
ISO_API iso_status iso_outdir_open(const char *path, unsigned flags, iso_outdir **od,
                                   char *message, size_t message_size);

/* Ends the run in the directory.  ok: the run ended well (REPLACE prunes
 * the previous run's leftovers).  The manifest is written, the directory
 * synced, the lock released and removed; a directory this run created
 * and wrote nothing into is removed.  Accepts NULL.  Returns the status of
 * the final writes (ISO_EIO, with its sentence in message, may be NULL). */
ISO_API iso_status iso_outdir_close(iso_outdir *od, int ok, char *message,
                                    size_t message_size);

/* The directory's path as given to iso_outdir_open(). */
ISO_API const char *iso_outdir_path(const iso_outdir *od);
/* The last failure's sentence ("cannot write DIR/NAME: REASON"). */
ISO_API const char *iso_outdir_message(const iso_outdir *od);

/* A safe, unique stem for a name taken from an input file: letters,
 * digits, '.', '_' and '-' are kept, '*' becomes "all", anything else '_';
 * a leading '.' becomes '_', an empty name "_", a long one is cut and
 * given a hash.  The same raw name always gets the same stem; two raw
 * names that would map to one stem get "-2", "-3" ... (compared without
 * case, for case-insensitive filesystems).  OUT: out[size].  ISO_ENOMEM,
 * ISO_EINVAL (size under ISO_OUTDIR_NAME_MAX + 1). */
ISO_API iso_status iso_outdir_stem(iso_outdir *od, const char *raw, char *out, size_t size);

/* Writes len bytes as DIR/name (temporary file, sync, rename). */
ISO_API iso_status iso_outdir_write(iso_outdir *od, const char *name, const void *data,
                                    size_t len);

/* Streams DIR/name: OUT: *of, whose stream iso_outfile_stream() gives.
 * Nothing is visible at name until iso_outfile_end(of, 1). */
ISO_API iso_status iso_outdir_begin(iso_outdir *od, const char *name, iso_outfile **of);
ISO_API FILE *iso_outfile_stream(iso_outfile *of);
/* The stream's descriptor (for writeback hints; do not close it). */
ISO_API int iso_outfile_fd(const iso_outfile *of);
/* keep: flush, sync and rename onto the name (ISO_EIO if any step or an
 * earlier write failed: the temporary file is removed and the previous
 * file stays); else drop it.  Frees of (accepts NULL). */
ISO_API iso_status iso_outfile_end(iso_outfile *of, int keep);

/* Records name as written by this run and puts DIR/name in path[size]:
 * for writers that take a path (the pictures), which must themselves
 * write through a temporary name and rename (as every iso_plot_* does). */
ISO_API iso_status iso_outdir_claim(iso_outdir *od, const char *name, char *path, size_t size);

/* Opens DIR/name for appending (O_APPEND | O_NOFOLLOW, created if
 * missing; with truncate emptied first): for a journal.  OUT: *fd, the
 * caller closes it. */
ISO_API iso_status iso_outdir_append(iso_outdir *od, const char *name, int truncate, int *fd);

/* Reads DIR/name (a regular file, not through a symlink) into a malloc'ed
 * buffer with a terminating NUL.  ISO_ENOTFOUND when there is no such
 * file; ISO_ERANGE when it is over max bytes. */
ISO_API iso_status iso_outdir_read(iso_outdir *od, const char *name, size_t max, char **data,
                                   size_t *len);

/* Removes DIR/name if this run or the last recorded it (never follows a
 * symlink); ISO_OK also when there was none. */
ISO_API iso_status iso_outdir_remove(iso_outdir *od, const char *name);

/* 1 when DIR/name exists (a symlink counts; it is not followed), else 0. */
ISO_API int iso_outdir_exists(const iso_outdir *od, const char *name);

/* 1 when the directory's manifest lists name (a file an earlier run here
 * wrote), else 0. */
ISO_API int iso_outdir_listed(const iso_outdir *od, const char *name);

#ifdef __cplusplus
}
#endif
#endif
