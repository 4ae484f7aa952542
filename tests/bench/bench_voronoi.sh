#!/bin/bash
# Voronoi benchmark (make bench; env GRANPACK, BENCH_BIN from tests/bench/run.sh). TSV on stdout, one row per
# (case, n, engine):
#   case      poisson: uniform points (granpack generate poisson's default box, phi 1e-6);
#             fcc_jitter0.05: an FCC crystal (nearest distance 1 d, phi 0.74) with every coordinate moved by
#             a uniform random amount in [-0.05, 0.05] d: packing-like density and near-degenerate geometry
#             (the LS/JT generators had not landed when this was written)
#   engine    granpack: `granpack voronoi F.h5 --out V.h5`, i.e. read and validate the HDF5 packing,
#                       tessellate, k-gamma statistics, write V.h5;
#             granpack_engine: voronoi_periodic() alone, in-process (bench_analyze_voronoi engine);
#             voro++: Debian's `voro++ -p -c "%i %v"` command line on the same points as "id x y z" text at
#                     17 digits: its text parsing, the tessellation and its text output.
#   cpu_seconds   user + system CPU time, the smallest of REPEAT runs (the machine is shared: CPU time, not
#                 wall time, and the minimum, which load can only inflate); wall_seconds of that run
#   cells_per_second  n / cpu_seconds;  peak_mib  maximum resident set (/usr/bin/time %M)
#   ratio_vs_voro     cells_per_second / voro++'s for the same case and n
#   load_average      1-minute load average when the row was measured
set -euo pipefail
: "${GRANPACK:?}" "${BENCH_BIN:?}"
SIZES=${VORONOI_BENCH_SIZES:-"10000 100000 1000000"}
REPEAT=${VORONOI_BENCH_REPEAT:-3}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
TIME=/usr/bin/time

# run_timed OUTVAR CMD...: the smallest CPU time of REPEAT runs, as "cpu wall peak_kib"
run_timed() {
  local best="" line cpu
  for ((r = 0; r < REPEAT; ++r)); do
    $TIME -f '%U %S %e %M' -o "$TMP/time.txt" "$@" > /dev/null
    line=$(awk '{printf "%.3f %.3f %d", $1 + $2, $3, $4}' "$TMP/time.txt")
    cpu=${line%% *}
    if [ -z "$best" ] || awk -v a="$cpu" -v b="${best%% *}" 'BEGIN{exit !(a < b)}'; then best=$line; fi
  done
  echo "$best"
}

printf 'case\tn\tengine\tcpu_seconds\twall_seconds\tcells_per_second\tpeak_mib\tratio_vs_voro\tload_average\n'
for case in poisson fcc; do
  label=$case
  [ "$case" = fcc ] && label=fcc_jitter0.05
  for n in $SIZES; do
    pts="$TMP/points.h5"
    n_actual=$("$BENCH_BIN/bench_analyze_voronoi" points "$case" "$n" 1 "$pts")
    L=$("$GRANPACK" info "$pts" --json | sed 's/.*"box": \([^,]*\),.*/\1/')
    "$GRANPACK" export "$pts" --out "$TMP/points.txt"
    awk '!/^#/ { print NR, $1, $2, $3 }' "$TMP/points.txt" > "$TMP/voro_in.txt"
    declare -A row=()
    row[granpack]=$(run_timed "$GRANPACK" voronoi "$pts" --out "$TMP/v.h5")
    # in-process: the engine reports its own CPU seconds (second column of its TSV row)
    best=""
    for ((r = 0; r < REPEAT; ++r)); do
      $TIME -f '%M' -o "$TMP/time.txt" "$BENCH_BIN/bench_analyze_voronoi" engine "$pts" > "$TMP/engine.tsv"
      cpu=$(awk -F'\t' 'NR == 2 { print $3 }' "$TMP/engine.tsv")
      if [ -z "$best" ] || awk -v a="$cpu" -v b="${best%% *}" 'BEGIN{exit !(a < b)}'; then
        best="$cpu $cpu $(cat "$TMP/time.txt")"
      fi
    done
    row[granpack_engine]=$best
    if command -v voro++ > /dev/null; then
      row[voro++]=$(run_timed voro++ -p -c '%i %v' 0 "$L" 0 "$L" 0 "$L" "$TMP/voro_in.txt")
    fi
    voro_rate=""
    if [ -n "${row[voro++]:-}" ]; then voro_rate=$(awk -v n="$n_actual" -v c="${row[voro++]%% *}" 'BEGIN{print n / c}'); fi
    for engine in granpack granpack_engine voro++; do
      [ -n "${row[$engine]:-}" ] || continue
      read -r cpu wall kib <<< "${row[$engine]}"
      awk -v c="$label" -v n="$n_actual" -v e="$engine" -v cpu="$cpu" -v wall="$wall" -v kib="$kib" \
          -v vr="$voro_rate" -v load="$(cut -d' ' -f1 /proc/loadavg)" 'BEGIN {
        rate = n / cpu
        ratio = vr == "" ? "NA" : sprintf("%.3f", rate / vr)
        printf "%s\t%d\t%s\t%.3f\t%.3f\t%.4g\t%.1f\t%s\t%s\n", c, n, e, cpu, wall, rate, kib / 1024, ratio, load }'
    done
    unset row
  done
done
