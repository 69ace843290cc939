/*
 * test_force_objective.c - the objectives {minimize: mount_force} and
 * {minimize: transmitted_force} (docs/optimizer.md "Objective") against
 * closed-form optima, as the single objective, as pareto's two, and
 * through best.yaml's write and read.
 *
 * Torque layout (SI): four isolators at (+-a, +-b, 0) about the CG, local
 * axes the model's, stiffnesses kx (fixed), ky (the variable), kz; a static
 * moment Mz about z.  By symmetry rz is decoupled: rz = Mz / k_rz with
 * k_rz = 4 (kx b^2 + ky a^2), and each isolator deflects (-rz b, rz a, 0),
 * so its local forces are |fx| = kx b rz and |fy| = ky a rz:
 *   mount_force (every axis)  f(ky) = Mz max(kx b, ky a) / (4 (kx b^2 + ky a^2)),
 *     falling while ky a < kx b and rising after: the optimum is the kink
 *     ky* = kx b / a with f* = Mz / (4 (a + b));
 *   mount_force, axis x       Mz kx b / (4 (kx b^2 + ky a^2)): falls with ky,
 *     optimum at the upper bound;
 *   mount_force, axis y       Mz ky a / (4 (kx b^2 + ky a^2)): rises with ky,
 *     optimum at the lower bound.
 *
 * Shake layout: the same body on four equal kz (the variable), base
 * acceleration A = a_g G along z dwelling at f1 and f2 (sine, sweep: false),
 * damping ratio 0.  The z mode is decoupled, fn = sqrt(4 kz / m) / (2 pi),
 * and the total force into the structure is m A / |1 - (f / fn)^2| at each
 * frequency.  Below f1 < fn < f2 the larger of the two falls at f1 and
 * rises at f2 as fn grows, so the optimum has them equal:
 *   (f1/fn)^2 + (f2/fn)^2 = 2,  fn*^2 = (f1^2 + f2^2) / 2,
 *   kz* = m (2 pi fn*)^2 / 4,   F* = m A (f1^2 + f2^2) / (f2^2 - f1^2).
 */
#include "isolayout.h"
#include "test.h"

#define PI 3.14159265358979323846
#define G_SI 9.80665

static const double A_ = 0.2375, B_ = 0.1410; /* m */
static const double KX = 13850, KZ = 52000;    /* N/m */
static const double MZ = 41.3;                 /* N m */
static const double KY_LO = 2000, KY_HI = 60000;

/* ---- problems ------------------------------------------------------------- */

static void body(char *buf, size_t n, const char *isolators, const char *rest)
{
  snprintf(buf, n,
           "units: SI\n"
           "body: {mass: 12.5, inertia: [0.91, 1.13, 1.37]}\n"
           "isolators:\n%s"
           "damping: {ratio: 0}\n%s",
           isolators, rest);
}

static void torque_isolators(char *buf, size_t n)
{
  snprintf(buf, n,
           "  - {name: I1, position: [%.17g, %.17g, 0], stiffness: [%.17g, 9000, %.17g]}\n"
           "  - {name: I2, position: [%.17g, %.17g, 0], stiffness: [%.17g, 9000, %.17g]}\n"
           "  - {name: I3, position: [%.17g, %.17g, 0], stiffness: [%.17g, 9000, %.17g]}\n"
           "  - {name: I4, position: [%.17g, %.17g, 0], stiffness: [%.17g, 9000, %.17g]}\n",
           A_, B_, KX, KZ, -A_, B_, KX, KZ, -A_, -B_, KX, KZ, A_, -B_, KX, KZ);
}

/* The torque layout with `objective: OBJ` (a mapping or a list). */
static iso_problem *torque_problem(const char *objective)
{
  char iso[1024], rest[2048], text[4096];
  torque_isolators(iso, sizeof iso);
  snprintf(rest, sizeof rest,
           "environments:\n"
           "  - {name: torque, kind: static, moment: [0, 0, %.17g]}\n"
           "design:\n"
           "  variables:\n"
           "    - {name: ky, set: [\"*.ky\"], bounds: [%.17g, %.17g], start: 9000}\n"
           "  goals:\n"
           "    - band: {modes: all, min_hz: 0.1, max_hz: 10000}\n"
           "  objective: %s\n"
           "  optimizer: {algorithm: auto, max_evaluations: 4000, max_seconds: 0, seed: 3}\n",
           MZ, KY_LO, KY_HI, objective);
  body(text, sizeof text, iso, rest);
  iso_problem *p = NULL;
  iso_diag d;
  iso_status st = iso_problem_load_string("torque.yaml", text, strlen(text), &p, &d);
  if (st != ISO_OK)
    FAILF("load: %s:%d:%d: %s", d.file, d.line, d.column, d.message);
  return p;
}

static const double M_ = 12.5, AG = 1.7, F1 = 20, F2 = 60;

static iso_problem *shake_problem(void)
{
  double lo = M_ * pow(2 * PI * 25, 2) / 4, hi = M_ * pow(2 * PI * 55, 2) / 4;
  char iso[1024], rest[2048], text[4096];
  snprintf(iso, sizeof iso,
           "  - {name: I1, position: [%.17g, %.17g, 0], stiffness: [30000, 30000, %.17g]}\n"
           "  - {name: I2, position: [%.17g, %.17g, 0], stiffness: [30000, 30000, %.17g]}\n"
           "  - {name: I3, position: [%.17g, %.17g, 0], stiffness: [30000, 30000, %.17g]}\n"
           "  - {name: I4, position: [%.17g, %.17g, 0], stiffness: [30000, 30000, %.17g]}\n",
           A_, B_, lo, -A_, B_, lo, -A_, -B_, lo, A_, -B_, lo);
  snprintf(rest, sizeof rest,
           "environments:\n"
           "  - {name: shake, kind: sine, axis: z, amplitude_g: %.17g, frequency_hz: [%g, %g],"
           " sweep: false}\n"
           "design:\n"
           "  variables:\n"
           "    - {name: kz, set: [\"*.kz\"], bounds: [%.17g, %.17g]}\n"
           "  goals:\n"
           "    - band: {modes: all, min_hz: 0.1, max_hz: 10000}\n"
           "  objective: {minimize: transmitted_force, environment: shake}\n"
           "  optimizer: {algorithm: auto, max_evaluations: 4000, max_seconds: 0, seed: 5}\n",
           AG, F1, F2, lo, hi);
  body(text, sizeof text, iso, rest);
  iso_problem *p = NULL;
  iso_diag d;
  iso_status st = iso_problem_load_string("shake.yaml", text, strlen(text), &p, &d);
  if (st != ISO_OK)
    FAILF("load: %s:%d:%d: %s", d.file, d.line, d.column, d.message);
  return p;
}

/* ---- closed forms --------------------------------------------------------- */

/* axis -1: every axis; 0: x; 1: y. */
static double torque_force(double ky, int axis)
{
  double rz = MZ / (4 * (KX * B_ * B_ + ky * A_ * A_));
  double fx = KX * B_ * rz, fy = ky * A_ * rz;
  return axis == 0 ? fx : axis == 1 ? fy : fmax(fx, fy);
}

static double shake_force(double kz)
{
  double fn = sqrt(4 * kz / M_) / (2 * PI);
  double t1 = 1 / fabs(1 - pow(F1 / fn, 2)), t2 = 1 / fabs(1 - pow(F2 / fn, 2));
  return M_ * AG * G_SI * fmax(t1, t2);
}

/* The single objective's search: its answer x and value. */
static int search(const iso_problem *p, double *x, double *value)
{
  const iso_design *d = iso_problem_design(p);
  iso_optimize_options o;
  memset(&o, 0, sizeof o);
  o.settings = *iso_design_settings(d);
  iso_optimize_result r;
  iso_status st = iso_optimize(iso_problem_model(p), d, &o, &r);
  ASSERT_EQ_INT(st, ISO_OK);
  if (st != ISO_OK)
    return -1;
  ASSERT_EQ_INT(r.n, 1);
  *x = r.x[0];
  *value = r.objective_value;
  ASSERT_TRUE(r.best.n_satisfied == 1);
  iso_optimize_result_free(&r);
  return 0;
}

/* ---- cases ---------------------------------------------------------------- */

/* Searches the torque layout with objective obj (axis: torque_force's)
 * and checks the answer: x at x_want (relative x_tol), the value the
 * closed form there, and the reported value the closed form at the
 * reported x. */
static void torque_case(const char *obj, int axis, double x_want, double x_tol)
{
  iso_problem *p = torque_problem(obj);
  double x, v;
  if (p && search(p, &x, &v) == 0) {
    ASSERT_REL(x, x_want, x_tol);
    ASSERT_REL(v, torque_force(x_want, axis), 1e-6);
    ASSERT_REL(v, torque_force(x, axis), 1e-10);
  }
  iso_problem_free(p);
}

static void mount_force_interior_optimum(void)
{
  double ky_star = KX * B_ / A_, f_star = MZ / (4 * (A_ + B_));
  ASSERT_TRUE(ky_star > KY_LO && ky_star < KY_HI); /* the table itself */
  ASSERT_REL(torque_force(ky_star, -1), f_star, 1e-14);
  torque_case("{minimize: mount_force, environment: torque}", -1, ky_star, 1e-6);
}

static void mount_force_axis_bound_optimum(void)
{
  torque_case("{minimize: mount_force, environment: torque, axis: x}", 0, KY_HI, 1e-12);
}

static void mount_force_one_isolator(void)
{
  /* Every isolator carries the same force magnitudes: I3's alone, axis y,
   * rises with ky, so its optimum is the lower bound. */
  torque_case("{minimize: mount_force, environment: torque, isolator: I3, axis: y}", 1, KY_LO,
              1e-12);
}

static void transmitted_force_interior_optimum(void)
{
  iso_problem *p = shake_problem();
  double x, v;
  if (!p || search(p, &x, &v)) {
    iso_problem_free(p);
    return;
  }
  double fn2 = (F1 * F1 + F2 * F2) / 2, kz_star = M_ * 4 * PI * PI * fn2 / 4;
  double f_star = M_ * AG * G_SI * (F1 * F1 + F2 * F2) / (F2 * F2 - F1 * F1);
  ASSERT_REL(shake_force(kz_star), f_star, 1e-12); /* the table itself */
  ASSERT_REL(x, kz_star, 1e-6);
  ASSERT_REL(v, f_star, 1e-6);
  ASSERT_REL(v, shake_force(x), 1e-9);
  iso_problem_free(p);
}

static void pareto_two_mount_forces(void)
{
  /* Objective 1, every axis: optimum ky* = kx b / a; objective 2, axis y:
   * optimum the lower bound.  Every point's values are the closed forms at
   * its layout, the anchors the closed-form optima. */
  iso_problem *p = torque_problem(
      "[{minimize: mount_force, environment: torque},"
      " {minimize: mount_force, environment: torque, axis: y}]");
  if (!p)
    return;
  const iso_design *d = iso_problem_design(p);
  ASSERT_EQ_INT(iso_design_objective_count(d), 2);
  iso_optimize_options o;
  memset(&o, 0, sizeof o);
  o.settings = *iso_design_settings(d);
  iso_pareto_result r;
  iso_status st = iso_pareto(iso_problem_model(p), d, 3, &o, &r);
  ASSERT_EQ_INT(st, ISO_OK);
  int anchors = 0;
  for (size_t i = 0; st == ISO_OK && i < r.n_points; i++) {
    const iso_pareto_point *q = &r.point[i];
    anchors |= q->anchor == 1 ? 1 : q->anchor == 2 ? 2 : 0;
    ASSERT_TRUE(q->satisfied);
    ASSERT_REL(q->value[0], torque_force(q->x[0], -1), 1e-10);
    ASSERT_REL(q->value[1], torque_force(q->x[0], 1), 1e-10);
    if (q->anchor == 1)
      ASSERT_REL(q->value[0], MZ / (4 * (A_ + B_)), 1e-5);
    if (q->anchor == 2)
      ASSERT_REL(q->value[1], torque_force(KY_LO, 1), 1e-5);
  }
  ASSERT_EQ_INT(anchors, 3);
  ASSERT_EQ_INT(st == ISO_OK ? r.n_points : 3, 3);
  iso_pareto_result_free(&r);
  iso_problem_free(p);
}

static void pareto_zero_quantity(void)
{
  /* A pure moment sends no net force into the structure: objective 2,
   * transmitted_force, is 0 up to rounding at every layout, so pareto's
   * limit on it may be exactly 0.  The search still runs, objective 1's
   * anchor is its closed-form optimum and every objective 2 is the
   * rounding of a zero sum of isolator forces (each ~ 1e2 N here). */
  iso_problem *p = torque_problem(
      "[{minimize: mount_force, environment: torque},"
      " {minimize: transmitted_force, environment: torque}]");
  if (!p)
    return;
  const iso_design *d = iso_problem_design(p);
  iso_optimize_options o;
  memset(&o, 0, sizeof o);
  o.settings = *iso_design_settings(d);
  iso_pareto_result r;
  iso_status st = iso_pareto(iso_problem_model(p), d, 3, &o, &r);
  ASSERT_EQ_INT(st, ISO_OK);
  for (size_t i = 0; st == ISO_OK && i < r.n_points; i++) {
    const iso_pareto_point *q = &r.point[i];
    ASSERT_NEAR(q->value[1], 0, 1e-10);
    if (q->anchor == 1)
      ASSERT_REL(q->value[0], MZ / (4 * (A_ + B_)), 1e-5);
  }
  iso_pareto_result_free(&r);
  iso_problem_free(p);
}

static void objectives_read_back(void)
{
  /* best.yaml's form: the objectives written and read again keep their
   * kind, environment, isolator and axis. */
  iso_problem *p = torque_problem(
      "[{minimize: mount_force, environment: torque, isolator: I2, axis: y},"
      " {minimize: transmitted_force, environment: torque}]");
  if (!p)
    return;
  static char text[1 << 16];
  FILE *f = tmpfile();
  ASSERT_TRUE(f != NULL);
  if (!f) {
    iso_problem_free(p);
    return;
  }
  ASSERT_EQ_INT(iso_problem_write(f, iso_problem_model(p), iso_problem_design(p), NULL), ISO_OK);
  ASSERT_EQ_INT(iso_problem_write_environments(f, p), ISO_OK);
  rewind(f);
  size_t len = fread(text, 1, sizeof text - 1, f);
  fclose(f);
  ASSERT_TRUE(len > 0 && len < sizeof text - 1);
  iso_problem *q = NULL;
  iso_diag dg;
  iso_status st = iso_problem_load_string("back.yaml", text, len, &q, &dg);
  if (st != ISO_OK)
    FAILF("reload: %d:%d: %s", dg.line, dg.column, dg.message);
  for (size_t k = 0; q && k < 2; k++) {
    const iso_objective_spec *a = iso_design_objective_at(iso_problem_design(p), k);
    const iso_objective_spec *b = iso_design_objective_at(iso_problem_design(q), k);
    ASSERT_EQ_INT(b->kind, ISO_OBJ_MEASURE);
    ASSERT_EQ_INT(b->maximize, 0);
    ASSERT_EQ_INT(b->measure.kind, a->measure.kind);
    ASSERT_TRUE(strcmp(b->quantity, a->quantity) == 0);
    ASSERT_TRUE(strcmp(b->measure.environment, "torque") == 0);
    ASSERT_TRUE(strcmp(b->measure.isolator, a->measure.isolator) == 0);
    ASSERT_EQ_INT(b->measure.axis, a->measure.axis);
    ASSERT_EQ_INT(b->measure.iso_index, a->measure.iso_index);
  }
  const iso_objective_spec *o0 = iso_design_objective_at(iso_problem_design(p), 0);
  ASSERT_EQ_INT(o0->measure.kind, ISO_GOAL_MOUNT_FORCE);
  ASSERT_EQ_INT(o0->measure.iso_index, 1); /* I2 */
  ASSERT_EQ_INT(o0->measure.axis, 1);
  ASSERT_EQ_INT(iso_design_objective_at(iso_problem_design(p), 1)->measure.kind,
                ISO_GOAL_TRANSMITTED_FORCE);
  iso_problem_free(q);
  iso_problem_free(p);
}

static const test_case cases[] = {
    {"mount_force_interior_optimum", mount_force_interior_optimum},
    {"mount_force_axis_bound_optimum", mount_force_axis_bound_optimum},
    {"mount_force_one_isolator", mount_force_one_isolator},
    {"transmitted_force_interior_optimum", transmitted_force_interior_optimum},
    {"pareto_two_mount_forces", pareto_two_mount_forces},
    {"pareto_zero_quantity", pareto_zero_quantity},
    {"objectives_read_back", objectives_read_back},
};

TEST_MAIN(cases)
