/*
 * cmd_bench.c - `isolayout bench`: complete modal solutions per second.
 *
 * Each evaluation moves one isolator (round robin) by a small alternating
 * offset, then assembles, solves and derives everything iso_modes holds,
 * so no evaluation repeats the previous one.  A benchmark, not a test.
 */
#include <math.h>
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
  iso_problem *p = cli_load(path);
  if (!p)
    return CLI_BAD_INPUT;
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
  if (iso_problem_design(p))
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
