/*
 * test_auto_objective.c - auto's objective phase on a decoupling objective
 * (src/search/optimize_objective.c: LN_COBYLA on the epigraph of the
 * smallest share, LN_SBPLX in turn).
 *
 * Known answer: a body with a diagonal mass matrix (CG at the origin, no
 * products of inertia) on four equal isolators at (+-a, +-b, h) with equal
 * kx and ky.  The stiffness matrix couples x with ry and y with rx through
 * sum kx z_i = 4 kx h (and -4 ky h); every other off-diagonal term is 0 by
 * the symmetry.  At h = 0 K is diagonal, so every mode is one DOF alone and
 * every KED share is 1, the largest a share can be; for h != 0 the x-ry
 * and y-rx pairs mix and their shares fall below 1.  So maximizing the
 * smallest share of x, y, rx, ry has its answer 1 at h = 0, whatever the
 * second variable (kz, which moves the z, rx and ry frequencies) is.  The
 * start's kz puts the z mode at 27.5 Hz, below its band [30, 40] Hz
 * (f_z = sqrt(4 kz / m) / 2 pi), so auto's global stage runs first and the
 * seed matters.
 *
 * Every run sets max_seconds 0, so it is reproducible.
 */
#include <math.h>
#include <string.h>

#include "isolayout.h"
#include "test.h"
#include "layouts.h"

static const char *const SYM_TEXT =
    "units: SI\n"
    "body:\n"
    "  mass: 12.5\n"
    "  inertia: {Jx: 0.42, Jy: 0.61, Jz: 0.77}\n"
    "  cg: [0, 0, 0]\n"
    "isolators:\n"
    "  - {name: A, position: [0.21, 0.155, 0.05], stiffness: [41000, 41000, 93000]}\n"
    "  - {name: B, position: [-0.21, 0.155, 0.05], stiffness: [41000, 41000, 93000]}\n"
    "  - {name: C, position: [0.21, -0.155, 0.05], stiffness: [41000, 41000, 93000]}\n"
    "  - {name: D, position: [-0.21, -0.155, 0.05], stiffness: [41000, 41000, 93000]}\n"
    "damping: {ratio: 0.05}\n"
    "design:\n"
    "  variables:\n"
    "    - {name: h, set: [\"*.z\"], bounds: [-0.083, 0.121], start: 0.071}\n"
    "    - {name: kz, set: [\"*.kz\"], bounds: [52000, 151000], start: 93000}\n"
    "  goals:\n"
    "    - band: {modes: all, min_hz: 1, max_hz: 500}\n"
    "    - band: {dof: z, min_hz: 30, max_hz: 40}\n"
    "  objective: {maximize: decoupling, dofs: [x, y, rx, ry]}\n"
    "  optimizer: {algorithm: auto, max_evaluations: 3000, max_seconds: 0, seed: 1}\n";

static int run(const iso_problem *p, unsigned long seed, iso_optimize_result *r)
{
  iso_optimize_options o;
  memset(&o, 0, sizeof o);
  o.settings = *iso_design_settings(iso_problem_design(p));
  o.settings.seed = seed;
  return iso_optimize(iso_problem_model(p), iso_problem_design(p), &o, r) == ISO_OK;
}

/* The smallest share of the modes of x, y, rx, ry in a scoring. */
static double smallest_share(const iso_evaluation *ev)
{
  double v = INFINITY;
  for (int j = 0; j < 6; j++) {
    int k = ev->assignment[j];
    if ((k == 0 || k == 1 || k == 3 || k == 4) && ev->modes.ked[j][k] < v)
      v = ev->modes.ked[j][k];
  }
  return v;
}

/* The answer above: share 1 at h = 0, from a start that fails the z band
 * and where h = 0.071 makes the shares smaller; for three seeds. */
static void decoupling_reaches_the_symmetric_optimum(void)
{
  iso_problem *p = load_text(SYM_TEXT);
  if (!p)
    return;
  for (unsigned long seed = 1; seed <= 3; seed++) {
    iso_optimize_result r;
    ASSERT_TRUE(run(p, seed, &r));
    ASSERT_EQ_INT(r.outcome, ISO_OPT_SATISFIED);
    ASSERT_NEAR(r.objective_value, 1.0, 1e-9);
    ASSERT_NEAR(r.x[0], 0.0, 1e-4); /* 1 - share grows as h^2 */
    ASSERT_TRUE(r.first_feasible_value < 1 - 1e-3); /* the start was not the answer */
    printf("seed %lu: smallest share %.15f at h = %.3g, kz = %.6g, %zu evaluations, %s\n", seed,
           r.objective_value, r.x[0], r.x[1], r.evaluations, r.ending);
    iso_optimize_result_free(&r);
  }
  iso_problem_free(p);
}

/* The reported value is the smallest share of the reported layout, scored
 * again from its x by a fresh objective; it is never worse than the first
 * layout that met the goals, and the goals hold the margin inside. */
static void decoupling_value_is_the_layouts_share(void)
{
  iso_problem *p = load_text(SYM_TEXT);
  if (!p)
    return;
  double margin = iso_design_settings(iso_problem_design(p))->margin;
  for (unsigned long seed = 1; seed <= 5; seed++) {
    iso_optimize_result r;
    ASSERT_TRUE(run(p, seed, &r));
    iso_objective *o = iso_objective_new(iso_problem_model(p), iso_problem_design(p), 0);
    iso_evaluation ev;
    iso_objective_eval(o, r.x, NULL, &ev);
    iso_objective_free(o);
    ASSERT_TRUE(smallest_share(&ev) == r.objective_value);
    ASSERT_TRUE(r.objective_value >= r.first_feasible_value);
    ASSERT_TRUE(ev.goal[0].violation <= -margin && ev.goal[1].violation <= -margin);
    iso_optimize_result_free(&r);
  }
  iso_problem_free(p);
}

/* The same seed gives the same bits; another seed another history. */
static void decoupling_is_deterministic(void)
{
  iso_problem *p = load_text(SYM_TEXT);
  if (!p)
    return;
  iso_optimize_result a, b, c;
  ASSERT_TRUE(run(p, 1, &a));
  ASSERT_TRUE(run(p, 2, &b));
  ASSERT_TRUE(run(p, 1, &c));
  ASSERT_TRUE(a.evaluations == c.evaluations && a.history_length == c.history_length);
  ASSERT_TRUE(memcmp(a.x, c.x, a.n * sizeof *a.x) == 0);
  ASSERT_TRUE(memcmp(&a.objective_value, &c.objective_value, sizeof a.objective_value) == 0);
  ASSERT_TRUE(memcmp(a.history, c.history, a.history_length * sizeof *a.history) == 0);
  size_t n = a.history_length < b.history_length ? a.history_length : b.history_length;
  ASSERT_TRUE(n > 2 && memcmp(a.history, b.history, n * sizeof *a.history) != 0);
  iso_optimize_result_free(&a);
  iso_optimize_result_free(&b);
  iso_optimize_result_free(&c);
  iso_problem_free(p);
}

static const test_case cases[] = {
    {"decoupling_reaches_the_symmetric_optimum", decoupling_reaches_the_symmetric_optimum},
    {"decoupling_value_is_the_layouts_share", decoupling_value_is_the_layouts_share},
    {"decoupling_is_deterministic", decoupling_is_deterministic},
};

TEST_MAIN(cases)
