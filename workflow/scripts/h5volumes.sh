#!/bin/bash
# Per-grain Voronoi volumes (d^3) of a granpack voronoi file as text, one number per line at 17 significant
# digits ('nan' for grains without a cell), written atomically. usage: h5volumes.sh V.h5 DATASET OUT
set -euo pipefail
in=$1 dataset=$2 out=$3
if [ -L "$out" ] || { [ -e "$out" ] && [ ! -f "$out" ]; }; then
  echo "h5volumes.sh: refusing to write $out: it exists and is not a regular file" >&2; exit 1
fi
# The temporary: exclusive (mktemp's O_EXCL) under a name no one can predict; mode as a plain create would give.
tmp=$(mktemp -- "$out.tmp.${HOSTNAME//[^A-Za-z0-9-]/_}.$$.XXXXXXXXXXXXXXXX")
trap 'rm -f -- "$tmp"' EXIT
chmod "$(printf %o $((0666 & ~0$(umask))))" "$tmp"
h5dump -d "$dataset" -y -w 0 -m %.17g -o "$tmp" "$in" > /dev/null
mv -- "$tmp" "$out"
