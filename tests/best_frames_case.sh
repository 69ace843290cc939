#!/bin/sh
# best_frames_case.sh CLI SRC CASE - best.yaml keeps the problem's named
# frames (frames:) so that `modes best.yaml --frame NAME` works
# (tests/best_frames.cmake, tests/best_frames.yaml).
#   best_frames_modes:      the KED table of `modes best.yaml --frame NAME` is the
#                           one of the best layout under the original file's own
#                           frames: text (best.yaml with its frames: replaced by
#                           the original's), for both names, text and --json;
#   best_frames_round_trip: best.yaml loads, and optimizing it writes it again
#                           byte for byte (frames included).
set -u
cli=$1
src=$2
case_name=$3
f=$src/tests/best_frames.yaml
dir=$(mktemp -d) || exit 1
trap 'rm -rf "$dir"' EXIT
out=$dir/out
err=$dir/err
fail() { echo "FAIL [$case_name]: $*"; echo "--- stdout"; cat "$out"; echo "--- stderr"; cat "$err"; exit 1; }
run() { "$cli" "$@" > "$out" 2> "$err"; rc=$?; }
has() { grep -q -- "$1" "$2" || fail "no '$1' in $2"; }

run optimize "$f" --out "$dir/o" --max-evaluations 40
[ $rc -le 1 ] || fail "optimize exit $rc"
b=$dir/o/best.yaml
has '^frames:$' "$b"
has '^  "tilt": {axes: ' "$b"
has '^  "tilt low": {axes: .*origin: \[0, 0.02, -0.05' "$b"

case $case_name in
  best_frames_modes)
    # the best layout with the original file's frames: section (its last one)
    sed '/^frames:$/,/^[^ ]/{/^frames:$/d;/^ /d}' "$b" > "$dir/orig.yaml"
    sed -n '/^frames:$/,$p' "$f" >> "$dir/orig.yaml"
    grep -q '^  tilt: {axes: \[\[0.8660254037844387, 0.5' "$dir/orig.yaml" || fail "no original frames"
    for name in tilt "tilt low"; do
      for json in "" --json; do
        run modes "$b" --frame "$name" $json
        [ $rc -eq 0 ] || fail "modes best.yaml --frame '$name' $json: exit $rc"
        has "$name" "$out"
        cp "$out" "$dir/best.out"
        run modes "$dir/orig.yaml" --frame "$name" $json
        [ $rc -eq 0 ] || fail "modes on the original frames --frame '$name' $json: exit $rc"
        # the header names the file; everything else is the same
        grep -v 'orig.yaml\|best.yaml' "$out" > "$dir/a"
        grep -v 'orig.yaml\|best.yaml' "$dir/best.out" > "$dir/b"
        cmp -s "$dir/a" "$dir/b" || { diff "$dir/a" "$dir/b"; fail "--frame '$name' $json differs"; }
      done
    done
    ;;
  best_frames_round_trip)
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
