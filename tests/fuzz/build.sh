#!/bin/sh
# Builds the libFuzzer targets:
#   fuzz_problem   the problem-file loader (iso_problem_load_string)
#   fuzz_sweep     the sweep-file loader (iso_sweep_load)
#   fuzz_csv       the time-history CSV reader (a time_history environment's file)
#   tests/fuzz/build.sh [OUTDIR]   (OUTDIR defaults to build-fuzz/; a path ending
#                                   in /fuzz_problem builds only that target there,
#                                   as before)
# Environment: CC (default clang), EXTRA_CFLAGS, SANITIZERS
# (default fuzzer,address,undefined), ISO_ROOT (a tree with src/ and
# include/ to build instead of this checkout, e.g. a snapshot),
# FUZZ_TARGETS (default "problem sweep csv").
# The library sources are compiled into each fuzzer with the sanitizers
# (the report layer needs PLplot and is left out; the CLI too).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "${ISO_ROOT:-$here/../..}" && pwd)
out=${1:-"$here/../../build-fuzz"}
targets=${FUZZ_TARGETS:-"problem sweep csv"}
case "$out" in
  */fuzz_problem) targets=problem; out=$(dirname "$out") ;;
esac
CC=${CC:-clang}
SANITIZERS=${SANITIZERS:-fuzzer,address,undefined}
mkdir -p "$out"

srcs=""
for f in "$root"/src/util/*.c "$root"/src/core/*.c "$root"/src/search/*.c \
         "$root"/src/io/*.c "$root"/src/sweep/*.c; do
  case "$(basename "$f")" in
    sweep_mpi.c|version.c) ;; # version.c needs the header CMake generates
    *) srcs="$srcs $f" ;;
  esac
done
# The base problem of fuzz_sweep, as a C initializer.
od -An -v -tx1 "$root/problems/avionics_box_si.yaml" |
  sed 's/ *\([0-9a-f][0-9a-f]\)/0x\1,/g' > "$out/fuzz_sweep_base.inc"

for t in $targets; do
  # -fno-sanitize-recover: any UBSan finding aborts, so libFuzzer keeps it.
  # -ffp-contract=off as in CMakeLists.txt (bit-exact round trips).
  # shellcheck disable=SC2086
  $CC -std=gnu11 -g -O1 -fno-omit-frame-pointer -ffp-contract=off \
    -fsanitize="$SANITIZERS" -fno-sanitize-recover=all \
    -I"$root/include" -I"$out" \
    -I"$root/src/util" -I"$root/src/core" -I"$root/src/search" -I"$root/src/io" \
    -I"$root/src/sweep" -I"$root/src/report" \
    $(pkg-config --cflags lapacke yaml-0.1 nlopt) \
    ${EXTRA_CFLAGS:-} \
    $srcs "$here/fuzz_$t.c" \
    -o "$out/fuzz_$t" \
    $(pkg-config --libs lapacke yaml-0.1 nlopt) -lm -ldl -lpthread
  echo "built $out/fuzz_$t"
done
