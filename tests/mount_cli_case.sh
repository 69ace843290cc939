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
  sweep_mount_fields)
    # loss_factor and dynamic_factor as sweep fields: the sine peak of the
    # hysteretic box is sqrt(1 + eta^2) / eta, the sag follows k / factor.
    d=$(mktemp -d) || exit 1
    sed -e 's/^damping: {ratio: 0.1}/damping: {ratio: 0}/' \
        -e 's/^defaults: {stiffness: \[38300, 38300, 38300\]}/defaults: {stiffness: [38300, 38300, 38300], loss_factor: 0.3}/' \
        "$t/frf_peak_sdof.yaml" > "$d/base.yaml"
    printf 'environments:\n  - {name: s, kind: sine, axis: x, amplitude_g: 1, frequency_hz: [2, 200]}\n  - {name: g, kind: static, g: [0, 0, -1]}\n' >> "$d/base.yaml"
    printf 'base: base.yaml\naction: response\nparameters:\n  - {field: "*.loss_factor", values: [0.1, 0.2]}\n  - {field: "*.dynamic_factor", values: [1, 2]}\n' > "$d/sw.yaml"
    "$cli" sweep "$d/sw.yaml" --out "$d/o" > "$out" 2> "$err" || { rm -rf "$d"; fail "sweep failed"; }
    res=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
      { printf "%s %s %.9g %.9g\n", $c["*.loss_factor"], $c["*.dynamic_factor"], $c["s.cg_x"], $c["g.cg_z"] }' "$d/o/results.csv")
    rm -rf "$d"
    echo "$res" | awk '{ e = $1; want = sqrt(1 + e * e) / e
      sag = -12.7 * 9.80665 / (8 * 38300 / $2)
      if (($3 - want) ^ 2 > (1e-7 * want) ^ 2) { print "peak", $3, "vs", want; bad = 1 }
      if (($4 - sag) ^ 2 > (1e-7 * sag) ^ 2) { print "sag", $4, "vs", sag; bad = 1 } }
      END { exit bad || NR != 4 }' || fail "sweep results: $res"
    ;;
  optimize_best_yaml_round_trip)
    # best.yaml keeps units, axes, rotation_order, static_stiffness,
    # dynamic_factor and loss_factor, and re-analyzes to the search's numbers.
    d=$(mktemp -d) || exit 1
    "$cli" optimize "$t/mount_optimize.yaml" --out "$d/o" --json > "$out" 2> "$err" ||
      { rm -rf "$d"; fail "optimize failed"; }
    b=$d/o/best.yaml
    for key in 'units: mm-N-kg' 'axes: \[\[0, 1, 0\], \[-1, 0, 0\], \[0, 0, 1\]\]' \
               'rotation_order: xyz' 'static_stiffness: \[30, 30, 45\]' 'dynamic_factor: 1.3' \
               'loss_factor: 0.14999999999999999'; do
      grep -q -- "$key" "$b" || { cp "$b" "$out"; rm -rf "$d"; fail "best.yaml lacks '$key'"; }
    done
    want=$(grep -o '"frequencies_hz": \[[^]]*\]' "$out" | head -n 1)
    "$cli" modes "$b" --json > "$out" 2> "$err" || { rm -rf "$d"; fail "modes best.yaml"; }
    got=$(grep -o '"frequencies_hz": \[[^]]*\]' "$out")
    "$cli" response "$b" > /dev/null 2>> "$err" || { rm -rf "$d"; fail "response best.yaml"; }
    rm -rf "$d"
    [ -n "$want" ] && [ "$got" = "$want" ] || fail "best.yaml modes '$got', the search's '$want'"
    ;;
  frf_peak_sdof)
    sh "$t/frf_peak_case.sh" "$cli" "$src" || exit 1
    ;;
  *)
    echo "unknown case $case_name"; exit 2 ;;
esac
exit 0
