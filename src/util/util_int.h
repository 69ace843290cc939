/*
 * util_int.h - the small helpers every module may use: the monotonic clock,
 * the FNV-1a hash, messages, the string copy, the whole-file read
 * (files.c) and the linear-time sort of doubles (sort.c).
 */
#ifndef ISOLAYOUT_UTIL_INT_H
#define ISOLAYOUT_UTIL_INT_H

#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "isolayout/export.h"
#include "isolayout/status.h"

/* CLOCK_MONOTONIC in seconds. */
static inline double iso__now_seconds(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* FNV-1a 64 of n bytes. */
static inline uint64_t iso__fnv1a(const char *p, size_t n)
{
  uint64_t h = 0xcbf29ce484222325ULL;
  for (size_t i = 0; i < n; i++) {
    h ^= (unsigned char)p[i];
    h *= 0x100000001b3ULL;
  }
  return h;
}

/* printf into msg[n] (either may be NULL/0); returns st: for
 * `return iso__set_message(m, n, ISO_EIO, "cannot ...", ...);`. */
static inline iso_status iso__set_message(char *msg, size_t n, iso_status st, const char *fmt,
                                          ...) ISO_PRINTF(4, 5);
static inline iso_status iso__set_message(char *msg, size_t n, iso_status st, const char *fmt,
                                          ...)
{
  if (msg && n) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, n, fmt, ap);
    va_end(ap);
  }
  return st;
}

/* A malloc'ed copy of s (free() it), or NULL without memory.  The one
 * string copy of the library: through malloc, so allocation-failure tests
 * see it (strdup is POSIX, not C11). */
static inline char *iso__strdup(const char *s)
{
  size_t n = strlen(s) + 1;
  char *d = malloc(n);
  if (d)
    memcpy(d, s, n);
  return d;
}

/* Reads the open file fd up to size bytes (its size from fstat: the
 * caller has checked it is a regular file and not too large) into a
 * malloc'ed buffer with a NUL after them.  OUT: *text (free() it) and
 * *len, the bytes read: less than size when the file shrank meanwhile.
 * ISO_OK; ISO_ENOMEM; ISO_EIO on a read error (errno says which). */
iso_status iso__read_all(int fd, size_t size, char **text, size_t *len);

/* Sorts v[n] ascending (no NaN) in O(n): a least-significant-digit radix
 * sort of the values' bit patterns turned into ordered unsigned keys.
 * With rows (may be NULL), rows[] is permuted along, and equal values keep
 * their order (the sort is stable).  Falls back to qsort without memory. */
void iso__sort_doubles(double *v, size_t *rows, size_t n);

#endif
