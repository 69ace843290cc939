/*
 * test_mount.c - mount models and units (issue 10, items 3, 5, 6): known
 * answers and identities.
 *   - hysteretic SDOF: peak |T| = sqrt(1 + eta^2) / eta at f_n, from the
 *     library's complex solve and from a sine sweep;
 *   - the complex modal solve against a direct physical complex solve
 *     (K (1 + i eta) + i w C - w^2 M) X = -M e_d on seeded random layouts,
 *     C = M Phi diag(2 zeta w) Phi^T M, by Gaussian elimination here;
 *   - no loss factor: the modal path bit for bit;
 *   - static sag m g / k_static while the modes use k;
 *   - mm-N-kg against SI on seeded random layouts (same frequencies,
 *     deflections 1000 times larger);
 *   - axes given as the direction cosines of a rotation: the same K;
 *     rotation orders against hand-built products; orthonormalization;
 *   - best.yaml round trip of every new key.
 */
#include <complex.h>

#include "isolayout.h"
#include "layouts.h"

/* Eight isolators at the corners of a box, the CG at its centre, equal
 * stiffness k along every axis: the translations are decoupled SDOFs. */
static iso_model *box_model(iso_units u, double mass, double k, double eta)
{
  iso_model *m = iso_model_new(u);
  double J[3][3] = {{2.385, 0, 0}, {0, 3.17, 0}, {0, 0, 4.41}};
  iso_model_set_mass(m, mass);
  iso_model_set_inertia(m, J);
  for (int c = 0; c < 8; c++) {
    iso_isolator iso = {NULL, {c & 1 ? 0.21 : -0.21, c & 2 ? 0.17 : -0.17, c & 4 ? 0.13 : -0.13},
                        {k, k, k}, {0, 0, 0}};
    ASSERT_EQ_INT(iso_model_add_isolator(m, &iso), ISO_OK);
    ASSERT_EQ_INT(iso_model_set_isolator_loss_factor(m, (size_t)c, eta), ISO_OK);
  }
  return m;
}

/* The mode with the largest participation along d. */
static int mode_along(const iso_modes *md, int d)
{
  int best = 0;
  for (int j = 1; j < 6; j++)
    if (fabs(md->participation[j][d]) > fabs(md->participation[best][d]))
      best = j;
  return best;
}

static void mount_sdof_loss_peak(void)
{
  const double eta = 0.137, zeta[6] = {0, 0, 0, 0, 0, 0};
  iso_model *m = box_model(ISO_UNITS_SI, 12.7, 3.83e4, eta);
  iso_modal_work *w = iso_modal_work_new();
  iso_modes md;
  double H[6][6], re[6], im[6];
  ASSERT_EQ_INT(iso_modal_solve(w, m, &md), ISO_OK);
  ASSERT_EQ_INT(iso_modes_loss_matrix(m, &md, H), 1);
  int j = mode_along(&md, 0);
  double fn = md.freq_hz[j], peak = sqrt(1 + eta * eta) / eta;
  ASSERT_EQ_INT(iso_transmissibility_loss(&md, zeta, (const double(*)[6])H, 0, fn, re, im),
                ISO_OK);
  ASSERT_REL(hypot(re[0], im[0]), peak, 1e-12);
  for (int s = -1; s <= 1; s += 2) {
    iso_transmissibility_loss(&md, zeta, (const double(*)[6])H, 0, fn * (1 + s * 1e-3), re, im);
    ASSERT_TRUE(hypot(re[0], im[0]) < peak);
  }
  /* A sine sweep finds the same peak by its golden-section search. */
  double f[2] = {1, 1000};
  iso_environment env;
  memset(&env, 0, sizeof env);
  env.name = "sweep";
  env.kind = ISO_ENV_SINE;
  env.axis = 0;
  env.n = 2;
  env.f_hz = f;
  env.amplitude_g = 1;
  env.sweep = 1;
  iso_env_result res;
  ASSERT_EQ_INT(iso_env_analyze(m, &md, zeta, &env, NULL, 0, &res), ISO_OK);
  ASSERT_REL(res.cg[0], peak, 1e-9);
  iso_env_result_free(&res);
  iso_modal_work_free(w);
  iso_model_free(m);
}

/* A flat PSD on the hysteretic box: the CG's mean square along x against
 * the SDOF integral of |T|^2 = (1 + eta^2) / ((1 - r^2)^2 + eta^2) S by
 * Simpson's rule on a fine log grid (a reference independent of the
 * library's quadrature and of its complex solve). */
static void mount_psd_loss_sdof_integral(void)
{
  const double eta = 0.21, S = 0.013, fa = 3.7, fb = 730, zeta[6] = {0, 0, 0, 0, 0, 0};
  iso_model *m = box_model(ISO_UNITS_IN_LBF, 23.9, 730, eta);
  iso_modal_work *w = iso_modal_work_new();
  iso_modes md;
  ASSERT_EQ_INT(iso_modal_solve(w, m, &md), ISO_OK);
  double fn = md.freq_hz[mode_along(&md, 0)];
  const int n = 400000; /* even */
  double la = log(fa), lb = log(fb), h = (lb - la) / n, sum = 0;
  for (int i = 0; i <= n; i++) {
    double f = exp(la + h * i), r = f / fn;
    double t2 = (1 + eta * eta) / ((1 - r * r) * (1 - r * r) + eta * eta);
    sum += (i == 0 || i == n ? 1 : i % 2 ? 4 : 2) * t2 * S * f; /* df = f du */
  }
  double ref = sqrt(sum * h / 3);
  double f_hz[2] = {fa, fb}, val[2] = {S, S};
  iso_environment env;
  memset(&env, 0, sizeof env);
  env.name = "random";
  env.kind = ISO_ENV_PSD;
  env.axis = 0;
  env.n = 2;
  env.f_hz = f_hz;
  env.value = val;
  iso_env_result res;
  ASSERT_EQ_INT(iso_env_analyze(m, &md, zeta, &env, NULL, 0, &res), ISO_OK);
  ASSERT_REL(res.cg[0], ref, 1e-8);
  iso_env_result_free(&res);
  iso_modal_work_free(w);
  iso_model_free(m);
}

/* x = A^-1 b for a complex n x n A (row-major), partial pivoting. */
static void csolve(int n, double complex *A, double complex *b)
{
  for (int c = 0; c < n; c++) {
    int p = c;
    for (int r = c + 1; r < n; r++)
      if (cabs(A[r * n + c]) > cabs(A[p * n + c]))
        p = r;
    for (int k = 0; k < n; k++) {
      double complex t = A[c * n + k];
      A[c * n + k] = A[p * n + k];
      A[p * n + k] = t;
    }
    double complex t = b[c];
    b[c] = b[p];
    b[p] = t;
    for (int r = c + 1; r < n; r++) {
      double complex f = A[r * n + c] / A[c * n + c];
      for (int k = c; k < n; k++)
        A[r * n + k] -= f * A[c * n + k];
      b[r] -= f * b[c];
    }
  }
  for (int r = n - 1; r >= 0; r--) {
    for (int k = r + 1; k < n; k++)
      b[r] -= A[r * n + k] * b[k];
    b[r] /= A[r * n + r];
  }
}

static void mount_loss_matches_direct_solve(void)
{
  uint64_t s = 20261217;
  iso_modal_work *w = iso_modal_work_new();
  for (int trial = 0; trial < 40; trial++) {
    layout L, LE;
    random_layout(&s, trial & 1 ? ISO_UNITS_SI : ISO_UNITS_IN_LBF, LAYOUT_J_ROTATED, &L);
    iso_model *m = build_model(&L);
    LE = L;
    for (int n = 0; n < L.n; n++) {
      double eta = test_uniform(&s, 0, 0.31);
      iso_model_set_isolator_loss_factor(m, (size_t)n, eta);
      for (int l = 0; l < 3; l++)
        LE.k[n][l] = eta * L.k[n][l];
    }
    double zeta[6], M[6][6], K[6][6], KE[6][6], H[6][6];
    for (int j = 0; j < 6; j++)
      zeta[j] = test_uniform(&s, 0, 0.083);
    iso_modes md;
    ASSERT_EQ_INT(iso_modal_solve(w, m, &md), ISO_OK);
    iso_modes_loss_matrix(m, &md, H);
    own_mass(&L, M, NULL);
    own_stiffness(&L, K);
    own_stiffness(&LE, KE);
    for (int t = 0; t < 5; t++) {
      double f = md.freq_hz[0] * exp(test_uniform(&s, -1.2, 2.1));
      double wr = 2 * PI * f;
      int d = (int)(test_rng_next(&s) % 3);
      double complex A[36], b[6];
      for (int p = 0; p < 6; p++) {
        for (int q = 0; q < 6; q++) {
          /* C = M (sum_j 2 zeta_j w_j phi_j phi_j^T) M */
          double c = 0;
          for (int j = 0; j < 6; j++) {
            double mp = 0, mq = 0;
            for (int r = 0; r < 6; r++) {
              mp += M[p][r] * md.shape[j][r];
              mq += M[q][r] * md.shape[j][r];
            }
            c += 2 * zeta[j] * sqrt(md.lambda[j]) * mp * mq;
          }
          A[6 * p + q] = K[p][q] - wr * wr * M[p][q] + I * (KE[p][q] + wr * c);
        }
        b[p] = -M[p][d];
      }
      csolve(6, A, b);
      double re[6], im[6];
      ASSERT_EQ_INT(iso_transmissibility_loss(&md, zeta, (const double(*)[6])H, d, f, re, im),
                    ISO_OK);
      double scale = 0;
      for (int k = 0; k < 6; k++) {
        double complex T = (k == d) - wr * wr * b[k];
        scale = fmax(scale, cabs(T));
      }
      for (int k = 0; k < 6; k++) {
        double complex T = (k == d) - wr * wr * b[k];
        ASSERT_NEAR(re[k], creal(T), 1e-9 * (scale + 1));
        ASSERT_NEAR(im[k], cimag(T), 1e-9 * (scale + 1));
      }
    }
    iso_model_free(m);
  }
  iso_modal_work_free(w);
}

static void mount_no_loss_is_modal_path(void)
{
  uint64_t s = 77;
  layout L;
  random_layout(&s, ISO_UNITS_IN_LBF, LAYOUT_J_EULER, &L);
  iso_model *m = build_model(&L);
  iso_modal_work *w = iso_modal_work_new();
  iso_modes md;
  double H[6][6], zeta[6] = {0.05, 0.05, 0.06, 0.07, 0.08, 0.09};
  ASSERT_EQ_INT(iso_modal_solve(w, m, &md), ISO_OK);
  ASSERT_EQ_INT(iso_modes_loss_matrix(m, &md, H), 0);
  ASSERT_EQ_INT(iso_model_has_loss(m), 0);
  for (double f = 3.7; f < 900; f *= 1.37) {
    double a[6], b[6], c[6], e[6];
    iso_transmissibility(&md, zeta, 1, f, a, b);
    iso_transmissibility_loss(&md, zeta, NULL, 1, f, c, e);
    ASSERT_TRUE(memcmp(a, c, sizeof a) == 0 && memcmp(b, e, sizeof b) == 0);
  }
  iso_modal_work_free(w);
  iso_model_free(m);
}

#define SAG_HEAD                                                               \
  "units: SI\n"                                                                 \
  "body: {mass: 23.9, inertia: [0.71, 0.93, 1.22]}\n"                          \
  "defaults: {stiffness: [4.1e4, 4.1e4, 6.3e4], "
static const char *sag_tail =
    "}\n"
    "isolators:\n"
    "  - {position: [0.2, 0.15, -0.1]}\n"
    "  - {position: [-0.2, 0.15, -0.1]}\n"
    "  - {position: [0.2, -0.15, -0.1]}\n"
    "  - {position: [-0.2, -0.15, -0.1]}\n"
    "damping: {ratio: 0.05}\n"
    "environments:\n"
    "  - {name: gravity, kind: static, g: [0, 0, -1]}\n";

static void sag_case(const char *keys, double kz_static)
{
  char text[1024];
  snprintf(text, sizeof text, SAG_HEAD "%s%s", keys, sag_tail);
  iso_problem *p = load_text(text);
  if (!p)
    return;
  const iso_model *m = iso_problem_model(p);
  iso_modal_work *w = iso_modal_work_new();
  iso_modes md;
  ASSERT_EQ_INT(iso_modal_solve(w, m, &md), ISO_OK);
  /* The modes use k: the bounce mode is sqrt(4 kz / m). */
  int j = mode_along(&md, 2);
  ASSERT_REL(md.freq_hz[j], sqrt(4 * 6.3e4 / 23.9) / (2 * PI), 1e-12);
  iso_env_result res;
  ASSERT_EQ_INT(iso_env_analyze(m, &md, NULL, iso_problem_environment(p, 0), NULL, 0, &res),
                ISO_OK);
  /* The sag uses k_static: m g / (4 kz_static); each isolator carries m g / 4. */
  ASSERT_REL(res.cg[2], -23.9 * ISO_GRAVITY_SI / (4 * kz_static), 1e-12);
  for (size_t i = 0; i < 4; i++)
    ASSERT_REL(res.iso[i].force[2], -23.9 * ISO_GRAVITY_SI / 4, 1e-12);
  iso_env_result_free(&res);
  iso_modal_work_free(w);
  iso_problem_free(p);
}

static void mount_static_sag_uses_static_stiffness(void)
{
  sag_case("dynamic_factor: 1.6", 6.3e4 / 1.6);
  sag_case("static_stiffness: [3e4, 3e4, 4.4e4]", 4.4e4);
  sag_case("loss_factor: 0", 6.3e4); /* neither: k */
}

/* The SI layout L in mm-N-kg. */
static iso_model *mm_model(const layout *L)
{
  iso_model *m = iso_model_new(ISO_UNITS_MM_N_KG);
  double J[3][3], cg[3];
  for (int i = 0; i < 3; i++) {
    cg[i] = 1000 * L->cg[i];
    for (int j = 0; j < 3; j++)
      J[i][j] = 1e6 * L->J[i][j];
  }
  ASSERT_EQ_INT(iso_model_set_mass(m, L->mass), ISO_OK);
  ASSERT_EQ_INT(iso_model_set_inertia(m, J), ISO_OK);
  ASSERT_EQ_INT(iso_model_set_cg(m, cg), ISO_OK);
  for (int n = 0; n < L->n; n++) {
    iso_isolator iso = {NULL, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    for (int i = 0; i < 3; i++) {
      iso.position[i] = 1000 * L->pos[n][i];
      iso.stiffness[i] = L->k[n][i] / 1000;
      iso.rotation_deg[i] = L->rot[n][i];
    }
    ASSERT_EQ_INT(iso_model_add_isolator(m, &iso), ISO_OK);
  }
  return m;
}

static void mount_mm_units_match_si(void)
{
  uint64_t s = 1010;
  iso_modal_work *w = iso_modal_work_new();
  iso_environment env;
  memset(&env, 0, sizeof env);
  env.name = "load";
  env.kind = ISO_ENV_STATIC;
  env.axis = -1;
  env.load_g[0] = 1.7;
  env.load_g[2] = -2.3;
  for (int trial = 0; trial < 50; trial++) {
    layout L;
    random_layout(&s, ISO_UNITS_SI, LAYOUT_J_ROTATED, &L);
    iso_model *si = build_model(&L), *mm = mm_model(&L);
    iso_modes a, b;
    ASSERT_EQ_INT(iso_modal_solve(w, si, &a), ISO_OK);
    ASSERT_EQ_INT(iso_modal_solve(w, mm, &b), ISO_OK);
    for (int j = 0; j < 6; j++)
      NEAR(b.freq_hz[j], a.freq_hz[j], 1e-11 * a.freq_hz[5]);
    iso_env_result ra, rb;
    ASSERT_EQ_INT(iso_env_analyze(si, &a, NULL, &env, NULL, 0, &ra), ISO_OK);
    ASSERT_EQ_INT(iso_env_analyze(mm, &b, NULL, &env, NULL, 0, &rb), ISO_OK);
    double big = 0;
    for (int k = 0; k < 3; k++)
      big = fmax(big, fabs(ra.cg[k]));
    for (int k = 0; k < 3; k++) /* translations in mm, rotations in rad */
      NEAR(rb.cg[k], 1000 * ra.cg[k], 1e-9 * 1000 * big);
    for (size_t i = 0; i < ra.n_iso; i++)
      for (int l = 0; l < 3; l++)
        NEAR(rb.iso[i].force[l], ra.iso[i].force[l],
             1e-9 * (fabs(ra.iso[i].force[l]) + L.mass * 30));
    iso_env_result_free(&ra);
    iso_env_result_free(&rb);
    iso_model_free(si);
    iso_model_free(mm);
  }
  ASSERT_EQ_INT(iso_units_from_name("MM-n-KG"), ISO_UNITS_MM_N_KG);
  ASSERT_EQ_INT(iso_units_from_name("si"), ISO_UNITS_SI);
  ASSERT_EQ_INT(iso_units_from_name("In-Lbf"), ISO_UNITS_IN_LBF);
  ASSERT_EQ_INT(iso_units_from_name("mm"), -1);
  iso_modal_work_free(w);
}

static void mount_axes_give_rotation_k(void)
{
  uint64_t s = 4242;
  for (int trial = 0; trial < 100; trial++) {
    double ang[3] = {test_uniform(&s, -180, 180), test_uniform(&s, -89, 89),
                     test_uniform(&s, -180, 180)};
    double R[3][3], A[3][3], Ka[6][6], Kr[6][6];
    rot_zyx(ang, R);
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++)
        A[i][j] = R[j][i]; /* row i: local axis i in the model frame */
    iso_isolator iso = {NULL, {0.31, -0.17, 0.08}, {2.385e4, 1.7e4, 5.3e4}, {0, 0, 0}};
    iso_model *ma = iso_model_new(ISO_UNITS_SI), *mr = iso_model_new(ISO_UNITS_SI);
    iso_model_add_isolator(ma, &iso);
    memcpy(iso.rotation_deg, ang, sizeof ang);
    iso_model_add_isolator(mr, &iso);
    ASSERT_EQ_INT(iso_model_set_isolator_axes(ma, 0, (const double(*)[3])A, ISO_AXES_TOLERANCE,
                                              NULL),
                  ISO_OK);
    iso_model_stiffness_matrix(ma, Ka);
    iso_model_stiffness_matrix(mr, Kr);
    for (int i = 0; i < 6; i++)
      for (int j = 0; j < 6; j++)
        NEAR(Ka[i][j], Kr[i][j], 64 * DBL_EPSILON * 5.3e4);
    iso_model_free(ma);
    iso_model_free(mr);
  }
}

static void mount_rotation_orders_by_hand(void)
{
  static const char *const names[] = {"zyx", "zxy", "yxz", "yzx", "xzy", "xyz"};
  uint64_t s = 9;
  for (int o = 0; o < 6; o++) {
    iso_rotation_order order = iso_rotation_order_from_name(names[o]);
    ASSERT_TRUE(order != ISO_ROT_ORDER_COUNT);
    ASSERT_TRUE(strcmp(iso_rotation_order_name(order), names[o]) == 0);
    for (int t = 0; t < 20; t++) {
      double ang[3] = {test_uniform(&s, -180, 180), test_uniform(&s, -180, 180),
                       test_uniform(&s, -180, 180)};
      double E[3][3], F[3][3], R[3][3];
      rot_axis(names[o][0] - 'x', ang[names[o][0] - 'x'], E);
      for (int k = 1; k < 3; k++) {
        rot_axis(names[o][k] - 'x', ang[names[o][k] - 'x'], F);
        mat3_mul(E, F, E);
      }
      iso_isolator iso = {NULL, {0, 0, 0}, {1, 2, 3}, {ang[0], ang[1], ang[2]}};
      iso_model *m = iso_model_new(ISO_UNITS_SI);
      iso_model_add_isolator(m, &iso);
      ASSERT_EQ_INT(iso_model_set_rotation_order(m, 0, order), ISO_OK);
      iso_model_isolator_rotation(m, 0, R);
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
          NEAR(R[i][j], E[i][j], 8 * DBL_EPSILON);
      iso_model_free(m);
    }
  }
  ASSERT_EQ_INT(iso_rotation_order_from_name("zyz"), ISO_ROT_ORDER_COUNT);
}

static void mount_axes_orthonormalized(void)
{
  double A[3][3] = {{1, 2e-5, 0}, {0, 1, -3e-5}, {1e-5, 0, 1.00002}}, B[3][3], dev;
  iso_isolator iso = {NULL, {0, 0, 0}, {1, 2, 3}, {0, 0, 0}};
  iso_model *m = iso_model_new(ISO_UNITS_SI);
  iso_model_add_isolator(m, &iso);
  ASSERT_EQ_INT(iso_model_set_isolator_axes(m, 0, (const double(*)[3])A, 1e-3, &dev), ISO_OK);
  ASSERT_TRUE(dev > 1e-5 && dev < 1e-4);
  ASSERT_EQ_INT(iso_model_get_isolator_axes(m, 0, B), 1);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      NEAR(B[i][0] * B[j][0] + B[i][1] * B[j][1] + B[i][2] * B[j][2], i == j, 4 * DBL_EPSILON);
      NEAR(B[i][j], A[i][j], 1e-4);
    }
  A[1][2] = 0.01;
  ASSERT_EQ_INT(iso_model_set_isolator_axes(m, 0, (const double(*)[3])A, 1e-3, &dev),
                ISO_ERANGE);
  double L[3][3] = {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}}; /* left-handed */
  ASSERT_EQ_INT(iso_model_set_isolator_axes(m, 0, (const double(*)[3])L, 1e-3, NULL),
                ISO_ERANGE);
  iso_model_free(m);
}

static void mount_write_round_trip(void)
{
  const char *text =
      "units: mm-n-KG\n"
      "body: {mass: 23.9, inertia: [7.1e5, 9.3e5, 1.22e6]}\n"
      "defaults: {stiffness: [41, 41, 63], loss_factor: 0.12}\n"
      "isolators:\n"
      "  - {position: [200, 150, -100], dynamic_factor: 1.4}\n"
      "  - {position: [-200, 150, -100], rotation: [10, 20, 30], rotation_order: xyz}\n"
      "  - {position: [200, -150, -100], axes: [[0, 1, 0], [-1, 0, 0], [0, 0, 1]],\n"
      "     static_stiffness: [30, 30, 45], loss_factor: 0.2}\n"
      "  - {position: [-200, -150, -100]}\n"
      "damping: {ratio: 0.05}\n";
  iso_problem *p = load_text(text);
  if (!p)
    return;
  const iso_model *m = iso_problem_model(p);
  ASSERT_EQ_INT(iso_model_units(m), ISO_UNITS_MM_N_KG);
  char *buf = NULL;
  size_t len = 0;
  FILE *f = open_memstream(&buf, &len);
  ASSERT_EQ_INT(iso_problem_write(f, m, NULL, NULL), ISO_OK);
  fclose(f);
  iso_problem *q = load_text(buf);
  if (q) {
    const iso_model *n = iso_problem_model(q);
    double A[6][6], B[6][6];
    ASSERT_EQ_INT(iso_model_units(n), ISO_UNITS_MM_N_KG);
    iso_model_stiffness_matrix(m, A);
    iso_model_stiffness_matrix(n, B);
    for (int i = 0; i < 36; i++)
      NEAR(B[i / 6][i % 6], A[i / 6][i % 6], 1e-13 * 63 * 1e5);
    iso_model_static_stiffness_matrix(m, A);
    iso_model_static_stiffness_matrix(n, B);
    for (int i = 0; i < 36; i++)
      NEAR(B[i / 6][i % 6], A[i / 6][i % 6], 1e-13 * 63 * 1e5);
    iso_model_loss_matrix(m, A);
    iso_model_loss_matrix(n, B);
    for (int i = 0; i < 36; i++)
      NEAR(B[i / 6][i % 6], A[i / 6][i % 6], 1e-13 * 63 * 1e5);
    for (size_t i = 0; i < 4; i++) {
      ASSERT_EQ_INT(iso_model_rotation_order(n, i), iso_model_rotation_order(m, i));
      ASSERT_EQ_INT(iso_model_get_isolator_axes(n, i, (double(*)[3])A),
                    iso_model_get_isolator_axes(m, i, (double(*)[3])B));
      ASSERT_TRUE(iso_model_isolator_loss_factor(n, i) == iso_model_isolator_loss_factor(m, i));
    }
    iso_problem_free(q);
  }
  free(buf);
  iso_problem_free(p);
}

/* Axes from defaults apply where an isolator gives neither axes nor
 * rotation; an own rotation replaces them. */
static void mount_default_axes(void)
{
  const char *text = "units: SI\n"
                     "body: {mass: 3, inertia: [0.1, 0.2, 0.3]}\n"
                     "defaults: {stiffness: [1e4, 2e4, 3e4],\n"
                     "           axes: [[0, 0, 1], [1, 0, 0], [0, 1, 0]]}\n"
                     "isolators:\n"
                     "  - {position: [0.1, 0.1, 0]}\n"
                     "  - {position: [-0.1, 0.1, 0], rotation: [0, 0, 0]}\n"
                     "  - {position: [0, -0.1, 0], rotation: [0, 0, 0], rotation_order: yzx}\n";
  iso_problem *p = load_text(text);
  if (!p)
    return;
  const iso_model *m = iso_problem_model(p);
  double A[3][3], R[3][3];
  ASSERT_EQ_INT(iso_model_get_isolator_axes(m, 0, A), 1);
  ASSERT_EQ_INT(iso_model_get_isolator_axes(m, 1, A), 0);
  ASSERT_EQ_INT(iso_model_rotation_order(m, 2), ISO_ROT_YZX);
  iso_model_isolator_rotation(m, 0, R); /* R = A^T: local x is model z */
  ASSERT_TRUE(R[2][0] == 1 && R[0][1] == 1 && R[1][2] == 1);
  iso_problem_free(p);
}

static const test_case cases[] = {
    {"mount_default_axes", mount_default_axes},
    {"mount_sdof_loss_peak", mount_sdof_loss_peak},
    {"mount_loss_matches_direct_solve", mount_loss_matches_direct_solve},
    {"mount_psd_loss_sdof_integral", mount_psd_loss_sdof_integral},
    {"mount_no_loss_is_modal_path", mount_no_loss_is_modal_path},
    {"mount_static_sag_uses_static_stiffness", mount_static_sag_uses_static_stiffness},
    {"mount_mm_units_match_si", mount_mm_units_match_si},
    {"mount_axes_give_rotation_k", mount_axes_give_rotation_k},
    {"mount_rotation_orders_by_hand", mount_rotation_orders_by_hand},
    {"mount_axes_orthonormalized", mount_axes_orthonormalized},
    {"mount_write_round_trip", mount_write_round_trip},
};

TEST_MAIN(cases)
