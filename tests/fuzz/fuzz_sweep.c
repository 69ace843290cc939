/*
 * fuzz_sweep.c - libFuzzer target for the sweep-file loader
 * (iso_sweep_load()).  The input is the sweep file; beside it lies
 * base.yaml, a copy of the avionics box (so `base: base.yaml` in the seeds
 * loads; a mutated base name mostly fails to read, which is checked too).
 * Contract: ISO_OK with a sweep, or a failure with a good diagnostic
 * (fuzz_common.h) and no sweep; a loaded sweep's first and last cases are
 * generated (iso_sweep_case) and its size estimated (iso_sweep_estimate).
 * Inputs asking for 10^6 samples or more are skipped (huge_samples()).
 * Build: tests/fuzz/build.sh; see tests/fuzz/README.md.
 */
#include "fuzz_common.h"
#include "isolayout/model.h"
#include "isolayout/sweep.h"
#include "isolayout/sweep_run.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* problems/avionics_box_si.yaml, copied in at build time (build.sh). */
static const char base_text[] = {
#include "fuzz_sweep_base.inc"
};

/* A sweep of millions of samples is valid (the Latin hypercube keeps up
 * to 10^8 strata, docs/sweeps.md) and takes seconds to plan: not what the
 * fuzzer is for.  Such inputs are skipped (-1: not kept). */
static int huge_samples(const uint8_t *data, size_t size)
{
  char buf[4097];
  size_t n = size < 4096 ? size : 4096;
  memcpy(buf, data, n);
  buf[n] = 0;
  for (size_t i = 0; i < n; i++)
    if (!buf[i])
      buf[i] = ' ';
  for (const char *p = strstr(buf, "samples"); p; p = strstr(p + 1, "samples")) {
    const char *q = p + 7;
    while (*q == ' ' || *q == '"' || *q == '\'' || *q == ':' || *q == '\t')
      q++;
    if (strtod(q, NULL) >= 1e6)
      return 1;
  }
  return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  if (huge_samples(data, size))
    return -1;
  static int have_base;
  char path[256], base[256];
  if (!have_base) /* once: a sweep only reads its base */
    fuzz_write("base.yaml", base_text, sizeof base_text, base, sizeof base);
  have_base = 1;
  fuzz_write("sweep.yaml", data, size, path, sizeof path);
  iso_sweep *s = (iso_sweep *)1;
  iso_diag d;
  memset(&d, 0, sizeof d);
  iso_status st = iso_sweep_load(path, &s, &d);
  if (st != ISO_OK) {
    if (s)
      abort();
    fuzz_check_diag(st, &d);
    return 0;
  }
  if (!s)
    abort();
  size_t n = iso_sweep_case_count(s);
  size_t cols = iso_sweep_column_count(s);
  double *values = calloc(cols ? cols : 1, sizeof *values);
  iso_model *m = iso_model_clone(iso_problem_model(iso_sweep_base(s)));
  char msg[256];
  if (values && m && n > 0) {
    (void)iso_sweep_case(s, 0, values, m, NULL, msg, sizeof msg);
    (void)iso_sweep_case(s, n - 1, values, m, NULL, msg, sizeof msg);
  }
  iso_sweep_size est;
  (void)iso_sweep_estimate(s, &est);
  iso_model_free(m);
  free(values);
  iso_sweep_free(s);
  return 0;
}
