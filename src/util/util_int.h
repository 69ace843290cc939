/*
 * util_int.h - the small helpers every module may use: the monotonic clock
 * and the FNV-1a hash.  Header-only (static inline), no state.
 */
#ifndef ISOLAYOUT_UTIL_INT_H
#define ISOLAYOUT_UTIL_INT_H

#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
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

#endif
