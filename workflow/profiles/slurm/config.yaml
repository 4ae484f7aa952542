# Snakemake 7 profile for a SLURM cluster (the paper profile is meant for one):
#   snakemake --profile workflow/profiles/slurm figures --config profile=paper
# Each job is one sbatch with the threads, memory (mem_mb) and time limit (runtime, minutes) its rule
# declares from the cost model (workflow/config/cost_model.yaml, fitted by make bench; docs/cluster.md); aggregation
# and plotting run on the submitting node (localrules). Add --use-singularity where the Debian packages are
# not installed (workflow/envs/granpack.def).
cluster: >-
  mkdir -p results/logs/slurm &&
  sbatch --parsable --job-name=granpack.{rule} --cpus-per-task={threads}
  --mem={resources.mem_mb} --time={resources.runtime}
  --output=results/logs/slurm/{rule}.%j.out
cluster-status: workflow/profiles/slurm/status.py
cluster-cancel: scancel
jobs: 400
local-cores: 2
latency-wait: 120
max-jobs-per-second: 10
max-status-checks-per-second: 2
restart-times: 1
rerun-incomplete: true
keep-going: true
default-resources: [mem_mb=1000, runtime=10]
# The per-packing analyses take seconds: run up to 100 of them in one allocation. `cores` caps the CPUs one
# job asks for (in cluster mode it limits nothing else): a group's analyses run 2 at a time, the rest of its
# layers in series (its time limit is their sum), so that a group fits any node. Raise it with --cores N.
groups: [voronoi=analyze, cna=analyze, volumes_text=analyze]
group-components: [analyze=100]
cores: 2
# The greedy job selector (see workflow/profiles/local): with hundreds of jobs ready the ILP solve between
# submissions only delays them.
scheduler: greedy
