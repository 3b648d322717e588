#!/usr/bin/env bash
# A one-node SLURM cluster on this machine for the tests (Debian 12's slurm-wlm and munge):
#   tests/slurm_cluster.sh start DIR     writes DIR/slurm.conf, starts munged, slurmctld and slurmd,
#                                        waits until the node is idle; prints `export SLURM_CONF=...`
#   tests/slurm_cluster.sh stop DIR      stops the daemons it started
# The configuration runs in a container as root: no cgroups (proctrack/linuxproc, task/none),
# SlurmUser root, no accounting database (finished jobs stay in `scontrol show job` for an hour),
# state, spool, logs and pid files under DIR, the node's cores and 90% of its memory consumable.
set -euo pipefail
cmd=${1:?start or stop} dir=${2:?a directory for the cluster}
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)
conf=$dir/slurm.conf

stop() {  # each daemon SIGTERM, then SIGKILL if it has not gone within 15 s
  local pids=() p
  for d in slurmd slurmctld munged; do
    [ -f "$dir/$d.pid" ] && pids+=("$(cat "$dir/$d.pid")")
  done
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for _ in $(seq 30); do
    alive=0
    for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null && alive=1; done
    [ $alive -eq 0 ] && break
    sleep 0.5
  done
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done
  rm -f "$dir"/*.pid
}

if [ "$cmd" = stop ]; then
  stop
  exit 0
fi
[ "$cmd" = start ] || { echo "error: tests/slurm_cluster.sh: $cmd: start or stop" >&2; exit 1; }

for tool in munged slurmctld slurmd sbatch; do
  command -v "$tool" > /dev/null || { echo "error: tests/slurm_cluster.sh: $tool: not installed (scripts/setup installs slurm-wlm and munge)" >&2; exit 1; }
done
node=$(hostname -s)
cpus=$(nproc)
mem=$(awk '/MemTotal/ {printf "%d", $2 / 1024 * 0.9}' /proc/meminfo)
mkdir -p "$dir/state" "$dir/spool" "$dir/munge"
cat > "$conf" <<CONF
ClusterName=weirlab
SlurmctldHost=$node
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
MpiDefault=none
SwitchType=switch/none
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
SlurmctldPort=6817
SlurmdPort=6818
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
ReturnToService=2
MinJobAge=3600
KillWait=30
SchedulerType=sched/backfill
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=debug Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF

# munge: the key the package made, or one of our own
key=/etc/munge/munge.key
if [ ! -s "$key" ]; then
  mkdir -p /etc/munge
  dd if=/dev/urandom of="$key" bs=1024 count=1 status=none
  chmod 400 "$key"
fi
mkdir -p /run/munge /var/log/munge /var/lib/munge
munged --force --pid-file="$dir/munged.pid" --socket=/run/munge/munge.socket.2 --log-file="$dir/munged.log" \
  --seed-file="$dir/munge/munged.seed" 2> "$dir/munged.err" || { cat "$dir/munged.err" >&2; exit 1; }
slurmctld -f "$conf" || { tail "$dir/slurmctld.log" >&2; exit 1; }
slurmd -f "$conf" || { tail "$dir/slurmd.log" >&2; exit 1; }
export SLURM_CONF=$conf
for _ in $(seq 60); do
  state=$(sinfo -h -N -o %T 2>/dev/null | head -n 1)
  case "$state" in idle*|mixed*|allocated*) echo "export SLURM_CONF=$conf"; exit 0 ;; esac
  sleep 1
done
echo "error: tests/slurm_cluster.sh: the node did not become idle within 60 s (state: ${state:-none}); logs: $dir/slurmctld.log, $dir/slurmd.log" >&2
tail -n 20 "$dir/slurmctld.log" "$dir/slurmd.log" >&2
exit 1
