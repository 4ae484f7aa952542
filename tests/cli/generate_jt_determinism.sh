# granpack generate jt: same command, same bytes; the JSON and the stored summary carry the documented keys;
# an initial fraction below what the contraction reaches warns on stderr and records contracted = false.
source "$(dirname "$0")/lib.bash"

"$GRANPACK" generate jt --n 1500 --seed 8 --contraction 1e-3 --out a.h5 || fail "jt a"
"$GRANPACK" generate jt --n 1500 --seed 8 --contraction 1e-3 --out b.h5 || fail "jt b"
[ "$(sha256sum < a.h5)" = "$(sha256sum < b.h5)" ] || fail "same seed gave different bytes"
"$GRANPACK" generate jt --n 1500 --seed 9 --contraction 1e-3 --out c.h5 || fail "jt c"
[ "$(sha256sum < a.h5)" != "$(sha256sum < c.h5)" ] || fail "different seeds gave the same bytes"

# JSON keys, in order, and the same values as the stored summary.
json=$("$GRANPACK" generate jt --n 1500 --seed 8 --contraction 1e-3 --out d.h5 --json 2> stderr.txt) || fail "jt json"
[ "$(sha256sum < a.h5)" = "$(sha256sum < d.h5)" ] || fail "--json changed the stored bytes"
[ ! -s stderr.txt ] || fail "a contracting run wrote to stderr (not a terminal): $(cat stderr.txt)"
keys=$(echo "$json" | grep -o '"[a-z_]*":' | tr -d '":' | tr '\n' ' ')
[ "$keys" = "packing_fraction iterations min_distance contraction seed n crystalline_fraction contracted list_builds wall_seconds " ] ||
  fail "JSON keys: $keys"
echo "$json" | grep -q '"contracted": true' || fail "default run not contracted: $json"
echo "$json" | grep -q '"n": 1500, ' || fail "n: $json"
echo "$json" | grep -q '"contraction": 0.001, ' || fail "contraction: $json"
info=$("$GRANPACK" info a.h5 --json) || fail "info"
echo "$info" | grep -q '"generator": "jt"' || fail "generator: $info"
for key in packing_fraction iterations min_distance crystalline_fraction; do
  stored=$(echo "$info" | sed "s/.*\"summary\": {.*\"$key\": \([^,}]*\).*/\1/")
  printed=$(echo "$json" | sed "s/.*\"$key\": \([^,}]*\).*/\1/")
  [ "$stored" = "$printed" ] || fail "summary $key $stored != JSON $printed"
done
echo "$info" | grep -q '"contracted": 1}' || fail "stored contracted is not 1: $info"
phi=$(echo "$json" | sed 's/.*"packing_fraction": \([^,]*\),.*/\1/')
awk -v p="$phi" 'BEGIN {exit !(p > 0.6 && p < 0.64)}' || fail "C = 1e-3 packing fraction $phi outside (0.6, 0.64)"
dmin=$(echo "$info" | sed 's/.*"min_distance": \([^,]*\),.*/\1/')
awk -v d="$dmin" 'BEGIN {exit !(d >= 1 - 1e-12 && d <= 1 + 1e-12)}' || fail "min distance $dmin is not 1"
# provenance: every parameter, nothing that changes between runs
for key in '"n": 1500' '"seed": 8' '"contraction": 0.001' '"initial_fraction": 0.7' '"schedule": ' '"moves": '; do
  echo "$info" | grep -q "$key" || fail "provenance lacks $key"
done
echo "$info" | grep -q "$(pwd)" && fail "an absolute path is stored"

# PHI0 below what the contraction reaches: a warning (one line), contracted false / 0, phi >= PHI0.
json=$("$GRANPACK" generate jt --n 1500 --seed 8 --initial-fraction 0.35 --out low.h5 --json 2> stderr.txt) ||
  fail "low PHI0 run failed"
[ "$(wc -l < stderr.txt)" -eq 1 ] && grep -q '^granpack generate jt: warning: .*contracted = false' stderr.txt ||
  fail "low PHI0 warning: $(cat stderr.txt)"
echo "$json" | grep -q '"contracted": false' || fail "low PHI0 JSON: $json"
"$GRANPACK" info low.h5 --json | grep -q '"contracted": 0}' || fail "low PHI0 stored contracted is not 0"
phi=$(echo "$json" | sed 's/.*"packing_fraction": \([^,]*\),.*/\1/')
awk -v p="$phi" 'BEGIN {exit !(p >= 0.35 * (1 - 1e-14) && p < 0.36)}' || fail "low PHI0 packing fraction $phi"
finish
