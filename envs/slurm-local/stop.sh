#!/usr/bin/env bash
# Stops the one-node cluster of envs/slurm-local/start.sh: cancels its jobs and waits for them to
# end, shuts slurmctld and slurmd down (scontrol shutdown, then SIGTERM by their pid files), stops
# its munged, and leaves nothing of it running. Only the processes named by the pid files in
# CHUTE_SLURM_DIR (and slurmstepd processes of its jobs) are signalled. Safe to run twice, and
# when nothing was started. The state and logs stay in CHUTE_SLURM_DIR (the job history).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# shellcheck source=envs/slurm-local/common.sh
source "$here/common.sh"

say() { echo "slurm-local: $*"; }

if ((EUID != 0)); then
  if command -v sudo >/dev/null 2>&1; then
    exec sudo --preserve-env=CHUTE_SLURM_DIR bash "${BASH_SOURCE[0]}" "$@"
  fi
  echo "slurm-local: the cluster's daemons run as root: run this script as root" >&2
  exit 1
fi
export SLURM_CONF=$SLURM_LOCAL_CONF

# wait_gone SECONDS PID...: true when every PID has exited within SECONDS.
wait_gone() {
  local t=$1 p left
  shift
  for _ in $(seq $((t * 5))); do
    left=0
    for p in "$@"; do [[ -d /proc/$p ]] && left=1; done
    ((left == 0)) && return 0
    sleep 0.2
  done
  return 1
}

# stop_daemon NAME PID: nothing when it has exited already, else SIGTERM, then SIGKILL after 30 s.
stop_daemon() {
  local name=$1 pid=$2
  [[ -n $pid ]] || return 0
  if [[ -d /proc/$pid ]]; then
    kill -TERM "$pid" 2>/dev/null || true
    if ! wait_gone 30 "$pid"; then
      say "$name $pid did not stop within 30 s of SIGTERM: SIGKILL"
      kill -KILL "$pid" 2>/dev/null || true
      wait_gone 5 "$pid" || true
    fi
  fi
  say "$name $pid stopped"
}

ctld=$(slurm_local_slurmctld)
d=$(slurm_local_slurmd)
munged=$(slurm_local_munged)
if [[ -z $ctld && -z $d && -z $munged && -z $(slurm_local_stepds) ]]; then
  say "nothing running (state in $SLURM_LOCAL_DIR)"
  exit 0
fi

# Jobs first: slurmstepd and the jobs' processes outlive slurmd.
if [[ -n $ctld && -n $d ]]; then
  jobs=$(squeue -h -o %i 2>/dev/null || true)
  if [[ -n $jobs ]]; then
    say "cancelling jobs: $(echo $jobs)"
    scancel $jobs 2>/dev/null || true
    for _ in $(seq 90); do
      [[ -z $(squeue -h -o %i 2>/dev/null) && -z $(slurm_local_stepds) ]] && break
      sleep 1
    done
  fi
fi

if [[ -n $ctld || -n $d ]]; then
  # saves the state, then both daemons exit
  scontrol shutdown >/dev/null 2>&1 || true
  wait_gone 30 $ctld $d || true
fi
stop_daemon slurmd "$d"
stop_daemon slurmctld "$ctld"

stepds=$(slurm_local_stepds)
if [[ -n $stepds ]]; then
  say "slurmstepd of this cluster still running ($(echo $stepds)): SIGKILL"
  kill -KILL $stepds 2>/dev/null || true
  wait_gone 10 $stepds || say "still running: $(echo $stepds)"
fi

if [[ -n $munged ]]; then
  /usr/sbin/munged --stop --socket="$SLURM_LOCAL_SOCKET" >/dev/null 2>&1 || true
  wait_gone 10 "$munged" || true
  stop_daemon munged "$munged"
fi

left=$(slurm_local_slurmctld)$(slurm_local_slurmd)$(slurm_local_munged)$(slurm_local_stepds)
if [[ -n $left ]]; then
  echo "slurm-local: processes of the cluster are still running: $left" >&2
  exit 1
fi
say "stopped (state and logs in $SLURM_LOCAL_DIR)"
