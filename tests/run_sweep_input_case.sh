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
#        - create no file in INPUTS_DIR
#      (tests/input_case_check.sh checks a run).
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
. "$(dirname "$0")/input_case_check.sh"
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
check_bad_input_run $? "isolayout sweep $file --check"

if [ "$failures" -ne 0 ]; then
  echo "$file: $failures failed check(s)" >&2
  exit 1
fi
echo "$file: ok"
exit 0
