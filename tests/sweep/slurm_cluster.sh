#!/usr/bin/env bash
# Starts a one-node Slurm on this machine for the tests: munged, slurmctld and slurmd, each
# with its own files in $1 (nothing of the system's configuration is touched). Source it:
#   . slurm_cluster.sh <work dir>   then  slurm_cluster_start || exit 77;  slurm_cluster_stop
# Sets SLURM_CONF for the client commands. Returns 1 with a reason on stderr when Slurm
# cannot start here (not installed, not root, no munge).
slurm_dir="$1"

slurm_cluster_stop() {
  for f in "$slurm_dir"/slurmd.pid "$slurm_dir"/slurmctld.pid "$slurm_dir"/munged.pid; do
    [ -s "$f" ] && kill "$(cat "$f")" 2>/dev/null || true
  done
  sleep 0.5
}

slurm_cluster_start() {
  local tool
  for tool in munged slurmctld slurmd sbatch squeue sinfo scancel; do
    command -v "$tool" >/dev/null 2>&1 || PATH="$PATH:/usr/sbin"
    command -v "$tool" >/dev/null 2>&1 || { echo "SKIP: $tool is not installed (Debian: slurmctld slurmd slurm-client munge)" >&2; return 1; }
  done
  [ "$(id -u)" -eq 0 ] || { echo "SKIP: starting slurmd needs root" >&2; return 1; }
  mkdir -p "$slurm_dir"/state "$slurm_dir"/spool
  local host; host=$(hostname -s)
  # Ports from the process id, so that two test runs on one machine do not meet.
  local port=$((20000 + ($$ % 20000)))
  dd if=/dev/urandom of="$slurm_dir/munge.key" bs=1024 count=1 status=none
  chmod 0400 "$slurm_dir/munge.key"
  munged --force --key-file="$slurm_dir/munge.key" --socket="$slurm_dir/munge.socket" \
    --pid-file="$slurm_dir/munged.pid" --log-file="$slurm_dir/munged.log" --seed-file="$slurm_dir/munged.seed" \
    || { echo "SKIP: munged did not start (see $slurm_dir/munged.log)" >&2; return 1; }
  cat > "$slurm_dir/slurm.conf" <<CONF
ClusterName=pnlidar-test
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$slurm_dir/munge.socket
CredType=cred/munge
StateSaveLocation=$slurm_dir/state
SlurmdSpoolDir=$slurm_dir/spool
SlurmctldPidFile=$slurm_dir/slurmctld.pid
SlurmdPidFile=$slurm_dir/slurmd.pid
SlurmctldLogFile=$slurm_dir/slurmctld.log
SlurmdLogFile=$slurm_dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
MinJobAge=30
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF="$slurm_dir/slurm.conf"
  slurmctld -i || { echo "SKIP: slurmctld did not start (see $slurm_dir/slurmctld.log)" >&2; return 1; }
  slurmd || { echo "SKIP: slurmd did not start (see $slurm_dir/slurmd.log)" >&2; return 1; }
  local i
  for i in $(seq 1 60); do
    if sinfo -h -o "%t" 2>/dev/null | grep -Eq "^idle"; then return 0; fi
    sleep 0.5
  done
  echo "SKIP: the Slurm node did not come up in 30 s: $(sinfo 2>&1 | tail -2); $(tail -3 "$slurm_dir/slurmd.log" 2>/dev/null)" >&2
  return 1
}
