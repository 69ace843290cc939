#!/usr/bin/env bash
# Regenerates results/<study>/ for every shipped design study with the
# optimizer's default settings.  The test results.match fails when the
# committed files no longer match what the code produces.
set -euo pipefail
ROOT_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT_DIR"
BIN="${ISOLAYOUT_BIN:-build/isolayout}"
for study in $(cat results/STUDIES); do
  echo "==> $study"
  rm -rf "results/$study"
  status=0
  "$BIN" optimize "problems/$study.yaml" --out "results/$study" || status=$?
  if [[ $status -ne 0 ]]; then
    echo "regen-results: $study ended with status $status" >&2
    exit "$status"
  fi
done
