/*
 * test_plot_env.c - iso_plot_environment(): every kind writes a complete
 * SVG, the same input gives the same bytes, failures leave no file and no
 * temporary, nothing is printed, and awkward values (zero, negative, NaN
 * on log axes, one or no curve point, many isolators) still draw.
 *
 * Pictures go to a fresh directory under the working directory, removed
 * at the end; with ISO_TEST_KEEP=DIR they are written to DIR and kept (to
 * look at them).
 */
#include <errno.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "isolayout/modal.h"
#include "isolayout/problem.h"
#include "isolayout/report.h"
#include "test.h"

#define SEED1 ISO_SOURCE_DIR "/problems/seed_example1.yaml"
#define PI 3.14159265358979323846

/* ---- files ------------------------------------------------------------------ */

static char out_dir[4096];
static int keep_dir;

static const char *dir(void)
{
  if (out_dir[0])
    return out_dir;
  const char *keep = getenv("ISO_TEST_KEEP");
  if (keep && *keep) {
    snprintf(out_dir, sizeof out_dir, "%s", keep);
    mkdir(out_dir, 0777);
    keep_dir = 1;
  } else {
    snprintf(out_dir, sizeof out_dir, "plot_env_XXXXXX");
    if (!mkdtemp(out_dir)) {
      FAILF("mkdtemp: %s", strerror(errno));
      snprintf(out_dir, sizeof out_dir, ".");
    }
  }
  return out_dir;
}

static char *read_all(const char *path, size_t *len)
{
  *len = 0;
  FILE *f = fopen(path, "rb");
  if (!f)
    return NULL;
  size_t cap = 1 << 16, n = 0;
  char *buf = malloc(cap);
  size_t got;
  while (buf && (got = fread(buf + n, 1, cap - n, f)) > 0) {
    n += got;
    if (n == cap) {
      char *b = realloc(buf, cap *= 2);
      if (!b) {
        free(buf);
        buf = NULL;
      }
      buf = b;
    }
  }
  fclose(f);
  *len = n;
  return buf;
}

static int exists(const char *path)
{
  struct stat st;
  return stat(path, &st) == 0;
}

/* A complete SVG document: the header, a body, the closing tag. */
static int is_svg(const char *buf, size_t len)
{
  static const char tail[] = "</svg>\n";
  return buf && len > 200 && strstr(buf, "<svg") != NULL &&
         memcmp(buf + len - (sizeof tail - 1), tail, sizeof tail - 1) == 0;
}

/* Does the SVG hold text s (ASCII)?  The svg device writes every
 * character of a text as a character reference, "&#x47;". */
static int contains(const char *buf, size_t len, const char *s)
{
  char enc[512];
  size_t k = 0;
  for (; *s && k + 8 < sizeof enc; s++)
    k += (size_t)snprintf(enc + k, sizeof enc - k, "&#x%x;", (unsigned)(unsigned char)*s);
  for (size_t i = 0; buf && i + k <= len; i++)
    if (memcmp(buf + i, enc, k) == 0)
      return 1;
  return 0;
}

/* Draws the picture as NAME.svg, then again as NAME-again.svg and over
 * NAME.svg; checks both calls give a complete SVG and the same bytes, and
 * that no temporary is left.  Returns the bytes (caller frees). */
static char *draw(const char *name, const iso_model *m, const iso_environment *env,
                  const iso_env_result *res, size_t *len)
{
  char a[4600], b[4600], t[4700];
  snprintf(a, sizeof a, "%s/%s.svg", dir(), name);
  snprintf(b, sizeof b, "%s/%s-again.svg", dir(), name);
  ASSERT_EQ_INT(iso_plot_environment(a, m, env, res), ISO_OK);
  ASSERT_EQ_INT(iso_plot_environment(b, m, env, res), ISO_OK);
  size_t la, lb;
  char *ba = read_all(a, &la), *bb = read_all(b, &lb);
  ASSERT_TRUE(is_svg(ba, la));
  ASSERT_TRUE(la == lb && ba && bb && memcmp(ba, bb, la) == 0);
  ASSERT_EQ_INT(iso_plot_environment(a, m, env, res), ISO_OK); /* over an existing file */
  size_t lc;
  char *bc = read_all(a, &lc);
  ASSERT_TRUE(lc == la && bc && ba && memcmp(ba, bc, la) == 0);
  snprintf(t, sizeof t, "%s.tmp", a);
  ASSERT_TRUE(!exists(t));
  snprintf(t, sizeof t, "%s.tmp", b);
  ASSERT_TRUE(!exists(t));
  free(bb);
  free(bc);
  if (!keep_dir)
    remove(b);
  *len = la;
  return ba;
}

static void drop(const char *name)
{
  if (keep_dir)
    return;
  char a[4600];
  snprintf(a, sizeof a, "%s/%s.svg", dir(), name);
  remove(a);
}

/* ---- a solved layout ------------------------------------------------------- */

typedef struct layout {
  iso_problem *p;
  iso_model *m; /* a copy, to set limits on */
  iso_modes modes;
  double zeta[6];
} layout;

static int layout_load(layout *L)
{
  memset(L, 0, sizeof *L);
  iso_diag dg;
  if (iso_problem_load(SEED1, &L->p, &dg) != ISO_OK) {
    FAILF("%s:%d: %s", dg.file, dg.line, dg.message);
    return -1;
  }
  L->m = iso_model_clone(iso_problem_model(L->p));
  iso_modal_work *w = iso_modal_work_new();
  int ok = L->m && w && iso_modal_solve(w, L->m, &L->modes) == ISO_OK &&
           iso_model_get_damping(L->m, L->zeta) == ISO_OK;
  iso_modal_work_free(w);
  if (!ok) {
    FAILF("cannot solve %s", SEED1);
    return -1;
  }
  return 0;
}

static void layout_free(layout *L)
{
  iso_model_free(L->m);
  iso_problem_free(L->p);
}

static const double psd_f[] = {20, 80, 350, 2000};
static const double psd_v[] = {0.01, 0.04, 0.04, 0.007};

static iso_environment psd_env(int axis)
{
  iso_environment e;
  memset(&e, 0, sizeof e);
  e.name = "random vibration";
  e.kind = ISO_ENV_PSD;
  e.axis = axis;
  e.n = 4;
  e.f_hz = psd_f;
  e.value = psd_v;
  return e;
}

static const double sweep_f[] = {5, 500};
static const double list_f[] = {10, 40, 60, 100, 300};

static iso_environment sine_env(int sweep)
{
  iso_environment e;
  memset(&e, 0, sizeof e);
  e.name = sweep ? "sine sweep" : "sine dwell";
  e.kind = ISO_ENV_SINE;
  e.axis = sweep ? 0 : 1;
  e.n = sweep ? 2 : 5;
  e.f_hz = sweep ? sweep_f : list_f;
  e.amplitude_g = sweep ? 1.0 : 0.5;
  e.sweep = sweep;
  return e;
}

static iso_environment static_env(void)
{
  iso_environment e;
  memset(&e, 0, sizeof e);
  e.name = "crash load";
  e.kind = ISO_ENV_STATIC;
  e.axis = -1;
  e.load_g[0] = 1.5;
  e.load_g[2] = -9.0;
  return e;
}

static iso_environment half_sine_env(void)
{
  iso_environment e;
  memset(&e, 0, sizeof e);
  e.name = "shock";
  e.kind = ISO_ENV_HALF_SINE;
  e.axis = 2;
  e.peak_g = 20.0;
  e.duration_s = 0.011;
  return e;
}

/* A transient result filled by hand: a half-sine input and decaying
 * oscillations at the CG, n samples over t_end seconds. */
static int synthetic_transient(iso_env_result *r, size_t n, double t_end, size_t n_iso)
{
  memset(r, 0, sizeof *r);
  r->kind = ISO_ENV_HALF_SINE;
  r->n_curve = n;
  r->curve_x = calloc(n ? n : 1, sizeof(double));
  r->curve_input = calloc(n ? n : 1, sizeof(double));
  for (int k = 0; k < 6; k++)
    r->curve[k] = calloc(n ? n : 1, sizeof(double));
  r->n_iso = n_iso;
  r->iso = calloc(r->n_iso ? r->n_iso : 1, sizeof *r->iso);
  for (int k = 0; k < 6; k++)
    if (!r->curve[k])
      return -1;
  if (!r->curve_x || !r->curve_input || !r->iso)
    return -1;
  for (size_t i = 0; i < n; i++) {
    double t = n > 1 ? t_end * (double)i / (double)(n - 1) : 0.0, tau = 0.011;
    r->curve_x[i] = t;
    r->curve_input[i] = t < tau ? 20.0 * sin(PI * t / tau) : 0.0;
    for (int k = 0; k < 6; k++) {
      double f = 30.0 + 8.0 * k, a = k == 2 ? 28.0 : k < 3 ? 3.0 / (k + 1) : 40.0 * (k - 2);
      double y = a * exp(-60.0 * t) * sin(2 * PI * f * t);
      r->curve[k][i] = y;
      if (fabs(y) > r->cg[k])
        r->cg[k] = fabs(y);
    }
  }
  r->max_sway_fraction = 0.42;
  r->max_load_fraction = NAN;
  return 0;
}

/* ---- cases -------------------------------------------------------------------- */

static void plot_env_psd(void)
{
  layout L;
  if (layout_load(&L))
    return;
  for (int axis = 0; axis < 3; axis++) {
    iso_environment e = psd_env(axis);
    iso_env_result r;
    ASSERT_EQ_INT(iso_env_analyze(L.m, &L.modes, L.zeta, &e, NULL, 0, &r), ISO_OK);
    char name[32];
    snprintf(name, sizeof name, "psd_%c", "xyz"[axis]);
    size_t len;
    char *svg = draw(name, L.m, &e, &r, &len);
    /* the legend carries the GRMS of the translations */
    ASSERT_TRUE(svg && contains(svg, len, "GRMS"));
    free(svg);
    drop(name);
    iso_env_result_free(&r);
  }
  layout_free(&L);
}

static void plot_env_sine(void)
{
  layout L;
  if (layout_load(&L))
    return;
  for (int sweep = 0; sweep < 2; sweep++) {
    iso_environment e = sine_env(sweep);
    iso_env_result r;
    ASSERT_EQ_INT(iso_env_analyze(L.m, &L.modes, L.zeta, &e, NULL, 0, &r), ISO_OK);
    size_t len;
    const char *name = sweep ? "sine_sweep" : "sine_list";
    free(draw(name, L.m, &e, &r, &len));
    drop(name);
    iso_env_result_free(&r);
  }
  layout_free(&L);
}

static void plot_env_static(void)
{
  layout L;
  if (layout_load(&L))
    return;
  iso_environment e = static_env();
  size_t n = iso_model_isolator_count(L.m);
  /* three ways: no sway space, all with one, some with one */
  for (int variant = 0; variant < 3; variant++) {
    for (size_t i = 0; i < n; i++) {
      double sway = variant == 0 ? 0.0 : variant == 1 ? 0.25 + 0.05 * (double)i
                                     : i % 2         ? 0.3
                                                     : 0.0;
      ASSERT_EQ_INT(iso_model_set_isolator_limits(L.m, i, 0.0, sway), ISO_OK);
    }
    iso_env_result r;
    ASSERT_EQ_INT(iso_env_analyze(L.m, &L.modes, L.zeta, &e, NULL, 0, &r), ISO_OK);
    char name[32];
    snprintf(name, sizeof name, "static_%d", variant);
    size_t len;
    char *svg = draw(name, L.m, &e, &r, &len);
    if (variant > 0)
      ASSERT_TRUE(svg && contains(svg, len, "sway space"));
    free(svg);
    drop(name);
    iso_env_result_free(&r);
  }
  layout_free(&L);
}

static void plot_env_half_sine(void)
{
  layout L;
  if (layout_load(&L))
    return;
  iso_environment e = half_sine_env();
  iso_env_result r;
  size_t len;
  /* by hand: 60 ms (a time axis in ms) and 2 s (in s) */
  ASSERT_EQ_INT(synthetic_transient(&r, 600, 0.06, iso_model_isolator_count(L.m)), 0);
  free(draw("half_sine_synthetic", L.m, &e, &r, &len));
  drop("half_sine_synthetic");
  iso_env_result_free(&r);
  ASSERT_EQ_INT(synthetic_transient(&r, 4000, 2.0, iso_model_isolator_count(L.m)), 0);
  e.kind = ISO_ENV_TIME_HISTORY;
  r.kind = ISO_ENV_TIME_HISTORY;
  free(draw("time_history_synthetic", L.m, &e, &r, &len));
  drop("time_history_synthetic");
  iso_env_result_free(&r);
  /* and analyzed */
  e = half_sine_env();
  ASSERT_EQ_INT(iso_env_analyze(L.m, &L.modes, L.zeta, &e, NULL, 0, &r), ISO_OK);
  free(draw("half_sine", L.m, &e, &r, &len));
  drop("half_sine");
  iso_env_result_free(&r);
  layout_free(&L);
}

/* Zeros, negatives, NaN and infinities on log and linear axes; one point;
 * no points; a curve of exact zeros beside non-zero ones. */
static void plot_env_awkward_values(void)
{
  layout L;
  if (layout_load(&L))
    return;
  iso_environment e = psd_env(2);
  iso_env_result r;
  ASSERT_EQ_INT(iso_env_analyze(L.m, &L.modes, L.zeta, &e, NULL, 0, &r), ISO_OK);
  for (size_t i = 0; i < r.n_curve; i += 7) {
    r.curve[0][i] = 0.0;
    r.curve[1][i] = -1.0;
    r.curve[2][i] = NAN;
    r.curve[3][i] = INFINITY;
    r.curve_input[i] = -INFINITY;
  }
  r.curve_x[3] = 0.0;
  r.curve_x[4] = -5.0;
  r.curve_x[5] = NAN;
  for (size_t i = 0; i < r.n_curve; i++)
    r.curve[4][i] = 0.0; /* an exact zero */
  r.cg[1] = NAN;
  size_t len;
  free(draw("awkward_psd", L.m, &e, &r, &len));
  drop("awkward_psd");
  /* everything zero or NaN */
  for (size_t i = 0; i < r.n_curve; i++) {
    for (int k = 0; k < 6; k++)
      r.curve[k][i] = k % 2 ? 0.0 : NAN;
    r.curve_input[i] = 0.0;
  }
  free(draw("awkward_psd_zero", L.m, &e, &r, &len));
  drop("awkward_psd_zero");
  /* one point, then none */
  iso_env_result_free(&r);
  ASSERT_EQ_INT(iso_env_analyze(L.m, &L.modes, L.zeta, &e, NULL, 0, &r), ISO_OK);
  size_t n_full = r.n_curve;
  r.curve_x[0] = 100.0;
  r.n_curve = 1;
  free(draw("awkward_psd_one", L.m, &e, &r, &len));
  drop("awkward_psd_one");
  r.n_curve = 0;
  free(draw("awkward_psd_none", L.m, &e, &r, &len));
  drop("awkward_psd_none");
  r.n_curve = n_full;
  iso_env_result_free(&r);

  /* sine at one frequency */
  static const double one_f[] = {50};
  iso_environment s = sine_env(0);
  s.n = 1;
  s.f_hz = one_f;
  ASSERT_EQ_INT(iso_env_analyze(L.m, &L.modes, L.zeta, &s, NULL, 0, &r), ISO_OK);
  free(draw("awkward_sine_one", L.m, &s, &r, &len));
  drop("awkward_sine_one");
  iso_env_result_free(&r);

  /* transient: NaN gaps, one sample, no samples, rotations of round-off size */
  iso_environment h = half_sine_env();
  ASSERT_EQ_INT(synthetic_transient(&r, 300, 0.05, iso_model_isolator_count(L.m)), 0);
  for (size_t i = 100; i < 110; i++)
    r.curve[0][i] = NAN;
  r.curve_x[200] = INFINITY;
  for (size_t i = 0; i < r.n_curve; i++)
    for (int k = 3; k < 6; k++)
      r.curve[k][i] = 1e-16 * sin((double)i * (k + 1));
  free(draw("awkward_transient", L.m, &h, &r, &len));
  drop("awkward_transient");
  r.n_curve = 1;
  free(draw("awkward_transient_one", L.m, &h, &r, &len));
  drop("awkward_transient_one");
  r.n_curve = 0;
  free(draw("awkward_transient_none", L.m, &h, &r, &len));
  drop("awkward_transient_none");
  r.n_curve = 300;
  iso_env_result_free(&r);

  /* static: NaN and huge deflections, names with PLplot's escape */
  iso_environment st = static_env();
  st.name = "odd #name \x01 \xff";
  ASSERT_EQ_INT(iso_env_analyze(L.m, &L.modes, L.zeta, &st, NULL, 0, &r), ISO_OK);
  r.iso[1].deflection[0] = NAN;
  r.iso[1].deflection[1] = NAN;
  r.iso[1].deflection[2] = NAN;
  r.iso[2].sway_fraction = 7.5;
  r.iso[3].sway_fraction = NAN;
  r.iso[4].sway_fraction = 0.5;
  free(draw("awkward_static", L.m, &st, &r, &len));
  drop("awkward_static");
  iso_env_result_free(&r);
  layout_free(&L);
}

/* Hundreds of isolators: bars become a stepped outline, names thin out. */
static void plot_env_many_isolators(void)
{
  iso_model *m = iso_model_new(ISO_UNITS_SI);
  ASSERT_TRUE(m != NULL);
  if (!m)
    return;
  iso_model_set_mass(m, 50.0);
  double J[3][3] = {{5, 0, 0}, {0, 6, 0}, {0, 0, 7}};
  iso_model_set_inertia(m, J);
  size_t counts[2] = {40, 1000};
  for (int c = 0; c < 2; c++) {
    while (iso_model_isolator_count(m) < counts[c]) {
      size_t i = iso_model_isolator_count(m);
      char name[32];
      snprintf(name, sizeof name, "mount_%zu", i + 1);
      double a = 2 * PI * (double)i / (double)counts[c];
      iso_isolator iso = {name, {0.3 * cos(a), 0.3 * sin(a), 0.0}, {1e4, 1e4, 2e4}, {0, 0, 0}};
      ASSERT_EQ_INT(iso_model_add_isolator(m, &iso), ISO_OK);
    }
    size_t n = iso_model_isolator_count(m);
    iso_env_result r;
    memset(&r, 0, sizeof r);
    r.kind = ISO_ENV_STATIC;
    r.n_iso = n;
    r.iso = calloc(n, sizeof *r.iso);
    ASSERT_TRUE(r.iso != NULL);
    if (!r.iso)
      break;
    for (size_t i = 0; i < n; i++) {
      double d = 0.004 + 0.003 * sin(0.05 * (double)i);
      r.iso[i].deflection[2] = -d;
      r.iso[i].sway_fraction = i % 3 ? d / 0.006 : NAN;
      r.iso[i].load_fraction = NAN;
    }
    iso_environment e = static_env();
    char name[32];
    snprintf(name, sizeof name, "static_many_%zu", n);
    size_t len;
    free(draw(name, m, &e, &r, &len));
    drop(name);
    free(r.iso);
  }
  iso_model_free(m);
}

/* A path in a missing directory, and a path that is a directory: ISO_EIO,
 * nothing written, no temporary left. */
static void plot_env_io_errors(void)
{
  layout L;
  if (layout_load(&L))
    return;
  iso_environment e = psd_env(2);
  iso_env_result r;
  ASSERT_EQ_INT(iso_env_analyze(L.m, &L.modes, L.zeta, &e, NULL, 0, &r), ISO_OK);
  char p[4600], t[4700];
  snprintf(p, sizeof p, "%s/missing/psd.svg", dir());
  ASSERT_EQ_INT(iso_plot_environment(p, L.m, &e, &r), ISO_EIO);
  ASSERT_TRUE(!exists(p));
  snprintf(t, sizeof t, "%s.tmp", p);
  ASSERT_TRUE(!exists(t));
  snprintf(t, sizeof t, "%s/missing", dir());
  ASSERT_TRUE(!exists(t));

  snprintf(p, sizeof p, "%s/a_directory", dir());
  ASSERT_EQ_INT(mkdir(p, 0777), 0);
  ASSERT_EQ_INT(iso_plot_environment(p, L.m, &e, &r), ISO_EIO);
  snprintf(t, sizeof t, "%s.tmp", p);
  ASSERT_TRUE(!exists(t));
  rmdir(p);

  /* and the static picture, the other code path */
  iso_env_result_free(&r);
  iso_environment s = static_env();
  ASSERT_EQ_INT(iso_env_analyze(L.m, &L.modes, L.zeta, &s, NULL, 0, &r), ISO_OK);
  snprintf(p, sizeof p, "%s/missing/static.svg", dir());
  ASSERT_EQ_INT(iso_plot_environment(p, L.m, &s, &r), ISO_EIO);
  snprintf(t, sizeof t, "%s.tmp", p);
  ASSERT_TRUE(!exists(p) && !exists(t));
  iso_env_result_free(&r);
  layout_free(&L);
}

static void plot_env_bad_arguments(void)
{
  layout L;
  if (layout_load(&L))
    return;
  iso_environment e = psd_env(2);
  iso_env_result r;
  ASSERT_EQ_INT(iso_env_analyze(L.m, &L.modes, L.zeta, &e, NULL, 0, &r), ISO_OK);
  char p[4600];
  snprintf(p, sizeof p, "%s/bad.svg", dir());
  ASSERT_EQ_INT(iso_plot_environment(NULL, L.m, &e, &r), ISO_EINVAL);
  ASSERT_EQ_INT(iso_plot_environment("", L.m, &e, &r), ISO_EINVAL);
  ASSERT_EQ_INT(iso_plot_environment(p, NULL, &e, &r), ISO_EINVAL);
  ASSERT_EQ_INT(iso_plot_environment(p, L.m, NULL, &r), ISO_EINVAL);
  ASSERT_EQ_INT(iso_plot_environment(p, L.m, &e, NULL), ISO_EINVAL);
  iso_environment other = sine_env(1); /* kind differs from the result's */
  ASSERT_EQ_INT(iso_plot_environment(p, L.m, &other, &r), ISO_EINVAL);
  e.axis = 3;
  ASSERT_EQ_INT(iso_plot_environment(p, L.m, &e, &r), ISO_EINVAL);
  e.axis = 2;
  double *keep = r.curve[4];
  r.curve[4] = NULL;
  ASSERT_EQ_INT(iso_plot_environment(p, L.m, &e, &r), ISO_EINVAL);
  r.curve[4] = keep;
  iso_env_result_free(&r);
  iso_environment s = static_env();
  ASSERT_EQ_INT(iso_env_analyze(L.m, &L.modes, L.zeta, &s, NULL, 0, &r), ISO_OK);
  r.n_iso--; /* not this model's result */
  ASSERT_EQ_INT(iso_plot_environment(p, L.m, &s, &r), ISO_EINVAL);
  r.n_iso++;
  iso_env_result_free(&r);
  ASSERT_TRUE(!exists(p));
  layout_free(&L);
}

/* Nothing on stdout or stderr, also for odd names and empty curves. */
static void plot_env_quiet(void)
{
  layout L;
  if (layout_load(&L))
    return;
  char cap[4600];
  snprintf(cap, sizeof cap, "%s/captured.txt", dir());
  fflush(stdout);
  fflush(stderr);
  int fd = open(cap, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  int out = dup(1), err = dup(2);
  ASSERT_TRUE(fd >= 0 && out >= 0 && err >= 0);
  if (fd < 0 || out < 0 || err < 0)
    return;
  dup2(fd, 1);
  dup2(fd, 2);
  int ok = 1;
  char p[4600];
  snprintf(p, sizeof p, "%s/quiet.svg", dir());
  iso_env_result r;
  iso_environment envs[4] = {psd_env(0), sine_env(1), static_env(), half_sine_env()};
  envs[0].name = "";
  envs[1].name = "##";
  envs[2].name = NULL;
  for (int k = 0; k < 4; k++) {
    ok &= iso_env_analyze(L.m, &L.modes, L.zeta, &envs[k], NULL, 0, &r) == ISO_OK;
    ok &= iso_plot_environment(p, L.m, &envs[k], &r) == ISO_OK;
    size_t n = r.n_curve;
    r.n_curve = 0;
    if (envs[k].kind != ISO_ENV_STATIC)
      ok &= iso_plot_environment(p, L.m, &envs[k], &r) == ISO_OK;
    r.n_curve = n;
    iso_env_result_free(&r);
  }
  snprintf(p, sizeof p, "%s/missing/quiet.svg", dir());
  iso_environment e = psd_env(1);
  ok &= iso_env_analyze(L.m, &L.modes, L.zeta, &e, NULL, 0, &r) == ISO_OK;
  ok &= iso_plot_environment(p, L.m, &e, &r) == ISO_EIO;
  iso_env_result_free(&r);
  fflush(stdout);
  fflush(stderr);
  dup2(out, 1);
  dup2(err, 2);
  close(out);
  close(err);
  close(fd);
  ASSERT_TRUE(ok);
  size_t len;
  char *text = read_all(cap, &len);
  ASSERT_EQ_INT(len, 0);
  if (len)
    fprintf(stderr, "printed: %.*s\n", (int)(len > 400 ? 400 : len), text);
  free(text);
  remove(cap);
  snprintf(p, sizeof p, "%s/quiet.svg", dir());
  remove(p);
  layout_free(&L);
}

static const test_case cases[] = {
    {"plot_env_psd", plot_env_psd},
    {"plot_env_sine", plot_env_sine},
    {"plot_env_static", plot_env_static},
    {"plot_env_half_sine", plot_env_half_sine},
    {"plot_env_awkward_values", plot_env_awkward_values},
    {"plot_env_many_isolators", plot_env_many_isolators},
    {"plot_env_io_errors", plot_env_io_errors},
    {"plot_env_bad_arguments", plot_env_bad_arguments},
    {"plot_env_quiet", plot_env_quiet},
};

int main(int argc, char **argv)
{
  int rc = test_main(cases, sizeof cases / sizeof cases[0], argc, argv);
  if (out_dir[0] && !keep_dir && strcmp(out_dir, ".") != 0 && rmdir(out_dir) != 0)
    fprintf(stderr, "%s left behind: %s\n", out_dir, strerror(errno));
  return rc;
}
