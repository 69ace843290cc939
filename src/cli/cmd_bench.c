/*
 * cmd_bench.c - `isolayout bench`: complete modal solutions per second.
 *
 * Each evaluation moves one isolator (round robin) by a small alternating
 * offset, then assembles, solves and derives everything iso_modes holds,
 * so no evaluation repeats the previous one.  A benchmark, not a test.
 *
 * A robust evaluation of the problem's layout (bench_robust) solves 64
 * samples whose isolator stiffnesses differ from the nominal ones by
 * normal relative changes (3 sigma = 10 %, each isolator axis, a fixed
 * seed), with iso_modal_solve_near() in the nominal's modal basis and, for
 * comparison, with a fresh LAPACK solve each; both are given in units of
 * one bare LAPACK solve (iso_modal_solve_matrices) of the nominal layout.
 * With a design, bench_robust_eval times the whole evaluation the search
 * makes (iso_robust_eval(): samples built, solved near, scored).
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cli.h"

static double now_seconds(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The CPU time of this thread, for the robust timings: on a machine shared
 * with other jobs a block that is preempted counts only the time it ran,
 * so the ratio of two timings does not depend on which block the
 * scheduler interrupted.  Wall time where there is no thread clock. */
static double cpu_seconds(void)
{
#ifdef CLOCK_THREAD_CPUTIME_ID
  struct timespec ts;
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) == 0)
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
#endif
  return now_seconds();
}

/* splitmix64 and Box-Muller: the bench's fixed-seed normal numbers. */
static double bench_uniform(uint64_t *s)
{
  uint64_t z = (*s += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return ((double)(z >> 11) + 0.5) * (1.0 / 9007199254740992.0); /* in (0, 1) */
}

static double bench_normal(uint64_t *s)
{
  double u = bench_uniform(s), v = bench_uniform(s);
  return sqrt(-2.0 * log(u)) * cos(2.0 * 3.14159265358979323846 * v);
}

#define ROBUST_SAMPLES 64
#define ROBUST_BLOCKS 40 /* each timing is the best of this many blocks */

/* The samples' stiffness matrices Ks[ROBUST_SAMPLES]: every isolator
 * stiffness of m times (1 + 0.1 / 3 N(0, 1)), fixed seed, on the scratch
 * model sm.  0, or -1 when a stiffness is refused. */
static int robust_samples(const iso_model *m, iso_model *sm, double (*Ks)[6][6])
{
  uint64_t seed = 0x9e37ab1e5eedULL;
  size_t n_iso = iso_model_isolator_count(m);
  for (int s = 0; s < ROBUST_SAMPLES; s++) {
    for (size_t i = 0; i < n_iso; i++)
      for (int a = 0; a < 3; a++) {
        iso_field f = (iso_field)(ISO_FIELD_KX + a);
        double k = iso_model_get_field(m, i, f) * (1 + 0.1 / 3 * bench_normal(&seed));
        if (iso_model_set_field(sm, i, f, k > 0 ? k : 0) != ISO_OK)
          return -1;
      }
    iso_model_stiffness_matrix(sm, Ks[s]);
  }
  return 0;
}

/* The nominal layout's matrices, its samples and the work the timed
 * loops share. */
typedef struct robust_bench {
  double M[6][6], K[6][6], g;
  double (*Ks)[6][6];        /* [ROBUST_SAMPLES] */
  iso_modal_work *w;
  iso_modes nominal;
  iso_modal_basis b;
  size_t n_bare, n_rob;      /* bare solves and robust evaluations per block */
} robust_bench;

/* The four timings, each the best block's, per solve or evaluation. */
typedef struct robust_times {
  double bare, setup, fast, lapack;
  double checksum;
  int fallbacks, sweeps;     /* of the first block's first evaluation */
} robust_times;

/* One block: bare solves, the nominal solve with its basis, the samples
 * on the basis path (or its fallback), the same samples by LAPACK; each
 * timing kept when it is the best so far.  0, or -1 when a solve fails. */
static int robust_block(robust_bench *B, int first, robust_times *T)
{
  iso_modes r;
  iso_modal_near_info info;
  double t0 = cpu_seconds();
  for (size_t e = 0; e < B->n_bare; e++) {
    if (iso_modal_solve_matrices(B->w, B->M, B->K, B->g, &r) != ISO_OK)
      return -1;
    T->checksum += r.freq_hz[0];
  }
  /* the nominal solve and the basis a robust evaluation starts from */
  double t1 = cpu_seconds();
  for (size_t e = 0; e < B->n_rob; e++) {
    if (iso_modal_solve_matrices(B->w, B->M, B->K, B->g, &B->nominal) != ISO_OK ||
        iso_modal_basis_set(&B->b, &B->nominal) != ISO_OK)
      return -1;
    T->checksum += B->nominal.freq_hz[0];
  }
  /* the samples on the basis path (or its fallback) */
  double t2 = cpu_seconds();
  for (size_t e = 0; e < B->n_rob; e++)
    for (int s = 0; s < ROBUST_SAMPLES; s++) {
      if (iso_modal_solve_near(B->w, &B->b, B->M, B->Ks[s], B->g, &r, &info) != ISO_OK)
        return -1;
      T->checksum += r.freq_hz[0];
      if (first && e == 0) {
        T->fallbacks += info.path == ISO_MODAL_PATH_LAPACK;
        T->sweeps += info.sweeps;
      }
    }
  /* the same samples, each a LAPACK solve */
  double t3 = cpu_seconds();
  for (size_t e = 0; e < B->n_rob; e++)
    for (int s = 0; s < ROBUST_SAMPLES; s++) {
      if (iso_modal_solve_matrices(B->w, B->M, B->Ks[s], B->g, &r) != ISO_OK)
        return -1;
      T->checksum += r.freq_hz[0];
    }
  double t4 = cpu_seconds();
  T->bare = fmin(T->bare, (t1 - t0) / (double)B->n_bare);
  T->setup = fmin(T->setup, (t2 - t1) / (double)B->n_rob);
  T->fast = fmin(T->fast, (t3 - t2) / (double)B->n_rob);
  T->lapack = fmin(T->lapack, (t4 - t3) / (double)B->n_rob);
  return 0;
}

static void print_robust(const robust_times *T, int json)
{
  double t_bare = T->bare, t_fast = T->fast, t_lapack = T->lapack;
  double t_total = T->setup + t_fast;
  if (json)
    printf(", \"bare_solve_seconds\": %.9f, \"robust_samples\": %d, "
           "\"robust_samples_seconds\": %.9f, \"robust_samples_bare_solves\": %.2f, "
           "\"robust_setup_seconds\": %.9f, \"robust_seconds\": %.9f, "
           "\"robust_bare_solves\": %.2f, \"robust_fallbacks\": %d, "
           "\"robust_lapack_seconds\": %.9f, \"robust_lapack_bare_solves\": %.2f",
           t_bare, ROBUST_SAMPLES, t_fast, t_fast / t_bare, T->setup, t_total,
           t_total / t_bare, T->fallbacks, t_lapack, t_lapack / t_bare);
  else
    printf("robust evaluation, %d stiffness samples (3 sigma 10 %%), best of %d blocks (CPU time): "
           "basis path %.1f us = %.2f bare solves (%.1f us = %.2f with the nominal solve and "
           "basis; %d fell back to LAPACK, %.1f sweeps per sample); LAPACK per sample %.1f us "
           "= %.2f bare solves; per sample %.2f us against %.2f us (%.1fx); bare solve %.2f us "
           "(checksum %.6g)\n",
           ROBUST_SAMPLES, ROBUST_BLOCKS, 1e6 * t_fast, t_fast / t_bare, 1e6 * t_total,
           t_total / t_bare, T->fallbacks, (double)T->sweeps / ROBUST_SAMPLES, 1e6 * t_lapack,
           t_lapack / t_bare, 1e6 * t_fast / ROBUST_SAMPLES, 1e6 * t_lapack / ROBUST_SAMPLES,
           t_lapack / t_fast, 1e6 * t_bare, T->checksum);
}

/* The robust evaluation of m (see the file comment): the nominal solve,
 * iso_modal_basis_set() and ROBUST_SAMPLES near solves, against the same
 * samples solved by LAPACK, both in units of one bare solve of the nominal.
 * The samples' K are assembled beforehand (the same for either way). */
static int bench_robust(const iso_model *m, size_t n, int json)
{
  robust_bench B = {.Ks = malloc(ROBUST_SAMPLES * sizeof *B.Ks), .w = iso_modal_work_new()};
  iso_model *sm = iso_model_clone(m);
  int rc = CLI_FAILED;
  if (!B.Ks || !sm || !B.w)
    goto done;
  iso_model_mass_matrix(m, B.M);
  iso_model_stiffness_matrix(m, B.K);
  if (robust_samples(m, sm, B.Ks) != 0)
    goto done;
  B.g = iso_model_gravity(m);
  if (iso_modal_solve_matrices(B.w, B.M, B.K, B.g, &B.nominal) != ISO_OK ||
      iso_modal_basis_set(&B.b, &B.nominal) != ISO_OK)
    goto done;
  /* Short blocks, the four timings interleaved, each in thread CPU time,
   * and the best block of each: on a shared machine a slow moment then
   * spoils a block, not a timing.  The bare and the basis-path blocks are
   * about as long (n / 200 bare solves, n / 3200 robust evaluations of
   * some 16 bare solves each), so that neither is favoured by fitting
   * between interruptions more often. */
  B.n_bare = n / 200 + 1;
  B.n_rob = n / 3200 + 1;
  robust_times T = {INFINITY, INFINITY, INFINITY, INFINITY, 0, 0, 0};
  for (int blk = 0; blk < ROBUST_BLOCKS; blk++)
    if (robust_block(&B, blk == 0, &T) != 0)
      goto done;
  print_robust(&T, json);
  rc = CLI_OK;
done:
  if (rc != CLI_OK)
    fprintf(stderr, "isolayout bench: error: the robust evaluation failed\n");
  iso_modal_work_free(B.w);
  iso_model_free(sm);
  free(B.Ks);
  return rc;
}

/* The whole robust evaluation the search makes (iso_robust_eval(): the
 * samples built from the layout, solved near it and scored on the goals),
 * at the design's start, with the design's robust section or, without
 * one, 64 stiffness samples at 3 sigma = 10 % (seed 1); in units of a bare
 * LAPACK solve of the same layout timed in the same blocks. */
static int bench_robust_eval(const iso_problem *p, size_t n, int json)
{
  const iso_model *m = iso_problem_model(p);
  const iso_design *d = iso_problem_design(p);
  iso_robust_spec spec = {1, 0.10, 0, 0, 0, ROBUST_SAMPLES, 1, 0, 0.002, 10000};
  if (iso_design_robust(d)->enabled)
    spec = *iso_design_robust(d);
  size_t nv = iso_design_variable_count(d);
  double *x = malloc((nv ? nv : 1) * sizeof *x);
  iso_robust *rob = iso_robust_new(m, d, &spec, spec.samples, spec.seed, 0);
  iso_modal_work *w = iso_modal_work_new();
  int rc = CLI_FAILED;
  if (!x || !rob || !w)
    goto done;
  for (size_t i = 0; i < nv; i++)
    x[i] = iso_design_variable(d, i)->start;
  double M[6][6], K[6][6];
  iso_model_mass_matrix(m, M);
  iso_model_stiffness_matrix(m, K);
  iso_modes nominal, r;
  iso_robust_result rr;
  if (iso_modal_solve_matrices(w, M, K, iso_model_gravity(m), &nominal) != ISO_OK)
    goto done;
  size_t n_bare = n / 200 + 1, n_rob = n / (50 * spec.samples) + 1;
  double t_bare = INFINITY, t_rob = INFINITY, checksum = 0;
  for (int blk = 0; blk < ROBUST_BLOCKS; blk++) {
    double t0 = cpu_seconds();
    for (size_t e = 0; e < n_bare; e++) {
      if (iso_modal_solve_matrices(w, M, K, iso_model_gravity(m), &r) != ISO_OK)
        goto done;
      checksum += r.freq_hz[0];
    }
    double t1 = cpu_seconds();
    for (size_t e = 0; e < n_rob; e++) {
      if (iso_robust_eval(rob, x, &nominal, &rr) != ISO_OK)
        goto done;
      checksum += rr.smoothed;
    }
    double t2 = cpu_seconds();
    t_bare = fmin(t_bare, (t1 - t0) / (double)n_bare);
    t_rob = fmin(t_rob, (t2 - t1) / (double)n_rob);
  }
  if (json)
    printf(", \"robust_eval_samples\": %zu, \"robust_eval_seconds\": %.9f, "
           "\"robust_eval_bare_solves\": %.2f",
           spec.samples, t_rob, t_rob / t_bare);
  else
    printf("robust evaluation as the search makes it (iso_robust_eval, %zu samples: built, "
           "solved near the layout, scored), best of %d blocks (CPU time): %.1f us = %.2f bare solves "
           "(%.2f us a sample; yield %zu of %zu; checksum %.6g)\n",
           spec.samples, ROBUST_BLOCKS, 1e6 * t_rob, t_rob / t_bare,
           1e6 * t_rob / (double)spec.samples, rr.passed, rr.samples, checksum);
  rc = CLI_OK;
done:
  if (rc != CLI_OK)
    fprintf(stderr, "isolayout bench: error: the robust evaluation (iso_robust_eval) failed\n");
  iso_modal_work_free(w);
  iso_robust_free(rob);
  free(x);
  return rc;
}

/* Objective evaluations (modal solve + goals, then + gradients) at points
 * spread over the bounds, and two whole searches: GN_ISRES with 20000
 * evaluations and the file's own settings. */
static int bench_design(const iso_problem *p, size_t n, double solve_seconds, int json)
{
  const iso_model *m = iso_problem_model(p);
  const iso_design *d = iso_problem_design(p);
  size_t nv = iso_design_variable_count(d);
  iso_objective *o = iso_objective_new(m, d, 0);
  double *x = malloc(nv * sizeof *x), *g = malloc(nv * sizeof *g);
  if (!o || !x || !g) {
    iso_objective_free(o);
    free(x);
    free(g);
    return CLI_FAILED;
  }
  /* The same points three ways: the bare modal solve of the layout at x
   * (apply + assemble + solve), the objective, the objective + gradient. */
  iso_model *bare = iso_model_clone(m);
  iso_modal_work *w = iso_modal_work_new();
  iso_modes r0;
  double sum = 0, t[3];
  for (int way = 0; way < 3 && bare && w; way++) {
    size_t count = way == 2 ? n / 4 + 1 : n;
    double t0 = now_seconds();
    for (size_t e = 0; e < count; e++) {
      for (size_t i = 0; i < nv; i++) {
        const iso_variable *v = iso_design_variable(d, i);
        double u = (double)((e * 7919 + i * 104729) % 1000) / 999.0;
        x[i] = v->lo + u * (v->hi - v->lo);
      }
      if (way == 0) {
        iso_design_apply(d, x, bare);
        iso_modal_solve(w, bare, &r0);
        sum += r0.freq_hz[0];
      } else {
        sum += iso_objective_eval(o, x, way == 2 ? g : NULL, NULL);
      }
    }
    t[way] = (now_seconds() - t0) / (double)count;
  }
  iso_model_free(bare);
  iso_modal_work_free(w);
  (void)solve_seconds;
  iso_objective_free(o);
  free(x);
  free(g);
  iso_optimize_options opt = {*iso_design_settings(d), NULL, NULL, NULL, 1.0, 1};
  iso_optimize_result r;
  double isres = -1, own = -1;
  size_t own_evals = 0;
  strcpy(opt.settings.algorithm, "GN_ISRES");
  opt.settings.max_evaluations = 20000;
  opt.settings.max_seconds = 0;
  if (iso_optimize(m, d, &opt, &r) == ISO_OK) {
    isres = r.wall_seconds;
    iso_optimize_result_free(&r);
  }
  opt.settings = *iso_design_settings(d);
  opt.full_budget = 0;
  if (iso_optimize(m, d, &opt, &r) == ISO_OK) {
    own = r.wall_seconds;
    own_evals = r.evaluations;
    iso_optimize_result_free(&r);
  }
  if (json) {
    printf(", \"objective_per_second\": %.1f, \"objective_gradient_per_second\": %.1f, "
           "\"goal_overhead\": %.4f, \"isres_20000_seconds\": %.4f, \"study_seconds\": %.4f, "
           "\"study_evaluations\": %zu",
           1 / t[1], 1 / t[2], t[1] / t[0] - 1, isres, own, own_evals);
  } else {
    printf("bare modal solve at the design's points: %.0f per second (%.2f us)\n", 1 / t[0],
           1e6 * t[0]);
    printf("objective (solve + %zu goals): %.0f per second (%.2f us; the goal layer adds %.0f %%)\n",
           iso_design_goal_count(d), 1 / t[1], 1e6 * t[1], 100 * (t[1] / t[0] - 1));
    printf("objective + analytic gradient (%zu variables): %.0f per second (%.2f us)\n", nv,
           1 / t[2], 1e6 * t[2]);
    printf("GN_ISRES, 20000 evaluations: %.3f s\n", isres);
    printf("the study with its own settings (%s): %.3f s, %zu evaluations (checksum %.3g)\n",
           iso_design_settings(d)->algorithm, own, own_evals, sum);
  }
  return CLI_OK;
}

/* One complete analysis per environment (every output, every isolator,
 * the curves), timed against the modal solve: an upper bound on what an
 * environment goal costs, as goals compute only the outputs they need. */
static int bench_environments(const iso_problem *p, const iso_model *m, double solve_seconds,
                              int json)
{
  iso_modal_work *w = iso_modal_work_new();
  iso_modes md;
  double zeta[6] = {0, 0, 0, 0, 0, 0};
  iso_model_get_damping(m, zeta);
  if (!w || iso_modal_solve(w, m, &md) != ISO_OK) {
    iso_modal_work_free(w);
    return CLI_FAILED;
  }
  iso_modal_work_free(w);
  if (json)
    printf(", \"environments\": [");
  for (size_t e = 0; e < iso_problem_environment_count(p); e++) {
    const iso_environment *env = iso_problem_environment(p, e);
    size_t reps = 0;
    double t0 = now_seconds(), t = 0;
    iso_env_result r;
    while (reps < 20 || (t < 0.3 && reps < 100000)) {
      if (iso_env_analyze(m, &md, zeta, env, NULL, 0, &r) != ISO_OK)
        break;
      iso_env_result_free(&r);
      reps++;
      t = now_seconds() - t0;
    }
    double per = reps ? t / (double)reps : NAN;
    if (json) {
      printf("%s{\"name\": ", e ? ", " : "");
      cli_json_string(stdout, env->name);
      printf(", \"kind\": \"%s\", \"seconds\": %.9f, \"modal_solves\": %.2f}",
             iso_env_kind_name(env->kind), per, per / solve_seconds);
    } else {
      printf("environment %s (%s): %.1f us per full analysis (%.1f modal solves)\n", env->name,
             iso_env_kind_name(env->kind), 1e6 * per, per / solve_seconds);
    }
  }
  if (json)
    printf("]");
  return CLI_OK;
}

int cmd_bench(int argc, char **argv)
{
  const char *path = NULL;
  size_t n = 200000;
  int json = 0;
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--json")) {
      json = 1;
    } else if (!strcmp(argv[i], "--evaluations")) {
      if (i + 1 >= argc || cli_parse_size(argv[i + 1], &n) || n == 0)
        return cli_usage_error("bench", "--evaluations needs a positive integer");
      i++;
    } else if (argv[i][0] == '-' && argv[i][1]) {
      return cli_usage_error("bench", "unknown option '%s'", argv[i]);
    } else if (path) {
      return cli_usage_error("bench", "more than one FILE");
    } else {
      path = argv[i];
    }
  }
  if (!path)
    return cli_usage_error("bench", "missing FILE");
  iso_problem *p = NULL;
  int load_rc = cli_load(path, &p);
  if (load_rc != CLI_OK)
    return load_rc;
  iso_model *m = iso_model_clone(iso_problem_model(p));
  iso_modal_work *w = iso_modal_work_new();
  int rc = CLI_OK;
  if (!m || !w) {
    rc = CLI_FAILED;
    goto done;
  }
  size_t n_iso = iso_model_isolator_count(m);
  iso_modes r;
  double checksum = 0;
  double t0 = now_seconds();
  for (size_t e = 0; e < n; e++) {
    size_t i = e % n_iso;
    double x = iso_model_get_field(m, i, ISO_FIELD_X);
    iso_model_set_field(m, i, ISO_FIELD_X, x + ((e / n_iso) % 2 ? -1e-3 : 1e-3));
    if (iso_modal_solve(w, m, &r) != ISO_OK) {
      fprintf(stderr, "%s: error: modal solution failed at evaluation %zu\n", path, e);
      rc = CLI_FAILED;
      goto done;
    }
    checksum += r.freq_hz[0];
  }
  double dt = now_seconds() - t0;
  if (json)
    printf("{\"evaluations\": %zu, \"seconds\": %.6f, \"per_second\": %.1f, \"isolators\": %zu",
           n, dt, (double)n / dt, n_iso);
  else
    printf("%zu modal solutions of %s (%zu isolators) in %.3f s: %.0f per second "
           "(%.2f us each; checksum %.6g)\n",
           n, path, n_iso, dt, (double)n / dt, 1e6 * dt / (double)n, checksum);
  rc = bench_robust(iso_problem_model(p), n, json);
  if (rc == CLI_OK && iso_problem_design(p))
    rc = bench_robust_eval(p, n, json);
  if (rc == CLI_OK && iso_problem_design(p))
    rc = bench_design(p, n, dt / (double)n, json);
  if (rc == CLI_OK && iso_problem_environment_count(p))
    rc = bench_environments(p, iso_problem_model(p), dt / (double)n, json);
  if (json)
    printf("}\n");
done:
  iso_modal_work_free(w);
  iso_model_free(m);
  iso_problem_free(p);
  return rc;
}
