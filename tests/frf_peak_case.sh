#!/bin/sh
# frf_peak_case.sh CLI SRC - frf's refined peak of a decoupled SDOF
# (tests/frf_peak_sdof.yaml) against the closed form of base-excitation
# transmissibility
#   |T|^2 = (1 + (2 zeta r)^2) / ((1 - r^2)^2 + (2 zeta r)^2),  r = f / f_n,
# whose maximum is at r_p = sqrt(sqrt(1 + 8 zeta^2) - 1) / (2 zeta) (not
# f_n sqrt(1 - 2 zeta^2), the peak of a force-driven displacement): the
# JSON frequency within 1e-7 relative (a 400-point grid alone is 2 % apart),
# the height within 1e-12, and the text table's 5 significant digits equal
# to the closed form's.
set -u
cli=$1
src=$2
out=$(mktemp) || exit 1
trap 'rm -f "$out"' EXIT
"$cli" frf "$src/tests/frf_peak_sdof.yaml" --input x --json > "$out" || { echo "FAIL: frf exit $?"; exit 1; }
got=$(tr '{' '\n' < "$out" | awk -F'[:,]' '/"output": "x"/ { print $4, $6 }' | tr -d '}]')
[ -n "$got" ] || { echo "FAIL: no peak for output x in: $(cat "$out")"; exit 1; }
"$cli" frf "$src/tests/frf_peak_sdof.yaml" --input x > "$out" || exit 1
text=$(awk '/^Peaks/ { on = 1; next } on && $1 == "x" { print $2, $3 }' "$out")
echo "json peak: $got; text peak: $text"
echo "$got $text" | awk '{
  m = 12.7; k = 38300; z = 0.1; pi = 3.14159265358979323846
  fn = sqrt(8 * k / m) / (2 * pi)
  rp = sqrt(sqrt(1 + 8 * z * z) - 1) / (2 * z)
  fp = rp * fn; c = (2 * z * rp) ^ 2
  tp = sqrt((1 + c) / ((1 - rp * rp) ^ 2 + c))
  printf "closed form: f_p %.10g Hz, |T| %.10g\n", fp, tp
  bad = 0
  if (!((($1 - fp) ^ 2) ^ 0.5 <= 1e-7 * fp)) { print "FAIL: frequency", $1, "vs", fp; bad = 1 }
  if (!((($2 - tp) ^ 2) ^ 0.5 <= 1e-12 * tp)) { print "FAIL: height", $2, "vs", tp; bad = 1 }
  if ($3 != sprintf("%.5g", fp)) { print "FAIL: text frequency", $3, "vs", sprintf("%.5g", fp); bad = 1 }
  if ($4 != sprintf("%.5g", tp)) { print "FAIL: text height", $4, "vs", sprintf("%.5g", tp); bad = 1 }
  exit bad }'
