#!/usr/bin/env bash
# README Quick start, command 1: install dependencies, build, run the main job.
# Works from any directory (it cd's to the repository root).
set -euo pipefail

# ---------------------------------------------------------------------------
# MAIN JOB — the one command the Quick start runs after building.
MAIN_JOB=(build/isolayout optimize problems/seed_band_study.yaml --out out/seed_band_study)
# ---------------------------------------------------------------------------

ROOT_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT_DIR"

JOBS="${ISOLAYOUT_JOBS:-2}"

echo "==> [1/3] Installing Debian dependencies (scripts/install-deps.sh)"
./scripts/install-deps.sh

echo "==> [2/3] Configuring and building (build/, Release)"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$JOBS"

echo "==> [3/3] Running: ${MAIN_JOB[*]}"
"${MAIN_JOB[@]}"
echo
echo "==> Report: out/seed_band_study/report.md (pictures beside it)"
