#!/usr/bin/env bash
# Checks the installed package of each given (configured, built) build
# directory: `cmake --install` into a fresh prefix, then, outside the tree,
#   - tests/package/cmake: a program built with find_package(isolayout CONFIG REQUIRED),
#   - tests/package/pkgconfig: the same program built with
#     `pkg-config --cflags --libs isolayout`,
# each solving problems/seed_example1.yaml and checking its first frequency
# (31.00 Hz, the seed's printed value), and the installed CLI's --version.
#
# Usage: scripts/package-check.sh BUILD_DIR...     (e.g. build build-shared)
# Environment: ISOLAYOUT_PKG_TMP  where the prefixes and consumers go
#              (default: a fresh mktemp -d, removed at the end).
set -euo pipefail

ROOT_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
[[ $# -ge 1 ]] || { sed -n '2,14p' "$0"; exit 2; }

if [[ -n "${ISOLAYOUT_PKG_TMP:-}" ]]; then
  TMP="$ISOLAYOUT_PKG_TMP"; mkdir -p "$TMP"
else
  TMP="$(mktemp -d)"; trap 'rm -rf "$TMP"' EXIT
fi
EXAMPLE="$ROOT_DIR/problems/seed_example1.yaml"
VERSION="$(sed -n 's/^project(isolayout VERSION \([0-9.]*\).*/\1/p' "$ROOT_DIR/CMakeLists.txt")"

for build in "$@"; do
  build="$(cd "$build" && pwd)"
  name="$(basename "$build")"
  prefix="$TMP/$name/prefix"
  work="$TMP/$name/consumers"
  rm -rf "$TMP/$name"
  mkdir -p "$work"
  shared="$(sed -n 's/^BUILD_SHARED_LIBS:[A-Z]*=//p' "$build/CMakeCache.txt")"
  echo "==> $name (BUILD_SHARED_LIBS=${shared:-OFF}): cmake --install into $prefix"
  cmake --install "$build" --prefix "$prefix" >/dev/null
  for f in isolayoutConfig.cmake isolayoutConfigVersion.cmake isolayoutTargets.cmake; do
    [[ -n "$(find "$prefix" -path "*/cmake/isolayout/$f")" ]] \
      || { echo "package-check: $f not installed" >&2; exit 1; }
  done
  pcdir="$(dirname "$(find "$prefix" -name isolayout.pc | head -n 1)")"
  [[ -f "$pcdir/isolayout.pc" ]] || { echo "package-check: isolayout.pc not installed" >&2; exit 1; }
  libdir="$(cd "$pcdir/.." && pwd)"
  # Consumers are built from a copy outside the source tree.
  cp -r "$ROOT_DIR/tests/package/." "$work/"

  echo "==> $name: consumer through find_package(isolayout CONFIG REQUIRED)"
  cmake -S "$work/cmake" -B "$work/cmake/build" -DCMAKE_BUILD_TYPE=Release \
        -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
  cmake --build "$work/cmake/build" >/dev/null
  "$work/cmake/build/consumer_cmake" "$EXAMPLE"

  echo "==> $name: consumer through pkg-config --cflags --libs isolayout"
  got="$(PKG_CONFIG_PATH="$pcdir" pkg-config --modversion isolayout)"
  [[ "$got" == "$VERSION" ]] || { echo "package-check: isolayout.pc says $got, CMakeLists.txt $VERSION" >&2; exit 1; }
  PKG_CONFIG_PATH="$pcdir" make -s -C "$work/pkgconfig" O="$work/pkgconfig"
  LD_LIBRARY_PATH="$libdir" "$work/pkgconfig/consumer_pkgconfig" "$EXAMPLE"

  echo "==> $name: installed CLI"
  out="$("$prefix/bin/isolayout" --version)"
  [[ "$out" == "isolayout $VERSION" ]] || { echo "package-check: '$out'" >&2; exit 1; }
  echo "$out"
done
echo "package-check: OK ($*)"
