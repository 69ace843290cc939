#!/bin/sh
# response_cli_case.sh BIN ROOT CASE - command-level checks of `isolayout response`.
set -u
bin=$1 root=$2 case=$3
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
cd "$root" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
p=problems/avionics_environments.yaml
case $case in
json_shape)
  "$bin" response $p --json --at 0.1,0.05,0.02 >"$tmp/r.json"
  st=$?
  [ $st -le 1 ] || fail "exit $st"
  [ "$(wc -l <"$tmp/r.json")" -eq 1 ] || fail "--json printed more than one line"
  for k in '"environments": \[' '"kind": "psd"' '"kind": "half_sine"' '"kind": "time_history"' \
           '"kind": "sine"' '"kind": "static"' '"cg": {"x": ' '"points": \[{"at": \[0.1' \
           '"isolators": \[{"name": "FL", "deflection": \[' '"force": \[' '"sway_fraction": ' \
           '"load_fraction": ' '"max_sway_fraction": '; do
    grep -q "$k" "$tmp/r.json" || fail "JSON lacks $k"
  done ;;
loads_json)
  # Load-driven environments: the input kind and the forces into the structure.
  "$bin" response tests/loads_powertrain.yaml --json >"$tmp/r.json" || fail "exit $?"
  for k in '"name": "torque", "kind": "static", "input": "load"' \
           '"name": "vib", "kind": "sine", "input": "base"' \
           '"name": "road", "kind": "psd", "input": "load"' '"transmitted": \[' \
           '"transmitted_model": \[' '"transmitted": {"force": \[' '"moment": \[' \
           '"max_mount_force": ' '"transmitted_force": '; do
    grep -q "$k" "$tmp/r.json" || fail "JSON lacks $k"
  done
  "$bin" response tests/loads_powertrain.yaml --environment idle >"$tmp/out" || fail "exit $?"
  grep -q '^Environment idle (sine, load input: force \[0, 0, 0\] N, moment \[0, 0, 40\] N-m at the CG)' \
    "$tmp/out" || fail "no load-input header: $(head -n 1 "$tmp/out")"
  grep -q '^  transmitted into the structure (peak, model frame, N' "$tmp/out" ||
    fail "no transmitted-force table" ;;
one_environment)
  "$bin" response $p --environment crash >"$tmp/out" || fail "exit $?"
  grep -q '^Environment crash (static)' "$tmp/out" || fail "no crash section"
  grep -q 'Environment random_z' "$tmp/out" && fail "printed another environment"
  grep -q 'limits: sway ok' "$tmp/out" || fail "no limits line" ;;
unknown_environment)
  "$bin" response $p --environment nope >"$tmp/out" 2>"$tmp/err"
  [ $? -eq 2 ] || fail "exit status, expected 2"
  [ ! -s "$tmp/out" ] || fail "stdout not empty"
  grep -q "has no environment named 'nope'" "$tmp/err" || fail "stderr: $(cat "$tmp/err")" ;;
no_environments)
  "$bin" response problems/seed_example1.yaml >"$tmp/out" 2>"$tmp/err"
  [ $? -eq 2 ] || fail "exit status, expected 2"
  grep -q "seed_example1.yaml:1:1: error: response needs an 'environments' section" "$tmp/err" || fail "stderr: $(cat "$tmp/err")" ;;
out_dir_files)
  "$bin" response $p --out "$tmp/o" >/dev/null
  for f in response.json random_z.csv random_z.svg shock_z.csv pyro_z.csv sine_x.csv crash.svg; do
    [ -s "$tmp/o/$f" ] || fail "missing $f"
  done
  ls -a "$tmp/o" | grep -q '\.tmp' && fail "a temporary file was left"
  head -1 "$tmp/o/random_z.csv" | grep -q '^frequency_hz,input_g2_per_hz,x,y,z,rx,ry,rz$' || fail "csv header"
  head -1 "$tmp/o/shock_z.csv" | grep -q '^time_s,input_g,x' || fail "shock csv header" ;;
exceeded_exit_1)
  # the shock exceeds the grommets' rated load in the nominal layout
  "$bin" response $p --environment shock_z >"$tmp/out"
  [ $? -eq 1 ] || fail "exit status, expected 1 for an exceeded limit"
  grep -q 'OVER LIMIT' "$tmp/out" || fail "no OVER LIMIT flag" ;;
*) fail "unknown case $case" ;;
esac
echo "PASS $case"
