#!/usr/bin/env bash
# Regenerates results/<sweep>/ for the shipped worked sweeps: the nightly
# optimize sweep of the avionics box and the tolerance study of its
# optimum.  Each sweep runs in a scratch directory; its summary.md and
# pictures are copied into results/<sweep>/ (the row files, results.csv and
# results.jsonl, stay in the scratch run: rerun the sweep to get them).
# A sweep exits 1 when some case is unmet, which these sweeps expect.
set -euo pipefail
ROOT_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT_DIR"
BIN="${ISOLAYOUT_BIN:-build/isolayout}"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
for sweep in $(cat results/SWEEPS); do
  echo "==> $sweep"
  status=0
  "$BIN" sweep "problems/$sweep.yaml" --out "$scratch/$sweep" || status=$?
  if [[ $status -gt 1 ]]; then
    echo "regen-sweep-results: $sweep ended with status $status" >&2
    exit "$status"
  fi
  rm -rf "results/$sweep"
  mkdir -p "results/$sweep"
  cp "$scratch/$sweep/summary.md" "$scratch/$sweep/report.html" "$scratch/$sweep"/*.svg "results/$sweep/"
done
