/*
 * test_sine_total.c - a sine environment's total transmitted force
 * (iso_env_result.transmitted_force and the transmitted_force goal) is the
 * exact largest |F(t)| over the frequencies and each period, against known
 * answers and identities:
 *   - undamped, no loss factors, one frequency: every force is in phase and
 *     the exact value is |(T_x, T_y, T_z)|, the components' bound (1e-12);
 *   - four equal mounts in the CG's plane, a load along x and y at one
 *     frequency, the x and y translations tuned (SDOF force
 *     transmissibility (1 + 2 i zeta r) / (1 - r^2 + 2 i zeta r)) so that
 *     T_x and T_y have the same amplitude A and are 90 degrees apart: the
 *     force turns in a circle, exact = A, the bound sqrt 2 A (1e-9);
 *   - seeded random coupled layouts with damping and loss factors: at
 *     listed frequencies the exact value equals the largest |F(t)| of
 *     100000 sampled instants per frequency of iso_base_frf()'s T (1e-9),
 *     on a sweep it is at least every curve point's; always at most the
 *     bound and at least each component's own maximum; the goal's value
 *     equals the analysis's (1e-12).
 */
#include "env_int.h"
#include "force_curve_int.h"
#include "isolayout.h"
#include "test.h"
#include "test_solved.h"

#define PI 3.14159265358979323846

static double norm3(const double *v) { return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

/* The analysis of environment env and the transmitted_force goal's value. */
static int analyze(const solved *S, size_t env, iso_env_result *r, double *goal)
{
  const iso_model *m = iso_problem_model(S->p);
  const iso_environment *e = iso_problem_environment(S->p, env);
  iso_status st = iso_env_analyze(m, &S->md, S->zeta, e, NULL, 0, r);
  ASSERT_EQ_INT(st, ISO_OK);
  if (st != ISO_OK)
    return -1;
  iso_env_ws *ws = iso__env_ws_new();
  iso_env_query q = {ISO_EQ_TRANSMITTED, -1, {0, 0, 0}, -1};
  ASSERT_EQ_INT(iso__env_query(ws, m, &S->md, S->zeta, e, &q, goal), ISO_OK);
  iso__env_ws_free(ws);
  return 0;
}

static void sine_total_in_phase(void)
{
  static const char text[] =
      COUPLED_UNDAMPED
      "environments:\n"
      "  - {name: a, kind: sine, axis: y, amplitude_g: 1.3, frequency_hz: [7.5]}\n"
      "  - {name: b, kind: sine, axis: x, amplitude_g: 0.6, frequency_hz: [61]}\n"
      "  - {name: c, kind: sine, force: [3, -2, 5], moment: [0.1, 0, 0.2], "
      "frequency_hz: [23]}\n";
  solved S;
  if (solve_text(text, &S))
    return;
  for (size_t env = 0; env < 3; env++) {
    iso_env_result r;
    double goal;
    if (analyze(&S, env, &r, &goal))
      continue;
    ASSERT_TRUE(fabs(r.transmitted[0]) > 0 && fabs(r.transmitted[2]) > 0); /* coupled */
    ASSERT_REL(r.transmitted_force, norm3(r.transmitted), 1e-12);
    ASSERT_REL(goal, r.transmitted_force, 1e-12);
    iso_env_result_free(&r);
  }
  iso_problem_free(S.p);
}

/* arg of the SDOF force transmissibility at frequency ratio r. */
static double sdof_arg(double r, double z)
{
  return atan2(2 * z * r, 1) - atan2(2 * z * r, 1 - r * r);
}

static double sdof_abs(double r, double z)
{
  double d = 2 * z * r;
  return sqrt((1 + d * d) / ((1 - r * r) * (1 - r * r) + d * d));
}

static void sine_total_circular(void)
{
  const double mass = 2.5, f = 10.0, w = 2 * PI * f, z = 0.1, rx = 0.5, fx = 40.0;
  /* r_y above resonance with arg H_y = arg H_x - 90 degrees (bisection). */
  double target = sdof_arg(rx, z) - PI / 2, lo = 1.0, hi = 3.0;
  for (int it = 0; it < 200; it++) {
    double mid = 0.5 * (lo + hi);
    if (sdof_arg(mid, z) > target)
      lo = mid;
    else
      hi = mid;
  }
  double ry = 0.5 * (lo + hi);
  double kx = mass * (w / rx) * (w / rx) / 4, ky = mass * (w / ry) * (w / ry) / 4;
  double amp = fx * sdof_abs(rx, z), fy = amp / sdof_abs(ry, z);
  char text[1024];
  snprintf(text, sizeof text,
           "units: SI\n"
           "body: {mass: %.17g, inertia: [0.031, 0.047, 0.058], cg: [0, 0, 0]}\n"
           "defaults: {stiffness: [%.17g, %.17g, %.17g]}\n"
           "isolators:\n"
           "  - {name: A, position: [0.12, 0.085, 0]}\n"
           "  - {name: B, position: [0.12, -0.085, 0]}\n"
           "  - {name: C, position: [-0.12, 0.085, 0]}\n"
           "  - {name: D, position: [-0.12, -0.085, 0]}\n"
           "damping: {ratio: %.17g}\n"
           "environments:\n"
           "  - {name: spin, kind: sine, force: [%.17g, %.17g, 0], frequency_hz: [%.17g]}\n",
           mass, kx, ky, 3 * ky, z, fx, fy, f);
  solved S;
  if (solve_text(text, &S))
    return;
  iso_env_result r;
  double goal;
  if (!analyze(&S, 0, &r, &goal)) {
    ASSERT_REL(fabs(r.transmitted[0]), amp, 1e-9);
    ASSERT_REL(fabs(r.transmitted[1]), amp, 1e-9);
    ASSERT_NEAR(r.transmitted[2], 0.0, 1e-9 * amp);
    ASSERT_REL(norm3(r.transmitted), sqrt(2.0) * amp, 1e-9); /* the old bound */
    ASSERT_REL(r.transmitted_force, amp, 1e-9);
    ASSERT_REL(goal, amp, 1e-9);
    iso_env_result_free(&r);
  }
  iso_problem_free(S.p);
}

/* The largest |Re(T e^(i t))| of 100000 sampled instants over a half
 * period (|F| has period pi in w t). */
static double sampled_peak(const double *re, const double *im)
{
  double best = 0;
  for (int k = 0; k < 100000; k++) {
    double t = PI * k / 100000.0, s = 0;
    for (int c = 0; c < 3; c++) {
      double v = re[c] * cos(t) - im[c] * sin(t);
      s += v * v;
    }
    best = s > best ? s : best;
  }
  return sqrt(best);
}

/* A random coupled layout with damping and loss factors, base input along
 * axis, at 5 listed frequencies (environment 0) and a sweep (1). */
static int random_layout(uint64_t *seed, int axis, solved *S)
{
  char text[2048];
  int n = snprintf(text, sizeof text,
                   "units: SI\n"
                   "body: {mass: %.17g, inertia: [%.17g, %.17g, %.17g], "
                   "cg: [%.17g, %.17g, %.17g]}\nisolators:\n",
                   test_uniform(seed, 1, 8), test_uniform(seed, 0.02, 0.06),
                   test_uniform(seed, 0.02, 0.06), test_uniform(seed, 0.02, 0.06),
                   test_uniform(seed, -0.03, 0.03), test_uniform(seed, -0.03, 0.03),
                   test_uniform(seed, 0, 0.05));
  const double sx[4] = {1, 1, -1, -1}, sy[4] = {1, -1, 1, -1};
  for (int i = 0; i < 4; i++)
    n += snprintf(text + n, sizeof text - (size_t)n,
                  "  - {name: I%d, position: [%.17g, %.17g, %.17g], stiffness: [%.17g, "
                  "%.17g, %.17g], rotation: [%.17g, %.17g, %.17g], loss_factor: %.17g}\n",
                  i + 1, sx[i] * test_uniform(seed, 0.08, 0.15),
                  sy[i] * test_uniform(seed, 0.06, 0.12), test_uniform(seed, -0.07, -0.02),
                  test_uniform(seed, 3e4, 9e4), test_uniform(seed, 3e4, 9e4),
                  test_uniform(seed, 8e4, 2e5), test_uniform(seed, -30, 30),
                  test_uniform(seed, -30, 30), test_uniform(seed, -30, 30),
                  test_uniform(seed, 0, 0.2));
  snprintf(text + n, sizeof text - (size_t)n,
           "damping: {ratio: %.17g}\n"
           "environments:\n"
           "  - {name: list, kind: sine, axis: %c, amplitude_g: 1.7, "
           "frequency_hz: [5, 17, 31, 48, 90]}\n"
           "  - {name: sweep, kind: sine, axis: %c, amplitude_g: 0.8, "
           "frequency_hz: [5, 300]}\n",
           test_uniform(seed, 0.02, 0.1), "xyz"[axis], "xyz"[axis]);
  return solve_text(text, S);
}

/* Exact <= bound, >= each component's maximum; the goal is the analysis's. */
static void check_bounds(const iso_env_result *r, double goal)
{
  ASSERT_TRUE(r->transmitted_force <= norm3(r->transmitted) * (1 + 1e-12));
  for (int c = 0; c < 3; c++)
    ASSERT_TRUE(r->transmitted_force >= fabs(r->transmitted[c]) * (1 - 1e-12));
  ASSERT_REL(goal, r->transmitted_force, 1e-12);
}

static void sine_total_random(void)
{
  uint64_t seed = 20261217;
  for (int trial = 0; trial < 12; trial++) {
    int axis = trial % 3;
    solved S;
    if (random_layout(&seed, axis, &S))
      return;
    const iso_model *m = iso_problem_model(S.p);
    const double g = iso_model_g(m);
    iso_env_result r;
    double goal;
    if (!analyze(&S, 0, &r, &goal)) { /* listed: the brute force at each one */
      const iso_environment *e = iso_problem_environment(S.p, 0);
      double best = 0;
      for (size_t k = 0; k < e->n; k++) {
        double xr[6], xi[6], tr[6], ti[6];
        ASSERT_EQ_INT(iso_base_frf(m, &S.md, S.zeta, axis, e->f_hz[k], xr, xi, tr, ti), ISO_OK);
        double re[3], im[3];
        for (int c = 0; c < 3; c++) {
          re[c] = 1.7 * g * tr[c];
          im[c] = 1.7 * g * ti[c];
        }
        double v = sampled_peak(re, im);
        best = v > best ? v : best;
      }
      ASSERT_REL(r.transmitted_force, best, 1e-9);
      check_bounds(&r, goal);
      iso_env_result_free(&r);
    }
    if (!analyze(&S, 1, &r, &goal)) { /* sweep: at least every curve point */
      const iso_environment *e = iso_problem_environment(S.p, 1);
      double *F[4];
      for (int c = 0; c < 4; c++)
        F[c] = malloc(r.n_curve * sizeof *F[c]);
      ASSERT_EQ_INT(
          iso__force_curves(m, &S.md, S.zeta, e, r.n_curve, r.curve_x, r.curve_input, F),
          ISO_OK);
      double top = 0;
      for (size_t k = 0; k < r.n_curve; k++)
        top = F[3][k] > top ? F[3][k] : top;
      ASSERT_TRUE(r.transmitted_force >= top * (1 - 1e-12));
      ASSERT_TRUE(r.transmitted_force <= top * 1.05); /* the curve samples the sweep */
      check_bounds(&r, goal);
      for (int c = 0; c < 4; c++)
        free(F[c]);
      iso_env_result_free(&r);
    }
    iso_problem_free(S.p);
  }
}

static const test_case cases[] = {
    {"sine_total_in_phase", sine_total_in_phase},
    {"sine_total_circular", sine_total_circular},
    {"sine_total_random", sine_total_random},
};

TEST_MAIN(cases)
