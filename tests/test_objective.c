/*
 * test_objective.c - the goal penalties, the mode -> DOF assignment and the
 * analytic gradients of src/search/objective.c (formulas in
 * include/isolayout/objective.h).
 *
 * Every expected value here is computed independently in the test from the
 * modal solution of the same layout (iso_modal_solve on a clone of the
 * problem's model with the design applied) and the formulas of the header:
 *   band        per selected mode: g = max(ln(min_hz/f), ln(f/max_hz))
 *   target      g = max(ln(f / (hz (1 + tol))), ln(hz (1 - tol) / f))
 *   decoupling  per selected mode: g = min_fraction - KED share of its DOF
 *   separation  per consecutive pair: g = ln(min_ratio) - ln(f_{j+1}/f_j)
 *   penalty = weight * sum max(0, g)^2, f = sum penalties (hard goals times
 *   ISO_HARD_WEIGHT unless hard_as_constraints), constraint = max g.
 * The assignment is checked against brute force over the 720 permutations.
 */
#include <stdarg.h>

#include "isolayout.h"
#include "test.h"
#include "layouts.h"

/* ---- small helpers -------------------------------------------------------- */

typedef struct sbuf {
  char *s;
  size_t n, cap;
} sbuf;

static void sb_printf(sbuf *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void sb_printf(sbuf *b, const char *fmt, ...)
{
  va_list ap;
  for (;;) {
    size_t room = b->cap - b->n;
    va_start(ap, fmt);
    int k = b->s ? vsnprintf(b->s + b->n, room, fmt, ap) : -1;
    va_end(ap);
    if (k >= 0 && (size_t)k < room) {
      b->n += (size_t)k;
      return;
    }
    size_t cap = b->cap ? 2 * b->cap : 4096;
    while (k >= 0 && cap - b->n <= (size_t)k)
      cap *= 2;
    char *p = realloc(b->s, cap);
    if (!p) {
      fprintf(stderr, "out of memory\n");
      exit(3);
    }
    b->s = p;
    b->cap = cap;
  }
}

static void sb_free(sbuf *b)
{
  free(b->s);
  memset(b, 0, sizeof *b);
}

static double floor_hz(double f) { return f > ISO_FREQ_FLOOR_HZ ? f : ISO_FREQ_FLOOR_HZ; }

/* Solves the model of problem p with the design applied at x. */
static int solve_at(const iso_problem *p, const double *x, iso_modes *md)
{
  iso_model *m = iso_model_clone(iso_problem_model(p));
  iso_modal_work *w = iso_modal_work_new();
  int ok = m && w && iso_design_apply(iso_problem_design(p), x, m) == ISO_OK &&
           iso_modal_solve(w, m, md) == ISO_OK;
  iso_modal_work_free(w);
  iso_model_free(m);
  if (!ok)
    FAILF("modal solve of the reference failed");
  return ok;
}

static void start_point(const iso_design *d, double *x)
{
  for (size_t i = 0; i < iso_design_variable_count(d); i++)
    x[i] = iso_design_variable(d, i)->start;
}

/* ---- the assignment, by brute force ----------------------------------------- */

static int perms[720][6];

static void make_perms(void)
{
  static int done;
  if (done)
    return;
  int a[6] = {0, 1, 2, 3, 4, 5}, n = 0;
  /* Heap's algorithm, iterative. */
  int c[6] = {0, 0, 0, 0, 0, 0};
  memcpy(perms[n++], a, sizeof a);
  int i = 0;
  while (i < 6) {
    if (c[i] < i) {
      int j = i % 2 == 0 ? 0 : c[i];
      int t = a[j];
      a[j] = a[i];
      a[i] = t;
      memcpy(perms[n++], a, sizeof a);
      c[i]++;
      i = 0;
    } else {
      c[i] = 0;
      i++;
    }
  }
  done = n == 720;
  if (!done)
    FAILF("made %d permutations", n);
}

/* The best total and one best permutation. */
static double brute_assign(const double ked[6][6], int best[6], int *n_best)
{
  make_perms();
  double top = -INFINITY;
  int count = 0;
  for (int p = 0; p < 720; p++) {
    double s = 0;
    for (int j = 0; j < 6; j++)
      s += ked[j][perms[p][j]];
    if (s > top + 1e-12) {
      top = s;
      count = 1;
      memcpy(best, perms[p], sizeof perms[p]);
    } else if (s >= top - 1e-12) {
      count++;
    }
  }
  if (n_best)
    *n_best = count;
  return top;
}

static int is_permutation(const int a[6])
{
  int seen = 0;
  for (int j = 0; j < 6; j++) {
    if (a[j] < 0 || a[j] > 5 || (seen >> a[j]) & 1)
      return 0;
    seen |= 1 << a[j];
  }
  return 1;
}

static double total(const double ked[6][6], const int a[6])
{
  double s = 0;
  for (int j = 0; j < 6; j++)
    s += ked[j][a[j]];
  return s;
}

static void test_assign_brute_force(void)
{
  uint64_t rng = 20240601;
  int checked = 0;
  for (int t = 0; t < 600; t++) {
    double ked[6][6];
    int style = t % 4;
    for (int j = 0; j < 6; j++) {
      double sum = 0;
      for (int k = 0; k < 6; k++) {
        double v = test_uniform(&rng, 0, 1);
        if (style == 1)
          v = v * v * v * v; /* peaked rows */
        else if (style == 2 && k != (int)(test_rng_next(&rng) % 6))
          v *= 0.05; /* mostly one DOF, often shared by several modes */
        else if (style == 3)
          v = floor(v * 4) / 4; /* many ties */
        ked[j][k] = v;
        sum += v;
      }
      if (sum == 0) {
        ked[j][0] = sum = 1;
      }
      for (int k = 0; k < 6; k++)
        ked[j][k] /= sum;
    }
    int got[6], want[6];
    iso_assign_modes(ked, got);
    double best = brute_assign(ked, want, NULL);
    if (!is_permutation(got)) {
      FAILF("matrix %d: the assignment %d %d %d %d %d %d is not one-to-one", t, got[0],
            got[1], got[2], got[3], got[4], got[5]);
      continue;
    }
    ASSERT_NEAR(total(ked, got), best, 1e-12);
    checked++;
  }
  ASSERT_EQ_INT(checked, 600);
}

/* Rows whose largest shares are strictly largest and in distinct DOFs
 * (a permuted near-diagonal KED, as decoupled layouts have): the
 * assignment is the rows' own maxima, the brute-force optimum, which is
 * the only one. */
static void test_assign_distinct_row_maxima(void)
{
  uint64_t rng = 77031;
  for (int t = 0; t < 300; t++) {
    int perm[6] = {0, 1, 2, 3, 4, 5};
    for (int k = 5; k > 0; k--) {
      int j = (int)(test_rng_next(&rng) % (uint64_t)(k + 1)), x = perm[k];
      perm[k] = perm[j];
      perm[j] = x;
    }
    double ked[6][6];
    for (int j = 0; j < 6; j++) {
      double sum = 0;
      for (int k = 0; k < 6; k++) {
        /* the mode's own DOF 0.3-1, the others below 0.3 / 5 each */
        double v = k == perm[j] ? test_uniform(&rng, 0.3, 1) : test_uniform(&rng, 0, 0.059);
        ked[j][k] = v;
        sum += v;
      }
      for (int k = 0; k < 6; k++)
        ked[j][k] /= sum;
    }
    int got[6], want[6] = {-1, -1, -1, -1, -1, -1}, n_best = 0;
    iso_assign_modes(ked, got);
    brute_assign(ked, want, &n_best);
    ASSERT_EQ_INT(n_best, 1);
    for (int j = 0; j < 6; j++) {
      ASSERT_EQ_INT(got[j], perm[j]);
      ASSERT_EQ_INT(want[j], perm[j]);
    }
  }
}

static void test_assign_shared_dominant(void)
{
  /* Modes 1 and 2 are both dominated by x; the best one-to-one answer gives
   * x to mode 2 (0.7) and y to mode 1 (0.4): 1.1 > 0.6 + 0.3. */
  const double ked[6][6] = {{0.6, 0.4, 0, 0, 0, 0}, {0.7, 0.3, 0, 0, 0, 0},
                            {0, 0, 1, 0, 0, 0},     {0, 0, 0, 1, 0, 0},
                            {0, 0, 0, 0, 1, 0},     {0, 0, 0, 0, 0, 1}};
  int a[6];
  iso_assign_modes(ked, a);
  ASSERT_TRUE(is_permutation(a));
  ASSERT_EQ_INT(a[0], ISO_DOF_Y);
  ASSERT_EQ_INT(a[1], ISO_DOF_X);
  for (int j = 2; j < 6; j++)
    ASSERT_EQ_INT(a[j], j);
  ASSERT_NEAR(total(ked, a), 5.1, 1e-15);

  /* Three modes on one DOF, and a DOF nobody wants. */
  const double k2[6][6] = {{0.5, 0.2, 0.3, 0, 0, 0}, {0.9, 0.05, 0.05, 0, 0, 0},
                           {0.8, 0.2, 0, 0, 0, 0},   {0, 0, 0, 0.5, 0.5, 0},
                           {0, 0, 0, 0.5, 0.5, 0},   {0.2, 0.2, 0.2, 0.2, 0.2, 0}};
  int want[6];
  double best = brute_assign(k2, want, NULL);
  iso_assign_modes(k2, a);
  ASSERT_TRUE(is_permutation(a));
  ASSERT_NEAR(total(k2, a), best, 1e-15);
  ASSERT_EQ_INT(a[1], ISO_DOF_X); /* 0.9 */
  /* rz is nobody's: some mode gets it at 0 (two optima tie at 2.4). */
  ASSERT_NEAR(best, 2.4, 1e-15);

  /* On a real layout: a symmetric mount whose two lowest modes share x. */
  double ked3[6][6];
  memset(ked3, 0, sizeof ked3);
  ked3[0][ISO_DOF_X] = 0.55, ked3[0][ISO_DOF_RZ] = 0.45;
  ked3[1][ISO_DOF_X] = 0.52, ked3[1][ISO_DOF_RZ] = 0.48;
  ked3[2][ISO_DOF_Y] = 1;
  ked3[3][ISO_DOF_Z] = 0.7, ked3[3][ISO_DOF_RX] = 0.3;
  ked3[4][ISO_DOF_Z] = 0.3, ked3[4][ISO_DOF_RX] = 0.7;
  ked3[5][ISO_DOF_RY] = 1;
  iso_assign_modes(ked3, a);
  ASSERT_TRUE(is_permutation(a));
  best = brute_assign(ked3, want, NULL);
  ASSERT_NEAR(total(ked3, a), best, 1e-15);
  ASSERT_EQ_INT(a[0], ISO_DOF_X);
  ASSERT_EQ_INT(a[1], ISO_DOF_RZ);
  ASSERT_EQ_INT(a[3], ISO_DOF_Z);
  ASSERT_EQ_INT(a[4], ISO_DOF_RX);
}

/* ---- reference scoring ------------------------------------------------------ */

typedef struct ref_goal {
  double item[6];
  int n;
  double violation, penalty; /* penalty = weight * sum max(0,g)^2 */
  int satisfied;
} ref_goal;

static void ref_score(const iso_goal *g, const iso_modes *md, const int assign[6], ref_goal *r)
{
  memset(r, 0, sizeof *r);
  switch (g->kind) {
  case ISO_GOAL_BAND:
    for (int j = 0; j < 6; j++) {
      int sel = g->dof >= 0 ? assign[j] == g->dof : (int)((g->modes >> j) & 1u);
      if (!sel)
        continue;
      double f = floor_hz(md->freq_hz[j]);
      double lo = g->min_hz > 0 ? log(g->min_hz / f) : -INFINITY;
      double hi = log(f / g->max_hz);
      r->item[r->n++] = lo > hi ? lo : hi;
    }
    break;
  case ISO_GOAL_TARGET:
  {
    double lf = log(floor_hz(md->freq_hz[g->mode]));
    double above = lf - log(g->hz * (1 + g->tolerance)), below = log(g->hz * (1 - g->tolerance)) - lf;
    r->item[r->n++] = above > below ? above : below;
  }
    break;
  case ISO_GOAL_DECOUPLING:
    for (int j = 0; j < 6; j++)
      if ((g->dofs >> assign[j]) & 1u)
        r->item[r->n++] = g->min_fraction - md->ked[j][assign[j]];
    break;
  case ISO_GOAL_SEPARATION:
    for (int j = 0; j + 1 < 6; j++)
      r->item[r->n++] =
          log(g->min_ratio) - log(floor_hz(md->freq_hz[j + 1]) / floor_hz(md->freq_hz[j]));
    break;
  default:
    FAILF("goal kind %d", (int)g->kind);
  }
  r->violation = -INFINITY;
  double s = 0;
  for (int i = 0; i < r->n; i++) {
    if (r->item[i] > 0)
      s += r->item[i] * r->item[i];
    if (r->item[i] > r->violation)
      r->violation = r->item[i];
  }
  r->penalty = g->weight * s;
  r->satisfied = r->violation <= 0;
}

/* Reference scoring of every goal of p at x; returns the objective. */
static double ref_objective(const iso_problem *p, const double *x, int hac, ref_goal *rg,
                            iso_modes *md_out, int assign_out[6])
{
  const iso_design *d = iso_problem_design(p);
  iso_modes md;
  int assign[6] = {0, 1, 2, 3, 4, 5};
  if (!solve_at(p, x, &md))
    return NAN;
  brute_assign(md.ked, assign, NULL);
  double f = 0;
  for (size_t i = 0; i < iso_design_goal_count(d); i++) {
    const iso_goal *g = iso_design_goal(d, i);
    ref_score(g, &md, assign, &rg[i]);
    if (g->hard && hac)
      continue;
    f += rg[i].penalty * (g->hard ? ISO_HARD_WEIGHT : 1.0);
  }
  if (md_out)
    *md_out = md;
  if (assign_out)
    memcpy(assign_out, assign, sizeof assign);
  return f;
}

/* Scores p at its start point with iso_objective_eval and compares every
 * goal and the sum with the reference.  OUT: *ev. */
static void compare_at_start(const iso_problem *p, int hac, iso_evaluation *ev)
{
  const iso_design *d = iso_problem_design(p);
  size_t n = iso_design_variable_count(d), ng = iso_design_goal_count(d);
  double x[16];
  start_point(d, x);
  ref_goal rg[ISO_MAX_GOALS];
  iso_modes md;
  int assign[6] = {0, 1, 2, 3, 4, 5};
  double want = ref_objective(p, x, hac, rg, &md, assign);
  iso_objective *o = iso_objective_new(iso_problem_model(p), d, hac);
  ASSERT_TRUE(o != NULL);
  if (!o)
    return;
  ASSERT_EQ_INT(iso_objective_dimension(o), n);
  double got = iso_objective_eval(o, x, NULL, ev);
  ASSERT_EQ_INT(ev->status, ISO_OK);
  ASSERT_EQ_INT(ev->n_goals, ng);
  ASSERT_TRUE(isfinite(got));
  ASSERT_NEAR(got, want, 1e-12 * fabs(want) + 1e-300);
  ASSERT_NEAR(ev->objective, got, 0);
  for (int j = 0; j < 6; j++)
    ASSERT_NEAR(ev->modes.freq_hz[j], md.freq_hz[j], 1e-12 * md.freq_hz[j]);
  size_t sat = 0;
  for (size_t i = 0; i < ng; i++) {
    const iso_goal *g = iso_design_goal(d, i);
    const iso_goal_result *r = &ev->goal[i];
    ASSERT_NEAR(r->penalty, rg[i].penalty, 1e-12 * rg[i].penalty + 1e-300);
    ASSERT_NEAR(r->violation, rg[i].violation, 1e-12 * (1 + fabs(rg[i].violation)));
    ASSERT_EQ_INT(r->satisfied, rg[i].satisfied);
    if (g->kind == ISO_GOAL_DECOUPLING || (g->kind == ISO_GOAL_BAND && g->dof >= 0))
      for (int j = 0; j < 6; j++)
        ASSERT_EQ_INT(ev->assignment[j], assign[j]);
    sat += (size_t)rg[i].satisfied;
    if (hac && g->hard) {
      double c = iso_objective_constraint(o, i, x, NULL);
      ASSERT_NEAR(c, rg[i].violation, 1e-12 * (1 + fabs(rg[i].violation)));
      ASSERT_TRUE((c <= 0) == rg[i].satisfied);
    }
  }
  ASSERT_EQ_INT(ev->n_satisfied, sat);
  iso_objective_free(o);
}

/* ---- the fixed layout the goal cases use ------------------------------------ */

static const char *const layout_text =
    "units: in-lbf\n"
    "gravity: 386.089\n"
    "body:\n"
    "  mass: 35\n"
    "  inertia: {Jx: 804, Jy: 1213, Jz: 1035, Jxy: 20, Jxz: -15, Jyz: 10}\n"
    "  cg: [0.3, 0.5, -0.2]\n"
    "isolators:\n"
    "  - {name: A, position: [5.0, -3.9, -5.3], stiffness: [1200, 1600, 1000], rotation: [0, 0, 10]}\n"
    "  - {name: B, position: [5.5, -4.1, 5.0], stiffness: [1500, 1400, 1300], rotation: [5, 0, 0]}\n"
    "  - {name: C, position: [-4.5, -3.5, 5.5], stiffness: [900, 2000, 1100]}\n"
    "  - {name: D, position: [-5.2, -4.0, -4.8], stiffness: [1300, 1700, 1250], rotation: [0, 15, 0]}\n";

/* The layout's modes (the design leaves it as it is at the start). */
static void layout_modes(iso_modes *md, int assign[6])
{
  iso_problem *p = load_text(layout_text);
  memset(md, 0, sizeof *md);
  if (!p)
    return;
  iso_modal_work *w = iso_modal_work_new();
  ASSERT_EQ_INT(iso_modal_solve(w, iso_problem_model(p), md), ISO_OK);
  brute_assign(md->ked, assign, NULL);
  iso_modal_work_free(w);
  iso_problem_free(p);
}

/* The layout with a one-variable design (A.kx at its own value) and goals. */
static iso_problem *with_goals(const char *goals)
{
  sbuf b = {0};
  sb_printf(&b, "%sdesign:\n  variables:\n    - {name: k, set: [A.kx], bounds: [100, 5000]}\n"
                "  goals:\n%s",
            layout_text, goals);
  iso_problem *p = load_text(b.s);
  sb_free(&b);
  return p;
}

/* Loads, compares with the reference, and checks which goals are met. */
static void run_goals(const char *goals, int hac, const char *sat_pattern)
{
  iso_problem *p = with_goals(goals);
  if (!p)
    return;
  iso_evaluation ev;
  compare_at_start(p, hac, &ev);
  size_t ng = iso_design_goal_count(iso_problem_design(p));
  ASSERT_EQ_INT(ng, strlen(sat_pattern));
  for (size_t i = 0; i < ng && sat_pattern[i]; i++) {
    int want = sat_pattern[i] == 'S';
    if (ev.goal[i].satisfied != want)
      FAILF("goal %zu: satisfied %d, expected %d\n%s", i + 1, ev.goal[i].satisfied, want,
            goals);
    if (want && ev.goal[i].penalty != 0)
      FAILF("goal %zu is met but has penalty %g", i + 1, ev.goal[i].penalty);
    if (!want && !(ev.goal[i].penalty > 0))
      FAILF("goal %zu is unmet but has penalty %g", i + 1, ev.goal[i].penalty);
    if (want != (ev.goal[i].violation <= 0))
      FAILF("goal %zu: violation %g and satisfied %d disagree", i + 1, ev.goal[i].violation,
            ev.goal[i].satisfied);
  }
  iso_problem_free(p);
}

static double fmin6(const double *f, unsigned mask)
{
  double v = INFINITY;
  for (int j = 0; j < 6; j++)
    if ((mask >> j) & 1u && f[j] < v)
      v = f[j];
  return v;
}

static double fmax6(const double *f, unsigned mask)
{
  double v = -INFINITY;
  for (int j = 0; j < 6; j++)
    if ((mask >> j) & 1u && f[j] > v)
      v = f[j];
  return v;
}

static void test_goal_band_all(void)
{
  iso_modes md;
  int a[6];
  layout_modes(&md, a);
  const double *f = md.freq_hz;
  double lo = fmin6(f, 0x3f), hi = fmax6(f, 0x3f);
  sbuf b = {0};
  /* met; all above; all below; straddling (items on both sides); min_hz 0 */
  sb_printf(&b, "    - band: {modes: all, min_hz: %.17g, max_hz: %.17g}\n", lo * 0.99, hi * 1.01);
  sb_printf(&b, "    - band: {modes: all, min_hz: %.17g, max_hz: %.17g}\n", hi * 1.1, hi * 2);
  sb_printf(&b, "    - band: {modes: all, min_hz: %.17g, max_hz: %.17g}\n", lo * 0.2, lo * 0.8);
  sb_printf(&b, "    - band: {modes: all, min_hz: %.17g, max_hz: %.17g}\n", f[1] * 1.01,
            f[4] * 0.99);
  sb_printf(&b, "    - band: {modes: all, min_hz: 0, max_hz: %.17g}\n", f[3]);
  run_goals(b.s, 0, "SUUUU");

  /* The documented formula, spelled out for the straddling band. */
  iso_problem *p = with_goals(b.s);
  if (p) {
    iso_evaluation ev;
    compare_at_start(p, 0, &ev);
    double lmin = f[1] * 1.01, lmax = f[4] * 0.99, s = 0;
    for (int j = 0; j < 6; j++) {
      double g1 = log(lmin / f[j]), g2 = log(f[j] / lmax), g = g1 > g2 ? g1 : g2;
      s += g > 0 ? g * g : 0;
    }
    ASSERT_REL(ev.goal[3].penalty, s, 1e-12);
    ASSERT_REL(ev.goal[3].violation, log(lmin / f[0]) > log(f[5] / lmax) ? log(lmin / f[0])
                                                                          : log(f[5] / lmax),
               1e-12);
    /* value/margin: the worst-placed frequency and its signed distance. */
    ASSERT_TRUE(ev.goal[0].margin > 0);
    ASSERT_TRUE(ev.goal[1].margin < 0);
    iso_problem_free(p);
  }
  sb_free(&b);
}

static void test_goal_band_list(void)
{
  iso_modes md;
  int a[6];
  layout_modes(&md, a);
  const double *f = md.freq_hz;
  sbuf b = {0};
  /* modes [2, 3] inside [f2, f3] (edges inclusive); [1] below; [5, 6] above
   * a band holding only mode 4; [4] alone met although others are outside */
  sb_printf(&b, "    - band: {modes: [2, 3], min_hz: %.17g, max_hz: %.17g}\n", f[1], f[2]);
  sb_printf(&b, "    - band: {modes: [1], min_hz: %.17g, max_hz: %.17g}\n", f[0] * 1.5, f[0] * 3);
  sb_printf(&b, "    - band: {modes: [6, 5], min_hz: %.17g, max_hz: %.17g}\n", f[3] * 0.999,
            f[3] * 1.001);
  sb_printf(&b, "    - band: {modes: [4], min_hz: %.17g, max_hz: %.17g}\n", f[3] * 0.999,
            f[3] * 1.001);
  sb_printf(&b, "    - band: {modes: [1, 6], min_hz: %.17g, max_hz: %.17g}\n", f[1], f[4]);
  run_goals(b.s, 0, "SUUSU");
  iso_problem *p = with_goals(b.s);
  if (p) {
    const iso_design *d = iso_problem_design(p);
    ASSERT_EQ_INT(iso_design_goal(d, 0)->modes, 0x06u);
    ASSERT_EQ_INT(iso_design_goal(d, 2)->modes, 0x30u);
    ASSERT_EQ_INT(iso_design_goal(d, 4)->modes, 0x21u);
    iso_evaluation ev;
    compare_at_start(p, 0, &ev);
    double g1 = log(f[1] / f[0]), g6 = log(f[5] / f[4]);
    ASSERT_REL(ev.goal[4].penalty, g1 * g1 + g6 * g6, 1e-12);
    iso_problem_free(p);
  }
  sb_free(&b);
}

static void test_goal_band_dof(void)
{
  iso_modes md;
  int a[6];
  layout_modes(&md, a);
  const double *f = md.freq_hz;
  int jy = -1, jrz = -1;
  for (int j = 0; j < 6; j++) {
    if (a[j] == ISO_DOF_Y)
      jy = j;
    if (a[j] == ISO_DOF_RZ)
      jrz = j;
  }
  ASSERT_TRUE(jy >= 0 && jrz >= 0);
  if (jy < 0 || jrz < 0)
    return;
  sbuf b = {0};
  /* y's mode in a narrow band: met; rz's mode below that band: unmet */
  sb_printf(&b, "    - band: {dof: y, min_hz: %.17g, max_hz: %.17g}\n", f[jy] * 0.999,
            f[jy] * 1.001);
  sb_printf(&b, "    - band: {dof: rz, min_hz: %.17g, max_hz: %.17g}\n", f[jrz] * 1.2,
            f[jrz] * 1.5);
  sb_printf(&b, "    - band: {dof: y, min_hz: %.17g, max_hz: %.17g}\n", f[jy] * 0.5,
            f[jy] * 0.9);
  run_goals(b.s, 0, "SUU");
  iso_problem *p = with_goals(b.s);
  if (p) {
    iso_evaluation ev;
    compare_at_start(p, 0, &ev);
    double g = log(f[jrz] * 1.2 / f[jrz]);
    ASSERT_REL(ev.goal[1].penalty, g * g, 1e-12);
    g = log(f[jy] / (f[jy] * 0.9));
    ASSERT_REL(ev.goal[2].penalty, g * g, 1e-12);
    ASSERT_EQ_INT(iso_design_goal(iso_problem_design(p), 0)->dof, ISO_DOF_Y);
    iso_problem_free(p);
  }
  sb_free(&b);
}

static void test_goal_target(void)
{
  iso_modes md;
  int a[6];
  layout_modes(&md, a);
  const double *f = md.freq_hz;
  sbuf b = {0};
  /* inside the tolerance (above, below, exact with tolerance 0), outside
   * above and below, and outside with the default tolerance 0.01 */
  sb_printf(&b, "    - target: {mode: 1, hz: %.17g, tolerance: 0.01}\n", f[0] * 1.005);
  sb_printf(&b, "    - target: {mode: 2, hz: %.17g, tolerance: 0.05}\n", f[1] / 1.04);
  sb_printf(&b, "    - target: {mode: 3, hz: %.17g, tolerance: 0}\n", f[2]);
  sb_printf(&b, "    - target: {mode: 4, hz: %.17g, tolerance: 0.05}\n", f[3] * 1.2);
  sb_printf(&b, "    - target: {mode: 5, hz: %.17g, tolerance: 0.1}\n", f[4] / 1.3);
  sb_printf(&b, "    - target: {mode: 6, hz: %.17g}\n", f[5] * 1.02);
  run_goals(b.s, 0, "SSSUUU");
  iso_problem *p = with_goals(b.s);
  if (p) {
    iso_evaluation ev;
    compare_at_start(p, 0, &ev);
    const double hz[6] = {f[0] * 1.005, f[1] / 1.04, f[2], f[3] * 1.2, f[4] / 1.3, f[5] * 1.02};
    const double tol[6] = {0.01, 0.05, 0, 0.05, 0.1, 0.01};
    for (int i = 0; i < 6; i++) {
      double above = log(f[i] / (hz[i] * (1 + tol[i]))), below = log(hz[i] * (1 - tol[i]) / f[i]);
      double g = above > below ? above : below;
      double pen = g > 0 ? g * g : 0;
      ASSERT_NEAR(ev.goal[i].penalty, pen, 1e-12 * pen);
      ASSERT_NEAR(ev.goal[i].value, f[i], 1e-12 * f[i]);
      ASSERT_NEAR(ev.goal[i].margin, tol[i] - fabs(f[i] / hz[i] - 1), 1e-12);
    }
    ASSERT_NEAR(iso_design_goal(iso_problem_design(p), 5)->tolerance, 0.01, 0);
    iso_problem_free(p);
  }
  sb_free(&b);
}

static void test_goal_decoupling(void)
{
  iso_modes md;
  int a[6];
  layout_modes(&md, a);
  double smin = INFINITY;
  for (int j = 0; j < 6; j++)
    if (md.ked[j][a[j]] < smin)
      smin = md.ked[j][a[j]];
  ASSERT_TRUE(smin < 0.99); /* the layout is coupled */
  sbuf b = {0};
  sb_printf(&b, "    - decoupling: {min_fraction: %.17g}\n", smin * 0.99);
  sb_printf(&b, "    - decoupling: {min_fraction: %.17g}\n", smin + 0.5 * (1 - smin));
  sb_printf(&b, "    - decoupling: {min_fraction: 1}\n");
  run_goals(b.s, 0, "SUU");
  iso_problem *p = with_goals(b.s);
  if (p) {
    iso_evaluation ev;
    compare_at_start(p, 0, &ev);
    double s = 0, mf = smin + 0.5 * (1 - smin);
    for (int j = 0; j < 6; j++) {
      double g = mf - md.ked[j][a[j]];
      s += g > 0 ? g * g : 0;
    }
    ASSERT_REL(ev.goal[1].penalty, s, 1e-10);
    ASSERT_NEAR(ev.goal[0].value, smin, 1e-12);
    iso_problem_free(p);
  }
  sb_free(&b);
}

static void test_goal_decoupling_dofs(void)
{
  iso_modes md;
  int a[6];
  layout_modes(&md, a);
  /* The best and the worst decoupled DOFs. */
  int kbest = -1, kworst = -1;
  double sb_ = -1, sw = 2;
  for (int j = 0; j < 6; j++) {
    double s = md.ked[j][a[j]];
    if (s > sb_)
      sb_ = s, kbest = a[j];
    if (s < sw)
      sw = s, kworst = a[j];
  }
  ASSERT_TRUE(sb_ - sw > 0.05);
  double mid = 0.5 * (sb_ + sw);
  sbuf b = {0};
  sb_printf(&b, "    - decoupling: {min_fraction: %.17g, dofs: [%s]}\n", mid, iso_dof_name(kbest));
  sb_printf(&b, "    - decoupling: {min_fraction: %.17g, dofs: [%s]}\n", mid, iso_dof_name(kworst));
  sb_printf(&b, "    - decoupling: {min_fraction: %.17g, dofs: [%s, %s]}\n", mid,
            iso_dof_name(kworst), iso_dof_name(kbest));
  sb_printf(&b, "    - decoupling: {min_fraction: %.17g}\n", mid);
  run_goals(b.s, 0, "SUUU");
  iso_problem *p = with_goals(b.s);
  if (p) {
    iso_evaluation ev;
    compare_at_start(p, 0, &ev);
    double g = mid - sw;
    ASSERT_REL(ev.goal[1].penalty, g * g, 1e-10);
    ASSERT_REL(ev.goal[2].penalty, g * g, 1e-10); /* the best DOF adds nothing */
    ASSERT_TRUE(ev.goal[3].penalty >= ev.goal[2].penalty);
    ASSERT_EQ_INT(iso_design_goal(iso_problem_design(p), 0)->dofs, 1u << kbest);
    iso_problem_free(p);
  }
  sb_free(&b);
}

static void test_goal_separation(void)
{
  iso_modes md;
  int a[6];
  layout_modes(&md, a);
  const double *f = md.freq_hz;
  double rmin = INFINITY;
  for (int j = 0; j + 1 < 6; j++)
    if (f[j + 1] / f[j] < rmin)
      rmin = f[j + 1] / f[j];
  ASSERT_TRUE(rmin > 1.001);
  sbuf b = {0};
  sb_printf(&b, "    - separation: {min_ratio: 1}\n");
  sb_printf(&b, "    - separation: {min_ratio: %.17g}\n", rmin * 0.999);
  sb_printf(&b, "    - separation: {min_ratio: %.17g}\n", rmin * 1.01);
  sb_printf(&b, "    - separation: {min_ratio: 2.5}\n");
  run_goals(b.s, 0, "SSUU");
  iso_problem *p = with_goals(b.s);
  if (p) {
    iso_evaluation ev;
    compare_at_start(p, 0, &ev);
    double s = 0;
    for (int j = 0; j + 1 < 6; j++) {
      double g = log(2.5) - log(f[j + 1] / f[j]);
      s += g > 0 ? g * g : 0;
    }
    ASSERT_REL(ev.goal[3].penalty, s, 1e-12);
    ASSERT_NEAR(ev.goal[0].value, rmin, 1e-12 * rmin);
    iso_problem_free(p);
  }
  sb_free(&b);
}

/* Weights multiply; the objective is the sum of the penalties. */
static void test_weights_and_sum(void)
{
  iso_modes md;
  int a[6];
  layout_modes(&md, a);
  const double *f = md.freq_hz;
#define WEIGHTS_FMT                                                            \
  "    - band: {modes: all, min_hz: %.17g, max_hz: %.17g%s}\n"                    \
  "    - target: {mode: 2, hz: %.17g, tolerance: 0.02%s}\n"                       \
  "    - decoupling: {min_fraction: 0.999%s}\n"                                   \
  "    - separation: {min_ratio: 1.8%s}\n"
  char one[2048], wtd[2048];
  snprintf(one, sizeof one, WEIGHTS_FMT, f[2], f[3], "", f[1] * 1.3, "", "", "");
  snprintf(wtd, sizeof wtd, WEIGHTS_FMT, f[2], f[3], ", weight: 2.5", f[1] * 1.3,
           ", weight: 0.125", "", ", weight: 40");
  const double w[4] = {2.5, 0.125, 1, 40};
  iso_problem *p1 = with_goals(one), *p2 = with_goals(wtd);
  if (p1 && p2) {
    iso_evaluation e1, e2;
    compare_at_start(p1, 0, &e1);
    compare_at_start(p2, 0, &e2);
    double s1 = 0, s2 = 0;
    for (int i = 0; i < 4; i++) {
      ASSERT_TRUE(e1.goal[i].penalty > 0);
      ASSERT_REL(e2.goal[i].penalty, w[i] * e1.goal[i].penalty, 1e-14);
      ASSERT_NEAR(e2.goal[i].violation, e1.goal[i].violation, 0);
      ASSERT_NEAR(iso_design_goal(iso_problem_design(p2), (size_t)i)->weight, w[i], 0);
      s1 += e1.goal[i].penalty;
      s2 += e2.goal[i].penalty;
    }
    ASSERT_REL(e1.objective, s1, 1e-14);
    ASSERT_REL(e2.objective, s2, 1e-14);
    ASSERT_EQ_INT(e1.n_satisfied, 0);
  }
  iso_problem_free(p1);
  iso_problem_free(p2);
}

/* Hard goals: in f with ISO_HARD_WEIGHT, or left to the constraints. */
static void test_hard_goals(void)
{
  iso_modes md;
  int a[6];
  layout_modes(&md, a);
  const double *f = md.freq_hz;
  sbuf b = {0};
  /* soft unmet; hard unmet (weight 2); hard met; hard unmet decoupling */
  sb_printf(&b, "    - band: {modes: all, min_hz: %.17g, max_hz: %.17g}\n", f[2], f[3]);
  sb_printf(&b, "    - target: {mode: 1, hz: %.17g, tolerance: 0.01, weight: 2, hard: true}\n",
            f[0] * 1.5);
  sb_printf(&b, "    - separation: {min_ratio: 1, hard: true}\n");
  sb_printf(&b, "    - decoupling: {min_fraction: 0.999, hard: True}\n");
  sb_printf(&b, "    - target: {mode: 6, hz: %.17g, hard: false}\n", f[5] * 1.5);
  iso_problem *p = with_goals(b.s);
  sb_free(&b);
  if (!p)
    return;
  const iso_design *d = iso_problem_design(p);
  ASSERT_EQ_INT(iso_design_goal(d, 0)->hard, 0);
  ASSERT_EQ_INT(iso_design_goal(d, 1)->hard, 1);
  ASSERT_EQ_INT(iso_design_goal(d, 3)->hard, 1);
  ASSERT_EQ_INT(iso_design_goal(d, 4)->hard, 0);
  iso_evaluation e0, e1;
  compare_at_start(p, 0, &e0);
  compare_at_start(p, 1, &e1);
  double pen[5];
  for (int i = 0; i < 5; i++) {
    pen[i] = e0.goal[i].penalty;
    /* The per-goal penalty is the same either way (before ISO_HARD_WEIGHT). */
    ASSERT_NEAR(e1.goal[i].penalty, pen[i], 0);
    ASSERT_EQ_INT(e1.goal[i].satisfied, e0.goal[i].satisfied);
  }
  ASSERT_TRUE(pen[0] > 0 && pen[1] > 0 && pen[2] == 0 && pen[3] > 0 && pen[4] > 0);
  ASSERT_REL(e0.objective, pen[0] + ISO_HARD_WEIGHT * (pen[1] + pen[2] + pen[3]) + pen[4], 1e-14);
  ASSERT_REL(e1.objective, pen[0] + pen[4], 1e-14);
  /* The documented target penalty of the hard goal, weight 2. */
  double g = log(1.5) + log(0.99); /* below the target: ln(hz (1 - tol) / f) */
  ASSERT_REL(pen[1], 2 * g * g, 1e-12);

  /* Constraints: the max item violation, negative when met. */
  iso_objective *o = iso_objective_new(iso_problem_model(p), d, 1);
  double x[1];
  start_point(d, x);
  double c1 = iso_objective_constraint(o, 1, x, NULL);
  double c2 = iso_objective_constraint(o, 2, x, NULL);
  double c3 = iso_objective_constraint(o, 3, x, NULL);
  ASSERT_REL(c1, g, 1e-12);
  double rmin = INFINITY;
  for (int j = 0; j + 1 < 6; j++)
    if (log(f[j + 1] / f[j]) < rmin)
      rmin = log(f[j + 1] / f[j]);
  ASSERT_REL(c2, -rmin, 1e-12);
  ASSERT_TRUE(c2 < 0);
  double smin = INFINITY;
  for (int j = 0; j < 6; j++)
    if (md.ked[j][a[j]] < smin)
      smin = md.ked[j][a[j]];
  ASSERT_NEAR(c3, 0.999 - smin, 1e-12);
  /* A soft goal as a constraint reads the same way. */
  ASSERT_NEAR(iso_objective_constraint(o, 0, x, NULL), e1.goal[0].violation, 1e-15);
  /* And the objective is unchanged by the constraint calls in between. */
  iso_evaluation e2;
  ASSERT_NEAR(iso_objective_eval(o, x, NULL, &e2), e1.objective, 0);
  iso_objective_free(o);
  iso_problem_free(p);
}

/* ---- gradients ------------------------------------------------------------- */

/* A random layout with a design of position, stiffness and rotation
 * variables (with '-' and '*' links).  lay: the text up to "goals:". */
typedef struct sample {
  sbuf lay;
  size_t n;
  double lo[16], hi[16], x0[16];
} sample;

static void random_sample(uint64_t *rng, sample *s)
{
  sbuf *b = &s->lay;
  b->n = 0;
  int n_iso = 4 + (int)(test_rng_next(rng) % 3);
  double jx = test_uniform(rng, 300, 1500), jy = test_uniform(rng, 300, 1500),
         jz = test_uniform(rng, 300, 1500), jm = fmin(jx, fmin(jy, jz));
  int si = test_rng_next(rng) % 4 == 0;
  sb_printf(b, "units: %s\n", si ? "SI" : "in-lbf");
  if (!si)
    sb_printf(b, "gravity: 386.089\n");
  sb_printf(b, "body:\n  mass: %.17g\n", test_uniform(rng, 10, 60));
  sb_printf(b, "  inertia: {Jx: %.17g, Jy: %.17g, Jz: %.17g, Jxy: %.17g, Jxz: %.17g, Jyz: %.17g}\n",
            jx, jy, jz, test_uniform(rng, -0.1, 0.1) * jm, test_uniform(rng, -0.1, 0.1) * jm,
            test_uniform(rng, -0.1, 0.1) * jm);
  sb_printf(b, "  cg: [%.17g, %.17g, %.17g]\n", test_uniform(rng, -1, 1), test_uniform(rng, -1, 1),
            test_uniform(rng, -1, 1));
  sb_printf(b, "isolators:\n");
  double kscale = si ? 175.0 : 1.0; /* N/m per lbf/in, near enough */
  double ky = 0;
  for (int i = 0; i < n_iso; i++) {
    double k[3];
    for (int l = 0; l < 3; l++)
      k[l] = kscale * test_uniform(rng, 500, 3000);
    ky = k[1];
    sb_printf(b,
              "  - {name: I%d, position: [%.17g, %.17g, %.17g], stiffness: [%.17g, %.17g, %.17g], "
              "rotation: [%.17g, %.17g, %.17g]}\n",
              i + 1, test_uniform(rng, -8, 8), test_uniform(rng, -6, -2), test_uniform(rng, -8, 8),
              k[0], k[1], k[2], test_uniform(rng, -30, 30), test_uniform(rng, -30, 30),
              test_uniform(rng, -30, 30));
  }
  /* Variables: bounds wide around the start. */
  struct {
    const char *set;
    double lo, hi, x;
  } v[] = {
      {"[I1.x, -I2.x]", -9, 9, test_uniform(rng, -6, 6)},
      {"[I3.z]", -9, 9, test_uniform(rng, -6, 6)},
      {"[\"*.y\"]", -7, -1, test_uniform(rng, -5, -3)},
      {"[\"*.ky\"]", 200 * kscale, 5000 * kscale, ky},
      {"[-I2.kz]", -5000 * kscale, -200 * kscale, -kscale * test_uniform(rng, 500, 3000)},
      {"[I4.kx, I1.kx]", 200 * kscale, 5000 * kscale, kscale * test_uniform(rng, 500, 3000)},
      {"[I3.rz, -I4.rx]", -45, 45, test_uniform(rng, -30, 30)},
      {"[I2.ry]", -45, 45, test_uniform(rng, -30, 30)},
  };
  s->n = sizeof v / sizeof v[0];
  sb_printf(b, "design:\n  variables:\n");
  for (size_t i = 0; i < s->n; i++) {
    sb_printf(b, "    - {name: v%zu, set: %s, bounds: [%.17g, %.17g], start: %.17g}\n", i + 1,
              v[i].set, v[i].lo, v[i].hi, v[i].x);
    s->lo[i] = v[i].lo;
    s->hi[i] = v[i].hi;
    s->x0[i] = v[i].x;
  }
  sb_printf(b, "  goals:\n");
}

static iso_problem *sample_with_goals(const sample *s, const char *goals)
{
  sbuf b = {0};
  sb_printf(&b, "%s%s", s->lay.s, goals);
  iso_problem *p = load_text(b.s);
  sb_free(&b);
  return p;
}

/* Smallest relative gap between consecutive frequencies. */
static double min_gap(const iso_modes *md)
{
  double g = INFINITY;
  for (int j = 0; j + 1 < 6; j++) {
    double r = (md->freq_hz[j + 1] - md->freq_hz[j]) / md->freq_hz[j + 1];
    if (r < g)
      g = r;
  }
  return g;
}

/* Every reference item of every goal at x; 0 when any item changes sign or
 * the assignment changes between x - h e_i and x + h e_i for some i, or a
 * root pair is near-repeated anywhere on the stencil. */
static int stencil_is_smooth(const iso_problem *p, const double *x, const double *h, size_t n)
{
  const iso_design *d = iso_problem_design(p);
  size_t ng = iso_design_goal_count(d);
  ref_goal r0[ISO_MAX_GOALS], r1[ISO_MAX_GOALS];
  iso_modes md;
  int a0[6], a1[6];
  ref_objective(p, x, 0, r0, &md, a0);
  if (min_gap(&md) < 1e-3)
    return 0;
  double xp[16];
  for (size_t i = 0; i < n; i++)
    for (int side = -1; side <= 1; side += 2) {
      memcpy(xp, x, n * sizeof *x);
      xp[i] += side * h[i];
      ref_objective(p, xp, 0, r1, &md, a1);
      if (min_gap(&md) < 1e-3 || memcmp(a0, a1, sizeof a0) != 0)
        return 0;
      for (size_t g = 0; g < ng; g++)
        for (int k = 0; k < r0[g].n; k++) {
          if ((r0[g].item[k] > 0) != (r1[g].item[k] > 0))
            return 0;
          /* the worst item (the constraint) must stay the same one */
        }
      for (size_t g = 0; g < ng; g++) {
        int w0 = 0, w1 = 0;
        for (int k = 1; k < r0[g].n; k++) {
          if (r0[g].item[k] > r0[g].item[w0])
            w0 = k;
          if (r1[g].item[k] > r1[g].item[w1])
            w1 = k;
        }
        if (w0 != w1)
          return 0;
      }
    }
  return 1;
}

/* |a - b| relative to the gradient's scale: max(|a|, |b|) for the component,
 * floored at 1e-3 of the whole gradient's largest component (FD noise on a
 * component a million times smaller than its neighbours is not a defect). */
static double grad_err(double a, double b, double gmax)
{
  double s = fmax(fmax(fabs(a), fabs(b)), 1e-3 * gmax);
  return s > 0 ? fabs(a - b) / s : 0;
}

#define GRAD_REL_TOL 1e-5

static void test_gradient_fd(void)
{
  uint64_t rng = 777;
  sample s = {{0}, 0, {0}, {0}, {0}};
  int accepted = 0, tries = 0, rejected_gap = 0, rejected_kink = 0;
  double worst = 0, worst_c = 0;
  while (accepted < 60 && tries < 400) {
    tries++;
    random_sample(&rng, &s);
    /* Stage 1: the layout's frequencies at the start. */
    iso_problem *p0 = sample_with_goals(&s, "    - separation: {min_ratio: 1}\n");
    if (!p0)
      return;
    iso_modes md;
    int a[6];
    ref_goal rg[ISO_MAX_GOALS];
    ref_objective(p0, s.x0, 0, rg, &md, a);
    iso_problem_free(p0);
    if (min_gap(&md) < 1e-3 || md.n_rigid) {
      rejected_gap++;
      continue;
    }
    const double *f = md.freq_hz;
    int jz = 0;
    for (int j = 0; j < 6; j++)
      if (a[j] == ISO_DOF_Z)
        jz = j;
    /* Stage 2: goals of every kind, all active. */
    sbuf g = {0};
    sb_printf(&g, "    - band: {modes: all, min_hz: %.17g, max_hz: %.17g}\n",
              sqrt(f[1] * f[2]), sqrt(f[3] * f[4]));
    sb_printf(&g, "    - band: {modes: [2, 5], min_hz: %.17g, max_hz: %.17g, weight: 0.7}\n",
              f[4] * 1.1, f[4] * 1.3);
    sb_printf(&g, "    - band: {dof: z, min_hz: %.17g, max_hz: %.17g, weight: 2}\n", f[jz] * 1.2,
              f[jz] * 2);
    sb_printf(&g, "    - target: {mode: 3, hz: %.17g, tolerance: 0.02}\n", f[2] * 1.25);
    sb_printf(&g, "    - target: {mode: 6, hz: %.17g, tolerance: 0, weight: 3}\n", f[5] / 1.3);
    sb_printf(&g, "    - decoupling: {min_fraction: 0.995}\n");
    sb_printf(&g, "    - decoupling: {min_fraction: 0.98, dofs: [x, rz], weight: 5}\n");
    sb_printf(&g, "    - separation: {min_ratio: 1.6, weight: 0.5}\n");
    sb_printf(&g, "    - separation: {min_ratio: 1.3, hard: true}\n");
    sb_printf(&g, "    - decoupling: {min_fraction: 0.999, dofs: [y], hard: true}\n");
    iso_problem *p = sample_with_goals(&s, g.s);
    sb_free(&g);
    if (!p)
      return;
    const iso_design *d = iso_problem_design(p);
    size_t n = s.n, ng = iso_design_goal_count(d);
    double h[16];
    for (size_t i = 0; i < n; i++)
      h[i] = 1e-6 * (s.hi[i] - s.lo[i]);
    /* Every penalty active, and the stencil free of kinks. */
    ref_objective(p, s.x0, 0, rg, NULL, NULL);
    int active = 1;
    for (size_t k = 0; k < ng; k++)
      if (!(rg[k].penalty > 0) && k != 9)
        active = 0;
    if (!active || !stencil_is_smooth(p, s.x0, h, n)) {
      rejected_kink++;
      iso_problem_free(p);
      continue;
    }
    accepted++;
    for (int hac = 0; hac <= 1; hac++) {
      iso_objective *o = iso_objective_new(iso_problem_model(p), d, hac);
      double grad[16], fd[16], gmax = 0, xp[16];
      iso_evaluation ev;
      double f0 = iso_objective_eval(o, s.x0, grad, &ev);
      ASSERT_TRUE(f0 > 0);
      for (size_t i = 0; i < n; i++) {
        memcpy(xp, s.x0, n * sizeof *xp);
        xp[i] = s.x0[i] + h[i];
        double fp = iso_objective_eval(o, xp, NULL, NULL);
        xp[i] = s.x0[i] - h[i];
        double fm = iso_objective_eval(o, xp, NULL, NULL);
        fd[i] = (fp - fm) / (2 * h[i]);
        gmax = fmax(gmax, fabs(fd[i]));
      }
      for (size_t i = 0; i < n; i++) {
        double e = grad_err(grad[i], fd[i], gmax);
        if (e > worst)
          worst = e;
        if (e > GRAD_REL_TOL)
          FAILF("sample %d (try %d), hard_as_constraints %d, variable %zu: analytic %.10g, "
                "central FD %.10g (rel err %.2g)",
                accepted, tries, hac, i + 1, grad[i], fd[i], e);
      }
      /* The hard goals as constraints: gradient of max item g. */
      if (hac)
        for (size_t k = 8; k < 10; k++) {
          double cg[16], cfd[16], cmax = 0;
          iso_objective_constraint(o, k, s.x0, cg);
          for (size_t i = 0; i < n; i++) {
            memcpy(xp, s.x0, n * sizeof *xp);
            xp[i] = s.x0[i] + h[i];
            double cp = iso_objective_constraint(o, k, xp, NULL);
            xp[i] = s.x0[i] - h[i];
            double cm = iso_objective_constraint(o, k, xp, NULL);
            cfd[i] = (cp - cm) / (2 * h[i]);
            cmax = fmax(cmax, fabs(cfd[i]));
          }
          for (size_t i = 0; i < n; i++) {
            double e = grad_err(cg[i], cfd[i], cmax);
            if (e > worst_c)
              worst_c = e;
            if (e > GRAD_REL_TOL)
              FAILF("sample %d, constraint %zu, variable %zu: analytic %.10g, FD %.10g (rel "
                    "err %.2g)",
                    accepted, k + 1, i + 1, cg[i], cfd[i], e);
          }
        }
      iso_objective_free(o);
    }
    iso_problem_free(p);
  }
  sb_free(&s.lay);
  printf("gradient_fd: %d samples accepted of %d (%d near-repeated roots, %d kinks or "
         "assignment changes); worst rel err objective %.2g, constraints %.2g\n",
         accepted, tries, rejected_gap, rejected_kink, worst, worst_c);
  ASSERT_TRUE(accepted >= 50);
}

/* d ln f_j / dx alone: a single target goal on mode j, tolerance 0, far from
 * the target: f = ln(f_j/hz)^2, so d ln f_j = grad / (2 ln(f_j/hz)). */
static void test_gradient_lnf(void)
{
  uint64_t rng = 4242;
  sample s = {{0}, 0, {0}, {0}, {0}};
  int accepted = 0, tries = 0;
  double worst = 0;
  while (accepted < 50 && tries < 300) {
    tries++;
    random_sample(&rng, &s);
    iso_problem *p0 = sample_with_goals(&s, "    - separation: {min_ratio: 1}\n");
    if (!p0)
      return;
    size_t n = s.n;
    double h[16];
    for (size_t i = 0; i < n; i++)
      h[i] = 1e-6 * (s.hi[i] - s.lo[i]);
    iso_modes md;
    ref_goal rg[ISO_MAX_GOALS];
    ref_objective(p0, s.x0, 0, rg, &md, NULL);
    int ok = min_gap(&md) >= 1e-3 && md.n_rigid == 0;
    /* FD of ln f_j from the reference solve, for every variable. */
    double dl[16][6], xp[16];
    for (size_t i = 0; ok && i < n; i++) {
      iso_modes mp, mm;
      memcpy(xp, s.x0, n * sizeof *xp);
      xp[i] += h[i];
      solve_at(p0, xp, &mp);
      xp[i] -= 2 * h[i];
      solve_at(p0, xp, &mm);
      if (min_gap(&mp) < 1e-3 || min_gap(&mm) < 1e-3)
        ok = 0;
      for (int j = 0; j < 6; j++)
        dl[i][j] = (log(mp.freq_hz[j]) - log(mm.freq_hz[j])) / (2 * h[i]);
    }
    iso_problem_free(p0);
    if (!ok)
      continue;
    accepted++;
    for (int j = 0; j < 6; j++) {
      char goal[256];
      double hz = md.freq_hz[j] * (j % 2 ? 2.0 : 0.5);
      snprintf(goal, sizeof goal, "    - target: {mode: %d, hz: %.17g, tolerance: 0}\n", j + 1,
               hz);
      iso_problem *p = sample_with_goals(&s, goal);
      if (!p)
        return;
      iso_objective *o = iso_objective_new(iso_problem_model(p), iso_problem_design(p), 0);
      double grad[16], gmax = 0;
      double f0 = iso_objective_eval(o, s.x0, grad, NULL);
      double l = log(md.freq_hz[j] / hz);
      ASSERT_REL(f0, l * l, 1e-12);
      for (size_t i = 0; i < n; i++)
        gmax = fmax(gmax, fabs(dl[i][j]));
      for (size_t i = 0; i < n; i++) {
        double an = grad[i] / (2 * l);
        double e = grad_err(an, dl[i][j], gmax);
        if (e > worst)
          worst = e;
        if (e > GRAD_REL_TOL)
          FAILF("sample %d, mode %d, variable %zu: analytic d ln f %.10g, FD %.10g (rel err "
                "%.2g)",
                accepted, j + 1, i + 1, an, dl[i][j], e);
      }
      iso_objective_free(o);
      iso_problem_free(p);
    }
  }
  sb_free(&s.lay);
  printf("gradient_lnf: %d samples of %d tries; worst rel err %.2g\n", accepted, tries, worst);
  ASSERT_TRUE(accepted >= 50);
}

/* On real layouts the objective's assignment (needed by decoupling) is the
 * brute-force optimum, including layouts where several modes share one
 * dominant DOF. */
static void test_assign_on_layouts(void)
{
  uint64_t rng = 99;
  sample s = {{0}, 0, {0}, {0}, {0}};
  int shared = 0, n = 0;
  for (int t = 0; t < 300; t++) {
    random_sample(&rng, &s);
    iso_problem *p = sample_with_goals(&s, "    - decoupling: {min_fraction: 0.9}\n");
    if (!p)
      return;
    iso_objective *o = iso_objective_new(iso_problem_model(p), iso_problem_design(p), 0);
    iso_evaluation ev;
    iso_objective_eval(o, s.x0, NULL, &ev);
    ASSERT_EQ_INT(ev.status, ISO_OK);
    int want[6];
    double best = brute_assign(ev.modes.ked, want, NULL);
    if (!is_permutation(ev.assignment))
      FAILF("layout %d: assignment not one-to-one", t);
    else
      ASSERT_NEAR(total(ev.modes.ked, ev.assignment), best, 1e-12);
    int seen = 0, dup = 0;
    for (int j = 0; j < 6; j++) {
      if ((seen >> ev.modes.dominant_dof[j]) & 1)
        dup = 1;
      seen |= 1 << ev.modes.dominant_dof[j];
    }
    shared += dup;
    n++;
    iso_objective_free(o);
    iso_problem_free(p);
  }
  sb_free(&s.lay);
  printf("assign_on_layouts: %d layouts, %d with modes sharing a dominant DOF\n", n, shared);
  ASSERT_TRUE(shared >= 20);
}

/* The objective reuses the last modal solution for a repeated x: any
 * order of eval / constraint calls, with and without gradients, gives what
 * a fresh objective gives. */
static void test_repeated_points(void)
{
  uint64_t rng = 31337;
  sample s = {{0}, 0, {0}, {0}, {0}};
  random_sample(&rng, &s);
  iso_problem *p = sample_with_goals(&s, "    - band: {modes: all, min_hz: 30, max_hz: 35}\n"
                                         "    - decoupling: {min_fraction: 0.99, hard: true}\n"
                                         "    - separation: {min_ratio: 1.5, hard: true}\n");
  sb_free(&s.lay);
  if (!p)
    return;
  const iso_design *d = iso_problem_design(p);
  size_t n = iso_design_variable_count(d);
  double x0[16], x1[16];
  start_point(d, x0);
  memcpy(x1, x0, sizeof x0);
  x1[3] *= 1.1;
  x1[0] += 0.5;
  /* Fresh references, one objective per value. */
  double f0, g0[16], f1, g1[16], c0, cg0[16], c1, cg1[16];
  for (int hac = 0; hac <= 1; hac++) {
    iso_objective *r = iso_objective_new(iso_problem_model(p), d, hac);
    f0 = iso_objective_eval(r, x0, g0, NULL);
    iso_objective_free(r);
    r = iso_objective_new(iso_problem_model(p), d, hac);
    f1 = iso_objective_eval(r, x1, g1, NULL);
    iso_objective_free(r);
    r = iso_objective_new(iso_problem_model(p), d, hac);
    c0 = iso_objective_constraint(r, 1, x0, cg0);
    iso_objective_free(r);
    r = iso_objective_new(iso_problem_model(p), d, hac);
    c1 = iso_objective_constraint(r, 2, x1, cg1);
    iso_objective_free(r);

    iso_objective *o = iso_objective_new(iso_problem_model(p), d, hac);
    double g[16], f;
    iso_evaluation ev;
    /* value first, then the gradient at the same x */
    f = iso_objective_eval(o, x0, NULL, &ev);
    ASSERT_NEAR(f, f0, 0);
    f = iso_objective_eval(o, x0, g, &ev);
    ASSERT_NEAR(f, f0, 0);
    ASSERT_TRUE(memcmp(g, g0, n * sizeof *g) == 0);
    ASSERT_NEAR(iso_objective_last(o)->objective, f0, 0);
    /* constraints in between, at the same x and elsewhere */
    ASSERT_NEAR(iso_objective_constraint(o, 1, x0, g), c0, 0);
    ASSERT_TRUE(memcmp(g, cg0, n * sizeof *g) == 0);
    ASSERT_NEAR(iso_objective_eval(o, x0, g, NULL), f0, 0);
    ASSERT_TRUE(memcmp(g, g0, n * sizeof *g) == 0);
    ASSERT_NEAR(iso_objective_constraint(o, 2, x1, NULL), c1, 0);
    ASSERT_NEAR(iso_objective_eval(o, x1, g, &ev), f1, 0);
    ASSERT_TRUE(memcmp(g, g1, n * sizeof *g) == 0);
    ASSERT_NEAR(ev.objective, f1, 0);
    ASSERT_NEAR(iso_objective_constraint(o, 2, x1, g), c1, 0);
    ASSERT_TRUE(memcmp(g, cg1, n * sizeof *g) == 0);
    ASSERT_NEAR(iso_objective_eval(o, x0, NULL, &ev), f0, 0);
    ASSERT_NEAR(ev.objective, f0, 0);
    /* the same x in a different array */
    double x0b[16];
    memcpy(x0b, x0, sizeof x0b);
    ASSERT_NEAR(iso_objective_eval(o, x0b, g, NULL), f0, 0);
    ASSERT_TRUE(memcmp(g, g0, n * sizeof *g) == 0);
    iso_objective_free(o);
  }
  iso_problem_free(p);
}

/* ---- degenerate layouts ---------------------------------------------------- */

#define ZERO_K_TEXT \
    ZERO_K_LAYOUT_TEXT \
    "design:\n" \
    "  variables:\n" \
    "    - {name: kx, set: [\"*.kx\"], bounds: [0, 2000], start: %s}\n" \
    "    - {name: ky, set: [\"*.ky\"], bounds: [0, 2000], start: %s}\n" \
    "    - {name: kz, set: [\"*.kz\"], bounds: [0, 2000], start: %s}\n" \
    "    - {name: px, set: [I1.x, I2.x, -I3.x, -I4.x], bounds: [2, 8], start: 5}\n" \
    "  goals:\n" \
    "    - band: {modes: all, min_hz: 10, max_hz: 40}\n" \
    "    - band: {modes: all, min_hz: 0, max_hz: 40}\n" \
    "    - band: {dof: y, min_hz: 10, max_hz: 20}\n" \
    "    - target: {mode: 1, hz: 15}\n" \
    "    - decoupling: {min_fraction: 0.9}\n" \
    "    - separation: {min_ratio: 1.2}\n"

static void test_degenerate_zero_stiffness(void)
{
  const char *starts[][3] = {{"0", "0", "0"}, {"0", "1000", "1000"}, {"1000", "0", "1500"}};
  for (size_t t = 0; t < 3; t++) {
    char text[4096];
    snprintf(text, sizeof text, ZERO_K_TEXT, starts[t][0], starts[t][1], starts[t][2]);
    iso_problem *p = load_text(text);
    if (!p)
      return;
    const iso_design *d = iso_problem_design(p);
    double x[4];
    start_point(d, x);
    iso_evaluation ev;
    for (int hac = 0; hac <= 1; hac++) {
      iso_objective *o = iso_objective_new(iso_problem_model(p), d, hac);
      double grad[4];
      double f = iso_objective_eval(o, x, grad, &ev);
      ASSERT_TRUE(isfinite(f));
      ASSERT_TRUE(f > 0);
      for (int i = 0; i < 4; i++)
        if (!isfinite(grad[i]))
          FAILF("start %zu: gradient %d is %g", t, i, grad[i]);
      ASSERT_EQ_INT(ev.status, ISO_OK);
      for (size_t g = 0; g < ev.n_goals; g++) {
        ASSERT_TRUE(isfinite(ev.goal[g].penalty));
        ASSERT_TRUE(!isnan(ev.goal[g].violation));
      }
      iso_objective_free(o);
    }
    if (t == 0) {
      /* All six modes at 0 Hz: every frequency floored to 1e-3 Hz. */
      ASSERT_EQ_INT(ev.modes.n_rigid, 6);
      double g = log(10 / ISO_FREQ_FLOOR_HZ);
      ASSERT_REL(ev.goal[0].penalty, 6 * g * g, 1e-12);
      ASSERT_NEAR(ev.goal[1].penalty, 0, 0);
      ASSERT_REL(ev.goal[2].penalty, g * g, 1e-12);
      g = log(15 * 0.99 / ISO_FREQ_FLOOR_HZ);
      ASSERT_REL(ev.goal[3].penalty, g * g, 1e-12);
      g = log(1.2);
      ASSERT_REL(ev.goal[5].penalty, 5 * g * g, 1e-12);
    } else {
      iso_evaluation e2;
      compare_at_start(p, 0, &e2);
      ASSERT_TRUE(e2.modes.n_rigid > 0);
    }
    iso_problem_free(p);
  }
}

/* A layout the modal solve rejects (stiffness overflows to infinity)
 * scores ISO_DEGENERATE_PENALTY: finite, never NaN, with a zero gradient. */
static void test_degenerate_rejected_layout(void)
{
  iso_problem *p = load_text(
      FAR_OUT_LAYOUT_TEXT
      "design:\n"
      "  variables:\n"
      "    - {name: px, set: [I1.x], bounds: [-1e200, 1e200], start: 0.3}\n"
      "    - {name: k, set: [\"*.kz\"], bounds: [0, 1e6]}\n"
      "  goals:\n"
      "    - band: {modes: all, min_hz: 10, max_hz: 40}\n"
      "    - target: {mode: 1, hz: 15, hard: true}\n"
      "    - decoupling: {min_fraction: 0.9}\n"
      "    - separation: {min_ratio: 1.2}\n");
  if (!p)
    return;
  for (int hac = 0; hac <= 1; hac++) {
    iso_objective *o = iso_objective_new(iso_problem_model(p), iso_problem_design(p), hac);
    double x[2] = {1e190, 3e5}, grad[2] = {NAN, NAN};
    iso_evaluation ev;
    double f = iso_objective_eval(o, x, grad, &ev);
    ASSERT_TRUE(ev.status != ISO_OK);
    ASSERT_NEAR(f, ISO_DEGENERATE_PENALTY, 0);
    ASSERT_NEAR(ev.objective, ISO_DEGENERATE_PENALTY, 0);
    ASSERT_NEAR(grad[0], 0, 0);
    ASSERT_NEAR(grad[1], 0, 0);
    ASSERT_EQ_INT(ev.n_satisfied, 0);
    for (size_t g = 0; g < ev.n_goals; g++) {
      ASSERT_EQ_INT(ev.goal[g].satisfied, 0);
      ASSERT_TRUE(isfinite(ev.goal[g].penalty));
    }
    double c = iso_objective_constraint(o, 1, x, grad);
    ASSERT_TRUE(isfinite(c) && c > 0);
    /* Back to a sound layout: sound again (no state left behind). */
    x[0] = 0.3;
    f = iso_objective_eval(o, x, NULL, &ev);
    ASSERT_EQ_INT(ev.status, ISO_OK);
    ASSERT_TRUE(isfinite(f) && f < ISO_DEGENERATE_PENALTY);
    iso_objective_free(o);
  }
  iso_problem_free(p);
}

/* ---- numbers that lie ------------------------------------------------------ */

/* Scores every goal of p at its start point, with and without gradients,
 * both ways of treating hard goals; for each goal listed in unmet, checks
 * it is violated with no value (NaN, never a 0 that reads as met) and an
 * infinite negative margin, and that n_satisfied does not count it. */
static void expect_unmet_without_value(iso_problem *p, const int *unmet, size_t n_unmet)
{
  const iso_design *d = iso_problem_design(p);
  size_t n = iso_design_variable_count(d);
  double x[16], grad[16];
  start_point(d, x);
  for (int hac = 0; hac < 2; hac++)
    for (int g = 0; g < 2; g++) {
      iso_objective *o = iso_objective_new(iso_problem_model(p), d, hac);
      iso_evaluation ev;
      double f = iso_objective_eval(o, x, g ? grad : NULL, &ev);
      ASSERT_EQ_INT(ev.status, ISO_OK); /* the modes are fine: the responses are not */
      ASSERT_TRUE(isfinite(f) && f > 0);
      size_t sat = 0;
      for (size_t i = 0; i < ev.n_goals; i++)
        sat += (size_t)ev.goal[i].satisfied;
      ASSERT_EQ_INT(ev.n_satisfied, sat);
      for (size_t k = 0; k < n_unmet; k++) {
        const iso_goal_result *r = &ev.goal[unmet[k]];
        if (r->satisfied || !isnan(r->value) || !(r->violation > 0) || r->margin != -INFINITY)
          FAILF("goal %d (hard as constraints %d, gradient %d): satisfied %d, value %g, "
                "violation %g, margin %g",
                unmet[k], hac, g, r->satisfied, r->value, r->violation, r->margin);
        double c = iso_objective_constraint(o, (size_t)unmet[k], x, g ? grad : NULL);
        ASSERT_TRUE(isfinite(c) && c > 0);
      }
      for (size_t i = 0; g && i < n; i++)
        ASSERT_TRUE(isfinite(grad[i]));
      iso_objective_free(o);
    }
}

/* The attack's case: a static load whose deflections overflow on the
 * layout (the load itself, 1e300 G on 35 lbm, is a double) and a shock
 * whose response overflows.  A hard isolator_load goal and the
 * static_deflection and peak_acceleration goals must come out violated,
 * never "satisfied" with value 0. */
static void env_goal_nonfinite_never_satisfied(void)
{
  static const char head[] =
      "units: in-lbf\n"
      "body: {mass: 35, inertia: [804, 1213, 1035]}\n"
      "defaults: {stiffness: [1200, %s, 1200], rated_load: 80, sway_space: 0.3}\n"
      "isolators:\n"
      "  - {name: I1, position: [5, -3.9, -5.3]}\n"
      "  - {name: I2, position: [5, -3.9, 5.3]}\n"
      "  - {name: I3, position: [-5, -3.9, 5.3]}\n"
      "  - {name: I4, position: [-5, -3.9, -5.3]}\n"
      "damping: {ratio: 0.05}\n";
  sbuf b = {0};
  /* y held by 1e-8 lbf/in: 3.5e301 lbf moves it 9e308 in */
  sb_printf(&b, head, "1e-8");
  sb_printf(&b, "environments:\n"
                "  - {name: crush, kind: static, g: [0, 1e300, 0]}\n"
                "design:\n"
                "  variables:\n"
                "    - {name: ky, set: [\"*.ky\"], bounds: [5e-9, 2e-8], start: 1e-8}\n"
                "  goals:\n"
                "    - static_deflection: {environment: crush, max: 1}\n"
                "    - isolator_load: {environment: crush, max_fraction: 1.0, hard: true}\n"
                "    - sway: {environment: crush, max_fraction: 0.7}\n"
                "    - static_deflection: {environment: crush, dof: y, max: 1}\n");
  iso_problem *p = load_text(b.s);
  sb_free(&b);
  if (p) {
    const int unmet[] = {0, 1, 2, 3};
    expect_unmet_without_value(p, unmet, 4);
    iso_problem_free(p);
  }
  /* 3.9e305 G: the input, 1.5e308 in/s^2, is a double; its amplified
   * response is not. */
  b = (sbuf){0};
  sb_printf(&b, head, "1600");
  sb_printf(&b, "environments:\n"
                "  - {name: bang, kind: half_sine, axis: y, peak_g: 3.9e305, duration_ms: 11}\n"
                "design:\n"
                "  variables:\n"
                "    - {name: ky, set: [\"*.ky\"], bounds: [1000, 3000], start: 1600}\n"
                "  goals:\n"
                "    - band: {modes: all, min_hz: 1, max_hz: 1000}\n"
                "    - peak_acceleration: {environment: bang, dof: y, max_g: 30}\n"
                "    - peak_acceleration: {environment: bang, at: [5, 1, 1], max_g: 30, "
                "hard: true}\n"
                "    - sway: {environment: bang, max_fraction: 0.7, hard: true}\n");
  p = load_text(b.s);
  sb_free(&b);
  if (p) {
    const int unmet[] = {1, 2};
    expect_unmet_without_value(p, unmet, 2);
    iso_objective *o = iso_objective_new(iso_problem_model(p), iso_problem_design(p), 0);
    double x[1] = {1600};
    iso_evaluation ev;
    iso_objective_eval(o, x, NULL, &ev);
    ASSERT_EQ_INT(ev.goal[0].satisfied, 1); /* the band is met: counted */
    /* the sway fraction, a deflection over 0.3 in, is a (huge) double:
     * violated, with its value */
    ASSERT_TRUE(!ev.goal[3].satisfied && isfinite(ev.goal[3].value) && ev.goal[3].value > 1);
    ASSERT_EQ_INT(ev.n_satisfied, 1);
    iso_objective_free(o);
    iso_problem_free(p);
  }
}

static const test_case cases[] = {
    {"assign_brute_force", test_assign_brute_force},
    {"assign_distinct_row_maxima", test_assign_distinct_row_maxima},
    {"assign_shared_dominant", test_assign_shared_dominant},
    {"goal_band_all", test_goal_band_all},
    {"goal_band_list", test_goal_band_list},
    {"goal_band_dof", test_goal_band_dof},
    {"goal_target", test_goal_target},
    {"goal_decoupling", test_goal_decoupling},
    {"goal_decoupling_dofs", test_goal_decoupling_dofs},
    {"goal_separation", test_goal_separation},
    {"weights_and_sum", test_weights_and_sum},
    {"hard_goals", test_hard_goals},
    {"gradient_fd", test_gradient_fd},
    {"gradient_lnf", test_gradient_lnf},
    {"assign_on_layouts", test_assign_on_layouts},
    {"repeated_points", test_repeated_points},
    {"degenerate_zero_stiffness", test_degenerate_zero_stiffness},
    {"degenerate_rejected_layout", test_degenerate_rejected_layout},
    {"env_goal_nonfinite_never_satisfied", env_goal_nonfinite_never_satisfied},
};

TEST_MAIN(cases)
