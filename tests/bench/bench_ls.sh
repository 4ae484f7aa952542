#!/bin/bash
# make bench section "ls": the Lubachevsky-Stillinger generator. Prints TSV on stdout:
#  - rate: collisions and events per CPU second, CPU seconds, peak memory, collisions needed to jam, for
#    N = 1e3, 1e4, 1e5 and several growth rates (one seed each; CPU time from getrusage in-process);
#  - scaling: collisions per grain needed to jam against G (a fit over the rate rows; flat in N);
#  - calendar: the event calendars (binary heap, tournament tree, calendar queue) on the same run (identical
#    event order, so only the time differs);
#  - target: CPU time to jam N = 1e4 at G = 0.0232 against the reference code's 43 s on this machine type
#    (issue 3: target ratio <= 0.5, reaching phi 0.629 +- 0.004), and collisions/s against its 2.0-2.6e5;
#  - calibration: the machine-speed loop and the memory latency (bench_util_calibrate), so that runs on other
#    (or loaded) machines can be compared; rates at N = 1e5 follow the latency more than the loop.
# Env: BENCH_BIN (build/bench), ROOT. LS_BENCH_QUICK=1 skips the N = 1e5 runs.
set -euo pipefail
BENCH_BIN=${BENCH_BIN:-$(dirname "$0")/../../build/bench}
RUN="$BENCH_BIN/bench_generate_ls_run"
REFERENCE_CPU_SECONDS=43        # Skoge/Donev code, N = 1e4, G = 0.0232, these machines (issue 3)
REFERENCE_RATE=230000           # its collisions per CPU second, 2.0-2.6e5 (issue 3), mid value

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

# The target row, from a fresh run of the reference case.
load=$(cut -d' ' -f1 /proc/loadavg)
IFS=$'\t' read -r rn rg rseed reason phi coll events transfers cpu cps eps rss rebuilds <<< "$("$RUN" 10000 0.0232 1)"
awk -v phi="$phi" -v cpu="$cpu" -v cps="$cps" -v ref="$REFERENCE_CPU_SECONDS" -v refr="$REFERENCE_RATE" -v load="$load" \
  'BEGIN { printf "target\t10000\t0.0232\t0.0464\tcalendar_queue\tcpu_ratio_to_reference=%.3f\t%s\t\t\t%s\t%s\t\t\trate_ratio_to_reference=%.2f\t\t%s\n", cpu / ref, phi, cpu, cps, cps / refr, load }'
calib=$("$BENCH_BIN/bench_util_calibrate")
load=$(cut -d' ' -f1 /proc/loadavg)
printf 'calibration\t\t\t\t\titerations_per_second\t\t\t\t\t%s\t\t\t\t\t%s\n' "$(awk '$1 == "calibration_loop" {print $2}' <<< "$calib")" "$load"
printf 'calibration\t\t\t\t\tmemory_latency_ns\t\t\t\t\t%s\t\t\t\t\t%s\n' "$(awk '$1 == "memory_latency" {print $2}' <<< "$calib")" "$load"
