/*
 * test_pareto.c - the epsilon-constraint trade-off (isolayout/pareto.h)
 * against a front known in closed form, and the dominance filter against
 * a table and identities on seeded random points.
 *
 * The closed form: a body of mass m on four isolators at (+-a, +-b, 0)
 * around its CG, one variable driving every kz.  The z mode is decoupled,
 *   f_z = sqrt(4 kz / m) / (2 pi),
 * and a static load of 1 G along z deflects the CG by
 *   d_z = m g / (4 kz),
 * so minimizing f_z and minimizing d_z pull kz to opposite bounds, every
 * kz in the bounds is on the front, and the front is the curve
 *   d_z f_z^2 = g / (4 pi^2)
 * between kz = lo and kz = hi.  A limited point holds d_z <= eps (or
 * f_z <= eps), and minimizing the other objective puts it on the limit,
 * the margin inside: d_z in [eps exp(-2 margin), eps].
 */
#define _POSIX_C_SOURCE 200809L
#include <unistd.h>

#include "isolayout.h"
#include "test.h"

#define PI 3.14159265358979323846
#define MASS 2.385
#define KLO 20000.0
#define KHI 200000.0

static const char body[] =
    "units: SI\n"
    "body: {mass: 2.385, inertia: [0.021, 0.033, 0.041], cg: [0, 0, 0]}\n"
    "defaults: {stiffness: [40000, 45000, 60000]}\n"
    "isolators:\n"
    "  - {name: A, position: [0.12, 0.08, 0]}\n"
    "  - {name: B, position: [0.12, -0.08, 0]}\n"
    "  - {name: C, position: [-0.12, 0.08, 0]}\n"
    "  - {name: D, position: [-0.12, -0.08, 0]}\n"
    "environments:\n"
    "  - {name: up, kind: static, g: [0, 0, 1]}\n"
    "design:\n"
    "  variables:\n"
    "    - {name: kz, set: [\"*.kz\"], bounds: [20000, 200000]}\n"
    "  goals:\n"
    "    - band: {modes: all, min_hz: 1, max_hz: 1000}\n"
    "  objective: %s\n"
    "  optimizer: {max_evaluations: 400, max_seconds: 0, seed: 7}\n";

#define FREQ "{minimize: frequency, dof: z}"
#define DEFL "{minimize: static_deflection, environment: up, dof: z}"

static iso_problem *load(const char *objective)
{
  char text[4096];
  snprintf(text, sizeof text, body, objective);
  iso_problem *p = NULL;
  iso_diag dg;
  iso_status st = iso_problem_load_string("pareto_case", text, strlen(text), &p, &dg);
  if (st != ISO_OK)
    FAILF("load: %s (%s)", iso_strerror(st), dg.message);
  return p;
}

static double f_z(double kz) { return sqrt(4 * kz / MASS) / (2 * PI); }
static double d_z(double kz) { return MASS * ISO_GRAVITY_SI / (4 * kz); }

static iso_status run(const iso_problem *p, size_t n, const volatile sig_atomic_t *stop,
                      iso_pareto_result *r)
{
  const iso_design *d = iso_problem_design(p);
  iso_optimize_options o;
  memset(&o, 0, sizeof o);
  o.settings = *iso_design_settings(d);
  o.stop = stop;
  return iso_pareto(iso_problem_model(p), d, n, &o, r);
}

/* Every point: its values are the closed forms at its kz, it lies on the
 * curve d f^2 = g / (4 pi^2), and it is on the front. */
static void check_on_curve(const iso_pareto_result *r, size_t fi, size_t di)
{
  for (size_t i = 0; i < r->n_points; i++) {
    const iso_pareto_point *pt = &r->point[i];
    double kz = pt->x[0];
    ASSERT_TRUE(kz >= KLO && kz <= KHI);
    ASSERT_REL(pt->value[fi], f_z(kz), 1e-9);
    ASSERT_REL(pt->value[di], d_z(kz), 1e-9);
    ASSERT_REL(pt->value[di] * pt->value[fi] * pt->value[fi] * 4 * PI * PI, ISO_GRAVITY_SI,
               1e-9);
    ASSERT_EQ_INT(pt->satisfied, 1);
    ASSERT_EQ_INT(pt->dominated, 0);
  }
  ASSERT_EQ_INT(r->n_front, r->n_points);
  ASSERT_EQ_INT(r->n_dominated, 0);
  ASSERT_EQ_INT(r->n_unsatisfied, 0);
}

/* A limited point sits on its limit, the margin (1e-3, in ln units)
 * inside: value in [eps exp(-2 margin), eps]. */
static void check_on_limit(const iso_pareto_point *pt, size_t li)
{
  ASSERT_TRUE(isfinite(pt->epsilon));
  ASSERT_TRUE(pt->value[li] <= pt->epsilon);
  ASSERT_TRUE(pt->value[li] >= pt->epsilon * exp(-2e-3));
}

static void front_closed_form(void)
{
  iso_problem *p = load("[" FREQ ", " DEFL "]");
  iso_pareto_result r;
  const size_t n = 7;
  ASSERT_EQ_INT(run(p, n, NULL, &r), ISO_OK);
  ASSERT_EQ_INT(r.n_points, n);
  ASSERT_EQ_INT(r.limited, 1);
  check_on_curve(&r, 0, 1);
  /* The anchors: f_z alone at the lower bound, d_z alone at the upper,
   * within the search's tolerance. */
  ASSERT_EQ_INT(r.point[0].anchor, 1);
  ASSERT_EQ_INT(r.point[n - 1].anchor, 2);
  ASSERT_REL(r.point[0].x[0], KLO, 1e-3);
  ASSERT_REL(r.point[n - 1].x[0], KHI, 1e-3);
  /* The limits spread evenly over d_z's range, each point on its limit. */
  double la = r.point[0].value[1], lb = r.point[n - 1].value[1];
  for (size_t k = 1; k + 1 < n; k++) {
    ASSERT_REL(r.point[k].epsilon, la + (lb - la) * (double)k / (double)(n - 1), 1e-12);
    check_on_limit(&r.point[k], 1);
    ASSERT_TRUE(r.point[k].value[1] < r.point[k - 1].value[1]);
  }
  iso_pareto_result_free(&r);
  iso_problem_free(p);
}

/* The frequency limited (a band [0, eps] on the mode of DOF z): the
 * second objective is the frequency. */
static void front_frequency_limited(void)
{
  iso_problem *p = load("[" DEFL ", " FREQ "]");
  iso_pareto_result r;
  const size_t n = 5;
  ASSERT_EQ_INT(run(p, n, NULL, &r), ISO_OK);
  ASSERT_EQ_INT(r.limited, 1);
  check_on_curve(&r, 1, 0);
  ASSERT_REL(r.point[0].x[0], KHI, 1e-3); /* d_z alone: stiff */
  ASSERT_REL(r.point[n - 1].x[0], KLO, 1e-3);
  for (size_t k = 1; k + 1 < n; k++)
    check_on_limit(&r.point[k], 1);
  iso_pareto_result_free(&r);
  iso_problem_free(p);
}

/* With margin second, the first objective is the one limited (the limit
 * holds; margin need not push the point onto it). */
static void margin_second_limits_first(void)
{
  iso_problem *p = load("[" DEFL ", {maximize: margin}]");
  iso_pareto_result r;
  ASSERT_EQ_INT(run(p, 3, NULL, &r), ISO_OK);
  ASSERT_EQ_INT(r.limited, 0);
  ASSERT_EQ_INT(r.point[0].anchor, 2); /* the searched one alone first */
  ASSERT_TRUE(r.point[1].value[0] <= r.point[1].epsilon);
  iso_pareto_result_free(&r);
  iso_problem_free(p);
}

static void refuses_bad_requests(void)
{
  iso_problem *p = load(FREQ), *q = load("[" FREQ ", " DEFL "]");
  iso_pareto_result r;
  ASSERT_EQ_INT(run(p, 5, NULL, &r), ISO_EINVAL); /* one objective */
  ASSERT_EQ_INT(run(q, 1, NULL, &r), ISO_EINVAL);
  ASSERT_EQ_INT(run(q, ISO_PARETO_MAX_POINTS + 1, NULL, &r), ISO_EINVAL);
  ASSERT_EQ_INT(r.n_points, 0);
  iso_pareto_result_free(&r);
  iso_problem_free(p);
  iso_problem_free(q);
}

/* Stopped before the first search ends: that one search, the others not
 * searched and counted as not meeting the goals. */
static void interrupted_keeps_first(void)
{
  iso_problem *p = load("[" FREQ ", " DEFL "]");
  static volatile sig_atomic_t stop = 1;
  iso_pareto_result r;
  ASSERT_EQ_INT(run(p, 4, &stop, &r), ISO_OK);
  ASSERT_EQ_INT(r.interrupted, 1);
  ASSERT_EQ_INT(r.n_points, 4);
  for (size_t i = 1; i < 4; i++)
    ASSERT_EQ_INT(r.point[i].outcome, ISO_OPT_FAILED);
  ASSERT_EQ_INT(r.n_unsatisfied + r.n_front + r.n_dominated, 4);
  iso_pareto_result_free(&r);
  iso_problem_free(p);
}

/* A table: objective 1 maximized, objective 2 minimized. */
static void dominated_table(void)
{
  const double v[7][2] = {
      {1, 1},     /* dominated by 2 (better in 1, equal in 2) */
      {2, 2},     /* dominated by 2 (equal in 1, better in 2) */
      {2, 1},     /* front */
      {0.5, 0.5}, /* front: the smallest objective 2 */
      {2, 1},     /* front: equal to 2, not dominated by it */
      {10, 0},    /* invalid: would dominate all */
      {1.5, 0.75}, /* front */
  };
  const int maximize[2] = {1, 0}, valid[7] = {1, 1, 1, 1, 1, 0, 1};
  const int want[7] = {1, 1, 0, 0, 0, 0, 0};
  int dom[7];
  ASSERT_EQ_INT(iso_pareto_mark_dominated(7, v, maximize, valid, dom), 2);
  for (int i = 0; i < 7; i++)
    ASSERT_EQ_INT(dom[i], want[i]);
  /* Without the validity list the 6th dominates every other point. */
  ASSERT_EQ_INT(iso_pareto_mark_dominated(7, v, maximize, NULL, dom), 6);
  ASSERT_EQ_INT(dom[5], 0);
}

/* Seeded random points, every sense: no front point dominates another,
 * every dominated point has a dominator on the front (dominance is
 * transitive), and the front sorted by objective 1 runs monotone in
 * objective 2 (decreasing when both senses agree, increasing when they
 * differ). */
static void dominated_random_identities(void)
{
  enum { N = 300 };
  static double v[N][2];
  static int dom[N];
  uint64_t s = 0x5eed2385u;
  for (int sense = 0; sense < 4; sense++) {
    int mx[2] = {sense & 1, (sense >> 1) & 1};
    for (int i = 0; i < N; i++) {
      v[i][0] = test_uniform(&s, -2.385, 7.31);
      v[i][1] = test_uniform(&s, 0.173, 4.9);
    }
    iso_pareto_mark_dominated(N, (const double(*)[2])v, mx, NULL, dom);
    size_t nf = 0;
    for (int i = 0; i < N; i++) {
      int has = 0;
      for (int j = 0; j < N; j++) {
        double a0 = mx[0] ? v[j][0] : -v[j][0], b0 = mx[0] ? v[i][0] : -v[i][0];
        double a1 = mx[1] ? v[j][1] : -v[j][1], b1 = mx[1] ? v[i][1] : -v[i][1];
        int jdom = a0 >= b0 && a1 >= b1 && (a0 > b0 || a1 > b1);
        if (!dom[i] && !dom[j] && jdom)
          FAILF("sense %d: front point %d dominates front point %d", sense, j, i);
        has |= jdom && !dom[j];
      }
      if (dom[i] && !has)
        FAILF("sense %d: dominated point %d has no dominator on the front", sense, i);
      nf += !dom[i];
    }
    ASSERT_TRUE(nf >= 1);
    for (int i = 0; i < N; i++)
      for (int j = 0; j < N; j++)
        if (!dom[i] && !dom[j] && v[i][0] < v[j][0]) {
          int agree = mx[0] == mx[1];
          if (agree ? !(v[i][1] > v[j][1]) : !(v[i][1] < v[j][1]))
            FAILF("sense %d: front not monotone between %d and %d", sense, i, j);
        }
  }
}

/* The report's files: each point's best.yaml loads back with both
 * objectives and the point's kz; pareto.csv has a row per point. */
static void report_files_load_back(void)
{
  iso_problem *p = load("[" FREQ ", " DEFL "]");
  iso_pareto_result r;
  ASSERT_EQ_INT(run(p, 3, NULL, &r), ISO_OK);
  char dir[] = "/tmp/isolayout-pareto-test.XXXXXX";
  ASSERT_TRUE(mkdtemp(dir) != NULL);
  char out[sizeof dir + 8];
  snprintf(out, sizeof out, "%s/out", dir);
  iso_outdir *od = NULL;
  ASSERT_EQ_INT(iso_outdir_open(out, 0, &od, NULL, 0), ISO_OK);
  const iso_design *d = iso_problem_design(p);
  iso_pareto_report in = {"pareto_case", p, d, &r, iso_design_settings(d), NULL, NULL};
  ASSERT_EQ_INT(iso_pareto_report_write(od, &in), ISO_OK);
  ASSERT_EQ_INT(iso_outdir_close(od, 1, NULL, 0), ISO_OK);
  for (size_t i = 0; i < r.n_points; i++) {
    char path[sizeof out + 32];
    snprintf(path, sizeof path, "%s/best_%02zu.yaml", out, i + 1);
    iso_problem *b = NULL;
    iso_diag dg;
    ASSERT_EQ_INT(iso_problem_load(path, &b, &dg), ISO_OK);
    if (!b)
      continue;
    const iso_design *bd = iso_problem_design(b);
    ASSERT_EQ_INT(iso_design_objective_count(bd), 2);
    ASSERT_EQ_INT(iso_design_variable(bd, 0)->start == r.point[i].x[0], 1);
    iso_problem_free(b);
  }
  char path[sizeof out + 32];
  snprintf(path, sizeof path, "%s/pareto.csv", out);
  FILE *f = fopen(path, "r");
  ASSERT_TRUE(f != NULL);
  int lines = 0, c;
  while (f && (c = fgetc(f)) != EOF)
    lines += c == '\n';
  if (f)
    fclose(f);
  ASSERT_EQ_INT(lines, 1 + (int)r.n_points);
  char cmd[sizeof dir + 16];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  ASSERT_EQ_INT(system(cmd), 0);
  iso_pareto_result_free(&r);
  iso_problem_free(p);
}

static const test_case cases[] = {
    {"front_closed_form", front_closed_form},
    {"front_frequency_limited", front_frequency_limited},
    {"margin_second_limits_first", margin_second_limits_first},
    {"refuses_bad_requests", refuses_bad_requests},
    {"interrupted_keeps_first", interrupted_keeps_first},
    {"dominated_table", dominated_table},
    {"dominated_random_identities", dominated_random_identities},
    {"report_files_load_back", report_files_load_back},
};

int main(int argc, char **argv)
{
  return test_main(cases, sizeof cases / sizeof cases[0], argc, argv);
}
