#!/bin/sh
# Builds the libFuzzer target for the problem-file loader.
#   tests/fuzz/build.sh [OUT]      (OUT defaults to build-fuzz/fuzz_problem)
# Environment: CC (default clang), EXTRA_CFLAGS, SANITIZERS
# (default fuzzer,address,undefined), ISO_ROOT (a tree with src/ and
# include/ to build instead of this checkout, e.g. a snapshot).
# The library sources are compiled directly into the fuzzer with the
# sanitizers (the report layer needs PLplot and is left out; the CLI too).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "${ISO_ROOT:-$here/../..}" && pwd)
out=${1:-"$here/../../build-fuzz/fuzz_problem"}
CC=${CC:-clang}
SANITIZERS=${SANITIZERS:-fuzzer,address,undefined}
mkdir -p "$(dirname "$out")"

srcs=""
for f in "$root"/src/util/*.c "$root"/src/core/*.c "$root"/src/search/*.c \
         "$root"/src/io/*.c "$root"/src/sweep/*.c; do
  case "$(basename "$f")" in
    sweep_mpi.c|version.c) ;; # version.c needs the header CMake generates
    *) srcs="$srcs $f" ;;
  esac
done

# -fno-sanitize-recover: any UBSan finding aborts, so libFuzzer keeps it.
# -ffp-contract=off as in CMakeLists.txt (bit-exact round trips).
# shellcheck disable=SC2086
$CC -std=gnu11 -g -O1 -fno-omit-frame-pointer -ffp-contract=off \
  -fsanitize="$SANITIZERS" -fno-sanitize-recover=all \
  -I"$root/include" \
  -I"$root/src/util" -I"$root/src/core" -I"$root/src/search" -I"$root/src/io" -I"$root/src/sweep" \
  $(pkg-config --cflags lapacke libfyaml nlopt) \
  ${EXTRA_CFLAGS:-} \
  $srcs "$here/fuzz_problem.c" \
  -o "$out" \
  $(pkg-config --libs lapacke libfyaml nlopt) -lm -ldl
echo "built $out"
