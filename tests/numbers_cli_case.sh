#!/bin/sh
# numbers_cli_case.sh CLI CASE - "numbers that lie" at the command line
# (tests/numbers_cli.cmake): no non-finite number is printed as a result,
# an overflowing response is an error naming the environment and the
# quantity (exit 3, or 2 when the input itself makes it impossible), text
# tables print readable numbers, and what can be computed is computed.
# Each case writes its problem file in a fresh directory.  POSIX sh, grep,
# awk.
set -u
if [ $# -ne 2 ]; then
  echo "usage: $0 CLI CASE" >&2
  exit 2
fi
cli=$1
case_name=$2
case $cli in /*) ;; *) cli=$(pwd)/$cli ;; esac
limit=${ISO_CASE_TIMEOUT:-50}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/isolayout-numbers.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
trap 'exit 1' HUP INT TERM
cd "$tmp" || exit 1
out=$tmp/stdout
err=$tmp/stderr
failures=0
fail() {
  echo "FAIL [$case_name]: $*" >&2
  failures=$((failures + 1))
}
run() {
  echo "== isolayout $*"
  timeout -k 5 "$limit" "$cli" "$@" >"$out" 2>"$err" </dev/null
  rc=$?
  echo "   exit status $rc; stderr:"
  head -c 2000 "$err"
  if [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then
    fail "no answer within $limit s"
  elif [ "$rc" -gt 128 ]; then
    fail "crashed (exit status $rc)"
  fi
}
expect_rc() { [ "$rc" -eq "$1" ] || fail "exit status $rc, expected $1"; }
expect_stdout_empty() { [ -s "$out" ] && fail "stdout is not empty: $(head -c 300 "$out")"; }
expect_err_has() {
  for s in "$@"; do
    grep -F -q -e "$s" "$err" || fail "stderr lacks '$s'"
  done
}
expect_err_lacks() {
  for s in "$@"; do
    grep -F -q -e "$s" "$err" && fail "stderr has '$s'"
  done
}
expect_out_has() {
  for s in "$@"; do
    grep -F -q -e "$s" "$out" || fail "stdout lacks '$s'"
  done
}
# One diagnostic line FILE:LINE:COL: error: ... on stderr.
expect_one_error() {
  n=$(awk 'END { print NR }' "$err")
  [ "$n" -eq 1 ] || fail "stderr has $n lines, expected one diagnostic"
  grep -q -E "^$1:[0-9]+:[0-9]+: error: " "$err" || fail "no '$1:LINE:COL: error:' diagnostic"
}
# No NaN or infinity in any spelling, and no JSON null.
expect_out_finite() {
  if grep -q -i -w -E 'nan|-nan|inf|-inf|infinity|null' "$out"; then
    fail "stdout holds a non-finite number:"
    grep -o -i -w -E '.{0,40}(nan|inf|infinity|null).{0,10}' "$out" | head -5 >&2
  fi
}
# A text table: finite, and no number of more than 15 digits (a %f of
# 1e27, or of a 1e10 percentage).
expect_out_readable() {
  expect_out_finite
  if grep -q -E '[0-9]{16}' "$out"; then
    fail "stdout holds a number of more than 15 digits:"
    grep -o -E '.{0,20}[0-9]{16}.{0,10}' "$out" | head -5 >&2
  fi
}
# problem FILE STIFFNESS LIMITS ENVIRONMENT-LINE...: a four-mount in-lbf
# layout with damping and the environments given.
problem() {
  f=$1 k=$2 lim=$3
  shift 3
  {
    echo "units: in-lbf"
    echo "body: {mass: 35, inertia: [804, 1213, 1035]}"
    echo "defaults: {stiffness: $k$lim}"
    echo "isolators:"
    echo "  - {name: I1, position: [5, -3.9, -5.3]}"
    echo "  - {name: I2, position: [5, -3.9, 5.3]}"
    echo "  - {name: I3, position: [-5, -3.9, 5.3]}"
    echo "  - {name: I4, position: [-5, -3.9, -5.3]}"
    echo "damping: {ratio: 0.05}"
    if [ $# -gt 0 ]; then
      echo "environments:"
      for e in "$@"; do echo "  - $e"; done
    fi
  } >"$f"
}

case $case_name in
  response_static_load_refused)
    # 1e308 G on 35 lbm: m a overflows; refused at the number, not -nan and "sway ok"
    problem p.yaml "[1200, 1600, 1200]" ", rated_load: 80, sway_space: 0.3" \
      "{name: crush, kind: static, g: [0, 1e308, 0]}"
    run response p.yaml
    expect_rc 2
    expect_stdout_empty
    expect_one_error p.yaml
    expect_err_has "p.yaml:11:40: error:" "overflows"
    ;;
  response_static_overflow_exit3)
    # The load (3.5e301 lbf) is a double; on 1e-8 lbf/in the deflection is not.
    problem p.yaml "[1200, 1e-8, 1200]" ", rated_load: 80, sway_space: 0.3" \
      "{name: crush, kind: static, g: [0, 1e300, 0]}"
    run response p.yaml
    expect_rc 3
    expect_stdout_empty
    expect_one_error p.yaml
    expect_err_has "p.yaml:11:1: error: environment 'crush': " "not finite"
    expect_err_lacks "ok" "unrestrained"
    run response p.yaml --json
    expect_rc 3
    expect_stdout_empty
    ;;
  response_half_sine_overflow_exit3)
    # 3.9e305 G is 1.5e308 in/s^2; the amplified response overflows.
    problem p.yaml "[1200, 1600, 1200]" ", rated_load: 80, sway_space: 0.3" \
      "{name: bang, kind: half_sine, axis: y, peak_g: 3.9e305, duration_ms: 11}"
    run response p.yaml
    expect_rc 3
    expect_stdout_empty
    expect_one_error p.yaml
    expect_err_has "environment 'bang': " "not finite"
    expect_err_lacks "limits ok"
    ;;
  response_duration_refused)
    # 1e20 ms overflowed the sample count into an all-zero response; 1e7 ms
    # was "the layout is unrestrained".  Both: too many time steps.
    for d in 1e20 1e7; do
      problem p.yaml "[1200, 1600, 1200]" "" \
        "{name: s, kind: half_sine, axis: y, peak_g: 20, duration_ms: $d}"
      run response p.yaml
      expect_rc 2
      expect_stdout_empty
      expect_one_error p.yaml
      expect_err_has "p.yaml:11:66: error: environment 's': " "time steps"
      expect_err_lacks "unrestrained"
    done
    ;;
  response_long_gap_works)
    # A 200 s gap in a record: one long ramp, stepped finely; it works.
    problem p.yaml "[1200, 1600, 1200]" ", rated_load: 80, sway_space: 0.3" \
      "{name: gap, kind: time_history, axis: y, samples: [[0, 0], [0.001, 5], [200, 0]]}"
    run response p.yaml
    [ "$rc" -le 1 ] || fail "exit status $rc, expected 0 or 1"
    expect_err_lacks "unrestrained" "error"
    expect_out_has "Environment gap (time_history"
    expect_out_readable
    ;;
  response_fractions_readable)
    # Fractions of 1e288 and more: printed as %g, never 290 digits or inf%.
    problem p.yaml "[1200, 1600, 1200]" ", rated_load: 1e-300, sway_space: 1e-290" \
      "{name: landing, kind: static, g: [0, -3, 1.5]}" \
      "{name: shock, kind: half_sine, axis: y, peak_g: 20, duration_ms: 11}"
    run response p.yaml
    expect_rc 1
    expect_out_has "OVER LIMIT" "EXCEEDED"
    expect_out_readable
    run response p.yaml --json
    expect_rc 1
    expect_out_finite
    ;;
  modes_huge_frequency_readable)
    # 1e20 lbf/in: frequencies of 1e9 Hz in %g form, not 22 digits.
    problem p.yaml "[1e20, 1.6e20, 1.2e20]" ""
    run modes p.yaml
    expect_rc 0
    expect_out_readable
    expect_out_has "e+09"
    run frf p.yaml --input x --fmin 1e8 --fmax 1e11 --points 200
    expect_rc 0
    expect_out_readable
    ;;
  modes_tiny_units_no_warning)
    # Tiny but consistent units: no rigid-body warning, the same modes.
    cat >p.yaml <<'EOF'
units: SI
body: {mass: 35e-200, inertia: [804e-200, 1213e-200, 1035e-200]}
defaults: {stiffness: [1200e-200, 1600e-200, 1200e-200]}
isolators:
  - {name: I1, position: [5, -3.9, -5.3]}
  - {name: I2, position: [5, -3.9, 5.3]}
  - {name: I3, position: [-5, -3.9, 5.3]}
  - {name: I4, position: [-5, -3.9, -5.3]}
damping: {ratio: 0.05}
EOF
    run modes p.yaml --json
    expect_rc 0
    [ -s "$err" ] && fail "stderr is not empty"
    expect_out_has '"rigid_body_modes": 0'
    expect_out_finite
    ;;
  modes_out_of_scale_refused)
    # A mass of 1e-50 beside an inertia of 804 warned of "3 rigid-body modes".
    problem p.yaml "[1200, 1600, 1200]" ""
    sed 's/mass: 35/mass: 1e-50/' p.yaml >q.yaml
    for c in modes frf; do
      if [ $c = frf ]; then run frf q.yaml --input x; else run modes q.yaml; fi
      expect_rc 2
      expect_stdout_empty
      expect_one_error q.yaml
      expect_err_has "q.yaml:2:" "span more than double precision resolves"
      expect_err_lacks "rigid-body"
    done
    ;;
  frf_wide_range)
    # 1e-3 to 1e306 Hz: the ratio overflows; the grid is stepped in ln f.
    problem p.yaml "[1200, 1600, 1200]" ""
    run frf p.yaml --input x --fmin 0.001 --fmax 1e306 --points 50 --csv
    expect_rc 0
    expect_out_finite
    first=$(awk -F, 'NR == 2 { print $1 }' "$out")
    last=$(awk -F, 'END { print $1 }' "$out")
    [ "$first" = 0.001 ] && [ "$last" = 1e+306 ] || fail "frequencies run $first..$last"
    run frf p.yaml --input x --fmin 0.001 --fmax 1e306 --points 50
    expect_rc 0
    expect_out_readable
    ;;
  frf_tiny_frequency_is_one)
    # Below ~1e-160 Hz |T| was null; it is the static limit, 1 along the input.
    problem p.yaml "[1200, 1600, 1200]" ""
    run frf p.yaml --input x --fmin 1e-300 --fmax 1e-150 --points 40 --csv
    expect_rc 0
    expect_out_finite
    awk -F, 'NR > 1 && ($2 != 1 || $4 != 0) { bad = 1 } END { exit bad }' "$out" ||
      fail "|T| along x is not 1 (or |T| along y not 0) at some tiny frequency"
    ;;
  optimize_nonfinite_goals_unmet)
    # Goals on responses that overflow at every layout: unmet (exit 1),
    # never "satisfied" with value 0.
    problem p.yaml "[1200, 1e-8, 1200]" ", rated_load: 80, sway_space: 0.3" \
      "{name: crush, kind: static, g: [0, 1e300, 0]}"
    cat >>p.yaml <<'EOF'
design:
  variables:
    - {name: ky, set: ["*.ky"], bounds: [5e-9, 2e-8], start: 1e-8}
  goals:
    - static_deflection: {environment: crush, max: 1}
    - isolator_load: {environment: crush, max_fraction: 1.0, hard: true}
  optimizer: {algorithm: auto, max_evaluations: 200, seed: 1}
EOF
    run optimize p.yaml --out o
    expect_rc 1
    if [ -f o/summary.json ]; then
      grep -q '"satisfied": true' o/summary.json && fail "summary.json has a satisfied goal"
    else
      fail "no o/summary.json"
    fi
    ;;
  *)
    echo "numbers_cli_case.sh: unknown case '$case_name'" >&2
    exit 2
    ;;
esac

if [ "$failures" -ne 0 ]; then
  echo "numbers_cli.$case_name: $failures failed check(s)" >&2
  exit 1
fi
echo "numbers_cli.$case_name: ok"
exit 0
