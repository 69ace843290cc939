#!/bin/sh
# mount_cli_case.sh CLI SRC CASE - command-line cases of issue 10 (mount
# models, units, mode assignment; tests/mount.cmake).
set -u
cli=$1
src=$2
case_name=$3
t=$src/tests
out=$(mktemp) && err=$(mktemp) || exit 1
trap 'rm -f "$out" "$err" "$out.yaml"' EXIT
fail() { echo "FAIL [$case_name]: $*"; echo "--- stdout"; cat "$out"; echo "--- stderr"; cat "$err"; exit 1; }
run() { "$cli" "$@" > "$out" 2> "$err"; rc=$?; }
has() { grep -q -- "$1" "$2" || fail "no '$1' in $2"; }

case $case_name in
  modes_assignment_distinct)
    run modes "$src/problems/seed_example1.yaml" --json
    [ $rc -eq 0 ] || fail "exit $rc"
    has '"assignment": \["z", "x", "y", "ry", "rx", "rz"\]' "$out"
    has '"dominant_dofs_repeat": false' "$out"
    has '"warnings": \[\]' "$out"
    run modes "$src/problems/seed_example1.yaml"
    has 'The dominant DOFs are distinct' "$out"
    ;;
  modes_assignment_repeat)
    run modes "$t/modes_dominant_repeat.yaml" --json
    [ $rc -eq 0 ] || fail "exit $rc"
    has '"assignment": \["x", "z", "y", "ry", "rz", "rx"\]' "$out"
    has '"dominant_dofs_repeat": true' "$out"
    run modes "$t/modes_dominant_repeat.yaml"
    has 'The dominant DOFs repeat: x leads modes 1 3;' "$out"
    has '1:x 2:z 3:y 4:ry 5:rz 6:rx' "$out"
    awk '/^Kinetic/ { on = 1; next } on && $1 == 3 { print $(NF - 1), $NF; exit }' "$out" |
      grep -q -x 'x y' || fail "mode 3 should read dominant x, assigned y"
    ;;
  units_mm_typed_as_si_warns)
    run modes "$t/units_mm_as_si.yaml"
    [ $rc -eq 0 ] || fail "exit $rc (warnings are not errors)"
    has 'warning: mode 1 at 0.3278 Hz is below 0.5 Hz' "$err"
    run modes "$t/units_mm_as_si.yaml" --json
    has '"warnings": \["mode 1 at 0.3278 Hz is below 0.5 Hz' "$out"
    sed 's/^units: SI/units: MM-n-kg/' "$t/units_mm_as_si.yaml" > "$out.yaml"
    run modes "$out.yaml"
    [ $rc -eq 0 ] || fail "exit $rc"
    [ -s "$err" ] && fail "mm-N-kg should not warn"
    has 'units mm-N-kg' "$out"
    has '10.3673' "$out"
    ;;
  response_outputs_in_mm)
    sed 's/^units: SI/units: mm-N-kg/' "$t/units_mm_as_si.yaml" > "$out.yaml"
    printf 'environments:\n  - {name: g, kind: static, g: [0, 0, -1]}\n' >> "$out.yaml"
    run response "$out.yaml" --json
    [ $rc -eq 0 ] || fail "exit $rc"
    # m g / (4 kz) = 23.9 * 9806.65 / 1000 / (4 * 63) mm, down
    awk -v RS=',' '/"z"/ { gsub(/[^0-9.e+-]/, "", $0); sub(/^[^0-9-]*/, "", $0); print; exit }' \
      "$out" > "$out.yaml"
    want=$(awk 'BEGIN { printf "%.6g", -23.9 * 9.80665 / (4 * 63) }')
    got=$(awk '{ printf "%.6g", $1 }' "$out.yaml")
    [ "$got" = "$want" ] || fail "CG z sag $got mm, expected $want"
    ;;
  frf_peak_sdof)
    sh "$t/frf_peak_case.sh" "$cli" "$src" || exit 1
    ;;
  *)
    echo "unknown case $case_name"; exit 2 ;;
esac
exit 0
