#!/bin/sh
# run_input_case.sh CLI INPUTS_DIR FILE - one bad-input case (tests/inputs.cmake).
#
# Looks FILE up in INPUTS_DIR/expected.txt ("FILE LINE COL MESSAGE-SUBSTRING"),
# puts the input into a fresh empty directory (a copy of INPUTS_DIR/FILE, or
# what `sh INPUTS_DIR/FILE.gen FILE` makes there), and runs both
#   CLI check FILE   and   CLI modes FILE
# from that directory.  Each must:
#   - exit with status exactly 2 (not a crash: a status over 128 is a signal),
#   - finish within ISO_CASE_TIMEOUT seconds (default 14; a hang fails),
#   - print nothing on stdout,
#   - print exactly one line on stderr, "FILE:LINE:COL: error: MESSAGE", with
#     MESSAGE containing MESSAGE-SUBSTRING,
#   - leave the directory as it found it (create no file)
# (tests/input_case_check.sh checks a run).
# POSIX sh and coreutils only.  Exit status 0 when every check passes.
set -u

if [ $# -ne 3 ]; then
  echo "usage: $0 CLI INPUTS_DIR FILE" >&2
  exit 2
fi
cli=$1
dir=$2
file=$3
limit=${ISO_CASE_TIMEOUT:-14}

case $cli in /*) ;; *) cli=$(pwd)/$cli ;; esac
. "$(dirname "$0")/input_case_check.sh"
case $dir in /*) ;; *) dir=$(pwd)/$dir ;; esac

manifest=$dir/expected.txt
entry=$(awk -v f="$file" '$1 == f && substr($0, 1, 1) != "#" { print; exit }' "$manifest")
if [ -z "$entry" ]; then
  echo "FAIL: no line for '$file' in $manifest" >&2
  exit 1
fi
want_line=$(printf '%s\n' "$entry" | awk '{ print $2 }')
want_col=$(printf '%s\n' "$entry" | awk '{ print $3 }')
want_msg=$(printf '%s\n' "$entry" | sed 's/^[^ ]* [^ ]* [^ ]* //')
want_prefix="$file:$want_line:$want_col: error: "

tmp=$(mktemp -d "${TMPDIR:-/tmp}/isolayout-input.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
trap 'exit 1' HUP INT TERM
mkdir "$tmp/work" || exit 1
cd "$tmp/work" || exit 1

if [ -f "$dir/$file" ]; then
  cp "$dir/$file" "./$file" || exit 1
elif [ -f "$dir/$file.gen" ]; then
  if ! sh "$dir/$file.gen" "$file"; then
    echo "FAIL: generator $dir/$file.gen failed" >&2
    exit 1
  fi
else
  echo "FAIL: neither $dir/$file nor $dir/$file.gen exists" >&2
  exit 1
fi
before=$(ls -A)

failures=0
fail() {
  echo "FAIL [$cmd $file]: $*" >&2
  failures=$((failures + 1))
}

for cmd in check modes; do
  timeout -k 5 "$limit" "$cli" "$cmd" "$file" >"$tmp/stdout" 2>"$tmp/stderr" </dev/null
  check_bad_input_run $? "isolayout $cmd $file" || break
done

if [ "$failures" -ne 0 ]; then
  echo "$file: $failures failed check(s)" >&2
  exit 1
fi
echo "$file: ok"
exit 0
