#!/bin/bash
# make bench: runs every tests/bench/bench_*.sh section with the granpack binary, each writing its own
# machine-readable TSV into results/timing/bench/<section>.tsv, and prints a short table. Timings live in
# results/timing/, outside the checksummed manifest; the cost section also refits workflow/config/cost_model.yaml. Usage: tests/bench/run.sh build/bin/granpack [SECTION...]
set -euo pipefail
GRANPACK=$(realpath "$1"); shift
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
BENCH_BIN=$(dirname "$GRANPACK")/../bench
OUT=$ROOT/results/timing/bench
mkdir -p "$OUT"
export GRANPACK BENCH_BIN OUT ROOT
{
  printf 'key\tvalue\n'
  printf 'host_cpu\t%s\n' "$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
  printf 'cores\t%s\n' "$(nproc)"
  printf 'commit\t%s\n' "$(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo unknown)"
  printf 'date\t%s\n' "$(date -u +%Y-%m-%dT%H:%M:%SZ)"
  printf 'load_average\t%s\n' "$(cut -d' ' -f1-3 /proc/loadavg)"
  "$BENCH_BIN/bench_util_calibrate" | awk -F'\t' '{print $1 "\t" $2}'
} > "$OUT/machine.tsv"
column -t -s $'\t' "$OUT/machine.tsv"
sections=("$@")
if [ ${#sections[@]} -eq 0 ]; then
  for f in "$ROOT"/tests/bench/bench_*.sh; do sections+=("$(basename "$f" .sh | sed 's/^bench_//')"); done
fi
for s in "${sections[@]}"; do
  echo; echo "== $s"
  bash "$ROOT/tests/bench/bench_$s.sh" > "$OUT/$s.tsv"
  column -t -s $'\t' "$OUT/$s.tsv"
  # The cost section's product: the cost model the workflow reads (committed; README "Sizing").
  if [ "$s" = cost ]; then
    /usr/bin/python3 "$ROOT/tests/bench/fit_cost.py" "$OUT/cost.tsv" "$OUT/machine.tsv" "$ROOT/workflow/config/cost_model.yaml"
    echo "cost model refitted: workflow/config/cost_model.yaml"
  fi
done
