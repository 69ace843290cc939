#!/bin/sh
# size_check_case.sh ROOT - scripts/check-size.sh on files whose sizes are
# known by construction: a function of 80 lines passes and one of 81 is
# listed with its name and first line, whether its signature spans lines or
# opens its body on the same line; a comment "size: ..." just above a
# function exempts it; structs and initializers at column 0 are not
# functions; a file of 800 lines passes, one of 801 is listed unless its
# top comment says "size:".  Exit 0 when the listing is exactly the
# expected one.
set -eu
root=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# body N: N lines of statements
body() { i=0; while [ "$i" -lt "$1" ]; do echo "  x += $i;"; i=$((i + 1)); done; }

{ # 80 lines: signature, brace, 77 statements, brace
  echo "static int f80(int x)"; echo "{"; body 77; echo "}"
  echo
  # 81 lines over a two-line signature
  echo "static int f81(int x,"; echo "               int y)"; echo "{"; body 77; echo "}"
  echo
  # 81 lines, the body opened on the signature's line
  echo "int g81(int x) {"; body 79; echo "}"
  echo
  # exempt
  echo "/* One long table walk."; echo " * size: a table that reads best whole */"
  echo "static int h81(int x)"; echo "{"; body 78; echo "}"
  echo
  # not functions
  echo "static const int table[] = {"; body 90 | sed 's/.*/  1,/'; echo "};"
  echo "struct big {"; body 90 | sed 's/.*/  int a;/'; echo "};"
  echo "int one_liner(void) { return 1; }"
} >"$tmp/funcs.c"
f81_line=$(grep -n '^static int f81' "$tmp/funcs.c" | cut -d: -f1)
g81_line=$(grep -n '^int g81' "$tmp/funcs.c" | cut -d: -f1)

lines() { i=0; while [ "$i" -lt "$1" ]; do echo "int v$i;"; i=$((i + 1)); done; }
{ echo "/* 800 lines */"; lines 799; } >"$tmp/f800.c"
{ echo "/* 801 lines */"; lines 800; } >"$tmp/f801.c"
{ echo "/* 801 lines"; echo " * size: generated */"; lines 799; } >"$tmp/e801.c"

status=0
sh "$root/scripts/check-size.sh" "$tmp/funcs.c" "$tmp/f800.c" "$tmp/f801.c" "$tmp/e801.c" \
  >"$tmp/out" || status=$?
cat >"$tmp/want" <<EOT
$tmp/funcs.c:$f81_line: function f81 is 81 lines (more than 80)
$tmp/funcs.c:$g81_line: function g81 is 81 lines (more than 80)
$tmp/f801.c:1: 801 lines (more than 800)
EOT
if [ "$status" -ne 1 ] || ! cmp -s "$tmp/out" "$tmp/want"; then
  echo "FAIL: check-size.sh exited $status and printed:" >&2
  cat "$tmp/out" >&2
  echo "expected exit 1 and:" >&2
  cat "$tmp/want" >&2
  exit 1
fi
# A file within the limits: nothing, exit 0.
sh "$root/scripts/check-size.sh" "$tmp/f800.c" >"$tmp/out2" || { echo "FAIL: exit $? on f800.c" >&2; exit 1; }
[ ! -s "$tmp/out2" ] || { echo "FAIL: f800.c listed:" >&2; cat "$tmp/out2" >&2; exit 1; }
echo "ok"
