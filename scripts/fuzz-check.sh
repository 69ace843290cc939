#!/usr/bin/env bash
# Bounded coverage-guided fuzzing (CI): builds the libFuzzer targets of
# tests/fuzz/ (clang from Debian) and runs each for FUZZ_SECONDS (default
# 60) from its committed seed corpus tests/fuzz/corpus/<target>/, with
# AddressSanitizer, UndefinedBehaviorSanitizer and LeakSanitizer
# (tests/lsan.supp; full stacks so its entries match).  Any crash, leak,
# timeout (5 s) or memory blow-up (2 GB) fails the step; the input is kept
# under build-fuzz/artifacts/.
#
# Usage: scripts/fuzz-check.sh [TARGET...]   (default: problem sweep csv)
# Environment: FUZZ_SECONDS
set -euo pipefail

ROOT_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT_DIR"
SECONDS_EACH="${FUZZ_SECONDS:-60}"
TARGETS=("$@")
[[ ${#TARGETS[@]} -gt 0 ]] || TARGETS=(problem sweep csv)
OUT="$ROOT_DIR/build-fuzz"

FUZZ_TARGETS="${TARGETS[*]}" tests/fuzz/build.sh "$OUT"
mkdir -p "$OUT/artifacts"
for t in "${TARGETS[@]}"; do
  corpus="$OUT/corpus-$t"          # what this run adds; the seeds stay as committed
  mkdir -p "$corpus"
  dict=()
  [[ "$t" == csv ]] || dict=(-dict=tests/fuzz/yaml.dict)
  echo "==> fuzz_$t for ${SECONDS_EACH}s (seeds: tests/fuzz/corpus/$t, $(ls tests/fuzz/corpus/$t | wc -l) files)"
  ASAN_OPTIONS="fast_unwind_on_malloc=0:malloc_context_size=30" \
  LSAN_OPTIONS="suppressions=$ROOT_DIR/tests/lsan.supp:print_suppressions=0" \
    "$OUT/fuzz_$t" -max_len=4096 -timeout=5 -rss_limit_mb=2048 \
      -max_total_time="$SECONDS_EACH" -print_final_stats=1 "${dict[@]}" \
      -artifact_prefix="$OUT/artifacts/$t-" "$corpus" "tests/fuzz/corpus/$t" 2>&1 |
    grep -E '^(INFO: Seed|#[0-9]+[[:space:]]+(INITED|DONE))|^stat::number_of_executed_units|^stat::average_exec_per_sec|ERROR|SUMMARY|^Done' || true
  # A crash, leak, timeout or memory blow-up fails the step.  A slow-unit
  # artifact (a unit past libFuzzer's -report_slow_units, 10 s, which a
  # loaded machine can stall an ordinary unit into; the 5 s -timeout is what
  # catches a real hang) is only reported.
  if ls "$OUT/artifacts/$t-slow-unit-"* >/dev/null 2>&1; then
    echo "fuzz-check: fuzz_$t reported a slow unit (not a failure): $(ls "$OUT/artifacts/$t-slow-unit-"*)"
  fi
  if ls "$OUT/artifacts/$t-"{crash,leak,timeout,oom}-* >/dev/null 2>&1; then
    echo "fuzz-check: fuzz_$t found a problem: $(ls "$OUT/artifacts/$t-"{crash,leak,timeout,oom}-* 2>/dev/null)" >&2
    exit 1
  fi
done
echo "fuzz-check: OK (${TARGETS[*]}, ${SECONDS_EACH}s each)"
