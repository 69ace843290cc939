/*
 * bench_auto.c - how reliable is `auto`?  A benchmark, not a test.
 *
 * Classes of seeded problems (each run through auto and single NLopt
 * algorithms on the same budget):
 *   random       the original class, below
 *   powertrain3  a powertrain (80-250 kg, full inertia tensor with
 *   powertrain4  products) on three or four mounts, stiffness-only
 *                variables (each mount's kx, ky, kz), goals from a hidden
 *                layout: a hard band over all modes, a hard +/-4 % band on
 *                the mode of DOF z, decoupling on two DOFs (z, rx)
 *   robust       powertrain4 with design.robust (5 % on every stiffness,
 *                16 samples, min_yield 0.9), 3000 evaluations
 *   objective    powertrain4 with design.objective (maximize decoupling of
 *                z and rx, or maximize margin, alternately); every
 *                algorithm runs max_seconds 0 and the budget; "as good" is
 *                auto's value within 1e-6 (relative) of the best single
 *                algorithm's among those that met every goal (also counted
 *                within 1e-3, the search's default margin; the shortfalls
 *                are listed on stderr)
 *
 * The random class: seeded random design problems around hidden feasible layouts:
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
 * usage: isolayout_bench_auto [PROBLEMS] [SEED] [CLASS]   (CLASS: one of the
 * above, or all; PROBLEMS per class, default 50 for random, 20 for the others)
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
static char *make_random(int *n_var_out)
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

/* ---- powertrains ----------------------------------------------------------- */

/* A hidden powertrain layout on n_mounts (3 or 4) mounts, or NULL when its
 * modes do not allow the goals (repeated roots, z or rx not decoupled
 * enough to ask for it).  extra: a robust or objective line for the
 * design section ("" for none). */
static char *make_powertrain(int n_mounts, const char *extra, int *n_var_out)
{
  sbuf b = {NULL, 0, 0};
  double mass = uniform(80, 250), L = uniform(0.3, 0.6);
  double J[3];
  for (int a = 0; a < 3; a++)
    J[a] = mass * L * L * uniform(0.05, 0.15);
  /* products of inertia up to 10 % of sqrt(Ji Jj): the tensor stays
   * positive definite */
  double Jxy = 0.1 * sqrt(J[0] * J[1]) * uniform(-1, 1);
  double Jxz = 0.1 * sqrt(J[0] * J[2]) * uniform(-1, 1);
  double Jyz = 0.1 * sqrt(J[1] * J[2]) * uniform(-1, 1);
  sb(&b, "units: SI\nbody:\n  mass: %.17g\n  inertia: {Jx: %.17g, Jy: %.17g, Jz: %.17g, "
         "Jxy: %.17g, Jxz: %.17g, Jyz: %.17g}\n  cg: [%.17g, %.17g, %.17g]\n",
     mass, J[0], J[1], J[2], Jxy, Jxz, Jyz, 0.05 * L * uniform(-1, 1), 0.05 * L * uniform(-1, 1),
     0.2 * L * uniform(0.5, 1));
  double pos[4][3], k[4][3];
  double kbase = mass * pow(2 * M_PI * uniform(8, 18), 2) / n_mounts;
  if (n_mounts == 3) {
    double a = L * uniform(0.5, 1.0), bb = L * uniform(0.4, 0.9), c = L * uniform(0.5, 1.0);
    double p3[3][3] = {{a, bb, 0}, {a, -bb, 0}, {-c, L * uniform(-0.1, 0.1), 0}};
    memcpy(pos, p3, sizeof p3);
  } else {
    for (int i = 0; i < 4; i++) {
      pos[i][0] = (i < 2 ? 1 : -1) * L * uniform(0.5, 1.0);
      pos[i][1] = (i % 2 ? -1 : 1) * L * uniform(0.4, 0.9);
    }
  }
  sb(&b, "isolators:\n");
  for (int i = 0; i < n_mounts; i++) {
    pos[i][2] = L * uniform(-0.2, 0.1);
    for (int a = 0; a < 3; a++)
      k[i][a] = kbase * uniform(0.3, 3.0);
    sb(&b, "  - {name: M%d, position: [%.17g, %.17g, %.17g], stiffness: [%.17g, %.17g, %.17g], "
           "rotation: [%.17g, %.17g, %.17g]}\n",
       i + 1, pos[i][0], pos[i][1], pos[i][2], k[i][0], k[i][1], k[i][2], uniform(-30, 30),
       uniform(-30, 30), uniform(-30, 30));
  }
  sb(&b, "damping: {ratio: 0.08}\n");
  iso_problem *p = NULL;
  iso_diag d;
  if (iso_problem_load_string("hidden", b.s, b.n, &p, &d) != ISO_OK) {
    fprintf(stderr, "generator bug: %s:%d:%d: %s\n", d.file, d.line, d.column, d.message);
    exit(3);
  }
  iso_modal_work *w = iso_modal_work_new();
  iso_modes md;
  iso_status st = iso_modal_solve(w, iso_problem_model(p), &md);
  iso_modal_work_free(w);
  iso_problem_free(p);
  int assign[6];
  iso_assign_modes(md.ked, assign);
  double minratio = 1e9, share = 1, fz = 0;
  for (int j = 0; j < 6; j++) {
    if (j < 5 && md.freq_hz[j + 1] / md.freq_hz[j] < minratio)
      minratio = md.freq_hz[j + 1] / md.freq_hz[j];
    if ((assign[j] == 2 || assign[j] == 3) && md.ked[j][assign[j]] < share)
      share = md.ked[j][assign[j]];
    if (assign[j] == 2)
      fz = md.freq_hz[j];
  }
  if (st != ISO_OK || minratio < 1.01 || md.n_rigid || share < 0.6) {
    free(b.s);
    return NULL;
  }
  sb(&b, "design:\n  variables:\n");
  static const char *const ax[3] = {"kx", "ky", "kz"};
  int n_var = 0;
  for (int i = 0; i < n_mounts; i++)
    for (int a = 0; a < 3; a++) {
      double lo = k[i][a] * uniform(0.2, 0.7), hi = k[i][a] * uniform(1.5, 4.0);
      sb(&b, "    - {name: k%d%s, set: [M%d.%s], bounds: [%.17g, %.17g], start: %.17g}\n", i + 1,
         ax[a], i + 1, ax[a], lo, hi, uniform(lo, hi));
      n_var++;
    }
  sb(&b, "  goals:\n");
  sb(&b, "    - band: {modes: all, min_hz: %.17g, max_hz: %.17g, hard: true}\n",
     md.freq_hz[0] * 0.9, md.freq_hz[5] * 1.1);
  sb(&b, "    - band: {dof: z, min_hz: %.17g, max_hz: %.17g, hard: true}\n", fz * 0.96,
     fz * 1.04);
  sb(&b, "    - decoupling: {dofs: [z, rx], min_fraction: %.17g}\n", share - 0.03);
  sb(&b, "%s", extra);
  *n_var_out = n_var;
  return b.s;
}

/* ---- the classes ----------------------------------------------------------- */

typedef struct bench_class {
  const char *name;
  const char *description;
  int mounts;           /* 0: the random class */
  int kind;             /* 0 goals only, 1 robust, 2 objective */
  size_t budget;
  double max_seconds;
  const char *const *algs;
} bench_class;

static const char *const algs_all[] = {"auto",     "LN_BOBYQA", "LN_COBYLA", "LD_MMA",
                                       "GN_ISRES", "G_MLSL_LDS", NULL};
static const char *const algs_free[] = {"auto", "LN_BOBYQA", "LN_COBYLA", "LN_SBPLX",
                                        "GN_ISRES", "G_MLSL_LDS", NULL};

static const bench_class classes[] = {
    {"random", "10-20 variables, +/-2 % band per mode (2 hard), target, separation, "
               "decoupling when feasible", 0, 0, 20000, 60, algs_all},
    {"powertrain3", "3 mounts, full inertia tensor, 9 stiffness variables, hard bands (all "
                    "modes, z +/-4 %), decoupling of z and rx", 3, 0, 20000, 60, algs_all},
    {"powertrain4", "4 mounts, as powertrain3 with 12 stiffness variables", 4, 0, 20000, 60,
     algs_all},
    {"robust", "powertrain4 with robust: {stiffness: 0.05, samples: 16, min_yield: 0.9}", 4, 1,
     3000, 60, algs_free},
    {"objective", "powertrain4 with objective maximize decoupling (z, rx) or margin, "
                  "max_seconds 0", 4, 2, 20000, 0, algs_free},
};

/* One generated problem of class c (NULL: draw again). */
static char *make_problem(const bench_class *c, int index, int *n_var)
{
  if (!c->mounts)
    return make_random(n_var);
  char extra[512];
  const char *obj = index % 2 ? "{maximize: margin}" : "{maximize: decoupling, dofs: [z, rx]}";
  snprintf(extra, sizeof extra,
           "%s%s%s%s  optimizer: {algorithm: auto, max_evaluations: %zu, max_seconds: %g, "
           "seed: 1}\n",
           c->kind == 1 ? "  robust: {stiffness: 0.05, samples: 16, seed: 3, min_yield: 0.9}\n"
                        : "",
           c->kind == 2 ? "  objective: " : "", c->kind == 2 ? obj : "",
           c->kind == 2 ? "\n" : "", c->budget, c->max_seconds);
  return make_powertrain(c->mounts, extra, n_var);
}

static int cmp_double(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

/* Whether the start (the design's starts) fails a goal. */
static int start_fails(const iso_problem *p, int n_var)
{
  iso_objective *o = iso_objective_new(iso_problem_model(p), iso_problem_design(p), 0);
  double x[20];
  for (int j = 0; j < n_var; j++)
    x[j] = iso_design_variable(iso_problem_design(p), (size_t)j)->start;
  iso_evaluation ev;
  iso_objective_eval(o, x, NULL, &ev);
  iso_objective_free(o);
  return ev.n_satisfied < ev.n_goals;
}

enum { MAX_ALGS = 8 };

typedef struct class_stats {
  int ok[MAX_ALGS];
  double *times[MAX_ALGS];
  int auto_missed;      /* some single algorithm met every goal, auto did not */
  int with_objective;   /* objective problems where some algorithm met every goal */
  int auto_as_good;     /* ... and auto's objective was at least the best single one's */
  int auto_within;      /* ... or within 1e-3 of it (relative; the search's margin) */
  double worst_gap;     /* the largest relative shortfall of auto's objective */
} class_stats;

/* Runs every algorithm on one problem; returns 0, or -1 when a search failed. */
static void run_problem(const bench_class *c, const iso_problem *p, int na, int made,
                        class_stats *cs)
{
  int sat[MAX_ALGS] = {0};
  double val[MAX_ALGS];
  for (int a = 0; a < na; a++) {
    iso_optimize_options opt = {*iso_design_settings(iso_problem_design(p)), NULL, NULL, NULL,
                                1.0, 0};
    snprintf(opt.settings.algorithm, sizeof opt.settings.algorithm, "%s", c->algs[a]);
    iso_optimize_result r;
    val[a] = NAN;
    if (iso_optimize(iso_problem_model(p), iso_problem_design(p), &opt, &r) == ISO_OK) {
      sat[a] = r.outcome == ISO_OPT_SATISFIED;
      cs->ok[a] += sat[a];
      cs->times[a][made] = r.wall_seconds;
      val[a] = r.objective_value;
      iso_optimize_result_free(&r);
    }
  }
  int any = 0;
  double best = -INFINITY;
  for (int a = 1; a < na; a++)
    if (sat[a]) {
      any = 1;
      best = val[a] > best ? val[a] : best; /* every bench objective is maximized */
    }
  if (any && !sat[0])
    cs->auto_missed++;
  if (c->kind == 2 && any) {
    cs->with_objective++;
    double gap = sat[0] ? (best - val[0]) / fmax(fabs(best), 1e-300) : INFINITY;
    cs->auto_as_good += gap <= 1e-6;
    cs->auto_within += gap <= 1e-3;
    cs->worst_gap = gap > cs->worst_gap ? gap : cs->worst_gap;
    if (gap > 1e-6) { /* which algorithm did better, on stderr */
      fprintf(stderr, "\n  problem %d (%s): auto %.9g", made + 1,
              iso_design_objective(iso_problem_design(p))->quantity, val[0]);
      for (int a = 1; a < na; a++)
        if (sat[a] && val[a] > val[0] * (1 + 1e-6))
          fprintf(stderr, ", %s %.9g", c->algs[a], val[a]);
      fputc('\n', stderr);
    }
  }
}

static void run_class(const bench_class *c, int n_prob)
{
  int na = 0;
  while (c->algs[na])
    na++;
  class_stats cs;
  memset(&cs, 0, sizeof cs);
  for (int a = 0; a < na; a++)
    cs.times[a] = calloc((size_t)n_prob, sizeof(double));
  int made = 0;
  while (made < n_prob) {
    int n_var = 0;
    char *text = make_problem(c, made, &n_var);
    if (!text)
      continue;
    iso_problem *p = NULL;
    iso_diag d;
    if (iso_problem_load_string("generated", text, strlen(text), &p, &d) != ISO_OK) {
      fprintf(stderr, "generator bug: %d:%d: %s\n%s", d.line, d.column, d.message, text);
      exit(3);
    }
    free(text);
    if (!start_fails(p, n_var)) {
      iso_problem_free(p);
      continue;
    }
    run_problem(c, p, na, made, &cs);
    iso_problem_free(p);
    made++;
    fprintf(stderr, "\r%s: %d/%d problems", c->name, made, n_prob);
  }
  fprintf(stderr, "\n");
  printf("\n%s: %d problems (%s; every start fails a goal; %zu evaluations%s)\n", c->name,
         made, c->description, c->budget, c->max_seconds > 0 ? ", 60 s" : "");
  printf("| algorithm | success | median time s | worst time s |\n|---|---:|---:|---:|\n");
  for (int a = 0; a < na; a++) {
    qsort(cs.times[a], (size_t)made, sizeof(double), cmp_double);
    printf("| %s | %.0f %% | %.4f | %.4f |\n", c->algs[a], 100.0 * cs.ok[a] / made,
           cs.times[a][made / 2], cs.times[a][made - 1]);
    free(cs.times[a]);
  }
  printf("auto missed the goals where a single algorithm met them: %d of %d\n", cs.auto_missed,
         made);
  if (c->kind == 2)
    printf("objective: auto at least as good as the best single algorithm on %d of %d "
           "(within 1e-3 relative: %d; worst shortfall %.3g relative)\n",
           cs.auto_as_good, cs.with_objective, cs.auto_within, cs.worst_gap);
  fflush(stdout);
}

int main(int argc, char **argv)
{
  int n_prob = argc > 1 ? atoi(argv[1]) : 0;
  unsigned long long seed = argc > 2 ? strtoull(argv[2], NULL, 10) : 12345;
  const char *which = argc > 3 ? argv[3] : "all";
  int ran = 0;
  for (size_t i = 0; i < sizeof classes / sizeof classes[0]; i++) {
    if (strcmp(which, "all") && strcmp(which, classes[i].name))
      continue;
    rng_state = seed ^ (0x9E3779B97F4A7C15ULL * i); /* each class its own stream */
    run_class(&classes[i], n_prob > 0 ? n_prob : classes[i].mounts ? 20 : 50);
    ran++;
  }
  if (!ran) {
    fprintf(stderr, "usage: isolayout_bench_auto [PROBLEMS] [SEED] [CLASS]: unknown class '%s'\n",
            which);
    return 2;
  }
  return 0;
}
