#!/bin/bash
# The SLURM profile against a real SLURM: a private single-node cluster on this machine (slurm_daemons.bash,
# accounting off), and the smoke profile run from a clean clone of the repository's HEAD through
# `--profile workflow/profiles/slurm` (every granpack job an sbatch job, the analyses as group jobs):
#  - one generate job is made long on purpose (job.sh's test-only delay) and killed with scancel while it
#    runs; the profile's restart-times resubmits it and the run completes;
#  - results/MANIFEST.sha256 must equal workflow/reference/MANIFEST.smoke.sha256 byte for byte;
#  - with accounting off, status.py calls a finished job success while the controller knows it, and failed
#    (never running) once the controller has forgotten it.
# Fails, never skips, when the packages cannot be installed or the daemons do not start. Needs root.
# usage: tests/cluster/slurm_local.sh [REPOSITORY]   (default: the repository holding this script)
set -uo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
SRC=$(cd "${1:-$HERE/../..}" && pwd)
source "$HERE/slurm_daemons.bash"
WORK=$(mktemp -d /tmp/granpack-slurm.XXXXXX)
SMK_PID=
cleanup() {
  # snakemake, told to stop, waits for its running jobs: cancel them (every job of this private cluster).
  if [ -n "$SMK_PID" ]; then
    kill -TERM "$SMK_PID" 2>/dev/null
    scancel --partition=test 2>/dev/null
    wait "$SMK_PID" 2>/dev/null
  fi
  slurm_stop
  rm -rf "$WORK"
}
trap cleanup EXIT
trap 'exit 1' INT TERM HUP
die() { echo "slurm_local: FAIL: $*" >&2; exit 1; }
start=$(date +%s)
[ "$(id -u)" = 0 ] || die "needs root (slurmd runs the jobs)"
bash "$SRC/environment/install.sh" --list cluster-packages.txt || die "cannot install environment/cluster-packages.txt"
slurm_start "$WORK/slurm" || die "the SLURM daemons did not start"
echo "slurm_local: single-node SLURM up in $(( $(date +%s) - start )) s ($(sinfo -h -N -o '%N %c CPUs %m MB'))"

git clone -q "$SRC" "$WORK/repo" || die "git clone $SRC failed"
cd "$WORK/repo"
# The image recipe names its files relative to the clone's root, wherever the clone is.
awk '/^%files/ {f = 1; next} /^%/ {f = 0} f && NF {print $1}' workflow/envs/granpack.def | while read -r p; do
  [ "${p#/}" = "$p" ] && [ -f "$p" ] || { echo "granpack.def: $p is not a file of the clone"; exit 1; }
done || die "workflow/envs/granpack.def names a file outside the clone"
# ccache, where the caller has one, shares objects with other builds (paths relative to the clone).
if [ -n "${CCACHE_DIR:-}" ] && command -v ccache >/dev/null; then
  export CMAKE_CXX_COMPILER_LAUNCHER=ccache CCACHE_BASEDIR=$WORK/repo
fi

# The job to kill: one smoke packing, paused 600 s between its command and its outputs.
victim=results/packings/ls/n250/g0.01/r1.h5
grep -q " $victim\$" workflow/reference/MANIFEST.smoke.sha256 || die "$victim is not in the smoke manifest"
export GRANPACK_TEST_DELAY_OUTPUT=$victim GRANPACK_TEST_DELAY_SECONDS=600 GRANPACK_TEST_DELAY_MARK=$WORK/delay.mark
run_start=$(date +%s)
snakemake --profile workflow/profiles/slurm figures --config profile=smoke > "$WORK/snakemake.log" 2>&1 &
SMK_PID=$!
for _ in $(seq 1200); do [ -s "$GRANPACK_TEST_DELAY_MARK" ] && break; kill -0 $SMK_PID 2>/dev/null || break; sleep 0.5; done
[ -s "$GRANPACK_TEST_DELAY_MARK" ] || die "the delayed job never started: $(tail -n 5 "$WORK/snakemake.log")"
victim_job=$(awk 'NR == 1 {print $1}' "$GRANPACK_TEST_DELAY_MARK")
[[ $victim_job =~ ^[0-9]+$ ]] || die "the delayed job did not run under SLURM (mark: $(cat "$GRANPACK_TEST_DELAY_MARK"))"
[ "$(squeue -h -j "$victim_job" -o %T)" = RUNNING ] || die "SLURM job $victim_job is not running before the kill"
sleep 2
scancel "$victim_job" || die "scancel $victim_job failed"
echo "slurm_local: scancel of SLURM job $victim_job (making $victim) $(( $(date +%s) - run_start )) s into the run"
# A job SLURM can never run (more CPUs or memory than the node has) would leave the run waiting forever:
# fail on it, and on a run longer than SLURM_TEST_TIMEOUT seconds.
while kill -0 $SMK_PID 2>/dev/null; do
  stuck=$(squeue -h -t PD -o '%i %j %r' | awk '$3 ~ /PartitionConfig|PartitionNodeLimit|Resources_unavailable|ReqNodeNotAvail/')
  [ -z "$stuck" ] || die "a job SLURM cannot run on this node: $stuck ($(scontrol show job "${stuck%% *}" | grep -o 'TRES=[^ ]*'))"
  [ $(( $(date +%s) - run_start )) -lt "${SLURM_TEST_TIMEOUT:-3600}" ] || die "the run took over ${SLURM_TEST_TIMEOUT:-3600} s"
  sleep 5
done
wait $SMK_PID
status=$?
SMK_PID=
wall=$(( $(date +%s) - run_start ))
[ $status -eq 0 ] || die "the SLURM smoke run failed (status $status): $(grep -m 3 -i error "$WORK/snakemake.log")"
grep -q finished "$GRANPACK_TEST_DELAY_MARK" && die "the delayed job finished before it was killed"
grep -q "Trying to restart job" "$WORK/snakemake.log" || die "snakemake did not restart the killed job"
[ -s "$victim" ] && workflow/scripts/sums.sh check results/sha256/packings/ls/n250/g0.01/r1.sha256 \
  || die "the killed job's packing was not remade"
submitted=$(grep -c "^Submitted .*with external jobid" "$WORK/snakemake.log")
groups=$(grep -c "^Submitted group job .*with external jobid" "$WORK/snakemake.log")
[ "$groups" -gt 0 ] || die "no group job was submitted (the analyses ran one job each)"
local_granpack=$(grep -E "^localrule (generate|voronoi|cna|stability|fcc_voro|import|volumes_text)" "$WORK/snakemake.log")
[ -z "$local_granpack" ] || die "granpack jobs ran on the submitting node: $(sort -u <<< "$local_granpack" | head -3)"
cmp results/MANIFEST.sha256 workflow/reference/MANIFEST.smoke.sha256 \
  || { /usr/bin/python3 workflow/scripts/compare_manifest.py workflow/reference/MANIFEST.smoke.sha256 \
         results/MANIFEST.sha256 >&2; die "the manifest differs from the smoke reference"; }
workflow/scripts/verify.sh > /dev/null || die "make verify fails on the SLURM run"
echo "slurm_local: smoke on SLURM: $submitted sbatch jobs ($groups group jobs), one killed and restarted," \
  "manifest equal to the reference; $wall s wall"

# Accounting is off (sacct answers nothing): a job the controller still knows is read from scontrol, and one
# it has forgotten (MinJobAge, lowered here to 2 s) is failed, not running forever.
probe=$(sbatch --parsable --output=/dev/null --wrap true) || die "sbatch of the probe job failed"
for _ in $(seq 60); do [ "$(workflow/profiles/slurm/status.py "$probe")" = running ] || break; sleep 0.5; done
[ "$(workflow/profiles/slurm/status.py "$probe")" = success ] || die "a completed job is not success"
sed -i 's/^MinJobAge=.*/MinJobAge=2/' "$SLURM_CONF" && scontrol reconfigure || die "scontrol reconfigure failed"
forgotten=
for _ in $(seq 240); do
  scontrol show job "$probe" > /dev/null 2>&1 || { forgotten=1; break; }
  sleep 1
done
[ -n "$forgotten" ] || die "the controller kept job $probe for 240 s after MinJobAge=2"
s=$(workflow/profiles/slurm/status.py "$probe")
[ "$s" = failed ] || die "status.py calls a forgotten job '$s' (must be failed)"
echo "slurm_local: status.py with accounting off: success while known, failed once forgotten"
echo "slurm_local: all passed in $(( $(date +%s) - start )) s"
