/*
 * test_force_curve.c - the total force into the structure over frequency
 * (src/core/force_curve.c), drawn in the environment pictures, against
 * known answers and identities:
 *   - the largest magnitude of a harmonic vector: its components in phase
 *     give |F| = sqrt(|Fx|^2 + |Fy|^2 + |Fz|^2) exactly, a circle
 *     (re, im orthogonal, equal) its radius, not sqrt 2 times it; on
 *     seeded random vectors the closed form is the largest of 20000
 *     sampled instants (to 1e-8) and never above the bound;
 *   - four equal mounts symmetric about the CG, base input along z: the
 *     z mode alone answers, and the force per G is m g times the SDOF
 *     transmissibility sqrt(1 + (2 zeta r)^2) / sqrt((1 - r^2)^2 +
 *     (2 zeta r)^2) (1e-10), m g at low frequency, no x or y force, and
 *     |F| = |Fz|; a vertical load F0 on the same layout: F0 times the
 *     same transmissibility;
 *   - undamped and without loss factors every force is in phase: |F| is
 *     the bound on a coupled layout (1e-12);
 *   - the sine and psd pictures carry the force panel and its legend;
 *   - a sine at a list of frequencies: each component's largest value on
 *     the curve is the analysis's transmitted force (iso_env_analyze, to
 *     1e-9), and the largest |F| at most its transmitted_force (the upper
 *     bound); a psd's curves are the sine's squared times the input.
 */
#include <unistd.h>

#include "force_curve_int.h"
#include "isolayout.h"
#include "isolayout/report.h"
#include "test.h"
#include "test_solved.h"

#define PI 3.14159265358979323846

static void force_peak_in_phase_and_circle(void)
{
  double re[3] = {2.385, -1.25, 0.5}, im0[3] = {0, 0, 0};
  ASSERT_REL(iso__harmonic_peak(re, im0), sqrt(2.385 * 2.385 + 1.25 * 1.25 + 0.25), 1e-15);
  /* in phase with a common phase angle: re = a cos p, im = a sin p */
  double a[3] = {3.1, 0.7, -2.2}, r2[3], i2[3], p = 0.83;
  for (int c = 0; c < 3; c++) {
    r2[c] = a[c] * cos(p);
    i2[c] = a[c] * sin(p);
  }
  ASSERT_REL(iso__harmonic_peak(r2, i2), sqrt(3.1 * 3.1 + 0.49 + 2.2 * 2.2), 1e-14);
  double cr[3] = {1.7, 0, 0}, ci[3] = {0, 1.7, 0};
  ASSERT_REL(iso__harmonic_peak(cr, ci), 1.7, 1e-15);
}

static void force_peak_random_sampled(void)
{
  uint64_t seed = 20261217;
  for (int trial = 0; trial < 200; trial++) {
    double re[3], im[3], bound = 0;
    for (int c = 0; c < 3; c++) {
      re[c] = test_uniform(&seed, -3, 3);
      im[c] = test_uniform(&seed, -3, 3);
      bound += re[c] * re[c] + im[c] * im[c];
    }
    double best = 0;
    for (int k = 0; k < 20000; k++) {
      double t = PI * k / 20000.0, s = 0; /* |F| has period pi in w t */
      for (int c = 0; c < 3; c++) {
        double v = re[c] * cos(t) - im[c] * sin(t);
        s += v * v;
      }
      best = s > best ? s : best;
    }
    double peak = iso__harmonic_peak(re, im);
    ASSERT_REL(peak, sqrt(best), 1e-8);
    ASSERT_TRUE(peak >= sqrt(best) * (1 - 1e-15));
    ASSERT_TRUE(peak <= sqrt(bound) * (1 + 1e-15));
  }
}

/* Four equal mounts at (+-a, +-b, -h) under a body on its principal axes. */
static const char symmetric[] =
    "units: SI\n"
    "body: {mass: 4.7, inertia: [0.031, 0.047, 0.058]}\n"
    "defaults: {stiffness: [61000, 83000, 127000]}\n"
    "isolators:\n"
    "  - {name: A, position: [0.12, 0.085, -0.05]}\n"
    "  - {name: B, position: [0.12, -0.085, -0.05]}\n"
    "  - {name: C, position: [-0.12, 0.085, -0.05]}\n"
    "  - {name: D, position: [-0.12, -0.085, -0.05]}\n"
    "damping: {ratio: 0.05}\n"
    "environments:\n"
    "  - {name: up, kind: sine, axis: z, amplitude_g: 1.5, frequency_hz: [3, 20, 41, 59.3, 200]}\n"
    "  - {name: push, kind: sine, force: [0, 0, 25], frequency_hz: [3, 20, 41, 59.3, 200]}\n"
    "  - {name: shake, kind: psd, axis: z, psd: [[3, 0.01], [200, 0.01]]}\n";

/* The curves of environment env at n frequencies with input scale s. */
static void curves(const solved *S, size_t env, size_t n, const double *f, const double *s,
                   double F[4][64])
{
  double *out[4] = {F[0], F[1], F[2], F[3]};
  const iso_environment *e = iso_problem_environment(S->p, env);
  ASSERT_EQ_INT(iso__force_curves(iso_problem_model(S->p), &S->md, S->zeta, e, n, f, s, out),
                ISO_OK);
}

static double sdof_transmissibility(double r, double zeta)
{
  double d = 2 * zeta * r;
  return sqrt((1 + d * d) / ((1 - r * r) * (1 - r * r) + d * d));
}

static void force_sdof_base_and_load(void)
{
  solved S;
  if (solve_text(symmetric, &S))
    return;
  const iso_model *m = iso_problem_model(S.p);
  const double mass = 4.7, kz = 4 * 127000.0, fn = sqrt(kz / mass) / (2 * PI);
  double f[6] = {1e-3 * fn, 0.3 * fn, 0.93 * fn, fn, 1.4 * fn, 7.7 * fn}, one[6], F[4][64];
  for (int i = 0; i < 6; i++)
    one[i] = 1.0;
  /* the z mode's damping ratio (all five are 0.05 here) */
  double zeta = S.zeta[0], g = iso_model_g(m);
  for (size_t env = 0; env < 2; env++) {
    curves(&S, env, 6, f, one, F);
    double scale = env == 0 ? mass * g : 25.0; /* per G of base input; the load F0 */
    for (int i = 0; i < 6; i++) {
      double want = scale * sdof_transmissibility(f[i] / fn, zeta);
      ASSERT_REL(F[2][i], want, 1e-10);
      ASSERT_NEAR(F[0][i], 0.0, 1e-9 * want);
      ASSERT_NEAR(F[1][i], 0.0, 1e-9 * want);
      ASSERT_REL(F[3][i], F[2][i], 1e-12);
    }
    ASSERT_REL(F[2][0], scale, 1e-5); /* the low-frequency limit: m g, or F0 itself */
  }
  iso_problem_free(S.p);
}

static void force_undamped_in_phase(void)
{
  /* a coupled layout (offset CG, inclined mount) with no damping section */
  static const char text[] =
      COUPLED_UNDAMPED
      "environments:\n"
      "  - {name: side, kind: sine, axis: y, amplitude_g: 1, frequency_hz: [1, 2]}\n";
  solved S;
  if (solve_text(text, &S))
    return;
  double f[40], one[40], F[4][64];
  for (int i = 0; i < 40; i++) {
    f[i] = 2.0 * pow(1.13, i);
    one[i] = 1.0;
  }
  curves(&S, 0, 40, f, one, F);
  int checked = 0;
  for (int i = 0; i < 40; i++) {
    if (!isfinite(F[3][i]))
      continue;
    double bound = sqrt(F[0][i] * F[0][i] + F[1][i] * F[1][i] + F[2][i] * F[2][i]);
    ASSERT_REL(F[3][i], bound, 1e-12);
    ASSERT_TRUE(F[0][i] > 0 && F[2][i] > 0); /* coupled: every component answers */
    checked++;
  }
  ASSERT_TRUE(checked >= 38);
  iso_problem_free(S.p);
}

static void force_matches_analysis(void)
{
  solved S;
  if (solve_text(symmetric, &S))
    return;
  const iso_model *m = iso_problem_model(S.p);
  for (size_t env = 0; env < 2; env++) {
    const iso_environment *e = iso_problem_environment(S.p, env);
    iso_env_result r;
    ASSERT_EQ_INT(iso_env_analyze(m, &S.md, S.zeta, e, NULL, 0, &r), ISO_OK);
    double F[4][64];
    ASSERT_TRUE(r.n_curve == 5);
    curves(&S, env, r.n_curve, r.curve_x, r.curve_input, F);
    double top[4] = {0, 0, 0, 0};
    for (size_t i = 0; i < r.n_curve; i++)
      for (int c = 0; c < 4; c++)
        top[c] = F[c][i] > top[c] ? F[c][i] : top[c];
    ASSERT_REL(top[2], fabs(r.transmitted[2]), 1e-9);
    for (int c = 0; c < 2; c++)
      ASSERT_NEAR(top[c], fabs(r.transmitted[c]), 1e-9 * top[2]);
    ASSERT_TRUE(top[3] <= r.transmitted_force * (1 + 1e-12));
    iso_env_result_free(&r);
  }
  /* psd: |T_c|^2 s, the square of the sine's per-unit curve times s */
  double f[3] = {5, 40, 150}, s[3] = {0.01, 0.02, 0.005}, one[3] = {1, 1, 1};
  double P[4][64], A[4][64];
  curves(&S, 2, 3, f, s, P);
  curves(&S, 0, 3, f, one, A);
  for (int i = 0; i < 3; i++) {
    for (int c = 0; c < 3; c++)
      ASSERT_NEAR(P[c][i], A[c][i] * A[c][i] * s[i], 1e-12 * P[2][i]);
    ASSERT_REL(P[3][i], P[0][i] + P[1][i] + P[2][i], 1e-15);
  }
  iso_problem_free(S.p);
}

static void force_bad_arguments(void)
{
  solved S;
  if (solve_text(symmetric, &S))
    return;
  iso_environment e = *iso_problem_environment(S.p, 0);
  double f[1] = {10}, s[1] = {1}, F0[1], F1[1], F2[1], F3[1];
  double *out[4] = {F0, F1, F2, F3};
  const iso_model *m = iso_problem_model(S.p);
  e.kind = ISO_ENV_HALF_SINE;
  ASSERT_EQ_INT(iso__force_curves(m, &S.md, S.zeta, &e, 1, f, s, out), ISO_EINVAL);
  e.kind = ISO_ENV_SINE;
  e.axis = 3;
  ASSERT_EQ_INT(iso__force_curves(m, &S.md, S.zeta, &e, 1, f, s, out), ISO_EINVAL);
  ASSERT_EQ_INT(iso__force_curves(NULL, &S.md, S.zeta, &e, 1, f, s, out), ISO_EINVAL);
  iso_problem_free(S.p);
}

/* The whole file at path (NUL-terminated), or NULL. */
static char *slurp(const char *path)
{
  FILE *f = fopen(path, "rb");
  if (!f)
    return NULL;
  char *buf = NULL;
  long n = fseek(f, 0, SEEK_END) == 0 ? ftell(f) : -1;
  if (n >= 0 && fseek(f, 0, SEEK_SET) == 0 && (buf = malloc((size_t)n + 1)) != NULL) {
    size_t got = fread(buf, 1, (size_t)n, f);
    buf[got] = '\0';
  }
  fclose(f);
  return buf;
}

/* Does the SVG hold text s (ASCII)?  The svg device writes every
 * character of a text as a character reference, "&#x47;". */
static int has_text(const char *svg, const char *s)
{
  char enc[512];
  size_t k = 0;
  for (; *s && k + 8 < sizeof enc; s++)
    k += (size_t)snprintf(enc + k, sizeof enc - k, "&#x%x;", (unsigned)(unsigned char)*s);
  return svg && strstr(svg, enc) != NULL;
}

static void force_panel_drawn(void)
{
  solved S;
  if (solve_text(symmetric, &S))
    return;
  const iso_model *m = iso_problem_model(S.p);
  static const char *const want[3] = {"Fz: max ", "Fz: max ", "N RMS"};
  char path[64];
  snprintf(path, sizeof path, "force_panel_%ld.svg", (long)getpid());
  for (size_t env = 0; env < 3; env++) {
    const iso_environment *e = iso_problem_environment(S.p, env);
    iso_env_result r;
    ASSERT_EQ_INT(iso_env_analyze(m, &S.md, S.zeta, e, NULL, 0, &r), ISO_OK);
    ASSERT_EQ_INT(iso_plot_environment(path, m, e, &r), ISO_OK);
    char *svg = slurp(path);
    ASSERT_TRUE(has_text(svg, "total force into the structure"));
    ASSERT_TRUE(has_text(svg, want[env]));
    ASSERT_TRUE(has_text(svg, "|F|"));
    free(svg);
    remove(path);
    iso_env_result_free(&r);
  }
  iso_problem_free(S.p);
}

static const test_case cases[] = {
    {"force_panel_drawn", force_panel_drawn},
    {"force_peak_in_phase_and_circle", force_peak_in_phase_and_circle},
    {"force_peak_random_sampled", force_peak_random_sampled},
    {"force_sdof_base_and_load", force_sdof_base_and_load},
    {"force_undamped_in_phase", force_undamped_in_phase},
    {"force_matches_analysis", force_matches_analysis},
    {"force_bad_arguments", force_bad_arguments},
};

TEST_MAIN(cases)
