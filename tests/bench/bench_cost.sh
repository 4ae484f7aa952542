#!/bin/bash
# make bench section "cost": one run of every workflow job kind, as the workflow's rules run it (the same
# granpack commands), at the settings the profiles use, with GNU time (user + sys CPU, wall, peak RSS). Its
# rows are what tests/bench/fit_cost.py fits into workflow/config/cost_model.yaml, the cost model the
# workflow reads (SLURM limits, the profiles' sizes). Generators at N = COST_N (cost per grain is flat in N),
# plus one large run per generator for the memory slope; analyses on an LS and a JT packing, and on Poisson
# points. TSV on stdout; env GRANPACK. COST_QUICK=1 keeps only the cheap settings (a test of this script).
set -euo pipefail
: "${GRANPACK:?}"
N=${COST_N:-1000}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

# row KIND N PARAM PHI CMD...: run CMD under GNU time and print one TSV row.
row() {
  local kind=$1 n=$2 param=$3 phi=$4; shift 4
  local load; load=$(cut -d' ' -f1 /proc/loadavg)
  /usr/bin/time -f '%e %U %S %M' -o "$TMP/time" "$@" > /dev/null 2> "$TMP/err" \
    || { echo "bench_cost: $kind N=$n $param failed: $(tail -n 1 "$TMP/err")" >&2; exit 1; }
  read -r wall user sys kib < "$TMP/time"
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$kind" "$n" "$param" "$phi" "$wall" \
    "$(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%.2f", u + s }')" "$kib" "$load"
}
gen_ls() { row ls_jammed "$1" "$2" - "$GRANPACK" generate ls --n "$1" --seed 1 --growth-rate "$2" --out "$TMP/ls_$1_$2.h5" --json; }
gen_jt() { row jt "$1" "$2" - "$GRANPACK" generate jt --n "$1" --seed 1 --contraction "$2" --out "$TMP/jt_$1_$2.h5" --json; }

printf 'kind\tn\tparam\tphi\twall_s\tcpu_s\tmax_rss_kb\tload_average\n'
if [ "${COST_QUICK:-0}" = 1 ]; then
  ls_rates="500 0.05" lsa_fractions="0.1 0.3" jt_contractions="0.01 0.001" annealed="" big=2000
else
  ls_rates="500 0.5 0.05 0.01 0.0032 0.001 0.0003" lsa_fractions="0.1 0.3 0.45 0.55"
  jt_contractions="0.01 0.001 0.0001 0.00001 0.000001" annealed="0.00001 0.000005 0.0000025" big=10000
fi
for g in $ls_rates; do gen_ls "$N" "$g"; done
gen_ls "$big" 500
for f in $lsa_fractions; do
  row ls_arrested "$N" 0.001 "$f" "$GRANPACK" generate ls --n "$N" --seed 1 --growth-rate 0.001 \
    --target-fraction "$f" --out "$TMP/lsa.h5" --json
done
for c in $jt_contractions; do gen_jt "$N" "$c"; done
gen_jt "$big" 0.01
for c in $annealed; do
  row jt_annealed "$N" "$c" 0.85 "$GRANPACK" generate jt --n "$N" --seed 1 --contraction "$c" \
    --initial-fraction 0.85 --out "$TMP/jta.h5" --json
done
row poisson 10000 - - "$GRANPACK" generate poisson --n 10000 --seed 1 --out "$TMP/poisson.h5" --json
row poisson 100000 - - "$GRANPACK" generate poisson --n 100000 --seed 1 --out "$TMP/poisson.h5" --json
cutoffs=1.05,1.1,1.15,1.2,1.255,1.3,1.35,1.4   # the config's cna.sweep
for p in "ls_${N}_0.05" "ls_${big}_500" "jt_${N}_0.001" "jt_${big}_0.01" poisson; do
  n=$("$GRANPACK" info "$TMP/$p.h5" --json | sed 's/.*"n": *\([0-9]*\).*/\1/')
  row voronoi "$n" - - "$GRANPACK" voronoi "$TMP/$p.h5" --out "$TMP/v.h5" --json
  [ "$p" = poisson ] || row cna "$n" - - "$GRANPACK" cna "$TMP/$p.h5" --cutoff "$cutoffs" --json
done
