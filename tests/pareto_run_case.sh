#!/bin/sh
# pareto_run_case.sh CLI SRC_DIR - `isolayout pareto` on
# tests/pareto_dominated.yaml: the dominated points are removed and said so.
# From pareto.csv's own numbers (objective 1 minimized, objective 2
# maximized): every row marked dominated has a front row that dominates it,
# no front row is dominated by another, at least one row is dominated; the
# command's lines and report.md list exactly those rows; objective 1 of the
# rows at kz = 20000 is the closed form sqrt(4 kz / m) / (2 pi), m = 2.385.
set -u
cli=$1 src=$2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/isolayout-pareto-run.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
"$cli" pareto "$src/pareto_dominated.yaml" --points 6 --out "$tmp/out" >"$tmp/stdout" 2>"$tmp/stderr"
st=$?
cat "$tmp/stdout"
[ $st -eq 0 ] || { cat "$tmp/stderr"; fail "exit status $st"; }
csv=$tmp/out/pareto.csv
[ -f "$csv" ] || fail "no pareto.csv"
awk -F, 'NR > 1 { n++; a[n] = $4 + 0; b[n] = $5 + 0; dom[n] = $7; front[n] = $8; k[n] = $10 + 0 }
  END {
    nd = 0
    for (i = 1; i <= n; i++) {
      has = 0
      for (j = 1; j <= n; j++)
        if (j != i && a[j] <= a[i] && b[j] >= b[i] && (a[j] < a[i] || b[j] > b[i])) {
          if (front[i] == 1 && front[j] == 1) { print "front row " i " dominated by front row " j; bad = 1 }
          if (front[j] == 1) has = 1
        }
      if (dom[i] == 1) { nd++; if (!has) { print "row " i " marked dominated, no front row dominates it"; bad = 1 } }
      if (dom[i] == 0 && front[i] != 1) { print "row " i " neither front nor dominated"; bad = 1 }
      if (k[i] == 20000) {
        f = sqrt(4 * 20000 / 2.385) / (2 * 3.14159265358979323846)
        if ((a[i] - f) / f > 1e-9 || (f - a[i]) / f > 1e-9) { print "row " i ": f_z " a[i] ", closed form " f; bad = 1 }
      }
    }
    if (nd < 1) { print "no dominated row"; bad = 1 }
    exit bad
  }' "$csv" || fail "pareto.csv"
want=$(awk -F, 'NR > 1 && $7 == 1 { printf "%s%s", sep, $1; sep = " " }' "$csv")
got=$(awk '/dominated \(removed\)/ { printf "%s%s", sep, $2 + 0; sep = " " }' "$tmp/stdout")
[ "$want" = "$got" ] || fail "the command lists dominated points '$got', pareto.csv '$want'"
md=$(sed -n 's/^- dominated: points\{0,1\} \(.*\) (removed from the front)\.$/\1/p' "$tmp/out/report.md" | tr -d ',')
[ "$md" = "$want" ] || fail "report.md lists dominated points '$md', pareto.csv '$want'"
echo "dominated points $want removed and listed: ok"
