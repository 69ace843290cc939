/*
 * test_robust.c - robust layouts (isolayout/robust.h): yields against
 * closed forms, common random numbers, the search's near solves against
 * LAPACK, the Wilson interval, and the optimizer's yield constraint and
 * objective.
 *
 * The closed forms use one spring at the CG of a body: K = diag(kx, ky, kz,
 * 0, 0, 0), so the z mode is f = sqrt(kz / m) / (2 pi) exactly (the
 * rotations are rigid).  A band [lo, hi] Hz on it passes for
 * kz in [m (2 pi lo)^2, m (2 pi hi)^2]: with a factor F on kz, for
 * F in [a, b] = [m (2 pi lo)^2 / kz, m (2 pi hi)^2 / kz], so the yield is
 *   normal (3 sigma = t):  Phi((b - 1) / s) - Phi((a - 1) / s),  s = t / 3
 *   uniform (half-width t): |[a, b] ^ [1 - t, 1 + t]| / (2 t)
 * and with a factor G on the mass instead, G in [kz / (m (2 pi hi)^2),
 * kz / (m (2 pi lo)^2)].
 */
#define _POSIX_C_SOURCE 200809L /* open_memstream */
#include "isolayout.h"
#include "test.h"

#define PI 3.14159265358979323846

static const char one_spring[] =
    "units: SI\n"
    "body: {mass: 2.5, inertia: [0.02, 0.03, 0.04], cg: [0, 0, 0]}\n"
    "isolators:\n"
    "  - {name: S, position: [0, 0, 0], stiffness: [50000, 70000, 246740.11]}\n"
    "design:\n"
    "  variables:\n"
    "    - {name: kz, set: [S.kz], bounds: [150000, 350000]}\n"
    "  goals:\n"
    "    - band: {dof: z, min_hz: 48, max_hz: 51}\n"
    "  robust: {stiffness: 0.06, samples: 64, seed: 3%s}\n"
    "  optimizer: {max_evaluations: 600, max_seconds: 0%s}\n";

static iso_problem *load(const char *robust_extra, const char *objective)
{
  char text[2048];
  snprintf(text, sizeof text, one_spring, robust_extra, "");
  if (objective) {
    char *at = strstr(text, "  optimizer:");
    char tail[512];
    snprintf(tail, sizeof tail, "%s", at);
    snprintf(at, sizeof text - (size_t)(at - text), "  objective: %s\n%s", objective, tail);
  }
  iso_problem *p = NULL;
  iso_diag dg;
  iso_status st = iso_problem_load_string("one_spring", text, strlen(text), &p, &dg);
  if (st != ISO_OK)
    FAILF("load: %s (%s)", iso_strerror(st), dg.message);
  return p;
}

static double phi(double z) { return 0.5 * erfc(-z / sqrt(2.0)); }

/* [a, b]: the factor on kz that keeps f_z in [lo, hi]. */
static void band_factors(double kz, double m, double lo, double hi, double *a, double *b)
{
  *a = m * (2 * PI * lo) * (2 * PI * lo) / kz;
  *b = m * (2 * PI * hi) * (2 * PI * hi) / kz;
}

static double exact_normal(double kz, double t)
{
  double a, b, s = t / 3;
  band_factors(kz, 2.5, 48, 51, &a, &b);
  return phi((b - 1) / s) - phi((a - 1) / s);
}

/* The exact yield p inside the Wilson interval of r at quantile z (the
 * reported one is 95 %). */
static void check_inside_z(const iso_robust_result *r, double p, double z)
{
  double lo, hi;
  iso_wilson_interval(r->passed, r->samples, z, &lo, &hi);
  if (!(lo <= p && p <= hi))
    FAILF("exact yield %.6f outside the Wilson interval [%.6f, %.6f] (z %.3f) of %zu/%zu", p,
          lo, hi, z, r->passed, r->samples);
}

/* The reported interval (95 %) holds the exact value. */
static void check_inside(const iso_robust_result *r, double p)
{
  if (!(r->lo <= p && p <= r->hi))
    FAILF("exact yield %.6f outside the Wilson interval [%.6f, %.6f] of %zu/%zu", p, r->lo,
          r->hi, r->passed, r->samples);
}

/* Each fixed-seed check at 95 % misses by chance one time in twenty; the
 * checks beyond the first two use the 99.9 % interval (z = 3.29), so the
 * table as a whole is not a coin toss. */
#define Z999 3.2905267314919255

static void one_spring_normal_closed_form(void)
{
  iso_problem *p = load(", verify_samples: 20000", NULL);
  if (!p)
    return;
  const iso_design *d = iso_problem_design(p);
  const iso_robust_spec *rs = iso_design_robust(d);
  double x[1] = {246740.11}, kz = x[0];
  iso_robust_result r;
  ASSERT_EQ_INT(iso_robust_verify(iso_problem_model(p), d, rs, x, &r), ISO_OK);
  ASSERT_EQ_INT(r.samples, 20000);
  check_inside(&r, exact_normal(kz, 0.06));
  /* off centre: a yield near one half */
  x[0] = kz = 246740.11 * 1.035;
  ASSERT_EQ_INT(iso_robust_verify(iso_problem_model(p), d, rs, x, &r), ISO_OK);
  double e = exact_normal(kz, 0.06);
  ASSERT_TRUE(e > 0.2 && e < 0.8);
  check_inside(&r, e);
  iso_problem_free(p);
}

static void one_spring_uniform_closed_form(void)
{
  iso_problem *p = load(", distribution: uniform", NULL);
  if (!p)
    return;
  const iso_design *d = iso_problem_design(p);
  double kz = 246740.11 * 1.02, x[1] = {kz}, a, b, t = 0.06;
  band_factors(kz, 2.5, 48, 51, &a, &b);
  double lo = fmax(a, 1 - t), hi = fmin(b, 1 + t), e = hi > lo ? (hi - lo) / (2 * t) : 0;
  iso_robust_result r;
  ASSERT_EQ_INT(iso_robust_verify(iso_problem_model(p), d, iso_design_robust(d), x, &r), ISO_OK);
  ASSERT_TRUE(e > 0.3 && e < 0.95);
  check_inside_z(&r, e, Z999);
  iso_problem_free(p);
}

static void one_spring_mass_closed_form(void)
{
  iso_problem *p = load("", NULL);
  if (!p)
    return;
  const iso_design *d = iso_problem_design(p);
  iso_robust_spec rs = *iso_design_robust(d);
  rs.stiffness = 0;
  rs.mass = 0.09;
  double kz = 246740.11 * 0.99, x[1] = {kz}, a, b, s = rs.mass / 3;
  band_factors(kz, 2.5, 48, 51, &a, &b);
  /* the mass factor G passes for G in [1 / b, 1 / a] */
  double e = phi((1 / a - 1) / s) - phi((1 / b - 1) / s);
  iso_robust_result r;
  ASSERT_EQ_INT(iso_robust_verify(iso_problem_model(p), d, &rs, x, &r), ISO_OK);
  ASSERT_TRUE(e > 0.3 && e < 0.99);
  check_inside_z(&r, e, Z999);
  /* the search's set solves near the nominal through the model's setters */
  iso_robust *set = iso_robust_new(iso_problem_model(p), d, &rs, 4000, 11, 0);
  ASSERT_TRUE(set != NULL);
  if (set) {
    ASSERT_EQ_INT(iso_robust_eval(set, x, NULL, &r), ISO_OK);
    check_inside_z(&r, e, Z999);
  }
  iso_robust_free(set);
  iso_problem_free(p);
}

/* Common random numbers: the same seed gives the same bits, in one set
 * evaluated twice and in two sets. */
static void crn_deterministic(void)
{
  iso_problem *p = load("", NULL);
  if (!p)
    return;
  const iso_design *d = iso_problem_design(p);
  const iso_model *m = iso_problem_model(p);
  const iso_robust_spec *rs = iso_design_robust(d);
  iso_robust *a = iso_robust_new(m, d, rs, 64, 7, 0), *b = iso_robust_new(m, d, rs, 64, 7, 0),
             *c = iso_robust_new(m, d, rs, 64, 8, 0);
  ASSERT_TRUE(a && b && c);
  if (a && b && c) {
    double x[1] = {246740.11 * 1.03}, y[1] = {200000};
    iso_robust_result r1, r2, r3, r4;
    ASSERT_EQ_INT(iso_robust_eval(a, x, NULL, &r1), ISO_OK);
    ASSERT_EQ_INT(iso_robust_eval(a, y, NULL, &r4), ISO_OK); /* another layout between */
    ASSERT_EQ_INT(iso_robust_eval(a, x, NULL, &r2), ISO_OK);
    ASSERT_EQ_INT(iso_robust_eval(b, x, NULL, &r3), ISO_OK);
    ASSERT_TRUE(memcmp(&r1.smoothed, &r2.smoothed, sizeof r1.smoothed) == 0);
    ASSERT_TRUE(memcmp(&r1.smoothed, &r3.smoothed, sizeof r1.smoothed) == 0);
    ASSERT_EQ_INT(r1.passed, r2.passed);
    ASSERT_EQ_INT(r1.passed, r3.passed);
    ASSERT_TRUE(r1.smoothed > 0 && r1.smoothed < 1);
    ASSERT_EQ_INT(iso_robust_eval(c, x, NULL, &r4), ISO_OK);
    ASSERT_TRUE(r4.smoothed != r1.smoothed); /* another seed, other samples */
  }
  iso_robust_free(a);
  iso_robust_free(b);
  iso_robust_free(c);
  iso_problem_free(p);
}

/* No tolerance: every sample is the nominal, so the yield is 1 (or 0) and
 * the smoothed yield is the nominal's logistic 1 / (1 + exp(v / w)). */
static void zero_tolerance_yield_one(void)
{
  iso_problem *p = load("", NULL);
  if (!p)
    return;
  const iso_design *d = iso_problem_design(p);
  const iso_model *m = iso_problem_model(p);
  iso_robust_spec rs = *iso_design_robust(d);
  rs.stiffness = rs.mass = rs.cg = 0;
  for (int exact = 0; exact < 2; exact++) {
    iso_robust *set = iso_robust_new(m, d, &rs, 100, 5, exact);
    ASSERT_TRUE(set != NULL);
    if (!set)
      continue;
    double x[1] = {246740.11 * 1.01};
    iso_objective *o = iso_objective_new(m, d, 0);
    iso_evaluation ev;
    iso_objective_eval(o, x, NULL, &ev);
    double v = ev.goal[0].violation;
    iso_robust_result r;
    ASSERT_EQ_INT(iso_robust_eval(set, x, NULL, &r), ISO_OK);
    ASSERT_EQ_INT(r.passed, 100);
    ASSERT_NEAR(r.yield, 1.0, 0.0);
    ASSERT_NEAR(r.hi, 1.0, 0.0);
    ASSERT_REL(r.smoothed, 1 / (1 + exp(v / rs.smoothing)), 1e-12);
    x[0] = 200000; /* f_z = 45 Hz: outside the band */
    ASSERT_EQ_INT(iso_robust_eval(set, x, NULL, &r), ISO_OK);
    ASSERT_EQ_INT(r.passed, 0);
    ASSERT_NEAR(r.lo, 0.0, 0.0);
    iso_objective_free(o);
    iso_robust_free(set);
  }
  iso_problem_free(p);
}

/* The search's rank-one samples solved in the modal basis pass where the
 * same draws assembled by the model and solved by LAPACK pass. */
static void search_set_matches_lapack(void)
{
  iso_problem *p = NULL;
  iso_diag dg;
  char path[1024];
  snprintf(path, sizeof path, "%s/problems/avionics_box_si.yaml", ISO_SOURCE_DIR);
  ASSERT_EQ_INT(iso_problem_load(path, &p, &dg), ISO_OK);
  if (!p)
    return;
  const iso_design *d = iso_problem_design(p);
  const iso_model *m = iso_problem_model(p);
  iso_robust_spec rs = {1, 0.30, 0, 0, 0, 64, 1, 0, 0.002, 10000};
  iso_robust *fast = iso_robust_new(m, d, &rs, 512, 9, 0),
             *slow = iso_robust_new(m, d, &rs, 512, 9, 1);
  ASSERT_TRUE(fast && slow);
  /* a layout inside the goals with a yield between 0 and 1 */
  double x[5] = {0.10425, 0.069500, -0.050365, 72920, 100129};
  iso_robust_result a, b;
  if (fast && slow) {
    ASSERT_EQ_INT(iso_robust_eval(fast, x, NULL, &a), ISO_OK);
    ASSERT_EQ_INT(iso_robust_eval(slow, x, NULL, &b), ISO_OK);
    if (!(a.passed > 0 && a.passed < 512))
      FAILF("passed %zu of 512: the layout should have a yield between 0 and 1", a.passed);
    ASSERT_EQ_INT(a.passed, b.passed);
    ASSERT_NEAR(a.smoothed, b.smoothed, 1e-9);
  }
  iso_robust_free(fast);
  iso_robust_free(slow);
  iso_problem_free(p);
}

/* Environment goals read the sample's layout (loads, sway): the search's
 * samples are built as layouts then, and still pass where LAPACK's do. */
static void env_goals_search_set_matches_lapack(void)
{
  iso_problem *p = NULL;
  iso_diag dg;
  char path[1024];
  snprintf(path, sizeof path, "%s/results/avionics_environments/best.yaml", ISO_SOURCE_DIR);
  ASSERT_EQ_INT(iso_problem_load(path, &p, &dg), ISO_OK);
  if (!p)
    return;
  const iso_design *d = iso_problem_design(p);
  const iso_model *m = iso_problem_model(p);
  iso_robust_spec rs = {1, 0.30, 0, 0, 0, 64, 1, 0, 0.002, 10000};
  iso_robust *fast = iso_robust_new(m, d, &rs, 256, 4, 0),
             *slow = iso_robust_new(m, d, &rs, 256, 4, 1);
  size_t nv = iso_design_variable_count(d);
  double x[16];
  for (size_t i = 0; i < nv && i < 16; i++)
    x[i] = iso_design_variable(d, i)->start;
  ASSERT_TRUE(fast && slow && nv <= 16);
  if (fast && slow && nv <= 16) {
    iso_robust_result a, b;
    ASSERT_EQ_INT(iso_robust_eval(fast, x, NULL, &a), ISO_OK);
    ASSERT_EQ_INT(iso_robust_eval(slow, x, NULL, &b), ISO_OK);
    if (!(a.passed > 0 && a.passed < 256))
      FAILF("passed %zu of 256: the layout should have a yield between 0 and 1", a.passed);
    ASSERT_EQ_INT(a.passed, b.passed);
    ASSERT_NEAR(a.smoothed, b.smoothed, 1e-9);
  }
  iso_robust_free(fast);
  iso_robust_free(slow);
  iso_problem_free(p);
}

/* best.yaml keeps the robust section: written and read back, every key
 * is the same number. */
static void robust_section_written_back(void)
{
  iso_problem *p = load(", mass: 0.0237, cg: 0.00125, distribution: uniform, min_yield: 0.9125, "
                        "smoothing: 0.0031, verify_samples: 12345", "{maximize: yield}");
  if (!p)
    return;
  char *buf = NULL;
  size_t len = 0;
  FILE *f = open_memstream(&buf, &len);
  ASSERT_TRUE(f != NULL);
  if (!f) {
    iso_problem_free(p);
    return;
  }
  ASSERT_EQ_INT(iso_problem_write(f, iso_problem_model(p), iso_problem_design(p), NULL), ISO_OK);
  fclose(f);
  iso_problem *q = NULL;
  iso_diag dg;
  ASSERT_EQ_INT(iso_problem_load_string("written", buf, len, &q, &dg), ISO_OK);
  if (q) {
    const iso_robust_spec *a = iso_design_robust(iso_problem_design(p)),
                          *b = iso_design_robust(iso_problem_design(q));
    ASSERT_TRUE(a->enabled && b->enabled && a->seed == b->seed);
    ASSERT_NEAR(b->stiffness, 0.06, 0.0);
    ASSERT_NEAR(b->mass, 0.0237, 0.0);
    ASSERT_NEAR(b->cg, 0.00125, 0.0);
    ASSERT_EQ_INT(b->uniform, 1);
    ASSERT_EQ_INT(b->samples, 64);
    ASSERT_EQ_INT(b->seed, 3);
    ASSERT_NEAR(b->min_yield, 0.9125, 0.0);
    ASSERT_NEAR(b->smoothing, 0.0031, 0.0);
    ASSERT_EQ_INT(b->verify_samples, 12345);
    ASSERT_EQ_INT(iso_design_objective(iso_problem_design(q))->kind, ISO_OBJ_YIELD);
  }
  iso_problem_free(q);
  free(buf);
  iso_problem_free(p);
}

/* Wilson's formula at k = 50, n = 100 and its ends. */
static void wilson_interval_formula(void)
{
  double lo, hi, z = ISO_ROBUST_Z95, n = 100, p = 0.5;
  iso_wilson_interval(50, 100, z, &lo, &hi);
  double den = 1 + z * z / n, half = z * sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / den;
  ASSERT_REL(lo, 0.5 - half, 1e-14);
  ASSERT_REL(hi, 0.5 + half, 1e-14);
  iso_wilson_interval(10000, 10000, z, &lo, &hi);
  ASSERT_NEAR(hi, 1.0, 0.0);
  /* at k = n the lower end is n / (n + z^2) */
  ASSERT_REL(lo, 10000 / (10000 + z * z), 1e-12);
  iso_wilson_interval(0, 10, z, &lo, &hi);
  ASSERT_NEAR(lo, 0.0, 0.0);
  ASSERT_REL(hi, z * z / (10 + z * z), 1e-12);
}

/* The verification seed is derived, below 2^32, and not the search's. */
static void verify_seed_derived(void)
{
  for (uint64_t s = 0; s < 100; s++) {
    uint64_t v = iso_robust_verify_seed(s);
    ASSERT_TRUE(v < 4294967296ULL);
    ASSERT_TRUE(v != s);
    ASSERT_TRUE(v != iso_robust_verify_seed(s + 1));
  }
}

/* min_yield is a constraint: from a start whose yield is below it the
 * search ends at a layout whose smoothed yield meets it. */
static void optimize_min_yield(void)
{
  iso_problem *p = load(", min_yield: 0.9", NULL);
  if (!p)
    return;
  const iso_design *d = iso_problem_design(p);
  iso_optimize_options o = {*iso_design_settings(d), NULL, NULL, NULL, 0, 0};
  iso_optimize_result r;
  /* the start, kz at 150000 (39 Hz), misses the band */
  ASSERT_EQ_INT(iso_optimize(iso_problem_model(p), d, &o, &r), ISO_OK);
  ASSERT_EQ_INT(r.outcome, ISO_OPT_SATISFIED);
  ASSERT_TRUE(r.has_robust);
  ASSERT_TRUE(r.robust.smoothed >= 0.9);
  ASSERT_TRUE(exact_normal(r.x[0], 0.06) >= 0.9);
  iso_optimize_result_free(&r);
  iso_problem_free(p);
}

/* The same with NLopt algorithms: LN_COBYLA takes the yield as an
 * inequality constraint, LN_BOBYQA (no constraints) as a hard penalty. */
static void optimize_min_yield_nlopt(void)
{
  const char *algs[2] = {"LN_COBYLA", "LN_BOBYQA"};
  for (int a = 0; a < 2; a++) {
    iso_problem *p = load(", min_yield: 0.9", NULL);
    if (!p)
      return;
    const iso_design *d = iso_problem_design(p);
    iso_optimize_options o = {*iso_design_settings(d), NULL, NULL, NULL, 0, 0};
    snprintf(o.settings.algorithm, sizeof o.settings.algorithm, "%s", algs[a]);
    o.settings.max_evaluations = 2000;
    iso_optimize_result r;
    ASSERT_EQ_INT(iso_optimize(iso_problem_model(p), d, &o, &r), ISO_OK);
    if (r.outcome != ISO_OPT_SATISFIED || !(r.robust.smoothed >= 0.9))
      FAILF("%s: outcome %s, smoothed yield %.4f", algs[a], iso_opt_outcome_name(r.outcome),
            r.robust.smoothed);
    ASSERT_TRUE(exact_normal(r.x[0], 0.06) >= 0.9);
    iso_optimize_result_free(&r);
    iso_problem_free(p);
  }
}

/* {maximize: yield} ends near the best yield the closed form allows (found
 * by scanning kz). */
static void optimize_maximize_yield(void)
{
  iso_problem *p = load("", "{maximize: yield}");
  if (!p)
    return;
  const iso_design *d = iso_problem_design(p);
  iso_optimize_options o = {*iso_design_settings(d), NULL, NULL, NULL, 0, 0};
  iso_optimize_result r;
  ASSERT_EQ_INT(iso_optimize(iso_problem_model(p), d, &o, &r), ISO_OK);
  double best = 0;
  for (double kz = 150000; kz <= 350000; kz += 10)
    best = fmax(best, exact_normal(kz, 0.06));
  double got = exact_normal(r.x[0], 0.06);
  if (!(got >= best - 0.01))
    FAILF("the answer's exact yield %.4f, the best %.4f", got, best);
  ASSERT_EQ_INT(r.outcome, ISO_OPT_SATISFIED);
  ASSERT_NEAR(r.objective_value, r.robust.smoothed, 0.0);
  iso_optimize_result_free(&r);
  iso_problem_free(p);
}

static const test_case cases[] = {
    {"one_spring_normal_closed_form", one_spring_normal_closed_form},
    {"one_spring_uniform_closed_form", one_spring_uniform_closed_form},
    {"one_spring_mass_closed_form", one_spring_mass_closed_form},
    {"crn_deterministic", crn_deterministic},
    {"zero_tolerance_yield_one", zero_tolerance_yield_one},
    {"search_set_matches_lapack", search_set_matches_lapack},
    {"env_goals_search_set_matches_lapack", env_goals_search_set_matches_lapack},
    {"robust_section_written_back", robust_section_written_back},
    {"wilson_interval_formula", wilson_interval_formula},
    {"verify_seed_derived", verify_seed_derived},
    {"optimize_min_yield", optimize_min_yield},
    {"optimize_min_yield_nlopt", optimize_min_yield_nlopt},
    {"optimize_maximize_yield", optimize_maximize_yield},
};

int main(int argc, char **argv)
{
  return test_main(cases, sizeof cases / sizeof cases[0], argc, argv);
}
