#!/bin/sh
# html_check.sh BIN ROOT STUDY [optimize|modes|response|hostile] - report.html in a
# headless browser.  Runs `isolayout optimize` (or `modes`, `response` --out) on
# problems/STUDY.yaml (hostile: tests/html/STUDY.yaml) into a scratch
# directory, then checks its report.html:
#   - the markup outside the inline scripts names nothing to load (no src,
#     href, url(), @import, link, iframe ...), a Content-Security-Policy
#     forbids every load, and the page is under 2 MB;
#   - opened from file:// in chromium (--headless=new, SwiftShader WebGL)
#     with #selftest, the browser's log holds no console message (script
#     errors, refused loads and failed requests are all console errors);
#   - the self-test (page.js) read the WebGL canvas back: many distinct
#     colours; the same paused instant twice gives the same pixels, two
#     instants of the animation different ones;
#   - selecting modes 1-6 shows the frequencies `isolayout modes` prints;
#   - the transmitted-force plot draws |F|, Fx, Fy, Fz, its first point the
#     weight m g (the low-frequency limit per G of base input), within 1 %;
#   - optimize: the Goals, Variables and Modes tables in the DOM hold the
#     numbers of summary.json;
#   - hostile: an isolator named </script><script>alert(1) is shown as
#     text and the page still runs;
#   - the "Transmitted force" heading is shown exactly when its plot is
#     drawn (nodamp: tests/html/STUDY.yaml has no damping, so it is hidden).
# Exit 77 (skipped) only when chromium is not installed.
set -u
bin=$1 root=$2 study=$3 kind=${4:-optimize}
chromium=${CHROMIUM:-$(command -v chromium || command -v chromium-browser || true)}
if [ -z "$chromium" ]; then
  echo "SKIP: chromium is not installed (scripts/install-deps.sh installs it): report.html not checked in a browser"
  exit 77
fi
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
case $kind in
  optimize) src="problems/$study.yaml"
    (cd "$root" && "$bin" optimize "$src" --out "$tmp/out") >"$tmp/stdout" 2>&1 ||
      { cat "$tmp/stdout"; fail "optimize $study"; } ;;
  modes | response) src="problems/$study.yaml" ;;
  hostile | nodamp) src="tests/html/$study.yaml" ;;
  sweep | pareto) src="results/$study" ;; # the committed page (results.STUDY checks it is current)
  *) fail "unknown kind $kind" ;;
esac
if [ "$kind" = response ]; then
  # exit 1: some limit exceeded, a result the shipped environments show
  (cd "$root" && "$bin" response "$src" --out "$tmp/out") >"$tmp/stdout" 2>&1
  [ $? -le 1 ] || { cat "$tmp/stdout"; fail "response $study"; }
elif [ "$kind" = sweep ]; then
  mkdir -p "$tmp/out" && cp "$root/results/$study/report.html" "$root/results/$study/summary.md" "$tmp/out/"
elif [ "$kind" = pareto ]; then
  mkdir -p "$tmp/out" && cp "$root/results/$study/report.html" "$tmp/out/" &&
    cp "$root/results/$study/report.md" "$tmp/out/summary.md"
elif [ "$kind" != optimize ]; then
  (cd "$root" && "$bin" modes "$src" --out "$tmp/out") >"$tmp/stdout" 2>&1 ||
    { cat "$tmp/stdout"; fail "modes $study"; }
fi
page="$tmp/out/report.html"
[ -f "$page" ] || fail "no report.html"

# 1. the file itself
size=$(wc -c <"$page")
[ "$size" -lt 2097152 ] || fail "report.html is $size bytes (>= 2 MB)"
grep -q "Content-Security-Policy\" content=\"default-src 'none'" "$page" || fail "no CSP"
awk '{
  line = $0
  while (line != "") {
    if (inside) { i = index(line, "</script>"); if (!i) { line = ""; break }; line = substr(line, i + 9); inside = 0 }
    else { i = index(line, "<script"); if (!i) { print line; line = ""; break }
           print substr(line, 1, i - 1); line = substr(line, i); inside = 1
           j = index(line, ">"); line = substr(line, j + 1) }
  }
}' "$page" >"$tmp/markup"
# (names from the problem file are escaped text: a raw "<" opens a tag)
if grep -n -i -E '<[^>]*[[:space:]](src|href|action|poster|srcset|data|background)[[:space:]]*=|<(link|iframe|object|embed|img|base|frame)[[:space:]>]' "$tmp/markup"; then
  fail "the markup names something to load"
fi
if sed -n '/<style>/,/<\/style>/p' "$tmp/markup" | grep -n -i -E 'url\(|@import'; then
  fail "the style sheet names something to load"
fi
[ "$(grep -c '<script' "$page")" -eq 4 ] || fail "expected 4 script blocks (data, three.js, OrbitControls, page.js)"

# 2. the page in the browser
flags="--headless=new --use-angle=swiftshader --enable-unsafe-swiftshader --disable-gpu-sandbox
  --no-first-run --disable-extensions --disable-background-networking --disable-component-update
  --disable-sync --user-data-dir=$tmp/profile --window-size=1280,1000 --virtual-time-budget=4000"
[ "$(id -u)" -eq 0 ] && flags="$flags --no-sandbox"
# shellcheck disable=SC2086
timeout 120 "$chromium" $flags --enable-logging=stderr --v=0 --dump-dom \
  "file://$page#selftest" >"$tmp/dom" 2>"$tmp/log" || { tail -20 "$tmp/log"; fail "chromium"; }
if grep -E ':CONSOLE|Uncaught|net::ERR|Refused to' "$tmp/log"; then
  fail "the browser's console logged the lines above"
fi
sed -n '/<pre id="selftest-result">/,/^done<\/pre>/p' "$tmp/dom" |
  sed -e 's/<pre id="selftest-result">//' -e 's/<\/pre>//' >"$tmp/result"
grep -q '^done$' "$tmp/result" || { head -c 2000 "$tmp/dom"; fail "the self-test did not finish"; }
if grep '^error ' "$tmp/result"; then fail "script errors"; fi
grep -q '^no_webgl' "$tmp/result" && fail "no WebGL (SwiftShader)"
colours=$(awk '$1 == "colours" { print $2 }' "$tmp/result")
[ "${colours:-0}" -ge 50 ] || fail "the 3D view is blank: $colours distinct colours"
grep -q '^paused_same 1$' "$tmp/result" || fail "a paused instant drawn twice differs"
if [ "$kind" = pareto ]; then
  # the trade-off curve: every point that meets its goals, drawn (two series)
  want=$(awk -F, 'NR > 1 && $6 == 1 { n++ } END { print n + 0 }' "$root/results/$study/pareto.csv")
  grep -q "^tradeoff $want shown 2\$" "$tmp/result" ||
    fail "the trade-off curve: '$(grep '^tradeoff' "$tmp/result")', expected $want points shown"
fi
if [ "$kind" != sweep ]; then
  grep -q '^animated_differs 1$' "$tmp/result" || fail "two instants of the animation look the same"
fi

# 3h. the "Transmitted force" heading: shown exactly when the force plot is drawn
# (a page written before the self-test reported it has no such line)
if grep -q '^force_heading ' "$tmp/result"; then
  want=hidden
  grep -q '^force_plot ' "$tmp/result" && want=shown
  grep -q "^force_heading $want\$" "$tmp/result" ||
    fail "the Transmitted force heading: '$(grep '^force_heading' "$tmp/result")', expected $want"
fi
[ "$kind" = nodamp ] && { grep -q '^force_heading hidden$' "$tmp/result" || fail "nodamp: the force heading is not hidden"; }

# 3s. sweep (and pareto: report.md): every table row of summary.md is in the page, cell for cell
if [ "$kind" = sweep ] || [ "$kind" = pareto ]; then
  awk '/^## / { sec = substr($0, 4); gsub(/[ \t]+/, "_", sec) }
    /^\|/ && !/^\|[-:|]+\|$/ { if (prev !~ /^\|/) { prev = $0; next }  # the header row
      n = split($0, c, "|"); line = "row " sec
      for (i = 2; i < n; i++) { v = c[i]; gsub(/^ +| +$/, "", v); gsub(/\*\*|`/, "", v); gsub(/[ \t]+/, "_", v); line = line " " (v == "" ? "-" : v) }
      print line }
    { prev = $0 }' "$tmp/out/summary.md" | sed -e 's/&/\&amp;/g' -e 's/</\&lt;/g' -e 's/>/\&gt;/g' >"$tmp/want_rows"
  grep '^row ' "$tmp/result" >"$tmp/got_rows"
  [ -s "$tmp/want_rows" ] || fail "summary.md has no tables"
  cmp -s "$tmp/want_rows" "$tmp/got_rows" || { diff "$tmp/want_rows" "$tmp/got_rows" | head; fail "the page's tables differ from summary.md"; }
  echo "report.html of $study ($kind, $size bytes): ok"
  exit 0
fi

# 3. the frequencies, as `isolayout modes` prints them
model="$tmp/out/best.yaml"
[ "$kind" = optimize ] || model="$root/$src"
[ "$kind" = hostile ] && model="$root/$src"
"$bin" modes "$model" | awk '/^Eigenvalues/ { on = 1; getline; next }
  on && NF == 3 { print "mode", $1, $3; next } on { exit }' >"$tmp/want"
grep '^mode ' "$tmp/result" >"$tmp/got"
[ "$(wc -l <"$tmp/want")" -eq 6 ] || fail "isolayout modes printed no frequencies"
cmp -s "$tmp/want" "$tmp/got" || { diff "$tmp/want" "$tmp/got"; fail "the page's frequencies differ"; }

# 3f. the transmitted force per G: drawn (4 curves) and its first point the weight m g, within 1 %
if grep -q '^force_plot ' "$tmp/result"; then
  awk '$1 == "force_plot" { d = $3 - $4; if (d < 0) d = -d
    if ($2 != 4 || !($4 > 0) || d > 0.01 * $4) { print; exit 1 } }' "$tmp/result" ||
    fail "the force plot: 4 curves, its first point the weight m g"
elif [ "$kind" != sweep ] && [ "$kind" != pareto ] && ! grep -q 'No damping section' "$tmp/dom"; then
  fail "no transmitted-force plot"
fi

# 4. the tables against summary.json (optimize)
if [ "$kind" = optimize ]; then
  json="$tmp/out/summary.json"
  tr ',' '\n' <"$json" | sed -n 's/.*"value": *//p' >"$tmp/jv"
  # the goals' margins (the last "margin" is the settings')
  tr ',' '\n' <"$json" | sed -n 's/.*"margin": *\([-0-9.eE+]*\).*/\1/p' | head -n "$(wc -l <"$tmp/jv")" >"$tmp/jm"
  tr ',' '\n' <"$json" | sed -n 's/.*"satisfied": *//p' >"$tmp/js"
  awk '$2 == "Goals" { print $6 }' "$tmp/result" >"$tmp/dv"
  awk '$2 == "Goals" { print $7 }' "$tmp/result" >"$tmp/dm"
  awk '$2 == "Goals" { print ($9 == "yes" ? "true" : "false") }' "$tmp/result" >"$tmp/ds"
  sed -n 's/.*"frequencies_hz": \[\([^]]*\)\].*/\1/p' "$json" | tr ',' '\n' >"$tmp/jf"
  awk '$2 == "Modes_of_the_best_layout" && n < 6 { print $4; n++ }' "$tmp/result" >"$tmp/df"
  sed -n 's/.*"variables": {\([^}]*\)}.*/\1/p' "$json" | tr ',' '\n' | sed 's/.*: *//' >"$tmp/jx"
  awk '$2 == "Variables" { print $6 }' "$tmp/result" >"$tmp/dx"
  same() { # same WHAT JSON DOM RELTOL [ABSTOL]
    paste "$3" "$2" | awk -v what="$1" -v tol="$4" -v abstol="${5:-1e-300}" '
      { n++; a = $1 + 0; b = $2 + 0; d = a - b; if (d < 0) d = -d; m = b < 0 ? -b : b
        if (d > tol * m + abstol && !(a == 0 && b == 0)) { print what " row " n ": page " $1 ", summary.json " $2; bad = 1 } }
      END { if (n == 0) { print what ": no rows"; bad = 1 }; exit bad }' || fail "$1"
    [ "$(wc -l <"$2")" -eq "$(wc -l <"$3")" ] || fail "$1: $(wc -l <"$3") rows in the page, $(wc -l <"$2") in summary.json"
  }
  same "goal values" "$tmp/jv" "$tmp/dv" 5e-6
  same "goal margins" "$tmp/jm" "$tmp/dm" 5e-4
  # the page prints frequencies with 4 decimals: half a unit of the last (5e-5 Hz) is
  # more than 5e-6 of a frequency below 10 Hz
  same "frequencies" "$tmp/jf" "$tmp/df" 5e-6 5.000001e-5
  same "variables" "$tmp/jx" "$tmp/dx" 5e-6
  cmp -s "$tmp/js" "$tmp/ds" || fail "goals' satisfied differ"
fi

# 4b. response: each environment's CG values against response.json
if [ "$kind" = response ]; then
  sed 's/"cg": {/\n&/g' "$tmp/out/response.json" | sed -n 's/^"cg": {\([^}]*\)}.*/\1/p' |
    tr ',' '\n' | sed 's/.*: *//' >"$tmp/jc"
  awk '$2 ~ /^Environment_/ && ($3 == "GRMS" || $3 == "peak_G" || $3 == "deflection") {
    for (k = 4; k <= 9; k++) print $k }' "$tmp/result" >"$tmp/dc"
  paste "$tmp/dc" "$tmp/jc" | awk '{ n++; d = $1 - $2; if (d < 0) d = -d; m = $2 < 0 ? -$2 : $2
    if (d > 5e-5 * m + 1e-300) { print "CG value " n ": page " $1 ", response.json " $2; bad = 1 } }
    END { if (n == 0) { print "no CG rows"; bad = 1 }; exit bad }' || fail "CG values"
  [ "$(wc -l <"$tmp/dc")" -eq "$(wc -l <"$tmp/jc")" ] || fail "CG rows: page $(wc -l <"$tmp/dc"), response.json $(wc -l <"$tmp/jc")"
  grep -c '^row Environment_' "$tmp/result" >/dev/null || fail "no environment tables"
fi

# 5. a hostile name stays text
if [ "$kind" = hostile ]; then
  grep -q '</script><script>alert' "$page" && fail "a name was written as markup"
  grep -q '&lt;/script&gt;&lt;script&gt;alert(1)' "$tmp/dom" || fail "the hostile name is not shown as text"
fi
echo "report.html of $study ($kind, $size bytes): ok"
