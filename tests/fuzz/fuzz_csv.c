/*
 * fuzz_csv.c - libFuzzer target for the time-history CSV reader
 * (environment_read.c, reached through iso_problem_load_string()).  The
 * input is h.csv, the file of a time_history environment of a fixed
 * problem.  Contract: as fuzz_problem (fuzz_common.h); a problem that
 * loads holds the one environment.  The record is not analyzed: the
 * transient integration of a record whose times span hours takes up to
 * its step limit, seconds under the sanitizers, and would read as a hang.  Build: tests/fuzz/build.sh; see tests/fuzz/README.md.
 */
#include "fuzz_common.h"
#include "isolayout/environment.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static const char problem[] =
    "units: SI\n"
    "body: {mass: 4.6, inertia: [0.021, 0.032, 0.041]}\n"
    "defaults: {stiffness: [90000, 90000, 130000]}\n"
    "damping: {ratio: 0.05}\n"
    "isolators:\n"
    "  - {name: FL, position: [0.1, 0.07, -0.04]}\n"
    "  - {name: FR, position: [0.1, -0.07, -0.04]}\n"
    "  - {name: RL, position: [-0.1, 0.07, -0.04]}\n"
    "  - {name: RR, position: [-0.1, -0.07, -0.04]}\n"
    "environments:\n"
    "  - {name: rec, kind: time_history, axis: z, file: h.csv}\n";

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  char csv[256], name[256];
  fuzz_write("h.csv", data, size, csv, sizeof csv);
  snprintf(name, sizeof name, "%s/p.yaml", fuzz_tmpdir());
  iso_problem *p = (iso_problem *)1;
  iso_diag d;
  memset(&d, 0, sizeof d);
  iso_status st = iso_problem_load_string(name, problem, sizeof problem - 1, &p, &d);
  if (st != ISO_OK) {
    if (p)
      abort();
    fuzz_check_diag(st, &d);
    return 0;
  }
  if (iso_problem_environment_count(p) != 1)
    abort();
  iso_problem_free(p);
  return 0;
}
