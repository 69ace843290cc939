#!/usr/bin/env bash
# YAML parse speed (a benchmark, not a test; README "Faults", the YAML
# paragraph): generates a problem file of N isolators (default 100,000,
# about 8.8 MB), then times REPS parses of it by the YAML layer alone
# (iso__ytree_parse, CPU time of each; the static library of BUILD_DIR) and
# one `isolayout check` of it.
#
# Usage: scripts/bench-yaml.sh [BUILD_DIR]   (default build; a static build)
# Environment: BENCH_ISOLATORS (default 100000), BENCH_REPS (default 9, <= 64)
set -euo pipefail

ROOT_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT_DIR"
BUILD="${1:-build}"
N="${BENCH_ISOLATORS:-100000}"
REPS="${BENCH_REPS:-9}"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT

awk -v n="$N" 'BEGIN { srand(7)
  print "name: big\nunits: in-lbf\ngravity: 386\nbody:\n  mass: 35000"
  print "  inertia: [804000, 1213000, 1035000]\ndefaults:\n  stiffness: [12, 16, 12]\nisolators:"
  for (i = 1; i <= n; i++)
    printf "  - {name: I%d, position: [%.4f, %.4f, %.4f], stiffness: [%.1f, %.1f, %.1f]}\n",
      i, rand() * 20 - 10, -3.91, rand() * 20 - 10, 10 + rand() * 5, 14 + rand() * 5, 10 + rand() * 5
  print "damping:\n  ratio: 0.10" }' > "$TMP/big.yaml"

cat > "$TMP/parse_bench.c" <<'CEOF'
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "yaml_int.h"

static double cpu(void)
{
  struct timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

int main(int argc, char **argv)
{
  FILE *f = fopen(argv[1], "rb");
  if (!f || fseek(f, 0, SEEK_END))
    return 1;
  long n = ftell(f);
  rewind(f);
  char *buf = malloc((size_t)n + 1);
  if (!buf || fread(buf, 1, (size_t)n, f) != (size_t)n)
    return 1;
  fclose(f);
  int reps = atoi(argv[2]);
  double t[64];
  for (int r = 0; r < reps; r++) {
    ytree *tree;
    iso_diag d = {0};
    double t0 = cpu();
    iso_status s = iso__ytree_parse(buf, (size_t)n, &tree, &d);
    t[r] = cpu() - t0;
    if (s != ISO_OK) {
      printf("parse error %d:%d %s\n", d.line, d.column, d.message);
      return 1;
    }
    iso__ytree_free(tree);
  }
  qsort(t, (size_t)reps, sizeof *t, cmp);
  printf("%ld bytes, %d parses: CPU time min %.3f s, median %.3f s, max %.3f s (%.1f MB/s)\n", n,
         reps, t[0], t[reps / 2], t[reps - 1], n / 1e6 / t[reps / 2]);
  return 0;
}
CEOF
cc -O2 -Isrc/io -Iinclude -I"$BUILD/include" "$TMP/parse_bench.c" "$BUILD/libisolayout.a" \
  $(pkg-config --libs yaml-0.1) -lm -o "$TMP/parse_bench"
echo "bench-yaml: $N isolators, $(wc -c < "$TMP/big.yaml") bytes"
"$TMP/parse_bench" "$TMP/big.yaml" "$REPS"
/usr/bin/time -f "bench-yaml: isolayout check: %e s wall, %U s user, %M KB" \
  "$BUILD/isolayout" check "$TMP/big.yaml" > /dev/null
