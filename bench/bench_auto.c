/*
 * bench_auto.c - how reliable is `auto`?  A benchmark, not a test.
 *
 * Generates seeded random design problems around hidden feasible layouts:
 * a random body (mass, inertia with products, CG offset) on 6-10 random
 * isolators (positions, stiffnesses, rotations); 10-20 variables driving
 * positions, shared stiffnesses and rotations; goals built from the hidden
 * layout's own modes so that it meets them: a +/-2 % band around each of
 * the six frequencies (modes 1 and 6 hard), a target on one mode (1 %),
 * a separation goal and,
 * when the hidden layout allows, a decoupling goal.  Bounds contain the
 * hidden point off centre; the start point is drawn until it fails a goal.
 * Each algorithm gets the same problems, 20000 evaluations and 60 s.
 *
 * usage: isolayout_bench_auto [PROBLEMS] [SEED]
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "isolayout.h"

static unsigned long long rng_state;
static double uniform(double lo, double hi)
{
  rng_state = rng_state * 6364136223846793005ULL + 1442695040888963407ULL;
  return lo + (hi - lo) * (double)(rng_state >> 11) / 9007199254740992.0;
}

/* Appends printf output to a growing buffer. */
typedef struct sbuf {
  char *s;
  size_t n, cap;
} sbuf;
static void sb(sbuf *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void sb(sbuf *b, const char *fmt, ...)
{
  va_list ap;
  for (;;) {
    va_start(ap, fmt);
    int k = vsnprintf(b->s + b->n, b->cap - b->n, fmt, ap);
    va_end(ap);
    if ((size_t)k < b->cap - b->n) {
      b->n += (size_t)k;
      return;
    }
    b->cap = 2 * b->cap + (size_t)k + 256;
    b->s = realloc(b->s, b->cap);
  }
}

typedef struct var_spec {
  char set[256];
  double value, lo, hi;
} var_spec;

/* Builds problem text with a design section; returns NULL when the hidden
 * layout is unusable (near-repeated roots). */
static char *make_problem(int *n_var_out)
{
  sbuf b = {NULL, 0, 0};
  double mass = uniform(2, 40);
  double L = uniform(0.1, 0.4); /* body size, m */
  double J[3] = {mass * L * L * uniform(0.05, 0.15), mass * L * L * uniform(0.05, 0.15),
                 mass * L * L * uniform(0.05, 0.15)};
  int n_iso = 6 + (int)uniform(0, 5);
  sb(&b, "units: SI\nbody:\n  mass: %.17g\n  inertia: {Jx: %.17g, Jy: %.17g, Jz: %.17g, Jxy: %.17g}\n"
         "  cg: [%.17g, %.17g, %.17g]\n", mass, J[0], J[1], J[2], 0.05 * J[0] * uniform(-1, 1),
     0.05 * L * uniform(-1, 1), 0.05 * L * uniform(-1, 1), 0.3 * L * uniform(0.5, 1));
  double pos[10][3], k[10][3], rot[10][3];
  double kbase = mass * pow(2 * M_PI * uniform(15, 60), 2) / n_iso;
  sb(&b, "isolators:\n");
  for (int i = 0; i < n_iso; i++) {
    double ang = 2 * M_PI * i / n_iso + uniform(-0.3, 0.3);
    pos[i][0] = L * cos(ang) * uniform(0.6, 1.0);
    pos[i][1] = L * sin(ang) * uniform(0.6, 1.0);
    pos[i][2] = L * uniform(-0.1, 0.3);
    for (int a = 0; a < 3; a++) {
      k[i][a] = kbase * uniform(0.5, 1.5);
      rot[i][a] = uniform(-20, 20);
    }
    sb(&b, "  - {name: I%d, position: [%.17g, %.17g, %.17g], stiffness: [%.17g, %.17g, %.17g], "
           "rotation: [%.17g, %.17g, %.17g]}\n",
       i + 1, pos[i][0], pos[i][1], pos[i][2], k[i][0], k[i][1], k[i][2], rot[i][0], rot[i][1],
       rot[i][2]);
  }
  sb(&b, "damping: {ratio: 0.05}\n");
  /* Variables: a random mix of single position coordinates, per-isolator
   * stiffness axes and rotations; each field once. */
  int n_var = 10 + (int)uniform(0, 11);
  var_spec v[20];
  int used[10][9];
  memset(used, 0, sizeof used);
  for (int j = 0; j < n_var; j++) {
    int i, f;
    do {
      i = (int)uniform(0, n_iso);
      f = (int)uniform(0, 9);
    } while (used[i][f]);
    used[i][f] = 1;
    static const char *const fn[9] = {"x", "y", "z", "kx", "ky", "kz", "rx", "ry", "rz"};
    snprintf(v[j].set, sizeof v[j].set, "I%d.%s", i + 1, fn[f]);
    double val = f < 3 ? pos[i][f] : f < 6 ? k[i][f - 3] : rot[i][f - 6];
    double w = f < 3 ? 0.5 * L : f < 6 ? val : 30.0;
    double left = uniform(0.1, 0.9);
    v[j].value = val;
    v[j].lo = val - left * w;
    v[j].hi = val + (1 - left) * w;
    if (f >= 3 && f < 6 && v[j].lo < 0.05 * val)
      v[j].lo = 0.05 * val;
  }
  /* The hidden layout's modes. */
  iso_problem *p = NULL;
  iso_diag d;
  if (iso_problem_load_string("hidden", b.s, b.n, &p, &d) != ISO_OK) {
    fprintf(stderr, "generator bug: %s:%d:%d: %s\n", d.file, d.line, d.column, d.message);
    exit(3);
  }
  iso_modal_work *w = iso_modal_work_new();
  iso_modes md;
  iso_modal_solve(w, iso_problem_model(p), &md);
  iso_modal_work_free(w);
  iso_problem_free(p);
  double minratio = 1e9, minshare = 1;
  int assign[6];
  iso_assign_modes(md.ked, assign);
  for (int j = 0; j < 6; j++) {
    if (j < 5 && md.freq_hz[j + 1] / md.freq_hz[j] < minratio)
      minratio = md.freq_hz[j + 1] / md.freq_hz[j];
    if (md.ked[j][assign[j]] < minshare)
      minshare = md.ked[j][assign[j]];
  }
  if (minratio < 1.01 || md.n_rigid) {
    free(b.s);
    return NULL;
  }
  int tm = (int)uniform(0, 6);
  sb(&b, "design:\n  variables:\n");
  for (int j = 0; j < n_var; j++)
    sb(&b, "    - {name: v%d, set: [%s], bounds: [%.17g, %.17g], start: %.17g}\n", j + 1,
       v[j].set, v[j].lo, v[j].hi, uniform(v[j].lo, v[j].hi));
  sb(&b, "  goals:\n");
  for (int j = 0; j < 6; j++)
    sb(&b, "    - band: {modes: [%d], min_hz: %.17g, max_hz: %.17g, hard: %s}\n", j + 1,
       md.freq_hz[j] * 0.98, md.freq_hz[j] * 1.02, j == 0 || j == 5 ? "true" : "false");
  sb(&b, "    - target: {mode: %d, hz: %.17g, tolerance: 0.01}\n", tm + 1, md.freq_hz[tm]);
  sb(&b, "    - separation: {min_ratio: %.17g}\n", 1 + 0.7 * (minratio - 1));
  if (minshare > 0.6)
    sb(&b, "    - decoupling: {min_fraction: %.17g}\n", minshare - 0.05);
  sb(&b, "  optimizer: {algorithm: auto, max_evaluations: 20000, max_seconds: 60, seed: 1}\n");
  *n_var_out = n_var;
  return b.s;
}

static int cmp_double(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

int main(int argc, char **argv)
{
  int n_prob = argc > 1 ? atoi(argv[1]) : 50;
  rng_state = argc > 2 ? strtoull(argv[2], NULL, 10) : 12345;
  static const char *const algs[] = {"auto", "LN_BOBYQA", "LN_COBYLA", "LD_MMA", "GN_ISRES",
                                     "G_MLSL_LDS"};
  enum { NA = sizeof algs / sizeof algs[0] };
  int ok[NA] = {0};
  double *times[NA];
  for (int a = 0; a < NA; a++)
    times[a] = calloc((size_t)n_prob, sizeof(double));
  int made = 0, failing_start = 0;
  while (made < n_prob) {
    int n_var = 0;
    char *text = make_problem(&n_var);
    if (!text)
      continue;
    iso_problem *p = NULL;
    iso_diag d;
    if (iso_problem_load_string("generated", text, strlen(text), &p, &d) != ISO_OK) {
      fprintf(stderr, "generator bug: %d:%d: %s\n", d.line, d.column, d.message);
      return 3;
    }
    /* The start must fail a goal. */
    iso_objective *o = iso_objective_new(iso_problem_model(p), iso_problem_design(p), 0);
    double x[20];
    for (int j = 0; j < n_var; j++)
      x[j] = iso_design_variable(iso_problem_design(p), (size_t)j)->start;
    iso_evaluation ev;
    iso_objective_eval(o, x, NULL, &ev);
    iso_objective_free(o);
    if (ev.n_satisfied == ev.n_goals) {
      iso_problem_free(p);
      free(text);
      continue;
    }
    failing_start++;
    for (int a = 0; a < NA; a++) {
      iso_optimize_options opt = {*iso_design_settings(iso_problem_design(p)), NULL, NULL,
                                  NULL, 1.0, 0};
      snprintf(opt.settings.algorithm, sizeof opt.settings.algorithm, "%s", algs[a]);
      iso_optimize_result r;
      if (iso_optimize(iso_problem_model(p), iso_problem_design(p), &opt, &r) == ISO_OK) {
        ok[a] += r.outcome == ISO_OPT_SATISFIED;
        times[a][made] = r.wall_seconds;
        iso_optimize_result_free(&r);
      }
    }
    iso_problem_free(p);
    free(text);
    made++;
    fprintf(stderr, "\r%d/%d problems", made, n_prob);
  }
  fprintf(stderr, "\n");
  printf("%d random problems (10-20 variables, +/-2 %% band per mode, 2 hard, target, separation, decoupling "
         "when feasible; every start fails a goal)\n",
         made);
  printf("%-12s %10s %14s %14s\n", "algorithm", "success", "median time s", "max time s");
  for (int a = 0; a < NA; a++) {
    qsort(times[a], (size_t)made, sizeof(double), cmp_double);
    printf("%-12s %9.0f%% %14.4f %14.4f\n", algs[a], 100.0 * ok[a] / made, times[a][made / 2],
           times[a][made - 1]);
    free(times[a]);
  }
  (void)failing_start;
  return 0;
}
