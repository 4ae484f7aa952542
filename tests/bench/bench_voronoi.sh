#!/bin/bash
# Voronoi benchmark (make bench; env GRANPACK, BENCH_BIN from tests/bench/run.sh). TSV on stdout, one row per
# (case, n, engine):
#   case      poisson: uniform points (granpack generate poisson's default box, phi 1e-6);
#             fcc_jitter0.05: an FCC crystal (nearest distance 1 d, phi 0.74) with every coordinate moved by
#             a uniform random amount in [-0.05, 0.05] d: packing-like density and near-degenerate geometry
#             (the LS/JT generators had not landed when this was written);
#             ls_jammed: `granpack generate ls --n N --seed 1 --growth-rate 500` (jammed at phi ~0.56, the
#             issue's jammed case), at JAMMED_SIZES only (default 10^4, 10^5: the jam of 10^6 takes too long)
#   engine    granpack: `granpack voronoi F.h5 --out V.h5`, i.e. read and validate the HDF5 packing,
#                       tessellate, k-gamma statistics, write V.h5;
#             granpack_engine: voronoi_periodic() alone, in-process (bench_analyze_voronoi engine): the
#                     clipping engine;
#             granpack_delaunay: voronoi_periodic_delaunay() alone, in-process (bench_analyze_voronoi
#                     delaunay): the Delaunay engine with its ghost layer, kept as the clipping engine's check;
#             voro++: Debian's `voro++ -p -c "%i %v"` command line on the same points as "id x y z" text at
#                     17 digits: its text parsing, the tessellation and its text output.
#   cpu_seconds   user + system CPU time, the smallest of REPEAT interleaved runs (the machine is shared: CPU
#                 time, not wall time, and the minimum, which load can only inflate); wall_seconds of that run
#   cells_per_second  n / cpu_seconds;  peak_mib  maximum resident set (/usr/bin/time %M)
#   ratio_vs_voro     cells_per_second / voro++'s for the same case and n (best runs of each)
#   paired_speedup    granpack rows: the median over the interleaved repeats of voro++'s CPU s / granpack's
#                     in the same repeat (less sensitive to load drifting between repeats)
#   load_average      1-minute load average when the row was measured
set -euo pipefail
: "${GRANPACK:?}" "${BENCH_BIN:?}"
SIZES=${VORONOI_BENCH_SIZES:-"10000 100000 1000000"}
JAMMED_SIZES=${VORONOI_BENCH_JAMMED_SIZES:-"10000 100000"}
REPEAT=${VORONOI_BENCH_REPEAT:-3}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
TIME=/usr/bin/time

# timed CMD...: one run's "cpu wall peak_kib"
timed() {
  $TIME -f '%U %S %e %M' -o "$TMP/time.txt" "$@" > /dev/null
  awk '{printf "%.3f %.3f %d", $1 + $2, $3, $4}' "$TMP/time.txt"
}
# keep_best VAR LINE: VAR becomes LINE if VAR is empty or LINE's first field (CPU s) is smaller
keep_best() {
  local -n best_ref=$1
  if [ -z "$best_ref" ] || awk -v a="${2%% *}" -v b="${best_ref%% *}" 'BEGIN{exit !(a < b)}'; then best_ref=$2; fi
}

printf 'case\tn\tengine\tcpu_seconds\twall_seconds\tcells_per_second\tpeak_mib\tratio_vs_voro\tpaired_speedup\tload_average\n'
for case in poisson fcc ls_jammed; do
  label=$case sizes=$SIZES
  [ "$case" = fcc ] && label=fcc_jitter0.05
  [ "$case" = ls_jammed ] && sizes=$JAMMED_SIZES
  for n in $sizes; do
    pts="$TMP/points.h5"
    if [ "$case" = ls_jammed ]; then
      "$GRANPACK" generate ls --n "$n" --seed 1 --growth-rate 500 --out "$pts" > /dev/null
      n_actual=$n
    else
      n_actual=$("$BENCH_BIN/bench_analyze_voronoi" points "$case" "$n" 1 "$pts")
    fi
    L=$("$GRANPACK" info "$pts" --json | sed 's/.*"box": \([^,]*\),.*/\1/')
    "$GRANPACK" export "$pts" --out "$TMP/points.txt"
    awk '!/^#/ { print NR, $1, $2, $3 }' "$TMP/points.txt" > "$TMP/voro_in.txt"
    # Interleaved repeats (granpack, its engine in-process, the Delaunay engine in-process, voro++), so that
    # load drifts hit all alike; the engines report their own CPU seconds (third column of their TSV rows).
    declare -A row=()
    speedups=()
    have_voro=0
    command -v voro++ > /dev/null && have_voro=1
    for ((r = 0; r < REPEAT; ++r)); do
      g=$(timed "$GRANPACK" voronoi "$pts" --out "$TMP/v.h5")
      keep_best "row[granpack]" "$g"
      $TIME -f '%M' -o "$TMP/time.txt" "$BENCH_BIN/bench_analyze_voronoi" engine "$pts" > "$TMP/engine.tsv"
      cpu=$(awk -F'\t' 'NR == 2 { print $3 }' "$TMP/engine.tsv")
      keep_best "row[granpack_engine]" "$cpu $cpu $(cat "$TMP/time.txt")"
      $TIME -f '%M' -o "$TMP/time.txt" "$BENCH_BIN/bench_analyze_voronoi" delaunay "$pts" > "$TMP/dt.tsv"
      cpu=$(awk -F'\t' 'NR == 2 { print $3 }' "$TMP/dt.tsv")
      keep_best "row[granpack_delaunay]" "$cpu $cpu $(cat "$TMP/time.txt")"
      if [ "$have_voro" = 1 ]; then
        v=$(timed voro++ -p -c '%i %v' 0 "$L" 0 "$L" 0 "$L" "$TMP/voro_in.txt")
        keep_best "row[voro++]" "$v"
        speedups+=("$(awk -v a="${v%% *}" -v b="${g%% *}" 'BEGIN {print a / b}')")
      fi
    done
    paired=NA
    if [ ${#speedups[@]} -gt 0 ]; then
      paired=$(printf '%s\n' "${speedups[@]}" | sort -g | awk '{x[NR] = $1} END {printf "%.3f", NR % 2 ? x[(NR + 1) / 2] : (x[NR / 2] + x[NR / 2 + 1]) / 2}')
    fi
    voro_rate=""
    if [ -n "${row[voro++]:-}" ]; then voro_rate=$(awk -v n="$n_actual" -v c="${row[voro++]%% *}" 'BEGIN{print n / c}'); fi
    for engine in granpack granpack_engine granpack_delaunay voro++; do
      [ -n "${row[$engine]:-}" ] || continue
      read -r cpu wall kib <<< "${row[$engine]}"
      pm=NA
      [ "$engine" = granpack ] && pm=$paired
      awk -v c="$label" -v n="$n_actual" -v e="$engine" -v cpu="$cpu" -v wall="$wall" -v kib="$kib" \
          -v vr="$voro_rate" -v pm="$pm" -v load="$(cut -d' ' -f1 /proc/loadavg)" 'BEGIN {
        rate = n / cpu
        ratio = vr == "" ? "NA" : sprintf("%.3f", rate / vr)
        printf "%s\t%d\t%s\t%.3f\t%.3f\t%.4g\t%.1f\t%s\t%s\t%s\n", c, n, e, cpu, wall, rate, kib / 1024, ratio, pm, load }'
    done
    unset row
  done
done
