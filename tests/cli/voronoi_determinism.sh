# granpack voronoi: same command, same bytes; the JSON has the documented keys; V.h5 stores the input by
# relative path and sha256 and nothing that differs between runs or machines.
source "$(dirname "$0")/lib.bash"

"$GRANPACK" generate poisson --n 3000 --seed 4 --out a.h5 || fail "poisson a"
"$GRANPACK" generate poisson --n 3000 --seed 5 --out b.h5 || fail "poisson b"
"$GRANPACK" voronoi a.h5 --out va1.h5 --json > a1.json || fail "voronoi a 1"
"$GRANPACK" voronoi a.h5 --out va2.h5 > /dev/null || fail "voronoi a 2"
"$GRANPACK" voronoi b.h5 --out vb.h5 > /dev/null || fail "voronoi b"
[ "$(sha256sum < va1.h5)" = "$(sha256sum < va2.h5)" ] || fail "same input gave different bytes"
[ "$(sha256sum < va1.h5)" != "$(sha256sum < vb.h5)" ] || fail "different inputs gave the same bytes"
for key in cells mean_volume sigma_v k_moment k_mle chi_moment chi_mle ks_distance packing_fraction volume_sum \
           cells_below_vmin ks_fit min_distance; do
  grep -q "\"$key\": " a1.json || fail "JSON lacks $key: $(head -c 300 a1.json)"
done
grep -q '"cells": 3000,' a1.json || fail "periodic: not every grain has a cell"
# nothing of this run's place or time in the file: no absolute path, and the input's real sha256
# (strings to a file first: grep -q closing a pipe early would fail the pipeline under pipefail)
strings va1.h5 > va1.strings
if grep -q "$WORK" va1.strings; then fail "V.h5 holds an absolute path"; fi
grep -q "$(sha256sum < a.h5 | cut -d' ' -f1)" va1.strings || fail "V.h5 lacks the input's sha256"
if command -v h5dump > /dev/null; then
  h5dump -d /volumes -H va1.h5 > volumes.txt
  grep -q 'DATASPACE  SIMPLE { ( 3000 )' volumes.txt || fail "/volumes is not [3000]: $(head -c 300 volumes.txt)"
  h5dump -a /provenance/input/generator va1.h5 > generator.txt
  grep -q '"poisson"' generator.txt || fail "input provenance not copied: $(head -c 300 generator.txt)"
fi
# the same from another directory: the stored input path is what the command line said, relative
mkdir sub && cd sub && "$GRANPACK" voronoi ../a.h5 --out va3.h5 > /dev/null && cd .. || fail "voronoi from sub/"
strings sub/va3.h5 > va3.strings
grep -q '\.\./a\.h5' va3.strings || fail "relative input path not stored as given"
# a bounded sample: flagged grains are NaN and do not count
FINNEY="$SRC/data/experiments/finney1970/centres.txt"
"$GRANPACK" import "$FINNEY" --bounded --diameter 2 --out finney.h5 || fail "finney import"
"$GRANPACK" voronoi finney.h5 --out vf1.h5 --json > f.json || fail "finney voronoi"
"$GRANPACK" voronoi finney.h5 --out vf2.h5 > /dev/null || fail "finney voronoi 2"
[ "$(sha256sum < vf1.h5)" = "$(sha256sum < vf2.h5)" ] || fail "bounded: same input gave different bytes"
grep -q '"flagged": 0,' f.json && fail "finney: no grain flagged"
grep -q '"margin": 2,' f.json || fail "finney: margin not reported"
finish
