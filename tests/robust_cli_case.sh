#!/bin/sh
# robust_cli_case.sh BIN ROOT CASE - command-level checks of robust layouts:
# the verified yield that `isolayout optimize` reports against `isolayout
# tolerance` on its best.yaml with the same tolerances.
set -u
bin=$1 root=$2 case=$3
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
cd "$root" || exit 1
fail() { echo "FAIL: $*"; exit 1; }

# The avionics box with a stiffness tolerance wide enough for a yield well
# inside (0, 1), ending at the first layout that meets its goals.
# $1: the robust section's extra keys, $2: tolerance's distribution flag.
optimize_robust() {
  sed 's/^  optimizer: .*/  robust: {stiffness: 0.30'"$1"'}\n  optimizer: {algorithm: auto, max_evaluations: 20000, max_seconds: 0, seed: 1}/' \
    problems/avionics_box_si.yaml >"$tmp/p.yaml"
  grep -q '^  robust:' "$tmp/p.yaml" || fail "the problem has no optimizer line to put robust before"
  "$bin" optimize "$tmp/p.yaml" --out "$tmp/o" --json >"$tmp/sum" || fail "optimize: exit $?"
}
# A JSON number after "KEY": in the verified object of summary.json.
verified() { sed 's/.*"verified": {\(.*\)}}.*/\1/' "$tmp/sum" | sed 's/.*"'"$1"'": \([0-9.e+-]*\).*/\1/'; }
# k, lo and hi of tolerance's yield line (percent for lo and hi).
tol_line() {
  "$bin" tolerance "$tmp/o/best.yaml" --relative 0.30 --samples "$1" --seed "$2" $3 \
    --out "$tmp/t$2" >"$tmp/tol" 2>"$tmp/err"
  rc=$?  # 1: some cases miss a goal
  [ $rc -le 1 ] || fail "tolerance: exit $rc: $(cat "$tmp/err")"
  grep '^yield ' "$tmp/tol" || fail "no yield line: $(cat "$tmp/tol")"
}

agree() {
  n=$(verified samples) k=$(verified passed) s=$(verified seed)
  lo=$(verified wilson95_lo) hi=$(verified wilson95_hi)
  [ "$n" -ge 10000 ] || fail "verified on $n draws, fewer than 10000"
  [ "$k" -gt 0 ] && [ "$k" -lt "$n" ] || fail "yield $k of $n: not a discriminating case"
  # the same seed draws the same factors and solves them the same way
  line=$(tol_line "$n" "$s" "$1")
  tk=$(echo "$line" | sed 's/^yield [0-9.]* %: \([0-9]*\) of.*/\1/')
  [ "$tk" = "$k" ] || fail "seed $s: tolerance passed $tk, optimize verified $k ($line)"
  # another seed: the two Wilson 95 % intervals overlap
  line=$(tol_line "$n" 12345 "$1")
  tlo=$(echo "$line" | sed 's/.*interval \([0-9.]*\) % - .*/\1/')
  thi=$(echo "$line" | sed 's/.*interval [0-9.]* % - \([0-9.]*\) %.*/\1/')
  awk -v a="$lo" -v b="$hi" -v c="$tlo" -v d="$thi" \
    'BEGIN { exit !(100 * a <= d + 0.005 && c <= 100 * b + 0.005) }' ||
    fail "verified [$lo, $hi] and tolerance [$tlo %, $thi %] do not overlap"
}

case $case in
tolerance_agrees_normal)
  optimize_robust "" ""
  agree "" ;;
tolerance_agrees_uniform)
  optimize_robust ", distribution: uniform" ""
  agree "--uniform" ;;
report_gives_the_yield)
  optimize_robust "" ""
  grep -q '^## Robustness' "$tmp/o/report.md" || fail "report.md has no robustness section"
  grep -q 'independent check.*LAPACK' "$tmp/o/report.md" || fail "report.md has no verified yield"
  grep -q '"robust": {"stiffness": 0.29999999999999999' "$tmp/sum" || fail "summary.json: $(cat "$tmp/sum")"
  grep -q '^  robust: {stiffness: 0.29999999999999999' "$tmp/o/best.yaml" || fail "best.yaml has no robust section"
  "$bin" check "$tmp/o/best.yaml" >/dev/null 2>"$tmp/err" || fail "best.yaml: $(cat "$tmp/err")" ;;
*)
  fail "unknown case $case" ;;
esac
exit 0
