/*
 * test_modal.c - numerical tests of the 6-DOF modal solution.
 *
 * Known answers come from outside the library: the seed document's printed
 * matrices, eigenvalues, frequencies and mode shapes (Appendix A and B of
 * ../shared/seed/000_20669d5c4e1f7015.txt), closed-form solutions of
 * symmetric layouts, and identities any correct solution satisfies
 * (K phi = lambda M phi, phi^T M phi = I, sum_j Gamma_jk^2 = M_kk,
 * invariance under rigid motions of the whole layout).
 *
 * Tolerances:
 *   - seed comparisons: half a unit of the last printed digit;
 *   - identities: c * n * DBL_EPSILON scaled by the size of the quantities
 *     that enter (and by sqrt(cond(M)) or cond(M) where the Cholesky
 *     reduction amplifies rounding), n = 6; the factor c is stated where
 *     used.
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "isolayout/modal.h"
#include "isolayout/model.h"
#include "isolayout/problem.h"
#include "test.h"
#include "layouts.h"

#define N6 6
#define EPS DBL_EPSILON
#define NLAYOUT 200 /* random layouts per unit system */

/* ======================================================================== */
/* small linear algebra                                                      */
/* ======================================================================== */

static void mat3_transpose(const double A[3][3], double B[3][3])
{
  double T[3][3];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      T[i][j] = A[j][i];
  memcpy(B, T, sizeof T);
}

static void mat3_vec(const double A[3][3], const double x[3], double y[3])
{
  double t[3];
  for (int i = 0; i < 3; i++)
    t[i] = A[i][0] * x[0] + A[i][1] * x[1] + A[i][2] * x[2];
  memcpy(y, t, sizeof t);
}

/* Angles (degrees) with R = Rz(c) Ry(b) Rx(a); valid away from |b| = 90. */
static void euler_zyx(const double R[3][3], double ang[3])
{
  ang[0] = atan2(R[2][1], R[2][2]) * 180.0 / PI;
  ang[1] = atan2(-R[2][0], hypot(R[0][0], R[1][0])) * 180.0 / PI;
  ang[2] = atan2(R[1][0], R[0][0]) * 180.0 / PI;
}

static double maxabs6(const double A[6][6])
{
  double m = 0;
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++)
      if (fabs(A[i][j]) > m)
        m = fabs(A[i][j]);
  return m;
}

static double frob6(const double A[6][6])
{
  double s = 0;
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++)
      s += A[i][j] * A[i][j];
  return sqrt(s);
}

static double maxabsv(const double *v, int n)
{
  double m = 0;
  for (int i = 0; i < n; i++)
    if (fabs(v[i]) > m)
      m = fabs(v[i]);
  return m;
}

/* ======================================================================== */
/* layouts                                                                   */
/* ======================================================================== */

/* The layout struct, random_layout(), build_model(), solve_layout(),
 * own_mass() and own_stiffness() are in layouts.h (shared with test_frf.c). */

/* cond(M) = largest / smallest of m and the eigenvalues of J. */
static double cond_mass(const layout *L)
{
  double lo = L->mass, hi = L->mass;
  for (int i = 0; i < 3; i++) {
    if (L->Jeig[i] < lo)
      lo = L->Jeig[i];
    if (L->Jeig[i] > hi)
      hi = L->Jeig[i];
  }
  return hi / lo;
}

/* Smallest eigenvalue of M in consistent units. */
static double mu_min_mass(const layout *L)
{
  double lo = L->mass;
  for (int i = 0; i < 3; i++)
    if (L->Jeig[i] < lo)
      lo = L->Jeig[i];
  return lo / L->g;
}

/* Entry-wise rounding scale of K: for the translational (p = 0), coupling
 * (p = 1) and rotational (p = 2) blocks, sum_i kmax_i (1 + |r_i|)^p. */
static void k_scale(const layout *L, double S[6][6])
{
  double s[3] = {0, 0, 0};
  for (int n = 0; n < L->n; n++) {
    double km = maxabsv(L->k[n], 3), r = 0;
    for (int i = 0; i < 3; i++)
      r += (L->pos[n][i] - L->cg[i]) * (L->pos[n][i] - L->cg[i]);
    r = sqrt(r);
    s[0] += km;
    s[1] += km * (1 + r);
    s[2] += km * (1 + r) * (1 + r);
  }
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++)
      S[i][j] = s[(i >= 3) + (j >= 3)];
}

static int modes_all_finite(const iso_modes *r)
{
  const double *blocks[] = {&r->mass[0][0],         &r->stiffness[0][0],
                            r->lambda,              r->freq_hz,
                            &r->shape[0][0],        &r->participation[0][0],
                            &r->effective_mass[0][0], r->effective_mass_total,
                            &r->ked[0][0]};
  const int len[] = {36, 36, 6, 6, 36, 36, 36, 6, 36};
  for (int b = 0; b < 9; b++)
    for (int i = 0; i < len[b]; i++)
      if (!isfinite(blocks[b][i]))
        return 0;
  return isfinite(r->gravity);
}

/* Field-by-field bit equality (the struct has padding). */
static int modes_identical(const iso_modes *a, const iso_modes *b)
{
  return memcmp(a->mass, b->mass, sizeof a->mass) == 0 &&
         memcmp(a->stiffness, b->stiffness, sizeof a->stiffness) == 0 &&
         memcmp(a->lambda, b->lambda, sizeof a->lambda) == 0 &&
         memcmp(a->freq_hz, b->freq_hz, sizeof a->freq_hz) == 0 &&
         memcmp(a->shape, b->shape, sizeof a->shape) == 0 &&
         memcmp(a->participation, b->participation, sizeof a->participation) == 0 &&
         memcmp(a->effective_mass, b->effective_mass, sizeof a->effective_mass) == 0 &&
         memcmp(a->effective_mass_total, b->effective_mass_total,
                sizeof a->effective_mass_total) == 0 &&
         memcmp(a->ked, b->ked, sizeof a->ked) == 0 &&
         memcmp(a->dominant_dof, b->dominant_dof, sizeof a->dominant_dof) == 0 &&
         a->n_rigid == b->n_rigid && memcmp(&a->gravity, &b->gravity, sizeof a->gravity) == 0;
}

/* ======================================================================== */
/* seed examples                                                             */
/* ======================================================================== */

static iso_model *load_seed(const char *path, iso_problem **p)
{
  iso_diag diag;
  memset(&diag, 0, sizeof diag);
  iso_status st = iso_problem_load(path, p, &diag);
  if (st != ISO_OK) {
    FAILF("iso_problem_load(%s) = %d: %s:%d:%d: %s", path, (int)st, diag.file, diag.line,
          diag.column, diag.message);
    return NULL;
  }
  return (iso_model *)iso_problem_model(*p);
}

#define SEED1 ISO_SOURCE_DIR "/problems/seed_example1.yaml"
#define SEED2 ISO_SOURCE_DIR "/problems/seed_example2.yaml"

/* Appendix A, Example 1, as printed. */
static const double ex1_M[6] = {0.0907, 0.0907, 0.0907, 2.0829, 3.1425, 2.6813};
/* k = 1.0e+005 * (printed upper triangle, shown full). */
static const double ex1_K[6][6] = {
    {0.0720, 0, 0, 0, 0, 0.2815},          {0, 0.0960, 0, 0, 0, 0.0000},
    {0, 0, 0.0720, -0.2815, 0.0000, 0},    {0, 0, -0.2815, 2.8985, 0.0000, 0},
    {0, 0, 0.0000, 0.0000, 3.7582, 0},     {0.2815, 0.0000, 0, 0, 0, 4.3139}};
static const double ex1_lambda[6] = {0.3794, 0.5001, 1.0587, 1.1959, 1.8062, 1.9028};
/* "1. 31 Hz" in the document is 31.00 Hz (sqrt(0.3794e5)/2pi = 31.0005). */
static const double ex1_f[6] = {31.00, 35.59, 51.79, 55.04, 67.64, 69.43};
static const double ex1_phi[6][6] = {
    {0, 0, 2.8, 0.374, 0, 0},   {-2.95, 0, 0, 0, 0, 0.28},   {0, -3.32, 0, 0, 0, 0},
    {0, 0, 0, 0, -0.564, 0},    {0, 0, -1.79, 0.584, 0, 0},  {-1.52, 0, 0, 0, 0, -0.543}};

/* Appendix B, Example 2, as printed. */
static const double ex2_M[6] = {0.0233, 0.0233, 0.0233, 0.2336, 0.2725, 0.109};
static const double ex2_K[6][6] = {
    {3000, 0, 0, 0, 3000, 6000},   {0, 3000, 0, -3000, 0, 0},      {0, 0, 3000, -6000, 0, 0},
    {0, -3000, -6000, 47000, 0, 0}, {3000, 0, 0, 0, 62000, 6000},  {6000, 0, 0, 0, 6000, 39000}};
/* The document prints 2.2867 for the third eigenvalue; its frequency
 * 57.09 Hz gives (2 pi 57.09)^2 = 1.2867e5, and 2.2867 would break the
 * ascending order (next is 2.1907): a typo, checked in the table test. */
static const double ex2_lambda_printed[6] = {0.6707, 0.7501, 2.2867, 2.1907, 2.6280, 4.1983};
static const double ex2_lambda[6] = {0.6707, 0.7501, 1.2867, 2.1907, 2.6280, 4.1983};
static const double ex2_f[6] = {41.22, 43.59, 57.09, 74.49, 81.59, 103.1};
static const double ex2_phi[6][6] = {
    {0, 2.42, 4.85, 1.16, 0, 0},       {6.01, 0, 0, 0, -0.273, -1.12},
    {0, -5.86, 2.93, 0, 0, 0},         {-0.254, 0, 0, 0, -1.84, 0.831},
    {0, -1.64, -3.29, 1.71, 0, 0},     {2.58, 0, 0, 0, 0.455, 2.69}};

/* Half a unit of the third significant digit of v (the seed rounds mode
 * shapes to 3 significant digits and drops trailing zeros: "2.8" is 2.80,
 * "0.28" is 0.280).  A printed 0 is held to the finest printed unit. */
static double half_unit_3sig(double v)
{
  if (v == 0)
    return 0.0005;
  return 0.5 * pow(10.0, floor(log10(fabs(v))) - 2);
}

/* Half a unit of the fourth significant digit. */
static double half_unit_4sig(double v) { return 0.5 * pow(10.0, floor(log10(fabs(v))) - 3); }

/* The printed tables agree with each other and with the printed inputs:
 * M = (35 | 804 | 1213 | 1035)/386, f = sqrt(lambda)/2pi, and the mode
 * shapes are mass-normalized with the printed M (phi^T M phi = I up to the
 * rounding of phi to 3 digits and of M to 4 decimals). */
static void check_printed_tables(const double Mp[6], const double inputs[4],
                                 const double lam[6], const double f[6],
                                 const double phi[6][6], int lam_decimals_e5)
{
  for (int k = 0; k < 6; k++) {
    double exact = inputs[k < 3 ? 0 : k - 2] / 386.0;
    NEAR(Mp[k], exact, 0.00005 + 1e-12);
  }
  double dl = 0.5 * pow(10.0, -lam_decimals_e5) * 1e5; /* half unit of lambda */
  for (int j = 0; j < 6; j++) {
    double fl = sqrt(lam[j] * 1e5) / (2 * PI);
    /* |d f / d lambda| = 1 / (8 pi^2 f) */
    double tol = half_unit_4sig(f[j]) + dl / (8 * PI * PI * fl) + 1e-9;
    NEAR(fl, f[j], tol);
    if (j)
      ASSERT_TRUE(lam[j] > lam[j - 1]);
  }
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++) {
      double s = 0, bound = 0;
      for (int k = 0; k < 6; k++) {
        double dpi = phi[i][k] == 0 ? 0 : half_unit_3sig(phi[i][k]);
        double dpj = phi[j][k] == 0 ? 0 : half_unit_3sig(phi[j][k]);
        s += Mp[k] * phi[i][k] * phi[j][k];
        bound += 0.00005 * (fabs(phi[i][k]) + dpi) * (fabs(phi[j][k]) + dpj) +
                 Mp[k] * (dpi * fabs(phi[j][k]) + dpj * fabs(phi[i][k]) + dpi * dpj);
      }
      NEAR(s, i == j ? 1.0 : 0.0, bound);
    }
}

static void seed_example1_printed_tables_consistent(void)
{
  const double in[4] = {35, 804, 1213, 1035};
  check_printed_tables(ex1_M, in, ex1_lambda, ex1_f, ex1_phi, 4);
  /* The printed K follows from the printed isolator table by hand:
   * K_x,rz = -sum kx b = 6*1200*3.91, K_rx,rx = sum ky c^2 + kz b^2. */
  NEAR(ex1_K[0][5] * 1e5, 6 * 1200 * 3.91, 5);
  NEAR(ex1_K[3][3] * 1e5, 1600 * 4 * 5.3 * 5.3 + 1200 * 6 * 3.91 * 3.91, 5);
}

static void seed_example2_printed_tables_consistent(void)
{
  const double in[4] = {9.0, 90.17, 105.2, 42.08};
  check_printed_tables(ex2_M, in, ex2_lambda, ex2_f, ex2_phi, 4);
  /* The typo: the printed 2.2867 does not give 57.09 Hz, 1.2867 does. */
  double f_typo = sqrt(ex2_lambda_printed[2] * 1e5) / (2 * PI);
  ASSERT_TRUE(fabs(f_typo - ex2_f[2]) > 10.0);
  NEAR(pow(2 * PI * ex2_f[2], 2) / 1e5, 1.2867, 0.00005 + 8 * PI * PI * 57.09 * 0.005 / 1e5);
  /* Mode 3 (57.09 Hz) has y = -2 z and no rotation, so lambda = 3000/m:
   * the printed K and M confirm 1.2867, not 2.2867. */
  NEAR(3000.0 / (9.0 / 386.0) / 1e5, 1.2867, 0.00005);
}

static void check_mass_matrix(const char *path, const double Mp[6])
{
  iso_problem *p = NULL;
  iso_model *m = load_seed(path, &p);
  if (!m)
    return;
  NEAR(iso_model_gravity(m), 386.0, 0);
  double M[6][6];
  iso_model_mass_matrix(m, M);
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++)
      NEAR(M[i][j], i == j ? Mp[i] : 0.0, i == j ? 0.00005 + 1e-12 : 0.0);
  iso_problem_free(p);
}

static void check_stiffness_matrix(const char *path, const double Kp[6][6], double unit,
                                   double half)
{
  iso_problem *p = NULL;
  iso_model *m = load_seed(path, &p);
  if (!m)
    return;
  double K[6][6];
  iso_model_stiffness_matrix(m, K);
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++) {
      NEAR(K[i][j] / unit, Kp[i][j], half + 1e-12);
      NEAR(K[i][j], K[j][i], 8 * EPS * maxabs6(K));
    }
  iso_problem_free(p);
}

static void check_frequencies(const char *path, const double lam[6], const double f[6])
{
  iso_problem *p = NULL;
  iso_model *m = load_seed(path, &p);
  if (!m)
    return;
  iso_modal_work *w = iso_modal_work_new();
  iso_modes r;
  ASSERT_EQ_INT(iso_modal_solve(w, m, &r), ISO_OK);
  ASSERT_EQ_INT(r.n_rigid, 0);
  for (int j = 0; j < 6; j++) {
    NEAR(r.lambda[j] / 1e5, lam[j], 0.00005 + 1e-12);
    NEAR(r.freq_hz[j], f[j], half_unit_4sig(f[j]) + 1e-9);
  }
  iso_modal_work_free(w);
  iso_problem_free(p);
}

static void check_mode_shapes(const char *path, const double phi[6][6])
{
  iso_problem *p = NULL;
  iso_model *m = load_seed(path, &p);
  if (!m)
    return;
  iso_modal_work *w = iso_modal_work_new();
  iso_modes r;
  ASSERT_EQ_INT(iso_modal_solve(w, m, &r), ISO_OK);
  for (int j = 0; j < 6; j++) {
    double dot = 0;
    for (int k = 0; k < 6; k++)
      dot += r.shape[j][k] * phi[j][k];
    double sgn = dot < 0 ? -1.0 : 1.0; /* a mode's sign is arbitrary */
    for (int k = 0; k < 6; k++)
      NEAR(sgn * r.shape[j][k], phi[j][k], half_unit_3sig(phi[j][k]) + 1e-12);
  }
  iso_modal_work_free(w);
  iso_problem_free(p);
}

static void seed_example1_mass_matrix(void) { check_mass_matrix(SEED1, ex1_M); }
static void seed_example2_mass_matrix(void) { check_mass_matrix(SEED2, ex2_M); }
/* Example 1's K is printed as 1.0e+005 * (4 decimals); Example 2's as
 * integers. */
static void seed_example1_stiffness_matrix(void)
{
  check_stiffness_matrix(SEED1, ex1_K, 1e5, 0.00005);
}
static void seed_example2_stiffness_matrix(void)
{
  check_stiffness_matrix(SEED2, ex2_K, 1.0, 0.5);
}
static void seed_example1_frequencies(void) { check_frequencies(SEED1, ex1_lambda, ex1_f); }
static void seed_example2_frequencies(void) { check_frequencies(SEED2, ex2_lambda, ex2_f); }
static void seed_example1_mode_shapes(void) { check_mode_shapes(SEED1, ex1_phi); }
static void seed_example2_mode_shapes(void) { check_mode_shapes(SEED2, ex2_phi); }

/* ======================================================================== */
/* identities on random layouts                                              */
/* ======================================================================== */

/* Checks every identity of one solved layout.  Returns the number of
 * negative KED entries seen (allowed only with products of inertia). */
static int check_identities(const layout *L, const iso_modes *r, int diag_inertia)
{
  const double n = N6;
  double M[6][6], K[6][6], S[6][6];
  own_mass(L, M, NULL);
  own_stiffness(L, K);
  k_scale(L, S);
  double sc = sqrt(cond_mass(L));
  int negatives = 0;

  ASSERT_TRUE(modes_all_finite(r));
  ASSERT_EQ_INT(r->n_rigid, 0);
  NEAR(r->gravity, L->g, 0);
  /* The matrices the solve used are the ones the conventions give. */
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++) {
      NEAR(r->mass[i][j], M[i][j], 2 * EPS * fabs(M[i][j]));
      NEAR(r->stiffness[i][j], K[i][j], 16 * n * EPS * S[i][j]);
    }

  double lmax = r->lambda[5], kmax = maxabs6(r->stiffness), mmax = maxabs6(r->mass);
  double phimax = 0;
  for (int j = 0; j < 6; j++) {
    /* ascending, non-negative, f = sqrt(lambda)/2pi */
    ASSERT_TRUE(r->lambda[j] > 0);
    if (j)
      ASSERT_TRUE(r->lambda[j] >= r->lambda[j - 1] && r->freq_hz[j] >= r->freq_hz[j - 1]);
    ASSERT_REL(r->freq_hz[j], sqrt(r->lambda[j]) / (2 * PI), 2 * EPS);

    /* residual |K phi - lambda M phi|, scaled by (|K| + lambda |M|) |phi|;
     * the Cholesky reduction amplifies rounding by cond(L) = sqrt(cond M). */
    const double *phi = r->shape[j];
    double pm = maxabsv(phi, 6), res = 0;
    if (pm > phimax)
      phimax = pm;
    for (int i = 0; i < 6; i++) {
      double s = 0;
      for (int l = 0; l < 6; l++)
        s += (K[i][l] - r->lambda[j] * M[i][l]) * phi[l];
      if (fabs(s) > res)
        res = fabs(s);
    }
    double scale = (kmax + r->lambda[j] * mmax) * pm;
    NEAR(res / scale, 0, 8 * n * EPS * sc);

    /* sign convention: the largest-magnitude entry is positive */
    int big = 0;
    for (int k = 1; k < 6; k++)
      if (fabs(phi[k]) > fabs(phi[big]))
        big = k;
    ASSERT_TRUE(phi[big] > 0);

    /* orthonormality phi_i^T M phi_j = delta_ij */
    for (int i = 0; i < 6; i++) {
      double s = 0;
      for (int a = 0; a < 6; a++)
        for (int b = 0; b < 6; b++)
          s += r->shape[i][a] * M[a][b] * phi[b];
      NEAR(s, i == j ? 1.0 : 0.0, 4 * n * EPS * sc);
    }

    /* participation = M phi, effective mass = Gamma^2 g, KED */
    double Mphi[6], kedsum = 0, kedabs = 0, energy = 0;
    for (int k = 0; k < 6; k++) {
      Mphi[k] = 0;
      for (int l = 0; l < 6; l++)
        Mphi[k] += M[k][l] * phi[l];
      energy += phi[k] * Mphi[k];
    }
    for (int k = 0; k < 6; k++) {
      double mscale = 0;
      for (int l = 0; l < 6; l++)
        mscale += fabs(M[k][l] * phi[l]);
      NEAR(r->participation[j][k], Mphi[k], 2 * n * EPS * mscale);
      NEAR(r->effective_mass[j][k], Mphi[k] * Mphi[k] * L->g,
                  4 * n * EPS * mscale * mscale * L->g);
      double ked = phi[k] * Mphi[k] / energy;
      NEAR(r->ked[j][k], ked, 4 * n * EPS * fabs(phi[k]) * mscale / energy);
      kedsum += r->ked[j][k];
      kedabs += fabs(r->ked[j][k]);
      if (r->ked[j][k] < 0)
        negatives++;
      /* Translations: ked = m phi_k^2 / E >= 0 exactly; rotations too
       * when the inertia tensor is diagonal. */
      if (k < 3 || diag_inertia)
        ASSERT_TRUE(r->ked[j][k] >= 0);
    }
    NEAR(kedsum, 1.0, 4 * n * EPS * kedabs);
    int dom = 0;
    for (int k = 1; k < 6; k++)
      if (r->ked[j][k] > r->ked[j][dom])
        dom = k;
    ASSERT_EQ_INT(r->dominant_dof[j], dom);
  }
  /* iso_modes_residual's scale is max(|K|, lambda_max |M|) without |phi|. */
  double libres = iso_modes_residual(r);
  ASSERT_TRUE(libres >= 0);
  NEAR(libres, 0, 2 * 8 * n * EPS * sc * phimax);
  (void)lmax;

  /* sum over modes of the effective mass = M_kk g (m or J_kk, input units) */
  for (int k = 0; k < 6; k++) {
    double want = k < 3 ? L->mass : L->J[k - 3][k - 3];
    double s = 0;
    for (int j = 0; j < 6; j++)
      s += r->effective_mass[j][k];
    NEAR(s, want, 8 * n * EPS * sc * want);
    NEAR(r->effective_mass_total[k], want, 8 * n * EPS * sc * want);
  }
  return negatives;
}

static void identities_units(iso_units u, uint64_t seed)
{
  uint64_t s = seed;
  iso_modal_work *w = iso_modal_work_new();
  ASSERT_TRUE(w != NULL);
  int negatives = 0, general = 0;
  for (int t = 0; t < NLAYOUT; t++) {
    layout L;
    int diag = t % 4 == 0; /* a quarter with a diagonal inertia tensor */
    random_layout(&s, u, diag ? LAYOUT_J_DIAGONAL : LAYOUT_J_ROTATED, &L);
    iso_modes r;
    iso_status st = solve_layout(w, &L, &r);
    ASSERT_EQ_INT(st, ISO_OK);
    if (st)
      continue;
    int before = test_failures;
    int neg = check_identities(&L, &r, diag);
    negatives += neg;
    general += !diag;
    if (test_failures != before) {
      fprintf(stderr, "  (layout %d of seed %llu, %d isolators)\n", t,
              (unsigned long long)seed, L.n);
      break;
    }
  }
  /* With products of inertia phi_k (J phi)_k can be negative: the KED of
   * a rotational DOF is then not a share in [0, 1]; informational. */
  printf("  %d negative rotational KED entries over %d layouts with products of inertia\n",
         negatives, general);
  iso_modal_work_free(w);
}

static void identities_random_si(void) { identities_units(ISO_UNITS_SI, 0x5eed0001ULL); }
static void identities_random_inlbf(void) { identities_units(ISO_UNITS_IN_LBF, 0x5eed0002ULL); }

/* Repeated eigenvalues: eight equal isolators at the corners (+-a, +-a,
 * +-a) of a cube around the CG and J = j I give two triple roots
 * (translations 8k/m, rotations 16 k a^2 / j); the eigenvectors inside
 * each triple are not unique, the identities still hold. */
static void identities_repeated_eigenvalues(void)
{
  uint64_t s = 0x5eed0013ULL;
  iso_modal_work *w = iso_modal_work_new();
  for (int t = 0; t < NLAYOUT; t++) {
    layout L;
    random_layout(&s, t & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF, LAYOUT_J_DIAGONAL, &L);
    double j = L.Jeig[0], a = t & 1 ? test_uniform(&s, 0.031, 0.29) : test_uniform(&s, 1.3, 11.7);
    double k = L.k[0][0];
    memset(L.J, 0, sizeof L.J);
    memset(L.cg, 0, sizeof L.cg);
    for (int i = 0; i < 3; i++)
      L.J[i][i] = L.Jeig[i] = j;
    L.n = 8;
    for (int n = 0; n < 8; n++)
      for (int i = 0; i < 3; i++) {
        L.pos[n][i] = (n >> i) & 1 ? a : -a;
        L.k[n][i] = k;
        L.rot[n][i] = 0;
      }
    iso_modes r;
    ASSERT_EQ_INT(solve_layout(w, &L, &r), ISO_OK);
    int before = test_failures;
    check_identities(&L, &r, 1);
    /* u = x + c ry - b rz: rotation stiffness sum k (b^2 + c^2) = 16 k a^2 */
    double lt = 8 * k / (L.mass / L.g), lr = 16 * k * a * a / (j / L.g);
    double lo = fmin(lt, lr), hi = fmax(lt, lr);
    for (int m = 0; m < 6; m++)
      NEAR(r.lambda[m], m < 3 ? lo : hi, 16 * N6 * EPS * sqrt(cond_mass(&L)) * hi);
    if (test_failures != before) {
      fprintf(stderr, "  (layout %d)\n", t);
      break;
    }
  }
  iso_modal_work_free(w);
}

/* Changing an isolator through iso_model_set_field (positions, stiffness,
 * angles) gives the K of a model built with the new values. */
static void set_field_matches_rebuild(void)
{
  uint64_t s = 0x5eed0014ULL;
  for (int t = 0; t < NLAYOUT; t++) {
    layout L;
    random_layout(&s, t & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF, LAYOUT_J_ROTATED, &L);
    iso_model *m = build_model(&L);
    for (int e = 0; e < 6; e++) {
      size_t n = (size_t)(test_rng_next(&s) % (uint64_t)L.n);
      iso_field f = (iso_field)(test_rng_next(&s) % ISO_FIELD_COUNT);
      double v;
      if (f <= ISO_FIELD_Z)
        v = L.cg[f] + test_uniform(&s, -0.7, 0.7) * (t & 1 ? 0.3 : 12.0);
      else if (f <= ISO_FIELD_KZ)
        v = test_uniform(&s, 0, 2.0) * L.k[n][f - ISO_FIELD_KX];
      else
        v = test_uniform(&s, -83.3, 83.3);
      ASSERT_EQ_INT(iso_model_set_field(m, n, f, v), ISO_OK);
      ASSERT_TRUE(iso_model_get_field(m, n, f) == v);
      if (f <= ISO_FIELD_Z)
        L.pos[n][f] = v;
      else if (f <= ISO_FIELD_KZ)
        L.k[n][f - ISO_FIELD_KX] = v;
      else
        L.rot[n][f - ISO_FIELD_RX] = v;
    }
    iso_model *m2 = build_model(&L);
    double K[6][6], K2[6][6];
    iso_model_stiffness_matrix(m, K);
    iso_model_stiffness_matrix(m2, K2);
    for (int i = 0; i < 6; i++)
      for (int j = 0; j < 6; j++)
        ASSERT_TRUE(K[i][j] == K2[i][j]);
    iso_model_free(m);
    iso_model_free(m2);
  }
}

/* iso_modes_residual itself: perturb one mode shape entry by delta; the
 * residual of that mode becomes max_i |(K - lambda M)[i][k]| delta over the
 * documented scale max(|K|, lambda_max |M|). */
static void modes_residual_detects_perturbation(void)
{
  uint64_t s = 0x5eed0003ULL;
  iso_modal_work *w = iso_modal_work_new();
  for (int t = 0; t < NLAYOUT; t++) {
    layout L;
    random_layout(&s, t & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF, LAYOUT_J_ROTATED, &L);
    iso_modes r;
    ASSERT_EQ_INT(solve_layout(w, &L, &r), ISO_OK);
    int j = (int)(test_rng_next(&s) % 6), k = (int)(test_rng_next(&s) % 6);
    double delta = 1e-3 * maxabsv(r.shape[j], 6);
    r.shape[j][k] += delta;
    double col = 0;
    for (int i = 0; i < 6; i++) {
      double v = fabs(r.stiffness[i][k] - r.lambda[j] * r.mass[i][k]);
      if (v > col)
        col = v;
    }
    double kn = maxabs6(r.stiffness), mn = maxabs6(r.mass);
    double scale = kn > r.lambda[5] * mn ? kn : r.lambda[5] * mn;
    double want = col * delta / scale;
    /* the unperturbed residual (rounding) and the product's rounding */
    NEAR(iso_modes_residual(&r), want,
                1e-9 * want + 64 * N6 * EPS * sqrt(cond_mass(&L)) * maxabsv(r.shape[j], 6));
  }
  iso_modal_work_free(w);
}

/* ======================================================================== */
/* invariance                                                                */
/* ======================================================================== */

/* Eigenvalue perturbation bound: |d lambda| <= (|dK| + lambda |dM|) /
 * mu_min(M); the solver's own rounding enters the same way with
 * |dK| ~ eps |K|_F, |dM| ~ eps |M|_F. */
static double lambda_tol(const layout *L, const iso_modes *r, double dK, double dM, double c)
{
  double lmax = r->lambda[5];
  return (dK + lmax * dM + c * N6 * EPS * (frob6(r->stiffness) + lmax * frob6(r->mass))) /
         mu_min_mass(L);
}

static void rotate_layout(const layout *L, const double Q[3][3], layout *out)
{
  *out = *L;
  double QJ[3][3], Qt[3][3];
  mat3_transpose(Q, Qt);
  mat3_mul(Q, L->J, QJ);
  mat3_mul(QJ, Qt, out->J);
  for (int i = 0; i < 3; i++)
    for (int j = i + 1; j < 3; j++)
      out->J[i][j] = out->J[j][i] = 0.5 * (out->J[i][j] + out->J[j][i]);
  for (int n = 0; n < L->n; n++) {
    double r[3] = {L->pos[n][0] - L->cg[0], L->pos[n][1] - L->cg[1], L->pos[n][2] - L->cg[2]};
    mat3_vec(Q, r, r);
    for (int i = 0; i < 3; i++)
      out->pos[n][i] = L->cg[i] + r[i];
    double R[3][3], R2[3][3], back[3][3];
    rot_zyx(L->rot[n], R);
    mat3_mul(Q, R, R2);
    euler_zyx(R2, out->rot[n]);
    /* the decomposition itself: Rz Ry Rx of the angles rebuilds Q R */
    rot_zyx(out->rot[n], back);
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++)
        NEAR(back[i][j], R2[i][j], 64 * EPS);
  }
}

static void rotation_invariance(void)
{
  uint64_t s = 0x5eed0004ULL;
  iso_modal_work *w = iso_modal_work_new();
  for (int t = 0; t < 2 * NLAYOUT; t++) {
    layout L, L2;
    random_layout(&s, t & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF,
                  t % 3 != 0 ? LAYOUT_J_ROTATED : LAYOUT_J_DIAGONAL, &L);
    double Q[3][3];
    random_rotation(&s, Q);
    rotate_layout(&L, Q, &L2);
    iso_modes a, b;
    ASSERT_EQ_INT(solve_layout(w, &L, &a), ISO_OK);
    ASSERT_EQ_INT(solve_layout(w, &L2, &b), ISO_OK);
    /* K' = G K G^T and M' = G M G^T with G = diag(Q, Q) */
    double G[6][6] = {{0}}, GK[6][6], GM[6][6], S[6][6];
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++)
        G[i][j] = G[3 + i][3 + j] = Q[i][j];
    for (int i = 0; i < 6; i++)
      for (int j = 0; j < 6; j++) {
        double sk = 0, sm = 0;
        for (int p = 0; p < 6; p++)
          for (int q = 0; q < 6; q++) {
            sk += G[i][p] * a.stiffness[p][q] * G[j][q];
            sm += G[i][p] * a.mass[p][q] * G[j][q];
          }
        GK[i][j] = sk;
        GM[i][j] = sm;
      }
    k_scale(&L, S);
    double dK = 0, dM = 0;
    for (int i = 0; i < 6; i++)
      for (int j = 0; j < 6; j++) {
        double tk = 64 * N6 * EPS * S[i][j], tm = 16 * N6 * EPS * maxabs6(a.mass);
        NEAR(b.stiffness[i][j], GK[i][j], tk);
        NEAR(b.mass[i][j], GM[i][j], tm);
        dK += tk * tk;
        dM += tm * tm;
      }
    double tol = lambda_tol(&L, &a, sqrt(dK), sqrt(dM), 16);
    for (int j = 0; j < 6; j++)
      NEAR(b.lambda[j], a.lambda[j], tol);
  }
  iso_modal_work_free(w);
}

/* The special case the brief allows: a rotation about z only, added to
 * each isolator's rz when rx = ry = 0 (Rz(q) Rz(rz) = Rz(q + rz)). */
static void rotation_about_z_invariance(void)
{
  uint64_t s = 0x5eed0005ULL;
  iso_modal_work *w = iso_modal_work_new();
  for (int t = 0; t < NLAYOUT; t++) {
    layout L, L2;
    random_layout(&s, t & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF, LAYOUT_J_ROTATED, &L);
    for (int n = 0; n < L.n; n++)
      L.rot[n][0] = L.rot[n][1] = 0;
    double q = test_uniform(&s, -179.7, 179.7), Q[3][3];
    rot_axis(2, q, Q);
    L2 = L;
    double QJ[3][3], Qt[3][3];
    mat3_transpose(Q, Qt);
    mat3_mul(Q, L.J, QJ);
    mat3_mul(QJ, Qt, L2.J);
    for (int i = 0; i < 3; i++)
      for (int j = i + 1; j < 3; j++)
        L2.J[i][j] = L2.J[j][i] = 0.5 * (L2.J[i][j] + L2.J[j][i]);
    for (int n = 0; n < L.n; n++) {
      double r[3] = {L.pos[n][0] - L.cg[0], L.pos[n][1] - L.cg[1], L.pos[n][2] - L.cg[2]};
      mat3_vec(Q, r, r);
      for (int i = 0; i < 3; i++)
        L2.pos[n][i] = L.cg[i] + r[i];
      L2.rot[n][2] = L.rot[n][2] + q;
    }
    iso_modes a, b;
    ASSERT_EQ_INT(solve_layout(w, &L, &a), ISO_OK);
    ASSERT_EQ_INT(solve_layout(w, &L2, &b), ISO_OK);
    double S[6][6];
    k_scale(&L, S);
    double dK = 0;
    for (int i = 0; i < 6; i++)
      for (int j = 0; j < 6; j++)
        dK += pow(64 * N6 * EPS * S[i][j], 2);
    double tol = lambda_tol(&L, &a, sqrt(dK), 16 * N6 * EPS * frob6(a.mass), 16);
    for (int j = 0; j < 6; j++)
      NEAR(b.lambda[j], a.lambda[j], tol);
  }
  iso_modal_work_free(w);
}

/* Moving the model frame (cg and every position by the same vector)
 * changes nothing physical.  General shifts: the offsets position - cg
 * change by rounding only; dyadic shifts of dyadic coordinates (exact
 * sums and differences): K, M and the whole solution are bit-identical. */
static void translation_invariance(void)
{
  uint64_t s = 0x5eed0006ULL;
  iso_modal_work *w = iso_modal_work_new();
  for (int t = 0; t < 2 * NLAYOUT; t++) {
    layout L, L2;
    int si = t & 1;
    random_layout(&s, si ? ISO_UNITS_SI : ISO_UNITS_IN_LBF, LAYOUT_J_ROTATED, &L);
    int dyadic = t % 4 >= 2;
    double v[3], span = si ? 3.7 : 143.0;
    if (dyadic) { /* coordinates on a 2^-20 grid, shift on the same grid */
      for (int i = 0; i < 3; i++) {
        L.cg[i] = ldexp(floor(ldexp(L.cg[i], 20)), -20);
        for (int n = 0; n < L.n; n++)
          L.pos[n][i] = ldexp(floor(ldexp(L.pos[n][i], 20)), -20);
      }
    }
    for (int i = 0; i < 3; i++) {
      v[i] = test_uniform(&s, -span, span);
      if (dyadic)
        v[i] = ldexp(floor(ldexp(v[i], 20)), -20);
    }
    L2 = L;
    double smax = 0;
    for (int i = 0; i < 3; i++) {
      L2.cg[i] += v[i];
      smax = fmax(smax, fabs(L2.cg[i]));
      for (int n = 0; n < L.n; n++) {
        L2.pos[n][i] += v[i];
        smax = fmax(smax, fabs(L2.pos[n][i]));
      }
    }
    iso_modes a, b;
    ASSERT_EQ_INT(solve_layout(w, &L, &a), ISO_OK);
    ASSERT_EQ_INT(solve_layout(w, &L2, &b), ISO_OK);
    ASSERT_TRUE(memcmp(a.mass, b.mass, sizeof a.mass) == 0);
    if (dyadic) {
      ASSERT_TRUE(memcmp(a.stiffness, b.stiffness, sizeof a.stiffness) == 0);
      ASSERT_TRUE(modes_identical(&a, &b));
      continue;
    }
    /* Offsets change by at most dr = 2 eps smax (the shift's rounding and
     * the subtraction's): dK <= sum k (dr) in the coupling block and
     * sum k (2 |r| + dr) dr in the rotational one. */
    double dr = 2 * EPS * smax, S[6][6], dK = 0;
    k_scale(&L, S);
    for (int i = 0; i < 6; i++)
      for (int j = 0; j < 6; j++) {
        int blk = (i >= 3) + (j >= 3);
        double tol = 8 * dr * (blk == 0 ? 0 : blk == 1 ? S[0][0] : 2 * S[0][5]) +
                     16 * N6 * EPS * S[i][j];
        NEAR(b.stiffness[i][j], a.stiffness[i][j], tol);
        dK += tol * tol;
      }
    double tol = lambda_tol(&L, &a, sqrt(dK), 0, 16);
    for (int j = 0; j < 6; j++)
      NEAR(b.lambda[j], a.lambda[j], tol);
  }
  iso_modal_work_free(w);
}

/* A 90 degree rotation about one local axis swaps two stiffnesses in body
 * axes (R = Rz Ry Rx maps local to body):
 *   rz = 90: local x -> body y, local y -> body -x: [k1,k2,k3] ~ [k2,k1,k3]
 *   ry = 90: local z -> body x, local x -> body -z: ~ [k3,k2,k1]
 *   rx = 90: local y -> body z, local z -> body -y: ~ [k1,k3,k2]
 * and [90, 0, 90] = Rz(90) Rx(90): local x -> y, y -> z, z -> x:
 *   ~ [k3,k1,k2] (the order Rx Rz would give [k2,k3,k1] instead). */
static void rotation_90_swaps_stiffness(void)
{
  static const struct {
    double rot[3];
    int perm[3]; /* unrotated stiffness = k[perm] */
  } cases[] = {
      {{0, 0, 90}, {1, 0, 2}},  {{0, 0, -90}, {1, 0, 2}}, {{0, 0, 270}, {1, 0, 2}},
      {{0, 90, 0}, {2, 1, 0}},  {{0, -90, 0}, {2, 1, 0}}, {{90, 0, 0}, {0, 2, 1}},
      {{-90, 0, 0}, {0, 2, 1}}, {{90, 0, 90}, {2, 0, 1}}, {{0, 0, 180}, {0, 1, 2}},
  };
  uint64_t s = 0x5eed0007ULL;
  for (int t = 0; t < NLAYOUT; t++) {
    layout L;
    random_layout(&s, t & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF, LAYOUT_J_ROTATED, &L);
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
      layout A = L, B = L;
      for (int n = 0; n < L.n; n++) {
        memcpy(A.rot[n], cases[c].rot, sizeof A.rot[n]);
        memset(B.rot[n], 0, sizeof B.rot[n]);
        for (int i = 0; i < 3; i++)
          B.k[n][i] = L.k[n][cases[c].perm[i]];
      }
      iso_model *ma = build_model(&A), *mb = build_model(&B);
      double KA[6][6], KB[6][6], S[6][6];
      iso_model_stiffness_matrix(ma, KA);
      iso_model_stiffness_matrix(mb, KB);
      k_scale(&L, S);
      int before = test_failures;
      for (int i = 0; i < 6; i++)
        for (int j = 0; j < 6; j++)
          NEAR(KA[i][j], KB[i][j], 8 * N6 * EPS * S[i][j]);
      if (test_failures != before)
        fprintf(stderr, "  (rotation [%g, %g, %g])\n", cases[c].rot[0], cases[c].rot[1],
                cases[c].rot[2]);
      iso_model_free(ma);
      iso_model_free(mb);
    }
  }
}

/* The library's K against the one assembled here from the stated
 * kinematics, on random layouts with rotated isolators. */
static void stiffness_matches_kinematics(void)
{
  uint64_t s = 0x5eed0008ULL;
  for (int t = 0; t < 2 * NLAYOUT; t++) {
    layout L;
    random_layout(&s, t & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF, LAYOUT_J_ROTATED, &L);
    iso_model *m = build_model(&L);
    double K[6][6], K2[6][6], M[6][6], M2[6][6], S[6][6];
    iso_model_stiffness_matrix(m, K);
    iso_model_mass_matrix(m, M);
    own_stiffness(&L, K2);
    own_mass(&L, M2, NULL);
    k_scale(&L, S);
    for (int i = 0; i < 6; i++)
      for (int j = 0; j < 6; j++) {
        NEAR(K[i][j], K2[i][j], 16 * N6 * EPS * S[i][j]);
        NEAR(M[i][j], M2[i][j], 2 * EPS * fabs(M2[i][j]));
      }
    iso_model_free(m);
  }
}

/* ======================================================================== */
/* closed-form layouts                                                       */
/* ======================================================================== */

/* Four isolators at (+-a, -h, +-c) from the CG, unrotated, the same
 * (kx, ky, kz) each, diagonal inertia.  With u = x + c ry - b rz,
 * v = y + a rz - c rx, w = z + b rx - a ry and b = -h, the sums of a, c and
 * a c over the four vanish, leaving
 *   y:  4 ky / m                          (bounce, decoupled)
 *   ry: 4 (kx c^2 + kz a^2) / Jy          (decoupled)
 *   (x, rz): K = 4 [[kx, kx h], [kx h, ky a^2 + kx h^2]], M = diag(m, Jz)
 *   (z, rx): K = 4 [[kz, -kz h], [-kz h, ky c^2 + kz h^2]], M = diag(m, Jx)
 * and with h = 0 all six DOFs decouple: 4kx/m, 4kz/m, 4 ky c^2/Jx,
 * 4 ky a^2/Jz. */
typedef struct four_spring {
  double a, c, h, kx, ky, kz;
  double lambda[6];    /* consistent units */
  double shape[6][6];  /* mass-normalized */
} four_spring;

/* The two roots of det(K - lambda diag(m1, m2)) = 0 and their shapes,
 * written into dofs p (translation) and q (rotation). */
static void pair_modes(double K11, double K12, double K22, double m1, double m2, int p, int q,
                       double lam[2], double shp[2][6])
{
  if (K12 == 0) { /* uncoupled: the two DOFs on their own */
    double lp = K11 / m1, lq = K22 / m2;
    int lo = lp <= lq ? 0 : 1;
    lam[lo] = lp;
    lam[1 - lo] = lq;
    memset(shp, 0, 2 * 6 * sizeof(double));
    shp[lo][p] = 1 / sqrt(m1);
    shp[1 - lo][q] = 1 / sqrt(m2);
    return;
  }
  double A = m1 * m2, B = K11 * m2 + K22 * m1, C = K11 * K22 - K12 * K12;
  double D = (K11 * m2 - K22 * m1) * (K11 * m2 - K22 * m1) + 4 * K12 * K12 * m1 * m2;
  double hi = (B + sqrt(D)) / (2 * A);
  lam[1] = hi;
  lam[0] = C / (A * hi);
  for (int i = 0; i < 2; i++) {
    memset(shp[i], 0, 6 * sizeof(double));
    /* (K11 - lambda m1) x + K12 t = 0 -> (x, t) ~ (K12, lambda m1 - K11);
     * for the upper root use the second row, (K12, lambda m2 - K22)... */
    double x, th;
    if (i == 0) {
      x = K12;
      th = lam[i] * m1 - K11;
    } else {
      x = lam[i] * m2 - K22;
      th = K12;
    }
    double nrm = sqrt(m1 * x * x + m2 * th * th);
    shp[i][p] = x / nrm;
    shp[i][q] = th / nrm;
  }
}

static void four_spring_layout(uint64_t *s, iso_units u, int coupled, layout *L,
                               four_spring *F)
{
  int si = u == ISO_UNITS_SI;
  memset(L, 0, sizeof *L);
  L->units = u;
  L->g = si ? 1.0 : 386.089;
  L->mass = si ? test_uniform(s, 1.37, 41.3) : test_uniform(s, 3.91, 77.2);
  double jlo = si ? 0.0121 : 42.7, jhi = si ? 1.93 : 2210.0;
  for (int i = 0; i < 3; i++)
    L->J[i][i] = L->Jeig[i] = test_uniform(s, jlo, jhi);
  double r = si ? 0.283 : 11.3;
  F->a = test_uniform(s, 0.11 * r, r);
  F->c = test_uniform(s, 0.11 * r, r);
  F->h = coupled ? test_uniform(s, 0.07 * r, 0.8 * r) : 0;
  double klo = si ? 3.3e4 : 187.0, khi = si ? 8.1e5 : 4630.0;
  F->kx = test_uniform(s, klo, khi);
  F->ky = test_uniform(s, klo, khi);
  F->kz = test_uniform(s, klo, khi);
  L->n = 4;
  const double sa[4] = {1, 1, -1, -1}, sc[4] = {1, -1, 1, -1};
  for (int n = 0; n < 4; n++) {
    L->pos[n][0] = sa[n] * F->a;
    L->pos[n][1] = -F->h;
    L->pos[n][2] = sc[n] * F->c;
    L->k[n][0] = F->kx;
    L->k[n][1] = F->ky;
    L->k[n][2] = F->kz;
  }
  double m = L->mass / L->g, Jx = L->J[0][0] / L->g, Jy = L->J[1][1] / L->g,
         Jz = L->J[2][2] / L->g;
  double a = F->a, c = F->c, h = F->h;
  /* lambda and shapes, unsorted: slots 0..5 */
  double lam[6], shp[6][6];
  memset(shp, 0, sizeof shp);
  lam[0] = 4 * F->ky / m;
  shp[0][1] = 1 / sqrt(m);
  lam[1] = 4 * (F->kx * c * c + F->kz * a * a) / Jy;
  shp[1][4] = 1 / sqrt(Jy);
  double pl[2], ps[2][6];
  pair_modes(4 * F->kx, 4 * F->kx * h, 4 * (F->ky * a * a + F->kx * h * h), m, Jz, 0, 5, pl,
             ps);
  lam[2] = pl[0];
  lam[3] = pl[1];
  memcpy(shp[2], ps[0], sizeof shp[2]);
  memcpy(shp[3], ps[1], sizeof shp[3]);
  pair_modes(4 * F->kz, -4 * F->kz * h, 4 * (F->ky * c * c + F->kz * h * h), m, Jx, 2, 3, pl,
             ps);
  lam[4] = pl[0];
  lam[5] = pl[1];
  memcpy(shp[4], ps[0], sizeof shp[4]);
  memcpy(shp[5], ps[1], sizeof shp[5]);
  /* sort ascending */
  int idx[6] = {0, 1, 2, 3, 4, 5};
  for (int i = 1; i < 6; i++)
    for (int j = i; j > 0 && lam[idx[j]] < lam[idx[j - 1]]; j--) {
      int tmp = idx[j];
      idx[j] = idx[j - 1];
      idx[j - 1] = tmp;
    }
  for (int j = 0; j < 6; j++) {
    F->lambda[j] = lam[idx[j]];
    memcpy(F->shape[j], shp[idx[j]], sizeof F->shape[j]);
  }
}

static void check_four_spring(int coupled)
{
  uint64_t s = coupled ? 0x5eed0009ULL : 0x5eed000aULL;
  iso_modal_work *w = iso_modal_work_new();
  for (int t = 0; t < NLAYOUT; t++) {
    layout L;
    four_spring F;
    four_spring_layout(&s, t & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF, coupled, &L, &F);
    iso_modes r;
    ASSERT_EQ_INT(solve_layout(w, &L, &r), ISO_OK);
    ASSERT_EQ_INT(r.n_rigid, 0);
    int before = test_failures;
    double sc = sqrt(cond_mass(&L));
    for (int j = 0; j < 6; j++) {
      /* decoupled: C = L^-1 K L^-T is diagonal, a few roundings;
       * coupled: the usual eigenvalue bound */
      double tol = coupled ? 16 * N6 * EPS * sc * F.lambda[5] : 16 * N6 * EPS * F.lambda[j];
      NEAR(r.lambda[j], F.lambda[j], tol);
      ASSERT_REL(r.freq_hz[j], sqrt(F.lambda[j]) / (2 * PI), 16 * N6 * EPS * sc * F.lambda[5] / F.lambda[j]);
      /* shapes up to sign; eigenvector error ~ eps lambda_max / gap */
      double gap = INFINITY;
      for (int i = 0; i < 6; i++)
        if (i != j)
          gap = fmin(gap, fabs(F.lambda[i] - F.lambda[j]));
      double pm = maxabsv(F.shape[j], 6);
      double stol = 64 * N6 * EPS * sc * pm * (1 + F.lambda[5] / gap);
      double dot = 0;
      for (int k = 0; k < 6; k++)
        dot += r.shape[j][k] * F.shape[j][k];
      double sgn = dot < 0 ? -1 : 1;
      for (int k = 0; k < 6; k++)
        NEAR(sgn * r.shape[j][k], F.shape[j][k], stol);
    }
    if (test_failures != before) {
      fprintf(stderr, "  (layout %d: a %g c %g h %g k %g %g %g)\n", t, F.a, F.c, F.h, F.kx,
              F.ky, F.kz);
      break;
    }
  }
  iso_modal_work_free(w);
}

static void analytic_four_springs_decoupled(void) { check_four_spring(0); }
static void analytic_four_springs_below_cg(void) { check_four_spring(1); }

/* The bounce frequency in the familiar form f = sqrt(4k/m)/(2 pi) with m
 * in consistent units, in-lbf: 4 isolators of ky = 1873.4 lbf/in under a
 * 28.37 lbm body (m = 28.37/386.089 lbf s^2/in). */
static void analytic_bounce_frequency_inlbf(void)
{
  layout L;
  four_spring F;
  uint64_t s = 0x5eed000bULL;
  four_spring_layout(&s, ISO_UNITS_IN_LBF, 1, &L, &F);
  L.mass = 28.37;
  for (int n = 0; n < 4; n++)
    L.k[n][1] = 1873.4;
  iso_modal_work *w = iso_modal_work_new();
  iso_modes r;
  ASSERT_EQ_INT(solve_layout(w, &L, &r), ISO_OK);
  double f = sqrt(4 * 1873.4 / (28.37 / 386.089)) / (2 * PI); /* 50.81... Hz */
  int found = 0;
  for (int j = 0; j < 6; j++)
    if (r.dominant_dof[j] == ISO_DOF_Y) {
      found++;
      ASSERT_REL(r.freq_hz[j], f, 16 * N6 * EPS);
      ASSERT_REL(r.effective_mass[j][ISO_DOF_Y], 28.37, 16 * N6 * EPS);
    }
  ASSERT_EQ_INT(found, 1);
  iso_modal_work_free(w);
}

/* ======================================================================== */
/* rigid-body modes                                                          */
/* ======================================================================== */

static void check_rigid(const layout *L, const iso_modes *r, int want_rigid)
{
  ASSERT_TRUE(modes_all_finite(r));
  ASSERT_EQ_INT(r->n_rigid, want_rigid);
  for (int j = 0; j < 6; j++) {
    if (j < want_rigid) {
      ASSERT_TRUE(r->lambda[j] == 0);
      ASSERT_TRUE(r->freq_hz[j] == 0);
    } else {
      ASSERT_TRUE(r->lambda[j] > 0);
    }
  }
  /* still M-orthonormal, effective masses still sum to M_kk g */
  double M[6][6];
  own_mass(L, M, NULL);
  double sc = sqrt(cond_mass(L));
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++) {
      double s = 0;
      for (int a = 0; a < 6; a++)
        for (int b = 0; b < 6; b++)
          s += r->shape[i][a] * M[a][b] * r->shape[j][b];
      NEAR(s, i == j ? 1.0 : 0.0, 4 * N6 * EPS * sc);
    }
  for (int k = 0; k < 6; k++) {
    double want = k < 3 ? L->mass : L->J[k - 3][k - 3];
    NEAR(r->effective_mass_total[k], want, 8 * N6 * EPS * sc * want);
    double ks = 0;
    for (int j = 0; j < 6; j++)
      ks += r->ked[k][j];
    NEAR(ks, 1.0, 64 * N6 * EPS);
  }
}

/* A single isolator restrains 3 DOFs: 3 rigid modes. */
static void rigid_single_isolator(void)
{
  uint64_t s = 0x5eed000cULL;
  iso_modal_work *w = iso_modal_work_new();
  for (int t = 0; t < NLAYOUT; t++) {
    layout L;
    random_layout(&s, t & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF,
                  t & 2 ? LAYOUT_J_ROTATED : LAYOUT_J_DIAGONAL, &L);
    L.n = 1;
    iso_modes r;
    ASSERT_EQ_INT(solve_layout(w, &L, &r), ISO_OK);
    int before = test_failures;
    check_rigid(&L, &r, 3);
    if (test_failures != before) {
      fprintf(stderr, "  (layout %d, lambda %g %g %g %g)\n", t, r.lambda[0], r.lambda[1],
              r.lambda[2], r.lambda[3]);
      break;
    }
  }
  iso_modal_work_free(w);
}

/* Isolators on one line through the CG (direction d, every stiffness
 * nonzero, rotated or not): rotation about d is unrestrained, theta = d
 * moves each point by d x (t d) = 0.  The rigid mode is (0, d) normalized
 * with J: phi = (0, d) / sqrt(d^T J d / g). */
static void rigid_isolators_on_a_line(void)
{
  uint64_t s = 0x5eed000dULL;
  iso_modal_work *w = iso_modal_work_new();
  for (int t = 0; t < NLAYOUT; t++) {
    layout L;
    random_layout(&s, t & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF,
                  t & 2 ? LAYOUT_J_ROTATED : LAYOUT_J_DIAGONAL, &L);
    double d[3];
    if (t % 4 == 0) { /* along x */
      d[0] = 1;
      d[1] = d[2] = 0;
    } else {
      double Q[3][3];
      random_rotation(&s, Q);
      for (int i = 0; i < 3; i++)
        d[i] = Q[i][0];
    }
    double span = t & 1 ? 0.31 : 12.3;
    if (L.n < 2)
      L.n = 2;
    for (int n = 0; n < L.n; n++) {
      double tt = test_uniform(&s, -span, span);
      for (int i = 0; i < 3; i++)
        L.pos[n][i] = L.cg[i] + tt * d[i];
    }
    iso_modes r;
    ASSERT_EQ_INT(solve_layout(w, &L, &r), ISO_OK);
    int before = test_failures;
    check_rigid(&L, &r, 1);
    double dJd = 0;
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++)
        dJd += d[i] * L.J[i][j] * d[j];
    double nrm = sqrt(dJd / L.g), dot = 0;
    for (int i = 0; i < 3; i++)
      dot += r.shape[0][3 + i] * d[i];
    /* eigenvector error: eps lambda_max / gap in y = L^T phi, times
     * |L^-T| = 1 / sqrt(mu_min(M)) in phi */
    double sgn = dot < 0 ? -1 : 1;
    double tol = 64 * N6 * EPS * (1 + r.lambda[5] / r.lambda[1]) / sqrt(mu_min_mass(&L));
    for (int k = 0; k < 3; k++) {
      NEAR(r.shape[0][k], 0, tol);
      NEAR(sgn * r.shape[0][3 + k], d[k] / nrm, tol);
    }
    if (test_failures != before) {
      fprintf(stderr, "  (layout %d, d %g %g %g, lambda %g %g)\n", t, d[0], d[1], d[2],
              r.lambda[0], r.lambda[1]);
      break;
    }
  }
  iso_modal_work_free(w);
}

/* ky = 0 on every unrotated isolator: y appears in no spring (v carries
 * the only y), so y is a rigid mode, phi = e_y / sqrt(m/g). */
static void rigid_zero_stiffness_direction(void)
{
  uint64_t s = 0x5eed000eULL;
  iso_modal_work *w = iso_modal_work_new();
  for (int t = 0; t < NLAYOUT; t++) {
    layout L;
    random_layout(&s, t & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF,
                  t & 2 ? LAYOUT_J_ROTATED : LAYOUT_J_DIAGONAL, &L);
    for (int n = 0; n < L.n; n++) {
      L.k[n][1] = 0;
      memset(L.rot[n], 0, sizeof L.rot[n]);
    }
    iso_modes r;
    ASSERT_EQ_INT(solve_layout(w, &L, &r), ISO_OK);
    int before = test_failures;
    check_rigid(&L, &r, 1);
    double phi_y = 1 / sqrt(L.mass / L.g);
    for (int k = 0; k < 6; k++)
      NEAR(r.shape[0][k], k == 1 ? phi_y : 0,
           64 * N6 * EPS * (1 + r.lambda[5] / r.lambda[1]) / sqrt(mu_min_mass(&L)));
    if (test_failures != before) {
      fprintf(stderr, "  (layout %d)\n", t);
      break;
    }
  }
  iso_modal_work_free(w);
}

/* Only ky on every isolator (vertical springs): x, z and ry are free. */
static void rigid_vertical_springs_only(void)
{
  uint64_t s = 0x5eed000fULL;
  iso_modal_work *w = iso_modal_work_new();
  for (int t = 0; t < NLAYOUT; t++) {
    layout L;
    random_layout(&s, t & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF,
                  t & 2 ? LAYOUT_J_ROTATED : LAYOUT_J_DIAGONAL, &L);
    for (int n = 0; n < L.n; n++) {
      L.k[n][0] = L.k[n][2] = 0;
      memset(L.rot[n], 0, sizeof L.rot[n]);
    }
    iso_modes r;
    ASSERT_EQ_INT(solve_layout(w, &L, &r), ISO_OK);
    int before = test_failures;
    check_rigid(&L, &r, 3);
    if (test_failures != before) {
      fprintf(stderr, "  (layout %d)\n", t);
      break;
    }
  }
  iso_modal_work_free(w);
}

/* No stiffness at all: six rigid modes, nothing non-finite. */
static void rigid_all_zero_stiffness(void)
{
  uint64_t s = 0x5eed0010ULL;
  iso_modal_work *w = iso_modal_work_new();
  for (int t = 0; t < NLAYOUT; t++) {
    layout L;
    random_layout(&s, t & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF,
                  t & 2 ? LAYOUT_J_ROTATED : LAYOUT_J_DIAGONAL, &L);
    for (int n = 0; n < L.n; n++)
      memset(L.k[n], 0, sizeof L.k[n]);
    if (t % 5 == 0)
      L.n = 0; /* no isolators at all */
    iso_modes r;
    ASSERT_EQ_INT(solve_layout(w, &L, &r), ISO_OK);
    check_rigid(&L, &r, 6);
    ASSERT_TRUE(iso_modes_residual(&r) == 0);
  }
  iso_modal_work_free(w);
}

/* ======================================================================== */
/* errors                                                                    */
/* ======================================================================== */

static void base_matrices(double M[6][6], double K[6][6])
{
  layout L;
  uint64_t s = 0x5eed0011ULL;
  random_layout(&s, ISO_UNITS_IN_LBF, LAYOUT_J_ROTATED, &L);
  own_mass(&L, M, NULL);
  own_stiffness(&L, K);
}

static void solve_matrices_indefinite_mass(void)
{
  double M[6][6], K[6][6];
  base_matrices(M, K);
  iso_modal_work *w = iso_modal_work_new();
  iso_modes r;
  /* indefinite: a negative diagonal entry */
  double Mi[6][6];
  memcpy(Mi, M, sizeof Mi);
  Mi[4][4] = -0.2371;
  ASSERT_EQ_INT(iso_modal_solve_matrices(w, Mi, K, 386.089, &r), ISO_EMASS);
  /* indefinite with a positive diagonal: |M_34| > sqrt(M_33 M_44) */
  memcpy(Mi, M, sizeof Mi);
  Mi[3][4] = Mi[4][3] = 1.37 * sqrt(M[3][3] * M[4][4]);
  ASSERT_EQ_INT(iso_modal_solve_matrices(w, Mi, K, 386.089, &r), ISO_EMASS);
  /* singular (semidefinite) */
  memcpy(Mi, M, sizeof Mi);
  Mi[1][1] = 0;
  ASSERT_EQ_INT(iso_modal_solve_matrices(w, Mi, K, 386.089, &r), ISO_EMASS);
  /* all zero */
  memset(Mi, 0, sizeof Mi);
  ASSERT_EQ_INT(iso_modal_solve_matrices(w, Mi, K, 386.089, &r), ISO_EMASS);
  /* and the workspace still solves a good problem afterwards, as a fresh
   * one does */
  iso_modes a, b;
  ASSERT_EQ_INT(iso_modal_solve_matrices(w, M, K, 386.089, &a), ISO_OK);
  iso_modal_work *w2 = iso_modal_work_new();
  ASSERT_EQ_INT(iso_modal_solve_matrices(w2, M, K, 386.089, &b), ISO_OK);
  ASSERT_TRUE(modes_identical(&a, &b));
  /* an indefinite M right after a good one (the factor cached) */
  memcpy(Mi, M, sizeof Mi);
  Mi[0][0] = -M[0][0];
  ASSERT_EQ_INT(iso_modal_solve_matrices(w, Mi, K, 386.089, &r), ISO_EMASS);
  ASSERT_EQ_INT(iso_modal_solve_matrices(w, M, K, 386.089, &a), ISO_OK);
  ASSERT_TRUE(modes_identical(&a, &b));
  iso_modal_work_free(w);
  iso_modal_work_free(w2);
}

static void solve_matrices_nonfinite(void)
{
  double M[6][6], K[6][6];
  base_matrices(M, K);
  iso_modal_work *w = iso_modal_work_new();
  iso_modes r;
  double X[6][6];
  const double bad[3] = {NAN, INFINITY, -INFINITY};
  for (int b = 0; b < 3; b++)
    for (int e = 0; e < 36; e += 7) {
      memcpy(X, K, sizeof X);
      X[e / 6][e % 6] = bad[b];
      ASSERT_EQ_INT(iso_modal_solve_matrices(w, M, X, 386.089, &r), ISO_ENONFINITE);
      memcpy(X, M, sizeof X);
      X[e / 6][e % 6] = bad[b];
      ASSERT_EQ_INT(iso_modal_solve_matrices(w, X, K, 386.089, &r), ISO_ENONFINITE);
    }
  iso_modal_work_free(w);
}

/* The setters refuse what would make M not positive definite. */
static void setters_refuse_bad_mass(void)
{
  iso_model *m = iso_model_new(ISO_UNITS_IN_LBF);
  ASSERT_EQ_INT(iso_model_set_mass(m, 0.0), ISO_ERANGE);
  ASSERT_EQ_INT(iso_model_set_mass(m, -3.71), ISO_ERANGE);
  ASSERT_EQ_INT(iso_model_set_mass(m, NAN), ISO_ERANGE);
  ASSERT_EQ_INT(iso_model_set_mass(m, INFINITY), ISO_ERANGE);
  const double neg[3][3] = {{804.3, 0, 0}, {0, -12.7, 0}, {0, 0, 1035.1}};
  /* |J_xy| > sqrt(J_xx J_yy) = 988.1 */
  const double indef[3][3] = {{804.3, 1000.7, 0}, {1000.7, 1213.9, 0}, {0, 0, 1035.1}};
  const double asym[3][3] = {{804.3, 17.1, 0}, {-17.1, 1213.9, 0}, {0, 0, 1035.1}};
  const double sing[3][3] = {{804.3, 0, 0}, {0, 0, 0}, {0, 0, 1035.1}};
  ASSERT_EQ_INT(iso_model_set_inertia(m, neg), ISO_ERANGE);
  ASSERT_EQ_INT(iso_model_set_inertia(m, indef), ISO_ERANGE);
  ASSERT_EQ_INT(iso_model_set_inertia(m, asym), ISO_ERANGE);
  ASSERT_EQ_INT(iso_model_set_inertia(m, sing), ISO_ERANGE);
  ASSERT_EQ_INT(iso_model_set_gravity(m, 0.0), ISO_ERANGE);
  iso_model_free(m);
}

/* ======================================================================== */
/* workspace reuse                                                           */
/* ======================================================================== */

static void solve_fresh(const layout *L, iso_modes *out)
{
  iso_modal_work *w = iso_modal_work_new();
  ASSERT_EQ_INT(solve_layout(w, L, out), ISO_OK);
  iso_modal_work_free(w);
}

static void workspace_reuse_bit_identical(void)
{
  uint64_t s = 0x5eed0012ULL;
  iso_modal_work *w = iso_modal_work_new();
  for (int t = 0; t < NLAYOUT; t++) {
    layout A, B;
    iso_units u = t & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF;
    random_layout(&s, u, LAYOUT_J_ROTATED, &A);
    random_layout(&s, u, LAYOUT_J_ROTATED, &B);
    iso_modes fa, fb, r;
    solve_fresh(&A, &fa);
    solve_fresh(&B, &fb);
    /* A, B, A: each result equals a fresh workspace's */
    ASSERT_EQ_INT(solve_layout(w, &A, &r), ISO_OK);
    ASSERT_TRUE(modes_identical(&r, &fa));
    ASSERT_EQ_INT(solve_layout(w, &B, &r), ISO_OK);
    ASSERT_TRUE(modes_identical(&r, &fb));
    ASSERT_EQ_INT(solve_layout(w, &A, &r), ISO_OK);
    ASSERT_TRUE(modes_identical(&r, &fa));
    /* A twice in a row (the cached factor) */
    ASSERT_EQ_INT(solve_layout(w, &A, &r), ISO_OK);
    ASSERT_TRUE(modes_identical(&r, &fa));

    /* only M changes: A with another mass, then with J_xx one ulp up,
     * then A */
    layout A2 = A, A3 = A;
    A2.mass = A.mass * 1.7311;
    A3.J[0][0] = nextafter(A.J[0][0], INFINITY);
    iso_modes f2, f3;
    solve_fresh(&A2, &f2);
    solve_fresh(&A3, &f3);
    ASSERT_EQ_INT(solve_layout(w, &A2, &r), ISO_OK);
    ASSERT_TRUE(modes_identical(&r, &f2));
    ASSERT_TRUE(r.lambda[5] != fa.lambda[5]);
    ASSERT_EQ_INT(solve_layout(w, &A, &r), ISO_OK);
    ASSERT_TRUE(modes_identical(&r, &fa));
    ASSERT_EQ_INT(solve_layout(w, &A3, &r), ISO_OK);
    ASSERT_TRUE(modes_identical(&r, &f3));
    ASSERT_EQ_INT(solve_layout(w, &A, &r), ISO_OK);
    ASSERT_TRUE(modes_identical(&r, &fa));

    /* only K changes: A with one isolator moved */
    layout A4 = A;
    A4.pos[0][1] += 0.37 * (u == ISO_UNITS_SI ? 0.01 : 1.0);
    iso_modes f4;
    solve_fresh(&A4, &f4);
    ASSERT_EQ_INT(solve_layout(w, &A4, &r), ISO_OK);
    ASSERT_TRUE(modes_identical(&r, &f4));
    ASSERT_EQ_INT(solve_layout(w, &A, &r), ISO_OK);
    ASSERT_TRUE(modes_identical(&r, &fa));
  }
  iso_modal_work_free(w);
}

/* ---- numbers that lie: scale, denormals, overflow ------------------------ */

/* A layout in units scaled by s for masses and inertias and t for
 * stiffnesses (a consistent change of units: lambda scales by t / s) is
 * solved to the same modes and shapes, with no rigid-body roots, whatever
 * the scale: the rounding bound is relative to the problem's own scale. */
static void scaled_units_no_rigid_modes(void)
{
  static const double st[][2] = {{1e-280, 1e-280}, {1e-280, 1e-200}, {1e-150, 1e-50},
                                 {1e-20, 1},       {1, 1e-20},       {2.385e-9, 7.1e-3},
                                 {1e20, 1},        {1e150, 1e50},    {1e280, 1e280},
                                 {1e280, 1e200},   {1e-100, 1e100},  {1e100, 1e-100}};
  uint64_t seed = 0x5eed0a01ULL;
  iso_modal_work *w = iso_modal_work_new();
  for (int t = 0; t < 40; t++) {
    layout L, S;
    random_layout(&seed, t & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF,
                  t & 2 ? LAYOUT_J_ROTATED : LAYOUT_J_DIAGONAL, &L);
    iso_modes r0, r;
    ASSERT_EQ_INT(solve_layout(w, &L, &r0), ISO_OK);
    ASSERT_EQ_INT(r0.n_rigid, 0);
    for (size_t k = 0; k < sizeof st / sizeof st[0]; k++) {
      S = L;
      S.mass *= st[k][0];
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
          S.J[i][j] *= st[k][0];
      for (int n = 0; n < S.n; n++)
        for (int i = 0; i < 3; i++)
          S.k[n][i] *= st[k][1];
      iso_status status = solve_layout(w, &S, &r);
      ASSERT_EQ_INT(status, ISO_OK);
      if (status != ISO_OK)
        continue;
      ASSERT_EQ_INT(r.n_rigid, 0);
      ASSERT_TRUE(modes_all_finite(&r));
      double ratio = st[k][1] / st[k][0];
      for (int j = 0; j < 6; j++) {
        ASSERT_REL(r.lambda[j], r0.lambda[j] * ratio, 1e-9);
        /* shapes scale by 1/sqrt(s); compare the KED shares, unitless */
        for (int d = 0; d < 6; d++)
          ASSERT_NEAR(r.ked[j][d], r0.ked[j][d], 1e-8);
      }
    }
  }
  iso_modal_work_free(w);
}

/* The eigenvalues of D^-1/2 K D^-1/2 (D = diag K) at or below 64 n eps of
 * the largest: the directions K leaves free, judged on K alone. */
static int equilibrated_nullity(const double K[6][6])
{
  double a[36], ev[6], d[6];
  for (int i = 0; i < 6; i++)
    d[i] = K[i][i] > 0 ? 1 / sqrt(K[i][i]) : 0;
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++)
      a[6 * i + j] = d[i] * K[i][j] * d[j];
  if (LAPACKE_dsyev(LAPACK_ROW_MAJOR, 'N', 'U', 6, a, 6, ev) != 0)
    return -1;
  int n = 0;
  for (int j = 0; j < 6; j++)
    n += ev[j] <= 64 * 6 * DBL_EPSILON * fmax(fabs(ev[0]), fabs(ev[5]));
  return n;
}

/* A body whose modes span more than double precision resolves (a mass of
 * 1e-50 beside an inertia of 804, Jz = 1e-20, stiffnesses 1e30 apart) is
 * refused with ISO_ERANGE: its small roots are not rigid-body modes. */
static void out_of_scale_is_erange_not_rigid(void)
{
  uint64_t seed = 0x5eed0a02ULL;
  iso_modal_work *w = iso_modal_work_new();
  int refused = 0, solved = 0;
  for (int t = 0; t < 300; t++) {
    layout L;
    random_layout(&seed, t & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF,
                  t & 2 ? LAYOUT_J_ROTATED : LAYOUT_J_DIAGONAL, &L);
    /* one of: the mass, one principal inertia, one stiffness direction
     * scaled by 10^(+-[0, 60]) */
    double f = pow(10.0, test_uniform(&seed, -60, 60));
    switch (t % 3) {
    case 0:
      L.mass *= f;
      break;
    case 1: {
      double d[3] = {L.Jeig[0], L.Jeig[1], L.Jeig[2] * f};
      double E3[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
      spd_tensor(E3, d, L.J);
      break;
    }
    default:
      for (int n = 0; n < L.n; n++)
        L.k[n][1] *= f;
      break;
    }
    iso_modes r;
    iso_status st = solve_layout(w, &L, &r);
    if (st == ISO_OK) {
      solved++;
      /* A root is called rigid only where K itself, on its own scale, is
       * singular to double precision (a soft direction that no DOF's
       * units can separate); never for a mass out of scale. */
      double K[6][6];
      own_stiffness(&L, K);
      if (r.n_rigid > equilibrated_nullity(K) || (t % 3 != 2 && r.n_rigid != 0))
        FAILF("layout %d (factor %g): %d rigid roots, K's own nullity %d", t, f, r.n_rigid,
              equilibrated_nullity(K));
      ASSERT_TRUE(modes_all_finite(&r));
    } else {
      refused++;
      if (st != ISO_ERANGE && st != ISO_ENONFINITE)
        FAILF("layout %d (factor %g): status %s", t, f, iso_status_name(st));
    }
  }
  printf("out of scale: %d solved, %d refused\n", solved, refused);
  ASSERT_TRUE(solved > 0 && refused > 0);
  /* The attack's cases, exactly. */
  iso_model *m = iso_model_new(ISO_UNITS_IN_LBF);
  double J[3][3] = {{804, 0, 0}, {0, 1213, 0}, {0, 0, 1035}};
  iso_model_set_mass(m, 1e-50);
  iso_model_set_inertia(m, J);
  const double pos[4][3] = {{5, -3.9, -5.3}, {5, -3.9, 5.3}, {-5, -3.9, 5.3}, {-5, -3.9, -5.3}};
  for (int i = 0; i < 4; i++) {
    iso_isolator iso = {NULL, {pos[i][0], pos[i][1], pos[i][2]}, {1200, 1600, 1200}, {0, 0, 0}};
    iso_model_add_isolator(m, &iso);
  }
  iso_modes r;
  ASSERT_EQ_INT(iso_modal_solve(w, m, &r), ISO_ERANGE);
  iso_model_set_mass(m, 35);
  J[2][2] = 1e-20;
  iso_model_set_inertia(m, J);
  ASSERT_EQ_INT(iso_modal_solve(w, m, &r), ISO_ERANGE);
  J[2][2] = 1035;
  iso_model_set_inertia(m, J);
  ASSERT_EQ_INT(iso_modal_solve(w, m, &r), ISO_OK);
  ASSERT_EQ_INT(r.n_rigid, 0);
  iso_model_free(m);
  iso_modal_work_free(w);
}

/* Masses that are not normal doubles, and K/M that overflows: an error,
 * never NaN frequencies with ISO_OK. */
static void denormal_and_overflow_refused(void)
{
  double M[6][6], K[6][6], X[6][6];
  base_matrices(M, K);
  iso_modal_work *w = iso_modal_work_new();
  iso_modes r;
  static const double tiny[] = {4.9406564584124654e-324, 1e-320, 2.5e-311, 1e-308};
  for (size_t t = 0; t < sizeof tiny / sizeof tiny[0]; t++)
    for (int d = 0; d < 6; d++) {
      memcpy(X, M, sizeof X);
      for (int j = 0; j < 6; j++)
        X[d][j] = X[j][d] = j == d ? tiny[t] : 0.0;
      iso_status st = iso_modal_solve_matrices(w, X, K, 1.0, &r);
      if (st == ISO_OK && !modes_all_finite(&r))
        FAILF("M[%d][%d] = %g: ISO_OK with non-finite modes", d, d, tiny[t]);
      ASSERT_TRUE(st != ISO_OK);
    }
  /* K / M overflows: a light body on stiff springs. */
  memcpy(X, M, sizeof X);
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++)
      X[i][j] *= 1e-300;
  double Y[6][6];
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++)
      Y[i][j] = K[i][j] * 1e10;
  ASSERT_EQ_INT(iso_modal_solve_matrices(w, X, Y, 1.0, &r), ISO_ENONFINITE);
  iso_modal_work_free(w);
}

/* Random M and K over the whole exponent range: whatever the status, an
 * ISO_OK solution is finite throughout and its rigid count is K's. */
static void outputs_finite_fuzz(void)
{
  uint64_t seed = 0x5eed0a03ULL;
  iso_modal_work *w = iso_modal_work_new();
  int ok = 0, refused = 0;
  for (int t = 0; t < 2000; t++) {
    layout L;
    random_layout(&seed, ISO_UNITS_SI, t & 1 ? LAYOUT_J_ROTATED : LAYOUT_J_DIAGONAL, &L);
    double M[6][6], K[6][6];
    own_mass(&L, M, NULL);
    own_stiffness(&L, K);
    double sm = pow(10.0, test_uniform(&seed, -320, 308));
    double sk = pow(10.0, test_uniform(&seed, -320, 308));
    for (int i = 0; i < 6; i++)
      for (int j = 0; j < 6; j++) {
        M[i][j] *= sm;
        K[i][j] *= sk;
      }
    iso_modes r;
    iso_status st = iso_modal_solve_matrices(w, M, K, 1.0, &r);
    if (st == ISO_OK) {
      ok++;
      if (!modes_all_finite(&r))
        FAILF("case %d (mass x %g, stiffness x %g): ISO_OK with non-finite modes", t, sm, sk);
      if (r.n_rigid != 0)
        FAILF("case %d (mass x %g, stiffness x %g): %d rigid modes of a restrained layout", t,
              sm, sk, r.n_rigid);
    } else {
      refused++;
      if (st != ISO_ENONFINITE && st != ISO_ERANGE && st != ISO_EMASS)
        FAILF("case %d: status %s", t, iso_status_name(st));
    }
  }
  printf("fuzz: %d solved, %d refused\n", ok, refused);
  ASSERT_TRUE(ok > 100 && refused > 100);
  iso_modal_work_free(w);
}

/* The inertia checks (symmetry, positive definiteness) do not depend on
 * the units: J s is accepted or refused as J is, for s over the whole
 * exponent range. */
static void inertia_checks_scale_free(void)
{
  const double good[3][3] = {{2.385, -0.31, 0.17}, {-0.31, 3.17, 0.05}, {0.17, 0.05, 2.71}};
  const double indefinite[3][3] = {{1, 2, 0}, {2, 1, 0}, {0, 0, 1}};
  const double asym[3][3] = {{2, 0.5, 0}, {0.4, 2, 0}, {0, 0, 2}};
  iso_model *m = iso_model_new(ISO_UNITS_SI);
  for (int e = -1000; e <= 1000; e += 37) {
    double s = ldexp(1.0, e), A[3][3];
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++)
        A[i][j] = good[i][j] * s;
    ASSERT_EQ_INT(iso_model_set_inertia(m, A), ISO_OK);
    double B[3][3];
    iso_model_get_inertia(m, B);
    ASSERT_TRUE(memcmp(A, B, sizeof A) == 0);
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++)
        A[i][j] = indefinite[i][j] * s;
    ASSERT_EQ_INT(iso_model_set_inertia(m, A), ISO_ERANGE);
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++)
        A[i][j] = asym[i][j] * s;
    ASSERT_EQ_INT(iso_model_set_inertia(m, A), ISO_ERANGE);
  }
  /* Near DBL_MAX the mean of J and J^T does not overflow. */
  double H[3][3] = {{1.7e308, 1e307, 0}, {1e307, 1.7e308, 0}, {0, 0, 1.7e308}};
  ASSERT_EQ_INT(iso_model_set_inertia(m, H), ISO_OK);
  double B[3][3];
  iso_model_get_inertia(m, B);
  ASSERT_TRUE(memcmp(H, B, sizeof H) == 0);
  iso_model_free(m);
}

static const test_case cases[] = {
    {"seed_example1_printed_tables_consistent", seed_example1_printed_tables_consistent},
    {"seed_example2_printed_tables_consistent", seed_example2_printed_tables_consistent},
    {"seed_example1_mass_matrix", seed_example1_mass_matrix},
    {"seed_example1_stiffness_matrix", seed_example1_stiffness_matrix},
    {"seed_example1_frequencies", seed_example1_frequencies},
    {"seed_example1_mode_shapes", seed_example1_mode_shapes},
    {"seed_example2_mass_matrix", seed_example2_mass_matrix},
    {"seed_example2_stiffness_matrix", seed_example2_stiffness_matrix},
    {"seed_example2_frequencies", seed_example2_frequencies},
    {"seed_example2_mode_shapes", seed_example2_mode_shapes},
    {"identities_random_si", identities_random_si},
    {"identities_random_inlbf", identities_random_inlbf},
    {"identities_repeated_eigenvalues", identities_repeated_eigenvalues},
    {"modes_residual_detects_perturbation", modes_residual_detects_perturbation},
    {"set_field_matches_rebuild", set_field_matches_rebuild},
    {"stiffness_matches_kinematics", stiffness_matches_kinematics},
    {"rotation_invariance", rotation_invariance},
    {"rotation_about_z_invariance", rotation_about_z_invariance},
    {"translation_invariance", translation_invariance},
    {"rotation_90_swaps_stiffness", rotation_90_swaps_stiffness},
    {"analytic_four_springs_decoupled", analytic_four_springs_decoupled},
    {"analytic_four_springs_below_cg", analytic_four_springs_below_cg},
    {"analytic_bounce_frequency_inlbf", analytic_bounce_frequency_inlbf},
    {"rigid_single_isolator", rigid_single_isolator},
    {"rigid_isolators_on_a_line", rigid_isolators_on_a_line},
    {"rigid_zero_stiffness_direction", rigid_zero_stiffness_direction},
    {"rigid_vertical_springs_only", rigid_vertical_springs_only},
    {"rigid_all_zero_stiffness", rigid_all_zero_stiffness},
    {"solve_matrices_indefinite_mass", solve_matrices_indefinite_mass},
    {"solve_matrices_nonfinite", solve_matrices_nonfinite},
    {"setters_refuse_bad_mass", setters_refuse_bad_mass},
    {"workspace_reuse_bit_identical", workspace_reuse_bit_identical},
    {"scaled_units_no_rigid_modes", scaled_units_no_rigid_modes},
    {"out_of_scale_is_erange_not_rigid", out_of_scale_is_erange_not_rigid},
    {"denormal_and_overflow_refused", denormal_and_overflow_refused},
    {"outputs_finite_fuzz", outputs_finite_fuzz},
    {"inertia_checks_scale_free", inertia_checks_scale_free},
};

TEST_MAIN(cases)
