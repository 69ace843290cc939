#!/bin/sh
# sweep_mpi.sh BIN ROOT MPIEXEC REFDIR CASE - `isolayout sweep` under MPI
# (tests/sweep_mpi.cmake; docs/mpi.md).  Every run's results.csv and
# results.jsonl must equal, byte for byte, the threaded run's in REFDIR
# (written by CASE reference), whatever the number of ranks and however
# the run was interrupted and resumed.
set -u
bin=$1 root=$2 mpiexec=$3 ref=$4 case=$5

# Open MPI refuses root without these (CI and chroots run as root) and
# needs --oversubscribe for more ranks than cores.
if [ "$(id -u)" -eq 0 ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
over=
"$mpiexec" --version 2>/dev/null | grep -qi 'open mpi\|openrte' && over=--oversubscribe

tmp=$(mktemp -d) || exit 1
pids=
cleanup() {
  # shellcheck disable=SC2086
  [ -n "$pids" ] && kill -KILL $pids 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT
fail=0
bad() { echo "FAIL: $*"; fail=1; }

# The sweeps.  small: a modes tolerance study; grid: a modes grid; big: a
# modes study long enough to kill mid-run; slow: a response study (about
# 3 ms a case) long enough to signal mid-run.
write_sweeps() { # DIR
  cat > "$1/small.yaml" <<EOF
base: $root/problems/seed_band_study.yaml
action: modes
plan: monte_carlo
samples: 2000
seed: 11
parameters:
  - {field: body.mass, tolerance: {relative: 0.1, distribution: normal}}
  - {field: "*.k*", tolerance: {relative: 0.15, distribution: normal}}
EOF
  cat > "$1/grid.yaml" <<EOF
base: $root/problems/seed_band_study.yaml
action: modes
plan: grid
parameters:
  - {field: body.mass, values: [20, 30, 40, 50]}
  - {field: "*.kz", range: {from: 500, to: 5000, count: 40, scale: log}}
  - {field: "*.kx", range: {from: 800, to: 2000, count: 9}}
EOF
  cat > "$1/big.yaml" <<EOF
base: $root/problems/seed_band_study.yaml
action: modes
plan: monte_carlo
samples: 30000
seed: 3
parameters:
  - {field: "*.kz", tolerance: {relative: 0.2, distribution: uniform}}
EOF
  cat > "$1/slow.yaml" <<EOF
base: $root/problems/avionics_environments.yaml
action: response
plan: monte_carlo
samples: 2000
seed: 5
parameters:
  - {field: "*.k*", tolerance: {relative: 0.1, distribution: normal}}
EOF
}

mpi() { # NP ARGS... : isolayout under mpiexec with NP ranks
  n=$1
  shift
  # shellcheck disable=SC2086
  "$mpiexec" $over -n "$n" "$bin" "$@"
}

same() { # NAME DIR: DIR's results equal the reference's
  for f in results.csv results.jsonl; do
    if [ ! -f "$2/$f" ]; then
      bad "$2/$f missing"
    elif ! cmp -s "$ref/$1/$f" "$2/$f"; then
      bad "$2/$f differs from the threaded run's: $(cmp "$ref/$1/$f" "$2/$f" 2>&1)"
    fi
  done
}

# The processes under PID (mpiexec's ranks and any daemons).
descendants() {
  kids=$(awk -v p="$1" '$4 == p { print $1 }' /proc/[0-9]*/stat 2>/dev/null)
  for k in $kids; do
    echo "$k"
    descendants "$k"
  done
}

gone() { # PIDS: wait until none runs (zombies count as gone)
  for p in "$@"; do
    t=0
    while [ -e "/proc/$p" ] && ! awk '$3 == "Z" { z = 1 } END { exit !z }' "/proc/$p/stat" 2>/dev/null; do
      sleep 0.05
      t=$((t + 1))
      [ $t -gt 400 ] && { bad "process $p still runs 20 s after SIGKILL"; return; }
    done
  done
}

lines() { # FILE: its line count, 0 when missing
  if [ -f "$1" ]; then wc -l < "$1" | tr -d ' '; else echo 0; fi
}

wait_lines() { # FILE N PID: until FILE has N lines (or PID ended)
  t=0
  while [ "$(lines "$1")" -lt "$2" ] && kill -0 "$3" 2>/dev/null; do
    sleep 0.02
    t=$((t + 1))
    [ $t -gt 3000 ] && break
  done
}

# Starts `isolayout sweep SWEEP --out DIR` on NP ranks in the background;
# run_pid is mpiexec's.
start() { # NP SWEEP DIR
  # shellcheck disable=SC2086
  (exec "$mpiexec" $over -n "$1" "$bin" sweep "$tmp/$2.yaml" --out "$3" > "$3.out" 2> "$3.err") &
  run_pid=$!
  pids=$run_pid
}

case $case in
reference)
  # The threaded runs every other case compares with (a CTest fixture).
  rm -rf "$ref" && mkdir -p "$ref" || exit 1
  write_sweeps "$ref"
  for s in small grid big; do
    "$bin" sweep "$ref/$s.yaml" --out "$ref/$s" --jobs 1 > "$ref/$s.out" 2> "$ref/$s.err"
    echo $? > "$ref/$s.status"
  done
  # slow: threads do not change the files (the threaded runner's tests).
  "$bin" sweep "$ref/slow.yaml" --out "$ref/slow" --jobs 2 > "$ref/slow.out" 2> "$ref/slow.err"
  echo $? > "$ref/slow.status"
  for s in small grid big slow; do
    [ -s "$ref/$s/results.csv" ] || { bad "the threaded run of $s wrote no results.csv"; cat "$ref/$s.err"; }
    [ "$(cat "$ref/$s.status")" -le 1 ] || bad "the threaded run of $s exited $(cat "$ref/$s.status")"
  done
  echo "references: $(for s in small grid big slow; do printf '%s %s cases  ' $s $(($(lines "$ref/$s/results.csv") - 1)); done)"
  ;;

np1 | np2 | np3 | np4 | grid_np3)
  sweep=small
  n=${case#np}
  [ "$case" = grid_np3 ] && sweep=grid n=3
  write_sweeps "$tmp"
  mpi "$n" sweep "$tmp/$sweep.yaml" --out "$tmp/out" > "$tmp/stdout" 2> "$tmp/stderr"
  st=$?
  want=$(cat "$ref/$sweep.status")
  [ $st -eq "$want" ] || bad "exit status $st, the threaded run's $want"
  same $sweep "$tmp/out"
  cmp -s "$ref/$sweep/summary.md" "$tmp/out/summary.md" || bad "summary.md differs from the threaded run's"
  # The same counts line as the threaded command.
  [ "$(sed -n 1p "$tmp/stdout" | sed 's|^.*: \([0-9]* cases:\)|\1|')" = \
    "$(sed -n 1p "$ref/$sweep.out" | sed 's|^.*: \([0-9]* cases:\)|\1|')" ] ||
    bad "first line '$(sed -n 1p "$tmp/stdout")' vs the threaded '$(sed -n 1p "$ref/$sweep.out")'"
  if [ "$n" -gt 1 ]; then
    grep -q "on $n MPI ranks" "$tmp/stdout" || bad "stdout does not say it ran on $n MPI ranks (is cmd_sweep calling iso_cli_sweep_mpi?)"
    [ "$(grep -c 'cases run in' "$tmp/stdout")" -eq 1 ] || bad "the summary was printed $(grep -c 'cases run in' "$tmp/stdout") times (only rank 0 prints)"
  else
    grep -q "on 1 thread\|threads" "$tmp/stdout" || bad "one rank should run the threaded runner"
  fi
  [ $fail -eq 0 ] && echo "$n rank(s): $(tail -1 "$tmp/stdout")"
  ;;

resume_after_kill)
  # SIGKILL mpiexec and every rank mid-run (a node lost), then resume on a
  # different number of ranks.
  write_sweeps "$tmp"
  start 3 big "$tmp/out"
  wait_lines "$tmp/out/journal" 1500 $run_pid
  all="$run_pid $(descendants $run_pid)"
  # shellcheck disable=SC2086
  kill -KILL $all 2>/dev/null
  wait $run_pid 2>/dev/null
  # shellcheck disable=SC2086
  gone $all
  pids=
  done_before=$(lines "$tmp/out/journal")
  [ -f "$tmp/out/results.csv" ] && bad "the run finished before the kill: make big.yaml longer"
  [ "$done_before" -gt 0 ] || bad "nothing in the journal before the kill"
  mpi 2 sweep "$tmp/big.yaml" --out "$tmp/out" > "$tmp/stdout" 2> "$tmp/stderr"
  st=$?
  [ $st -eq "$(cat "$ref/big.status")" ] || { bad "resumed run exited $st"; cat "$tmp/stderr"; }
  grep -q "finished by an earlier run" "$tmp/stdout" || bad "the second run did not resume: $(tail -1 "$tmp/stdout")"
  same big "$tmp/out"
  [ $fail -eq 0 ] && echo "killed after $done_before of 30000 cases; resumed on 2 ranks: $(tail -1 "$tmp/stdout")"
  ;;

sigterm_every_rank)
  # As Slurm does at the time limit or on scancel: SIGTERM to every rank.
  write_sweeps "$tmp"
  start 3 slow "$tmp/out"
  wait_lines "$tmp/out/journal" 1 $run_pid
  ranks=$(descendants $run_pid)
  # shellcheck disable=SC2086
  kill -TERM $ranks
  wait $run_pid
  st=$?
  pids=
  [ $st -eq 130 ] || bad "exit status $st after SIGTERM, expected 130 (interrupted)"
  [ "$(grep -c 'interrupted' "$tmp/out.err")" -eq 1 ] || bad "stderr should say 'interrupted' once (rank 0): $(cat "$tmp/out.err")"
  [ -f "$tmp/out/results.csv" ] && bad "results.csv written by an interrupted run"
  done_before=$(lines "$tmp/out/journal")
  [ "$done_before" -gt 0 ] && [ "$done_before" -lt 2000 ] || bad "journal has $done_before lines"
  mpi 4 sweep "$tmp/slow.yaml" --out "$tmp/out" > "$tmp/stdout" 2> "$tmp/stderr"
  st=$?
  [ $st -eq "$(cat "$ref/slow.status")" ] || { bad "resumed run exited $st"; cat "$tmp/stderr"; }
  same slow "$tmp/out"
  [ $fail -eq 0 ] && echo "stopped after $done_before of 2000 cases; resumed on 4 ranks: $(tail -1 "$tmp/stdout")"
  ;;

sigterm_optimize)
  # SIGTERM while the ranks are in the middle of long optimize cases
  # (about 4 s each: the avionics box with a 900,000-evaluation budget it
  # spends whole, its grommets too soft): the cases in progress are cut
  # short and not recorded, so the ranks exit at once (under 2.5 s), and the
  # resumed run's files equal the threaded run's.
  sed 's/max_evaluations: 20000,/max_evaluations: 900000,/' "$root/problems/avionics_box_si.yaml" > "$tmp/box.yaml"
  grep -q 'max_evaluations: 900000,' "$tmp/box.yaml" || { bad "no budget to raise in avionics_box_si.yaml"; exit 1; }
  printf 'base: box.yaml\naction: optimize\nplan: monte_carlo\nsamples: 4\nseed: 5\nparameters:\n  - {field: design.kz.hi, range: {from: 40000, to: 60000}}\n' > "$tmp/opt.yaml"
  "$bin" sweep "$tmp/opt.yaml" --out "$tmp/threads" --jobs 2 > "$tmp/threads.out" 2>&1
  want=$?
  (exec "$mpiexec" $over -n 3 "$bin" sweep "$tmp/opt.yaml" --out "$tmp/out" > "$tmp/out.out" 2> "$tmp/out.err") &
  run_pid=$!
  pids=$run_pid
  wait_lines "$tmp/out/journal" 1 $run_pid
  ranks=$(descendants $run_pid)
  t0=$(cut -d' ' -f1 /proc/uptime)
  # shellcheck disable=SC2086
  kill -TERM $ranks
  wait $run_pid
  st=$?
  took=$(awk -v a="$t0" -v b="$(cut -d' ' -f1 /proc/uptime)" 'BEGIN { printf "%.2f", b - a }')
  pids=
  [ $st -eq 130 ] || bad "exit status $st after SIGTERM, expected 130: $(cat "$tmp/out.err")"
  awk -v t="$took" 'BEGIN { exit !(t < 2.5) }' ||
    bad "the ranks took $took s to stop: the cases in progress were not cut short"
  done_before=$(lines "$tmp/out/journal")
  [ "$done_before" -ge 1 ] && [ "$done_before" -lt 4 ] || bad "journal has $done_before lines"
  grep -q interrupted "$tmp/out/journal" && bad "a case cut short was journaled"
  mpi 3 sweep "$tmp/opt.yaml" --out "$tmp/out" > "$tmp/stdout" 2> "$tmp/stderr"
  st=$?
  [ $st -eq $want ] || { bad "resumed run exited $st, the threaded run $want"; cat "$tmp/stderr"; }
  for f in results.csv results.jsonl; do
    cmp -s "$tmp/threads/$f" "$tmp/out/$f" || bad "$f differs from the threaded run's"
  done
  [ $fail -eq 0 ] && echo "stopped in $took s after $done_before of 4 cases; resumed: $(tail -1 "$tmp/stdout")"
  ;;

sigint_mpiexec)
  # Ctrl-C on mpirun: Open MPI sends the ranks SIGCONT, SIGTERM a second
  # later, then SIGKILL.  Whichever ends them, the journal resumes.
  write_sweeps "$tmp"
  start 2 slow "$tmp/out"
  wait_lines "$tmp/out/journal" 1 $run_pid
  all="$run_pid $(descendants $run_pid)"
  kill -INT $run_pid
  wait $run_pid
  st=$?
  # shellcheck disable=SC2086
  gone $all
  pids=
  [ $st -ne 0 ] || bad "exit status 0 after SIGINT"
  [ -f "$tmp/out/results.csv" ] && bad "the run finished before the signal took effect: make slow.yaml longer"
  done_before=$(lines "$tmp/out/journal")
  mpi 3 sweep "$tmp/slow.yaml" --out "$tmp/out" > "$tmp/stdout" 2> "$tmp/stderr"
  st=$?
  [ $st -eq "$(cat "$ref/slow.status")" ] || { bad "resumed run exited $st"; cat "$tmp/stderr"; }
  same slow "$tmp/out"
  [ $fail -eq 0 ] && echo "stopped after $done_before of 2000 cases; resumed on 3 ranks: $(tail -1 "$tmp/stdout")"
  ;;

other_sweep_refused)
  # A directory holding another sweep is refused (one message, exit 2) and
  # left as it was; --restart clears it.
  write_sweeps "$tmp"
  cp -r "$ref/grid" "$tmp/out"
  mpi 3 sweep "$tmp/small.yaml" --out "$tmp/out" > "$tmp/stdout" 2> "$tmp/stderr"
  st=$?
  [ $st -eq 2 ] || bad "exit status $st, expected 2"
  [ "$(grep -c 'different sweep' "$tmp/stderr")" -eq 1 ] || bad "expected one 'different sweep' error: $(cat "$tmp/stderr")"
  [ -s "$tmp/stdout" ] && bad "stdout not empty: $(cat "$tmp/stdout")"
  same grid "$tmp/out"
  mpi 3 sweep "$tmp/small.yaml" --out "$tmp/out" --restart > "$tmp/stdout" 2> "$tmp/stderr"
  st=$?
  [ $st -eq "$(cat "$ref/small.status")" ] || bad "--restart run exited $st: $(cat "$tmp/stderr")"
  same small "$tmp/out"
  ;;

ranks_differ_refused)
  # Ranks that read different sweep files (MPMD launch: 2 ranks one file,
  # the third another) are refused before anything is written.
  write_sweeps "$tmp"
  sed 's/seed: 11/seed: 12/' "$tmp/small.yaml" > "$tmp/other.yaml"
  # shellcheck disable=SC2086
  "$mpiexec" $over -n 2 "$bin" sweep "$tmp/small.yaml" --out "$tmp/out" : \
    -n 1 "$bin" sweep "$tmp/other.yaml" --out "$tmp/out" > "$tmp/stdout" 2> "$tmp/stderr"
  st=$?
  [ $st -eq 2 ] || bad "exit status $st, expected 2"
  [ "$(grep -c 'MPI rank 2 loaded a different sweep' "$tmp/stderr")" -eq 1 ] ||
    bad "expected one 'MPI rank 2 loaded a different sweep' error: $(cat "$tmp/stderr")"
  [ -e "$tmp/out" ] && bad "an output directory was created: $(ls "$tmp/out")"
  ;;

bad_file_one_message)
  # A sweep file with an error: its diagnostic once (rank 0), exit 2.
  printf 'base: %s/problems/seed_band_study.yaml\naction: modes\nplan: grid\nparameters:\n  - {field: body.nothing, values: [1, 2]}\n' \
    "$root" > "$tmp/bad.yaml"
  mpi 3 sweep "$tmp/bad.yaml" --out "$tmp/out" > "$tmp/stdout" 2> "$tmp/stderr"
  st=$?
  [ $st -eq 2 ] || bad "exit status $st, expected 2"
  [ "$(grep -c 'bad.yaml:[0-9]*:[0-9]*: error' "$tmp/stderr")" -eq 1 ] ||
    bad "expected one FILE:LINE:COL diagnostic: $(cat "$tmp/stderr")"
  [ -e "$tmp/out" ] && bad "an output directory was created for a bad sweep file"
  ;;

*)
  echo "unknown case $case"
  exit 2
  ;;
esac
exit $fail
