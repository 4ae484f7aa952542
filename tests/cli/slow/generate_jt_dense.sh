# granpack generate jt at its defaults, N = 10^4: phi >= 0.646 (the issue's target), no overlaps by an
# independent check (info recomputes the closest pair), contracted.
source "$(dirname "$0")/../lib.bash"

json=$("$GRANPACK" generate jt --n 10000 --seed 1 --out dense.h5 --json) || fail "jt at the defaults"
echo "$json" | grep -q '"contracted": true' || fail "not contracted: $json"
phi=$(echo "$json" | sed 's/.*"packing_fraction": \([^,]*\),.*/\1/')
awk -v p="$phi" 'BEGIN {exit !(p >= 0.646)}' || fail "packing fraction $phi < 0.646"
dmin=$("$GRANPACK" info dense.h5 --json | sed 's/.*"min_distance": \([^,]*\),.*/\1/')
awk -v d="$dmin" 'BEGIN {exit !(d >= 1 - 1e-12)}' || fail "closest pair $dmin < 1 - 1e-12"
echo "phi $phi, closest pair $dmin"
finish
