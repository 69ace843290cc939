#!/usr/bin/env bash
# Sweep throughput benchmark (a command, not a test): cases per second of
# `isolayout sweep` at --jobs 1 and --jobs 2, for the sweeps the README's
# Speed section reports:
#   modes      problems/avionics_box_si.yaml with mass, CG height, kz and kx
#              drawn per case (Monte Carlo: a new body every case)
#   tolerance  the committed optimum results/avionics_box_si/best.yaml, its
#              12 stiffnesses at 3 sigma = 10 % (what `isolayout tolerance
#              --relative 0.1` runs)
#   optimize   problems/nightly_sweep.yaml (1000 cases, each an optimization)
# Each run starts in a fresh output directory; the figure is the runner's
# own last line ("N cases run in T s: R cases/s on J threads"), so summary
# writing is not counted.  Prints a Markdown table: median and best of the
# repeats, and the ratio of the medians.
#
# Usage: scripts/bench-sweep.sh [--cases N] [--repeats R] [--dir DIR] [--only NAME]
#   --cases N    cases of the modes and tolerance sweeps (default 200000)
#   --repeats R  runs per sweep and job count (default 5)
#   --dir DIR    where the output directories go (default: a temporary
#                directory under $TMPDIR; give a disk path to include the disk)
#   --only NAME  one of modes, tolerance, optimize
# Environment: ISOLAYOUT_BIN (default build/isolayout).
set -euo pipefail
ROOT_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT_DIR"
BIN="${ISOLAYOUT_BIN:-build/isolayout}"
cases=200000 repeats=5 dir="" only=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --cases) cases=$2; shift 2 ;;
    --repeats) repeats=$2; shift 2 ;;
    --dir) dir=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    -h|--help) sed -n '2,22p' "$0"; exit 0 ;;
    *) echo "bench-sweep.sh: unknown argument: $1" >&2; exit 2 ;;
  esac
done
[[ -x "$BIN" ]] || { echo "bench-sweep.sh: $BIN not built (scripts/test.sh builds it)" >&2; exit 2; }
if [[ -z "$dir" ]]; then
  dir="$(mktemp -d)"
  trap 'rm -rf "$dir"' EXIT
fi
mkdir -p "$dir"

cat >"$dir/modes.yaml" <<EOF
base: $ROOT_DIR/problems/avionics_box_si.yaml
action: modes
plan: monte_carlo
samples: $cases
seed: 1
parameters:
  - {field: body.mass, range: {from: 3.5, to: 6.0}}
  - {field: body.cg.z, range: {from: -0.010, to: 0.030}}
  - {field: "*.kz", range: {from: 60000, to: 400000, scale: log}}
  - {field: "*.kx", range: {from: 60000, to: 400000, scale: log}}
EOF
cat >"$dir/tolerance.yaml" <<EOF
base: $ROOT_DIR/results/avionics_box_si/best.yaml
action: modes
plan: monte_carlo
samples: $cases
seed: 1
parameters:
  - {field: "*.k*", tolerance: {relative: 0.1, distribution: normal}}
EOF
cp problems/nightly_sweep.yaml "$dir/optimize.yaml"
sed -i "s|^base: .*|base: $ROOT_DIR/problems/avionics_box_si.yaml|" "$dir/optimize.yaml"

# rate SWEEP JOBS: one fresh run; prints its cases per second.
rate() {
  local out="$dir/out.$1.$2" line
  rm -rf "$out"
  line=$("$BIN" sweep "$dir/$1.yaml" --out "$out" --jobs "$2" 2>&1 | grep 'cases run in' || true)
  rm -rf "$out"
  [[ -n "$line" ]] || { echo "bench-sweep.sh: $1 --jobs $2 printed no rate" >&2; exit 1; }
  sed -E 's/.*: ([0-9.]+) cases\/s.*/\1/' <<<"$line"
}
# stats VALUES...: "median best"
stats() { printf '%s\n' "$@" | sort -g | awk '{v[NR]=$1} END {m = NR % 2 ? v[(NR+1)/2] : (v[NR/2]+v[NR/2+1])/2; printf "%.0f %.0f\n", m, v[NR]}'; }

echo "| sweep | cases | --jobs 1 median (best) /s | --jobs 2 median (best) /s | ratio of medians |"
echo "|---|---:|---:|---:|---:|"
for sweep in modes tolerance optimize; do
  [[ -z "$only" || "$only" == "$sweep" ]] || continue
  n=$cases
  [[ $sweep == optimize ]] && n=$(sed -n 's/^samples: *//p' "$dir/optimize.yaml")
  r1=() r2=()
  for ((k = 0; k < repeats; k++)); do # alternate, so drift hits both alike
    r1+=("$(rate "$sweep" 1)")
    r2+=("$(rate "$sweep" 2)")
  done
  read -r m1 b1 <<<"$(stats "${r1[@]}")"
  read -r m2 b2 <<<"$(stats "${r2[@]}")"
  ratio=$(awk -v a="$m1" -v b="$m2" 'BEGIN {printf "%.2f", b / a}')
  echo "| $sweep | $n | $m1 ($b1) | $m2 ($b2) | $ratio |"
done
