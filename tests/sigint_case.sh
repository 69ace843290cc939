#!/bin/sh
# sigint_case.sh BIN ROOT - Ctrl-C during `isolayout optimize` stops the
# search and still writes the best layout found so far.
set -u
bin=$1 root=$2
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
# An unreachable band and an unlimited budget: only SIGINT ends this run.
sed -e 's/min_hz: 40, max_hz: 80/min_hz: 4000, max_hz: 8000/' \
    -e 's/max_evaluations: 20000, max_seconds: 60/max_evaluations: 1000000000000, max_seconds: 0/' \
    "$root/problems/seed_band_study.yaml" > "$tmp/endless.yaml"
grep -q 'min_hz: 4000' "$tmp/endless.yaml" || { echo "could not build the endless study"; exit 1; }
"$bin" optimize "$tmp/endless.yaml" --out "$tmp/out" >"$tmp/stdout" 2>"$tmp/stderr" &
pid=$!
sleep 2
kill -INT $pid
wait $pid
st=$?
fail=0
[ $st -eq 1 ] || { echo "exit status $st, expected 1 (goals unmet)"; fail=1; }
grep -q 'interrupted' "$tmp/stdout" || { echo "stdout does not say it was interrupted"; fail=1; }
for f in best.yaml report.md history.csv summary.json; do
  [ -s "$tmp/out/$f" ] || { echo "missing $f"; fail=1; }
done
ls "$tmp/out" | grep -q '\.tmp' && { echo "a temporary file was left behind"; fail=1; }
"$bin" check "$tmp/out/best.yaml" >/dev/null || { echo "best.yaml does not load"; fail=1; }
evals=$(sed -n 's/.*"evaluations": \([0-9]*\).*/\1/p' "$tmp/out/summary.json")
[ "${evals:-0}" -gt 1000 ] || { echo "only ${evals:-0} evaluations before SIGINT"; fail=1; }
lines=$(wc -l < "$tmp/out/history.csv")
[ "$lines" -eq $((evals + 1)) ] || { echo "history.csv has $lines lines for $evals evaluations"; fail=1; }
[ $fail -eq 0 ] && echo "interrupted after $evals evaluations; best layout written"
exit $fail
