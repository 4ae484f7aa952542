# generate ls: same seed, same bytes (jammed and arrested runs); another seed, other bytes; the stored summary
# holds what the JSON reports, minus the timings.
source "$(dirname "$0")/lib.bash"
for args in "--growth-rate 0.2" "--growth-rate 0.05 --target-fraction 0.4 --equilibrate-time 0.5"; do
  "$GRANPACK" generate ls --n 400 --seed 5 $args --out a.h5 --json > a.json || fail "run a ($args)"
  "$GRANPACK" generate ls --n 400 --seed 5 $args --out b.h5 > /dev/null || fail "run b ($args)"
  [ "$(sha256sum < a.h5)" = "$(sha256sum < b.h5)" ] || fail "same seed gave different bytes ($args)"
  "$GRANPACK" generate ls --n 400 --seed 6 $args --out c.h5 > /dev/null || fail "run c ($args)"
  [ "$(sha256sum < a.h5)" != "$(sha256sum < c.h5)" ] || fail "different seeds gave the same bytes ($args)"
  for key in packing_fraction reduced_pressure collisions events simulated_time growth_rate gamma seed n \
             backbone_size backbone_mean_contacts min_distance wall_seconds collisions_per_second; do
    grep -q "\"$key\": " a.json || fail "JSON lacks $key ($args)"
  done
  "$GRANPACK" info a.h5 --json > info.json || fail "info ($args)"
  grep -q '"generator": "ls"' info.json || fail "provenance generator ($args)"
  grep -q 'wall_seconds' info.json && fail "timings stored in the file ($args)"
done
grep -q '"stop_reason": "target_fraction"' a.json || fail "arrested run did not stop at the target"
echo "ok: determinism"
finish
