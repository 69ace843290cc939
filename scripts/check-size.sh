#!/bin/sh
# Checks that a reader takes in a file or a function at once (issue 12).
#   scripts/check-size.sh [FILE...]
# Lists every file (default: every file under src/) of more than 800 lines
# and every C function of more than 80: from the line at column 0 that
# starts its definition (a name and its '(' with no ';' or '=' before the
# body) through its closing '}' at column 0.  A file whose top comment, or
# a function whose comment just above it, carries the marker "size:" with
# the reason (e.g. "size: one table of the YAML keys") is exempt.  Prints
# every violation as FILE:LINE: ...; exit 1 if there is one.
set -eu
export LC_ALL=C
root=$(cd "$(dirname "$0")/.." && pwd)
max_file=800
max_func=80


if [ $# -eq 0 ]; then
  set -- "$root"/src/*/*
fi

bad=0
for f in "$@"; do
  [ -f "$f" ] || continue
  rel=${f#"$root"/}
  funcs=1
  case "$rel" in *.c|*.h) ;; *) funcs=0 ;; esac
  out=$(awk -v file="$rel" -v max_file="$max_file" -v max_func="$max_func" -v funcs="$funcs" \
    '
    # The top comment of the file: from its first line to the end of that comment.
    NR == 1 { top_in = ($0 ~ /^\/[*\/]/) }
    top_in {
      top = top " " $0
      if ($0 ~ /\*\// || $0 ~ /^\/\//) top_in = 0
    }
    !funcs { next }
    # Outside a definition: the comment that ends just above the next line.
    state == 0 {
      if (in_comment) {
        comment = comment " " $0
        if ($0 ~ /\*\//) { in_comment = 0; comment_end = NR }
      } else if ($0 ~ /^[ \t]*\/\*/) {
        comment = $0
        if ($0 ~ /\*\//) comment_end = NR
        else in_comment = 1
      } else if ($0 ~ /^[ \t]*\/\//) {
        comment = (comment_end == NR - 1 ? comment " " : "") $0
        comment_end = NR
      }
      if ($0 ~ /^[A-Za-z_]/ && $0 !~ /^(typedef|struct|enum|union|extern)[^A-Za-z_0-9(]/) {
        sig = ""; start = NR; state = 1
        pre = (comment_end == NR - 1) ? comment : ""
      }
    }
    # A candidate definition: its lines up to the body, which opens with a
    # "{" at column 0 or at the end of the signature.
    state == 1 {
      sig = sig " " $0
      if (sig ~ /[;=]/ || NR - start > 12) { state = 0; next }
      if (sig ~ /\(/ && ($0 ~ /^\{/ || $0 ~ /\)[ \t]*\{[ \t]*$/)) {
        name = sig
        sub(/[ \t]*\(.*/, "", name)
        sub(/.*[^A-Za-z_0-9]/, "", name)
        state = 2
      }
      next
    }
    state == 2 && /^\}/ {
      n = NR - start + 1
      if (n > max_func && pre !~ /size:/)
        printf "%s:%d: function %s is %d lines (more than %d)\n", file, start, name, n, max_func
      state = 0
    }
    END {
      if (NR > max_file && top !~ /size:/)
        printf "%s:1: %d lines (more than %d)\n", file, NR, max_file
    }' "$f")
  if [ -n "$out" ]; then
    printf '%s\n' "$out"
    bad=1
  fi
done
exit $bad
