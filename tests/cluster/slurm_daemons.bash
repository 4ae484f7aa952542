# A private single-node SLURM (munged, slurmctld, slurmd) in a temporary folder: sourced, not run.
#   slurm_start DIR   write the configuration into DIR, start the three daemons, wait until the node is idle
#   slurm_stop        stop exactly the daemons slurm_start started (their pid files), wait for them to exit
# Needs root (slurmd runs jobs as their user) and the packages of environment/cluster-packages.txt. The node's
# CPUs and memory are the machine's own (slurmd -C); the ports are picked free; state, spool, logs, the munge
# key and socket all live in DIR, so nothing of a system SLURM or munge is read or touched.
SLURM_DIR=

slurm_fail() { echo "slurm_local: $*" >&2; return 1; }

# A TCP port nobody listens on, from a range of our own.
_slurm_free_port() {
  local p
  for p in $(shuf -i 20000-39999 -n 50); do
    ss -Htln "sport = :$p" 2>/dev/null | grep -q . || { echo "$p"; return 0; }
  done
  return 1
}

slurm_start() {
  SLURM_DIR=$1
  local d=$SLURM_DIR node cpus mem ctld_port slurmd_port
  mkdir -p "$d"/{state,spool,log,munge}
  chmod 700 "$d/munge"
  node=$(hostname -s)
  read -r cpus mem < <(slurmd -C | awk '{for (i = 1; i <= NF; i++) { split($i, kv, "="); v[kv[1]] = kv[2] }}
                                        /^NodeName/ {print v["CPUs"], v["RealMemory"]}')
  [ -n "$cpus" ] && [ -n "$mem" ] || { slurm_fail "slurmd -C gave no CPUs/RealMemory"; return 1; }
  ctld_port=$(_slurm_free_port) && slurmd_port=$(_slurm_free_port) || { slurm_fail "no free port"; return 1; }
  dd if=/dev/urandom of="$d/munge/munge.key" bs=1024 count=1 status=none && chmod 400 "$d/munge/munge.key"
  cat > "$d/slurm.conf" <<CONF
ClusterName=granpack-test
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$d/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/log/slurmctld.log
SlurmdLogFile=$d/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MinJobAge=300
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
  # No cgroups: proctrack/linuxproc and task/none use none, but slurmd 22.05 still loads a cgroup plugin, and
  # autodetect picks cgroup/v2, whose init needs a writable cgroup tree (absent in a chroot or container).
  # The v1 plugin with no v1 hierarchy mounted initialises without one.
  printf 'CgroupPlugin=cgroup/v1\n' > "$d/cgroup.conf"
  export SLURM_CONF=$d/slurm.conf
  munged --force --socket="$d/munge/munge.socket" --key-file="$d/munge/munge.key" \
    --pid-file="$d/munged.pid" --log-file="$d/log/munged.log" --seed-file="$d/munge/seed" \
    || { slurm_fail "munged did not start ($(tail -n 2 "$d/log/munged.log" 2>/dev/null))"; return 1; }
  slurmctld || { slurm_fail "slurmctld did not start ($(tail -n 2 "$d/log/slurmctld.log"))"; return 1; }
  slurmd || { slurm_fail "slurmd did not start ($(tail -n 2 "$d/log/slurmd.log"))"; return 1; }
  local state
  for _ in $(seq 60); do
    state=$(sinfo -h -N -o %t 2>/dev/null)
    [ "$state" = idle ] && return 0
    sleep 1
  done
  slurm_fail "the node is not idle after 60 s (state '$state'; $(tail -n 2 "$d/log/slurmctld.log"))"
}

slurm_stop() {
  [ -n "$SLURM_DIR" ] || return 0
  local f pid
  for f in slurmd slurmctld munged; do
    [ -s "$SLURM_DIR/$f.pid" ] || continue
    pid=$(cat "$SLURM_DIR/$f.pid")
    kill -TERM "$pid" 2>/dev/null || continue
    for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -0 "$pid" 2>/dev/null && kill -KILL "$pid" 2>/dev/null
  done
  SLURM_DIR=
}
