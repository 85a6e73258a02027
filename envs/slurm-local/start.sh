#!/usr/bin/env bash
# Starts a one-node SLURM 22.05 cluster on this machine (Debian 12): to run the SLURM profile for
# real before a cluster (envs/slurm-local/profile; docs/workflow.md, "On a cluster").
#   bash envs/slurm-local/start.sh          as root (or through sudo)
#   export SLURM_CONF=/tmp/chute-slurm/slurm.conf
#   sinfo; /usr/bin/snakemake --profile envs/slurm-local/profile figures --config scale=smoke
#   bash envs/slurm-local/stop.sh
# Installs the optional packages of envs/debian-packages-slurm.txt when missing (envs/setup.sh),
# writes slurm.conf for this host (CHUTE_SLURM_CPUS CPUs, default 2; partition `chute`, the
# default, with MaxTime CHUTE_SLURM_MAXTIME minutes, default 10; no accounting database: the job
# history is the jobcomp file log/jobcomp.txt and slurmctld.log), and starts munged (as the
# munge user, on its own socket and key), slurmctld and slurmd directly, as no init system may be
# running; waits until sinfo shows the node idle. Everything lives in CHUTE_SLURM_DIR (default
# /tmp/chute-slurm; envs/slurm-local/common.sh). Safe to run twice: what runs is left running.
# The daemons and the jobs inherit this script's nice value (`nice -n 5 bash start.sh`).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
# shellcheck source=envs/slurm-local/common.sh
source "$here/common.sh"

say() { echo "slurm-local: $*"; }
fail() {
  echo "slurm-local: $*" >&2
  exit 1
}

if ((EUID != 0)); then
  if command -v sudo >/dev/null 2>&1; then
    say "not root: running again through sudo"
    exec sudo --preserve-env=CHUTE_SLURM_DIR,CHUTE_SLURM_CPUS,CHUTE_SLURM_MAXTIME,CHUTE_SLURM_PORTS \
      bash "${BASH_SOURCE[0]}" "$@"
  fi
  fail "slurmd starts jobs as their users, so it runs as root: run this script as root" \
    "(no sudo here). Without root, the dry run of .ci/run (slurm-plan) is what can be checked."
fi

bash "$repo/envs/setup.sh" "$repo/envs/debian-packages-slurm.txt" ||
  fail "the SLURM packages are missing and could not be installed (envs/debian-packages-slurm.txt)"

cpus=${CHUTE_SLURM_CPUS:-2}
maxtime=${CHUTE_SLURM_MAXTIME:-10}
read -r ctld_port d_port <<<"${CHUTE_SLURM_PORTS:-6817 6818}"
export SLURM_CONF=$SLURM_LOCAL_CONF

munged_pid=$(slurm_local_munged)
ctld_pid=$(slurm_local_slurmctld)
d_pid=$(slurm_local_slurmd)
if [[ -n $munged_pid && -n $ctld_pid && -n $d_pid ]]; then
  say "already running (munged $munged_pid, slurmctld $ctld_pid, slurmd $d_pid) in $SLURM_LOCAL_DIR"
fi

# Any failure from here on stops what this call started, so a failed start leaves nothing running.
started=()
cleanup_on_failure() {
  local rc=$?
  if ((rc != 0 && ${#started[@]} > 0)); then
    echo "slurm-local: start failed (exit status $rc); stopping what it started: ${started[*]}" >&2
    bash "$here/stop.sh" >&2 || true
  fi
  exit "$rc"
}
trap cleanup_on_failure EXIT

install -d -m 0755 "$SLURM_LOCAL_DIR" "$SLURM_LOCAL_DIR/log" "$SLURM_LOCAL_DIR/ctld" "$SLURM_LOCAL_DIR/d"
install -d -m 0755 -o munge -g munge "$SLURM_LOCAL_MUNGE"

# munged: its own key and socket, so that a munged of the system (if any) is left alone.
if [[ -z $munged_pid ]]; then
  key=$SLURM_LOCAL_MUNGE/munge.key
  if [[ ! -s $key ]]; then
    runuser -u munge -- /usr/sbin/mungekey --create --keyfile="$key"
  fi
  runuser -u munge -- /usr/sbin/munged --socket="$SLURM_LOCAL_SOCKET" --key-file="$key" \
    --pid-file="$SLURM_LOCAL_MUNGE/munged.pid" --log-file="$SLURM_LOCAL_MUNGE/munged.log" \
    --seed-file="$SLURM_LOCAL_MUNGE/munged.seed" ||
    fail "munged did not start: see $SLURM_LOCAL_MUNGE/munged.log"
  started+=(munged)
  for _ in $(seq 50); do
    [[ -n $(slurm_local_munged) && -S $SLURM_LOCAL_SOCKET ]] && break
    sleep 0.1
  done
  munged_pid=$(slurm_local_munged)
  [[ -n $munged_pid ]] || fail "munged did not stay up: see $SLURM_LOCAL_MUNGE/munged.log"
  say "munged $munged_pid on $SLURM_LOCAL_SOCKET"
fi
/usr/bin/munge -n -S "$SLURM_LOCAL_SOCKET" | /usr/bin/unmunge -S "$SLURM_LOCAL_SOCKET" >/dev/null ||
  fail "munge cannot encode and decode a credential on $SLURM_LOCAL_SOCKET"

# slurm.conf: rewritten only when neither SLURM daemon runs (a running one keeps what it read).
if [[ -z $ctld_pid && -z $d_pid ]]; then
  mem=$(awk '/^MemTotal:/ { print int($2 / 1024) }' /proc/meminfo)
  cat >"$SLURM_LOCAL_CONF" <<EOF
# A one-node cluster on $SLURM_LOCAL_HOST, written by envs/slurm-local/start.sh (rewritten at
# every start; its state and logs are in $SLURM_LOCAL_DIR).
ClusterName=chute-local
SlurmctldHost=$SLURM_LOCAL_HOST(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$d_port
SlurmUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$SLURM_LOCAL_SOCKET
StateSaveLocation=$SLURM_LOCAL_DIR/ctld
SlurmdSpoolDir=$SLURM_LOCAL_DIR/d
SlurmctldPidFile=$SLURM_LOCAL_DIR/slurmctld.pid
SlurmdPidFile=$SLURM_LOCAL_DIR/slurmd.pid
SlurmctldLogFile=$SLURM_LOCAL_DIR/log/slurmctld.log
SlurmdLogFile=$SLURM_LOCAL_DIR/log/slurmd.log
SlurmctldDebug=debug
SlurmdDebug=info
# No cgroups (none may be delegated here) and no systemd: processes are tracked by parent PID.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
# One core per one-core job, memory not a consumable: at most $cpus jobs at once.
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
# No accounting database (no slurmdbd; sacct reports nothing): the history of every finished
# job is one line of the jobcomp file.
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/filetxt
JobCompLoc=$SLURM_LOCAL_DIR/log/jobcomp.txt
# A job asking for more than the partition's MaxTime is refused at submission, not left pending.
EnforcePartLimits=ALL
# SIGKILL this long after the SIGTERM of a time limit (SLURM's default).
KillWait=30
ReturnToService=2
SlurmdParameters=config_overrides
NodeName=$SLURM_LOCAL_HOST NodeAddr=127.0.0.1 NodeHostname=$SLURM_LOCAL_HOST CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=$SLURM_LOCAL_PARTITION Nodes=$SLURM_LOCAL_HOST Default=YES MaxTime=$maxtime State=UP
EOF
  say "wrote $SLURM_LOCAL_CONF ($SLURM_LOCAL_HOST, $cpus CPUs, partition $SLURM_LOCAL_PARTITION, MaxTime $maxtime min)"
fi

if [[ -z $ctld_pid ]]; then
  /usr/sbin/slurmctld -f "$SLURM_LOCAL_CONF" ||
    fail "slurmctld did not start: see $SLURM_LOCAL_DIR/log/slurmctld.log"
  started+=(slurmctld)
  for _ in $(seq 100); do
    ctld_pid=$(slurm_local_slurmctld)
    [[ -n $ctld_pid ]] && scontrol ping >/dev/null 2>&1 && break
    sleep 0.2
  done
  [[ -n $ctld_pid ]] || fail "slurmctld did not stay up: see $SLURM_LOCAL_DIR/log/slurmctld.log"
  say "slurmctld $ctld_pid"
fi

if [[ -z $d_pid ]]; then
  /usr/sbin/slurmd -f "$SLURM_LOCAL_CONF" -N "$SLURM_LOCAL_HOST" ||
    fail "slurmd did not start: see $SLURM_LOCAL_DIR/log/slurmd.log"
  started+=(slurmd)
  for _ in $(seq 50); do
    d_pid=$(slurm_local_slurmd)
    [[ -n $d_pid ]] && break
    sleep 0.2
  done
  [[ -n $d_pid ]] || fail "slurmd did not stay up: see $SLURM_LOCAL_DIR/log/slurmd.log"
  say "slurmd $d_pid"
fi

# The node registers with slurmctld and turns idle (or mixed/allocated when jobs already run).
state=
for _ in $(seq 60); do
  state=$(sinfo -h -N -n "$SLURM_LOCAL_HOST" -o %T 2>/dev/null | head -n1)
  [[ $state == idle || $state == mixed || $state == allocated ]] && break
  sleep 1
done
if [[ $state != idle && $state != mixed && $state != allocated ]]; then
  tail -n 20 "$SLURM_LOCAL_DIR/log/slurmctld.log" "$SLURM_LOCAL_DIR/log/slurmd.log" >&2 || true
  fail "the node $SLURM_LOCAL_HOST is '${state:-absent}' after 60 s, not idle (logs above)"
fi
trap - EXIT
sinfo
say "up; point the SLURM commands at it with: export SLURM_CONF=$SLURM_LOCAL_CONF"
