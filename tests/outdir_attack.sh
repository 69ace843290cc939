#!/bin/sh
# outdir_attack.sh BIN ROOT CASE - what a hostile problem file or a careless
# run can do to an output directory, tried on the commands that write one
# (optimize --out, response --out, sweep): names that climb out of DIR,
# symlinks planted at every name a run writes, concurrent runs, signals,
# paths that are not directories, directories holding the user's files.
# POSIX sh and coreutils only.
set -u
bin=$1 root=$2 case=$3
tmp=$(mktemp -d) || exit 1
pid=
cleanup() {
  [ -n "$pid" ] && kill -KILL "$pid" 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT
cd "$tmp" || exit 1
fail() { echo "FAIL: $*"; exit 1; }

# A small problem with environments whose names try to leave DIR (and two
# that map to one safe name); a damping section for the dynamic ones.
hostile_problem() { # FILE
  cat >"$1" <<EOF
units: SI
body: {mass: 4.5, inertia: {Jx: 0.021, Jy: 0.032, Jz: 0.038}}
defaults: {stiffness: [90000, 90000, 120000], rated_load: 180, sway_space: 0.006}
isolators:
  - {name: FL, position: [ 0.11,  0.07, -0.055]}
  - {name: FR, position: [ 0.11, -0.07, -0.055]}
  - {name: RL, position: [-0.11,  0.07, -0.055]}
  - {name: RR, position: [-0.11, -0.07, -0.055]}
damping: {ratio: 0.08}
environments:
  - {name: "../../../../$tmp/escaped/pwned", kind: sine, axis: z, amplitude_g: 1, frequency_hz: [5, 500]}
  - {name: "a/b", kind: static, g: [0, 0, -3]}
  - {name: "a_b", kind: static, g: [0, 0, -2]}
  - {name: ".hidden", kind: static, g: [1, 0, 0]}
design:
  variables:
    - {name: kz, set: ["*.kz"], bounds: [60000, 200000]}
  goals:
    - {band: {modes: all, min_hz: 20, max_hz: 120}}
EOF
}
# Nothing may appear outside DIR: no escaped/, no file beside the test's
# own files.
nothing_outside() { # DIR
  [ ! -e "$tmp/escaped" ] || fail "a file was written outside $1: $(ls -R "$tmp/escaped")"
  for f in $(ls -A "$tmp"); do
    case $f in "$1"|p.yaml|s.yaml|precious|out.txt|err.txt|other|file) ;; *) fail "unexpected $tmp/$f" ;; esac
  done
  for f in $(ls -A "$1"); do
    case $f in .isolayout) ;; .*) fail "a hidden file in $1: $f" ;; esac
  done
}
# A study whose goals cannot be met, so that a search runs to its budget.
unmet_problem() { # FILE
  sed 's/min_hz: 8, max_hz: 30/min_hz: 400, max_hz: 410/' "$root/problems/decoupling_study.yaml" >"$1"
  grep -q 'min_hz: 400' "$1" || fail "decoupling_study.yaml has no 8-30 Hz band any more"
}
# Plants a symlink to $tmp/precious at every name DIR holds.
plant_links() { # DIR
  for f in $(ls "$1"); do
    rm -f "$1/$f" && ln -s "$tmp/precious" "$1/$f"
  done
}
precious_intact() {
  [ "$(cat "$tmp/precious")" = "precious" ] || fail "the symlink target changed: $(head -c 200 "$tmp/precious")"
}
no_links_left() { # DIR
  for f in $(ls "$1"); do
    [ -L "$1/$f" ] && fail "$1/$f is still a symlink"
  done
  :
}

case $case in
response_names_stay_inside)
  hostile_problem p.yaml
  "$bin" response p.yaml --out out >out.txt 2>err.txt
  st=$?
  [ $st -eq 0 ] || fail "exit $st: $(cat err.txt)"
  nothing_outside out
  [ -f out/a_b.csv ] || [ -f out/a_b.svg ] || fail "no a_b picture: $(ls out)"
  [ -f out/a_b-2.svg ] || fail "the second environment that maps to a_b was not given a_b-2: $(ls out)"
  [ -f out/_hidden.svg ] || fail "'.hidden' was not drawn as _hidden.svg: $(ls out)"
  grep -q '"files": {' out/response.json || fail "response.json does not map names to files"
  grep -q '"a/b": "a_b", "a_b": "a_b-2"' out/response.json || fail "mapping: $(grep -o '"files".*' out/response.json)" ;;
optimize_names_stay_inside)
  hostile_problem p.yaml
  "$bin" optimize p.yaml --out out >out.txt 2>err.txt
  st=$?
  [ $st -eq 0 ] || fail "exit $st: $(cat err.txt)"
  nothing_outside out
  ls out | grep -q '^env__.*escaped_pwned\.svg$' || fail "no env picture of the escaping name: $(ls out | tr '\n' ' ')"
  [ -f out/env_a_b-2.svg ] || fail "no env_a_b-2.svg: $(ls out)"
  grep -q 'is drawn in `env_a_b-2.svg`' out/report.md || fail "report.md does not show the mapping" ;;
symlinks_planted_everywhere)
  # A run, then every file it wrote replaced by a symlink to a file outside:
  # the next run replaces the links and leaves the target as it was.
  echo precious >precious
  hostile_problem p.yaml
  "$bin" optimize p.yaml --out out >/dev/null 2>err.txt || fail "optimize: $(cat err.txt)"
  plant_links out
  "$bin" optimize p.yaml --out out >/dev/null 2>err.txt || fail "optimize over links: $(cat err.txt)"
  precious_intact; no_links_left out
  "$bin" response p.yaml --out other >/dev/null 2>err.txt || fail "response: $(cat err.txt)"
  plant_links other
  "$bin" response p.yaml --out other >/dev/null 2>err.txt || fail "response over links: $(cat err.txt)"
  precious_intact; no_links_left other
  rm -rf other
  printf 'base: p.yaml\naction: modes\nplan: grid\nparameters:\n  - {field: "*.kz", values: [70000, 90000, 110000]}\n' >s.yaml
  "$bin" sweep s.yaml --out other >/dev/null 2>err.txt
  [ $? -le 1 ] || fail "sweep: $(cat err.txt)"
  plant_links other
  # the journal is appended to, so a link there is refused, not replaced
  "$bin" sweep s.yaml --out other >/dev/null 2>err.txt
  [ $? -ge 2 ] || fail "a symlinked journal was used"
  precious_intact
  rm other/journal
  "$bin" sweep s.yaml --out other --restart >/dev/null 2>err.txt
  [ $? -le 1 ] || fail "sweep --restart over links: $(cat err.txt)"
  precious_intact; no_links_left other ;;
concurrent_optimize_refused)
  # A second optimize into a directory in use is refused at once; the
  # first one's files are its own.
  unmet_problem p.yaml
  "$bin" optimize p.yaml --out out --algorithm GN_ISRES --max-evaluations 100000000 >out.txt 2>err.txt &
  pid=$!
  t=0
  while [ ! -e out/.lock ] && [ $t -lt 600 ]; do sleep 0.05; t=$((t + 1)); done
  "$bin" optimize p.yaml --out out --max-evaluations 50 >two.txt 2>two.err
  st=$?
  [ $st -eq 2 ] || fail "second run: exit $st, expected 2: $(cat two.err)"
  grep -q "out is in use by another isolayout run" two.err || fail "second run: $(cat two.err)"
  "$bin" response "$root/problems/avionics_environments.yaml" --out out >/dev/null 2>two.err
  [ $? -eq 2 ] || fail "response into a directory in use: $(cat two.err)"
  kill -TERM "$pid"
  wait "$pid"
  pid=
  [ -f out/best.yaml ] || fail "the first run wrote no best.yaml"
  "$bin" modes out/best.yaml >/dev/null || fail "best.yaml does not load" ;;
sigterm_writes_best)
  # SIGTERM is Ctrl-C: the best layout so far is written, no temporary
  # file or lock is left.
  unmet_problem p.yaml
  "$bin" optimize p.yaml --out out --algorithm GN_ISRES --max-evaluations 100000000 >out.txt 2>err.txt &
  pid=$!
  sleep 1
  kill -TERM "$pid"
  wait "$pid"
  st=$?
  pid=
  [ $st -le 1 ] || fail "exit $st after SIGTERM: $(cat err.txt)"
  grep -q "interrupted: best so far written" out.txt || fail "stdout: $(cat out.txt)"
  for f in best.yaml report.md history.csv summary.json layout.svg; do
    [ -s "out/$f" ] || fail "no $f after SIGTERM"
  done
  ls -A out | grep -q '\.tmp$' && fail "a temporary file was left: $(ls -A out)"
  [ ! -e out/.lock ] || fail "the lock file was left"
  "$bin" modes out/best.yaml >/dev/null || fail "best.yaml does not load" ;;
out_is_not_a_directory)
  # Refused before the search, with a message; nothing is changed.
  cp "$root/problems/seed_band_study.yaml" p.yaml
  echo mine >file
  for out in file /dev/null; do
    "$bin" optimize p.yaml --out "$out" >out.txt 2>err.txt
    st=$?
    [ $st -eq 2 ] || fail "--out $out: exit $st, expected 2"
    grep -q "error: $out exists and is not a directory" err.txt || fail "--out $out: $(cat err.txt)"
    [ ! -s out.txt ] || fail "--out $out: stdout not empty"
  done
  [ "$(cat file)" = mine ] || fail "the file given as --out changed"
  "$bin" optimize p.yaml --out /proc/no-such-dir/out >out.txt 2>err.txt
  st=$?
  [ $st -eq 3 ] || fail "--out under /proc: exit $st, expected 3"
  grep -q "error: cannot create /proc/no-such-dir/out" err.txt || fail "stderr: $(cat err.txt)"
  "$bin" response "$root/problems/avionics_environments.yaml" --out file >/dev/null 2>err.txt
  [ $? -eq 2 ] || fail "response --out FILE"
  grep -q "exists and is not a directory" err.txt || fail "response: $(cat err.txt)" ;;
foreign_directory_refused)
  # A directory holding the user's files: refused (exit 2, nothing
  # written), --force writes beside them, --restart removes only what the
  # last run wrote.
  cp "$root/problems/seed_band_study.yaml" p.yaml
  mkdir out && echo notes >out/notes.txt && echo mine >out/report.md
  "$bin" optimize p.yaml --out out >out.txt 2>err.txt
  st=$?
  [ $st -eq 2 ] || fail "exit $st, expected 2"
  grep -q "out holds files isolayout did not write ('notes.txt', 'report.md'\|out holds files isolayout did not write ('report.md', 'notes.txt'" err.txt ||
    fail "stderr: $(cat err.txt)"
  [ "$(ls -A out | tr '\n' ' ')" = "notes.txt report.md " ] || fail "the directory changed: $(ls -A out)"
  "$bin" optimize p.yaml --out out --force >/dev/null 2>err.txt || fail "--force: $(cat err.txt)"
  [ "$(cat out/notes.txt)" = notes ] || fail "--force changed notes.txt"
  grep -q "isolayout optimize" out/report.md || fail "--force did not write report.md"
  "$bin" optimize p.yaml --out out >/dev/null 2>err.txt
  [ $? -eq 2 ] || fail "the user's file no longer stops a run without --force"
  "$bin" optimize p.yaml --out out --restart >/dev/null 2>err.txt || fail "--restart: $(cat err.txt)"
  [ "$(cat out/notes.txt)" = notes ] || fail "--restart removed notes.txt" ;;
previous_run_pruned)
  # Two runs into one directory: it holds the second run's files only
  # (no picture of an environment the second problem does not have).
  hostile_problem p.yaml
  "$bin" optimize p.yaml --out out >/dev/null 2>err.txt || fail "first: $(cat err.txt)"
  ls out | grep -q '^env_a_b.svg$' || fail "no env_a_b.svg: $(ls out)"
  cp "$root/problems/seed_band_study.yaml" p.yaml
  "$bin" optimize p.yaml --out out >/dev/null 2>err.txt || fail "second: $(cat err.txt)"
  ls out | grep -q '^env_' && fail "the first run's pictures are still there: $(ls out)"
  : ;;
lock_removed_mid_run)
  # DIR/.lock removed under a running sweep lets a second run in: both run
  # cases the other has not recorded, and the journal holds some cases
  # twice.  Every finished case must count once: a third run finds all of
  # them done and the results hold each case once.
  awk -v n=1000 'BEGIN {
    print "units: SI"
    print "body: {mass: 40, inertia: {Jx: 2.1, Jy: 2.5, Jz: 3.2}, cg: [0.01, -0.02, 0.05]}"
    print "isolators:"
    for (i = 0; i < n; i++) {
      a = 6.283185307179586 * i / n
      printf "  - {name: M%d, position: [%.6f, %.6f, -0.05], stiffness: [%d, %d, %d]}\n", i, 0.5 * cos(a), 0.35 * sin(a), 800 + i % 7, 900 + i % 5, 1500 + i % 11
    }
  }' >p.yaml
  printf 'base: p.yaml\naction: modes\nplan: latin_hypercube\nsamples: 20000\nseed: 2\nparameters:\n  - {field: body.mass, range: {from: 30, to: 50}}\n' >s.yaml
  "$bin" sweep s.yaml --out out --jobs 1 >out.txt 2>err.txt &
  pid=$!
  t=0
  while [ ! -s out/journal ] && [ $t -lt 1200 ]; do sleep 0.05; t=$((t + 1)); done
  rm -f out/.lock
  "$bin" sweep s.yaml --out out --jobs 1 >two.txt 2>two.err
  st=$?
  wait "$pid"
  st1=$?
  pid=
  [ $st -le 1 ] && [ $st1 -le 1 ] || fail "runs: exit $st1 and $st: $(cat err.txt two.err)"
  [ "$(wc -l <out/journal | tr -d ' ')" -gt 20000 ] || fail "the two runs did not overlap (no case twice in the journal)"
  "$bin" sweep s.yaml --out out >three.txt 2>three.err
  grep -q "^0 cases run" three.txt || fail "finished cases ran again: $(cat three.txt three.err)"
  [ "$(sed 1d out/results.csv | wc -l | tr -d ' ')" -eq 20000 ] || fail "results.csv does not hold 20000 rows"
  cut -d, -f1 out/results.csv | sed 1d | sort -n | uniq -d | grep -q . && fail "a case appears twice in results.csv"
  : ;;
*)
  fail "unknown case $case" ;;
esac
exit 0
