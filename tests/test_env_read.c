/*
 * test_env_read.c - the environments section and the isolator limits as
 * the loader reads them: the values of every kind, time-history CSVs
 * (header, comments, blank lines, CRLF, a byte-order mark; paths relative
 * to the problem file), the lookup functions, and the write -> read round
 * trip bit for bit.  Bad input is tested file by file in tests/env_inputs;
 * here, a mutation sweep checks that nothing crashes or leaks (run under
 * the ASan build).  Cases are listed in tests/env_read.cmake.
 */
#include <errno.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "isolayout.h"
#include "isolayout/environment.h"
#include "isolayout/report.h"
#include "test.h"

/* ---- helpers ------------------------------------------------------------- */

#define HEAD                                                                   \
  "units: in-lbf\n"                                                            \
  "body:\n"                                                                    \
  "  mass: 35\n"                                                               \
  "  inertia: [804, 1213, 1035]\n"                                             \
  "defaults:\n"                                                                \
  "  stiffness: [1200, 1600, 1200]\n"                                          \
  "isolators:\n"                                                               \
  "  - {name: I1, position: [5, -3.9, -5.3]}\n"                                \
  "  - {name: I2, position: [5, -3.9, 5.3]}\n"                                 \
  "  - {name: I3, position: [-5, -3.9, 5.3]}\n"                                \
  "  - {name: I4, position: [-5, -3.9, -5.3]}\n"
#define HEAD_LINES 11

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
  return p;
}

static iso_problem *load_file_ok(const char *path)
{
  iso_problem *p = NULL;
  iso_diag d;
  memset(&d, 0, sizeof d);
  iso_status st = iso_problem_load(path, &p, &d);
  if (st != ISO_OK) {
    FAILF("%s did not load (%s): %s:%d:%d: error: %s", path, iso_status_name(st), d.file,
          d.line, d.column, d.message);
    iso_problem_free(p);
    return NULL;
  }
  return p;
}

/* Expects an error; returns the status with *d filled. */
static iso_status load_bad(const char *name, const char *text, iso_diag *d)
{
  iso_problem *p = NULL;
  memset(d, 0, sizeof *d);
  iso_status st = iso_problem_load_string(name, text, strlen(text), &p, d);
  if (st == ISO_OK) {
    FAILF("%s loaded, expected an error", name);
    iso_problem_free(p);
  } else if (p) {
    FAILF("%s: *out is not NULL after a failure", name);
  }
  return st;
}

static const iso_environment *env_named(const iso_problem *p, const char *name)
{
  size_t i = (size_t)-1;
  if (iso_problem_find_environment(p, name, &i) != ISO_OK) {
    FAILF("no environment '%s'", name);
    return NULL;
  }
  const iso_environment *e = iso_problem_environment(p, i);
  if (!e || strcmp(e->name, name) != 0) {
    FAILF("environment %zu is not '%s'", i, name);
    return NULL;
  }
  return e;
}

/* Line and column of the environment named name (0, 0 when there is none). */
static void env_at(const iso_problem *p, const char *name, int *line, int *col)
{
  size_t i = (size_t)-1;
  *line = *col = 0;
  if (iso_problem_find_environment(p, name, &i) != ISO_OK ||
      iso_problem_environment_position(p, i, line, col) != ISO_OK)
    FAILF("no position for environment '%s'", name);
}

static int write_text(const char *path, const char *text, size_t len)
{
  FILE *f = fopen(path, "wb");
  if (!f) {
    FAILF("cannot write %s: %s", path, strerror(errno));
    return -1;
  }
  size_t put = fwrite(text, 1, len, f);
  if (fclose(f) != 0 || put != len) {
    FAILF("cannot write %s", path);
    return -1;
  }
  return 0;
}

/* A fresh directory under TMPDIR; its path in dir[]. */
static int make_tmpdir(char *dir, size_t size)
{
  const char *t = getenv("TMPDIR");
  snprintf(dir, size, "%s/isolayout-env.XXXXXX", t && *t ? t : "/tmp");
  if (!mkdtemp(dir)) {
    FAILF("mkdtemp: %s", strerror(errno));
    return -1;
  }
  return 0;
}

static int same_doubles(const double *a, const double *b, size_t n)
{
  if (n == 0)
    return 1;
  if (!a || !b)
    return 0;
  return memcmp(a, b, n * sizeof *a) == 0;
}

/* Every field of two environments, bit for bit. */
static void expect_same_env(const iso_environment *a, const iso_environment *b)
{
  if (strcmp(a->name, b->name) != 0) {
    FAILF("name '%s' vs '%s'", a->name, b->name);
    return;
  }
  const char *w = a->name;
  if (a->kind != b->kind || a->axis != b->axis || a->n != b->n) {
    FAILF("'%s': kind %d/%d axis %d/%d n %zu/%zu", w, (int)a->kind, (int)b->kind, a->axis,
          b->axis, a->n, b->n);
    return;
  }
  if (!same_doubles(a->f_hz, b->f_hz, a->f_hz ? a->n : 0) ||
      !same_doubles(a->value, b->value, a->value ? a->n : 0) ||
      !same_doubles(a->t_s, b->t_s, a->t_s ? a->n : 0))
    FAILF("'%s': arrays differ", w);
  if (!!a->f_hz != !!b->f_hz || !!a->value != !!b->value || !!a->t_s != !!b->t_s)
    FAILF("'%s': arrays present in one only", w);
  if (memcmp(&a->peak_g, &b->peak_g, sizeof a->peak_g) ||
      memcmp(&a->duration_s, &b->duration_s, sizeof a->duration_s) ||
      memcmp(&a->amplitude_g, &b->amplitude_g, sizeof a->amplitude_g) ||
      memcmp(a->load_g, b->load_g, sizeof a->load_g))
    FAILF("'%s': scalars differ (peak %.17g/%.17g duration %.17g/%.17g amplitude %.17g/%.17g)",
          w, a->peak_g, b->peak_g, a->duration_s, b->duration_s, a->amplitude_g,
          b->amplitude_g);
  if (a->sweep != b->sweep)
    FAILF("'%s': sweep %d vs %d", w, a->sweep, b->sweep);
  if (a->input != b->input || a->has_load != b->has_load || a->has_at != b->has_at ||
      memcmp(a->force, b->force, sizeof a->force) ||
      memcmp(a->moment, b->moment, sizeof a->moment) || memcmp(a->at, b->at, sizeof a->at))
    FAILF("'%s': loads differ (input %d/%d, has_load %d/%d, has_at %d/%d)", w, (int)a->input,
          (int)b->input, a->has_load, b->has_load, a->has_at, b->has_at);
}

static iso_problem *round_trip(const iso_problem *p, char **text_out);
static void expect_same_problem(const iso_problem *a, const iso_problem *b);

/* ---- each kind ----------------------------------------------------------- */

static const char all_kinds[] =
    HEAD
    "environments:\n"
    "  - {name: random_y, kind: psd, axis: y, psd: [[20, 0.01], [80, 0.04], [350, 0.04], "
    "[2000, 0.007]]}\n"
    "  - {name: shock_y, kind: half_sine, axis: y, peak_g: -20, duration_ms: 11}\n"
    "  - name: recorded_inline\n"
    "    kind: time_history\n"
    "    axis: z\n"
    "    samples: [[0, 0], [0.001, 5], [0.002, -2.5], [0.004, 0]]\n"
    "  - {name: sine_x, kind: sine, axis: x, amplitude_g: 2, frequency_hz: [10, 2000]}\n"
    "  - {name: dwell, kind: sine, axis: z, amplitude_g: 0.5, frequency_hz: [25]}\n"
    "  - {name: three, kind: sine, axis: y, amplitude_g: 1.5, frequency_hz: [5, 50, 500]}\n"
    "  - {name: two, kind: sine, axis: y, amplitude_g: 1, frequency_hz: [30, 60], sweep: false}\n"
    "  - {name: swept, kind: sine, axis: y, amplitude_g: 1, frequency_hz: [30, 60], sweep: true}\n"
    "  - {name: one, kind: sine, axis: x, amplitude_g: 3, frequency_hz: 120}\n"
    "  - {name: landing, kind: static, g: [0, -3, 1.5]}\n"
    "  - {name: short, kind: half_sine, axis: x, peak_g: 100, duration_s: 0.0005}\n";

static void test_kinds(void)
{
  iso_problem *p = load_ok("kinds.yaml", all_kinds);
  if (!p)
    return;
  ASSERT_EQ_INT(iso_problem_environment_count(p), 11);
  {
    int line = 0, col = 0; /* past the end: no position, 1:1 */
    ASSERT_EQ_INT(iso_problem_environment_position(p, 11, &line, &col), ISO_ENOTFOUND);
    ASSERT_EQ_INT(line, 1);
    ASSERT_EQ_INT(col, 1);
  }
  const iso_environment *e;
  if ((e = env_named(p, "random_y"))) {
    static const double f[] = {20, 80, 350, 2000}, v[] = {0.01, 0.04, 0.04, 0.007};
    ASSERT_EQ_INT(e->kind, ISO_ENV_PSD);
    ASSERT_EQ_INT(e->axis, 1);
    ASSERT_EQ_INT(e->n, 4);
    int line, col;
    env_at(p, "random_y", &line, &col);
    ASSERT_EQ_INT(line, HEAD_LINES + 2);
    ASSERT_EQ_INT(col, 5);
    if (e->n == 4) {
      ASSERT_TRUE(same_doubles(e->f_hz, f, 4));
      ASSERT_TRUE(same_doubles(e->value, v, 4));
    }
    ASSERT_TRUE(e->t_s == NULL);
  }
  if ((e = env_named(p, "shock_y"))) {
    ASSERT_EQ_INT(e->kind, ISO_ENV_HALF_SINE);
    ASSERT_EQ_INT(e->axis, 1);
    ASSERT_TRUE(e->peak_g == -20);
    ASSERT_TRUE(e->duration_s == 11 / 1000.0);
    ASSERT_EQ_INT(e->n, 0);
    int line, col;
    env_at(p, "shock_y", &line, &col);
    ASSERT_EQ_INT(line, HEAD_LINES + 3);
    ASSERT_EQ_INT(col, 5);
  }
  if ((e = env_named(p, "recorded_inline"))) {
    static const double t[] = {0, 0.001, 0.002, 0.004}, a[] = {0, 5, -2.5, 0};
    ASSERT_EQ_INT(e->kind, ISO_ENV_TIME_HISTORY);
    ASSERT_EQ_INT(e->axis, 2);
    ASSERT_EQ_INT(e->n, 4);
    int line, col;
    env_at(p, "recorded_inline", &line, &col);
    ASSERT_EQ_INT(line, HEAD_LINES + 4); /* a block mapping starts at its first key */
    ASSERT_EQ_INT(col, 5);
    if (e->n == 4) {
      ASSERT_TRUE(same_doubles(e->t_s, t, 4));
      ASSERT_TRUE(same_doubles(e->value, a, 4));
    }
  }
  if ((e = env_named(p, "sine_x"))) {
    ASSERT_EQ_INT(e->kind, ISO_ENV_SINE);
    ASSERT_EQ_INT(e->axis, 0);
    ASSERT_EQ_INT(e->n, 2);
    ASSERT_EQ_INT(e->sweep, 1);
    ASSERT_TRUE(e->amplitude_g == 2);
    if (e->n == 2)
      ASSERT_TRUE(e->f_hz[0] == 10 && e->f_hz[1] == 2000);
  }
  if ((e = env_named(p, "dwell"))) {
    ASSERT_EQ_INT(e->n, 1);
    ASSERT_EQ_INT(e->sweep, 0);
    ASSERT_TRUE(e->n == 1 && e->f_hz[0] == 25);
    ASSERT_TRUE(e->amplitude_g == 0.5);
  }
  if ((e = env_named(p, "three"))) {
    ASSERT_EQ_INT(e->n, 3);
    ASSERT_EQ_INT(e->sweep, 0);
    ASSERT_TRUE(e->n == 3 && e->f_hz[0] == 5 && e->f_hz[1] == 50 && e->f_hz[2] == 500);
  }
  if ((e = env_named(p, "two"))) {
    ASSERT_EQ_INT(e->n, 2);
    ASSERT_EQ_INT(e->sweep, 0);
  }
  if ((e = env_named(p, "swept"))) {
    ASSERT_EQ_INT(e->n, 2);
    ASSERT_EQ_INT(e->sweep, 1);
  }
  if ((e = env_named(p, "one"))) {
    ASSERT_EQ_INT(e->n, 1);
    ASSERT_EQ_INT(e->sweep, 0);
    ASSERT_TRUE(e->n == 1 && e->f_hz[0] == 120);
  }
  if ((e = env_named(p, "landing"))) {
    ASSERT_EQ_INT(e->kind, ISO_ENV_STATIC);
    ASSERT_EQ_INT(e->axis, -1);
    ASSERT_EQ_INT(e->n, 0);
    ASSERT_TRUE(e->load_g[0] == 0 && e->load_g[1] == -3 && e->load_g[2] == 1.5);
    ASSERT_TRUE(e->f_hz == NULL && e->value == NULL && e->t_s == NULL);
  }
  if ((e = env_named(p, "short"))) {
    ASSERT_EQ_INT(e->kind, ISO_ENV_HALF_SINE);
    ASSERT_TRUE(e->duration_s == 0.0005);
  }
  iso_problem_free(p);
}

static void test_lookup(void)
{
  iso_problem *p = load_ok("kinds.yaml", all_kinds);
  if (!p)
    return;
  size_t i = 99;
  ASSERT_EQ_INT(iso_problem_find_environment(p, "landing", &i), ISO_OK);
  ASSERT_EQ_INT(i, 9);
  ASSERT_EQ_INT(iso_problem_find_environment(p, "Landing", &i), ISO_ENOTFOUND);
  ASSERT_EQ_INT(i, 9); /* untouched */
  ASSERT_EQ_INT(iso_problem_find_environment(p, "", &i), ISO_ENOTFOUND);
  ASSERT_EQ_INT(iso_problem_find_environment(p, "random_y", NULL), ISO_OK);
  ASSERT_TRUE(iso_problem_environment(p, 11) == NULL);
  ASSERT_TRUE(iso_problem_environment(p, (size_t)-1) == NULL);
  ASSERT_TRUE(iso_problem_environment(p, 0) != NULL &&
              strcmp(iso_problem_environment(p, 0)->name, "random_y") == 0);
  iso_problem_free(p);

  /* No section, and an empty one: no environments. */
  p = load_ok("none.yaml", HEAD);
  if (p) {
    ASSERT_EQ_INT(iso_problem_environment_count(p), 0);
    ASSERT_TRUE(iso_problem_environment(p, 0) == NULL);
    ASSERT_EQ_INT(iso_problem_find_environment(p, "x", &i), ISO_ENOTFOUND);
    iso_problem_free(p);
  }
  p = load_ok("empty.yaml", HEAD "environments: []\n");
  if (p) {
    ASSERT_EQ_INT(iso_problem_environment_count(p), 0);
    iso_problem_free(p);
  }
}

static void test_kind_names(void)
{
  ASSERT_TRUE(strcmp(iso_env_kind_name(ISO_ENV_PSD), "psd") == 0);
  ASSERT_TRUE(strcmp(iso_env_kind_name(ISO_ENV_HALF_SINE), "half_sine") == 0);
  ASSERT_TRUE(strcmp(iso_env_kind_name(ISO_ENV_TIME_HISTORY), "time_history") == 0);
  ASSERT_TRUE(strcmp(iso_env_kind_name(ISO_ENV_SINE), "sine") == 0);
  ASSERT_TRUE(strcmp(iso_env_kind_name(ISO_ENV_STATIC), "static") == 0);
  ASSERT_TRUE(strcmp(iso_env_kind_name(ISO_ENV_KIND_COUNT), "?") == 0);
  ASSERT_TRUE(strcmp(iso_env_kind_name((iso_env_kind)-1), "?") == 0);
}

/* ---- isolator limits ----------------------------------------------------- */

static void test_limits(void)
{
  static const char text[] = "units: SI\n"
                             "body: {mass: 12, inertia: [1, 2, 3]}\n"
                             "defaults: {stiffness: [1e4, 1e4, 1e4], rated_load: 150, "
                             "sway_space: 0.012}\n"
                             "isolators:\n"
                             "  - {name: A, position: [0.1, 0, 0.1]}\n"
                             "  - {name: B, position: [0.1, 0, -0.1], rated_load: 200.5}\n"
                             "  - {name: C, position: [-0.1, 0, 0.1], sway_space: 0}\n"
                             "  - {name: D, position: [-0.1, 0, -0.1], rated_load: 0, "
                             "sway_space: 0.02}\n";
  iso_problem *p = load_ok("limits.yaml", text);
  if (!p)
    return;
  const iso_model *m = iso_problem_model(p);
  static const double want[4][2] = {{150, 0.012}, {200.5, 0.012}, {150, 0}, {0, 0.02}};
  for (size_t i = 0; i < 4; i++) {
    double r = -1, s = -1;
    iso_model_get_isolator_limits(m, i, &r, &s);
    if (r != want[i][0] || s != want[i][1])
      FAILF("isolator %zu: limits %g, %g; expected %g, %g", i + 1, r, s, want[i][0],
            want[i][1]);
  }
  iso_problem_free(p);
  /* Without any: 0, no limit. */
  p = load_ok("nolimits.yaml", HEAD);
  if (p) {
    double r = -1, s = -1;
    iso_model_get_isolator_limits(iso_problem_model(p), 2, &r, &s);
    ASSERT_TRUE(r == 0 && s == 0);
    iso_problem_free(p);
  }
}

/* ---- CSV ----------------------------------------------------------------- */

static void test_csv_formats(void)
{
  char dir[512], path[600], yaml[600];
  if (make_tmpdir(dir, sizeof dir))
    return;
  /* Header, comments (also indented), blank lines, CRLF, blanks around
   * fields, exponents, a byte-order mark, no newline at the end. */
  static const char crlf[] = "\xef\xbb\xbf# recorded on the shaker\r\n"
                             "time (s), acceleration (G)\r\n"
                             "\r\n"
                             "  # a comment after the header\r\n"
                             "0,0\r\n"
                             " 1e-3 ,\t5.5 \r\n"
                             "\t\r\n"
                             "0.002, -2.25\r\n"
                             "3E-3,0";
  static const char plain[] = "0,1\n0.5,2\n1,3\n";
  static const char header_one[] = "acceleration\n0,1\n1,2\n";
  snprintf(path, sizeof path, "%s/crlf.csv", dir);
  write_text(path, crlf, sizeof crlf - 1);
  snprintf(path, sizeof path, "%s/plain.csv", dir);
  write_text(path, plain, sizeof plain - 1);
  snprintf(path, sizeof path, "%s/header_one.csv", dir);
  write_text(path, header_one, sizeof header_one - 1);
  snprintf(yaml, sizeof yaml, "%s/p.yaml", dir);
  static const char text[] =
      HEAD "environments:\n"
           "  - {name: crlf, kind: time_history, axis: z, file: crlf.csv}\n"
           "  - {name: plain, kind: time_history, axis: x, file: \"plain.csv\"}\n"
           "  - {name: header_one, kind: time_history, axis: y, file: header_one.csv}\n";
  write_text(yaml, text, sizeof text - 1);
  iso_problem *p = load_file_ok(yaml);
  if (p) {
    const iso_environment *e;
    if ((e = env_named(p, "crlf"))) {
      static const double t[] = {0, 1e-3, 0.002, 3e-3}, a[] = {0, 5.5, -2.25, 0};
      ASSERT_EQ_INT(e->kind, ISO_ENV_TIME_HISTORY);
      ASSERT_EQ_INT(e->axis, 2);
      ASSERT_EQ_INT(e->n, 4);
      ASSERT_TRUE(e->n == 4 && same_doubles(e->t_s, t, 4) && same_doubles(e->value, a, 4));
      ASSERT_TRUE(e->f_hz == NULL);
    }
    if ((e = env_named(p, "plain"))) {
      static const double t[] = {0, 0.5, 1}, a[] = {1, 2, 3};
      ASSERT_EQ_INT(e->n, 3);
      ASSERT_TRUE(e->n == 3 && same_doubles(e->t_s, t, 3) && same_doubles(e->value, a, 3));
    }
    if ((e = env_named(p, "header_one")))
      ASSERT_EQ_INT(e->n, 2);
    /* Written back, the samples are inline: the copy needs no CSV. */
    char *written = NULL;
    iso_problem *q = round_trip(p, &written);
    if (q) {
      expect_same_problem(p, q);
      iso_problem_free(q);
    }
    ASSERT_TRUE(written && strstr(written, "samples:") && !strstr(written, "file:"));
    free(written);
    iso_problem_free(p);
  }
  /* A first line with a number in it is data, not a header. */
  static const char bad_header[] = "time,5\n0,1\n1,2\n";
  snprintf(path, sizeof path, "%s/crlf.csv", dir);
  write_text(path, bad_header, sizeof bad_header - 1);
  iso_diag d;
  char *big = NULL;
  size_t len = 0;
  FILE *f = open_memstream(&big, &len);
  if (f) {
    fprintf(f, "%s", text);
    fclose(f);
    if (load_bad(yaml, big, &d) == ISO_EPARSE) {
      ASSERT_EQ_INT(d.line, HEAD_LINES + 2);
      ASSERT_EQ_INT(d.column, 53); /* the file: value */
      ASSERT_TRUE(strstr(d.message, "crlf.csv line 1: time 'time' is not a number") != NULL);
      if (!strstr(d.message, "crlf.csv line 1"))
        FAILF("message: %s", d.message);
    }
    free(big);
  }
  /* Over the 64 MiB limit (a sparse file): refused before it is read. */
  snprintf(path, sizeof path, "%s/crlf.csv", dir);
  int fd = open(path, O_WRONLY | O_TRUNC);
  if (fd >= 0) {
    ASSERT_TRUE(ftruncate(fd, (off_t)ISO_PROBLEM_MAX_BYTES + 1) == 0);
    close(fd);
    if (load_bad(yaml, text, &d) == ISO_EPARSE) {
      ASSERT_TRUE(strstr(d.message, "is larger than the 64 MiB limit") != NULL);
      ASSERT_EQ_INT(d.line, HEAD_LINES + 2);
    }
  }
  snprintf(path, sizeof path, "%s/crlf.csv", dir);
  unlink(path);
  snprintf(path, sizeof path, "%s/plain.csv", dir);
  unlink(path);
  snprintf(path, sizeof path, "%s/header_one.csv", dir);
  unlink(path);
  unlink(yaml);
  rmdir(dir);
}

/* Relative `file:` paths are found beside the problem file, wherever the
 * program runs; absolute ones as they are. */
static void test_csv_relative(void)
{
  char dir[512], sub[600], data[700], csv[800], yaml[700], abs_yaml[700], cwd[4096];
  if (make_tmpdir(dir, sizeof dir))
    return;
  if (!getcwd(cwd, sizeof cwd)) {
    FAILF("getcwd: %s", strerror(errno));
    return;
  }
  snprintf(sub, sizeof sub, "%s/problem", dir);
  snprintf(data, sizeof data, "%s/data", sub);
  snprintf(csv, sizeof csv, "%s/shock.csv", data);
  snprintf(yaml, sizeof yaml, "%s/p.yaml", sub);
  snprintf(abs_yaml, sizeof abs_yaml, "%s/abs.yaml", dir);
  ASSERT_TRUE(mkdir(sub, 0700) == 0 && mkdir(data, 0700) == 0);
  static const char samples[] = "time,acceleration\n0,0\n0.005,12\n0.01,0\n";
  write_text(csv, samples, sizeof samples - 1);
  static const char text[] =
      HEAD "environments:\n  - {name: rec, kind: time_history, axis: y, file: data/shock.csv}\n";
  write_text(yaml, text, sizeof text - 1);
  char abs_text[2048];
  snprintf(abs_text, sizeof abs_text,
           HEAD "environments:\n  - {name: rec, kind: time_history, axis: y, file: \"%s\"}\n",
           csv);
  write_text(abs_yaml, abs_text, strlen(abs_text));

  /* 1. an absolute problem path, run from elsewhere */
  iso_problem *p = load_file_ok(yaml);
  if (p) {
    const iso_environment *e = env_named(p, "rec");
    ASSERT_TRUE(e && e->n == 3 && e->value[1] == 12 && e->t_s[2] == 0.01);
    iso_problem_free(p);
  }
  /* 2. a relative problem path from the temporary directory */
  if (chdir(dir) == 0) {
    p = load_file_ok("problem/p.yaml");
    ASSERT_TRUE(p && iso_problem_environment_count(p) == 1);
    iso_problem_free(p);
    p = load_file_ok("./problem//p.yaml");
    ASSERT_TRUE(p && iso_problem_environment_count(p) == 1);
    iso_problem_free(p);
    /* the CSV is not beside the working directory: from memory with a
     * name without a directory, it is not found */
    iso_diag d;
    if (load_bad("p.yaml", text, &d) == ISO_EPARSE)
      ASSERT_TRUE(strstr(d.message, "cannot open the time history 'data/shock.csv'") != NULL);
    /* ... and with the name's directory, it is */
    p = load_ok("problem/p.yaml", text);
    iso_problem_free(p);
    /* 3. from the problem's own directory, a bare name */
    if (chdir("problem") == 0) {
      p = load_file_ok("p.yaml");
      ASSERT_TRUE(p && iso_problem_environment_count(p) == 1);
      iso_problem_free(p);
      p = load_ok("<memory>", text);
      iso_problem_free(p);
      /* the diagnostic names the path it tried */
      if (load_bad("elsewhere/p.yaml", text, &d) == ISO_EPARSE)
        ASSERT_TRUE(strstr(d.message, "'data/shock.csv' (elsewhere/data/shock.csv)") != NULL);
    } else {
      FAILF("chdir problem: %s", strerror(errno));
    }
    /* 4. an absolute CSV path, whatever the problem's directory */
    p = load_file_ok(abs_yaml);
    iso_problem_free(p);
    p = load_ok("x/y/z.yaml", abs_text);
    iso_problem_free(p);
    ASSERT_TRUE(chdir(cwd) == 0);
  } else {
    FAILF("chdir %s: %s", dir, strerror(errno));
  }
  unlink(csv);
  unlink(yaml);
  unlink(abs_yaml);
  rmdir(data);
  rmdir(sub);
  rmdir(dir);
}

/* A long CSV (300,000 samples) loads, every sample exact. */
static void test_csv_long(void)
{
  char dir[512], path[600];
  if (make_tmpdir(dir, sizeof dir))
    return;
  snprintf(path, sizeof path, "%s/long.csv", dir);
  FILE *f = fopen(path, "w");
  const size_t n = 300000;
  if (!f) {
    FAILF("cannot write %s", path);
    return;
  }
  fprintf(f, "t,a\n");
  for (size_t i = 0; i < n; i++)
    fprintf(f, "%.17g,%.17g\n", (double)i * 1e-4, sin((double)i * 1e-3));
  fclose(f);
  char text[2048];
  snprintf(text, sizeof text,
           HEAD "environments:\n  - {name: long, kind: time_history, axis: x, file: \"%s\"}\n",
           path);
  iso_problem *p = load_ok("long.yaml", text);
  if (p) {
    const iso_environment *e = iso_problem_environment(p, 0);
    ASSERT_EQ_INT(e->n, n);
    if (e->n == n) {
      size_t bad = 0;
      for (size_t i = 0; i < n; i++)
        bad += e->t_s[i] != (double)i * 1e-4 || e->value[i] != sin((double)i * 1e-3);
      ASSERT_EQ_INT(bad, 0);
    }
    iso_problem_free(p);
  }
  unlink(path);
  rmdir(dir);
}

/* ---- write -> read ------------------------------------------------------- */

/* Writes p (model, design, environments) and reads it back. */
static iso_problem *round_trip(const iso_problem *p, char **text_out)
{
  char *buf = NULL;
  size_t len = 0;
  FILE *f = open_memstream(&buf, &len);
  if (!f) {
    FAILF("open_memstream: %s", strerror(errno));
    return NULL;
  }
  ASSERT_EQ_INT(iso_problem_write(f, iso_problem_model(p), iso_problem_design(p), NULL), ISO_OK);
  ASSERT_EQ_INT(iso_problem_write_environments(f, p), ISO_OK);
  fclose(f);
  iso_problem *q = load_ok("written.yaml", buf);
  if (!q)
    fprintf(stderr, "--- the written file:\n%s---\n", buf);
  if (text_out)
    *text_out = buf;
  else
    free(buf);
  return q;
}

static void expect_same_problem(const iso_problem *a, const iso_problem *b)
{
  size_t n = iso_problem_environment_count(a);
  ASSERT_EQ_INT(iso_problem_environment_count(b), n);
  if (iso_problem_environment_count(b) != n)
    return;
  for (size_t i = 0; i < n; i++)
    expect_same_env(iso_problem_environment(a, i), iso_problem_environment(b, i));
  const iso_model *ma = iso_problem_model(a), *mb = iso_problem_model(b);
  ASSERT_EQ_INT(iso_model_isolator_count(ma), iso_model_isolator_count(mb));
  for (size_t i = 0; i < iso_model_isolator_count(ma); i++) {
    double ra, sa, rb, sb;
    iso_model_get_isolator_limits(ma, i, &ra, &sa);
    iso_model_get_isolator_limits(mb, i, &rb, &sb);
    if (memcmp(&ra, &rb, sizeof ra) || memcmp(&sa, &sb, sizeof sa))
      FAILF("isolator %zu: limits %.17g, %.17g vs %.17g, %.17g", i + 1, ra, sa, rb, sb);
  }
}

/* Awkward doubles as %.17g text: thirds, tenths, subnormals, huge, at most
 * cap in magnitude (the reader refuses the products that overflow: an
 * acceleration times G, a load times the mass, S f; cap keeps below them). */
static void put_awkward(FILE *f, uint64_t *rng, int positive, double cap)
{
  double v;
  switch (test_rng_next(rng) % 6) {
  case 0:
    v = 1.0 / 3.0 * test_uniform(rng, 0.001, 1000);
    break;
  case 1:
    v = 0.1 + 0.2 * (double)(test_rng_next(rng) % 1000);
    break;
  case 2:
    v = 4.9406564584124654e-324 * (double)(1 + test_rng_next(rng) % 1000);
    break;
  case 3:
    v = cap / (double)(1 + test_rng_next(rng) % 1000);
    break;
  case 4:
    v = exp(test_uniform(rng, -600, 600));
    break;
  default:
    v = test_uniform(rng, 0, 1);
    break;
  }
  if (!positive && (test_rng_next(rng) & 1))
    v = -v;
  if (!(v > 0))
    v = 0.5;
  fprintf(f, "%.17g", positive || !(test_rng_next(rng) % 7) ? v : -v);
}

static void test_round_trip(void)
{
  /* Every kind, hostile names, limits (defaults and own), a design. */
  static const char text[] =
      "name: trip\n"
      "units: in-lbf\n"
      "gravity: 386.08858267716535\n"
      "body: {mass: 35, inertia: [804, 1213, 1035], cg: [0.1, 0.2, 0.30000000000000004]}\n"
      "defaults: {stiffness: [1200, 1600, 1200], rated_load: 41.666666666666664}\n"
      "isolators:\n"
      "  - {name: I1, position: [5, -3.9, -5.3], sway_space: 0.33333333333333331}\n"
      "  - {name: I2, position: [5, -3.9, 5.3], rated_load: 0}\n"
      "  - {name: I3, position: [-5, -3.9, 5.3], rated_load: 1e300, sway_space: 5e-324}\n"
      "  - {name: I4, position: [-5, -3.9, -5.3]}\n"
      "damping: {ratio: 0.05}\n"
      "design:\n"
      "  variables:\n"
      "    - {name: k, set: [\"*.ky\"], bounds: [100, 3000], start: 1600}\n"
      "  goals:\n"
      "    - band: {modes: all, min_hz: 5, max_hz: 40}\n"
      "environments:\n"
      "  - {name: random_y, kind: psd, axis: y, psd: [[20, 0.01], [80, 0.04], [350, "
      "0.04], [2000, 0.007]]}\n"
      "  - {name: \"q\\\"uo\\\\te\\ttab\\x01\\x7f\\u0085\\u2028\\ufeff \\u00e9 #: [x]\", "
      "kind: half_sine, axis: y, peak_g: -0.1, duration_ms: 0.30000000000000004}\n"
      "  - {name: \"  lead and trail  \", kind: half_sine, axis: z, peak_g: 1e-300, "
      "duration_s: 1e-9}\n"
      "  - {name: '123', kind: time_history, axis: z, samples: [[-1, 0], [-0.5, "
      "0.33333333333333331], [0, -0.0], [1e-12, 1e300]]}\n"
      "  - {name: sine_x, kind: sine, axis: x, amplitude_g: 0.1, frequency_hz: [10, 2000]}\n"
      "  - {name: two, kind: sine, axis: x, amplitude_g: 0.1, frequency_hz: [10, 2000], "
      "sweep: false}\n"
      "  - {name: one, kind: sine, axis: z, amplitude_g: 7, frequency_hz: 33.333333333333336}\n"
      "  - {name: landing, kind: static, g: [-0.0, -3, 1.5e-310]}\n"
      "  - {name: 'null', kind: static, g: [1, 0, 0]}\n"
      "  - {name: \"true\", kind: static, g: [0, 0, 1]}\n"
      "  - {name: torque, kind: static, moment: [0, 0.1, -1e-300]}\n"
      "  - {name: push, kind: static, g: [0, -1, 0], force: [0.30000000000000004, 0, 2], "
      "at: [1, -2, 3]}\n"
      "  - {name: idle, kind: sine, moment: [0, 0, 40], frequency_hz: [20, 60]}\n"
      "  - {name: road, kind: psd, force: [0, 1, 0], at: [5, -3.9, 5.3], psd: [[5, 2], [50, "
      "0.5]]}\n";
  iso_problem *p = load_ok("trip.yaml", text);
  if (!p)
    return;
  ASSERT_EQ_INT(iso_problem_environment_count(p), 14);
  const iso_environment *h = iso_problem_environment(p, 1);
  ASSERT_TRUE(h && strcmp(h->name, "q\"uo\\te\ttab\x01\x7f\xc2\x85\xe2\x80\xa8\xef\xbb\xbf "
                                    "\xc3\xa9 #: [x]") == 0);
  ASSERT_TRUE(iso_problem_environment(p, 3) &&
              strcmp(iso_problem_environment(p, 3)->name, "123") == 0);
  char *written = NULL;
  iso_problem *q = round_trip(p, &written);
  if (q) {
    expect_same_problem(p, q);
    ASSERT_TRUE(iso_problem_design(q) != NULL);
    /* A second generation is the same text. */
    char *again = NULL;
    iso_problem *r = round_trip(q, &again);
    if (r) {
      expect_same_problem(p, r);
      if (strcmp(written, again) != 0)
        FAILF("the second write differs from the first:\n%s\n---\n%s", written, again);
      iso_problem_free(r);
    }
    free(again);
    iso_problem_free(q);
  }
  free(written);
  iso_problem_free(p);
}

/* Random values of every kind, many environments: read -> write -> read. */
static void test_round_trip_random(void)
{
  uint64_t rng = 20240611;
  char *buf = NULL;
  size_t len = 0;
  FILE *f = open_memstream(&buf, &len);
  if (!f)
    return;
  fprintf(f, "%s", HEAD "environments:\n");
  for (int e = 0; e < 400; e++) {
    int kind = e % 5;
    fprintf(f, "  - {name: \"env %d\\u00b5\"", e);
    if (kind != ISO_ENV_STATIC)
      fprintf(f, ", axis: %c", "xyz"[test_rng_next(&rng) % 3]);
    size_t n = 2 + test_rng_next(&rng) % 20;
    double x = test_uniform(&rng, 1e-3, 10);
    switch (kind) {
    case ISO_ENV_PSD:
    case ISO_ENV_TIME_HISTORY:
      fprintf(f, ", kind: %s, %s: [", kind ? "time_history" : "psd", kind ? "samples" : "psd");
      for (size_t i = 0; i < n; i++) {
        /* a record under ~2500 s: this layout's transient takes 8000 s */
        x = x * (1 + test_uniform(&rng, 1e-15, kind ? 0.3 : 1)) + 1e-300;
        fprintf(f, "%s[%.17g, ", i ? ", " : "", kind ? x - 5 : x);
        /* G = 386.089 times an acceleration; S f with f < 1e8 Hz here */
        put_awkward(f, &rng, kind == ISO_ENV_PSD, kind == ISO_ENV_PSD ? 1e298 : 1e305);
        fputc(']', f);
      }
      fputc(']', f);
      break;
    case ISO_ENV_HALF_SINE:
      fprintf(f, ", kind: half_sine, peak_g: ");
      put_awkward(f, &rng, 0, 1e305);
      /* Durations whose 200th stays a normal number, and short enough for
       * this layout's transient to stay within its 5e7 samples (< 8000 s
       * at a 100th of the 60 Hz mode's period). */
      if (test_rng_next(&rng) & 1) {
        /* milliseconds that stay normal numbers once divided by 1000 */
        fprintf(f, ", duration_ms: %.17g", exp(test_uniform(&rng, -690, 15)));
      } else {
        fprintf(f, ", duration_s: %.17g", exp(test_uniform(&rng, -700, 8.5)));
      }
      break;
    case ISO_ENV_SINE:
      fprintf(f, ", kind: sine, amplitude_g: ");
      put_awkward(f, &rng, 1, 1e305);
      n = 1 + test_rng_next(&rng) % 4;
      fprintf(f, ", frequency_hz: [");
      for (size_t i = 0; i < n; i++) {
        x = x * (1 + test_uniform(&rng, 1e-15, 1));
        fprintf(f, "%s%.17g", i ? ", " : "", x);
      }
      fprintf(f, "]");
      if (n == 2 && (test_rng_next(&rng) & 1))
        fprintf(f, ", sweep: false");
      break;
    default:
      fprintf(f, ", kind: static, g: [");
      put_awkward(f, &rng, 0, 1e306); /* times the 35 lbm body */
      fputs(", ", f);
      put_awkward(f, &rng, 0, 1e306);
      fputs(", -0.0]", f);
      break;
    }
    fprintf(f, "}\n");
  }
  fclose(f);
  iso_problem *p = load_ok("random.yaml", buf);
  free(buf);
  if (!p)
    return;
  ASSERT_EQ_INT(iso_problem_environment_count(p), 400);
  iso_problem *q = round_trip(p, NULL);
  if (q) {
    expect_same_problem(p, q);
    iso_problem_free(q);
  }
  iso_problem_free(p);
}

/* Half-sine durations whose ms value does not divide back exactly are
 * written as duration_s; all of them read back identically. */
static void test_round_trip_durations(void)
{
  uint64_t rng = 7;
  char *buf = NULL;
  size_t len = 0;
  FILE *f = open_memstream(&buf, &len);
  if (!f)
    return;
  fprintf(f, "%s", HEAD "environments:\n");
  for (int e = 0; e < 3000; e++) {
    /* Short enough for this layout's transient (5e7 samples at a 100th of
     * its 60 Hz mode's period: about 8000 s), long enough for a 200th to
     * be a normal number. */
    double s = e < 1000 ? test_uniform(&rng, 1e-4, 0.1) : exp(test_uniform(&rng, -700, 8.5));
    fprintf(f, "  - {name: d%d, kind: half_sine, axis: x, peak_g: 1, duration_s: %.17g}\n", e,
            s);
  }
  fclose(f);
  iso_problem *p = load_ok("durations.yaml", buf);
  free(buf);
  if (!p)
    return;
  char *text = NULL;
  iso_problem *q = round_trip(p, &text);
  if (q) {
    expect_same_problem(p, q);
    iso_problem_free(q);
  }
  /* Both forms occur in the written file. */
  ASSERT_TRUE(text && strstr(text, "duration_ms: ") != NULL);
  ASSERT_TRUE(text && strstr(text, "duration_s: ") != NULL);
  free(text);
  iso_problem_free(p);
}

static void test_write_none(void)
{
  iso_problem *p = load_ok("none.yaml", HEAD);
  if (!p)
    return;
  char *buf = NULL;
  size_t len = 0;
  FILE *f = open_memstream(&buf, &len);
  if (f) {
    ASSERT_EQ_INT(iso_problem_write_environments(f, p), ISO_OK);
    fclose(f);
    ASSERT_EQ_INT(len, 0);
    free(buf);
  }
  /* A write error is reported. */
  f = fopen("/dev/full", "w");
  if (f) {
    iso_problem *e = load_ok("kinds.yaml", all_kinds);
    setvbuf(f, NULL, _IONBF, 0);
    if (e)
      ASSERT_EQ_INT(iso_problem_write_environments(f, e), ISO_EIO);
    iso_problem_free(e);
    fclose(f);
  }
  iso_problem_free(p);
}

/* ---- hostile input ------------------------------------------------------- */

/* Every byte of the environments section deleted or replaced, one at a
 * time: each load either succeeds or fails with a positioned diagnostic
 * inside the text, and (under ASan) nothing leaks or crashes. */
static void test_mutations(void)
{
  const char *src = all_kinds;
  size_t len = strlen(src);
  size_t start = (size_t)(strstr(src, "environments:") - src);
  char *buf = malloc(len + 2);
  static const char repl[] = "-[]{},:#\"'0 \n.e";
  size_t ok = 0, bad = 0;
  uint64_t rng = 99;
  for (size_t i = start; buf && i < len; i++) {
    for (int mode = 0; mode < 3; mode++) {
      size_t n;
      if (mode == 0) { /* delete */
        memcpy(buf, src, i);
        memcpy(buf + i, src + i + 1, len - i - 1);
        n = len - 1;
      } else { /* replace */
        memcpy(buf, src, len);
        buf[i] = repl[test_rng_next(&rng) % (sizeof repl - 1)];
        n = len;
      }
      buf[n] = '\0';
      iso_problem *p = NULL;
      iso_diag d;
      memset(&d, 0, sizeof d);
      iso_status st = iso_problem_load_string("m.yaml", buf, n, &p, &d);
      if (st == ISO_OK) {
        ok++;
        /* whatever loaded writes and reads back */
        iso_problem *q = round_trip(p, NULL);
        if (q)
          expect_same_problem(p, q);
        iso_problem_free(q);
        iso_problem_free(p);
      } else {
        bad++;
        if (p)
          FAILF("mutation at %zu: *out set after a failure", i);
        if (d.line < 1 || d.column < 1 || !d.message[0] || strchr(d.message, '\n'))
          FAILF("mutation at %zu: diagnostic %d:%d '%s'", i, d.line, d.column, d.message);
      }
    }
  }
  free(buf);
  printf("mutations: %zu loaded, %zu refused\n", ok, bad);
  ASSERT_TRUE(ok > 0 && bad > 0);
}

/* Random damage to a CSV: every load succeeds or fails at the `file:`
 * value with a message naming the CSV; nothing crashes or leaks. */
static void test_csv_mutations(void)
{
  char dir[512], path[600], yaml[600];
  if (make_tmpdir(dir, sizeof dir))
    return;
  snprintf(path, sizeof path, "%s/m.csv", dir);
  snprintf(yaml, sizeof yaml, "%s/m.yaml", dir);
  static const char text[] =
      HEAD "environments:\n  - {name: m, kind: time_history, axis: z, file: m.csv}\n";
  write_text(yaml, text, sizeof text - 1);
  static const char base[] = "\xef\xbb\xbf# header next\r\ntime, acceleration\n0,0\n"
                             "0.001, 1.5e0\n\n  # note\n0.002,-2\r\n0.0035 , 4\n0.004,0";
  static const char bytes[] = ",.-+eE0123456789 \t\r\n#xnaif\"";
  uint64_t rng = 4242;
  size_t ok = 0, bad = 0;
  char buf[sizeof base + 16];
  for (int it = 0; it < 3000; it++) {
    size_t n = sizeof base - 1;
    memcpy(buf, base, n);
    int edits = 1 + (int)(test_rng_next(&rng) % 4);
    for (int k = 0; k < edits && n > 0; k++) {
      size_t at = test_rng_next(&rng) % n;
      switch (test_rng_next(&rng) % 4) {
      case 0: /* delete */
        memmove(buf + at, buf + at + 1, n - at - 1);
        n--;
        break;
      case 1: /* insert */
        if (n + 1 < sizeof buf) {
          memmove(buf + at + 1, buf + at, n - at);
          buf[at] = bytes[test_rng_next(&rng) % (sizeof bytes - 1)];
          n++;
        }
        break;
      case 2: /* any byte, NUL and high bytes too */
        buf[at] = (char)(test_rng_next(&rng) & 0xff);
        break;
      default:
        buf[at] = bytes[test_rng_next(&rng) % (sizeof bytes - 1)];
        break;
      }
    }
    if (test_rng_next(&rng) % 10 == 0)
      n = test_rng_next(&rng) % (n + 1); /* truncated */
    if (write_text(path, buf, n))
      break;
    iso_problem *p = NULL;
    iso_diag d;
    memset(&d, 0, sizeof d);
    iso_status st = iso_problem_load(yaml, &p, &d);
    if (st == ISO_OK) {
      ok++;
      const iso_environment *e = iso_problem_environment(p, 0);
      ASSERT_TRUE(e && e->n >= 2);
      for (size_t i = 1; e && i < e->n; i++)
        if (!(e->t_s[i] > e->t_s[i - 1]) || !isfinite(e->value[i]))
          FAILF("iteration %d: sample %zu is not valid", it, i);
      iso_problem_free(p);
    } else {
      bad++;
      ASSERT_EQ_INT(st, ISO_EPARSE);
      if (d.line != HEAD_LINES + 2 || d.column != 50 || !strstr(d.message, "m.csv"))
        FAILF("iteration %d: %d:%d: %s", it, d.line, d.column, d.message);
    }
  }
  printf("csv mutations: %zu loaded, %zu refused\n", ok, bad);
  ASSERT_TRUE(ok > 0 && bad > 0);
  unlink(path);
  unlink(yaml);
  rmdir(dir);
}

/* ---- products that overflow ---------------------------------------------- */

/* Near the edge of the doubles, for random bodies (masses from 1 to 1e200
 * with inertias in proportion, in-lbf and SI, gravities from 1e-2 to 1e5):
 * an environment loads exactly when the product the analysis forms (m a
 * for a static load, the acceleration times G for the others) is a double;
 * otherwise the load fails at the number that makes it overflow. */
static void products_refused_at_the_boundary(void)
{
  uint64_t rng = 0xb0b0a001ULL;
  int loaded = 0, refused = 0;
  for (int t = 0; t < 400; t++) {
    int si = t & 1, kind = (t >> 1) % 4;
    double mass = pow(10.0, test_uniform(&rng, 0, 200));
    double gravity = si ? 1.0 : pow(10.0, test_uniform(&rng, -2, 5));
    double G = si ? ISO_GRAVITY_SI : gravity, mc = mass / gravity;
    double edge = kind == 0 ? DBL_MAX / (mc * G) : DBL_MAX / G;
    double v = edge * (1 + test_uniform(&rng, -1e-3, 1e-3));
    if (!(v <= DBL_MAX)) /* G < 1: the edge is past the doubles */
      v = DBL_MAX / (1 + test_uniform(&rng, 0, 1e-3));
    char text[2048], line[400];
    const char *prefix;
    switch (kind) {
    case 0:
      prefix = "  - {name: e, kind: static, g: [0, 0, ";
      break;
    case 1:
      prefix = "  - {name: e, kind: half_sine, axis: z, duration_ms: 11, peak_g: ";
      break;
    case 2:
      prefix = "  - {name: e, kind: sine, axis: z, frequency_hz: [10, 100], amplitude_g: ";
      break;
    default:
      prefix = "  - {name: e, kind: time_history, axis: z, samples: [[0, 0], [0.001, ";
      break;
    }
    snprintf(line, sizeof line, "%s%.17g%s\n", prefix, v,
             kind == 0 ? "]}" : kind == 3 ? "], [0.002, 0]]}" : "}");
    snprintf(text, sizeof text,
             "units: %s\n%s"
             "body: {mass: %.17g, inertia: [%.17g, %.17g, %.17g]}\n"
             "defaults: {stiffness: [1200, 1600, 1200]}\n"
             "isolators:\n"
             "  - {name: I1, position: [5, -3.9, -5.3]}\n"
             "  - {name: I2, position: [5, -3.9, 5.3]}\n"
             "  - {name: I3, position: [-5, -3.9, 5.3]}\n"
             "  - {name: I4, position: [-5, -3.9, -5.3]}\n"
             "environments:\n%s",
             si ? "SI" : "in-lbf", si ? "" : "gravity: ", mass, 23 * mass, 34.6 * mass,
             29.6 * mass, line);
    if (!si) { /* the gravity line */
      char g[64];
      snprintf(g, sizeof g, "%.17g\n", gravity);
      char *at = strstr(text, "gravity: ") + strlen("gravity: ");
      memmove(at + strlen(g), at, strlen(at) + 1);
      memcpy(at, g, strlen(g));
    }
    /* what the analysis forms, the same way */
    double prod = kind == 0 ? mc * v * G : v * G;
    iso_problem *p = NULL;
    iso_diag d;
    memset(&d, 0, sizeof d);
    iso_status st = iso_problem_load_string("edge.yaml", text, strlen(text), &p, &d);
    if (isfinite(prod)) {
      loaded += st == ISO_OK;
      if (st != ISO_OK)
        FAILF("case %d: %.17g (product %g) refused: %d:%d: %s", t, v, prod, d.line, d.column,
              d.message);
    } else {
      refused += st != ISO_OK;
      int line_no = si ? 10 : 11, col = (int)strlen(prefix) + 1;
      if (st == ISO_OK)
        FAILF("case %d: %.17g (product %g) loaded", t, v, prod);
      else if (d.line != line_no || d.column != col || !strstr(d.message, "overflows"))
        FAILF("case %d: %d:%d (expected %d:%d): %s", t, d.line, d.column, line_no, col,
              d.message);
    }
    iso_problem_free(p);
  }
  printf("at the edge: %d loaded, %d refused\n", loaded, refused);
  ASSERT_TRUE(loaded > 50 && refused > 50);
}

static const test_case cases[] = {
    {"kinds", test_kinds},
    {"lookup", test_lookup},
    {"kind_names", test_kind_names},
    {"limits", test_limits},
    {"csv_formats", test_csv_formats},
    {"csv_relative", test_csv_relative},
    {"csv_long", test_csv_long},
    {"csv_mutations", test_csv_mutations},
    {"round_trip", test_round_trip},
    {"round_trip_random", test_round_trip_random},
    {"round_trip_durations", test_round_trip_durations},
    {"write_none", test_write_none},
    {"mutations", test_mutations},
    {"products_refused_at_the_boundary", products_refused_at_the_boundary},
};

TEST_MAIN(cases)
