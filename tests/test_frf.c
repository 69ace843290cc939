/*
 * test_frf.c - numerical tests of the acceleration transmissibility
 * (iso_transmissibility, iso_point_motion; see isolayout/response.h).
 *
 * Known answers: the single-degree-of-freedom closed form
 *   T = (1 + 2 i zeta r) / (1 - r^2 + 2 i zeta r),  r = f / f_n,
 * which a decoupled layout reproduces on each translational axis; the
 * low- and high-frequency expansions of the modal sum,
 *   T_k - delta_kd ~ w^2 (K^-1 M)_kd             (w -> 0),
 *   T_k ~ -(M^-1 K)_kd / w^2                     (w -> inf, zeta = 0),
 *   T_k ~ -i (M^-1 C)_kd / w                     (w -> inf, modal damping),
 * with K^-1 M and M^-1 K computed here from the stated conventions; and a
 * direct complex solve of (K - w^2 M + i w C) r = -M e_d with LAPACK.
 *
 * Bounds on modal sums use sum_j |phi_jk Gamma_jd| <= sqrt((M^-1)_kk M_dd)
 * (Cauchy-Schwarz with sum_j phi_jk^2 = (M^-1)_kk and sum_j Gamma_jd^2 =
 * M_dd), so no tolerance is built from the library's own results.
 */
#include <complex.h>
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "isolayout/modal.h"
#include "isolayout/model.h"
#include "isolayout/response.h"
#include "test.h"
#include "layouts.h"

#define N6 6
#define EPS DBL_EPSILON
#define NLAYOUT 200

/* ======================================================================== */
/* layouts                                                                   */
/* ======================================================================== */

/* The layout struct, random_layout(), build_model(), solve_layout(),
 * own_mass() and own_stiffness() are in layouts.h (shared with test_modal.c). */

/* sum_j |phi_jk Gamma_jd| <= sqrt((M^-1)_kk M_dd) */
static double modal_bound(const double M[6][6], const double Minv[6][6], int k, int d)
{
  return sqrt(Minv[k][k] * M[d][d]);
}

/* Radius of gyration sqrt(tr J / 3m): rotation entries of T (rad per
 * length) times it are accelerations like the translational ones. */
static double gyration(const layout *L)
{
  return sqrt((L->J[0][0] + L->J[1][1] + L->J[2][2]) / (3 * L->mass));
}

static void random_zeta(uint64_t *s, double zeta[6], double lo, double hi)
{
  for (int j = 0; j < 6; j++)
    zeta[j] = test_uniform(s, lo, hi);
}

/* ======================================================================== */
/* decoupled layout: the SDOF closed form                                    */
/* ======================================================================== */

/* Four isolators at (+-a, 0, +-c) around the CG, unrotated, the same
 * (kx, ky, kz), diagonal inertia: every DOF decouples (the sums of a, c
 * and a c over the four vanish), lambda_x = 4 kx / m, lambda_y = 4 ky / m,
 * lambda_z = 4 kz / m, lambda_rx = 4 ky c^2 / Jx,
 * lambda_ry = 4 (kx c^2 + kz a^2) / Jy, lambda_rz = 4 ky a^2 / Jz.
 * mode_of[dof] is the ascending rank of that DOF's lambda. */
typedef struct decoupled {
  layout L;
  double lambda_dof[6];
  int mode_of[6];
} decoupled;

static void decoupled_layout(uint64_t *s, iso_units u, decoupled *D)
{
  layout *L = &D->L;
  int si = u == ISO_UNITS_SI;
  memset(D, 0, sizeof *D);
  L->units = u;
  L->g = si ? 1.0 : 386.089;
  L->mass = si ? test_uniform(s, 1.37, 41.3) : test_uniform(s, 3.91, 77.2);
  double jlo = si ? 0.0121 : 42.7, jhi = si ? 1.93 : 2210.0;
  for (int i = 0; i < 3; i++)
    L->J[i][i] = test_uniform(s, jlo, jhi);
  double r = si ? 0.283 : 11.3;
  double a = test_uniform(s, 0.11 * r, r), c = test_uniform(s, 0.11 * r, r);
  double klo = si ? 3.3e4 : 187.0, khi = si ? 8.1e5 : 4630.0;
  double kx = test_uniform(s, klo, khi), ky = test_uniform(s, klo, khi),
         kz = test_uniform(s, klo, khi);
  L->n = 4;
  const double sa[4] = {1, 1, -1, -1}, sc[4] = {1, -1, 1, -1};
  for (int n = 0; n < 4; n++) {
    L->pos[n][0] = sa[n] * a;
    L->pos[n][2] = sc[n] * c;
    L->k[n][0] = kx;
    L->k[n][1] = ky;
    L->k[n][2] = kz;
  }
  double m = L->mass / L->g;
  D->lambda_dof[0] = 4 * kx / m;
  D->lambda_dof[1] = 4 * ky / m;
  D->lambda_dof[2] = 4 * kz / m;
  D->lambda_dof[3] = 4 * ky * c * c / (L->J[0][0] / L->g);
  D->lambda_dof[4] = 4 * (kx * c * c + kz * a * a) / (L->J[1][1] / L->g);
  D->lambda_dof[5] = 4 * ky * a * a / (L->J[2][2] / L->g);
  for (int k = 0; k < 6; k++) {
    int rank = 0;
    for (int l = 0; l < 6; l++)
      rank += D->lambda_dof[l] < D->lambda_dof[k] || (D->lambda_dof[l] == D->lambda_dof[k] && l < k);
    D->mode_of[k] = rank;
  }
}

static double complex sdof_T(double r, double zeta)
{
  return (1 + 2 * I * zeta * r) / (1 - r * r + 2 * I * zeta * r);
}

static double complex lib_T(const iso_modes *md, const double zeta[6], int d, double f, int k)
{
  double re[6], im[6];
  iso_status st = iso_transmissibility(md, zeta, d, f, re, im);
  ASSERT_EQ_INT(st, ISO_OK);
  return re[k] + I * im[k];
}

/* On a decoupled layout T_d is the SDOF closed form at every r, the other
 * five entries vanish.  Relative error of the closed form near r = 1 is
 * amplified by 1 / (2 zeta) (the rounding of f_n enters 1 - r^2). */
static void frf_sdof_closed_form(void)
{
  uint64_t s = 0xf0f0001ULL;
  iso_modal_work *w = iso_modal_work_new();
  for (int t = 0; t < NLAYOUT; t++) {
    decoupled D;
    decoupled_layout(&s, t & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF, &D);
    double zeta[6];
    random_zeta(&s, zeta, 0.013, 0.37);
    if (t % 7 == 0)
      memset(zeta, 0, sizeof zeta); /* undamped, away from r = 1 */
    iso_modes md;
    ASSERT_EQ_INT(solve_layout(w, &D.L, &md), ISO_OK);
    double M[6][6], Minv[6][6];
    own_mass(&D.L, M, Minv);
    int before = test_failures;
    for (int d = 0; d < 3; d++) {
      int j = D.mode_of[d];
      double z = zeta[j], fn = sqrt(D.lambda_dof[d]) / (2 * PI);
      for (int p = 0; p <= 140; p++) {
        double r = p <= 100 ? pow(10.0, -3.0 + 6.0 * p / 100.0) : 0.9 + 0.005 * (p - 100);
        if (z == 0 && fabs(r - 1) < 0.02)
          continue;
        double re[6], im[6];
        ASSERT_EQ_INT(iso_transmissibility(&md, zeta, d, r * fn, re, im), ISO_OK);
        double complex want = sdof_T(r, z);
        double amp = z > 0 ? 1 + r / z : 1 + r * r / fabs(1 - r * r);
        double tol = 64 * N6 * EPS * amp * (1 + cabs(want));
        NEAR(re[d], creal(want), tol);
        NEAR(im[d], cimag(want), tol);
        for (int k = 0; k < 6; k++)
          if (k != d) {
            /* phi_jk error ~ eps / sqrt(M_kk) times Gamma ~ sqrt(m), times
             * the modal amplification */
            double off = 64 * N6 * EPS * sqrt(M[d][d] / M[k][k]) * amp * (1 + cabs(want));
            NEAR(re[k], 0, off);
            NEAR(im[k], 0, off);
          }
      }
    }
    if (test_failures != before) {
      fprintf(stderr, "  (layout %d)\n", t);
      break;
    }
  }
  iso_modal_work_free(w);
}

/* Golden-section search for the maximum of |T_d| over f in [lo, hi]. */
static double argmax_T(const iso_modes *md, const double zeta[6], int d, double lo, double hi)
{
  const double gr = (sqrt(5.0) - 1) / 2;
  double a = lo, b = hi, c = b - gr * (b - a), e = a + gr * (b - a);
  double fc = cabs(lib_T(md, zeta, d, c, d)), fe = cabs(lib_T(md, zeta, d, e, d));
  for (int it = 0; it < 200 && b - a > 1e-13 * b; it++) {
    if (fc > fe) {
      b = e;
      e = c;
      fe = fc;
      c = b - gr * (b - a);
      fc = cabs(lib_T(md, zeta, d, c, d));
    } else {
      a = c;
      c = e;
      fc = fe;
      e = a + gr * (b - a);
      fe = cabs(lib_T(md, zeta, d, e, d));
    }
  }
  return 0.5 * (a + b);
}

/* At resonance |T(f_n)| = sqrt(1 + (2 zeta)^2) / (2 zeta); the maximum of
 * |T|^2 = (1 + (2 zeta r)^2) / ((1 - r^2)^2 + (2 zeta r)^2) lies at
 * r_p^2 = (sqrt(1 + 8 zeta^2) - 1) / (4 zeta^2), just below 1. */
static void frf_resonance_peak(void)
{
  static const double zetas[] = {0.0173, 0.05, 0.1, 0.2371};
  uint64_t s = 0xf0f0002ULL;
  iso_modal_work *w = iso_modal_work_new();
  for (int t = 0; t < 50; t++) {
    decoupled D;
    decoupled_layout(&s, t & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF, &D);
    iso_modes md;
    ASSERT_EQ_INT(solve_layout(w, &D.L, &md), ISO_OK);
    for (size_t zi = 0; zi < sizeof zetas / sizeof zetas[0]; zi++) {
      double z = zetas[zi], zeta[6];
      for (int j = 0; j < 6; j++)
        zeta[j] = z;
      for (int d = 0; d < 3; d++) {
        double fn = sqrt(D.lambda_dof[d]) / (2 * PI);
        double at_fn = cabs(lib_T(&md, zeta, d, fn, d));
        double want = sqrt(1 + 4 * z * z) / (2 * z);
        NEAR(at_fn, want, 64 * N6 * EPS * (1 + 1 / z) * want);
        double rp = sqrt((sqrt(1 + 8 * z * z) - 1) / (4 * z * z));
        double peak = sqrt((1 + 4 * z * z * rp * rp) /
                           ((1 - rp * rp) * (1 - rp * rp) + 4 * z * z * rp * rp));
        double fstar = argmax_T(&md, zeta, d, 0.5 * fn, 1.2 * fn);
        /* golden section resolves r to ~ zeta sqrt(eps) (the peak is flat
         * to second order, curvature ~ |T| / zeta^2); the peak's offset
         * 1 - r_p ~ zeta^2 is 1e3 times larger than the tolerance */
        NEAR(fstar / fn, rp, 1e-6);
        double got = cabs(lib_T(&md, zeta, d, fstar, d));
        NEAR(got, peak, 64 * N6 * EPS * (1 + 1 / z) * peak + peak * 1e-12 / (z * z));
        ASSERT_TRUE(got >= at_fn); /* the maximum is not at f_n */
      }
    }
  }
  iso_modal_work_free(w);
}

/* ======================================================================== */
/* limits                                                                    */
/* ======================================================================== */

/* f = 0 exactly: T = e_d (no rigid modes); the modal sum has H = 0. */
static void frf_zero_frequency_exact(void)
{
  uint64_t s = 0xf0f0003ULL;
  iso_modal_work *w = iso_modal_work_new();
  for (int t = 0; t < 2 * NLAYOUT; t++) {
    layout L;
    random_layout(&s, t & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF, LAYOUT_J_EULER, &L);
    double zeta[6];
    random_zeta(&s, zeta, 0, 0.4);
    iso_modes md;
    ASSERT_EQ_INT(solve_layout(w, &L, &md), ISO_OK);
    for (int d = 0; d < 3; d++) {
      double re[6], im[6];
      ASSERT_EQ_INT(iso_transmissibility(&md, zeta, d, 0.0, re, im), ISO_OK);
      for (int k = 0; k < 6; k++) {
        ASSERT_TRUE(re[k] == (k == d ? 1.0 : 0.0));
        ASSERT_TRUE(im[k] == 0);
      }
    }
  }
  iso_modal_work_free(w);
}

/* Solve A X = B (6 x 6, n right-hand sides as columns) by LU. */
static void solve6(const double A[6][6], const double *B, int nrhs, double *X)
{
  double a[36];
  lapack_int ipiv[6];
  memcpy(a, A, sizeof a);
  memcpy(X, B, (size_t)(6 * nrhs) * sizeof(double));
  lapack_int info = LAPACKE_dgesv(LAPACK_ROW_MAJOR, 6, nrhs, a, 6, ipiv, X, nrhs);
  ASSERT_EQ_INT(info, 0);
}

/* 2-norm condition number of the symmetric K, from its eigenvalues. */
static double cond_sym(const double A[6][6])
{
  double a[36], ev[6];
  memcpy(a, A, sizeof a);
  lapack_int info = LAPACKE_dsyev(LAPACK_ROW_MAJOR, 'N', 'U', 6, a, 6, ev);
  ASSERT_EQ_INT(info, 0);
  return fabs(ev[5]) / fabs(ev[0]);
}

/* w -> 0: T_k -> delta_kd with T_k - delta_kd = w^2 (K^-1 M)_kd + O(w^4)
 * (the static deflection under a unit base acceleration).  At
 * f = 1e-4 f_1 the deviation is bounded by sum_j |phi_jk Gamma_jd|
 * (f / f_j)^2 / (1 - (f / f_j)^2); at 1e-3 f_1 (zeta = 0) the quotient
 * (T_k - delta_kd) / w^2 is compared with K^-1 M computed here. */
static void frf_low_frequency_limit(void)
{
  uint64_t s = 0xf0f0004ULL;
  iso_modal_work *w = iso_modal_work_new();
  for (int t = 0; t < 2 * NLAYOUT; t++) {
    layout L;
    random_layout(&s, t & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF, LAYOUT_J_EULER, &L);
    double zeta[6], zero[6] = {0};
    random_zeta(&s, zeta, 0.01, 0.4);
    iso_modes md;
    ASSERT_EQ_INT(solve_layout(w, &L, &md), ISO_OK);
    double M[6][6], Minv[6][6], K[6][6], X[36];
    own_mass(&L, M, Minv);
    own_stiffness(&L, K);
    solve6(K, &M[0][0], 6, X); /* X = K^-1 M, row-major */
    double ck = cond_sym(K);
    /* lambda_1 from the bound lambda_1 >= 1 / max eig(K^-1 M) is not
     * needed: f_1 is what sets the frequency scale of the test only */
    double f1 = md.freq_hz[0];
    int before = test_failures;
    for (int d = 0; d < 3; d++) {
      double re[6], im[6];
      double f = 1e-4 * f1, x = 1e-8; /* (f / f_1)^2 >= (f / f_j)^2 */
      ASSERT_EQ_INT(iso_transmissibility(&md, zeta, d, f, re, im), ISO_OK);
      for (int k = 0; k < 6; k++) {
        double B = modal_bound(M, Minv, k, d);
        double tol = B * x / (1 - x) * 1.01 + 16 * N6 * EPS * (1 + B);
        NEAR(re[k], k == d ? 1.0 : 0.0, tol);
        NEAR(im[k], 0, tol);
      }
      /* static deflection */
      f = 1e-3 * f1;
      x = 1e-6;
      double wv = 2 * PI * f, w2 = wv * wv;
      ASSERT_EQ_INT(iso_transmissibility(&md, zero, d, f, re, im), ISO_OK);
      for (int k = 0; k < 6; k++) {
        double B = modal_bound(M, Minv, k, d);
        double want = X[6 * k + d];
        /* truncation: sum |phi Gamma| / lambda_j * x_j / (1 - x_j), with
         * 1 / lambda_j <= 1 / lambda_1 = 1 / (w^2 / x); rounding of the
         * sum 1 + O(x) divided by w^2; LU error of K^-1 M */
        double scale_x = 0;
        for (int l = 0; l < 6; l++)
          scale_x = fmax(scale_x, fabs(X[6 * k + l]));
        double tol = B * (x / w2) * x / (1 - x) * 1.01 + 16 * N6 * EPS * (1 + B) / w2 +
                     16 * N6 * EPS * ck * scale_x;
        NEAR((re[k] - (k == d ? 1.0 : 0.0)) / w2, want, tol);
        ASSERT_TRUE(im[k] == 0);
      }
    }
    if (test_failures != before) {
      fprintf(stderr, "  (layout %d)\n", t);
      break;
    }
  }
  iso_modal_work_free(w);
}

/* zeta = 0, f >> f_n: SDOF T = 1 / (1 - r^2), so |T(10 f)| / |T(f)| =
 * (r^2 - 1) / (100 r^2 - 1) -> 1/100 and |T| r^2 -> 1 (the 1/f^2 tail).
 * Coupled layouts: w^2 T_k -> -(M^-1 K)_kd with remainder
 * sum |phi Gamma| lambda_j x_j / (1 - x_j), x_j = lambda_j / w^2. */
static void frf_high_frequency_undamped(void)
{
  uint64_t s = 0xf0f0005ULL;
  iso_modal_work *w = iso_modal_work_new();
  double zero[6] = {0};
  for (int t = 0; t < NLAYOUT; t++) {
    decoupled D;
    decoupled_layout(&s, t & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF, &D);
    iso_modes md;
    ASSERT_EQ_INT(solve_layout(w, &D.L, &md), ISO_OK);
    for (int d = 0; d < 3; d++) {
      double fn = sqrt(D.lambda_dof[d]) / (2 * PI);
      for (double r = 100; r <= 1e4; r *= 10) {
        /* rounding: T = 1 + H cancels to ~1/r^2, relative error eps r^2 */
        double t1 = cabs(lib_T(&md, zero, d, r * fn, d));
        double t10 = cabs(lib_T(&md, zero, d, 10 * r * fn, d));
        double tol = 64 * N6 * EPS * 100 * r * r;
        NEAR(t10 / t1, (r * r - 1) / (100 * r * r - 1), tol / 100);
        NEAR(100 * t10 / t1, 1.0, 1 / (r * r) + tol);
        NEAR(t1 * r * r, r * r / (r * r - 1), tol); /* |T| r^2 = 1 + 1/(r^2 - 1) */
      }
    }
  }
  for (int t = 0; t < 2 * NLAYOUT; t++) {
    layout L;
    random_layout(&s, t & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF, LAYOUT_J_EULER, &L);
    iso_modes md;
    ASSERT_EQ_INT(solve_layout(w, &L, &md), ISO_OK);
    double M[6][6], Minv[6][6], K[6][6], MK[6][6];
    own_mass(&L, M, Minv);
    own_stiffness(&L, K);
    double kscale = 0;
    for (int i = 0; i < 6; i++)
      for (int j = 0; j < 6; j++) {
        MK[i][j] = 0;
        double sa = 0;
        for (int l = 0; l < 6; l++) {
          MK[i][j] += Minv[i][l] * K[l][j];
          sa += fabs(Minv[i][l] * K[l][j]);
        }
        kscale = fmax(kscale, sa);
      }
    double lmax = md.lambda[5];
    for (double c = 30; c <= 3000; c *= 10) {
      double wv = sqrt(lmax) * c, w2 = wv * wv, x = lmax / w2;
      for (int d = 0; d < 3; d++) {
        double re[6], im[6];
        ASSERT_EQ_INT(iso_transmissibility(&md, zero, d, wv / (2 * PI), re, im), ISO_OK);
        for (int k = 0; k < 6; k++) {
          double B = modal_bound(M, Minv, k, d);
          double tol = B * lmax * x / (1 - x) * 1.01 + 16 * N6 * EPS * (1 + B) * w2 +
                       16 * N6 * EPS * kscale;
          NEAR(w2 * re[k], -MK[k][d], tol);
          ASSERT_TRUE(im[k] == 0);
        }
      }
    }
  }
  iso_modal_work_free(w);
}

/* zeta > 0, f >> f_n: SDOF |T| r / (2 zeta) -> 1 (the 1/f tail of viscous
 * damping); with q^2 = (1 + 1/(4 zeta^2 r^2)) / ((1 - 1/r^2)^2 +
 * 4 zeta^2 / r^2), |q - 1| <= 1/(8 zeta^2 r^2) + (2 + 4 zeta^2)/r^2.
 * Coupled layouts with modal damping: w T_k -> -i (M^-1 C)_kd with
 * M^-1 C = Phi diag(2 zeta_j w_j) Phi^T M. */
static void frf_high_frequency_damped(void)
{
  uint64_t s = 0xf0f0006ULL;
  iso_modal_work *w = iso_modal_work_new();
  for (int t = 0; t < NLAYOUT; t++) {
    decoupled D;
    decoupled_layout(&s, t & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF, &D);
    double zeta[6];
    random_zeta(&s, zeta, 0.021, 0.43);
    iso_modes md;
    ASSERT_EQ_INT(solve_layout(w, &D.L, &md), ISO_OK);
    for (int d = 0; d < 3; d++) {
      double z = zeta[D.mode_of[d]], fn = sqrt(D.lambda_dof[d]) / (2 * PI);
      for (double r = 1e3; r <= 1e5; r *= 10) {
        double t1 = cabs(lib_T(&md, zeta, d, r * fn, d));
        double t10 = cabs(lib_T(&md, zeta, d, 10 * r * fn, d));
        double round = 64 * N6 * EPS * 10 * r / z; /* 1 + H cancels to 2 zeta / r */
        double dev = 1 / (8 * z * z * r * r) + (2 + 4 * z * z) / (r * r);
        NEAR(t1 * r / (2 * z), 1.0, dev + round);
        NEAR(10 * t10 / t1, 1.0, 2 * dev + 2 * round);
        NEAR(t1, cabs(sdof_T(r, z)), round * cabs(sdof_T(r, z)));
      }
    }
  }
  for (int t = 0; t < 2 * NLAYOUT; t++) {
    layout L;
    random_layout(&s, t & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF, LAYOUT_J_EULER, &L);
    double zeta[6];
    random_zeta(&s, zeta, 0.021, 0.43);
    iso_modes md;
    ASSERT_EQ_INT(solve_layout(w, &L, &md), ISO_OK);
    double M[6][6], Minv[6][6], MC[6][6];
    own_mass(&L, M, Minv);
    /* M^-1 C = Phi diag(2 zeta w) Phi^T M, with M phi from our own M */
    double Mphi[6][6];
    for (int j = 0; j < 6; j++)
      for (int k = 0; k < 6; k++) {
        Mphi[j][k] = 0;
        for (int l = 0; l < 6; l++)
          Mphi[j][k] += M[k][l] * md.shape[j][l];
      }
    double cmax = 0;
    for (int k = 0; k < 6; k++)
      for (int d = 0; d < 6; d++) {
        MC[k][d] = 0;
        for (int j = 0; j < 6; j++)
          MC[k][d] += md.shape[j][k] * 2 * zeta[j] * sqrt(md.lambda[j]) * Mphi[j][d];
      }
    for (int j = 0; j < 6; j++)
      cmax = fmax(cmax, 2 * zeta[j] * sqrt(md.lambda[j]));
    double lmax = md.lambda[5], wmax = sqrt(lmax);
    for (double c = 1e4; c <= 1e6; c *= 10) {
      double wv = wmax * c;
      /* x + i y with x = lambda_j / w^2 <= 1/c^2, |y| = 2 zeta_j w_j / w <=
       * cmax / w: w T_k + i (M^-1 C)_kd = -sum phi Gamma (lambda_j / w +
       * w (x + i y)^2 / (1 - x - i y)) */
      double x = lmax / (wv * wv), y = cmax / wv;
      for (int d = 0; d < 3; d++) {
        double re[6], im[6];
        ASSERT_EQ_INT(iso_transmissibility(&md, zeta, d, wv / (2 * PI), re, im), ISO_OK);
        for (int k = 0; k < 6; k++) {
          double B = modal_bound(M, Minv, k, d);
          double rem = B * (lmax / wv + wv * (x + y) * (x + y) / (1 - x - y)) * 1.01;
          double round = 16 * N6 * EPS * (1 + B) * wv + 16 * N6 * EPS * B * cmax;
          NEAR(wv * im[k], -MC[k][d], rem + round);
          NEAR(wv * re[k], 0, rem + round);
        }
      }
    }
  }
  iso_modal_work_free(w);
}

/* ======================================================================== */
/* modal superposition = direct complex solve                                */
/* ======================================================================== */

/* Build C = M Phi diag(2 zeta_j w_j) Phi^T M from the modes (so the modal
 * equations decouple with the ratios zeta_j), solve (K - w^2 M + i w C) r =
 * -M e_d for the motion r relative to the base per unit base acceleration,
 * and the absolute acceleration is e_d + r'' = e_d - w^2 r. */
static void frf_matches_direct_solve(void)
{
  uint64_t s = 0xf0f0007ULL;
  iso_modal_work *w = iso_modal_work_new();
  double worst = 0;
  for (int t = 0; t < 2 * NLAYOUT; t++) {
    layout L;
    random_layout(&s, t & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF, LAYOUT_J_EULER, &L);
    double zeta[6];
    random_zeta(&s, zeta, 0.02, 0.3);
    iso_modes md;
    ASSERT_EQ_INT(solve_layout(w, &L, &md), ISO_OK);
    double M[6][6], Minv[6][6], K[6][6], C[6][6], Mphi[6][6];
    own_mass(&L, M, Minv);
    own_stiffness(&L, K);
    for (int j = 0; j < 6; j++)
      for (int k = 0; k < 6; k++) {
        Mphi[j][k] = 0;
        for (int l = 0; l < 6; l++)
          Mphi[j][k] += M[k][l] * md.shape[j][l];
      }
    for (int a = 0; a < 6; a++)
      for (int b = 0; b < 6; b++) {
        C[a][b] = 0;
        for (int j = 0; j < 6; j++)
          C[a][b] += Mphi[j][a] * 2 * zeta[j] * sqrt(md.lambda[j]) * Mphi[j][b];
      }
    double rho = gyration(&L);
    double freqs[64];
    int nf = 0;
    for (int p = 0; p < 30; p++)
      freqs[nf++] = 0.05 * md.freq_hz[0] * pow(400.0 * md.freq_hz[5] / md.freq_hz[0], p / 29.0);
    for (int j = 0; j < 6; j++) {
      freqs[nf++] = md.freq_hz[j];
      freqs[nf++] = md.freq_hz[j] * 0.993;
      freqs[nf++] = md.freq_hz[j] * 1.0071;
    }
    int before = test_failures;
    for (int p = 0; p < nf; p++) {
      double wv = 2 * PI * freqs[p], w2 = wv * wv;
      for (int d = 0; d < 3; d++) {
        double complex Z[36], b[6];
        lapack_int ipiv[6];
        for (int i = 0; i < 6; i++) {
          for (int j = 0; j < 6; j++)
            Z[6 * i + j] = K[i][j] - w2 * M[i][j] + I * wv * C[i][j];
          b[i] = -M[i][d];
        }
        lapack_int info = LAPACKE_zgesv(LAPACK_ROW_MAJOR, 6, 1, Z, 6, ipiv, b, 1);
        ASSERT_EQ_INT(info, 0);
        double complex T[6];
        for (int k = 0; k < 6; k++)
          T[k] = (k == d ? 1.0 : 0.0) - w2 * b[k];
        double re[6], im[6];
        ASSERT_EQ_INT(iso_transmissibility(&md, zeta, d, freqs[p], re, im), ISO_OK);
        /* relative to the largest entry, rotations times the radius of
         * gyration so all six are accelerations */
        double tmax = 0, err = 0;
        for (int k = 0; k < 6; k++) {
          double sc = k < 3 ? 1 : rho;
          tmax = fmax(tmax, sc * cabs(T[k]));
          err = fmax(err, sc * cabs(re[k] + I * im[k] - T[k]));
        }
        worst = fmax(worst, err / tmax);
        NEAR(err / tmax, 0, 1e-10);
      }
    }
    if (test_failures != before) {
      fprintf(stderr, "  (layout %d)\n", t);
      break;
    }
  }
  if (getenv("ISO_TEST_MARGINS"))
    printf("  worst relative difference %.3g\n", worst);
  iso_modal_work_free(w);
}

/* ======================================================================== */
/* rigid-body modes                                                          */
/* ======================================================================== */

/* ky = 0 on every unrotated isolator: y is unrestrained (a rigid mode,
 * phi = e_y / sqrt(m)).  K e_y = 0, so the absolute motion x = r + e_y u
 * obeys M x'' + C x' + K x = 0 for base input along y: the body does not
 * move, T = 0 in all six entries at every f > 0 (and at f = 0, the limit
 * f -> 0+ response.h documents).  With no stiffness at all every input
 * gives T = 0 (all H = -1, T = e_d - Phi Phi^T M e_d). */
static void frf_rigid_body_modes(void)
{
  uint64_t s = 0xf0f0008ULL;
  iso_modal_work *w = iso_modal_work_new();
  for (int t = 0; t < 2 * NLAYOUT; t++) {
    layout L;
    random_layout(&s, t & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF, LAYOUT_J_EULER, &L);
    int all_zero = t % 4 == 3;
    for (int n = 0; n < L.n; n++) {
      L.k[n][1] = 0;
      memset(L.rot[n], 0, sizeof L.rot[n]);
      if (all_zero)
        L.k[n][0] = L.k[n][2] = 0;
    }
    double zeta[6];
    random_zeta(&s, zeta, 0, 0.3);
    iso_modes md;
    ASSERT_EQ_INT(solve_layout(w, &L, &md), ISO_OK);
    ASSERT_EQ_INT(md.n_rigid, all_zero ? 6 : 1);
    double M[6][6], Minv[6][6];
    own_mass(&L, M, Minv);
    double f1 = all_zero ? 1.0 : md.freq_hz[1];
    double lam_ratio = all_zero ? 1 : md.lambda[5] / md.lambda[1];
    int before = test_failures;
    for (int p = 0; p <= 40; p++) {
      double f = p == 0 ? 0 : f1 * pow(10.0, -3 + 5.0 * (p - 1) / 39.0);
      for (int d = 0; d < 3; d++) {
        double re[6], im[6];
        ASSERT_EQ_INT(iso_transmissibility(&md, zeta, d, f, re, im), ISO_OK);
        for (int k = 0; k < 6; k++) {
          ASSERT_TRUE(isfinite(re[k]) && isfinite(im[k]));
          if (d == 1 || all_zero) {
            /* the rigid shape's error (eps lambda_max / gap) enters
             * through the participation of the elastic modes, amplified
             * by their |H| <= 1 / (2 zeta) near resonance */
            double B = modal_bound(M, Minv, k, d), zmin = 1;
            for (int j = 0; j < 6; j++)
              if (zeta[j] > 0)
                zmin = fmin(zmin, zeta[j]);
            double amp = 1 + 1 / (2 * zmin);
            double tol = 64 * N6 * EPS * (1 + B) * (1 + lam_ratio) * amp;
            NEAR(re[k], 0, tol);
            NEAR(im[k], 0, tol);
          }
        }
      }
    }
    if (test_failures != before) {
      fprintf(stderr, "  (layout %d)\n", t);
      break;
    }
  }
  iso_modal_work_free(w);
}

/* f = 0 with a rigid mode is the limit f -> 0+: compare T(0) with
 * T(1e-5 f_1) for inputs the rigid mode does not see (x, z when y is the
 * free DOF) and the one it does (y). */
static void frf_rigid_zero_frequency_is_limit(void)
{
  uint64_t s = 0xf0f0009ULL;
  iso_modal_work *w = iso_modal_work_new();
  for (int t = 0; t < NLAYOUT; t++) {
    layout L;
    random_layout(&s, t & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF, LAYOUT_J_EULER, &L);
    for (int n = 0; n < L.n; n++) {
      L.k[n][1] = 0;
      memset(L.rot[n], 0, sizeof L.rot[n]);
    }
    double zeta[6];
    random_zeta(&s, zeta, 0.01, 0.3);
    iso_modes md;
    ASSERT_EQ_INT(solve_layout(w, &L, &md), ISO_OK);
    double M[6][6], Minv[6][6];
    own_mass(&L, M, Minv);
    double x = 1e-10, f = 1e-5 * md.freq_hz[1];
    for (int d = 0; d < 3; d++) {
      double r0[6], i0[6], r1[6], i1[6];
      ASSERT_EQ_INT(iso_transmissibility(&md, zeta, d, 0, r0, i0), ISO_OK);
      ASSERT_EQ_INT(iso_transmissibility(&md, zeta, d, f, r1, i1), ISO_OK);
      for (int k = 0; k < 6; k++) {
        double B = modal_bound(M, Minv, k, d);
        /* elastic modes: |Re H| <= x / (1 - x), |Im H| <= 2 zeta x^1.5
         * (x = (f / f_1)^2, zeta < 0.3); the rigid mode has H = -1 at both */
        double tol = B * 1.01 * (x + 2 * 0.3 * x * sqrt(x)) + 16 * N6 * EPS * (1 + B);
        NEAR(r0[k], r1[k], tol);
        NEAR(i0[k], i1[k], tol);
      }
    }
  }
  iso_modal_work_free(w);
}

/* ======================================================================== */
/* point motion, arguments                                                   */
/* ======================================================================== */

/* p = t + theta x r, i.e. u = x + c ry - b rz, v = y + a rz - c rx,
 * w = z + b rx - a ry at r = (a, b, c). */
static void frf_point_motion_kinematics(void)
{
  uint64_t s = 0xf0f000aULL;
  for (int t = 0; t < 2000; t++) {
    double q[6], r[3], p[3];
    for (int k = 0; k < 6; k++)
      q[k] = test_uniform(&s, -3.7, 3.7);
    for (int i = 0; i < 3; i++)
      r[i] = test_uniform(&s, -14.3, 14.3);
    iso_point_motion(q, r, p);
    double a = r[0], b = r[1], c = r[2];
    double want[3] = {q[0] + c * q[4] - b * q[5], q[1] + a * q[5] - c * q[3],
                      q[2] + b * q[3] - a * q[4]};
    double scale[3] = {fabs(q[0]) + fabs(c * q[4]) + fabs(b * q[5]),
                       fabs(q[1]) + fabs(a * q[5]) + fabs(c * q[3]),
                       fabs(q[2]) + fabs(b * q[3]) + fabs(a * q[4])};
    for (int i = 0; i < 3; i++)
      NEAR(p[i], want[i], 4 * EPS * scale[i]);
    /* a pure translation moves every point alike; a pure rotation about
     * axis e_i moves a point on that axis not at all */
    double tr[6] = {q[0], q[1], q[2], 0, 0, 0}, pt[3];
    iso_point_motion(tr, r, pt);
    for (int i = 0; i < 3; i++)
      ASSERT_TRUE(pt[i] == q[i]);
    for (int i = 0; i < 3; i++) {
      double rot[6] = {0}, on_axis[3] = {0}, pr[3];
      rot[3 + i] = q[3 + i];
      on_axis[i] = r[i];
      iso_point_motion(rot, on_axis, pr);
      for (int l = 0; l < 3; l++)
        ASSERT_TRUE(pr[l] == 0);
    }
  }
}

static void frf_bad_arguments(void)
{
  uint64_t s = 0xf0f000bULL;
  layout L;
  random_layout(&s, ISO_UNITS_IN_LBF, LAYOUT_J_EULER, &L);
  iso_modal_work *w = iso_modal_work_new();
  iso_modes md;
  ASSERT_EQ_INT(solve_layout(w, &L, &md), ISO_OK);
  double zeta[6] = {0.1, 0.1, 0.1, 0.1, 0.1, 0.1}, re[6], im[6];
  const int bad_inputs[] = {-1, 3, 4, 5, 6, INT_MIN, INT_MAX};
  for (size_t i = 0; i < sizeof bad_inputs / sizeof bad_inputs[0]; i++)
    ASSERT_EQ_INT(iso_transmissibility(&md, zeta, bad_inputs[i], 37.3, re, im), ISO_EINVAL);
  const double bad_f[] = {-1.0, -37.3, -1e-300, -DBL_MIN, -INFINITY, INFINITY, NAN};
  for (size_t i = 0; i < sizeof bad_f / sizeof bad_f[0]; i++)
    for (int d = 0; d < 3; d++)
      ASSERT_EQ_INT(iso_transmissibility(&md, zeta, d, bad_f[i], re, im), ISO_EINVAL);
  for (int d = 0; d < 3; d++) {
    ASSERT_EQ_INT(iso_transmissibility(&md, zeta, d, 0.0, re, im), ISO_OK);
    ASSERT_EQ_INT(iso_transmissibility(&md, zeta, d, 37.3, re, im), ISO_OK);
  }
  iso_modal_work_free(w);
}

/* ---- numbers that lie ------------------------------------------------------ */

/* Far below every mode, T is the static limit e_d (|T| = 1 along the input
 * axis, 0 elsewhere) at any frequency down to the smallest subnormal: the
 * squares (wj/w)^2 that overflow below ~1e-160 Hz are not formed. */
static void frf_tiny_frequency_is_static_limit(void)
{
  uint64_t s = 0xf0f0a01ULL;
  iso_modal_work *w = iso_modal_work_new();
  for (int t = 0; t < 20; t++) {
    layout L;
    random_layout(&s, t & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF, LAYOUT_J_EULER, &L);
    iso_modes md;
    ASSERT_EQ_INT(solve_layout(w, &L, &md), ISO_OK);
    double zeta[6];
    random_zeta(&s, zeta, 0, 0.4);
    static const double f[] = {4.9406564584124654e-324, 1e-320, 1e-310, 1e-300, 1e-250,
                               1e-200, 1e-170, 1e-160,  1e-150, 1e-100, 1e-50, 1e-20};
    for (size_t i = 0; i < sizeof f / sizeof f[0]; i++)
      for (int d = 0; d < 3; d++) {
        double re[6], im[6];
        ASSERT_EQ_INT(iso_transmissibility(&md, zeta, d, f[i], re, im), ISO_OK);
        for (int k = 0; k < 6; k++) {
          ASSERT_TRUE(isfinite(re[k]) && isfinite(im[k]));
          ASSERT_NEAR(re[k], k == d ? 1.0 : 0.0, 1e-9);
          ASSERT_NEAR(im[k], 0.0, 1e-9);
        }
      }
  }
  iso_modal_work_free(w);
}

/* Every frequency from the smallest subnormal to the largest double gives a
 * finite T (with damping): no NaN, no infinity, no null in a report. */
static void frf_any_frequency_finite(void)
{
  uint64_t s = 0xf0f0a02ULL;
  iso_modal_work *w = iso_modal_work_new();
  for (int t = 0; t < 20; t++) {
    layout L;
    random_layout(&s, t & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF,
                  t & 2 ? LAYOUT_J_ROTATED : LAYOUT_J_DIAGONAL, &L);
    if (t % 5 == 4)
      L.n = 1; /* rigid-body modes too */
    iso_modes md;
    ASSERT_EQ_INT(solve_layout(w, &L, &md), ISO_OK);
    double zeta[6];
    random_zeta(&s, zeta, 1e-6, 0.5);
    for (int i = 0; i < 500; i++) {
      double f = pow(10.0, test_uniform(&s, -323, 308.25));
      if (i == 0)
        f = DBL_MAX;
      for (int d = 0; d < 3; d++) {
        double re[6], im[6];
        iso_status st = iso_transmissibility(&md, zeta, d, f, re, im);
        ASSERT_EQ_INT(st, ISO_OK);
        for (int k = 0; k < 6; k++)
          if (!isfinite(re[k]) || !isfinite(im[k])) {
            FAILF("layout %d, f = %g, input %d: T_%d = %g%+gi", t, f, d, k, re[k], im[k]);
            k = 6;
          }
      }
    }
  }
  iso_modal_work_free(w);
}

/* An undamped mode hit exactly (q = wj / w = 1, zeta = 0): the response is
 * infinite, and the answer is ISO_ENONFINITE, not NaN with ISO_OK. */
static void frf_undamped_resonance_is_an_error(void)
{
  uint64_t s = 0xf0f0a03ULL;
  layout L;
  random_layout(&s, ISO_UNITS_SI, LAYOUT_J_DIAGONAL, &L);
  iso_modal_work *w = iso_modal_work_new();
  iso_modes md;
  ASSERT_EQ_INT(solve_layout(w, &L, &md), ISO_OK);
  /* A frequency whose 2 pi f is exactly 2, and a mode with lambda = 4. */
  double f = 2.0 / (2.0 * PI);
  while (2.0 * PI * f > 2.0)
    f = nextafter(f, 0);
  while (2.0 * PI * f < 2.0)
    f = nextafter(f, 1);
  if (2.0 * PI * f != 2.0) {
    printf("no f with 2 pi f == 2 exactly; skipped\n");
    iso_modal_work_free(w);
    return;
  }
  md.lambda[0] = 4.0;
  double zeta[6] = {0, 0.05, 0.05, 0.05, 0.05, 0.05}, re[6], im[6];
  int excited = 0;
  for (int d = 0; d < 3; d++)
    if (md.participation[0][d] != 0) {
      excited = 1;
      ASSERT_EQ_INT(iso_transmissibility(&md, zeta, d, f, re, im), ISO_ENONFINITE);
    }
  ASSERT_TRUE(excited);
  zeta[0] = 0.01;
  for (int d = 0; d < 3; d++)
    ASSERT_EQ_INT(iso_transmissibility(&md, zeta, d, f, re, im), ISO_OK);
  iso_modal_work_free(w);
}

static const test_case cases[] = {
    {"frf_sdof_closed_form", frf_sdof_closed_form},
    {"frf_resonance_peak", frf_resonance_peak},
    {"frf_zero_frequency_exact", frf_zero_frequency_exact},
    {"frf_low_frequency_limit", frf_low_frequency_limit},
    {"frf_high_frequency_undamped", frf_high_frequency_undamped},
    {"frf_high_frequency_damped", frf_high_frequency_damped},
    {"frf_matches_direct_solve", frf_matches_direct_solve},
    {"frf_rigid_body_modes", frf_rigid_body_modes},
    {"frf_rigid_zero_frequency_is_limit", frf_rigid_zero_frequency_is_limit},
    {"frf_point_motion_kinematics", frf_point_motion_kinematics},
    {"frf_bad_arguments", frf_bad_arguments},
    {"frf_tiny_frequency_is_static_limit", frf_tiny_frequency_is_static_limit},
    {"frf_any_frequency_finite", frf_any_frequency_finite},
    {"frf_undamped_resonance_is_an_error", frf_undamped_resonance_is_an_error},
};

TEST_MAIN(cases)
