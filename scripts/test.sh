#!/usr/bin/env bash
# README Quick start, command 2: (re)build and run the test suite with ctest.
# Extra arguments are passed to ctest, e.g. scripts/test.sh -R modes -V
# Works from any directory (it cd's to the repository root).
# Exit status is ctest's (non-zero also when no test is registered).
set -euo pipefail

ROOT_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT_DIR"

JOBS="${ISOLAYOUT_JOBS:-2}"

if [[ ! -f build/CMakeCache.txt ]]; then
  echo "==> build/ is not configured yet: configuring (Release)"
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
fi

echo "==> Building (cmake --build build -j$JOBS)"
cmake --build build -j"$JOBS"

# Open MPI refuses to run as root unless told it may (CI and chroots run as root).
if [[ $(id -u) -eq 0 ]]; then
  export OMPI_ALLOW_RUN_AS_ROOT="${OMPI_ALLOW_RUN_AS_ROOT:-1}"
  export OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="${OMPI_ALLOW_RUN_AS_ROOT_CONFIRM:-1}"
fi

# --no-tests=error: a build that registers no test at all is a failure, not a pass.
echo "==> Running tests (ctest --test-dir build --output-on-failure --no-tests=error $*)"
exec ctest --test-dir build --output-on-failure --no-tests=error "$@"
