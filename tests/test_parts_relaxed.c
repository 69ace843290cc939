/*
 * test_parts_relaxed.c - the relaxed parts search (src/search/discrete.c,
 * docs/optimizer.md "Parts") against brute-force enumeration on seeded
 * random catalogs.
 *
 * Each problem: a box on four mounts, a catalog of six random parts
 * (stiffness log-uniform over a decade, each axis its own factor), three
 * part variables (front left, front right, the rear pair: 216
 * combinations), no continuous variable (so a combination is one
 * evaluation and the answer is a property of the combination alone), two
 * frequency targets taken from the modes of a random reference
 * combination (so that some combination meets them) and the margin
 * objective.  Enumeration (max_combinations 256) searches every
 * combination and so finds the exact best by the rule of "best"; the
 * relaxed path (max_combinations 1) on a budget of 100 evaluations (50
 * for the relaxed search, the rest for at most 50 of the 216 combinations)
 * must never beat it, and is counted when it finds it: at least 24 of the
 * 40 problems (27 measured; the search before the corner starts, the
 * two-step moves and the ring found 12).
 */
#include <stdarg.h>

#include "isolayout.h"
#include "layouts.h"
#include "test.h"

#define NPROB 40
#define NPART 6
#define BUDGET 100

/* The body, the random catalog and the isolators on the parts ref[3]
 * (front left, front right, the rear pair), into text. */
static void head_text(uint64_t *s, char *text, size_t size, double k[NPART][3])
{
  int n = snprintf(text, size,
                   "units: SI\n"
                   "body: {mass: 4.5, inertia: {Jx: 0.021, Jy: 0.032, Jz: 0.038, Jxy: 0.0012}, "
                   "cg: [0.004, -0.003, 0.0]}\n"
                   "damping: {ratio: 0.08}\ncatalog:\n");
  for (int i = 0; i < NPART && n > 0 && (size_t)n < size; i++) {
    double base = 25000 * pow(10, test_uniform(s, 0, 1));
    for (int a = 0; a < 3; a++)
      k[i][a] = base * test_uniform(s, 0.6, 1.6);
    n += snprintf(text + n, size - (size_t)n,
                  "  - {part: P%d, stiffness: [%.6g, %.6g, %.6g], rated_load: 100, "
                  "loss_factor: 0.1}\n",
                  i, k[i][0], k[i][1], k[i][2]);
  }
}

#define ISOLATORS_FMT                                                                 \
  "isolators:\n"                                                                      \
  "  - {name: FL, position: [0.11, 0.07, -0.055], part: P%d}\n"                       \
  "  - {name: FR, position: [0.11, -0.07, -0.055], part: P%d}\n"                      \
  "  - {name: RL, position: [-0.11, 0.07, -0.055], part: P%d}\n"                      \
  "  - {name: RR, position: [-0.11, -0.07, -0.055], part: P%d}\n"

#define DESIGN_FMT                                                                    \
  "design:\n  variables:\n"                                                           \
  "    - {name: fl, parts: [P0, P1, P2, P3, P4, P5], set: [FL]}\n"                    \
  "    - {name: fr, parts: [P0, P1, P2, P3, P4, P5], set: [FR]}\n"                    \
  "    - {name: rear, parts: [P0, P1, P2, P3, P4, P5], set: [RL, RR]}\n"              \
  "  goals:\n"                                                                        \
  "    - target: {mode: 1, hz: %.9g, tolerance: 0.03}\n"                              \
  "    - target: {mode: 6, hz: %.9g, tolerance: 0.03}\n"                              \
  "  objective: {maximize: margin}\n"                                                 \
  "  optimizer: {max_evaluations: %d, max_combinations: %d, max_seconds: 0}\n"

/* Problem number i with max_combinations maxc: its targets are modes 1
 * and 6 of a random reference combination. */
static iso_problem *random_problem(uint64_t seed, int maxc)
{
  uint64_t s = seed;
  char head[4096];
  double k[NPART][3];
  head_text(&s, head, sizeof head, k);
  int ref[3];
  for (int v = 0; v < 3; v++)
    ref[v] = (int)test_uniform(&s, 0, NPART - 1e-9);
  iso_problem *pr = load_fmt("%s" ISOLATORS_FMT, head, ref[0], ref[1], ref[2], ref[2]);
  if (!pr)
    return NULL;
  iso_modal_work *w = iso_modal_work_new();
  iso_modes md;
  iso_status st = iso_modal_solve(w, iso_problem_model(pr), &md);
  iso_modal_work_free(w);
  iso_problem_free(pr);
  ASSERT_EQ_INT(st, ISO_OK);
  if (st != ISO_OK)
    return NULL;
  /* the targets a little off the reference, so that it need not be the best */
  double f1 = md.freq_hz[0] * test_uniform(&s, 0.97, 1.03);
  double f6 = md.freq_hz[5] * test_uniform(&s, 0.97, 1.03);
  return load_fmt("%s" ISOLATORS_FMT DESIGN_FMT, head, 0, 0, 0, 0, f1, f6, BUDGET, maxc);
}

static iso_optimize_options options_for(const iso_problem *p)
{
  iso_optimize_options o;
  memset(&o, 0, sizeof o);
  o.settings = *iso_design_settings(iso_problem_design(p));
  o.settings.max_seconds = 0;
  return o;
}

static void relaxed_against_enumeration(void)
{
  int exact = 0, satisfied = 0, both_satisfied = 0, solved = 0;
  size_t searched = 0;
  for (int i = 0; i < NPROB; i++) {
    uint64_t seed = 0x5eed7a27ULL + 7919ULL * (uint64_t)i;
    iso_problem *pe = random_problem(seed, 256), *pr = random_problem(seed, 1);
    if (!pe || !pr) {
      iso_problem_free(pe);
      iso_problem_free(pr);
      break;
    }
    iso_optimize_options oe = options_for(pe), orl = options_for(pr);
    iso_optimize_result re, rr;
    ASSERT_EQ_INT(iso_optimize(iso_problem_model(pe), iso_problem_design(pe), &oe, &re), ISO_OK);
    ASSERT_EQ_INT(iso_optimize(iso_problem_model(pr), iso_problem_design(pr), &orl, &rr), ISO_OK);
    ASSERT_EQ_INT(re.relaxed, 0);
    ASSERT_EQ_INT(re.combinations_searched, NPART * NPART * NPART);
    ASSERT_EQ_INT(rr.relaxed, 1);
    ASSERT_TRUE(rr.evaluations <= BUDGET);
    /* enumeration is exhaustive: nothing beats it */
    ASSERT_TRUE(!brute_beats(&rr, &re));
    int same = !brute_beats(&re, &rr);
    exact += same;
    satisfied += re.outcome == ISO_OPT_SATISFIED;
    both_satisfied += re.outcome == ISO_OPT_SATISFIED && rr.outcome == ISO_OPT_SATISFIED;
    searched += rr.combinations_searched;
    solved++;
    iso_optimize_result_free(&re);
    iso_optimize_result_free(&rr);
    iso_problem_free(pe);
    iso_problem_free(pr);
  }
  printf("relaxed path: the exact best in %d of %d problems (enumeration satisfied %d, "
         "relaxed satisfied too %d; %.1f combinations searched on average of %d)\n",
         exact, solved, satisfied, both_satisfied, (double)searched / (solved ? solved : 1),
         NPART * NPART * NPART);
  ASSERT_EQ_INT(solved, NPROB);
  /* 12 of 40 with the single descent of one-step moves from the rounded
   * point; 27 with the wider moves, the corner starts and the ring */
  ASSERT_TRUE(exact >= 24);
}

static const test_case cases[] = {
    {"relaxed_against_enumeration", relaxed_against_enumeration},
};

TEST_MAIN(cases)
