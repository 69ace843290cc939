#!/bin/sh
# sweep_resume.sh BIN ROOT CASE - `isolayout sweep` and `isolayout tolerance`
# from the command line (tests/sweep_run.cmake).  The resume cases run a
# sweep of 3000 modes cases on a 1000-isolator ring (long enough to be
# stopped part-way), stop it (kill -9 at random moments, a power loss that
# cuts the journal's last line, Ctrl-C), run the same command again, and
# compare results.csv and results.jsonl byte for byte with an uninterrupted
# run's.  POSIX sh, awk and coreutils only.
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

# ring.yaml: 1000 mounts on an ellipse under the CG; kill.yaml: mass and
# kz drawn on a latin hypercube, every case scored on the band and
# separation goals (mixed outcomes).
ring() { # N: a ring of N mounts on stdout
awk -v n="$1" 'BEGIN {
  print "units: SI"
  print "body: {mass: 40, inertia: {Jx: 2.1, Jy: 2.5, Jz: 3.2}, cg: [0.01, -0.02, 0.05]}"
  print "isolators:"
  for (i = 0; i < n; i++) {
    a = 6.283185307179586 * i / n
    printf "  - {name: M%d, position: [%.6f, %.6f, %.4f], stiffness: [%d, %d, %d]}\n",
      i, 0.5 * cos(a), 0.35 * sin(a), -0.05 + 0.01 * sin(3 * a), 800 + i % 7, 900 + i % 5, 1500 + i % 11
  }
  print "design:"
  print "  variables: [{name: h, set: [\"*.z\"], bounds: [-0.2, 0.1]}]"
  print "  goals:"
  print "    - {band: {modes: all, min_hz: 20, max_hz: 58}}"
  print "    - {separation: {min_ratio: 1.015}}"
}'
}
ring 1000 >ring.yaml
write_sweep() { # FILE SEED CASES
  printf 'base: ring.yaml\naction: modes\nplan: latin_hypercube\nsamples: %s\nseed: %s\nparameters:\n  - {field: body.mass, range: {from: 30, to: 50}}\n  - {field: "*.kz", range: {from: 1000, to: 2500}}\n' "$3" "$2" >"$1"
}
write_sweep kill.yaml 5 3000
n=3000

# The uninterrupted run every resumed one must equal; exit 1: some case
# is unmet (the sweep has both outcomes).
reference() {
  "$bin" sweep kill.yaml --out ref >ref.out 2>ref.err
  st=$?
  [ $st -eq 1 ] || fail "reference run: exit $st, expected 1 (some cases unmet): $(cat ref.err)"
  grep -q ": $n cases: [1-9][0-9]* ok, [1-9][0-9]* unmet, 0 failed" ref.out || fail "reference outcomes: $(cat ref.out)"
}
same_as_ref() { # DIR
  for f in results.csv results.jsonl; do
    cmp -s "ref/$f" "$1/$f" || fail "$1/$f differs from the uninterrupted run's"
  done
}
lines() { # the journal's whole lines
  if [ -f "$1/journal" ]; then wc -l <"$1/journal" | tr -d ' '; else echo 0; fi
}
# A random delay in [lo, hi) seconds, different for every K (seeded by the
# clock, the pid and K; printed, so a failure can be replayed by hand).
delay() { # LO HI K
  awk -v lo="$1" -v hi="$2" -v k="$3" -v s="$$" 'BEGIN { srand(); t = srand(); srand(t + 7919 * s + 104729 * k); printf "%.3f\n", lo + (hi - lo) * rand() }'
}

# Waits (up to 60 s) until DIR's journal holds more than MIN lines or the
# run PID has ended, so a stop lands mid-run however fast the machine is
# (sanitizer builds are slow).
wait_lines() { # DIR MIN PID
  t=0
  while [ "$(lines "$1")" -le "$2" ] && kill -0 "$3" 2>/dev/null && [ $t -lt 1200 ]; do
    sleep 0.05
    t=$((t + 1))
  done
}

case $case in
kill9_resume)
  reference
  # A run that finished before its kill (a fast machine) is started again
  # from scratch with a shorter delay until a kill lands mid-run; after
  # that, every later run resumes the killed one.
  mid=0 hi=0.1
  for k in 1 2 3 4 5 6 7 8; do
    before=$(lines run)
    "$bin" sweep kill.yaml --out run >/dev/null 2>&1 &
    pid=$!
    wait_lines run "$before" "$pid"
    d=$(delay 0 "$hi" "$k")
    sleep "$d"
    kill -KILL "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
    pid=
    l=$(lines run)
    echo "kill $k: $d s after the journal grew past $before lines: $l of $n cases in it"
    if [ "$l" -lt "$n" ]; then
      mid=$((mid + 1))
    elif [ $mid -eq 0 ]; then
      rm -rf run
      hi=$(awk -v h="$hi" 'BEGIN { printf "%.4f", h / 2 }')
    else
      break
    fi
  done
  echo "$mid kills landed mid-run"
  [ $mid -ge 1 ] || fail "no kill landed before the sweep finished (machine too fast?)"
  "$bin" sweep kill.yaml --out run >run.out 2>run.err
  st=$?
  [ $st -eq 1 ] || fail "final run: exit $st: $(cat run.err)"
  same_as_ref run ;;
power_loss_resume)
  reference
  "$bin" sweep kill.yaml --out run >/dev/null 2>&1 &
  pid=$!
  wait_lines run 100 "$pid"
  kill -KILL "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  pid=
  l=$(lines run)
  [ "$l" -gt 1 ] && [ "$l" -lt "$n" ] || fail "the kill left $l of $n lines: cannot simulate a cut line"
  # The power loss: the last line loses its last 5 bytes (its check and
  # newline), as if the disk kept only part of the last write.
  # (A kill that landed inside a write may have left a part line after
  # the l whole ones: the cut is made in the last whole line.)
  size=$(head -n "$l" run/journal | wc -c | tr -d ' ')
  head -c $((size - 5)) run/journal >cut && mv cut run/journal
  [ "$(lines run)" -eq $((l - 1)) ] || fail "the journal was not cut"
  "$bin" sweep kill.yaml --out run >run.out 2>run.err
  st=$?
  [ $st -eq 1 ] || fail "rerun: exit $st: $(cat run.err)"
  grep -q "($((l - 1)) finished by an earlier run)" run.out || fail "the cut line was not dropped: $(cat run.out)"
  same_as_ref run ;;
sigint_resume)
  reference
  "$bin" sweep kill.yaml --out run >run.out 2>run.err &
  pid=$!
  wait_lines run 0 "$pid"
  kill -INT "$pid"
  wait "$pid"
  st=$?
  pid=
  [ $st -eq 130 ] || fail "exit $st after SIGINT, expected 130 (or the sweep finished first)"
  grep -q "^isolayout sweep: interrupted: [0-9]* of $n cases done; run the same command again to continue$" run.err ||
    fail "stderr: $(cat run.err)"
  [ ! -e run/results.csv ] || fail "results.csv written by an interrupted run"
  [ "$(lines run)" -gt 0 ] || fail "nothing journaled before SIGINT"
  "$bin" sweep kill.yaml --out run >run.out 2>run.err
  st=$?
  [ $st -eq 1 ] || fail "rerun: exit $st: $(cat run.err)"
  same_as_ref run
  # SIGTERM stops it the same way.
  rm -rf run
  "$bin" sweep kill.yaml --out run >/dev/null 2>run.err &
  pid=$!
  wait_lines run 0 "$pid"
  kill -TERM "$pid"
  wait "$pid"
  st=$?
  pid=
  [ $st -eq 130 ] || fail "exit $st after SIGTERM, expected 130"
  "$bin" sweep kill.yaml --out run >/dev/null 2>&1
  same_as_ref run ;;
concurrent_refused)
  # A second run on a directory in use is refused at once (exit 2, its
  # files untouched); the first one completes as if alone.  20,000 cases
  # (a few seconds) so that the first is still going.
  write_sweep long.yaml 5 20000
  "$bin" sweep long.yaml --out run >run.out 2>run.err &
  pid=$!
  wait_lines run 0 "$pid"
  kill -0 "$pid" 2>/dev/null || fail "the first run ended before the second started"
  "$bin" sweep long.yaml --out run >two.out 2>two.err
  st=$?
  [ $st -eq 2 ] || fail "second run: exit $st, expected 2: $(cat two.err)"
  grep -q "^isolayout sweep: error: run is in use by another isolayout run" two.err ||
    fail "second run: $(cat two.err)"
  "$bin" sweep long.yaml --out run --restart >two.out 2>two.err
  [ $? -eq 2 ] || fail "--restart cleared a directory in use: $(cat two.err)"
  kill -0 "$pid" 2>/dev/null || fail "the first run ended before the refusals were checked"
  wait "$pid"
  st=$?
  pid=
  [ $st -eq 1 ] || fail "first run: exit $st: $(cat run.err)"
  grep -q "^20000 cases run" run.out || fail "first run: $(cat run.out)"
  [ "$(lines run)" -eq 20000 ] || fail "journal holds $(lines run) lines, expected 20000"
  [ "$(wc -l <run/results.csv | tr -d ' ')" -eq 20001 ] || fail "results.csv is not header + 20000 rows"
  cut -d, -f1 run/results.csv | sed 1d | sort -n | uniq -d | grep -q . && fail "a case appears twice"
  # Once it has ended the directory is free again.
  "$bin" sweep long.yaml --out run >two.out 2>two.err
  [ $? -eq 1 ] || fail "after the first run: $(cat two.err)"
  grep -q "^0 cases run" two.out || fail "the finished run ran cases again: $(cat two.out)" ;;
journal_write_fails)
  # A journal that cannot be written (here: over the file size limit, with
  # SIGXFSZ ignored so write(2) fails with EFBIG) ends the run with exit 3
  # and the reason, and no results file appears.
  reference
  ( trap '' XFSZ; ulimit -f 4; exec "$bin" sweep kill.yaml --out run >run.out 2>run.err )
  st=$?
  [ $st -eq 3 ] || fail "exit $st, expected 3: $(cat run.err)"
  grep -q "^isolayout sweep: error: cannot write run/journal: File too large$" run.err ||
    fail "stderr: $(cat run.err)"
  [ ! -e run/results.csv ] && [ ! -e run/results.jsonl ] || fail "results written without a journal"
  ls -a run | grep -q '\.tmp$' && fail "a temporary file was left: $(ls -a run)"
  [ ! -e run/.lock ] || fail "the lock file was left"
  : ;;
restart)
  reference
  cp -r ref run
  "$bin" sweep kill.yaml --out run >run.out 2>&1
  grep -q "^0 cases run" run.out || fail "a finished run ran cases again: $(cat run.out)"
  # --restart removes exactly what the last run wrote (its manifest): a
  # picture of a parameter the new sweep does not have goes, files that
  # are not the run's stay, whatever their names.
  printf 'base: ring.yaml\naction: modes\nplan: latin_hypercube\nsamples: 50\nseed: 3\nparameters:\n  - {field: body.cg.x, range: {from: -0.01, to: 0.01}}\n' >other.yaml
  "$bin" sweep other.yaml --out run --restart >run.out 2>&1
  [ -f run/scatter_body.cg.x.svg ] || fail "no scatter picture of the other sweep: $(ls run)"
  [ ! -e run/scatter_body.mass.svg ] || fail "--restart left the previous sweep's picture"
  echo '<svg/>' >run/scatter_mine.svg
  echo 'notes' >run/notes.txt
  "$bin" sweep kill.yaml --out run >run.out 2>run.err
  [ $? -eq 2 ] || fail "a directory holding the user's files was taken without --restart"
  grep -q "holds files isolayout did not write" run.err || fail "refusal: $(cat run.err)"
  "$bin" sweep kill.yaml --out run --restart >run.out 2>&1
  grep -q "^$n cases run" run.out || fail "--restart did not run every case: $(cat run.out)"
  [ "$(lines run)" -eq $n ] || fail "the journal holds $(lines run) lines after --restart"
  [ ! -e run/scatter_body.cg.x.svg ] || fail "--restart left another sweep's picture"
  [ -f run/notes.txt ] || fail "--restart removed a file that is not a run's"
  [ -f run/scatter_mine.svg ] || fail "--restart removed the user's picture"
  [ -f run/scatter_body.mass.svg ] || fail "no scatter picture after --restart: $(ls run)"
  same_as_ref run ;;
changed_sweep_refused)
  reference
  cp ref/results.csv ref.saved
  write_sweep kill.yaml 6 3000
  "$bin" sweep kill.yaml --out ref >out 2>err
  st=$?
  [ $st -eq 2 ] || fail "exit $st for a changed sweep, expected 2"
  [ ! -s out ] || fail "stdout not empty: $(cat out)"
  grep -q "^isolayout sweep: error: ref holds the cases of a different sweep (fingerprint [0-9a-f]*, this sweep [0-9a-f]*); run with --restart" err ||
    fail "stderr: $(cat err)"
  write_sweep kill.yaml 5 3000
  "$bin" sweep kill.yaml --out ref >/dev/null 2>&1
  same_as_ref ref
  write_sweep kill.yaml 6 3000
  "$bin" sweep kill.yaml --out ref --restart >/dev/null 2>err
  st=$?
  [ $st -le 1 ] || fail "--restart of a changed sweep: exit $st: $(cat err)"
  cmp -s ref/results.csv ref.saved && fail "--restart kept the old sweep's rows"
  [ "$(lines ref)" -eq $n ] || fail "the restarted journal holds $(lines ref) lines" ;;
check_only)
  "$bin" sweep kill.yaml --check --out chk >out 2>err
  st=$?
  [ $st -eq 0 ] || fail "--check: exit $st: $(cat err)"
  grep -q "^kill.yaml: ok ($n cases; journal and results about [0-9.]* MB)$" out && [ "$(wc -l <out)" -eq 1 ] ||
    fail "--check stdout: $(cat out)"
  [ ! -e chk ] || fail "--check created the output directory"
  printf 'base: ring.yaml\naction: modes\nplan: grid\nparameters:\n  - {field: body.mass, values: [1, 2]}\n  - {field: nosuch.kz, values: [1]}\n' >bad.yaml
  "$bin" sweep bad.yaml --check >out 2>err
  st=$?
  [ $st -eq 2 ] || fail "--check of a bad file: exit $st"
  [ ! -s out ] || fail "--check of a bad file printed on stdout"
  [ "$(wc -l <err)" -eq 1 ] && grep -q '^bad.yaml:6:[0-9]*: error: ' err || fail "stderr: $(cat err)"
  "$bin" sweep bad.yaml --out never >out 2>err
  [ $? -eq 2 ] && [ ! -e never ] || fail "a bad sweep file made an output directory"
  "$bin" sweep kill.yaml --jobs 0 >out 2>err
  [ $? -eq 2 ] && grep -q -- '--jobs needs an integer' err || fail "--jobs 0: $(cat err)" ;;
jobs_identical)
  write_sweep small.yaml 3 1200
  for j in 1 2 4; do
    "$bin" sweep small.yaml --out "j$j" --jobs $j >"j$j.out" 2>&1
    grep -q "on $j thread" "j$j.out" || fail "--jobs $j: $(cat "j$j.out")"
  done
  for f in results.csv results.jsonl summary.md frequencies.svg; do
    cmp -s "j1/$f" "j2/$f" && cmp -s "j1/$f" "j4/$f" || fail "$f differs between --jobs 1, 2 and 4"
  done ;;
baseline)
  write_sweep small.yaml 3 1200
  "$bin" sweep small.yaml --out base >/dev/null 2>&1
  sed 's/min_hz: 20, max_hz: 58/min_hz: 20, max_hz: 45/' ring.yaml >ring2.yaml
  sed 's/ring.yaml/ring2.yaml/' small.yaml >small2.yaml
  "$bin" sweep small2.yaml --out new --baseline base >out 2>err
  st=$?
  [ $st -le 1 ] || fail "exit $st: $(cat err)"
  changed=$(sed -n 's/^baseline base: \([0-9]*\) cases\{0,1\} changed outcome.*/\1/p' out)
  [ -n "$changed" ] && [ "$changed" -gt 0 ] || fail "no changed cases reported: $(cat out)"
  # counted directly: the outcome is the second field of both rows
  direct=$(awk -F, 'NR == FNR { if (FNR > 1) o[$1] = $2; next } FNR > 1 && o[$1] != $2 { c++ } END { print c + 0 }' base/results.csv new/results.csv)
  [ "$changed" -eq "$direct" ] || fail "reported $changed changed cases, the files differ in $direct"
  [ "$(wc -l <new/baseline_changes.csv)" -eq $((changed + 1)) ] || fail "baseline_changes.csv lines"
  grep -q "## Against the baseline" new/summary.md || fail "no baseline section in summary.md"
  "$bin" sweep small2.yaml --out new2 --baseline nowhere >out 2>err
  [ $? -eq 2 ] && [ ! -e new2 ] || fail "a missing baseline was not refused: $(cat err)" ;;
tolerance)
  "$bin" tolerance "$root/results/avionics_box_si/best.yaml" --relative 0.3 --samples 600 --out tol >out 2>err
  st=$?
  [ $st -eq 1 ] || fail "exit $st (at 3 sigma = 30 % some samples fail): $(cat err)"
  grep -q "^yield [0-9.]* %: [0-9]* of 600 cases meet every goal (95 % interval [0-9.]* % - [0-9.]* %)" out || fail "no yield line: $(cat out)"
  grep -q "^worst case: [0-9]*, objective" out || fail "no worst case: $(cat out)"
  for c in "all -r" "all +r" "kx -r" "kx +r" "ky -r" "ky +r" "kz -r" "kz +r"; do
    grep -q "^  $c " out || fail "no corner '$c': $(cat out)"
  done
  grep -q "^## Yield" tol/summary.md || fail "summary.md has no yield"
  "$bin" tolerance "$root/results/avionics_box_si/best.yaml" --relative 0.2 --samples 600 --out tol >out 2>err
  [ $? -eq 2 ] && grep -q "different sweep" err || fail "a changed tolerance was not refused: $(cat err)"
  "$bin" tolerance "$root/results/avionics_box_si/best.yaml" --samples 600 >out 2>err
  [ $? -eq 2 ] && grep -q -- "missing --relative" err || fail "no --relative: $(cat err)" ;;
size_refused_over_limit)
  # A sweep of 10^8 cases (some 155 GB of journal and results) is refused
  # by --check and by a run, before anything is written: exit 2 with the
  # estimate and the ways on.  --yes lets it through (tried with --check
  # only).  So is a tolerance study of 140,000 isolators at the default
  # 1000 samples (some 44 GB: a row of 420,000 stiffnesses per case).
  sed 's/^samples: 3000$/samples: 100000000/; s/latin_hypercube/monte_carlo/' kill.yaml >huge.yaml
  for args in "--check" "--out big"; do
    # shellcheck disable=SC2086
    "$bin" sweep huge.yaml $args >out 2>err
    st=$?
    [ $st -eq 2 ] || fail "sweep huge.yaml $args: exit $st, expected 2: $(cat err)"
    [ ! -s out ] || fail "sweep huge.yaml $args: stdout: $(cat out)"
    [ "$(wc -l <err)" -eq 1 ] &&
      grep -q "^isolayout sweep: error: huge.yaml: 100000000 cases would write about [0-9.]* GB ([0-9.]* GB journal, [0-9.]* GB results.csv, [0-9.]* GB results.jsonl), over the 10 GB limit; run it with --yes to write it all the same (or set the limit with --max-bytes SIZE), or make it smaller (fewer samples" err ||
      fail "sweep huge.yaml $args: stderr: $(cat err)"
  done
  [ ! -e big ] || fail "a refused run made its directory"
  "$bin" sweep huge.yaml --check --yes >out 2>err || fail "--check --yes: $(cat err)"
  grep -q "^huge.yaml: ok (100000000 cases; journal and results about 1[0-9][0-9] GB)$" out ||
    fail "--check --yes: $(cat out)"
  ring 140000 >big_ring.yaml
  "$bin" tolerance big_ring.yaml --relative 0.1 --out tol >out 2>err
  st=$?
  [ $st -eq 2 ] || fail "tolerance of 140000 isolators: exit $st, expected 2: $(cat err)"
  grep -q "^isolayout tolerance: error: big_ring.yaml: 1000 cases would write about 4[0-9.]* GB (.*), over the 10 GB limit; run it with --yes .* (fewer --samples)$" err ||
    fail "tolerance of 140000 isolators: $(cat err)"
  [ ! -e tol ] || fail "a refused tolerance study made its directory" ;;
size_outputs_shrink)
  # Under a limit of 3 MB (--max-bytes) the 3000-case sweep (about 4.6 MB)
  # is refused, the same sweep with outputs: [frequencies_hz] fits and
  # runs (writing less than the limit and about what was announced), and
  # --yes runs the whole one.
  "$bin" sweep kill.yaml --max-bytes 3M --out full >out 2>err
  st=$?
  [ $st -eq 2 ] && grep -q "over the 3 MB limit" err || fail "over --max-bytes 3M: exit $st: $(cat err)"
  [ ! -e full ] || fail "a refused run made its directory"
  cat kill.yaml >few.yaml
  echo 'outputs: [frequencies_hz]' >>few.yaml
  "$bin" sweep few.yaml --max-bytes 3M --out few >out 2>err
  st=$?
  [ $st -le 1 ] || fail "outputs: [frequencies_hz] under --max-bytes 3M: exit $st: $(cat err)"
  grep -q "^isolayout sweep: few.yaml: $n cases; journal and results about [0-9.]* MB ([0-9.]* MB journal, [0-9.]* kB results.csv, [0-9.]* kB results.jsonl)$" err ||
    fail "no estimate at the start: $(cat err)"
  said=$(sed -n 's/^isolayout sweep: few.yaml: [0-9]* cases; journal and results about \([0-9.]*\) MB.*/\1/p' err)
  wrote=$(cat few/journal few/results.csv few/results.jsonl | wc -c | tr -d ' ')
  [ "$wrote" -le 3000000 ] || fail "wrote $wrote bytes, over the 3 MB limit"
  awk -v s="$said" -v w="$wrote" 'BEGIN { r = s * 1e6 / w; exit !(r > 0.9 && r < 1.1) }' ||
    fail "announced about $said MB, wrote $wrote bytes"
  "$bin" sweep kill.yaml --max-bytes 3M --yes --out full >out 2>err
  st=$?
  [ $st -eq 1 ] || fail "--yes: exit $st: $(cat err)"
  [ "$(lines full)" -eq $n ] || fail "--yes: the journal holds $(lines full) lines"
  "$bin" sweep kill.yaml --max-bytes lots >out 2>err
  [ $? -eq 2 ] && grep -q -- "--max-bytes needs a size" err || fail "--max-bytes lots: $(cat err)" ;;
tolerance_errors_positioned)
  # Every error of `isolayout tolerance` names a place: an argument out of
  # range is a usage error, a problem file's error its FILE:LINE:COL (1:1
  # for a file that cannot be read); never FILE:0:0.  A path is a path,
  # whatever bytes it holds.
  best=$root/results/avionics_box_si/best.yaml
  "$bin" tolerance "$best" --relative 0.1 --samples 200000000 --out t >out 2>err
  st=$?
  [ $st -eq 2 ] || fail "--samples 2e8: exit $st: $(cat err)"
  grep -q ':0:0:' err && fail "a 0:0 position: $(cat err)"
  grep -q '^isolayout tolerance: error: --samples needs an integer in \[1, 10^8\]$' err ||
    fail "--samples 2e8: $(cat err)"
  printf 'units: SI\nbody: {mass: 1, inertia: {Jx: 1, Jy: 1, Jz: 1}, cg: [0, 0, 0]}\nisolators: []\n' >bad.yaml
  "$bin" tolerance bad.yaml --relative 0.1 --out t >out 2>err
  st=$?
  [ $st -eq 2 ] && grep -q '^bad.yaml:3:12: error: ' err || fail "bad.yaml: exit $st: $(cat err)"
  "$bin" tolerance nosuch.yaml --relative 0.1 --out t >out 2>err
  st=$?
  [ $st -eq 2 ] && grep -q '^nosuch.yaml:1:1: error: cannot open the file' err || fail "nosuch.yaml: exit $st: $(cat err)"
  [ ! -e t ] || fail "a refused study made its directory"
  odd=$(printf 'odd\377"q\\name.yaml')
  cp "$best" "$odd"
  "$bin" tolerance "$odd" --relative 0.1 --samples 50 --out t >out 2>err
  st=$?
  [ $st -le 1 ] || fail "a path with a 0xff byte, a quote and a backslash: exit $st: $(cat err)"
  grep -q "^yield [0-9.]* %: [0-9]* of 50 cases" out || fail "no yield: $(cat out)" ;;
baseline_bad_refused)
  # --baseline must name a sweep's results: a missing one, a results.csv
  # that is not a sweep's (its header, a row cut short) or that cannot be
  # read is refused before the run (exit 2, no output directory).  A
  # baseline of another sweep is compared, with a warning on stderr and in
  # summary.md; one of the same sweep without.
  write_sweep small.yaml 3 1200
  "$bin" sweep small.yaml --out base >/dev/null 2>&1
  mkdir hdr cut isdir
  echo 'name,value' >hdr/results.csv
  head -c 3000 base/results.csv >cut/results.csv
  mkdir isdir/results.csv
  for b in nowhere hdr cut isdir; do
    case $b in
    nowhere) want="no results.csv in nowhere" ;;
    hdr) want="hdr/results.csv is not a sweep's results (header)" ;;
    cut) want="cut/results.csv: row [0-9]* does not match the header" ;;
    isdir) want="cannot read isdir/results.csv: Is a directory" ;;
    esac
    "$bin" sweep small.yaml --out new --baseline $b >out 2>err
    st=$?
    [ $st -eq 2 ] || fail "--baseline $b: exit $st, expected 2: $(cat err)"
    grep -q "^isolayout sweep: error: --baseline $b: $want" err || fail "--baseline $b: $(cat err)"
    [ ! -e new ] || fail "--baseline $b: the run went ahead"
    "$bin" tolerance "$root/results/avionics_box_si/best.yaml" --relative 0.1 --samples 50 --out tnew --baseline $b >out 2>err
    st=$?
    [ $st -eq 2 ] && [ ! -e tnew ] || fail "tolerance --baseline $b: exit $st: $(cat err)"
  done
  write_sweep other.yaml 4 1200
  "$bin" sweep other.yaml --out other --baseline base >out 2>err
  st=$?
  [ $st -le 1 ] || fail "--baseline of another sweep: exit $st: $(cat err)"
  grep -q "^isolayout sweep: warning: --baseline base was made by a different sweep (sweep.id fingerprint [0-9a-f]*, 1200 cases; this sweep [0-9a-f]*, 1200 cases" err ||
    fail "no warning for another sweep's baseline: $(cat err)"
  grep -q '^\*\*Warning:\*\* base was made by a different sweep' other/summary.md || fail "summary.md has no warning"
  grep -q "^baseline base: [0-9]* cases\{0,1\} changed outcome" out || fail "not compared: $(cat out)"
  "$bin" sweep small.yaml --out same --baseline base >out 2>err
  [ $? -le 1 ] || fail "--baseline of the same sweep: $(cat err)"
  grep -q 'warning' err && fail "a warning for the same sweep: $(cat err)"
  grep -q 'Warning' same/summary.md && fail "summary.md warns for the same sweep"
  : ;;
results_write_fails)
  # The results written from the journal (a resumed run) cannot be written
  # (over the file size limit, SIGXFSZ ignored: EFBIG, as a full disk gives
  # ENOSPC): exit 3 with the file and the system's reason, not "input/output
  # error"; no results file or temporary file is left.
  reference
  cp -r ref run
  rm run/results.csv run/results.jsonl
  ( trap '' XFSZ; ulimit -f 100; exec "$bin" sweep kill.yaml --out run >run.out 2>run.err )
  st=$?
  [ $st -eq 3 ] || fail "exit $st, expected 3: $(cat run.err)"
  grep -q "^isolayout sweep: error: cannot write run/results.csv: File too large$" run.err ||
    fail "stderr: $(cat run.err)"
  [ ! -e run/results.csv ] && [ ! -e run/results.jsonl ] || fail "a results file was left"
  ls -a run | grep -q '\.tmp$' && fail "a temporary file was left: $(ls -a run)"
  [ ! -e run/.lock ] || fail "the lock file was left"
  "$bin" sweep kill.yaml --out run >run.out 2>run.err
  [ $? -eq 1 ] || fail "the run after: $(cat run.err)"
  same_as_ref run ;;
*)
  fail "unknown case $case" ;;
esac
echo "PASS $case"
exit 0
