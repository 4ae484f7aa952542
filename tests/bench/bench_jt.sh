#!/bin/bash
# Modified Jodrey-Tory generator: CPU time to reach phi >= 0.646 at N = 10^4 against the peer, final phi and
# crystallinity against the contraction rate, and cost against N. TSV on stdout; run by tests/bench/run.sh
# (env GRANPACK). Every row is one `granpack generate jt ... --json` run, single-threaded.
#   target     N = 10^4 at the rate chosen for phi >= 0.646 (TARGET_C), seeds 1..TARGET_SEEDS
#   rate       N = 10^4, one seed, over RATES: final phi and crystalline fraction against C
#   size       N = 10^3, 3 10^3, 10^4 (SIZES) at TARGET_C: cost against N
# seconds: CPU time (user + sys) of the whole command; per_sphere_sweep_ns: seconds / (n * iterations);
# reached: 1 if phi >= 0.646; load: 1-minute load average (2 cores). No peer runs here (packing-generation's
# force-biased and Jodrey-Tory runs would need its own build and configuration files), so the tables say
# "not measured" rather than repeat a figure recorded on another day.
# results/timing/bench/machine.tsv holds the calibration loop for comparing machines.
set -euo pipefail
: "${GRANPACK:?}"
TARGET_C=${TARGET_C:-5e-6}
TARGET_SEEDS=${TARGET_SEEDS:-3}
RATES=${RATES:-"1e-2 1e-3 1e-4 1e-5 5e-6 2e-6"}
SIZES=${SIZES:-"1000 3000 10000"}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

field() { sed "s/.*\"$1\": \([^,}]*\).*/\1/" "$TMP/json"; }

run() {  # run CASE N C SEED
  local name=$1 n=$2 c=$3 seed=$4
  local load; load=$(cut -d' ' -f1 /proc/loadavg)
  /usr/bin/time -f '%e %U %S %M' -o "$TMP/time" \
    "$GRANPACK" generate jt --n "$n" --seed "$seed" --contraction "$c" --out "$TMP/p.h5" --json > "$TMP/json"
  read -r wall user sys kib < "$TMP/time"
  awk -v name="$name" -v n="$n" -v c="$c" -v seed="$seed" -v wall="$wall" -v user="$user" -v sys="$sys" \
    -v kib="$kib" -v load="$load" -v phi="$(field packing_fraction)" -v it="$(field iterations)" \
    -v cf="$(field crystalline_fraction)" -v builds="$(field list_builds)" \
    'BEGIN {
       s = user + sys
       printf "%s\t%d\t%s\t%d\t%.2f\t%.6f\t%.4f\t%d\t%d\t%.1f\t%d\t%.1f\t%s\t%s\n", name, n, c, seed,
         s, phi, cf, it, builds, 1e9 * s / (n * it), (phi >= 0.646), kib / 1024, wall, load
     }'
}

printf 'case\tn\tcontraction\tseed\tseconds\tpacking_fraction\tcrystalline_fraction\titerations\tlist_builds'
printf '\tper_sphere_sweep_ns\treached\tpeak_mib\twall_seconds\tload\n'
for seed in $(seq "$TARGET_SEEDS"); do run target 10000 "$TARGET_C" "$seed"; done
for c in $RATES; do run rate 10000 "$c" 1; done
for n in $SIZES; do run size "$n" "$TARGET_C" 1; done
