#!/bin/sh
# frames_cli_case.sh CLI SRC CASE - command-line cases of the torque roll
# axis, frames and the elastic centre (issue 10, item 4; tests/frames.cmake).
# Numbers are checked against known answers computed here: the TRA t of the
# powertrain study satisfies J t || e_crank, the seed example's elastic
# centre is the centroid of its six equal isolators, KED rows sum to 1.
set -u
cli=$1
src=$2
case_name=$3
t=$src/tests
pt=$src/problems/powertrain_tra_study.yaml
out=$(mktemp) && err=$(mktemp) && dir=$(mktemp -d) || exit 1
trap 'rm -rf "$out" "$err" "$dir"' EXIT
fail() { echo "FAIL [$case_name]: $*"; echo "--- stdout"; cat "$out"; echo "--- stderr"; cat "$err"; exit 1; }
run() { "$cli" "$@" > "$out" 2> "$err"; rc=$?; }
has() { grep -q -- "$1" "$2" || fail "no '$1' in $2"; }
# the three numbers after "KEY": [ in the JSON output
vec() { sed -n "s/.*\"$1\": \[\([^]]*\)\].*/\1/p" "$out" | head -1 | tr -d ','; }

case $case_name in
  modes_tra_text)
    run modes "$pt"
    [ $rc -eq 0 ] || fail "exit $rc"
    has 'Torque roll axis: \[0.066015, 0.996973, 0.041073\], 4.459 deg from the crank axis' "$out"
    has '^Roll mode: mode [1-6] at ' "$out"
    has '^Elastic centre: none' "$out"
    ;;
  modes_tra_json)
    run modes "$pt" --json
    [ $rc -eq 0 ] || fail "exit $rc"
    has '"crank_axis": \[0, 1, 0\]' "$out"
    has '"roll_dof": "ry"' "$out"
    has '"elastic_centre": {"exists": false' "$out"
    # J t is parallel to the crank axis (J of the problem file, kg mm^2)
    echo "$(vec axis)" | awk '{
      jx = 4.9e6 * $1 - 0.35e6 * $2 + 0.62e6 * $3; jy = -0.35e6 * $1 + 3.6e6 * $2 - 0.28e6 * $3
      jz = 0.62e6 * $1 - 0.28e6 * $2 + 5.8e6 * $3; n = $1 * $1 + $2 * $2 + $3 * $3
      if ((jx / jy) ^ 2 > 1e-24 || (jz / jy) ^ 2 > 1e-24 || (n - 1) ^ 2 > 1e-24) exit 1 }' ||
      fail "J t is not parallel to e_y: t = $(vec axis)"
    ;;
  modes_frame_tra)
    run modes "$pt" --frame tra
    [ $rc -eq 0 ] || fail "exit $rc"
    has 'Kinetic energy distribution in the tra frame' "$out"
    run modes "$pt" --frame principal --json
    [ $rc -eq 0 ] || fail "exit $rc"
    has '"frame": {"kind": "principal"' "$out"
    # every row of the frame's shares sums to 1
    sed -n 's/.*"frame": {.*"kinetic_energy": \[\(.*\)\], "assignment".*/\1/p' "$out" |
      tr -d '[' | tr ']' '\n' | tr -d ',' | awk 'NF == 6 { s = $1 + $2 + $3 + $4 + $5 + $6
        rows++; if ((s - 1) ^ 2 > 1e-26) exit 1 } END { if (rows != 6) exit 1 }' ||
      fail "frame shares do not sum to 1 per mode"
    ;;
  modes_elastic_centre_seed)
    run modes "$src/problems/seed_example1.yaml" --json
    [ $rc -eq 0 ] || fail "exit $rc"
    grep -q '"crank_axis"\|"tra"' "$out" && fail "crank_axis or tra without a crank axis"
    has '"elastic_centre": {"exists": true, "point": \[0, -3.9100000000000001, 0\]' "$out"
    run modes "$src/problems/seed_example1.yaml"
    has '^Elastic centre: (0, -3.91, 0) in' "$out"
    ;;
  modes_frame_errors)
    run modes "$pt" --frame tilted
    [ $rc -eq 2 ] || fail "exit $rc for an unknown frame"
    [ -s "$out" ] && fail "stdout not empty"
    has "unknown frame 'tilted'" "$err"
    run modes "$src/problems/seed_example1.yaml" --frame tra
    [ $rc -eq 2 ] || fail "exit $rc for --frame tra without a crank axis"
    [ -s "$out" ] && fail "stdout not empty"
    has 'error: --frame tra needs body.crank_axis' "$err"
    ;;
  best_yaml_round_trip)
    run optimize "$t/frames_axes_goal.yaml" --out "$dir/o" --max-evaluations 40
    [ $rc -le 1 ] || fail "optimize exit $rc"
    b=$dir/o/best.yaml
    has '  crank_axis: \[0, 1, 0\]' "$b"
    has '{tra: {min_fraction: 0.94999999999999996' "$b"
    has 'frame: {axes: \[\[0.80000000000000004, 0.59999999999999998, 0\], \[-0.59999999999999998, 0.80000000000000004, 0\], \[0, 0, 1\]\], origin: \[10, 0, 20\]}' "$b"
    has 'frame: principal' "$b"
    run check "$b"
    [ $rc -eq 0 ] || fail "best.yaml does not load: exit $rc"
    run optimize "$b" --out "$dir/o2" --max-evaluations 40
    [ $rc -le 1 ] || fail "re-optimize exit $rc"
    cmp -s "$b" "$dir/o2/best.yaml" || { diff "$b" "$dir/o2/best.yaml"; fail "best.yaml does not round-trip"; }
    ;;
  *)
    fail "unknown case"
    ;;
esac
exit 0
