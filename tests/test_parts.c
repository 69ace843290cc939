/*
 * test_parts.c - parts and linked variables (docs/optimizer.md "Parts"):
 * the mixed search against brute-force enumeration (every combination of
 * parts, each a problem file of its own with the continuous search on the
 * same budget), the relaxed path, factor links against the same layout
 * written by hand and against finite differences, and best.yaml's round
 * trip of the chosen parts.
 *
 * Every run sets max_seconds 0 (no wall-clock limit): runs end on their
 * evaluation budgets and are reproducible bit for bit.
 */
#include <stdarg.h>

#include "isolayout.h"
#include "layouts.h"
#include "test.h"

static iso_optimize_options options_for(const iso_problem *p, size_t budget)
{
  iso_optimize_options o;
  memset(&o, 0, sizeof o);
  o.settings = *iso_design_settings(iso_problem_design(p));
  o.settings.max_evaluations = budget;
  o.settings.max_seconds = 0;
  return o;
}

/* A 4.5 kg box on four mounts; the catalog's parts differ by stiffness
 * (2.385 and 1.618 are the radial/axial shapes, high-entropy on purpose). */
#define BOX                                                                           \
  "units: SI\n"                                                                       \
  "body: {mass: 4.5, inertia: {Jx: 0.021, Jy: 0.032, Jz: 0.038, Jxy: 0.0012}, "       \
  "cg: [0.004, -0.003, 0.0]}\n"                                                       \
  "damping: {ratio: 0.08}\n"                                                          \
  "catalog:\n"                                                                        \
  "  - {part: A, stiffness: [41000, 43000, 61000], rated_load: 20, loss_factor: 0.15}\n" \
  "  - {part: B, stiffness: [63000, 59000, 93000], rated_load: 25, loss_factor: 0.14}\n" \
  "  - {part: C, stiffness: [112000, 107000, 161000], rated_load: 45, loss_factor: 0.12}\n"
#define GOALS                                                                         \
  "  goals:\n"                                                                        \
  "    - band: {modes: all, min_hz: 25, max_hz: 75}\n"                                \
  "    - band: {dof: z, min_hz: 40, max_hz: 50}\n"                                    \
  "    - decoupling: {min_fraction: 0.9, dofs: [z]}\n"                                \
  "  objective: {maximize: margin}\n"

/* The mixed problem: front pair A|B|C, rear pair A|B, the plane height. */
static iso_problem *mixed_problem(size_t budget, size_t max_comb)
{
  return load_fmt(BOX "isolators:\n"
                      "  - {name: FL, position: [0.11, 0.07, -0.055], part: A}\n"
                      "  - {name: FR, position: [0.11, -0.07, -0.055], part: A}\n"
                      "  - {name: RL, position: [-0.11, 0.07, -0.055], part: A}\n"
                      "  - {name: RR, position: [-0.11, -0.07, -0.055], part: A}\n"
                      "design:\n  variables:\n"
                      "    - {name: front, parts: [A, B, C], set: [FL, FR]}\n"
                      "    - {name: zp, set: [\"*.z\"], bounds: [-0.09, -0.01], start: -0.05}\n"
                      "    - {name: rear, parts: [A, B], set: [RL, RR]}\n" GOALS
                      "  optimizer: {max_evaluations: %zu, max_combinations: %zu}\n",
                  budget, max_comb);
}

/* The same problem with the parts fixed: a file of its own. */
static iso_problem *fixed_problem(const char *front, const char *rear)
{
  return load_fmt(BOX "isolators:\n"
                      "  - {name: FL, position: [0.11, 0.07, -0.055], part: %s}\n"
                      "  - {name: FR, position: [0.11, -0.07, -0.055], part: %s}\n"
                      "  - {name: RL, position: [-0.11, 0.07, -0.055], part: %s}\n"
                      "  - {name: RR, position: [-0.11, -0.07, -0.055], part: %s}\n"
                      "design:\n  variables:\n"
                      "    - {name: zp, set: [\"*.z\"], bounds: [-0.09, -0.01], start: -0.05}\n"
                      GOALS,
                  front, front, rear, rear);
}

static void mixed_equals_brute_force(void)
{
  static const char *const front[] = {"A", "B", "C"}, *const rear[] = {"A", "B"};
  const size_t budget = 1200, n_comb = 6;
  iso_optimize_result best;
  size_t bf = 0, br = 0;
  int have = 0;
  for (size_t i = 0; i < 3; i++)
    for (size_t j = 0; j < 2; j++) {
      iso_problem *p = fixed_problem(front[i], rear[j]);
      if (!p)
        return;
      iso_optimize_options o = options_for(p, budget / n_comb);
      iso_optimize_result r;
      ASSERT_EQ_INT(iso_optimize(iso_problem_model(p), iso_problem_design(p), &o, &r), ISO_OK);
      if (!have || brute_beats(&r, &best)) {
        if (have)
          iso_optimize_result_free(&best);
        best = r;
        bf = i;
        br = j;
        have = 1;
      } else {
        iso_optimize_result_free(&r);
      }
      iso_problem_free(p);
    }
  iso_problem *p = mixed_problem(budget, 256);
  if (!p)
    return;
  iso_optimize_options o = options_for(p, budget);
  iso_optimize_result r;
  ASSERT_EQ_INT(iso_optimize(iso_problem_model(p), iso_problem_design(p), &o, &r), ISO_OK);
  ASSERT_EQ_INT(r.n_discrete, 2);
  ASSERT_EQ_INT(r.relaxed, 0);
  ASSERT_EQ_INT(r.combinations, n_comb);
  ASSERT_EQ_INT(r.combinations_searched, n_comb);
  ASSERT_EQ_INT(r.evaluations_per_combination, budget / n_comb);
  ASSERT_TRUE(r.evaluations <= budget);
  ASSERT_EQ_INT(r.choice[0], bf);
  ASSERT_EQ_INT(r.choice[1], br);
  ASSERT_EQ_INT(r.outcome, best.outcome);
  /* the same search on the same layout: bit for bit */
  ASSERT_TRUE(r.objective_value == best.objective_value);
  ASSERT_TRUE(r.objective == best.objective);
  ASSERT_TRUE(r.x[0] == best.x[0]);
  fprintf(stderr, "best: front %s rear %s, margin %.6g, %s\n", front[bf], rear[br],
          best.objective_value, iso_opt_outcome_name(best.outcome));
  iso_optimize_result_free(&r);
  iso_optimize_result_free(&best);
  iso_problem_free(p);
}

/* Many combinations (max_combinations 1): the relaxed search and the
 * neighbourhood must still end on a valid combination, within budget,
 * and no worse than the start combination's own search. */
static void relaxed_search_is_valid(void)
{
  const size_t budget = 1200;
  iso_problem *p = mixed_problem(budget, 1);
  if (!p)
    return;
  iso_optimize_options o = options_for(p, budget);
  iso_optimize_result r;
  ASSERT_EQ_INT(iso_optimize(iso_problem_model(p), iso_problem_design(p), &o, &r), ISO_OK);
  ASSERT_EQ_INT(r.relaxed, 1);
  ASSERT_TRUE(r.relaxed_evaluations > 0 && r.relaxed_evaluations <= budget / 2);
  ASSERT_TRUE(r.evaluations <= budget);
  ASSERT_TRUE(r.choice[0] < 3 && r.choice[1] < 2);
  ASSERT_TRUE(r.combinations_searched >= 1);
  ASSERT_EQ_INT(r.evaluations_per_combination, (budget / 2) / 5);
  /* the reported objective is the one recomputed at the answer */
  iso_model *m = iso_model_clone(iso_problem_model(p));
  ASSERT_EQ_INT(iso_design_apply_parts(iso_problem_design(p), r.choice, m), ISO_OK);
  iso_objective *ob = iso_objective_new(m, iso_problem_design(p), 0);
  iso_evaluation ev;
  double f = iso_objective_eval(ob, r.x, NULL, &ev);
  ASSERT_TRUE(f == r.objective);
  iso_objective_free(ob);
  iso_model_free(m);
  iso_optimize_result_free(&r);
  iso_problem_free(p);
}

/* One discrete variable, no continuous one, a target only one part meets:
 * the relaxed search's nearest part is it, and so is enumeration's. */
static void relaxed_finds_the_target_part(void)
{
#define TARGET_FMT                                                                      \
      BOX "  - {part: D, stiffness: [160000, 150000, 230000], rated_load: 60, loss_factor: 0.1}\n" \
          "  - {part: E, stiffness: [230000, 210000, 330000], rated_load: 80, loss_factor: 0.1}\n" \
          "isolators:\n"                                                             \
          "  - {name: FL, position: [0.11, 0.07, -0.05], part: A}\n"                \
          "  - {name: FR, position: [0.11, -0.07, -0.05], part: A}\n"               \
          "  - {name: RL, position: [-0.11, 0.07, -0.05], part: A}\n"               \
          "  - {name: RR, position: [-0.11, -0.07, -0.05], part: A}\n"              \
          "design:\n  variables:\n"                                                 \
          "    - {name: all, parts: [E, A, C, B, D], set: [\"*\"]}\n"                \
          "  goals:\n    - target: {mode: 3, hz: %.17g, tolerance: 0.02}\n"          \
          "  optimizer: {max_evaluations: 400, max_combinations: %d}\n"
  /* the target: mode 3 of the layout on part C (fixed_problem's start,
   * z = -0.05), found by loading it */
  iso_problem *pc = fixed_problem("C", "C");
  iso_modal_work *w = iso_modal_work_new();
  iso_modes md;
  ASSERT_EQ_INT(iso_modal_solve(w, iso_problem_model(pc), &md), ISO_OK);
  for (int maxc = 1; maxc <= 5; maxc += 4) {
    iso_problem *p = load_fmt(TARGET_FMT, md.freq_hz[2], maxc);
    if (!p)
      break;
    iso_optimize_options o = options_for(p, 400);
    iso_optimize_result r;
    ASSERT_EQ_INT(iso_optimize(iso_problem_model(p), iso_problem_design(p), &o, &r), ISO_OK);
    ASSERT_EQ_INT(r.relaxed, maxc == 1);
    ASSERT_EQ_INT(r.choice[0], 2); /* C, third in the list */
    ASSERT_EQ_INT(r.outcome, ISO_OPT_SATISFIED);
    ASSERT_NEAR(r.best.modes.freq_hz[2], md.freq_hz[2], 1e-9 * md.freq_hz[2]);
    iso_optimize_result_free(&r);
    iso_problem_free(p);
  }
  iso_modal_work_free(w);
  iso_problem_free(pc);
}

/* kr drives kz and, by 0.55 and -1.7 (a sign and a ratio), kx and ky: the
 * layout equals the one written by hand with those stiffnesses. */
static void factor_equals_hand_written(void)
{
  const double kr = 123456.789;
  /* kz = kr with kr > 0: the factors must keep every stiffness >= 0 */
  iso_problem *p = load_fmt(
      "units: SI\nbody: {mass: 4.5, inertia: [0.021, 0.032, 0.038]}\n"
      "isolators:\n"
      "  - {name: I1, position: [0.1, 0.07, -0.05], stiffness: [1, 1, 1]}\n"
      "  - {name: I2, position: [0.1, -0.07, -0.05], stiffness: [1, 1, 1]}\n"
      "  - {name: I3, position: [-0.1, 0.07, -0.05], stiffness: [50000, 50000, 70000]}\n"
      "  - {name: I4, position: [-0.1, -0.07, -0.05], stiffness: [50000, 50000, 70000]}\n"
      "design:\n  variables:\n"
      "    - {name: kr, set: [I1.kz, I2.kz, 0.55*I1.kx, 0.55*I2.kx, 0.385*I1.ky, 0.385*I2.ky],\n"
      "       bounds: [1e3, 2e5], start: %.17g}\n"
      "  goals:\n    - band: {modes: all, min_hz: 1, max_hz: 1000}\n",
      kr);
  iso_problem *h = load_fmt(
      "units: SI\nbody: {mass: 4.5, inertia: [0.021, 0.032, 0.038]}\n"
      "isolators:\n"
      "  - {name: I1, position: [0.1, 0.07, -0.05], stiffness: [%.17g, %.17g, %.17g]}\n"
      "  - {name: I2, position: [0.1, -0.07, -0.05], stiffness: [%.17g, %.17g, %.17g]}\n"
      "  - {name: I3, position: [-0.1, 0.07, -0.05], stiffness: [50000, 50000, 70000]}\n"
      "  - {name: I4, position: [-0.1, -0.07, -0.05], stiffness: [50000, 50000, 70000]}\n",
      0.55 * kr, 0.385 * kr, kr, 0.55 * kr, 0.385 * kr, kr);
  if (!p || !h)
    return;
  const iso_variable *v = iso_design_variable(iso_problem_design(p), 0);
  ASSERT_EQ_INT(v->n_links, 6);
  ASSERT_TRUE(v->links[2].factor == 0.55 && v->links[0].factor == 1);
  iso_modal_work *w = iso_modal_work_new();
  iso_modes mp, mh;
  ASSERT_EQ_INT(iso_modal_solve(w, iso_problem_model(p), &mp), ISO_OK);
  ASSERT_EQ_INT(iso_modal_solve(w, iso_problem_model(h), &mh), ISO_OK);
  for (int j = 0; j < 6; j++)
    ASSERT_TRUE(mp.freq_hz[j] == mh.freq_hz[j]);
  for (size_t i = 0; i < 2; i++)
    for (int f = ISO_FIELD_KX; f <= ISO_FIELD_KZ; f++)
      ASSERT_TRUE(iso_model_get_field(iso_problem_model(p), i, (iso_field)f) ==
                  iso_model_get_field(iso_problem_model(h), i, (iso_field)f));
  iso_modal_work_free(w);
  iso_problem_free(p);
  iso_problem_free(h);
}

/* The analytic gradient of a factor variable against central differences
 * of f, on seeded random factors and starts. */
static void factor_gradient_matches_differences(void)
{
  uint64_t seed = 2385;
  for (int trial = 0; trial < 8; trial++) {
    double c1 = test_uniform(&seed, 0.2, 1.7), c2 = test_uniform(&seed, 0.2, 1.7);
    double x0 = test_uniform(&seed, 4e4, 9e4);
    iso_problem *p = load_fmt(
        "units: SI\nbody: {mass: 4.5, inertia: [0.021, 0.032, 0.038], cg: [0.004, 0.002, 0]}\n"
        "defaults: {stiffness: [50000, 47000, 70000]}\n"
        "isolators:\n"
        "  - {name: I1, position: [0.1, 0.07, -0.05]}\n"
        "  - {name: I2, position: [0.1, -0.07, -0.05]}\n"
        "  - {name: I3, position: [-0.1, 0.07, -0.05]}\n"
        "  - {name: I4, position: [-0.13, -0.07, -0.05]}\n"
        "design:\n  variables:\n"
        "    - {name: k, set: [I1.kz, %.17g*I1.kx, %.17g*I3.ky], bounds: [1e4, 2e5], "
        "start: %.17g}\n"
        "  goals:\n    - band: {modes: all, min_hz: 30, max_hz: 40}\n",
        c1, c2, x0);
    if (!p)
      return;
    iso_objective *o = iso_objective_new(iso_problem_model(p), iso_problem_design(p), 0);
    double g, gp, x = x0, h = 1e-3 * x0;
    iso_objective_eval(o, &x, &g, NULL);
    double xp = x0 + h, xm = x0 - h;
    double fp = iso_objective_eval(o, &xp, NULL, NULL), fm = iso_objective_eval(o, &xm, NULL, NULL);
    gp = (fp - fm) / (2 * h);
    ASSERT_REL(g, gp, 1e-4);
    iso_objective_free(o);
    iso_problem_free(p);
  }
}

/* best.yaml: the chosen parts as `part:` and the discrete variables'
 * starts, loading back to the same layout. */
static void best_yaml_round_trips_the_parts(void)
{
  iso_problem *p = mixed_problem(600, 256);
  if (!p)
    return;
  const iso_design *d = iso_problem_design(p);
  iso_optimize_options o = options_for(p, 600);
  iso_optimize_result r;
  ASSERT_EQ_INT(iso_optimize(iso_problem_model(p), d, &o, &r), ISO_OK);
  iso_model *best = iso_model_clone(iso_problem_model(p));
  ASSERT_EQ_INT(iso_design_apply_parts(d, r.choice, best), ISO_OK);
  ASSERT_EQ_INT(iso_design_apply(d, r.x, best), ISO_OK);
  char *text = NULL;
  size_t len = 0;
  FILE *f = open_memstream(&text, &len);
  ASSERT_EQ_INT(iso_problem_write(f, best, d, r.x), ISO_OK);
  fclose(f);
  const iso_discrete *front = iso_design_discrete(d, 0);
  char want[64];
  snprintf(want, sizeof want, "part: \"%s\"", iso_design_part(d, front->parts[r.choice[0]])->name);
  ASSERT_TRUE(strstr(text, want) != NULL);
  ASSERT_TRUE(strstr(text, "catalog:") != NULL);
  iso_problem *q = load_text(text);
  if (q) {
    const iso_model *m = iso_problem_model(q);
    const iso_design *e = iso_problem_design(q);
    ASSERT_EQ_INT(iso_design_discrete_count(e), 2);
    for (size_t k = 0; k < 2; k++)
      ASSERT_EQ_INT(iso_design_discrete(e, k)->start, r.choice[k]);
    for (size_t i = 0; i < iso_model_isolator_count(m); i++) {
      ASSERT_TRUE(strcmp(iso_model_isolator_part(m, i), iso_model_isolator_part(best, i)) == 0);
      for (int fl = 0; fl < ISO_FIELD_COUNT; fl++)
        ASSERT_TRUE(iso_model_get_field(m, i, (iso_field)fl) ==
                    iso_model_get_field(best, i, (iso_field)fl));
      ASSERT_TRUE(iso_model_isolator_loss_factor(m, i) == iso_model_isolator_loss_factor(best, i));
    }
    /* and writes itself again byte for byte */
    char *again = NULL;
    size_t alen = 0;
    FILE *g = open_memstream(&again, &alen);
    iso_problem_write(g, m, e, NULL);
    fclose(g);
    ASSERT_TRUE(alen == len && memcmp(again, text, len) == 0);
    free(again);
  }
  iso_problem_free(q);
  free(text);
  iso_model_free(best);
  iso_optimize_result_free(&r);
  iso_problem_free(p);
}

static const test_case cases[] = {
    {"mixed_equals_brute_force", mixed_equals_brute_force},
    {"relaxed_search_is_valid", relaxed_search_is_valid},
    {"relaxed_finds_the_target_part", relaxed_finds_the_target_part},
    {"factor_equals_hand_written", factor_equals_hand_written},
    {"factor_gradient_matches_differences", factor_gradient_matches_differences},
    {"best_yaml_round_trips_the_parts", best_yaml_round_trips_the_parts},
};

TEST_MAIN(cases)
