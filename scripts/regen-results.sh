#!/usr/bin/env bash
# Regenerates results/<study>/ for every shipped design study with the
# optimizer's default settings (results/STUDIES), and for every shipped
# trade-off (results/PARETO: "STUDY POINTS" a line, isolayout pareto).  The test results.match fails when the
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
while read -r study points; do
  case $study in ''|'#'*) continue ;; esac
  echo "==> $study (pareto, $points points)"
  rm -rf "results/$study"
  status=0
  "$BIN" pareto "problems/$study.yaml" --points "$points" --out "results/$study" || status=$?
  if [[ $status -ne 0 ]]; then
    echo "regen-results: $study ended with status $status" >&2
    exit "$status"
  fi
done < results/PARETO
