/*
 * response.c - acceleration transmissibility by modal superposition
 * (see isolayout/response.h for the equation and units).
 */
#include <float.h>
#include <math.h>

#include "isolayout/response.h"

iso_status iso_transmissibility(const iso_modes *modes, const double zeta[6],
                                int input, double f_hz, double re[6], double im[6])
{
  if (input < 0 || input > 2 || !isfinite(f_hz) || f_hz < 0)
    return ISO_EINVAL;
  const double w = 2.0 * 3.14159265358979323846 * f_hz;
  for (int k = 0; k < 6; k++) {
    re[k] = k == input ? 1.0 : 0.0;
    im[k] = 0.0;
  }
  for (int j = 0; j < 6; j++) {
    double wj = sqrt(modes->lambda[j]);
    /* H = w^2 / (wj^2 - w^2 + 2 i zeta wj w), written as
     * 1 / ((wj/w)^2 - 1 + 2 i zeta wj/w) so that no square overflows. */
    double hr, hi;
    if (w > 0) {
      double q = wj / w, a = q * q - 1.0, b = 2.0 * zeta[j] * q;
      double den = a * a + b * b;
      if (den > 0 && den <= DBL_MAX) {
        hr = a / den;
        hi = -b / den;
      } else if (a == 0 && b == 0) {
        return ISO_ENONFINITE; /* an undamped mode exactly at f: infinite */
      } else if (den > 0) {
        /* Far below the mode (q above ~1e77, or wj / w itself overflowing)
         * the squares overflow: the same H divided through by q^2,
         * s^2 / ((1 - s^2) + 2 i zeta s) with s = w / wj < 1e-77. */
        double s = w / wj, s2 = s * s, c = 1.0 - s2, d = 2.0 * zeta[j] * s;
        double den2 = c * c + d * d;
        hr = s2 * c / den2;
        hi = -s2 * d / den2;
      } else {
        /* a^2 + b^2 underflows (f within 1e-154 of an all but undamped
         * mode): 1 / (a + i b) by Smith's method. */
        double r, t;
        if (fabs(a) >= fabs(b)) {
          r = b / a;
          t = a + b * r;
          hr = 1.0 / t;
          hi = -r / t;
        } else {
          r = a / b;
          t = b + a * r;
          hr = r / t;
          hi = -1.0 / t;
        }
      }
    } else { /* f = 0: H = 0, or the limit f -> 0+ (H = -1) for a rigid mode */
      hr = modes->lambda[j] > 0 ? 0.0 : -1.0;
      hi = 0.0;
    }
    double g = modes->participation[j][input];
    for (int k = 0; k < 6; k++) {
      double c = modes->shape[j][k] * g;
      re[k] += c * hr;
      im[k] += c * hi;
    }
  }
  for (int k = 0; k < 6; k++)
    if (!isfinite(re[k]) || !isfinite(im[k]))
      return ISO_ENONFINITE;
  return ISO_OK;
}

void iso_point_motion(const double cg6[6], const double r[3], double p[3])
{
  /* t + theta x r */
  p[0] = cg6[0] + cg6[4] * r[2] - cg6[5] * r[1];
  p[1] = cg6[1] + cg6[5] * r[0] - cg6[3] * r[2];
  p[2] = cg6[2] + cg6[3] * r[1] - cg6[4] * r[0];
}
