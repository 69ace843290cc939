#!/bin/sh
# run_cli_case.sh CLI SOURCE_DIR CASE - one command-line test (tests/cli.cmake).
#
# Each case runs the isolayout program CLI on the problems in SOURCE_DIR
# (or on small files it writes), from a fresh temporary directory, and checks
# exit statuses, stdout and stderr.  POSIX sh, grep, sed, awk: no python.
set -u

if [ $# -ne 3 ]; then
  echo "usage: $0 CLI SOURCE_DIR CASE" >&2
  exit 2
fi
cli=$1
src=$2
case_name=$3
case $cli in /*) ;; *) cli=$(pwd)/$cli ;; esac
case $src in /*) ;; *) src=$(pwd)/$src ;; esac
seed=$src/problems/seed_example1.yaml
limit=${ISO_CASE_TIMEOUT:-25}

tmp=$(mktemp -d "${TMPDIR:-/tmp}/isolayout-cli.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
trap 'exit 1' HUP INT TERM
mkdir "$tmp/work" || exit 1
cd "$tmp/work" || exit 1
out=$tmp/stdout
err=$tmp/stderr

failures=0
fail() {
  echo "FAIL [$case_name]: $*" >&2
  failures=$((failures + 1))
}

# run ARGS...: runs the program; sets rc, leaves stdout in $out, stderr in $err.
run() {
  echo "== isolayout $*"
  timeout -k 5 "$limit" "$cli" "$@" >"$out" 2>"$err" </dev/null
  rc=$?
  echo "   exit status $rc; stderr:"
  head -c 2000 "$err"
  if [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then
    fail "isolayout $*: no answer within $limit s"
  elif [ "$rc" -gt 128 ]; then
    fail "isolayout $*: crashed (exit status $rc)"
  fi
}

expect_rc() {
  [ "$rc" -eq "$1" ] || fail "exit status $rc, expected $1"
}
expect_stdout_empty() {
  if [ -s "$out" ]; then
    fail "stdout is not empty:"
    head -c 2000 "$out" >&2
  fi
}
expect_stderr_empty() {
  [ -s "$err" ] && fail "stderr is not empty"
}
# expect_out_has STRING...: each STRING occurs in stdout (fixed strings).
expect_out_has() {
  for s in "$@"; do
    grep -F -q -e "$s" "$out" || fail "stdout lacks '$s'"
  done
}
expect_err_has() {
  for s in "$@"; do
    grep -F -q -e "$s" "$err" || fail "stderr lacks '$s'"
  done
}
# No NaN or infinity spelled out, and no JSON null (the writer's NaN).
expect_out_finite() {
  if grep -q -i -w -E 'nan|inf|infinity|null' "$out"; then
    fail "stdout holds a non-finite number:"
    grep -o -i -w -E '.{0,40}(nan|inf|infinity|null).{0,10}' "$out" | head -5 >&2
  fi
}
# A usage error: status 2, a message on stderr, nothing on stdout.
expect_usage_error() {
  want=$1
  shift
  run "$@"
  expect_rc 2
  expect_stdout_empty
  [ -s "$err" ] || fail "no message on stderr"
  expect_err_has "error:" "$want"
}

case $case_name in
  modes_json)
    run modes "$seed" --json
    expect_rc 0
    expect_stderr_empty
    expect_out_has '"dofs"' '"mass_matrix"' '"stiffness_matrix"' '"frequencies_hz"' \
      '"modes"' '"frequency_hz"' '"shape"' '"participation"' '"effective_mass"' \
      '"kinetic_energy"' '"dominant_dof"'
    expect_out_finite
    n=$(grep -o '"frequency_hz"' "$out" | wc -l)
    [ "$n" -eq 6 ] || fail "expected 6 modes with a frequency_hz, got $n"
    # One JSON object: starts with '{' and ends with '}'.
    first=$(head -c 1 "$out")
    last=$(tail -c 2 "$out" | head -c 1)
    [ "$first" = "{" ] && [ "$last" = "}" ] || fail "stdout is not one JSON object"
    ;;
  modes_frequencies)
    # The seed's Appendix A frequencies, as the seed prints them (2 decimals).
    run modes "$seed"
    expect_rc 0
    expect_stderr_empty
    got=$(awk '/^Eigenvalues/ { on = 1; next }
               on && /^ *mode/ { next }
               on && NF == 0 { exit }
               on { printf "%s%.2f", sep, $3; sep = " " }' "$out")
    want="31.00 35.59 51.79 55.04 67.64 69.43"
    [ "$got" = "$want" ] || fail "frequencies (Hz, 2 decimals) '$got', expected '$want'"
    # The listing prints 4 decimals; the kinetic-energy table repeats them.
    ked=$(awk '/^Kinetic energy/ { on = 1; next }
               on && /^ *mode/ { next }
               on && NF == 0 { exit }
               on { printf "%s%.2f", sep, $2; sep = " " }' "$out")
    [ "$ked" = "$want" ] || fail "kinetic-energy table frequencies '$ked', expected '$want'"
    awk '/^Eigenvalues/ { on = 1; next } on && /^ *mode/ { next } on && NF == 0 { exit }
         on && $3 !~ /^[0-9]+\.[0-9][0-9][0-9][0-9]$/ { bad = 1 } END { exit bad }' "$out" ||
      fail "the f (Hz) column is not printed with 4 decimals"
    expect_out_finite
    ;;
  modes_seed2)
    run modes "$src/problems/seed_example2.yaml" --json
    expect_rc 0
    expect_stderr_empty
    expect_out_has '"frequencies_hz"'
    expect_out_finite
    ;;
  frf_csv)
    run frf "$seed" --input x --csv
    expect_rc 0
    expect_stderr_empty
    head -n 1 "$out" | grep -q -x 'frequency_hz,x_mag,x_phase_deg,y_mag,y_phase_deg,z_mag,z_phase_deg,rx_mag,rx_phase_deg,ry_mag,ry_phase_deg,rz_mag,rz_phase_deg' ||
      fail "unexpected CSV header: $(head -n 1 "$out")"
    rows=$(awk 'END { print NR - 1 }' "$out")
    [ "$rows" -eq 400 ] || fail "expected 400 rows (the default --points), got $rows"
    ;;
  frf_csv_points)
    run frf "$seed" --input z --csv --points 37 --fmin 5 --fmax 500 --at 1,2,3
    expect_rc 0
    expect_stderr_empty
    rows=$(awk 'END { print NR - 1 }' "$out")
    [ "$rows" -eq 37 ] || fail "expected 37 rows (--points 37), got $rows"
    head -n 1 "$out" | grep -q '^frequency_hz,.*,p1_z_mag,p1_z_phase_deg$' ||
      fail "header lacks the --at point's columns: $(head -n 1 "$out")"
    # 1 + 2 * (6 + 3) columns on every line, numbers in every data row.
    awk -F, 'NF != 19 { bad = 1 }
             NR > 1 { for (i = 1; i <= NF; i++) if ($i !~ /^-?[0-9.]+(e[-+][0-9]+)?$/) bad = 1 }
             END { exit bad }' "$out" || fail "a CSV line does not have 19 numeric fields"
    first=$(awk -F, 'NR == 2 { print $1 }' "$out")
    last=$(awk -F, 'END { print $1 }' "$out")
    [ "$first" = 5 ] && [ "$last" = 500 ] || fail "frequencies run $first..$last, expected 5..500"
    expect_out_finite
    ;;
  frf_json)
    run frf "$seed" --input y --json --points 20
    expect_rc 0
    expect_stderr_empty
    expect_out_has '"frequency_hz"' '"transmissibility"' '"phase_deg"'
    expect_out_finite
    ;;
  frf_no_damping)
    sed '/^damping:/,$d' "$seed" > undamped.yaml
    grep -q damping undamped.yaml && fail "could not remove the damping section"
    run frf undamped.yaml --input x --csv
    expect_rc 2
    expect_stdout_empty
    first=$(head -n 1 "$err")
    case $first in
      "undamped.yaml:1:1: error: "*) ;;
      *) fail "stderr does not start with 'undamped.yaml:1:1: error: ': '$first'" ;;
    esac
    expect_err_has damping
    ;;
  usage_unknown_option)
    expect_usage_error "unknown option '--bogus'" frf "$seed" --input x --bogus
    ;;
  usage_missing_input)
    expect_usage_error "--input" frf "$seed"
    ;;
  usage_input_w)
    expect_usage_error "'w'" frf "$seed" --input w
    ;;
  usage_input_rotation)
    expect_usage_error "'rx'" frf "$seed" --input rx
    ;;
  usage_load_at_without_load)
    expect_usage_error "--load-at" frf "$seed" --input y --load-at 1,2,3
    ;;
  usage_load_at_two_numbers)
    expect_usage_error "--load-at" frf "$seed" --input fx --load-at 1,2
    ;;
  frf_load_json)
    # A unit force: the body's response per unit load and the forces into the
    # structure; at 0.001 Hz the force transmissibility is 1.
    run frf "$seed" --input fy --load-at 1,2,3 --points 3 --fmin 0.001 --fmax 100 --json
    expect_rc 0
    for k in '"input": "fy"' '"input_kind": "load"' '"load_at": \[1, 2, 3\]' \
             '"transmitted": {"transmissibility": {"Fx": ' '"isolators": \[{"name": '; do
      grep -q "$k" "$out" || fail "JSON lacks $k"
    done
    fy=$(sed 's/.*"transmitted": {"transmissibility": {"Fx": \[[^]]*\], "Fy": \[\([^,]*\),.*/\1/' "$out")
    awk -v v="$fy" 'BEGIN { exit !(v > 0.999999 && v < 1.000001) }' ||
      fail "force transmissibility at 0.001 Hz is $fy, expected 1"
    ;;
  frf_forces_csv)
    # --forces adds the totals and each isolator's force (per G) to base input.
    run frf "$seed" --input z --csv --points 4 --forces
    expect_rc 0
    head -n 1 "$out" | grep -q ',Fx_mag,Fx_phase_deg,.*,Mz_mag,Mz_phase_deg,.*_Fx_mag,' ||
      fail "header lacks the force columns: $(head -n 1 "$out")"
    ;;
  usage_input_no_value)
    expect_usage_error "--input" frf "$seed" --input
    ;;
  usage_fmax_below_fmin)
    expect_usage_error "--fmax" frf "$seed" --input x --fmin 100 --fmax 10
    ;;
  usage_fmin_zero)
    expect_usage_error "--fmin" frf "$seed" --input x --fmin 0
    ;;
  usage_fmax_nan)
    expect_usage_error "--fmax" frf "$seed" --input x --fmax nan
    ;;
  usage_points_one)
    expect_usage_error "--points" frf "$seed" --input x --points 1
    ;;
  usage_points_negative)
    expect_usage_error "--points" frf "$seed" --input x --points -5
    ;;
  usage_at_two_numbers)
    expect_usage_error "--at" frf "$seed" --input x --at 1,2
    ;;
  usage_csv_and_json)
    expect_usage_error "--csv" frf "$seed" --input x --csv --json
    ;;
  usage_frf_missing_file)
    expect_usage_error "FILE" frf --input x
    ;;
  usage_unknown_command)
    expect_usage_error "unknown command 'frobnicate'" frobnicate "$seed"
    ;;
  usage_no_command)
    # No command at all: the usage text on stderr, status 2.
    run
    expect_rc 2
    expect_stdout_empty
    expect_err_has "usage:" "isolayout modes"
    ;;
  usage_modes_unknown_option)
    expect_usage_error "unknown option '--csv'" modes "$seed" --csv
    ;;
  usage_modes_two_files)
    expect_usage_error "more than one FILE" modes "$seed" "$seed"
    ;;
  usage_check_no_file)
    expect_usage_error "check" check
    ;;
  usage_bench_zero)
    expect_usage_error "--evaluations" bench "$seed" --evaluations 0
    ;;
  usage_bench_not_a_number)
    expect_usage_error "--evaluations" bench "$seed" --evaluations 1e3
    ;;
  help)
    run --help
    expect_rc 0
    expect_stderr_empty
    expect_out_has "usage:" "isolayout modes" "isolayout check" "isolayout frf" "isolayout bench"
    ;;
  version)
    run --version
    expect_rc 0
    expect_stderr_empty
    grep -q -E '^isolayout [0-9]+\.[0-9]+\.[0-9]+' "$out" || fail "no version on stdout"
    ;;
  bench_json)
    run bench "$seed" --evaluations 1000 --json
    expect_rc 0
    expect_stderr_empty
    expect_out_has '"evaluations": 1000' '"seconds"' '"per_second"'
    expect_out_finite
    ;;
  check_ok)
    run check "$seed"
    expect_rc 0
    expect_stderr_empty
    expect_out_has "ok" "in-lbf" "6 isolators"
    ;;
  check_bad_file)
    printf 'units: in-lbf\nbody: {mass: 0}\n' > bad.yaml
    run check bad.yaml
    expect_rc 2
    expect_stdout_empty
    head -n 1 "$err" | grep -q '^bad.yaml:2:14: error: body.mass must be > 0' ||
      fail "unexpected diagnostic: $(head -n 1 "$err")"
    ;;
  single_isolator)
    cat > one.yaml <<'EOF'
units: in-lbf
body:
  mass: 35
  inertia: [804, 1213, 1035]
isolators:
  - {name: only, position: [5.0, -3.91, -5.3], stiffness: [1200, 1600, 1200]}
damping: {ratio: 0.05}
EOF
    run modes one.yaml --json
    expect_rc 0
    expect_err_has "warning" "rigid-body"
    expect_out_has '"frequencies_hz"' '"rigid_body_modes": 3'
    expect_out_finite
    run modes one.yaml
    expect_rc 0
    expect_err_has "rigid-body"
    expect_out_finite
    run frf one.yaml --input z --csv --points 50
    expect_rc 0
    expect_err_has "rigid-body"
    expect_out_finite
    ;;
  *)
    echo "run_cli_case.sh: unknown case '$case_name'" >&2
    exit 2
    ;;
esac

if [ "$failures" -ne 0 ]; then
  echo "cli.$case_name: $failures failed check(s)" >&2
  exit 1
fi
echo "cli.$case_name: ok"
exit 0
