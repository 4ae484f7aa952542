# Same command twice, same bytes; export/import round trip is exact; Finney's packing imports as documented.
source "$(dirname "$0")/lib.bash"
"$GRANPACK" generate poisson --n 2000 --seed 9 --out a.h5 || fail "poisson a"
"$GRANPACK" generate poisson --n 2000 --seed 9 --out b.h5 || fail "poisson b"
[ "$(sha256sum < a.h5)" = "$(sha256sum < b.h5)" ] || fail "same seed gave different bytes"
"$GRANPACK" generate poisson --n 2000 --seed 10 --out c.h5 || fail "poisson c"
[ "$(sha256sum < a.h5)" != "$(sha256sum < c.h5)" ] || fail "different seeds gave the same bytes"
L=$("$GRANPACK" info a.h5 --json | sed 's/.*"box": \([^,]*\),.*/\1/')
"$GRANPACK" export a.h5 --out a.txt || fail "export"
"$GRANPACK" import a.txt --periodic "$L" --out a2.h5 || fail "re-import"
"$GRANPACK" export a2.h5 --out a2.txt || fail "re-export"
diff <(grep -v '^#' a.txt) <(grep -v '^#' a2.txt) > /dev/null || fail "export/import round trip not exact"
FINNEY="$SRC/data/experiments/finney1970/centres.txt"
if [ -f "$FINNEY" ]; then
  out=$("$GRANPACK" import "$FINNEY" --bounded --diameter 2 --out finney.h5 --json) || fail "finney import"
  echo "$out" | grep -q '"n": 4021' || fail "finney: n != 4021: $out"
  # closest pair 1.9656 radius units = 0.9828 d (README of the data set)
  echo "$out" | grep -q '"min_distance": 0.982' || fail "finney: min_distance not 0.982: $out"
else
  fail "Finney data not found at $FINNEY"
fi
finish
