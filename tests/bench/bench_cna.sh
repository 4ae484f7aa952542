#!/bin/bash
# Common-neighbour pairs/s at N = 1e4, 1e5, 1e6 on uniform points at a packing's number density (1.15 per
# d^3), on jittered FCC at packing fraction 0.6 (12 neighbours within 1.255 d) and on Jodrey-Tory packings
# (granpack generate jt --contraction 0.001: packing fraction 0.61-0.62, 11 neighbours within 1.255 d), at
# the paper's cutoff and over the 8-cutoff sweep 1.05..1.4. TSV on stdout; run by tests/bench/run.sh (env
# GRANPACK, BENCH_BIN). KINDS (default "poisson fcc jt") and SIZES select the cases.
#   cli_*       granpack cna F.h5 --json: the whole command (reading and validating F.h5, the analysis, JSON)
#   engine_*    common_neighbours() on points in memory: grid, search, triangles, histograms
#   search_*    the cell grid and forward pair search alone (at the largest cutoff)
#   baseline_*  the obvious method in the same run: per cutoff, sorted std::vector neighbour lists and a merge
#               intersection per pair (checked to give the engine's counts)
# seconds: CPU time (user + sys), the least of REPEATS runs (BASELINE_REPEATS for the slow baseline); pairs:
# counted pairs summed over the cutoffs (search_*: the pairs found at the largest cutoff);
# peak_mib: peak resident memory of the process; load: the 1-minute load average when measured (2 cores).
set -euo pipefail
: "${GRANPACK:?}" "${BENCH_BIN:?}"
REPEATS=${REPEATS:-3}
BASELINE_REPEATS=${BASELINE_REPEATS:-1}
SIZES=${SIZES:-"10000 100000 1000000"}
KINDS=${KINDS:-"poisson fcc jt"}
SWEEP=1.05,1.1,1.15,1.2,1.25,1.3,1.35,1.4
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
load() { cut -d' ' -f1 /proc/loadavg; }

printf 'case\tn\tcutoffs\tseconds\tpairs\tpairs_per_second\tpeak_mib\twall_seconds\tuser_seconds\tsys_seconds\tload\n'
for n in $SIZES; do
  for kind in $KINDS; do
    f=$TMP/$kind-$n.h5
    if [ "$kind" = jt ]; then
      "$GRANPACK" generate jt --n "$n" --seed 1 --contraction 0.001 --out "$f" > /dev/null
    else
      "$BENCH_BIN/bench_analyze_cna" points "$kind" "$n" "$f"
    fi
    grains=$("$GRANPACK" info "$f" --json | sed 's/^{"n": \([0-9]*\),.*/\1/')
    for cutoffs in 1.255 $SWEEP; do
      m=$(echo "$cutoffs" | tr ',' '\n' | wc -l)
      best=""
      for _ in $(seq "$REPEATS"); do
        /usr/bin/time -f '%e %U %S %M' -o "$TMP/time" "$GRANPACK" cna "$f" --cutoff "$cutoffs" --json > "$TMP/json"
        read -r wall user sys kib < "$TMP/time"
        cpu=$(awk -v u="$user" -v s="$sys" 'BEGIN {printf "%.2f", u + s}')
        if [ -z "$best" ] || awk -v a="$cpu" -v b="${best%% *}" 'BEGIN {exit !(a < b)}'; then
          best="$cpu $wall $user $sys $kib $(load)"
        fi
      done
      read -r cpu wall user sys kib ld <<< "$best"
      pairs=$(grep -o '"pairs": [0-9]*' "$TMP/json" | awk '{s += $2} END {print s}')
      awk -v c="cli_$kind" -v n="$grains" -v m="$m" -v s="$cpu" -v p="$pairs" -v k="$kib" -v w="$wall" \
        -v u="$user" -v y="$sys" -v l="$ld" \
        'BEGIN {printf "%s\t%s\t%s\t%s\t%s\t%.4g\t%.1f\t%s\t%s\t%s\t%s\n", c, n, m, s, p, p / s, k / 1024, w, u, y, l}'
      for method in engine search baseline; do
        best=""
        reps=$REPEATS
        [ "$method" = baseline ] && reps=$BASELINE_REPEATS
        for _ in $(seq "$reps"); do
          row=$("$BENCH_BIN/bench_analyze_cna" run "$kind" "$f" "$cutoffs" "$method")
          s=$(echo "$row" | cut -f4)
          b=$(echo "$best" | cut -f4)
          if [ -z "$best" ] || awk -v a="$s" -v b="$b" 'BEGIN {exit !(a < b)}'; then best=$row; fi
        done
        printf '%s\t\t\t\t%s\n' "$best" "$(load)"
      done
    done
  done
done
