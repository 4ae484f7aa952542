#!/bin/bash
# Per-grain Voronoi volumes (d^3) of a granpack voronoi file as text, one number per line at 17 significant
# digits ('nan' for grains without a cell), written atomically. usage: h5volumes.sh V.h5 DATASET OUT
set -euo pipefail
in=$1 dataset=$2 out=$3
h5dump -d "$dataset" -y -w 0 -m %.17g -o "$out.tmp.$$" "$in" > /dev/null
mv "$out.tmp.$$" "$out"
