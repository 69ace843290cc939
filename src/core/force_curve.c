/*
 * force_curve.c - the total force into the structure over frequency for a
 * sine or psd environment (force_curve_int.h).
 *
 * T = (K + i K_eta + i w C) X is the complex sum of the isolators' forces
 * (and the modal viscous damping's), computed by iso_base_frf() or
 * iso_load_frf() (loads.c) in the model frame.  For a harmonic input the
 * force vector is F(t) = Re(T e^(i w t)): its components peak at
 * different instants when they are out of phase, and the largest
 * magnitude over a period is the major semi-axis of the ellipse it traces
 * (iso__harmonic_peak()).  For a random input each component's PSD is
 * |T_c|^2 times the input's, and their sum is the PSD whose integral is
 * E |F|^2.
 */
#include <math.h>

#include "force_curve_int.h"
#include "isolayout/model.h"
#include "loads_int.h"

double iso__harmonic_peak(const double re[3], const double im[3])
{
  double rr = 0, ii = 0, ri = 0;
  for (int c = 0; c < 3; c++) {
    rr += re[c] * re[c];
    ii += im[c] * im[c];
    ri += re[c] * im[c];
  }
  /* |F(t)|^2 = a/2 + (b/2) cos 2wt - c sin 2wt: its largest value. */
  double a = rr + ii, b = rr - ii;
  return sqrt(0.5 * a + hypot(0.5 * b, ri));
}

iso_status iso__force_curves(const iso_model *m, const iso_modes *md, const double zeta[6],
                             const iso_environment *env, size_t n, const double *f_hz,
                             const double *s, double *const F[4])
{
  if (!m || !md || !zeta || !env || (n && (!f_hz || !s)) || !F ||
      (env->kind != ISO_ENV_SINE && env->kind != ISO_ENV_PSD))
    return ISO_EINVAL;
  const int load = env->input == ISO_INPUT_LOAD, psd = env->kind == ISO_ENV_PSD;
  if (!load && (env->axis < 0 || env->axis > 2))
    return ISO_EINVAL;
  double W[6], g = load ? 1.0 : iso_model_g(m);
  if (load)
    iso__env_wrench(m, env, W);
  for (size_t i = 0; i < n; i++) {
    double xr[6], xi[6], tr[6], ti[6];
    iso_status st = load ? iso_load_frf(m, md, zeta, W, f_hz[i], xr, xi, tr, ti)
                         : iso_base_frf(m, md, zeta, env->axis, f_hz[i], xr, xi, tr, ti);
    if (st != ISO_OK) {
      for (int c = 0; c < 4; c++)
        F[c][i] = NAN;
      continue;
    }
    double re[3], im[3];
    for (int c = 0; c < 3; c++) {
      re[c] = g * tr[c];
      im[c] = g * ti[c];
      double a = hypot(re[c], im[c]);
      F[c][i] = psd ? a * a * s[i] : a * s[i];
    }
    F[3][i] = psd ? F[0][i] + F[1][i] + F[2][i] : s[i] * iso__harmonic_peak(re, im);
  }
  return ISO_OK;
}
