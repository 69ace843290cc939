/*
 * test_load.c - the problem loader through iso_problem_load_string() and
 * iso_problem_load(): what a valid file turns into (YAML and JSON alike,
 * the three inertia forms, defaults, default names, damping), a 100,000
 * isolator problem, and the diagnostics of bad input (every one positioned
 * inside the text, with a message).  Cases are listed in tests/load.cmake.
 */
#include <sys/stat.h>
#include <time.h>

#include "isolayout.h"
#include "test.h"

/* ---- helpers ------------------------------------------------------------- */

/* Loads text (a C string) or fails the case; NULL on failure. */
static iso_problem *load_ok(const char *name, const char *text)
{
  iso_problem *p = NULL;
  iso_diag d;
  memset(&d, 0, sizeof d);
  iso_status st = iso_problem_load_string(name, text, strlen(text), &p, &d);
  if (st != ISO_OK) {
    FAILF("%s did not load (%s): %s:%d:%d: error: %s", name, iso_status_name(st), d.file,
          d.line, d.column, d.message);
    iso_problem_free(p);
    return NULL;
  }
  if (!p)
    FAILF("%s: ISO_OK but no problem", name);
  return p;
}

/* Expects a failure; returns the status and fills *d. */
static iso_status load_bad(const char *name, const char *text, size_t len, iso_diag *d)
{
  iso_problem *p = (iso_problem *)(uintptr_t)1; /* must be reset to NULL */
  memset(d, 0, sizeof *d);
  iso_status st = iso_problem_load_string(name, text, len, &p, d);
  if (st == ISO_OK) {
    FAILF("%s loaded, expected an error", name);
    iso_problem_free(p);
  } else if (p != NULL) {
    FAILF("%s: *out is not NULL after a failure", name);
  }
  return st;
}

static char *read_all(const char *path, size_t *len)
{
  FILE *f = fopen(path, "rb");
  if (!f)
    return NULL;
  size_t cap = 4096, n = 0;
  char *buf = malloc(cap);
  size_t got;
  while (buf && (got = fread(buf + n, 1, cap - n, f)) > 0) {
    n += got;
    if (n == cap) {
      char *b = realloc(buf, 2 * cap);
      if (!b) {
        free(buf);
        buf = NULL;
        break;
      }
      buf = b;
      cap *= 2;
    }
  }
  fclose(f);
  if (buf)
    buf[n < cap ? n : cap - 1] = '\0';
  *len = n;
  return buf;
}

static void inertia_of(const iso_problem *p, double J[3][3])
{
  iso_model_get_inertia(iso_problem_model(p), J);
}

static void expect_tensor(const iso_problem *p, const double want[3][3])
{
  double J[3][3];
  inertia_of(p, J);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      if (J[i][j] != want[i][j])
        FAILF("inertia[%d][%d] = %.17g, expected %.17g", i, j, J[i][j], want[i][j]);
}

/* Every field the loader sets, compared exactly. */
static void expect_same_model(const iso_model *a, const iso_model *b)
{
  ASSERT_EQ_INT(iso_model_units(a), iso_model_units(b));
  ASSERT_TRUE(strcmp(iso_model_name(a), iso_model_name(b)) == 0);
  ASSERT_TRUE(iso_model_gravity(a) == iso_model_gravity(b));
  ASSERT_TRUE(iso_model_mass(a) == iso_model_mass(b));
  double Ja[3][3], Jb[3][3], ca[3], cb[3];
  iso_model_get_inertia(a, Ja);
  iso_model_get_inertia(b, Jb);
  ASSERT_TRUE(memcmp(Ja, Jb, sizeof Ja) == 0);
  iso_model_get_cg(a, ca);
  iso_model_get_cg(b, cb);
  ASSERT_TRUE(memcmp(ca, cb, sizeof ca) == 0);
  ASSERT_EQ_INT(iso_model_isolator_count(a), iso_model_isolator_count(b));
  size_t n = iso_model_isolator_count(a);
  if (n != iso_model_isolator_count(b))
    return;
  for (size_t i = 0; i < n; i++) {
    iso_isolator x, y;
    ASSERT_EQ_INT(iso_model_get_isolator(a, i, &x), ISO_OK);
    ASSERT_EQ_INT(iso_model_get_isolator(b, i, &y), ISO_OK);
    if (strcmp(x.name, y.name) != 0)
      FAILF("isolator %zu: name '%s' vs '%s'", i + 1, x.name, y.name);
    ASSERT_TRUE(memcmp(x.position, y.position, sizeof x.position) == 0);
    ASSERT_TRUE(memcmp(x.stiffness, y.stiffness, sizeof x.stiffness) == 0);
    ASSERT_TRUE(memcmp(x.rotation_deg, y.rotation_deg, sizeof x.rotation_deg) == 0);
  }
  double za[6], zb[6];
  iso_status sa = iso_model_get_damping(a, za), sb = iso_model_get_damping(b, zb);
  ASSERT_EQ_INT(sa, sb);
  if (sa == ISO_OK && sb == ISO_OK)
    ASSERT_TRUE(memcmp(za, zb, sizeof za) == 0);
  double Ka[6][6], Kb[6][6], Ma[6][6], Mb[6][6];
  iso_model_stiffness_matrix(a, Ka);
  iso_model_stiffness_matrix(b, Kb);
  iso_model_mass_matrix(a, Ma);
  iso_model_mass_matrix(b, Mb);
  ASSERT_TRUE(memcmp(Ka, Kb, sizeof Ka) == 0);
  ASSERT_TRUE(memcmp(Ma, Mb, sizeof Ma) == 0);
}

/* This thread's CPU time: the linear-cost check below compares work done,
 * which other processes on a busy machine do not change (wall time does). */
static double now_seconds(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* ---- valid problems -------------------------------------------------------- */

static const char yaml_problem[] =
    "# a problem with every section\n"
    "name: twin\n"
    "units: in-lbf\n"
    "gravity: 386\n"
    "body:\n"
    "  mass: 35\n"
    "  inertia: {Jx: 804, Jy: 1213, Jz: 1035, Jxy: 12.5, Jxz: -3, Jyz: 0.25}\n"
    "  cg: [0.1, -0.2, 0.3]\n"
    "defaults:\n"
    "  stiffness: [1200, 1600, 1200]\n"
    "  rotation: [0, 0, 45]\n"
    "isolators:\n"
    "  - name: front-left\n"
    "    position: [5.0, -3.91, -5.3]\n"
    "  - name: front-right\n"
    "    position: [5.0, -3.91, 5.3]\n"
    "    stiffness: [900, 1000, 1100]\n"
    "  - position: [-5.0, -3.91, 5.3]\n"
    "    rotation: [10, -20, 30]\n"
    "  - {name: back, position: [-7.1, -3.91, 0], stiffness: [0, 1e3, 2.5e3]}\n"
    "damping:\n"
    "  ratios: [0.05, 0.06, 0.07, 0.08, 0.09, 0.1]\n";

static const char json_problem[] =
    "{\"name\": \"twin\", \"units\": \"in-lbf\", \"gravity\": 386,\n"
    " \"body\": {\"mass\": 35,\n"
    "          \"inertia\": {\"Jx\": 804, \"Jy\": 1213, \"Jz\": 1035, \"Jxy\": 12.5, "
    "\"Jxz\": -3, \"Jyz\": 0.25},\n"
    "          \"cg\": [0.1, -0.2, 0.3]},\n"
    " \"defaults\": {\"stiffness\": [1200, 1600, 1200], \"rotation\": [0, 0, 45]},\n"
    " \"isolators\": [\n"
    "   {\"name\": \"front-left\", \"position\": [5.0, -3.91, -5.3]},\n"
    "   {\"name\": \"front-right\", \"position\": [5.0, -3.91, 5.3], "
    "\"stiffness\": [900, 1000, 1100]},\n"
    "   {\"position\": [-5.0, -3.91, 5.3], \"rotation\": [10, -20, 30]},\n"
    "   {\"name\": \"back\", \"position\": [-7.1, -3.91, 0], \"stiffness\": [0, 1e3, 2.5e3]}\n"
    " ],\n"
    " \"damping\": {\"ratios\": [0.05, 0.06, 0.07, 0.08, 0.09, 0.1]}}\n";

static void test_yaml_json_same(void)
{
  iso_problem *y = load_ok("twin.yaml", yaml_problem);
  iso_problem *j = load_ok("twin.json", json_problem);
  if (y && j) {
    const iso_model *m = iso_problem_model(y);
    expect_same_model(m, iso_problem_model(j));
    /* And the values are the ones written. */
    ASSERT_TRUE(strcmp(iso_model_name(m), "twin") == 0);
    ASSERT_EQ_INT(iso_model_units(m), ISO_UNITS_IN_LBF);
    ASSERT_TRUE(iso_model_gravity(m) == 386);
    ASSERT_TRUE(iso_model_mass(m) == 35);
    ASSERT_EQ_INT(iso_model_isolator_count(m), 4);
    iso_isolator b;
    ASSERT_EQ_INT(iso_model_get_isolator(m, 3, &b), ISO_OK);
    ASSERT_TRUE(strcmp(b.name, "back") == 0);
    ASSERT_TRUE(b.position[0] == -7.1 && b.position[1] == -3.91 && b.position[2] == 0);
    ASSERT_TRUE(b.stiffness[0] == 0 && b.stiffness[1] == 1e3 && b.stiffness[2] == 2.5e3);
    double cg[3];
    iso_model_get_cg(m, cg);
    ASSERT_TRUE(cg[0] == 0.1 && cg[1] == -0.2 && cg[2] == 0.3);
    double z[6];
    ASSERT_EQ_INT(iso_model_get_damping(m, z), ISO_OK);
    ASSERT_TRUE(z[0] == 0.05 && z[5] == 0.1);
  }
  iso_problem_free(y);
  iso_problem_free(j);
}

#define BODY_WITH(inertia)                                                     \
  "units: SI\n"                                                                \
  "body:\n"                                                                    \
  "  mass: 16\n"                                                               \
  "  inertia: " inertia "\n"                                                   \
  "isolators:\n"                                                               \
  "  - {position: [0.1, -0.1, 0.1], stiffness: [1e5, 1e5, 1e5]}\n"

static void test_inertia_list(void)
{
  iso_problem *p = load_ok("list.yaml", BODY_WITH("[0.5, 0.75, 1.25]"));
  const double want[3][3] = {{0.5, 0, 0}, {0, 0.75, 0}, {0, 0, 1.25}};
  if (p)
    expect_tensor(p, want);
  iso_problem_free(p);
}

static void test_inertia_products(void)
{
  /* Products of inertia enter the tensor negated:
   * [[Jx, -Jxy, -Jxz], [-Jxy, Jy, -Jyz], [-Jxz, -Jyz, Jz]]. */
  iso_problem *p = load_ok(
      "products.yaml", BODY_WITH("{Jx: 0.5, Jy: 0.75, Jz: 1.25, Jxy: 0.125, Jxz: -0.0625, Jyz: 0.25}"));
  const double want[3][3] = {
      {0.5, -0.125, 0.0625}, {-0.125, 0.75, -0.25}, {0.0625, -0.25, 1.25}};
  if (p)
    expect_tensor(p, want);
  iso_problem_free(p);
  /* Products are optional: the diagonal alone is the list form. */
  p = load_ok("diagonal.yaml", BODY_WITH("{Jz: 1.25, Jy: 0.75, Jx: 0.5}"));
  const double diag[3][3] = {{0.5, 0, 0}, {0, 0.75, 0}, {0, 0, 1.25}};
  if (p)
    expect_tensor(p, diag);
  iso_problem_free(p);
}

static void test_inertia_tensor(void)
{
  iso_problem *p = load_ok(
      "tensor.yaml",
      BODY_WITH("{tensor: [[0.5, -0.125, 0.0625], [-0.125, 0.75, -0.25], [0.0625, -0.25, 1.25]]}"));
  const double want[3][3] = {
      {0.5, -0.125, 0.0625}, {-0.125, 0.75, -0.25}, {0.0625, -0.25, 1.25}};
  if (p)
    expect_tensor(p, want);
  /* The same body as the products form, to the last bit. */
  iso_problem *q = load_ok(
      "products.yaml", BODY_WITH("{Jx: 0.5, Jy: 0.75, Jz: 1.25, Jxy: 0.125, Jxz: -0.0625, Jyz: 0.25}"));
  if (p && q)
    expect_same_model(iso_problem_model(p), iso_problem_model(q));
  iso_problem_free(p);
  iso_problem_free(q);
}

static void test_defaults_fill(void)
{
  iso_problem *p = load_ok("defaults.yaml",
                           "units: in-lbf\n"
                           "body: {mass: 35, inertia: [804, 1213, 1035]}\n"
                           "defaults: {stiffness: [1, 2, 3], rotation: [0, 0, 30]}\n"
                           "isolators:\n"
                           "  - {position: [1, 0, 0]}\n"
                           "  - {position: [0, 1, 0], stiffness: [4, 5, 6], rotation: [10, 0, 0]}\n"
                           "  - {position: [0, 0, 1], stiffness: [7, 8, 9]}\n"
                           "  - {position: [1, 1, 1], rotation: [0, 0, 0]}\n");
  if (!p)
    return;
  const iso_model *m = iso_problem_model(p);
  const double k[4][3] = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}, {1, 2, 3}};
  const double r[4][3] = {{0, 0, 30}, {10, 0, 0}, {0, 0, 30}, {0, 0, 0}};
  ASSERT_EQ_INT(iso_model_isolator_count(m), 4);
  for (size_t i = 0; i < 4 && i < iso_model_isolator_count(m); i++) {
    iso_isolator iso;
    ASSERT_EQ_INT(iso_model_get_isolator(m, i, &iso), ISO_OK);
    for (int a = 0; a < 3; a++) {
      if (iso.stiffness[a] != k[i][a])
        FAILF("isolator %zu stiffness[%d] = %g, expected %g", i + 1, a, iso.stiffness[a],
              k[i][a]);
      if (iso.rotation_deg[a] != r[i][a])
        FAILF("isolator %zu rotation[%d] = %g, expected %g", i + 1, a, iso.rotation_deg[a],
              r[i][a]);
    }
  }
  iso_problem_free(p);
  /* Without defaults an isolator's rotation is 0. */
  p = load_ok("norot.yaml", "units: SI\n"
                            "body: {mass: 1, inertia: [1, 1, 1]}\n"
                            "isolators: [{position: [0, 0, 0], stiffness: [1, 1, 1]}]\n");
  if (p) {
    iso_isolator iso;
    ASSERT_EQ_INT(iso_model_get_isolator(iso_problem_model(p), 0, &iso), ISO_OK);
    ASSERT_TRUE(iso.rotation_deg[0] == 0 && iso.rotation_deg[1] == 0 && iso.rotation_deg[2] == 0);
    /* ... and without gravity and damping: SI divisor 1, no damping. */
    ASSERT_TRUE(iso_model_gravity(iso_problem_model(p)) == 1);
    double z[6];
    ASSERT_EQ_INT(iso_model_get_damping(iso_problem_model(p), z), ISO_ENOTFOUND);
  }
  iso_problem_free(p);
}

static void test_default_names(void)
{
  iso_problem *p = load_ok("names.yaml", "units: in-lbf\n"
                                         "body: {mass: 35, inertia: [804, 1213, 1035]}\n"
                                         "defaults: {stiffness: [1200, 1600, 1200]}\n"
                                         "isolators:\n"
                                         "  - {position: [5, -3.91, -5.3]}\n"
                                         "  - {position: [5, -3.91, 5.3]}\n"
                                         "  - {name: front, position: [7.1, -3.91, 0]}\n"
                                         "  - {position: [-5, -3.91, 5.3]}\n");
  if (!p)
    return;
  const iso_model *m = iso_problem_model(p);
  const char *want[] = {"I1", "I2", "front", "I4"};
  ASSERT_EQ_INT(iso_model_isolator_count(m), 4);
  for (size_t i = 0; i < 4 && i < iso_model_isolator_count(m); i++) {
    iso_isolator iso;
    ASSERT_EQ_INT(iso_model_get_isolator(m, i, &iso), ISO_OK);
    if (strcmp(iso.name, want[i]) != 0)
      FAILF("isolator %zu is named '%s', expected '%s'", i + 1, iso.name, want[i]);
    size_t at = 99;
    ASSERT_EQ_INT(iso_model_find_isolator(m, want[i], &at), ISO_OK);
    ASSERT_EQ_INT(at, i);
  }
  /* The gravity divisor defaults to 386.089 in in-lbf. */
  ASSERT_TRUE(iso_model_gravity(m) == ISO_GRAVITY_IN_LBF_DEFAULT);
  iso_problem_free(p);
}

#define DAMPED(damping)                                                        \
  "units: in-lbf\n"                                                            \
  "body: {mass: 35, inertia: [804, 1213, 1035]}\n"                             \
  "isolators: [{position: [0, 0, 0], stiffness: [1, 1, 1]}]\n"                 \
  "damping: " damping "\n"

static void expect_damping(const char *text, const double want[6])
{
  iso_problem *p = load_ok("damping.yaml", text);
  if (!p)
    return;
  double z[6];
  ASSERT_EQ_INT(iso_model_get_damping(iso_problem_model(p), z), ISO_OK);
  for (int j = 0; j < 6; j++)
    ASSERT_NEAR(z[j], want[j], 1e-15);
  iso_problem_free(p);
}

static void test_damping_q(void)
{
  const double tenth[6] = {0.1, 0.1, 0.1, 0.1, 0.1, 0.1};
  expect_damping(DAMPED("{Q: 5}"), tenth);
  expect_damping(DAMPED("{ratio: 0.1}"), tenth);
  const double q1[6] = {0.5, 0.5, 0.5, 0.5, 0.5, 0.5};
  expect_damping(DAMPED("{Q: 1}"), q1);
  const double r[6] = {0, 0.01, 0.02, 0.03, 0.04, 0.99};
  expect_damping(DAMPED("{ratios: [0, 0.01, 0.02, 0.03, 0.04, 0.99]}"), r);
  const double zero[6] = {0, 0, 0, 0, 0, 0};
  expect_damping(DAMPED("{ratio: 0}"), zero);
}

static void test_seed_file(void)
{
  iso_problem *p = NULL;
  iso_diag d;
  const char *path = ISO_SOURCE_DIR "/problems/seed_example1.yaml";
  iso_status st = iso_problem_load(path, &p, &d);
  ASSERT_EQ_INT(st, ISO_OK);
  if (st != ISO_OK) {
    FAILF("%s:%d:%d: error: %s", d.file, d.line, d.column, d.message);
    return;
  }
  const iso_model *m = iso_problem_model(p);
  ASSERT_TRUE(strcmp(iso_model_name(m), "seed-example-1") == 0);
  ASSERT_TRUE(iso_model_mass(m) == 35);
  ASSERT_TRUE(iso_model_gravity(m) == 386);
  ASSERT_EQ_INT(iso_model_isolator_count(m), 6);
  double z[6];
  ASSERT_EQ_INT(iso_model_get_damping(m, z), ISO_OK);
  ASSERT_NEAR(z[0], 0.1, 1e-15);
  /* The same text from memory gives the same model. */
  size_t len = 0;
  char *text = read_all(path, &len);
  ASSERT_TRUE(text != NULL);
  if (text) {
    iso_problem *q = NULL;
    ASSERT_EQ_INT(iso_problem_load_string(path, text, len, &q, &d), ISO_OK);
    if (q)
      expect_same_model(m, iso_problem_model(q));
    iso_problem_free(q);
  }
  free(text);
  iso_problem_free(p);
}

static void test_length_respected(void)
{
  /* The loader reads len bytes: text after them (here not even a
   * terminating NUL) is not part of the file. */
  static const char good[] = "units: SI\n"
                             "body: {mass: 1, inertia: [1, 1, 1]}\n"
                             "isolators: [{position: [0, 0, 0], stiffness: [1, 1, 1]}]\n";
  size_t n = strlen(good);
  char *buf = malloc(n + 64);
  if (!buf)
    return;
  memcpy(buf, good, n);
  memset(buf + n, 'x', 64); /* "xxxx..." right after the text: no NUL */
  iso_problem *p = NULL;
  iso_diag d;
  iso_status st = iso_problem_load_string("len.yaml", buf, n, &p, &d);
  if (st != ISO_OK)
    FAILF("len.yaml:%d:%d: error: %s", d.line, d.column, d.message);
  ASSERT_EQ_INT(st, ISO_OK);
  iso_problem_free(p);
  /* And a prefix cut inside the flow sequence is incomplete YAML. */
  p = NULL;
  size_t cut = (size_t)(strstr(good, "[0, 0") - good) + 3;
  st = load_bad("cut.yaml", buf, cut, &d);
  ASSERT_EQ_INT(st, ISO_EPARSE);
  free(buf);
}

/* ---- many isolators --------------------------------------------------------- */

/* A problem with n identical isolators (default stiffness kx, ky, kz), at
 * positions on a grid, and default names I1..In. */
static char *many_text(size_t n, size_t *len)
{
  size_t cap = 256 + n * 64;
  char *s = malloc(cap);
  if (!s)
    return NULL;
  size_t k = (size_t)snprintf(s, cap,
                              "units: in-lbf\n"
                              "body: {mass: 35, inertia: [804, 1213, 1035]}\n"
                              "defaults: {stiffness: [1200, 1600, 1100]}\n"
                              "isolators:\n");
  for (size_t i = 0; i < n; i++)
    k += (size_t)snprintf(s + k, cap - k, "  - {position: [%d, %d, %d]}\n",
                          (int)(i % 100) - 50, (int)((i / 100) % 100) - 50, (int)(i % 7) - 3);
  *len = k;
  return s;
}

/* The best of three loads, in seconds. */
static double time_load(const char *text, size_t len)
{
  double best = 1e300;
  for (int rep = 0; rep < 3; rep++) {
    iso_problem *p = NULL;
    iso_diag d;
    double t0 = now_seconds();
    iso_status st = iso_problem_load_string("many.yaml", text, len, &p, &d);
    double dt = now_seconds() - t0;
    if (st != ISO_OK)
      FAILF("many.yaml:%d:%d: error: %s", d.line, d.column, d.message);
    iso_problem_free(p);
    if (dt < best)
      best = dt;
  }
  return best;
}

static void test_many_isolators(void)
{
  const size_t n = 100000;
  size_t len = 0;
  char *text = many_text(n, &len);
  if (!text) {
    FAILF("out of memory");
    return;
  }
  iso_problem *p = NULL;
  iso_diag d;
  iso_status st = iso_problem_load_string("many.yaml", text, len, &p, &d);
  if (st != ISO_OK) {
    FAILF("many.yaml:%d:%d: error: %s", d.line, d.column, d.message);
    free(text);
    return;
  }
  const iso_model *m = iso_problem_model(p);
  ASSERT_EQ_INT(iso_model_isolator_count(m), n);
  iso_isolator last;
  ASSERT_EQ_INT(iso_model_get_isolator(m, n - 1, &last), ISO_OK);
  ASSERT_TRUE(strcmp(last.name, "I100000") == 0);
  /* Identical unrotated isolators: K[0][0] = n kx, K[1][1] = n ky, K[2][2] = n kz. */
  double K[6][6];
  iso_model_stiffness_matrix(m, K);
  ASSERT_REL(K[0][0], (double)n * 1200, 1e-14);
  ASSERT_REL(K[1][1], (double)n * 1600, 1e-14);
  ASSERT_REL(K[2][2], (double)n * 1100, 1e-14);
  iso_modal_work *w = iso_modal_work_new();
  iso_modes r;
  ASSERT_TRUE(w != NULL);
  if (w) {
    ASSERT_EQ_INT(iso_modal_solve(w, m, &r), ISO_OK);
    ASSERT_EQ_INT(r.n_rigid, 0);
    for (int j = 0; j < 6; j++)
      ASSERT_TRUE(isfinite(r.freq_hz[j]) && r.freq_hz[j] > 0);
    ASSERT_REL(r.stiffness[0][0], (double)n * 1200, 1e-14);
  }
  iso_modal_work_free(w);
  iso_problem_free(p);

  /* Linear cost, loosely: 4x the isolators in well under 10x the time. */
  size_t len25 = 0;
  char *text25 = many_text(n / 4, &len25);
  if (text25) {
    double t25 = time_load(text25, len25), t100 = time_load(text, len);
    printf("load: %zu isolators %.4f s, %zu isolators %.4f s (ratio %.2f)\n", n / 4, t25, n,
           t100, t100 / t25);
    if (!(t100 < 10 * t25))
      FAILF("loading 4x the isolators took %.1fx the time (%.4f s vs %.4f s)", t100 / t25, t100,
            t25);
  }
  free(text25);
  free(text);
}

/* ---- diagnostics -------------------------------------------------------------- */

typedef struct bad_text {
  const char *name;
  const char *text;
  size_t len; /* 0: strlen(text) */
} bad_text;

static const bad_text bad_texts[] = {
    {"empty", "", 0},
    {"spaces", "   \n\n  \n", 0},
    {"comment", "# nothing\n", 0},
    {"scalar", "hello\n", 0},
    {"list", "- 1\n- 2\n", 0},
    {"colon", "units: in-lbf\nbody: mass: 35\n", 0},
    {"unclosed", "units: [in-lbf\n", 0},
    {"unclosed-eof", "units: SI\nbody: {mass: 1", 0},
    {"tab", "units: SI\nbody:\n\tmass: 1\n", 0},
    {"nul", "units: SI\nbo\0dy: 1\n", 20},
    {"nul-first", "\0", 1},
    {"alias", "a: &x 1\nb: *x\n", 0},
    {"docs", "units: SI\n---\nunits: SI\n", 0},
    {"no-units", "body: {mass: 1, inertia: [1, 1, 1]}\n", 0},
    {"units-null", "units:\n", 0},
    {"mass-empty", "units: SI\nbody:\n  mass:\n  inertia: [1, 1, 1]\n", 0},
    {"item-empty", "units: SI\nbody: {mass: 1, inertia: [1, 1, 1]}\nisolators:\n  -\n", 0},
    {"utf8", "units: \"S\xc3\x28\"\n", 0},
    {"bom-only", "\xef\xbb\xbf", 0},
    {"cr-only", "units: SI\rbody: 1\r", 0},
};

/* The position must be inside the text: a line that exists (or the one
 * just past a final newline) and a column at most one past its end. */
static void check_position(const char *what, const char *text, size_t len, const iso_diag *d)
{
  if (d->line < 1 || d->column < 1)
    FAILF("%s: position %d:%d is not 1-based", what, d->line, d->column);
  if (!d->message[0])
    FAILF("%s: empty message", what);
  /* Line breaks as YAML counts them: LF, CR LF or a lone CR. */
  size_t lines = 1, line_len = 0, cur = 0;
  int line = 1;
  for (size_t i = 0; i < len; i++) {
    if (text[i] == '\r' && i + 1 < len && text[i + 1] == '\n')
      continue;
    if (text[i] == '\n' || text[i] == '\r') {
      if (line == d->line)
        line_len = cur;
      lines++;
      line++;
      cur = 0;
    } else {
      cur++;
    }
  }
  if (line == d->line)
    line_len = cur;
  if ((size_t)d->line > lines)
    FAILF("%s: line %d is past the end of the text (%zu lines): %s", what, d->line, lines,
          d->message);
  else if ((size_t)d->column > line_len + 1)
    FAILF("%s: column %d is past the end of line %d (%zu characters): %s", what, d->column,
          d->line, line_len, d->message);
}

/* Committed bad files, by the manifest (generated ones are not in it as files). */
static size_t manifest_files(char names[][128], size_t max)
{
  size_t len = 0, n = 0;
  char *m = read_all(ISO_SOURCE_DIR "/tests/inputs/expected.txt", &len);
  if (!m) {
    FAILF("cannot read tests/inputs/expected.txt");
    return 0;
  }
  for (char *line = strtok(m, "\n"); line && n < max; line = strtok(NULL, "\n")) {
    if (line[0] == '#' || line[0] == '\0')
      continue;
    char file[128];
    if (sscanf(line, "%127s", file) != 1)
      continue;
    char path[512];
    snprintf(path, sizeof path, "%s/tests/inputs/%s", ISO_SOURCE_DIR, file);
    struct stat st;
    if (stat(path, &st) == 0 && S_ISREG(st.st_mode))
      memcpy(names[n++], file, sizeof file);
  }
  free(m);
  return n;
}

static void test_diag_positions(void)
{
  for (size_t i = 0; i < sizeof bad_texts / sizeof bad_texts[0]; i++) {
    const bad_text *b = &bad_texts[i];
    size_t len = b->len ? b->len : strlen(b->text);
    iso_diag d;
    iso_status st = load_bad(b->name, b->text, len, &d);
    ASSERT_TRUE(st == ISO_EPARSE);
    if (st == ISO_OK)
      continue;
    if (strcmp(d.file, b->name) != 0)
      FAILF("%s: diag.file is '%s'", b->name, d.file);
    check_position(b->name, b->text, len, &d);
  }
  /* 100000 nested '[' built in memory. */
  size_t n = 100000;
  char *deep = malloc(n + 1);
  if (deep) {
    memset(deep, '[', n);
    deep[n] = '\0';
    iso_diag d;
    load_bad("deep", deep, n, &d);
    ASSERT_EQ_INT(d.line, 1);
    ASSERT_EQ_INT(d.column, ISO_PROBLEM_MAX_DEPTH + 1);
    check_position("deep", deep, n, &d);
    free(deep);
  }
}

static void test_diag_files(void)
{
  /* Every committed bad file: from disk and from memory, the same
   * diagnostic, positioned inside the file. */
  static char names[256][128];
  size_t n = manifest_files(names, 256);
  ASSERT_TRUE(n > 50);
  for (size_t i = 0; i < n; i++) {
    char path[512];
    snprintf(path, sizeof path, "%s/tests/inputs/%s", ISO_SOURCE_DIR, names[i]);
    size_t len = 0;
    char *text = read_all(path, &len);
    if (!text) {
      FAILF("cannot read %s", path);
      continue;
    }
    iso_diag ds, df;
    if (load_bad(names[i], text, len, &ds) == ISO_OK) {
      free(text);
      continue;
    }
    check_position(names[i], text, len, &ds);
    iso_problem *p = NULL;
    memset(&df, 0, sizeof df);
    iso_status st = iso_problem_load(path, &p, &df);
    ASSERT_TRUE(st != ISO_OK);
    iso_problem_free(p);
    if (strcmp(df.file, path) != 0)
      FAILF("%s: diag.file is '%s'", path, df.file);
    if (df.line != ds.line || df.column != ds.column || strcmp(df.message, ds.message) != 0)
      FAILF("%s: load() says %d:%d %s, load_string() says %d:%d %s", names[i], df.line,
            df.column, df.message, ds.line, ds.column, ds.message);
    free(text);
  }
}

static int has_control(const char *s)
{
  for (const unsigned char *p = (const unsigned char *)s; *p; p++)
    if (*p < 0x20 || *p == 0x7f)
      return 1;
  return 0;
}

static void test_diag_one_line(void)
{
  /* "one line, no trailing newline" (problem.h), even when the offending
   * text holds newlines or other control characters. */
  static const bad_text texts[] = {
      {"key-newline", "units: SI\nbody:\n  \"mas\\ns\": 1\n", 0},
      {"units-newline", "units: \"in-\\nlbf\"\n", 0},
      {"units-escape", "units: \"\\e[31mred\"\n", 0},
      {"name-newline",
       "units: SI\nbody: {mass: 1, inertia: [1, 1, 1]}\ndefaults: {stiffness: [1, 1, 1]}\n"
       "isolators: [{name: \"a\\nb\", position: [0, 0, 0]}, {name: \"a\\nb\", position: [1, 0, 0]}]\n",
       0},
      {"mass-newline", "units: SI\nbody: {mass: \"1\\n2\", inertia: [1, 1, 1]}\n", 0},
  };
  for (size_t i = 0; i < sizeof texts / sizeof texts[0]; i++) {
    iso_diag d;
    load_bad(texts[i].name, texts[i].text, strlen(texts[i].text), &d);
    if (has_control(d.message))
      FAILF("%s: the message holds a control character: '%s'", texts[i].name, d.message);
  }
}

/* ---- the body's scale ---------------------------------------------------- */

/* A body in any consistent units (mass, inertia and stiffness scaled
 * together) loads and solves with no rigid-body roots; a mass or an inertia
 * that is not a normal double once divided by the gravity divisor, or one
 * out of scale with the other by more than double precision resolves, is
 * refused at its value, never solved into NaN or "rigid" modes. */
static void test_body_scale(void)
{
  static const char fmt[] =
      "units: %s\n"
      "body:\n"
      "  mass: %.17g\n"
      "  inertia: [%.17g, %.17g, %.17g]\n"
      "defaults: {stiffness: [%.17g, %.17g, %.17g]}\n"
      "isolators:\n"
      "  - {name: I1, position: [5, -3.9, -5.3]}\n"
      "  - {name: I2, position: [5, -3.9, 5.3]}\n"
      "  - {name: I3, position: [-5, -3.9, 5.3]}\n"
      "  - {name: I4, position: [-5, -3.9, -5.3]}\n";
  char text[1024];
  uint64_t rng = 0x10ad0a01ULL;
  iso_modal_work *w = iso_modal_work_new();
  for (int t = 0; t < 200; t++) {
    int si = t & 1;
    double s = pow(10.0, test_uniform(&rng, -290, 290)), k = pow(10.0, test_uniform(&rng, -5, 5));
    double ks = s * k; /* lambda = k: the frequencies stay where they are */
    if (!(ks < 1e300 && ks > 1e-300))
      continue;
    snprintf(text, sizeof text, fmt, si ? "SI" : "in-lbf", 35 * s, 804 * s, 1213 * s,
             1035 * s, 1200 * ks, 1600 * ks, 1200 * ks);
    iso_problem *p = load_ok("scaled.yaml", text);
    if (!p)
      continue;
    iso_modes md;
    ASSERT_EQ_INT(iso_modal_solve(w, iso_problem_model(p), &md), ISO_OK);
    ASSERT_EQ_INT(md.n_rigid, 0);
    for (int j = 0; j < 6; j++)
      ASSERT_TRUE(isfinite(md.freq_hz[j]) && md.freq_hz[j] > 0);
    iso_problem_free(p);
  }
  iso_modal_work_free(w);
  /* Too small (not normal once divided by the gravity divisor), for mass
   * and for each principal inertia; and out of scale with each other. */
  struct {
    const char *units;
    double mass, J[3];
    int line, col;
    const char *msg;
  } bad[] = {
      {"SI", 4.9406564584124654e-324, {804, 1213, 1035}, 3, 9, "too small to compute with"},
      {"SI", 2e-308, {804, 1213, 1035}, 3, 9, "too small to compute with"},
      {"in-lbf", 1e-306, {804, 1213, 1035}, 3, 9, "too small to compute with"},
      {"in-lbf", 35, {804, 1213, 1e-310}, 4, 12, "Jz"},
      {"SI", 35, {1e-320, 1213, 1035}, 4, 12, "Jx"},
      {"in-lbf", 1e-50, {804, 1213, 1035}, 3, 9, "span more than double precision resolves"},
      {"SI", 1e-20, {804, 1213, 1035}, 3, 9, "span more than double precision resolves"},
      {"in-lbf", 35, {804, 1213, 1e-20}, 4, 12, "span more than double precision resolves"},
      {"SI", 1e30, {804, 1213, 1035}, 4, 12, "span more than double precision resolves"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    snprintf(text, sizeof text, fmt, bad[i].units, bad[i].mass, bad[i].J[0], bad[i].J[1],
             bad[i].J[2], 1200.0, 1600.0, 1200.0);
    iso_diag d;
    ASSERT_EQ_INT(load_bad("bad.yaml", text, strlen(text), &d), ISO_EPARSE);
    if (d.line != bad[i].line || d.column != bad[i].col || !strstr(d.message, bad[i].msg))
      FAILF("case %zu: %d:%d: %s (expected %d:%d and '%s')", i, d.line, d.column, d.message,
            bad[i].line, bad[i].col, bad[i].msg);
  }
}

static const test_case cases[] = {
    {"yaml_json_same", test_yaml_json_same},
    {"inertia_list", test_inertia_list},
    {"inertia_products", test_inertia_products},
    {"inertia_tensor", test_inertia_tensor},
    {"defaults_fill", test_defaults_fill},
    {"default_names", test_default_names},
    {"damping_q", test_damping_q},
    {"seed_file", test_seed_file},
    {"length_respected", test_length_respected},
    {"many_isolators", test_many_isolators},
    {"diag_positions", test_diag_positions},
    {"diag_files", test_diag_files},
    {"diag_one_line", test_diag_one_line},
    {"body_scale", test_body_scale},
};

TEST_MAIN(cases)
