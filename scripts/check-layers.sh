#!/bin/sh
# Checks that the library's layers call only downward (README "Layout").
#   scripts/check-layers.sh [OBJECT...]
# The layers, lowest first: util core search io sweep report cli.  A source
# file may include the internal headers of its own layer and of the layers
# below it, and the public headers (include/isolayout/) of those layers
# (mapped below).  Given the library's object files (the CTest `layers`
# passes them), it also checks the calls themselves: a symbol a file uses
# must be defined in its own layer or a lower one, no two files call each
# other, and each public function is declared in one public header only,
# one of the layer that defines it.  Prints every violation; exit 1 if
# there is one.
set -eu
export LC_ALL=C
root=$(cd "$(dirname "$0")/.." && pwd)
layers="util core search io sweep report cli"

rank() { # layer name -> its position
  i=0
  for l in $layers; do
    [ "$l" = "$1" ] && { echo $i; return; }
    i=$((i + 1))
  done
  echo 99
}

public_layer() { # public header -> the layer that defines what it declares
  case "$1" in
    status.h|export.h|outdir.h|version.h|wilson.h) echo util ;;
    model.h|modal.h|frames.h|sanity.h|response.h|environment.h) echo core ;;
    design.h|objective.h|optimize.h|robust.h|pareto.h) echo search ;;
    problem.h) echo io ;;
    sweep.h|sweep_run.h|sweep_mpi.h) echo sweep ;;
    report.h) echo report ;;
    *) echo unknown ;;
  esac
}

bad=0
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
for f in "$root"/src/*/*.[ch]; do
  layer=$(basename "$(dirname "$f")")
  r=$(rank "$layer")
  grep -n '^#include "' "$f" | sed 's/:#include "/ /; s/".*//' >"$tmp"
  while read -r line inc; do
    case "$inc" in
      isolayout.h) il=report ;;
      isolayout/*) il=$(public_layer "${inc#isolayout/}") ;;
      *)
        hit=$(ls "$root"/src/*/"$inc" 2>/dev/null | head -1)
        if [ -z "$hit" ]; then il=unknown; else il=$(basename "$(dirname "$hit")"); fi ;;
    esac
    if [ "$il" = unknown ]; then
      echo "${f#"$root"/}:$line: includes \"$inc\", which is in no layer"
      bad=1
    elif [ "$(rank "$il")" -gt "$r" ]; then
      echo "${f#"$root"/}:$line: $layer includes \"$inc\" of the $il layer above it"
      bad=1
    fi
  done <"$tmp"
done

if [ $# -gt 0 ]; then
  # object -> layer: the source's directory is the last directory of the
  # object's path under CMake's tree (.../src/<layer>/<file>.c.o)
  defs=$(mktemp)
  uses=$(mktemp)
  trap 'rm -f "$tmp" "$defs" "$uses"' EXIT
  for o in "$@"; do
    [ -f "$o" ] || { echo "check-layers.sh: no object file $o" >&2; exit 2; }
    n=$(basename "$(dirname "$o")")/$(basename "$o" .c.o)
    # the page's scripts and styles, turned into C at build time
    # (cmake/embed.cmake), belong to the report layer that includes them
    case "$n" in embed/*) n=report/${n#embed/} ;; esac
    nm -g --defined-only "$o" | awk -v n="$n" 'NF == 3 {print $3, n}' >>"$defs"
    nm -u "$o" | awk -v n="$n" '{print $NF, n}' >>"$uses"
  done
  sort -o "$defs" "$defs"
  sort -o "$uses" "$uses"
  # symbol user definer
  join "$uses" "$defs" | awk '$2 != $3 {print $2, $3, $1}' | sort -u >"$tmp"
  while read -r user def sym; do
    ul=${user%%/*}
    dl=${def%%/*}
    if [ "$(rank "$dl")" -gt "$(rank "$ul")" ]; then
      echo "src/$user.c calls $sym of src/$def.c, in the $dl layer above it"
      bad=1
    fi
  done <"$tmp"
  # each public function is declared in one public header, of the layer
  # that defines it (header -> layer: public_layer above)
  decls=$(mktemp)
  trap 'rm -f "$tmp" "$defs" "$uses" "$decls"' EXIT
  for h in "$root"/include/isolayout/*.h; do
    awk -v h="$(basename "$h")" '/^ISO_API / {
      s = $0
      while (s !~ /\(/ && (getline l) > 0) s = s " " l
      sub(/[ \t]*\(.*/, "", s)
      n = split(s, w, /[ *]+/)
      print w[n], h
    }' "$h"
  done | sort >"$decls"
  awk '{print $1}' "$decls" | uniq -d | while read -r sym; do
    echo "$sym is declared in more than one public header:" $(awk -v s="$sym" '$1 == s {print $2}' "$decls")
  done | grep . && bad=1
  join "$decls" "$defs" | sort -u >"$tmp"
  while read -r sym hdr def; do
    if [ "$(public_layer "$hdr")" != "${def%%/*}" ]; then
      echo "include/isolayout/$hdr ($(public_layer "$hdr") layer) declares $sym of src/$def.c, in the ${def%%/*} layer"
      bad=1
    fi
  done <"$tmp"
  join "$uses" "$defs" | awk '$2 != $3 {print $2, $3, $1}' | sort -u >"$tmp"
  awk '{print $1, $2}' "$tmp" | sort -u >"$uses"
  while read -r a b; do
    if grep -qx "$b $a" "$uses" && [ "$a" \< "$b" ]; then
      echo "src/$a.c and src/$b.c call each other"
      bad=1
    fi
  done <"$uses"
fi
exit $bad
