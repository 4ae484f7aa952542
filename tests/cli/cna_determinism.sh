# granpack cna: the same command twice gives the same bytes; the JSON and C.h5 carry the documented keys and
# schema; several cutoffs in one run equal separate runs.
source "$(dirname "$0")/lib.bash"

"$GRANPACK" generate poisson --n 3000 --seed 4 --box 13 --out p.h5 || fail "setup: poisson"
"$GRANPACK" cna p.h5 --cutoff 1.05,1.255,1.4 --out a.h5 > /dev/null || fail "cna a"
"$GRANPACK" cna p.h5 --cutoff 1.05,1.255,1.4 --out b.h5 > /dev/null || fail "cna b"
[ "$(sha256sum < a.h5)" = "$(sha256sum < b.h5)" ] || fail "same command gave different bytes"
"$GRANPACK" cna p.h5 --cutoff 1.05,1.25,1.4 --out c.h5 > /dev/null || fail "cna c"
[ "$(sha256sum < a.h5)" != "$(sha256sum < c.h5)" ] || fail "different cutoffs gave the same bytes"

# JSON: one cutoff is one object; several are {"cutoffs": [...]}, each equal to its single run.
one=$("$GRANPACK" cna p.h5 --cutoff 1.255 --json) || fail "json one"
for key in cutoff pairs p delta mean_neighbours min_distance grains counted_grains margin crystalline_fraction \
    wall_seconds; do
  echo "$one" | grep -q "\"$key\": " || fail "single-cutoff JSON lacks \"$key\": $one"
done
echo "$one" | grep -q '^{"cutoff": 1.25' || fail "single-cutoff JSON does not start with the cutoff: $one"
echo "$one" | grep -q '"margin": null' || fail "periodic margin is not null: $one"
many=$("$GRANPACK" cna p.h5 --cutoff 1.05,1.255,1.4 --json) || fail "json many"
echo "$many" | grep -q '^{"cutoffs": \[{"cutoff": 1.05' || fail "multi-cutoff JSON shape: $many"
echo "$many" | grep -q '{"cutoff": 1.05[0-9]*, "pairs": [0-9]*, "p": {"0": ' || fail "q = 0 missing from p at 1.05: $many"
strip() { sed 's/, "crystalline_fraction": [^,}]*//; s/, "wall_seconds": [^,}]*//'; }
middle=$(echo "$many" | sed 's/^{"cutoffs": \[//; s/\], "crystalline_fraction".*//' | sed 's/}, {/}\n{/g' | sed -n 2p)
[ "$middle" = "$(echo "$one" | strip)" ] || fail "cutoff 1.255 in a list differs from its single run: $middle vs $one"
# The crystalline fraction at 1.255 d, whatever the cutoffs: Poisson points overlap, so no grain has the 12
# neighbours sharing 4 each of a close-packed crystal (exactly 0); the same value in both shapes.
echo "$one" | grep -q '"crystalline_fraction": 0,' || fail "Poisson crystalline fraction is not 0: $one"
echo "$many" | grep -q '\], "crystalline_fraction": 0, "wall_seconds"' || fail "multi-cutoff crystalline fraction: $many"

# C.h5: groups per cutoff with q_counts, provenance with a relative input path and its sha256.
if command -v h5dump > /dev/null; then
  h5dump -A a.h5 > attrs.txt 2>&1 || fail "h5dump"
  for group in /cutoff_1.05 /cutoff_1.255 /cutoff_1.4 /provenance; do
    grep -q "GROUP \"$group\"" attrs.txt || grep -q "GROUP \"${group#/}\"" attrs.txt || fail "C.h5 lacks $group"
  done
  grep -q '"granpack-cna"' attrs.txt || fail "C.h5 format attribute"
  grep -q "\"p.h5 $(sha256sum < p.h5 | cut -d' ' -f1)\"" attrs.txt || fail "provenance inputs is not 'p.h5 <sha256>'"
  grep -q '"1.05,1.255,1.4"' attrs.txt || fail "provenance cutoffs"
  grep -q "$(pwd)" attrs.txt && fail "C.h5 stores an absolute path"
  pairs=$(echo "$one" | sed 's/.*"pairs": \([0-9]*\),.*/\1/')
  sum=$(h5dump -d /cutoff_1.255/q_counts -w 0 -y a.h5 | sed -n '/DATA {/,/}/p' | grep -o '[0-9]\+' | awk '{s += $1} END {print s}')
  [ "$sum" = "$pairs" ] || fail "q_counts sum $sum != pairs $pairs"
else
  fail "h5dump (hdf5-tools) not installed"
fi
finish
