#!/usr/bin/env bash
# Allocation-failure loop over CLI commands (CI): with tests/oom_shim.c
# preloaded, the k-th malloc/calloc/realloc of the process fails, every
# library's included (libyaml, NLopt, LAPACK, PLplot in the drawing
# child).  For each command, one run counts its allocations (N), then runs
# fail allocation k for k = 1 .. N (every STRIDE-th when N is large, so a
# command takes at most about OOM_RUNS runs).  Each run must end with exit
# 0 (the failure did not matter), 1 (optimize: goals unmet) or 3 with a
# message on stderr, never a signal: any crash fails the step.  Known
# exceptions (README, "Faults") are counted and shown and fail the step
# only with OOM_STRICT=1: exit 2 (an allocation failure reported as bad
# input) and exit 3 without a message.
#
# Usage: scripts/oom-cli.sh [BUILD_DIR]   (default build; needs build/isolayout)
# Environment: OOM_RUNS (default 300 per command), OOM_STRICT
set -euo pipefail

ROOT_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT_DIR"
BUILD="${1:-build}"
CLI="$BUILD/isolayout"
RUNS="${OOM_RUNS:-300}"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
cc -O2 -shared -fPIC -o "$TMP/oom_shim.so" tests/oom_shim.c -ldl

bad=0 misreported=0 silent=0
run_one() { # run_one K NAME ARGS... ; sets rc
  local k="$1"; shift; local name="$1"; shift
  rm -rf "$TMP/out" "$TMP/report"
  set +e
  OOM_FAIL_AT="$k" OOM_REPORT="$TMP/report" LD_PRELOAD="$TMP/oom_shim.so" \
    "$CLI" "$@" >"$TMP/stdout" 2>"$TMP/stderr"
  rc=$?
  set -e
}

check() { # check NAME ARGS...   (the output directory, if any, is $TMP/out)
  local name="$1"; shift
  run_one 0 "$name" "$@"
  [[ $rc -eq 0 || $rc -eq 1 ]] || { echo "oom-cli: $name fails without a failure (exit $rc)" >&2; cat "$TMP/stderr" >&2; exit 1; }
  local n; n=$(awk '{print $1; exit}' "$TMP/report")
  local stride=$(( (n + RUNS - 1) / RUNS )); [[ $stride -ge 1 ]] || stride=1
  local runs=0 enomem=0 ok=0
  for (( k = 1; k <= n; k += stride )); do
    run_one "$k" "$name" "$@"
    runs=$((runs + 1))
    case $rc in
      0|1) ok=$((ok + 1)) ;;
      3) if [[ -s "$TMP/stderr" ]]; then enomem=$((enomem + 1)); else
           echo "oom-cli: $name, allocation $k: exit 3 without a message" >&2; silent=$((silent + 1)); fi ;;
      2) echo "oom-cli: $name, allocation $k: exit 2 (misreported): $(head -c 300 "$TMP/stderr")" >&2
         misreported=$((misreported + 1)) ;;
      *) echo "oom-cli: $name, allocation $k: exit $rc$( [[ $rc -gt 128 ]] && echo " (signal $((rc - 128)))"): $(head -c 300 "$TMP/stderr")" >&2
         bad=$((bad + 1)) ;;
    esac
  done
  printf 'oom-cli: %-40s %6d allocations, %4d runs (every %d): %4d exit 3 with a message, %4d completed\n' \
    "$name" "$n" "$runs" "$stride" "$enomem" "$ok"
}

check "modes seed_example1"      modes problems/seed_example1.yaml
check "optimize --out (pictures)" optimize problems/seed_band_study.yaml --out "$TMP/out" --max-evaluations 40
check "response --out (pictures)" response problems/avionics_environments.yaml --out "$TMP/out"
known=$((misreported + silent))
if [[ $known -ne 0 ]]; then
  echo "oom-cli: known exceptions: $misreported exit 2, $silent exit 3 without a message" >&2
  [[ "${OOM_STRICT:-0}" != 1 ]] || bad=$((bad + known))
fi
if [[ $bad -ne 0 ]]; then
  echo "oom-cli: $bad run(s) crashed or misreported an allocation failure" >&2
  exit 1
fi
echo "oom-cli: OK"
