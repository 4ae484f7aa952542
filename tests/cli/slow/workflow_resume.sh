#!/bin/bash
# Resuming an interrupted workflow run, on a private copy of the workflow (so the repository's results/ is
# untouched), with the real granpack (slow: it makes three packings of 2e6 Poisson points, so that the kill
# lands inside a job):
#  - a run killed mid-job (SIGKILL of snakemake and its job, as a crash) leaves nothing trusted: after
#    snakemake --unlock the rerun redoes the incomplete job, every sidecar verifies, no temporary is left;
#  - after Ctrl-C, whatever is left verifies and the next run completes.
source "$(dirname "$0")/../lib.bash"
SMK=(snakemake --profile workflow/profiles/local --cores 2)
mkdir -p repo/build/bin
cp -r "$SRC/workflow" "$SRC/figures" "$SRC/paper" "$SRC/data" "$SRC/CMakeLists.txt" repo/
mkdir -p repo/src
cp "$GRANPACK" repo/build/bin/granpack   # after the sources: newer, so the workflow does not rebuild it
cd repo
rm -rf results .snakemake

# 1. Kill a run in the middle of a job (as a crash: SIGKILL to snakemake and the job), then resume.
big=results/packings/poisson/n2000000/r1.h5
setsid "${SMK[@]}" "$big" > run1.txt 2>&1 &
leader=$!
for _ in $(seq 600); do compgen -G "$big.tmp.*" > /dev/null && break; sleep 0.05; done
compgen -G "$big.tmp.*" > /dev/null || fail "the job never started writing (cannot test the kill)"
kill -KILL -- -"$leader" 2>/dev/null
wait "$leader" 2>/dev/null
[ ! -e "$big" ] || fail "a killed job left its output under the real name"
[ ! -e results/sha256/packings/poisson/n2000000/r1.sha256 ] || fail "a killed job left a sidecar"
# The worst moment: the output already renamed into place, the sidecar not yet written. Snakemake marked
# the output incomplete when the job started, so the rerun must redo it, not trust it.
echo "half-written" > "$big"
# A crashed snakemake leaves its lock: a new run is refused until it is released (docs/workflow.md).
"${SMK[@]}" "$big" > run2.txt 2>&1 && fail "a run started while the crashed run's lock was held"
grep -q "LockException" run2.txt || fail "the refusal is not snakemake's lock: $(tail -3 run2.txt)"
expect_ok "unlock after the crash" "${SMK[@]}" --unlock
expect_ok "the rerun after the kill completes" "${SMK[@]}" "$big"
expect_ok "the rerun replaced the untrusted output" "$GRANPACK" info "$big"

# 2. Ctrl-C (SIGINT to snakemake; it runs each job in its own process group) mid-job: snakemake 7.21 lets
# the running job finish and records it. Either way, what is there must verify and the next run completes.
big2=results/packings/poisson/n2000000/r2.h5
"${SMK[@]}" "$big2" > run3.txt 2>&1 &
pid=$!
for _ in $(seq 600); do compgen -G "$big2.tmp.*" > /dev/null && break; sleep 0.05; done
kill -INT "$pid"
wait "$pid" 2>/dev/null
if [ -e "$big2" ]; then
  "$SRC/workflow/scripts/sums.sh" check results/sha256/packings/poisson/n2000000/r2.sha256 \
    || fail "the output left after Ctrl-C does not match its sidecar"
fi
expect_ok "the run after Ctrl-C completes" "${SMK[@]}" "$big2"
expect_ok "every sidecar verifies after the reruns" workflow/scripts/verify.sh --sidecars
finish
