#!/bin/sh
# results_match.sh BIN ROOT STUDY - re-runs a shipped design study and
# compares every file with the committed results/STUDY/.  Only the wall
# time (summary.json wall_seconds, report.md "wall time") and the path of
# best.yaml may differ.  Regenerate with scripts/regen-results.sh.
set -u
bin=$1 root=$2 study=$3
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
committed="$root/results/$study"
[ -d "$committed" ] || { echo "missing $committed (run scripts/regen-results.sh)"; exit 1; }
(cd "$root" && "$bin" optimize "problems/$study.yaml" --out "$tmp/out") >"$tmp/stdout" 2>"$tmp/stderr"
st=$?
if [ $st -ne 0 ]; then
  echo "optimize $study exited $st (the shipped studies must be satisfied)"; cat "$tmp/stderr"; exit 1
fi
normalize() {
  sed -e 's/"wall_seconds": [0-9.e+-]*/"wall_seconds": T/' \
      -e 's/"best_file": "[^"]*"/"best_file": P/' \
      -e 's/^- wall time: .*/- wall time: T/' "$1"
}
fail=0
for f in $(cd "$committed" && ls); do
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
