/*
 * isolayout/wilson.h - the Wilson score interval of a binomial proportion
 * (src/util/wilson.c), for the yields of tolerance studies and robust
 * layouts.
 */
#ifndef ISOLAYOUT_WILSON_H
#define ISOLAYOUT_WILSON_H

#include <stddef.h>

#include "isolayout/export.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Wilson score interval of a binomial proportion k / n at normal quantile z
 * (1.959964 for 95 %), clamped to [0, 1].  OUT: *lo, *hi; [0, 1] when n is
 * 0 or k > n. */
ISO_API void iso_wilson_interval(size_t k, size_t n, double z, double *lo, double *hi);

#ifdef __cplusplus
}
#endif

#endif
