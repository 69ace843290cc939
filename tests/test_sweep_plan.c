/*
 * test_sweep_plan.c - sweep files (src/sweep/sweep.c): grid order and values, log
 * ranges, latin hypercube strata, case independence, tolerance statistics,
 * fingerprints, design bounds and the order in which a case is applied.
 *
 * Also the checker of the bad sweep files in tests/sweep_inputs/:
 *   test_sweep_plan --input DIR FILE
 * loads DIR/FILE with iso_sweep_load() from DIR and compares the diagnostic
 * with DIR/expected.txt (see tests/run_sweep_input_case.sh).
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "isolayout/problem.h"
#include "isolayout/sweep.h"
#include "test.h"

#define PROBLEMS ISO_SOURCE_DIR "/problems/"

/* ---- helpers ------------------------------------------------------------- */

static char tmp_dir[256];

/* Writes text to a fresh file in a per-process temporary directory and
 * returns its path (static storage, one per call site is enough). */
static const char *write_sweep(const char *name, const char *text)
{
  static char path[512];
  if (!tmp_dir[0]) {
    snprintf(tmp_dir, sizeof tmp_dir, "%s/isolayout-sweep.XXXXXX",
             getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
    if (!mkdtemp(tmp_dir)) {
      FAILF("mkdtemp: %s", strerror(errno));
      exit(1);
    }
  }
  snprintf(path, sizeof path, "%s/%s", tmp_dir, name);
  FILE *f = fopen(path, "w");
  if (!f) {
    FAILF("cannot write %s", path);
    exit(1);
  }
  fputs(text, f);
  fclose(f);
  return path;
}

static void cleanup_tmp(void)
{
  if (!tmp_dir[0])
    return;
  char cmd[400];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmp_dir);
  if (system(cmd) != 0)
    fprintf(stderr, "could not remove %s\n", tmp_dir);
}

static iso_sweep *load_text(const char *name, const char *text)
{
  iso_sweep *s = NULL;
  iso_diag d;
  const char *path = write_sweep(name, text);
  iso_status st = iso_sweep_load(path, &s, &d);
  if (st != ISO_OK)
    FAILF("loading %s: %s:%d:%d: %s", name, d.file, d.line, d.column, d.message);
  return s;
}

/* The sweep text with the base problem's absolute path. */
static const char *with_base(const char *problem, const char *rest)
{
  static char buf[8192];
  snprintf(buf, sizeof buf, "base: %s%s\n%s", PROBLEMS, problem, rest);
  return buf;
}

typedef struct case_out {
  iso_status st;
  double *v;
  iso_model *m;
  iso_design *d;
  char msg[512];
} case_out;

static case_out run_case(const iso_sweep *s, size_t i)
{
  case_out o;
  const iso_problem *p = iso_sweep_base(s);
  o.v = calloc(iso_sweep_column_count(s) + 1, sizeof *o.v);
  o.m = iso_model_clone(iso_problem_model(p));
  o.d = iso_design_clone(iso_problem_design(p));
  o.st = iso_sweep_case(s, i, o.v, o.m, o.d, o.msg, sizeof o.msg);
  return o;
}

static void free_case(case_out *o)
{
  free(o->v);
  iso_model_free(o->m);
  iso_design_free(o->d);
}

static int same_bits(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

static int same_model(const iso_model *a, const iso_model *b)
{
  if (iso_model_mass(a) != iso_model_mass(b))
    return 0;
  double Ja[3][3], Jb[3][3], ca[3], cb[3];
  iso_model_get_inertia(a, Ja);
  iso_model_get_inertia(b, Jb);
  iso_model_get_cg(a, ca);
  iso_model_get_cg(b, cb);
  if (memcmp(Ja, Jb, sizeof Ja) || memcmp(ca, cb, sizeof ca))
    return 0;
  double Ka[6][6], Kb[6][6];
  iso_model_stiffness_matrix(a, Ka);
  iso_model_stiffness_matrix(b, Kb);
  if (memcmp(Ka, Kb, sizeof Ka))
    return 0;
  for (size_t i = 0; i < iso_model_isolator_count(a); i++)
    for (int f = 0; f < ISO_FIELD_COUNT; f++)
      if (!same_bits(iso_model_get_field(a, i, (iso_field)f),
                     iso_model_get_field(b, i, (iso_field)f)))
        return 0;
  return 1;
}

/* ---- grid ---------------------------------------------------------------- */

static void grid_order_two(void)
{
  iso_sweep *s = load_text("g2.yaml", with_base("seed_example1.yaml",
                                                "parameters:\n"
                                                "  - {field: body.mass, values: [30, 35, 40]}\n"
                                                "  - {field: \"*.kz\", range: {from: 1000, to: "
                                                "2000, count: 3}}\n"));
  if (!s)
    return;
  ASSERT_EQ_INT(iso_sweep_case_count(s), 9);
  ASSERT_EQ_INT(iso_sweep_get_plan(s), ISO_PLAN_GRID);
  ASSERT_EQ_INT(iso_sweep_get_action(s), ISO_SWEEP_MODES);
  ASSERT_EQ_INT(iso_sweep_column_count(s), 2);
  ASSERT_TRUE(strcmp(iso_sweep_column_name(s, 0), "body.mass") == 0);
  ASSERT_TRUE(strcmp(iso_sweep_column_name(s, 1), "*.kz") == 0);
  ASSERT_TRUE(iso_sweep_column_name(s, 2) == NULL);
  ASSERT_TRUE(!iso_sweep_is_tolerance(s));
  const double mass[3] = {30, 35, 40}, kz[3] = {1000, 1500, 2000};
  for (size_t i = 0; i < 9; i++) {
    case_out o = run_case(s, i);
    ASSERT_EQ_INT(o.st, ISO_OK);
    ASSERT_TRUE(o.d == NULL);
    ASSERT_TRUE(o.v[0] == mass[i / 3]);
    ASSERT_TRUE(o.v[1] == kz[i % 3]);
    ASSERT_TRUE(iso_model_mass(o.m) == mass[i / 3]);
    for (size_t k = 0; k < 6; k++) {
      ASSERT_TRUE(iso_model_get_field(o.m, k, ISO_FIELD_KZ) == kz[i % 3]);
      ASSERT_TRUE(iso_model_get_field(o.m, k, ISO_FIELD_KX) == 1200); /* untouched */
    }
    free_case(&o);
  }
  /* Out of range. */
  case_out o = run_case(s, 9);
  ASSERT_EQ_INT(o.st, ISO_EINVAL);
  ASSERT_TRUE(strstr(o.msg, "out of range") != NULL);
  free_case(&o);
  iso_sweep_free(s);
}

static void grid_order_three(void)
{
  iso_sweep *s = load_text(
      "g3.yaml", with_base("seed_example1.yaml",
                           "plan: grid\n"
                           "parameters:\n"
                           "  - {field: body.cg.y, values: [-0.5, 0.5]}\n"
                           "  - {field: I3.kx, values: [100, 200, 300]}\n"
                           "  - {field: body.inertia.Jxy, range: {from: 0, to: 30, count: 4}}\n"));
  if (!s)
    return;
  ASSERT_EQ_INT(iso_sweep_case_count(s), 24);
  const double cy[2] = {-0.5, 0.5}, kx[3] = {100, 200, 300}, jxy[4] = {0, 10, 20, 30};
  for (size_t i = 0; i < 24; i++) {
    case_out o = run_case(s, i);
    ASSERT_EQ_INT(o.st, ISO_OK);
    size_t a = i / 12, b = (i / 4) % 3, c = i % 4;
    ASSERT_TRUE(o.v[0] == cy[a]);
    ASSERT_TRUE(o.v[1] == kx[b]);
    ASSERT_NEAR(o.v[2], jxy[c], 1e-12);
    double cg[3], J[3][3];
    iso_model_get_cg(o.m, cg);
    iso_model_get_inertia(o.m, J);
    ASSERT_TRUE(cg[1] == cy[a] && cg[0] == 0 && cg[2] == 0);
    ASSERT_TRUE(iso_model_get_field(o.m, 2, ISO_FIELD_KX) == kx[b]);
    ASSERT_TRUE(iso_model_get_field(o.m, 1, ISO_FIELD_KX) == 1200);
    /* Jxy enters the tensor negated, as in the problem format. */
    ASSERT_TRUE(J[0][1] == -o.v[2] && J[1][0] == -o.v[2]);
    ASSERT_TRUE(J[0][0] == 804 && J[1][1] == 1213 && J[2][2] == 1035);
    free_case(&o);
  }
  iso_sweep_free(s);
}

static void grid_log_range(void)
{
  iso_sweep *s = load_text("glog.yaml",
                           with_base("seed_example1.yaml",
                                     "parameters:\n"
                                     "  - {field: \"*.kz\", range: {from: 500, to: 5000, count: "
                                     "10, scale: log}}\n"
                                     "  - {field: I1.y, range: {from: -1, to: 0.3, count: 7}}\n"));
  if (!s)
    return;
  ASSERT_EQ_INT(iso_sweep_case_count(s), 70);
  for (size_t k = 0; k < 10; k++) {
    case_out o = run_case(s, k * 7);
    double want = k == 0 ? 500 : k == 9 ? 5000 : 500 * pow(5000.0 / 500.0, (double)k / 9.0);
    ASSERT_TRUE(same_bits(o.v[0], want));
    ASSERT_TRUE(o.v[1] == -1);
    free_case(&o);
  }
  case_out o = run_case(s, 9 * 7 + 6);
  ASSERT_TRUE(o.v[0] == 5000 && o.v[1] == 0.3); /* both ends exact */
  free_case(&o);
  for (size_t k = 0; k < 7; k++) {
    o = run_case(s, k);
    double want = k == 6 ? 0.3 : -1 + (0.3 - -1) * ((double)k / 6.0);
    ASSERT_TRUE(same_bits(o.v[1], want));
    ASSERT_TRUE(iso_model_get_field(o.m, 0, ISO_FIELD_Y) == o.v[1]);
    ASSERT_TRUE(iso_model_get_field(o.m, 1, ISO_FIELD_Y) == -3.91);
    free_case(&o);
  }
  iso_sweep_free(s);
}

/* ---- random plans -------------------------------------------------------- */

static void lhs_strata(void)
{
  const size_t N = 257;
  char text[1024];
  snprintf(text, sizeof text,
           "base: %sseed_example1.yaml\nplan: latin_hypercube\nsamples: %zu\nseed: 11\n"
           "parameters:\n"
           "  - {field: body.mass, range: {from: 30, to: 40}}\n"
           "  - {field: \"*.kz\", range: {from: 500, to: 5000, scale: log, count: 3}}\n"
           "  - {field: body.cg.x, values: [1, 2, 3]}\n"
           "  - {field: I2.kx, range: {from: 2000, to: 1000}}\n",
           PROBLEMS, N);
  iso_sweep *s = load_text("lhs.yaml", text);
  if (!s)
    return;
  ASSERT_EQ_INT(iso_sweep_case_count(s), N);
  ASSERT_EQ_INT(iso_sweep_get_plan(s), ISO_PLAN_LATIN_HYPERCUBE);
  int *used = calloc(3 * N, sizeof *used);
  size_t picks[3] = {0, 0, 0};
  for (size_t i = 0; i < N; i++) {
    case_out o = run_case(s, i);
    ASSERT_EQ_INT(o.st, ISO_OK);
    double u[3] = {(o.v[0] - 30) / 10, log(o.v[1] / 500) / log(10.0), (o.v[3] - 2000) / -1000};
    for (int p = 0; p < 3; p++) {
      ASSERT_TRUE(u[p] >= 0 && u[p] < 1);
      long k = (long)floor(u[p] * (double)N);
      if (k >= 0 && k < (long)N)
        used[(size_t)p * N + (size_t)k]++;
    }
    ASSERT_TRUE(o.v[2] == 1 || o.v[2] == 2 || o.v[2] == 3);
    picks[(int)o.v[2] - 1]++;
    free_case(&o);
  }
  for (int p = 0; p < 3; p++)
    for (size_t k = 0; k < N; k++)
      if (used[(size_t)p * N + k] != 1) {
        FAILF("parameter %d stratum %zu used %d times", p, k, used[(size_t)p * N + k]);
        break;
      }
  for (int k = 0; k < 3; k++)
    ASSERT_TRUE(picks[k] > N / 6); /* each value picked (about N/3 times) */
  free(used);
  iso_sweep_free(s);
}

static void mc_independent(void)
{
  const char *text =
      "plan: monte_carlo\nsamples: 50\nseed: 3\n"
      "parameters:\n"
      "  - {field: body.mass, range: {from: 30, to: 40}}\n"
      "  - {field: \"*.kz\", values: [1000, 3000]}\n"
      "  - {field: \"*.kz\", tolerance: {relative: 0.2}}\n"
      "  - {field: I3.kx, tolerance: {relative: 0.1, distribution: uniform}}\n"
      "  - {field: I4.x, values: [-6, -5, -4]}\n";
  iso_sweep *s = load_text("mc.yaml", with_base("seed_example1.yaml", text));
  if (!s)
    return;
  size_t nc = iso_sweep_column_count(s), n = iso_sweep_case_count(s);
  ASSERT_EQ_INT(nc, 1 + 1 + 6 + 1 + 1);
  ASSERT_TRUE(iso_sweep_is_tolerance(s));
  /* Alone, each from a fresh clone. */
  double *alone = calloc(n * nc, sizeof *alone);
  iso_model **models = calloc(n, sizeof *models);
  for (size_t i = 0; i < n; i++) {
    case_out o = run_case(s, i);
    ASSERT_EQ_INT(o.st, ISO_OK);
    memcpy(alone + i * nc, o.v, nc * sizeof *o.v);
    models[i] = o.m;
    o.m = NULL;
    free_case(&o);
  }
  /* In order and in reverse, reusing one model: the same bits. */
  const iso_problem *p = iso_sweep_base(s);
  double *v = calloc(nc, sizeof *v);
  for (int pass = 0; pass < 2; pass++) {
    iso_model *m = iso_model_clone(iso_problem_model(p));
    for (size_t k = 0; k < n; k++) {
      size_t i = pass ? n - 1 - k : k;
      char msg[256];
      ASSERT_EQ_INT(iso_sweep_case(s, i, v, m, NULL, msg, sizeof msg), ISO_OK);
      if (memcmp(v, alone + i * nc, nc * sizeof *v) != 0)
        FAILF("case %zu differs in pass %d", i, pass);
      if (!same_model(m, models[i]))
        FAILF("case %zu's model differs in pass %d", i, pass);
    }
    iso_model_free(m);
  }
  /* values NULL is allowed (the model is still set). */
  iso_model *m = iso_model_clone(iso_problem_model(p));
  ASSERT_EQ_INT(iso_sweep_case(s, 7, NULL, m, NULL, NULL, 0), ISO_OK);
  ASSERT_TRUE(same_model(m, models[7]));
  iso_model_free(m);
  /* A tolerance multiplies the value an earlier parameter set (file order). */
  ASSERT_TRUE(strcmp(iso_sweep_column_name(s, 1), "*.kz") == 0);
  ASSERT_TRUE(strcmp(iso_sweep_column_name(s, 2), "I1.kz") == 0);
  ASSERT_TRUE(strcmp(iso_sweep_column_name(s, 7), "I6.kz") == 0);
  ASSERT_TRUE(strcmp(iso_sweep_column_name(s, 8), "I3.kx") == 0);
  ASSERT_TRUE(strcmp(iso_sweep_column_name(s, 9), "I4.x") == 0);
  int seen[2] = {0, 0};
  for (size_t i = 0; i < n; i++) {
    const double *c = alone + i * nc;
    ASSERT_TRUE(c[1] == 1000 || c[1] == 3000);
    seen[c[1] == 3000]++;
    for (size_t k = 0; k < 6; k++) {
      ASSERT_TRUE(iso_model_get_field(models[i], k, ISO_FIELD_KZ) == c[2 + k]);
      ASSERT_TRUE(c[2 + k] != c[1] && fabs(c[2 + k] / c[1] - 1) < 0.2 * 6 / 3);
    }
    ASSERT_TRUE(iso_model_get_field(models[i], 2, ISO_FIELD_KX) == c[8]);
    ASSERT_TRUE(c[8] >= 1200 * 0.9 && c[8] < 1200 * 1.1);
    ASSERT_TRUE(iso_model_get_field(models[i], 3, ISO_FIELD_X) == c[9]);
    ASSERT_TRUE(iso_model_mass(models[i]) == c[0] && c[0] >= 30 && c[0] < 40);
  }
  ASSERT_TRUE(seen[0] > 5 && seen[1] > 5);
  /* A different seed gives different cases. */
  char other[8192];
  snprintf(other, sizeof other, "%s", with_base("seed_example1.yaml", text));
  char *seed = strstr(other, "seed: 3");
  seed[6] = '4';
  iso_sweep *s2 = load_text("mc2.yaml", other);
  if (s2) {
    case_out o = run_case(s2, 0);
    ASSERT_TRUE(o.v[0] != alone[0]);
    free_case(&o);
    iso_sweep_free(s2);
  }
  for (size_t i = 0; i < n; i++)
    iso_model_free(models[i]);
  free(models);
  free(alone);
  free(v);
  iso_sweep_free(s);
}

/* The mean and standard deviation of case values over columns [c0, c1). */
static void column_stats(const iso_sweep *s, size_t cases, size_t c0, size_t c1,
                         const double *nominal, double *mean, double *sd, double *lo, double *hi)
{
  const iso_problem *p = iso_sweep_base(s);
  iso_model *m = iso_model_clone(iso_problem_model(p));
  size_t nc = iso_sweep_column_count(s);
  double *v = calloc(nc, sizeof *v);
  double sum = 0, sum2 = 0;
  *lo = INFINITY;
  *hi = -INFINITY;
  for (size_t i = 0; i < cases; i++) {
    iso_status st = iso_sweep_case(s, i, v, m, NULL, NULL, 0);
    if (st != ISO_OK) {
      FAILF("case %zu: %s", i, iso_status_name(st));
      break;
    }
    for (size_t c = c0; c < c1; c++) {
      double f = v[c] / nominal[c - c0];
      sum += f;
      sum2 += f * f;
      if (f < *lo)
        *lo = f;
      if (f > *hi)
        *hi = f;
    }
  }
  double n = (double)cases * (double)(c1 - c0);
  *mean = sum / n;
  *sd = sqrt((sum2 - n * *mean * *mean) / (n - 1));
  free(v);
  iso_model_free(m);
}

static void tolerance_normal_stats(void)
{
  iso_sweep *s = NULL;
  iso_diag d;
  ASSERT_EQ_INT(iso_sweep_tolerance(PROBLEMS "seed_example1.yaml", 0.15, 0, 20000, 5, &s, &d),
                ISO_OK);
  if (!s)
    return;
  ASSERT_EQ_INT(iso_sweep_case_count(s), 20000);
  ASSERT_EQ_INT(iso_sweep_column_count(s), 18);
  ASSERT_TRUE(iso_sweep_is_tolerance(s));
  ASSERT_EQ_INT(iso_sweep_get_action(s), ISO_SWEEP_MODES);
  ASSERT_EQ_INT(iso_sweep_get_plan(s), ISO_PLAN_MONTE_CARLO);
  static const char *const names[3] = {"kx", "ky", "kz"};
  for (size_t c = 0; c < 18; c++) {
    char want[16];
    snprintf(want, sizeof want, "I%zu.%s", c / 3 + 1, names[c % 3]);
    ASSERT_TRUE(strcmp(iso_sweep_column_name(s, c), want) == 0);
  }
  double nominal[18];
  for (size_t c = 0; c < 18; c++)
    nominal[c] = (c % 3 == 1) ? 1600 : 1200;
  double mean, sd, lo, hi;
  /* All 360,000 factors: mean 1 +- 8.3e-5, sd 0.05 +- 5.9e-5 (1 sigma). */
  column_stats(s, 20000, 0, 18, nominal, &mean, &sd, &lo, &hi);
  ASSERT_NEAR(mean, 1.0, 5e-4);
  ASSERT_NEAR(sd, 0.05, 5e-4);
  ASSERT_TRUE(lo < 1 - 0.15 * 0.9 && hi > 1 + 0.15 * 0.9); /* about 3 sigma is reached */
  /* Each field alone (20,000 draws: mean +- 3.5e-4, sd +- 2.5e-4). */
  for (size_t c = 0; c < 18; c += 5) {
    column_stats(s, 20000, c, c + 1, nominal + c, &mean, &sd, &lo, &hi);
    ASSERT_NEAR(mean, 1.0, 1.6e-3);
    ASSERT_NEAR(sd, 0.05, 1.2e-3);
  }
  iso_sweep_free(s);
}

static void tolerance_uniform_bounds(void)
{
  iso_sweep *s = NULL;
  iso_diag d;
  ASSERT_EQ_INT(iso_sweep_tolerance(PROBLEMS "seed_example1.yaml", 0.1, 1, 20000, 9, &s, &d),
                ISO_OK);
  if (!s)
    return;
  double nominal[18];
  for (size_t c = 0; c < 18; c++)
    nominal[c] = (c % 3 == 1) ? 1600 : 1200;
  double mean, sd, lo, hi;
  column_stats(s, 20000, 0, 18, nominal, &mean, &sd, &lo, &hi);
  ASSERT_TRUE(lo >= 0.9 && hi < 1.1);
  ASSERT_TRUE(lo < 0.9005 && hi > 1.0995); /* the whole interval is used */
  ASSERT_NEAR(mean, 1.0, 5e-4);
  ASSERT_NEAR(sd, 0.1 / sqrt(3.0), 5e-4);
  iso_sweep_free(s);
}

/* iso_sweep_tolerance() is the sweep file it describes. */
static void tolerance_equals_file(void)
{
  iso_sweep *a = NULL;
  iso_diag d;
  ASSERT_EQ_INT(iso_sweep_tolerance(PROBLEMS "seed_example2.yaml", 0.2, 0, 40, 77, &a, &d),
                ISO_OK);
  iso_sweep *b = load_text("tol.yaml",
                           with_base("seed_example2.yaml",
                                     "action: modes\nplan: monte_carlo\nsamples: 40\nseed: 77\n"
                                     "parameters:\n"
                                     "  - {field: \"*.k*\", tolerance: {relative: 0.2, "
                                     "distribution: normal}}\n"));
  if (!a || !b) {
    iso_sweep_free(a);
    iso_sweep_free(b);
    return;
  }
  ASSERT_EQ_INT(iso_sweep_column_count(a), iso_sweep_column_count(b));
  for (size_t i = 0; i < 40; i++) {
    case_out x = run_case(a, i), y = run_case(b, i);
    ASSERT_TRUE(memcmp(x.v, y.v, iso_sweep_column_count(a) * sizeof(double)) == 0);
    ASSERT_TRUE(same_model(x.m, y.m));
    free_case(&x);
    free_case(&y);
  }
  iso_sweep_free(a);
  iso_sweep_free(b);
  /* Bad settings. */
  ASSERT_EQ_INT(iso_sweep_tolerance(PROBLEMS "seed_example2.yaml", 0, 0, 40, 1, &a, &d),
                ISO_EINVAL);
  ASSERT_TRUE(a == NULL && strstr(d.message, "(0, 1)") != NULL);
  ASSERT_EQ_INT(iso_sweep_tolerance(PROBLEMS "seed_example2.yaml", 0.1, 0, 0, 1, &a, &d),
                ISO_EINVAL);
  ASSERT_EQ_INT(iso_sweep_tolerance(PROBLEMS "no_such_problem.yaml", 0.1, 0, 10, 1, &a, &d),
                ISO_EIO);
  ASSERT_TRUE(strcmp(d.file, PROBLEMS "no_such_problem.yaml") == 0);
  ASSERT_TRUE(d.line == 1 && d.column == 1 && strstr(d.message, "cannot open") != NULL);
}

/* Every diagnostic of a tolerance study names a real place: the problem
 * file at the error's own line and column, or 1:1 (an argument out of
 * range, a file that cannot be read), never 0:0; and a path that is not
 * valid YAML text (a 0xff byte, quotes, a backslash) is just a path. */
static void tolerance_diagnostics_positioned(void)
{
  iso_sweep *a = NULL;
  iso_diag d;
  ASSERT_EQ_INT(iso_sweep_tolerance(PROBLEMS "seed_example2.yaml", 0.1, 0, 200000000, 1, &a, &d),
                ISO_EINVAL);
  ASSERT_TRUE(strstr(d.message, "samples") != NULL);
  ASSERT_TRUE(d.line == 1 && d.column == 1);
  ASSERT_EQ_INT(iso_sweep_tolerance(PROBLEMS "seed_example2.yaml", 1.5, 0, 10, 1, &a, &d),
                ISO_EINVAL);
  ASSERT_TRUE(d.line == 1 && d.column == 1);
  /* an error inside the problem: its own position */
  const char *bad = write_sweep("bad_problem.yaml",
                                "units: SI\nbody: {mass: 1, inertia: {Jx: 1, Jy: 1, Jz: 1}, "
                                "cg: [0, 0, 0]}\nisolators: []\n");
  ASSERT_EQ_INT(iso_sweep_tolerance(bad, 0.1, 0, 10, 1, &a, &d), ISO_EPARSE);
  ASSERT_TRUE(strcmp(d.file, bad) == 0);
  ASSERT_EQ_INT(d.line, 3);
  ASSERT_EQ_INT(d.column, 12);
  /* paths that YAML would have to quote or cannot hold */
  static const char *const names[] = {"odd\xff" "name.yaml", "q\"uo\\te.yaml", "tab\tname.yaml"};
  char src[600];
  snprintf(src, sizeof src, "%s", PROBLEMS "seed_example2.yaml");
  FILE *in = fopen(src, "rb");
  char buf[65536];
  size_t len = in ? fread(buf, 1, sizeof buf, in) : 0;
  if (in)
    fclose(in);
  ASSERT_TRUE(len > 0);
  for (size_t k = 0; k < sizeof names / sizeof names[0]; k++) {
    const char *path = write_sweep(names[k], "");
    FILE *f = fopen(path, "wb");
    ASSERT_TRUE(f && fwrite(buf, 1, len, f) == len);
    if (f)
      fclose(f);
    iso_status st = iso_sweep_tolerance(path, 0.1, 0, 10, 1, &a, &d);
    if (st != ISO_OK)
      FAILF("tolerance study of '%s': %s:%d:%d: %s", names[k], d.file, d.line, d.column,
            d.message);
    if (a) {
      ASSERT_EQ_INT(iso_sweep_case_count(a), 10);
      iso_sweep_free(a);
      a = NULL;
    }
  }
}

static void negative_stiffness_fails(void)
{
  iso_sweep *s = load_text("neg.yaml", with_base("seed_example1.yaml",
                                                 "parameters:\n"
                                                 "  - {field: I2.kz, values: [100, -5]}\n"
                                                 "  - {field: body.mass, values: [0, 35]}\n"));
  if (!s)
    return;
  case_out o = run_case(s, 0); /* kz 100, mass 0 */
  ASSERT_EQ_INT(o.st, ISO_ERANGE);
  ASSERT_TRUE(strstr(o.msg, "body.mass") != NULL);
  ASSERT_TRUE(o.v[0] == 100 && o.v[1] == 0);
  free_case(&o);
  o = run_case(s, 2); /* kz -5: the first failure is reported */
  ASSERT_EQ_INT(o.st, ISO_ERANGE);
  ASSERT_TRUE(strstr(o.msg, "kz of I2 must be >= 0, got -5") != NULL);
  ASSERT_TRUE(o.v[0] == -5 && o.v[1] == 0);
  free_case(&o);
  o = run_case(s, 1);
  ASSERT_EQ_INT(o.st, ISO_OK);
  ASSERT_TRUE(o.msg[0] == '\0');
  free_case(&o);
  iso_sweep_free(s);
  /* A tolerance that makes a stiffness negative fails the case (normal,
   * 3 sigma = 0.99: P(factor < 0) = P(z < -3.03), about 1 in 800). */
  s = load_text("negtol.yaml", with_base("seed_example1.yaml",
                                         "plan: monte_carlo\nsamples: 8000\n"
                                         "parameters:\n"
                                         "  - {field: \"*.kz\", values: [1]}\n"
                                         "  - {field: I2.kz, tolerance: {relative: 0.99}}\n"));
  if (!s)
    return;
  size_t failed = 0;
  iso_model *m = iso_model_clone(iso_problem_model(iso_sweep_base(s)));
  for (size_t i = 0; i < 8000; i++) {
    double v[2];
    char msg[256];
    iso_status st = iso_sweep_case(s, i, v, m, NULL, msg, sizeof msg);
    ASSERT_TRUE(v[0] == 1);
    if (v[1] < 0) {
      failed++;
      ASSERT_EQ_INT(st, ISO_ERANGE);
      ASSERT_TRUE(strstr(msg, "kz of I2 must be >= 0, got -") != NULL);
    } else {
      ASSERT_EQ_INT(st, ISO_OK);
      ASSERT_TRUE(iso_model_get_field(m, 1, ISO_FIELD_KZ) == v[1]);
    }
  }
  ASSERT_TRUE(failed >= 2 && failed <= 30);
  iso_model_free(m);
  iso_sweep_free(s);
}

/* Two parameters may not fill the same column. */
static void column_twice(void)
{
  iso_sweep *s = NULL;
  iso_diag d;
  const char *path = write_sweep("twice.yaml",
                                 with_base("seed_example1.yaml",
                                           "plan: monte_carlo\nsamples: 4\n"
                                           "parameters:\n"
                                           "  - {field: \"*.kz\", tolerance: {relative: 0.1}}\n"
                                           "  - {field: \"*.k*\", tolerance: {relative: 0.1}}\n"));
  ASSERT_EQ_INT(iso_sweep_load(path, &s, &d), ISO_EPARSE);
  ASSERT_TRUE(s == NULL);
  ASSERT_TRUE(strstr(d.message, "column 'I1.kz' is set by two parameters (1 and 2)") != NULL);
  ASSERT_EQ_INT(d.line, 6);
  ASSERT_EQ_INT(d.column, 13);
}

static void limits_and_damping(void)
{
  iso_sweep *s = load_text("lim.yaml",
                           with_base("avionics_environments.yaml",
                                     "action: response\n"
                                     "parameters:\n"
                                     "  - {field: \"*.sway_space\", values: [0.004, 0.008]}\n"
                                     "  - {field: FR.rated_load, values: [150]}\n"
                                     "  - {field: damping.ratio, values: [0.05, 0.2]}\n"));
  if (!s)
    return;
  ASSERT_EQ_INT(iso_sweep_case_count(s), 4);
  ASSERT_EQ_INT(iso_sweep_get_action(s), ISO_SWEEP_RESPONSE);
  case_out o = run_case(s, 3);
  ASSERT_EQ_INT(o.st, ISO_OK);
  double rated, sway, z[6];
  iso_model_get_isolator_limits(o.m, 1, &rated, &sway);
  ASSERT_TRUE(rated == 150 && sway == 0.008);
  iso_model_get_isolator_limits(o.m, 0, &rated, &sway);
  ASSERT_TRUE(rated == 180 && sway == 0.008);
  ASSERT_EQ_INT(iso_model_get_damping(o.m, z), ISO_OK);
  for (int j = 0; j < 6; j++)
    ASSERT_TRUE(z[j] == 0.2);
  ASSERT_TRUE(o.d != NULL);
  free_case(&o);
  iso_sweep_free(s);
}

/* ---- fingerprint --------------------------------------------------------- */

static void fingerprint_changes(void)
{
  /* A private copy of a base problem, so it can be changed. */
  FILE *src = fopen(PROBLEMS "seed_example1.yaml", "r");
  ASSERT_TRUE(src != NULL);
  if (!src)
    return;
  static char base[8192];
  size_t n = fread(base, 1, sizeof base - 1, src);
  fclose(src);
  base[n] = '\0';
  write_sweep("fp_base.yaml", base);
  const char *sweep = "base: fp_base.yaml\nparameters:\n  - {field: body.mass, values: [1, 2]}\n";
  iso_sweep *a = load_text("fp.yaml", sweep);
  iso_sweep *b = load_text("fp.yaml", sweep);
  iso_sweep *c = load_text("fp.yaml",
                           "base: fp_base.yaml\nparameters:\n  - {field: body.mass, values: [1, 3]}\n");
  /* The base changes (a comment is enough). */
  static char base2[8300];
  snprintf(base2, sizeof base2, "%s# changed\n", base);
  write_sweep("fp_base.yaml", base2);
  iso_sweep *e = load_text("fp.yaml", sweep);
  if (a && b && c && e) {
    ASSERT_TRUE(iso_sweep_fingerprint(a) == iso_sweep_fingerprint(b));
    ASSERT_TRUE(iso_sweep_fingerprint(a) != iso_sweep_fingerprint(c));
    ASSERT_TRUE(iso_sweep_fingerprint(a) != iso_sweep_fingerprint(e));
  }
  iso_sweep_free(a);
  iso_sweep_free(b);
  iso_sweep_free(c);
  iso_sweep_free(e);
  /* Tolerance studies: the settings and the problem, not the path. */
  iso_diag d;
  iso_sweep *t[6] = {NULL};
  char abs_path[600], rel_path[600];
  snprintf(abs_path, sizeof abs_path, "%s/fp_base.yaml", tmp_dir);
  char cwd[512];
  ASSERT_TRUE(getcwd(cwd, sizeof cwd) != NULL);
  ASSERT_TRUE(chdir(tmp_dir) == 0);
  snprintf(rel_path, sizeof rel_path, "fp_base.yaml");
  ASSERT_EQ_INT(iso_sweep_tolerance(abs_path, 0.1, 0, 10, 1, &t[0], &d), ISO_OK);
  ASSERT_EQ_INT(iso_sweep_tolerance(rel_path, 0.1, 0, 10, 1, &t[1], &d), ISO_OK);
  ASSERT_TRUE(chdir(cwd) == 0);
  ASSERT_EQ_INT(iso_sweep_tolerance(abs_path, 0.2, 0, 10, 1, &t[2], &d), ISO_OK);
  ASSERT_EQ_INT(iso_sweep_tolerance(abs_path, 0.1, 1, 10, 1, &t[3], &d), ISO_OK);
  ASSERT_EQ_INT(iso_sweep_tolerance(abs_path, 0.1, 0, 11, 1, &t[4], &d), ISO_OK);
  ASSERT_EQ_INT(iso_sweep_tolerance(abs_path, 0.1, 0, 10, 2, &t[5], &d), ISO_OK);
  if (t[0] && t[1] && t[2] && t[3] && t[4] && t[5]) {
    ASSERT_TRUE(iso_sweep_fingerprint(t[0]) == iso_sweep_fingerprint(t[1]));
    for (int k = 2; k < 6; k++)
      ASSERT_TRUE(iso_sweep_fingerprint(t[0]) != iso_sweep_fingerprint(t[k]));
  }
  write_sweep("fp_base.yaml", base);
  iso_sweep *u = NULL;
  ASSERT_EQ_INT(iso_sweep_tolerance(abs_path, 0.1, 0, 10, 1, &u, &d), ISO_OK);
  if (u && t[0])
    ASSERT_TRUE(iso_sweep_fingerprint(u) != iso_sweep_fingerprint(t[0]));
  iso_sweep_free(u);
  for (int k = 0; k < 6; k++)
    iso_sweep_free(t[k]);
}

/* ---- designs ------------------------------------------------------------- */

static void design_clone_bounds(void)
{
  iso_problem *p = NULL;
  iso_diag d;
  ASSERT_EQ_INT(iso_problem_load(PROBLEMS "seed_band_study.yaml", &p, &d), ISO_OK);
  if (!p)
    return;
  const iso_design *bd = iso_problem_design(p);
  iso_design *c = iso_design_clone(bd);
  ASSERT_TRUE(c != NULL);
  ASSERT_TRUE(iso_design_clone(NULL) == NULL);
  ASSERT_EQ_INT(iso_design_variable_count(c), iso_design_variable_count(bd));
  ASSERT_EQ_INT(iso_design_goal_count(c), iso_design_goal_count(bd));
  for (size_t i = 0; i < iso_design_variable_count(bd); i++) {
    const iso_variable *a = iso_design_variable(bd, i), *b = iso_design_variable(c, i);
    ASSERT_TRUE(strcmp(a->name, b->name) == 0 && a->name != b->name);
    ASSERT_TRUE(a->n_links == b->n_links && a->links != b->links);
    ASSERT_TRUE(memcmp(a->links, b->links, a->n_links * sizeof *a->links) == 0);
    ASSERT_TRUE(a->lo == b->lo && a->hi == b->hi && a->start == b->start);
  }
  ASSERT_TRUE(strcmp(iso_design_settings(c)->algorithm, iso_design_settings(bd)->algorithm) == 0);
  /* kz: bounds [300, 4000], start 1200 (the layout's value). */
  ASSERT_TRUE(strcmp(iso_design_variable(c, 6)->name, "kz") == 0);
  ASSERT_EQ_INT(iso_design_set_bounds(c, 6, 1500, 3000), ISO_OK);
  ASSERT_TRUE(iso_design_variable(c, 6)->start == 1500);
  ASSERT_TRUE(iso_design_variable(c, 6)->lo == 1500 && iso_design_variable(c, 6)->hi == 3000);
  ASSERT_EQ_INT(iso_design_set_bounds(c, 6, 100, 1000), ISO_OK);
  ASSERT_TRUE(iso_design_variable(c, 6)->start == 1000);
  ASSERT_EQ_INT(iso_design_set_bounds(c, 6, 5, 5), ISO_ERANGE);
  ASSERT_EQ_INT(iso_design_set_bounds(c, 6, -5, 5), ISO_ERANGE); /* negative stiffness */
  ASSERT_EQ_INT(iso_design_set_bounds(c, 6, 0, NAN), ISO_ERANGE);
  ASSERT_EQ_INT(iso_design_set_bounds(c, 99, 0, 1), ISO_EINVAL);
  ASSERT_EQ_INT(iso_design_set_bounds(c, 3, -5, 5), ISO_OK); /* yp drives y: any sign */
  ASSERT_TRUE(iso_design_variable(bd, 6)->lo == 300); /* the original is untouched */
  /* The clone applies like the original. */
  iso_model *m1 = iso_model_clone(iso_problem_model(p)), *m2 = iso_model_clone(iso_problem_model(p));
  double x[7] = {4, 5, 6, -2, 1000, 1100, 1200};
  ASSERT_EQ_INT(iso_design_apply(bd, x, m1), ISO_OK);
  ASSERT_EQ_INT(iso_design_apply(c, x, m2), ISO_OK);
  ASSERT_TRUE(same_model(m1, m2));
  iso_model_free(m1);
  iso_model_free(m2);
  iso_design_free(c);
  iso_design_free(NULL);
  iso_problem_free(p);
}

/* Bounds sweeps clamp the start; the start drives its fields, then swept
 * fields override (action modes); with the base at its start otherwise. */
static void design_case_order(void)
{
  iso_sweep *s = load_text("dz.yaml",
                           with_base("seed_band_study.yaml",
                                     "parameters:\n"
                                     "  - {field: design.kz.lo, values: [100, 1500, 2500]}\n"
                                     "  - {field: design.kz.hi, values: [4000, 2000]}\n"
                                     "  - {field: I2.kz, values: [777]}\n"));
  if (!s)
    return;
  ASSERT_EQ_INT(iso_sweep_case_count(s), 6);
  const double want_start[6] = {1200, 1200, 1500, 1500, 2500, -1};
  for (size_t i = 0; i < 6; i++) {
    case_out o = run_case(s, i);
    if (i == 5) { /* [2500, 2000]: empty bounds */
      ASSERT_EQ_INT(o.st, ISO_ERANGE);
      ASSERT_TRUE(strstr(o.msg, "design.kz: bounds [2500, 2000] are empty") != NULL);
      free_case(&o);
      continue;
    }
    ASSERT_EQ_INT(o.st, ISO_OK);
    const iso_variable *kz = iso_design_variable(o.d, 6);
    ASSERT_TRUE(kz->lo == o.v[0] && kz->hi == o.v[1]);
    ASSERT_TRUE(kz->start == want_start[i]);
    for (size_t k = 0; k < 6; k++)
      ASSERT_TRUE(iso_model_get_field(o.m, k, ISO_FIELD_KZ) == (k == 1 ? 777 : want_start[i]));
    free_case(&o);
  }
  /* Reusing m and d after an "optimizer" moved the driven fields: the case
   * is the same as from fresh clones. */
  const iso_problem *p = iso_sweep_base(s);
  iso_model *m = iso_model_clone(iso_problem_model(p));
  iso_design *d = iso_design_clone(iso_problem_design(p));
  double v[3], x[7] = {8, 7, 9, -5, 3000, 3000, 3000};
  for (size_t i = 0; i < 5; i++) {
    ASSERT_EQ_INT(iso_design_apply(d, x, m), ISO_OK);
    ASSERT_EQ_INT(iso_sweep_case(s, 4 - i, v, m, d, NULL, 0), ISO_OK);
    case_out o = run_case(s, 4 - i);
    ASSERT_TRUE(same_model(m, o.m));
    ASSERT_TRUE(iso_design_variable(d, 6)->start == iso_design_variable(o.d, 6)->start);
    free_case(&o);
  }
  iso_model_free(m);
  iso_design_free(d);
  iso_sweep_free(s);

  /* A tolerance on a driven field multiplies the start's value. */
  s = load_text("dt.yaml", with_base("seed_band_study.yaml",
                                     "plan: monte_carlo\nsamples: 5\n"
                                     "parameters:\n"
                                     "  - {field: design.kz.lo, values: [2000]}\n"
                                     "  - {field: \"*.kz\", tolerance: {relative: 0.1}}\n"));
  if (!s)
    return;
  for (size_t i = 0; i < 5; i++) {
    case_out o = run_case(s, i);
    ASSERT_EQ_INT(o.st, ISO_OK);
    for (size_t k = 0; k < 6; k++) {
      double kz = iso_model_get_field(o.m, k, ISO_FIELD_KZ);
      ASSERT_TRUE(kz == o.v[1 + k]);
      ASSERT_TRUE(fabs(kz / 2000 - 1) < 0.1 * 2 && kz != 2000);
    }
    ASSERT_TRUE(iso_model_get_field(o.m, 0, ISO_FIELD_KX) == 1200); /* start, not swept */
    free_case(&o);
  }
  iso_sweep_free(s);

  /* Optimize: bounds may be swept; the model is at the clamped start. */
  s = load_text("do.yaml", with_base("seed_band_study.yaml",
                                     "action: optimize\n"
                                     "parameters:\n"
                                     "  - {field: design.xa.hi, values: [4, 9]}\n"
                                     "  - {field: body.mass, values: [30]}\n"));
  if (!s)
    return;
  ASSERT_EQ_INT(iso_sweep_get_action(s), ISO_SWEEP_OPTIMIZE);
  case_out o = run_case(s, 0);
  ASSERT_EQ_INT(o.st, ISO_OK);
  ASSERT_TRUE(iso_design_variable(o.d, 0)->start == 4);       /* 5 clamped into [3, 4] */
  ASSERT_TRUE(iso_model_get_field(o.m, 0, ISO_FIELD_X) == 4); /* I1.x = xa */
  ASSERT_TRUE(iso_model_get_field(o.m, 3, ISO_FIELD_X) == -4); /* I4.x = -xa */
  ASSERT_TRUE(iso_model_mass(o.m) == 30);
  free_case(&o);
  /* d may be NULL: the model is the same. */
  iso_model *m2 = iso_model_clone(iso_problem_model(iso_sweep_base(s)));
  double v2[2];
  ASSERT_EQ_INT(iso_sweep_case(s, 0, v2, m2, NULL, NULL, 0), ISO_OK);
  ASSERT_TRUE(iso_model_get_field(m2, 0, ISO_FIELD_X) == 4);
  iso_model_free(m2);
  iso_sweep_free(s);
}

/* ---- bad sweep files (tests/sweep_inputs) ---------------------------------- */

static int check_input(const char *dir, const char *file)
{
  char manifest[1024];
  snprintf(manifest, sizeof manifest, "%s/expected.txt", dir);
  FILE *f = fopen(manifest, "r");
  if (!f) {
    fprintf(stderr, "FAIL: cannot read %s\n", manifest);
    return 1;
  }
  char line[2048], want_file[512] = "", want_msg[1024] = "";
  int want_line = 0, want_col = 0, found = 0;
  while (fgets(line, sizeof line, f)) {
    if (line[0] == '#' || line[0] == '\n')
      continue;
    line[strcspn(line, "\n")] = '\0';
    char name[512];
    int off = 0;
    if (sscanf(line, "%511s %d %d %n", name, &want_line, &want_col, &off) < 3 || !off)
      continue;
    char *at = strchr(name, '@');
    const char *reported = name;
    if (at) {
      *at = '\0';
      reported = at + 1;
    }
    if (strcmp(name, file) == 0) {
      snprintf(want_file, sizeof want_file, "%s", reported);
      snprintf(want_msg, sizeof want_msg, "%s", line + off);
      found = 1;
      break;
    }
  }
  fclose(f);
  if (!found) {
    fprintf(stderr, "FAIL: no line for '%s' in %s\n", file, manifest);
    return 1;
  }
  if (chdir(dir) != 0) {
    fprintf(stderr, "FAIL: cannot enter %s\n", dir);
    return 1;
  }
  iso_sweep *s = NULL;
  iso_diag d;
  memset(&d, 0, sizeof d);
  iso_status st = iso_sweep_load(file, &s, &d);
  printf("== iso_sweep_load(%s): %s; %s:%d:%d: error: %s\n", file, iso_status_name(st), d.file,
         d.line, d.column, d.message);
  int bad = 0;
  if (st == ISO_OK || s) {
    fprintf(stderr, "FAIL: the sweep loaded\n");
    iso_sweep_free(s);
    return 1;
  }
  if (st != ISO_EPARSE && st != ISO_EIO) {
    fprintf(stderr, "FAIL: status %s, expected ISO_EPARSE or ISO_EIO\n", iso_status_name(st));
    bad++;
  }
  if (strcmp(d.file, want_file) != 0) {
    fprintf(stderr, "FAIL: file '%s', expected '%s'\n", d.file, want_file);
    bad++;
  }
  if (d.line != want_line || d.column != want_col) {
    fprintf(stderr, "FAIL: at %d:%d, expected %d:%d\n", d.line, d.column, want_line, want_col);
    bad++;
  }
  if (!strstr(d.message, want_msg)) {
    fprintf(stderr, "FAIL: the message does not contain '%s'\n", want_msg);
    bad++;
  }
  if (strchr(d.message, '\n')) {
    fprintf(stderr, "FAIL: the message has a newline\n");
    bad++;
  }
  return bad ? 1 : 0;
}

static const test_case cases[] = {
    {"grid_order_two", grid_order_two},
    {"grid_order_three", grid_order_three},
    {"grid_log_range", grid_log_range},
    {"lhs_strata", lhs_strata},
    {"mc_independent", mc_independent},
    {"tolerance_normal_stats", tolerance_normal_stats},
    {"tolerance_uniform_bounds", tolerance_uniform_bounds},
    {"tolerance_equals_file", tolerance_equals_file},
    {"tolerance_diagnostics_positioned", tolerance_diagnostics_positioned},
    {"negative_stiffness_fails", negative_stiffness_fails},
    {"column_twice", column_twice},
    {"limits_and_damping", limits_and_damping},
    {"fingerprint_changes", fingerprint_changes},
    {"design_clone_bounds", design_clone_bounds},
    {"design_case_order", design_case_order},
};

int main(int argc, char **argv)
{
  if (argc == 4 && strcmp(argv[1], "--input") == 0)
    return check_input(argv[2], argv[3]);
  int rc = test_main(cases, sizeof cases / sizeof cases[0], argc, argv);
  cleanup_tmp();
  return rc;
}
