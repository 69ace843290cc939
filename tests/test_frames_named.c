/*
 * test_frames_named.c - the problem file's `frames:` section (issue 10,
 * part 4; src/io/frame_read.c), against known answers:
 *   - tests/frames_named.yaml: a body whose principal axes are the model
 *     axes turned 30 degrees about z, on eight equal mounts at the corners
 *     of a box on those axes with the principal axes as their local axes.
 *     On the principal axes K and M are diagonal, so each mode is one
 *     principal DOF at f = sqrt(k / m) / 2 pi (k the summed stiffness
 *     of that DOF, 8 k_l for a translation, 8 (k_b c^2 + k_c b^2) for a
 *     rotation): the KED table in the frame `tilt` (those axes by hand)
 *     is a permutation matrix, the same numbers as the principal frame's;
 *     in the model frame a mode along or about the principal x axis has
 *     the shares cos^2 30 = 3/4 and sin^2 30 = 1/4;
 *   - a decoupling goal's `frame: NAME` is the named frame, bit for bit
 *     the inline {axes, origin} form;
 *   - the same layout's elastic centre is the CG (it is decoupled there);
 *   - iso_problem_find_frame(): the built-in names, the file's names in
 *     order, ISO_ENOTFOUND otherwise.
 */
#include "isolayout.h"
#include "test.h"

#define PI 3.14159265358979323846

static iso_problem *load_named(void)
{
  iso_problem *p = NULL;
  iso_diag diag;
  iso_status st = iso_problem_load(ISO_SOURCE_DIR "/tests/frames_named.yaml", &p, &diag);
  if (st != ISO_OK)
    FAILF("load: %s:%d:%d: %s", diag.file, diag.line, diag.column, diag.message);
  return p;
}

/* The modes and the KED table of p's layout in the frame named name. */
static int ked_in(const iso_problem *p, const char *name, iso_modes *md, double ked[6][6])
{
  iso_frame f;
  iso_frame_map map;
  iso_modal_work *w = iso_modal_work_new();
  int ok = w && iso_modal_solve(w, iso_problem_model(p), md) == ISO_OK &&
           iso_problem_find_frame(p, name, &f) == ISO_OK &&
           iso_frame_resolve(iso_problem_model(p), &f, &map) == ISO_OK;
  iso_modal_work_free(w);
  if (!ok) {
    FAILF("cannot solve or resolve the frame %s", name);
    return 0;
  }
  iso_modes_ked_frame(md, &map, ked);
  return 1;
}

static void frames_named_principal_diagonal(void)
{
  iso_problem *p = load_named();
  iso_modes md;
  double ked[6][6];
  if (!p || !ked_in(p, "tilt", &md, ked)) {
    iso_problem_free(p);
    return;
  }
  /* Each DOF's summed stiffness on the principal axes and its inertia. */
  const double m = 4.7, J[3] = {0.031, 0.047, 0.058}, k[3] = {61000, 83000, 127000};
  const double half[3] = {0.12, 0.085, 0.05};
  double want_hz[6];
  for (int a = 0; a < 3; a++) {
    int b = (a + 1) % 3, c = (a + 2) % 3;
    want_hz[a] = sqrt(8 * k[a] / m) / (2 * PI);
    want_hz[3 + a] = sqrt(8 * (k[b] * half[c] * half[c] + k[c] * half[b] * half[b]) / J[a]) /
                     (2 * PI);
  }
  int seen[6] = {0};
  for (int j = 0; j < 6; j++) {
    int big = 0;
    for (int q = 1; q < 6; q++)
      big = ked[j][q] > ked[j][big] ? q : big;
    seen[big]++;
    ASSERT_NEAR(ked[j][big], 1.0, 1e-12);
    for (int q = 0; q < 6; q++)
      if (q != big)
        ASSERT_NEAR(ked[j][q], 0.0, 1e-12);
    ASSERT_REL(md.freq_hz[j], want_hz[big], 1e-12);
  }
  for (int q = 0; q < 6; q++)
    ASSERT_EQ_INT(seen[q], 1);
  iso_problem_free(p);
}

static void frames_named_equals_principal(void)
{
  iso_problem *p = load_named();
  iso_modes md;
  double a[6][6], b[6][6];
  if (p && ked_in(p, "tilt", &md, a) && ked_in(p, "principal", &md, b))
    for (int j = 0; j < 6; j++)
      for (int q = 0; q < 6; q++)
        ASSERT_NEAR(a[j][q], b[j][q], 1e-12);
  iso_problem_free(p);
}

static void frames_named_model_shares(void)
{
  iso_problem *p = load_named();
  iso_modes md;
  double ked[6][6];
  if (!p || !ked_in(p, "model", &md, ked)) {
    iso_problem_free(p);
    return;
  }
  /* The model frame's table is the plain KED; the modes along and about
   * the principal x axis (the lowest translation, 51 Hz, and rx', the
   * rotation whose frequency sqrt(8 (k_y h^2 + k_z b^2) / J_1) / 2 pi is
   * the fifth) have 3/4 of their energy on the model x (rx), 1/4 on y (ry). */
  int checked = 0;
  for (int j = 0; j < 6; j++) {
    for (int q = 0; q < 6; q++)
      ASSERT_NEAR(ked[j][q], md.ked[j][q], 1e-15);
    for (int base = 0; base < 6; base += 3)
      if (ked[j][base] > 0.5) {
        ASSERT_NEAR(ked[j][base], 0.75, 1e-12);
        ASSERT_NEAR(ked[j][base + 1], 0.25, 1e-12);
        checked++;
      }
  }
  ASSERT_EQ_INT(checked, 2);
  iso_problem_free(p);
}

/* A design whose decoupling goal names `frame` (text substituted). */
static iso_problem *with_goal(const char *frame, iso_diag *diag)
{
  static const char head[] =
      "units: SI\n"
      "body: {mass: 4.7, inertia: [0.031, 0.047, 0.058]}\n"
      "defaults: {stiffness: [61000, 83000, 127000]}\n"
      "isolators:\n"
      "  - {name: A, position: [0.12, 0.085, -0.05]}\n"
      "  - {name: B, position: [0.12, -0.085, -0.05]}\n"
      "  - {name: C, position: [-0.12, 0.085, -0.05]}\n"
      "  - {name: D, position: [-0.12, -0.085, -0.05]}\n"
      "frames:\n"
      "  skew: {axes: [[0.6, 0.8, 0], [-0.8, 0.6, 0], [0, 0, 1]], origin: [0.01, 0, -0.02]}\n"
      "design:\n"
      "  variables:\n"
      "    - {name: k, set: [\"*.kz\"], bounds: [50000, 200000]}\n"
      "  goals:\n"
      "    - decoupling: {min_fraction: 0.8, frame: ";
  char text[2048];
  snprintf(text, sizeof text, "%s%s}\n", head, frame);
  iso_problem *p = NULL;
  if (iso_problem_load_string("goal.yaml", text, strlen(text), &p, diag) != ISO_OK)
    return NULL;
  return p;
}

static void frames_named_goal_is_inline(void)
{
  iso_diag d1, d2;
  iso_problem *a = with_goal("skew", &d1);
  iso_problem *b = with_goal("{axes: [[0.6, 0.8, 0], [-0.8, 0.6, 0], [0, 0, 1]], "
                             "origin: [0.01, 0, -0.02]}", &d2);
  if (!a)
    FAILF("named: %d:%d: %s", d1.line, d1.column, d1.message);
  if (!b)
    FAILF("inline: %d:%d: %s", d2.line, d2.column, d2.message);
  if (a && b) {
    const iso_frame *fa = &iso_design_goal(iso_problem_design(a), 0)->frame;
    const iso_frame *fb = &iso_design_goal(iso_problem_design(b), 0)->frame;
    ASSERT_EQ_INT(fa->kind, ISO_FRAME_AXES);
    ASSERT_EQ_INT(fa->kind, fb->kind);
    ASSERT_EQ_INT(fa->has_origin, 1);
    ASSERT_TRUE(memcmp(fa->axes, fb->axes, sizeof fa->axes) == 0);
    ASSERT_TRUE(memcmp(fa->origin, fb->origin, sizeof fa->origin) == 0);
  }
  iso_problem_free(a);
  iso_problem_free(b);
  /* An unknown name is refused at its node and the message lists the file's. */
  iso_problem *c = with_goal("skw", &d1);
  ASSERT_TRUE(c == NULL);
  ASSERT_EQ_INT(d1.line, 15);
  ASSERT_EQ_INT(d1.column, 46);
  ASSERT_TRUE(strstr(d1.message, "unknown frame 'skw'") != NULL);
  ASSERT_TRUE(strstr(d1.message, "a name of frames: skew") != NULL);
  iso_problem_free(c);
}

static void frames_named_find(void)
{
  iso_problem *p = load_named();
  if (!p)
    return;
  iso_frame f;
  ASSERT_EQ_INT(iso_problem_frame_count(p), 2);
  ASSERT_TRUE(strcmp(iso_problem_frame_name(p, 0), "tilt") == 0);
  ASSERT_TRUE(strcmp(iso_problem_frame_name(p, 1), "tilt_low") == 0);
  ASSERT_TRUE(iso_problem_frame_name(p, 2) == NULL);
  static const char *const builtin[] = {"model", "principal", "tra"};
  static const iso_frame_kind kinds[] = {ISO_FRAME_MODEL, ISO_FRAME_PRINCIPAL, ISO_FRAME_TRA};
  for (int i = 0; i < 3; i++) {
    ASSERT_EQ_INT(iso_problem_find_frame(p, builtin[i], &f), ISO_OK);
    ASSERT_EQ_INT(f.kind, kinds[i]);
  }
  ASSERT_EQ_INT(iso_problem_find_frame(p, "tilt_low", &f), ISO_OK);
  ASSERT_EQ_INT(f.kind, ISO_FRAME_AXES);
  ASSERT_EQ_INT(f.has_origin, 1);
  ASSERT_NEAR(f.origin[2], -0.05, 0);
  ASSERT_NEAR(f.axes[0][1], 0.5, 1e-15);
  ASSERT_EQ_INT(iso_problem_find_frame(p, "tilted", &f), ISO_ENOTFOUND);
  ASSERT_EQ_INT(iso_problem_find_frame(p, "axes", &f), ISO_ENOTFOUND);
  iso_problem_free(p);
}

/* The turned body's layout is decoupled at the CG: the elastic centre is
 * the CG with a residual of rounding, though K_tr and the offset are both
 * rounding only (the residual's scale includes sqrt(|K_tt| |K_rr|)). */
static void frames_named_elastic_centre_turned(void)
{
  iso_problem *p = load_named();
  if (!p)
    return;
  double K[6][6], cg[3] = {0, 0, 0}, e[3], res = 1;
  iso_model_stiffness_matrix(iso_problem_model(p), K);
  ASSERT_EQ_INT(iso_elastic_centre(K, cg, e, &res), ISO_OK);
  for (int a = 0; a < 3; a++)
    ASSERT_NEAR(e[a], 0.0, 1e-15);
  ASSERT_TRUE(res <= ISO_ELASTIC_CENTRE_TOLERANCE);
  iso_problem_free(p);
}

static const test_case cases[] = {
    {"frames_named_elastic_centre_turned", frames_named_elastic_centre_turned},
    {"frames_named_principal_diagonal", frames_named_principal_diagonal},
    {"frames_named_equals_principal", frames_named_equals_principal},
    {"frames_named_model_shares", frames_named_model_shares},
    {"frames_named_goal_is_inline", frames_named_goal_is_inline},
    {"frames_named_find", frames_named_find},
};

TEST_MAIN(cases)
