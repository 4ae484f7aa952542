#!/bin/bash
# The SLURM profile's status.py with accounting off (sacct answers nothing), against stand-ins for sacct and
# scontrol on PATH: a known job maps to running / success / failed by its state, a job the controller has
# forgotten (invalid job id) is failed, never running, and a controller that does not answer means "ask
# again" (running). tests/cluster/slurm_local.sh checks the same against a real SLURM (slow).
source "$(dirname "$0")/lib.bash"
STATUS=$SRC/workflow/profiles/slurm/status.py
mkdir bin
cat > bin/sacct <<'S'
#!/bin/bash
echo "Slurm accounting storage is disabled" >&2; exit 1
S
cat > bin/scontrol <<'S'
#!/bin/bash
case $FAKE in
  forgotten) echo "slurm_load_jobs error: Invalid job id specified" >&2; exit 1 ;;
  down) echo "slurm_load_jobs error: Unable to contact slurm controller (connect failure)" >&2; exit 1 ;;
  *) echo "JobId=$3 JobName=granpack.x"; echo "   JobState=$FAKE Reason=None Dependency=(null)" ;;
esac
S
chmod +x bin/sacct bin/scontrol
export PATH=$PWD/bin:$PATH
check() {  # check FAKE EXPECTED
  local got; got=$(FAKE=$1 "$STATUS" "42;cluster") || { fail "status.py exited non-zero for $1"; return; }
  [ "$got" = "$2" ] && echo "ok: $1 -> $got" || fail "$1: status.py says '$got', expected '$2'"
}
check PENDING running
check RUNNING running
check COMPLETED success
check CANCELLED failed
check TIMEOUT failed
check OUT_OF_MEMORY failed
check forgotten failed
check down running
finish
