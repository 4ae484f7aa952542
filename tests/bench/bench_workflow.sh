#!/bin/bash
# The workflow's own cost per job, apart from granpack's: TSV on stdout; run by tests/bench/run.sh (env ROOT).
#   wrapper    workflow/scripts/job.sh around a command that acts as granpack --json --timing does (prints
#              a JSON line, writes its timing record), with every option a generate job uses (--stdout
#              --timing --rusage --seal --sealed), against the same command bare: REPEATS calls each,
#              interleaved
#   scheduler  snakemake on a DAG of JOBS trivial shell jobs (a line into a file), 2 cores, with the greedy
#              job selector (the profiles' choice) against the ILP one (snakemake's default with python3-pulp)
# cpu_s: user + system CPU of the whole process tree per call or per job (snakemake: minus an empty run's
# start-up); wall_s the same for wall time; load: 1-minute load average at the start of the row.
set -euo pipefail
: "${ROOT:?}"
REPEATS=${REPEATS:-40}
JOBS=${JOBS:-100}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
cd "$TMP"
# The command: a granpack-like JSON line on stdout, and its timing record in the file it is given.
cat > cmd.sh <<'SH'
printf '{"wall_seconds": 0.5}\n' > "$1"
printf '{"packing_fraction": 0.64664356214908680, "collisions": 13234207, "seed": 1}\n'
SH

# CPU and wall seconds of a command line run by bash, from GNU time: "cpu wall"
measure() {
  /usr/bin/time -f '%U %S %e' -o time.txt bash -c "$1" > /dev/null 2>&1
  awk '{printf "%.4f %.4f", $1 + $2, $3}' time.txt
}

printf 'case\tvariant\tcalls\tcpu_s\twall_s\tload\n'
load=$(cut -d' ' -f1 /proc/loadavg)
for round in 1 2; do  # interleaved halves, so a change of load hits both alike
  echo "job.sh $(measure "for i in \$(seq $((REPEATS / 2))); do '$ROOT/workflow/scripts/job.sh' --stdout o/p.json \
    --timing t/p.json --rusage r/p.tsv --seal s/p.sha256 --sealed o/p.json -- sh cmd.sh t/p.json; done")" >> wrapper.txt
  echo "bare $(measure "mkdir -p o t; for i in \$(seq $((REPEATS / 2))); do sh cmd.sh t/bare.json > o/bare.json; done")" >> wrapper.txt
done
[ -s o/p.json ] && [ -s s/p.sha256 ] && [ -s t/p.json ] || { echo "bench_workflow: job.sh wrote no output" >&2; exit 1; }
awk -v calls=$((REPEATS / 2 * 2)) -v load="$load" '{cpu[$1] += $2; wall[$1] += $3}
  END {for (v in cpu) printf "wrapper\t%s\t%d\t%.4f\t%.4f\t%s\n", v, calls, cpu[v] / calls, wall[v] / calls, load}' \
  wrapper.txt | sort -r

cat > Snakefile <<EOF
rule all:
    input: expand("out/{i}.txt", i=range(int(config.get("jobs", 0))))
rule one:
    output: "out/{i}.txt"
    shell: "echo {wildcards.i} > {output}"
EOF
for scheduler in greedy ilp; do
  load=$(cut -d' ' -f1 /proc/loadavg)
  rm -rf out .snakemake
  read -r c0 w0 <<< "$(measure "snakemake --cores 2 --scheduler $scheduler --config jobs=0 -q")"
  rm -rf out .snakemake
  read -r c w <<< "$(measure "snakemake --cores 2 --scheduler $scheduler --config jobs=$JOBS -q")"
  [ "$(ls out | wc -l)" -eq "$JOBS" ] || { echo "bench_workflow: snakemake made $(ls out | wc -l) of $JOBS files" >&2; exit 1; }
  awk -v s="$scheduler" -v jobs="$JOBS" -v c="$c" -v c0="$c0" -v w="$w" -v w0="$w0" -v load="$load" \
    'BEGIN {printf "scheduler\t%s\t%d\t%.4f\t%.4f\t%s\n", s, jobs, (c - c0) / jobs, (w - w0) / jobs, load}'
done
