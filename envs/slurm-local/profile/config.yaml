# Snakemake 7.21 profile for the one-node SLURM of envs/slurm-local/start.sh (this machine):
#   export SLURM_CONF=/tmp/chute-slurm/slurm.conf
#   /usr/bin/snakemake --profile envs/slurm-local/profile figures --config scale=smoke
# envs/slurm/config.yaml (the cluster profile, whose comments explain every key) with only what the
# local cluster needs changed; tests/test_slurm_profiles.py checks that nothing else differs:
# - no slurm_account: without an accounting database (no slurmdbd) Snakemake cannot check one
#   (sacctmgr), and the local cluster has no accounts;
# - slurm_partition=chute, the local partition (MaxTime 10 minutes), and runtime=10 by default
#   (a job asking for more than MaxTime is refused);
# - the configfile envs/slurm-local/config.yaml after config/slurm.yaml: cluster.max_runtime 10,
#   the partition's MaxTime (a retry asks for attempt x the runtime, capped there);
# - --signal=TERM@10 instead of TERM@300: a 1-minute limit is the shortest SLURM has, and SLURM
#   sends the signal at its next 30-s check at most 30 s early, so with a limit of L minutes the
#   run gets SIGTERM 20-50 s before the limit;
# - max-status-checks-per-second: 1 (Snakemake asks SLURM every 33 s otherwise).
slurm: true
jobs: 50
# Without --cores, Snakemake 7.21 refuses the workflow outside a dry run ("Workflow requires a
# total number of cores to be defined"): the local rule `binary` builds with threads:
# workflow.cores. It sets only that (the build's -j where snakemake runs); with --slurm the
# cluster jobs are limited by `jobs`, not by it.
cores: all
latency-wait: 60
rerun-incomplete: true
printshellcmds: true
keep-going: true
retries: 2
max-status-checks-per-second: 1
configfile:
  - config/slurm.yaml
  - envs/slurm-local/config.yaml
default-resources:
  - slurm_partition=chute
  - runtime=10
  - mem_mb=2000
set-resources:
  - run:slurm_extra=--signal=TERM@10
  - run_paper:slurm_extra=--signal=TERM@10
  - accuracy_run:slurm_extra=--signal=TERM@10
