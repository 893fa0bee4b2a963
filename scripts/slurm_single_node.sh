#!/usr/bin/env bash
# A throw-away single-node Slurm (Debian 12: slurm-wlm 22.05 + munge) for the Slurm test suite.
# Root only; no systemd, no cgroups, no accounting database: finished jobs are found through
# `scontrol` and the job-completion file (jobcomp/filetxt), as on many real clusters.
#
#   bash scripts/slurm_single_node.sh start   # install if needed, configure, start, wait for the node
#   bash scripts/slurm_single_node.sh stop    # stop the daemons this script started (pid files)
#
# SLURM_BASE (default /tmp/slurry-slurm) holds slurm.conf, state, logs, pid files and the jobcomp
# file; `start` writes $SLURM_BASE/env (export SLURM_CONF=...) for the clients. Exits non-zero,
# with the daemon logs, if Slurm does not come up.
set -euo pipefail
BASE=${SLURM_BASE:-/tmp/slurry-slurm}
export SLURM_CONF=$BASE/etc/slurm.conf

stop_daemons() {
  local pids=() f p
  for f in "$BASE/run/slurmd.pid" "$BASE/run/slurmctld.pid" /run/munge/munged.pid; do
    [ -s "$f" ] || continue
    p=$(cat "$f"); rm -f "$f"
    if kill -0 "$p" 2>/dev/null; then kill "$p"; pids+=("$p"); fi
  done
  for _ in $(seq 100); do
    local alive=0
    for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null && alive=1; done
    [ "$alive" = 0 ] && return 0
    sleep 0.1
  done
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done
}

case "${1:-start}" in
  stop) stop_daemons; exit 0 ;;
  start) ;;
  *) echo "usage: $0 start|stop" >&2; exit 1 ;;
esac
[ "$(id -u)" = 0 ] || { echo "slurm_single_node.sh: needs root (starts slurmctld, slurmd and munged)" >&2; exit 1; }

if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null || ! command -v munged >/dev/null \
   || ! command -v sbatch >/dev/null; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends slurmctld slurmd slurm-client munge >/dev/null
fi

# munge: Slurm's auth/munge talks to the default socket in /run/munge
mkdir -p /run/munge /var/lib/munge /var/log/munge /etc/munge "$BASE"/{etc,state,spool,log,run}
chown munge:munge /run/munge /var/lib/munge /var/log/munge /etc/munge
chmod 0755 /run/munge
chmod 0700 /etc/munge /var/log/munge
[ -s /etc/munge/munge.key ] || mungekey --create --keyfile=/etc/munge/munge.key
chown munge:munge /etc/munge/munge.key
chmod 0400 /etc/munge/munge.key
stop_daemons  # leftovers of an earlier start of this script
runuser -u munge -- /usr/sbin/munged --force  # pid file /run/munge/munged.pid (munge-owned)
for _ in $(seq 50); do munge -n 2>/dev/null | unmunge >/dev/null 2>&1 && break; sleep 0.1; done
munge -n | unmunge >/dev/null || { echo "munged does not answer" >&2; exit 1; }

HOST=$(hostname -s)
NODE=$(slurmd -C | head -1)  # NodeName=<host> CPUs=... RealMemory=...
cat > "$SLURM_CONF" <<EOF
ClusterName=slurrytest
SlurmctldHost=$HOST(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$BASE/log/jobcomp.txt
MailProg=/bin/true
SchedulerType=sched/backfill
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0,bf_interval=1
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MinJobAge=${SLURM_MIN_JOB_AGE:-300}
KillWait=${SLURM_KILL_WAIT:-30}
StateSaveLocation=$BASE/state
SlurmdSpoolDir=$BASE/spool
SlurmctldPidFile=$BASE/run/slurmctld.pid
SlurmdPidFile=$BASE/run/slurmd.pid
SlurmctldLogFile=$BASE/log/slurmctld.log
SlurmdLogFile=$BASE/log/slurmd.log
SlurmctldPort=6817
SlurmdPort=6818
$NODE NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP OverSubscribe=NO
EOF
echo "export SLURM_CONF=$SLURM_CONF" > "$BASE/env"

/usr/sbin/slurmctld -c  # -c: no saved jobs from an earlier start
/usr/sbin/slurmd -c
st=""
for _ in $(seq 150); do
  st=$(sinfo -h -N -o '%T' 2>/dev/null | head -1 || true)
  case "$st" in idle | mixed | allocated) break ;; esac
  sleep 0.2
done
case "$st" in
  idle | mixed | allocated) ;;
  *) echo "slurm node did not come up (state '$st')" >&2
     tail -n 20 "$BASE/log/slurmctld.log" "$BASE/log/slurmd.log" >&2 || true
     exit 1 ;;
esac
echo "slurm up: SLURM_CONF=$SLURM_CONF"
sinfo
