#!/usr/bin/env bash
# Takes results/<study>/report.png, a screenshot of each shipped design
# study's and sweep's report.html (headless chromium, SwiftShader WebGL) at a fixed
# instant of mode 1 (#mode=1&t=0.3&paused&amp=1), for the README.  Run after
# scripts/regen-results.sh and regen-sweep-results.sh; the PNGs are not compared by the tests
# (chromium's font rendering is not bit-stable), look at them.
set -euo pipefail
ROOT_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT_DIR"
CHROMIUM="${CHROMIUM:-$(command -v chromium || command -v chromium-browser)}"
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
flags=(--headless=new --use-angle=swiftshader --enable-unsafe-swiftshader --hide-scrollbars
       --no-first-run --disable-extensions --disable-background-networking
       --user-data-dir="$profile" --window-size=1280,1000 --virtual-time-budget=3000)
[[ $(id -u) -eq 0 ]] && flags+=(--no-sandbox)
for study in $(cat results/STUDIES results/SWEEPS) $(cut -d" " -f1 results/PARETO); do
  echo "==> $study"
  "$CHROMIUM" "${flags[@]}" --screenshot="results/$study/report.png" \
    "file://$ROOT_DIR/results/$study/report.html#mode=1&t=0.3&paused&amp=1" 2>/dev/null
done
