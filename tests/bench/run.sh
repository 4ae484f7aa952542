#!/bin/bash
# make bench: runs every tests/bench/bench_*.sh section with the granpack binary, each writing its own
# machine-readable TSV into results/timing/bench/<section>.tsv, and prints a short table; then the current
# tables, one per engine with its peer measured in the same run: results/timing/bench/summary.tsv and
# docs/performance-tables.md (tests/bench/tables.py). The cost section also refits workflow/config/cost_model.yaml.
# Timings live in results/timing/, outside the checksummed manifest. Env: REFERENCE_LS (bench_ls.sh) and each
# section's own size and repeat settings.
# Usage: tests/bench/run.sh build/bin/granpack [SECTION...]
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
# sections.tsv: when and at which commit each section's TSV was last written (a section not re-run keeps its row)
# (settings: the sections' size and repeat overrides from the environment, if any)
head -1 "$OUT/sections.tsv" 2>/dev/null | grep -q settings ||
  printf 'section\tcommit\tdate\tload_start\tload_end\tsettings\n' > "$OUT/sections.tsv"
# (no override set: grep finds nothing, which is not a failure)
settings=$(env | { grep -E '^(SIZES|KINDS|REPEATS|JOBS|BASELINE_REPEATS|RATES|TARGET_C|TARGET_SEEDS|LS_BENCH_QUICK|LS_TARGET_REPEATS|VORONOI_BENCH_[A-Z_]+)=' || true; } |
  sort | tr '\n' ' ' | sed 's/ $//')
[ -n "${REFERENCE_LS:-}" ] && settings="$settings REFERENCE_LS set"
for s in "${sections[@]}"; do
  echo; echo "== $s"
  load_start=$(cut -d' ' -f1 /proc/loadavg)
  bash "$ROOT/tests/bench/bench_$s.sh" > "$OUT/$s.tsv.tmp"
  mv "$OUT/$s.tsv.tmp" "$OUT/$s.tsv"
  column -t -s $'\t' "$OUT/$s.tsv"
  # The cost section's product: the cost model the workflow reads (committed; docs/cluster.md).
  if [ "$s" = cost ]; then
    /usr/bin/python3 "$ROOT/tests/bench/fit_cost.py" "$OUT/cost.tsv" "$OUT/machine.tsv" "$ROOT/workflow/config/cost_model.yaml"
    echo "cost model refitted: workflow/config/cost_model.yaml"
  fi
  { awk -F'\t' -v s="$s" '$1 != s' "$OUT/sections.tsv"
    printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$s" "$(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo unknown)" \
      "$(date -u +%Y-%m-%dT%H:%M:%SZ)" "$load_start" "$(cut -d' ' -f1 /proc/loadavg)" "$settings"; } > "$OUT/sections.tsv.tmp"
  mv "$OUT/sections.tsv.tmp" "$OUT/sections.tsv"
done
# The current tables: results/timing/bench/summary.tsv and docs/performance-tables.md
/usr/bin/python3 "$ROOT/tests/bench/tables.py" "$OUT" "$ROOT/docs/performance-tables.md"
echo; echo "tables: $OUT/summary.tsv, $ROOT/docs/performance-tables.md"
