#!/bin/sh
# pareto_cli_case.sh CLI INPUTS_DIR FILE - one objective list a command
# refuses (tests/pareto.cmake).  Looks FILE up in INPUTS_DIR/expected.txt
# ("FILE LINE COL COMMAND MESSAGE-SUBSTRING"), copies it into a fresh empty
# directory and runs `CLI COMMAND FILE` there (pareto with --points 3); the
# run must pass tests/input_case_check.sh's checks (exit 2, empty stdout,
# one positioned diagnostic, no file created).  POSIX sh.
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
entry=$(awk -v f="$file" '$1 == f && substr($0, 1, 1) != "#" { print; exit }' "$dir/expected.txt")
if [ -z "$entry" ]; then
  echo "FAIL: no line for '$file' in $dir/expected.txt" >&2
  exit 1
fi
want_line=$(printf '%s\n' "$entry" | awk '{ print $2 }')
want_col=$(printf '%s\n' "$entry" | awk '{ print $3 }')
cmd=$(printf '%s\n' "$entry" | awk '{ print $4 }')
want_msg=$(printf '%s\n' "$entry" | sed 's/^[^ ]* [^ ]* [^ ]* [^ ]* //')
want_prefix="$file:$want_line:$want_col: error: "
tmp=$(mktemp -d "${TMPDIR:-/tmp}/isolayout-pareto.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
trap 'exit 1' HUP INT TERM
mkdir "$tmp/work" && cd "$tmp/work" && cp "$dir/$file" "./$file" || exit 1
before=$(ls -A)
failures=0
fail() {
  echo "FAIL [$cmd $file]: $*" >&2
  failures=$((failures + 1))
}
if [ "$cmd" = pareto ]; then
  timeout -k 5 "$limit" "$cli" pareto "$file" --points 3 >"$tmp/stdout" 2>"$tmp/stderr" </dev/null
else
  timeout -k 5 "$limit" "$cli" "$cmd" "$file" >"$tmp/stdout" 2>"$tmp/stderr" </dev/null
fi
check_bad_input_run $? "isolayout $cmd $file"
if [ "$failures" -ne 0 ]; then
  echo "$file: $failures failed check(s)" >&2
  exit 1
fi
echo "$file: ok"
exit 0
