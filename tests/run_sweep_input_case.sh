#!/bin/sh
# run_sweep_input_case.sh CHECKER CLI INPUTS_DIR FILE - one bad sweep file
# (tests/sweep_inputs.cmake).
#
# Looks FILE up in INPUTS_DIR/expected.txt ("FILE[@REPORTED] LINE COL
# MESSAGE-SUBSTRING"; REPORTED, when given, is the file the diagnostic
# names: the base problem for an error inside it) and, from INPUTS_DIR
# (base paths in the sweep files are relative to it):
#   1. runs `CHECKER --input INPUTS_DIR FILE` (test_sweep_plan: iso_sweep_load
#      must fail with that file, line, column and message);
#   2. runs `CLI sweep FILE --check`, which must
#        - exit with status exactly 2 (not a crash: over 128 is a signal),
#        - finish within ISO_CASE_TIMEOUT seconds (default 14),
#        - print nothing on stdout,
#        - print exactly one line on stderr, "REPORTED:LINE:COL: error:
#          MESSAGE", with MESSAGE containing MESSAGE-SUBSTRING,
#        - create no file in INPUTS_DIR.
#      A CLI without the sweep command (it answers "unknown command
#      'sweep'") skips this step with a note.
# POSIX sh and coreutils only.  Exit status 0 when every check passes.
set -u

if [ $# -ne 4 ]; then
  echo "usage: $0 CHECKER CLI INPUTS_DIR FILE" >&2
  exit 2
fi
checker=$1
cli=$2
dir=$3
file=$4
limit=${ISO_CASE_TIMEOUT:-14}

case $checker in /*) ;; *) checker=$(pwd)/$checker ;; esac
case $cli in /*) ;; *) cli=$(pwd)/$cli ;; esac
case $dir in /*) ;; *) dir=$(pwd)/$dir ;; esac

manifest=$dir/expected.txt
entry=$(awk -v f="$file" 'substr($0, 1, 1) != "#" { n = $1; sub(/@.*/, "", n); if (n == f) { print; exit } }' "$manifest")
if [ -z "$entry" ]; then
  echo "FAIL: no line for '$file' in $manifest" >&2
  exit 1
fi
name=$(printf '%s\n' "$entry" | awk '{ print $1 }')
reported=$file
case $name in *@*) reported=${name#*@} ;; esac
want_line=$(printf '%s\n' "$entry" | awk '{ print $2 }')
want_col=$(printf '%s\n' "$entry" | awk '{ print $3 }')
want_msg=$(printf '%s\n' "$entry" | sed 's/^[^ ]* [^ ]* [^ ]* //')
want_prefix="$reported:$want_line:$want_col: error: "

tmp=$(mktemp -d "${TMPDIR:-/tmp}/isolayout-sweep-input.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
trap 'exit 1' HUP INT TERM
cd "$dir" || exit 1

failures=0
fail() {
  echo "FAIL [$step $file]: $*" >&2
  failures=$((failures + 1))
}

step=library
timeout -k 5 "$limit" "$checker" --input "$dir" "$file"
rc=$?
if [ "$rc" -ne 0 ]; then
  fail "test_sweep_plan --input: exit status $rc"
fi

step=cli
before=$(ls -A)
timeout -k 5 "$limit" "$cli" sweep "$file" --check >"$tmp/stdout" 2>"$tmp/stderr" </dev/null
rc=$?
if grep -q "unknown command 'sweep'" "$tmp/stderr"; then
  echo "note: $cli has no sweep command yet; only the library was checked"
else
  echo "== isolayout sweep $file --check: exit status $rc; stderr:"
  head -c 2000 "$tmp/stderr"
  if [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then
    fail "no answer within $limit s (hang; killed by timeout)"
  elif [ "$rc" -gt 128 ]; then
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
    fail "the inputs directory changed: before '$before', after '$after'"
  fi
fi

if [ "$failures" -ne 0 ]; then
  echo "$file: $failures failed check(s)" >&2
  exit 1
fi
echo "$file: ok"
exit 0
