/*
 * cmd_bench.c - `isolayout bench`: complete modal solutions per second.
 *
 * Each evaluation moves one isolator (round robin) by a small alternating
 * offset, then assembles, solves and derives everything iso_modes holds,
 * so no evaluation repeats the previous one.  A benchmark, not a test.
 */
#include <string.h>
#include <time.h>

#include "cli.h"

static double now_seconds(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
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
    printf("{\"evaluations\": %zu, \"seconds\": %.6f, \"per_second\": %.1f, \"isolators\": %zu}\n",
           n, dt, (double)n / dt, n_iso);
  else
    printf("%zu modal solutions of %s (%zu isolators) in %.3f s: %.0f per second "
           "(%.2f us each; checksum %.6g)\n",
           n, path, n_iso, dt, (double)n / dt, 1e6 * dt / (double)n, checksum);
done:
  iso_modal_work_free(w);
  iso_model_free(m);
  iso_problem_free(p);
  return rc;
}
