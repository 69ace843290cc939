/*
 * wilson.c - the Wilson score interval of a binomial proportion (E. B.
 * Wilson, JASA 22 (1927) 209-212), for the yields of tolerance studies
 * (src/report/sweep_report.c) and robust layouts (src/search/robust.c):
 *   (p + z^2/2n +/- z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n),
 * clamped to [0, 1], exactly 0 below for k = 0 and 1 above for k = n.
 * Declared in isolayout/wilson.h.
 */
#include <math.h>
#include <stddef.h>

#include "isolayout/wilson.h"

void iso_wilson_interval(size_t k, size_t n, double z, double *lo, double *hi)
{
  if (n == 0 || k > n) {
    *lo = 0;
    *hi = 1;
    return;
  }
  double nn = (double)n, p = (double)k / nn, z2 = z * z;
  double den = 1 + z2 / nn;
  double mid = (p + z2 / (2 * nn)) / den;
  double half = z * sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn)) / den;
  *lo = mid - half < 0 ? 0 : mid - half;
  *hi = mid + half > 1 ? 1 : mid + half;
  if (k == 0)
    *lo = 0;
  if (k == n)
    *hi = 1;
}
