#!/bin/sh
# results_match.sh BIN ROOT STUDY [sweep | pareto N] - re-runs a shipped
# study and compares every file with the committed results/STUDY/.
#   design study (optimize): every file; only the wall time (summary.json
#     wall_seconds, report.md "wall time") and the path of best.yaml may
#     differ.  Regenerate with scripts/regen-results.sh.
#   sweep: summary.md and the pictures (the row files are not committed).
#     Regenerate with scripts/regen-sweep-results.sh.
#   pareto N: `isolayout pareto --points N`, every file (none holds a
#     time).  Regenerate with scripts/regen-results.sh (results/PARETO).
set -u
bin=$1 root=$2 study=$3 kind=${4:-optimize} points=${5:-}
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
committed="$root/results/$study"
[ -d "$committed" ] || { echo "missing $committed (run the regen script)"; exit 1; }
if [ "$kind" = sweep ]; then
  # A sweep exits 1 when some case is unmet, which the shipped sweeps expect.
  (cd "$root" && "$bin" sweep "problems/$study.yaml" --out "$tmp/out") >"$tmp/stdout" 2>"$tmp/stderr"
  st=$?
  if [ $st -gt 1 ]; then
    echo "sweep $study exited $st"; cat "$tmp/stderr"; exit 1
  fi
  rm -f "$tmp/out/results.csv" "$tmp/out/results.jsonl" "$tmp/out/journal" "$tmp/out/sweep.id"
elif [ "$kind" = pareto ]; then
  (cd "$root" && "$bin" pareto "problems/$study.yaml" --points "$points" --out "$tmp/out") >"$tmp/stdout" 2>"$tmp/stderr"
  st=$?
  if [ $st -ne 0 ]; then
    echo "pareto $study exited $st (the shipped trade-offs must have a front)"; cat "$tmp/stderr"; exit 1
  fi
else
  (cd "$root" && "$bin" optimize "problems/$study.yaml" --out "$tmp/out") >"$tmp/stdout" 2>"$tmp/stderr"
  st=$?
  if [ $st -ne 0 ]; then
    echo "optimize $study exited $st (the shipped studies must be satisfied)"; cat "$tmp/stderr"; exit 1
  fi
fi
normalize() {
  sed -e 's/"wall_seconds": [0-9.e+-]*/"wall_seconds": T/' \
      -e 's/"best_file": "[^"]*"/"best_file": P/' \
      -e 's/^- wall time: .*/- wall time: T/' \
      -e 's/<li>wall time: [^<]*</<li>wall time: T</' "$1"
}
fail=0
for f in $(cd "$committed" && ls); do
  case $f in report*.png) continue ;; esac # screenshots of report.html (scripts/screenshot-results.sh)
  if [ ! -f "$tmp/out/$f" ]; then
    echo "not produced any more: $f"; fail=1; continue
  fi
  normalize "$committed/$f" >"$tmp/a"
  normalize "$tmp/out/$f" >"$tmp/b"
  if ! cmp -s "$tmp/a" "$tmp/b"; then
    echo "differs from the committed results: $study/$f"
    diff "$tmp/a" "$tmp/b" | head -20
    fail=1
  fi
done
for f in $(cd "$tmp/out" && ls); do
  [ -f "$committed/$f" ] || { echo "new file not committed: $f"; fail=1; }
done
[ $fail -eq 0 ] && echo "results/$study matches"
exit $fail
