# Shared by start.sh, stop.sh and check.sh (sourced, not run): where the one-node cluster keeps
# its state, and how to tell its daemons from any other process of the same name.
#
#   CHUTE_SLURM_DIR      the cluster's scratch directory (default /tmp/chute-slurm): slurm.conf,
#                        munge/ (key, socket, pid, log), ctld/ (slurmctld state), d/ (slurmd
#                        spool), log/ (slurmctld.log, slurmd.log, jobcomp.txt: the job history)
#   CHUTE_SLURM_CPUS     CPUs of the node (default 2): at most that many one-core jobs at once
#   CHUTE_SLURM_MAXTIME  the partition's MaxTime in minutes (default 10; the profile's
#                        cluster.max_runtime, envs/slurm-local/config.yaml, must not exceed it)
#   CHUTE_SLURM_PORTS    slurmctld and slurmd ports (default "6817 6818", SLURM's own)

SLURM_LOCAL_DIR=${CHUTE_SLURM_DIR:-/tmp/chute-slurm}
SLURM_LOCAL_CONF=$SLURM_LOCAL_DIR/slurm.conf
SLURM_LOCAL_PARTITION=chute
SLURM_LOCAL_MUNGE=$SLURM_LOCAL_DIR/munge
SLURM_LOCAL_SOCKET=$SLURM_LOCAL_MUNGE/munge.socket
# SLURM's short host name: the node is this machine under its own name.
SLURM_LOCAL_HOST=$(hostname -s)

# The PID in a pid file when that process is alive and runs the given program (a PID reused by
# another program does not count); nothing otherwise.
slurm_local_pid() {
  local pidfile=$1 program=$2 pid exe
  [[ -r $pidfile ]] || return 0
  read -r pid <"$pidfile" 2>/dev/null || return 0
  [[ $pid =~ ^[0-9]+$ ]] || return 0
  exe=$(readlink -f "/proc/$pid/exe" 2>/dev/null) || return 0
  [[ $exe == "$(readlink -f "$program")" ]] && echo "$pid"
  return 0
}

slurm_local_munged() { slurm_local_pid "$SLURM_LOCAL_MUNGE/munged.pid" /usr/sbin/munged; }
slurm_local_slurmctld() { slurm_local_pid "$SLURM_LOCAL_DIR/slurmctld.pid" /usr/sbin/slurmctld; }
slurm_local_slurmd() { slurm_local_pid "$SLURM_LOCAL_DIR/slurmd.pid" /usr/sbin/slurmd; }

# slurmstepd processes of this cluster's jobs: slurmd starts them with SLURM_CONF in their
# environment (start.sh exports it), so they are told apart from those of another SLURM.
slurm_local_stepds() {
  local pid
  for pid in $(pgrep -x slurmstepd 2>/dev/null || true); do
    if tr '\0' '\n' <"/proc/$pid/environ" 2>/dev/null | grep -qxF "SLURM_CONF=$SLURM_LOCAL_CONF"; then
      echo "$pid"
    fi
  done
}
