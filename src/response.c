/*
 * response.c - acceleration transmissibility by modal superposition
 * (see isolayout/response.h for the equation and units).
 */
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
      hr = a / den;
      hi = -b / den;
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
  return ISO_OK;
}

void iso_point_motion(const double cg6[6], const double r[3], double p[3])
{
  /* t + theta x r */
  p[0] = cg6[0] + cg6[4] * r[2] - cg6[5] * r[1];
  p[1] = cg6[1] + cg6[5] * r[0] - cg6[3] * r[2];
  p[2] = cg6[2] + cg6[3] * r[1] - cg6[4] * r[0];
}
