#!/bin/sh
# frames_named_case.sh CLI SRC CASE - `isolayout modes --frame NAME` with the
# named frames of tests/frames_named.yaml (tests/frames_named.cmake).  The
# body's principal axes are the model axes turned 30 degrees about z and
# every mode is one principal DOF, so in the frame `tilt` (those axes) the
# KED table is a permutation matrix and equals the principal frame's.
set -u
cli=$1
src=$2
case_name=$3
f=$src/tests/frames_named.yaml
out=$(mktemp) && err=$(mktemp) && other=$(mktemp) || exit 1
trap 'rm -f "$out" "$err" "$other"' EXIT
fail() { echo "FAIL [$case_name]: $*"; echo "--- stdout"; cat "$out"; echo "--- stderr"; cat "$err"; exit 1; }
run() { "$cli" "$@" > "$out" 2> "$err"; rc=$?; }
has() { grep -q -- "$1" "$2" || fail "no '$1' in $2"; }
# the frame's kinetic-energy rows of a --json output, one line of 6 numbers each
frame_rows() {
  sed -n 's/.*"frame": {.*"kinetic_energy": \[\(.*\)\], "assignment".*/\1/p' "$1" |
    tr -d '[' | tr ']' '\n' | tr -d ',' | awk 'NF == 6'
}

case $case_name in
  modes_named_text)
    run modes "$f" --frame tilt
    [ $rc -eq 0 ] || fail "exit $rc"
    has 'Kinetic energy distribution in the tilt frame (axes x \[0.866025, 0.500000, 0.000000\], y \[-0.500000, 0.866025, 0.000000\]' "$out"
    # every mode's row in the tilt frame: one 100.00 and five 0.00
    awk '/in the tilt frame/ { on = 1; getline; next } on && NF == 9 {
        n100 = 0; n0 = 0; for (k = 3; k <= 8; k++) { if ($k == "100.00") n100++; if ($k == "0.00") n0++ }
        if (n100 != 1 || n0 != 5) exit 1; rows++ } on && NF != 9 { on = 0 }
      END { if (rows != 6) exit 1 }' "$out" || fail "the tilt frame's table is not one DOF per mode"
    ;;
  modes_named_json)
    run modes "$f" --frame tilt --json
    [ $rc -eq 0 ] || fail "exit $rc"
    has '"frame": {"kind": "axes", "name": "tilt", "axes": \[\[0.8660254037844387[0-9]*, 0.5, 0\]' "$out"
    frame_rows "$out" > "$other"
    cp "$out" "$err.tilt"
    run modes "$f" --frame principal --json
    [ $rc -eq 0 ] || { rm -f "$err.tilt"; fail "exit $rc (principal)"; }
    has '"frame": {"kind": "principal"' "$out"
    # the same shares as the principal frame (to 1e-12) and the same assignment
    frame_rows "$out" | paste -d ' ' "$other" - | awk 'NF == 12 { rows++
        for (k = 1; k <= 6; k++) { d = $k - $(k + 6); if (d * d > 1e-24) exit 1 }
        big = 0; for (k = 1; k <= 6; k++) if ($k > big) big = $k; if ((big - 1) ^ 2 > 1e-24) exit 1 }
      END { if (rows != 6) exit 1 }' || { rm -f "$err.tilt"; fail "tilt and principal shares differ, or a row is not one DOF"; }
    a1=$(sed -n 's/.*"frame": {.*"assignment": \(\[[^]]*\]\).*/\1/p' "$err.tilt")
    a2=$(sed -n 's/.*"frame": {.*"assignment": \(\[[^]]*\]\).*/\1/p' "$out")
    rm -f "$err.tilt"
    [ -n "$a1" ] && [ "$a1" = "$a2" ] || fail "assignments differ: $a1 vs $a2"
    ;;
  modes_named_unknown)
    run modes "$f" --frame tilted
    [ $rc -eq 2 ] || fail "exit $rc for an unknown frame"
    [ -s "$out" ] && fail "stdout not empty"
    has "frames_named.yaml:1:1: error: unknown frame 'tilted' (model, principal, tra, tilt, tilt_low)" "$err"
    ;;
  modes_named_origin)
    # origin 0.05 below the CG: the shares move between translations and
    # rotations but still sum to 1 per mode; the origin is printed
    run modes "$f" --frame tilt_low --json
    [ $rc -eq 0 ] || fail "exit $rc"
    has '"name": "tilt_low"' "$out"
    has '"origin": \[0, 0, -0.050000000000000003\]' "$out"
    frame_rows "$out" | awk '{ s = $1 + $2 + $3 + $4 + $5 + $6; rows++; if ((s - 1) ^ 2 > 1e-24) exit 1 }
      END { if (rows != 6) exit 1 }' || fail "shares do not sum to 1 per mode"
    ;;
  *)
    fail "unknown case"
    ;;
esac
exit 0
