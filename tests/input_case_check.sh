# input_case_check.sh - sourced by run_input_case.sh and
# run_sweep_input_case.sh: what every CLI run on a bad input must do.
#
# check_bad_input_run RC LABEL checks the run that just ended with status
# RC, its output in $tmp/stdout and $tmp/stderr.  It must
#   - exit with status exactly 2 (not a crash: a status over 128 is a signal),
#   - have finished within $limit seconds (timeout's 124 or 137: a hang),
#   - print nothing on stdout,
#   - print exactly one line on stderr starting with $want_prefix
#     ("FILE:LINE:COL: error: ") whose message contains $want_msg,
#   - leave the current directory as `ls -A` saw it in $before.
# Each miss goes to the caller's fail(); returns 1 after a hang (the other
# checks then mean nothing), else 0.
check_bad_input_run() {
  rc=$1
  echo "== $2: exit status $rc; stderr:"
  head -c 2000 "$tmp/stderr"
  if [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then
    fail "no answer within $limit s (hang; killed by timeout)"
    return 1
  fi
  if [ "$rc" -gt 128 ]; then
    fail "crashed: exit status $rc (signal $((rc - 128)))"
  elif [ "$rc" -ne 2 ]; then
    fail "exit status $rc, expected 2"
  fi
  if [ -s "$tmp/stdout" ]; then
    fail "stdout is not empty:"
    head -c 2000 "$tmp/stdout" >&2
  fi
  nlines=$(awk 'END { print NR }' "$tmp/stderr")
  first=$(head -n 1 "$tmp/stderr")
  if [ "$nlines" -ne 1 ]; then
    fail "stderr has $nlines lines, expected exactly one diagnostic line"
  fi
  case $first in
    "$want_prefix"*) ;;
    *) fail "stderr's first line does not start with '$want_prefix': '$first'" ;;
  esac
  case ${first#*: error: } in
    *"$want_msg"*) ;;
    *) fail "the message does not contain '$want_msg': '$first'" ;;
  esac
  after=$(ls -A)
  if [ "$after" != "$before" ]; then
    fail "the directory changed: before '$before', after '$after'"
  fi
  return 0
}
