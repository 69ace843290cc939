#!/bin/sh
# optimize_cli_case.sh BIN ROOT CASE - command-level checks of `isolayout optimize`.
set -u
bin=$1 root=$2 case=$3
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
cd "$root" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
case $case in
nested_out_dir)
  "$bin" optimize problems/seed_band_study.yaml --out "$tmp/a/b/c" >/dev/null || fail "exit $?"
  [ -s "$tmp/a/b/c/best.yaml" ] || fail "no best.yaml in a new nested directory" ;;
json_is_the_summary)
  "$bin" optimize problems/avionics_box_si.yaml --out "$tmp/o" --json >"$tmp/stdout" || fail "exit $?"
  [ "$(wc -l <"$tmp/stdout")" -eq 1 ] || fail "--json printed more than one line"
  grep -q '^{"status": "satisfied", "objective": 0, ' "$tmp/stdout" || fail "not the summary: $(cat "$tmp/stdout")"
  cmp -s "$tmp/stdout" "$tmp/o/summary.json" || fail "stdout differs from summary.json" ;;
best_reanalyzes_to_same_modes)
  for s in seed_band_study avionics_box_si decoupling_study; do
    "$bin" optimize "problems/$s.yaml" --out "$tmp/$s" --json >"$tmp/sum" || fail "$s exit $?"
    want=$(sed 's/.*"frequencies_hz": \(\[[^]]*\]\).*/\1/' "$tmp/sum")
    "$bin" modes "$tmp/$s/best.yaml" --json >"$tmp/modes" || fail "modes of best.yaml: exit $?"
    got=$(sed 's/.*"frequencies_hz": \(\[[^]]*\]\).*/\1/' "$tmp/modes")
    [ -n "$want" ] && [ "$want" = "$got" ] || fail "$s: optimize reported $want, best.yaml gives $got"
  done ;;
best_loads_with_long_history)
  # A recorded shock of 800,000 samples (over what a YAML file inlines):
  # best.yaml names a CSV beside it, loads, and gives the same responses.
  awk 'BEGIN { print "time,accel"; for (i = 0; i < 800000; i++) printf "%.7f,%.6f\n", i * 1e-5, 20 * sin(i * 0.0031) * exp(-i * 2e-5) }' >"$tmp/long.csv"
  sed -e 's|file: shock_z.csv|file: long.csv|' problems/avionics_environments.yaml |
    sed -e 's|^    - peak_acceleration.*||' -e 's|^    - sway.*||' -e 's|^    - grms.*||' >"$tmp/p.yaml"
  grep -q 'file: long.csv' "$tmp/p.yaml" || fail "avionics_environments.yaml has no pyro_z record any more"
  "$bin" optimize "$tmp/p.yaml" --out "$tmp/o" --max-evaluations 30 >/dev/null 2>"$tmp/err"
  [ $? -le 1 ] || fail "optimize: $(cat "$tmp/err")"
  [ -f "$tmp/o/history_pyro_z.csv" ] || fail "no history_pyro_z.csv beside best.yaml: $(ls "$tmp/o")"
  grep -q 'file: "history_pyro_z.csv"' "$tmp/o/best.yaml" || fail "best.yaml does not name the CSV"
  [ "$(wc -c <"$tmp/o/best.yaml")" -lt 100000 ] || fail "best.yaml still inlines the record"
  "$bin" check "$tmp/o/best.yaml" >/dev/null 2>"$tmp/err" || fail "best.yaml does not load: $(cat "$tmp/err")"
  "$bin" response "$tmp/o/best.yaml" --environment pyro_z --json >"$tmp/a.json"
  [ $? -le 1 ] || fail "response of best.yaml"
  # the same layout from the original record: best.yaml's own numbers with
  # the record named as given
  sed 's|file: "history_pyro_z.csv"|file: "'"$tmp"'/long.csv"|' "$tmp/o/best.yaml" >"$tmp/o2.yaml"
  "$bin" response "$tmp/o2.yaml" --environment pyro_z --json >"$tmp/b.json"
  [ $? -le 1 ] || fail "response of the original record"
  cmp -s "$tmp/a.json" "$tmp/b.json" || fail "the record written beside best.yaml gives other responses" ;;
parts_named_everywhere)
  # The catalog study: the part summary.json names for each part variable is
  # the one best.yaml's isolators are, its start, report.md's chosen part and
  # in report.html; best.yaml re-analyzes to the summary's frequencies.
  "$bin" optimize problems/avionics_catalog_study.yaml --out "$tmp/o" >/dev/null || fail "exit $?"
  sum="$tmp/o/summary.json" best="$tmp/o/best.yaml"
  for v in front:FL rear:RL; do
    var=${v%%:*} iso=${v#*:}
    part=$(sed 's/.*"parts": {[^}]*"'"$var"'": "\([^"]*\)".*/\1/' "$sum")
    [ -n "$part" ] && [ "$part" != "$(cat "$sum")" ] || fail "summary.json names no part for $var"
    grep -q "name: \"$iso\", .*part: \"$part\"" "$best" || fail "best.yaml: $iso is not $part"
    grep -q "name: \"$var\", parts: .*start: \"$part\"" "$best" || fail "best.yaml: $var does not start at $part"
    grep -q "^| $var | .* | \*\*$part\*\* |" "$tmp/o/report.md" || fail "report.md: $var is not $part"
    grep -q "$part" "$tmp/o/report.html" || fail "report.html does not name $part"
  done
  "$bin" optimize "$best" --out "$tmp/again" --max-evaluations 16 --json >"$tmp/again.json"
  [ $? -le 1 ] || fail "best.yaml does not optimize again"
  want=$(sed 's/.*"frequencies_hz": \(\[[^]]*\]\).*/\1/' "$sum")
  "$bin" modes "$best" >"$tmp/modes" || fail "modes of best.yaml"
  for f in $(echo "$want" | tr -d '[],'); do
    awk -v f="$f" 'BEGIN { ok = 0 } $1 ~ /^[1-6]$/ && NF == 3 { d = $3 - f; if (d < 0) d = -d; if (d <= 1e-4 * f) ok = 1 } END { exit !ok }' "$tmp/modes" || fail "best.yaml's modes miss $f Hz"
  done ;;
sweep_rows_name_parts)
  # An optimize sweep of the catalog study: each row's best.front and
  # best.rear are catalog parts and the same as its JSON line's parts.
  sed 's/max_evaluations: 16000/max_evaluations: 800/' problems/avionics_catalog_study.yaml >"$tmp/p.yaml"
  printf 'base: p.yaml\naction: optimize\nplan: latin_hypercube\nsamples: 3\nseed: 3\nparameters:\n  - {field: body.mass, range: {from: 3.5, to: 6.0}}\n' >"$tmp/s.yaml"
  "$bin" sweep "$tmp/s.yaml" --out "$tmp/o" >/dev/null 2>"$tmp/err"
  [ $? -le 1 ] || fail "sweep: $(cat "$tmp/err")"
  head -1 "$tmp/o/results.csv" | grep -q ',best.kr,best.zp,best.front,best.rear$' || fail "header: $(head -1 "$tmp/o/results.csv")"
  [ "$(wc -l <"$tmp/o/results.jsonl")" -eq 3 ] || fail "not 3 rows"
  i=0
  while [ $i -lt 3 ]; do
    i=$((i + 1))
    csv=$(sed -n "$((i + 1))p" "$tmp/o/results.csv" | awk -F, '{ print $(NF-1) " " $NF }')
    json=$(sed -n "${i}p" "$tmp/o/results.jsonl" | sed 's/.*"parts": {"front": "\([^"]*\)", "rear": "\([^"]*\)"}.*/\1 \2/')
    [ "$csv" = "$json" ] || fail "row $i: csv '$csv', json '$json'"
    for part in $csv; do
      grep -q "part: $part," problems/avionics_catalog_study.yaml || fail "row $i: '$part' is not a catalog part"
    done
  done ;;
every_written_problem_loads)
  # Every shipped study's best.yaml loads and re-analyzes (modes, and the
  # responses where it has environments).
  for s in $(cat results/STUDIES); do
    "$bin" optimize "problems/$s.yaml" --out "$tmp/$s" >/dev/null 2>"$tmp/err" || fail "$s: $(cat "$tmp/err")"
    "$bin" check "$tmp/$s/best.yaml" >/dev/null 2>"$tmp/err" || fail "$s/best.yaml: $(cat "$tmp/err")"
    if grep -q '^environments:' "$tmp/$s/best.yaml"; then
      "$bin" response "$tmp/$s/best.yaml" >/dev/null 2>"$tmp/err"
      [ $? -le 1 ] || fail "$s/best.yaml response: $(cat "$tmp/err")"
    fi
  done ;;
unmet_exit_1)
  sed 's/min_hz: 40, max_hz: 80/min_hz: 400, max_hz: 410/' problems/seed_band_study.yaml >"$tmp/p.yaml"
  "$bin" optimize "$tmp/p.yaml" --out "$tmp/o" --max-evaluations 300 >/dev/null
  st=$?
  [ $st -eq 1 ] || fail "exit $st, expected 1 for unmet goals"
  grep -q '"status": "unsatisfied"' "$tmp/o/summary.json" || fail "summary status" ;;
bad_input_no_output)
  printf 'units: SI\nbody: {mass: -1, inertia: [1, 1, 1]}\n' >"$tmp/bad.yaml"
  "$bin" optimize "$tmp/bad.yaml" --out "$tmp/o" >"$tmp/stdout" 2>"$tmp/stderr"
  st=$?
  [ $st -eq 2 ] || fail "exit $st, expected 2"
  [ ! -e "$tmp/o" ] || fail "an output directory was created for bad input"
  [ ! -s "$tmp/stdout" ] || fail "stdout not empty"
  grep -q "bad.yaml:2:14: error: body.mass must be > 0" "$tmp/stderr" || fail "stderr: $(cat "$tmp/stderr")" ;;
no_design_section)
  "$bin" optimize problems/seed_example1.yaml --out "$tmp/o" >"$tmp/stdout" 2>"$tmp/stderr"
  st=$?
  [ $st -eq 2 ] || fail "exit $st, expected 2"
  grep -q "seed_example1.yaml:1:1: error: optimize needs a 'design' section" "$tmp/stderr" || fail "stderr: $(cat "$tmp/stderr")" ;;
deterministic)
  "$bin" optimize problems/decoupling_study.yaml --out "$tmp/a" --algorithm GN_ISRES --max-evaluations 3000 >/dev/null
  "$bin" optimize problems/decoupling_study.yaml --out "$tmp/b" --algorithm GN_ISRES --max-evaluations 3000 >/dev/null
  cmp -s "$tmp/a/best.yaml" "$tmp/b/best.yaml" || fail "best.yaml differs between two runs"
  cmp -s "$tmp/a/history.csv" "$tmp/b/history.csv" || fail "history.csv differs between two runs" ;;
grms_goal_met_when_reanalyzed)
  "$bin" optimize problems/avionics_environments.yaml --out "$tmp/o" >/dev/null || fail "optimize exit $?"
  "$bin" response "$tmp/o/best.yaml" --environment random_z --json >"$tmp/r.json"
  st=$?
  [ $st -le 1 ] || fail "response exit $st"
  z=$(sed 's/.*"cg": {[^}]*"z": \([0-9.e+-]*\).*/\1/' "$tmp/r.json")
  awk -v z="$z" 'BEGIN { exit !(z > 0 && z <= 3.0) }' || fail "re-analyzed GRMS z = $z, the goal is <= 3.0"
  # the shock goals too
  "$bin" response "$tmp/o/best.yaml" --environment shock_z --json >"$tmp/s.json"
  z=$(sed 's/.*"cg": {[^}]*"z": \([0-9.e+-]*\).*/\1/' "$tmp/s.json")
  awk -v z="$z" 'BEGIN { exit !(z > 0 && z <= 28) }' || fail "re-analyzed shock peak z = $z, the goal is <= 28 G"
  sw=$(sed 's/.*"max_sway_fraction": \([0-9.e+-]*\).*/\1/' "$tmp/s.json")
  awk -v s="$sw" 'BEGIN { exit !(s > 0 && s <= 0.7) }' || fail "re-analyzed sway fraction $sw, the goal is <= 0.7" ;;
*) fail "unknown case $case" ;;
esac
echo "PASS $case"
