/*
 * response.c - acceleration transmissibility by modal superposition
 * (see isolayout/response.h for the equation and units).
 */
#include <complex.h>
#include <float.h>
#include <math.h>
#include <string.h>

#include <lapacke.h>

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

/* ---- hysteretic damping (see response.h) ---------------------------------- */

int iso_modes_loss_matrix(const iso_model *m, const iso_modes *modes, double H[6][6])
{
  memset(H, 0, 36 * sizeof(double));
  if (!iso_model_has_loss(m))
    return 0;
  double KE[6][6], P[6][6];
  iso_model_loss_matrix(m, KE);
  /* P = K_eta Phi^T (column k: K_eta phi_k), then H = Phi P. */
  for (int i = 0; i < 6; i++)
    for (int k = 0; k < 6; k++) {
      double v = 0;
      for (int l = 0; l < 6; l++)
        v += KE[i][l] * modes->shape[k][l];
      P[i][k] = v;
    }
  for (int j = 0; j < 6; j++)
    for (int k = 0; k < 6; k++) {
      double v = 0;
      for (int l = 0; l < 6; l++)
        v += modes->shape[j][l] * P[l][k];
      H[j][k] = v;
    }
  /* Symmetric by construction; keep it exactly so. */
  for (int j = 0; j < 6; j++)
    for (int k = j + 1; k < 6; k++)
      H[j][k] = H[k][j] = 0.5 * (H[j][k] + H[k][j]);
  return 1;
}

int iso_modal_loss_solve(const double lambda[6], const double c2[6], const double H[6][6],
                         const double g[6], double w, double qr[6], double qi[6])
{
  lapack_complex_double A[36], b[6];
  lapack_int ipiv[6];
  const double w2 = w * w;
  for (int j = 0; j < 6; j++) {
    for (int k = 0; k < 6; k++)
      A[6 * j + k] = (j == k ? lambda[j] - w2 : 0.0) +
                     I * (H[j][k] + (j == k ? c2[j] * w : 0.0));
    b[j] = -g[j];
  }
  lapack_int info = LAPACKE_zgesv_work(LAPACK_ROW_MAJOR, 6, 1, A, 6, ipiv, b, 1);
  if (info != 0)
    return -1;
  for (int j = 0; j < 6; j++) {
    qr[j] = creal(b[j]);
    qi[j] = cimag(b[j]);
    if (!isfinite(qr[j]) || !isfinite(qi[j]))
      return -1;
  }
  return 0;
}

iso_status iso_transmissibility_loss(const iso_modes *modes, const double zeta[6],
                                     const double H[6][6], int input, double f_hz,
                                     double re[6], double im[6])
{
  if (!H || input < 0 || input > 2 || !isfinite(f_hz) || f_hz < 0 || f_hz == 0)
    return iso_transmissibility(modes, zeta, input, f_hz, re, im);
  const double w = 2.0 * 3.14159265358979323846 * f_hz;
  double c2[6], g[6], qr[6], qi[6];
  for (int j = 0; j < 6; j++) {
    c2[j] = 2.0 * zeta[j] * sqrt(modes->lambda[j]);
    g[j] = modes->participation[j][input];
  }
  if (iso_modal_loss_solve(modes->lambda, c2, H, g, w, qr, qi))
    return ISO_ENONFINITE;
  /* T_k = e_dk + sum_j phi_jk (-w^2 q_j) */
  for (int k = 0; k < 6; k++) {
    double a = k == input ? 1.0 : 0.0, b = 0.0;
    for (int j = 0; j < 6; j++) {
      a -= w * w * modes->shape[j][k] * qr[j];
      b -= w * w * modes->shape[j][k] * qi[j];
    }
    re[k] = a;
    im[k] = b;
    if (!isfinite(a) || !isfinite(b))
      return ISO_ENONFINITE;
  }
  return ISO_OK;
}
