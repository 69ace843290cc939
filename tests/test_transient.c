/*
 * test_transient.c - tests of the modal transient integrator
 * (iso__modal_transient, src/core/transient.c).
 *
 * Known answers come from outside the integrator:
 *   - the analytic response of x'' + 2 zeta w x' + w^2 x = -Gamma u(t) to a
 *     piecewise-linear u, written as a sum of step and ramp responses
 *     (u = u_0 H(t) + sum_i ds_i (t - t_i)_+, ds_i the slope changes).  The
 *     unit-ramp response from rest is
 *       x_r(t) = t/w^2 - 2 zeta/w^3 + e^(-zeta w t) [2 zeta/w^3 cos w_d t
 *                + (2 zeta^2 - 1)/(w^2 w_d) sin w_d t],
 *       x_r'(t) = 1/w^2 - e^(-zeta w t) [cos w_d t / w^2 + zeta sin w_d t / (w w_d)]
 *     (particular part t/w^2 - 2 zeta/w^3 plus the homogeneous part fitted
 *     to x(0) = x'(0) = 0), and the unit-step response is x_s = x_r',
 *     x_s' = e^(-zeta w t) sin(w_d t)/w_d.  For w t <= 2 the closed forms
 *     cancel, so the reference uses the Taylor series from the ODE itself:
 *     x_r^(n)(0) = r_n with r_0 = r_1 = r_2 = 0, r_3 = 1,
 *     r_n = -2 zeta w r_n-1 - w^2 r_n-2.  The reference is evaluated in
 *     long double (64-bit significand on x86-64), so its own rounding is
 *     ~1e-19 relative even where the superposition cancels;
 *   - rigid modes: x = -Gamma times the double integral of u (t^3/6 for a
 *     unit ramp);
 *   - the half-sine base pulse on an undamped SDOF (Duhamel integral):
 *     during the pulse (tau / T_n = 1.5) the peak is
 *     sin(2 pi k r / (1 + r)) / (1 - r) Gamma A / w^2, r = T_n / (2 tau),
 *     k = 1 (1.5 Gamma A / w^2 at t = tau/2); after it the residual
 *     amplitude is 4 rho |cos(pi rho)| / |1 - 4 rho^2| Gamma A / w^2,
 *     rho = tau / T_n (derivation at half_sine_residual_undamped);
 *   - damped free vibration: sqrt(x^2 + ((x' + zeta w x)/w_d)^2) decays
 *     exactly as e^(-zeta w t).
 *
 * Tolerances: the integrator is exact for piecewise-linear input, so the
 * comparisons with the analytic answers allow rounding only: per step the
 * state update rounds by ~eps relative to the state, which accumulates
 * over n steps as ~sqrt(n) eps (a random walk; systematic growth would be
 * ~n eps).  TOL_EXACT = 1e-12 relative to the record's peak covers
 * n = 2e5 samples with margin (sqrt(2e5) eps = 1e-13).  "Peak" is the peak
 * state in the energy norm: max(peak |x|, peak |x'| / w) for x and w times
 * that for x'.  A rounding of x feeds x' as w times itself, so under an
 * unbounded ramp, where x ~ t / w^2 grows while x' stays ~1 / w^2, the
 * error of x' is ~eps w peak |x| and not ~eps peak |x'|.  Single steps
 * allow (4 + theta) 4 eps: the roundings of w h and of the phase
 * w_d h = sqrt(1 - zeta^2) w h shift the phase by ~theta eps, the
 * answer's own sensitivity to a relative eps change of h.  The half-sine
 * cases measure the O(h^2) error of the piecewise-linear approximation of a
 * sine, not rounding.
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "env_int.h"
#include "isolayout/modal.h"
#include "isolayout/model.h"
#include "test.h"

#define PI 3.14159265358979323846
#define PIL 3.141592653589793238462643383279502884L
#define TOL_EXACT 1e-12
/* Below this w t the reference uses the Taylor series (its closed forms
 * lose up to (w t)^-3 to cancellation, still < 1e-18 in long double). */
#define REF_SERIES_WT 2.0L
#define REF_SERIES_MAX 200
#define REF_SERIES_TOL 1e-22L /* well below the long double epsilon, 1.1e-19 */

/* ---- reference: the analytic SDOF response (long double) ----------------- */

/* Unit-ramp (xr, vr) and unit-step (xs, vs) responses at time tau >= 0 of
 * x'' + 2 zeta w x' + w^2 x = f, from rest. */
static void ref_unit(long double tau, long double w, long double zeta, long double *xr,
                     long double *vr, long double *xs, long double *vs)
{
  if (w * tau <= REF_SERIES_WT) {
    /* Taylor series: x_r = sum r_n tau^n / n!, x_s = x_r', x_s' = x_r''. */
    long double r2 = 0, r1 = 1; /* r_n-1, r_n at n = 3 */
    long double p0 = tau * tau * tau / 6, p1 = tau * tau / 2, p2 = tau; /* tau^n/n!, ^(n-1)/(n-1)!, ^(n-2)/(n-2)! */
    long double sxr = 0, svr = 0, svs = 0;
    for (int n = 3; n < REF_SERIES_MAX; n++) {
      sxr += r1 * p0;
      svr += r1 * p1;
      svs += r1 * p2;
      long double rn = -2 * zeta * w * r1 - w * w * r2;
      r2 = r1;
      r1 = rn;
      p0 *= tau / (n + 1);
      p1 *= tau / n;
      p2 *= tau / (n - 1);
      /* The next two terms are bounded by (|r_n+1| + w |r_n|) times the
       * next power (w tau <= 2): stop when that is negligible. */
      long double bound = fabsl(r1) + w * fabsl(r2);
      if (bound * p2 <= REF_SERIES_TOL * fabsl(svs) && bound * p1 <= REF_SERIES_TOL * fabsl(svr))
        break;
    }
    *xr = sxr;
    *vr = svr;
    *xs = svr;
    *vs = svs;
    return;
  }
  long double wd = w * sqrtl((1 - zeta) * (1 + zeta));
  long double e = expl(-zeta * w * tau), c = cosl(wd * tau), s = sinl(wd * tau);
  long double w2 = w * w, w3 = w2 * w;
  *xr = tau / w2 - 2 * zeta / w3 + e * (2 * zeta / w3 * c + (2 * zeta * zeta - 1) / (w2 * wd) * s);
  *vr = 1 / w2 - e * (c / w2 + zeta * s / (w * wd));
  *xs = *vr;
  *vs = e * s / wd;
}

/* The piecewise-linear input through (t[k], a[k]) as
 * u(t) = a_0 H(t - t_0) + sum_i ds_i (t - t_i)_+: its slope changes. */
typedef struct kinks {
  size_t n;
  long double t0, a0;
  long double *t, *ds; /* [n] */
} kinks;

static kinks kinks_from_samples(const double *t, const double *a, size_t n)
{
  kinks K;
  K.n = 0;
  K.t0 = t[0];
  K.a0 = a[0];
  K.t = calloc(n, sizeof *K.t);
  K.ds = calloc(n, sizeof *K.ds);
  if (!K.t || !K.ds) {
    fprintf(stderr, "out of memory\n");
    exit(2);
  }
  long double slope_prev = 0;
  for (size_t k = 0; k + 1 < n; k++) {
    long double slope = ((long double)a[k + 1] - a[k]) / ((long double)t[k + 1] - t[k]);
    if (slope != slope_prev) {
      K.t[K.n] = t[k];
      K.ds[K.n] = slope - slope_prev;
      K.n++;
    }
    slope_prev = slope;
  }
  return K;
}

static void kinks_free(kinks *K)
{
  free(K->t);
  free(K->ds);
}

/* Response at time tt >= t_0 to the input K, from rest at t_0, of
 * x'' + 2 zeta w x' + w^2 x = -gamma u. */
static void ref_sdof(const kinks *K, double w, double zeta, double gamma, double tt, double *x,
                     double *v)
{
  long double sx = 0, sv = 0, xr, vr, xs, vs;
  ref_unit((long double)tt - K->t0, w, zeta, &xr, &vr, &xs, &vs);
  sx += K->a0 * xs;
  sv += K->a0 * vs;
  for (size_t i = 0; i < K->n && K->t[i] < tt; i++) {
    ref_unit((long double)tt - K->t[i], w, zeta, &xr, &vr, &xs, &vs);
    sx += K->ds[i] * xr;
    sv += K->ds[i] * vr;
  }
  *x = (double)(-gamma * sx);
  *v = (double)(-gamma * sv);
}

/* ---- helpers ---------------------------------------------------------------- */

/* One mode (mode 0; the others have no participation along axis 0). */
static iso_modes one_mode(double w, double gamma)
{
  iso_modes md;
  memset(&md, 0, sizeof md);
  md.lambda[0] = w * w;
  for (int j = 1; j < 6; j++)
    md.lambda[j] = (double)(j + 1) * (w + 1);
  md.participation[0][0] = gamma;
  return md;
}

typedef struct record {
  size_t n;
  double *t, *a, *q, *qd; /* t, a [n]; q, qd [6 n] */
} record;

static record rec_new(size_t n)
{
  record r;
  r.n = n;
  r.t = calloc(n, sizeof *r.t);
  r.a = calloc(n, sizeof *r.a);
  r.q = calloc(6 * n, sizeof *r.q);
  r.qd = calloc(6 * n, sizeof *r.qd);
  if (!r.t || !r.a || !r.q || !r.qd) {
    fprintf(stderr, "out of memory\n");
    exit(2);
  }
  return r;
}

static void rec_free(record *r)
{
  free(r->t);
  free(r->a);
  free(r->q);
  free(r->qd);
}

/* Sample times t[0] = 0, steps h (uniform) or h * U(1 - jitter, 1 + jitter). */
static void make_times(double *t, size_t n, double h, double jitter, uint64_t *seed)
{
  t[0] = 0;
  for (size_t k = 1; k < n; k++)
    t[k] = t[k - 1] + (jitter > 0 ? h * test_uniform(seed, 1 - jitter, 1 + jitter) : h);
}

/* Largest |q - ref| over the record for mode j, relative to the peak |ref|,
 * for displacement and velocity; compares with ref_sdof at every sample. */
static void compare_mode(const record *r, int j, double w, double zeta, double gamma,
                         double *err_x, double *err_v)
{
  double ex = 0, ev = 0, px = 0, pv = 0;
  kinks K = kinks_from_samples(r->t, r->a, r->n);
  for (size_t k = 0; k < r->n; k++) {
    double x, v;
    ref_sdof(&K, w, zeta, gamma, r->t[k], &x, &v);
    ex = fmax(ex, fabs(r->q[(size_t)j * r->n + k] - x));
    ev = fmax(ev, fabs(r->qd[(size_t)j * r->n + k] - v));
    px = fmax(px, fabs(x));
    pv = fmax(pv, fabs(v));
  }
  kinks_free(&K);
  /* Scale: the peak state in the energy norm, (x, x'/w) together (see the
   * file comment); a rigid mode has no such norm: each its own peak. */
  double sx = w > 0 ? fmax(px, pv / w) : px, sv = w > 0 ? fmax(pv, w * px) : pv;
  *err_x = sx > 0 ? ex / sx : ex;
  *err_v = sv > 0 ? ev / sv : ev;
}

static void report(const char *what, double ex, double ev)
{
  if (getenv("ISO_TEST_MARGINS"))
    printf("  %-44s x %.3g  x' %.3g (relative to peak)\n", what, ex, ev);
}

/* The SDOF under input kind on a record of n samples, steps theta / w. */
enum input_kind { INPUT_RAMP, INPUT_STEEP_RAMP };

static void run_sdof(enum input_kind kind, double w, double zeta, double theta, double jitter,
                     size_t n, uint64_t seed)
{
  const double gamma = 1.7382;
  record r = rec_new(n);
  double h = theta / w;
  if (kind == INPUT_RAMP) {
    make_times(r.t, n, h, jitter, &seed);
    for (size_t k = 0; k < n; k++)
      r.a[k] = r.t[k]; /* unit ramp, 1 length/s^3 */
  } else {
    /* 0 -> 1 over a rise time of 1/200 of the natural period, then held:
     * t[1] is the knee, the rest as make_times. */
    double rise = 2 * PI / w / 200;
    r.t[0] = 0;
    make_times(r.t + 1, n - 1, h, jitter, &seed);
    for (size_t k = 1; k < n; k++)
      r.t[k] += rise;
    r.a[0] = 0;
    for (size_t k = 1; k < n; k++)
      r.a[k] = 1;
  }
  iso_modes md = one_mode(w, gamma);
  double z6[6] = {zeta, 0.1, 0.1, 0.1, 0.1, 0.1};
  iso__modal_transient(&md, z6, 0, r.t, r.a, n, r.q, r.qd);
  double ex, ev;
  compare_mode(&r, 0, w, zeta, gamma, &ex, &ev);
  char what[80];
  snprintf(what, sizeof what, "%s zeta %g theta %g jitter %g n %zu",
           kind == INPUT_RAMP ? "ramp" : "steep", zeta, theta, jitter, n);
  report(what, ex, ev);
  ASSERT_NEAR(ex, 0, TOL_EXACT);
  ASSERT_NEAR(ev, 0, TOL_EXACT);
  /* The other modes have no participation: exactly zero. */
  for (size_t k = 0; k < 5 * n; k++)
    if (r.q[n + k] != 0 || r.qd[n + k] != 0) {
      FAILF("mode %zu not zero", 1 + k / n);
      break;
    }
  rec_free(&r);
}

/* Periods of the record for a given step theta: n = periods 2 pi / theta. */
static size_t samples_for(double periods, double theta)
{
  return (size_t)(periods * 2 * PI / theta) + 2;
}

/* ---- SDOF closed form: unit ramp ----------------------------------------- */

static void ramp_undamped_uniform(void)
{
  const double w = 2 * PI * 3.17;
  run_sdof(INPUT_RAMP, w, 0.0, 0.05, 0, samples_for(6, 0.05), 1);
  run_sdof(INPUT_RAMP, w, 0.0, 0.7, 0, samples_for(6, 0.7), 1);
  run_sdof(INPUT_RAMP, w, 0.0, 1.3, 0, samples_for(6, 1.3), 1);
}

static void ramp_damped_uniform(void)
{
  const double w = 2 * PI * 11.3;
  const double zetas[] = {0.02, 0.05, 0.3, 0.7, 0.995};
  for (size_t i = 0; i < sizeof zetas / sizeof zetas[0]; i++) {
    run_sdof(INPUT_RAMP, w, zetas[i], 0.05, 0, samples_for(6, 0.05), 2);
    run_sdof(INPUT_RAMP, w, zetas[i], 1.7, 0, samples_for(6, 1.7), 2);
  }
}

static void ramp_nonuniform_random(void)
{
  const double w = 2 * PI * 0.731;
  const double zetas[] = {0.0, 0.04, 0.5};
  for (size_t i = 0; i < sizeof zetas / sizeof zetas[0]; i++) {
    /* Steps straddle the series / closed-form boundary theta = 1. */
    run_sdof(INPUT_RAMP, w, zetas[i], 1.0, 0.7, samples_for(8, 1.0), 3 + i);
    run_sdof(INPUT_RAMP, w, zetas[i], 0.02, 0.7, samples_for(8, 0.02), 3 + i);
    run_sdof(INPUT_RAMP, w, zetas[i], 5.0, 0.9, samples_for(40, 5.0), 3 + i);
  }
}

/* w h = 1e-4: the closed forms would lose 1/theta^3 = 1e12 here, and a
 * rounding of Phi11 alone would shift the frequency by eps / theta^2. */
static void ramp_small_steps(void)
{
  const double w = 2 * PI * 57.1;
  run_sdof(INPUT_RAMP, w, 0.0, 1e-4, 0, samples_for(2, 1e-4), 4);
  run_sdof(INPUT_RAMP, w, 0.05, 1e-4, 0, samples_for(2, 1e-4), 4);
  run_sdof(INPUT_RAMP, w, 0.05, 1e-4, 0.5, samples_for(2, 1e-4), 5);
}

/* w h = 10: steps longer than the period. */
static void ramp_large_steps(void)
{
  const double w = 2 * PI * 0.0913;
  run_sdof(INPUT_RAMP, w, 0.0, 10, 0, 400, 6);
  run_sdof(INPUT_RAMP, w, 0.05, 10, 0, 400, 6);
  run_sdof(INPUT_RAMP, w, 0.05, 10, 0.5, 400, 7);
}

/* ---- SDOF closed form: step-like steep ramp ---------------------------------- */

static void steep_ramp_uniform(void)
{
  const double w = 2 * PI * 23.9;
  run_sdof(INPUT_STEEP_RAMP, w, 0.0, 0.03, 0, samples_for(5, 0.03), 8);
  run_sdof(INPUT_STEEP_RAMP, w, 0.08, 0.03, 0, samples_for(5, 0.03), 8);
}

static void steep_ramp_nonuniform_random(void)
{
  const double w = 2 * PI * 23.9;
  run_sdof(INPUT_STEEP_RAMP, w, 0.0, 0.3, 0.8, samples_for(5, 0.3), 9);
  run_sdof(INPUT_STEEP_RAMP, w, 0.08, 0.3, 0.8, samples_for(5, 0.3), 9);
}

static void steep_ramp_small_and_large_steps(void)
{
  const double w = 2 * PI * 4.41;
  run_sdof(INPUT_STEEP_RAMP, w, 0.0, 1e-4, 0, samples_for(2, 1e-4), 10);
  run_sdof(INPUT_STEEP_RAMP, w, 0.03, 1e-4, 0, samples_for(2, 1e-4), 10);
  run_sdof(INPUT_STEEP_RAMP, w, 0.0, 10, 0, 300, 10);
  run_sdof(INPUT_STEEP_RAMP, w, 0.03, 10, 0.5, 300, 11);
}

/* ---- one or two steps from rest, every theta -------------------------------- */

/* A single step of every length from theta = 1e-8 to 1e3, and a second step
 * of a different length with a different slope: each step's coefficients
 * against the analytic answer, where the error of a long record would hide
 * in its accumulated rounding.  Tolerance: (4 + theta) 4 eps relative to
 * the peak of |x| (of |x'|) over the two steps (see the file comment). */
static void single_steps_all_theta(void)
{
  const double zetas[] = {0.0, 1e-9, 0.02, 0.3, 0.7071, 0.99, 0.999999};
  const double w = 2 * PI * 1.93, gamma = -0.8317;
  double worst = 0;
  for (size_t iz = 0; iz < sizeof zetas / sizeof zetas[0]; iz++)
    for (double lt = -8; lt <= 3.0001; lt += 0.125) {
      double theta = pow(10, lt);
      double t[3] = {0, theta / w, theta / w * 2.37};
      double a[3] = {0.3, 1.9, -0.6};
      double q[18], qd[18];
      iso_modes md = one_mode(w, gamma);
      double z6[6] = {zetas[iz], 0, 0, 0, 0, 0};
      iso__modal_transient(&md, z6, 0, t, a, 3, q, qd);
      double px = 0, pv = 0, ex = 0, ev = 0;
      kinks K = kinks_from_samples(t, a, 3);
      for (int k = 1; k < 3; k++) {
        double x, v;
        ref_sdof(&K, w, zetas[iz], gamma, t[k], &x, &v);
        px = fmax(px, fabs(x));
        pv = fmax(pv, fabs(v));
        ex = fmax(ex, fabs(q[k] - x));
        ev = fmax(ev, fabs(qd[k] - v));
      }
      kinks_free(&K);
      double e = fmax(ex / px, ev / pv) / DBL_EPSILON / (4 + theta);
      if (e > worst)
        worst = e;
      if (!(e <= 4))
        FAILF("theta %g zeta %g: error %.3g (4 + theta) eps (x %.3g, x' %.3g relative)", theta,
              zetas[iz], e, ex / px, ev / pv);
    }
  if (getenv("ISO_TEST_MARGINS"))
    printf("  worst single-step error %.3g (4 + theta) eps\n", worst);
}

/* ---- half-sine pulse on an undamped SDOF ----------------------------------- */

/* Half-sine base pulse of peak A and duration tau, n_pulse steps over the
 * pulse, then n_after further steps of the same length with a = 0.  r gets
 * the record (caller frees). */
static record half_sine_record(double w, double gamma, double A, double tau, size_t n_pulse,
                               size_t n_after)
{
  size_t n = n_pulse + n_after + 1;
  record r = rec_new(n);
  double h = tau / (double)n_pulse;
  for (size_t k = 0; k < n; k++) {
    r.t[k] = h * (double)k;
    r.a[k] = k < n_pulse ? A * sin(PI * (double)k / (double)n_pulse) : 0.0;
  }
  iso_modes md = one_mode(w, gamma);
  double z6[6] = {0};
  iso__modal_transient(&md, z6, 0, r.t, r.a, n, r.q, r.qd);
  return r;
}

/* Residual (after-pulse) amplitude of the undamped SDOF.  By Duhamel, for
 * t >= tau, x(t) = -(Gamma / w) int_0^tau a(s) sin w(t - s) ds, whose
 * amplitude is (Gamma / w) |int_0^tau a(s) e^(-i w s) ds|.  With
 * a = A sin(W s), W = pi / tau:
 *   int_0^tau sin(W s) e^(-i w s) ds = W (1 + e^(-i w tau)) / (W^2 - w^2),
 * |1 + e^(-i w tau)| = 2 |cos(w tau / 2)|, so
 *   R w^2 / (Gamma A) = 2 w W |cos(w tau/2)| / |W^2 - w^2|
 *                     = 4 rho |cos(pi rho)| / |1 - 4 rho^2|,  rho = tau / T_n.
 * The computed amplitude is sqrt(x^2 + (x'/w)^2) at any sample after the
 * pulse (the free vibration's invariant). */
static void half_sine_residual_undamped(void)
{
  const double fn = 7.3, w = 2 * PI * fn, gamma = 1.213, A = 9.80665 * 31.7;
  const double rho = 0.3, tau = rho / fn;
  const double exact = gamma * A / (w * w) * 4 * rho * fabs(cos(PI * rho)) /
                       fabs(1 - 4 * rho * rho);
  double err[4];
  size_t npulse[4] = {100, 200, 400, 800};
  for (int i = 0; i < 4; i++) {
    record r = half_sine_record(w, gamma, A, tau, npulse[i], npulse[i] / 2);
    /* The invariant is the same at every sample after the pulse. */
    double R0 = 0;
    for (size_t k = npulse[i]; k < r.n; k++) {
      double R = hypot(r.q[k], r.qd[k] / w);
      if (k == npulse[i])
        R0 = R;
      ASSERT_NEAR(R, R0, 16 * DBL_EPSILON * R0);
    }
    err[i] = R0 / exact - 1;
    if (getenv("ISO_TEST_MARGINS"))
      printf("  residual n %zu: relative error %.4g\n", npulse[i], err[i]);
    rec_free(&r);
  }
  /* O(h^2): the error falls by 4 per halving of h; at 100 steps it is a
   * few (pi/100)^2 / 12 (the interpolation error's weight). */
  ASSERT_TRUE(fabs(err[0]) < 1e-3);
  for (int i = 0; i + 1 < 4; i++)
    ASSERT_NEAR(err[i] / err[i + 1], 4.0, 0.05);
}

/* Peak during the pulse, tau / T_n = 1.5: x(t) = -Gamma A (sin W t - (W/w)
 * sin w t) / (w^2 - W^2) has its stationary points at t_k = 2 pi k / (w + W);
 * with r = W / w = T_n / (2 tau) = 1/3 the first, t_1 = tau / 2, gives
 * |x| = sin(2 pi r / (1 + r)) / (1 - r) Gamma A / w^2 = 1.5 Gamma A / w^2
 * (t_2 = tau gives 0), and the residual 4 rho cos(pi rho)/(1 - 4 rho^2) is
 * 0.  n_pulse is even so t = tau / 2 is a sample.  The residual stays 0 for
 * the sampled pulse too (not merely O(h^2)): the residual amplitude is
 * |transform of the piecewise-linear input at w|, which is the sample sum
 * sum_k sin(pi k/N) e^(-i w h k) times the transform of one hat, and with
 * w h = 3 pi / N the sum splits into geometric sums of e^(-2 pi i k/N) and
 * e^(-4 pi i k/N) over a whole period: 0. */
static void half_sine_primary_undamped(void)
{
  const double fn = 2.9, w = 2 * PI * fn, gamma = 0.917, A = 386.089 * 12.4;
  const double rho = 1.5, tau = rho / fn, scale = gamma * A / (w * w);
  const double r_ratio = 1 / (2 * rho);
  const double exact = sin(2 * PI * r_ratio / (1 + r_ratio)) / (1 - r_ratio) * scale;
  ASSERT_NEAR(exact / scale, 1.5, 4 * DBL_EPSILON);
  double err[4], res[4];
  size_t npulse[4] = {100, 200, 400, 800};
  for (int i = 0; i < 4; i++) {
    record r = half_sine_record(w, gamma, A, tau, npulse[i], 10);
    double peak = 0;
    for (size_t k = 0; k <= npulse[i]; k++)
      peak = fmax(peak, fabs(r.q[k]));
    double mid = fabs(r.q[npulse[i] / 2]);
    err[i] = mid / exact - 1;
    /* The largest sample is the one at tau/2 (or within O(h^2) of it). */
    ASSERT_NEAR(peak, mid, 2 * fabs(err[i]) * exact);
    res[i] = hypot(r.q[npulse[i]], r.qd[npulse[i]] / w) / scale;
    if (getenv("ISO_TEST_MARGINS"))
      printf("  primary n %zu: peak relative error %.4g, residual %.4g\n", npulse[i], err[i],
             res[i]);
    rec_free(&r);
  }
  ASSERT_TRUE(fabs(err[0]) < 1e-3);
  for (int i = 0; i < 4; i++)
    ASSERT_NEAR(res[i], 0, TOL_EXACT);
  for (int i = 0; i + 1 < 4; i++)
    ASSERT_NEAR(err[i] / err[i + 1], 4.0, 0.05);
}

/* ---- exactness for piecewise-linear input ------------------------------------ */

/* Six modes spanning theta = 0 (rigid) to ~100 per coarse step. */
static iso_modes six_modes(void)
{
  iso_modes md;
  memset(&md, 0, sizeof md);
  const double f_hz[6] = {0, 0.0131, 0.917, 4.33, 61.7, 1093.0};
  const double gam[6] = {1.31, -0.772, 2.05, 0.0413, -1.57, 0.618};
  for (int j = 0; j < 6; j++) {
    double w = 2 * PI * f_hz[j];
    md.lambda[j] = w * w;
    md.freq_hz[j] = f_hz[j];
    md.participation[j][1] = gam[j];
    md.participation[j][0] = 0.5 * gam[j] + 0.1;
  }
  md.n_rigid = 1;
  return md;
}
static const double six_zeta[6] = {0.2, 0.0, 0.05, 0.61, 0.013, 0.33};

/* A coarse random piecewise-linear input, integrated on its own samples and
 * with every step cut into 1..5 random pieces (the input interpolated
 * linearly at the cuts): both are exact, so they agree at the coarse
 * samples to rounding, and both match the analytic reference. */
static void piecewise_linear_subdivision_exact(void)
{
  uint64_t seed = 12;
  iso_modes md = six_modes();
  const size_t nc = 60;
  record c = rec_new(nc);
  make_times(c.t, nc, 0.0173, 0.9, &seed);
  for (size_t k = 0; k < nc; k++)
    c.a[k] = test_uniform(&seed, -30, 30);
  size_t cap = 5 * (nc - 1) + 1;
  record f = rec_new(cap);
  size_t *at = calloc(nc, sizeof *at); /* index of coarse sample k in f */
  ASSERT_TRUE(at != NULL);
  if (!at)
    return;
  size_t nf = 0;
  for (size_t k = 0; k + 1 < nc; k++) {
    at[k] = nf;
    int pieces = 1 + (int)(test_rng_next(&seed) % 5);
    double cuts[5];
    cuts[0] = 0;
    for (int p = 1; p < pieces; p++)
      cuts[p] = test_uniform(&seed, 0, 1);
    /* Sort the cuts (insertion sort of at most 5). */
    for (int p = 1; p < pieces; p++)
      for (int q = p; q > 0 && cuts[q] < cuts[q - 1]; q--) {
        double tmp = cuts[q];
        cuts[q] = cuts[q - 1];
        cuts[q - 1] = tmp;
      }
    for (int p = 0; p < pieces; p++) {
      double s = cuts[p];
      f.t[nf] = p == 0 ? c.t[k] : c.t[k] + s * (c.t[k + 1] - c.t[k]);
      f.a[nf] = p == 0 ? c.a[k] : c.a[k] + s * (c.a[k + 1] - c.a[k]);
      nf++;
    }
  }
  at[nc - 1] = nf;
  f.t[nf] = c.t[nc - 1];
  f.a[nf] = c.a[nc - 1];
  nf++;
  f.n = nf;
  for (int axis = 0; axis < 2; axis++) {
    iso__modal_transient(&md, six_zeta, axis, c.t, c.a, nc, c.q, c.qd);
    iso__modal_transient(&md, six_zeta, axis, f.t, f.a, nf, f.q, f.qd);
    for (int j = 0; j < 6; j++) {
      double px = 0, pv = 0, ex = 0, ev = 0;
      for (size_t k = 0; k < nc; k++) {
        double xc = c.q[(size_t)j * nc + k], vc = c.qd[(size_t)j * nc + k];
        double xf = f.q[(size_t)j * nf + at[k]], vf = f.qd[(size_t)j * nf + at[k]];
        px = fmax(px, fabs(xc));
        pv = fmax(pv, fabs(vc));
        ex = fmax(ex, fabs(xc - xf));
        ev = fmax(ev, fabs(vc - vf));
      }
      if (getenv("ISO_TEST_MARGINS"))
        printf("  axis %d mode %d coarse vs subdivided: x %.3g x' %.3g\n", axis, j, ex / px,
               ev / pv);
      ASSERT_NEAR(ex / px, 0, TOL_EXACT);
      ASSERT_NEAR(ev / pv, 0, TOL_EXACT);
      /* And the coarse run against the analytic answer. */
      double w = sqrt(md.lambda[j]), ex2, ev2;
      compare_mode(&c, j, w, six_zeta[j], md.participation[j][axis], &ex2, &ev2);
      report("coarse vs analytic", ex2, ev2);
      ASSERT_NEAR(ex2, 0, TOL_EXACT);
      ASSERT_NEAR(ev2, 0, TOL_EXACT);
    }
  }
  free(at);
  rec_free(&c);
  rec_free(&f);
}

/* ---- rigid-body mode ----------------------------------------------------------- */

/* lambda = 0: x'' = -Gamma u whatever zeta; a unit ramp gives
 * x = -Gamma t^3 / 6, x' = -Gamma t^2 / 2. */
static void rigid_mode_ramp_cubic(void)
{
  uint64_t seed = 13;
  const size_t n = 5000;
  const double gamma = 2.385;
  record r = rec_new(n);
  make_times(r.t, n, 0.00731, 0.8, &seed);
  for (size_t k = 0; k < n; k++)
    r.a[k] = r.t[k];
  iso_modes md = one_mode(0.0, gamma);
  double z6[6] = {0.37, 0, 0, 0, 0, 0};
  iso__modal_transient(&md, z6, 0, r.t, r.a, n, r.q, r.qd);
  double px = 0, pv = 0, ex = 0, ev = 0;
  for (size_t k = 0; k < n; k++) {
    long double tk = r.t[k];
    double x = (double)(-gamma * tk * tk * tk / 6), v = (double)(-gamma * tk * tk / 2);
    px = fmax(px, fabs(x));
    pv = fmax(pv, fabs(v));
    ex = fmax(ex, fabs(r.q[k] - x));
    ev = fmax(ev, fabs(r.qd[k] - v));
  }
  report("rigid ramp vs -Gamma t^3/6", ex / px, ev / pv);
  ASSERT_NEAR(ex / px, 0, TOL_EXACT);
  ASSERT_NEAR(ev / pv, 0, TOL_EXACT);
  rec_free(&r);
}

/* A rigid mode under a random piecewise-linear input: the double integral
 * segment by segment, x(t_k + s) = x_k + s x'_k - Gamma (a_k s^2/2 +
 * (a_k+1 - a_k) s^3 / (6 h)), accumulated in long double. */
static void rigid_mode_random_input(void)
{
  uint64_t seed = 14;
  const size_t n = 3000;
  const double gamma = -0.6137;
  record r = rec_new(n);
  make_times(r.t, n, 0.0119, 0.9, &seed);
  for (size_t k = 0; k < n; k++)
    r.a[k] = test_uniform(&seed, -40, 40);
  iso_modes md = one_mode(0.0, gamma);
  double z6[6] = {0.05, 0, 0, 0, 0, 0};
  iso__modal_transient(&md, z6, 0, r.t, r.a, n, r.q, r.qd);
  long double x = 0, v = 0;
  double px = 0, pv = 0, ex = 0, ev = 0;
  for (size_t k = 0; k + 1 < n; k++) {
    long double h = (long double)r.t[k + 1] - r.t[k];
    long double a0 = r.a[k], a1 = r.a[k + 1];
    x += h * v - gamma * (a0 * h * h / 2 + (a1 - a0) * h * h / 6);
    v += -gamma * h * (a0 + a1) / 2;
    px = fmax(px, fabs((double)x));
    pv = fmax(pv, fabs((double)v));
    ex = fmax(ex, fabs(r.q[k + 1] - (double)x));
    ev = fmax(ev, fabs(r.qd[k + 1] - (double)v));
  }
  report("rigid random input", ex / px, ev / pv);
  ASSERT_NEAR(ex / px, 0, TOL_EXACT);
  ASSERT_NEAR(ev / pv, 0, TOL_EXACT);
  rec_free(&r);
}

/* ---- several modes ---------------------------------------------------------------- */

/* A small asymmetric layout solved by iso_modal_solve: every mode's q equals
 * the SDOF answer with its own w, zeta and Gamma_j,axis, for each input
 * axis. */
static void multimode_model_matches_sdof(void)
{
  iso_model *m = iso_model_new(ISO_UNITS_SI);
  ASSERT_TRUE(m != NULL);
  if (!m)
    return;
  const double J[3][3] = {{1.73, 0.11, -0.05}, {0.11, 2.41, 0.07}, {-0.05, 0.07, 2.96}};
  const double cg[3] = {0.013, -0.021, 0.117};
  ASSERT_EQ_INT(iso_model_set_mass(m, 23.8), ISO_OK);
  ASSERT_EQ_INT(iso_model_set_inertia(m, J), ISO_OK);
  ASSERT_EQ_INT(iso_model_set_cg(m, cg), ISO_OK);
  const double pos[4][3] = {{0.21, 0.17, 0}, {-0.19, 0.16, 0.01}, {-0.2, -0.18, 0}, {0.23, -0.15, 0.02}};
  const double k[4][3] = {{3.1e4, 2.9e4, 8.3e4}, {2.7e4, 3.3e4, 7.1e4}, {3.5e4, 3.0e4, 9.2e4}, {2.6e4, 2.8e4, 6.4e4}};
  for (int i = 0; i < 4; i++) {
    iso_isolator iso;
    memset(&iso, 0, sizeof iso);
    memcpy(iso.position, pos[i], sizeof iso.position);
    memcpy(iso.stiffness, k[i], sizeof iso.stiffness);
    iso.rotation_deg[2] = 7.0 * i;
    ASSERT_EQ_INT(iso_model_add_isolator(m, &iso), ISO_OK);
  }
  iso_modal_work *wk = iso_modal_work_new();
  ASSERT_TRUE(wk != NULL);
  iso_modes md;
  ASSERT_EQ_INT(iso_modal_solve(wk, m, &md), ISO_OK);
  const double zeta[6] = {0.05, 0.03, 0.08, 0.02, 0.1, 0.04};
  /* A trapezoidal pulse (rise, hold, fall) then rest, 2000 steps of
   * 2^-12 s: times and values exact in binary, so the kinks are exact. */
  const size_t n = 2001;
  const double h = 1.0 / 4096, slope = 768;
  record r = rec_new(n);
  for (size_t i = 0; i < n; i++) {
    double tt = h * (double)i;
    r.t[i] = tt;
    r.a[i] = i < 16 ? slope * tt : i < 48 ? 3.0 : i < 64 ? 3.0 - slope * (tt - 48 * h) : 0.0;
  }
  for (int axis = 0; axis < 3; axis++) {
    iso__modal_transient(&md, zeta, axis, r.t, r.a, n, r.q, r.qd);
    for (int j = 0; j < 6; j++) {
      double ex, ev;
      compare_mode(&r, j, sqrt(md.lambda[j]), zeta[j], md.participation[j][axis], &ex, &ev);
      char what[64];
      snprintf(what, sizeof what, "model axis %d mode %d (%.1f Hz)", axis, j, md.freq_hz[j]);
      report(what, ex, ev);
      ASSERT_NEAR(ex, 0, TOL_EXACT);
      ASSERT_NEAR(ev, 0, TOL_EXACT);
    }
  }
  rec_free(&r);
  iso_modal_work_free(wk);
  iso_model_free(m);
}

/* Modes built by hand, rigid through 1 kHz, on a long uniform record. */
static void multimode_hand_modes_match_sdof(void)
{
  iso_modes md = six_modes();
  const size_t n = 1201;
  uint64_t seed = 15;
  record r = rec_new(n);
  make_times(r.t, n, 1e-3, 0, &seed);
  for (size_t k = 0; k < n; k++)
    r.a[k] = k % 400 < 200 ? 5.0 * sin(0.0913 * (double)k) : 0.0;
  iso__modal_transient(&md, six_zeta, 1, r.t, r.a, n, r.q, r.qd);
  for (int j = 0; j < 6; j++) {
    double ex, ev;
    compare_mode(&r, j, sqrt(md.lambda[j]), six_zeta[j], md.participation[j][1], &ex, &ev);
    char what[64];
    snprintf(what, sizeof what, "hand modes mode %d (%.4g Hz)", j, md.freq_hz[j]);
    report(what, ex, ev);
    ASSERT_NEAR(ex, 0, TOL_EXACT);
    ASSERT_NEAR(ev, 0, TOL_EXACT);
  }
  rec_free(&r);
}

/* ---- free decay --------------------------------------------------------------------- */

/* A half-sine pulse, then zero input for 40 periods: x = e^(-s t)(C cos w_d t
 * + D sin w_d t), s = zeta w, so Env = sqrt(x^2 + ((x' + s x) / w_d)^2) =
 * e^(-s t) sqrt(C^2 + D^2) decays exactly as e^(-zeta w t); and the energy
 * (x'^2 + w^2 x^2)/2, whose rate is -2 zeta w x'^2, never rises. */
static void free_decay_envelope(void)
{
  const double zetas[] = {0.01, 0.07, 0.4};
  for (size_t iz = 0; iz < sizeof zetas / sizeof zetas[0]; iz++) {
    const double fn = 5.3, w = 2 * PI * fn, zeta = zetas[iz];
    const double s = zeta * w, wd = w * sqrt(1 - zeta * zeta);
    const double tau = 0.21 / fn;
    const size_t n_pulse = 20, n_after = (size_t)(40 / fn / (tau / 20));
    record r = half_sine_record(w, 1.1, 50.0, tau, n_pulse, n_after);
    /* half_sine_record runs undamped; run again with damping. */
    iso_modes md = one_mode(w, 1.1);
    double z6[6] = {zeta, 0, 0, 0, 0, 0};
    iso__modal_transient(&md, z6, 0, r.t, r.a, r.n, r.q, r.qd);
    double t0 = r.t[n_pulse];
    double env0 = hypot(r.q[n_pulse], (r.qd[n_pulse] + s * r.q[n_pulse]) / wd);
    double worst = 0, energy_prev = INFINITY;
    for (size_t k = n_pulse; k < r.n; k++) {
      double x = r.q[k], v = r.qd[k];
      double env = hypot(x, (v + s * x) / wd);
      double expect = env0 * exp(-s * (r.t[k] - t0));
      worst = fmax(worst, fabs(env / expect - 1));
      double energy = 0.5 * (v * v + w * w * x * x);
      ASSERT_TRUE(energy <= energy_prev * (1 + 8 * DBL_EPSILON));
      energy_prev = energy;
    }
    double decayed = hypot(r.q[r.n - 1], (r.qd[r.n - 1] + s * r.q[r.n - 1]) / wd) / env0;
    if (getenv("ISO_TEST_MARGINS"))
      printf("  zeta %g: envelope vs e^(-zeta w t) worst relative %.3g (decayed to %.3g)\n",
             zeta, worst, decayed);
    ASSERT_NEAR(worst, 0, TOL_EXACT);
    ASSERT_TRUE(decayed < exp(-2 * PI * zeta * 39));
    rec_free(&r);
  }
}

/* ---- edges -------------------------------------------------------------------------------- */

/* n = 1: only the rest state; n = 0 writes nothing; zero input stays at rest. */
static void edges_rest_and_short_records(void)
{
  iso_modes md = six_modes();
  double t[4] = {0, 0.1, 0.2, 0.35}, a[4] = {0, 0, 0, 0};
  double q[24], qd[24];
  for (int i = 0; i < 24; i++)
    q[i] = qd[i] = 7.0;
  iso__modal_transient(&md, six_zeta, 0, t, a, 0, q, qd);
  for (int i = 0; i < 24; i++)
    ASSERT_TRUE(q[i] == 7.0 && qd[i] == 7.0);
  a[0] = 3.0;
  iso__modal_transient(&md, six_zeta, 0, t, a, 1, q, qd);
  for (int j = 0; j < 6; j++)
    ASSERT_TRUE(q[j] == 0.0 && qd[j] == 0.0);
  a[0] = 0.0;
  iso__modal_transient(&md, six_zeta, 2, t, a, 4, q, qd);
  for (int i = 0; i < 24; i++)
    ASSERT_TRUE(q[i] == 0.0 && qd[i] == 0.0);
}

static const test_case cases[] = {
    {"ramp_undamped_uniform", ramp_undamped_uniform},
    {"ramp_damped_uniform", ramp_damped_uniform},
    {"ramp_nonuniform_random", ramp_nonuniform_random},
    {"ramp_small_steps", ramp_small_steps},
    {"ramp_large_steps", ramp_large_steps},
    {"steep_ramp_uniform", steep_ramp_uniform},
    {"steep_ramp_nonuniform_random", steep_ramp_nonuniform_random},
    {"steep_ramp_small_and_large_steps", steep_ramp_small_and_large_steps},
    {"single_steps_all_theta", single_steps_all_theta},
    {"half_sine_residual_undamped", half_sine_residual_undamped},
    {"half_sine_primary_undamped", half_sine_primary_undamped},
    {"piecewise_linear_subdivision_exact", piecewise_linear_subdivision_exact},
    {"rigid_mode_ramp_cubic", rigid_mode_ramp_cubic},
    {"rigid_mode_random_input", rigid_mode_random_input},
    {"multimode_model_matches_sdof", multimode_model_matches_sdof},
    {"multimode_hand_modes_match_sdof", multimode_hand_modes_match_sdof},
    {"free_decay_envelope", free_decay_envelope},
    {"edges_rest_and_short_records", edges_rest_and_short_records},
};

TEST_MAIN(cases)
