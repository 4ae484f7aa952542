#!/bin/bash
# Debian's voro++ command line on an 'index x y z' file in a periodic cube [0, L)^3, cells in input order:
# voro++ writes <input>.vol beside its input, so it runs on a private copy and the result is renamed.
# usage: voropp.sh POINTS L OUT
set -euo pipefail
points=$1 side=$2 out=$3
work=$(mktemp -d "${out}.work.XXXXXX")
trap 'rm -rf "$work"' EXIT
grep -v '^#' "$points" > "$work/points"
voro++ -p -o -c "%i %v" 0 "$side" 0 "$side" 0 "$side" "$work/points"
mv "$work/points.vol" "$out"
