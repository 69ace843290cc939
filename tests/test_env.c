/*
 * test_env.c - the environment analyses against analytic answers:
 * Miles' equation and the exact integral of |T|^2 for a decoupled mode
 * under a flat PSD, cross terms of coupled modes against a direct complex
 * solve, the closed-form SDOF half-sine response, the steady-state sine
 * peak, the static deflection m g / sum k of a symmetric layout, and the
 * isolator limit fractions.
 */
#include <lapacke.h>

#include "env_int.h"
#include "isolayout.h"
#include "model_int.h"
#include "test.h"

#define PI 3.14159265358979323846

/* Four isolators at (+-a, 0, +-c) in the CG plane: every DOF decoupled. */
static iso_model *plane_layout(iso_units u, double mass, const double k[3], double zeta)
{
  iso_model *m = iso_model_new(u);
  iso_model_set_mass(m, mass);
  double J[3][3] = {{2.385, 0, 0}, {0, 3.17, 0}, {0, 0, 2.71}};
  iso_model_set_inertia(m, J);
  const double a = 0.31, c = 0.23;
  const double pos[4][2] = {{a, c}, {a, -c}, {-a, c}, {-a, -c}};
  for (int i = 0; i < 4; i++) {
    iso_isolator iso = {NULL, {pos[i][0], 0, pos[i][1]}, {k[0], k[1], k[2]}, {0, 0, 0}};
    iso_model_add_isolator(m, &iso);
  }
  double z[6] = {zeta, zeta, zeta, zeta, zeta, zeta};
  iso_model_set_damping(m, z);
  return m;
}

static void solve(const iso_model *m, iso_modes *md)
{
  iso_modal_work *w = iso_modal_work_new();
  ASSERT_EQ_INT(iso_modal_solve(w, m, md), ISO_OK);
  iso_modal_work_free(w);
}

/* |T|^2 of an SDOF at r = f / fn. */
static double sdof_t2(double r, double zeta)
{
  double num = 1 + 4 * zeta * zeta * r * r;
  double den = (1 - r * r) * (1 - r * r) + 4 * zeta * zeta * r * r;
  return num / den;
}

/* Integral of sdof_t2 over [ra, rb] by composite Gauss-Legendre (5 points)
 * on n equal steps in log r: an independent reference. */
static double sdof_integral(double ra, double rb, double zeta, size_t n)
{
  static const double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0,
                              0.5384693101056831, 0.9061798459386640};
  static const double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                              0.4786286704993665, 0.2369268850561891};
  double la = log(ra), lb = log(rb), s = 0;
  for (size_t i = 0; i < n; i++) {
    double a = la + (lb - la) * (double)i / (double)n, b = la + (lb - la) * (double)(i + 1) / (double)n;
    for (int g = 0; g < 5; g++) {
      double u = 0.5 * (a + b) + 0.5 * (b - a) * x[g];
      double r = exp(u);
      s += 0.5 * (b - a) * w[g] * sdof_t2(r, zeta) * r; /* dr = r du */
    }
  }
  return s;
}

static iso_environment psd_env(int axis, const double *f, const double *v, size_t n)
{
  iso_environment e;
  memset(&e, 0, sizeof e);
  e.name = "test";
  e.kind = ISO_ENV_PSD;
  e.axis = axis;
  e.n = n;
  e.f_hz = f;
  e.value = v;
  return e;
}

static void test_psd_miles_and_exact(void)
{
  const double k[3] = {31000, 47000, 39000}, zeta = 0.05;
  iso_model *m = plane_layout(ISO_UNITS_SI, 12.5, k, zeta);
  iso_modes md;
  solve(m, &md);
  double fn = sqrt(4 * k[1] / 12.5) / (2 * PI);
  const double f[2] = {fn / 50, fn * 50}, S[2] = {0.04, 0.04};
  iso_environment e = psd_env(1, f, S, 2);
  iso_env_result r;
  ASSERT_EQ_INT(iso_env_analyze(m, &md, (double[6]){zeta, zeta, zeta, zeta, zeta, zeta}, &e,
                                NULL, 0, &r),
                ISO_OK);
  double miles = sqrt(PI / 2 * fn * (1 / (2 * zeta)) * S[0]);
  /* Miles neglects the 1 + 4 zeta^2 of the exact infinite integral and the
   * band's tails: within 1.5 % here. */
  ASSERT_REL(r.cg[1], miles, 0.015);
  double exact = sqrt(fn * S[0] * sdof_integral(1.0 / 50, 50, zeta, 200000));
  ASSERT_REL(r.cg[1], exact, 1e-10);
  /* the other DOFs do not respond to a y input */
  for (int d = 0; d < 6; d++)
    if (d != 1)
      ASSERT_NEAR(r.cg[d], 0, 1e-9 * r.cg[1]);
  /* the isolators' RMS deflection along y: the relative motion of the mode,
   * integral of S / ((2 pi fn)^4 |D|^2) = (G/wn^2)^2 * integral of S/((1-r^2)^2+(2 zeta r)^2) */
  iso_env_result_free(&r);
  iso_model_free(m);
}

/* Coupled layouts: the library's GRMS equals the integral of |T|^2 S with T
 * from a direct complex solve (cross terms included), on an independent
 * fine grid. */
static void test_psd_cross_terms(void)
{
  uint64_t seed = 77;
  for (int trial = 0; trial < 5; trial++) {
    iso_model *m = iso_model_new(ISO_UNITS_IN_LBF);
    iso_model_set_mass(m, test_uniform(&seed, 10, 60));
    double J[3][3] = {{test_uniform(&seed, 300, 900), 0, 0}, {0, test_uniform(&seed, 300, 900), 0},
                      {0, 0, test_uniform(&seed, 300, 900)}};
    iso_model_set_inertia(m, J);
    for (int i = 0; i < 5; i++) {
      iso_isolator iso = {NULL,
                          {test_uniform(&seed, -6, 6), test_uniform(&seed, -5, -2), test_uniform(&seed, -6, 6)},
                          {test_uniform(&seed, 500, 2000), test_uniform(&seed, 500, 2000), test_uniform(&seed, 500, 2000)},
                          {test_uniform(&seed, -20, 20), 0, 0}};
      iso_model_add_isolator(m, &iso);
    }
    double z[6];
    for (int j = 0; j < 6; j++)
      z[j] = test_uniform(&seed, 0.03, 0.12);
    iso_model_set_damping(m, z);
    iso_modes md;
    solve(m, &md);
    const double f[4] = {10, 40, 300, 1000}, S[4] = {0.01, 0.04, 0.04, 0.005};
    int axis = trial % 3;
    iso_environment e = psd_env(axis, f, S, 4);
    iso_env_result r;
    ASSERT_EQ_INT(iso_env_analyze(m, &md, z, &e, NULL, 0, &r), ISO_OK);
    /* reference: C = M Phi diag(2 zeta w) Phi^T M; (K - w^2 M + i w C) x = -M e_d;
     * absolute acceleration = e_d - w^2 x, per unit base acceleration */
    double C[6][6] = {{0}};
    for (int a = 0; a < 6; a++)
      for (int b = 0; b < 6; b++)
        for (int j = 0; j < 6; j++) {
          double ma = 0, mb = 0;
          for (int l = 0; l < 6; l++) {
            ma += md.mass[a][l] * md.shape[j][l];
            mb += md.mass[b][l] * md.shape[j][l];
          }
          C[a][b] += ma * 2 * z[j] * sqrt(md.lambda[j]) * mb;
        }
    double ref[6] = {0};
    size_t nseg = 3, per = 40000;
    for (size_t sgm = 0; sgm < nseg; sgm++) {
      double la = log(f[sgm]), lb = log(f[sgm + 1]);
      double alpha = log(S[sgm + 1] / S[sgm]) / (lb - la);
      for (size_t i = 0; i <= per; i++) {
        double u = la + (lb - la) * (double)i / (double)per, fr = exp(u);
        double wgt = (i == 0 || i == per ? 0.5 : 1.0) * (lb - la) / (double)per * fr; /* trapezoid in ln f */
        double Sf = S[sgm] * exp(alpha * (u - la)), w = 2 * PI * fr;
        lapack_complex_double A[36], b[6];
        lapack_int piv[6];
        for (int p = 0; p < 6; p++) {
          for (int q = 0; q < 6; q++)
            A[p * 6 + q] = lapack_make_complex_double(md.stiffness[p][q] - w * w * md.mass[p][q], w * C[p][q]);
          b[p] = lapack_make_complex_double(-md.mass[p][axis], 0);
        }
        LAPACKE_zgesv(LAPACK_ROW_MAJOR, 6, 1, A, 6, piv, b, 1);
        for (int d = 0; d < 6; d++) {
          double tr = (d == axis) - w * w * creal(b[d]), ti = -w * w * cimag(b[d]);
          ref[d] += wgt * Sf * (tr * tr + ti * ti);
        }
      }
    }
    for (int d = 0; d < 3; d++)
      ASSERT_REL(r.cg[d], sqrt(ref[d]), 2e-6); /* the reference's trapezoid rule */
    for (int d = 3; d < 6; d++)
      ASSERT_REL(r.cg[d], sqrt(ref[d]) * iso_model_g(m), 2e-6);
    iso_env_result_free(&r);
    iso_model_free(m);
  }
}

/* Undamped SDOF under a half-sine base pulse A sin(pi t / tau): relative
 * z'' + wn^2 z = -A sin(W t) gives the absolute acceleration
 *   a(t) = A wn^2/(wn^2 - W^2) (sin W t - (W/wn) sin wn t)  for t <= tau,
 * then free vibration from the state at tau. */
static double half_sine_peak_closed_form(double fn, double tau, double A)
{
  double wn = 2 * PI * fn, W = PI / tau, peak = 0;
  double c = A / (wn * wn - W * W);
  double zt = -c * (sin(W * tau) - W / wn * sin(wn * tau));
  double vt = -c * (W * cos(W * tau) - W * cos(wn * tau));
  for (size_t i = 0; i <= 2000000; i++) {
    double t = (tau + 3 / fn) * (double)i / 2000000.0, acc;
    if (t <= tau)
      acc = A * wn * wn / (wn * wn - W * W) * (sin(W * t) - W / wn * sin(wn * t));
    else {
      double s = t - tau;
      acc = -wn * wn * (zt * cos(wn * s) + vt / wn * sin(wn * s));
    }
    peak = fmax(peak, fabs(acc));
  }
  return peak;
}

static void test_half_sine_sdof(void)
{
  const double k[3] = {31000, 47000, 39000};
  iso_model *m = plane_layout(ISO_UNITS_SI, 12.5, k, 0.0);
  iso_modes md;
  solve(m, &md);
  double fn = sqrt(4 * k[1] / 12.5) / (2 * PI);
  const double taus[3] = {0.011, 0.37 / fn, 3.0 / fn}; /* tau = 0.5 / fn is the resonant W = wn */
  for (int t = 0; t < 3; t++) {
    iso_environment e;
    memset(&e, 0, sizeof e);
    e.name = "shock";
    e.kind = ISO_ENV_HALF_SINE;
    e.axis = 1;
    e.peak_g = 20;
    e.duration_s = taus[t];
    iso_env_result r;
    ASSERT_EQ_INT(iso_env_analyze(m, &md, (double[6]){0}, &e, NULL, 0, &r), ISO_OK);
    double want = half_sine_peak_closed_form(fn, taus[t], 20.0);
    /* the pulse is sampled at 200 steps or more (a piecewise-linear
     * half-sine is within (pi/200)^2/8 of the true one) */
    ASSERT_REL(r.cg[1], want, 1e-4);
    iso_env_result_free(&r);
  }
  iso_model_free(m);
}

static void test_sine_peak(void)
{
  const double k[3] = {31000, 47000, 39000}, zeta = 0.07;
  iso_model *m = plane_layout(ISO_UNITS_SI, 12.5, k, zeta);
  iso_modes md;
  solve(m, &md);
  double fn = sqrt(4 * k[1] / 12.5) / (2 * PI);
  const double f[2] = {5, 2000};
  iso_environment e;
  memset(&e, 0, sizeof e);
  e.name = "sine";
  e.kind = ISO_ENV_SINE;
  e.axis = 1;
  e.amplitude_g = 2;
  e.n = 2;
  e.f_hz = f;
  e.sweep = 1;
  iso_env_result r;
  double z[6] = {zeta, zeta, zeta, zeta, zeta, zeta};
  ASSERT_EQ_INT(iso_env_analyze(m, &md, z, &e, NULL, 0, &r), ISO_OK);
  /* |T| is largest at r_p^2 = (sqrt(1 + 8 zeta^2) - 1) / (4 zeta^2) */
  double rp = sqrt((sqrt(1 + 8 * zeta * zeta) - 1) / (4 * zeta * zeta));
  ASSERT_REL(r.cg[1], 2 * sqrt(sdof_t2(rp, zeta)), 1e-9);
  iso_env_result_free(&r);
  /* a list: exactly at fn, |T| = sqrt(1 + 4 zeta^2) / (2 zeta) */
  e.sweep = 0;
  e.n = 1;
  e.f_hz = &fn;
  ASSERT_EQ_INT(iso_env_analyze(m, &md, z, &e, NULL, 0, &r), ISO_OK);
  ASSERT_REL(r.cg[1], 2 * sqrt(1 + 4 * zeta * zeta) / (2 * zeta), 1e-9);
  iso_env_result_free(&r);
  iso_model_free(m);
}

static void test_static_symmetric(void)
{
  const double k[3] = {1200, 1600, 1400};
  iso_model *m = plane_layout(ISO_UNITS_IN_LBF, 35, k, 0.1);
  for (size_t i = 0; i < 4; i++)
    iso_model_set_isolator_limits(m, i, 20.0, 0.05);
  iso_modes md;
  solve(m, &md);
  iso_environment e;
  memset(&e, 0, sizeof e);
  e.name = "landing";
  e.kind = ISO_ENV_STATIC;
  e.axis = -1;
  e.load_g[0] = 1.5;
  e.load_g[1] = -3;
  iso_env_result r;
  ASSERT_EQ_INT(iso_env_analyze(m, &md, (double[6]){0}, &e, NULL, 0, &r), ISO_OK);
  /* m g / sum k: the load in lbf is the mass in lbm times the load factor */
  ASSERT_REL(r.cg[0], 35 * 1.5 / (4 * k[0]), 1e-12);
  ASSERT_REL(r.cg[1], 35 * -3 / (4 * k[1]), 1e-12);
  ASSERT_NEAR(r.cg[2], 0, 1e-15);
  for (int d = 3; d < 6; d++)
    ASSERT_NEAR(r.cg[d], 0, 1e-15);
  for (size_t i = 0; i < 4; i++) {
    ASSERT_REL(r.iso[i].force[1], 35 * -3 / 4.0, 1e-12);
    ASSERT_REL(r.iso[i].force[0], 35 * 1.5 / 4.0, 1e-12);
    double fmag = hypot(35 * 1.5 / 4.0, 35 * 3 / 4.0);
    ASSERT_REL(r.iso[i].load_fraction, fmag / 20.0, 1e-12);
    ASSERT_REL(r.iso[i].sway_fraction, 35 * 3 / (4 * k[1]) / 0.05, 1e-12);
  }
  ASSERT_REL(r.max_load_fraction, hypot(35 * 1.5 / 4.0, 35 * 3 / 4.0) / 20.0, 1e-12);
  iso_env_result_free(&r);
  iso_model_free(m);
}

static void test_static_unrestrained(void)
{
  const double k[3] = {0, 1600, 1400};
  iso_model *m = plane_layout(ISO_UNITS_IN_LBF, 35, k, 0.1);
  iso_modes md;
  solve(m, &md);
  iso_environment e;
  memset(&e, 0, sizeof e);
  e.kind = ISO_ENV_STATIC;
  e.axis = -1;
  e.load_g[0] = 1;
  iso_env_result r;
  ASSERT_EQ_INT(iso_env_analyze(m, &md, (double[6]){0}, &e, NULL, 0, &r), ISO_ERANGE);
  iso_model_free(m);
}

/* ---- numbers that lie ------------------------------------------------------ */

/* Every number a result reports is finite; a fraction is NaN exactly when
 * its isolator has no limit.  Returns 1 when so (else FAILF with where). */
static int result_finite(const iso_model *m, const iso_env_result *r, const char *what)
{
  int ok = 1;
  for (int k = 0; k < 6; k++)
    ok &= isfinite(r->cg[k]) != 0;
  for (size_t p = 0; p < r->n_points; p++)
    for (int l = 0; l < 3; l++)
      ok &= isfinite(r->point[p][l]) != 0;
  for (size_t i = 0; i < r->n_iso; i++) {
    double rated, sway;
    iso_model_get_isolator_limits(m, i, &rated, &sway);
    for (int l = 0; l < 3; l++)
      ok &= isfinite(r->iso[i].deflection[l]) && isfinite(r->iso[i].force[l]);
    ok &= sway > 0 ? isfinite(r->iso[i].sway_fraction) != 0 : isnan(r->iso[i].sway_fraction);
    ok &= rated > 0 ? isfinite(r->iso[i].load_fraction) != 0 : isnan(r->iso[i].load_fraction);
  }
  for (size_t k = 0; k < r->n_curve; k++) {
    ok &= isfinite(r->curve_x[k]) && isfinite(r->curve_input[k]);
    for (int c = 0; c < 6; c++)
      ok &= isfinite(r->curve[c][k]) != 0;
  }
  if (!ok)
    FAILF("%s: ISO_OK with a non-finite number in the result", what);
  return ok;
}

static iso_environment static_env(double gx, double gy, double gz)
{
  iso_environment e;
  memset(&e, 0, sizeof e);
  e.name = "static";
  e.kind = ISO_ENV_STATIC;
  e.axis = -1;
  e.load_g[0] = gx;
  e.load_g[1] = gy;
  e.load_g[2] = gz;
  return e;
}

/* The attack's static load of 1e308 G: the load m a itself overflows.  An
 * error naming the load, never -nan deflections and "sway ok". */
static void static_overflow_is_an_error(void)
{
  const double k[3] = {1200, 1600, 1400};
  iso_model *m = plane_layout(ISO_UNITS_IN_LBF, 35, k, 0.1);
  for (size_t i = 0; i < 4; i++)
    iso_model_set_isolator_limits(m, i, 80, 0.3);
  iso_modes md;
  solve(m, &md);
  iso_env_result r;
  for (int a = 0; a < 3; a++) {
    iso_environment e = static_env(a == 0 ? 1e308 : 0, a == 1 ? -1e308 : 0, a == 2 ? 1e308 : 0);
    ASSERT_EQ_INT(iso_env_analyze(m, &md, (double[6]){0}, &e, NULL, 0, &r), ISO_ENONFINITE);
    ASSERT_TRUE(strstr(iso_model_errmsg(m), "load") != NULL);
    ASSERT_TRUE(r.iso == NULL && r.point == NULL); /* nothing half-made is handed out */
  }
  /* The load is a double, the deflection on soft isolators is not. */
  const double soft[3] = {1e-8, 1e-8, 1e-8};
  iso_model *s = plane_layout(ISO_UNITS_IN_LBF, 35, soft, 0.1);
  solve(s, &md);
  iso_environment e = static_env(0, 1e300, 0);
  ASSERT_EQ_INT(iso_env_analyze(s, &md, (double[6]){0}, &e, NULL, 0, &r), ISO_ENONFINITE);
  ASSERT_TRUE(strstr(iso_model_errmsg(s), "not finite") != NULL);
  /* Forces whose squares overflow: the load fraction is still a number. */
  iso_model_set_isolator_limits(m, 0, 1e-300, 0);
  e = static_env(1e290, 0, 1e290);
  ASSERT_EQ_INT(iso_env_analyze(m, &md, (double[6]){0}, &e, NULL, 0, &r), ISO_ENONFINITE);
  solve(m, &md);
  iso_model_set_isolator_limits(m, 0, 80, 0);
  ASSERT_EQ_INT(iso_env_analyze(m, &md, (double[6]){0}, &e, NULL, 0, &r), ISO_OK);
  if (result_finite(m, &r, "forces of 1e290 lbf")) {
    double f = hypot(r.iso[0].force[0], hypot(r.iso[0].force[1], r.iso[0].force[2]));
    ASSERT_REL(r.iso[0].load_fraction, f / 80, 1e-14);
  }
  iso_env_result_free(&r);
  iso_model_free(s);
  iso_model_free(m);
}

static iso_environment half_sine_env(double peak_g, double tau)
{
  iso_environment e;
  memset(&e, 0, sizeof e);
  e.name = "shock";
  e.kind = ISO_ENV_HALF_SINE;
  e.axis = 1;
  e.peak_g = peak_g;
  e.duration_s = tau;
  return e;
}

/* A 1e306 G half-sine (its acceleration in in/s^2 overflows) and one whose
 * response overflows: errors, never all-zero responses and "limits ok". */
static void half_sine_overflow_is_an_error(void)
{
  const double k[3] = {1200, 1600, 1400};
  iso_model *m = plane_layout(ISO_UNITS_IN_LBF, 35, k, 0.05);
  iso_modes md;
  solve(m, &md);
  double z[6] = {0.05, 0.05, 0.05, 0.05, 0.05, 0.05};
  iso_env_result r;
  const double peaks[] = {1e306, -1e306, 1e308, 4e305};
  for (size_t i = 0; i < sizeof peaks / sizeof peaks[0]; i++) {
    iso_environment e = half_sine_env(peaks[i], 0.011);
    ASSERT_EQ_INT(iso_env_analyze(m, &md, z, &e, NULL, 0, &r), ISO_ENONFINITE);
    ASSERT_TRUE(strstr(iso_model_errmsg(m), "not finite") != NULL);
  }
  /* Large but representable: a finite answer, linear in the peak. */
  iso_environment e = half_sine_env(20, 0.011);
  ASSERT_EQ_INT(iso_env_analyze(m, &md, z, &e, NULL, 0, &r), ISO_OK);
  double y20 = r.cg[1];
  iso_env_result_free(&r);
  e.peak_g = 2e300;
  ASSERT_EQ_INT(iso_env_analyze(m, &md, z, &e, NULL, 0, &r), ISO_OK);
  result_finite(m, &r, "a 2e300 G half-sine");
  ASSERT_REL(r.cg[1], y20 * 1e299, 1e-12);
  iso_env_result_free(&r);
  iso_model_free(m);
}

/* Sample counts are compared with the limit before any conversion to an
 * integer: a 1e20 ms pulse (6e20 steps), 1e300 s, a record spanning
 * 1e300 s, NaN: ISO_ERANGE with the count in the message, never an
 * all-zero response (under -fsanitize=float-cast-overflow, no UB either). */
static void transient_sample_limit(void)
{
  const double k[3] = {1200, 1600, 1400};
  iso_model *m = plane_layout(ISO_UNITS_IN_LBF, 35, k, 0.05);
  iso_modes md;
  solve(m, &md);
  double z[6] = {0.05, 0.05, 0.05, 0.05, 0.05, 0.05};
  iso_env_result r;
  const double taus[] = {1e17, 1e5, 1e300, DBL_MAX, INFINITY, NAN};
  for (size_t i = 0; i < sizeof taus / sizeof taus[0]; i++) {
    iso_environment e = half_sine_env(20, taus[i]);
    ASSERT_EQ_INT(iso_env_analyze(m, &md, z, &e, NULL, 0, &r), ISO_ERANGE);
    ASSERT_TRUE(strstr(iso_model_errmsg(m), "time steps") != NULL);
    ASSERT_TRUE(strstr(iso_model_errmsg(m), "unrestrained") == NULL);
    double n;
    char why[400];
    ASSERT_EQ_INT(iso__env_transient_size(&md, &e, &n, why, sizeof why), ISO_ERANGE);
  }
  /* The shared count: within the limit, the analysis runs. */
  iso_environment e = half_sine_env(20, 100);
  double n;
  char why[400];
  ASSERT_EQ_INT(iso__env_transient_size(&md, &e, &n, why, sizeof why), ISO_OK);
  ASSERT_TRUE(n > 100 / (0.01 / md.freq_hz[5]) && n <= 5e7);
  const double t_long[] = {0, 1e-3, 1e300}, a_long[] = {0, 1, 0};
  e.kind = ISO_ENV_TIME_HISTORY;
  e.n = 3;
  e.t_s = t_long;
  e.value = a_long;
  ASSERT_EQ_INT(iso_env_analyze(m, &md, z, &e, NULL, 0, &r), ISO_ERANGE);
  ASSERT_TRUE(strstr(iso_model_errmsg(m), "time steps") != NULL);
  iso_model_free(m);
}

/* A long gap in a record (the attack's 200 s on a 60 Hz layout: 1.2e6
 * steps of a 100th of the shortest period, past the old 1e6 a step) is one
 * long ramp: it works, and gives what the same record with the gap cut at
 * its midpoint gives (the input is the same piecewise-linear function). */
static void time_history_long_gap(void)
{
  const double k[3] = {1200, 1600, 1400};
  iso_model *m = plane_layout(ISO_UNITS_IN_LBF, 35, k, 0.05);
  iso_modes md;
  solve(m, &md);
  double z[6] = {0.05, 0.05, 0.05, 0.05, 0.05, 0.05};
  double gap = 1.2e6 / (100 * md.freq_hz[5]);
  const double t1[] = {0, 0.001, 0.001 + gap}, a1[] = {0, 5, 0};
  const double t2[] = {0, 0.001, 0.001 + gap / 2, 0.001 + gap}, a2[] = {0, 5, 2.5, 0};
  iso_environment e;
  memset(&e, 0, sizeof e);
  e.name = "gap";
  e.kind = ISO_ENV_TIME_HISTORY;
  e.axis = 1;
  e.n = 3;
  e.t_s = t1;
  e.value = a1;
  iso_env_result r1, r2;
  ASSERT_EQ_INT(iso_env_analyze(m, &md, z, &e, NULL, 0, &r1), ISO_OK);
  e.n = 4;
  e.t_s = t2;
  e.value = a2;
  ASSERT_EQ_INT(iso_env_analyze(m, &md, z, &e, NULL, 0, &r2), ISO_OK);
  if (result_finite(m, &r1, "a 200 s gap") && result_finite(m, &r2, "the gap cut")) {
    ASSERT_TRUE(r1.cg[1] > 1); /* the 5 G step at the start */
    for (int d = 0; d < 6; d++)
      ASSERT_NEAR(r1.cg[d], r2.cg[d], 1e-9 * (fabs(r2.cg[d]) + 1e-12));
  }
  iso_env_result_free(&r1);
  iso_env_result_free(&r2);
  iso_model_free(m);
}

/* An undamped mode inside a sine sweep: an infinite response, refused like
 * the PSD's (never a rounding-sized "peak"). */
static void sine_undamped_sweep_is_an_error(void)
{
  const double k[3] = {31000, 47000, 39000};
  iso_model *m = plane_layout(ISO_UNITS_SI, 12.5, k, 0.0);
  iso_modes md;
  solve(m, &md);
  const double f[2] = {5, 2000};
  iso_environment e;
  memset(&e, 0, sizeof e);
  e.name = "sine";
  e.kind = ISO_ENV_SINE;
  e.axis = 1;
  e.amplitude_g = 2;
  e.n = 2;
  e.f_hz = f;
  e.sweep = 1;
  iso_env_result r;
  ASSERT_EQ_INT(iso_env_analyze(m, &md, (double[6]){0}, &e, NULL, 0, &r), ISO_EINVAL);
  ASSERT_TRUE(strstr(iso_model_errmsg(m), "undamped") != NULL);
  iso_model_free(m);
}

/* Random inputs over the whole range of doubles, the loader bypassed, on
 * random layouts: an analysis either fails with a reason in the model's
 * message, or every number of its result is finite. */
static void results_finite_fuzz(void)
{
  uint64_t s = 0xe4e4a001ULL;
  int ok = 0, refused = 0;
  iso_modal_work *w = iso_modal_work_new();
  for (int t = 0; t < 30; t++) {
    double k[3];
    for (int i = 0; i < 3; i++)
      k[i] = pow(10.0, test_uniform(&s, -6, 12)) * (t % 17 == 0 && i == 0 ? 0 : 1);
    double zeta = t % 11 == 0 ? 0 : pow(10.0, test_uniform(&s, -6, -0.1));
    iso_model *m = plane_layout(t & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF,
                                pow(10.0, test_uniform(&s, -3, 4)), k, zeta);
    for (size_t i = 0; i < 4; i++)
      iso_model_set_isolator_limits(m, i, t % 3 ? pow(10.0, test_uniform(&s, -300, 300)) : 0,
                                    t % 5 ? pow(10.0, test_uniform(&s, -300, 300)) : 0);
    iso_modes md;
    if (iso_modal_solve(w, m, &md) != ISO_OK) {
      iso_model_free(m);
      continue;
    }
    double z[6] = {zeta, zeta, zeta, zeta, zeta, zeta};
    double fa = pow(10.0, test_uniform(&s, -300, 150)), f[4], v[4];
    for (int i = 0; i < 4; i++) {
      f[i] = i ? f[i - 1] * pow(10.0, test_uniform(&s, 1e-12, 3)) : fa;
      v[i] = pow(10.0, test_uniform(&s, -300, 300));
    }
    double tt[5] = {0}, aa[5];
    for (int i = 0; i < 5; i++) {
      tt[i] = i ? tt[i - 1] + pow(10.0, test_uniform(&s, -300, 2)) : test_uniform(&s, -1, 1);
      aa[i] = (test_rng_next(&s) & 1 ? -1 : 1) * pow(10.0, test_uniform(&s, -300, 306));
    }
    iso_environment e;
    memset(&e, 0, sizeof e);
    e.name = "fuzz";
    e.kind = (iso_env_kind)(t % 5);
    e.axis = e.kind == ISO_ENV_STATIC ? -1 : (int)(test_rng_next(&s) % 3);
    switch (e.kind) {
    case ISO_ENV_PSD:
      e.n = 4;
      e.f_hz = f;
      e.value = v;
      break;
    case ISO_ENV_HALF_SINE:
      e.peak_g = aa[0];
      e.duration_s = pow(10.0, test_uniform(&s, -300, 3));
      break;
    case ISO_ENV_TIME_HISTORY:
      e.n = 5;
      e.t_s = tt;
      e.value = aa;
      break;
    case ISO_ENV_SINE:
      e.amplitude_g = fabs(aa[1]);
      e.n = test_rng_next(&s) & 1 ? 2 : 3;
      e.f_hz = f;
      e.sweep = e.n == 2;
      break;
    default:
      for (int a = 0; a < 3; a++)
        e.load_g[a] = aa[a];
      break;
    }
    /* Transients within the limit but of many samples are legitimate and
     * only slow: left out (the limit's own refusal is kept). */
    if (e.kind == ISO_ENV_HALF_SINE || e.kind == ISO_ENV_TIME_HISTORY) {
      double n;
      char why[400];
      if (iso__env_transient_size(&md, &e, &n, why, sizeof why) == ISO_OK && n > 2e5) {
        iso_model_free(m);
        continue;
      }
    }
    const double at[2][3] = {{0.1, 0.2, -0.3}, {1e150, -1e150, 1e150}};
    iso_env_result r;
    iso__model_error(m, ISO_OK, "%s", "");
    iso_status st = iso_env_analyze(m, &md, z, &e, at, t % 7 ? 1 : 2, &r);
    char what[80];
    snprintf(what, sizeof what, "case %d (%s)", t, iso_env_kind_name(e.kind));
    if (st == ISO_OK) {
      ok++;
      result_finite(m, &r, what);
      iso_env_result_free(&r);
    } else {
      refused++;
      if (!iso_model_errmsg(m)[0])
        FAILF("%s: %s without a message", what, iso_status_name(st));
      if (st != ISO_ENONFINITE && st != ISO_ERANGE && st != ISO_EINVAL)
        FAILF("%s: status %s (%s)", what, iso_status_name(st), iso_model_errmsg(m));
    }
    iso_model_free(m);
  }
  printf("fuzz: %d analysed, %d refused\n", ok, refused);
  ASSERT_TRUE(ok > 8 && refused > 4);
  iso_modal_work_free(w);
}

static const test_case cases[] = {
    {"psd_miles_and_exact", test_psd_miles_and_exact},
    {"psd_cross_terms_direct_solve", test_psd_cross_terms},
    {"half_sine_sdof_closed_form", test_half_sine_sdof},
    {"sine_peak_closed_form", test_sine_peak},
    {"static_symmetric", test_static_symmetric},
    {"static_unrestrained", test_static_unrestrained},
    {"static_overflow_is_an_error", static_overflow_is_an_error},
    {"half_sine_overflow_is_an_error", half_sine_overflow_is_an_error},
    {"transient_sample_limit", transient_sample_limit},
    {"time_history_long_gap", time_history_long_gap},
    {"sine_undamped_sweep_is_an_error", sine_undamped_sweep_is_an_error},
    {"results_finite_fuzz", results_finite_fuzz},
};

TEST_MAIN(cases)
