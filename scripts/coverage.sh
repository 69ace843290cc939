#!/usr/bin/env bash
# Line coverage of src/ by the whole test suite (CI): a Debug build with
# gcc --coverage in build-cov/, ctest, then gcovr (Debian) prints the
# per-file table and the total for src/.
#
# Usage: scripts/coverage.sh          Environment: ISOLAYOUT_JOBS (default 2)
set -euo pipefail

ROOT_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT_DIR"
JOBS="${ISOLAYOUT_JOBS:-2}"

# The flags come from the command line (a coverage build is the user's
# choice); CMakeLists.txt itself never sets CMAKE_C_FLAGS.  Atomic counters:
# the sweep runner's threads would otherwise race them (negative counts).
cmake -S . -B build-cov -DCMAKE_BUILD_TYPE=Debug \
  "-DCMAKE_C_FLAGS=--coverage -fprofile-update=atomic" -DCMAKE_EXE_LINKER_FLAGS=--coverage \
  -DCMAKE_SHARED_LINKER_FLAGS=--coverage >/dev/null
cmake --build build-cov -j"$JOBS" >/dev/null
find build-cov -name '*.gcda' -delete
if [[ $(id -u) -eq 0 ]]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
# The suite's verdict is CI's steps 2, 3 and 5; here it is the measure.  A
# test that fails in this slow instrumented build (a timing ratio on a
# loaded machine) is shown, and the figure is still printed.
if ! ctest --test-dir build-cov -j"$JOBS" --output-on-failure --no-tests=error >build-cov/ctest.log 2>&1; then
  echo "coverage: some tests failed in the instrumented build:"
  sed -n '/The following tests FAILED/,$p' build-cov/ctest.log
fi
tail -n 3 build-cov/ctest.log
gcovr --root . --filter 'src/' --object-directory build-cov --gcov-ignore-parse-errors --print-summary build-cov |
  tee build-cov/coverage.txt | tail -n 40
