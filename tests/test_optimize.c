/*
 * test_optimize.c - the design search (src/search/optimize.c): problems whose
 * optimum is known analytically, determinism, the stop flag, degenerate
 * layouts, and the NLopt algorithms by name.
 *
 * Every run here sets max_seconds 0 (no wall-clock limit), so a run ends on
 * its evaluation budget or on convergence and is reproducible.
 */
#include <stdarg.h>

#include "isolayout.h"
#include "isolayout/report.h"
#include "test.h"
#include "layouts.h"

/* ---- helpers ------------------------------------------------------------------ */

static iso_optimize_options options_for(const iso_problem *p, const char *alg, size_t budget)
{
  iso_optimize_options o;
  memset(&o, 0, sizeof o);
  o.settings = *iso_design_settings(iso_problem_design(p));
  if (alg)
    snprintf(o.settings.algorithm, sizeof o.settings.algorithm, "%s", alg);
  if (budget)
    o.settings.max_evaluations = budget;
  o.settings.max_seconds = 0;
  return o;
}

/* The objective with hard goals weighted (what the result reports). */
static double full_objective_at(const iso_problem *p, const double *x, iso_evaluation *ev)
{
  iso_objective *o = iso_objective_new(iso_problem_model(p), iso_problem_design(p), 0);
  iso_evaluation tmp;
  double f = iso_objective_eval(o, x, NULL, ev ? ev : &tmp);
  iso_objective_free(o);
  return f;
}

/* What every finished run must satisfy. */
static void check_result(const iso_problem *p, const iso_optimize_options *opt,
                         const iso_optimize_result *r, const char *what)
{
  const iso_design *d = iso_problem_design(p);
  size_t n = iso_design_variable_count(d);
  if (r->n != n)
    FAILF("%s: n = %zu, expected %zu", what, r->n, n);
  if (!(r->evaluations >= 1 && r->evaluations <= opt->settings.max_evaluations))
    FAILF("%s: %zu evaluations, budget %zu", what, r->evaluations,
          opt->settings.max_evaluations);
  for (size_t i = 0; i < n; i++) {
    const iso_variable *v = iso_design_variable(d, i);
    if (!(r->x[i] >= v->lo && r->x[i] <= v->hi))
      FAILF("%s: x[%zu] = %.17g outside [%g, %g]", what, i, r->x[i], v->lo, v->hi);
    if (r->x_start[i] != v->start)
      FAILF("%s: x_start[%zu] = %.17g, start %.17g", what, i, r->x_start[i], v->start);
  }
  if (!isfinite(r->objective))
    FAILF("%s: objective %g", what, r->objective);
  /* The reported objective is the objective at the reported x. */
  iso_evaluation ev;
  double f = full_objective_at(p, r->x, &ev);
  if (f != r->objective)
    FAILF("%s: objective %.17g, recomputed at x %.17g", what, r->objective, f);
  if (r->best.objective != r->objective)
    FAILF("%s: best.objective %.17g vs objective %.17g", what, r->best.objective, r->objective);
  if (r->best.n_satisfied != ev.n_satisfied)
    FAILF("%s: best.n_satisfied %zu, recomputed %zu", what, r->best.n_satisfied, ev.n_satisfied);
  /* History: every evaluation's objective, and the best so far. */
  if (r->history_length != r->evaluations)
    FAILF("%s: history_length %zu, evaluations %zu", what, r->history_length, r->evaluations);
  /* Without hard goals the best is the running minimum of the history.
   * With them a layout meeting every hard goal beats any that does not,
   * whatever its penalty: the best is then one of the evaluated values, at
   * or above the running minimum. */
  int any_hard = 0;
  for (size_t g = 0; g < iso_design_goal_count(d); g++)
    any_hard |= iso_design_goal(d, g)->hard;
  double lo = INFINITY;
  int seen = 0;
  for (size_t e = 0; e < r->history_length; e++) {
    if (isnan(r->history[e]) || isnan(r->history_best[e])) {
      FAILF("%s: NaN in the history at %zu", what, e);
      break;
    }
    if (r->history[e] < lo)
      lo = r->history[e];
    seen |= r->history[e] == r->objective;
    if (any_hard ? r->history_best[e] < lo : r->history_best[e] != lo) {
      FAILF("%s: history_best[%zu] = %.17g, running min %.17g", what, e, r->history_best[e], lo);
      break;
    }
  }
  if (any_hard ? !seen || r->history_best[r->history_length - 1] != r->objective
               : lo != r->objective)
    FAILF("%s: best of the history %.17g, objective %.17g", what, lo, r->objective);
  iso_opt_outcome want = ev.status != ISO_OK                             ? ISO_OPT_FAILED
                         : ev.n_satisfied == iso_design_goal_count(d) ? ISO_OPT_SATISFIED
                                                                       : ISO_OPT_UNSATISFIED;
  if (r->outcome != want)
    FAILF("%s: outcome %s, expected %s", what, iso_opt_outcome_name(r->outcome),
          iso_opt_outcome_name(want));
  if (!r->message[0])
    FAILF("%s: empty message", what);
}

/* The best point written with iso_problem_write and read back scores the
 * reported objective, bit for bit. */
static void check_written_best(const iso_problem *p, const iso_optimize_result *r)
{
  const iso_design *d = iso_problem_design(p);
  iso_model *m = iso_model_clone(iso_problem_model(p));
  ASSERT_EQ_INT(iso_design_apply(d, r->x, m), ISO_OK);
  char *buf = NULL;
  size_t len = 0;
  FILE *f = open_memstream(&buf, &len);
  ASSERT_TRUE(f != NULL);
  if (!f) {
    iso_model_free(m);
    return;
  }
  ASSERT_EQ_INT(iso_problem_write(f, m, d, r->x), ISO_OK);
  fclose(f);
  iso_model_free(m);
  iso_problem *q = NULL;
  iso_diag dg;
  if (iso_problem_load_string("best.yaml", buf, len, &q, &dg) != ISO_OK) {
    FAILF("best.yaml does not load back: %d:%d: %s\n%s", dg.line, dg.column, dg.message, buf);
    free(buf);
    return;
  }
  const iso_design *d2 = iso_problem_design(q);
  ASSERT_TRUE(d2 != NULL);
  if (d2) {
    size_t n = iso_design_variable_count(d2);
    ASSERT_EQ_INT(n, r->n);
    double x2[16];
    for (size_t i = 0; i < n && i < 16; i++) {
      x2[i] = iso_design_variable(d2, i)->start;
      if (x2[i] != r->x[i])
        FAILF("best.yaml start %zu: %.17g, x %.17g", i, x2[i], r->x[i]);
    }
    iso_evaluation ev;
    double f2 = full_objective_at(q, x2, &ev);
    if (f2 != r->objective)
      FAILF("objective of best.yaml %.17g, reported %.17g", f2, r->objective);
    ASSERT_EQ_INT(ev.n_satisfied, r->best.n_satisfied);
    for (int j = 0; j < 6; j++)
      ASSERT_NEAR(ev.modes.freq_hz[j], r->best.modes.freq_hz[j], 0);
  }
  iso_problem_free(q);
  free(buf);
}

/* ---- known optima ----------------------------------------------------------- */

/* (1) Bounce.  Four isolators at (+-a, 0, +-c) in the CG's plane, no
 * rotation, equal ky: y couples to rx through sum ky c and to rz through
 * sum ky a, both 0, so y is a pure mode with lambda = n ky / m,
 * m = mass / gravity (consistent units).  A target f on mode 1:
 * ky* = (2 pi f)^2 m / n.  ky also sets rx (lambda = n ky c^2 / Jx) and rz
 * (n ky a^2 / Jz): with m c^2 / Jx = 4.2 and m a^2 / Jz = 6 they stay above
 * y by the same ratios over the whole bounds, and kx, kz are stiff, so y is
 * mode 1 everywhere.  (Below the CG, b = -4, the z-rx rocking about the
 * isolator plane would be lower than y: the table check catches that.) */
#define BOUNCE_MASS 50.0
#define BOUNCE_G 386.089
#define BOUNCE_HZ 20.0
#define BOUNCE_TOL 1e-3
#define BOUNCE_FMT \
    "units: in-lbf\n" \
    "gravity: 386.089\n" \
    "body: {mass: 50, inertia: [300, 400, 300]}\n" \
    "defaults: {stiffness: [20000, 1000, 20000]}\n" \
    "isolators:\n" \
    "  - {name: I1, position: [6, 0, 5]}\n" \
    "  - {name: I2, position: [6, 0, -5]}\n" \
    "  - {name: I3, position: [-6, 0, 5]}\n" \
    "  - {name: I4, position: [-6, 0, -5]}\n" \
    "design:\n" \
    "  variables:\n" \
    "    - {name: ky, set: [\"*.ky\"], bounds: [100, 3000], start: %.17g}\n" \
    "  goals:\n" \
    "    - target: {mode: 1, hz: 20, tolerance: 0.001}\n" \
    "  optimizer: {algorithm: auto, max_evaluations: 2000, seed: 7}\n"

static double bounce_ky(void)
{
  double w = 2 * PI * BOUNCE_HZ;
  return w * w * (BOUNCE_MASS / BOUNCE_G) / 4.0;
}

static void test_known_bounce_target(void)
{
  double ky = bounce_ky();
  /* The table first: at ky* the modal solve gives mode 1 = y at 20 Hz. */
  iso_problem *p = load_fmt(BOUNCE_FMT, ky);
  if (!p)
    return;
  iso_modal_work *w = iso_modal_work_new();
  iso_modes md;
  ASSERT_EQ_INT(iso_modal_solve(w, iso_problem_model(p), &md), ISO_OK);
  ASSERT_REL(md.freq_hz[0], BOUNCE_HZ, 1e-12);
  ASSERT_EQ_INT(md.dominant_dof[0], ISO_DOF_Y);
  ASSERT_NEAR(md.ked[0][ISO_DOF_Y], 1, 1e-12);
  ASSERT_TRUE(md.freq_hz[1] > 1.5 * BOUNCE_HZ);
  iso_problem_free(p);
  /* ... and y stays mode 1 at the upper bound. */
  p = load_fmt(BOUNCE_FMT, 3000.0);
  if (!p) {
    iso_modal_work_free(w);
    return;
  }
  ASSERT_EQ_INT(iso_modal_solve(w, iso_problem_model(p), &md), ISO_OK);
  ASSERT_EQ_INT(md.dominant_dof[0], ISO_DOF_Y);
  ASSERT_TRUE(md.freq_hz[1] > 1.5 * md.freq_hz[0]);
  iso_modal_work_free(w);
  iso_problem_free(p);

  /* From the start 2500 (34.9 Hz), auto must find it. */
  p = load_fmt(BOUNCE_FMT, 2500.0);
  if (!p)
    return;
  iso_optimize_options opt = options_for(p, NULL, 0);
  ASSERT_EQ_INT(opt.settings.max_evaluations, 2000);
  ASSERT_EQ_INT(opt.settings.seed, 7);
  iso_optimize_result r;
  ASSERT_EQ_INT(iso_optimize(iso_problem_model(p), iso_problem_design(p), &opt, &r), ISO_OK);
  check_result(p, &opt, &r, "bounce auto");
  ASSERT_EQ_INT(r.outcome, ISO_OPT_SATISFIED);
  ASSERT_NEAR(r.objective, 0, 0);
  /* Inside the tolerance: ky between ky* / (1+tol)^2 and ky* (1+tol)^2. */
  double t = 1 + BOUNCE_TOL;
  if (!(r.x[0] >= ky / (t * t) * (1 - 1e-12) && r.x[0] <= ky * t * t * (1 + 1e-12)))
    FAILF("ky %.17g outside [%.17g, %.17g] around ky* %.17g", r.x[0], ky / (t * t), ky * t * t,
          ky);
  ASSERT_REL(r.best.modes.freq_hz[0], BOUNCE_HZ, 1.01 * BOUNCE_TOL);
  ASSERT_TRUE(r.evaluations < 2000); /* stopped when satisfied */
  check_written_best(p, &r);
  printf("bounce: ky* %.10g, found %.10g after %zu evaluations (%s)\n", ky, r.x[0],
         r.evaluations, r.message);
  iso_optimize_result_free(&r);
  iso_problem_free(p);
}

/* (2) Rocking about Y, a position variable.  Isolators at (+-a, -4, +-c):
 * ry couples to x through sum kx c, to z through sum kz a, to rx through
 * sum kz a b and to rz through sum kx b c, all 0: a pure mode with
 * lambda = n (kx c^2 + kz a^2) / Jy (Jy / gravity in consistent units).
 * A band on dof ry around f gives a* = sqrt((lambda Jy / n - kx c^2) / kz). */
#define ROCK_JY 1200.0
#define ROCK_KX 300.0
#define ROCK_KZ 800.0
#define ROCK_C 5.0
#define ROCK_HZ 30.0
#define ROCK_FMT \
    "units: in-lbf\n" \
    "gravity: 386.089\n" \
    "body: {mass: 40, inertia: [1000, 1200, 900]}\n" \
    "defaults: {stiffness: [300, 1500, 800]}\n" \
    "isolators:\n" \
    "  - {name: I1, position: [6, -4, 5]}\n" \
    "  - {name: I2, position: [6, -4, -5]}\n" \
    "  - {name: I3, position: [-6, -4, 5]}\n" \
    "  - {name: I4, position: [-6, -4, -5]}\n" \
    "design:\n" \
    "  variables:\n" \
    "    - {name: a, set: [I1.x, I2.x, -I3.x, -I4.x], bounds: [2, 10], start: %.17g}\n" \
    "  goals:\n" \
    "    - band: {dof: ry, min_hz: %.17g, max_hz: %.17g}\n" \
    "  optimizer: {max_evaluations: 2000, seed: 3}\n"

static double rock_a(double hz)
{
  double lam = (2 * PI * hz) * (2 * PI * hz);
  return sqrt((lam * (ROCK_JY / 386.089) / 4 - ROCK_KX * ROCK_C * ROCK_C) / ROCK_KZ);
}

static void test_known_rocking_position(void)
{
  double lo = ROCK_HZ * 0.999, hi = ROCK_HZ * 1.001;
  double a = rock_a(ROCK_HZ), alo = rock_a(lo), ahi = rock_a(hi);
  ASSERT_TRUE(a > 2 && a < 10);
  iso_problem *p = load_fmt(ROCK_FMT, a, lo, hi);
  if (!p)
    return;
  /* The table: at a* the mode assigned to ry is pure and at 30 Hz. */
  iso_modal_work *w = iso_modal_work_new();
  iso_modes md;
  ASSERT_EQ_INT(iso_modal_solve(w, iso_problem_model(p), &md), ISO_OK);
  int jry = -1;
  for (int j = 0; j < 6; j++)
    if (md.ked[j][ISO_DOF_RY] > 0.5)
      jry = j;
  ASSERT_TRUE(jry >= 0);
  if (jry >= 0) {
    ASSERT_REL(md.freq_hz[jry], ROCK_HZ, 1e-12);
    ASSERT_NEAR(md.ked[jry][ISO_DOF_RY], 1, 1e-12);
  }
  iso_modal_work_free(w);
  iso_evaluation ev;
  double x0 = a;
  ASSERT_NEAR(full_objective_at(p, &x0, &ev), 0, 0);
  iso_problem_free(p);

  p = load_fmt(ROCK_FMT, 9.0, lo, hi);
  if (!p)
    return;
  iso_optimize_options opt = options_for(p, NULL, 0);
  iso_optimize_result r;
  ASSERT_EQ_INT(iso_optimize(iso_problem_model(p), iso_problem_design(p), &opt, &r), ISO_OK);
  check_result(p, &opt, &r, "rocking auto");
  ASSERT_EQ_INT(r.outcome, ISO_OPT_SATISFIED);
  if (!(r.x[0] >= alo * (1 - 1e-12) && r.x[0] <= ahi * (1 + 1e-12)))
    FAILF("a %.17g outside [%.17g, %.17g] (a* %.17g)", r.x[0], alo, ahi, a);
  check_written_best(p, &r);
  printf("rocking: a* %.10g, found %.10g after %zu evaluations\n", a, r.x[0], r.evaluations);
  iso_optimize_result_free(&r);
  iso_problem_free(p);
}

/* (3) A compromise, SI.  Isolators in the CG plane (b = 0) at (+-a, 0, +-c):
 * every DOF is a pure mode; x has lambda = n kx / m.  Two disjoint bands on
 * dof x, [5, 8] Hz weight 1 and [12, 20] Hz weight 3, cannot both be met;
 * between them f = w1 (ln f - ln 8)^2 + w2 (ln 12 - ln f)^2 is least at
 * ln f* = (w1 ln 8 + w2 ln 12) / (w1 + w2), where it is
 * w1 w2 / (w1 + w2) (ln 12 - ln 8)^2; kx* = (2 pi f*)^2 m / n. */
#define COMP_FMT \
    "units: SI\n" \
    "body: {mass: 20, inertia: [2, 3, 2.5]}\n" \
    "defaults: {stiffness: [30000, 200000, 300000]}\n" \
    "isolators:\n" \
    "  - {name: I1, position: [0.3, 0, 0.25]}\n" \
    "  - {name: I2, position: [0.3, 0, -0.25]}\n" \
    "  - {name: I3, position: [-0.3, 0, 0.25]}\n" \
    "  - {name: I4, position: [-0.3, 0, -0.25]}\n" \
    "design:\n" \
    "  variables:\n" \
    "    - {name: kx, set: [\"*.kx\"], bounds: [1000, 100000], start: %.17g}\n" \
    "  goals:\n" \
    "    - band: {dof: x, min_hz: 5, max_hz: 8}\n" \
    "    - band: {dof: x, min_hz: 12, max_hz: 20, weight: 3}\n" \
    "  optimizer: {max_evaluations: 1500, seed: 11}\n"

static void test_known_compromise(void)
{
  double lf = (1 * log(8.0) + 3 * log(12.0)) / 4, fstar = exp(lf);
  double obj = 1.0 * 3.0 / 4.0 * (log(12.0) - log(8.0)) * (log(12.0) - log(8.0));
  double kx = (2 * PI * fstar) * (2 * PI * fstar) * 20.0 / 4.0;
  iso_problem *p = load_fmt(COMP_FMT, kx);
  if (!p)
    return;
  /* The table: at kx* the x mode is pure, at f*, and scores obj. */
  iso_evaluation ev;
  double x0 = kx;
  ASSERT_REL(full_objective_at(p, &x0, &ev), obj, 1e-12);
  int jx = -1;
  for (int j = 0; j < 6; j++)
    if (ev.assignment[j] == ISO_DOF_X)
      jx = j;
  ASSERT_TRUE(jx >= 0);
  if (jx >= 0) {
    ASSERT_REL(ev.modes.freq_hz[jx], fstar, 1e-12);
    ASSERT_NEAR(ev.modes.ked[jx][ISO_DOF_X], 1, 1e-12);
  }
  /* Nearby points are worse: it is the minimum. */
  double xs[2] = {kx * 0.99, kx * 1.01};
  for (int i = 0; i < 2; i++)
    ASSERT_TRUE(full_objective_at(p, &xs[i], NULL) > obj);
  iso_problem_free(p);

  p = load_fmt(COMP_FMT, 90000.0);
  if (!p)
    return;
  iso_optimize_options opt = options_for(p, NULL, 0);
  iso_optimize_result r;
  ASSERT_EQ_INT(iso_optimize(iso_problem_model(p), iso_problem_design(p), &opt, &r), ISO_OK);
  check_result(p, &opt, &r, "compromise auto");
  ASSERT_EQ_INT(r.outcome, ISO_OPT_UNSATISFIED);
  ASSERT_EQ_INT(r.best.n_satisfied, 0);
  ASSERT_REL(r.objective, obj, 1e-9);
  ASSERT_TRUE(r.objective >= obj * (1 - 1e-12));
  ASSERT_REL(r.x[0], kx, 1e-5);
  check_written_best(p, &r);
  printf("compromise: kx* %.10g, found %.10g, objective %.12g (analytic %.12g), %zu "
         "evaluations\n",
         kx, r.x[0], r.objective, obj, r.evaluations);
  iso_optimize_result_free(&r);
  iso_problem_free(p);
}

/* (4) An optimum on a bound.  Target 60 Hz on the bounce mode is out of
 * reach (ky's upper bound gives 35.9 Hz), so the optimum is ky = hi.  The
 * bounds are chosen so that lo + 1 * (hi - lo) rounds above hi (1644.7 +
 * 2 ulp): a search in the unit box must still report x inside the bounds,
 * and best.yaml must read back. */
static void test_known_upper_bound(void)
{
  const double lo = 482.9, hi = 1644.7;
  volatile double span = hi - lo; /* the unit box's scaling, as the search does it */
  ASSERT_TRUE(lo + 1.0 * span > hi);
  char text[4096];
  snprintf(text, sizeof text,
           "units: in-lbf\n"
           "gravity: 386.089\n"
           "body: {mass: 50, inertia: [300, 400, 300]}\n"
           "defaults: {stiffness: [20000, 1000, 20000]}\n"
           "isolators:\n"
           "  - {name: I1, position: [6, 0, 5]}\n"
           "  - {name: I2, position: [6, 0, -5]}\n"
           "  - {name: I3, position: [-6, 0, 5]}\n"
           "  - {name: I4, position: [-6, 0, -5]}\n"
           "design:\n"
           "  variables:\n"
           "    - {name: ky, set: [\"*.ky\"], bounds: [%.17g, %.17g], start: 1000}\n"
           "  goals:\n"
           "    - target: {mode: 1, hz: 60, tolerance: 0.001}\n",
           lo, hi);
  iso_problem *p = load_text(text);
  if (!p)
    return;
  const char *algs[] = {"auto", "LN_BOBYQA", "LD_MMA", "LN_COBYLA", "LD_SLSQP"};
  for (size_t a = 0; a < 5; a++) {
    iso_optimize_options opt = options_for(p, algs[a], 500);
    iso_optimize_result r;
    ASSERT_EQ_INT(iso_optimize(iso_problem_model(p), iso_problem_design(p), &opt, &r), ISO_OK);
    check_result(p, &opt, &r, algs[a]);
    ASSERT_EQ_INT(r.outcome, ISO_OPT_UNSATISFIED);
    ASSERT_REL(r.x[0], hi, 1e-9);
    check_written_best(p, &r);
    iso_optimize_result_free(&r);
  }
  iso_problem_free(p);
}

/* ---- a 7-variable study (the band study of problems/) ---------------------- */

#define STUDY_TEXT \
    "units: in-lbf\n" \
    "gravity: 386\n" \
    "body: {mass: 35, inertia: [804, 1213, 1035]}\n" \
    "defaults: {stiffness: [1200, 1600, 1200]}\n" \
    "isolators:\n" \
    "  - {name: I1, position: [5.0, -3.91, -5.3]}\n" \
    "  - {name: I2, position: [5.0, -3.91, 5.3]}\n" \
    "  - {name: I3, position: [7.1, -3.91, 0]}\n" \
    "  - {name: I4, position: [-5.0, -3.91, 5.3]}\n" \
    "  - {name: I5, position: [-5.0, -3.91, -5.3]}\n" \
    "  - {name: I6, position: [-7.1, -3.91, 0]}\n" \
    "design:\n" \
    "  variables:\n" \
    "    - {name: xa, set: [I1.x, I2.x, -I4.x, -I5.x], bounds: [3, 9]}\n" \
    "    - {name: za, set: [I2.z, -I1.z, I4.z, -I5.z], bounds: [3, 8]}\n" \
    "    - {name: xc, set: [I3.x, -I6.x], bounds: [4, 10]}\n" \
    "    - {name: yp, set: [\"*.y\"], bounds: [-6, -1]}\n" \
    "    - {name: kx, set: [\"*.kx\"], bounds: [300, 4000]}\n" \
    "    - {name: ky, set: [\"*.ky\"], bounds: [300, 4000]}\n" \
    "    - {name: kz, set: [\"*.kz\"], bounds: [300, 4000]}\n" \
    "  goals:\n" \
    "    - band: {modes: all, min_hz: 40, max_hz: 80}\n" \
    "    - separation: {min_ratio: %s}\n" \
    "    - decoupling: {min_fraction: %s, dofs: [%s], hard: true, weight: 2.7}\n" \
    "  optimizer: {algorithm: auto, max_evaluations: 20000, seed: 1}\n"

static int same_result(const iso_optimize_result *a, const iso_optimize_result *b)
{
  return a->n == b->n && a->evaluations == b->evaluations &&
         memcmp(a->x, b->x, a->n * sizeof *a->x) == 0 &&
         memcmp(&a->objective, &b->objective, sizeof a->objective) == 0 &&
         a->history_length == b->history_length &&
         memcmp(a->history, b->history, a->history_length * sizeof *a->history) == 0 &&
         a->nlopt_code == b->nlopt_code && a->outcome == b->outcome &&
         a->local_runs == b->local_runs;
}

static void determinism(const char *alg, size_t budget)
{
  iso_problem *p = load_fmt(STUDY_TEXT, "1.08", "0.6", "y");
  if (!p)
    return;
  iso_optimize_options opt = options_for(p, alg, budget);
  iso_optimize_result r1, r2, r3;
  ASSERT_EQ_INT(iso_optimize(iso_problem_model(p), iso_problem_design(p), &opt, &r1), ISO_OK);
  ASSERT_EQ_INT(iso_optimize(iso_problem_model(p), iso_problem_design(p), &opt, &r2), ISO_OK);
  check_result(p, &opt, &r1, alg);
  if (!same_result(&r1, &r2))
    FAILF("%s: two runs with seed %lu differ: evaluations %zu/%zu, objective %.17g/%.17g", alg,
          opt.settings.seed, r1.evaluations, r2.evaluations, r1.objective, r2.objective);
  /* A third run after another seed's run in between: still the same. */
  iso_optimize_options other = opt;
  other.settings.seed = opt.settings.seed + 1000;
  ASSERT_EQ_INT(iso_optimize(iso_problem_model(p), iso_problem_design(p), &other, &r3), ISO_OK);
  check_result(p, &other, &r3, alg);
  iso_optimize_result_free(&r3);
  ASSERT_EQ_INT(iso_optimize(iso_problem_model(p), iso_problem_design(p), &opt, &r3), ISO_OK);
  if (!same_result(&r1, &r3))
    FAILF("%s: a run after a different seed's run differs", alg);
  printf("%s: %zu evaluations, objective %.6g, %s\n", alg, r1.evaluations, r1.objective,
         r1.message);
  iso_optimize_result_free(&r1);
  iso_optimize_result_free(&r2);
  iso_optimize_result_free(&r3);
  iso_problem_free(p);
}

static void test_determinism_auto(void) { determinism("auto", 3000); }
static void test_determinism_isres(void) { determinism("GN_ISRES", 3000); }
static void test_determinism_cobyla(void) { determinism("LN_COBYLA", 3000); }

/* A stochastic algorithm with another seed takes another path. */
static void test_seed_matters(void)
{
  iso_problem *p = load_fmt(STUDY_TEXT, "1.08", "0.6", "y");
  if (!p)
    return;
  iso_optimize_options a = options_for(p, "GN_ISRES", 500), b = a;
  b.settings.seed = 2;
  iso_optimize_result ra, rb;
  ASSERT_EQ_INT(iso_optimize(iso_problem_model(p), iso_problem_design(p), &a, &ra), ISO_OK);
  ASSERT_EQ_INT(iso_optimize(iso_problem_model(p), iso_problem_design(p), &b, &rb), ISO_OK);
  ASSERT_TRUE(ra.evaluations > 10 && rb.evaluations > 10);
  ASSERT_TRUE(memcmp(ra.history, rb.history, 10 * sizeof *ra.history) != 0);
  iso_optimize_result_free(&ra);
  iso_optimize_result_free(&rb);
  iso_problem_free(p);
}

/* ---- the stop flag ------------------------------------------------------------ */

typedef struct stopper {
  volatile sig_atomic_t flag;
  size_t calls, at, stopped_at;
  size_t last_evaluations;
} stopper;

static void on_progress(const iso_progress *pr, void *user)
{
  stopper *s = user;
  s->calls++;
  s->last_evaluations = pr->evaluations;
  if (!s->flag && pr->evaluations >= s->at) {
    s->flag = 1;
    s->stopped_at = pr->evaluations;
  }
}

static void stop_run(const char *alg, const char *local)
{
  /* Separation 3 cannot be met: no algorithm ends on its own early. */
  iso_problem *p = load_fmt(STUDY_TEXT, "3", "0.95", "x, rz");
  if (!p)
    return;
  iso_optimize_options opt = options_for(p, alg, 20000);
  if (local)
    snprintf(opt.settings.local_algorithm, sizeof opt.settings.local_algorithm, "%s", local);
  stopper s = {0, 0, 100, 0, 0};
  opt.stop = &s.flag;
  opt.progress = on_progress;
  opt.user = &s;
  opt.progress_interval = 0;
  iso_optimize_result r;
  ASSERT_EQ_INT(iso_optimize(iso_problem_model(p), iso_problem_design(p), &opt, &r), ISO_OK);
  check_result(p, &opt, &r, alg);
  ASSERT_EQ_INT(r.interrupted, 1);
  ASSERT_EQ_INT(s.stopped_at, 100);
  if (r.evaluations > 110)
    FAILF("%s: %zu evaluations after the stop at 100", alg, r.evaluations);
  ASSERT_TRUE(r.evaluations >= 100);
  ASSERT_TRUE(strstr(r.message, "interrupted") != NULL);
  ASSERT_TRUE(r.outcome == ISO_OPT_UNSATISFIED);
  /* x is one of the layouts seen (the best by the rule of optimize.c: the
   * study's decoupling goal is hard, so not always the smallest penalty). */
  double best = INFINITY;
  size_t at = 0;
  int seen = 0;
  for (size_t e = 0; e < r.history_length; e++) {
    if (r.history[e] < best)
      best = r.history[e], at = e;
    seen |= r.history[e] == r.objective;
  }
  ASSERT_TRUE(seen && r.objective >= best);
  ASSERT_TRUE(isfinite(r.objective));
  printf("%s%s%s: stopped at %zu, %zu evaluations (best at %zu, %.6g), %zu progress calls: "
         "%s\n",
         alg, local ? "+" : "", local ? local : "", s.stopped_at, r.evaluations, at,
         r.objective, s.calls, r.message);
  iso_optimize_result_free(&r);

  /* The flag already set: one evaluation (the start), and that is x. */
  stopper s2 = {1, 0, 0, 0, 0};
  opt.stop = &s2.flag;
  opt.user = &s2;
  ASSERT_EQ_INT(iso_optimize(iso_problem_model(p), iso_problem_design(p), &opt, &r), ISO_OK);
  check_result(p, &opt, &r, alg);
  ASSERT_EQ_INT(r.interrupted, 1);
  if (r.evaluations > 2)
    FAILF("%s: %zu evaluations with the stop flag set before the start", alg, r.evaluations);
  iso_optimize_result_free(&r);
  iso_problem_free(p);
}

static void test_stop_flag_auto(void) { stop_run("auto", NULL); }
static void test_stop_flag_bobyqa(void) { stop_run("LN_BOBYQA", NULL); }
static void test_stop_flag_isres(void) { stop_run("GN_ISRES", NULL); }
static void test_stop_flag_mlsl(void) { stop_run("G_MLSL_LDS", "LN_BOBYQA"); }

/* ---- degenerate layouts ------------------------------------------------------- */

#define ZERO_K_TEXT \
    ZERO_K_LAYOUT_TEXT \
    "design:\n" \
    "  variables:\n" \
    "    - {name: kx, set: [\"*.kx\"], bounds: [0, 2000], start: 0}\n" \
    "    - {name: ky, set: [\"*.ky\"], bounds: [0, 2000], start: 0}\n" \
    "    - {name: kz, set: [\"*.kz\"], bounds: [0, 2000], start: 0}\n" \
    "  goals:\n" \
    "    - band: {modes: all, min_hz: 10, max_hz: 40}\n" \
    "    - band: {dof: y, min_hz: 10, max_hz: 20}\n" \
    "    - target: {mode: 1, hz: 15}\n" \
    "    - decoupling: {min_fraction: 0.9}\n" \
    "    - separation: {min_ratio: 1.05%s}\n"

static void degenerate_run(const char *alg, int hard)
{
  iso_problem *p = load_fmt(ZERO_K_TEXT, hard ? ", hard: true" : "");
  if (!p)
    return;
  double x0[3] = {0, 0, 0};
  iso_evaluation ev;
  double f0 = full_objective_at(p, x0, &ev);
  ASSERT_TRUE(isfinite(f0));
  ASSERT_EQ_INT(ev.modes.n_rigid, 6);
  iso_optimize_options opt = options_for(p, alg, 400);
  iso_optimize_result r;
  ASSERT_EQ_INT(iso_optimize(iso_problem_model(p), iso_problem_design(p), &opt, &r), ISO_OK);
  check_result(p, &opt, &r, alg);
  for (size_t e = 0; e < r.history_length; e++)
    if (!isfinite(r.history[e])) {
      FAILF("%s: evaluation %zu scored %g", alg, e, r.history[e]);
      break;
    }
  ASSERT_TRUE(r.objective <= f0);
  printf("%s%s from all-zero stiffness: objective %.6g -> %.6g, %zu evaluations, %s\n", alg,
         hard ? " (hard goal)" : "", f0, r.objective, r.evaluations, r.message);
  iso_optimize_result_free(&r);
  iso_problem_free(p);
}

static void test_degenerate_mma(void)
{
  degenerate_run("LD_MMA", 0);
  degenerate_run("LD_MMA", 1);
}
static void test_degenerate_slsqp(void)
{
  degenerate_run("LD_SLSQP", 0);
  degenerate_run("LD_SLSQP", 1);
}
static void test_degenerate_auto(void) { degenerate_run("auto", 0); }

/* Every point of the box is a layout the solver rejects (positions so far
 * out that the stiffness overflows): the search runs, and says failed. */
static void test_degenerate_all_rejected(void)
{
  iso_problem *p = load_text(
      FAR_OUT_LAYOUT_TEXT
      "design:\n"
      "  variables:\n"
      "    - {name: px, set: [I1.x], bounds: [1e190, 1e200], start: 1e195}\n"
      "    - {name: k, set: [\"*.kz\"], bounds: [0, 1e6]}\n"
      "  goals:\n"
      "    - band: {modes: all, min_hz: 10, max_hz: 40}\n");
  if (!p)
    return;
  /* LN_COBYLA in the variables' own units looped forever inside NLopt's
   * cobyla() on a box this far out (never calling back, so no budget, time
   * limit or stop flag could end it); in the unit box it must finish. */
  const char *algs[] = {"auto", "LD_MMA", "LN_BOBYQA", "GN_ISRES", "LN_COBYLA"};
  for (size_t a = 0; a < 5; a++) {
    iso_optimize_options opt = options_for(p, algs[a], 200);
    iso_optimize_result r;
    ASSERT_EQ_INT(iso_optimize(iso_problem_model(p), iso_problem_design(p), &opt, &r), ISO_OK);
    ASSERT_EQ_INT(r.outcome, ISO_OPT_FAILED);
    ASSERT_NEAR(r.objective, ISO_DEGENERATE_PENALTY, 0);
    check_result(p, &opt, &r, algs[a]);
    printf("%s on rejected layouts: %s\n", algs[a], r.message);
    iso_optimize_result_free(&r);
  }
  iso_problem_free(p);
}

/* ---- algorithms by name -------------------------------------------------------- */

#define SMALL_TEXT \
    "units: in-lbf\n" \
    "body: {mass: 35, inertia: [804, 1213, 1035]}\n" \
    "defaults: {stiffness: [1200, 1600, 1200]}\n" \
    "isolators:\n" \
    "  - {name: I1, position: [5, -3.9, -5.3]}\n" \
    "  - {name: I2, position: [5, -3.9, 5.3]}\n" \
    "  - {name: I3, position: [-5, -3.9, 5.3]}\n" \
    "  - {name: I4, position: [-5, -3.9, -5.3]}\n" \
    "design:\n" \
    "  variables:\n" \
    "    - {name: kx, set: [\"*.kx\"], bounds: [300, 4000]}\n" \
    "    - {name: ky, set: [\"*.ky\"], bounds: [300, 4000]}\n" \
    "    - {name: kz, set: [\"*.kz\"], bounds: [300, 4000]}\n" \
    "  goals:\n" \
    "    - band: {modes: all, min_hz: 30, max_hz: 60}\n" \
    "    - separation: {min_ratio: 1.03, hard: %s}\n"

static void named_run(const char *alg, const char *local, int hard, int local_search)
{
  iso_problem *p = load_fmt(SMALL_TEXT, hard ? "true" : "false");
  if (!p)
    return;
  iso_optimize_options opt = options_for(p, alg, 600);
  if (local)
    snprintf(opt.settings.local_algorithm, sizeof opt.settings.local_algorithm, "%s", local);
  iso_optimize_result r;
  iso_status st = iso_optimize(iso_problem_model(p), iso_problem_design(p), &opt, &r);
  ASSERT_EQ_INT(st, ISO_OK);
  if (st == ISO_OK) {
    check_result(p, &opt, &r, alg);
    ASSERT_TRUE(r.outcome != ISO_OPT_FAILED);
    ASSERT_TRUE(strcmp(iso_optimize_code_name(r.nlopt_code), "?") != 0);
    ASSERT_TRUE(r.nlopt_code > 0 || r.nlopt_code == -5 /* FORCED_STOP at the budget */);
    ASSERT_TRUE(strstr(r.message, alg) != NULL);
    /* A local search starts at the start and never reports worse. */
    if (local_search)
      ASSERT_TRUE(r.objective <= r.history[0]);
    printf("%s%s%s: %s, code %s, objective %.6g, %zu goals met, %zu evaluations\n", alg,
           local ? "+" : "", local ? local : "", iso_opt_outcome_name(r.outcome),
           iso_optimize_code_name(r.nlopt_code), r.objective, r.best.n_satisfied, r.evaluations);
    iso_optimize_result_free(&r);
  }
  iso_problem_free(p);
}

static void test_alg_bobyqa(void) { named_run("LN_BOBYQA", NULL, 0, 1); }
static void test_alg_cobyla(void)
{
  named_run("LN_COBYLA", NULL, 0, 1);
  named_run("LN_COBYLA", NULL, 1, 1);
}
static void test_alg_mma(void)
{
  named_run("LD_MMA", NULL, 0, 1);
  named_run("LD_MMA", NULL, 1, 1);
}
static void test_alg_isres(void)
{
  named_run("GN_ISRES", NULL, 0, 0);
  named_run("GN_ISRES", NULL, 1, 0);
}
static void test_alg_mlsl_lds(void) { named_run("G_MLSL_LDS", "LN_BOBYQA", 0, 0); }
static void test_alg_auglag(void)
{
  named_run("AUGLAG", NULL, 1, 0);
  named_run("AUGLAG", "LN_BOBYQA", 1, 0);
}

static void test_alg_unknown(void)
{
  iso_problem *p = load_fmt(SMALL_TEXT, "false");
  if (!p)
    return;
  const char *bad[] = {"LN_BOBYQAX", "bobyqa", "NLOPT_LN_BOBYQA", "Auto"};
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    iso_optimize_options opt = options_for(p, bad[i], 100);
    iso_optimize_result r;
    iso_status st = iso_optimize(iso_problem_model(p), iso_problem_design(p), &opt, &r);
    if (st != ISO_EINVAL)
      FAILF("algorithm '%s': status %d, expected ISO_EINVAL", bad[i], (int)st);
    else
      ASSERT_TRUE(r.x == NULL && r.history == NULL);
    if (st == ISO_OK)
      iso_optimize_result_free(&r);
    ASSERT_EQ_INT(iso_optimize_algorithm_known(bad[i]), 0);
  }
  /* An unknown local algorithm for an outer one that uses it. */
  iso_optimize_options opt = options_for(p, "G_MLSL_LDS", 100);
  snprintf(opt.settings.local_algorithm, sizeof opt.settings.local_algorithm, "LN_NOPE");
  iso_optimize_result r;
  iso_status st = iso_optimize(iso_problem_model(p), iso_problem_design(p), &opt, &r);
  ASSERT_EQ_INT(st, ISO_EINVAL);
  if (st == ISO_OK)
    iso_optimize_result_free(&r);
  const char *good[] = {"auto", "LN_BOBYQA", "LN_COBYLA", "LD_MMA", "GN_ISRES", "G_MLSL_LDS",
                        "AUGLAG", "LD_SLSQP"};
  for (size_t i = 0; i < sizeof good / sizeof good[0]; i++)
    ASSERT_EQ_INT(iso_optimize_algorithm_known(good[i]), 1);
  /* "" means auto. */
  opt = options_for(p, "", 200);
  ASSERT_EQ_INT(iso_optimize(iso_problem_model(p), iso_problem_design(p), &opt, &r), ISO_OK);
  check_result(p, &opt, &r, "\"\"");
  ASSERT_TRUE(strstr(r.message, "auto") != NULL);
  iso_optimize_result_free(&r);
  iso_problem_free(p);
}

/* Hard goals with weights other than 1, unmet: the reported objective is
 * still exactly iso_objective_eval at x (hard_as_constraints 0). */
static void test_objective_hard_weight(void)
{
  iso_problem *p = load_text(
      "units: in-lbf\n"
      "body: {mass: 35, inertia: [804, 1213, 1035]}\n"
      "defaults: {stiffness: [1200, 1600, 1200]}\n"
      "isolators:\n"
      "  - {name: I1, position: [5, -3.9, -5.3]}\n"
      "  - {name: I2, position: [5, -3.9, 5.3]}\n"
      "  - {name: I3, position: [-5, -3.9, 5.3]}\n"
      "  - {name: I4, position: [-5, -3.9, -5.3]}\n"
      "design:\n"
      "  variables:\n"
      "    - {name: kx, set: [\"*.kx\"], bounds: [300, 4000]}\n"
      "    - {name: ky, set: [\"*.ky\"], bounds: [300, 4000]}\n"
      "    - {name: kz, set: [\"*.kz\"], bounds: [300, 4000]}\n"
      "  goals:\n"
      "    - band: {modes: all, min_hz: 30, max_hz: 60, weight: 0.3}\n"
      "    - separation: {min_ratio: 3, hard: true, weight: 2.7}\n"
      "    - target: {mode: 2, hz: 33, hard: true, weight: 0.1}\n");
  if (!p)
    return;
  const char *algs[] = {"auto", "LN_COBYLA", "LN_BOBYQA"};
  for (size_t a = 0; a < 3; a++) {
    iso_optimize_options opt = options_for(p, algs[a], 300);
    iso_optimize_result r;
    ASSERT_EQ_INT(iso_optimize(iso_problem_model(p), iso_problem_design(p), &opt, &r), ISO_OK);
    ASSERT_TRUE(r.best.goal[1].penalty > 0);
    check_result(p, &opt, &r, algs[a]);
    iso_optimize_result_free(&r);
  }
  iso_problem_free(p);
}

/* The reader takes max_evaluations up to 1e12; a search with such a budget
 * and a time limit must run (the budget is a limit, not an allocation). */
static void test_large_budget(void)
{
  iso_problem *p = load_fmt(SMALL_TEXT, "false");
  if (!p)
    return;
  iso_optimize_options opt = options_for(p, "auto", 0);
  opt.settings.max_evaluations = (size_t)1e12;
  opt.settings.max_seconds = 0.2;
  iso_optimize_result r;
  iso_status st = iso_optimize(iso_problem_model(p), iso_problem_design(p), &opt, &r);
  if (st != ISO_OK)
    FAILF("max_evaluations 1e12, max_seconds 0.2: status %d (%s), expected ISO_OK", (int)st,
          iso_status_name(st));
  else {
    ASSERT_TRUE(r.evaluations > 0 && r.evaluations < (size_t)1e12);
    ASSERT_TRUE(r.wall_seconds < 5);
    iso_optimize_result_free(&r);
  }
  iso_problem_free(p);
}

/* ---- objectives: known answers -------------------------------------------------- */

/* Four equal mounts in a square under a CG at the centre: the z mode is
 * decoupled, f_z = sqrt(4 kz / m) / (2 pi), whatever the other fields.
 * One variable, kz. */
#define SQUARE_TEXT \
    "units: SI\n" \
    "body: {mass: 12.5, inertia: [0.31, 0.37, 0.52]}\n" \
    "defaults: {stiffness: [41000, 43000, 60000]}\n" \
    "isolators:\n" \
    "  - {name: A, position: [0.15, 0.1, -0.05]}\n" \
    "  - {name: B, position: [-0.15, 0.1, -0.05]}\n" \
    "  - {name: C, position: [0.15, -0.1, -0.05]}\n" \
    "  - {name: D, position: [-0.15, -0.1, -0.05]}\n" \
    "design:\n" \
    "  variables:\n" \
    "    - {name: kz, set: [\"*.kz\"], bounds: [20000, 900000], start: 60000}\n" \
    "  goals:\n" \
    "    - band: {dof: z, min_hz: 20, max_hz: 45}\n" \
    "  objective: %s\n" \
    "  optimizer: {algorithm: %s, max_evaluations: 3000, seed: 1%s}\n"

static double z_frequency(const iso_optimize_result *r)
{
  for (int j = 0; j < 6; j++)
    if (r->best.assignment[j] == 2)
      return r->best.modes.freq_hz[j];
  return NAN;
}

static void run_square(const char *objective, const char *alg, const char *extra,
                       iso_optimize_result *r, iso_problem **pp)
{
  *pp = load_fmt(SQUARE_TEXT, objective, alg, extra);
  memset(r, 0, sizeof *r);
  if (!*pp)
    return;
  iso_optimize_options opt = options_for(*pp, NULL, 0);
  ASSERT_EQ_INT(iso_optimize(iso_problem_model(*pp), iso_problem_design(*pp), &opt, r), ISO_OK);
}

/* maximize margin: the band's normalized margin min(ln(f/20), ln(45/f)) is
 * largest at the geometric centre, f = sqrt(20 * 45) = 30 Hz, where it is
 * ln(1.5).  For auto and for a single derivative-free NLopt algorithm. */
static void objective_margin_centres_the_band(void)
{
  static const char *const algs[] = {"auto", "LN_COBYLA"};
  for (int a = 0; a < 2; a++) {
    iso_problem *p;
    iso_optimize_result r;
    run_square("{maximize: margin}", algs[a], "", &r, &p);
    if (!p)
      continue;
    ASSERT_EQ_INT(r.outcome, ISO_OPT_SATISFIED);
    ASSERT_REL(z_frequency(&r), 30.0, 1e-5);
    ASSERT_REL(r.objective_value, log(1.5), 1e-5);
    ASSERT_TRUE(r.first_feasible_evaluation > 0);
    ASSERT_TRUE(r.objective_value >= r.first_feasible_value);
    printf("%s: margin %.9f (ln 1.5 = %.9f), f_z %.6f Hz, first feasible at %zu (%.6f), %s\n",
           algs[a], r.objective_value, log(1.5), z_frequency(&r), r.first_feasible_evaluation,
           r.first_feasible_value, r.ending);
    iso_optimize_result_free(&r);
    iso_problem_free(p);
  }
}

/* maximize frequency of the z mode: the band's upper edge, kept the margin
 * inside it (g = ln(f / 45) <= -margin): f = 45 exp(-margin); minimize:
 * 20 exp(margin).  The settings' margin is honoured, 0 included. */
static void objective_frequency_at_the_band_edge(void)
{
  static const struct {
    const char *obj, *extra;
    double want;
  } t[] = {
      {"{maximize: frequency, dof: z}", "", 45.0 * 0.999000499833375},
      {"{maximize: frequency, dof: z}", ", margin: 0.01", 45.0 * 0.990049833749168},
      {"{minimize: frequency, dof: z}", "", 20.0 * 1.001000500166708},
      {"{minimize: frequency, dof: z}", ", margin: 0", 20.0},
  };
  for (size_t k = 0; k < sizeof t / sizeof t[0]; k++) {
    iso_problem *p;
    iso_optimize_result r;
    run_square(t[k].obj, "auto", t[k].extra, &r, &p);
    if (!p)
      continue;
    ASSERT_EQ_INT(r.outcome, ISO_OPT_SATISFIED);
    ASSERT_REL(z_frequency(&r), t[k].want, 2e-6);
    ASSERT_REL(r.objective_value, z_frequency(&r), 1e-12);
    iso_optimize_result_free(&r);
    iso_problem_free(p);
  }
}

/* The seed rotates auto's sample: another seed, another history; the same
 * seed, the same bits. */
static void auto_seed_changes_the_sample(void)
{
  iso_problem *p = load_fmt(STUDY_TEXT, "1.08", "0.6", "y");
  if (!p)
    return;
  iso_optimize_options o1 = options_for(p, "auto", 400), o2 = o1;
  o1.full_budget = o2.full_budget = 1;
  o2.settings.seed = 2;
  iso_optimize_result a, b, c;
  ASSERT_EQ_INT(iso_optimize(iso_problem_model(p), iso_problem_design(p), &o1, &a), ISO_OK);
  ASSERT_EQ_INT(iso_optimize(iso_problem_model(p), iso_problem_design(p), &o2, &b), ISO_OK);
  ASSERT_EQ_INT(iso_optimize(iso_problem_model(p), iso_problem_design(p), &o1, &c), ISO_OK);
  size_t n = a.history_length < b.history_length ? a.history_length : b.history_length;
  ASSERT_TRUE(n > 2 && memcmp(a.history, b.history, n * sizeof *a.history) != 0);
  ASSERT_TRUE(same_result(&a, &c));
  ASSERT_TRUE(strcmp(a.settings.algorithm, "auto") == 0 && b.settings.seed == 2);
  iso_optimize_result_free(&a);
  iso_optimize_result_free(&b);
  iso_optimize_result_free(&c);
  iso_problem_free(p);
}

/* auto's answer to a satisfiable study is inside its goals: every item
 * at g <= -margin, not on the boundary. */
static void auto_ends_inside_the_goals(void)
{
  iso_problem *p = load_fmt(STUDY_TEXT, "1.08", "0.6", "y");
  if (!p)
    return;
  iso_optimize_options o = options_for(p, "auto", 20000);
  iso_optimize_result r;
  ASSERT_EQ_INT(iso_optimize(iso_problem_model(p), iso_problem_design(p), &o, &r), ISO_OK);
  ASSERT_EQ_INT(r.outcome, ISO_OPT_SATISFIED);
  for (size_t g = 0; g < r.best.n_goals; g++)
    if (!(r.best.goal[g].violation <= -o.settings.margin * (1 - 1e-9)))
      FAILF("goal %zu: g = %.3g, not %g inside", g + 1, r.best.goal[g].violation,
            o.settings.margin);
  iso_optimize_result_free(&r);
  iso_problem_free(p);
}

static const test_case cases[] = {
    {"known_bounce_target", test_known_bounce_target},
    {"known_rocking_position", test_known_rocking_position},
    {"known_compromise", test_known_compromise},
    {"known_upper_bound", test_known_upper_bound},
    {"determinism_auto", test_determinism_auto},
    {"determinism_isres", test_determinism_isres},
    {"determinism_cobyla", test_determinism_cobyla},
    {"seed_matters", test_seed_matters},
    {"stop_flag_auto", test_stop_flag_auto},
    {"stop_flag_bobyqa", test_stop_flag_bobyqa},
    {"stop_flag_isres", test_stop_flag_isres},
    {"stop_flag_mlsl", test_stop_flag_mlsl},
    {"objective_margin_centres_the_band", objective_margin_centres_the_band},
    {"objective_frequency_at_the_band_edge", objective_frequency_at_the_band_edge},
    {"auto_seed_changes_the_sample", auto_seed_changes_the_sample},
    {"auto_ends_inside_the_goals", auto_ends_inside_the_goals},
    {"degenerate_mma", test_degenerate_mma},
    {"degenerate_slsqp", test_degenerate_slsqp},
    {"degenerate_auto", test_degenerate_auto},
    {"degenerate_all_rejected", test_degenerate_all_rejected},
    {"alg_bobyqa", test_alg_bobyqa},
    {"alg_cobyla", test_alg_cobyla},
    {"alg_mma", test_alg_mma},
    {"alg_isres", test_alg_isres},
    {"alg_mlsl_lds", test_alg_mlsl_lds},
    {"alg_auglag", test_alg_auglag},
    {"alg_unknown", test_alg_unknown},
    {"objective_hard_weight", test_objective_hard_weight},
    {"large_budget", test_large_budget},
};

TEST_MAIN(cases)
