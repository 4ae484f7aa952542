#!/bin/bash
# make bench section "ls": the Lubachevsky-Stillinger generator. Prints TSV on stdout:
#  - rate: collisions and events per CPU second, CPU seconds, peak memory, collisions needed to jam, for
#    N = 1e3, 1e4, 1e5 and several growth rates (one seed each; CPU time from getrusage in-process);
#  - scaling: collisions per grain needed to jam against G (a fit over the rate rows; flat in N);
#  - calendar: the event calendars (binary heap, tournament tree, calendar queue) on the same run (identical
#    event order, so only the time differs);
#  - target: CPU time to jam N = 1e4 at G = 0.0232 (reaching phi 0.629 +- 0.004), and the same jam by the
#    reference code in the same run when REFERENCE_LS names its binary (row "reference"; the target row then
#    carries speedup = reference CPU s / ours); the two alternate LS_TARGET_REPEATS times (default 3), each
#    keeping its least time; without REFERENCE_LS both say not_measured (never a remembered figure);
#  - calibration: the machine-speed loop and the memory latency (bench_util_calibrate), so that runs on other
#    (or loaded) machines can be compared; rates at N = 1e5 follow the latency more than the loop.
# Env: BENCH_BIN (build/bench), ROOT. LS_BENCH_QUICK=1 skips the N = 1e5 runs. REFERENCE_LS: the 3D
# monodisperse Skoge/Donev/Stillinger/Torquato (2006) program `spheres`, built outside the repository from its
# public source by its own instructions; it is run as `spheres input` in a scratch directory, the input file in
# its "name = value" order (eventspercycle 20, N, initialpf 0, maxpf 0.74, temp 0.2 (its example; velocities
# are rescaled to <v^2> = 1 after the first cycle anyway), growthrate, maxpressure 1e12, new, write.dat,
# stats.dat), its CPU time by /usr/bin/time; it prints no collision count, so its packing fraction and its
# events (counted as ours are) come from the last line of its stats.dat (pf, pressure, energy change, events).
set -euo pipefail
BENCH_BIN=${BENCH_BIN:-$(dirname "$0")/../../build/bench}
RUN="$BENCH_BIN/bench_generate_ls_run"
TARGET_N=10000
TARGET_G=0.0232

printf 'section\tn\tgrowth_rate\tgamma\tcalendar\tstop_reason\tpacking_fraction\tcollisions\tevents\tcpu_seconds\tcollisions_per_second\tevents_per_second\tpeak_rss_kb\tcollisions_per_particle\tlist_rebuilds\tload_average\n'
row() {  # section n g calendar-flag
  local section=$1 n=$2 g=$3 flag=${4:-}
  local load; load=$(cut -d' ' -f1 /proc/loadavg)
  local out; out=$("$RUN" "$n" "$g" 1 $flag)
  IFS=$'\t' read -r rn rg rseed reason phi coll events transfers cpu cps eps rss rebuilds <<< "$out"
  local cal=calendar_queue; [ "$flag" = "--tournament" ] && cal=tournament; [ "$flag" = "--heap" ] && cal=heap
  awk -v s="$section" -v n="$rn" -v g="$rg" -v cal="$cal" -v reason="$reason" -v phi="$phi" -v c="$coll" \
      -v e="$events" -v cpu="$cpu" -v cps="$cps" -v eps="$eps" -v rss="$rss" -v rebuilds="$rebuilds" -v load="$load" \
      'BEGIN { printf "%s\t%s\t%s\t%g\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%.1f\t%s\t%s\n", s, n, g, 2 * g, cal, reason, phi, c, e, cpu, cps, eps, rss, c / n, rebuilds, load }'
}

rates=$(mktemp); trap 'rm -f "$rates"' EXIT
{
  for g in 500 5 0.5 0.05 0.0069 0.0032 0.001; do row rate 1000 "$g"; done
  for g in 500 0.5 0.05 0.0232 0.0032; do row rate 10000 "$g"; done
  if [ "${LS_BENCH_QUICK:-0}" != 1 ]; then
    for g in 500 0.05; do row rate 100000 "$g"; done
  fi
} | tee "$rates"
# The scaling law behind the cost of a profile: collisions per grain to jam, C/N = A G^-b, least squares in
# log-log over the rows with G <= 0.05 (below the kick-dominated plateau of ~270 per grain at G >= 0.5).
awk -F'\t' '$3 <= 0.05 { x = log($3); y = log($14); n++; sx += x; sy += y; sxx += x * x; sxy += x * y }
  $3 >= 0.5 { plateau += $14; m++ }
  END { b = (n * sxy - sx * sy) / (n * sxx - sx * sx); a = exp((sy - b * sx) / n);
        printf "scaling\t\t<=0.05\t\t\tcollisions_per_particle=%.4g*G^%.3f\t\t\t\t\t\t\t\t%.1f\t\t\n", a, b, plateau / m }' "$rates"
row calendar 10000 0.0232 --heap
row calendar 10000 0.0232 --tournament
row calendar 10000 0.0232

# The target row, from fresh runs of the reference case, and the reference code on the same jam: the two
# alternate LS_TARGET_REPEATS times (default 3) and each keeps its least CPU time, so that a drift of the
# shared machine's speed (docs/performance.md) hits both alike instead of making the ratio.
repeats=${LS_TARGET_REPEATS:-3}
load=$(cut -d' ' -f1 /proc/loadavg)
ref_cpu=not_measured ref_phi="" ref_events="" ref_rate="" ref_load=""
if [ -n "${REFERENCE_LS:-}" ]; then
  [ -x "$REFERENCE_LS" ] || { echo "granpack bench: REFERENCE_LS='$REFERENCE_LS' is not an executable" >&2; exit 1; }
  ref_dir=$(mktemp -d)
  printf '%s\n' "int eventspercycle = 20;" "int N = $TARGET_N;" "double initialpf = 0;" "double maxpf = 0.74;" \
    "double temp = 0.2;" "double growthrate = $TARGET_G;" "double maxpressure = 1e12;" "char* readfile = new" \
    "char* writefile = write.dat" "char* datafile = stats.dat" > "$ref_dir/input"
  ref_load=$(cut -d' ' -f1 /proc/loadavg)
fi
best=""
for ((k = 1; k <= repeats; k++)); do
  IFS=$'\t' read -r rn rg rseed reason phi coll events transfers cpu cps eps rss rebuilds <<< "$("$RUN" "$TARGET_N" "$TARGET_G" 1)"
  if [ -z "$best" ] || awk -v a="$cpu" -v b="${best%% *}" 'BEGIN {exit !(a < b)}'; then best="$cpu $cps"; fi
  if [ -n "${REFERENCE_LS:-}" ]; then
    (cd "$ref_dir" && rm -f stats.dat write.dat && /usr/bin/time -f '%U %S' -o time.txt "$REFERENCE_LS" input > stdout.txt)
    t=$(awk '{printf "%.2f", $1 + $2}' "$ref_dir/time.txt")
    read -r phi_k _ _ events_k < <(tail -n 1 "$ref_dir/stats.dat") || true
    [ -n "$events_k" ] || { echo "granpack bench: the reference wrote no stats.dat line" >&2; exit 1; }
    # It seeds from the clock, so every run is another jam: phi and events go with the time kept.
    if [ "$ref_cpu" = not_measured ] || awk -v a="$t" -v b="$ref_cpu" 'BEGIN {exit !(a < b)}'; then
      ref_cpu=$t ref_phi=$phi_k ref_events=$events_k
    fi
  fi
done
read -r cpu cps <<< "$best"  # the same jam every time (same seed): only the times differ
if [ -n "${REFERENCE_LS:-}" ]; then
  ref_rate=$(awk -v e="$ref_events" -v s="$ref_cpu" 'BEGIN {printf "%.4g", e / s}')
  rm -rf "$ref_dir"
fi
speedup=not_measured
[ "$ref_cpu" != not_measured ] && speedup=$(awk -v r="$ref_cpu" -v c="$cpu" 'BEGIN {printf "%.3f", r / c}')
awk -v phi="$phi" -v coll="$coll" -v cpu="$cpu" -v cps="$cps" -v sp="$speedup" -v load="$load" -v n="$TARGET_N" -v g="$TARGET_G" \
  'BEGIN { printf "target\t%s\t%s\t%g\tcalendar_queue\tspeedup_vs_reference=%s\t%s\t%s\t\t%s\t%s\t\t\t\t\t%s\n", n, g, 2 * g, sp, phi, coll, cpu, cps, load }'
printf 'reference\t%s\t%s\t%s\tskoge_donev_2006\t%s\t%s\t\t%s\t%s\t\t%s\t\t\t\t\t%s\n' "$TARGET_N" "$TARGET_G" \
  "$(awk -v g="$TARGET_G" 'BEGIN {print 2 * g}')" "$([ "$ref_cpu" = not_measured ] && echo not_measured || echo measured)" \
  "$ref_phi" "$ref_events" "$([ "$ref_cpu" = not_measured ] && echo "" || echo "$ref_cpu")" "$ref_rate" "$ref_load"
calib=$("$BENCH_BIN/bench_util_calibrate")
load=$(cut -d' ' -f1 /proc/loadavg)
printf 'calibration\t\t\t\t\titerations_per_second\t\t\t\t\t%s\t\t\t\t\t%s\n' "$(awk '$1 == "calibration_loop" {print $2}' <<< "$calib")" "$load"
printf 'calibration\t\t\t\t\tmemory_latency_ns\t\t\t\t\t%s\t\t\t\t\t%s\n' "$(awk '$1 == "memory_latency" {print $2}' <<< "$calib")" "$load"
