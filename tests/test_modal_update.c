/*
 * test_modal_update.c - the solve near a nominal layout (modal_update.c)
 * against the LAPACK reference, iso_modal_solve_matrices().
 *
 * Samples are the random layouts of layouts.h (3-12 isolators, random
 * positions, stiffnesses and rotations, inertia tensors with products of
 * inertia) with every isolator stiffness changed by a uniform relative
 * amount in +-10 % per axis, and in one case the mass, the inertia tensor
 * and the CG changed too.  Each sample is solved both ways and checked:
 *   - frequencies agree to 1e-12 relative, widened to eps lambda_max /
 *     lambda_j for a mode far below the highest: dsyev's eigenvalues are
 *     good to about eps lambda_max absolute (it is backward stable on the
 *     reduced matrix), so such a low mode is known no better than that by
 *     the reference itself (the programs print how many modes used it);
 *   - shapes agree to 1e-10 of their largest entry, up to sign, for a mode
 *     whose gap to its neighbours is at least GAP_SHAPES lambda_max; inside
 *     a cluster of closer modes, where no solver fixes the individual
 *     shapes, the projector sum phi phi^T over the cluster agrees instead
 *     (or the fallback was taken and the answers are identical);
 *   - the identities of a solution (residual of K phi = lambda M phi,
 *     phi^T M phi = I, participation = M phi, effective masses summing to
 *     the mass and inertia, KED rows summing to 1, sign convention,
 *     dominant DOF), with tolerances c n eps sqrt(cond M) as test_modal.c
 *     uses for the LAPACK solve.
 * Then the special cases: a zero change gives the nominal solution,
 * repeated roots (symmetric layouts) take the fallback and give LAPACK's
 * answer bit for bit, nearly repeated roots either fall back or agree on
 * the subspace, every fallback reason is provoked, and the arguments are
 * checked.  Seeds are fixed.
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "isolayout/modal.h"
#include "isolayout/model.h"
#include "modal_update_int.h"
#include "test.h"
#include "layouts.h"

#define N6 6
#define EPS DBL_EPSILON
#define NLAYOUT 200    /* random layouts per case */
#define NSAMPLE 8      /* perturbed samples per layout */
#define FREQ_REL 1e-12 /* frequency agreement with dsyev */
#define SHAPE_REL 1e-10 /* shape agreement with dsyev */
#define GAP_SHAPES 1e-4 /* gap / lambda_max below which modes form a cluster */

/* ======================================================================== */
/* samples                                                                   */
/* ======================================================================== */

/* M and K of a layout as the library assembles them (what a robust
 * evaluation passes). */
static int layout_matrices(const layout *L, double M[6][6], double K[6][6])
{
  iso_model *m = build_model(L);
  if (!m)
    return 0;
  iso_model_mass_matrix(m, M);
  iso_model_stiffness_matrix(m, K);
  iso_model_free(m);
  return 1;
}

/* Every isolator stiffness times 1 + U(-amp, amp), axis by axis. */
static void perturb_stiffness(uint64_t *s, const layout *L, double amp, layout *out)
{
  *out = *L;
  for (int n = 0; n < L->n; n++)
    for (int i = 0; i < 3; i++)
      out->k[n][i] = L->k[n][i] * (1 + test_uniform(s, -amp, amp));
}

/* Mass times 1 + U(-2 %, 2 %), each inertia entry moved by U(-2 %, 2 %)
 * of the smallest principal inertia (a symmetric change of norm below a
 * sixth of it, so J stays positive definite), the CG moved by up to 1 % of
 * the isolator spread. */
static void perturb_mass(uint64_t *s, layout *L)
{
  L->mass *= 1 + test_uniform(s, -0.02, 0.02);
  double jmin = fmin(L->Jeig[0], fmin(L->Jeig[1], L->Jeig[2]));
  for (int i = 0; i < 3; i++)
    for (int j = i; j < 3; j++)
      L->J[i][j] = L->J[j][i] = L->J[i][j] + test_uniform(s, -0.02, 0.02) * jmin;
  double r = L->units == ISO_UNITS_SI ? 0.00317 : 0.1241;
  for (int i = 0; i < 3; i++)
    L->cg[i] += test_uniform(s, -r, r);
}

/* cond(M) estimated as max_k M_kk max_k (M^-1)_kk (within a factor n of
 * the 2-norm condition number). */
static double cond_est(const layout *L)
{
  double M[6][6], Mi[6][6], a = 0, b = 0;
  own_mass(L, M, Mi);
  for (int k = 0; k < 6; k++) {
    a = fmax(a, M[k][k]);
    b = fmax(b, Mi[k][k]);
  }
  return a * b;
}

static double maxabs6(const double A[6][6])
{
  double m = 0;
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++)
      m = fmax(m, fabs(A[i][j]));
  return m;
}

static double maxabsv(const double *v, int n)
{
  double m = 0;
  for (int i = 0; i < n; i++)
    m = fmax(m, fabs(v[i]));
  return m;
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
/* checks                                                                    */
/* ======================================================================== */

/* Counts over a test program's samples, printed by report(). */
typedef struct tally {
  int samples, basis, widened, clusters, sweeps[8];
  int reasons[8];
  double worst_freq, worst_shape; /* largest relative differences seen */
} tally;

static void report(const char *what, const tally *t)
{
  printf("  %s: %d samples, %d on the basis path (sweeps:", what, t->samples, t->basis);
  for (int i = 0; i < 8; i++)
    if (t->sweeps[i])
      printf(" %d x %d", t->sweeps[i], i);
  printf("), fallbacks by reason:");
  for (int i = 1; i < 8; i++)
    if (t->reasons[i])
      printf(" %d x %d", t->reasons[i], i);
  printf("; %d frequency comparisons widened, %d clusters compared as subspaces; "
         "largest differences: frequency %.2g, shape %.2g\n",
         t->widened, t->clusters, t->worst_freq, t->worst_shape);
}

/* The identities of a solution r of (M, K, g), with cond M = cond.  The
 * factors c of c n eps sqrt(cond M) are test_modal.c's for the LAPACK
 * solve. */
static void check_identities(const double M[6][6], const double K[6][6], double g, double cond,
                             const iso_modes *r)
{
  const double n = N6, sc = sqrt(cond);
  ASSERT_EQ_INT(r->n_rigid, 0);
  NEAR(r->gravity, g, 0);
  ASSERT_TRUE(memcmp(r->mass, M, sizeof r->mass) == 0);
  ASSERT_TRUE(memcmp(r->stiffness, K, sizeof r->stiffness) == 0);
  double kmax = maxabs6(K), mmax = maxabs6(M);
  for (int j = 0; j < 6; j++) {
    const double *phi = r->shape[j];
    ASSERT_TRUE(r->lambda[j] > 0);
    if (j)
      ASSERT_TRUE(r->lambda[j] >= r->lambda[j - 1]);
    ASSERT_REL(r->freq_hz[j], sqrt(r->lambda[j]) / (2 * PI), 2 * EPS);
    /* residual, scaled by (|K| + lambda |M|) |phi| */
    double pm = maxabsv(phi, 6), res = 0;
    for (int i = 0; i < 6; i++) {
      double s = 0;
      for (int l = 0; l < 6; l++)
        s += (K[i][l] - r->lambda[j] * M[i][l]) * phi[l];
      res = fmax(res, fabs(s));
    }
    NEAR(res / ((kmax + r->lambda[j] * mmax) * pm), 0, 8 * n * EPS * sc);
    /* sign convention: the largest-magnitude entry (the first of equal
     * ones) is positive */
    int big = 0;
    for (int k = 1; k < 6; k++)
      if (fabs(phi[k]) > fabs(phi[big]))
        big = k;
    ASSERT_TRUE(phi[big] > 0);
    /* phi_i^T M phi_j = delta_ij */
    for (int i = 0; i < 6; i++) {
      double s = 0;
      for (int a = 0; a < 6; a++)
        for (int b = 0; b < 6; b++)
          s += r->shape[i][a] * M[a][b] * phi[b];
      NEAR(s, i == j ? 1.0 : 0.0, 4 * n * EPS * sc);
    }
    /* participation = M phi, effective mass = Gamma^2 g, ked rows */
    double kedsum = 0, kedabs = 0, energy = 0, Mphi[6];
    for (int k = 0; k < 6; k++) {
      Mphi[k] = 0;
      for (int l = 0; l < 6; l++)
        Mphi[k] += M[k][l] * phi[l];
      energy += phi[k] * Mphi[k];
    }
    int dom = 0;
    for (int k = 0; k < 6; k++) {
      double ms = 0;
      for (int l = 0; l < 6; l++)
        ms += fabs(M[k][l] * phi[l]);
      NEAR(r->participation[j][k], Mphi[k], 2 * n * EPS * ms);
      NEAR(r->effective_mass[j][k], Mphi[k] * Mphi[k] * g, 4 * n * EPS * ms * ms * g);
      NEAR(r->ked[j][k], phi[k] * Mphi[k] / energy,
           4 * n * EPS * fabs(phi[k]) * ms / energy);
      kedsum += r->ked[j][k];
      kedabs += fabs(r->ked[j][k]);
      if (r->ked[j][k] > r->ked[j][dom])
        dom = k;
    }
    NEAR(kedsum, 1.0, 4 * n * EPS * kedabs);
    ASSERT_EQ_INT(r->dominant_dof[j], dom);
  }
  /* effective masses sum to M_kk g (the mass, or J_kk, in input units) */
  for (int k = 0; k < 6; k++) {
    double s = 0;
    for (int j = 0; j < 6; j++)
      s += r->effective_mass[j][k];
    NEAR(s, M[k][k] * g, 8 * n * EPS * sc * M[k][k] * g);
    NEAR(r->effective_mass_total[k], M[k][k] * g, 8 * n * EPS * sc * M[k][k] * g);
  }
}

/* The largest entry of the difference of the projectors sum phi phi^T over
 * modes a..b of x and y, relative to the largest entry of y's. */
static double projector_difference(const iso_modes *x, const iso_modes *y, int a, int b)
{
  double px[6][6] = {{0}}, py[6][6] = {{0}}, d = 0;
  for (int j = a; j <= b; j++)
    for (int k = 0; k < 6; k++)
      for (int l = 0; l < 6; l++) {
        px[k][l] += x->shape[j][k] * x->shape[j][l];
        py[k][l] += y->shape[j][k] * y->shape[j][l];
      }
  for (int k = 0; k < 6; k++)
    for (int l = 0; l < 6; l++)
      d = fmax(d, fabs(px[k][l] - py[k][l]));
  return d / maxabs6(py);
}

/* x (the basis path) against the reference y: frequencies, and shapes
 * mode by mode or, inside a cluster of close roots, as a subspace. */
static void compare_to_reference(const iso_modes *x, const iso_modes *y, tally *t)
{
  double lmax = y->lambda[5];
  for (int j = 0; j < 6; j++) {
    double tol = fmax(FREQ_REL, EPS * lmax / y->lambda[j]);
    t->widened += tol > FREQ_REL;
    t->worst_freq = fmax(t->worst_freq, fabs(x->freq_hz[j] - y->freq_hz[j]) / y->freq_hz[j]);
    ASSERT_REL(x->freq_hz[j], y->freq_hz[j], tol);
    ASSERT_REL(x->lambda[j], y->lambda[j], 2 * tol);
  }
  for (int a = 0; a < 6;) {
    int b = a;
    while (b < 5 && y->lambda[b + 1] - y->lambda[b] < GAP_SHAPES * lmax)
      b++;
    if (a == b) {
      double scale = maxabsv(y->shape[a], 6), dp = 0, dm = 0;
      for (int k = 0; k < 6; k++) {
        dp = fmax(dp, fabs(x->shape[a][k] - y->shape[a][k]));
        dm = fmax(dm, fabs(x->shape[a][k] + y->shape[a][k]));
      }
      t->worst_shape = fmax(t->worst_shape, fmin(dp, dm) / scale);
      NEAR(fmin(dp, dm) / scale, 0, SHAPE_REL);
    } else {
      t->clusters++;
      t->worst_shape = fmax(t->worst_shape, projector_difference(x, y, a, b));
      NEAR(projector_difference(x, y, a, b), 0, SHAPE_REL);
    }
    a = b + 1;
  }
}

/* Solves (M, K, g) near basis b and with LAPACK, checks the answer and
 * counts the path in t.  cond is cond M for the identities. */
static void check_sample(iso_modal_work *w, const iso_modal_basis *b, const double M[6][6],
                         const double K[6][6], double g, double cond, tally *t)
{
  iso_modes ref, near;
  iso_modal_near_info info;
  ASSERT_EQ_INT(iso_modal_solve_matrices(w, M, K, g, &ref), ISO_OK);
  ASSERT_EQ_INT(iso_modal_solve_near(w, b, M, K, g, &near, &info), ISO_OK);
  t->samples++;
  if (info.path == ISO_MODAL_PATH_BASIS) {
    ASSERT_EQ_INT(info.reason, ISO_MODAL_FALLBACK_NONE);
    ASSERT_TRUE(info.residual <= b->max_residual);
    ASSERT_TRUE(info.coupling <= b->max_coupling);
    t->basis++;
    t->sweeps[info.sweeps < 8 ? info.sweeps : 7]++;
    compare_to_reference(&near, &ref, t);
  } else {
    ASSERT_TRUE(info.reason != ISO_MODAL_FALLBACK_NONE);
    t->reasons[info.reason & 7]++;
    ASSERT_TRUE(modes_identical(&near, &ref));
  }
  check_identities(M, K, g, cond, &near);
}

/* ======================================================================== */
/* random layouts                                                            */
/* ======================================================================== */

static void random_samples(iso_units u, uint64_t seed, int mass_too, const char *what)
{
  uint64_t s = seed;
  iso_modal_work *w = iso_modal_work_new();
  ASSERT_TRUE(w != NULL);
  tally t;
  memset(&t, 0, sizeof t);
  for (int n = 0; n < NLAYOUT && w; n++) {
    layout L;
    random_layout(&s, u, n % 4 == 0 ? LAYOUT_J_DIAGONAL : LAYOUT_J_ROTATED, &L);
    double M[6][6], K[6][6];
    iso_modes nominal;
    iso_modal_basis b;
    if (!layout_matrices(&L, M, K))
      break;
    ASSERT_EQ_INT(iso_modal_solve_matrices(w, M, K, L.g, &nominal), ISO_OK);
    ASSERT_EQ_INT(iso_modal_basis_set(&b, &nominal), ISO_OK);
    int before = test_failures;
    for (int k = 0; k < NSAMPLE; k++) {
      layout Ls;
      double Ms[6][6], Ks[6][6];
      perturb_stiffness(&s, &L, 0.10, &Ls);
      if (mass_too)
        perturb_mass(&s, &Ls);
      if (!layout_matrices(&Ls, Ms, Ks))
        break;
      check_sample(w, &b, Ms, Ks, Ls.g, cond_est(&Ls), &t);
    }
    if (test_failures != before) {
      fprintf(stderr, "  (layout %d of seed %llx, %d isolators)\n", n,
              (unsigned long long)seed, L.n);
      break;
    }
  }
  report(what, &t);
  /* The basis path must be the common one, or nothing was tested. */
  ASSERT_TRUE(t.basis >= 9 * t.samples / 10);
  iso_modal_work_free(w);
}

static void near_matches_lapack_random_si(void)
{
  random_samples(ISO_UNITS_SI, 0x5eed9001ULL, 0, "SI, stiffness +-10 %");
}

static void near_matches_lapack_random_inlbf(void)
{
  random_samples(ISO_UNITS_IN_LBF, 0x5eed9002ULL, 0, "in-lbf, stiffness +-10 %");
}

static void near_matches_lapack_mass_perturbed(void)
{
  random_samples(ISO_UNITS_SI, 0x5eed9003ULL, 1, "SI, stiffness +-10 %, mass/inertia/CG");
  random_samples(ISO_UNITS_IN_LBF, 0x5eed9004ULL, 1,
                 "in-lbf, stiffness +-10 %, mass/inertia/CG");
}

/* A sample equal to the nominal is solved on the basis path, at once (no
 * sweep: C is diagonal to rounding), and gives the nominal solution. */
static void near_zero_perturbation_gives_nominal(void)
{
  uint64_t s = 0x5eed9005ULL;
  iso_modal_work *w = iso_modal_work_new();
  tally t;
  memset(&t, 0, sizeof t);
  for (int n = 0; n < NLAYOUT && w; n++) {
    layout L;
    random_layout(&s, n & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF, LAYOUT_J_ROTATED, &L);
    double M[6][6], K[6][6];
    iso_modes nominal, near;
    iso_modal_basis b;
    iso_modal_near_info info;
    if (!layout_matrices(&L, M, K))
      break;
    ASSERT_EQ_INT(iso_modal_solve_matrices(w, M, K, L.g, &nominal), ISO_OK);
    ASSERT_EQ_INT(iso_modal_basis_set(&b, &nominal), ISO_OK);
    int before = test_failures;
    ASSERT_EQ_INT(iso_modal_solve_near(w, &b, M, K, L.g, &near, &info), ISO_OK);
    ASSERT_EQ_INT(info.path, ISO_MODAL_PATH_BASIS);
    ASSERT_EQ_INT(info.sweeps, 0);
    t.samples++;
    t.basis += info.path == ISO_MODAL_PATH_BASIS;
    t.sweeps[info.sweeps & 7]++;
    compare_to_reference(&near, &nominal, &t);
    check_identities(M, K, L.g, cond_est(&L), &near);
    if (test_failures != before) {
      fprintf(stderr, "  (layout %d)\n", n);
      break;
    }
  }
  report("zero change", &t);
  iso_modal_work_free(w);
}

/* ======================================================================== */
/* repeated and close roots                                                  */
/* ======================================================================== */

/* Eight equal isolators at the corners (+-a, +-a, +-a) of a cube around
 * the CG and J = j I: two triple roots (translations 8k/m, rotations
 * 16 k a^2 / j), as in test_modal.c's identities_repeated_eigenvalues. */
static void cube_layout(uint64_t *s, iso_units u, layout *L)
{
  random_layout(s, u, LAYOUT_J_DIAGONAL, L);
  int si = u == ISO_UNITS_SI;
  double j = L->Jeig[0], a = si ? test_uniform(s, 0.031, 0.29) : test_uniform(s, 1.3, 11.7);
  double k = L->k[0][0];
  memset(L->J, 0, sizeof L->J);
  memset(L->cg, 0, sizeof L->cg);
  for (int i = 0; i < 3; i++)
    L->J[i][i] = L->Jeig[i] = j;
  L->n = 8;
  for (int n = 0; n < 8; n++)
    for (int i = 0; i < 3; i++) {
      L->pos[n][i] = (n >> i) & 1 ? a : -a;
      L->k[n][i] = k;
      L->rot[n][i] = 0;
    }
}

/* Four equal isolators at (+-a, +-a, -h) under the CG, kx = ky and
 * Jx = Jy: the x-ry and y-rx pairs are equal, so two double roots. */
static void square_layout(uint64_t *s, iso_units u, layout *L)
{
  random_layout(s, u, LAYOUT_J_DIAGONAL, L);
  int si = u == ISO_UNITS_SI;
  double a = si ? test_uniform(s, 0.031, 0.29) : test_uniform(s, 1.3, 11.7);
  double h = si ? test_uniform(s, 0.01, 0.1) : test_uniform(s, 0.4, 4);
  double kxy = L->k[0][0], kz = L->k[0][2];
  memset(L->J, 0, sizeof L->J);
  memset(L->cg, 0, sizeof L->cg);
  L->J[0][0] = L->J[1][1] = L->Jeig[0] = L->Jeig[1] = L->Jeig[0];
  L->J[2][2] = L->Jeig[2];
  L->n = 4;
  for (int n = 0; n < 4; n++) {
    L->pos[n][0] = n & 1 ? a : -a;
    L->pos[n][1] = n & 2 ? a : -a;
    L->pos[n][2] = -h;
    L->k[n][0] = L->k[n][1] = kxy;
    L->k[n][2] = kz;
    for (int i = 0; i < 3; i++)
      L->rot[n][i] = 0;
  }
}

/* Layouts with exactly repeated roots: every solve near them (changed or
 * not) takes the fallback, for the basis' reason, and gives LAPACK's
 * answer bit for bit. */
static void near_repeated_roots_take_fallback(void)
{
  uint64_t s = 0x5eed9006ULL;
  iso_modal_work *w = iso_modal_work_new(), *w2 = iso_modal_work_new();
  int repeated = 0;
  for (int n = 0; n < 100 && w && w2; n++) {
    layout L;
    iso_units u = n & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF;
    if (n & 2)
      cube_layout(&s, u, &L);
    else
      square_layout(&s, u, &L);
    double M[6][6], K[6][6];
    iso_modes nominal, near, ref;
    iso_modal_basis b;
    iso_modal_near_info info;
    if (!layout_matrices(&L, M, K))
      break;
    ASSERT_EQ_INT(iso_modal_solve_matrices(w, M, K, L.g, &nominal), ISO_OK);
    ASSERT_EQ_INT(iso_modal_basis_set(&b, &nominal), ISO_OK);
    /* the layout does have a repeated root, to rounding */
    double gap = INFINITY;
    for (int j = 1; j < 6; j++)
      gap = fmin(gap, (nominal.lambda[j] - nominal.lambda[j - 1]) / nominal.lambda[j]);
    ASSERT_TRUE(gap <= b.min_gap);
    repeated += gap <= b.min_gap;
    int before = test_failures;
    for (int k = 0; k < 4; k++) {
      layout Ls;
      double Ms[6][6], Ks[6][6];
      perturb_stiffness(&s, &L, k == 0 ? 0.0 : 0.10, &Ls);
      if (!layout_matrices(&Ls, Ms, Ks))
        break;
      ASSERT_EQ_INT(iso_modal_solve_near(w, &b, Ms, Ks, Ls.g, &near, &info), ISO_OK);
      ASSERT_EQ_INT(info.path, ISO_MODAL_PATH_LAPACK);
      ASSERT_EQ_INT(info.reason, ISO_MODAL_FALLBACK_BASIS);
      ASSERT_EQ_INT(iso_modal_solve_matrices(w2, Ms, Ks, Ls.g, &ref), ISO_OK);
      ASSERT_TRUE(modes_identical(&near, &ref));
    }
    if (test_failures != before) {
      fprintf(stderr, "  (layout %d, gap %.3g)\n", n, gap);
      break;
    }
  }
  printf("  %d layouts with repeated roots\n", repeated);
  iso_modal_work_free(w);
  iso_modal_work_free(w2);
}

/* Nearly repeated roots: the cube with its stiffnesses split by a relative
 * delta per axis (so roots delta apart), changed by amp.  Each sample
 * either falls back (LAPACK's answer) or agrees with LAPACK, clusters as
 * subspaces. */
static void near_close_roots_fall_back_or_agree(void)
{
  uint64_t s = 0x5eed9007ULL;
  iso_modal_work *w = iso_modal_work_new();
  const double deltas[] = {1e-7, 1e-5, 1e-3, 1e-2};
  const double amps[] = {1e-9, 1e-6, 1e-3, 0.1};
  tally t;
  memset(&t, 0, sizeof t);
  for (int n = 0; n < 64 && w; n++) {
    layout L;
    cube_layout(&s, n & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF, &L);
    double delta = deltas[(n / 2) % 4], amp = amps[(n / 8) % 4];
    for (int m = 0; m < L.n; m++)
      for (int i = 0; i < 3; i++)
        L.k[m][i] *= 1 + i * delta;
    L.J[1][1] *= 1 + 0.5 * delta;
    L.J[2][2] *= 1 + 1.5 * delta;
    double M[6][6], K[6][6];
    iso_modes nominal;
    iso_modal_basis b;
    if (!layout_matrices(&L, M, K))
      break;
    ASSERT_EQ_INT(iso_modal_solve_matrices(w, M, K, L.g, &nominal), ISO_OK);
    ASSERT_EQ_INT(iso_modal_basis_set(&b, &nominal), ISO_OK);
    int before = test_failures;
    for (int k = 0; k < 8; k++) {
      layout Ls;
      double Ms[6][6], Ks[6][6];
      perturb_stiffness(&s, &L, amp, &Ls);
      if (!layout_matrices(&Ls, Ms, Ks))
        break;
      check_sample(w, &b, Ms, Ks, Ls.g, cond_est(&Ls), &t);
    }
    if (test_failures != before) {
      fprintf(stderr, "  (layout %d, delta %g, amp %g)\n", n, delta, amp);
      break;
    }
  }
  report("close roots", &t);
  /* both outcomes occur */
  ASSERT_TRUE(t.basis > 0 && t.basis < t.samples);
  iso_modal_work_free(w);
}

/* ======================================================================== */
/* fallbacks and errors                                                      */
/* ======================================================================== */

/* A fixed layout (in SI) and its nominal solution and basis. */
static void fixed_layout(layout *L, double M[6][6], double K[6][6], iso_modes *nominal,
                         iso_modal_basis *b, iso_modal_work *w)
{
  uint64_t s = 0x5eed9008ULL;
  random_layout(&s, ISO_UNITS_SI, LAYOUT_J_ROTATED, L);
  ASSERT_TRUE(layout_matrices(L, M, K));
  ASSERT_EQ_INT(iso_modal_solve_matrices(w, M, K, L->g, nominal), ISO_OK);
  ASSERT_EQ_INT(iso_modal_basis_set(b, nominal), ISO_OK);
}

/* Solves near b, expects the fallback for reason with status st, and the
 * answer of a fresh LAPACK solve bit for bit (when st is ISO_OK). */
static void expect_fallback(iso_modal_work *w, const iso_modal_basis *b, const double M[6][6],
                            const double K[6][6], iso_modal_fallback reason, iso_status st)
{
  iso_modes near, ref;
  iso_modal_near_info info;
  iso_modal_work *w2 = iso_modal_work_new();
  ASSERT_EQ_INT(iso_modal_solve_near(w, b, M, K, 1.0, &near, &info), st);
  ASSERT_EQ_INT(info.path, ISO_MODAL_PATH_LAPACK);
  ASSERT_EQ_INT(info.reason, reason);
  ASSERT_EQ_INT(iso_modal_solve_matrices(w2, M, K, 1.0, &ref), st);
  if (st == ISO_OK)
    ASSERT_TRUE(modes_identical(&near, &ref));
  iso_modal_work_free(w2);
}

/* Each fallback reason, provoked. */
static void near_fallback_reasons(void)
{
  iso_modal_work *w = iso_modal_work_new();
  layout L, Ls;
  double M[6][6], K[6][6], Ms[6][6], Ks[6][6];
  iso_modes nominal;
  iso_modal_basis b, t;
  fixed_layout(&L, M, K, &nominal, &b, w);
  uint64_t s = 0x5eed9009ULL;
  perturb_stiffness(&s, &L, 0.10, &Ls);
  ASSERT_TRUE(layout_matrices(&Ls, Ms, Ks));
  /* the unchanged limits take the basis path */
  iso_modes near;
  iso_modal_near_info info;
  ASSERT_EQ_INT(iso_modal_solve_near(w, &b, Ms, Ks, 1.0, &near, &info), ISO_OK);
  ASSERT_EQ_INT(info.path, ISO_MODAL_PATH_BASIS);
  ASSERT_TRUE(info.sweeps >= 1 && info.coupling > 0 && info.residual >= 0);
  /* the coupling above the limit */
  t = b;
  t.max_coupling = 0.5 * info.coupling;
  expect_fallback(w, &t, Ms, Ks, ISO_MODAL_FALLBACK_COUPLING, ISO_OK);
  /* too many sweeps */
  t = b;
  t.max_sweeps = info.sweeps - 1;
  expect_fallback(w, &t, Ms, Ks, ISO_MODAL_FALLBACK_SWEEPS, ISO_OK);
  /* the residual above the limit */
  t = b;
  t.max_residual = 0.5 * info.residual;
  expect_fallback(w, &t, Ms, Ks, ISO_MODAL_FALLBACK_RESIDUAL, ISO_OK);
  /* roots counted as repeated */
  t = b;
  t.min_gap = 1;
  expect_fallback(w, &t, Ms, Ks, ISO_MODAL_FALLBACK_BASIS, ISO_OK);
  /* a nominal with a rigid-body mode: one isolator */
  {
    layout R = L;
    double Mr[6][6], Kr[6][6];
    iso_modes nr;
    iso_modal_basis br;
    R.n = 1;
    ASSERT_TRUE(layout_matrices(&R, Mr, Kr));
    ASSERT_EQ_INT(iso_modal_solve_matrices(w, Mr, Kr, 1.0, &nr), ISO_OK);
    ASSERT_TRUE(nr.n_rigid > 0);
    ASSERT_EQ_INT(iso_modal_basis_set(&br, &nr), ISO_OK);
    ASSERT_EQ_INT(br.n_rigid, nr.n_rigid);
    expect_fallback(w, &br, Mr, Kr, ISO_MODAL_FALLBACK_BASIS, ISO_OK);
  }
  /* a sample with no stiffness: every root rigid, for LAPACK to call */
  {
    double Z[6][6] = {{0}};
    expect_fallback(w, &b, M, Z, ISO_MODAL_FALLBACK_RIGID, ISO_OK);
    iso_modes r;
    ASSERT_EQ_INT(iso_modal_solve_near(w, &b, M, Z, 1.0, &r, NULL), ISO_OK);
    ASSERT_EQ_INT(r.n_rigid, 6);
  }
  /* a mass matrix that is not positive definite */
  {
    double Mn[6][6];
    memcpy(Mn, M, sizeof Mn);
    Mn[4][4] = -Mn[4][4];
    expect_fallback(w, &b, Mn, Ks, ISO_MODAL_FALLBACK_MASS, ISO_EMASS);
  }
  iso_modal_work_free(w);
}

/* Arguments: NULLs, non-finite numbers, a nominal out of order; *info is
 * filled on every return; info may be NULL. */
static void near_arguments_checked(void)
{
  iso_modal_work *w = iso_modal_work_new();
  layout L;
  double M[6][6], K[6][6];
  iso_modes nominal, r;
  iso_modal_basis b;
  iso_modal_near_info info;
  fixed_layout(&L, M, K, &nominal, &b, w);
  ASSERT_EQ_INT(iso_modal_basis_set(NULL, &nominal), ISO_EINVAL);
  ASSERT_EQ_INT(iso_modal_basis_set(&b, NULL), ISO_EINVAL);
  {
    iso_modes bad = nominal;
    bad.lambda[2] = bad.lambda[4];
    ASSERT_EQ_INT(iso_modal_basis_set(&b, &bad), ISO_EINVAL);
    bad = nominal;
    bad.shape[3][1] = NAN;
    ASSERT_EQ_INT(iso_modal_basis_set(&b, &bad), ISO_ENONFINITE);
    bad = nominal;
    bad.mass[0][0] = INFINITY;
    ASSERT_EQ_INT(iso_modal_basis_set(&b, &bad), ISO_ENONFINITE);
  }
  ASSERT_EQ_INT(iso_modal_basis_set(&b, &nominal), ISO_OK);
  /* the documented defaults */
  ASSERT_TRUE(b.min_gap == sqrt(EPS));
  ASSERT_TRUE(b.max_coupling == 1.0);
  ASSERT_EQ_INT(b.max_sweeps, 6);
  ASSERT_TRUE(b.max_residual > 64 * N6 * EPS * 0.999 && b.max_residual < 1e-8);
  ASSERT_TRUE(memcmp(b.shape, nominal.shape, sizeof b.shape) == 0);
  ASSERT_TRUE(memcmp(b.mass, nominal.mass, sizeof b.mass) == 0);

  iso_status st[5];
  iso_modal_near_info inf[5];
  st[0] = iso_modal_solve_near(NULL, &b, M, K, 1.0, &r, &inf[0]);
  st[1] = iso_modal_solve_near(w, NULL, M, K, 1.0, &r, &inf[1]);
  st[2] = iso_modal_solve_near(w, &b, NULL, K, 1.0, &r, &inf[2]);
  st[3] = iso_modal_solve_near(w, &b, M, NULL, 1.0, &r, &inf[3]);
  st[4] = iso_modal_solve_near(w, &b, M, K, 1.0, NULL, &inf[4]);
  for (int i = 0; i < 5; i++) {
    ASSERT_EQ_INT(st[i], ISO_EINVAL);
    ASSERT_EQ_INT(inf[i].path, ISO_MODAL_PATH_LAPACK);
    ASSERT_EQ_INT(inf[i].reason, ISO_MODAL_FALLBACK_INPUT);
  }
  double Kn[6][6], Mn[6][6];
  memcpy(Kn, K, sizeof Kn);
  memcpy(Mn, M, sizeof Mn);
  Kn[2][5] = NAN;
  Mn[1][1] = INFINITY;
  ASSERT_EQ_INT(iso_modal_solve_near(w, &b, M, Kn, 1.0, &r, &info), ISO_ENONFINITE);
  ASSERT_EQ_INT(info.reason, ISO_MODAL_FALLBACK_INPUT);
  ASSERT_EQ_INT(iso_modal_solve_near(w, &b, Mn, K, 1.0, &r, &info), ISO_ENONFINITE);
  ASSERT_EQ_INT(info.reason, ISO_MODAL_FALLBACK_INPUT);
  /* info may be NULL */
  ASSERT_EQ_INT(iso_modal_solve_near(w, &b, M, K, 1.0, &r, NULL), ISO_OK);
  iso_modal_work_free(w);
}

/* The same call twice gives the same bits, the basis is not changed, and
 * a result's own matrices may be passed back in as M and K. */
static void near_repeatable_and_aliasing(void)
{
  iso_modal_work *w = iso_modal_work_new();
  layout L, Ls;
  double M[6][6], K[6][6], Ms[6][6], Ks[6][6];
  iso_modes nominal, r1, r2, r3;
  iso_modal_basis b, copy;
  iso_modal_near_info info;
  fixed_layout(&L, M, K, &nominal, &b, w);
  uint64_t s = 0x5eed900aULL;
  for (int k = 0; k < 16; k++) {
    perturb_stiffness(&s, &L, 0.10, &Ls);
    if (k & 1)
      perturb_mass(&s, &Ls);
    ASSERT_TRUE(layout_matrices(&Ls, Ms, Ks));
    copy = b;
    ASSERT_EQ_INT(iso_modal_solve_near(w, &b, Ms, Ks, 1.0, &r1, &info), ISO_OK);
    ASSERT_EQ_INT(info.path, ISO_MODAL_PATH_BASIS);
    ASSERT_EQ_INT(iso_modal_solve_near(w, &b, Ms, Ks, 1.0, &r2, NULL), ISO_OK);
    ASSERT_TRUE(modes_identical(&r1, &r2));
    ASSERT_TRUE(memcmp(&copy, &b, sizeof b) == 0);
    r3 = r1;
    ASSERT_EQ_INT(iso_modal_solve_near(w, &b, r3.mass, r3.stiffness, 1.0, &r3, NULL), ISO_OK);
    ASSERT_TRUE(modes_identical(&r1, &r3));
  }
  iso_modal_work_free(w);
}

/* Stiffness scaled by powers far from 1 (lambda with it): the basis path
 * scales C by a power of 2 before the sweeps, so the answers still agree
 * with LAPACK's, scaled. */
static void near_scaled_stiffness(void)
{
  uint64_t s = 0x5eed900bULL;
  iso_modal_work *w = iso_modal_work_new();
  const double scales[] = {1e-250, 1e-120, 1e-30, 1e30, 1e120, 1e250};
  tally t;
  memset(&t, 0, sizeof t);
  for (int n = 0; n < 24 && w; n++) {
    layout L, Ls;
    random_layout(&s, ISO_UNITS_SI, LAYOUT_J_ROTATED, &L);
    double M[6][6], K[6][6], Ms[6][6], Ks[6][6], f = scales[n % 6];
    iso_modes nominal;
    iso_modal_basis b;
    if (!layout_matrices(&L, M, K))
      break;
    for (int i = 0; i < 6; i++)
      for (int j = 0; j < 6; j++)
        K[i][j] *= f;
    ASSERT_EQ_INT(iso_modal_solve_matrices(w, M, K, 1.0, &nominal), ISO_OK);
    ASSERT_EQ_INT(iso_modal_basis_set(&b, &nominal), ISO_OK);
    int before = test_failures;
    for (int k = 0; k < 4; k++) {
      perturb_stiffness(&s, &L, 0.10, &Ls);
      if (!layout_matrices(&Ls, Ms, Ks))
        break;
      for (int i = 0; i < 6; i++)
        for (int j = 0; j < 6; j++)
          Ks[i][j] *= f;
      check_sample(w, &b, Ms, Ks, 1.0, cond_est(&Ls), &t);
    }
    if (test_failures != before) {
      fprintf(stderr, "  (layout %d, scale %g)\n", n, f);
      break;
    }
  }
  report("scaled stiffness", &t);
  ASSERT_TRUE(t.basis >= 9 * t.samples / 10);
  iso_modal_work_free(w);
}

/* ======================================================================== */
/* the two builds of the solve                                               */
/* ======================================================================== */

/* The baseline and the AVX2 builds of the solve give the same bits (the
 * same C, the same operations in the same order), and the public solve
 * gives them too: on random layouts (SI and in-lbf, stiffness +-10 % and
 * +-30 %, with and without mass, inertia and CG changes) and on close
 * roots, so that basis solves with zero to several sweeps and fallbacks
 * are all compared. */
static int infos_identical(const iso_modal_near_info *a, const iso_modal_near_info *b)
{
  return a->path == b->path && a->reason == b->reason && a->sweeps == b->sweeps &&
         memcmp(&a->coupling, &b->coupling, sizeof a->coupling) == 0 &&
         memcmp(&a->residual, &b->residual, sizeof a->residual) == 0;
}

static void near_dispatch_bit_identical(void)
{
  int avx2 = iso__modal_near_avx2_available();
  if (!avx2)
    printf("no AVX2 build on this machine: the public solve is the baseline one\n");
  uint64_t s = 0x5eed900cULL;
  iso_modal_work *w = iso_modal_work_new();
  ASSERT_TRUE(w != NULL);
  int solved = 0, basis = 0, fallback = 0, sweeps[8] = {0};
  for (int n = 0; n < 400 && w; n++) {
    layout L;
    if (n % 8 == 7) {
      cube_layout(&s, ISO_UNITS_SI, &L); /* close roots: some fall back */
      for (int m = 0; m < L.n; m++)
        for (int i = 0; i < 3; i++)
          L.k[m][i] *= 1 + i * 1e-5;
    } else {
      random_layout(&s, n & 1 ? ISO_UNITS_IN_LBF : ISO_UNITS_SI,
                    n % 4 == 0 ? LAYOUT_J_DIAGONAL : LAYOUT_J_ROTATED, &L);
    }
    double M[6][6], K[6][6];
    iso_modes nominal;
    iso_modal_basis b;
    ASSERT_TRUE(layout_matrices(&L, M, K));
    ASSERT_EQ_INT(iso_modal_solve_matrices(w, M, K, L.g, &nominal), ISO_OK);
    ASSERT_EQ_INT(iso_modal_basis_set(&b, &nominal), ISO_OK);
    for (int k = 0; k < 8; k++) {
      layout Ls;
      double Ms[6][6], Ks[6][6];
      perturb_stiffness(&s, &L, k & 1 ? 0.30 : 0.10, &Ls);
      if (k & 2)
        perturb_mass(&s, &Ls);
      ASSERT_TRUE(layout_matrices(&Ls, Ms, Ks));
      iso_modes r0, r1, r2;
      iso_modal_near_info i0, i1, i2;
      iso_status s0 = iso__modal_solve_near_generic(w, &b, Ms, Ks, Ls.g, &r0, &i0);
      iso_status s2 = iso_modal_solve_near(w, &b, Ms, Ks, Ls.g, &r2, &i2);
      ASSERT_EQ_INT(s0, ISO_OK);
      ASSERT_EQ_INT(s2, ISO_OK);
      ASSERT_TRUE(modes_identical(&r0, &r2) && infos_identical(&i0, &i2));
      if (avx2) {
        iso_status s1 = iso__modal_solve_near_avx2(w, &b, Ms, Ks, Ls.g, &r1, &i1);
        ASSERT_EQ_INT(s1, ISO_OK);
        ASSERT_TRUE(modes_identical(&r0, &r1) && infos_identical(&i0, &i1));
      }
      solved++;
      basis += i0.path == ISO_MODAL_PATH_BASIS;
      fallback += i0.path == ISO_MODAL_PATH_LAPACK;
      sweeps[i0.sweeps < 8 ? i0.sweeps : 7]++;
    }
  }
  printf("%d samples compared (%s): %d basis, %d fallback; sweeps 0-7+:", solved,
         avx2 ? "baseline, AVX2, public" : "baseline, public", basis, fallback);
  for (int i = 0; i < 8; i++)
    printf(" %d", sweeps[i]);
  printf("\n");
  /* both paths and more than one sweep count were compared */
  ASSERT_TRUE(basis > solved / 2 && fallback > 0);
  ASSERT_TRUE(sweeps[2] > 0 && sweeps[3] + sweeps[4] + sweeps[5] > 0);
  iso_modal_work_free(w);
}

static const test_case cases[] = {
    {"near_matches_lapack_random_si", near_matches_lapack_random_si},
    {"near_matches_lapack_random_inlbf", near_matches_lapack_random_inlbf},
    {"near_matches_lapack_mass_perturbed", near_matches_lapack_mass_perturbed},
    {"near_zero_perturbation_gives_nominal", near_zero_perturbation_gives_nominal},
    {"near_repeated_roots_take_fallback", near_repeated_roots_take_fallback},
    {"near_close_roots_fall_back_or_agree", near_close_roots_fall_back_or_agree},
    {"near_fallback_reasons", near_fallback_reasons},
    {"near_arguments_checked", near_arguments_checked},
    {"near_repeatable_and_aliasing", near_repeatable_and_aliasing},
    {"near_scaled_stiffness", near_scaled_stiffness},
    {"near_dispatch_bit_identical", near_dispatch_bit_identical},
};

TEST_MAIN(cases)
